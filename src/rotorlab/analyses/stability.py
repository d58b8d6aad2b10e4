"""Aeroelastic stability about the trimmed periodic solution.

The blade residual is linearized about the converged harmonic-balance solution (inflow
frozen, as in the seed) with the same exact linearization the harmonic balance uses:
``M(psi) dq'' + C(psi) dq' + K(psi) dq = 0``.  Two analyses consume it:

- Floquet theory on the single blade (identical blades, rigid hub: the blades decouple);
  in hover the system is time-invariant, detected, and one eigenproblem replaces it;
- multiblade coordinates: the rotor's fixed-frame system, averaged over azimuth
  (the constant-coefficient approximation), and one eigenanalysis.

Frequencies of Floquet exponents are known only modulo 1/rev; each is put on the branch
of the constant-coefficient (azimuth-averaged) blade mode it is paired with, one to one,
by real part, frequency modulo 1/rev and eigenvector (:func:`_resolve_by_assignment`).
Labels ("lag 1", "torsion 1", ...) are those of the in-vacuo rotating mode (at the
trimmed collective) with the largest modal assurance criterion, so an aeroelastic mode
is named after the structural mode it grows from.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field

import numpy as np
from scipy.linalg import expm
from scipy.optimize import linear_sum_assignment

from ..reprs import brief_repr
from ..solvers.eigen import mixed_eigen, quadratic_eigen, slowed, track_first_order_roots
from ..solvers.eigen import state_matrices as _mixed_state_matrices
from ..solvers.floquet import RK4, FloquetResult, Magnus, floquet_from_monodromy
from ..solvers.fourier import FourierBasis, harmonics
from ..solvers.mbc import averaged_fixed_frame, coordinate_names
from ..threads import single_blas_thread
from .modes import rotating_modes
from .trim import TrimResult


@dataclass(frozen=True)
class StabilitySettings:
    """Numerical settings.

    Attributes
    ----------
    integrator : Magnus or RK4
        Integrator of the Floquet transition matrix (``rotorlab.solvers.floquet``).
        Default: the sixth-order Magnus method, 128 steps per revolution (docs/stability.md,
        "Cost"); ``RK4()`` is the stiff-limited reference (64 steps per period of the
        fastest mode, 3654 to 3780 per revolution for the bundled rotors).
    mbc_points : int
        Azimuths at which the periodic matrices are evaluated (Fourier-interpolated to the
        integrator's nodes) and averaged for the constant-coefficient systems (MBC: a
        multiple of the number of blades is used).
    exact_coefficients : bool
        Floquet: evaluate the periodic matrices at the integrator's own nodes instead of
        interpolating them from the ``mbc_points`` grid.  The band-limited interpolant
        misses the jumps of the damping matrix where reverse flow reaches the airload
        stations: 1.7e-4 relative on the real parts at mu = 0.25, 7.7e-3 at mu = 0.4
        (docs/stability.md).  Exact costs one linearization per node (384 for 128 Magnus
        steps, about 0.2 s for the bundled rotors, against 32).
    """

    integrator: Magnus | RK4 = field(default_factory=Magnus)
    mbc_points: int = 32
    exact_coefficients: bool = False

    def __post_init__(self):
        if not isinstance(self.integrator, Magnus | RK4):
            raise TypeError(
                f"StabilitySettings.integrator must be Magnus(...) or RK4(...), "
                f"got {self.integrator!r}"
            )


@dataclass(frozen=True)
class StabilityMode:
    """One aeroelastic mode.

    Attributes
    ----------
    label : {"flap", "lag", "torsion"}
    order : int
    mbc : str
        Multiblade coordinate (MBC method) or ``"blade"`` (Floquet).
    frequency_per_rev : float
        Damped frequency / Omega (-).
    frequency_hz : float
    real_part_per_rev : float
        Real part of the exponent / Omega (-); negative is stable.
    real_part_per_s : float
        Real part of the exponent (1/s).
    damping_ratio : float
        ``-sigma / |eta|`` (-).
    """

    label: str
    order: int
    mbc: str
    frequency_per_rev: float
    frequency_hz: float
    real_part_per_rev: float
    real_part_per_s: float
    damping_ratio: float

    def to_dict(self) -> dict:
        """JSON-ready (units in the names)."""
        return {k: getattr(self, k) for k in self.__dataclass_fields__}


@dataclass
class StabilityResult:
    """Modes sorted from least to most damped (by the real part of the exponent)."""

    __repr__ = brief_repr

    rotor_name: str
    method: str
    advance_ratio: float
    omega_rad_s: float
    time_invariant: bool
    modes: list
    wall_time_s: float
    extra: dict = field(default_factory=dict)

    def lowest(self, k: int = 3) -> list:
        """Return the ``k`` least damped modes."""
        return self.modes[:k]

    def to_dict(self) -> dict:
        """JSON-ready summary."""
        return {
            "rotor": self.rotor_name,
            "method": self.method,
            "advance_ratio": self.advance_ratio,
            "omega_rad_s": self.omega_rad_s,
            "time_invariant": self.time_invariant,
            "wall_time_s": self.wall_time_s,
            "modes": [m.to_dict() for m in self.modes],
            **self.extra,
        }


@dataclass(frozen=True)
class PeriodicState:
    """What stability linearizes about: a model, its operating point, a periodic solution.

    Attributes
    ----------
    model : RotorModel
    op : dict
        Operating point (``rotorlab.model``).
    hb : HarmonicBalanceResult
        The periodic solution.
    advance_ratio : float
    """

    model: object
    op: dict
    hb: object
    advance_ratio: float

    @classmethod
    def from_trim(cls, trim_result: TrimResult) -> PeriodicState:
        """Build the state of a trimmed solution."""
        return cls(
            trim_result.model,
            trim_result.operating_point(),
            trim_result.hb,
            trim_result.flight.advance_ratio,
        )


def periodic_matrices(state, psi):
    """``M, C, K`` of the perturbation equations at azimuths ``psi`` (inflow frozen)."""
    state = state if isinstance(state, PeriodicState) else PeriodicState.from_trim(state)
    model = state.model
    x, xd, xdd = state.hb.samples(model.omega, psi)
    J = model.jacobians(x, xd, xdd, np.asarray(psi), state.op)
    return J["qdd"], J["qd"], J["q"]


def state_matrices(M, C, K, first=None):
    """First-order ``A`` for each azimuth: ``[[0, I], [-M^-1 K, -M^-1 C]]`` without lag states.

    ``first``: the first-order unknowns (``RotorModel.first_order``), whose states follow
    the modal coordinates and their rates (:func:`rotorlab.solvers.eigen.state_matrices`).
    """
    if first is not None and np.any(first):
        return _mixed_state_matrices(M, C, K, first)
    n = M.shape[-1]
    top = np.concatenate([np.zeros_like(M), np.broadcast_to(np.eye(n), M.shape)], axis=-1)
    bottom = -np.linalg.solve(M, np.concatenate([K, C], axis=-1))  # one factorization
    return np.concatenate([top, bottom], axis=-2)


def stability(
    trim_result,
    method: str = "floquet",
    settings: StabilitySettings | None = None,
    dynamic_inflow=None,
):
    """Aeroelastic modes about a trimmed solution.

    With aerodynamic lag states (``IndicialGreenberg``) the linearized system is of mixed
    order; its roots that belong to the lag states (followed from fast lag equations,
    :func:`rotorlab.solvers.eigen.track_first_order_roots`) are not modes of the blade
    and are left out, their count (conjugates included: one per lag state) in
    ``extra["lag_state_roots"]``.

    Parameters
    ----------
    trim_result : TrimResult or PeriodicState
    method : {"floquet", "mbc"}
    settings : StabilitySettings, optional
    dynamic_inflow : PittPeters or IdentifiedInflow, optional
        Couple three-state dynamic inflow into the multiblade system (``method="mbc"``):
        Pitt-Peters', or with gains identified from the free wake
        (``rotorlab.analyses.freewake.identify_inflow_gains``); default: inflow frozen,
        as the seed.
    """
    # Every matrix here is small (a blade's modes and lag states: under a few hundred):
    # BLAS threads only contend, most in the lag states' matrix exponentials (scipy's and
    # numpy's own OpenBLAS each spin their threads; benchmarks/bench_blas_threads.py
    # --expm: 10-12 times slower on two loaded cores than on one thread).
    with single_blas_thread():
        return _stability(trim_result, method, settings, dynamic_inflow)


def _stability(trim_result, method, settings, dynamic_inflow):
    """:func:`stability` (its docstring), BLAS on the caller's threads."""
    if dynamic_inflow is not None and method != "mbc":
        raise ValueError("dynamic inflow is coupled in the multiblade system: use method='mbc'")
    state = (
        trim_result
        if isinstance(trim_result, PeriodicState)
        else PeriodicState.from_trim(trim_result)
    )
    trim_result = state
    if method not in ("floquet", "mbc"):
        raise ValueError(f"method must be 'floquet' or 'mbc', got {method!r}")
    settings = settings or StabilitySettings()
    t0 = time.perf_counter()
    model = trim_result.model
    om = model.omega
    n = model.beam.n_dof
    ns = model.n_states
    first = model.first_order if model.lag is not None else None
    # Azimuth-averaged (constant-coefficient) blade system: frequencies and labels.
    grid = 2 * np.pi * np.arange(settings.mbc_points) / settings.mbc_points
    Mg, Cg, Kg = periodic_matrices(trim_result, grid)
    Mbar, Cbar, Kbar = Mg.mean(0), Cg.mean(0), Kg.mean(0)
    Mfull, Mbar = Mbar, Mbar[:n, :n]  # the modal block weighs the mode shapes
    variation = max(
        np.abs(Kg - Kbar).max() / np.abs(Kbar).max(),
        np.abs(Cg - Cbar).max() / max(np.abs(Cbar).max(), 1e-300),
    )
    invariant = variation < 1e-9
    vac = rotating_modes(model.beam, omega=om, theta_c=float(np.real(state.op.theta0)))
    vac_vecs = vac.vectors
    vac_norm = np.real(np.einsum("ik,ij,jk->k", vac_vecs.conj(), Mbar, vac_vecs))
    vac_labels = [(m.label, m.order) for m in vac.modes]

    def energy_label(xs, mass):
        # One-to-one assignment maximizing the total MAC: a heavily coupled mode (the
        # aeroelastic torsion mode carries flap motion) still gets the structural mode
        # it grows from, once the clearly flap-like mode has taken the flap label.
        X = np.stack(xs, axis=1)
        mac = np.abs(vac_vecs.conj().T @ mass @ X) ** 2 / (
            vac_norm[:, None] * np.real(np.einsum("ik,ij,jk->k", X.conj(), mass, X))[None, :]
        )
        # Cyclic groups hold two modes per blade mode; modes beyond whole multiples (a
        # pair locked to a harmonic: two real multipliers) take their best match below.
        reps = max(1, X.shape[1] // mac.shape[0])
        rows, cols = linear_sum_assignment(-np.tile(mac, (reps, 1)))
        out = [None] * X.shape[1]
        for r, c in zip(rows, cols, strict=True):
            out[c] = vac_labels[r % mac.shape[0]]
        for c in range(X.shape[1]):  # more modes than structural ones: best match
            if out[c] is None:
                out[c] = vac_labels[int(np.argmax(mac[:, c]))]
        return out

    if method == "floquet":
        if settings.exact_coefficients:  # the periodic matrices at the integrator's nodes

            def coefficients(psi):
                return periodic_matrices(state, psi)

        else:
            coefficients = _interpolant(Mg, Cg, Kg)
        extra = {}
        if first is not None:
            avg = mixed_eigen(Mfull, Cbar, Kbar, first)
            extra["lag_state_roots"] = int(np.count_nonzero(first))
            if invariant:
                keep = ~avg.first_order_root
                entries = [(avg.eigenvalues[k], avg.vectors[:n, k]) for k in np.flatnonzero(keep)]
            else:
                entries, steps = _floquet_with_lag_states(
                    coefficients, settings, avg, (Mfull, Cbar, Kbar), first, om, n, Mbar
                )
        else:
            avg = quadratic_eigen(Mbar, Cbar, Kbar)
            if invariant:
                eta, vecs = avg.eigenvalues, avg.vectors
                entries = [(eta[k], vecs[:, k]) for k in range(eta.size)]
            else:
                fastest = np.abs(avg.eigenvalues).max() / om  # cycles per rev

                def A(t):  # first-order system matrices at times t (s)
                    return state_matrices(*coefficients(om * np.asarray(t)))

                period = 2 * np.pi / om
                phi, steps = settings.integrator.monodromy(A, period, fastest)
                fl = floquet_from_monodromy(phi, period)
                entries = _resolve_by_assignment(fl, avg, om, Mbar, n)
        modes = _modes(entries, om, Mbar, energy_label, "blade")
        if not invariant:
            extra.update(floquet_integrator=settings.integrator.name, floquet_steps_per_rev=steps,
                         floquet_coefficients="exact" if settings.exact_coefficients
                         else "interpolated")  # fmt: skip
    else:
        nb = model.n_blades
        pts = settings.mbc_points + (-settings.mbc_points) % nb
        grid = 2 * np.pi * np.arange(pts) / pts
        Mg, Cg, Kg = periodic_matrices(trim_result, grid)
        MF, CF, KF = averaged_fixed_frame(Mg, Cg, Kg, grid, nb, om)
        names = coordinate_names(nb)
        if dynamic_inflow is not None:
            lam_all, vec_all, inflow_modes = _with_dynamic_inflow(
                state, dynamic_inflow, grid, MF, CF, KF, names
            )
        elif first is not None:
            lam_all, vec_all, lag_flags = _blockwise_eigen(MF, CF, KF, names, ns, first)
            lam_all, vec_all = lam_all[~lag_flags], vec_all[:, ~lag_flags]
        else:
            lam_all, vec_all = _blockwise_eigen(MF, CF, KF, names, n)
        if first is not None:  # the modal part of each coordinate's vector
            vec_all = vec_all.reshape(len(names), ns, -1)[:, :n].reshape(len(names) * n, -1)
        entries, whirl = [], []
        for k in range(lam_all.size):
            if dynamic_inflow is not None and inflow_modes[k]:
                continue
            v = vec_all[:, k].reshape(len(names), n)
            share = np.abs(np.einsum("ji,ik,jk->j", v.conj(), Mbar, v))
            j = int(np.argmax(share))
            group = names[j].rstrip("cs") if names[j].startswith("cyclic") else names[j]
            entries.append((lam_all[k], v[j], group.strip()))
            whirl.append(_whirl(lam_all[k], v, names, group.strip()))
        entries = _name_cyclic_branches(entries, whirl, om)
        modes = _modes(entries, om, Mbar, energy_label, None)
        extra = {"mbc_coordinates": names, "dynamic_inflow": dynamic_inflow is not None}
        if first is not None:
            extra["lag_state_roots"] = int(np.count_nonzero(first)) * nb
        if dynamic_inflow is not None:
            extra["inflow_modes"] = [
                {"frequency_per_rev": abs(lam_all[k].imag) / om, "real_part_per_s": lam_all[k].real}
                for k in range(lam_all.size)
                if inflow_modes[k] and lam_all[k].imag >= 0
            ]
            extra["inflow_model"] = type(dynamic_inflow).__name__
            if hasattr(dynamic_inflow, "gains"):
                extra["inflow_gains"] = [list(row) for row in dynamic_inflow.gains]
                extra["inflow_gains_source"] = dynamic_inflow.source
    return StabilityResult(
        rotor_name=model.rotor.name,
        method=method,
        advance_ratio=state.advance_ratio,
        omega_rad_s=om,
        time_invariant=bool(invariant),
        modes=modes,
        wall_time_s=time.perf_counter() - t0,
        extra=extra,
    )


def _with_dynamic_inflow(state, model_choice, grid, MF, CF, KF, names):
    """Fixed-frame rotor + Pitt-Peters inflow: eigenvalues, blade-part vectors, inflow flags.

    Blade equations ``M_F Q'' + C_F Q' + K_F Q + E l = 0`` (``E`` the averaged
    sensitivity of the blade residual to the inflow states), inflow equations
    ``M_I l' / Omega + L^-1 l = G_q Q + G_qd Q' + G_qdd Q'' + G_l l`` (``G`` the averaged
    sensitivities of the disk airloads ``[C_T, C_c, C_s]``).
    """
    model, op = state.model, state.op
    om, nb, n = model.omega, model.n_blades, model.n_states
    R, rho = model.radius, model.rho
    x, xd, xdd = state.hb.samples(om, grid)
    S = grid.size
    h = 1e-30
    # d(blade residual)/d(inflow state) and d(disk airloads)/d(inflow state), per azimuth.
    B = np.zeros((S, n, 3))
    D = np.zeros((S, 2, 3))
    for k in range(3):
        dl = [0.0, 0.0, 0.0]
        dl[k] = 1j * h
        opk = op.replace(dlambda=tuple(dl))
        B[:, :, k] = model.residual(x, xd, xdd, grid, opk).imag / h
        D[:, :, k] = model.disk_airloads(x, xd, xdd, grid, opk).imag / h
    J = model.disk_airload_jacobians(x, xd, xdd, grid, op)
    scale = np.array([rho * np.pi * R**2 * (om * R) ** 2, rho * np.pi * R**3 * (om * R) ** 2])
    shift = S // nb
    NQ = nb * n
    E = np.zeros((NQ, 3))
    G = {w: np.zeros((3, NQ)) for w in ("q", "qd", "qdd")}
    G_l = np.zeros((3, 3))
    from ..solvers.mbc import transform

    for k in range(S):
        T, T1, T2 = transform(grid[k], nb, om)
        Tinv = np.linalg.inv(np.kron(T, np.eye(n)))
        idx = [(k + m * shift) % S for m in range(nb)]
        E += Tinv @ np.concatenate([B[i] for i in idx], axis=0)
        for m, i in enumerate(idx):
            pm = grid[k] + 2 * np.pi * m / nb
            weights = np.array(
                [[1.0 / scale[0], 0.0], [0.0, np.cos(pm) / scale[1]], [0.0, np.sin(pm) / scale[1]]]
            )
            rows = {w: weights @ J[w][i] for w in ("q", "qd", "qdd")}  # (3, n)
            tm, t1m, t2m = T[m], T1[m], T2[m]  # this blade's row of T and its rates
            G["q"] += np.kron(tm, rows["q"]) + np.kron(t1m, rows["qd"]) + np.kron(t2m, rows["qdd"])
            G["qd"] += np.kron(tm, rows["qd"]) + 2 * np.kron(t1m, rows["qdd"])
            G["qdd"] += np.kron(tm, rows["qdd"])
            G_l += weights @ D[i]
    E /= S
    G = {w: g / S for w, g in G.items()}
    G_l /= S
    MI, L = model_choice.matrices(
        float(op.advance_ratio), float(np.real(op.uniform_inflow)), float(np.real(op.lambda_i))
    )
    Linv = np.linalg.inv(L)
    # Rotor states Y = [Q_2, Q_2', Q_1] (second-order coordinates, their rates, first-order
    # ones: the lag states, none with quasi-steady sections) and the highest derivatives
    # H = [Q_2'', Q_1'] = -E_b^-1 (K_F Q + C_F,2 Q_2' + E l),  E_b = [M_F,2, C_F,1].
    first = np.tile(model.first_order, nb)
    two = ~first
    n2, n1 = int(two.sum()), int(first.sum())
    E_b = np.concatenate([MF[:, two], CF[:, first]], axis=1)
    rhs = np.concatenate([KF[:, two], CF[:, two], KF[:, first], E], axis=1)
    h = -np.linalg.solve(E_b, rhs)  # columns: Q_2, Q_2', Q_1, l
    # l' = Omega M_I^-1 [-L^-1 l + G_q Q + G_qd Q' + G_qdd Q'' + G_l l]; the disk airloads
    # depend on the lag states, not on their rates, so G_qd's and G_qdd's lag columns vanish.
    G_y = np.concatenate([G["q"][:, two], G["qd"][:, two], G["q"][:, first]], axis=1)
    G_h = np.concatenate([G["qdd"][:, two], G["qd"][:, first]], axis=1)
    ny = 2 * n2 + n1
    MIi = np.linalg.inv(MI) * om
    l_y = MIi @ (G_y + G_h @ h[:, :ny])
    ll = MIi @ (-Linv + G_l + G_h @ h[:, ny:])
    top = np.zeros((n2, ny + 3))
    top[:, n2 : 2 * n2] = np.eye(n2)
    A = np.block([[top], [h], [l_y, ll]])
    w, V = np.linalg.eig(A)
    # Which roots are the inflow's?  Match (optimal assignment, distance in the complex
    # plane) the coupled roots to the uncoupled ones: the frozen-inflow rotor and the
    # inflow states alone.  With lag states, theirs are flagged on the frozen-inflow rotor
    # (continuation, ``track_first_order_roots``) and carried over the same way.
    lam_b = np.linalg.eigvals(A[:ny, :ny])
    lag_b = np.zeros(lam_b.size, bool)
    if n1:

        def spectrum(factor):
            return np.linalg.eig(state_matrices(MF, slowed(CF, first, factor), KF, first))

        lag_b, lam_b, _ = track_first_order_roots(spectrum, n1, lambda v: v.real)
    uncoupled = np.concatenate([lam_b, np.linalg.eigvals(ll)])
    kind = np.concatenate([np.where(lag_b, 2, 0), np.ones(3, int)])  # 0 blade, 1 inflow, 2 lag
    rows, cols = linear_sum_assignment(np.abs(w[:, None] - uncoupled[None, :]))
    kind_all = np.zeros(w.size, int)
    kind_all[rows] = kind[cols]
    keep = (w.imag >= -1e-9 * max(1.0, np.abs(w).max())) & (kind_all != 2)
    x = np.zeros((NQ, w.size), dtype=complex)  # the coordinates [Q_2, Q_1] of each vector
    x[two] = V[:n2]
    x[first] = V[2 * n2 : ny]
    return w[keep], x[:, keep], kind_all[keep] == 1


def _floquet_with_lag_states(coefficients, settings, avg, averaged, first, om, n, Mbar):
    """Floquet modes of a blade with lag states, the lag-state roots left out.

    ``coefficients(psi) -> (M, C, K)``.  The lag-state multipliers are followed from where
    the lag equations are made fast (their rates' columns of ``C`` scaled down,
    :func:`rotorlab.solvers.eigen.track_first_order_roots`: there they are the smallest
    multipliers, about 0); the others are the blade's, each exponent on the 1/rev branch of
    the averaged mode (``avg``, lag roots flagged) it is paired with
    (:func:`_resolve_by_assignment`).  Along the path
    (factors below 1) the monodromies are products of midpoint exponentials, which no
    stiffness upsets; the last one is the integrator's.  The path starts
    where the slowest lag root, scaled as ``1/factor``, decays 25 e-folds per revolution
    faster than the most damped blade mode of the averaged system (at most 0.05, at
    least 1e-3): there the lag multipliers are the smallest by a factor ``e^-25``
    whatever the blade (an inboard node at small radius has a slow lag root).  The last
    monodromy takes the steps the fastest averaged root needs (``averaged``: the
    azimuth-averaged ``M, C, K``).  Returns the entries and the steps per revolution.
    """
    period = 2 * np.pi / om
    M0, C0, K0 = averaged
    rate = -avg.eigenvalues.real
    slowest_lag = rate[avg.first_order_root].min()
    fastest_blade = max(rate[~avg.first_order_root].max(), 0.0)
    start = float(np.clip(slowest_lag / (fastest_blade + 25.0 / period), 1e-3, 0.05))
    steps = {}

    def spectrum(factor):
        def A(t):
            M, C, K = coefficients(om * np.asarray(t))
            return state_matrices(M, slowed(C, first, factor), K, first)

        if factor < 1.0:
            # Only the pairing needs these: the exponential midpoint rule, stable and exact
            # for constant A whatever the stiffness, on the integrator's base steps (64
            # paired a wide-chord blade's flap root with a lag root: its eigenvectors
            # drifted from the last, accurate monodromy's).
            n_mid = settings.integrator.steps
            h = period / n_mid
            t = (np.arange(n_mid) + 0.5) * h
            steps_exp = expm(h * np.asarray(A(t)))
            phi = np.eye(steps_exp.shape[-1])
            for e in steps_exp:
                phi = e @ phi
            return np.linalg.eig(phi)
        fast = np.abs(np.linalg.eigvals(state_matrices(M0, C0, K0, first))).max() / om
        phi, steps[factor] = settings.integrator.monodromy(A, period, fast)
        return np.linalg.eig(phi)

    n_steps = int(np.ceil(12 * np.log(1 / start) / np.log(20)))  # 12 from 0.05
    flags, lam, vec = track_first_order_roots(spectrum, int(np.count_nonzero(first)), np.abs,
                                              steps=n_steps, start=start)  # fmt: skip
    keep = ~flags
    fl = FloquetResult(None, lam[keep], np.log(lam[keep].astype(complex)) / period, vec[:, keep])
    blade = ~avg.first_order_root
    blade_avg = _Averaged(avg.eigenvalues[blade], avg.vectors[:n, blade])
    return _resolve_by_assignment(fl, blade_avg, om, Mbar, n), steps[1.0]


def _branch(w0, target, om):
    """Return the frequency ``+-w0 + k Omega >= 0`` nearest ``target`` (rad/s)."""
    top = int(np.ceil(target / om)) + 2
    cands = np.array([s * w0 + kk * om for s in (1, -1) for kk in range(-1, top)])
    cands = cands[cands >= -1e-9]
    return float(cands[np.argmin(np.abs(cands - target))])


def _resolve_by_assignment(fl, avg, om, Mbar, n):
    """Pair the Floquet exponents one to one with the averaged blade modes, resolve branches.

    The pairing (optimal assignment) weighs, per revolution, the distance of the real
    parts, that of the frequencies modulo 1/rev, and ``1 - MAC`` of the modal parts: the
    modal part of a strongly periodic mode's Floquet vector (at psi = 0) can resemble a
    neighbour's averaged one more than its own, which the exponents themselves tell
    apart.  With lag states: MAC 0.46 against 0.0 for the right one on HART II's lag 2.
    Without: the Bo105's flap 4 about a free-wake trim at mu = 0.25 (20 panels) has MAC
    0.51 with the averaged flap 1 and 0.39 with its own, and the largest MAC alone put it
    at 1.38/rev, its alias, instead of 7.62/rev (and flap 3 at 1.08 instead of 4.92), so
    that it entered the least-damped modes below 6/rev
    (``tests/verification/test_stability.py``).
    """
    lam = fl.multipliers
    picked, seen_real = [], []
    for k in range(lam.size):
        if lam[k].imag < -1e-12 or lam[k] == 0:
            continue
        if abs(lam[k].imag) <= 1e-12:
            if any(abs(lam[k] - r) < 1e-12 for r in seen_real):
                continue
            seen_real.append(lam[k])
        picked.append(k)
    eta = fl.exponents[picked]
    X = fl.vectors[:n, picked]
    V = avg.vectors
    mac = np.abs(V.conj().T @ Mbar @ X) ** 2 / (
        np.real(np.einsum("ik,ij,jk->k", V.conj(), Mbar, V))[:, None]
        * np.real(np.einsum("ik,ij,jk->k", X.conj(), Mbar, X))[None, :]
    )  # (averaged, Floquet)
    target = np.abs(avg.eigenvalues.imag)
    cost = np.zeros(mac.shape)
    for j, t in enumerate(target):
        for i, e in enumerate(eta):
            cost[j, i] = (abs(e.real - avg.eigenvalues[j].real) + abs(_branch(e.imag, t, om) - t)
                          ) / om + 1.0 - mac[j, i]  # fmt: skip
    rows, cols = linear_sum_assignment(cost)
    partner = dict(zip(cols, rows, strict=True))
    entries = []
    for i, k in enumerate(picked):
        j = partner.get(i, int(np.argmin(cost[:, i])))
        entries.append((complex(eta[i].real, abs(_branch(eta[i].imag, target[j], om))),
                        fl.vectors[:n, k]))  # fmt: skip
    return entries


@dataclass(frozen=True)
class _Averaged:
    """Eigenvalues and modal parts of the averaged blade modes (as ``QuadraticEigen``)."""

    eigenvalues: np.ndarray
    vectors: np.ndarray


def _interpolant(Mg, Cg, Kg):
    """Fourier interpolant of matrices sampled on a uniform grid: ``psi -> (M, C, K)``."""
    S = Mg.shape[0]
    h = (S - 1) // 2
    basis = FourierBasis(h, 2 * h + 1)
    coefs = [harmonics(X, h, axis=0) for X in (Mg, Cg, Kg)]

    def at(psi):
        E = basis.evaluation(np.asarray(psi, float))
        return [(E @ c.reshape(c.shape[0], -1)).reshape(E.shape[0], *c.shape[1:]) for c in coefs]

    return at


def _whirl(lam, v, names, group):
    """Signed fixed-frame frequency of a cyclic mode (rad/s): + with the rotor, - against.

    With ``beta_m = beta_kc cos k psi_m + beta_ks sin k psi_m`` and the mode
    ``x e^{lambda t}``, ``x_s = -i x_c`` is the circular whirl with the rotation (the
    disk's tilt peaks at ``k psi = omega t``) and ``x_s = +i x_c`` the one against it; an
    elliptic mode whirls with the larger of its two circular components
    ``(x_c -/+ i x_s) / 2``.  ``None`` for the collective and differential groups.
    """
    if not group.startswith("cyclic"):
        return None
    xc, xs = v[names.index(f"{group}c")], v[names.index(f"{group}s")]
    with_rotor = np.sum(np.abs(xc + 1j * xs) ** 2) >= np.sum(np.abs(xc - 1j * xs) ** 2)
    w = abs(float(lam.imag))
    return w if with_rotor == (lam.imag >= 0) else -w


def _name_cyclic_branches(entries, whirl, om):
    """Name each cyclic mode by its branch: progressing or regressing.

    A rotating-frame mode of frequency ``omega_R`` appears in the cyclic ``k`` coordinates
    at ``omega_R + k Omega`` whirling with the rotor (progressing) and at
    ``omega_R - k Omega`` (regressing: against the rotor where ``omega_R < k Omega``, and
    slowly with it above; Johnson, Helicopter Theory, 1980, sec. 9.6 and 12.1).  So a
    signed whirl ``w`` is the progressing branch of ``w - k Omega`` or the regressing one
    of ``w + k Omega``: the branch is the one whose rotating frequency is a collective or
    differential mode's (the nearest; only regressing where ``w - k Omega`` is negative).
    """
    rotating = np.array([abs(e[0].imag) for e in entries if not e[2].startswith("cyclic")])

    def miss(f):
        return np.min(np.abs(rotating - f))

    out = []
    for e, w in zip(entries, whirl, strict=True):
        if w is None:
            out.append(e)
            continue
        k = int(e[2].split()[1])
        prog, reg = w - k * om, w + k * om
        progressing = prog >= -1e-9 * om and (rotating.size == 0 or miss(prog) < miss(reg))
        name = "progressing" if progressing else "regressing"
        out.append((e[0], e[1], name if k == 1 else f"{name} {k}"))
    return out


def _mbc_blocks(names: list[str]) -> list[list[int]]:
    """Coordinate groups that may couple: collective, each cyclic pair, differential."""
    groups: dict = {}
    for j, name in enumerate(names):
        groups.setdefault(
            name.rstrip("cs").strip() if name.startswith("cyclic") else name, []
        ).append(j)
    return list(groups.values())


def _blockwise_eigen(MF, CF, KF, names, n, first=None, tol=1e-12):
    """Eigenvalues and vectors of the fixed-frame system, block by decoupled MBC group.

    Where the averaged system does not couple two groups (in hover none couple; the
    differential coordinate of an even rotor never does), their modes are solved apart.
    Solved together, a collective and a differential mode with equal eigenvalues (blades
    alike in hover) come out as arbitrary mixtures of the two, and a mixture can carry
    the wrong group and label.  The eigenvalues are the same either way.

    With ``first`` (the blade's first-order unknowns, ``n`` of them per coordinate) the
    blocks are solved as mixed-order systems and a third array flags the lag-state roots.
    """
    blocks = _mbc_blocks(names)
    dof = [np.concatenate([np.arange(j * n, (j + 1) * n) for j in b]) for b in blocks]
    scale = max(np.abs(a).max() for a in (MF, CF, KF))
    # Merge blocks that the matrices couple (connected components).
    comp = list(range(len(blocks)))

    def root(i):
        while comp[i] != i:
            i = comp[i]
        return i

    for a in range(len(blocks)):
        for b in range(a + 1, len(blocks)):
            coupled = max(np.abs(m[np.ix_(dof[a], dof[b])]).max() for m in (MF, CF, KF))
            coupled = max(coupled, *(np.abs(m[np.ix_(dof[b], dof[a])]).max() for m in (MF, CF, KF)))
            if coupled > tol * scale:
                comp[root(b)] = root(a)
    lam_all, vec_all, flag_all = [], [], []
    first_all = None if first is None else np.tile(np.asarray(first, bool), len(names))
    for r in sorted({root(i) for i in range(len(blocks))}):
        idx = np.concatenate([dof[i] for i in range(len(blocks)) if root(i) == r])
        mats = [m[np.ix_(idx, idx)] for m in (MF, CF, KF)]
        if first_all is None:
            eig = quadratic_eigen(*mats)
            flag_all.append(np.zeros(eig.eigenvalues.size, bool))
        else:
            eig = mixed_eigen(*mats, first_all[idx])
            flag_all.append(eig.first_order_root)
        vec = np.zeros((MF.shape[0], eig.vectors.shape[1]), dtype=complex)
        vec[idx] = eig.vectors
        lam_all.append(eig.eigenvalues)
        vec_all.append(vec)
    lam, vec = np.concatenate(lam_all), np.concatenate(vec_all, axis=1)
    order = np.argsort(np.abs(lam), kind="stable")
    if first is None:
        return lam[order], vec[:, order]
    return lam[order], vec[:, order], np.concatenate(flag_all)[order]


def _modes(entries, om, Mbar, energy_label, mbc_default):
    groups = {}
    for i, entry in enumerate(entries):
        mbc = entry[2] if len(entry) > 2 else mbc_default
        groups.setdefault(mbc, []).append(i)
    labels = [None] * len(entries)
    for idx in groups.values():
        for i, lab in zip(idx, energy_label([entries[i][1] for i in idx], Mbar), strict=True):
            labels[i] = lab
    modes = []
    for entry, (label, order) in zip(entries, labels, strict=True):
        eta = entry[0]
        mbc = entry[2] if len(entry) > 2 else mbc_default
        sigma, w = float(eta.real), float(abs(eta.imag))
        mag = math.hypot(sigma, w)
        modes.append(
            StabilityMode(
                label=label,
                order=order,
                mbc=mbc,
                frequency_per_rev=w / om,
                frequency_hz=w / (2 * math.pi),
                real_part_per_rev=sigma / om,
                real_part_per_s=sigma,
                damping_ratio=-sigma / mag if mag > 0 else 0.0,
            )
        )
    modes.sort(key=lambda m: -m.real_part_per_s)
    return modes
