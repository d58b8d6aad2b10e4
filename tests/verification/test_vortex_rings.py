"""The ring-vortex model (``rotorlab.analyses.vortex_rings``) against closed forms.

Sources: the Biot-Savart field of a circular ring on its axis and far away (a dipole of
moment ``gamma pi a^2``; Batchelor, An Introduction to Fluid Dynamics, sec. 2.6 and 7.2),
the semi-infinite and finite solenoid (a vortex cylinder: on its axis
``u = gamma_s / 2 [cos a_1 - cos a_2]``, in its end plane ``gamma_s / 2`` inside and 0
outside, by superposing two halves of an infinite one), and Kelvin's ring speed.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from rotorlab.analyses.vortex_rings import (
    kelvin_ring_speed,
    ring_axial_velocity,
    ring_stack_descent,
)

A, G = 2.0, 3.0  # ring radius (m), circulation (m^2/s)


def test_on_the_axis_the_ring_gives_the_closed_form():
    z = np.array([0.0, 0.5, 2.0, 7.0])
    u = ring_axial_velocity(A, 0.0, 0.0, z, G)
    assert np.allclose(u, G * A**2 / (2 * (A**2 + z**2) ** 1.5), rtol=1e-12)


def test_far_away_the_ring_is_a_dipole():
    # In the ring's plane at r >> a: u_z = -m / (4 pi r^3), m = gamma pi a^2.
    r = 400.0
    u = ring_axial_velocity(A, 0.0, r, 0.0, G)
    assert u == pytest.approx(-G * A**2 / (4 * r**3), rel=1e-4)
    # and on the dipole's axis u_z = m / (2 pi z^3)
    assert ring_axial_velocity(A, 0.0, 1e-9, r, G) == pytest.approx(G * A**2 / (2 * r**3), rel=1e-4)


def test_a_stack_of_rings_is_a_vortex_cylinder():
    # Rings at the midpoints of a cylinder of length L below z = 0, sheet strength
    # gamma_s = G / h: on the axis the finite-solenoid closed form, and in the end plane
    # gamma_s / 2 inside (uniform) and 0 outside.
    h, length = A / 100, 200 * A
    zc = -(np.arange(round(length / h)) + 0.5) * h
    gs = G / h
    for z in (0.0, -A, -5 * A):
        u = ring_axial_velocity(A, zc, 0.0, z, G).sum()
        exact = gs / 2 * ((z + length) / math.hypot(z + length, A) - z / math.hypot(z, A))
        assert u == pytest.approx(exact, rel=1e-5)
    inside = [ring_axial_velocity(A, zc, r, 0.0, G).sum() for r in (0.3 * A, 0.8 * A)]
    assert np.allclose(inside, gs / 2, rtol=3e-3)
    outside = ring_axial_velocity(A, zc, 1.5 * A, 0.0, G).sum()
    assert abs(outside) < 3e-3 * gs


def test_kelvin_speed_and_its_domain():
    assert kelvin_ring_speed(G, A, 0.01) == pytest.approx(G / (4 * math.pi * A) * (math.log(1600) - 0.25))
    with pytest.raises(ValueError, match="core_radius"):
        kelvin_ring_speed(G, A, 0.0)


def test_the_stack_descent_sums_the_other_rings_and_its_own_speed():
    # A rigid cylinder of rings every 90 deg of age, 0.1 m apart: the ring at 360 deg moves
    # with the rings of the other ages (3 younger, the rest older) plus its Kelvin speed.
    def traj(age):
        age = np.asarray(age, float)
        return np.full(age.shape, A), -0.1 * age / (np.pi / 2)

    tot, others, own = ring_stack_descent(traj, [2 * np.pi], 4, G, 0.02, 20 * np.pi)
    k = np.arange(-4, 37)
    k = k[k != 0]
    direct = ring_axial_velocity(A, -0.1 * (4 + k), A, -0.4, -G).sum()
    assert others[0] == pytest.approx(direct, rel=1e-12)
    assert own[0] == pytest.approx(kelvin_ring_speed(-G, A, 0.02))
    assert tot[0] == pytest.approx(others[0] + own[0])
    assert tot[0] < 0  # a hover tip vortex moves down
