"""Quasi-steady Greenberg strip aerodynamics.

Greenberg (NACA TN 1326, 1947) extends Theodorsen's theory to an airfoil in a pulsating
stream.  With the lift-deficiency function set to one (quasi-steady) and the elastic
axis at the quarter chord (``a_h = -1/2``), per unit span:

- circulatory lift from the airfoil coefficients at the angle of attack
  ``alpha = Theta - phi + b Theta_dot / U`` (``phi = atan2(U_P, U_T)`` the inflow angle,
  ``b`` the semichord; the pitch-rate term is the three-quarter-chord downwash), lift
  normal and drag parallel to the relative wind;
- non-circulatory (apparent-mass) lift
  ``L_nc = pi rho b^2 (-dU_P/dt + dU_T/dt Theta + U_T Theta_dot + b/2 Theta_ddot)``;
- moment about the elastic axis (nose-up)
  ``M = 1/2 rho U^2 c^2 c_m
  + pi rho b^2 (b/2 dU_P/dt - b/2 dU_T/dt Theta - b U_T Theta_dot - 3/8 b^2 Theta_ddot)``.

These are Greenberg's apparent-mass terms (his eqs. for ``P`` and ``M_alpha`` with
``C(k) = 1``; Theodorsen, NACA Report 496, 1935, for a steady stream)

    L_nc = pi rho b^2 (h_ddot + U alpha_dot + U_dot alpha - b a_h alpha_ddot)
    M_nc = pi rho b^2 (b a_h (h_ddot + U_dot alpha) - U b (1/2 - a_h) alpha_dot
                       - b^2 (1/8 + a_h^2) alpha_ddot)

(``h`` plunge positive down, ``alpha`` nose-up, ``M`` about the elastic axis) with
``a_h = -1/2``, ``U = U_T``, ``alpha = Theta`` and ``h_dot = -U_P`` (a section moving
down sees the air come up through it).  ``h_ddot + U_dot alpha`` is the rate of the
uniform part ``h_dot + U alpha`` of the normal velocity; its apparent-mass force acts at
the mid chord, ``b/2`` behind the elastic axis, hence the moment ``-b/2`` times it.

Velocities of the air relative to the section (m/s): ``U_T`` in the plane of rotation,
from the leading edge to the trailing edge; ``U_P`` normal to it, downward.  Loads:
``F_y`` in plane toward the leading edge (lead), ``F_z`` up.  The inflow angle is
computed by half-angle formulas (no ``arctan2``), so the loads are complex-safe for
complex-step linearization and finite in reverse flow.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class QuasiSteadyGreenberg:
    """The section model as a choice object.

    Attributes
    ----------
    noncirculatory : bool
        Include the apparent-mass lift and moment terms.
    pitch_rate_downwash : bool
        Include the three-quarter-chord downwash ``b Theta_dot`` of the pitch rate in the
        angle of attack.  Both off reduce the model to classic blade-element theory.
    """

    noncirculatory: bool = True
    pitch_rate_downwash: bool = True


def inflow_angle(ut, up, u):
    """``phi = atan2(up, ut)`` by half-angle formulas (complex-safe), rad."""
    forward = np.real(ut) >= 0
    den_f = np.where(forward, u + ut, 1.0)
    den_r = np.where(forward, 1.0, u - ut)
    sgn = np.where(np.real(up) >= 0, 1.0, -1.0)
    return np.where(forward, 2 * np.arctan(up / den_f), sgn * np.pi - 2 * np.arctan(up / den_r))


def section_loads(
    ut, up, ut_dot, up_dot, theta, theta_dot, theta_ddot, chord, rho, sound_speed, coefficients,
    lift_factor=1.0, model=QuasiSteadyGreenberg(), u_floor=1e-3, alpha_offset=None,
):  # fmt: skip
    """Section loads per unit span (N/m, N m/m).

    Parameters
    ----------
    ut, up : arrays
        Relative air velocity components ``U_T`` and ``U_P`` (m/s).
    ut_dot, up_dot : arrays
        Their time derivatives (m/s^2).
    theta, theta_dot, theta_ddot : arrays
        Section pitch ``Theta`` (rad), nose-up, and its rates.
    chord : array
        ``c`` (m).
    rho, sound_speed : float
        Air density (kg/m^3), speed of sound (m/s).
    coefficients : callable
        ``(alpha, mach) -> (c_l, c_d, c_m)``.
    lift_factor : array
        Tip-loss factor on the lift (1: none).
    u_floor : float
        Velocity (m/s) added in quadrature so that ``U`` never vanishes.
    alpha_offset : array, optional
        Added to the angle of attack of the circulatory loads (rad): the indicial lag of
        ``IndicialGreenberg`` (``rotorlab.aero.unsteady``).

    Returns
    -------
    (f_y, f_z, m) : arrays
        In-plane force toward the lead, upward force, nose-up moment about the elastic axis.
    """
    u = np.sqrt(ut * ut + up * up + u_floor * u_floor)
    b = 0.5 * chord
    phi = inflow_angle(ut, up, u)
    alpha = theta - phi + (b * theta_dot / u if model.pitch_rate_downwash else 0.0)
    if alpha_offset is not None:
        alpha = alpha + alpha_offset
    cl, cd, cm = coefficients(alpha, u / sound_speed)
    *_, f_y, f_z, m = _circulatory(u, ut, up, cl, cd, cm, chord, rho, lift_factor)
    if model.noncirculatory:
        d_fz, d_m = _apparent_mass(ut, up_dot, ut_dot, theta, theta_dot, theta_ddot, b, rho)
        f_z, m = f_z + lift_factor * d_fz, m + d_m
    return f_y, f_z, m


def _circulatory(u, ut, up, cl, cd, cm, chord, rho, lift_factor):
    """Dynamic pressure x chord ``q`` (N/m), lift, drag, ``F_y``, ``F_z`` (N/m), moment (N m/m).

    Lift normal and drag along the relative wind ``(U_T, U_P)``, resolved on the blade
    axes (``F_y`` toward the lead, ``F_z`` up).
    """
    q = 0.5 * rho * u * u * chord
    lift = q * cl * lift_factor
    drag = q * cd
    f_y = (-lift * up - drag * ut) / u
    f_z = (lift * ut - drag * up) / u
    return q, lift, drag, f_y, f_z, q * chord * cm


def _apparent_mass(ut, up_dot, ut_dot, theta, theta_dot, theta_ddot, b, rho):
    """Greenberg's noncirculatory normal force and moment (N/m, N m/m), ``k = pi rho b^2``."""
    k = np.pi * rho * b * b
    f_z = k * (-up_dot + ut_dot * theta + ut * theta_dot + 0.5 * b * theta_ddot)
    m = k * (0.5 * b * (up_dot - ut_dot * theta) - b * ut * theta_dot - 0.375 * b * b * theta_ddot)
    return f_z, m


def section_load_derivatives(
    ut, up, ut_dot, up_dot, theta, theta_dot, theta_ddot, chord, rho, sound_speed, coefficients,
    lift_factor=1.0, model=QuasiSteadyGreenberg(), u_floor=1e-3, alpha_offset=None, h=1e-30,
):  # fmt: skip
    """:func:`section_loads` at real inputs and their derivatives with respect to them.

    Same arguments as :func:`section_loads`, all real; with ``alpha_offset`` given it is
    an eighth input ``s_8``.  The chain rule through ``U``,
    the half-angle inflow angle, ``alpha`` and ``M`` is written out here; the airfoil
    coefficients' own derivatives in ``alpha`` and ``M`` are taken by complex step
    (step ``h``), so ``coefficients`` must be complex-safe.

    Returns
    -------
    loads : tuple of 3 arrays
        ``(f_y, f_z, m)`` as :func:`section_loads` returns them.
    slopes : tuple of 3 lists of 7 (8) arrays
        ``slopes[k][j] = d loads[k] / d s_j`` for ``s = (ut, up, ut_dot, up_dot, theta,
        theta_dot, theta_ddot[, alpha_offset])``.
    """
    shape = np.broadcast_shapes(*(np.shape(v) for v in (ut, up, ut_dot, up_dot, theta,
                                                          theta_dot, theta_ddot, chord)))  # fmt: skip
    zero = np.zeros(shape)
    u = np.sqrt(ut * ut + up * up + u_floor * u_floor)
    u_ut, u_up = ut / u, up / u
    b = 0.5 * chord
    phi = inflow_angle(ut, up, u)
    # phi = sigma 2 atan(up / (u + sigma ut)) (+ a constant in reverse flow)
    sigma = np.where(np.real(ut) >= 0, 1.0, -1.0)
    den = u + sigma * ut  # > 0: u > |ut|
    g = up / den
    fac = sigma * 2.0 / ((1.0 + g * g) * den * den)
    phi_ut = fac * (-up * (u_ut + sigma))
    phi_up = fac * (den - up * u_up)
    alpha = theta - phi
    a_ut, a_up, a_th, a_thd = -phi_ut, -phi_up, 1.0 + zero, zero
    if model.pitch_rate_downwash:
        alpha = alpha + b * theta_dot / u
        a_ut = a_ut - b * theta_dot * u_ut / (u * u)
        a_up = a_up - b * theta_dot * u_up / (u * u)
        a_thd = b / u + zero
    n_in = 7
    if alpha_offset is not None:
        alpha = alpha + alpha_offset
        n_in = 8
    mach = u / sound_speed
    c0, c_a, c_m = [], [], []
    for c_alpha, c_mach in zip(coefficients(alpha + 1j * h, mach), coefficients(alpha, mach + 1j * h),
                               strict=True):  # fmt: skip
        c0.append(np.real(c_alpha))
        c_a.append(np.imag(c_alpha) / h)
        c_m.append(np.imag(c_mach) / h)
    cl, cd, cm = c0
    # d/ds_j of u, alpha, ut, up (j = ut, up, ut_dot, up_dot, theta, theta_dot, theta_ddot)
    du = [u_ut, u_up, zero, zero, zero, zero, zero, zero]
    da = [a_ut, a_up, zero, zero, a_th, a_thd, zero, 1.0 + zero]
    dut = [1.0 + zero, zero, zero, zero, zero, zero, zero, zero]
    dup = [zero, 1.0 + zero, zero, zero, zero, zero, zero, zero]
    q, lift, drag, f_y, f_z, m = _circulatory(u, ut, up, cl, cd, cm, chord, rho, lift_factor)
    d_fy, d_fz, d_m = [], [], []
    for j in range(n_in):
        q_j = rho * u * du[j] * chord
        dcl = c_a[0] * da[j] + c_m[0] * du[j] / sound_speed
        dcd = c_a[1] * da[j] + c_m[1] * du[j] / sound_speed
        dcm = c_a[2] * da[j] + c_m[2] * du[j] / sound_speed
        lift_j = lift_factor * (q_j * cl + q * dcl)
        drag_j = q_j * cd + q * dcd
        d_fy.append((-lift_j * up - lift * dup[j] - drag_j * ut - drag * dut[j] - f_y * du[j]) / u)
        d_fz.append((lift_j * ut + lift * dut[j] - drag_j * up - drag * dup[j] - f_z * du[j]) / u)
        d_m.append(chord * (q_j * cm + q * dcm))
    if model.noncirculatory:
        nc_fz, nc_m = _apparent_mass(ut, up_dot, ut_dot, theta, theta_dot, theta_ddot, b, rho)
        f_z, m = f_z + lift_factor * nc_fz, m + nc_m
        k = np.pi * rho * b * b
        kz = lift_factor * k
        for j, d in enumerate(
            (theta_dot, 0.0, theta, -1.0, ut_dot, ut, 0.5 * b)
        ):  # d/ds_j of -up_dot + ut_dot theta + ut theta_dot + b/2 theta_ddot
            d_fz[j] = d_fz[j] + kz * d
        for j, d in enumerate(
            (-b * theta_dot, 0.0, -0.5 * b * theta, 0.5 * b, -0.5 * b * ut_dot, -b * ut,
             -0.375 * b * b)
        ):  # fmt: skip
            d_m[j] = d_m[j] + k * d
    return (f_y, f_z, m), (d_fy, d_fz, d_m)
