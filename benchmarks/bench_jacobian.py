"""Cost of the trim Jacobian and of a whole trim, optionally against another source tree.

At the converged seed trim (bo105-smart, mu = 0.25, shaft 4 deg, T = 25000 N, moments
10 N m) this times, best of ``repeat``:

- ``RotorModel.jacobians`` on the 32 collocation azimuths (blade residual, dR/dq, dq_dot,
  dq_ddot), and ``RotorModel.root_load_jacobians`` (the trim equations' rows): the two
  linearizations each Newton step of the coupled trim evaluates.  Each is timed repeated
  at one state (``beam_jacobians_s``, ``root_load_jacobians_s`` and their sum
  ``jacobians_s``: a model that keeps what it computed at a state reuses it there), and
  the pair at a state not seen before, as a Newton step meets it
  (``jacobians_new_state_s``: the states differ by a relative 1e-12 per repeat);
- a whole coupled trim from the closed-form guess;
- with ``--free-wake``, a whole free-wake trim (``benchmarks/bench_freewake.py``'s case).

With ``--baseline-src PATH`` the same measurement runs in a subprocess on the package
under ``PATH/src`` (e.g. a worktree of an older commit), and the ratios baseline / this
tree are printed.  Timings use one BLAS thread.

    python benchmarks/bench_jacobian.py [--smoke] [--free-wake] [--baseline-src PATH] [--json PATH]
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
from pathlib import Path

import _record


def _best(fun, repeat):
    """Return the shortest of ``repeat`` timed calls (s) after one warm-up call."""
    fun()  # warm caches and imports
    return _record.best(fun, repeat)[0]


def run(smoke=False, repeat=None, free_wake=False):
    """Time the linearizations and the trim with the rotorlab on ``sys.path``."""
    import numpy as np

    import rotorlab
    from rotorlab.analyses.trim import TrimSettings, trim
    from rotorlab.definition import load_rotor
    from rotorlab.definition.flight import FlightCondition, WindTunnelTrim
    from rotorlab.structure.beam import StructureSettings

    repeat = repeat or (2 if smoke else 5)
    structure = StructureSettings(3, 3, 2) if smoke else StructureSettings()
    settings = TrimSettings(harmonics=4) if smoke else TrimSettings()
    target = WindTunnelTrim(thrust=25000.0, roll_moment=10.0, pitch_moment=10.0)
    flight = FlightCondition(advance_ratio=0.25, shaft_tilt_deg=4.0)
    rotor = load_rotor("bo105-smart")

    def whole_trim():
        return trim(rotor, flight, target, structure=structure, settings=settings)

    tr = whole_trim()
    trim_s = _best(whole_trim, max(1, repeat // 2))
    model, psi = tr.model, tr.hb.basis.psi
    x, xd, xdd = tr.hb.samples(model.omega)
    op = tr.operating_point()
    op = op.replace(**{k: np.array([v]) for k, v in op.controls.items()})
    jac = model.jacobians(x, xd, xdd, psi, op)
    load = model.root_load_jacobians(x, xd, xdd, psi, op)
    seen = [0]

    def new_state_pair():
        seen[0] += 1
        xs = x * (1.0 + 1e-12 * seen[0])
        model.jacobians(xs, xd, xdd, psi, op)
        model.root_load_jacobians(xs, xd, xdd, psi, op)

    out = {
        "rotorlab": str(Path(rotorlab.__file__).resolve().parents[1]),
        "n_dof": model.beam.n_dof,
        "n_azimuths": int(psi.size),
        "newton_iterations": tr.hb.nit,
        "jacobian_evaluations": getattr(tr.hb, "njev", None),
        "beam_jacobians_s": _best(lambda: model.jacobians(x, xd, xdd, psi, op), repeat),
        "root_load_jacobians_s": _best(
            lambda: model.root_load_jacobians(x, xd, xdd, psi, op), repeat
        ),
        "jacobians_new_state_s": _best(new_state_pair, repeat),
        "trim_s": trim_s,
        "controls": [float(v) for v in tr.controls.values()],
        "jacobian_norms": [float(np.linalg.norm(jac[k])) for k in ("q", "qd", "qdd")]
        + [float(np.linalg.norm(load[k])) for k in ("q", "qd", "qdd")],
    }
    out["jacobians_s"] = out["beam_jacobians_s"] + out["root_load_jacobians_s"]
    if free_wake:
        sys.path.insert(0, str(Path(__file__).resolve().parent))
        import bench_freewake

        out["free_wake_trim_s"] = bench_freewake.run()["total_s"]
    return out


def baseline(src, smoke=False, repeat=None, free_wake=False):
    """Run the same measurement in a subprocess on the package under ``src/src``."""
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "baseline.json"
        cmd = [sys.executable, __file__, "--json", str(path)]
        cmd += ["--smoke"] * smoke + ["--free-wake"] * free_wake
        cmd += ["--repeat", str(repeat)] if repeat else []
        env = {**os.environ, "PYTHONPATH": str(Path(src) / "src"), "OPENBLAS_NUM_THREADS": "1"}
        subprocess.run(cmd, check=True, env=env, stdout=subprocess.DEVNULL)
        out = json.loads(path.read_text())
    if Path(out["rotorlab"]) != (Path(src) / "src").resolve():
        raise RuntimeError(f"baseline imported rotorlab from {out['rotorlab']}, not {src}/src")
    return out


def compare(new, old):
    """Ratios old / new of every timing, and the largest relative change of the results."""
    ratios = {k: old[k] / new[k] for k in new if k.endswith("_s") and k in old}
    diff = max(
        abs(a - b) / max(abs(b), 1e-30)
        for a, b in zip(
            new["controls"] + new["jacobian_norms"],
            old["controls"] + old["jacobian_norms"],
            strict=True,
        )
    )
    return {"ratio_old_over_new": ratios, "max_relative_difference": diff}


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    _record.add_json_option(p)
    p.add_argument("--smoke", action="store_true", help="small model, few repeats")
    p.add_argument("--repeat", type=int, default=None)
    p.add_argument("--free-wake", action="store_true", help="also time a free-wake trim")
    p.add_argument("--baseline-src", default=None, help="source tree to compare against")
    a = p.parse_args()
    os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
    res = {"current": run(a.smoke, a.repeat, a.free_wake)}
    if a.baseline_src:
        res["baseline"] = baseline(a.baseline_src, a.smoke, a.repeat, a.free_wake)
        res.update(compare(res["current"], res["baseline"]))
    else:
        res = res["current"]
    text = json.dumps(res, indent=2)
    print(text)
    _record.write(res, Path(a.json) if a.json else None)


if __name__ == "__main__":
    main()
