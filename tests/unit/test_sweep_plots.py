"""The sweep maps' axes speak the user's terms: a swept field's name and unit, markers whole."""

from __future__ import annotations

import itertools
from importlib import resources

import pytest
from matplotlib.figure import Figure

from rotorlab.definition.sweep import load_sweep
from rotorlab.results.sweep_plots import feasibility_maps, parameter_label

SWEEPS = resources.files("rotorlab.data") / "sweeps"


def _sweep(name):
    return load_sweep(str(SWEEPS / f"{name}.toml"))[0]


def test_labels_name_the_field_and_its_unit():
    """``point_masses.M.mass`` is "point mass M: mass, kg", not the path."""
    tip = {p.path: parameter_label(p) for p in _sweep("smart-tip-mass").parameters}
    assert tip == {"point_masses.M.mass": "point mass M: mass, kg",
                   "point_masses.M.vertical_offset": "point mass M: vertical offset, m",
                   "flight.advance_ratio": "advance ratio mu"}  # fmt: skip
    inboard = _sweep("smart-inboard-masses").parameters[0]
    assert parameter_label(inboard) == "point masses m1, m2: mass, kg"  # with also = m2
    gaps = {p.path: parameter_label(p) for p in _sweep("seed-section2-gaps").parameters}
    assert gaps["blade.flap_stiffness"] == "blade flap stiffness EI x factor (0.85-1)"


@pytest.mark.parametrize("name", sorted(p.name[:-5] for p in SWEEPS.iterdir()
                                        if p.name.endswith(".toml")))  # fmt: skip
def test_every_bundled_parameter_gets_a_human_label(name):
    """No bundled sweep's axis falls back to its raw path."""
    for p in _sweep(name).parameters:
        label = parameter_label(p)
        assert p.path not in label and "_" not in label, (p.path, label)


def test_map_axes_carry_the_labels_and_every_marker_is_inside(tmp_path, monkeypatch):
    """The map of a 4 x 3 grid: labelled axes; the corner cases' markers drawn whole.

    Before, the filled contours set the limits to the swept range, so a marker at a corner
    (mass 0 or 1.5 kg, offset 0 or 0.02 m) was cut in half by the axes.
    """
    figs = []
    save = Figure.savefig
    monkeypatch.setattr(Figure, "savefig",
                        lambda self, *a, **k: (figs.append(self), save(self, *a, **k))[1])  # fmt: skip
    sweep = _sweep("smart-tip-mass")
    records = [
        {"case_id": i, "status": "ok", "error": None,
         "params": {"point_masses.M.mass": m, "point_masses.M.vertical_offset": z,
                    "flight.advance_ratio": mu},
         "metrics": {"least_damping_per_s": -0.3 + 0.15 * m,
                     "delta_theta_deg": -0.1 - 0.4 * m * z / 0.02, "vertical_4rev_N": 11 + m}}
        for i, (m, z, mu) in enumerate(itertools.product([0, 0.5, 1, 1.5], [0, 0.01, 0.02],
                                                         [0.15, 0.25]))
    ]  # fmt: skip
    paths = feasibility_maps(sweep, records, tmp_path)
    assert len(paths) == 2 and len(figs) == 2
    panels = [ax for ax in figs[0].axes if ax.get_label() != "<colorbar>"]
    assert len(panels) == 3
    for ax in panels:
        assert ax.get_xlabel() == "point mass M: mass, kg"
        assert ax.get_ylabel() == "point mass M: vertical offset, m"
        (x0, x1), (y0, y1) = ax.get_xlim(), ax.get_ylim()
        assert x0 < 0.0 and x1 > 1.5 and y0 < 0.0 and y1 > 0.02
    assert "advance ratio mu = 0.15" in figs[0].get_suptitle()
