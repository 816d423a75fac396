"""Full-vehicle scenarios: TOML files and the shipped set.

A scenario file describes one run of :func:`vehdyn.full_vehicle.simulate`; values may carry
units (``"100 km/h"``, ``"30 deg"``, ``"3 kN m"``), bare numbers are SI. Layout::

    name = "step-steer-dry"
    description = "..."
    duration = "6 s"
    step = "1 ms"                 # integration step
    output_interval = "10 ms"
    integrator = "rk4"            # or "semi_implicit_euler"

    [vehicle]
    preset = "thesis-sedan"       # or path = "my_car.toml" (relative to this file)
    tire_model = "dugoff"         # optional override of both axles
    [vehicle.overrides]           # optional: dotted parameter paths
    "front.spring_stiffness" = "35 kN/m"

    [initial]                     # speed, y, heading
    speed = "100 km/h"

    [speed_control]               # optional speed-holding driver (PI on speed)
    target = "100 km/h"

    [[steering]]                  # steering-wheel angle; several tables are summed
    type = "ramp_step"            # any vehdyn.maneuvers input, or "table"
    amplitude = "30 deg"
    t0 = "1 s"

    [[brake]]                     # total brake torque (same input types); [[drive]] alike
    [road]                        # flat (default), bump, cosine_bump, pothole, step, cleat,
                                  # sinusoidal, iso8608; [[road]] tables are added
    [friction]                    # see vehdyn.road.friction.friction_from_dict
    [wind]                        # fields of vehdyn.full_vehicle.Wind
    [environment]                 # grade, bank
    [limits]                      # fields of vehdyn.full_vehicle.Limits
    [options]                     # fields of vehdyn.full_vehicle.ModelOptions

:func:`load_scenario` returns a :class:`vehdyn.full_vehicle.Scenario` (which Python users can
also build directly); :func:`list_scenarios` names the shipped files.
"""

from __future__ import annotations

import dataclasses
import inspect
import tomllib
from importlib import resources
from pathlib import Path
from typing import Any

import numpy as np

from ..errors import ParameterError
from ..full_vehicle.scenario import Limits, ModelOptions, Scenario, Wind
from ..params import load_vehicle
from ..params.loader import vehicle_from_dict
from ..road.friction import friction_from_dict
from ..units import to_si

__all__ = [
    "Scenario",
    "load_scenario",
    "list_scenarios",
    "scenario_path",
    "scenario_from_dict",
    "input_from_dict",
    "TableInput",
    "SumInput",
]

# units of the keyword arguments of vehdyn.maneuvers inputs (the amplitude's is the input's)
_ARG_UNITS = {
    "t0": "s", "delay": "s", "duration": "s", "rise_time": "s", "dwell": "s", "fade_in": "s",
    "frequency": "Hz", "f0": "Hz", "f1": "Hz", "f_min": "Hz", "f_max": "Hz",
    "rate": "1/s", "shift": "", "cycles": "",
}
_INPUT_TYPES = ("step", "ramp_step", "tanh_ramp", "sine", "lane_change", "swept_sine",
                "sine_with_dwell", "pseudo_random", "constant", "table")


class TableInput:
    """Piecewise-linear input through the points ``(times[k], values[k])``, held at the ends."""

    def __init__(self, times, values) -> None:
        t = np.asarray(times, dtype=float)
        v = np.asarray(values, dtype=float)
        if t.ndim != 1 or t.size < 2 or t.shape != v.shape:
            raise ParameterError("table", (t.size, v.size),
                                 "needs times and values of the same length >= 2")
        if not (np.all(np.isfinite(t)) and np.all(np.isfinite(v))):
            raise ParameterError("table", "non-finite", "times and values must be finite")
        if np.any(np.diff(t) <= 0.0):
            raise ParameterError("table.times", times, "must be strictly increasing")
        self.times = t
        self.values = v

    def __call__(self, t):
        return np.interp(np.asarray(t, dtype=float), self.times, self.values)

    def describe(self) -> dict:
        """The parameters as a dict (for a result's metadata)."""
        return {"type": "table", "times": self.times.tolist(), "values": self.values.tolist()}


class SumInput:
    """The sum of several inputs (e.g. the two lane changes of a double lane change)."""

    def __init__(self, parts) -> None:
        self.parts = list(parts)

    def __call__(self, t):
        t = np.asarray(t, dtype=float)
        total = np.zeros(t.shape)
        for p in self.parts:
            total = total + np.asarray(p(t), dtype=float)
        return total

    def describe(self) -> dict:
        """The parameters as a dict (for a result's metadata)."""
        return {"type": "sum", "parts": [p.describe() for p in self.parts]}


def _section(data: dict, key: str, source) -> dict:
    """The table ``data[key]`` as a dict (empty when absent); ParameterError when not a table."""
    raw = data.get(key)
    if raw is None:
        return {}
    if not isinstance(raw, dict):
        raise ParameterError(key, raw, "must be a table", source=source)
    return dict(raw)


def _si(raw, unit, key, source):
    try:
        return to_si(raw, unit if unit else None, field=key)
    except ParameterError as exc:
        raise ParameterError(exc.field, exc.value, exc.allowed, source=source) from None


def input_from_dict(data: dict, unit: str, where: str, source: str | None = None):
    """A :class:`vehdyn.maneuvers.TimeInput` from a TOML table (``type`` and its arguments).

    ``unit`` is the unit of the input's amplitude (``"rad"`` for steering, ``"N*m"`` for
    torques); ``type`` names a :mod:`vehdyn.maneuvers` input or ``"table"`` (``times``,
    ``values``) or ``"constant"`` (``value``).
    """
    from .. import maneuvers

    if not isinstance(data, dict):
        raise ParameterError(where, data, "must be a table", source=source)
    d = dict(data)
    kind = d.pop("type", None)
    if kind not in _INPUT_TYPES:
        raise ParameterError(f"{where}.type", kind, f"must be one of {_INPUT_TYPES}",
                             source=source)
    if kind == "table":
        for key in ("times", "values"):
            if not isinstance(d.get(key, []), list):
                raise ParameterError(f"{where}.{key}", d[key], "must be an array",
                                     source=source)
        times = [_si(x, "s", f"{where}.times", source) for x in d.pop("times", [])]
        values = [_si(x, unit, f"{where}.values", source) for x in d.pop("values", [])]
        out = TableInput(times, values)
    elif kind == "constant":
        out = maneuvers.Constant(_si(d.pop("value", 0.0), unit, f"{where}.value", source))
    else:
        fn = getattr(maneuvers, kind)
        sig = inspect.signature(fn)
        kwargs: dict[str, Any] = {}
        for key in list(d):
            if key not in sig.parameters:
                raise ParameterError(f"{where}.{key}", d[key],
                                     f"is not an argument of {kind}: {list(sig.parameters)}",
                                     source=source)
            raw = d.pop(key)
            if key in ("amplitude", "rms"):
                kwargs[key] = _si(raw, unit, f"{where}.{key}", source)
            elif key in _ARG_UNITS:
                kwargs[key] = _si(raw, _ARG_UNITS[key], f"{where}.{key}", source)
            else:
                kwargs[key] = raw
        try:
            out = fn(**kwargs)
        except TypeError as exc:
            raise ParameterError(where, data, str(exc), source=source) from None
        except ParameterError as exc:
            raise ParameterError(f"{where}.{exc.field}", exc.value, exc.allowed,
                                 source=source) from None
    if d:
        key = next(iter(d))
        raise ParameterError(f"{where}.{key}", d[key], "is not a known key", source=source)
    return out


def _inputs(raw, unit, where, source):
    if raw is None:
        return None
    tables = raw if isinstance(raw, list) else [raw]
    parts = [input_from_dict(t, unit, f"{where}[{k}]" if len(tables) > 1 else where, source)
             for k, t in enumerate(tables)]
    return parts[0] if len(parts) == 1 else SumInput(parts)


_ROAD_TYPES = ("flat", "bump", "cosine_bump", "pothole", "step", "cleat", "sinusoidal",
               "iso8608")
_ROAD_LENGTHS = ("x0", "height", "length", "depth", "ramp", "amplitude", "wavelength", "dx",
                 "chamfer", "x_end", "x_start", "track_width")


def _road_one(data: dict, where: str, source):
    from .. import road as rd

    if not isinstance(data, dict):
        raise ParameterError(where, data, "must be a table", source=source)
    d = dict(data)
    kind = d.pop("type", "flat")
    if kind not in _ROAD_TYPES:
        raise ParameterError(f"{where}.type", kind, f"must be one of {_ROAD_TYPES}",
                             source=source)
    kw: dict[str, Any] = {}
    for key, raw in d.items():
        if key in _ROAD_LENGTHS:
            kw[key] = _si(raw, "m", f"{where}.{key}", source)
        elif key in ("phase", "phase_right"):
            kw[key] = _si(raw, "rad", f"{where}.{key}", source)
        else:
            kw[key] = raw
    classes = {"bump": rd.Bump, "cosine_bump": rd.CosineBump, "pothole": rd.Pothole,
               "step": rd.Step, "cleat": rd.Cleat, "sinusoidal": rd.SinusoidalRoad}
    try:
        if kind == "flat":
            return rd.FlatRoad(**kw)
        if kind == "iso8608":
            cls_ = kw.pop("road_class", "B")
            return rd.RandomProfile.iso8608(cls_, **kw)
        return classes[kind](**kw)
    except TypeError as exc:
        raise ParameterError(where, data, str(exc), source=source) from None
    except ParameterError as exc:
        raise ParameterError(f"{where}.{exc.field}", exc.value, exc.allowed,
                             source=source) from None


def _road(raw, source):
    if raw is None:
        return None
    tables = raw if isinstance(raw, list) else [raw]
    profiles = [_road_one(t, f"road[{k}]" if len(tables) > 1 else "road", source)
                for k, t in enumerate(tables)]
    if len(profiles) == 1 and type(profiles[0]).__name__ == "FlatRoad" and profiles[0].z0 == 0:
        return None
    total = profiles[0]
    for p in profiles[1:]:
        total = total + p
    return total


def _dataclass_from(cls, data, where, source, units: dict):
    if data is None:
        return cls()
    if not isinstance(data, dict):
        raise ParameterError(where, data, "must be a table", source=source)
    names = {f.name for f in dataclasses.fields(cls)}
    kw = {}
    for key, raw in data.items():
        if key not in names:
            raise ParameterError(f"{where}.{key}", raw, f"is not a known key; allowed: "
                                 f"{', '.join(sorted(names))}", source=source)
        unit = units.get(key)
        kw[key] = raw if unit is None else _si(raw, unit, f"{where}.{key}", source)
    try:
        return cls(**kw)
    except ParameterError as exc:
        raise ParameterError(exc.field, exc.value, exc.allowed, source=source) from None


_WIND_UNITS = {"speed": "m/s", "gust_speed": "m/s", "direction": "rad", "x_start": "m",
               "x_end": "m", "x_ramp": "m", "t_start": "s", "t_end": "s", "t_ramp": "s"}
_LIMIT_UNITS = {"max_roll": "rad", "max_sideslip": "rad", "sideslip_min_speed": "m/s",
                "max_yaw_rate": "rad/s", "max_two_wheel_lift_time": "s",
                "max_lift_height": "m", "max_speed": "m/s"}
_OPTION_UNITS = {"lateral_relaxation_length": "m", "longitudinal_relaxation_length": "m",
                 "low_speed_blend": "m/s", "low_speed_damping_ratio": "",
                 "brake_smoothing_speed": "m/s", "brake_hold_time": "s", "speed_kp": "1/s",
                 "speed_ki": "1/s^2"}


def _set_dotted(d: dict, dotted: str, value, source):
    keys = dotted.split(".")
    cur = d
    for k in keys[:-1]:
        nxt = cur.get(k)
        if not isinstance(nxt, dict):
            nxt = {}
            cur[k] = nxt
        cur = nxt
    cur[keys[-1]] = value


def _vehicle(data, base_dir: Path | None, source):
    if data is None:
        data = {}
    if isinstance(data, str):
        data = {"preset": data}
    if not isinstance(data, dict):
        raise ParameterError("vehicle", data, "must be a table or a preset name",
                             source=source)
    d = dict(data)
    preset = d.pop("preset", None)
    path = d.pop("path", None)
    tire_model = d.pop("tire_model", None)
    overrides = d.pop("overrides", {})
    if d:
        key = next(iter(d))
        raise ParameterError(f"vehicle.{key}", d[key], "is not a known key (preset, path, "
                             "tire_model, overrides)", source=source)
    if preset is not None and path is not None:
        raise ParameterError("vehicle", data, "give either preset or path", source=source)
    for key, value in (("preset", preset), ("path", path), ("tire_model", tire_model)):
        if value is not None and not isinstance(value, str):
            raise ParameterError(f"vehicle.{key}", value, "must be a string", source=source)
    if path is not None:
        p = Path(path)
        if not p.is_absolute() and base_dir is not None:
            p = base_dir / p
        name = str(p)
    else:
        name = preset or "thesis-sedan"
    car = load_vehicle(name)
    if overrides:
        if not isinstance(overrides, dict):
            raise ParameterError("vehicle.overrides", overrides, "must be a table",
                                 source=source)
        raw = car.to_dict()
        flat = {}

        def walk(prefix, obj):
            for k, v in obj.items():
                key = f"{prefix}.{k}" if prefix else k
                if isinstance(v, dict):
                    walk(key, v)
                else:
                    flat[key] = v

        walk("", overrides)
        for key, value in flat.items():
            cur = raw
            for part in key.split(".")[:-1]:
                if not isinstance(cur, dict) or part not in cur:
                    raise ParameterError(f"vehicle.overrides.{key}", value,
                                         "names no vehicle parameter", source=source)
                cur = cur[part]
            if not isinstance(cur, dict) or key.split(".")[-1] not in cur:
                raise ParameterError(f"vehicle.overrides.{key}", value,
                                     "names no vehicle parameter", source=source)
            _set_dotted(raw, key, value, source)
        raw = {k: v for k, v in raw.items()}
        car = vehicle_from_dict(_drop_none(raw), source=source)
    return car, tire_model


def _drop_none(d):
    if isinstance(d, dict):
        return {k: _drop_none(v) for k, v in d.items() if v is not None}
    return d


_TOP_KEYS = {"name", "description", "duration", "step", "output_interval", "integrator",
             "vehicle", "initial", "speed_control", "steering", "brake", "drive", "road",
             "friction", "wind", "environment", "limits", "options"}


def scenario_from_dict(data: dict, source: str | None = None,
                       base_dir: Path | None = None) -> Scenario:
    """Build a :class:`Scenario` from a dict as read from a scenario TOML file."""
    if not isinstance(data, dict):
        raise ParameterError("scenario", data, "must be a table", source=source)
    for key in data:
        if key not in _TOP_KEYS:
            raise ParameterError(key, data[key], f"is not a known key; allowed: "
                                 f"{', '.join(sorted(_TOP_KEYS))}", source=source)
    car, tire_model = _vehicle(data.get("vehicle"), base_dir, source)
    init = _section(data, "initial", source)
    speed = _si(init.pop("speed", 0.0), "m/s", "initial.speed", source)
    y0 = _si(init.pop("y", 0.0), "m", "initial.y", source)
    heading = _si(init.pop("heading", 0.0), "rad", "initial.heading", source)
    if init:
        key = next(iter(init))
        raise ParameterError(f"initial.{key}", init[key], "is not a known key (speed, y, "
                             "heading)", source=source)
    sc = data.get("speed_control")
    target = None
    if sc is not None:
        sc = _section(data, "speed_control", source)
        target = _si(sc.pop("target", speed), "m/s", "speed_control.target", source)
        if sc:
            key = next(iter(sc))
            raise ParameterError(f"speed_control.{key}", sc[key], "is not a known key (target)",
                                 source=source)
    env = _section(data, "environment", source)
    grade = _si(env.pop("grade", 0.0), "rad", "environment.grade", source)
    bank = _si(env.pop("bank", 0.0), "rad", "environment.bank", source)
    if env:
        key = next(iter(env))
        raise ParameterError(f"environment.{key}", env[key], "is not a known key (grade, bank)",
                             source=source)
    wind = None
    if data.get("wind") is not None:
        wind = _dataclass_from(Wind, data["wind"], "wind", source, _WIND_UNITS)
    kwargs = dict(
        vehicle=car,
        tire_model=tire_model,
        name=str(data.get("name", Path(source).stem if source else "scenario")),
        description=str(data.get("description", "")),
        duration=_si(data.get("duration", 10.0), "s", "duration", source),
        dt=_si(data.get("step", 1e-3), "s", "step", source),
        output_interval=_si(data.get("output_interval", 0.01), "s", "output_interval", source),
        integrator=data.get("integrator", "rk4"),
        speed=speed, target_speed=target, y0=y0, heading0=heading,
        steering=_inputs(data.get("steering"), "rad", "steering", source),
        drive_torque=_inputs(data.get("drive"), "N*m", "drive", source),
        brake_torque=_inputs(data.get("brake"), "N*m", "brake", source),
        road=_road(data.get("road"), source),
        friction=friction_from_dict(data.get("friction"), source=source),
        wind=wind, grade=grade, bank=bank,
        limits=_dataclass_from(Limits, data.get("limits"), "limits", source, _LIMIT_UNITS),
        options=_dataclass_from(ModelOptions, data.get("options"), "options", source,
                                _OPTION_UNITS),
        source=source,
    )
    try:
        return Scenario(**kwargs)
    except ParameterError as exc:
        key = _FILE_KEYS.get(exc.field.split(".", 1)[1] if exc.field.startswith("Scenario.")
                             else "")
        if key is not None:  # name the file's key and echo what the file says
            raw = _lookup(data, key)
            raise ParameterError(key, exc.value if raw is None else raw, exc.allowed,
                                 source=exc.source or source) from None
        if exc.source is None:
            raise ParameterError(exc.field, exc.value, exc.allowed, source=source) from None
        raise


#: Scenario fields and the scenario file's keys they come from (for error messages).
_FILE_KEYS = {"dt": "step", "duration": "duration", "output_interval": "output_interval",
              "integrator": "integrator", "speed": "initial.speed", "y0": "initial.y",
              "heading0": "initial.heading", "target_speed": "speed_control.target",
              "steering": "steering", "drive_torque": "drive", "brake_torque": "brake",
              "grade": "environment.grade", "bank": "environment.bank", "wind": "wind",
              "friction": "friction", "road": "road", "vehicle": "vehicle",
              "tire_model": "vehicle.tire_model"}


def _lookup(data: dict, key: str):
    """The raw value of a dotted ``key`` in the scenario's TOML table (None if absent)."""
    node = data
    for part in key.split("."):
        if not isinstance(node, dict) or part not in node:
            return None
        node = node[part]
    return node


def list_scenarios() -> list[str]:
    """Names of the scenarios shipped with vehdyn (``vehdyn.load_scenario(name)``)."""
    folder = resources.files("vehdyn.scenarios")
    return sorted(p.name[:-5] for p in folder.iterdir() if p.name.endswith(".toml"))


def scenario_path(name: str) -> Path:
    """Path of a shipped scenario file; ParameterError for an unknown name."""
    p = resources.files("vehdyn.scenarios") / f"{name}.toml"
    if not p.is_file():
        raise ParameterError("scenario", name, f"is not a shipped scenario or an existing .toml "
                             f"file; shipped: {list_scenarios()}")
    return Path(str(p))


def load_scenario(name_or_path: str | Path) -> Scenario:
    """Load a scenario from a shipped name (:func:`list_scenarios`) or a TOML file path."""
    p = Path(name_or_path)
    if not (p.suffix == ".toml" and p.is_file()):
        if p.suffix == ".toml":
            raise ParameterError("scenario", str(name_or_path), "no such file")
        p = scenario_path(str(name_or_path))
    try:
        with open(p, "rb") as fh:
            data = tomllib.load(fh)
    except (tomllib.TOMLDecodeError, UnicodeDecodeError) as exc:
        raise ParameterError("toml", str(p), f"is not valid TOML ({exc})", source=str(p)) from None
    return scenario_from_dict(data, source=str(p), base_dir=p.parent)
