"""Fuzzing of every CLI command's options and arguments (issue 15).

Each case runs one ``vehdyn`` command in-process (typer's CliRunner, in a temporary working
folder) with option values drawn from quantities with odd units, junk text, NaN/inf, missing
and odd files and ``--out`` pointing at a file. It must exit 0, or 2 with a message (a click
usage error, or ParameterError/SimulationError that ``vehdyn.cli.main`` turns into
``error: ...`` and exit status 2), never another exception; ``--json`` output must parse and
hold no NaN."""

from __future__ import annotations

import json

import fuzzkit as fk
import pytest
from hypothesis import given
from hypothesis import strategies as st
from typer.testing import CliRunner

import vehdyn as vd
from vehdyn.cli import app

RUNNER = CliRunner()


def _quantity(typical: str):
    num = st.one_of(st.sampled_from([typical.split()[0]]), fk.nasty_float().map(repr),
                    st.floats(-1e3, 1e3).map(lambda x: f"{x:.3g}"))
    return st.one_of(st.just(typical),
                     st.tuples(num, st.sampled_from(fk.UNITS)).map(
                         lambda t: f"{t[0]} {t[1]}".strip()),
                     st.text(max_size=10))


def _vehicle():
    return st.one_of(st.sampled_from(vd.list_presets()),
                     st.sampled_from(["nope", "missing.toml", ".", "bad.toml", "dir.toml",
                                      "empty.toml", ""]))


def _out():
    return st.sampled_from(["out", "a/b/c", "afile", "afile/sub", "", "out"])


def _p_plots() -> float:
    """How often a command writes its figures (slow): never in the suite's small budget."""
    return 0.1 if fk.BUDGET["explicit"] else 0.0


def _prepare(tmp):
    (tmp / "afile").write_text("not a folder\n")
    (tmp / "bad.toml").write_text("mass = [1, 2\n")
    (tmp / "empty.toml").write_text("")
    (tmp / "dir.toml").mkdir(exist_ok=True)
    (tmp / "cycle.csv").write_text("time,speed\n0,0\n1,nan\n")


def _opt(draw, name, strategy, p=0.7):
    return [name, draw(strategy)] if draw(st.floats(0, 1)) < p else []


def _flag(draw, name, p=0.5):
    return [name] if draw(st.floats(0, 1)) < p else []


def handling(draw):
    return (["handling"] + _opt(draw, "--vehicle", _vehicle()) +
            _opt(draw, "--speed", _quantity("90 km/h")) + _flag(draw, "--json", 0.8) +
            _opt(draw, "--out", _out(), _p_plots()))


def ride(draw):
    return (["ride"] + _opt(draw, "--vehicle", _vehicle()) +
            _opt(draw, "--road", st.sampled_from(list("ABCDEFGH") + ["Z", "c", "", "1"])) +
            _opt(draw, "--speed", _quantity("80 km/h")) +
            _opt(draw, "--tracks", st.sampled_from(["same", "independent", "coherent",
                                                    "x", ""])) +
            _flag(draw, "--json", 0.8) + _opt(draw, "--out", _out(), _p_plots()))


def performance(draw):
    return (["performance", draw(_vehicle())] +
            _opt(draw, "--cycle", st.sampled_from(["WLTC3b", "NEDC", "FTP75", "wltc", "x",
                                                   "cycle.csv", "missing.csv", "bad.toml"])) +
            _opt(draw, "--mu", _quantity("1.0")) + _flag(draw, "--forward", 0.05) +
            _flag(draw, "--json", 0.8) + _opt(draw, "--out", _out(), _p_plots()))


def simulate(draw):
    scn = draw(st.one_of(st.sampled_from(vd.list_scenarios()),
                         st.sampled_from(["nope", "bad.toml", "empty.toml", "dir.toml", ""])))
    return (["simulate", scn] + _opt(draw, "--out", _out(), 0.9) +
            [draw(st.sampled_from(["--no-plots", "--no-plots", "--no-plots", "--plots"]))] +
            _opt(draw, "--integrator", st.sampled_from(["rk4", "sie", "euler", "RK4", "x",
                                                        ""]), 0.5) + _flag(draw, "--list", 0.1))


def vehicle(draw):
    return ["vehicle", draw(_vehicle())] + _flag(draw, "--json", 0.5)


def presets(draw):
    return ["presets"] + _flag(draw, "--bogus", 0.3)


def tire_curves(draw):
    return (["tire", "curves", "--out", draw(_out())] +
            _opt(draw, "--model", st.sampled_from(["linear", "dugoff", "mf87", "brush",
                                                   "burckhardt", "x", ""])) +
            _opt(draw, "--loads", st.sampled_from(["2,4 kN", "4 kN", "0", "-1 kN", "nan",
                                                   "1e300 N", "", "a,b", "3 m"])) +
            _opt(draw, "--tir", st.sampled_from(["missing.tir", "bad.toml", "afile"]), 0.2))


def suspension_optimise(draw):
    return (["suspension", "optimise"] + _opt(draw, "--vehicle", _vehicle(), 0.5) +
            _opt(draw, "--road", st.sampled_from(["A", "C", "H", "Z", ""]), 0.5) +
            _opt(draw, "--speed", _quantity("80 km/h"), 0.5) +
            _opt(draw, "--axle", st.sampled_from(["front", "rear", "x"]), 0.3) +
            _opt(draw, "--weights", st.sampled_from(["1,1,1", "1,0,0", "0,0,0", "-1,1,1",
                                                     "a", "1,2", "nan,1,1"]), 0.5) +
            _opt(draw, "--travel-limit", _quantity("25 mm"), 0.3) +
            _opt(draw, "--dlr-limit", st.sampled_from(["0.3", "0", "-1", "nan", "x"]), 0.3) +
            ["--json"])


def suspension_active(draw):
    return (["suspension", "active"] +
            _opt(draw, "--example", st.sampled_from(["7.3", "7.4", "", "x"]), 0.5) +
            _flag(draw, "--json", 0.8) + _opt(draw, "--out", _out(), _p_plots()))


def suspension_geometry(draw):
    ex = vd.suspension.__path__[0] + "/examples/"
    f = draw(st.sampled_from([ex + "double-wishbone.toml", ex + "mcpherson.toml",
                              "bad.toml", "empty.toml", "missing.toml", "dir.toml"]))
    return ["suspension", "geometry", f] + _flag(draw, "--json", 0.8)


def run(draw):
    study = draw(st.sampled_from(["nope", "bad.toml", "empty.toml", "dir.toml", "missing.toml"]))
    return (["run", study] + _opt(draw, "--out", _out(), 0.9) +
            _opt(draw, "--duration-factor", st.sampled_from(["0.05", "0", "2", "nan", "x"])))


def sweep(draw):
    """Bad inputs only (a valid sweep runs many 14-dof runs: tests/test_sweep_*)."""
    f = draw(st.sampled_from(["nope", "bad.toml", "empty.toml", "dir.toml", "missing.toml",
                              "step-steer-grid", "crosswind-monte-carlo"]))
    bad = [draw(st.sampled_from([["--executor", "x"], ["--scheduler", "tcp://127.0.0.1:1"],
                                 ["--n", "0"], ["--n", "3"], ["--workers", "0"],
                                 ["--chunk-size", "-1"], ["--out", "afile"]]))]
    if f in ("step-steer-grid", "crosswind-monte-carlo") and bad[0] == ["--n", "3"]:
        bad = [["--n", "3"], ["--executor", "nope"]]
    return ["sweep", f, *[x for b in bad for x in b]] + _flag(draw, "--list", 0.2)


COMMANDS = [(handling, 1.0), (ride, 0.3), (performance, 0.3), (simulate, 0.3),
            (vehicle, 1.0), (presets, 0.3), (tire_curves, 0.1), (suspension_optimise, 0.1),
            (suspension_active, 0.3), (suspension_geometry, 0.3), (run, 0.3),
            (sweep, 0.3)]


def _invoke(args):
    res = RUNNER.invoke(app, args, catch_exceptions=True)
    exc = res.exception
    if exc is None or isinstance(exc, SystemExit):
        code = res.exit_code
        assert code in (0, 2), f"exit status {code} for {args}: {res.output[-800:]}"
        if code == 2:
            assert "Error" in res.output or "error" in res.output, res.output
        if code == 0 and "--json" in args:
            data = json.loads(res.stdout)
            where = fk.has_nan(data)
            assert where is None, f"NaN in the --json output of {args} at {where}"
        return res
    if isinstance(exc, (vd.ParameterError, vd.SimulationError)):
        if isinstance(exc, vd.ParameterError):
            fk.check_parameter_error(exc)
        raise exc  # counted by fk.outcome: vehdyn.cli.main prints it as "error: ..." (exit 2)
    raise exc


@pytest.mark.parametrize("command,weight", COMMANDS, ids=[c[0].__name__ for c in COMMANDS])
def test_fuzz_cli(command, weight, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    _prepare(tmp_path)

    @fk.fuzz_settings(weight)
    @given(data=st.data())
    def case(data):
        fk.case("cli")
        args = command(data.draw)
        fk.outcome("cli", _invoke, args, simulation=True, nan_ok=True)

    case()
