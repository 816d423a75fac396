"""Run a sweep: plan the runs, cut them into chunks, evaluate the chunks on an executor and
assemble the Dataset."""

from __future__ import annotations

import time as _time

from .. import __version__
from ..errors import ParameterError
from .definition import Sweep
from .executors import EXECUTORS, ProgressBar, auto_chunk_size, chunk_bounds, run_dask, run_local
from .results import assemble

__all__ = ["run", "run_sweep"]


def run_sweep(sweep: Sweep, executor: str = "local", scheduler=None, *, client=None,
              workers: int | None = None, threads: int | None = None,
              chunk_size: int | None = None, progress=False, retries: int = 3):
    """Run a :class:`Sweep`; returns its xarray Dataset (see :mod:`vehdyn.sweep.results`).

    ``executor`` ``"local"`` (``workers`` threads, default all cores, each batch on
    ``threads`` compiled threads, default the cores over the workers) or ``"dask"`` (a
    ``client``, a ``scheduler`` address, or a LocalCluster of ``workers`` (default 2) worker
    processes started and stopped here). ``chunk_size`` runs per task (default: about 2 s of
    compiled work, at least 4 tasks per worker). ``progress`` True prints a bar on stderr,
    or a callable ``(done, total)``.
    """
    if not isinstance(sweep, Sweep):
        raise ParameterError("sweep", type(sweep).__name__, "a vehdyn.sweep.Sweep "
                             "(vehdyn.sweep.load_sweep reads a file)")
    if executor not in EXECUTORS:
        raise ParameterError("executor", executor, f"must be one of {', '.join(EXECUTORS)}")
    if executor == "local" and (scheduler is not None or client is not None):
        raise ParameterError("scheduler", scheduler, "is for executor = 'dask'")
    t0 = _time.perf_counter()
    design, plan = sweep.plan()
    scn = plan.base.scenario
    n_workers = workers if workers is not None else (2 if executor == "dask" else None)
    if chunk_size is None:
        chunk_size = sweep.chunk_size
    if chunk_size is None:
        import numba

        w = n_workers or numba.config.NUMBA_NUM_THREADS
        rows = int(round(scn.duration / scn.output_interval)) + 1
        chunk_size = auto_chunk_size(design.n_runs, scn.duration, w,
                                     target_seconds=2.0 if executor == "dask" else 0.5,
                                     rows_per_run=rows * max(1, len(plan.columns)) // 8 + 1)
    if isinstance(chunk_size, bool) or not isinstance(chunk_size, int) or chunk_size < 1:
        raise ParameterError("chunk_size", chunk_size, "must be an integer >= 1")
    chunks = chunk_bounds(design.n_runs, chunk_size)
    cb = progress if callable(progress) else None
    bar = ProgressBar(design.n_runs, enabled=bool(progress), callback=cb)
    info: dict = {}
    t1 = _time.perf_counter()
    if executor == "local":
        parts = list(run_local(plan, chunks, workers=n_workers, threads=threads, progress=bar))
    else:
        parts = list(run_dask(plan, chunks, scheduler=scheduler, client=client,
                              n_workers=n_workers or 2, retries=retries, progress=bar,
                              info=info))
    t2 = _time.perf_counter()
    sim_time = sum(float(r.compiled_time) for r in parts)
    attrs = {
        "name": sweep.name, "description": sweep.description, "design": design.kind,
        "seed": int(sweep.seed), "n": sweep.n, "n_runs": design.n_runs,
        "factors": {k: (v.describe() if hasattr(v, "describe") else list(v))
                    for k, v in sweep.factors.items()},
        "fixed": dict(sweep.set), "metrics": [m.name for m in plan.metrics],
        "base": plan.base.label, "base_description": plan.base.description,
        "controller_design": plan.controller_design, "executor": executor,
        "workers": info.get("workers", n_workers or 0), "chunk_size": chunk_size,
        "chunks": len(chunks), "wall_time": t2 - t0, "run_time": t2 - t1,
        "cluster_setup_time": info.get("setup_time"),
        "batch_compiled_time": sim_time,
        "chunk_time": sum(float(r.wall_time) for r in parts),
        "simulated_time": design.n_runs * scn.duration,
        "run_duration": scn.duration, "vehdyn_version": __version__,
        "source": sweep.source,
    }
    return assemble(design, plan, parts, attrs)


def run(base, factors, design: str = "grid", n: int | None = None, seed: int = 0,
        metrics=("final:yaw_rate", "peak:lateral_acceleration", "rms:roll"),
        executor: str = "local", scheduler=None, **kw):
    """Run a sweep over ``factors`` of the ``base`` runs; returns an xarray Dataset.

    Parameters
    ----------
    base : Scenario, str or StudyCase
        A :class:`vehdyn.full_vehicle.Scenario`, a shipped scenario name or a scenario file,
        or a :class:`vehdyn.sweep.StudyCase` (a case of a steering study).
    factors : dict
        Dotted parameter names (``"speed"``, ``"vehicle.mass"``,
        ``"vehicle.front.tire.cornering_stiffness"``, ``"wind.gust_speed"``, ``"steering"``;
        :func:`vehdyn.sweep.parameter_names`) to lists of values (SI) or distributions
        (:class:`~vehdyn.sweep.Normal`, :class:`~vehdyn.sweep.Uniform`, ...).
    design : str
        ``grid``, ``lhs``, ``sobol``, ``monte-carlo`` or ``saltelli``.
    n : int
        Samples of a sampled design.
    seed : int
    metrics : sequence of str
        ``"final:yaw_rate"``, ``"peak:lateral_acceleration"``, ``"rms:roll"``, study metrics
        (``"peak_lateral_deviation"``), ISO metrics (:mod:`vehdyn.sweep.metrics`).
    executor : str
        ``"local"`` or ``"dask"``; ``scheduler`` a Dask address (None: a LocalCluster of 2
        worker processes).
    **kw
        ``keep_histories``, ``set``, ``controller``, ``controller_design``, ``workers``,
        ``threads``,
        ``chunk_size``, ``progress``, ``client``, ``retries``, ``name``, ``description``.
    """
    run_kw = {k: kw.pop(k) for k in ("client", "workers", "threads", "chunk_size", "progress",
                                     "retries") if k in kw}
    try:
        sw = Sweep(base=base, factors=factors, design=design, n=n, seed=seed,
                   metrics=tuple([metrics] if isinstance(metrics, str) else metrics), **kw)
    except TypeError as exc:
        raise ParameterError("run", sorted(kw), f"unknown keyword ({exc})") from None
    return run_sweep(sw, executor, scheduler, **run_kw)
