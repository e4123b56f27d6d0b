"""Atomic file writes: the one place where the project puts a file on disk.

Every file is written to a temporary file in the same folder (a name starting with ``.``, which
pandas' folder readers skip), flushed and ``fsync``-ed, renamed over the destination with
``os.replace`` and the folder ``fsync``-ed, so a reader sees the old file or the new one, never
half of one, after any stop (``kill -9``, a full disk, a power cut). On failure the temporary file
is removed.

Errors: a full disk (``ENOSPC``, or a quota, ``EDQUOT``) raises :class:`~sfem_sumo.errors.DiskFull`;
any other ``OSError`` raises :class:`~sfem_sumo.errors.WriteError` (``cannot write PATH: reason``).
Both are :class:`~sfem_sumo.errors.UserError`: one line, exit 2.

JSON is strict: NaN and infinities become ``null`` (:func:`finite`).
"""

from __future__ import annotations

import errno
import json
import math
import os
import shutil
import tempfile
from collections.abc import Callable
from pathlib import Path
from typing import BinaryIO

import numpy as np

from sfem_sumo.errors import DiskFull, WriteError

__all__ = ["atomic_write", "finite", "fsync_folder", "is_disk_full", "write_bytes", "write_json", "write_parquet",
           "write_text"]

_FULL = (errno.ENOSPC, errno.EDQUOT)


def is_disk_full(exc: BaseException) -> bool:
    """Whether ``exc`` (an ``OSError``, or pyarrow's error wrapping one) says the disk is full."""
    if isinstance(exc, DiskFull):
        return True
    if isinstance(exc, OSError) and exc.errno in _FULL:
        return True
    text = str(exc)  # pyarrow raises OSError without errno: "... error: No space left on device"
    return "No space left on device" in text or "Disk quota exceeded" in text


def free_bytes(folder: Path) -> int | None:
    """Free bytes on the file system of ``folder`` (its nearest existing parent), or ``None``."""
    folder = Path(folder)
    while not folder.exists() and folder != folder.parent:
        folder = folder.parent
    try:
        return shutil.disk_usage(folder).free
    except OSError:
        return None


def write_error(path: Path, exc: BaseException) -> WriteError:
    """The user-facing error for ``exc`` raised while writing ``path``."""
    path = Path(path)
    if is_disk_full(exc):
        return DiskFull(path.parent, free=free_bytes(path.parent), writing=path.name)
    reason = getattr(exc, "strerror", None) or " ".join(str(exc).split())
    return WriteError(f"cannot write {path}: {reason}")


def fsync_folder(folder: Path) -> None:
    """Make the names in ``folder`` (a rename, a new file) durable; a no-op where folders cannot be opened."""
    try:
        fd = os.open(folder, os.O_RDONLY)
    except OSError:
        return
    try:
        os.fsync(fd)
    except OSError:  # some file systems do not sync folders
        pass
    finally:
        os.close(fd)


def atomic_write(path: Path, write: Callable[[BinaryIO], None]) -> None:
    """Write ``path`` by calling ``write(fh)`` on a temporary binary file beside it, then rename.

    Raises :class:`DiskFull` or :class:`WriteError` (see the module docstring); the temporary file
    never stays behind. The folder of ``path`` must exist."""
    path = Path(path)
    tmp = None
    try:
        fd, name = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
        tmp = Path(name)
        with os.fdopen(fd, "wb") as fh:
            write(fh)
            fh.flush()
            os.fsync(fh.fileno())
        os.chmod(tmp, 0o644)  # mkstemp makes 0600; a written file is as readable as any other
        os.replace(tmp, path)
        tmp = None
        fsync_folder(path.parent)
    except Exception as exc:  # pyarrow's IO errors are OSError; numpy may wrap one
        if isinstance(exc, OSError) or is_disk_full(exc):
            raise write_error(path, exc) from None
        raise
    finally:
        if tmp is not None:
            tmp.unlink(missing_ok=True)


def write_bytes(path: Path, data: bytes) -> None:
    """``data`` to ``path``, atomically."""
    atomic_write(path, lambda fh: fh.write(data))


def write_text(path: Path, text: str) -> None:
    """``text`` (UTF-8) to ``path``, atomically."""
    write_bytes(path, text.encode("utf-8"))


def finite(obj):
    """NaN and infinities -> ``None``, recursively; numpy scalars -> Python numbers; paths -> str."""
    if isinstance(obj, (float, np.floating)):
        return float(obj) if math.isfinite(obj) else None
    if isinstance(obj, np.integer):
        return int(obj)
    if isinstance(obj, np.bool_):
        return bool(obj)
    if isinstance(obj, Path):
        return str(obj)
    if isinstance(obj, dict):
        return {k: finite(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [finite(v) for v in obj]
    if isinstance(obj, np.ndarray):
        return finite(obj.tolist())
    return obj


def json_text(obj, indent: int | None = 1) -> str:
    """Strict JSON of ``obj`` (see :func:`finite`)."""
    return json.dumps(finite(obj), indent=indent, allow_nan=False)


def write_json(path: Path, obj, indent: int | None = 1) -> None:
    """Strict JSON (NaN and inf become ``null``), atomically, with a final newline."""
    write_text(path, json_text(obj, indent) + "\n")


def write_parquet(path: Path, table, **options) -> None:
    """A pyarrow ``table`` as one parquet file at ``path``, atomically (``options`` go to
    ``pyarrow.parquet.write_table``)."""
    import pyarrow.parquet as pq

    atomic_write(path, lambda fh: pq.write_table(table, fh, **options))
