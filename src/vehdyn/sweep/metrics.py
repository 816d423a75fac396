"""What a sweep keeps of each run: metric strings, and their reduction of a chunk of runs.

A metric is named by a string:

- ``"<reduction>:<column>"`` with ``peak`` (max of the absolute value), ``max``, ``min``,
  ``final`` (the last valid row), ``rms`` and ``mean`` over a result column of
  :func:`vehdyn.full_vehicle.output_columns` (``"final:yaw_rate"``, ``"rms:roll"``) or
  ``lateral_deviation`` (the CG's ``y - Y_path(x)``);
- the study metrics of :mod:`vehdyn.study.metrics` by their names (``peak_lateral_deviation``,
  ``peak_yaw_rate_error``, ``rms_steering_wheel_rate``, ``cones_hit``, ...), with the same
  definitions (the tests hold them equal to :func:`vehdyn.study.metrics.run_metrics`);
- ISO metrics: ``"iso7401:<value>:<column>"`` (``response_time``, ``peak_response_time``,
  ``overshoot``, ``steady_state``, ``peak`` of :func:`vehdyn.maneuvers.step_response_metrics`
  with the steering-wheel angle as the step) and ``"iso2631:<weighting>:<column>"`` (the
  weighted rms of :func:`vehdyn.comfort.iso2631.weighted_rms_time`, e.g. ``iso2631:Wk:
  vertical_acceleration``; needs an output interval short enough for the weighting).

A run stopped by the model's limits (spin-out, rollover, ...) is reduced over the rows it
has; its status says why and when. The column reductions are compiled loops over each run
(a run's value never depends on the other runs of its chunk).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from numba import njit

from ..errors import ParameterError

__all__ = ["Metric", "parse_metric", "parse_metrics", "MetricContext", "reduce_chunk",
           "REDUCTIONS", "STUDY_METRICS"]

REDUCTIONS = ("peak", "max", "min", "final", "rms", "mean")
_RED_CODE = {r: i for i, r in enumerate(REDUCTIONS)}

#: study metric -> (reduction, column) when it is a plain column reduction
_STUDY_SIMPLE = {
    "peak_lateral_deviation": ("peak", "lateral_deviation"),
    "final_lateral_deviation": ("final_abs", "lateral_deviation"),
    "peak_yaw_rate": ("peak", "yaw_rate"),
    "peak_sideslip": ("peak", "sideslip"),
    "peak_lateral_acceleration": ("peak", "lateral_acceleration"),
    "peak_afs_angle": ("peak", "afs_angle"),
    "peak_steering_wheel_angle": ("peak", "steering_wheel_angle"),
    "rms_steering_wheel_angle": ("rms", "steering_wheel_angle"),
    "final_speed": ("final", "speed"),
}
_STUDY_OTHER = {
    "peak_afs_rate": ("afs_angle",),
    "rms_steering_wheel_rate": ("steering_wheel_angle",),
    "peak_yaw_rate_error": ("yaw_rate", "steering_wheel_angle", "speed", "mu_fl", "mu_fr"),
    "rms_yaw_rate_error": ("yaw_rate", "steering_wheel_angle", "speed", "mu_fl", "mu_fr"),
    "cones_hit": ("x", "y", "heading"),
}
STUDY_METRICS = tuple(_STUDY_SIMPLE) + tuple(_STUDY_OTHER)
_ISO7401 = ("response_time", "peak_response_time", "overshoot", "steady_state", "peak")


@dataclass(frozen=True)
class Metric:
    """One metric: its string ``name``, how it reduces a run, its unit and description."""

    name: str
    kind: str  # "column", "study", "iso7401", "iso2631"
    reduction: str
    column: str
    unit: str
    description: str
    needs: tuple = field(default_factory=tuple)


def _column_units() -> dict:
    from ..full_vehicle import COLUMN_UNITS

    units = dict(COLUMN_UNITS)
    units["lateral_deviation"] = "m"
    return units


def parse_metric(spec: str) -> Metric:
    """A :class:`Metric` from its string (see the module docstring)."""
    from ..study.metrics import METRIC_DESCRIPTIONS, METRIC_UNITS

    if not isinstance(spec, str) or not spec.strip():
        raise ParameterError("metrics", spec, "each metric must be a non-empty string")
    s = spec.strip()
    units = _column_units()
    if s in STUDY_METRICS:
        if s in _STUDY_SIMPLE:
            red, col = _STUDY_SIMPLE[s]
            needs = ("x", "y") if col == "lateral_deviation" else (col,)
        else:
            red, col = s, ""
            needs = _STUDY_OTHER[s]
        return Metric(s, "study", red, col, METRIC_UNITS.get(s, "-"),
                      METRIC_DESCRIPTIONS.get(s, ""), needs)
    parts = s.split(":")
    if len(parts) == 2:
        red, col = parts
        if red not in REDUCTIONS:
            raise ParameterError(f"metrics.{s}", red, f"the reduction must be one of "
                                 f"{', '.join(REDUCTIONS)}")
        if col not in units or col == "time":
            raise ParameterError(f"metrics.{s}", col, "is not a result column (see "
                                 "vehdyn.full_vehicle.output_columns(), or lateral_deviation)")
        needs = ("x", "y") if col == "lateral_deviation" else (col,)
        what = {"peak": "max |{c}|", "max": "max of {c}", "min": "min of {c}",
                "final": "{c} at the end of the run", "rms": "RMS of {c}",
                "mean": "mean of {c}"}[red].format(c=col)
        return Metric(s, "column", red, col, units[col], what, needs)
    if len(parts) == 3 and parts[0] == "iso7401":
        _, value, col = parts
        if value not in _ISO7401:
            raise ParameterError(f"metrics.{s}", value, f"must be one of {', '.join(_ISO7401)}")
        if col not in units or col == "time":
            raise ParameterError(f"metrics.{s}", col, "is not a result column")
        unit = "s" if value.endswith("time") else ("-" if value == "overshoot" else units[col])
        return Metric(s, "iso7401", value, col, unit,
                      f"ISO 7401 {value.replace('_', ' ')} of {col} to the steering-wheel step",
                      (col, "steering_wheel_angle"))
    if len(parts) == 3 and parts[0] == "iso2631":
        _, weighting, col = parts
        from ..comfort.iso2631 import weighting_polynomials

        weighting_polynomials(weighting)  # raises for an unknown weighting
        if col not in units or col == "time":
            raise ParameterError(f"metrics.{s}", col, "is not a result column")
        return Metric(s, "iso2631", weighting, col, "m/s^2",
                      f"ISO 2631 {weighting}-weighted rms of {col}", (col,))
    raise ParameterError("metrics", s, "must be '<peak|max|min|final|rms|mean>:<column>', a "
                         "study metric (" + ", ".join(STUDY_METRICS) + "), "
                         "'iso7401:<value>:<column>' or 'iso2631:<weighting>:<column>'")


def parse_metrics(specs) -> tuple:
    """Metrics from a list of strings; ParameterError for an empty or repeated list."""
    if isinstance(specs, str):
        specs = [specs]
    specs = list(specs or [])
    if not specs:
        raise ParameterError("metrics", specs, "must name at least one metric")
    out = []
    for s in specs:
        m = parse_metric(s)
        if any(o.name == m.name for o in out):
            raise ParameterError("metrics", s, "is named twice")
        out.append(m)
    return tuple(out)


@dataclass
class MetricContext:
    """What the study metrics measure against: the path (None: the line through the start
    position along the start heading), the cone track and body, and the reference model with
    the bicycle quantities of the nominal vehicle (``reference_parameters``)."""

    path: object = None
    y0: float = 0.0
    heading0: float = 0.0
    cones: np.ndarray | None = None
    body: dict | None = None
    reference: object = None
    reference_parameters: dict | None = None
    sample_time: float = 0.01


# ------------------------------------------------------------------ compiled loops -----
@njit(cache=True)
def valid_rows(stack, status_rows):
    """Rows of each run before its first non-finite value in any kept column (``stack`` is
    ``(columns, runs, rows)``), at most ``status_rows[j]``."""
    n_c, n_r, n_t = stack.shape
    out = np.empty(n_r, np.int64)
    for j in range(n_r):
        nv = min(n_t, status_rows[j])
        for i in range(nv):
            bad = False
            for c in range(n_c):
                if not np.isfinite(stack[c, j, i]):
                    bad = True
                    break
            if bad:
                nv = i
                break
        out[j] = nv
    return out


@njit(cache=True)
def reduce_rows(a, nv, code):
    """One value per run of ``a`` (runs, rows) over its first ``nv[j]`` rows: code 0 peak,
    1 max, 2 min, 3 final, 4 rms, 5 mean, 6 |final| (sequential sums)."""
    n = a.shape[0]
    out = np.empty(n)
    for j in range(n):
        m = nv[j]
        if m == 0:
            out[j] = np.nan
            continue
        if code == 3:
            out[j] = a[j, m - 1]
        elif code == 6:
            out[j] = abs(a[j, m - 1])
        elif code == 0:
            v = 0.0
            for i in range(m):
                x = abs(a[j, i])
                if x > v:
                    v = x
            out[j] = v
        elif code == 1:
            v = a[j, 0]
            for i in range(1, m):
                if a[j, i] > v:
                    v = a[j, i]
            out[j] = v
        elif code == 2:
            v = a[j, 0]
            for i in range(1, m):
                if a[j, i] < v:
                    v = a[j, i]
            out[j] = v
        else:
            s = 0.0
            for i in range(m):
                s += a[j, i] * a[j, i] if code == 4 else a[j, i]
            out[j] = math.sqrt(s / m) if code == 4 else s / m
    return out


@njit(cache=True)
def peak_rate(a, t, nv):
    """max |a[i+1] - a[i]| / (t[i+1] - t[i]) over each run's valid rows (0 for one row)."""
    n = a.shape[0]
    out = np.zeros(n)
    for j in range(n):
        v = 0.0
        for i in range(nv[j] - 1):
            x = abs((a[j, i + 1] - a[j, i]) / (t[i + 1] - t[i]))
            if x > v:
                v = x
        out[j] = v if nv[j] > 0 else np.nan
    return out


@njit(cache=True)
def rms_gradient(a, t, nv):
    """RMS of ``numpy.gradient(a, t)`` (second-order interior, first-order ends) per run."""
    n = a.shape[0]
    out = np.zeros(n)
    for j in range(n):
        m = nv[j]
        if m < 2:
            out[j] = 0.0 if m == 1 else np.nan
            continue
        s = 0.0
        g = (a[j, 1] - a[j, 0]) / (t[1] - t[0])
        s += g * g
        for i in range(1, m - 1):
            hs = t[i] - t[i - 1]
            hd = t[i + 1] - t[i]
            g = (-hd / (hs * (hd + hs)) * a[j, i - 1] + (hd - hs) / (hd * hs) * a[j, i]
                 + hs / (hd * (hd + hs)) * a[j, i + 1])
            s += g * g
        g = (a[j, m - 1] - a[j, m - 2]) / (t[m - 1] - t[m - 2])
        s += g * g
        out[j] = math.sqrt(s / m)
    return out


# ------------------------------------------------------------------ a chunk ------------
class _RunView:
    """One run's valid rows as the study's metric functions read a result."""

    def __init__(self, time, cols: dict):
        self.time = time
        self._c = cols

    def __getitem__(self, key):
        return self._c[key]

    def __contains__(self, key):
        return key in self._c

    def __len__(self):
        return self.time.size


def lateral_deviation(ctx: MetricContext, x, y):
    """``y - Y_path(x)`` [m], or the offset from the start line when there is no path."""
    if ctx.path is not None:
        return ctx.path.lateral_deviation(x.ravel(), y.ravel()).reshape(x.shape)
    c, s = math.cos(ctx.heading0), math.sin(ctx.heading0)
    return -s * x + c * (y - ctx.y0)


def reduce_chunk(metrics, data: dict, time: np.ndarray, nv: np.ndarray, ctxs) -> dict:
    """Every metric of a chunk of runs.

    ``data`` maps column names to ``(runs, rows)`` arrays; ``nv`` the valid rows of each run;
    ``ctxs`` one :class:`MetricContext` per run (runs of one study case share one).
    """
    n = nv.size
    out = {}
    dev = None
    for m in metrics:
        if m.column == "lateral_deviation":
            if dev is None:
                dev = np.empty_like(data["x"])
                x = np.nan_to_num(data["x"])  # rows after a stop are NaN (never reduced)
                y = np.nan_to_num(data["y"])
                free = np.array([c.path is None for c in ctxs])
                if free.any():  # from each run's start line (its own y0 and heading0)
                    y0 = np.array([c.y0 for c in ctxs])[free, None]
                    h0 = np.array([c.heading0 for c in ctxs])[free, None]
                    dev[free] = -np.sin(h0) * x[free] + np.cos(h0) * (y[free] - y0)
                for key, idx in _by_context([c for c in ctxs if c.path is not None]):
                    idx = np.flatnonzero(~free)[idx]
                    dev[idx] = lateral_deviation(key, x[idx], y[idx])
            src = dev
        else:
            src = data.get(m.column)
        if m.kind == "column" or (m.kind == "study" and m.name in _STUDY_SIMPLE):
            code = 6 if m.reduction == "final_abs" else _RED_CODE[m.reduction]
            out[m.name] = reduce_rows(np.ascontiguousarray(src), nv, code)
        elif m.name == "peak_afs_rate":
            out[m.name] = peak_rate(np.ascontiguousarray(data["afs_angle"]), time, nv)
        elif m.name == "rms_steering_wheel_rate":
            out[m.name] = rms_gradient(np.ascontiguousarray(data["steering_wheel_angle"]),
                                       time, nv)
        else:
            out[m.name] = np.array([_per_run(m, data, time, nv[j], j, ctxs[j])
                                    for j in range(n)], dtype=float)
    return out


def _by_context(ctxs):
    groups: dict[int, list] = {}
    first = {}
    for j, c in enumerate(ctxs):
        groups.setdefault(id(c), []).append(j)
        first[id(c)] = c
    for k, idx in groups.items():
        yield first[k], np.asarray(idx)


def _per_run(m: Metric, data, time, nv: int, j: int, ctx: MetricContext) -> float:
    if nv < 2:
        return math.nan
    t = time[:nv]
    col = {c: data[c][j, :nv] for c in m.needs}
    if m.name in ("peak_yaw_rate_error", "rms_yaw_rate_error"):
        from ..study.metrics import rms

        p = ctx.reference_parameters
        mu = 0.5 * (col["mu_fl"] + col["mu_fr"])
        r_ref = ctx.reference.yaw_rate(t, col["steering_wheel_angle"] / p["ratio"],
                                       col["speed"], mu, p["wheelbase"],
                                       p["understeer_gradient"], ctx.sample_time)
        err = col["yaw_rate"] - r_ref
        return float(np.max(np.abs(err))) if m.name.startswith("peak") else rms(err)
    if m.name == "cones_hit":
        from ..study.metrics import cones_hit

        if ctx.cones is None or ctx.body is None:
            return 0.0
        b = ctx.body
        return float(cones_hit(_RunView(t, col), ctx.cones, b["length_front"],
                               b["length_rear"], b["width"]))
    if m.kind == "iso7401":
        from ..maneuvers.procedures import step_response_metrics

        try:
            r = step_response_metrics(t, col["steering_wheel_angle"], col[m.column])
        except ParameterError:
            return math.nan  # no step, or a response that never settles (reason in docs)
        return float(getattr(r, m.reduction))
    if m.kind == "iso2631":
        from ..comfort.iso2631 import weighted_rms_time

        return weighted_rms_time(col[m.column], 1.0 / float(t[1] - t[0]), m.reduction)
    raise ParameterError("metric", m.name, "has no reduction")  # pragma: no cover
