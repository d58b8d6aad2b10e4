"""``sweep``: a design sweep on Dask, its store, feasibility maps and optimum."""

from __future__ import annotations

import json
import sys
from pathlib import Path

from . import _options as o
from . import _types as t

# The metrics a best-design line shows, where the case has them.
_SHOWN = (("delta_theta_deg", "Delta theta {:.3f} deg"),
          ("least_damping_per_s", "least damping {:.3f} 1/s"),
          ("hover_least_damping_per_s", "hover least damping {:.3f} 1/s"),
          ("vertical_4rev_N", "4/rev vertical {:.1f} N"))  # fmt: skip


def register(sub) -> None:
    """Add ``sweep`` to the sub-parsers ``sub``."""
    p = sub.add_parser(
        "sweep",
        help="design sweep on Dask: feasibility maps of damping, morphing and 4/rev loads",
        description="""
        Run a sweep file (or bundled sweep: smart-tip-mass, smart-inboard-masses,
        smart-tip-mass-optimize, seed-section2-gaps, seed-claims-search): every case
        (grid or Latin hypercube of rotor-file fields and flight fields) on a Dask
        cluster, each finished case written at once to an SQLite store. Re-running the
        same command computes only the missing cases; a failed case is stored with its
        error. Cases are keyed on their parameter values and on everything in the
        definition that determines their results (rotor contents, flights, target,
        harmonics, analyses, metrics...; not the limits, which are judged on the stored
        metrics): a store made for another definition is refused unless --reuse. One run
        per store at a time (a lock file STORE.lock; --wait). Without --scheduler a
        local cluster of one worker process per core is started; with it, your cluster
        is used as it is. A sweep with the seed_claims analysis ranks its cases by how
        many of the seed's forward-flight claims they reproduce (docs/study.md).
    """,
    )
    p.add_argument("sweep", help="sweep file or bundled sweep name")
    p.add_argument("--store", metavar="FILE", help="SQLite store (default NAME.sqlite)")
    o.moved(p, "-o", "--store FILE")
    p.add_argument("--scheduler", metavar="ADDRESS", help="existing Dask scheduler, tcp://...")
    p.add_argument("--workers", type=t.int_range(1, t.MAX_WORKERS), metavar="N",
                   help="local workers (default: cores)")  # fmt: skip
    o.add_plot(p, "the feasibility maps, cases.csv and best.csv")
    p.add_argument("--optimize", type=t.int_range(1, t.MAX_OPTIMIZER_EVALUATIONS), metavar="N",
                   help="then maximize the morphing (COBYLA, N evaluations) within the damping "
                   "margin and the 4/rev bound, over the sweep's range parameters")  # fmt: skip
    p.add_argument("--reuse", action="store_true",
                   help="run against a store made for another sweep definition: its cases are "
                   "kept (and never reported for this one), this definition's are computed "
                   "beside them")  # fmt: skip
    p.add_argument("--wait", action="store_true",
                   help="if another rotorlab sweep is running on the store, wait for it to "
                   "finish (default: exit 2 at once)")  # fmt: skip
    o.finish(p, run, json_help="print the summary as JSON")


def _design(r: dict) -> str:
    """Return a design's parameters and the metrics it has, as one readable line."""
    m = r["metrics"]
    params = ", ".join(f"{k} = {v:.4g}" if isinstance(v, float) else f"{k} = {v}"
                       for k, v in r["params"].items())  # fmt: skip
    if "claims_misfit" in m:
        return (f"{params}  {m['claims_agreeing']} of {m['claims_measured']} "
                f"seed claims agree, joint misfit {m['claims_misfit']:.2f}")  # fmt: skip
    parts = [fmt.format(m[k]) for k, fmt in _SHOWN if isinstance(m.get(k), int | float)]
    return f"{params}:  " + ", ".join(parts)


def best_line(i: int, r: dict) -> str:
    """Return the line of the ``i``-th best design, with only the metrics the case has."""
    return f"  best {i}: {_design(r)}"

def run(args) -> int:
    """Run ``rotorlab sweep`` (a ``SweepError`` is exit 2)."""
    from ..analyses.sweep import SweepError

    try:
        return _sweep(args)
    except SweepError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2


def _optimum(args, sweep, base, store) -> dict:
    """Run the optimizer on the sweep's cluster (or one local worker)."""
    from distributed import Client, LocalCluster

    from ..analyses.sweep import connect, optimize

    if args.scheduler:
        client = connect(args.scheduler)
    else:
        client = Client(LocalCluster(n_workers=1, threads_per_worker=1, dashboard_address=None))
    try:
        opt = optimize(sweep, base, client, max_evaluations=args.optimize, store=store,
                       progress=o.progress_line)  # fmt: skip
    finally:
        client.close()
    return {k: opt[k] for k in ("params", "metrics", "feasible", "evaluations")}


def _sweep(args) -> int:
    from ..analyses.sweep import (
        SweepStore,
        best_designs,
        check_optimizable,
        definition_key,
        run_sweep,
        store_lock,
    )
    from ..definition.sweep import load_sweep

    sweep, base = load_sweep(args.sweep, allow_outside=args.allow_outside_paths)
    if args.optimize is not None:
        check_optimizable(sweep, args.optimize)  # before any case is computed
    folder = o.plot_folder(args)
    store = Path(args.store or f"{sweep.name}.sqlite")
    with store_lock(store, wait=args.wait):  # the whole command: sweep, optimum, tables
        summary = run_sweep(sweep, base, store, scheduler=args.scheduler, workers=args.workers,
                            reuse=args.reuse, lock=False)  # fmt: skip
        definition = definition_key(sweep, base)

        def records():
            db = SweepStore(store, definition)
            try:
                return db.records()
            finally:
                db.close()

        best = best_designs(sweep, records())
        summary["best"] = [{"params": r["params"], "metrics": r["metrics"]} for r in best]
        if args.optimize:
            summary["optimum"] = _optimum(args, sweep, base, store)
        if folder is not None:
            from ..results.sweep_plots import feasibility_maps, write_table

            done = records()  # with the optimizer's cases
            o.wrote([*feasibility_maps(sweep, done, folder),
                   write_table(done, folder / "cases.csv", sweep),
                   write_table(best_designs(sweep, done), folder / "best.csv", sweep)])  # fmt: skip
    if args.json:
        print(json.dumps(summary, indent=2))
    else:
        print(f"sweep {sweep.name}: {summary['total']} cases in {store} ({summary['computed']} "
              f"computed now, {summary['already']} found, {summary['failed']} failed), "
              f"{summary['wall_time_s']:.1f} s")  # fmt: skip
        for i, r in enumerate(best, 1):
            print(best_line(i, r))
        if not best:
            print("  no feasible design within the limits")
        if "optimum" in summary:
            opt = summary["optimum"]
            print(f"  optimum ({opt['evaluations']} evaluations, feasible {opt['feasible']}): "
                  + _design(opt))  # fmt: skip
    if summary["total"] and summary["failed"] == summary["total"]:
        # every case failed: the status says so (their errors are in the store)
        print(f"error: all {summary['total']} cases failed (their errors are in {store}, "
              "and in cases.csv with --plot)", file=sys.stderr)  # fmt: skip
        return 3
    return 0
