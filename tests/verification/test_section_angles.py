"""``RotorModel.section_angles``: the angle of attack of blade-element theory.

Source: a rigid, undeflected blade in hover with a uniform inflow ratio ``lambda`` has
``alpha(x) = theta_0 - atan(lambda / x)`` at ``x = r / R`` (Johnson, *Helicopter Theory*,
sec. 2-3), and a steady flow has no indicial lag (Wagner's ``phi(inf) = 1``).
"""

import numpy as np
import pytest

from rotorlab.aero.dynamic_stall import SeparatedFlow
from rotorlab.aero.inflow import ConstantInflow
from rotorlab.aero.unsteady import IndicialGreenberg
from rotorlab.model import AeroSettings, RotorModel
from rotorlab.operating_point import OperatingPoint
from rotorlab.structure.beam import StructureSettings

from .uniform_beams import rigid_hinged_blade


@pytest.mark.parametrize("section", [None, IndicialGreenberg(pitch_rate_downwash=False),
                                     IndicialGreenberg(pitch_rate_downwash=False,
                                                       separated=SeparatedFlow())],
                         ids=["quasi-steady", "unsteady", "dynamic-stall"])  # fmt: skip
def test_hover_angle_of_attack_is_blade_element_theory(section):
    rotor = rigid_hinged_blade(5.0, 40.0, 10.0, 0.3, 6.0, root="offset = 0.0")
    aero = AeroSettings(tip_loss=None) if section is None else AeroSettings(section=section,
                                                                           tip_loss=None)  # fmt: skip
    model = RotorModel(rotor, structure=StructureSettings(n_flap=0, n_lag=0, n_torsion=0),
                       aero=aero, inflow=ConstantInflow(0.05))  # fmt: skip
    op = OperatingPoint(theta0=np.radians(8.0), lambda_i=0.0)
    psi = np.array([0.0, 2.0])
    x = np.zeros((psi.size, model.n_states))
    if section is not None:  # the lag states at their steady value, the normal velocity
        from rotorlab.aero.unsteady import normal_velocity

        ut, up = model.omega * model.beam.r, 0.05 * model.tip_speed
        w = normal_velocity(ut, up, np.radians(8.0), 0.0, 0.5 * model.chord)
        n = model.beam.n_dof
        P = model.lag.per_term
        for i in range(section.n_terms):
            x[:, n + i * P : n + (i + 1) * P] = model.lag.psi @ w
    alpha, alpha_e, mach = model.section_angles(x, 0 * x, 0 * x, psi, op)
    nodes = model.aero_weight > 0
    xr = model.x[nodes]
    expected = np.radians(8.0) - np.arctan(0.05 / xr)
    np.testing.assert_allclose(alpha[:, nodes], np.broadcast_to(expected, (2, xr.size)), atol=1e-9)
    # steady: the effective angle is the quasi-steady one (per-node projection is exact
    # only per node; the default polynomials carry the steady w to 1e-5 rad)
    np.testing.assert_allclose(alpha_e[:, nodes], alpha[:, nodes], atol=0 if section is None else 1e-4)
    speed = np.broadcast_to(model.tip_speed * np.hypot(xr, 0.05), (2, xr.size))
    np.testing.assert_allclose(mach[:, nodes] * model.sound_speed, speed, rtol=1e-6)
