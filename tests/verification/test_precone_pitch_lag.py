"""Precone-induced pitch-lag coupling of a torsionally flexible hingeless blade in hover.

Hodges & Ormiston (NASA TN D-8192, 1976): with torsion flexibility, the steady flap bending
of a preconed hingeless blade (the blade bent down from the precone line when the thrust is
below that at which the natural coning equals the precone) couples lag deflection into
pitch through the bending moments.  Tip-load statics give the sign: a lag deflection
``dv`` of a blade carrying the steady tip load ``F_z0`` (deflection ``w0 = F_z0 / k_flap``)
needs the in-plane load ``dF_y = k_lag dv``, and the torque about the root axis is
``dv F_z0 - w0 dF_y = dv F_z0 (1 - k_lag / k_flap)``: with the lag stiffness far above the
flap stiffness (the Bo105 blade: EI_lag / EI_flap = 25), a blade bent down (``F_z0 < 0``)
pitches nose up as it leads and nose down as it lags back, a blade bent up the other way.

First, without torsion: the rigid spring-hinged flap-lag blade in hover (Ormiston & Hodges,
"Linear flap-lag dynamics of hingeless helicopter rotor blades in hover", JAHS 17(2), 1972;
Johnson, Helicopter Theory, ch. 12), here at zero offset with precone, whose linearized
equations (time ``psi``, moments per ``I_b Omega^2``, ``beta`` flap from the precone line,
``zeta`` lead) in the model's ordering are

    beta'' + nu_b^2 beta + beta_p + 2 (beta_p + beta) zeta' = gamma int x F_z dx
    zeta'' + nu_z^2 zeta - 2 (beta_p + beta) beta' = gamma int x F_v dx
    u_T = x (1 + zeta' - beta_p beta),  u_P = lambda + x beta' + beta_p x zeta

(``F`` per ``rho a c (Omega R)^2``: lift ``(theta - phi) u^2 / 2`` normal and drag
``c_d0 / a u^2 / 2`` along the relative wind), linearized about their equilibrium.

The torsion checks: the static pitch-lag coupling of the linearized hover blade has the sign of
``-w_tip`` (``w_tip`` the steady tip flap deflection from the precone line) and so flips
between 0 and 2.5 deg of precone at low thrust; with the torsion made rigid the precone
leaves the lag damping unchanged, so that whatever the precone does to it goes through the
torsion (``/work/notes/lagcheck.md``: on the Y-71 Bo105 blade the torsion-coupling share
of the lag real part crosses zero near C_T/sigma = 0.06, where the natural coning equals
the 2.5 deg precone).
"""

import math

import numpy as np
import pytest
from scipy.optimize import fsolve

from rotorlab.aero.inflow import ConstantInflow
from rotorlab.analyses.stability import PeriodicState, periodic_matrices, stability
from rotorlab.analyses.trim import flight_condition, trim
from rotorlab.definition import load_rotor
from rotorlab.definition.flight import WindTunnelTrim
from rotorlab.operating_point import OperatingPoint

from .uniform_beams import classic_model, rigid_hinged_blade

CT_SIGMA = 0.02  # low thrust: the natural coning well below the 2.5 deg precone


def _rotor(precone_deg, torsion_scale=1.0):
    r = load_rotor("bo105-baseline")
    rot = r.rotor.model_copy(update={"precone_deg": precone_deg})
    blade = r.blade.model_copy(
        update={"torsional_stiffness": [g * torsion_scale for g in r.blade.torsional_stiffness]}
    )
    return r.model_copy(update={"rotor": rot, "blade": blade})


def _hover_trim(rotor):
    R, om = rotor.rotor.radius, rotor.rotor.rotor_speed
    sigma = rotor.rotor.number_of_blades * rotor.blade.chord[0] / (math.pi * R)
    thrust = CT_SIGMA * sigma * rotor.atmosphere.air_density * math.pi * R**2 * (om * R) ** 2
    return trim(rotor, flight_condition(0.0), WindTunnelTrim(thrust=thrust))


def _lag_real_part(tr):
    res = stability(tr, method="floquet")
    lag = [m for m in res.modes if m.label == "lag" and m.frequency_per_rev < 2.0]
    return max(lag, key=lambda m: m.real_part_per_s).real_part_per_s


def _tip_flap_and_pitch_lag(tr):
    """Steady tip flap from the precone line (m), static tip pitch per tip lead (rad/m)."""
    b, om = tr.model.beam, tr.model.omega
    sl = b.slices
    _, _, K = (a[0] for a in periodic_matrices(tr, np.array([0.0])))
    x = tr.hb.samples(om, np.array([0.0]))[0][0]
    w_tip = x[sl["flap"]] @ b.basis["w0"][:, -1]
    lag1 = sl["lag"].start
    tor = np.arange(b.n_dof)[sl["torsion"]]
    phi = -np.linalg.solve(K[np.ix_(tor, tor)], K[tor, lag1])  # torsion follows statically
    return w_tip, (phi @ b.basis["t0"][:, -1]) / b.basis["v0"][0, -1]


@pytest.mark.parametrize("precone_deg", [0.0, 2.5])
def test_pitch_lag_coupling_has_the_sign_of_the_flap_bending(precone_deg):
    w_tip, dphi_dv = _tip_flap_and_pitch_lag(_hover_trim(_rotor(precone_deg)))
    # 0 deg: bent up (+41 mm), lead -> nose down; 2.5 deg: bent down (-145 mm), lead -> nose up
    assert (w_tip > 0) == (precone_deg == 0.0)
    assert np.sign(dphi_dv) == -np.sign(w_tip)
    assert abs(math.degrees(dphi_dv)) > 0.05  # deg per m of tip lag: 0.18 and 1.18


def test_precone_acts_on_the_lag_damping_through_the_torsion():
    flexible = [_lag_real_part(_hover_trim(_rotor(pc))) for pc in (0.0, 2.5)]
    rigid = [_lag_real_part(_hover_trim(_rotor(pc, torsion_scale=100.0))) for pc in (0.0, 2.5)]
    # torsion rigid: -0.170 and -0.161 1/s; flexible: -0.166 and -0.090 1/s
    assert abs(rigid[1] - rigid[0]) < 0.03
    assert flexible[1] - flexible[0] > 0.04  # lag back, nose down at low thrust: less damping


# --- rigid flap-lag blade with precone against its characteristic equation -------------
RR, CHORD, A, OMEGA, RHO, GAMMA, CD0 = 5.0, 0.1, 6.0, 40.0, 1.225, 5.0, 0.01
MASS = RHO * A * CHORD * RR**4 / (GAMMA * RR**3 / 3)
IB = MASS * RR**3 / 3
NU_B, NU_Z, LAMBDA = 1.15, 0.7, 0.03  # soft inplane, the Ormiston-Hodges case


def _rigid_blade(precone_deg):
    kb, kz = (NU_B**2 - 1) * IB * OMEGA**2, NU_Z**2 * IB * OMEGA**2  # e = 0
    return rigid_hinged_blade(RR, OMEGA, MASS, CHORD, A, cd0=CD0, precone_deg=precone_deg,
                              air_density=RHO, name="rigid-flap-lag",
                              root=f"offset = 0.0, flap_spring = {kb}, lag_spring = {kz}")  # fmt: skip


def _closed_form_lag_root(theta, beta_p):
    x, wq = np.polynomial.legendre.leggauss(40)
    x, wq = 0.5 * (x + 1), 0.5 * wq

    def residual(s, sd, sdd):
        (b, z), (bd, zd), (bdd, zdd) = s, sd, sdd
        ut, up = x * (1 + zd - beta_p * b), LAMBDA + x * bd + beta_p * x * z
        phi, u2 = np.arctan2(up, ut), ut * ut + up * up
        fz = 0.5 * u2 * ((theta - phi) * np.cos(phi) - CD0 / A * np.sin(phi))
        fv = -0.5 * u2 * ((theta - phi) * np.sin(phi) + CD0 / A * np.cos(phi))
        return np.array([
            bdd + NU_B**2 * b + beta_p + 2 * (beta_p + b) * zd - GAMMA * np.sum(wq * x * fz),
            zdd + NU_Z**2 * z - 2 * (beta_p + b) * bd - GAMMA * np.sum(wq * x * fv),
        ])  # fmt: skip

    zero = np.zeros(2)
    s0 = fsolve(lambda s: residual(s, zero, zero), [0.02, -0.005], xtol=1e-14)
    h = 1e-7
    mats = []
    for k in range(3):
        J = np.zeros((2, 2))
        for j in range(2):
            plus, minus = (
                [s0.copy(), zero.copy(), zero.copy()],
                [s0.copy(), zero.copy(), zero.copy()],
            )
            plus[k][j] += h
            minus[k][j] -= h
            J[:, j] = (residual(*plus) - residual(*minus)) / (2 * h)
        mats.append(J)
    K, C, M = mats
    a = np.block([[np.zeros((2, 2)), np.eye(2)], [-np.linalg.solve(M, K), -np.linalg.solve(M, C)]])
    ev = [e for e in np.linalg.eigvals(a) if e.imag > 0]
    return min(ev, key=lambda e: abs(e.imag - NU_Z))  # the lag root, per rev


@pytest.mark.parametrize("precone", [0.0, 0.05])
@pytest.mark.parametrize("theta_deg", [0.0, 8.0, 12.0])
def test_rigid_flap_lag_with_precone_matches_its_characteristic_equation(precone, theta_deg):
    theta = math.radians(theta_deg)
    model = classic_model(_rigid_blade(math.degrees(precone)), ConstantInflow(LAMBDA))
    op = OperatingPoint(theta0=theta, theta1c=0.0, theta1s=0.0, lambda_i=0.0,
                        advance_ratio=0.0, shaft_tilt=0.0)  # fmt: skip
    hb = model.periodic_response(op, harmonics=1)
    res = stability(PeriodicState(model, op, hb, 0.0), "floquet")
    lag = next(m for m in res.modes if m.label == "lag")
    expected = _closed_form_lag_root(theta, precone)
    # lag real parts -0.0010 ... -0.0042 /rev: matched to 2e-5 /rev, frequency to 1e-4
    assert lag.real_part_per_rev == pytest.approx(expected.real, abs=2e-5)
    assert lag.frequency_per_rev == pytest.approx(expected.imag, abs=1e-4)
