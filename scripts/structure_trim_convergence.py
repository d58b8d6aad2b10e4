"""Does the forward-flight response converge with the basis?  Seed trim of bo105-smart.

Wind-tunnel trim at mu = 0.25, shaft 4 deg forward, 25 kN, linear inflow (the seed's case),
with the blade-mode and uniform-cantilever bases at several numbers of shape functions:
controls, the 4/rev hub loads, the lowest Floquet real parts.  The 16/16/10 blade-mode
run is the reference of the printed differences.  Prints the table of docs/structure.md.

Run: ``OPENBLAS_NUM_THREADS=1 python scripts/structure_trim_convergence.py`` (about a
minute on two cores).
"""

from __future__ import annotations

from rotorlab.analyses.stability import stability
from rotorlab.analyses.trim import trim
from rotorlab.definition import load_rotor
from rotorlab.definition.flight import FlightCondition, WindTunnelTrim
from rotorlab.structure.beam import StructureSettings

CASES = (
    ("blade-modes", 6, 6, 4),
    ("blade-modes", 8, 8, 5),
    ("blade-modes", 12, 12, 8),
    ("blade-modes", 16, 16, 10),
    ("uniform-cantilever", 8, 8, 5),
    ("uniform-cantilever", 16, 16, 10),
)


def record(basis, nf, nl, nt):
    """Return the controls (deg), 4/rev hub loads (N, N m) and lowest real parts (1/s)."""
    settings = StructureSettings(n_flap=nf, n_lag=nl, n_torsion=nt, shape_functions=basis)
    tr = trim(
        load_rotor("bo105-smart"),
        FlightCondition(advance_ratio=0.25, shaft_tilt_deg=4.0),
        WindTunnelTrim(thrust=25000.0, roll_moment=10.0, pitch_moment=10.0),
        structure=settings,
    )
    d = tr.to_dict()
    low = sorted(
        (m for m in stability(tr, "floquet").modes if m.frequency_per_rev < 6),
        key=lambda m: m.real_part_per_s,
        reverse=True,
    )[:2]
    out = dict(d["controls_deg"])
    out.update({k: d["hub_loads_nbrev"][k] for k in ("Fz", "Mx", "My", "Mz")})
    out.update({f"{m.label} {m.order}": m.real_part_per_s for m in low})
    return out


def main():
    """Print the trim convergence table."""
    rows = {case: record(*case) for case in CASES}
    ref = rows[CASES[3]]
    keys = list(ref)
    print("| basis | flap/lag/torsion | " + " | ".join(keys) + " |")
    print("|---|---|" + "---|" * len(keys))
    for (basis, nf, nl, nt), row in rows.items():
        cells = [f"{row.get(k, float('nan')):.4g}" for k in keys]
        print(f"| {basis} | {nf}/{nl}/{nt} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
