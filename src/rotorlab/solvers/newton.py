"""Newton's method with a backtracking line search (scipy ``OptimizeResult`` habits)."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ..errors import ConvergenceError
from ..reprs import brief_repr


@dataclass(kw_only=True)
class NewtonReport:
    """How a Newton iteration ended, shared by the solvers' results (keyword fields).

    Attributes
    ----------
    success : bool
        Whether the tolerance was met.
    message : str
        Why it stopped.
    nit, nfev, njev : int
        Iterations, residual and Jacobian evaluations.
    residual_norm : float
        Final residual norm (the solver's own scaling).
    history : list of float
        The residual norm at every iterate, first to last.
    """

    __repr__ = brief_repr

    success: bool
    message: str
    nit: int
    nfev: int
    njev: int
    residual_norm: float
    history: list = field(default_factory=list)


def converged(nit: int, nfev: int, njev: int, residual_norm: float, history: list) -> dict:
    """Return the :class:`NewtonReport` fields of a converged solve, as keywords."""
    return dict(success=True, message="converged", nit=nit, nfev=nfev, njev=njev,
                residual_norm=residual_norm, history=history)  # fmt: skip


@dataclass(repr=False)
class NewtonResult(NewtonReport):
    """Outcome of :func:`newton`, with the :class:`NewtonReport` fields (keywords).

    ``residual_norm`` and ``history`` are ``||F(x)||_2``.

    Attributes
    ----------
    x : array
        Solution.
    """

    x: np.ndarray


def newton(fun, jac, x0, tol=1e-10, max_iter=50, scale=None) -> NewtonResult:
    """Solve ``fun(x) = 0``.

    Parameters
    ----------
    fun : callable
        ``x -> F`` (same shape as ``x``).
    jac : callable
        ``x -> dF/dx`` (square matrix).
    x0 : array
        Initial guess.
    tol : float
        Converged when ``||F|| <= tol * max(1, scale)``.
    max_iter : int
        Iteration limit.
    scale : float, optional
        Residual scale for the tolerance (default ``||F(x0)||`` or 1).

    Raises
    ------
    ConvergenceError
        With the residual history and the last iterate, if not converged.
    """
    x = np.array(x0, dtype=float)
    F = fun(x)
    nfev, njev = 1, 0
    norm = float(np.linalg.norm(F))
    history = [norm]
    target = tol * max(1.0, norm if scale is None else scale)
    nit = 0
    while norm > target and nit < max_iter:
        nit += 1
        J = jac(x)
        njev += 1
        step = np.linalg.solve(J, -F)
        alpha = 1.0
        while True:
            x_new = x + alpha * step
            F_new = fun(x_new)
            nfev += 1
            new_norm = float(np.linalg.norm(F_new))
            if new_norm < (1 - 1e-4 * alpha) * norm or alpha < 1e-4:
                break
            alpha *= 0.5
        x, F, norm = x_new, F_new, new_norm
        history.append(norm)
    if norm <= target:
        return NewtonResult(x, **converged(nit, nfev, njev, norm, history))
    raise ConvergenceError(
        f"Newton did not converge in {max_iter} iterations (||F|| = {norm:.3e} > {target:.3e})",
        history,
        x,
    )
