"""Key numbers of a study run, channel by channel, with their tolerances."""

from __future__ import annotations

#: channel kind -> (relative, absolute) tolerance
TOLERANCES = {
    "controls_deg": (0.0, 2e-3),
    "hub_4rev": (2e-3, 1e-2),
    "tip_m": (2e-3, 1e-5),
    "damping_per_s": (2e-3, 1e-4),
    "inflow_fit": (2e-3, 1e-5),
}


def key_numbers(results: dict) -> dict:
    """``{"<rotor> mu=<mu> <inflow>|<kind>|<name>": value}`` for every case."""
    out = {}
    for c in results["cases"]:
        case = f"{c['rotor']} mu={c['advance_ratio']:.2f} {c['inflow']}"
        for k, v in c["controls_deg"].items():
            out[f"{case}|controls_deg|{k}"] = v
        for k in ("Fx", "Fy", "Fz", "Mx", "My", "Mz"):
            out[f"{case}|hub_4rev|{k}"] = c["hub_loads_nbrev"][k]
        for k in ("lag_mean_m", "flap_mean_m", "flap_amplitude_m"):
            out[f"{case}|tip_m|{k}"] = c["tip_summary"][k]
        for i, m in enumerate(c.get("dampings", []), 1):
            out[f"{case}|damping_per_s|{i} {m['label']}"] = m["real_part_per_s"]
        for k, v in c.get("free_wake", {}).get("inflow_fit", {}).items():
            out[f"{case}|inflow_fit|{k}"] = v
    return out


def compare(now: dict, stored: dict) -> list[str]:
    """Differences beyond tolerance (and missing or extra channels), as messages."""
    problems = [f"missing channel {k}" for k in stored if k not in now]
    problems += [f"new channel {k}" for k in now if k not in stored]
    for k, ref in stored.items():
        if k not in now:
            continue
        rel, ab = TOLERANCES[k.split("|")[1]]
        if abs(now[k] - ref) > ab + rel * abs(ref):
            problems.append(f"{k}: {now[k]:.6g} vs stored {ref:.6g}")
    return problems
