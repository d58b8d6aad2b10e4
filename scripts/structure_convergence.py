"""Convergence of the Galerkin basis: shape functions per kind vs error on the first six modes.

Prints the tables of ``docs/structure.md``:

1. the bundled blades (their pyBModes reference variant, ``scripts/structure_reference.py``)
   against the converged pyBModes frequencies stored in
   ``tests/verification/data/structure_reference.json``, for the blade's own modes (default)
   and the uniform-cantilever modes;
2. a uniform rotating cantilever with a tip mass equal to the blade mass at
   ``Omega_bar = 12`` against Bir (2010), NREL/CP-500-47953, table 5 (4 digits);
3. the blade-mode basis with its non-rotating variant and cubic elements;
4. the rotating frequencies of the bundled blades with the defaults, and the MRF zone's
   effect.

Run: ``python scripts/structure_convergence.py`` (about a minute on two cores).
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

import numpy as np

from rotorlab.analyses.modes import rotating_modes
from rotorlab.definition import load_rotor
from rotorlab.structure.beam import StructureSettings

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
COUNTS = ((4, 4, 3), (6, 6, 4), (8, 8, 5), (12, 12, 8), (16, 16, 10))


def _errors(rotor, want, **kw):
    out = []
    for nf, nl, nt in COUNTS:
        settings = StructureSettings(n_flap=nf, n_lag=nl, n_torsion=nt, **kw)
        got = np.array([m.frequency_hz for m in rotating_modes(rotor, settings=settings).modes])
        out.append(100 * (got[: want.size] / want - 1))
    return out


def _print(title, labels, rows):
    print(f"\n{title}\n")
    print("| flap/lag/torsion | " + " | ".join(labels) + " |")
    print("|---" * (len(labels) + 1) + "|")
    for (nf, nl, nt), err in zip(COUNTS, rows, strict=True):
        print(f"| {nf}/{nl}/{nt} | " + " | ".join(f"{e:+.3f}" for e in err) + " |")


def main():
    """Print the convergence tables (errors in %)."""
    from scripts import structure_reference as ref_mod

    data = json.loads(
        (ROOT / "tests" / "verification" / "data" / "structure_reference.json").read_text()
    )
    for name, ref in sorted(data["rotors"].items()):
        rotor, _ = ref_mod.reference_variant(load_rotor(name))
        want = np.array([m["frequency_hz"] for m in ref["modes"]])
        labels = [f"{m['kind']}" for m in ref["modes"]]
        for basis in ("blade-modes", "uniform-cantilever"):
            rows = _errors(rotor, want, shape_functions=basis)
            _print(f"{name}, {basis}: error vs pyBModes, %", labels, rows)
        rows = _errors(rotor, want, rotating_modes=False)
        _print(f"{name}, blade-modes (non-rotating): error vs pyBModes, %", labels, rows)
        rows = _errors(rotor, want, element_degree=3)
        _print(f"{name}, blade-modes, cubic elements: error vs pyBModes, %", labels, rows)

    # Bir (2010) table 5, Omega_bar = 12: flap 1 and 2 of a uniform cantilever with a tip
    # mass equal to the blade mass, omega_bar = omega sqrt(m L^4 / EI).
    from tests.verification.uniform_beams import LENGTH, MASS, uniform_beam

    rotor = uniform_beam(12.0, tip_mass=MASS * LENGTH)
    want = np.array([12.48, 50.86])
    for basis in ("blade-modes", "uniform-cantilever"):
        rows = []
        for nf, nl, nt in COUNTS:
            settings = StructureSettings(n_flap=nf, n_lag=nl, n_torsion=nt, shape_functions=basis)
            res = rotating_modes(rotor, settings=settings)
            got = np.array([m.frequency_rad_s for m in res.modes if m.label == "flap"][:2])
            rows.append(100 * (got / want - 1))
        _print(
            f"uniform beam + tip mass (Bir 2010, 4 digits), {basis}: error, %",
            ["flap 1", "flap 2"],
            rows,
        )


def frequency_table():
    """Print the first eight rotating modes of the bundled blades and the MRF zone's shift."""
    from rotorlab.definition import loads_rotor

    active = 'extends = "bo105-smart"\nname = "m"\n[[mrf_zones]]\nname = "mrf"\nactive = true\n'
    base, smart, mrf = (
        rotating_modes(r, n_modes=8).modes
        for r in (load_rotor("bo105-baseline"), load_rotor("bo105-smart"), loads_rotor(active))
    )
    print("\n| mode | bo105-baseline [/rev] | [Hz] | bo105-smart [/rev] | [Hz] | smart, MRF active [/rev] | shift by MRF |")
    print("|---|---|---|---|---|---|---|")
    for a, b, c in zip(base, smart, mrf, strict=True):
        shift = 100 * (c.frequency_per_rev / b.frequency_per_rev - 1)
        print(
            f"| {a.label} {a.order} | {a.frequency_per_rev:.4f} | {a.frequency_hz:.2f} | "
            f"{b.frequency_per_rev:.4f} | {b.frequency_hz:.2f} | {c.frequency_per_rev:.4f} | "
            f"{shift:+.2f} % |"
        )


if __name__ == "__main__":
    frequency_table()
    main()
