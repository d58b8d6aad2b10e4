"""Wagner's indicial function by the inverse transform of Theodorsen's C(k).

``phi(s) = 2/pi int_0^inf Re C(k) sin(k s) / k dk`` (Bisplinghoff, Ashley & Halfman,
*Aeroelasticity*, 1955, sec. 5-7), the ``Re C -> 1/2`` tail integrated in closed form
(``pi/4``): a reference for the indicial lift model, independent of its fit.
"""

from __future__ import annotations

import itertools
import math

import numpy as np

from rotorlab.aero.unsteady import theodorsen


def wagner_exact(s: float) -> float:
    """Wagner's function at ``s`` semichords travelled (``phi(0) = 1/2``)."""
    from scipy.integrate import quad

    if s == 0:
        return 0.5

    def f(k):
        return (float(theodorsen(k).real) - 0.5) * math.sin(k * s) / k if k > 0 else 0.5 * s

    edges = np.concatenate([[0.0], np.logspace(-6, 3, 300)])
    total = sum(quad(f, lo, hi, limit=200)[0] for lo, hi in itertools.pairwise(edges))
    return 2 / math.pi * (total + math.pi / 4)
