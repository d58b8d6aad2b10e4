"""Write docs/commands.md, the command reference, from the command line's own help texts.

Each command gets its ``--help`` text as argparse prints it and one worked example;
``tests/unit/test_cli_reference.py`` checks the committed page equals this script's
output, so the page cannot drift from the options.  Run after changing an option:

    python3 scripts/cli_reference.py          # rewrite docs/commands.md
    python3 scripts/cli_reference.py --check  # exit 1 if it is out of date
"""

from __future__ import annotations

import argparse
import os
import sys
from pathlib import Path

from rotorlab.cli import build_parser

DOC = Path(__file__).resolve().parents[1] / "docs" / "commands.md"
# argparse wraps at the terminal's width; the page is written at a fixed one.
WIDTH = 100

# One worked example per command: the command line and what it shows a rotor engineer.
EXAMPLES: dict[str, tuple[str, str]] = {
    "list": (
        "rotorlab list",
        "Lists the bundled rotors, studies and sweeps with a one-line description each; a "
        "rotor's name can stand where a command takes a rotor file, a study's or sweep's "
        "where `rotorlab study` or `rotorlab sweep` takes a file.  `rotorlab list studies "
        "--json` gives one kind as JSON.  Where the rotors' numbers come from is in "
        "[bundled rotors](bundled-rotors.md).",
    ),
    "show": (
        "rotorlab show bo105-baseline",
        "Prints a bundled definition as TOML (redirect it to a file to start your own): a "
        "rotor fully expanded (every field written "
        "out, its `extends` resolved), a study or sweep file as shipped, comments included.  "
        "Edit the copy and run it by its path; [the rotor file format](definition-format.md) "
        "lists every field.  `hart2-mn` is both a rotor and a study: `--kind` picks one.",
    ),
    "validate": (
        "rotorlab validate my_rotor.toml",
        "Checks a rotor file (and what it extends) without running anything: exit 0 with a "
        "one-line summary (blades, radius, blade mass, point masses, devices), or exit 2 "
        "with every problem, each naming the file, the field, the value and what is allowed. "
        "The fields are in [the rotor file format](definition-format.md).",
    ),
    "describe": (
        "rotorlab describe bo105-smart --json",
        "The rotor's global properties as JSON for a script, units in the key names: blade "
        "mass, flap inertia, Lock number, solidity, tip speed, and the point masses and "
        "smart-device zones with their positions.",
    ),
    "modes": (
        "rotorlab modes bo105-smart --omega-fraction 0.9 --n-modes 6",
        "The blade's first six rotating frequencies at 90 % of the nominal rotor speed, in Hz "
        "and per rev, labelled flap, lag or torsion by their kinetic-energy shares: how far "
        "the lag and flap modes sit from the per-rev harmonics during a run-down.  The model "
        "and its verification are in [structure](structure.md).",
    ),
    "fanplot": (
        "rotorlab fanplot bo105-baseline --plot fan/",
        "The fan (Southwell/Campbell) diagram from 0 to 120 % rotor speed with the 1/rev to "
        "6/rev lines as `fan/fan.png` (`--json` prints the tracked frequencies): the "
        "resonance crossings a run-up passes through.",
    ),
    "trim": (
        "rotorlab trim bo105-baseline --trim propulsive --mu 0.2 --weight 25000 "
        "--flat-plate-area 1.0 --json",
        "A propulsive trim at advance ratio 0.2: the shaft tilt and the controls that carry "
        "25000 N of weight and overcome 1 m^2 of parasite area with zero hub moments, with "
        "the tip deflections and the N/rev hub loads, as JSON.  The aerodynamics, inflow "
        "models and trim are in [forward flight](forward-flight.md); `--inflow free-wake` "
        "in [free vortex wake](freewake.md).",
    ),
    "stability": (
        "rotorlab stability bo105-smart --mu 0.25 --shaft-deg 4 --thrust 25000 --method mbc "
        "--inflow-dynamics pitt-peters",
        "Trims at the seed's mu 0.25 condition, then finds the modes in multiblade "
        "coordinates (collective, cyclic, differential) with Pitt-Peters dynamic inflow "
        "perturbations, least damped first: the lag modes' damping is the margin against "
        "air resonance.  Floquet and MBC are compared in [stability](stability.md).",
    ),
    "morph": (
        "rotorlab morph bo105-smart --mrf-factor 0.5 --sma-ribbons 25 --tip-mass 0.4 --json",
        "The smart tip device actuated on the forward-flight blade, in vacuum: MRF zone at "
        "half stiffness, 25 SMA ribbons, a 0.4 kg tip mass; prints the tip anhedral Delta "
        "theta against the 5 deg requirement as JSON.  The device and the seed's section 2 "
        "cases are in [smart device](smart-device.md).",
    ),
    "study": (
        "rotorlab study seed-hover-morphing -o hover/",
        "The seed paper's section 2 hover-morphing cases as one study: `hover/results.json`, "
        "CSV tables, figures and `hover/report.html`.  Without a name the command runs the "
        "seed's forward-flight study.  Study files and their outputs are in "
        "[studies](study.md).",
    ),
    "sweep": (
        "rotorlab sweep smart-tip-mass --plot maps/",
        "The bundled tip-mass sweep on a local Dask cluster, each case stored as it finishes "
        "in `smart-tip-mass.sqlite` (re-running computes only the missing cases), with the "
        "feasibility maps, `cases.csv` and `best.csv` in `maps/`.  Sweep files, the store and "
        "the optimizer are in [design sweeps](sweeps.md).",
    ),
}


def _help(parser: argparse.ArgumentParser) -> str:
    old = os.environ.get("COLUMNS")
    os.environ["COLUMNS"] = str(WIDTH)
    try:
        return parser.format_help().rstrip() + "\n"
    finally:
        if old is None:
            del os.environ["COLUMNS"]
        else:
            os.environ["COLUMNS"] = old


def commands(parser: argparse.ArgumentParser) -> dict[str, tuple[str, argparse.ArgumentParser]]:
    """Return each command's name, one-line help and parser, in ``--help``'s order."""
    (action,) = (a for a in parser._actions if isinstance(a, argparse._SubParsersAction))
    helps = {a.dest: a.help for a in action._choices_actions}
    return {name: (helps[name], sub) for name, sub in action.choices.items()}


def render() -> str:
    """Return the whole page."""
    parser = build_parser()
    cmds = commands(parser)
    if set(cmds) != set(EXAMPLES):
        raise SystemExit(
            f"commands without an example: {sorted(set(cmds) - set(EXAMPLES))}; "
            f"examples of no command: {sorted(set(EXAMPLES) - set(cmds))}"
        )
    out = [
        "# Commands",
        "",
        "<!-- Generated by scripts/cli_reference.py from the command line's own help texts; "
        "edit the options or the script's examples, then run it. -->",
        "",
        "One section per command: what it is for, one worked example, and its full `--help` "
        "text.  Rotors are named by a bundled name (`rotorlab list`) or by a TOML file path. "
        "Every command exits 0 with finite numbers, 2 with a message naming the field, "
        "option or file at fault, or 3 when a solver did not converge "
        "([reliability](reliability.md)).  The [tutorial](tutorial.md) runs the main "
        "commands in sequence.",
        "",
        "## rotorlab",
        "",
        "`rotorlab --help`:",
        "",
        "```text",
        _help(parser).rstrip(),
        "```",
    ]
    for name, (summary, sub) in cmds.items():
        command, explanation = EXAMPLES[name]
        out += [
            "",
            f"## rotorlab {name}",
            "",
            summary[0].upper() + summary[1:] + ".",
            "",
            "Example:",
            "",
            "```console",
            f"$ {command}",
            "```",
            "",
            explanation,
            "",
            f"`rotorlab {name} --help`:",
            "",
            "```text",
            _help(sub).rstrip(),
            "```",
        ]
    return "\n".join(out) + "\n"


def main(argv: list[str] | None = None) -> int:
    """Write the page, or with ``--check`` report whether it is out of date."""
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--check", action="store_true", help="exit 1 if the page is out of date")
    args = ap.parse_args(argv)
    text = render()
    if args.check:
        if DOC.read_text() != text:
            print(f"{DOC} is out of date: run python3 scripts/cli_reference.py", file=sys.stderr)
            return 1
        return 0
    DOC.write_text(text)
    print(f"wrote {DOC}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
