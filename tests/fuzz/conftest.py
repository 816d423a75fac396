"""Fuzz run options and the report hook.

``python -m pytest tests/fuzz -n 0 --fuzz-examples N`` runs every fuzz test with about N
hypothesis examples (times the test's weight) and writes ``tests/fuzz/REPORT.md`` (or
``--fuzz-report PATH``): cases per input kind, how they ended, failures, the invariants.
Without the option (the default suite, ``python -m pytest`` from the repository root, which
collects ``tests/fuzz`` too) each test runs a small derandomised budget
(:data:`fuzzkit.BUDGET`) and no report is written. The report counts the cases of one
process, so ``--fuzz-examples`` asks for ``-n 0`` (no pytest-xdist workers).
"""

from __future__ import annotations

import os
import time
from pathlib import Path

import fuzzkit
import pytest


def pytest_addoption(parser):
    group = parser.getgroup("vehdyn fuzz")
    group.addoption("--fuzz-examples", type=int, default=None,
                    help="hypothesis examples per fuzz test (x its weight); writes REPORT.md")
    group.addoption("--fuzz-report", default=None,
                    help="where the fuzz report goes (default tests/fuzz/REPORT.md)")


def _option(config, name):
    try:
        return config.getoption(name)
    except ValueError:  # this conftest was not an initial one: option not registered
        return None


def pytest_configure(config):
    n = _option(config, "fuzz_examples")
    if n is not None and _option(config, "numprocesses"):
        raise pytest.UsageError(
            f"--fuzz-examples {n} writes a report of the cases run in this process: run it "
            "with -n 0 (no pytest-xdist workers), e.g. python -m pytest tests/fuzz -n 0 "
            f"--fuzz-examples {n}")
    if n is not None:
        fuzzkit.BUDGET["examples"] = max(1, int(n))
        fuzzkit.BUDGET["explicit"] = True
    config._vehdyn_fuzz = {"t0": time.time(), "failed": [], "passed": 0}


def pytest_runtest_logreport(report):
    if "tests/fuzz" not in report.nodeid.replace(os.sep, "/") and "fuzz/" not in report.nodeid:
        return
    info = getattr(fuzzkit, "_run", None)
    if info is None:
        info = fuzzkit._run = {"failed": [], "passed": 0}
    if report.when == "call":
        if report.failed:
            info["failed"].append((report.nodeid, str(report.longrepr)[-1500:]))
        elif report.passed:
            info["passed"] += 1


def pytest_sessionfinish(session, exitstatus):
    config = session.config
    if not fuzzkit.BUDGET["explicit"]:
        return
    path = _option(config, "fuzz_report") or Path(__file__).with_name("REPORT.md")
    wall = time.time() - config._vehdyn_fuzz["t0"]
    Path(path).write_text(render_report(wall))


def render_report(wall: float) -> str:
    from fuzzkit import BUGS, INVARIANTS, KINDS

    run = getattr(fuzzkit, "_run", {"failed": [], "passed": 0})
    total = sum(c["cases"] for c in fuzzkit.COUNTS.values())
    load = os.getloadavg()
    lines = [
        "# vehdyn fuzz report",
        "",
        "Written by `python -m pytest tests/fuzz -n 0 --fuzz-examples "
        f"{fuzzkit.BUDGET['examples']}` (the pytest hook in `tests/fuzz/conftest.py`).",
        "",
        f"- cases in total: **{total}**; fuzz tests passed: {run['passed']}, failed: "
        f"{len(run['failed'])}",
        f"- wall time: {wall:.0f} s on 2 shared cores (load average at the end "
        f"{load[0]:.1f}, {load[1]:.1f}, {load[2]:.1f}: under load)",
        f"- time limit per case: {fuzzkit.TIME_LIMIT:g} s (SIGALRM)",
        "",
        "## Invariants",
        "",
        *[f"- {x}" for x in INVARIANTS],
        "",
        "## Cases per input kind",
        "",
        "A case is one generated input; calls are the API calls checked under the invariant "
        "for it (loading, then the models built from what loaded); the outcome columns count "
        "calls.",
        "",
        "`known finding`: calls that hit a bug reported to the owner of a file this work may "
        "not edit (listed below with its strict-xfail test), counted instead of failing.",
        "",
        "| kind | what is fuzzed | cases | calls | worked | ParameterError | SimulationError | "
        "known finding | PlausibilityWarning | seconds |",
        "| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |",
    ]
    for kind in sorted(fuzzkit.COUNTS):
        c = fuzzkit.COUNTS[kind]
        lines.append(f"| {kind} | {KINDS.get(kind, '')} | {c['cases']} | {c['calls']} | "
                     f"{c['worked']} | "
                     f"{c['ParameterError']} | {c['SimulationError']} | {c['known finding']} | "
                     f"{c['PlausibilityWarning']} | {fuzzkit.SECONDS[kind]:.0f} |")
    lines += ["", "## Failures in this run", ""]
    if run["failed"]:
        for nodeid, text in run["failed"]:
            lines += [f"### {nodeid}", "", "```", text, "```", ""]
    else:
        lines.append("None.")
    lines += ["", "## Bugs found by fuzzing and fixed (each with its regression test)", "",
              "| input | what happened | fix | regression test |",
              "| --- | --- | --- | --- |"]
    lines += [f"| {b[0]} | {b[1]} | {b[2]} | `{b[3]}` |" for b in BUGS]
    return "\n".join(lines) + "\n"
