"""Shared pieces of the fuzz tests: the invariant, value strategies, a TOML writer, counters.

The invariant (issue 15): every input either works or raises ``vehdyn.ParameterError`` (or
``vehdyn.SimulationError`` for a run) whose message names the field; never another
exception, never NaN in a result, never a hang (each case runs under :data:`TIME_LIMIT`).
"""

from __future__ import annotations

import dataclasses
import math
import signal
import time
import warnings
from collections import Counter, defaultdict
from contextlib import contextmanager

import numpy as np
from hypothesis import HealthCheck, settings
from hypothesis import strategies as st

from vehdyn import ParameterError, PlausibilityWarning, SimulationError

#: Wall-clock limit of one case [s] (generous: the machine is shared; a hang is minutes).
TIME_LIMIT = 120.0

#: counts[kind][outcome]: cases tried per input kind and how each ended.
COUNTS: dict[str, Counter] = defaultdict(Counter)
#: seconds spent per kind
SECONDS: dict[str, float] = defaultdict(float)
#: the large run's budget (set by conftest from --fuzz-examples)
BUDGET = {"examples": 3, "explicit": False}


class FuzzTimeout(BaseException):
    """A case ran past :data:`TIME_LIMIT` (BaseException: no ``except Exception`` hides it)."""


@contextmanager
def time_limit(seconds: float = TIME_LIMIT):
    def on_alarm(signum, frame):
        raise FuzzTimeout(f"case ran longer than {seconds:g} s")

    old = signal.signal(signal.SIGALRM, on_alarm)
    signal.setitimer(signal.ITIMER_REAL, seconds)
    try:
        yield
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0.0)
        signal.signal(signal.SIGALRM, old)


def fuzz_settings(weight: float = 1.0, **kw):
    """Hypothesis settings for ``weight`` times the budget's examples (at least 1)."""
    n = max(1, int(round(BUDGET["examples"] * weight)))
    return settings(max_examples=n, deadline=None, derandomize=not BUDGET["explicit"],
                    suppress_health_check=list(HealthCheck), database=None, **kw)


def has_nan(obj, depth: int = 0) -> str | None:
    """Where ``obj`` holds a NaN (a path such as ``.frame['yaw_rate']``), else None."""
    if depth > 6:
        return None
    if isinstance(obj, bool) or obj is None or isinstance(obj, str):
        return None
    if isinstance(obj, (float, int, complex, np.number)):
        v = complex(obj)
        return "" if (math.isnan(v.real) or math.isnan(v.imag)) else None
    if isinstance(obj, np.ndarray):
        if obj.dtype.kind in "fc" and np.isnan(obj).any():
            return ""
        if obj.dtype.kind == "O":
            for i, x in enumerate(obj.ravel()[:50]):
                w = has_nan(x, depth + 1)
                if w is not None:
                    return f"[{i}]{w}"
        return None
    if isinstance(obj, dict):
        for k, v in list(obj.items())[:200]:
            w = has_nan(v, depth + 1)
            if w is not None:
                return f"[{k!r}]{w}"
        return None
    if isinstance(obj, (list, tuple)):
        for i, v in enumerate(obj[:200]):
            w = has_nan(v, depth + 1)
            if w is not None:
                return f"[{i}]{w}"
        return None
    frame = getattr(obj, "frame", None)
    if frame is not None and hasattr(frame, "to_numpy"):
        for c in frame.columns:
            if np.isnan(frame[c].to_numpy(dtype=float)).any():
                return f".frame[{c!r}]"
        return None
    if dataclasses.is_dataclass(obj) and not isinstance(obj, type):
        for f in dataclasses.fields(obj):
            w = has_nan(getattr(obj, f.name), depth + 1)
            if w is not None:
                return f".{f.name}{w}"
    return None


def check_parameter_error(exc: ParameterError) -> None:
    """The message names the field (and is not empty)."""
    msg = str(exc)
    assert isinstance(exc.field, str) and exc.field, f"ParameterError without a field: {msg}"
    leaf = exc.field.split(".")[-1].split("[")[0]
    assert leaf in msg, f"message does not name the field {exc.field!r}: {msg}"


#: Findings reported to the owners of files this work may not edit, each with a strict-xfail
#: regression test in tests/test_fuzz_regressions.py: (exception type, file the exception
#: comes from). The fuzz run counts them as "known finding" instead of failing on them.
#: (None now: the two Scenario overflows the first large run found are fixed.)
KNOWN: list[tuple[type, str]] = []


def _known(exc: BaseException) -> bool:
    import traceback

    frames = traceback.extract_tb(exc.__traceback__)
    last = frames[-1].filename.replace("\\", "/") if frames else ""
    return any(isinstance(exc, t) and last.endswith(f) for t, f in KNOWN)


def case(kind: str) -> None:
    """Count one generated input of ``kind`` (a case; its checks are counted as calls)."""
    COUNTS[kind]["cases"] += 1


def outcome(kind: str, fn, *args, simulation: bool = False, nan_ok: bool = False, **kwargs):
    """Run ``fn`` under the invariant; returns its result or None (refused with an error).

    Counts the case in :data:`COUNTS` under ``kind``. Any exception other than
    ParameterError (SimulationError when ``simulation``) propagates and fails the test, as
    does a NaN in the result (unless ``nan_ok``: NaN as a documented "not applicable").
    """
    t0 = time.perf_counter()
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        try:
            with time_limit():
                res = fn(*args, **kwargs)
        except ParameterError as exc:
            check_parameter_error(exc)
            COUNTS[kind]["ParameterError"] += 1
            return None
        except SimulationError as exc:
            if not simulation:
                raise
            assert math.isfinite(exc.time) and exc.time >= 0.0, exc
            COUNTS[kind]["SimulationError"] += 1
            return None
        except Exception as exc:
            if not _known(exc):
                raise
            COUNTS[kind]["known finding"] += 1
            return None
        finally:
            SECONDS[kind] += time.perf_counter() - t0
            COUNTS[kind]["calls"] += 1
    for w in caught:
        if issubclass(w.category, PlausibilityWarning):
            COUNTS[kind]["PlausibilityWarning"] += 1
            assert "=" in str(w.message), f"warning does not name a value: {w.message}"
            break
    if not nan_ok:
        where = has_nan(res)
        assert where is None, f"NaN in the result of {kind}: {where}"
    COUNTS[kind]["worked"] += 1
    return res


def runnable(scn, max_steps: int = 2000) -> bool:
    """Whether a loaded Scenario is small enough to run here (the Scenario itself refuses a
    step below 1 us and an output interval longer than the run: the findings of the first
    large run, ``tests/test_fuzz_regressions.py``)."""
    n = scn.n_steps
    assert n >= 1 and scn.output_interval <= scn.duration, (scn.dt, scn.output_interval)
    return n <= max_steps


# -- value strategies ---------------------------------------------------------------------
NASTY_FLOATS = [0.0, -0.0, -1.0, 1e-300, -1e-300, 5e-324, 1e300, -1e300, 1.7976931348623157e308,
                math.nan, math.inf, -math.inf, 1e-9, 1e9, 0.5, 2.0]
UNITS = ["", "kg", "m", "mm", "km", "N", "kN", "N/m", "kN/m", "N*s/m", "kN s/m", "N m/rad",
         "kN m/rad", "kg m^2", "kg*m^2", "m^2", "rad", "deg", "1/rad", "N/rad", "km/h", "m/s",
         "mph", "s", "ms", "Hz", "1/s", "W", "kW", "N*m", "K", "degC", "%", "bananas", "m/s^2",
         "kg/m^3", "rad/m", "g", "lbf", "ft", "in", "mile/h"]


def nasty_float() -> st.SearchStrategy:
    return st.one_of(st.sampled_from(NASTY_FLOATS),
                     st.floats(allow_nan=True, allow_infinity=True),
                     st.floats(-1e4, 1e4))


def scaled(typical: float) -> st.SearchStrategy:
    """Values around ``typical`` (same sign and order, or far off) and nasty ones."""
    return st.one_of(
        st.just(typical),
        st.floats(0.01, 100.0).map(lambda s: typical * s),
        st.floats(-2.0, 2.0).map(lambda s: typical * s),
        nasty_float(),
    )


def toml_value(typical=None) -> st.SearchStrategy:
    """Any TOML value a user might write for a quantity (numbers, strings with units, junk)."""
    num = scaled(typical) if isinstance(typical, (int, float)) and not isinstance(
        typical, bool) else nasty_float()
    with_unit = st.tuples(num, st.sampled_from(UNITS)).map(lambda t: f"{t[0]!r} {t[1]}".strip())
    junk = st.one_of(st.booleans(), st.integers(-10**20, 10**20), st.text(max_size=12),
                     st.lists(st.integers(-5, 5), max_size=3),
                     st.dictionaries(st.sampled_from(["x", "value", "unit"]), st.integers(),
                                     max_size=2))
    options = [num, with_unit, junk]
    if typical is not None:
        options.insert(0, st.just(typical))
    return st.one_of(*options)


# -- a small TOML writer (tomllib only reads) ---------------------------------------------
def _key(k: str) -> str:
    bare = k and all(c.isalnum() or c in "-_" for c in k)
    return k if bare else '"' + k.replace("\\", "\\\\").replace('"', '\\"') + '"'


def _val(v) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, int):
        return str(v)
    if isinstance(v, float):
        if math.isnan(v):
            return "nan"
        if math.isinf(v):
            return "inf" if v > 0 else "-inf"
        return repr(v)
    if isinstance(v, str):
        out = v.replace("\\", "\\\\").replace('"', '\\"')
        out = "".join(c if c.isprintable() else f"\\u{ord(c):04x}" for c in out)
        return f'"{out}"'
    if isinstance(v, (list, tuple)):
        return "[" + ", ".join(_val(x) for x in v) + "]"
    if isinstance(v, dict):
        return "{" + ", ".join(f"{_key(k)} = {_val(x)}" for k, x in v.items()) + "}"
    raise TypeError(type(v))


def dumps(d: dict, prefix: str = "") -> str:
    """TOML text of a nested dict (tables and arrays of tables)."""
    lines, tables = [], []
    for k, v in d.items():
        if isinstance(v, dict):
            tables.append((k, v))
        elif isinstance(v, list) and v and all(isinstance(x, dict) for x in v):
            tables.append((k, v))
        else:
            lines.append(f"{_key(k)} = {_val(v)}")
    out = "\n".join(lines) + ("\n" if lines else "")
    for k, v in tables:
        name = f"{prefix}.{_key(k)}" if prefix else _key(k)
        if isinstance(v, dict):
            out += f"\n[{name}]\n" + dumps(v, name)
        else:
            for item in v:
                out += f"\n[[{name}]]\n" + dumps(item, name)
    return out


def leaves(d: dict, prefix=()) -> list[tuple]:
    """Paths (tuples of keys/indices) of the scalar values of a nested dict."""
    out = []
    items = d.items() if isinstance(d, dict) else enumerate(d)
    for k, v in items:
        p = prefix + (k,)
        if isinstance(v, dict) or (isinstance(v, list) and v and isinstance(v[0], dict)):
            out += leaves(v, p)
        else:
            out.append(p)
    return out


def tables(d: dict) -> list[tuple]:
    """Paths of the tables of a nested dict (the root ``()`` included)."""
    def walk(x, prefix):
        out = [prefix] if isinstance(x, dict) else []
        items = x.items() if isinstance(x, dict) else enumerate(x)
        for k, v in items:
            if isinstance(v, dict) or (isinstance(v, list) and v and isinstance(v[0], dict)):
                out += walk(v, prefix + (k,))
        return out

    return walk(d, ())


def get(d, path):
    for k in path:
        d = d[k]
    return d


@st.composite
def mutated(draw, base: dict, max_changes: int = 4) -> dict:
    """``base`` with a few leaves replaced by odd values, some keys removed or added."""
    import copy

    d = copy.deepcopy(base)
    for _ in range(draw(st.integers(1, max_changes))):
        op = draw(st.sampled_from(["replace", "replace", "replace", "delete", "add", "table"]))
        paths = leaves(d)
        if op in ("replace", "delete") and paths:
            p = draw(st.sampled_from(paths))
            parent = get(d, p[:-1])
            if op == "delete" and isinstance(parent, dict):
                del parent[p[-1]]
            else:
                old = parent[p[-1]]
                typical = _typical(old)
                parent[p[-1]] = draw(toml_value(typical))
        elif op == "add":
            t = get(d, draw(st.sampled_from(tables(d))))
            key = draw(st.one_of(st.sampled_from(["mass", "speed", "unknown_key", "type", "x",
                                                  "name", "tire", "duration", "a", "b"]),
                                 st.text(min_size=1, max_size=8)))
            t[key] = draw(toml_value())
        else:  # a table replaced by a scalar or emptied
            paths_t = [p for p in tables(d) if p]
            if paths_t:
                p = draw(st.sampled_from(paths_t))
                get(d, p[:-1])[p[-1]] = draw(st.sampled_from([{}, 1.0, "x", []]))
    return d


def _typical(v):
    if isinstance(v, bool):
        return None
    if isinstance(v, (int, float)):
        return float(v)
    if isinstance(v, str):
        try:
            return float(v.split()[0])
        except (ValueError, IndexError):
            return None
    return None


# -- what the report says -----------------------------------------------------------------
INVARIANTS = [
    "every input either works or raises `vehdyn.ParameterError` (a run: or "
    "`vehdyn.SimulationError` with a finite stop time) whose message names the field",
    "no other exception (no numpy/pandas/pint/TOML traceback, no KeyError, no TypeError)",
    "no NaN in a result (arrays, dataclasses, SimResult frames, JSON figures)",
    "no hang: each case finishes within the time limit",
    "a CLI command exits 0, or 2 with a message (`error: ...` from vehdyn, `Usage/Error` "
    "from click) and never a traceback; `--json` output parses and holds no NaN",
    "a plausibility warning names the value (`field = value: why`)",
]

KINDS = {
    "vehicle_toml": "preset vehicle files with values replaced (types, units, huge/tiny/"
                    "NaN/inf), keys removed and unknown keys added; then the derived models "
                    "(bicycle, quarter car, roll, rollover)",
    "vehicle_toml_text": "vehicle TOML text truncated or with bytes garbled",
    "scenario_toml": "shipped scenario files mutated likewise; set-up, and a short run when "
                     "the run is small",
    "study_toml": "shipped study files mutated likewise; set-up (cases, drivers, systems)",
    "cli": "every command's options and arguments (quantities with odd units, junk text, "
           "missing and odd files, --out at a file)",
    "long_run": "an hour (default suite: a minute) of 120 km/h on an ISO 8608 class C road",
    "api": "constructors and main methods of vehdyn.handling, ride, roll, comfort, road, "
           "maneuvers and vehdyn.full_vehicle.Scenario with odd values",
}

#: (input, what happened, fix, regression test) of each bug the fuzzing found
R = "tests/test_fuzz_regressions.py::"
BUGS: list[tuple[str, str, str, str]] = [
    ("scenario `[vehicle] preset = -1.0`", "TypeError (pathlib)", "scenarios: preset/path/"
     "tire_model must be strings", R + "test_scenario_vehicle_preset_that_is_not_a_string"),
    ("scenario `initial = 1.0` (any section not a table)", "TypeError (dict())",
     "scenarios: `_section` checks every table", R + "test_scenario_sections_that_are_not_tables"),
    ("scenario table input `times = 1.0`", "TypeError (iterating a float)",
     "scenarios: times/values must be arrays",
     R + "test_scenario_table_input_times_not_an_array"),
    ("scenario/study/multi-axle file starting with byte 0x80", "UnicodeDecodeError",
     "loaders catch it as invalid TOML", R + "test_scenario_and_study_files_that_are_not_utf8"),
    ("vehicle file starting with byte 0x80", "UnicodeDecodeError",
     "params: the loader catches it as invalid TOML",
     R + "test_vehicle_file_that_is_not_utf8"),
    ("`vehdyn run dir.toml` (a folder)", "IsADirectoryError", "study: a path must be a file",
     R + "test_study_path_that_is_a_folder"),
    ("`Bicycle(...).eigenvalues(6e-176)`", "NaN eigenvalues (U^2 underflows)",
     "handling: `SPEED_RANGE` 1 mm/s..1e6 m/s", R + "test_bicycle_speed_outside_its_range"),
    ("`Bicycle(..., cr=2.03e158)`", "NaN and a zero eigenvalue", "handling: `BICYCLE_RANGES`",
     R + "test_bicycle_stiffness_far_beyond_a_vehicle"),
    ("`MultiAxle(1e-300, 1750, axles)`", "NaN gains", "handling: MultiAxle/AxleGroup ranges",
     R + "test_multi_axle_mass_far_below_a_vehicle"),
    ("`Handling3Dof.from_vehicle(car).eigenvalues(1e300)`", "LinAlgError",
     "roll: speed range", R + "test_handling3dof_speed_outside_its_range"),
    ("`friction_step(x_step=None, ...)`, `uniform_friction(None)`", "TypeError",
     "road: numbers checked", R + "test_friction_step_with_none"),
    ("`maneuvers.evaluate(ramp_step(0.05), [1.0, 'x'])`", "ValueError",
     "maneuvers: times checked", R + "test_evaluate_times_that_are_not_numbers"),
    ("`comfort.weighting_magnitude([1e300])`", "NaN", "comfort: `MAX_FREQUENCY` 1 MHz",
     R + "test_comfort_frequency_and_sampling_rate_ceilings"),
    ("`comfort.assess_time_history(a, fs=1e300)`", "ValueError (argmin of empty)",
     "comfort: fs ceiling", R + "test_comfort_frequency_and_sampling_rate_ceilings"),
    ("`weighting_magnitude(f, name=[])`", "TypeError (unhashable)", "comfort: name type",
     R + "test_uniform_friction_none_and_weighting_name_not_a_string"),
    ("`BouncePitch(..., ksf=1e300)`, `BounceRoll(track=1.8e308, ...)`",
     "LinAlgError (SVD did not converge)", "ride: matrices finite and modes computable at "
     "set-up", R + "test_ride_model_stiffness_that_overflows_the_matrices"),
    ("`vehdyn simulate NAME --out afile`, `vehdyn ride --out afile`", "FileExistsError",
     "cli: output_folder", R + "test_cli_out_pointing_at_a_file"),
    ("`vehdyn sweep --list`", "exit 2 (missing FILE)", "cli: FILE optional with --list",
     R + "test_sweep_list_needs_no_file"),
    ("vehicle file `name = nan`; `AxleGroup(..., name=nan)`", "a vehicle named NaN",
     "params: Vehicle name/description/source must be strings (in `_check`)",
     R + "test_names_that_are_not_strings"),
    ("vehicle file `mass = 1.27e308` (the large run)", "NaN in the derived figures (m g "
     "overflows)", "params: every vehicle parameter at most 1e30 in SI units (`_check`)",
     R + "test_vehicle_mass_that_overflows_its_weight"),
    ("`SinusoidalRoad(wavelength=5e-324)`", "NaN heights", "road: wavelength >= 1 mm",
     R + "test_sinusoidal_road_wavelength_too_short_for_its_phase"),
    ("`swept_sine(0.05, f0=1.8e308)`, `sine_with_dwell(0.05, frequency=1.8e308)`",
     "NaN inputs (the phase overflows)", "maneuvers: `LIMITS` on times, frequencies, rates, "
     "shifts, amplitudes", R + "test_maneuver_parameters_whose_phase_overflows"),
    ("`Scenario(dt=5e-324)`", "OverflowError (round(inf))", "full_vehicle: `Scenario.dt` "
     ">= 1 us (`MIN_STEP`), at most 2e7 steps (`MAX_STEPS`)",
     R + "test_scenario_with_a_denormal_step"),
    ("`Scenario(duration=0.5, output_interval=1e300)`", "OverflowError/TypingError in "
     "simulate; 0.5 s with output_interval 1 s: a 1-row result", "full_vehicle: "
     "`output_interval <= duration`", R + "test_scenario_output_interval_longer_than_the_run"),
    ("`Scenario(steering=nan)` (the second large run)", "NaN in the result",
     "full_vehicle: scripted inputs given as numbers must be finite",
     R + "test_scenario_input_that_is_nan"),
]
