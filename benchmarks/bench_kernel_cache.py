"""First Biot-Savart call of a new process: compiled vs loaded from numba's on-disk cache.

A study worker or a CLI run calls the kernel once per process; with ``cache=True`` it is
loaded from ``__pycache__`` instead of compiled.  Each sample is a fresh interpreter that
imports the kernel module and times its first call (the serial and the parallel kernel,
Vatistas core; the first of them also pays numba's own start-up, so ``both`` is the
number that matters), once with an empty cache folder (``NUMBA_CACHE_DIR``: compile and write)
and once with the filled one (load), interleaved, best of ``repeat``.

    python benchmarks/bench_kernel_cache.py [--repeat 3] [--json PATH]
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import tempfile
from pathlib import Path

import _record

import rotorlab

_FIRST_CALL = """
import json, time
import numpy as np
from rotorlab.aero.freewake.biot_savart import induced_velocity
x = np.random.default_rng(0).normal(size=(50, 3))
out = {}
for parallel in (False, True):
    t = time.perf_counter()
    induced_velocity(x, x, x + 0.1, np.ones(50), np.full(50, 0.05), parallel=parallel)
    out["parallel" if parallel else "serial"] = time.perf_counter() - t
out["both"] = out["serial"] + out["parallel"]
print(json.dumps(out))
"""


def _first_calls(cache_dir: str) -> dict:
    src = Path(rotorlab.__file__).resolve().parents[1]
    env = dict(os.environ, NUMBA_CACHE_DIR=cache_dir, PYTHONPATH=str(src))
    p = subprocess.run([sys.executable, "-c", _FIRST_CALL], env=env, capture_output=True,
                       text=True, check=True)  # fmt: skip
    return json.loads(p.stdout.strip().splitlines()[-1])


def run(repeat=3) -> dict:
    """Best first-call times (s), compiled and cached, per kernel, and their ratio."""
    best = {k: dict.fromkeys(("serial", "parallel", "both"), float("inf"))
            for k in ("compiled", "cached")}  # fmt: skip
    for _ in range(repeat):
        with tempfile.TemporaryDirectory() as cache:
            for kind in ("compiled", "cached"):  # the first run fills the empty folder
                for kernel, t in _first_calls(cache).items():
                    best[kind][kernel] = min(best[kind][kernel], t)
    return {
        "repeat": repeat,
        "load_average_1min": os.getloadavg()[0],
        "first_call_s": best,
        "speedup_cached_over_compiled": {
            k: best["compiled"][k] / best["cached"][k] for k in best["compiled"]
        },
    }


def main():
    p = _record.parser(__doc__)
    p.add_argument("--repeat", type=int, default=3)
    args = p.parse_args()
    res = run(args.repeat)
    print(f"first call of a new process, best of {res['repeat']}, "
          f"load average {res['load_average_1min']:.2f}")  # fmt: skip
    for k, ratio in res["speedup_cached_over_compiled"].items():
        c, d = res["first_call_s"]["compiled"][k], res["first_call_s"]["cached"][k]
        print(f"  {k:8s} compiled {c:6.3f} s   from the cache {d:6.3f} s   {ratio:5.1f}x")
    _record.write(res, args.json)


if __name__ == "__main__":
    main()
