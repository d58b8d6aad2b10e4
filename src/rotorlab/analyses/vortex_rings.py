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

from ..aero.freewake.biot_savart import induced_velocity

#: Moore & Saffman's cut-off ``delta / r_c = exp(1/4) / 2`` of a uniform-vorticity core.
_CUTOFF = math.exp(0.25) / 2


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


def helix_speed(traj, age: float, nb: int, gamma: float, core_radius: float, top: float) -> float:
    """Axial speed (m/s, negative down) of a hover tip vortex at ``age`` among ``nb`` helices.

    The helical counterpart of :func:`ring_stack_descent`, for where a ring stands badly
    for a helix (near the rotor, where the helices start).  Blade ``b``'s vortex of age
    ``zeta`` (rad, ``0 .. top``) lies at azimuth ``2 pi b / nb - zeta`` on
    ``traj(zeta) -> (r, z)`` (m), strength ``gamma`` (m^2/s) pushing the flow down.  The
    Biot-Savart integral in straight segments of 0.5 deg, refined to 0.002 deg within
    5 deg of the point on its own helix, with a singular kernel and the own filament cut
    off within ``delta = 0.642 r_c`` of the point: Moore & Saffman's cut-off, which gives
    a thin ring Kelvin's speed for a uniform-vorticity core of radius ``r_c`` (Saffman,
    sec. 11.2; ``ln(4 a / delta) = ln(8 a / r_c) - 1/4``).  Uses the free wake's
    segment kernel as a plain integrator.
    """
    coarse = _ages(top)
    near = math.radians(5.0)

    def points(b, zeta):
        return _helix(*traj(zeta), zeta, b, nb)

    r0, _ = traj(np.array([age]))
    p = points(0, np.array([age]))
    w = 0.0
    for b in range(nb):
        zeta = coarse
        if b == 0:
            fine = np.linspace(max(age - near, 0.0), age + near, 5001)
            zeta = np.unique(np.concatenate([coarse[np.abs(coarse - age) > near], fine]))
        h = points(b, zeta)
        a, e = h[:-1], h[1:]
        if b == 0:
            keep = np.abs(r0[0] * (0.5 * (zeta[:-1] + zeta[1:]) - age)) > _CUTOFF * core_radius
            a, e = a[keep], e[keep]
        v = induced_velocity(p, a, e, np.full(len(a), gamma), np.full(len(a), 1e-6))
        w += float(v[0, 2])
    # Segments run from the blade into the wake (age increasing, azimuth decreasing):
    # with gamma > 0 that sense pushes the flow down through the disk.
    return w


def trailer_speed(point, trailers, strengths, nb: int, core_radius: float, top: float) -> float:
    """Axial speed (m/s) induced at ``point`` (m, (3,)) by ``nb`` blades' trailed lines.

    ``trailers[e](zeta) -> (r, z)`` (m) is the line trailed from panel edge ``e`` of every
    blade, at azimuth ``2 pi b / nb - zeta`` like :func:`helix_speed`'s helices, strength
    ``strengths[e]`` (m^2/s, the change of bound circulation across the edge,
    ``Gamma_{e-1} - Gamma_e``, in the helices' sense: a tip vortex of ``Gamma`` is the line
    of ``-sum`` of the inboard ones); straight segments of 0.5 deg to ``top``, a
    Vatistas core of ``core_radius``.
    """
    zeta = _ages(top)
    lines = [(_helix(*traj(zeta), zeta, b, nb), g)
             for traj, g in zip(trailers, strengths, strict=True) for b in range(nb)]  # fmt: skip
    start = np.concatenate([h[:-1] for h, _ in lines])
    end = np.concatenate([h[1:] for h, _ in lines])
    g = np.concatenate([np.full(zeta.size - 1, float(s)) for _, s in lines])
    v = induced_velocity(np.asarray(point, float)[None, :], start, end, g,
                         np.full(g.size, core_radius))  # fmt: skip
    return float(v[0, 2])


def _ages(top: float) -> np.ndarray:
    """Wake ages (rad) every 0.5 deg from 0 to ``top``, both ends included."""
    return np.append(np.arange(0.0, top, math.radians(0.5)), top)


def _helix(r, z, zeta, b: int, nb: int) -> np.ndarray:
    """Points (m, (len(zeta), 3)) of blade ``b``'s filament of ages ``zeta`` on ``(r, z)``."""
    ang = 2 * np.pi * b / nb - zeta
    return np.stack([r * np.cos(ang), r * np.sin(ang), z], axis=1)


def wake_trajectory(solution):
    """Return the reference blade's tip vortex of a free wake, as the models here take it.

    ``solution``: a ``rotorlab.aero.freewake.wake.FreeWakeSolution``.  Returns
    ``(traj, ages, speed)``: ``traj(zeta) -> (r, z)`` (m) interpolating the free and far
    markers of azimuth 0 by wake age ``zeta`` (rad), their ages ``ages`` (rad), and
    ``speed(age_deg, omega)``, the markers' axial speed (m/s) at ``age_deg`` by central
    differences over one step.
    """
    P = np.concatenate([solution.geometry[0], solution.far[0]], axis=0)
    n = solution.psi.size
    d = 2 * np.pi / n
    ages = np.arange(P.shape[0]) * d
    r, z = np.hypot(P[:, 0], P[:, 1]), P[:, 2]

    def traj(age):
        return np.interp(age, ages, r), np.interp(age, ages, z)

    def speed(age_deg, omega):
        j = round(age_deg * n / 360)
        return (z[j + 1] - z[j - 1]) / (2 * d) * omega

    return traj, ages, speed
