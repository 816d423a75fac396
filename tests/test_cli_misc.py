"""``vehdyn --version``, ``--quiet``, shell completion, ``--json`` of the commands that print
results, and ``vehdyn animate`` on the output of ``vehdyn simulate``."""

from __future__ import annotations

import json

import pytest

import vehdyn as vd
from vehdyn.cli import main


def run_cli(capsys, *args):
    with pytest.raises(SystemExit) as exc:
        main(list(args))
        raise SystemExit(0)
    out = capsys.readouterr()
    return exc.value.code, out.out, out.err


def test_version(capsys):
    code, out, _ = run_cli(capsys, "--version")
    assert code == 0 and out.strip() == f"vehdyn {vd.__version__}"


def test_shell_completion_script(capsys, monkeypatch):
    # typer takes the shell from the parent process (shellingham), not from an argument: under
    # a pytest-xdist worker or an orphaned background job the parent is no shell, so the test
    # names it (a bash parent)
    import typer.completion

    monkeypatch.setattr(typer.completion, "_get_shell_name", lambda: "bash")
    code, out, err = run_cli(capsys, "--show-completion")
    assert code == 0 and "complete" in out and "vehdyn" in out, (code, out, err)


def test_quiet_prints_nothing_but_json(capsys):
    code, out, err = run_cli(capsys, "--quiet", "handling", "--speed", "90 km/h")
    assert code == 0 and out == "" and err == ""
    code, out, _ = run_cli(capsys, "-q", "handling", "--speed", "90 km/h", "--json")
    assert code == 0 and json.loads(out)["speed"] == pytest.approx(25.0)
    # and the next command prints again (main restores standard output)
    code, out, _ = run_cli(capsys, "handling", "--speed", "90 km/h")
    assert "understeer gradient" in out


@pytest.mark.parametrize("args", [
    ["handling", "--speed", "90 km/h"],
    ["ride", "--speed", "80 km/h"],
    ["vehicle", "thesis-sedan"],
    ["presets"],
    ["simulate", "--list"],
    ["maneuver", "steady-state-circular"],
    ["maneuver", "step-steer"],
])
def test_json_output_is_json(capsys, args):
    code, out, _ = run_cli(capsys, *args, "--json")
    assert code == 0
    data = json.loads(out)
    assert data


def test_presets_json_lists_every_preset_with_si_figures(capsys):
    _, out, _ = run_cli(capsys, "presets", "--json")
    data = json.loads(out)
    assert set(data) >= set(vd.list_presets())
    car = vd.load_vehicle("thesis-sedan")
    assert data["thesis-sedan"]["mass"] == pytest.approx(car.mass)


@pytest.fixture(scope="module")
def simulated(tmp_path_factory):
    out = tmp_path_factory.mktemp("sim")
    with pytest.raises(SystemExit) as exc:
        main(["simulate", "step-steer-dry", "--out", str(out), "--no-plots", "--json"])
        raise SystemExit(0)
    assert exc.value.code == 0
    return out


def test_simulate_json_and_files(simulated, capsys):
    for f in ("result.csv", "result.parquet", "result.mat"):
        assert (simulated / f).is_file()
    res = vd.sim.SimResult.read_parquet(simulated / "result.parquet")
    assert res.final("speed") == pytest.approx(vd.sim.SimResult.read_mat(
        simulated / "result.mat").final("speed"), rel=1e-12)


@pytest.mark.parametrize("source", ["", "result.csv", "result.parquet", "result.mat"])
def test_animate_a_simulate_folder_or_file(simulated, tmp_path, capsys, source):
    from PIL import Image

    gif = tmp_path / "run.gif"
    code, out, err = run_cli(capsys, "animate", str(simulated / source) if source else
                             str(simulated), "--out", str(gif), "--fps", "4", "--start",
                             "0.5 s", "--end", "3 s", "--json")
    assert code == 0, err
    info = json.loads(out)
    with Image.open(gif) as im:
        # (3 - 0.5) s at 4 frames per second: 11 frames
        assert im.n_frames == info["frames"] == 11
        assert im.size[0] > 300


def test_animate_mp4_needs_ffmpeg(simulated, tmp_path, capsys):
    from vehdyn.plots.animation import mp4_available

    code, _, err = run_cli(capsys, "animate", str(simulated), "--out", str(tmp_path / "a.mp4"),
                           "--fps", "4", "--end", "1 s")
    if mp4_available():
        assert code == 0 and (tmp_path / "a.mp4").stat().st_size > 0
    else:
        assert code == 2 and "ffmpeg" in err


def test_truck_preset_in_presets_and_vehicle(capsys):
    """The multi-axle truck of the handling chapter is listed and shown (issue 14)."""
    name = vd.handling.list_multi_axle_presets()[0]
    _, out, _ = run_cli(capsys, "presets", "--json")
    assert json.loads(out)[name]["kind"] == "multi-axle"
    _, out, _ = run_cli(capsys, "vehicle", name, "--json")
    d = json.loads(out)
    m = vd.handling.load_multi_axle(name)
    assert d["understeer_gradient"] == pytest.approx(m.understeer_gradient, rel=1e-12)
    assert len(d["axles"]) == len(m.axles) >= 3
    code, out, _ = run_cli(capsys, "vehicle", name)
    assert code == 0 and "effective wheelbase" in out
