"""Sweep scaling: the same 16-case sweep on 1 and on 2 local Dask workers (one run each).

The cases: bo105-smart, tip mass M in {0.25, 0.5, 1.0, 1.5} kg x its vertical offset in
{0, 0.02} m x mu in {0.15, 0.25}; trim (8 harmonics) and Floquet stability each.  Each
run starts its own local cluster (start-up included, as a user sees it) and a fresh
store.  The sweep issue's goal: at least 1.8x from the second worker.

    python benchmarks/bench_sweep.py [--workers 1,2]
"""

from __future__ import annotations

import argparse
import tempfile
from pathlib import Path

import _record

from rotorlab.analyses.sweep import run_sweep
from rotorlab.definition.sweep import SweepDefinition

SWEEP = {
    "name": "bench-16",
    "rotor": "bo105-smart",
    "analyses": ["trim", "stability"],
    "parameters": [
        {"path": "point_masses.M.mass", "values": [0.25, 0.5, 1.0, 1.5]},
        {"path": "point_masses.M.vertical_offset", "values": [0.0, 0.02]},
        {"path": "flight.advance_ratio", "values": [0.15, 0.25]},
    ],
}


def run(workers=(1, 2), sweep: dict | None = None) -> dict:
    """Wall time of the sweep per worker count, and the speed-up of the last over the first."""
    definition = SweepDefinition.model_validate(sweep or SWEEP)
    times = {}
    with tempfile.TemporaryDirectory() as tmp:
        for n in workers:
            res = run_sweep(definition, Path.cwd(), Path(tmp) / f"w{n}.sqlite", workers=n,
                            progress=lambda m: None)  # fmt: skip
            assert res["failed"] == 0 and res["computed"] == res["total"]
            times[n] = res["wall_time_s"]
    first, last = workers[0], workers[-1]
    return {"cases": res["total"], "wall_s": times, "speedup": times[first] / times[last]}


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    _record.add_json_option(p)
    p.add_argument("--workers", default="1,2")
    a = p.parse_args()
    _record.emit(run(tuple(int(w) for w in a.workers.split(","))), a.json)


if __name__ == "__main__":
    main()
