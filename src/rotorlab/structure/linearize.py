"""Linearization of the blade residual by complex-step differentiation.

``dR/dq = Im R(q + i h e_k) / h`` is exact to round-off for any analytic residual
(Squire & Trapp, SIAM Review 40, 1998; Martins, Sturdza & Alonso, ACM TOMS 29, 2003), so
trim, stability and modes all use the linearization of the one residual, never a second
hand-written one.  All ``n`` perturbations are evaluated in one batched call.
"""

from __future__ import annotations

import numpy as np

_H = 1e-30


def complex_step_jacobians(fun, q, qd, qdd, wrt=("q", "qd", "qdd"), **kwargs):
    """Jacobians of ``fun(q, qd, qdd, **kwargs)`` with respect to the chosen arguments.

    Parameters
    ----------
    fun : callable
        Batched residual ``(..., n) -> (..., n)``, complex-safe.
    q, qd, qdd : (..., n) arrays
        Point of linearization (batched over leading axes).
    wrt : tuple of {"q", "qd", "qdd"}
        Which Jacobians to return.
    **kwargs
        Passed to ``fun``; array values must broadcast against the leading axes.

    Returns
    -------
    dict of str -> (..., n, n) array
        ``J[..., i, k] = dR_i / dx_k``.
    """
    base = {"q": np.asarray(q, float), "qd": np.asarray(qd, float), "qdd": np.asarray(qdd, float)}
    n = base["q"].shape[-1]
    eye = np.eye(n) * (1j * _H)
    kw = {k: (np.asarray(v)[..., None] if np.ndim(v) else v) for k, v in kwargs.items()}
    out = {}
    for name in wrt:
        args = {k: np.broadcast_to(v[..., None, :], (*v.shape[:-1], n, n)) for k, v in base.items()}
        args[name] = args[name] + eye
        res = fun(args["q"], args["qd"], args["qdd"], **kw)  # (..., k, i)
        out[name] = np.swapaxes(res.imag / _H, -1, -2)
    return out


class _RecordingDict(dict):
    """A dict that records which keys are read."""

    def __init__(self, data):
        super().__init__(data)
        self.read = set()

    def __getitem__(self, key):
        self.read.add(key)
        return super().__getitem__(key)


def inputs_read(fun, z: dict) -> set:
    """Names of the entries of ``z`` that ``fun(z)`` reads (one evaluation).

    The nodal linearizations perturb exactly these, so an input a density starts to read
    gets its derivative without a hand-kept list, and one it does not read costs nothing.
    """
    recorder = _RecordingDict(z)
    fun(recorder)
    return recorder.read


def nodal_jacobians(fun, z: dict, dz: dict, wrt=("q", "qd", "qdd")) -> dict:
    """Exact ``d fun / dx`` of a pointwise density of the nodal inputs ``z``.

    ``fun(z) -> (..., nodes, c)`` (e.g. root-load densities); ``dz[x][b]`` is
    ``dz_b/dx`` as ``(..., n_dof, nodes)``.  Each input ``fun`` reads (and some ``x``
    moves) is perturbed by complex step once, however many ``x`` it enters, and the
    result is assembled as ``sum_b (df/dz_b)^T (dz_b/dx)^T`` by matrix products.

    Returns ``{x: (..., c, n_dof)}``.
    """
    read = inputs_read(fun, z) & {b for x in wrt for b in dz[x]}
    deriv = {}
    for name in sorted(read):
        zc = dict(z)
        zc[name] = z[name] + 1j * _H
        deriv[name] = np.swapaxes(fun(zc).imag / _H, -1, -2)  # (..., c, nodes)
    out = {}
    for x in wrt:
        total = 0.0
        for name, e in dz[x].items():
            if name in deriv:
                total = total + deriv[name] @ np.swapaxes(e, -1, -2)
        out[x] = total
    return out
