"""Common figure set-up for vehdyn plots (headless backend, consistent look)."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg", force=False)

import matplotlib.pyplot as plt  # noqa: E402

from ..io import save_figure  # noqa: E402

__all__ = ["plt", "new_figure", "save"]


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
