"""The smart device in hover: actuated equilibrium and tip anhedral morphing.

The blade's nonlinear equilibrium in hover under centrifugal, actuation (eccentric
masses, SMA tie rods, MRF stiffness reduction) and, optionally, aerodynamic loads
trimmed to a thrust with uniform momentum inflow.  Compared with the non-actuated blade
(MRF zones inactive, SMA actuators off, masses at rest on the elastic axis), it gives the
seed's morphing measure: the change ``Delta theta`` of the mean flap slope between
``x = 0.9 R`` and the tip (negative: anhedral), and its fraction of the 5 deg
requirement (Prouty; Tung & Lee, the seed's references [2], [3]).
"""

from __future__ import annotations

import dataclasses
import math
import time
from dataclasses import dataclass, field

import numpy as np

from ..aero.inflow import UniformInflow
from ..definition import RotorDefinition
from ..definition.flight import FlightCondition, WindTunnelTrim
from ..errors import ConvergenceError
from ..reprs import brief_repr
from ..structure.beam import BeamModel, StructureSettings, build_beam
from .modes import static_equilibrium
from .trim import TrimSettings, trim
from .validity import deflection_warnings

#: Mean tip slope change the seed's references ask for, deg.
REQUIREMENT_DEG = 5.0


def non_actuated(rotor: RotorDefinition) -> RotorDefinition:
    """Return the same rotor with the device switched off and the masses at rest on the axis."""
    return rotor.model_copy(
        update={
            "name": f"{rotor.name}-non-actuated",
            "mrf_zones": [z.model_copy(update={"active": False}) for z in rotor.mrf_zones],
            "sma_actuators": [a.model_copy(update={"active": False}) for a in rotor.sma_actuators],
            "point_masses": [
                p.model_copy(update={"vertical_offset": 0.0}) for p in rotor.point_masses
            ],
        }
    )


@dataclass
class Equilibrium:
    """One hover equilibrium: flap displacement along the span and how it was found."""

    __repr__ = brief_repr

    rotor_name: str
    r_m: np.ndarray
    flap_m: np.ndarray
    lag_m: np.ndarray
    twist_deg: np.ndarray
    q: np.ndarray
    collective_deg: float | None
    thrust_N: float | None
    iterations: int
    trim: object = field(default=None, repr=False)
    beam: object = field(default=None, repr=False)

    def mean_tip_slope_deg(self, radius: float) -> float:
        """Mean flap slope between 0.9 R and the tip (deg)."""
        w = np.interp([0.9 * radius, radius], self.r_m, self.flap_m)
        return math.degrees(math.atan((w[1] - w[0]) / (0.1 * radius)))


@dataclass
class MorphResult:
    """Actuated vs non-actuated hover equilibrium."""

    __repr__ = brief_repr

    actuated: Equilibrium
    reference: Equilibrium
    radius: float
    delta_theta_deg: float
    wall_time_s: float
    zones: list
    stability: object = None
    warnings: list = field(default_factory=list)

    @property
    def requirement_fraction(self) -> float:
        """``|Delta theta|`` as a fraction of the 5 deg requirement."""
        return abs(self.delta_theta_deg) / REQUIREMENT_DEG

    def to_dict(self) -> dict:
        """JSON-ready summary (units in the names)."""
        out = {
            "rotor": self.actuated.rotor_name,
            "delta_theta_deg": self.delta_theta_deg,
            "requirement_deg": REQUIREMENT_DEG,
            "requirement_fraction": self.requirement_fraction,
            "tip_flap_actuated_m": float(self.actuated.flap_m[-1]),
            "tip_flap_non_actuated_m": float(self.reference.flap_m[-1]),
            "mean_tip_slope_actuated_deg": self.actuated.mean_tip_slope_deg(self.radius),
            "mean_tip_slope_non_actuated_deg": self.reference.mean_tip_slope_deg(self.radius),
            "thrust_N": self.actuated.thrust_N,
            "collective_deg": {
                "actuated": self.actuated.collective_deg,
                "non_actuated": self.reference.collective_deg,
            },
            "spanwise": {
                "r_m": self.actuated.r_m.tolist(),
                "flap_actuated_m": self.actuated.flap_m.tolist(),
                "flap_non_actuated_m": self.reference.flap_m.tolist(),
            },
            "device_zones_m": self.zones,
            "wall_time_s": self.wall_time_s,
            "warnings": list(self.warnings),
        }
        if self.stability is not None:
            out["stability"] = self.stability.to_dict()
        return out


def hover_equilibrium(
    rotor: RotorDefinition,
    thrust: float | None = None,
    structure: StructureSettings | None = None,
    collective: float = 0.0,
    continuation: int = 4,
    n_points: int = 101,
) -> Equilibrium:
    """Nonlinear hover equilibrium of one blade.

    Parameters
    ----------
    rotor : RotorDefinition
    thrust : float, optional
        Hover thrust (N): trimmed with aerodynamics and uniform momentum inflow.  Without
        it the blade is in vacuum (centrifugal and actuation loads only) at ``collective``.
    structure : StructureSettings, optional
    collective : float
        Control pitch (rad) for the in-vacuum case.
    continuation : int
        Steps of the actuation level (SMA force) if the direct Newton solve fails.
    """
    structure = structure or StructureSettings()
    if thrust is not None:
        tr = trim(
            rotor,
            FlightCondition(advance_ratio=0.0),
            WindTunnelTrim(thrust=thrust),
            structure=structure,
            inflow=UniformInflow(),
            settings=TrimSettings(harmonics=1, points_per_harmonic=8),
        )
        q = tr.hb.samples(tr.model.omega, np.array([0.0]))[0][0]
        beam = tr.model.beam
        return _equilibrium(
            rotor, beam, q, math.degrees(tr.controls["theta0"]), tr.thrust, tr.hb.nit, n_points, tr
        )
    beam = build_beam(rotor, structure)
    try:
        sol = static_equilibrium(beam, theta_c=collective)
        return _equilibrium(rotor, beam, sol.x, math.degrees(collective), None, sol.nit, n_points)
    except ConvergenceError:
        pass
    q, nit = None, 0
    for level in np.linspace(1.0 / continuation, 1.0, continuation):
        scaled = _scaled_actuation(beam, level)
        sol = _static_from(scaled, collective, q)
        q, nit = sol.x, nit + sol.nit
    return _equilibrium(rotor, beam, q, math.degrees(collective), None, nit, n_points)


def _scaled_actuation(beam: BeamModel, level: float) -> BeamModel:
    acts = tuple(dataclasses.replace(a, force=a.force * level) for a in beam.actuators)
    fields = dict(beam.fields)
    fields["compression_w"] = beam.fields["compression_w"] * level
    return dataclasses.replace(beam, actuators=acts, fields=fields)


def _static_from(beam, collective, q0):
    from ..solvers.newton import newton

    zero = np.zeros(beam.n_dof)

    def fun(q):
        return beam.residual(q, zero, zero, theta_c=collective)

    def jac(q):
        return beam.jacobians(q, zero, zero, theta_c=collective, wrt=("q",))["q"]

    scale = float(np.linalg.norm(jac(zero).diagonal())) * 1e-3
    return newton(fun, jac, zero if q0 is None else q0, tol=1e-11, scale=scale)


def _equilibrium(rotor, beam, q, collective_deg, thrust, nit, n_points, tr=None) -> Equilibrium:
    r = np.linspace(beam.root, beam.root + beam.length, n_points)
    d = beam.deflections(q, r - beam.root)
    return Equilibrium(
        rotor_name=rotor.name,
        r_m=r,
        flap_m=d["flap"],
        lag_m=d["lag"],
        twist_deg=np.degrees(d["torsion"]),
        q=np.asarray(q),
        collective_deg=collective_deg,
        thrust_N=thrust,
        iterations=nit,
        trim=tr,
        beam=beam,
    )


def morph(
    rotor: RotorDefinition,
    thrust: float | None = None,
    structure: StructureSettings | None = None,
    with_stability: bool = False,
) -> MorphResult:
    """Morphing of ``rotor`` (as defined: active devices on) against its non-actuated self.

    With ``with_stability`` (needs ``thrust``) the actuated blade's hover stability is
    computed about its trimmed equilibrium (one eigenproblem: hover is time-invariant).
    """
    t0 = time.perf_counter()
    act = hover_equilibrium(rotor, thrust, structure)
    ref = hover_equilibrium(non_actuated(rotor), thrust, structure)
    R = rotor.rotor.radius
    zones = [
        {
            "kind": "MRF",
            "name": z.name,
            "start_m": rotor.to_m(z.start),
            "end_m": rotor.to_m(z.end),
            "active": z.active,
        }
        for z in rotor.mrf_zones
    ] + [
        {
            "kind": "SMA",
            "name": a.name,
            "start_m": rotor.to_m(a.start),
            "end_m": rotor.to_m(a.end),
            "active": a.active,
        }
        for a in rotor.sma_actuators
    ]
    stab = None
    if with_stability:
        if act.trim is None:
            raise ValueError("hover stability needs a thrust (the blade must be trimmed)")
        from .stability import stability

        stab = stability(act.trim, "floquet")
    return MorphResult(
        actuated=act,
        reference=ref,
        radius=R,
        delta_theta_deg=act.mean_tip_slope_deg(R) - ref.mean_tip_slope_deg(R),
        wall_time_s=time.perf_counter() - t0,
        zones=zones,
        stability=stab,
        warnings=[
            *deflection_warnings(act.beam, act.q, "actuated equilibrium"),
            *deflection_warnings(ref.beam, ref.q, "non-actuated equilibrium"),
        ],
    )
