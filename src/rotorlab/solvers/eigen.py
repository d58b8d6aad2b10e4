"""Eigenanalysis of second-order systems ``M x'' + C x' + K x = 0``."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.linalg as sla


@dataclass(frozen=True)
class QuadraticEigen:
    """Eigenpairs of ``(lambda^2 M + lambda C + K) x = 0`` with ``Im lambda >= 0``.

    Attributes
    ----------
    eigenvalues : (k,) complex array
        ``lambda = sigma + i omega_d`` (1/s), sorted by ``|lambda|``.
    vectors : (n, k) complex array
        Displacement part of each eigenvector, normalized so that ``x^H M x = 1``.
    """

    eigenvalues: np.ndarray
    vectors: np.ndarray


def quadratic_eigen(M, C, K) -> QuadraticEigen:
    """Solve the quadratic eigenproblem through its first-order (state-space) form.

    One eigenvalue of each complex-conjugate pair is kept; real eigenvalues (overdamped
    or divergent modes) are kept once each.
    """
    M, C, K = (np.asarray(a, dtype=float) for a in (M, C, K))
    n = M.shape[0]
    Minv_K = np.linalg.solve(M, K)
    Minv_C = np.linalg.solve(M, C)
    A = np.block([[np.zeros((n, n)), np.eye(n)], [-Minv_K, -Minv_C]])
    lam, vec = sla.eig(A)
    x = vec[:n]
    tol = 1e-9 * max(1.0, np.abs(lam).max())
    keep = lam.imag > tol
    real = np.abs(lam.imag) <= tol
    lam_k = np.concatenate([lam[keep], lam[real].real.astype(complex)])
    x_k = np.concatenate([x[:, keep], x[:, real]], axis=1)
    norm = np.sqrt(np.abs(np.einsum("ik,ij,jk->k", x_k.conj(), M, x_k)))
    x_k = x_k / norm
    order = np.argsort(np.abs(lam_k), kind="stable")
    return QuadraticEigen(eigenvalues=lam_k[order], vectors=x_k[:, order])


def state_matrices(M, C, K, first=None):
    """First-order ``y' = A y`` of ``M x'' + C x' + K x = 0`` with mixed-order coordinates.

    ``first`` (n,) bool marks the coordinates whose equations are first order (their
    columns of ``M`` vanish: lag states of an unsteady-aerodynamics model); the state is
    ``y = [x_2, x_2', x_1]`` (second-order coordinates, their rates, first-order ones)
    and the highest derivatives ``[x_2'', x_1']`` come from the matrix
    ``E = [M[:, 2], C[:, 1]]``, which must be regular.  Without first-order coordinates
    this is ``A = [[0, I], [-M^-1 K, -M^-1 C]]``.  Batched over leading axes.
    """
    M, C, K = (np.asarray(a) for a in (M, C, K))
    n = M.shape[-1]
    first = np.zeros(n, bool) if first is None else np.asarray(first, bool)
    two = ~first
    n2 = int(two.sum())
    E = np.concatenate([M[..., :, two], C[..., :, first]], axis=-1)
    rhs = np.concatenate([K[..., :, two], C[..., :, two], K[..., :, first]], axis=-1)
    bottom = -np.linalg.solve(E, rhs)  # rows: x_2'' then x_1'
    top = np.zeros((*M.shape[:-2], n2, rhs.shape[-1]))
    top[..., :, n2 : 2 * n2] = np.eye(n2)
    return np.concatenate([top, bottom], axis=-2)


def displacements(vectors, first):
    """Return the coordinates ``x = [x_2, x_1]`` (original order) of states ``[x_2, x_2', x_1]``."""
    first = np.asarray(first, bool)
    n2 = int((~first).sum())
    x = np.zeros((first.size, *vectors.shape[1:]), dtype=vectors.dtype)
    x[~first] = vectors[:n2]
    x[first] = vectors[2 * n2 :]
    return x


def slowed(C, first, factor):
    """``C`` with the columns of the first-order coordinates times ``factor``.

    Their rates ``x_1'`` then enter as ``factor x_1'``: ``factor -> 0`` makes the
    first-order equations instantaneous (their static response), ``1`` is the system.
    """
    C = np.array(C, dtype=float, copy=True)
    C[..., :, np.asarray(first, bool)] *= factor
    return C


def track_first_order_roots(spectrum, n_first: int, smallest, steps: int = 16,
                            start: float = 1e-3) -> tuple:  # fmt: skip
    """Flag which roots of a mixed-order system belong to its first-order coordinates.

    Continuation in the factor ``s`` on the first-order rates (:func:`slowed`) from
    ``start`` to 1 in ``steps`` geometric steps: at ``s = start`` those roots are the
    ``n_first`` farthest from the others (``smallest(values)``: their ranking key,
    ascending); each later step pairs its roots with the previous step's by the overlap
    of their eigenvectors (optimal assignment), which varies smoothly along the path
    even where eigenvalues pass close to each other.

    ``spectrum(s) -> (values (m,), vectors (m, m))`` of the state matrix (or the
    monodromy) at factor ``s``.  Returns the last step's (``s = 1``) flags (m,), values
    and vectors, in its order.
    """
    from scipy.optimize import linear_sum_assignment

    values, vectors = spectrum(start)
    flags = np.zeros(values.size, bool)
    flags[np.argsort(smallest(values), kind="stable")[:n_first]] = True
    prev = vectors / np.linalg.norm(vectors, axis=0)
    for factor in np.geomspace(start, 1.0, steps + 1)[1:]:
        values, vectors = spectrum(factor)
        vectors = vectors / np.linalg.norm(vectors, axis=0)
        rows, cols = linear_sum_assignment(-np.abs(prev.conj().T @ vectors))
        new = np.zeros(values.size, bool)
        new[cols] = flags[rows]
        flags, prev = new, vectors
    return flags, values, vectors


@dataclass(frozen=True)
class MixedEigen:
    """Eigenpairs of a mixed-order system (:func:`state_matrices`), ``Im lambda >= 0``.

    Attributes
    ----------
    eigenvalues : (k,) complex array
        Sorted by ``|lambda|``.
    vectors : (n, k) complex array
        The coordinates ``x`` of each eigenvector, normalized so that the second-order
        part has ``x^H M x = 1`` (unit length where that vanishes).
    first_order_root : (k,) bool array
        The roots that belong to the first-order coordinates, followed from where those
        equations are made fast (:func:`track_first_order_roots`: there they are the
        roots of most negative real part, far from the second-order system's).
    """

    eigenvalues: np.ndarray
    vectors: np.ndarray
    first_order_root: np.ndarray


def mixed_eigen(M, C, K, first) -> MixedEigen:
    """Eigenanalysis of ``M x'' + C x' + K x = 0`` with the first-order coordinates ``first``."""
    M, C, K = (np.asarray(a, dtype=float) for a in (M, C, K))
    first = np.asarray(first, bool)
    two = ~first

    def spectrum(factor):
        return sla.eig(state_matrices(M, slowed(C, first, factor), K, first))

    flags, lam, vec = track_first_order_roots(spectrum, int(first.sum()), lambda v: v.real)
    x = displacements(vec, first)
    tol = 1e-9 * max(1.0, np.abs(lam).max())
    keep = lam.imag > tol
    real = np.abs(lam.imag) <= tol
    lam_k = np.concatenate([lam[keep], lam[real].real.astype(complex)])
    x_k = np.concatenate([x[:, keep], x[:, real]], axis=1)
    f_k = np.concatenate([flags[keep], flags[real]])
    M_2 = M[np.ix_(two, two)]
    m_norm = np.abs(np.einsum("ik,ij,jk->k", x_k[two].conj(), M_2, x_k[two]))
    norm = np.where(m_norm > 1e-300, np.sqrt(m_norm), np.linalg.norm(x_k, axis=0))
    x_k = x_k / norm
    order = np.argsort(np.abs(lam_k), kind="stable")
    return MixedEigen(lam_k[order], x_k[:, order], f_k[order])
