"""Where the Bo105 blade stalls at high thrust: the angle of attack over the disk.

For bo105-baseline at mu = 0.25 (shaft 4 deg forward, hub moments 10 N m, as the seed's
cases) trimmed to C_T / sigma = 0.08, 0.10 and 0.12 with the quasi-steady and the
unsteady (attached, indicial) and dynamic-stall section models, the angle the airfoil
tables are read at
(``RotorModel.section_angles``: effective, with the lag) against the airfoil's stall angle
at the local Mach number (the angle of its largest lift between 0 and 30 deg): the
largest margin past stall, where on the disk (azimuth, r / R) it sits, and the share of
the disk (area-weighted) past stall; with the separated flow in the blade (``"dynamic-
stall"``), also its separation state ``s = 1 - f`` (0 attached, 1 fully separated): the
largest, where, and the share of the disk more than half separated.  Sections slower
than 0.3 Omega R (dynamic pressure
below 9 % of the tip's: the inboard retreating side around reverse flow, where the angle
swings widely and carries little load) are left out of both.  Prints a Markdown table.

    python3 scripts/stall_map.py
"""

from __future__ import annotations

import math

import numpy as np

from rotorlab.analyses.trim import TrimSettings, solidity, trim
from rotorlab.definition import load_rotor
from rotorlab.definition.flight import FlightCondition, WindTunnelTrim
from rotorlab.errors import ConvergenceError
from rotorlab.model import RotorModel, aero_settings

N_PSI = 72


def stall_angle(model: RotorModel, mach, nodes):
    """Angle of the largest lift over 0-30 deg (rad) of each node's airfoil at ``mach``.

    ``mach``: (..., len(nodes)) at the model's nodes ``nodes``; each airfoil's lift on a
    601-angle grid at every Mach number at once.
    """
    alpha = np.radians(np.linspace(0.0, 30.0, 601))
    a = alpha.reshape(-1, *([1] * np.ndim(mach)))
    out = np.zeros(np.shape(mach))
    for mask, foil in model._airfoils:
        cl = np.real(foil.coefficients(a + 0.0 * mach, 0.0 * a + mach)[0])
        out = np.where(mask[nodes], alpha[np.argmax(cl, axis=0)], out)
    return out


def main() -> None:
    """Print the table."""
    rotor = load_rotor("bo105-baseline")
    flight = FlightCondition(advance_ratio=0.25, shaft_tilt_deg=4.0)
    probe = RotorModel(rotor)
    scale = probe.rho * math.pi * probe.radius**2 * probe.tip_speed**2 * solidity(probe)
    print("| C_T/sigma | aero | theta0 (deg) | largest alpha_E - alpha_stall (deg) | at psi (deg), "
          "r/R | disk area past stall | largest separation s = 1 - f, at psi (deg), r/R | "
          "disk area with s > 0.5 |")  # fmt: skip
    print("|---|---|---|---|---|---|---|---|")
    for ct_sigma in (0.08, 0.10, 0.12):
        for aero in ("quasi-steady", "unsteady", "dynamic-stall"):
            target = WindTunnelTrim(thrust=ct_sigma * scale, roll_moment=10.0, pitch_moment=10.0)
            try:
                tr = trim(rotor, flight, target, aero=aero_settings(aero),
                          settings=TrimSettings(harmonics=8))  # fmt: skip
            except ConvergenceError as exc:
                print(f"| {ct_sigma:.2f} | {aero} | no trim: {str(exc)[:80]} | | | | | |")
                continue
            m = tr.model
            psi = 2 * np.pi * np.arange(N_PSI) / N_PSI
            x, xd, xdd = tr.hb.samples(m.omega, psi)
            _, alpha_e, mach = m.section_angles(x, xd, xdd, psi, tr.operating_point())
            nodes = np.flatnonzero(m.aero_weight > 0)
            a, mach = alpha_e[:, nodes], mach[:, nodes]
            margin = np.degrees(a - stall_angle(m, mach, nodes))
            speed = mach * m.sound_speed / m.tip_speed
            loaded = (np.abs(np.degrees(a)) < 90) & (speed > 0.3)
            margin = np.where(loaded, margin, -np.inf)
            k = np.unravel_index(np.argmax(margin), margin.shape)
            w = m.aero_weight[nodes] * m.beam.r[nodes]  # area element r dr
            share = float(np.sum((margin > 0) * w) / (N_PSI * np.sum(w)))
            separated = ["", ""]
            if aero == "dynamic-stall":
                sep = m._nodal_lag(x)[m.aero.section.n_terms + 1][:, nodes]
                sep = np.where(loaded, sep, -np.inf)
                j = np.unravel_index(np.argmax(sep), sep.shape)
                separated = [f"{sep[j]:.2f}, {math.degrees(psi[j[0]]):.0f}, {m.x[nodes][j[1]]:.2f}",
                             f"{100 * float(np.sum((sep > 0.5) * w) / (N_PSI * np.sum(w))):.1f} %"]  # fmt: skip
            print(f"| {ct_sigma:.2f} | {aero} | {math.degrees(tr.controls['theta0']):.2f} | "
                  f"{margin[k]:+.2f} | {math.degrees(psi[k[0]]):.0f}, "
                  f"{m.x[nodes][k[1]]:.2f} | {100 * share:.1f} % | {separated[0]} | {separated[1]} |")


if __name__ == "__main__":
    main()
