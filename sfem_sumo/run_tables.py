"""Reading a run folder's prediction rows whatever ``--save`` kept (:class:`PredictionRows`).

Every level but ``none`` keeps the mean predictions; ``mean`` and ``full`` (and folders of
earlier versions) also store each row's observed future (``true_x``, ``true_y``) and the
constant-velocity baseline (``cv_x``, ``cv_y``). ``compact`` stores the mean path step by step on
a grid (``pred_dx``, ``pred_dy``: :func:`~sfem_sumo.run_schema.encode_steps`; this reader gives
``pred_x``, ``pred_y`` back, :func:`~sfem_sumo.run_schema.decode_steps`) and leaves the other four
out, because ``tracks.parquet`` holds them already; this reader rebuilds them from the tracks:

- the truth of a prediction made at tick ``k`` is its track's position at ticks ``k+1 .. k+H``
  (``H`` the file's horizon, its largest ``step``) when the track is there at every one of them,
  else NaN at every step: the rule of the online scorer (:class:`~sfem_sumo.scoring.OnlineScorer`:
  an agent that vanished before its future was complete, a prediction still pending at the end
  or at a kill, a skipped tick), so the rebuilt truth equals the stored one bit for bit (both
  are the same float64 positions cast to float32);
- the baseline is ``last + s * (last - prev)`` of the track's positions at ticks ``k`` and
  ``k-1`` (:func:`sfem_sumo.kinematic.constant_velocity`, ``n_last=1``). The run computes it from
  float64 positions, the tracks keep float32 ones: the rebuilt paths differ from the live ones by
  the float32 rounding of the two positions, amplified by the step (about 1e-3 m at most in a
  city's coordinates).

The file is read batch by batch (:meth:`PredictionRows.batches`), so memory stays bounded however
long the run was; the tracks' ``time``, ``track_id``, ``x`` and ``y`` are loaded once (a few
million rows) when something has to be rebuilt.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from sfem_sumo.constants import TICK_SECONDS
from sfem_sumo.run_schema import STEP_CODED, decode_steps

#: the columns ``compact`` leaves out and this reader rebuilds from ``tracks.parquet``
DERIVED = ("true_x", "true_y", "cv_x", "cv_y")
_KEYS = ("time", "track_id", "step")  # what a rebuild needs of each row
BATCH_ROWS = 262_144  # rows per batch


class TrackPositions:
    """The positions of ``tracks.parquet``, found by track and tick.

    Ticks are counted from the first track time in steps of ``tick`` seconds (rounded: the times
    are the simulator's). Rows are kept sorted by (track, tick), and :attr:`ahead` says for each
    how many of the track's next ticks follow without a gap.
    """

    def __init__(self, time, track_id, x, y, tick: float = TICK_SECONDS):
        time = np.asarray(time, dtype=np.float64)
        self.tick = float(tick)
        self.t0 = float(time.min()) if len(time) else 0.0
        k = self._ticks(time)
        self.span = int(k.max()) + 2 if len(k) else 1  # ticks per track in the key (one spare: k-1, k+H)
        key = np.asarray(track_id, dtype=np.int64) * self.span + k
        order = np.argsort(key, kind="stable")
        self.key = key[order]  # (n,) ascending
        self.xy = np.stack([np.asarray(x, np.float32)[order], np.asarray(y, np.float32)[order]], axis=1)  # (n, 2)
        n = len(self.key)
        follows = np.zeros(n, dtype=bool)  # row i+1 is row i's track at the next tick
        follows[:-1] = np.diff(self.key) == 1
        run_end = np.where(~follows, np.arange(n), n)  # the last row of each gapless run, else n
        run_end = np.minimum.accumulate(run_end[::-1])[::-1]
        self.ahead = run_end - np.arange(n)  # (n,) following rows of the same run

    @classmethod
    def read(cls, path: Path, tick: float = TICK_SECONDS) -> TrackPositions:
        """From a ``tracks.parquet`` (raises what pyarrow raises for a file that does not read)."""
        import pyarrow.parquet as pq

        table = pq.read_table(path, columns=["time", "track_id", "x", "y"])
        return cls(*(table.column(c).to_numpy() for c in ("time", "track_id", "x", "y")), tick=tick)

    def _ticks(self, time: np.ndarray) -> np.ndarray:
        return np.rint((time - self.t0) / self.tick).astype(np.int64)

    def _rows(self, time, track_id, before: int = 0) -> tuple[np.ndarray, np.ndarray]:
        """The row of each (track, tick of ``time`` minus ``before``) and whether it is there."""
        k = self._ticks(np.asarray(time, dtype=np.float64)) - before
        q = np.asarray(track_id, dtype=np.int64) * self.span + k
        row = np.minimum(np.searchsorted(self.key, q), len(self.key) - 1)
        found = (k >= 0) & (k < self.span) & (self.key[row] == q)
        return row, found

    def truth_and_cv(self, time, track_id, step, horizon: int) -> dict[str, np.ndarray]:
        """``true_x``, ``true_y``, ``cv_x``, ``cv_y`` (float32, NaN where unknown) of prediction rows."""
        step = np.asarray(step, dtype=np.int64)
        if not len(self.key):
            nan = np.full(len(step), np.nan, np.float32)
            return {c: nan for c in DERIVED}
        row, here = self._rows(time, track_id)
        prev, had = self._rows(time, track_id, before=1)
        scored = here & (self.ahead[row] >= horizon) & (step >= 1) & (step <= horizon)
        out = {}
        true = np.full((len(step), 2), np.nan, np.float32)
        true[scored] = self.xy[row[scored] + step[scored]]
        last = self.xy[row].astype(np.float64)
        cv = last + step[:, None] * (last - self.xy[prev].astype(np.float64))  # (n, 2)
        cv[~(here & had)] = np.nan
        cv = cv.astype(np.float32)
        for c, axis in enumerate("xy"):
            out[f"true_{axis}"], out[f"cv_{axis}"] = true[:, c], cv[:, c]
        return out


class PredictionRows:
    """``predictions.parquet`` of a run folder, with the truth and the baseline whatever the level.

    A folder that stored them is read as it is; a ``compact`` one has them rebuilt from
    ``tracks.parquet`` (see the module's docstring). Raises what pyarrow raises when the file
    does not open.

    Attributes:
        path: the predictions file.
        stored: its columns.
        columns: what :meth:`batches` can give (``stored`` with ``pred_x``, ``pred_y`` in place of
            their step-by-step columns, and the rebuilt ones).
        decoded: ``pred_x``, ``pred_y`` when the file stores them step by step (``compact``).
        rebuilt: the columns rebuilt from the tracks (empty for a folder that stored them).
        num_rows: rows in the file.
        tracks_problem: why the tracks could not be read (the rebuilt columns are then NaN), or
            ``None``; set by the first rebuild.
    """

    def __init__(self, run_dir: Path):
        import pyarrow.parquet as pq

        self.run_dir = Path(run_dir)
        self.path = self.run_dir / "predictions.parquet"
        self.file = pq.ParquetFile(self.path)
        self.stored = list(self.file.schema_arrow.names)
        can_rebuild = all(c in self.stored for c in _KEYS)
        #: the mean path's columns decoded from their step-by-step ``compact`` columns
        self.decoded = [c for c, coded in STEP_CODED.items() if c not in self.stored and coded in self.stored
                        and "step" in self.stored]
        self.rebuilt = [c for c in DERIVED if c not in self.stored] if can_rebuild else []
        decoded_from = {STEP_CODED[c]: c for c in self.decoded}  # stored column -> the one it gives
        self.columns = [decoded_from.get(s, s) for s in self.stored] + self.rebuilt
        self.num_rows = self.file.metadata.num_rows
        self.tracks_problem: str | None = None
        self._tracks: TrackPositions | None = None
        self._horizon: int | None = None

    def horizon(self) -> int:
        """The file's largest ``step`` (0 for no rows)."""
        if self._horizon is None:
            import pyarrow.compute as pc

            H = 0
            for b in self.file.iter_batches(batch_size=4 * BATCH_ROWS, columns=["step"]):
                m = pc.max(b.column("step")).as_py()
                H = max(H, int(m or 0))
            self._horizon = H
        return self._horizon

    def predicted_steps(self) -> tuple[int, int]:
        """The file's horizon (its largest ``step``) and the last step with a finite mean
        prediction (0 for none): one pass over ``step`` and the stored ``pred_x`` column (or its
        step-by-step column, NaN at the same steps, so nothing is decoded)."""
        import pyarrow.compute as pc

        pred = "pred_x" if "pred_x" in self.stored else STEP_CODED["pred_x"]
        H, last = 0, 0
        for b in self.file.iter_batches(batch_size=4 * BATCH_ROWS, columns=["step", pred]):
            st = pc.cast(b.column("step"), "float64").to_numpy(zero_copy_only=False)
            px = pc.cast(b.column(pred), "float64").to_numpy(zero_copy_only=False)
            ok = np.isfinite(st)
            if ok.any():
                H = max(H, int(st[ok].max()))
                ok &= np.isfinite(px)
                if ok.any():
                    last = max(last, int(st[ok].max()))
        self._horizon = H
        return H, last

    def tracks(self) -> TrackPositions | None:
        """The tracks' positions (read once), ``None`` when ``tracks.parquet`` does not read."""
        if self._tracks is None and self.tracks_problem is None:
            try:
                self._tracks = TrackPositions.read(self.run_dir / "tracks.parquet")
            except Exception as e:  # noqa: BLE001 - missing or damaged: the rebuilt columns stay NaN
                self.tracks_problem = f"tracks.parquet could not be read ({type(e).__name__}: {e})"
        return self._tracks

    def batches(self, columns=None, batch_rows: int = BATCH_ROWS, where=None):
        """Yield ``pyarrow.RecordBatch`` objects of ``columns`` (default :attr:`columns`), in file
        order. ``where``: a function of a batch of the stored columns read (those of ``columns``
        that are stored, ``time``, ``track_id`` and ``step`` when something is rebuilt, ``step``
        when the mean paths are decoded) to a boolean mask of the rows to keep; applied before the rebuild, so filter
        with it. The step-by-step mean paths are decoded on every row read (a prediction going
        on from one batch into the next included), before the filter."""
        import pyarrow as pa

        columns = list(self.columns if columns is None else columns)
        unknown = [c for c in columns if c not in self.columns]
        if unknown:
            raise KeyError(f"{self.path}: no column {', '.join(unknown)}")
        rebuild = [c for c in columns if c in self.rebuilt]
        decode = [c for c in columns if c in self.decoded]
        read = [c for c in columns if c in self.stored]
        read += [STEP_CODED[c] for c in decode]
        read += [c for c in (_KEYS if rebuild else ("step",) if decode else ()) if c not in read]
        H = self.horizon() if rebuild else 0

        running = dict.fromkeys(decode, 0.0)  # each decoded column's sum within the prediction going on
        for b in self.file.iter_batches(batch_size=batch_rows, columns=read):
            decoded = {}
            step = b.column("step").to_numpy(zero_copy_only=False) if decode else None
            for c in decode:  # on every row read, before the filter: a prediction may go on in the next batch
                values, running[c] = decode_steps(b.column(STEP_CODED[c]).to_numpy(zero_copy_only=False), step, running[c])
                decoded[c] = pa.array(values)
            if where is not None:
                keep = where(b)
                keep = keep if isinstance(keep, (pa.Array, pa.ChunkedArray)) else pa.array(np.asarray(keep, dtype=bool))
                b = b.filter(keep)
                decoded = {c: v.filter(keep) for c, v in decoded.items()}
            values = self._rebuild(b, H) if rebuild else {}
            if rebuild or decode:
                values |= decoded
                b = pa.RecordBatch.from_arrays([values[c] if c in values else b.column(c) for c in columns], names=columns)
            yield b

    def read(self, columns=None, where=None, batch_rows: int = BATCH_ROWS):
        """The rows of :meth:`batches` as one ``pandas.DataFrame`` (only the rows ``where`` keeps
        are held: with a filter, any folder; without, folders that fit in memory)."""
        import pyarrow as pa

        columns = list(self.columns if columns is None else columns)
        fields = [self.file.schema_arrow.field(c) if c in self.stored else pa.field(c, pa.float32()) for c in columns]
        kept = [b for b in self.batches(columns, batch_rows, where) if b.num_rows]
        return pa.Table.from_batches(kept, schema=pa.schema(fields)).to_pandas()

    def _rebuild(self, b, horizon: int) -> dict:
        import pyarrow as pa

        n = b.num_rows
        tracks = self.tracks() if n else None
        if tracks is None:
            nan = pa.array(np.full(n, np.nan, np.float32))
            return {c: nan for c in self.rebuilt}
        cols = {c: b.column(c).to_numpy(zero_copy_only=False) for c in _KEYS}
        values = tracks.truth_and_cv(cols["time"], cols["track_id"], cols["step"], horizon)
        return {c: pa.array(values[c]) for c in self.rebuilt}
