"""Common figure set-up for vehdyn plots (headless backend, consistent look)."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg", force=False)

import matplotlib.pyplot as plt  # noqa: E402

from ..io import save_figure  # noqa: E402

__all__ = ["plt", "new_figure", "save", "words", "display_scale", "axis_label"]


def new_figure(nrows: int = 1, ncols: int = 1, *, figsize=None, sharex: bool = False):
    """A figure with a grid of axes, sized for a report page."""
    if figsize is None:
        figsize = (6.4 * min(ncols, 2), 3.0 + 2.2 * nrows)
    fig, axes = plt.subplots(nrows, ncols, figsize=figsize, sharex=sharex, squeeze=False)
    for ax in axes.flat:
        ax.grid(True, alpha=0.3)
    return fig, axes


def save(fig, path, dpi: int = 110):
    """Save a figure as PNG (creating the folder) and close it; returns the path."""
    from pathlib import Path

    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.tight_layout()
    save_figure(fig, path, dpi=dpi)  # atomic (vehdyn.io)
    plt.close(fig)
    return path


#: Words for column names whose underscores alone do not read well.
_WORDS = {
    "x": "X position", "y": "Y position", "vx": "longitudinal velocity",
    "vy": "lateral velocity", "ax": "longitudinal acceleration",
    "ay": "lateral acceleration", "fl": "front left", "fr": "front right",
    "rl": "rear left", "rr": "rear right", "fz": "tire load", "fy": "lateral tire force",
    "fx": "longitudinal tire force", "afs": "AFS", "cg": "CG", "sw": "steering-wheel",
    "mu": "adhesion", "zs": "sprung-mass displacement", "zu": "unsprung-mass displacement",
}


def words(name: str) -> str:
    """A column name in words: ``"yaw_rate"`` -> ``"yaw rate"``, ``"fz_fl"`` ->
    ``"tire load front left"``."""
    return " ".join(_WORDS.get(p, p) for p in str(name).split("_") if p)


def display_scale(unit: str) -> tuple[float, str]:
    """``(factor, unit)`` to draw an SI quantity: radians in degrees, the rest as it is."""
    import math

    table = {"rad": (180.0 / math.pi, "deg"), "rad/s": (180.0 / math.pi, "deg/s"),
             "rad/s^2": (180.0 / math.pi, "deg/s^2")}
    return table.get(unit, (1.0, unit))


def axis_label(name: str, unit: str, *, wrap: bool = False) -> str:
    """An axis label in words with its unit: ``"yaw rate [deg/s]"``."""
    sep = "\n" if wrap else " "
    return f"{words(name)}{sep}[{unit}]" if unit and unit != "-" else words(name)
