"""Result objects print what they hold, briefly (issue: TrimResult's repr dumped arrays)."""

import numpy as np

from rotorlab.analyses.modes import fan_diagram, rotating_modes
from rotorlab.analyses.stability import stability
from rotorlab.analyses.trim import TrimSettings, flight_condition, trim
from rotorlab.definition import load_rotor
from rotorlab.definition.flight import WindTunnelTrim
from rotorlab.reprs import brief_repr

SMALL = {"n_flap": 3, "n_lag": 3, "n_torsion": 2}


def test_result_reprs_are_short_and_say_what_they_are():
    from rotorlab.structure.beam import StructureSettings

    rotor = load_rotor("bo105-baseline")
    tr = trim(rotor, flight_condition(0.15, 2.0),
              WindTunnelTrim(thrust=25000.0, roll_moment=10.0, pitch_moment=10.0),
              structure=StructureSettings(**SMALL), settings=TrimSettings(harmonics=5))  # fmt: skip
    results = {
        "TrimResult": tr,
        "HarmonicBalanceResult": tr.hb,
        "StabilityResult": stability(tr, "floquet"),
        "ModesResult": rotating_modes(rotor, settings=StructureSettings(**SMALL)),
        "FanResult": fan_diagram(rotor, np.linspace(0.0, 1.0, 3), settings=StructureSettings(**SMALL)),
    }
    for name, res in results.items():
        text = repr(res)
        assert text.startswith(name + "(") and len(text) < 1200, (name, len(text), text[:300])
    assert "<RotorModel 'bo105-baseline'>" in repr(tr)
    assert "controls={'theta0': " in repr(tr)


def test_brief_values():
    from dataclasses import dataclass, field

    @dataclass
    class R:
        a: float = 1.23456789
        b: np.ndarray = field(default_factory=lambda: np.zeros((10, 3)))
        c: np.ndarray = field(default_factory=lambda: np.array([1.0, 2.0]))
        d: dict = field(default_factory=lambda: {"x": 1.0, "y": {"z": 2}})
        e: list = field(default_factory=lambda: list(range(20)))
        hidden: int = field(default=0, repr=False)

    assert brief_repr(R()) == ("R(a=1.23457, b=<array (10, 3)>, c=[1., 2.], "
                               "d={'x': 1, 'y': <dict of 1>}, e=<list of 20>)")  # fmt: skip
