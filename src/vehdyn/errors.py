"""Errors raised by vehdyn."""

from __future__ import annotations

from typing import Any

__all__ = ["ParameterError", "SimulationError", "PlausibilityWarning", "check_positive",
           "check_finite", "check_range"]


class ParameterError(ValueError):
    """A parameter or input that vehdyn cannot accept.

    The message names the field, the value given and what is allowed; ``field``, ``value`` and
    ``allowed`` are also attributes so that tools can read them. ``source`` is the file (and key
    or line) the value came from, when it came from a file.
    """

    def __init__(
        self,
        field: str,
        value: Any = None,
        allowed: str = "",
        *,
        source: str | None = None,
        message: str | None = None,
    ) -> None:
        self.field = field
        self.value = value
        self.allowed = allowed
        self.source = source
        if message is None:
            message = f"{field} = {value!r} is not allowed"
            if allowed:
                message += f": {allowed}"
        if source:
            message = f"{source}: {message}"
        super().__init__(message)


class PlausibilityWarning(UserWarning):
    """Data that parse and can be simulated but make little physical sense.

    Issued with :func:`warnings.warn` when a parameter set is accepted although a value is
    far outside what real vehicles have (a roll centre above the sprung mass's CG, a
    suspension that would sag half a metre under the car's own weight, a yaw inertia a tenth
    of a real car's). The message names the field and the value. Values that make a model
    meaningless (a negative static load on a spring) raise :class:`ParameterError` instead.
    Turn the warnings into errors with ``warnings.simplefilter("error", PlausibilityWarning)``.
    """


class SimulationError(RuntimeError):
    """A simulation that diverged or left its model's validity (wheel lift, rollover, spin-out).

    ``reason`` is a short code (``"wheel_lift"``, ``"rollover"``, ``"spin_out"``, ``"nan"``,
    ``"divergence"``), ``time`` the simulated time [s] at which it happened, and ``result`` the
    partial result up to that instant when one is available.
    """

    def __init__(self, reason: str, time: float, detail: str = "", result: Any = None) -> None:
        self.reason = reason
        self.time = float(time)
        self.detail = detail
        self.result = result
        msg = f"simulation stopped at t = {self.time:.4f} s: {reason}"
        if detail:
            msg += f" ({detail})"
        super().__init__(msg)


def check_finite(field: str, value: Any) -> float:
    """Return ``value`` as float, or raise ParameterError if it is not a finite number."""
    try:
        v = float(value)
    except (TypeError, ValueError):
        raise ParameterError(field, value, "must be a finite number") from None
    if v != v or v in (float("inf"), float("-inf")):
        raise ParameterError(field, value, "must be a finite number")
    return v


def check_positive(field: str, value: Any, *, allow_zero: bool = False) -> float:
    """Return ``value`` as float, or raise ParameterError unless it is finite and > 0 (>= 0)."""
    v = check_finite(field, value)
    if allow_zero:
        if v < 0.0:
            raise ParameterError(field, value, "must be >= 0")
    elif v <= 0.0:
        raise ParameterError(field, value, "must be > 0")
    return v


def check_range(
    field: str, value: Any, lo: float | None = None, hi: float | None = None, unit: str = ""
) -> float:
    """Return ``value`` as float, or raise ParameterError unless ``lo <= value <= hi``."""
    v = check_finite(field, value)
    if (lo is not None and v < lo) or (hi is not None and v > hi):
        lo_s = "-inf" if lo is None else f"{lo:g}"
        hi_s = "inf" if hi is None else f"{hi:g}"
        suffix = f" {unit}" if unit else ""
        raise ParameterError(field, value, f"must lie in [{lo_s}, {hi_s}]{suffix}")
    return v
