"""Camber thrust in the 14-dof model against the steady-state bicycle with camber (issue 11).

Every shipped car on linear tires (``Fy = -C_alpha alpha - C_gamma gamma``, ISO-W: the tire
pushes toward the side its top leans to) with camber stiffness on the front tires only. In a
steady turn the front slip angles must supply the camber thrust as well, so the steer angle
grows by ``C_gamma gamma_f / C_alpha`` (per tire, ``gamma_f`` the mean front inclination):
the understeer gradient grows by ``dK = (C_gamma / C_alpha) gamma_f / a_y`` (Gillespie,
*Fundamentals of Vehicle Dynamics*, ch. 6, "camber thrust"; the slides' bicycle model with the
camber term). Reference: the car's own understeer gradient ``K`` measured without camber
stiffness, its front inclination gradient measured with it, and the closed form
``a_y = delta / (L / U^2 + K + dK)`` for the lateral acceleration at the same steer angle.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

import vehdyn as vd
from vehdyn.full_vehicle import Scenario, simulate
from vehdyn.maneuvers import ramp_step
from vehdyn.tires import from_spec

U = 20.0


def _car(base, c_gamma):
    front = base.front.tire.replace(model="linear", camber_stiffness=c_gamma)
    rear = base.rear.tire.replace(model="linear", camber_stiffness=0.0)
    return base.with_tires(front, rear)


def _steady(car, sw_deg):
    res = simulate(Scenario(vehicle=car, duration=8.0, speed=U, target_speed=U,
                            steering=ramp_step(math.radians(sw_deg), 0.5)))
    return {k: float(res.array(k)[-1]) for k in (
        "lateral_acceleration", "steer_front", "camber_fl", "camber_fr", "yaw_rate",
        "fy_fl", "slip_angle_fl")}


@pytest.mark.parametrize("name", vd.list_presets())
def test_front_camber_thrust_adds_the_closed_form_understeer(name):
    base = vd.load_vehicle(name)
    c_alpha = from_spec(_car(base, 0.0).front.tire).cornering_stiffness(4000.0)  # linear
    c_gamma = 0.3 * c_alpha
    # the steering-wheel angle for about 2 m/s^2 by the neutral-steer bicycle (ratio of the car)
    sw = math.degrees(2.0 * (base.a + base.b) / U ** 2) * base.steering.ratio
    a = _steady(_car(base, 0.0), sw)
    b = _steady(_car(base, c_gamma), sw)
    length = base.a + base.b
    delta = a["steer_front"]
    assert b["steer_front"] == delta and 1.0 < a["lateral_acceleration"] < 4.0
    K = (delta - length * a["lateral_acceleration"] / U ** 2) / a["lateral_acceleration"]
    gamma_f = 0.5 * (b["camber_fl"] + b["camber_fr"])
    assert gamma_f > 0.0  # left turn: the body rolls right, the wheels' tops lean right
    dK = c_gamma / c_alpha * gamma_f / b["lateral_acceleration"]
    ay = delta / (length / U ** 2 + K + dK)
    # measured: within 0.15 % on every preset (me513-4ws; the transient not quite over at 8 s)
    assert b["lateral_acceleration"] == pytest.approx(ay, rel=3e-3)
    assert b["lateral_acceleration"] < 0.95 * a["lateral_acceleration"]  # camber outward
    # and at the wheel: the linear tire's own law at the loop's slip angle and camber
    fy = -c_alpha * b["slip_angle_fl"] - c_gamma * b["camber_fl"]
    assert b["fy_fl"] == pytest.approx(fy, rel=1e-12)
    assert np.isfinite(b["yaw_rate"])
