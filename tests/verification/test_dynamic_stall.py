"""Separated flow of a section (Beddoes-Leishman, Hansen-Gaunaa-Madsen state-space form).

Sources: Kirchhoff's flat-plate separation law ``C_L = C_La (alpha - alpha_0) ((1 +
sqrt f) / 2)^2`` (Thwaites; Leishman & Beddoes, J. AHS 34(3), 1989, eq. 10), inverted for a
polar built from a known ``f(alpha)``; the steady (very slow) limit, where any lag model
must return the static polar; attached flow, where the separation point stays 1.
"""

import numpy as np
import pytest

from rotorlab.aero.dynamic_stall import SeparatedFlow, StaticSeparation
from rotorlab.analyses.airfoil import pitching_airfoil

SLOPE, ALPHA0 = 6.2, np.radians(-1.0)


def _kirchhoff_polar():
    """Return a polar whose separation point is the logistic ``f(alpha)`` (closed form)."""
    alpha = np.radians(np.arange(-10.0, 40.01, 0.1))
    f = 1.0 / (1.0 + np.exp((alpha - np.radians(16.0)) / np.radians(1.0)))
    cl = SLOPE * (alpha - ALPHA0) * ((1 + np.sqrt(f)) / 2) ** 2
    return alpha, f, cl


def test_kirchhoff_separation_point_is_recovered_from_the_polar():
    alpha, f, cl = _kirchhoff_polar()
    static = StaticSeparation.from_polar(alpha, cl, attached=(-4.0, 6.0))
    assert static.alpha0 == pytest.approx(ALPHA0, abs=1e-4)
    # the fit range is attached (f > 1 - 2e-5 there)
    assert static.lift_slope == pytest.approx(SLOPE, rel=1e-4)
    away = np.abs(alpha - ALPHA0) > np.radians(1.0)
    np.testing.assert_allclose(static.separation[away], f[away], atol=1e-3)
    # and the blend gives back the static lift at the static separation point (to a few
    # 1e-6 where the polar is a hair above the fitted line and f is clipped at 1)
    np.testing.assert_allclose(static.lift(alpha, static.f(alpha)), cl, atol=1e-5)


def _table():
    alpha, _, cl = _kirchhoff_polar()
    return {"alpha_deg": np.degrees(alpha), "cl": cl, "cd": 0.01 + 0.0 * cl, "cm": 0.0 * cl}


def test_slow_oscillations_converge_to_the_static_polar():
    # The lags are first order in the rate: the loop's largest distance from the static
    # lift at the pitch angle halves when the frequency does (k = 2e-3 and 1e-3).
    table = _table()
    err = []
    for freq in (0.04, 0.02):
        loop = pitching_airfoil(table, mean_deg=14.0, amplitude_deg=10.0, frequency_hz=freq,
                                speed=30.0, chord=0.5, cycles=2,
                                steps_per_cycle=round(1.0 / freq / 0.01))  # fmt: skip
        static = np.interp(loop.alpha_deg, table["alpha_deg"], table["cl"])
        err.append(np.abs(loop.cl - static).max())
    assert err[0] / err[1] == pytest.approx(2.0, rel=0.1)
    assert err[1] < 0.03


def test_attached_flow_keeps_the_separation_point_at_one():
    table = _table()
    kw = {"mean_deg": 2.0, "amplitude_deg": 2.0, "frequency_hz": 5.0, "speed": 30.0,
          "chord": 0.5, "cycles": 3, "steps_per_cycle": 720}  # fmt: skip
    sep = pitching_airfoil(table, model="separated", **kw)
    att = pitching_airfoil(table, model="attached", **kw)
    # (the attached lift is the fitted line there, within 1e-5 of the polar)
    np.testing.assert_allclose(sep.cl, att.cl, atol=2e-5)
    assert np.ptp(att.cl - np.interp(att.alpha_deg, table["alpha_deg"], table["cl"])) > 0.01


def test_the_separated_flow_lags_stall_and_reattachment():
    # Into stall and out (mean 14 deg, amplitude 10 deg, k = 0.1): the upstroke keeps more
    # lift than the static polar past the static stall, the downstroke less.
    table = _table()
    loop = pitching_airfoil(table, mean_deg=14.0, amplitude_deg=10.0, frequency_hz=2.0,
                            speed=30.0, chord=0.5)  # fmt: skip
    static = np.interp(loop.alpha_deg, table["alpha_deg"], table["cl"])
    up = np.gradient(loop.alpha_deg) > 0
    near = np.abs(loop.alpha_deg - 18.0) < 1.0
    assert (loop.cl - static)[up & near].min() > 0.05
    assert (loop.cl - static)[~up & near].max() < -0.05


def test_bad_time_constants_are_refused():
    with pytest.raises(ValueError, match="pressure_lag"):
        SeparatedFlow(pressure_lag=0.0)


# --- the separated flow in the blade -------------------------------------------------


@pytest.fixture(scope="module")
def separated_trim():
    from rotorlab.aero.unsteady import IndicialGreenberg
    from rotorlab.analyses.trim import TrimSettings, trim
    from rotorlab.definition import load_rotor
    from rotorlab.definition.flight import FlightCondition, WindTunnelTrim
    from rotorlab.model import AeroSettings
    from rotorlab.structure.beam import StructureSettings

    section = IndicialGreenberg(spanwise_terms=6, separated=SeparatedFlow())
    return trim(load_rotor("bo105-baseline"), FlightCondition(advance_ratio=0.15, shaft_tilt_deg=-3.0),
                WindTunnelTrim(thrust=20000.0), aero=AeroSettings(section=section),
                structure=StructureSettings(3, 3, 2), settings=TrimSettings(harmonics=16))  # fmt: skip


def test_blade_jacobians_with_separated_flow_match_complex_step(separated_trim):
    from tests.reference.complex_step import trimmed_jacobian_errors

    model = separated_trim.model
    assert model.lag.n_terms == 5 and model.aero_name == "dynamic-stall"
    assert max(trimmed_jacobian_errors(separated_trim, [0.3, 2.0, 4.0]).values()) < 1e-12


def test_blade_with_separated_flow_stays_on_its_time_marched_orbit(separated_trim):
    # HB and time marching (RK4, 1024 steps a revolution, modal + attached + separated
    # states) agree over a revolution from the harmonic-balance state.
    from tests.reference.shooting import marched_orbit_errors

    assert max(marched_orbit_errors(separated_trim).values()) < 1e-6


def test_steady_hover_with_separated_flow_is_the_static_polar():
    # In a steady flow the separation sits at the static polar's (f = f_st) and the blend
    # returns the tables' lift: the trim is the quasi-steady one (one state per node).
    from rotorlab.aero.unsteady import IndicialGreenberg

    from .test_unsteady_coupling import hover_trims

    qs, ds = hover_trims(IndicialGreenberg(spanwise_terms=None, separated=SeparatedFlow()), 1)
    for k, v in qs.controls.items():
        assert ds.controls[k] == pytest.approx(v, abs=np.radians(1e-4))
