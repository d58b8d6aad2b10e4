"""Feasibility maps of a sweep: metrics over two swept parameters, feasible cases shaded."""

from __future__ import annotations

import csv
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

METRICS = [
    ("least_damping_per_s", "least-damped real part, 1/s"),
    ("hover_least_damping_per_s", "hover least-damped real part, 1/s"),
    ("delta_theta_deg", r"hover $\Delta\theta$, deg"),
    ("vertical_4rev_N", "4/rev vertical hub force, N"),
]


# A swept field's name and unit, by the last part of its path (the rotor file's and the
# flight's units: rotorlab.definition's docstrings).  A ``scale = true`` parameter is a
# factor on the field, without unit.
_FIELDS = {
    "mass": ("mass", "kg"),
    "vertical_offset": ("vertical offset", "m"),
    "chordwise_offset": ("chordwise offset", "m"),
    "position": ("position", "file's radial basis"),
    "start": ("start", "file's radial basis"),
    "end": ("end", "file's radial basis"),
    "stiffness_factor": ("stiffness factor", "-"),
    "force": ("force", "N"),
    "force_per_ribbon": ("force per ribbon", "N"),
    "ribbons": ("ribbons", "-"),
    "offset": ("offset from the elastic axis", "m"),
    "advance_ratio": ("advance ratio mu", "-"),
    "shaft_tilt_deg": ("shaft tilt", "deg"),
    "mass_per_length": ("mass per length", "kg/m"),
    "flap_stiffness": ("flap stiffness EI", "N m^2"),
    "lag_stiffness": ("lag stiffness EI", "N m^2"),
    "torsional_stiffness": ("torsional stiffness GJ", "N m^2"),
    "torsional_inertia": ("torsional inertia", "kg m"),
    "cg_offset": ("centre-of-mass offset", "m"),
    "tension_axis_offset": ("tension-axis offset", "m"),
    "twist_deg": ("twist", "deg"),
    "chord": ("chord", "m"),
    "radius": ("radius", "m"),
    "rotor_speed": ("rotor speed", "rad/s"),
    "precone_deg": ("precone", "deg"),
    "root_cutout": ("root cutout", "m"),
}
_OWNERS = {"point_masses": "point mass", "mrf_zones": "MRF zone", "sma_actuators": "SMA"}


def parameter_label(param) -> str:
    """Return a swept parameter's axis label: what it is and its unit, not its raw path.

    ``point_masses.M.mass`` is "point mass M: mass, kg" (with ``also`` on m1, m2: "point
    masses M, m1, m2: mass, kg"); ``blade.flap_stiffness`` with ``scale = true`` and a
    ``region`` "blade flap stiffness EI x factor (0.85-1)"; ``flight.advance_ratio``
    "advance ratio mu".  A path of a field not listed keeps the path.
    """
    path, _, tag = param.path.partition("@")
    parts = path.split(".")
    field = parts[-1]
    if field not in _FIELDS:
        return param.path
    name, unit = _FIELDS[field]
    if parts[0] in _OWNERS and len(parts) == 3:
        items = [parts[1]] + [q.split(".")[1] for q in getattr(param, "also", [])
                              if q.split(".")[0] == parts[0] and len(q.split(".")) == 3]  # fmt: skip
        owner = _OWNERS[parts[0]] + ("es" if parts[0] == "point_masses" and len(items) > 1
                                     else "s" if len(items) > 1 else "")  # fmt: skip
        what = f"{owner} {', '.join(items)}: {name}"
    elif parts[0] == "blade":
        what = f"blade {name}"
    else:
        what = name
    if tag:
        what += f" ({tag})"
    if getattr(param, "scale", False):
        region = getattr(param, "region", None)
        where = f" ({region[0]:g}-{region[1]:g})" if region else ""
        return f"{what} x factor{where}"
    return what if unit == "-" else f"{what}, {unit}"


def _keep_inside(ax, x, y) -> None:
    """Pad the limits so that markers at the swept range's ends are drawn whole."""
    for values, set_lim in ((x, ax.set_xlim), (y, ax.set_ylim)):
        v = np.asarray(values, dtype=float)
        if v.size:
            lo, hi = float(np.min(v)), float(np.max(v))
            pad = 0.06 * (hi - lo) if hi > lo else 0.5 * (abs(lo) or 1.0)
            set_lim(lo - pad, hi + pad)


def feasibility_maps(sweep, records: list[dict], folder: str | Path) -> list[Path]:
    """Draw the maps: one figure per combination of the further parameters (a grid).

    A panel per metric over the first two parameters; feasible cases ringed, their region
    hatched.  A Latin hypercube gets one figure, every case in it.  A ``seed_claims``
    sweep gets ``claims_maps`` instead.
    """
    if "seed_claims" in sweep.analyses:
        return claims_maps(sweep, records, folder)
    from ..analyses.sweep import feasible

    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    ok = [r for r in records if r["status"] == "ok"]
    failed = [r for r in records if r["status"] != "ok"]
    paths_ = [p.path for p in sweep.parameters]
    labels = {p.path: parameter_label(p) for p in sweep.parameters}
    px = paths_[0]
    py = paths_[1] if len(paths_) > 1 else None
    rest = paths_[2:] if sweep.design == "grid" else []

    def group_of(r):
        return tuple(r["params"][q] for q in rest)

    groups = sorted({group_of(r) for r in records}) if rest else [()]
    out = []
    for g in groups:
        sel = [r for r in ok if group_of(r) == g]
        metrics = [(k, lab) for k, lab in METRICS if any(k in r["metrics"] for r in sel)]
        if not sel or not metrics:
            continue
        fig, axes = plt.subplots(1, len(metrics), figsize=(4.2 * len(metrics), 3.8),
                                 constrained_layout=True, squeeze=False)  # fmt: skip
        x = np.array([r["params"][px] for r in sel])
        y = np.array([r["params"][py] for r in sel]) if py else np.zeros(len(sel))
        feas = np.array([feasible(sweep, r["metrics"]) for r in sel])
        for ax, (key, label) in zip(axes[0], metrics, strict=True):
            v = np.array([r["metrics"].get(key, np.nan) for r in sel])
            if py and len(set(x)) > 1 and len(set(y)) > 1 and len(sel) >= 4:
                try:
                    cs = ax.tricontourf(x, y, v, levels=12, cmap="viridis")
                    fig.colorbar(cs, ax=ax, label=label)
                    ax.tricontourf(x, y, feas.astype(float), levels=[0.5, 1.5], colors="none",
                                   hatches=["//"])  # fmt: skip
                except (ValueError, RuntimeError):  # degenerate triangulation
                    sc = ax.scatter(x, y, c=v, cmap="viridis")
                    fig.colorbar(sc, ax=ax, label=label)
            else:
                sc = ax.scatter(x, y, c=v, cmap="viridis", s=40)
                fig.colorbar(sc, ax=ax, label=label)
            ax.scatter(x[feas], y[feas], s=90, facecolors="none", edgecolors="k", lw=3.0)
            ax.scatter(x[feas], y[feas], s=90, facecolors="none", edgecolors="w", lw=1.5,
                       label="feasible")  # white on black: seen on light and dark colours
            ax.scatter(x[~feas], y[~feas], s=12, c="k", marker="x", label="infeasible")
            fx = [r["params"][px] for r in failed if group_of(r) == g]
            fy = [r["params"][py] if py else 0 for r in failed if group_of(r) == g]
            if fx:
                ax.scatter(fx, fy, s=40, c="r", marker="s", label="failed")
            _keep_inside(ax, [*x, *fx], [*y, *fy])
            ax.set_xlabel(labels[px])
            ax.set_ylabel(labels[py] if py else "")
            ax.set_title(label, fontsize=9)
        fig.legend(*axes[0][0].get_legend_handles_labels(), loc="outside lower center",
                   fontsize=7, ncol=3, facecolor="0.7")  # grey: the white ring shows
        lim = sweep.limits
        fig.suptitle(
            f"{sweep.name}"
            + "".join(f", {labels[q]} = {v:g}" for q, v in zip(rest, g, strict=True))
            + "   feasible (hatched, "
            f"ringed): damping <= {lim.max_least_damping_per_s} 1/s, Delta theta <= "
            f"{lim.max_delta_theta_deg} deg, 4/rev vertical <= {lim.max_vertical_4rev_N} N",
            fontsize=8,
        )
        name = ("map_" + "_".join(f"{q.split('.')[-2]}-{q.split('.')[-1]}_{v:g}"
                                  for q, v in zip(rest, g, strict=True)) + ".png"
                if rest else "map.png")  # fmt: skip
        out.append(folder / name)
        fig.savefig(out[-1], dpi=110)
        plt.close(fig)
    return out


def claims_maps(sweep, records: list[dict], folder: str | Path) -> list[Path]:
    """Draw a claims search: the joint misfit against each parameter, and over the first two.

    ``claims_search.png``: one panel per parameter, every case's ``claims_misfit`` (the
    summed distance of the seed's claims from their bands, 0 = all agree) against that
    parameter's value, coloured by how many claims agree, the best case starred.
    ``claims_map.png``: the cases over the first two parameters, coloured by the misfit.
    """
    from ..analyses.sweep import best_designs

    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    ok = [r for r in records if r["status"] == "ok" and "claims_misfit" in r["metrics"]]
    if not ok:
        return []
    best = best_designs(sweep, ok, 1)[0]
    paths_ = [p.path for p in sweep.parameters]
    labels = {p.path: parameter_label(p) for p in sweep.parameters}
    mis = np.array([r["metrics"]["claims_misfit"] for r in ok])
    agree = np.array([r["metrics"]["claims_agreeing"] for r in ok])
    n_meas = max(r["metrics"]["claims_measured"] for r in ok)
    ncol = min(4, len(paths_))
    nrow = -(-len(paths_) // ncol)
    fig, axes = plt.subplots(nrow, ncol, figsize=(3.6 * ncol, 3.0 * nrow), squeeze=False,
                             constrained_layout=True, sharey=True)  # fmt: skip
    for ax, q in zip(axes.flat, paths_, strict=False):
        x = np.array([r["params"][q] for r in ok])
        sc = ax.scatter(x, mis, c=agree, cmap="viridis", vmin=0, vmax=n_meas, s=14)
        ax.scatter([best["params"][q]], [best["metrics"]["claims_misfit"]], marker="*", s=160,
                   c="r", label="best")  # fmt: skip
        ax.set_xlabel(labels[q], fontsize=8)
    for ax in axes[:, 0]:
        ax.set_ylabel("joint misfit (band widths)")
    for ax in list(axes.flat)[len(paths_) :]:
        ax.axis("off")
    fig.colorbar(sc, ax=axes, label=f"claims agreeing (of {n_meas})")
    # the star is named in the title: a legend in a panel covered cases
    fig.suptitle(f"{sweep.name}: {len(ok)} cases, best (star) "
                 f"{best['metrics']['claims_agreeing']} of {n_meas} claims, misfit {best['metrics']['claims_misfit']:.2f}",
                 fontsize=9)  # fmt: skip
    out = [folder / "claims_search.png"]
    fig.savefig(out[0], dpi=110)
    plt.close(fig)
    if len(paths_) >= 2:
        fig, ax = plt.subplots(figsize=(5.2, 4.2), constrained_layout=True)
        x = np.array([r["params"][paths_[0]] for r in ok])
        y = np.array([r["params"][paths_[1]] for r in ok])
        sc = ax.scatter(x, y, c=mis, cmap="viridis_r", s=18)
        ax.scatter([best["params"][paths_[0]]], [best["params"][paths_[1]]], marker="*", s=180,
                   c="r", label="best")  # fmt: skip
        fig.colorbar(sc, ax=ax, label="joint misfit (band widths)")
        _keep_inside(ax, x, y)
        ax.set_xlabel(labels[paths_[0]], fontsize=8)
        ax.set_ylabel(labels[paths_[1]], fontsize=8)
        ax.legend(fontsize=7)
        ax.set_title(f"{sweep.name}: the other parameters vary too", fontsize=8)
        out.append(folder / "claims_map.png")
        fig.savefig(out[-1], dpi=110)
        plt.close(fig)
    return out


def _cell(v):
    """Return a CSV cell: a scalar as it is, a list or table as JSON."""
    import json

    return json.dumps(v) if isinstance(v, list | dict) else v


def write_table(records: list[dict], path: str | Path, sweep=None) -> Path:
    """Every case as one CSV row: parameters, status, metrics, error.

    With ``sweep`` the row also carries the paths its parameters set through ``also`` and
    ``tied`` (the shaft tilt that goes with each advance ratio).
    """
    from ..analyses.sweep import expand_tied

    path = Path(path)
    if sweep is not None:
        records = [{**r, "params": expand_tied(sweep, r["params"])} for r in records]
    pkeys = sorted({k for r in records for k in r["params"]})
    mkeys = sorted({k for r in records for k in r["metrics"]})
    with path.open("w", newline="", encoding="utf-8") as f:
        w = csv.writer(f)
        w.writerow(["case_id", *pkeys, "status", *mkeys, "error"])
        for r in records:
            w.writerow([r["case_id"], *(r["params"].get(k) for k in pkeys), r["status"],
                        *(_cell(r["metrics"].get(k)) for k in mkeys),
                        r["error"] or ""])  # fmt: skip
    return path
