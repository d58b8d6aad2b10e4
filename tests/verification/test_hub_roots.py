"""Hubs and roots: separate flap and lag hinges, lag dampers, pitch link, delta3.

Closed forms for the rigid articulated blade (Johnson, *Helicopter Theory*, 1980, ch. 9,
rigid flap and lag motion and pitch-flap coupling; Bramwell, *Helicopter Dynamics*, 1976,
ch. 3):

- flap about a hinge at ``e_f``, lag about a hinge at ``e_l``, uniform blade of mass
  ``m`` from the flap hinge to the tip: ``nu_beta^2 = 1 + e_f S_beta / I_beta``,
  ``nu_zeta^2 = e_l S_zeta / I_zeta`` with the first and second moments about each
  hinge of the mass outboard of it, i.e. ``nu_beta^2 = 1 + 3/2 e_f / (1 - e_f)`` and
  ``nu_zeta^2 = 3/2 e_l / (1 - e_l)`` (offsets over R); the blade between the hinges
  takes part in flap but not in lag;
- a viscous lag damper ``C``: ``I_zeta zeta'' + C zeta' + I_zeta omega_zeta^2 zeta = 0``,
  damping ratio ``zeta_d = C / (2 I_zeta omega_zeta)``, exact for a linear oscillator;
- pitch-flap coupling ``theta = -K_P beta``, ``K_P = tan(delta_3)``, in hover, uniform
  blade, no tip loss, zero inflow: ``beta'' + gamma/8 beta' + (nu_beta^2 + gamma/8 K_P)
  beta = 0`` (Johnson, ch. 9: positive pitch-flap coupling raises the flap natural
  frequency to ``nu_e^2 = nu_beta^2 + gamma/8 K_P``).
"""

import math

import numpy as np
import pytest
from scipy.integrate import quad, solve_ivp

from rotorlab.aero.inflow import ConstantInflow
from rotorlab.analyses.modes import rotating_modes
from rotorlab.analyses.stability import stability
from rotorlab.analyses.trim import TrimSettings, trim
from rotorlab.definition import loads_rotor
from rotorlab.definition.flight import FlightCondition, WindTunnelTrim
from rotorlab.structure.beam import StructureSettings
from tests.verification.uniform_beams import (
    LENGTH,
    MASS,
    classic_model,
    rigid_hinged_blade,
    uniform_beam,
    zero_state,
)

RIGID_SETTINGS = StructureSettings(n_flap=2, n_lag=2, n_torsion=1)
OMEGA = 2.0  # rad/s (the uniform beam of uniform_beams.py)


def _rigid_hinged(flap_offset, lag_offset, **options):
    """Uniform blade, stiff enough to be rigid, hinged at the flap offset (m)."""
    return uniform_beam(
        OMEGA, hub=flap_offset, root="hinge", ei_flap=1e14, ei_lag=1e14, gj=1e12,
        root_options={"lag_offset": lag_offset, **options},
    )  # fmt: skip


def _geometry():
    ef = 0.03 * LENGTH / 0.97  # flap hinge 3 % R
    radius = ef + LENGTH
    el = 0.08 * radius  # lag hinge 8 % R, outboard of the flap hinge
    return ef, el, radius


def _zeta(mode):
    return -mode.decay_rate_per_s / math.hypot(mode.decay_rate_per_s, mode.frequency_rad_s)


def test_separate_hinges_flap_and_lag_closed_forms():
    ef, el, radius = _geometry()
    res = rotating_modes(_rigid_hinged(ef, el), settings=RIGID_SETTINGS)
    flap = res.frequencies_per_rev("flap")[0]
    lag = res.frequencies_per_rev("lag")[0]
    e_f, e_l = ef / radius, el / radius
    assert flap == pytest.approx(math.sqrt(1 + 1.5 * e_f / (1 - e_f)), rel=1e-6)
    assert lag == pytest.approx(math.sqrt(1.5 * e_l / (1 - e_l)), rel=1e-6)
    # The two offsets are far enough apart that swapping them would fail both checks.
    assert abs(math.sqrt(1.5 * e_f / (1 - e_f)) - lag) > 0.1 * lag


def _lag_closed_form(el, radius, spring=0.0):
    """``I_zeta`` (kg m^2) and ``omega_zeta`` (rad/s) of the rigid lag mode."""
    length = radius - el
    inertia = MASS * length**3 / 3
    first = MASS * length**2 / 2
    return inertia, math.sqrt(OMEGA**2 * el * first / inertia + spring / inertia)


def test_lag_damper_damping_ratio_in_vacuum():
    ef, el, radius = _geometry()
    inertia, w_lag = _lag_closed_form(el, radius)
    damper = 0.1 * 2 * inertia * w_lag  # 10 % of critical
    res = rotating_modes(_rigid_hinged(ef, el, lag_damper=damper), settings=RIGID_SETTINGS)
    lag = next(m for m in res.modes if m.label == "lag")
    assert _zeta(lag) == pytest.approx(damper / (2 * inertia * w_lag), rel=1e-6)
    assert math.hypot(lag.decay_rate_per_s, lag.frequency_rad_s) == pytest.approx(w_lag, rel=1e-6)
    flap = next(m for m in res.modes if m.label == "flap")
    assert abs(flap.decay_rate_per_s) < 1e-9  # the lag damper does not damp flap


def test_elastomeric_damper_equals_spring_plus_viscous_at_the_reference_frequency():
    # K' + i K'' at omega_ref: a spring K' and a viscous C = K'' / omega_ref, exact at
    # omega_ref.  With omega_ref the lag frequency itself (K' included), the damping ratio
    # is K'' / (2 I_zeta omega_zeta^2): the loss factor of the total lag stiffness.
    ef, el, radius = _geometry()
    inertia, w0 = _lag_closed_form(el, radius)
    storage = 0.5 * inertia * w0**2  # raises nu_zeta^2 by half
    inertia, w_lag = _lag_closed_form(el, radius, spring=storage)
    loss = 0.2 * inertia * w_lag**2
    damper = {
        "storage_stiffness": storage,
        "loss_stiffness": loss,
        "reference_frequency_per_rev": w_lag / OMEGA,
    }
    table = "{ " + ", ".join(f"{k} = {v}" for k, v in damper.items()) + " }"
    res = rotating_modes(_rigid_hinged(ef, el, elastomeric_damper=table), settings=RIGID_SETTINGS)
    lag = next(m for m in res.modes if m.label == "lag")
    assert math.hypot(lag.decay_rate_per_s, lag.frequency_rad_s) == pytest.approx(w_lag, rel=1e-6)
    assert _zeta(lag) == pytest.approx(loss / (2 * inertia * w_lag**2), rel=1e-6)
    # The same blade with the viscous equivalent and a plain spring: identical roots.
    same = rotating_modes(
        _rigid_hinged(ef, el, lag_spring=storage, lag_damper=loss / w_lag), settings=RIGID_SETTINGS
    )
    lag2 = next(m for m in same.modes if m.label == "lag")
    assert lag2.decay_rate_per_s == pytest.approx(lag.decay_rate_per_s, rel=1e-9)
    assert lag2.frequency_rad_s == pytest.approx(lag.frequency_rad_s, rel=1e-9)


# Rigid articulated blade with Lock number 8 and classic blade-element aerodynamics (the
# blade of test_stability.py), now with the hinges and root options under test.
R, CHORD, A, OMEGA_AERO, GAMMA = 5.0, 0.1, 6.0, 40.0, 8.0
MASS_AERO = 1.225 * A * CHORD * R**4 / (GAMMA * R**3 / 3)  # kg/m


def _zero_state(root, mu=0.0):
    """Build the blade's undeflected periodic state (zero pitch, zero inflow).

    At zero lift and zero profile drag the aerodynamic lag damping and the aerodynamic
    flap-lag coupling vanish, so the lag root carries the damper alone; the flap root
    carries the classic aerodynamic damping gamma/8 (no tip loss, as the closed forms).
    """
    if "lag_spring" not in root:  # lag at about 0.5/rev, away from the flap mode
        root += f", lag_spring = {0.25 * OMEGA_AERO**2 * MASS_AERO * R**3 / 3}"
    blade = rigid_hinged_blade(R, OMEGA_AERO, MASS_AERO, CHORD, A, root=root,
                               name="rigid-articulated", stiffness=(1e9, 1e10, 1e6))  # fmt: skip
    return zero_state(classic_model(blade, ConstantInflow(0.0)), mu)


def test_lag_damper_damping_ratio_in_hover_stability():
    el = 0.06 * R
    length = R - el
    inertia = MASS_AERO * length**3 / 3
    spring = 0.1 * OMEGA_AERO**2 * inertia
    w_lag = math.sqrt(OMEGA_AERO**2 * el * MASS_AERO * length**2 / 2 / inertia + spring / inertia)
    damper = 0.15 * 2 * inertia * w_lag
    root = f"offset = 0.0, lag_offset = {el}, lag_spring = {spring}, lag_damper = {damper}"
    res = stability(_zero_state(root), "floquet")
    assert res.time_invariant
    lag = next(m for m in res.modes if m.label == "lag")
    assert lag.damping_ratio == pytest.approx(damper / (2 * inertia * w_lag), rel=1e-6)
    flap = next(m for m in res.modes if m.label == "flap")
    assert flap.real_part_per_rev == pytest.approx(-GAMMA / 16, rel=5e-3)  # aero damping only


def _flap_root(res):
    (flap,) = [m for m in res.modes if m.label == "flap"]
    return complex(flap.real_part_per_rev, flap.frequency_per_rev)


@pytest.mark.parametrize("delta3_deg", [30.0, -20.0])
def test_delta3_raises_the_hover_flap_frequency_as_johnson(delta3_deg):
    # Johnson, Helicopter Theory, ch. 9: nu_e^2 = nu_beta^2 + gamma/8 K_P,
    # K_P = tan(delta_3); here nu_beta = 1 (central hinge, no spring), so the roots are
    # -gamma/16 +- i sqrt(1 + gamma/8 K_P - (gamma/16)^2) per rev.  Negative delta3 lowers
    # the frequency.  The pitch's own inertia and propeller moment (0.05 kg m^2 of
    # 57 kg m^2) and the zero aerodynamic moment about the quarter chord add nothing at
    # the 0.5 % tolerance of test_stability.py's rigid-flap check.
    kp = math.tan(math.radians(delta3_deg))
    res = stability(_zero_state(f"offset = 0.0, delta3_deg = {delta3_deg}"), "floquet")
    eta = _flap_root(res)
    nu_e2 = 1 + GAMMA / 8 * kp
    assert eta.real == pytest.approx(-GAMMA / 16, rel=5e-3)
    assert eta.imag == pytest.approx(math.sqrt(nu_e2 - (GAMMA / 16) ** 2), rel=5e-3)
    # In vacuum delta3 leaves the flap frequency at 1/rev (no aerodynamic spring).
    vac = rotating_modes(_zero_state(f"offset = 0.0, delta3_deg = {delta3_deg}").model.beam)
    assert vac.frequencies_per_rev("flap")[0] == pytest.approx(1.0, rel=1e-3)


def _classic_flap_exponents_with_delta3(mu, kp):
    """Integrate the classic flap equation with reverse flow and pitch-flap coupling.

    Peters & Hohenemser (J. AHS 16(2), 1971) with ``theta = -K_P beta``:
    ``beta'' + C beta' + (K + K_P M_theta) beta = 0``, ``u = x + mu sin psi``,
    ``C = gamma/2 int x^2 |u|``, ``K = 1 + gamma/2 mu cos psi int x |u|``,
    ``M_theta = gamma/2 int x u |u|`` (x from 0 to 1), by scipy (rtol 1e-11).
    """

    def coeffs(psi):
        s = mu * math.sin(psi)
        pts = [-s] if 0 < -s < 1 else None
        c = quad(lambda x: x * x * abs(x + s), 0, 1, points=pts, epsabs=1e-13)[0]
        k = quad(lambda x: x * abs(x + s), 0, 1, points=pts, epsabs=1e-13)[0]
        m = quad(lambda x: x * (x + s) * abs(x + s), 0, 1, points=pts, epsabs=1e-13)[0]
        return GAMMA / 2 * c, 1 + GAMMA / 2 * (mu * math.cos(psi) * k + kp * m)

    def rhs(psi, y):
        c, k = coeffs(psi)
        return [y[1], -c * y[1] - k * y[0], y[3], -c * y[3] - k * y[2]]

    sol = solve_ivp(rhs, (0, 2 * math.pi), [1, 0, 0, 1], rtol=1e-11, atol=1e-13, method="DOP853")
    phi = sol.y[:, -1].reshape(2, 2, order="F")
    return np.log(np.linalg.eigvals(phi).astype(complex)) / (2 * math.pi)  # per rev


@pytest.mark.parametrize("mu", [0.2, 0.4])
def test_delta3_floquet_exponents_match_the_classic_equation(mu):
    delta3_deg = 30.0
    kp = math.tan(math.radians(delta3_deg))
    res = stability(_zero_state(f"offset = 0.0, delta3_deg = {delta3_deg}", mu), "floquet")
    assert not res.time_invariant
    (flap,) = [m for m in res.modes if m.label == "flap"]  # one complex pair
    ref = _classic_flap_exponents_with_delta3(mu, kp)
    # Exponent frequencies are known modulo 1/rev: take the reference's branch nearest
    # the hover frequency of the same equation.
    hover = math.sqrt(1 + GAMMA / 8 * kp - (GAMMA / 16) ** 2)
    branches = np.array([k + sg * ref[0].imag for k in range(-1, 3) for sg in (1, -1)])
    freq = branches[np.argmin(np.abs(branches - hover))]
    assert flap.frequency_per_rev == pytest.approx(freq, rel=2e-3)
    assert flap.real_part_per_rev == pytest.approx(ref[0].real, rel=1e-2)
    # Without the coupling the frequency would be lower by more than 0.2/rev.
    assert flap.frequency_per_rev - math.sqrt(1 - (GAMMA / 16) ** 2) > 0.2


BO105_HINGELESS = 'extends = "bo105-baseline"\nname = "pl"\n[rotor]\n'


def _with_pitch_link(stiffness):
    if stiffness is None:
        return loads_rotor(BO105_HINGELESS)
    return loads_rotor(
        BO105_HINGELESS + f'root = {{ kind = "cantilever", offset = 0.05, '
        f"pitch_link_stiffness = {stiffness} }}\n"
    )


def test_stiff_pitch_link_recovers_the_clamped_torsion_frequencies():
    # K_pl -> infinity is the clamped torsion of today's root.  The deviation falls as
    # 1 / K_pl (the root's torsional compliance GJ / (K_pl L) ~ 3e-6 at 1e9 N m/rad).
    rigid = rotating_modes(_with_pitch_link(None), n_modes=8).frequencies_per_rev()
    dev = {}
    for k in (1e9, 1e10):
        soft = rotating_modes(_with_pitch_link(k), n_modes=8).frequencies_per_rev()
        dev[k] = np.abs(soft / rigid - 1).max()
    assert dev[1e9] < 2e-6
    assert dev[1e10] < 2e-7
    assert dev[1e10] < 0.2 * dev[1e9]  # 1 / K_pl convergence, not a coincidence
    # A real control system (1e4 N m/rad) lowers the first torsion frequency markedly.
    soft = rotating_modes(_with_pitch_link(1e4), n_modes=8)
    assert (
        soft.frequencies_per_rev("torsion")[0]
        < 0.95 * rotating_modes(_with_pitch_link(None), n_modes=8).frequencies_per_rev("torsion")[0]
    )


@pytest.mark.parametrize(("mu", "method"), [(0.0, "floquet"), (0.2, "mbc")])
def test_stiff_pitch_link_recovers_the_rigid_root_stability(mu, method):
    # Hover (time-invariant: Floquet is one eigenproblem) and forward flight in multiblade
    # coordinates.  (Floquet's RK4 in forward flight would have to resolve the stiff
    # root-pitch mode, near 7000/rev at 1e10 N m/rad.)
    settings = StructureSettings(n_flap=3, n_lag=3, n_torsion=2)
    out = {}
    for k in (None, 1e10):
        tr = trim(
            _with_pitch_link(k),
            FlightCondition(advance_ratio=mu, shaft_tilt_deg=3.0 if mu else 0.0),
            WindTunnelTrim(thrust=20000.0),
            structure=settings,
            settings=TrimSettings(harmonics=4),
        )
        res = stability(tr, method)
        assert res.time_invariant == (mu == 0.0)
        out[k] = {(m.label, m.order, m.mbc): m for m in res.modes if m.frequency_per_rev < 6}
    assert set(out[None]) <= set(out[1e10])
    for key, m in out[None].items():
        other = out[1e10][key]
        mag = math.hypot(m.real_part_per_s, m.frequency_hz * 2 * math.pi)
        assert abs(other.real_part_per_s - m.real_part_per_s) < 1e-6 * mag, key
        assert other.frequency_per_rev == pytest.approx(m.frequency_per_rev, rel=1e-6), key
