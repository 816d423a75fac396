"""``vehdyn run [STUDY.toml] [--out DIR]``: the AFS study (conventional vs AFS) with its report."""

from __future__ import annotations

import math
import time

import typer

from . import say, state
from ._compile import compiled_before, first_use_message

__all__ = ["register"]

_COLS = ["case", "steering", "status", "peak_lateral_deviation", "final_lateral_deviation",
         "peak_yaw_rate_error", "peak_sideslip", "peak_afs_angle", "rms_steering_wheel_rate",
         "cones_hit"]


def _cell(v, fmt: str, width: int, scale: float = 1.0) -> str:
    """A number, or a dash where it does not apply (NaN)."""
    try:
        x = float(v)
    except (TypeError, ValueError):
        return f"{'-':>{width}s}"
    return f"{'-':>{width}s}" if not math.isfinite(x) else f"{x * scale:{width}{fmt}}"


def _print_tables(sr) -> None:
    say("")
    say(f"{'case':26s} {'steering':14s} {'peak dev':>9s} {'final dev':>9s} "
        f"{'peak r err':>10s} {'beta':>6s} {'AFS':>5s} {'SW rate':>8s} {'cones':>5s}  status")
    say(f"{'':26s} {'':14s} {'[m]':>9s} {'[m]':>9s} {'[rad/s]':>10s} "
        f"{'[deg]':>6s} {'[deg]':>5s} {'[deg/s]':>8s} {'':>5s}")
    deg = 180.0 / math.pi
    for _, row in sr.summary.iterrows():
        afs = _cell(row["peak_afs_angle"], ".2f", 5, deg) if row["steering"] != \
            "conventional" else f"{'-':>5s}"
        say(f"{row['case']:26.26s} {row['steering']:14s} "
            f"{_cell(row['peak_lateral_deviation'], '.3f', 9)} "
            f"{_cell(row['final_lateral_deviation'], '.3f', 9)} "
            f"{_cell(row['peak_yaw_rate_error'], '.4f', 10)} "
            f"{_cell(row['peak_sideslip'], '.2f', 6, deg)} {afs} "
            f"{_cell(row['rms_steering_wheel_rate'], '.1f', 8, deg)} "
            f"{_cell(row['cones_hit'], '.0f', 5)}  {row.get('status', 'ok')}")
    say("")
    say("AFS against conventional (% reduction; positive = better):")
    any_na = False
    for _, row in sr.improvement.iterrows():
        cells = []
        for col, label in (("peak_lateral_deviation_reduction", "peak dev"),
                           ("peak_yaw_rate_error_reduction", "peak yaw-rate err"),
                           ("peak_sideslip_reduction", "peak sideslip")):
            v = float(row[col])
            any_na |= not math.isfinite(v)
            cells.append(f"{label} {'n/a':>6s}" if not math.isfinite(v) else
                         f"{label} {v:+6.1f}")
        say(f"  {row['case']:26.26s} {row['steering']:14s} " + "  ".join(cells))
    if any_na:
        say("  n/a: the conventional car's value is too small for a percentage "
            "(vehdyn.study.metrics.IMPROVEMENT_FLOORS)")


def register(app: typer.Typer) -> None:
    """Add ``vehdyn run`` to the typer app."""

    @app.command("run")
    def run(
        study: str = typer.Argument(
            "default", help="a study .toml file or the name of a shipped study (default)"),
        out: str = typer.Option("vehdyn-out", "--out", "-o",
                                help="output folder (summary.csv, index.html, figures)"),
        quick: float = typer.Option(1.0, "--duration-factor",
                                    help="scale every case's duration (refused below the "
                                         "factor that would cut a case's gust, track or "
                                         "braking)"),
        cases: str = typer.Option(None, "--cases",
                                  help="run only these cases (comma-separated names)"),
        animation: bool = typer.Option(True, "--animation/--no-animation",
                                       help="embed a top-view animation in index.html"),
        as_json: bool = typer.Option(False, "--json",
                                     help="print the summary and improvement as JSON (SI)"),
    ) -> None:
        """Run a steering study (default: AFS against conventional steering under side wind
        and changing adhesion on the 14-dof vehicle) and write its table, plots and HTML."""
        from dataclasses import replace

        from ..errors import ParameterError
        from ..report import write_study_report
        from ..study import load_study, run_study
        from ._args import echo_json, out_folder

        folder = out_folder(out)
        st = load_study(study)
        if cases:
            names = [c.name for c in st.cases]
            wanted = [c.strip() for c in cases.split(",") if c.strip()]
            unknown = [c for c in wanted if c not in names]
            if unknown or not wanted:
                raise ParameterError("--cases", cases, "must be comma-separated case names "
                                     f"of study {st.name!r}: {', '.join(names)}")
            st = replace(st, cases=tuple(c for c in st.cases if c.name in wanted))
        if quick != 1.0:
            try:
                st = st.shortened(quick, keep_events=True)
            except ParameterError as exc:
                raise ParameterError("--duration-factor", quick, exc.allowed) from None
        total = len(st.cases) * len(st.steering)
        cold = not compiled_before()
        say(f"study {st.name}: {len(st.cases)} cases x {len(st.steering)} steering "
            f"systems on {st.vehicle.name}", err=as_json)
        if cold:
            say(first_use_message(), err=True)
        t0 = time.perf_counter()
        first = {}
        show_bar = not (state["quiet"] or as_json)
        sr = None
        try:
            with typer.progressbar(length=total, label="running", show_pos=True,
                                   file=None if show_bar else _Null()) as bar:
                last = [0]

                def progress(done, _total, label):
                    if done == 1:
                        first["t"] = time.perf_counter() - t0
                    bar.label = f"{label:38.38s}"
                    bar.update(done - last[0])
                    last[0] = done

                sr = run_study(st, progress=progress)
            t_runs = time.perf_counter() - t0
            note = ""
            if sr.interrupted:
                note = (f"Interrupted (Ctrl-C): {len(sr.runs)} of {total} runs finished; "
                        "the tables and figures show those only.")
            anim = _pick_animation(sr) if animation else None
            page = write_study_report(sr, folder, note=note, animate=anim)
        except KeyboardInterrupt:  # before any run finished, or while writing (atomic files)
            what = ("before any run finished; nothing written" if sr is None else
                    "while writing the report; the files written are whole, the rest missing")
            say(f"\ninterrupted {what} ({folder})", err=True)
            raise typer.Exit(130) from None
        wall = time.perf_counter() - t0
        timing = {"wall_time": wall, "runs_time": t_runs, "first_run_time": first.get("t"),
                  "compiled": cold}
        if as_json:
            echo_json({"study": st.name, "summary": sr.summary.to_dict(orient="records"),
                       "improvement": sr.improvement.to_dict(orient="records"),
                       "units": sr.units, "files": [str(page), str(folder / "summary.csv")],
                       "timing": timing, "interrupted": sr.interrupted})
        else:
            _print_tables(sr)
            note = ""
            if cold and first.get("t") is not None:
                note = (f"; the first run included compiling the model once "
                        f"({first['t']:.1f} s)")
            say(f"\nwrote {folder / 'summary.csv'} and {page} ({wall:.1f} s{note})")
        if sr.interrupted:
            say(f"interrupted: kept the {len(sr.runs)} of {total} runs that finished "
                f"(in {folder}); exit status 130", err=True)
            raise typer.Exit(130)


def _pick_animation(sr):
    """The run the page animates: AFS (PID, estimate) in the dry ISO lane change, else the
    first AFS run of the first case with a track, else the first run."""
    prefer = [r for r in sr.runs if r.track is not None and r.steering == "afs-pid"]
    prefer += [r for r in sr.runs if r.track is not None]
    prefer += list(sr.runs)
    return prefer[0] if prefer else None


class _Null:
    """A file that swallows what is written (the progress bar under --quiet/--json)."""

    def write(self, _s):
        return 0

    def flush(self):
        return None

    def isatty(self):
        return False
