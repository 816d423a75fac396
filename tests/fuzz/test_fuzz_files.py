"""Fuzzing of the input files: vehicle, scenario and study TOML (issue 15).

Each case is a shipped file with a few values replaced by odd ones (wrong types, units of the
wrong dimension, NaN, inf, 1e300, 5e-324, junk text), keys removed, unknown keys added or
tables replaced, written back as TOML; or the text of a file truncated or garbled. Loading
must work or raise ParameterError naming the field; what loads is then used (derived models
for vehicles, a short run for small scenarios, the case set-up for studies)."""

from __future__ import annotations

import tomllib
from importlib import resources

import fuzzkit as fk
from hypothesis import given
from hypothesis import strategies as st

import vehdyn as vd


def _preset(name):
    return tomllib.loads(vd.params.preset_path(name).read_text())


VEHICLES = {n: _preset(n) for n in vd.list_presets()}
SCENARIOS = {n: tomllib.loads(vd.scenarios.scenario_path(n).read_text())
             for n in vd.list_scenarios()}
_STUDY_DIR = resources.files("vehdyn") / "studies"
STUDIES = {p.name: tomllib.loads(p.read_text()) for p in _STUDY_DIR.iterdir()
           if p.name.endswith(".toml")}


def _use_vehicle(car):
    """Derived models and figures of a loaded vehicle (each under the invariant)."""
    k = "vehicle_toml"
    fk.outcome(k, lambda: (car.static_wheel_loads(), car.sprung_cg(), car.wheelbase))
    bike = fk.outcome(k, vd.handling.Bicycle.from_vehicle, car)
    if bike is not None:
        fk.outcome(k, lambda: (bike.understeer_gradient, bike.eigenvalues(20.0),
                               bike.yaw_rate_gain(20.0)))
    qc = fk.outcome(k, vd.ride.QuarterCar.from_vehicle, car)
    if qc is not None:
        fk.outcome(k, qc.natural_frequencies)
    fk.outcome(k, vd.roll.rollover_threshold, car)
    fk.outcome(k, vd.roll.steady_state_roll_angle, car, 3.0)


@fk.fuzz_settings(10)
@given(name=st.sampled_from(sorted(VEHICLES)), data=st.data())
def test_fuzz_vehicle_toml(tmp_path_factory, name, data):
    fk.case("vehicle_toml")
    d = data.draw(fk.mutated(VEHICLES[name]))
    p = tmp_path_factory.mktemp("veh") / "car.toml"
    p.write_text(fk.dumps(d))
    car = fk.outcome("vehicle_toml", vd.load_vehicle, p)
    if car is not None:
        _use_vehicle(car)


@fk.fuzz_settings(3)
@given(name=st.sampled_from(sorted(VEHICLES)), cut=st.floats(0.0, 1.0),
       garble=st.lists(st.tuples(st.floats(0.0, 1.0), st.binary(min_size=1, max_size=3)),
                       max_size=3))
def test_fuzz_vehicle_toml_text(tmp_path_factory, name, cut, garble):
    # any bytes (non-UTF-8 ones included: every loader refuses them as invalid TOML)
    fk.case("vehicle_toml_text")
    raw = bytearray(vd.params.preset_path(name).read_bytes())
    for where, junk in garble:
        i = int(where * (len(raw) - 1))
        raw[i:i + len(junk)] = junk
    raw = raw[: max(1, int(cut * len(raw)))]
    p = tmp_path_factory.mktemp("veh") / "car.toml"
    p.write_bytes(bytes(raw))
    car = fk.outcome("vehicle_toml_text", vd.load_vehicle, p)
    if car is not None:
        _use_vehicle(car)


def _run_if_small(scn):
    """A short run of a loaded scenario when it is small (the runs are compiled loops)."""
    if fk.runnable(scn, 3000):
        res = fk.outcome("scenario_toml", vd.full_vehicle.simulate, scn, simulation=True)
        if res is not None:
            assert len(res) >= 1


@fk.fuzz_settings(3)
@given(name=st.sampled_from(sorted(SCENARIOS)), data=st.data(),
       short=st.sampled_from([None, "0.5 s", "1 s", 0.3]))
def test_fuzz_scenario_toml(tmp_path_factory, name, data, short):
    fk.case("scenario_toml")
    d = data.draw(fk.mutated(SCENARIOS[name]))
    if short is not None and "duration" in d and not data.draw(st.booleans()):
        d["duration"] = short  # most cases short enough to run
    p = tmp_path_factory.mktemp("scn") / "s.toml"
    p.write_text(fk.dumps(d))
    scn = fk.outcome("scenario_toml", vd.load_scenario, p)
    if scn is not None:
        fk.outcome("scenario_toml", scn.describe)
        _run_if_small(scn)


@fk.fuzz_settings(1)
@given(name=st.sampled_from(sorted(STUDIES)), data=st.data())
def test_fuzz_study_toml(tmp_path_factory, name, data):
    fk.case("study_toml")
    d = data.draw(fk.mutated(STUDIES[name], max_changes=3))
    p = tmp_path_factory.mktemp("study") / "s.toml"
    p.write_text(fk.dumps(d))
    study = fk.outcome("study_toml", vd.study.load_study, p)
    if study is None:
        return
    fk.outcome("study_toml", study.describe, nan_ok=True)
    for case in study.cases[:3]:
        fk.outcome("study_toml", study.track, case)
        for steering in study.steering[:2]:
            fk.outcome("study_toml", study.system, case, steering)
