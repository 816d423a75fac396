"""Tire characteristic plots, generic over any :class:`vehdyn.tires.TireModel`.

Figures of the ME 513 slides' tire chapter: lateral force against slip angle for several loads
("Cornering Force Characteristics"), aligning moment against slip angle and against lateral
force (the carpet / Gough plot the slides recommend: "more meaningful to plot SAT against
cornering force"), longitudinal force against slip, and the Fy-Fx envelope at constant slip
angles with the friction ellipse (slides, "Friction Ellipse"). Angles are plotted in degrees.
"""

from __future__ import annotations

import csv

import numpy as np

from ..io import atomic_open
from ..tires.base import pure_slip_curves
from ._style import new_figure, save

__all__ = [
    "plot_lateral",
    "plot_aligning",
    "plot_carpet",
    "plot_longitudinal",
    "plot_envelope",
    "curve_summary",
    "write_tire_curves",
    "DEFAULT_ALPHA",
    "DEFAULT_KAPPA",
]

#: Slip angles of the plots [rad]: -15 to 15 degrees.
DEFAULT_ALPHA = np.radians(np.linspace(-15.0, 15.0, 121))
#: Longitudinal slips of the plots: braking lock to +100 % driving.
DEFAULT_KAPPA = np.linspace(-1.0, 1.0, 161)


def _title(model, text):
    return f"{text} - {getattr(model, 'name', type(model).__name__)}"


def _plot_against_alpha(model, loads, alpha, ax, key, ylabel, title):
    """One pure-slip curve ``d[key]`` against slip angle [deg] per load [N]."""
    d = pure_slip_curves(model, loads, alpha, [0.0])
    fig, axes = (ax.figure, None) if ax is not None else new_figure()
    ax = ax if ax is not None else axes[0, 0]
    for i, fz in enumerate(d["loads"]):
        ax.plot(np.degrees(d["alpha"]), d[key][i], label=f"Fz = {fz / 1000:g} kN")
    ax.set_xlabel("slip angle alpha [deg]")
    ax.set_ylabel(ylabel)
    ax.set_title(_title(model, title))
    ax.legend()
    return fig


def plot_lateral(model, loads, alpha=DEFAULT_ALPHA, *, ax=None):
    """Fy [N] against slip angle [deg], one curve per load [N]."""
    return _plot_against_alpha(model, loads, alpha, ax, "fy_alpha", "lateral force Fy [N]",
                               "Lateral force (ISO-W)")


def plot_aligning(model, loads, alpha=DEFAULT_ALPHA, *, ax=None):
    """Mz [N m] against slip angle [deg], one curve per load."""
    return _plot_against_alpha(model, loads, alpha, ax, "mz_alpha",
                               "aligning moment Mz [N m]", "Aligning moment")


def plot_carpet(model, loads, alpha=DEFAULT_ALPHA, *, ax=None):
    """Carpet (Gough) plot: Mz [N m] against Fy [N] for each load, iso-slip-angle lines."""
    d = pure_slip_curves(model, loads, alpha, [0.0])
    fig, axes = (ax.figure, None) if ax is not None else new_figure()
    ax = ax if ax is not None else axes[0, 0]
    for i, fz in enumerate(d["loads"]):
        ax.plot(d["fy_alpha"][i], d["mz_alpha"][i], label=f"Fz = {fz / 1000:g} kN")
    adeg = np.degrees(d["alpha"])
    for target in (1.0, 2.0, 4.0, 8.0):
        j = int(np.argmin(np.abs(adeg - target)))
        ax.plot(d["fy_alpha"][:, j], d["mz_alpha"][:, j], "k:", lw=0.8)
        ax.annotate(f"{adeg[j]:.0f} deg", (d["fy_alpha"][-1, j], d["mz_alpha"][-1, j]),
                    fontsize=7)
    ax.set_xlabel("lateral force Fy [N]")
    ax.set_ylabel("aligning moment Mz [N m]")
    ax.set_title(_title(model, "Carpet plot Mz-Fy"))
    ax.legend()
    return fig


def plot_longitudinal(model, loads, kappa=DEFAULT_KAPPA, *, ax=None):
    """Fx [N] against longitudinal slip [%], one curve per load."""
    d = pure_slip_curves(model, loads, [0.0], kappa)
    fig, axes = (ax.figure, None) if ax is not None else new_figure()
    ax = ax if ax is not None else axes[0, 0]
    for i, fz in enumerate(d["loads"]):
        ax.plot(100.0 * d["kappa"], d["fx_kappa"][i], label=f"Fz = {fz / 1000:g} kN")
    ax.set_xlabel("longitudinal slip kappa [%]")
    ax.set_ylabel("longitudinal force Fx [N]")
    ax.set_title(_title(model, "Longitudinal force"))
    ax.legend()
    return fig


def plot_envelope(model, load, alphas_deg=(1, 2, 4, 6, 10), kappa=DEFAULT_KAPPA, *, ax=None):
    """Fy against Fx at constant slip angles (kappa swept) with the friction ellipse.

    The dashed ellipse has the pure-slip peaks ``max|Fx|`` and ``max|Fy|`` at this load as half
    axes (slides, "Friction Ellipse").
    """
    fig, axes = (ax.figure, None) if ax is not None else new_figure()
    ax = ax if ax is not None else axes[0, 0]
    for adeg in alphas_deg:
        f = model.forces(load, np.radians(adeg), kappa)
        ax.plot(f.fx, f.fy, label=f"alpha = {adeg:g} deg")
    d = pure_slip_curves(model, [load], DEFAULT_ALPHA, kappa)
    fxm = float(np.max(np.abs(d["fx_kappa"])))
    fym = float(np.max(np.abs(d["fy_alpha"])))
    t = np.linspace(0.0, 2.0 * np.pi, 241)
    ax.plot(fxm * np.cos(t), fym * np.sin(t), "k--", lw=0.8, label="friction ellipse")
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("longitudinal force Fx [N]")
    ax.set_ylabel("lateral force Fy [N]")
    ax.set_title(_title(model, f"Fy-Fx envelope, Fz = {load / 1000:g} kN"))
    ax.legend(fontsize=7)
    return fig


def curve_summary(model, loads, alpha=DEFAULT_ALPHA, kappa=DEFAULT_KAPPA) -> list[dict]:
    """Per load: peak |Fy| [N] and its slip angle [deg], cornering stiffness [N/rad], peak |Fx|
    [N] and its slip [-], longitudinal stiffness [N], peak |Mz| [N m]."""
    d = pure_slip_curves(model, loads, alpha, kappa)
    rows = []
    for i, fz in enumerate(d["loads"]):
        jy = int(np.argmax(np.abs(d["fy_alpha"][i])))
        jx = int(np.argmax(np.abs(d["fx_kappa"][i])))
        rows.append(
            {
                "load_N": float(fz),
                "peak_fy_N": float(abs(d["fy_alpha"][i, jy])),
                "alpha_at_peak_fy_deg": float(np.degrees(d["alpha"][jy])),
                "cornering_stiffness_N_per_rad": float(d["cornering_stiffness"][i]),
                "peak_fx_N": float(abs(d["fx_kappa"][i, jx])),
                "kappa_at_peak_fx": float(d["kappa"][jx]),
                "longitudinal_stiffness_N": float(d["longitudinal_stiffness"][i]),
                "peak_mz_Nm": float(np.max(np.abs(d["mz_alpha"][i]))),
            }
        )
    return rows


def write_tire_curves(model, loads, out_dir, *, alpha=DEFAULT_ALPHA, kappa=DEFAULT_KAPPA) -> dict:
    """Write the tire's PNG figures and a CSV of its curves to ``out_dir``; return a summary.

    Files: ``tire_lateral.png``, ``tire_aligning.png``, ``tire_carpet.png``,
    ``tire_longitudinal.png``, ``tire_envelope.png`` (at the middle load), ``tire_curves.csv``
    (long format: ``load_N, sweep, alpha_deg, kappa, fx_N, fy_N, mz_Nm``) and
    ``tire_summary.csv``. Returns ``{"model": name, "files": [...], "loads": [...]}`` with the
    per-load rows of :func:`curve_summary`.
    """
    from .._validate import output_folder

    out = output_folder(out_dir)
    loads = [float(f) for f in np.atleast_1d(loads)]
    files = [
        save(plot_lateral(model, loads, alpha), out / "tire_lateral.png"),
        save(plot_aligning(model, loads, alpha), out / "tire_aligning.png"),
        save(plot_carpet(model, loads, alpha), out / "tire_carpet.png"),
        save(plot_longitudinal(model, loads, kappa), out / "tire_longitudinal.png"),
        save(plot_envelope(model, loads[len(loads) // 2], kappa=kappa), out / "tire_envelope.png"),
    ]
    d = pure_slip_curves(model, loads, alpha, kappa)
    path = out / "tire_curves.csv"
    with atomic_open(path, "w", newline="") as fh:
        fh.write(f"# vehdyn tire curves: {getattr(model, 'name', '')}; ISO-W axes; SI units\n")
        w = csv.writer(fh)
        w.writerow(["load_N", "sweep", "alpha_deg", "kappa", "fx_N", "fy_N", "mz_Nm"])
        for i, fz in enumerate(d["loads"]):
            for j, a in enumerate(d["alpha"]):
                w.writerow([f"{fz:g}", "alpha", f"{np.degrees(a):.6g}", "0",
                            f"{d['fx_alpha'][i, j]:.6g}", f"{d['fy_alpha'][i, j]:.6g}",
                            f"{d['mz_alpha'][i, j]:.6g}"])
            for j, k in enumerate(d["kappa"]):
                w.writerow([f"{fz:g}", "kappa", "0", f"{k:.6g}", f"{d['fx_kappa'][i, j]:.6g}",
                            f"{d['fy_kappa'][i, j]:.6g}", "0"])
    files.append(path)
    rows = curve_summary(model, loads, alpha, kappa)
    spath = out / "tire_summary.csv"
    with atomic_open(spath, "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    files.append(spath)
    return {"model": getattr(model, "name", type(model).__name__), "files": [str(f) for f in files],
            "loads": rows}
