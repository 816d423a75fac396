"""Nonlinear single-track train: large articulation, nonlinear tires, braking with wheel lock.

The equations are in :mod:`vehdyn.articulated.kernel` (compiled, fixed-step RK4, no Python
call per step). :class:`NonlinearTrain` packs a :class:`~vehdyn.articulated.Combination` once,
samples the inputs and assembles a :class:`vehdyn.SimResult`.

Inputs: the front road-wheel angle, a prescribed longitudinal slip per axle (braking: ``0``
free rolling, ``-1`` a locked wheel, the ISO-W ``kappa``), a drive force at the driven axles
(open loop and/or a PI speed hold) and the road friction factor. The run stops with
:class:`vehdyn.SimulationError` when an articulation angle passes 90 deg (jackknife or trailer
swing, named by which unit left the hitch's course) or a state becomes non-finite; it ends
normally when the first unit's speed falls below ``min_speed`` (a braking run that came to
rest).
"""

from __future__ import annotations

import math

import numpy as np

from ..conventions import GRAVITY
from ..errors import ParameterError, SimulationError, check_positive
from . import kernel as kn
from .combination import Combination

__all__ = ["NonlinearTrain"]


def _wrap(a):
    return (a + np.pi) % (2.0 * np.pi) - np.pi


class NonlinearTrain:
    """The nonlinear single-track model of a :class:`Combination` (see the module docstring).

    Parameters
    ----------
    combination : Combination
        Tires from each axle's TireSpec (:meth:`TrainAxle.tire_spec`) through
        :func:`vehdyn.tires.from_spec`, so any vehdyn tire model.
    mu_scale : float
        Road friction relative to the tire data (1 dry, ~0.5 wet, ~0.1-0.2 ice).
    speed_gains : (float, float)
        PI gains ``(kp [1/s], ki [1/s^2])`` of the speed hold, per unit of the total mass.
    min_speed : float
        A run ends when the forward speed falls below this [m/s].
    max_articulation : float
        Validity limit of every articulation angle [rad] (pi/2).

    Attributes
    ----------
    tire_family : int
        The compiled loop the runs use (:func:`vehdyn.articulated.kernel.tire_family`):
        ``kernel.FAMILY_PLAIN`` when every axle carries a small model (linear, Dugoff, brush:
        inlined, fast-math), else ``kernel.FAMILY_GENERIC`` (any model; the reference loop,
        to which it may be set for a check: the same results to round-off, slower).
    """

    def __init__(self, combination: Combination, *, mu_scale: float = 1.0,
                 speed_gains=(2.0, 0.5), min_speed: float = 1.0,
                 max_articulation: float = 0.5 * np.pi) -> None:
        from ..tires import from_spec

        if not isinstance(combination, Combination):
            raise ParameterError("combination", type(combination).__name__,
                                 "must be a vehdyn.articulated.Combination")
        self.combination = comb = combination
        self.mu_scale = check_positive("mu_scale", mu_scale)
        try:
            kp, ki = speed_gains
        except (TypeError, ValueError):
            raise ParameterError("speed_gains", speed_gains,
                                 "a pair (kp [1/s], ki [1/s^2])") from None
        self.speed_gains = (check_positive("speed_gains[0]", kp),
                            check_positive("speed_gains[1]", ki, allow_zero=True))
        self.min_speed = check_positive("min_speed", min_speed)
        self.max_articulation = check_positive("max_articulation", max_articulation)
        if self.max_articulation > np.pi:
            raise ParameterError("max_articulation", max_articulation, "must be <= pi rad")
        n = comb.n_units
        units = comb.units
        G = comb.unit_geometry()
        masses = np.array([u.mass for u in units])
        self._G = G
        self._S = (masses[:, None] * G).sum(axis=0)
        self._P = (G.T * masses) @ G
        up = np.zeros((n, 9))
        loads = comb.static_axle_loads()
        for i, u in enumerate(units):
            xs = u.x
            rear = xs[xs <= 0] if i == 0 else xs
            up[i] = [u.mass, u.yaw_inertia, 0.0 if i == 0 else u.hitch_front,
                     u.hitch_rear or 0.0, u.cg_height, u.hitch_front_height,
                     u.hitch_rear_height, rear.mean(), rear.size]
        self._up = up
        aunit, ax, asr, antire, acode, params, adrive, agroup, names, lds = ([] for _ in range(10))
        self.tire_models = []
        driven = [(i, k) for i, u in enumerate(units) for k, a in enumerate(u.axles) if a.driven]
        if not driven:  # no drive axle marked: the first unit's rear axles
            driven = [(0, k) for k, a in enumerate(units[0].axles) if a.x <= 0]
        xs0 = units[0].x
        n_front = int(np.sum(xs0 > 0))
        for i, u in enumerate(units):
            for k, a in enumerate(u.axles):
                model = from_spec(a.tire_spec())
                self.tire_models.append(model)
                code, pars = model.kernel()
                aunit.append(i)
                ax.append(a.x)
                asr.append(a.steer_ratio)
                antire.append(float(a.tires))
                acode.append(int(code))
                params.append(np.asarray(pars, dtype=float))
                adrive.append(1.0 / len(driven) if (i, k) in driven else 0.0)
                if i == 0 and a.x > 0:
                    agroup.append(-n_front)
                else:
                    agroup.append(i * 1000 + (int(np.sum(xs0 <= 0)) if i == 0 else len(u.axles)))
                names.append(f"{u.name}.{a.name}" if a.name != "axle" else f"{u.name}.axle{k + 1}")
                lds.append(loads[i][k])
        width = max(p.size for p in params)
        tp2 = np.zeros((len(params), width))
        for j, pr in enumerate(params):
            tp2[j, :pr.size] = pr
        self._tp2 = tp2
        self._axt = np.column_stack([np.array(aunit, float), ax, asr, antire,
                                     np.array(acode, float), adrive, np.array(agroup, float)])
        self._loads0 = np.array(lds, dtype=float)
        self.tire_family = kn.tire_family(acode)
        self.axle_names = tuple(names)
        xF = float(xs0[xs0 > 0].mean())
        scalars = np.array([comb.total_mass, GRAVITY, self.mu_scale, self.speed_gains[0],
                            self.speed_gains[1], self.min_speed, self.max_articulation, xF])
        Pm = self._P - np.outer(self._S, self._S) / masses.sum()
        self._par = kn.pack_parameters(scalars, up, G, self._S, self._P, Pm)
        self._ucol = np.ascontiguousarray(up.T)

    @property
    def n_units(self) -> int:
        """Number of units of the train."""
        return self.combination.n_units

    def linearised(self):
        """The :class:`~vehdyn.articulated.LinearTrain` of the same combination (tire slopes at
        the static loads)."""
        from .linear_train import LinearTrain

        return LinearTrain(self.combination)

    # -- inputs -----------------------------------------------------------------------------
    def _axle_index(self, key) -> int:
        if isinstance(key, (int, np.integer)) and not isinstance(key, bool):
            if 0 <= key < len(self.axle_names):
                return int(key)
        elif isinstance(key, str) and key in self.axle_names:
            return self.axle_names.index(key)
        raise ParameterError("brake_slip", key,
                             f"axle keys must be indices 0..{len(self.axle_names) - 1} or names "
                             f"{list(self.axle_names)}")

    def _slips(self, brake_slip, th):
        from ..maneuvers.base import evaluate

        kap = np.zeros((len(self.axle_names), th.size))
        if brake_slip is None:
            return kap
        if not isinstance(brake_slip, dict):
            raise ParameterError("brake_slip", type(brake_slip).__name__,
                                 "must be a dict {axle index or name: slip input}")
        for key, val in brake_slip.items():
            j = self._axle_index(key)
            s = evaluate(val, th, f"brake_slip[{key!r}]", None)
            if np.any(s < -1.0) or np.any(s > 1.0):
                raise ParameterError(f"brake_slip[{key!r}]", float(s.min()),
                                     "longitudinal slip must lie in [-1, 1] (-1: locked wheel)")
            kap[j] = s
        return kap

    # -- run --------------------------------------------------------------------------------
    def simulate(self, speed, steer=0.0, t_end: float = 10.0, dt: float = 0.001, *,
                 brake_slip=None, speed_target="hold", drive_force=0.0, articulation0=None):
        """Integrate from straight running at ``speed`` [m/s] (RK4, fixed step ``dt``).

        Parameters
        ----------
        steer : TimeInput, callable or float
            Front road-wheel angle [rad] (each axle turns by its ``steer_ratio`` times it).
        brake_slip : dict, optional
            ``{axle index or name: slip}``: prescribed longitudinal slip of that axle's tires
            (TimeInput, callable or number in [-1, 1]; ``-1`` locks the wheels). Names are
            :attr:`axle_names` (``"tractor.rear"``).
        speed_target : "hold", None, TimeInput, callable or float
            Target of the PI speed hold (``"hold"``: the initial speed; None: off).
        drive_force : TimeInput, callable or float
            Open-loop drive force at the driven axles [N].
        articulation0 : array_like, optional
            Initial articulation angles [rad] (at rest relative to each other).

        Returns
        -------
        vehdyn.SimResult
            ``speed``, ``lateral_velocity``, per unit ``yaw_rate{i}``, ``heading{i}``,
            ``x{i}``, ``y{i}`` (CG), ``lateral_acceleration{i}`` and
            ``longitudinal_acceleration{i}`` (its CG, in its own axes), ``articulation{k}``,
            per axle ``slip_angle_{j}``, ``fx_{j}``, ``fy_{j}`` (wheel frame) and ``fz_{j}``,
            ``drive_force`` and ``steer``. Meta ``axle_names``, ``stopped`` (time at which the
            speed fell below ``min_speed``, or None).
        """
        t, args = self._kernel_inputs(speed, steer, t_end, dt, brake_slip, speed_target,
                                      drive_force, articulation0)
        Y, AUX, ACC, status, last, which = kn.run_train(*args, self.tire_family)
        m = last + 1
        res = self._result(t[:m], Y[:m], AUX[:m], ACC[:m], dt, status)
        if status == kn.ARTICULATION:
            raise self._articulation_error(res, Y[last], which, float(t[last]))
        if status == kn.NOT_FINITE:
            raise SimulationError("nan", float(t[last]), "a state became NaN or infinite", res)
        return res

    def _kernel_inputs(self, speed, steer, t_end, dt, brake_slip, speed_target, drive_force,
                       articulation0):
        """The output times and the arguments of :func:`vehdyn.articulated.kernel.run_train`
        (before the tire family) for :meth:`simulate`'s inputs, checked."""
        from ..handling.lti import time_grid
        from ..maneuvers.base import evaluate

        if isinstance(speed, str):
            from ..units import to_si

            speed = to_si(speed, "m/s", field="speed")
        U0 = check_positive("speed", speed)
        if U0 < self.min_speed:
            raise ParameterError("speed", speed, f"must be >= min_speed ({self.min_speed} m/s)")
        t = time_grid(t_end, dt)
        N = t.size - 1
        th = np.arange(2 * N + 1) * (dt / 2)
        d = np.ascontiguousarray(evaluate(steer, th, "steer", "rad"))
        if np.max(np.abs(d)) > 0.5 * np.pi:
            raise ParameterError("steer", float(np.max(np.abs(d))), "must stay within +-pi/2")
        if isinstance(speed_target, str) and speed_target == "hold":
            ur = np.full(th.shape, U0)
        elif speed_target is None:
            ur = np.full(th.shape, np.nan)
        else:
            ur = np.ascontiguousarray(evaluate(speed_target, th, "speed_target", "m/s"))
        fd = np.ascontiguousarray(evaluate(drive_force, th, "drive_force", "N"))
        kap = self._slips(brake_slip, th)
        n = self.n_units
        y0 = np.zeros(2 * n + 5)
        y0[0] = U0
        if articulation0 is not None:
            a0 = np.atleast_1d(np.asarray(articulation0, dtype=float))
            if a0.shape != (n - 1,) or not np.all(np.isfinite(a0)) or np.any(
                    np.abs(a0) >= self.max_articulation):
                raise ParameterError("articulation0", articulation0,
                                     f"must be {n - 1} finite angles below the limit [rad]")
            y0[n + 2:2 * n + 1] = a0
        return t, (y0, float(dt), N, d, kap, fd, ur, self._loads0, self._par, self._ucol,
                   self._axt, self._tp2)

    def _result(self, t, Y, AUX, ACC, dt, status):
        from ..sim import SimResult

        n = self.n_units
        comb = self.combination
        data = {"speed": Y[:, 0], "lateral_velocity": Y[:, 1]}
        units = {"speed": "m/s", "lateral_velocity": "m/s"}
        theta0 = Y[:, 2 * n + 3]
        X0, Y0 = Y[:, 2 * n + 1], Y[:, 2 * n + 2]
        headings = [theta0]
        for k in range(1, n):
            headings.append(headings[-1] - Y[:, n + 1 + k])
        cos_h = [np.cos(h) for h in headings]  # once per heading (unit i sums k <= i)
        sin_h = [np.sin(h) for h in headings]
        for i in range(n):
            data[f"yaw_rate{i + 1}"] = Y[:, 2 + i]
            units[f"yaw_rate{i + 1}"] = "rad/s"
            data[f"heading{i + 1}"] = headings[i]
            units[f"heading{i + 1}"] = "rad"
            xi, yi = X0.copy(), Y0.copy()
            for k in range(i + 1):
                xi += self._G[i, k] * cos_h[k]
                yi += self._G[i, k] * sin_h[k]
            data[f"x{i + 1}"], data[f"y{i + 1}"] = xi, yi
            units[f"x{i + 1}"] = units[f"y{i + 1}"] = "m"
            data[f"longitudinal_acceleration{i + 1}"] = ACC[:, 2 * i]
            data[f"lateral_acceleration{i + 1}"] = ACC[:, 2 * i + 1]
            units[f"longitudinal_acceleration{i + 1}"] = "m/s^2"
            units[f"lateral_acceleration{i + 1}"] = "m/s^2"
        for k in range(1, n):
            data[f"articulation{k}"] = Y[:, n + 1 + k]
            units[f"articulation{k}"] = "rad"
        for j in range(len(self.axle_names)):
            for q, (key, unit) in enumerate((("slip_angle", "rad"), ("fx", "N"), ("fy", "N"),
                                             ("fz", "N"))):
                data[f"{key}_{j + 1}"] = AUX[:, kn.N_AUX_AXLE * j + q]
                units[f"{key}_{j + 1}"] = unit
        na = len(self.axle_names)
        data["drive_force"] = AUX[:, kn.N_AUX_AXLE * na]
        data["steer"] = AUX[:, kn.N_AUX_AXLE * na + 1]
        units["drive_force"] = "N"
        units["steer"] = "rad"
        meta = {"model": "NonlinearTrain", "dt": dt, "integrator": "rk4",
                "combination": comb.name, "axle_names": list(self.axle_names),
                "unit_names": [u.name for u in comb.units], "mu_scale": self.mu_scale,
                "stopped": float(t[-1]) if status == kn.STOPPED else None}
        return SimResult(t, data, units, meta)

    def point_path(self, result, unit: int, x: float, lateral: float = 0.0):
        """Ground path ``(X, Y)`` [m] of the point ``(x, lateral)`` of a unit (its axes, from its
        CG; ``unit`` counted from 0) over a result of :meth:`simulate`."""
        i = int(unit)
        if not 0 <= i < self.n_units:
            raise ParameterError("unit", unit, f"must be 0..{self.n_units - 1}")
        th = result.array(f"heading{i + 1}")
        X = result.array(f"x{i + 1}") + x * np.cos(th) - lateral * np.sin(th)
        Y = result.array(f"y{i + 1}") + x * np.sin(th) + lateral * np.cos(th)
        return X, Y

    def _articulation_error(self, res, y, k, t):
        """Name the failure: the unit whose heading left the hitch's course swung about it."""
        n = self.n_units
        units = self.combination.units
        G = self._G
        beta = np.concatenate([[0.0], -np.cumsum(y[n + 2:2 * n + 1])])
        yk = np.stack([-np.sin(beta), np.cos(beta)], axis=1)
        i = k - 1  # unit ahead of hitch k
        V = np.array([y[0], y[1]]) + sum(G[i, j] * y[2 + j] * yk[j] for j in range(i + 1))
        V = V - (units[i].hitch_rear or 0.0) * y[2 + i] * yk[i]
        course = y[2 * n + 3] + math.atan2(V[1], V[0])
        th = y[2 * n + 3] + beta
        d_front = float(np.degrees(_wrap(th[i] - course)))
        d_rear = float(np.degrees(_wrap(th[k] - course)))
        front, rear = units[i].name, units[k].name
        if abs(d_front) > abs(d_rear):
            reason, what = "jackknife", f"{front} swung about the hitch (jackknife)"
        else:
            reason, what = "trailer_swing", f"{rear} swung about the hitch (trailer swing)"
        detail = (f"articulation angle {k} ({front}-{rear}) passed "
                  f"{np.degrees(self.max_articulation):.0f} deg at t = {t:.3f} s: {what}; "
                  f"heading off the hitch's course: {front} {d_front:.0f} deg, "
                  f"{rear} {d_rear:.0f} deg")
        err = SimulationError(reason, t, detail, res)
        err.articulation = k
        err.heading_offsets = (d_front, d_rear)
        return err
