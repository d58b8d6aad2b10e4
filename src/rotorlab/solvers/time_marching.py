"""Time marching of second-order systems.

``q_ddot = a(t, q, q_dot)`` is integrated with the classical fourth-order Runge-Kutta
method at a fixed step; every array may carry leading batch axes, so many trajectories
(e.g. the ``2n`` perturbed ones of a monodromy matrix) advance together in one call.

(Periodic solutions by shooting, the reference the harmonic balance is checked against,
are in ``tests/reference/shooting.py``.)
"""

from __future__ import annotations

import numpy as np


def rk4(accel, q0, qd0, t0: float, dt: float, n_steps: int, record=None):
    """March ``n_steps`` fixed RK4 steps.

    Parameters
    ----------
    accel : callable
        ``accel(t, q, qd) -> qdd`` (batched).
    q0, qd0 : arrays
        Initial state (..., n).
    t0, dt : float
        Start time and step (s).
    n_steps : int
    record : callable, optional
        ``record(step_index, t, q, qd)`` after every step.

    Returns
    -------
    (q, qd) at ``t0 + n_steps dt``.
    """
    q, qd = np.array(q0, float), np.array(qd0, float)
    t = t0
    for k in range(n_steps):
        a1 = accel(t, q, qd)
        q2, v2 = q + 0.5 * dt * qd, qd + 0.5 * dt * a1
        a2 = accel(t + 0.5 * dt, q2, v2)
        q3, v3 = q + 0.5 * dt * v2, qd + 0.5 * dt * a2
        a3 = accel(t + 0.5 * dt, q3, v3)
        q4, v4 = q + dt * v3, qd + dt * a3
        a4 = accel(t + dt, q4, v4)
        q = q + dt / 6 * (qd + 2 * v2 + 2 * v3 + v4)
        qd = qd + dt / 6 * (a1 + 2 * a2 + 2 * a3 + a4)
        t = t0 + (k + 1) * dt
        if record is not None:
            record(k + 1, t, q, qd)
    return q, qd


def rk4_first_order(rate, y0, t0: float, dt: float, n_steps: int, record=None):
    """March ``dy/dt = rate(t, y)`` ``n_steps`` fixed RK4 steps (batched like :func:`rk4`).

    For systems with first-order unknowns (aerodynamic lag states), whose state
    ``y = [q, q_dot, X]`` has no second-order form.  ``record(step_index, t, y)`` after
    every step.  Returns ``y`` at ``t0 + n_steps dt``.
    """
    y = np.array(y0, float)
    for k in range(n_steps):
        t = t0 + k * dt
        k1 = rate(t, y)
        k2 = rate(t + 0.5 * dt, y + 0.5 * dt * k1)
        k3 = rate(t + 0.5 * dt, y + 0.5 * dt * k2)
        k4 = rate(t + dt, y + dt * k3)
        y = y + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        if record is not None:
            record(k + 1, t0 + (k + 1) * dt, y)
    return y
