"""Hub loads in the fixed hub frame from blade root loads.

Blade ``m`` (of ``N_b``) is at azimuth ``psi_m = psi + 2 pi m / N_b`` (rotation
counter-clockwise seen from above, ``psi = 0`` over the tail).  Its root loads in the
rotating axes (radial ``e_r``, lead ``e_l``, up ``e_z``) are rotated to the hub frame (x
aft, y starboard, z up), moments taken about the hub centre, and the blades summed:

    F_hub(psi) = sum_m S_r e_r(psi_m) + S_l e_l(psi_m) + S_z e_z
    M_hub(psi) = sum_m M_r e_r + M_l e_l + M_z e_z + r_0 e_r x S

With identical blades in a periodic state only multiples of N_b/rev survive.

Harmonics the N/rev loads need (:func:`min_harmonics_for_nbrev`): summing the blades
keeps, of one blade's rotating-frame root loads, the ``N_b``/rev vertical shear and
torque (hub ``Fz``, ``Mz``) and the ``N_b - 1`` and ``N_b + 1``/rev in-plane shears and
bending moments (hub ``Fx, Fy, Mx, My``: the rotation by ``psi_m`` shifts a harmonic by
one).  The inertial root loads are linear in the blade accelerations, so the
``(N_b + 1)``/rev root load needs the blade response carried to ``N_b + 1`` harmonics;
products of lower harmonics (aerodynamic and centrifugal terms) reach these orders only
in part.  Hence ``harmonics >= N_b + 1``.  Checked on the 4-bladed BO105 at mu = 0.25
against 10 harmonics: 1 harmonic gives exactly 0 for every N/rev load, 2 give 0 for
``Fz`` and ``Mz`` and ``Mx`` 5 times too large, 3 give ``Fz`` 26 % high and ``Mz`` 40 %
low, 4 give ``Mx`` 14 % high, 5 agree within 0.5 %.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..definition.base import min_harmonics_for_nbrev
from ..solvers.fourier import harmonics

LOAD_NAMES = ("Fx", "Fy", "Fz", "Mx", "My", "Mz")
LOAD_UNITS = ("N", "N", "N", "N m", "N m", "N m")


def nbrev_unavailable(harmonics: int, n_blades: int) -> str | None:
    """Say why ``harmonics`` cannot give the ``n_blades``/rev hub loads (``None``: they can)."""
    need = min_harmonics_for_nbrev(n_blades)
    if harmonics >= need:
        return None
    return (
        f"{n_blades}/rev hub loads need at least {need} harmonics of the blade response "
        f"(blades + 1) on a {n_blades}-bladed rotor, got {harmonics}: fewer give them zero "
        "or wrong"
    )


def to_hub(root, psi, root_offset):
    """One blade's root loads ``(..., 6)`` at azimuths ``psi`` as hub-frame loads (..., 6)."""
    c, s = np.cos(psi), np.sin(psi)
    Sr, Sl, Sz, Mr, Ml, Mz = np.moveaxis(root, -1, 0)
    fx = Sr * c - Sl * s
    fy = Sr * s + Sl * c
    fz = Sz
    # r0 e_r x (Sr e_r + Sl e_l + Sz e_z) = r0 (Sl e_z - Sz e_l)
    ml = Ml - root_offset * Sz
    mz = Mz + root_offset * Sl
    mx = Mr * c - ml * s
    my = Mr * s + ml * c
    return np.stack([fx, fy, fz, mx, my, mz], axis=-1)


def mean_hub_loads(root_samples, psi, root_offset, n_blades):
    """Steady hub loads (..., 6): ``N_b`` times the azimuthal mean of one blade's hub-frame loads."""
    return n_blades * to_hub(root_samples, psi, root_offset).mean(axis=-2)


@dataclass(frozen=True)
class HubLoads:
    """Hub loads over one revolution and their N/rev content.

    Attributes
    ----------
    psi : (n,) array
        Azimuths of blade 1 (rad).
    loads : (n, 6) array
        ``Fx, Fy, Fz`` (N), ``Mx, My, Mz`` (N m) in the hub frame.
    n_blades : int
    unavailable : str or None
        Why the N/rev content is not carried (too few harmonics), or ``None``.
    """

    psi: np.ndarray
    loads: np.ndarray
    n_blades: int
    unavailable: str | None = None

    def harmonic(self, k: int):
        """Cosine and sine amplitudes ``(a_k, b_k)`` of each load at ``k``/rev, (2, 6)."""
        h = harmonics(self.loads, k, axis=0)
        return h[2 * k - 1], h[2 * k]

    def amplitude(self, k: int) -> np.ndarray:
        """Amplitude ``sqrt(a_k^2 + b_k^2)`` of each load at ``k``/rev (6,)."""
        a, b = self.harmonic(k)
        return np.hypot(a, b)

    def nbrev(self) -> dict:
        """Return the N/rev amplitudes: each load, and the in-plane / out-of-plane summaries.

        When the response's harmonics cannot carry them (``unavailable``) every value is
        NaN: a zero would pass for a small load and meet any limit.
        """
        amp = self.amplitude(self.n_blades)
        if self.unavailable is not None:
            amp = np.full_like(amp, np.nan)
        out = {name: float(v) for name, v in zip(LOAD_NAMES, amp, strict=True)}
        out["in_plane_force"] = float(np.hypot(amp[0], amp[1]))
        out["out_of_plane_force"] = float(amp[2])
        out["in_plane_moment"] = float(np.hypot(amp[3], amp[4]))
        out["torque"] = float(amp[5])
        return out


def hub_loads_from_root(root_coefficients, root_offset, n_blades, n_points=None) -> HubLoads:
    """Sum the blades on a fine grid from one blade's root-load Fourier coefficients.

    Parameters
    ----------
    root_coefficients : (2K+1, 6) array
        Fourier coefficients (``solvers.fourier`` order) of one blade's root loads.
    root_offset : float
        Radius of the root point (m).
    n_blades : int
    n_points : int, optional
        Azimuths of the fine grid (default: 8 per harmonic, at least 64).
    """
    K = (root_coefficients.shape[0] - 1) // 2
    n = n_points or max(64, 8 * (K + n_blades))
    psi = 2 * np.pi * np.arange(n) / n
    total = np.zeros((n, 6))
    for m in range(n_blades):
        pm = psi + 2 * np.pi * m / n_blades
        cols = [np.ones_like(pm)]
        for h in range(1, K + 1):
            cols += [np.cos(h * pm), np.sin(h * pm)]
        root = np.stack(cols, axis=-1) @ root_coefficients
        total += to_hub(root, pm, root_offset)
    return HubLoads(psi, total, n_blades)
