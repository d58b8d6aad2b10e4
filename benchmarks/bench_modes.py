"""Rotating blade frequencies: rotorlab's Galerkin model vs the pyBModes finite elements.

(a) rotorlab from a loaded ``RotorDefinition`` to its first six rotating frequencies
(``rotating_modes`` with the default shape functions: beam build, linearization,
eigenvalues); (b) pyBModes from its written input (``.bmi`` and section-properties files,
as ``scripts/structure_reference.py`` writes them) to its frequencies: parse, assemble,
solve, at the mesh of the reference.  Both solve the same blade, the reference variant
without the terms pyBModes lacks (the script's docstring); their first six frequencies are
compared.  The two are timed interleaved, best of ``repeat``; the ratio is pyBModes'
time over rotorlab's.  Without pyBModes installed only rotorlab's time is reported.
"""

from __future__ import annotations

import sys
import tempfile
import time
import warnings
from pathlib import Path

import _record
import numpy as np

from rotorlab.analyses.modes import rotating_modes
from rotorlab.definition import load_rotor

REPO = Path(__file__).resolve().parents[1]


def _script():
    """Import the reference script (blade variant and pyBModes deck)."""
    sys.path.insert(0, str(REPO))
    from scripts import structure_reference

    return structure_reference


def run(rotor_name="bo105-baseline", repeat=15, element_size=1 / 80, band_width=0.002):
    """Time both codes on one blade; return the times (s), the ratio and the frequencies."""
    ref = _script()
    rotor, _ = ref.reference_variant(load_rotor(rotor_name))
    try:
        from pybmodes.models import RotatingBlade
    except ImportError:
        RotatingBlade = None

    def rotorlab():
        return [m.frequency_hz for m in rotating_modes(rotor).modes[: ref.N_FREQUENCIES]]

    def rotorlab_from_file():  # the user's path: read and validate the TOML, then solve
        return [m.frequency_hz for m in rotating_modes(load_rotor(rotor_name)).modes[:6]]

    with tempfile.TemporaryDirectory() as tmp:
        width = band_width if rotor.point_masses else None
        bmi = ref.write_deck(rotor, Path(tmp), element_size, width)

        def pybmodes():
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")
                res = RotatingBlade(bmi).run(n_modes=ref.N_FREQUENCIES + 6, check_model=False)
            return [float(f) for f in res.frequencies[: ref.N_FREQUENCIES]]

        best = {"rotorlab": np.inf, "pybmodes": np.inf, "rotorlab_from_file": np.inf}
        out = {}
        for _ in range(repeat):
            for name, fn in (
                ("rotorlab", rotorlab),
                ("pybmodes", pybmodes),
                ("rotorlab_from_file", rotorlab_from_file),
            ):
                if name == "pybmodes" and RotatingBlade is None:
                    continue
                t0 = time.perf_counter()
                out[name] = fn()
                best[name] = min(best[name], time.perf_counter() - t0)
        n_elements = ref.deck(rotor, element_size, width)["el_loc"].size - 1
    res = {
        "rotor": rotor_name,
        "repeat": repeat,
        "rotorlab_s": best["rotorlab"],
        "rotorlab_from_file_s": best["rotorlab_from_file"],
        "rotorlab_frequency_hz": out["rotorlab"],
    }
    if RotatingBlade is None:
        res["pybmodes"] = "not installed"
        return res
    f_rl, f_pb = np.array(out["rotorlab"]), np.array(out["pybmodes"])
    res.update(
        pybmodes_s=best["pybmodes"],
        pybmodes_elements=int(n_elements),
        pybmodes_band_width_fraction_of_blade=width,
        pybmodes_frequency_hz=out["pybmodes"],
        max_relative_difference=float(np.max(np.abs(f_rl / f_pb - 1.0))),
        ratio_pybmodes_over_rotorlab=best["pybmodes"] / best["rotorlab"],
    )
    return res


def main():
    p = _record.parser(__doc__, smoke="few repeats, as CI runs it")
    p.add_argument("--rotor", default="bo105-baseline", help="bundled rotor name")
    args = p.parse_args()
    res = run(args.rotor, repeat=2 if args.smoke else 15)
    if "pybmodes_s" not in res:
        print("pyBModes is not installed: only rotorlab's time")
    for name, key in (("rotorlab", "rotorlab_s"), ("pyBModes", "pybmodes_s")):
        if key in res:
            freqs = ", ".join(f"{f:.4f}" for f in res[key.replace("_s", "_frequency_hz")])
            print(f"{name:9s} {1e3 * res[key]:8.1f} ms   first six: {freqs} Hz")
    print(f"rotorlab from the rotor file (full blade, not the variant): {1e3 * res['rotorlab_from_file_s']:.1f} ms")
    if "ratio_pybmodes_over_rotorlab" in res:
        print(
            f"ratio pyBModes / rotorlab: {res['ratio_pybmodes_over_rotorlab']:.1f} "
            f"(largest frequency difference {res['max_relative_difference']:.1e})"
        )
    _record.write(res, args.json)


if __name__ == "__main__":
    main()
