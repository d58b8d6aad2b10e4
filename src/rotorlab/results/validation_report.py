"""Measured-vs-computed outputs of a validation study, from ``results.json`` only.

A forward-flight study with ``[validation]`` carries in each case record the
comparison of ``rotorlab.analyses.validation.hart2_comparison``: the computed curves and
the harmonic comparison with the measurement.  Here they become the figures (measured
markers, computed lines, units on every axis), the "measured vs computed" table (each
quantity's measured and computed value and their difference) and its CSV.  The measured
curves are the study's ``results["measured"]`` (``hart2_measured``, the same numbers the
comparison used), so a report rebuilt from ``results.json`` needs nothing else.  A
free-wake case also carries its tip vortices against the PIV centres
(``hart2_vortex_comparison``): a figure of both and summary rows in the table.
"""

from __future__ import annotations

import csv
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

_STYLES = {"linear": ("tab:blue", "-"), "free-wake": ("tab:red", "--")}


def validation_cases(results: dict) -> list[dict]:
    """Return the case records that carry a comparison with a measurement."""
    return [c for c in results["cases"] if c.get("validation")]


def _measured(results):
    return results["measured"]


def table_rows(results: dict) -> list[dict]:
    """One row per case and compared quantity: measured, computed, difference, unit."""
    rows = []
    for c in validation_cases(results):
        comp = c["validation"]["comparisons"]
        for q, unit in (("cn_m2", "-"), ("cm_m2", "-"), ("tip_flap_100z_over_R", "100 z/R"),
                        ("tip_torsion_deg", "deg")):  # fmt: skip
            d = comp[q]
            items = [("mean", d["measured"]["mean"], d["computed"]["mean"])]
            for n in (1, 2, 3):
                if n <= d["harmonics_compared"]:
                    items.append((f"{n}/rev amplitude", d["measured"]["amplitude"][n - 1],
                                  d["computed"]["amplitude"][n - 1]))  # fmt: skip
            for what, m, k in items:
                rows.append({"rotor": c["rotor"], "inflow": c["inflow"], "quantity": q,
                             "measure": what, "measured": m, "computed": k,
                             "difference": k - m, "unit": unit})  # fmt: skip
            rows.append({"rotor": c["rotor"], "inflow": c["inflow"], "quantity": q,
                         "measure": f"RMS difference (to {d['harmonics_compared']}/rev)",
                         "measured": "", "computed": "", "difference": d["rms_difference"],
                         "unit": unit})  # fmt: skip
            if "measured_rms_above" in d:  # BVI: what the models here do not resolve
                rows.append({"rotor": c["rotor"], "inflow": c["inflow"], "quantity": q,
                             "measure": f"RMS above {d['harmonics_compared']}/rev "
                                        "(measured: BVI; computed: none resolved, what there "
                                        "is comes from the wake's discretization)",
                             "measured": d["measured_rms_above"],
                             "computed": d["computed_rms_above"],
                             "difference": d["computed_rms_above"] - d["measured_rms_above"],
                             "unit": unit})  # fmt: skip
        vort = c["validation"].get("vortex_positions")
        for label, d in (("all", vort and vort["all"]),
                         ("younger than one revolution", vort and vort["younger_than_one_revolution"])):  # fmt: skip
            if not d:
                continue
            for what, key in (("mean dz", "mean_dz_m"), ("RMS dz", "rms_dz_m"),
                              ("largest |dz|", "max_abs_dz_m"), ("mean dx", "mean_dx_m"),
                              ("RMS dx", "rms_dx_m")):  # fmt: skip
                rows.append({"rotor": c["rotor"], "inflow": c["inflow"],
                             "quantity": "tip-vortex centre (PIV), computed - measured",
                             "measure": f"{what}, {d['vortices']} vortices ({label})",
                             "measured": "", "computed": "", "difference": d[key],
                             "unit": "m"})  # fmt: skip
    return rows


def write_csv(results: dict, folder: Path) -> Path:
    """Write ``validation.csv`` (the table's rows)."""
    rows = table_rows(results)
    path = folder / "validation.csv"
    with open(path, "w", newline="", encoding="utf-8") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    return path


def _figure(results, path, panels, title, size) -> Path:
    """Measured markers and each case's computed line, one panel per quantity.

    ``panels``: ``(measured curve, its values' key, the computed curve's group and key,
    y label, marker style)`` per panel, over azimuth.
    """
    case = validation_cases(results)[0]["validation"]["case"]
    fig, axes = plt.subplots(len(panels), 1, figsize=size, sharex=True, constrained_layout=True)
    for ax, (meas, mkey, group, key, lab, marker) in zip(axes, panels, strict=True):
        ax.plot(meas["psi_deg"], meas[mkey], linestyle="none", color="k", mfc="none",
                **marker)  # fmt: skip
        for c in validation_cases(results):
            color, ls = _STYLES.get(c["inflow"], ("tab:green", ":"))
            k = c["validation"]["computed"][group]
            ax.plot(k["psi_deg"], k[key], color=color, ls=ls, lw=1.5,
                    label=f"computed, {c['rotor']} ({c['inflow']})")  # fmt: skip
        ax.set_ylabel(lab)
        ax.grid(alpha=0.3)
    axes[-1].set_xlabel("azimuth psi, deg")
    axes[-1].set_xticks(range(0, 361, 45))
    axes[-1].set_xlim(0, 360)
    axes[0].legend(fontsize=7, loc="best")
    axes[0].set_title(f"HART II {case}: {title}", fontsize=9)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def figure_airloads(results: dict, path: Path) -> Path:
    """Measured and computed ``C_n M^2`` and ``C_m M^2`` at 0.87 R over azimuth."""
    meas = _measured(results)
    case = validation_cases(results)[0]["validation"]["case"]
    every = {k: v[::8] for k, v in meas["airloads"].items()}  # 256 of the 2048 samples
    marker = {"marker": "o", "ms": 2.5, "label": f"measured, {case} (every 8th of 2048 samples)"}
    panels = [(every, "cn_m2", "airloads", "cn_m2", "C_n M^2, -", marker),
              (every, "cm_m2", "airloads", "cm_m2", "C_m M^2, -", marker)]  # fmt: skip
    return _figure(results, path, panels,
                   f"section loads at r/R = {meas['airload_station_r_over_R']:.2f}", (7, 6))


def figure_tips(results: dict, path: Path) -> Path:
    """Measured and computed tip elastic flap and torsion over azimuth."""
    meas = _measured(results)
    case = validation_cases(results)[0]["validation"]["case"]
    marker = {"marker": "s", "ms": 4, "label": f"measured, {case}"}
    panels = [(meas["tip_flap_100z_over_R"], "value", "tip", "flap_100z_over_R",
               "tip elastic flap, 100 z/R", marker),
              (meas["tip_torsion_deg"], "value", "tip", "torsion_deg",
               "tip elastic torsion, deg", marker)]  # fmt: skip
    return _figure(results, path, panels, "blade-tip elastic deflections", (7, 5.5))


def vortex_cases(results: dict) -> list[dict]:
    """Return the case records that carry tip vortices against the PIV centres."""
    return [c for c in validation_cases(results) if c["validation"].get("vortex_positions")]


def figure_vortices(results: dict, path: Path) -> Path:
    """Measured (filled) and paired computed (open) tip-vortex centres, x-z per side.

    One colour per measurement plane ``y/R``; each pair is joined by its miss.
    """
    case = vortex_cases(results)[0]
    v = case["validation"]["vortex_positions"]
    fig, axes = plt.subplots(2, 1, figsize=(7.5, 6.5), constrained_layout=True)
    planes = sorted({abs(r["plane_y_over_R"]) for r in v["rows"]})
    colours = dict(zip(planes, plt.cm.viridis([i / max(len(planes) - 1, 1)
                                                for i in range(len(planes))]), strict=True))  # fmt: skip
    for ax, side in zip(axes, ("advancing", "retreating"), strict=True):
        rows = [r for r in v["rows"] if r["side"] == side]
        for plane in planes:
            sel = [r for r in rows if abs(r["plane_y_over_R"]) == plane]
            if not sel:
                continue
            col = colours[plane]
            for r in sel:
                ax.plot([r["measured_x_m"], r["computed_x_m"]],
                        [r["measured_z_m"], r["computed_z_m"]], color=col, lw=0.8)  # fmt: skip
            ax.plot([r["measured_x_m"] for r in sel], [r["measured_z_m"] for r in sel], "o",
                    color=col, ms=5, label=f"measured, y/R = {'+' if side == 'advancing' else '-'}{plane:g}")  # fmt: skip
            ax.plot([r["computed_x_m"] for r in sel], [r["computed_z_m"] for r in sel], "o",
                    mfc="none", color=col, ms=6)  # fmt: skip
        ax.set_title(f"{side} side (open: computed, {case['rotor']} free wake; psi of the "
                     "reference blade 10-70 deg)", fontsize=8)  # fmt: skip
        ax.set_xlabel("x (downstream), m")
        ax.set_ylabel("z (up), m")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=6, ncol=3, loc="lower left")
    fig.suptitle(f"HART II {v['case']}: tip-vortex centres in the PIV planes (hub frame)",
                 fontsize=9)  # fmt: skip
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def write_figures(results: dict, folder: Path) -> list[Path]:
    """Draw the validation figures into ``folder``."""
    out = [figure_airloads(results, folder / "validation_airloads.png"),
           figure_tips(results, folder / "validation_tips.png")]  # fmt: skip
    if vortex_cases(results):
        out.append(figure_vortices(results, folder / "validation_vortices.png"))
    return out


def html_section(results: dict, figures: dict, img, table) -> str:
    """Return the report's "measured vs computed" section (``img``/``table``: renderers)."""
    meas = validation_cases(results)[0]["validation"]
    rows = table_rows(results)
    out = [f"<h2>Measured vs computed: HART II {meas['case']}</h2>",
           "<p>Measured: HART II (DNW 2001), as bundled with its provenance "
           "(docs/validation.md). Harmonics are the mean and the n/rev amplitudes "
           "of x = x0 + sum A_n cos(n psi - phi_n); the RMS difference is of the two "
           "signals low-passed to the harmonics compared. Blade-vortex interaction "
           "(above about 10/rev) is not resolved by the models here.</p>"]  # fmt: skip
    out.append(table(["rotor", "inflow", "quantity", "measure", "measured", "computed",
                      "computed - measured", "unit"],
                     [[r["rotor"], r["inflow"], r["quantity"], r["measure"], r["measured"],
                       r["computed"], r["difference"], r["unit"]] for r in rows], left=4))  # fmt: skip
    out.append(img(figures["validation_airloads"], "Section normal force and pitching "
                   "moment at 0.87 R: measured (markers) and computed (lines)."))  # fmt: skip
    out.append(img(figures["validation_tips"], "Blade-tip elastic flap and torsion: "
                   "measured (markers) and computed (lines)."))  # fmt: skip
    if "validation_vortices" in figures:
        out.append(img(figures["validation_vortices"], "Tip-vortex centres in the PIV planes "
                       "of constant y: measured (filled) and the nearest computed crossing of "
                       "the free wake (open), joined by the miss."))  # fmt: skip
    return "\n".join(out)

