"""Articulated-vehicle benchmarks (issue 12).

* Real-time factor of the nonlinear tractor-semitrailer (compiled RK4 at 1 ms, one core):
  simulated seconds per wall-clock second. Goal: at least 5000. Measured twice: the whole
  ``NonlinearTrain.simulate`` (inputs sampled, the compiled loop, the SimResult assembled) and
  the compiled step loop alone (:func:`vehdyn.articulated.kernel.run_train` with its output
  arrays), with the time per right-hand-side evaluation (4 per RK4 step).
* Time to sweep the eigenvalues of the linear tractor-semitrailer over 10 000 speeds.
  Goal: under 50 ms.

Run: ``.venv/bin/python benchmarks/articulated.py``. Prints the figures and the load average
(the machine is shared: figures measured under load are pessimistic).
"""

from __future__ import annotations

import os
import time

import numpy as np

import vehdyn as vd
from vehdyn.articulated import LinearTrain, NonlinearTrain, load_combination
from vehdyn.articulated import kernel as kn


def best_of(fn, n=5):
    best = np.inf
    for _ in range(n):
        t0 = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - t0)
    return best


def main() -> None:
    print(f"load average before: {os.getloadavg()}")
    steer = vd.maneuvers.sine(np.radians(1.0), 0.4, 1.0, 1.0)
    for name in ("me513-unit-2", "eu-40t-tractor-semitrailer", "a-double"):
        comb = load_combination(name)
        nl = NonlinearTrain(comb)
        nl.simulate(20.0, steer, 0.1, 0.001)  # compile / load the cache
        t_end = 60.0
        s = best_of(lambda nl=nl, t_end=t_end: nl.simulate(20.0, steer, t_end, 0.001), 5)
        _, args = nl._kernel_inputs(20.0, steer, t_end, 0.001, None, "hold", 0.0, None)
        fam = nl.tire_family
        s_loop = best_of(lambda args=args, fam=fam: kn.run_train(*args, fam), 5)
        n_rhs = 4 * args[2]
        n_ax = len(nl.axle_names)
        print(f"NonlinearTrain {name} ({comb.n_units} units, {n_ax} axles), RK4 dt 1 ms, "
              f"{t_end:.0f} s: simulate {s * 1e3:8.1f} ms -> real-time factor {t_end / s:6.0f}; "
              f"step loop {s_loop * 1e3:6.1f} ms -> {t_end / s_loop:6.0f}, "
              f"{s_loop / n_rhs * 1e9:4.0f} ns per rhs (goal >= 5000 for the "
              f"tractor-semitrailer)")
    for name in ("me513-unit-1", "eu-40t-tractor-semitrailer"):
        ts = vd.articulated.load_tractor_semitrailer(name)
        U = np.linspace(0.5, 100.0, 10_000)
        ts.eigenvalues(U)  # compile / load the cache
        s = best_of(lambda ts=ts, U=U: ts.eigenvalues(U), 7)
        print(f"TractorSemitrailer {name}: eigenvalues over 10 000 speeds {s * 1e3:7.2f} ms "
              f"(goal < 50 ms)")
    lt = LinearTrain(load_combination("a-double"))
    lt.eigenvalues(U)
    s = best_of(lambda: lt.eigenvalues(U), 5)
    print(f"LinearTrain a-double (8 states): eigenvalues over 10 000 speeds {s * 1e3:7.2f} ms")
    print(f"load average after: {os.getloadavg()}")


if __name__ == "__main__":
    main()
