"""The vehicle-file cache of vehdyn.params.loader: parse once per process, re-read on change."""

from __future__ import annotations

import os

import vehdyn as vd
from vehdyn.params import loader
from vehdyn.params.loader import preset_path


def test_a_preset_is_parsed_once_and_the_same_frozen_vehicle_is_returned():
    loader.clear_vehicle_cache()
    a = vd.load_vehicle("thesis-sedan")
    b = vd.load_vehicle("thesis-sedan")
    c = vd.load_vehicle(preset_path("thesis-sedan"))
    assert a is b is c
    loader.clear_vehicle_cache()
    d = vd.load_vehicle("thesis-sedan")
    assert d is not a and d == a


def test_a_changed_file_is_parsed_again(tmp_path):
    text = preset_path("me513-sedan").read_text()
    f = tmp_path / "car.toml"
    f.write_text(text)
    first = vd.load_vehicle(f)
    assert vd.load_vehicle(str(f)) is first
    changed = text.replace(f"mass = {_mass_line(text)}", 'mass = "1234 kg"', 1)
    assert changed != text
    f.write_text(changed)
    st = f.stat()
    os.utime(f, ns=(st.st_atime_ns, st.st_mtime_ns + 1_000_000))  # a new mtime even if fast
    second = vd.load_vehicle(f)
    assert second is not first
    assert second.mass == 1234.0 and first.mass != 1234.0


def _mass_line(text: str) -> str:
    for line in text.splitlines():
        if line.strip().startswith("mass ="):
            return line.split("=", 1)[1].strip()
    raise AssertionError("preset without a mass line")
