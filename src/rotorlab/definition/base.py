"""Shared pydantic base and constrained field types for rotor definitions.

Definitions are strict: unknown keys are errors (typos must not be ignored), numbers
must be numbers (``"5"`` is not 5), NaN and infinity are refused, and no magnitude
exceeds ``MAX_MAGNITUDE`` unless a field allows more, nor is below ``MIN_MAGNITUDE``
other than 0.
"""

from __future__ import annotations

from typing import Annotated

from pydantic import AfterValidator, BaseModel, ConfigDict, Field

#: Magnitude bound of every number in a definition unless its field says otherwise (the
#: stiffnesses allow 1e16 N m^2): far beyond any rotor's quantity in SI, and small enough
#: that products of a few of them stay finite in float64 (1e15^6 = 1e90), so an absurd
#: value is refused by name instead of overflowing inside an analysis.
MAX_MAGNITUDE = 1e15
#: Smallest magnitude of a number other than 0: subnormal and near-subnormal values
#: (1e-300) overflow when divided by, and no rotor quantity in SI is that small.
MIN_MAGNITUDE = 1e-12


def _not_tiny(value: float) -> float:
    if 0 < abs(value) < MIN_MAGNITUDE:
        raise ValueError(f"must be 0 or at least {MIN_MAGNITUDE:g} in magnitude")
    return value


#: The floor as a field annotation, for fields with their own bounds.
NotTiny = AfterValidator(_not_tiny)
Finite = Annotated[float, Field(ge=-MAX_MAGNITUDE, le=MAX_MAGNITUDE, allow_inf_nan=False), NotTiny]
Positive = Annotated[float, Field(gt=0, le=MAX_MAGNITUDE, allow_inf_nan=False), NotTiny]
NonNegative = Annotated[float, Field(ge=0, le=MAX_MAGNITUDE, allow_inf_nan=False), NotTiny]
Fraction01 = Annotated[float, Field(gt=0, le=1, allow_inf_nan=False)]
Name = Annotated[str, Field(min_length=1, max_length=64, pattern=r"^[A-Za-z0-9_.+-]+$")]


class DefinitionModel(BaseModel):
    """Base of every definition object: frozen, strict, no unknown keys, finite numbers."""

    model_config = ConfigDict(
        extra="forbid",
        frozen=True,
        strict=True,
        allow_inf_nan=False,
        validate_default=True,
    )


def min_harmonics_for_nbrev(n_blades: int) -> int:
    """Return the fewest blade-response harmonics that carry the N/rev hub loads, ``N_b + 1``.

    Why ``N_b + 1``: ``rotorlab.analyses.hubloads``'s module docstring.  Here, with the
    definitions, because study and sweep files are checked against it when they are read.
    """
    return int(n_blades) + 1
