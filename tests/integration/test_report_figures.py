"""The study report's and the stability command's figures read as they should.

Each figure is drawn from the smoke study's ``results.json`` (or hand-made stability
results) and inspected as matplotlib objects before it is closed: axis scales and labels,
where the legend sits, which line is on top.
"""

from __future__ import annotations

import json
from types import SimpleNamespace

import numpy as np
import pytest
from matplotlib.figure import Figure

from rotorlab.results import plots, study_report


@pytest.fixture
def drawn(monkeypatch):
    """Record every figure saved (it is still written)."""
    figs = []
    save = Figure.savefig

    def record(self, *a, **k):
        figs.append(self)
        return save(self, *a, **k)

    monkeypatch.setattr(Figure, "savefig", record)
    return figs


@pytest.fixture
def results(smoke_study):
    return json.loads((smoke_study / "results.json").read_text())


def _renderer(fig):
    """Draw a closed figure again on an Agg canvas and return its renderer."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    FigureCanvasAgg(fig).draw()
    return fig.canvas.get_renderer()


def _overlap(a, b) -> bool:
    return a.x0 < b.x1 and b.x0 < a.x1 and a.y0 < b.y1 and b.y0 < a.y1


def test_hub_load_legend_covers_no_bar(results, drawn, tmp_path):
    """The 4/rev bars' legend is the figure's, below the panels, clear of every bar."""
    study_report.figure_hub_loads(results, 0.25, tmp_path / "h.png")
    fig = drawn[-1]
    r = _renderer(fig)
    assert all(ax.get_legend() is None for ax in fig.axes)
    (legend,) = fig.legends
    box = legend.get_window_extent(r)
    bars = [p.get_window_extent(r) for ax in fig.axes for p in ax.patches]
    assert len(bars) == 2 * 3 * 4 and not any(_overlap(box, b) for b in bars)


def test_rotor_properties_show_both_rotors_plain_ticks_and_apart_labels(results, drawn, tmp_path):
    """Two rotors with the same blade: both lines visible; linear axes; mass labels apart.

    The smoke study's rotors share every blade property (the smart one only adds point
    masses), so the second line lies on the first: it is drawn dashed and narrower on
    top of a wide solid one.  The mass per length spans 5.6-6.5 kg/m: a linear axis
    with plain numbers, not a logarithmic one labelled "6x10^0".
    """
    study_report.figure_rotors(results, tmp_path / "r.png")
    fig = drawn[-1]
    r = _renderer(fig)
    mass = fig.axes[0]
    base, smart = mass.get_lines()[:2]
    assert base.get_linewidth() > smart.get_linewidth() and smart.get_linestyle() == "--"
    assert smart.get_zorder() > base.get_zorder()
    for ax in fig.axes:
        assert ax.get_yscale() == "linear"
        for t in ax.get_yticklabels():
            assert "times" not in t.get_text() and "^" not in t.get_text(), t.get_text()
    labels = [t.get_window_extent(r) for t in mass.texts]
    assert [t.get_text() for t in mass.texts] == ["m1", "m2", "M"]
    assert not any(_overlap(a, b) for i, a in enumerate(labels) for b in labels[i + 1:])
    assert "M 0.40 kg at 1.00 R" in " ".join(t.get_text() for t in fig.texts)


def _stability(mu, modes):
    return SimpleNamespace(advance_ratio=mu, rotor_name="hand-made", method="floquet",
                           modes=[SimpleNamespace(label=lab, order=1, mbc="blade",
                                                  frequency_per_rev=f, real_part_per_s=re,
                                                  damping_ratio=z)
                                  for lab, f, re, z in modes])  # fmt: skip


def test_damping_figure_is_damping_ratio_on_a_scale_where_lag_modes_read(drawn, tmp_path):
    """Damping ratio in % on a log axis: a 0.15 % lag mode and a 20 % torsion mode both read.

    On the old real-part axis the torsion mode at -35 1/s set the scale and the lag modes
    (-0.2 1/s) sat on the zero line; here each decade gets the same height.
    """
    res = [_stability(mu, [("lag", 0.68, -0.3 - mu, 0.010 + 0.01 * mu),
                           ("torsion", 3.9, -35.0, 0.196),
                           ("flap", 1.09, -10.7, 0.215)])
           for mu in (0.0, 0.15, 0.25)]  # fmt: skip
    plots.stability_plot(res, tmp_path / "d.png")
    fig = drawn[-1]
    a1, a2 = fig.axes
    assert "damping ratio" in a1.get_ylabel() and "%" in a1.get_ylabel()
    assert a1.get_yscale() == "log" and a2.get_xscale() == "log"
    lo, hi = a1.get_ylim()
    assert lo < 1.0 and hi > 21.5  # 1 % and 21.5 % both inside
    lag = a1.get_lines()[0].get_ydata()
    assert np.allclose(lag, [1.0, 1.15, 1.25])  # percent, as stored damping_ratio x 100
    # one mode unstable: a symmetric log axis with the boundary drawn
    res[2].modes[0].damping_ratio = -0.002
    plots.stability_plot(res, tmp_path / "d2.png")
    assert drawn[-1].axes[0].get_yscale() == "symlog"
