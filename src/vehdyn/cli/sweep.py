"""``vehdyn sweep FILE.toml [--executor local|dask] [--scheduler ADDR] [--out DIR]``: run a
sweep (a file or a shipped sweep name) and write its dataset, tables, plots and HTML page."""

from __future__ import annotations

import io
import json
import math

import typer


def register(app: typer.Typer) -> None:
    """Add the ``sweep`` command to the ``vehdyn`` command line."""
    @app.command("sweep")
    def sweep(
        file: str = typer.Argument(None, help="a sweep .toml file or the name of a shipped "
                                   "sweep (crosswind-monte-carlo, step-steer-grid, ...)"),
        executor: str = typer.Option("local", "--executor", "-e", help="local or dask"),
        scheduler: str = typer.Option(None, "--scheduler",
                                      help="Dask scheduler address (tcp://host:8786); "
                                      "without it --executor dask starts a LocalCluster"),
        workers: int = typer.Option(None, "--workers", min=1,
                                    help="local threads (default: all cores) or LocalCluster "
                                    "worker processes (default 2)"),
        out: str = typer.Option("vehdyn-sweep", "--out", "-o", help="output folder"),
        n: int = typer.Option(None, "--n", min=1, help="override the number of samples"),
        chunk_size: int = typer.Option(None, "--chunk-size", min=1, help="runs per task"),
        csv: bool = typer.Option(False, "--csv", help="also write runs.csv (slow for "
                                 "large sweeps; runs.parquet is always written)"),
        as_json: bool = typer.Option(False, "--json", help="print the summary as JSON"),
        report: bool = typer.Option(True, "--report/--no-report",
                                    help="write the tables, figures and index.html"),
        list_only: bool = typer.Option(False, "--list", help="list shipped sweeps and exit"),
    ) -> None:
        """Run a design sweep (grid, Latin hypercube, Sobol, Monte Carlo, Saltelli) of the
        14-dof vehicle locally or on a Dask cluster; write sweep.zarr, runs.parquet,
        summary.csv, sensitivity.csv, figures and index.html."""
        import dataclasses
        import time

        from .._validate import output_folder
        from ..errors import ParameterError
        from ..sweep import list_sweeps, load_sweep, run_sweep, save, summary

        if list_only:
            for name in list_sweeps():
                typer.echo(name)
            return
        if file is None:  # optional only so that --list needs no file
            raise ParameterError("file", None, "give a sweep .toml file or a shipped sweep "
                                 f"name ({', '.join(list_sweeps())}), or --list")
        if executor not in ("local", "dask"):
            raise ParameterError("--executor", executor, "must be local or dask")
        if scheduler is not None and executor != "dask":
            raise ParameterError("--scheduler", scheduler, "needs --executor dask")
        folder = output_folder(out, "--out")
        sw = load_sweep(file)
        if n is not None:
            if sw.design == "grid":
                raise ParameterError("--n", n, "is not used by a grid sweep")
            sw = dataclasses.replace(sw, n=n)
        design, _ = sw.plan()
        if not as_json:
            typer.echo(f"sweep {sw.name}: {design.kind} design, {design.n_runs} runs "
                       f"({', '.join(f'{k} {v}' for k, v in design.dims.items())}) on "
                       f"{executor} (first runs in a process load the compiled kernels)")
        t0 = time.perf_counter()
        try:
            with typer.progressbar(length=design.n_runs, label="running", show_pos=True,
                                   file=None if not as_json else io.StringIO()) as bar:
                last = [0]

                def progress(done, _total):
                    bar.update(done - last[0])
                    last[0] = done

                ds = run_sweep(sw, executor, scheduler, workers=workers,
                               chunk_size=chunk_size, progress=progress)
        except KeyboardInterrupt:  # the sweep engine keeps no partial dataset: nothing written
            typer.echo(f"\ninterrupted: the sweep did not finish; nothing written to {folder}",
                       err=True)
            raise typer.Exit(130) from None
        wall = time.perf_counter() - t0
        if report:
            from ..report.sweep_page import write_sweep_report

            page = write_sweep_report(ds, folder, csv=csv)
        else:
            save(ds, folder / "sweep.zarr")
            page = None
        summ = summary(ds)
        if as_json:
            typer.echo(json.dumps({"name": sw.name, "runs": design.n_runs,
                                   "wall_time_s": wall, "summary": summ.to_dict("records")},
                                  default=_jsonable))
            return
        typer.echo("")
        by = "steering" if "steering" in summ.columns else None
        typer.echo(f"{'metric':34s} {by or '':12s} {'ok':>7s} {'failed':>6s} {'mean':>11s} "
                   f"{'p05':>11s} {'p50':>11s} {'p95':>11s}  unit")
        for _, r in summ.iterrows():
            def f(k, r=r):
                v = r.get(k, float("nan"))
                return f"{v:11.4g}" if isinstance(v, float) and math.isfinite(v) else \
                    f"{'n/a':>11s}"
            typer.echo(f"{r['metric']:34.34s} {str(r[by]) if by else '':12.12s} "
                       f"{int(r['ok']):7d} {int(r['failed']):6d} {f('mean')} {f('p05')} "
                       f"{f('p50')} {f('p95')}  {r['units']}")
        rate = ds.attrs["simulated_time"] / max(ds.attrs["run_time"], 1e-9)
        typer.echo(f"\n{design.n_runs} runs in {wall:.1f} s ({rate:.0f} simulated vehicle-s "
                   f"per s); wrote {folder / 'sweep.zarr'}"
                   + (f" and {page}" if page else ""))


def _jsonable(v):
    try:
        return float(v)
    except (TypeError, ValueError):
        return str(v)
