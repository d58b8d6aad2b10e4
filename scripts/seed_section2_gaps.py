"""The seed's section 2 magnitudes: which unknown inputs close the two gaps.

The seed's blade with m1 = m2 = 0.25 kg, M = 1.5 kg, MRF 50 % and 15 SMA ribbons morphs
by -2.2 deg in hover at 25 kN, and the seed finds the fully actuated blade unstable;
``bo105-morph-masses`` gives -0.64 deg and stays stable.  This script runs the bundled
sweep ``seed-section2-gaps`` (the masses' vertical offset x the tip region's flap
stiffness x the SMA rod's lever and outboard end; ``rotorlab sweep seed-section2-gaps``
computes the same cases) and prints, as Markdown:

1. Delta theta (deg) and the least-damped hover mode (real part, 1/s) of every case;
2. the cases that reach the seed's -2.2 deg, and whether they are stable;
3. a convergence check of the case nearest -2.2 deg: the default basis against 12 flap,
   12 lag, 8 torsion shape functions.

Usage::

    python3 scripts/seed_section2_gaps.py [--store FILE] [--workers N]
"""

from __future__ import annotations

import argparse
import sys
import time

SEED_DELTA_THETA_DEG = -2.2


def _key(r):
    p = r["params"]
    return (p["point_masses.m1.vertical_offset"], -p["blade.flap_stiffness"],
            -p["sma_actuators.sma1.offset"], p["sma_actuators.sma1.end"])  # fmt: skip


def main(argv=None) -> int:
    """Run the sweep (or read its store) and print the tables."""
    from rotorlab.analyses.sweep import (
        apply_parameters,
        expand_tied,
        parameter_specs,
        sweep_records,
    )
    from rotorlab.definition import load_rotor, rotor_from_dict
    from rotorlab.definition.sweep import load_sweep

    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--store", help="an existing store of the sweep (default: run it)")
    ap.add_argument("--workers", type=int, default=None)
    args = ap.parse_args(argv)
    sweep, base = load_sweep("seed-section2-gaps")
    t0 = time.perf_counter()
    recs = sorted((r for r in sweep_records(sweep, base, args.store, args.workers)
                   if r["status"] == "ok"), key=_key)  # fmt: skip
    print(f"{len(recs)} cases, {time.perf_counter() - t0:.1f} s\n")
    ends = sorted({r["params"]["sma_actuators.sma1.end"] for r in recs})
    offs = sorted({r["params"]["sma_actuators.sma1.offset"] for r in recs}, reverse=True)
    cols = [(o, e) for o in offs for e in ends]
    print(
        "| mass offset (mm) | tip flap EI | "
        + " | ".join(f"rod {-1e3 * o:.0f} mm below, to {e:.2f}R" for o, e in cols)
        + " |"
    )
    print("|---|---|" + "---|" * len(cols))
    rows: dict = {}
    for r in recs:
        p = r["params"]
        k = (p["point_masses.m1.vertical_offset"], p["blade.flap_stiffness"])
        rows.setdefault(k, {})[(p["sma_actuators.sma1.offset"], p["sma_actuators.sma1.end"])] = r
    for (voff, ei), cells in sorted(rows.items(), key=lambda kv: (kv[0][0], -kv[0][1])):
        txt = []
        for c in cols:
            m = cells[c]["metrics"]
            flag = " **unstable**" if m["hover_least_damping_per_s"] > 0 else ""
            txt.append(f"{m['delta_theta_deg']:.2f} / {m['hover_least_damping_per_s']:+.3f}{flag}")
        print(f"| {1e3 * voff:.0f} | x {ei:g} | " + " | ".join(txt) + " |")
    print("\n(each cell: Delta theta in deg / least-damped hover real part in 1/s)\n")
    reach = [r for r in recs if r["metrics"]["delta_theta_deg"] <= SEED_DELTA_THETA_DEG]
    print(f"cases reaching {SEED_DELTA_THETA_DEG} deg: {len(reach)}")
    for r in reach:
        m = r["metrics"]
        print(
            f"  {r['params']}: {m['delta_theta_deg']:.3f} deg, "
            f"{m['hover_least_damped_mode']} {m['hover_least_damping_per_s']:+.4f} 1/s"
        )
    unstable = [r for r in recs if r["metrics"]["hover_least_damping_per_s"] > 0]
    print(
        f"unstable cases: {len(unstable)} of {len(recs)}; their modes: "
        f"{sorted({r['metrics']['hover_least_damped_mode'] for r in unstable})}\n"
    )

    # Convergence of the case nearest the seed's number.
    from rotorlab.analyses.morph import morph
    from rotorlab.structure.beam import StructureSettings

    near = min(recs, key=lambda r: abs(r["metrics"]["delta_theta_deg"] - SEED_DELTA_THETA_DEG))
    rotor0 = load_rotor(sweep.rotor, relative_to=base)
    rd, _ = apply_parameters(rotor0.model_dump(mode="python", exclude_none=True), {},
                             expand_tied(sweep, near["params"]), parameter_specs(sweep))  # fmt: skip
    rotor = rotor_from_dict(rd, source="nearest case")
    print(f"convergence of the case nearest {SEED_DELTA_THETA_DEG} deg: {near['params']}\n")
    print("| basis (flap / lag / torsion) | Delta theta (deg) | least-damped hover mode (1/s) |")
    print("|---|---|---|")
    for n in ((8, 8, 5), (12, 12, 8)):
        s = StructureSettings(n_flap=n[0], n_lag=n[1], n_torsion=n[2])
        res = morph(rotor, thrust=sweep.hover_thrust, structure=s, with_stability=True)
        modes = [m for m in res.stability.modes if m.frequency_per_rev < 6.0]
        print(
            f"| {n[0]} / {n[1]} / {n[2]} | {res.delta_theta_deg:.3f} | {modes[0].label} "
            f"{modes[0].order} {modes[0].frequency_per_rev:.2f}/rev "
            f"{modes[0].real_part_per_s:+.4f} |"
        )
    return 0


if __name__ == "__main__":
    sys.exit(main())
