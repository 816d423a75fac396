"""Nothing lost: atomic output files, killed and concurrent writers, paths kept inside --out.

The writers are exercised through their public callers (SimResult.to_csv/to_parquet, the
study report); a killed writer is a child process that SIGKILLs itself in the middle of
writing the CSV, so the instant of the kill is known."""

from __future__ import annotations

import os
import subprocess
import sys
import textwrap
import time

import numpy as np
import pandas as pd
import pytest

import vehdyn as vd
from vehdyn import ParameterError
from vehdyn.io import PART_SUFFIX, atomic_path, folder_lock, inside, safe_name, write_text
from vehdyn.sim import SimResult


def _result(n=2000, marker=1.0):
    t = np.arange(n) * 0.01
    return SimResult(t, {"a": np.full(n, marker), "b": np.sin(t)}, {"a": "-", "b": "m"},
                     {"marker": marker})


def _run(code: str, *args, timeout=120):
    return subprocess.run([sys.executable, "-c", textwrap.dedent(code), *map(str, args)],
                          capture_output=True, text=True, timeout=timeout)


def test_exception_inside_the_block_leaves_the_old_file(tmp_path):
    p = tmp_path / "x.csv"
    p.write_text("old\n")
    with pytest.raises(KeyboardInterrupt), atomic_path(p) as tmp:
        tmp.write_text("half a ne")
        raise KeyboardInterrupt
    assert p.read_text() == "old\n"
    assert sorted(q.name for q in tmp_path.iterdir()) == ["x.csv"]  # no .part left


def test_result_round_trips_through_the_atomic_writers(tmp_path):
    r = _result(50, 3.0)
    r.to_csv(tmp_path / "r.csv")
    r.to_parquet(tmp_path / "r.parquet")
    for back in (SimResult.read_csv(tmp_path / "r.csv"),
                 SimResult.read_parquet(tmp_path / "r.parquet")):
        np.testing.assert_allclose(back["b"], r["b"], rtol=1e-8)
        assert back.meta["marker"] == 3.0 and back.unit("b") == "m"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["r.csv", "r.csv.meta.json",
                                                          "r.parquet"]


KILL_MID_CSV = """
import os, signal, sys
import numpy as np, pandas as pd
from vehdyn.sim import SimResult
out = sys.argv[1]
t = np.arange(200000) * 1e-3
r = SimResult(t, {"a": np.cos(t)}, {"a": "-"})
real = pd.DataFrame.to_csv
def dying(self, path, *a, **k):
    with open(path, "w") as fh:          # write the first half of the real text, then die
        text = real(self, None, *a, **k)
        fh.write(text[: len(text) // 2]); fh.flush(); os.fsync(fh.fileno())
    os.kill(os.getpid(), signal.SIGKILL)
pd.DataFrame.to_csv = dying
r.to_csv(os.path.join(out, "result.csv"))
"""


def test_a_run_killed_while_writing_its_csv_leaves_no_csv(tmp_path):
    proc = _run(KILL_MID_CSV, tmp_path)
    assert proc.returncode == -9, proc.stderr
    names = sorted(p.name for p in tmp_path.iterdir())
    assert "result.csv" not in names                      # nothing that looks complete
    parts = [n for n in names if n.endswith(PART_SUFFIX)]
    assert len(parts) == 1 and parts[0].startswith(".result.csv.")
    assert (tmp_path / parts[0]).stat().st_size > 1000      # the half file is only a .part


def test_a_run_killed_while_rewriting_keeps_the_previous_complete_file(tmp_path):
    _result(100, 7.0).to_csv(tmp_path / "result.csv")
    proc = _run(KILL_MID_CSV, tmp_path)
    assert proc.returncode == -9
    back = SimResult.read_csv(tmp_path / "result.csv")
    assert len(back) == 100 and np.all(back["a"] == 7.0)


WRITER = """
import sys
import numpy as np
from vehdyn.sim import SimResult
out, marker, n = sys.argv[1], float(sys.argv[2]), int(sys.argv[3])
t = np.arange(20000) * 0.01
r = SimResult(t, {"a": np.full(t.size, marker), "b": np.sin(t)}, {"a": "-", "b": "m"},
              {"marker": marker})
for _ in range(n):
    r.to_csv(out + "/result.csv")
    r.to_parquet(out + "/result.parquet")
"""


def test_two_processes_writing_the_same_folder_never_corrupt_a_file(tmp_path):
    procs = [subprocess.Popen([sys.executable, "-c", WRITER, str(tmp_path), str(m), "6"])
             for m in (1.0, 2.0)]
    seen, reads = set(), 0
    deadline = time.monotonic() + 120
    while any(p.poll() is None for p in procs) and time.monotonic() < deadline:
        for name in ("result.csv", "result.parquet"):
            p = tmp_path / name
            if not p.exists():
                continue
            df = pd.read_csv(p) if name.endswith(".csv") else pd.read_parquet(p)
            assert len(df) == 20000                         # always whole, never truncated
            marks = set(df["a"].unique())
            assert len(marks) == 1                          # one writer's content, not mixed
            seen |= marks
            reads += 1
    for p in procs:
        assert p.wait(timeout=60) == 0
    assert reads > 0
    final = SimResult.read_csv(tmp_path / "result.csv")
    assert final.meta["marker"] in (1.0, 2.0) and len(final) == 20000
    assert not [q for q in tmp_path.iterdir() if q.name.endswith(PART_SUFFIX)]


LOCKED = """
import sys, time
from vehdyn.io import folder_lock, write_text
out, tag = sys.argv[1], sys.argv[2]
for _ in range(5):
    with folder_lock(out):
        with open(out + "/log", "a") as fh: fh.write(f"start {tag}\\n")
        write_text(out + "/a.txt", tag); time.sleep(0.02); write_text(out + "/b.txt", tag)
        with open(out + "/log", "a") as fh: fh.write(f"end {tag}\\n")
"""


def test_folder_lock_keeps_a_set_of_files_from_one_writer(tmp_path):
    procs = [subprocess.Popen([sys.executable, "-c", LOCKED, str(tmp_path), tag])
             for tag in ("A", "B")]
    for p in procs:
        assert p.wait(timeout=60) == 0
    log = (tmp_path / "log").read_text().split("\n")[:-1]
    assert len(log) == 20
    for k in range(0, 20, 2):  # every start is followed by its own end: never interleaved
        assert log[k].split()[0] == "start" and log[k + 1] == "end " + log[k].split()[1]
    assert (tmp_path / "a.txt").read_text() == (tmp_path / "b.txt").read_text()
    with folder_lock(tmp_path):
        write_text(tmp_path / "c.txt", "x")


def test_names_from_input_files_stay_inside_the_output_folder(tmp_path):
    assert safe_name("../../x") == "_.._x"
    assert safe_name("/etc/passwd") == "_etc_passwd"
    with pytest.raises(ParameterError, match="name"):
        safe_name("..")
    assert inside(tmp_path, "a/b.csv") == (tmp_path / "a" / "b.csv").resolve()
    for bad in ("../x", "/tmp/x", "a/../../x"):
        with pytest.raises(ParameterError, match="inside the output folder"):
            inside(tmp_path, bad)
    os.symlink("/", tmp_path / "link")
    with pytest.raises(ParameterError, match="inside the output folder"):
        inside(tmp_path, "link/etc")


def test_a_study_case_named_like_a_path_is_refused(tmp_path):
    text = (vd.study.definition.__file__.replace("study/definition.py", "studies/lane-change.toml"))
    src = open(text).read().replace('name = "dlc-60"\n', 'name = "../../x"\n', 1)
    p = tmp_path / "s.toml"
    p.write_text(src)
    with pytest.raises(ParameterError, match=r"cases\[0\]\.name.*letters, digits"):
        vd.study.load_study(p)
