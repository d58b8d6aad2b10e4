"""The seed's forward-flight claims judged together: the joint search and its best case.

Runs (or resumes, ``--store``) the bundled sweep ``seed-claims-search`` -- the same as
``rotorlab sweep seed-claims-search --store FILE --plot DIR`` -- and prints, as Markdown:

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
import itertools
import sys
import time

import numpy as np

BANDS = {
    "trim": "largest control change < 0.5 deg",
    "lag_mean": "+15 .. +45 %",
    "flap_amplitude": "+15 .. +45 %",
    "torsion": "mean within 0.1 deg (amplitude within 10 %)",
    "flap_phase": "within 10 deg",
    "in_plane_4rev": "ratio 0.8 .. 1.0",
    "out_of_plane_4rev": "ratio 3 .. 5",
    "moments_4rev": "ratio 0.8 .. 1.25",
    "damping_masses": "baseline < smart < 0 (smart's real part shown, 1/s)",
}


def _first(v):
    """Return the number a claim's value leads with (torsion: the mean; damping: smart)."""
    return float(v[0]) if isinstance(v, list | tuple) else float(v)


def _short(path):
    return path.replace("point_masses.m1.", "masses ").replace("blade.", "")


def main(argv=None) -> int:
    """Run or resume the search and print its tables."""
    from scipy.stats import spearmanr

    from rotorlab.analyses.sweep import best_designs, claims_study, sweep_records
    from rotorlab.definition.sweep import load_sweep

    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--store", help="store of the sweep (default: a temporary one)")
    ap.add_argument("--workers", type=int, default=None)
    ap.add_argument("--figures", help="folder for the search's figures")
    ap.add_argument("--no-best-study", action="store_true", help="skip part 5")
    args = ap.parse_args(argv)
    sweep, base = load_sweep("seed-claims-search")
    t0 = time.perf_counter()
    recs = sweep_records(sweep, base, args.store, args.workers)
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
    print("| claim | band | range over the cases | cases agreeing | smallest distance | "
          "follows most (rank corr.) |")  # fmt: skip
    print("|---|---|---|---|---|---|")
    for k in keys:
        vals = [_first(v) for r in ok for c in r["metrics"]["claims"] if c["key"] == k
                for v in c["values"].values()]  # fmt: skip
        if np.ptp(dist[k]) == 0:
            follows = "- (distance constant)"
        else:
            corr = {q: spearmanr(pv[q], dist[k]).statistic for q in paths}
            top = max(corr, key=lambda q: abs(np.nan_to_num(corr[q])))
            follows = f"{_short(top)} ({corr[top]:+.2f})"
        print(
            f"| {names[k]} | {BANDS.get(k, '')} | {min(vals):+.3g} .. {max(vals):+.3g} | "
            f"{100 * agree[k].mean():.0f} % | {dist[k].min():.2f} | {follows} |"
        )
    print(
        "\n(distance in band widths, 0 inside the band; a positive correlation: the "
        "distance grows with the parameter)\n"
    )
    # The claims' values against the parameter they follow most: bins of the chordwise
    # offset, each claim's value at the seed's mu = 0.25 (linear inflow), the bin's range.
    q0 = paths[0]
    edges = np.linspace(*next(p.range for p in sweep.parameters if p.path == q0), 9)
    show = ["trim", "lag_mean", "flap_amplitude", "torsion", "in_plane_4rev",
            "out_of_plane_4rev"]  # fmt: skip

    def at_high_mu(r, k):
        c = next(c for c in r["metrics"]["claims"] if c["key"] == k)
        return _first(c["values"].get("mu 0.25 linear", next(iter(c["values"].values()))))

    print(f"By {_short(q0)} (m; positive ahead of the elastic axis), mu = 0.25 linear inflow, "
          "each cell the range over the bin's cases (the other parameters vary):\n")  # fmt: skip
    print("| " + _short(q0) + " | cases | " + " | ".join(names[k] for k in show) + " |")
    print("|---|---|" + "---|" * len(show))
    for lo, hi in itertools.pairwise(edges):
        sel = [
            r
            for r in ok
            if lo <= r["params"][q0] < hi or (hi == edges[-1] and r["params"][q0] == hi)
        ]
        if not sel:
            continue
        cells = []
        for k in show:
            v = [at_high_mu(r, k) for r in sel]
            cells.append(f"{min(v):+.3g} .. {max(v):+.3g}")
        print(f"| {lo:+.3f} .. {hi:+.3f} | {len(sel)} | " + " | ".join(cells) + " |")
    print(
        "\n(trim: largest control change, deg; lag mean and flap amplitude: smart / baseline "
        "- 1, %; torsion: the change of the mean tip twist, deg; 4/rev: smart / baseline)\n"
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
