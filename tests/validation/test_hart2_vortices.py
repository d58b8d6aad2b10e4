"""HART II tip-vortex centres (PIV) against the free wake (docs/validation.md).

Measured: HART II, DNW 2001, PIV vortex centres in planes of constant y
(``rotorlab/data/validation/hart2-vortex-positions.csv``, provenance in its header).
The crossing of a plane by a filament is checked against a helix in closed form; the
comparison's tolerance is the blade chord (0.121 m) on the RMS vertical miss: a miss of
a chord is the scale at which blade-vortex-interaction loading changes (docs/validation.md),
so a wake off by more is not one to predict BVI with.  It is not set from the computed
value (RMS 0.086 m when written).
"""

import math

import numpy as np
import pytest

from rotorlab.analyses.validation import read_dataset, vortex_crossings

CHORD = 0.121  # m, the HART II blade


def test_the_measured_centres_lie_in_their_planes():
    """Each centre's y is near its plane's nominal y/R (R = 2 m), on the side the file says.

    The zone titles' y/R are nominal: the centres of a zone sit up to 0.045 R from it
    (MV, "y/R = 0.85"), so 0.05 R; the comparison uses each centre's own y.
    """
    col = read_dataset("hart2-vortex-positions")["columns"]
    assert len(col["case"]) == 142 and set(col["case"]) == {"BL", "MN", "MV"}
    y_over_r = col["y_m"] / 2.0
    assert np.all(np.abs(y_over_r - col["plane_y_over_R"]) < 0.05)
    adv = col["side"] == "advancing"
    assert np.all(col["y_m"][adv] > 0) and np.all(col["y_m"][~adv] < 0)
    assert np.all((col["psi_deg"] >= 0) & (col["psi_deg"] < 90))


class _Helix:
    """A rigid helical tip vortex per blade: radius r, descent k per radian of age."""

    def __init__(self, n=72, ages=145, r=2.0, k=0.03, n_blades=4):
        psi = np.arange(n) * 2 * np.pi / n
        zeta = np.arange(ages) * 2 * np.pi / n
        ang = psi[:, None] - zeta[None, :]
        self.geometry = np.stack([r * np.cos(ang), r * np.sin(ang), -k * zeta[None, :] + 0 * ang],
                                 axis=-1)  # fmt: skip
        self.far = self.geometry[:, -1:]
        self.n_blades, self.r, self.k = n_blades, r, k


def test_crossings_of_a_helix_in_closed_form():
    """Crossings of a rigid helix match the closed form.

    Blade b at psi_b: the filament r (cos, sin)(psi_b - zeta) crosses y0 where
    sin(psi_b - zeta) = y0 / r, so x = +-sqrt(r^2 - y0^2) and z = -k zeta.
    """
    wake = _Helix()
    psi, y0 = 20.0, 1.4
    got = vortex_crossings(wake, psi, y0)
    assert len(got)
    for x, z, b, age in got:
        zeta = math.radians(age)
        angle = math.radians(psi + 90 * b) - zeta
        assert wake.r * math.sin(angle) == pytest.approx(y0, abs=2e-3 * wake.r)  # chord error
        assert z == pytest.approx(-wake.k * zeta, abs=1e-9)
        assert abs(x) == pytest.approx(math.sqrt(wake.r**2 - y0**2), abs=0.02)
    # every blade's filament crosses the plane twice per revolution of age (two turns kept)
    assert len(got) == 4 * 2 * 2


@pytest.fixture(scope="module", params=["BL", "MN", "MV"])
def comparison(request):
    """Return a case's count of measured vortices and its coupled wake's comparison."""
    from rotorlab.aero.freewake.wake import FreeWakeSettings
    from rotorlab.analyses.freewake import free_wake_trim
    from rotorlab.analyses.trim import TrimSettings
    from rotorlab.analyses.validation import hart2_vortex_comparison
    from rotorlab.definition import load_rotor
    from rotorlab.definition.study import load_study

    case = request.param
    study, _ = load_study(f"hart2-{case.lower()}")
    fw = free_wake_trim(load_rotor(study.rotors[0]), study.flights[0], study.target,
                        settings=TrimSettings(harmonics=study.numerics.harmonics),
                        wake=FreeWakeSettings(azimuth_step_deg=study.numerics.wake_step_deg,
                                              free_turns=study.numerics.wake_turns))  # fmt: skip
    col = read_dataset("hart2-vortex-positions")["columns"]
    return int(np.sum(col["case"] == case)), hart2_vortex_comparison(fw.wake, case)


def test_every_measured_vortex_has_a_computed_crossing(comparison):
    n, cmp = comparison
    assert cmp["paired"] == cmp["measured"] == n


def test_free_wake_vortex_heights_within_a_chord_rms(comparison):
    """Within a chord RMS, also with the 3/rev HHC (MN, MV).

    Their coupled trims converge since the tip vortex carries the net circulation of a
    tip loaded against the rotor.
    """
    _, cmp = comparison
    assert cmp["all"]["rms_dz_m"] < CHORD
