"""Energy balance of the trimmed rotor: shaft power = induced + profile + parasite power.

Source: the energy method of rotor performance (Johnson, *Helicopter Theory*, 1980,
ch. 5; Leishman, *Principles of Helicopter Aerodynamics*, 2nd ed., ch. 5): in
steady level flight the shaft power ``P = -M_z Omega`` (hub torque by force summation of
aerodynamic and inertial loads) is spent on the induced velocity, ``P_i = int F_z
lambda_i Omega R``, on the profile drag, ``P_0 = int D U`` with ``D U = -(F_y U_T + F_z
U_P)`` the section force's work against the relative wind (the lift does none), and on
the fuselage drag, ``P_p = D_f V = 1/2 rho V^3 f``.  Each part is computed here from the
section loads and velocities or the flat-plate area, never from the hub torque.  The
parts left out (the pitch-link work of the periodic controls, the apparent-mass forces'
share) are below 1 %: 2 % is the tolerance.

Before the free-stream sign was fixed (the shaft tilted forward put the free stream *up*
through the disk) the shaft power at mu = 0.25, f = 1 m^2 was 63 kW against
P_i + P_0 + P_p = 260 kW, and it fell as the drag area grew: both tests here failed.
"""

import math

import numpy as np
import pytest

from rotorlab.analyses.trim import TrimSettings, trim
from rotorlab.definition import load_rotor
from rotorlab.definition.flight import FlightCondition, PropulsiveTrim, WindTunnelTrim
from rotorlab.structure.beam import StructureSettings

STRUCTURE = StructureSettings(n_flap=4, n_lag=4, n_torsion=3)
SETTINGS = TrimSettings(harmonics=6)
WEIGHT = 25000.0


def power_parts(tr, n_psi=48):
    """``(P_shaft, P_i, P_0)`` in W from a trim, the last two from the section loads."""
    model = tr.model
    psi, op, z, (fy, fz, _) = tr.blade_airloads(n_psi)
    ut, up, _, _ = model.section_velocities(z, psi, op)
    lam_i, _ = model.induced_inflow(psi, op)
    w = model.aero_weight
    nb = model.n_blades
    p_induced = nb * np.mean(np.sum(fz * lam_i * model.tip_speed * w, axis=-1))
    p_profile = nb * np.mean(np.sum(-(fy * ut + fz * up) * w, axis=-1))
    p_shaft = -tr.hub_mean[5] * model.omega
    return p_shaft, p_induced, p_profile


def parasite_power(tr, flat_plate_area):
    """``1/2 rho V^3 f`` (W), ``V = mu Omega R / cos(alpha_s)``."""
    model = tr.model
    speed = tr.flight.advance_ratio * model.tip_speed / math.cos(tr.shaft_tilt)
    return 0.5 * model.rho * speed**3 * flat_plate_area


@pytest.fixture(scope="module")
def propulsive():
    rotor = load_rotor("bo105-baseline")
    out = {}
    for mu in (0.15, 0.25, 0.3):
        for f in (1.0, 2.0):
            out[mu, f] = trim(
                rotor,
                FlightCondition(advance_ratio=mu),
                PropulsiveTrim(weight=WEIGHT, flat_plate_area=f),
                structure=STRUCTURE,
                settings=SETTINGS,
            )
    return out


@pytest.mark.parametrize("mu", [0.15, 0.25, 0.3])
@pytest.mark.parametrize("f", [1.0, 2.0])
def test_propulsive_trim_shaft_power_is_induced_plus_profile_plus_parasite(propulsive, mu, f):
    tr = propulsive[mu, f]
    p_shaft, p_i, p_0 = power_parts(tr)
    p_p = parasite_power(tr, f)
    assert p_shaft == pytest.approx(p_i + p_0 + p_p, rel=0.02), (p_shaft, p_i, p_0, p_p)
    # and the rotor draws more than the fuselage drag and the ideal induced power alone
    assert p_shaft > p_p + p_i


def test_shaft_power_grows_with_drag_area(propulsive):
    for mu in (0.15, 0.25, 0.3):
        p1 = -propulsive[mu, 1.0].hub_mean[5]
        p2 = -propulsive[mu, 2.0].hub_mean[5]
        assert p2 > p1 > 0, mu


def test_forward_shaft_tilt_raises_the_power_at_fixed_thrust():
    """Forward shaft tilt raises the power at fixed thrust.

    Wind-tunnel trim, 25 kN, mu = 0.25: tilting the shaft forward makes the rotor
    propel the tunnel's model, so it takes more power (the disk's angle of attack does
    work ``T V sin(alpha_s)``; Johnson 1980, ch. 5).  The old sign gave the opposite.
    """
    rotor = load_rotor("bo105-baseline")
    target = WindTunnelTrim(thrust=WEIGHT, roll_moment=0.0, pitch_moment=0.0)
    power = {}
    parts = {}
    for tilt in (-4.0, 0.0, 4.0):
        tr = trim(rotor, FlightCondition(advance_ratio=0.25, shaft_tilt_deg=tilt), target,
                  structure=STRUCTURE, settings=SETTINGS)  # fmt: skip
        power[tilt] = -tr.hub_mean[5] * tr.model.omega
        a = tr.shaft_tilt
        speed = 0.25 * tr.model.tip_speed / math.cos(a)
        propulsive_force = tr.hub_mean[2] * math.sin(a) - tr.hub_mean[0] * math.cos(a)
        parts[tilt] = (*power_parts(tr), propulsive_force * speed)
    assert power[4.0] > power[0.0] > power[-4.0] > 0
    # The step is the propulsive work of the tilted thrust less the drag-power change:
    # per degree, about T V tan(1 deg) = 25 kN * 54.5 m/s * 0.0175 = 24 kW.
    step = (power[4.0] - power[-4.0]) / 8
    expected = WEIGHT * 0.25 * rotor.rotor.rotor_speed * rotor.rotor.radius * math.radians(1)
    assert step == pytest.approx(expected, rel=0.25)
    for tilt, (p_shaft, p_i, p_0, p_x) in parts.items():
        # the balance with the rotor's own propulsive power X V in place of the fuselage's
        assert p_shaft == pytest.approx(p_i + p_0 + p_x, rel=0.02), (tilt, p_shaft, p_i, p_0, p_x)


@pytest.mark.parametrize("mu", [0.1, 0.2, 0.3])
def test_rigid_blade_torque_is_inflow_and_h_force_work(mu):
    """The torque of a drag-free rotor is the work of the inflow and the H force.

    Energy identity of a rotor without profile drag (Johnson 1980, ch. 5):
    ``C_Q = lambda C_T - mu C_H`` (``H`` the hub force aft, ``alpha_s = 0``), because the
    lift does no work along the relative wind and the periodic flapping none over a
    revolution.  It needs the radial share of the tilted lift in the root shear: without it
    the H force, and this identity, were 15-20 % off.
    """
    from rotorlab.analyses.hubloads import mean_hub_loads
    from rotorlab.operating_point import OperatingPoint

    from .test_rigid_flapping import THETA0, THETA1C, THETA1S, rigid_model

    lam = 0.02
    model = rigid_model(lam)
    op = OperatingPoint(THETA0, THETA1C, THETA1S, advance_ratio=mu)
    hb = model.periodic_response(op, harmonics=4, tol=1e-9)
    psi = hb.basis.psi
    q, qd, qdd = hb.samples(model.omega)
    hub = mean_hub_loads(model.root_loads(q, qd, qdd, psi, op), psi, model.beam.root, 4)
    scale = model.rho * math.pi * model.radius**2 * model.tip_speed**2
    ct, ch, cq = hub[2] / scale, hub[0] / scale, -hub[5] / (scale * model.radius)
    assert cq == pytest.approx(lam * ct - mu * ch, rel=2e-3), (cq, ct, ch)
    assert abs(mu * ch) > 0.1 * abs(cq)  # the H-force work is a real share of the torque
