"""Actuation loads and hover morphing: closed forms, an independent BVP, the seed's ranking."""

import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from rotorlab.analyses.modes import static_equilibrium
from rotorlab.analyses.morph import morph
from rotorlab.definition import load_rotor
from rotorlab.structure.beam import StructureSettings, build_beam

from .uniform_beams import uniform_beam

L, M_LEN, EI = 10.0, 10.0, 1.0e6


def _beam(omega, sma_start, sma_end, force=1.0, offset=500.0):
    """Uniform cantilever (no twist, no offsets) carrying one active SMA tie rod."""
    sma = (f'[[sma_actuators]]\nname = "rod"\nstart = {sma_start}\nend = {sma_end}\n'
           f"force = {force}\noffset = {offset}\nactive = true")  # fmt: skip
    rotor = uniform_beam(omega, length=L, mass=M_LEN, ei_flap=EI, ei_lag=100 * EI, gj=1e6,
                         torsional_inertia=0.01, chord=0.5, blades=2, extra=sma)  # fmt: skip
    return build_beam(rotor, StructureSettings(n_flap=12, n_lag=2, n_torsion=1))


def _tip(beam, q):
    s = np.array([beam.length - 1e-9, beam.length])
    w = beam.deflections(q, s)["flap"]
    return w[1], (w[1] - w[0]) / 1e-9


def test_end_moment_on_a_nonrotating_cantilever():
    # Rod from the root to the tip = end moment C = F h (the root couple goes into the
    # clamp): w_tip = C L^2 / (2 EI), w'_tip = C L / EI (Timoshenko & Gere).  The rod's
    # tension (1 N) is negligible against EI / L^2.
    beam = _beam(1e-6, 1e-6, L)
    q = static_equilibrium(beam).x
    w, slope = _tip(beam, q)
    c = 1.0 * 500.0
    assert w == pytest.approx(c * L**2 / (2 * EI), rel=5e-3)
    assert slope == pytest.approx(c * L / EI, rel=5e-3)


def test_pair_of_couples_on_a_nonrotating_cantilever():
    # Couples -C at a and +C at b: curvature C/EI on [a, b] only, so
    # w'_tip = C (b - a) / EI and w_tip = C (b - a) / EI (L - (a + b) / 2).
    a, b = 8.7, 9.2
    beam = _beam(1e-6, a, b)
    q = static_equilibrium(beam).x
    w, slope = _tip(beam, q)
    c = 500.0
    assert slope == pytest.approx(c * (b - a) / EI, rel=5e-3)
    assert w == pytest.approx(c * (b - a) / EI * (L - (a + b) / 2), rel=5e-3)


def _shooting(omega, a, b, c):
    """Independent solution of the rotating-beam BVP EI w'''' - (T w')' = 0 with couples.

    State [w, w', M, S] with M = EI w'' and S = M' - T w' (constant without distributed
    load); the couples make M jump by -C_k at x_k (from the virtual work C_k dw'(x_k));
    clamped root, free tip (M = S = 0).  Linear: superpose three integrations.
    """

    def tension(x):
        return M_LEN * omega**2 * (L**2 - x**2) / 2

    def rhs(x, y):
        return [y[1], y[2] / EI, y[3] + tension(x) * y[1], 0.0]

    def shoot(m0, s0, loads=True):
        y = np.array([0.0, 0.0, m0, s0])
        for lo, hi, jump in (
            (0.0, a, -c if loads else 0.0),
            (a, b, c if loads else 0.0),
            (b, L, 0.0),
        ):
            y = solve_ivp(rhs, (lo, hi), y, rtol=1e-12, atol=1e-14, method="DOP853").y[:, -1]
            y[2] -= jump  # M(x+) = M(x-) - C_k, with C_a = -c, C_b = +c
        return y

    y0 = shoot(0.0, 0.0)
    y1 = shoot(1.0, 0.0, loads=False)
    y2 = shoot(0.0, 1.0, loads=False)
    A = np.array([[y1[2], y2[2]], [y1[3], y2[3]]])
    m0, s0 = np.linalg.solve(A, -np.array([y0[2], y0[3]]))
    yt = y0 + m0 * y1 + s0 * y2
    return yt[0], yt[1]


@pytest.mark.parametrize("omega", [3.0, 8.0])
def test_rotating_beam_with_couples_matches_shooting(omega):
    a, b = 8.7, 9.2
    beam = _beam(omega, a, b)
    q = static_equilibrium(beam).x
    w, slope = _tip(beam, q)
    w_ref, slope_ref = _shooting(omega, a, b, 500.0)
    assert w == pytest.approx(w_ref, rel=5e-3)
    assert slope == pytest.approx(slope_ref, rel=5e-3)


@pytest.fixture(scope="module")
def seed_cases():
    names = [
        "bo105-morph-mrf75",
        "bo105-morph-sma30",
        "bo105-morph-mrf50-sma30",
        "bo105-morph-masses",
    ]
    # In hover at the seed's thrust (the seed's section 2 blade is a hovering rotor).
    return {n: morph(load_rotor(n), thrust=25000.0).delta_theta_deg for n in names}


def test_seed_section2_ranking(seed_cases):
    # Seed section 2: MRF alone, stiffness reduced by 75 %: -0.11 deg; SMA alone (15 kN):
    # -0.24 deg; MRF 50 % + SMA: -0.26 deg; masses (M = 1.5 kg) + MRF + 15 ribbons:
    # -2.2 deg.  Our blade data differ, so the check is the ranking: the MRF alone least
    # (under half of what the SMA does in the seed; -0.13 against -0.18 deg here, with the
    # rod's lateral stiffness), SMA more, MRF + SMA more than SMA alone (-0.32 deg), masses
    # dominate (-0.64 deg); every actuated case bends the tip down.
    d = seed_cases
    assert d["bo105-morph-sma30"] < d["bo105-morph-mrf75"] < 0
    assert abs(d["bo105-morph-mrf75"]) < 0.75 * abs(d["bo105-morph-sma30"])
    assert d["bo105-morph-sma30"] < -0.1
    assert d["bo105-morph-mrf50-sma30"] < d["bo105-morph-sma30"]
    assert d["bo105-morph-masses"] < d["bo105-morph-mrf50-sma30"]
    assert abs(d["bo105-morph-masses"]) > 1.5 * abs(d["bo105-morph-mrf50-sma30"])


def test_heavy_tip_mass_erodes_hover_stability():
    # Seed section 2 (from its ref. [6]): stability "strongly depends on the value of the
    # tip mass M": M = 1.5 kg was unstable, M = 0.4 and 0.25 kg stable at T = 25000 N.  Our
    # blade stays stable, but the least damped mode below 6/rev loses most of its damping
    # with the heavy tip mass; the two re-designs keep it.
    def least(name):
        res = morph(load_rotor(name), thrust=25000.0, with_stability=True)
        assert res.stability.time_invariant  # hover: one eigenproblem
        assert res.actuated.thrust_N == pytest.approx(25000.0, rel=1e-6)
        return max(m.real_part_per_s for m in res.stability.modes if m.frequency_per_rev < 6)

    heavy = least("bo105-smart-hover-morph")
    m040 = least("bo105-smart-hover-redesign-m040")
    m025 = least("bo105-smart-hover-redesign-m025")
    assert heavy > 2 * m040  # heavy is closer to zero (less damped) by more than half
    assert m025 <= m040 < 0
    assert math.isfinite(heavy)


@pytest.mark.parametrize(("a", "b"), [(1e-6, L), (3.0, L), (0.0 + 1e-6, 6.0)])
def test_a_rod_buckles_the_beam_between_its_anchors_at_the_pole_directed_load(a, b):
    """A straight rod pulls its anchors back into line: the buckling load is pi^2 EI / L^2.

    A rod on the axis (no couples) from the clamp to the tip of a non-rotating uniform
    cantilever compresses it by the rod force ``P`` and, staying straight, points its pull
    at the root anchor: Timoshenko & Gere, *Theory of Elastic Stability*, sec. 2.6 (a load
    directed through a fixed point at distance ``c`` from the tip: ``tan kL = k (L - c)``,
    here ``c = L``, so ``kL = pi``).  A rod force fixed in direction would buckle it at a
    quarter of that (Euler's cantilever, ``kL = pi / 2``).  The stiffness is linear in
    ``P``, ``K(P) = K0 + P K1``; the critical ``P`` is the smallest positive root of
    ``det(K0 + P K1) = 0``.  A rod between interior stations ``a < b`` loads only the beam
    between them, whose ends the rod's pull keeps in line: ``pi^2 EI / (b - a)^2``
    (checked independently with a separate Hermite finite-element model, 240 elements).
    """
    from scipy.linalg import eigvals

    from rotorlab.analyses.modes import linear_matrices

    def stiffness(force):
        beam = _beam(1e-6, a, b, force=force, offset=0.0)
        flap = beam.slices["flap"]
        return linear_matrices(beam, None, 0.0, 1e-6)[2][flap, flap]

    k0, k1 = stiffness(1e-9), (stiffness(1.0e4) - stiffness(1e-9)) / 1.0e4
    lam = eigvals(k0, -k1)
    p_cr = min(x.real for x in lam if abs(x.imag) < 1e-6 * abs(x) and x.real > 0)
    assert p_cr == pytest.approx(math.pi**2 * EI / (b - a) ** 2, rel=5e-3)
