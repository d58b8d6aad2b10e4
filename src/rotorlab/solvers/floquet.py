"""Floquet analysis of linear periodic systems ``y' = A(t) y``.

The transition matrix over one period is integrated with all ``2n`` columns together
(one batched matrix trajectory), its eigenvalues are the characteristic multipliers
``Lambda`` and the characteristic exponents are ``eta = ln(Lambda) / T``, whose imaginary
parts are known only modulo ``2 pi / T`` (Floquet 1883; e.g. Johnson, Helicopter Theory,
1980, sec. 8-5; Peters & Hohenemser, J. AHS 16(2), 1971).

Two integrators, as objects (``integrator.monodromy(A, period, fastest_cycles)``):

- ``Magnus(order=6)``, the default: the sixth-order Magnus method on three Gauss points
  per step (Blanes, Casas & Ros, BIT 40, 2000; Blanes, Casas, Oteo & Ros, Phys. Rep. 470,
  2009, sec. 5.1).  Each step is one matrix exponential, exact for constant ``A`` whatever
  its eigenvalues, so the step is set by how fast ``A(t)`` varies, not by the stiffness of
  the fastest mode.  ``order=4`` (two Gauss points) is there for checks.
- ``RK4``: classic fixed-step Runge-Kutta, whose step must resolve the fastest mode.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.linalg import expm


@dataclass(frozen=True)
class FloquetResult:
    """Characteristic multipliers and exponents.

    Attributes
    ----------
    monodromy : (2n, 2n) array
        Transition matrix over one period.
    multipliers : (2n,) complex array
    exponents : (2n,) complex array
        ``ln(Lambda) / T`` (1/s), principal branch.
    vectors : (2n, 2n) complex array
        Eigenvectors of the monodromy matrix (states at t = 0).
    """

    monodromy: np.ndarray
    multipliers: np.ndarray
    exponents: np.ndarray
    vectors: np.ndarray


def transition_matrix(A_samples, period: float, initial=None) -> np.ndarray:
    """Transition matrix over one period by RK4 with all columns integrated together.

    Parameters
    ----------
    A_samples : (2 S + 1, m, m) array
        ``A`` at ``t = k period / (2 S)``, k = 0..2S: the RK4 nodes and mid-points of ``S``
        steps.
    period : float
        ``T`` (s).
    initial : (m,) or (m, k) array, optional
        The state(s) at ``t = 0``, integrated as one batch (default the identity, whose
        trajectory is the transition matrix).

    Returns
    -------
    array shaped like ``initial``
        The state(s) at ``t = period``.
    """
    n_steps = (A_samples.shape[0] - 1) // 2
    h = period / n_steps
    phi = np.eye(A_samples.shape[-1]) if initial is None else np.asarray(initial, float)
    for k in range(n_steps):
        a0, am, a1 = A_samples[2 * k], A_samples[2 * k + 1], A_samples[2 * k + 2]
        k1 = a0 @ phi
        k2 = am @ (phi + 0.5 * h * k1)
        k3 = am @ (phi + 0.5 * h * k2)
        k4 = a1 @ (phi + h * k3)
        phi = phi + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
    return phi


def _commutator(x, y):
    return x @ y - y @ x


def magnus_exponents(A_nodes, h: float, order: int = 6) -> np.ndarray:
    """Magnus exponents ``Omega`` of steps of length ``h`` from ``A`` at their Gauss nodes.

    Parameters
    ----------
    A_nodes : (S, order // 2, m, m) array
        ``A`` at ``t_k + c_j h`` for the Gauss nodes ``c_j`` of ``magnus_nodes(order)``.
    h : float
        Step (s).
    order : {4, 6}

    Returns
    -------
    (S, m, m) array
        ``Omega_k`` with ``Phi(t_k + h, t_k) = exp(Omega_k) + O(h^(order+1))``.
    """
    if order == 4:
        a1, a2 = A_nodes[:, 0], A_nodes[:, 1]
        return 0.5 * h * (a1 + a2) + (math.sqrt(3.0) / 12 * h * h) * _commutator(a2, a1)
    if order == 6:
        a1, a2, a3 = A_nodes[:, 0], A_nodes[:, 1], A_nodes[:, 2]
        b1 = h * a2
        b2 = (math.sqrt(15.0) / 3 * h) * (a3 - a1)
        b3 = (10.0 / 3 * h) * (a3 - 2.0 * a2 + a1)
        c1 = _commutator(b1, b2)
        c2 = _commutator(b1, 2.0 * b3 + c1) / -60.0
        return b1 + b3 / 12.0 + _commutator(-20.0 * b1 - b3 + c1, b2 + c2) / 240.0
    raise ValueError(f"Magnus order must be 4 or 6, got {order}")


def magnus_nodes(order: int) -> np.ndarray:
    """Gauss-Legendre nodes on [0, 1] of the Magnus method of ``order`` (4: two, 6: three)."""
    if order == 4:
        r = math.sqrt(3.0) / 6
        return np.array([0.5 - r, 0.5 + r])
    if order == 6:
        r = math.sqrt(15.0) / 10
        return np.array([0.5 - r, 0.5, 0.5 + r])
    raise ValueError(f"Magnus order must be 4 or 6, got {order}")


def magnus_transition_matrix(A, period: float, steps: int, order: int = 6, chunk: int = 64):
    """Transition matrix over ``[0, period]`` by ``steps`` Magnus steps.

    Parameters
    ----------
    A : callable
        ``A(t)``, ``t`` a (k,) array of times (s), returns the (k, m, m) matrices.
        It is called on at most ``chunk`` steps' nodes at a time.
    period : float
        ``T`` (s).
    steps : int
    order : {4, 6}
    chunk : int
        Steps whose ``A`` is held in memory at once.
    """
    c = magnus_nodes(order)
    h = period / steps
    phi = None
    for start in range(0, steps, chunk):
        k = np.arange(start, min(start + chunk, steps))
        t = ((k[:, None] + c[None, :]) * h).ravel()
        a = np.asarray(A(t))
        a = a.reshape(k.size, c.size, *a.shape[-2:])
        E = expm(magnus_exponents(a, h, order))
        if phi is None:
            phi = np.eye(a.shape[-1])
        for e in E:
            phi = e @ phi
    return phi


class _FixedStepIntegrator:
    """What the two integrators share: the step rule and the public ``monodromy``.

    A subclass has the fields ``steps`` (at least its ``_MIN_STEPS``) and
    ``steps_per_cycle`` and implements ``_transition(A, period, steps)``.
    """

    steps: int
    steps_per_cycle: float
    _MIN_STEPS = 1

    def __post_init__(self):
        if self.steps < self._MIN_STEPS:
            raise ValueError(
                f"{type(self).__name__}.steps must be >= {self._MIN_STEPS}, got {self.steps}"
            )

    def step_count(self, fastest_cycles: float = 0.0) -> int:
        """Return the steps per period for a fastest mode of ``fastest_cycles`` cycles per period."""
        return max(self.steps, int(np.ceil(self.steps_per_cycle * fastest_cycles)))

    def monodromy(self, A, period: float, fastest_cycles: float = 0.0):
        """Return ``(transition matrix over one period, steps)``.

        ``A(t)``: ``t`` a (k,) array of times (s), returns the (k, m, m) matrices.
        """
        steps = self.step_count(fastest_cycles)
        return self._transition(A, period, steps), steps

    def _transition(self, A, period: float, steps: int) -> np.ndarray:
        raise NotImplementedError


@dataclass(frozen=True)
class Magnus(_FixedStepIntegrator):
    """Magnus integrator of the transition matrix (stiffness-independent step).

    Attributes
    ----------
    order : {4, 6}
        Order of the method (two or three Gauss nodes per step).
    steps : int
        Minimum steps per period; set by the harmonic content of ``A(t)``.
    steps_per_cycle : float
        Steps per cycle of the fastest mode; the count is raised to meet it.  The default
        2 keeps ``h |lambda|max <= pi``, an empirical rule (tested on stiff lag-damper
        roots; Moan & Niesen's convergence condition, Found. Comput. Math. 8, 2008, is the
        stronger ``int ||A|| dt < pi`` over a step, which stiff blade systems do not meet).
    """

    order: int = 6
    steps: int = 128
    steps_per_cycle: float = 2.0
    _MIN_STEPS = 4

    def __post_init__(self):
        if self.order not in (4, 6):
            raise ValueError(f"Magnus.order must be 4 or 6, got {self.order}")
        super().__post_init__()

    @property
    def name(self) -> str:
        """Short name (``"magnus6"``)."""
        return f"magnus{self.order}"

    def _transition(self, A, period: float, steps: int) -> np.ndarray:
        return magnus_transition_matrix(A, period, steps, self.order)


@dataclass(frozen=True)
class RK4(_FixedStepIntegrator):
    """Classic fixed-step RK4 of the transition matrix (the step resolves the fastest mode).

    Attributes
    ----------
    steps : int
        Minimum steps per period (>= 16).
    steps_per_cycle : int
        Steps per cycle of the fastest mode; the count is raised to meet it (64 keeps
        RK4's numerical damping below 1e-6 of a cycle's decay).
    """

    steps: int = 256
    steps_per_cycle: int = 64
    _MIN_STEPS = 16

    @property
    def name(self) -> str:
        """Short name (``"rk4"``)."""
        return "rk4"

    def _transition(self, A, period: float, steps: int) -> np.ndarray:
        # ``A(t)`` at all the RK4 nodes and mid-points at once.
        t = np.linspace(0.0, period, 2 * steps + 1)
        return transition_matrix(np.asarray(A(t)), period)


def floquet_from_monodromy(phi, period: float) -> FloquetResult:
    """Multipliers, exponents and eigenvectors of a transition matrix over one period."""
    lam, vec = np.linalg.eig(phi)
    return FloquetResult(phi, lam, np.log(lam.astype(complex)) / period, vec)


def floquet(A_samples, period: float) -> FloquetResult:
    """Multipliers and exponents of ``y' = A(t) y`` from RK4 samples of ``A`` (see above)."""
    return floquet_from_monodromy(transition_matrix(A_samples, period), period)
