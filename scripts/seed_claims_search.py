"""The seed's forward-flight claims judged together: the joint search and its best case.

Runs (or resumes, ``--store``) the bundled sweep ``seed-claims-search`` -- the same as
``rotorlab sweep seed-claims-search -o FILE --plot DIR`` -- and prints, as Markdown:

1. how many claims the cases reproduce (a histogram of ``claims_agreeing``);
2. per claim: the share of cases agreeing, its smallest distance from its band, and the
   parameter its distance follows most (Spearman rank correlation);
3. which claims never hold together (pairs agreeing in no case);
4. the five best cases (most claims, then the smallest joint misfit);
5. the best case run as the seed study (both inflows, Floquet, the study's numerics:
   ``rotorlab.analyses.sweep.claims_study``), every claim with its numbers.

``--figures DIR`` also writes the search's figures (``claims_search.png``,
``claims_map.png``).  Usage::

    python3 scripts/seed_claims_search.py [--store FILE] [--workers N] [--figures DIR]
"""

from __future__ import annotations

import argparse
import sys
import tempfile
import time
from pathlib import Path

import numpy as np


def _short(path):
    return path.replace("point_masses.m1.", "masses ").replace("blade.", "")


def main(argv=None) -> int:
    """Run or resume the search and print its tables."""
    from scipy.stats import spearmanr

    from rotorlab.analyses.sweep import SweepStore, best_designs, claims_study, run_sweep
    from rotorlab.definition.sweep import load_sweep

    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--store", help="store of the sweep (default: a temporary one)")
    ap.add_argument("--workers", type=int, default=None)
    ap.add_argument("--figures", help="folder for the search's figures")
    ap.add_argument("--no-best-study", action="store_true", help="skip part 5")
    args = ap.parse_args(argv)
    sweep, base = load_sweep("seed-claims-search")
    t0 = time.perf_counter()
    with tempfile.TemporaryDirectory() as tmp:
        store = Path(args.store or Path(tmp) / "claims.sqlite")
        run_sweep(sweep, base, store, workers=args.workers, progress=lambda m: None)
        db = SweepStore(store)
        recs = db.records()
        db.close()
    ok = [r for r in recs if r["status"] == "ok"]
    print(f"{len(recs)} cases ({len(recs) - len(ok)} failed), read in "
          f"{time.perf_counter() - t0:.1f} s\n")  # fmt: skip
    n_meas = max(r["metrics"]["claims_measured"] for r in ok)
    counts = np.bincount([r["metrics"]["claims_agreeing"] for r in ok], minlength=n_meas + 1)
    print(
        f"| claims agreeing (of {n_meas}, linear inflow) | "
        + " | ".join(str(k) for k in range(n_meas + 1))
        + " |"
    )
    print("|---|" + "---|" * (n_meas + 1))
    print("| cases | " + " | ".join(str(c) for c in counts) + " |\n")

    keys = [c["key"] for c in ok[0]["metrics"]["claims"] if c["agrees"] is not None]
    names = {c["key"]: c["claim"] for c in ok[0]["metrics"]["claims"]}
    paths = [p.path for p in sweep.parameters]
    agree = {k: np.array([next(c["agrees"] for c in r["metrics"]["claims"] if c["key"] == k)
                          for r in ok]) for k in keys}  # fmt: skip
    dist = {k: np.array([r["metrics"][f"distance_{k}"] for r in ok]) for k in keys}
    pv = {q: np.array([r["params"][q] for r in ok]) for q in paths}
    print("| claim | cases agreeing | smallest distance | follows most (rank corr.) |")
    print("|---|---|---|---|")
    for k in keys:
        corr = {q: spearmanr(pv[q], dist[k]).statistic for q in paths}
        top = max(corr, key=lambda q: abs(np.nan_to_num(corr[q])))
        print(
            f"| {names[k]} | {100 * agree[k].mean():.0f} % | {dist[k].min():.2f} | "
            f"{_short(top)} ({corr[top]:+.2f}) |"
        )
    print(
        "\n(distance in band widths, 0 inside the band; a positive correlation: the "
        "distance grows with the parameter)\n"
    )
    never = [
        (a, b)
        for i, a in enumerate(keys)
        for b in keys[i + 1 :]
        if not np.any(agree[a] & agree[b]) and agree[a].any() and agree[b].any()
    ]
    print("claims that agree in some cases but never together:")
    for a, b in never:
        print(f"- {names[a]} / {names[b]}")
    if not never:
        print("- none")
    print()
    best = best_designs(sweep, ok, 5)
    print(
        "| rank | "
        + " | ".join(_short(q) for q in paths)
        + " | claims agreeing | joint misfit | disagreeing |"
    )
    print("|---|" + "---|" * len(paths) + "---|---|---|")
    for i, r in enumerate(best, 1):
        m = r["metrics"]
        bad = [c["key"] for c in m["claims"] if c["agrees"] is False]
        print(
            f"| {i} | "
            + " | ".join(f"{r['params'][q]:.3g}" for q in paths)
            + f" | {m['claims_agreeing']} of {m['claims_measured']} | "
            f"{m['claims_misfit']:.2f} | {', '.join(bad)} |"
        )
    print()
    if args.figures:
        from rotorlab.results.sweep_plots import claims_maps

        for p in claims_maps(sweep, ok, args.figures):
            print(f"wrote {p}", file=sys.stderr)
    if args.no_best_study:
        return 0
    t = time.perf_counter()
    res = claims_study(sweep, base, best[0]["params"], workers=args.workers or 2)
    agreeing = sum(bool(c["agrees"]) for c in res["seed_claims"])
    print(
        f"best case as the seed study (linear and free wake, {time.perf_counter() - t:.0f} s):"
        f" {agreeing} of {len(res['seed_claims'])} claims agree\n"
    )
    print("| claim | band | this case | verdict |")
    print("|---|---|---|---|")
    for c in res["seed_claims"]:
        verdict = {True: "agrees", False: "disagrees", None: "not measured"}[c["agrees"]]
        print(f"| {c['claim']} | {c['band']} | {c['measured']} | {verdict} |")
    failed = [c for c in res["cases"] if c.get("status") != "ok"]
    if failed:
        print(f"\nfailed cases: {[(c['rotor'], c['inflow'], c.get('error')) for c in failed]}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
