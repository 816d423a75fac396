"""Vertical dynamics of the 14-dof full vehicle against the linear ride models (vehdyn.ride)."""

from __future__ import annotations

import math

import numpy as np
import pytest

import vehdyn as vd
from vehdyn.conventions import GRAVITY
from vehdyn.full_vehicle import FullVehicle, Scenario, initial_state, simulate
from vehdyn.full_vehicle import layout as L
from vehdyn.road import CosineBump

CAR = vd.load_vehicle("thesis-sedan")


def _undamped(car):
    f, r = car.front, car.rear
    return car.replace(
        front=f.replace(damping=0.0, tire=f.tire.replace(vertical_damping=0.0)),
        rear=r.replace(damping=0.0, tire=r.tire.replace(vertical_damping=0.0)),
    )


def _vertical_modes(car):
    """Oscillation frequencies [Hz] of the linearised 14-dof model at rest, labelled by the
    dominant vertical coordinate of each eigenvector (bounce, pitch, roll, unsprung_xx)."""
    fv = FullVehicle(car)
    P, _, _ = fv.packed()
    jac = fv.linearise(initial_state(P, 0.0))
    ev, vec = np.linalg.eig(jac)
    a_s, b_s, _ = car.sprung_cg()
    coords = {"bounce": (L.S_Z, 1.0), "pitch": (L.S_THETA, 0.5 * (a_s + b_s)),
              "roll": (L.S_PHI, 0.5 * car.front.track)}
    coords.update({f"unsprung_{c}": (L.S_ZU + i, 1.0) for i, c in enumerate(L.CORNERS)})
    coords["lateral"] = (L.S_Y, 1.0)
    modes = {"wheel_hop": []}
    for k in np.flatnonzero(ev.imag > 1e-6):
        mag = {n: abs(vec[i, k]) * s for n, (i, s) in coords.items()}
        # lateral, yaw and tire-deflection modes (the transient slips act as springs at rest)
        mag["lateral"] = max(abs(vec[L.S_Y, k]), abs(vec[L.S_V, k]) / max(abs(ev[k]), 1e-9),
                             abs(vec[L.S_PSI, k]), *np.abs(vec[L.S_TANA:L.S_TANA + 4, k]))
        name = max(mag, key=mag.get)
        f = abs(ev[k]) / (2 * math.pi)
        if name.startswith("unsprung") and f < 30.0:
            modes["wheel_hop"].append(f)
        elif name != "lateral" and f < 30.0:
            modes[name] = f
    modes["wheel_hop"] = np.sort(modes["wheel_hop"])
    return modes


@pytest.mark.parametrize("name", vd.list_presets())
def test_vertical_modes_match_the_7dof_full_car(name):
    """Ride, Full Car 7 dof (thesis Table 2.1 model; vehdyn.ride.FullCar7): with the damping
    removed, the 14-dof model's bounce, pitch and four wheel-hop frequencies (eigenvalues of
    its Jacobian at rest; the wheel-hop modes of a symmetric car are near-degenerate, so the
    four are compared as a sorted set) agree within 5 %.

    Roll: the 14-dof sprung mass rolls about the roll axis, not about its CG, and feels the
    gravity term m_s g h' (slides, Steady State Roll Angle); the equivalent single-dof roll
    frequency from the 7-dof model's roll stiffness K (K = (2 pi f_7)^2 I_xx) is
    sqrt((K - m_s g h') / (I_xx + m_s h'^2)) / 2 pi, again within 5 %. On every preset: the
    minibus's beam axles (springs inboard, axle hop and tramp) included (measured: bounce and
    pitch within 0.01 %, wheel hop within 0.5 %, roll within 2.5 %).
    """
    car = _undamped(vd.load_vehicle(name))
    ours = _vertical_modes(car)
    ride = vd.ride.FullCar7.from_vehicle(car)
    fn = ride.natural_frequencies()
    names = ride.dominant_coordinates()
    ref = dict(zip(names, fn))
    for name in ("bounce", "pitch"):
        assert ours[name] == pytest.approx(ref[name], rel=0.05), name
    # (a symmetric car's hop modes may carry the same dominant name twice: count them all)
    hop = np.sort([f for n, f in zip(names, fn) if n.startswith("unsprung")])
    assert ours["wheel_hop"].size == 4
    assert ours["wheel_hop"] == pytest.approx(hop, rel=0.05)
    hp = vd.roll.sprung_cg_height_above_roll_axis(car)
    k_roll = (2 * math.pi * ref["roll"]) ** 2 * car.roll_inertia
    ms = car.sprung_mass
    f_roll = math.sqrt((k_roll - ms * GRAVITY * hp) / (car.roll_inertia + ms * hp**2)) / (
        2 * math.pi)
    assert ours["roll"] == pytest.approx(f_roll, rel=0.05)


def _fft_peak(t, x):
    x = (x - x.mean()) * np.hanning(x.size)
    n = 1 << 18
    spec = np.abs(np.fft.rfft(x, n))
    f = np.fft.rfftfreq(n, t[1] - t[0])
    k = int(np.argmax(spec[1:])) + 1
    return f[k]


def test_free_decay_bounce_and_wheel_hop_frequencies_from_the_response():
    """Free decay from an initial body displacement (and wheel displacement) of the undamped
    car: the FFT peaks of heave and of the front-left wheel motion are the 7-dof model's
    bounce and wheel-hop frequencies within 5 %, and the quarter car's (vehdyn.ride.QuarterCar,
    front corner) within 5 % too."""
    car = _undamped(CAR)
    scn = Scenario(vehicle=car, speed=0.0, duration=20.0)
    p, _, _ = FullVehicle(car).packed()
    s0 = initial_state(p, 0.0)
    s0[L.S_Z] = 0.02
    res = simulate(scn, state0=s0)
    s1 = initial_state(p, 0.0)
    s1[L.S_ZU] = 0.01
    res_w = simulate(scn.replace(duration=5.0), state0=s1)
    ride = dict(zip(vd.ride.FullCar7.from_vehicle(car).dominant_coordinates(),
                    vd.ride.FullCar7.from_vehicle(car).natural_frequencies()))
    f_bounce = _fft_peak(res.time, res["heave"])
    f_hop = _fft_peak(res_w.time, res_w["z_unsprung_fl"])
    assert f_bounce == pytest.approx(ride["bounce"], rel=0.05)
    assert f_hop == pytest.approx(ride["unsprung_fl"], rel=0.05)
    qc = vd.ride.QuarterCar.from_vehicle(car, "front", tire_damping=False)
    f_qc = np.sort(qc.natural_frequencies())
    assert f_bounce == pytest.approx(f_qc[0], rel=0.05)
    assert f_hop == pytest.approx(f_qc[1], rel=0.05)


def test_bump_reaches_the_rear_wheels_one_wheelbase_later():
    """Road input: a cosine bump across both tracks loads the front wheels when they reach it
    and the rear wheels L/U later (wheelbase filtering of the slides' half-car input)."""
    speed = 15.0
    bump = CosineBump(x0=20.0, height=0.03, length=0.6)
    res = simulate(Scenario(vehicle=CAR, speed=speed, target_speed=speed, duration=3.0,
                            road=bump, output_interval=0.001))
    t_f = res.time[np.argmax(res["fz_fl"])]
    t_r = res.time[np.argmax(res["fz_rl"])]
    assert t_f == pytest.approx((20.0 + 0.3 - CAR.a) / speed, abs=0.02)
    assert t_r - t_f == pytest.approx(CAR.wheelbase / speed, abs=0.01)
    assert np.max(res["road_height_fl"]) == pytest.approx(0.03, rel=0.01)


def test_wheel_lift_over_a_bump_and_the_lift_limit():
    """A 12 cm, 0.4 m bump under the left wheels at 25 m/s throws the front-left wheel off the
    road for a few tens of ms (no pulling force: its load is exactly 0 while airborne); a single
    brief lift is allowed, but with ``max_lift_height`` 1 cm the run stops with
    SimulationError('wheel_lift') when the gap first exceeds 1 cm."""
    from vehdyn.full_vehicle import Limits

    bump = CosineBump(x0=20.0, height=0.12, length=0.4, side="left")
    scn = Scenario(vehicle=CAR, speed=25.0, duration=2.0, road=bump, output_interval=0.001)
    res = simulate(scn)
    airborne = res["wheel_lift_fl"] > 0.0
    assert 0.01 < np.max(res["wheel_lift_fl"]) < 0.1
    assert np.all(res["fz_fl"][airborne] == 0.0)
    assert 0.005 < airborne.sum() * 0.001 < 0.2
    assert np.max(res["wheel_lift_fr"]) == 0.0
    t_cross = res.time[np.argmax(res["wheel_lift_fl"] > 0.01)]
    with pytest.raises(vd.SimulationError) as err:
        simulate(scn.replace(limits=Limits(max_lift_height=0.01)))
    assert err.value.reason == "wheel_lift"
    assert err.value.time == pytest.approx(t_cross, abs=0.002)
    assert "fl" in str(err.value)


def test_random_road_heave_acceleration_matches_the_7dof_rms_response():
    """Random vibration (slides, ride Part 2; ISO 8608): driving at 20 m/s over an ISO 8608
    class B road with identical left and right tracks, the rms body-heave acceleration of the
    14-dof time simulation agrees within 10 % with the 7-dof full car's frequency-domain rms
    response to the same PSD (vehdyn.ride.FullCar7.rms_response)."""
    speed = 20.0
    road = vd.road.RandomProfile.iso8608("B", length=1000.0, dx=0.05, seed=5,
                                         track_width=CAR.front.track)
    res = simulate(Scenario(vehicle=CAR, speed=speed, target_speed=speed, duration=45.0,
                            road=road, output_interval=0.005, integrator="semi_implicit_euler"))
    settled = res.time > 2.0
    rms_sim = float(np.std(res["vertical_acceleration"][settled]))
    ref = vd.ride.FullCar7.from_vehicle(CAR).rms_response(
        vd.road.iso8608_psd("B"), speed, outputs=["sprung_acceleration"], tracks="same")
    assert rms_sim == pytest.approx(ref["sprung_acceleration"], rel=0.10)
    assert np.max(np.abs(res["roll"])) < 1e-9  # identical tracks: no roll excitation
