"""Property tests: hostile or extreme files and values on the command line.

The contract (docs/reliability.md): every ``rotorlab`` command given a rotor, C81, study or
sweep file on disk, or numbers on its command line, either exits 0 with finite numbers,
or exits 2 with a message that names the field, option or file, or (a solver that did
not converge) exits 3 saying so.  It never ends in a traceback and never runs past the
documented limits.  Hypothesis draws the inputs: mutations of the bundled files (values
replaced by extreme numbers, NaN, infinities, wrong types; keys removed or added;
``extends`` chains of files), broken C81 tables, and command-line numbers.
"""

from __future__ import annotations

import copy
import io
import json
import math
import os
import tomllib
from contextlib import redirect_stderr, redirect_stdout
from importlib import resources
from pathlib import Path

import numpy as np
import pytest
import tomli_w
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from rotorlab.cli import main

DATA = resources.files("rotorlab.data")
SMART = tomllib.loads((DATA / "rotors" / "bo105-smart.toml").read_text())
BASE = tomllib.loads((DATA / "rotors" / "bo105-baseline.toml").read_text())
STUDY = tomllib.loads((DATA / "studies" / "seed-forward-flight.toml").read_text())
SWEEP = tomllib.loads((DATA / "sweeps" / "smart-tip-mass.toml").read_text())

# Each example's budget: a command refused must be refused at once; one that runs must
# finish well inside the documented limits (the cheapest commands are used).
SETTINGS = settings(
    # ROTORLAB_PROPERTY_EXAMPLES=500 for a deeper search than CI's
    max_examples=int(os.environ.get("ROTORLAB_PROPERTY_EXAMPLES", "25")), deadline=20000,
    derandomize=True,
    suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow],
)  # fmt: skip


def run(argv) -> tuple[int, str, str]:
    """Run the CLI in-process: exit status, stdout, stderr (argparse's exit included)."""
    out, err = io.StringIO(), io.StringIO()
    with redirect_stdout(out), redirect_stderr(err):
        try:
            rc = main([str(a) for a in argv])
        except SystemExit as exc:  # argparse refuses an option value with exit 2
            rc = exc.code if isinstance(exc.code, int) else 2
    return rc, out.getvalue(), err.getvalue()


def _leaves(node, path=()):
    """Every scalar leaf of a TOML table: (path, value)."""
    if isinstance(node, dict):
        for k, v in node.items():
            yield from _leaves(v, (*path, k))
    elif isinstance(node, list):
        for i, v in enumerate(node):
            yield from _leaves(v, (*path, i))
    else:
        yield path, node


def _set(doc, path, value):
    node = doc
    for k in path[:-1]:
        node = node[k]
    node[path[-1]] = value


def _delete(doc, path):
    node = doc
    for k in path[:-1]:
        node = node[k]
    if isinstance(node, dict):
        del node[path[-1]]
    else:
        node.pop(path[-1])


HOSTILE_NUMBERS = st.one_of(
    st.sampled_from([0.0, -0.0, -1.0, 1e-300, 1e300, -1e300, math.nan, math.inf, -math.inf,
                     1e30, 1e9, 2**63, -(2**63)]),
    st.floats(allow_nan=True, allow_infinity=True, width=64),
    st.integers(min_value=-(2**62), max_value=2**62),
)  # fmt: skip
WRONG_TYPES = st.one_of(
    st.text(max_size=6), st.booleans(), st.lists(st.floats(-10, 10), max_size=3),
    st.dictionaries(st.text("abc", min_size=1, max_size=3), st.integers(), max_size=2),
)  # fmt: skip


@st.composite
def mutated(draw, doc):
    """Draw a copy of ``doc`` with one to three hostile changes, and what was changed."""
    doc = copy.deepcopy(doc)
    changes = []
    for _ in range(draw(st.integers(1, 3))):
        leaves = [p for p, _ in _leaves(doc) if p]
        if not leaves:  # everything removed already
            break
        kind = draw(st.sampled_from(["number", "type", "delete", "unknown", "short-list"]))
        path = draw(st.sampled_from(leaves))
        if kind == "number":
            _set(doc, path, draw(HOSTILE_NUMBERS))
        elif kind == "type":
            _set(doc, path, draw(WRONG_TYPES))
        elif kind == "delete":
            _delete(doc, path)
        elif kind == "unknown":
            parent = doc
            for k in path[:-1]:
                parent = parent[k]
            if isinstance(parent, dict):
                parent[draw(st.sampled_from(["colour", "speed", "Radius", "mass_"]))] = 1.0
        else:  # a spanwise list one entry short
            tables = [k for k, v in doc.get("blade", {}).items() if isinstance(v, list)]
            if tables:
                key = draw(st.sampled_from(tables))
                doc["blade"][key] = doc["blade"][key][:-1]
        changes.append((kind, path))
    return doc, changes


def _check(rc, out, err, what):
    """Assert the contract: 0 and finite, 2 with a message, or 3 saying it did not converge."""
    assert rc in (0, 2, 3), f"{what}: exit {rc}\n{err[-2000:]}"
    assert "Traceback" not in err, f"{what}: traceback\n{err[-3000:]}"
    if rc == 2:
        assert err.strip(), f"{what}: exit 2 without a message"
    if rc == 3:
        assert "converge" in err.lower(), f"{what}: exit 3 without saying why\n{err}"
    if rc == 0 and out.lstrip().startswith(("{", "[")):
        nums = [v for _, v in _leaves(json.loads(out)) if isinstance(v, float)]
        assert all(math.isfinite(v) for v in nums), f"{what}: non-finite numbers in the JSON"


def _write(path: Path, doc) -> Path:
    try:
        path.write_text(tomli_w.dumps(doc))
    except (TypeError, ValueError):  # not representable in TOML (e.g. a huge int): as text
        path.write_text(str(doc))
    return path


@SETTINGS
@given(case=mutated(SMART))
def test_mutated_rotor_files(tmp_path_factory, case):
    """``validate`` and ``modes`` on a mutated bundled rotor (it extends another file)."""
    doc, changes = case
    folder = tmp_path_factory.mktemp("rotor")
    (folder / "base.toml").write_text(tomli_w.dumps(BASE))
    doc = {**doc, "extends": "base.toml"}
    path = _write(folder / "rotor.toml", doc)
    rc, out, err = run(["validate", path])
    _check(rc, out, err, f"validate {changes}")
    if rc == 0:
        rc, out, err = run(["modes", path, "--json"])
        _check(rc, out, err, f"modes {changes}")


@SETTINGS
@given(case=mutated(BASE), top=mutated({"name": "top", "description": "x"}))
def test_extends_chains(tmp_path_factory, case, top):
    """A chain top -> middle -> bundled, hostile values at either level."""
    doc, changes = case
    folder = tmp_path_factory.mktemp("chain")
    middle = {k: v for k, v in doc.items() if k in ("name", "blade", "rotor", "point_masses")}
    middle["extends"] = "bo105-baseline"
    _write(folder / "middle.toml", middle)
    upper = {**top[0], "extends": "middle.toml"}
    path = _write(folder / "top.toml", upper)
    rc, out, err = run(["validate", path])
    _check(rc, out, err, f"chain {changes} / {top[1]}")


def _c81_text(tmp_path) -> str:
    from rotorlab.aero.c81 import write_c81

    alpha = np.linspace(-180.0, 180.0, 37)
    mach = np.array([0.0, 0.4, 0.8])
    cl = np.outer(np.sin(np.radians(2 * alpha)), np.ones(3))
    cd = 0.01 + 0.0 * cl
    cm = 0.0 * cl
    return write_c81(tmp_path / "ok.c81", "TEST", alpha, mach, cl, cd, cm).read_text()


@SETTINGS
@given(
    cut=st.floats(0.0, 1.0),
    junk=st.text(max_size=40),
    mode=st.sampled_from(["truncate", "junk-line", "garbage", "empty", "swap-numbers"]),
)
def test_broken_c81_tables(tmp_path_factory, cut, junk, mode):
    """A rotor whose airfoil is a broken C81 file: validated, never a traceback."""
    folder = tmp_path_factory.mktemp("c81")
    text = _c81_text(folder)
    lines = text.splitlines()
    if mode == "truncate":
        text = text[: int(cut * len(text))]
    elif mode == "junk-line":
        i = int(cut * (len(lines) - 1))
        lines[i] = junk
        text = "\n".join(lines)
    elif mode == "garbage":
        text = junk * 50
    elif mode == "empty":
        text = ""
    else:  # two numbers of a line exchanged with text
        i = 1 + int(cut * (len(lines) - 2))
        lines[i] = lines[i].replace(".", "x", 1)
        text = "\n".join(lines)
    (folder / "bad.c81").write_text(text)
    rotor = (
        'extends = "bo105-baseline"\nname = "c81-rotor"\n'
        '[airfoils.naca0015]\nkind = "c81"\npath = "bad.c81"\n'
    )
    path = folder / "rotor.toml"
    path.write_text(rotor)
    rc, out, err = run(["validate", path])
    _check(rc, out, err, f"c81 {mode}")
    if rc == 0:
        rc, out, err = run(["trim", path, "--mu", "0.1", "--shaft-deg", "2", "--thrust", "20000",
                            "--harmonics", "5", "--json"])  # fmt: skip
        _check(rc, out, err, f"trim with c81 {mode}")


NUMBER_TEXT = st.one_of(
    st.sampled_from(["nan", "inf", "-inf", "0", "-1", "1e300", "-1e-300", "1e6", "abc", ""]),
    st.floats(allow_nan=False, allow_infinity=False, width=32).map(repr),
    st.integers(-100, 10**6).map(str),
)


@SETTINGS
@given(
    option=st.sampled_from(["--omega", "--omega-fraction", "--collective-deg", "--n-modes",
                            "--n-flap", "--n-lag", "--n-torsion"]),
    value=NUMBER_TEXT,
)  # fmt: skip
def test_modes_command_line_values(option, value):
    """``modes`` with any number (or non-number) for one of its options."""
    rc, out, err = run(["modes", "bo105-baseline", option, value, "--json"])
    _check(rc, out, err, f"modes {option} {value}")
    if rc == 2:
        assert option in err or option.lstrip("-") in err, f"{option} {value}: {err}"


@SETTINGS
@given(
    option=st.sampled_from(["--thrust", "--roll-moment", "--pitch-moment", "--mu",
                            "--shaft-deg", "--harmonics"]),
    value=NUMBER_TEXT,
)  # fmt: skip
def test_trim_command_line_values(option, value):
    """``trim`` with any value for one option (a cheap, low-harmonics trim otherwise)."""
    argv = {"--mu": "0.1", "--shaft-deg": "2", "--thrust": "20000", "--harmonics": "5"}
    argv[option] = value
    args = [x for kv in argv.items() for x in kv]
    rc, out, err = run(["trim", "bo105-baseline", *args, "--json"])
    _check(rc, out, err, f"trim {option} {value}")
    if rc == 2:
        assert option in err or option.lstrip("-") in err, f"{option} {value}: {err}"


@SETTINGS
@given(case=mutated(STUDY))
def test_mutated_study_files(tmp_path_factory, case):
    """A mutated seed study file: a DefinitionError naming the problem, or a valid study."""
    doc, changes = case
    folder = tmp_path_factory.mktemp("study")
    path = _write(folder / "study.toml", doc)
    from rotorlab.definition.study import load_study
    from rotorlab.errors import DefinitionError

    try:
        load_study(path)
    except DefinitionError as exc:
        assert str(exc).strip(), changes
    except Exception as exc:  # anything else is a defect
        pytest.fail(f"{changes}: {type(exc).__name__}: {exc}")


@SETTINGS
@given(case=mutated(SWEEP))
def test_mutated_sweep_files(tmp_path_factory, case):
    """A mutated bundled sweep file: a DefinitionError naming the problem, or a valid sweep."""
    doc, changes = case
    folder = tmp_path_factory.mktemp("sweep")
    path = _write(folder / "sweep.toml", doc)
    from rotorlab.analyses.sweep import expand_cases
    from rotorlab.definition.sweep import load_sweep
    from rotorlab.errors import DefinitionError

    try:
        sweep, _ = load_sweep(path)
    except DefinitionError as exc:
        assert str(exc).strip(), changes
        return
    except Exception as exc:
        pytest.fail(f"{changes}: {type(exc).__name__}: {exc}")
    assert len(expand_cases(sweep)) >= 1
