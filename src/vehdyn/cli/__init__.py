"""The ``vehdyn`` command: a thin layer over the API.

Each area registers its commands from its own module (``vehdyn.cli.<area>``) through a
``register(app)`` function, so that the command tree grows with the library without one file
that every area edits.
"""

from __future__ import annotations

import importlib

import typer

__all__ = ["app", "main"]

app = typer.Typer(
    name="vehdyn",
    help="vehdyn: road-vehicle dynamics (tires, handling, ride, 14-dof full vehicle, AFS study).",
    no_args_is_help=True,
    add_completion=False,
    pretty_exceptions_enable=False,
)

#: Modules of vehdyn.cli that register commands, in the order they appear in --help.
AREAS = ("run", "tire", "handling", "ride", "suspension", "performance", "simulate", "sweep",
         "info")

for _area in AREAS:
    try:
        _mod = importlib.import_module(f"{__name__}.{_area}")
    except ModuleNotFoundError as _exc:  # an area not written yet in this checkout
        if _exc.name != f"{__name__}.{_area}":
            raise
        continue
    _mod.register(app)


def main() -> None:
    """Entry point of the ``vehdyn`` console script; ParameterError becomes a clean message."""
    from ..errors import ParameterError, SimulationError

    try:
        app()
    except (ParameterError, SimulationError) as exc:
        typer.secho(f"error: {exc}", fg=typer.colors.RED, err=True)
        raise SystemExit(2) from None
