"""Sweep results: the xarray Dataset, its Zarr store, the pandas table and the summary.

Layout of the Dataset:

- a grid: one dim per factor (the levels as coordinates); a sampled design: a ``run`` dim
  with the sampled factors as coordinates along it, crossed with the dims of any factors
  given as levels;
- one variable per metric, named by its metric string, with ``units`` and ``long_name``
  attributes; ``status`` (0 ok, else the code of a SimulationError reason, the reasons in
  ``flag_meanings``) and ``stop_time`` [s] (NaN for a run that finished);
- with histories kept: ``history:<column>`` over the design's dims and ``time``;
- attributes: the sweep's name, design, seed, number of runs, executor, chunk size, wall
  time, the base (JSON) and the vehdyn version.

Store: Zarr (a directory of compressed chunks, see ``docs/sweep.md`` for the choice).
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from ..errors import ParameterError

__all__ = ["assemble", "save", "open_sweep", "to_table", "summary", "status_names"]


def status_names() -> dict:
    from ..full_vehicle import STATUS_NAMES

    return {0: "ok", **{int(k): v for k, v in STATUS_NAMES.items() if int(k) != 0}}


def assemble(design, plan, parts, attrs: dict):
    """The Dataset of a sweep from its ChunkResults (any order)."""
    import xarray as xr

    from ..full_vehicle import COLUMN_UNITS

    n = design.n_runs
    metrics = {m.name: np.full(n, np.nan) for m in plan.metrics}
    status = np.zeros(n, dtype=np.int8)
    stop_time = np.full(n, np.nan)
    hist = {}
    time = None
    seen = np.zeros(n, dtype=bool)
    for r in parts:
        sl = slice(r.start, r.stop)
        if seen[sl].any():
            raise ParameterError("chunks", (r.start, r.stop), "overlap: a run came back twice")
        seen[sl] = True
        for k, v in r.metrics.items():
            metrics[k][sl] = v
        status[sl] = r.status
        stop_time[sl] = r.stop_time
        if plan.histories:
            if time is None:
                time = r.time
                hist = {c: np.full((n, time.size), np.nan) for c in plan.histories}
            for c in plan.histories:
                hist[c][sl] = r.histories[c]
    if not seen.all():
        missing = int(np.count_nonzero(~seen))
        raise ParameterError("sweep", missing, "runs are missing from the results")
    dims = tuple(design.dims)
    shape = design.shape
    coords = {}
    for name, vals in design.coords.items():
        if name in design.dims:
            coords[name] = (name, vals, {"units": _factor_unit(plan, name)})
        else:
            coords[name] = ("run", vals, {"units": _factor_unit(plan, name), "sampled": 1})
    if design.blocks is not None:
        coords["block"] = ("run", design.blocks,
                           {"long_name": "Saltelli matrix: 0 A, 1 B, 2+i AB_i"})
    data = {}
    for m in plan.metrics:
        data[m.name] = (dims, metrics[m.name].reshape(shape),
                        {"units": m.unit, "long_name": m.description})
    names = status_names()
    codes = sorted(names)
    data["status"] = (dims, status.reshape(shape), {
        "long_name": "ok, or why the model stopped the run",
        "flag_values": np.asarray(codes, dtype=np.int8),
        "flag_meanings": " ".join(names[c] for c in codes)})
    data["stop_time"] = (dims, stop_time.reshape(shape),
                         {"units": "s", "long_name": "time the model stopped the run (NaN: "
                          "ran to the end)"})
    if plan.histories:
        coords["time"] = ("time", time, {"units": "s"})
        for c, a in hist.items():
            data[f"history:{c}"] = (dims + ("time",), a.reshape(shape + (time.size,)),
                                    {"units": COLUMN_UNITS[c]})
    ds = xr.Dataset(data, coords=coords)
    ds.attrs.update({k: (json.dumps(v, default=str) if isinstance(v, (dict, list)) else v)
                     for k, v in attrs.items() if v is not None})
    return ds


def _factor_unit(plan, name: str) -> str:
    from .factors import parameter_names

    units = getattr(plan, "_units", None)
    if units is None:
        any_ctrl = next((c for c in plan.base.controllers.values() if c is not None), None)
        units = parameter_names(plan.base.scenario, any_ctrl)
        plan._units = units
    u = units.get(name, "")
    return "-" if u is None or u == "" else u


def save(ds, path) -> Path:
    """Write the Dataset to a Zarr store (a directory; replaced if it exists)."""
    p = Path(path)
    if p.suffix != ".zarr":
        raise ParameterError("path", str(path), "a Zarr store path ending in .zarr")
    try:
        import zarr  # noqa: F401
    except ImportError:
        raise ParameterError("store", "zarr", "is not installed: pip install 'vehdyn[sweep]'") \
            from None
    out = ds.copy()
    for v in list(out.variables):
        if out[v].dtype == object:
            out[v] = out[v].astype(str)
    # Zarr format 2: its fixed-length strings (the steering levels) are specified, v3's not yet
    out.to_zarr(p, mode="w", consolidated=True, zarr_format=2)
    return p


def open_sweep(path):
    """Open a Dataset written by :func:`save` (lazily, from the Zarr store)."""
    import xarray as xr

    p = Path(path)
    if not p.exists():
        raise ParameterError("path", str(path), "no such Zarr store")
    return xr.open_zarr(p, consolidated=True)


def to_table(ds):
    """One row per run: the factors, the metrics, ``status`` (as text) and ``stop_time``."""

    names = [v for v in ds.data_vars if not str(v).startswith("history:")]
    df = ds[names].to_dataframe().reset_index()
    codes = status_names()
    df["status"] = [codes.get(int(c), str(c)) for c in df["status"]]
    lead = [c for c in df.columns if c not in names]
    return df[lead + [c for c in names]]


def summary(ds, by: str | None = None):
    """Statistics of every metric over the runs that finished, per level of ``by`` (default:
    ``steering`` when it is a factor): count, failed (stopped by the model), undefined
    (finished but the metric has no value), mean, std, min, 5/50/95 % quantiles, max.
    Also, per group, the number of runs stopped for each reason (columns ``stopped:<reason>``).
    """
    import pandas as pd

    if by is None and "steering" in ds.coords:
        by = "steering"
    df = to_table(ds)
    metrics = [v for v in ds.data_vars
               if v not in ("status", "stop_time") and not str(v).startswith("history:")]
    groups = [(None, df)] if by is None else list(df.groupby(by, sort=False))
    reasons = [r for r in status_names().values() if r != "ok"]
    rows = []
    for key, g in groups:
        ok = g[g["status"] == "ok"]
        for m in metrics:
            vals = ok[m].to_numpy(dtype=float)
            fin = vals[np.isfinite(vals)]
            row = {"metric": m, "units": ds[m].attrs.get("units", "")}
            if by is not None:
                row[by] = key
            row.update({"runs": len(g), "ok": len(ok), "failed": len(g) - len(ok),
                        "undefined": int(vals.size - fin.size)})
            if fin.size:
                q = np.quantile(fin, [0.05, 0.5, 0.95])
                row.update({"mean": fin.mean(), "std": fin.std(ddof=1) if fin.size > 1 else 0.0,
                            "min": fin.min(), "p05": q[0], "p50": q[1], "p95": q[2],
                            "max": fin.max()})
            for r in reasons:
                row[f"stopped:{r}"] = int((g["status"] == r).sum())
            rows.append(row)
    return pd.DataFrame(rows)
