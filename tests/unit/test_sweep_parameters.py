"""Sweep parameters that scale fields and change a radial region of the blade table.

Checked against the blade's own interpolation of the changed table (the loader's), not
against the table edit: inside ``a < r <= b`` the property is the factor times the
original one at the same radius, outside it is unchanged.
"""

from __future__ import annotations

import numpy as np
import pytest

from rotorlab.analyses.sweep import apply_parameters, parameter_specs
from rotorlab.definition import load_rotor, rotor_from_dict
from rotorlab.definition.sweep import Parameter, SweepDefinition
from rotorlab.errors import DefinitionError


def _interp(rotor_dict, field, r):
    b = rotor_dict["blade"]
    st = np.asarray(b["stations"])
    v = np.asarray(b[field])
    # np.interp takes the right value at a duplicated station; sample off the steps.
    return np.interp(r, st, v)


@pytest.mark.parametrize("region", [(0.85, 1.0), (0.5, 0.85), (0.1, 0.3)])
def test_region_scale_changes_the_property_only_inside(region):
    base = load_rotor("bo105-baseline").model_dump(mode="python", exclude_none=True)
    p = Parameter(path="blade.flap_stiffness", values=[0.4], scale=True, region=list(region))
    new, _ = apply_parameters(base, {}, {p.path: 0.4}, {p.path: p})
    r = np.linspace(0.051, 0.999, 400)
    r = r[np.min(np.abs(r[:, None] - np.array([0.2, *region])[None, :]), axis=1) > 1e-3]
    a, b = region
    inside = (r > a) & (r <= b)
    got = _interp(new, "flap_stiffness", r)
    ref = _interp(base, "flap_stiffness", r)
    np.testing.assert_allclose(got[inside], 0.4 * ref[inside], rtol=1e-12)
    np.testing.assert_allclose(got[~inside], ref[~inside], rtol=1e-12)
    # Every other distribution is the same function of r (steps inserted, not changed).
    for field in ("mass_per_length", "lag_stiffness", "twist_deg"):
        np.testing.assert_allclose(_interp(new, field, r), _interp(base, field, r), rtol=1e-12)
    rotor_from_dict(new, source="test")  # the changed table is a valid rotor file


def test_scale_multiplies_lists_and_scalars_and_labels_share_a_field():
    """``scale`` multiplies; ``@label`` puts a second factor on the same field."""
    base = load_rotor("bo105-smart").model_dump(mode="python", exclude_none=True)
    sw = SweepDefinition(
        name="t", rotor="bo105-smart", analyses=["morph"],
        parameters=[
            Parameter(path="blade.flap_stiffness", values=[1.2], scale=True),
            Parameter(path="blade.flap_stiffness@tip", values=[0.5], scale=True,
                      region=[0.85, 1.0]),
            Parameter(path="point_masses.M.mass", values=[2.0], scale=True),
        ],
    )  # fmt: skip
    params = {"blade.flap_stiffness": 1.2, "blade.flap_stiffness@tip": 0.5,
              "point_masses.M.mass": 2.0}  # fmt: skip
    new, _ = apply_parameters(base, {}, params, parameter_specs(sw))
    r = np.array([0.5, 0.95])
    np.testing.assert_allclose(
        _interp(new, "flap_stiffness", r), [1.2 * 7.1e3, 0.6 * 7.1e3], rtol=1e-12
    )
    mass = {m["name"]: m["mass"] for m in new["point_masses"]}
    assert mass["M"] == pytest.approx(0.8) and mass["m1"] == pytest.approx(0.39)


@pytest.mark.parametrize(
    ("extra", "needle"),
    [
        ({"analyses": ["seed_claims"]}, "reference_rotor"),
        (
            {
                "parameters": [
                    {"path": "point_masses.M.mass", "values": [1.0], "applies_to": "both"}
                ]
            },
            "reference_rotor",
        ),
        (
            {
                "parameters": [
                    {"path": "point_masses.M.mass", "values": [1.0], "region": [0.8, 0.9]}
                ]
            },
            "blade.<distribution>",
        ),
        (
            {"parameters": [{"path": "blade.chord", "values": [1.0], "region": [0.9, 0.8]}]},
            "a < b",
        ),
    ],
)
def test_bad_sweep_fields_are_named(tmp_path, extra, needle):
    """A seed-claims sweep needs its reference rotor; a region needs a blade distribution."""
    from rotorlab.definition.sweep import load_sweep

    body = {"name": "bad", "rotor": "bo105-smart",
            "parameters": [{"path": "point_masses.M.mass", "values": [1.0]}], **extra}  # fmt: skip
    lines = [f'name = "{body["name"]}"', f'rotor = "{body["rotor"]}"']
    if "analyses" in body:
        lines.append(f"analyses = {body['analyses']!r}".replace("'", '"'))
    for p in body["parameters"]:
        lines.append("[[parameters]]")
        for k, v in p.items():
            lines.append(f"{k} = {v!r}".replace("'", '"'))
    f = tmp_path / "bad.toml"
    f.write_text("\n".join(lines) + "\n")
    with pytest.raises(DefinitionError) as err:
        load_sweep(f)
    assert needle in str(err.value)
