"""Regression tests of the bugs the fuzzing found (issue 15), each with the minimal input
hypothesis reported."""

from __future__ import annotations

import numpy as np
import pytest
from typer.testing import CliRunner

import vehdyn as vd
from vehdyn import ParameterError
from vehdyn.cli import app
from vehdyn.full_vehicle import Scenario

CAR = vd.load_vehicle("me513-sedan")


def _scenario_file(tmp_path, text):
    p = tmp_path / "s.toml"
    p.write_text(text) if isinstance(text, str) else p.write_bytes(text)
    return p


def test_scenario_vehicle_preset_that_is_not_a_string(tmp_path):
    p = _scenario_file(tmp_path, 'duration = "1 s"\n[vehicle]\npreset = -1.0\n')
    with pytest.raises(ParameterError, match=r"vehicle\.preset.*must be a string"):
        vd.load_scenario(p)  # was: TypeError from pathlib


@pytest.mark.parametrize("text", ["initial = 1.0\n", "environment = [1]\n",
                                  "road = 3\n", 'speed_control = "x"\n'])
def test_scenario_sections_that_are_not_tables(tmp_path, text):
    with pytest.raises(ParameterError, match="must be a table"):
        vd.load_scenario(_scenario_file(tmp_path, text))  # was: TypeError from dict()


def test_scenario_table_input_times_not_an_array(tmp_path):
    p = _scenario_file(tmp_path, '[[steering]]\ntype = "table"\ntimes = 1.0\nvalues = [0, 1]\n')
    with pytest.raises(ParameterError, match=r"steering\.times.*array"):
        vd.load_scenario(p)


def test_scenario_and_study_files_that_are_not_utf8(tmp_path):
    p = _scenario_file(tmp_path, b"\x80name = 1\n")
    with pytest.raises(ParameterError, match="not valid TOML"):
        vd.load_scenario(p)  # was: UnicodeDecodeError
    with pytest.raises(ParameterError, match="toml"):
        vd.study.load_study(p)


def test_vehicle_file_that_is_not_utf8(tmp_path):
    p = tmp_path / "car.toml"
    p.write_bytes(b"\x80")
    with pytest.raises(ParameterError):
        vd.load_vehicle(p)


def test_study_path_that_is_a_folder(tmp_path):
    (tmp_path / "dir.toml").mkdir()
    with pytest.raises(ParameterError, match="existing .toml file"):
        vd.study.load_study(tmp_path / "dir.toml")  # was: IsADirectoryError


@pytest.mark.parametrize("speed", [6e-176, 1e-300, 1e-4, 1e200])
def test_bicycle_speed_outside_its_range(speed):
    bike = vd.handling.Bicycle(mass=1400, yaw_inertia=1750, a=1.42, b=1.03, cf=75000, cr=1e5)
    with pytest.raises(ParameterError, match=r"speed.*\[0\.001, 1e\+06\] m/s"):
        bike.eigenvalues(speed)  # was: NaN eigenvalues (U^2 underflows)
    assert np.all(np.isfinite(bike.eigenvalues(1e-3)))


def test_bicycle_stiffness_far_beyond_a_vehicle():
    with pytest.raises(ParameterError, match=r"Bicycle\.cr.*\[1, 1e\+08\]"):
        vd.handling.Bicycle(mass=1400, yaw_inertia=1750, a=1.42, b=1.03, cf=75000,
                            cr=2.0306948701717553e158)  # was: NaN gains, a zero eigenvalue


def test_handling3dof_speed_outside_its_range():
    m = vd.handling.Handling3Dof.from_vehicle(CAR)
    with pytest.raises(ParameterError, match="speed"):
        m.eigenvalues(1e300)  # was: LinAlgError (infs or NaNs)


def test_friction_step_with_none():
    with pytest.raises(ParameterError, match=r"friction_step\.x_step"):
        vd.road.friction_step(x_step=None, mu_before=1.0, mu_after=0.3)  # was: TypeError
    with pytest.raises(ParameterError, match=r"split_friction\.mu_left"):
        vd.road.split_friction(mu_left=None, mu_right=0.2)


def test_evaluate_times_that_are_not_numbers():
    with pytest.raises(ParameterError, match=r"^t = "):
        vd.maneuvers.evaluate(vd.maneuvers.ramp_step(0.05), [1.0, "x"])  # was: ValueError
    with pytest.raises(ParameterError, match="finite times"):
        vd.maneuvers.evaluate(vd.maneuvers.step(0.05), float("nan"))


def test_comfort_frequency_and_sampling_rate_ceilings():
    with pytest.raises(ParameterError, match=r"f = 1e\+300.*<= 1e\+06 Hz"):
        vd.comfort.weighting_magnitude(np.array([1.0, 1e300]))  # was: NaN
    a = np.sin(np.linspace(0, 60, 2000))
    with pytest.raises(ParameterError, match="fs"):
        vd.comfort.assess_time_history(a, 1e300)  # was: ValueError (argmin of empty)
    assert vd.comfort.weighting_magnitude(np.array([1e6]))[0] < 1e-6   # far above: ~0


@pytest.mark.parametrize("kw", [dict(ksf=1e300), dict(mass=5e-324)])
def test_ride_model_parameters_beyond_double_precision(kw):
    base = dict(mass=1200.0, pitch_inertia=1800.0, a=1.2, b=1.4, ksf=40000.0, ksr=45000.0,
                cf=2000.0, cr=2000.0)
    with pytest.raises(ParameterError):
        vd.ride.BouncePitch(**{**base, **kw})  # was: LinAlgError (SVD did not converge)


@pytest.mark.parametrize("command", [["simulate", "step-steer-dry", "--no-plots"], ["ride"]])
def test_cli_out_pointing_at_a_file(tmp_path, command):
    f = tmp_path / "afile"
    f.write_text("x")
    res = CliRunner().invoke(app, [*command, "--out", str(f)])
    assert isinstance(res.exception, ParameterError)  # was: FileExistsError
    assert "--out" in str(res.exception)


@pytest.mark.parametrize("kw", [dict(duration=0.5, output_interval=1.0),
                                dict(duration=0.5, output_interval=1e300),
                                dict(duration=0.0004)])
def test_scenario_output_interval_longer_than_the_run(kw):
    with pytest.raises(ParameterError):
        Scenario(**kw)


def test_multi_axle_mass_far_below_a_vehicle():
    axles = (vd.handling.AxleGroup(1.2, 80000.0, 1.0), vd.handling.AxleGroup(-1.3, 80000.0))
    with pytest.raises(ParameterError, match=r"MultiAxle\.mass.*\[1, 1e\+06\]"):
        vd.handling.MultiAxle(1e-300, 1750.0, axles)  # was: NaN gains


def test_ride_model_stiffness_that_overflows_the_matrices():
    with pytest.raises(ParameterError, match="BounceRoll parameters"):
        vd.ride.BounceRoll(mass=1200.0, roll_inertia=400.0, track=1.7976931348623157e308,
                           kl=40000.0, kr=40000.0, cl=2000.0, cr=2000.0)  # was: LinAlgError


def test_uniform_friction_none_and_weighting_name_not_a_string():
    with pytest.raises(ParameterError, match=r"uniform_friction\.mu"):
        vd.road.uniform_friction(None)  # was: TypeError
    with pytest.raises(ParameterError, match="weighting"):
        vd.comfort.weighting_magnitude(np.array([1.0]), name=[])  # was: unhashable list


def test_sweep_list_needs_no_file():
    res = CliRunner().invoke(app, ["sweep", "--list"])
    assert res.exit_code == 0 and "crosswind-monte-carlo" in res.stdout  # was: exit 2
    res = CliRunner().invoke(app, ["sweep"])
    assert isinstance(res.exception, ParameterError) and "file" in str(res.exception)


def test_names_that_are_not_strings(tmp_path):
    text = vd.params.preset_path("armored-minibus").read_text()
    p = tmp_path / "car.toml"
    p.write_text(text.replace('name = "armored-minibus"', "name = nan", 1))
    with pytest.raises(ParameterError, match=r"name.*must be a string"):
        vd.load_vehicle(p)  # was: a Vehicle named NaN
    with pytest.raises(ParameterError, match=r"AxleGroup\.name"):
        vd.handling.AxleGroup(1.2, 80000.0, 1.0, name=float("nan"))


def test_sinusoidal_road_wavelength_too_short_for_its_phase():
    with pytest.raises(ParameterError, match="wavelength.*1 mm"):
        vd.road.SinusoidalRoad(x0=0.0, amplitude=0.01, wavelength=5e-324)  # was: NaN heights


@pytest.mark.parametrize("make", [
    lambda: vd.maneuvers.swept_sine(0.05, f0=1.7976931348623157e308),
    lambda: vd.maneuvers.sine_with_dwell(0.05, frequency=1.7976931348623157e308),
    lambda: vd.maneuvers.tanh_ramp(0.05, rate=1e300, shift=1e300),
    lambda: vd.maneuvers.step(1e300)])
def test_maneuver_parameters_whose_phase_overflows(make):
    with pytest.raises(ParameterError, match=r"must lie in"):
        make()  # was: NaN inputs


@pytest.mark.parametrize("kw", [dict(dt=5e-324), dict(dt=5e-324, output_interval=5e-324)])
def test_scenario_with_a_denormal_step(kw):
    with pytest.raises(ParameterError, match=r"Scenario\.dt.*1e-06"):  # was: OverflowError
        assert Scenario(**kw).n_steps >= 1


def test_vehicle_mass_that_overflows_its_weight():
    with pytest.raises(ParameterError, match=r"Vehicle\.mass.*at most 1e\+30"):
        CAR.replace(mass=1.265981080888955e308)  # was: NaN in the derived figures
    with pytest.raises(ParameterError, match=r"Vehicle\.front\.spring_stiffness"):
        CAR.replace(front=CAR.front.replace(spring_stiffness=1e300))


@pytest.mark.parametrize("name", ["steering", "drive_torque", "brake_torque"])
def test_scenario_input_that_is_nan(name):
    """The second large run: ``Scenario(steering=nan)`` was accepted (NaN in the result)."""
    with pytest.raises(ParameterError, match=rf"Scenario\.{name}.*finite"):
        Scenario(**{name: float("nan")})
