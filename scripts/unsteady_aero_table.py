"""The two-state indicial lift against Theodorsen and Wagner (docs/aerodynamics.md).

Prints, as Markdown: for harmonic pitch about the quarter chord and harmonic plunge,
the lift of ``rotorlab.aero.unsteady.WagnerIndicial`` (R. T. Jones's fit) against
Theodorsen's exact lift, amplitude ratio and phase difference, at reduced frequencies
0.05-1; and its indicial function against Wagner's (inverse transform of ``C(k)``, the
reference of tests/verification/test_unsteady_aero.py).

    python3 scripts/unsteady_aero_table.py
"""

from __future__ import annotations

import math
import sys
from pathlib import Path

import numpy as np

from rotorlab.aero.unsteady import WagnerIndicial, pitch_plunge_lift, theodorsen

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
from tests.verification.test_unsteady_aero import wagner_exact


def main() -> None:
    """Print both tables."""
    model = WagnerIndicial()
    print("| k | abs C(k) | arg C(k) (deg) | pitch: amplitude ratio | pitch: phase (deg) "
          "| plunge: amplitude ratio | plunge: phase (deg) |")  # fmt: skip
    print("|---|---|---|---|---|---|---|")
    for k in (0.05, 0.1, 0.2, 0.3, 0.5, 1.0):
        c = complex(theodorsen(k))
        row = [f"{k:g}", f"{abs(c):.4f}", f"{math.degrees(np.angle(c)):+.2f}"]
        for pitch, plunge in ((1.0, 0.0), (0.0, 1.0)):
            exact = pitch_plunge_lift(k, pitch=pitch, plunge=plunge)
            approx = pitch_plunge_lift(k, pitch=pitch, plunge=plunge, model=model)
            row += [f"{abs(approx) / abs(exact):.4f}",
                    f"{math.degrees(np.angle(approx / exact)):+.2f}"]  # fmt: skip
        print("| " + " | ".join(row) + " |")
    print()
    print("| s (semichords) | Wagner (exact) | two states | difference |")
    print("|---|---|---|---|")
    for s in (0.0, 0.5, 1.0, 2.0, 5.0, 10.0, 20.0, 50.0):
        exact, approx = wagner_exact(s), float(model.indicial(s))
        print(f"| {s:g} | {exact:.4f} | {approx:.4f} | {approx - exact:+.4f} |")


if __name__ == "__main__":
    main()
