"""``vehdyn run [STUDY.toml] [--out DIR]``: the AFS study (conventional vs AFS) with its report."""

from __future__ import annotations

import typer


def register(app: typer.Typer) -> None:
    @app.command("run")
    def run(
        study: str = typer.Argument(
            "default", help="a study .toml file or the name of a shipped study (default)"),
        out: str = typer.Option("vehdyn-out", "--out", "-o",
                                 help="output folder (summary.csv, index.html, figures)"),
        quick: float = typer.Option(1.0, "--duration-factor", min=0.05, max=1.0,
                                    help="scale every case's duration (quick looks)"),
    ) -> None:
        """Run a steering study (default: AFS against conventional steering under side wind
        and changing adhesion on the 14-dof vehicle) and write its table, plots and HTML."""
        import time

        from .._validate import output_folder
        from ..report import write_study_report
        from ..study import load_study, run_study

        out = output_folder(out, "--out")
        st = load_study(study)
        if quick < 1.0:
            st = st.shortened(quick)
        total = len(st.cases) * len(st.steering)
        typer.echo(f"study {st.name}: {len(st.cases)} cases x {len(st.steering)} steering "
                   f"systems on {st.vehicle.name} (first run compiles the model)")
        t0 = time.perf_counter()
        sr = None
        try:
            with typer.progressbar(length=total, label="running", show_pos=True) as bar:
                last = [0]

                def progress(done, _total, label):
                    bar.label = f"{label:38.38s}"
                    bar.update(done - last[0])
                    last[0] = done

                sr = run_study(st, progress=progress)
            note = ""
            if sr.interrupted:
                note = (f"Interrupted (Ctrl-C): {len(sr.runs)} of {total} runs finished; "
                        "the tables and figures show those only.")
            page = write_study_report(sr, out, note=note)
        except KeyboardInterrupt:  # before any run finished, or while writing (atomic files)
            what = ("before any run finished; nothing written" if sr is None else
                    "while writing the report; the files written are whole, the rest missing")
            typer.echo(f"\ninterrupted {what} ({out})", err=True)
            raise typer.Exit(130) from None
        wall = time.perf_counter() - t0
        cols = ["case", "steering", "peak_lateral_deviation", "final_lateral_deviation",
                "peak_yaw_rate_error", "peak_sideslip", "peak_afs_angle",
                "rms_steering_wheel_rate", "cones_hit"]
        import math

        typer.echo("")
        typer.echo(f"{'case':28s} {'steering':12s} {'peak dev':>9s} {'final dev':>9s} "
                   f"{'peak r err':>10s} {'beta':>6s} {'AFS':>5s} {'SW rate':>8s} {'cones':>5s}")
        typer.echo(f"{'':28s} {'':12s} {'[m]':>9s} {'[m]':>9s} {'[rad/s]':>10s} "
                   f"{'[deg]':>6s} {'[deg]':>5s} {'[deg/s]':>8s} {'':>5s}")
        for _, row in sr.summary[cols].iterrows():
            typer.echo(f"{row['case']:28.28s} {row['steering']:12s} "
                       f"{row['peak_lateral_deviation']:9.3f} "
                       f"{row['final_lateral_deviation']:9.3f} "
                       f"{row['peak_yaw_rate_error']:10.4f} "
                       f"{math.degrees(row['peak_sideslip']):6.2f} "
                       f"{math.degrees(row['peak_afs_angle']):5.2f} "
                       f"{math.degrees(row['rms_steering_wheel_rate']):8.1f} "
                       f"{int(row['cones_hit']):5d}")
        typer.echo("")
        typer.echo("AFS against conventional (% reduction; positive = better):")
        for _, row in sr.improvement.iterrows():
            typer.echo(f"  {row['case']:28.28s} {row['steering']:8s} "
                       f"peak dev {row['peak_lateral_deviation_reduction']:+6.1f}  "
                       f"peak yaw-rate err {row['peak_yaw_rate_error_reduction']:+6.1f}  "
                       f"peak sideslip {row['peak_sideslip_reduction']:+6.1f}")
        typer.echo(f"\nwrote {out / 'summary.csv'} and {page} ({wall:.1f} s)")
        if sr.interrupted:
            typer.echo(f"interrupted: kept the {len(sr.runs)} of {total} runs that finished "
                       f"(in {out}); exit status 130", err=True)
            raise typer.Exit(130)
