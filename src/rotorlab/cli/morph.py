"""``morph``: the smart device's actuated hover equilibrium (tip anhedral)."""

from __future__ import annotations

import json

from ..errors import DefinitionError
from . import _options as o
from . import _types as t

# The options that set each part of the rotor file, to name in an error.
_OPTIONS = {"sma_actuators": "--sma-force/--sma-ribbons", "point_masses": "--tip-mass",
            "mrf_zones": "--mrf-factor"}  # fmt: skip


def register(sub) -> None:
    """Add ``morph`` to the sub-parsers ``sub``."""
    p = o.command(sub, "morph",
                help="smart device in hover: actuated equilibrium, tip anhedral Delta theta, stability",
                description="""
        Nonlinear hover equilibrium of the blade with its smart device active (eccentric
        masses, SMA tie rods, MRF stiffness zone) against the non-actuated blade (MRF
        and SMA off, masses at rest on the elastic axis): flap displacement along the
        span and Delta theta, the change of the mean flap slope between 0.9R and the tip
        (negative: anhedral; the requirement is 5 deg). Without --thrust the blade is in
        vacuum; with it, trimmed to that hover thrust with uniform momentum inflow.
    """)  # fmt: skip
    p.add_argument("--mrf-factor", type=t.fraction,
                   help="activate every MRF zone with this stiffness factor (0-1]")  # fmt: skip
    sma = p.add_mutually_exclusive_group()
    sma.add_argument("--sma-force", type=t.positive, metavar="N",
                     help="activate the first SMA actuator with this force")  # fmt: skip
    sma.add_argument("--sma-ribbons", type=t.int_range(1, 1000), metavar="K",
                     help="activate the first SMA actuator with K ribbons")  # fmt: skip
    p.add_argument("--tip-mass", type=t.non_negative, metavar="KG",
                   help="mass of the outermost point mass, kg")  # fmt: skip
    p.add_argument("--thrust", type=t.positive, metavar="N",
                   help="hover thrust, N (default: blade in vacuum)")  # fmt: skip
    p.add_argument("--stability", action="store_true",
                   help="hover stability of the actuated blade (needs --thrust)")  # fmt: skip
    o.add_structure_options(p)
    o.add_plot(p, "morph.png (flap displacement along the span)")
    o.finish(p, run)


def _overridden(rotor, args):
    """Return ``rotor`` with the device options applied (exit 2 naming the option if refused)."""
    from ..definition import rotor_from_dict

    raw = rotor.model_dump(mode="python", exclude_none=True)
    if args.mrf_factor is not None:
        if not raw["mrf_zones"]:
            o.fail(f"--mrf-factor: rotor {rotor.name} has no MRF zone")
        for z in raw["mrf_zones"]:
            z.update(stiffness_factor=args.mrf_factor, active=True)
    if args.sma_force is not None or args.sma_ribbons is not None:
        if not raw["sma_actuators"]:
            o.fail(f"--sma-force/--sma-ribbons: rotor {rotor.name} has no SMA actuator")
        a = raw["sma_actuators"][0]
        a.pop("force", None)
        a.pop("ribbons", None)
        a.update({"force": args.sma_force} if args.sma_force is not None
                 else {"ribbons": args.sma_ribbons})  # fmt: skip
        a["active"] = True
    if args.tip_mass is not None:
        if not raw["point_masses"]:
            o.fail(f"--tip-mass: rotor {rotor.name} has no point mass")
        max(raw["point_masses"], key=lambda p: p["position"])["mass"] = args.tip_mass
    try:
        return rotor_from_dict(raw, source="command-line overrides")
    except DefinitionError as exc:  # the schema's plausibility bounds apply
        o.fail("\n".join(
            f"{_OPTIONS.get(p.path.split('[')[0], 'rotor')}: {p.value!r} for {p.path}: {p.message}"
            for p in exc.problems
        ))  # fmt: skip


def run(args) -> int:
    """Run ``rotorlab morph``."""
    from ..analyses.morph import morph
    from ..definition import load_rotor
    from ..results.plots import morph_plot
    from ..results.text import format_morph

    rotor = load_rotor(args.rotor, allow_outside=args.allow_outside_paths)
    folder = o.plot_folder(args)
    rotor = _overridden(rotor, args)
    if args.stability and args.thrust is None:
        o.fail("--stability needs --thrust (the blade is trimmed in hover first)")
    o.progress_line(f"morph: equilibria of {rotor.name} (actuated and non-actuated) ...")
    res = morph(rotor, thrust=args.thrust, structure=o.structure_settings(args),
                with_stability=args.stability)  # fmt: skip
    if args.json:
        print(json.dumps(res.to_dict(), indent=2))
    else:
        print(o.with_warnings(format_morph(res), res.warnings))
    if folder is not None:
        o.wrote([morph_plot(res, folder / "morph.png")])
    return 0
