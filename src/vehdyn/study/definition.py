"""A steering study: cases (speed, road, wind, driver, path) x steering systems, from TOML.

A study file (see ``vehdyn/studies/default.toml``, which documents every key) has

- ``[study]``: ``name``, ``description``, ``vehicle`` (preset or path), ``vehicle_width``,
  ``body_front``/``body_rear`` (body outline ahead of/behind the CG, for cone hits),
  ``dt`` (integration step), ``sample_time`` (controller), ``steering`` (the systems:
  ``conventional``; ``afs-pid``, ``afs-lqr`` with the adhesion estimate; the same with
  ``-oracle``, the simulator's true friction, an upper bound no car has, or ``-nominal``, a
  fixed nominal adhesion);
- ``[reference]``, ``[adhesion]``, ``[actuator]``, ``[afs-pid]``, ``[afs-lqr]``: the reference
  model, the adhesion estimate's parameters, the AFS actuator limits and the two
  controllers' gains;
- ``[drivers.<name>]``: ``type = "open-loop"`` (holds the wheel at ``steering_wheel``) or
  ``"pure-pursuit"`` (preview_time, min_preview, gain, delay, lag, max_angle, max_rate);
- ``[[cases]]``: ``name``, ``description``, ``speed``, ``duration``, ``driver``, ``path``
  (``straight``, ``iso3888-1``, ``iso3888-2``), ``steering_wheel`` (held angle),
  ``[cases.friction]`` (:func:`vehdyn.road.friction.friction_from_dict`), ``[cases.wind]``
  (``speed``, ``direction``, ``x_start``, ``x_end``, ``ramp``, ``base``) and
  ``[cases.braking]`` (``torque``, ``start``, ``ramp``).

Values may carry units (``"100 km/h"``, ``"3 deg"``); bare numbers are SI.
"""

from __future__ import annotations

import math
import tomllib
from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path as FsPath

import numpy as np

from ..control import (
    LQRAFS,
    PIDAFS,
    ActuatorLimits,
    AdhesionEstimator,
    OpenLoopDriver,
    PurePursuitDriver,
    ReferenceModel,
    SteeringSystem,
)
from ..errors import ParameterError, check_finite
from ..io import safe_name
from ..maneuvers.paths import ConeTrack, Path, iso3888_1, iso3888_2, straight
from ..units import to_si

__all__ = ["Study", "Case", "WindSpec", "BrakingSpec", "load_study", "list_studies",
           "STEERING_SYSTEMS", "DEFAULT_STEERING"]

#: The steering systems a study may run: conventional steering, and each AFS law with the
#: adhesion estimate (no suffix), the oracle (true friction: an upper bound) or a fixed
#: nominal adhesion.
STEERING_SYSTEMS = ("conventional", "afs-pid", "afs-lqr", "afs-pid-oracle", "afs-lqr-oracle",
                    "afs-pid-nominal", "afs-lqr-nominal")
#: The default study's systems: conventional, both laws with the estimate, and with the oracle.
DEFAULT_STEERING = ("conventional", "afs-pid", "afs-lqr", "afs-pid-oracle", "afs-lqr-oracle")
PATHS = ("straight", "iso3888-1", "iso3888-2")
#: Time [s] a run continues after its last event so that the response to it is seen.
SETTLE_TIME = 0.5
#: X [m] of the start of section 1 of the ISO 3888 tracks (the car starts at X = 0 at speed).
TRACK_START = 50.0


class _Table:
    """A TOML table read key by key; leftover keys are reported as unknown."""

    def __init__(self, data, where: str, source: str | None):
        if data is None:
            data = {}
        if not isinstance(data, dict):
            raise ParameterError(where, data, "must be a table", source=source)
        self.d = dict(data)
        self.where = where
        self.source = source

    def _f(self, key):
        return f"{self.where}.{key}" if self.where else key

    def qty(self, key, unit, default=None, required=False):
        if key not in self.d:
            if required:
                raise ParameterError(self._f(key), None, "is required", source=self.source)
            return default
        raw = self.d.pop(key)
        try:
            v = to_si(raw, unit, field=self._f(key))
        except ParameterError as exc:
            raise ParameterError(self._f(key), raw, exc.allowed, source=self.source) from None
        if not np.isfinite(v):
            raise ParameterError(self._f(key), raw, "a finite value", source=self.source)
        return float(v)

    def text(self, key, default=None, choices=None, required=False):
        if key not in self.d:
            if required:
                raise ParameterError(self._f(key), None, "is required", source=self.source)
            return default
        v = self.d.pop(key)
        if not isinstance(v, str) or (choices is not None and v not in choices):
            allowed = "a string" if choices is None else f"one of {', '.join(choices)}"
            raise ParameterError(self._f(key), v, allowed, source=self.source)
        return v

    def raw(self, key, default=None):
        return self.d.pop(key, default)

    def done(self):
        if self.d:
            key = next(iter(self.d))
            raise ParameterError(self._f(key), self.d[key], "is not a known key",
                                 source=self.source)


@dataclass(frozen=True)
class WindSpec:
    """A side-wind gust over a road section.

    ``speed`` [m/s] of the gust (added to ``base``), ``direction`` [rad] the direction the
    air moves toward in the earth frame (``pi/2``: toward +Y, i.e. wind from the right of a
    car driving along +X), active for ``x_start <= X <= x_end`` [m] of the car's CG with
    cosine ramps of ``ramp`` [m] at both ends.
    """

    speed: float
    direction: float = 0.5 * np.pi
    x_start: float = 40.0
    x_end: float = 80.0
    ramp: float = 5.0
    base: float = 0.0

    def __post_init__(self) -> None:
        for f in ("speed", "direction", "x_start", "x_end", "ramp", "base"):
            object.__setattr__(self, f, check_finite(f"WindSpec.{f}", getattr(self, f)))
        if not self.x_end > self.x_start:
            raise ParameterError("WindSpec.x_end", self.x_end, f"must be > x_start = "
                                 f"{self.x_start:g} m")
        if not 0.0 <= self.ramp <= 0.5 * (self.x_end - self.x_start):
            raise ParameterError("WindSpec.ramp", self.ramp, "must lie in [0, (x_end - x_start)/2]"
                                 " m (the cosine ramps at both ends fit in the section)")

    def describe(self) -> dict:
        """The parameters as a dict (for a result's metadata)."""
        return {"speed_m_s": self.speed, "direction_rad": self.direction,
                "x_start_m": self.x_start, "x_end_m": self.x_end, "ramp_m": self.ramp,
                "base_m_s": self.base}


@dataclass(frozen=True)
class BrakingSpec:
    """Braking: a total brake torque [N m] applied from ``start`` [s] over a ``ramp`` [s]."""

    torque: float
    start: float = 1.0
    ramp: float = 0.2

    def __post_init__(self) -> None:
        for f in ("torque", "start", "ramp"):
            v = check_finite(f"BrakingSpec.{f}", getattr(self, f))
            if v < 0.0:
                raise ParameterError(f"BrakingSpec.{f}", v, "must be >= 0 (N m or s)")
            object.__setattr__(self, f, v)

    def describe(self) -> dict:
        """The parameters as a dict (for a result's metadata)."""
        return {"torque_N_m": self.torque, "start_s": self.start, "ramp_s": self.ramp}


@dataclass(frozen=True)
class Case:
    """One driving situation of a study (the same for every steering system)."""

    name: str
    speed: float
    duration: float
    driver: OpenLoopDriver | PurePursuitDriver
    path_kind: str = "straight"
    description: str = ""
    friction: dict | None = None
    wind: WindSpec | None = None
    braking: BrakingSpec | None = None
    steering_wheel: float = 0.0

    def __post_init__(self) -> None:
        if not isinstance(self.name, str) or safe_name(self.name, "Case.name") != self.name:
            # the name becomes file names in the output folder: no path (../x), no hidden file
            raise ParameterError("Case.name", self.name, "letters, digits and - _ . + only, "
                                 "not starting with a dot (it names the case's figure files)")
        for f, lo, hi, unit in (("speed", 1.0, 70.0, "m/s"), ("duration", 0.1, 120.0, "s")):
            v = check_finite(f"Case.{f}", getattr(self, f))
            if not lo <= v <= hi:
                raise ParameterError(f"Case.{f}", v, f"must lie in [{lo:g}, {hi:g}] {unit}")
            object.__setattr__(self, f, v)
        object.__setattr__(self, "steering_wheel",
                           check_finite("Case.steering_wheel", self.steering_wheel))
        if not isinstance(self.driver, (OpenLoopDriver, PurePursuitDriver)):
            raise ParameterError("Case.driver", type(self.driver).__name__,
                                 "an OpenLoopDriver or PurePursuitDriver")
        if self.path_kind not in PATHS:
            raise ParameterError("Case.path_kind", self.path_kind, f"one of {', '.join(PATHS)}")
        if self.wind is not None and not isinstance(self.wind, WindSpec):
            raise ParameterError("Case.wind", type(self.wind).__name__, "None or a WindSpec")
        if self.braking is not None and not isinstance(self.braking, BrakingSpec):
            raise ParameterError("Case.braking", type(self.braking).__name__,
                                 "None or a BrakingSpec")

    @property
    def is_crosswind(self) -> bool:
        """True when the case has a side-wind gust."""
        return self.wind is not None

    def describe(self) -> dict:
        """The parameters as a dict (for a result's metadata)."""
        return {"name": self.name, "description": self.description, "speed_m_s": self.speed,
                "duration_s": self.duration, "path": self.path_kind,
                "driver": self.driver.describe(), "friction": self.friction,
                "wind": None if self.wind is None else self.wind.describe(),
                "braking": None if self.braking is None else self.braking.describe(),
                "steering_wheel_rad": self.steering_wheel}


@dataclass(frozen=True)
class Study:
    """Cases x steering systems on one vehicle (see the module docstring)."""

    name: str
    vehicle: object
    cases: tuple
    steering: tuple = DEFAULT_STEERING
    description: str = ""
    vehicle_width: float = 1.8
    body_front: float = 2.35
    body_rear: float = 2.35
    dt: float = 0.001
    sample_time: float = 0.01
    reference: ReferenceModel = field(default_factory=ReferenceModel)
    pid: PIDAFS = field(default_factory=PIDAFS)
    lqr: LQRAFS = field(default_factory=LQRAFS)
    source: str | None = None

    def track(self, case: Case) -> tuple[Path, ConeTrack | None]:
        """The case's path and cone track (None on the straight road)."""
        if case.path_kind == "iso3888-1":
            tr = iso3888_1(self.vehicle_width, x_start=TRACK_START, lead_in=TRACK_START + 20)
            return tr.path, tr
        if case.path_kind == "iso3888-2":
            tr = iso3888_2(self.vehicle_width, x_start=TRACK_START, lead_in=TRACK_START + 20)
            return tr.path, tr
        return straight(), None

    def driver_for(self, case: Case):
        """The case's driver, following the case's path."""
        if isinstance(case.driver, PurePursuitDriver):
            path, _ = self.track(case)
            from dataclasses import replace

            return replace(case.driver, path=path)
        return case.driver

    def system(self, case: Case, steering: str) -> SteeringSystem:
        """The steering system ``steering`` (one of :data:`STEERING_SYSTEMS`) with the case's
        driver; the suffix of an AFS name sets the reference model's adhesion input."""
        from dataclasses import replace

        if steering not in STEERING_SYSTEMS:
            raise ParameterError("steering", steering, "one of " + ", ".join(STEERING_SYSTEMS))
        if steering == "conventional":
            afs, reference = None, self.reference
        else:
            parts = steering.split("-")
            afs = self.pid if parts[1] == "pid" else self.lqr
            reference = replace(self.reference,
                                adhesion=parts[2] if len(parts) > 2 else "estimate")
        return SteeringSystem(driver=self.driver_for(case), afs=afs, reference=reference,
                              sample_time=self.sample_time)

    def body(self) -> dict:
        """The body outline for cone hits: ``length_front``, ``length_rear``, ``width`` [m]."""
        return {"length_front": self.body_front, "length_rear": self.body_rear,
                "width": self.vehicle_width}

    def events(self, case: Case) -> list[tuple[str, float]]:
        """The case's events as ``(what, time [s] by which it is over)``, at the case's speed:
        the gust window (its end), the cone track (its last section), a friction step (its
        position), braking (its start and ramp); each time includes :data:`SETTLE_TIME`."""
        U = case.speed
        ev = []
        if case.wind is not None:
            ev.append((f"the gust over X = {case.wind.x_start:g}..{case.wind.x_end:g} m",
                       case.wind.x_end / U + SETTLE_TIME))
        _, track = self.track(case)
        if track is not None:
            x_end = float(np.max(np.asarray(track.sections)[:, 1]))
            ev.append((f"the {case.path_kind} track up to X = {x_end:.0f} m",
                       x_end / U + SETTLE_TIME))
        fr = case.friction or {}
        if fr.get("type") == "step" and "x" in fr:
            x = to_si(fr["x"], "m", field="friction.x")
            ev.append((f"the adhesion step at X = {x:g} m", x / U + SETTLE_TIME))
        if case.braking is not None:
            ev.append(("the braking", case.braking.start + case.braking.ramp + SETTLE_TIME))
        return ev

    def min_duration_factor(self) -> tuple[float, str]:
        """The smallest duration factor that keeps every case's events in its run, and the
        event (case and what) that sets it."""
        worst, why = 0.0, ""
        for case in self.cases:
            for what, t in self.events(case):
                f = t / case.duration
                if f > worst:
                    worst, why = f, f"{what} of case {case.name!r} ends at {t:.2f} s"
        return worst, why

    def shortened(self, factor: float, *, keep_events: bool = False) -> Study:
        """The same study with every case's duration times ``factor`` (quick checks).

        With ``keep_events`` (what ``vehdyn run --duration-factor`` uses) a factor that would
        end a case before one of its events is over (:meth:`min_duration_factor`) raises
        :class:`vehdyn.ParameterError` naming the case and the event: a shortened study must
        still contain the gust, the lane change, the braking it compares.
        """
        from dataclasses import replace

        factor = check_finite("duration_factor", factor)
        if not 0.0 < factor <= 1.0:
            raise ParameterError("duration_factor", factor, "must lie in (0, 1]")
        if keep_events:
            lo, why = self.min_duration_factor()
            lo = min(1.0, math.ceil(lo * 100.0) / 100.0)
            if factor < lo:
                raise ParameterError("duration_factor", factor,
                                     f"must lie in [{lo:.2f}, 1] for study {self.name!r}: "
                                     f"below {lo:.2f} a run ends before its event ({why} "
                                     f"including {SETTLE_TIME:g} s to settle)")
        return replace(self, cases=tuple(replace(c, duration=c.duration * factor)
                                         for c in self.cases))

    def describe(self) -> dict:
        """The parameters as a dict (for a result's metadata)."""
        return {"name": self.name, "description": self.description,
                "vehicle": getattr(self.vehicle, "name", str(self.vehicle)),
                "steering": list(self.steering), "dt_s": self.dt,
                "reference": self.reference.describe(),
                "sample_time_s": self.sample_time, "vehicle_width_m": self.vehicle_width,
                "cases": [c.describe() for c in self.cases], "source": self.source}


def list_studies() -> list[str]:
    """Names of the studies shipped with vehdyn (``vehdyn/studies/*.toml``)."""
    d = resources.files("vehdyn") / "studies"
    return sorted(p.name[:-5] for p in d.iterdir() if p.name.endswith(".toml"))


def _study_path(name_or_path) -> FsPath:
    import os

    if not isinstance(name_or_path, (str, os.PathLike)):
        raise ParameterError("study", name_or_path, "a path to a .toml file or one of "
                             + ", ".join(list_studies()))
    p = FsPath(name_or_path)
    if p.suffix == ".toml" or p.exists():
        if not p.is_file():
            raise ParameterError("study", str(name_or_path), "an existing .toml file or one of "
                                 + ", ".join(list_studies()))
        return p
    shipped = resources.files("vehdyn") / "studies" / f"{name_or_path}.toml"
    if not shipped.is_file():
        raise ParameterError("study", str(name_or_path),
                             "a .toml file or one of " + ", ".join(list_studies()))
    return FsPath(str(shipped))


def _driver(tbl: _Table, name: str):
    kind = tbl.text("type", required=True, choices=("open-loop", "pure-pursuit"))
    if kind == "open-loop":
        d = OpenLoopDriver(name=name)
    else:
        kw = {}
        for key, unit in (("preview_time", "s"), ("min_preview", "m"), ("gain", None),
                          ("delay", "s"), ("lag", "s"), ("max_angle", "rad"),
                          ("max_rate", "rad/s")):
            v = tbl.qty(key, unit)
            if v is not None:
                kw[key] = v
        d = PurePursuitDriver(name=name, **kw)
    tbl.done()
    return d


def _build(cls, kw: dict, where: str, src: str):
    """``cls(**kw)`` with a construction error renamed to the TOML key ``where.<field>``."""
    try:
        return cls(**kw)
    except ParameterError as exc:
        key = exc.field.split(".")[-1]
        raise ParameterError(f"{where}.{key}", exc.value, exc.allowed, source=src) from None


def load_study(name_or_path="default") -> Study:
    """Read a study TOML (a path, or the name of a shipped study such as ``default``).

    Every error is a :class:`vehdyn.ParameterError` that names the file and the key.
    """
    path = _study_path(name_or_path)
    src = str(path)
    try:
        return _load_study(path, src)
    except ParameterError as exc:
        if exc.source is not None:
            raise
        raise ParameterError(exc.field, exc.value, exc.allowed, source=src) from None


def _load_study(path: FsPath, src: str) -> Study:
    from ..params import load_vehicle

    try:
        data = tomllib.loads(path.read_text())
    except (tomllib.TOMLDecodeError, UnicodeDecodeError) as exc:
        raise ParameterError("toml", str(exc), "valid TOML", source=src) from None
    top = _Table(data, "", src)
    st = _Table(top.raw("study"), "study", src)
    name = st.text("name", default=path.stem)
    desc = st.text("description", default="")
    vehicle = load_vehicle(st.text("vehicle", default="thesis-sedan"))
    width = st.qty("vehicle_width", "m", 1.8)
    bf = st.qty("body_front", "m", 2.35)
    br = st.qty("body_rear", "m", 2.35)
    dt = st.qty("dt", "s", 0.001)
    ts = st.qty("sample_time", "s", 0.01)
    steering = st.raw("steering", list(DEFAULT_STEERING))
    if (not isinstance(steering, list) or not steering
            or any(s not in STEERING_SYSTEMS for s in steering)):
        raise ParameterError("study.steering", steering,
                             f"a list of {', '.join(STEERING_SYSTEMS)}", source=src)
    st.done()
    if not (0 < dt <= ts):
        raise ParameterError("study.dt", dt, f"in (0, sample_time = {ts:g} s]", source=src)

    rt = _Table(top.raw("reference"), "reference", src)
    if "mu" in rt.d:
        raise ParameterError("reference.mu", rt.d["mu"], "no longer a key: the adhesion input "
                             "is chosen per steering system (afs-pid uses the estimate, "
                             "afs-pid-oracle the true friction, afs-pid-nominal "
                             "[adhesion] nominal)", source=src)
    ref_kw = dict(time_constant=rt.qty("time_constant", "s", 0.08),
                  margin=rt.qty("margin", None, 0.85))
    rt.done()
    ad = _Table(top.raw("adhesion"), "adhesion", src)
    e0 = AdhesionEstimator()
    est_kw = {k: ad.qty(k, unit, getattr(e0, k)) for k, unit in (
        ("nominal", None), ("minimum", None), ("recovery_time", "s"), ("peak_time", "s"),
        ("limit_utilisation", None), ("fraction", None), ("floor", "m/s^2"))}
    ad.done()
    estimator = _build(AdhesionEstimator, est_kw, "adhesion", src)
    reference = _build(ReferenceModel, ref_kw | {"estimator": estimator}, "reference", src)
    at = _Table(top.raw("actuator"), "actuator", src)
    limits = ActuatorLimits(max_angle=at.qty("max_angle", "rad", float(np.radians(3.0))),
                            max_rate=at.qty("max_rate", "rad/s", float(np.radians(40.0))))
    at.done()
    pt = _Table(top.raw("afs-pid"), "afs-pid", src)
    d0 = PIDAFS()
    pid = PIDAFS(kp=pt.qty("kp", "s", d0.kp), ki=pt.qty("ki", None, d0.ki),
                 kd=pt.qty("kd", "s^2", d0.kd), kaw=pt.qty("kaw", "1/s", d0.kaw),
                 derivative_filter=pt.qty("derivative_filter", "s", d0.derivative_filter),
                 limits=limits)
    pt.done()
    lt = _Table(top.raw("afs-lqr"), "afs-lqr", src)
    l0 = LQRAFS()
    speeds = lt.raw("design_speeds", None)
    if speeds is None:
        speeds = l0.design_speeds
    elif isinstance(speeds, list):
        speeds = tuple(to_si(s, "m/s", field="afs-lqr.design_speeds") for s in speeds)
    else:
        raise ParameterError("afs-lqr.design_speeds", speeds, "a list of speeds", source=src)
    lqr = LQRAFS(q_v=lt.qty("q_v", None, l0.q_v), q_r=lt.qty("q_r", None, l0.q_r),
                 q_i=lt.qty("q_i", None, l0.q_i), r_u=lt.qty("r_u", None, l0.r_u),
                 design_speeds=tuple(speeds),
                 sideslip_feedback=bool(lt.raw("sideslip_feedback", True)), limits=limits)
    lt.done()

    drivers_raw = top.raw("drivers", {"hold": {"type": "open-loop"}})
    if not isinstance(drivers_raw, dict):
        raise ParameterError("drivers", drivers_raw, "a table of driver tables", source=src)
    drivers = {k: _driver(_Table(v, f"drivers.{k}", src), k) for k, v in drivers_raw.items()}

    cases_raw = top.raw("cases", [])
    if not isinstance(cases_raw, list) or not cases_raw:
        raise ParameterError("cases", cases_raw, "one or more [[cases]] tables", source=src)
    top.done()
    cases = []
    names = set()
    for i, c in enumerate(cases_raw):
        ct = _Table(c, f"cases[{i}]", src)
        cname = ct.text("name", required=True)
        if cname in names:
            raise ParameterError(f"cases[{i}].name", cname, "a unique case name", source=src)
        names.add(cname)
        drv = ct.text("driver", required=True, choices=tuple(drivers))
        wind = None
        w = ct.raw("wind", None)
        if w is not None:
            wt = _Table(w, f"cases[{i}].wind", src)
            kw = dict(speed=wt.qty("speed", "m/s", required=True),
                      direction=wt.qty("direction", "rad", 0.5 * np.pi),
                      x_start=wt.qty("x_start", "m", 40.0),
                      x_end=wt.qty("x_end", "m", 80.0), ramp=wt.qty("ramp", "m", 5.0),
                      base=wt.qty("base", "m/s", 0.0))
            wt.done()
            wind = _build(WindSpec, kw, f"cases[{i}].wind", src)
        braking = None
        b = ct.raw("braking", None)
        if b is not None:
            bt = _Table(b, f"cases[{i}].braking", src)
            kw = dict(torque=bt.qty("torque", "N*m", required=True),
                      start=bt.qty("start", "s", 1.0), ramp=bt.qty("ramp", "s", 0.2))
            bt.done()
            braking = _build(BrakingSpec, kw, f"cases[{i}].braking", src)
        friction = ct.raw("friction", None)
        if friction is not None:
            from ..road.friction import friction_from_dict

            friction_from_dict(friction, source=src)  # validate now, build per run
        kw = dict(name=cname, description=ct.text("description", default=""),
                  speed=ct.qty("speed", "m/s", required=True),
                  duration=ct.qty("duration", "s", required=True), driver=drivers[drv],
                  path_kind=ct.text("path", default="straight", choices=PATHS),
                  friction=friction, wind=wind, braking=braking,
                  steering_wheel=ct.qty("steering_wheel", "rad", 0.0))
        ct.done()
        cases.append(_build(Case, kw, f"cases[{i}]", src))
    return Study(name=name, description=desc, vehicle=vehicle, cases=tuple(cases),
                 steering=tuple(steering), vehicle_width=width, body_front=bf, body_rear=br,
                 dt=dt, sample_time=ts, reference=reference, pid=pid, lqr=lqr, source=src)
