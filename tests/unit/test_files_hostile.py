"""Hostile rotor, study, sweep and C81 files: a clear error naming the field and limit."""

import time

import numpy as np
import pytest

from rotorlab.aero.c81 import C81Error, read_c81, write_c81
from rotorlab.cli import main
from rotorlab.definition import load_rotor, loads_rotor
from rotorlab.definition.loader import (
    MAX_KEY_LENGTH,
    MAX_KEY_PARTS,
    MAX_NESTING,
    MAX_POINT_MASSES,
    MAX_PROBLEMS,
    MAX_STATIONS,
)
from rotorlab.definition.study import load_study
from rotorlab.definition.sweep import load_sweep
from rotorlab.errors import DefinitionError

BASE = 'extends = "bo105-baseline"\nname = "x"\n'


def _error(fn, *args, **kw) -> str:
    """Return the DefinitionError text of ``fn(*args)``; fail fast on anything else."""
    t = time.perf_counter()
    with pytest.raises(DefinitionError) as info:
        fn(*args, **kw)
    assert time.perf_counter() - t < 2.0
    return str(info.value)


def _c81(tmp_path, name="foil.c81"):
    alpha = np.linspace(-20.0, 20.0, 9)
    mach = np.array([0.0, 0.5, 0.9])
    cl = np.outer(np.radians(alpha) * 5.7, np.ones(3))
    cd = np.full_like(cl, 0.01)
    return write_c81(tmp_path / name, "FOIL", alpha, mach, cl, cd, np.zeros_like(cl))


def _c81_rotor(tmp_path, c81_path: str) -> str:
    rotor = tmp_path / "r.toml"
    rotor.write_text(BASE + f'[airfoils.naca0015]\nkind = "c81"\npath = "{c81_path}"\n')
    return str(rotor)


# --- C81 tables ------------------------------------------------------------------------
def test_good_c81_table_validates(tmp_path, capsys):
    _c81(tmp_path)
    assert main(["validate", _c81_rotor(tmp_path, "foil.c81")]) == 0
    assert capsys.readouterr().out.startswith("ok: x")


@pytest.mark.parametrize(
    "text, expected",
    [
        ("", "empty C81 file"),
        ("garbage\n", ":1:31: header count 1 of 6"),
        ("[rotor]\nname = 'not a table'\n", ":1:31: header count 1 of 6"),
    ],
)
def test_broken_c81_file_fails_validate(tmp_path, capsys, text, expected):
    (tmp_path / "foil.c81").write_text(text)
    assert main(["validate", _c81_rotor(tmp_path, "foil.c81")]) == 2
    captured = capsys.readouterr()
    assert captured.out == "" and "Traceback" not in captured.err
    assert "airfoils.naca0015.path" in captured.err and expected in captured.err


def _edit(path, line_no, old, new):
    lines = path.read_text().splitlines()
    assert old in lines[line_no - 1]
    lines[line_no - 1] = lines[line_no - 1].replace(old, new, 1)
    path.write_text("\n".join(lines) + "\n")


def test_c81_bad_number_names_line_and_column(tmp_path):
    path = _c81(tmp_path)
    _edit(path, 3, "-1.9897", "  abc  ")  # line 3: the lift table's first angle row
    with pytest.raises(C81Error, match=r"foil\.c81:3:8: 'abc' is not a finite number"):
        read_c81(path)


def test_c81_angles_and_mach_must_increase(tmp_path):
    path = _c81(tmp_path)
    _edit(path, 4, "-15.00", "-25.00")
    with pytest.raises(C81Error, match=r":4:1: the lift table's angles of attack must increase"):
        read_c81(path)
    path = _c81(tmp_path)
    _edit(path, 2, " 0.5000", " 0.0000")
    with pytest.raises(C81Error, match=r":2: the lift table's Mach numbers must increase"):
        read_c81(path)


def test_c81_table_sizes_must_match_the_header(tmp_path):
    path = _c81(tmp_path)
    lines = path.read_text().splitlines()
    path.write_text("\n".join(lines[:-1]) + "\n")  # the last moment row cut off
    with pytest.raises(C81Error, match=r"file ends inside the moment table's angle row 9"):
        read_c81(path)
    path.write_text("\n".join([*lines, lines[-1]]) + "\n")  # one row too many
    with pytest.raises(C81Error, match=r"text after the moment table"):
        read_c81(path)
    head = lines[0][:30] + " 3 1" + lines[0][34:]
    path.write_text("\n".join([head, *lines[1:]]) + "\n")
    with pytest.raises(C81Error, match=r":1:31: the lift table has 3 Mach numbers and 1 angles"):
        read_c81(path)


def test_c81_file_size_limit(tmp_path):
    path = _c81(tmp_path)
    with pytest.raises(C81Error, match=r"bytes; the limit is 100 bytes"):
        read_c81(path, max_bytes=100)


# --- hostile TOML ----------------------------------------------------------------------
def test_deeply_nested_array_is_refused_before_parsing(tmp_path):
    path = tmp_path / "deep.toml"
    path.write_text("x = " + "[" * 100_000 + "]" * 100_000 + "\n")
    msg = _error(load_rotor, path)
    assert f"brackets nested {MAX_NESTING + 1} deep; the limit is at most {MAX_NESTING}" in msg
    assert str(path) in msg and "line 1" in msg


def test_brackets_in_strings_and_comments_do_not_count(tmp_path):
    text = BASE + 'description = "' + "[" * 50 + '"  # ' + "{" * 50 + "\n"
    assert loads_rotor(text).name == "x"


def test_long_dotted_key_is_refused_before_parsing(tmp_path):
    path = tmp_path / "dots.toml"
    path.write_text("a" + ".a" * 50_000 + " = 1\n")
    msg = _error(load_rotor, path)
    assert f"a dotted key of {MAX_KEY_PARTS + 1}+ parts" in msg
    assert f"at most {MAX_KEY_PARTS} parts" in msg


def test_long_key_is_refused_and_not_echoed(tmp_path):
    path = tmp_path / "key.toml"
    path.write_text("a" * 1_000_000 + " = 1\n")
    msg = _error(load_rotor, path)
    assert "a key of 1000000 characters" in msg and f"the limit is {MAX_KEY_LENGTH}" in msg
    assert len(msg) < 500


def test_many_problems_are_capped(tmp_path):
    path = tmp_path / "tables.toml"
    path.write_text("".join(f"[t{i}]\n" for i in range(2_000)))
    msg = _error(load_rotor, path)
    assert f"more problems (the first {MAX_PROBLEMS} are listed)" in msg
    assert msg.count("\n") == MAX_PROBLEMS + 1


@pytest.mark.parametrize("kind", ["rotor", "study", "sweep"])
def test_file_size_limit(tmp_path, kind):
    path = tmp_path / "big.toml"
    path.write_text("# padding\n" * 110_000)  # 1.1 MB
    loader = {"rotor": load_rotor, "study": load_study, "sweep": load_sweep}[kind]
    msg = _error(loader, path)
    assert str(path) in msg and "the limit is 1048576 bytes" in msg


def test_too_many_stations(tmp_path):
    n = MAX_STATIONS + 1
    stations = ", ".join(f"{x:.6f}" for x in np.linspace(0.05, 1.0, n))
    msg = _error(loads_rotor, BASE + f"[blade]\nstations = [{stations}]\n")
    assert f"blade.stations: has {n} entries; the limit is {MAX_STATIONS}" in msg


def test_too_many_point_masses():
    n = MAX_POINT_MASSES + 1
    masses = "".join(
        f'[[point_masses]]\nname = "m{i}"\nmass = 0.1\nposition = 0.5\n' for i in range(n)
    )
    msg = _error(loads_rotor, BASE + masses)
    assert f"point_masses: has {n} entries; the limit is {MAX_POINT_MASSES}" in msg


def test_extends_cycle_names_the_limit(tmp_path):
    (tmp_path / "a.toml").write_text('extends = "b.toml"\n')
    (tmp_path / "b.toml").write_text('extends = "a.toml"\n')
    msg = _error(load_rotor, tmp_path / "a.toml")
    assert "extends" in msg and "deeper than the limit of 8" in msg


# --- paths inside files ----------------------------------------------------------------
def test_missing_extends_target_names_field_file_and_bundled(tmp_path):
    path = tmp_path / "r.toml"
    path.write_text('extends = "no-such-rotor.toml"\n')
    msg = _error(load_rotor, path)
    assert f"{path}: extends: got 'no-such-rotor.toml': no such rotor file" in msg
    assert "bo105-baseline" in msg


@pytest.mark.parametrize("target", ["../outside.toml", "ABSOLUTE"])
def test_extends_outside_the_folder_is_refused(tmp_path, target):
    (tmp_path / "outside.toml").write_text(BASE)
    (tmp_path / "sub").mkdir()
    target = str(tmp_path / "outside.toml") if target == "ABSOLUTE" else target
    path = tmp_path / "sub" / "r.toml"
    path.write_text(f'extends = "{target}"\n')
    msg = _error(load_rotor, path)
    assert f"{path}: extends: got {target[:20]!r}"[:-1] in msg
    assert "a rotor file named inside a file must be in that file's folder" in msg
    assert load_rotor(path, allow_outside=True).name == "x"
    assert main(["validate", str(path)]) == 2
    assert main(["validate", str(path), "--allow-outside-paths"]) == 0


def test_paths_inside_the_folder_and_bundled_names_are_allowed(tmp_path):
    (tmp_path / "sub").mkdir()
    (tmp_path / "sub" / "parent.toml").write_text(BASE)
    (tmp_path / "r.toml").write_text('extends = "sub/parent.toml"\nname = "y"\n')
    assert load_rotor(tmp_path / "r.toml").name == "y"
    # The user's own command-line path is explicit and may be anywhere.
    assert load_rotor(str(tmp_path / "sub" / ".." / "r.toml")).name == "y"


def test_c81_path_outside_the_folder_is_refused(tmp_path):
    _c81(tmp_path)
    (tmp_path / "sub").mkdir()
    msg = _error(load_rotor, _c81_rotor(tmp_path / "sub", "../foil.c81"))
    assert "airfoils.naca0015.path: got '../foil.c81': a C81 file named inside a file" in msg


def _study(folder, rotors):
    path = folder / "s.toml"
    listed = ", ".join(f'"{r}"' for r in rotors)
    path.write_text(
        f'name = "s"\nkind = "hover-morphing"\nhover_thrust = 1.0\nrotors = [{listed}]\n'
    )
    return path


def test_study_rotor_outside_the_folder_is_refused(tmp_path):
    (tmp_path / "outside.toml").write_text(BASE)
    (tmp_path / "sub").mkdir()
    path = _study(tmp_path / "sub", ["bo105-baseline", "../outside.toml"])
    msg = _error(load_study, path)
    assert f"{path}: rotors[1]: got '../outside.toml': a rotor file named inside a file" in msg
    study, _ = load_study(path, allow_outside=True)
    assert study.rotors[1] == "../outside.toml"


def test_study_rotors_of_the_same_name_are_refused(tmp_path):
    (tmp_path / "a.toml").write_text(BASE)
    (tmp_path / "b.toml").write_text(BASE)
    msg = _error(load_study, _study(tmp_path, ["a.toml", "b.toml"]))
    assert "rotors[1]: got 'b.toml': rotor name 'x' is also the name of rotors[0] ('a.toml')" in msg


def test_sweep_rotor_outside_the_folder_is_refused(tmp_path):
    (tmp_path / "sub").mkdir()
    path = tmp_path / "sub" / "w.toml"
    path.write_text(
        'name = "w"\nrotor = "/etc/passwd"\nanalyses = ["morph"]\n'
        '[[parameters]]\npath = "point_masses.M.mass"\nvalues = [1.0]\n'
    )
    msg = _error(load_sweep, path)
    assert "rotor: got '/etc/passwd': a rotor file named inside a file" in msg
