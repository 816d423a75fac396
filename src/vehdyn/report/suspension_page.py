"""The passive-versus-active suspension page (HTML with its figures), written by
``vehdyn suspension active --example 7.3 --out DIR``.

``index.html`` holds the Example 7.3 table (passive and active natural frequencies and damping
ratios, gains, rms body acceleration for each Q22), the passive / semi-active / active
comparison on a random road, the notes on what the slides' listing left out, and the figures
next to it (relative paths). Like the study page it marks ``<body data-images="ok">`` once
every image has loaded.
"""

from __future__ import annotations

import html
import json
from pathlib import Path

from .._validate import output_folder
from ..errors import ParameterError
from ..io import write_text
from .study_page import _CSS, _SCRIPT

__all__ = ["render_suspension_html", "write_suspension_page"]

_EX_COLS = (("q22", "Q22", "-", "{:.3g}"), ("k_velocity", "k on y'", "N s/m", "{:.1f}"),
            ("k_travel", "k on y - y0", "N/m", "{:.1f}"),
            ("passive_frequency_hz", "passive fn", "Hz", "{:.3f}"),
            ("active_frequency_hz", "active fn", "Hz", "{:.3f}"),
            ("passive_damping_ratio", "passive zeta", "-", "{:.3f}"),
            ("active_damping_ratio", "active zeta", "-", "{:.3f}"),
            ("rms_acceleration_passive", "rms acc. passive", "m/s²", "{:.4f}"),
            ("rms_acceleration_active", "rms acc. active", "m/s²", "{:.4f}"))
_CMP_COLS = (("sprung_acceleration", "rms body acc.", "m/s²", "{:.3f}"),
             ("weighted_acceleration", "Wk-weighted rms", "m/s²", "{:.3f}"),
             ("suspension_travel", "rms travel", "mm", "{:.2f}", 1e3),
             ("dynamic_tire_force", "rms dyn. tire load", "N", "{:.0f}"),
             ("dynamic_load_ratio", "DLR", "-", "{:.3f}"),
             ("rms_actuator_force", "rms controlled force", "N", "{:.0f}"),
             ("mean_power", "mean power", "W", "{:.1f}"),
             ("power_demand", "power demand", "W", "{:.1f}"))


def _esc(x) -> str:
    return html.escape(str(x))


def _table(rows, cols, first=None, ident="t") -> str:
    head = "".join(f"<th>{_esc(c[1])}<br>[{_esc(c[2])}]</th>" for c in cols)
    if first:
        head = f"<th class=l>{_esc(first)}</th>" + head
    body = []
    for r in rows:
        cells = "".join(
            f"<td>{c[3].format(float(r[c[0]]) * (c[4] if len(c) > 4 else 1.0))}</td>"
            for c in cols)
        if first:
            cells = f"<td class=l>{_esc(r[first])}</td>" + cells
        body.append(f"<tr>{cells}</tr>")
    return f"<table id={ident}><tr>{head}</tr>{''.join(body)}</table>"


def render_suspension_html(example_rows, comparison_rows, figures, *, notes=(),
                           context="") -> str:
    """The page's HTML from the table rows (dicts), figure file names and notes."""
    if not isinstance(figures, (list, tuple)):
        raise ParameterError("figures", type(figures).__name__, "must be a list of file names")
    imgs = "".join(f"<img src='{_esc(f)}' alt='{_esc(f)}'>" for f in figures)
    note_html = "".join(f"<li>{_esc(n)}</li>" for n in notes)
    return f"""<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8">
<title>vehdyn: passive and active suspensions</title><style>{_CSS}</style></head>
<body data-images="pending">
<h1>Passive and active suspensions</h1>
<p>ME 513 CH 7 "Ride Comfort Part 3b", Example 7.3: m = 250 kg, k = 16 kN/m, c = 900 N s/m,
LQR with Q = diag(0, Q22), R = 1e-3, states (y', y - y0). {_esc(context)}</p>
<p id="image-status">figures loading</p>
<h2>Example 7.3</h2>
{_table(example_rows, _EX_COLS, ident="example")}
<h2>Passive, semi-active and active quarter cars on a random road</h2>
{_table(comparison_rows, _CMP_COLS, first="law", ident="comparison")}
<p>Power: mean of the controlled force times the relative velocity (negative: dissipated by a
damper); power demand: the mean of its positive part, what an actuator has to supply.</p>
<h2>Notes</h2><ul>{note_html}</ul>
<h2>Figures</h2>
{imgs}
{_SCRIPT}
</body></html>
"""


def write_suspension_page(out_dir, *, quarter_car=None, road="C", speed=20.0, dpi=80,
                          q22_values=(0.5e5, 1e5, 1e6)) -> dict:
    """Compute Example 7.3 and the controller comparison, write the figures, ``index.html``
    and ``suspension_active.json``; returns a dict with the rows and the paths."""
    from ..plots._style import save
    from ..plots.suspension import (
        plot_active_frf,
        plot_controller_comparison,
        plot_example_7_3,
    )
    from ..ride import QuarterCar
    from ..suspension.active import (
        SLIDES_ISO_8H,
        compare_controllers,
        example_7_3_table,
        limited_state_feedback,
        quarter_car_lqr,
    )

    if isinstance(dpi, bool) or not isinstance(dpi, int) or not 20 <= dpi <= 600:
        raise ParameterError("dpi", dpi, "an integer in [20, 600]")
    out = output_folder(out_dir, "--out")
    qc = QuarterCar(250.0, 35.0, 15e3, 800.0, 120e3) if quarter_car is None else quarter_car
    ex = example_7_3_table(q22_values)
    rows = [r.row() for r in ex]
    cmp_rows = compare_controllers(qc, road, speed)
    full = quarter_car_lqr(qc, 0.0, 1e9, 0.0, 1.0)
    vel = limited_state_feedback(full, ["sprung_velocity"], method="truncated")
    figs = [save(plot_example_7_3(ex), out / "example_7_3.png", dpi=dpi),
            save(plot_active_frf(qc, {"full-state LQR (r2 = 1e9)": full,
                                      "velocity feedback": vel}),
                 out / "active_quarter_car_frf.png", dpi=dpi),
            save(plot_controller_comparison(cmp_rows), out / "controller_comparison.png",
                 dpi=dpi)]
    from ..comfort import reduced_comfort_psd_boundary

    ours = [reduced_comfort_psd_boundary(f, "8 h") for f in SLIDES_ISO_8H[0]]
    notes = ["The listing gives no vehicle speed; 60 km/h (Example 7.2's) is used for the road "
             "PSD S(n) = 1.4e-6 (n/(0.5/pi))^-2.1 m^2/(cycle/m).",
             "ISO 2631 8 h boundary: the comfort module's values "
             + ", ".join(f"{o:.4g}" for o in ours) + " (m/s^2)^2/Hz at 1, 4, 8, 80 Hz; the "
             "listing types " + ", ".join(f"{v:g}" for v in SLIDES_ISO_8H[1]) + ".",
             "The PSD is compared point by point with the boundary (as the slides plot it); "
             "ISO 2631 applies it to 1/3-octave band rms values (vehdyn.comfort.assess_psd).",
             f"Comparison: quarter car M = {qc.sprung_mass:g} kg, m = {qc.unsprung_mass:g} kg, "
             f"ks = {qc.ks:g} N/m, cs = {qc.cs:g} N s/m, kt = {qc.kt:g} N/m on an ISO 8608 class "
             f"{road} profile at {speed * 3.6:.0f} km/h (compiled RK4 loop, dt = 1 ms)."]
    page = render_suspension_html(rows, cmp_rows, [p.name for p in figs], notes=notes,
                                  context=f"Road for the comparison: ISO 8608 class {road}.")
    index = out / "index.html"
    write_text(index, page)
    data = {"example_7_3": rows, "comparison": cmp_rows, "notes": notes,
            "figures": [str(p) for p in figs], "page": str(index)}
    write_text(out / "suspension_active.json", json.dumps(data, indent=1))
    return {**data, "index": Path(index)}
