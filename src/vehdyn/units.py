"""Unit parsing: what a person types (``"90 km/h"``, ``"1.8 deg"``, ``"15 kN/m"``) to SI floats.

Inside vehdyn every quantity is SI (m, s, kg, N, rad). Values typed in TOML files or on the
command line may carry units; they are parsed with pint. Bare numbers are taken as SI.
"""

from __future__ import annotations

import math
from functools import lru_cache
from typing import Any

from .errors import ParameterError

__all__ = ["to_si", "to_si_checked", "to_si_list", "registry", "has_unit"]


@lru_cache(maxsize=1)
def registry():
    """The shared pint UnitRegistry (created on first use; importing pint costs ~0.3 s)."""
    import pint

    ureg = pint.UnitRegistry()
    ureg.define("percent_slip = 0.01 = pct_slip")
    return ureg


@lru_cache(maxsize=256)
def _si_unit(unit: str):
    ureg = registry()
    q = ureg.Quantity(1.0, unit)
    return q.to_base_units().units


def to_si(value: Any, unit: str | None = None, *, field: str = "value") -> float:
    """Convert a number or a string with units to an SI float.

    Parameters
    ----------
    value : float or str
        A bare number (taken as SI already) or a string such as ``"90 km/h"``, ``"1.8 deg"``,
        ``"15 kN/m"``, ``"250 kg"``.
    unit : str, optional
        The unit the value is expected to have (any unit of the right dimension, e.g. ``"m/s"``
        or ``"rad"``). A string of another dimension raises ParameterError. A bare number is
        taken as already being in the SI unit of this dimension.
    field : str
        Name used in error messages.

    Returns
    -------
    float
        The value in SI base units (angles in rad).

    Examples
    --------
    >>> to_si("90 km/h")
    25.0
    """
    if isinstance(value, bool):
        raise ParameterError(field, value, "must be a number or a string with units")
    if isinstance(value, (int, float)):
        v = float(value)
        if not math.isfinite(v):
            raise ParameterError(field, value, "must be a finite number (not NaN or infinite)")
        return v
    if not isinstance(value, str):
        try:
            v = float(value)
        except (TypeError, ValueError):
            raise ParameterError(
                field, value, "must be a number or a string with units such as '90 km/h'"
            ) from None
        if not math.isfinite(v):
            raise ParameterError(field, value, "must be a finite number (not NaN or infinite)")
        return v
    text = value.strip()
    if not text:
        raise ParameterError(field, value, "must not be empty")
    try:  # a bare number typed as text ("25", "-5") is SI, like a bare number
        bare = float(text)
    except ValueError:
        pass
    else:
        if not math.isfinite(bare):
            raise ParameterError(field, value, "must be a finite number (not NaN or infinite)")
        return bare
    try:  # a text seen before (a study packs the same parameters for every run): its value
        return _parsed(text, unit)
    except _NotParsed:
        pass
    ureg = registry()
    import pint

    try:
        q = ureg.Quantity(text)
    except (pint.errors.UndefinedUnitError, pint.errors.DefinitionSyntaxError, Exception) as exc:
        raise ParameterError(
            field, value, f"could not be read as a quantity with units ({exc})"
        ) from None
    if not isinstance(q, ureg.Quantity):
        try:
            v = float(q)
        except (TypeError, ValueError):
            raise ParameterError(field, value, "could not be read as a number") from None
        if not math.isfinite(v):
            raise ParameterError(field, value, "must be a finite number (not NaN or infinite)")
        return v
    if unit is not None:
        try:
            target = _si_unit(unit)
        except Exception as exc:  # pragma: no cover - programming error
            raise ParameterError("unit", unit, f"unknown unit ({exc})") from None
        try:
            q = q.to(target)
        except pint.errors.DimensionalityError:
            raise ParameterError(
                field,
                value,
                f"has the wrong dimension: expected a quantity in {unit} "
                f"({ureg.Quantity(1.0, unit).dimensionality})",
            ) from None
        mag = float(q.magnitude)
    else:
        mag = float(q.to_base_units().magnitude)
    if not math.isfinite(mag):
        raise ParameterError(field, value, "must be a finite quantity (not NaN or infinite)")
    return mag


class _NotParsed(Exception):
    """:func:`_parsed` could not convert the text (the caller parses it again and says why)."""


@lru_cache(maxsize=4096)
def _parsed(text: str, unit: str | None) -> float:
    """The SI value of the quantity ``text`` (in ``unit``'s SI unit when given), memoised:
    parsing with pint costs about 3 ms. Raises :class:`_NotParsed` for anything
    :func:`to_si` would refuse (it then parses the text itself to name the field)."""
    import pint

    ureg = registry()
    try:
        q = ureg.Quantity(text)
        if not isinstance(q, ureg.Quantity):
            raise _NotParsed
        mag = float(q.to(_si_unit(unit)).magnitude if unit is not None
                    else q.to_base_units().magnitude)
    except (_NotParsed, pint.errors.PintError, Exception):
        raise _NotParsed from None
    if not math.isfinite(mag):
        raise _NotParsed
    return mag


def has_unit(value: Any) -> bool:
    """True when ``value`` is a string that carries a unit (``"90 km/h"``), False for a bare
    number or a string that holds only a number (``"90"``)."""
    if not isinstance(value, str):
        return False
    try:
        float(value.strip())
    except ValueError:
        return bool(value.strip())
    return False


def to_si_checked(
    value: Any,
    unit: str,
    *,
    field: str = "value",
    require_unit: bool = False,
    example: str | None = None,
    positive: bool = False,
    allow_zero: bool = False,
    lo: float | None = None,
    hi: float | None = None,
) -> float:
    """:func:`to_si` with a dimension, a range and messages that echo what was typed.

    Parameters
    ----------
    value : float or str
        What the user gave (``"90 km/h"``, ``25.0``).
    unit : str
        Expected unit (any of the right dimension: ``"m/s"``, ``"kg"``, ``"rad"``).
    field : str
        Name in the messages (``"--speed"``, ``"Bicycle.mass"``).
    require_unit : bool
        Refuse a bare number (the command line's speeds: ``--speed 90`` would mean 324 km/h).
    example : str, optional
        A quantity to quote in the hint, e.g. ``"90 km/h"``.
    positive, allow_zero : bool
        Require ``> 0`` (``>= 0`` with ``allow_zero``).
    lo, hi : float, optional
        Allowed range in SI units (inclusive).

    Returns
    -------
    float
        The SI value.

    Raises
    ------
    vehdyn.ParameterError
        Naming ``field``, the value as typed and what is allowed, in ``unit``.

    Examples
    --------
    >>> to_si_checked("90 km/h", "m/s", field="--speed", require_unit=True)
    25.0
    """
    eg = example or f"1 {unit}"
    if require_unit and not has_unit(value):
        raise ParameterError(field, value, f"needs a unit, such as '{eg}' (a bare number "
                             f"would be read as {unit}: {value!s} {unit})")
    v = to_si(value, unit, field=field)
    si = _si_label(unit)
    if positive and (v < 0.0 or (v == 0.0 and not allow_zero)):
        raise ParameterError(field, value, f"must be {'>=' if allow_zero else '>'} 0 "
                             f"(a number in {si} or a quantity such as '{eg}')")
    if (lo is not None and v < lo) or (hi is not None and v > hi):
        lo_s = "-inf" if lo is None else f"{lo:g}"
        hi_s = "inf" if hi is None else f"{hi:g}"
        raise ParameterError(field, value, f"must lie in [{lo_s}, {hi_s}] {si}")
    return v


def _si_label(unit: str) -> str:
    return unit.replace("*", " ")


def to_si_list(value: Any, unit: str | None = None, *, field: str = "value") -> list[float]:
    """Convert ``"2,4,6,8 kN"``, a list of strings or numbers, or one value to a list of SI floats.

    A trailing unit applies to every comma-separated number: ``"2,4,6,8 kN"`` -> 2000 ... 8000.
    """
    if isinstance(value, (list, tuple)):
        return [to_si(v, unit, field=f"{field}[{i}]") for i, v in enumerate(value)]
    if isinstance(value, str) and "," in value:
        parts = [p.strip() for p in value.split(",")]
        last = parts[-1]
        # the unit, if any, is whatever follows the last number
        num_end = 0
        for i, ch in enumerate(last):
            if ch.isdigit() or ch in "+-.eE":
                num_end = i + 1
            else:
                break
        suffix = last[num_end:].strip()
        out = []
        for i, p in enumerate(parts):
            txt = p if (not suffix or p.endswith(suffix)) else f"{p} {suffix}"
            out.append(to_si(txt, unit, field=f"{field}[{i}]"))
        return out
    return [to_si(value, unit, field=field)]
