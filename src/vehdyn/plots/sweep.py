"""Figures of a sweep: distributions, response to a factor, carpet plot, tornado plot.

Every function takes the sweep's xarray Dataset (``vehdyn.sweep.run``) and returns a
matplotlib Figure; only runs that finished (status 0) are drawn.
"""

from __future__ import annotations

import numpy as np

from ._style import new_figure

__all__ = ["plot_distribution", "plot_response", "plot_carpet", "plot_tornado",
           "plot_sobol", "COLORS"]

COLORS = {"conventional": "#444444", "afs-pid": "#1f77b4", "afs-lqr": "#d62728"}
_CYCLE = ["#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b", "#e377c2"]


def _label(ds, name) -> str:
    u = ds[name].attrs.get("units", "")
    return f"{name} [{u}]" if u and u != "-" else name


def _ok_values(ds, metric, sel=None):
    da = ds[metric].where(ds["status"] == 0)
    if sel:
        da = da.sel(sel)
    v = da.values.ravel()
    return v[np.isfinite(v)]


def _groups(ds, by):
    if by is None or by not in ds.dims:
        return [(None, None)]
    return [(str(v), {by: v}) for v in ds[by].values]


def plot_distribution(ds, metric: str, by: str | None = "steering", bins: int = 60):
    """Histogram (density) and empirical CDF of ``metric``, one series per level of ``by``,
    with the mean and the 5 / 95 % quantiles in the legend."""
    fig, axes = new_figure(1, 2, figsize=(11.0, 3.8))
    ax_h, ax_c = axes[0]
    groups = _groups(ds, by)
    allv = np.concatenate([_ok_values(ds, metric, s) for _, s in groups] or [np.zeros(1)])
    log = bool(allv.size) and allv.min() > 0 and allv.max() > 30.0 * allv.min()
    if log:  # groups orders of magnitude apart (AFS against conventional): log bins and axis
        edges = np.geomspace(allv.min(), allv.max(), bins + 1)
        ax_h.set_xscale("log")
        ax_c.set_xscale("log")
    else:
        edges = np.histogram_bin_edges(allv, bins=bins) if allv.size else bins
    for i, (name, sel) in enumerate(groups):
        v = _ok_values(ds, metric, sel)
        if not v.size:
            continue
        c = COLORS.get(name, _CYCLE[i % len(_CYCLE)])
        q5, q95 = np.quantile(v, [0.05, 0.95])
        lab = f"{name + ': ' if name else ''}mean {v.mean():.4g}, 5-95 % {q5:.4g}..{q95:.4g}"
        kw = {"weights": np.full(v.size, 1.0 / v.size)} if log else {"density": True}
        ax_h.hist(v, bins=edges, histtype="stepfilled", alpha=0.35, color=c, label=lab, **kw)
        ax_h.hist(v, bins=edges, histtype="step", color=c, **kw)
        xs = np.sort(v)
        ax_c.plot(xs, np.arange(1, xs.size + 1) / xs.size, color=c, label=name or metric)
    ax_h.set_xlabel(_label(ds, metric))
    ax_h.set_ylabel("fraction of runs per (log-spaced) bin" if log else "probability density")
    ax_h.legend(fontsize=8)
    ax_c.set_xlabel(_label(ds, metric))
    ax_c.set_ylabel("fraction of runs <= value")
    ax_c.legend(fontsize=8)
    n = int(np.count_nonzero(ds["status"].values == 0))
    fig.suptitle(f"{metric}: {n} finished runs of {ds['status'].size}")
    return fig


def plot_response(ds, metric: str, factor: str, by: str | None = None,
                  max_points: int = 4000):
    """``metric`` against ``factor``: lines over a grid axis (one per level of ``by``, the
    other factors averaged), or for a sampled design a scatter of the runs with the mean in
    20 equal-count bins."""
    fig, axes = new_figure(1, 1, figsize=(6.4, 4.2))
    ax = axes[0, 0]
    da = ds[metric].where(ds["status"] == 0)
    if factor in ds.dims:  # a grid axis
        series = _groups(ds, by if by != factor else None)
        for i, (name, sel) in enumerate(series):
            d = da.sel(sel) if sel else da
            others = [o for o in d.dims if o != factor]
            y = d.mean(dim=others) if others else d
            ax.plot(ds[factor].values, y.values, "o-", color=COLORS.get(name, _CYCLE[i % 7]),
                    label=name or ("mean over the other factors" if others else None))
    else:
        rng = np.random.default_rng(0)
        for i, (name, sel) in enumerate(_groups(ds, by)):
            d = da.sel(sel) if sel else da
            x = np.broadcast_to(ds[factor].values.reshape(
                (-1,) + (1,) * (d.ndim - 1)), d.shape).ravel()
            y = d.values.ravel()
            keep = np.isfinite(y)
            x, y = x[keep], y[keep]
            if not y.size:
                continue
            c = COLORS.get(name, _CYCLE[i % 7])
            pick = rng.choice(y.size, size=min(max_points, y.size), replace=False)
            ax.plot(x[pick], y[pick], ".", ms=2, alpha=0.3, color=c)
            order = np.argsort(x)
            bx = [p.mean() for p in np.array_split(x[order], 20) if p.size]
            by_ = [p.mean() for p in np.array_split(y[order], 20) if p.size]
            ax.plot(bx, by_, "-", lw=2, color=c, label=f"{name + ': ' if name else ''}"
                    "binned mean")
    ax.set_xlabel(_label(ds, factor))
    ax.set_ylabel(_label(ds, metric))
    if ax.get_legend_handles_labels()[0]:
        ax.legend(fontsize=8)
    ax.set_title(f"{metric} against {factor}", fontsize=10)
    return fig


def plot_carpet(ds, metric: str, f1: str, f2: str, shift: float = 0.5):
    """Carpet plot of ``metric`` over two grid factors: lines of constant ``f1`` and of
    constant ``f2`` drawn against the "cheater" abscissa ``i + shift * j`` (i, j the level
    indices), each line labelled with its level; other dims are averaged."""
    fig, axes = new_figure(1, 1, figsize=(7.0, 4.6))
    ax = axes[0, 0]
    da = ds[metric].where(ds["status"] == 0)
    others = [o for o in da.dims if o not in (f1, f2)]
    if others:
        da = da.mean(dim=others)
    z = da.transpose(f1, f2).values
    n1, n2 = z.shape
    ii, jj = np.meshgrid(np.arange(n1), np.arange(n2), indexing="ij")
    x = ii + shift * jj
    v1, v2 = ds[f1].values, ds[f2].values
    s1, s2 = f1.rsplit(".", 1)[-1], f2.rsplit(".", 1)[-1]
    for i in range(n1):
        ax.plot(x[i, :], z[i, :], "-", color="#1f77b4", lw=1.2)
        ax.annotate(f"{s1} = {v1[i]:.4g}", (x[i, -1], z[i, -1]), fontsize=7, color="#1f77b4",
                    xytext=(3, 0), textcoords="offset points")
    for j in range(n2):
        ax.plot(x[:, j], z[:, j], "-", color="#d62728", lw=1.2)
        ax.annotate(f"{s2} = {v2[j]:.4g}", (x[-1, j], z[-1, j]), fontsize=7, color="#d62728",
                    xytext=(3, -9), textcoords="offset points")
    ax.set_xticks([])
    ax.set_xlim(x.min() - 0.2, x.max() + 0.25 * (x.max() - x.min()) + 0.5)
    ax.set_xlabel(f"carpet: {f1} (blue lines) x {f2} (red lines)")
    ax.set_ylabel(_label(ds, metric))
    ax.set_title(f"{metric} over {f1} and {f2}", fontsize=10)
    return fig


def plot_tornado(effects, metric: str, unit: str = "", by: str | None = None):
    """Tornado plot of main effects (:func:`vehdyn.sweep.main_effects`): for each factor the
    change of the metric's mean with the factor at its low end (left bar colour) and high
    end, sorted by the swing, one panel per level of ``by``."""
    groups = [(None, effects)] if by is None or by not in effects.columns else \
        list(effects.groupby(by, sort=False))
    fig, axes = new_figure(1, len(groups), figsize=(5.2 * len(groups), 0.5 * max(
        3, effects["factor"].nunique()) + 1.6))
    for ax, (name, g) in zip(axes[0], groups):
        g = g.assign(swing=(g["high"] - g["low"]).abs()).sort_values("swing")
        y = np.arange(len(g))
        ax.barh(y, g["low"] - g["mean"], color="#1f77b4", label="factor low")
        ax.barh(y, g["high"] - g["mean"], color="#d62728", alpha=0.8, label="factor high")
        ax.set_yticks(y, [f"{f}\n{lo:.4g} .. {hi:.4g}" for f, lo, hi in
                          zip(g["factor"], g["low_value"], g["high_value"])], fontsize=7)
        ax.axvline(0.0, color="k", lw=0.8)
        ax.set_xlabel(f"change of the mean {metric}" + (f" [{unit}]" if unit else ""))
        ax.set_title(f"{name}" if name is not None else metric, fontsize=10)
        ax.legend(fontsize=7, loc="lower right")
    return fig


def plot_sobol(indices, metric: str, by: str | None = None):
    """Bars of the first-order (S1) and total (ST, when estimated) Sobol indices per factor,
    with their 95 % confidence where estimated."""
    groups = [(None, indices)] if by is None or by not in indices.columns else \
        list(indices.groupby(by, sort=False))
    fig, axes = new_figure(1, len(groups), figsize=(5.2 * len(groups), 0.45 * max(
        3, indices["factor"].nunique()) + 1.6))
    for ax, (name, g) in zip(axes[0], groups):
        g = g.sort_values("S1")
        y = np.arange(len(g))
        ax.barh(y - 0.2, g["S1"], height=0.4, color="#1f77b4", label="S1 (first order)",
                xerr=np.nan_to_num(g["S1_conf"].to_numpy(float)))
        if np.isfinite(g["ST"].to_numpy(float)).any():
            ax.barh(y + 0.2, g["ST"], height=0.4, color="#ff7f0e", label="ST (total)",
                    xerr=np.nan_to_num(g["ST_conf"].to_numpy(float)))
        ax.set_yticks(y, list(g["factor"]), fontsize=7)
        ax.set_xlim(left=min(0.0, float(np.nanmin(g["S1"].to_numpy(float))) - 0.05))
        ax.set_xlabel("Sobol index")
        ax.set_title(f"{metric}{': ' + str(name) if name is not None else ''} "
                     f"({g['estimator'].iloc[0]})", fontsize=10)
        ax.legend(fontsize=7, loc="lower right")
    return fig
