"""Input files never execute code and writing stays inside --out (issue 15)."""

from __future__ import annotations

import pytest

import vehdyn as vd
from vehdyn import ParameterError


@pytest.mark.parametrize("text", ["__import__('os').system('touch PWNED') kg",
                                  "1 kg; import os", "eval('1') m", "$(touch PWNED) m",
                                  "`touch PWNED` m"])
def test_unit_strings_are_parsed_never_executed(tmp_path, monkeypatch, text):
    monkeypatch.chdir(tmp_path)
    with pytest.raises(ParameterError):
        vd.units.to_si(text, "kg", field="mass")
    assert list(tmp_path.iterdir()) == []


def test_a_scenario_vehicle_path_is_a_file_name_not_a_command(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    p = tmp_path / "s.toml"
    p.write_text('[vehicle]\npath = "$(touch PWNED).toml"\n')
    with pytest.raises(ParameterError, match="no such file"):
        vd.load_scenario(p)
    assert sorted(x.name for x in tmp_path.iterdir()) == ["s.toml"]


def test_loaders_read_toml_only(tmp_path):
    import pickle

    p = tmp_path / "car.toml"
    p.write_bytes(pickle.dumps({"mass": 1.0}))
    for load in (vd.load_scenario, vd.study.load_study):
        with pytest.raises(ParameterError):
            load(p)


@pytest.mark.parametrize("name", ["../../x", "/tmp/x", "..", ".hidden", "a/b", "a\\b", ""])
def test_case_names_cannot_name_files_outside_the_output_folder(name):
    st = vd.study.load_study("lane-change")
    with pytest.raises(ParameterError, match="Case.name"):
        st.cases[0].__class__(**{**st.cases[0].__dict__, "name": name})
