"""Global rotor properties: blade mass, flap inertia, Lock number, solidity, device.

Definitions (Johnson, *Helicopter Theory*, 1980, sec. 5-2 and 9-2):

- blade mass ``m_b = integral m dr + sum m_k`` over the structural blade (root offset to tip);
- first moment ``S_beta = integral m (r - e) dr + sum m_k (r_k - e)``;
- flap inertia ``I_beta = integral m (r - e)^2 dr + sum m_k (r_k - e)^2`` with ``e`` the
  hinge offset of an articulated rotor and ``e = 0`` (rotation axis) for a hingeless one;
- Lock number ``gamma = rho a c R^4 / I_beta`` with ``a`` and ``c`` at 0.75 R;
- geometric solidity ``sigma = N_b c / (pi R)`` with ``c`` at 0.75 R.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, field

import numpy as np

from ..definition import AnalyticAirfoil, HingeRoot, RotorDefinition
from ..structure.hub import root_restraint
from ..structure.quadrature import gauss_segments
from ..structure.sections import section_fields

#: Reference station for Lock number and solidity, r/R.
REFERENCE_STATION = 0.75


@dataclass(frozen=True)
class PointMassSummary:
    """One concentrated mass as reported (SI)."""

    name: str
    position_m: float
    position_r_over_R: float
    mass_kg: float
    chordwise_offset_m: float
    vertical_offset_m: float


@dataclass(frozen=True)
class RotorDescription:
    """Global properties of a rotor; every field name carries its unit."""

    name: str
    number_of_blades: int
    radius_m: float
    rotor_speed_rad_s: float
    tip_speed_m_s: float
    tip_mach: float
    precone_deg: float
    root_kind: str
    root_offset_m: float
    root_cutout_m: float
    blade_mass_kg: float
    distributed_mass_kg: float
    point_mass_total_kg: float
    point_mass_fraction: float
    first_moment_kg_m: float
    flap_inertia_kg_m2: float
    lock_number: float
    solidity: float
    reference_chord_m: float
    reference_lift_slope_per_rad: float
    point_masses: list[PointMassSummary] = field(default_factory=list)
    mrf_zones: list[dict] = field(default_factory=list)
    sma_actuators: list[dict] = field(default_factory=list)
    hub: dict = field(default_factory=dict)

    def to_dict(self) -> dict:
        """Plain JSON-ready dictionary."""
        return asdict(self)


def describe_rotor(rotor: RotorDefinition) -> RotorDescription:
    """Compute the global properties of ``rotor`` (see module docstring for formulas)."""
    fields = section_fields(rotor)
    R = rotor.rotor.radius
    root = rotor.root_offset_m
    breaks = np.concatenate(
        [[root, R], fields.breaks[(fields.breaks > root) & (fields.breaks < R)]]
    )
    quad = gauss_segments(breaks, points_per_segment=4)  # exact for cubic integrands
    m = fields("mass_per_length", quad.r)
    e = root if isinstance(rotor.rotor.root, HingeRoot) else 0.0
    pm_r = np.array([rotor.to_m(p.position) for p in rotor.point_masses])
    pm_m = np.array([p.mass for p in rotor.point_masses])

    distributed = float(quad.integrate(m))
    point_total = float(pm_m.sum())
    first_moment = float(quad.integrate(m * (quad.r - e)) + np.sum(pm_m * (pm_r - e)))
    inertia = float(quad.integrate(m * (quad.r - e) ** 2) + np.sum(pm_m * (pm_r - e) ** 2))

    r_ref = REFERENCE_STATION * R
    chord = float(fields("chord", r_ref))
    foil = _airfoil_at(rotor, r_ref)
    slope = foil.lift_slope if isinstance(foil, AnalyticAirfoil) else foil.fallback_lift_slope
    rho = rotor.atmosphere.air_density
    lock = rho * slope * chord * R**4 / inertia
    solidity = rotor.rotor.number_of_blades * chord / (np.pi * R)

    restraint = root_restraint(rotor)
    hub = {
        "flap_hinge_m": root if isinstance(rotor.rotor.root, HingeRoot) else None,
        "lag_hinge_m": rotor.lag_hinge_offset_m if isinstance(rotor.rotor.root, HingeRoot) else None,
        "flap_spring_N_m_per_rad": restraint.flap_spring,
        "lag_spring_N_m_per_rad": restraint.lag_spring,
        "lag_damping_N_m_s_per_rad": restraint.lag_damping,
        "pitch_link_stiffness_N_m_per_rad": restraint.pitch_link_stiffness,
        "delta3_deg": getattr(rotor.rotor.root, "delta3_deg", 0.0),
    }

    return RotorDescription(
        name=rotor.name,
        number_of_blades=rotor.rotor.number_of_blades,
        radius_m=R,
        rotor_speed_rad_s=rotor.rotor.rotor_speed,
        tip_speed_m_s=rotor.tip_speed,
        tip_mach=rotor.tip_speed / rotor.atmosphere.speed_of_sound,
        precone_deg=rotor.rotor.precone_deg,
        root_kind=rotor.rotor.root.kind,
        root_offset_m=root,
        root_cutout_m=rotor.root_cutout_m,
        blade_mass_kg=distributed + point_total,
        distributed_mass_kg=distributed,
        point_mass_total_kg=point_total,
        point_mass_fraction=point_total / distributed,
        first_moment_kg_m=first_moment,
        flap_inertia_kg_m2=inertia,
        lock_number=float(lock),
        solidity=float(solidity),
        reference_chord_m=chord,
        reference_lift_slope_per_rad=float(slope),
        hub=hub,
        point_masses=[
            PointMassSummary(
                name=p.name,
                position_m=rotor.to_m(p.position),
                position_r_over_R=rotor.to_m(p.position) / R,
                mass_kg=p.mass,
                chordwise_offset_m=p.chordwise_offset,
                vertical_offset_m=p.vertical_offset,
            )
            for p in rotor.point_masses
        ],
        mrf_zones=[
            {
                "name": z.name,
                "start_m": rotor.to_m(z.start),
                "end_m": rotor.to_m(z.end),
                "stiffness_factor": z.stiffness_factor,
                "active": z.active,
            }
            for z in rotor.mrf_zones
        ],
        sma_actuators=[
            {
                "name": a.name,
                "start_m": rotor.to_m(a.start),
                "end_m": rotor.to_m(a.end),
                "force_N": a.tension,
                "offset_m": a.offset,
                "active": a.active,
            }
            for a in rotor.sma_actuators
        ],
    )


def _airfoil_at(rotor: RotorDefinition, r: float):
    names = rotor.blade.airfoil_names()
    stations = np.array([rotor.to_m(x) for x in rotor.blade.stations])
    i = int(np.clip(np.searchsorted(stations, r, side="right") - 1, 0, len(names) - 1))
    return rotor.airfoils[names[i]]
