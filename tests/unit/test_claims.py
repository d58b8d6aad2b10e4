"""The seed-claims judging on hand-made results (what each band means)."""

from __future__ import annotations

from rotorlab.analyses.claims import seed_claims


def _case(rotor, lag, amp, fz, fip=100.0, mip=100.0, damping=-0.2, inflow="linear"):
    return {
        "rotor": rotor, "advance_ratio": 0.25, "inflow": inflow,
        "controls_deg": {"theta0": 6.0, "theta1c": 1.0, "theta1s": -4.0},
        "tip_summary": {"lag_mean_m": lag, "flap_amplitude_m": amp, "flap_mean_m": 0.0,
                        "flap_1rev_phase_deg": 179.0 if rotor == "s" else -179.0,
                        "twist_mean_deg": -1.0, "twist_amplitude_deg": 0.5},
        "hub_loads_nbrev": {"in_plane_force": fip, "out_of_plane_force": fz,
                           "in_plane_moment": mip},
        "dampings": [{"real_part_per_s": damping}],
    }  # fmt: skip


def _verdicts(cases):
    return {c["claim"]: c["agrees"] for c in seed_claims({"cases": cases})}


def test_seed_pattern_agrees_everywhere():
    """A run with exactly the seed's pattern agrees with every claim it has data for."""
    v = _verdicts([
        _case("b", -0.020, 0.040, 10.0, damping=-0.30),
        _case("s", -0.026, 0.052, 40.0, fip=90.0, mip=105.0, damping=-0.25),
        _case("b", -0.020, 0.040, 10.0, damping=-0.60, inflow="free-wake"),
        _case("s", -0.026, 0.052, 40.0, fip=90.0, mip=105.0, damping=-0.50, inflow="free-wake"),
    ])  # fmt: skip
    assert all(v.values()), v


def test_lag_is_judged_by_magnitude_and_phase_wraps():
    """A mean lag shrinking in magnitude is not "up 30 %"; phases wrap at 180 deg.

    -25 -> -20 mm is a smaller lag whatever the sign convention; phases 179 and -179 deg
    are 2 deg apart.
    """
    v = _verdicts([_case("b", -0.025, 0.04, 10.0), _case("s", -0.020, 0.04, 10.0)])
    assert v["Mean tip lag deflection up about 30 % at mu = 0.25"] is False
    assert v["No phase shift of the flap response"] is True
    assert v["Out-of-plane 4/rev hub force about 4 times the baseline"] is False
    assert v["Linear inflow predicts lower dampings than the free wake"] is None  # no FW cases


def test_every_claim_states_its_unit_meaning_and_explanation():
    """Each claim says the seed's value, the unit, what the number is and where it is explained."""
    claims = seed_claims({"cases": [_case("b", -0.02, 0.04, 10.0), _case("s", -0.02, 0.04, 10.0)]})
    assert len(claims) == 11
    for c in claims:
        assert c["seed_value"] and c["unit"] and c["meaning"], c["claim"]
        assert c["link"].startswith("docs/study.md#"), c["claim"]
    units = {c["claim"]: c["unit"] for c in claims}
    assert units["Out-of-plane 4/rev hub force about 4 times the baseline"] == "ratio"
    assert units["Tip flap amplitude up about 30 % at mu = 0.25"] == "%"
    assert units["No phase shift of the flap response"] == "deg"


def test_claim_links_name_sections_of_the_study_docs():
    """The anchors are those of docs/study.md's headings (GitHub's slugs)."""
    import re
    from pathlib import Path

    doc = Path(__file__).parents[2] / "docs" / "study.md"
    slugs = {
        re.sub(r"[^a-z0-9 -]", "", h.lower()).replace(" ", "-")
        for h in re.findall(r"^#+ (.+)$", doc.read_text(), flags=re.M)
    }
    claims = seed_claims({"cases": [_case("b", -0.02, 0.04, 10.0), _case("s", -0.02, 0.04, 10.0)]})
    for c in claims:
        assert c["link"].split("#", 1)[1] in slugs, c["link"]


def test_distance_is_zero_exactly_where_a_claim_agrees():
    """The joint misfit's terms vanish on agreement and grow outside the band.

    The seed's pattern (every claim agrees) has misfit 0; a run whose only change is an
    out-of-plane ratio of 1 instead of 4 has that one claim disagree, at the distance the
    log-scale band gives in closed form, ``ln(3 / 1) / ln(5 / 3)`` = 2.15 band widths.
    """
    import math

    from rotorlab.analyses.claims import claims_misfit

    seed_like = [_case("b", -0.020, 0.040, 10.0, damping=-0.30),
                 _case("s", -0.026, 0.052, 40.0, fip=90.0, mip=105.0, damping=-0.25)]  # fmt: skip
    claims = seed_claims({"cases": seed_like})
    assert claims_misfit(claims) == 0.0
    assert all(c["distance"] == 0.0 for c in claims if c["agrees"])
    flat = [seed_like[0], _case("s", -0.026, 0.052, 10.0, fip=90.0, mip=105.0, damping=-0.25)]
    claims = {c["key"]: c for c in seed_claims({"cases": flat})}
    oop = claims["out_of_plane_4rev"]
    assert oop["agrees"] is False
    assert math.isclose(oop["distance"], math.log(3.0) / math.log(5.0 / 3.0), rel_tol=1e-12)
    assert claims_misfit(list(claims.values())) == oop["distance"]
    # A damping order reversed (the masses add damping) is a positive distance.
    rev = [seed_like[0], _case("s", -0.026, 0.052, 40.0, fip=90.0, mip=105.0, damping=-0.45)]
    dm = {c["key"]: c for c in seed_claims({"cases": rev})}["damping_masses"]
    assert dm["agrees"] is False and math.isclose(dm["distance"], 0.15 / 0.30)


def test_free_wake_doubling_is_judged_apart_from_the_order():
    """Linear below the free wake is one claim; the free wake about doubling it another.

    The seed's row 1 gives free wake / linear 2.1-2.3; a ratio of 1.2 keeps the order
    (linear closer to zero) but is not "roughly double".
    """
    v = _verdicts([
        _case("b", -0.020, 0.040, 10.0, damping=-0.30),
        _case("s", -0.026, 0.052, 40.0, damping=-0.25),
        _case("b", -0.020, 0.040, 10.0, damping=-0.36, inflow="free-wake"),
        _case("s", -0.026, 0.052, 40.0, damping=-0.30, inflow="free-wake"),
    ])  # fmt: skip
    assert v["Linear inflow predicts lower dampings than the free wake"] is True
    assert v["The free wake roughly doubles the lowest damping"] is False


def test_every_measured_value_reads_with_its_unit():
    """Each per-case value of ``measured`` carries its unit; a pair names both of its parts.

    The seed's pattern at mu 0.25: an out-of-plane ratio of 40/10 reads "4.00x", the lag
    change of -20 -> -26 mm "+30 %", the damping pair "smart -0.250 1/s, baseline
    -0.300 1/s" (not a bare "+4", "+30" or "-0.25, -0.3").
    """
    from rotorlab.analyses.claims import SHOW, format_value

    cases = [
        _case("b", -0.020, 0.040, 10.0, damping=-0.30),
        _case("s", -0.026, 0.052, 40.0, fip=90.0, mip=105.0, damping=-0.25),
        _case("b", -0.020, 0.040, 10.0, damping=-0.60, inflow="free-wake"),
        _case("s", -0.026, 0.052, 40.0, fip=90.0, mip=105.0, damping=-0.50, inflow="free-wake"),
    ]  # fmt: skip
    claims = {c["key"]: c for c in seed_claims({"cases": cases})}
    assert set(claims) == set(SHOW)
    for key, c in claims.items():
        for part in c["measured"].split("; "):
            _, _, value = part.partition(": ")
            assert value.endswith(("x", " %", " deg", " 1/s")), (key, part)
    assert "mu 0.25 linear: 4.00x" in claims["out_of_plane_4rev"]["measured"]
    assert "mu 0.25 linear: +30 %" in claims["lag_mean"]["measured"]
    assert "mu 0.25 linear: smart -0.250 1/s, baseline -0.300 1/s" in (
        claims["damping_masses"]["measured"])
    assert format_value("torsion", [0.247, -6.67]) == "mean +0.25 deg, amplitude -6.7 %"
    assert format_value("damping_free_wake", 2.0) == "2.00x"
    assert format_value("a later claim", 0.5) == "+0.5"  # no format: the plain number
