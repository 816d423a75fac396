"""The output folder of a sweep: the dataset, the tables, the figures and ``index.html``.

Written by :func:`write_sweep_report` (and ``vehdyn sweep FILE.toml --out DIR``):

- ``sweep.zarr``: the xarray Dataset (metrics, status, factors, histories when kept);
- ``runs.parquet``: one row per run (``runs.csv`` too only when asked: a sweep keeps its
  results in binary formats);
- ``summary.csv`` / ``summary.json``: statistics of every metric per steering system, with
  the runs stopped by the model counted by reason; ``sensitivity.csv``: Sobol indices and
  main effects of each metric;
- figures (PNG) and ``index.html``, which marks ``<body data-images="ok">`` once every figure
  has loaded, like the study's page.
"""

from __future__ import annotations

import html
import json
import math
import re
from pathlib import Path

import numpy as np

from .._validate import output_folder
from ..errors import ParameterError
from ..io import atomic_path, save_figure, write_text
from ..sweep import main_effects, save, sobol_indices, summary, to_table
from ..sweep.sensitivity import factor_names
from .study_page import _CSS, _SCRIPT

__all__ = ["write_sweep_report", "render_sweep_html"]


def _esc(x) -> str:
    return html.escape(str(x))


def _slug(s: str) -> str:
    return re.sub(r"[^A-Za-z0-9_.-]+", "_", s).strip("_")


def _fmt(v) -> str:
    if isinstance(v, (int, np.integer)):
        return str(int(v))
    try:
        f = float(v)
    except (TypeError, ValueError):
        return _esc(v)
    if not math.isfinite(f):
        return "n/a"
    return f"{f:.4g}"


def _table(df, table_id: str) -> str:
    head = "".join(f"<th>{_esc(c)}</th>" for c in df.columns)
    rows = []
    for _, row in df.iterrows():
        cells = "".join(f"<td class=l>{_esc(v)}</td>" if isinstance(v, str)
                        else f"<td>{_fmt(v)}</td>" for v in row)
        rows.append(f"<tr>{cells}</tr>")
    return f"<table id={table_id}><tr>{head}</tr>{''.join(rows)}</table>"


def _metrics(ds) -> list[str]:
    return [str(v) for v in ds.data_vars
            if v not in ("status", "stop_time") and not str(v).startswith("history:")]


def render_sweep_html(ds, summ, sens, figures: list[str]) -> str:
    """The page: what was swept, the summary and sensitivity tables and the figures."""
    a = ds.attrs
    try:
        factors = json.loads(a.get("factors", "{}"))
    except (TypeError, ValueError):
        factors = {}
    frows = "".join(f"<tr><td class=l><code>{_esc(k)}</code></td><td class=l>"
                    f"{_esc(ds[k].attrs.get('units', '') if k in ds else '')}</td>"
                    f"<td class=l>{_esc(json.dumps(v))}</td></tr>" for k, v in factors.items())
    n_ok = int(np.count_nonzero(ds["status"].values == 0))
    n = int(ds["status"].size)
    cols = [c for c in summ.columns if not (c.startswith("stopped:")
                                            and not summ[c].astype(bool).any())]
    imgs = "".join(f"<img src='{_esc(f)}' alt='{_esc(f)}'>" for f in figures)
    sim = float(a.get("simulated_time", 0.0))
    wall = float(a.get("run_time", a.get("wall_time", 0.0)) or 0.0)
    rate = f"{sim / wall:.0f} simulated vehicle-seconds per second" if wall > 0 else ""
    sens_html = _table(sens, "sensitivity") if sens is not None and len(sens) else \
        "<p>No sensitivity (no numeric factor or too few finished runs).</p>"
    return f"""<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8">
<title>vehdyn sweep: {_esc(a.get('name', 'sweep'))}</title><style>{_CSS}</style></head>
<body data-images="pending">
<h1>Sweep <code>{_esc(a.get('name', 'sweep'))}</code></h1>
<p>{_esc(a.get('description', ''))}</p>
<p>Base: <code>{_esc(a.get('base', ''))}</code>; design <b>{_esc(a.get('design', ''))}</b>
(seed {_esc(a.get('seed', ''))}), {n} runs of {_fmt(a.get('run_duration', ''))} s on the
14-dof full vehicle; {n_ok} finished, {n - n_ok} stopped by the model's limits (counted by
reason below). Executor <code>{_esc(a.get('executor', ''))}</code>
({_esc(a.get('workers', ''))} workers, {_esc(a.get('chunks', ''))} chunks of
{_esc(a.get('chunk_size', ''))} runs): {wall:.1f} s, {rate}. Controllers:
{_esc(a.get('controller_design', ''))} design.
Source: {_esc(a.get('source', '') or '')}.</p>
<p id="image-status">figures loading</p>
<h2>Factors</h2>
<table id=factors><tr><th class=l>factor</th><th class=l>unit (SI)</th>
<th class=l>levels or distribution</th></tr>{frows}</table>
<h2>Summary</h2>
<p>Statistics over the runs that finished; <code>failed</code> counts the runs the model
stopped (spin-out, rollover, wheel lift, ...), <code>undefined</code> finished runs without a
value of the metric. Units SI (angles in rad).</p>
{_table(summ[cols], "summary")}
<h2>Sensitivity</h2>
{sens_html}
<h2>Figures</h2>
{imgs}
<h2>Files</h2>
<p><code>sweep.zarr</code> (xarray: <code>xarray.open_zarr</code> or
<code>vehdyn.sweep.open_sweep</code>), <code>runs.parquet</code> (one row per run),
<code>summary.csv</code>, <code>sensitivity.csv</code>.</p>
{_SCRIPT}
</body></html>
"""


def write_sweep_report(ds, out_dir, *, csv: bool = False, dpi: int = 80,
                       max_figures: int = 16) -> Path:
    """Write the dataset, tables, figures and index.html of a sweep; returns the page's path."""
    import xarray as xr

    from ..plots._style import plt
    from ..plots.sweep import (
        plot_carpet,
        plot_distribution,
        plot_response,
        plot_sobol,
        plot_tornado,
    )

    if not isinstance(ds, xr.Dataset) or "status" not in ds:
        raise ParameterError("ds", type(ds).__name__, "a sweep Dataset (vehdyn.sweep.run)")
    if isinstance(dpi, bool) or not isinstance(dpi, int) or not 20 <= dpi <= 600:
        raise ParameterError("dpi", dpi, "an integer in [20, 600]")
    out = output_folder(out_dir)
    save(ds, out / "sweep.zarr")
    table = to_table(ds)
    with atomic_path(out / "runs.parquet") as tmp:  # vehdyn.io: never a truncated file
        table.to_parquet(tmp, index=False)
    if csv:
        with atomic_path(out / "runs.csv") as tmp:
            table.to_csv(tmp, index=False)
    summ = summary(ds)
    with atomic_path(out / "summary.csv") as tmp:
        summ.to_csv(tmp, index=False)
    write_text(out / "summary.json", json.dumps(
        {"summary": summ.to_dict(orient="records"),
         "units": {m: ds[m].attrs.get("units", "") for m in _metrics(ds)},
         "attrs": {k: (v.item() if hasattr(v, "item") else v) for k, v in ds.attrs.items()}},
        indent=1, default=str))
    by = "steering" if "steering" in ds.dims else None
    facs = factor_names(ds)
    metrics = _metrics(ds)
    n_ok = int(np.count_nonzero(ds["status"].values == 0))
    sens = None
    figures: list[str] = []

    def keep(fig, name):
        if len(figures) >= max_figures:
            plt.close(fig)
            return
        p = out / f"{_slug(name)}.png"
        fig.tight_layout()
        save_figure(fig, p, dpi=dpi)
        plt.close(fig)
        figures.append(p.name)

    if facs and n_ok >= 4:
        parts, effects = [], []
        for m in metrics:
            s = sobol_indices(ds, m)
            if len(s):
                parts.append(s.assign(metric=m))
            e = main_effects(ds, m)
            if len(e):
                effects.append(e.assign(metric=m))
        import pandas as pd

        if parts:
            sens = pd.concat(parts, ignore_index=True)
            eff = pd.concat(effects, ignore_index=True) if effects else None
            if eff is not None:
                sens = sens.merge(eff, on=[c for c in ("metric", "factor", by) if c],
                                  how="left")
            lead = ["metric"] + ([by] if by else []) + ["factor"]
            sens = sens[lead + [c for c in sens.columns if c not in lead]]
            with atomic_path(out / "sensitivity.csv") as tmp:
                sens.to_csv(tmp, index=False)
    for m in metrics[:4]:
        keep(plot_distribution(ds, m, by=by), f"distribution_{m}")
    m0 = metrics[0]
    if sens is not None:
        keep(plot_tornado(sens[sens["metric"] == m0], m0, ds[m0].attrs.get("units", ""), by),
             f"tornado_{m0}")
        keep(plot_sobol(sens[sens["metric"] == m0], m0, by), f"sobol_{m0}")
    grid_facs = [f for f in facs if f in ds.dims]
    if ds.attrs.get("design") == "grid" and len(grid_facs) >= 2:
        keep(plot_carpet(ds, m0, grid_facs[0], grid_facs[1]), f"carpet_{m0}")
    for f in facs[:6]:
        keep(plot_response(ds, m0, f, by=by), f"response_{m0}_{f}")
    page = out / "index.html"
    write_text(page, render_sweep_html(ds, summ, sens, figures))
    return page
