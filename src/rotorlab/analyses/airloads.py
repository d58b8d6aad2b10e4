"""Section airloads of a trimmed rotor over azimuth, in the measured quantities of tests.

Wind-tunnel rotors with pressure-instrumented blades (HART II, the UH-60A airloads
program) report the section normal force ``N'`` (normal to the chord, positive toward the
upper surface) and the pitching moment about the quarter chord, as the Mach-scaled
coefficients

    C_n M^2 = N' / (1/2 rho a^2 c),        C_m M^2 = M' / (1/2 rho a^2 c^2)

(``a`` the speed of sound, ``c`` the chord): dividing by the speed of sound instead of the
local velocity keeps the coefficient finite and proportional to the load (van der Wall et
al., "The HART II test", 29th European Rotorcraft Forum, 2003; Kufeld et al., NASA TM
106677, 1994, for the UH-60A).  The model's section loads are ``F_y`` (in plane, toward
the leading edge) and ``F_z`` (up, normal to the plane of rotation) at the section pitch
``Theta`` (``rotorlab.aero.greenberg``); the chord-normal force is

    N' = F_z cos(Theta) - F_y sin(Theta)

(the chord's upper-surface normal leans back by ``Theta`` from the vertical).  Loads are
interpolated linearly along the span between the aerodynamic quadrature nodes.
"""

from __future__ import annotations

import numpy as np


def section_airloads(trim, x: float, n_psi: int = 360) -> dict:
    """Return ``C_n M^2``, ``C_m M^2`` and ``N'`` of one blade at ``x = r / R`` over azimuth.

    Parameters
    ----------
    trim : TrimResult
        A converged trim (linear or free-wake inflow: its ``model.inflow`` is used).
    x : float
        Radial station ``r / R`` (-), inside the aerodynamic blade.
    n_psi : int
        Azimuths ``psi_k = 2 pi k / n_psi`` (the last one short of 360 deg).

    Returns
    -------
    dict
        ``psi_deg`` (n_psi,); ``normal_force_N_m`` ``N'`` (N/m); ``cn_m2`` and ``cm_m2``
        (-, module docstring); ``pitch_deg`` the section pitch ``Theta``; ``x``.

    Raises
    ------
    ValueError
        ``x`` outside the aerodynamic span (root cutout to the last lifting node).
    """
    model = trim.model
    order = model.station_order[model.aero_weight[model.station_order] > 0]
    xs = model.x[order]
    if not xs[0] <= x <= xs[-1]:
        raise ValueError(
            f"x = {x} is outside the aerodynamic span of rotor {model.rotor.name!r}: "
            f"allowed {xs[0]:.3f} to {xs[-1]:.3f} (r/R of the first and last airload node)"
        )
    psi, op, z, (fy, fz, m) = trim.blade_airloads(n_psi)
    theta = model.beam.total_pitch(z, model.pitch(psi, op))[0]
    theta = np.broadcast_to(theta, fz.shape)
    normal = fz * np.cos(theta) - fy * np.sin(theta)

    def at_x(field):
        f = np.asarray(field)[:, order]
        return np.array([np.interp(x, xs, row) for row in f])

    chord = float(np.interp(x, xs, model.chord[order]))
    q_sound = 0.5 * model.rho * model.sound_speed**2
    n_x = at_x(normal)
    return {
        "x": float(x),
        "psi_deg": np.degrees(psi),
        "normal_force_N_m": n_x,
        "cn_m2": n_x / (q_sound * chord),
        "cm_m2": at_x(m) / (q_sound * chord**2),
        "pitch_deg": np.degrees(at_x(theta)),
    }
