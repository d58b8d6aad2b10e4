"""Harmonic balance vs time marching to the same periodic solution (ratio benchmark).

At a seed trimmed condition (bo105-smart, mu = 0.15, shaft 2 deg, T = 25000 N, moments
10 N m; no reverse flow on the aerodynamic span, so both methods converge to 1e-6) the
blade's periodic response is found twice from the same residual:

- harmonic balance (8 harmonics, 32 azimuths, Newton), from an undeformed blade;
- time marching (RK4, 256 steps per revolution) with the periodic state found by
  shooting (monodromy from 2n perturbed trajectories integrated in one batch), from rest.

Both are timed (best of ``repeat``) and compared with a 16-harmonic reference; the
ratio of times is reported.  Also reported: the wall time of the whole coupled trim of
bo105-smart at mu = 0.25 (shaft 4 deg).
"""

from __future__ import annotations

import time

import _record
import numpy as np
from tests.reference.shooting import blade_periodic_shooting

from rotorlab.analyses.trim import trim
from rotorlab.definition import load_rotor
from rotorlab.definition.flight import FlightCondition, WindTunnelTrim
from rotorlab.structure.beam import StructureSettings


def _hb(model, op, harmonics, tol):
    return model.periodic_response(op, harmonics=harmonics, tol=tol)


def run(structure=None, steps=256, repeat=1):
    """Time both paths; return times (s), accuracies and the ratio."""
    structure = structure or StructureSettings()
    target = WindTunnelTrim(thrust=25000.0, roll_moment=10.0, pitch_moment=10.0)
    t0 = time.perf_counter()
    trim(
        load_rotor("bo105-smart"),
        FlightCondition(advance_ratio=0.25, shaft_tilt_deg=4.0),
        target,
        structure=structure,
    )
    trim_s = time.perf_counter() - t0
    tr = trim(
        load_rotor("bo105-smart"),
        FlightCondition(advance_ratio=0.15, shaft_tilt_deg=2.0),
        target,
        structure=structure,
    )
    model, op = tr.model, tr.operating_point()
    ref = _hb(model, op, 16, 1e-9)
    n = model.beam.n_dof

    best_hb, best_tm = np.inf, np.inf
    for _ in range(repeat):
        t = time.perf_counter()
        hb = _hb(model, op, 8, 1e-8)
        best_hb = min(best_hb, time.perf_counter() - t)
        scale = np.abs(ref.coefficients).max(axis=0) + 1e-4
        t = time.perf_counter()
        sh = blade_periodic_shooting(model, op, steps, scale, tol=1e-9)
        best_tm = min(best_tm, time.perf_counter() - t)
    psi = model.omega * sh.times
    q_ref, _, _ = ref.samples(model.omega, psi)
    q_hb, _, _ = hb.samples(model.omega, psi)
    size = np.abs(q_ref).max()
    return {
        "n_dof": n,
        "trim_wall_s_mu025": trim_s,
        "hb_s": best_hb,
        "time_marching_s": best_tm,
        "shooting_iterations": sh.nit,
        "hb_error": float(np.abs(q_hb - q_ref).max() / size),
        "time_marching_error": float(np.abs(sh.q - q_ref).max() / size),
        "speedup_hb_over_time_marching": best_tm / best_hb,
    }


def main():
    p = _record.parser(__doc__, smoke="small blade model, as CI runs it")
    args = p.parse_args()
    res = run(StructureSettings(3, 3, 2), steps=128) if args.smoke else run()
    _record.emit(res, args.json)


if __name__ == "__main__":
    main()
