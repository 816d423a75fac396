"""Shared helpers of the linear ride models: frequency grids, output specifications, the
compiled exact-discretisation loop and small conversions."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import scipy.linalg as sla
from numba import njit

from ..errors import ParameterError

__all__ = ["OutputSpec", "lti_run", "undamped_frequencies", "MAX_STEPS"]

#: Largest number of time steps :meth:`LinearRideModel.simulate` accepts (memory bound).
MAX_STEPS = 5e7


def undamped_frequencies(k, m) -> np.ndarray:
    """Undamped natural frequencies [Hz], ascending, of ``M q'' + K q = 0``: the roots of
    ``det(K - w^2 M) = 0`` (symmetric K, positive definite M) as ``w / 2 pi``; round-off
    below zero of a rigid-body mode is cleared."""
    w2 = sla.eigh(k, m, eigvals_only=True)
    return np.sqrt(np.clip(w2, 0.0, None)) / (2 * math.pi)


def _frequency_grid(f) -> np.ndarray:
    """``f`` as a non-empty 1-D float array of finite frequencies >= 0 [Hz], or ParameterError
    naming the first offending value."""
    try:
        arr = np.atleast_1d(np.asarray(f, dtype=float))
    except (TypeError, ValueError):
        raise ParameterError("f", f, "must be a 1-D array of frequencies [Hz]") from None
    if arr.ndim != 1 or arr.size == 0:
        raise ParameterError("f", f"array of shape {arr.shape}",
                             "must be a non-empty 1-D array of frequencies [Hz]")
    bad = ~np.isfinite(arr) | (arr < 0)
    if np.any(bad):
        raise ParameterError("f", float(arr[bad][0]), "frequencies must be finite and >= 0 Hz")
    return arr


def _names(outputs) -> tuple[str, ...]:
    """Output names; a single string is one name (not its characters)."""
    return (outputs,) if isinstance(outputs, str) else tuple(outputs)


def _road_psd_values(road, n) -> np.ndarray:
    """Values of a spatial road PSD callable ``Gd(n)`` [m^3], checked finite and >= 0."""
    if not callable(road):
        raise ParameterError("road", type(road).__name__, "must be a spatial PSD callable Gd(n) "
                             "[m^3], e.g. vehdyn.road.iso8608_psd('C')")
    g = np.broadcast_to(np.asarray(road(n), dtype=float), np.shape(n))
    if not np.all(np.isfinite(g) & (g >= 0)):
        raise ParameterError("road", "PSD values negative or non-finite",
                             "a road PSD must return finite values >= 0")
    return g


def _check_damped(a, name: str) -> None:
    """ParameterError unless the state matrix is asymptotically stable (a white-noise input
    gives a finite variance only then; an undamped mode makes it infinite)."""
    ev = np.linalg.eigvals(a)
    if ev.size and np.max(ev.real) >= -1e-9 * max(1.0, float(np.max(np.abs(ev)))):
        raise ParameterError("damping", name, "every mode must be damped (a suspension or tire "
                             "damper > 0) for a finite variance under a random road")


@dataclass(frozen=True)
class OutputSpec:
    """An output ``y = q.x + v.x' + a.x'' + u.road + du.road'`` with its unit."""

    name: str
    unit: str
    q: np.ndarray
    v: np.ndarray
    a: np.ndarray
    u: np.ndarray
    du: np.ndarray


@njit(cache=True)
def lti_run(ad, bd, c, dv, ru, v, u, x0):
    """Discrete LTI recursion ``x[k+1] = Ad x[k] + Bd v[k]``, ``y[k] = C x[k] + Dv v[k] + Ru
    u[k]`` over flat float64 arrays (compiled; one call per simulation)."""
    nt = v.shape[0]
    nx = ad.shape[0]
    ny = c.shape[0]
    y = np.empty((nt, ny))
    x = x0.copy()
    xn = np.empty(nx)
    for k in range(nt):
        for i in range(ny):
            acc = 0.0
            for j in range(nx):
                acc += c[i, j] * x[j]
            for j in range(v.shape[1]):
                acc += dv[i, j] * v[k, j] + ru[i, j] * u[k, j]
            y[k, i] = acc
        for i in range(nx):
            acc = 0.0
            for j in range(nx):
                acc += ad[i, j] * x[j]
            for j in range(v.shape[1]):
                acc += bd[i, j] * v[k, j]
            xn[i] = acc
        x[:] = xn
        if not np.isfinite(x[0]):
            return y[: k + 1]
    return y



def _ss_to_tf(a, b, c):
    """SISO transfer function ``(num, den)`` (descending powers) of ``(A, B, C, 0)``."""
    from scipy.signal import ss2tf

    num, den = ss2tf(a, b, c, np.zeros((1, 1)))
    num = np.atleast_1d(np.squeeze(num))
    scale = max(np.abs(num).max(), 1e-300)
    nz = np.nonzero(np.abs(num) > 1e-10 * scale)[0]
    num = num[nz[0]:] if nz.size else np.zeros(1)
    return num, den


def _road_label(name: str) -> str:
    """Column / state name of a road input: ``road`` for the single input "road", else
    ``road_<input>``."""
    return "road" if name == "road" else f"road_{name}"


def _road_start(road) -> float:
    """First x of a gridded (random) profile, or of the latest-starting one in a composite."""
    from ..road.base import CompositeRoad
    from ..road.profiles import GriddedProfile

    if isinstance(road, GriddedProfile):
        return road.x0
    if isinstance(road, CompositeRoad):
        starts = [p.x0 for p in road.parts if isinstance(p, GriddedProfile)]
        return max(starts) if starts else 0.0
    return 0.0

