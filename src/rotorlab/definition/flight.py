"""Flight conditions and trim targets (validated; SI, degrees only in ``*_deg`` names)."""

from __future__ import annotations

import math
from typing import Annotated, Literal

from pydantic import Field

from .base import DefinitionModel, Finite, NonNegative, NotTiny, Positive


class FlightCondition(DefinitionModel):
    """Where the rotor flies.

    Attributes
    ----------
    advance_ratio : float
        ``mu = V cos(alpha_s) / (Omega R)``, in [0, 0.6].
    shaft_tilt_deg : float
        Forward tilt of the shaft ``alpha_s`` (deg), positive nose-down (the rotor
        disk tilted forward, as in propulsive forward flight), in [-30, 30].  For a
        propulsive trim it is the initial guess; the trim solves for it.
    """

    advance_ratio: Annotated[float, Field(ge=0, le=0.6, allow_inf_nan=False), NotTiny]
    shaft_tilt_deg: Annotated[float, Field(ge=-30, le=30, allow_inf_nan=False), NotTiny] = 0.0

    @property
    def shaft_tilt(self) -> float:
        """``alpha_s`` in rad."""
        return math.radians(self.shaft_tilt_deg)


class WindTunnelTrim(DefinitionModel):
    """Trim to a thrust and hub moments at a fixed shaft tilt (the seed's trim).

    Attributes
    ----------
    thrust : float
        ``T`` along the shaft, N, > 0.
    roll_moment, pitch_moment : float
        Hub moments ``M_x`` (about x aft) and ``M_y`` (about y to starboard), N m.
    """

    kind: Literal["wind-tunnel"] = "wind-tunnel"
    thrust: Positive
    roll_moment: Finite = 0.0
    pitch_moment: Finite = 0.0


class PropulsiveTrim(DefinitionModel):
    """Free-flight trim: the rotor lifts the weight and overcomes the parasite drag.

    Unknowns: collective, cyclics and the shaft tilt; equations: rotor force along the
    vertical = ``weight``, forward force = ``1/2 rho V^2 f``, hub moments zero.

    Attributes
    ----------
    weight : float
        Aircraft weight, N, > 0.
    flat_plate_area : float
        Equivalent parasite flat-plate area ``f``, m^2, >= 0.
    """

    kind: Literal["propulsive"] = "propulsive"
    weight: Positive
    flat_plate_area: NonNegative = 0.0


TrimTarget = Annotated[WindTunnelTrim | PropulsiveTrim, Field(discriminator="kind")]
