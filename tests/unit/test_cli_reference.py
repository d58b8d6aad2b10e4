"""docs/commands.md is the output of scripts/cli_reference.py, and its examples parse."""

import shlex

import pytest
from scripts.cli_reference import DOC, EXAMPLES, commands, main, render

from rotorlab.cli import build_parser


def test_committed_page_is_the_scripts_output():
    # Out of date after an option changed: run python3 scripts/cli_reference.py.  argparse's
    # layout differs between Python versions (3.13 prints '-o, --output DIR'): the page is
    # written on CI's Python, 3.11.
    assert DOC.read_text() == render()
    assert main(["--check"]) == 0


def test_every_command_has_its_help_and_one_example():
    text = render()
    parser = build_parser()
    for name, (_, sub) in commands(parser).items():
        assert f"## rotorlab {name}\n" in text
        assert f"$ {EXAMPLES[name][0]}\n" in text
        assert sub.format_usage().split()[1:3] == ["rotorlab", name]


@pytest.mark.parametrize("name", sorted(EXAMPLES))
def test_example_is_a_valid_command_line(name):
    argv = shlex.split(EXAMPLES[name][0])
    assert argv[:2] == ["rotorlab", name]
    args = build_parser().parse_args(argv[1:])  # exits 2 on an unknown or bad option
    assert args.command == name


def test_check_reports_a_stale_page(tmp_path, monkeypatch, capsys):
    import scripts.cli_reference as ref

    stale = tmp_path / "commands.md"
    stale.write_text(render().replace("--n-modes", "--n-mode"))
    monkeypatch.setattr(ref, "DOC", stale)
    assert main(["--check"]) == 1
    assert "out of date" in capsys.readouterr().err
