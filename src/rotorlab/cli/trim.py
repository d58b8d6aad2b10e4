"""``trim``: the trimmed steady-periodic response."""

from __future__ import annotations

import json
import sys

from . import _options as o
from . import _types as t
from ._trimming import flight, target, trimmed, wind_tunnel_target


def register(sub) -> None:
    """Add ``trim`` to the sub-parsers ``sub``."""
    p = o.command(sub, "trim",
                help="trimmed steady-periodic response: controls, tip deflections, N/rev hub loads",
                description="""
        Coupled trim: the blade's harmonic-balance response and the controls (and
        inflow, and for a propulsive trim the shaft tilt) solved together by Newton.
        Wind-tunnel trim meets a thrust and hub roll/pitch moments at a given shaft tilt
        (the seed paper's: 25000 N, 10 N m, 2 deg at mu 0.15, 4 deg at mu 0.25);
        propulsive trim balances weight and parasite drag with zero hub moments.
    """)  # fmt: skip
    p.add_argument("--mu", type=t.finite, required=True,
                   help="advance ratio V cos(alpha_s) / (Omega R), 0-0.6")  # fmt: skip
    p.add_argument("--shaft-deg", type=t.finite, default=0.0,
                   help="forward shaft tilt, deg (propulsive: first guess)")  # fmt: skip
    p.add_argument("--trim", choices=["wind-tunnel", "propulsive"], default="wind-tunnel")
    o.add_hub_targets(p, thrust_required=False)
    p.add_argument("--weight", type=t.positive, help="propulsive trim: aircraft weight, N")
    p.add_argument("--flat-plate-area", type=t.non_negative, default=0.0,
                   help="propulsive trim: parasite area f, m^2")  # fmt: skip
    o.add_response_options(p)
    o.add_plot(p, "the controls, tip-deflection and N/rev hub-load figures (free wake: the "
             "wake geometry and inflow too)")
    o.finish(p, run)


def run(args) -> int:
    """Run ``rotorlab trim``."""
    from ..definition import load_rotor
    from ..definition.flight import PropulsiveTrim
    from ..results.plots import trim_plots, wake_plots
    from ..results.text import format_free_wake, format_trim

    rotor = load_rotor(args.rotor, allow_outside=args.allow_outside_paths)
    folder = o.plot_folder(args)
    condition = flight(args.mu, args.shaft_deg, args.hhc, args.harmonics)
    if args.trim == "wind-tunnel":
        goal = wind_tunnel_target(args)
    else:
        if args.weight is None or not args.weight > 0 or args.flat_plate_area < 0:
            o.fail("a propulsive trim needs --weight (N, > 0) and --flat-plate-area (m^2, >= 0)")
        goal = target(PropulsiveTrim, "--weight/--flat-plate-area", weight=args.weight,
                      flat_plate_area=args.flat_plate_area)  # fmt: skip

    def progress(it, norm):
        o.progress_line(f"trim: Newton iteration {it}, scaled residual {norm:.2e}")

    res = trimmed(args, rotor, condition, goal, progress)
    tr = getattr(res, "trim", res)
    if args.json:
        print(json.dumps(res.to_dict(), indent=2))
    else:
        print(o.with_warnings(format_trim(res), tr.warnings()))
        if tr is not res:
            print(format_free_wake(res))
    if tr.hub.unavailable:
        print(f"note: --harmonics {args.harmonics}: {tr.hub.unavailable}", file=sys.stderr)
    if folder is not None:
        o.wrote(trim_plots(tr, folder) + (wake_plots(res, folder) if tr is not res else []))
    return 0
