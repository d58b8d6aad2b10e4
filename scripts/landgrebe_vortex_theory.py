"""Whether Landgrebe's measured hover wake moves as its own tip vortices make it move.

For docs/freewake.md.  A check of the free wake's disagreement with Landgrebe's
generalized wake (J. AHS 17(4), 1972; ``rotorlab.analyses.validation.landgrebe_tip_vortex``)
that leaves the free wake out: four helical tip vortices are put on Landgrebe's
trajectory for bo105-baseline in hover (4 blades, twist -8 deg) at 12.5, 25 and 37.5 kN,
40 turns long, and the Biot-Savart law gives the axial speed of the reference vortex
there (``rotorlab.analyses.vortex_rings.helix_speed``: fine straight segments, its own
filament cut off within Moore & Saffman's ``0.642 r_c``, which gives a thin ring Kelvin's
speed): before the first blade passage (ages 10-80 deg, mean) against his
``k_1 Omega R``, and after it (180, 360, 720 deg) against his ``k_2 Omega R``.  All speeds
are linear in ``Gamma``; the table gives them for the tip-vortex strength the model's
coupled trim sheds (``low_speed_wake()``, as ``Gamma / Gamma_ideal`` with
``Gamma_ideal = 2 T / (N_b rho Omega R^2)``, the uniform circulation of an ideal rotor),
and the strength at which the vortices would move as Landgrebe measured.  The blade's
bound-circulation peak of the linear (uniform-inflow) trim is given beside: the strength
a blade sheds without the wake's local upwash.  The cores are the free wake's (0.1 chord
at release, Squire growth with delta 5000), and the early speed also with a 0.02-chord
core (a faster self-induced speed).

Then the inboard sheet beside the tip vortex, for each loading (the linear trim's and the
coupled trim's) its own tip-vortex strength and sheet (:func:`sheet`: the free wake's
trailed lines, their strengths from the azimuthal mean of the panel loading, leaving at
the tip's height, converging on the root or contracting with the tip vortex), and the
loadings' peaks and the lines trailed near them.  Then the free wake itself on the
trajectory (:func:`free_wake_on`: one unrelaxed sweep of its velocities there, and the
wake relaxed from there).

Two more tables check the methods.  The ring model of the same module (one ring per blade
passage, exact ring fields by elliptic integrals, Kelvin's speed: no code shared with the
free wake) against the helices on Landgrebe's trajectory at 25 kN; and the free wake
itself, the tip-vortex-only hover wake (no inboard sheet, local induction on) of the
25 kN linear trim relaxed at fixed circulation, against the helices and rings on its own
trajectory and strength.

    python3 scripts/landgrebe_vortex_theory.py
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from rotorlab.aero.freewake.wake import (
    FreeWakeSettings,
    core_radii,
    sample_blade,
    solve_free_wake,
    tip_vortex_panel,
)
from rotorlab.aero.inflow import UniformInflow
from rotorlab.analyses.freewake import free_wake_trim, low_speed_wake
from rotorlab.analyses.trim import TrimSettings, flight_condition, solidity, trim
from rotorlab.analyses.validation import landgrebe_tip_vortex
from rotorlab.analyses.vortex_rings import (
    helix_speed,
    ring_stack_descent,
    trailer_speed,
    wake_trajectory,
)
from rotorlab.definition import load_rotor
from rotorlab.definition.flight import WindTunnelTrim

TWIST = -8.0
EARLY = np.radians(np.arange(10, 90, 10))
LATE = np.radians([180.0, 360.0, 720.0])
TURNS = 40


def landgrebe_trajectory(ct: float, sigma: float, nb: int, radius: float):
    """Landgrebe's tip vortex ``age -> (r, z)`` (m) for the ring model."""

    def traj(age):
        r, z, _, _ = landgrebe_tip_vortex(ct, sigma, nb, TWIST, age)
        return r * radius, z * radius

    return traj


def free_wake_core(settings: FreeWakeSettings, chord: float, omega: float):
    """Return the free wake's tip-vortex core ``age -> r_c`` (m)."""
    return lambda age: float(core_radii(settings, chord, omega, np.array([age]))[0])


def sheet(sample, kind: str, tip_traj, sheet_age: float, speed_factor: float = 1.0):
    """Return the inboard sheet's trailed lines ``(trajectories, strengths)`` of a blade sample.

    Strengths as the free wake's (``rotorlab.aero.freewake.wake``): ``Gamma_{e-1} -
    Gamma_e`` at the panel edges inboard of the circulation peak (the azimuthal mean of
    the sample's panels, a hover blade), descending rigidly at ``speed_factor`` times the
    blade's mean induced inflow.  ``kind``: ``"root"``, converging linearly on the root
    cutout over ``sheet_age`` (rad) and on as the root vortex (the free wake's closed
    sheet); ``"contracting"``, each line at its release radius times the tip vortex's
    contraction ``r_tip(zeta) / R``.
    """
    gp = sample.gamma_panels.mean(axis=0)
    R = sample.radius
    peak = int(tip_vortex_panel(gp[None], sample.edges_r, R, sample.lift_sign)[0])
    g_ext = np.concatenate([[0.0], gp])
    strengths = (g_ext[:-1] - g_ext[1:])[: peak + 1]
    radii = sample.edges_r[: peak + 1]
    v = speed_factor * sample.mean_inflow * sample.omega * R
    root = sample.edges_r[0]

    def line(r0):
        def traj(zeta):
            zeta = np.asarray(zeta, float)
            if kind == "root":
                f = np.clip(zeta / sheet_age, 0.0, 1.0)
                r = (1 - f) * r0 + f * root
            else:
                r = r0 * tip_traj(zeta)[0] / R
            return r, -v * zeta / sample.omega

        return traj

    return [line(r0) for r0 in radii], strengths


def free_wake_on(traj, fw):
    """Put the coupled trim's free wake on the trajectory ``traj`` (hover): what it does there.

    One unrelaxed sweep (``relaxation = 1``) of the wake's own velocities on ``traj``
    (every blade's tip vortex and far wake placed on it, the sheet and bound vortices the
    trim's) integrates the markers from the release: returns the mean descent speed
    (m/s) to the first blade passage and from there to 720 deg, and the largest distance
    (R) between the wake relaxed from ``traj`` and the trim's own converged wake.
    """
    sol, st = fw.wake, fw.wake.settings
    smp = sample_blade(fw.trim, st.azimuths(sol.n_blades), st)
    R, om, n = smp.radius, smp.omega, sol.psi.size
    J1, F = sol.geometry.shape[1], sol.far.shape[1]
    zeta = np.arange(J1 + F) * 2 * np.pi / n
    r, z = traj(zeta)
    ang = sol.psi[:, None] - zeta[None, :]
    full = np.stack(np.broadcast_arrays(r * np.cos(ang), r * np.sin(ang),
                                        smp.release[:, 2:3] + z[None, :]), axis=-1)  # fmt: skip
    start = dataclasses.replace(sol, geometry=full[:, :J1].copy(), far=full[:, J1:].copy(),
                                history=[1.0])  # fmt: skip
    one = solve_free_wake(smp, dataclasses.replace(st, max_iter=1, relaxation=1.0, tol=1e-12),
                          initial=start)  # fmt: skip
    first, last = n // sol.n_blades, 2 * n
    h = one.geometry[0, :, 2] - one.geometry[0, 0, 2]
    early = h[first] / (zeta[first] / om)
    later = (h[last] - h[first]) / ((zeta[last] - zeta[first]) / om)
    back = solve_free_wake(smp, dataclasses.replace(st, max_iter=400), initial=start)
    if not back.converged:
        raise RuntimeError("the wake relaxed from the trajectory did not converge")
    moved = float(np.sqrt(np.sum((back.geometry - sol.geometry) ** 2, axis=-1)).max()) / R
    return early, later, moved, back.iterations


def _xy(traj, age: float):
    """Return the reference tip vortex's point ``(x, y, z)`` (m) at ``age`` (its blade at 0)."""
    r, z = traj(np.array([age]))
    return r[0] * math.cos(-age), r[0] * math.sin(-age), z[0]


def helix_speeds(traj, ages, nb, gamma, core, top):
    """:func:`helix_speed` at each of ``ages``; ``core`` a radius (m) or ``age -> r_c``."""
    return np.array([helix_speed(traj, a, nb, gamma, core(a) if callable(core) else core, top)
                     for a in ages])  # fmt: skip


def main() -> None:
    """Print the tables."""
    rotor = load_rotor("bo105-baseline")
    wake, coupling = low_speed_wake()
    st = FreeWakeSettings()
    top = 2 * np.pi * TURNS
    print("Landgrebe's trajectory, four helices of the coupled trim's tip-vortex strength "
          "(speeds m/s, negative down):\n")  # fmt: skip
    print("| thrust, kN | C_T/sigma | Gamma/Gamma_ideal: linear trim's peak, coupled trim's "
          "tip vortex | early: mean 10-80 deg, free wake's core (0.02 c core) "
          "| early: Landgrebe k_1 Omega R | Gamma/Gamma_ideal for k_1 (0.02 c core) "
          "| later: at 180, 360, 720 deg | later: Landgrebe k_2 Omega R "
          "| Gamma/Gamma_ideal for k_2 at 180, 360, 720 deg |")  # fmt: skip
    print("|---|---|---|---|---|---|---|---|---|")
    checks = {}
    sheets, own, spikes = [], [], []
    for thrust in (12500.0, 25000.0, 37500.0):
        target = WindTunnelTrim(thrust=thrust, roll_moment=10.0, pitch_moment=10.0)
        lin = trim(rotor, flight_condition(0.0, 0.0), target, inflow=UniformInflow())
        m = lin.model
        R, om, nb = m.radius, m.omega, m.n_blades
        g_ideal = 2 * thrust / (nb * m.rho * om * R**2)
        peak = float(np.max(sample_blade(lin, wake.azimuths(nb), wake).gamma_panels[0]))
        fw = free_wake_trim(rotor, flight_condition(0.0, 0.0), target,
                            settings=TrimSettings(harmonics=8), wake=wake,
                            coupling=coupling)  # fmt: skip
        g_tip = float(np.mean(fw.wake.gamma_tip))
        ct = thrust / (m.rho * math.pi * R**2 * m.tip_speed**2)
        sigma = solidity(m)
        _, _, k1, k2 = landgrebe_tip_vortex(ct, sigma, nb, TWIST, 0.0)
        traj = landgrebe_trajectory(ct, sigma, nb, R)
        chord = float(np.interp(0.75 * R, m.beam.r, m.chord))
        core = free_wake_core(st, chord, om)
        early = helix_speeds(traj, EARLY, nb, g_tip, core, top)
        thin = helix_speeds(traj, EARLY, nb, g_tip, 0.02 * chord, top)
        late = helix_speeds(traj, LATE, nb, g_tip, core, top)
        if thrust == 25000.0:
            checks = {"traj": traj, "gamma": g_tip, "core": core, "thin": 0.02 * chord,
                      "early": thin, "late": late}  # fmt: skip
        v1, v2 = k1 * m.tip_speed, k2 * m.tip_speed
        # The speeds are linear in Gamma: the strength at which the vortices would move as
        # measured (none where they rise).
        need1 = g_tip * v1 / np.mean(thin) / g_ideal
        need1 = f"{need1:.1f}" if need1 > 0 else "none (they rise)"
        need2 = g_tip * v2 / late / g_ideal
        fe, fl, moved, sweeps = free_wake_on(traj, fw)
        own.append(f"| {thrust / 1000:g} | {fe:+.2f} ({v1:+.2f}) | {fl:+.2f} ({v2:+.2f}) "
                   f"| {moved:.4f} ({sweeps} sweeps) |")  # fmt: skip
        # The tip vortex with the inboard sheet, for each loading its own strength.
        sheet_age = math.radians(wake.near_wake.age_deg)
        samples = (("linear trim", sample_blade(lin, wake.azimuths(nb), wake)),
                   ("coupled trim", sample_blade(fw.trim, wake.azimuths(nb), wake)))  # fmt: skip
        for label, smp in samples:
            gp = smp.gamma_panels.mean(axis=0)
            e = int(tip_vortex_panel(gp[None], smp.edges_r, R, smp.lift_sign)[0])
            lines, gs = sheet(smp, "root", traj, 1.0)
            near = smp.edges_r[: e + 1] >= smp.edges_r[e + 1] - 0.1 * R
            spikes.append(f"| {thrust / 1000:g} | {label} | {smp.edges_r[e] / R:.3f}-"
                          f"{smp.edges_r[e + 1] / R:.3f} | {gp[e] / g_ideal:.2f} "
                          f"| {np.sum(gs[near]):+.2f} | {np.sum(gs):+.2f} |")  # fmt: skip
            g = peak if label == "linear trim" else g_tip
            tip_e, tip_l = np.mean(thin) * g / g_tip, late * g / g_tip
            for kind, factor, name in (("root", 1.0, "the free wake's: on the root over "
                                        f"{wake.near_wake.age_deg:.0f} deg, at the mean inflow"),
                                       ("contracting", 1.0, "contracting, at the mean inflow"),
                                       ("contracting", 0.5, "contracting, at half of it")):  # fmt: skip
                lines, gs = sheet(smp, kind, traj, sheet_age, factor)
                ws = [trailer_speed(np.array([*_xy(traj, a)]), lines, gs, nb, 0.25 * chord, top)
                      for a in EARLY]  # fmt: skip
                wl = np.array([trailer_speed(np.array([*_xy(traj, a)]), lines, gs, nb,
                                             0.25 * chord, top) for a in LATE])  # fmt: skip
                tot = tip_l + wl
                sheets.append(
                    f"| {thrust / 1000:g} | {label}: {g / g_ideal:.2f} | {name} "
                    f"| {tip_e:+.2f}, {np.mean(ws):+.2f}, {tip_e + np.mean(ws):+.2f} ({v1:+.2f}) "
                    f"| {', '.join(f'{x:+.2f}' for x in tot)} ({v2:+.2f}) |"
                )
        print(f"| {thrust / 1000:g} | {ct / sigma:.3f} | {peak / g_ideal:.2f}, {g_tip / g_ideal:.2f} "
              f"| {np.mean(early):+.2f} ({np.mean(thin):+.2f}) | {v1:+.2f} | {need1} "
              f"| {', '.join(f'{v:+.2f}' for v in late)} | {v2:+.2f} "
              f"| {', '.join(f'{g:.2f}' for g in need2)} |")  # fmt: skip

    print("\nThe tip vortex and the inboard sheet on Landgrebe's trajectory, each loading's "
          "own tip-vortex strength and sheet (m/s; the sheet's lines with the free wake's "
          "0.25 c core; the tip vortex's early speed with the 0.02 c core):\n")  # fmt: skip
    print("| thrust, kN | loading: Gamma/Gamma_ideal | sheet | early: tip vortex, sheet, "
          "total (Landgrebe) | later: total at 180, 360, 720 deg (Landgrebe) |")  # fmt: skip
    print("|---|---|---|---|---|")
    for row in sheets:
        print(row)

    print("\nThe loadings' peaks (azimuthal mean of the panels) and the sheet's lines "
          "trailed within 0.1 R inboard of the peak panel's outer edge (m^2/s):\n")  # fmt: skip
    print("| thrust, kN | loading | peak panel, r/R | Gamma_peak/Gamma_ideal "
          "| lines within 0.1 R | all lines |")  # fmt: skip
    print("|---|---|---|---|---|---|")
    for row in spikes:
        print(row)

    print("\nThe coupled trim's free wake on Landgrebe's trajectory: the mean descent speed "
          "one unrelaxed sweep of its own velocities there gives (m/s), and the largest "
          "distance of the wake relaxed from there to the trim's converged wake (R):\n")  # fmt: skip
    print("| thrust, kN | to the first passage (Landgrebe) | first passage to 720 deg "
          "(Landgrebe) | relaxed from Landgrebe's: distance to the trim's wake |")  # fmt: skip
    print("|---|---|---|---|")
    for row in own:
        print(row)

    c = checks
    print("\nThe ring model against the helices on Landgrebe's trajectory (25 kN, Gamma = "
          f"{c['gamma']:.2f} m^2/s; early ages with the 0.02 c core, later ones with the "
          "free wake's; m/s):\n")  # fmt: skip
    ages = np.concatenate([EARLY, LATE])
    print("| wake age, deg | " + " | ".join(f"{d:.0f}" for d in np.degrees(ages)) + " | mean 10-80 |")
    print("|---|" + "---|" * (ages.size + 1))
    r_early, _, _ = ring_stack_descent(c["traj"], EARLY, 4, c["gamma"], c["thin"], top)
    r_late, _, _ = ring_stack_descent(c["traj"], LATE, 4, c["gamma"], c["core"], top)
    rows = (("helices", np.concatenate([c["early"], c["late"]])),
            ("rings", np.concatenate([r_early, r_late])))  # fmt: skip
    for label, v in rows:
        print(f"| {label} | " + " | ".join(f"{x:+.2f}" for x in v)
              + f" | {np.mean(v[:EARLY.size]):+.2f} |")  # fmt: skip

    print("\nThe free wake on its own trajectory against the helices and rings there (25 kN "
          "linear trim, tip vortex only, relaxed at fixed circulation; m/s; the last two "
          "columns each on its own wake):\n")  # fmt: skip
    target = WindTunnelTrim(thrust=25000.0, roll_moment=10.0, pitch_moment=10.0)
    lin = trim(rotor, flight_condition(0.0, 0.0), target, inflow=UniformInflow())
    base = FreeWakeSettings(free_turns=4.0, near_wake=None, relaxation=0.3, local_induction=True)
    variants = {"10 deg": base,
                "5 deg": dataclasses.replace(base, azimuth_step_deg=5.0),
                "no local": dataclasses.replace(base, local_induction=False)}  # fmt: skip
    rows = {deg: [] for deg in (270, 360, 450, 540, 630)}
    for key, st in variants.items():
        for deg, row in zip(rows, own_wake_speeds(lin, st, list(rows)), strict=True):
            rows[deg].append(row if key == "10 deg" else row[:1] + row[1:2])
    print("| wake age, deg | free wake dz/dt | helices | rings | free wake / helices "
          "| the same, 5 deg steps | the same, no local induction |")  # fmt: skip
    print("|---|---|---|---|---|---|---|")
    for deg, ((vz, h, rg), (v5, h5), (vn, hn)) in rows.items():
        print(f"| {deg} | {vz:+.2f} | {h:+.2f} | {rg:+.2f} | {vz / h:.3f} | {v5 / h5:.3f} "
              f"| {vn / hn:.3f} |")


def own_wake_speeds(lin, st: FreeWakeSettings, degs):
    """``(free wake dz/dt, helices, rings)`` (m/s) at ages ``degs`` of the relaxed wake."""
    om = lin.model.omega
    smp = sample_blade(lin, st.azimuths(4), st)
    sol = solve_free_wake(smp, st)
    if not sol.converged:
        raise RuntimeError(f"the tip-vortex-only wake did not converge: {sol.history[-3:]}")
    own, wake_ages, speed = wake_trajectory(sol)
    g = float(np.mean(sol.gamma_tip))
    core = free_wake_core(st, smp.chord, om)
    out = []
    for deg in degs:
        vz = speed(deg, om)
        a = math.radians(deg)
        h = helix_speed(own, a, 4, g, core(a), wake_ages[-1])
        v, _, _ = ring_stack_descent(own, [a], 4, g, core, wake_ages[-1])
        out.append((vz, h, float(v[0])))
    return out


if __name__ == "__main__":
    main()
