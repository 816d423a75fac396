"""Every tire model reachable from a vehicle file runs inside the 14-dof step loop.

The step loop hands each model its parameters as a data pointer (the Dugoff and linear
kernels inlined, the others through an array view of it). Reference: the model's own numpy
``forces()`` evaluated at the wheel load, slip angle, slip ratio and friction the loop
reports for the same instant. They must agree to round-off for every model, on both axles.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

import vehdyn as vd
from vehdyn.full_vehicle import Scenario, simulate
from vehdyn.maneuvers import ramp_step
from vehdyn.tires import from_spec
from vehdyn.tires.magic_formula import example_tir_path

CORNERS = ("fl", "fr", "rl", "rr")


def _vehicle(model: str):
    car = vd.load_vehicle("thesis-sedan")
    kw = {"model": model, "friction_reduction": 0.0}
    if model == "tir":
        kw["tir_file"] = str(example_tir_path())
    return car.with_tires(car.front.tire.replace(**kw), car.rear.tire.replace(**kw))


@pytest.mark.parametrize("model", ["linear", "dugoff", "mf87", "brush", "tir"])
def test_loop_forces_equal_the_models_own_forces(model):
    """A 1.5 s ramp step of 60 deg at the steering wheel at 20 m/s (about 0.5 g): the
    longitudinal and lateral forces of each corner at every output row equal
    ``from_spec(tire).forces(fz, alpha, kappa, gamma, speed, mu_scale)`` within 1e-9
    relative, at the camber the loop reports (the body's roll: the wheels lean with it)."""
    car = _vehicle(model)
    scn = Scenario(vehicle=car, duration=1.5, dt=1e-3, output_interval=0.05, speed=20.0,
                   target_speed=20.0, steering=ramp_step(math.radians(60.0), 0.2))
    res = simulate(scn)
    assert np.max(np.abs(res["lateral_acceleration"])) > 2.0  # the tires do work
    for c, axle, side in zip(CORNERS, (car.front, car.front, car.rear, car.rear),
                             ("left", "right", "left", "right")):
        tire = from_spec(axle.tire).mounted(side)  # a LEFT .tir file mirrored on the right
        fz = np.asarray(res[f"fz_{c}"])
        alpha = np.asarray(res[f"slip_angle_{c}"])
        kappa = np.asarray(res[f"slip_ratio_{c}"])
        mu = np.asarray(res[f"mu_{c}"])
        gamma = np.asarray(res[f"camber_{c}"])
        speed = np.asarray(res["speed"])
        ref_fx, ref_fy = [], []
        for k in range(fz.size):
            f = tire.forces(fz[k], alpha[k], kappa[k], gamma[k], speed[k], mu_scale=mu[k])
            ref_fx.append(float(f.fx))
            ref_fy.append(float(f.fy))
        scale = 1.0 + np.abs(ref_fy) + np.abs(ref_fx)
        np.testing.assert_array_less(np.abs(np.asarray(res[f"fy_{c}"]) - ref_fy), 1e-9 * scale)
        np.testing.assert_array_less(np.abs(np.asarray(res[f"fx_{c}"]) - ref_fx), 1e-9 * scale)
        assert np.max(np.abs(ref_fy)) > 500.0
        # thesis-sedan's wheels lean with the body (camber gain 0): gamma = roll
        np.testing.assert_allclose(gamma, res["roll"], rtol=0, atol=1e-12)


def test_tir_car_driven_straight_does_not_drift():
    """Issue 11: the shipped MF 6.1 file describes a LEFT tire (TYRESIDE) whose offsets give
    -143 N of side force at zero slip; unmirrored on the right wheels, a car steered straight
    drifted (0.2 deg of heading, 3 cm in 5 s at 25 m/s). Mounted by side, the right tires are
    mirrored: each axle's side forces cancel and the car does not drift beyond 1 mm in 5 s."""
    car = _vehicle("tir")
    res = simulate(Scenario(vehicle=car, duration=5.0, speed=25.0, target_speed=25.0))
    assert np.max(np.abs(res.array("y"))) < 1e-3
    assert abs(res.array("heading")[-1]) < 1e-5
    for left, right in (("fl", "fr"), ("rl", "rr")):
        fl, fr = res.array(f"fy_{left}")[-1], res.array(f"fy_{right}")[-1]
        assert abs(fl) > 50.0  # the file's own offsets (ply steer, conicity)
        assert fr == pytest.approx(-fl, rel=1e-9)
