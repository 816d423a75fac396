"""A study case as a 14-dof full-vehicle run (:func:`vehdyn.full_vehicle.simulate`)."""

from __future__ import annotations

import numpy as np

from ..sim.result import SimResult

__all__ = ["scenario_for", "simulate_case"]


def scenario_for(study, case):
    """The :class:`vehdyn.full_vehicle.Scenario` of a case.

    The speed-holding driver keeps the case's speed (except when the case brakes: then the
    scripted brake torque acts and no drive torque); the steering-wheel angle of the
    open-loop driver is the case's held angle; the gust is the full vehicle's
    :class:`~vehdyn.full_vehicle.Wind` windowed along X with cosine ramps.
    """
    from ..full_vehicle import Scenario, Wind
    from ..maneuvers import ramp_step
    from ..road.friction import friction_from_dict

    wind = None
    if case.wind is not None:
        w = case.wind
        wind = Wind(speed=w.base, gust_speed=w.speed, direction=w.direction, x_start=w.x_start,
                    x_end=w.x_end, x_ramp=w.ramp, ramp_shape="cosine")
    friction = None if case.friction is None else friction_from_dict(case.friction,
                                                                       source=study.source)
    brake = None
    target = case.speed
    if case.braking is not None:
        b = case.braking
        brake = ramp_step(b.torque, t0=b.start, rise_time=max(b.ramp, 1e-3))
        target = None
    return Scenario(vehicle=study.vehicle, duration=case.duration, dt=study.dt,
                    output_interval=study.sample_time, speed=case.speed, target_speed=target,
                    steering=case.steering_wheel, brake_torque=brake, friction=friction,
                    wind=wind, name=case.name, description=case.description,
                    source=study.source)


def simulate_case(study, case, system) -> SimResult:
    """Run one case with one steering system on the full vehicle.

    Adds the column ``mu_front`` [-], the mean adhesion under the two front wheels (what the
    controller measured), to the full vehicle's result.
    """
    from ..full_vehicle import simulate

    res = simulate(scenario_for(study, case), controller=system)
    if "mu_front" in res:
        return res
    # the result's block and the new column in one array (a copy of the rows at once, not
    # column by column)
    block = res.frame.to_numpy(dtype=np.float64)
    values = np.empty((block.shape[0], block.shape[1] + 1))
    values[:, :-1] = block
    values[:, -1] = (0.5 * (res.array("mu_fl") + res.array("mu_fr")) if "mu_fl" in res
                     else 1.0)
    units = dict(res.units)
    units.pop("time", None)
    units["mu_front"] = "-"
    meta = dict(res.meta)
    meta["steering"] = system.describe()
    return SimResult.from_array(res.time, values, [*res.columns, "mu_front"], units, meta)
