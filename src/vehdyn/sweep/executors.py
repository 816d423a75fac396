"""Executors: where the chunks of a sweep run.

- ``local``: threads of this process, each evaluating whole chunks with a single-threaded
  compiled batch (``numba.set_num_threads(1)`` is per thread), so that one thread's Python
  set-up of a chunk overlaps the other threads' compiled loops (which release the GIL).
- ``dask``: tasks of a Dask distributed cluster (an address, or a LocalCluster of worker
  processes started here), one task per chunk with the plan broadcast to the workers once.
  A chunk whose worker dies is run again on another worker (the scheduler reassigns the
  tasks of a lost worker; ``retries`` re-runs a task that raised); nothing of a finished chunk
  is lost because results come back per chunk and are placed by run index.

Both call :func:`vehdyn.sweep.engine.evaluate_chunk`, so that for the same plan the results
are identical bit for bit.
"""

from __future__ import annotations

import math
import sys
import threading
import time as _time
import uuid
from concurrent.futures import ThreadPoolExecutor, as_completed

from ..errors import ParameterError
from .engine import evaluate_chunk

__all__ = ["chunk_bounds", "auto_chunk_size", "run_local", "run_dask", "ProgressBar",
           "EXECUTORS"]

EXECUTORS = ("local", "dask")

#: Conservative compiled throughput of one core [simulated s per wall s] used to size chunks.
_RATE_PER_CORE = 3000.0


def auto_chunk_size(n_runs: int, run_duration: float, workers: int, *,
                    target_seconds: float = 2.0, max_rows: int = 2_000_000,
                    rows_per_run: int = 1001) -> int:
    """Runs per chunk: about ``target_seconds`` of compiled work per task (so that a task's
    scheduling costs, a few ms, stay under 5 % of it), at least 4 chunks per worker when the
    sweep is large enough, and at most ``max_rows`` output rows in memory per chunk."""
    per_run = max(run_duration, 1e-3) / _RATE_PER_CORE
    by_time = max(1, int(target_seconds / per_run))
    by_balance = max(1, math.ceil(n_runs / (4 * max(workers, 1))))
    by_memory = max(1, max_rows // max(rows_per_run, 1))
    return int(max(1, min(by_time, by_balance, by_memory, 4096)))


def chunk_bounds(n_runs: int, chunk: int) -> list[tuple[int, int]]:
    """``[(start, stop), ...]`` covering ``range(n_runs)`` in chunks of ``chunk`` runs."""
    return [(s, min(n_runs, s + chunk)) for s in range(0, n_runs, chunk)]


class ProgressBar:
    """A text progress bar on stderr (runs done, rate, time left); ``enabled=False`` is quiet.

    ``callback(done, total)`` may replace the bar (the CLI passes typer's)."""

    def __init__(self, total: int, enabled: bool = True, callback=None, stream=None):
        self.total = int(total)
        self.done = 0
        self.t0 = _time.perf_counter()
        self.enabled = enabled
        self.callback = callback
        self.stream = stream or sys.stderr
        self._last = 0.0
        self._lock = threading.Lock()

    def update(self, n: int) -> None:
        with self._lock:
            self.done += n
            if self.callback is not None:
                self.callback(self.done, self.total)
                return
            if not self.enabled:
                return
            now = _time.perf_counter()
            if now - self._last < 0.2 and self.done < self.total:
                return
            self._last = now
            el = now - self.t0
            frac = self.done / max(self.total, 1)
            left = el / frac - el if frac > 0 else 0.0
            bar = "#" * int(30 * frac)
            self.stream.write(f"\r[{bar:30s}] {self.done}/{self.total} runs "
                              f"{self.done / max(el, 1e-9):.0f} runs/s, {left:.0f} s left ")
            if self.done >= self.total:
                self.stream.write("\n")
            self.stream.flush()


def _local_worker(plan, bounds, threads: int):
    import numba

    numba.set_num_threads(threads)  # per thread: this thread's batches use `threads` cores
    return evaluate_chunk(plan, *bounds)


def run_local(plan, chunks, *, workers: int | None = None, threads: int | None = None,
              progress: ProgressBar | None = None):
    """Evaluate the chunks on ``workers`` threads of this process (default: all the cores
    numba uses), each batch on ``threads`` compiled threads (default: the cores over the
    workers); yields ChunkResults as they finish."""
    import numba

    n_cores = numba.config.NUMBA_NUM_THREADS
    if workers is None:
        workers = n_cores
    if isinstance(workers, bool) or not isinstance(workers, int) or workers < 1:
        raise ParameterError("workers", workers, "must be an integer >= 1")
    workers = min(workers, max(1, len(chunks)))
    per = max(1, n_cores // workers) if threads is None else threads
    if isinstance(per, bool) or not isinstance(per, int) or not 1 <= per <= n_cores:
        raise ParameterError("threads", threads, f"must be an integer in [1, {n_cores}]")
    if workers == 1:
        for b in chunks:
            r = _local_worker(plan, b, per)
            if progress is not None:
                progress.update(r.stop - r.start)
            yield r
        return
    with ThreadPoolExecutor(max_workers=workers, thread_name_prefix="vehdyn-sweep") as pool:
        futs = [pool.submit(_local_worker, plan, b, per) for b in chunks]
        for f in as_completed(futs):
            r = f.result()
            if progress is not None:
                progress.update(r.stop - r.start)
            yield r


def _dask_chunk(plan, start: int, stop: int, threads: int):
    import numba

    numba.set_num_threads(max(1, min(threads, numba.config.NUMBA_NUM_THREADS)))
    return evaluate_chunk(plan, start, stop)


def local_cluster(n_workers: int = 2):
    """A Dask LocalCluster of ``n_workers`` worker processes with one thread each, on this
    machine only (no dashboard)."""
    try:
        from distributed import LocalCluster
    except ImportError:
        raise ParameterError("executor", "dask", "needs dask[distributed]: pip install "
                             "'vehdyn[sweep]'") from None
    return LocalCluster(n_workers=n_workers, threads_per_worker=1, processes=True,
                        dashboard_address=None, host="127.0.0.1",
                        env={"NUMBA_NUM_THREADS": "1", "OMP_NUM_THREADS": "1"})


def run_dask(plan, chunks, *, scheduler=None, client=None, n_workers: int = 2,
             retries: int = 3, progress: ProgressBar | None = None, info: dict | None = None):
    """Evaluate the chunks as tasks of a Dask cluster; yields ChunkResults as they finish.

    ``client`` an existing ``distributed.Client``; else ``scheduler`` an address
    (``tcp://host:8786``) or None for a LocalCluster of ``n_workers`` processes started
    (and stopped) here. ``info`` (a dict) receives the cluster's set-up time and worker count.
    """
    try:
        from distributed import Client, as_completed
    except ImportError:
        raise ParameterError("executor", "dask", "needs dask[distributed]: pip install "
                             "'vehdyn[sweep]'") from None
    t0 = _time.perf_counter()
    own_cluster = own_client = None
    if client is None:
        if scheduler is None:
            own_cluster = local_cluster(n_workers)
            client = own_client = Client(own_cluster)
        else:
            if not isinstance(scheduler, str) or not scheduler:
                raise ParameterError("scheduler", scheduler, "an address such as "
                                     "tcp://127.0.0.1:8786, or None for a LocalCluster")
            try:
                client = own_client = Client(scheduler, timeout="20s")
            except OSError as exc:
                raise ParameterError("scheduler", scheduler, f"cannot be reached ({exc})") from None
    try:
        nthreads = client.nthreads()
        if info is not None:
            info["setup_time"] = _time.perf_counter() - t0
            info["workers"] = len(nthreads)
        threads = max(1, min(nthreads.values())) if nthreads else 1
        [plan_f] = client.scatter([plan], broadcast=True, hash=False)
        tag = uuid.uuid4().hex[:12]
        futs = [client.submit(_dask_chunk, plan_f, s, e, threads, retries=retries, pure=False,
                              key=f"vehdyn-sweep-{tag}-{s}-{e}")
                for s, e in chunks]
        for f in as_completed(futs):
            r = f.result()
            f.release()
            if progress is not None:
                progress.update(r.stop - r.start)
            yield r
    finally:
        if own_client is not None:
            own_client.close()
        if own_cluster is not None:
            own_cluster.close()
