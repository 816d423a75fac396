"""Design sweeps at scale: parameter studies, Monte Carlo and a cluster through Dask.

A sweep runs the 14-dof full vehicle (:func:`vehdyn.full_vehicle.simulate_many`, the compiled
batch) over factors named by their dotted parameter names, placed by a design (full grid,
Latin hypercube, Sobol, Monte Carlo, Saltelli), and keeps metrics of every run (and, when
asked, time histories) in an xarray Dataset::

    import vehdyn as vd
    ds = vd.sweep.run(vd.load_scenario("crosswind-gust"),
                      {"speed": [20.0, 30.0], "vehicle.mass": [1300.0, 1500.0]},
                      metrics=["final:yaw_rate", "peak:lateral_acceleration", "rms:roll"])
    ds["peak:lateral_acceleration"].sel(speed=30.0)

Chunks of runs are evaluated by the ``local`` executor (threads) or by ``dask`` (a cluster);
memory is bounded by the chunk, and every chunk is reduced to its metrics at once. See
``docs/sweep.md``.
"""

from .definition import StudyCase, Sweep, list_sweeps, load_sweep, resolve_base
from .designs import DESIGNS, Levels, LogNormal, Normal, TruncatedNormal, Uniform, make_design
from .executors import EXECUTORS, auto_chunk_size, chunk_bounds, local_cluster
from .factors import parameter_names
from .metrics import REDUCTIONS, STUDY_METRICS, parse_metric
from .results import open_sweep, save, summary, to_table
from .runner import run, run_sweep
from .sensitivity import main_effects, sobol_indices

__all__ = [
    "run",
    "run_sweep",
    "Sweep",
    "StudyCase",
    "load_sweep",
    "list_sweeps",
    "resolve_base",
    "parameter_names",
    "make_design",
    "DESIGNS",
    "EXECUTORS",
    "REDUCTIONS",
    "STUDY_METRICS",
    "parse_metric",
    "Levels",
    "Normal",
    "Uniform",
    "LogNormal",
    "TruncatedNormal",
    "save",
    "open_sweep",
    "to_table",
    "summary",
    "sobol_indices",
    "main_effects",
    "local_cluster",
    "auto_chunk_size",
    "chunk_bounds",
]
