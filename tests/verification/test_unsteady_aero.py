"""Attached-flow unsteady lift (``rotorlab.aero.unsteady``) against outside results.

Sources: Theodorsen, NACA Report 496 (1935): ``C(k)`` and the lift of an airfoil in
harmonic pitch and plunge (here in the form of Bisplinghoff, Ashley & Halfman,
*Aeroelasticity*, sec. 5-6, lift up), and its tabulated ``F = Re C``, ``G = Im C``;
Wagner's indicial function by the inverse transform of ``C(k)`` (``tests/reference/
wagner.py``), ``phi(0) = 1/2``, ``phi -> 1``; R. T. Jones, NACA Report 681 (1940).
The issue's acceptance: amplitude and phase within 2 % over k = 0.05-0.5; a phase
"within 2 %" is read as 0.02 rad (1.15 deg), the phase error whose perpendicular part is
2 % of the lift.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from rotorlab.aero.unsteady import WagnerIndicial, fit_states, pitch_plunge_lift, theodorsen
from tests.reference.wagner import wagner_exact

MODEL = WagnerIndicial()
K = [0.05, 0.1, 0.2, 0.3, 0.4, 0.5]
K_DENSE = np.linspace(0.05, 0.5, 901)


def _within_two_percent(approx, exact):
    assert np.all(np.abs(np.abs(approx) / np.abs(exact) - 1) < 0.02)
    assert np.all(np.abs(np.angle(approx / exact)) < 0.02)


@pytest.mark.parametrize(("k", "f", "g"), [(0.1, 0.8319, -0.1723), (0.2, 0.7276, -0.1886),
                                           (0.5, 0.5979, -0.1507), (1.0, 0.5394, -0.1003)])  # fmt: skip
def test_theodorsen_function_against_its_table(k, f, g):
    """F and G of Theodorsen's C(k) (Bisplinghoff, Ashley & Halfman, table 5-1)."""
    c = complex(theodorsen(k))
    assert c.real == pytest.approx(f, abs=2e-4) and c.imag == pytest.approx(g, abs=2e-4)


def test_theodorsen_function_limits():
    c = theodorsen(np.array([0.0, 50.0]))
    assert c[0] == 1.0 and c[1].real == pytest.approx(0.5, abs=2e-3)


def test_the_default_coefficients_are_the_fits():
    """WagnerIndicial() holds fit_states()'s three-term result (rounded to 4 digits)."""
    fit = fit_states()
    assert np.allclose(fit.A, MODEL.A, atol=1e-4) and np.allclose(fit.b, MODEL.b, atol=1e-4)
    assert sum(MODEL.A) == pytest.approx(0.5)


def test_wagner_step_response_of_the_states():
    """The lag states started at rest under a unit downwash step give phi(s) w (Duhamel)."""
    u, b = 50.0, 0.2
    s_end = 60.0
    sol = solve_ivp(lambda t, y: MODEL.state_rates(y, 1.0, u, b), (0.0, s_end * b / u),
                    np.zeros(len(MODEL.A)), rtol=1e-10, atol=1e-12, dense_output=True)  # fmt: skip
    s = np.linspace(0.0, s_end, 31)
    w_e = MODEL.effective_downwash(sol.sol(s * b / u), 1.0)
    assert np.allclose(w_e, MODEL.indicial(s), atol=1e-8)


@pytest.mark.parametrize("model", [MODEL, WagnerIndicial.jones()], ids=["fit", "jones"])
@pytest.mark.parametrize("s", [0.0, 0.5, 1.0, 2.0, 5.0, 10.0, 20.0, 50.0])
def test_the_states_follow_wagners_function(model, s):
    """Both fits against the exact Wagner function within 0.01 (2 % of phi(0))."""
    exact = wagner_exact(s)
    assert model.indicial(s) == pytest.approx(exact, abs=0.01)
    if s == 0:
        assert exact == 0.5
    if s == 50.0:
        assert 0.97 < exact < 1.0


@pytest.mark.parametrize("a_h", [-0.5, 0.0, 0.4])
def test_transfer_functions_within_two_percent_over_the_range(a_h):
    """Pitch about a_h, and plunge, on a dense grid of k in [0.05, 0.5]."""
    for pitch, plunge in ((1.0, 0.0), (0.0, 1.0)):
        exact = pitch_plunge_lift(K_DENSE, a_h=a_h, pitch=pitch, plunge=plunge)
        _within_two_percent(pitch_plunge_lift(K_DENSE, a_h=a_h, pitch=pitch, plunge=plunge,
                                              model=MODEL), exact)  # fmt: skip


def test_jones_fit_misses_the_phase_acceptance_near_k_04():
    """Documented (docs/aerodynamics.md): Jones's phase is 1.25-1.31 deg off at k ~ 0.38."""
    exact = pitch_plunge_lift(K_DENSE)
    err = np.abs(np.angle(pitch_plunge_lift(K_DENSE, model=WagnerIndicial.jones()) / exact))
    assert err.max() > 0.02 and abs(K_DENSE[np.argmax(err)] - 0.38) < 0.03


@pytest.mark.parametrize("a_h", [-0.5, 0.4])
@pytest.mark.parametrize("k", K)
@pytest.mark.parametrize(("pitch", "plunge"), [(1.0, 0.0), (0.0, 1.0), (1.0, 0.5)])
def test_lift_by_the_states_marched_in_time_matches_theodorsen(k, a_h, pitch, plunge):
    """Harmonic pitch and plunge, the states marched in time: lift vs Theodorsen.

    ``alpha = pitch cos(omega t)`` (rad), ``h = b plunge cos(omega t)`` (down), about
    ``a_h``; the three-quarter-chord downwash ``w = h_dot + U alpha + b (1/2 - a_h)
    alpha_dot`` drives the states, the lift is ``2 pi rho U b w_e + pi rho b^2 (h_ddot +
    U alpha_dot - b a_h alpha_ddot)``.  From rest over twelve time constants of the
    slowest state (1/b_1 = 46 semichords) and one cycle more, the last cycle's first
    harmonic against Theodorsen's complex lift.
    """
    u, b, amp = 60.0, 0.15, math.radians(1.0)
    omega = k * u / b
    period = 2 * math.pi / omega

    def motion(t):
        c, s = np.cos(omega * t), np.sin(omega * t)
        alpha = amp * pitch * np.array([c, -omega * s, -(omega**2) * c])  # value, rate, accel.
        h = amp * plunge * b * np.array([c, -omega * s, -(omega**2) * c])
        return alpha, h

    def w34(t):
        alpha, h = motion(t)
        return h[1] + u * alpha[0] + b * (0.5 - a_h) * alpha[1]

    n_cycles = math.ceil(12 / min(MODEL.b) * k / (2 * math.pi)) + 1
    sol = solve_ivp(lambda t, y: MODEL.state_rates(y, w34(t), u, b), (0.0, n_cycles * period),
                    np.zeros(len(MODEL.A)), rtol=1e-9, atol=1e-13, dense_output=True)  # fmt: skip
    t = (n_cycles - 1) * period + np.linspace(0.0, period, 256, endpoint=False)
    alpha, h = motion(t)
    w_e = MODEL.effective_downwash(sol.sol(t), w34(t))
    lift = 2 * w_e / u + (b / u**2) * (h[2] + u * alpha[1] - b * a_h * alpha[2])  # / pi rho U^2 b
    first = 2 * np.mean(lift * np.exp(-1j * omega * t)) / amp
    exact = pitch_plunge_lift(k, a_h=a_h, pitch=pitch, plunge=plunge)
    _within_two_percent(first, exact)
    # the marched states agree with their own transfer function
    model = pitch_plunge_lift(k, a_h=a_h, pitch=pitch, plunge=plunge, model=MODEL)
    assert abs(first - model) / abs(exact) < 1e-4


def test_a_bad_fit_is_refused():
    with pytest.raises(ValueError, match="sum"):
        WagnerIndicial(A=(0.6, 0.5), b=(0.1, 0.3))
    with pytest.raises(ValueError, match="positive"):
        WagnerIndicial(A=(0.1, -0.1), b=(0.1, 0.3))


def test_the_docs_tables_are_the_scripts_output(capsys):
    """docs/aerodynamics.md quotes scripts/unsteady_aero_table.py line for line."""
    import runpy
    from pathlib import Path

    root = Path(__file__).resolve().parents[2]
    runpy.run_path(str(root / "scripts" / "unsteady_aero_table.py"), run_name="__main__")
    page = (root / "docs" / "aerodynamics.md").read_text(encoding="utf-8")
    for line in capsys.readouterr().out.splitlines():
        assert line in page, line


@pytest.mark.parametrize("theta_deg", [0.0, 6.0])
@pytest.mark.parametrize("reverse", [False, True], ids=["forward", "reverse"])
def test_frozen_states_halve_an_angle_step_in_forward_and_reverse_flow(theta_deg, reverse):
    # Wagner's phi(0) = 1 - sum A = 1/2: a sudden change of the angle of attack, the lag
    # states not yet moved, reaches the lift half-way, whichever way the air passes the
    # section (reverse flow: U_T < 0, the quasi-steady angle near 180 deg); the lag acts on
    # the normal velocity, d w = U cos(alpha) d alpha, turned back into an angle with
    # cos(alpha), so the step response is 1 - sum A cos^2(alpha): 1/2 to second order in
    # the angle (it was 1 + sum A = 1.5 in reverse flow before the cos factor).
    from rotorlab.aero.greenberg import inflow_angle
    from rotorlab.aero.unsteady import IndicialGreenberg, normal_velocity, section_angle_offset

    model = IndicialGreenberg()
    u_t, u_p, b = (-60.0 if reverse else 150.0), 4.0, 0.135
    theta = np.radians(theta_deg)
    w0 = normal_velocity(u_t, u_p, theta, 0.0, b)
    lag = (w0, w0, w0)  # states settled at theta

    def effective(th):
        u = np.hypot(u_t, u_p)
        alpha = th - inflow_angle(u_t, u_p, np.sqrt(u * u + 1e-6))
        return alpha + section_angle_offset(model, lag, u_t, u_p, th, 0.0, b)

    h = 1e-6
    slope = (effective(theta + h) - effective(theta - h)) / (2 * h)
    alpha = effective(theta)
    assert slope == pytest.approx(1 - sum(model.indicial.A) * np.cos(alpha) ** 2, rel=1e-6)
    assert slope == pytest.approx(0.5, abs=0.02)
