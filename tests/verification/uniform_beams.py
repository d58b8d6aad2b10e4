"""Uniform rotating beams used by the verification tests (built as rotor definitions)."""

from rotorlab.definition import loads_rotor

# Bir (2009, AIAA 2009-1035) test blade: L = 31.623 m, m = 100 kg/m, EI_flap = 1e8 N m^2,
# so that sqrt(m L^4 / EI) = 1.0000 s and rad/s equal the nondimensional values.
LENGTH = 31.623
MASS = 100.0
EI_FLAP = 1.0e8


def uniform_beam(
    omega,
    *,
    length=LENGTH,
    mass=MASS,
    ei_flap=EI_FLAP,
    ei_lag=1.0e9,
    gj=1.0e5,
    km1=0.0,
    km2=0.1,
    torsional_inertia=None,
    ka=0.0,
    tip_mass=0.0,
    hub=0.0,
    root="cantilever",
    precone_deg=0.0,
    cg=0.0,
    twist_deg=0.0,
    chord=1.0,
    blades=3,
    root_options=None,
    extra="",
):
    """Build a uniform blade of ``length`` (m) from a hub of radius ``hub`` (m).

    ``mass`` per length (kg/m); the torsional inertia from the gyration radii ``km1``,
    ``km2`` (m), or ``torsional_inertia`` (kg m) in their place.  ``root_options``: further
    keys of the root table (hinge springs, dampers, ...); ``extra``: further TOML tables
    (``[[sma_actuators]]``).
    """
    radius = hub + length
    options = "".join(f", {k} = {v}" for k, v in (root_options or {}).items())
    masses = ""
    if tip_mass:
        masses = f'[[point_masses]]\nname = "tip"\nposition = {radius}\nmass = {tip_mass}\n'
    if torsional_inertia is None:
        inertia = (f"mass_radius_gyration_flap = [{km1}, {km1}]\n"
                   f"mass_radius_gyration_lag = [{km2}, {km2}]")  # fmt: skip
    else:
        inertia = f"torsional_inertia = [{torsional_inertia}, {torsional_inertia}]"
    text = f"""
name = "uniform"
radial_basis = "m"
[rotor]
number_of_blades = {blades}
radius = {radius}
rotor_speed = {omega}
precone_deg = {precone_deg}
root = {{ kind = "{root}", offset = {hub}{options} }}
[atmosphere]
speed_of_sound = 400.0
[blade]
stations = [{hub}, {radius}]
mass_per_length = [{mass}, {mass}]
flap_stiffness = [{ei_flap}, {ei_flap}]
lag_stiffness = [{ei_lag}, {ei_lag}]
torsional_stiffness = [{gj}, {gj}]
{inertia}
area_radius_gyration = [{ka}, {ka}]
cg_offset = [{cg}, {cg}]
twist_deg = [{twist_deg}, 0.0]
chord = [{chord}, {chord}]
airfoil = "flat"
[airfoils.flat]
kind = "analytic"
lift_slope = 6.0
cd0 = 0.01
{masses}
{extra}
"""
    return loads_rotor(text, source="uniform-beam")


def hb_and_shooting(model, op, harmonics=12, steps=256):
    """Solve the blade's periodic response by harmonic balance and by RK4 shooting.

    Returns ``(q_hb, q_shooting, hb)``: both sampled at the shooting's time nodes over one
    revolution, and the harmonic-balance result: two
    independent methods on the one residual (``RotorModel.acceleration`` is the residual
    solved for the accelerations), for the tests that hold one against the other.
    """
    import numpy as np

    from tests.reference.shooting import blade_periodic_shooting

    hb = model.periodic_response(op, harmonics=harmonics, tol=1e-9)
    q_scale = np.abs(hb.coefficients).max(axis=0) + 1e-4
    sh = blade_periodic_shooting(model, op, steps, q_scale, tol=1e-11)
    q_hb, _, _ = hb.samples(model.omega, model.omega * sh.times)
    return q_hb, sh.q, hb


def rigid_hinged_blade(radius, omega, mass, chord, lift_slope, *, root, cd0=0.0,
                       precone_deg=0.0, air_density=None, name="rigid-hinged",
                       stiffness=(1e6, 1e7, 1e6), rotor_extra="", blade_extra=""):  # fmt: skip
    """Build a uniform blade stiff enough to move as a rigid body on a hinged root.

    ``root`` is the root table's inline keys after ``kind = "hinge"`` (offset, springs);
    the linear airfoil ``lift_slope`` (1/rad) with ``cd0`` has no stall below 30 deg.
    ``stiffness``: the flap, lag and torsional stiffnesses (N m^2); ``rotor_extra`` and
    ``blade_extra``: further lines of the rotor and blade tables (``root_cutout = ...``,
    ``twist_deg = [...]``).
    """
    atmosphere = "" if air_density is None else f"[atmosphere]\nair_density = {air_density}\n"
    flap, lag, torsion = stiffness
    return loads_rotor(f"""
name = "{name}"
radial_basis = "m"
[rotor]
number_of_blades = 4
radius = {radius}
rotor_speed = {omega}
precone_deg = {precone_deg}
root = {{ kind = "hinge", {root} }}
{rotor_extra}
{atmosphere}[blade]
stations = [0.0, {radius}]
mass_per_length = [{mass}, {mass}]
flap_stiffness = [{flap}, {flap}]
lag_stiffness = [{lag}, {lag}]
torsional_stiffness = [{torsion}, {torsion}]
torsional_inertia = [0.01, 0.01]
{blade_extra}
chord = [{chord}, {chord}]
airfoil = "linear"
[airfoils.linear]
kind = "analytic"
lift_slope = {lift_slope}
cd0 = {cd0}
stall_angle_deg = 30.0
""")


def classic_model(rotor, inflow, structure=None, pitch_rate_downwash=False):
    """Return the model of ``rotor`` with the closed forms' blade-element aerodynamics.

    Quasi-steady circulatory lift only (no apparent mass; no pitch-rate downwash unless
    asked), no tip loss, incompressible (Johnson, *Helicopter Theory*, 1980, chs. 5 and
    9); ``structure`` default: no elastic modes (the rigid blade's hinge motions alone).
    """
    from rotorlab.aero.greenberg import QuasiSteadyGreenberg
    from rotorlab.model import AeroSettings, RotorModel
    from rotorlab.structure.beam import StructureSettings

    return RotorModel(
        rotor,
        structure=structure or StructureSettings(n_flap=0, n_lag=0, n_torsion=0),
        aero=AeroSettings(
            section=QuasiSteadyGreenberg(
                noncirculatory=False, pitch_rate_downwash=pitch_rate_downwash
            ),
            tip_loss=None,
            compressibility=None,
        ),
        inflow=inflow,
    )


def zero_state(model, mu=0.0, lambda_i=0.0):
    """Return the undeflected periodic state at zero pitch (one harmonic, eight azimuths)."""
    import numpy as np

    from rotorlab.analyses.stability import PeriodicState
    from rotorlab.operating_point import OperatingPoint
    from rotorlab.solvers.fourier import FourierBasis
    from rotorlab.solvers.harmonic_balance import HarmonicBalanceResult

    basis = FourierBasis(1, 8)
    zero = np.zeros((basis.n_coefficients, model.n_states))  # lag states too, at rest
    hb = HarmonicBalanceResult(
        zero, np.zeros(0), basis, success=True, message="zero state", nit=0, nfev=0, njev=0,
        residual_norm=0.0,
    )  # fmt: skip
    op = OperatingPoint(lambda_i=lambda_i, advance_ratio=mu)
    return PeriodicState(model, op, hb, mu)
