"""``vehdyn simulate SCENARIO --out DIR``: run a full-vehicle scenario, write results and plots."""

from __future__ import annotations

import math

import typer


def _summary(res) -> list[str]:
    t = res.time
    lines = [
        f"  {len(res)} samples, t = {t[0]:g} .. {t[-1]:g} s",
        f"  max |yaw rate|             {math.degrees(abs(res['yaw_rate']).max()):8.2f} deg/s",
        f"  max |lateral acceleration| {abs(res['lateral_acceleration']).max():8.2f} m/s^2",
        f"  max |roll|                 {math.degrees(abs(res['roll']).max()):8.2f} deg",
        f"  max |sideslip|             {math.degrees(abs(res['sideslip']).max()):8.2f} deg",
        f"  speed start / end          {res['speed'][0]:8.2f} / {res['speed'][-1]:.2f} m/s",
        f"  final position X, Y        {res['x'][-1]:8.2f}, {res['y'][-1]:.2f} m",
        f"  min tire load              "
        f"{min(res[f'fz_{c}'].min() for c in ('fl', 'fr', 'rl', 'rr')):8.0f} N",
    ]
    wall = res.meta.get("wall_time")
    if wall:
        lines.append(f"  wall time {wall * 1e3:.1f} ms (first run in a process includes loading "
                     "the compiled kernels)")
    return lines


def register(app: typer.Typer) -> None:
    @app.command("simulate")
    def simulate(
        scenario: str = typer.Argument(..., help="shipped scenario name or path to a .toml"),
        out: str = typer.Option("vehdyn-out", "--out", "-o", help="output folder"),
        plots: bool = typer.Option(True, "--plots/--no-plots", help="write the standard plots"),
        integrator: str = typer.Option(None, "--integrator",
                                       help="override: rk4 or semi_implicit_euler"),
        list_only: bool = typer.Option(False, "--list", help="list shipped scenarios and exit"),
    ) -> None:
        """Run a 14-dof full-vehicle scenario; write result.csv, result.parquet and plots."""
        from .._validate import output_folder
        from ..errors import SimulationError
        from ..full_vehicle import simulate as run
        from ..scenarios import list_scenarios, load_scenario

        if list_only:
            for name in list_scenarios():
                typer.echo(f"{name:22s} {load_scenario(name).description}")
            return
        out = output_folder(out, "--out")  # a clean error for a file, not an OSError
        scn = load_scenario(scenario)
        if integrator:
            scn = scn.replace(integrator=integrator)
        failed = None
        try:
            res = run(scn)
        except SimulationError as exc:
            failed = exc
            res = exc.result
        except KeyboardInterrupt:
            typer.echo(f"\ninterrupted: {scn.name} did not finish; nothing written to {out}",
                       err=True)
            raise typer.Exit(130) from None
        if res is not None and len(res) > 0:
            res.to_csv(out / "result.csv")
            res.to_parquet(out / "result.parquet")
            if plots and len(res) > 1:
                from ..plots.full_vehicle import standard_plots

                standard_plots(res, out)
            typer.echo(f"{scn.name}: {scn.description}")
            for line in _summary(res):
                typer.echo(line)
            typer.echo(f"  wrote {out / 'result.csv'}, {out / 'result.parquet'}"
                       + (" and plots" if plots else ""))
        if failed is not None:
            raise failed
