"""Quasi-steady vs unsteady (indicial) section aerodynamics on the bundled studies' cases.

Prints, as Markdown (docs/aerodynamics.md): for the seed's forward-flight cases
(``seed-forward-flight``: both rotors, mu = 0.15 and 0.25) and the HART II cases
(``hart2-bl``, ``hart2-mn``, ``hart2-mv``), trimmed with the linear inflow as their study
files say, the controls, the 4/rev hub loads and the three lowest dampings (Floquet,
modes below 6/rev) with ``aero = "quasi-steady"``, ``"unsteady"`` and ``"dynamic-stall"``; for HART II also
the computed-minus-measured RMS of the 0.87 R normal force ``C_n M^2`` (1-10/rev) and of
the tip torsion; then, on the baseline rotor at mu = 0.25, the unsteady model's spanwise
layout (polynomials per term, or one state per node) against its cost, as wall-time
ratios to the quasi-steady trim measured in this run.

    python3 scripts/unsteady_aero_cases.py

About 15 min on two cores: the dynamic-stall Floquet takes about 30 s a case.
"""

from __future__ import annotations

import math
import time

from rotorlab.aero.unsteady import IndicialGreenberg
from rotorlab.analyses.stability import stability
from rotorlab.analyses.trim import TrimSettings, trim
from rotorlab.analyses.validation import hart2_comparison
from rotorlab.definition import load_rotor
from rotorlab.definition.study import load_study
from rotorlab.model import AeroSettings, aero_settings

MODELS = ("quasi-steady", "unsteady", "dynamic-stall")


def _lowest(tr, n=3, max_per_rev=6.0):
    modes = [m for m in stability(tr, "floquet").modes if m.frequency_per_rev < max_per_rev]
    return ", ".join(f"{m.label} {m.order} {m.real_part_per_s:.3f}" for m in modes[:n])


def _cases(study_name):
    study, base = load_study(study_name)
    for flight in study.flights:
        for name in study.rotors:
            yield study, load_rotor(name, relative_to=base), flight


def _row(study, rotor, flight, aero):
    tr = trim(rotor, flight, study.target, aero=aero_settings(aero),
              settings=TrimSettings(harmonics=study.numerics.harmonics))  # fmt: skip
    c = {k: math.degrees(v) for k, v in tr.controls.items()}
    h = tr.hub.nbrev()
    cells = [rotor.name, f"{flight.advance_ratio:g}", aero,
             f"{c['theta0']:.3f}, {c['theta1c']:.3f}, {c['theta1s']:.3f}",
             f"{math.hypot(h['Fx'], h['Fy']):.1f}", f"{h['Fz']:.1f}",
             f"{math.hypot(h['Mx'], h['My']):.1f}", _lowest(tr)]  # fmt: skip
    return tr, cells


HEAD = ("| rotor | mu | aero | theta0, theta1c, theta1s (deg) | 4/rev in-plane force (N) | "
        "4/rev vertical force (N) | 4/rev hub moment (N m) | lowest dampings: mode, Re (1/s) |")  # fmt: skip


def main() -> None:
    """Print the tables."""
    print(HEAD)
    print("|---" * 8 + "|")
    for study, rotor, flight in _cases("seed-forward-flight"):
        for aero in MODELS:
            print("| " + " | ".join(_row(study, rotor, flight, aero)[1]) + " |")
    print()
    print(HEAD + " C_n M^2 RMS error, 1-10/rev (-) | tip torsion RMS error (deg) |")
    print("|---" * 10 + "|")
    for name in ("hart2-bl", "hart2-mn", "hart2-mv"):
        for study, rotor, flight in _cases(name):
            for aero in MODELS:
                tr, cells = _row(study, rotor, flight, aero)
                v = study.validation
                cmp = hart2_comparison(tr, v.case, v.harmonics_compared)["comparisons"]
                cells += [f"{cmp['cn_m2']['rms_difference']:.4f}",
                          f"{cmp['tip_torsion_deg']['rms_difference']:.3f}"]  # fmt: skip
                print("| " + " | ".join(cells) + " |")
    print()
    study, _ = load_study("seed-forward-flight")
    flight = study.flights[1]
    rotor = load_rotor("bo105-baseline")
    settings = TrimSettings(harmonics=study.numerics.harmonics)
    print("| section model | lag states per blade | theta1c, theta1s (deg) | 4/rev vertical "
          "force (N) | lowest dampings: mode, Re (1/s) | trim time / quasi-steady |")  # fmt: skip
    print("|---" * 6 + "|")
    t_qs = None
    for label, aero in (("quasi-steady", AeroSettings()),
                        *((f"unsteady, {p} polynomials", AeroSettings(section=IndicialGreenberg(spanwise_terms=p)))
                          for p in (4, 8, 12)),
                        ("unsteady, one state per node",
                         AeroSettings(section=IndicialGreenberg(spanwise_terms=None)))):  # fmt: skip
        t = time.perf_counter()
        tr = trim(rotor, flight, study.target, aero=aero, settings=settings)
        t = time.perf_counter() - t
        t_qs = t if t_qs is None else t_qs
        c = {k: math.degrees(v) for k, v in tr.controls.items()}
        states = 0 if tr.model.lag is None else tr.model.lag.size
        print(f"| {label} | {states} | {c['theta1c']:.4f}, {c['theta1s']:.4f} | "
              f"{tr.hub.nbrev()['Fz']:.2f} | {_lowest(tr)} | {t / t_qs:.1f} |")


if __name__ == "__main__":
    main()
