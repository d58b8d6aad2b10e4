"""The rotor model's assembled linearizations against modal complex step and finite differences."""

import numpy as np
import pytest

from rotorlab.aero.inflow import TabulatedInflow
from rotorlab.definition import load_rotor
from rotorlab.model import RotorModel
from rotorlab.operating_point import OperatingPoint
from rotorlab.structure.beam import StructureSettings
from tests.reference.complex_step import complex_step_jacobians


def random_case(model, seed, n_psi, theta0, theta1s, advance_ratio):
    """Return ``(model, psi, q, qd, qdd, op)``: random modal states at ``n_psi`` azimuths.

    The operating point is a forward-flight one (``theta1c`` 0.02, shaft tilt 0.07 rad,
    ``lambda_i`` 0.03) with the given collective, ``theta1s`` (rad) and advance ratio.
    """
    rng = np.random.default_rng(seed)
    n = model.beam.n_dof
    psi = np.linspace(0.0, 2 * np.pi, n_psi, endpoint=False)
    q, qd, qdd = (s * rng.standard_normal((n_psi, n)) for s in (0.02, 0.5, 20.0))
    op = OperatingPoint(
        theta0=np.array([theta0]), theta1c=np.array([0.02]), theta1s=np.array([theta1s]),
        advance_ratio=advance_ratio, shaft_tilt=0.07, lambda_i=0.03,
    )  # fmt: skip
    return model, psi, q, qd, qdd, op


@pytest.fixture(scope="module")
def case():
    model = RotorModel(load_rotor("bo105-smart"), structure=StructureSettings(3, 3, 2))
    return random_case(model, seed=3, n_psi=5, theta0=0.12, theta1s=-0.05, advance_ratio=0.25)


def _modal(fun, q, qd, qdd):
    """Complex step on every modal coordinate of ``fun(q, qd, qdd) -> (..., c)``."""
    return complex_step_jacobians(lambda a, b, c: fun(a, b, c), q, qd, qdd)


@pytest.mark.parametrize("which", ["residual", "root_loads", "disk_airloads"])
def test_model_jacobians_equal_modal_complex_step_and_finite_differences(case, which):
    model, psi, q, qd, qdd, op = case

    def fun(a, b, c):
        extra = a.ndim - q.ndim  # the batch of perturbations of complex_step_jacobians
        p = psi.reshape(psi.shape + (1,) * extra)
        return getattr(model, which)(a, b, c, p, op)

    fast = {
        "residual": model.jacobians,
        "root_loads": model.root_load_jacobians,
        "disk_airloads": model.disk_airload_jacobians,
    }[which](q, qd, qdd, psi, op)
    ref = _modal(fun, q, qd, qdd)
    for x, arg in (("q", 0), ("qd", 1), ("qdd", 2)):
        size = np.abs(ref[x]).max()
        np.testing.assert_allclose(fast[x], ref[x], rtol=0, atol=1e-10 * size)
        # one column by central differences
        base = [q, qd, qdd]
        h = 1e-6 * max(np.abs(base[arg]).max(), 1e-3)
        k = 1
        plus = [b.copy() for b in base]
        minus = [b.copy() for b in base]
        plus[arg][:, k] += h
        minus[arg][:, k] -= h
        fd = (fun(*plus) - fun(*minus)) / (2 * h)
        np.testing.assert_allclose(fast[x][..., k], fd, rtol=0, atol=1e-5 * size)


def test_tabulated_inflow_evaluations_are_cached_and_unchanged():
    x = np.linspace(0.2, 1.0, 9)
    psi = 2 * np.pi * np.arange(12) / 12
    values = 0.05 + 0.01 * np.cos(psi)[:, None] * x + 0.003 * np.sin(2 * psi)[:, None]
    table = TabulatedInflow(x, values)
    nodes = np.array([0.25, 0.5, 0.97])
    grid = np.linspace(0.0, 2 * np.pi, 7)[:, None]
    first = table.value(nodes, grid)
    assert table.value(nodes, grid) is first  # the same stations and azimuths: no re-interpolation
    assert not first.flags.writeable
    np.testing.assert_array_equal(first, table._interpolate(nodes, grid[..., 0:1], False))
    np.testing.assert_array_equal(table.rate(nodes, grid), table._interpolate(nodes, grid, True))
    np.testing.assert_allclose(table.value(x, psi[:, None]), values, atol=1e-15)


def test_jacobians_are_exact_where_the_prandtl_glauert_factor_is_capped():
    """Above M = 0.9 the capped Prandtl-Glauert factor is constant: no Mach derivative.

    At mu = 0.45 the advancing tip of the bundled rotor runs at M 0.93; every column of
    the residual's Jacobian against central differences (which see the cap as it is).
    """
    model = RotorModel(load_rotor("bo105-smart"), structure=StructureSettings(3, 3, 2))
    rng = np.random.default_rng(8)
    n, psi = model.beam.n_dof, np.array([0.5 * np.pi, 0.6 * np.pi])  # the advancing side
    q, qd, qdd = (s * rng.standard_normal((psi.size, n)) for s in (0.01, 0.2, 5.0))
    op = OperatingPoint(
        theta0=np.array([0.12]), theta1c=np.array([0.02]), theta1s=np.array([-0.1]),
        advance_ratio=0.45, shaft_tilt=0.1, lambda_i=0.02,
    )  # fmt: skip
    ut = model.omega * model.radius * (model.x + 0.45 * np.sin(psi)[:, None])
    assert np.max(ut / model.sound_speed) > 0.9
    jac = model.jacobians(q, qd, qdd, psi, op)["q"]
    size = np.abs(jac).max()
    for k in range(n):
        h = 1e-7
        plus, minus = q.copy(), q.copy()
        plus[:, k] += h
        minus[:, k] -= h
        fd = (model.residual(plus, qd, qdd, psi, op) - model.residual(minus, qd, qdd, psi, op)) / (2 * h)
        np.testing.assert_allclose(jac[..., k], fd, rtol=0, atol=1e-6 * size)
