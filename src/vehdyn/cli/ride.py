"""``vehdyn ride``: natural frequencies, rms and weighted rms acceleration and the ISO 2631
verdict of a vehicle on an ISO 8608 road."""

from __future__ import annotations

import json
from pathlib import Path

import typer


def register(app: typer.Typer) -> None:
    """Add the ``vehdyn ride`` command to the typer app."""
    @app.command("ride")
    def ride(
        vehicle: str = typer.Option("thesis-ride-7dof", "--vehicle",
                                    help="preset name or path to a vehicle .toml"),
        road: str = typer.Option("C", "--road", help="ISO 8608 road class A..H (class mean)"),
        speed: str = typer.Option("80 km/h", "--speed",
                                  help="speed with its unit: '80 km/h' or '22 m/s'"),
        tracks: str = typer.Option("coherent", "--tracks",
                                   help="left/right tracks: same, independent or coherent"),
        as_json: bool = typer.Option(False, "--json", help="print the figures as JSON (SI)"),
        out: str | None = typer.Option(None, "--out", help="folder for the plots (PNG)"),
    ) -> None:
        """Ride comfort of a vehicle (7-dof full car and quarter cars) on a random road."""
        from ..errors import ParameterError
        from ..params import load_vehicle
        from ..ride.analysis import ride_analysis
        from ._args import out_folder
        from ._args import speed as read_speed

        v = read_speed(speed)
        if out is not None:
            out_folder(out)
        car = load_vehicle(vehicle)
        try:
            res = ride_analysis(car, road, v, tracks=tracks)
        except ParameterError as exc:  # name the option the user typed
            option = _OPTIONS.get(exc.field)
            if option is None:
                raise
            raise ParameterError(option, speed if option == "--speed" else exc.value,
                                 exc.allowed + (" (m/s, or a quantity such as '80 km/h')"
                                                if option == "--speed" else "")) from None
        figures = []
        if out is not None:
            from ._compile import notice

            notice(("ride",), "the ride models' time-domain loop")
            figures = _plots(car, res, out)
        if as_json:
            d = {k: val for k, val in res.items()
                 if k not in ("assessment", "f", "psd_sprung_acceleration")}
            d["assessment"] = res["assessment"].to_dict()
            d["figures"] = [str(p) for p in figures]
            typer.echo(json.dumps(d, indent=1))
            return
        typer.echo(f"{car.name} on ISO 8608 class {res['road_class']} at {v * 3.6:.1f} km/h "
                   f"(tracks: {tracks})")
        def _mode(label: str) -> str:
            parts = label.replace("-", "+").split("+")
            if all(p.startswith("unsprung_") for p in parts):
                return "wheel hop " + label.replace("unsprung_", "")
            return label

        typer.echo("  7-dof modes: " + ", ".join(
            f"{_mode(m)} {fr:.2f} Hz" for m, fr in zip(res["full_car_modes"],
                                                       res["full_car_frequencies_hz"],
                                                       strict=True)))
        qf, qr = res["quarter_car_front_hz"], res["quarter_car_rear_hz"]
        typer.echo(f"  quarter car front {qf[0]:.2f} / {qf[1]:.2f} Hz, "
                   f"rear {qr[0]:.2f} / {qr[1]:.2f} Hz")
        bp = res["bounce_pitch"]
        typer.echo(f"  bounce-pitch (ride rates): {bp['natural_frequencies_hz'][0]:.2f} / "
                   f"{bp['natural_frequencies_hz'][1]:.2f} Hz, k^2/ab {bp['dynamic_index']:.2f}, "
                   "modes " + " / ".join(bp["mode_characters"]) + ", nodes "
                   + " / ".join("at infinity" if x is None else f"{x:+.2f} m"
                                for x in bp["oscillation_centres_m"]))
        for k, val in res["rms"].items():
            typer.echo(f"  rms {k:24s} {val:10.4g} {res['rms_units'][k]}")
        typer.echo(f"  weighted rms acceleration ({res['weighting']}) "
                   f"{res['weighted_rms_acceleration']:.3f} m/s^2: {res['comfort_reaction']}")
        typer.echo(f"  ISO 2631 reduced comfort: {res['verdict']}")
        for p in figures:
            typer.echo(f"  figure {p}")


#: ride_analysis fields and the options of ``vehdyn ride`` they come from.
_OPTIONS = {"road_class": "--road", "speed": "--speed", "tracks": "--tracks"}


def _plots(car, res, out: Path) -> list[Path]:
    import numpy as np

    from .._validate import output_folder
    from ..plots._style import save
    from ..plots.ride import (
        plot_bump_response,
        plot_comfort_bands,
        plot_frf,
        plot_response_psd,
        plot_road_psd,
    )
    from ..ride import QuarterCar
    from ..road import CosineBump, iso8608_psd

    out = output_folder(out, "--out")  # a clean error for a file, not an OSError
    paths = []
    q = QuarterCar.from_vehicle(car, "front", tire_damping=False)
    paths.append(save(plot_frf(q, np.geomspace(0.1, 100, 800)), out / "ride_frf_front.png"))
    paths.append(save(plot_road_psd({f"class {c}": iso8608_psd(c) for c in "ABCDEFGH"}),
                      out / "ride_road_psd.png"))
    paths.append(save(plot_response_psd(res["f"], res["psd_sprung_acceleration"]),
                      out / "ride_response_psd.png"))
    paths.append(save(plot_comfort_bands(res["assessment"]), out / "ride_comfort_bands.png"))
    v = res["speed_m_s"]
    bump = q.simulate(CosineBump(1.0, height=0.05, length=0.6), v, t_end=max(2.0, 12.0 / v),
                      x_start=0.0)
    paths.append(save(plot_bump_response(bump, title=f"front quarter car over a 5 cm cosine "
                                         f"bump at {v * 3.6:.0f} km/h"),
                      out / "ride_bump_front.png"))
    return paths
