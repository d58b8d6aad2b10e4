"""Batched residual + linearization vs a per-azimuth Python loop (ratio benchmark).

The kernel every later solver calls: the blade residual and its Jacobians
dR/dq, dR/dq', dR/dq'' at every azimuth of a harmonic-balance grid.  The batched path
evaluates all azimuths in one call of ``BeamModel.residual`` and ``BeamModel.jacobians``;
the naive path loops over azimuths in Python, calling the same physics one azimuth at a
time and linearizing it by complex-step perturbation of each modal coordinate.  Both give
identical numbers (checked); the ratio of their best-of-N times is reported.
"""

from __future__ import annotations

import _record
import numpy as np
from tests.reference.complex_step import complex_step_jacobians

from rotorlab.definition import load_rotor
from rotorlab.structure.beam import StructureSettings, build_beam


def run(n_psi=64, repeat=5, settings=None):
    """Time both paths; return a dict with the times (s) and the speed-up ratio."""
    beam = build_beam(load_rotor("bo105-smart"), settings or StructureSettings())
    rng = np.random.default_rng(1)
    q = rng.normal(size=(n_psi, beam.n_dof)) * 0.01
    qd, qdd = q * 40.0, q * 2000.0
    psi = np.linspace(0, 2 * np.pi, n_psi, endpoint=False)
    theta = 0.1 + 0.05 * np.cos(psi)

    def batched():
        r = beam.residual(q, qd, qdd, theta_c=theta)
        return r, beam.jacobians(q, qd, qdd, theta_c=theta)

    def looped():
        rs, js = [], []
        for i in range(n_psi):
            rs.append(beam.residual(q[i], qd[i], qdd[i], theta_c=theta[i]))
            js.append(complex_step_jacobians(beam.residual, q[i], qd[i], qdd[i], theta_c=theta[i]))
        return np.array(rs), {k: np.array([j[k] for j in js]) for k in js[0]}

    t_b, (r_b, j_b) = _record.best(batched, repeat)
    t_l, (r_l, j_l) = _record.best(looped, repeat)
    np.testing.assert_allclose(r_b, r_l, rtol=1e-12, atol=1e-9)
    for k in j_b:
        np.testing.assert_allclose(j_b[k], j_l[k], rtol=1e-10, atol=1e-8)
    return {
        "n_psi": n_psi,
        "n_dof": beam.n_dof,
        "n_nodes": int(beam.r.size),
        "batched_s": t_b,
        "loop_s": t_l,
        "speedup": t_l / t_b,
    }


def main():
    p = _record.parser(__doc__, smoke="small size, as CI runs it")
    args = p.parse_args()
    res = run(n_psi=16, repeat=3, settings=StructureSettings(4, 4, 2)) if args.smoke else run()
    _record.emit(res, args.json)


if __name__ == "__main__":
    main()
