"""Models from Python: files and dicts, fields by path, located errors, the catalogue."""

from __future__ import annotations

import json

import numpy as np
import pytest

import gear_dynamics as gd
from conftest import REPO

SPIN = {
    "bodies": [
        {
            "name": "shaft",
            "mass": 0.0,
            "inertia": 2.0,
            "parent": "housing",
            "joint": {"joint": "revolute", "offset": [0.0, 0.0]},
        }
    ],
    "elements": [
        {
            "element": "applied_torque",
            "name": "drive",
            "body": "shaft",
            "torque": {"signal": "constant", "value": 4.0},
        }
    ],
    "simulation": {"end_time": 1.0},
}


def test_round_trip_of_a_model_file_through_a_dict_and_json(tmp_path):
    model = gd.load(REPO / "examples/models/two_stage_planetary.toml")
    data = model.to_dict()
    again = gd.Model.from_dict(data)
    assert again.to_dict() == data
    model.save(tmp_path / "planetary.json")
    saved = gd.load(tmp_path / "planetary.json")
    assert saved.to_dict() == data
    a, b = model.run(), saved.run()
    assert a.channels == b.channels and len(a) > 10
    for name in a.channels:
        assert np.array_equal(a[name], b[name]), name


def test_a_field_set_from_python_changes_the_physics():
    # ω(t) = τ t / J: 4 N·m on 2 kg·m² give 2 rad/s after 1 s, 8 N·m give 4 rad/s.
    model = gd.load(SPIN)
    assert model["elements[0].torque.value"] == 4.0
    assert model["/elements/0/torque/value"] == 4.0
    assert model.run()["shaft.w"][-1] == pytest.approx(2.0, abs=1e-6)
    model["elements[0].torque.value"] = 8.0
    assert model.run()["shaft.w"][-1] == pytest.approx(4.0, abs=1e-6)
    model["/simulation/end_time"] = 0.5
    assert model.run()["shaft.w"][-1] == pytest.approx(2.0, abs=1e-6)
    assert model.name == "<dict> (edited)"


def test_defaults_read_and_set_through_the_resolved_model():
    model = gd.load(SPIN)
    rtol = model["simulation.rtol"]
    assert isinstance(rtol, float) and rtol > 0
    model["simulation.rtol"] = rtol / 10
    assert model.to_dict()["simulation"]["rtol"] == rtol / 10
    with pytest.raises(KeyError, match="no field `simulation.nonsense.deep`"):
        model["simulation.nonsense.deep"]


def test_a_copy_is_independent():
    model = gd.load(SPIN)
    other = model.copy()
    other["elements[0].torque.value"] = 1.0
    assert model["elements[0].torque.value"] == 4.0


def test_a_bad_model_file_raises_with_file_line_and_field(tmp_path):
    path = tmp_path / "bad.json"
    text = json.dumps(SPIN, indent=2).replace('"constant"', '"konstant"')
    path.write_text(text)
    with pytest.raises(gd.ModelError) as e:
        gd.load(path)
    line = next(i for i, l in enumerate(text.splitlines(), 1) if "konstant" in l)
    assert e.value.file == str(path)
    assert e.value.line == line
    assert e.value.field == "elements[0].torque.signal"
    assert "konstant" in e.value.message
    assert f"{path}:{line}:" in str(e.value)
    assert isinstance(e.value, gd.GearDynamicsError)


def test_an_invalid_parameter_raises_at_validation_naming_the_field():
    model = gd.load(REPO / "examples/models/spur_pair_coulomb.json")
    model.validate()
    model["elements[0].friction.mu"] = -1.0
    with pytest.raises(gd.ModelError) as e:
        model.validate()
    assert e.value.field == "elements[0]"
    assert "`mu` = -1" in e.value.message
    assert e.value.line is not None
    with pytest.raises(gd.ModelError):
        model.run()


def test_a_value_of_the_wrong_type_is_refused_and_the_model_kept():
    model = gd.load(SPIN)
    with pytest.raises(gd.ModelError) as e:
        model["simulation.end_time"] = "long"
    assert e.value.field == "simulation.end_time"
    assert model["simulation.end_time"] == 1.0


def test_a_missing_file_is_a_file_not_found_error(tmp_path):
    with pytest.raises(FileNotFoundError):
        gd.load(tmp_path / "absent.json")


def test_the_catalogue_lists_every_kind_with_defaults_that_run():
    laws = gd.laws()
    kinds = {law["kind"] for law in laws}
    assert kinds == {"friction", "stiffness", "forcing", "tyre"}
    names = {law["name"] for law in gd.laws("friction")}
    assert {"coulomb", "din3990", "fixed_efficiency", "regularized"} <= names
    for law in laws:
        assert law["summary"] and law["default"]["law"] == law["name"]
    coulomb = next(l for l in laws if l["name"] == "coulomb")
    assert isinstance(coulomb["default"]["mu"], float)
    # A catalogue default dropped into a model runs.
    model = gd.load(REPO / "examples/models/spur_pair_coulomb.json")
    model["elements[0].friction"] = next(l for l in laws if l["name"] == "viscous")["default"]
    assert len(model.run()) > 0
    with pytest.raises(ValueError, match="kind `gearbox`"):
        gd.laws("gearbox")
