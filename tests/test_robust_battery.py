"""Hard runs of the 14-dof model (issue 15): each ends with finite states and either success
or a SimulationError at the moment its limit is crossed; results are deterministic.

The figures each run is held to come from closed forms or from the run's own logged signals
(the instant a limit is crossed is found in the partial result independently of the model's
status code). The hour of motorway driving runs in ``tests/fuzz/test_long_runs.py`` (30 s
here, the full hour in the large fuzz run)."""

from __future__ import annotations

import math

import numba
import numpy as np
import pytest

import vehdyn as vd
from vehdyn import SimulationError
from vehdyn.full_vehicle import Scenario, simulate, simulate_many
from vehdyn.scenarios import TableInput

G = 9.80665
CAR = vd.load_vehicle("thesis-sedan")


def _states_finite(res):
    frame = res.frame.to_numpy()
    assert np.all(np.isfinite(frame)), "non-finite value in the result"


def test_standstill_to_130_and_back_to_a_stop_on_a_10_percent_grade():
    v_top = 130 / 3.6
    vt = TableInput([0, 2, 25, 45, 60, 80], [0, 0, v_top, v_top, 0, 0])
    res = simulate(Scenario(vehicle=CAR, speed=0.0, target_speed=vt, grade=math.atan(0.1),
                            duration=80.0))
    _states_finite(res)
    t, vx = res.time, res["vx"]
    assert res.meta["status"] == "ok"
    assert vx.max() == pytest.approx(v_top, abs=0.3)         # reaches 130 km/h uphill
    hold = (t > 35) & (t < 45)
    assert np.max(np.abs(vx[hold] - v_top)) < 0.3            # and holds it
    assert vx.min() > -0.01                                  # never rolls back
    still = t > 65
    assert np.max(np.abs(vx[still])) < 0.01                  # stopped and held on the grade
    assert np.ptp(res["x"][still]) < 0.01


def test_full_braking_on_ice_stops_within_the_friction_bound():
    v0, mu = 80 / 3.6, 0.1
    res = simulate(Scenario(vehicle=CAR, speed=v0, friction=vd.road.uniform_friction(mu),
                            brake_torque=vd.maneuvers.ramp_step(6000.0, t0=0.5, rise_time=0.2),
                            duration=40.0))
    _states_finite(res)
    t = res.time
    stop = t[np.argmax(res["speed"] < 0.05)]
    x_brake = np.interp(0.6, t, res["x"])                    # brakes fully on at 0.7 s
    distance = res.array("x")[-1] - x_brake
    # friction alone can decelerate by at most mu g: the car needs at least v^2/(2 mu g)...
    # ...less what drag and rolling resistance take (at most 10 % of it at 80 km/h on ice)
    # friction alone decelerates by at most mu g (no ABS: wheels lock and slide below the
    # peak); drag and rolling resistance add at most (1/2 rho Cd A v0^2 + f_r m g)/m
    aero, tire = CAR.aero, CAR.front.tire
    resist = (0.5 * aero.air_density * aero.drag_coefficient * aero.frontal_area * v0 ** 2
              + tire.rolling_resistance * CAR.mass * G) / CAR.mass
    d_max = v0 ** 2 / (2 * mu * G)                           # friction at its peak only
    d_min = v0 ** 2 / (2 * (mu * G + resist))                # peak friction + all resistance
    assert d_min < distance < d_max
    assert v0 / (mu * G + resist) < stop - 0.6 < v0 / (mu * G)
    # straight (symmetric), and at rest at the end
    assert abs(res.array("y")[-1]) < 1e-6 and abs(res.array("heading")[-1]) < 1e-9
    assert abs(res.array("vx")[-1]) < 1e-3


def test_braked_car_does_not_move_backwards_after_stopping_on_ice():
    """Was: after the locked-wheel stop the car crept backwards at 6 cm/s for 20 s, 7 cm (the
    transient slip kept the sliding tire's -1 as a 0.1 m deflection); the deflection beyond
    the sliding limit is released at low speed (physics.sliding_deflection_release). Now the
    pitch rebound rocks it back by the tires' deflection only (measured 1.7 mm; bound 5 mm,
    vs the 7 cm before) within 0.2 s, and it stays at rest with the brakes on."""
    res = simulate(Scenario(vehicle=CAR, speed=80 / 3.6, friction=vd.road.uniform_friction(0.1),
                            brake_torque=vd.maneuvers.ramp_step(6000.0, t0=0.5, rise_time=0.2),
                            duration=25.0))
    x, vx, t = res.array("x"), res.array("vx"), res.time
    stop = t[np.argmax(vx <= 0.0)]
    assert x.max() - x[-1] < 0.005                            # rocked back < 5 mm
    assert np.all(np.abs(vx[t > stop + 0.5]) < 1e-3)          # and then at rest
    assert np.ptp(x[t > stop + 1.0]) < 1e-4


def test_3g_curb_strike_stops_when_both_front_wheels_have_flown_0_1_s():
    v = 50 / 3.6
    road = vd.road.Step(20.0, height=0.2, ramp=0.0)          # a 20 cm curb across the road
    scn = Scenario(vehicle=CAR, speed=v, road=road, duration=3.0, output_interval=0.001)
    with pytest.raises(SimulationError) as info:
        simulate(scn)
    exc = info.value
    res = exc.result
    _states_finite(res)
    t = res.time
    arrive = (20.0 - CAR.a) / v                              # front wheels reach the curb
    az = res["vertical_acceleration"]
    assert az.max() > 3 * G                                  # the 3 g strike
    assert arrive < t[np.argmax(az)] < arrive + 0.05
    both = (res["wheel_lift_fl"] > 0) & (res["wheel_lift_fr"] > 0)
    t_off = t[np.argmax(both)]                               # both front wheels airborne
    assert exc.reason == "wheel_lift"
    assert exc.time == pytest.approx(t_off + scn.limits.max_two_wheel_lift_time, abs=3 * scn.dt)
    assert np.all(both[t >= t_off][:-1])                     # airborne all the time until then


def test_limit_sine_with_dwell_spins_out_when_sideslip_reaches_the_limit():
    scn = vd.load_scenario("sine-with-dwell")
    scn = scn.replace(steering=vd.maneuvers.sine_with_dwell(math.radians(200), 0.7, 0.5, 1.0))
    with pytest.raises(SimulationError) as info:
        simulate(scn)
    exc = info.value
    res = exc.result
    _states_finite(res)
    beta = np.abs(res.array("sideslip"))
    limit = scn.limits.max_sideslip
    assert exc.reason == "spin_out"
    assert beta[-1] >= limit and np.all(beta[:-1] < limit)   # stops at the first crossing
    assert exc.time == pytest.approx(res.time[-1], abs=scn.output_interval)
    assert exc.time > 1.0 + 0.75 / 0.7                       # after the steering's peak/dwell


def test_a_wheel_lifts_over_a_bump_and_lands_again():
    road = vd.road.Bump(20.0, height=0.12, length=0.3, side="left")
    res = simulate(Scenario(vehicle=CAR, speed=60 / 3.6, road=road, duration=3.0,
                            output_interval=0.001))
    _states_finite(res)
    lift, fz, t = res.array("wheel_lift_fl"), res.array("fz_fl"), res.time
    off = lift > 0
    assert off.any() and lift.max() < 0.1                    # lifted, below max_lift_height
    t0, t1 = t[np.argmax(off)], t[len(off) - 1 - np.argmax(off[::-1])]
    assert 0.0 < t1 - t0 < 0.1                               # one wheel, briefly
    assert np.all(fz[off] == 0.0)                            # no load while in the air
    static = CAR.static_wheel_loads()[0]
    assert fz[-1] == pytest.approx(static, rel=0.05)         # landed and settled
    assert not (res["wheel_lift_fr"] > 0).any()


def _batch_scenarios():
    base = vd.load_scenario("double-lane-change").replace(duration=3.0)
    return [base.replace(speed=s) for s in (18.0, 20.0, 22.0, 24.0)]


def test_runs_are_bit_identical_across_repeats_and_thread_counts():
    scn = vd.load_scenario("double-lane-change").replace(duration=3.0)
    a = simulate(scn).frame.to_numpy()
    b = simulate(scn).frame.to_numpy()
    assert np.array_equal(a, b)
    scns = _batch_scenarios()
    old = numba.get_num_threads()
    try:
        out = {}
        for n in sorted({1, min(2, numba.config.NUMBA_NUM_THREADS)}):
            numba.set_num_threads(n)
            out[n] = simulate_many(scns, columns=("yaw_rate", "y", "roll", "speed"))
            again = simulate_many(scns, columns=("yaw_rate", "y", "roll", "speed"))
            for c in out[n].data:
                assert np.array_equal(out[n].data[c], again.data[c])
    finally:
        numba.set_num_threads(old)
    ref = out[1]
    for n, br in out.items():
        for c in ref.data:
            assert np.array_equal(br.data[c], ref.data[c]), (n, c)
    # a single run is a batch of one through the same compiled loop: the same bits
    single = simulate(scns[2])
    assert np.array_equal(ref.data["yaw_rate"][2][: len(single)], single["yaw_rate"])


def test_the_road_is_the_profile_wherever_the_car_drives():
    """Was: the road was sampled for 1.3 x the initial speed only; a car that a scripted
    drive torque sped up drove on a flat road beyond 172 m without notice."""
    road = vd.road.RandomProfile.iso8608("C", length=2000.0, seed=2,
                                         track_width=CAR.front.track)
    res = simulate(Scenario(vehicle=CAR, speed=5.0, drive_torque=1500.0, road=road,
                            duration=20.0))
    z, x = res["road_height_fl"], res["x"]
    far = x > 250.0
    assert far.any() and np.std(z[far]) > 0.5 * np.std(z[~far])


def test_a_gentle_rise_of_the_road_is_not_a_divergence():
    """Was: |heave| > 1 m was a divergence whatever the road height (now: from the road)."""
    simulate(Scenario(vehicle=CAR, speed=20.0, road=vd.road.Step(20.0, height=1.2, ramp=40.0),
                      duration=5.0))


def test_a_car_starts_on_a_raised_flat_road():
    """Was: the car started at z = 0 whatever the road under it (launched at 0.04 s)."""
    res = simulate(Scenario(vehicle=CAR, speed=20.0, road=vd.road.FlatRoad(z0=1.5),
                            duration=1.0))
    assert np.max(np.abs(res["vertical_acceleration"])) < 0.1


def test_a_car_that_reaches_the_end_of_a_road_profile_stops_there():
    """A 200 m random profile, 20 m/s for 20 s: the run stops (``road_end``) when a wheel
    would leave the profile, at t = (x_hi - x_start) / v, never drives on a made-up road."""
    road = vd.road.RandomProfile.iso8608("B", length=200.0, seed=1,
                                         track_width=CAR.front.track)
    with pytest.raises(SimulationError, match="end of the road profile") as info:
        simulate(Scenario(vehicle=CAR, speed=20.0, target_speed=20.0, road=road,
                          duration=20.0))
    exc = info.value
    reach = 1.2 * max(CAR.a, CAR.b, 0.5 * CAR.front.track)
    x_hi = 200.0 - reach                          # the CG's last X with the wheels on it
    assert exc.reason == "road_end"
    assert exc.time == pytest.approx(x_hi / 20.0, abs=0.05)
    assert exc.result["x"].iloc[-1] == pytest.approx(x_hi, abs=0.05)
