"""The generated blocks of docs/study.md (scripts/study_docs.py) on hand-made results."""

from __future__ import annotations

from pathlib import Path

import pytest
from scripts.study_docs import (
    BLOCKS,
    MarkerError,
    begin_marker,
    end_marker,
    main,
    render,
    replace_blocks,
)

from rotorlab.analyses.claims import seed_claims

DOC = Path(__file__).parents[2] / "docs" / "study.md"


def _case(rotor, inflow, mu, lag, fz, damping):
    return {
        "rotor": rotor, "advance_ratio": mu, "shaft_tilt_deg": 2.0, "inflow": inflow,
        "controls_deg": {"theta0": 6.0, "theta1c": 1.0, "theta1s": -4.0},
        "tip_summary": {"lag_mean_m": lag, "flap_amplitude_m": 0.04, "flap_mean_m": 0.0,
                        "flap_1rev_phase_deg": 10.0, "twist_mean_deg": -1.0,
                        "twist_amplitude_deg": 0.5},
        "hub_loads_nbrev": {"in_plane_force": 100.0, "out_of_plane_force": fz,
                           "in_plane_moment": 100.0},
        "dampings": [
            {"label": "lag", "frequency_per_rev": 3.5, "real_part_per_s": damping,
             "damping_ratio": 0.0025},
            {"label": "flap", "frequency_per_rev": 2.8, "real_part_per_s": -9.9,
             "damping_ratio": 0.08},
        ],
        "times_s": ({"trim": 0.5, "stability": 0.07} if inflow == "linear"
                    else {"free_wake_trim": 10.0, "stability": 0.07}),
        "free_wake": {"passes": 8} if inflow == "free-wake" else None,
    }  # fmt: skip


@pytest.fixture
def results():
    cases = [
        _case("base", "linear", 0.15, -0.020, 10.0, -0.39),
        _case("smart", "linear", 0.15, -0.026, 40.0, -0.21),
        _case("base", "free-wake", 0.15, -0.020, 700.0, -0.55),
        _case("smart", "free-wake", 0.15, -0.026, 2800.0, -0.32),
    ]
    for c in cases:
        if c["free_wake"] is None:
            del c["free_wake"]
    res = {"study": "hand-made", "cases": cases, "wall_time_s": 12.5, "workers": 2}
    res["seed_claims"] = seed_claims(res)
    return res


def _outside(text):
    """Return the lines outside the generated blocks, the marker lines included."""
    out, inside = [], False
    for line in text.split("\n"):
        if line.startswith("<!-- end generated:"):
            inside = False
        if not inside:
            out.append(line)
        if line.startswith("<!-- generated:"):
            inside = True
    return out


def _doc(names):
    lines = ["# Title", "", "prose before"]
    for name in names:
        lines += [begin_marker(name), "stale 1.23", end_marker(name), f"after {name}"]
    return "\n".join([*lines, "last line", ""])


def test_only_the_marked_blocks_change(results):
    """Every line outside the blocks, markers included, is kept; the stale text goes."""
    text = _doc(BLOCKS)
    new = replace_blocks(text, render(results))
    assert "stale 1.23" not in new
    assert _outside(new) == _outside(text)
    for name in BLOCKS:
        assert render(results)[name] in new
    assert replace_blocks(new, render(results)) == new  # rewriting is idempotent


def test_a_missing_marker_fails(results, tmp_path, capsys):
    """A document without one of the blocks' markers is an error that names the marker."""
    text = _doc(BLOCKS).replace(end_marker("damping") + "\n", "")
    with pytest.raises(MarkerError, match="end generated:damping"):
        replace_blocks(text, render(results))
    with pytest.raises(MarkerError, match="generated:claims"):
        replace_blocks(_doc(["damping"]), {"claims": "x"})
    # the command: a clear message and a non-zero exit, the document untouched
    import json

    (tmp_path / "results.json").write_text(json.dumps(results))
    doc = tmp_path / "study.md"
    doc.write_text(text)
    assert main([str(tmp_path / "results.json"), "--write", "--doc", str(doc)]) != 0
    assert "end generated:damping" in capsys.readouterr().err
    assert doc.read_text() == text


def test_claim_verdicts_and_numbers_are_rendered(results):
    """The verdict count, a claim's verdict and its per-case numbers appear."""
    blocks = render(results, command="the command", host={
        "cpu_count": 2, "load_average": [1.0, 1.5, 2.0], "platform": "some OS",
        "load_average_before": [0.5, 0.5, 0.5]})  # fmt: skip
    claims = blocks["claims"]
    four = next(x for x in claims.split("\n") if x.startswith("| Out-of-plane 4/rev"))
    assert "| agrees |" in four and "0.15 lin: 4" in four and "0.15 FW: 4" in four
    lag = next(x for x in claims.split("\n") if x.startswith("| Mean tip lag"))
    assert "not measured" in lag  # no mu = 0.25 cases
    n = sum(1 for c in results["seed_claims"] if c["agrees"] is True)
    assert f"**{n} of {len(results['seed_claims'])} claims agree**" in claims
    assert "\\|smart\\|" in claims  # a bar in a cell is escaped
    assert "-0.25 / -0.73 (lag 3.50/rev, -0.390 1/s)" in blocks["damping"]
    assert "the seed's table 1" in blocks["damping"]
    assert "| 700 | 70.0 |" in blocks["loads"]
    assert "`the command`" in blocks["times"] and "2 cores" in blocks["times"]
    assert "0.50, 0.50, 0.50 before the run and 1.00, 1.50, 2.00" in blocks["times"]
    assert "machine not recorded" in render(results)["times"]
    assert "1.00, 1.50, 2.00" in blocks["times"] and "| 8 |" in blocks["times"]


def test_the_study_docs_carry_every_marker():
    """docs/study.md has each block's markers once, in order, so --write can fill them."""
    text = DOC.read_text()
    for name in BLOCKS:
        lines = [x.strip() for x in text.split("\n")]
        assert lines.count(begin_marker(name)) == 1, name
        assert lines.count(end_marker(name)) == 1, name
        assert lines.index(begin_marker(name)) < lines.index(end_marker(name)), name
