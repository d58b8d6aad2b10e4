"""Coupled trim: controls solved together with the harmonic-balance blade response.

Unknowns: the Fourier coefficients of the blade's modal coordinates, the controls
``theta0, theta1c, theta1s`` (rad), the induced inflow ratio ``lambda_i`` (momentum
inflow models) and, for a propulsive trim, the shaft tilt ``alpha_s``.  Equations: the
harmonic-balance residual of the blade, and

- wind-tunnel trim: mean hub thrust and roll/pitch moments equal their targets;
- propulsive trim: rotor force balances weight and parasite drag, hub moments zero;
- momentum: ``2 lambda_i sqrt(mu^2 + lambda^2) = C_T`` (Glauert).

Hub loads come from the blade root loads by force summation (``RotorModel.root_loads``).
The initial guess is the rigid articulated blade's closed form (Johnson, Helicopter
Theory, 1980, sec. 5-2) with zero flapping, which a hingeless rotor with small hub
moments nearly has.
"""

from __future__ import annotations

import dataclasses
import math
import time
from dataclasses import dataclass, field

import numpy as np
from pydantic import ValidationError

from ..aero.inflow import inflow_name
from ..definition import RotorDefinition
from ..definition.flight import (
    FlightCondition,
    PropulsiveTrim,
    WindTunnelTrim,
    hhc_harmonic_problems,
)
from ..errors import ConvergenceError, DefinitionError, Problem
from ..model import AeroSettings, RotorModel
from ..operating_point import OperatingPoint
from ..reprs import brief_repr
from ..solvers.fourier import FourierBasis, harmonics
from ..solvers.harmonic_balance import ExtraEquations, HarmonicBalanceResult, solve_harmonic_balance
from ..structure.beam import StructureSettings
from .hubloads import HubLoads, hub_loads_from_root, mean_hub_loads, nbrev_unavailable, to_hub
from .modes import rotating_modes

#: Largest change of each trim unknown in one Newton step (rad, or inflow ratio): keeps a
#: poor first linearization from throwing the controls into stall.
_MAX_STEP = {"theta0": 0.06, "theta1c": 0.06, "theta1s": 0.06, "lambda_i": 0.02, "shaft_tilt": 0.06}


@dataclass(frozen=True)
class TrimSettings:
    """Numerical settings of the trim.

    Attributes
    ----------
    harmonics : int
        Harmonics ``H`` of the blade response, >= 1.
    points_per_harmonic : int
        Collocation azimuths ``N = points_per_harmonic * H`` (>= 3H + 1 limits aliasing of
        the nonlinear terms; default 4).
    tol : float
        Newton tolerance on the scaled residual (coordinates in m and rad, trim
        equations relative to the targets).
    max_iter : int
        Newton iterations (Jacobian evaluations) at most, for each of the two solves
        (the blade response at the first controls, then the coupled trim); the steps that
        reuse a Jacobian in between do not count (``solve_harmonic_balance``).
    """

    harmonics: int = 8
    points_per_harmonic: int = 4
    tol: float = 1e-10
    max_iter: int = 40

    def __post_init__(self):
        if not isinstance(self.harmonics, int) or self.harmonics < 1:
            raise ValueError(f"harmonics must be an integer >= 1, got {self.harmonics!r}")
        if self.points_per_harmonic < 3:
            raise ValueError(f"points_per_harmonic must be >= 3, got {self.points_per_harmonic}")

    def basis(self) -> FourierBasis:
        """Return the collocation grid and operators."""
        n = max(self.points_per_harmonic * self.harmonics, 3 * self.harmonics + 1, 8)
        return FourierBasis(self.harmonics, n)


@dataclass
class TrimResult:
    """A trimmed steady-periodic solution.

    Attributes
    ----------
    model : RotorModel
    flight : FlightCondition
    target : WindTunnelTrim or PropulsiveTrim
    controls : dict
        ``theta0, theta1c, theta1s`` (rad) at the blade's zero-twist station.
    lambda_i : float
        Induced inflow ratio (-).
    shaft_tilt : float
        ``alpha_s`` (rad), forward positive.
    hb : HarmonicBalanceResult
    hub_mean : (6,) array
        Steady hub loads ``Fx, Fy, Fz`` (N), ``Mx, My, Mz`` (N m).
    hub : HubLoads
        Hub loads over a revolution (N/rev content; with fewer than ``N_b + 1`` harmonics
        ``hub.unavailable`` says why there is none and ``to_dict`` gives ``null``).
    root_coefficients : (2K+1, 6) array
        Fourier coefficients of one blade's root loads.
    wall_time_s : float
    """

    __repr__ = brief_repr

    model: RotorModel
    flight: FlightCondition
    target: object
    controls: dict
    lambda_i: float
    shaft_tilt: float
    hb: HarmonicBalanceResult
    hub_mean: np.ndarray
    hub: HubLoads
    root_coefficients: np.ndarray
    wall_time_s: float
    settings: TrimSettings = field(default_factory=TrimSettings)

    @property
    def thrust(self) -> float:
        """Mean hub thrust along the shaft (N)."""
        return float(self.hub_mean[2])

    def operating_point(self) -> OperatingPoint:
        """Return the trimmed operating point."""
        return OperatingPoint(
            **self.controls,
            advance_ratio=self.flight.advance_ratio,
            shaft_tilt=self.shaft_tilt,
            lambda_i=self.lambda_i,
            higher_harmonic_pitch=self.flight.hhc,
        )

    def blade_airloads(self, n_psi: int, model=None):
        """Return one blade's section loads at ``n_psi`` azimuths of the trimmed state.

        ``(psi, op, z, (F_y, F_z, M))``: the azimuths ``psi_k = 2 pi k / n_psi`` (rad), the
        operating point, the nodal kinematics and the loads per unit span
        (:meth:`RotorModel.blade_airloads`).  ``model``: another model of the same blade
        to take the loads from (e.g. other section aerodynamics); default the trim's.
        """
        model = self.model if model is None else model
        psi = 2 * np.pi * np.arange(n_psi) / n_psi
        q, qd, qdd = self.hb.samples(model.omega, psi)
        op = self.operating_point()
        return psi, op, *model.blade_airloads(q, qd, qdd, psi, op)

    def tip_deflections(self, n_points: int = 73) -> dict:
        """Tip lag ``v`` and flap ``w`` (m) and elastic twist ``phi`` (deg) over azimuth."""
        psi = np.linspace(0, 2 * np.pi, n_points)
        q, _, _ = self.hb.samples(self.model.omega, psi)
        beam = self.model.beam
        d = beam.deflections(q, [beam.length])
        return {
            "psi_deg": np.degrees(psi),
            "v_m": d["lag"][:, 0],
            "w_m": d["flap"][:, 0],
            "phi_deg": np.degrees(d["torsion"][:, 0]),
        }

    def performance(self) -> dict:
        """Shaft power and the rotor's nondimensional performance.

        ``P = -M_z Omega`` (W; the hub torque by force summation, Johnson, Helicopter
        Theory, 1980, ch. 5); ``C_T = T / (rho A (Omega R)^2)``, ``C_P = P / (rho A
        (Omega R)^3)`` with ``A = pi R^2``, over the solidity ``sigma = N_b c / (pi R)``
        (chord at 0.75 R); in hover the figure of merit ``FM = C_T^(3/2) / (sqrt(2) C_P)``,
        the ideal (momentum-theory) power over the actual (Leishman, Principles of
        Helicopter Aerodynamics, 2nd ed., eq. 2.44), ``None`` in forward flight.
        """
        m = self.model
        area = math.pi * m.radius**2
        vt = m.tip_speed
        power = -float(self.hub_mean[5]) * m.omega
        sigma = solidity(m)
        ct = self.thrust / (m.rho * area * vt**2)
        cp = power / (m.rho * area * vt**3)
        hover = self.flight.advance_ratio == 0.0
        fm = ct**1.5 / (math.sqrt(2.0) * cp) if hover and ct > 0 and cp > 0 else None
        return {"power_kW": power / 1000.0, "solidity": sigma, "C_T": ct, "C_T_over_sigma": ct / sigma,
                "C_P": cp, "C_P_over_sigma": cp / sigma, "figure_of_merit": fm}  # fmt: skip

    def to_dict(self) -> dict:
        """JSON-ready summary; every key names its unit."""
        tip = self.tip_deflections()
        m = self.hub_mean
        return {
            "rotor": self.model.rotor.name,
            "advance_ratio": self.flight.advance_ratio,
            "shaft_tilt_deg": math.degrees(self.shaft_tilt),
            "trim": self.target.kind,
            "inflow": inflow_name(self.model.inflow),
            "aero": self.model.aero_name,
            "controls_deg": {k: math.degrees(v) for k, v in self.controls.items()},
            # Prescribed, not trimmed: theta_n cos(n psi - phi_n), HART II convention.
            "higher_harmonic_pitch": [
                {
                    "harmonic_per_rev": h.harmonic,
                    "amplitude_deg": h.amplitude_deg,
                    "phase_deg": h.phase_deg,
                }
                for h in self.flight.higher_harmonic_pitch
            ],
            "inflow_ratio_induced": float(self.model.inflow.mean_induced(self.operating_point())),
            "inflow_ratio_free_stream": float(self.operating_point().free_stream_inflow),
            "thrust_N": self.thrust,
            "moments_Nm": {
                "roll_Mx": float(m[3]),
                "pitch_My": float(m[4]),
                "torque_Mz": float(m[5]),
            },
            "hub_forces_N": {"Fx": float(m[0]), "Fy": float(m[1]), "Fz": float(m[2])},
            "performance": self.performance(),
            "residual_norm": self.hb.residual_norm,
            "newton_iterations": self.hb.nit,
            "jacobian_evaluations": self.hb.njev,
            "residual_history": self.hb.history,
            "harmonics": self.settings.harmonics,
            "collocation_points": self.hb.basis.n_points,
            "wall_time_s": self.wall_time_s,
            "tip_deflection": {k: np.asarray(v).tolist() for k, v in tip.items()},
            "hub_loads_nbrev": None if self.hub.unavailable else self.hub.nbrev(),
            "hub_loads_nbrev_units": "forces N, moments N m (amplitudes)",
            "hub_loads_nbrev_unavailable": self.hub.unavailable,
            "warnings": self.warnings(),
        }

    def warnings(self) -> list[str]:
        """Return where the response leaves the model's validity range (``analyses.validity``)."""
        from .validity import deflection_warnings

        psi = np.linspace(0, 2 * np.pi, 37)
        q, _, _ = self.hb.samples(self.model.omega, psi)
        return deflection_warnings(self.model.beam, q, "trimmed response")


def flight_condition(advance_ratio, shaft_tilt_deg=0.0, higher_harmonic_pitch=()) -> FlightCondition:
    """Build a validated flight condition; a bad value raises DefinitionError naming it.

    ``higher_harmonic_pitch``: ``{"harmonic", "amplitude_deg", "phase_deg"}`` dicts.
    """
    try:
        return FlightCondition(
            advance_ratio=advance_ratio,
            shaft_tilt_deg=shaft_tilt_deg,
            higher_harmonic_pitch=list(higher_harmonic_pitch),
        )
    except ValidationError as exc:
        raise DefinitionError(
            [
                Problem(
                    ".".join(map(str, e["loc"])),
                    e.get("input"),
                    e["msg"].removeprefix("Value error, "),
                    "flight condition",
                )
                for e in exc.errors()
            ]
        ) from None


def solidity(model: RotorModel) -> float:
    """``sigma = N_b c / (pi R)`` (-), with the chord at 0.75 R."""
    order = model.station_order
    c75 = float(np.interp(0.75 * model.radius, model.beam.r[order], model.chord[order]))
    return model.n_blades * c75 / (math.pi * model.radius)


def stall_limit(model: RotorModel, advance_ratio: float) -> dict:
    """Blade-element estimate of the highest ``C_T / sigma`` the blade reaches before stall.

    With the section lift coefficient at its maximum ``c_l,max`` everywhere on a
    rectangular blade, ``C_T / sigma = c_l,max / 6 (1 + 3 mu^2 / 2)`` (Leishman,
    Principles of Helicopter Aerodynamics, 2nd ed., ch. 3 and 5: ``C_T / sigma = C_L / 6``
    in hover, the mean dynamic pressure rising by ``3 mu^2 / 2``).  ``c_l,max`` is the
    airfoils' largest lift coefficient at M = 0.3 over 0-30 deg.  An estimate, not a bound
    (twist, tip loss and the retreating side lower the real limit; compressibility raises
    the analytic airfoils' lift): used to explain a trim that fails, never to refuse one.
    """
    alpha = np.radians(np.linspace(0.0, 30.0, 301))
    cl_max = max(float(np.max(np.real(foil.coefficients(alpha, np.full_like(alpha, 0.3))[0])))
                 for _, foil in model._airfoils)  # fmt: skip
    return {"cl_max": cl_max,
            "ct_sigma": cl_max / 6.0 * (1.0 + 1.5 * advance_ratio**2)}  # fmt: skip


def check_hhc_harmonics(flight: FlightCondition, harmonics: int) -> None:
    """Refuse a prescribed pitch harmonic ``n`` the harmonic balance cannot carry (``n > H``).

    Raises
    ------
    DefinitionError
        Naming ``flight.higher_harmonic_pitch[i].harmonic``, its value and the range.
    """
    problems = hhc_harmonic_problems(
        flight, harmonics, "flight", "TrimSettings.harmonics", "flight condition"
    )
    if problems:
        raise DefinitionError(problems)


def trim(
    rotor: RotorDefinition,
    flight: FlightCondition,
    target: WindTunnelTrim | PropulsiveTrim,
    structure: StructureSettings | None = None,
    aero: AeroSettings | None = None,
    inflow=None,
    settings: TrimSettings | None = None,
    progress=None,
    model: RotorModel | None = None,
    start: TrimResult | None = None,
) -> TrimResult:
    """Trim the rotor and return the periodic solution, controls and hub loads.

    ``start``, a trim of the same rotor with the same settings (another inflow, say),
    gives the initial controls and blade response instead of the closed-form guess: the
    free-wake coupling re-trims from the previous solution this way.

    Raises
    ------
    ConvergenceError
        When Newton fails (with the residual history and last iterate), or the target
        thrust is out of the rotor's reach (the controls run away).
    """
    t_start = time.perf_counter()
    settings = settings or TrimSettings()
    check_hhc_harmonics(flight, settings.harmonics)
    if model is None:
        kw = {"structure": structure or StructureSettings(), "aero": aero or AeroSettings()}
        if inflow is not None:
            kw["inflow"] = inflow
        model = RotorModel(rotor, **kw)
    basis = settings.basis()
    psi = basis.psi
    mu = flight.advance_ratio
    propulsive = isinstance(target, PropulsiveTrim)
    momentum = model.inflow.uses_momentum
    names = (
        ["theta0", "theta1c", "theta1s"]
        + (["lambda_i"] if momentum else [])
        + (["shaft_tilt"] if propulsive else [])
    )
    R, Om, rho, Nb = model.radius, model.omega, model.rho, model.n_blades
    area = math.pi * R * R
    ct_scale = rho * area * (Om * R) ** 2
    t_ref = target.thrust if not propulsive else target.weight
    m_ref = t_ref * R

    # The higher-harmonic pitch is prescribed: in every operating point, never an unknown.
    base = OperatingPoint(advance_ratio=mu, shaft_tilt=flight.shaft_tilt,
                          higher_harmonic_pitch=flight.hhc)  # fmt: skip

    def op_of(pc):
        return base.replace(**{name: pc[..., k] for k, name in enumerate(names)})

    def residual(x, xd, xdd, pc):
        return model.residual(x, xd, xdd, psi, op_of(pc))

    def jacobians(x, xd, xdd, pc):
        return model.jacobians(x, xd, xdd, psi, op_of(pc))

    def g(x, xd, xdd, pc):
        op = op_of(pc[..., None, :])
        root = model.root_loads(x, xd, xdd, psi, op)
        return equations(mean_hub_loads(root, psi, model.beam.root, Nb), pc)

    # d(mean hub loads)/d(root loads at psi_k): linear, N_b / N times the rotation.
    hub_of_root = np.stack(
        [to_hub(np.tile(np.eye(6)[c], (psi.size, 1)), psi, model.beam.root) for c in range(6)],
        axis=-1,
    ) * (Nb / psi.size)  # (N, 6 hub, 6 root)

    def g_jacobian(x, xd, xdd, pc):
        op = op_of(pc[..., None, :])
        root = model.root_loads(x, xd, xdd, psi, op)
        hub = mean_hub_loads(root, psi, model.beam.root, Nb)
        dg_dhub = (
            equations(hub[None, :] + 1j * 1e-30 * np.eye(6), pc[None, :]).imag / 1e-30
        ).T  # (n_eq, 6)
        dj = model.root_load_jacobians(x, xd, xdd, psi, op)
        chain = np.einsum("gh,khr->gkr", dg_dhub, hub_of_root)  # (n_eq, N, 6 root)
        return tuple(np.einsum("gkr,kri->gki", chain, dj[w]) for w in ("q", "qd", "qdd"))

    def equations(hub, pc):
        eqs = []
        if propulsive:
            a_s = pc[..., names.index("shaft_tilt")]
            vert = hub[..., 0] * np.sin(a_s) + hub[..., 2] * np.cos(a_s)
            speed = mu * Om * R / np.cos(a_s)
            drag = 0.5 * rho * speed**2 * target.flat_plate_area
            horiz = hub[..., 0] * np.cos(a_s) - hub[..., 2] * np.sin(a_s) + drag
            eqs += [
                (vert - target.weight) / t_ref,
                horiz / t_ref,
                hub[..., 3] / m_ref,
                hub[..., 4] / m_ref,
            ]
        else:
            eqs += [
                (hub[..., 2] - target.thrust) / t_ref,
                (hub[..., 3] - target.roll_moment) / m_ref,
                (hub[..., 4] - target.pitch_moment) / m_ref,
            ]
        if momentum:
            op = op_of(pc)
            li, lam = op.lambda_i, op.uniform_inflow
            ct = hub[..., 2] / ct_scale
            eqs.append((2 * li * np.sqrt(mu * mu + lam * lam) - ct) / (t_ref / ct_scale))
        return np.stack(eqs, axis=-1)

    warm = start is not None and start.hb.basis.n_points == basis.n_points
    if warm:
        guess = start.operating_point()
        if momentum and not start.model.inflow.uses_momentum:
            guess = guess.replace(
                lambda_i=initial_guess(model, flight, target, names)[names.index("lambda_i")]
            )
        p0 = [getattr(guess, n) for n in names]
    else:
        p0 = initial_guess(model, flight, target, names)
    zero = np.zeros((basis.n_points, model.n_states))
    op0 = op_of(np.asarray(p0)[None, :])
    k0 = model.jacobians(zero, zero, zero, psi, op0, wrt=("q",))["q"]
    row_scale = np.abs(np.einsum("kii->ki", k0)).mean(axis=0)

    # Blade response at the guessed controls first: the coupled Newton then starts from a
    # deformed blade whose hub moments are near their trimmed size.
    p_fixed = np.asarray(p0, float)
    response = (
        start.hb
        if warm
        else solve_harmonic_balance(
            lambda x, xd, xdd, pc: residual(
                x, xd, xdd, np.broadcast_to(p_fixed, (*pc.shape[:-1], p_fixed.size))
            ),
            lambda x, xd, xdd, pc: jacobians(x, xd, xdd, p_fixed[None, :]),
            basis,
            Om,
            model.n_states,
            row_scale=row_scale,
            tol=1e-8,
            max_iter=settings.max_iter,
        )
    )
    try:
        hb = solve_harmonic_balance(
            residual,
            jacobians,
            basis,
            Om,
            model.n_states,
            q0=response.coefficients,
            p0=p0,
            extra=ExtraEquations(len(names), g, g_jacobian),
            row_scale=row_scale,
            tol=settings.tol,
            max_iter=settings.max_iter,
            progress=progress,
            max_parameter_step=[_MAX_STEP[n] for n in names],
            jacobian0=start.hb.jacobian if warm else None,
        )
    except ConvergenceError as exc:
        why = _thrust_reach(model, flight, target)
        if why is None:
            raise
        raise ConvergenceError(f"{str(exc).split(' (residual history')[0]}; {why}",
                               exc.residual_history, exc.last_iterate) from None  # fmt: skip
    p = hb.parameters
    if abs(p[0]) > math.radians(35) or not np.all(np.isfinite(p)):
        why = _thrust_reach(model, flight, target)
        raise ConvergenceError(
            f"trim converged to an unphysical collective of {math.degrees(p[0]):.1f} deg: the target "
            f"is beyond what the rotor can reach{'' if why is None else '; ' + why}",
            hb.history,
            p,
        )
    x, xd, xdd = hb.samples(Om)
    op = op_of(p[None, :]).real()
    root = model.root_loads(x, xd, xdd, psi, op)
    hub_mean = mean_hub_loads(root, psi, model.beam.root, Nb)
    n_root = min(2 * settings.harmonics, basis.n_points // 2 - 1)
    root_coef = harmonics(root, n_root, axis=0)
    hub = hub_loads_from_root(root_coef, model.beam.root, Nb)
    hub = dataclasses.replace(hub, unavailable=nbrev_unavailable(settings.harmonics, Nb))
    controls = op.controls
    return TrimResult(
        model=model,
        flight=flight,
        target=target,
        controls=controls,
        lambda_i=op.lambda_i,
        shaft_tilt=op.shaft_tilt,
        hb=hb,
        hub_mean=hub_mean,
        hub=hub,
        root_coefficients=root_coef,
        wall_time_s=time.perf_counter() - t_start,
        settings=settings,
    )


def _thrust_reach(model: RotorModel, flight: FlightCondition, target) -> str | None:
    """Say, in the rotor's terms, that the target thrust is above the blade's stall limit."""
    thrust = getattr(target, "thrust", None) or getattr(target, "weight", None)
    if thrust is None:
        return None
    ct_sigma = thrust / (model.rho * math.pi * model.radius**2 * model.tip_speed**2) / solidity(model)
    limit = stall_limit(model, flight.advance_ratio)
    if ct_sigma <= 0.9 * limit["ct_sigma"]:
        return None
    return (f"the thrust {thrust:.0f} N is C_T/sigma = {ct_sigma:.3f}, "
            f"{'above' if ct_sigma > limit['ct_sigma'] else 'near'} the blade-element stall "
            f"limit c_l,max/6 (1 + 3 mu^2/2) = {limit['ct_sigma']:.3f} of this blade (c_l,max "
            f"{limit['cl_max']:.2f}): the rotor probably cannot reach it; lower the thrust or "
            "raise the rotor speed")  # fmt: skip


def initial_guess(model: RotorModel, flight: FlightCondition, target, names) -> list:
    """Rigid-blade closed form (Johnson 1980, sec. 5-2) with zero first-harmonic flapping.

    The coning uses the blade's first rotating flap frequency (an equivalent hinge
    spring), so hingeless and articulated rotors get their own lateral cyclic guess.

    With ``theta = theta_r + theta_tw x`` (``theta_r`` the root value), uniform inflow:

        C_T / (sigma a) = 1/2 [theta_r/3 (1 + 3 mu^2/2) + theta_tw/4 (1 + mu^2) + mu theta1s/2 - lambda/2]
        beta1c + theta1s = -8/3 mu [theta_r + 3/4 theta_tw - 3/4 lambda + 3/4 mu theta1s] / (1 - mu^2/2)
        beta1s - theta1c = -4/3 mu beta0 / (1 + mu^2/2)

    solved with ``beta1c = beta1s = 0`` and momentum inflow.
    """
    rotor = model.rotor
    R, Om = model.radius, model.omega
    mu = flight.advance_ratio
    a_s = flight.shaft_tilt
    sigma = (
        model.n_blades
        * float(
            np.interp(0.75 * R, [rotor.to_m(s) for s in rotor.blade.stations], rotor.blade.chord)
        )
        / (math.pi * R)
    )
    from .describe import describe_rotor

    desc = describe_rotor(rotor)
    a = desc.reference_lift_slope_per_rad
    gamma = desc.lock_number
    stations = np.array([rotor.to_m(s) for s in rotor.blade.stations]) / R
    twist = np.radians(rotor.blade.twist_deg or [0.0] * stations.size)
    tw_slope, tw_root = np.polyfit(stations, twist, 1)  # theta_tw per unit x, value at x = 0
    thrust = target.weight if isinstance(target, PropulsiveTrim) else target.thrust
    ct = thrust / (model.rho * math.pi * R * R * (Om * R) ** 2)
    li = math.sqrt(ct / 2)
    nu2 = rotating_modes(model.beam, n_modes=4).frequencies_per_rev("flap")[0] ** 2
    theta_r, t1s, t1c = 0.1, 0.0, 0.0
    op = OperatingPoint(advance_ratio=mu, shaft_tilt=a_s)
    for _ in range(200):
        if model.inflow.uses_momentum:
            li = ct / (2 * math.sqrt(mu * mu + op.replace(lambda_i=li).uniform_inflow ** 2))
            op = op.replace(lambda_i=li)
        else:
            op = op.replace(lambda_i=model.inflow.mean_induced(op))
        lam = op.uniform_inflow
        theta_r = (
            (2 * ct / (sigma * a) - tw_slope / 4 * (1 + mu * mu) - mu * t1s / 2 + lam / 2)
            * 3
            / (1 + 1.5 * mu * mu)
        )
        t1s = (
            -8 / 3 * mu * (theta_r + 0.75 * tw_slope - 0.75 * lam) / (1 - mu * mu / 2 + 2 * mu * mu)
        )
        # Coning of a blade with flap frequency nu (an equivalent spring about the precone):
        # beta0 = (gamma M_0 + (nu^2 - 1) beta_pc) / nu^2 (Johnson 1980, sec. 9-4).
        aero = gamma * (
            theta_r / 8 * (1 + mu * mu)
            + tw_slope / 10 * (1 + 5 * mu * mu / 6)
            + mu * t1s / 6
            - lam / 6
        )
        beta0 = (aero + (nu2 - 1) * model.beam.precone) / nu2
        t1c = 4 / 3 * mu * beta0 / (1 + mu * mu / 2)
    guess = {
        "theta0": theta_r - tw_root,
        "theta1c": t1c,
        "theta1s": t1s,
        "lambda_i": li,
        "shaft_tilt": a_s,
    }
    return [guess[n] for n in names]
