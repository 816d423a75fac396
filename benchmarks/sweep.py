"""Sweep benchmark: vehicle-seconds per second of ``vehdyn.sweep`` on 1 and 2 cores and on a
Dask LocalCluster, the Dask overhead against local, and the scaling from 10^3 to 10^5 runs
(sweep level, chunked) beside the whole-batch ``simulate_many`` (all runs at once).

The sweep is a Monte Carlo of the default study's side-wind case (mass, CG position, tire
cornering stiffness, gust speed, road adhesion; conventional steering and AFS-PID), semi-
implicit Euler at 1 ms, output every 10 ms, Dugoff tires. Each scaling point runs in a fresh
process so that its peak memory (max RSS) is its own. Every figure is printed with the load
average: on a shared machine the wall-clock figures are "under load".

Run: ``.venv/bin/python benchmarks/sweep.py [--quick]``
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import subprocess
import sys
import time

DURATION = 5.0


def _factors(road_map: bool):
    """The Monte Carlo's factors; the adhesion as the road's friction map (one map per run,
    so batches of the two steering systems of a sample) or as the tires' peak friction (the
    whole chunk in one batch; the tire forces are the same, only the AFS reference model's
    measured adhesion differs)."""
    from vehdyn.sweep import LogNormal, Normal, TruncatedNormal, Uniform

    f = {"steering": ["conventional", "afs-pid"],
         "vehicle.mass": Normal(1500.0, 75.0), "vehicle.cg_shift": Uniform(-0.1, 0.1),
         "vehicle.tire.cornering_stiffness": LogNormal(50e3, 5e3),
         "wind.gust_speed": TruncatedNormal(20.0, 3.0, 10.0, 30.0)}
    f["friction.base" if road_map else "vehicle.tire.mu"] = Uniform(0.5, 1.0)
    return f


def _sweep(n_samples: int, duration: float = DURATION, road_map: bool = False):
    from vehdyn.sweep import StudyCase, Sweep

    return Sweep(StudyCase("default", "crosswind-dry-hold"), _factors(road_map),
                 design="monte-carlo",
                 n=n_samples, seed=1, metrics=("peak_lateral_deviation", "peak:yaw_rate",
                                               "rms:roll"),
                 set={"integrator": "semi_implicit_euler", "duration": duration})


def _load() -> str:
    return f"load {os.getloadavg()[0]:.2f}"


def _cpu() -> float:
    """CPU seconds of this process (all threads): less disturbed by a busy machine than the
    wall clock."""
    r = resource.getrusage(resource.RUSAGE_SELF)
    return r.ru_utime + r.ru_stime


def _rss_mb() -> float:
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0


def point(kind: str, n_runs: int, duration: float) -> dict:
    """One measurement in this (fresh) process: ``sweep`` (chunked) or ``batch`` (one
    simulate_many call with all runs)."""
    import vehdyn as vd
    from vehdyn.full_vehicle import simulate_many
    from vehdyn.sweep.engine import build_run

    sw = _sweep(max(1, n_runs // 2), duration)
    vd.sweep.run_sweep(_sweep(4, duration))  # compile / load the caches, start the threads
    rss0 = _rss_mb()
    c0 = _cpu()
    if kind == "sweep":
        t0 = time.perf_counter()
        ds = vd.sweep.run_sweep(sw)
        wall = time.perf_counter() - t0
        return {"kind": kind, "runs": int(ds.attrs["n_runs"]), "wall": wall,
                "cpu_ms_per_run": 1e3 * (_cpu() - c0) / int(ds.attrs["n_runs"]),
                "vs_per_s": ds.attrs["simulated_time"] / ds.attrs["run_time"],
                "compiled_vs_per_s": ds.attrs["simulated_time"] / ds.attrs[
                    "batch_compiled_time"] * min(2, os.cpu_count() or 1),
                "chunk": ds.attrs["chunk_size"], "rss_mb": _rss_mb(), "rss0_mb": rss0,
                "load": os.getloadavg()[0]}
    design, plan = sw.plan()
    t0 = time.perf_counter()
    runs = [build_run(plan, k) for k in range(design.n_runs)]
    t1 = time.perf_counter()
    res = simulate_many([r[0] for r in runs], controllers=[r[1] for r in runs],
                        columns=plan.columns)
    t2 = time.perf_counter()
    out_mb = sum(a.nbytes for a in res.data.values()) / 2**20
    return {"kind": kind, "runs": design.n_runs, "wall": t2 - t0,
            "cpu_ms_per_run": 1e3 * (_cpu() - c0) / design.n_runs,
            "vs_per_s": design.n_runs * duration / (t2 - t0),
            "compiled_vs_per_s": design.n_runs * duration / res.wall_time,
            "setup_ms_per_run": 1e3 * (t2 - t1 - res.wall_time) / design.n_runs,
            "build_ms_per_run": 1e3 * (t1 - t0) / design.n_runs, "output_mb": out_mb,
            "rss_mb": _rss_mb(), "rss0_mb": rss0, "load": os.getloadavg()[0]}


def _subprocess(kind, n, duration):
    r = subprocess.run([sys.executable, __file__, "--point", kind, str(n), str(duration)],
                       capture_output=True, text=True, check=True)
    return json.loads(r.stdout.strip().splitlines()[-1])


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="smaller sweeps (a look, not figures)")
    ap.add_argument("--point", nargs=3, help=argparse.SUPPRESS)
    args = ap.parse_args()
    if args.point:
        print(json.dumps(point(args.point[0], int(args.point[1]), float(args.point[2]))))
        return
    import numba

    import vehdyn as vd

    n_samples = 500 if args.quick else 2000
    print(f"vehdyn sweep benchmark: crosswind Monte Carlo, {DURATION:g} s runs, semi-implicit "
          f"Euler 1 ms, numba {numba.__version__}, {os.cpu_count()} cpus")
    from distributed import Client

    vd.sweep.run_sweep(_sweep(4))  # compile / load the caches
    vd.sweep.run_sweep(_sweep(4, road_map=True))
    sw = _sweep(n_samples)
    local = {}
    for workers in (1, 2):
        c0 = _cpu()
        ds = vd.sweep.run_sweep(sw, workers=workers)
        cpu = 1e3 * (_cpu() - c0) / ds.attrs["n_runs"]
        local[workers] = ds
        print(f"  local, {workers} core{'s' if workers > 1 else ' '} ({workers} thread"
              f"{'s' if workers > 1 else ''}): {ds.attrs['n_runs']} runs in "
              f"{ds.attrs['run_time']:6.2f} s = "
              f"{ds.attrs['simulated_time'] / ds.attrs['run_time']:6.0f} vehicle-s per s "
              f"(chunks of {ds.attrs['chunk_size']}); {cpu:.2f} CPU-ms per run; {_load()}")
    ds = vd.sweep.run_sweep(_sweep(n_samples, road_map=True), workers=2)
    print(f"  local, 2 cores, adhesion as a road friction map per run (batches of 2 runs): "
          f"{ds.attrs['simulated_time'] / ds.attrs['run_time']:6.0f} vehicle-s per s; "
          f"{_load()}")
    t0 = time.perf_counter()
    cluster = vd.sweep.local_cluster(2)
    client = Client(cluster)
    vd.sweep.run_sweep(_sweep(4), "dask", client=client)  # workers import and load caches
    t_start = time.perf_counter() - t0
    try:
        ds = vd.sweep.run_sweep(sw, "dask", client=client)
    finally:
        client.close()
        cluster.close()
    t_local = local[2].attrs["run_time"]
    t_dask = ds.attrs["run_time"]
    busy = ds.attrs["chunk_time"] / max(ds.attrs["workers"], 1)
    print(f"  dask LocalCluster, 2 worker processes: {ds.attrs['n_runs']} runs in "
          f"{t_dask:6.2f} s (after {t_start:.1f} s to start the cluster and load the workers) "
          f"= {ds.attrs['simulated_time'] / t_dask:6.0f} vehicle-s per s ({ds.attrs['chunks']} "
          f"tasks of {ds.attrs['chunk_size']} runs); {_load()}")
    print(f"  Dask overhead against local (2 cores): {100 * (t_dask / t_local - 1):+.1f} % "
          f"of the wall time; scheduling and transfer (wall minus the workers' busy time): "
          f"{100 * max(t_dask - busy, 0.0) / t_dask:.1f} %")
    same = all((local[2][v].values == ds[v].values).all() or
               ((local[2][v].isnull() == ds[v].isnull()).all()) for v in ds.data_vars)
    print(f"  dask results equal to local bit for bit: {same}")
    print("scaling, 2 s runs (fresh process per point; sweep = chunks reduced at once, batch = one "
          "simulate_many with every run):")
    sizes = [1000, 10000] if args.quick else [1000, 10000, 100000]
    for n in sizes:
        for kind in ("sweep", "batch"):
            r = _subprocess(kind, n, 2.0)
            extra = (f"; Python set-up {r['build_ms_per_run'] + r['setup_ms_per_run']:.2f} "
                     f"ms/run, output array {r['output_mb']:.0f} MB") if kind == "batch" \
                else f"; chunks of {r['chunk']}"
            print(f"  {kind:6s} {r['runs']:7d} runs: {r['vs_per_s']:6.0f} vehicle-s per s "
                  f"(compiled part {r['compiled_vs_per_s']:6.0f}); max RSS "
                  f"{r['rss_mb']:6.0f} MB (+{r['rss_mb'] - r['rss0_mb']:.0f} MB for the "
                  f"runs); {r['cpu_ms_per_run']:.2f} CPU-ms per run{extra}; "
                  f"load {r['load']:.2f}")


if __name__ == "__main__":
    main()
