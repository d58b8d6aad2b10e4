"""Floquet stability: Magnus (default) vs RK4 (shipped before it), batched vs by column.

bo105-smart trimmed at the seed's mu = 0.25 condition (4 deg shaft tilt, 25 kN, hub
moments 10 N m).  Measured in one run:

- the whole ``stability(trim, "floquet")`` (trim excluded) with the default sixth-order
  Magnus integrator (128 steps/rev) and with ``RK4()``, the integrator and step rule the
  analysis shipped with until the Magnus default (64 steps per cycle of the fastest
  mode), best of ``repeat``, interleaved; their ratio, and the ratio of the
  transition-matrix stage alone (``A(psi)`` at the integrator's nodes + integration), also
  for the fourth-order method and other step counts;
- the agreement of every mode below 6/rev with RK4 at twice its steps (the converged
  reference), for both integrators, and the Magnus step convergence (64 / 128 / 256
  steps per revolution);
- RK4 with all columns in one batched trajectory vs one column at a time, on the same
  samples of ``A(psi)`` (they agree to round-off, checked).
"""

from __future__ import annotations

import time

import _record
import numpy as np
from tests.reference.floquet import transition_matrix_by_columns

from rotorlab.analyses.stability import (
    StabilitySettings,
    _interpolant,
    periodic_matrices,
    stability,
    state_matrices,
)
from rotorlab.analyses.trim import trim
from rotorlab.definition import load_rotor
from rotorlab.definition.flight import FlightCondition, WindTunnelTrim
from rotorlab.solvers.eigen import quadratic_eigen
from rotorlab.solvers.floquet import RK4, Magnus, transition_matrix
from rotorlab.structure.beam import StructureSettings


def mode_differences(result, reference, max_frequency=6.0):
    """Largest differences of the modes below ``max_frequency`` (/rev).

    Relative in frequency and real part, and absolute in the real part (1/s).
    """
    by = {(m.label, m.order): m for m in reference.modes}
    df = dr = da = 0.0
    for m in result.modes:
        if m.frequency_per_rev >= max_frequency:
            continue
        r = by[m.label, m.order]
        df = max(df, abs(m.frequency_per_rev - r.frequency_per_rev) / r.frequency_per_rev)
        dr = max(dr, abs(m.real_part_per_s - r.real_part_per_s) / abs(r.real_part_per_s))
        da = max(da, abs(m.real_part_per_s - r.real_part_per_s))
    return {"frequency": df, "real_part": dr, "real_part_abs_per_s": da}


def run(structure=None, steps=1024, repeat=5):
    """Return the times (s), the ratios and the agreements."""
    structure = structure or StructureSettings()
    t0 = time.perf_counter()
    tr = trim(
        load_rotor("bo105-smart"),
        FlightCondition(advance_ratio=0.25, shaft_tilt_deg=4.0),
        WindTunnelTrim(thrust=25000.0, roll_moment=10.0, pitch_moment=10.0),
        structure=structure,
    )
    res = stability(tr, "floquet")
    full_s = time.perf_counter() - t0

    # Whole stability analysis, old integrator vs new (interleaved repeats).
    rk4, magnus = StabilitySettings(integrator=RK4()), StabilitySettings()
    t_rk4 = t_mag = float("inf")
    for _ in range(repeat):
        t_rk4 = min(t_rk4, _record.best(lambda: stability(tr, "floquet", rk4), 1)[0])
        t_mag = min(t_mag, _record.best(lambda: stability(tr, "floquet", magnus), 1)[0])
    old = stability(tr, "floquet", rk4)
    reference = stability(tr, "floquet", StabilitySettings(integrator=RK4(steps_per_cycle=128)))
    halving = {
        s: stability(
            tr, "floquet", StabilitySettings(integrator=Magnus(steps=s, steps_per_cycle=0))
        )
        for s in (64, 128, 256)
    }

    # The transition-matrix stage alone: A at the nodes + integration.
    om = tr.model.omega
    T = 2 * np.pi / om
    grid = 2 * np.pi * np.arange(32) / 32
    Mg, Cg, Kg = periodic_matrices(tr, grid)
    interp = _interpolant(Mg, Cg, Kg)
    fastest = np.abs(quadratic_eigen(Mg.mean(0), Cg.mean(0), Kg.mean(0)).eigenvalues).max() / om

    def A(t):
        return state_matrices(*interp(om * t))

    m_rk4 = _record.best(lambda: RK4().monodromy(A, T, fastest), max(1, repeat // 2))[0]
    m_mag = _record.best(lambda: Magnus().monodromy(A, T, fastest), repeat)[0]
    variants = {
        f"magnus{o}_{n}": _record.best(
            lambda o=o, n=n: Magnus(o, n).monodromy(A, T, fastest), repeat
        )[0]
        for o, n in ((4, 128), (4, 256), (6, 256))
    }

    # Batched columns vs one at a time (RK4, ``steps`` steps).
    psi = np.linspace(0, 2 * np.pi, 2 * steps + 1)
    As = state_matrices(*periodic_matrices(tr, psi))
    t = time.perf_counter()
    batched = transition_matrix(As, T)
    t_batched = time.perf_counter() - t
    t = time.perf_counter()
    columns = transition_matrix_by_columns(As, T)
    t_columns = time.perf_counter() - t
    return {
        "states": int(As.shape[-1]),
        "stability_rk4_s": t_rk4,
        "stability_magnus_s": t_mag,
        "ratio_stability_rk4_over_magnus": t_rk4 / t_mag,
        "monodromy_rk4_s": m_rk4,
        "monodromy_magnus_s": m_mag,
        "ratio_monodromy_rk4_over_magnus": m_rk4 / m_mag,
        "monodromy_other_magnus_s": variants,
        "steps_per_rev": {
            "rk4": old.extra["floquet_steps_per_rev"],
            "magnus": res.extra["floquet_steps_per_rev"],
        },
        "below_6_per_rev_vs_rk4_doubled": {
            "magnus": mode_differences(res, reference),
            "rk4": mode_differences(old, reference),
        },
        "magnus_step_halving": {
            "64_vs_128": mode_differences(halving[64], halving[128]),
            "128_vs_256": mode_differences(halving[128], halving[256]),
        },
        "rk4_steps": steps,
        "batched_s": t_batched,
        "columns_s": t_columns,
        "max_difference": float(np.abs(batched - columns).max() / np.abs(batched).max()),
        "speedup": t_columns / t_batched,
        "full_stability_wall_s": full_s,
    }


def main():
    p = _record.parser(__doc__, smoke="small blade model, as CI runs it")
    args = p.parse_args()
    res = run(StructureSettings(3, 3, 2), steps=256, repeat=2) if args.smoke else run()
    _record.emit(res, args.json)


if __name__ == "__main__":
    main()
