"""``vehdyn performance NAME``: traction, acceleration, braking and drive-cycle energy."""

from __future__ import annotations

import json
from pathlib import Path

import typer

from ..io import atomic_path, write_text

__all__ = ["register"]


def register(app: typer.Typer) -> None:
    """Add the ``vehdyn performance`` command to the typer app."""

    @app.command("performance")
    def performance(
        name: str = typer.Argument(..., help="vehicle preset name or path to a vehicle .toml"),
        cycle: str = typer.Option("WLTC3b", "--cycle",
                                  help="drive cycle: WLTC3b, NEDC, FTP75 or a CSV file"),
        mu: str | None = typer.Option(None, "--mu",
                                      help="road peak adhesion for the braking figures "
                                           "(default: the tires' own)"),
        forward: bool = typer.Option(False, "--forward",
                                     help="also run the 14-dof model over the cycle"),
        as_json: bool = typer.Option(False, "--json", help="print the figures as JSON (SI)"),
        out: str | None = typer.Option(None, "--out", help="folder for the plots and tables"),
    ) -> None:
        """Longitudinal performance of a vehicle: adhesion limits, top speed, gradeability,
        0-100 and 80-120 km/h, braking distribution and stopping distance, cycle energy."""
        from .._validate import output_folder
        from ..errors import ParameterError
        from ..params import load_vehicle
        from ..performance import cycles, performance_summary

        car = load_vehicle(name)
        mu_v = None
        if mu is not None:
            try:
                mu_v = float(mu)
            except ValueError:
                raise ParameterError("--mu", mu, "must be a number > 0") from None
            if not mu_v > 0.0 or mu_v != mu_v or mu_v > 3.0:
                raise ParameterError("--mu", mu, "must be a number in (0, 3]")
        try:
            cyc = cycles.load(cycle)
        except ParameterError as exc:
            raise ParameterError("--cycle", cycle, exc.allowed) from None
        res = performance_summary(car, cyc, mu=mu_v, forward=forward)
        files = []
        if out is not None:
            folder = output_folder(out, "--out")
            files = _write_outputs(car, cyc, res, folder, forward)
        if as_json:
            res["files"] = [str(p) for p in files]
            typer.echo(json.dumps(res, indent=1))
            return
        _print(res)
        for p in files:
            typer.echo(f"  file {p}")


def _f(x, fmt="{:.2f}", unit=""):
    return "n/a" if x is None else fmt.format(x) + (f" {unit}" if unit else "")


def _print(r: dict) -> None:
    echo = typer.echo
    echo(f"{r['vehicle']}: {r['mass']:.0f} kg, {r['drive']}, "
         f"{r['powertrain'] or 'no powertrain'}")
    t = r["tires"]
    echo(f"  tire peak friction drive {t['mu_drive_front']:.3f}/{t['mu_drive_rear']:.3f}, "
         f"brake {t['mu_brake_front']:.3f}/{t['mu_brake_rear']:.3f} (front/rear)")
    al = r["adhesion_limits"]
    echo("  traction-limited acceleration [m/s^2]: " + ", ".join(
        f"{k} {al[k]['acceleration']:.2f}" for k in ("fwd", "rwd", "awd", "vehicle")))
    if r["powertrain"]:
        ts = r["top_speed"]
        echo(f"  top speed {_f(ts['speed_kmh'], '{:.1f}', 'km/h')} in gear {ts['gear']} "
             f"({ts['limited_by']})")
        g = r["gradeability"]
        echo(f"  gradeability {_f(g['grade_percent'], '{:.1f}', '%')} in gear {g['gear']} "
             f"({g['limited_by']})")
        a = r["acceleration"]
        el = ", ".join(f"gear {k} {_f(v, '{:.2f}', 's')}"
                       for k, v in a["elasticity_80_120_kmh"].items())
        echo(f"  0-100 km/h {_f(a['t_0_100_kmh'], unit='s')} ({a['shifts_0_100_kmh']} shifts), "
             f"80-120 km/h {_f(a['t_80_120_kmh'], unit='s')}; elasticity 80-120: {el}")
    b = r["braking"]
    echo(f"  braking on mu {b['mu']:.2f}: {b['lock']['first']} axle locks first at "
         f"{_f(b['lock']['deceleration'], unit='m/s^2')}; on mu 0.3: "
         f"{b['lock_low_mu']['first']} first")
    echo("  ideal front share " + ", ".join(f"{k} {v:.3f}" for k, v in
                                           b["ideal_front_share"].items())
         + "; installed " + ", ".join(f"{k} {v:.3f}" for k, v in
                                       b["installed_front_share"].items()))
    echo("  braking efficiency " + ", ".join(f"mu {k}: {v:.3f}" for k, v in
                                            b["efficiency"].items()))
    e13 = b["ece_r13"]
    echo(f"  ECE R13-H distribution: rear not above front "
         f"{'yes' if e13['rear_not_above_front'] else 'NO'}, z >= 0.1 + 0.7(k - 0.2) "
         f"{'yes' if e13['rate_requirement'] else 'NO'}")
    s = b["stopping_100_kmh"]
    echo(f"  stopping from 100 km/h: {s['distance']:.1f} m (reaction {s['reaction']:.1f} m, "
         f"build-up {s['build_up']:.1f} m, braking {s['braking']:.1f} m)")
    c = r["cycle"]
    e = c["energy"]
    echo(f"  {c['name']}: {c['duration']:.0f} s, {c['distance'] / 1e3:.3f} km; tractive "
         f"{e['traction_energy'] / 1e6:.2f} MJ, braking {e['braking_energy'] / 1e6:.2f} MJ at "
         f"the wheels")
    if e.get("fuel_consumption_l_per_100km") is not None:
        echo(f"  fuel {e['fuel_consumption_l_per_100km']:.2f} l/100 km")
    if e.get("electricity_kwh_per_100km") is not None:
        echo(f"  electricity {e['electricity_kwh_per_100km']:.2f} kWh/100 km, regenerated "
             f"{e['regenerated_energy'] / 1e6:.2f} MJ")
    if "forward" in c:
        f = c["forward"]
        echo(f"  14-dof forward run: tractive {f['traction_energy'] / 1e6:.3f} MJ "
             f"({100 * f['traction_difference']:+.2f} % vs backward), braking "
             f"{f['braking_energy'] / 1e6:.3f} MJ ({100 * f['braking_difference']:+.2f} %), "
             f"max speed error {f['max_speed_error']:.3f} m/s")
    for n in r["notes"]:
        echo(f"  note: {n}")


def _write_outputs(car, cycle, res, folder: Path, forward: bool) -> list[Path]:
    import pandas as pd

    from ..performance import (
        PerformanceCar,
        accelerate,
        cycle_energy,
        forward_run,
        tractive_effort_diagram,
    )
    from ..plots._style import save
    from ..plots.performance import (
        plot_acceleration,
        plot_adhesion_utilisation,
        plot_brake_distribution,
        plot_cycle,
        plot_energy_breakdown,
        plot_tractive_effort,
    )

    pc = PerformanceCar.from_vehicle(car)
    files = []
    files.append(save(plot_brake_distribution(pc), folder / "performance_brake_distribution.png"))
    files.append(save(plot_adhesion_utilisation(pc),
                      folder / "performance_adhesion_utilisation.png"))
    if pc.has_powertrain:
        d = tractive_effort_diagram(pc)
        files.append(save(plot_tractive_effort(d, title=f"{car.name}: tractive effort"),
                          folder / "performance_tractive_effort.png"))
        table = pd.DataFrame({"speed_m_s": d["speed"],
                              **{f"effort_gear_{g}_N": f for g, f in
                                 zip(d["gears"], d["effort"], strict=True)},
                              "traction_limit_N": d["traction_limit"],
                              **{f"road_load_{100 * gr:.0f}pct_N": ld for gr, ld in
                                 zip(d["grades"], d["road_load"], strict=True)}})
        p = folder / "performance_tractive_effort.csv"
        with atomic_path(p) as tmp:
            table.to_csv(tmp, index=False)
        files.append(p)
        runs = {"0-100 km/h": accelerate(pc, 0.0, 100 / 3.6),
                "80-120 km/h": accelerate(pc, 80 / 3.6, 120 / 3.6)}
        files.append(save(plot_acceleration(runs, title=f"{car.name}: full-load acceleration"),
                          folder / "performance_acceleration.png"))
        e = cycle_energy(pc, cycle, series=True)
        fw = forward_run(car, cycle).result if forward else None
        files.append(save(plot_cycle(e.series, forward=fw,
                                     title=f"{car.name} on {e.cycle}"),
                          folder / "performance_cycle.png"))
        files.append(save(plot_energy_breakdown(e), folder / "performance_energy.png"))
        p = folder / "performance_cycle.csv"
        with atomic_path(p) as tmp:
            e.series.to_csv(tmp, index=False)
        files.append(p)
    p = folder / "performance_summary.json"
    import json as _json

    write_text(p, _json.dumps(res, indent=1))
    files.append(p)
    return files
