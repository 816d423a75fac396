"""Run a study: every case with every steering system, metrics and the comparison tables."""

from __future__ import annotations

import time as _time
from dataclasses import dataclass

import numpy as np

from ..errors import ParameterError, SimulationError
from .metrics import (
    METRIC_UNITS,
    improvement_table,
    lateral_deviation,
    run_metrics,
    validity_status,
)

__all__ = ["RunOutcome", "StudyResult", "run_study", "evaluate_run", "front_axle_adhesion",
           "replay_adhesion"]


@dataclass
class RunOutcome:
    """One (case, steering) run: the result, its reference yaw rate and metrics.

    ``reference_yaw_rate`` is the study's yardstick (the reference model of the driver's
    steering bounded by the *true* adhesion, the same for every system of a case);
    ``true_adhesion`` the simulator's friction under the front axle; ``reference_adhesion``
    the adhesion the AFS's own reference model used (replayed from the logged signals; None
    for conventional steering) and ``saturated`` where the estimate read the tires as
    saturated.
    """

    case: object
    steering: str
    result: object
    reference_yaw_rate: np.ndarray
    lateral_deviation: np.ndarray
    metrics: dict
    path: object
    track: object
    wall_time: float = 0.0
    adhesion_input: str = "none"
    true_adhesion: np.ndarray | None = None
    reference_adhesion: np.ndarray | None = None
    saturated: np.ndarray | None = None


@dataclass
class StudyResult:
    """All runs of a study with the summary and improvement tables (pandas)."""

    study: object
    runs: list
    summary: object
    improvement: object
    wall_time: float
    interrupted: bool = False  # Ctrl-C stopped the study: ``runs`` holds the finished ones

    def runs_of(self, case_name: str) -> list:
        """The runs of one case (one per steering system)."""
        return [r for r in self.runs if r.case.name == case_name]

    @property
    def units(self) -> dict:
        """The unit of every column of the summary and improvement tables."""
        out = {c: METRIC_UNITS.get(c, "-") for c in self.summary.columns}
        for c in self.improvement.columns:
            out[c] = "%" if c.endswith("_reduction") else "-"
        return out


def front_axle_adhesion(study, case, result) -> np.ndarray:
    """Adhesion factor under the front axle along a run (mean of the two front wheels).

    The result's ``mu_front`` column when it has one, else the case's friction map at the
    front wheel positions from ``x``, ``y`` and ``heading``.
    """
    if "mu_front" in result:
        return result.array("mu_front")
    if case.friction is None:
        return np.ones(len(result))
    from ..road.friction import friction_from_dict

    fmap = friction_from_dict(case.friction)
    car = study.vehicle
    x, y, psi = result.array("x"), result.array("y"), result.array("heading")
    xf = x + car.a * np.cos(psi)
    yf = y + car.a * np.sin(psi)
    half = 0.5 * car.front.track
    left = fmap.mu(xf - half * np.sin(psi), yf + half * np.cos(psi))
    right = fmap.mu(xf + half * np.sin(psi), yf - half * np.cos(psi))
    return 0.5 * (np.asarray(left, float) + np.asarray(right, float))


def _column(result, name, default):
    return result.array(name) if name in result else default


def replay_adhesion(study, case, system, result, mu_true):
    """``(mu, saturated)``: the adhesion the AFS reference model used along a run (replayed by
    :meth:`vehdyn.control.SteeringSystem.replay_adhesion` from the logged signals)."""
    n = len(result)
    ratio = float(study.vehicle.steering.ratio)
    sw = result.array("steering_wheel_angle")
    delta = _column(result, "steer_front",
                    _column(result, "road_wheel_angle", sw / ratio + result.array("afs_angle")))
    speed = _column(result, "speed", np.full(n, case.speed))
    return system.replay_adhesion(study.vehicle, result.time, delta, result.array("yaw_rate"),
                                  _column(result, "longitudinal_acceleration", np.zeros(n)),
                                  result.array("lateral_acceleration"), speed, mu_true)


def evaluate_run(study, case, system, result, wall_time=0.0) -> RunOutcome:
    """Metrics of one run against the reference model of the driver's own steering.

    The yardstick ``r_ref`` is bounded by the *true* adhesion under the front axle for every
    system (the evaluation may know what the simulator knows; the controllers may not).
    """
    p = system.reference_parameters(study.vehicle)
    mu = np.asarray(front_axle_adhesion(study, case, result), dtype=float)
    speed = result.array("speed") if "speed" in result else np.full(len(result), case.speed)
    r_ref = study.reference.yaw_rate(result.time, result.array("steering_wheel_angle") / p["ratio"],
                                     speed, mu, p["wheelbase"], p["understeer_gradient"],
                                     study.sample_time)
    path, track = study.track(case)
    metrics = run_metrics(result, path, r_ref, None if track is None else track.cones,
                          study.body() if track is not None else None)
    mu_ref = sat = None
    metrics["min_true_adhesion"] = float(np.min(mu)) if mu.size else float("nan")
    metrics["min_reference_adhesion"] = float("nan")
    metrics["saturated_time"] = float("nan")
    if system.afs is not None:
        mu_ref, sat = replay_adhesion(study, case, system, result, mu)
        metrics["min_reference_adhesion"] = float(np.min(mu_ref))
        if system.adhesion_input == "estimate":
            metrics["saturated_time"] = float(np.sum(sat[:-1] * np.diff(result.time)))
    return RunOutcome(case=case, steering=system.name, result=result, reference_yaw_rate=r_ref,
                      lateral_deviation=lateral_deviation(result, path), metrics=metrics,
                      path=path, track=track, wall_time=wall_time,
                      adhesion_input=system.adhesion_input, true_adhesion=mu,
                      reference_adhesion=mu_ref, saturated=sat)


def run_study(study, simulator=None, progress=None) -> StudyResult:
    """Run every case of ``study`` with every steering system.

    Parameters
    ----------
    study : Study
    simulator : callable ``(study, case, system) -> SimResult``, optional
        The vehicle model; default the 14-dof full vehicle
        (:func:`vehdyn.study.full_vehicle_case.simulate_case`).
    progress : callable ``(done, total, label)``, optional
        Called after each run (the CLI's progress bar).

    A run that the model stops with :class:`vehdyn.SimulationError` (a spin-out, a rollover)
    is kept with its partial result; its ``status`` says why and when; a run that spun out or
    lifted a wheel without being stopped says so too (:func:`vehdyn.study.metrics.
    validity_status`); ``ok`` otherwise.

    A :class:`KeyboardInterrupt` (Ctrl-C) stops the study after the run under way: the
    result holds the runs that finished and ``interrupted`` is True; with no finished run the
    interrupt propagates.
    """
    import pandas as pd

    from .definition import Study

    if not isinstance(study, Study):
        raise ParameterError("study", type(study).__name__,
                             "a vehdyn.study.Study (see vehdyn.study.load_study)")
    for name, fn in (("simulator", simulator), ("progress", progress)):
        if fn is not None and not callable(fn):
            raise ParameterError(name, fn, "None or a callable")
    if simulator is None:
        from .full_vehicle_case import simulate_case as simulator
    t0 = _time.perf_counter()
    runs = []
    total = len(study.cases) * len(study.steering)
    interrupted = False
    try:
        for case in study.cases:
            for steering in study.steering:
                runs.append(_run_one(study, case, steering, simulator))
                if progress is not None:
                    progress(len(runs), total, f"{case.name} / {steering}")
    except KeyboardInterrupt:
        if not runs:
            raise
        interrupted = True  # keep what finished (the run under way is dropped whole)
    rows = [{"case": r.case.name, "steering": r.steering, "adhesion_input": r.adhesion_input,
             **r.metrics} for r in runs]
    summary = pd.DataFrame(rows)
    return StudyResult(study=study, runs=runs, summary=summary,
                       improvement=improvement_table(summary),
                       wall_time=_time.perf_counter() - t0, interrupted=interrupted)


def _run_one(study, case, steering, simulator) -> RunOutcome:
    system = study.system(case, steering)
    t1 = _time.perf_counter()
    status = "ok"
    try:
        res = simulator(study, case, system)
    except SimulationError as exc:
        # the model left its validity (spin-out, rollover...): keep the partial run
        if exc.result is None or len(exc.result) < 2:
            raise
        res = exc.result
        status = f"stopped: {exc.reason} at {exc.time:.2f} s"
    if status == "ok":
        status = validity_status(res)
    run = evaluate_run(study, case, system, res, _time.perf_counter() - t1)
    run.metrics["status"] = status
    return run
