"""Plausibility checks of vehicles that pass their fields' range checks (issue 15).

Each case builds a shipped preset with one value moved to where the car makes no physical
sense and checks the error or the PlausibilityWarning, the field it names and the derived
figure it prints (computed here from the closed forms, not read from the code)."""

from __future__ import annotations

import math
import re
import warnings

import pytest

import vehdyn as vd
from vehdyn import ParameterError, PlausibilityWarning

G = 9.80665


@pytest.mark.parametrize("name", vd.list_presets())
def test_presets_raise_no_plausibility_warning(name):
    with warnings.catch_warnings():
        warnings.simplefilter("error", PlausibilityWarning)
        vd.load_vehicle(name)


def test_sprung_cg_outside_wheelbase_is_an_error():
    car = vd.load_vehicle("me513-sedan")
    # rear share of the total mass m a / L = 1400 * 1.42 / 2.45 = 811.4 kg
    share = car.mass * car.a / car.wheelbase
    assert share == pytest.approx(811.43, abs=0.01)
    with pytest.raises(ParameterError, match=r"Vehicle\.rear\.unsprung_mass.*811\.4 kg"):
        car.replace(rear=car.rear.replace(unsprung_mass=share + 1.0))
    car.replace(rear=car.rear.replace(unsprung_mass=share - 100.0))  # inside: accepted


def test_sprung_cg_below_ground_is_an_error():
    car = vd.load_vehicle("me513-sedan")
    # h_s = (h m - r m_u) / m_s <= 0 when h <= r m_u / m = 0.30 * 150 / 1400 = 0.0321 m
    with pytest.raises(ParameterError, match=r"Vehicle\.cg_height"):
        car.replace(cg_height=0.03)
    car.replace(cg_height=0.04, front=car.front.replace(roll_centre_height=0.0),
                rear=car.rear.replace(roll_centre_height=0.0))


def test_roll_centre_above_cg_warns_with_the_field():
    car = vd.load_vehicle("me513-sedan")
    with pytest.warns(PlausibilityWarning, match=r"Vehicle\.front\.roll_centre_height = 0\.9"):
        car.replace(front=car.front.replace(roll_centre_height=0.9),
                    rear=car.rear.replace(roll_centre_height=0.8))


def test_soft_springs_warn_with_the_sag():
    car = vd.load_vehicle("me513-sedan")
    k = 2000.0
    a_s, b_s, _ = car.sprung_cg()
    sag = 0.5 * car.sprung_mass * G * b_s / car.wheelbase / k  # wheel rate = k (no spring track)
    with pytest.warns(PlausibilityWarning) as rec:
        car.replace(front=car.front.replace(spring_stiffness=k))
    msg = str(rec[0].message)
    assert msg.startswith("Vehicle.front.spring_stiffness = 2000")
    printed = float(re.search(r"by ([0-9.]+) m", msg).group(1))
    assert printed == pytest.approx(sag, rel=5e-3)  # printed to 3 figures
    f = float(re.search(r"about ([0-9.]+) Hz", msg).group(1))
    assert f == pytest.approx(math.sqrt(G / sag) / (2 * math.pi), rel=0.05)


def test_tiny_yaw_inertia_warns_with_the_dynamic_index():
    car = vd.load_vehicle("me513-sedan")
    with pytest.warns(PlausibilityWarning, match=r"Vehicle\.yaw_inertia = 100: dynamic index "
                      r"J/\(m a b\) = 0\.0488"):
        car.replace(yaw_inertia=100.0)  # 100 / (1400 * 1.42 * 1.03) = 0.04884 (3 figures)


@pytest.mark.parametrize("field,value", [("roll_inertia", 1e-3), ("pitch_inertia", 1e9)])
def test_absurd_body_inertias_warn(field, value):
    car = vd.load_vehicle("me513-sedan")
    with pytest.warns(PlausibilityWarning, match=rf"Vehicle\.{field}"):
        car.replace(**{field: value})


def test_spring_track_wider_than_track_is_an_error():
    car = vd.load_vehicle("me513-sedan")
    with pytest.raises(ParameterError, match=r"Axle\.spring_track.*track \(1\.48 m\)"):
        car.front.replace(spring_track=1.6)


def test_warning_from_a_file_names_the_field(tmp_path):
    text = (vd.params.preset_path("me513-sedan").read_text()
            .replace('yaw_inertia = "1750 kg m^2"', 'yaw_inertia = "10 kg m^2"'))
    p = tmp_path / "car.toml"
    p.write_text(text)
    with pytest.warns(PlausibilityWarning, match=r"Vehicle\.yaw_inertia = 10:"):
        vd.load_vehicle(p)
