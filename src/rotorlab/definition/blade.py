"""The blade's spanwise property table as written in a rotor file.

Interpolation between stations (``interpolation``):

- ``"linear"``: straight lines between stations.  A station may appear twice in a row
  to mark a step: the first row is the value just inboard, the second just outboard.
- ``"piecewise-constant"``: the value at station ``i`` holds on ``[x_i, x_{i+1})``.

Every array has one entry per station.  Offsets and radii of gyration in metres,
stiffnesses in N m^2, mass per length in kg/m, twist in degrees (nose-up positive).
"""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import Field, model_validator

from .base import DefinitionModel, Finite, Name, NonNegative, NotTiny, Positive

_ARRAY_FIELDS = (
    "mass_per_length",
    "flap_stiffness",
    "lag_stiffness",
    "torsional_stiffness",
    "mass_radius_gyration_flap",
    "mass_radius_gyration_lag",
    "torsional_inertia",
    "area_radius_gyration",
    "cg_offset",
    "tension_axis_offset",
    "twist_deg",
    "chord",
)


#: Bending and torsional stiffness, N m^2: positive, at most 1e16 (plausibility).
Stiffness = Annotated[float, Field(gt=0, le=1e16, allow_inf_nan=False), NotTiny]


class BladeTable(DefinitionModel):
    """Spanwise blade properties (Hodges & Dowell, NASA TN D-7818, notation in brackets).

    Attributes
    ----------
    stations : list of float
        Radial stations, non-decreasing, at most two equal in a row (a step); file's
        radial basis.  Must reach from the root (at or inboard of the root offset) to
        the tip (radius).
    interpolation : {"linear", "piecewise-constant"}
        How properties vary between stations.
    mass_per_length : list of float
        ``m`` (the seed's ``mu``), kg/m, in (0, 1e4]: the bound is a plausibility limit
        (a solid steel bar 1 m across is 6e3 kg/m; rotor blades are 1-100 kg/m).
    flap_stiffness, lag_stiffness, torsional_stiffness : list of float
        ``EI_y``, ``EI_z``, ``GJ``, N m^2, in (0, 1e16]: a plausibility limit (rotor
        blades are 1e3-1e7 N m^2; values up to 1e14 make a blade rigid for a check
        against rigid-blade theory).  Within the bounds, properties out of proportion
        with each other are caught by the conditioning check of the assembled matrices
        (``analyses.modes.check_matrices``).
    mass_radius_gyration_flap, mass_radius_gyration_lag : list of float, optional
        ``k_m1``, ``k_m2``, m, >= 0.  Give both, or give ``torsional_inertia`` instead.
    torsional_inertia : list of float, optional
        ``m k_m^2``, kg m, > 0; then ``k_m1 = 0`` and ``k_m2 = sqrt(I / m)``.
    area_radius_gyration : list of float, optional
        ``k_A``, polar radius of gyration of the section area about the elastic axis, m;
        defaults to ``k_m`` (a homogeneous section).
    cg_offset : list of float
        ``e``, centre of mass ahead of the elastic axis, m (default 0).
    tension_axis_offset : list of float
        ``e_A``, tension axis ahead of the elastic axis, m (default 0).
    twist_deg : list of float
        Built-in twist ``theta_tw``, deg, nose-up positive (default 0).
    chord : list of float
        ``c``, m, > 0.
    airfoil : str or list of str
        Airfoil name (a key of the file's ``airfoils`` table), one for the whole blade
        or one per station.
    """

    stations: Annotated[list[Finite], Field(min_length=2)]
    interpolation: Literal["linear", "piecewise-constant"] = "linear"
    mass_per_length: list[Annotated[float, Field(gt=0, le=1e4, allow_inf_nan=False), NotTiny]]
    flap_stiffness: list[Stiffness]
    lag_stiffness: list[Stiffness]
    torsional_stiffness: list[Stiffness]
    mass_radius_gyration_flap: list[NonNegative] | None = None
    mass_radius_gyration_lag: list[NonNegative] | None = None
    torsional_inertia: list[Positive] | None = None
    area_radius_gyration: list[NonNegative] | None = None
    cg_offset: list[Finite] | None = None
    tension_axis_offset: list[Finite] | None = None
    twist_deg: list[Finite] | None = None
    chord: list[Positive]
    airfoil: Name | list[Name]

    @model_validator(mode="after")
    def _shape(self):
        n = len(self.stations)
        problems = []
        for name in _ARRAY_FIELDS:
            values = getattr(self, name)
            if values is not None and len(values) != n:
                problems.append(f"{name}: has {len(values)} entries, stations has {n}")
        if isinstance(self.airfoil, list) and len(self.airfoil) != n:
            problems.append(f"airfoil: has {len(self.airfoil)} entries, stations has {n}")
        for i in range(1, n):
            if self.stations[i] < self.stations[i - 1]:
                problems.append(
                    f"stations[{i}]: {self.stations[i]} is less than stations[{i - 1}] = "
                    f"{self.stations[i - 1]}; stations must not decrease"
                )
            elif i >= 2 and self.stations[i] == self.stations[i - 1] == self.stations[i - 2]:
                problems.append(f"stations[{i}]: a station may appear at most twice (a step)")
        if self.stations[0] == self.stations[1] or self.stations[-1] == self.stations[-2]:
            problems.append("stations: the first and last station may not be repeated")
        if self.interpolation == "piecewise-constant" and len(set(self.stations)) != n:
            problems.append("stations: repeated stations only make sense with linear interpolation")
        radii = (self.mass_radius_gyration_flap, self.mass_radius_gyration_lag)
        if self.torsional_inertia is None:
            if None in radii:
                problems.append(
                    "give mass_radius_gyration_flap and mass_radius_gyration_lag, "
                    "or torsional_inertia"
                )
            else:
                for i, (k1, k2) in enumerate(zip(*radii, strict=False)):
                    if k1 * k1 + k2 * k2 <= 0.0:
                        problems.append(
                            f"mass_radius_gyration_*[{i}]: both zero leaves no torsional inertia"
                        )
        elif radii != (None, None):
            problems.append(
                "give either the two mass radii of gyration or torsional_inertia, not both"
            )
        if problems:
            raise ValueError("\n".join(problems))
        return self

    def airfoil_names(self) -> list[str]:
        """Airfoil name at every station."""
        if isinstance(self.airfoil, str):
            return [self.airfoil] * len(self.stations)
        return list(self.airfoil)
