"""Vehicle files: TOML with values that may carry units, presets shipped as package data."""

from __future__ import annotations

import dataclasses
import tomllib
import typing
from importlib import resources
from pathlib import Path
from typing import Any

from ..errors import ParameterError
from ..units import to_si
from .parts import Aero, Axle, Driveline, Steering
from .powertrain import Brakes, EfficiencyMap, Engine, Gearbox, Motor, Powertrain
from .tire import TireSpec
from .vehicle import Vehicle

__all__ = ["load_vehicle", "list_presets", "vehicle_from_dict", "preset_path", "build_params",
           "clear_vehicle_cache"]

#: Parsed vehicle files by resolved path: ``(mtime_ns, size, Vehicle)``. A file is parsed (TOML
#: and units) once per process and the same frozen Vehicle is returned until the file changes.
_CACHE: dict[str, tuple[tuple[int, int, int], Vehicle]] = {}
_CACHE_MAX = 128

_NESTED = {
    (Vehicle, "front"): Axle,
    (Vehicle, "rear"): Axle,
    (Vehicle, "steering"): Steering,
    (Vehicle, "aero"): Aero,
    (Vehicle, "driveline"): Driveline,
    (Axle, "tire"): TireSpec,
    (Vehicle, "powertrain"): Powertrain,
    (Powertrain, "engine"): Engine,
    (Powertrain, "motor"): Motor,
    (Powertrain, "gearbox"): Gearbox,
    (Powertrain, "brakes"): Brakes,
    (Engine, "efficiency_map"): EfficiencyMap,
    (Motor, "efficiency_map"): EfficiencyMap,
}


def list_presets() -> list[str]:
    """Names of the vehicle presets that ship with vehdyn (``vehdyn.load_vehicle(name)``)."""
    folder = resources.files("vehdyn.params") / "presets"
    return sorted(p.name[:-5] for p in folder.iterdir() if p.name.endswith(".toml"))


def preset_path(name: str) -> Path:
    """Path of a shipped preset file; ParameterError for an unknown name."""
    folder = resources.files("vehdyn.params") / "presets"
    p = folder / f"{name}.toml"
    if not p.is_file():
        raise ParameterError(
            "vehicle", name, f"is not a preset or an existing .toml file; presets: {list_presets()}"
        )
    return Path(str(p))


def build_params(cls: type, data: dict, where: str, source: str | None) -> Any:
    """Build dataclass ``cls`` from a TOML table, converting units; errors name file and key.

    ``where`` is the dotted path of the table (for messages), ``source`` the file.
    """
    if not isinstance(data, dict):
        raise ParameterError(where or "table", data, "must be a TOML table", source=source)
    fields = {f.name: f for f in dataclasses.fields(cls)}
    hints = typing.get_type_hints(cls)
    kwargs: dict[str, Any] = {}
    for key, raw in data.items():
        path = f"{where}.{key}" if where else key
        if key not in fields:
            raise ParameterError(
                path, raw, f"is not a known key; allowed: {', '.join(sorted(fields))}",
                source=source,
            )
        f = fields[key]
        sub = _NESTED.get((cls, key))
        if sub is not None:
            kwargs[key] = build_params(sub, raw, path, source)
        elif "unit" in f.metadata:
            kwargs[key] = to_si(raw, f.metadata["unit"] or None, field=path) if not (
                isinstance(raw, str) and f.metadata["unit"] == ""
            ) else to_si(raw, None, field=path)
        else:
            hint = hints.get(key)
            if hint is int and not isinstance(raw, int):
                raise ParameterError(path, raw, "must be an integer", source=source)
            kwargs[key] = raw
    missing = [
        n
        for n, f in fields.items()
        if f.default is dataclasses.MISSING
        and f.default_factory is dataclasses.MISSING  # type: ignore[misc]
        and n not in kwargs
    ]
    if missing:
        m = missing[0]
        raise ParameterError(
            f"{where}.{m}" if where else m, None, "is missing (a required key)", source=source
        )
    try:
        return cls(**kwargs)
    except ParameterError as exc:
        if exc.source is None:
            name = exc.field.split(".", 1)[-1]
            full = f"{where}.{name}" if where else name
            raise ParameterError(full, exc.value, exc.allowed, source=source) from None
        raise


def vehicle_from_dict(data: dict, source: str | None = None) -> Vehicle:
    """Build a Vehicle from a dict as read from TOML (values may carry units)."""
    try:
        return build_params(Vehicle, data, "", source)
    except ParameterError as exc:
        if exc.source is None and source is not None:
            raise ParameterError(exc.field, exc.value, exc.allowed, source=source) from None
        raise


def clear_vehicle_cache() -> None:
    """Forget every parsed vehicle file (the next :func:`load_vehicle` parses again)."""
    _CACHE.clear()


def load_vehicle(name_or_path: str | Path) -> Vehicle:
    """Load a vehicle from a preset name (``vehdyn.list_presets()``) or a TOML file path.

    Relative ``tir_file`` entries of tire tables are resolved against the file's folder.
    Errors (unknown preset, missing key, unknown key, wrong unit, impossible value) raise
    :class:`vehdyn.ParameterError` naming the file and the key.

    A file is read and unit-parsed once per process: later calls return the same (frozen)
    :class:`Vehicle` object while the file's modification time, size
    and inode are unchanged (:func:`clear_vehicle_cache` forgets them all).
    """
    p = Path(name_or_path)
    if not (p.suffix == ".toml" and p.is_file()):
        if p.suffix == ".toml":
            raise ParameterError("vehicle", str(name_or_path), "no such file")
        p = preset_path(str(name_or_path))  # raises with the list of presets
    key = str(p.resolve())
    st = p.stat()
    stamp = (st.st_mtime_ns, st.st_size, st.st_ino)
    hit = _CACHE.get(key)
    if hit is not None and hit[0] == stamp:
        return hit[1]
    car = _parse_vehicle_file(p)
    if len(_CACHE) >= _CACHE_MAX:
        _CACHE.pop(next(iter(_CACHE)))
    _CACHE[key] = (stamp, car)
    return car


def _parse_vehicle_file(p: Path) -> Vehicle:
    try:
        with open(p, "rb") as fh:
            data = tomllib.load(fh)
    except (tomllib.TOMLDecodeError, UnicodeDecodeError) as exc:  # TOML is UTF-8
        raise ParameterError("toml", str(p), f"is not valid TOML ({exc})", source=str(p)) from None
    for axle in ("front", "rear"):
        tire = data.get(axle, {}).get("tire", {}) if isinstance(data.get(axle), dict) else {}
        tf = tire.get("tir_file") if isinstance(tire, dict) else None
        if isinstance(tf, str) and not Path(tf).is_absolute():
            cand = p.parent / tf
            if cand.is_file():
                tire["tir_file"] = str(cand)
            else:
                from importlib import resources as _r

                pkg = Path(str(_r.files("vehdyn") / "data" / Path(tf).name))
                if pkg.is_file():
                    tire["tir_file"] = str(pkg)
    return vehicle_from_dict(data, source=str(p))
