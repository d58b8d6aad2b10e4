"""Regenerate the bundled S809 static polar and dynamic-stall loops from a snapshot holding them.

S809 wind-tunnel measurements, static and pitching, are distributed with OpenFAST's
unsteady-aerodynamics certification tests (public repository OpenFAST/openfast, Apache-2.0
licence, ``CertTest/Wind/UA_Tests`` at commit a2961ba; used in Damiani, Hayman & Jonkman,
AIAA 2016-1007).  The files do not name their source; the case names and conditions (clean,
10-deg amplitude, 0.6 and 1.2 Hz, Re = 1e6, chord 0.457 m) are those of the Ohio State
University tests (Ramsay, Hoffman & Gregorek, NREL/TP-442-7817, 1995).  Only measured numbers and the test conditions are taken, no
code.  This script reads a git snapshot of that repository and writes, under
``src/rotorlab/data/validation/``:

- ``s809-static.csv``: the static polar at Re = 1e6 of ``S809_AD15.dat`` between -20.1 and
  40 deg (the rows of the table; beyond 40 deg the file holds a flat-plate extension);
- ``s809-dynamic-stall.csv``: the measured loops of the cases ``C10l100AM20`` (clean,
  0.6 Hz) and ``C10m100AM20`` (clean, 1.2 Hz), Re = 1e6, mean about 18.8 deg, amplitude
  10.7 deg, with the conditions of their driver files (``*.dvr``) in the header.

    python3 scripts/s809_dynamic_stall_import.py GIT_DIR [--commit SHA]
"""

from __future__ import annotations

import argparse
import re
import subprocess
from pathlib import Path

OUT = Path(__file__).resolve().parents[1] / "src" / "rotorlab" / "data" / "validation"
BASE = "CertTest/Wind/UA_Tests"
CASES = ("C10l100AM20", "C10m100AM20")


def _show(git_dir: str, commit: str, path: str) -> str:
    return subprocess.run(["git", "-C", git_dir, "show", f"{commit}:{path}"], check=True,
                          capture_output=True, text=True).stdout  # fmt: skip


def _value(text: str, key: str) -> str:
    m = re.search(rf"^\s*(\S+)\s+{key}\b", text, flags=re.MULTILINE)
    if m is None:
        raise ValueError(f"no {key} in the driver file")
    return m.group(1)


def main(argv=None) -> int:
    """Write the two CSV files from the snapshot."""
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("git_dir", help="a git directory of the snapshot (bare or not)")
    p.add_argument("--commit", default="a2961baa70fe0dd32c2f517959c6d9ec5ca5a501")
    a = p.parse_args(argv)
    source = (f"As distributed in the public repository OpenFAST/openfast (Apache-2.0), commit "
              f"{a.commit}, {BASE}")  # fmt: skip
    polar = _show(a.git_dir, a.commit, f"{BASE}/S809_AD15.dat").splitlines()
    start = next(i for i, ln in enumerate(polar) if "NumAlf" in ln) + 1
    rows = []
    for ln in polar[start:]:
        parts = ln.split()
        if len(parts) >= 4 and not ln.lstrip().startswith("!") and -20.2 <= float(parts[0]) <= 40.0:
            rows.append(",".join(parts[:4]))
    (OUT / "s809-static.csv").write_text(
        "# S809 static polar, Re = 1e6: lift, drag and quarter-chord moment coefficients; by\n"
        "# the conditions, the Ohio State University tests (Ramsay, Hoffman & Gregorek,\n"
        "# NREL/TP-442-7817, 1995; the file does not name its source).\n"
        f"# {source}/S809_AD15.dat (the rows from -20.1 to 40 deg), copied unchanged by\n"
        "# scripts/s809_dynamic_stall_import.py.\n"
        "alpha_deg,cl,cd,cm\n" + "\n".join(rows) + "\n",
        encoding="utf-8",
    )
    lines, conditions = [], []
    for case in CASES:
        dvr = _show(a.git_dir, a.commit, f"{BASE}/{case}_s809.dvr")
        conditions.append(
            f"{case}: V {_value(dvr, 'InflowVel')} m/s, chord {_value(dvr, 'Chord')} m, "
            f"frequency {_value(dvr, 'Frequency')} Hz, mean {_value(dvr, 'Mean')} deg, "
            f"amplitude {_value(dvr, 'Amplitude')} deg, Re {_value(dvr, 'Re')}e6, speed of "
            f"sound {_value(dvr, 'SpdSound')} m/s"
        )
        loop = _show(a.git_dir, a.commit, f"{BASE}/Exp_Results/{case}_s809_Validacion.txt")
        for k, ln in enumerate(loop.splitlines()[1:]):
            parts = ln.split()
            if len(parts) == 4:
                lines.append(f"{case},{k},{','.join(parts)}")
    (OUT / "s809-dynamic-stall.csv").write_text(
        "# S809 pitching about the quarter chord, clean, Re = 1e6; by the case names and\n"
        "# conditions the Ohio State University tests (Ramsay, Hoffman & Gregorek,\n"
        "# NREL/TP-442-7817, 1995; the files do not name their source): measured angle of\n"
        "# attack, lift, pressure drag and quarter-chord moment, in time order over several\n"
        "# cycles (sample = index).  Conditions (the driver files): "
        + "; ".join(conditions) + ".\n"
        f"# {source}/Exp_Results/<case>_s809_Validacion.txt and <case>_s809.dvr, copied\n"
        "# unchanged by scripts/s809_dynamic_stall_import.py.\n"
        "case,sample,alpha_deg,cl,cd_pressure,cm\n" + "\n".join(lines) + "\n",
        encoding="utf-8",
    )
    print(f"wrote {OUT / 's809-static.csv'} ({len(rows)} rows) and "
          f"{OUT / 's809-dynamic-stall.csv'} ({len(lines)} rows)")  # fmt: skip
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
