"""The run folder of ``sfem-sumo run``: the one owner of its files, their consistency and the signals.

Crash consistency (see ``docs/run.md`` and ``docs/reliability.md``):

- every file is written under a temporary name and renamed into place (:mod:`sfem_sumo.io`);
- during the run ``predictions.parquet`` and ``tracks.parquet`` are *folders of parts*
  (``part-00001.parquet``, ...): every ``commit_ticks`` ticks the rows gathered since the last
  commit are written as one part, closed and renamed, so ``pandas.read_parquet`` reads the folder
  after any stop, ``kill -9`` included (names starting with ``.`` or ``_`` are ignored by it);
- each commit ``k`` also writes ``predictions.parquet/_state-k.json`` (the whole ``metrics.json``
  as of that tick, ``status: running``) and ``_pending-k.parquet`` (predictions whose future is
  not complete yet, as unscored rows), then refreshes ``metrics.json``. The counts of a commit
  equal the rows of parts ``1..k`` exactly, because commits happen between ticks;
- finishing never destroys (:func:`finish_tables`): the merged file of each table is written
  new beside the parts and verified (its rows are those of the parts read), then the parts
  folders are *parked* in ``.merged-parts/`` and the merged files renamed into place, then
  ``metrics.json`` is written, and only then are the parked parts removed. A stop at any point
  (a signal, a full disk, ``kill -9``) leaves either the parts or the merged files complete, and
  :func:`recover` (``sfem-sumo report RUN_DIR``) puts parked parts back and starts over;
- after ``kill -9`` :func:`recover` finds the last commit, turns its pending predictions into
  unscored rows, merges the parts and rewrites ``metrics.json``; a damaged or missing part is
  named, moved to ``RUN_DIR/damaged/`` and the rest recovered;
- a full disk is a stop of its own (:class:`~sfem_sumo.errors.DiskFull`): ``metrics.json`` says
  so and what to run, the command ends with one line (exit 2), nothing claims ``completed``;
- :class:`FolderLock`: ``run``, ``report`` and ``generate`` hold an exclusive OS lock on their
  folder (``fcntl.flock`` on ``RUN_DIR/.lock``, released by the kernel when the process ends);
  a second user is refused with one line naming the holder;
- :class:`StopSignals`: SIGINT, SIGTERM, SIGHUP and SIGQUIT ask the loop to stop at the next
  tick boundary (a second signal stops at once); the run then ends like Ctrl-C, with exit code
  ``128 + signum`` (130, 143, 129, 131).
"""

from __future__ import annotations

import json
import logging
import os
import re
import shutil
import signal
import threading
from pathlib import Path

import numpy as np

from sfem_sumo import io as _io
from sfem_sumo.classes import CLASS_NAMES
from sfem_sumo.errors import DiskFull, Terminated, UserError, size_text
from sfem_sumo.run_schema import (
    PRED_SCHEMA,
    TRACK_SCHEMA,
    SavePolicy,
    arrow_schema,
    encode_steps,
    parquet_options,
)
from sfem_sumo.run_tables import PredictionRows

logger = logging.getLogger("sfem_sumo.run")

# the tables' columns, types and encoding are defined once, in sfem_sumo.run_schema
#: files of a run folder (removed by :func:`prepare_out` with ``--force``)
RUN_FILES = ("predictions.parquet", "tracks.parquet", "metrics.json", "config.json", "run.log", "report.html",
             "conflict_rows.parquet")
STATUS_RUNNING = "running"
STATUS_RECOVERED = "killed (recovered by sfem-sumo report)"
STATUS_DISK_FULL_RECOVERED = "disk full (recovered by sfem-sumo report)"
#: what metrics.json says while the final merge runs (the commit's state file holds the real status)
STATUS_FINISHING = ("finishing: merging the parts (if no run is going and this stays, `sfem-sumo report` on this "
                    "folder completes it)")
LOCK_NAME = ".lock"  # FolderLock's file
PARKED = ".merged-parts"  # parts folders whose merged files are in place, until metrics.json is written
DISCARDED = ".merged-done"  # PARKED, renamed in one step when no longer needed, then removed
SET_ASIDE = "damaged"  # damaged parts, moved here by recover()
RESERVE_NAME = ".reserve"  # space kept for metrics.json when the disk fills up
RESERVE_BYTES = 256 * 1024
_MARGIN = 1 << 20  # free space asked for beyond the merged tables (metrics.json, report.html)
_FIELDS = {"predictions.parquet": PRED_SCHEMA, "tracks.parquet": TRACK_SCHEMA}  # the tables of a run folder

_CLASS_NAME_ARRAY = np.array(CLASS_NAMES, dtype=object)
_PART = re.compile(r"^part-(\d{5,})\.parquet$")


# ============================================================================ atomic writes
# (thin names for sfem_sumo.io, which the rest of the project imports from here)


def write_text(path: Path, text: str) -> None:
    """Write ``text`` to ``path`` atomically (:func:`sfem_sumo.io.write_text`)."""
    _io.write_text(path, text)


def write_json(path: Path, obj) -> None:
    """Strict JSON (NaN and inf become ``null``), written atomically (:func:`sfem_sumo.io.write_json`)."""
    _io.write_json(path, obj)


def write_columns(path: Path, columns: dict[str, np.ndarray]) -> None:
    """A table of equal-length numeric columns as one parquet file, written atomically."""
    import pyarrow as pa

    table = pa.table({name: pa.array(np.asarray(col)) for name, col in columns.items()})
    _write_parquet(Path(path), table)


def check_writable(folder: Path, option: str = "--out") -> None:
    """Create ``folder`` and prove a file can be written there; :class:`UserError` if not."""
    folder = Path(folder)
    if folder.exists() and not folder.is_dir():
        raise UserError(f"{option} {folder}: exists and is not a folder")
    try:
        folder.mkdir(parents=True, exist_ok=True)
        probe = folder / f".write-test-{os.getpid()}"
        probe.write_bytes(b"")
        probe.unlink()
    except OSError as exc:
        raise UserError(f"{option} {folder}: cannot write there ({exc.strerror or exc})") from None


# ============================================================================ the folder lock


class FolderLock:
    """An exclusive lock on a folder: ``fcntl.flock`` on ``FOLDER/.lock``, which records the holder
    (process id and command). The kernel releases it when the process ends, ``kill -9`` included,
    so a stale lock cannot stay behind. Use :meth:`acquire` (raises :class:`UserError` naming the
    holder when another process has it) and :meth:`release`, or ``with``.

    Attributes:
        path: the lock file.
        previous: what the lock file said before this process took it (``None``: there was no
            lock file, e.g. a folder of an older version): a free lock that names a holder means
            that holder has ended.
    """

    def __init__(self, path: Path, fh, previous: str | None, held: bool = True):
        self.path, self._fh, self.previous, self.held = path, fh, previous, held

    @property
    def proves_ended(self) -> bool:
        """The lock file named a holder and the lock was free: that holder has ended."""
        return self.held and self.previous is not None

    @classmethod
    def acquire(cls, folder: Path, command: str) -> FolderLock:
        import fcntl

        folder = Path(folder)
        path = folder / LOCK_NAME
        existed = path.is_file()
        try:
            fh = open(path, "a+", encoding="utf-8")  # never truncated before the lock is ours
        except OSError as exc:
            raise UserError(f"{folder}: cannot create its lock file ({exc.strerror or exc})") from None
        try:
            fcntl.flock(fh.fileno(), fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            fh.seek(0)
            holder = " ".join(fh.read().split()) or "another process"
            fh.close()
            raise UserError(f"{folder}: in use by {holder}; wait for it to end (or stop it), then try again") from None
        except OSError:  # a file system without flock (some network mounts): the process check of recover() remains
            held = False
        else:
            held = True
        fh.seek(0)
        previous = fh.read().strip() if existed else None
        fh.seek(0)
        fh.truncate()
        fh.write(f"process {os.getpid()} (sfem-sumo {command})\n")
        fh.flush()
        return cls(path, fh, previous or None, held)

    def release(self) -> None:
        """Give the lock up (the lock file stays: removing it would race with a new holder)."""
        if self._fh is not None:
            self._fh.close()  # closing the file releases the flock
            self._fh = None

    def __enter__(self) -> FolderLock:
        return self

    def __exit__(self, *exc) -> None:
        self.release()


def lock_folder(folder: Path, command: str) -> FolderLock:
    """:meth:`FolderLock.acquire` (``folder`` must exist)."""
    return FolderLock.acquire(folder, command)


def prepare_out(out: Path, force: bool, command: str = "run") -> FolderLock:
    """Make ``out`` an empty, writable run folder (``force``: remove an earlier run's files) and
    lock it; returns the lock, which the caller holds until the run folder is finished.

    A folder in use by another process is refused (:class:`FolderLock`), ``force`` or not."""
    out = Path(out)
    if out.exists() and not out.is_dir():
        raise UserError(f"--out {out}: exists and is not a folder")
    lock = FolderLock.acquire(out, command) if (out / LOCK_NAME).is_file() else None  # in use: say by whom
    if out.is_dir() and not force and any(p.name != LOCK_NAME for p in out.iterdir()):
        if lock is not None:
            lock.release()
        raise UserError(f"--out {out}: folder exists and is not empty (use --force to overwrite)")
    check_writable(out)
    lock = lock or FolderLock.acquire(out, command)
    try:
        for name in RUN_FILES + (PARKED, DISCARDED, SET_ASIDE, RESERVE_NAME):
            path = out / name
            if path.is_dir():
                shutil.rmtree(path)
            else:
                path.unlink(missing_ok=True)
        for stale in list(out.glob(".*.parts")) + list(out.glob(".*.parquet.tmp")):
            if stale.is_dir():
                shutil.rmtree(stale, ignore_errors=True)
            else:
                stale.unlink(missing_ok=True)
    except OSError as exc:
        lock.release()
        raise UserError(f"--out {out}: cannot remove the earlier run's files ({exc.strerror or exc})") from None
    return lock


# ============================================================================ parquet parts


def _schema(fields):
    return arrow_schema(fields)


class Coded:
    """A string column as codes into labels (row ``i`` is ``labels[codes[i]]``): the rows of a tick
    repeat each agent's id ``T`` times, so the strings are converted once per agent, not per row.

    Attributes:
        labels: (U,) object array of str.
        codes: (n,) integer array into ``labels``.
    """

    __slots__ = ("labels", "codes")

    def __init__(self, labels: np.ndarray, codes: np.ndarray):
        self.labels = labels
        self.codes = codes

    def __len__(self) -> int:
        return len(self.codes)


def _string_column(parts: list):
    """One dictionary-encoded arrow column from blocks' :class:`Coded` (or plain string) arrays.

    Written with ``store_schema=False`` it reads back as a plain string column."""
    import pyarrow as pa

    coded = [c if isinstance(c, Coded) else Coded(np.asarray(c, dtype=object), np.arange(len(c))) for c in parts]
    if not coded:
        return pa.array([], type=pa.string())
    labels = np.concatenate([c.labels for c in coded])  # (ΣU,) object
    try:
        arrow_labels = pa.array(labels, type=pa.string())
    except (pa.ArrowInvalid, pa.ArrowTypeError):  # labels that are not str (e.g. numbers)
        arrow_labels = pa.array(labels.astype(str), type=pa.string())
    enc = arrow_labels.dictionary_encode()  # hashing in arrow: no sort of the strings
    inverse = enc.indices.to_numpy(zero_copy_only=False)  # (ΣU,) label -> its dictionary entry
    offsets = np.cumsum([0] + [len(c.labels) for c in coded[:-1]])
    codes = np.concatenate([inverse[o + c.codes] for o, c in zip(offsets, coded)]).astype(np.int32)
    return pa.DictionaryArray.from_arrays(pa.array(codes), enc.dictionary)


def _table(schema, blocks: list[dict[str, np.ndarray]]):
    import pyarrow as pa

    cols = {}
    for f in schema:
        if f.type == pa.string():
            cols[f.name] = _string_column([b[f.name] for b in blocks])
        elif pa.types.is_list(f.type):  # the samples of --save full: arrow arrays already
            cols[f.name] = pa.concat_arrays([b[f.name] for b in blocks]) if blocks else pa.array([], type=f.type)
        else:
            col = np.concatenate([b[f.name] for b in blocks]) if blocks else np.zeros(0)
            cols[f.name] = pa.array(col.astype(f.type.to_pandas_dtype(), copy=False), type=f.type)
    return pa.table(cols)


def _write_parquet(path: Path, table) -> None:
    # the run tables' encoding (run_schema.parquet_options): no arrow schema stored, so
    # dictionary-encoded string columns read back as plain strings
    _io.write_parquet(path, table, **parquet_options(table.schema))


class PartSink:
    """A table written as a folder of parquet parts, one per commit (see the module docstring)."""

    def __init__(self, folder: Path, fields):
        self.folder = Path(folder)
        self.schema = _schema(fields)
        self._blocks: list[dict[str, np.ndarray]] = []
        self.rows_buffered = 0
        self.rows_committed = 0

    def add(self, block: dict[str, np.ndarray]) -> None:
        n = len(next(iter(block.values())))
        if n:
            self._blocks.append(block)
            self.rows_buffered += n

    def take(self, index: int):
        """The buffered rows as part ``index``: ``(path, table)`` to write (also when empty: every
        commit has its part); the buffer is emptied and the rows counted as committed."""
        part = (self.folder / f"part-{index:05d}.parquet", _table(self.schema, self._blocks))
        self.rows_committed += self.rows_buffered
        self._blocks, self.rows_buffered = [], 0
        return part


# ============================================================================ finishing: merge, never destroy


def _part_files(folder: Path) -> list[Path]:
    return sorted(p for p in folder.iterdir() if _PART.match(p.name)) if folder.is_dir() else []


def _size_of(paths) -> int:
    total = 0
    for p in paths:
        try:
            total += p.stat().st_size
        except OSError:
            pass
    return total


def _within(run_dir: Path, exc: DiskFull) -> str | None:
    """The file a :class:`DiskFull` names, relative to the run folder where it lies inside it."""
    if not exc.writing:
        return None
    path = Path(exc.folder) / exc.writing
    try:
        return str(path.relative_to(run_dir))
    except ValueError:
        return exc.writing


def _reserve(out: Path) -> None:
    """Keep :data:`RESERVE_BYTES` in ``out/.reserve``, given up for ``metrics.json`` when the disk fills up."""
    path = Path(out) / RESERVE_NAME
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        if not path.is_file():
            with open(path, "wb") as fh:
                fh.write(bytes(RESERVE_BYTES))
                fh.flush()
                os.fsync(fh.fileno())
    except OSError:  # already short of space, or read-only: the in-place fallback of the status remains
        path.unlink(missing_ok=True)


def _merge_files(sources: list[Path], dest: Path, fields, flush_rows: int) -> tuple[int, list[tuple[Path, str]]]:
    """Stream the readable ``sources`` (parquet files) into a new file ``dest``, fsync and verify it.

    Returns its rows and the ``(source, reason)`` of each source that could not be read (damaged);
    a full disk raises (``OSError``), ``dest`` then half written (the caller removes it)."""
    import pyarrow as pa
    import pyarrow.parquet as pq

    damaged: list[tuple[Path, str]] = []
    rows, writer, pending, n_pending = 0, None, [], 0
    try:
        for src in sources:
            try:
                table = pq.read_table(src)  # reads every page: a truncated or corrupt part fails here
            except Exception as exc:  # noqa: BLE001 - anything pyarrow raises on a damaged file
                if _io.is_disk_full(exc):
                    raise
                damaged.append((src, " ".join(f"{type(exc).__name__}: {exc}".split())[:200]))
                continue
            if writer is None:
                writer = pq.ParquetWriter(dest, table.schema, **parquet_options(table.schema))
            elif table.schema != writer.schema:
                table = table.cast(writer.schema)
            pending.append(table)
            n_pending += table.num_rows
            if n_pending >= flush_rows:
                writer.write_table(pa.concat_tables(pending))
                rows += n_pending
                pending, n_pending = [], 0
        if writer is None:  # no source, or none readable: an empty table of the run's schema
            writer = pq.ParquetWriter(dest, _schema(fields), **parquet_options(_schema(fields)))
        if pending:
            writer.write_table(pa.concat_tables(pending))
            rows += n_pending
    finally:
        if writer is not None:
            writer.close()
    with open(dest, "rb+") as fh:
        os.fsync(fh.fileno())
    written = pq.ParquetFile(dest).metadata.num_rows  # verified: the file reads back with every row
    if written != rows:
        raise UserError(f"{dest}: the merged file holds {written} rows, {rows} were written; nothing was removed")
    return rows, damaged


def finish_tables(run_dir: Path, sources: dict[str, list[Path]], flush_rows: int = 200_000,
                  allow_damaged: bool = False) -> dict[str, tuple[int, list[tuple[Path, str]]]]:
    """Merge each table's ``sources`` into one new file and swap it in for its parts folder.

    ``sources``: table name (``predictions.parquet``, ``tracks.parquet``) -> the parquet files to
    merge, in order. Nothing is removed here: every merged file is written as ``.NAME.tmp`` and
    verified first, then each parts folder is moved into ``RUN_DIR/.merged-parts/`` and its merged
    file renamed into place. The caller writes ``metrics.json`` next and then calls
    :func:`discard_parked`; a stop before that leaves parked parts, which :func:`restore_parked`
    (the start of :func:`recover`) puts back. Returns per table its rows and its damaged sources;
    with ``allow_damaged`` False a damaged source raises :class:`UserError` naming it (nothing
    changed). A full disk raises :class:`~sfem_sumo.errors.DiskFull` (nothing changed).
    """
    run_dir = Path(run_dir)
    merged = {}
    try:
        for name, files in sources.items():
            merged[name] = _merge_files(files, run_dir / f".{name}.tmp", _FIELDS.get(name, TRACK_SCHEMA), flush_rows)
        if not allow_damaged:
            for _, damaged in merged.values():
                if damaged:
                    src, reason = damaged[0]
                    raise UserError(f"{src}: cannot be read ({reason}); `sfem-sumo report {run_dir}` sets it "
                                    "aside and completes the folder with the other parts")
    except BaseException as exc:
        for name in sources:
            (run_dir / f".{name}.tmp").unlink(missing_ok=True)  # the new files only; the parts are untouched
        if _io.is_disk_full(exc) and not isinstance(exc, DiskFull):
            raise _io.write_error(run_dir / "merged tables", exc) from None
        raise
    parked = run_dir / PARKED
    parked.mkdir(exist_ok=True)
    for name in sources:
        if (run_dir / name).exists():
            os.replace(run_dir / name, parked / name)
        os.replace(run_dir / f".{name}.tmp", run_dir / name)
    _io.fsync_folder(parked)
    _io.fsync_folder(run_dir)
    return merged


def discard_parked(run_dir: Path, set_aside=()) -> None:
    """The last finishing step: the parked parts folders are no longer needed (the merged files
    and ``metrics.json`` are in place). ``set_aside``: damaged parts (paths as they were before
    parking) moved to ``RUN_DIR/damaged/TABLE/`` first. One rename makes the step atomic."""
    run_dir = Path(run_dir)
    parked = run_dir / PARKED
    if not parked.is_dir():
        return
    for src in set_aside:
        src = Path(src)
        now = parked / src.parent.name / src.name
        if now.is_file():
            dest = run_dir / SET_ASIDE / src.parent.name
            dest.mkdir(parents=True, exist_ok=True)
            os.replace(now, dest / src.name)
    done = run_dir / DISCARDED
    if done.exists():
        shutil.rmtree(done)
    os.replace(parked, done)
    _io.fsync_folder(run_dir)
    shutil.rmtree(done, ignore_errors=True)
    (run_dir / RESERVE_NAME).unlink(missing_ok=True)


def restore_parked(run_dir: Path) -> None:
    """Undo a finishing step that stopped before its end (see :func:`finish_tables`): parked parts
    folders go back in place of their merged files (which they rebuild), half-written merged
    files are removed, a discarded folder's leftovers too. Only derived files are removed."""
    run_dir = Path(run_dir)
    done = run_dir / DISCARDED
    if done.exists():
        shutil.rmtree(done)
    parked = run_dir / PARKED
    if parked.is_dir():
        for folder in list(parked.iterdir()):
            dest = run_dir / folder.name
            if dest.is_file():
                dest.unlink()  # merged from the parts that go back now
            os.replace(folder, dest)
        parked.rmdir()
        _io.fsync_folder(run_dir)
    for name in _FIELDS:
        _undo_half_merge(run_dir / name)


def merge_parts(path: Path, flush_rows: int = 200_000) -> int:
    """Turn a folder of parts at ``path`` into one parquet file at ``path``; returns its rows.

    Never destroys (:func:`finish_tables`, then :func:`discard_parked`). A file already there is
    left as it is."""
    import pyarrow.parquet as pq

    path = Path(path)
    if not path.is_dir():
        return pq.ParquetFile(path).metadata.num_rows if path.is_file() else 0
    parts = _part_files(path)
    if not parts:
        raise UserError(f"{path}: no parts to merge")
    rows, _ = finish_tables(path.parent, {path.name: parts}, flush_rows)[path.name]
    discard_parked(path.parent)
    return rows


def _undo_half_merge(path: Path) -> None:
    """Folders of earlier versions, whose merge parked the parts as ``.NAME.parts`` and removed them
    after the rename: a merged file that reads is kept, else the parts go back."""
    import pyarrow.parquet as pq

    parked = path.with_name(f".{path.name}.parts")
    if parked.is_dir():
        keep = False
        if path.is_file():
            try:
                pq.ParquetFile(path)
                keep = True
            except Exception:  # noqa: BLE001 - a merged file that does not read is rebuilt
                path.unlink()
        if keep:
            shutil.rmtree(parked)
        else:
            os.replace(parked, path)
    path.with_name(f".{path.name}.tmp").unlink(missing_ok=True)


# ============================================================================ rows


def _ids(ids) -> np.ndarray:
    return np.asarray(ids, dtype=object)


def track_rows(snap) -> dict[str, np.ndarray]:
    """``tracks.parquet`` rows of one snapshot."""
    n = len(snap)
    return {
        "time": np.full(n, snap.time), "agent_id": Coded(_ids(snap.agent_ids), np.arange(n)),
        "track_id": np.asarray(snap.track_ids, dtype=np.int64), "class": Coded(_CLASS_NAME_ARRAY, np.asarray(snap.class_id)),
        "x": snap.xy[:, 0], "y": snap.xy[:, 1],
    }


def prediction_rows(slot, truth: np.ndarray | None = None, level: str = "mean") -> dict[str, np.ndarray]:
    """``predictions.parquet`` rows of one tick's predictions, a
    :class:`~sfem_sumo.scoring.PendingPredictions` (``truth`` (A, T, 2) default the slot's), as
    the ``--save`` ``level`` keeps them: ``mean`` the mean paths, the truth and the baseline;
    ``full`` also each row's K sampled positions (``sample_x``, ``sample_y``: lists of K, empty
    without samples); ``compact`` the mean paths only, step by step on a grid
    (:func:`~sfem_sumo.run_schema.encode_steps`; the truth and the baseline are in the tracks)."""
    A, T = slot.mean.shape[:2]
    agent = np.repeat(np.arange(A), T)  # (A·T,) row -> agent
    rows = {
        "time": np.full(A * T, slot.time), "agent_id": Coded(_ids(slot.agent_ids), agent),
        "track_id": np.asarray(slot.track_ids, dtype=np.int64)[agent],
        "class": Coded(_CLASS_NAME_ARRAY, np.asarray(slot.class_id)[agent]),
        "step": np.tile(np.arange(1, T + 1), A),
    }
    if level == "compact":
        coded = encode_steps(slot.mean)  # (A, T, 2)
        return rows | {"pred_dx": coded[..., 0].ravel(), "pred_dy": coded[..., 1].ravel()}
    truth = slot.truth if truth is None else truth
    rows |= {"pred_x": slot.mean[..., 0].ravel(), "pred_y": slot.mean[..., 1].ravel(),
             "true_x": truth[..., 0].ravel(), "true_y": truth[..., 1].ravel(),
             "cv_x": slot.cv_mean[..., 0].ravel(), "cv_y": slot.cv_mean[..., 1].ravel()}
    if level == "full":
        rows.update(_sample_lists(slot.samples, A, T))
    return rows


def _sample_lists(samples: np.ndarray | None, A: int, T: int) -> dict:
    """(K, A, T, 2) samples (or None) -> ``sample_x``, ``sample_y``: (A·T,) arrow lists of K float32."""
    import pyarrow as pa

    if samples is None or samples.shape[0] == 0:
        empty = pa.ListArray.from_arrays(np.zeros(A * T + 1, np.int32), pa.array([], pa.float32()))
        return {"sample_x": empty, "sample_y": empty}
    K = samples.shape[0]
    lists = {}
    for c, name in enumerate(("sample_x", "sample_y")):
        values = np.ascontiguousarray(np.moveaxis(samples[..., c], 0, -1), dtype=np.float32).ravel()  # (A·T·K,) row-major
        fixed = pa.FixedSizeListArray.from_arrays(pa.array(values), K)
        lists[name] = fixed.cast(pa.list_(pa.float32()))
    return lists


class RunWriter:
    """``predictions.parquet`` and ``tracks.parquet`` of a run folder, as parts (see above).

    Rows are buffered; :meth:`commit` turns them into part ``k`` of both tables and hands the
    files (parts, the run's state, its pending predictions, ``metrics.json``) to one helper
    thread, which writes them in that order while the loop goes on; at most one commit is in
    flight (the next :meth:`commit` waits for it, and re-raises its error, e.g. a full disk).
    :meth:`close` commits what is left, waits, and merges the parts into one file per table.
    ``background=False`` writes in the calling thread.
    """

    def __init__(self, out: Path, background: bool = True, save: SavePolicy | None = None):
        self.out = Path(out)
        #: what is kept of the predictions: as given, else as the folder's config.json declares
        self.save = save if save is not None else SavePolicy.from_config(_read_json(self.out / "config.json"))
        self.predictions = PartSink(self.out / "predictions.parquet", self.save.prediction_fields())
        self.tracks = PartSink(self.out / "tracks.parquet", TRACK_SCHEMA)
        self.commits = 0
        self.background = background
        #: the merged tables are in place and metrics.json written (False after any failure)
        self.finished = False
        self.disk_full: DiskFull | None = None
        self._thread: threading.Thread | None = None
        self._error: BaseException | None = None
        _reserve(self.out)

    def add_tracks(self, snap) -> None:
        self.tracks.add(track_rows(snap))

    def add_final(self, block) -> None:
        """Rows of a final block (scored rows have their truth, unscored ones NaN), when the
        save policy keeps its tick."""
        if self.save.keeps(block.slot.tick):
            self.predictions.add(prediction_rows(block.slot, level=self.save.level))

    def wait(self) -> None:
        """Wait until the commit in flight is on disk; re-raise its error."""
        if self._thread is not None:
            self._thread.join()
            self._thread = None
        if self._error is not None:
            error, self._error = self._error, None
            if isinstance(error, DiskFull):
                self.disk_full = error
            raise error

    def commit(self, state: dict | None = None, pending=(), metrics_path: Path | None = None,
               metrics_status: str | None = None) -> dict:
        """Commit the buffered rows as one part per table; returns the commit's ``commit`` block
        (index, rows committed, pending predictions) as stored in its state.

        ``state``: the run's ``metrics.json`` as of now (stored as ``_state-k.json``, and at
        ``metrics_path`` when given, after the parts);
        ``pending``: slots whose future is incomplete, stored as unscored rows in
        ``_pending-k.parquet`` so that :func:`recover` loses none of them;
        ``metrics_status``: the status ``metrics.json`` shows instead of the state's (see :meth:`close`).
        """
        self.wait()
        k = self.commits + 1
        folder = self.predictions.folder
        files = [self.tracks.take(k), self.predictions.take(k)]
        if pending:
            blocks = [prediction_rows(s, np.full_like(s.mean, np.nan, dtype=np.float64), self.save.level)
                      for s in pending if self.save.keeps(s.tick)]
            files.append((folder / f"_pending-{k:05d}.parquet", _table(self.predictions.schema, blocks)))
        commit = {"index": k, "prediction_rows": self.predictions.rows_committed,
                  "track_rows": self.tracks.rows_committed, "pending_predictions":
                  int(sum(len(s.track_ids) for s in pending)), "pid": os.getpid()}
        docs = []
        if state is not None:
            doc = _io.json_text(state | {"commit": commit}, indent=None)
            docs.append((folder / f"_state-{k:05d}.json", doc))
            if metrics_path is not None:
                shown = doc if metrics_status is None else _io.json_text(
                    state | {"status": metrics_status, "commit": commit}, indent=None)
                docs.append((Path(metrics_path), shown))
        self.commits = k
        if self.background:
            self._thread = threading.Thread(target=self._write_guarded, args=(k, files, docs),
                                            name="sfem-sumo-writer", daemon=True)
            self._thread.start()
        else:
            self._write(k, files, docs)
        return commit

    def _write_guarded(self, k: int, files, docs) -> None:
        try:
            self._write(k, files, docs)
        except BaseException as exc:  # noqa: BLE001 - handed to the loop's thread by wait()
            self._error = exc

    def _write(self, k: int, files, docs) -> None:
        """Parts first, then the state (a state is only there when its parts are complete)."""
        try:
            try:
                for folder in (self.tracks.folder, self.predictions.folder):
                    folder.mkdir(parents=True, exist_ok=True)
            except OSError as exc:
                raise _io.write_error(self.predictions.folder, exc) from None
            for path, table in files:
                _write_parquet(path, table)
            for path, text in docs:
                write_text(path, text)
        except DiskFull as exc:
            raise self._explained(exc, f"commit {k}") from None
        for old in self.predictions.folder.glob("_*-*"):  # the previous commit's side files
            m = re.search(r"-(\d+)\.", old.name)
            if m and int(m.group(1)) < k:
                old.unlink(missing_ok=True)

    def _explained(self, exc: DiskFull, when: str) -> DiskFull:
        """A full disk, said for the run folder: what is free, what `sfem-sumo report` needs, what to run."""
        needed = _size_of(_part_files(self.predictions.folder) + _part_files(self.tracks.folder)) + _MARGIN
        return exc.explained(
            f"the run stopped at {when}; free at least {size_text(needed)} there (or copy the folder to a disk "
            f"with that much free) and run `sfem-sumo report {self.out}`, which completes it with every committed row",
            folder=self.out, writing=_within(self.out, exc))

    def _write_status(self, state: dict | None, metrics_path: Path | None, status: str) -> None:
        """``metrics.json`` saying ``status`` on a full disk: the reserve is given up for it, and as a last
        resort the file is overwritten in place (its content is also in the commit's state file)."""
        (self.out / RESERVE_NAME).unlink(missing_ok=True)
        if state is None or metrics_path is None:
            return
        doc = dict(state) | {"status": status}
        try:
            write_json(metrics_path, doc)
        except UserError:
            try:
                with open(metrics_path, "w", encoding="utf-8") as fh:
                    fh.write(_io.json_text(doc, indent=None))
            except OSError as exc:
                logger.error("%s: cannot write the status (%s)", metrics_path, exc.strerror or exc)

    def close(self, state: dict | None = None, metrics_path: Path | None = None) -> None:
        """Commit what is buffered and merge the parts (one file per table), never destroying.

        ``state``, ``metrics_path``: the run's final ``metrics.json``. It is committed with the last
        part as :meth:`commit` stores it (the state file holds the real status), while
        ``metrics.json`` says :data:`STATUS_FINISHING` until the merged files are in place and
        verified (:func:`finish_tables`); then ``metrics.json`` is written with the real status
        and the parked parts removed. A stop at any point leaves a folder that :func:`recover`
        completes with every row. On a full disk (now, or at an earlier commit) ``metrics.json``
        says so and what to run, and :class:`DiskFull` is raised; :attr:`finished` stays False."""
        try:
            try:
                self.wait()
            finally:
                if self.disk_full is None:
                    self.commit(state, metrics_path=metrics_path, metrics_status=STATUS_FINISHING)
                    self.wait()
            if self.disk_full is not None:
                raise self.disk_full
            sources = {sink.folder.name: _part_files(sink.folder) for sink in (self.predictions, self.tracks)}
            finish_tables(self.out, sources)
            if state is not None and metrics_path is not None:
                write_json(metrics_path, state)
        except DiskFull as exc:
            error = exc if "sfem-sumo report" in str(exc) else self._explained(exc, "the final merge")
            self.disk_full = error
            self._write_status(state, metrics_path, f"error: {error}")
            raise error from None
        discard_parked(self.out)
        self.finished = True


# ============================================================================ recovery


def _alive(pid) -> bool:
    if not isinstance(pid, int) or pid <= 0 or pid == os.getpid():
        return False
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:  # another user's process of that number
        return True
    return True


def _read_json(path: Path) -> dict | None:
    try:
        doc = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return None
    return doc if isinstance(doc, dict) else None


def _last_state(preds: Path, metrics_path: Path) -> tuple[int, dict] | None:
    """The newest commit's state: ``_state-k.json`` that reads, newest first; else ``metrics.json``
    when it carries a commit (a folder whose state files an earlier version removed)."""
    found = sorted(((int(m.group(1)), p) for p in preds.glob("_state-*.json")
                    if (m := re.search(r"-(\d+)\.json$", p.name))), reverse=True)
    for k, path in found:
        doc = _read_json(path)
        if doc is not None:
            if k != found[0][0]:
                logger.warning("%s: state of commit %d unreadable; recovering commit %d", preds, found[0][0], k)
            return k, doc
    doc = _read_json(metrics_path)
    k = (doc or {}).get("commit", {}).get("index") if isinstance((doc or {}).get("commit"), dict) else None
    if isinstance(k, int) and k > 0:
        return k, doc
    return None


def _recount(run_dir: Path, counts: dict) -> int:
    """Counts from the rows of a merged predictions file (after damaged parts were set aside):
    a prediction is scored when its truth is known (stored, or rebuilt from the tracks for a
    ``compact`` folder: :class:`~sfem_sumo.run_tables.PredictionRows`); returns the rows per
    prediction (its horizon steps, 0 for no rows)."""
    rows = PredictionRows(run_dir)
    steps = rows.horizon()
    made = rows.num_rows // steps if steps else 0
    scored = 0
    if steps:
        for b in rows.batches(["true_x"]):
            scored += int(np.isfinite(b.column("true_x").to_numpy(zero_copy_only=False)).sum())
        scored //= steps
    if counts:
        counts.update(predictions_made=made, scored=scored, unscored=made - scored, pending=0)
    return steps


def recover(run_dir: Path, force: bool = False, flush_rows: int = 200_000) -> dict:
    """Complete a run folder left by ``kill -9`` (or any stop); returns its ``metrics.json``.

    Never destroys: a finishing step that stopped midway is undone first (:func:`restore_parked`);
    the newest commit's parts (and its pending predictions, as unscored rows) are merged into new
    files, verified, swapped in, ``metrics.json`` written, and only then the parts removed
    (:func:`finish_tables`). Parts after the commit (never counted) go with them. A part that
    cannot be read, or is missing, is named in ``metrics.json``'s ``recovery`` block and in its
    status, moved to ``RUN_DIR/damaged/``, and the counts are those of the rows kept. A finished
    folder is left as it is. Raises :class:`UserError` for a folder that is not a run folder, or
    whose run is still going (its process is alive; ``force`` recovers anyway, for a process
    number that was reused), and :class:`DiskFull` (nothing removed) when the disk is full.
    """
    run_dir = Path(run_dir)
    if not run_dir.is_dir():
        raise UserError(f"{run_dir}: no such run folder")
    preds, tracks = run_dir / "predictions.parquet", run_dir / "tracks.parquet"
    metrics_path = run_dir / "metrics.json"
    restore_parked(run_dir)
    if not preds.is_dir():
        if tracks.is_dir() and preds.is_file():  # an earlier version stopped between its two merges
            merge_parts(tracks)  # its parts are all there: the predictions were merged after the last commit
        if not metrics_path.is_file():
            raise UserError(f"{run_dir}: not a run folder (no metrics.json and no predictions.parquet)")
        doc = _read_json(metrics_path)
        if doc is None:
            raise UserError(f"{metrics_path}: unreadable (not a JSON object)")
        (run_dir / RESERVE_NAME).unlink(missing_ok=True)
        return doc
    last = _last_state(preds, metrics_path)
    if last is None:
        parts = len(_part_files(preds))
        raise UserError(f"{run_dir}: the run stopped before its first commit; nothing to recover" if not parts else
                        f"{run_dir}: {parts} parts but no readable commit state (predictions.parquet/_state-*.json "
                        "or metrics.json); the parts are readable with pandas.read_parquet")
    k, state = last
    commit = state.get("commit") if isinstance(state.get("commit"), dict) else {}
    pid = commit.get("pid")
    if not force and _alive(pid):
        raise UserError(
            f"{run_dir}: the run is still going (process {pid}); wait for it or stop it first "
            "(--force if that process is not the run)"
        )
    shown = _read_json(metrics_path) or {}
    names = {"predictions.parquet": preds, "tracks.parquet": tracks}
    wanted = {name: [folder / f"part-{i:05d}.parquet" for i in range(1, k + 1)] for name, folder in names.items()}
    n_pending = int(commit.get("pending_predictions", 0) or 0)
    pending = preds / f"_pending-{k:05d}.parquet"
    if n_pending or pending.exists():
        wanted["predictions.parquet"].append(pending)
    missing = [(p, "missing" + (" (in damaged/)" if (run_dir / SET_ASIDE / p.parent.name / p.name).is_file() else ""))
               for files in wanted.values() for p in files if not p.is_file()]
    sources = {name: [p for p in files if p.is_file()] for name, files in wanted.items()}
    try:
        merged = finish_tables(run_dir, sources, flush_rows, allow_damaged=True)
    except DiskFull as exc:
        needed = _size_of(p for files in sources.values() for p in files) + _MARGIN
        raise exc.explained(f"nothing was removed; free at least {size_text(needed)} there (or copy the folder to a "
                            f"disk with that much free) and run `sfem-sumo report {run_dir}` again", folder=run_dir) from None
    damaged = missing + [d for _, bad in merged.values() for d in bad]
    counts = state.get("counts") if isinstance(state.get("counts"), dict) else {}
    pending_lost = any(p == pending for p, _ in damaged)
    if counts and not pending_lost:
        counts["unscored"] = int(counts.get("unscored", 0)) + n_pending
        counts["unscored_at_end"] = int(counts.get("unscored_at_end", 0)) + n_pending
        counts["pending"] = 0
    was = state.get("status")
    if was == STATUS_RUNNING:
        full = isinstance(shown.get("status"), str) and "disk full" in shown["status"]
        status = STATUS_DISK_FULL_RECOVERED if full else STATUS_RECOVERED
    else:
        status = was
    if damaged:
        expected_rows = int(commit.get("prediction_rows", 0) or 0)
        rows = merged["predictions.parquet"][0]
        steps = _recount(run_dir, counts)
        state["recovery"] = {
            "damaged": [{"file": str(p.relative_to(run_dir)), "reason": reason,
                         "set_aside_in": str(Path(SET_ASIDE) / p.parent.name)} for p, reason in damaged],
            "prediction_rows_lost": max(0, expected_rows + steps * n_pending - rows),
            "track_rows_lost": max(0, int(commit.get("track_rows", 0) or 0) - merged["tracks.parquet"][0]),
            "note": "counts are those of the rows kept; the error metrics still include the predictions "
                    "of the damaged parts (they were summed while the run went)",
        }
        names_text = ", ".join(str(p.relative_to(run_dir)) for p, _ in damaged)
        status = f"{status}; {len(damaged)} damaged part{'s' if len(damaged) > 1 else ''} set aside in {SET_ASIDE}/: {names_text}"
    state["status"] = status
    state.pop("commit", None)
    try:
        write_json(metrics_path, state)
    except DiskFull as exc:  # the merged files are in place, the parts still parked: report again completes it
        raise exc.explained(f"run `sfem-sumo report {run_dir}` again once there is space (nothing was removed)",
                            folder=run_dir) from None
    discard_parked(run_dir, set_aside=[p for p, reason in damaged if not reason.startswith("missing")])
    return state


# ============================================================================ signals

#: the signals a user or the system sends to end a command: Ctrl-C, ``kill``/``timeout``/schedulers,
#: a terminal or ssh session that goes away, Ctrl-\
STOP_SIGNALS = tuple(getattr(signal, name) for name in ("SIGINT", "SIGTERM", "SIGHUP", "SIGQUIT") if hasattr(signal, name))


def stop_exception(signum: int) -> KeyboardInterrupt:
    """What a stop signal raises: ``KeyboardInterrupt`` for SIGINT, :class:`Terminated` (exit 128+N) else."""
    return KeyboardInterrupt() if signum == signal.SIGINT else Terminated(signum)


def _quiet_hung_up_terminal(signum: int) -> None:
    """After SIGHUP the terminal is gone and writing to it fails (EIO): stdout and stderr that were
    a terminal go to /dev/null, so the run finishes its folder (``run.log`` has the messages)."""
    if signum != getattr(signal, "SIGHUP", None):
        return
    devnull = None
    for fd in (1, 2):
        try:
            if os.isatty(fd):
                devnull = os.open(os.devnull, os.O_WRONLY) if devnull is None else devnull
                os.dup2(devnull, fd)
        except OSError:
            pass


class StopSignals:
    """SIGINT, SIGTERM, SIGHUP and SIGQUIT ask for a stop at the next tick boundary; a second one
    stops at once.

    Use as a context manager around the loop and call :meth:`check` between ticks: it raises
    ``KeyboardInterrupt`` (SIGINT) or :class:`~sfem_sumo.errors.Terminated` (the others; exit
    code 128 + the signal's number). Outside the main thread it does nothing (signals can only be
    handled there).
    """

    def __init__(self, when: str = "after this tick"):
        """``when``: how the warning on the first signal says when the stop takes effect."""
        self.requested: int | None = None
        self.when = when
        self._saved: dict[int, object] = {}

    def _handle(self, signum, frame):  # noqa: ARG002 - signal handler signature
        if self.requested is not None:
            raise stop_exception(signum)
        self.requested = signum
        _quiet_hung_up_terminal(signum)
        logger.warning("%s received: stopping %s", signal.Signals(signum).name, self.when)

    def check(self) -> None:
        """Raise the requested stop, if any (call between ticks)."""
        if self.requested is not None:
            raise stop_exception(self.requested)

    def __enter__(self) -> StopSignals:
        if threading.current_thread() is threading.main_thread():
            for s in STOP_SIGNALS:
                self._saved[s] = signal.signal(s, self._handle)
        return self

    def __exit__(self, *exc) -> None:
        for s, handler in self._saved.items():
            signal.signal(s, handler)
        self._saved.clear()
