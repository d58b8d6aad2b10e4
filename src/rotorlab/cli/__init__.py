"""Command-line interface: ``rotorlab --help``.

Thin: parse arguments, call an analysis, print or save its result.  One module per
command (or family of commands); the option groups they share are in ``_options``, the
option value types and cost bounds in ``_types``.
"""

from __future__ import annotations

import argparse
import contextlib
import os
import sys

from .. import __version__
from ..errors import ConvergenceError, DefinitionError
from ._options import UsageError

_EPILOG = """\
Rotors are named by a bundled name (see 'rotorlab list') or by a TOML file path.
Units: SI and radians inside; degrees only in names ending in _deg.
Outputs: --json prints the result as JSON on stdout; --plot DIR writes the command's
figures into the folder DIR; progress and 'wrote FILE' lines go to stderr.

examples:
  rotorlab list
  rotorlab show bo105-baseline > my-rotor.toml
  rotorlab validate my-rotor.toml
  rotorlab describe bo105-smart
  rotorlab describe bo105-smart --json > smart.json
  rotorlab modes bo105-baseline
  rotorlab modes bo105-smart --omega-fraction 0.9 --json
  rotorlab fanplot bo105-baseline --plot fan/
  rotorlab trim bo105-smart --mu 0.25 --shaft-deg 4 --thrust 25000 --roll-moment 10 --pitch-moment 10
  rotorlab trim bo105-smart --mu 0.25 --shaft-deg 4 --thrust 25000 --inflow free-wake --plot fw/
  rotorlab trim bo105-baseline --trim propulsive --mu 0.2 --weight 25000 --flat-plate-area 1.0 --json
  rotorlab trim bo105-baseline --mu 0.15 --shaft-deg 2 --thrust 25000 --hhc 3:0.8:300   # 3/rev HHC
  rotorlab stability bo105-smart --mu 0.15 --shaft-deg 2 --thrust 25000 --method floquet
  rotorlab stability bo105-smart --mu 0,0.1,0.2,0.3 --shaft-deg 0,1,3,5 --thrust 25000 --plot damping/
  rotorlab morph bo105-smart-hover-morph --thrust 25000 --plot morph/
  rotorlab morph bo105-smart --mrf-factor 0.5 --sma-ribbons 25 --tip-mass 0.4 --json
  rotorlab study                      # the seed's forward-flight study -> study-seed-forward-flight/
  rotorlab study seed-hover-morphing -o hover/
  rotorlab sweep smart-tip-mass --plot maps/    # Dask; re-run to resume
"""


def build_parser() -> argparse.ArgumentParser:
    """Return the parser of every command (each module's ``register`` adds its own)."""
    from . import catalog, modes, morph, stability, study, sweep, trim

    parser = argparse.ArgumentParser(
        prog="rotorlab",
        description="Rotorcraft aeromechanics: blade structural dynamics, trim, hub loads "
        "and aeroelastic stability of hingeless and articulated rotors.",
        epilog=_EPILOG,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    parser.add_argument("--version", action="version", version=f"rotorlab {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    for module in (catalog, modes, trim, stability, morph, study, sweep):
        module.register(sub)
    return parser


def main(argv: list[str] | None = None) -> int:
    """Entry point of the ``rotorlab`` command; returns the exit status."""
    parser = build_parser()
    try:
        args = parser.parse_args(argv)
        if not getattr(args, "func", None):
            parser.print_help()
            return 1
        return args.func(args)
    except (DefinitionError, UsageError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    except ConvergenceError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 3
    except OSError as exc:  # writing the output (a full disk, a closed pipe)
        if os.environ.get("ROTORLAB_DEBUG"):
            raise
        with contextlib.suppress(OSError):
            print(f"error: cannot write the output: {exc}", file=sys.stderr)
        return 1
    except Exception as exc:
        # The last line of defence (docs/reliability.md): the definitions bound every
        # number and the modal matrices are checked for conditioning, so a numerical
        # failure here means inputs the checks let through; say so instead of a traceback.
        # Anything else is a defect and keeps its traceback.
        numerical = isinstance(exc, ArithmeticError) or type(exc).__name__ == "LinAlgError"
        if not numerical or os.environ.get("ROTORLAB_DEBUG"):
            raise
        print(f"error: the analysis failed numerically ({type(exc).__name__}: {exc}); the "
              "inputs are probably outside the model's range (docs/reliability.md); "
              "set ROTORLAB_DEBUG=1 for the traceback", file=sys.stderr)  # fmt: skip
        return 2
