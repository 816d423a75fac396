"""What a full-vehicle run needs besides the car: wind, model options, limits and the scenario.

:class:`Scenario` is the frozen description of one run (vehicle, road, friction, wind,
manoeuvre, speed, duration, step, integrator); Python users build it directly and
:func:`vehdyn.load_scenario` builds it from a TOML file.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, fields, replace
from typing import Any

import numpy as np

from ..errors import ParameterError
from ..params import Vehicle, load_vehicle
from ..params.tire import TIRE_MODELS
from .physics import wind_velocity

__all__ = ["Wind", "ModelOptions", "Limits", "Scenario", "INTEGRATORS"]

INTEGRATORS = ("rk4", "semi_implicit_euler")
_INTEGRATOR_ALIASES = {"rk4": "rk4", "semi_implicit_euler": "semi_implicit_euler",
                       "sie": "semi_implicit_euler", "semi-implicit-euler": "semi_implicit_euler",
                       "euler": "semi_implicit_euler"}


def _num(cls: str, name: str, value, lo=None, hi=None, *, strict_lo=False) -> float:
    try:
        v = float(value)
    except (TypeError, ValueError):
        raise ParameterError(f"{cls}.{name}", value, "must be a number") from None
    if not math.isfinite(v):
        raise ParameterError(f"{cls}.{name}", value, "must be finite")
    if lo is not None and (v < lo or (strict_lo and v == lo)):
        raise ParameterError(f"{cls}.{name}", value, f"must be {'>' if strict_lo else '>='} {lo:g}")
    if hi is not None and v > hi:
        raise ParameterError(f"{cls}.{name}", value, f"must be <= {hi:g}")
    return v


def _validate_numbers(obj, rules: dict) -> None:
    cls = type(obj).__name__
    for name, (lo, hi, strict) in rules.items():
        object.__setattr__(obj, name, _num(cls, name, getattr(obj, name), lo, hi, strict_lo=strict))


@dataclass(frozen=True)
class Wind:
    """Wind over the road: a steady part plus a gust windowed along the road and/or in time.

    The wind speed is ``speed + gust_speed * w_x(X) * w_t(t)`` [m/s] where ``w_x`` is 1 over
    ``x_start <= X <= x_end`` with ramps of ``x_ramp`` metres inside each end and ``w_t`` is
    the same over ``t_start <= t <= t_end`` with ``t_ramp`` seconds; a window whose start is
    after its end (the default) is always 1, so by default the gust blows everywhere at all
    times. ``ramp_shape`` is ``"cosine"`` (1 - cos ramps) or ``"linear"``. ``direction`` is the
    earth-fixed angle [rad] toward which the air moves (ISO 8855 earth axes): -pi/2 blows from
    the left of a car driving along +X, pushing it to the right.
    """

    speed: float = 0.0
    gust_speed: float = 0.0
    direction: float = -0.5 * math.pi
    x_start: float = 1.0
    x_end: float = 0.0
    x_ramp: float = 0.0
    t_start: float = 1.0
    t_end: float = 0.0
    t_ramp: float = 0.0
    ramp_shape: str = "cosine"

    def __post_init__(self) -> None:
        _validate_numbers(
            self,
            {
                "speed": (0.0, 100.0, False), "gust_speed": (-100.0, 100.0, False),
                "direction": (-10.0, 10.0, False), "x_start": (None, None, False),
                "x_end": (None, None, False), "x_ramp": (0.0, None, False),
                "t_start": (None, None, False), "t_end": (None, None, False),
                "t_ramp": (0.0, None, False),
            },
        )
        if self.ramp_shape not in ("cosine", "linear"):
            raise ParameterError("Wind.ramp_shape", self.ramp_shape, "must be cosine or linear")
        for a, b, rn in (("x_start", "x_end", "x_ramp"), ("t_start", "t_end", "t_ramp")):
            s0, s1, rr = getattr(self, a), getattr(self, b), getattr(self, rn)
            if s0 <= s1 and 2.0 * rr > (s1 - s0) + 1e-12:
                raise ParameterError(
                    f"Wind.{rn}", rr, f"two ramps must fit in [{a}, {b}] ({s1 - s0:g})"
                )

    def pack(self) -> np.ndarray:
        """``[speed, gust, direction, x0, x1, x_ramp, t0, t1, t_ramp, shape]``."""
        return np.array(
            [self.speed, self.gust_speed, self.direction, self.x_start, self.x_end, self.x_ramp,
             self.t_start, self.t_end, self.t_ramp, 0.0 if self.ramp_shape == "cosine" else 1.0],
            dtype=np.float64,
        )

    def velocity(self, t, x) -> tuple[np.ndarray, np.ndarray]:
        """Earth-fixed wind velocity ``(w_X, w_Y)`` [m/s] at times ``t`` and positions ``x``."""
        tb, xb = np.broadcast_arrays(np.asarray(t, float), np.asarray(x, float))
        q = self.pack()
        out = [wind_velocity(q[0], q[1], q[2], a, b, q[3], q[4], q[5], q[6], q[7], q[8], int(q[9]))
               for a, b in zip(tb.ravel(), xb.ravel())]
        arr = np.array(out, dtype=float).reshape(tb.shape + (2,))
        return arr[..., 0], arr[..., 1]

    def describe(self) -> dict:
        """The wind parameters as a plain dict (for a result's metadata)."""
        return {f.name: getattr(self, f.name) for f in fields(self)}


@dataclass(frozen=True)
class ModelOptions:
    """Numerical and low-speed options of the full-vehicle model (documented defaults).

    - ``lateral_relaxation_length`` [m]: used for tires whose ``TireSpec.relaxation_length`` is
      0 (not given); 0.3 m is typical of passenger-car tires (Pacejka, *Tire and Vehicle
      Dynamics*, sec. 7.2: sigma_alpha ~ C_alpha / C_y of the carcass, 0.3-0.6 m).
    - ``longitudinal_relaxation_length`` [m]: 0.1 m (of the order of half the contact length).
    - ``low_speed_blend`` [m/s]: below this wheel speed the transient slips get the extra
      damping of Pacejka sec. 8.6.2, blended to zero with ``(1 + cos(pi V / V_low))/2``.
    - ``low_speed_damping_ratio``: damping ratio that sets that damping (wheel-spin and
      lateral tire-deflection modes at standstill).
    - ``brake_smoothing_speed`` [m/s]: the rolling-resistance torque follows
      ``x / sqrt(x^2 + v_eps^2)`` of the wheel's circumferential speed x (a regularised sign).
    - ``brake_hold_time`` [s]: brakes are Coulomb friction that holds: they supply the torque
      that stops the wheel within this time, limited to the applied brake torque (see
      :func:`vehdyn.full_vehicle.physics.brake_friction_torque`); a braked car stands still on
      a slope. Must be at least 3 integration steps.
    - ``speed_kp`` [1/s], ``speed_ki`` [1/s^2]: the speed-holding driver's PI gains (as an
      acceleration demand per speed error), with feed-forward of drag and rolling resistance;
      2 /s and 1 /s^2 place the speed loop's poles at a double root of 1 rad/s.
    """

    lateral_relaxation_length: float = 0.3
    longitudinal_relaxation_length: float = 0.1
    low_speed_blend: float = 2.0
    low_speed_damping_ratio: float = 0.7
    brake_smoothing_speed: float = 0.5
    brake_hold_time: float = 0.01
    speed_kp: float = 2.0
    speed_ki: float = 1.0

    def __post_init__(self) -> None:
        _validate_numbers(
            self,
            {
                "lateral_relaxation_length": (0.0, 5.0, True),
                "longitudinal_relaxation_length": (0.0, 5.0, True),
                "low_speed_blend": (0.0, 20.0, True),
                "low_speed_damping_ratio": (0.0, 5.0, False),
                "brake_smoothing_speed": (0.0, 5.0, True),
                "brake_hold_time": (0.0, 1.0, True),
                "speed_kp": (0.0, 100.0, False),
                "speed_ki": (0.0, 100.0, False),
            },
        )


#: The shortest integration step a scenario accepts [s] (1 us: far below any stable step of
#: the model, far above the steps whose count overflows).
MIN_STEP = 1e-6
#: The most integration steps of one run (an hour at 0.18 ms; the packed inputs hold one value
#: per step).
MAX_STEPS = 20_000_000


@dataclass(frozen=True)
class Limits:
    """When a run leaves the model's validity and stops with :class:`vehdyn.SimulationError`.

    - wheel lift: two or more wheels off the ground at the same time for longer than
      ``max_two_wheel_lift_time`` [s], or any tire more than ``max_lift_height`` [m] above the
      road (a single wheel lifting briefly over a bump or in a severe manoeuvre is allowed);
    - rollover: ``|roll| > max_roll`` [rad];
    - spin-out: ``|sideslip| > max_sideslip`` [rad] while faster than ``sideslip_min_speed``
      [m/s], or ``|yaw rate| > max_yaw_rate`` [rad/s];
    - divergence: a velocity above ``max_speed`` [m/s] or a body heave beyond 1 m from the
      road under the car; NaN;
    - road_end: a wheel would leave the sampled road profile (its end, or the distance the
      run was sampled for).
    """

    max_roll: float = math.radians(30.0)
    max_sideslip: float = math.radians(30.0)
    sideslip_min_speed: float = 5.0
    max_yaw_rate: float = 3.0
    max_two_wheel_lift_time: float = 0.1
    max_lift_height: float = 0.1
    max_speed: float = 150.0

    def __post_init__(self) -> None:
        _validate_numbers(
            self,
            {
                "max_roll": (0.0, math.pi, True), "max_sideslip": (0.0, math.pi, True),
                "sideslip_min_speed": (0.0, None, False), "max_yaw_rate": (0.0, None, True),
                "max_two_wheel_lift_time": (0.0, None, False),
                "max_lift_height": (0.0, None, True), "max_speed": (0.0, None, True),
            },
        )


def _is_input(u) -> bool:
    return u is None or isinstance(u, (int, float)) or callable(u)


@dataclass(frozen=True)
class Scenario:
    """One full-vehicle run.

    Parameters
    ----------
    vehicle : Vehicle or str
        The car, or a preset name / path loaded with :func:`vehdyn.load_vehicle`.
    duration : float
        Simulated time [s].
    dt : float
        Integration step [s] (1 ms default), in [:data:`MIN_STEP`, 0.05] and giving at most
        :data:`MAX_STEPS` steps.
    output_interval : float
        Interval between result rows [s], a multiple of ``dt`` (10 ms default) and at most
        ``duration``.
    integrator : str
        ``"rk4"`` or ``"semi_implicit_euler"``.
    speed : float
        Initial forward speed [m/s] (wheels free-rolling).
    target_speed : float, TimeInput or None
        Speed [m/s] held by the speed-holding driver (PI on speed giving drive/brake torque,
        with feed-forward of the resistances and of the target's acceleration): a constant,
        or a function of time (a ``vehdyn.maneuvers`` input or any vectorised callable, e.g. a
        drive cycle's speed trace interpolated in time) that must stay within 0..100 m/s;
        None: scripted torques only.
    steering : TimeInput, number or None
        Open-loop steering-wheel angle [rad] (``vehdyn.maneuvers`` inputs).
    drive_torque, brake_torque : TimeInput, number or None
        Scripted total drive and brake torques [N m] (added to the driver's brake torque).
    road : road profile or None
        A ``vehdyn.road`` profile (``sample``/``height`` contract); None is a flat road.
    friction : FrictionMap or None
        Road adhesion map (``vehdyn.road.friction``); None is the dry reference road.
    wind : Wind or None
    grade, bank : float
        Road grade (positive uphill) and bank (positive left side up) angles [rad].
    tire_model : str or None
        Overrides the tire model of both axles (one of ``TIRE_MODELS``).
    y0, heading0 : float
        Initial lateral position [m] and heading [rad].
    """

    vehicle: Any = "thesis-sedan"
    duration: float = 10.0
    dt: float = 1e-3
    output_interval: float = 0.01
    integrator: str = "rk4"
    speed: float = 100.0 / 3.6
    target_speed: Any = None
    steering: Any = None
    drive_torque: Any = None
    brake_torque: Any = None
    road: Any = None
    friction: Any = None
    wind: Wind | None = None
    grade: float = 0.0
    bank: float = 0.0
    tire_model: str | None = None
    y0: float = 0.0
    heading0: float = 0.0
    name: str = "scenario"
    description: str = ""
    options: ModelOptions = field(default_factory=ModelOptions)
    limits: Limits = field(default_factory=Limits)
    source: str | None = None

    def __post_init__(self) -> None:
        veh = self.vehicle
        if isinstance(veh, str):
            veh = load_vehicle(veh)
        if not isinstance(veh, Vehicle):
            raise ParameterError("Scenario.vehicle", veh, "must be a Vehicle or a preset name")
        if self.tire_model is not None:
            if self.tire_model not in TIRE_MODELS or self.tire_model == "tir":
                allowed = [m for m in TIRE_MODELS if m != "tir"]
                raise ParameterError("Scenario.tire_model", self.tire_model,
                                     f"must be one of {allowed}")
            veh = veh.with_tires(veh.front.tire.replace(model=self.tire_model),
                                 veh.rear.tire.replace(model=self.tire_model))
        object.__setattr__(self, "vehicle", veh)
        _validate_numbers(
            self,
            {
                "duration": (0.0, 3600.0, True), "dt": (0.0, 0.05, True),
                "output_interval": (0.0, None, True), "speed": (-100.0, 100.0, False),
                "grade": (-0.5, 0.5, False), "bank": (-0.5, 0.5, False),
                "y0": (None, None, False), "heading0": (-10.0, 10.0, False),
            },
        )
        if self.target_speed is not None and not callable(self.target_speed):
            vt = _num("Scenario", "target_speed", self.target_speed, 0.0, 100.0)
            object.__setattr__(self, "target_speed", vt)
        integ = _INTEGRATOR_ALIASES.get(str(self.integrator).lower())
        if integ is None:
            raise ParameterError(
                "Scenario.integrator", self.integrator, f"must be one of {INTEGRATORS}"
            )
        object.__setattr__(self, "integrator", integ)
        if self.options.brake_hold_time < 3.0 * self.dt - 1e-15:
            raise ParameterError(
                "Scenario.options.brake_hold_time", self.options.brake_hold_time,
                f"must be at least 3 integration steps ({3 * self.dt:g} s)",
            )
        if self.dt < MIN_STEP:
            raise ParameterError("Scenario.dt", self.dt,
                                 f"must lie in [{MIN_STEP:g}, 0.05] s (an integration step)")
        if self.output_interval > self.duration:
            raise ParameterError(
                "Scenario.output_interval", self.output_interval,
                f"must be at most the duration ({self.duration:g} s): a run gives at least "
                "two rows")
        if self.duration / self.dt > MAX_STEPS:
            raise ParameterError(
                "Scenario.dt", self.dt,
                f"must give at most {MAX_STEPS:.0e} steps over the duration "
                f"({self.duration:g} s): at least {self.duration / MAX_STEPS:.3g} s")
        ratio = self.output_interval / self.dt
        if abs(ratio - round(ratio)) > 1e-6 * max(1.0, ratio) or round(ratio) < 1:
            raise ParameterError(
                "Scenario.output_interval", self.output_interval,
                f"must be a positive multiple of dt ({self.dt:g} s)",
            )
        for name in ("steering", "drive_torque", "brake_torque"):
            u = getattr(self, name)
            if not _is_input(u):
                raise ParameterError(f"Scenario.{name}", u,
                                     "must be a TimeInput (callable of time), a number or None")
            if isinstance(u, (int, float)) and not math.isfinite(u):
                raise ParameterError(f"Scenario.{name}", u, "must be a finite number")
        if self.wind is not None and not isinstance(self.wind, Wind):
            raise ParameterError("Scenario.wind", self.wind, "must be a Wind or None")
        if self.road is not None and not hasattr(self.road, "sample"):
            raise ParameterError("Scenario.road", self.road,
                                 "must be a road profile with sample(x0, x1, dx, yl, yr)")
        if self.friction is not None and not hasattr(self.friction, "pack"):
            raise ParameterError("Scenario.friction", self.friction, "must be a FrictionMap")

    @property
    def max_target_speed(self) -> float:
        """The largest speed the driver is asked to hold [m/s] (0 without a driver)."""
        vt = self.target_speed
        if vt is None:
            return 0.0
        if not callable(vt):
            return float(vt)
        # a bound for the distance the road must cover: 0.1 s resolution is enough (a drive
        # cycle's trace is given at 1 Hz), and it keeps long runs from sampling every step
        t = np.linspace(0.0, self.duration, max(2, min(int(self.duration / self.dt),
                                                        int(self.duration * 10.0)) + 1))
        v = np.asarray(vt(t), dtype=float)
        return float(np.nanmax(np.abs(v))) if v.size and np.any(np.isfinite(v)) else 0.0

    @property
    def n_steps(self) -> int:
        """Number of integration steps (``duration / dt`` rounded to whole output intervals)."""
        every = self.output_every
        return int(round(self.duration / (self.dt * every))) * every

    @property
    def output_every(self) -> int:
        """Integration steps per output row."""
        return int(round(self.output_interval / self.dt))

    def replace(self, **changes) -> Scenario:
        """A copy with some fields changed (validated again)."""
        return replace(self, **changes)

    def describe(self) -> dict:
        """Plain description for a result's metadata."""

        def desc(x):
            if x is None or isinstance(x, (int, float, str)):
                return x
            if hasattr(x, "describe"):
                return x.describe()
            if hasattr(x, "to_dict"):
                return x.to_dict()
            return repr(x)

        return {
            "name": self.name, "description": self.description, "vehicle": self.vehicle.name,
            "duration": self.duration, "dt": self.dt, "output_interval": self.output_interval,
            "integrator": self.integrator, "speed": self.speed,
            "target_speed": desc(self.target_speed),
            "steering": desc(self.steering), "drive_torque": desc(self.drive_torque),
            "brake_torque": desc(self.brake_torque), "road": desc(self.road),
            "friction": desc(self.friction), "wind": desc(self.wind), "grade": self.grade,
            "bank": self.bank, "source": self.source,
        }
