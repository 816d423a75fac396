"""Long runs (issue 15): motorway driving on an ISO 8608 class C road at 120 km/h.

In the default suite the run lasts 60 s; with ``--fuzz-examples`` (the large fuzz run) the
full simulated hour. It must finish without SimulationError, with finite states, the speed
held by the driver and a stationary ride: the rms body acceleration of the whole run
within 10 % of the first minute's (the road is a stationary random process)."""

from __future__ import annotations

import fuzzkit as fk
import numpy as np

import vehdyn as vd
from vehdyn.full_vehicle import Scenario, simulate


def test_motorway_on_a_class_c_road():
    car = vd.load_vehicle("thesis-sedan")
    v = 120 / 3.6
    duration = 3600.0 if fk.BUDGET["explicit"] else 60.0
    road = vd.road.RandomProfile.iso8608("C", length=v * duration + 200.0, dx=0.05, seed=1,
                                         track_width=car.front.track)
    fk.case("long_run")
    res = fk.outcome("long_run", simulate,
                     Scenario(vehicle=car, speed=v, target_speed=v, road=road,
                              duration=duration, output_interval=0.1))
    assert res is not None and res.meta["status"] == "ok"
    assert res.time[-1] == duration
    assert np.all(np.isfinite(res.frame.to_numpy()))
    assert np.max(np.abs(res["speed"] - v)) < 0.1
    az = res["vertical_acceleration"]
    first = res.time <= 60.0
    assert np.std(az) == np.std(az[first]) if duration == 60.0 else abs(
        np.std(az) / np.std(az[first]) - 1.0) < 0.1
    assert 0.5 < np.std(az) < 5.0                            # m/s^2: class C at 120 km/h
