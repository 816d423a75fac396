"""Ride: linear vertical vibration models, frequency response, modes and random response.

Models (ME 513 CH 7 Ride Comfort Part 1; the thesis's 7-dof full car): :class:`BodyBounce`,
:class:`WheelHop`, :class:`QuarterCar`, :class:`QuarterCarSeat`, :class:`QuarterCarEngine`,
:class:`BouncePitch`, :class:`HalfCar`, :class:`BounceRoll`, :class:`FullCar7` and
:class:`EngineOnMounts`. Random response (Part 2, 2b): :mod:`vehdyn.ride.random`.
"""

from . import analysis, formulas, random
from .base import LinearRideModel, OutputSpec, lti_run
from .car_models import BouncePitch, BounceRoll, FullCar7, HalfCar
from .engine import EngineMount, EngineOnMounts, example_engine_mounting, rotation_matrix
from .models import (
    BodyBounce,
    InvariantPoints,
    QuarterCar,
    QuarterCar3,
    QuarterCarEngine,
    QuarterCarSeat,
    WheelHop,
)
from .random import (
    astrom_integral,
    lyapunov_integral,
    mean_square_from_psd,
    newland_integral,
    response_psd,
    rms_from_psd,
    white_noise_mean_square,
)

__all__ = [
    "analysis",
    "formulas",
    "random",
    "LinearRideModel",
    "OutputSpec",
    "lti_run",
    "BodyBounce",
    "WheelHop",
    "QuarterCar",
    "QuarterCar3",
    "QuarterCarSeat",
    "QuarterCarEngine",
    "BouncePitch",
    "HalfCar",
    "BounceRoll",
    "FullCar7",
    "InvariantPoints",
    "EngineMount",
    "EngineOnMounts",
    "example_engine_mounting",
    "rotation_matrix",
    "astrom_integral",
    "lyapunov_integral",
    "newland_integral",
    "mean_square_from_psd",
    "rms_from_psd",
    "response_psd",
    "white_noise_mean_square",
]
