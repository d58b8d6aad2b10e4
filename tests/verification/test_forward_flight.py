"""Forward flight: harmonic balance vs time marching, harmonic convergence, hub filtering."""

import numpy as np
import pytest

from rotorlab.analyses.hubloads import hub_loads_from_root
from rotorlab.analyses.trim import TrimSettings, trim
from rotorlab.definition import load_rotor
from rotorlab.definition.flight import FlightCondition, WindTunnelTrim
from rotorlab.solvers.fourier import harmonics
from rotorlab.structure.beam import StructureSettings

from .uniform_beams import hb_and_shooting

SEED_TARGET = WindTunnelTrim(thrust=25000.0, roll_moment=10.0, pitch_moment=10.0)


def _baseline_trim(advance_ratio, shaft_tilt_deg, structure):
    """Trim bo105-baseline to the seed's wind-tunnel target with six harmonics."""
    flight = FlightCondition(advance_ratio=advance_ratio, shaft_tilt_deg=shaft_tilt_deg)
    return trim(load_rotor("bo105-baseline"), flight, SEED_TARGET, structure=structure,
                settings=TrimSettings(harmonics=6))  # fmt: skip


def test_harmonic_balance_equals_time_marching_on_the_elastic_bo105():
    # Independent method: the same residual marched in time (RK4, 256 steps/rev) with the
    # periodic state found by shooting, started from rest; the periodic solutions agree.
    tr = _baseline_trim(0.15, 2.0, StructureSettings(3, 3, 2))
    q_hb, q_sh, _ = hb_and_shooting(tr.model, tr.operating_point())
    assert np.abs(q_hb - q_sh).max() / np.abs(q_hb).max() < 1e-6


@pytest.fixture(scope="module")
def nbrev_by_harmonics():
    out = {}
    for h in (4, 5, 6, 8, 16):
        tr = trim(
            load_rotor("bo105-smart"),
            FlightCondition(advance_ratio=0.25, shaft_tilt_deg=4.0),
            SEED_TARGET,
            settings=TrimSettings(harmonics=h),
        )
        # The raw summation: tr.hub refuses N/rev loads below blades + 1 harmonics.
        nb = hub_loads_from_root(tr.root_coefficients, tr.model.beam.root, 4).nbrev()
        out[h] = np.array(
            [nb[k] for k in ("in_plane_force", "out_of_plane_force", "in_plane_moment", "torque")]
        )
    return out


def test_nbrev_hub_loads_converge_from_five_harmonics(nbrev_by_harmonics):
    # 4/rev hub loads need the 3, 4 and 5/rev blade loads: converged to 1 % (against
    # H = 16) from H = 5; H = 4 misses the in-plane moment by more than that (1.8 %).
    ref = nbrev_by_harmonics[16]
    for h in (5, 6, 8):
        assert np.all(np.abs(nbrev_by_harmonics[h] / ref - 1) < 0.01), (
            h,
            nbrev_by_harmonics[h],
            ref,
        )
    assert np.abs(nbrev_by_harmonics[4] / ref - 1).max() > 0.01


# One blade's root load with a single harmonic, and the 4/rev hub load it gives, for
# N = 4 (Johnson, Helicopter Theory, 1980, sec. 12-2, from the products of the rotation
# e_r = (cos psi, sin psi), e_lead = (-sin psi, cos psi) of docs/conventions.md with the
# harmonic): the fixed frame sees harmonic k of a blade at k +- 1, and N blades keep N/rev
# only.  Entries: (root channel, harmonic, cos or sin, hub channel, expected 4/rev cos and
# sin amplitudes per unit blade amplitude).
TRANSFER = [
    (0, 3, "cos", 0, (2.0, 0.0)),  # S_r cos 3psi -> F_x = N/2 cos 4psi
    (0, 3, "cos", 1, (0.0, 2.0)),  #             -> F_y = N/2 sin 4psi
    (0, 5, "cos", 1, (0.0, -2.0)),  # S_r cos 5psi -> F_y = -N/2 sin 4psi: the rotation sense
    (1, 3, "cos", 0, (0.0, -2.0)),  # S_lead cos 3psi -> F_x = -N/2 sin 4psi
    (1, 3, "cos", 1, (2.0, 0.0)),  #                -> F_y = N/2 cos 4psi
    (2, 4, "cos", 2, (4.0, 0.0)),  # S_z cos 4psi -> F_z = N cos 4psi
    (4, 3, "cos", 4, (2.0, 0.0)),  # M_lead cos 3psi -> M_y = N/2 cos 4psi
    (4, 3, "cos", 3, (0.0, -2.0)),  #                -> M_x = -N/2 sin 4psi
]


@pytest.mark.parametrize(("root", "k", "kind", "hub", "expected"), TRANSFER)
def test_single_harmonic_blade_loads_give_the_textbook_4_per_rev(root, k, kind, hub, expected):
    coef = np.zeros((2 * 6 + 1, 6))
    coef[2 * k - 1 if kind == "cos" else 2 * k, root] = 1.0
    loads = hub_loads_from_root(coef, root_offset=0.0, n_blades=4)
    h = harmonics(loads.loads, 8, axis=0)
    assert h[7, hub] == pytest.approx(expected[0], abs=1e-12)
    assert h[8, hub] == pytest.approx(expected[1], abs=1e-12)
    amp = np.hypot(h[1::2], h[2::2])
    assert np.all(np.delete(amp, 3, axis=0) < 1e-12)  # nothing but 4/rev (and 8/rev: 0 here)


def test_root_offset_turns_vertical_shear_into_hub_moments():
    # S_z cos 3psi at r0: M = r0 e_r x S_z e_z = r0 S_z (sin psi, -cos psi) -> with N = 4,
    # M_x = N r0 / 2 sin 4psi, M_y = -N r0 / 2 cos 4psi.
    coef = np.zeros((13, 6))
    coef[5, 2] = 1.0
    h = harmonics(hub_loads_from_root(coef, root_offset=0.5, n_blades=4).loads, 8, axis=0)
    assert h[8, 3] == pytest.approx(1.0, abs=1e-12)
    assert h[7, 4] == pytest.approx(-1.0, abs=1e-12)


def test_trimmed_hub_loads_equal_the_blade_by_blade_sum():
    # Independent route: each of the four blades' root loads evaluated at its own azimuth
    # psi + 2 pi m / 4 from the periodic response, rotated into the hub frame by the
    # convention's axes (written out here), and summed in the time domain; compared with
    # the Fourier route of the trim (hub_loads_from_root).  Then only 4/rev survives.
    tr = _baseline_trim(0.25, 4.0, StructureSettings(4, 4, 3))
    model, op = tr.model, tr.operating_point()
    psi = tr.hub.psi
    r0 = model.beam.root
    total = np.zeros((psi.size, 6))
    for m in range(4):
        pm = psi + 2 * np.pi * m / 4
        q, qd, qdd = tr.hb.samples(model.omega, pm)
        root = model.root_loads(q, qd, qdd, pm, op)
        er = np.stack([np.cos(pm), np.sin(pm), 0 * pm], axis=-1)
        el = np.stack([-np.sin(pm), np.cos(pm), 0 * pm], axis=-1)
        ez = np.array([0.0, 0.0, 1.0])
        force = root[:, 0, None] * er + root[:, 1, None] * el + root[:, 2, None] * ez
        moment = root[:, 3, None] * er + root[:, 4, None] * el + root[:, 5, None] * ez
        moment = moment + np.cross(r0 * er, force)
        total += np.concatenate([force, moment], axis=-1)
    scale = np.abs(total).max(axis=0)
    h = harmonics(total, 9, axis=0)
    # The Fourier route takes one blade's root harmonics (up to 11) from the 24 collocation
    # azimuths, so the content above 12/rev aliases into them (measured: up to 4e-4 of
    # each channel's peak); the mean, 4/rev and 8/rev agree to that.
    h_fourier = harmonics(tr.hub.loads, 9, axis=0)
    assert np.all(np.abs(h_fourier - h)[:17] < 1e-3 * scale)
    amp = np.hypot(h[1::2], h[2::2])
    assert np.all(amp[[0, 1, 2, 4, 5, 6]] < 1e-9 * scale)
    assert amp[3].max() > 1.0  # 4/rev is there
