"""The blade's own modes by finite elements: a Galerkin basis that fits non-uniform blades.

Uniform-cantilever modes converge slowly, from above, on a blade with a stiffness step or
point masses (the bundled Bo105-type blades have a 3-4x step at 0.2 R).  The seed's method
is a projection on the non-rotating cantilever modes *of the blade itself*; this module
computes them: a fine finite-element model of the blade, one per bending direction and
one for torsion, solved once per rotor.

Elements: hierarchical p-elements (e.g. Szabo & Babuska, *Finite Element Analysis*, 1991,
ch. 3), one per quadrature segment of the beam, so that every Galerkin integral of the
basis is an integral of piecewise polynomials without a kink inside a segment:

- bending: C1, Hermite cubics (``w, w'`` per node) plus bubbles up to ``degree``;
  stiffness ``int EI N'' N''^T``, mass ``int m N N^T`` plus ``m_k N(s_k) N(s_k)^T`` per
  point mass;
- torsion: C0 (the twist rate jumps where GJ does), linear plus bubbles; stiffness
  ``int GJ N' N'^T``, inertia ``int I_p N N^T`` plus ``m_k (e_k^2 + h_k^2)``.

Optionally (``rotating=True``) at the nominal rotor speed ``Omega``: centrifugal stiffening
``int T N' N'^T`` (T the tension, point masses included), lag softening
``-Omega^2 int m N N^T``, torsion's propeller moment ``Omega^2 int (I_yy - I_zz) N N^T``
and trapeze ``int T k_A^2 N' N'^T``: the uncoupled rotating modes at zero pitch.
Elements never straddle a property break, so each element integral is exact with Gauss
points for the piecewise-linear tables.

The mode shapes are then smooth functions of ``s`` (piecewise polynomials), evaluated with
their derivatives wherever the Galerkin quadrature needs them.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cache

import numpy as np
from scipy.linalg import eigh

from ..threads import single_blas_thread


@cache
def _local_polynomials(kind: str, degree: int):
    """Monomial coefficients in ``t`` of an element's local functions, and their h-scaling.

    Bending: Hermite cubics for ``w_a, w'_a, w_b, w'_b`` and bubbles
    ``16 t^2 (1 - t)^2 P_k(2t - 1)`` (value and slope zero at both ends), k = 0..degree-4.
    Torsion: linear ``1 - t, t`` and bubbles ``4 t (1 - t) P_k(2t - 1)``, k = 0..degree-2.
    Returns ``(coefficients (n_local, degree + 1), slope_dof (n_local,) bool)``.
    """
    P = np.polynomial.Polynomial
    t = P([0.0, 1.0])
    legendre = [P(np.polynomial.legendre.leg2poly([0] * k + [1]))(2 * t - 1) for k in range(degree)]
    if kind == "bending":
        ends = [1 - 3 * t**2 + 2 * t**3, t - 2 * t**2 + t**3, 3 * t**2 - 2 * t**3, t**3 - t**2]
        bubble = 16 * t**2 * (1 - t) ** 2
        funcs = ends + [bubble * legendre[k] for k in range(degree - 3)]
        slope = [False, True, False, True] + [False] * (degree - 3)
    else:
        bubble = 4 * t * (1 - t)
        funcs = [1 - t, t] + [bubble * legendre[k] for k in range(degree - 1)]
        slope = [False] * (degree + 1)
    coef = np.zeros((len(funcs), degree + 1))
    for i, f in enumerate(funcs):
        c = f.coef
        coef[i, : c.size] = c
    slope = np.array(slope)
    coef.setflags(write=False)
    slope.setflags(write=False)
    return coef, slope


@cache
def _derivative_coefficients(kind: str, degree: int, derivative: int) -> np.ndarray:
    """Monomial coefficients of ``d^k N_i / dt^k`` (n_local, degree + 1 - k), read-only."""
    coef = _local_polynomials(kind, degree)[0]
    c = np.polynomial.polynomial.polyder(coef.T, derivative).T if derivative else coef
    c = np.ascontiguousarray(c)
    c.setflags(write=False)
    return c


def _shapes(kind, degree, t, h, derivative):
    """``d^k N_i / ds^k`` of the local functions at local ``t`` on elements of length ``h``."""
    coef, slope = _local_polynomials(kind, degree)
    t, h = np.broadcast_arrays(np.asarray(t, float), np.asarray(h, float))
    c = _derivative_coefficients(kind, degree, derivative)
    values = (
        np.polynomial.polynomial.polyval(t, c.T)
        if c.shape[1]
        else np.zeros((coef.shape[0], *t.shape))
    )
    return values * np.where(slope[(...,) + (None,) * t.ndim], h, 1.0) / h**derivative


@dataclass(frozen=True)
class FEModes:
    """Mode shapes of a finite-element model, evaluable with derivatives.

    Attributes
    ----------
    kind : {"bending", "torsion"}
        C1 elements (Hermite cubic plus bubbles) or C0 elements (linear plus bubbles).
    degree : int
        Polynomial degree of the elements.
    mesh : (n_el + 1,) array
        Element ends, m, as distances ``s`` from the root.
    dofs : (n_modes, n_el, n_local) array
        Each mode's local dof values on every element.
    frequencies : (n_modes,) array
        The finite-element model's natural frequencies, rad/s.
    """

    kind: str
    degree: int
    mesh: np.ndarray
    dofs: np.ndarray
    frequencies: np.ndarray

    def __call__(self, s, derivative: int = 0) -> np.ndarray:
        """``d^k phi_j / ds^k`` at ``s`` (m), (n_modes, n): k = 0..2 (bending), 0..1 (torsion)."""
        top = 2 if self.kind == "bending" else 1
        if not 0 <= derivative <= top:
            raise ValueError(f"{self.kind} modes have derivatives 0..{top}, got {derivative}")
        s = np.asarray(s, dtype=float)
        mesh = self.mesh
        e = np.clip(np.searchsorted(mesh, s, side="right") - 1, 0, mesh.size - 2)
        h = mesh[e + 1] - mesh[e]
        shape = _shapes(self.kind, self.degree, (s - mesh[e]) / h, h, derivative)
        return np.einsum("jnl,ln->jn", self.dofs[:, e, :], shape)


def _dof_map(kind, degree, n_el):
    """Global dof index of every element's local dofs (n_el, n_local), and the dof count."""
    per_node = 2 if kind == "bending" else 1
    n_bubbles = degree - 3 if kind == "bending" else degree - 1
    nodes = per_node * np.arange(n_el)[:, None] + np.arange(2 * per_node)
    first = per_node * (n_el + 1)
    bubbles = first + n_bubbles * np.arange(n_el)[:, None] + np.arange(n_bubbles)
    return np.concatenate([nodes, bubbles], axis=1), first + n_bubbles * n_el


def _assemble(kind, degree, mesh, integrands):
    """Global matrices ``sum_e int c(s) D^a N D^b N^T ds`` for ``integrands``: (c, a, b) triples.

    ``c`` is a callable of an array of ``s``; Gauss points enough for the polynomial parts.
    """
    n_el = mesh.size - 1
    idx, n_dof = _dof_map(kind, degree, n_el)
    t, w = np.polynomial.legendre.leggauss(degree + 3)
    t = 0.5 * (t + 1)
    h = np.diff(mesh)[:, None]
    s = mesh[:-1, None] + h * t
    w = 0.5 * h * w
    out = []
    for group in integrands:
        blocks = 0.0
        for coeff, a, b in group:
            na, nb = _shapes(kind, degree, t, h, a), _shapes(kind, degree, t, h, b)
            c = coeff(s.ravel()).reshape(s.shape) * w
            blocks = blocks + np.einsum("ieg,eg,jeg->eij", na, c, nb)
        mat = np.zeros((n_dof, n_dof))
        np.add.at(mat, (idx[:, :, None], idx[:, None, :]), blocks)
        out.append(mat)
    return out, idx, n_dof


def _point_terms(kind, degree, mesh, idx, mat, points):
    """Add ``c_k N(s_k) N(s_k)^T`` for each ``(s_k, c_k)`` in ``points`` to ``mat``."""
    for s_k, c_k in points:
        e = int(min(max(np.searchsorted(mesh, s_k, side="right") - 1, 0), mesh.size - 2))
        h = mesh[e + 1] - mesh[e]
        n = _shapes(kind, degree, np.array((s_k - mesh[e]) / h), h, 0)
        mat[np.ix_(idx[e], idx[e])] += c_k * np.outer(n, n)


def _solve(K, M, constrained, n_modes, idx, kind, degree, mesh) -> FEModes:
    """Lowest ``n_modes`` of ``K x = w^2 M x`` with the ``constrained`` dofs held at zero."""
    free = np.setdiff1d(np.arange(K.shape[0]), constrained)
    n_modes = min(n_modes, free.size)
    if n_modes == 0:
        return FEModes(kind, degree, mesh, np.zeros((0, *idx.shape)), np.zeros(0))
    # One BLAS thread and the full "gv" driver: at ~150 dofs threads only contend (a loaded
    # 2-core machine took 1.3 s instead of 17 ms), and the subset driver is slower still.
    with single_blas_thread():
        w2, x = eigh(K[np.ix_(free, free)], M[np.ix_(free, free)], driver="gv")
    w2, x = w2[:n_modes], x[:, :n_modes]
    full = np.zeros((K.shape[0], n_modes))
    full[free] = x
    dofs = full.T[:, idx]
    # Scale each mode to a largest value of 1 at the nodes, tip value positive.
    node_values = dofs[:, :, 0 :: 2 if kind == "bending" else 1][:, :, :2]
    big = np.max(np.abs(node_values.reshape(n_modes, -1)), axis=1)
    tip = node_values[:, -1, -1]
    scale = np.where(tip < 0, -1.0, 1.0) / np.where(big > 0, big, 1.0)
    return FEModes(kind, degree, mesh, dofs * scale[:, None, None], np.sqrt(np.clip(w2, 0, None)))


def bending_modes(
    mesh, stiffness, mass, n_modes, tension=None, softening=0.0, point_masses=(), degree=5
) -> FEModes:
    """Lowest bending modes of a non-uniform beam clamped at ``s = 0``.

    Parameters
    ----------
    mesh : (n_el + 1,) array
        Element ends, m, from the root (0) to the tip; keep every property break.
    stiffness, mass : callable
        ``EI(s)`` (N m^2) and ``m(s)`` (kg/m) at arrays of ``s``.
    n_modes : int
        Modes kept, lowest first.
    tension : callable, optional
        Axial tension ``T(s)`` (N): geometric stiffness ``int T N' N'^T``.
    softening : float
        ``Omega^2`` (1/s^2) of the lag equation's centrifugal softening ``-Omega^2 m v``.
    point_masses : sequence of (s_k, m_k)
        Concentrated masses, m and kg.
    degree : int
        Element polynomial degree, >= 3.

    Returns
    -------
    FEModes
        Shapes scaled to a largest nodal ``|w|`` of 1, tip positive.
    """
    mesh = np.asarray(mesh, dtype=float)
    k_terms = [(stiffness, 2, 2)]
    if tension is not None:
        k_terms.append((tension, 1, 1))
    (K, M), idx, _ = _assemble("bending", degree, mesh, [k_terms, [(mass, 0, 0)]])
    _point_terms("bending", degree, mesh, idx, M, point_masses)
    K = K - softening * M
    return _solve(K, M, [0, 1], n_modes, idx, "bending", degree, mesh)


def torsion_modes(
    mesh, stiffness, inertia, n_modes, point_inertias=(), potential=None, degree=5
) -> FEModes:
    """Lowest torsion modes of a non-uniform shaft clamped at ``s = 0``.

    Parameters
    ----------
    mesh : (n_el + 1,) array
        Element ends, m.
    stiffness, inertia : callable
        ``GJ(s)`` (N m^2) and the polar mass moment ``I_p(s)`` (kg m) at arrays of ``s``.
    n_modes : int
        Modes kept.
    point_inertias : sequence of (s_k, J_k)
        Concentrated polar moments (kg m^2) of point masses about the elastic axis.
    potential : tuple of callables, optional
        ``(g, k)``: an added stiffness ``int g N' N'^T + k N N^T`` (trapeze and propeller
        moment of a rotating blade), N m^2 and N.
    degree : int
        Element polynomial degree, >= 1.
    """
    mesh = np.asarray(mesh, dtype=float)
    k_terms = [(stiffness, 1, 1)]
    if potential is not None:
        k_terms += [(potential[0], 1, 1), (potential[1], 0, 0)]
    (K, M), idx, _ = _assemble("torsion", degree, mesh, [k_terms, [(inertia, 0, 0)]])
    _point_terms("torsion", degree, mesh, idx, M, point_inertias)
    return _solve(K, M, [0], n_modes, idx, "torsion", degree, mesh)
