"""Road profiles: random (ISO 8608, measured PSDs, shaping filters) and the flat road.

Random profiles are generated once on a uniform grid, reproducibly from a seed, for a left and
a right wheel track, and then interpolated: linearly along x, and linearly across y between the
two tracks (constant outside them). Three generators (ME 513 CH 7 Part 2, "ISO 8608 Road Input
Model - time domain"):

- ``"harmonics"``: ``h(x) = sum_i sqrt(2 dn Gd(n_i)) cos(2 pi n_i x + phi_i)`` over N
  wavenumbers n_i evenly spaced in the band, phases uniform on [0, 2 pi);
- ``"ifft"``: the same sum with n_i = i/L on the FFT grid, evaluated by an inverse real FFT
  (the profile is then periodic with the length L);
- ``"shaping_filter"``: white noise through the first-order filter
  ``dz/dx = -Omega_b z + white``, discretised exactly (an Ornstein-Uhlenbeck recursion), for
  the slides' shaping-filter roads (alpha, sigma^2) and for ISO 8608 classes with a breakaway
  wavenumber n_b (``Gd(n) = Gd(n0) n0^2 / (n^2 + n_b^2)``, slides "ISO 8608 Road Input Model").

Left and right tracks are identical (``coherence="same"``), independent (``"independent"``) or
partly coherent: a float ``beta`` gives the exponential coherence model
``gamma(n) = exp(-beta B n)`` (B the distance between the tracks; a simple model chosen here,
not from the slides), and a callable ``gamma(n)`` any other model. The right track is built as
``gamma A + sqrt(1 - gamma^2) B`` from two independent spectra A, B of the same PSD, so both
tracks keep the target PSD and their coherence is ``gamma(n)``.
"""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np

from ..errors import ParameterError, check_finite, check_positive
from .base import MAX_POINTS, CompositeRoad, FlatRoad, RoadProfile, _xy
from .psd import (
    ISO8608_BAND,
    ISO8608_N0,
    RoadPSD,
    _check_band,
    iso8608_gd0,
    measured_surface,
    shaping_filter_road,
)

__all__ = [
    "RoadProfile",
    "FlatRoad",
    "CompositeRoad",
    "GriddedProfile",
    "RandomProfile",
    "generate_track",
    "exponential_coherence",
    "welch_psd",
]

_METHODS = ("ifft", "harmonics", "shaping_filter")


def _check_seed(seed) -> int:
    """A reproducible seed: an integer >= 0 (numpy's SeedSequence rule)."""
    if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or seed < 0:
        raise ParameterError("seed", seed, "must be an integer >= 0")
    return int(seed)


def _grid_points(length, dx, minimum: int = 16) -> int:
    """Number of grid points of a profile of ``length`` [m] at spacing ``dx`` [m]."""
    length = check_positive("length", length)
    dx = check_positive("dx", dx)
    if length / dx >= MAX_POINTS:
        raise ParameterError("length", length, f"gives {length / dx:.3g} points of dx = "
                             f"{dx:g} m; at most {MAX_POINTS:.0e} (raise dx or shorten)")
    n_points = int(round(length / dx)) + 1
    if n_points < minimum:
        raise ParameterError("length", length,
                             f"must span at least {minimum} points of dx = {dx:g} m")
    return n_points


def exponential_coherence(beta: float, track_distance: float) -> Callable:
    """``gamma(n) = exp(-beta B n)``: a simple coherence model of two parallel tracks B apart."""
    b = check_positive("beta", beta, allow_zero=True)
    d = check_positive("track_distance", track_distance)
    return lambda n: np.exp(-b * d * np.asarray(n, dtype=float))


class GriddedProfile(RoadProfile):
    """Left and right track heights on a uniform x grid, interpolated in x and y.

    Parameters
    ----------
    x0, dx : float
        First grid point and spacing [m].
    z_left, z_right : array_like
        Track heights [m] at ``x0 + k dx``.
    y_left, y_right : float
        Lateral positions of the tracks [m] (ISO y left, so ``y_left > y_right``).
    meta : dict, optional
        What generated the profile (returned by :meth:`describe`).
    """

    def __init__(self, x0, dx, z_left, z_right, y_left=0.75, y_right=-0.75, meta=None):
        self.x0 = check_finite("x0", x0)
        self.dx = check_positive("dx", dx)
        zl = np.ascontiguousarray(z_left, dtype=float)
        zr = np.ascontiguousarray(z_right, dtype=float)
        if zl.ndim != 1 or zl.shape != zr.shape or zl.size < 2:
            raise ParameterError("z_left, z_right", (zl.shape, zr.shape),
                                 "must be 1-D arrays of the same length >= 2")
        if not (np.all(np.isfinite(zl)) and np.all(np.isfinite(zr))):
            raise ParameterError("z_left, z_right", "non-finite values", "must be finite")
        self.y_left = check_finite("y_left", y_left)
        self.y_right = check_finite("y_right", y_right)
        if self.y_left <= self.y_right:
            raise ParameterError("y_left", y_left, f"must be > y_right ({y_right:g} m), ISO y left")
        self.z_left, self.z_right = zl, zr
        self.x = self.x0 + self.dx * np.arange(zl.size)
        self.meta = dict(meta or {})

    @property
    def x_end(self) -> float:
        """Last grid point [m]."""
        return float(self.x[-1])

    def height(self, x, y=0.0):
        """Height [m] at ``(x, y)``: linear in x on the grid (x outside the generated range is
        an error); across the road linear between the two tracks and constant beyond them
        (the profile has two tracks: a wheel outside them sees the nearer track)."""
        x, y = _xy(x, y)
        tol = 1e-9 * max(1.0, abs(self.x_end))
        if x.size and (x.min() < self.x0 - tol or x.max() > self.x_end + tol):
            raise ParameterError(
                "x", (float(x.min()), float(x.max())),
                f"must lie in the generated range [{self.x0:g}, {self.x_end:g}] m",
            )
        zl = np.interp(x, self.x, self.z_left)
        zr = np.interp(x, self.x, self.z_right)
        w = np.clip((y - self.y_right) / (self.y_left - self.y_right), 0.0, 1.0)
        return zr + w * (zl - zr)

    def track(self, side: str = "left") -> np.ndarray:
        """The stored heights of one track."""
        if side not in ("left", "right"):
            raise ParameterError("side", side, "must be 'left' or 'right'")
        return self.z_left if side == "left" else self.z_right

    def describe(self) -> dict:
        """The parameters as a dict (for a result's metadata)."""
        return {"type": "gridded", "x0": self.x0, "dx": self.dx, "length": self.x_end - self.x0,
                "y_left": self.y_left, "y_right": self.y_right, **self.meta}


def _coherence_fn(coherence, track_distance):
    if isinstance(coherence, str):
        if coherence == "same":
            return lambda n: np.ones_like(np.asarray(n, dtype=float))
        if coherence == "independent":
            return lambda n: np.zeros_like(np.asarray(n, dtype=float))
        raise ParameterError("coherence", coherence,
                             "must be 'same', 'independent', a float beta or a callable")
    if not callable(coherence):
        coherence = check_finite("coherence", coherence)
    if callable(coherence):
        def fn(n):
            g = np.asarray(coherence(np.asarray(n, dtype=float)), dtype=float)
            if np.any(g < 0) or np.any(g > 1) or not np.all(np.isfinite(g)):
                raise ParameterError("coherence", "values outside [0, 1]",
                                     "a coherence function must return values in [0, 1]")
            return g
        return fn
    return exponential_coherence(float(coherence), track_distance)


def generate_track(psd: Callable, n_points: int, dx: float, rng: np.random.Generator, *,
                   method: str = "ifft", band=ISO8608_BAND, n_harmonics: int = 2000,
                   coherence_fn=None):
    """One random track (and its second-track partner) with one-sided PSD ``psd(n)`` [m^3]
    (slides CH 7 Part 2, "ISO 8608 Road Input Model - time domain").

    Parameters
    ----------
    psd : callable
        One-sided spatial PSD ``Gd(n)`` [m^3] of the wavenumber n [cycles/m], values >= 0.
    n_points : int
        Number of heights, 2 to 5e7, spaced ``dx`` [m] > 0.
    dx : float
        Grid spacing [m].
    rng : numpy.random.Generator
        Source of the random phases (``np.random.default_rng(seed)``).
    method : {"ifft", "harmonics"}
        Harmonics on the FFT grid ``n_k = k / (n_points dx)`` by an inverse real FFT (periodic
        profile), or ``n_harmonics`` harmonics evenly spaced over ``band``.
    band : (float, float) or None
        Wavenumber band [cycles/m] of the harmonics (None: every FFT bin, ifft only).
    n_harmonics : int
        Number of harmonics of the "harmonics" method, >= 2.
    coherence_fn : callable, optional
        ``gamma(n)`` in [0, 1]; with it a second, partly coherent track is generated.

    Returns
    -------
    (ndarray, ndarray or None)
        ``z_a`` [m] with phases from ``rng``, and the second track ``gamma z_a +
        sqrt(1 - gamma^2) z_indep`` [m] (None without ``coherence_fn``).
    """
    if isinstance(n_points, bool) or not isinstance(n_points, (int, np.integer)) or \
            not 2 <= n_points <= MAX_POINTS:
        raise ParameterError("n_points", n_points, f"must be an integer in [2, {MAX_POINTS}]")
    dx = check_positive("dx", dx)
    if not isinstance(rng, np.random.Generator):
        raise ParameterError("rng", type(rng).__name__,
                             "must be a numpy Generator (np.random.default_rng(seed))")
    if not callable(psd):
        raise ParameterError("psd", type(psd).__name__, "must be a callable Gd(n) [m^3]")
    band = _check_band(band)
    psd = _checked_psd(psd)
    x = dx * np.arange(n_points)
    if method == "ifft":
        length = n_points * dx
        k = np.arange(n_points // 2 + 1)
        n = k / length
        g = np.zeros_like(n)
        inside = (n > band[0]) & (n <= band[1]) if band is not None else n > 0
        inside[0] = False
        if n_points % 2 == 0:
            inside[-1] = False  # the Nyquist term has no phase freedom
        g[inside] = psd(n[inside])
        amp = np.sqrt(2.0 * g / length)
        phi = rng.uniform(0.0, 2 * math.pi, n.size)
        spec_a = 0.5 * n_points * amp * np.exp(1j * phi)
        z_a = np.fft.irfft(spec_a, n_points)
        z_b = None
        if coherence_fn is not None:
            gam = np.clip(coherence_fn(n), 0.0, 1.0)
            psi = rng.uniform(0.0, 2 * math.pi, n.size)
            spec_i = 0.5 * n_points * amp * np.exp(1j * psi)
            z_b = np.fft.irfft(gam * spec_a + np.sqrt(1.0 - gam**2) * spec_i, n_points)
        return z_a, z_b
    if method == "harmonics":
        if band is None:
            raise ParameterError("band", None, "the harmonics method needs a finite band")
        if isinstance(n_harmonics, bool) or not isinstance(n_harmonics, (int, np.integer)):
            raise ParameterError("n_harmonics", n_harmonics, "must be an integer >= 2")
        nh = int(n_harmonics)
        if nh < 2:
            raise ParameterError("n_harmonics", n_harmonics, "must be >= 2")
        dn = (band[1] - band[0]) / nh
        n = band[0] + dn * (np.arange(nh) + 0.5)
        amp = np.sqrt(2.0 * dn * psd(n))
        phi = rng.uniform(0.0, 2 * math.pi, nh)
        psi = rng.uniform(0.0, 2 * math.pi, nh) if coherence_fn is not None else None
        gam = np.clip(coherence_fn(n), 0.0, 1.0) if coherence_fn is not None else None
        z_a = np.zeros(n_points)
        z_b = np.zeros(n_points) if coherence_fn is not None else None
        chunk = max(1, 2_000_000 // nh)
        for s in range(0, n_points, chunk):
            arg = 2 * math.pi * np.outer(x[s:s + chunk], n)
            z_a[s:s + chunk] = np.cos(arg + phi) @ amp
            if z_b is not None:
                z_b[s:s + chunk] = (gam * np.cos(arg + phi) + np.sqrt(1 - gam**2)
                                    * np.cos(arg + psi)) @ amp
        return z_a, z_b
    raise ParameterError("method", method, f"must be one of {_METHODS}")


def _checked_psd(psd):
    """Wrap a PSD callable so that its values are checked finite and >= 0 on use."""
    def fn(n):
        g = np.broadcast_to(np.asarray(psd(n), dtype=float), np.shape(n))
        if not np.all(np.isfinite(g) & (g >= 0)):
            raise ParameterError("psd", "negative or non-finite values",
                                 "a road PSD Gd(n) must return finite values >= 0 [m^3]")
        return g
    return fn


def _ou_track(n_points, dx, omega_b, sigma2, rng, coherence=None):
    """Exact discretisation of ``dz/dx = -Omega_b z + white`` with stationary variance sigma2."""
    from scipy.signal import lfilter

    a = math.exp(-omega_b * dx)
    g = math.sqrt(sigma2 * (1.0 - a * a))
    xi = rng.standard_normal((2, n_points))
    u = g * xi
    u[:, 0] = math.sqrt(sigma2) * xi[:, 0]  # start in the stationary distribution
    z = lfilter([1.0], [1.0, -a], u, axis=1)  # z[i] = a z[i-1] + u[i]
    za = z[0]
    if coherence is None:
        return za, None
    c = float(coherence)
    return za, c * za + math.sqrt(1.0 - c * c) * z[1]


class RandomProfile(GriddedProfile):
    """A random road profile generated from a PSD, reproducible from ``seed``.

    Use the constructors :meth:`iso8608`, :meth:`from_psd`, :meth:`measured` and
    :meth:`shaping_filter`.

    Parameters
    ----------
    psd : RoadPSD
        One-sided spatial PSD ``Gd(n)`` [m^3].
    length, dx : float
        Profile length and grid spacing [m] (at least 16 and at most 5e7 points).
    seed : int
        Seed (>= 0) of ``numpy.random.default_rng``: same seed, same profile.
    method : {"ifft", "harmonics"}
        See :func:`generate_track`.
    track_width : float
        Distance between the two wheel tracks [m]; they lie at ``y = +/- track_width/2``.
    coherence : {"same", "independent"} or float or callable
        Left/right tracks identical, independent, exponential coherence
        ``exp(-beta B n)`` with ``beta`` the float, or a callable ``gamma(n)`` in [0, 1].
    x_start : float
        X of the first grid point [m].
    band : (float, float) or None
        Wavenumber band [cycles/m] (default ISO 8608's 0.01 to 10, cut at the Nyquist
        wavenumber ``1/(2 dx)``, which must lie above the band's lower end).
    n_harmonics : int
        Harmonics of the "harmonics" method.
    """

    def __init__(self, psd: RoadPSD, *, length: float = 500.0, dx: float = 0.05, seed: int = 0,
                 method: str = "ifft", track_width: float = 1.5, coherence="same",
                 x_start: float = 0.0, band=ISO8608_BAND, n_harmonics: int = 2000) -> None:
        n_points = _grid_points(length, dx)
        tw = check_positive("track_width", track_width)
        seed = _check_seed(seed)
        if method not in ("ifft", "harmonics"):
            raise ParameterError("method", method,
                                 "must be 'ifft' or 'harmonics' (or use RandomProfile."
                                 "shaping_filter for the filter method)")
        band = _check_band(band)
        if band is not None and 1.0 / (2 * dx) < band[1]:
            if 1.0 / (2 * dx) <= band[0]:
                raise ParameterError("dx", dx, f"its Nyquist wavenumber 1/(2 dx) = "
                                     f"{0.5 / dx:g} cycles/m must exceed the band's lower end "
                                     f"{band[0]:g} cycles/m (the profile would be flat)")
            band = (band[0], 1.0 / (2 * dx))
        rng = np.random.default_rng(seed)
        same = isinstance(coherence, str) and coherence == "same"
        coh = None if same else _coherence_fn(coherence, tw)
        z_a, z_b = generate_track(psd, n_points, dx, rng, method=method, band=band,
                                  n_harmonics=n_harmonics, coherence_fn=coh)
        if z_b is None:
            z_b = z_a.copy()
        meta = {"type": "random", "method": method, "seed": int(seed), "psd": psd.describe(),
                "coherence": coherence if isinstance(coherence, (str, float, int)) else "custom",
                "band": band}
        super().__init__(x_start, dx, z_a, z_b, 0.5 * tw, -0.5 * tw, meta)
        self.psd = psd

    @classmethod
    def iso8608(cls, road_class: str, *, bound: str = "mean", **kw) -> RandomProfile:
        """A profile of an ISO 8608 class (A to H), w = 2, band 0.01 to 10 cycles/m."""
        return cls(RoadPSD.iso8608(road_class, bound=bound), **kw)

    @classmethod
    def from_psd(cls, psd, **kw) -> RandomProfile:
        """A profile of any one-sided PSD callable ``Gd(n)`` [m^3]."""
        if not isinstance(psd, RoadPSD):
            if not callable(psd):
                raise ParameterError("psd", type(psd).__name__, "must be callable Gd(n)")
            psd = RoadPSD(psd, name="custom")
        return cls(psd, **kw)

    @classmethod
    def measured(cls, surface: str, quality: str, **kw) -> RandomProfile:
        """A profile of one of the slides' measured surfaces (``S(n0)``, w)."""
        return cls(measured_surface(surface, quality), **kw)

    @classmethod
    def shaping_filter(cls, road: str | None = None, *, alpha: float | None = None,
                       variance: float | None = None, road_class: str | None = None,
                       breakaway: float = 0.01, length: float = 500.0, dx: float = 0.05,
                       seed: int = 0, track_width: float = 1.5, coherence="same",
                       x_start: float = 0.0) -> GriddedProfile:
        """White noise through the first-order shaping filter (exact recursion in x).

        Give a named road of the slides' table (``road="good asphalt"``), or ``alpha`` [rad/m]
        and ``variance`` [m^2], or an ISO 8608 ``road_class`` with a ``breakaway`` wavenumber
        n_b [cycles/m] (``alpha = 2 pi n_b``, ``sigma^2 = pi Gd(n0) n0^2 / (2 n_b)``). Left and
        right tracks: "same", "independent" or a constant coherence in [0, 1].
        """
        if road is not None:
            psd = shaping_filter_road(road)
            alpha, variance = psd.params["alpha"], psd.params["sigma2"]
        elif road_class is not None:
            nb = check_positive("breakaway", breakaway)
            gd0 = iso8608_gd0(road_class)
            alpha = 2 * math.pi * nb
            variance = math.pi * gd0 * ISO8608_N0**2 / (2 * nb)
            psd = RoadPSD(lambda n: gd0 * ISO8608_N0**2 / (np.asarray(n) ** 2 + nb**2),
                          name=f"ISO 8608 class {road_class} with breakaway {nb:g} cycles/m",
                          params={"model": "iso8608_filter", "class": road_class,
                                  "breakaway": nb, "alpha": alpha, "sigma2": variance},
                          variance=variance, band=None)
        else:
            if alpha is None or variance is None:
                raise ParameterError("alpha, variance", (alpha, variance),
                                     "give road=, road_class= or both alpha and variance")
            psd = RoadPSD.shaping_filter(alpha, variance)
        n_points = _grid_points(length, dx)
        tw = check_positive("track_width", track_width)
        rng = np.random.default_rng(_check_seed(seed))
        if isinstance(coherence, str):
            if coherence not in ("same", "independent"):
                raise ParameterError("coherence", coherence,
                                     "must be 'same', 'independent' or a float in [0, 1]")
            coh = None if coherence == "same" else 0.0
        else:
            coh = float(coherence)
            if not 0.0 <= coh <= 1.0:
                raise ParameterError("coherence", coherence, "must lie in [0, 1]")
        za, zb = _ou_track(n_points, dx, alpha, variance, rng, coh)
        if zb is None:
            zb = za.copy()
        meta = {"type": "random", "method": "shaping_filter", "seed": int(seed),
                "psd": psd.describe(), "coherence": coherence}
        prof = GriddedProfile(x_start, dx, za, zb, 0.5 * tw, -0.5 * tw, meta)
        prof.psd = psd
        return prof


def welch_psd(z, dx: float, nperseg: int = 4096):
    """One-sided spatial PSD estimate of a sampled profile: ``(n [cycles/m], Gd [m^3])``.

    Welch's method (Hann window, 50 % overlap, mean removed), scipy.signal.welch with
    ``fs = 1/dx``.
    """
    from scipy.signal import welch

    try:
        z = np.asarray(z, dtype=float)
    except (TypeError, ValueError):
        raise ParameterError("z", type(z).__name__, "must be an array of heights [m]") from None
    if z.ndim != 1 or z.size < 2 or not np.all(np.isfinite(z)):
        raise ParameterError("z", f"shape {z.shape}",
                             "must be a finite 1-D profile of >= 2 heights [m]")
    step = check_positive("dx", dx)
    if isinstance(nperseg, bool) or not isinstance(nperseg, (int, np.integer)) or nperseg < 2:
        raise ParameterError("nperseg", nperseg, "must be an integer >= 2")
    nper = int(min(nperseg, z.size))
    n, g = welch(z, fs=1.0 / step, nperseg=nper, detrend="constant")
    return n, g

