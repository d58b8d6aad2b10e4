"""Rotating frequencies of the bundled blades against an independent finite-element code.

Reference: pyBModes (a Python port of NREL's BModes; G. S. Bir, "User's Guide to BModes",
NREL/TP-500-39133, 2005), version and mesh recorded in
``tests/verification/data/structure_reference.json``, which
``scripts/structure_reference.py`` builds.  The test only reads that file, so it needs no
pyBModes.  Both codes solve the same variant of each blade: pyBModes has no precone, no
trapeze term ``T k_A^2 phi'`` and no vertical point-mass offset, so the script drops those
from the rotor (the JSON lists what it dropped) and the test does the same.
"""

import json
from pathlib import Path

import pytest
from scripts.structure_reference import reference_variant

from rotorlab.analyses.modes import rotating_modes
from rotorlab.definition import load_rotor
from rotorlab.structure.beam import StructureSettings

REFERENCE = json.loads((Path(__file__).parent / "data" / "structure_reference.json").read_text())
#: The project's frequency target against a converged reference.
TOLERANCE = 1e-3


UNIFORM = pytest.mark.xfail(
    strict=True,
    raises=AssertionError,
    reason="uniform-cantilever shape functions are smooth and converge only like 1/n through "
    "the 0.20R stiffness step (curvature and twist rate jump there): at 8/8/5 the first lag "
    "is 1.3 % and the first torsion 2.0 % high",
)


@pytest.mark.parametrize(
    "basis", ["blade-modes", pytest.param("uniform-cantilever", marks=UNIFORM)]
)
@pytest.mark.parametrize("name", sorted(REFERENCE["rotors"]))
def test_rotating_frequencies_match_pybmodes(name, basis):
    ref = REFERENCE["rotors"][name]
    rotor, dropped = reference_variant(load_rotor(name))
    assert dropped == ref["variant"]  # the reference was built for this very problem
    # A converged reference: its own discretization error is far below the tolerance.
    assert ref["change_between_last_two_refinements"] < 1e-5
    # Default numbers of shape functions (8 flap, 8 lag, 5 torsion).
    modes = rotating_modes(rotor, settings=StructureSettings(shape_functions=basis)).modes
    modes = modes[: len(ref["modes"])]
    for got, want in zip(modes, ref["modes"], strict=True):
        assert got.label == want["kind"], (got, want)
        assert got.frequency_hz == pytest.approx(want["frequency_hz"], rel=TOLERANCE), (got, want)
        assert got.frequency_per_rev == pytest.approx(want["frequency_per_rev"], rel=TOLERANCE)
