"""The runs of a sweep and the evaluation of one chunk of them (the unit of work of every
executor): build the chunk's scenarios, run them through the compiled batch
:func:`vehdyn.full_vehicle.simulate_many`, and reduce them to metrics at once.

A chunk's runs are grouped by what one batch must share (road, friction map, duration, step,
output interval, integrator); a factor on the friction map makes groups of runs with equal
maps. The result of a run depends only on its own parameters: any chunking, any executor and
any number of threads give the same numbers bit for bit.
"""

from __future__ import annotations

import math
import time as _time
from dataclasses import dataclass, field

import numpy as np

from ..errors import ParameterError
from . import metrics as M
from .factors import CATEGORICAL, apply_changes, change_tree

__all__ = ["BaseRuns", "RunPlan", "ChunkResult", "evaluate_chunk", "PackedController"]


class PackedController:
    """A controller packed once (on the nominal vehicle): ``pack`` returns the same arrays
    whatever vehicle the run has -- the controller a production car carries, designed on the
    nominal car and facing each sampled one."""

    def __init__(self, cp: np.ndarray, n_mem: int, name: str = "controller"):
        self.cp = cp
        self.n_mem = int(n_mem)
        self.name = name

    def pack(self, vehicle, dt):
        return self.cp, self.n_mem


@dataclass
class BaseRuns:
    """The base of a sweep: the scenario, the controllers by steering level, and what the study
    metrics measure against."""

    scenario: object
    controllers: dict
    default_steering: str
    context: M.MetricContext
    label: str = ""
    description: dict = field(default_factory=dict)

    @property
    def hold_speed(self) -> bool:
        s = self.scenario
        v = s.target_speed
        return isinstance(v, (int, float)) and abs(v - s.speed) < 1e-9


@dataclass
class RunPlan:
    """Everything a worker needs to evaluate any chunk of a sweep (picklable)."""

    base: BaseRuns
    values: dict  # factor name -> flat array of n_runs values
    metrics: tuple
    columns: tuple
    histories: tuple = ()
    controller_design: str = "nominal"

    @property
    def n_runs(self) -> int:
        return int(next(iter(self.values.values())).size) if self.values else 1


@dataclass
class ChunkResult:
    """Metrics (``name -> (runs,)``), status codes, stop times and kept histories of a chunk."""

    start: int
    stop: int
    metrics: dict
    status: np.ndarray
    stop_time: np.ndarray
    histories: dict
    time: np.ndarray
    wall_time: float
    compiled_time: float


_NOMINAL_CACHE: dict = {}


def _vehicle_level(name):
    from ..params import load_vehicle

    return load_vehicle(name)


def _scenario_of(plan: RunPlan, k: int):
    """``(scenario, nominal scenario, controller changes)`` of run ``k`` (all but steering)."""
    base = plan.base
    scn = base.scenario
    changes = {}
    for name, vals in plan.values.items():
        v = vals[k]
        if name == "vehicle":
            scn = scn.replace(vehicle=_vehicle_level(str(v)))
        elif name == "steering":
            continue
        elif name in CATEGORICAL:
            changes[name] = str(v)
        else:
            changes[name] = float(v)
    nominal = scn
    tree = change_tree(changes) if changes else {}
    ctrl_tree = tree.pop("controller", None)
    try:
        scn, _ = apply_changes(scn, None, tree, hold_speed=base.hold_speed)
    except ParameterError as exc:
        raise ParameterError(exc.field, exc.value, f"{exc.allowed} (run {k}: "
                             + ", ".join(f"{n} = {plan.values[n][k]!r}" for n in plan.values)
                             + ")") from None
    return scn, nominal, ctrl_tree


def build_run(plan: RunPlan, k: int, memo: dict | None = None):
    """``(scenario, controller, context)`` of run ``k``. ``memo`` (a dict) shares the
    scenario of runs that differ only in their steering system (levels crossed with samples)."""
    base = plan.base
    steering = str(plan.values["steering"][k]) if "steering" in plan.values \
        else base.default_steering
    if steering not in base.controllers:
        raise ParameterError("factors.steering", steering,
                             f"must be one of {', '.join(base.controllers)}")
    if memo is not None:
        key = tuple(vals[k] for name, vals in plan.values.items() if name != "steering")
        hit = memo.get(key)
        if hit is None:
            hit = memo[key] = _scenario_of(plan, k)
        scn, nominal, ctrl_tree = hit
    else:
        scn, nominal, ctrl_tree = _scenario_of(plan, k)
    ctrl = base.controllers[steering]
    if ctrl_tree and ctrl is not None:
        ctrl = apply_changes(scn, ctrl, {"controller": ctrl_tree}, hold_speed=False)[1]
    if ctrl is not None and plan.controller_design == "nominal":
        key = (id(ctrl), id(nominal.vehicle), nominal.dt) if not ctrl_tree else None
        packed = _NOMINAL_CACHE.get(key) if key is not None else None
        if packed is None:
            cp, n_mem = ctrl.pack(nominal.vehicle, nominal.dt)
            packed = PackedController(np.ascontiguousarray(cp, np.float64), n_mem,
                                      getattr(ctrl, "name", "controller"))
            if key is not None:
                if len(_NOMINAL_CACHE) > 256:
                    _NOMINAL_CACHE.clear()
                _NOMINAL_CACHE[key] = (packed, ctrl, nominal.vehicle)  # keep the ids alive
        else:
            packed = packed[0]
        ctrl = packed
    ctx = base.context
    if ctx.reference is not None and ctx.reference_parameters is None:
        ctx = _context_for(base, nominal.vehicle)
    if ctx.path is None and (scn.y0 != ctx.y0 or scn.heading0 != ctx.heading0):
        from dataclasses import replace

        ctx = replace(ctx, y0=scn.y0, heading0=scn.heading0)  # the run's own start line
    return scn, ctrl, ctx


_CTX_CACHE: dict = {}


def _context_for(base: BaseRuns, vehicle) -> M.MetricContext:
    """The base context with the reference model's bicycle quantities of ``vehicle``."""
    from dataclasses import replace

    from ..control import SteeringSystem

    hit = _CTX_CACHE.get((id(base.context), id(vehicle)))
    if hit is not None:
        return hit[0]
    ctx = replace(base.context,
                  reference_parameters=SteeringSystem().reference_parameters(vehicle))
    _CTX_CACHE[(id(base.context), id(vehicle))] = (ctx, base.context, vehicle)
    return ctx


def _group_key(s):
    return (id(s.road), s.friction, s.duration, s.dt, s.output_interval, s.integrator)


def evaluate_chunk(plan: RunPlan, start: int, stop: int) -> ChunkResult:
    """Build, simulate and reduce runs ``start..stop-1`` of ``plan``."""
    from ..full_vehicle import simulate_many

    t0 = _time.perf_counter()
    n = stop - start
    memo: dict = {}
    runs = [build_run(plan, k, memo) for k in range(start, stop)]
    groups: dict = {}
    for j, (scn, _c, _x) in enumerate(runs):
        groups.setdefault(_group_key(scn), []).append(j)
    metrics = {m.name: np.empty(n) for m in plan.metrics}
    status = np.zeros(n, dtype=np.int8)
    stop_time = np.empty(n)
    histories: dict = {}
    time = None
    compiled = 0.0
    for idx in groups.values():
        fric = runs[idx[0]][0].friction
        scns = [runs[j][0] if runs[j][0].friction is fric else
                runs[j][0].replace(friction=fric) for j in idx]
        ctrls = [runs[j][1] for j in idx]
        res = simulate_many(scns, controllers=ctrls if any(c is not None for c in ctrls)
                            else None, columns=plan.columns)
        compiled += res.wall_time
        # rows after a stop hold NaN: a run's valid rows end at its first non-finite value
        n_rows = np.full(len(idx), res.time.size, dtype=np.int64)
        stack = np.stack([res.data[c] for c in plan.columns])
        nv = M.valid_rows(stack, n_rows)
        vals = M.reduce_chunk(plan.metrics, res.data, res.time, nv, [runs[j][2] for j in idx])
        ii = np.asarray(idx)
        for name, v in vals.items():
            metrics[name][ii] = v
        status[ii] = res.status
        stop_time[ii] = np.where(res.status == 0, math.nan, res.stop_time)
        if plan.histories:
            if time is None:
                time = res.time
                for c in plan.histories:
                    histories[c] = np.full((n, time.size), np.nan)
            if res.time.size != time.size:
                raise ParameterError("keep_histories", list(plan.histories),
                                     "needs runs of one duration and output interval")
            for c in plan.histories:
                histories[c][ii] = res.data[c]
    return ChunkResult(start, stop, metrics, status, stop_time, histories,
                       time if time is not None else np.empty(0),
                       _time.perf_counter() - t0, compiled)
