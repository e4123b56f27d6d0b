"""The run folder's tables, defined once: their columns and types, what each ``--save`` level
keeps, and how the files are encoded. The writer (:mod:`sfem_sumo.run_folder`) and the report
(:mod:`sfem_sumo.report.inputs`) both take them from here.

- ``predictions.parquet``: one row per prediction and horizon step (:data:`PRED_SCHEMA`); with
  ``--save full`` also each row's K sampled positions (:data:`SAMPLE_SCHEMA`, lists of K); with
  ``--save compact`` (the default) without the truth and the baseline (:data:`COMPACT_PRED_SCHEMA`,
  mean paths on a grid of 1/:data:`PRED_GRID` m stored step by step, :func:`encode_steps`), which
  :class:`sfem_sumo.run_tables.PredictionRows` decodes and rebuilds from the tracks;
- ``tracks.parquet``: every kept agent every tick (:data:`TRACK_SCHEMA`).

Positions are float32 (metres: 1 mm resolution up to 16 km from the origin, far below any error
the run measures); times stay float64 (they repeat within a tick and cost almost nothing). The
string columns are dictionary-encoded; the codec was chosen by measurement (``docs/run.md``,
"Keeping less"): zstd level 3, float columns byte-stream split.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

#: what ``--save`` keeps of the predictions: ``full`` the mean paths and every sample, ``mean``
#: the mean paths with the truth and constant velocity, ``compact`` the mean paths (on a
#: 1/:data:`PRED_GRID` m grid; truth and constant velocity are rebuilt from the tracks by
#: :class:`sfem_sumo.run_tables.PredictionRows`), ``none`` no prediction rows
SAVE_LEVELS = ("full", "mean", "compact", "none")
DEFAULT_SAVE = "compact"
DEFAULT_SAVE_EVERY = 1
#: what a folder whose ``config.json`` does not say (written before ``--save`` existed) kept
LEGACY_SAVE = "mean"
#: ``compact`` stores the mean paths on a grid of 1/PRED_GRID m (at most 3.9 mm off), each step as
#: the move from the step before (:func:`encode_steps`): a quarter of the size of ``mean``
PRED_GRID = 128

PRED_SCHEMA = (
    ("time", "float64"), ("agent_id", "string"), ("track_id", "int64"), ("class", "string"),
    ("step", "int8"), ("pred_x", "float32"), ("pred_y", "float32"), ("true_x", "float32"),
    ("true_y", "float32"), ("cv_x", "float32"), ("cv_y", "float32"),
)
SAMPLE_SCHEMA = (("sample_x", "float32_list"), ("sample_y", "float32_list"))  # row's K samples (--save full)
TRACK_SCHEMA = (
    ("time", "float64"), ("agent_id", "string"), ("track_id", "int64"), ("class", "string"),
    ("x", "float32"), ("y", "float32"),
)
#: the mean path's columns and the ``compact`` columns that hold them step by step
STEP_CODED = {"pred_x": "pred_dx", "pred_y": "pred_dy"}
#: ``--save compact``: the rows without the truth and the baseline (rebuilt from the tracks), the
#: mean path as ``pred_dx``, ``pred_dy`` (:func:`encode_steps`) instead of ``pred_x``, ``pred_y``
COMPACT_PRED_SCHEMA = tuple((STEP_CODED.get(name, name), kind) for name, kind in PRED_SCHEMA
                            if name not in ("true_x", "true_y", "cv_x", "cv_y"))
PRED_COLUMNS = tuple(name for name, _ in PRED_SCHEMA)
TRACK_COLUMNS = tuple(name for name, _ in TRACK_SCHEMA)
#: the position columns of a prediction row: mean prediction, observed future, constant velocity
PRED_XY = ("pred_x", "pred_y", "true_x", "true_y", "cv_x", "cv_y")

CODEC = "zstd"
CODEC_LEVEL = 3


@dataclass(frozen=True)
class SavePolicy:
    """What a run keeps of its predictions (``--save LEVEL --save-every N``).

    Attributes:
        level: one of :data:`SAVE_LEVELS`.
        every: keep the predictions made at every ``every``-th tick (tick numbers divisible by
            it), >= 1. Tracks and metrics are kept at every tick whatever the policy.
    """

    level: str = DEFAULT_SAVE
    every: int = DEFAULT_SAVE_EVERY

    def __post_init__(self):
        if self.level not in SAVE_LEVELS:
            raise ValueError(f"save level {self.level!r}: expected one of {', '.join(SAVE_LEVELS)}")
        if not isinstance(self.every, int) or isinstance(self.every, bool) or self.every < 1:
            raise ValueError(f"save every {self.every!r}: expected a whole number >= 1")

    def keeps(self, tick: int) -> bool:
        """The predictions made at ``tick`` are written."""
        return self.level != "none" and int(tick) % self.every == 0

    def prediction_fields(self) -> tuple[tuple[str, str], ...]:
        """The columns of ``predictions.parquet`` under this policy."""
        if self.level == "compact":
            return COMPACT_PRED_SCHEMA
        return PRED_SCHEMA + SAMPLE_SCHEMA if self.level == "full" else PRED_SCHEMA

    @classmethod
    def from_config(cls, doc) -> SavePolicy:
        """The policy a run folder's ``config.json`` (its ``save`` and ``save_every``) declares;
        for what is absent or invalid, what folders written before the options existed kept
        (:data:`LEGACY_SAVE`, every tick)."""
        doc = doc if isinstance(doc, dict) else {}
        try:
            return cls(doc.get("save", LEGACY_SAVE), doc.get("save_every", DEFAULT_SAVE_EVERY))
        except (TypeError, ValueError):
            return cls(LEGACY_SAVE)

    def describe(self) -> str:
        """One line for the report and the log: what was kept."""
        what = {"full": "mean paths and samples", "mean": "mean paths",
                "compact": "mean paths (truth and constant velocity from the tracks)",
                "none": "no prediction rows"}[self.level]
        if self.level != "none" and self.every > 1:
            what += f" of one tick in {self.every}"
        return what


def on_grid(values) -> np.ndarray:
    """``values`` (metres) rounded to the ``compact`` grid of 1/:data:`PRED_GRID` m, as float32
    (exact: a float32 holds every grid point up to 131 km from the origin)."""
    return (np.round(np.asarray(values, dtype=np.float64) * PRED_GRID) / PRED_GRID).astype(np.float32)


def encode_steps(paths) -> np.ndarray:
    """(A, T, 2) mean paths (metres) -> (A, T, 2) float32 as ``compact`` stores them
    (``pred_dx``, ``pred_dy``): the positions on the grid of :func:`on_grid`, each step as the
    move from the one before (the first step, and one after NaN steps, from the last finite
    position before it, or from 0 where there is none); NaN where the path is. Small numbers on
    a grid compress to about a quarter of the positions themselves; :func:`decode_steps` gives
    :func:`on_grid` of ``paths`` back exactly."""
    q = on_grid(paths).astype(np.float64) * PRED_GRID  # (A, T, 2) grid units (whole numbers, exact), NaN kept
    T = q.shape[1]
    moves = np.empty_like(q)  # each step from the one before, the first from 0
    moves[:, :1] = q[:, :1]
    np.subtract(q[:, 1:], q[:, :-1], out=moves[:, 1:])
    holed = np.flatnonzero(~np.isfinite(q).all(axis=(1, 2)))  # paths with NaN steps: from the last finite one
    if len(holed):
        qh = q[holed]
        at = np.where(np.isfinite(qh), np.arange(T)[None, :, None], -1)  # (n, T, 2) step, -1 where NaN
        last = np.maximum.accumulate(at, axis=1)  # the last finite step up to each
        before = np.concatenate([np.full((len(holed), 1, 2), -1), last[:, :-1]], axis=1)  # ... before each
        base = np.where(before >= 0, np.take_along_axis(np.nan_to_num(qh), np.maximum(before, 0), axis=1), 0.0)
        moves[holed] = qh - base
    return (moves / PRED_GRID).astype(np.float32)


def decode_steps(values, step, running: float = 0.0) -> tuple[np.ndarray, float]:
    """The positions (metres, float32) of one coordinate of :func:`encode_steps`'s values, in row
    order (each prediction's rows contiguous, step 1 first, as ``predictions.parquet`` keeps them).

    Args:
        values: (n,) stored values; step: (n,) their step numbers.
        running: where the rows start inside a prediction (rows before the first step 1), the
            grid-unit sum of that prediction's earlier rows: what the previous call returned.

    Returns:
        positions (n,), and the grid-unit sum of the last prediction's rows (``running`` of the
        next call, when that prediction goes on there).
    """
    v = np.asarray(values, dtype=np.float64) * PRED_GRID  # (n,) grid units: whole numbers
    finite = np.isfinite(v)
    total = np.cumsum(np.where(finite, v, 0.0))  # exact: whole numbers far below 2**53
    first = np.asarray(step) == 1  # (n,) each prediction's first row
    starts = np.flatnonzero(first)
    before = np.where(starts > 0, total[np.maximum(starts - 1, 0)], 0.0)  # (P,) the sum before each prediction
    group = np.cumsum(first) - 1  # (n,) each row's prediction, -1 for the one going on from before
    base = np.where(group >= 0, before[np.maximum(group, 0)] if len(starts) else 0.0, -running)
    out = np.where(finite, (total - base) / PRED_GRID, np.nan).astype(np.float32)
    last = float(total[-1] - base[-1]) if len(total) else running
    return out, last


def arrow_schema(fields):
    """A :class:`pyarrow.Schema` of ``(name, type)`` fields (``float32_list``: a list of float32)."""
    import pyarrow as pa

    def arrow_type(name: str):
        return pa.list_(pa.float32()) if name == "float32_list" else getattr(pa, name)()

    return pa.schema([(n, arrow_type(t)) for n, t in fields])


def parquet_options(schema) -> dict:
    """``pyarrow.parquet`` write options of a run table with this arrow ``schema``: the codec,
    dictionaries for the non-float columns, byte-stream split for the float ones, and no stored
    arrow schema (dictionary-encoded strings read back as plain strings)."""
    import pyarrow as pa

    floats = [f.name for f in schema if pa.types.is_floating(f.type)]
    return {"compression": CODEC, "compression_level": CODEC_LEVEL, "store_schema": False,
            "use_dictionary": [f.name for f in schema if f.name not in floats and not pa.types.is_list(f.type)],
            "use_byte_stream_split": floats}
