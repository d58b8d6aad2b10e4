"""Global rotor properties against closed forms and published Bo105 values."""

import math

import pytest

from rotorlab.analyses.describe import describe_rotor

from .uniform_beams import uniform_beam


def _uniform(root):
    """Uniform blade, 10 kg/m, from a root at 0.5 m to R = 5 m, with a 2 kg tip mass."""
    return uniform_beam(40.0, length=4.5, hub=0.5, root=root, mass=10.0, ei_flap=1e5,
                        ei_lag=1e6, gj=1e4, torsional_inertia=0.05, chord=0.3, tip_mass=2.0)  # fmt: skip


def test_uniform_hingeless_blade_closed_form():
    # Closed forms for a uniform blade clamped at r0, with a tip mass, about the shaft axis:
    # m_b = m (R - r0) + M, I_beta = m (R^3 - r0^3) / 3 + M R^2, gamma = rho a c R^4 / I_beta.
    d = describe_rotor(_uniform("cantilever"))
    assert d.blade_mass_kg == pytest.approx(10 * 4.5 + 2.0, rel=1e-12)
    inertia = 10 * (5.0**3 - 0.5**3) / 3 + 2.0 * 25.0
    assert d.flap_inertia_kg_m2 == pytest.approx(inertia, rel=1e-12)
    assert d.lock_number == pytest.approx(1.225 * 6.0 * 0.3 * 5.0**4 / inertia, rel=1e-12)
    assert d.solidity == pytest.approx(3 * 0.3 / (math.pi * 5.0), rel=1e-12)


def test_articulated_blade_inertia_about_the_hinge():
    # I_beta = m (R - e)^3 / 3 + M (R - e)^2 for a hinge at e (Johnson, Helicopter Theory, 9-2).
    d = describe_rotor(_uniform("hinge"))
    assert d.flap_inertia_kg_m2 == pytest.approx(10 * 4.5**3 / 3 + 2.0 * 4.5**2, rel=1e-12)
    assert d.first_moment_kg_m == pytest.approx(10 * 4.5**2 / 2 + 2.0 * 4.5, rel=1e-12)
