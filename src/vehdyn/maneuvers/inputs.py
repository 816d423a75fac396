"""Open-loop steering inputs: vectorised functions of time (the TimeInput protocol).

Every input is called with an array of times [s] and returns the road-wheel (or steering-wheel)
angle [rad] at those times; ``describe()`` gives its parameters for a result's metadata.
Sources: ME 513 slides (Useful Matlab codes "full sine with delay"; CH IV Example 1 tanh ramp),
ISO 7401 (step and sinusoidal/swept inputs), FMVSS 126 / ISO 19365 (sine with dwell),
ISO TR 8726 (pseudo-random steering).
"""

from __future__ import annotations

import numpy as np

from .._validate import finite_array
from ..errors import ParameterError, check_finite, check_positive

__all__ = [
    "Step",
    "RampStep",
    "TanhRamp",
    "Sine",
    "SweptSine",
    "SineWithDwell",
    "PseudoRandom",
    "step",
    "ramp_step",
    "tanh_ramp",
    "sine",
    "lane_change",
    "swept_sine",
    "sine_with_dwell",
    "pseudo_random",
]


def _t(t):
    return finite_array("t", t, "s")


#: Bounds of the inputs' parameters (far beyond any manoeuvre; outside them the phase
#: 2 pi f t or rate t overflows to inf and the input to NaN): times [s], frequencies [Hz],
#: rates [1/s], shifts [-] and amplitudes (rad or N m).
LIMITS = {"time": (0.0, 1e6), "frequency": (1e-6, 1e4), "rate": (1e-6, 1e6),
          "shift": (-1e6, 1e6), "amplitude": (-1e9, 1e9), "cycles": (1e-6, 1e6)}


def _bounded(field, value, kind, allow_zero=False):
    lo, hi = LIMITS[kind]
    v = check_finite(field, value) if kind in ("shift", "amplitude") else check_positive(
        field, value, allow_zero=allow_zero)
    if not (lo <= v or (allow_zero and v == 0.0)) or v > hi:
        raise ParameterError(field, value, f"must lie in [{lo:g}, {hi:g}] ({kind})")
    return v


def _angle(field, value):
    if isinstance(value, str):
        from ..units import to_si

        value = to_si(value, "rad", field=field)
    return _bounded(field, value, "amplitude")


class Step:
    """Step ``u = amplitude`` for ``t >= t0``, 0 before (ME 513 EXAMPLE - ODE & lsim)."""

    def __init__(self, amplitude: float, t0: float = 0.0) -> None:
        self.amplitude = _angle("step.amplitude", amplitude)
        self.t0 = _bounded("step.t0", t0, "time", allow_zero=True)

    def __call__(self, t):
        return np.where(_t(t) >= self.t0, self.amplitude, 0.0)

    def describe(self) -> dict:
        """The parameters as a dict (for a result's metadata)."""
        return {"type": "step", "amplitude": self.amplitude, "t0": self.t0}


class RampStep:
    """Step with a linear rise over ``rise_time`` starting at ``t0`` (ISO 7401 step input).

    ISO 7401 asks for the steering input to rise from 10 % to 90 % of its final value in at most
    0.15 s; the linear ramp of duration ``rise_time`` does that in 0.8 ``rise_time``.
    """

    def __init__(self, amplitude: float, t0: float = 0.0, rise_time: float = 0.15) -> None:
        self.amplitude = _angle("ramp_step.amplitude", amplitude)
        self.t0 = _bounded("ramp_step.t0", t0, "time", allow_zero=True)
        self.rise_time = _bounded("ramp_step.rise_time", rise_time, "time")

    def __call__(self, t):
        s = np.clip((_t(t) - self.t0) / self.rise_time, 0.0, 1.0)
        return self.amplitude * s

    def describe(self) -> dict:
        """The parameters as a dict (for a result's metadata)."""
        return {"type": "ramp_step", "amplitude": self.amplitude, "t0": self.t0,
                "rise_time": self.rise_time}


class TanhRamp:
    """Smooth ramped step ``u = amplitude (1 + tanh(rate t - shift))`` (final value 2 amplitude).

    ME 513 CH IV Four Wheel Steering, Example 1: ``delta = 0.501 deg (1 + tanh(25 t - 3))``
    (``amplitude = 0.501 deg``, ``rate = 25 1/s``, ``shift = 3``).
    """

    def __init__(self, amplitude: float, rate: float = 25.0, shift: float = 3.0) -> None:
        self.amplitude = _angle("tanh_ramp.amplitude", amplitude)
        self.rate = _bounded("tanh_ramp.rate", rate, "rate")
        self.shift = _bounded("tanh_ramp.shift", shift, "shift")

    def __call__(self, t):
        return self.amplitude * (1.0 + np.tanh(self.rate * _t(t) - self.shift))

    def describe(self) -> dict:
        """The parameters as a dict (for a result's metadata)."""
        return {"type": "tanh_ramp", "amplitude": self.amplitude, "rate": self.rate,
                "shift": self.shift}


class Sine:
    """``cycles`` periods of ``amplitude sin(2 pi f (t - t0))`` from ``t0``, zero outside.

    One cycle is the ME 513 "full sine with delay for lane change maneuver" (Useful Matlab
    codes); ISO 7401 uses one period (single sine) or continuous sinusoids.
    """

    def __init__(self, amplitude: float, frequency: float, t0: float = 0.0,
                 cycles: float = 1.0) -> None:
        self.amplitude = _angle("sine.amplitude", amplitude)
        self.frequency = _bounded("sine.frequency", frequency, "frequency")
        self.t0 = _bounded("sine.t0", t0, "time", allow_zero=True)
        self.cycles = _bounded("sine.cycles", cycles, "cycles")

    @property
    def duration(self) -> float:
        """Length of the sinusoid [s]."""
        return self.cycles / self.frequency

    def __call__(self, t):
        tau = _t(t) - self.t0
        on = (tau >= 0.0) & (tau <= self.duration)
        return np.where(on, self.amplitude * np.sin(2 * np.pi * self.frequency * tau), 0.0)

    def describe(self) -> dict:
        """The parameters as a dict (for a result's metadata)."""
        return {"type": "sine", "amplitude": self.amplitude, "frequency": self.frequency,
                "t0": self.t0, "cycles": self.cycles}


class SweptSine:
    """Sinusoid of constant amplitude with a frequency swept from ``f0`` to ``f1`` [Hz].

    ISO 7401 (lateral transient response, continuous sinusoidal input) measures the frequency
    response; a sweep over ``duration`` covers it in one run. ``law="linear"`` gives
    ``phase = 2 pi (f0 tau + (f1 - f0) tau^2 / (2 T))``; ``law="log"`` an exponential sweep.
    """

    def __init__(self, amplitude: float, f0: float = 0.1, f1: float = 3.0,
                 duration: float = 20.0, t0: float = 0.0, law: str = "linear") -> None:
        self.amplitude = _angle("swept_sine.amplitude", amplitude)
        self.f0 = _bounded("swept_sine.f0", f0, "frequency")
        self.f1 = _bounded("swept_sine.f1", f1, "frequency")
        self.duration = _bounded("swept_sine.duration", duration, "time")
        self.t0 = _bounded("swept_sine.t0", t0, "time", allow_zero=True)
        if law not in ("linear", "log"):
            raise ParameterError("swept_sine.law", law, "must be 'linear' or 'log'")
        if law == "log" and self.f1 == self.f0:
            raise ParameterError("swept_sine.f1", f1, "must differ from f0 for a log sweep")
        self.law = law

    def frequency(self, t):
        """Instantaneous frequency [Hz] at times t."""
        tau = np.clip(_t(t) - self.t0, 0.0, self.duration)
        if self.law == "linear":
            return self.f0 + (self.f1 - self.f0) * tau / self.duration
        return self.f0 * (self.f1 / self.f0) ** (tau / self.duration)

    def __call__(self, t):
        tau = _t(t) - self.t0
        T = self.duration
        if self.law == "linear":
            ph = 2 * np.pi * (self.f0 * tau + 0.5 * (self.f1 - self.f0) * tau**2 / T)
        else:
            k = np.log(self.f1 / self.f0) / T
            ph = 2 * np.pi * self.f0 * (np.exp(k * tau) - 1.0) / k
        on = (tau >= 0.0) & (tau <= T)
        return np.where(on, self.amplitude * np.sin(ph), 0.0)

    def describe(self) -> dict:
        """The parameters as a dict (for a result's metadata)."""
        return {"type": "swept_sine", "amplitude": self.amplitude, "f0": self.f0, "f1": self.f1,
                "duration": self.duration, "t0": self.t0, "law": self.law}


class SineWithDwell:
    """Sine with dwell (FMVSS 126 S7.9 / ISO 19365 electronic-stability-control test).

    A sinusoid of ``frequency`` (0.7 Hz) runs from ``t0`` to three quarters of its period
    (first peak +amplitude at T/4, second peak -amplitude at 3T/4), holds the second peak for
    ``dwell`` (0.5 s), then completes the last quarter period back to zero. Total length
    ``1/f + dwell`` (1.929 s). ``amplitude`` is signed: positive starts to the left.
    """

    def __init__(self, amplitude: float, frequency: float = 0.7, dwell: float = 0.5,
                 t0: float = 0.0) -> None:
        self.amplitude = _angle("sine_with_dwell.amplitude", amplitude)
        self.frequency = _bounded("sine_with_dwell.frequency", frequency, "frequency")
        self.dwell = _bounded("sine_with_dwell.dwell", dwell, "time", allow_zero=True)
        self.t0 = _bounded("sine_with_dwell.t0", t0, "time", allow_zero=True)

    @property
    def duration(self) -> float:
        """Length of the input [s]: one period plus the dwell."""
        return 1.0 / self.frequency + self.dwell

    def __call__(self, t):
        tau = _t(t) - self.t0
        T = 1.0 / self.frequency
        w = 2 * np.pi * self.frequency
        A = self.amplitude
        t_dw = 0.75 * T
        out = np.zeros_like(tau)
        first = (tau >= 0.0) & (tau < t_dw)
        out = np.where(first, A * np.sin(w * tau), out)
        hold = (tau >= t_dw) & (tau < t_dw + self.dwell)
        out = np.where(hold, -A, out)
        last = (tau >= t_dw + self.dwell) & (tau <= T + self.dwell)
        return np.where(last, A * np.sin(w * (tau - self.dwell)), out)

    def describe(self) -> dict:
        """The parameters as a dict (for a result's metadata)."""
        return {"type": "sine_with_dwell", "amplitude": self.amplitude,
                "frequency": self.frequency, "dwell": self.dwell, "t0": self.t0}


class PseudoRandom:
    """Seeded band-limited pseudo-random steering (ISO TR 8726, cited in ME 513 Plane Motions).

    A sum of ``n_tones`` sinusoids with equal amplitudes, frequencies spread evenly over
    ``(f_min, f_max]`` [Hz] and random phases from ``numpy.random.default_rng(seed)``; the rms
    value is ``rms`` [rad]. Starts at ``t0`` (zero before) with a 0.5 s cosine fade-in.
    Deterministic for a given seed and vectorised in t.
    """

    def __init__(self, rms: float, f_max: float = 2.0, f_min: float = 0.05, n_tones: int = 64,
                 seed: int = 0, t0: float = 0.0, fade_in: float = 0.5) -> None:
        self.rms = check_positive("pseudo_random.rms", _angle("pseudo_random.rms", rms))
        self.f_max = _bounded("pseudo_random.f_max", f_max, "frequency")
        self.f_min = _bounded("pseudo_random.f_min", f_min, "frequency", allow_zero=True)
        if self.f_min >= self.f_max:
            raise ParameterError("pseudo_random.f_min", f_min, f"must be < f_max ({f_max:g} Hz)")
        if not isinstance(n_tones, (int, np.integer)) or n_tones < 1 or n_tones > 10000:
            raise ParameterError("pseudo_random.n_tones", n_tones, "must be an int in [1, 10000]")
        if not isinstance(seed, (int, np.integer)):
            raise ParameterError("pseudo_random.seed", seed, "must be an int")
        self.n_tones = int(n_tones)
        self.seed = int(seed)
        self.t0 = _bounded("pseudo_random.t0", t0, "time", allow_zero=True)
        self.fade_in = _bounded("pseudo_random.fade_in", fade_in, "time", allow_zero=True)
        rng = np.random.default_rng(self.seed)
        self.frequencies = np.linspace(self.f_min, self.f_max, self.n_tones + 1)[1:]
        self.phases = rng.uniform(0.0, 2 * np.pi, self.n_tones)

    def __call__(self, t):
        tau = _t(t) - self.t0
        flat = tau.reshape(-1)
        amp = self.rms * np.sqrt(2.0 / self.n_tones)
        out = np.zeros_like(flat)
        for start in range(0, flat.size, 4096):  # bounded memory for long records
            chunk = flat[start : start + 4096]
            arg = 2 * np.pi * np.outer(chunk, self.frequencies) + self.phases
            out[start : start + 4096] = amp * np.sin(arg).sum(axis=1)
        if self.fade_in > 0:
            out *= 0.5 * (1 - np.cos(np.pi * np.clip(flat / self.fade_in, 0.0, 1.0)))
        out[flat < 0.0] = 0.0
        return out.reshape(tau.shape)

    def describe(self) -> dict:
        """The parameters as a dict (for a result's metadata)."""
        return {"type": "pseudo_random", "rms": self.rms, "f_min": self.f_min,
                "f_max": self.f_max, "n_tones": self.n_tones, "seed": self.seed, "t0": self.t0,
                "fade_in": self.fade_in}


# -- factory functions (the public, documented way to make inputs) -------------------------
def step(amplitude: float, t0: float = 0.0) -> Step:
    """Step of ``amplitude`` [rad] at ``t0`` [s]."""
    return Step(amplitude, t0)


def ramp_step(amplitude: float, t0: float = 0.0, rise_time: float = 0.15) -> RampStep:
    """Step reached by a linear ramp of ``rise_time`` [s] from ``t0`` (ISO 7401)."""
    return RampStep(amplitude, t0, rise_time)


def tanh_ramp(amplitude: float, rate: float = 25.0, shift: float = 3.0) -> TanhRamp:
    """``amplitude (1 + tanh(rate t - shift))`` (ME 513 CH IV Example 1: 0.501 deg, 25, 3)."""
    return TanhRamp(amplitude, rate, shift)


def sine(amplitude: float, frequency: float, t0: float = 0.0, cycles: float = 1.0) -> Sine:
    """``cycles`` periods of a sine of ``frequency`` [Hz] starting at ``t0``."""
    return Sine(amplitude, frequency, t0, cycles)


def lane_change(amplitude: float, duration: float, delay: float = 0.0) -> Sine:
    """Full-sine lane change: one period of length ``duration`` after ``delay`` [s].

    ME 513 Useful Matlab codes, "input: full sine with delay for lane change maneuver"
    (1.9 deg, 8 s, 1 s delay in the slides).
    """
    return Sine(amplitude, 1.0 / _bounded("lane_change.duration", duration, "time"), delay, 1.0)


def swept_sine(amplitude: float, f0: float = 0.1, f1: float = 3.0, duration: float = 20.0,
               t0: float = 0.0, law: str = "linear") -> SweptSine:
    """Swept sine from ``f0`` to ``f1`` [Hz] over ``duration`` [s] (ISO 7401)."""
    return SweptSine(amplitude, f0, f1, duration, t0, law)


def sine_with_dwell(amplitude: float, frequency: float = 0.7, dwell: float = 0.5,
                    t0: float = 0.0) -> SineWithDwell:
    """Sine with dwell, 0.7 Hz and 500 ms dwell by default (FMVSS 126 / ISO 19365)."""
    return SineWithDwell(amplitude, frequency, dwell, t0)


def pseudo_random(rms: float, f_max: float = 2.0, f_min: float = 0.05, n_tones: int = 64,
                  seed: int = 0, t0: float = 0.0, fade_in: float = 0.5) -> PseudoRandom:
    """Seeded band-limited pseudo-random steering of given rms [rad] (ISO TR 8726)."""
    return PseudoRandom(rms, f_max, f_min, n_tones, seed, t0, fade_in)
