"""The blade's own modes: p-element beam and shaft modes against closed forms."""

import numpy as np
import pytest
from scipy.optimize import brentq

from rotorlab.structure.fem import bending_modes, torsion_modes
from rotorlab.structure.quadrature import running_integral
from rotorlab.structure.shapes import cantilever_eigenvalue

L = 2.0


def _const(value):
    return lambda s: np.full_like(s, value)


def test_uniform_cantilever_bending_and_torsion_frequencies():
    # Clamped-free Euler-Bernoulli beam: omega_n = (b_n / L)^2 sqrt(EI / m), cos b cosh b = -1;
    # uniform shaft: omega_n = (2n - 1) pi / 2L sqrt(GJ / I_p) (Blevins, Formulas for Natural
    # Frequency and Mode Shape, tables 8-1 and 7-7).  Eight degree-5 elements.
    mesh = np.linspace(0, L, 9)
    ei, m = 3.0e5, 12.0
    bend = bending_modes(mesh, _const(ei), _const(m), 6)
    exact = np.array([cantilever_eigenvalue(n) ** 2 for n in range(1, 7)]) / L**2 * np.sqrt(ei / m)
    np.testing.assert_allclose(bend.frequencies, exact, rtol=1e-5)
    tor = torsion_modes(mesh, _const(2.0e4), _const(0.05), 4)
    n = np.arange(1, 5)
    np.testing.assert_allclose(
        tor.frequencies, (2 * n - 1) * np.pi / (2 * L) * np.sqrt(2.0e4 / 0.05), rtol=1e-8
    )


def test_cantilever_with_tip_mass_matches_its_characteristic_equation():
    # Blevins table 8-1 (clamped-free with a tip mass M): with b = k L and ratio = M / (m L),
    # 1 + cos b cosh b + ratio b (cos b sinh b - sin b cosh b) = 0.
    ratio = 0.7

    def char(b):
        return (
            1
            + np.cos(b) * np.cosh(b)
            + ratio * b * (np.cos(b) * np.sinh(b) - np.sin(b) * np.cosh(b))
        )

    grid = np.linspace(0.3, 12, 4000)
    v = char(grid)
    roots = [
        brentq(char, a, b)
        for a, b, fa, fb in zip(grid[:-1], grid[1:], v[:-1], v[1:], strict=True)
        if fa * fb < 0
    ]
    modes = bending_modes(
        np.linspace(0, L, 11), _const(1.0), _const(1.0), 3, point_masses=[(L, ratio * L)]
    )
    np.testing.assert_allclose(modes.frequencies, (np.array(roots[:3]) / L) ** 2, rtol=1e-7)


def _stepped_cantilever_frequencies(a, ei, m, count):
    """Exact frequencies of a two-part cantilever (step at ``s = a``) by transfer matrices.

    Each part obeys ``EI w'''' = m omega^2 w`` exactly; ``w, w', EI w'', (EI w'')'`` are
    continuous at the step, and the free end has zero moment and shear.
    """

    def part(k, ei_k, x):
        c, s, ch, sh = np.cos(k * x), np.sin(k * x), np.cosh(k * x), np.sinh(k * x)
        # columns: cosh, sinh, cos, sin; rows: w, w', EI w'', (EI w'')'
        return np.array(
            [
                [ch, sh, c, s],
                [k * sh, k * ch, -k * s, k * c],
                [ei_k * k**2 * ch, ei_k * k**2 * sh, -ei_k * k**2 * c, -ei_k * k**2 * s],
                [ei_k * k**3 * sh, ei_k * k**3 * ch, ei_k * k**3 * s, -ei_k * k**3 * c],
            ]
        )

    def det(omega):
        k1, k2 = ((m[i] * omega**2 / ei[i]) ** 0.25 for i in range(2))
        # part 1 clamped: coefficients [1, 0, -1, 0] x A + [0, 1, 0, -1] x B
        c1 = part(k1, ei[0], a) @ np.array([[1, 0], [0, 1], [-1, 0], [0, -1]])
        state = c1  # 4 x 2 state at the step, per root unknown
        c2 = np.linalg.solve(part(k2, ei[1], 0.0), state)
        tip = part(k2, ei[1], L - a) @ c2
        return np.linalg.det(tip[2:])

    omegas = np.linspace(0.5, 1100, 11000)
    vals = [det(w) for w in omegas]
    out = []
    for w0, w1, f0, f1 in zip(omegas[:-1], omegas[1:], vals[:-1], vals[1:], strict=True):
        if f0 * f1 < 0:
            out.append(brentq(det, w0, w1, xtol=1e-13))
        if len(out) == count:
            break
    return np.array(out)


def test_stepped_cantilever_matches_the_exact_transfer_matrix_solution():
    # A 4x stiffness and 2x mass step at 0.2 L (like the bundled blades' root region): the
    # exact solution of the two Euler-Bernoulli parts joined at the step, against elements
    # that keep the step as a node.
    a, ei, m = 0.2 * L, (4.0e3, 1.0e3), (2.0, 1.0)
    exact = _stepped_cantilever_frequencies(a, ei, m, 4)
    mesh = np.concatenate([np.linspace(0, a, 3), np.linspace(a, L, 9)[1:]])
    modes = bending_modes(
        mesh, lambda s: np.where(s < a, ei[0], ei[1]), lambda s: np.where(s < a, m[0], m[1]), 4
    )
    np.testing.assert_allclose(modes.frequencies, exact, rtol=1e-7)
    # The bending moment is continuous only weakly (a natural condition of the element
    # solution): the curvature of the first two modes jumps by the stiffness ratio to 1e-4.
    d2 = modes(np.array([a - 1e-9, a + 1e-9]), 2)[:2]
    np.testing.assert_allclose(d2[:, 1] / d2[:, 0], ei[0] / ei[1], rtol=1e-4)


def test_running_integral_is_exact_for_piecewise_polynomials():
    # int_0^x of a piecewise quintic with a kink at 0.3: closed form by antiderivatives.
    def f(r):
        return np.where(r < 0.3, r**5, 2 * r**3 - 1)

    def F(x):
        x = np.asarray(x)
        inner = np.minimum(x, 0.3) ** 6 / 6
        outer = np.where(x > 0.3, (x**4 - 0.3**4) / 2 - (x - 0.3), 0.0)
        return inner + outer

    x = np.array([0.0, 0.1, 0.3, 0.55, 1.0])
    np.testing.assert_allclose(
        running_integral(f, x, [0.0, 0.3, 1.0], 3), F(x), rtol=1e-13, atol=1e-15
    )


@pytest.mark.parametrize("derivative", [3])
def test_bending_modes_refuse_derivatives_they_do_not_have(derivative):
    modes = bending_modes(np.linspace(0, L, 3), _const(1.0), _const(1.0), 2)
    with pytest.raises(ValueError, match=r"derivatives 0\.\.2"):
        modes(np.array([0.5]), derivative)


def test_a_spurious_break_next_to_a_real_one_changes_nothing():
    # A break a rounding step (or a micrometre) from another one, e.g. a tip-loss radius
    # next to a point mass, must not make the blade-mode basis singular: frequencies stay
    # those without it (an element 1e-15 m long once gave modes at 0.001/rev).
    from rotorlab.analyses.modes import rotating_modes
    from rotorlab.definition import load_rotor
    from rotorlab.structure.beam import build_beam

    rotor = load_rotor("bo105-smart")
    x = 0.2 * rotor.rotor.radius
    ref = [m.frequency_hz for m in rotating_modes(build_beam(rotor)).modes[:8]]
    for gap in (1e-3, 1e-6, 1e-15):
        got = [
            m.frequency_hz
            for m in rotating_modes(build_beam(rotor, extra_breaks=(x + gap,))).modes[:8]
        ]
        np.testing.assert_allclose(got, ref, rtol=1e-9)
