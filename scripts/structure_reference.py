"""Build an independent finite-element reference for the bundled blades' rotating frequencies.

The reference code is pyBModes (a Python port of NREL's BModes: G. S. Bir, "User's Guide to
BModes", NREL/TP-500-39133, 2005).  It is only called, through its input files: for each
rotor this script writes a ``.bmi`` main file and a section-properties file into a
temporary folder, solves them with ``pybmodes.models.RotatingBlade`` and refines until the
first six rotating frequencies stop changing.  The result goes to
``tests/verification/data/structure_reference.json``; a table of rotorlab's errors against
it is printed.

The problem solved (both codes, at the nominal rotor speed, collective pitch 0, linearized
about the undeformed blade):

- cantilever at ``rotor.root.offset`` (``hub_rad`` in pyBModes: a rigid, massless hub arm,
  so the centrifugal tension is integrated from the rotation axis in both codes);
- ``flap_stiffness`` -> ``flp_stff`` and ``lag_stiffness`` -> ``edge_stff`` (pyBModes
  bends its in-plane DOFs, the ones with the ``-Omega^2 m v`` softening, with
  ``edge_stff cos^2 + flp_stff sin^2``: the same rotation into pitch axes as rotorlab);
- ``mass_radius_gyration_flap/lag`` -> ``flp_iner = m k_m1^2`` and ``edge_iner = m k_m2^2``
  (kg m): pyBModes uses their sum as the torsional inertia and their difference in the
  propeller moment ``Omega^2 m (k_m2^2 - k_m1^2) cos 2 theta``, like rotorlab; neither code
  has bending rotary inertia;
- ``cg_offset`` (ahead of the elastic axis) -> ``cg_offst = -cg_offset`` and ``twist_deg``
  (nose-up) -> ``str_tw = -twist_deg`` (pyBModes' wind-turbine blade convention negates
  both internally).  With no Coriolis terms the linearized equations are unchanged when
  the lag coordinate changes sign, which maps (twist, cg) to (-twist, cg): the relative
  sign cannot move a frequency.  ``main`` checks this numerically (``sign_check``);
- ``tension_axis_offset`` -> ``tc_offst`` with the same sign flip, ``sc_offst = 0`` (the
  reference axis is the elastic axis); ``axial_stff`` = :data:`AXIAL_STIFFNESS`, stiff
  enough that the axial modes (decoupled when ``tc_offst = 0``) lie far above the sixth
  mode, since rotorlab's beam is inextensible;
- property table: pyBModes samples every property except twist at element midpoints, so
  each element holds one value; element boundaries are placed on every table station,
  step and band edge, and a step (a repeated station, or every station of a
  ``piecewise-constant`` table) becomes two rows :data:`STEP_GAP` (fraction of the blade
  length) apart, so no midpoint ever falls inside the gap and the step is exact on every
  mesh.  Twist is interpolated at the Gauss points from the same rows (linear, exact).
  Active MRF zones are steps in ``flp_stff``;
- point masses: pyBModes' ``tip_mass`` and ``PointMass`` enter the mass matrix only; they
  add no centrifugal tension and no in-plane ``-Omega^2 m v`` softening (checked: a
  rotating uniform beam with a tip mass equal to the blade mass gives 5.83 instead of
  Bir's 12.48 for the first flap frequency at Omega-bar = 12).  So every point mass,
  the tip mass included, is a band of added distributed mass ``m_k / w`` of width ``w``
  (centred on ``x_k``; ending at the tip for a tip mass), which carries its inertia, its
  tension and its softening.  The band adds mass but no moment of inertia (rotorlab's
  point masses on the axis have none): ``flp_iner``/``edge_iner`` keep the blade's
  values and ``cg_offst`` is the blade's ``m e`` over the band's total mass.  The band
  width goes to zero: :data:`BAND_WIDTHS` (fractions of the blade length), each solved
  to mesh convergence, then Richardson-extrapolated in ``w`` (the tip band's centroid
  sits ``w/2`` inboard, an O(w) error; interior bands are O(w^2)); the JSON keeps every
  width's frequencies, the extrapolated ones and the last change.

Terms rotorlab has and pyBModes cannot represent, dropped from the variant both codes
solve (recorded in the JSON as ``variant``):

- precone (pyBModes reads ``precone`` but no term uses it);
- the trapeze term ``T k_A^2 phi'`` of the torsion equation (pyBModes has no
  ``area_radius_gyration``; rotorlab defaults ``k_A`` to ``k_m``): ``k_A = 0``;
- the point masses' vertical offset (pyBModes has a chordwise cg offset only): 0.

Convention check: with this mapping rotorlab (16/16/10 shape functions) and pyBModes agree
to 2e-6 on uniform rotating beams (with hub offset, cg offset and twist) and to 6e-5 on
the bo105-baseline variant with its outboard properties carried to the root, so what
remains on the bundled blades is rotorlab's basis converging through the 0.20R step.

Run ``python scripts/structure_reference.py`` (under a minute); ``--no-write`` prints
without writing the JSON.
"""

from __future__ import annotations

import argparse
import itertools
import json
import tempfile
import warnings
from pathlib import Path

import numpy as np

from rotorlab.definition import RotorDefinition, load_rotor

ROTORS = ("bo105-baseline", "bo105-smart")
N_FREQUENCIES = 6
#: Relative change of the first six frequencies between two refinements that counts as converged.
TOLERANCE = 1e-5
#: Gap (fraction of the blade length) between the two rows of a property step.
STEP_GAP = 1e-9
#: N (axial stiffness of the otherwise inextensible blade).
AXIAL_STIFFNESS = 1e9
#: Element sizes tried, as fractions of the blade length; halved until converged.
MESH_SIZES = (1 / 40, 1 / 80, 1 / 160, 1 / 320, 1 / 640)
#: Point-mass band widths (fractions of the blade length), halved toward zero.
BAND_WIDTHS = (0.016, 0.008, 0.004, 0.002)
#: Elements across one band: one is enough (the band is short against every mode's
#: wavelength), and smaller elements raise the largest eigenvalue, whose round-off then
#: shows in the first lag frequency (about 3e-5 with four elements across w = 0.001).
BAND_ELEMENTS = 1
REPO = Path(__file__).resolve().parents[1]
OUTPUT = REPO / "tests" / "verification" / "data" / "structure_reference.json"

_BMI = """==========================   Main Input File   ==========================
{title}

--------- General parameters ---------------------------------------------------------------------
false     Echo        Echo input file contents to *.echo file if true.
1         beam_type   1: blade, 2: tower (-)
{rpm!r}   rot_rpm:    rotor speed (rpm)
1.0       rpm_mult:   rotor speed multiplicative factor (-)
{radius!r}   radius:     blade tip radius measured along blade axis (m)
{hub!r}   hub_rad:    hub radius (m)
0.        precone:    built-in precone angle (deg)
0.        bl_thp:     blade pitch setting (deg)
1         hub_conn:   1 = cantilevered root
20        modepr:     number of modes to be printed (-)
t         TabDelim    (true: tab-delimited output tables)
f         mid_node_tw  (false: no mid-node twist outputs)

--------- Blade-tip or tower-top mass properties --------------------------------------------
0.        tip_mass    blade-tip mass (kg): point masses are bands of distributed mass instead
0.        cm_loc      tip-mass c.m. transverse offset (m)
0.        cm_axial    tip-mass c.m. axial offset (m)
0.        ixx_tip     blade lag mass moment of inertia about tip-section x axis (kg-m^2)
0.        iyy_tip     blade flap mass moment of inertia about tip-section y axis (kg-m^2)
0.        izz_tip     torsion mass moment of inertia about tip-section z axis (kg-m^2)
0.        ixy_tip     cross product of inertia about x and y reference axes (kg-m^2)
0.        izx_tip     cross product of inertia about z and x reference axes (kg-m^2)
0.        iyz_tip     cross product of inertia about y and z reference axes (kg-m^2)

--------- Distributed-property identifiers --------------------------------------------------------
1         id_mat:     material_type [1: isotropic]
'{props}' sec_props_file   name of beam section properties file (-)

Property scaling factors..............................
1.0       sec_mass_mult:   mass density multiplier (-)
1.0       flp_iner_mult:   blade flap inertia multiplier (-)
1.0       lag_iner_mult:   blade lag inertia multiplier (-)
1.0       flp_stff_mult:   blade flap bending stiffness multiplier (-)
1.0       edge_stff_mult:  blade lag bending stiffness multiplier (-)
1.0       tor_stff_mult:   torsion stiffness multiplier (-)
1.0       axial_stff_mult: axial stiffness multiplier (-)
1.0       cg_offst_mult:   cg offset multiplier (-)
1.0       sc_offst_mult:   shear center multiplier (-)
1.0       tc_offst_mult:   tension center multiplier (-)

--------- Finite element discretization --------------------------------------------------
{n_elements}        nselt:     number of beam elements (-)
Distance of element boundary nodes from blade root (normalized wrt blade length), el_loc()
{el_loc}

END of Main Input File Data *********************************************************************
"""

_COLUMNS = (
    "sec_loc  str_tw  tw_iner  mass_den  flp_iner  edge_iner  flp_stff  edge_stff  tor_stff  "
    "axial_stff  cg_offst  sc_offst  tc_offst\n"
    "(-)  (deg)  (deg)  (kg/m)  (kg-m)  (kg-m)  (Nm^2)  (Nm^2)  (Nm^2)  (N)  (m)  (m)  (m)"
)


def reference_variant(rotor: RotorDefinition) -> tuple[RotorDefinition, list[str]]:
    """Return ``rotor`` without the terms pyBModes cannot represent, and what was dropped."""
    dropped = []
    update = {}
    if rotor.rotor.precone_deg != 0.0:
        update["rotor"] = rotor.rotor.model_copy(update={"precone_deg": 0.0})
        dropped.append(f"precone {rotor.rotor.precone_deg} deg -> 0")
    b = rotor.blade
    if b.area_radius_gyration is None or any(b.area_radius_gyration):
        update["blade"] = b.model_copy(update={"area_radius_gyration": [0.0] * len(b.stations)})
        dropped.append("trapeze term T k_A^2 phi' (area_radius_gyration -> 0)")
    if any(p.vertical_offset for p in rotor.point_masses):
        update["point_masses"] = [
            p.model_copy(update={"vertical_offset": 0.0}) for p in rotor.point_masses
        ]
        dropped.append("point-mass vertical offsets -> 0")
    if any(p.chordwise_offset for p in rotor.point_masses):
        raise NotImplementedError("chordwise point-mass offsets are not mapped")
    if rotor.active_sma_actuators or rotor.rotor.root.kind != "cantilever":
        raise NotImplementedError("only cantilevered blades without active SMA rods are mapped")
    return (rotor.model_copy(update=update) if update else rotor), dropped


def _blade_table(rotor: RotorDefinition):
    """Intervals ``(a, b, left, right)`` of the blade table in blade-length fractions.

    ``left``/``right`` are dicts of SI values just outboard of ``a`` and just inboard of
    ``b``; between them the property varies linearly (piecewise-constant tables: equal).
    """
    b = rotor.blade
    root, radius = rotor.root_offset_m, rotor.rotor.radius
    length = radius - root
    n = len(b.stations)
    x = np.array([(rotor.to_m(s) - root) / length for s in b.stations])
    m = np.asarray(b.mass_per_length, float)
    if b.torsional_inertia is not None:
        flp_iner, edge_iner = np.zeros(n), np.asarray(b.torsional_inertia, float)
    else:
        flp_iner = m * np.asarray(b.mass_radius_gyration_flap, float) ** 2
        edge_iner = m * np.asarray(b.mass_radius_gyration_lag, float) ** 2

    def col(values):
        return np.zeros(n) if values is None else np.asarray(values, float)

    cols = {
        "str_tw": -col(b.twist_deg),
        "mass_den": m,
        "flp_iner": flp_iner,
        "edge_iner": edge_iner,
        "flp_stff": col(b.flap_stiffness),
        "edge_stff": col(b.lag_stiffness),
        "tor_stff": col(b.torsional_stiffness),
        "me": m * col(b.cg_offset),  # first moment; divided by the band's mass later
        "tc_offst": -col(b.tension_axis_offset),
    }
    intervals = []
    for i in range(n - 1):
        if x[i + 1] <= x[i]:
            continue  # a repeated station: the step between two intervals
        j = i if b.interpolation == "piecewise-constant" else i + 1
        intervals.append(
            (x[i], x[i + 1], {k: v[i] for k, v in cols.items()}, {k: v[j] for k, v in cols.items()})
        )
    # Clip to the clamp: a table may start inboard of the root.
    out = []
    for a, c, lo, hi in intervals:
        if c <= 0.0:
            continue
        if a < 0.0:
            t = -a / (c - a)
            lo = {k: lo[k] + t * (hi[k] - lo[k]) for k in lo}
            a = 0.0
        out.append((a, c, lo, hi))
    return out, length


def _bands(rotor: RotorDefinition, width: float):
    """Point masses as ``(start, end, mass per length)`` in blade-length fractions."""
    root, length = rotor.root_offset_m, rotor.rotor.radius - rotor.root_offset_m
    out = []
    for p in rotor.point_masses:
        xk = (rotor.to_m(p.position) - root) / length
        a, c = (1.0 - width, 1.0) if xk >= 1.0 - width / 2 else (xk - width / 2, xk + width / 2)
        out.append((a, c, p.mass / (width * length)))
    return out


def deck(rotor: RotorDefinition, element_size: float, band_width: float | None) -> dict:
    """Section rows and element boundaries of the pyBModes model of ``rotor`` (no I/O)."""
    intervals, length = _blade_table(rotor)
    bands = _bands(rotor, band_width) if band_width else []
    zones = [
        (
            (rotor.to_m(z.start) - rotor.root_offset_m) / length,
            (rotor.to_m(z.end) - rotor.root_offset_m) / length,
            z.stiffness_factor,
        )
        for z in rotor.active_mrf_zones
    ]
    breaks = {0.0, 1.0}
    for a, c, _, _ in intervals:
        breaks |= {a, c}
    for a, c, _ in bands:
        breaks |= {max(a, 0.0), min(c, 1.0)}
    for a, c, _ in zones:
        breaks |= {max(a, 0.0), min(c, 1.0)}
    breaks = np.array(sorted(breaks))

    def value(s, side):
        """Properties at ``s`` just outboard (side=+1) or inboard (-1) of it."""
        for a, c, lo, hi in intervals:
            if (a <= s < c) if side > 0 else (a < s <= c):
                t = (s - a) / (c - a)
                v = {k: lo[k] + t * (hi[k] - lo[k]) for k in lo}
                break
        extra = sum(mu for a, c, mu in bands if ((a <= s < c) if side > 0 else (a < s <= c)))
        v["mass_den"] += extra
        v["cg_offst"] = -v.pop("me") / v["mass_den"]
        for a, c, f in zones:
            if (a <= s < c) if side > 0 else (a < s <= c):
                v["flp_stff"] *= f
        return v

    rows = []
    for k, (a, c) in enumerate(itertools.pairwise(breaks)):
        lo, hi = value(a, +1), value(c, -1)
        rows.append((a, lo))
        rows.append((c - STEP_GAP if k < breaks.size - 2 else c, hi))
    el = [0.0]
    in_band = [(max(a, 0.0), min(c, 1.0)) for a, c, _ in bands]
    for a, c in itertools.pairwise(breaks):
        inside = any(a >= ba - 1e-12 and c <= bc + 1e-12 for ba, bc in in_band)
        size = min(element_size, band_width / BAND_ELEMENTS) if inside else element_size
        n = max(1, int(np.ceil((c - a) / size - 1e-9)))
        el.extend(np.linspace(a, c, n + 1)[1:])
    return {"rows": rows, "el_loc": np.array(el), "length": length}


def write_deck(rotor: RotorDefinition, folder: Path, element_size: float, band_width=None) -> Path:
    """Write the ``.bmi`` and section-properties files; return the ``.bmi`` path."""
    d = deck(rotor, element_size, band_width)
    lines = [f"{rotor.name} section properties (rotorlab mapping)", f"{len(d['rows'])}  n_secs", ""]
    lines.append(_COLUMNS)
    for s, v in d["rows"]:
        vals = (
            s, v["str_tw"], v["str_tw"], v["mass_den"], v["flp_iner"], v["edge_iner"],
            v["flp_stff"], v["edge_stff"], v["tor_stff"], AXIAL_STIFFNESS, v["cg_offst"],
            0.0, v["tc_offst"],
        )  # fmt: skip
        lines.append("  ".join(repr(float(x)) for x in vals))
    props = folder / f"{rotor.name}_sec_props.dat"
    props.write_text("\n".join(lines) + "\n")
    bmi = folder / f"{rotor.name}.bmi"
    bmi.write_text(
        _BMI.format(
            title=f"{rotor.name}: rotating blade (rotorlab reference)",
            rpm=float(rotor.rotor.rotor_speed * 30.0 / np.pi),
            radius=float(rotor.rotor.radius),
            hub=float(rotor.root_offset_m),
            props=props.name,
            n_elements=d["el_loc"].size - 1,
            el_loc=" ".join(repr(float(x)) for x in d["el_loc"]),
        )
    )
    return bmi


def classify(shape, rows) -> tuple[str, dict]:
    """Label a pyBModes mode by its kinetic-energy shares (flap, lag, torsion)."""
    s = np.asarray(shape.span_loc, float)
    loc = np.array([r[0] for r in rows])
    mass = np.interp(s, loc, [r[1]["mass_den"] for r in rows])
    inertia = np.interp(s, loc, [r[1]["flp_iner"] + r[1]["edge_iner"] for r in rows])
    e = {
        "flap": np.trapezoid(mass * np.asarray(shape.flap_disp) ** 2, s),
        "lag": np.trapezoid(mass * np.asarray(shape.lag_disp) ** 2, s),
        "torsion": np.trapezoid(inertia * np.asarray(shape.twist) ** 2, s),
    }
    total = sum(e.values())
    frac = {k: float(v / total) for k, v in e.items()}
    return max(frac, key=frac.get), frac


def solve(rotor: RotorDefinition, element_size: float, band_width=None, folder=None) -> dict:
    """Run pyBModes on ``rotor``'s deck; the lowest six bending/torsion modes."""
    from pybmodes.models import RotatingBlade

    with tempfile.TemporaryDirectory() as tmp:
        bmi = write_deck(rotor, Path(folder or tmp), element_size, band_width)
        with warnings.catch_warnings():
            # The model checks flag the deliberately tiny step gaps; the mapping is checked here.
            warnings.simplefilter("ignore")
            res = RotatingBlade(bmi).run(n_modes=N_FREQUENCIES + 6, check_model=False)
    model = deck(rotor, element_size, band_width)
    modes = []
    for f, shape in zip(res.frequencies, res.shapes, strict=True):
        kind, frac = classify(shape, model["rows"])
        modes.append({"frequency_hz": float(f), "kind": kind, "energy_fractions": frac})
    return {
        "modes": modes[:N_FREQUENCIES],
        "n_elements": int(model["el_loc"].size - 1),
    }


def _freqs(sol) -> np.ndarray:
    return np.array([m["frequency_hz"] for m in sol["modes"]])


def converged_mesh(rotor: RotorDefinition, band_width=None) -> dict:
    """Halve the element size until the first six frequencies change by < TOLERANCE."""
    prev = None
    for h in MESH_SIZES:
        sol = solve(rotor, h, band_width)
        if prev is not None:
            change = float(np.max(np.abs(_freqs(sol) / _freqs(prev) - 1.0)))
            if change < TOLERANCE:
                sol.update(element_size=h, change_last_refinement=change)
                return sol
        prev = sol
    raise RuntimeError(f"{rotor.name}: mesh not converged to {TOLERANCE} (change {change:.2e})")


def reference(name: str) -> dict:
    """Converge pyBModes on one bundled rotor's reference variant; return the JSON record."""
    import pybmodes

    rotor, dropped = reference_variant(load_rotor(name))
    omega = rotor.rotor.rotor_speed
    out = {
        "rotor": name,
        "variant": dropped,
        "rotor_speed_rad_s": omega,
        "pybmodes_version": pybmodes.__version__,
        "tolerance": TOLERANCE,
    }
    if not rotor.point_masses:
        sol = converged_mesh(rotor)
        freqs, kinds = _freqs(sol), [m["kind"] for m in sol["modes"]]
        out["mesh"] = {
            "element_size_fraction_of_blade": sol["element_size"],
            "n_elements": sol["n_elements"],
            "step_gap_fraction_of_blade": STEP_GAP,
        }
        out["change_between_last_two_refinements"] = sol["change_last_refinement"]
    else:
        widths, per_width = [], []
        for w in BAND_WIDTHS:
            sol = converged_mesh(rotor, w)
            widths.append(w)
            per_width.append(sol)
        f = np.array([_freqs(s) for s in per_width])
        kinds = [m["kind"] for m in per_width[-1]["modes"]]
        for s in per_width:
            if [m["kind"] for m in s["modes"]] != kinds:
                raise RuntimeError(f"{name}: mode order changes with the band width")
        # Richardson twice (f = f0 + a w + b w^2, halving w): the tip band is O(w).
        r1 = 2 * f[1:] - f[:-1]
        r2 = (4 * r1[1:] - r1[:-1]) / 3
        freqs = r2[-1]
        out["mesh"] = {
            "element_size_fraction_of_blade": [s["element_size"] for s in per_width],
            "n_elements": [s["n_elements"] for s in per_width],
            "elements_per_band": BAND_ELEMENTS,
            "step_gap_fraction_of_blade": STEP_GAP,
            "change_between_last_two_refinements": [s["change_last_refinement"] for s in per_width],
        }
        out["point_masses_as_bands"] = {
            "band_widths_fraction_of_blade": widths,
            "frequency_hz_per_width": f.tolist(),
            "extrapolation": "Richardson in w to second order (w halved): f0 + a w + b w^2",
            "change_last_two_extrapolations": float(np.max(np.abs(r2[-1] / r2[-2] - 1.0))),
        }
        out["change_between_last_two_refinements"] = max(
            out["point_masses_as_bands"]["change_last_two_extrapolations"],
            *out["mesh"]["change_between_last_two_refinements"],
        )
    counts = {}
    out["modes"] = []
    for fhz, kind in zip(freqs, kinds, strict=True):
        counts[kind] = counts.get(kind, 0) + 1
        out["modes"].append(
            {
                "kind": kind,
                "order": counts[kind],
                "frequency_hz": float(fhz),
                "frequency_per_rev": float(2 * np.pi * fhz / omega),
            }
        )
    return out


def sign_check(name: str = "bo105-baseline") -> float:
    """Largest relative change of the first six frequencies when the twist sign flips."""
    rotor, _ = reference_variant(load_rotor(name))
    flipped = rotor.model_copy(
        update={
            "blade": rotor.blade.model_copy(
                update={"twist_deg": [-t for t in rotor.blade.twist_deg or [0.0]]}
            )
        }
    )
    a, b = solve(rotor, MESH_SIZES[2]), solve(flipped, MESH_SIZES[2])
    return float(np.max(np.abs(_freqs(a) / _freqs(b) - 1.0)))


SETTINGS = ((4, 4, 3), (6, 6, 4), (8, 8, 5), (12, 12, 8), (16, 16, 10))


def error_table(refs: list[dict]) -> str:
    """Rotorlab's relative errors (first six frequencies) against the references."""
    from rotorlab.analyses.modes import rotating_modes
    from rotorlab.structure.beam import StructureSettings

    lines = []
    for ref in refs:
        rotor, _ = reference_variant(load_rotor(ref["rotor"]))
        head = "  ".join(f"{m['kind'][:4]}{m['order']:<6d}" for m in ref["modes"])
        lines.append(f"{ref['rotor']} (variant: {'; '.join(ref['variant'])})")
        lines.append(
            "  ref Hz         " + "  ".join(f"{m['frequency_hz']:<10.4f}" for m in ref["modes"])
        )
        lines.append("  n_f/n_l/n_t    " + head)
        for s in SETTINGS:
            res = rotating_modes(rotor, settings=StructureSettings(*s))
            got = res.modes[:N_FREQUENCIES]
            errs = []
            for g, m in zip(got, ref["modes"], strict=True):
                mark = "" if g.label == m["kind"] else "*"
                errs.append(f"{100 * (g.frequency_hz / m['frequency_hz'] - 1):+8.4f}%{mark:1s}")
            lines.append(f"  {s[0]:>2d}/{s[1]:>2d}/{s[2]:>2d}       " + "  ".join(errs))
    lines.append("(* rotorlab labels this mode differently)")
    return "\n".join(lines)


def main():
    """Build the references, print the comparison, write the JSON."""
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--no-write", action="store_true", help="print only")
    args = p.parse_args()
    refs = [reference(name) for name in ROTORS]
    for ref in refs:
        print(
            f"{ref['rotor']}: change between the last two refinements "
            f"{ref['change_between_last_two_refinements']:.1e}"
        )
        for m in ref["modes"]:
            print(
                f"  {m['kind']:8s}{m['order']}  {m['frequency_hz']:10.5f} Hz  "
                f"{m['frequency_per_rev']:8.5f}/rev"
            )
    flip = sign_check()
    print(f"twist sign flipped (cg kept): largest frequency change {flip:.1e}")
    print(error_table(refs))
    if not args.no_write:
        OUTPUT.parent.mkdir(parents=True, exist_ok=True)
        doc = {
            "source": "pyBModes (Python port of NREL BModes; Bir, NREL/TP-500-39133, 2005), "
            "built by scripts/structure_reference.py",
            "linearized_about": "undeformed blade, collective pitch 0, nominal rotor speed",
            "twist_sign_check_max_change": flip,
            "rotors": {ref["rotor"]: ref for ref in refs},
        }
        OUTPUT.write_text(json.dumps(doc, indent=2) + "\n")
        print(f"wrote {OUTPUT.relative_to(REPO)}")


if __name__ == "__main__":
    main()
