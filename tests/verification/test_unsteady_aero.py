"""Attached-flow unsteady lift (``rotorlab.aero.unsteady``) against outside results.

Sources: Theodorsen, NACA Report 496 (1935): ``C(k)`` and the lift of a harmonically
pitching airfoil; Wagner's indicial function, here by the inverse transform of ``C(k)``
(Bisplinghoff, Ashley & Halfman, *Aeroelasticity*, sec. 5-7), with its published values
phi(0) = 1/2 and phi -> 1; R. T. Jones, NACA Report 681 (1940), the two-state fit.
The issue's acceptance: amplitude and phase within 2 % over k = 0.05-0.5; a phase "within
2 %" is read as 0.02 rad (1.15 deg), the phase error whose perpendicular part is 2 % of the
lift.  Jones's fit measures 1.7 % and 1.02 deg at worst here (k = 0.2 and 0.3).
"""

from __future__ import annotations

import itertools
import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from rotorlab.aero.unsteady import WagnerIndicial, pitch_plunge_lift, theodorsen

MODEL = WagnerIndicial()
K = [0.05, 0.1, 0.2, 0.3, 0.5]


def wagner_exact(s: float) -> float:
    """Wagner's function ``2/pi int Re C(k) sin(ks)/k dk``, the ``Re C -> 1/2`` tail closed."""
    from scipy.integrate import quad

    if s == 0:
        return 0.5

    def f(k):
        return (float(theodorsen(k).real) - 0.5) * math.sin(k * s) / k if k > 0 else 0.5 * s

    edges = np.concatenate([[0.0], np.logspace(-6, 3, 300)])
    total = sum(quad(f, lo, hi, limit=200)[0] for lo, hi in itertools.pairwise(edges))
    return 2 / math.pi * (total + math.pi / 4)


def _within_two_percent(approx, exact):
    assert abs(abs(approx) / abs(exact) - 1) < 0.02
    assert abs(np.angle(approx / exact)) < 0.02


def test_theodorsen_function_known_values():
    """C(0) = 1, C -> 1/2 at high k; |C(0.1)| = 0.8497, arg -11.70 deg (Bisplinghoff table 5-1)."""
    c = theodorsen(np.array([0.0, 0.1, 50.0]))
    assert c[0] == 1.0
    assert abs(c[1]) == pytest.approx(0.8497, abs=2e-4)
    assert math.degrees(np.angle(c[1])) == pytest.approx(-11.70, abs=0.02)
    assert c[2].real == pytest.approx(0.5, abs=2e-3)


def test_wagner_step_response_of_the_states():
    """The lag states started at rest under a unit downwash step give phi(s) w (Duhamel)."""
    u, b = 50.0, 0.2
    s_end = 60.0

    def rhs(t, y):
        return MODEL.state_rates(y, 1.0, u, b)

    sol = solve_ivp(rhs, (0.0, s_end * b / u), np.zeros(2), rtol=1e-10, atol=1e-12,
                    dense_output=True)  # fmt: skip
    s = np.linspace(0.0, s_end, 31)
    w_e = MODEL.effective_downwash(sol.sol(s * b / u), 1.0)
    assert np.allclose(w_e, MODEL.indicial(s), atol=1e-8)


@pytest.mark.parametrize("s", [0.0, 0.5, 1.0, 2.0, 5.0, 10.0, 20.0, 50.0])
def test_the_two_states_follow_wagners_function(s):
    """Jones's fit against the exact Wagner function within 0.01 (2 % of phi(0))."""
    exact = wagner_exact(s)
    assert MODEL.indicial(s) == pytest.approx(exact, abs=0.01)
    if s == 0:
        assert exact == 0.5
    if s == 50.0:
        assert 0.97 < exact < 1.0


@pytest.mark.parametrize("k", K)
def test_pitching_lift_by_the_states_matches_theodorsen(k):
    """Harmonic pitch about the quarter chord, integrated in time: lift vs Theodorsen.

    The states are marched over 60 cycles (the slow state's transient decays) and the
    last cycle's first harmonic is compared with Theodorsen's complex lift.
    """
    u, b, a_h, amp = 60.0, 0.15, -0.5, math.radians(1.0)
    omega = k * u / b
    period = 2 * math.pi / omega

    def alpha(t):
        return amp * np.cos(omega * t), -amp * omega * np.sin(omega * t)

    def w34(t):
        a, ad = alpha(t)
        return u * a + b * (0.5 - a_h) * ad

    def rhs(t, y):
        return MODEL.state_rates(y, w34(t), u, b)

    n_cycles = 60  # the slow state's time constant, 1/b_1 = 22 semichords, is < 2 cycles
    sol = solve_ivp(rhs, (0.0, n_cycles * period), np.zeros(2), rtol=1e-10, atol=1e-14,
                    dense_output=True)  # fmt: skip
    t = (n_cycles - 1) * period + np.linspace(0.0, period, 256, endpoint=False)
    a, ad = alpha(t)
    add = -(omega**2) * a
    w_e = MODEL.effective_downwash(sol.sol(t), w34(t))
    # L / (pi rho U^2 b): circulatory 2 w_e / U and Theodorsen's apparent mass
    lift = 2 * w_e / u + (b / u) * ad - (b / u) ** 2 * a_h * add
    first = 2 * np.mean(lift * np.exp(-1j * omega * t)) / amp
    exact = pitch_plunge_lift(k, a_h=a_h)
    _within_two_percent(first, exact)
    # the marched states agree with their own transfer function (no approximation between)
    assert abs(first - pitch_plunge_lift(k, a_h=a_h, model=MODEL)) / abs(exact) < 1e-4


@pytest.mark.parametrize("k", K)
def test_plunging_lift_matches_theodorsen(k):
    """Harmonic plunge (the lift-deficiency function alone in the circulatory part)."""
    exact = pitch_plunge_lift(k, pitch=0.0, plunge=1.0)
    _within_two_percent(pitch_plunge_lift(k, pitch=0.0, plunge=1.0, model=MODEL), exact)


def test_a_bad_fit_is_refused():
    with pytest.raises(ValueError, match="sum"):
        WagnerIndicial(A=(0.6, 0.5))
    with pytest.raises(ValueError, match="positive"):
        WagnerIndicial(A=(0.1, -0.1))


def test_the_docs_tables_are_the_scripts_output(capsys):
    """docs/aerodynamics.md quotes scripts/unsteady_aero_table.py line for line."""
    import runpy
    from pathlib import Path

    root = Path(__file__).resolve().parents[2]
    runpy.run_path(str(root / "scripts" / "unsteady_aero_table.py"), run_name="__main__")
    page = (root / "docs" / "aerodynamics.md").read_text(encoding="utf-8")
    for line in capsys.readouterr().out.splitlines():
        assert line in page, line
