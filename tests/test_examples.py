"""Every script of ``examples/`` runs and writes its figures (into a temporary folder).

The examples check their own numbers against closed forms or limiting cases (an ``assert``
in each: the characteristic speed halves the neutral car's gain, the zero-sideslip 4WS law
has zero sideslip, the quarter car's rms from the PSD matches a time-domain run within the
scatter of a finite random road, the weighted rms doubles with each ISO 8608 class, a gust
from the left pushes the car to the right, the closed-form damping optima are the minima of
the closed-form mean squares...). A failing assert fails the test.
"""

from __future__ import annotations

import runpy
import sys
from pathlib import Path

import pytest

EXAMPLES = Path(__file__).resolve().parent.parent / "examples"

#: The course's chapters and the example that covers each (issue 14).
CHAPTERS = {
    "tire curves from a .tir": "01_tire_curves_from_tir.py",
    "understeer and critical speed": "02_understeer_critical_speed.py",
    "four-wheel steering": "03_four_wheel_steering.py",
    "trailer stability": "04_trailer_stability.py",
    "roll and load transfer": "05_roll_and_load_transfer.py",
    "quarter car on an ISO road": "06_quarter_car_iso_road.py",
    "ISO 2631 verdict": "07_iso2631_verdict.py",
    "full-vehicle crosswind": "08_full_vehicle_crosswind.py",
    "AFS study with a user's own controller": "09_afs_study_own_controller.py",
    "suspension design": "10_suspension_design.py",
    "longitudinal performance": "11_longitudinal_performance.py",
}

SCRIPTS = sorted(p.name for p in EXAMPLES.glob("[0-9][0-9]_*.py"))


def test_every_chapter_has_an_example():
    for chapter, name in CHAPTERS.items():
        assert (EXAMPLES / name).is_file(), chapter
    assert set(CHAPTERS.values()) <= set(SCRIPTS)


@pytest.mark.parametrize("name", SCRIPTS)
def test_example_runs(name, tmp_path, monkeypatch, capsys):
    monkeypatch.setattr(sys, "argv", [name, str(tmp_path)])
    monkeypatch.syspath_prepend(str(EXAMPLES))
    runpy.run_path(str(EXAMPLES / name), run_name="__main__")
    out = capsys.readouterr().out
    assert out.strip(), "an example prints what it found"
    # (a hidden file such as the folder's write lock, .vehdyn.lock, is not a result)
    written = [p for p in tmp_path.rglob("*") if p.is_file() and not p.name.startswith(".")]
    assert written, "an example writes its figures into the folder it is given"
    assert all(p.stat().st_size > 0 for p in written)
    assert all(str(tmp_path) in line or not line.startswith("/")
               for line in out.splitlines())  # nothing written outside the folder
