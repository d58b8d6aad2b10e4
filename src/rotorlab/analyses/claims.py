"""The seed paper's forward-flight claims (its sections 4-5), checked against a study run.

Each claim is measured from ``results.json`` (never typed): the smart rotor (the study's
second rotor) against the baseline (its first), for every inflow the study ran.  Where a
claim is qualitative ("slightly", "almost unchanged") the band it is judged by is stated
with it.  A claim the study has no cases for is reported as not measured.

Each claim carries a short ``key`` (``out_of_plane_4rev``), the seed's statement (``claim``, ``seed``: its words and figures), the
seed's value (``seed_value``), ours (``measured``, ``values``), the ``unit`` and what the
number is (``meaning``: "smart / baseline", "smart minus baseline, deg"), the verdict
(``agrees``, judged by ``band``) and ``link``: where the explanation is, a path in the
project's documentation with its section anchor (the report lives in an output folder,
so it shows the reference as text).  ``measured`` reads each value with its unit
(``format_value``: a ratio "0.78x", a change "-14 %", a pair's parts named, "smart -0.212
1/s, baseline -0.387 1/s").

``distance`` says how far a claim is from its band, in units of the band (0 inside; ratios
on a log scale), the largest over the flights and inflows: summed over the claims it is
the joint misfit a design search ranks by (``claims_misfit``).
"""

from __future__ import annotations

import math


def _index(results: dict) -> tuple[list, dict]:
    rotors: list = []
    cases = {}
    for c in results["cases"]:
        if c["rotor"] not in rotors:
            rotors.append(c["rotor"])
        cases[(c["rotor"], round(c["advance_ratio"], 6), c["inflow"])] = c
    return rotors, cases


def _pairs(results, mu=None):
    """(label, baseline case, smart case) for every flight (or one mu) and inflow."""
    rotors, cases = _index(results)
    if len(rotors) < 2:
        return []
    base, smart = rotors[0], rotors[1]
    out = []
    for (rotor, m, inflow), c in sorted(cases.items(), key=lambda kv: (kv[0][1], kv[0][2])):
        if rotor != base or (mu is not None and abs(m - mu) > 1e-9):
            continue
        s = cases.get((smart, m, inflow))
        if s is not None:
            out.append((f"mu {m:.2f} {inflow}", c, s))
    return out


CLAIMS_DOC = "docs/study.md#the-seeds-claims-against-this-run"
LOADS_DOC = "docs/study.md#why-the-vibratory-load-claims-disagree"
DAMPING_DOC = "docs/study.md#damping-units"


def _claim(key, claim, seed, pairs, measure, judge, band, *, seed_value, unit, meaning, link,
           distance=None):  # fmt: skip
    """Measure one claim over ``pairs``; ``judge`` a :class:`_Band` gives its own distance."""
    distance = judge.distance if distance is None else distance
    about = {"key": key, "seed_value": seed_value, "unit": unit, "meaning": meaning,
             "link": link}  # fmt: skip
    if not pairs:
        return {"claim": claim, "seed": seed, "measured": "not measured (no cases)",
                "values": {}, "agrees": None, "band": band, "distance": None,
                **about}  # fmt: skip
    values = [(label, measure(b, s)) for label, b, s in pairs]
    agrees = all(judge(v) for _, v in values)
    return {
        "claim": claim,
        "seed": seed,
        "measured": "; ".join(f"{label}: {format_value(key, v)}" for label, v in values),
        "values": {label: v for label, v in values},
        "agrees": bool(agrees),
        "band": band,
        "distance": float(max(distance(v) for _, v in values)),
        **about,
    }


class _Band:
    """A claim's band ``lo .. hi``, each end closed or open, linear or on a log scale.

    One object judges a value (``band(v)``) and measures how far outside it lies
    (``distance``, in band widths), so the two cannot disagree.  A tuple of bands judges
    a tuple of values part by part, its distance the sum of the parts'.
    """

    def __init__(self, lo, hi, *, ratio=False, closed=(True, True)):
        self.lo, self.hi, self.ratio, self.closed = lo, hi, ratio, closed

    def __call__(self, v) -> bool:
        low = self.lo <= v if self.closed[0] else self.lo < v
        return bool(low and (v <= self.hi if self.closed[1] else v < self.hi))

    def distance(self, v) -> float:
        """Distance of ``v`` from the band in band widths (0 inside; ratios on a log scale)."""
        return _outside_ratio(v, self.lo, self.hi) if self.ratio else _outside(v, self.lo, self.hi)


class _Bands:
    """Bands for the parts of a tuple value: all must hold, distances add."""

    def __init__(self, *bands):
        self.bands = bands

    def __call__(self, v) -> bool:
        return all(b(x) for b, x in zip(self.bands, v, strict=True))

    def distance(self, v) -> float:
        """Sum of the parts' distances."""
        return sum(b.distance(x) for b, x in zip(self.bands, v, strict=True))


_OPEN = (False, False)


def _outside(v, lo, hi):
    """Distance of ``v`` from ``[lo, hi]`` in band widths (0 inside)."""
    return max(0.0, lo - v, v - hi) / (hi - lo)


def _outside_ratio(v, lo, hi):
    """Distance of the ratio ``v`` from ``[lo, hi]`` on a log scale, in band widths."""
    if not v > 0:
        return float("inf")
    return _outside(math.log(v), math.log(lo), math.log(hi))


def _damping_order(v):
    """Distance from ``first < second < 0``, relative to ``|first|``."""
    second, first = v
    ref = abs(first) or 1.0
    return (max(0.0, first - second) + max(0.0, second)) / ref


def claims_misfit(claims: list[dict]) -> float:
    """Return the joint misfit: the sum of the measured claims' ``distance``."""
    return float(sum(c["distance"] for c in claims if c["distance"] is not None))


# How each claim's number reads, with its unit: one (name, format) per part of the value
# (a pair is two parts, each named).  ``x`` after a ratio, ``%`` after a change.
SHOW = {
    "trim": ((None, "{:.2f} deg"),),
    "lag_mean": ((None, "{:+.0f} %"),),
    "flap_amplitude": ((None, "{:+.0f} %"),),
    "torsion": (("mean", "{:+.2f} deg"), ("amplitude", "{:+.1f} %")),
    "flap_phase": ((None, "{:+.1f} deg"),),
    "in_plane_4rev": ((None, "{:.2f}x"),),
    "out_of_plane_4rev": ((None, "{:.2f}x"),),
    "moments_4rev": ((None, "{:.2f}x"),),
    "damping_masses": (("smart", "{:.3f} 1/s"), ("baseline", "{:.3f} 1/s")),
    "damping_inflow": (("linear", "{:.3f} 1/s"), ("free wake", "{:.3f} 1/s")),
    "damping_free_wake": ((None, "{:.2f}x"),),
}


def format_value(key: str, v) -> str:
    """Return a claim's measured value as it reads: unit attached, each part of a pair named.

    ``format_value("out_of_plane_4rev", 0.784)`` is ``"0.78x"``, ``format_value("torsion",
    (0.247, -6.67))`` is ``"mean +0.25 deg, amplitude -6.7 %"``.  A key without a format
    (a claim added later) gives the plain number.
    """
    parts = v if isinstance(v, list | tuple) else [v]
    show = SHOW.get(key)
    if show is None or len(show) != len(parts):
        return _fmt(v)
    return ", ".join(("" if name is None else f"{name} ") + _number(form, x)
                     for (name, form), x in zip(show, parts, strict=True))  # fmt: skip


def _number(form, x):
    if not isinstance(x, int | float) or not math.isfinite(x):
        return str(x)
    return form.format(x)


def _fmt(v):
    if isinstance(v, list | tuple):
        return ", ".join(_fmt(x) for x in v)
    return f"{v:+.3g}" if isinstance(v, float) else str(v)


def _angle(deg):
    """Wrap to (-180, 180] deg."""
    return (deg + 180.0) % 360.0 - 180.0


def _pct(new, old):
    return 100.0 * (new - old) / abs(old) if old else float("nan")


def _least(case):
    return case["dampings"][0]["real_part_per_s"] if case.get("dampings") else None


def seed_claims(results: dict) -> list[dict]:
    """Return the claims table: claim, seed's words, measured numbers, agrees, judging band."""
    every = _pairs(results)
    high = _pairs(results, 0.25)
    with_damping = [p for p in every if p[1].get("dampings") and p[2].get("dampings")]
    out = [
        _claim(
            "trim",
            "Trim settings almost unchanged by the smart system",
            "trim settings almost unchanged (figs 5-6)",
            every,
            lambda b, s: max(
                abs(s["controls_deg"][k] - b["controls_deg"][k]) for k in b["controls_deg"]
            ),
            _Band(0.0, 0.5, closed=(True, False)),
            "largest control change < 0.5 deg",
            seed_value="about 0 deg",
            unit="deg",
            meaning="largest |smart - baseline| of the three controls, deg",
            link=CLAIMS_DOC,
        ),
        _claim(
            "lag_mean",
            "Mean tip lag deflection up about 30 % at mu = 0.25",
            "lag mean about +30 % (fig 8)",
            high,
            lambda b, s: _pct(
                abs(s["tip_summary"]["lag_mean_m"]), abs(b["tip_summary"]["lag_mean_m"])
            ),
            _Band(15.0, 45.0),
            "change of the mean tip lag magnitude in +15 .. +45 %",
            seed_value="+30 %",
            unit="%",
            meaning="|smart| / |baseline| - 1 of the mean tip lag, %",
            link=LOADS_DOC,
        ),
        _claim(
            "flap_amplitude",
            "Tip flap amplitude up about 30 % at mu = 0.25",
            "flap amplitude about +30 % (fig 8)",
            high,
            lambda b, s: _pct(
                s["tip_summary"]["flap_amplitude_m"], b["tip_summary"]["flap_amplitude_m"]
            ),
            _Band(15.0, 45.0),
            "change of the tip flap half peak-to-peak in +15 .. +45 %",
            seed_value="+30 %",
            unit="%",
            meaning="smart / baseline - 1 of the tip flap amplitude, %",
            link=LOADS_DOC,
        ),
        _claim(
            "torsion",
            "Torsion unchanged",
            "torsion response unchanged (figs 7-8)",
            every,
            lambda b, s: (
                s["tip_summary"]["twist_mean_deg"] - b["tip_summary"]["twist_mean_deg"],
                _pct(
                    s["tip_summary"]["twist_amplitude_deg"],
                    b["tip_summary"]["twist_amplitude_deg"],
                ),
            ),
            _Bands(_Band(-0.1, 0.1, closed=_OPEN), _Band(-10.0, 10.0, closed=_OPEN)),
            "tip twist mean within 0.1 deg and amplitude within 10 %",
            seed_value="mean 0 deg, amplitude 0 %",
            unit="deg, %",
            meaning="tip twist mean: smart - baseline, deg; amplitude: smart / baseline - 1, %",
            link=LOADS_DOC,
        ),
        _claim(
            "flap_phase",
            "No phase shift of the flap response",
            "no phase shift (figs 7-8)",
            every,
            lambda b, s: _angle(
                s["tip_summary"]["flap_1rev_phase_deg"] - b["tip_summary"]["flap_1rev_phase_deg"]
            ),
            _Band(-10.0, 10.0, closed=_OPEN),
            "1/rev tip flap phase within 10 deg",
            seed_value="0 deg",
            unit="deg",
            meaning="smart - baseline 1/rev tip flap phase, deg",
            link=CLAIMS_DOC,
        ),
        _claim(
            "in_plane_4rev",
            "In-plane 4/rev hub forces slightly reduced",
            "some reduction of the vibratory in-plane forces (figs 9-10)",
            every,
            lambda b, s: (
                s["hub_loads_nbrev"]["in_plane_force"] / b["hub_loads_nbrev"]["in_plane_force"]
            ),
            _Band(0.8, 1.0, ratio=True, closed=(True, False)),
            "smart / baseline in [0.8, 1.0)",
            seed_value="slightly below 1x",
            unit="ratio",
            meaning="smart / baseline 4/rev in-plane hub force",
            link=LOADS_DOC,
        ),
        _claim(
            "out_of_plane_4rev",
            "Out-of-plane 4/rev hub force about 4 times the baseline",
            "out-of-plane vibratory force four times the baseline (figs 9-10)",
            every,
            lambda b, s: (
                s["hub_loads_nbrev"]["out_of_plane_force"]
                / b["hub_loads_nbrev"]["out_of_plane_force"]
            ),
            _Band(3.0, 5.0, ratio=True),
            "smart / baseline in [3, 5]",
            seed_value="4x",
            unit="ratio",
            meaning="smart / baseline 4/rev out-of-plane hub force",
            link=LOADS_DOC,
        ),
        _claim(
            "moments_4rev",
            "4/rev hub moments only slightly changed",
            "vibratory hub moments only slightly influenced (figs 9-10)",
            every,
            lambda b, s: (
                s["hub_loads_nbrev"]["in_plane_moment"] / b["hub_loads_nbrev"]["in_plane_moment"]
            ),
            _Band(0.8, 1.25, ratio=True),
            "smart / baseline in [0.8, 1.25]",
            seed_value="about 1x",
            unit="ratio",
            meaning="smart / baseline 4/rev in-plane hub moment",
            link=LOADS_DOC,
        ),
        _claim(
            "damping_masses",
            "Masses slightly lower the lowest damping; everything stays stable",
            "slight decrease of the critical damping, far from the boundary (tables 1-2)",
            with_damping,
            lambda b, s: (_least(s), _least(b)),
            lambda v: v[1] < v[0] < 0,
            "least-damped real part (1/s): baseline < smart < 0",
            seed_value="smart closer to 0 than baseline, both < 0",
            unit="1/s",
            meaning="least-damped real part: smart, baseline",
            link=DAMPING_DOC,
            distance=_damping_order,
        ),
    ]
    rotors, cases = _index(results)
    lin_fw = []
    for rotor in rotors:
        for (r, m, inflow), c in sorted(cases.items()):
            f = cases.get((r, m, "free-wake"))
            if (r == rotor and inflow == "linear" and f is not None and c.get("dampings")
                    and f.get("dampings")):  # fmt: skip
                lin_fw.append((f"{rotor} mu {m:.2f}", c, f))
    out.append(
        _claim(
            "damping_inflow",
            "Linear inflow predicts lower dampings than the free wake",
            "linear inflow predicting lower values of damping (tables 1-2)",
            lin_fw,
            lambda lin, fw: (_least(lin), _least(fw)),
            lambda v: v[1] < v[0],
            "least-damped real part (1/s): linear closer to zero than free wake",
            seed_value="linear closer to 0 than free wake",
            unit="1/s",
            meaning="least-damped real part: linear, free wake",
            link=DAMPING_DOC,
            distance=_damping_order,
        )
    )
    out.append(
        _claim(
            "damping_free_wake",
            "The free wake roughly doubles the lowest damping",
            "tables 1-2, row 1: free wake / linear inflow "
            + ", ".join(f"{r:.2f}" for r in _seed_row1_ratios()),
            lin_fw,
            lambda lin, fw: _least(fw) / _least(lin),
            _Band(1.5, 3.0, ratio=True),
            "free wake / linear least-damped real part in [1.5, 3]",
            seed_value=f"{min(_seed_row1_ratios()):.2f}x .. {max(_seed_row1_ratios()):.2f}x",
            unit="ratio",
            meaning="free wake / linear least-damped real part, per rotor and flight",
            link=DAMPING_DOC,
        )
    )
    return out


def _seed_row1_ratios() -> list[float]:
    """Free wake / linear of the seed's least-damped row, per rotor and table."""
    from .seed_tables import SEED_DAMPING_TABLES

    return [t[("free-wake", role)][0] / t[("linear", role)][0]
            for t in SEED_DAMPING_TABLES.values() for role in ("baseline", "smart")]  # fmt: skip
