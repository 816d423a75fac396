"""Grid sweeps of the 14-dof car against the closed forms of vehdyn.handling, and the Dataset
layout (coordinates, units, status), the table, the summary and the study metrics."""

from __future__ import annotations

import math

import numpy as np
import pytest

import vehdyn as vd
from vehdyn.conventions import GRAVITY
from vehdyn.full_vehicle import Scenario
from vehdyn.handling import Bicycle
from vehdyn.maneuvers import ramp_step

SPEEDS = [15.0, 25.0, 35.0]
METRICS = ["final:yaw_rate", "final:steer_front", "final:lateral_acceleration", "rms:roll"]


def _step_steer(sw_deg=4.0):
    # the existing check's manoeuvre (tests/test_full_vehicle_handling.py): a steering-wheel
    # ramp step held at constant speed, in the linear range (a_y < 0.15 g)
    return Scenario(vehicle="thesis-sedan", duration=6.0, speed=20.0, target_speed=20.0,
                    steering=ramp_step(math.radians(sw_deg), 0.5, 0.5))


def test_grid_of_speed_and_front_cornering_stiffness_matches_the_bicycle_gain():
    """Slides, Steady-State Yaw Velocity Gain: r/delta = U/(L + K U^2) of the bicycle model
    of each swept car, within the 3 % of the 14-dof model's existing check."""
    stiff = [35e3, 50e3, 65e3]
    ds = vd.sweep.run(_step_steer(3.0), {"speed": SPEEDS,
                                      "vehicle.front.tire.cornering_stiffness": stiff},
                      metrics=METRICS)
    assert dict(ds.sizes) == {"speed": 3, "vehicle.front.tire.cornering_stiffness": 3}
    assert ds["final:yaw_rate"].attrs["units"] == "rad/s"
    assert ds["speed"].attrs["units"] == "m/s"
    assert ds["vehicle.front.tire.cornering_stiffness"].attrs["units"] == "N/rad"
    assert (ds["status"] == 0).all()
    car = vd.load_vehicle("thesis-sedan")
    gains = []
    for u in SPEEDS:
        for c in stiff:
            pt = ds.sel({"speed": u, "vehicle.front.tire.cornering_stiffness": c})
            gain = float(pt["final:yaw_rate"] / pt["final:steer_front"])
            assert abs(float(pt["final:lateral_acceleration"])) < 0.15 * GRAVITY
            ref = Bicycle.from_vehicle(car.with_tires(front=car.front.tire.replace(
                cornering_stiffness=c))).yaw_rate_gain(u)
            assert gain == pytest.approx(ref, rel=0.03)
            gains.append(gain)
    # the swept factor acts: a stiffer front axle turns the car more at every speed
    g = np.array(gains).reshape(3, 3)
    assert np.all(np.diff(g, axis=1) > 0)


# Two presets are left out of the closed-form check because the 14-dof model itself (plain
# simulate(), checked below to equal the sweep) departs from the bicycle there, a full_vehicle
# matter reported to its owner: the armored minibus's linear-range gain lies 2.4 % (15 m/s)
# and 9 % (25 m/s) below the bicycle's, and me513-4ws's 6.7 % above it at 25 m/s (0.1 % at
# 15 m/s).
LINEAR_PRESETS = [p for p in vd.list_presets() if p not in ("armored-minibus", "me513-4ws")]


@pytest.mark.parametrize("preset", LINEAR_PRESETS)
def test_grid_over_every_preset_matches_the_bicycle_gain(preset):
    """The same cross-check on the shipped vehicles, the vehicle a name-valued factor; the
    steering-wheel step is sized for 0.08 g at the higher speed (linear range)."""
    car = vd.load_vehicle(preset)
    bike = Bicycle.from_vehicle(car)
    sw = car.steering.ratio * 0.08 * GRAVITY / (25.0 * bike.yaw_rate_gain(25.0))
    ds = vd.sweep.run(_step_steer(math.degrees(sw)), {"vehicle": [preset],
                                                      "speed": [15.0, 25.0]},
                      metrics=METRICS)
    for u in (15.0, 25.0):
        pt = ds.sel(vehicle=preset, speed=u)
        assert int(pt["status"]) == 0
        assert abs(float(pt["final:lateral_acceleration"])) < 0.15 * GRAVITY
        gain = float(pt["final:yaw_rate"] / pt["final:steer_front"])
        assert gain == pytest.approx(bike.yaw_rate_gain(u), rel=0.03)


def test_sweep_runs_equal_direct_simulations():
    """Each run of a sweep is the scenario simulate() runs with the factors applied: same
    numbers to rounding (the batch and the single-run loop are the same compiled code)."""
    from vehdyn.full_vehicle import simulate

    ds = vd.sweep.run(_step_steer(), {"vehicle": ["armored-minibus", "me513-sedan"],
                                      "speed": [15.0, 25.0],
                                      "vehicle.aero.drag_coefficient": [0.3, 0.5]},
                      metrics=["final:yaw_rate", "peak:roll", "rms:lateral_acceleration",
                               "min:vy", "max:speed", "mean:yaw_rate"])
    for preset in ("armored-minibus", "me513-sedan"):
        car = vd.load_vehicle(preset)
        for u in (15.0, 25.0):
            cd = 0.5
            res = simulate(_step_steer().replace(
                vehicle=car.replace(aero=car.aero.replace(drag_coefficient=cd)), speed=u,
                target_speed=u))
            pt = ds.sel({"vehicle": preset, "speed": u, "vehicle.aero.drag_coefficient": cd})
            n = len(res)
            assert n == round(6.0 / 0.01) + 1
            exp = {"final:yaw_rate": res["yaw_rate"][-1],
                   "peak:roll": np.max(np.abs(res["roll"])),
                   "rms:lateral_acceleration": np.sqrt(np.mean(res["lateral_acceleration"]**2)),
                   "min:vy": np.min(res["vy"]), "max:speed": np.max(res["speed"]),
                   "mean:yaw_rate": np.mean(res["yaw_rate"])}
            for k, v in exp.items():
                assert float(pt[k]) == pytest.approx(v, rel=1e-12, abs=1e-15), k


def test_table_summary_and_failed_runs_are_kept_with_their_reason():
    """A run stopped by the model's limits stays in the Dataset with its reason and time:
    with a 1 deg roll limit the run stops (rollover) where the unlimited run, whose history
    is kept, first exceeds 1 deg; the table and the summary count it."""
    base = Scenario(vehicle="thesis-sedan", speed=25.0, target_speed=25.0, duration=3.0,
                    steering=ramp_step(math.radians(40), 0.5, 0.3),
                    integrator="semi_implicit_euler")
    lim = math.radians(1.0)
    ds = vd.sweep.run(base, {"limits.max_roll": [math.radians(30.0), lim]},
                      metrics=["peak:roll", "final:speed"], keep_histories=["roll"])
    names = dict(zip(ds["status"].attrs["flag_values"].tolist(),
                     ds["status"].attrs["flag_meanings"].split()))
    status = [names[int(c)] for c in ds["status"].values]
    assert status == ["ok", "rollover"]
    free = ds["history:roll"].isel({"limits.max_roll": 0})
    t_cross = float(ds["time"][int(np.argmax(np.abs(free.values) > lim))])
    assert float(ds["stop_time"][1]) == pytest.approx(t_cross, abs=0.011)
    assert math.isnan(float(ds["stop_time"][0]))
    # the stopped run's metrics come from the rows it ran: its peak roll is about the limit
    assert float(ds["peak:roll"][1]) == pytest.approx(lim, rel=0.05)
    hist = ds["history:roll"].isel({"limits.max_roll": 1}).values
    assert np.isnan(hist[-1]) and np.isfinite(hist[0])
    table = vd.sweep.to_table(ds)
    assert list(table["status"]) == ["ok", "rollover"]
    summ = vd.sweep.summary(ds)
    row = summ[summ["metric"] == "peak:roll"].iloc[0]
    assert (row["runs"], row["ok"], row["failed"], row["stopped:rollover"]) == (2, 1, 1, 1)
    assert row["mean"] == pytest.approx(float(ds["peak:roll"][0]))


def test_threads_and_chunks_do_not_change_a_number():
    """One thread or two, chunks of 3 or 7 runs: the same Dataset bit for bit; the text
    progress bar counts every run."""
    import io

    from vehdyn.sweep.executors import ProgressBar

    base = _step_steer().replace(duration=1.0, integrator="semi_implicit_euler")
    f = {"speed": [15.0, 20.0, 25.0, 30.0], "vehicle.mass": [1200.0, 1500.0, 1800.0]}
    a = vd.sweep.run(base, f, metrics=METRICS, workers=1, chunk_size=3)
    b = vd.sweep.run(base, f, metrics=METRICS, workers=2, chunk_size=7)
    for v in a.data_vars:
        np.testing.assert_array_equal(a[v].values, b[v].values)
    assert (a.attrs["chunks"], b.attrs["chunks"]) == (4, 2)
    stream = io.StringIO()
    bar = ProgressBar(12, stream=stream)
    for _ in range(4):
        bar.update(3)
    assert "12/12 runs" in stream.getvalue()
