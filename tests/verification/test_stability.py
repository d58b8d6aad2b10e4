"""Aeroelastic stability.

Rigid flapping closed forms, Liouville, the classic flap equation, time simulation,
Floquet vs multiblade coordinates; the Magnus integrator against closed forms and the
RK4 reference.
"""

import math

import numpy as np
import pytest
from scipy.integrate import quad, solve_ivp
from scipy.linalg import expm

from rotorlab.aero.inflow import ConstantInflow
from rotorlab.analyses.stability import (
    StabilitySettings,
    periodic_matrices,
    stability,
    state_matrices,
)
from rotorlab.analyses.trim import TrimSettings, trim
from rotorlab.definition import load_rotor
from rotorlab.definition.flight import FlightCondition, WindTunnelTrim
from rotorlab.solvers.floquet import (
    RK4,
    Magnus,
    floquet,
    magnus_transition_matrix,
    transition_matrix,
)
from rotorlab.solvers.time_marching import rk4
from rotorlab.structure.beam import StructureSettings

from .uniform_beams import classic_model, rigid_hinged_blade, zero_state

R, CHORD, A, OMEGA = 5.0, 0.1, 6.0, 40.0
GAMMA = 8.0
MASS = 1.225 * A * CHORD * R**4 / (GAMMA * R**3 / 3)  # kg/m



def _rigid_blade(cutout=0.0):
    """Build the rigid articulated blade with the root cutout ``cutout`` (fraction of R).

    Zero offset, a soft lag spring (lag at ~0.5/rev so the lag mode stays away from the
    flap mode).
    """
    return rigid_hinged_blade(R, OMEGA, MASS, CHORD, A, name="rigid-flap",
                              root=f"offset = 0.0, lag_spring = {0.25 * OMEGA**2 * MASS * R**3 / 3}",
                              rotor_extra=f"root_cutout = {cutout * R}")  # fmt: skip


def _stiff_constant_system():
    """Three damped oscillators at 1, 20 and 60 rad/s: ``[[0, I], [-K, -C]]``."""
    k = np.diag([1.0, 400.0, 3600.0])
    c = np.diag([0.1, 0.4, 1.2])
    return np.block([[np.zeros((3, 3)), np.eye(3)], [-k, -c]])


@pytest.mark.parametrize("order", [4, 6])
def test_magnus_is_exact_for_a_constant_stiff_system(order):
    # Closed form: Phi(T) = exp(A T).  Four steps over 60 / (2 pi) * T ~ 19 cycles of the
    # fastest mode: the exponential of each step is exact whatever the eigenvalues, where
    # RK4 with the same four steps blows up.
    a = _stiff_constant_system()
    period = 2.0

    def A(t):
        return np.broadcast_to(a, (np.size(t), 6, 6))

    exact = expm(a * period)
    phi = magnus_transition_matrix(A, period, 4, order)
    assert np.abs(phi - exact).max() < 1e-12 * np.abs(exact).max()
    t = np.linspace(0, period, 9)
    rk4_phi = transition_matrix(A(t), period)
    assert np.abs(rk4_phi - exact).max() > 1.0


def _mathieu(t):
    """Damped Mathieu-type system, period pi: y'' + (0.1 - 0.05 sin 2t) y' + (2 - 1.2 cos 2t) y = 0."""
    t = np.asarray(t, float)
    out = np.zeros((t.size, 2, 2))
    out[:, 0, 1] = 1.0
    out[:, 1, 0] = -(2.0 - 1.2 * np.cos(2 * t))
    out[:, 1, 1] = -(0.1 - 0.05 * np.sin(2 * t))
    return out


@pytest.mark.parametrize("order", [4, 6])
def test_magnus_converges_at_its_order_on_a_mathieu_equation(order):
    # Reference: scipy DOP853 at rtol 1e-13 (independent integrator).  The error of the
    # transition matrix falls by 2^order per halving of the step (observed 4.00 and 5.99).
    def rhs(t, y):
        return (_mathieu([t])[0] @ y.reshape(2, 2)).ravel()

    ref = solve_ivp(rhs, (0, np.pi), np.eye(2).ravel(), method="DOP853", rtol=1e-13, atol=1e-14)
    ref = ref.y[:, -1].reshape(2, 2)
    errors = [np.abs(magnus_transition_matrix(_mathieu, np.pi, s, order) - ref).max()
              for s in (16, 32)]  # fmt: skip
    assert np.log2(errors[0] / errors[1]) == pytest.approx(order, abs=0.1)
    assert errors[1] < (3e-6 if order == 4 else 1e-8)


def _rigid_state(mu, cutout=0.0, inflow=None, lambda_i=0.0):
    """Build the rigid blade (classic blade-element aerodynamics) at its undeflected state."""
    model = classic_model(_rigid_blade(cutout), ConstantInflow(0.0) if inflow is None else inflow)
    return zero_state(model, mu, lambda_i)


def _flap_exponents(res):
    return sorted(
        (complex(m.real_part_per_rev, m.frequency_per_rev) for m in res.modes if m.label == "flap"),
        key=lambda z: z.imag,
    )


def test_rigid_flap_in_hover_closed_form():
    # beta'' + gamma/8 beta' + beta = 0: exponents -gamma/16 +- i sqrt(1 - (gamma/16)^2)
    # per rev (Johnson, Helicopter Theory, sec. 9-2; Peters & Hohenemser 1971).
    res = stability(_rigid_state(0.0), "floquet")
    assert res.time_invariant
    (eta,) = _flap_exponents(res)
    assert eta.real == pytest.approx(-GAMMA / 16, rel=5e-3)
    assert eta.imag == pytest.approx(math.sqrt(1 - (GAMMA / 16) ** 2), rel=5e-3)


def _classic_flap_exponents(mu):
    """Integrate the classic flap equation with reverse flow (Peters & Hohenemser 1971).

    Independent of the model: beta'' + C(psi) beta' + K(psi) beta = 0 with
    C = gamma/2 int_0^1 x^2 |x + mu sin psi| dx, K = 1 + gamma/2 mu cos psi int_0^1 x |x + mu sin psi| dx,
    integrated over one period with scipy (rtol 1e-11).
    """

    def coeffs(psi):
        s = mu * math.sin(psi)
        pts = [-s] if 0 < -s < 1 else None
        c = quad(lambda x: x * x * abs(x + s), 0, 1, points=pts, epsabs=1e-13)[0]
        k = quad(lambda x: x * abs(x + s), 0, 1, points=pts, epsabs=1e-13)[0]
        return GAMMA / 2 * c, 1 + GAMMA / 2 * mu * math.cos(psi) * k

    def rhs(psi, y):
        c, k = coeffs(psi)
        return [y[1], -c * y[1] - k * y[0], y[3], -c * y[3] - k * y[2]]

    sol = solve_ivp(rhs, (0, 2 * math.pi), [1, 0, 0, 1], rtol=1e-11, atol=1e-13, method="DOP853")
    phi = sol.y[:, -1].reshape(2, 2, order="F")
    lam = np.linalg.eigvals(phi)
    return np.log(lam.astype(complex)) / (2 * math.pi)  # per rev


@pytest.mark.parametrize("mu", [0.1, 0.2, 0.3, 0.4, 0.5])
def test_rigid_flap_exponents_match_the_classic_equation(mu):
    res = stability(_rigid_state(mu), "floquet")
    ours = _flap_exponents(res)
    ref = _classic_flap_exponents(mu)
    # Liouville: the exponents of the 2x2 system sum to -<C(psi)>, which is -gamma/8
    # whenever no reverse flow reaches the blade; with reverse flow, <C> from quadrature.
    mean_c = np.mean(
        [
            GAMMA / 2 * quad(lambda x, p=p: x * x * abs(x + mu * math.sin(p)), 0, 1)[0]
            for p in np.linspace(0, 2 * np.pi, 400, endpoint=False)
        ]
    )
    total = sum(ours) + (sum(z.conjugate() for z in ours) if len(ours) == 1 else 0)
    assert total.real == pytest.approx(-mean_c, rel=1e-2)
    # Real parts agree within 1 %, frequencies (mod 1/rev, folded to [0, 1/2]) to 1e-3/rev:
    # the frequency carries the periodic aerodynamic stiffness K(psi), the real parts only
    # its mean damping when the exponents are a complex pair.
    assert max(z.real for z in ours) == pytest.approx(max(ref.real), rel=1e-2)
    assert min(z.real for z in ours) == pytest.approx(min(ref.real), rel=1e-2)

    def folded(zs):
        return sorted(min(abs(z.imag) % 1, 1 - abs(z.imag) % 1) for z in zs)

    ours_f = folded(list(ours) + [z.conjugate() for z in ours] if len(ours) == 1 else ours)
    ref_f = folded(ref)
    assert np.allclose(ours_f, ref_f, atol=1e-3), (ours_f, ref_f)


def test_liouville_sum_is_the_mean_damping_without_reverse_flow():
    # Liouville: the two flap exponents sum to minus the mean damping coefficient, for every
    # mu.  Classic (no cutout, no reverse flow): C = gamma/8 (1 + 4/3 mu sin psi), sum
    # -gamma/8; with a cutout x_c the mean is gamma/2 I3, and for mu < x_c no reverse flow
    # reaches the blade, so the classic statement applies exactly.
    i3 = (1 - 0.5**4) / 4
    for mu in (0.2, 0.4):
        res = stability(_rigid_state(mu, cutout=0.5), "floquet")
        flap = [m for m in res.modes if m.label == "flap"]
        total = (
            sum(2 * m.real_part_per_rev for m in flap)
            if len(flap) == 1
            else sum(m.real_part_per_rev for m in flap)
        )
        assert total == pytest.approx(-GAMMA / 2 * i3, rel=1e-3)


@pytest.fixture(scope="module")
def small_trim():
    return trim(
        load_rotor("bo105-smart"),
        FlightCondition(advance_ratio=0.25, shaft_tilt_deg=4.0),
        WindTunnelTrim(thrust=25000.0, roll_moment=10.0, pitch_moment=10.0),
        structure=StructureSettings(3, 3, 2),
        settings=TrimSettings(harmonics=6),
    )


def test_perturbation_decays_at_the_floquet_rate(small_trim):
    # Independent check: march the full nonlinear blade equations (RK4) from the periodic
    # state and from the same state plus a small perturbation along the first lag mode;
    # the projection of their difference on that Floquet mode decays, revolution by
    # revolution, at the rate of its characteristic exponent.
    res = stability(small_trim, "floquet")
    lag1 = next(m for m in res.modes if (m.label, m.order) == ("lag", 1))
    model, op = small_trim.model, small_trim.operating_point()
    n = model.beam.n_dof
    # the explicit march needs RK4's stiff-limited step (the default Magnus step is not)
    reference = stability(small_trim, "floquet", StabilitySettings(integrator=RK4()))
    steps = reference.extra["floquet_steps_per_rev"]
    T = 2 * np.pi / model.omega
    psi = np.linspace(0, 2 * np.pi, 2 * steps + 1)
    fl = floquet(state_matrices(*periodic_matrices(small_trim, psi)), T)
    k = int(np.argmin(np.abs(np.log(np.abs(fl.multipliers)) / T - lag1.real_part_per_s)))
    left = np.linalg.inv(fl.vectors)[k]
    x0, xd0, _ = small_trim.hb.samples(model.omega, np.array([0.0]))
    y_ref = np.concatenate([x0[0], xd0[0]])
    dy = np.real(fl.vectors[:, k])
    dy *= 1e-6 * np.abs(y_ref).max() / np.abs(dy).max()
    y = np.stack([y_ref, y_ref + dy])
    amps = []
    for _ in range(5):
        amps.append(abs(left @ (y[1] - y[0])))
        q, qd = rk4(
            lambda t, a, b: model.acceleration(t, a, b, op),
            y[:, :n],
            y[:, n:],
            0.0,
            T / steps,
            steps,
        )
        y = np.hstack([q, qd])
    rate = np.log(amps[-1] / amps[0]) / (4 * T)
    assert rate == pytest.approx(lag1.real_part_per_s, rel=0.02)


def test_floquet_equals_mbc_in_hover():
    tr = trim(
        load_rotor("bo105-smart"),
        FlightCondition(advance_ratio=0.0),
        WindTunnelTrim(thrust=25000.0),
        structure=StructureSettings(4, 4, 3),
        settings=TrimSettings(harmonics=2),
    )
    fl = stability(tr, "floquet")
    mb = stability(tr, "mbc")
    assert fl.time_invariant and mb.time_invariant
    for m in fl.modes:
        same = [x for x in mb.modes if (x.label, x.order) == (m.label, m.order)]
        assert len(same) == 4  # collective, two cyclic, differential
        for x in same:
            assert x.real_part_per_s == pytest.approx(m.real_part_per_s, rel=1e-9, abs=1e-12)
        coll = next(x for x in same if x.mbc == "collective")
        assert coll.frequency_per_rev == pytest.approx(m.frequency_per_rev, rel=1e-9)


def test_floquet_resolves_frequencies_beyond_40_per_rev():
    # With the default 8 lag functions the highest lag mode is at 59/rev.  Floquet knows a
    # frequency modulo 1/rev only; its branch must be resolved that far (it was capped at
    # 39/rev and reported lag 7 and 8 at 39.1 and 39.4/rev).  Reference: the
    # constant-coefficient (MBC) frequencies, within half a branch (0.5/rev).
    tr = trim(load_rotor("bo105-baseline"), FlightCondition(advance_ratio=0.15, shaft_tilt_deg=2.0),
              WindTunnelTrim(thrust=25000.0), settings=TrimSettings(harmonics=3))  # fmt: skip
    fl = stability(tr, "floquet")
    mb = stability(tr, "mbc")
    ours = np.array([m.frequency_per_rev for m in fl.modes])
    ref = [m.frequency_per_rev for m in mb.modes if m.mbc == "collective"]  # rotating frame
    assert max(ref) > 50
    for f in ref:  # every mode's frequency, the 59/rev one included, is found
        assert np.abs(ours - f).min() < 0.5, (f, np.sort(ours))


def test_each_floquet_mode_lies_on_its_own_modes_branch():
    # Floquet knows a frequency modulo 1/rev; the branch is the averaged mode's that the
    # exponent pairs with.  About the free-wake trim at mu = 0.25 with 20 panels, the
    # psi = 0 Floquet vector of flap 4 resembles the averaged flap 1 more than its own
    # (MAC 0.51 against 0.39): paired by that MAC alone, flap 4 was put at its alias
    # 1.38/rev instead of 7.62 and flap 3 at 1.08 instead of 4.92, and flap 4 (-7.9 1/s)
    # entered the least-damped modes below 6/rev.  Reference: each mode's
    # constant-coefficient (MBC collective, rotating-frame) frequency, within 0.05/rev.
    from rotorlab.aero.freewake.wake import FreeWakeSettings, NearWake
    from rotorlab.analyses.freewake import free_wake_trim

    fw = free_wake_trim(load_rotor("bo105-baseline"),
                        FlightCondition(advance_ratio=0.25, shaft_tilt_deg=4.0),
                        WindTunnelTrim(thrust=25000.0, roll_moment=10.0, pitch_moment=10.0),
                        settings=TrimSettings(harmonics=8),
                        wake=FreeWakeSettings(near_wake=NearWake(panels=20)))  # fmt: skip
    fl = stability(fw.trim, "floquet")
    mb = stability(fw.trim, "mbc")
    # (torsion 1, at 3.96/rev and -37 1/s, is locked to 4/rev: two real multipliers)
    for key in [("flap", k) for k in (1, 2, 3, 4)] + [("lag", 1), ("lag", 2)]:
        ref = next(m.frequency_per_rev for m in mb.modes
                   if (m.label, m.order, m.mbc) == (*key, "collective"))  # fmt: skip
        ours = [m.frequency_per_rev for m in fl.modes if (m.label, m.order) == key]
        assert min(abs(f - ref) for f in ours) < 0.05, (key, ref, ours)


def test_a_pair_locked_to_a_harmonic_keeps_its_modes_branch_and_name():
    # bo105-smart at mu = 0.5 (shaft 9 deg, 15 kN): lag 2 locks to 3.5/rev (two real
    # multipliers, -1.12 and -1.20 1/s), and torsion 1 to 4/rev.  The pairing's leftover
    # exponent took the largest MAC's branch, 2.5/rev, and with two modes more than
    # structural ones every name could be given twice, so torsion 1 was named flap 3.
    # Reference: the MBC collective lag 2 at 3.50/rev; torsion 1 by its damping (-37 1/s,
    # a torsion mode's, the flap modes' are -9 to -12).
    tr = trim(load_rotor("bo105-smart"), FlightCondition(advance_ratio=0.5, shaft_tilt_deg=9.0),
              WindTunnelTrim(thrust=15000.0, roll_moment=10.0, pitch_moment=10.0),
              settings=TrimSettings(harmonics=8))  # fmt: skip
    fl = stability(tr, "floquet")
    mb = stability(tr, "mbc")
    lag2 = next(m for m in mb.modes if (m.label, m.order, m.mbc) == ("lag", 2, "collective"))
    pair = sorted(fl.modes, key=lambda m: abs(m.real_part_per_s - lag2.real_part_per_s))[:2]
    assert all(abs(m.frequency_per_rev - lag2.frequency_per_rev) < 0.01 for m in pair), pair
    torsion = [m for m in fl.modes if (m.label, m.order) == ("torsion", 1)]
    assert torsion and all(m.real_part_per_s < -30 for m in torsion), torsion


def test_floquet_and_mbc_close_in_forward_flight(small_trim):
    # The constant-coefficient approximation drops the N/rev terms of the fixed-frame
    # system: for the well-separated first flap mode the collective-coordinate real part
    # stays within 2 % of the Floquet value at mu = 0.25 (docs list all modes).
    fl = stability(small_trim, "floquet")
    mb = stability(small_trim, "mbc")
    f1 = next(m for m in fl.modes if (m.label, m.order) == ("flap", 1))
    c1 = next(m for m in mb.modes if (m.label, m.order, m.mbc) == ("flap", 1, "collective"))
    assert c1.real_part_per_s == pytest.approx(f1.real_part_per_s, rel=0.02)


def test_transition_matrix_step_count_is_converged(small_trim):
    # The RK4 reference: doubling its steps moves each exponent by less than 1e-5 of its
    # frequency (a damping-ratio change below 1e-5, also for the nearly neutral high lag
    # mode).  The default Magnus integrator: doubling its 128 steps per revolution moves
    # every exponent, the fast modes included, by less than 1e-7 of its frequency.
    for coarse, fine in (
        (RK4(), RK4(steps_per_cycle=128)),
        (Magnus(), Magnus(steps=256)),
    ):
        a = stability(small_trim, "floquet", StabilitySettings(integrator=coarse))
        b = stability(small_trim, "floquet", StabilitySettings(integrator=fine))
        tol = 1e-5 if isinstance(coarse, RK4) else 1e-7
        modes = a.modes[:5] if isinstance(coarse, RK4) else a.modes
        for m in modes:
            other = next(x for x in b.modes if (x.label, x.order) == (m.label, m.order))
            scale = 2 * np.pi * m.frequency_hz
            assert abs(other.real_part_per_s - m.real_part_per_s) < tol * scale, (coarse, m)
            assert abs(other.frequency_hz - m.frequency_hz) < tol * m.frequency_hz, (coarse, m)


@pytest.mark.parametrize(
    ("name", "mu", "tilt"), [("bo105-smart", 0.25, 4.0), ("bo105-baseline", 0.15, 2.0)]
)
def test_magnus_default_matches_converged_rk4_on_seed_cases(name, mu, tilt):
    # Reference: the RK4 transition matrix at twice its default steps per cycle of the
    # fastest mode (7300-7600 steps per revolution) on the same periodic matrices.  Every
    # mode below 6/rev -- frequency, resolved 1/rev branch and real part -- agrees with the
    # default Magnus integrator (128 steps/rev) to 1e-6 relative (measured: 2e-9).
    tr = trim(load_rotor(name), FlightCondition(advance_ratio=mu, shaft_tilt_deg=tilt),
              WindTunnelTrim(thrust=25000.0, roll_moment=10.0, pitch_moment=10.0))  # fmt: skip
    new = stability(tr, "floquet")
    ref = stability(tr, "floquet", StabilitySettings(integrator=RK4(steps_per_cycle=128)))
    assert new.extra == {"floquet_integrator": "magnus6", "floquet_steps_per_rev": 128,
                         "floquet_coefficients": "interpolated"}  # fmt: skip
    assert ref.extra["floquet_steps_per_rev"] > 7000
    by = {(m.label, m.order): m for m in ref.modes}
    assert len(by) == len(ref.modes) == len(new.modes)
    low = [m for m in new.modes if m.frequency_per_rev < 6]
    assert len(low) >= 6
    for m in low:
        r = by[m.label, m.order]
        assert m.frequency_per_rev == pytest.approx(r.frequency_per_rev, rel=1e-6)
        assert m.real_part_per_s == pytest.approx(r.real_part_per_s, rel=1e-6)
    # the fast in-plane modes (up to 59/rev), resolved to the same branches
    for m in new.modes:
        assert m.frequency_per_rev == pytest.approx(
            by[m.label, m.order].frequency_per_rev, rel=1e-6
        )


def test_magnus_step_floor_resolves_stiff_lag_damper_roots():
    # The articulated example's lag damper gives real roots to -19900 1/s; the default
    # keeps 2 Magnus steps per 2 pi / |lambda|max (896/rev here).  Doubling that moves the
    # modes below 6/rev by less than 1e-8 (RK4 at 28660 steps/rev agrees to 1e-10,
    # docs/bundled-rotors.md); without the floor, 128 steps are off by about 1e-4 1/s.
    # The root near -250 1/s (multiplier ~1e-15, at round-off for any integrator) is left out.
    tr = trim(load_rotor("articulated-example"), FlightCondition(advance_ratio=0.2, shaft_tilt_deg=4.0),
              WindTunnelTrim(thrust=25000.0), settings=TrimSettings(harmonics=4))  # fmt: skip
    runs = {
        k: stability(tr, "floquet", StabilitySettings(integrator=Magnus(steps_per_cycle=k)))
        for k in (2, 4, 0)
    }
    assert runs[2].extra["floquet_steps_per_rev"] > 800
    by = {k: {(m.label, m.order): m for m in r.modes} for k, r in runs.items()}
    low = [m for m in runs[2].modes if m.frequency_per_rev < 6 and m.real_part_per_s > -100]
    assert len(low) >= 5
    worst_floorless = 0.0
    for m in low:
        fine, floorless = by[4][m.label, m.order], by[0][m.label, m.order]
        assert abs(fine.real_part_per_s - m.real_part_per_s) < 1e-8 * abs(m.real_part_per_s)
        assert fine.frequency_per_rev == pytest.approx(m.frequency_per_rev, rel=1e-8)
        worst_floorless = max(worst_floorless, abs(floorless.real_part_per_s - m.real_part_per_s))
    assert worst_floorless > 1e-5


def test_dynamic_inflow_collective_flap_matches_hand_built_system():
    # Independent: the classic linear collective flap equation with a Pitt-Peters inflow
    # state, in hover (Pitt & Peters 1981; Johnson, Helicopter Theory, sec. 10-6), over the
    # aerodynamic span x_c..1 (I_k = int x^k):
    #   beta'' + gamma/2 I3 beta' + beta = -gamma/2 I2 l0
    #   8/(3 pi) l0' + 2 V l0 = dC_T,  dC_T = -(sigma a / 2)(I1 l0 + I2 beta'),  V = 2 lambda
    # (per-rev time).  Its three roots must be the model's collective flap pair and the
    # collective inflow root.
    from rotorlab.aero.dynamic_inflow import PittPeters
    from rotorlab.aero.inflow import UniformInflow

    lam, xc = 0.02, 0.3
    state = _rigid_state(0.0, cutout=xc, inflow=UniformInflow(), lambda_i=lam)
    res = stability(state, "mbc", dynamic_inflow=PittPeters())
    i1, i2, i3 = ((1 - xc ** (k + 1)) / (k + 1) for k in (1, 2, 3))
    sigma_a = 4 * CHORD / (math.pi * R) * A
    A3 = np.array(
        [
            [0.0, 1.0, 0.0],
            [-1.0, -GAMMA / 2 * i3, -GAMMA / 2 * i2],
            [
                0.0,
                -sigma_a / 2 * i2 * 3 * math.pi / 8,
                -(2 * 2 * lam + sigma_a / 2 * i1) * 3 * math.pi / 8,
            ],
        ]
    )
    ref = np.linalg.eigvals(A3)
    flap = next(m for m in res.modes if (m.label, m.mbc) == ("flap", "collective"))
    pair = ref[np.abs(ref.imag) > 0][0]
    assert flap.real_part_per_rev == pytest.approx(pair.real, rel=1e-2)
    assert flap.frequency_per_rev == pytest.approx(abs(pair.imag), rel=1e-2)
    inflow_root = ref[np.abs(ref.imag) == 0][0].real
    ours = [
        m["real_part_per_s"] / OMEGA
        for m in res.extra["inflow_modes"]
        if m["frequency_per_rev"] == 0
    ]
    assert min(ours, key=lambda v: abs(v - inflow_root)) == pytest.approx(inflow_root, rel=1e-2)
    # The reactionless (differential) mode does not see the inflow.
    frozen = stability(state, "mbc")
    d1 = next(m for m in res.modes if (m.label, m.mbc) == ("flap", "differential"))
    d0 = next(m for m in frozen.modes if (m.label, m.mbc) == ("flap", "differential"))
    assert d1.real_part_per_s == pytest.approx(d0.real_part_per_s, rel=1e-9)


def test_decoupled_mbc_groups_are_solved_apart():
    """Equal collective and differential blocks (blades alike, hover): pure group modes.

    The fixed-frame system of a 4-blade rotor with no coupling between its groups; the
    collective and differential blocks are the same, so their eigenvalues coincide and a
    joint solve may return any mixture of the two.  Solved block by block, every mode
    lives in one group, and the eigenvalues are those of the joint problem.
    """
    from rotorlab.analyses.stability import _blockwise_eigen
    from rotorlab.solvers.eigen import quadratic_eigen
    from rotorlab.solvers.mbc import coordinate_names

    rng = np.random.default_rng(4)
    n = 3
    names = coordinate_names(4)  # collective, cyclic 1c, cyclic 1s, differential

    def spd():
        a = rng.normal(size=(n, n))
        return a @ a.T + n * np.eye(n)

    Mc, Cc, Kc = spd(), 0.1 * spd(), 10 * spd()
    blocks = {
        "M": [Mc, np.block([[spd(), np.zeros((n, n))], [np.zeros((n, n)), spd()]]), Mc],
        "C": [Cc, 0.1 * np.block([[spd(), spd()], [-spd(), spd()]]), Cc],
        "K": [Kc, 10 * np.block([[spd(), spd()], [spd(), spd()]]), Kc],
    }

    def assemble(parts):
        out = np.zeros((4 * n, 4 * n))
        out[:n, :n] = parts[0]
        out[n : 3 * n, n : 3 * n] = parts[1]
        out[3 * n :, 3 * n :] = parts[2]
        return out

    M, C, K = (assemble(blocks[k]) for k in "MCK")
    lam, vec = _blockwise_eigen(M, C, K, names, n)
    joint = quadratic_eigen(M, C, K).eigenvalues
    np.testing.assert_allclose(np.sort_complex(lam), np.sort_complex(joint), rtol=1e-9)
    groups = [slice(0, n), slice(n, 3 * n), slice(3 * n, 4 * n)]
    for k in range(lam.size):
        share = [np.linalg.norm(vec[g, k]) for g in groups]
        assert sorted(share)[-2] < 1e-12 * max(share), share  # one group only
    # the repeated collective / differential eigenvalues are there, once in each group
    coll = [k for k in range(lam.size) if np.linalg.norm(vec[groups[0], k]) > 0]
    diff = [k for k in range(lam.size) if np.linalg.norm(vec[groups[2], k]) > 0]
    np.testing.assert_allclose(np.sort_complex(lam[coll]), np.sort_complex(lam[diff]), rtol=1e-9)


def test_exact_coefficients_remove_the_interpolation_error_of_reverse_flow():
    """Floquet with the periodic matrices linearized at the integrator's nodes.

    At mu = 0.15 (no reverse flow over the airload stations) the 32-azimuth interpolant is
    as good as exact: same exponents to 1e-6.  At mu = 0.4 the damping matrix jumps where
    reverse flow reaches the stations, which the band-limited interpolant misses: against
    the exact coefficients at 512 Magnus steps, the interpolated real parts are off by
    several 1e-3, the exact ones at the default 128 steps by under 1e-3 (the jumps inside
    the steps lower the method's order, so they converge with more steps).
    """

    def real_parts(tr, **kw):
        res = stability(tr, "floquet", settings=StabilitySettings(**kw))
        modes = sorted((m for m in res.modes if m.frequency_per_rev < 6),
                       key=lambda m: (m.label, m.order))  # fmt: skip
        return np.array([m.real_part_per_s for m in modes])

    target = WindTunnelTrim(thrust=25000.0, roll_moment=10.0, pitch_moment=10.0)
    low = trim(load_rotor("bo105-baseline"), FlightCondition(advance_ratio=0.15, shaft_tilt_deg=2.0),
               target)  # fmt: skip
    np.testing.assert_allclose(real_parts(low, exact_coefficients=True), real_parts(low), rtol=1e-6)
    high = trim(load_rotor("bo105-baseline"), FlightCondition(advance_ratio=0.4, shaft_tilt_deg=6.0),
                target)  # fmt: skip
    ref = real_parts(high, exact_coefficients=True, integrator=Magnus(steps=512))
    err_exact = np.max(np.abs(real_parts(high, exact_coefficients=True) / ref - 1))
    err_interp = np.max(np.abs(real_parts(high) / ref - 1))
    assert err_exact < 1e-3 and err_interp > 2e-3 and err_interp > 5 * err_exact, (err_exact, err_interp)


def test_mbc_cyclic_modes_are_named_by_branch_as_the_fixed_frame_shift_says(baseline):
    """Hover: each cyclic mode sits at its branch's shifted frequency.

    A blade mode appears in the cyclic coordinates at ``nu + 1`` (progressing, whirling
    with the rotor) and ``|nu - 1|`` per rev (regressing), ``nu`` its rotating frequency,
    which the collective mode has (Johnson, Helicopter Theory, 1980, sec. 12.1).  The
    whirl is read from the eigenvector: a reversed whirl names the ``nu + 1`` modes
    regressing and fails.
    """
    from rotorlab.analyses.trim import flight_condition, trim
    from rotorlab.definition.flight import WindTunnelTrim

    tr = trim(baseline, flight_condition(0.0), WindTunnelTrim(thrust=25000.0))
    res = stability(tr, "mbc")
    coll = {(m.label, m.order): m.frequency_per_rev for m in res.modes if m.mbc == "collective"}
    seen = {}
    for m in res.modes:
        if m.mbc not in ("progressing", "regressing") or (m.label, m.order) not in coll:
            continue
        nu = coll[(m.label, m.order)]
        expected = nu + 1 if m.mbc == "progressing" else abs(nu - 1)
        assert m.frequency_per_rev == pytest.approx(expected, abs=1e-6), (m.label, m.order, m.mbc)
        seen.setdefault((m.label, m.order), []).append(m.mbc)
    assert len(seen) >= 6
    assert all(sorted(v) == ["progressing", "regressing"] for v in seen.values()), seen


def test_identified_inflow_gains_enter_the_hand_built_system():
    """``IdentifiedInflow``: its gain ``L_00`` replaces Pitt-Peters' ``1/(2V)``.

    The hand-built collective flap and inflow system above with ``2 V`` replaced by
    ``1 / L_00`` for a gain that is not the actuator disk's (half of it): the three
    roots again.  With Pitt-Peters' own ``L`` it is Pitt-Peters, to round-off.
    """
    from rotorlab.aero.dynamic_inflow import IdentifiedInflow, PittPeters
    from rotorlab.aero.inflow import UniformInflow

    lam, xc = 0.02, 0.3
    state = _rigid_state(0.0, cutout=xc, inflow=UniformInflow(), lambda_i=lam)
    g00 = 0.5 / (2 * 2 * lam)  # half Pitt-Peters' 1 / (2 V), V = 2 lambda
    res = stability(state, "mbc", dynamic_inflow=IdentifiedInflow(np.diag([g00, 40.0, 40.0])))
    i1, i2, i3 = ((1 - xc ** (k + 1)) / (k + 1) for k in (1, 2, 3))
    sigma_a = 4 * CHORD / (math.pi * R) * A
    A3 = np.array([[0.0, 1.0, 0.0],
                   [-1.0, -GAMMA / 2 * i3, -GAMMA / 2 * i2],
                   [0.0, -sigma_a / 2 * i2 * 3 * math.pi / 8,
                    -(1 / g00 + sigma_a / 2 * i1) * 3 * math.pi / 8]])  # fmt: skip
    ref = np.linalg.eigvals(A3)
    flap = next(m for m in res.modes if (m.label, m.mbc) == ("flap", "collective"))
    pair = ref[np.abs(ref.imag) > 0][0]
    assert flap.real_part_per_rev == pytest.approx(pair.real, rel=1e-2)
    inflow_root = ref[np.abs(ref.imag) == 0][0].real
    ours = [m["real_part_per_s"] / OMEGA for m in res.extra["inflow_modes"]
            if m["frequency_per_rev"] == 0]  # fmt: skip
    assert min(ours, key=lambda v: abs(v - inflow_root)) == pytest.approx(inflow_root, rel=1e-2)
    # Pitt-Peters' L through IdentifiedInflow is Pitt-Peters
    op = state.op
    _, L = PittPeters().matrices(float(op.advance_ratio), float(np.real(op.uniform_inflow)),
                                 float(np.real(op.lambda_i)))  # fmt: skip
    a = stability(state, "mbc", dynamic_inflow=PittPeters())
    b = stability(state, "mbc", dynamic_inflow=IdentifiedInflow(L))
    for ma, mb in zip(a.modes, b.modes, strict=True):
        assert mb.real_part_per_s == pytest.approx(ma.real_part_per_s, rel=1e-12, abs=1e-12)


# the open hover wake's gains (docs/freewake.md): cyclic response turned by 125 deg
OPEN_WAKE = [[5.68, 0.0, 0.0], [0.0, -2.48, -3.56], [0.0, 3.56, -2.48]]


@pytest.mark.parametrize("gains", [np.zeros((3, 3)), np.ones((2, 3)), [[1, 0, 0], [0, np.nan, 0],
                                                                        [0, 0, 1]], OPEN_WAKE])  # fmt: skip
def test_identified_inflow_refuses_gains_it_cannot_use(gains):
    """Singular, misshaped, non-finite or self-exciting gains: an error naming the field.

    Self-exciting: the inflow states alone, ``M dl/dpsi = -L^-1 l``, would grow (the open
    hover wake's cyclic gains, negative on the diagonal).
    """
    from rotorlab.aero.dynamic_inflow import IdentifiedInflow

    with pytest.raises(ValueError, match=r"IdentifiedInflow\.gains"):
        IdentifiedInflow(gains)
