"""What the user describes: rotors, blades, masses, smart devices, airfoils.

Validated on load (pydantic), SI inside, no numerics.  Format reference:
``docs/definition-format.md``.
"""

from .airfoil import AnalyticAirfoil, C81Airfoil
from .blade import BladeTable
from .devices import SMA_FORCE_PER_RIBBON_N, MRFZone, PointMass, SMAActuator
from .loader import (
    bundled_rotor_names,
    dumps_rotor,
    load_rotor,
    loads_rotor,
    merge_definitions,
    rotor_from_dict,
    save_rotor,
)
from .rotor import (
    Atmosphere,
    CantileverRoot,
    ElastomericDamper,
    HingeRoot,
    RotorDefinition,
    RotorSection,
)

__all__ = [
    "SMA_FORCE_PER_RIBBON_N",
    "AnalyticAirfoil",
    "Atmosphere",
    "BladeTable",
    "C81Airfoil",
    "CantileverRoot",
    "ElastomericDamper",
    "HingeRoot",
    "MRFZone",
    "PointMass",
    "RotorDefinition",
    "RotorSection",
    "SMAActuator",
    "bundled_rotor_names",
    "dumps_rotor",
    "load_rotor",
    "loads_rotor",
    "merge_definitions",
    "rotor_from_dict",
    "save_rotor",
]
