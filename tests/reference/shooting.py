"""Periodic solutions of ``q_ddot = a(t, q, q_dot)`` by shooting.

Newton on the initial state ``y0 = [q0, q_dot0]`` for ``y(T; y0) - y0 = 0``, with the
monodromy matrix from ``2n`` perturbed trajectories integrated in the same batch as the
reference one (``rotorlab.solvers.time_marching.rk4``, fixed step).  The independent
method the harmonic-balance solutions are checked against (tests/verification) and timed
against (``benchmarks/bench_trim.py``).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from rotorlab.errors import ConvergenceError
from rotorlab.solvers.time_marching import rk4


@dataclass
class ShootingResult:
    """Periodic solution by shooting.

    Attributes
    ----------
    q0, qd0 : arrays
        Periodic initial state.
    times : (m,) array
        Times of the recorded samples over one period (s).
    q, qd : (m, n) arrays
        The periodic trajectory at ``times``.
    nit : int
        Newton iterations.
    residual_norm : float
        ``||y(T) - y0|| / max(1, ||y0||)`` at the end.
    history : list of float
    """

    q0: np.ndarray
    qd0: np.ndarray
    times: np.ndarray
    q: np.ndarray
    qd: np.ndarray
    nit: int
    residual_norm: float
    history: list = field(default_factory=list)


def periodic_shooting(
    accel,
    q0,
    qd0,
    period: float,
    steps: int,
    tol: float = 1e-10,
    max_iter: int = 12,
    state_scale=None,
) -> ShootingResult:
    """Periodic solution of ``q_ddot = a(t, q, q_dot)`` with period ``period``.

    ``state_scale`` (2n,) makes the perturbations and the convergence test relative to
    the size of each state component (default 1).
    """
    q0 = np.array(q0, float)
    qd0 = np.array(qd0, float)
    n = q0.size
    y0 = np.concatenate([q0, qd0])
    scale = np.ones(2 * n) if state_scale is None else np.asarray(state_scale, float)
    dt = period / steps
    history = []
    for _ in range(max_iter):
        eps = 1e-6 * scale
        batch = np.vstack([y0, y0 + np.diag(eps)])  # reference + 2n perturbed trajectories
        qT, qdT = rk4(accel, batch[:, :n], batch[:, n:], 0.0, dt, steps)
        yT = np.hstack([qT, qdT])
        res = yT[0] - y0
        norm = float(np.linalg.norm(res / scale))
        history.append(norm)
        if norm <= tol:
            break
        monodromy = ((yT[1:] - yT[0]) / eps[:, None]).T
        y0 = y0 + np.linalg.solve(monodromy - np.eye(2 * n), -res)
    else:
        raise ConvergenceError(
            f"shooting did not converge in {max_iter} iterations (||y(T) - y0|| = {norm:.2e})",
            history,
            y0,
        )
    times, qs, qds = [0.0], [y0[:n]], [y0[n:]]

    def record(k, t, q, qd):
        times.append(t)
        qs.append(q.copy())
        qds.append(qd.copy())

    rk4(accel, y0[:n], y0[n:], 0.0, dt, steps, record)
    return ShootingResult(
        y0[:n], y0[n:], np.array(times), np.array(qs), np.array(qds), len(history), norm, history
    )


def blade_periodic_shooting(model, op, steps: int, q_scale, tol: float) -> ShootingResult:
    """Periodic response of a ``RotorModel``'s blade at ``op`` by shooting from rest.

    RK4 with ``steps`` steps a revolution on ``RotorModel.acceleration`` (the residual
    solved for the accelerations); ``q_scale`` (n,) is the size of each modal coordinate
    (their rates are scaled by Omega).
    """
    n = model.beam.n_dof
    q_scale = np.asarray(q_scale, float)
    return periodic_shooting(
        lambda t, q, qd: model.acceleration(t, q, qd, op),
        np.zeros(n),
        np.zeros(n),
        2 * np.pi / model.omega,
        steps,
        tol=tol,
        state_scale=np.concatenate([q_scale, model.omega * q_scale]),
    )


def marched_orbit_errors(trim_result, steps: int = 1024):
    """March a trimmed blade a revolution from its harmonic-balance state (RK4, first order).

    The state ``[q, q_dot, X]`` (modal coordinates, their rates, lag states) from
    ``RotorModel.state_rate``, ``steps`` fixed steps; returns, for each part, the largest
    distance from the harmonic-balance orbit over the revolution divided by the part's
    largest amplitude: ``{"q": ..., "qd": ..., "lag": ...}``.
    """
    from rotorlab.solvers.time_marching import rk4_first_order

    model, op = trim_result.model, trim_result.operating_point()
    n = model.beam.n_dof
    psi = np.linspace(0, 2 * np.pi, steps + 1)
    x, xd, _ = trim_result.hb.samples(model.omega, psi)
    orbit = np.concatenate([x[:, :n], xd[:, :n], x[:, n:]], axis=-1)
    errors = []
    rk4_first_order(lambda t, y: model.state_rate(t, y, op), orbit[0], 0.0,
                    2 * np.pi / model.omega / steps, steps,
                    lambda k, t, y: errors.append(np.abs(y - orbit[k])))  # fmt: skip
    errors = np.array(errors).max(axis=0)
    parts = {"q": slice(0, n), "qd": slice(n, 2 * n), "lag": slice(2 * n, None)}
    return {k: float(errors[p].max() / np.abs(orbit[:, p]).max()) for k, p in parts.items()}
