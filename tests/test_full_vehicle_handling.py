"""The 14-dof full vehicle against the bicycle model, the roll-axis method, friction limits,
crosswind signs, the controller hook and the validity limits."""

from __future__ import annotations

import math

import numpy as np
import pytest

import vehdyn as vd
from vehdyn.conventions import GRAVITY
from vehdyn.full_vehicle import Limits, Scenario, Wind, simulate
from vehdyn.maneuvers import ramp_step, sine_with_dwell
from vehdyn.road.friction import split_friction, uniform_friction

CAR = vd.load_vehicle("thesis-sedan")


def _steady(car, speed, sw, duration=6.0, **kw):
    scn = Scenario(vehicle=car, speed=speed, target_speed=speed, duration=duration,
                   steering=ramp_step(sw, 0.5, 0.5), **kw)
    return simulate(scn)


PRESETS = vd.list_presets()


def _bicycle_physics(car, rigid_tires=False):
    """The car with only the physics the bicycle and roll-axis models have: no aerodynamic
    side force or yaw moment (the bicycle has none; C_N > 0 adds a sideslip-dependent yaw
    moment) and no rolling resistance (with lateral load transfer the outer wheels roll harder,
    a yaw moment toward the outside of the turn); ``rigid_tires``: tire vertical stiffness
    x100 (the roll-axis method takes rigid tires)."""
    car = car.replace(aero=car.aero.replace(side_force_coefficient=0.0,
                                            yaw_moment_coefficient=0.0))
    k = 100.0 if rigid_tires else 1.0
    f, r = car.front.tire, car.rear.tire
    return car.with_tires(
        f.replace(rolling_resistance=0.0, vertical_stiffness=k * f.vertical_stiffness),
        r.replace(rolling_resistance=0.0, vertical_stiffness=k * r.vertical_stiffness))


@pytest.mark.parametrize("name", PRESETS)
@pytest.mark.parametrize("speed", [15.0, 25.0])
def test_linear_range_yaw_rate_gain_matches_the_bicycle_model(name, speed):
    """Slides, Steady-State Yaw Velocity Gain: at 0.05 g the 14-dof car's steady yaw-rate gain
    r/delta equals the bicycle model's U/(L + K U^2) within 3 % on every preset (measured:
    within 1.2 %; armored-minibus, an oversteering car 12 m/s below its critical speed, too).

    Compared with the same physics: aerodynamic side force and rolling resistance off (with
    them on, the minibus's gain at 25 m/s is 9 % lower than the bicycle's: its outer wheels'
    extra rolling resistance gives -30 N m of yaw moment, amplified near the critical speed)."""
    car = _bicycle_physics(vd.load_vehicle(name))
    bike = vd.handling.Bicycle.from_vehicle(car)
    delta = 0.05 * GRAVITY / (speed * bike.yaw_rate_gain(speed))
    end = _steady(car, speed, delta * car.steering.ratio, duration=8.0).final()
    gain = end["yaw_rate"] / end["steer_front"]
    assert abs(end["lateral_acceleration"]) < 0.15 * GRAVITY
    assert gain == pytest.approx(bike.yaw_rate_gain(speed), rel=0.03)
    L = car.wheelbase
    cf, cr = car.axle_cornering_stiffness
    k_us = car.mass * (car.b / (L * cf) - car.a / (L * cr))
    assert gain == pytest.approx(speed / (L + k_us * speed**2), rel=0.03)


def test_thesis_sedan_yaw_rate_gain_at_35_m_per_s():
    """The default car up to 126 km/h, with all its physics (aerodynamics included): 3 %."""
    bike = vd.handling.Bicycle.from_vehicle(CAR)
    res = _steady(CAR, 35.0, math.radians(4.0))
    gain = res["yaw_rate"][-1] / res["steer_front"][-1]
    assert gain == pytest.approx(bike.yaw_rate_gain(35.0), rel=0.03)


def _cornering(car, ay_g=0.3, speed=25.0):
    bike = vd.handling.Bicycle.from_vehicle(car)
    delta = ay_g * GRAVITY / (speed * bike.yaw_rate_gain(speed))
    return _steady(car, speed, delta * car.steering.ratio, duration=8.0).final()


@pytest.mark.parametrize("name", PRESETS)
def test_steady_cornering_matches_the_roll_axis_method_with_rigid_tires(name):
    """Slides, Steady State Roll Angle and Dynamic Wheel Loads (vehdyn.roll), on every preset
    (independent suspensions, and the minibus's beam axles with springs 0.77 / 0.9 m apart on
    1.8 / 1.42 m tracks): at 0.3 g and with rigid tires, as the roll-axis method assumes, the
    suspension roll angle and each axle's lateral load transfer agree within 2 % (measured:
    within 0.4 %). This is the check of the spring force path: a spring at the spring track
    acts on its wheel through the motion ratio (independent) or the axle's moment balance
    (beam), so that the suspension's load transfer is K_phi phi / t."""
    car = _bicycle_physics(vd.load_vehicle(name), rigid_tires=True)
    end = _cornering(car)
    ay = end["lateral_acceleration"]
    assert ay == pytest.approx(0.3 * GRAVITY, rel=0.05)
    phi_ref = vd.roll.steady_state_roll_angle(car, ay)
    assert end["suspension_roll"] == pytest.approx(phi_ref, rel=0.02)
    dwf, dwr = vd.roll.lateral_load_transfer(car, ay)
    assert 0.5 * (end["fz_fr"] - end["fz_fl"]) == pytest.approx(dwf, rel=0.02)
    assert 0.5 * (end["fz_rr"] - end["fz_rl"]) == pytest.approx(dwr, rel=0.02)


@pytest.mark.parametrize("name", PRESETS)
def test_steady_cornering_roll_and_load_transfer_with_compliant_tires(name):
    """The same at 0.3 g with the presets' own tires, on every preset: roll and load transfer
    within 12 % of the roll-axis method. The method takes rigid tires; with compliant ones the
    axles roll on their tires too, the sprung weight's destabilising moment ``m_s g h' phi``
    acts on the body's whole roll and the suspension holds more: +1 to +2 % for the cars,
    +8 % roll and +11 % front load transfer for the tall, heavy minibus (measured).

    The body rolls outward (ISO: positive in a left turn) more than the suspension alone; the
    wheel loads sum to the weight less the aerodynamic lift."""
    car = vd.load_vehicle(name)
    end = _cornering(car)
    ay = end["lateral_acceleration"]
    phi_ref = vd.roll.steady_state_roll_angle(car, ay)
    assert end["suspension_roll"] == pytest.approx(phi_ref, rel=0.12)
    assert end["roll"] > end["suspension_roll"] > 0.0
    dwf, dwr = vd.roll.lateral_load_transfer(car, ay)
    assert 0.5 * (end["fz_fr"] - end["fz_fl"]) == pytest.approx(dwf, rel=0.12)
    assert 0.5 * (end["fz_rr"] - end["fz_rl"]) == pytest.approx(dwr, rel=0.12)
    lift = -end["aero_lift_force"]
    total = end["fz_fl"] + end["fz_fr"] + end["fz_rl"] + end["fz_rr"]
    assert total == pytest.approx(car.mass * GRAVITY + lift, rel=2e-3)


def test_lateral_acceleration_is_friction_limited_on_a_slippery_road():
    """On a road with adhesion factor 0.3 a large steer saturates the tires: |a_y| stays below
    0.3 mu g (Dugoff's resultant never exceeds mu Fz) and gets close to it."""
    mu_road = 0.3
    scn = Scenario(vehicle=CAR, speed=15.0, target_speed=15.0, duration=4.0,
                   steering=ramp_step(math.radians(120), 0.5, 0.5),
                   friction=uniform_friction(mu_road), limits=Limits(max_sideslip=1.2))
    res = simulate(scn)
    a_max = np.max(np.abs(res["lateral_acceleration"]))
    limit = mu_road * CAR.front.tire.mu * GRAVITY
    assert a_max < 1.05 * limit
    assert a_max > 0.8 * limit
    assert np.all(res["mu_fl"] == pytest.approx(mu_road))


def test_crosswind_from_the_left_pushes_the_car_right_with_the_aero_side_force():
    """Thesis, side-wind disturbance: a gust from the left gives a side force
    -q A C_Y beta_w (q and beta_w from the relative air speed) and a nose-right yaw; the car
    drifts to the right (negative Y) with the steering wheel held."""
    wind = Wind(gust_speed=15.0, direction=-math.pi / 2, x_start=50.0, x_end=150.0, x_ramp=10.0)
    res = simulate(Scenario(vehicle=CAR, speed=25.0, target_speed=25.0, duration=5.0,
                            wind=wind))
    row = res.at(4.0 if res.at(4.0)["x"] < 140.0 else 3.5)
    assert row["wind_speed"] == pytest.approx(15.0, rel=1e-6)
    ae = CAR.aero
    # wind (0, -15) m/s in earth axes, seen in vehicle axes: (-15 sin psi, -15 cos psi)
    ur = row["vx"] + 15.0 * math.sin(row["heading"])
    vr = row["vy"] + 15.0 * math.cos(row["heading"])
    beta_w = math.atan2(vr, abs(ur))
    q = 0.5 * ae.air_density * (ur**2 + vr**2)
    assert row["wind_side_force"] == pytest.approx(-q * ae.frontal_area *
                                                   ae.side_force_coefficient * beta_w, rel=0.02)
    assert row["wind_yaw_moment"] < 0.0
    assert res["y"][-1] < -0.5
    assert res["heading"][-1] < 0.0
    assert np.max(np.abs(res["wind_side_force"][res["x"] < 40.0])) < 1e-9


def test_split_mu_braking_yaws_toward_the_high_friction_side():
    """Split-mu braking without ABS: the larger brake forces on the dry (left) side yaw the
    car to the left (positive yaw) with the steering wheel held straight."""
    res = simulate(Scenario(vehicle=CAR, speed=25.0, duration=2.5,
                            brake_torque=ramp_step(1500.0, 0.2, 0.2),
                            friction=split_friction(1.0, 0.3)))
    assert res["heading"][-1] > math.radians(0.5)
    assert res["fx_fl"][-1] < res["fx_fr"][-1] < 0.0


def test_rollover_limit_stops_with_the_time_of_the_crossing():
    """SimulationError: with a roll limit of 1 deg the run stops at the instant the unlimited
    run first exceeds 1 deg, with the partial result attached."""
    scn = Scenario(vehicle=CAR, speed=25.0, target_speed=25.0, duration=4.0,
                   steering=ramp_step(math.radians(40), 0.5, 0.3), integrator="semi_implicit_euler")
    free = simulate(scn)
    lim = math.radians(1.0)
    t_cross = free.time[np.argmax(np.abs(free["roll"]) > lim)]
    with pytest.raises(vd.SimulationError) as err:
        simulate(scn.replace(limits=Limits(max_roll=lim)))
    e = err.value
    assert e.reason == "rollover"
    assert e.time == pytest.approx(t_cross, abs=0.011)
    assert e.result is not None and e.result.time[-1] <= e.time + 1e-9
    assert "roll" in str(e)


def test_spin_out_is_reported():
    """A sine with dwell far beyond the car's limit (360 deg steering wheel at 80 km/h) spins
    the open-loop car: SimulationError('spin_out') before the end of the run."""
    scn = Scenario(vehicle=CAR, speed=80 / 3.6, duration=6.0,
                   steering=sine_with_dwell(math.radians(360), 0.7, 0.5, 1.0))
    # the same run with the limits opened up: where it first crosses the default spin-out
    # thresholds is where the limited run must stop
    loose = Limits(max_sideslip=math.radians(179), max_yaw_rate=100.0,
                   max_roll=math.radians(89), max_two_wheel_lift_time=100.0,
                   max_lift_height=10.0)
    free = simulate(scn.replace(limits=loose))
    d = Limits()
    out = (((np.abs(free["sideslip"]) > d.max_sideslip) & (free["speed"] > d.sideslip_min_speed))
           | (np.abs(free["yaw_rate"]) > d.max_yaw_rate))
    assert out.any()
    t_cross = free.time[np.argmax(out)]
    with pytest.raises(vd.SimulationError) as err:
        simulate(scn)
    assert err.value.reason == "spin_out"
    assert err.value.time == pytest.approx(t_cross, abs=0.011)
    assert abs(err.value.result["sideslip"][-1]) > math.radians(20)


class _ConstantAFS:
    """A test controller: pass-through code 0 with a scripted steering wheel, packed as the
    contract asks (``pack(vehicle, dt) -> (cp, n_mem)``)."""

    def pack(self, vehicle, dt):
        return np.zeros(1), 0


def test_controller_hook_contract():
    """Contract of vehdyn.control.kernels: front road-wheel angle = out[OUT_SW]/ratio +
    out[OUT_AFS]; with a pass-through controller the run equals the run without one; with
    an AFS controller the result columns satisfy the same identity."""
    scn = Scenario(vehicle=CAR, speed=25.0, target_speed=25.0, duration=3.0,
                   steering=ramp_step(math.radians(30), 0.5, 0.2))
    a = simulate(scn)
    b = simulate(scn, controller=_ConstantAFS())
    assert np.array_equal(a["yaw_rate"], b["yaw_rate"])
    ratio = CAR.steering.ratio
    assert np.allclose(a["steer_front"], a["steering_wheel_angle"] / ratio, atol=1e-15)
    from vehdyn.control import PIDAFS, SteeringSystem

    c = simulate(scn, controller=SteeringSystem(afs=PIDAFS()))
    assert np.max(np.abs(c["afs_angle"])) > 1e-4
    assert np.allclose(c["steer_front"], c["steering_wheel_angle"] / ratio + c["afs_angle"],
                       atol=1e-12)


def test_ackermann_steers_the_inner_wheel_more():
    """Steering with Ackermann = 1: in a left turn the left (inner) wheel steers more, and the
    per-wheel angles put both wheels' axes through one turn centre on the rear-axle line,
    at the radius L / tan(delta) of the mean road-wheel angle."""
    car = CAR.replace(steering=CAR.steering.replace(ackermann=1.0))
    res = simulate(Scenario(vehicle=car, speed=10.0, duration=2.0,
                            steering=ramp_step(math.radians(90), 0.2, 0.3)))
    dl, dr = res["steer_fl"][-1], res["steer_fr"][-1]
    assert dl > dr > 0.0
    # the two front wheels' axes meet on the rear-axle line at R = L / tan(mean angle)
    radius = car.wheelbase / math.tan(res["steer_front"][-1])
    assert 0.5 * car.front.track + car.wheelbase / math.tan(dl) == pytest.approx(radius, rel=1e-6)
    assert -0.5 * car.front.track + car.wheelbase / math.tan(dr) == pytest.approx(radius, rel=1e-6)


@pytest.mark.parametrize("ackermann", [0.0, 1.0])
def test_low_speed_turning_follows_the_kinematic_limit(ackermann):
    """Slides, Low-Speed Turning: at 3 m/s the tires barely slip and the car follows the
    kinematic (Ackermann) path: yaw rate u tan(delta)/L within 3 % and sideslip
    atan(b tan(delta)/L) within 5 % at a 0.3 rad road-wheel angle."""
    car = CAR.replace(steering=CAR.steering.replace(ackermann=ackermann))
    res = simulate(Scenario(vehicle=car, speed=3.0, target_speed=3.0, duration=8.0,
                            steering=ramp_step(0.3 * car.steering.ratio, 0.5, 1.0)))
    end = res.final()
    d = end["steer_front"]
    L = car.wheelbase
    assert end["yaw_rate"] == pytest.approx(end["vx"] * math.tan(d) / L, rel=0.03)
    assert end["sideslip"] == pytest.approx(math.atan(car.b * math.tan(d) / L), rel=0.05)


def test_divergence_limit_and_bad_initial_state():
    """A velocity beyond ``Limits.max_speed`` stops the run ('divergence') at the crossing;
    a non-finite initial state is refused up front."""
    scn = Scenario(vehicle=CAR, speed=25.0, target_speed=40.0, duration=20.0,
                   limits=Limits(max_speed=30.0), integrator="semi_implicit_euler")
    with pytest.raises(vd.SimulationError) as err:
        simulate(scn)
    assert err.value.reason == "divergence"
    assert err.value.result["vx"][-1] == pytest.approx(30.0, abs=0.01)
    from vehdyn.full_vehicle import initial_state, pack_parameters

    s0 = initial_state(pack_parameters(CAR), 25.0)
    s0[3] = np.nan
    with pytest.raises(vd.ParameterError, match="state0"):
        simulate(scn, state0=s0)
