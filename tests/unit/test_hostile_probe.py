"""Defects an independent probe of the command line found (325 hostile inputs), each fixed.

Each test states the input and what the contract (docs/reliability.md) wants: exit 2
naming the option, field or file before any work, and nothing on stdout.
"""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

from rotorlab.errors import DefinitionError
from tests.unit.test_cli_values import _exit_and_err


def _exit(argv, capsys):
    """Run the command in-process: exit status, stdout, stderr."""
    code, err, out = _exit_and_err(argv, capsys)
    return code, out, err


@pytest.mark.parametrize(
    ("argv", "option"),
    [
        # subnormal and near-subnormal numbers hung the trim (overflow in the inflow)
        (["trim", "bo105-baseline", "--mu", "0.2", "--harmonics", "5", "--thrust", "1e-300"],
         "--thrust"),
        (["trim", "bo105-baseline", "--mu", "1e-310", "--thrust", "2e4"], "--mu"),
        # and gave infinite frequencies in valid-looking JSON
        (["modes", "bo105-baseline", "--omega", "1e-310", "--json"], "--omega"),
        # a free wake of 2.6 TiB was attempted
        (["trim", "bo105-baseline", "--mu", "0.2", "--thrust", "2e4", "--inflow", "free-wake",
          "--wake-step", "0.001"], "--wake-step"),
        (["trim", "bo105-baseline", "--mu", "0.2", "--thrust", "2e4", "--inflow", "free-wake",
          "--wake-turns", "1e9"], "--wake-turns"),
    ],
)  # fmt: skip
def test_values_that_hung_or_overflowed_are_refused(argv, option, capsys):
    code, out, err = _exit(argv, capsys)
    assert code == 2 and out == "" and option in err


@pytest.mark.parametrize(
    ("argv", "needle"),
    [
        (["trim", "bo105-baseline", "--mu", "0.1", "--harmonics", "5", "--thrust", "2e4",
          "--plot", "/proc/rotorlab-x", "--json"], "--plot"),
        (["stability", "bo105-smart", "--mu", "0.1", "--thrust", "2e4", "--plot",
          "/proc/d"], "--plot"),
        (["fanplot", "bo105-smart", "--plot", "/proc/x"], "--plot /proc/x"),
    ],
)  # fmt: skip
def test_outputs_are_checked_before_any_work(argv, needle, capsys, tmp_path, monkeypatch):
    """The result used to be printed, then the plot failed with a traceback."""
    monkeypatch.chdir(tmp_path)
    code, out, err = _exit(argv, capsys)
    assert code == 2 and out == "" and needle in err and "Traceback" not in err
    assert not list(tmp_path.iterdir())  # nothing written


def test_a_plot_folder_that_is_a_file_is_refused(capsys, tmp_path):
    f = tmp_path / "taken"
    f.write_text("x")
    code, out, err = _exit(["morph", "bo105-smart", "--plot", str(f)], capsys)
    assert code == 2 and out == "" and "is a file" in err


@pytest.mark.skipif(not Path("/dev/full").exists(), reason="needs /dev/full")
def test_a_full_stdout_is_a_message_not_a_traceback():
    with open("/dev/full", "w") as full:
        run = subprocess.run([sys.executable, "-m", "rotorlab.cli", "list"], stdout=full,
                             stderr=subprocess.PIPE, text=True, timeout=60)  # fmt: skip
    assert run.returncode == 1 and "Traceback" not in run.stderr
    assert "cannot write the output" in run.stderr


def _sweep(tmp_path, body):
    from rotorlab.definition.sweep import load_sweep

    path = tmp_path / "s.toml"
    path.write_text('name = "s"\nrotor = "bo105-smart"\nanalyses = ["morph"]\n' + body)
    return lambda: load_sweep(path)


@pytest.mark.parametrize(
    ("body", "needle"),
    [
        # every case used to fail alone and the command exited 0
        ('[[parameters]]\npath = "point_masses.nonexistent.mass"\nvalues = [0.1]\n',
         "parameters[0].path"),
        # a region off the blade did nothing, silently
        ('[[parameters]]\npath = "blade.flap_stiffness"\nscale = true\nregion = [1.5, 2.0]\n'
         "values = [0.5]\n", "parameters[0].region"),
        # two values set on one field: which one won was not said
        ('[[parameters]]\npath = "point_masses.M.mass@a"\nvalues = [0.5]\n'
         '[[parameters]]\npath = "point_masses.M.mass@b"\nvalues = [0.7]\n',
         "only scale = true parameters may share a field"),
    ],
)  # fmt: skip
def test_sweep_parameters_that_name_nothing_are_refused_at_load(tmp_path, body, needle):
    with pytest.raises(DefinitionError) as err:
        _sweep(tmp_path, body)()
    assert needle in str(err.value)


def test_two_point_masses_of_one_name_are_refused(tmp_path):
    from rotorlab.definition import load_rotor

    f = tmp_path / "dup.toml"
    f.write_text('extends = "bo105-smart"\nname = "dup"\n[[point_masses]]\nname = "M"\n'
                 'mass = 1.0\n[[point_masses]]\nname = "M"\nmass = 2.0\n')  # fmt: skip
    with pytest.raises(DefinitionError) as err:
        load_rotor(f)
    assert "point_masses" in str(err.value) and str(f) in str(err.value)


def test_tiny_numbers_in_definitions_are_refused():
    from rotorlab.definition.flight import FlightCondition

    with pytest.raises(ValueError, match="at least 1e-12"):
        FlightCondition(advance_ratio=1e-300)
    assert FlightCondition(advance_ratio=0.0).advance_ratio == 0.0


def test_a_byte_order_mark_is_read_past(tmp_path):
    """A rotor file saved with a UTF-8 BOM was refused as an invalid statement."""
    from rotorlab.definition import load_rotor

    f = tmp_path / "bom.toml"
    f.write_bytes(b"\xef\xbb\xbf" + b'extends = "bo105-baseline"\nname = "bom"\n')
    assert load_rotor(f).name == "bom"


def test_an_empty_item_in_a_list_of_advance_ratios_is_refused(capsys):
    code, out, err = _exit(["stability", "bo105-baseline", "--mu", "0.1,", "--thrust", "2e4"],
                           capsys)  # fmt: skip
    assert code == 2 and out == "" and "--mu" in err
