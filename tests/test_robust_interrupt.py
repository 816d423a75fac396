"""Ctrl-C during ``vehdyn run``: the finished runs are kept and reported, exit status 130.

The interrupt is a real SIGINT that the process sends itself when the third run starts (so
the instant is known); the first two runs are real (shortened) 14-dof runs."""

from __future__ import annotations

import subprocess
import sys
import textwrap

import pandas as pd
import pytest

import vehdyn as vd

# A process started in the background (CI runners, "cmd &" in a script) inherits SIGINT
# ignored, and Python then installs no KeyboardInterrupt handler: the script restores the
# default handler first, as a terminal would give it.
SELF_INTERRUPT = """
import os, signal, sys
signal.signal(signal.SIGINT, signal.default_int_handler)
import vehdyn.study.full_vehicle_case as fvc
from vehdyn.cli import main
real = fvc.simulate_case
calls, at = [0], int(sys.argv[2])
def simulate_case(study, case, system):
    calls[0] += 1
    if calls[0] == at:
        os.kill(os.getpid(), signal.SIGINT)   # Ctrl-C while this run is under way
    return real(study, case, system)
fvc.simulate_case = simulate_case
sys.argv = ["vehdyn", "run", "lane-change", "--duration-factor", "0.9", "--no-animation",
            "--out", sys.argv[1]]
main()
"""


def _interrupt_at(tmp_path, k):
    """Run in an empty working folder beside the output folder: nothing may appear there."""
    code = textwrap.dedent(SELF_INTERRUPT)
    cwd = tmp_path.parent / (tmp_path.name + "-cwd")
    cwd.mkdir()
    proc = subprocess.run([sys.executable, "-c", code, str(tmp_path), str(k)], cwd=cwd,
                          capture_output=True, text=True, timeout=600)
    assert list(cwd.iterdir()) == []  # writing stays inside --out
    return proc


def test_ctrl_c_keeps_the_finished_runs_and_exits_130(tmp_path):
    st = vd.study.load_study("lane-change")
    total = len(st.cases) * len(st.steering)
    proc = _interrupt_at(tmp_path, 3)
    assert proc.returncode == 130, proc.stderr[-2000:]
    assert f"interrupted: kept the 2 of {total} runs that finished" in proc.stderr
    assert "Traceback" not in proc.stderr
    summary = pd.read_csv(tmp_path / "summary.csv")
    first = st.cases[0].name
    assert list(summary["case"]) == [first, first]
    assert list(summary["steering"]) == list(st.steering[:2])
    page = (tmp_path / "index.html").read_text()
    assert f"Interrupted (Ctrl-C): 2 of {total} runs finished" in page
    assert (tmp_path / f"{first}-trajectory.png").stat().st_size > 1000
    assert not [p for p in tmp_path.iterdir() if p.name.endswith(".part")]


def test_ctrl_c_before_any_run_finished_writes_nothing(tmp_path):
    proc = _interrupt_at(tmp_path, 1)
    assert proc.returncode == 130, proc.stderr[-2000:]
    assert "interrupted before any run finished; nothing written" in proc.stderr
    assert "Traceback" not in proc.stderr
    assert sorted(p.name for p in tmp_path.iterdir()) == []


def test_run_study_returns_the_finished_runs_on_keyboard_interrupt():
    from vehdyn.study import run_study

    st = vd.study.load_study("lane-change").shortened(0.05)
    calls = []

    def sim(study, case, system):
        calls.append(system.name)
        if len(calls) == 2:
            raise KeyboardInterrupt
        from vehdyn.study.full_vehicle_case import simulate_case
        return simulate_case(study, case, system)

    sr = run_study(st, simulator=sim)
    assert sr.interrupted and len(sr.runs) == 1 and len(sr.summary) == 1
    with pytest.raises(KeyboardInterrupt):
        run_study(st, simulator=lambda *a: (_ for _ in ()).throw(KeyboardInterrupt()))


def test_ctrl_c_during_a_sweep_exits_130_and_says_nothing_was_written(tmp_path, monkeypatch):
    from typer.testing import CliRunner

    import vehdyn.sweep as sweep
    from vehdyn.cli import app

    def interrupted(*args, **kwargs):
        raise KeyboardInterrupt

    monkeypatch.setattr(sweep, "run_sweep", interrupted)
    res = CliRunner().invoke(app, ["sweep", "step-steer-grid", "--out", str(tmp_path / "o")])
    assert res.exit_code == 130
    assert "interrupted: the sweep did not finish; nothing written" in res.output
    assert list((tmp_path / "o").iterdir()) == []
