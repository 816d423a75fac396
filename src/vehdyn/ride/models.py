"""Vertical ride models of ME 513 CH 7 Ride Comfort Part 1: the quarter-car family.

The whole-car models (bounce-pitch, half car, bounce-roll, the thesis's 7-dof full car) are in
:mod:`vehdyn.ride.car_models`.

Coordinates follow ISO 8855 (z up; pitch positive nose down, roll positive with the left side
up). The slides measure pitch positive nose up ("theta positive clockwise" with the front on the
left of their figure), so their coupling term ``k3 = a ksf - b ksr`` appears here with the other
sign and their modal ratios Y/theta change sign; magnitudes and frequencies are the same.

Suspension travel is the extension ``z_body - z_wheel`` (slides: ``H_st = (Y2 - Y1)/(s Y0)``),
tire deflection ``z_wheel - z_road`` (slides: ``H_td = (Y1 - Y0)/(s Y0)``) and the dynamic tire
force the compression force ``kt (z_road - z_wheel) + ct (z_road' - z_wheel')`` added to the
static load.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np

from ..errors import ParameterError, check_positive
from . import formulas as fm
from .base import LinearRideModel

__all__ = [
    "BodyBounce",
    "WheelHop",
    "QuarterCar",
    "QuarterCar3",
    "QuarterCarSeat",
    "QuarterCarEngine",
    "InvariantPoints",
]

_CORNERS = ("fl", "fr", "rl", "rr")


class InvariantPoints(NamedTuple):
    """Invariant-point frequencies [Hz] of the quarter car."""

    acceleration: float
    travel: float


def _pos(name, v, allow_zero=False):
    return check_positive(name, v, allow_zero=allow_zero)


def _vehicle(car):
    """``car`` if it is a :class:`vehdyn.params.Vehicle`, else ParameterError."""
    from ..params import Vehicle

    if not isinstance(car, Vehicle):
        raise ParameterError("car", type(car).__name__, "must be a vehdyn.params.Vehicle (e.g. "
                             "vehdyn.load_vehicle('thesis-sedan'))")
    return car


class BodyBounce(LinearRideModel):
    """Body bounce (1 dof): the sprung mass M on the suspension spring ks and damper c, the
    road (or a rigid unsprung mass) moving below (slides, "Body Bounce"; Example 7.2).

    Outputs: ``body``, ``body_acceleration`` (= ``sprung_acceleration``), ``suspension_travel``
    (``z - z_road``). The velocity-input state space uses the slides' Example 7.2 states
    ``x1 = y'`` and ``x2 = y0 - y``.
    """

    name = "body bounce"

    def __init__(self, mass: float | None = None, ks: float | None = None, c: float = 0.0, *,
                 cs: float | None = None, sprung_mass: float | None = None) -> None:
        # ``cs`` and ``sprung_mass`` are accepted as the quarter car's names for c and mass
        if mass is None:
            mass = sprung_mass
        self.mass = _pos("mass", mass)
        self.ks = _pos("ks", ks)
        self.c = _pos("c", c if cs is None else cs, allow_zero=True)
        self.params = {"mass": self.mass, "ks": self.ks, "c": self.c}
        self._setup(["body"], ["m"], ["road"], [[self.mass]],
                    springs=[(self.ks, [1.0], [1.0])], dampers=[(self.c, [1.0], [1.0])])
        self._output("sprung_acceleration", "m/s^2", a=[1.0])
        self._output("suspension_travel", "m", q=[1.0], u=[-1.0])

    def natural_frequency(self) -> float:
        """``sqrt(ks/M)/2pi`` [Hz]."""
        return fm.hz(fm.body_bounce_frequency(self.ks, self.mass))

    def damping_ratio(self) -> float:
        """``c / (2 M w_bb)``."""
        return fm.damping_ratio(self.c, self.mass, fm.body_bounce_frequency(self.ks, self.mass))

    def damping_ratios(self) -> np.ndarray:
        """``[c / (2 M w_bb)]`` (slides, "Suspension Damper"), as an array like the other
        models'."""
        return np.array([self.damping_ratio()])

    def static_deflection(self) -> float:
        """``M g / ks`` [m] (= g / w_bb^2)."""
        return fm.static_deflection(fm.body_bounce_frequency(self.ks, self.mass))

    def _slides_transform(self):
        # generic [e, y'] -> slides [y', y0 - y] with y0 - y = -e (P = 1)
        return np.array([[0.0, 1.0], [-1.0, 0.0]]), ["body_velocity", "suspension_compression"]


class WheelHop(LinearRideModel):
    """Wheel hop (1 dof): the unsprung mass m on the suspension spring ks (body fixed) and the
    tire kt, damped by the suspension damper c (slides, "Wheel Hop")."""

    name = "wheel hop"

    def __init__(self, unsprung_mass: float, ks: float, kt: float, c: float = 0.0,
                 ct: float = 0.0, *, cs: float | None = None) -> None:
        self.m = _pos("unsprung_mass", unsprung_mass)
        self.ks, self.kt = _pos("ks", ks, True), _pos("kt", kt)
        self.c, self.ct = _pos("c", c if cs is None else cs, True), _pos("ct", ct, True)
        self.params = {"unsprung_mass": self.m, "ks": self.ks, "kt": self.kt, "c": self.c,
                       "ct": self.ct}
        self._setup(["wheel"], ["m"], ["road"], [[self.m]],
                    springs=[(self.ks, [1.0], None), (self.kt, [1.0], [1.0])],
                    dampers=[(self.c, [1.0], None), (self.ct, [1.0], [1.0])])
        self._output("tire_deflection", "m", q=[1.0], u=[-1.0])

    def natural_frequency(self) -> float:
        """``sqrt((ks + kt)/m)/2pi`` [Hz]."""
        return fm.hz(fm.wheel_hop_frequency(self.ks, self.kt, self.m))

    def damping_ratio(self) -> float:
        """``c / (2 m w_wh)``."""
        return fm.damping_ratio(self.c, self.m, fm.wheel_hop_frequency(self.ks, self.kt, self.m))


class QuarterCar(LinearRideModel):
    """Quarter car (2 dof): sprung mass M on ks, cs over the unsprung mass m on the tire kt
    (and optional tire damping ct). Slides, "Quarter Car Model".

    Parameters
    ----------
    sprung_mass, unsprung_mass : float
        M and m [kg] of one corner, > 0.
    ks, cs : float
        Suspension (wheel-rate) spring [N/m] > 0 and damper [N s/m] >= 0.
    kt, ct : float
        Tire vertical stiffness [N/m] > 0 and damping [N s/m] >= 0.

    Coordinates ``(unsprung, sprung)`` = the slides' ``(y1, y2)``. Outputs (besides each
    coordinate's displacement, velocity and acceleration): ``sprung_acceleration``,
    ``suspension_travel`` (``y2 - y1``), ``tire_deflection`` (``y1 - y0``),
    ``dynamic_tire_force`` and ``unsprung_acceleration``. The velocity-input state space uses
    the slides' states: sprung-mass velocity, suspension compression ``y1 - y2``, tire
    compression ``y0 - y1`` and unsprung-mass velocity.
    """

    name = "quarter car"

    def __init__(self, sprung_mass: float, unsprung_mass: float, ks: float, cs: float,
                 kt: float, ct: float = 0.0) -> None:
        self.sprung_mass = _pos("sprung_mass", sprung_mass)
        self.unsprung_mass = _pos("unsprung_mass", unsprung_mass)
        self.ks, self.cs = _pos("ks", ks), _pos("cs", cs, True)
        self.kt, self.ct = _pos("kt", kt), _pos("ct", ct, True)
        self.params = {"sprung_mass": self.sprung_mass, "unsprung_mass": self.unsprung_mass,
                       "ks": self.ks, "cs": self.cs, "kt": self.kt, "ct": self.ct}
        self._setup(["unsprung", "sprung"], ["m", "m"], ["road"],
                    np.diag([self.unsprung_mass, self.sprung_mass]),
                    springs=[(self.ks, [-1.0, 1.0], None), (self.kt, [1.0, 0.0], [1.0])],
                    dampers=[(self.cs, [-1.0, 1.0], None), (self.ct, [1.0, 0.0], [1.0])])
        self._output("sprung_acceleration", "m/s^2", a=[0.0, 1.0])
        self._output("suspension_travel", "m", q=[-1.0, 1.0])
        self._output("tire_deflection", "m", q=[1.0, 0.0], u=[-1.0])
        self._output("dynamic_tire_force", "N", q=[-self.kt, 0.0], v=[-self.ct, 0.0],
                     u=[self.kt], du=[self.ct])
        self._output("unsprung_acceleration", "m/s^2", a=[1.0, 0.0])

    @classmethod
    def from_vehicle(cls, car, axle: str = "front", *, tire_damping: bool = True) -> QuarterCar:
        """One corner of ``axle`` of a :class:`vehdyn.params.Vehicle`: its share of the sprung
        mass (from the sprung-mass CG), half the axle's unsprung mass, the corner's wheel-rate
        spring and damper (:attr:`Axle.wheel_rate`: the heave rate at the wheel, motion ratio
        or beam axle included), and the tire's vertical stiffness (and damping)."""
        _vehicle(car)
        if axle not in ("front", "rear"):
            raise ParameterError("axle", axle, "must be 'front' or 'rear'")
        ax = car.front if axle == "front" else car.rear
        a_s, b_s, _ = car.sprung_cg()
        share = b_s / car.wheelbase if axle == "front" else a_s / car.wheelbase
        per_side = 0.5 * ax.tires_per_axle
        return cls(sprung_mass=0.5 * car.sprung_mass * share,
                   unsprung_mass=ax.corner_unsprung_mass, ks=ax.wheel_rate,
                   cs=ax.wheel_damping, kt=per_side * ax.tire.vertical_stiffness,
                   ct=per_side * ax.tire.vertical_damping if tire_damping else 0.0)

    def approximate_frequencies(self) -> np.ndarray:
        """Decoupled body-bounce and wheel-hop frequencies ``sqrt(ks/M)``, ``sqrt((ks+kt)/m)``
        [Hz] (slides: close to the exact values when ``w_bb^2 << w_wh^2``)."""
        return np.array([fm.hz(fm.body_bounce_frequency(self.ks, self.sprung_mass)),
                         fm.hz(fm.wheel_hop_frequency(self.ks, self.kt, self.unsprung_mass))])

    def damping_ratios(self, method: str = "decoupled") -> np.ndarray:
        """Damping ratios of body bounce and wheel hop.

        ``method="decoupled"`` (default) gives the slides' ``c/(2 M w_bb)`` and
        ``c/(2 m w_wh)`` (Example: 0.22 and 0.18); ``"modal"`` the ratios of the coupled
        system's eigenvalues (``-Re(s)/|s|``).
        """
        if method == "modal":
            return super().damping_ratios()
        if method != "decoupled":
            raise ParameterError("method", method, "must be 'decoupled' or 'modal'")
        wbb = fm.body_bounce_frequency(self.ks, self.sprung_mass)
        wwh = fm.wheel_hop_frequency(self.ks, self.kt, self.unsprung_mass)
        return np.array([fm.damping_ratio(self.cs, self.sprung_mass, wbb),
                         fm.damping_ratio(self.cs, self.unsprung_mass, wwh)])

    def invariant_points(self) -> InvariantPoints:
        """``(sqrt(kt/m), sqrt(kt/(M+m)))/2pi`` [Hz]: the invariant points of the sprung-mass
        acceleration and of the suspension travel FRFs (slides, "Invariant Points")."""
        return InvariantPoints(
            fm.hz(fm.acceleration_invariant_frequency(self.unsprung_mass, self.kt)),
            fm.hz(fm.travel_invariant_frequency(self.sprung_mass, self.unsprung_mass, self.kt)))

    def invariant_values(self) -> InvariantPoints:
        """FRF magnitudes per road velocity at the invariant points (no tire damping):
        ``sqrt(m kt)/M`` [1/s] and ``(M+m)/M sqrt((M+m)/kt)`` [s]."""
        big, m, kt = self.sprung_mass, self.unsprung_mass, self.kt
        return InvariantPoints(math.sqrt(m * kt) / big, (big + m) / big * math.sqrt((big + m)
                                                                                     / kt))

    def closed_form_frf(self, f) -> dict:
        """The slides' transfer functions (no tire damping), with ``A = cs s + ks``,
        ``B = M s^2 + cs s + ks``, ``C = m s^2 + cs s + ks + kt``:
        ``H_sma = s kt A/(BC - A^2)``, ``H_st = -kt M s/(BC - A^2)`` (the slides' ``kt (A - B)/
        (s(BC - A^2))``), ``H_td = ((kt - C) B + A^2)/(s (BC - A^2))`` per road velocity."""
        f = self._freq(f)
        s = 2j * math.pi * f
        aa = self.cs * s + self.ks
        bb = self.sprung_mass * s**2 + self.cs * s + self.ks
        cc = self.unsprung_mass * s**2 + self.cs * s + self.ks + self.kt
        den = bb * cc - aa**2
        return {"sprung_acceleration": s * self.kt * aa / den,
                "suspension_travel": self.kt * (aa - bb) / (s * den),
                "tire_deflection": ((self.kt - cc) * bb + aa**2) / (s * den)}

    def _slides_transform(self):
        # generic [e1, e2, v1, v2] (e = q - u) -> [y2', y1 - y2, y0 - y1, y1']
        t = np.array([[0, 0, 0, 1], [1, -1, 0, 0], [-1, 0, 0, 0], [0, 0, 1, 0]], float)
        return t, ["sprung_velocity", "suspension_compression", "tire_compression",
                   "unsprung_velocity"]


class QuarterCar3(LinearRideModel):
    """Quarter car with a third mass on the sprung mass (3 dof): a seat with its occupant, or
    the engine on its mounts (slides, "Engine Vibrations": "a third degree of freedom,
    representing the engine bounce, can be added to the quarter car model").

    Coordinates ``(unsprung, sprung, <top>)``; outputs add ``<top>_acceleration`` and
    ``<top>_travel`` (``z_top - z_sprung``).
    """

    name = "quarter car 3 dof"

    def __init__(self, sprung_mass, unsprung_mass, ks, cs, kt, top_mass, k_top, c_top=0.0,
                 ct=0.0, top: str = "top") -> None:
        self.quarter = QuarterCar(sprung_mass, unsprung_mass, ks, cs, kt, ct)
        if not isinstance(top, str) or not top.isidentifier() or top in ("sprung", "unsprung"):
            raise ParameterError("top", top, "must be a name (identifier) other than 'sprung' "
                                 "and 'unsprung'")
        self.top = top
        self.top_mass = _pos("top_mass", top_mass)
        self.k_top, self.c_top = _pos("k_top", k_top), _pos("c_top", c_top, True)
        self.params = {**self.quarter.params, "top": self.top, "top_mass": self.top_mass,
                       "k_top": self.k_top, "c_top": self.c_top}
        q = self.quarter
        self._setup(["unsprung", "sprung", self.top], ["m"] * 3, ["road"],
                    np.diag([q.unsprung_mass, q.sprung_mass, self.top_mass]),
                    springs=[(q.ks, [-1, 1, 0], None), (q.kt, [1, 0, 0], [1.0]),
                             (self.k_top, [0, -1, 1], None)],
                    dampers=[(q.cs, [-1, 1, 0], None), (q.ct, [1, 0, 0], [1.0]),
                             (self.c_top, [0, -1, 1], None)])
        self._output("sprung_acceleration", "m/s^2", a=[0, 1, 0])
        self._output("suspension_travel", "m", q=[-1, 1, 0])
        self._output("tire_deflection", "m", q=[1, 0, 0], u=[-1.0])
        self._output("dynamic_tire_force", "N", q=[-q.kt, 0, 0], v=[-q.ct, 0, 0], u=[q.kt],
                     du=[q.ct])
        self._output(f"{self.top}_travel", "m", q=[0, -1, 1])

    def top_frequency(self) -> float:
        """Uncoupled frequency of the third mass on its spring ``sqrt(k_top/m_top)/2pi`` [Hz]."""
        return fm.hz(math.sqrt(self.k_top / self.top_mass))


class QuarterCarSeat(QuarterCar3):
    """Quarter car with a seat (seat and occupant mass on the seat cushion spring/damper)."""

    name = "quarter car with seat"

    def __init__(self, sprung_mass, unsprung_mass, ks, cs, kt, seat_mass, k_seat, c_seat=0.0,
                 ct=0.0) -> None:
        super().__init__(sprung_mass, unsprung_mass, ks, cs, kt, seat_mass, k_seat, c_seat, ct,
                         top="seat")


class QuarterCarEngine(QuarterCar3):
    """Quarter car with the engine bouncing on its mounts (slides, "Engine Vibrations")."""

    name = "quarter car with engine"

    def __init__(self, sprung_mass, unsprung_mass, ks, cs, kt, engine_mass, k_mount,
                 c_mount=0.0, ct=0.0) -> None:
        super().__init__(sprung_mass, unsprung_mass, ks, cs, kt, engine_mass, k_mount, c_mount,
                         ct, top="engine")

