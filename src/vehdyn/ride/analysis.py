"""A vehicle's ride on a random road: modes, rms responses and the ISO 2631 verdict.

:func:`ride_analysis` assembles the 7-dof full car and the front and rear quarter cars of a
:class:`vehdyn.params.Vehicle`, drives them over an ISO 8608 road at a speed (response PSDs
with the wheelbase delay and a left/right track coherence), and evaluates the sprung-mass
acceleration at the CG with ISO 2631 (weighted rms, reduced-comfort boundaries).
"""

from __future__ import annotations

import numpy as np

from ..errors import ParameterError, check_positive
from .car_models import BouncePitch, FullCar7
from .models import QuarterCar
from .random import rms_from_psd

__all__ = ["ride_analysis", "track_coherence"]


def track_coherence(kind: str, track: float, beta: float = 1.0):
    """Left/right coherence for :meth:`LinearRideModel.response_psd`: "same",
    "independent" or "coherent" (``exp(-beta B n)``, see :mod:`vehdyn.road.profiles`)."""
    if kind in ("same", "independent"):
        return kind
    if kind == "coherent":
        from ..road.profiles import exponential_coherence

        return exponential_coherence(beta, track)
    raise ParameterError("tracks", kind, "must be 'same', 'independent' or 'coherent'")


def ride_analysis(car, road_class: str = "C", speed: float = 22.22, *, tracks: str = "coherent",
                  f=None) -> dict:
    """Ride figures of ``car`` on an ISO 8608 road (mean of ``road_class``) at ``speed`` [m/s].

    Returns a dict: natural frequencies and dominant coordinates of the 7-dof model, the front
    and rear quarter cars' frequencies and damping ratios, rms responses (sprung-mass
    acceleration at the CG, pitch and roll acceleration, suspension travel and dynamic tire
    force at the front left corner), the bounce-pitch figures (k^2/ab, oscillation centres,
    pitchy/bouncy modes, on the ride rates), the Wk-weighted rms, the comfort reaction and the
    reduced-comfort verdict; plus the arrays ``f``, ``psd_sprung_acceleration`` for plots.
    """
    from ..comfort import assess_psd
    from ..road import RoadPSD

    v = check_positive("speed", speed)
    full = FullCar7.from_vehicle(car)
    if f is not None:
        f = full._freq(f)
        if f.size < 2 or np.any(np.diff(f) <= 0):
            raise ParameterError("f", "grid", "must be a strictly increasing grid of >= 2 "
                                 "frequencies [Hz]")
    qf = QuarterCar.from_vehicle(car, "front")
    qr = QuarterCar.from_vehicle(car, "rear")
    bp = BouncePitch.from_vehicle(car)
    f = np.geomspace(0.05, 100.0, 4000) if f is None else f
    road = RoadPSD.iso8608(road_class)
    coh = track_coherence(tracks, 0.5 * (car.front.track + car.rear.track))
    outs = ["sprung_acceleration", "pitch_acceleration", "roll_acceleration",
            "suspension_travel_fl", "dynamic_tire_force_fl"]
    psd, _ = full.response_psd(f, road, v, outs, tracks=coh)
    rms = {k: float(rms_from_psd(f, s)) for k, s in psd.items()}
    ass = assess_psd(f, psd["sprung_acceleration"], "vertical")
    fz_static = 0.5 * car.static_axle_loads()[0]  # one front corner (dual tires together)
    return {
        "vehicle": car.name,
        "road_class": road.params["class"],
        "speed_m_s": v,
        "tracks": tracks,
        "full_car_frequencies_hz": full.natural_frequencies().tolist(),
        "full_car_modes": list(full.mode_labels()),
        "full_car_damping_ratios": full.damping_ratios().tolist(),
        "quarter_car_front_hz": qf.natural_frequencies().tolist(),
        "quarter_car_rear_hz": qr.natural_frequencies().tolist(),
        "quarter_car_front_damping": qf.damping_ratios().tolist(),
        "quarter_car_rear_damping": qr.damping_ratios().tolist(),
        "bounce_pitch": bp.verdict(),
        "rms": rms,
        "rms_units": {k: full.output_unit(k) for k in rms},
        "dynamic_load_ratio_fl": rms["dynamic_tire_force_fl"] / fz_static,
        "weighted_rms_acceleration": ass.weighted_rms,
        "weighting": ass.weighting,
        "comfort_reaction": ass.reaction,
        "longest_exposure": ass.longest_exposure,
        "verdict": ass.verdict(),
        "assessment": ass,
        "f": f,
        "psd_sprung_acceleration": psd["sprung_acceleration"],
    }
