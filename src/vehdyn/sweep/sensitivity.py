"""Sensitivity of a metric to the factors: Sobol indices and main effects (tornado data).

Estimators (written here, documented, tested on the Ishigami function's closed-form
indices):

- ``saltelli`` design (matrices A, B and AB_i of ``n`` base points, :mod:`.designs`):
  first-order index ``S_i = mean(f_B (f_ABi - f_A)) / V`` (Saltelli et al. 2010, "Variance
  based sensitivity analysis of model output", Comput. Phys. Commun. 181, Table 2 (b)) and
  total index ``ST_i = mean((f_A - f_ABi)^2) / (2 V)`` (Jansen 1999, Table 2 (f)), with
  ``V`` the variance of ``f_A`` and ``f_B`` together; confidence by bootstrap over the base
  points.
- any other sampled design: the first-order index from the given sample,
  ``S_i = Var(E[Y | X_i]) / Var(Y)`` with ``E[Y | X_i]`` the mean of ``Y`` in equal-count
  bins of ``X_i`` (``sqrt(n)`` bins, at most 50); biased up by about ``bins / n``; no total
  index (NaN).
- a grid: the same ratio exactly, the levels weighted equally (the grid as a discrete
  uniform distribution).

Only runs that finished (status 0) with a finite metric enter.
"""

from __future__ import annotations

import numpy as np

from ..errors import ParameterError

__all__ = ["sobol_indices", "main_effects", "saltelli_indices", "first_order_given_data",
           "factor_names"]


def factor_names(ds) -> list[str]:
    """The numeric factors of a sweep Dataset (grid dims or sampled coordinates)."""
    out = []
    for name in ds.coords:
        c = ds.coords[name]
        if name in ("run", "time", "block") or c.dtype.kind not in "fi":
            continue
        if name in ds.dims or c.attrs.get("sampled"):
            out.append(str(name))
    return out


def saltelli_indices(fA, fB, fAB, *, bootstrap: int = 0, seed: int = 0):
    """``(S1, ST, S1_conf, ST_conf)`` from pick-freeze outputs (``fAB`` is ``(d, n)``);
    the confidences are 95 % bootstrap half-widths (NaN without bootstrap)."""
    fA = np.asarray(fA, float)
    fB = np.asarray(fB, float)
    fAB = np.asarray(fAB, float)

    def est(idx):
        a, b, ab = fA[idx], fB[idx], fAB[:, idx]
        v = np.var(np.concatenate([a, b]))
        if v <= 0.0:
            return np.full(ab.shape[0], np.nan), np.full(ab.shape[0], np.nan)
        s1 = np.mean(b * (ab - a), axis=1) / v
        st = 0.5 * np.mean((a - ab) ** 2, axis=1) / v
        return s1, st

    n = fA.size
    s1, st = est(np.arange(n))
    c1 = ct = np.full(s1.shape, np.nan)
    if bootstrap:
        rng = np.random.default_rng(seed)
        bs = [est(rng.integers(0, n, n)) for _ in range(int(bootstrap))]
        c1 = 1.96 * np.std([b[0] for b in bs], axis=0)
        ct = 1.96 * np.std([b[1] for b in bs], axis=0)
    return s1, st, c1, ct


def first_order_given_data(x, y, bins: int | None = None) -> float:
    """``Var(E[Y|X]) / Var(Y)`` with the conditional means in equal-count bins of ``x``."""
    x = np.asarray(x, float)
    y = np.asarray(y, float)
    n = y.size
    if n < 4:
        return float("nan")
    v = np.var(y)
    if v <= 0.0:
        return float("nan")
    if bins is None:
        bins = int(min(50, max(2, round(np.sqrt(n)))))
    order = np.argsort(x, kind="stable")
    parts = np.array_split(y[order], bins)
    m = y.mean()
    return float(sum(p.size * (p.mean() - m) ** 2 for p in parts if p.size) / (n * v))


def _grid_first_order(da, dims) -> dict:
    v = float(da.var())
    out = {}
    for d in dims:
        others = [o for o in da.dims if o != d]
        marg = da.mean(dim=others) if others else da
        out[d] = float(marg.var()) / v if v > 0 else float("nan")
    return out


def _split(ds, da, design):
    """``(factors, group dims)``: a grid's numeric dims are its factors (the others, e.g.
    ``steering``, group); a sampled design's factors are its sampled coordinates and every
    dim but ``run`` groups (levels crossed with the samples)."""
    facs = factor_names(ds)
    if design == "grid":
        return facs, [d for d in da.dims if d not in facs]
    sampled = [f for f in facs if ds.coords[f].attrs.get("sampled")]
    return sampled, [d for d in da.dims if d != "run"]


def _ok(ds, metric):
    if metric not in ds.data_vars:
        raise ParameterError("metric", metric, "is not a variable of the sweep: "
                             + ", ".join(str(v) for v in ds.data_vars))
    da = ds[metric]
    return da.where((ds["status"] == 0) & np.isfinite(da))


def sobol_indices(ds, metric: str, *, bootstrap: int = 0, seed: int = 0):
    """First-order (``S1``) and total (``ST``) Sobol indices of ``metric`` for each factor,
    per level of the categorical factors (e.g. ``steering``); a pandas DataFrame with columns
    ``factor``, ``S1``, ``ST``, ``S1_conf``, ``ST_conf``, ``estimator`` and the groups."""
    import itertools

    import pandas as pd

    da = _ok(ds, metric)
    design = ds.attrs.get("design", "grid")
    facs, group_dims = _split(ds, da, design)
    rows = []
    combos = itertools.product(*[range(ds.sizes[d]) for d in group_dims]) if group_dims \
        else [()]
    for combo in combos:
        sel = {d: i for d, i in zip(group_dims, combo)}
        g = da.isel(sel) if sel else da
        labels = {d: ds[d].values[i].item() if hasattr(ds[d].values[i], "item")
                  else ds[d].values[i] for d, i in sel.items()}
        if design == "grid":
            s1 = _grid_first_order(g, facs)
            for f in facs:
                rows.append({**labels, "factor": f, "S1": s1[f], "ST": np.nan,
                             "S1_conf": np.nan, "ST_conf": np.nan, "estimator": "grid"})
        elif design == "saltelli":
            blocks = ds["block"].values
            sampled = facs
            y = g.values
            n = int(np.count_nonzero(blocks == 0))
            fA, fB = y[blocks == 0], y[blocks == 1]
            fAB = np.vstack([y[blocks == 2 + i] for i in range(len(sampled))])
            keep = np.isfinite(fA) & np.isfinite(fB) & np.all(np.isfinite(fAB), axis=0)
            s1, st, c1, ct = saltelli_indices(fA[keep], fB[keep], fAB[:, keep],
                                              bootstrap=bootstrap, seed=seed)
            for i, f in enumerate(sampled):
                rows.append({**labels, "factor": f, "S1": s1[i], "ST": st[i],
                             "S1_conf": c1[i], "ST_conf": ct[i], "estimator": "saltelli",
                             "n": int(keep.sum()), "n_base": n})
        else:
            y = g.values
            keep = np.isfinite(y)
            for f in facs:
                x = ds[f].values
                rows.append({**labels, "factor": f,
                             "S1": first_order_given_data(x[keep], y[keep]), "ST": np.nan,
                             "S1_conf": np.nan, "ST_conf": np.nan, "estimator": "given-data",
                             "n": int(keep.sum())})
    return pd.DataFrame(rows)


def main_effects(ds, metric: str, fraction: float = 0.2):
    """Tornado data: the mean of ``metric`` with each factor at its low and at its high end
    (the lowest and highest ``fraction`` of the sampled values, or the lowest and highest
    level of a grid), against the mean of all runs; per group of categorical factors.

    Returns a DataFrame with ``factor``, ``low_value``, ``high_value`` (the factor's means in
    those ends), ``low``, ``high`` (the metric's means), ``mean`` and the groups."""
    import itertools

    import pandas as pd

    if not 0.0 < fraction <= 0.5:
        raise ParameterError("fraction", fraction, "must lie in (0, 0.5]")
    da = _ok(ds, metric)
    design = ds.attrs.get("design", "grid")
    facs, group_dims = _split(ds, da, design)
    rows = []
    combos = itertools.product(*[range(ds.sizes[d]) for d in group_dims]) if group_dims \
        else [()]
    for combo in combos:
        sel = {d: i for d, i in zip(group_dims, combo)}
        g = da.isel(sel) if sel else da
        labels = {d: ds[d].values[i] for d, i in sel.items()}
        mean = float(g.mean())
        for f in facs:
            if design == "grid":
                lo_v, hi_v = float(ds[f].values[0]), float(ds[f].values[-1])
                lo = float(g.isel({f: 0}).mean())
                hi = float(g.isel({f: -1}).mean())
            else:
                x = ds[f].values
                y = g.values
                keep = np.isfinite(y)
                x, y = x[keep], y[keep]
                if y.size < 4:
                    continue
                ql, qh = np.quantile(x, [fraction, 1.0 - fraction])
                lo_v, hi_v = float(x[x <= ql].mean()), float(x[x >= qh].mean())
                lo, hi = float(y[x <= ql].mean()), float(y[x >= qh].mean())
            rows.append({**labels, "factor": f, "low_value": lo_v, "high_value": hi_v,
                         "low": lo, "high": hi, "mean": mean})
    return pd.DataFrame(rows)
