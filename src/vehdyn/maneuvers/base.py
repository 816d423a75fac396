"""The protocol of a time-dependent input: a vectorised function of time."""

from __future__ import annotations

from typing import Protocol, runtime_checkable

import numpy as np

from ..errors import ParameterError, check_finite

__all__ = ["TimeInput", "Constant", "evaluate"]


@runtime_checkable
class TimeInput(Protocol):
    """A time-dependent input u(t): called with an array of times [s], returns an array.

    Implementations are vectorised (``u(np.linspace(0, 5, 501))`` in one call), pure and
    deterministic; the unit of the output is the input's (rad for steer angles, N m for
    torques). ``describe()`` returns a dict of the parameters for a result's metadata.
    """

    def __call__(self, t: np.ndarray) -> np.ndarray: ...

    def describe(self) -> dict:
        """The parameters as a dict (for a result's metadata)."""
        ...


class Constant:
    """A constant input u(t) = value."""

    def __init__(self, value: float = 0.0) -> None:
        self.value = check_finite("Constant.value", value)

    def __call__(self, t):
        return np.full(np.shape(t), self.value, dtype=float)

    def describe(self) -> dict:
        """The parameters as a dict (for a result's metadata)."""
        return {"type": "constant", "value": self.value}


def evaluate(u, t, field: str | None = None, unit: str | None = None) -> np.ndarray:
    """Evaluate an input on times ``t`` [s] as a float array of the shape of ``t``.

    ``u`` is a TimeInput or plain vectorised callable, a number (a constant input, SI) or a
    string with units (``"2 deg"``, a constant converted to SI; ``unit`` names the expected
    dimension, e.g. ``"rad"``). Raises
    :class:`vehdyn.ParameterError` naming ``field`` for anything else, for an output that does
    not broadcast to ``t`` and, when ``field`` is given, for NaN or infinite values (without a
    ``field`` the caller checks the values itself and the errors name ``"input"``).
    """
    check = field is not None
    field = "input" if field is None else field
    try:
        t = np.asarray(t, dtype=float)
    except (TypeError, ValueError):
        raise ParameterError("t", t, "must be a time or an array of times [s]") from None
    if not np.all(np.isfinite(t)):
        raise ParameterError("t", t, "must be finite times [s] (no NaN or inf)")
    if isinstance(u, str):
        from ..units import to_si

        u = to_si(u, unit, field=field)
    if isinstance(u, bool) or not (callable(u) or isinstance(u, (int, float, np.number))):
        raise ParameterError(
            field, u, "must be a number, a string with units or a function of time (TimeInput)"
        )
    if not callable(u):
        return np.full(t.shape, check_finite(field, u) if check else float(u))
    try:
        out = np.asarray(u(t), dtype=float)
        if out.shape != t.shape:
            out = np.broadcast_to(out, t.shape).astype(float)
    except (TypeError, ValueError) as exc:
        raise ParameterError(
            field, u, f"must return a float array that broadcasts to the times ({exc})"
        ) from None
    if check and not np.all(np.isfinite(out)):
        bad = float(t.ravel()[np.argmin(np.isfinite(out).ravel())])
        raise ParameterError(field, u, f"must be finite at all times (NaN/inf at t = {bad:g} s)")
    return out
