"""Plausibility of a parameter set that passed the range checks of its fields.

A vehicle can have every field inside its range and still make no physical sense as a whole:
its sprung mass's CG outside the wheelbase (an axle whose unsprung mass exceeds its share of
the total), a roll axis above the body's CG, springs so soft that the body would sag half a
metre. :func:`check_vehicle` raises :class:`vehdyn.ParameterError` where a model would be
meaningless (a spring pulling at rest) and warns with :class:`vehdyn.PlausibilityWarning`
where the car can still be simulated; every message names the field and its value.

Thresholds (documented in ``docs/reliability.md``):

- every parameter at most :data:`MAX_MAGNITUDE` (1e30) in SI units (error);
- sprung CG: strictly between the axles and above the ground (error otherwise);
- roll axis below the sprung CG at the CG's station (warning otherwise: the body would lean
  into the turn);
- static deflection of each axle's springs under the sprung mass at most
  :data:`MAX_STATIC_DEFLECTION` (warning: about 0.7 Hz body bounce, softer than any road car);
- dynamic index ``J / (m a b)`` within :data:`DYNAMIC_INDEX_RANGE` (warning; road vehicles
  lie between about 0.5 and 1.5, ME 513 slides "Plane Motions of Vehicles");
- roll and pitch radii of gyration of the sprung mass within :data:`GYRATION_RANGE` times the
  mean track and the wheelbase (warning).
"""

from __future__ import annotations

import math
import warnings

from ..conventions import GRAVITY
from ..errors import ParameterError, PlausibilityWarning

__all__ = ["check_vehicle", "MAX_MAGNITUDE", "MAX_STATIC_DEFLECTION", "DYNAMIC_INDEX_RANGE",
           "GYRATION_RANGE"]

#: Largest static deflection [m] of an axle's springs under the sprung mass before a warning.
MAX_STATIC_DEFLECTION = 0.5
#: Range of the dynamic index ``J / (m a b)`` [-] outside which a warning is issued.
DYNAMIC_INDEX_RANGE = (0.3, 3.0)
#: Range of the sprung mass's roll (pitch) radius of gyration over the mean track (wheelbase).
GYRATION_RANGE = (0.05, 1.5)


def _warn(field: str, value: float, why: str) -> None:
    warnings.warn(f"{field} = {value:g}: {why}", PlausibilityWarning, stacklevel=6)


#: Largest magnitude of any parameter in SI units: far beyond any road vehicle (rigid-limit
#: studies use 1e11 N/m springs), low enough that products of ten of them stay finite
#: (values near 1e308 overflow to inf and then NaN).
MAX_MAGNITUDE = 1e30


def _magnitudes(obj, prefix: str) -> None:
    import dataclasses

    for f in dataclasses.fields(obj):
        val = getattr(obj, f.name)
        name = f"{prefix}.{f.name}"
        if dataclasses.is_dataclass(val):
            _magnitudes(val, name)
        elif isinstance(val, float) and abs(val) > MAX_MAGNITUDE:
            raise ParameterError(name, val, f"must be at most {MAX_MAGNITUDE:g} in SI units "
                                 "(far beyond any road vehicle; products with it overflow)")


def check_vehicle(v) -> None:
    """Cross-field plausibility of a :class:`vehdyn.Vehicle` (called by its ``_check``)."""
    _magnitudes(v, "Vehicle")
    L = v.a + v.b
    m_s = v.mass - v.front.unsprung_mass - v.rear.unsprung_mass
    a_s, b_s, h_s = v.sprung_cg()
    for axle, share, dist in (("front", v.mass * v.b / L, b_s), ("rear", v.mass * v.a / L, a_s)):
        mu = getattr(v, axle).unsprung_mass
        if dist <= 0.0:
            raise ParameterError(
                f"Vehicle.{axle}.unsprung_mass", mu,
                f"must be less than the {axle} axle's share of the total mass ({share:.4g} kg):"
                f" else the sprung mass's CG lies outside the wheelbase and its springs pull at"
                f" rest (negative static load)")
    if h_s <= 0.0:
        raise ParameterError(
            "Vehicle.cg_height", v.cg_height,
            f"puts the sprung mass's CG at {h_s:.4g} m, at or below the ground, with the "
            f"unsprung masses at {v.wheel_centre_height:.4g} m: raise cg_height or lower "
            f"unsprung_cg_height")
    h_ra = (v.front.roll_centre_height * b_s + v.rear.roll_centre_height * a_s) / L
    if h_ra >= h_s:
        axle = "front" if v.front.roll_centre_height >= v.rear.roll_centre_height else "rear"
        _warn(f"Vehicle.{axle}.roll_centre_height", getattr(v, axle).roll_centre_height,
              f"the roll axis ({h_ra:.3g} m at the CG) is at or above the sprung mass's CG "
              f"({h_s:.3g} m): the body would lean into turns")
    for axle, dist in (("front", b_s), ("rear", a_s)):
        ax = getattr(v, axle)
        corner = 0.5 * m_s * GRAVITY * dist / L
        sag = corner / ax.wheel_rate
        if sag > MAX_STATIC_DEFLECTION:
            f_hz = math.sqrt(GRAVITY / sag) / (2.0 * math.pi)
            _warn(f"Vehicle.{axle}.spring_stiffness", ax.spring_stiffness,
                  f"the sprung mass would compress the {axle} springs by {sag:.3g} m at rest "
                  f"(body bounce about {f_hz:.2g} Hz; road cars: 0.1-0.3 m, 1-1.5 Hz)")
    di = v.yaw_inertia / (v.mass * v.a * v.b)
    lo, hi = DYNAMIC_INDEX_RANGE
    if not lo <= di <= hi:
        _warn("Vehicle.yaw_inertia", v.yaw_inertia,
              f"dynamic index J/(m a b) = {di:.3g} lies outside [{lo:g}, {hi:g}] "
              f"(road vehicles: 0.5-1.5)")
    lo, hi = GYRATION_RANGE
    track = 0.5 * (v.front.track + v.rear.track)
    for name, inertia, ref, what in (("roll_inertia", v.roll_inertia, track, "mean track"),
                                     ("pitch_inertia", v.pitch_inertia, L, "wheelbase")):
        k = math.sqrt(inertia / m_s)
        if not lo * ref <= k <= hi * ref:
            _warn(f"Vehicle.{name}", inertia,
                  f"the sprung mass's radius of gyration {k:.3g} m lies outside "
                  f"[{lo:g}, {hi:g}] x the {what} ({ref:.3g} m)")
