"""The numbers ``docs/afs-study.md`` quotes, measured from the code and written into the doc.

Every table of study results in the doc sits between ``<!-- results:NAME -->`` and
``<!-- /results:NAME -->`` markers; :func:`update_doc` replaces what lies between them. The
tables come from the studies' own ``summary`` (:func:`study_blocks`) and from a sensitivity
run of the lane-change driver (:func:`driver_sensitivity`). After a change of the model::

    python -m vehdyn.study.doc_numbers docs/afs-study.md

runs the default and the lane-change studies and the sensitivity runs (a few minutes on one
core) and rewrites the tables (``--default-out DIR`` reads ``DIR/summary.csv`` of a previous
``vehdyn run`` instead of running the default study again).
"""

from __future__ import annotations

import math
import re
from dataclasses import replace
from pathlib import Path as FsPath

import numpy as np

from ..errors import ParameterError
from ..io import write_text

__all__ = ["markdown_table", "study_blocks", "driver_sensitivity", "update_doc", "main"]

_GUST = ("crosswind",)


def markdown_table(header, rows) -> str:
    """A GitHub-flavoured Markdown table (header and rows of strings)."""
    out = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    out += ["| " + " | ".join(str(c) for c in r) + " |" for r in rows]
    return "\n".join(out)


def _f(v, fmt):
    v = float(v)
    return "–" if not math.isfinite(v) else fmt.format(v)


def _cell(row, with_cones=False):
    txt = (f"{_f(row['peak_lateral_deviation'], '{:.3g}')} / "
           f"{_f(row['peak_yaw_rate_error'], '{:.3g}')}")
    if with_cones:
        txt += f" / {int(row['cones_hit'])}"
    if str(row.get("status", "ok")) != "ok":
        txt += f" ({row['status']})"
    return txt


def _grid(summary, cases, systems, fn):
    rows = []
    for case in cases:
        g = summary[summary["case"] == case].set_index("steering")
        rows.append([case] + [fn(g.loc[s]) if s in g.index else "" for s in systems])
    return rows


def study_blocks(summary, name="default") -> dict:
    """Markdown tables of a study's summary (a DataFrame as ``summary.csv`` holds it).

    Blocks ``NAME-gust`` (crosswind cases: peak lateral deviation [m] / peak yaw-rate error
    [rad/s]), ``NAME-manoeuvres`` (the others, with cones hit), ``NAME-sideslip`` (peak
    sideslip / peak AFS angle [deg]), ``NAME-reduction`` (percent reduction of the peak
    deviation and the peak yaw-rate error against conventional steering) and
    ``NAME-adhesion`` (the lowest true adhesion and the lowest adhesion each AFS reference
    model used).
    """
    cases = list(dict.fromkeys(summary["case"]))
    systems = list(dict.fromkeys(summary["steering"]))
    afs = [s for s in systems if s != "conventional"]
    gust = [c for c in cases if c.startswith(_GUST)]
    other = [c for c in cases if c not in gust]
    blocks = {}
    if gust:
        blocks[f"{name}-gust"] = markdown_table(["case"] + systems,
                                                _grid(summary, gust, systems, _cell))
    if other:
        blocks[f"{name}-manoeuvres"] = markdown_table(
            ["case"] + systems, _grid(summary, other, systems, lambda r: _cell(r, True)))
    blocks[f"{name}-sideslip"] = markdown_table(
        ["case"] + systems,
        _grid(summary, cases, systems,
              lambda r: f"{_f(math.degrees(float(r['peak_sideslip'])), '{:.2f}')} / "
                        f"{_f(math.degrees(float(r['peak_afs_angle'])), '{:.2f}')}"))
    if "conventional" in systems and afs:
        def red(case, s, m):
            g = summary[summary["case"] == case].set_index("steering")
            base = float(g.loc["conventional", m])
            return 100.0 * (base - float(g.loc[s, m])) / base if base > 0 else float("nan")

        rows = [[c] + [f"{_f(red(c, s, 'peak_lateral_deviation'), '{:+.0f}')} / "
                       f"{_f(red(c, s, 'peak_yaw_rate_error'), '{:+.0f}')}" for s in afs]
                for c in cases]
        blocks[f"{name}-reduction"] = markdown_table(["case"] + afs, rows)
    if "min_reference_adhesion" in summary:
        rows = []
        for c in cases:
            g = summary[summary["case"] == c].set_index("steering")
            true_mu = float(g["min_true_adhesion"].min())
            rows.append([c, _f(true_mu, "{:.2f}")]
                        + [f"{_f(g.loc[s, 'min_reference_adhesion'], '{:.2f}')}"
                           + (f" ({_f(g.loc[s, 'saturated_time'], '{:.2f}')} s)"
                              if math.isfinite(float(g.loc[s, "saturated_time"])) else "")
                           for s in afs])
        blocks[f"{name}-adhesion"] = markdown_table(["case", "true mu (min)"] + afs, rows)
    return blocks


def driver_sensitivity(study, case_name="dlc-dry") -> str:
    """Cones hit and peak lateral deviation of the conventional car in the lane change with the
    lane-change driver varied (gain, delay, lag, the line's end): a Markdown table."""
    from ..control import SteeringSystem
    from ..errors import SimulationError
    from ..maneuvers.paths import iso3888_1
    from .definition import TRACK_START
    from .full_vehicle_case import simulate_case
    from .metrics import cones_hit, lateral_deviation

    case = next((c for c in study.cases if c.name == case_name), None)
    if case is None:
        raise ParameterError("case_name", case_name, "a case of the study")
    d0 = case.driver
    variants = [("as shipped", {}, 3.0), ("gain +10 %", {"gain": 1.1 * d0.gain}, 3.0),
                ("gain -10 %", {"gain": 0.9 * d0.gain}, 3.0),
                ("delay 0.12 s", {"delay": 0.12}, 3.0), ("lag 0.07 s", {"lag": 0.07}, 3.0),
                ("line ends 1 m sooner", {}, 2.0), ("line ends 0.5 m later", {}, 3.5)]
    rows = []
    for label, kw, late in variants:
        track = iso3888_1(study.vehicle_width, x_start=TRACK_START, lead_in=TRACK_START + 20,
                          transition_late=late)
        drv = replace(d0, path=track.path, **kw)
        system = SteeringSystem(driver=drv, afs=None, reference=study.reference,
                                sample_time=study.sample_time)
        status = "ok"
        try:
            res = simulate_case(study, case, system)
        except SimulationError as exc:
            res, status = exc.result, exc.reason
        b = study.body()
        n = cones_hit(res, track.cones, b["length_front"], b["length_rear"], b["width"])
        dev = float(np.max(np.abs(lateral_deviation(res, track.path))))
        rows.append([label, str(n), f"{dev:.3f}", status])
    return markdown_table(["lane-change driver", "cones hit", "peak deviation [m]", "status"],
                          rows)


def update_doc(path, blocks: dict) -> list:
    """Replace the text between ``<!-- results:NAME -->`` and ``<!-- /results:NAME -->`` in the
    file ``path`` by ``blocks[NAME]``; returns the names replaced. A block whose markers the
    file lacks is skipped; markers without a block are left as they are."""
    p = FsPath(path)
    if not p.is_file():
        raise ParameterError("path", str(path), "an existing Markdown file")
    text = p.read_text()
    done = []
    for name, table in blocks.items():
        pat = re.compile(rf"(<!-- results:{re.escape(name)} -->)\n(?:.*?\n)?"
                         rf"(<!-- /results:{re.escape(name)} -->)", re.S)
        text, n = pat.subn(lambda m, t=table: f"{m.group(1)}\n{t}\n{m.group(2)}", text)
        if n:
            done.append(name)
    write_text(p, text)  # atomic (vehdyn.io)
    return done


def main(argv=None) -> int:
    """``python -m vehdyn.study.doc_numbers DOC [--default-out DIR]``: rewrite DOC's tables."""
    import argparse

    import pandas as pd

    from .definition import load_study
    from .runner import run_study

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("doc")
    ap.add_argument("--default-out", default=None,
                    help="folder of a previous `vehdyn run` (reads its summary.csv)")
    args = ap.parse_args(argv)
    blocks = {}
    if args.default_out:
        summary = pd.read_csv(FsPath(args.default_out) / "summary.csv")
    else:
        summary = run_study(load_study("default")).summary
    blocks.update(study_blocks(summary, "default"))
    blocks.update(study_blocks(run_study(load_study("lane-change")).summary, "lane-change"))
    blocks["sensitivity"] = driver_sensitivity(load_study("default"))
    done = update_doc(args.doc, blocks)
    print("rewrote", ", ".join(done))
    return 0


if __name__ == "__main__":  # pragma: no cover
    raise SystemExit(main())
