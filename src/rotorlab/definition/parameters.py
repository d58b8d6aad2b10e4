"""What a sweep parameter's path means: applied to copies of a rotor and a flight as dicts.

A path names a field of the rotor file (``point_masses.M.mass``, ``blade.flap_stiffness``
with a ``region`` of the blade table, ``@label`` for a second parameter on one field) or
of the flight (``flight.advance_ratio``); a parameter sets the field or, with ``scale``,
multiplies it (``rotorlab.definition.sweep`` documents the file format).  Pure dict
manipulation, used by the sweep file's validation (a path that names nothing fails when
the file is read) and by the sweep's cases.
"""

from __future__ import annotations

import json
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from .sweep import SweepDefinition


def expand_tied(sweep: SweepDefinition, params: dict) -> dict:
    """Add the ``also`` paths (same value) and ``tied`` paths (value at the same index)."""
    out = dict(params)
    for p in sweep.parameters:
        if p.path not in params:
            continue
        v = params[p.path]
        out.update({q: v for q in p.also})
        if p.tied:
            i = min(range(len(p.values)), key=lambda k: abs(p.values[k] - v))
            out.update({q: float(vals[i]) for q, vals in p.tied.items()})
    return out


def _blade_lists(blade: dict) -> list[str]:
    return [k for k, v in blade.items() if isinstance(v, list) and k != "stations"]


def _step_at(blade: dict, x: float) -> None:
    """Give the (linear) blade table a step station at ``x``: two equal rows to split."""
    st = blade["stations"]
    if x <= st[0] or x >= st[-1] or st.count(x) >= 2:
        return
    keys = _blade_lists(blade)
    if x in st:
        i = st.index(x)
        st.insert(i, x)
        for k in keys:
            blade[k].insert(i, blade[k][i])
        return
    i = next(j for j, s in enumerate(st) if s > x)
    w = (x - st[i - 1]) / (st[i] - st[i - 1])
    st[i:i] = [x, x]
    for k in keys:
        v = blade[k][i - 1] + w * (blade[k][i] - blade[k][i - 1])
        blade[k][i:i] = [v, v]


def _in_region(blade: dict, region) -> list[int]:
    """Return the table rows inside ``a < r <= b``.

    At a step (two rows at one station) ``a`` keeps its outboard row, ``b`` its inboard
    one; a region reaching past an end of the table includes the end row.
    """
    a, b = region
    st = blade["stations"]
    n = len(st)
    rows = []
    for i, x in enumerate(st):
        if x == a:
            inside = a <= st[0] or (i > 0 and st[i - 1] == a)
        elif x == b:
            inside = b >= st[-1] or (i + 1 < n and st[i + 1] == b)
        else:
            inside = a < x < b
        if inside:
            rows.append(i)
    return rows


def apply_parameters(
    rotor_dict: dict, flight_dict: dict, params: dict, specs: dict | None = None
) -> tuple[dict, dict]:
    """Set (or scale) each ``path`` in copies of the rotor and flight dicts.

    ``specs`` maps a path to its ``Parameter`` (``scale``, ``region``); a path without a
    spec is set (module docstring of ``rotorlab.definition.sweep``).
    """
    rotor = json.loads(json.dumps(rotor_dict))
    flight = dict(flight_dict)
    specs = specs or {}
    # Removals (a zero point mass) last, so other fields of that mass can still be set.
    removal = [k for k, v in params.items() if k.endswith(".mass") and v == 0
               and not getattr(specs.get(k), "scale", False)]  # fmt: skip
    ordered = [(k, v) for k, v in params.items() if k not in removal]
    ordered += [(k, params[k]) for k in removal]
    for path, value in ordered:
        spec = specs.get(path)
        scale = bool(spec is not None and spec.scale)
        region = spec.region if spec is not None else None
        keys = path.split("@", 1)[0].split(".")  # "@label": a second parameter on one field
        if keys[0] == "flight":
            if len(keys) != 2:
                raise ValueError(f"parameter {path}: flight paths are flight.<field>")
            flight[keys[1]] = flight[keys[1]] * value if scale else value
            continue
        if region is not None:
            blade = rotor.get("blade", {})
            if len(keys) != 2 or keys[1] not in _blade_lists(blade):
                raise ValueError(f"parameter {path}: a region needs a blade distribution "
                                 f"(have {_blade_lists(blade)})")  # fmt: skip
            if blade.get("interpolation", "linear") != "linear":
                raise ValueError(f"parameter {path}: a region needs interpolation = 'linear'")
            for x in region:
                _step_at(blade, x)
            field = blade[keys[1]]
            for i in _in_region(blade, region):
                field[i] = field[i] * value if scale else value
            continue
        node = rotor
        for i, key in enumerate(keys[:-1]):
            if isinstance(node, list):
                match = [item for item in node if item.get("name") == key]
                if not match:
                    names = [item.get("name") for item in node]
                    raise ValueError(f"parameter {path}: no item named {key!r} (have {names})")
                if keys[i + 1 :] == ["mass"] and value == 0 and not scale:
                    node.remove(match[0])  # a point mass of zero mass: no point mass
                    node = None
                    break
                node = match[0]
            elif isinstance(node, dict) and key in node:
                node = node[key]
            else:
                raise ValueError(f"parameter {path}: no field {key!r}")
        if node is None:
            continue
        last = keys[-1]
        if not isinstance(node, dict) or last not in node:
            raise ValueError(f"parameter {path}: no field {last!r}")
        old = node[last]
        if scale:
            node[last] = [x * value for x in old] if isinstance(old, list) else old * value
        else:
            node[last] = [value] * len(old) if isinstance(old, list) else value
    return rotor, flight


def parameter_specs(sweep: SweepDefinition) -> dict:
    """Map every swept path (``also`` ones included) to its parameter."""
    out = {}
    for p in sweep.parameters:
        out.update({q: p for q in [p.path, *p.also]})
    return out
