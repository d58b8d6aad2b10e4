"""Regenerate the bundled Elliott et al. inflow measurements from a snapshot holding them.

NASA Langley's laser-velocimeter inflow survey over the disk of a four-bladed model
rotor in forward flight (Elliott, Althoff & Sailey, NASA TM-100541 and TM-100542, 1988,
advance ratios 0.15 and 0.23; Hoad, Althoff, Elliott & Sailey, 1989, advance ratio 0.35)
is transcribed, with the test conditions, in the public repository LSDOlab/BladeAD (MIT
licence; only the measured numbers and the conditions are taken, no code).  This script
reads a git snapshot of that repository and writes
``src/rotorlab/data/validation/elliott-inflow.csv``: per case, azimuth and radial station,
the mean measured velocity ratio, its standard deviation and (where transcribed) the
number of samples, from ``tests/nasa_report_rotor_inflow_data_mu_{015,023,35}.csv``, and
in the header the conditions of ``docs/src/vnv/nasa_reports.md``.

    python3 scripts/elliott_inflow_import.py GIT_DIR [--commit SHA]
"""

from __future__ import annotations

import argparse
import csv
import io
import subprocess
from pathlib import Path

OUT = Path(__file__).resolve().parents[1] / "src" / "rotorlab" / "data" / "validation"
REPO = "LSDOlab/BladeAD"
CASES = (("0.15", "015"), ("0.23", "023"), ("0.35", "35"))


def _show(git_dir: str, commit: str, path: str) -> str:
    return subprocess.run(["git", "-C", git_dir, "show", f"{commit}:{path}"], check=True,
                          capture_output=True, text=True).stdout  # fmt: skip


def main(argv=None) -> int:
    """Write the CSV file from the snapshot."""
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("git_dir", help="a git directory of the snapshot (bare or not)")
    p.add_argument("--commit", default="56370f9581a5f0f531588cff86b96a55bccc35fa")
    a = p.parse_args(argv)
    rows = []
    for case, tag in CASES:
        text = _show(a.git_dir, a.commit, f"tests/nasa_report_rotor_inflow_data_mu_{tag}.csv")
        reader = csv.reader(io.StringIO(text))
        next(reader)  # the three files name their columns differently; the order is the same
        for rec in reader:
            if rec:
                samples = rec[4] if len(rec) > 4 else ""
                rows.append((case, rec[0], rec[1], rec[2], rec[3], samples))
    head = f"""# Inflow over the disk of a four-bladed model rotor in forward flight, measured by laser
# velocimetry (NASA Langley): Elliott, Althoff & Sailey, NASA
# TM-100541 (1988, mu = 0.15) and TM-100542 (1988, mu = 0.23); Hoad, Althoff, Elliott &
# Sailey (1989, mu = 0.35).  Rotor: 4 blades, R = 0.86 m, chord 0.066 m, NACA 0012,
# linear twist -8 deg (0 at 0.75 R), 2113 rpm.  Conditions (case: C_T, V m/s, disk tilt
# alpha deg, theta0, theta1c, theta1s, mean lag deg): 0.15: 0.0064, 28.50, -3.00, 9.37,
# -1.11, 3.23, 0.95; 0.23: 0.0064, 43.86, -3.04, 8.16, -1.52, 4.13, 0.90; 0.35: 0.0064,
# 66.75, -5.70, 9.20, -0.30, 6.80, 1.30.  Columns: case (advance ratio), psi_deg
# (azimuth, psi = 0 downstream), r_over_R, mean and std of the measured velocity ratio
# as transcribed (the transcriber's comparison takes minus it as the inflow ratio, i.e.
# negative = downward), samples (only where transcribed).  The height of the measurement
# plane above the disk is not stated in this transcription (see docs/validation.md).  As
# distributed in the public repository {REPO}, commit {a.commit},
# tests/nasa_report_rotor_inflow_data_mu_{{015,023,35}}.csv and docs/src/vnv/nasa_reports.md;
# copied unchanged by scripts/elliott_inflow_import.py.
"""
    path = OUT / "elliott-inflow.csv"
    with open(path, "w", encoding="utf-8") as f:
        f.write(head + "case,psi_deg,r_over_R,mean,std,samples\n")
        for r in rows:
            f.write(",".join(r) + "\n")
    print(f"wrote {path} ({len(rows)} points)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
