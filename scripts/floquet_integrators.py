"""Accuracy of the Floquet integrators on the seed cases (docs/stability.md, "Cost").

Both bundled rotors at the seed's conditions (mu 0.15 at 2 deg, 0.25 at 4 deg forward
shaft tilt; T = 25 kN, hub moments 10 N m; default discretization).  Reference: RK4 at
twice its default steps per cycle of the fastest mode for the modes below 6/rev, four
times for all modes (up to 59/rev: RK4's own error on the fast modes is 1e-4 1/s at its
default).  Prints, as Markdown, the largest differences over the modes, each cell
``relative frequency / relative real part / absolute real part (1/s)``, for the default
Magnus integrator (128 steps/rev) and for RK4 at its default; then the Magnus step
convergence (64 / 128 / 256 steps per revolution) and the fourth-order Magnus method at
128 and 256 steps against the same reference (modes below 6/rev).  Timing is
``benchmarks/bench_floquet.py``.  Usage::

    python3 scripts/floquet_integrators.py
"""

from __future__ import annotations

import sys
import time

from rotorlab.analyses.stability import StabilitySettings, stability
from rotorlab.analyses.trim import trim
from rotorlab.definition import load_rotor
from rotorlab.definition.flight import FlightCondition, WindTunnelTrim
from rotorlab.solvers.floquet import RK4, Magnus

ROTORS = ("bo105-baseline", "bo105-smart")
TARGET = WindTunnelTrim(thrust=25000.0, roll_moment=10.0, pitch_moment=10.0)
SEED = ((0.15, 2.0), (0.25, 4.0))
MAX_FREQUENCY = 6.0  # per rev


def differences(result, reference, max_frequency=MAX_FREQUENCY):
    """Return (rel. frequency, rel. real part, abs. real part 1/s), worst over the modes."""
    by = {(m.label, m.order): m for m in reference.modes}
    out = [0.0, 0.0, 0.0]
    for m in result.modes:
        if m.frequency_per_rev >= max_frequency:
            continue
        r = by[m.label, m.order]
        d = abs(m.real_part_per_s - r.real_part_per_s)
        out[0] = max(out[0], abs(m.frequency_per_rev - r.frequency_per_rev) / r.frequency_per_rev)
        out[1] = max(out[1], d / abs(r.real_part_per_s))
        out[2] = max(out[2], d)
    return out


def fmt(d):
    """``freq / real / abs`` in short exponent notation."""
    return " / ".join(f"{x:.0e}" for x in d)


def main():
    """Print the two tables."""
    print("| rotor | mu | RK4 steps/rev | Magnus (128) below 6/rev | RK4 below 6/rev "
          "| Magnus all modes (vs RK4 x4) | RK4 all modes (vs RK4 x4) |")  # fmt: skip
    print("|---|---|---|---|---|---|---|")
    conv = []
    for name in ROTORS:
        for mu, tilt in SEED:
            tr = trim(
                load_rotor(name), FlightCondition(advance_ratio=mu, shaft_tilt_deg=tilt), TARGET
            )
            ref = stability(tr, "floquet", StabilitySettings(integrator=RK4(steps_per_cycle=128)))
            ref4 = stability(tr, "floquet", StabilitySettings(integrator=RK4(steps_per_cycle=256)))
            rk4 = stability(tr, "floquet", StabilitySettings(integrator=RK4()))
            new = stability(tr, "floquet")
            inf = float("inf")
            print(f"| {name} | {mu} | {rk4.extra['floquet_steps_per_rev']} | "
                  f"{fmt(differences(new, ref))} | {fmt(differences(rk4, ref))} | "
                  f"{fmt(differences(new, ref4, inf))} | {fmt(differences(rk4, ref4, inf))} |",
                  flush=True)  # fmt: skip
            by_steps = {
                s: stability(
                    tr, "floquet", StabilitySettings(integrator=Magnus(steps=s, steps_per_cycle=0))
                )
                for s in (64, 128, 256)
            }
            fourth = [
                differences(
                    stability(tr, "floquet", StabilitySettings(integrator=Magnus(4, s))), ref
                )
                for s in (128, 256)
            ]
            conv.append((name, mu, by_steps, fourth))
    print("\n| rotor | mu | Magnus 64 vs 128 steps/rev | 128 vs 256 | 128 vs 256, all modes "
          "| 4th order, 128 steps, vs RK4 x2 | 4th order, 256 steps |")  # fmt: skip
    print("|---|---|---|---|---|---|---|")
    for name, mu, s, fourth in conv:
        print(f"| {name} | {mu} | {fmt(differences(s[64], s[128]))} | "
              f"{fmt(differences(s[128], s[256]))} | "
              f"{fmt(differences(s[128], s[256], float('inf')))} | "
              f"{fmt(fourth[0])} | {fmt(fourth[1])} |")  # fmt: skip


if __name__ == "__main__":
    t0 = time.perf_counter()
    main()
    print(f"wall time {time.perf_counter() - t0:.0f} s", file=sys.stderr)
