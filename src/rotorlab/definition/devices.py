"""Concentrated masses and smart-device parts carried by a blade.

Radial positions are in the file's ``radial_basis`` (see :mod:`rotorlab.conventions`);
offsets are metres from the elastic axis, positive ahead of it (chordwise) and above
it (vertical).
"""

from __future__ import annotations

from typing import Annotated

from pydantic import Field, model_validator

from .base import DefinitionModel, Finite, Fraction01, Name, NotTiny, Positive

#: Force of one SMA ribbon, N: the seed paper's 13 ribbons = 6500 N, 30 = 15 kN.
SMA_FORCE_PER_RIBBON_N = 500.0


class PointMass(DefinitionModel):
    """A concentrated mass, an exact point term in the blade equations.

    Attributes
    ----------
    name : str
        Identifier, unique among the blade's point masses.
    position : float
        Radial position ``x_k`` (file's radial basis).
    mass : float
        ``m_k``, kg, in (0, 1e4]: the bound is a plausibility limit (heavier than any
        rotor blade built; the bundled rotors' point masses are 0.25-1.5 kg).
    chordwise_offset : float
        Offset ahead of the elastic axis, m.
    vertical_offset : float
        Offset above the elastic axis, m (the seed's ``t-hat / 2``); its centrifugal
        force makes the flap bending moment ``Omega^2 m_k x_k t-hat/2``.
    """

    name: Name
    position: Finite
    mass: Annotated[float, Field(gt=0, le=1e4, allow_inf_nan=False), NotTiny]
    chordwise_offset: Finite = 0.0
    vertical_offset: Finite = 0.0


class MRFZone(DefinitionModel):
    """Magneto-rheological fluid zone: a local flap-stiffness factor when active.

    Attributes
    ----------
    name : str
        Identifier.
    start, end : float
        Radial extent (file's radial basis), ``start < end``.
    stiffness_factor : float
        ``K_MRF``: the flap bending stiffness inside the zone is multiplied by it when
        ``active``; in (0, 1].
    active : bool
        Whether the field is off (fluid soft) so that the factor applies.
    """

    name: Name
    start: Finite
    end: Finite
    stiffness_factor: Fraction01
    active: bool = False

    @model_validator(mode="after")
    def _ordered(self):
        if not self.end > self.start:
            raise ValueError(f"end ({self.end}) must be greater than start ({self.start})")
        return self


class SMAActuator(DefinitionModel):
    """Shape-memory-alloy tie rod acting between two radial stations at an offset.

    Give either ``force`` or ``ribbons`` (with ``force_per_ribbon``), not both.

    Attributes
    ----------
    name : str
        Identifier.
    start, end : float
        Radial anchor points (file's radial basis), ``start < end``.
    force : float, optional
        Tie-rod tension when active, N, in [0, 1e5]: the bound is a plausibility limit
        (200 of the seed's 500 N ribbons; the seed uses 13-30).
    ribbons : int, optional
        Number of ribbons; the force is ``ribbons * force_per_ribbon``.
    force_per_ribbon : float
        N per ribbon (default 500 N, from the seed paper's 13 ribbons = 6500 N).
    offset : float
        Distance of the tie rod above the elastic axis, m (a rod above the axis pulls
        the tip up; negative values put it below).
    active : bool
        Whether the actuator is switched on.
    """

    name: Name
    start: Finite
    end: Finite
    force: Annotated[float, Field(ge=0, le=1e5, allow_inf_nan=False), NotTiny] | None = None
    ribbons: Annotated[int, Field(ge=0, le=1000)] | None = None
    force_per_ribbon: Positive = SMA_FORCE_PER_RIBBON_N
    offset: Finite
    active: bool = False

    @model_validator(mode="after")
    def _consistent(self):
        if not self.end > self.start:
            raise ValueError(f"end ({self.end}) must be greater than start ({self.start})")
        if (self.force is None) == (self.ribbons is None):
            raise ValueError("give exactly one of 'force' (N) or 'ribbons'")
        return self

    @property
    def tension(self) -> float:
        """Tie-rod force when active, N."""
        if self.force is not None:
            return self.force
        return self.ribbons * self.force_per_ribbon
