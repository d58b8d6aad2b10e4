"""Hub and root terms: definition checks, linearization, shapes and the pitch of delta3."""

import math

import numpy as np
import pytest

from rotorlab.analyses.modes import linear_matrices
from rotorlab.definition import loads_rotor
from rotorlab.errors import DefinitionError
from rotorlab.model import RotorModel
from rotorlab.operating_point import OperatingPoint
from rotorlab.structure.beam import StructureSettings, build_beam
from tests.unit.test_beam import (
    _assert_assembled_equal_modal_complex_step,
    _assert_matches_finite_differences,
    _state,
)

SMALL = StructureSettings(n_flap=3, n_lag=3, n_torsion=2)
ELASTOMER = (
    "elastomeric_damper = { storage_stiffness = 1.0e4, loss_stiffness = 5.0e3, "
    "reference_frequency_per_rev = 0.3 }"
)


def _hub(root: str, base="bo105-baseline"):
    return loads_rotor(f'extends = "{base}"\nname = "hub"\n[rotor]\nroot = {{ {root} }}\n')


FULL = (
    'kind = "hinge", offset = 0.05, lag_offset = 0.09, flap_spring = 1e4, lag_spring = 2e4, '
    f"lag_damper = 3e3, pitch_link_stiffness = 2e4, delta3_deg = 25.0, {ELASTOMER}"
)


@pytest.fixture(scope="module")
def full():
    return build_beam(_hub(FULL), SMALL)


def test_hub_terms_jacobians_match_finite_differences(full):
    q, qd, qdd = _state(full, seed=1)
    kw = {"theta_c": 0.12, "theta_c_dot": 0.3, "theta_c_ddot": -5.0}
    _assert_matches_finite_differences(full, full.jacobians(q, qd, qdd, **kw), q, qd, qdd, **kw)


def test_hub_terms_assembled_jacobians_equal_modal_complex_step(full):
    _assert_assembled_equal_modal_complex_step(full, seed=4, n=5)


def test_delta3_and_pitch_link_keep_the_linearization_conservative():
    # Hamilton's principle with the constraint theta = -tan(delta3) beta: M, K symmetric and
    # C skew about the undeformed blade (Meirovitch, Methods of Analytical Dynamics, ch. 4)
    # only if the pitching moment does its work in the flap equations too.
    beam = build_beam(_hub(FULL.split(", lag_damper")[0] + ", pitch_link_stiffness = 2e4, "
                           "delta3_deg = 25.0"), SMALL)  # fmt: skip
    assert beam.restraint.lag_damping == 0.0 and beam.restraint.delta3 > 0
    M, C, K = linear_matrices(beam, theta_c=0.15)
    np.testing.assert_allclose(M, M.T, atol=1e-12 * np.abs(M).max())
    np.testing.assert_allclose(K, K.T, atol=1e-12 * np.abs(K).max())
    np.testing.assert_allclose(C, -C.T, atol=1e-12 * np.abs(C).max())


def test_lag_damper_is_a_rank_one_damping_on_the_lag_hinge_rate():
    with_damper = build_beam(
        _hub('kind = "hinge", offset = 0.05, lag_offset = 0.09, lag_damper = 3e3'), SMALL
    )
    without = build_beam(_hub('kind = "hinge", offset = 0.05, lag_offset = 0.09'), SMALL)
    dC = linear_matrices(with_damper)[1] - linear_matrices(without)[1]
    sl = with_damper.slices
    lag_length = 4.912 * (1 - 0.09)  # the rigid lag function (r - e_l) / (R - e_l)
    assert dC[sl["lag"], sl["lag"]][0, 0] == pytest.approx(3e3 / lag_length**2, rel=1e-12)
    assert np.count_nonzero(np.abs(dC) > 1e-9) == 1


def test_elastomeric_damper_is_its_spring_and_viscous_equivalent():
    rotor = _hub(f'kind = "hinge", offset = 0.05, {ELASTOMER}')
    restraint = build_beam(rotor, SMALL).restraint
    assert restraint.lag_spring == pytest.approx(1.0e4)
    assert restraint.lag_damping == pytest.approx(5.0e3 / (0.3 * 44.4))
    same = _hub(
        'kind = "hinge", offset = 0.05, elastomeric_damper = { storage_stiffness = 1.0e4, '
        f"loss_stiffness = 5.0e3, reference_frequency = {0.3 * 44.4} }}"
    )
    assert build_beam(same, SMALL).restraint.lag_damping == pytest.approx(restraint.lag_damping)


def test_lag_functions_vanish_inboard_of_the_lag_hinge(full):
    r = full.r
    e_lag = 0.09 * 4.912
    inboard = r < e_lag
    assert inboard.sum() > 5  # Gauss nodes between the hinges
    for key in ("v0", "v1", "v2"):  # (g_lag, an outboard integral, does not vanish)
        assert np.all(full.basis[key][:, inboard] == 0.0), key
    assert np.any(full.basis["w1"][:, inboard] != 0.0)  # flap functions live there
    s = np.array([0.02, e_lag - full.root - 1e-9, e_lag - full.root + 0.1])
    q = np.zeros(full.n_dof)
    q[full.slices["lag"]] = 1.0
    v = full.deflections(q, s)["lag"]
    assert v[0] == 0.0 and v[1] == 0.0 and v[2] != 0.0


def test_coincident_hinges_by_default():
    a = build_beam(_hub('kind = "hinge", offset = 0.05, lag_spring = 2e4'), SMALL)
    b = build_beam(
        _hub('kind = "hinge", offset = 0.05, lag_offset = 0.05, lag_spring = 2e4'), SMALL
    )
    for x, y in zip(linear_matrices(a), linear_matrices(b), strict=True):
        np.testing.assert_array_equal(x, y)


def test_pitch_link_adds_a_rigid_root_pitch_with_its_spring():
    beam = build_beam(_hub('kind = "cantilever", offset = 0.05, pitch_link_stiffness = 2e4'), SMALL)
    assert beam.n_torsion == SMALL.n_torsion + 1
    t = beam.slices["torsion"]
    assert np.all(beam.basis["t0"][0] == 1.0) and np.all(beam.basis["t1"][0] == 0.0)
    clamped = build_beam(_hub('kind = "cantilever", offset = 0.05'), SMALL)
    K, K0 = linear_matrices(beam)[2], linear_matrices(clamped)[2]
    # The elastic torsion block is today's; the spring sits on the rigid function only.
    np.testing.assert_allclose(
        K[t, t][1:, 1:], K0[clamped.slices["torsion"]][:, clamped.slices["torsion"]]
    )
    spring = beam._root_spring_matrix
    assert spring[t, t][0, 0] == pytest.approx(2e4) and np.count_nonzero(spring) == 1


def test_delta3_pitch_reaches_the_airloads():
    rotor = _hub('kind = "hinge", offset = 0.05, delta3_deg = 30.0')
    model = RotorModel(rotor, structure=SMALL)
    beam = model.beam
    q = np.zeros(beam.n_dof)
    beta = 0.05  # rad: flap hinge rotation, rigid flap function (r - e_f) / L
    q[beam.slices["flap"].start] = beta * beam.length
    zero = np.zeros_like(q)
    op = OperatingPoint(theta0=0.1, theta1c=0.0, theta1s=0.0, lambda_i=0.05, advance_ratio=0.0,
                        shaft_tilt=0.0)  # fmt: skip
    z, _ = model.blade_airloads(q, zero, zero, np.array(0.0), op)
    pitch = beam.total_pitch(z, (0.1, 0.0, 0.0))[0]
    expected = beam.fields["twist"] + 0.1 - math.tan(math.radians(30.0)) * beta
    np.testing.assert_allclose(pitch, expected, atol=1e-14)
    # The same blade without delta3 sees more lift at the same flap angle.
    plain = RotorModel(_hub('kind = "hinge", offset = 0.05'), structure=SMALL)
    fz = model.blade_airloads(q, zero, zero, np.array(0.0), op)[1][1]
    fz0 = plain.blade_airloads(q, zero, zero, np.array(0.0), op)[1][1]
    assert fz.sum() < 0.8 * fz0.sum()


@pytest.mark.parametrize(
    ("root", "field"),
    [
        ('kind = "hinge", offset = 0.05, lag_offset = 0.04', "rotor.root.lag_offset"),
        ('kind = "hinge", offset = 0.05, lag_offset = 1.0', "rotor.root.lag_offset"),
        ('kind = "hinge", offset = 0.05, lag_damper = -1.0', "lag_damper"),
        ('kind = "hinge", offset = 0.05, delta3_deg = 80.0', "delta3_deg"),
        ('kind = "cantilever", offset = 0.05, pitch_link_stiffness = 0.0', "pitch_link_stiffness"),
        ('kind = "cantilever", offset = 0.05, delta3_deg = 10.0', "delta3_deg"),
        (
            'kind = "hinge", offset = 0.05, elastomeric_damper = { storage_stiffness = 1.0, '
            "loss_stiffness = 1.0 }",
            "reference_frequency",
        ),
        (
            'kind = "hinge", offset = 0.05, elastomeric_damper = { storage_stiffness = 1.0, '
            "loss_stiffness = 1.0, reference_frequency = 10.0, reference_frequency_per_rev = 0.3 }",
            "reference_frequency",
        ),
    ],
)
def test_bad_root_options_name_the_field(root, field):
    with pytest.raises(DefinitionError) as err:
        _hub(root)
    assert field in str(err.value)


def test_an_sma_rod_inboard_of_the_lag_hinge_is_refused():
    # The blade between the hinges is rigid in lag: a rod there would bend it.
    text = (
        'extends = "bo105-smart"\nname = "hub"\n[rotor]\n'
        'root = { kind = "hinge", offset = 0.05, lag_offset = 0.08 }\n'
        '[[sma_actuators]]\nname = "sma1"\nstart = 0.06\nend = 0.12\nactive = true\n'
    )
    with pytest.raises(DefinitionError, match=r"sma_actuators\[0\]\.start: 0\.06"):
        loads_rotor(text)
