"""The study's output folder: summary.csv, units, improvement table, figures and index.html.

``index.html`` references the PNG figures next to it by relative paths, prints the summary
and improvement tables with the unit of every column, says for every steering system which
adhesion input its reference model had (estimate, oracle upper bound, fixed nominal) and
which signals the car measures and which only the simulator knows, and carries a small
script that marks the page (``<body data-images="ok">`` and the text of ``#image-status``)
once every image has loaded with a non-zero natural width (the browser test reads that
marker). ``results.md`` holds the headline tables in Markdown; :func:`update_study_doc`
rewrites the marked tables of ``docs/afs-study.md`` from a ``summary.csv``.
"""

from __future__ import annotations

import html
import json
import math
from pathlib import Path

from .._validate import output_folder
from ..control.adhesion import ADHESION_DESCRIPTIONS
from ..control.kernels import MEASUREMENTS
from ..conventions import GRAVITY
from ..errors import ParameterError
from ..handling import Bicycle
from ..io import atomic_path, folder_lock, write_text
from ..study.metrics import METRIC_DESCRIPTIONS

__all__ = ["write_study_report", "render_study_html", "render_results_markdown",
           "update_study_doc"]

_CSS = """
body{font-family:system-ui,sans-serif;margin:1.5em auto;max-width:1150px;color:#222}
table{border-collapse:collapse;font-size:13px;margin:0.5em 0 1.5em}
th,td{border:1px solid #bbb;padding:3px 6px;text-align:right}
th{background:#eee} td.l,th.l{text-align:left;white-space:nowrap}
.better{background:#e3f5e3} .worse{background:#fbe3e3}
img{max-width:100%;border:1px solid #ddd;margin:4px 0}
code{background:#f4f4f4;padding:0 3px}
#image-status{display:none;background:#fbe3e3;padding:4px}
nav ul{font-size:14px} nav ul ul{columns:3} td.warn{background:#fff1d6}
.scroll{overflow-x:auto}
"""

_SCRIPT = """
<script>
function vehdynCheckImages(){
  var imgs=document.images, bad=0;
  for(var i=0;i<imgs.length;i++){ if(!(imgs[i].complete && imgs[i].naturalWidth>0)) bad++; }
  document.body.setAttribute('data-images', bad===0 ? 'ok' : 'failed:'+bad);
  document.body.setAttribute('data-image-count', String(imgs.length));
  if(bad>0){ var s=document.getElementById('image-status');
    s.textContent=bad+' of '+imgs.length+' figures could not be loaded: the files next to '
      +'index.html are missing'; s.style.display='block'; }
}
window.addEventListener('load', vehdynCheckImages);
</script>
"""

# columns shown in the HTML summary, with the display scale and unit
_DISPLAY = [
    ("peak_lateral_deviation", 1.0, "m", "{:.3f}"),
    ("final_lateral_deviation", 1.0, "m", "{:.3f}"),
    ("peak_yaw_rate_error", 1.0, "rad/s", "{:.4f}"),
    ("peak_sideslip", 180.0 / math.pi, "deg", "{:.2f}"),
    ("peak_lateral_acceleration", 1.0, "m/s²", "{:.2f}"),
    ("peak_afs_angle", 180.0 / math.pi, "deg", "{:.2f}"),
    ("peak_afs_rate", 180.0 / math.pi, "deg/s", "{:.1f}"),
    ("peak_steering_wheel_angle", 180.0 / math.pi, "deg", "{:.1f}"),
    ("rms_steering_wheel_rate", 180.0 / math.pi, "deg/s", "{:.1f}"),
    ("cones_hit", 1.0, "-", "{:.0f}"),
    ("min_reference_adhesion", 1.0, "-", "{:.2f}"),
    ("min_true_adhesion", 1.0, "-", "{:.2f}"),
]

#: How the page names each adhesion input.
ADHESION_LABELS = {"estimate": "estimate", "oracle": "oracle (upper bound)",
                   "nominal": "fixed nominal", "none": "none (no reference model)"}


def _num(fmt, value, scale=1.0) -> str:
    v = float(value)
    return "&ndash;" if not math.isfinite(v) else fmt.format(v * scale)


def _esc(x) -> str:
    return html.escape(str(x))


#: Summary columns that only an AFS run has (a dash for conventional steering).
_AFS_ONLY = {"peak_afs_angle", "peak_afs_rate", "min_reference_adhesion"}


def _applies(column: str, row, tracks: dict) -> bool:
    """Whether ``column`` means something for this row (AFS metrics of a conventional car,
    cones on a road without cones do not)."""
    if column in _AFS_ONLY and row["steering"] == "conventional":
        return False
    return not (column == "cones_hit" and not tracks.get(row["case"], False))


def _summary_table(summary, tracks: dict | None = None) -> str:
    """The summary table; ``tracks`` maps a case name to whether it has a cone track."""
    tracks = tracks if tracks is not None else {}
    head = "".join(f"<th title='{_esc(METRIC_DESCRIPTIONS.get(c, ''))}'>"
                   f"{_esc(c.replace('_', ' '))}<br>[{_esc(u)}]</th>"
                   for c, _, u, _ in _DISPLAY)
    rows = []
    for _, row in summary.iterrows():
        cells = "".join(f"<td>{_num(f, row[c], s) if _applies(c, row, tracks) else '&ndash;'}"
                        "</td>" for c, s, _, f in _DISPLAY if c in row)
        status = str(row["status"]) if "status" in row else "ok"
        cls = "l" if status == "ok" else "l warn"
        adh = ADHESION_LABELS.get(str(row.get("adhesion_input", "")), "")
        rows.append(f"<tr><td class=l>{_esc(row['case'])}</td>"
                    f"<td class=l>{_esc(row['steering'])}</td><td class=l>{_esc(adh)}</td>"
                    f"{cells}<td class='{cls}'>{_esc(status)}</td></tr>")
    return (f"<table id=summary><tr><th class=l>case</th><th class=l>steering</th>"
            f"<th class=l>adhesion input</th>{head}<th class=l>status</th></tr>"
            + "".join(rows) + "</table>")


def _columns_table() -> str:
    """The meaning of every column of the summary and improvement tables."""
    names = (["case", "steering", "adhesion_input"] + [c for c, *_ in _DISPLAY]
             + ["status"])
    rows = "".join(f"<tr><td class=l>{_esc(c.replace('_', ' '))}</td>"
                   f"<td class=l>{_esc(METRIC_DESCRIPTIONS.get(c, ''))}</td></tr>"
                   for c in names)
    return ("<table id=columns><tr><th class=l>column</th><th class=l>meaning</th></tr>"
            f"{rows}<tr><td class=l>&ndash;</td><td class=l>the metric does not apply "
            "(an AFS quantity of conventional steering, cones on a road without cones), or "
            "the value is not defined</td></tr></table>")


def _vehicle_table(car) -> str:
    """The vehicle's main parameters (SI, angles in degrees)."""
    def g(obj, *names, default=None):
        for n in names:
            obj = getattr(obj, n, None)
            if obj is None:
                return default
        return obj

    rows = [("mass", g(car, "mass"), "kg", "{:.0f}"),
            ("sprung mass", g(car, "sprung_mass"), "kg", "{:.0f}"),
            ("yaw inertia", g(car, "yaw_inertia"), "kg m²", "{:.0f}"),
            ("roll inertia", g(car, "roll_inertia"), "kg m²", "{:.0f}"),
            ("CG to front axle a", g(car, "a"), "m", "{:.3f}"),
            ("CG to rear axle b", g(car, "b"), "m", "{:.3f}"),
            ("wheelbase", g(car, "wheelbase"), "m", "{:.3f}"),
            ("CG height", g(car, "cg_height"), "m", "{:.3f}"),
            ("track front / rear", (g(car, "front", "track"), g(car, "rear", "track")), "m",
             "{:.3f}"),
            ("tire model front / rear", (g(car, "front", "tire", "model"),
                                         g(car, "rear", "tire", "model")), "-", "{}")]
    cf, cr = car.axle_cornering_stiffness
    rows.append(("axle cornering stiffness front / rear (static loads)", (cf, cr), "N/rad",
                 "{:.0f}"))
    rows += [("roll stiffness front / rear", (g(car, "front", "roll_stiffness"),
                                              g(car, "rear", "roll_stiffness")), "N m/rad",
              "{:.0f}"),
             ("steering ratio", g(car, "steering", "ratio"), "-", "{:.1f}"),
             ("aerodynamic side-force coefficient", g(car, "aero", "side_force_coefficient"),
              "-", "{:.2f}"),
             ("frontal area", g(car, "aero", "frontal_area"), "m²", "{:.2f}")]
    k = Bicycle.from_vehicle(car).understeer_gradient
    rows.append(("understeer gradient (bicycle model)", math.degrees(k) * GRAVITY, "deg/g",
                 "{:.2f}"))
    out = []
    for name, val, unit, fmt in rows:
        if val is None or (isinstance(val, tuple) and any(v is None for v in val)):
            continue
        txt = (" / ".join(fmt.format(v) for v in val) if isinstance(val, tuple)
               else fmt.format(val))
        out.append(f"<tr><td class=l>{_esc(name)}</td><td>{_esc(txt)}</td>"
                   f"<td class=l>{_esc(unit)}</td></tr>")
    return ("<table id=vehicle><tr><th class=l>parameter</th><th>value</th>"
            f"<th class=l>unit</th></tr>{''.join(out)}</table>")


def _improvement_table(improvement) -> str:
    cols = [c for c in improvement.columns if c.endswith("_reduction")]
    head = "".join(f"<th>{_esc(c[:-10].replace('_', ' '))}<br>[% reduction]</th>"
                   for c in cols)
    rows = []
    for _, row in improvement.iterrows():
        cells = []
        for c in cols:
            v = float(row[c])
            cls = "" if not math.isfinite(v) else ("better" if v > 0 else "worse")
            txt = "n/a" if not math.isfinite(v) else f"{v:+.1f}"
            cells.append(f"<td class='{cls}'>{txt}</td>")
        adh = ADHESION_LABELS.get(str(row.get("adhesion_input", "")), "")
        rows.append(f"<tr><td class=l>{_esc(row['case'])}</td>"
                    f"<td class=l>{_esc(row['steering'])}</td><td class=l>{_esc(adh)}</td>"
                    f"{''.join(cells)}</tr>")
    return (f"<table id=improvement><tr><th class=l>case</th><th class=l>steering</th>"
            f"<th class=l>adhesion input</th>{head}</tr>" + "".join(rows) + "</table>")


def _adhesion_section(st) -> str:
    """Which adhesion input each steering system's reference model has, the estimator's
    parameters, and what the car measures against what only the simulator knows."""
    sys_rows = []
    for name in st.steering:
        if name == "conventional":
            src, text = "none", "no AFS: the driver's angle through the steering ratio"
        else:
            parts = name.split("-")
            src = parts[2] if len(parts) > 2 else "estimate"
            text = ADHESION_DESCRIPTIONS[src]
        sys_rows.append(f"<tr><td class=l><code>{_esc(name)}</code></td>"
                        f"<td class=l>{_esc(ADHESION_LABELS[src])}</td>"
                        f"<td class=l>{_esc(text)}</td></tr>")
    est = st.reference.estimator
    meas_rows = "".join(
        f"<tr><td class=l>{_esc(name)}</td><td class=l>{_esc(source)}</td>"
        f"<td class=l>{_esc(reader)}</td></tr>"
        for _, name, source, reader in MEASUREMENTS if reader != "nothing")
    return f"""<h2 id="adhesion">Adhesion input: what the car measures, what only the simulator
knows</h2>
<p>The reference model bounds the desired yaw rate by {st.reference.margin:g} &mu; g / U.
A car does not know the road's &mu;: <code>afs-pid</code> and <code>afs-lqr</code> use an
<b>estimate</b> from measured signals only (<code>vehdyn.control.adhesion</code>: a linear
bicycle of the same car on a high-adhesion road, driven by the road-wheel angle, against the
measured yaw rate and lateral acceleration; read as saturated when the measurement falls short
by more than {est.fraction:g} of the linear response and {est.floor:g} m/s&sup2;, the estimate
is then the adhesion in use &radic;(a<sub>x</sub>&sup2; + a<sub>y</sub>&sup2;)/g held at its
recent peak ({est.peak_time:g} s) over {est.limit_utilisation:g}; otherwise it recovers toward
the nominal {est.nominal:g} by the factor e per {est.recovery_time:g} s, never below
{est.minimum:g}). <code>afs-*-oracle</code> is the same law given the simulator's true friction
under the front axle: an <b>upper bound</b> of what an estimate could give, not a controller a
car can have.</p>
<table id=adhesion-inputs><tr><th class=l>steering</th><th class=l>adhesion input</th>
<th class=l>what the reference model's friction bound is given</th></tr>
{''.join(sys_rows)}</table>
<p>The signals the controllers read (the <code>MEAS_*</code> vector of
<code>vehdyn.control.kernels</code>):</p>
<table id=measurements><tr><th class=l>signal</th><th class=l>where it comes from</th>
<th class=l>read by</th></tr>{meas_rows}</table>
<p>The yaw-rate error of every system is measured against one yardstick: the reference
model of the driver's own steering bounded by the <b>true</b> adhesion (the evaluation may
know what the simulator knows). The oracle's reference is that yardstick, so it has an
advantage on this metric by construction. <code>min reference adhesion</code> is the lowest
adhesion the system's reference model used (the estimate replayed from the logged 10 ms
signals), <code>min true adhesion</code> the simulator's.</p>
"""


def _units_table(units) -> str:
    rows = "".join(f"<tr><td class=l><code>{_esc(c)}</code></td><td class=l>{_esc(u)}</td>"
                   f"<td class=l>{_esc(METRIC_DESCRIPTIONS.get(c, ''))}</td></tr>"
                   for c, u in units.items())
    return ("<table id=units><tr><th class=l>summary.csv column</th><th class=l>unit</th>"
            f"<th class=l>meaning</th></tr>{rows}</table>")


def _case_text(case) -> str:
    parts = [f"{case.speed * 3.6:.0f} km/h for {case.duration:g} s",
             f"driver: {case.driver.describe()['type']}", f"path: {case.path_kind}"]
    if case.wind is not None:
        w = case.wind
        parts.append(f"gust {w.speed:g} m/s toward {math.degrees(w.direction):.0f} deg "
                     f"over X = {w.x_start:g}..{w.x_end:g} m ({w.ramp:g} m ramps)")
    if case.friction is not None:
        parts.append("road: " + ", ".join(f"{k} = {v}" for k, v in case.friction.items()))
    if case.braking is not None:
        parts.append(f"braking {case.braking.torque:g} N m from {case.braking.start:g} s")
    return "; ".join(parts)


def _check_result(sr) -> None:
    from ..study.runner import StudyResult

    if not isinstance(sr, StudyResult):
        raise ParameterError("sr", type(sr).__name__,
                             "a vehdyn.study.StudyResult (from vehdyn.study.run_study)")


def _source_name(source) -> str:
    """A study's source as the page shows it: the file name, never the folder it is in."""
    if not source:
        return ""
    return Path(str(source)).name


def render_study_html(sr, figures: dict, extra: dict | None = None) -> str:
    """The page's HTML: ``figures`` maps a case name to its figure file names
    (``"_overview"``: the improvement chart, ``"_animation"``: the animation file and its
    caption)."""
    _check_result(sr)
    if not isinstance(figures, dict):
        raise ParameterError("figures", type(figures).__name__,
                             "a dict of case name -> figure file names")
    st = sr.study
    extra = extra or {}
    limits = st.pid.limits
    model = sr.runs[0].result.meta.get("model", "") if sr.runs else ""
    tracks = {c.name: st.track(c)[1] is not None for c in st.cases}
    cases_html = []
    toc_cases = []
    for case in st.cases:
        anchor = f"case-{case.name}"
        imgs = "".join(f"<img src='{_esc(f)}' alt='{_esc(case.name)} {_esc(f)}'>"
                       for f in figures.get(case.name, []))
        toc_cases.append(f"<li><a href='#{_esc(anchor)}'>{_esc(case.name)}</a></li>")
        cases_html.append(f"<h3 id='{_esc(anchor)}'>{_esc(case.name)}</h3>"
                          f"<p>{_esc(case.description)}<br><small>{_esc(_case_text(case))}"
                          f"</small></p>{imgs}")
    overview = "".join(f"<img src='{_esc(f)}' alt='{_esc(f)}'>"
                       for f in figures.get("_overview", []))
    anim = figures.get("_animation")
    anim_html = ""
    if anim:
        anim_html = (f"<h2 id='animation'>Top view</h2><p>{_esc(anim[1])}</p>"
                     f"<img src='{_esc(anim[0])}' alt='top-view animation'>")
    n_bad = int((sr.summary["status"] != "ok").sum()) if "status" in sr.summary else 0
    status_note = ""
    if n_bad:
        status_note = (f"<p class=warn><b>{n_bad} of {len(sr.summary)} runs left the range "
                       "the comparison is meant for</b> (status column): their metrics "
                       "describe a car out of control and are not a controller's "
                       "performance.</p>")
    toc = ("<nav><ul><li><a href='#summary-section'>Summary</a></li>"
           "<li><a href='#columns-section'>What the columns mean</a></li>"
           "<li><a href='#improvement-section'>Improvement of AFS</a></li>"
           "<li><a href='#adhesion'>Adhesion input</a></li>"
           "<li><a href='#vehicle-section'>Vehicle</a></li>"
           + ("<li><a href='#animation'>Top view</a></li>" if anim_html else "")
           + "<li><a href='#cases'>Cases</a><ul>" + "".join(toc_cases) + "</ul></li>"
           "<li><a href='#units-section'>Units of summary.csv</a></li></ul></nav>")
    src = _source_name(st.source)
    return f"""<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8">
<title>vehdyn study: {_esc(st.name)}</title><style>{_CSS}</style></head>
<body data-images="pending">
<h1>Active front steering against conventional steering</h1>
<p>{_esc(st.description)}</p>
<p>Study <code>{_esc(st.name)}</code>{f' ({_esc(src)})' if src else ''}; vehicle
<code>{_esc(getattr(st.vehicle, 'name', ''))}</code>, model {_esc(model)}, integration
step {st.dt * 1e3:g} ms, controller sample time {st.sample_time * 1e3:g} ms;
AFS actuator limits {math.degrees(limits.max_angle):g} deg and
{math.degrees(limits.max_rate):g} deg/s at the road wheels.
{len(sr.runs)} runs in {sr.wall_time:.1f} s. {_esc(extra.get('note', ''))}</p>
<p id="image-status"></p>
{toc}
<h2 id="summary-section">Summary</h2>
{status_note}
<div class=scroll>{_summary_table(sr.summary, tracks)}</div>
<h2 id="columns-section">What the columns mean</h2>
{_columns_table()}
<h2 id="improvement-section">Improvement of AFS against conventional steering</h2>
<p>Percent reduction <code>100 (conventional - AFS) / conventional</code> per case: positive
(green) is better with AFS; n/a where the conventional car's value is too small for a
percentage.</p>
<div class=scroll>{_improvement_table(sr.improvement)}</div>
{_adhesion_section(st)}
<h2 id="vehicle-section">Vehicle <code>{_esc(getattr(st.vehicle, 'name', ''))}</code></h2>
<p>{_esc(getattr(st.vehicle, 'description', ''))}</p>
{_vehicle_table(st.vehicle)}
{overview}
{anim_html}
<h2 id="cases">Cases</h2>
{''.join(cases_html)}
<h2 id="units-section">Units of summary.csv</h2>
<p>summary.csv holds SI values (angles in rad); the tables above show angles in degrees.
The units are also in <code>summary_units.json</code>.</p>
{_units_table(sr.units)}
{_SCRIPT}
</body></html>
"""


def render_results_markdown(sr) -> str:
    """``results.md``: the study's tables as ``docs/afs-study.md`` quotes them
    (:func:`vehdyn.study.doc_numbers.study_blocks`), each under its block name."""
    from ..study.doc_numbers import study_blocks

    _check_result(sr)
    parts = [f"# Results of study `{sr.study.name}`", "",
             "Cells: peak lateral deviation [m] / peak yaw-rate error [rad/s] (/ cones hit); "
             "reductions in % against conventional steering; adhesion: the lowest the "
             "reference model used (seconds read as saturated).", ""]
    for name, table in study_blocks(sr.summary, sr.study.name).items():
        parts += [f"## {name}", "", f"<!-- results:{name} -->", table,
                  f"<!-- /results:{name} -->", ""]
    return "\n".join(parts)


def update_study_doc(doc_path, summary_csv, study_name="default") -> list:
    """Rewrite the result tables of ``doc_path`` (``docs/afs-study.md``) from a
    ``summary.csv`` written by ``vehdyn run``; returns the block names replaced."""
    import pandas as pd

    from ..study.doc_numbers import study_blocks, update_doc

    p = Path(summary_csv)
    if not p.is_file():
        raise ParameterError("summary_csv", str(summary_csv), "an existing summary.csv")
    return update_doc(doc_path, study_blocks(pd.read_csv(p), study_name))


def write_study_report(sr, out_dir, dpi: int = 80, note: str = "", animate=None) -> Path:
    """Write summary.csv, summary_units.json, improvement.csv, results.md, the figures and
    index.html.

    ``animate`` is one run of ``sr.runs`` (a :class:`vehdyn.study.RunOutcome`) to show as a
    top-view GIF (``animation.gif``, 8 frames per simulated second) on the page, or None.
    Returns the path of ``index.html``.
    """
    _check_result(sr)
    if isinstance(dpi, bool) or not isinstance(dpi, int) or not 20 <= dpi <= 600:
        raise ParameterError("dpi", dpi, "an integer in [20, 600]")
    if animate is not None and not any(animate is r for r in sr.runs):
        raise ParameterError("animate", type(animate).__name__, "None or one of sr.runs")
    out = output_folder(out_dir)
    with folder_lock(out):  # vehdyn.io: one run's files at a time, each written atomically
        return _write_report(sr, out, dpi, note, animate)


def _write_report(sr, out: Path, dpi: int, note: str, animate) -> Path:
    for name, table in (("summary.csv", sr.summary), ("improvement.csv", sr.improvement)):
        with atomic_path(out / name) as tmp:
            table.to_csv(tmp, index=False)
    write_text(out / "summary_units.json", json.dumps(
        {"units": sr.units, "descriptions": METRIC_DESCRIPTIONS}, indent=1))
    desc = sr.study.describe()
    desc["source"] = _source_name(desc.get("source"))
    write_text(out / "study.json", json.dumps(desc, indent=1, default=str))
    write_text(out / "results.md", render_results_markdown(sr))
    figures = _render_figures(sr, out, dpi, animate)
    page = out / "index.html"
    write_text(page, render_study_html(sr, figures, {"note": note}))
    return page


# The figures of a report, rendered in worker processes where the machine has more than one
# core (matplotlib draws on one core; 21 figures took 6 s of a 11 s warm `vehdyn run`). The
# workers are forked after the runs, so they read the result from memory; each writes its
# files atomically (vehdyn.io) and ignores Ctrl-C, which the parent handles.
_JOB: tuple | None = None


def _figure_tasks(sr, animate) -> list[tuple]:
    tasks = [("case", c.name) for c in sr.study.cases if sr.runs_of(c.name)]
    if animate is not None:  # the slowest task first
        tasks.insert(0, ("animation", next(i for i, r in enumerate(sr.runs) if r is animate)))
    if len(sr.improvement):
        tasks.append(("improvement", None))
    return tasks


def _figure_task(task) -> tuple:
    from ..plots.study import plot_improvement, save_case_plots, save_fixed_layout

    sr, out, dpi = _JOB
    kind, arg = task
    if kind == "case":
        return kind, arg, [p.name for p in save_case_plots(sr.runs_of(arg), out, dpi=dpi)]
    if kind == "improvement":
        p = save_fixed_layout(plot_improvement(sr.improvement), out / "improvement.png",
                              {"left": 0.08, "right": 0.99, "bottom": 0.3, "top": 0.95}, dpi=dpi)
        return kind, arg, [p.name]
    return kind, arg, _write_animation(sr.study, sr.runs[arg], out)


def _worker_init() -> None:
    import signal

    signal.signal(signal.SIGINT, signal.SIG_IGN)


def _render_figures(sr, out: Path, dpi: int, animate) -> dict:
    """``{case name: [file names], "_overview": [...], "_animation": (file, caption)}``."""
    import multiprocessing as mp
    import os

    global _JOB
    tasks = _figure_tasks(sr, animate)
    workers = min(len(tasks), len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity")
                  else (os.cpu_count() or 1))
    _JOB = (sr, out, dpi)
    try:
        if workers > 1 and "fork" in mp.get_all_start_methods():
            from concurrent.futures import ProcessPoolExecutor

            with ProcessPoolExecutor(workers, mp_context=mp.get_context("fork"),
                                     initializer=_worker_init) as pool:
                done = list(pool.map(_figure_task, tasks))
        else:
            done = [_figure_task(t) for t in tasks]
    finally:
        _JOB = None
    figures = {}
    for kind, arg, names in done:
        key = {"case": arg, "improvement": "_overview", "animation": "_animation"}[kind]
        figures[key] = tuple(names) if kind == "animation" else names
    # the page lists the cases in the study's order
    order = [c.name for c in sr.study.cases] + ["_overview", "_animation"]
    return {k: figures[k] for k in order if k in figures}


def _write_animation(study, run, out: Path) -> tuple[str, str]:
    """``animation.gif`` of one run around its event (the cone track or the gust zone, with
    20 m before and 30 m after), 6 frames per simulated second at 64 dpi: light."""
    import numpy as np

    from ..plots.animation import animate_result

    wind = run.case.wind
    gust = None if wind is None else (wind.x_start, wind.x_end)
    x = run.result.array("x")
    t = run.result.time
    if run.track is not None:
        sec = np.asarray(run.track.sections)
        lo, hi = float(sec[:, 0].min()), float(sec[:, 1].max())
    elif gust is not None:
        lo, hi = gust
    else:
        lo, hi = float(x[0]), float(x[-1])
    t0 = float(np.interp(lo - 20.0, x, t))
    t1 = float(np.interp(hi + 30.0, x, t))
    p = animate_result(run.result, out / "animation.gif", fps=6.0, speedup=1.0,
                       t_start=t0, t_end=t1 if t1 > t0 else None, track=run.track,
                       path=run.path, gust=gust, friction=[], body=study.body(), dpi=64,
                       max_frames=90, title=f"{run.case.name}, {run.steering}: top view")
    caption = (f"{run.case.name} with {run.steering}, t = {t0:.1f} to {t1:.1f} s in real time: "
               "the body outline, the wheels at their steer angles, the tire forces (green "
               "arrows), the CG path (red), cones and lane (orange), the gust zone (cyan).")
    return p.name, caption
