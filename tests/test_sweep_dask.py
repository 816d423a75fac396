"""The Dask executor: a LocalCluster of 2 worker processes gives the local executor's results
bit for bit, and a worker killed mid-sweep loses nothing (its chunk runs again elsewhere)."""

from __future__ import annotations

import math
import os
import signal

import numpy as np
import pytest

import vehdyn as vd
from vehdyn.full_vehicle import Scenario
from vehdyn.maneuvers import ramp_step

distributed = pytest.importorskip("distributed")  # the 'sweep' extra, pulled by 'test'

FACTORS = {"vehicle.mass": vd.sweep.Normal(1500.0, 80.0),
           "vehicle.tire.cornering_stiffness": vd.sweep.Uniform(40e3, 60e3),
           "wind.gust_speed": vd.sweep.TruncatedNormal(10.0, 4.0, 0.0, 20.0)}
METRICS = ["peak:yaw_rate", "rms:roll", "final:y", "peak_lateral_deviation"]


def _base(duration):
    return Scenario(vehicle="thesis-sedan", duration=duration, speed=25.0, target_speed=25.0,
                    steering=ramp_step(math.radians(30), 0.5, 0.3),
                    integrator="semi_implicit_euler")


def _same(a, b):
    assert set(a.data_vars) == set(b.data_vars)
    for v in a.data_vars:
        np.testing.assert_array_equal(a[v].values, b[v].values, err_msg=v)
    for c in a.coords:
        np.testing.assert_array_equal(a[c].values, b[c].values, err_msg=c)


def test_local_cluster_equals_the_local_executor_bit_for_bit():
    """executor='dask' with no scheduler starts (and stops) a LocalCluster of 2 worker
    processes; with other chunk sizes than the local run, every value is the same."""
    kw = dict(design="lhs", n=96, seed=7, metrics=METRICS)
    local = vd.sweep.run(_base(1.5), FACTORS, **kw)
    dask = vd.sweep.run(_base(1.5), FACTORS, executor="dask", chunk_size=13, **kw)
    assert dask.attrs["executor"] == "dask" and dask.attrs["workers"] == 2
    assert dask.attrs["chunks"] == math.ceil(96 / 13)
    _same(local, dask)


def test_a_worker_killed_mid_sweep_loses_nothing():
    """SIGKILL one of the two worker processes while it runs a chunk: the scheduler runs that
    chunk again on the other worker (or the restarted one) and the sweep, connected by the
    scheduler's address, completes with every run, equal to the local executor's."""
    from distributed import Client

    cluster = vd.sweep.local_cluster(2)
    client = Client(cluster)
    killed = {}

    def progress(done, total):
        if killed or done >= total:
            return
        busy = {w: len(ts) for w, ts in client.processing().items()}
        victim = max(busy, key=busy.get)
        assert busy[victim] > 0
        pid = client.run(os.getpid, workers=[victim])[victim]
        killed["pid"] = pid
        os.kill(pid, signal.SIGKILL)

    try:
        kw = dict(design="monte-carlo", n=160, seed=2, metrics=METRICS)
        got = vd.sweep.run(_base(4.0), FACTORS, executor="dask", chunk_size=16,
                           scheduler=cluster.scheduler_address, progress=progress, **kw)
        pids_after = set(client.run(os.getpid).values())
    finally:
        client.close()
        cluster.close()
    assert killed, "no worker was killed"
    assert killed["pid"] not in pids_after
    assert int(got.sizes["run"]) == 160
    local = vd.sweep.run(_base(4.0), FACTORS, **kw)
    _same(local, got)
