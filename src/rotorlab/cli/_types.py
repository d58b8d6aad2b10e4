"""Option value types and the cost bounds of the command-line options.

argparse names the option in its message ("argument --thrust: ...") and exits with status
2 before any work, so a bad value never reaches an analysis (docs/reliability.md).
"""

from __future__ import annotations

import argparse
import math

# Upper bounds that keep one command's cost within minutes (the study and sweep files
# have the same harmonics bound, 24).
MAX_HARMONICS = 24
MAX_SHAPE_FUNCTIONS = 40
MAX_MODES_LISTED = 200
MAX_SPEED_POINTS = 200
MAX_WORKERS = 256
MAX_OPTIMIZER_EVALUATIONS = 1000
# The free wake's size grows with (360 / step)^2 x turns; finer or longer wakes than these
# are refused (a study file's numerics have the same step bound and turns <= 10).
MIN_WAKE_STEP_DEG = 2.5
MAX_WAKE_TURNS = 10.0
# Spanwise panels of the free wake's bound circulation (NearWake.panels); the blade has
# about 100 airload nodes, which finer panels would not resolve.
MAX_WAKE_PANELS = 80


def number(text: str) -> float:
    """Parse a float within the definitions' magnitude bounds (NaN and inf pass here)."""
    from ..definition.base import MAX_MAGNITUDE, MIN_MAGNITUDE

    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"must be a number, got {text!r}") from None
    if abs(value) > MAX_MAGNITUDE:  # NaN passes here and is refused by the callers
        raise argparse.ArgumentTypeError(
            f"must be at most {MAX_MAGNITUDE:g} in magnitude, got {text!r}"
        )
    if 0 < abs(value) < MIN_MAGNITUDE:
        raise argparse.ArgumentTypeError(
            f"must be 0 or at least {MIN_MAGNITUDE:g} in magnitude, got {text!r}"
        )
    return value


def _checked(rule: str, ok):
    """Return a parser of numbers for which ``ok(value)`` holds ("must be a {rule}")."""

    def parse(text: str) -> float:
        value = number(text)
        if not ok(value):
            raise argparse.ArgumentTypeError(f"must be {rule}, got {text!r}")
        return value

    return parse


finite = _checked("a finite number", math.isfinite)
positive = _checked("a finite number > 0", lambda v: math.isfinite(v) and v > 0)
non_negative = _checked("a finite number >= 0", lambda v: math.isfinite(v) and v >= 0)
fraction = _checked("a number in (0, 1]", lambda v: 0 < v <= 1)


def float_range(low: float, high: float):
    """Return a parser of numbers in [low, high] (a cost bound: docs/reliability.md)."""
    return _checked(f"a number in [{low:g}, {high:g}]", lambda v: low <= v <= high)


def _integer(text: str, low: int) -> int:
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"must be an integer >= {low}, got {text!r}") from None
    if value < low:
        raise argparse.ArgumentTypeError(f"must be an integer >= {low}, got {text!r}")
    return value


def int_range(low: int, high: int):
    """Return a parser of integers in [low, high] (a cost bound: docs/reliability.md)."""

    def parse(text: str) -> int:
        value = _integer(text, low)
        if value > high:
            raise argparse.ArgumentTypeError(f"must be an integer in [{low}, {high}], got {text!r}")
        return value

    return parse


def hhc(text: str) -> dict:
    """Parse ``N:AMP_DEG:PHASE_DEG`` into one higher-harmonic pitch entry (validated later)."""
    parts = text.split(":")
    if len(parts) != 3:
        raise argparse.ArgumentTypeError(
            f"must be N:AMP_DEG:PHASE_DEG (e.g. 3:0.8:300, HART II's MN), got {text!r}"
        )
    try:
        n = int(parts[0])
    except ValueError:
        raise argparse.ArgumentTypeError(
            f"harmonic N must be an integer >= 2, got {parts[0]!r} in {text!r}"
        ) from None
    amp, phase = (finite(v) for v in parts[1:])
    return {"harmonic": n, "amplitude_deg": amp, "phase_deg": phase}


def floats(text: str, option: str) -> list[float]:
    """Parse one finite number or a comma-separated list; a bad one exits 2 naming ``option``."""
    from ._options import fail

    try:
        values = [float(v) for v in str(text).split(",")]  # an empty item is an error
    except ValueError:
        values = [math.nan]
    if not values or not all(math.isfinite(v) for v in values):
        fail(f"{option} must be a finite number or a comma-separated list of them, got {text!r}")
    return values
