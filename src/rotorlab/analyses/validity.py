"""Validity range of the blade model: warnings for deflections beyond moderate.

The Hodges-Dowell equations (NASA TN D-7818, 1974) are second order in the blade's
slopes and elastic twist: with bending slopes ``v'``, ``w'`` and twist ``phi`` of order
``epsilon``, terms of relative order ``epsilon^2`` are dropped against 1.  At 15 deg
(``epsilon = 0.26``) those terms are 7 % and growing fast (12 % at 20 deg), so beyond
``MAX_SLOPE_DEG`` a result is still computed but only qualitative, and says so.
"""

from __future__ import annotations

import numpy as np

#: Largest bending slope or elastic twist (deg) inside the moderate-deflection range.
MAX_SLOPE_DEG = 15.0


def deflection_warnings(beam, q, what: str = "the blade", n_points: int = 41) -> list[str]:
    """Warn where the slopes or the elastic twist of ``q`` exceed ``MAX_SLOPE_DEG``.

    Parameters
    ----------
    beam : BeamModel
    q : (..., n_dof) array
        Modal coordinates (one state, or samples over azimuth).
    what : str
        Which state, for the message (``"the actuated equilibrium"``).
    """
    s = np.linspace(0.0, beam.length, n_points)
    q = np.real(np.asarray(q))
    sl = beam.slices
    out = []
    for kind, name in (("flap", "flap slope"), ("lag", "lag slope"), ("torsion", "elastic twist")):
        deriv = 0 if kind == "torsion" else 1
        values = q[..., sl[kind]] @ beam.shapes[kind](s, deriv)
        angle = np.degrees(np.abs(values if kind == "torsion" else np.arctan(values)))
        if not np.all(np.isfinite(angle)):
            out.append(f"{what}: the {name} is not finite")
            continue
        worst = float(angle.max())
        if worst > MAX_SLOPE_DEG:
            r = beam.root + s[int(np.unravel_index(angle.argmax(), angle.shape)[-1])]
            out.append(
                f"{what}: {name} {worst:.1f} deg at r = {r:.2f} m exceeds {MAX_SLOPE_DEG:g} deg, "
                "the moderate-deflection range of the Hodges-Dowell beam (terms of order "
                "slope^2 are neglected); the result is qualitative"
            )
    return out
