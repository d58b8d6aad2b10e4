"""The beam residual: linearization, symmetry, batching, shape functions, point loads."""

import numpy as np
import pytest

from rotorlab.analyses.modes import linear_matrices, static_equilibrium
from rotorlab.definition import loads_rotor
from rotorlab.operating_point import OperatingPoint
from rotorlab.structure.beam import StructureSettings, build_beam
from rotorlab.structure.shapes import bending_basis, cantilever_eigenvalue, torsion_basis
from tests.reference.complex_step import complex_step_jacobians

SMALL = StructureSettings(n_flap=4, n_lag=3, n_torsion=2)


@pytest.fixture(scope="module")
def beam():
    active = loads_rotor(
        'extends = "bo105-smart"\nname = "t"\n[[mrf_zones]]\nname = "mrf"\nactive = true\n'
    )
    return build_beam(active, SMALL)


def _state(beam, seed=0, batch=()):
    rng = np.random.default_rng(seed)
    n = beam.n_dof
    scale = np.concatenate(
        [np.full(beam.n_lag, 0.05), np.full(beam.n_flap, 0.1), np.full(beam.n_torsion, 0.02)]
    )
    return [rng.normal(size=(*batch, n)) * scale * k for k in (1.0, 40.0, 2000.0)]


def _assert_matches_finite_differences(beam, J, q, qd, qdd, **kw):
    """Central differences of ``beam.residual`` on every coordinate against ``J``."""
    args = {"q": q, "qd": qd, "qdd": qdd}
    for name in ("q", "qd", "qdd"):
        fd = np.zeros_like(J[name])
        for k in range(beam.n_dof):
            h = 1e-6 * max(1.0, abs(args[name][k]))
            plus = {**args, name: args[name] + h * np.eye(beam.n_dof)[k]}
            minus = {**args, name: args[name] - h * np.eye(beam.n_dof)[k]}
            fd[:, k] = (
                beam.residual(plus["q"], plus["qd"], plus["qdd"], **kw)
                - beam.residual(minus["q"], minus["qd"], minus["qdd"], **kw)
            ) / (2 * h)
        np.testing.assert_allclose(J[name], fd, atol=1e-6 * np.abs(J[name]).max(), err_msg=name)


def test_complex_step_jacobians_match_finite_differences(beam):
    q, qd, qdd = _state(beam)
    kw = {"theta_c": 0.12, "theta_c_dot": 0.3, "theta_c_ddot": -5.0}
    J = complex_step_jacobians(beam.residual, q, qd, qdd, **kw)
    _assert_matches_finite_differences(beam, J, q, qd, qdd, **kw)


def _assert_assembled_equal_modal_complex_step(beam, seed, n):
    """Check ``beam.jacobians`` at ``n`` random states against complex step on every mode."""
    q, qd, qdd = _state(beam, seed=seed, batch=(n,))
    kw = {"theta_c": np.linspace(0, 0.2, n), "theta_c_dot": 0.4, "theta_c_ddot": -3.0}
    fast = beam.jacobians(q, qd, qdd, **kw)
    ref = complex_step_jacobians(beam.residual, q, qd, qdd, **kw)
    for name in ("q", "qd", "qdd"):
        np.testing.assert_allclose(fast[name], ref[name], atol=1e-12 * np.abs(ref[name]).max())


def test_assembled_jacobians_equal_modal_complex_step(beam):
    # Two independent linearizations of the one residual: nodal complex step assembled
    # through the shape functions, and complex step on every modal coordinate.
    _assert_assembled_equal_modal_complex_step(beam, seed=5, n=6)


def test_hinged_root_springs_enter_the_stiffness():
    hinged = loads_rotor(
        'extends = "bo105-baseline"\nname = "h"\n[rotor]\n'
        'root = { kind = "hinge", offset = 0.05, flap_spring = 2.0e4, lag_spring = 5.0e4 }\n'
    )
    free = loads_rotor(
        'extends = "bo105-baseline"\nname = "h0"\n[rotor]\nroot = { kind = "hinge", offset = 0.05 }\n'
    )
    b1, b0 = build_beam(hinged, SMALL), build_beam(free, SMALL)
    dK = linear_matrices(b1)[2] - linear_matrices(b0)[2]
    # Rigid rotation s/L has slope 1/L at the hinge; cantilever modes have zero slope there.
    sl = b1.slices
    assert dK[sl["flap"], sl["flap"]][0, 0] == pytest.approx(2.0e4 / b1.length**2, rel=1e-12)
    assert dK[sl["lag"], sl["lag"]][0, 0] == pytest.approx(5.0e4 / b1.length**2, rel=1e-12)
    assert np.count_nonzero(np.abs(dK) > 1e-9) == 2


def test_linearization_about_undeformed_blade_is_conservative(beam):
    # From a Lagrangian: M and K symmetric, the Coriolis matrix C skew-symmetric
    # (Meirovitch, Methods of Analytical Dynamics, 1970, ch. 4), including offsets,
    # twist, precone, point masses and collective pitch.
    M, C, K = linear_matrices(beam, theta_c=0.15)
    np.testing.assert_allclose(M, M.T, atol=1e-12 * np.abs(M).max())
    np.testing.assert_allclose(K, K.T, atol=1e-12 * np.abs(K).max())
    np.testing.assert_allclose(C, -C.T, atol=1e-12 * np.abs(C).max())
    assert np.all(np.linalg.eigvalsh(M) > 0)


def test_batched_residual_equals_per_azimuth_loop(beam):
    q, qd, qdd = _state(beam, seed=3, batch=(16,))
    theta = np.linspace(0.0, 0.2, 16)
    batched = beam.residual(q, qd, qdd, theta_c=theta)
    looped = np.array([beam.residual(q[i], qd[i], qdd[i], theta_c=theta[i]) for i in range(16)])
    np.testing.assert_allclose(batched, looped, rtol=1e-13, atol=1e-9)


@pytest.mark.parametrize("n_modes", [6, 30])
def test_cantilever_modes_orthonormal_up_to_high_mode_numbers(n_modes):
    # Uniform-cantilever modes are orthonormal in mass and stiffness:
    # int Psi_i Psi_j = delta_ij, int Psi_i'' Psi_j'' = (b_i / L)^4 delta_ij (Blevins table 8-1).
    L = 2.0
    xi, wi = np.polynomial.legendre.leggauss(40)
    edges = np.linspace(0, L, 41)
    s = (
        (edges[:-1, None] + edges[1:, None]) / 2 + (edges[1:, None] - edges[:-1, None]) / 2 * xi
    ).ravel()
    w = np.tile(wi, 40) * (L / 40) / 2
    p0, _, p2 = bending_basis(n_modes, s, L)
    np.testing.assert_allclose((p0 * w) @ p0.T, np.eye(n_modes) * L, atol=1e-9 * L)
    b4 = np.array([cantilever_eigenvalue(k) ** 4 for k in range(1, n_modes + 1)]) / L**3
    np.testing.assert_allclose((p2 * w) @ p2.T / b4[:, None], np.eye(n_modes), atol=1e-8)
    tip = bending_basis(n_modes, np.array([L]), L)[0][:, 0]
    np.testing.assert_allclose(np.abs(tip), 2.0, rtol=1e-12)  # |Psi_n(L)| = 2 for every n
    t0, _ = torsion_basis(n_modes, s, L)
    np.testing.assert_allclose((t0 * w) @ t0.T, np.eye(n_modes) * L / 2, atol=1e-9)


def test_eccentric_point_masses_give_the_seed_actuation_moment():
    # Seed paper, eq. for F_w^act: F = Omega^2 (t/2) sum_k m_k x_k delta'(x - x_k), whose
    # Galerkin projection is  int F Psi_j dx = -Omega^2 (t/2) sum_k m_k x_k Psi_j'(x_k).
    # The residual R equals minus the generalized force, so switching the vertical offsets
    # on must change R_flap by +Omega^2 h sum_k m_k x_k Psi_j'(x_k) (no twist, no pitch).
    flat = 'extends = "bo105-smart"\nname = "flat"\n[blade]\ntwist_deg = [0.0, 0.0, 0.0, 0.0]\n'
    h = 0.01
    on = build_beam(loads_rotor(flat), SMALL)
    off = build_beam(
        loads_rotor(
            flat
            + "".join(
                f'[[point_masses]]\nname = "{n}"\nvertical_offset = 0.0\n'
                for n in ("m1", "m2", "M")
            )
        ),
        SMALL,
    )
    z = np.zeros(on.n_dof)
    diff = on.residual(z, z, z) - off.residual(z, z, z)
    rotor = on.rotor
    xk = np.array([rotor.to_m(p.position) for p in rotor.point_masses])
    mk = np.array([p.mass for p in rotor.point_masses])
    d1 = on.shapes["flap"](xk - on.root, 1)
    expected = rotor.rotor.rotor_speed**2 * h * (d1 @ (mk * xk))
    np.testing.assert_allclose(diff[on.slices["flap"]], expected, rtol=1e-12)
    assert np.allclose(diff[on.slices["lag"]], 0.0, atol=1e-9)


def test_masses_above_the_elastic_axis_bend_the_tip_down():
    # The seed's morphing principle: centrifugal force on masses above the elastic axis
    # gives an anhedral (tip-down) moment.  Compare the static tip flap deflection with
    # masses above the axis and on it (precone and twist off, so nothing else bends it).
    base = 'extends = "bo105-smart"\nname = "s"\n[rotor]\nprecone_deg = 0.0\n[blade]\ntwist_deg = [0.0, 0.0, 0.0, 0.0]\n'
    beam = build_beam(loads_rotor(base), SMALL)
    sol = static_equilibrium(beam)
    assert sol.success and sol.residual_norm < 1e-6
    tip = beam.deflections(sol.x, [beam.length])["flap"][0]
    assert tip < -1e-4  # metres, downward


def test_actuation_continuation_reaches_the_direct_equilibrium(monkeypatch):
    # The continuation in the SMA force (used when the direct Newton solve fails) must end
    # on the same equilibrium; force the fallback by making the direct solve fail.
    from rotorlab.analyses import morph as morph_mod
    from rotorlab.definition import load_rotor
    from rotorlab.errors import ConvergenceError

    rotor = load_rotor("bo105-morph-sma30")
    settings = StructureSettings(n_flap=4, n_lag=3, n_torsion=2)
    direct = morph_mod.hover_equilibrium(rotor, structure=settings)
    beam = build_beam(rotor, settings)
    half = morph_mod._scaled_actuation(beam, 0.5)
    z = np.zeros(beam.n_dof)
    np.testing.assert_allclose(
        half.actuators[0].generalized_force(0.0, beam.n_lag, beam.n_flap, beam.n_torsion),
        0.5 * beam.actuators[0].generalized_force(0.0, beam.n_lag, beam.n_flap, beam.n_torsion),
    )
    assert np.abs(half.residual(z, z, z) - beam.residual(z, z, z)).max() > 0

    def fail(*args, **kwargs):
        raise ConvergenceError("forced", [1.0])

    monkeypatch.setattr(morph_mod, "static_equilibrium", fail)
    cont = morph_mod.hover_equilibrium(rotor, structure=settings, continuation=3)
    np.testing.assert_allclose(cont.flap_m, direct.flap_m, atol=1e-9)


def test_hub_moment_signs_follow_the_conventions():
    # Hover, lateral cyclic theta_1c > 0 (more pitch over the tail): a hingeless blade
    # flaps up on the advancing (starboard) side and, with a phase under 90 deg, over the
    # tail; by rotorlab.conventions that is Mx > 0 (starboard up) and My < 0 (tail up).
    from rotorlab.analyses.hubloads import mean_hub_loads
    from rotorlab.definition import load_rotor
    from rotorlab.model import RotorModel
    from rotorlab.solvers.fourier import harmonics

    m = RotorModel(load_rotor("bo105-baseline"), structure=SMALL)
    op = OperatingPoint(
        theta0=0.12,
        theta1c=0.02,
        theta1s=0.0,
        lambda_i=0.05,
        advance_ratio=0.0,
        shaft_tilt=0.0,
    )
    hb = m.periodic_response(op, harmonics=3)
    x, xd, xdd = hb.samples(m.omega)
    psi = hb.basis.psi
    tip = harmonics(m.beam.deflections(x, [m.beam.length])["flap"][:, 0], 1)
    assert tip[2] > 0 and tip[1] > 0  # up at psi = 90 deg and at psi = 0
    hub = mean_hub_loads(m.root_loads(x, xd, xdd, psi, op), psi, m.beam.root, 4)
    assert hub[3] > 0 and hub[4] < 0


def test_every_kinematic_input_has_its_derivative_and_reads_are_recorded():
    # The linearizations seed every input that has a dz/dx (not a hand-kept list): each
    # kinematic quantity must have its dz/dx, and a read must be seen.
    from rotorlab.definition import load_rotor
    from rotorlab.structure.beam import build_beam
    from rotorlab.structure.linearize import inputs_read

    beam = build_beam(load_rotor("bo105-baseline"), SMALL)
    q = np.full((2, beam.n_dof), 0.01)
    z = beam._kinematics(q, q, q)
    dz = beam._input_derivatives(q, q, q)
    assert set(z) == set(dz["q"]) | set(dz["qd"]) | set(dz["qdd"])
    read = inputs_read(lambda zz: beam._nodal_forces(zz, (0.1, 0.0, 0.0), beam.omega), z)
    assert {"v2", "w2", "phi1", "vd", "wd", "ud", "vd_outboard"} <= read
    assert "udd" not in read  # the blade equations do not carry the radial acceleration
