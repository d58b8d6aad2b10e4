"""Airfoil section models as they appear in a rotor file.

The numerics that evaluate them live in the aerodynamics layer; this module only
declares and validates what the user wrote.
"""

from __future__ import annotations

import math
from typing import Annotated, Literal

from pydantic import Field

from .base import DefinitionModel, Finite, NonNegative, NotTiny, Positive


class AnalyticAirfoil(DefinitionModel):
    """Linear-lift airfoil with a quadratic drag polar.

    ``c_l = lift_slope (alpha - alpha_0)`` below stall,
    ``c_d = cd0 + d1 alpha + d2 alpha^2``, ``c_m = cm0`` about the quarter chord.

    Attributes
    ----------
    lift_slope : float
        ``a``, 1/rad, in (0, 2 pi * 1.2].
    zero_lift_angle_deg : float
        ``alpha_0``, deg, in [-10, 10].
    cd0, d1, d2 : float
        Drag polar coefficients: ``cd0`` (-), ``d1`` (1/rad), ``d2`` (1/rad^2).
    cm0 : float
        Pitching-moment coefficient about the quarter chord, nose-up positive (-).
    stall_angle_deg : float
        Angle of attack (deg) beyond which the lift is capped, in (0, 30].
    """

    kind: Literal["analytic"] = "analytic"
    lift_slope: Annotated[float, Field(gt=0, le=2 * math.pi * 1.2, allow_inf_nan=False), NotTiny]
    zero_lift_angle_deg: Annotated[float, Field(ge=-10, le=10, allow_inf_nan=False), NotTiny] = 0.0
    cd0: NonNegative
    d1: Finite = 0.0
    d2: NonNegative = 0.0
    cm0: Annotated[float, Field(ge=-0.5, le=0.5, allow_inf_nan=False), NotTiny] = 0.0
    stall_angle_deg: Annotated[float, Field(gt=0, le=30, allow_inf_nan=False), NotTiny] = 15.0


class C81Airfoil(DefinitionModel):
    """Airfoil given by a C81 table file (lift, drag, moment vs angle of attack and Mach).

    Attributes
    ----------
    path : str
        File path, relative to the rotor file that names it, in its folder or below it
        (docs/reliability.md; ``allow_outside=True`` in the loader lifts the rule).
    fallback_lift_slope : float
        1/rad, used by closed-form estimates (Lock number, initial trim guess).
    """

    kind: Literal["c81"]
    path: Annotated[str, Field(min_length=1)]
    fallback_lift_slope: Positive = 2 * math.pi


Airfoil = Annotated[AnalyticAirfoil | C81Airfoil, Field(discriminator="kind")]
