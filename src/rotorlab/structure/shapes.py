"""Galerkin shape functions: non-rotating uniform-cantilever bending and torsion modes.

Bending (Euler-Bernoulli clamped-free beam, e.g. Blevins, *Formulas for Natural Frequency
and Mode Shape*, table 8-1):

    Psi_n(xi) = cosh(b xi) - cos(b xi) - sigma_n (sinh(b xi) - sin(b xi)),
    cos(b) cosh(b) = -1,  sigma_n = (cosh b + cos b) / (sinh b + sin b),

with ``xi = s / L`` and ``s`` the distance from the root.  The hyperbolic part is
evaluated as ``A e^{b(xi-1)} + B e^{-b xi}`` with ``A`` and ``B`` formed from bounded
quantities, so no ``cosh(b)`` is ever formed and high mode numbers stay accurate.

Torsion (clamped-free uniform shaft): ``Theta_n(xi) = sin((2n - 1) pi xi / 2)``.

A hinged root adds the rigid rotation ``xi`` (a straight line from the hinge) to the
bending set.
"""

from __future__ import annotations

from functools import cache

import numpy as np


@cache
def cantilever_eigenvalue(n: int) -> float:
    """Root ``b_n`` of ``cos(b) cosh(b) = -1`` (n = 1, 2, ...); b_1 = 1.8751040687."""
    from scipy.optimize import brentq  # here, not at import: ~0.3 s a command start-up needs not

    if n < 1:
        raise ValueError(f"mode number must be >= 1, got {n}")
    guess = (2 * n - 1) * np.pi / 2
    # cos b + 1/cosh b = 0 is the same equation without overflow.
    f = lambda b: np.cos(b) + 1.0 / np.cosh(b)  # noqa: E731
    return brentq(f, guess - 0.6, guess + 0.6, xtol=1e-14, rtol=1e-15, maxiter=200)


def cantilever_mode(n: int, xi: np.ndarray, derivative: int = 0) -> np.ndarray:
    """Evaluate ``d^k Psi_n / d xi^k`` (k = 0..3) of cantilever mode ``n`` at ``xi``."""
    b = cantilever_eigenvalue(n)
    xi = np.asarray(xi, dtype=float)
    eb = np.exp(-b)
    s, c = np.sin(b), np.cos(b)
    den = 1.0 - eb * eb + 2.0 * s * eb  # 2 e^{-b} (sinh b + sin b)
    sigma = (1.0 + eb * eb + 2.0 * c * eb) / den  # (cosh b + cos b) / (sinh b + sin b)
    # (1 - sigma) e^{b xi} / 2 = A e^{b (xi - 1)}, (1 + sigma) e^{-b xi} / 2 = B e^{-b xi}
    a_coef = (s - c - eb) / den
    b_coef = 0.5 * (1.0 + sigma)
    grow = a_coef * np.exp(b * (xi - 1.0))
    decay = b_coef * np.exp(-b * xi)
    sx, cx = np.sin(b * xi), np.cos(b * xi)
    if derivative == 0:
        return grow + decay - cx + sigma * sx
    if derivative == 1:
        return b * (grow - decay + sx + sigma * cx)
    if derivative == 2:
        return b**2 * (grow + decay + cx - sigma * sx)
    if derivative == 3:
        return b**3 * (grow - decay - sx - sigma * cx)
    raise ValueError(f"derivative must be 0..3, got {derivative}")


def bending_basis(n_modes: int, s: np.ndarray, length: float, rigid: bool = False, attachments=()):
    """Bending shape functions and their first two derivatives in ``s`` (m).

    Parameters
    ----------
    n_modes : int
        Number of cantilever modes.
    s : (n,) array
        Distance from the root (clamp or hinge), m, in ``[0, length]``.
    length : float
        Beam length ``L``, m.
    rigid : bool
        Prepend the rigid rotation ``s / L`` (hinged root).
    attachments : sequence of (a, b)
        Append, for each pair, the static deflection of a uniform cantilever under equal
        and opposite couples at ``s = a`` and ``s = b`` (curvature 1 on ``[a, b]``, 0
        elsewhere), scaled by ``1 / (L (b - a))``: an attachment mode that lets the
        Galerkin basis represent the kink an actuator's couples put in the blade (smooth
        cantilever modes have zero curvature at the tip and converge like 1/N there).

    Returns
    -------
    (phi, dphi, d2phi) : three (n_functions, n) arrays
        Values (dimensionless), slopes (1/m), curvatures (1/m^2).
    """
    xi = np.asarray(s, dtype=float) / length
    rows = [
        [cantilever_mode(k, xi, d) / length**d for d in range(3)] for k in range(1, n_modes + 1)
    ]
    if rigid:
        rows.insert(0, [xi, np.full_like(xi, 1.0 / length), np.zeros_like(xi)])
    s_arr = xi * length
    for a, b in attachments:
        k = 1.0 / (length * (b - a))
        inside = (s_arr >= a) & (s_arr <= b)
        beyond = s_arr > b
        f0 = np.where(
            inside, 0.5 * (s_arr - a) ** 2, np.where(beyond, (b - a) * (s_arr - 0.5 * (a + b)), 0.0)
        )
        f1 = np.where(inside, s_arr - a, np.where(beyond, b - a, 0.0))
        f2 = np.where(inside, 1.0, 0.0)
        rows.append([k * f0, k * f1, k * f2])
    arr = np.array(rows) if rows else np.zeros((0, 3, xi.size))
    return arr[:, 0, :], arr[:, 1, :], arr[:, 2, :]


def torsion_basis(n_modes: int, s: np.ndarray, length: float):
    """Torsion shape functions ``sin((2n-1) pi s / 2L)`` and slopes (1/m)."""
    xi = np.asarray(s, dtype=float) / length
    k = (2 * np.arange(1, n_modes + 1) - 1)[:, None] * np.pi / 2
    return np.sin(k * xi), k / length * np.cos(k * xi)
