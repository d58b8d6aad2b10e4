"""Higher-harmonic pitch (HHC) against the rigid flapping blade's closed form, and HB vs time.

Source: Johnson, *Helicopter Theory* (Princeton, 1980), ch. 5 and 9: the rigid articulated
blade (zero hinge offset, uniform inflow, linear lift, no tip loss) in hover flaps as

    beta'' + (gamma/2) I3 beta' + nu^2 beta = (gamma/2) [I3 theta + (b/R) I2 theta' - I2 lambda]

with ``' = d/dpsi``, ``I_k = int_{x_c}^1 x^k dx`` over the aerodynamic span (``x_c = 0``
gives the printed ``gamma/8``) and ``nu = 1``.  The ``theta'`` term is the three-quarter-
chord downwash of the pitch rate, ``alpha += b theta_dot / U_T`` (``b`` the semichord),
which the quasi-steady Greenberg section includes; without it the equation is the
classical one.  For ``theta = theta_n cos(n psi - phi_n)`` (HART II convention) the steady
n/rev flapping ``beta = Re[B e^{i n psi}]`` is

    B = (gamma/2) (I3 + i n (b/R) I2) theta_n e^{-i phi_n} / (nu^2 - n^2 + i n (gamma/2) I3).

The blade is the one of ``test_rigid_flapping`` (hinged, flap stiffness 1e11 N m^2: the
elastic flap modes lie far above 4/rev, so the tip flap over R is the rigid angle).
"""

import math

import numpy as np
import pytest

from rotorlab.analyses.stability import PeriodicState
from rotorlab.analyses.trim import TrimSettings, trim
from rotorlab.definition import load_rotor
from rotorlab.definition.flight import FlightCondition, WindTunnelTrim
from rotorlab.operating_point import OperatingPoint
from rotorlab.solvers.fourier import harmonics
from rotorlab.structure.beam import StructureSettings

from .test_rigid_flapping import CHORD, CUTOUT, MASS, A, R, rigid_model
from .uniform_beams import hb_and_shooting

# HART II: MN (minimum noise) and MV (minimum vibration) 3/rev inputs, and two others.
CASES = [(3, 0.8, 300.0), (3, 0.8, 180.0), (2, 1.0, 45.0), (4, 0.5, 120.0)]


def _rigid_model(pitch_rate_downwash):
    return rigid_model(pitch_rate_downwash=pitch_rate_downwash)


def _closed_form(n, amp, phase, gamma, pitch_rate_downwash):
    i2, i3 = ((1 - CUTOUT ** (k + 1)) / (k + 1) for k in (2, 3))
    rate = 1j * n * (CHORD / 2 / R) * i2 if pitch_rate_downwash else 0.0
    g = gamma / 2
    return g * (i3 + rate) * amp * np.exp(-1j * phase) / (1 - n * n + 1j * n * g * i3)


@pytest.mark.parametrize("pitch_rate_downwash", [False, True])
@pytest.mark.parametrize(("n", "amp_deg", "phase_deg"), CASES)
def test_hover_flap_response_to_hhc_matches_the_rigid_blade_closed_form(
    pitch_rate_downwash, n, amp_deg, phase_deg
):
    model = _rigid_model(pitch_rate_downwash)
    amp, phase = math.radians(amp_deg), math.radians(phase_deg)
    op = OperatingPoint(theta0=math.radians(8), higher_harmonic_pitch=((n, amp, phase),))
    hb = model.periodic_response(op, harmonics=n + 1, tol=1e-10)
    x, _, _ = hb.samples(model.omega)
    beta = model.beam.deflections(x, [model.beam.length])["flap"][:, 0] / R  # rigid: w_tip / R
    b = harmonics(beta, n)
    computed = b[2 * n - 1] - 1j * b[2 * n]  # beta_nc cos + beta_ns sin = Re[B e^{i n psi}]
    gamma = model.rho * A * CHORD * R**4 / (MASS * R**3 / 3)
    expected = _closed_form(n, amp, phase, gamma, pitch_rate_downwash)
    # Tolerance: the code keeps what the closed form linearizes (U_P / U_T ~ lambda = 0.01,
    # the coning's lag coupling, the stiff blade's bending), measured at <= 0.021 % in
    # amplitude and 0.01 deg in phase.  0.1 % and 0.05 deg hold that with margin and still
    # see the pitch-rate term (about 2 deg of phase at 3/rev) and a phase of the wrong sign.
    assert abs(computed) == pytest.approx(abs(expected), rel=1e-3)
    assert math.degrees(np.angle(computed / expected)) == pytest.approx(0.0, abs=0.05)


@pytest.mark.slow  # 35-45 s: the HHC physics is the closed-form test's; HB = TM is test_forward_flight's
def test_hhc_of_a_trim_agrees_with_time_marching_in_forward_flight():
    # Independent method (as test_forward_flight): the trimmed residual, HART II's MN 3/rev
    # input included, marched in time (RK4, 256 steps/rev) with the periodic state found by
    # shooting; the periodic solutions agree.
    flight = FlightCondition(
        advance_ratio=0.15,
        shaft_tilt_deg=2.0,
        higher_harmonic_pitch=[{"harmonic": 3, "amplitude_deg": 0.8, "phase_deg": 300.0}],
    )
    tr = trim(
        load_rotor("bo105-baseline"),
        flight,
        WindTunnelTrim(thrust=25000.0, roll_moment=10.0, pitch_moment=10.0),
        structure=StructureSettings(3, 3, 2),
        settings=TrimSettings(harmonics=6),
    )
    model, op = tr.model, tr.operating_point()
    assert op.higher_harmonic_pitch == flight.hhc
    # Stability (Floquet, MBC) linearizes about this same operating point, HHC included.
    assert PeriodicState.from_trim(tr).op.higher_harmonic_pitch == flight.hhc
    q_hb, q_sh, hb = hb_and_shooting(model, op)
    # Measured 3.7e-6 (the same with a 1e-12 Newton tolerance; 2.3e-6 with 512 steps/rev,
    # 3.2e-6 with 16 harmonics): the two discretizations, RK4 and the 12-harmonic
    # truncation of the forced 3/rev and its products (1.4e-8 without HHC).  1e-5 holds it.
    assert np.abs(q_hb - q_sh).max() / np.abs(q_hb).max() < 1e-5
    # The input is felt: the tip's 3/rev flap differs from that without it by over half of
    # it (HART II's 0.8 deg is large next to the soft-inplane hingeless rotor's own 3/rev).
    psi = 2 * np.pi * np.arange(64) / 64
    plain = model.periodic_response(op.replace(higher_harmonic_pitch=()), harmonics=12, tol=1e-9)
    tip = [
        harmonics(model.beam.deflections(r.samples(model.omega, psi)[0], [model.beam.length])[
            "flap"][:, 0], 3)[5:7]
        for r in (hb, plain)
    ]  # fmt: skip
    assert np.abs(tip[0] - tip[1]).max() > 0.5 * np.abs(tip[0]).max()
