"""Trailing-edge separation of a section in unsteady flow: the Beddoes-Leishman separated flow.

Beside the attached-flow lag states of ``IndicialGreenberg`` (the effective angle
``alpha_E``), two states per section carry the separated flow of Leishman & Beddoes (J.
AHS 34(3), 1989), in the state-space form of Hansen, Gaunaa & Madsen (Risoe-R-1354(EN),
2004):

- a lag of the attached-flow lift for the leading-edge pressure response,
  ``dC_L^p/dt = (U / (b T_p)) (C_La (alpha_E - alpha_0) + pi b Theta_dot / U - C_L^p)``,
  whose angle ``alpha_F = C_L^p / C_La + alpha_0`` drives
- a lag of the trailing-edge separation point of the static polar,
  ``df/dt = (U / (b T_f)) (f_st(alpha_F) - f)`` (carried as the separation ``s = 1 - f``);

and the circulatory lift blends the attached and the fully separated lift,

    C_L = C_La (alpha_E - alpha_0) f + C_L,fs(alpha_E) (1 - f)

(plus the non-circulatory lift).  ``f_st`` is Kirchhoff's separation point reconstructed
from the static lift, ``C_L,st = C_La (alpha - alpha_0) ((1 + sqrt f) / 2)^2``, and
``C_L,fs = (C_L,st - C_La (alpha - alpha_0) f_st) / (1 - f_st)`` the fully separated
lift (``C_L,st / 2`` where ``f_st`` reaches 1).  A steady section (``f = f_st(alpha)``)
has the static polar's lift.  ``T_p`` and ``T_f`` are in semichords travelled; the
defaults are Leishman & Beddoes's for the NACA 0012 (1.7, 3.0), not fitted to any data
here.

Not modelled: the leading-edge vortex (its lift, drag and moment, whose shedding in the
original model is a switch, ``C_N' > C_N1``, that no linearization can follow), the
moment's and the drag's separation terms (both come from the static tables at
``alpha_E``, the drag tilted by ``alpha - alpha_E``).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class SeparatedFlow:
    """Time constants of the separated flow (a choice object).

    Attributes
    ----------
    pressure_lag : float
        ``T_p``, semichords: the leading-edge pressure's lag behind the attached lift.
    separation_lag : float
        ``T_f``, semichords: the boundary layer's (separation point's) lag.
    """

    pressure_lag: float = 1.7
    separation_lag: float = 3.0

    def __post_init__(self):
        for name in ("pressure_lag", "separation_lag"):
            value = getattr(self, name)
            if not (np.isfinite(value) and value > 0):
                raise ValueError(f"SeparatedFlow.{name} must be a positive number of "
                                 f"semichords, got {value!r}")  # fmt: skip


@dataclass(frozen=True)
class StaticSeparation:
    """Kirchhoff separation point and fully separated lift of a static polar.

    Attributes
    ----------
    alpha0 : float
        Zero-lift angle (rad).
    lift_slope : float
        ``C_La`` (1/rad), least squares through ``alpha0`` over the attached range.
    alpha : (k,) array
        The polar's angles (rad) where ``f`` and ``cl_fs`` are tabulated.
    separation : (k,) array
        ``f_st`` (-), 1 attached, 0 fully separated.
    separated_lift : (k,) array
        ``C_L,fs`` (-).
    """

    alpha0: float
    lift_slope: float
    alpha: np.ndarray
    separation: np.ndarray
    separated_lift: np.ndarray

    @classmethod
    def from_polar(cls, alpha, cl, attached=(-4.0, 8.0)):
        """Reconstruct from a static lift polar ``cl(alpha)`` (``alpha`` rad, increasing).

        ``attached``: the range (deg about ``alpha0``) of the lift-slope fit.
        """
        alpha = np.asarray(alpha, float)
        cl = np.asarray(cl, float)
        crossing = np.flatnonzero((cl[:-1] <= 0) & (cl[1:] > 0))
        if crossing.size == 0:
            raise ValueError("StaticSeparation: the polar's lift does not cross zero upward")
        i = crossing[np.argmin(np.abs(alpha[crossing]))]
        alpha0 = alpha[i] - cl[i] * (alpha[i + 1] - alpha[i]) / (cl[i + 1] - cl[i])
        d = alpha - alpha0
        lo, hi = np.radians(attached)
        fit = (d >= lo) & (d <= hi)
        slope = float(np.sum(cl[fit] * d[fit]) / np.sum(d[fit] ** 2))
        f, fs = kirchhoff_point(cl, slope * d)
        return cls(float(alpha0), slope, alpha, f, fs)

    def f(self, alpha):
        """``f_st(alpha)`` (linear interpolation in the polar)."""
        return np.interp(alpha, self.alpha, self.separation)

    def cl_fs(self, alpha):
        """``C_L,fs(alpha)`` (linear interpolation in the polar)."""
        return np.interp(alpha, self.alpha, self.separated_lift)

    def lift(self, alpha, f):
        """``C_La (alpha - alpha0) f + C_L,fs(alpha) (1 - f)`` (-)."""
        return self.lift_slope * (alpha - self.alpha0) * f + self.cl_fs(alpha) * (1.0 - f)


def separated_flow_rates(model: SeparatedFlow, slope, alpha0, f_static, pressure_lift,
                         separation, alpha_e, theta_dot, u, semichord):  # fmt: skip
    """``dC_L^p/dt`` and ``ds/dt`` (1/s) of the separated-flow states (module docstring).

    The separation ``s = 1 - f`` (0 attached, so a section at rest is attached);
    ``slope``, ``alpha0`` the lift line and ``f_static(alpha)`` the static separation point
    of the polar (:class:`StaticSeparation`, or the tables at the section's Mach number,
    :func:`lift_line` and :func:`kirchhoff_point`).  Complex-safe if ``f_static`` is.
    """
    target = slope * (alpha_e - alpha0) + np.pi * semichord * theta_dot / u
    alpha_f = pressure_lift / slope + alpha0
    rate = u / semichord
    return (rate / model.pressure_lag * (target - pressure_lift),
            rate / model.separation_lag * ((1.0 - f_static(alpha_f)) - separation))  # fmt: skip


_DELTA = np.radians(2.0)  # rad: the half step of the tables' lift slope


def lift_line(coefficients, mach, delta=_DELTA):
    """``(C_La, alpha_0)`` of an airfoil's tables at ``mach``, complex-safe.

    ``coefficients(alpha, mach) -> (c_l, c_d, c_m)``: the slope is the central difference
    over ``+-delta`` about zero angle and ``alpha_0 = -c_l(0) / slope``, both per Mach
    number, so compressibility moves them as the tables do.
    """
    zero = 0.0 * mach
    slope = (coefficients(zero + delta, mach)[0] - coefficients(zero - delta, mach)[0]) / (2 * delta)
    return slope, -coefficients(zero, mach)[0] / slope


def kirchhoff_point(cl, linear):
    """Kirchhoff's ``f_st`` and the separated lift ``C_L,fs`` of a static lift ``cl``, complex-safe.

    ``linear = C_La (alpha - alpha_0)``; ``f_st = (2 sqrt(cl / linear) - 1)^2`` clipped to
    [0, 1] (1 at the zero-lift angle), ``C_L,fs = (cl - linear f_st) / (1 - f_st)``, or
    ``cl / 2`` where ``f_st`` reaches 1.
    """
    one = 1.0 + 0.0 * linear
    small = np.abs(np.real(linear)) < 1e-9
    ratio = np.where(small, one, cl / np.where(small, 1.0, linear))
    g = 2.0 * np.sqrt(np.where(np.real(ratio) > 0, ratio, 0.0 * ratio)) - 1.0
    g = np.where(np.real(g) > 1.0, one, np.where(np.real(g) < 0.0, 0.0 * one, g))
    f = g * g
    attached = np.real(f) >= 0.999
    fs = np.where(attached, 0.5 * cl, (cl - linear * f) / (1.0 - np.where(attached, 0.0, f)))
    return f, fs


def dynamic_lift(cl, linear, separation):
    """``C_La (alpha - alpha_0) (1 - s) + C_L,fs s`` of the separation ``s = 1 - f`` (-)."""
    return linear * (1.0 - separation) + kirchhoff_point(cl, linear)[1] * separation
