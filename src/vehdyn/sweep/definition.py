"""The description of a sweep, in Python (:class:`Sweep`) and in TOML (:func:`load_sweep`).

A sweep file (see ``vehdyn/sweeps/*.toml``, which document every key)::

    [sweep]
    name = "crosswind-monte-carlo"
    design = "monte-carlo"        # grid, lhs, sobol, monte-carlo, saltelli
    n = 1000                      # samples of a sampled design (not for a grid)
    seed = 1
    metrics = ["peak_lateral_deviation", "peak:yaw_rate", "rms:roll"]
    keep_histories = false        # true (the metrics' columns) or a list of columns
    controller_design = "nominal" # controllers designed on the base car, or "per-run"

    [base]                        # a scenario, or a case of a study
    scenario = "crosswind-gust"   # shipped name or path (relative to this file)
    # study = "default"  case = "crosswind-dry-hold"

    [base.set]                    # fixed changes of the base, by dotted name
    integrator = "semi_implicit_euler"

    [factors]                     # dotted names (vehdyn.sweep.parameter_names)
    speed = ["60 km/h", "80 km/h", "100 km/h"]                       # levels
    "vehicle.mass" = { distribution = "normal", mean = "1500 kg", std = "60 kg" }
    "vehicle.cg_shift" = { low = "-0.1 m", high = "0.1 m", levels = 5 }  # a linspace grid

Values may carry units (``"100 km/h"``); bare numbers are SI. Distributions: ``normal``
(``mean``, ``std``), ``uniform`` (``low``, ``high``), ``lognormal`` (``mean``, ``std`` of the
quantity), ``truncated-normal`` (``mean``, ``std``, ``low``, ``high``).
"""

from __future__ import annotations

import tomllib
from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path
from typing import Any

import numpy as np

from ..errors import ParameterError
from ..units import to_si
from . import metrics as M
from .designs import Levels, distribution_from, make_design
from .engine import BaseRuns, RunPlan
from .factors import CATEGORICAL, apply_changes, change_tree, check_name, parameter_names

__all__ = ["Sweep", "StudyCase", "load_sweep", "list_sweeps", "resolve_base"]


@dataclass(frozen=True)
class StudyCase:
    """A case of a steering study as the base of a sweep (``study`` a name or a path, or a
    :class:`vehdyn.study.Study`); ``steering`` the default steering system of its runs."""

    study: Any = "default"
    case: str = ""
    steering: str = "conventional"


def _steering_levels(scn, sample_time=None):
    from ..control import LQRAFS, PIDAFS, OpenLoopDriver, SteeringSystem

    ts = sample_time or max(scn.output_interval, scn.dt)
    ts = min(max(ts, 1e-4), 0.1)
    return {name: SteeringSystem(driver=OpenLoopDriver(), afs=afs, sample_time=ts)
            for name, afs in (("conventional", None), ("afs-pid", PIDAFS()),
                              ("afs-lqr", LQRAFS()))}


def resolve_base(base, controller=None, source_dir: Path | None = None) -> BaseRuns:
    """:class:`BaseRuns` of a Scenario, a scenario name/path or a :class:`StudyCase`."""
    from ..control import ReferenceModel
    from ..full_vehicle import Scenario

    if isinstance(base, StudyCase):
        return _study_base(base, source_dir)
    if isinstance(base, (str, Path)):
        from ..scenarios import load_scenario

        p = Path(base)
        if source_dir is not None and p.suffix == ".toml" and not p.is_absolute():
            p = source_dir / p
        base = load_scenario(str(p) if p.suffix == ".toml" else str(base))
    if not isinstance(base, Scenario):
        raise ParameterError("base", type(base).__name__, "a vehdyn.full_vehicle.Scenario, a "
                             "scenario name or path, or a vehdyn.sweep.StudyCase")
    levels = _steering_levels(base)
    if controller is not None:
        if not hasattr(controller, "pack"):
            raise ParameterError("controller", controller, "None or an object with .pack")
        levels = {"base": controller, **levels}
        default = "base"
    else:
        levels = {"none": None, **levels}
        default = "none"
    ctx = M.MetricContext(path=None, y0=base.y0, heading0=base.heading0,
                          reference=ReferenceModel(),
                          sample_time=levels["conventional"].sample_time)
    return BaseRuns(base, levels, default, ctx, label=base.name,
                    description={"scenario": base.describe()})


def _study_base(sc: StudyCase, source_dir) -> BaseRuns:
    from ..study import STEERING_SYSTEMS, Study, load_study
    from ..study.full_vehicle_case import scenario_for

    study = sc.study
    if not isinstance(study, Study):
        p = Path(str(study))
        if source_dir is not None and p.suffix == ".toml" and not p.is_absolute():
            p = source_dir / p
        study = load_study(str(p) if p.suffix == ".toml" else str(study))
    names = [c.name for c in study.cases]
    if sc.case not in names:
        raise ParameterError("base.case", sc.case, f"must be a case of study {study.name}: "
                             + ", ".join(names))
    case = study.cases[names.index(sc.case)]
    if sc.steering not in STEERING_SYSTEMS:
        raise ParameterError("base.steering", sc.steering,
                             f"must be one of {', '.join(STEERING_SYSTEMS)}")
    scn = scenario_for(study, case)
    controllers = {s: study.system(case, s) for s in STEERING_SYSTEMS}
    path, track = study.track(case)
    ctx = M.MetricContext(path=path, y0=scn.y0, heading0=scn.heading0,
                          cones=None if track is None else track.cones,
                          body=study.body() if track is not None else None,
                          reference=study.reference, sample_time=study.sample_time)
    return BaseRuns(scn, controllers, sc.steering, ctx, label=f"{study.name}/{case.name}",
                    description={"study": study.name, "case": case.describe(),
                                 "source": study.source})


@dataclass
class Sweep:
    """A sweep: base runs, factors, design, metrics (see the module docstring).

    ``factors`` maps dotted names to level lists or distributions
    (:class:`~vehdyn.sweep.designs.Normal`, ...); ``set`` maps dotted names to fixed values
    applied to the base; ``keep_histories`` True keeps the metrics' columns (or give a list).
    """

    base: Any
    factors: dict
    design: str = "grid"
    n: int | None = None
    seed: int = 0
    metrics: tuple = ("final:yaw_rate", "peak:lateral_acceleration", "rms:roll")
    keep_histories: Any = False
    set: dict = field(default_factory=dict)
    controller: Any = None
    controller_design: str = "nominal"
    chunk_size: int | None = None
    name: str = "sweep"
    description: str = ""
    source: str | None = None

    def plan(self):
        """``(design, plan)``: the runs and everything a worker needs to evaluate them."""
        try:
            return self._plan()
        except ParameterError as exc:
            if self.source and exc.source is None:
                raise ParameterError(exc.field, exc.value, exc.allowed,
                                     source=self.source) from None
            raise

    def _plan(self):
        src_dir = Path(self.source).parent if self.source else None
        base = resolve_base(self.base, self.controller, src_dir)
        if self.controller_design not in ("nominal", "per-run"):
            raise ParameterError("controller_design", self.controller_design,
                                 "must be nominal or per-run")
        any_ctrl = next((c for c in base.controllers.values() if c is not None), None)
        names = parameter_names(base.scenario, any_ctrl)
        if self.set:
            for k in self.set:
                check_name(k, names, "set")
                if k in ("vehicle", "steering"):
                    raise ParameterError(f"set.{k}", self.set[k], "give it as a one-level "
                                         "factor")
            scn, _ = apply_changes(base.scenario, None, change_tree(dict(self.set)),
                                   hold_speed=base.hold_speed)
            base.scenario = scn
        if not isinstance(self.factors, dict) or not self.factors:
            raise ParameterError("factors", self.factors, "must name at least one factor (an "
                                 "empty design has no runs)")
        for k in self.factors:
            check_name(k, names)
        design = make_design(self.factors, self.design, self.n, self.seed)
        if design.n_runs < 1:
            raise ParameterError("factors", list(self.factors), "the design has no runs")
        self._check_levels(base, design)
        mets = M.parse_metrics(self.metrics)
        cols = sorted({c for m in mets for c in m.needs})
        hist = self.keep_histories
        if hist is True:
            hist = tuple(cols)
        elif not hist:
            hist = ()
        else:
            hist = tuple(hist)
            from ..full_vehicle import COLUMN_UNITS

            for c in hist:
                if c not in COLUMN_UNITS or c == "time":
                    raise ParameterError("keep_histories", c, "is not a result column")
        cols = sorted(set(cols) | set(hist))
        plan = RunPlan(base, dict(design.values), mets, tuple(cols), hist,
                       self.controller_design)
        return design, plan

    def _check_levels(self, base, design) -> None:
        """The extremes of every numeric factor applied alone to the base (early errors)."""
        from ..params import load_vehicle

        for name, vals in design.values.items():
            if name == "vehicle":
                for v in np.unique(vals.astype(str)):
                    load_vehicle(str(v))
                continue
            if name == "steering":
                for v in np.unique(vals.astype(str)):
                    if v not in base.controllers:
                        raise ParameterError("factors.steering", v, "must be one of "
                                             + ", ".join(base.controllers))
                continue
            if name in CATEGORICAL:
                for v in np.unique(vals.astype(str)):
                    apply_changes(base.scenario, None, change_tree({name: str(v)}),
                                  hold_speed=base.hold_speed)
                continue
            if name.startswith("controller."):
                continue
            for which, v in (("lowest", float(np.min(vals))), ("highest", float(np.max(vals)))):
                try:
                    apply_changes(base.scenario, None, change_tree({name: v}),
                                  hold_speed=base.hold_speed)
                except ParameterError as exc:
                    raise ParameterError(f"factors.{name}", v, f"({which} value of the design) "
                                         f"{exc.allowed} [{exc.field}]") from None


# ------------------------------------------------------------------ TOML ---------------
def list_sweeps() -> list[str]:
    """Names of the sweep files shipped with vehdyn (``vehdyn/sweeps/*.toml``)."""
    d = resources.files("vehdyn") / "sweeps"
    return sorted(p.name[:-5] for p in d.iterdir() if p.name.endswith(".toml"))


def _sweep_path(name_or_path) -> Path:
    p = Path(str(name_or_path))
    if p.suffix == ".toml" or p.exists():
        if not p.is_file():
            raise ParameterError("sweep", str(name_or_path), "an existing .toml file or one of "
                                 + ", ".join(list_sweeps()))
        return p
    shipped = resources.files("vehdyn") / "sweeps" / f"{name_or_path}.toml"
    if not shipped.is_file():
        raise ParameterError("sweep", str(name_or_path), "a .toml file or one of "
                             + ", ".join(list_sweeps()))
    return Path(str(shipped))


def _pop_table(d: dict, key: str, src) -> dict:
    t = d.pop(key, {})
    if not isinstance(t, dict):
        raise ParameterError(key, t, "must be a table", source=src)
    return dict(t)


def _done(d: dict, where: str, src) -> None:
    if d:
        k = next(iter(d))
        raise ParameterError(f"{where}.{k}" if where else k, d[k], "is not a known key",
                             source=src)


def load_sweep(name_or_path) -> Sweep:
    """Read a sweep TOML file (a path or the name of a shipped sweep); every error is a
    :class:`vehdyn.ParameterError` naming the file and the key."""
    path = _sweep_path(name_or_path)
    src = str(path)
    try:
        data = tomllib.loads(path.read_text())
    except tomllib.TOMLDecodeError as exc:
        raise ParameterError("toml", src, f"is not valid TOML ({exc})", source=src) from None
    try:
        return _from_dict(data, src, path.parent)
    except ParameterError as exc:
        if exc.source is None:
            raise ParameterError(exc.field, exc.value, exc.allowed, source=src) from None
        raise


def _from_dict(data: dict, src: str, folder: Path) -> Sweep:
    d = dict(data)
    top = _pop_table(d, "sweep", src)
    base_t = _pop_table(d, "base", src)
    fac_t = _pop_table(d, "factors", src)
    _done(d, "", src)
    set_t = _pop_table(base_t, "set", src)
    if "scenario" in base_t and ("study" in base_t or "case" in base_t):
        raise ParameterError("base", sorted(base_t), "give either scenario or study and case")
    if "scenario" in base_t:
        sc = base_t.pop("scenario")
        p = Path(str(sc))
        base: Any = str(folder / p) if p.suffix == ".toml" and not p.is_absolute() else str(sc)
    elif "case" in base_t:
        study = base_t.pop("study", "default")
        p = Path(str(study))
        if p.suffix == ".toml" and not p.is_absolute():
            study = str(folder / p)
        base = StudyCase(study, str(base_t.pop("case")), str(base_t.pop("steering",
                                                                          "conventional")))
    else:
        raise ParameterError("base", base_t, "needs scenario = NAME, or study and case")
    _done(base_t, "base", src)
    resolved = resolve_base(base)
    any_ctrl = next((c for c in resolved.controllers.values() if c is not None), None)
    names = parameter_names(resolved.scenario, any_ctrl)

    def conv(name):
        unit = names.get(name, "")

        def f(raw, where):
            if unit is None:
                return raw
            return to_si(raw, unit or None, field=where)
        return f

    fixed = {}
    for k, v in set_t.items():
        check_name(k, names, "base.set")
        fixed[k] = conv(k)(v, f"base.set.{k}")
    factors: dict = {}
    for k, spec in fac_t.items():
        check_name(k, names, "factors")
        where = f"factors.{k}"
        factors[k] = _factor(spec, conv(k), where, names.get(k, "") is None)
    metrics = top.pop("metrics", list(Sweep.metrics))
    if not isinstance(metrics, list):
        raise ParameterError("sweep.metrics", metrics, "must be a list of metric strings")
    n = top.pop("n", None)
    seed = top.pop("seed", 0)
    chunk = top.pop("chunk_size", None)
    for key, v in (("n", n), ("seed", seed), ("chunk_size", chunk)):
        if v is not None and (isinstance(v, bool) or not isinstance(v, int)):
            raise ParameterError(f"sweep.{key}", v, "must be an integer")
    sw = Sweep(base=base, factors=factors, design=str(top.pop("design", "grid")), n=n,
               seed=seed, metrics=tuple(metrics),
               keep_histories=top.pop("keep_histories", False), set=fixed,
               controller_design=str(top.pop("controller_design", "nominal")),
               chunk_size=chunk, name=str(top.pop("name", Path(src).stem)),
               description=str(top.pop("description", "")), source=src)
    _done(top, "sweep", src)
    return sw


def _factor(spec, conv, where: str, categorical: bool):
    if isinstance(spec, list):
        if not spec:
            raise ParameterError(where, spec, "must hold at least one level (an empty design "
                                 "has no runs)")
        if categorical:
            return Levels(tuple(str(v) for v in spec))
        return Levels(tuple(conv(v, f"{where}[{i}]") for i, v in enumerate(spec)))
    if isinstance(spec, dict):
        if "distribution" in spec:
            if categorical:
                raise ParameterError(where, spec, "a name-valued factor takes a list of levels")
            return distribution_from(spec, conv, where)
        if "levels" in spec:
            d = dict(spec)
            k = d.pop("levels")
            if isinstance(k, list):
                out = _factor(k, conv, where, categorical)
            else:
                if isinstance(k, bool) or not isinstance(k, int) or k < 1:
                    raise ParameterError(f"{where}.levels", k, "must be an integer >= 1 or a "
                                         "list")
                for key in ("low", "high"):
                    if key not in d:
                        raise ParameterError(f"{where}.{key}", None, "is required with "
                                             "levels = N")
                lo, hi = conv(d.pop("low"), f"{where}.low"), conv(d.pop("high"), f"{where}.high")
                if k > 1 and not hi > lo:
                    raise ParameterError(f"{where}.high", hi, f"must be > low ({lo:g})")
                out = Levels(tuple(np.linspace(lo, hi, k).tolist()))
            _done(d, where, None)
            return out
    raise ParameterError(where, spec, "must be a list of levels, {distribution = ...} or "
                         "{low, high, levels = N}")
