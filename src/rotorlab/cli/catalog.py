"""``list``, ``show``, ``validate`` and ``describe``: what is bundled, and what a rotor is."""

from __future__ import annotations

import json
import sys
from pathlib import Path

from ._options import command, finish

KINDS = {"rotor": "rotors", "study": "studies", "sweep": "sweeps"}


def register(sub) -> None:
    """Add the four commands to the sub-parsers ``sub``."""
    p = command(sub, "list", rotor=False,
                help="list the bundled rotors, studies and sweeps",
                description="List what is bundled: rotors (use the name wherever a rotor file "
                "is asked for), studies (rotorlab study NAME) and sweeps (rotorlab sweep "
                "NAME), each with its description. 'rotorlab show NAME' prints one as TOML.")  # fmt: skip
    p.add_argument("what", nargs="?", choices=list(KINDS.values()),
                   help="only this kind (default: all three)")  # fmt: skip
    p.add_argument("--json", action="store_true",
                   help="print {rotors, studies, sweeps: [{name, description}]} as JSON")
    p.set_defaults(func=run_list)

    p = command(sub, "show", rotor=False,
                help="print a bundled rotor, study or sweep file (TOML), to read or copy and edit",
                description="""
        Print the bundled definition NAME as TOML: a rotor fully expanded (its extends
        chain resolved, every field written out), a study or sweep file as shipped,
        comments included. 'rotorlab show bo105-baseline > my-rotor.toml' starts a rotor
        of your own. A name that is bundled as two kinds needs --kind.
    """)  # fmt: skip
    p.add_argument("name", help="a name from 'rotorlab list'")
    p.add_argument("--kind", choices=list(KINDS),
                   help="which kind NAME is (needed only where two kinds share a name)")
    p.set_defaults(func=run_show)

    p = command(sub, "validate",
                help="check a rotor file; exit 0 with a summary, or 2 with every problem found",
                description="Validate a rotor definition. Every problem is reported with the "
                "file, the field path, the value and what is allowed; exit status 2 if any.")  # fmt: skip
    finish(p, run_validate,
           json_help="print the summary as JSON (problems still go to stderr, exit 2)")

    p = command(sub, "describe",
                help="blade mass, flap inertia, Lock number, solidity, tip speed, smart device",
                description="Global properties of a rotor (formulas: Johnson, Helicopter "
                "Theory, sec. 5-2): blade mass, first moment and flap inertia I_beta, Lock "
                "number rho a c R^4 / I_beta and solidity N c / (pi R) at 0.75R.")  # fmt: skip
    finish(p, run_describe)


def bundled() -> dict:
    """Return ``{kind: {name: (description, path or None)}}`` of the bundled definitions."""
    from importlib import resources

    from ..definition import bundled_rotor_names, load_rotor
    from ..definition.loader import read_toml

    out = {"rotors": {n: (load_rotor(n).description, None) for n in bundled_rotor_names()}}
    for kind in ("studies", "sweeps"):
        folder = resources.files("rotorlab.data") / kind
        out[kind] = {}
        for f in sorted(folder.iterdir(), key=lambda f: f.name):
            if f.name.endswith(".toml"):
                path = Path(str(f))
                out[kind][f.name[:-5]] = (read_toml(path, kind[:-1]).get("description", ""),
                                          path)  # fmt: skip
    return out


def run_list(args) -> int:
    """Run ``rotorlab list``."""
    kinds = [args.what] if args.what else list(KINDS.values())
    found = bundled()
    if args.json:
        print(json.dumps({k: [{"name": n, "description": d} for n, (d, _) in found[k].items()]
                          for k in kinds}, indent=2))  # fmt: skip
        return 0
    for i, kind in enumerate(kinds):
        if len(kinds) > 1:
            print(("\n" if i else "") + f"bundled {kind}:")
        for name, (desc, _) in found[kind].items():
            print(f"{name:<34} {desc}")
    return 0


def run_show(args) -> int:
    """Run ``rotorlab show``."""
    from ..definition import dumps_rotor, load_rotor

    found = bundled()
    hits = [k for k in KINDS if args.name in found[KINDS[k]] and args.kind in (None, k)]
    if not hits:
        every = ", ".join(n for k in KINDS.values() for n in found[k])
        print(f"error: name: {args.name!r} is not a bundled "
              f"{args.kind or 'rotor, study or sweep'} (bundled: {every})", file=sys.stderr)  # fmt: skip
        return 2
    if len(hits) > 1:
        print(f"error: name: {args.name!r} is bundled as {' and '.join(hits)}: give --kind",
              file=sys.stderr)  # fmt: skip
        return 2
    if hits[0] == "rotor":
        sys.stdout.write(dumps_rotor(load_rotor(args.name)))
    else:
        sys.stdout.write(found[KINDS[hits[0]]][args.name][1].read_text(encoding="utf-8"))
    return 0


def run_validate(args) -> int:
    """Run ``rotorlab validate``."""
    from ..analyses.describe import describe_rotor
    from ..definition import load_rotor

    rotor = load_rotor(args.rotor, allow_outside=args.allow_outside_paths)
    d = describe_rotor(rotor)
    if args.json:
        print(json.dumps({
            "ok": True, "rotor": rotor.name, "blades": d.number_of_blades,
            "radius_m": d.radius_m, "stations": len(rotor.blade.stations),
            "blade_mass_kg": d.blade_mass_kg, "point_masses": len(rotor.point_masses),
            "mrf_zones": len(rotor.mrf_zones), "sma_actuators": len(rotor.sma_actuators),
        }, indent=2))  # fmt: skip
        return 0
    print(
        f"ok: {rotor.name}: {d.number_of_blades} blades, R = {d.radius_m:.3f} m, "
        f"{len(rotor.blade.stations)} stations, blade mass {d.blade_mass_kg:.2f} kg, "
        f"{len(rotor.point_masses)} point masses, {len(rotor.mrf_zones)} MRF zones, "
        f"{len(rotor.sma_actuators)} SMA actuators"
    )
    return 0


def run_describe(args) -> int:
    """Run ``rotorlab describe``."""
    from ..analyses.describe import describe_rotor
    from ..definition import load_rotor
    from ..results.text import format_description

    d = describe_rotor(load_rotor(args.rotor, allow_outside=args.allow_outside_paths))
    print(json.dumps(d.to_dict(), indent=2) if args.json else format_description(d))
    return 0
