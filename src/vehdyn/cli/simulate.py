"""``vehdyn simulate SCENARIO --out DIR``: run a full-vehicle scenario, write results and plots."""

from __future__ import annotations

import math
import time

import typer

from . import say
from ._compile import compiled_before, first_use_message

__all__ = ["register", "summary"]


def summary(res) -> dict:
    """The figures ``vehdyn simulate`` prints, SI units (angles in rad), as a dict."""
    t = res.time
    fz = [f"fz_{c}" for c in ("fl", "fr", "rl", "rr") if f"fz_{c}" in res]
    out = {
        "samples": len(res),
        "t_start": float(t[0]),
        "t_end": float(t[-1]),
        "max_abs_yaw_rate": float(res["yaw_rate"].abs().max()),
        "max_abs_lateral_acceleration": float(res["lateral_acceleration"].abs().max()),
        "max_abs_roll": float(res["roll"].abs().max()),
        "max_abs_sideslip": float(res["sideslip"].abs().max()),
        "speed_start": float(res["speed"].iloc[0]),
        "speed_end": res.final("speed"),
        "x_end": res.final("x"),
        "y_end": res.final("y"),
        "min_tire_load": float(min(res[c].min() for c in fz)) if fz else float("nan"),
        "units": {"t_start": "s", "t_end": "s", "max_abs_yaw_rate": "rad/s",
                  "max_abs_lateral_acceleration": "m/s^2", "max_abs_roll": "rad",
                  "max_abs_sideslip": "rad", "speed_start": "m/s", "speed_end": "m/s",
                  "x_end": "m", "y_end": "m", "min_tire_load": "N"},
    }
    return out


def _lines(s: dict) -> list[str]:
    return [
        f"  {s['samples']} samples, t = {s['t_start']:g} .. {s['t_end']:g} s",
        f"  max |yaw rate|             {math.degrees(s['max_abs_yaw_rate']):8.2f} deg/s",
        f"  max |lateral acceleration| {s['max_abs_lateral_acceleration']:8.2f} m/s^2",
        f"  max |roll|                 {math.degrees(s['max_abs_roll']):8.2f} deg",
        f"  max |sideslip|             {math.degrees(s['max_abs_sideslip']):8.2f} deg",
        f"  speed start / end          {s['speed_start']:8.2f} / {s['speed_end']:.2f} m/s",
        f"  final position X, Y        {s['x_end']:8.2f}, {s['y_end']:.2f} m",
        f"  min tire load              {s['min_tire_load']:8.0f} N",
    ]


def register(app: typer.Typer) -> None:
    """Add ``vehdyn simulate`` to the typer app."""

    @app.command("simulate")
    def simulate(
        scenario: str = typer.Argument(None, help="shipped scenario name or path to a .toml"),
        out: str = typer.Option("vehdyn-out", "--out", "-o", help="output folder"),
        plots: bool = typer.Option(True, "--plots/--no-plots", help="write the standard plots"),
        integrator: str = typer.Option(None, "--integrator",
                                       help="override: rk4 or semi_implicit_euler"),
        list_only: bool = typer.Option(False, "--list", help="list shipped scenarios and exit"),
        as_json: bool = typer.Option(False, "--json", help="print the summary as JSON (SI)"),
    ) -> None:
        """Run a 14-dof full-vehicle scenario; write result.csv, result.parquet, result.mat
        and plots (``vehdyn animate DIR --out run.gif`` animates it)."""
        from ..errors import ParameterError, SimulationError
        from ..full_vehicle import simulate as run
        from ..scenarios import list_scenarios, load_scenario
        from ._args import echo_json, out_folder

        if list_only:
            names = list_scenarios()
            if as_json:
                echo_json({n: load_scenario(n).description for n in names})
                return
            for name in names:
                typer.echo(f"{name:22s} {load_scenario(name).description}")
            return
        if scenario is None:
            raise ParameterError("SCENARIO", None,
                                 f"give a shipped scenario ({', '.join(list_scenarios())}) "
                                 "or a .toml file")
        folder = out_folder(out)  # before the computation: a bad --out fails at once
        scn = load_scenario(scenario)
        if integrator:
            if integrator not in ("rk4", "semi_implicit_euler"):
                raise ParameterError("--integrator", integrator,
                                     "must be rk4 or semi_implicit_euler")
            scn = scn.replace(integrator=integrator)
        cold = not compiled_before()
        if cold:
            say(first_use_message(), err=True)
        failed = None
        t0 = time.perf_counter()
        try:
            res = run(scn)
        except SimulationError as exc:
            failed = exc
            res = exc.result
        except KeyboardInterrupt:
            typer.echo(f"\ninterrupted: {scn.name} did not finish; nothing written to {folder}",
                       err=True)
            raise typer.Exit(130) from None
        wall = time.perf_counter() - t0
        s = {"scenario": scn.name, "description": scn.description,
             "status": "ok" if failed is None else str(failed),
             "wall_time": wall, "compiled": cold, "files": []}
        if res is not None and len(res) > 0:
            s.update(summary(res))
            s["files"] = [str(res.to_csv(folder / "result.csv")),
                          str(res.to_parquet(folder / "result.parquet")),
                          str(res.to_mat(folder / "result.mat"))]
            if plots and len(res) > 1:
                from ..plots.full_vehicle import standard_plots

                s["files"] += [str(p) for p in standard_plots(res, folder)]
        if as_json:
            echo_json(s)
        else:
            say(f"{scn.name}: {scn.description}")
            if res is not None and len(res) > 0:
                for line in _lines(s):
                    say(line)
            say(f"  {'compiled (once) and ran' if cold else 'ran'} in {wall:.1f} s"
                + (" (later runs load the compiled code from the cache)" if cold else ""))
            if s["files"]:
                say(f"  wrote {len(s['files'])} files to {folder}/ (result.csv, "
                    "result.parquet, result.mat" + (", plots)" if plots else ")"))
        if failed is not None:
            raise failed
