"""Every command's ``--json``: one JSON object on stdout with the keys docs/json-output.md lists.

The table in the docs is the contract; this test reads it, so the docs and the code
cannot drift apart.  Cheap settings throughout (shapes, not numbers).
"""

import json
import re
from pathlib import Path

import pytest

from rotorlab.cli import main

DOC = Path(__file__).resolve().parents[2] / "docs" / "json-output.md"

TRIM = ["--mu", "0.15", "--shaft-deg", "2", "--thrust", "25000", "--harmonics", "5"]
SMALL = ["--n-flap", "3", "--n-lag", "3", "--n-torsion", "2"]
STUDY = """name = "tiny"
kind = "forward-flight"
rotors = ["bo105-baseline"]
inflows = ["linear"]
[[flights]]
advance_ratio = 0.15
shaft_tilt_deg = 2.0
[target]
thrust = 25000.0
[numerics]
harmonics = 5
"""
SWEEP = """name = "tiny-2"
rotor = "bo105-smart"
design = "grid"
analyses = ["trim"]
harmonics = 5

[[parameters]]
path = "point_masses.M.mass"
values = [0.2, 0.6]
"""


def documented() -> dict:
    """``{command: [key, ...]}`` from the table (top-level keys: before any parenthesis)."""
    rows = {}
    for line in DOC.read_text().splitlines():
        m = re.match(r"\| `(\w+)` \| (.*) \|$", line)
        if m:
            top = re.sub(r"\([^)]*\)", "", m.group(2))
            rows[m.group(1)] = re.findall(r"`(\w+)`", top)
    return rows


def commands(tmp: Path) -> dict:
    (tmp / "sweep.toml").write_text(SWEEP)
    (tmp / "study.toml").write_text(STUDY)
    return {
        "list": ["list"],
        "validate": ["validate", "hart2"],
        "describe": ["describe", "bo105-smart"],
        "modes": ["modes", "hart2", *SMALL],
        "fanplot": ["fanplot", "hart2", "--plot", str(tmp), "--points", "3", *SMALL],
        "trim": ["trim", "bo105-baseline", *TRIM, *SMALL],
        "stability": ["stability", "bo105-baseline", *TRIM, *SMALL],
        "morph": ["morph", "bo105-smart-hover-morph", "--thrust", "25000"],
        "study": ["study", str(tmp / "study.toml"), "-o", str(tmp / "study"), "--workers", "1"],
        "sweep": ["sweep", str(tmp / "sweep.toml"), "--store", str(tmp / "sweep.sqlite")],
    }  # fmt: skip


def test_every_command_with_json_is_in_the_table(tmp_path):
    from rotorlab.cli import build_parser

    parser = build_parser()
    sub = next(a for a in parser._actions if a.dest == "command")
    with_json = {name for name, p in sub.choices.items()
                 if any("--json" in a.option_strings for a in p._actions)}  # fmt: skip
    assert with_json == set(documented()) == set(commands(tmp_path))


@pytest.mark.parametrize("command", sorted(documented()))
def test_json_shape(command, tmp_path, capsys):
    args = commands(tmp_path)[command]
    assert main([*args, "--json"]) == 0
    out = json.loads(capsys.readouterr().out)  # stdout is the JSON alone
    missing = [k for k in documented()[command] if k not in out]
    assert not missing, f"{command} --json lacks {missing}"
    if command == "stability":
        case = out["cases"][0]
        assert {"advance_ratio", "controls_deg", "thrust_N", "modes"} <= set(case)
