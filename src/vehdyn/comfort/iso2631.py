"""Evaluation of ride comfort: ISO 2631 boundaries, frequency weightings and assessments.

- The reduced-comfort boundaries of ISO 2631:1985 as the ME 513 slides give them (CH 7 Part 2b,
  "Evaluation of Ride Comfort"): limiting rms accelerations in 1/3-octave bands from 1 to
  80 Hz for exposures of 1 min to 8 h, vertical and lateral, and the same boundaries as PSD
  limits ``a_rms^2 / (band width)`` with the 1/3-octave band width ``(2^(1/6) - 2^(-1/6)) f``.
- The frequency weightings of ISO 2631-1:1997 Annex A (parameters as in ISO 8041): band
  limiting high and low pass (2nd-order Butterworth), acceleration-velocity transition and
  upward step, as rational transfer functions of ``s = i 2 pi f``:

  ``Hh = s^2/(s^2 + w1 s/Q1 + w1^2)``, ``Hl = w2^2/(s^2 + w2 s/Q2 + w2^2)``,
  ``Ht = (1 + s/w3)/(1 + s/(Q4 w4) + s^2/w4^2)``,
  ``Hs = (s^2 + w5 s/Q5 + w5^2)/(s^2 + w6 s/Q6 + w6^2)``, ``W = K Hh Hl Ht Hs``.

- The weighted rms acceleration from a PSD (``a_w^2 = int |W|^2 S df``) or from a time history
  (the weighting applied as a digital filter, scipy.signal), the ISO 2631-1 Annex C comfort
  reactions, and a verdict: the longest exposure whose reduced-comfort boundary the ride meets
  in every 1/3-octave band.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..errors import ParameterError, check_positive

__all__ = [
    "EXPOSURES",
    "EXPOSURE_SECONDS",
    "REDUCED_COMFORT_VERTICAL",
    "REDUCED_COMFORT_LATERAL",
    "WEIGHTINGS",
    "THIRD_OCTAVE_BAND_FACTOR",
    "third_octave_centres",
    "third_octave_limits",
    "reduced_comfort_boundary",
    "reduced_comfort_psd_boundary",
    "weighting_polynomials",
    "weighting_response",
    "weighting_magnitude",
    "weighted_rms_from_psd",
    "weighted_signal",
    "weighted_rms_time",
    "band_rms_from_psd",
    "band_rms_time",
    "comfort_reaction",
    "vibration_total_value",
    "ComfortAssessment",
    "assess_psd",
    "assess_time_history",
]

#: Exposure durations of the slides' reduced-comfort tables.
EXPOSURES = ("1 min", "16 min", "25 min", "1 h", "2.5 h", "4 h", "8 h")
EXPOSURE_SECONDS = dict(zip(EXPOSURES, (60.0, 960.0, 1500.0, 3600.0, 9000.0, 14400.0, 28800.0),
                            strict=True))

#: Slides, "ISO-boundaries for Vertical Vibrations": rms acceleration [m/s^2] at 1, 4, 8 and
#: 80 Hz for each exposure (log-log straight lines in between: f^-1/2 from 1 to 4 Hz, flat from
#: 4 to 8 Hz, proportional to f from 8 to 80 Hz).
REDUCED_COMFORT_VERTICAL = {
    "freq": (1.0, 4.0, 8.0, 80.0),
    "1 min": (1.778, 0.889, 0.889, 8.89),
    "16 min": (1.349, 0.673, 0.673, 6.73),
    "25 min": (1.127, 0.571, 0.571, 5.71),
    "1 h": (0.749, 0.375, 0.375, 3.75),
    "2.5 h": (0.444, 0.225, 0.225, 2.25),
    "4 h": (0.337, 0.168, 0.168, 1.68),
    "8 h": (0.200, 0.100, 0.100, 1.00),
}

#: Slides, "ISO-boundaries for Lateral Vibrations": rms acceleration [m/s^2] at 1, 2 and 80 Hz
#: (flat from 1 to 2 Hz, proportional to f from 2 to 80 Hz).
REDUCED_COMFORT_LATERAL = {
    "freq": (1.0, 2.0, 80.0),
    "1 min": (0.635, 0.635, 25.4),
    "16 min": (0.476, 0.476, 19.1),
    "25 min": (0.397, 0.397, 15.9),
    "1 h": (0.270, 0.270, 10.6),
    "2.5 h": (0.159, 0.159, 6.4),
    "4 h": (0.113, 0.113, 4.4),
    "8 h": (0.071, 0.071, 2.9),
}

_INF = math.inf
#: ISO 2631-1:1997 Table A.2 / ISO 8041 parameters: f1, Q1, f2, Q2, f3, f4, Q4, f5, Q5, f6, Q6,
#: gain K (frequencies in Hz; inf means the stage is absent).
WEIGHTINGS = {
    "Wk": (0.4, 1 / math.sqrt(2), 100.0, 1 / math.sqrt(2), 12.5, 12.5, 0.63, 2.37, 0.91, 3.35,
           0.91, 1.0),
    "Wd": (0.4, 1 / math.sqrt(2), 100.0, 1 / math.sqrt(2), 2.0, 2.0, 0.63, _INF, 1.0, _INF, 1.0,
           1.0),
    "Wc": (0.4, 1 / math.sqrt(2), 100.0, 1 / math.sqrt(2), 8.0, 8.0, 0.63, _INF, 1.0, _INF, 1.0,
           1.0),
    "We": (0.4, 1 / math.sqrt(2), 100.0, 1 / math.sqrt(2), 1.0, 1.0, 0.63, _INF, 1.0, _INF, 1.0,
           1.0),
    "Wj": (0.4, 1 / math.sqrt(2), 100.0, 1 / math.sqrt(2), _INF, _INF, 1.0, 3.75, 0.91, 5.32,
           0.91, 1.0),
    "Wf": (0.08, 1 / math.sqrt(2), 0.63, 1 / math.sqrt(2), _INF, 0.25, 0.86, 0.0625, 0.80, 0.10,
           0.80, 1.0),
}

#: Width of a 1/3-octave band relative to its centre: ``2^(1/6) - 2^(-1/6)`` (0.2316).
THIRD_OCTAVE_BAND_FACTOR = 2 ** (1 / 6) - 2 ** (-1 / 6)


#: Highest frequency [Hz] (and sampling rate) the weightings accept: ISO 2631-1 covers 0.1 to
#: 400 Hz; far above, the weighting polynomials overflow (|s|^n) and the filters degenerate.
MAX_FREQUENCY = 1e6


def _frequencies(f, field: str = "f", *, positive: bool = False) -> np.ndarray:
    """``f`` as a float array of finite frequencies >= 0 (> 0 with ``positive``) [Hz], or
    ParameterError showing the first bad value."""
    try:
        arr = np.asarray(f, dtype=float)
    except (TypeError, ValueError):
        raise ParameterError(field, f, "must be frequencies [Hz]") from None
    bad = ~np.isfinite(arr) | ((arr <= 0) if positive else (arr < 0)) | (arr > MAX_FREQUENCY)
    if np.any(bad):
        raise ParameterError(field, float(arr[bad].ravel()[0]),
                             f"frequencies must be finite, {'> 0' if positive else '>= 0'} and "
                             f"<= {MAX_FREQUENCY:g} Hz")
    return arr


def _psd_grid(f, psd):
    """A one-sided PSD on a frequency grid: 1-D, matching, >= 2 points, f finite, >= 0 and
    strictly increasing, the PSD finite and >= 0 (round-off below zero is cleared)."""
    f = _frequencies(f)
    try:
        s = np.asarray(psd, dtype=float)
    except (TypeError, ValueError):
        raise ParameterError("psd", type(psd).__name__, "must be an array of numbers") from None
    if f.ndim != 1 or s.shape != f.shape or f.size < 2:
        raise ParameterError("psd", f"shape {s.shape}", f"must be a 1-D array matching f (shape "
                             f"{f.shape}), >= 2 points")
    if np.any(np.diff(f) <= 0):
        raise ParameterError("f", "not increasing", "must be strictly increasing")
    if not np.all(np.isfinite(s)):
        raise ParameterError("psd", float(s[~np.isfinite(s)][0]), "a PSD must be finite")
    if np.any(s < -1e-12 * float(np.max(np.abs(s)))):
        raise ParameterError("psd", float(np.min(s)), "a PSD must be >= 0")
    return f, np.maximum(s, 0.0)


def _signal(a, fs, field: str = "a"):
    """A finite 1-D time history of >= 8 samples and its sampling rate fs > 0 [Hz]."""
    fs = check_positive("fs", fs)
    if fs > MAX_FREQUENCY:
        raise ParameterError("fs", fs, f"must be <= {MAX_FREQUENCY:g} Hz")
    try:
        x = np.asarray(a, dtype=float)
    except (TypeError, ValueError):
        raise ParameterError(field, type(a).__name__, "must be an array of numbers") from None
    if x.ndim != 1 or x.size < 8 or not np.all(np.isfinite(x)):
        raise ParameterError(field, f"shape {x.shape}",
                             "must be a finite 1-D time history (>= 8 samples)")
    return x, fs


def third_octave_centres(f_lo: float = 1.0, f_hi: float = 80.0) -> np.ndarray:
    """Exact 1/3-octave centre frequencies ``10^(k/10)`` [Hz] from f_lo to f_hi (base-10
    series; nominal 1, 1.25, 1.6, 2, 2.5, 3.15, 4, 5, 6.3, 8, 10 ...)."""
    k0 = math.ceil(10 * math.log10(check_positive("f_lo", f_lo)) - 1e-9)
    k1 = math.floor(10 * math.log10(check_positive("f_hi", f_hi)) + 1e-9)
    if k1 < k0:
        raise ParameterError("f_hi", f_hi, f"must be >= f_lo ({f_lo:g} Hz) with a 1/3-octave "
                             "centre between them")
    return 10.0 ** (np.arange(k0, k1 + 1) / 10.0)


def third_octave_limits(fc):
    """Lower and upper band edges ``fc 2^-1/6``, ``fc 2^1/6`` [Hz] (slides)."""
    fc = _frequencies(fc, "fc", positive=True)
    return fc * 2 ** (-1 / 6), fc * 2 ** (1 / 6)


def _direction_table(direction: str):
    if direction == "vertical":
        return REDUCED_COMFORT_VERTICAL
    if direction == "lateral":
        return REDUCED_COMFORT_LATERAL
    raise ParameterError("direction", direction, "must be 'vertical' or 'lateral'")


def _exposure_seconds(exposure) -> float:
    if isinstance(exposure, str):
        key = exposure.strip().replace("hrs", "h").replace("hr", "h").replace("mins", "min")
        if key in EXPOSURE_SECONDS:
            return EXPOSURE_SECONDS[key]
        from ..units import to_si

        return to_si(exposure, "s", field="exposure")
    return check_positive("exposure", exposure)


def reduced_comfort_boundary(f, exposure="1 h", direction: str = "vertical"):
    """Reduced-comfort boundary: limiting rms acceleration [m/s^2] in the 1/3-octave band
    centred at ``f`` [Hz], 1 <= f <= 80 Hz (slides' ISO 2631 tables).

    ``exposure`` is one of :data:`EXPOSURES` or a duration (seconds or a string with a unit,
    between 1 min and 8 h); between the tabulated exposures the boundary is interpolated
    linearly in log(time)-log(acceleration).
    """
    table = _direction_table(direction)
    f = _frequencies(f)
    outside = (f < 1.0 - 1e-9) | (f > 80.0 + 1e-9)
    if np.any(outside):
        raise ParameterError("f", float(f[outside].ravel()[0]),
                             "the ISO 2631 boundaries cover 1 to 80 Hz")
    t = _exposure_seconds(exposure)
    secs = np.array([EXPOSURE_SECONDS[e] for e in EXPOSURES])
    if t < secs[0] * (1 - 1e-9) or t > secs[-1] * (1 + 1e-9):
        raise ParameterError("exposure", exposure, "must lie between 1 min and 8 h")
    logf = np.log(np.asarray(table["freq"]))
    curves = np.array([np.interp(np.log(f), logf, np.log(table[e])) for e in EXPOSURES])
    lt = np.log(secs)
    lt_q = math.log(min(max(t, secs[0]), secs[-1]))
    flat = curves.reshape(len(EXPOSURES), -1)
    res = np.array([np.interp(lt_q, lt, flat[:, j]) for j in range(flat.shape[1])])
    out = np.exp(res).reshape(f.shape)
    return out if f.ndim else float(out)


def reduced_comfort_psd_boundary(f, exposure="1 h", direction: str = "vertical"):
    """The reduced-comfort boundary as an acceleration PSD limit [(m/s^2)^2/Hz]:
    ``a_rms(f)^2 / ((2^(1/6) - 2^(-1/6)) f)`` (slides, "ISO-boundaries ... PSD": 2.42 at 1 Hz,
    0.152 at 4 Hz for 1 h vertical; 8 h values are 0.071 times the 1 h values)."""
    f = np.asarray(f, dtype=float)
    a = np.asarray(reduced_comfort_boundary(f, exposure, direction))
    out = a**2 / (THIRD_OCTAVE_BAND_FACTOR * f)
    return out if f.ndim else float(out)


def _weighting_params(name: str):
    if not isinstance(name, str) or name not in WEIGHTINGS:
        raise ParameterError("weighting", name, f"must be one of {tuple(WEIGHTINGS)}")
    return WEIGHTINGS[name]


def weighting_polynomials(name: str = "Wk"):
    """Numerator and denominator of the weighting ``W(s)`` (s in rad/s), descending powers."""
    f1, q1, f2, q2, f3, f4, q4, f5, q5, f6, q6, k = _weighting_params(name)
    w1, w2, w3, w4, w5, w6 = (2 * math.pi * x for x in (f1, f2, f3, f4, f5, f6))
    num = np.array([1.0, 0.0, 0.0]) * k
    den = np.array([1.0, w1 / q1, w1 * w1])
    num = np.polymul(num, [w2 * w2])
    den = np.polymul(den, [1.0, w2 / q2, w2 * w2])
    if math.isfinite(w4):
        num = np.polymul(num, [1.0 / w3, 1.0] if math.isfinite(w3) else [1.0])
        den = np.polymul(den, [1.0 / (w4 * w4), 1.0 / (q4 * w4), 1.0])
    if math.isfinite(w5):
        num = np.polymul(num, [1.0, w5 / q5, w5 * w5])
        den = np.polymul(den, [1.0, w6 / q6, w6 * w6])
    return num, den


def weighting_response(f, name: str = "Wk"):
    """Complex frequency response ``W(i 2 pi f)`` of an ISO 2631-1 weighting (f [Hz] >= 0)."""
    f = _frequencies(f)
    num, den = weighting_polynomials(name)
    s = 2j * math.pi * f
    return np.polyval(num, s) / np.polyval(den, s)


def weighting_magnitude(f, name: str = "Wk"):
    """``|W(f)|`` (ISO 2631-1 Table 3 lists it x 1000 at the 1/3-octave centres)."""
    return np.abs(weighting_response(f, name))


def weighted_rms_from_psd(f, psd, weighting: str = "Wk") -> float:
    """Frequency-weighted rms acceleration ``sqrt(int |W(f)|^2 S(f) df)`` [m/s^2] from a
    one-sided acceleration PSD [(m/s^2)^2/Hz] on the grid ``f`` [Hz]."""
    f, s = _psd_grid(f, psd)
    return float(math.sqrt(np.trapezoid(weighting_magnitude(f, weighting) ** 2 * s, f)))


def _digital_weighting(name: str, fs: float):
    from scipy.signal import bilinear_zpk, tf2zpk, zpk2sos

    num, den = weighting_polynomials(name)
    z, p, k = tf2zpk(num, den)
    zd, pd, kd = bilinear_zpk(z, p, k, fs)
    return zpk2sos(zd, pd, kd)


def weighted_signal(a, fs: float, weighting: str = "Wk"):
    """The acceleration time history ``a`` sampled at ``fs`` [Hz] through the weighting
    (bilinear transform of the analogue filter, scipy.signal.sosfilt). ``fs`` should exceed
    about 5 times the low-pass corner (100 Hz for Wk/Wd) for a faithful high-frequency end."""
    from scipy.signal import sosfilt

    a, fs = _signal(a, fs)
    f2 = _weighting_params(weighting)[2]
    if fs <= 2 * f2:
        raise ParameterError("fs", fs, f"must exceed twice the weighting's low-pass corner "
                             f"({2 * f2:g} Hz)")
    return sosfilt(_digital_weighting(weighting, fs), a)


def weighted_rms_time(a, fs: float, weighting: str = "Wk", *, settle: float = 0.0) -> float:
    """Weighted rms [m/s^2] of a time history; ``settle`` [s] of the filter start is skipped."""
    aw = weighted_signal(a, fs, weighting)
    n0 = int(round(check_positive("settle", settle, allow_zero=True) * fs))
    if n0 >= aw.size - 1:
        raise ParameterError("settle", settle, "must be shorter than the record")
    return float(np.sqrt(np.mean(aw[n0:] ** 2)))


def band_rms_from_psd(f, psd, centres=None):
    """rms acceleration [m/s^2] in each 1/3-octave band: the PSD integrated between the band
    edges (trapezoid on the grid, interpolated at the edges). The PSD is taken as zero outside
    the grid ``[f[0], f[-1]]``: a band the grid does not reach has zero rms."""
    f, s = _psd_grid(f, psd)
    fc = third_octave_centres() if centres is None else np.atleast_1d(
        _frequencies(centres, "centres", positive=True))
    lo, hi = third_octave_limits(fc)
    out = np.empty(fc.size)
    for i in range(fc.size):
        a, b = max(lo[i], f[0]), min(hi[i], f[-1])  # the part of the band the grid covers
        if b <= a:
            out[i] = 0.0
            continue
        grid = np.concatenate([[a], f[(f > a) & (f < b)], [b]])
        out[i] = math.sqrt(max(np.trapezoid(np.interp(grid, f, s), grid), 0.0))
    return out


def band_rms_time(a, fs: float, centres=None, *, nperseg: int | None = None):
    """1/3-octave band rms of a time history, from its Welch PSD (scipy.signal.welch).

    The Welch resolution ``fs / nperseg`` must not exceed the width of the lowest band
    (``0.2316 fc``): by default the segment is a quarter of the record (a power of two, at least
    256 samples and at least that resolution); a record too short to resolve the lowest band,
    or a smaller ``nperseg``, is a ParameterError.
    """
    from scipy.signal import welch

    a, fs = _signal(a, fs)
    fc = third_octave_centres() if centres is None else np.atleast_1d(
        _frequencies(centres, "centres", positive=True))
    n_needed = math.ceil(fs / (THIRD_OCTAVE_BAND_FACTOR * float(np.min(fc))))
    if a.size < n_needed:
        raise ParameterError("a", f"{a.size} samples ({a.size / fs:.3g} s)", f"must last at "
                             f"least {n_needed / fs:.3g} s to resolve the {np.min(fc):.3g} Hz "
                             "1/3-octave band")
    if nperseg is None:
        n = max(256, 2 ** int(math.log2(max(a.size // 4, 256))), n_needed)
    else:
        if isinstance(nperseg, bool) or not isinstance(nperseg, (int, np.integer)) or \
                nperseg < n_needed:
            raise ParameterError("nperseg", nperseg, f"must be an integer >= {n_needed} (a "
                                 f"resolution fs/nperseg no coarser than the lowest band)")
        n = int(nperseg)
    n = int(min(n, a.size))
    fw, s = welch(a, fs=fs, nperseg=n, detrend="constant")
    return band_rms_from_psd(fw, s, fc)


#: ISO 2631-1:1997 Annex C, likely reactions to weighted rms acceleration in public transport.
_REACTIONS = ((0.315, "not uncomfortable"), (0.63, "a little uncomfortable"),
              (1.0, "fairly uncomfortable"), (1.6, "uncomfortable"),
              (2.5, "very uncomfortable"), (math.inf, "extremely uncomfortable"))


def comfort_reaction(a_w: float) -> str:
    """Likely comfort reaction to a weighted rms acceleration [m/s^2] (ISO 2631-1 Annex C; the
    standard's ranges overlap, this returns the band whose upper limit a_w is below)."""
    a = check_positive("a_w", a_w, allow_zero=True)
    for lim, txt in _REACTIONS:
        if a < lim:
            return txt
    return _REACTIONS[-1][1]


def vibration_total_value(awx: float, awy: float, awz: float, k=(1.4, 1.4, 1.0)) -> float:
    """``a_v = sqrt((kx awx)^2 + (ky awy)^2 + (kz awz)^2)`` [m/s^2] from the weighted rms
    accelerations [m/s^2] of the three axes (ISO 2631-1 8.2.3; multiplying factors k for a
    seated person, health: 1.4, 1.4, 1)."""
    awx, awy, awz = (check_positive(n, v, allow_zero=True)
                     for n, v in (("awx", awx), ("awy", awy), ("awz", awz)))
    try:
        k = tuple(check_positive("k", v, allow_zero=True) for v in k)
    except TypeError:
        raise ParameterError("k", k, "must be three factors (kx, ky, kz)") from None
    if len(k) != 3:
        raise ParameterError("k", k, "must be three factors (kx, ky, kz)")
    return math.sqrt((k[0] * awx) ** 2 + (k[1] * awy) ** 2 + (k[2] * awz) ** 2)


@dataclass(frozen=True)
class ComfortAssessment:
    """Result of an ISO 2631 assessment of one acceleration record or spectrum."""

    direction: str
    rms: float
    weighted_rms: float
    weighting: str
    band_centres: np.ndarray
    band_rms: np.ndarray
    exposures_met: dict
    longest_exposure: str | None
    reaction: str

    def verdict(self) -> str:
        """One line: the longest exposure within the reduced-comfort boundary."""
        if self.longest_exposure is None:
            return ("exceeds the 1 min reduced-comfort boundary (ride quality inadequate for "
                    "any exposure)")
        return f"within the reduced-comfort boundary for {self.longest_exposure} exposure"

    def to_dict(self) -> dict:
        """The assessment as a JSON-ready dict (SI: m/s^2, Hz)."""
        return {"direction": self.direction, "rms": self.rms, "weighted_rms": self.weighted_rms,
                "weighting": self.weighting, "band_centres_hz": self.band_centres.tolist(),
                "band_rms": self.band_rms.tolist(), "exposures_met": dict(self.exposures_met),
                "longest_exposure": self.longest_exposure, "reaction": self.reaction,
                "verdict": self.verdict()}


def _assess(direction, band_c, band_r, rms, aw, weighting):
    met = {}
    for e in EXPOSURES:
        lim = reduced_comfort_boundary(band_c, e, direction)
        met[e] = bool(np.all(band_r <= lim))
    longest = None
    for e in EXPOSURES:
        if met[e]:
            longest = e
    return ComfortAssessment(direction, float(rms), float(aw), weighting, band_c, band_r, met,
                             longest, comfort_reaction(aw))


def assess_psd(f, psd, direction: str = "vertical", weighting: str | None = None):
    """ISO 2631 assessment of an acceleration spectrum (slides CH 7 Part 2b, "Evaluation of
    Ride Comfort"; ISO 2631-1:1997 Annex A and C).

    Parameters
    ----------
    f : array_like
        Strictly increasing frequencies [Hz], >= 0, covering every 1/3-octave band of the
        verdict: from at most 0.891 Hz (the 1 Hz band's lower edge) to at least 89.1 Hz
        (the 79.4 Hz band's upper edge).
    psd : array_like
        One-sided acceleration PSD [(m/s^2)^2/Hz] on ``f``, finite and >= 0.
    direction : {"vertical", "lateral"}
        Which reduced-comfort table (and default weighting) applies.
    weighting : str, optional
        One of :data:`WEIGHTINGS` (default Wk vertical, Wd lateral).

    Returns
    -------
    ComfortAssessment
        rms and weighted rms [m/s^2], 1/3-octave band rms (1 to 80 Hz) [m/s^2], the exposures
        whose reduced-comfort boundary every band meets, the longest of them, and the Annex C
        reaction to the weighted rms.
    """
    _direction_table(direction)
    w = weighting or ("Wk" if direction == "vertical" else "Wd")
    _weighting_params(w)
    f, s = _psd_grid(f, psd)
    fc = third_octave_centres(1.0, 80.0)
    lo, hi = third_octave_limits(fc[[0, -1]])
    if f[0] > lo[0] * (1 + 1e-9) or f[-1] < hi[1] * (1 - 1e-9):
        raise ParameterError("f", (float(f[0]), float(f[-1])), f"must cover the 1/3-octave "
                             f"bands of 1 to 80 Hz, from <= {lo[0]:.4g} Hz to >= {hi[1]:.4g} Hz "
                             "(a band outside the grid would count as vibration-free)")
    br = band_rms_from_psd(f, s, fc)
    rms = math.sqrt(max(np.trapezoid(s, f), 0.0))
    return _assess(direction, fc, br, rms, weighted_rms_from_psd(f, s, w), w)


def assess_time_history(a, fs: float, direction: str = "vertical", weighting: str | None = None,
                        *, settle: float = 0.0):
    """ISO 2631 assessment of an acceleration time history (as :func:`assess_psd`): band rms
    from its Welch PSD, weighted rms by filtering the signal (scipy.signal).

    Parameters
    ----------
    a : array_like
        Acceleration [m/s^2], finite, 1-D, long enough to resolve the 1 Hz band (4.3 s).
    fs : float
        Sampling rate [Hz], above twice the weighting's low-pass corner (200 Hz for Wk).
    direction, weighting
        As :func:`assess_psd`.
    settle : float
        Start of the record skipped [s] (filter and model transients), shorter than it.

    Returns
    -------
    ComfortAssessment
    """
    _direction_table(direction)
    w = weighting or ("Wk" if direction == "vertical" else "Wd")
    a, fs = _signal(a, fs)
    aw = weighted_rms_time(a, fs, w, settle=settle)  # checks fs and settle against the record
    n0 = int(round(settle * fs))
    seg = a[n0:]
    fc = third_octave_centres(1.0, 80.0)
    br = band_rms_time(seg, fs, fc)
    return _assess(direction, fc, br, float(np.sqrt(np.mean((seg - seg.mean()) ** 2))), aw, w)
