"""The rotor definition: what one rotor file declares.

Radial positions everywhere in the file are in ``radial_basis`` ("r/R" or "m"); the
``*_m`` accessors return metres from the rotation axis (see :mod:`rotorlab.conventions`).
"""

from __future__ import annotations

import math
from typing import Annotated, Literal

from pydantic import Field, model_validator

from ..conventions import ISA_SEA_LEVEL_DENSITY, ISA_SEA_LEVEL_SPEED_OF_SOUND
from .airfoil import Airfoil
from .base import DefinitionModel, Name, NonNegative, NotTiny, Positive
from .blade import BladeTable
from .devices import MRFZone, PointMass, SMAActuator

#: Station coordinates closer than this (in r/R) to a required value count as equal.
_TOL = 1e-9


class CantileverRoot(DefinitionModel):
    """Hingeless root: the blade is clamped at ``offset`` (file's radial basis).

    Attributes
    ----------
    offset : float
        Radial position of the clamp, >= 0.
    pitch_link_stiffness : float, optional
        ``K_pl``, N m/rad, > 0: torsional stiffness of the control system (pitch link,
        swashplate) between the control input and the blade root, a torsion spring on
        the root pitch.  Absent: a rigid control system (the torsion is clamped).
    """

    kind: Literal["cantilever"]
    offset: NonNegative = 0.0
    pitch_link_stiffness: Positive | None = None


class ElastomericDamper(DefinitionModel):
    """Linear elastomeric lag damper: complex stiffness ``K' + i K''`` at one frequency.

    In the time domain it is a spring ``K'`` in parallel with a viscous damper
    ``C = K'' / omega_ref``: the simplest linear representation, exact at the reference
    frequency ``omega_ref`` (where the damper's complex stiffness is measured, usually
    the lag frequency) and only there; a real elastomer's loss stiffness varies less with
    frequency than ``C omega`` does.

    Attributes
    ----------
    storage_stiffness : float
        ``K'``, N m/rad, >= 0 (in-phase stiffness about the lag hinge).
    loss_stiffness : float
        ``K''``, N m/rad, >= 0 (quadrature stiffness about the lag hinge).
    reference_frequency : float, optional
        ``omega_ref``, rad/s, > 0.
    reference_frequency_per_rev : float, optional
        ``omega_ref / Omega``, > 0; give exactly one of the two.
    """

    storage_stiffness: NonNegative
    loss_stiffness: NonNegative
    reference_frequency: Positive | None = None
    reference_frequency_per_rev: Positive | None = None

    @model_validator(mode="after")
    def _one_reference(self):
        given = [self.reference_frequency is not None, self.reference_frequency_per_rev is not None]
        if sum(given) != 1:
            raise ValueError(
                "give exactly one of reference_frequency (rad/s) and "
                f"reference_frequency_per_rev, got reference_frequency = {self.reference_frequency}, "
                f"reference_frequency_per_rev = {self.reference_frequency_per_rev}"
            )
        return self

    def reference_rad_s(self, rotor_speed: float) -> float:
        """Return ``omega_ref`` (rad/s) at the rotor speed ``Omega`` (rad/s)."""
        if self.reference_frequency is not None:
            return self.reference_frequency
        return self.reference_frequency_per_rev * rotor_speed

    def viscous_equivalent(self, rotor_speed: float) -> float:
        """Return ``C = K'' / omega_ref`` (N m s/rad) at the rotor speed ``Omega`` (rad/s)."""
        return self.loss_stiffness / self.reference_rad_s(rotor_speed)


class HingeRoot(DefinitionModel):
    """Articulated root: a flap hinge at ``offset``, a lag hinge at ``lag_offset``.

    The flap hinge comes first (inboard), the lag hinge at or outboard of it, as on most
    articulated hubs; the blade between the two hinges is rigid in lag.

    Attributes
    ----------
    offset : float
        Radial position of the flap hinge (and of the lag hinge unless ``lag_offset``
        is given), >= 0.
    lag_offset : float, optional
        Radial position of the lag hinge, at or outboard of ``offset`` and below the
        tip; default ``offset`` (coincident hinges).
    flap_spring, lag_spring : float
        Hinge spring stiffness ``K_beta``, ``K_zeta``, N m/rad, in [0, 1e10] (default 0:
        a free hinge).  The bound is a plausibility limit: 1e10 already acts as a clamp
        (use ``kind = "cantilever"`` for one); hingeless hubs are 1e4-1e7.
    lag_damper : float
        ``C_zeta``, N m s/rad, >= 0: linear viscous lag damper, moment ``-C_zeta zeta_dot``
        about the lag hinge (default 0).
    elastomeric_damper : ElastomericDamper, optional
        Linear elastomeric lag damper, in parallel with the spring and the viscous damper.
    pitch_link_stiffness : float, optional
        ``K_pl``, N m/rad, > 0: control-system torsional stiffness at the root (see
        :class:`CantileverRoot`); absent: rigid.
    delta3_deg : float
        ``delta_3``, deg, in [-70, 70]: kinematic pitch-flap coupling, the root pitch
        changes by ``-tan(delta_3) beta`` with ``beta`` the flap hinge rotation (positive
        ``delta_3``: flap up, pitch down).  Default 0.
    """

    kind: Literal["hinge"]
    offset: NonNegative = 0.0
    lag_offset: NonNegative | None = None
    flap_spring: Annotated[float, Field(ge=0, le=1e10, allow_inf_nan=False), NotTiny] = 0.0
    lag_spring: Annotated[float, Field(ge=0, le=1e10, allow_inf_nan=False), NotTiny] = 0.0
    lag_damper: NonNegative = 0.0
    elastomeric_damper: ElastomericDamper | None = None
    pitch_link_stiffness: Positive | None = None
    delta3_deg: Annotated[float, Field(ge=-70, le=70, allow_inf_nan=False), NotTiny] = 0.0

    @property
    def lag_hinge(self) -> float:
        """Radial position of the lag hinge (file's radial basis)."""
        return self.offset if self.lag_offset is None else self.lag_offset


RootBoundary = Annotated[CantileverRoot | HingeRoot, Field(discriminator="kind")]


class RotorSection(DefinitionModel):
    """Rotor-level data.

    Attributes
    ----------
    number_of_blades : int
        ``N_b``, 1 to 12.
    radius : float
        ``R``, m, > 0.
    rotor_speed : float
        ``Omega``, rad/s (not RPM), > 0.
    precone_deg : float
        ``beta_pc``, deg, in [-10, 10].
    root : CantileverRoot or HingeRoot
        Root boundary condition.
    root_cutout : float
        Inboard end of the aerodynamic span (file's radial basis).
    """

    number_of_blades: Annotated[int, Field(ge=1, le=12)]
    radius: Positive
    rotor_speed: Positive
    precone_deg: Annotated[float, Field(ge=-10, le=10, allow_inf_nan=False), NotTiny] = 0.0
    root: RootBoundary
    root_cutout: NonNegative = 0.0


class Atmosphere(DefinitionModel):
    """Air properties (defaults: ISA sea level).

    Attributes
    ----------
    air_density : float
        ``rho``, kg/m^3, in (0, 2].
    speed_of_sound : float
        ``a_inf``, m/s, in [200, 400].
    """

    air_density: Annotated[float, Field(gt=0, le=2, allow_inf_nan=False), NotTiny] = (
        ISA_SEA_LEVEL_DENSITY
    )
    speed_of_sound: Annotated[float, Field(ge=200, le=400, allow_inf_nan=False), NotTiny] = (
        ISA_SEA_LEVEL_SPEED_OF_SOUND
    )


class RotorDefinition(DefinitionModel):
    """A whole rotor: blades, properties, masses, smart device, airfoils.

    Attributes
    ----------
    name : str
        Identifier.
    description : str
        Free text: where the numbers come from.
    radial_basis : {"r/R", "m"}
        Unit of every radial position in the file.
    rotor, atmosphere, blade, airfoils, point_masses, mrf_zones, sma_actuators
        See their classes.
    """

    name: Name
    description: str = ""
    radial_basis: Literal["r/R", "m"]
    rotor: RotorSection
    atmosphere: Atmosphere = Atmosphere()
    blade: BladeTable
    airfoils: Annotated[dict[Name, Airfoil], Field(min_length=1)]
    point_masses: list[PointMass] = Field(default_factory=list)
    mrf_zones: list[MRFZone] = Field(default_factory=list)
    sma_actuators: list[SMAActuator] = Field(default_factory=list)

    # --- consistency across sections -------------------------------------------------
    @model_validator(mode="after")
    def _consistent(self):
        problems = list(_consistency_problems(self))
        if problems:
            raise ValueError("\n".join(problems))
        return self

    # --- SI accessors ----------------------------------------------------------------
    def to_m(self, x: float) -> float:
        """Convert a radial position of the file's basis to metres."""
        return x * self.rotor.radius if self.radial_basis == "r/R" else x

    @property
    def root_offset_m(self) -> float:
        """Radial position of the clamp or hinge, m."""
        return self.to_m(self.rotor.root.offset)

    @property
    def lag_hinge_offset_m(self) -> float:
        """Radial position of the lag hinge, m (the clamp for a cantilever root)."""
        root = self.rotor.root
        return self.to_m(root.lag_hinge) if isinstance(root, HingeRoot) else self.root_offset_m

    @property
    def delta3(self) -> float:
        """Pitch-flap coupling angle ``delta_3``, rad (0 for a cantilever root)."""
        root = self.rotor.root
        return math.radians(root.delta3_deg) if isinstance(root, HingeRoot) else 0.0

    @property
    def root_cutout_m(self) -> float:
        """Inboard end of the aerodynamic span, m."""
        return self.to_m(self.rotor.root_cutout)

    @property
    def precone(self) -> float:
        """Precone ``beta_pc``, rad."""
        return math.radians(self.rotor.precone_deg)

    @property
    def tip_speed(self) -> float:
        """``Omega R``, m/s."""
        return self.rotor.rotor_speed * self.rotor.radius

    @property
    def active_mrf_zones(self) -> list[MRFZone]:
        """MRF zones whose stiffness factor applies."""
        return [z for z in self.mrf_zones if z.active]

    @property
    def active_sma_actuators(self) -> list[SMAActuator]:
        """SMA actuators switched on."""
        return [a for a in self.sma_actuators if a.active]


def _consistency_problems(d: RotorDefinition):
    """Yield one message per cross-field problem, each naming its field path."""
    unit = d.radial_basis
    tip = 1.0 if unit == "r/R" else d.rotor.radius
    hint = " (radial_basis is 'r/R'; did you mean 'm'?)" if unit == "r/R" else ""
    for key in ("point_masses", "mrf_zones", "sma_actuators"):
        names = [item.name for item in getattr(d, key)]
        for name in sorted({n for n in names if names.count(n) > 1}):
            yield (f"{key}: two entries are named {name!r}; names must differ (a variant "
                   "changes an entry by its name)")  # fmt: skip
    root = d.rotor.root.offset
    st = d.blade.stations

    if root >= tip:
        yield f"rotor.root.offset: {root} must be inside the blade, below the tip {tip} {unit}{hint}"
    if isinstance(d.rotor.root, HingeRoot) and d.rotor.root.lag_offset is not None:
        lag = d.rotor.root.lag_offset
        if not root <= lag < tip:
            yield (
                f"rotor.root.lag_offset: {lag} must be at or outboard of the flap hinge "
                f"rotor.root.offset = {root} and below the tip {tip} {unit}{hint}"
            )
    if d.rotor.root_cutout >= tip:
        yield f"rotor.root_cutout: {d.rotor.root_cutout} must be below the tip {tip} {unit}{hint}"
    if abs(st[-1] - tip) > _TOL * tip:
        yield f"blade.stations[{len(st) - 1}]: last station {st[-1]} must be the tip, {tip} {unit}{hint}"
    if st[0] > root + _TOL * tip:
        yield (
            f"blade.stations[0]: first station {st[0]} must be at or inboard of the root offset "
            f"rotor.root.offset = {root} {unit}"
        )
    if st[0] < 0:
        yield f"blade.stations[0]: {st[0]} must be >= 0 {unit}"

    known = set(d.airfoils)
    for i, name in enumerate(d.blade.airfoil_names()):
        if name not in known:
            yield f"blade.airfoil[{i}]: '{name}' is not defined; defined airfoils: {sorted(known)}"
            break

    mach_tip = d.tip_speed / d.atmosphere.speed_of_sound
    if mach_tip >= 1.0:
        yield (
            f"rotor.rotor_speed: {d.rotor.rotor_speed} rad/s gives a tip Mach number of "
            f"{mach_tip:.2f} >= 1; rotor_speed is in rad/s (RPM * pi / 30)"
        )

    def inside(path, x, allow_tip=True):
        ok_hi = x <= tip + _TOL * tip if allow_tip else x < tip
        if not (x > root and ok_hi):
            return f"{path}: {x} must lie on the blade, in ({root}, {tip}] {unit}{hint}"
        return None

    for group, items in (
        ("point_masses", d.point_masses),
        ("mrf_zones", d.mrf_zones),
        ("sma_actuators", d.sma_actuators),
    ):
        names = [it.name for it in items]
        for i, it in enumerate(items):
            if names.count(it.name) > 1 and names.index(it.name) != i:
                yield f"{group}[{i}].name: '{it.name}' is used twice; names must be unique"
            fields = ("position",) if group == "point_masses" else ("start", "end")
            for f in fields:
                msg = inside(f"{group}[{i}].{f}", getattr(it, f))
                if msg:
                    yield msg
    if isinstance(d.rotor.root, HingeRoot):
        lag = d.rotor.root.lag_hinge
        for i, act in enumerate(d.sma_actuators):
            # Its couples would bend the blade in lag between the hinges, which is rigid in lag.
            if act.start < lag:
                yield (
                    f"sma_actuators[{i}].start: {act.start} must be at or outboard of the lag "
                    f"hinge, {lag} {unit} (rotor.root.lag_offset)"
                )
