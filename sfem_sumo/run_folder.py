"""The run folder of ``sfem-sumo run``: the one owner of its files, their consistency and the signals.

Crash consistency (see ``docs/run.md``):

- every file is written under a temporary name and renamed into place (:func:`write_json`,
  :func:`write_text`);
- during the run ``predictions.parquet`` and ``tracks.parquet`` are *folders of parts*
  (``part-00001.parquet``, ...): every ``commit_ticks`` ticks the rows gathered since the last
  commit are written as one part, closed and renamed, so ``pandas.read_parquet`` reads the folder
  after any stop, ``kill -9`` included (names starting with ``.`` or ``_`` are ignored by it);
- each commit ``k`` also writes ``predictions.parquet/_state-k.json`` (the whole ``metrics.json``
  as of that tick, ``status: running``) and ``_pending-k.parquet`` (predictions whose future is
  not complete yet, as unscored rows), then refreshes ``metrics.json``. The counts of a commit
  equal the rows of parts ``1..k`` exactly, because commits happen between ticks;
- at a normal end (completed, Ctrl-C, SIGTERM, error) the last rows are committed and the parts are
  merged into one file per table; after ``kill -9``, :func:`recover` (``sfem-sumo report RUN_DIR``)
  finds the last complete commit, turns its pending predictions into unscored rows, merges the
  parts and rewrites ``metrics.json``;
- :class:`StopSignals`: SIGINT and SIGTERM ask the loop to stop at the next tick boundary (a
  second signal stops at once); the run then ends like Ctrl-C, SIGTERM with exit code 143.
"""

from __future__ import annotations

import json
import logging
import math
import os
import re
import shutil
import signal
import threading
from pathlib import Path

import numpy as np

from sfem_sumo.classes import CLASS_NAMES
from sfem_sumo.errors import Terminated, UserError

logger = logging.getLogger("sfem_sumo.run")

PRED_SCHEMA = (
    ("time", "float64"), ("agent_id", "string"), ("track_id", "int64"), ("class", "string"),
    ("step", "int8"), ("pred_x", "float64"), ("pred_y", "float64"), ("true_x", "float64"),
    ("true_y", "float64"), ("cv_x", "float64"), ("cv_y", "float64"),
)
TRACK_SCHEMA = (
    ("time", "float64"), ("agent_id", "string"), ("track_id", "int64"), ("class", "string"),
    ("x", "float64"), ("y", "float64"),
)
#: files of a run folder (removed by :func:`prepare_out` with ``--force``)
RUN_FILES = ("predictions.parquet", "tracks.parquet", "metrics.json", "config.json", "run.log", "report.html",
             "conflict_rows.parquet")
STATUS_RUNNING = "running"
STATUS_RECOVERED = "killed (recovered by sfem-sumo report)"

_CLASS_NAME_ARRAY = np.array(CLASS_NAMES, dtype=object)
_PART = re.compile(r"^part-(\d{5,})\.parquet$")


# ============================================================================ atomic writes


def _finite(obj):
    """NaN/inf -> None, recursively (``metrics.json`` is strict JSON)."""
    if isinstance(obj, (float, np.floating)):
        return float(obj) if math.isfinite(obj) else None
    if isinstance(obj, dict):
        return {k: _finite(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [_finite(v) for v in obj]
    return obj


def _json_default(o):
    if isinstance(o, np.integer):
        return int(o)
    if isinstance(o, np.floating):
        return float(o) if math.isfinite(o) else None
    if isinstance(o, Path):
        return str(o)
    raise TypeError(type(o).__name__)


def write_text(path: Path, text: str) -> None:
    """Write ``text`` to ``path`` through a temporary name and a rename (never half a file)."""
    path = Path(path)
    tmp = path.with_name(f".{path.name}.{os.getpid()}.tmp")
    try:
        with open(tmp, "w", encoding="utf-8") as fh:
            fh.write(text)
            fh.flush()
            os.fsync(fh.fileno())
        os.replace(tmp, path)
    except OSError as exc:
        tmp.unlink(missing_ok=True)
        raise UserError(f"cannot write {path}: {exc.strerror or exc}") from None


def write_json(path: Path, obj) -> None:
    """Strict JSON (NaN and inf become ``null``), written atomically."""
    write_text(path, json.dumps(_finite(obj), indent=1, allow_nan=False, default=_json_default))


def write_columns(path: Path, columns: dict[str, np.ndarray]) -> None:
    """A table of equal-length numeric columns as one parquet file, written atomically."""
    import pyarrow as pa

    table = pa.table({name: pa.array(np.asarray(col)) for name, col in columns.items()})
    try:
        _write_parquet(Path(path), table)
    except OSError as exc:
        raise UserError(f"cannot write {path}: {exc.strerror or exc}") from None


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


def prepare_out(out: Path, force: bool) -> None:
    """Make ``out`` an empty, writable run folder (``force``: remove an earlier run's files)."""
    out = Path(out)
    if out.exists() and not out.is_dir():
        raise UserError(f"--out {out}: exists and is not a folder")
    if out.is_dir() and any(out.iterdir()) and not force:
        raise UserError(f"--out {out}: folder exists and is not empty (use --force to overwrite)")
    check_writable(out)
    for name in RUN_FILES:
        path = out / name
        if path.is_dir():
            shutil.rmtree(path)
        else:
            path.unlink(missing_ok=True)
    for stale in out.glob(".*.parts"):
        shutil.rmtree(stale, ignore_errors=True)


# ============================================================================ parquet parts


def _schema(fields):
    import pyarrow as pa

    return pa.schema([(n, getattr(pa, t)()) for n, t in fields])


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
        else:
            col = np.concatenate([b[f.name] for b in blocks]) if blocks else np.zeros(0)
            cols[f.name] = pa.array(col.astype(f.type.to_pandas_dtype(), copy=False), type=f.type)
    return pa.table(cols)


def _write_parquet(path: Path, table) -> None:
    import pyarrow.parquet as pq

    tmp = path.with_name(f".{path.name}.tmp")
    # no arrow schema stored: dictionary-encoded string columns read back as plain strings
    pq.write_table(table, tmp, store_schema=False)
    os.replace(tmp, path)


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


def merge_parts(path: Path, flush_rows: int = 200_000) -> int:
    """Turn a folder of parts at ``path`` into one parquet file at ``path``; returns its rows.

    Crash-safe: the file is written as ``.NAME.tmp``, the folder renamed to ``.NAME.parts``, the
    file renamed into place, the folder removed. :func:`_undo_half_merge` repairs a stop between.
    """
    import pyarrow as pa
    import pyarrow.parquet as pq

    path = Path(path)
    if not path.is_dir():
        return pq.ParquetFile(path).metadata.num_rows if path.is_file() else 0
    parts = sorted(p for p in path.iterdir() if _PART.match(p.name))
    tmp = path.with_name(f".{path.name}.tmp")
    rows = 0
    writer = None
    try:
        pending, n_pending = [], 0
        for part in parts:
            t = pq.read_table(part)
            if writer is None:
                writer = pq.ParquetWriter(tmp, t.schema)
            pending.append(t)
            n_pending += t.num_rows
            if n_pending >= flush_rows:
                writer.write_table(pa.concat_tables(pending))
                rows += n_pending
                pending, n_pending = [], 0
        if writer is None:
            raise UserError(f"{path}: no parts to merge")
        if pending:
            writer.write_table(pa.concat_tables(pending))
            rows += n_pending
    finally:
        if writer is not None:
            writer.close()
    parked = path.with_name(f".{path.name}.parts")
    os.replace(path, parked)
    os.replace(tmp, path)
    shutil.rmtree(parked)
    return rows


def _undo_half_merge(path: Path) -> None:
    parked = path.with_name(f".{path.name}.parts")
    if parked.is_dir():
        if path.exists():  # the merged file is in place: the parts are no longer needed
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


def prediction_rows(slot, truth: np.ndarray | None = None) -> dict[str, np.ndarray]:
    """``predictions.parquet`` rows of one tick's predictions, a
    :class:`~sfem_sumo.scoring.PendingPredictions` (``truth`` (A, T, 2) default the slot's)."""
    A, T = slot.mean.shape[:2]
    truth = slot.truth if truth is None else truth
    agent = np.repeat(np.arange(A), T)  # (A·T,) row -> agent
    return {
        "time": np.full(A * T, slot.time), "agent_id": Coded(_ids(slot.agent_ids), agent),
        "track_id": np.asarray(slot.track_ids, dtype=np.int64)[agent],
        "class": Coded(_CLASS_NAME_ARRAY, np.asarray(slot.class_id)[agent]),
        "step": np.tile(np.arange(1, T + 1), A),
        "pred_x": slot.mean[..., 0].ravel(), "pred_y": slot.mean[..., 1].ravel(),
        "true_x": truth[..., 0].ravel(), "true_y": truth[..., 1].ravel(),
        "cv_x": slot.cv_mean[..., 0].ravel(), "cv_y": slot.cv_mean[..., 1].ravel(),
    }


class RunWriter:
    """``predictions.parquet`` and ``tracks.parquet`` of a run folder, as parts (see above).

    Rows are buffered; :meth:`commit` turns them into part ``k`` of both tables and hands the
    files (parts, the run's state, its pending predictions, ``metrics.json``) to one helper
    thread, which writes them in that order while the loop goes on; at most one commit is in
    flight (the next :meth:`commit` waits for it, and re-raises its error, e.g. a full disk).
    :meth:`close` commits what is left, waits, and merges the parts into one file per table.
    ``background=False`` writes in the calling thread.
    """

    def __init__(self, out: Path, background: bool = True):
        self.out = Path(out)
        self.predictions = PartSink(self.out / "predictions.parquet", PRED_SCHEMA)
        self.tracks = PartSink(self.out / "tracks.parquet", TRACK_SCHEMA)
        self.commits = 0
        self.background = background
        self._thread: threading.Thread | None = None
        self._error: BaseException | None = None

    def add_tracks(self, snap) -> None:
        self.tracks.add(track_rows(snap))

    def add_final(self, block) -> None:
        """Rows of a final block (scored rows have their truth, unscored ones NaN)."""
        self.predictions.add(prediction_rows(block.slot))

    def wait(self) -> None:
        """Wait until the commit in flight is on disk; re-raise its error."""
        if self._thread is not None:
            self._thread.join()
            self._thread = None
        if self._error is not None:
            error, self._error = self._error, None
            raise error

    def commit(self, state: dict | None = None, pending=(), metrics_path: Path | None = None) -> dict:
        """Commit the buffered rows as one part per table; returns the commit's ``commit`` block
        (index, rows committed, pending predictions) as stored in its state.

        ``state``: the run's ``metrics.json`` as of now (stored as ``_state-k.json``, and at
        ``metrics_path`` when given, after the parts);
        ``pending``: slots whose future is incomplete, stored as unscored rows in
        ``_pending-k.parquet`` so that :func:`recover` loses none of them.
        """
        self.wait()
        k = self.commits + 1
        folder = self.predictions.folder
        files = [self.tracks.take(k), self.predictions.take(k)]
        if pending:
            blocks = [prediction_rows(s, np.full_like(s.mean, np.nan, dtype=np.float64)) for s in pending]
            files.append((folder / f"_pending-{k:05d}.parquet", _table(self.predictions.schema, blocks)))
        commit = {"index": k, "prediction_rows": self.predictions.rows_committed,
                  "track_rows": self.tracks.rows_committed, "pending_predictions":
                  int(sum(len(s.track_ids) for s in pending)), "pid": os.getpid()}
        docs = []
        if state is not None:
            doc = json.dumps(_finite(state | {"commit": commit}), allow_nan=False, default=_json_default)
            docs.append((folder / f"_state-{k:05d}.json", doc))
            if metrics_path is not None:
                docs.append((Path(metrics_path), doc))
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
            for folder in (self.tracks.folder, self.predictions.folder):
                folder.mkdir(parents=True, exist_ok=True)
            for path, table in files:
                _write_parquet(path, table)
        except OSError as exc:
            raise UserError(f"cannot write {self.out}: {exc.strerror or exc}") from None
        for path, text in docs:
            write_text(path, text)
        for old in self.predictions.folder.glob("_*-*"):  # the previous commit's side files
            m = re.search(r"-(\d+)\.", old.name)
            if m and int(m.group(1)) < k:
                old.unlink(missing_ok=True)

    def close(self, state: dict | None = None, metrics_path: Path | None = None) -> None:
        """Commit what is buffered and merge the parts (one file per table).

        ``state``, ``metrics_path``: the run's final ``metrics.json``, committed with the last
        part as :meth:`commit` stores it. The side files (states, pending rows) stay in the
        parts' folder until the merged file is in place and go with the folder, so a stop
        during the merge (a second Ctrl-C, ``kill -9``) leaves a folder that :func:`recover`
        completes with every row; before 2026-12-20 they were deleted first, and such a folder
        could not be recovered."""
        try:
            self.wait()
        finally:
            self.commit(state, metrics_path=metrics_path)
            self.wait()
        for sink in (self.predictions, self.tracks):
            merge_parts(sink.folder)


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


def recover(run_dir: Path, force: bool = False) -> dict:
    """Complete a run folder left by ``kill -9`` (or any stop); returns its ``metrics.json``.

    The last commit whose parts and state all exist is kept; later, incomplete parts are removed
    (they were never counted); the commit's pending predictions become unscored rows; parts are
    merged. A finished folder is left as it is. Raises :class:`UserError` for a folder that is
    not a run folder, or whose run is still going (its process is alive; ``force`` recovers
    anyway, for a process number that was reused).
    """
    run_dir = Path(run_dir)
    if not run_dir.is_dir():
        raise UserError(f"{run_dir}: no such run folder")
    preds, tracks = run_dir / "predictions.parquet", run_dir / "tracks.parquet"
    for p in (preds, tracks):
        _undo_half_merge(p)
    metrics_path = run_dir / "metrics.json"
    if not preds.is_dir():
        if tracks.is_dir() and preds.is_file():  # stopped between the two merges of a finishing run
            merge_parts(tracks)  # its parts are all there: the predictions were merged after the last commit
        if not metrics_path.is_file():
            raise UserError(f"{run_dir}: not a run folder (no metrics.json and no predictions.parquet)")
        try:
            return json.loads(metrics_path.read_text(encoding="utf-8"))
        except (OSError, ValueError) as exc:
            raise UserError(f"{metrics_path}: unreadable ({exc})") from None
    def indices(folder: Path) -> set[int]:
        return {int(m.group(1)) for p in folder.iterdir() if (m := _PART.match(p.name))} if folder.is_dir() else set()

    states = {int(m.group(1)) for p in preds.glob("_state-*.json") if (m := re.search(r"-(\d+)\.json$", p.name))}
    complete = sorted(k for k in states if k in indices(preds) and k in indices(tracks))
    if not complete:
        raise UserError(f"{run_dir}: the run stopped before its first commit; nothing to recover")
    k = complete[-1]
    try:
        state = json.loads((preds / f"_state-{k:05d}.json").read_text(encoding="utf-8"))
    except (OSError, ValueError) as exc:
        raise UserError(f"{run_dir}: state of commit {k} unreadable ({exc})") from None
    pid = state.get("commit", {}).get("pid")
    if not force and _alive(pid):
        raise UserError(
            f"{run_dir}: the run is still going (process {pid}); wait for it or stop it first "
            "(--force if that process is not the run)"
        )
    for folder in (preds, tracks):
        for p in list(folder.iterdir()):
            m = _PART.match(p.name)
            if (m and int(m.group(1)) > k) or p.name.startswith("."):
                p.unlink()
    pending = preds / f"_pending-{k:05d}.parquet"
    n_pending = int(state.get("commit", {}).get("pending_predictions", 0))
    if pending.is_file():
        os.replace(pending, preds / f"part-{k + 1:05d}.parquet")
    counts = state.get("counts") or {}
    if counts:
        counts["unscored"] = int(counts.get("unscored", 0)) + n_pending
        counts["unscored_at_end"] = int(counts.get("unscored_at_end", 0)) + n_pending
        counts["pending"] = 0
    for side in preds.glob("_*"):
        side.unlink()
    merge_parts(preds)
    merge_parts(tracks)
    state["status"] = STATUS_RECOVERED if state.get("status") == STATUS_RUNNING else state.get("status")
    state.pop("commit", None)
    write_json(metrics_path, state)
    return state


# ============================================================================ signals


class StopSignals:
    """SIGINT/SIGTERM ask for a stop at the next tick boundary; a second one stops at once.

    Use as a context manager around the loop and call :meth:`check` between ticks: it raises
    ``KeyboardInterrupt`` (SIGINT) or :class:`~sfem_sumo.errors.Terminated` (SIGTERM). Outside the
    main thread it does nothing (signals can only be handled there).
    """

    def __init__(self, when: str = "after this tick"):
        """``when``: how the warning on the first signal says when the stop takes effect."""
        self.requested: int | None = None
        self.when = when
        self._saved: dict[int, object] = {}

    def _handle(self, signum, frame):  # noqa: ARG002 - signal handler signature
        if self.requested is not None:
            self._raise(signum)
        self.requested = signum
        logger.warning("%s received: stopping %s", signal.Signals(signum).name, self.when)

    @staticmethod
    def _raise(signum: int):
        if signum == signal.SIGTERM:
            raise Terminated()
        raise KeyboardInterrupt()

    def check(self) -> None:
        """Raise the requested stop, if any (call between ticks)."""
        if self.requested is not None:
            self._raise(self.requested)

    def __enter__(self) -> StopSignals:
        if threading.current_thread() is threading.main_thread():
            for s in (signal.SIGINT, signal.SIGTERM):
                self._saved[s] = signal.signal(s, self._handle)
        return self

    def __exit__(self, *exc) -> None:
        for s, handler in self._saved.items():
            signal.signal(s, handler)
        self._saved.clear()
