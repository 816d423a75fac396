"""Road adhesion maps: the friction scale factor under a wheel as a function of road position.

A friction map gives ``mu_scale(X, Y)``, the factor that multiplies a tire's peak friction on
the reference (dry) road: 1 on the reference road, about 0.5 on a wet road, 0.1 to 0.2 on ice
(typical values, e.g. Gillespie, *Fundamentals of Vehicle Dynamics*, Table 3.2; the ME 513
slides' Burckhardt sets show the same ordering of dry asphalt, wet asphalt, snow and ice).
X is the earth-fixed distance along the road and Y the lateral position (ISO 8855: Y to the
left) [m].

Every map is a base value plus an ordered list of rectangular patches
``x0 <= X <= x1, y0 <= Y < y1`` with their own value, each optionally blended in over a ramp
length along X (later patches lie on top of earlier ones). The map packs to one float64 array

``[n_patches, base, x0, x1, y0, y1, mu, ramp, x0, x1, ...]``

that :func:`friction_at` evaluates inside compiled loops (the full vehicle calls it for each
wheel and integration step).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from numba import njit

from ..errors import ParameterError, check_finite
from ..units import to_si

__all__ = [
    "FrictionMap",
    "FrictionPatch",
    "uniform_friction",
    "friction_step",
    "split_friction",
    "friction_from_dict",
    "friction_at",
    "ROAD_ADHESION",
]

#: Typical adhesion scale factors relative to dry asphalt (Gillespie Table 3.2, rounded).
ROAD_ADHESION = {"dry": 1.0, "wet": 0.5, "snow": 0.25, "ice": 0.12}

_INF = 1.0e30


@njit(cache=True)
def _ramp_weight(x, x0, x1, ramp):
    """Weight in [0, 1] of a patch spanning [x0, x1] along X, linear over ``ramp`` at each end."""
    if x < x0 or x > x1:
        return 0.0
    if ramp <= 0.0:
        return 1.0
    w = 1.0
    if x < x0 + ramp:
        w = (x - x0) / ramp
    if x > x1 - ramp:
        w2 = (x1 - x) / ramp
        if w2 < w:
            w = w2
    return w


@njit(cache=True)
def friction_at(packed, x, y):
    """Friction scale factor at earth-fixed road position (x, y) from a packed map [-]."""
    n = int(packed[0])
    mu = packed[1]
    for k in range(n):
        j = 2 + 6 * k
        if y >= packed[j + 2] and y < packed[j + 3]:
            w = _ramp_weight(x, packed[j], packed[j + 1], packed[j + 5])
            if w > 0.0:
                mu = mu + w * (packed[j + 4] - mu)
    return mu


@dataclass(frozen=True)
class FrictionPatch:
    """A rectangle of the road with its own adhesion factor ``mu``.

    ``x0 <= X <= x1`` along the road and ``y0 <= Y < y1`` across it [m]; ``ramp`` [m] blends
    the value in linearly at the entry and out at the exit (0 for a sharp edge).
    """

    mu: float
    x0: float = -_INF
    x1: float = _INF
    y0: float = -_INF
    y1: float = _INF
    ramp: float = 0.0

    def __post_init__(self) -> None:
        _check_mu("FrictionPatch.mu", self.mu)
        for name in ("x0", "x1", "y0", "y1", "ramp"):
            v = getattr(self, name)
            if not isinstance(v, (int, float)) or math.isnan(v):
                raise ParameterError(f"FrictionPatch.{name}", v, "must be a number [m]")
        if self.x1 < self.x0:
            raise ParameterError("FrictionPatch.x1", self.x1, f"must be >= x0 ({self.x0:g} m)")
        if self.y1 <= self.y0:
            raise ParameterError("FrictionPatch.y1", self.y1, f"must be > y0 ({self.y0:g} m)")
        if self.ramp < 0.0:
            raise ParameterError("FrictionPatch.ramp", self.ramp, "must be >= 0 [m]")


def _check_mu(name: str, mu) -> None:
    if not isinstance(mu, (int, float)) or not (0.0 < float(mu) <= 3.0):
        raise ParameterError(name, mu, "must be a friction scale factor in (0, 3]")


@dataclass(frozen=True)
class FrictionMap:
    """Adhesion factor under the wheels: ``base`` everywhere, overridden by ``patches``.

    Build with :func:`uniform_friction`, :func:`friction_step`, :func:`split_friction` or
    directly with a tuple of :class:`FrictionPatch`.
    """

    base: float = 1.0
    patches: tuple[FrictionPatch, ...] = field(default_factory=tuple)
    name: str = "uniform"

    def __post_init__(self) -> None:
        _check_mu("FrictionMap.base", self.base)
        object.__setattr__(self, "patches", tuple(self.patches))
        for p in self.patches:
            if not isinstance(p, FrictionPatch):
                raise ParameterError("FrictionMap.patches", p, "must hold FrictionPatch items")

    def pack(self) -> np.ndarray:
        """The packed float64 array evaluated by :func:`friction_at`."""
        out = [float(len(self.patches)), float(self.base)]
        for p in self.patches:
            out += [p.x0, p.x1, p.y0, p.y1, p.mu, p.ramp]
        return np.asarray(out, dtype=np.float64)

    def mu(self, x, y=0.0) -> np.ndarray:
        """Adhesion factor at road positions ``x``, ``y`` [m] (vectorised)."""
        xb, yb = np.broadcast_arrays(np.asarray(x, float), np.asarray(y, float))
        packed = self.pack()
        flat = np.array([friction_at(packed, a, b) for a, b in zip(xb.ravel(), yb.ravel())])
        return flat.reshape(xb.shape)

    def describe(self) -> dict:
        """Plain description for a result's metadata."""
        return {
            "name": self.name,
            "base": self.base,
            "patches": [
                {"mu": p.mu, "x0": p.x0, "x1": p.x1, "y0": p.y0, "y1": p.y1, "ramp": p.ramp}
                for p in self.patches
            ],
        }


def uniform_friction(mu: float = 1.0) -> FrictionMap:
    """The same adhesion factor everywhere (1 dry reference, ~0.5 wet, ~0.1-0.2 ice)."""
    mu = check_finite("uniform_friction.mu", mu)
    return FrictionMap(base=mu, name=f"uniform {mu:g}")


def friction_step(x_step: float, mu_before: float, mu_after: float, ramp: float = 0.0):
    """A change of adhesion along the road at ``X = x_step`` [m] (over ``ramp`` metres)."""
    mu_after, x_step, ramp, mu_before = (
        check_finite(f"friction_step.{k}", v) for k, v in
        (("mu_after", mu_after), ("x_step", x_step), ("ramp", ramp), ("mu_before", mu_before)))
    patch = FrictionPatch(mu=mu_after, x0=x_step, x1=_INF, ramp=ramp)
    return FrictionMap(base=mu_before, patches=(patch,), name="mu step")


def split_friction(
    mu_left: float, mu_right: float, y_split: float = 0.0, x0: float = -_INF, x1: float = _INF
) -> FrictionMap:
    """Split-mu road: ``mu_left`` for Y >= y_split, ``mu_right`` below, over X in [x0, x1]."""
    mu_left, mu_right, y_split = (
        check_finite(f"split_friction.{k}", v) for k, v in
        (("mu_left", mu_left), ("mu_right", mu_right), ("y_split", y_split)))
    for k, v in (("x0", x0), ("x1", x1)):
        if isinstance(v, bool) or not isinstance(v, (int, float)) or v != v:
            raise ParameterError(f"split_friction.{k}", v, "must be a number (inf allowed)")
    if x0 == -_INF and x1 == _INF:
        base = float(mu_right)
        patches = (FrictionPatch(mu=float(mu_left), y0=float(y_split)),)
    else:
        base = 1.0
        patches = (
            FrictionPatch(mu=float(mu_right), x0=x0, x1=x1, y1=float(y_split)),
            FrictionPatch(mu=float(mu_left), x0=x0, x1=x1, y0=float(y_split)),
        )
    return FrictionMap(base=base, patches=patches, name="split mu")


def _mu_value(raw, key: str, source: str | None) -> float:
    if isinstance(raw, str) and raw.strip().lower() in ROAD_ADHESION:
        return ROAD_ADHESION[raw.strip().lower()]
    v = to_si(raw, None, field=key)
    _check_mu(key, v)
    return float(v)


def friction_from_dict(data: dict | None, source: str | None = None) -> FrictionMap:
    """A friction map from a TOML table (values may carry units; mu may be dry/wet/snow/ice).

    ``type = "uniform"`` (``mu``), ``"step"`` (``x``, ``mu_before``, ``mu_after``, ``ramp``),
    ``"split"`` (``mu_left``, ``mu_right``, ``y_split``, optional ``x_start``/``x_end``) or
    ``"patches"`` (``base`` and ``[[friction.patch]]`` tables with ``mu``, ``x_start``,
    ``x_end``, ``y_min``, ``y_max``, ``ramp``).
    """
    if data is None:
        return uniform_friction(1.0)
    if not isinstance(data, dict):
        raise ParameterError("friction", data, "must be a table", source=source)
    d = dict(data)
    kind = str(d.pop("type", "uniform"))

    def length(key, default):
        if key not in d:
            return default
        return float(to_si(d.pop(key), "m", field=f"friction.{key}"))

    if kind == "uniform":
        fm = uniform_friction(_mu_value(d.pop("mu", 1.0), "friction.mu", source))
    elif kind == "step":
        x = length("x", None)
        if x is None:
            raise ParameterError("friction.x", None, "is required for type 'step'", source=source)
        mb = _mu_value(d.pop("mu_before", 1.0), "friction.mu_before", source)
        ma = _mu_value(d.pop("mu_after", 0.5), "friction.mu_after", source)
        fm = friction_step(x, mb, ma, length("ramp", 0.0))
    elif kind == "split":
        ml = _mu_value(d.pop("mu_left", 1.0), "friction.mu_left", source)
        mr = _mu_value(d.pop("mu_right", 0.2), "friction.mu_right", source)
        fm = split_friction(
            ml, mr, length("y_split", 0.0), length("x_start", -_INF), length("x_end", _INF)
        )
    elif kind == "patches":
        base = _mu_value(d.pop("base", 1.0), "friction.base", source)
        patches = []
        for k, pt in enumerate(d.pop("patch", [])):
            pt = dict(pt)
            where = f"friction.patch[{k}]"

            def ln(key, default, pt=pt, where=where):
                return float(to_si(pt.pop(key), "m", field=f"{where}.{key}")) if key in pt else (
                    default
                )

            mu = _mu_value(pt.pop("mu", 1.0), f"{where}.mu", source)
            patches.append(
                FrictionPatch(
                    mu=mu, x0=ln("x_start", -_INF), x1=ln("x_end", _INF),
                    y0=ln("y_min", -_INF), y1=ln("y_max", _INF), ramp=ln("ramp", 0.0),
                )
            )
            if pt:
                raise ParameterError(
                    f"{where}.{next(iter(pt))}", None, "is not a known key", source=source
                )
        fm = FrictionMap(base=base, patches=tuple(patches), name="patches")
    else:
        raise ParameterError(
            "friction.type", kind, "must be one of uniform, step, split, patches", source=source
        )
    if d:
        key = next(iter(d))
        raise ParameterError(f"friction.{key}", d[key], "is not a known key", source=source)
    return fm
