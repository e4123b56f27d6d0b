"""Online scoring of closed-loop predictions: each tick's predictions wait for their future.

- :class:`PendingPredictions` - the predictions made at one tick (model and constant-velocity
  baseline), with their observed future filled in tick by tick.
- :class:`OnlineScorer` - pending predictions of the last 12 ticks kept as arrays (one slot per
  tick); every new snapshot fills in the observed future of each slot (vectorised lookup of track
  ids); a slot whose 12 future ticks are all seen is scored and emitted as a :class:`FinalBlock`.
  A prediction whose agent vanished from a later tick (left the network or the region,
  teleported: new track id) before its future was complete is *unscored*; so are the ones still
  pending when the run ends.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from sfem_sumo.classes import CLASS_NAMES, NUM_CLASSES
from sfem_sumo.constants import HORIZON_STEPS
from sfem_sumo.motion import Breakdown, motion_kinds
from sfem_sumo.sim.snapshot import Snapshot

__all__ = ["FinalBlock", "HORIZON", "METRICS", "OnlineScorer", "PendingPredictions"]

HORIZON = HORIZON_STEPS  # predicted ticks scored per prediction
#: Metric names of one block (model); the baseline has the same (sample ones when noisy).
METRICS = ("ADE", "FDE", "mADE", "mFDE", "aADE", "aFDE")


@dataclass
class PendingPredictions:
    """Predictions made at one tick (A agents), waiting for their future (``truth`` filled in
    by :meth:`OnlineScorer.observe`); the rows of ``predictions.parquet`` once final."""

    tick: int
    time: float
    track_ids: np.ndarray  # (A,) ascending
    agent_ids: np.ndarray  # (A,) str
    class_id: np.ndarray  # (A,)
    mean: np.ndarray  # (A, T, 2)
    samples: np.ndarray | None  # (K, A, T, 2)
    cv_mean: np.ndarray  # (A, T, 2)
    cv_samples: np.ndarray | None  # (K', A, T, 2)
    truth: np.ndarray = field(default=None)  # (A, T, 2), NaN until observed
    alive: np.ndarray = field(default=None)  # (A,) all future ticks so far observed
    seen: int = 0  # future ticks observed so far
    last_xy: np.ndarray | None = None  # (A, 2) last observed positions (the motion kind's start)
    #: further deterministic baselines' mean paths, name -> (A, T, 2) (e.g. ``lane_cv``, ``kinematic``)
    baselines: dict[str, np.ndarray] = field(default_factory=dict)

    def __post_init__(self):
        A, T = self.mean.shape[:2]
        if self.truth is None:
            self.truth = np.full((A, T, 2), np.nan)
        if self.alive is None:
            self.alive = np.ones(A, dtype=bool)


@dataclass
class FinalBlock:
    """Predictions of one tick, final: scored rows have ``scored`` True and a full ``truth``."""

    slot: PendingPredictions
    scored: np.ndarray  # (A,) bool


class _Accumulator:
    """Sums of per-agent errors by class, for means at the end (no per-agent storage)."""

    def __init__(self, horizon: int, keys: tuple[str, ...]):
        self.keys = keys
        self.sum = {k: np.zeros(NUM_CLASSES) for k in keys}
        self.count = np.zeros(NUM_CLASSES, dtype=np.int64)
        self.h_sum = np.zeros((NUM_CLASSES, horizon))
        self.h_count = np.zeros((NUM_CLASSES, horizon), dtype=np.int64)

    def add(self, class_id: np.ndarray, values: dict[str, np.ndarray], step_err: np.ndarray) -> None:
        """values: key -> (A,); step_err: (A, T) error per horizon step (NaN: not predicted)."""
        self.count += np.bincount(class_id, minlength=NUM_CLASSES)
        for k in self.keys:
            self.sum[k] += np.bincount(class_id, values[k], minlength=NUM_CLASSES)
        ok = np.isfinite(step_err)  # (A, T)
        T = step_err.shape[1]
        cell = (class_id[:, None] * T + np.arange(T)[None, :]).reshape(-1)  # (A·T,) class-major bins
        size = NUM_CLASSES * T
        self.h_sum += np.bincount(cell, np.where(ok, step_err, 0.0).reshape(-1), minlength=size).reshape(NUM_CLASSES, T)
        self.h_count += np.bincount(cell, ok.reshape(-1), minlength=size).astype(np.int64).reshape(NUM_CLASSES, T)

    def summary(self) -> dict:
        def block(s: dict[str, float], n: int) -> dict:
            return {"n": int(n)} | {k: (float(s[k] / n) if n else None) for k in self.keys}

        def curve(s: np.ndarray, n: np.ndarray) -> list:
            return [float(a / b) if b else None for a, b in zip(s, n)]

        total = int(self.count.sum())
        present = [c for c in range(NUM_CLASSES) if self.count[c]]
        return {
            "overall": block({k: self.sum[k].sum() for k in self.keys}, total),
            "per_class": {CLASS_NAMES[c]: block({k: self.sum[k][c] for k in self.keys}, self.count[c]) for c in present},
            "per_horizon": {
                "overall": curve(self.h_sum.sum(0), self.h_count.sum(0)),
                "per_class": {CLASS_NAMES[c]: curve(self.h_sum[c], self.h_count[c]) for c in present},
            },
        }


def _distance(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Euclidean distance over the last axis (size 2), without a reduction over that tiny axis."""
    d = a - b
    return np.sqrt(d[..., 0] * d[..., 0] + d[..., 1] * d[..., 1])


def _errors(pred_mean, pred_samples, truth, valid: int, compiled: bool = True) -> tuple[dict[str, np.ndarray], np.ndarray]:
    """Per-agent metrics over the first ``valid`` steps, and the mean's error per step (A, T);
    ``compiled``: the samples' errors in one compiled pass (:func:`~sfem_sumo.nets.kernels.path_errors`)."""
    step_err = _distance(pred_mean, truth)  # (A, T), NaN beyond the model's horizon
    e = step_err[:, :valid]
    out = {"ADE": e.mean(1), "FDE": e[:, -1]}
    if pred_samples is not None and len(pred_samples):
        if compiled and pred_samples.dtype == np.float32:  # one pass over the (K, A, V, 2) samples
            from sfem_sumo.nets.kernels import path_errors

            ade_k, fde_k = path_errors(pred_samples, np.ascontiguousarray(truth[:, :valid], dtype=np.float32), valid)  # (K, A) each
        else:
            d = pred_samples[:, :, :valid] - truth[None, :, :valid].astype(pred_samples.dtype)  # (K, A, V, 2), a new array
            d *= d
            ek = np.sqrt(d[..., 0] + d[..., 1])  # (K, A, V)
            ade_k, fde_k = ek @ np.full(valid, 1.0 / valid, dtype=ek.dtype), ek[:, :, -1]  # a product: faster than mean(2)
        out |= {"mADE": ade_k.min(0), "mFDE": fde_k.min(0), "aADE": ade_k.mean(0), "aFDE": fde_k.mean(0)}
    return out, step_err


class OnlineScorer:
    """Scores predictions once their agents' next ``horizon`` ticks have been observed.

    Call :meth:`observe` with every snapshot (in tick order) *before* :meth:`add` of that tick's
    predictions. Both return the :class:`FinalBlock` of predictions that became final.

    Args:
        horizon: predicted ticks (12).
        valid_steps: ticks the model predicts (<= horizon); the model is scored on these only,
            the baseline on the same ticks (its per-horizon curve covers all ``horizon``).
        cv_samples: whether the baseline has samples (then its mADE... are computed).
        baselines: names of the further deterministic baselines every slot carries
            (:attr:`PendingPredictions.baselines`), scored on ADE/FDE beside CV.

    Slots that carry ``last_xy`` also enter :attr:`breakdown`: the model's and every baseline's
    ADE/FDE by class x motion kind of the true future (:mod:`sfem_sumo.motion`).
    """

    def __init__(self, horizon: int = HORIZON, valid_steps: int | None = None, model_samples: bool = True,
                 cv_samples: bool = False, compiled: bool = True, baselines: tuple[str, ...] = ()):
        self.horizon = horizon
        self.compiled = compiled
        self.valid = horizon if valid_steps is None else int(valid_steps)
        self.pending: list[PendingPredictions] = []  # at most `horizon` slots, oldest first
        keys_m = METRICS if model_samples else ("ADE", "FDE")
        keys_cv = METRICS if cv_samples else ("ADE", "FDE")
        self.model_acc = _Accumulator(horizon, keys_m)
        self.cv_acc = _Accumulator(horizon, keys_cv)
        self.baselines = tuple(baselines)
        self.baseline_acc = {name: _Accumulator(horizon, ("ADE", "FDE")) for name in self.baselines}
        self.breakdown = Breakdown(("model", "cv", *self.baselines))
        self.predictions_made = 0
        self.scored = 0
        self.unscored = 0
        self.unscored_at_end = 0
        self._predicted_tracks: set[int] = set()
        self._last_tick: int | None = None

    def observe(self, snap: Snapshot) -> list[FinalBlock]:
        """Record the positions of ``snap`` as the future of pending predictions."""
        tids = np.asarray(snap.track_ids, dtype=np.int64)
        # the row of each present track id, -1 for absent ones: one gather per pending slot
        # (track ids are small, increasing integers); row n is NaN, the "position" of the absent
        largest = max([int(tids.max()) if len(tids) else -1] + [int(s.track_ids[-1]) for s in self.pending])
        row_of = np.full(largest + 1, len(tids), dtype=np.int64)
        row_of[tids] = np.arange(len(tids))
        xy = np.concatenate([np.asarray(snap.xy, dtype=np.float64).reshape(-1, 2), np.full((1, 2), np.nan)])  # (n + 1, 2)
        done = []
        keep = []
        for slot in self.pending:
            age = snap.tick - slot.tick  # 1..horizon
            if age != slot.seen + 1:  # a tick was skipped: the future has a hole
                slot.alive[:] = False
                slot.seen = min(max(age, slot.seen), self.horizon)
            else:
                row = row_of[slot.track_ids]  # (A,)
                slot.alive &= row < len(tids)
                slot.truth[:, age - 1] = xy[row]  # NaN where absent (as before it was observed)
                slot.seen = age
            if slot.seen >= self.horizon:
                done.append(self._finalise(slot, at_end=False))
            else:
                keep.append(slot)
        self.pending = keep
        self._last_tick = snap.tick
        return done

    def add(self, slot: PendingPredictions) -> None:
        """Queue the predictions of one tick (made after :meth:`observe` of that tick)."""
        self.predictions_made += len(slot.track_ids)
        self._predicted_tracks.update(slot.track_ids.tolist())
        if len(slot.track_ids):
            self.pending.append(slot)

    def finish(self) -> list[FinalBlock]:
        """End of run: every pending prediction is final and unscored."""
        done = [self._finalise(slot, at_end=True) for slot in self.pending]
        self.pending = []
        return done

    def _finalise(self, slot: PendingPredictions, at_end: bool) -> FinalBlock:
        scored = slot.alive & (slot.seen >= self.horizon) if not at_end else np.zeros(len(slot.alive), bool)
        n_ok = int(scored.sum())
        self.scored += n_ok
        self.unscored += len(scored) - n_ok
        if at_end:
            self.unscored_at_end += len(scored)
        slot.truth[~scored] = np.nan
        if n_ok:
            # errors of every agent of the slot (unscored ones are NaN and dropped after), so the
            # (K, A, T, 2) sample arrays are never copied by a boolean index
            cls = slot.class_id[scored]
            ade, fde = {}, {}
            blocks = [("model", self.model_acc, slot.mean, slot.samples), ("cv", self.cv_acc, slot.cv_mean, slot.cv_samples)]
            blocks += [(name, self.baseline_acc[name], slot.baselines[name], None) for name in self.baselines]
            for name, acc, mean, samples in blocks:
                vals, step_err = _errors(mean, samples, slot.truth, self.valid, self.compiled)
                acc.add(cls, {k: v[scored] for k, v in vals.items()}, step_err[scored])
                ade[name], fde[name] = vals["ADE"][scored], vals["FDE"][scored]
            if slot.last_xy is not None:
                kind = motion_kinds(slot.last_xy[scored], slot.truth[scored])
                self.breakdown.add(cls, kind, ade, fde)
        return FinalBlock(slot=slot, scored=scored)

    def counts(self) -> dict:
        return {
            "predicted": len(self._predicted_tracks),
            "scored": self.scored,
            "unscored": self.unscored,
            "unscored_at_end": self.unscored_at_end,
            "pending": sum(len(s.track_ids) for s in self.pending),
            "predictions_made": self.predictions_made,
        }
