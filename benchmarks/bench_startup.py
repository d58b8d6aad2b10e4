"""Start-up time of the ``rotorlab`` command: ``rotorlab describe bo105-baseline``, wall time.

Each run is a fresh interpreter that does what the installed console script does
(``from rotorlab.cli import main; sys.exit(main())``), timed from the parent, best of
``repeat``.  With ``--baseline-src DIR`` (the ``src`` folder of another checkout, e.g. the
tree before a change) both are run interleaved in the same session and the ratio is
printed.  Also reports which heavy packages the command imported (scipy.optimize, numba,
matplotlib are not needed to describe a rotor).  The goal: under 0.4 s.

    python benchmarks/bench_startup.py [--repeat 10] [--baseline-src DIR] [--json PATH]
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import time
from pathlib import Path

import _record

import rotorlab

COMMAND = ("describe", "bo105-baseline")
HEAVY = ("scipy", "scipy.linalg", "scipy.optimize", "numba", "matplotlib", "threadpoolctl")
_ENTRY = "import sys; from rotorlab.cli import main; sys.exit(main())"
_PROBE = (
    "import sys, json; from rotorlab.cli import main; main(sys.argv[1:]); "
    f"print(json.dumps([m for m in {HEAVY!r} if m in sys.modules]), file=sys.stderr)"
)


def _env(src: Path) -> dict:
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join([str(src), *filter(None, [env.get("PYTHONPATH")])])
    return env


def _wall(src: Path, command) -> float:
    t = time.perf_counter()
    subprocess.run([sys.executable, "-c", _ENTRY, *command], env=_env(src), check=True,
                   stdout=subprocess.DEVNULL)  # fmt: skip
    return time.perf_counter() - t


def heavy_imports(src: Path, command=COMMAND) -> list[str]:
    """Heavy packages in ``sys.modules`` after running ``command`` from ``src``."""
    p = subprocess.run([sys.executable, "-c", _PROBE, *command], env=_env(src), check=True,
                       stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)  # fmt: skip
    return json.loads(p.stderr.strip().splitlines()[-1])


def run(repeat=10, baseline_src: Path | None = None, command=COMMAND) -> dict:
    """Best wall time (s) of ``rotorlab <command>`` from this tree (and ``baseline_src``)."""
    src = Path(rotorlab.__file__).resolve().parents[1]
    trees = {"this": src} | ({"baseline": Path(baseline_src)} if baseline_src else {})
    for s in trees.values():
        _wall(s, command)  # warm the file cache and __pycache__
    best = dict.fromkeys(trees, float("inf"))
    for _ in range(repeat):
        for name, s in trees.items():  # interleaved: the load hits both alike
            best[name] = min(best[name], _wall(s, command))
    out = {
        "command": "rotorlab " + " ".join(command),
        "repeat": repeat,
        "load_average_1min": os.getloadavg()[0],
        "best_s": best,
        "heavy_imports": {name: heavy_imports(s, command) for name, s in trees.items()},
    }
    if baseline_src:
        out["speedup_this_over_baseline"] = best["baseline"] / best["this"]
    return out


def main():
    p = _record.parser(__doc__)
    p.add_argument("--repeat", type=int, default=10)
    p.add_argument("--baseline-src", type=Path, metavar="DIR", help="src/ of a tree to compare")
    args = p.parse_args()
    res = run(args.repeat, args.baseline_src)
    print(f"{res['command']}: best of {res['repeat']}, load average {res['load_average_1min']:.2f}")
    for name, t in res["best_s"].items():
        print(f"  {name:9s} {t:6.3f} s   imports {', '.join(res['heavy_imports'][name]) or '-'}")
    if "speedup_this_over_baseline" in res:
        print(f"  speed-up  {res['speedup_this_over_baseline']:.2f}x")
    _record.write(res, args.json)


if __name__ == "__main__":
    main()
