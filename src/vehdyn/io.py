"""Output files written so that nothing half-written ever looks complete.

Every file vehdyn writes for a user (results, tables, figures, pages, JSON side files) goes
through :func:`atomic_path` or one of the helpers built on it: the content is written to a
temporary file in the same folder (``.<name>.<pid>.<random>.part``), flushed and fsynced,
then renamed over the target with :func:`os.replace`, which is atomic on POSIX and Windows
within one file system, and the folder is fsynced so that the rename survives a power loss.
A run killed or interrupted at any instant leaves either the old file, the new file, or no
file, plus at worst a ``.part`` file whose name says it is not a result; a reader never sees a
truncated CSV or Parquet under the final name. Two processes writing the same file leave one
of the two complete versions (the last rename wins).

:func:`folder_lock` serialises writers of one folder (an advisory ``fcntl`` lock on
``<folder>/.vehdyn.lock``; a no-op where ``fcntl`` does not exist) so that a set of files
written together (a study report) comes from one run.

:func:`inside` checks that a path built from input data (a case name from a study file)
stays inside the output folder.
"""

from __future__ import annotations

import contextlib
import json
import os
import secrets
from collections.abc import Iterator
from pathlib import Path
from typing import Any

from .errors import ParameterError

__all__ = ["atomic_path", "atomic_open", "write_text", "write_bytes", "write_json",
           "save_figure", "folder_lock", "inside", "safe_name", "PART_SUFFIX"]

#: Suffix of the temporary files (a leftover one is never a complete result).
PART_SUFFIX = ".part"


def _fsync_dir(folder: Path) -> None:
    try:
        fd = os.open(folder, os.O_RDONLY)
    except OSError:  # Windows cannot open a folder; the rename is durable there anyway
        return
    try:
        os.fsync(fd)
    except OSError:
        pass
    finally:
        os.close(fd)


def _fsync_file(path: Path) -> None:
    fd = os.open(path, os.O_RDONLY)
    try:
        os.fsync(fd)
    finally:
        os.close(fd)


@contextlib.contextmanager
def atomic_path(path: str | os.PathLike) -> Iterator[Path]:
    """Yield a temporary path beside ``path``; on success it replaces ``path`` atomically.

    The caller writes the whole content to the yielded path (any writer that takes a path:
    pandas, pyarrow, matplotlib with an explicit ``format``). On leaving the block without an
    exception the temporary file is fsynced and renamed to ``path``; on any exception
    (including :class:`KeyboardInterrupt`) it is removed and ``path`` is left as it was.
    The folder is created if needed.
    """
    target = Path(path)
    target.parent.mkdir(parents=True, exist_ok=True)
    tmp = target.with_name(f".{target.name}.{os.getpid()}.{secrets.token_hex(4)}{PART_SUFFIX}")
    try:
        yield tmp
        if not tmp.exists():
            raise FileNotFoundError(f"the writer produced no file for {target}")
        _fsync_file(tmp)
        os.replace(tmp, target)
    except BaseException:
        with contextlib.suppress(OSError):
            tmp.unlink()
        raise
    _fsync_dir(target.parent)


@contextlib.contextmanager
def atomic_open(path: str | os.PathLike, mode: str = "w", **kwargs: Any):
    """:func:`open` for writing (``"w"``, ``"wb"``), made atomic with :func:`atomic_path`."""
    if mode not in ("w", "wb", "wt", "x", "xb"):
        raise ParameterError("mode", mode, "must be a write mode: w, wb, wt")
    with atomic_path(path) as tmp, open(tmp, mode.replace("x", "w"), **kwargs) as fh:
        yield fh
        fh.flush()


def write_text(path: str | os.PathLike, text: str, encoding: str = "utf-8") -> Path:
    """Write ``text`` to ``path`` atomically; returns the path."""
    with atomic_open(path, "w", encoding=encoding) as fh:
        fh.write(text)
    return Path(path)


def write_bytes(path: str | os.PathLike, data: bytes) -> Path:
    """Write ``data`` to ``path`` atomically; returns the path."""
    with atomic_open(path, "wb") as fh:
        fh.write(data)
    return Path(path)


def write_json(path: str | os.PathLike, obj: Any, **kwargs: Any) -> Path:
    """Write ``obj`` as JSON (``json.dumps(obj, **kwargs)``) atomically; returns the path."""
    return write_text(path, json.dumps(obj, **kwargs))


def save_figure(fig, path: str | os.PathLike, **kwargs: Any) -> Path:
    """``fig.savefig(path, **kwargs)`` made atomic (the format from the suffix of ``path``)."""
    target = Path(path)
    fmt = kwargs.pop("format", None) or (target.suffix[1:] or "png")
    with atomic_path(target) as tmp:
        fig.savefig(tmp, format=fmt, **kwargs)
    return target


@contextlib.contextmanager
def folder_lock(folder: str | os.PathLike) -> Iterator[None]:
    """Hold an exclusive advisory lock on ``folder`` (``<folder>/.vehdyn.lock``).

    Writers of one output folder that take it write their set of files one run after the
    other instead of interleaved. Blocks until the lock is free.
    """
    try:
        import fcntl
    except ImportError:  # pragma: no cover - not POSIX
        yield
        return
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    with open(folder / ".vehdyn.lock", "a+") as fh:
        fcntl.flock(fh.fileno(), fcntl.LOCK_EX)
        try:
            yield
        finally:
            fcntl.flock(fh.fileno(), fcntl.LOCK_UN)


_SAFE = set("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789-_.+")


def safe_name(text: str, field: str = "name") -> str:
    """``text`` as a single file-name component: characters outside ``[A-Za-z0-9-_.+]``
    become ``_`` and leading dots are dropped, so that no name from an input file can climb out
    of the output folder (``../../x`` gives ``_.._x``)."""
    if not isinstance(text, str):
        raise ParameterError(field, text, "must be a string")
    out = "".join(c if c in _SAFE else "_" for c in text).lstrip(".")
    if not out:
        raise ParameterError(field, text, "must contain a letter or digit")
    return out


def inside(folder: str | os.PathLike, path: str | os.PathLike, field: str = "path") -> Path:
    """``path`` resolved, or :class:`vehdyn.ParameterError` naming ``field`` when it leaves
    ``folder`` (through ``..``, an absolute path or a symbolic link)."""
    root = Path(folder).resolve()
    p = Path(path)
    full = (p if p.is_absolute() else root / p).resolve()
    if full != root and root not in full.parents:
        raise ParameterError(field, str(path), f"must stay inside the output folder {root}")
    return full
