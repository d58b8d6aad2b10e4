"""Axisymmetric vortex-ring theory of a hover wake: an independent check on the free wake.

A hover wake of ``N_b`` tip vortices of strength ``Gamma`` is replaced by coaxial
circular rings, one per blade passage (wake ages ``zeta + k 2 pi / N_b``), on a given
tip-vortex trajectory ``r(zeta), z(zeta)``.  A ring's axial speed is the sum of the other
rings' induced velocity, from the exact field of a circular filament (complete elliptic
integrals; Lamb, Hydrodynamics, sec. 161; Saffman, Vortex Dynamics, sec. 10.2), and its
own speed, Kelvin's ``Gamma / (4 pi a) (ln(8 a / r_c) - 1/4)`` for a uniform-vorticity
core of radius ``r_c`` (Saffman, sec. 10.2; valid for ``r_c << a``).  Nothing here shares
code with the free wake's straight-segment Biot-Savart kernel
(``rotorlab.aero.freewake.biot_savart``): the rings are a second, independent method, and
they ask whether a given trajectory (a measured one, or the free wake's) moves as its own
vorticity makes it move.

Sign convention: ``gamma > 0`` is a ring whose induced velocity at its centre is ``+z``
(up).  A hover rotor's tip vortex pushes the flow down through the disk, so its rings carry
``-Gamma``.  Velocities in m/s, lengths in m.
"""

from __future__ import annotations

import math

import numpy as np
from scipy.special import ellipe, ellipk


def ring_axial_velocity(a, z0, r, z, gamma):
    """Axial velocity ``u_z`` (m/s) at ``(r, z)`` of a circular vortex ring.

    Ring of radius ``a`` (m) in the plane ``z = z0``, circulation ``gamma`` (m^2/s,
    positive: ``u_z = gamma / (2 a)`` up at its centre).  With ``d = z - z0``,
    ``q = (r + a)^2 + d^2`` and ``m = 4 a r / q`` (elliptic parameter),

        u_z = gamma / (2 pi sqrt(q)) [K(m) + (a^2 - r^2 - d^2) / ((a - r)^2 + d^2) E(m)]

    (the Biot-Savart integral of the ring; Lamb, sec. 161).  Singular on the filament
    itself; broadcasts over all arguments.
    """
    a, z0, r, z, gamma = np.broadcast_arrays(*(np.asarray(v, float) for v in (a, z0, r, z, gamma)))
    d = z - z0
    q = (r + a) ** 2 + d * d
    m = 4 * a * r / q
    return gamma / (2 * np.pi * np.sqrt(q)) * (
        ellipk(m) + (a * a - r * r - d * d) / ((a - r) ** 2 + d * d) * ellipe(m)
    )


def kelvin_ring_speed(gamma: float, a: float, core_radius: float) -> float:
    """Self-induced axial speed (m/s, the sign of ``gamma``) of a thin ring.

    ``U = gamma / (4 pi a) (ln(8 a / r_c) - 1/4)``, Kelvin's speed of a ring of radius
    ``a`` with a uniform-vorticity core of radius ``r_c << a`` (Saffman, sec. 10.2).
    """
    if not 0 < core_radius < a:
        raise ValueError(f"core_radius = {core_radius}: must lie in (0, a = {a}) m")
    return gamma / (4 * math.pi * a) * (math.log(8 * a / core_radius) - 0.25)


def ring_stack_descent(trajectory, ages, n_blades: int, gamma: float, core_radius,
                       max_age: float):  # fmt: skip
    """Axial speed (m/s) of the tip vortex at wake ages ``ages`` in the ring model.

    ``trajectory(zeta) -> (r, z)`` (m) gives the tip vortex at wake age ``zeta`` (rad,
    vectorized).  At each age the ring there moves with the rings at ages
    ``zeta + k 2 pi / N_b`` (``k != 0``, ``0 <= age <= max_age``) and its own Kelvin
    speed with core radius ``core_radius`` (m, or a function of the age); every ring
    carries ``-gamma`` (a hover tip vortex of strength ``gamma > 0`` pushing the flow
    down).  Returns ``(total, others, own)``, arrays like ``ages``,
    negative down.
    """
    ages = np.atleast_1d(np.asarray(ages, float))
    step = 2 * np.pi / n_blades
    total, others, own = (np.empty(ages.shape) for _ in range(3))
    for i, zeta in enumerate(ages):
        k = np.arange(-math.floor(zeta / step + 1e-12), math.floor((max_age - zeta) / step) + 1)
        k = k[k != 0]
        ra, za = trajectory(zeta + k * step)
        r0, z0 = trajectory(np.array([zeta]))
        others[i] = float(np.sum(ring_axial_velocity(ra, za, r0[0], z0[0], -gamma)))
        rc = core_radius(zeta) if callable(core_radius) else core_radius
        own[i] = kelvin_ring_speed(-gamma, float(r0[0]), float(rc))
        total[i] = others[i] + own[i]
    return total, others, own
