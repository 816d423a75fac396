"""Factor distributions and the designs that place runs: grid, Latin hypercube, Sobol, Monte
Carlo and the Saltelli pick-freeze design for Sobol indices.

Every sampled design draws points ``u`` in the unit cube and maps each column through the
inverse CDF (``ppf``) of its factor's distribution, so any distribution works with any
design. The random streams come from ``numpy.random.default_rng(seed)`` (Monte Carlo) and
``scipy.stats.qmc`` (Latin hypercube, scrambled Sobol' sequences) seeded with the same seed:
a design is a pure function of its description and seed.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..errors import ParameterError

__all__ = ["Normal", "Uniform", "LogNormal", "TruncatedNormal", "Levels", "DESIGNS",
           "distribution_from", "sample_unit", "Design", "make_design"]

DESIGNS = ("grid", "lhs", "sobol", "monte-carlo", "saltelli")
_DESIGN_ALIASES = {"grid": "grid", "full-grid": "grid", "lhs": "lhs",
                   "latin-hypercube": "lhs", "sobol": "sobol", "mc": "monte-carlo",
                   "monte-carlo": "monte-carlo", "montecarlo": "monte-carlo",
                   "saltelli": "saltelli"}


def _finite(where: str, v) -> float:
    try:
        x = float(v)
    except (TypeError, ValueError):
        raise ParameterError(where, v, "must be a number") from None
    if not math.isfinite(x):
        raise ParameterError(where, v, "must be finite")
    return x


@dataclass(frozen=True)
class Normal:
    """Normal distribution with ``mean`` and standard deviation ``std`` (> 0)."""

    mean: float
    std: float
    where: str = "normal"

    def __post_init__(self) -> None:
        object.__setattr__(self, "mean", _finite(f"{self.where}.mean", self.mean))
        s = _finite(f"{self.where}.std", self.std)
        if s <= 0.0:
            raise ParameterError(f"{self.where}.std", s, "must be > 0 (a width)")
        object.__setattr__(self, "std", s)

    def ppf(self, u):
        from scipy.stats import norm

        return norm.ppf(u, loc=self.mean, scale=self.std)

    @property
    def expectation(self) -> float:
        return self.mean

    def describe(self) -> dict:
        return {"distribution": "normal", "mean": self.mean, "std": self.std}


@dataclass(frozen=True)
class Uniform:
    """Uniform distribution on ``[low, high]`` (``high > low``)."""

    low: float
    high: float
    where: str = "uniform"

    def __post_init__(self) -> None:
        lo = _finite(f"{self.where}.low", self.low)
        hi = _finite(f"{self.where}.high", self.high)
        if not hi > lo:
            raise ParameterError(f"{self.where}.high", hi, f"must be > low ({lo:g}): the "
                                 "width must be positive")
        object.__setattr__(self, "low", lo)
        object.__setattr__(self, "high", hi)

    def ppf(self, u):
        return self.low + (self.high - self.low) * np.asarray(u, float)

    @property
    def expectation(self) -> float:
        return 0.5 * (self.low + self.high)

    def describe(self) -> dict:
        return {"distribution": "uniform", "low": self.low, "high": self.high}


@dataclass(frozen=True)
class LogNormal:
    """Log-normal distribution of a positive quantity with ``mean`` and ``std`` (of the
    quantity itself): ``ln X ~ N(mu, sigma)`` with ``sigma^2 = ln(1 + (std/mean)^2)`` and
    ``mu = ln(mean) - sigma^2/2``."""

    mean: float
    std: float
    where: str = "lognormal"

    def __post_init__(self) -> None:
        m = _finite(f"{self.where}.mean", self.mean)
        s = _finite(f"{self.where}.std", self.std)
        if m <= 0.0:
            raise ParameterError(f"{self.where}.mean", m, "must be > 0 (a log-normal quantity "
                                 "is positive)")
        if s <= 0.0:
            raise ParameterError(f"{self.where}.std", s, "must be > 0 (a width)")
        object.__setattr__(self, "mean", m)
        object.__setattr__(self, "std", s)

    @property
    def sigma(self) -> float:
        return math.sqrt(math.log1p((self.std / self.mean) ** 2))

    @property
    def mu(self) -> float:
        return math.log(self.mean) - 0.5 * self.sigma ** 2

    def ppf(self, u):
        from scipy.stats import norm

        return np.exp(self.mu + self.sigma * norm.ppf(u))

    @property
    def expectation(self) -> float:
        return self.mean

    def describe(self) -> dict:
        return {"distribution": "lognormal", "mean": self.mean, "std": self.std}


@dataclass(frozen=True)
class TruncatedNormal:
    """A normal distribution (``mean``, ``std``) truncated to ``[low, high]``."""

    mean: float
    std: float
    low: float = -math.inf
    high: float = math.inf
    where: str = "truncated-normal"

    def __post_init__(self) -> None:
        m = _finite(f"{self.where}.mean", self.mean)
        s = _finite(f"{self.where}.std", self.std)
        if s <= 0.0:
            raise ParameterError(f"{self.where}.std", s, "must be > 0 (a width)")
        lo = float(self.low)
        hi = float(self.high)
        if math.isnan(lo) or math.isnan(hi) or not hi > lo:
            raise ParameterError(f"{self.where}.high", hi, f"must be > low ({lo:g})")
        object.__setattr__(self, "mean", m)
        object.__setattr__(self, "std", s)
        object.__setattr__(self, "low", lo)
        object.__setattr__(self, "high", hi)

    def _dist(self):
        from scipy.stats import truncnorm

        return truncnorm((self.low - self.mean) / self.std, (self.high - self.mean) / self.std,
                         loc=self.mean, scale=self.std)

    def ppf(self, u):
        return self._dist().ppf(u)

    @property
    def expectation(self) -> float:
        return float(self._dist().mean())

    def describe(self) -> dict:
        return {"distribution": "truncated-normal", "mean": self.mean, "std": self.std,
                "low": self.low, "high": self.high}


@dataclass(frozen=True)
class Levels:
    """Given values of a factor (a grid axis, or levels crossed with a sampled design)."""

    values: tuple

    def __post_init__(self) -> None:
        vals = tuple(self.values)
        if not vals:
            raise ParameterError("levels", list(vals), "must hold at least one value")
        object.__setattr__(self, "values", vals)

    @property
    def numeric(self) -> bool:
        return all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in self.values)

    def describe(self) -> dict:
        return {"levels": list(self.values)}


_DISTRIBUTIONS = {"normal": Normal, "uniform": Uniform, "lognormal": LogNormal,
                  "log-normal": LogNormal, "truncated-normal": TruncatedNormal,
                  "truncnormal": TruncatedNormal, "truncated_normal": TruncatedNormal}


def distribution_from(spec: dict, convert, where: str):
    """A distribution from a table ``{distribution = "normal", mean = ..., std = ...}``.

    ``convert(raw, key)`` turns a value (possibly with units) into SI.
    """
    d = dict(spec)
    kind = d.pop("distribution", None)
    cls = _DISTRIBUTIONS.get(str(kind).lower() if kind is not None else None)
    if cls is None:
        raise ParameterError(f"{where}.distribution", kind,
                             "must be one of normal, uniform, lognormal, truncated-normal")
    keys = {Normal: ("mean", "std"), Uniform: ("low", "high"), LogNormal: ("mean", "std"),
            TruncatedNormal: ("mean", "std", "low", "high")}[cls]
    required = keys[:2]
    kw = {}
    for k in list(d):
        if k not in keys:
            raise ParameterError(f"{where}.{k}", d[k], f"is not a key of a {kind} "
                                 f"distribution ({', '.join(keys)})")
        kw[k] = convert(d.pop(k), f"{where}.{k}")
    for k in required:
        if k not in kw:
            raise ParameterError(f"{where}.{k}", None, f"is required for a {kind} distribution")
    return cls(**kw, where=where)


def sample_unit(design: str, n: int, d: int, seed: int) -> np.ndarray:
    """``n`` points in the unit cube ``[0, 1)^d`` of a sampled design (rows are runs)."""
    from scipy.stats import qmc

    if design == "monte-carlo":
        return np.random.default_rng(seed).random((n, d))
    if design == "lhs":
        return qmc.LatinHypercube(d=d, seed=np.random.default_rng(seed)).random(n)
    if design in ("sobol", "saltelli"):
        import warnings

        eng = qmc.Sobol(d=d, scramble=True, seed=np.random.default_rng(seed))
        with warnings.catch_warnings():  # n need not be a power of 2 (balance is then lost)
            warnings.simplefilter("ignore", UserWarning)
            return eng.random(n)
    raise ParameterError("design", design, f"must be one of {', '.join(DESIGNS)}")


@dataclass
class Design:
    """Where the runs lie: ``dims`` (names and sizes, runs in C order), the factor values of
    every run (``values[name]``, flat arrays of ``n_runs``), the coordinates of each dim and,
    for sampled designs, the sampled factors as variables along ``run``."""

    kind: str
    dims: dict
    coords: dict
    values: dict
    sampled: tuple = ()
    blocks: np.ndarray | None = None  # saltelli: 0 = A, 1 = B, 2 + i = AB_i

    @property
    def n_runs(self) -> int:
        return int(np.prod(list(self.dims.values()))) if self.dims else 1

    @property
    def shape(self) -> tuple:
        return tuple(self.dims.values())


def _level_array(vals):
    if all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in vals):
        return np.asarray(vals, dtype=float)
    return np.asarray([str(v) for v in vals], dtype=object)


def make_design(factors: dict, design: str = "grid", n: int | None = None,
                seed: int = 0) -> Design:
    """Place the runs of a sweep.

    ``factors`` maps names to :class:`Levels` (or plain lists) and distributions. ``grid``: the
    full factorial of the levels (distributions are not allowed). ``lhs``, ``sobol``,
    ``monte-carlo``: ``n`` points of the distributions (dim ``run``), crossed with the full
    factorial of any :class:`Levels` factors. ``saltelli``: the pick-freeze matrices A, B and
    AB_i (Saltelli et al. 2010) of ``n`` base points for :func:`vehdyn.sweep.sobol_indices`,
    ``n (d + 2)`` runs per level combination.
    """
    kind = _DESIGN_ALIASES.get(str(design).lower())
    if kind is None:
        raise ParameterError("design", design, f"must be one of {', '.join(DESIGNS)}")
    if not isinstance(factors, dict) or not factors:
        raise ParameterError("factors", factors, "must name at least one factor (an empty "
                             "design has no runs)")
    if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or seed < 0:
        raise ParameterError("seed", seed, "must be an integer >= 0")
    levels = {}
    dists = {}
    for name, spec in factors.items():
        if isinstance(spec, (list, tuple, np.ndarray)):
            vals = np.asarray(spec).tolist() if isinstance(spec, np.ndarray) else list(spec)
            if not vals:
                raise ParameterError(f"factors.{name}", [], "must hold at least one level "
                                     "(an empty design has no runs)")
            spec = Levels(tuple(vals))
        if isinstance(spec, Levels):
            if not spec.values:
                raise ParameterError(f"factors.{name}", [], "must hold at least one level")
            levels[name] = spec
        elif hasattr(spec, "ppf"):
            dists[name] = spec
        else:
            raise ParameterError(f"factors.{name}", spec, "must be a list of levels or a "
                                 "distribution (Normal, Uniform, LogNormal, TruncatedNormal)")
    grid_dims = {name: len(lv.values) for name, lv in levels.items()}
    grid_coords = {name: _level_array(lv.values) for name, lv in levels.items()}
    if kind == "grid":
        if dists:
            name = next(iter(dists))
            raise ParameterError(f"factors.{name}", dists[name].describe(),
                                 "a grid takes lists of levels; use a sampled design "
                                 "(lhs, sobol, monte-carlo) for distributions")
        if n is not None:
            raise ParameterError("n", n, "is not used by a grid (its size is the product of "
                                 "the numbers of levels)")
        dims = grid_dims
        idx = np.indices(tuple(dims.values())).reshape(len(dims), -1)
        values = {name: grid_coords[name][idx[k]] for k, name in enumerate(dims)}
        return Design("grid", dims, grid_coords, values)
    if not dists:
        raise ParameterError("factors", list(factors), f"a {kind} design needs at least one "
                             "distribution")
    if isinstance(n, bool) or not isinstance(n, (int, np.integer)) or n < 1:
        raise ParameterError("n", n, f"must be an integer >= 1 (the number of {kind} samples)")
    names = list(dists)
    d = len(names)
    blocks = None
    if kind == "saltelli":
        ab = sample_unit("saltelli", int(n), 2 * d, seed)
        A, B = ab[:, :d], ab[:, d:]
        mats = [A, B]
        for i in range(d):
            m = A.copy()
            m[:, i] = B[:, i]
            mats.append(m)
        u = np.vstack(mats)
        blocks = np.repeat(np.arange(d + 2), int(n))
    else:
        u = sample_unit(kind, int(n), d, seed)
    samples = {name: np.asarray(dists[name].ppf(u[:, k]), dtype=float)
               for k, name in enumerate(names)}
    n_s = u.shape[0]
    dims = {"run": n_s, **grid_dims}
    shape = tuple(dims.values())
    idx = np.indices(shape).reshape(len(shape), -1)
    values = {name: samples[name][idx[0]] for name in names}
    for k, name in enumerate(grid_dims, start=1):
        values[name] = grid_coords[name][idx[k]]
    coords = {"run": np.arange(n_s), **grid_coords}
    for name in names:
        coords[name] = samples[name]
    return Design(kind, dims, coords, values, tuple(names), blocks)
