"""The seed's section 2 tables of docs/smart-device.md, re-measured.

Prints, as Markdown: for each bundled section 2 variant, Delta theta in vacuum and in
hover at T = 25 kN (the same as ``rotorlab morph ROTOR`` and ``rotorlab morph ROTOR
--thrust 25000 --stability``), its fraction of the 5 deg requirement and the three least
damped modes below 6/rev of the actuated blade in hover (Floquet, default
discretization); then Delta theta of ``bo105-morph-masses`` in hover against the
vertical offset of its point masses; then the MRF alone (``bo105-morph-mrf75``) at the
flap-stiffness factors of both readings of the seed's "K_MRF equal to 65 % / 75 % of the
initial stiffness" (factors 0.65 / 0.75 if it is the stiffness left, 0.35 / 0.25 if it is
the reduction).  With ``--fixes``, also what the forward-flight
fixes that act in hover moved: two of the variants with one fix undone at a time (the
patches of scripts/seed_fix_effects.py; nothing in the package changes).  With
``--verification``, the largest relative errors of the tip deflection and slope in the
checks of tests/verification/test_morph.py (its beams and references).  Usage::

    python3 scripts/smart_device_tables.py [--fixes] [--verification]
"""

from __future__ import annotations

import argparse
import contextlib
import sys
from pathlib import Path

import rotorlab.analyses.trim as trim_module
from rotorlab.analyses.morph import morph
from rotorlab.definition import load_rotor
from rotorlab.model import AeroSettings

THRUST = 25000.0
ROTORS = (
    "bo105-morph-mrf75",
    "bo105-morph-sma30",
    "bo105-morph-mrf50-sma30",
    "bo105-morph-masses",
    "bo105-smart-hover-morph",
    "bo105-smart-hover-redesign-m040",
    "bo105-smart-hover-redesign-m025",
)
OFFSETS_M = (0.0, 0.010, 0.020, 0.033)
# (seed's K_MRF, reading, flap-stiffness factor over the MRF zone)
MRF_READINGS = (
    ("65 %", "stiffness left", 0.65),
    ("75 %", "stiffness left", 0.75),
    ("65 %", "reduction", 0.35),
    ("75 %", "reduction", 0.25),
)


def variants_table():
    """Print Delta theta in vacuum and in hover and the hover stability of each variant."""
    print("| rotor | Delta theta, vacuum | Delta theta, T = 25 kN | % of 5 deg "
          "| hover stability (least damped, real part 1/s) |")  # fmt: skip
    print("|---|---|---|---|---|")
    for name in ROTORS:
        rotor = load_rotor(name)
        vac = morph(rotor)
        hov = morph(rotor, thrust=THRUST, with_stability=True)
        low = [m for m in hov.stability.modes if m.frequency_per_rev < 6][:3]
        modes = ", ".join(f"{m.label} {m.order} {m.real_part_per_s:.3f}" for m in low)
        print(f"| `{name}` | {vac.delta_theta_deg:+.3f} | {hov.delta_theta_deg:+.3f} | "
              f"{100 * hov.requirement_fraction:.1f} | {modes} |", flush=True)  # fmt: skip


def offset_table():
    """Print Delta theta of bo105-morph-masses in hover against the masses' vertical offset."""
    base = load_rotor("bo105-morph-masses")
    print("\n| vertical offset of m1, m2, M (mm) | Delta theta, T = 25 kN (deg) |")
    print("|---|---|")
    for z in OFFSETS_M:
        rotor = base.model_copy(
            update={
                "point_masses": [
                    p.model_copy(update={"vertical_offset": z}) for p in base.point_masses
                ]
            }
        )
        res = morph(rotor, thrust=THRUST)
        print(f"| {1000 * z:g} | {res.delta_theta_deg:+.3f} |", flush=True)


def mrf_table():
    """Print Delta theta of the MRF alone at the factors of both readings of K_MRF."""
    base = load_rotor("bo105-morph-mrf75")
    print("\n| seed's K_MRF | read as | stiffness factor | Delta theta, vacuum "
          "| Delta theta, T = 25 kN |")  # fmt: skip
    print("|---|---|---|---|---|")
    for k_mrf, reading, factor in MRF_READINGS:
        zones = [z.model_copy(update={"stiffness_factor": factor}) for z in base.mrf_zones]
        rotor = base.model_copy(update={"mrf_zones": zones})
        vac, hov = morph(rotor), morph(rotor, thrust=THRUST)
        print(f"| {k_mrf} | {reading} | {factor:g} | {vac.delta_theta_deg:+.3f} "
              f"| {hov.delta_theta_deg:+.3f} |", flush=True)  # fmt: skip


def _hover_variants():
    """Return the fixes that act in hover, each as a context manager that undoes it."""
    sys.path.insert(0, str(Path(__file__).resolve().parent))
    import seed_fix_effects as fixes

    return {
        "current model": contextlib.nullcontext,
        "incompressible": lambda: fixes.patched(
            trim_module, "AeroSettings", lambda: AeroSettings(compressibility=None)
        ),
        "no precone terms in U_T, U_P": fixes.no_precone_velocity_terms,
        "no Greenberg dU_T/dt Theta moment": fixes.old_greenberg_moment,
        "no torsion strain v''w'": fixes.no_torsion_strain_coupling,
    }


def fixes_table():
    """Print Delta theta and the hover stability with each hover-relevant fix undone."""
    print("\n| rotor | variant | Delta theta, T = 25 kN | least damped (real part 1/s) |")
    print("|---|---|---|---|")
    for name in ("bo105-morph-sma30", "bo105-smart-hover-morph"):
        for label, undo in _hover_variants().items():
            with undo():
                res = morph(load_rotor(name), thrust=THRUST, with_stability=True)
            low = [m for m in res.stability.modes if m.frequency_per_rev < 6][:3]
            modes = ", ".join(f"{m.label} {m.order} {m.real_part_per_s:.3f}" for m in low)
            print(f"| `{name}` | {label} | {res.delta_theta_deg:+.3f} | {modes} |", flush=True)


def verification_table():
    """Print the relative errors of the closed-form and shooting checks of test_morph.py."""
    sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests" / "verification"))
    import test_morph as t

    from rotorlab.analyses.modes import static_equilibrium

    def tip(omega, a, b):
        beam = t._beam(omega, a, b)
        return t._tip(beam, static_equilibrium(beam).x)

    c, a, b = 500.0, 8.7, 9.2
    rows = [
        ("non-rotating, end moment", tip(1e-6, 1e-6, t.L),
         (c * t.L**2 / (2 * t.EI), c * t.L / t.EI)),
        ("non-rotating, pair of couples", tip(1e-6, a, b),
         (c * (b - a) / t.EI * (t.L - (a + b) / 2), c * (b - a) / t.EI)),
    ] + [
        (f"rotating, Omega = {om:g} rad/s", tip(om, a, b), t._shooting(om, a, b, c))
        for om in (3.0, 8.0)
    ]  # fmt: skip
    print("\n| check | tip w, relative error | tip w', relative error |")
    print("|---|---|---|")
    for label, (w, slope), (w_ref, slope_ref) in rows:
        print(f"| {label} | {abs(w / w_ref - 1):.1e} | {abs(slope / slope_ref - 1):.1e} |")


if __name__ == "__main__":
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--fixes", action="store_true", help="also the fix-by-fix table")
    ap.add_argument("--verification", action="store_true", help="also the verification errors")
    args = ap.parse_args()
    variants_table()
    offset_table()
    mrf_table()
    if args.fixes:
        fixes_table()
    if args.verification:
        verification_table()
