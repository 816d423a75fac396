"""Full-vehicle (14 dof) benchmark: real-time factor of one run and batch throughput.

Prints, after compilation, the real-time factor of a 10 s open-loop lane change at 80 km/h
(1 ms steps) for RK4 and for semi-implicit Euler on one core (``numba.set_num_threads(1)``),
with output every 10 ms and without output (one row at the start), best of at least N
repeats and at least ``--min-seconds`` of them; the
same at 2 ms steps with the accuracy cost; and the throughput of a batch of 1 000 runs with
varied parameters (mass, cornering stiffness, speed) on all cores through
``vehdyn.full_vehicle.simulate_many`` for each integrator. Every figure is printed with
``os.getloadavg()`` (1-minute load average), since other processes on the machine slow the
wall-clock figures down.

Goals (issue 6): RK4 >= 1000x, semi-implicit Euler >= 2000x (with output), batch >= 10 000
vehicle-seconds per wall-clock second. Issue 11: semi-implicit Euler >= 4500x and RK4
>= 1300x with Dugoff tires; with the shipped MF 6.1 .tir file on all wheels >= 1500x and
>= 500x (each tire model's figure is printed).

Peer figures (uwsbel low-fidelity-dynamic-models, C++, TMeasy tires, semi-implicit Euler at
1 ms, 24 dof): ~2000x real time without output, ~1000-1350x with output every 10 ms.

Run: ``.venv/bin/python benchmarks/full_vehicle.py [--runs 1000]``
"""

from __future__ import annotations

import argparse
import math
import os
import time

import numba
import numpy as np

import vehdyn as vd
from vehdyn.full_vehicle import Scenario, simulate, simulate_many
from vehdyn.full_vehicle import layout as L
from vehdyn.full_vehicle.loop import integrate
from vehdyn.full_vehicle.model import _setup
from vehdyn.maneuvers import lane_change
from vehdyn.tires.magic_formula import example_tir_path

#: Each single-run figure is the best over at least this many seconds of repeats (and at
#: least ``--repeats`` of them): 15 repeats of 4 ms were too short on this 2-vCPU machine,
#: whose figures varied by up to 2x between such samples (``--min-seconds``).
MIN_SECONDS = 5.0

#: The tire models a vehicle file can name, as the benchmark car gets them on all four wheels.
TIRE_MODELS = ("dugoff", "linear", "mf87", "brush", "tir")


def tire_vehicle(model: str = "dugoff"):
    """thesis-sedan with ``model`` tires on both axles (the shipped MF 6.1 file for "tir")."""
    car = vd.load_vehicle("thesis-sedan")
    if model == "dugoff":
        return car
    kw = {"model": model}
    if model == "tir":
        kw["tir_file"] = str(example_tir_path())
    return car.with_tires(car.front.tire.replace(**kw), car.rear.tire.replace(**kw))


def base_scenario(integrator: str, dt: float = 1e-3, vehicle="thesis-sedan") -> Scenario:
    return Scenario(vehicle=vehicle, duration=10.0, dt=dt, output_interval=0.01,
                    speed=80 / 3.6, target_speed=80 / 3.6, integrator=integrator,
                    steering=lane_change(math.radians(40), 3.0, 1.0))


def _load() -> str:
    return f"load {os.getloadavg()[0]:.2f}"


def single_run(integrator: str, repeats: int = 15, dt: float = 1e-3,
               output: bool = True, vehicle="thesis-sedan") -> tuple[float, float]:
    """Best wall time of the compiled loop alone and of the whole ``simulate`` call [s].

    ``output=False`` writes only the first row (no decimated output)."""
    scn = base_scenario(integrator, dt, vehicle)
    simulate(scn)  # compile / load the cache
    run = _setup(scn)
    args = run.loop_args()[:-2]
    cmem, x0, method = run.controller_memory, run.x0, run.method
    every = scn.output_every if output else scn.n_steps + 1
    out = np.zeros((scn.n_steps // scn.output_every + 2, L.N_OUT_COLS))
    best_loop = best_total = math.inf
    # at least ``repeats`` repeats and at least MIN_SECONDS of them: on a shared machine a
    # neighbour's burst lasts longer than a few repeats of a few milliseconds
    t_stop = time.perf_counter() + MIN_SECONDS
    k = 0
    while k < repeats or time.perf_counter() < t_stop:
        k += 1
        t0 = time.perf_counter()
        integrate(*args, cmem.copy(), x0, scn.dt,
                  scn.n_steps, every, method, out, True)
        best_loop = min(best_loop, time.perf_counter() - t0)
        t0 = time.perf_counter()
        simulate(scn)
        best_total = min(best_total, time.perf_counter() - t0)
    return best_loop, best_total


def batch(n_runs: int, integrator: str, dt: float = 1e-3,
          repeats: int = 5) -> tuple[float, float, int]:
    """Wall time of the compiled batch and of the whole call, and the number of failed runs."""
    rng = np.random.default_rng(1)
    car = vd.load_vehicle("thesis-sedan")
    base = base_scenario(integrator, dt)
    scns = []
    for _ in range(n_runs):
        m = car.mass * rng.uniform(0.9, 1.1)
        kf, kr = rng.uniform(0.8, 1.2, 2)
        v = car.replace(
            mass=m, yaw_inertia=car.yaw_inertia * m / car.mass,
            front=car.front.replace(tire=car.front.tire.replace(
                cornering_stiffness=car.front.tire.cornering_stiffness * kf)),
            rear=car.rear.replace(tire=car.rear.tire.replace(
                cornering_stiffness=car.rear.tire.cornering_stiffness * kr)),
        )
        u = rng.uniform(60, 110) / 3.6
        scns.append(base.replace(vehicle=v, speed=u, target_speed=u))
    simulate_many(scns[:4])  # compile / load the cache
    wall = total = math.inf
    # best of a few: the first parallel call also starts the threads, and on a shared or
    # virtual machine a neighbour's burst can slow one repetition by 10-20 %
    for _ in range(repeats):
        t0 = time.perf_counter()
        res = simulate_many(scns)
        total = min(total, time.perf_counter() - t0)
        wall = min(wall, res.wall_time)
    return wall, total, int(np.count_nonzero(res.status))


def main() -> None:
    global MIN_SECONDS
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=1000)
    ap.add_argument("--repeats", type=int, default=15)
    ap.add_argument("--min-seconds", type=float, default=MIN_SECONDS)
    args = ap.parse_args()
    MIN_SECONDS = args.min_seconds
    sim_t = 10.0
    n_threads = numba.config.NUMBA_NUM_THREADS
    print(f"vehdyn full vehicle (14 dof + 8 transient slips), numba {numba.__version__}, "
          f"{n_threads} threads, {os.cpu_count()} cpus")
    numba.set_num_threads(1)
    print(f"single 10 s lane change, 1 ms steps, one core, best of {args.repeats}:")
    for integ in ("rk4", "semi_implicit_euler"):
        for output in (True, False):
            loop, total = single_run(integ, args.repeats, output=output)
            label = "output every 10 ms" if output else "no output        "
            print(f"  {integ:20s} {label} compiled loop {loop * 1e3:7.2f} ms = "
                  f"{sim_t / loop:6.0f}x real time; whole simulate() {sim_t / total:6.0f}x; "
                  f"{_load()}")
    print("each tire model on all four wheels (output every 10 ms, one core, best of "
          f"{max(3, args.repeats // 3)}):")
    for model in TIRE_MODELS:
        car = tire_vehicle(model)
        figs = []
        for integ in ("semi_implicit_euler", "rk4"):
            loop, total = single_run(integ, max(3, args.repeats // 3), vehicle=car)
            figs.append(f"{integ} {sim_t / loop:6.0f}x (simulate() {sim_t / total:6.0f}x)")
        print(f"  {model:7s} " + "; ".join(figs) + f"; {_load()}")
    print("the same at 2 ms steps (accuracy: peak lateral acceleration against RK4 at 1 ms):")
    ref = np.max(np.abs(simulate(base_scenario("rk4"))["lateral_acceleration"]))
    for integ in ("rk4", "semi_implicit_euler"):
        loop, total = single_run(integ, args.repeats, dt=2e-3)
        a = np.max(np.abs(simulate(base_scenario(integ, 2e-3))["lateral_acceleration"]))
        print(f"  {integ:20s} compiled loop {loop * 1e3:7.2f} ms = {sim_t / loop:7.0f}x real time;"
              f" peak a_y deviation {100 * (a / ref - 1):+.3f} %; {_load()}")
    numba.set_num_threads(n_threads)
    for integ in ("semi_implicit_euler", "rk4"):
        wall, total, failed = batch(args.runs, integ)
        veh_s = args.runs * sim_t
        print(f"batch of {args.runs} runs ({integ}, 1 ms, output every 10 ms), {n_threads} "
              f"threads, best of 5: compiled batch {wall:6.2f} s = "
              f"{veh_s / wall:6.0f} vehicle-s per s; "
              f"with Python set-up {veh_s / total:6.0f} vehicle-s per s; {failed} stopped by "
              f"limits; {_load()}")


if __name__ == "__main__":
    main()
