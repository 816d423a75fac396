"""Performance benchmark (issue 17): WLTC class 3b with the backward energy model and with the
14-dof forward run, plus the compiled acceleration runs.

Prints, after compilation, for the thesis-sedan (petrol) and its electric variant:

- the wall time of one backward-model WLTC run (``cycle_energy`` on a prebuilt car and the
  loaded cycle, 0.1 s resampling; best of N) - goal < 10 ms;
- the real-time factor of the 14-dof model following the WLTC (1800 s at 1 ms steps,
  output every 10 ms; the compiled loop alone and the whole ``forward_run``; best of N) with
  its default integrator (RK4) - goal >= 1000x real time - and, for comparison, with
  semi-implicit Euler (faster, but its largest speed error is printed: it exceeds the
  0.1 m/s that the tests ask of the default);
- the wall time of a 0-100 km/h full-load run (1 ms steps).

Every figure is printed with ``os.getloadavg()`` (1-minute load average): other processes on
the machine slow the wall-clock figures down.

Run: ``.venv/bin/python benchmarks/performance.py [--repeats 5]``
"""

from __future__ import annotations

import argparse
import math
import os
import time

import numba

from vehdyn.params import load_vehicle
from vehdyn.performance import PerformanceCar, accelerate, cycle_energy, cycles, forward_run


def _load() -> str:
    return f"load {os.getloadavg()[0]:.2f}"


def best_of(fn, repeats: int) -> float:
    best = math.inf
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - t0)
    return best


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=5)
    args = ap.parse_args()
    numba.set_num_threads(1)
    wltc = cycles.load("WLTC3b")
    for name in ("thesis-sedan", "thesis-sedan-ev"):
        veh = load_vehicle(name)
        car = PerformanceCar.from_vehicle(veh)
        e = cycle_energy(car, wltc)  # compile / load the cache
        t = best_of(lambda car=car: cycle_energy(car, wltc), 20 * args.repeats)
        extra = (f"{e.electricity_consumption:.2f} kWh/100 km" if e.electric
                 else f"{e.fuel_consumption:.2f} l/100 km")
        print(f"{name}: backward WLTC 3b {t * 1e3:.2f} ms per run (goal < 10 ms), {extra}; "
              f"{_load()}", flush=True)
        accelerate(car, 0.0, 100 / 3.6)
        t = best_of(lambda car=car: accelerate(car, 0.0, 100 / 3.6), 5 * args.repeats)
        t_sim = accelerate(car, 0.0, 100 / 3.6).elapsed
        print(f"{name}: 0-100 km/h run {t * 1e3:.2f} ms ({t_sim:.2f} s simulated); {_load()}",
              flush=True)
        for integ in ("rk4", "semi_implicit_euler"):
            fw = forward_run(veh, wltc, integrator=integ)  # compile / load the cache
            loop = total = math.inf
            for _ in range(max(1, args.repeats // 2)):
                t0 = time.perf_counter()
                fw = forward_run(veh, wltc, integrator=integ)
                total = min(total, time.perf_counter() - t0)
                loop = min(loop, fw.wall_time)
            label = "default, RK4" if integ == "rk4" else "semi-implicit Euler"
            print(f"{name}: 14-dof forward WLTC 3b ({label}): loop {fw.duration / loop:.0f}x "
                  f"real time, whole run {fw.duration / total:.0f}x (goal >= 1000x); tractive "
                  f"energy {fw.traction_energy / 1e6:.3f} MJ vs backward "
                  f"{e.traction_energy / 1e6:.3f} MJ, largest speed error "
                  f"{fw.max_speed_error:.2f} m/s; {_load()}", flush=True)


if __name__ == "__main__":
    main()
