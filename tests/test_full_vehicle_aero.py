"""Aerodynamic forces and moments of the 14-dof full vehicle against static balances.

The side force and the drag act at the centre of pressure's height ``h_cp``
(``Aero.pressure_centre_height``): a side wind rolls the body and moves load to the lee wheels,
drag at height unloads the front axle. Checked against the statics of the whole car (moments
about the ground line, independent of how the model passes the forces through) and against
the sprung mass's roll balance about the roll axis.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

import vehdyn as vd
from vehdyn.conventions import GRAVITY
from vehdyn.full_vehicle import Scenario, Wind, simulate
from vehdyn.full_vehicle import layout as L

CAR = vd.load_vehicle("thesis-sedan")


def _parked_in_wind(car, speed=15.0, duration=6.0):
    """The car at rest, brakes off, in a steady wind blowing toward -Y (from the left)."""
    scn = Scenario(vehicle=car, speed=0.0, duration=duration,
                   wind=Wind(speed=speed, direction=-0.5 * math.pi))
    return simulate(scn).final()


@pytest.mark.parametrize("h_cp", [0.3, 0.55, 1.0])
@pytest.mark.parametrize("inclined", [False, True])
def test_side_wind_at_rest_static_balance(h_cp, inclined):
    """At rest in a 15 m/s side wind the tires hold the car: their lateral forces balance the
    aerodynamic side force, the wheel loads balance its overturning moment about the ground,
    ``sum y_i Fz_i = h_cp F_y - m_s g h' sin(phi)`` (the sprung CG moves downwind as the body
    rolls), and the springs and bars hold the moment about the roll axis,
    ``sum_axles K_j (phi - phi_axle,j) = -(h_cp - h_ra) F_y + m_s g h' sin(phi)``; all within
    1 % with a level roll axis (both roll centres 0.1 m high).

    With thesis-sedan's own roll centres (0.08 / 0.12 m: an inclined roll axis) the overturning
    balance holds within 4 %: the roll-axis model takes the lateral forces at each axle's roll
    centre and the side force's arm to the axis height under the sprung CG, exact only when the
    force distribution follows the sprung mass's (here the centre of pressure is 0.75 m ahead
    of the CG)."""
    car = CAR.replace(aero=CAR.aero.replace(pressure_centre_height=h_cp))
    if not inclined:
        car = car.replace(front=car.front.replace(roll_centre_height=0.1),
                          rear=car.rear.replace(roll_centre_height=0.1))
    end = _parked_in_wind(car)
    fy_a = end["wind_side_force"]
    assert fy_a < -200.0  # toward -Y, downwind
    fy_tires = sum(end[f"fy_{c}"] for c in L.CORNERS)
    assert fy_tires == pytest.approx(-fy_a, rel=0.01)
    P = vd.full_vehicle.pack_parameters(car)
    hp, h_ra, ms = float(P["roll_arm"]), float(P["roll_axis_height"]), car.sprung_mass
    phi = end["roll"]
    assert phi > 0.0  # leans downwind (ISO roll: right side down)
    y = np.asarray(P["wheel_y"])
    m_ground = sum(yi * end[f"fz_{c}"] for yi, c in zip(y, L.CORNERS))
    assert m_ground == pytest.approx(h_cp * fy_a - ms * GRAVITY * hp * math.sin(phi),
                                     rel=0.04 if inclined else 0.01)
    k_f, k_r = car.front.roll_stiffness, car.rear.roll_stiffness
    phi_af = (end["z_unsprung_fl"] - end["z_unsprung_fr"]) / car.front.track
    phi_ar = (end["z_unsprung_rl"] - end["z_unsprung_rr"]) / car.rear.track
    m_susp = k_f * (phi - phi_af) + k_r * (phi - phi_ar)
    m_load = -(h_cp - h_ra) * fy_a + ms * GRAVITY * hp * math.sin(phi)
    assert m_susp == pytest.approx(m_load, rel=0.01)
    assert end["aero_roll_moment"] == pytest.approx(-(h_cp - h_ra) * fy_a, rel=1e-3)


def test_side_wind_roll_grows_with_the_centre_of_pressure_height():
    """A centre of pressure at the roll axis rolls the body only through the lee shift of the
    weight; higher, it rolls it further (the moment arm ``h_cp - h_ra``)."""
    P = vd.full_vehicle.pack_parameters(CAR)
    h_ra = float(P["roll_axis_height"])
    rolls = []
    for h in (h_ra, 0.6, 1.0):
        car = CAR.replace(aero=CAR.aero.replace(pressure_centre_height=h))
        rolls.append(_parked_in_wind(car)["suspension_roll"])
    assert abs(rolls[0]) < 1e-4
    assert 0.0 < rolls[1] < rolls[2]


def test_drag_at_height_unloads_the_front_axle():
    """Driving straight at 30 m/s, drag ``F_x < 0`` at ``h_cp`` above the ground changes the
    front axle load by ``h_cp F_x / L`` against the same drag at ground level (moments about
    the rear contact line; the drive force acts at the ground), within 1 %."""
    loads = {}
    for h in (0.0, 1.2):
        car = CAR.replace(aero=CAR.aero.replace(pressure_centre_height=h, lift_coefficient=0.0))
        scn = Scenario(vehicle=car, speed=30.0, target_speed=30.0, duration=4.0)
        end = simulate(scn).final()
        loads[h] = (end["fz_fl"] + end["fz_fr"], end["aero_drag_force"], end["pitch"])
    drag = loads[1.2][1]
    assert drag < -300.0
    assert loads[1.2][0] - loads[0.0][0] == pytest.approx(1.2 * drag / CAR.wheelbase, rel=0.01)
    assert loads[1.2][2] < loads[0.0][2]  # nose up (ISO pitch: nose down positive)
