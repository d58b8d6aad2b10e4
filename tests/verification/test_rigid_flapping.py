"""Rigid articulated blade in forward flight against the classic closed forms.

Source: Johnson, *Helicopter Theory* (Princeton, 1980), chapter 5: flapping of an
articulated blade with zero hinge offset, uniform inflow, linear lift (no stall, no drag,
no unsteady terms), no tip loss.  The spanwise integrals are taken over the aerodynamic
span ``x_c <= x <= 1`` with ``I_k = int_{x_c}^1 x^k dx`` (``x_c = 0`` gives the textbook
forms, e.g. ``beta_0 = gamma [theta_0/8 (1 + mu^2) + theta_tw/10 (1 + 5 mu^2/6) +
mu theta_1s/6 - lambda/6]``); the cutout ``x_c = 0.3`` keeps the reverse-flow circle
(``x < mu``), which the closed forms treat as if the flow were forward, off the blade up
to mu = 0.3.  Derivation: docs/forward-flight.md.  Sign convention:
``beta = beta_0 + beta_1c cos psi + beta_1s sin psi`` with psi = 0 over the tail, so
``beta_1c > 0`` is the blade up over the tail (tip-path plane tilted back) and
``beta_1s > 0`` up on the advancing side (psi = 90 deg); ``theta`` likewise.

    beta_0  = gamma/2 [theta_0 (I3 + mu^2 I1/2) + theta_tw (I4 + mu^2 I2/2) + mu I2 theta_1s - lambda I2]
    beta_1s = theta_1c - mu beta_0 I2 / (I3 + mu^2 I1/4)
    beta_1c = -[theta_1s (I3 + 3 mu^2 I1/4) + 2 mu (I2 theta_0 + I3 theta_tw) - mu lambda I1] / (I3 - mu^2 I1/4)
    C_T / (sigma a) = 1/2 [theta_0 (I2 + mu^2 I0/2) + theta_tw (I3 + mu^2 I1/2) + mu I1 theta_1s - lambda I1]
"""

import math

import pytest

from rotorlab.aero.inflow import ConstantInflow, UniformInflow
from rotorlab.analyses.hubloads import mean_hub_loads
from rotorlab.model import RotorModel
from rotorlab.operating_point import OperatingPoint
from rotorlab.solvers.fourier import harmonics
from rotorlab.structure.beam import StructureSettings

from .uniform_beams import classic_model, rigid_hinged_blade

R, CHORD, A = 5.0, 0.1, 6.0
MASS = 1.225 * A * CHORD * R**4 / (8.0 * R**3 / 3)  # kg/m: Lock number 8
LAMBDA = 0.01  # small inflow angles: the closed forms linearize in U_P / U_T
CUTOUT = 0.3
THETA0, THETA_TW, THETA1C, THETA1S = (
    math.radians(10),
    math.radians(-8),
    math.radians(1),
    math.radians(-3),
)

RIGID = rigid_hinged_blade(
    R, 40.0, MASS, CHORD, A, root="offset = 0.0, lag_spring = 1.0e9", name="rigid-articulated",
    stiffness=(1e11, 1e12, 1e10), rotor_extra=f"root_cutout = {CUTOUT * R}",
    blade_extra=f"twist_deg = [0.0, {math.degrees(THETA_TW)}]",
)  # fmt: skip


def rigid_model(inflow=LAMBDA, pitch_rate_downwash=False):
    """Return the rigid blade's model (two flap, one lag, one torsion function) at constant inflow."""
    return classic_model(RIGID, ConstantInflow(inflow), StructureSettings(n_flap=2, n_lag=1, n_torsion=1),
                         pitch_rate_downwash)  # fmt: skip


def _closed_form(mu, gamma, lam=LAMBDA):
    i0, i1, i2, i3, i4 = ((1 - CUTOUT ** (k + 1)) / (k + 1) for k in range(5))
    b0 = (
        gamma
        / 2
        * (
            THETA0 * (i3 + mu**2 * i1 / 2)
            + THETA_TW * (i4 + mu**2 * i2 / 2)
            + mu * i2 * THETA1S
            - lam * i2
        )
    )
    b1s = THETA1C - mu * b0 * i2 / (i3 + mu**2 * i1 / 4)
    b1c = -(
        THETA1S * (i3 + 0.75 * mu**2 * i1) + 2 * mu * (i2 * THETA0 + i3 * THETA_TW) - mu * lam * i1
    ) / (i3 - mu**2 * i1 / 4)
    ct_sa = 0.5 * (
        THETA0 * (i2 + mu**2 * i0 / 2)
        + THETA_TW * (i3 + mu**2 * i1 / 2)
        + mu * i1 * THETA1S
        - lam * i1
    )
    return b0, b1c, b1s, ct_sa


def test_closed_forms_reduce_to_the_textbook_ones_without_cutout():
    # With x_c = 0 the general forms above are the printed ones (Johnson 1980, ch. 5).
    global CUTOUT
    saved, CUTOUT = CUTOUT, 0.0
    try:
        mu, gamma = 0.2, 8.0
        b0, b1c, b1s, ct_sa = _closed_form(mu, gamma)
    finally:
        CUTOUT = saved
    assert b0 == pytest.approx(
        gamma
        * (
            THETA0 / 8 * (1 + mu**2)
            + THETA_TW / 10 * (1 + 5 / 6 * mu**2)
            + mu * THETA1S / 6
            - LAMBDA / 6
        )
    )
    assert b1c + THETA1S == pytest.approx(
        -8
        / 3
        * mu
        * (THETA0 + 0.75 * THETA_TW - 0.75 * LAMBDA + 0.75 * mu * THETA1S)
        / (1 - mu**2 / 2)
    )
    assert b1s - THETA1C == pytest.approx(-4 / 3 * mu * b0 / (1 + mu**2 / 2))
    assert ct_sa == pytest.approx(
        0.5
        * (
            THETA0 / 3 * (1 + 1.5 * mu**2)
            + THETA_TW / 4 * (1 + mu**2)
            + mu * THETA1S / 2
            - LAMBDA / 2
        )
    )


@pytest.fixture(scope="module")
def model():
    return rigid_model()


@pytest.mark.parametrize("mu", [0.0, 0.1, 0.2, 0.3])
def test_flapping_and_thrust_match_closed_forms(model, mu):
    op = OperatingPoint(
        theta0=THETA0,
        theta1c=THETA1C,
        theta1s=THETA1S,
        lambda_i=0.0,
        advance_ratio=mu,
        shaft_tilt=0.0,
    )
    # The closed forms balance the mean and first harmonics with first-harmonic flapping:
    # the same truncation is harmonic balance with H = 1 (oversampled products).
    hb = model.periodic_response(op, harmonics=1, n_points=16, tol=1e-8)
    psi = hb.basis.psi
    x, xd, xdd = hb.samples(model.omega)
    beta = model.beam.deflections(x, [model.beam.length])["flap"][:, 0] / R  # rigid: w_tip / R
    b = harmonics(beta, 1)
    gamma = model.rho * A * CHORD * R**4 / (MASS * R**3 / 3)
    b0, b1c, b1s, ct_sa = _closed_form(mu, gamma)
    thrust = mean_hub_loads(model.root_loads(x, xd, xdd, psi, op), psi, 0.0, 4)[2]
    sigma = 4 * CHORD / (math.pi * R)
    ct = thrust / (model.rho * math.pi * R**2 * (model.omega * R) ** 2)
    assert b[0] == pytest.approx(b0, rel=0.01)
    assert ct / (sigma * A) == pytest.approx(ct_sa, rel=0.01)
    scale = abs(b0)  # first harmonics vanish in hover: compare them on the coning scale
    assert b[1] == pytest.approx(b1c, abs=0.01 * max(abs(b1c), scale))
    assert b[2] == pytest.approx(b1s, abs=0.01 * max(abs(b1s), scale))


@pytest.mark.parametrize("tilt_deg", [-5.0, 5.0])
def test_forward_shaft_tilt_adds_mu_tan_alpha_to_the_inflow(model, tilt_deg):
    """A forward shaft tilt adds ``mu tan(alpha_s)`` to the inflow.

    Johnson (1980), ch. 4: ``lambda = lambda_i + mu tan(alpha)``, the free stream down
    through a disk tilted forward.  The flapping and thrust of the rigid blade at a given
    ``lambda_i`` and shaft tilt match the closed forms with that total inflow (the old,
    opposite sign of the free-stream term misses ``beta_0`` and C_T by factors of 3.7 to 4).
    """
    mu, lambda_i = 0.2, 0.01
    tilt = math.radians(tilt_deg)
    uniform = RotorModel(model.rotor, structure=model.structure, aero=model.aero,
                         inflow=UniformInflow())  # fmt: skip
    op = OperatingPoint(THETA0, THETA1C, THETA1S, advance_ratio=mu, shaft_tilt=tilt,
                        lambda_i=lambda_i)  # fmt: skip
    hb = uniform.periodic_response(op, harmonics=1, n_points=16, tol=1e-8)
    psi = hb.basis.psi
    x, xd, xdd = hb.samples(uniform.omega)
    beta = uniform.beam.deflections(x, [uniform.beam.length])["flap"][:, 0] / R
    b = harmonics(beta, 1)
    gamma = uniform.rho * A * CHORD * R**4 / (MASS * R**3 / 3)
    b0, b1c, _, ct_sa = _closed_form(mu, gamma, lam=lambda_i + mu * math.tan(tilt))
    thrust = mean_hub_loads(uniform.root_loads(x, xd, xdd, psi, op), psi, 0.0, 4)[2]
    sigma = 4 * CHORD / (math.pi * R)
    ct = thrust / (uniform.rho * math.pi * R**2 * (uniform.omega * R) ** 2)
    assert b[0] == pytest.approx(b0, rel=0.01)
    assert ct / (sigma * A) == pytest.approx(ct_sa, rel=0.01)
    assert b[1] == pytest.approx(b1c, abs=0.01 * abs(b1c))
