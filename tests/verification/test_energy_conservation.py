"""Energy (Jacobi integral) conservation of the blade with aerodynamics and damping off.

Hodges & Dowell (NASA TN D-7818, 1974) derive the moderate-deflection flap-lag-torsion
equations from Hamilton's principle, and ``docs/structure.md`` derives the set coded in
:class:`rotorlab.structure.beam.BeamModel` the same way.  In the rotating frame, at
constant rotor speed and held control pitch, with no aerodynamic loads and no structural
damping, the Lagrangian ``L = T2 + T1 + T0 - U`` is autonomous, so its Jacobi integral

    H = T2 - T0 + U = 1/2 q_dot^T M(q) q_dot + V(q)

is a constant of the motion (Meirovitch, Methods of Analytical Dynamics, 1970, ch. 4):
the Coriolis terms come from ``T1``, linear in the rates, and do no work; a
conservative-gyroscopic system linearized about an equilibrium has ``M``, ``K``
symmetric and ``G = dR/dq_dot`` skew-symmetric.  Both are checked here without
re-implementing any formula of the beam:

* ``V(q)`` is the work of the beam's own static generalized force ``R(q, 0, 0)`` along
  the straight path from the static equilibrium ``q_e`` (Gauss-Legendre in the path
  parameter; exact when ``R(q, 0, 0)`` is a gradient, checked here by path independence),
* ``T2`` uses ``M(q) = dR/dq_ddot`` at the current ``q`` (the pitch-rate inertia terms make
  ``M`` depend on the twist: it varies by ~3e-5 relative over the motion, and a frozen
  ``M(q_e)`` shows an apparent drift of 7.6e-6, above the tolerance).

The Coriolis pair is the foreshortening term ``2 m Omega u_dot`` in the lag equation and
the Coriolis tension ``T_c = int_x^R 2 m Omega v_dot`` on ``v' dv' + w' dw'`` (Hodges &
Dowell's ``-2 m Omega int_0^x (v' v_dot' + w' w_dot')`` and ``-(T_c v')'``), plus the
precone pair ``-/+ 2 m Omega beta_pc (w_dot, v_dot)``.  They are bilinear in ``q`` and
``q_dot`` (not quadratic in the rates), gyroscopic, and ``H`` is exact for them.  About
the static equilibrium of a preconed blade (flap slope ``w_e'`` from the centrifugal
relief of the precone) the foreshortening and Coriolis-tension terms become linear
flap-lag couplings ``2 Omega m w_e' w_dot'``, so they are exercised at first order.

The checks fail when a Coriolis term is dropped or its sign flipped; tried (in
``test_broken_coriolis_terms_are_detected``, by wrapping ``_nodal_forces``): the sign
of ``2 Omega beta_pc m w_dot`` in ``f_v``, of ``2 Omega beta_pc m v_dot`` in ``f_w``,
dropping ``2 Omega m u_dot`` in ``f_v``, and dropping the Coriolis tension ``T_c``.
Relative drift of ``H`` over one revolution, bo105-smart, 256 steps: 0.29, 0.11, 0.019
and 0.059 against 3.7e-7 for the code as derived (1.2e-8 with 512 steps).  Flipping
*both* precone terms together is a consistent (skew) gyroscopic error that no energy
argument can see.
"""

import dataclasses

import numpy as np
import pytest

from rotorlab.analyses.modes import linear_matrices, static_equilibrium
from rotorlab.definition import load_rotor, loads_rotor
from rotorlab.solvers.time_marching import rk4
from rotorlab.structure.beam import BeamModel, StructureSettings, build_beam

SETTINGS = StructureSettings(n_flap=3, n_lag=3, n_torsion=2)
THETA_C = 0.15  # rad, held collective: pitch couplings through the cg offsets are active

# Fixed-step RK4 dissipates a mode of frequency w by (w h)^6 / 72 of its energy per step,
# so the drift of H over a revolution falls as h^5.  Measured (relative drift, steps per
# revolution): cantilever 3.7e-7 (256), 1.2e-8 (512), 3.7e-10 (1024), ratios 31.7 = 2^5;
# hinged, whose highest mode is at 30/rev (13/rev for the cantilever), 2.2e-5 (512),
# 7.0e-7 (1024), 2.2e-8 (2048).  Each tolerance (on the finer run, ``CASES[...]["tol"]``)
# is 14-80x the integration error and > 1e3x below every broken variant (>= 1.9e-2).
# Round-off of the assembled Jacobians: ~150 nodes x a few terms each, eps = 2.2e-16 of
# the largest entry.  About the deflected blade the skew part of C also carries the
# quadrature truncation of the Coriolis triangle integral (inner for u_dot, outer for
# T_c): a degree-15 polynomial per segment with the blade-mode basis, which 6 Gauss points
# do not integrate exactly (measured up to 1.2e-12 on other rotors, 9e-15 with 10 points).
# Broken variants: ~1.
SYMMETRY_TOL = 1e-12

_GL_S, _GL_W = np.polynomial.legendre.leggauss(8)
_GL_S, _GL_W = 0.5 * (_GL_S + 1.0), 0.5 * _GL_W  # on [0, 1]

CASES = {
    # hingeless, point masses 1 cm above the elastic axis, twist, 2.5 deg precone
    "cantilever": dict(rotor=lambda: load_rotor("bo105-smart"), steps=(256, 512), tol=1e-6),
    # articulated with hinge springs: rigid rotations in both bending sets, stiffer
    # high modes, hence a finer step
    "hinged": dict(
        rotor=lambda: loads_rotor(
            'extends = "bo105-smart"\nname = "hinged-smart"\n[rotor]\n'
            'root = { kind = "hinge", offset = 0.05, flap_spring = 2.0e4, lag_spring = 5.0e4 }\n'
        ),
        steps=(512, 1024),
        tol=1e-5,
    ),
}


@dataclasses.dataclass(frozen=True)
class Case:
    beam: BeamModel
    q_eq: np.ndarray
    steps: tuple
    tol: float


@pytest.fixture(scope="module", params=list(CASES))
def case(request):
    spec = CASES[request.param]
    beam = build_beam(spec["rotor"](), SETTINGS)
    assert beam.precone > 0.04  # the precone Coriolis pair must be exercised
    return Case(beam, _equilibrium(beam), spec["steps"], spec["tol"])


def _equilibrium(beam):
    """Check the static deflection under centrifugal loads, ``R(q, 0, 0) = 0`` by Newton."""
    q = static_equilibrium(beam, theta_c=THETA_C).x
    zero = np.zeros(beam.n_dof)
    K = beam.jacobians(q, zero, zero, theta_c=THETA_C, wrt=("q",))["q"]
    assert np.abs(beam.residual(q, zero, zero, theta_c=THETA_C)).max() < 1e-9 * np.abs(K).max()
    return q


def _initial_state(beam, q_eq):
    """Equilibrium plus a realistic lag-flap perturbation (displacement and rate).

    Tip amplitudes (cantilever modes are 2 at the tip, hinged rigid modes 1): lag ~5 cm,
    flap ~15 cm (about 2 deg), second modes a few mm; rates at the modal frequencies, in
    flap against the displacement so that the modes are not in phase.
    """
    om, sl = beam.omega, beam.slices
    lag, flap = sl["lag"].start, sl["flap"].start
    q0, qd0 = q_eq.copy(), np.zeros(beam.n_dof)
    q0[lag] += 0.02
    qd0[lag] += 0.02 * 0.7 * om
    q0[flap] += 0.05
    qd0[flap] -= 0.05 * 1.1 * om
    qd0[flap + 1] += 0.005 * 2.85 * om
    qd0[lag + 1] += 0.003 * 3.5 * om
    return q0, qd0


def _potential(beam, q, q_ref):
    """``V(q) - V(q_ref)``: work of the static force ``R(q, 0, 0)`` along the straight path.

    Batched over the leading axes of ``q``.
    """
    dq = q - q_ref
    path = q_ref + _GL_S[:, None] * dq[..., None, :]
    zero = np.zeros_like(path)
    force = beam.residual(path, zero, zero, theta_c=THETA_C)
    return np.einsum("s,...sn,...n->...", _GL_W, force, dq)


def _mass(beam, q):
    zero = np.zeros_like(q)
    return beam.jacobians(q, zero, zero, theta_c=THETA_C, wrt=("qdd",))["qdd"]


def jacobi_integral(beam, q, qd, q_eq):
    """``H = 1/2 q_dot^T M(q) q_dot + V(q)``, with ``V(q_eq) = 0`` (batched)."""
    kinetic = 0.5 * np.einsum("...i,...ij,...j->...", qd, _mass(beam, q), qd)
    return kinetic + _potential(beam, q, q_eq)


def _acceleration(beam):
    """``q_ddot = -M^-1 R(q, q_dot, 0)`` (``R`` is affine in ``q_ddot``), no loads."""

    def accel(t, q, qd):
        zero = np.zeros_like(q)
        r0 = beam.residual(q, qd, zero, theta_c=THETA_C)
        mass = beam.jacobians(q, qd, zero, theta_c=THETA_C, wrt=("qdd",))["qdd"]
        return -np.linalg.solve(mass, r0[..., None])[..., 0]

    return accel


def energy_drift(beam, q_eq, steps):
    """Largest ``|H(t) - H(0)| / (H(0) - V(q_eq))`` over one revolution, RK4 at ``steps``."""
    q0, qd0 = _initial_state(beam, q_eq)
    qs, qds = [q0], [qd0]

    def record(k, t, q, qd):
        qs.append(q.copy())
        qds.append(qd.copy())

    rk4(_acceleration(beam), q0, qd0, 0.0, 2 * np.pi / beam.omega / steps, steps, record)
    h = jacobi_integral(beam, np.array(qs), np.array(qds), q_eq)
    assert h[0] > 0
    return float(np.abs(h - h[0]).max() / h[0])


def gyroscopic_defects(beam, q_eq):
    """Relative asymmetry of ``M``, ``K`` and symmetric part of ``G`` about ``q_eq``."""
    M, G, K = linear_matrices(beam, q_eq, theta_c=THETA_C)
    return {
        "M": np.abs(M - M.T).max() / np.abs(M).max(),
        "K": np.abs(K - K.T).max() / np.abs(K).max(),
        "G": np.abs(G + G.T).max() / np.abs(G).max(),
    }


def test_jacobi_integral_is_conserved_over_a_revolution(case):
    """Energy is conserved over a revolution with aerodynamics and damping off.

    Hamilton's principle (Hodges & Dowell TN D-7818): with no aerodynamics and no
    damping, ``H = T2 - T0 + U`` is constant; the remaining drift is RK4 error, shown by
    its convergence at (at least) fourth order in the step.  Fails when a Coriolis term
    is dropped or sign-flipped (see the module docstring and the test below).
    """
    beam, q_eq = case.beam, case.q_eq
    # V is well defined at these amplitudes: the static force is an exact gradient.
    q0, _ = _initial_state(beam, q_eq)
    mid = q_eq + 0.5 * (q0 - q_eq) + 0.01 * np.sin(np.arange(beam.n_dof) + 1.0)
    direct = _potential(beam, q0, q_eq)
    two_legs = _potential(beam, mid, q_eq) + _potential(beam, q0, mid)
    assert two_legs == pytest.approx(direct, rel=1e-10)

    coarse, fine = (energy_drift(beam, q_eq, n) for n in case.steps)
    assert fine < case.tol, (coarse, fine)
    assert coarse / fine > 16, (coarse, fine)  # integration error, not a model defect


def test_linearization_about_the_deflected_equilibrium_is_conservative_gyroscopic(case):
    """The linearization is that of a conservative gyroscopic system.

    About the static equilibrium (slopes nonzero, so the foreshortening and Coriolis-
    tension terms contribute to ``G``, not only the precone pair): ``M``, ``K`` symmetric,
    ``G`` skew (Lagrangian system, Meirovitch ch. 4; Hodges & Dowell TN D-7818).  Fails,
    with defects of order one, when a Coriolis term is dropped or sign-flipped.
    """
    defects = gyroscopic_defects(case.beam, case.q_eq)
    assert max(defects.values()) < SYMMETRY_TOL, defects
    assert np.all(np.linalg.eigvalsh(_mass(case.beam, case.q_eq)) > 0)
    # the deflection matters: G about q_eq differs from G about the undeformed blade
    G0 = linear_matrices(case.beam, None, theta_c=THETA_C)[1]
    G = linear_matrices(case.beam, case.q_eq, theta_c=THETA_C)[1]
    assert np.abs(G - G0).max() > 0.1 * np.abs(G0).max()


# --- the checks have teeth: deliberately broken Coriolis terms ---------------------------


def _broken(beam, kind):
    """``beam`` with one Coriolis term of ``_nodal_forces`` flipped or dropped.

    Uses the private node quantities of ``BeamModel._kinematics`` (``wd``, ``vd``, ``ud``,
    ``vd_outboard``, ``v1``, ``w1``); follow them if they are renamed.
    """

    class Broken(BeamModel):
        def _nodal_forces(self, z, pitch, om, loads=None):
            f = dict(super()._nodal_forces(z, pitch, om, loads))
            mw, beta = self.fields["mass_w"], self.precone
            if kind == "flip precone f_v":  # +2 Omega beta m w_dot instead of -
                f["f_v"] = f["f_v"] + 4 * om * beta * mw * z["wd"]
            elif kind == "flip precone f_w":  # -2 Omega beta m v_dot instead of +
                f["f_w"] = f["f_w"] - 4 * om * beta * mw * z["vd"]
            elif kind == "drop foreshortening":  # no 2 Omega m u_dot
                f["f_v"] = f["f_v"] - 2 * om * mw * z["ud"]
            elif kind == "drop Coriolis tension":  # no T_c
                tcw = 2.0 * om * z["vd_outboard"] * self.weight
                f["f_v1"] = f["f_v1"] - tcw * z["v1"]
                f["f_w1"] = f["f_w1"] - tcw * z["w1"]
            else:
                raise ValueError(kind)
            return f

    return Broken(**{fl.name: getattr(beam, fl.name) for fl in dataclasses.fields(beam)})


@pytest.fixture(scope="module")
def cantilever():
    return build_beam(CASES["cantilever"]["rotor"](), SETTINGS)


@pytest.mark.parametrize(
    "kind",
    ["flip precone f_v", "flip precone f_w", "drop foreshortening", "drop Coriolis tension"],
)
def test_broken_coriolis_terms_are_detected(cantilever, kind):
    """Every broken Coriolis variant is caught.

    Each variant breaks Hamilton's-principle consistency of the Coriolis pair: ``G``
    loses its skew symmetry and ``H`` drifts by percents per revolution (measured 0.29,
    0.11, 0.019, 0.059 in the order of the parameters).
    """
    beam = _broken(cantilever, kind)
    q_eq = _equilibrium(beam)  # the Coriolis terms vanish at rest: same equilibrium
    defects = gyroscopic_defects(beam, q_eq)
    assert defects["G"] > 1e-2, defects
    assert energy_drift(beam, q_eq, 256) > 1e3 * CASES["cantilever"]["tol"]
