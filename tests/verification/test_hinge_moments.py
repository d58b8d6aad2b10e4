"""Moment balance at the hinges of an articulated blade with root springs, in forward flight.

Source: the equilibrium of the blade outboard of its hinges (Johnson, *Helicopter
Theory*, 1980, chs. 5 and 9: the hinge moment of a spring-restrained blade is
``K beta``).  The only moment a hinge passes to the hub is its spring's, so the root
moments that the force summation builds from the aerodynamic and inertial load
densities must equal the spring moments, ``M_flap = -K_beta w'(0)`` and
``M_lag = K_zeta v'(0)`` (root moments of :meth:`RotorModel.root_loads`; the lag hinge's
axis is normal to the preconed blade), harmonic by harmonic.  Before the summation took
its inertial loads from the beam's own densities it missed the foreshortening Coriolis
force ``-2 Omega m u_dot`` in the lead direction, and this lag balance was off by 4-38 % of
the spring moment (the three cases below).
"""

import numpy as np
import pytest

from rotorlab.analyses.trim import TrimSettings, trim
from rotorlab.definition import loads_rotor
from rotorlab.definition.flight import FlightCondition, WindTunnelTrim
from rotorlab.solvers.fourier import harmonics
from rotorlab.structure.beam import StructureSettings

FLAP_SPRING = 4.0e4  # N m/rad
LAG_SPRING = 6.0e4  # N m/rad


def _articulated(precone_deg, cg_offset=0.005):
    from importlib.resources import files

    text = (files("rotorlab.data") / "rotors" / "bo105-baseline.toml").read_text()
    text = text.replace(
        'kind = "cantilever"     # hingeless: the blade is clamped to the hub at 0.05R',
        f'kind = "hinge"\nflap_spring = {FLAP_SPRING}\nlag_spring = {LAG_SPRING}',
    )
    text = text.replace("precone_deg = 2.5", f"precone_deg = {precone_deg}")
    text = text.replace(
        "[0.0,     0.0,     0.005,   0.005]", f"[0.0, 0.0, {cg_offset}, {cg_offset}]"
    )
    assert 'kind = "hinge"' in text
    return loads_rotor(text)


def _trimmed(rotor, mu, tilt):
    """Trim ``rotor`` to 20 kN, zero hub moments; return it and its samples on the grid.

    ``(trim, psi, q, qd, qdd)``: the harmonic-balance grid and the modal states there.
    """
    tr = trim(
        rotor,
        FlightCondition(advance_ratio=mu, shaft_tilt_deg=tilt),
        WindTunnelTrim(thrust=20000.0, roll_moment=0.0, pitch_moment=0.0),
        structure=StructureSettings(n_flap=4, n_lag=4, n_torsion=3),
        settings=TrimSettings(harmonics=6),
    )
    return (tr, tr.hb.basis.psi, *tr.hb.samples(tr.model.omega))


def _assert_harmonics_agree(summed, hinge, h):
    """Check the summed moment equals the hinge's, harmonic by harmonic (1 % of its size)."""
    hs, hk = harmonics(summed, h), harmonics(hinge, h)
    scale = np.abs(hk).max()
    assert scale > 50.0  # N m
    assert np.abs(hs - hk).max() < 0.01 * scale, (hs[:5], hk[:5])


@pytest.mark.parametrize(
    ("precone_deg", "cg_offset", "mu", "tilt"),
    [(0.0, 0.005, 0.25, 4.0), (2.5, 0.005, 0.25, 4.0), (5.0, 0.02, 0.35, 6.0)],
)
def test_summed_hinge_moments_equal_the_spring_moments(precone_deg, cg_offset, mu, tilt):
    rotor = _articulated(precone_deg, cg_offset)
    assert rotor.blade.cg_offset[-1] == cg_offset
    tr, psi, q, qd, qdd = _trimmed(rotor, mu, tilt)
    model = tr.model
    root = model.root_loads(q, qd, qdd, psi, tr.operating_point())
    b = model.beam.basis
    sl = model.beam.slices
    slope_lag = q[:, sl["lag"]] @ b["v1_root"]
    slope_flap = q[:, sl["flap"]] @ b["w1_root"]
    beta = model.beam.precone
    m_flap = root[:, 4]
    m_lag = np.cos(beta) * root[:, 5] - np.sin(beta) * root[:, 3]
    h = tr.settings.harmonics
    for summed, spring in ((m_flap, -FLAP_SPRING * slope_flap), (m_lag, LAG_SPRING * slope_lag)):
        _assert_harmonics_agree(summed, spring, h)  # the springs carry real moments here


LAG_DAMPER = 3.0e3  # N m s/rad


def test_separate_hinges_with_a_lag_damper_pass_spring_and_damper_moments():
    # Flap hinge at 0.05R, lag hinge at 0.09R, a viscous lag damper: the flap moment of
    # the whole blade about the flap hinge is -K_beta beta, and the lag moment about the
    # lag hinge of the blade outboard of it (the part the lag hinge carries) is
    # K_zeta zeta + C_zeta zeta_dot, zeta = v'(e_l) (same source: the moment balance of
    # the blade outboard of each hinge).
    text = (
        'extends = "bo105-baseline"\nname = "hinges"\n[rotor]\nprecone_deg = 2.5\n'
        f'root = {{ kind = "hinge", offset = 0.05, lag_offset = 0.09, flap_spring = {FLAP_SPRING},'
        f" lag_spring = {LAG_SPRING}, lag_damper = {LAG_DAMPER} }}\n"
    )
    rotor = loads_rotor(text)
    tr, psi, q, qd, qdd = _trimmed(rotor, 0.25, 4.0)
    model = tr.model
    op = tr.operating_point()
    b, sl = model.beam.basis, model.beam.slices
    e_flap, e_lag = rotor.root_offset_m, rotor.lag_hinge_offset_m
    assert e_lag - e_flap == pytest.approx(0.04 * rotor.rotor.radius)
    slope_lag = q[:, sl["lag"]] @ b["v1_root"]
    rate_lag = qd[:, sl["lag"]] @ b["v1_root"]
    slope_flap = q[:, sl["flap"]] @ b["w1_root"]
    m_flap = model.root_loads(q, qd, qdd, psi, op)[:, 4]
    # Lag moment about the lag hinge: nodal moments about the flap hinge (rotating shaft
    # axes) turned to the preconed normal, less the lead force times the hinge spacing.
    dens = model._load_density(model.beam._kinematics(q, qd, qdd), psi, op)
    outboard = model.beam.r > e_lag
    beta = model.beam.precone
    m_lag_nodes = np.cos(beta) * dens[..., 5] - np.sin(beta) * dens[..., 3]
    m_lag = (m_lag_nodes - (e_lag - e_flap) * dens[..., 1])[:, outboard].sum(axis=-1)
    h = tr.settings.harmonics
    damper = LAG_DAMPER * rate_lag
    cases = (
        (m_flap, -FLAP_SPRING * slope_flap),
        (m_lag, LAG_SPRING * slope_lag + damper),
    )
    for summed, hinge in cases:
        _assert_harmonics_agree(summed, hinge, h)
    # The damper carries a real share of the lag moment (so dropping it would show).
    assert np.abs(harmonics(damper, h)).max() > 0.1 * np.abs(harmonics(m_lag, h)).max()
