"""Command-line values and model checks: bad input is exit status 2 naming the option."""

import pytest

from rotorlab.cli import main

TRIM = ["trim", "bo105-baseline", "--mu", "0.25", "--shaft-deg", "4"]
PROPULSIVE = ["trim", "bo105-baseline", "--trim", "propulsive", "--mu", "0.2"]
STAB = ["stability", "bo105-baseline", "--mu", "0.1"]


def _exit_and_err(argv, capsys):
    """Run the command in-process; return its exit status and stderr."""
    try:
        code = main(argv)
    except SystemExit as exc:
        code = exc.code
    captured = capsys.readouterr()
    return code, captured.err, captured.out


@pytest.mark.parametrize(
    ("argv", "option"),
    [
        ([*TRIM, "--thrust", "inf"], "--thrust"),
        ([*TRIM, "--thrust", "-5"], "--thrust"),
        ([*TRIM, "--thrust", "25000", "--roll-moment", "nan"], "--roll-moment"),
        ([*TRIM, "--thrust", "25000", "--pitch-moment", "-inf"], "--pitch-moment"),
        ([*TRIM, "--thrust", "25000", "--harmonics", "0"], "--harmonics"),
        ([*TRIM, "--thrust", "25000", "--wake-step", "nan"], "--wake-step"),
        ([*PROPULSIVE, "--weight", "inf"], "--weight"),
        ([*PROPULSIVE, "--weight", "25000", "--flat-plate-area", "nan"], "--flat-plate-area"),
        ([*PROPULSIVE, "--weight", "25000", "--flat-plate-area", "-1"], "--flat-plate-area"),
        (["trim", "bo105-baseline", "--mu", "nan", "--thrust", "25000"], "--mu"),
        ([*STAB, "--thrust", "inf"], "--thrust"),
        ([*STAB, "--thrust", "25000", "--max-frequency", "nan"], "--max-frequency"),
        ([*STAB, "--thrust", "25000", "--n-modes", "-3"], "--n-modes"),
        (["stability", "bo105-baseline", "--mu", "0.1,nan", "--thrust", "25000"], "--mu"),
        ([*STAB, "--shaft-deg", "inf", "--thrust", "25000"], "--shaft-deg"),
        (["morph", "bo105-smart", "--thrust", "inf"], "--thrust"),
        (["morph", "bo105-smart", "--sma-force", "nan"], "--sma-force"),
        (["morph", "bo105-smart", "--mrf-factor", "2"], "--mrf-factor"),
        (["morph", "bo105-smart", "--tip-mass", "-1"], "--tip-mass"),
        (["morph", "bo105-smart", "--sma-ribbons", "0"], "--sma-ribbons"),
        (["modes", "bo105-baseline", "--n-flap", "0"], "--n-flap"),
        (["modes", "bo105-baseline", "--n-lag", "x"], "--n-lag"),
        (["modes", "bo105-baseline", "--collective-deg", "nan"], "--collective-deg"),
        (["modes", "bo105-baseline", "--collective-deg", "400"], "--collective-deg"),
        (["modes", "bo105-baseline", "--n-modes", "-3"], "--n-modes"),
        (["modes", "bo105-baseline", "--omega", "1e6"], "--omega"),
        (["modes", "bo105-baseline", "--omega-fraction", "1e4"], "--omega-fraction"),
        (["modes", "bo105-baseline", "--strain-rate-damping", "nan"], "--strain-rate-damping"),
        (["fanplot", "bo105-baseline", "--points", "1"], "--points"),
        (["fanplot", "bo105-baseline", "--max-fraction", "nan"], "--max-fraction"),
        (["study", "--workers", "0"], "--workers"),
        (["sweep", "smart-tip-mass", "--workers", "-1"], "--workers"),
        (["sweep", "smart-tip-mass", "--optimize", "0"], "--optimize"),
    ],
)
def test_bad_value_is_exit_2_naming_the_option(argv, option, capsys):
    code, err, out = _exit_and_err(argv, capsys)
    assert code == 2
    assert option in err and "Traceback" not in err
    assert out == ""  # no partial output


def test_fanplot_into_a_missing_folder_is_exit_2_and_writes_nothing(tmp_path, capsys):
    target = tmp_path / "missing" / "fan.png"
    code, err, _ = _exit_and_err(["fanplot", "bo105-baseline", "-o", str(target)], capsys)
    assert code == 2 and "--output" in err and "does not exist" in err
    code, err, _ = _exit_and_err(
        ["fanplot", "bo105-baseline", "-o", str(tmp_path / "f.png"), "--json", str(target)],
        capsys,
    )
    assert code == 2 and "--json" in err
    assert not list(tmp_path.iterdir())
