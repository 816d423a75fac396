"""Fuzzing of the public API's parameters (issue 15).

Each target is a public constructor or function with typical arguments; every case replaces
some of them with odd values (NaN, inf, 0, negative, 1e300, 5e-324, strings, None, lists)
and then calls the object's main methods with fuzzed speeds and times. Each call must work
or raise ParameterError naming the field (SimulationError for a time run), never anything
else, never NaN."""

from __future__ import annotations

import fuzzkit as fk
import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

import vehdyn as vd
from vehdyn import handling as hd
from vehdyn import maneuvers as mv
from vehdyn import ride as rd
from vehdyn import road as rdw
from vehdyn import roll as rl
from vehdyn.full_vehicle import Limits, ModelOptions, Scenario, Wind

CAR = vd.load_vehicle("me513-sedan")
TIRE = vd.tires.LinearTire(60000.0, 150000.0, mu=1.0)


def _speed():
    return fk.scaled(20.0)


def _bicycle(draw, obj):
    u = draw(_speed())
    for prop in ("understeer_gradient", "critical_speed", "characteristic_speed"):
        fk.outcome("api", lambda p=prop: _value(getattr(obj, p)))
    fk.outcome("api", obj.yaw_rate_gain, u)
    fk.outcome("api", obj.eigenvalues, u)
    if hasattr(obj, "steady_state"):
        fk.outcome("api", obj.steady_state, u)
    if hasattr(obj, "simulate"):
        amp = draw(fk.scaled(0.02))
        t_end = draw(st.sampled_from([0.5, 1.0, 0.0, -1.0, float("nan")]))
        fk.outcome("api", lambda: obj.simulate(speed=u, steer=mv.step(amp), t_end=t_end),
                   simulation=True)


def _value(x):
    return x() if callable(x) else x


def _ride(draw, obj):
    fk.outcome("api", obj.natural_frequencies)
    fk.outcome("api", obj.damping_ratios)
    road = draw(st.sampled_from(["C", "A", "H", "Z", 3, None]))
    profile = rdw.RandomProfile.iso8608(road) if road in ("A", "C", "H") else road
    fk.outcome("api", obj.rms_response, profile, draw(_speed()))


def _road(draw, obj):
    x0 = draw(fk.scaled(0.0))
    x1 = draw(fk.scaled(20.0))
    dx = draw(st.sampled_from([0.05, 0.0, -0.1, 1e-300, float("nan"), 5.0]))
    fk.outcome("api", obj.sample, x0, x1, dx, 0.75, -0.75)
    fk.outcome("api", obj.height, np.linspace(0, 10, 5), 0.0)


def _input(draw, obj):
    t = draw(st.sampled_from([np.linspace(0, 5, 11), 0.0, float("nan"), [1.0, "x"]]))
    fk.outcome("api", mv.evaluate, obj, t)


def _friction(draw, obj):
    fk.outcome("api", obj.mu, draw(fk.scaled(10.0)), draw(fk.scaled(0.5)))


def _scenario(draw, obj):
    if fk.runnable(obj):
        fk.outcome("api", vd.full_vehicle.simulate, obj, simulation=True)


def _handling3(draw, obj):
    u = draw(_speed())
    fk.outcome("api", obj.eigenvalues, u)
    fk.outcome("api", obj.steady_state, u)
    fk.outcome("api", obj.simulate, speed=u, steer=0.02, t_end=0.5, simulation=True)


def _single_track(draw, obj):
    fk.outcome("api", obj.simulate, draw(_speed()), steer=draw(fk.scaled(0.02)), t_end=0.4,
               simulation=True)


def _vehicle_fn(fn):
    def post(draw, obj):
        return None
    return post


TARGETS = [
    ("Bicycle", hd.Bicycle, dict(mass=1400.0, yaw_inertia=1750.0, a=1.42, b=1.03,
                                 cf=75000.0, cr=100000.0), _bicycle),
    ("Bicycle.from_vehicle", hd.Bicycle.from_vehicle, dict(vehicle=CAR), _bicycle),
    ("AxleGroup", hd.AxleGroup, dict(x=1.2, cornering_stiffness=80000.0, steer_ratio=1.0),
     None),
    ("MultiAxle", lambda mass, yaw_inertia, c: hd.MultiAxle(
        mass, yaw_inertia, (hd.AxleGroup(1.2, c, 1.0), hd.AxleGroup(-1.3, c))),
     dict(mass=1400.0, yaw_inertia=1750.0, c=80000.0), _bicycle),
    ("SingleTrack", hd.SingleTrack, dict(mass=1400.0, yaw_inertia=1750.0, a=1.42, b=1.03,
                                         front_tire=TIRE, rear_tire=TIRE, mu_scale=1.0,
                                         min_speed=1.0), _single_track),
    ("Handling3Dof.from_vehicle", hd.Handling3Dof.from_vehicle, dict(vehicle=CAR),
     _handling3),
    ("QuarterCar", rd.QuarterCar, dict(sprung_mass=300.0, unsprung_mass=40.0, ks=20000.0,
                                       cs=1500.0, kt=200000.0, ct=0.0), _ride),
    ("QuarterCar3", rd.QuarterCar3, dict(sprung_mass=300.0, unsprung_mass=40.0, ks=20000.0,
                                         cs=1500.0, kt=200000.0, top_mass=5.0,
                                         k_top=1e6, c_top=100.0), _ride),
    ("QuarterCarSeat", rd.QuarterCarSeat, dict(sprung_mass=300.0, unsprung_mass=40.0,
                                               ks=20000.0, cs=1500.0, kt=200000.0,
                                               seat_mass=80.0, k_seat=50000.0,
                                               c_seat=500.0), _ride),
    ("BodyBounce", rd.BodyBounce, dict(mass=300.0, ks=20000.0, c=1000.0), _ride),
    ("WheelHop", rd.WheelHop, dict(unsprung_mass=40.0, ks=20000.0, kt=200000.0, c=1000.0),
     _ride),
    ("BouncePitch", rd.BouncePitch, dict(mass=1200.0, pitch_inertia=1800.0, a=1.2, b=1.4,
                                         ksf=40000.0, ksr=45000.0, cf=2000.0, cr=2000.0),
     _ride),
    ("HalfCar", rd.HalfCar, dict(sprung_mass=1200.0, pitch_inertia=1800.0, a=1.2, b=1.4,
                                 ksf=40000.0, ksr=45000.0, cf=2000.0, cr=2000.0, muf=80.0,
                                 mur=70.0, ktf=200000.0, ktr=200000.0), _ride),
    ("BounceRoll", rd.BounceRoll, dict(mass=1200.0, roll_inertia=400.0, track=1.5,
                                       kl=40000.0, kr=40000.0, cl=2000.0, cr=2000.0), _ride),
    ("FullCar7", rd.FullCar7, dict(sprung_mass=1200.0, roll_inertia=400.0,
                                   pitch_inertia=1800.0, a=1.2, b=1.4, track_front=1.5,
                                   track_rear=1.5, ksf=20000.0, ksr=22000.0, csf=1500.0,
                                   csr=1500.0, muf=40.0, mur=35.0, ktf=200000.0,
                                   ktr=200000.0), _ride),
    ("FullCar7.from_vehicle", rd.FullCar7.from_vehicle, dict(vehicle=CAR), _ride),
    ("RandomProfile.iso8608", rdw.RandomProfile.iso8608, dict(road_class="C"), _road),
    ("Bump", rdw.Bump, dict(x0=5.0, height=0.05, length=0.5), _road),
    ("CosineBump", rdw.CosineBump, dict(x0=5.0, height=0.05, length=1.0), _road),
    ("Pothole", rdw.Pothole, dict(x0=5.0, depth=0.05, length=0.6), _road),
    ("Step", rdw.Step, dict(x0=5.0, height=0.02, ramp=0.1), _road),
    ("Cleat", rdw.Cleat, dict(x0=5.0, height=0.02, length=0.05, chamfer=0.01), _road),
    ("SinusoidalRoad", rdw.SinusoidalRoad, dict(x0=0.0, amplitude=0.01, wavelength=10.0),
     _road),
    ("iso8608_psd", rdw.iso8608_psd, dict(road_class="C", n=np.array([0.1, 1.0])), None),
    ("uniform_friction", rdw.uniform_friction, dict(mu=1.0), _friction),
    ("friction_step", rdw.friction_step, dict(x_step=10.0, mu_before=1.0, mu_after=0.3,
                                              ramp=1.0), _friction),
    ("split_friction", rdw.split_friction, dict(mu_left=1.0, mu_right=0.2), _friction),
    ("step", mv.step, dict(amplitude=0.05, t0=1.0), _input),
    ("ramp_step", mv.ramp_step, dict(amplitude=0.05, t0=1.0, rise_time=0.15), _input),
    ("tanh_ramp", mv.tanh_ramp, dict(amplitude=0.05, rate=25.0, shift=3.0), _input),
    ("sine", mv.sine, dict(amplitude=0.05, frequency=0.5, t0=0.0, cycles=1.0), _input),
    ("lane_change", mv.lane_change, dict(amplitude=0.05, duration=2.0, delay=0.5), _input),
    ("swept_sine", mv.swept_sine, dict(amplitude=0.05, f0=0.1, f1=3.0, duration=20.0),
     _input),
    ("sine_with_dwell", mv.sine_with_dwell, dict(amplitude=0.05, frequency=0.7, dwell=0.5),
     _input),
    ("pseudo_random", mv.pseudo_random, dict(rms=0.02, f_max=2.0, f_min=0.05, n_tones=16),
     _input),
    ("assess_psd", vd.comfort.assess_psd, dict(f=np.linspace(1, 80, 40),
                                              psd=np.full(40, 0.01)), None),
    ("assess_time_history", vd.comfort.assess_time_history,
     dict(a=np.sin(np.linspace(0, 60, 2000)), fs=100.0), None),
    ("weighting_magnitude", vd.comfort.weighting_magnitude, dict(f=np.array([1.0, 8.0])),
     None),
    ("reduced_comfort_boundary", vd.comfort.reduced_comfort_boundary,
     dict(f=np.array([1.0, 8.0]), exposure="1 h"), None),
    ("rollover_threshold", rl.rollover_threshold, dict(vehicle=CAR), None),
    ("lateral_load_transfer", rl.lateral_load_transfer, dict(vehicle=CAR, ay=3.0), None),
    ("steady_state_roll_angle", rl.steady_state_roll_angle, dict(vehicle=CAR, ay=3.0), None),
    ("wheel_lift_acceleration", rl.wheel_lift_acceleration, dict(vehicle=CAR), None),
    ("Wind", Wind, dict(speed=5.0, gust_speed=15.0, x_start=10.0, x_end=60.0, x_ramp=5.0),
     None),
    ("Limits", Limits, dict(max_roll=0.5, max_sideslip=0.5, max_yaw_rate=3.0), None),
    ("ModelOptions", ModelOptions, dict(lateral_relaxation_length=0.3, low_speed_blend=2.0),
     None),
    ("Scenario", Scenario, dict(vehicle=CAR, duration=0.5, dt=1e-3, output_interval=0.01,
                                speed=20.0, steering=0.02, grade=0.0, bank=0.0,
                                target_speed=None, y0=0.0, heading0=0.0), _scenario),
]

ODD = st.one_of(fk.nasty_float(), st.sampled_from([None, "x", "10 km/h", [], [1.0, 2.0], {},
                                                   True, -1, 0]))


def _args(draw, typical: dict) -> dict:
    kw = {}
    for key, value in typical.items():
        choice = draw(st.integers(0, 5))
        if choice <= 2 or not isinstance(value, (int, float, str)) or isinstance(value, bool):
            kw[key] = value if choice <= 3 else draw(ODD)
        elif choice == 3 and isinstance(value, (int, float)):
            kw[key] = draw(fk.scaled(float(value)))
        else:
            kw[key] = draw(ODD)
    if draw(st.integers(0, 9)) == 0:
        kw[draw(st.sampled_from(["bogus", "speed", "name"]))] = draw(ODD)
    return kw


@pytest.mark.parametrize("name,factory,typical,post", TARGETS, ids=[t[0] for t in TARGETS])
@fk.fuzz_settings(2.5)
@given(data=st.data())
def test_fuzz_api(name, factory, typical, post, data):
    fk.case("api")
    fk.COUNTS["api"][f"target {name}"] += 0
    kw = _args(data.draw, typical)
    obj = fk.outcome("api", _call, factory, kw)
    if obj is not None and post is not None:
        post(data.draw, obj)


def _call(factory, kw):
    try:
        return factory(**kw)
    except TypeError as exc:
        # a wrong keyword (bogus=...) is Python's own TypeError at the call: not vehdyn's
        if "unexpected keyword argument" in str(exc) or "got multiple values" in str(exc):
            raise vd.ParameterError("keyword", str(exc), "a parameter of the call") from None
        raise
