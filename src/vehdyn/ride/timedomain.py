"""Time-domain response of the linear ride models (a mixin of
:class:`vehdyn.ride.base.LinearRideModel`): driving over a road profile at constant speed."""

from __future__ import annotations

import math

import numpy as np
import scipy.linalg as sla

from ..errors import ParameterError, check_finite, check_positive
from ._lti import (
    MAX_STEPS,
    _names,
    _road_label,
    _road_start,
    lti_run,
)


class TimeResponse:
    """Time-domain methods of :class:`~vehdyn.ride.base.LinearRideModel`."""

    # -- time simulation -------------------------------------------------------------------
    def simulate(self, road, speed: float, *, t_end: float | None = None,
                 distance: float | None = None, dt: float = 1e-3, x_start: float | None = None,
                 outputs=None, y_offset: float = 0.0):
        """Drive over a road profile at constant speed (slides CH 7 Part 2, "Random Road
        Profile Input in Time Domain"; exact discretisation, one compiled loop).

        Each input i samples the road at ``X = x_front - input_x[i]``, ``Y = y_offset +
        input_y[i]``. The road between samples is linear (its velocity constant over each
        step), which the exact discretisation ``expm`` of the velocity-input state space
        integrates without further error. The model starts at rest on the road (quasi-static
        position).

        Parameters
        ----------
        road : vehdyn.road.RoadProfile
            Any profile with ``height(x, y)`` [m] and ``describe()``.
        speed : float
            Speed [m/s], > 0.
        t_end, distance : float
            Duration [s] or distance [m] (one of them); at most 5e7 steps.
        dt : float
            Time step [s], 0 < dt <= t_end.
        x_start : float, optional
            Front-axle X at t = 0 [m] (default: the profile's start plus the largest input
            offset, so that every wheel is on the road).
        outputs : sequence of str, optional
            Output names (default: every output).
        y_offset : float
            Lateral offset of the vehicle centre line [m] (ISO y left).

        Returns
        -------
        vehdyn.sim.result.SimResult
            Columns: the outputs, the road height under each input (``road`` or
            ``road_<input>``) [m] and the front-axle position ``x`` [m]; units in the metadata.

        Raises
        ------
        vehdyn.SimulationError
            ``"nan"`` with the time, when the state becomes non-finite.
        """
        from ..sim.result import SimResult

        v = check_positive("speed", speed)
        h = check_positive("dt", dt)
        if not (callable(getattr(road, "height", None)) and callable(getattr(road, "describe",
                                                                              None))):
            raise ParameterError("road", type(road).__name__, "must be a road profile with "
                                 "height(x, y) and describe() (see vehdyn.road)")
        if t_end is None:
            if distance is None:
                raise ParameterError("t_end", None, "give t_end [s] or distance [m]")
            t_end = check_positive("distance", distance) / v
        t_end = check_positive("t_end", t_end)
        if h > t_end:
            raise ParameterError("dt", dt, f"must be <= t_end ({t_end:g} s)")
        if t_end / h > MAX_STEPS:
            raise ParameterError("t_end", t_end, f"gives {t_end / h:.3g} steps of dt = {h:g} s;"
                                 f" at most {MAX_STEPS:.0e} (raise dt or split the run)")
        nt = int(math.floor(t_end / h + 1e-9)) + 1
        t = h * np.arange(nt)
        x0 = (_road_start(road) + float(self.input_x.max()) if x_start is None
              else check_finite("x_start", x_start))
        check_finite("y_offset", y_offset)
        xf = x0 + v * t
        p = len(self.inputs)
        u = np.empty((nt, p))
        for i in range(p):
            u[:, i] = road.height(xf - self.input_x[i], y_offset + self.input_y[i])
        vel = np.zeros((nt, p))
        vel[:-1] = np.diff(u, axis=0) / h
        vel[-1] = vel[-2] if nt > 1 else 0.0
        names = list(self.output_names if outputs is None else _names(outputs))
        a, b, _ = self._velocity_state()
        c, dv, ru = self._velocity_outputs(names)
        nx = a.shape[0]
        big = np.zeros((nx + p, nx + p))
        big[:nx, :nx] = a * h
        big[:nx, nx:] = b * h
        eb = sla.expm(big)
        ad = np.ascontiguousarray(eb[:nx, :nx])
        bd = np.ascontiguousarray(eb[:nx, nx:])
        y = lti_run(ad, bd, np.ascontiguousarray(c), np.ascontiguousarray(dv),
                    np.ascontiguousarray(ru), np.ascontiguousarray(vel), np.ascontiguousarray(u),
                    np.zeros(nx))
        if y.shape[0] < nt or not np.all(np.isfinite(y)):
            from ..errors import SimulationError

            k = min(y.shape[0], nt) - 1
            raise SimulationError("nan", float(t[k]), f"{self.name}: non-finite state (check the "
                                  "road heights and parameters)")
        data = {nm: y[:, i] for i, nm in enumerate(names)}
        units = {nm: self.output_unit(nm) for nm in names}
        for i, nm in enumerate(self.inputs):
            data[_road_label(nm)] = u[:, i]
            units[_road_label(nm)] = "m"
        data["x"] = xf
        units["x"] = "m"
        meta = {"model": self.name, "speed": v, "dt": h, "road": road.describe(),
                "parameters": self.describe()}
        return SimResult(t, data, units, meta)

