"""Sweep parameters by dotted name: what a factor may change in a run, its unit, and how.

A factor names one parameter of a full-vehicle run by the path of frozen dataclasses that holds
it, starting from the :class:`vehdyn.full_vehicle.Scenario`:

- scenario fields: ``speed`` (the initial speed, and the held speed when the base scenario
  holds its initial speed), ``target_speed``, ``y0``, ``heading0``, ``grade``, ``bank``,
  ``duration``, ``dt``, ``output_interval``, ``integrator``, ``tire_model``;
- ``vehicle.<field>`` and deeper: ``vehicle.mass``, ``vehicle.front.spring_stiffness``,
  ``vehicle.front.tire.cornering_stiffness``, ``vehicle.aero.side_force_coefficient``, ...
  (:mod:`vehdyn.params`); ``vehicle`` itself takes preset names or vehicle files;
- ``wind.<field>`` (:class:`~vehdyn.full_vehicle.Wind`), ``options.<field>``,
  ``limits.<field>``; ``friction.base`` and ``friction.patches.<i>.<field>``
  (:class:`~vehdyn.road.friction.FrictionMap`);
- ``controller.<path>`` (the run's :class:`~vehdyn.control.SteeringSystem`:
  ``controller.afs.kp``, ``controller.driver.gain``, ``controller.reference.time_constant``,
  ``controller.sample_time``); ``steering`` takes ``conventional``, ``afs-pid``, ``afs-lqr``.

Two derived parameters are not fields of one dataclass:

- ``vehicle.tire.<field>`` sets the field on the tires of both axles;
- ``vehicle.cg_shift`` [m] moves the CG forward by the value at a constant wheelbase
  (``a - s``, ``b + s``); the inertias are kept.

Every change goes through the dataclasses' ``replace``, so a value the model cannot take
raises the dataclass's own :class:`vehdyn.ParameterError`.
"""

from __future__ import annotations

import dataclasses
import difflib
from typing import Any

from ..errors import ParameterError

__all__ = ["parameter_names", "check_name", "unit_of", "apply_changes", "change_tree",
           "CATEGORICAL", "DERIVED"]

#: Factors whose levels are names, not numbers.
CATEGORICAL = ("vehicle", "steering", "integrator", "tire_model")
#: Derived factors (see the module docstring) and their units.
DERIVED = {"vehicle.cg_shift": "m"}

_SCENARIO_UNITS = {"speed": "m/s", "target_speed": "m/s", "y0": "m", "heading0": "rad",
                   "grade": "rad", "bank": "rad", "duration": "s", "dt": "s",
                   "output_interval": "s"}
_FRICTION_UNITS = {"base": "", "mu": "", "x0": "m", "x1": "m", "y0": "m", "y1": "m", "ramp": "m"}
_CONTROLLER_UNITS = {
    "sample_time": "s", "kp": "s", "ki": "", "kd": "s^2", "kaw": "1/s", "derivative_filter": "s",
    "q_v": "", "q_r": "", "q_i": "", "r_u": "", "preview_time": "s", "min_preview": "m",
    "gain": "", "delay": "s", "lag": "s", "max_angle": "rad", "max_rate": "rad/s",
    "time_constant": "s", "margin": "", "mu": "",
}


def _scenario_tables():
    from ..scenarios import _LIMIT_UNITS, _OPTION_UNITS, _WIND_UNITS

    return {"wind": _WIND_UNITS, "limits": _LIMIT_UNITS, "options": _OPTION_UNITS}


def _numeric_fields(obj, prefix: str, units: dict | None, out: dict) -> None:
    """Add ``prefix.field -> unit`` for the numeric fields of a dataclass, recursively."""
    for f in dataclasses.fields(obj):
        val = getattr(obj, f.name)
        name = f"{prefix}.{f.name}"
        if dataclasses.is_dataclass(val) and not isinstance(val, type):
            _numeric_fields(val, name, units, out)
        elif isinstance(val, tuple):
            for i, item in enumerate(val):
                if dataclasses.is_dataclass(item):
                    _numeric_fields(item, f"{name}.{i}", units, out)
        elif "unit" in f.metadata:
            out[name] = f.metadata["unit"]
        elif isinstance(val, bool):
            continue
        elif isinstance(val, (int, float)) or (val is None and units and f.name in units):
            out[name] = (units or {}).get(f.name, _CONTROLLER_UNITS.get(f.name, ""))
        elif f.name == "model" and isinstance(val, str):
            out[name] = None  # a tire model name


def parameter_names(scenario, controller=None) -> dict[str, str | None]:
    """Every dotted name a factor may take for runs of ``scenario`` with ``controller``.

    Returns ``{name: SI unit}`` (``""`` for dimensionless, None for a name-valued factor).
    """
    from ..full_vehicle import Wind
    from ..road.friction import uniform_friction

    names: dict[str, str | None] = dict(_SCENARIO_UNITS)
    for c in CATEGORICAL:
        names[c] = None
    names.update(DERIVED)
    _numeric_fields(scenario.vehicle, "vehicle", None, names)
    tire = scenario.vehicle.front.tire
    for f in dataclasses.fields(tire):
        if "unit" in f.metadata:
            names[f"vehicle.tire.{f.name}"] = f.metadata["unit"]
    tables = _scenario_tables()
    _numeric_fields(scenario.wind or Wind(), "wind", tables["wind"], names)
    _numeric_fields(scenario.options, "options", tables["options"], names)
    _numeric_fields(scenario.limits, "limits", tables["limits"], names)
    fric = scenario.friction or uniform_friction(1.0)
    names["friction.base"] = ""
    for i in range(len(fric.patches)):
        for key in ("mu", "x0", "x1", "y0", "y1", "ramp"):
            names[f"friction.patches.{i}.{key}"] = _FRICTION_UNITS[key]
    if controller is not None and dataclasses.is_dataclass(controller):
        _numeric_fields(controller, "controller", _CONTROLLER_UNITS, names)
        if getattr(controller, "afs", "x") is None:  # conventional: the AFS laws' fields too
            from ..control import LQRAFS, PIDAFS

            for law in (PIDAFS(), LQRAFS()):
                _numeric_fields(law, "controller.afs", _CONTROLLER_UNITS, names)
    names.pop("controller.afs.kind", None)
    names.pop("controller.driver.kind", None)
    return names


def check_name(name: str, names: dict, where: str = "factors") -> None:
    """ParameterError naming ``name`` and its closest known names when it is not a factor."""
    if name in names:
        return
    close = difflib.get_close_matches(name, list(names), n=5, cutoff=0.5)
    last = name.rsplit(".", 1)[-1]
    close += [n for n in names if n.rsplit(".", 1)[-1] == last and n not in close][:5]
    hint = f"close matches: {', '.join(close)}" if close else (
        "see vehdyn.sweep.parameter_names(scenario) for the names")
    raise ParameterError(f"{where}.{name}", name, f"is not a sweep parameter; {hint}")


def unit_of(name: str, names: dict) -> str | None:
    """SI unit of a factor (``""`` dimensionless, None for names)."""
    return names.get(name, "")


def change_tree(changes: dict) -> dict:
    """Nest ``{"vehicle.front.tire.mu": 0.9, "speed": 20}`` into a tree of dicts by name part."""
    tree: dict = {}
    for name, value in changes.items():
        parts = name.split(".")
        cur = tree
        for part in parts[:-1]:
            cur = cur.setdefault(part, {})
            if not isinstance(cur, dict):
                raise ParameterError(f"factors.{name}", value,
                                     f"conflicts with a factor on {part}")
        cur[parts[-1]] = value
    return tree


def _default_part(obj, key: str):
    """The object a change below a None field starts from (no wind: calm air, ...)."""
    from ..full_vehicle import Wind
    from ..road.friction import uniform_friction

    if key == "wind":
        return Wind()
    if key == "friction":
        return uniform_friction(1.0)
    return None


def _apply(obj, tree: dict, where: str):
    from ..params import Vehicle

    if isinstance(obj, tuple):
        items = list(obj)
        for key, sub in tree.items():
            i = int(key)
            items[i] = _apply(items[i], sub, f"{where}.{key}") if isinstance(sub, dict) else sub
        return tuple(items)
    kw: dict[str, Any] = {}
    if isinstance(obj, Vehicle):
        tree = dict(tree)
        both = tree.pop("tire", None)
        shift = tree.pop("cg_shift", None)
        if both is not None:
            for axle in ("front", "rear"):
                sub = tree.setdefault(axle, {})
                tire = sub.setdefault("tire", {})
                for k, v in both.items():
                    tire.setdefault(k, v)
        if shift is not None:
            a = tree.get("a", obj.a)
            b = tree.get("b", obj.b)
            tree["a"], tree["b"] = a - shift, b + shift
    for key, sub in tree.items():
        if isinstance(sub, dict):
            cur = getattr(obj, key)
            if cur is None:
                cur = _default_part(obj, key)
                if cur is None:
                    continue  # e.g. controller.afs.* on a conventional run: nothing to tune
            kw[key] = _apply(cur, sub, f"{where}.{key}")
        else:
            kw[key] = sub
    if not kw:
        return obj
    if hasattr(obj, "replace"):
        return obj.replace(**kw)
    return dataclasses.replace(obj, **kw)


def apply_changes(scenario, controller, tree: dict, *, hold_speed: bool):
    """``(scenario, controller)`` of one run with the changes of ``tree`` applied.

    ``tree`` is a :func:`change_tree` without the categorical factors (``vehicle`` as a whole
    and ``steering`` are chosen before); ``hold_speed`` makes ``speed`` set ``target_speed``
    too (the base scenario holds its initial speed).
    """
    tree = dict(tree)
    ctrl_tree = tree.pop("controller", None)
    if hold_speed and "speed" in tree and "target_speed" not in tree:
        tree["target_speed"] = tree["speed"]
    if "friction" in tree:
        sub = dict(tree["friction"])
        if "mu" in sub:
            sub["base"] = sub.pop("mu")
        tree["friction"] = sub
    scn = _apply(scenario, tree, "scenario") if tree else scenario
    if ctrl_tree:
        if controller is None:
            raise ParameterError("factors.controller", sorted(ctrl_tree),
                                 "the base runs have no controller to change")
        controller = _apply(controller, ctrl_tree, "controller")
    return scn, controller
