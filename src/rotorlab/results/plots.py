"""Figures drawn from result objects (compute first, plot second)."""

from __future__ import annotations

import math
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
from matplotlib.collections import LineCollection

from ..analyses.modes import FanResult

_COLORS = {"flap": "tab:blue", "lag": "tab:red", "torsion": "tab:green"}


def fan_plot(fan: FanResult, path: str | Path, max_per_rev: int = 6) -> Path:
    """Draw the fan (Southwell / Campbell) diagram and save it.

    Frequencies in Hz against rotor speed in % of nominal, with the 1/rev...``max_per_rev``
    lines ``f = k Omega / 2 pi`` and the nominal speed marked, as a rotor dynamicist
    checks for resonance.
    """
    path = Path(path)
    pct = 100 * fan.omega_rad_s / fan.nominal_omega_rad_s
    fig, ax = plt.subplots(figsize=(7.5, 5.5), constrained_layout=True)
    top = 0.0
    for k in range(1, max_per_rev + 1):
        f = k * fan.omega_rad_s / (2 * np.pi)
        ax.plot(pct, f, color="0.75", lw=0.8, zorder=1)
        ax.annotate(
            f"{k}/rev",
            (pct[-1], f[-1]),
            fontsize=8,
            color="0.45",
            xytext=(2, 0),
            textcoords="offset points",
        )
        top = max(top, f[-1])
    for j in range(len(fan.labels)):
        hz = fan.frequency_rad_s[:, j] / (2 * np.pi)
        # Colour each stretch by the mode's local character: veering branches change it.
        segments = np.stack(
            [np.column_stack([pct[:-1], hz[:-1]]), np.column_stack([pct[1:], hz[1:]])], axis=1
        )
        colors = [_COLORS.get(c, "k") for c in fan.character[1:, j]]
        ax.add_collection(LineCollection(segments, colors=colors, linewidths=1.8, zorder=2))
    nominal = int(np.argmin(np.abs(pct - 100.0)))
    at_nominal = fan.frequency_rad_s[nominal] / (2 * np.pi)
    order = np.argsort(at_nominal)
    last_y = -np.inf
    for j in order:  # labels at the nominal speed, nudged apart so none overlap
        y = max(at_nominal[j], last_y + 0.035 * top)
        last_y = y
        kind = fan.labels[j].split()[0]
        ax.annotate(
            fan.labels[j],
            (100.0, at_nominal[j]),
            xytext=(-58, y),
            textcoords=("offset points", "data"),
            fontsize=8,
            color=_COLORS.get(kind, "k"),
            va="center",
        )
    for kind, color in _COLORS.items():
        ax.plot([], [], color=color, lw=1.8, label=kind)
    ax.axvline(100.0, color="k", ls="--", lw=0.8)
    ax.text(100.5, 0.02 * top, "nominal", fontsize=8, rotation=90, va="bottom")
    ax.set_xlim(0, pct[-1] * 1.06)
    ax.set_ylim(0, top * 1.05)
    ax.set_xlabel(f"rotor speed, % of nominal ({fan.nominal_omega_rad_s:.1f} rad/s)")
    ax.set_ylabel("natural frequency, Hz")
    ax.set_title(f"Fan diagram: {fan.rotor_name}")
    ax.legend(loc="upper left")
    ax.grid(alpha=0.3)
    fig.savefig(path, dpi=130)
    plt.close(fig)
    return path


def trim_plots(result, folder) -> list[Path]:
    """Draw the seed's figures 5-10 for one trimmed rotor: controls, tip deflections, N/rev loads."""
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    d = result.to_dict()
    name = d["rotor"]
    title = f"{name}, mu = {d['advance_ratio']:.2f}, shaft {d['shaft_tilt_deg']:.1f} deg"
    paths = []

    fig, ax = plt.subplots(figsize=(5.5, 4), constrained_layout=True)
    keys = ["theta0", "theta1c", "theta1s"]
    vals = [d["controls_deg"][k] for k in keys]
    ax.bar(
        [r"$\theta_0$", r"$\theta_{1c}$", r"$\theta_{1s}$"],
        vals,
        color=["tab:blue", "tab:orange", "tab:green"],
    )
    for i, v in enumerate(vals):
        ax.annotate(f"{v:.2f}", (i, v), ha="center", va="bottom" if v >= 0 else "top", fontsize=9)
    ax.axhline(0, color="k", lw=0.6)
    ax.set_ylabel("pitch control, deg")
    ax.set_title(f"Trim controls: {title}", fontsize=9)
    paths.append(folder / "controls.png")
    fig.savefig(paths[-1], dpi=130)
    plt.close(fig)

    tip = d["tip_deflection"]
    fig, axes = plt.subplots(3, 1, figsize=(6.5, 7), sharex=True, constrained_layout=True)
    for ax, key, label in zip(
        axes,
        ("w_m", "v_m", "phi_deg"),
        ("flap w, m (up)", "lag v, m (lead)", "elastic twist, deg (nose-up)"),
        strict=True,
    ):
        ax.plot(tip["psi_deg"], tip[key], lw=1.8)
        ax.set_ylabel(label)
        ax.grid(alpha=0.3)
    axes[-1].set_xlabel("azimuth psi, deg (0 over the tail)")
    axes[-1].set_xticks(range(0, 361, 45))
    axes[0].set_title(f"Blade tip deflections: {title}", fontsize=9)
    paths.append(folder / "tip_deflections.png")
    fig.savefig(paths[-1], dpi=130)
    plt.close(fig)

    nb = d["hub_loads_nbrev"]
    if nb is None:  # too few harmonics: no figure rather than bars of zero
        return paths
    n = result.model.n_blades
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(8, 3.8), constrained_layout=True)
    a1.bar(["Fx", "Fy", "Fz"], [nb["Fx"], nb["Fy"], nb["Fz"]], color="tab:blue")
    a1.set_ylabel(f"{n}/rev amplitude, N")
    a1.set_title("hub forces", fontsize=9)
    a2.bar(["Mx", "My", "Mz"], [nb["Mx"], nb["My"], nb["Mz"]], color="tab:red")
    a2.set_ylabel(f"{n}/rev amplitude, N m")
    a2.set_title("hub moments", fontsize=9)
    fig.suptitle(f"{n}/rev hub loads (fixed frame): {title}", fontsize=9)
    paths.append(folder / "hub_loads_nbrev.png")
    fig.savefig(paths[-1], dpi=130)
    plt.close(fig)
    return paths


def _damping_axis(axis, values, which: str) -> None:
    """Scale a damping-ratio axis (percent) so that a 0.1 % lag mode and a 20 % flap mode both read.

    Logarithmic while every mode is damped; symmetric-logarithmic (linear within 0.1 %
    of zero, the stability boundary drawn) as soon as one is not.  Ticks are plain
    numbers (0.1, 0.2, 0.5, 1, 2, 5 ...).
    """
    from matplotlib import ticker

    v = np.asarray(values, dtype=float)
    v = v[np.isfinite(v)]
    set_scale = axis.set_yscale if which == "y" else axis.set_xscale
    ax_ = axis.yaxis if which == "y" else axis.xaxis
    if v.size and v.min() > 0:
        set_scale("log")
        lo, hi = v.min() / 1.6, v.max() * 1.6
        (axis.set_ylim if which == "y" else axis.set_xlim)(lo, hi)
        ax_.set_major_locator(ticker.LogLocator(subs=(1.0, 2.0, 5.0)))
    else:
        set_scale("symlog", linthresh=0.1)
        (axis.axhline if which == "y" else axis.axvline)(0.0, color="k", lw=0.8)
    ax_.set_minor_formatter(ticker.NullFormatter())
    ax_.set_major_formatter(ticker.FuncFormatter(lambda x, _: f"{x:g}"))


def stability_plot(results, path, n_modes: int = 6, max_frequency: float = float("inf")) -> Path:
    """Damping ratio vs advance ratio and the modes' frequency against it, lowest modes.

    ``results``: StabilityResult objects at increasing advance ratios.  The damping is
    the ratio ``zeta = -Re / |lambda|`` in percent of critical (positive: stable), on a
    logarithmic axis, so that the lag modes (a fraction of a percent to a few percent on
    a soft-in-plane rotor) read beside flap and torsion (tens of percent); the real
    part in 1/s of each mode at the last advance ratio is in its legend entry.
    """
    path = Path(path)
    keys = []
    for m in sorted(results[0].modes, key=lambda m: m.frequency_per_rev):
        if m.frequency_per_rev >= max_frequency:
            continue
        key = (m.label, m.order, m.mbc)
        if key not in keys:
            keys.append(key)
    keys = sorted(
        keys,
        key=lambda k: (
            -next(m.real_part_per_s for m in results[0].modes if (m.label, m.order, m.mbc) == k)
        ),
    )
    keys = keys[:n_modes]
    mus = [r.advance_ratio for r in results]
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(11, 4.8), constrained_layout=True)
    every = []
    for key in keys:
        zeta, freq, sig = [], [], []
        for r in results:
            m = next((m for m in r.modes if (m.label, m.order, m.mbc) == key), None)
            zeta.append(np.nan if m is None else 100.0 * m.damping_ratio)
            freq.append(np.nan if m is None else m.frequency_per_rev)
            sig.append(np.nan if m is None else m.real_part_per_s)
        every += zeta
        name = f"{key[0]} {key[1]}" + ("" if key[2] in (None, "blade") else f" ({key[2]})")
        color = _COLORS.get(key[0], "k")
        a1.plot(mus, zeta, "o-", label=f"{name} (Re {sig[-1]:.2f} 1/s at mu {mus[-1]:.2f})",
                color=color,
                alpha=0.5 + 0.5 / key[1])  # fmt: skip
        a2.plot(zeta, freq, "o-", color=color, alpha=0.5 + 0.5 / key[1])
        a2.annotate(
            name, (zeta[-1], freq[-1]), fontsize=7, xytext=(3, 3), textcoords="offset points"
        )
    _damping_axis(a1, every, "y")
    _damping_axis(a2, every, "x")
    a1.set_xlabel("advance ratio mu")
    a1.set_ylabel(r"damping ratio $\zeta$, % of critical (positive: stable)")
    a1.set_title(f"Least damped modes: {results[0].rotor_name} ({results[0].method})", fontsize=9)
    fig.legend(*a1.get_legend_handles_labels(), loc="outside lower center", fontsize=7,
               ncol=3)  # below the panels: inside, it covered a mode's points
    a1.grid(alpha=0.3, which="both")
    a2.set_xlabel(r"damping ratio $\zeta$, %")
    a2.set_ylabel("frequency, per rev")
    a2.set_title(f"frequency vs damping over advance ratio (first point mu = {mus[0]:.2f})",
                 fontsize=9)  # fmt: skip
    a2.grid(alpha=0.3, which="both")
    fig.savefig(path, dpi=130)
    plt.close(fig)
    return path


def morph_plot(result, path) -> Path:
    """Flap displacement along the span, non-actuated vs actuated (the seed's figs. 2-4)."""
    path = Path(path)
    R = result.radius
    a, r = result.actuated, result.reference
    fig, (ax, bx) = plt.subplots(2, 1, figsize=(7.5, 6.5), constrained_layout=True, sharex=True)
    for axis in (ax, bx):
        for z in result.zones:
            color = "tab:orange" if z["kind"] == "MRF" else "tab:purple"
            axis.axvspan(
                z["start_m"] / R, z["end_m"] / R, color=color, alpha=0.12 if z["active"] else 0.05
            )
    ax.plot(r.r_m / R, r.flap_m, "k--", lw=1.5, label="non-actuated")
    ax.plot(a.r_m / R, a.flap_m, color="tab:blue", lw=2, label="actuated")
    ax.set_ylabel("flap displacement w, m")
    ax.legend()
    ax.grid(alpha=0.3)
    ax.set_title(
        f"{a.rotor_name}: Delta theta (0.9R-tip) = {result.delta_theta_deg:+.3f} deg, "
        f"{100 * result.requirement_fraction:.0f} % of 5 deg"
        + ("" if a.thrust_N is None else f", T = {a.thrust_N:.0f} N"),
        fontsize=9,
    )
    bx.plot(a.r_m / R, a.flap_m - r.flap_m, color="tab:red", lw=2)
    bx.set_ylabel("actuated minus non-actuated, m")
    bx.set_xlabel("r / R  (shaded: MRF zone orange, SMA span purple)")
    bx.grid(alpha=0.3)
    bx.set_xlim(0.6, 1.0)
    fig.savefig(path, dpi=130)
    plt.close(fig)
    return path


def wake_plots(result, folder) -> list[Path]:
    """Free-wake pictures: tip vortices in 3-D and side view, and the inflow maps.

    ``result`` is a :class:`~rotorlab.analyses.freewake.FreeWakeTrimResult`.  Writes
    ``wake_3d.png``, ``wake_side.png`` and ``inflow_map.png`` (free wake vs the linear
    inflow it started from, induced inflow ratio over the disk).
    """
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    wake = result.wake
    R = wake.radius
    tr = result.trim
    title = (
        f"{tr.model.rotor.name}, mu = {tr.flight.advance_ratio:.2f}, "
        f"shaft {math.degrees(tr.shaft_tilt):.1f} deg"
    )
    colors = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    n_free = wake.geometry.shape[1]
    paths = []
    circle = np.linspace(0, 2 * np.pi, 181)

    fig = plt.figure(figsize=(7, 5.5), constrained_layout=True)
    ax = fig.add_subplot(projection="3d")
    for b in range(wake.n_blades):
        P = wake.blade_wake(b) / R
        ax.plot(*P[:n_free].T, color=colors[b % len(colors)], lw=1.0, label=f"blade {b + 1}")
        ax.plot(*P[n_free - 1 :].T, color=colors[b % len(colors)], lw=0.6, ls=":")
        ax.plot([0, np.cos(wake.psi[b * wake.psi.size // wake.n_blades])],
                [0, np.sin(wake.psi[b * wake.psi.size // wake.n_blades])], [0, 0],
                color="k", lw=2)  # fmt: skip
    ax.plot(np.cos(circle), np.sin(circle), 0 * circle, color="0.5", lw=0.6)
    ax.set_xlabel("x / R (aft)")
    ax.set_ylabel("y / R (starboard)")
    ax.set_zlabel("z / R (up)")
    ax.set_title(f"Tip vortices (free: solid, far wake: dotted)\n{title}", fontsize=9)
    ax.legend(fontsize=7, loc="upper left")
    ax.view_init(elev=25, azim=-125)
    paths.append(folder / "wake_3d.png")
    fig.savefig(paths[-1], dpi=130)
    plt.close(fig)

    fig, ax = plt.subplots(figsize=(7, 3.6), constrained_layout=True)
    for b in range(wake.n_blades):
        P = wake.blade_wake(b) / R
        ax.plot(P[:n_free, 0], P[:n_free, 2], color=colors[b % len(colors)], lw=1.0,
                label=f"blade {b + 1}")  # fmt: skip
        ax.plot(P[n_free - 1 :, 0], P[n_free - 1 :, 2], color=colors[b % len(colors)], lw=0.6,
                ls=":")  # fmt: skip
    ax.plot([-1, 1], [0, 0], color="k", lw=2, label="rotor disk")
    ax.set_xlabel("x / R (aft)")
    ax.set_ylabel("z / R (up)")
    ax.set_aspect("equal", adjustable="datalim")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, ncol=5, loc="lower left")
    ax.set_title(f"Wake side view: {title}", fontsize=9)
    paths.append(folder / "wake_side.png")
    fig.savefig(paths[-1], dpi=130)
    plt.close(fig)

    n = 72
    psi = 2 * np.pi * np.arange(n + 1) / n
    x = np.linspace(0.2, 1.0, 41)
    maps = []
    for res in (tr, result.linear):
        lam, _ = res.model.induced_inflow(psi, res.operating_point())
        k = res.model.station_order
        maps.append(np.stack([np.interp(x, res.model.x[k], row[k]) for row in lam]))
    vmin = min(m.min() for m in maps)
    vmax = max(m.max() for m in maps)
    fig, axes = plt.subplots(1, 2, figsize=(9, 4.4), constrained_layout=True,
                             subplot_kw={"aspect": "equal"})  # fmt: skip
    X = x[None, :] * np.cos(psi)[:, None]
    Y = x[None, :] * np.sin(psi)[:, None]
    for ax, m, label in zip(axes, maps, ("free wake", "linear inflow (Drees)"), strict=True):
        cs = ax.contourf(X, Y, m, levels=np.linspace(vmin, vmax, 21), cmap="viridis")
        ax.set_title(label, fontsize=9)
        ax.set_xlabel("x / R (aft)")
        ax.set_ylabel("y / R (advancing side)")
    fig.colorbar(cs, ax=axes, label=r"induced inflow ratio $\lambda_i$ (down +)", shrink=0.85)
    fig.suptitle(f"Inflow over the disk: {title}", fontsize=9)
    paths.append(folder / "inflow_map.png")
    fig.savefig(paths[-1], dpi=130)
    plt.close(fig)
    return paths
