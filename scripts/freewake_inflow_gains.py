"""The free wake's quasi-steady inflow gains against Pitt-Peters' (docs/freewake.md).

``rotorlab.analyses.freewake.identify_inflow_gains`` perturbs the bound circulation of a
trimmed blade by +-10 % of its mean in the shapes 1, cos psi and sin psi, re-solves the
wake, and fits the inflow change by the Pitt-Peters states; ``L = dl / dF`` in their
loads ``[C_T, C_c, C_s]``.  Printed, as Markdown, beside Pitt-Peters' ``L`` at the same
inflow (the linear trim's), each case identified "open" (the perturbed wakes with the
wake's own near wake: no shed vorticity, no root vortex) and "closed" (the default: root
vortex and shed segments over the whole wake, ``NearWake(shed=True, root_vortex=True)``):

- hover, bo105-baseline, T = 25 kN, the wake at fixed circulation of the linear-inflow trim,
  with the default 30 deg inboard sheet (also closed with the sheet and root vortex
  convected at the trim's mean inflow instead of the perturbed wake's own,
  ``consistent=False``) and, open, with the sheet kept for 720 deg (also with the rigid
  parts at the trim's mean inflow); "cyclic test" is
  whether the hover gains meet the assertions of
  ``test_hover_wake_cyclic_gains_are_pitt_peters_when_the_wake_is_closed``;
- the seed cases (bo105-baseline and bo105-smart at mu = 0.15, shaft 2 deg, and 0.25,
  shaft 4 deg; 25 kN, hub moments 10 N m), each about its coupled free-wake trim.

    python3 scripts/freewake_inflow_gains.py
    python3 scripts/freewake_inflow_gains.py --shed
    python3 scripts/freewake_inflow_gains.py --low-speed

``--low-speed`` identifies the gains (closed, as by default) about ``low_speed_wake()``'s
coupled trims of bo105-baseline in hover and at mu = 0.25 (shaft 4 deg): the hover state
on which the coupled trim converges with a real rotor's induced power (docs/freewake.md,
"Hover and low speed"); and at mu = 0.25 again with ``own_wake_at_panels`` off (the
blade's own young wake seen through the blade-core floor, as by default).

``--shed`` prints each case identified open without and with the shed segments of the
near-wake lattice in the wake itself (``NearWake(shed=True)``; in hover with the sheet
kept for 30, 720 and 1440 deg) and the cyclic test; then the seed trims' controls and
4/rev hub loads without and with it, and their wall times.  A trim that does not converge
with the default coupling is tried again averaging the wake over 8 cycles of its limit
cycle per pass (``CouplingSettings(cycles_per_pass=8)``).
"""

from __future__ import annotations

import argparse
import dataclasses
import math
import os
import time

import numpy as np

from rotorlab.aero.dynamic_inflow import PittPeters
from rotorlab.aero.freewake.wake import FreeWakeSettings, NearWake, sample_blade, solve_free_wake
from rotorlab.aero.inflow import LinearInflow
from rotorlab.analyses.freewake import (
    CouplingSettings,
    free_wake_trim,
    identify_inflow_gains,
    low_speed_wake,
)
from rotorlab.analyses.trim import TrimSettings, flight_condition, trim
from rotorlab.definition import load_rotor
from rotorlab.definition.flight import WindTunnelTrim
from rotorlab.errors import ConvergenceError

SEED = WindTunnelTrim(thrust=25000.0, roll_moment=10.0, pitch_moment=10.0)
CASES = [("bo105-baseline", 0.15, 2.0), ("bo105-smart", 0.15, 2.0),
         ("bo105-baseline", 0.25, 4.0), ("bo105-smart", 0.25, 4.0)]  # fmt: skip


def _row(label: str, L: np.ndarray, linear) -> str:
    """One case: the free wake's L and Pitt-Peters' at the linear trim's inflow."""
    op = linear.operating_point()
    _, pp = PittPeters().matrices(float(op.advance_ratio), float(np.real(op.uniform_inflow)),
                                  float(np.real(op.lambda_i)))  # fmt: skip

    def fmt(m):
        return "; ".join(", ".join(f"{v:+.2f}" for v in row) for row in m)

    return f"| {label} | {fmt(L)} | {fmt(pp)} | {L[0, 0] / pp[0, 0]:.2f} |"


def _cyclic_test(L: np.ndarray, pp: np.ndarray) -> str:
    """Whether ``L`` meets the hover cyclic-gain test (its assertions, not run by pytest)."""
    ok = (L[1, 1] > 0 and L[2, 2] > 0 and 0.75 < L[1, 1] / pp[1, 1] < 1.33
          and 0.75 < L[2, 2] / pp[2, 2] < 1.33 and abs(L[1, 2]) < 0.1 * L[1, 1]
          and abs(L[2, 1]) < 0.1 * L[1, 1])  # fmt: skip
    return "passes" if ok else "fails"


def _start(header: str, columns: int):
    """Print the table's head; return the clock and bo105-baseline's hover linear trim."""
    print(f"{os.cpu_count()} CPUs; L rows l_0, l_1c, l_1s; columns C_T, C_c, C_s\n")
    print(header)
    print("|---" * columns + "|")
    t0 = time.perf_counter()
    rotor = load_rotor("bo105-baseline")
    lin = trim(rotor, flight_condition(0.0, 0.0), WindTunnelTrim(thrust=25000.0),
               inflow=LinearInflow(), settings=TrimSettings(harmonics=4))  # fmt: skip
    return t0, lin


def _shed_tables():
    """Gains and seed trims without and with the shed segments (``--shed``)."""
    t0, lin = _start("| case | shed | free wake L | Pitt-Peters L | L_00 ratio | "
                            "L_11 ratio | cyclic test |", 7)  # fmt: skip

    def row(label, shed, L, linear, hover):
        cells = _row(label, L, linear).split(" | ")
        pp = _pitt_peters(linear)
        test = _cyclic_test(L, pp) if hover else "-"
        print(f"{cells[0]} | {'on' if shed else 'off'} | {cells[1]} | {cells[2]} | "
              f"{L[0, 0] / pp[0, 0]:.2f} | {L[1, 1] / pp[1, 1]:.2f} | {test} |",
              flush=True)  # fmt: skip

    for age in (30.0, 720.0, 1440.0):
        for shed in (False, True):
            st = FreeWakeSettings(near_wake=NearWake(age_deg=age, shed=shed))
            wake = solve_free_wake(sample_blade(lin, st.azimuths(4), st), st)
            L = identify_inflow_gains(lin, wake, closed=False)["gains"]
            row(f"hover, {age:.0f} deg sheet", shed, L, lin, True)
    trims = {}
    for name, mu, tilt in CASES:
        for shed in (False, True):
            st = FreeWakeSettings(near_wake=NearWake(shed=shed))
            label = f"{name}, mu = {mu}"
            try:
                fw = free_wake_trim(load_rotor(name), flight_condition(mu, tilt), SEED,
                                    settings=TrimSettings(harmonics=8), wake=st)  # fmt: skip
            except ConvergenceError as err:
                print(f"| {label} | {'on' if shed else 'off'} | the trim did not converge: "
                      f"{err.args[0][:110]}; again with 8 cycles per pass | | | | |",
                      flush=True)  # fmt: skip
                label += ", 8 cycles per pass"
                try:
                    fw = free_wake_trim(load_rotor(name), flight_condition(mu, tilt), SEED,
                                        settings=TrimSettings(harmonics=8), wake=st,
                                        coupling=CouplingSettings(cycles_per_pass=8))  # fmt: skip
                except ConvergenceError as again:
                    trims[(name, mu, shed)] = again
                    continue
            trims[(name, mu, shed)] = fw
            row(label, shed, identify_inflow_gains(fw.trim, fw.wake, closed=False)["gains"],
                fw.linear, False)  # fmt: skip
        # Like for like: the shed wake at the circulation of the trim without it.
        off = trims[(name, mu, False)]
        st = dataclasses.replace(off.wake.settings, near_wake=NearWake(shed=True))
        wake = solve_free_wake(sample_blade(off.trim, off.wake.psi.size, st), st, initial=off.wake)
        row(f"{name}, mu = {mu}, the trim without shed", True,
            identify_inflow_gains(off.trim, wake, closed=False)["gains"], off.linear,
            False)  # fmt: skip
    print(f"\n{time.perf_counter() - t0:.0f} s\n")
    print(
        "| case | shed | theta_0, theta_1c, theta_1s (deg) | 4/rev in-plane force, out-of-plane "
        "force (N), in-plane moment (N m) | passes | wall time (s) |"
    )
    print("|---|---|---|---|---|---|")
    for name, mu, _ in CASES:
        for shed in (False, True):
            fw = trims[(name, mu, shed)]
            if isinstance(fw, ConvergenceError):
                print(f"| {name}, mu = {mu} | {'on' if shed else 'off'} | did not converge | | "
                      f"{len(getattr(fw, 'passes', []))} | |")  # fmt: skip
                continue
            c = fw.trim.controls
            nb = fw.trim.hub.nbrev()
            ctrl = ", ".join(f"{math.degrees(c[k]):.3f}" for k in ("theta0", "theta1c", "theta1s"))
            hub = (f"{nb['in_plane_force']:.1f}, {nb['out_of_plane_force']:.1f}, "
                   f"{nb['in_plane_moment']:.1f}")  # fmt: skip
            passes = f"{len(fw.history)}" + (
                f" ({fw.coupling.cycles_per_pass} cycles per pass)"
                if fw.coupling.cycles_per_pass > 1 else "")  # fmt: skip
            print(f"| {name}, mu = {mu} | {'on' if shed else 'off'} | {ctrl} | {hub} | "
                  f"{passes} | {fw.wall_time_s:.1f} |")  # fmt: skip
        off, on = trims[(name, mu, False)], trims[(name, mu, True)]
        if isinstance(on, ConvergenceError):
            continue
        d = max(abs(math.degrees(on.trim.controls[k] - off.trim.controls[k]))
                for k in ("theta0", "theta1c", "theta1s"))  # fmt: skip
        print(f"| {name}, mu = {mu} | on - off | largest {d:.3f} deg | | | ratio "
              f"{on.wall_time_s / off.wall_time_s:.2f} |")  # fmt: skip
    # The cost of a sweep: 30 sweeps of the baseline wake at mu = 0.15, best of three.
    off = trims[("bo105-baseline", 0.15, False)]
    cost = {}
    for shed in (False, True):
        st = dataclasses.replace(off.wake.settings, near_wake=NearWake(shed=shed), max_iter=30,
                                 tol=1e-12, average_sweeps=0, stall_sweeps=0)  # fmt: skip
        smp = sample_blade(off.trim, off.wake.psi.size, st)
        cost[shed] = min(solve_free_wake(smp, st, initial=off.wake).wall_time_s
                         for _ in range(3))  # fmt: skip
    print(
        f"\n30 wake sweeps, bo105-baseline mu = 0.15: {cost[False]:.2f} s without shed, "
        f"{cost[True]:.2f} s with (ratio {cost[True] / cost[False]:.2f})"
    )


def _pitt_peters(linear) -> np.ndarray:
    """Pitt-Peters' ``L`` at the linear trim's inflow."""
    op = linear.operating_point()
    _, pp = PittPeters().matrices(float(op.advance_ratio), float(np.real(op.uniform_inflow)),
                                  float(np.real(op.lambda_i)))  # fmt: skip
    return pp


def _low_speed_table():
    """Gains about ``low_speed_wake()``'s coupled trims (``--low-speed``)."""
    t0, _ = _start("| case | free wake L | Pitt-Peters L | diagonal, free wake / Pitt-Peters "
                   "| cyclic test | wake's mean inflow / trim's |", 6)  # fmt: skip
    wake, coupling = low_speed_wake()
    floored = dataclasses.replace(wake, own_wake_at_panels=False)
    for name, mu, tilt, st, note in (
        ("bo105-baseline", 0.0, 0.0, wake, ""),
        ("bo105-baseline", 0.25, 4.0, wake, ""),
        ("bo105-baseline", 0.25, 4.0, floored, ", own wake floored"),
    ):
        fw = free_wake_trim(load_rotor(name), flight_condition(mu, tilt), SEED, wake=st,
                            settings=TrimSettings(harmonics=8), coupling=coupling)  # fmt: skip
        ident = identify_inflow_gains(fw.trim, fw.wake)
        L, ref = ident["gains"], _pitt_peters(fw.linear)
        ratio = " / ".join(f"{a / b:.2f}" for a, b in zip(np.diag(L), np.diag(ref), strict=True))
        cells = _row(f"{name}, mu = {mu}{note}", L, fw.linear).split(" | ")
        test = _cyclic_test(L, ref) if mu == 0 else "-"
        lam = ident["mean_inflow"] / ident["trim_mean_inflow"]
        print(f"{cells[0]} | {cells[1]} | {cells[2]} | {ratio} | {test} | {lam:.3f} |",
              flush=True)  # fmt: skip
    print(f"\n{time.perf_counter() - t0:.0f} s")


def main():
    """Print the table (``--shed``, ``--low-speed``: the other tables)."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--shed", action="store_true",
                        help="compare the wake without and with shed segments")  # fmt: skip
    parser.add_argument("--low-speed", action="store_true",
                        help="the gains about low_speed_wake()'s coupled trims")  # fmt: skip
    args = parser.parse_args()
    if args.shed:
        _shed_tables()
        return
    if args.low_speed:
        _low_speed_table()
        return
    t0, lin = _start("| case | identified | free wake L | Pitt-Peters L | diagonal, free wake / "
                     "Pitt-Peters | cyclic test | wake's mean inflow / trim's |", 7)  # fmt: skip

    def line(label, how, ident, linear, hover=False):
        L = ident["gains"]
        ref = _pitt_peters(linear)
        ratio = " / ".join(f"{a / b:.2f}" for a, b in zip(np.diag(L), np.diag(ref), strict=True))
        cells = _row(label, L, linear).split(" | ")
        test = _cyclic_test(L, ref) if hover else "-"
        lam = ident["mean_inflow"] / ident["trim_mean_inflow"]
        print(f"{cells[0]} | {how} | {cells[1]} | {cells[2]} | {ratio} | {test} | {lam:.3f} |",
              flush=True)  # fmt: skip

    for label, near in (("hover, 30 deg sheet", NearWake()),
                        ("hover, 720 deg sheet", NearWake(age_deg=720))):  # fmt: skip
        st = FreeWakeSettings(near_wake=near)
        wake = solve_free_wake(sample_blade(lin, st.azimuths(4), st), st)
        for how, kw in (("open", {"closed": False}), ("closed", {}),
                        ("closed, rigid parts at the trim's mean inflow",
                         {"consistent": False})):  # fmt: skip
            if near.age_deg > 30 and how == "closed":
                continue
            if near.age_deg > 30 and not kw.get("consistent", True):
                how, kw = "open, rigid parts at the trim's mean inflow", {"closed": False,
                                                                          "consistent": False}
            line(label, how, identify_inflow_gains(lin, wake, **kw), lin, hover=True)
    for name, mu, tilt in CASES:
        fw = free_wake_trim(load_rotor(name), flight_condition(mu, tilt), SEED,
                            settings=TrimSettings(harmonics=8))  # fmt: skip
        for how, kw in (("open", {"closed": False}), ("closed", {})):
            line(f"{name}, mu = {mu}", how, identify_inflow_gains(fw.trim, fw.wake, **kw),
                 fw.linear)  # fmt: skip
    print(f"\n{time.perf_counter() - t0:.0f} s")

if __name__ == "__main__":
    main()
