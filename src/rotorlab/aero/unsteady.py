"""Attached-flow unsteady aerodynamics of a section: Wagner's indicial lift in state space.

Quasi-steady Greenberg theory (``greenberg.py``) sets the lift-deficiency function to
one.  The shed wake makes the circulatory lift lag the downwash: for a step in the
three-quarter-chord downwash ``w`` the circulatory lift grows as Wagner's function
``phi(s)`` of the distance travelled in semichords, ``s = int U dt / b`` (Wagner, ZAMM 5,
1925), ``phi(0) = 1/2``, ``phi(inf) = 1``.  With the two-exponential approximation

    phi(s) = 1 - A_1 exp(-b_1 s) - A_2 exp(-b_2 s)

(R. T. Jones, NACA Report 681, 1940: ``A = 0.165, 0.335``, ``b = 0.0455, 0.3``) Duhamel's
integral becomes two lag states per section (Leishman, *Principles of Helicopter
Aerodynamics*, 2nd ed., sec. 8.14; Leishman & Beddoes, J. AHS 34(3), 1989, use the same
form with compressible coefficients):

    dy_i/dt = (U / b) (w - b_i y_i),      i = 1, 2
    w_e = (1 - A_1 - A_2) w + A_1 b_1 y_1 + A_2 b_2 y_2

and the circulatory lift per unit span is ``L_c = 2 pi rho U b w_e`` (``a = 2 pi``), acting
at the quarter chord.  The non-circulatory (apparent-mass) lift and moment are
Theodorsen's, as in ``greenberg.py``.  In the frequency domain (``U`` constant, reduced
frequency ``k = omega b / U``) the states give ``w_e / w = 1 - sum A_i i k / (i k + b_i)``,
the approximation of Theodorsen's ``C(k)`` that these two states carry.

Symbols (SI): ``b`` semichord (m), ``U`` free stream (m/s), ``w`` normal velocity at
three-quarter chord (m/s, positive for a positive angle of attack), ``a_h`` elastic-axis
position in semichords behind mid chord (``-1/2``: quarter chord).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class WagnerIndicial:
    """Two-state indicial model of the circulatory lift (a section-model choice object).

    Attributes
    ----------
    A, b : tuple of float
        Amplitudes and exponents (per semichord travelled) of ``phi(s) = 1 - sum A_i
        exp(-b_i s)``; the default is R. T. Jones's approximation of Wagner's function.
    """

    A: tuple[float, float] = (0.165, 0.335)
    b: tuple[float, float] = (0.0455, 0.3)

    def __post_init__(self):
        if len(self.A) != len(self.b) or not all(a > 0 for a in self.A):
            raise ValueError(f"WagnerIndicial: A = {self.A!r} must be positive, one per b")
        if not all(e > 0 for e in self.b) or not sum(self.A) < 1:
            raise ValueError(
                f"WagnerIndicial: b = {self.b!r} must be positive and sum(A) = "
                f"{sum(self.A):g} below 1 (phi(0) = 1 - sum(A) > 0)"
            )

    def indicial(self, s):
        """Wagner's function ``phi(s)`` of this approximation (``s`` in semichords)."""
        s = np.asarray(s, dtype=float)
        return 1.0 - sum(a * np.exp(-e * s) for a, e in zip(self.A, self.b, strict=True))

    def lift_deficiency(self, k):
        """``w_e / w`` for harmonic downwash at reduced frequency ``k``: approximates ``C(k)``."""
        k = np.asarray(k, dtype=float)
        return 1.0 - sum(a * 1j * k / (1j * k + e) for a, e in zip(self.A, self.b, strict=True))

    def state_rates(self, y, w, u, semichord):
        """``dy/dt`` of the lag states ``y`` (m/s s, shape ``(n, ...)``), 1/s times m/s."""
        rate = u / semichord
        return np.stack([rate * (w - e * yi) for e, yi in zip(self.b, y, strict=True)])

    def effective_downwash(self, y, w):
        """``w_e = (1 - sum A) w + sum A_i b_i y_i`` (m/s): the downwash the lift sees."""
        a, e = self.A, self.b
        return (1.0 - sum(a)) * w + sum(ai * bi * yi for ai, bi, yi in zip(a, e, y, strict=True))


def theodorsen(k):
    """Theodorsen's lift-deficiency function ``C(k) = H1(k) / (H1(k) + i H0(k))``.

    Hankel functions of the second kind (Theodorsen, NACA Report 496, 1935); ``C(0) = 1``.
    """
    from scipy.special import hankel2

    k = np.asarray(k, dtype=float)
    with np.errstate(invalid="ignore"):
        h1, h0 = hankel2(1, k), hankel2(0, k)
        c = h1 / (h1 + 1j * h0)
    return np.where(k == 0, 1.0 + 0j, c)


def pitch_plunge_lift(k, a_h=-0.5, model: WagnerIndicial | None = None, pitch=1.0, plunge=0.0):
    """Lift of harmonic pitch ``alpha`` and plunge ``h/b`` per ``pi rho U^2 b`` (complex).

    ``alpha = pitch e^{i k s}``, ``h = b plunge e^{i k s}`` (down), about the axis ``a_h``:

        L / (pi rho U^2 b) = 2 C (alpha + i k h/b + i k (1/2 - a_h) alpha)
                             + (-k^2 h/b + i k alpha + k^2 a_h alpha)

    (Theodorsen, NACA Report 496, eq. for ``P``); ``C`` is Theodorsen's function, or the
    indicial model's ``w_e / w`` when ``model`` is given.
    """
    c = theodorsen(k) if model is None else model.lift_deficiency(k)
    circulatory = 2 * c * (pitch + 1j * k * plunge + 1j * k * (0.5 - a_h) * pitch)
    apparent_mass = -(k**2) * plunge + 1j * k * pitch + k**2 * a_h * pitch
    return circulatory + apparent_mass

