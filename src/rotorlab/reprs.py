"""Short ``repr`` for result objects: what they hold, not every number in them.

A result's default dataclass ``repr`` printed whole arrays and the rotor definition
inside its model (a trim: 23 kB, a free-wake trim: 92 kB).  ``brief_repr`` shows each
field: numbers to 6 digits, short strings and flags as they are, small dicts and
sequences of numbers in full, an array as its shape (in full when it has at most six
entries), and any other object by its type and name.
"""

from __future__ import annotations

import dataclasses

import numpy as np

_SMALL = 6


def _brief(value, nested: bool = False) -> str:
    if value is None or isinstance(value, bool | int | np.integer):
        return repr(value)
    if isinstance(value, float | np.floating):
        return f"{float(value):.6g}"
    if isinstance(value, str):
        return repr(value) if len(value) <= 60 else repr(value[:57] + "...")
    if isinstance(value, np.ndarray):
        if value.size <= _SMALL:
            return np.array2string(value, precision=6, separator=", ")
        return f"<array {value.shape}>"
    if isinstance(value, dict):
        if nested or len(value) > _SMALL:
            return f"<dict of {len(value)}>"
        return "{" + ", ".join(f"{k!r}: {_brief(v, True)}" for k, v in value.items()) + "}"
    if isinstance(value, list | tuple):
        if nested or len(value) > _SMALL:
            return f"<{type(value).__name__} of {len(value)}>"
        return "[" + ", ".join(_brief(v, True) for v in value) + "]"
    name = getattr(value, "name", None)
    if not isinstance(name, str):  # a model: its rotor's name
        name = getattr(getattr(value, "rotor", None), "name", None)
    return f"<{type(value).__name__}{f' {name!r}' if isinstance(name, str) else ''}>"


def brief_repr(obj) -> str:
    """Return ``Type(field=value, ...)`` with each value in brief (module docstring)."""
    fields = [f for f in dataclasses.fields(obj) if f.repr]
    body = ", ".join(f"{f.name}={_brief(getattr(obj, f.name))}" for f in fields)
    return f"{type(obj).__name__}({body})"
