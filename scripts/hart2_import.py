"""Regenerate the bundled HART II measured data from a snapshot of the repository holding it.

The HART II measurements (DNW 2001) used for validation are distributed by DLR with the
HART II database; a public transcription of part of it is kept in the repository
PsuAeroacoustics/OpenCOPTER (GPL-3.0; only measured numbers are taken, no code).  This
script reads a git snapshot of that repository and writes

- ``src/rotorlab/data/validation/hart2-airloads-087.csv``: C_n M^2 and C_m M^2 at r/R =
  0.87, 2048 samples per revolution, cases BL, MN, MV (files
  ``oc_fly/example/hart_ii/{CnM2,CmM2}_{case}_ca.tec``);
- ``src/rotorlab/data/validation/hart2-tip-deflections.csv``: the blade-tip elastic flap
  deflection (``100 z / R``) and elastic torsion (deg) at the measured azimuths (the
  lists ``FLAPPING_AZIMUTH``/``FLAPPING_ANGLE``'s raw values and
  ``ELASTIC_TWIST_AZIMUTH``/``ELASTIC_TWIST_ANGLE`` in ``oc_fly/example/hart_ii/plot_hart.py``,
  the numbers that script plots as measured), with the periodic padding points (an
  azimuth below 0 or above 360 deg, repeating one inside) dropped;
- ``src/rotorlab/data/validation/hart2-vortex-positions.csv``: the tip-vortex centres
  found by PIV in planes of constant ``y`` on the advancing and retreating sides, in the
  hub coordinate system (files ``oc_fly/example/hart_ii/dnw_{adv,ret}_{bl,mn,mv}53.tec``),
  one row per vortex with the reference blade's azimuth and the plane's nominal ``y/R``.

    python3 scripts/hart2_import.py GIT_DIR [--commit SHA]
"""

from __future__ import annotations

import argparse
import ast
import re
import subprocess
from pathlib import Path

import numpy as np

OUT = Path(__file__).resolve().parents[1] / "src" / "rotorlab" / "data" / "validation"
CASES = ("BL", "MN", "MV")
REPO = "PsuAeroacoustics/OpenCOPTER"


def _show(git_dir: str, commit: str, path: str) -> str:
    return subprocess.run(["git", "-C", git_dir, "show", f"{commit}:{path}"], check=True,
                          capture_output=True, text=True).stdout  # fmt: skip


def _tec_block(text: str) -> np.ndarray:
    lines = text.splitlines()
    return np.array([float(v) for v in lines[3:] if v.strip()])


def _number_lists(tree, name: str) -> dict:
    """Each case's innermost list literal in the dict assigned to ``name``."""
    for node in ast.walk(tree):
        if isinstance(node, ast.Assign) and getattr(node.targets[0], "id", None) == name:
            out = {}
            for key, value in zip(node.value.keys, node.value.values, strict=True):
                lists = [n for n in ast.walk(value) if isinstance(n, ast.List)]
                out[ast.literal_eval(key)] = [float(ast.literal_eval(v)) for v in lists[0].elts]
            return out
    raise KeyError(name)


def main(argv=None) -> int:
    """Write the two CSV files from the snapshot."""
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("git_dir", help="a git directory of the snapshot (bare or not)")
    p.add_argument("--commit", default="cf3d95cd4ba8c83daf0e9358fc3d519bbb9dbbd6")
    a = p.parse_args(argv)
    src = f"{REPO}, commit {a.commit}"
    cols = {}
    for q, tag in (("CnM2", "cn_m2"), ("CmM2", "cm_m2")):
        for c in CASES:
            text = _show(a.git_dir, a.commit, f"oc_fly/example/hart_ii/{q}_{c}_ca.tec")
            cols[f"{tag}_{c.lower()}"] = _tec_block(text)
    n = len(next(iter(cols.values())))
    head = f"""# HART II measured section loads at r/R = 0.87 over one revolution (blade 1), as
# pressure-integrated Mach-scaled coefficients C_n M^2 (normal force) and C_m M^2
# (quarter-chord pitching moment, nose up), {n} samples per revolution averaged over
# the revolutions recorded, psi_k = k * 360/{n} deg (psi = 0 over the tail).
# Cases: BL baseline, MN 3/rev HHC minimum noise, MV 3/rev HHC minimum vibration
# (DNW, 2001; Yu et al., "The HART-II test: rotor wakes and aeroacoustics with
# higher-harmonic pitch control (HHC) inputs", 58th AHS Forum, 2002).  Values as
# distributed in the public repository {src}, files
# oc_fly/example/hart_ii/{{CnM2,CmM2}}_{{BL,MN,MV}}_ca.tec (plotted as measured by its
# plot_hart.py); copied unchanged by scripts/hart2_import.py.
"""
    with open(OUT / "hart2-airloads-087.csv", "w", encoding="utf-8") as f:
        f.write(head + "psi_deg," + ",".join(cols) + "\n")
        for i in range(n):
            f.write(f"{i * 360 / n:.6f}," + ",".join(f"{cols[k][i]:.6g}" for k in cols) + "\n")
    tree = ast.parse(_show(a.git_dir, a.commit, "oc_fly/example/hart_ii/plot_hart.py"))
    rows = []
    for quantity, az, val in (("flap_100z_over_R", "FLAPPING_AZIMUTH", "FLAPPING_ANGLE"),
                              ("torsion_deg", "ELASTIC_TWIST_AZIMUTH", "ELASTIC_TWIST_ANGLE")):  # fmt: skip
        psi, values = _number_lists(tree, az), _number_lists(tree, val)
        for c in CASES:
            for p_deg, v in zip(psi[c], values[c], strict=True):
                if 0.0 <= p_deg < 360.0:
                    rows.append((c, quantity, p_deg, v))
    head = f"""# HART II measured blade-tip elastic deformation (stereo pattern recognition of the
# blade markers, DNW 2001), cases BL, MN, MV: flap deflection as 100 z/R (z up, the
# elastic deflection of the preconed blade, R = 2 m) and elastic torsion (deg, nose up)
# at the measured azimuths (deg, psi = 0 over the tail); no lead-lag values.  As
# distributed in the public repository {src}, oc_fly/example/hart_ii/plot_hart.py (its
# measured reference points); copied unchanged by scripts/hart2_import.py, the periodic
# padding points outside [0, 360) deg left out.
"""
    with open(OUT / "hart2-tip-deflections.csv", "w", encoding="utf-8") as f:
        f.write(head + "case,quantity,psi_deg,value\n")
        for c, q, p_deg, v in rows:
            f.write(f"{c},{q},{p_deg:g},{v:g}\n")
    vortices = _vortex_rows(a.git_dir, a.commit)
    head = f"""# HART II measured tip-vortex centres (PIV, DNW 2001), cases BL, MN, MV at
# the geometric shaft angle 5.3 deg aft: each row one vortex found in a measurement plane
# of constant y (the plane's nominal y/R from the data's zone title, R = 2 m) on the
# advancing (y > 0) or retreating side, with the reference blade's azimuth psi_deg at the
# measurement (psi = 0 over the tail), the data's point number and PIV location number,
# and the centre in the hub coordinate system as the data titles say ("Experimental
# location of center of vortex in hub coordinate system"), metres from the hub centre;
# the axes are not named there: x downstream, y toward the advancing side, z up is
# inferred (the advancing-side files hold y > 0, and the youngest vortices lie at the
# tips of the blades at psi + 90 k so placed).  As distributed in the public
# repository {src}, files oc_fly/example/hart_ii/dnw_{{adv,ret}}_{{bl,mn,mv}}53.tec; copied
# unchanged by scripts/hart2_import.py.
"""
    with open(OUT / "hart2-vortex-positions.csv", "w", encoding="utf-8") as f:
        f.write(head + "case,side,psi_deg,plane_y_over_R,datapoint,piv_location,x_m,y_m,z_m\n")
        for row in vortices:
            f.write(",".join(f"{v:g}" if isinstance(v, float) else str(v) for v in row) + "\n")
    print(f"wrote {OUT / 'hart2-airloads-087.csv'} ({n} samples x {len(cols)} columns), "
          f"{OUT / 'hart2-tip-deflections.csv'} ({len(rows)} points) and "
          f"{OUT / 'hart2-vortex-positions.csv'} ({len(vortices)} vortices)")  # fmt: skip
    return 0


def _vortex_rows(git_dir: str, commit: str) -> list[tuple]:
    """Rows ``(case, side, psi, plane y/R, datapoint, location, x, y, z)`` of the PIV files."""
    out = []
    for case in CASES:
        for side in ("advancing", "retreating"):
            text = _show(git_dir, commit, f"oc_fly/example/hart_ii/dnw_{side[:3]}_{case.lower()}53.tec")
            for zone in text.split("ZONE")[1:]:
                title = zone.split('"')[1]
                plane = float(re.search(r"y/R\s*=\s*(-?[0-9.]+)", title).group(1))
                for line in zone.splitlines()[1:]:
                    if line.strip():
                        point, loc, psi, x, y, z = (float(v) for v in line.split())
                        out.append((case, side, psi, plane, int(point), int(loc), x, y, z))
    return out


if __name__ == "__main__":
    raise SystemExit(main())
