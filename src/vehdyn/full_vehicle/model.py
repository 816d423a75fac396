"""The full vehicle as a Python object: parameter packing, ``simulate`` and ``simulate_many``."""

from __future__ import annotations

import math
import time as _time
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np

from ..conventions import GRAVITY as G
from ..errors import ParameterError, SimulationError
from ..maneuvers.base import evaluate
from ..params import Vehicle
from ..road.friction import uniform_friction
from ..sim.result import SimResult
from . import layout as L
from .kernel import derivative
from .loop import integrate
from .packing import pack_parameters
from .physics import road_height
from .scenario import ModelOptions, Scenario, Wind
from .tire_set import pack_tire_set

__all__ = [
    "FullVehicle",
    "pack_parameters",
    "initial_state",
    "simulate",
    "COLUMN_UNITS",
    "output_columns",
]

_DEFAULT_ROAD_DX = 0.05


# ------------------------------------------------------------------ column names -------
def output_columns() -> list[tuple[str, str]]:
    """Names and units of the result columns, in the order of the compiled output row.

    States: ``x``, ``y`` (earth-fixed CG position), ``heading`` (yaw angle), ``heave``,
    ``roll``, ``pitch`` (sprung mass; ISO: roll left side up, pitch nose down positive),
    ``vx``, ``vy`` (vehicle-frame velocities at the CG), rates, unsprung displacements and
    velocities, wheel speeds, the transient slips and the speed driver's integral.
    Derived: ``longitudinal_acceleration`` = du/dt - v r and ``lateral_acceleration`` =
    dv/dt + u r (vehicle frame at the CG, in the road plane, gravity excluded),
    ``vertical_acceleration`` (sprung heave), ``sideslip`` = atan2(vy, vx), ``speed``; wind:
    ``wind_speed``, ``aero_slip_angle``, ``wind_side_force``, ``wind_yaw_moment`` (about the
    CG), ``aero_drag_force``, ``aero_lift_force``; ``drive_torque``, ``brake_torque`` (totals
    applied); ``suspension_roll`` (body roll relative to the mean axle roll); road-wheel angles
    ``steer_fl``, ``steer_fr``, ``steer_rear``; per corner ``fz_``, ``fx_``, ``fy_``, ``mz_``
    (wheel frame, ISO-W), ``slip_angle_``, ``slip_ratio_``, ``mu_`` (road adhesion factor),
    ``wheel_lift_`` (tire-road gap), ``road_height_``, ``camber_`` (inclination angle, ISO-W:
    positive with the wheel's top leaning right), ``suspension_force_`` (spring, damper and
    anti-roll bar... at the wheel: the force of spring and damper pushing the body up);
    ``aero_roll_moment`` (about the roll axis), ``aero_pitch_moment`` (drag about the sprung
    CG); and ``steering_wheel_angle`` (driver),
    ``afs_angle`` (AFS correction at the road wheels), ``steer_front`` (mean front angle).
    """
    cols: list[tuple[str, str]] = [("time", "s")]
    state = [
        ("x", "m"), ("y", "m"), ("heading", "rad"), ("heave", "m"), ("roll", "rad"),
        ("pitch", "rad"), ("vx", "m/s"), ("vy", "m/s"), ("heave_velocity", "m/s"),
        ("roll_rate", "rad/s"), ("pitch_rate", "rad/s"), ("yaw_rate", "rad/s"),
    ]
    state += [(f"z_unsprung_{c}", "m") for c in L.CORNERS]
    state += [(f"vz_unsprung_{c}", "m/s") for c in L.CORNERS]
    state += [(f"wheel_speed_{c}", "rad/s") for c in L.CORNERS]
    state += [(f"transient_slip_ratio_{c}", "-") for c in L.CORNERS]
    state += [(f"transient_tan_slip_angle_{c}", "-") for c in L.CORNERS]
    state += [("speed_error_integral", "m")]
    assert len(state) == L.N_STATE
    aux = [
        ("longitudinal_acceleration", "m/s^2"), ("lateral_acceleration", "m/s^2"),
        ("vertical_acceleration", "m/s^2"), ("sideslip", "rad"), ("speed", "m/s"),
        ("wind_speed", "m/s"), ("aero_slip_angle", "rad"), ("wind_side_force", "N"),
        ("wind_yaw_moment", "N*m"), ("aero_drag_force", "N"), ("aero_lift_force", "N"),
        ("drive_torque", "N*m"), ("brake_torque", "N*m"), ("suspension_roll", "rad"),
        ("steer_fl", "rad"), ("steer_fr", "rad"), ("steer_rear", "rad"),
    ]
    for name, unit in (("fz", "N"), ("fx", "N"), ("fy", "N"), ("mz", "N*m"),
                       ("slip_angle", "rad"), ("slip_ratio", "-"), ("mu", "-"),
                       ("wheel_lift", "m"), ("road_height", "m"), ("camber", "rad"),
                       ("suspension_force", "N")):
        aux += [(f"{name}_{c}", unit) for c in L.CORNERS]
    aux += [("aero_roll_moment", "N*m"), ("aero_pitch_moment", "N*m")]
    assert len(aux) == L.N_AUX
    cols += state + aux
    cols += [("steering_wheel_angle", "rad"), ("afs_angle", "rad"), ("steer_front", "rad")]
    assert len(cols) == L.N_OUT_COLS
    return cols


COLUMN_UNITS = dict(output_columns())


# ------------------------------------------------------------------ parameters ---------
def initial_state(P: np.ndarray, speed: float, y0: float = 0.0, heading0: float = 0.0):
    """State at static equilibrium, driving straight at ``speed`` [m/s], wheels free-rolling
    (``P`` the parameter record of :func:`pack_parameters`)."""
    s = np.zeros(L.N_STATE)
    s[L.S_Y] = y0
    s[L.S_PSI] = heading0
    s[L.S_U] = speed
    s[L.S_OMEGA:L.S_OMEGA + 4] = speed / np.asarray(P["rolling_radius"], dtype=float)
    return s


# ------------------------------------------------------------------ model object -------
@dataclass(frozen=True)
class FullVehicle:
    """The 14-dof full vehicle of one car in one environment (packed once).

    ``FullVehicle(vehicle)`` packs the parameters; :meth:`derivative` evaluates the compiled
    right-hand side; :meth:`linearise` gives the Jacobian at a state (finite differences of the
    compiled right-hand side) for modal checks; :func:`simulate` runs scenarios.
    """

    vehicle: Vehicle
    wind: Wind | None = None
    options: ModelOptions | None = None
    target_speed: float | None = None
    grade: float = 0.0
    bank: float = 0.0

    def packed(self):
        """``(P, tires)``: the parameter record and the tire set ``(family, code, params)``."""
        P = pack_parameters(self.vehicle, wind=self.wind, options=self.options,
                            speed_driver=self.target_speed is not None, grade=self.grade,
                            bank=self.bank)
        return P, pack_tire_set(self.vehicle)

    def derivative(self, state, delta: float = 0.0, t: float = 0.0, drive: float = 0.0,
                   brake: float = 0.0, *, packed=None):
        """``(ds/dt, aux)`` at ``state`` with front road-wheel angle ``delta`` [rad]."""
        P, tires = self.packed() if packed is None else packed
        v_target = 0.0 if self.target_speed is None else float(self.target_speed)
        return derivative(P, tires, np.zeros((2, 1)), uniform_friction(1.0).pack(),
                          np.asarray(state, float), delta, drive, brake, v_target, 0.0, t)

    def linearise(self, state, delta: float = 0.0, eps: float = 1e-6):
        """Jacobian ``d(ds/dt)/ds`` at ``state`` by central differences of the compiled rhs."""
        x = np.asarray(state, float)
        packed = self.packed()
        n = x.size
        jac = np.zeros((n, n))
        for j in range(n):
            h = eps * max(1.0, abs(x[j]))
            xp = x.copy()
            xm = x.copy()
            xp[j] += h
            xm[j] -= h
            jac[:, j] = (self.derivative(xp, delta, packed=packed)[0]
                         - self.derivative(xm, delta, packed=packed)[0]) / (2 * h)
        return jac


# ------------------------------------------------------------------ run set-up ---------
def _profile_range(road) -> tuple[float, float]:
    """The X range a profile is defined on (gridded/random profiles end; events do not)."""
    lo, hi = -math.inf, math.inf
    parts = getattr(road, "parts", None)
    for part in parts if parts is not None else (road,):
        x_end = getattr(part, "x_end", None)
        x0 = getattr(part, "x0", None)
        if isinstance(x_end, (int, float)) and isinstance(x0, (int, float)) and hasattr(
            part, "z_left"
        ):
            lo, hi = max(lo, float(x0)), min(hi, float(x_end))
    return lo, hi


def _distance_bound(scn: Scenario, n_steps: int, drive) -> float:
    """A bound on the distance [m] the car can cover in the run: 1.3 x its speed bound (the
    initial speed, the driver's largest target speed, 1 m/s) over the duration, plus the
    distance a scripted drive torque (``drive``, the sampled input) could add accelerating
    at most ``max |T| / (m R)`` (and gravity on the grade), limited to the speed limit of
    :class:`Limits` over the duration (the run stops there as a divergence)."""
    veh = scn.vehicle
    duration = n_steps * scn.dt
    v0 = 1.3 * max(abs(scn.speed), scn.max_target_speed, 1.0)
    radius = min(veh.front.tire.rolling_radius, veh.rear.tire.rolling_radius)
    t_max = float(np.max(np.abs(drive))) if np.size(drive) else 0.0
    a = min(t_max / (veh.mass * radius), 2.0 * G) + G * abs(scn.grade)
    return min(v0 * duration + 0.5 * a * duration ** 2, scn.limits.max_speed * duration)


def _road_arrays(scn: Scenario, n_steps: int, drive=None):
    """Sample the road's wheel tracks for the compiled loop: ``(rows, on, x0, dx, n, x_lo,
    x_hi)``.

    The tracks are sampled at the initial lateral position +/- half the front track over the
    distance the car can cover (:func:`_distance_bound`), within a gridded (e.g. random)
    profile's range. ``x_lo, x_hi`` bound the CG's X while every wheel is on the samples:
    beyond them the run stops (``road_end``), never drives on silently on a made-up road.
    """
    if scn.road is None:
        return np.zeros(2), 0.0, 0.0, 1.0, 1.0, -math.inf, math.inf
    veh = scn.vehicle
    x_start = -veh.b - 20.0
    reach = _distance_bound(scn, n_steps, np.zeros(1) if drive is None else drive)
    x_end = veh.a + 20.0 + reach + 20.0
    dx = float(getattr(scn.road, "dx", _DEFAULT_ROAD_DX) or _DEFAULT_ROAD_DX)
    dx = min(dx, _DEFAULT_ROAD_DX)
    half = 0.5 * veh.front.track
    lo, hi = _profile_range(scn.road)
    x_start, x_end = max(x_start, lo), min(x_end, hi)
    if x_end <= x_start + dx:
        raise ParameterError("Scenario.road", (lo, hi), "the profile does not cover the run")
    x, zl, zr = scn.road.sample(x_start, x_end, dx, scn.y0 + half, scn.y0 - half)
    x = np.asarray(x, float)
    road = np.ascontiguousarray(np.concatenate([np.asarray(zl, float), np.asarray(zr, float)]))
    if not np.all(np.isfinite(road)):
        raise ParameterError("Scenario.road", "non-finite heights", "road heights must be finite")
    # the wheels reach 1.2 x the wheel-base from the CG at most (overhang of steered wheels)
    reach_w = 1.2 * max(veh.a, veh.b, 0.5 * max(veh.front.track, veh.rear.track))
    # (a car that starts with its rear wheels before a profile's first sample sees that
    # sample's height there; it may still reverse 1 m)
    x_lo = min(float(x[0]) + reach_w, -1.0)
    x_hi = float(x[-1]) - reach_w
    return (road, 1.0, float(x[0]), float(x[1] - x[0]) if x.size > 1 else 1.0, float(x.size),
            x_lo, x_hi)


def _start_on_road(P, s, road) -> None:
    """Place the car of initial state ``s`` (in place) on the road under its wheels: each
    unsprung mass at its corner's road height, the body at the plane through them (heave at
    the CG, pitch and roll); on a flat (or raised flat) road every spring starts at its
    static deflection."""
    if float(P["road_on"]) < 0.5:
        return
    z = np.zeros(4)
    c, sn = math.cos(s[L.S_PSI]), math.sin(s[L.S_PSI])
    for i in range(4):
        xw = s[L.S_X] + P["wheel_x"][i] * c - P["wheel_y"][i] * sn
        z[i] = road_height.py_func(road, int(P["road_row"][i]), float(P["road_x0"]),
                                   float(P["road_dx"]), int(P["road_n"]), xw)[0]
    xf, xr = float(P["wheel_x"][0]), float(P["wheel_x"][2])
    zf, zr = 0.5 * (z[0] + z[1]), 0.5 * (z[2] + z[3])
    s[L.S_ZU:L.S_ZU + 4] += z
    s[L.S_Z] += (zf * (-xr) + zr * xf) / (xf - xr)                 # the plane at the CG
    s[L.S_THETA] += (zr - zf) / (xf - xr)                         # nose down positive
    yl = [float(P["wheel_y"][0]), float(P["wheel_y"][2])]
    s[L.S_PHI] += 0.5 * ((z[0] - z[1]) / (2 * yl[0]) + (z[2] - z[3]) / (2 * yl[1]))  # left up


def _controller_arrays(controller, vehicle: Vehicle, dt: float):
    if controller is None:
        return np.zeros(1), np.zeros(1)
    if not hasattr(controller, "pack"):
        raise ParameterError("controller", controller,
                             "must be None or an object with .pack(vehicle, dt)")
    cp, n_mem = controller.pack(vehicle, dt)
    cp = np.ascontiguousarray(cp, dtype=np.float64)
    return cp, np.zeros(max(int(n_mem), 1))


class RunArrays(NamedTuple):
    """The packed arrays of one run, in the order :func:`~vehdyn.full_vehicle.loop.integrate`
    takes them (after the parameter record)."""

    P: np.ndarray  # parameter record (0-d structured array)
    tire_family: int
    tire_code: int
    tire_params: np.ndarray
    road: np.ndarray
    friction: np.ndarray
    steering: np.ndarray
    drive: np.ndarray
    brake: np.ndarray
    target_speed: np.ndarray
    controller: np.ndarray
    controller_memory: np.ndarray
    x0: np.ndarray
    method: int

    def loop_args(self) -> tuple:
        """``(P, tfam, tcode, tpar, road, fric, sw, drive, brake, vtarget, cp, cmem, x0)`` for
        :func:`~vehdyn.full_vehicle.loop.integrate` (a fresh copy of the controller memory)."""
        return (self.P, self.tire_family, self.tire_code, self.tire_params,
                self.road, self.friction, self.steering, self.drive, self.brake,
                self.target_speed, self.controller, self.controller_memory.copy(), self.x0)


def _setup(scn: Scenario, controller=None, inputs=None) -> RunArrays:
    """Packed arrays of one run (:class:`RunArrays`). ``inputs`` (a dict, optional) caches the
    sampled input signals by the identity of the input object, so that a batch whose runs share
    a manoeuvre samples it once and shares the row."""
    P = pack_parameters(scn.vehicle, wind=scn.wind, options=scn.options, limits=scn.limits,
                        speed_driver=scn.target_speed is not None, grade=scn.grade,
                        bank=scn.bank)
    tfam, tc, tp = pack_tire_set(scn.vehicle)
    n = scn.n_steps
    t = np.arange(n + 1) * scn.dt
    sw = _input_array(scn.steering, t, "Scenario.steering", inputs)
    drv = _input_array(scn.drive_torque, t, "Scenario.drive_torque", inputs)
    brk = _input_array(scn.brake_torque, t, "Scenario.brake_torque", inputs)
    vt = _target_array(scn, t, inputs)
    road, on, x0, dx, nr, x_lo, x_hi = _road_arrays(scn, n, drv)
    P["road_on"], P["road_x0"], P["road_dx"], P["road_n"] = on, x0, dx, nr
    P["road_x_lo"], P["road_x_hi"] = x_lo, x_hi
    fric = (scn.friction or uniform_friction(1.0)).pack()
    cp, cmem = _controller_arrays(controller, scn.vehicle, scn.dt)
    x0s = initial_state(P, scn.speed, scn.y0, scn.heading0)
    _start_on_road(P, x0s, road)
    method = L.METHOD_RK4 if scn.integrator == "rk4" else L.METHOD_SIE
    return RunArrays(P, tfam, tc, tp, road, fric, sw, drv, brk, vt, cp, cmem, x0s, method)


def _target_array(scn: Scenario, t, cache=None):
    """The speed driver's target speed at the step times (zeros without a driver)."""
    vt = _input_array(scn.target_speed, t, "Scenario.target_speed", cache)
    if scn.target_speed is not None and (vt.min() < 0.0 or vt.max() > 100.0):
        bad = vt.min() if vt.min() < 0.0 else vt.max()
        raise ParameterError("Scenario.target_speed", f"{bad:g} m/s",
                             "must stay within 0..100 m/s at all times")
    return vt


def _input_array(u, t, name, cache=None):
    if cache is not None:
        hit = cache.get((id(u), name))
        if hit is not None and hit[0] is u and hit[1].size == t.size:
            return hit[1]
    if u is None:
        a = np.zeros(t.size)
    else:
        a = np.ascontiguousarray(evaluate(u, t), dtype=np.float64)
        if not np.all(np.isfinite(a)):
            raise ParameterError(name, "non-finite values",
                                 "the input must be finite at all times")
    if cache is not None:
        cache[(id(u), name)] = (u, a)
    return a


def _result(out: np.ndarray, rows: int, scn: Scenario, meta_extra: dict) -> SimResult:
    cols = output_columns()
    data = out[:rows]
    if cols[0][0] != "time":
        raise RuntimeError("full_vehicle: the first output column must be the time")
    names = [name for name, _u in cols[1:]]
    units = {name: u for name, u in cols[1:]}
    meta = {
        "model": "vehdyn.full_vehicle (14 dof)",
        "scenario": scn.describe(),
        "vehicle": scn.vehicle.to_dict(),
        **meta_extra,
    }
    return SimResult.from_array(data[:, 0], data[:, 1:], names, units, meta)


def simulate(scenario: Scenario, controller=None, *, state0=None) -> SimResult:
    """Run a scenario with the 14-dof full vehicle; returns a :class:`vehdyn.SimResult`.

    ``scenario`` is a :class:`Scenario` (:func:`vehdyn.load_scenario` makes one from a shipped
    scenario's name or a TOML file). ``controller`` is None (the scripted steering-wheel angle
    is applied) or an object with ``.pack(vehicle, dt) -> (cp, n_mem)`` for the compiled
    ``vehdyn.control.kernels.controller_step``. ``state0`` optionally replaces the initial
    state (layout :mod:`vehdyn.full_vehicle.layout`, default :func:`initial_state`: static
    equilibrium at the scenario's speed), e.g. for free-decay tests.

    Raises :class:`vehdyn.SimulationError` (``reason`` wheel_lift, rollover, spin_out, nan,
    divergence or road_end, with the time and the partial result) when the run leaves the
    model's validity (road_end: a wheel would leave the sampled road profile).
    """
    if isinstance(scenario, str):
        raise ParameterError("scenario", scenario,
                             "must be a Scenario; load a shipped scenario or a TOML file with "
                             f"vehdyn.load_scenario({scenario!r})")
    if not isinstance(scenario, Scenario):
        raise ParameterError("scenario", scenario, "must be a Scenario")
    scn = scenario
    run = _setup(scn, controller)
    x0s = run.x0
    if state0 is not None:
        x0s = np.array(state0, dtype=np.float64)
        if x0s.shape != (L.N_STATE,) or not np.all(np.isfinite(x0s)):
            raise ParameterError("state0", x0s.shape, f"must be {L.N_STATE} finite values")
    every = scn.output_every
    n = scn.n_steps
    out = np.zeros((n // every + 2, L.N_OUT_COLS))  # a spare row for the state at a stop
    t0 = _time.perf_counter()
    status, k, rows = integrate(*run.loop_args()[:-1], x0s, scn.dt, n, every, run.method, out,
                                True)
    wall = _time.perf_counter() - t0
    meta = {"wall_time": wall, "status": L.STATUS_NAMES.get(status, "ok"), "steps": int(k)}
    res = _result(out, rows, scn, meta)
    if status != L.STATUS_OK:
        raise SimulationError(
            L.STATUS_NAMES[status], k * scn.dt, _status_detail(status, out, rows, run.P), res
        )
    return res


def _status_detail(status: int, out: np.ndarray, rows: int, P: np.ndarray) -> str:
    if rows == 0:
        return ""
    last = out[rows - 1]
    roll = math.degrees(last[L.O_STATE + L.S_PHI])
    r = last[L.O_STATE + L.S_R]
    beta = math.degrees(last[L.O_AUX + L.A_BETA])
    fz = last[L.O_AUX + L.AC_FZ : L.O_AUX + L.AC_FZ + 4]
    if status == L.STATUS_WHEEL_LIFT:
        lifted = [c for c, f in zip(L.CORNERS, fz) if f <= 0.0]
        return (f"wheels off the ground: {', '.join(lifted) or 'see fz'} "
                f"(limit: two wheels > {float(P['max_lift_time']):g} s or a lift > "
                f"{float(P['max_lift_height']):g} m)")
    if status == L.STATUS_ROLLOVER:
        return f"|roll| {abs(roll):.1f} deg > {math.degrees(float(P['max_roll'])):.0f} deg"
    if status == L.STATUS_SPIN_OUT:
        return (f"sideslip {beta:.1f} deg (limit {math.degrees(float(P['max_sideslip'])):.0f} "
                f"deg), yaw rate {r:.2f} rad/s (limit {float(P['max_yaw_rate']):g})")
    if status == L.STATUS_NAN:
        return "a state became NaN or infinite"
    if status == L.STATUS_ROAD_END:
        x = last[L.O_STATE + L.S_X]
        lo, hi = float(P["road_x_lo"]), float(P["road_x_hi"])
        return (f"the car reached X = {x:.1f} m, the end of the road profile (the CG may "
                f"travel from {lo:.1f} to {hi:.1f} m on it: a longer profile drives farther)")
    return "a state grew beyond its physical range"
