"""Harmonic balance for periodic solutions of second-order systems.

Find the Fourier coefficients ``Q`` (``x(psi) = E Q``) of the periodic solution of
``R(x, rate x_psi, rate^2 x_psipsi, psi; p) = 0`` (time derivatives are ``rate d/dpsi``,
``rate = Omega`` for a rotor), optionally with extra unknowns ``p`` and as many extra
equations ``g(x, ..., p) = 0`` (a trim).  Collocation on an oversampled grid and a
Galerkin projection ``P R`` onto the retained harmonics; Newton with a backtracking line
search.  The Jacobian of ``P R`` is assembled exactly from the per-azimuth linearization
``dR/dx, dR/dx_dot, dR/dx_ddot`` through the Fourier operators; the columns of ``p`` and
the rows of ``g`` are taken by complex-step differentiation (the callables must be
complex-safe).  Knows nothing of rotors.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ..errors import ConvergenceError
from ..threads import single_blas_thread
from .fourier import FourierBasis
from .newton import NewtonReport, converged

_H = 1e-30


@dataclass(repr=False)
class HarmonicBalanceResult(NewtonReport):
    """Converged periodic solution, with the :class:`NewtonReport` fields (keywords).

    ``nit`` counts the Newton steps taken with a fresh or a kept Jacobian;
    ``residual_norm`` and ``history`` are the scaled residual norm.

    Attributes
    ----------
    coefficients : (2H+1, n) array
        Fourier coefficients of ``x``.
    parameters : (n_p,) array
        Extra unknowns.
    basis : FourierBasis
    jacobian : (n_x, n_x) array or None
        The last Jacobian the Newton iteration evaluated (scaled rows); a warm-started
        solve of a nearby problem can reuse it (``jacobian0``).
    """

    coefficients: np.ndarray
    parameters: np.ndarray
    basis: FourierBasis
    jacobian: np.ndarray | None = field(default=None, repr=False)

    def samples(self, rate, psi=None):
        """``x, x_dot, x_ddot`` at ``psi`` (default: the collocation grid)."""
        E = self.basis.evaluation(psi)
        D = self.basis.derivative()
        Q = self.coefficients
        return E @ Q, rate * E @ (D @ Q), rate**2 * E @ (D @ D @ Q)


@dataclass(frozen=True)
class ExtraEquations:
    """Extra unknowns ``p`` and equations ``g``.

    Attributes
    ----------
    n : int
        Number of extra unknowns = number of equations.
    g : callable
        ``g(x, x_dot, x_ddot, p) -> (..., n)`` with samples ``x`` of shape
        ``(..., N, n_dof)`` and ``p`` of shape ``(..., n)``; complex-safe.
    jacobian : callable, optional
        ``jacobian(x, x_dot, x_ddot, p) -> (dg/dx, dg/dx_dot, dg/dx_ddot)``, each
        ``(n, N, n_dof)``; without it the rows of ``g`` are taken by complex step on every
        Fourier coefficient (exact, but ``n_dof (2H+1)`` evaluations of ``g``).
    """

    n: int
    g: object
    jacobian: object = None


#: Smallest cut of the residual norm per step for which a reused Jacobian is kept.
_CHORD_CONTRACTION = 0.3
#: Steps at most per allowed Newton iteration (``max_iter``), kept-Jacobian steps included.
_KEPT_STEPS = 10


def solve_harmonic_balance(
    residual,
    jacobians,
    basis: FourierBasis,
    rate: float,
    n_dof: int,
    q0=None,
    p0=(),
    extra: ExtraEquations | None = None,
    row_scale=None,
    tol: float = 1e-10,
    max_iter: int = 40,
    progress=None,
    max_parameter_step=None,
    jacobian0=None,
) -> HarmonicBalanceResult:
    """Newton solution of the harmonic-balance equations.

    The Jacobian is kept while it works (Shamanskii's variant of Newton's method, Kelley,
    *Solving Nonlinear Equations with Newton's Method*, SIAM 2003, sec. 2.3): after a
    step with a fresh Jacobian the next steps reuse it as long as each full step cuts the
    residual norm at least by ``_CHORD_CONTRACTION``; a step that does not is discarded
    and the Jacobian re-evaluated.  The converged solution is the same (same tolerance);
    what changes is the count of Jacobian evaluations, each costing several residuals.

    Parameters
    ----------
    residual : callable
        ``residual(x, x_dot, x_ddot, p) -> (..., N, n_dof)`` on the collocation grid;
        ``p`` broadcasts as ``(..., 1, n_p)``.
    jacobians : callable
        ``jacobians(x, x_dot, x_ddot, p) -> {"q", "qd", "qdd"}``, each ``(N, n, n)``.
    basis : FourierBasis
    rate : float
        ``d psi / d t`` (rad/s).
    n_dof : int
    q0 : (2H+1, n_dof) array, optional
        Initial coefficients (zeros by default).
    p0 : sequence of float
        Initial extra unknowns.
    extra : ExtraEquations, optional
    row_scale : (n_dof,) array, optional
        Divides the residual rows (e.g. by a stiffness) so the tolerance is in
        coordinate units.
    tol : float
        Converged when the scaled residual norm is below it.
    max_iter : int
        Newton iterations at most: Jacobians evaluated (a supplied ``jacobian0`` not
        counted).  The steps taken with a kept Jacobian between them do not count; they
        are fewer than ``10 max_iter`` in all.
    progress : callable, optional
        ``progress(iteration, residual_norm)``.
    max_parameter_step : sequence of float, optional
        Largest allowed change of each extra unknown per step; a longer Newton step is
        shortened as a whole (its direction kept).
    jacobian0 : (n_x, n_x) array, optional
        A Jacobian to start with (e.g. ``HarmonicBalanceResult.jacobian`` of a nearby
        problem with the same unknowns); ignored when its shape differs.

    Raises
    ------
    ConvergenceError
        With the residual history and the last iterate.
    """
    nc = basis.n_coefficients
    E = basis.evaluation()
    D = basis.derivative()
    P = basis.projection()
    ED, EDD = E @ D, E @ D @ D
    n_p = 0 if extra is None else extra.n
    scale = np.ones(n_dof) if row_scale is None else np.asarray(row_scale, float)
    Q = np.zeros((nc, n_dof)) if q0 is None else np.array(q0, float)
    p = np.array(p0, float).reshape(n_p)

    def samples(Qc):
        return E @ Qc, rate * (ED @ Qc), rate**2 * (EDD @ Qc)

    def F(Qc, pc):
        x, xd, xdd = samples(Qc)
        r = residual(x, xd, xdd, pc[..., None, :])
        out = [(np.einsum("ak,...ki->...ai", P, r) / scale).reshape(*r.shape[:-2], nc * n_dof)]
        if n_p:
            out.append(extra.g(x, xd, xdd, pc))
        return np.concatenate(out, axis=-1)

    def J(Qc, pc):
        x, xd, xdd = samples(Qc)
        jac = jacobians(x, xd, xdd, pc[None, :])
        A = (
            np.einsum("ak,kij,kb->aibj", P, jac["q"], E, optimize=True)
            + rate * np.einsum("ak,kij,kb->aibj", P, jac["qd"], ED, optimize=True)
            + rate**2 * np.einsum("ak,kij,kb->aibj", P, jac["qdd"], EDD, optimize=True)
        )
        A = (A / scale[None, :, None, None]).reshape(nc * n_dof, nc * n_dof)
        if not n_p:
            return A
        n_x = nc * n_dof + n_p
        full = np.zeros((n_x, n_x))
        full[: nc * n_dof, : nc * n_dof] = A
        # Columns of p, and rows of g, by complex step (batched).
        pert = pc[None, :] + 1j * _H * np.eye(n_p)
        cols = F(np.broadcast_to(Qc, (n_p, *Qc.shape)), pert).imag / _H  # (n_p, n_x)
        full[:, nc * n_dof :] = cols.T
        if extra.jacobian is not None:
            gx, gxd, gxdd = extra.jacobian(x, xd, xdd, pc)
            g_rows = (
                np.einsum("gki,kb->gbi", gx, E)
                + rate * np.einsum("gki,kb->gbi", gxd, ED)
                + rate**2 * np.einsum("gki,kb->gbi", gxdd, EDD)
            ).reshape(n_p, nc * n_dof)
            full[nc * n_dof :, : nc * n_dof] = g_rows
        else:
            eye = np.eye(nc * n_dof).reshape(nc * n_dof, nc, n_dof) * (1j * _H)
            xg, xdg, xddg = samples(Qc[None] + eye)
            g_rows = extra.g(xg, xdg, xddg, np.broadcast_to(pc, (nc * n_dof, n_p))).imag / _H
            full[nc * n_dof :, : nc * n_dof] = g_rows.T
        return full

    X_q, X_p = Q, p
    Fx = F(X_q, X_p)
    nfev, njev = 1, 0
    norm = float(np.linalg.norm(Fx))
    history = [norm]
    n_x = Fx.shape[-1]
    A = jacobian0 if jacobian0 is not None and np.shape(jacobian0) == (n_x, n_x) else None
    fresh = False  # whether A was evaluated at the current iterate
    it = 0
    # max_iter bounds the Newton iterations, i.e. the Jacobians evaluated; the steps with a
    # kept Jacobian between them each cut the residual threefold, so they are bounded too
    # (the step cap is a backstop).
    while it < _KEPT_STEPS * max_iter:
        if norm <= tol:
            break
        if A is None:
            if njev >= max_iter:
                break
            A = J(X_q, X_p)
            njev += 1
            fresh = True
        try:
            # A few hundred unknowns: BLAS threads only contend (361 unknowns: 3.1-149 ms a
            # solve on two threads of two loaded cores, 1.4-2.7 ms on one thread;
            # benchmarks/bench_blas_threads.py).
            with single_blas_thread():
                step = np.linalg.solve(A, -Fx)
        except np.linalg.LinAlgError:
            if not fresh:
                A = None
                continue
            raise ConvergenceError(
                "harmonic balance: singular Jacobian", history, (X_q, X_p)
            ) from None
        alpha, capped = 1.0, False
        if n_p and max_parameter_step is not None:
            ratio = np.max(np.abs(step[nc * n_dof :]) / np.asarray(max_parameter_step, float))
            alpha = min(1.0, 1.0 / ratio) if ratio > 0 else 1.0
        capped = alpha < 1.0  # a shortened step is taken as it is
        while True:
            dq = step[: nc * n_dof].reshape(nc, n_dof)
            cand_q, cand_p = X_q + alpha * dq, X_p + alpha * step[nc * n_dof :]
            F_new = F(cand_q, cand_p)
            nfev += 1
            new = float(np.linalg.norm(F_new))
            if not fresh:
                break  # a reused Jacobian's full step is judged below, not searched
            if np.isfinite(new) and (new < (1 - 1e-4 * alpha) * norm or alpha < 1e-3 or capped):
                break
            alpha *= 0.5
        if not fresh and not (np.isfinite(new) and new < _CHORD_CONTRACTION * norm):
            A = None  # the old Jacobian no longer contracts: re-evaluate it here
            continue
        if not np.isfinite(new):
            raise ConvergenceError(
                "harmonic balance: residual became non-finite", history, (X_q, X_p)
            )
        X_q, X_p, Fx, norm = cand_q, cand_p, F_new, new
        fresh = False
        it += 1
        history.append(norm)
        if progress:
            progress(it, norm)
    if norm <= tol:
        return HarmonicBalanceResult(X_q, X_p, basis, A, **converged(it, nfev, njev, norm, history))
    raise ConvergenceError(
        f"harmonic balance did not converge in {njev} Newton iterations and {it} steps "
        f"(||F|| = {norm:.3e} > {tol:.1e})",
        history,
        (X_q, X_p),
    )
