"""Deterministic road events: bumps, potholes, steps, cleats and sinusoidal roads.

Each event starts at ``x0`` [m] (earth-fixed X) and covers the lateral band ``y_min <= y <=
y_max`` [m] (ISO y left); ``side="left"`` means y >= 0, ``"right"`` y <= 0 and ``"both"`` (the
default) the whole road width. Heights are in metres, z up. All events follow the road-profile
contract of :mod:`vehdyn.road.base` (``height``, ``sample``, ``describe``) and add to other
profiles with ``+``. ME 513 CH 7 Part 2, "Deterministic Inputs".
"""

from __future__ import annotations

import math

import numpy as np

from ..errors import ParameterError, check_finite, check_positive
from .base import RoadProfile, _xy

__all__ = ["RoadEvent", "Bump", "CosineBump", "Pothole", "Step", "Cleat", "SinusoidalRoad"]


class RoadEvent(RoadProfile):
    """Base of the events: a longitudinal shape on a lateral band of the road."""

    kind = "event"

    def __init__(self, x0: float, side: str = "both", y_range=None) -> None:
        self.x0 = check_finite("x0", x0)
        if y_range is not None:
            try:
                lo, hi = y_range
            except (TypeError, ValueError):
                raise ParameterError("y_range", y_range, "must be (y_min, y_max) [m]") from None
            lo, hi = check_finite("y_range[0]", lo), check_finite("y_range[1]", hi)
            if hi <= lo:
                raise ParameterError("y_range", y_range, "must be (y_min, y_max), y_max > y_min")
        elif side == "both":
            lo, hi = -math.inf, math.inf
        elif side == "left":
            lo, hi = 0.0, math.inf
        elif side == "right":
            lo, hi = -math.inf, 0.0
        else:
            raise ParameterError("side", side, "must be 'both', 'left' or 'right'")
        self.side = side if y_range is None else "band"
        self.y_min, self.y_max = lo, hi

    def shape(self, s: np.ndarray) -> np.ndarray:  # pragma: no cover - overridden
        """The event's height [m] at the distances ``s`` [m] from its start (zero outside it)."""
        raise TypeError(f"{type(self).__name__} does not define its shape")

    def height(self, x, y=0.0):
        """Road height [m] at the points ``(x, y)`` [m] of the earth frame (arrays broadcast)."""
        x, y = _xy(x, y)
        inside = (y >= self.y_min) & (y <= self.y_max)
        return np.where(inside, self.shape(x - self.x0), 0.0)

    def _params(self) -> dict:
        return {}

    def describe(self) -> dict:
        """The parameters as a dict (for a result's metadata)."""
        d = {"type": self.kind, "x0": self.x0, "side": self.side}
        if self.side == "band":
            d["y_range"] = (self.y_min, self.y_max)
        d.update(self._params())
        return d


class Bump(RoadEvent):
    """A half-sine bump ``h sin(pi s / l)`` for ``0 <= s <= l`` (s = x - x0)."""

    kind = "bump"

    def __init__(self, x0: float, height: float = 0.05, length: float = 0.5, **kw) -> None:
        super().__init__(x0, **kw)
        self.h = check_finite("height", height)
        self.length = check_positive("length", length)

    def shape(self, s):
        """The event's height [m] at the distances ``s`` [m] from its start (zero outside it)."""
        inside = (s >= 0) & (s <= self.length)
        return np.where(inside, self.h * np.sin(math.pi * np.clip(s, 0, self.length)
                                                 / self.length), 0.0)

    def _params(self):
        return {"height": self.h, "length": self.length}


class CosineBump(RoadEvent):
    """A (1 - cos) bump ``h/2 (1 - cos(2 pi s / l))`` for ``0 <= s <= l``: smooth at its ends."""

    kind = "cosine_bump"

    def __init__(self, x0: float, height: float = 0.05, length: float = 1.0, **kw) -> None:
        super().__init__(x0, **kw)
        self.h = check_finite("height", height)
        self.length = check_positive("length", length)

    def shape(self, s):
        """The event's height [m] at the distances ``s`` [m] from its start (zero outside it)."""
        inside = (s >= 0) & (s <= self.length)
        sc = np.clip(s, 0, self.length)
        return np.where(inside, 0.5 * self.h * (1 - np.cos(2 * math.pi * sc / self.length)), 0.0)

    def _params(self):
        return {"height": self.h, "length": self.length}


class Pothole(RoadEvent):
    """A pothole of ``depth`` [m] (> 0, the road goes down) and ``length`` [m].

    ``shape="cosine"`` is a smooth (1 - cos) dip; ``"rectangular"`` has vertical edges.
    """

    kind = "pothole"

    def __init__(self, x0: float, depth: float = 0.05, length: float = 0.6,
                 shape: str = "cosine", **kw) -> None:
        super().__init__(x0, **kw)
        self.depth = check_positive("depth", depth)
        self.length = check_positive("length", length)
        if shape not in ("cosine", "rectangular"):
            raise ParameterError("shape", shape, "must be 'cosine' or 'rectangular'")
        self.form = shape

    def shape(self, s):
        """The event's height [m] at the distances ``s`` [m] from its start (zero outside it)."""
        inside = (s >= 0) & (s <= self.length)
        if self.form == "rectangular":
            return np.where(inside, -self.depth, 0.0)
        sc = np.clip(s, 0, self.length)
        return np.where(inside, -0.5 * self.depth * (1 - np.cos(2 * math.pi * sc / self.length)),
                        0.0)

    def _params(self):
        return {"depth": self.depth, "length": self.length, "shape": self.form}


class Step(RoadEvent):
    """A step of ``height`` [m] (up if > 0) at x0, sharp or over a linear ``ramp`` [m]."""

    kind = "step"

    def __init__(self, x0: float, height: float = 0.02, ramp: float = 0.0, **kw) -> None:
        super().__init__(x0, **kw)
        self.h = check_finite("height", height)
        self.ramp = check_positive("ramp", ramp, allow_zero=True)

    def shape(self, s):
        """The event's height [m] at the distances ``s`` [m] from its start (zero outside it)."""
        if self.ramp == 0.0:
            return np.where(s >= 0, self.h, 0.0)
        return self.h * np.clip(s / self.ramp, 0.0, 1.0)

    def _params(self):
        return {"height": self.h, "ramp": self.ramp}


class Cleat(RoadEvent):
    """A cleat (a bar across the road) of ``height`` and ``length`` [m], rectangular or with
    chamfers of ``chamfer`` [m] (a trapezoid)."""

    kind = "cleat"

    def __init__(self, x0: float, height: float = 0.02, length: float = 0.05,
                 chamfer: float = 0.0, **kw) -> None:
        super().__init__(x0, **kw)
        self.h = check_positive("height", height)
        self.length = check_positive("length", length)
        self.chamfer = check_positive("chamfer", chamfer, allow_zero=True)
        if 2 * self.chamfer > self.length:
            raise ParameterError("chamfer", chamfer, f"must be <= length/2 ({length / 2:g} m)")

    def shape(self, s):
        """The event's height [m] at the distances ``s`` [m] from its start (zero outside it)."""
        inside = (s >= 0) & (s <= self.length)
        if self.chamfer == 0.0:
            return np.where(inside, self.h, 0.0)
        up = np.clip(s / self.chamfer, 0, 1)
        down = np.clip((self.length - s) / self.chamfer, 0, 1)
        return np.where(inside, self.h * np.minimum(up, down), 0.0)

    def _params(self):
        return {"height": self.h, "length": self.length, "chamfer": self.chamfer}


class SinusoidalRoad(RoadEvent):
    """A sinusoidal road ``A sin(2 pi (x - x0)/wavelength + phase)`` from x0 to ``x_end``.

    ``phase_right`` [rad] is added on the right half (y < 0), e.g. pi for a roll excitation.
    ``x_end=None`` continues to infinity.
    """

    kind = "sinusoidal"

    def __init__(self, x0: float = 0.0, amplitude: float = 0.01, wavelength: float = 10.0,
                 phase: float = 0.0, phase_right: float = 0.0, x_end: float | None = None,
                 **kw) -> None:
        super().__init__(x0, **kw)
        self.amplitude = check_finite("amplitude", amplitude)
        self.wavelength = check_positive("wavelength", wavelength)
        if self.wavelength < 1e-3:  # 2 pi x / wavelength overflows (NaN heights) far below
            raise ParameterError("wavelength", wavelength, "must be >= 1 mm")
        self.phase = check_finite("phase", phase)
        self.phase_right = check_finite("phase_right", phase_right)
        self.x_end = None if x_end is None else check_finite("x_end", x_end)
        if self.x_end is not None and self.x_end <= self.x0:
            raise ParameterError("x_end", x_end, f"must be > x0 ({x0:g} m)")

    def height(self, x, y=0.0):
        """Road height [m] at the points ``(x, y)`` [m] of the earth frame (arrays broadcast)."""
        x, y = _xy(x, y)
        s = x - self.x0
        ph = self.phase + np.where(y < 0, self.phase_right, 0.0)
        z = self.amplitude * np.sin(2 * math.pi * s / self.wavelength + ph)
        inside = (s >= 0) & (y >= self.y_min) & (y <= self.y_max)
        if self.x_end is not None:
            inside &= x <= self.x_end
        return np.where(inside, z, 0.0)

    def _params(self):
        return {"amplitude": self.amplitude, "wavelength": self.wavelength, "phase": self.phase,
                "phase_right": self.phase_right, "x_end": self.x_end}
