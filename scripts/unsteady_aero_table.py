"""The indicial lift against Theodorsen and Wagner (docs/aerodynamics.md).

Prints, as Markdown: the coefficients of ``rotorlab.aero.unsteady.WagnerIndicial()`` (the
three-term least-squares fit of Theodorsen's ``C(k)``, re-fitted here by ``fit_states``)
and of R. T. Jones's two-term fit; for harmonic pitch about the quarter chord and
harmonic plunge, each fit's lift against Theodorsen's exact lift, amplitude ratio and
phase difference at reduced frequencies 0.02-1, and the worst of each over a dense grid
of k in [0.05, 0.5]; and both indicial functions against Wagner's (inverse transform of
``C(k)``, ``tests/reference/wagner.py``).

    python3 scripts/unsteady_aero_table.py
"""

from __future__ import annotations

import math
import sys
from pathlib import Path

import numpy as np

from rotorlab.aero.unsteady import WagnerIndicial, fit_states, pitch_plunge_lift, theodorsen

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
from tests.reference.wagner import wagner_exact

FITS = (("three-term fit (default)", WagnerIndicial()), ("Jones", WagnerIndicial.jones()))
MOTIONS = (("pitch", 1.0, 0.0), ("plunge", 0.0, 1.0))


def _errors(model, k, pitch, plunge):
    exact = pitch_plunge_lift(k, pitch=pitch, plunge=plunge)
    ratio = pitch_plunge_lift(k, pitch=pitch, plunge=plunge, model=model) / exact
    return np.abs(ratio), np.degrees(np.angle(ratio))


def main() -> None:
    """Print the tables."""
    fit = fit_states()
    print("| fit | A | b |")
    print("|---|---|---|")
    for label, m in (("fit_states() now", fit), *FITS):
        print(f"| {label} | {', '.join(f'{a:.4f}' for a in m.A)} | "
              f"{', '.join(f'{e:.4f}' for e in m.b)} |")  # fmt: skip
    print()
    head = " | ".join(f"{lab} {mo}: amplitude ratio, phase (deg)" for lab, _ in FITS
                      for mo, *_ in MOTIONS)  # fmt: skip
    print(f"| k | abs C(k) | arg C(k) (deg) | {head} |")
    print("|---" * (3 + len(FITS) * len(MOTIONS)) + "|")
    for k in (0.02, 0.05, 0.1, 0.2, 0.3, 0.4, 0.5, 1.0):
        c = complex(theodorsen(k))
        row = [f"{k:g}", f"{abs(c):.4f}", f"{math.degrees(np.angle(c)):+.2f}"]
        for _, m in FITS:
            for _, pitch, plunge in MOTIONS:
                amp, ph = _errors(m, k, pitch, plunge)
                row.append(f"{float(amp):.4f}, {float(ph):+.2f}")
        print("| " + " | ".join(row) + " |")
    dense = np.linspace(0.05, 0.5, 901)
    worst = ["worst over k = 0.05-0.5", "", ""]
    for _, m in FITS:
        for _, pitch, plunge in MOTIONS:
            amp, ph = _errors(m, dense, pitch, plunge)
            worst.append(f"{np.abs(amp - 1).max() * 100:.2f} %, {np.abs(ph).max():.2f} deg "
                         f"(k = {dense[np.argmax(np.abs(ph))]:.2f})")  # fmt: skip
    print("| " + " | ".join(worst) + " |")
    print()
    print("| s (semichords) | Wagner (exact) | three-term fit | difference | Jones | difference |")
    print("|---|---|---|---|---|---|")
    for s in (0.0, 0.5, 1.0, 2.0, 5.0, 10.0, 20.0, 50.0):
        exact = wagner_exact(s)
        cells = [f"{s:g}", f"{exact:.4f}"]
        for _, m in FITS:
            approx = float(m.indicial(s))
            cells += [f"{approx:.4f}", f"{approx - exact:+.4f}"]
        print("| " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
