"""SimResult: a time-indexed pandas DataFrame with units and the run's metadata."""

from __future__ import annotations

import json
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from .. import __version__
from ..errors import ParameterError
from ..io import atomic_path, write_text

__all__ = ["SimResult"]


class SimResult:
    """The outcome of a simulation: columns of quantities against time.

    Parameters
    ----------
    time : array_like
        Time [s], strictly increasing.
    data : mapping of str to array_like
        One array per quantity, each as long as ``time``. Names are the quantity
        (``yaw_rate``, ``lateral_acceleration``, ``roll``...), never the unit.
    units : mapping of str to str
        The SI unit of each column (``"rad/s"``, ``"m/s^2"``, ``"-"``...).
    meta : mapping, optional
        The run's inputs (parameters, scenario, model, version). ``vehdyn_version`` is added.

    Notes
    -----
    ``frame`` is the DataFrame (index ``time``); ``result["yaw_rate"]`` gives a column as a numpy
    array. Units and metadata travel with ``to_csv`` (a JSON side file) and ``to_parquet``
    (schema metadata).
    """

    def __init__(
        self,
        time: Sequence[float] | np.ndarray,
        data: Mapping[str, Any],
        units: Mapping[str, str] | None = None,
        meta: Mapping[str, Any] | None = None,
    ) -> None:
        t = np.asarray(time, dtype=float)
        if t.ndim != 1:
            raise ParameterError("time", t.shape, "must be a 1-D array")
        if t.size > 1 and np.any(np.diff(t) <= 0):
            raise ParameterError("time", "non-increasing", "must be strictly increasing")
        cols = {}
        for k, v in data.items():
            a = np.asarray(v, dtype=float)
            if a.shape != t.shape:
                raise ParameterError(f"data[{k!r}]", a.shape, f"must have shape {t.shape}")
            cols[k] = a
        self.frame = pd.DataFrame(cols, index=pd.Index(t, name="time"))
        self.units: dict[str, str] = {"time": "s"}
        self.units.update(dict(units or {}))
        missing = [c for c in cols if c not in self.units]
        if missing:
            raise ParameterError("units", missing, "every column needs a unit ('-' if none)")
        self.meta: dict[str, Any] = dict(meta or {})
        self.meta.setdefault("vehdyn_version", __version__)

    # -- access ---------------------------------------------------------------------------
    @property
    def time(self) -> np.ndarray:
        """Time [s]."""
        return self.frame.index.to_numpy()

    @property
    def columns(self) -> list[str]:
        """Names of the quantities (without ``time``)."""
        return list(self.frame.columns)

    def __getitem__(self, name: str) -> np.ndarray:
        if name == "time":
            return self.time
        if name not in self.frame.columns:
            raise KeyError(f"{name!r} is not a column; columns: {self.columns}")
        return self.frame[name].to_numpy()

    def __contains__(self, name: object) -> bool:
        return name == "time" or name in self.frame.columns

    def __len__(self) -> int:
        return len(self.frame)

    def __repr__(self) -> str:
        t = self.time
        span = f"{t[0]:g}..{t[-1]:g} s" if t.size else "empty"
        return f"SimResult({len(self)} samples, {span}, columns={self.columns})"

    def unit(self, name: str) -> str:
        """SI unit of a column."""
        return self.units[name]

    def at(self, t: float) -> dict[str, float]:
        """All columns linearly interpolated at time ``t`` [s]."""
        return {c: float(np.interp(t, self.time, self.frame[c].to_numpy())) for c in self.columns}

    def final(self) -> dict[str, float]:
        """All columns at the last sample."""
        return {c: float(self.frame[c].iloc[-1]) for c in self.columns}

    # -- output ---------------------------------------------------------------------------
    def _json_meta(self) -> str:
        def default(o: Any) -> Any:
            if isinstance(o, np.ndarray):
                return o.tolist()
            if isinstance(o, (np.floating, np.integer)):
                return o.item()
            if isinstance(o, Path):
                return str(o)
            if hasattr(o, "to_dict"):
                return o.to_dict()
            return repr(o)

        return json.dumps({"units": self.units, "meta": self.meta}, default=default, indent=1)

    def to_csv(self, path: str | Path) -> Path:
        """Write ``time`` and every column to CSV; units and metadata to ``<path>.meta.json``.

        Both files are written atomically (:mod:`vehdyn.io`), the side file first."""
        path = Path(path)
        write_text(path.with_suffix(path.suffix + ".meta.json"), self._json_meta())
        with atomic_path(path) as tmp:
            self.frame.to_csv(tmp, index=True, float_format="%.9g")
        return path

    def to_parquet(self, path: str | Path) -> Path:
        """Write to Parquet (pyarrow) with units and metadata in the schema metadata (atomic)."""
        import pyarrow as pa
        import pyarrow.parquet as pq

        path = Path(path)
        table = pa.Table.from_pandas(self.frame.reset_index(), preserve_index=False)
        md = dict(table.schema.metadata or {})
        md[b"vehdyn"] = self._json_meta().encode()
        with atomic_path(path) as tmp:  # vehdyn.io: never a truncated file under the name
            pq.write_table(table.replace_schema_metadata(md), tmp)
        return path

    @classmethod
    def read_parquet(cls, path: str | Path) -> SimResult:
        """Read a file written by :meth:`to_parquet`."""
        import pyarrow.parquet as pq

        table = pq.read_table(path)
        info = json.loads(table.schema.metadata[b"vehdyn"].decode())
        df = table.to_pandas()
        t = df.pop("time").to_numpy()
        return cls(t, {c: df[c].to_numpy() for c in df.columns}, info["units"], info["meta"])

    @classmethod
    def read_csv(cls, path: str | Path) -> SimResult:
        """Read a file written by :meth:`to_csv` (units from the side file when present)."""
        path = Path(path)
        df = pd.read_csv(path)
        side = path.with_suffix(path.suffix + ".meta.json")
        info = json.loads(side.read_text()) if side.is_file() else {"units": {}, "meta": {}}
        t = df.pop("time").to_numpy()
        units = {c: info["units"].get(c, "-") for c in df.columns}
        return cls(t, {c: df[c].to_numpy() for c in df.columns}, units, info["meta"])

    def plot(self, columns: Sequence[str] | None = None, *, ax=None, title: str | None = None):
        """Plot columns against time, one axis per column with its unit (matplotlib figure)."""
        from ..plots.timeseries import plot_result

        return plot_result(self, columns, ax=ax, title=title)
