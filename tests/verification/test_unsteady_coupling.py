"""The indicial (Wagner) lag states coupled into the blade: trim, time marching, stability.

Sources: the classic rigid flap equation (Johnson, *Helicopter Theory*, 1980, sec. 9-2)
with the circulatory lift passed through the lift-deficiency transfer function that the
states realize (``WagnerIndicial.lift_deficiency`` at the Laplace variable), solved here by
quadrature and Newton; Wagner's ``phi(inf) = 1`` (a steady section has no lag);
complex-step derivatives; time marching of the same equations (RK4).
"""

import math

import numpy as np
import pytest
from scipy.integrate import quad
from scipy.optimize import newton

from rotorlab.aero.inflow import ConstantInflow
from rotorlab.aero.unsteady import IndicialGreenberg
from rotorlab.analyses.stability import (
    periodic_matrices,
    stability,
    state_matrices,
)
from rotorlab.analyses.trim import TrimSettings, trim
from rotorlab.definition import load_rotor
from rotorlab.definition.flight import FlightCondition, WindTunnelTrim
from rotorlab.model import AeroSettings, RotorModel
from rotorlab.solvers.floquet import Magnus, floquet_from_monodromy
from rotorlab.solvers.time_marching import rk4_first_order
from rotorlab.structure.beam import StructureSettings
from tests.reference.complex_step import complex_step_jacobians, trimmed_jacobian_errors

from .uniform_beams import rigid_hinged_blade, zero_state

R, CHORD, A, OMEGA = 5.0, 0.1, 6.0, 40.0
GAMMA = 8.0
MASS = 1.225 * A * CHORD * R**4 / (GAMMA * R**3 / 3)  # kg/m: Lock number 8


def _rigid_flap_state(terms):
    """Return the rigid articulated blade at rest in still air, its circulatory lift lagged."""
    rotor = rigid_hinged_blade(R, OMEGA, MASS, CHORD, A, name="rigid-flap",
                               root=f"offset = 0.0, lag_spring = {0.25 * OMEGA**2 * MASS * R**3 / 3}")  # fmt: skip
    section = IndicialGreenberg(compressible=False, spanwise_terms=terms, noncirculatory=False,
                                pitch_rate_downwash=False)  # fmt: skip
    model = RotorModel(
        rotor,
        structure=StructureSettings(n_flap=0, n_lag=0, n_torsion=0),
        aero=AeroSettings(section=section, tip_loss=None, compressibility=None),
        inflow=ConstantInflow(0.0),
    )
    return zero_state(model)


def _flap_root_with_lift_deficiency(indicial):
    """Root ``s`` (per rev) of ``s^2 + (gamma / 2) s int_0^1 x^3 C(s, x) dx + 1 = 0``.

    The flap moment of a rigid blade hinged on the axis in hover, its circulatory lift
    lagged by ``C(s, x) = 1 - sum A_i s / (s + e_i x R / b)``: the states'
    ``w_e / w`` at ``lambda = s Omega`` where the section speed is ``Omega x R``.
    """

    def char(s):
        def f(x):
            return x**3 * (1 - sum(a * s / (s + e * x * R / (CHORD / 2))
                                   for a, e in zip(indicial.A, indicial.b, strict=True)))  # fmt: skip

        integral = complex(quad(lambda x: f(x).real, 0, 1, epsabs=1e-15, epsrel=1e-13)[0],
                           quad(lambda x: f(x).imag, 0, 1, epsabs=1e-15, epsrel=1e-13)[0])  # fmt: skip
        return s * s + GAMMA / 2 * s * integral + 1

    return newton(char, complex(-GAMMA / 16, math.sqrt(1 - (GAMMA / 16) ** 2)), tol=1e-14)


@pytest.mark.parametrize(("terms", "rel"), [(None, 1e-9), (8, 1e-5)])
def test_rigid_flap_root_with_the_lagged_lift(terms, rel):
    # One state per node realizes the transfer function exactly (up to the spanwise
    # quadrature); eight spanwise polynomials approximate the lag field's radial shape.
    state = _rigid_flap_state(terms)
    res = stability(state, "floquet")
    (flap,) = [m for m in res.modes if m.label == "flap"]
    eta = complex(flap.real_part_per_rev, flap.frequency_per_rev)
    ref = _flap_root_with_lift_deficiency(state.model.aero.section.indicial)
    assert abs(eta - ref) <= rel * abs(ref)
    # the lag is visible: the quasi-steady root is -gamma/16 + i sqrt(1 - (gamma/16)^2)
    assert abs(ref - complex(-0.5, math.sqrt(0.75))) > 0.02
    assert res.extra["lag_state_roots"] == state.model.lag.size


@pytest.fixture(scope="module")
def unsteady_trim():
    # mu = 0.15: reverse flow stays inside the root cutout, so the periodic response is
    # smooth and the harmonic balance converges spectrally.
    return trim(
        load_rotor("bo105-baseline"),
        FlightCondition(advance_ratio=0.15, shaft_tilt_deg=-3.0),
        WindTunnelTrim(thrust=20000.0),
        aero=AeroSettings(section=IndicialGreenberg(spanwise_terms=6)),
        structure=StructureSettings(3, 3, 2),
        settings=TrimSettings(harmonics=16),
    )


def test_jacobians_match_complex_step(unsteady_trim):
    tr = unsteady_trim
    model, op = tr.model, tr.operating_point()
    psi = np.array([0.3, 2.0, 4.0])
    assert max(trimmed_jacobian_errors(tr, psi).values()) < 1e-12
    x, xd, xdd = tr.hb.samples(model.omega, psi)
    exact = model.jacobians(x, xd, xdd, psi, op)
    n = model.beam.n_dof
    assert np.abs(exact["q"][:, :n, n:]).max() > 0  # the lift does depend on the lag states
    root = model.root_load_jacobians(x, xd, xdd, psi, op)

    def padded(a, b, c, psi):
        loads = model.root_loads(a, b, c, psi, op)
        return np.concatenate([loads, np.zeros((*loads.shape[:-1], a.shape[-1] - 6))], axis=-1)

    ref_root = complex_step_jacobians(padded, x, xd, xdd, psi=psi)
    for k in ("q", "qd", "qdd"):
        r = ref_root[k][..., :6, :]
        np.testing.assert_allclose(root[k], r, rtol=0, atol=1e-12 * np.abs(r).max())


def test_trimmed_solution_is_the_time_marched_orbit(unsteady_trim):
    # March the blade equations (modal and lag states, RK4, 1024 steps) for a revolution
    # from the harmonic-balance state at psi = 0: they stay on the harmonic-balance orbit.
    from tests.reference.shooting import marched_orbit_errors

    assert max(marched_orbit_errors(unsteady_trim).values()) < 1e-6


def hover_trims(section, harmonics):
    """Trim bo105-baseline (3/3/2 shape functions) in hover, quasi-steady and with ``section``."""
    rotor = load_rotor("bo105-baseline")
    kw = {"structure": StructureSettings(3, 3, 2), "settings": TrimSettings(harmonics=harmonics)}
    flight, target = FlightCondition(advance_ratio=0.0), WindTunnelTrim(thrust=20000.0)
    return (trim(rotor, flight, target, **kw),
            trim(rotor, flight, target, aero=AeroSettings(section=section), **kw))  # fmt: skip


def test_steady_hover_has_no_lag():
    # Wagner's phi(inf) = 1: in hover (axisymmetric, steady) every lag state equals its
    # section's downwash and the trim is the quasi-steady one.
    qs, us = hover_trims(IndicialGreenberg(spanwise_terms=None), 2)
    for k, v in qs.controls.items():
        assert us.controls[k] == pytest.approx(v, abs=1e-10)
    n = qs.model.beam.n_dof
    np.testing.assert_allclose(us.hb.coefficients[:, :n], qs.hb.coefficients, atol=1e-10)


def test_floquet_equals_mbc_in_hover_with_lag_states():
    tr = trim(load_rotor("bo105-baseline"), FlightCondition(advance_ratio=0.0),
              WindTunnelTrim(thrust=20000.0), structure=StructureSettings(3, 3, 2),
              aero=AeroSettings(section=IndicialGreenberg(spanwise_terms=4)),
              settings=TrimSettings(harmonics=2))  # fmt: skip
    fl = stability(tr, "floquet")
    mb = stability(tr, "mbc")
    assert fl.time_invariant and mb.time_invariant
    for m in fl.modes:
        same = [x for x in mb.modes if (x.label, x.order) == (m.label, m.order)]
        assert len(same) == 4
        for x in same:
            assert x.real_part_per_s == pytest.approx(m.real_part_per_s, rel=1e-8, abs=1e-10)


def test_forward_flight_perturbation_decays_at_the_floquet_rate(unsteady_trim):
    # Floquet of the periodic mixed-order system (lag-state roots left out) against the
    # marched blade equations: a small perturbation along the lag-1 Floquet mode, its
    # projection on that mode decays revolution by revolution at the reported rate.
    tr = unsteady_trim
    res = stability(tr, "floquet")
    assert not res.time_invariant and res.extra["lag_state_roots"] == tr.model.lag.size
    lag1 = next(m for m in res.modes if (m.label, m.order) == ("lag", 1))
    model, op = tr.model, tr.operating_point()
    n = model.beam.n_dof
    T = 2 * np.pi / model.omega
    first = model.first_order

    def A(t):
        return state_matrices(*periodic_matrices(tr, model.omega * np.asarray(t)), first)

    phi, _ = Magnus(steps=256).monodromy(A, T)
    fl = floquet_from_monodromy(phi, T)
    k = int(np.argmin(np.abs(fl.exponents.real - lag1.real_part_per_s)))
    left = np.linalg.inv(fl.vectors)[k]
    x0, xd0, _ = tr.hb.samples(model.omega, np.array([0.0]))
    y_ref = np.concatenate([x0[0, :n], xd0[0, :n], x0[0, n:]])
    dy = np.real(fl.vectors[:, k])
    dy *= 1e-6 * np.abs(y_ref).max() / np.abs(dy).max()
    y = np.stack([y_ref, y_ref + dy])
    steps, amps = 256, []
    for _ in range(4):
        amps.append(abs(left @ (y[1] - y[0])))
        y = rk4_first_order(lambda t, yy: model.state_rate(t, yy, op), y, 0.0, T / steps, steps)
    rate = np.log(amps[-1] / amps[0]) / (3 * T)
    assert rate == pytest.approx(lag1.real_part_per_s, rel=0.02)


def test_floquet_with_lag_states_finds_the_blade_modes_that_mbc_finds():
    # HART II MN (mu = 0.15, 3/rev HHC): every blade mode below 6/rev, lag-state roots left
    # out, at the frequency of the constant-coefficient (MBC collective) mode of its name
    # (the pairing once gave lag 2 the branch 1.34/rev against MBC's 4.66), and the
    # Floquet real parts within the periodic system's spread of MBC's four coordinates.
    from rotorlab.definition.study import load_study

    study, base = load_study("hart2-mn")
    tr = trim(load_rotor(study.rotors[0], relative_to=base), study.flights[0], study.target,
              aero=AeroSettings(section=IndicialGreenberg()),
              settings=TrimSettings(harmonics=10))  # fmt: skip
    fl = [m for m in stability(tr, "floquet").modes if m.frequency_per_rev < 6]
    mb = stability(tr, "mbc").modes
    assert sorted((m.label, m.order) for m in fl) == [
        ("flap", 1), ("flap", 2), ("flap", 3), ("lag", 1), ("lag", 2), ("torsion", 1)]
    for m in fl:
        same = [x for x in mb if (x.label, x.order) == (m.label, m.order)]
        coll = next(x for x in same if x.mbc == "collective")
        assert m.frequency_per_rev == pytest.approx(coll.frequency_per_rev, abs=0.05)
        spread = [x.real_part_per_s for x in same]
        margin = 0.5 * (max(spread) - min(spread)) + 0.1 * abs(coll.real_part_per_s)
        assert min(spread) - margin <= m.real_part_per_s <= max(spread) + margin


def test_instant_lag_states_with_dynamic_inflow_are_quasi_steady():
    # Exponents 1000 times Wagner's: the states follow the downwash within microseconds,
    # so the rotor with lag states and Pitt-Peters inflow (MBC) has the quasi-steady
    # rotor's modes and inflow roots (the lift deficiency at k / e ~ 1e-5 is gone).  In
    # hover, where the multiblade system is time-invariant and MBC exact: in forward
    # flight the constant-coefficient approximation of the system with lag states is not
    # that of the system without them (the average of a product of periodic terms), so
    # the cyclic and differential modes differ there by the approximation itself.
    from rotorlab.aero.dynamic_inflow import PittPeters
    from rotorlab.aero.unsteady import WagnerIndicial

    fast = WagnerIndicial(A=WagnerIndicial().A, b=tuple(1e3 * e for e in WagnerIndicial().b))
    out = {}
    for name, aero in (("qs", AeroSettings()),
                       ("fast", AeroSettings(section=IndicialGreenberg(indicial=fast, spanwise_terms=12)))):  # fmt: skip
        tr = trim(load_rotor("bo105-baseline"), FlightCondition(advance_ratio=0.0),
                  WindTunnelTrim(thrust=25000.0), structure=StructureSettings(3, 3, 2), aero=aero,
                  settings=TrimSettings(harmonics=2))  # fmt: skip
        out[name] = stability(tr, "mbc", dynamic_inflow=PittPeters())
        assert out[name].time_invariant
    assert out["fast"].extra["lag_state_roots"] > 0
    for m in out["qs"].modes:
        (same,) = [x for x in out["fast"].modes if (x.label, x.order, x.mbc) == (m.label, m.order, m.mbc)]
        # 12 spanwise polynomials: the instant states are the projection of the downwash
        # (0.3 % on the lag-3 real part, 0.02 % on flap 1's)
        assert same.real_part_per_s == pytest.approx(m.real_part_per_s, rel=5e-3, abs=1e-4)
        assert same.frequency_per_rev == pytest.approx(m.frequency_per_rev, rel=5e-4, abs=1e-4)
    qs_inflow = sorted(r["real_part_per_s"] for r in out["qs"].extra["inflow_modes"])
    fast_inflow = sorted(r["real_part_per_s"] for r in out["fast"].extra["inflow_modes"])
    np.testing.assert_allclose(fast_inflow, qs_inflow, rtol=1e-3)


def test_floquet_keeps_the_flap_root_when_a_lag_state_is_slow():
    # A wide chord (0.5 m on R = 5 m) and aerodynamic nodes from 0.09 m: the slowest lag
    # root (U e_1 / b at the innermost node) is slower than the flap mode's decay, and the
    # Floquet path once took it for flap 1 (-0.008/rev against -0.510) with the
    # continuation started at a fixed factor.  Reference: MBC at mu = 0.02, which for
    # this blade agrees with the hover closed form to 1e-4 (review of the lag states).
    chord = 0.5
    mass = 1.225 * A * chord * R**4 / (GAMMA * R**3 / 3)
    rotor = rigid_hinged_blade(R, OMEGA, mass, chord, A, name="wide-rigid-flap",
                               root=f"offset = 0.0, lag_spring = {0.25 * OMEGA**2 * mass * R**3 / 3}")  # fmt: skip
    section = IndicialGreenberg(compressible=False, spanwise_terms=None, noncirculatory=False,
                                pitch_rate_downwash=False)  # fmt: skip
    coarse = StructureSettings(n_flap=0, n_lag=0, n_torsion=0, max_segment_fraction=0.25,
                               points_per_segment=4)  # fmt: skip
    model = RotorModel(
        rotor,
        structure=coarse,
        aero=AeroSettings(section=section, tip_loss=None, compressibility=None),
        inflow=ConstantInflow(0.0),
    )
    state = zero_state(model, mu=0.02)
    (fl,) = [m for m in stability(state, "floquet").modes if m.label == "flap"]
    mbc = next(m for m in stability(state, "mbc").modes
               if m.label == "flap" and m.mbc == "collective")  # fmt: skip
    assert fl.real_part_per_rev == pytest.approx(mbc.real_part_per_rev, rel=1e-3)
    assert fl.frequency_per_rev == pytest.approx(mbc.frequency_per_rev, rel=1e-3)
