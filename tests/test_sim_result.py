"""SimResult as pandas users expect it: a column is a Series indexed by time with its unit;
``final``/``at`` by name; ``plot`` of one name or a list; CSV, Parquet and MATLAB files."""

from __future__ import annotations

import math

import numpy as np
import pandas as pd
import pytest

import vehdyn as vd
from vehdyn.errors import ParameterError
from vehdyn.sim import SimResult


@pytest.fixture()
def res():
    t = np.linspace(0.0, 2.0, 201)
    return SimResult(t, {"yaw_rate": 0.1 * t, "x": 25.0 * t, "roll": np.sin(t)},
                     {"yaw_rate": "rad/s", "x": "m", "roll": "rad"},
                     meta={"scenario": {"name": "test"}})


def test_column_is_a_series_indexed_by_time_with_its_unit(res):
    r = res["yaw_rate"]
    assert isinstance(r, pd.Series)
    assert r.index.name == "time"
    np.testing.assert_array_equal(r.index.to_numpy(), res.time)
    assert r.attrs["unit"] == "rad/s" == res.unit("yaw_rate")
    assert r.name == "yaw_rate"
    assert r.iloc[-1] == pytest.approx(0.2)
    assert r.loc[1.0] == pytest.approx(0.1)  # label access by time


def test_series_is_a_copy_on_write_view(res):
    r = res["x"]
    r.iloc[0] = 99.0
    assert res["x"].iloc[0] == 0.0


def test_final_and_at_by_name(res):
    assert res.final("yaw_rate") == pytest.approx(0.2)
    assert res.final()["x"] == pytest.approx(50.0)
    assert res.at(0.5, "x") == pytest.approx(12.5)
    assert res.at(0.505)["yaw_rate"] == pytest.approx(0.0505)
    with pytest.raises(vd.ParameterError, match="within the run"):
        res.at(3.0)
    with pytest.raises(KeyError, match="not a column"):
        res.final("nope")


def test_array_and_time(res):
    a = res.array("roll")
    assert isinstance(a, np.ndarray) and a.shape == res.time.shape
    assert res["time"].iloc[-1] == 2.0 and res.unit("time") == "s"


def test_plot_one_name_or_a_list_in_words_and_degrees(res):
    import matplotlib.pyplot as plt

    fig = res.plot("yaw_rate")  # before issue 14 this iterated over the letters
    axes = fig.get_axes()
    assert len(axes) == 1
    assert axes[0].get_ylabel() == "yaw rate\n[deg/s]"
    line = axes[0].get_lines()[0]
    assert line.get_ydata()[-1] == pytest.approx(math.degrees(0.2))
    plt.close(fig)
    fig = res.plot(["x", "roll"])
    assert [a.get_ylabel() for a in fig.get_axes()] == ["X position\n[m]", "roll\n[deg]"]
    plt.close(fig)
    with pytest.raises(KeyError):
        res.plot("nope")


def test_round_trips(res, tmp_path):
    for writer, reader, name in ((res.to_csv, SimResult.read_csv, "r.csv"),
                                 (res.to_parquet, SimResult.read_parquet, "r.parquet"),
                                 (res.to_mat, SimResult.read_mat, "r.mat")):
        back = reader(writer(tmp_path / name))
        assert back.columns == res.columns
        assert back.units == res.units
        np.testing.assert_allclose(back.frame.to_numpy(), res.frame.to_numpy(), rtol=1e-8)
        assert back.meta["scenario"] == {"name": "test"}


def test_mat_file_reads_in_scipy_as_matlab_would(res, tmp_path):
    from scipy.io import loadmat

    m = loadmat(res.to_mat(tmp_path / "r.mat"), squeeze_me=True)
    np.testing.assert_allclose(m["time"], res.time)
    np.testing.assert_allclose(m["yaw_rate"], res.array("yaw_rate"))
    assert str(m["units"]["yaw_rate"]) == "rad/s"
    with pytest.raises(vd.ParameterError, match=".mat"):
        res.to_mat(tmp_path / "r.txt")


def test_mat_names_are_made_valid(tmp_path):
    t = np.arange(3.0)
    r = SimResult(t, {"1st-col": t, "time2": t}, {"1st-col": "m", "time2": "s"})
    m = r.to_mat(tmp_path / "a.mat")
    back = SimResult.read_mat(m)
    assert back.columns == ["1st-col", "time2"]


def test_bicycle_step_final_yaw_rate_is_the_closed_form_gain():
    """ME 513 Steady-State Yaw Velocity Gain through the Series API."""
    bike = vd.handling.Bicycle(mass=1400, yaw_inertia=1750, a=1.42, b=1.03, cf=60e3, cr=100e3)
    res = bike.simulate(speed=25.0, steer=vd.maneuvers.step(amplitude=0.02), t_end=6.0)
    assert res["yaw_rate"].iloc[-1] == pytest.approx(bike.yaw_rate_gain(25.0) * 0.02, rel=1e-4)


def test_from_array_equals_the_column_dict_and_shares_the_block():
    t = np.array([0.0, 0.1, 0.2])
    values = np.arange(6.0).reshape(3, 2)
    units = {"a": "m", "b": "rad"}
    fast = SimResult.from_array(t, values, ["a", "b"], units, {"k": 1})
    slow = SimResult(t, {"a": values[:, 0], "b": values[:, 1]}, units, {"k": 1})
    pd.testing.assert_frame_equal(fast.frame, slow.frame)
    assert fast.unit("b") == "rad" and fast.meta["k"] == 1
    assert np.shares_memory(fast.array("a"), values)  # no copy of the rows
    with pytest.raises(ParameterError, match="values"):
        SimResult.from_array(t, values[:2], ["a", "b"], units)
    with pytest.raises(ParameterError, match="values"):
        SimResult.from_array(t, values.astype(np.float32), ["a", "b"], units)
    with pytest.raises(ParameterError, match="units"):
        SimResult.from_array(t, values, ["a", "c"], units)
