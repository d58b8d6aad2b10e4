"""Tips loaded against the rotor in HART II's trims, and the tip vortex they roll up into.

For docs/freewake.md ("The tip vortex's strength").  The HART II cases (``rotorlab study
hart2-bl`` etc.: the test's thrust and hub moments at the case's shaft angle, the
studies' numerics) trimmed with the free wake; on the converged trim's blade, by release
azimuth, the panels' bound circulation over the outboard half: the peak of the rotor's
lifting sign (what the tip vortex carries, ``tip_vortex_panel``) and the most negative
panel.  Printed are the azimuths where the negative one is at least half the peak in
magnitude, and those where it outweighs the peak: there a tip vortex given the largest
``|Gamma|`` would take the negative circulation instead, and where the two are close in
magnitude a small change of the trim flips it from one sign to the other.

    python3 scripts/freewake_tip_sign.py
"""

from __future__ import annotations

import numpy as np

from rotorlab.aero.freewake.wake import sample_blade, tip_vortex_panel
from rotorlab.analyses.freewake import free_wake_trim
from rotorlab.analyses.study import study_wake_settings
from rotorlab.analyses.trim import TrimSettings
from rotorlab.definition import load_rotor
from rotorlab.definition.study import load_study


def main() -> None:
    """Print the table."""
    print("| case | coupling | azimuths with a negative tip of at least half the peak, deg "
          "| of them, outweighing the peak: psi (peak, most negative), m^2/s |")  # fmt: skip
    print("|---|---|---|---|")
    for case in ("bl", "mn", "mv"):
        study, _ = load_study(f"hart2-{case}")
        num = study.numerics
        wake = study_wake_settings(num.model_dump())
        fw = free_wake_trim(load_rotor(study.rotors[0]), study.flights[0], study.target,
                            settings=TrimSettings(harmonics=num.harmonics), wake=wake)  # fmt: skip
        smp = sample_blade(fw.trim, wake.azimuths(4), wake)
        gp = smp.gamma_panels
        centres = 0.5 * (smp.edges_r[1:] + smp.edges_r[:-1])
        out = centres >= 0.5 * smp.radius
        peak = gp[np.arange(gp.shape[0]), tip_vortex_panel(gp, smp.edges_r, smp.radius)]
        low = gp[:, out].min(axis=1)
        psi = np.degrees(smp.psi)
        half = np.flatnonzero(-low >= 0.5 * peak)
        over = np.flatnonzero(-low > peak)
        print(f"| {case.upper()} | converged in {len(fw.history)} passes "
              f"| {', '.join(f'{psi[i]:.0f}' for i in half) or 'none'} "
              f"| {', '.join(f'{psi[i]:.0f} ({peak[i]:+.2f}, {low[i]:+.2f})' for i in over) or 'none'} |")  # fmt: skip


if __name__ == "__main__":
    main()
