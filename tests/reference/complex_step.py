"""Jacobians by complex step, all ``n`` perturbations in one batched call.

``dR/dq = Im R(q + i h e_k) / h`` is exact to round-off for any analytic residual
(Squire & Trapp, SIAM Review 40, 1998; Martins, Sturdza & Alonso, ACM TOMS 29, 2003): the
independent linearization the assembled (dual-number) Jacobians are tested against.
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


def trimmed_jacobian_errors(trim_result, psi) -> dict:
    """Largest difference of a trimmed model's residual Jacobians from complex step.

    At the harmonic-balance state at azimuths ``psi``, relative to each Jacobian's largest
    entry: ``{"q": ..., "qd": ..., "qdd": ...}``.
    """
    model, op = trim_result.model, trim_result.operating_point()
    psi = np.asarray(psi, float)
    x, xd, xdd = trim_result.hb.samples(model.omega, psi)
    exact = model.jacobians(x, xd, xdd, psi, op)
    ref = complex_step_jacobians(lambda a, b, c, psi: model.residual(a, b, c, psi, op),
                                 x, xd, xdd, psi=psi)  # fmt: skip
    return {k: float(np.abs(exact[k] - ref[k]).max() / np.abs(ref[k]).max()) for k in exact}
