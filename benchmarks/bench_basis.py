"""Cost of the Galerkin basis: blade-mode vs uniform-cantilever shape functions, one run.

Times, interleaved and best of ``repeat``, on bo105-smart with 8/8/5 functions: the modes
from the rotor file (``rotating_modes``), a seed wind-tunnel trim (mu = 0.25, shaft 4 deg
forward, 25 kN, linear inflow) and its Floquet analysis.  Prints each time and the ratio
blade-mode / uniform (1 or less: the own-mode basis costs nothing in trim and stability).
"""

from __future__ import annotations

import time

import _record

from rotorlab.analyses.modes import rotating_modes
from rotorlab.analyses.stability import stability
from rotorlab.analyses.trim import trim
from rotorlab.definition import load_rotor
from rotorlab.definition.flight import FlightCondition, WindTunnelTrim
from rotorlab.structure.beam import StructureSettings

BASES = ("blade-modes", "uniform-cantilever")


def run(repeat=3, rotor_name="bo105-smart"):
    """Best times (s) per basis and stage, and the ratios blade-mode / uniform."""
    fc = FlightCondition(advance_ratio=0.25, shaft_tilt_deg=4.0)
    target = WindTunnelTrim(thrust=25000.0, roll_moment=10.0, pitch_moment=10.0)
    best = {
        b: {"modes": float("inf"), "trim": float("inf"), "floquet": float("inf")} for b in BASES
    }
    for _ in range(repeat):
        for basis in BASES:
            settings = StructureSettings(shape_functions=basis)
            t0 = time.perf_counter()
            rotating_modes(load_rotor(rotor_name), settings=settings)
            t1 = time.perf_counter()
            tr = trim(load_rotor(rotor_name), fc, target, structure=settings)
            t2 = time.perf_counter()
            stability(tr, "floquet")
            t3 = time.perf_counter()
            for stage, dt in (("modes", t1 - t0), ("trim", t2 - t1), ("floquet", t3 - t2)):
                best[basis][stage] = min(best[basis][stage], dt)
    ratios = {s: best[BASES[0]][s] / best[BASES[1]][s] for s in best[BASES[0]]}
    return {
        "rotor": rotor_name,
        "repeat": repeat,
        "best_s": best,
        "ratio_blade_over_uniform": ratios,
    }


def main():
    p = _record.parser(__doc__, smoke="one repeat")
    args = p.parse_args()
    res = run(repeat=1 if args.smoke else 3)
    for stage, ratio in res["ratio_blade_over_uniform"].items():
        b, u = (res["best_s"][x][stage] for x in BASES)
        print(f"{stage:8s} blade modes {b:7.3f} s   uniform {u:7.3f} s   ratio {ratio:.2f}")
    _record.write(res, args.json)


if __name__ == "__main__":
    main()
