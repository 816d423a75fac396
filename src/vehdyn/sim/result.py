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
    ``frame`` is the DataFrame (index ``time``); ``result["yaw_rate"]`` gives a column as a
    pandas Series indexed by time, its unit in ``.attrs["unit"]`` and :meth:`unit`;
    :meth:`array` gives the bare numpy array. Units and metadata travel with ``to_csv`` (a
    JSON side file), ``to_parquet`` (schema metadata) and ``to_mat`` (MATLAB variables).

    Examples
    --------
    >>> import vehdyn as vd
    >>> bike = vd.handling.Bicycle(mass=1400, yaw_inertia=1750, a=1.42, b=1.03,
    ...                            cf=75000, cr=100000)
    >>> res = bike.simulate(speed=25.0, steer=vd.maneuvers.step(amplitude=0.0314), t_end=3.0)
    >>> r = res["yaw_rate"]            # pandas Series, index: time [s]
    >>> res.unit("yaw_rate"), r.attrs["unit"]
    ('rad/s', 'rad/s')
    >>> round(res.final("yaw_rate"), 3)
    0.344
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
        self._finish(units, meta)

    @classmethod
    def from_array(cls, time, values: np.ndarray, columns: Sequence[str],
                   units: Mapping[str, str] | None = None,
                   meta: Mapping[str, Any] | None = None) -> SimResult:
        """A result over the 2-D float64 array ``values`` (one row per time, one column per
        name in ``columns``), used as the frame's one block without a copy: a long run's
        output becomes a result without copying its rows column by column (0.4 s for the
        180 001 rows of a WLTC run). ``values`` must not be written afterwards."""
        t = np.asarray(time, dtype=float)
        if t.ndim != 1:
            raise ParameterError("time", t.shape, "must be a 1-D array")
        if t.size > 1 and np.any(np.diff(t) <= 0):
            raise ParameterError("time", "non-increasing", "must be strictly increasing")
        names = list(columns)
        if (not isinstance(values, np.ndarray) or values.dtype != np.float64
                or values.shape != (t.size, len(names))):
            raise ParameterError("values", getattr(values, "shape", type(values).__name__),
                                 f"must be a float64 array of shape {(t.size, len(names))}")
        self = cls.__new__(cls)
        self.frame = pd.DataFrame(values, columns=names, index=pd.Index(t, name="time"),
                                  copy=False)
        self._finish(units, meta)
        return self

    def _finish(self, units, meta) -> None:
        self.units: dict[str, str] = {"time": "s"}
        self.units.update(dict(units or {}))
        missing = [c for c in self.frame.columns if c not in self.units]
        if missing:
            raise ParameterError("units", missing, "every column needs a unit ('-' if none)")
        self.meta: dict[str, Any] = dict(meta or {})
        self.meta.setdefault("vehdyn_version", __version__)

    # -- access ---------------------------------------------------------------------------
    @property
    def time(self) -> np.ndarray:
        """Time [s] as a numpy array."""
        return self.frame.index.to_numpy()

    @property
    def columns(self) -> list[str]:
        """Names of the quantities (without ``time``)."""
        return list(self.frame.columns)

    def _check_column(self, name: Any) -> str:
        if not isinstance(name, str):
            raise KeyError(f"a column name (str) is expected, not {type(name).__name__}; "
                           f"columns: {self.columns}")
        if name != "time" and name not in self.frame.columns:
            raise KeyError(f"{name!r} is not a column; columns: {self.columns}")
        return name

    def __getitem__(self, name: str) -> pd.Series:
        """One column as a pandas Series indexed by time [s].

        The Series carries its unit in ``series.attrs["unit"]`` (also :meth:`unit`). It is a
        copy-on-write view: changing it leaves the result untouched. For positional access or
        numpy work use ``result[name].to_numpy()`` (or :meth:`array`); ``result[name].iloc[-1]``
        is the last sample, :meth:`final` the same by name.
        """
        self._check_column(name)
        if name == "time":
            s = pd.Series(self.time, index=self.frame.index, name="time")
        else:
            s = self.frame[name].copy(deep=False)
        s.attrs = {"unit": self.units.get(name, "-")}
        return s

    def array(self, name: str) -> np.ndarray:
        """One column as a float numpy array (no index)."""
        self._check_column(name)
        return self.time if name == "time" else self.frame[name].to_numpy()

    def __contains__(self, name: object) -> bool:
        return name == "time" or name in self.frame.columns

    def __len__(self) -> int:
        return len(self.frame)

    def __repr__(self) -> str:
        t = self.time
        span = f"{t[0]:g}..{t[-1]:g} s" if t.size else "empty"
        return f"SimResult({len(self)} samples, {span}, columns={self.columns})"

    def unit(self, name: str) -> str:
        """SI unit of a column (``"s"`` for ``time``)."""
        self._check_column(name)
        return self.units[name]

    def at(self, t: float, name: str | None = None):
        """Columns linearly interpolated at time ``t`` [s].

        Returns a dict of every column, or a float when ``name`` names one column.
        :class:`vehdyn.ParameterError` when ``t`` is outside the run.
        """
        from ..errors import check_finite

        t = check_finite("t", t)
        tt = self.time
        if tt.size == 0 or not tt[0] <= t <= tt[-1]:
            span = f"[{tt[0]:g}, {tt[-1]:g}] s" if tt.size else "an empty result"
            raise ParameterError("t", t, f"must lie within the run, {span}")
        if name is not None:
            return float(np.interp(t, tt, self.array(name)))
        return {c: float(np.interp(t, tt, self.frame[c].to_numpy())) for c in self.columns}

    def final(self, name: str | None = None):
        """Value(s) at the last sample: a dict of every column, or a float for ``name``."""
        if len(self) == 0:
            raise ParameterError("result", "empty", "has no samples")
        if name is not None:
            return float(self.array(name)[-1])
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

    def to_mat(self, path: str | Path) -> Path:
        """Write a MATLAB ``.mat`` file (scipy.io.savemat, format 5).

        Variables: ``time`` [s] and one column vector per quantity under its own name (names
        longer than MATLAB's 63 characters or not valid identifiers are made valid and listed
        in ``columns``), ``units`` (a struct: variable name -> unit), ``columns`` (the
        original names, in order) and ``meta_json`` (the run's metadata as JSON text). In
        MATLAB: ``s = load('result.mat'); plot(s.time, s.yaw_rate)``.
        """
        import re

        from scipy.io import savemat

        path = Path(path)
        if path.suffix.lower() != ".mat":
            raise ParameterError("path", str(path), "must end in .mat")
        path.parent.mkdir(parents=True, exist_ok=True)
        reserved = {"time", "units", "columns", "variables", "meta_json"}
        names: dict[str, str] = {}
        for c in self.columns:
            v = re.sub(r"\W", "_", c)
            if not v or not v[0].isalpha():
                v = "x_" + v
            v = v[:63]
            base, k = v, 1
            while v in reserved or v in names.values():
                v = f"{base[:58]}_{k}"
                k += 1
            names[c] = v
        data: dict[str, Any] = {"time": self.time.reshape(-1, 1)}
        for c, v in names.items():
            data[v] = self.frame[c].to_numpy().reshape(-1, 1)
        data["units"] = {"time": "s", **{v: self.units.get(c, "-") for c, v in names.items()}}
        data["columns"] = np.array(self.columns, dtype=object)
        data["variables"] = np.array(list(names.values()), dtype=object)
        data["meta_json"] = self._json_meta()
        savemat(path, data, do_compression=True, oned_as="column")
        return path

    @classmethod
    def read_mat(cls, path: str | Path) -> SimResult:
        """Read a file written by :meth:`to_mat`."""
        from scipy.io import loadmat

        m = loadmat(path, squeeze_me=True, chars_as_strings=True)
        info = json.loads(str(m["meta_json"]))
        cols = [str(c) for c in np.atleast_1d(m["columns"])]
        if "variables" not in m or "meta_json" not in m:
            raise ParameterError("path", str(path), "must be a .mat file written by to_mat")
        keys = [str(k) for k in np.atleast_1d(m["variables"])]
        data = {c: np.atleast_1d(m[k]).astype(float) for c, k in zip(cols, keys)}
        return cls(np.atleast_1d(m["time"]).astype(float), data,
                   {c: info["units"].get(c, "-") for c in cols}, info["meta"])

    def plot(self, columns: str | Sequence[str] | None = None, *, ax=None,
             title: str | None = None):
        """Plot columns against time, one axis per column labelled in words with its unit.

        ``columns`` is one name (``"yaw_rate"``), a list of names, or None for the first six.
        Angles (rad) and angular rates (rad/s) are drawn in degrees. Returns the matplotlib
        figure.
        """
        from ..plots.timeseries import plot_result

        return plot_result(self, columns, ax=ax, title=title)
