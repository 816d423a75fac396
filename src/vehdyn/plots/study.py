"""Figures of a steering study: trajectories with the lane and cones, and time histories."""

from __future__ import annotations

import numpy as np

from ..conventions import GRAVITY
from ..io import safe_name, save_figure
from ._style import new_figure, plt

__all__ = ["plot_case_trajectory", "plot_case_histories", "plot_improvement", "save_case_plots",
           "save_fixed_layout"]

# fixed margins of the study figures (tight_layout costs more than drawing them)
_TRAJ_MARGINS = {"left": 0.07, "right": 0.99, "bottom": 0.14, "top": 0.9}
_HIST_MARGINS = {"left": 0.08, "right": 0.99, "bottom": 0.06, "top": 0.94, "wspace": 0.22,
                 "hspace": 0.12}


def save_fixed_layout(fig, path, margins, dpi=90):
    """Save a figure with fixed subplot margins (no tight_layout pass) and close it."""
    from pathlib import Path

    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.subplots_adjust(**margins)
    save_figure(fig, path, dpi=dpi)  # atomic (vehdyn.io)
    plt.close(fig)
    return path

COLORS = {"conventional": "#444444", "afs-pid": "#1f77b4", "afs-lqr": "#d62728",
          "afs-pid-oracle": "#8fbbd9", "afs-lqr-oracle": "#f0a0a0",
          "afs-pid-nominal": "#2ca02c", "afs-lqr-nominal": "#9467bd"}
STYLES = {"conventional": "-", "afs-pid": "--", "afs-lqr": "-.", "afs-pid-oracle": ":",
          "afs-lqr-oracle": ":", "afs-pid-nominal": (0, (5, 1)), "afs-lqr-nominal": (0, (5, 1))}


def _style(steering):
    return {"color": COLORS.get(steering, None), "ls": STYLES.get(steering, "-"), "lw": 1.4}


def plot_case_trajectory(runs, title=None):
    """CG paths of every steering system of one case, with the lane, cones and gust section.

    ``runs`` are the study's run outcomes of one case (``.steering``, ``.result``, ``.path``,
    ``.track``, ``.case``).
    """
    fig, axes = new_figure(1, 1, figsize=(10.0, 3.6))
    ax = axes[0, 0]
    r0 = runs[0]
    xs = np.concatenate([r.result.array("x") for r in runs])
    xlo, xhi = float(xs.min()), float(xs.max())
    px = np.linspace(xlo, xhi, 400)
    ax.plot(px, r0.path.lateral_position(px), color="0.6", lw=0.8, ls=":", label="path")
    if r0.track is not None:
        for x0, x1, yr, yl in r0.track.sections:
            ax.plot([x0, x1], [yr, yr], color="orange", lw=0.8)
            ax.plot([x0, x1], [yl, yl], color="orange", lw=0.8)
        ax.plot(r0.track.cones[:, 0], r0.track.cones[:, 1], "^", color="orange", ms=4,
                label="cones")
    wind = r0.case.wind
    if wind is not None:
        ax.axvspan(wind.x_start, wind.x_end, color="tab:cyan", alpha=0.15,
                   label=f"gust {wind.speed:g} m/s")
    for r in runs:
        ax.plot(r.result.array("x"), r.result.array("y"), label=r.steering, **_style(r.steering))
    ax.set_xlabel("X [m]")
    ax.set_ylabel("Y [m]")
    ax.set_xlim(xlo, xhi)
    ax.legend(loc="best", fontsize=8, ncol=3)
    ax.set_title(title or f"{r0.case.name}: trajectory")
    return fig


def plot_case_histories(runs, title=None):
    """Eight panels against time: lateral deviation, yaw rate (and the yardstick reference),
    sideslip, steering-wheel angle, AFS angle, the wind side force (or lateral acceleration),
    the adhesion each AFS reference model used against the true one, and the adhesion in use
    ``sqrt(ax^2 + ay^2)/g``."""
    fig, axes = new_figure(4, 2, sharex=True, figsize=(11.0, 10.5))
    ax = axes.ravel()
    for r in runs:
        t = r.result.time
        st = _style(r.steering)
        ax[0].plot(t, r.lateral_deviation, label=r.steering, **st)
        ax[1].plot(t, r.result.array("yaw_rate"), label=r.steering, **st)
        ax[2].plot(t, np.degrees(r.result.array("sideslip")), **st)
        ax[3].plot(t, np.degrees(r.result.array("steering_wheel_angle")), **st)
        ax[4].plot(t, np.degrees(r.result.array("afs_angle")), **st)
        if getattr(r, "reference_adhesion", None) is not None:
            ax[6].plot(t, r.reference_adhesion, label=f"{r.steering} ({r.adhesion_input})",
                       **st)
        ax_long = (r.result.array("longitudinal_acceleration") if "longitudinal_acceleration"
                   in r.result else np.zeros_like(t))
        ax[7].plot(t, np.hypot(ax_long, r.result.array("lateral_acceleration")) / GRAVITY, **st)
    r0 = runs[0]
    ax[1].plot(r0.result.time, r0.reference_yaw_rate, color="0.6", lw=0.8, ls=":",
               label="yardstick: reference, true adhesion")
    if getattr(r0, "true_adhesion", None) is not None:
        ax[6].plot(r0.result.time, r0.true_adhesion, color="k", lw=0.8,
                   label="true (simulator only)")
    if "wind_side_force" in r0.result and r0.case.wind is not None:
        for r in runs:
            ax[5].plot(r.result.time, r.result.array("wind_side_force"), **_style(r.steering))
        ax[5].set_ylabel("wind side force [N]")
    else:
        for r in runs:
            ax[5].plot(r.result.time, r.result.array("lateral_acceleration"), **_style(r.steering))
        ax[5].set_ylabel("lateral acceleration [m/s²]")
    ax[0].set_ylabel("lateral deviation [m]")
    ax[1].set_ylabel("yaw rate [rad/s]")
    ax[2].set_ylabel("sideslip [deg]")
    ax[3].set_ylabel("steering-wheel angle [deg]")
    ax[4].set_ylabel("AFS angle (road wheel) [deg]")
    ax[6].set_ylabel("adhesion of the reference [-]")
    ax[7].set_ylabel("adhesion in use |a|/g [-]")
    ax[0].legend(fontsize=7)
    ax[1].legend(fontsize=6)
    ax[6].legend(fontsize=6)
    for a in axes[-1]:
        a.set_xlabel("time [s]")
    fig.suptitle(title or r0.case.name)
    return fig


def plot_improvement(improvement, metric="peak_lateral_deviation_reduction"):
    """Bar chart of an improvement column [%] per case and AFS system."""
    cases = list(dict.fromkeys(improvement["case"]))
    systems = list(dict.fromkeys(improvement["steering"]))
    fig, axes = new_figure(1, 1, figsize=(10.0, 3.8))
    ax = axes[0, 0]
    w = 0.8 / max(len(systems), 1)
    for k, s in enumerate(systems):
        sub = improvement[improvement["steering"] == s].set_index("case")
        vals = [float(sub.loc[c, metric]) if c in sub.index else np.nan for c in cases]
        ax.bar(np.arange(len(cases)) + (k - 0.5 * (len(systems) - 1)) * w, vals, w,
               label=s, color=COLORS.get(s))
    ax.set_xticks(np.arange(len(cases)))
    ax.set_xticklabels(cases, rotation=20, ha="right", fontsize=8)
    ax.axhline(0.0, color="k", lw=0.8)
    ax.set_ylabel(metric.replace("_", " ") + " [%]")
    ax.legend(fontsize=8)
    return fig


def save_case_plots(runs, out_dir, dpi=90):
    """Save the trajectory and histories of one case; returns the two file paths."""
    from pathlib import Path

    name = safe_name(str(runs[0].case.name), "case.name")  # a file name inside out_dir
    out = Path(out_dir)
    p1 = save_fixed_layout(plot_case_trajectory(runs), out / f"{name}-trajectory.png",
                           _TRAJ_MARGINS, dpi=dpi)
    p2 = save_fixed_layout(plot_case_histories(runs), out / f"{name}-histories.png",
                           _HIST_MARGINS, dpi=dpi)
    return p1, p2
