"""The Jacobians' derivative paths against an independent complex step.

``greenberg.section_load_derivatives`` (the section loads' chain rule, used by the trim
Jacobians) and ``linearize.Dual`` (forward mode, used by the nodal Jacobians) are each
compared with the complex step of the function they differentiate; the model-level
Jacobians with a C81 table and Prandtl's tip loss with the modal complex step of the
full residual and root loads.
"""

import math

import numpy as np
import pytest

from rotorlab.aero.airfoils import AnalyticCoefficients, TableCoefficients
from rotorlab.aero.c81 import read_c81, write_c81
from rotorlab.aero.greenberg import (
    QuasiSteadyGreenberg,
    section_load_derivatives,
    section_loads,
)
from rotorlab.structure.linearize import Dual
from tests.reference.complex_step import complex_step_jacobians
from tests.unit.test_model_jacobians import random_case

H = 1e-30
NACA = AnalyticCoefficients(
    5.73, math.radians(-1.0), 0.008, 0.01, 0.35, -0.01, math.radians(14), compressible=True
)


@pytest.fixture(scope="module")
def table(tmp_path_factory):
    alpha = np.array([-180.0, -120.0, -20.0, -10.0, 0.0, 8.0, 16.0, 30.0, 120.0, 180.0])
    mach = np.array([0.0, 0.4, 0.6, 0.8, 1.0])
    a = np.radians(alpha)[:, None]
    cl = np.sin(2 * a) * (1.2 + 0.5 * mach) + 0.1 * mach
    cd = 0.01 + np.sin(a) ** 2 + 0.02 * mach
    cm = -0.02 * np.sin(a) - 0.01 * mach
    path = write_c81(tmp_path_factory.mktemp("c81") / "t.c81", "T", alpha, mach, cl, cd, cm)
    return TableCoefficients(read_c81(path))


def _inputs():
    """Section inputs over forward and reverse flow, attached and stalled, up and down."""
    rng = np.random.default_rng(7)
    n = 400
    ut = np.concatenate([rng.uniform(20.0, 220.0, n // 2), rng.uniform(-60.0, 15.0, n // 2)])
    up = rng.uniform(-40.0, 40.0, n)
    return (
        ut, up, rng.uniform(-300.0, 300.0, n), rng.uniform(-300.0, 300.0, n),
        rng.uniform(-0.4, 0.6, n), rng.uniform(-3.0, 3.0, n), rng.uniform(-80.0, 80.0, n),
    )  # fmt: skip


@pytest.mark.parametrize("foil", ["analytic", "table"])
@pytest.mark.parametrize(
    "model",
    [QuasiSteadyGreenberg(), QuasiSteadyGreenberg(noncirculatory=False, pitch_rate_downwash=False)],
)
def test_section_load_derivatives_equal_complex_step(foil, model, table):
    coefficients = (NACA if foil == "analytic" else table).coefficients
    s = _inputs()
    n = s[0].size
    chord = np.linspace(0.2, 0.35, n)
    factor = np.where(np.arange(n) % 5 == 0, 0.0, 1.0)
    args = (chord, 1.2, 340.0, coefficients)
    kw = dict(lift_factor=factor, model=model)
    loads, slopes = section_load_derivatives(*s, *args, **kw)
    np.testing.assert_allclose(
        np.stack(loads), np.stack(section_loads(*s, *args, **kw)), rtol=1e-13
    )
    for j in range(7):
        pert = list(s)
        pert[j] = s[j] + 1j * H
        ref = [v.imag / H for v in section_loads(*pert, *args, **kw)]
        for k in range(3):
            scale = np.abs(ref[k]).max() + 1e-300
            np.testing.assert_allclose(slopes[k][j], ref[k], rtol=0, atol=1e-11 * scale)


def test_dual_equals_complex_step_and_refuses_what_it_cannot_carry():
    rng = np.random.default_rng(1)
    a0, b0 = rng.uniform(0.1, 2.0, 50), rng.uniform(-2.0, 2.0, (3, 50))

    def f(a, b):
        c = np.sin(2 * a) * b / (1 + a * a) - np.sqrt(b * b + 3) ** 3 + 3 * np.cos(a) - a
        c = c + np.exp(0.1 * b) - np.arctan(a / (b + 5)) + (-b) * np.square(a) - 2.0 / (1 + b * b)
        c = np.where(np.real(b) > 0, c, 2 * c + b)
        return np.stack([c, a + 0 * b, np.ones_like(b0)], axis=-1)

    res = f(Dual.seed(a0, "a"), Dual.seed(b0, "b"))
    np.testing.assert_allclose(res.value, f(a0, b0), rtol=1e-14)
    np.testing.assert_allclose(res.derivative("a"), f(a0 + 1j * H, b0).imag / H, rtol=1e-13)
    np.testing.assert_allclose(res.derivative("b"), f(a0, b0 + 1j * H).imag / H, rtol=1e-13)
    np.testing.assert_array_equal(res.derivative("c"), 0.0)
    with pytest.raises(TypeError):
        np.asarray(Dual.seed(a0, "a"))
    with pytest.raises(TypeError):
        np.arcsin(Dual.seed(a0, "a"))
    with pytest.raises(TypeError):
        np.concatenate([Dual.seed(a0, "a"), a0])


@pytest.fixture(scope="module")
def c81_case(table):
    from rotorlab.aero.tiploss import PrandtlTipLoss
    from rotorlab.definition import load_rotor
    from rotorlab.model import AeroSettings, RotorModel
    from rotorlab.structure.beam import StructureSettings

    model = RotorModel(
        load_rotor("bo105-smart"),
        structure=StructureSettings(3, 3, 2),
        aero=AeroSettings(tip_loss=PrandtlTipLoss()),
    )
    model._airfoils = [(mask, table) for mask, _ in model._airfoils]  # every node on the table
    return random_case(model, seed=5, n_psi=4, theta0=0.15, theta1s=-0.08, advance_ratio=0.35)


@pytest.mark.parametrize("which", ["residual", "root_loads", "disk_airloads"])
def test_c81_model_jacobians_equal_modal_complex_step(c81_case, which):
    model, psi, q, qd, qdd, op = c81_case

    def fun(a, b, c):
        p = psi.reshape(psi.shape + (1,) * (a.ndim - q.ndim))
        return getattr(model, which)(a, b, c, p, op)

    method = {"residual": "jacobians", "root_loads": "root_load_jacobians",
              "disk_airloads": "disk_airload_jacobians"}[which]  # fmt: skip
    for _ in range(2):  # the second at the same state reuses the linearized airloads
        fast = getattr(model, method)(q, qd, qdd, psi, op)
        ref = complex_step_jacobians(fun, q, qd, qdd)
        for x in ("q", "qd", "qdd"):
            size = np.abs(ref[x]).max()
            np.testing.assert_allclose(fast[x], ref[x], rtol=0, atol=1e-10 * size)
    # reverse flow and a stalled retreating side are in the case
    lam, _ = model.inflow_ratio(psi, op)
    z = model.beam._kinematics(q, qd, qdd)
    ut, up, _, _ = model._velocities(z, psi, op, lam, 0 * lam)
    assert np.any(ut < 0) and np.any(np.abs(np.arctan2(up, ut)) > 0.3)


def test_linearizations_reuse_a_state_only_when_it_is_equal(c81_case):
    # The section loads, the linearized airloads and the nodal kinematics are kept for the
    # next call at an equal state; each state here follows another one on the same model.
    from rotorlab.model import RotorModel

    model, psi, q, qd, qdd, op = c81_case
    states = [
        (q, qd, qdd, op),
        (1.1 * q, qd, qdd, op),
        (q, qd, qdd, op.replace(theta0=op.theta0 + 0.01)),
        (q, 0.9 * qd, qdd, op),
        (q, qd, qdd, op),
    ]
    for a, b, c, o in states:
        fresh = RotorModel(model.rotor, model.structure, model.aero, model.inflow)
        fresh._airfoils = model._airfoils
        for method in ("residual", "root_loads", "jacobians", "root_load_jacobians"):
            used = getattr(model, method)(a, b, c, psi, o)
            alone = getattr(fresh, method)(a, b, c, psi, o)
            if isinstance(used, dict):
                for x in ("q", "qd", "qdd"):
                    np.testing.assert_array_equal(used[x], alone[x])
            else:
                np.testing.assert_array_equal(used, alone)
