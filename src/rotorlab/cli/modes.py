"""``modes`` and ``fanplot``: the blade's rotating natural frequencies."""

from __future__ import annotations

import json
import math
import sys

from . import _options as o
from . import _types as t


def register(sub) -> None:
    """Add ``modes`` and ``fanplot`` to the sub-parsers ``sub``."""
    p = o.command(sub, "modes",
                help="rotating natural frequencies (Hz and per rev) labelled flap, lag or torsion",
                description="""
        Rotating natural frequencies of the blade: the Hodges-Dowell beam on
        non-rotating cantilever modes, linearized about the undeformed blade (or its
        centrifugal static equilibrium with --static). Labels come from each mode's
        largest kinetic-energy share.
    """)  # fmt: skip
    speed = p.add_mutually_exclusive_group()
    speed.add_argument("--omega", type=t.positive, metavar="RAD_S",
                       help="rotor speed in rad/s (default: nominal)")  # fmt: skip
    speed.add_argument("--omega-fraction", type=t.positive, metavar="F",
                       help="rotor speed as a fraction of nominal")  # fmt: skip
    o.add_structure_options(p)
    p.add_argument("--collective-deg", type=t.finite, default=0.0,
                   help="collective pitch, deg (default 0)")  # fmt: skip
    p.add_argument("--static", action="store_true", help="linearize about the static equilibrium")
    o.add_n_modes(p, 10)
    o.finish(p, run_modes)

    p = o.command(sub, "fanplot",
                help="fan (Southwell/Campbell) diagram from 0 to 120 %% rotor speed, with 1-6/rev lines",
                description="Track the lowest modes from 0 to --max-fraction of the nominal "
                "rotor speed (by eigenvector continuity) and draw them with the 1/rev..6/rev "
                "lines: DIR/fan.png with --plot DIR, the tracked frequencies with --json.")  # fmt: skip
    p.add_argument("--max-fraction", type=t.positive, default=1.2,
                   help="highest speed / nominal (default 1.2)")  # fmt: skip
    p.add_argument("--points", type=t.int_range(1, t.MAX_SPEED_POINTS), default=25,
                   help="number of rotor speeds (default 25)")  # fmt: skip
    o.add_n_modes(p, 8, "modes to track")
    o.add_structure_options(p)
    o.add_plot(p, "fan.png (default: the current folder)", default=".")
    o.moved(p, "-o", "--plot DIR (it writes DIR/fan.png)")
    o.moved(p, "--output", "--plot DIR (it writes DIR/fan.png)")
    o.finish(p, run_fanplot,
           json_help="print the tracked frequencies as JSON (the figure is still written)")


def run_modes(args) -> int:
    """Run ``rotorlab modes``."""
    from ..analyses.modes import rotating_modes
    from ..definition import load_rotor
    from ..results.text import format_modes

    rotor = load_rotor(args.rotor, allow_outside=args.allow_outside_paths)
    omega = args.omega
    if args.omega_fraction is not None:
        omega = args.omega_fraction * rotor.rotor.rotor_speed
    if omega is not None:
        # The rotor file's tip-Mach rule applies to an overridden speed too: a speed in RPM
        # given as rad/s would otherwise pass silently.
        option = "--omega" if args.omega is not None else "--omega-fraction"
        value = args.omega if args.omega is not None else args.omega_fraction
        mach = rotor.tip_speed / rotor.rotor.rotor_speed * omega / rotor.atmosphere.speed_of_sound
        if not mach < 1.0:
            o.fail(
                f"{option}: {value:g} gives {omega:g} rad/s, a tip Mach number of {mach:.2f}; "
                "allowed: a rotor speed below Mach 1 at the tip (rad/s = RPM * pi / 30)"
            )
    if not -45.0 <= args.collective_deg <= 45.0:
        o.fail(f"--collective-deg: got {args.collective_deg:g}; allowed: -45 to 45 deg")
    res = rotating_modes(
        rotor,
        omega=omega,
        settings=o.structure_settings(args),
        theta_c=math.radians(args.collective_deg),
        about_static=args.static,
        n_modes=args.n_modes,
    )
    if args.json:
        print(json.dumps(res.to_dict(), indent=2))
    else:
        print(o.with_warnings(format_modes(res), res.warnings()))
    return 0


def run_fanplot(args) -> int:
    """Run ``rotorlab fanplot``."""
    import numpy as np

    from ..analyses.modes import fan_diagram
    from ..definition import load_rotor
    from ..results.plots import fan_plot

    if not args.max_fraction <= 3:
        o.fail(f"--max-fraction: got {args.max_fraction:g}; allowed: (0, 3]")
    if args.points < 2:
        o.fail(f"--points: got {args.points}; allowed: an integer >= 2")
    folder = o.plot_folder(args)
    rotor = load_rotor(args.rotor, allow_outside=args.allow_outside_paths)

    tty = sys.stderr.isatty()

    def progress(i, n):
        if tty:  # one line rewritten in place on a terminal
            print(f"\r  fan diagram: rotor speed {i}/{n}", end="" if i < n else "\n",
                  file=sys.stderr, flush=True)  # fmt: skip
        elif i == n or i % max(1, n // 4) == 0:  # a log gets a few plain lines
            print(f"  fan diagram: rotor speed {i}/{n}", file=sys.stderr, flush=True)

    fan = fan_diagram(
        rotor,
        np.linspace(0.0, args.max_fraction, args.points),
        settings=o.structure_settings(args),
        n_modes=args.n_modes,
        progress=progress,
    )
    o.wrote([fan_plot(fan, folder / "fan.png")])
    if args.json:
        print(json.dumps(fan.to_dict(), indent=2))
    return 0
