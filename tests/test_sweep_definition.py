"""Sweep files: the shipped ones load and plan, bad files raise ParameterError naming the
field; the study metrics of a sweep equal vehdyn.study.metrics.run_metrics; the CLI and the
report write their files."""

from __future__ import annotations

import dataclasses
import json
import math

import numpy as np
import pytest
from typer.testing import CliRunner

import vehdyn as vd
from vehdyn.cli import app
from vehdyn.sweep import StudyCase, load_sweep

GOOD = """
[sweep]
name = "t"
design = "monte-carlo"
n = 8
seed = 1
metrics = ["peak:yaw_rate", "peak_lateral_deviation"]

[base]
scenario = "crosswind-gust"

[base.set]
duration = "1 s"
integrator = "semi_implicit_euler"

[factors]
"vehicle.mass" = { distribution = "normal", mean = "1500 kg", std = "50 kg" }
speed = ["80 km/h", "100 km/h"]
"""


def _write(tmp_path, text, name="s.toml"):
    p = tmp_path / name
    p.write_text(text)
    return p


def test_shipped_sweeps_load_and_plan():
    names = vd.sweep.list_sweeps()
    assert {"crosswind-monte-carlo", "step-steer-grid", "crosswind-sensitivity"} <= set(names)
    mc = load_sweep("crosswind-monte-carlo")
    design, plan = dataclasses.replace(mc, n=10).plan()
    assert design.dims == {"run": 10, "steering": 2}
    assert plan.base.scenario.integrator == "semi_implicit_euler"
    assert mc.factors["vehicle.mass"].mean == 1500.0
    assert mc.factors["vehicle.tire.cornering_stiffness"].mean == 50e3


def test_a_good_file_converts_units(tmp_path):
    sw = load_sweep(_write(tmp_path, GOOD))
    assert sw.factors["speed"].values == pytest.approx((80 / 3.6, 100 / 3.6))
    assert sw.factors["vehicle.mass"].std == 50.0
    assert sw.set["duration"] == 1.0
    design, plan = sw.plan()
    assert design.n_runs == 16 and plan.base.scenario.duration == 1.0


@pytest.mark.parametrize("old,new,field", [
    ('"vehicle.mass" = {', '"vehicle.mas" = {', "factors.vehicle.mas"),
    ('std = "50 kg"', 'std = "-5 kg"', "factors.vehicle.mass.std"),
    ('speed = ["80 km/h", "100 km/h"]', "speed = []", "factors.speed"),
    ('distribution = "normal"', 'distribution = "gaussian"',
     "factors.vehicle.mass.distribution"),
    ('n = 8', 'n = 0', "n"),
    ('std = "50 kg"', 'std = "50 m"', "factors.vehicle.mass.std"),
    ('seed = 1', 'seed = 1\ncolour = "red"', "sweep.colour"),
    ('"peak:yaw_rate"', '"peek:yaw_rate"', "metrics.peek:yaw_rate"),
    ('"peak:yaw_rate"', '"peak:yaw_rat"', "metrics.peak:yaw_rat"),
    ('duration = "1 s"', 'duraton = "1 s"', "base.set.duraton"),
])
def test_bad_files_name_the_field(tmp_path, old, new, field):
    assert old in GOOD
    p = _write(tmp_path, GOOD.replace(old, new))
    with pytest.raises(vd.ParameterError) as err:
        load_sweep(p).plan()
    assert err.value.field == field
    assert str(p) in str(err.value)


def test_unknown_names_list_close_matches_and_empty_designs_are_refused():
    base = vd.load_scenario("crosswind-gust")
    with pytest.raises(vd.ParameterError) as err:
        vd.sweep.run(base, {"vehicle.front.tire.cornering_stifness": [1e4]})
    assert err.value.field == "factors.vehicle.front.tire.cornering_stifness"
    assert "vehicle.front.tire.cornering_stiffness" in str(err.value)
    with pytest.raises(vd.ParameterError) as err:
        vd.sweep.run(base, {})
    assert err.value.field == "factors"
    with pytest.raises(vd.ParameterError) as err:
        vd.sweep.run(base, {"speed": []})
    assert err.value.field == "factors.speed"
    with pytest.raises(vd.ParameterError) as err:
        vd.sweep.run(base, {"vehicle.mass": vd.sweep.Normal(1500, 50)}, design="grid")
    assert err.value.field == "factors.vehicle.mass"
    with pytest.raises(vd.ParameterError) as err:
        vd.sweep.Uniform(2.0, 1.0, where="factors.x")
    assert err.value.field == "factors.x.high"
    # a sampled value the parameter cannot take is refused before anything runs
    with pytest.raises(vd.ParameterError) as err:
        vd.sweep.run(base, {"vehicle.mass": [-10.0, 1500.0]})
    assert err.value.field == "factors.vehicle.mass"


def test_study_metrics_equal_the_study_run_metrics():
    """A sweep over steering systems on study cases (a path-following driver on a straight
    lane, an ISO 3888-1 lane change with cones) gives the metrics of
    vehdyn.study.evaluate_run on the same runs (to rounding)."""
    from vehdyn.study import evaluate_run, load_study
    from vehdyn.study.full_vehicle_case import simulate_case

    study = load_study("default").shortened(0.5)
    names = ["peak_lateral_deviation", "final_lateral_deviation", "peak_yaw_rate_error",
             "rms_yaw_rate_error", "peak_sideslip", "peak_afs_angle", "peak_afs_rate",
             "rms_steering_wheel_rate", "rms_steering_wheel_angle", "cones_hit",
             "final_speed", "peak_lateral_acceleration"]
    for case_name in ("crosswind-dry-driver", "dlc-dry"):
        ds = vd.sweep.run(StudyCase(study, case_name), {"steering": ["conventional",
                                                                     "afs-pid"]},
                          metrics=names)
        case = next(c for c in study.cases if c.name == case_name)
        for steering in ("conventional", "afs-pid"):
            system = study.system(case, steering)
            ref = evaluate_run(study, case, system, simulate_case(study, case, system)).metrics
            pt = ds.sel(steering=steering)
            for m in names:
                assert float(pt[m]) == pytest.approx(ref[m], rel=1e-9, abs=1e-12), \
                    (case_name, steering, m)
    assert float(ds.sel(steering="conventional")["peak_lateral_deviation"]) > 0.05


def test_cli_writes_the_dataset_tables_figures_and_page(tmp_path):
    src = _write(tmp_path, GOOD)
    out = tmp_path / "out"
    res = CliRunner().invoke(app, ["sweep", str(src), "--out", str(out), "--csv"])
    assert res.exit_code == 0, res.output
    for f in ("sweep.zarr", "runs.parquet", "runs.csv", "summary.csv", "summary.json",
              "sensitivity.csv", "index.html"):
        assert (out / f).exists(), f
    page = (out / "index.html").read_text()
    assert "data-images" in page and "peak_lateral_deviation" in page
    imgs = [s.split("'")[0] for s in page.split("<img src='")[1:]]
    assert imgs and all((out / i).stat().st_size > 1000 for i in imgs)
    ds = vd.sweep.open_sweep(out / "sweep.zarr")
    assert dict(ds.sizes) == {"run": 8, "speed": 2}
    import pandas as pd

    table = pd.read_parquet(out / "runs.parquet")
    assert len(table) == 16 and set(table["status"]) <= {"ok"}
    np.testing.assert_array_equal(table["peak:yaw_rate"].to_numpy(),
                                  ds["peak:yaw_rate"].values.ravel())
    js = CliRunner().invoke(app, ["sweep", str(src), "--out", str(out), "--json",
                                  "--no-report"])
    assert js.exit_code == 0, js.output
    data = json.loads(js.output)
    assert data["runs"] == 16
    bad = CliRunner().invoke(app, ["sweep", str(src), "--executor", "cloud"])
    assert bad.exit_code != 0


def test_cli_bad_file_exits_2_with_an_error_line(tmp_path, monkeypatch, capsys):
    import sys

    from vehdyn.cli import main

    p = _write(tmp_path, GOOD.replace('"vehicle.mass" = {', '"vehicle.mas" = {'))
    monkeypatch.setattr(sys, "argv", ["vehdyn", "sweep", str(p)])
    with pytest.raises(SystemExit) as exc:
        main()
    assert exc.value.code == 2
    err = capsys.readouterr().err
    assert err.startswith("error:") and "vehicle.mas" in err and "Traceback" not in err


def test_store_round_trip(tmp_path):
    base = vd.load_scenario("crosswind-gust").replace(duration=0.5,
                                                      integrator="semi_implicit_euler")
    ds = vd.sweep.run(base, {"wind.gust_speed": [10.0, 20.0],
                             "steering": ["conventional", "afs-pid"]},
                      metrics=["peak:y"], keep_histories=["y"])
    p = vd.sweep.save(ds, tmp_path / "s.zarr")
    back = vd.sweep.open_sweep(p)
    for v in ds.variables:
        np.testing.assert_array_equal(np.asarray(ds[v].values), np.asarray(back[v].values))
        assert back[v].attrs.get("units") == ds[v].attrs.get("units")
    assert math.isclose(back.attrs["run_duration"], 0.5)
