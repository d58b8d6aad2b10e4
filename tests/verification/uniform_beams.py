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
    ei_flap=EI_FLAP,
    ei_lag=1.0e9,
    gj=1.0e5,
    km1=0.0,
    km2=0.1,
    ka=0.0,
    tip_mass=0.0,
    hub=0.0,
    root="cantilever",
    precone_deg=0.0,
    cg=0.0,
    twist_deg=0.0,
    root_options=None,
):
    """Build a uniform blade of length LENGTH from a hub of radius ``hub`` (m).

    ``root_options``: further keys of the root table (hinge springs, dampers, ...).
    """
    radius = hub + LENGTH
    extra = "".join(f", {k} = {v}" for k, v in (root_options or {}).items())
    masses = ""
    if tip_mass:
        masses = f'[[point_masses]]\nname = "tip"\nposition = {radius}\nmass = {tip_mass}\n'
    text = f"""
name = "uniform"
radial_basis = "m"
[rotor]
number_of_blades = 3
radius = {radius}
rotor_speed = {omega}
precone_deg = {precone_deg}
root = {{ kind = "{root}", offset = {hub}{extra} }}
[atmosphere]
speed_of_sound = 400.0
[blade]
stations = [{hub}, {radius}]
mass_per_length = [{MASS}, {MASS}]
flap_stiffness = [{ei_flap}, {ei_flap}]
lag_stiffness = [{ei_lag}, {ei_lag}]
torsional_stiffness = [{gj}, {gj}]
mass_radius_gyration_flap = [{km1}, {km1}]
mass_radius_gyration_lag = [{km2}, {km2}]
area_radius_gyration = [{ka}, {ka}]
cg_offset = [{cg}, {cg}]
twist_deg = [{twist_deg}, 0.0]
chord = [1.0, 1.0]
airfoil = "flat"
[airfoils.flat]
kind = "analytic"
lift_slope = 6.0
cd0 = 0.01
{masses}
"""
    return loads_rotor(text, source="uniform-beam")
