"""The ring and helix models (``rotorlab.analyses.vortex_rings``) against closed forms.

Sources: the Biot-Savart field of a circular ring on its axis and far away (a dipole of
moment ``gamma pi a^2``; Batchelor, An Introduction to Fluid Dynamics, sec. 2.6 and 7.2),
the semi-infinite and finite solenoid (a vortex cylinder: on its axis
``u = gamma_s / 2 [cos a_1 - cos a_2]``, in its end plane ``gamma_s / 2`` inside and 0
outside, by superposing two halves of an infinite one), and Kelvin's ring speed; then
the relaxed free wake against the helices on its own trajectory.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from rotorlab.aero.freewake.wake import FreeWakeSettings, core_radii, sample_blade, solve_free_wake
from rotorlab.aero.inflow import UniformInflow
from rotorlab.analyses.trim import flight_condition, trim
from rotorlab.analyses.vortex_rings import (
    helix_speed,
    kelvin_ring_speed,
    ring_axial_velocity,
    ring_stack_descent,
    trailer_speed,
    wake_trajectory,
)
from rotorlab.definition import load_rotor
from rotorlab.definition.flight import WindTunnelTrim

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


def test_a_closed_flat_helix_moves_at_kelvins_speed():
    # One blade, one turn at constant radius and height: a ring, whose own speed with the
    # Moore-Saffman cut-off is Kelvin's for a uniform-vorticity core.
    def flat(age):
        age = np.asarray(age, float)
        return np.full(age.shape, A), np.zeros(age.shape)

    u = helix_speed(flat, np.pi, 1, G, 0.01, 2 * np.pi)
    assert u == pytest.approx(kelvin_ring_speed(-G, A, 0.01), rel=1e-3)


def test_helices_and_rings_agree_where_a_ring_stands_for_a_helix():
    # Far below the rotor each blade passage's ring carries the helices' vorticity: on a
    # rigid cylinder of 4 helices the two give the same speed 10 turns down (within
    # 0.3 %), but not near the top, where a ring of age 0 stands for a helix that starts
    # there (2 % apart at 17 deg of age).
    def cylinder(age):
        age = np.asarray(age, float)
        return np.full(age.shape, A), -0.1 * age

    top = 2 * np.pi * 30
    deep = 2 * np.pi * 10
    h = helix_speed(cylinder, deep, 4, G, 0.02, top)
    r, _, _ = ring_stack_descent(cylinder, [deep], 4, G, 0.02, top)
    assert h == pytest.approx(r[0], rel=3e-3)
    assert h < 0
    h0 = helix_speed(cylinder, 0.3, 4, G, 0.02, top)
    r0, _, _ = ring_stack_descent(cylinder, [0.3], 4, G, 0.02, top)
    assert abs(h0 - r0[0]) > 0.01 * abs(r0[0])


def test_the_relaxed_free_wake_moves_as_its_own_helices_say():
    """The hover free wake's tip vortex descends as the helices on its own trajectory.

    A fixed point of the relaxation is a wake that moves with the velocity its own
    vorticity induces.  Checked with a second integrator: the relaxed tip-vortex-only wake
    (25 kN, 10 deg steps, with the local induction) against :func:`helix_speed` on its
    trajectory and strength (0.5 deg segments, Moore-Saffman cut-off), 270-630 deg of
    age, where the blades' bound vortices (which the helices leave out) are far: within
    3 % (0.998-0.975; 0.99-1.02 at 5 deg steps).  Without the local induction the free
    wake is 4-6 % slow.
    """
    lin = trim(load_rotor("bo105-baseline"), flight_condition(0.0, 0.0),
               WindTunnelTrim(thrust=25000.0, roll_moment=10.0, pitch_moment=10.0),
               inflow=UniformInflow())  # fmt: skip
    om = lin.model.omega
    st = FreeWakeSettings(free_turns=4.0, near_wake=None, relaxation=0.3, local_induction=True)
    smp = sample_blade(lin, st.azimuths(4), st)
    sol = solve_free_wake(smp, st)
    assert sol.converged
    own, ages, speed = wake_trajectory(sol)
    g = float(np.mean(sol.gamma_tip))
    for deg in (270, 360, 450, 630):
        vz = speed(deg, om)
        a = math.radians(deg)
        rc = float(core_radii(st, smp.chord, om, np.array([a]))[0])
        assert vz == pytest.approx(helix_speed(own, a, 4, g, rc, ages[-1]), rel=0.03), deg


def test_a_sheet_of_zero_net_strength_cancels_its_tip_vortex_inside():
    # Trailers of -G/2 at 0.5 a and 0.7 a under a tip vortex of G at a, on one pitch: three
    # coaxial vortex cylinders whose strengths sum to zero.  Inside all three, mid-length,
    # each gives its own gamma_s times an end factor (cos of the half-angle to the ends:
    # 0.953, 0.976, 0.988 for a 12.6 m stack), so the sum is 3 % of the tip vortex's alone.
    def at(radius):
        return lambda age: (np.full(np.shape(age), radius), -0.1 * np.asarray(age))

    top = 2 * np.pi * 20
    mid = np.array([0.0, 0.0, -0.1 * top / 2])
    tip = trailer_speed(mid, [at(A)], [G], 4, 0.02, top)
    both = trailer_speed(mid, [at(A), at(0.5 * A), at(0.7 * A)], [G, -G / 2, -G / 2], 4, 0.02, top)
    ends = [(top * 0.05) / math.hypot(top * 0.05, a) for a in (A, 0.5 * A, 0.7 * A)]
    assert both / tip == pytest.approx((ends[0] - 0.5 * ends[1] - 0.5 * ends[2]) / ends[0], abs=2e-3)


def test_a_trailed_ring_gives_the_ring_centre_velocity():
    # One blade, one flat turn: at its centre -G / (2 a) (the helices' sense pushes down).
    def flat(age):
        return np.full(np.shape(age), A), np.zeros(np.shape(age))

    u = trailer_speed([0.0, 0.0, 0.0], [flat], [G], 1, 0.02, 2 * np.pi)
    assert u == pytest.approx(-G / (2 * A), rel=1e-4)
