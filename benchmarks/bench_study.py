"""Wall time of a whole study, split by stage (one run, this machine).

Runs the bundled seed forward-flight study (8 trimmed cases with stability, free wake
included) as ``rotorlab study`` does, on ``--workers`` processes, and reports the wall
time and where the work went: linear trims, free-wake trims (wake + re-trims),
stability analyses, summed over the cases (work, not wall: cases run in parallel).
The speed issue's goal: the seed study under 8 s wall and 20 CPU-s on 2 cores.

    python benchmarks/bench_study.py [STUDY] [--workers N] [--results results.json]
    python benchmarks/bench_study.py [STUDY] --command [--baseline-src DIR] [--repeat N]
    python benchmarks/bench_study.py [STUDY] --profile

``--results`` reads the split off a stored ``results.json`` instead of running.
``--command`` runs ``rotorlab study`` as a fresh process, as a user does, and reports its
wall time and the CPU time of it and its workers (``getrusage`` of the children); with
``--baseline-src`` (the ``src`` folder of another checkout) that tree's command runs too,
interleaved, and the ratios are printed.  ``--profile`` runs the whole command in this
process on one worker under cProfile and prints its CPU by stage (``profile``).
``--json PATH`` also writes the numbers.
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import _record


def split(results: dict) -> dict:
    """Stage times (s) of a results dict, summed over its cases."""
    stages: dict = {}
    for c in results["cases"]:
        for k, v in c.get("times_s", {}).items():
            stages[k] = stages.get(k, 0.0) + v
    work = sum(stages.values())
    return {
        "study": results["study"],
        "cases": len(results["cases"]),
        "workers": results["workers"],
        "wall_s": results["wall_time_s"],
        "work_s_by_stage": stages,
        "work_s": work,
        "parallel_efficiency": work / (results["wall_time_s"] * results["workers"]),
    }


def run(study="seed-forward-flight", workers=None) -> dict:
    """Run the study; return its split."""
    from rotorlab.analyses.study import run_study
    from rotorlab.definition.study import load_study

    definition, base = load_study(study)
    return split(run_study(definition, base, workers=workers))


def _command_once(study, src: Path, workers=None) -> dict:
    """Wall and CPU time (s) of one ``rotorlab study`` process (and its workers)."""
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join([str(src), *filter(None, [env.get("PYTHONPATH")])])
    entry = "import sys; from rotorlab.cli import main; sys.exit(main())"
    with tempfile.TemporaryDirectory() as out:
        args = [sys.executable, "-c", entry, "study", str(study), "-o", out]
        args += ["--workers", str(workers)] if workers else []
        before = resource.getrusage(resource.RUSAGE_CHILDREN)
        t = time.perf_counter()
        subprocess.run(args, env=env, check=True, stdout=subprocess.DEVNULL,
                       stderr=subprocess.DEVNULL)  # fmt: skip
        wall = time.perf_counter() - t
        after = resource.getrusage(resource.RUSAGE_CHILDREN)
        results = json.loads((Path(out) / "results.json").read_text())
    return {
        "wall_s": wall,
        "cpu_s": (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime),
        "study_wall_s": results["wall_time_s"],
        "workers": results["workers"],
    }


def command(study="seed-forward-flight", workers=None, repeat=1, baseline_src=None) -> dict:
    """Wall and CPU time of ``rotorlab study`` from this tree (and ``baseline_src``)."""
    import rotorlab

    trees = {"this": Path(rotorlab.__file__).resolve().parents[1]}
    if baseline_src:
        trees["baseline"] = Path(baseline_src)
    runs: dict = {name: [] for name in trees}
    for _ in range(repeat):
        for name, src in trees.items():  # interleaved: the load hits both alike
            runs[name].append(_command_once(study, src, workers))
    best = {name: min(r, key=lambda x: x["wall_s"]) for name, r in runs.items()}
    out = {"study": str(study), "repeat": repeat, "load_average_1min": os.getloadavg()[0],
           "runs": runs, "best": best}  # fmt: skip
    if baseline_src:
        out["wall_speedup_this_over_baseline"] = best["baseline"]["wall_s"] / best["this"]["wall_s"]
        out["cpu_ratio_this_over_baseline"] = best["this"]["cpu_s"] / best["baseline"]["cpu_s"]
    return out


def _cumulative(stats: dict, file_part: str, name: str, caller: str | None = None) -> float:
    """Cumulative seconds of function ``name`` in a file matching ``file_part``.

    With ``caller`` (a function name), only the time of its calls from that caller.
    """
    total = 0.0
    for (file, _, fn), (_, _, _, ct, callers) in stats.items():
        if fn != name or file_part not in file:
            continue
        if caller is None:
            total += ct
        else:
            total += sum(c[3] for (_, _, cfn), c in callers.items() if cfn == caller)
    return total


def profile(study="seed-forward-flight") -> dict:
    """CPU by stage of ``rotorlab study`` in this process (one worker), from cProfile.

    Stages: linear trims; the free-wake trims' wake relaxations (of which the Biot-Savart
    kernel), re-trims and the rest (blade sampling, inflow tables); stability; writing
    the outputs (figures, report, tables); and everything else (imports, definitions,
    numba loading its cached kernels, the claims).  Profiling slows Python-heavy code
    more than compiled kernels, so the shares are indicative.
    """
    import cProfile
    import pstats

    from rotorlab.cli import main as cli

    with tempfile.TemporaryDirectory() as out:
        prof = cProfile.Profile()
        t = time.perf_counter()
        prof.enable()
        code = cli(["study", str(study), "-o", str(Path(out) / "study"), "--workers", "1"])
        prof.disable()
        total = time.perf_counter() - t
    if code:
        raise RuntimeError(f"rotorlab study exited with {code}")
    st = pstats.Stats(prof).stats
    trim_all = _cumulative(st, "analyses/trim.py", "trim")
    fw = _cumulative(st, "analyses/freewake.py", "free_wake_trim")
    relax = _cumulative(st, "aero/freewake/wake.py", "solve_free_wake")
    kernel = _cumulative(st, "aero/freewake/biot_savart.py", "kernel")
    re_trims = _cumulative(st, "analyses/trim.py", "trim", caller="free_wake_trim")
    stages = {
        "linear trims": trim_all - re_trims,
        "free-wake: wake relaxation (Biot-Savart kernel)": kernel,
        "free-wake: wake relaxation (the rest)": relax - kernel,
        "free-wake: re-trims": re_trims,
        "free-wake: blade sampling, tables": fw - relax - re_trims,
        "stability": _cumulative(st, "analyses/stability.py", "stability"),
        "outputs (figures, report, tables)": _cumulative(
            st, "results/study_output.py", "write_atomically"
        ),
    }
    stages["start-up, definitions, claims, the rest"] = total - sum(stages.values())
    return {"study": str(study), "workers": 1, "total_s": total, "stages_s": stages,
            "shares": {k: v / total for k, v in stages.items()}}  # fmt: skip


def _profile_table(out: dict) -> str:
    """Format the profile as a Markdown table."""
    rows = [f"| {k} | {v:.2f} | {100 * out['shares'][k]:.0f} % |" for k, v in out["stages_s"].items()]
    return "\n".join(["| stage | s | share |", "|---|---|---|", *rows,
                      f"| **total** | {out['total_s']:.2f} | |"])  # fmt: skip


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    _record.add_json_option(p)
    p.add_argument("study", nargs="?", default="seed-forward-flight")
    p.add_argument("--workers", type=int)
    p.add_argument("--results", type=Path)
    p.add_argument("--command", action="store_true", help="time the rotorlab study command")
    p.add_argument("--baseline-src", type=Path, metavar="DIR", help="with --command")
    p.add_argument("--repeat", type=int, default=1, help="with --command")
    p.add_argument("--profile", action="store_true",
                   help="CPU by stage of the study in this process (cProfile, one worker)")  # fmt: skip
    a = p.parse_args()
    if a.profile:
        out = profile(a.study)
        print(_profile_table(out))
    elif a.command:
        out = command(a.study, a.workers, a.repeat, a.baseline_src)
    elif a.results:
        out = split(json.loads(a.results.read_text()))
    else:
        out = run(a.study, a.workers)
    if a.profile:
        _record.write(out, a.json)  # the table is printed
    else:
        _record.emit(out, a.json)


if __name__ == "__main__":
    main()
