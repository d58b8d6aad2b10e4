"""Spanwise Gauss-Legendre quadrature split at property breaks."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class SpanQuadrature:
    """Quadrature nodes and weights on ``[r_start, r_end]``.

    Attributes
    ----------
    r : (n,) array
        Node radii, m from the rotation axis.
    weight : (n,) array
        Weights, m; ``sum(weight * f(r))`` approximates ``integral f dr``.
    """

    r: np.ndarray
    weight: np.ndarray

    def integrate(self, values: np.ndarray) -> np.ndarray:
        """Integrate ``values`` sampled at ``r`` (last axis) over the span."""
        return values @ self.weight


def gauss_segments(breaks, points_per_segment: int = 8) -> SpanQuadrature:
    """Gauss-Legendre rule with ``points_per_segment`` nodes between consecutive breaks.

    Parameters
    ----------
    breaks : sequence of float
        Increasing radii (m) where the integrand may have a kink or a step; duplicates
        and unsorted input are cleaned up.  Exact for piecewise polynomials of degree
        ``2 * points_per_segment - 1`` with breaks at these radii.
    points_per_segment : int
        Nodes per segment, >= 1.
    """
    b = np.unique(np.asarray(breaks, dtype=float))
    if b.size < 2:
        raise ValueError("need at least two distinct break points")
    if points_per_segment < 1:
        raise ValueError(f"points_per_segment must be >= 1, got {points_per_segment}")
    xi, wi = np.polynomial.legendre.leggauss(points_per_segment)
    half = 0.5 * np.diff(b)
    mid = 0.5 * (b[1:] + b[:-1])
    r = (mid[:, None] + half[:, None] * xi[None, :]).ravel()
    w = (half[:, None] * wi[None, :]).ravel()
    return SpanQuadrature(r=r, weight=w)


def running_integral(integrand, x, breaks, points_per_segment: int = 6) -> np.ndarray:
    """``int_{breaks[0]}^{x} f(r) dr`` at every ``x`` at once (..., n_x).

    ``integrand(r)`` returns (..., n_r) values at an array of radii.  The span is cut at
    ``breaks`` and at every ``x``, and each piece gets a Gauss-Legendre rule, so the result
    is exact for integrands that are piecewise polynomials of degree
    ``2 * points_per_segment - 1`` between breaks (the same rule as :func:`gauss_segments`).
    """
    x = np.asarray(x, dtype=float)
    grid = np.unique(np.concatenate([np.asarray(breaks, dtype=float), x.ravel()]))
    xi, wi = np.polynomial.legendre.leggauss(points_per_segment)
    half = 0.5 * np.diff(grid)
    mid = 0.5 * (grid[1:] + grid[:-1])
    r = (mid[:, None] + half[:, None] * xi).ravel()
    values = np.asarray(integrand(r))
    values = values.reshape(*values.shape[:-1], half.size, points_per_segment)
    pieces = values @ wi * half
    cumulative = np.concatenate([np.zeros((*pieces.shape[:-1], 1)), np.cumsum(pieces, -1)], -1)
    return cumulative[..., np.searchsorted(grid, x)]
