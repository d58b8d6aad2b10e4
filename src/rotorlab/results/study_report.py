"""Study outputs from ``results.json``: CSV tables, the seed's figures and ``report.html``.

Everything here reads the results dict only (never the solvers), so a report can be
rebuilt from a stored ``results.json`` (``write_outputs``).  The HTML page is
self-contained: images are embedded as base64 PNG, there are no scripts or styles from
the network, and one inline script records whether every image decoded (the browser
test reads it).
"""

from __future__ import annotations

import base64
import csv
import html
import json
import math
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

from ..analyses.seed_tables import SEED_TABLE_NUMBER, seed_dampings
from . import validation_report

_COLORS = {0: "tab:blue", 1: "tab:red", 2: "tab:green", 3: "tab:purple"}
_STYLES = {"linear": "-", "free-wake": "--"}


def _flights(results):
    seen = []
    for c in results["cases"]:
        key = (c["advance_ratio"], c["shaft_tilt_deg"])
        if key not in seen:
            seen.append(key)
    return sorted(seen)


def _rotor_names(results):
    names = []
    for c in results["cases"]:
        if c["rotor"] not in names:
            names.append(c["rotor"])
    return names


def _cases_at(results, mu):
    return [c for c in results["cases"] if abs(c["advance_ratio"] - mu) < 1e-9]


def _label(c):
    return f"{c['rotor']} ({c['inflow']})"


# The claims' columns, in the report's order (``seed_claims.csv`` carries the same).
CLAIM_COLUMNS = ("claim", "seed", "seed_value", "measured", "unit", "meaning", "band",
                 "agrees", "link")  # fmt: skip


# --- CSV ---------------------------------------------------------------------------------
def write_csv(results: dict, folder: Path) -> list[Path]:
    """Write the tables of a study as CSV (one row per case; units in the headers)."""
    folder.mkdir(parents=True, exist_ok=True)
    paths = []
    if results["kind"] == "hover-morphing":
        seed = {d["rotor"]: d for d in results.get("seed_section2", [])}
        rows = [
            {
                "rotor": c["rotor"],
                "delta_theta_deg": c["delta_theta_deg"],
                "requirement_deg": c["requirement_deg"],
                "tip_flap_actuated_m": c["tip_flap_actuated_m"],
                "tip_flap_non_actuated_m": c["tip_flap_non_actuated_m"],
                "collective_actuated_deg": c["collective_deg"]["actuated"],
                **({"seed_delta_theta_deg": seed.get(c["rotor"], {}).get("seed_delta_theta_deg"),
                    "seed_statement": seed.get(c["rotor"], {}).get("seed_statement", "")}
                   if seed else {}),
            }
            for c in results["cases"]
        ]  # fmt: skip
        paths.append(_write_rows(folder / "morphing.csv", rows))
        return paths
    controls, loads, damp, tips = [], [], [], []
    for c in results["cases"]:
        key = {"rotor": c["rotor"], "advance_ratio": c["advance_ratio"], "inflow": c["inflow"]}
        controls.append({**key, **{f"{k}_deg": v for k, v in c["controls_deg"].items()},
                         "thrust_N": c["thrust_N"]})  # fmt: skip
        hl = c["hub_loads_nbrev"]
        loads.append({**key, "Fx_N": hl["Fx"], "Fy_N": hl["Fy"], "Fz_N": hl["Fz"],
                      "Mx_Nm": hl["Mx"], "My_Nm": hl["My"], "Mz_Nm": hl["Mz"],
                      "in_plane_force_N": hl["in_plane_force"],
                      "out_of_plane_force_N": hl["out_of_plane_force"]})  # fmt: skip
        for i, m in enumerate(c.get("dampings", []), 1):
            damp.append({**key, "rank": i, "mode": m["label"],
                         "frequency_per_rev": m["frequency_per_rev"],
                         "real_part_per_s": m["real_part_per_s"],
                         "damping_ratio": m["damping_ratio"]})  # fmt: skip
        t = c["tip_deflection"]
        for k in range(len(t["psi_deg"])):
            tips.append({**key, "psi_deg": t["psi_deg"][k], "v_m": t["v_m"][k],
                         "w_m": t["w_m"][k], "phi_deg": t["phi_deg"][k]})  # fmt: skip
    paths.append(_write_rows(folder / "controls.csv", controls))
    paths.append(_write_rows(folder / "hub_loads_nbrev.csv", loads))
    if damp:
        paths.append(_write_rows(folder / "dampings.csv", damp))
    paths.append(_write_rows(folder / "tip_deflections.csv", tips))
    if "seed_claims" in results:  # only a study that declares the seed's claims
        paths.append(_write_rows(folder / "seed_claims.csv", [
            {k: c.get(k, "") for k in CLAIM_COLUMNS} for c in results["seed_claims"]
        ]))  # fmt: skip
    return paths


def _write_rows(path: Path, rows: list[dict]) -> Path:
    with path.open("w", newline="", encoding="utf-8") as f:
        if rows:
            w = csv.DictWriter(f, fieldnames=list(rows[0]))
            w.writeheader()
            w.writerows(rows)
    return path


# --- figures -----------------------------------------------------------------------------
def _style(results, c):
    return _COLORS[_rotor_names(results).index(c["rotor"]) % 4], _STYLES.get(c["inflow"], ":")


def _property_axis(ax, values) -> None:
    """Scale a blade-property axis so that its numbers read plainly.

    Linear unless the property spans more than a factor of 30 (then logarithmic); either
    way the ticks are plain numbers ("6", "2e+04" at most), never "6x10^0".
    """
    from matplotlib import ticker

    v = np.concatenate([np.asarray(x, dtype=float) for x in values])
    v = v[np.isfinite(v) & (v > 0)]
    if v.size and v.max() / v.min() > 30.0:
        ax.set_yscale("log")
        ax.yaxis.set_major_locator(ticker.LogLocator(subs=(1.0, 2.0, 5.0)))
        ax.yaxis.set_minor_formatter(ticker.NullFormatter())
        ax.yaxis.set_major_formatter(ticker.FuncFormatter(lambda y, _: f"{y:.3g}"))
    else:
        ax.set_ylim(0.0, (v.max() if v.size else 1.0) * 1.12)


def _mass_labels(masses, R):
    """Return (x, text, row) of the point-mass labels, rows stepped where labels would touch."""
    out, last_x, row = [], -1.0, 0
    for m in sorted(masses, key=lambda m: m["r_m"]):
        x = m["r_m"] / R
        row = row + 1 if x - last_x < 0.06 else 0
        out.append((x, m["name"], row))
        last_x = x
    return out


def figure_rotors(results: dict, path: Path) -> Path:
    """Blade properties of the study's rotors along the span; point masses marked.

    The first rotor solid and wide, the others dashed and narrower on top, so that a
    property two rotors share shows both lines.  Each point mass is a dotted line named at
    the top of the mass panel (its mass in the figure's footnote).
    """
    props = [("mass_per_length_kg_m", "mass / length, kg/m", 1.0),
             ("flap_stiffness_N_m2", "flap EI, kN m$^2$", 1e-3),
             ("lag_stiffness_N_m2", "lag EI, kN m$^2$", 1e-3),
             ("torsional_stiffness_N_m2", "torsion GJ, kN m$^2$", 1e-3)]  # fmt: skip
    dashes = ["-", "--", ":", "-."]
    fig, axes = plt.subplots(2, 2, figsize=(9, 5.8), sharex=True, constrained_layout=True)
    notes = []
    for ax, (key, label, scale) in zip(axes.flat, props, strict=True):
        for k, rp in enumerate(results["rotors"]):
            x = np.asarray(rp["r_m"]) / rp["radius_m"]
            ax.plot(x, np.asarray(rp[key]) * scale, color=_COLORS[k % 4], ls=dashes[k % 4],
                    lw=2.6 if k == 0 else 1.3, zorder=2 + k, label=rp["name"])  # fmt: skip
        _property_axis(ax, [np.asarray(rp[key]) * scale for rp in results["rotors"]])
        ax.set_ylabel(label)
        ax.grid(alpha=0.3)
    for k, rp in enumerate(results["rotors"]):
        R = rp["radius_m"]
        for z in rp["mrf_zones"]:
            axes[0, 1].axvspan(z["start_m"] / R, z["end_m"] / R, color="0.85", zorder=0)
        for ax in axes.flat:
            for m in rp["point_masses"]:
                ax.axvline(m["r_m"] / R, color=_COLORS[k % 4], ls=":", lw=0.8, zorder=1)
        for x, name, row in _mass_labels(rp["point_masses"], R):
            axes[0, 0].annotate(name, (x, 1.0), xycoords=("data", "axes fraction"),
                                xytext=(-2, -3 - 9 * row), textcoords="offset points",
                                fontsize=7, va="top", ha="right", color=_COLORS[k % 4])  # fmt: skip
        if rp["point_masses"]:
            notes.append(f"{rp['name']}: " + ", ".join(
                f"{m['name']} {m['mass_kg']:.2f} kg at {m['r_m'] / R:.2f} R"
                for m in rp["point_masses"]))  # fmt: skip
    for ax in axes[1]:
        ax.set_xlabel("r / R")
    axes[0, 0].legend(fontsize=7, loc="lower left")
    fig.suptitle("Blade properties (point masses dotted, MRF zone shaded)", fontsize=9)
    if notes:
        fig.text(0.5, 0.0, "point masses: " + "; ".join(notes), ha="center", va="bottom",
                 fontsize=7)  # fmt: skip
        fig.get_layout_engine().set(rect=(0, 0.04, 1, 0.96))
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def figure_controls(results: dict, mu: float, path: Path) -> Path:
    """Trim controls, grouped bars (the seed's figs 5-6)."""
    cases = _cases_at(results, mu)
    keys = ["theta0", "theta1c", "theta1s"]
    fig, ax = plt.subplots(figsize=(6.5, 4.2), constrained_layout=True)
    width = 0.8 / max(len(cases), 1)
    for i, c in enumerate(cases):
        color, ls = _style(results, c)
        vals = [c["controls_deg"][k] for k in keys]
        pos = np.arange(3) + (i - (len(cases) - 1) / 2) * width
        ax.bar(pos, vals, width, color=color, alpha=1.0 if ls == "-" else 0.5,
               hatch=None if ls == "-" else "//", edgecolor="k", lw=0.4, label=_label(c))  # fmt: skip
    ax.set_xticks(range(3), [r"$\theta_0$", r"$\theta_{1c}$", r"$\theta_{1s}$"])
    ax.axhline(0, color="k", lw=0.6)
    ax.set_ylabel("pitch control, deg")
    ax.set_title(f"Trim controls, mu = {mu:.2f}", fontsize=9)
    fig.legend(*ax.get_legend_handles_labels(), loc="outside lower center", fontsize=7,
               ncol=min(2, max(len(cases), 1)))  # fmt: skip
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def figure_tips(results: dict, mu: float, path: Path) -> Path:
    """Tip flap, lag and twist over azimuth (the seed's figs 7-8)."""
    cases = _cases_at(results, mu)
    fig, axes = plt.subplots(3, 1, figsize=(6.5, 6.5), sharex=True, constrained_layout=True)
    for c in cases:
        color, ls = _style(results, c)
        t = c["tip_deflection"]
        for ax, key in zip(axes, ("w_m", "v_m", "phi_deg"), strict=True):
            ax.plot(t["psi_deg"], t[key], color=color, ls=ls, label=_label(c))
    for ax, lab in zip(axes, ("tip flap w, m", "tip lag v, m", "tip twist, deg"), strict=True):
        ax.set_ylabel(lab)
        ax.grid(alpha=0.3)
    axes[-1].set_xlabel("azimuth, deg")
    axes[-1].set_xticks(range(0, 361, 45))
    fig.legend(*axes[0].get_legend_handles_labels(), loc="outside lower center", fontsize=7,
               ncol=2)  # below the curves, which span every azimuth
    axes[0].set_title(f"Tip deflections, mu = {mu:.2f}", fontsize=9)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def figure_hub_loads(results: dict, mu: float, path: Path) -> Path:
    """4/rev hub force and moment amplitudes (the seed's figs 9-10)."""
    cases = _cases_at(results, mu)
    fig, axes = plt.subplots(1, 2, figsize=(9, 4.0), constrained_layout=True)
    width = 0.8 / max(len(cases), 1)
    for ax, keys, unit in ((axes[0], ("Fx", "Fy", "Fz"), "N"),
                           (axes[1], ("Mx", "My", "Mz"), "N m")):  # fmt: skip
        for i, c in enumerate(cases):
            color, ls = _style(results, c)
            pos = np.arange(3) + (i - (len(cases) - 1) / 2) * width
            ax.bar(pos, [c["hub_loads_nbrev"][k] for k in keys], width, color=color,
                   alpha=1.0 if ls == "-" else 0.5, hatch=None if ls == "-" else "//",
                   edgecolor="k", lw=0.4, label=_label(c))  # fmt: skip
        ax.set_xticks(range(3), keys)
        ax.set_ylabel(f"4/rev amplitude, {unit}")
    # below both panels, where no bar is (inside, it covered one)
    fig.legend(*axes[0].get_legend_handles_labels(), loc="outside lower center", fontsize=7,
               ncol=min(4, max(len(cases), 1)))  # fmt: skip
    fig.suptitle(f"4/rev hub loads, mu = {mu:.2f}", fontsize=9)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def figure_morphing(results: dict, path: Path) -> Path:
    """Delta theta of each configuration against the 5 deg requirement."""
    cases = results["cases"]
    fig, ax = plt.subplots(figsize=(6.5, 3.6), constrained_layout=True)
    names = [c["rotor"] for c in cases]
    vals = [c["delta_theta_deg"] for c in cases]
    ax.barh(names, vals, color="tab:blue")
    if cases:
        ax.axvline(-cases[0]["requirement_deg"], color="tab:red", ls="--", label="requirement")
    ax.set_xlabel(r"$\Delta\theta$ mean tip slope change, deg (negative: anhedral)")
    ax.legend(fontsize=7)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def write_figures(results: dict, folder: Path) -> list[Path]:
    """Draw every figure of the study into ``folder``."""
    folder.mkdir(parents=True, exist_ok=True)
    paths = [figure_rotors(results, folder / "rotors.png")]
    if results["kind"] == "hover-morphing":
        return [*paths, figure_morphing(results, folder / "morphing.png")]
    for mu, _ in _flights(results):
        tag = f"mu{mu:.2f}"
        paths += [
            figure_controls(results, mu, folder / f"controls_{tag}.png"),
            figure_tips(results, mu, folder / f"tip_deflections_{tag}.png"),
            figure_hub_loads(results, mu, folder / f"hub_loads_nbrev_{tag}.png"),
        ]
    if validation_report.validation_cases(results):
        paths += validation_report.write_figures(results, folder)
    return paths


# --- HTML --------------------------------------------------------------------------------
_CSS = """
body{font-family:sans-serif;max-width:1000px;margin:2em auto;color:#222;line-height:1.4}
h1{font-size:1.5em} h2{font-size:1.2em;border-bottom:1px solid #ccc;margin-top:2em}
table{border-collapse:collapse;margin:1em 0;font-size:0.85em}
td,th{border:1px solid #bbb;padding:3px 7px;text-align:right}
th{background:#eee} td.l,th.l{text-align:left}
small{color:#555} .v{white-space:nowrap} .yes{background:#dfd} .no{background:#fdd} .na{background:#eee}
figure{margin:1em 0} figcaption{font-size:0.9em;color:#444}
img{max-width:100%}
"""

_CHECK = """
<script>
window.addEventListener('load', function () {
  var imgs = document.images, ok = 0;
  for (var i = 0; i < imgs.length; i++) {
    if (imgs[i].complete && imgs[i].naturalWidth > 0) { ok++; }
  }
  document.body.setAttribute('data-images', ok + '/' + imgs.length);
});
</script>
"""


def _img(path: Path, caption: str) -> str:
    data = base64.b64encode(path.read_bytes()).decode("ascii")
    return (
        f'<figure><img alt="{html.escape(path.stem)}" src="data:image/png;base64,{data}">'
        f"<figcaption>{html.escape(caption)}</figcaption></figure>"
    )


def _table(header, rows, left=1) -> str:
    h = "".join(
        f'<th class="{"l" if i < left else ""}">{html.escape(str(x))}</th>'
        for i, x in enumerate(header)
    )
    body = "".join(
        "<tr>"
        + "".join(
            f'<td class="{"l" if i < left else ""}">{html.escape(_cell(x))}</td>'
            for i, x in enumerate(r)
        )
        + "</tr>"
        for r in rows
    )
    return f"<table><tr>{h}</tr>{body}</table>"


def _cell(x) -> str:
    if isinstance(x, float):
        return f"{x:.4g}"
    return str(x)


def _reading_controls(cases):
    by = {(c["rotor"], c["inflow"]): c["controls_deg"]["theta0"] for c in cases}
    names = sorted({c["rotor"] for c in cases}, key=[c["rotor"] for c in cases].index)
    if len(names) < 2:
        return "Trim controls of each case."
    d = [by[(names[1], i)] - by[(names[0], i)] for (n, i) in by if n == names[0]
         and (names[1], i) in by]  # fmt: skip
    return (
        f"Collective of {names[1]} differs from {names[0]} by "
        f"{', '.join(f'{x:+.2f}' for x in d)} deg (per inflow)."
    )


def _reading_tips(cases):
    parts = []
    for c in cases:
        s = c["tip_summary"]
        parts.append(f"{_label(c)}: flap amplitude {s['flap_amplitude_m'] * 1000:.1f} mm, "
                     f"lag mean {s['lag_mean_m'] * 1000:.1f} mm")  # fmt: skip
    return "; ".join(parts) + "."


def _reading_loads(cases):
    parts = [
        f"{_label(c)}: in-plane {c['hub_loads_nbrev']['in_plane_force']:.0f} N, "
        f"out-of-plane {c['hub_loads_nbrev']['out_of_plane_force']:.0f} N"
        for c in cases
    ]
    return "4/rev force amplitudes: " + "; ".join(parts) + "."  # fmt: skip


def render_html(results: dict, folder: Path, figures: dict[str, Path]) -> str:
    """Return the report page (figures embedded)."""
    out = [
        "<!DOCTYPE html><html lang='en'><head><meta charset='utf-8'>",
        f"<title>rotorlab study {html.escape(results['study'])}</title>",
        f"<style>{_CSS}</style></head><body>",
        f"<h1>Study {html.escape(results['study'])}</h1>",
        f"<p>{html.escape(results.get('description', ''))}</p>",
        f"<p>{len(results['cases'])} cases, {results['wall_time_s']:.1f} s on "
        f"{results['workers']} worker(s). Every number below is read from results.json.</p>",
        "<h2>The rotors</h2>",
    ]
    if results.get("interrupted"):
        out.insert(-1, f"<p class='no'><b>Interrupted</b> ({html.escape(results['interrupted_by'])}"
                   f"): {results['tasks_finished']} of {results['tasks_total']} tasks finished; "
                   "this is a partial study, without the seed claims.</p>")  # fmt: skip
    rows = []
    for rp in results["rotors"]:
        masses = ", ".join(f"{m['name']} {m['mass_kg']:.2f} kg at {m['r_m'] / rp['radius_m']:.2f} R"
                           for m in rp["point_masses"]) or "none"  # fmt: skip
        mrf = ", ".join(f"{z['name']} {z['start_m'] / rp['radius_m']:.2f}-"
                        f"{z['end_m'] / rp['radius_m']:.2f} R x{z['stiffness_factor']}"
                        f" ({'on' if z['active'] else 'off'})" for z in rp["mrf_zones"]) or "none"  # fmt: skip
        rows.append([rp["name"], f"{rp['radius_m']:.3f}", masses, mrf])
    out.append(_table(["rotor", "R, m", "point masses", "MRF zones"], rows))
    out.append(_img(figures["rotors"], "Blade property distributions; dotted lines: point "
                    "masses; shaded: MRF zone."))  # fmt: skip
    if results["kind"] == "hover-morphing":
        out.append("<h2>Hover morphing</h2>")
        seed = {d["rotor"]: d for d in results.get("seed_section2", [])}
        head = [
            "rotor",
            "Delta theta, deg",
            "requirement, deg",
            "tip flap actuated, m",
            "tip flap non-actuated, m",
        ]
        rows = [
            [
                c["rotor"],
                c["delta_theta_deg"],
                c["requirement_deg"],
                c["tip_flap_actuated_m"],
                c["tip_flap_non_actuated_m"],
            ]
            for c in results["cases"]
        ]
        if seed:  # a study that declares the seed's claims: its section 2 beside ours
            head += ["seed's Delta theta, deg", "seed's configuration and words"]
            for row, c in zip(rows, results["cases"], strict=True):
                d = seed.get(c["rotor"], {})
                v = d.get("seed_delta_theta_deg")
                row += ["-" if v is None else v, d.get("seed_statement", "")]
        out.append(_table(head, rows))  # fmt: skip
        best = min(results["cases"], key=lambda c: c["delta_theta_deg"])
        out.append(_img(figures["morphing"], f"Largest anhedral: {best['rotor']} "
                        f"({best['delta_theta_deg']:.2f} deg)."))  # fmt: skip
    else:
        out.append("<h2>Flight cases</h2>")
        d = results["definition"]
        t = d["target"]
        out.append(_table(
            ["advance ratio", "shaft tilt, deg", "thrust, N", "roll moment, N m",
             "pitch moment, N m", "inflows"],
            [[f["advance_ratio"], f["shaft_tilt_deg"], t["thrust"], t["roll_moment"],
              t["pitch_moment"], ", ".join(d["inflows"])] for f in d["flights"]], left=0,
        ))  # fmt: skip
        if "seed_claims" in results:  # only a study that declares the seed's claims
            out.append("<h2>Seed claims vs this run</h2>")
            out.append(_claims_table(results["seed_claims"], _rotor_names(results)))
        for mu, _ in _flights(results):
            cases = _cases_at(results, mu)
            tag = f"mu{mu:.2f}"
            out.append(f"<h2>mu = {mu:.2f}</h2>")
            out.append(_img(figures[f"controls_{tag}"], _reading_controls(cases)))
            out.append(_img(figures[f"tip_deflections_{tag}"], _reading_tips(cases)))
            out.append(_img(figures[f"hub_loads_nbrev_{tag}"], _reading_loads(cases)))
            if any(c.get("dampings") for c in cases):
                seed = "seed_claims" in results
                number = SEED_TABLE_NUMBER.get(round(mu, 6)) if seed else None
                of = f", the seed's table {number}" if number else ""
                out.append(f"<h3>Lowest dampings, mu = {mu:.2f} (the seed's layout{of})</h3>")
                out.append(_damping_table(cases, _rotor_names(results), seed))
        if validation_report.validation_cases(results):
            out.append(validation_report.html_section(results, figures, _img, _table))
    if results.get("failed_cases"):
        out.append("<h2>Failed cases</h2>")
        out.append(_table(["rotor", "advance ratio", "inflow", "error"],
                          [[c["rotor"], c.get("advance_ratio", ""), c.get("inflow", ""),
                            c["error"]] for c in results["failed_cases"]]))  # fmt: skip
    if results.get("provenance"):
        out.append(_provenance_section(results["provenance"]))
    out.append(_CHECK)
    out.append("</body></html>")
    return "\n".join(out)


def _provenance_section(p: dict) -> str:
    """Return the report's provenance table: code, inputs and time of the run."""
    commit = p.get("git_commit") or "not a git checkout"
    if p.get("git_dirty"):
        commit += " (with uncommitted changes)"
    rows = [["rotorlab", p["rotorlab_version"]], ["model version", p["model_version"]],
            ["git commit", commit], ["date (UTC)", p["date_utc"]],
            ["command", " ".join(p.get("command_line", []))],
            ["Python, numpy, scipy", f"{p['python']}, {p['numpy']}, {p['scipy']}"],
            ["platform", p["platform"]], ["study definition SHA-256", p.get("study_sha256", "")]]
    rows += [[f"rotor {name} SHA-256", h] for name, h in p.get("rotor_sha256", {}).items()]
    return "<h2>Provenance</h2>" + _table(["what", "value"], rows, left=2)  # fmt: skip


def damping_columns(cases, rotors):
    """Return the columns of the seed's damping layout for the cases of one flight.

    Returns
    -------
    inflows : list of str
        Linear first, then the free wake, then any other inflow.
    by : dict
        The cases by (inflow, rotor).
    cols : list of tuple
        The columns, (inflow, rotor), inflow by inflow.
    roles : dict
        "baseline" (the study's first rotor, without masses) or "smart" (its second).
    """
    inflows = [i for i in ("linear", "free-wake") if any(c["inflow"] == i for c in cases)]
    inflows += sorted({c["inflow"] for c in cases} - set(inflows))
    by = {(c["inflow"], c["rotor"]): c for c in cases}
    cols = [(i, r) for i in inflows for r in rotors if (i, r) in by]
    roles = {r: ("baseline", "smart")[k] for k, r in enumerate(rotors[:2])}
    return inflows, by, cols, roles


def damping_grid(by, cols, roles, seed: bool) -> list[list]:
    """Return the rank x column cells of the seed's damping layout.

    Each cell is ``(mode, seed_value)`` (``seed_value`` None without the seed's number) or
    None where a case has fewer ranked modes; rows are ranks from the least damped.
    """
    n = max(len(by[k].get("dampings", [])) for k in cols)
    grid = []
    for k in range(n):
        row = []
        for inflow, r in cols:
            c = by[inflow, r]
            d = c.get("dampings", [])
            if k >= len(d):
                row.append(None)
                continue
            ref = (
                seed_dampings(c["advance_ratio"], inflow, roles[r]) if seed and r in roles else None
            )
            row.append((d[k], ref[k] if ref and k < len(ref) else None))
        grid.append(row)
    return grid


def zeta_percent(mode: dict) -> float:
    """Return a stored mode's damping ratio in percent, negative stable (the seed's unit)."""
    return -100.0 * mode["damping_ratio"]


def _damping_table(cases, rotors, seed: bool) -> str:
    """Return the lowest dampings in the seed's tables 1-2 layout (rows rank, columns case).

    Each cell: the damping ratio in percent, ``zeta = -100 Re/|lambda|`` (negative is
    stable; the seed's unit, docs/study.md "Damping units"), the seed's value beside it
    when the study declares the seed's claims, and in small print the real part (1/s),
    the mode and its frequency.  Ranks are the study's: the least damped by real part.
    """
    inflows, by, cols, roles = damping_columns(cases, rotors)
    head1 = (
        "<tr><th class='l' rowspan='2'>rank</th>"
        + "".join(
            f"<th colspan='{sum(1 for i, _ in cols if i == inflow)}'>"
            f"{html.escape(inflow)} inflow</th>"
            for inflow in inflows
        )
        + "</tr>"
    )
    names = {"baseline": "without masses", "smart": "with masses"}
    head2 = (
        "<tr>"
        + "".join(
            f"<th>{html.escape(r)}"
            + (f"<br><small>{names[roles[r]]}</small>" if seed and r in roles else "")
            + "</th>"
            for _, r in cols
        )
        + "</tr>"
    )
    rows = []
    for k, row in enumerate(damping_grid(by, cols, roles, seed)):
        cells = [f'<td class="l">{k + 1}</td>']
        for cell in row:
            if cell is None:
                cells.append("<td></td>")
                continue
            m, ref = cell
            beside = f" <b>seed {ref:.2f}</b>" if ref is not None else ""
            cells.append(
                f"<td>{zeta_percent(m):.2f} %{beside}<br><small>{m['real_part_per_s']:.3f} 1/s, "
                f"{html.escape(m['label'])} {m['frequency_per_rev']:.2f}/rev</small></td>"
            )
        rows.append("<tr>" + "".join(cells) + "</tr>")
    note = ("<p><small>zeta % = -100 Re/|lambda| (lambda the rotating-frame Floquet exponent; "
            "negative is stable), the seed's unit; small print: real part in 1/s, mode, "
            "frequency.  Ranked by real part, as the study keeps them.</small></p>")  # fmt: skip
    return f"<table>{head1}{head2}{''.join(rows)}</table>{note}"


def claim_values(c: dict) -> list[tuple[str, str]]:
    """Return a claim's (case, value with its unit) pairs, linear inflow before the free wake.

    Read from ``values`` (``rotorlab.analyses.claims.format_value``), so a stored
    ``results.json`` renders the same; a claim without cases gives ``measured`` alone.
    """
    from ..analyses.claims import format_value

    if not c.get("values"):
        return [("", c["measured"])]
    order = sorted(c["values"].items(), key=lambda kv: kv[0].replace("free-wake", "~"))
    return [(label, format_value(c.get("key", ""), v)) for label, v in order]


def _claims_table(claims, rotors) -> str:
    """Return the seed-claims table: every value with its unit, every pair's parts named."""
    verdict = {True: ("yes", "agrees"), False: ("no", "disagrees"), None: ("na", "not measured")}
    rows = []
    for c in claims:
        cls, word = verdict[c["agrees"]]
        ours = "<br>".join(
            '<span class="v">' + (f"<small>{html.escape(label)}:</small> " if label else "")
            + f"{html.escape(v)}</span>"
            for label, v in claim_values(c)
        )
        rows.append(
            "<tr>"
            + f'<td class="l">{html.escape(c["claim"])}<br><small>the seed: '
            + f"{html.escape(c['seed'])}; explained in <code>"
            + f"{html.escape(c.get('link', ''))}</code></small></td>"
            + f'<td class="l">{html.escape(str(c.get("seed_value", "")))}</td>'
            + f'<td class="l">{ours}</td>'
            + f'<td class="l">{html.escape(c.get("meaning", ""))}</td>'
            + f'<td class="l">{html.escape(c["band"])}</td>'
            + f'<td class="{cls}">{word}</td></tr>'
        )
    head = "<tr>" + "".join(
        f"<th class='l'>{h}</th>"
        for h in ("the seed's statement (where it is explained)", "seed's value",
                  "this run, per flight and inflow", "what the number is", "judged by")
    ) + "<th>verdict</th></tr>"  # fmt: skip
    agree = sum(1 for c in claims if c["agrees"] is True)
    base, smart = [*rotors, "the first rotor", "the second rotor"][:2]
    note = (f"<p><b>{agree} of {len(claims)} claims agree.</b> Baseline: {html.escape(base)}, "
            f"smart: {html.escape(smart)}.  <i>1.09x</i> is smart / baseline (a ratio), "
            "<i>-14 %</i> the change from the baseline, <i>deg</i> and <i>1/s</i> differences "
            "or values in those units; a value of two parts names each.</p>")  # fmt: skip
    return f"{note}<table>{head}{''.join(rows)}</table>"


def write_outputs(results: dict, folder: str | Path) -> dict:
    """Write ``results.json``, the CSV tables, the figures and ``report.html``."""
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    (folder / "results.json").write_text(json.dumps(_clean(results), indent=1), "utf-8")
    csvs = write_csv(results, folder)
    if validation_report.validation_cases(results):
        csvs.append(validation_report.write_csv(results, folder))
    if results.get("failed_cases"):
        csvs.append(_write_rows(folder / "failed_cases.csv", [
            {k: c.get(k, "") for k in ("rotor", "advance_ratio", "inflow", "error")}
            for c in results["failed_cases"]
        ]))  # fmt: skip
    figs = write_figures(results, folder / "figures")
    figures = {p.stem: p for p in figs}
    report = folder / "report.html"
    report.write_text(render_html(results, folder, figures), encoding="utf-8")
    return {"results": folder / "results.json", "csv": csvs, "figures": figs, "report": report}


def _clean(x):
    """JSON-safe: NaN/inf become None (the JSON standard has no NaN)."""
    if isinstance(x, dict):
        return {k: _clean(v) for k, v in x.items()}
    if isinstance(x, list | tuple):
        return [_clean(v) for v in x]
    if isinstance(x, float) and not math.isfinite(x):
        return None
    return x
