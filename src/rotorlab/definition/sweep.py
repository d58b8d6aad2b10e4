"""Sweep definitions: design parameters, their ranges, the analyses and the limits (TOML).

Analyses: ``morph`` (hover Delta theta), ``hover_stability`` (the least-damped mode of the
actuated blade trimmed in hover), ``trim`` (controls; ``hub_loads``, the 4/rev hub
forces, come with it), ``stability`` (the least-damped mode) and ``seed_claims`` (the
seed's forward-flight claims, ``rotorlab.analyses.claims``: ``rotor`` against
``reference_rotor`` at each of ``flights``, linear inflow, Floquet); ``metrics`` keeps a
subset of what they give (default: everything).

A parameter is any rotor-file field by its path (``point_masses.M.mass``: named lists
are indexed by ``name``; ``mrf_zones.mrf.stiffness_factor``, ``blade.chord``...) or a
flight field (``flight.advance_ratio``, ``flight.shaft_tilt_deg``).  A point mass whose
``mass`` is set to 0 is removed (no mass).  Values come as a list (``values``) or as a
``range = [low, high]`` sampled with ``levels`` points (grid) or by the Latin hypercube.
``also`` sets further paths to the same value; ``tied`` gives each further path its own
value at the same position of ``values`` (an advance ratio with its shaft tilt).

``scale = true`` multiplies the field by the value instead of setting it (a blade property
distribution times a factor); ``region = [a, b]`` (the rotor file's radial basis) limits
a ``blade.*`` distribution change to ``a < r <= b``, with steps at ``a`` and ``b`` (the
tip region's flap stiffness).  ``applies_to = "both"`` changes ``reference_rotor`` too
(a blade property that both rotors of a ``seed_claims`` comparison share).  Two
parameters on one field take a ``@label`` suffix on one path (``blade.flap_stiffness@tip``:
the tip region's factor on top of the whole blade's).
"""

from __future__ import annotations

from pathlib import Path
from typing import Annotated, Literal

from pydantic import Field, model_validator

from ..errors import DefinitionError, Problem
from .base import DefinitionModel, Finite, Name, Positive
from .flight import FlightCondition, WindTunnelTrim, hhc_harmonic_problems

#: What a case can report (``metrics`` keeps a subset; default all its analyses give).
METRIC = Literal[
    "delta_theta_deg", "theta0_deg", "theta1c_deg", "theta1s_deg", "vertical_4rev_N",
    "in_plane_4rev_N", "least_damping_per_s", "least_damped_mode",
    "hover_least_damping_per_s", "hover_least_damped_mode", "claims_agreeing",
    "claims_measured", "claims_misfit", "claims",
]  # fmt: skip

Path_ = Annotated[str, Field(min_length=3, pattern=r"^[A-Za-z0-9_.+-]+(@[A-Za-z0-9_-]+)?$")]


class Parameter(DefinitionModel):
    """One swept field.

    Attributes
    ----------
    path : str
        Rotor-file path (``point_masses.M.mass``) or ``flight.<field>``.
    values : list of float, optional
        The values (grid) or the discrete choices.
    range : [low, high], optional
        Continuous range (Latin hypercube, or ``levels`` points for a grid).
    levels : int
        Grid points over ``range``.
    also : list of str
        Further paths set to the same value (``m1`` and ``m2`` swept together).
    tied : {path: list of float}
        Further paths set to their own value at the same position of ``values`` (each
        list as long as ``values``): the shaft tilt that goes with each advance ratio,
        ``tied = {"flight.shaft_tilt_deg" = [2.0, 4.0]}``.
    scale : bool
        Multiply the field (and the ``also`` fields) by the value instead of setting it.
    region : [a, b], optional
        Only for ``blade.<distribution>``: change it for ``a < r <= b`` only (radial
        basis of the rotor file), the table given steps at ``a`` and ``b``.
    applies_to : {"rotor", "both"}
        ``"both"``: the ``reference_rotor`` gets the change too.
    """

    path: Path_
    also: list[Path_] = Field(default_factory=list)
    values: Annotated[list[Finite], Field(min_length=1)] | None = None
    range: Annotated[list[Finite], Field(min_length=2, max_length=2)] | None = None
    levels: Annotated[int, Field(ge=2, le=100)] = 3
    tied: dict[Path_, list[Finite]] = Field(default_factory=dict)
    scale: bool = False
    region: Annotated[list[Finite], Field(min_length=2, max_length=2)] | None = None
    applies_to: Literal["rotor", "both"] = "rotor"

    @model_validator(mode="after")
    def _one_source(self):
        if (self.values is None) == (self.range is None):
            raise ValueError(f"parameter {self.path}: give exactly one of values or range")
        if self.tied and self.values is None:
            raise ValueError(f"parameter {self.path}: tied needs values (not a range)")
        for q, vals in self.tied.items():
            if len(vals) != len(self.values):
                raise ValueError(
                    f"parameter {self.path}: tied {q} has {len(vals)} values, must have "
                    f"{len(self.values)} (one per value)"
                )
        if self.values is not None and len(set(self.values)) != len(self.values):
            raise ValueError(f"parameter {self.path}: values must be distinct")
        if self.range is not None and not self.range[0] < self.range[1]:
            raise ValueError(f"parameter {self.path}: range must be [low, high] with low < high")
        if self.region is not None:
            if not self.region[0] < self.region[1]:
                raise ValueError(f"parameter {self.path}: region must be [a, b] with a < b")
            bad = [q for q in [self.path, *self.also] if not q.startswith("blade.")]
            if bad:
                raise ValueError(f"parameter {self.path}: region applies to blade.<distribution> "
                                 f"paths only, not {bad}")  # fmt: skip
        if self.applies_to == "both" and self.path.startswith("flight."):
            raise ValueError(f"parameter {self.path}: applies_to = 'both' is for rotor fields "
                             "(a flight is common to both rotors anyway)")  # fmt: skip
        return self


class Limits(DefinitionModel):
    """What a feasible design must meet.

    Attributes
    ----------
    max_least_damping_per_s : float
        The least-damped mode's real part must be at most this (1/s; e.g. -0.05: a
        margin of 0.05 1/s from the stability boundary).
    max_delta_theta_deg : float
        Morphing target: ``Delta theta`` at most this (deg; negative is anhedral; the
        seed's requirement is -5).
    max_vertical_4rev_N : float
        Bound on the 4/rev out-of-plane hub force (N).
    """

    max_least_damping_per_s: Finite = -0.05
    max_delta_theta_deg: Finite = -1.0
    max_vertical_4rev_N: Positive = 500.0


class SweepDefinition(DefinitionModel):
    """A design sweep (module docstring)."""

    name: Name
    description: str = ""
    rotor: Annotated[str, Field(min_length=1)]
    design: Literal["grid", "latin-hypercube"] = "grid"
    samples: Annotated[int, Field(ge=1, le=100000)] = 16
    seed: int = 0
    parameters: Annotated[list[Parameter], Field(min_length=1)]
    analyses: Annotated[
        list[Literal["morph", "hover_stability", "trim", "hub_loads", "stability",
                     "seed_claims"]],
        Field(min_length=1),
    ] = Field(default_factory=lambda: ["morph", "trim", "stability"])  # fmt: skip
    metrics: list[METRIC] | None = None
    reference_rotor: str | None = None
    flight: FlightCondition = FlightCondition(advance_ratio=0.15, shaft_tilt_deg=2.0)
    flights: list[FlightCondition] = Field(
        default_factory=lambda: [FlightCondition(advance_ratio=0.15, shaft_tilt_deg=2.0),
                                 FlightCondition(advance_ratio=0.25, shaft_tilt_deg=4.0)]
    )  # fmt: skip
    target: WindTunnelTrim = WindTunnelTrim(thrust=25000.0, roll_moment=10.0, pitch_moment=10.0)
    hover_thrust: Positive = 25000.0
    harmonics: Annotated[int, Field(ge=1, le=24)] = 8
    max_frequency_per_rev: Positive = 6.0
    limits: Limits = Limits()

    @model_validator(mode="after")
    def _checks(self):
        paths = [q for p in self.parameters for q in [p.path, *p.also, *p.tied]]
        if len(set(paths)) != len(paths):
            raise ValueError(f"a parameter path is listed twice: {paths}")
        fields: dict = {}
        for p in self.parameters:
            for q in [p.path, *p.also]:
                fields.setdefault(q.split("@")[0], []).append(p)
        for field, ps in fields.items():
            # "@label" parameters on one field compose only as factors (a scale, or a
            # scaled region); two values set on one field would contradict each other.
            if len(ps) > 1 and not all(q.scale for q in ps):
                raise ValueError(f"parameters {[q.path for q in ps]} set one field, {field}: "
                                 "only scale = true parameters may share a field")  # fmt: skip
        if {"stability", "hub_loads"} & set(self.analyses) and "trim" not in self.analyses:
            raise ValueError("analyses: stability and hub_loads need trim (both use the "
                             "trimmed state)")  # fmt: skip
        if "seed_claims" in self.analyses and self.reference_rotor is None:
            raise ValueError("analyses: seed_claims needs reference_rotor (the rotor without "
                             "the device, the seed's 'without masses')")  # fmt: skip
        if any(p.applies_to == "both" for p in self.parameters) and self.reference_rotor is None:
            raise ValueError("a parameter has applies_to = 'both' but there is no "
                             "reference_rotor")  # fmt: skip
        if self.design == "grid" and any(
            p.values is None and p.levels < 2 for p in self.parameters
        ):
            raise ValueError("grid: every range needs levels >= 2")
        return self


def load_sweep(path: str | Path, allow_outside: bool = False) -> tuple[SweepDefinition, Path]:
    """Load a sweep file, or a bundled sweep by name; returns it and its folder.

    ``rotor`` and ``reference_rotor`` are bundled names or files in the sweep's folder or
    below it (``allow_outside=True`` lifts that).

    Raises
    ------
    DefinitionError
        Every problem found (field, value, what is allowed).
    """
    from .loader import read_definition, resolve_rotor_path

    sweep, p = read_definition(path, SweepDefinition, "sweep", "sweeps")
    problems = []
    for field in ("rotor", "reference_rotor"):
        entry = getattr(sweep, field)
        if entry is not None:
            try:
                resolve_rotor_path(entry, p.parent, allow_outside, field, str(p))
            except DefinitionError as exc:
                problems += exc.problems
    if problems:
        raise DefinitionError(problems)
    from .loader import load_rotor

    # loaded once for the checks below (each raises DefinitionError naming its problem)
    rotors = {field: load_rotor(getattr(sweep, field), relative_to=p.parent)
              for field in ("rotor", "reference_rotor") if getattr(sweep, field)}  # fmt: skip
    problems = _parameter_problems(sweep, rotors, str(p)) or _harmonics_problems(
        sweep, rotors, str(p)
    )
    flights = [("flight", sweep.flight)] + [(f"flights[{i}]", f) for i, f in enumerate(sweep.flights)]
    for where, flight in flights:
        problems += hhc_harmonic_problems(flight, sweep.harmonics, where, "harmonics", str(p))
    if problems:
        raise DefinitionError(problems)
    return sweep, p.parent


def _parameter_problems(sweep: SweepDefinition, loaded: dict, source: str) -> list[Problem]:
    """Apply each parameter's first value to the rotors: a path that names nothing fails now.

    Without this a path to a missing field failed in every case, each stored as failed,
    and the command still ended with exit 0.  A ``region`` must lie on the blade.
    """
    from .parameters import apply_parameters, expand_tied, parameter_specs

    specs = parameter_specs(sweep)
    rotors = {k: r.model_dump(mode="python", exclude_none=True) for k, r in loaded.items()}
    problems = []
    for i, par in enumerate(sweep.parameters):
        first = par.values[0] if par.values is not None else par.range[0]
        params = expand_tied(sweep, {par.path: float(first)})
        targets = ["rotor"] + (["reference_rotor"] if par.applies_to == "both" else [])
        for field in targets:
            rotor = rotors[field]
            if par.region is not None:
                st = rotor.get("blade", {}).get("stations", [])
                if st and not (st[0] <= par.region[0] < par.region[1] <= st[-1]):
                    problems.append(Problem(f"parameters[{i}].region", par.region,
                                            f"must lie on the blade of {field} "
                                            f"{getattr(sweep, field)}: within its stations "
                                            f"[{st[0]:g}, {st[-1]:g}]", source))  # fmt: skip
                    continue
            try:
                apply_parameters(rotor, sweep.flight.model_dump(), params, specs)
            except ValueError as exc:
                problems.append(Problem(f"parameters[{i}].path", par.path,
                                        f"{exc} (in {field} {getattr(sweep, field)})",
                                        source))  # fmt: skip
    return problems


def _harmonics_problems(sweep: SweepDefinition, loaded: dict, source: str) -> list[Problem]:
    """Check ``harmonics`` against every blade count a case with hub loads can have.

    Hub loads are needed by ``seed_claims`` and by ``trim`` unless ``metrics`` leaves out
    both 4/rev loads (a controls-only sweep may use fewer harmonics).
    """
    from .study import harmonics_problems

    loads = {"vertical_4rev_N", "in_plane_4rev_N"}
    needs = "seed_claims" in sweep.analyses or (
        "trim" in sweep.analyses and (sweep.metrics is None or loads & set(sweep.metrics))
    )
    if not needs:
        return []
    rotors: list = [(getattr(sweep, k), r.rotor.number_of_blades) for k, r in loaded.items()]
    for par in sweep.parameters:
        if "rotor.number_of_blades" in [par.path.split("@")[0], *par.also]:
            counts = par.values if par.values is not None else par.range
            # The largest swept blade count needs the most harmonics.
            rotors.append((f"{sweep.rotor} ({par.path} = {max(counts):g})", int(max(counts))))
    return harmonics_problems(sweep.harmonics, rotors, "harmonics", source)
