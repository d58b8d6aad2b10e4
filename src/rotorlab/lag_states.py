"""Layout of the aerodynamic lag states of a blade (``IndicialGreenberg``).

The lag-state field ``x_i(r, t)`` of each indicial term ``i`` is carried on the
aerodynamic quadrature nodes ``r_j`` (the nodes of nonzero aerodynamic weight
``w_j``), either one state per node or expanded as ``x_i(r_j) = sum_p Phi_jp X_ip`` in
``P`` polynomials of the radius made orthonormal in the quadrature's inner product,
``Phi^T W Phi = I``.  The lag equations ``dx_i/dt = g_i`` then hold in the Galerkin
sense, ``dX_i/dt = Psi g_i`` with ``Psi = Phi^T W`` (one state per node: ``Phi = Psi = I``).
The blade's unknowns are ``[q, X]``: the modal coordinates, then ``X`` term-major
(``X[i P + p]``).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.polynomial import legendre


@dataclass(frozen=True)
class LagStateLayout:
    """Where the lag states live and how they map onto the nodes.

    Attributes
    ----------
    n_terms : int
        Indicial terms (states per section).
    phi : (n_nodes, P) array
        Nodal values of the spanwise functions (zero rows at nodes without aerodynamics).
    psi : (P, n_nodes) array
        Galerkin projection ``Phi^T W`` (zero columns there too); ``psi @ phi = I``.
    mask : (n_nodes,) array
        1 at aerodynamic nodes, 0 elsewhere.
    """

    n_terms: int
    phi: np.ndarray
    psi: np.ndarray
    mask: np.ndarray

    @property
    def per_term(self) -> int:
        """Spanwise states ``P`` per term."""
        return self.phi.shape[1]

    @property
    def size(self) -> int:
        """Lag states of one blade, ``n_terms P``."""
        return self.n_terms * self.per_term

    def nodal(self, X) -> tuple:
        """``x_i`` at every node (tuple of ``n_terms`` arrays ``(..., n_nodes)``) from ``X``."""
        P = self.per_term
        return tuple(X[..., i * P : (i + 1) * P] @ self.phi.T for i in range(self.n_terms))

    def project(self, values) -> np.ndarray:
        """``Psi g_i`` of nodal values (``n_terms`` arrays ``(..., n_nodes)``): ``(..., n_terms P)``."""
        return np.concatenate([v @ self.psi.T for v in values], axis=-1)


def lag_state_layout(n_terms: int, r, weight, terms: int | None) -> LagStateLayout:
    """Build the layout on nodes ``r`` (m) of aerodynamic weights ``weight`` (m).

    ``terms`` polynomials (Legendre in the radius scaled to [-1, 1] over the aerodynamic
    nodes, orthonormalized by a QR factorization of ``W^1/2 V``), or ``None`` for one
    state per aerodynamic node.
    """
    r = np.asarray(r, float)
    weight = np.asarray(weight, float)
    nodes = np.flatnonzero(weight > 0)
    mask = (weight > 0).astype(float)
    if terms is None:
        phi = np.zeros((r.size, nodes.size))
        phi[nodes, np.arange(nodes.size)] = 1.0
        return LagStateLayout(n_terms, phi, phi.T.copy(), mask)
    if terms > nodes.size:
        raise ValueError(
            f"IndicialGreenberg.spanwise_terms = {terms} exceeds the {nodes.size} aerodynamic nodes"
        )
    rn = r[nodes]
    s = 2.0 * (rn - rn.min()) / (rn.max() - rn.min()) - 1.0
    V = legendre.legvander(s, terms - 1)
    sw = np.sqrt(weight[nodes])
    _, upper = np.linalg.qr(sw[:, None] * V)
    basis = np.linalg.solve(upper.T, V.T).T  # V R^-1: orthonormal in sum_j w_j f g
    phi = np.zeros((r.size, terms))
    phi[nodes] = basis
    psi = (phi * weight[:, None]).T
    return LagStateLayout(n_terms, phi, psi, mask)
