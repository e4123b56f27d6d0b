"""Predicted conflicts scored as a warning system against the simulated future.

:class:`SafetyMonitor` is an observer of :class:`~sfem_sumo.closed_loop.ClosedLoop`: every tick
it finds the nearby pairs (grid neighbour search), computes each pair's probability of a
conflict within the horizon from the model's K samples, from deterministic constant velocity
(a probability of 0 or 1) and, when the run has them, from noisy constant-velocity samples, and
keeps them pending; when the :class:`~sfem_sumo.closed_loop.OnlineScorer` emits the final block
of that tick (the true futures of its agents), the same definitions give the ground truth.

Scored rows are pair-ticks whose two agents were both scored (present for all 12 future ticks)
and that were not already in conflict at the prediction tick (see
:mod:`sfem_sumo.safety.conflicts`). Rows with probability 0 from every predictor and no true
conflict are only counted (they change Brier and precision at threshold 0, nothing else).

Scores (per pair kind and overall, per predictor):

- ``pr_auc``: average precision (area under the precision-recall step curve, all thresholds);
  ``severe_pr_auc`` the same for severe conflicts with the severe-conflict probability.
- ``brier``: mean squared error of the probability.
- at each stated threshold: ``precision``, ``recall`` (pair-ticks), ``false_alarms_per_hour``
  (warning episodes - runs of consecutive warned ticks of one pair - during which no true
  conflict was ahead, per simulated hour), ``events_warned`` and the **lead time** of each
  true conflict (its onset minus the first warning among the ticks that saw it coming).
- a true conflict **event** is a run of consecutive ticks in which a pair had a true conflict
  ahead; ``true_conflicts`` counts them (and the severe ones).
"""

from __future__ import annotations

import time
from dataclasses import asdict, dataclass, field

import numpy as np

from sfem_sumo.safety.conflicts import (
    KIND_NAMES,
    ConflictConfig,
    candidate_pairs,
    pair_probabilities,
    truth_conflicts,
)

#: Predictor names of the ``conflicts`` block, in order.
PREDICTORS = ("model", "model_mean", "cv", "cv_noisy")


@dataclass(frozen=True)
class WarningConfig:
    """How predictions become warnings and how warnings are scored."""

    conflict: ConflictConfig = field(default_factory=ConflictConfig)
    thresholds: tuple[float, ...] = (0.2, 0.5)  # warn when the conflict probability is >= this
    #: a pair's warning sounds only after this many consecutive ticks at the threshold (every
    #: predictor alike; see :class:`WarningFilter`). 1: each tick on its own
    confirm_ticks: int = 1
    #: a pair's warning stays on this many ticks after its last (confirmed) reason (every
    #: predictor alike; see :class:`WarningFilter`). 0: each tick on its own
    hold_ticks: int = 0
    max_events_kept: int = 5000  # events listed in metrics.json (map, lead-time histogram)
    curve_points: int = 60  # points of each PR curve kept for the report


class WarningFilter:
    """Per pair, a probability filtered over its last ticks, every predictor alike.

    - **confirm** (``confirm_ticks`` = m): the smallest probability of the pair's last m ticks (0
      for a tick the pair was not a candidate): a warning needs m consecutive ticks at the
      threshold before it sounds, so a one-tick blip is no warning (m = 1: no filter);
    - **hold** (``hold_ticks`` = H): then the largest confirmed probability of the last H + 1
      ticks: a warning stays on H ticks after its last reason (H = 0: no hold).

    Vectorised over pairs: each past tick is kept as its sorted pair keys with the raw and the
    confirmed probabilities, and the current pairs are matched into them with ``searchsorted``.
    Ticks are the loop's consecutive tick numbers.
    """

    def __init__(self, confirm_ticks: int = 1, hold_ticks: int = 0):
        if confirm_ticks < 1 or hold_ticks < 0:
            raise ValueError(f"need confirm ticks >= 1 and hold ticks >= 0, got {confirm_ticks} and {hold_ticks}")
        self.confirm_ticks, self.hold_ticks = int(confirm_ticks), int(hold_ticks)
        #: (tick, sorted keys, name -> raw probs, name -> confirmed probs), oldest first
        self._past: list[tuple[int, np.ndarray, dict[str, np.ndarray], dict[str, np.ndarray]]] = []

    @property
    def active(self) -> bool:
        """Whether the filter changes anything (a confirmation or a hold)."""
        return self.confirm_ticks > 1 or self.hold_ticks > 0

    @staticmethod
    def _match(past_keys: np.ndarray, keys: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Index into ``past_keys`` of each of ``keys`` and whether it is there."""
        if not len(past_keys):
            return np.zeros(len(keys), dtype=np.int64), np.zeros(len(keys), dtype=bool)
        at = np.minimum(np.searchsorted(past_keys, keys), len(past_keys) - 1)
        return at, past_keys[at] == keys

    def apply(self, tick: int, keys: np.ndarray, probs: dict[str, np.ndarray]) -> dict[str, np.ndarray]:
        """Filtered probabilities of the pairs ``keys`` (P,) at ``tick`` (name -> (P,)); remembers this tick."""
        raw = {n: np.asarray(v, dtype=np.float64) for n, v in probs.items()}
        if not self.active:
            return {n: v.copy() for n, v in raw.items()}
        keep = max(self.confirm_ticks - 1, self.hold_ticks)
        self._past = [e for e in self._past if e[0] >= tick - keep]
        by_tick = {e[0]: e for e in self._past}
        confirmed = {n: v.copy() for n, v in raw.items()}
        for back in range(1, self.confirm_ticks):
            entry = by_tick.get(tick - back)
            at, hit = self._match(entry[1], keys) if entry is not None else (None, np.zeros(len(keys), dtype=bool))
            for n, v in confirmed.items():
                past = entry[2].get(n) if entry is not None else None
                v[~hit] = 0.0
                if past is not None:
                    v[hit] = np.minimum(v[hit], past[at[hit]])
                else:
                    v[hit] = 0.0
        held = {n: v.copy() for n, v in confirmed.items()}
        for t_past, past_keys, _, past_conf in self._past:
            if t_past < tick - self.hold_ticks:
                continue
            at, hit = self._match(past_keys, keys)
            for n, v in held.items():
                if n in past_conf:
                    v[hit] = np.maximum(v[hit], past_conf[n][at[hit]])
        order = np.argsort(keys, kind="stable")
        self._past.append((tick, keys[order], {n: v[order] for n, v in raw.items()}, {n: v[order] for n, v in confirmed.items()}))
        return held


@dataclass
class _Pending:
    tick: int
    time: float
    i: np.ndarray  # (P,) agent index of the slot, the vehicle first (see candidate_pairs)
    j: np.ndarray
    kind: np.ndarray
    last_xy: np.ndarray  # (A, 2)
    probs: dict[str, np.ndarray]  # predictor -> (P,) conflict probability
    severe: dict[str, np.ndarray]  # predictor -> (P,) severe-conflict probability
    ttc: dict[str, np.ndarray]  # predictor -> (P,) expected time to conflict (NaN: none)


def pair_keys(track_a: np.ndarray, track_b: np.ndarray) -> np.ndarray:
    """(P,) int64 key of unordered track pairs (the smaller id in the high bits)."""
    a, b = np.minimum(track_a, track_b).astype(np.int64), np.maximum(track_a, track_b).astype(np.int64)
    return (a << 32) | b


class SafetyMonitor:
    """Pair conflict probabilities per tick, resolved and scored when their future is known.

    Hook it into a :class:`~sfem_sumo.closed_loop.ClosedLoop` by appending it to
    ``loop.observers``; the loop calls :meth:`on_tick` every tick and merges :meth:`metrics`
    into ``metrics.json``. ``controller`` (optional) gets every tick's model probabilities (see
    :mod:`sfem_sumo.safety.control`).
    """

    def __init__(self, cfg: WarningConfig | None = None, controller=None, careless=None):
        from sfem_sumo.safety.control import TrafficStats

        self.cfg = cfg or WarningConfig()
        self.controller = controller
        self.careless = careless  # a :class:`~sfem_sumo.safety.control.Careless`, or None
        self.traffic = TrafficStats(dt=self.cfg.conflict.dt)
        self.pending: dict[int, _Pending] = {}
        self._filter = WarningFilter(self.cfg.confirm_ticks, self.cfg.hold_ticks)
        self.latest: dict | None = None  # the last tick's pairs and probabilities (plugin, control)
        self._rows: list[dict[str, np.ndarray]] = []
        self._zero = np.zeros(len(KIND_NAMES), dtype=np.int64)  # all-zero negative rows per kind
        self._ongoing = 0
        self._candidates = 0
        self._ticks = 0
        self._cost_ms: list[float] = []
        self._cost_cpu_ms: list[float] = []
        self._sep_keys: list[np.ndarray] = []
        self._sep_vals: list[np.ndarray] = []
        self._sep_kind: list[np.ndarray] = []
        self.has_cv_noisy = False
        self.finished = False

    # ----------------------------------------------------------------- per tick

    def on_tick(self, snap, hist, slot, done) -> dict:
        """One tick: resolve the final blocks ``done``, then predict pairs of ``slot``.

        ``hist`` is the tick's :class:`~sfem_sumo.sim.history.History` (agents of ``slot``);
        returns fields for the tick's timing row (``conflict_ms``).
        """
        t0, c0 = time.perf_counter(), time.process_time()
        self.traffic.on_snapshot(snap)
        if self.careless is not None:
            self.careless.on_snapshot(snap)
        for block in done:
            self._resolve(block)
        self._ticks += 1
        cc = self.cfg.conflict
        A = len(hist)
        last = hist.xy[:, -1] if A else np.empty((0, 2))
        i, j, kind = candidate_pairs(last, hist.class_id, cc) if A else (np.empty(0, np.int64),) * 3
        self._candidates += len(i)
        futures = {"model": slot.samples if slot.samples is not None else slot.mean[None], "cv": slot.cv_mean[None]}
        if slot.samples is not None:  # the model's mean path as a deterministic warning, like CV's
            futures["model_mean"] = slot.mean[None]
        if slot.cv_samples is not None:
            futures["cv_noisy"] = slot.cv_samples
            self.has_cv_noisy = True
        probs, severe, ttc = {}, {}, {}
        for name, fut in futures.items():
            out = pair_probabilities(fut, last, i, j, kind, cc)
            probs[name], severe[name], ttc[name] = out["prob"], out["severe"], out["ttc"]
        if len(slot.track_ids):
            scored_probs, scored_severe = probs, severe
            if self._filter.active:  # the scored probabilities are the filtered ones; control keeps each tick's own
                keys = pair_keys(slot.track_ids[i], slot.track_ids[j])
                held = self._filter.apply(slot.tick, keys, {**probs, **{f"severe:{n}": v for n, v in severe.items()}})
                scored_probs = {n: held[n] for n in probs}
                scored_severe = {n: held[f"severe:{n}"] for n in severe}
            self.pending[slot.tick] = _Pending(slot.tick, float(slot.time), i, j, kind, last.copy(), scored_probs,
                                               scored_severe, ttc)
        at = np.searchsorted(snap.track_ids, hist.track_ids)  # snapshot agents are sorted by track id
        speed = np.asarray(snap.speed, dtype=np.float64)[at] if A else np.empty(0)  # (A,) m/s
        step = hist.xy[:, -1] - hist.xy[:, -2] if A and hist.xy.shape[1] > 1 else np.zeros((A, 2))  # (A, 2) last displacement
        self.latest = {
            "time": float(snap.time), "agent_i": hist.agent_ids[i], "agent_j": hist.agent_ids[j],
            "class_i": hist.class_id[i], "class_j": hist.class_id[j], "kind": kind,
            "prob": probs["model"], "severe": severe["model"], "ttc": ttc["model"],
            "prob_cv": probs["cv"], "i": i, "j": j, "speed_i": speed[i], "speed_j": speed[j],
            "xy_i": last[i], "xy_j": last[j], "step_i": step[i], "step_j": step[j],  # (P, 2) m
        }
        if self.controller is not None:
            self.controller.act(self.latest)
        ms = (time.perf_counter() - t0) * 1000.0
        cpu = (time.process_time() - c0) * 1000.0
        self._cost_ms.append(ms)
        self._cost_cpu_ms.append(cpu)
        return {"safety_ms": round(ms, 4), "safety_cpu_ms": round(cpu, 4), "n_pairs": int(len(i))}

    def _resolve(self, block) -> None:
        rec = self.pending.pop(block.slot.tick, None)
        if rec is None or len(rec.i) == 0:
            return
        ok = block.scored[rec.i] & block.scored[rec.j]
        idx = np.flatnonzero(ok)
        if len(idx) == 0:
            return
        i, j, kind = rec.i[idx], rec.j[idx], rec.kind[idx]
        truth = truth_conflicts(block.slot.truth, rec.last_xy, i, j, kind, self.cfg.conflict)
        tracks = block.slot.track_ids
        keys = pair_keys(tracks[i], tracks[j])
        fresh = ~truth.ongoing
        self._ongoing += int((~fresh).sum())
        near = truth.min_sep < 10.0
        self._sep_keys.append(keys[near])
        self._sep_vals.append(truth.min_sep[near].astype(np.float32))
        self._sep_kind.append(kind[near].astype(np.int8))
        p = {n: v[idx] for n, v in rec.probs.items()}
        any_p = np.zeros(len(idx), dtype=bool)
        for v in p.values():
            any_p |= v > 0
        keep = fresh & (any_p | truth.conflict | truth.severe)
        self._zero += np.bincount(kind[fresh & ~keep], minlength=len(KIND_NAMES))
        k = np.flatnonzero(keep)
        if len(k) == 0:
            return
        # where the true conflict happens (midpoint of the pair at its onset) for the map
        steps = block.slot.truth.shape[1]
        at = np.clip(np.ceil(np.nan_to_num(truth.ttc[k], nan=0.0) / self.cfg.conflict.dt).astype(np.int64), 1, steps) - 1
        ti = block.slot.truth[i[k], at]
        tj = block.slot.truth[j[k], at]
        row = {
            "tick": np.full(len(k), rec.tick, dtype=np.int64), "time": np.full(len(k), rec.time),
            "key": keys[k], "kind": kind[k].astype(np.int8), "y": truth.conflict[k], "y_severe": truth.severe[k],
            "ttc_true": truth.ttc[k], "min_sep": truth.min_sep[k].astype(np.float32),
            "x": ((ti[:, 0] + tj[:, 0]) / 2).astype(np.float32), "y_pos": ((ti[:, 1] + tj[:, 1]) / 2).astype(np.float32),
        }
        for n, v in p.items():
            row[f"p_{n}"] = v[k].astype(np.float32)
            row[f"s_{n}"] = rec.severe[n][idx][k].astype(np.float32)
            row[f"ttc_{n}"] = rec.ttc[n][idx][k].astype(np.float32)
        self._rows.append(row)

    def finish(self) -> None:
        """End of run: :meth:`metrics` computes the scores from now on (before, while the run
        goes on, it gives counts only: the scores take time over many rows)."""
        self.finished = True

    # ----------------------------------------------------------------- results

    def rows(self) -> dict[str, np.ndarray]:
        """All kept scored rows, concatenated (column -> (R,))."""
        if not self._rows:
            return {}
        cols = set(self._rows[0])
        for r in self._rows:
            cols &= set(r)
        return {c: np.concatenate([r[c] for r in self._rows]) for c in self._rows[0] if c in cols}

    def tables(self) -> dict[str, dict[str, np.ndarray]]:
        """Files for the run folder once the run has ended: ``conflict_rows.parquet``, the kept
        scored pair-ticks (one row per pair and prediction tick; ``key`` = the two track ids,
        the smaller in the high 32 bits; ``p_/s_/ttc_<predictor>`` its conflict probability,
        severe-conflict probability and expected time to conflict; ``y``, ``y_severe``,
        ``ttc_true``, ``min_sep`` the truth). Pair-ticks every predictor gave 0 and without a
        conflict are not rows: ``conflicts.pair_ticks_zero_per_kind`` counts them."""
        rows = self.rows() if self.finished else {}
        return {"conflict_rows.parquet": rows} if rows else {}

    def metrics(self) -> dict:
        """The ``conflicts`` block of ``metrics.json``."""
        rows = self.rows()
        hours = self._ticks * self.cfg.conflict.dt / 3600.0
        names = [n for n in PREDICTORS if rows and f"p_{n}" in rows]
        cost = np.asarray(self._cost_ms)
        block = {
            "definition": asdict(self.cfg.conflict) | {"kinds": list(KIND_NAMES), "thresholds": list(self.cfg.thresholds),
                                                       "warning_confirm_ticks": self.cfg.confirm_ticks,
                                                       "warning_hold_ticks": self.cfg.hold_ticks},
            "simulated_hours": hours,
            "pair_ticks_candidates": self._candidates,
            "pair_ticks_scored": int(self._zero.sum() + (len(rows["y"]) if rows else 0)),
            "pair_ticks_ongoing": self._ongoing,
            "pair_ticks_zero_per_kind": {KIND_NAMES[c]: int(self._zero[c]) for c in range(len(KIND_NAMES))},
            "cost_ms": {
                "mean": float(cost.mean()) if len(cost) else None,
                "p50": float(np.percentile(cost, 50)) if len(cost) else None,
                "p99": float(np.percentile(cost, 99)) if len(cost) else None,
                "cpu_mean": float(np.mean(self._cost_cpu_ms)) if self._cost_cpu_ms else None,
            },
            "min_separation": self._separation(),
            "traffic": self.traffic.summary(),
            "careless": self.careless.summary() if self.careless is not None else None,
            "control": self.controller.summary() if self.controller is not None else {"policy": "none"},
        }
        if not self.finished:
            block["partial"] = "scores are computed when the run ends"
            return {"conflicts": block}
        if not rows:
            block["true_conflicts"] = {"overall": 0, "severe": 0, "per_kind": {}}
            return {"conflicts": block}
        ev = events(rows)
        block["true_conflicts"] = {
            "overall": int(len(ev["start"])), "severe": int(ev["severe"].sum()),
            "per_kind": {KIND_NAMES[c]: {"events": int((ev["kind"] == c).sum()), "severe": int(ev["severe"][ev["kind"] == c].sum())}
                         for c in range(len(KIND_NAMES)) if (ev["kind"] == c).any()},
        }
        cap = self.cfg.max_events_kept
        block["events"] = {
            "time": ev["onset"][:cap].round(2).tolist(), "x": ev["x"][:cap].round(2).tolist(),
            "y": ev["y"][:cap].round(2).tolist(), "kind": [KIND_NAMES[c] for c in ev["kind"][:cap]],
            "severe": ev["severe"][:cap].tolist(), "min_sep": ev["min_sep"][:cap].round(3).tolist(),
            "agents": [[self.traffic.ids.get(int(k >> 32), "?"), self.traffic.ids.get(int(k & 0xFFFFFFFF), "?")]
                       for k in rows["key"][ev["start"][:cap]].tolist()],
        }
        for n in names:
            block[n] = self._predictor_block(rows, n, hours)
        if "model" in names and "cv" in names:
            block["model_vs_cv"] = recall_at_false_alarm_rate(rows, "model", "cv", self._zero, hours)
            block["model_vs_cv_per_kind"] = recall_at_false_alarm_rate_per_kind(rows, "model", "cv", hours)
        if "model_mean" in names and "cv" in names:
            block["model_mean_vs_cv"] = recall_at_false_alarm_rate(rows, "model_mean", "cv", self._zero, hours)
        return {"conflicts": block}

    def _separation(self) -> dict:
        """Per vehicle-pair encounter (pair of tracks), the smallest true separation seen (< 10 m)."""
        if not self._sep_keys:
            return {}
        keys, vals, kind = np.concatenate(self._sep_keys), np.concatenate(self._sep_vals), np.concatenate(self._sep_kind)
        out = {}
        edges = [0, 0.5, 1, 1.5, 2, 3, 4, 5, 7.5, 10]
        for c in range(len(KIND_NAMES)):
            m = kind == c
            if not m.any():
                continue
            u, inv = np.unique(keys[m], return_inverse=True)
            best = np.full(len(u), np.inf)
            np.minimum.at(best, inv, vals[m])
            out[KIND_NAMES[c]] = {"pairs": int(len(u)), "bins_m": edges, "counts": np.histogram(best, edges)[0].tolist(),
                                  "median": float(np.median(best))}
        return out

    def _predictor_block(self, rows, name: str, hours: float) -> dict:
        def one(mask: np.ndarray, zero: int) -> dict:
            p, y = rows[f"p_{name}"][mask].astype(np.float64), rows["y"][mask]
            ps, ys = rows[f"s_{name}"][mask].astype(np.float64), rows["y_severe"][mask]
            n = int(mask.sum()) + int(zero)
            out = {
                "n": n, "positives": int(y.sum()), "pr_auc": average_precision(p, y, zero),
                "severe_pr_auc": average_precision(ps, ys, zero),
                "brier": float(((p - y) ** 2).sum() / n) if n else None,
                "at": {},
            }
            for thr in self.cfg.thresholds:
                warn = p >= thr
                tp = int((warn & y).sum())
                sub = {c: v[mask] for c, v in rows.items()}
                fa = false_alarm_episodes(sub["key"], sub["tick"], warn, sub["y"])
                lead = lead_times(sub, warn)
                out["at"][f"{thr:g}"] = {
                    "precision": tp / int(warn.sum()) if warn.any() else None,
                    "recall": tp / int(y.sum()) if y.any() else None,
                    "false_alarms": fa, "false_alarms_per_hour": fa / hours if hours > 0 else None,
                    "events": int(len(lead)), "events_warned": int(np.isfinite(lead).sum()),
                    "lead_time_s": _summary(lead[np.isfinite(lead)]),
                    "lead_times": lead[np.isfinite(lead)][: self.cfg.max_events_kept].round(2).tolist(),
                }
            out["pr_curve"] = pr_curve(p, y, zero, self.cfg.curve_points)
            return out

        kind = rows["kind"]
        res = {"overall": one(np.ones(len(kind), dtype=bool), int(self._zero.sum()))}
        res["per_kind"] = {KIND_NAMES[c]: one(kind == c, int(self._zero[c])) for c in range(len(KIND_NAMES))
                           if (kind == c).any()}
        res["kind"] = {"model": "SFEM-GCN samples", "model_mean": "SFEM-GCN mean path, deterministic (probability 0 or 1)",
                       "cv": "constant velocity, deterministic (probability 0 or 1)",
                       "cv_noisy": "constant velocity, noisy samples"}[name]
        return res


# ============================================================================ score functions


def _summary(v: np.ndarray) -> dict:
    if len(v) == 0:
        return {"n": 0, "mean": None, "median": None, "p10": None, "p90": None}
    return {"n": int(len(v)), "mean": float(v.mean()), "median": float(np.median(v)),
            "p10": float(np.percentile(v, 10)), "p90": float(np.percentile(v, 90))}


def _pr_points(p: np.ndarray, y: np.ndarray, zero_neg: int = 0) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Precision, recall and threshold at each distinct score, highest first.

    ``zero_neg`` more negatives with score 0 are counted without being listed.
    """
    order = np.argsort(-p, kind="stable")
    p, y = p[order], y[order].astype(np.int64)
    last = np.r_[np.flatnonzero(np.diff(p) != 0), len(p) - 1] if len(p) else np.empty(0, np.int64)
    tp = np.cumsum(y)[last]
    fp = (np.arange(1, len(p) + 1) - np.cumsum(y))[last]
    thr = p[last]
    if zero_neg:
        if len(thr) and thr[-1] == 0:
            fp = fp.copy()
            fp[-1] += zero_neg
        else:
            tp, fp, thr = np.r_[tp, tp[-1] if len(tp) else 0], np.r_[fp, (fp[-1] if len(fp) else 0) + zero_neg], np.r_[thr, 0.0]
    pos = int(y.sum())
    with np.errstate(invalid="ignore", divide="ignore"):
        precision = tp / (tp + fp)
        recall = tp / pos if pos else np.full(len(tp), np.nan)
    return precision, recall, thr


def average_precision(p: np.ndarray, y: np.ndarray, zero_neg: int = 0) -> float | None:
    """Area under the precision-recall step curve: sum over thresholds of (R_k - R_k-1) * P_k.

    ``zero_neg``: further negatives with score 0. ``None`` when there is no positive.
    """
    if not np.asarray(y).any():
        return None
    precision, recall, _ = _pr_points(np.asarray(p, np.float64), np.asarray(y, bool), zero_neg)
    return float(np.sum(np.diff(np.r_[0.0, recall]) * precision))


def pr_curve(p: np.ndarray, y: np.ndarray, zero_neg: int = 0, points: int = 60) -> dict:
    """A down-sampled precision-recall curve ``{"precision", "recall", "threshold"}``."""
    if not np.asarray(y).any():
        return {"precision": [], "recall": [], "threshold": []}
    precision, recall, thr = _pr_points(np.asarray(p, np.float64), np.asarray(y, bool), zero_neg)
    if len(thr) > points:
        pick = np.unique(np.linspace(0, len(thr) - 1, points).round().astype(np.int64))
        precision, recall, thr = precision[pick], recall[pick], thr[pick]
    return {"precision": precision.round(4).tolist(), "recall": recall.round(4).tolist(), "threshold": thr.round(4).tolist()}


def _runs(key: np.ndarray, tick: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Order (by key, tick) and run id of each row: runs of consecutive ticks of one key."""
    order = np.lexsort((tick, key))
    k, t = key[order], tick[order]
    new = np.ones(len(k), dtype=bool)
    if len(k) > 1:
        new[1:] = (k[1:] != k[:-1]) | (t[1:] != t[:-1] + 1)
    return order, np.cumsum(new) - 1


def false_alarm_episodes(key: np.ndarray, tick: np.ndarray, warn: np.ndarray, y: np.ndarray) -> int:
    """Warning episodes (runs of consecutive warned ticks of a pair) with no true conflict ahead."""
    w = np.flatnonzero(warn)
    if len(w) == 0:
        return 0
    order, run = _runs(key[w], tick[w])
    hit = np.zeros(int(run[-1]) + 1, dtype=bool)
    np.logical_or.at(hit, run, y[w][order])
    return int((~hit).sum())


def events(rows: dict[str, np.ndarray]) -> dict[str, np.ndarray]:
    """True conflict events: runs of consecutive ticks in which a pair had a true conflict ahead.

    Returns per event: ``start`` (row index of its first tick), ``onset`` (absolute time of the
    conflict as seen from that tick), ``kind``, ``severe`` (any of its ticks), ``min_sep``,
    ``x``/``y`` (where), and ``run`` (event id per positive row, -1 elsewhere).
    """
    pos = np.flatnonzero(rows["y"])
    run_of = np.full(len(rows["y"]), -1, dtype=np.int64)
    if len(pos) == 0:
        z = np.empty(0)
        return {"start": z.astype(np.int64), "onset": z, "kind": z.astype(np.int64), "severe": z.astype(bool),
                "min_sep": z, "x": z, "y": z, "run": run_of}
    order, run = _runs(rows["key"][pos], rows["tick"][pos])
    idx = pos[order]
    run_of[idx] = run
    first = np.r_[True, run[1:] != run[:-1]]
    start = idx[first]
    n = int(run[-1]) + 1
    severe = np.zeros(n, dtype=bool)
    np.logical_or.at(severe, run, rows["y_severe"][idx])
    min_sep = np.full(n, np.inf)
    np.minimum.at(min_sep, run, rows["min_sep"][idx].astype(np.float64))
    return {"start": start, "onset": rows["time"][start] + rows["ttc_true"][start], "kind": rows["kind"][start].astype(np.int64),
            "severe": severe, "min_sep": min_sep, "x": rows["x"][start].astype(np.float64),
            "y": rows["y_pos"][start].astype(np.float64), "run": run_of}


def lead_times(rows: dict[str, np.ndarray], warn: np.ndarray) -> np.ndarray:
    """(E,) per true conflict event: onset minus the first warning among its ticks (NaN: missed)."""
    ev = events(rows)
    n = len(ev["start"])
    first_warn = np.full(n, np.inf)
    hit = (ev["run"] >= 0) & warn
    np.minimum.at(first_warn, ev["run"][hit], rows["time"][hit])
    lead = ev["onset"] - first_warn
    return np.where(np.isfinite(first_warn), lead, np.nan)


def confirm_rows(rows: dict[str, np.ndarray], confirm_ticks: int) -> dict[str, np.ndarray]:
    """The rows of a run (``conflict_rows.parquet``) rescored offline with a ``confirm_ticks``
    persistence filter (:class:`WarningFilter`), every predictor's ``p_`` and ``s_`` columns alike.

    A pair-tick that is not a row counts as probability 0 (every predictor gave it 0, unless it
    was already in conflict or not scored), so this equals a run with ``--warning-confirm`` apart
    from those few pair-ticks.
    """
    m = int(confirm_ticks)
    if m < 1:
        raise ValueError(f"confirm ticks must be >= 1, got {m}")
    out = dict(rows)
    if m == 1 or not len(rows["key"]):
        return out
    order = np.lexsort((rows["tick"], rows["key"]))  # by pair, then tick
    key, tick = rows["key"][order], rows["tick"][order]
    n = len(key)
    cols = [c for c in rows if c.startswith(("p_", "s_"))]
    for c in cols:
        v = rows[c][order].astype(np.float64)
        res = v.copy()
        for back in range(1, m):
            prev = np.zeros(n)
            i = np.arange(back, n)
            there = (key[i - back] == key[i]) & (tick[i - back] == tick[i] - back)  # rows of ticks t-back..t all exist
            prev[i[there]] = v[i[there] - back]
            res = np.minimum(res, prev)
        back_to = np.empty(n, dtype=res.dtype)
        back_to[order] = res
        out[c] = back_to.astype(rows[c].dtype)
    return out


def recall_at_false_alarm_rate_per_kind(rows, name: str, reference: str, hours: float) -> dict:
    """:func:`recall_at_false_alarm_rate` within each pair kind that has a true conflict, each kind
    against the reference's false alarms of that kind (``{kind name: block}``): the overall
    comparison is dominated by the kind with the most false alarms (vehicle-vehicle pairs in a
    city), not by the kind with the most conflicts."""
    out = {}
    for c in range(len(KIND_NAMES)):
        m = rows["kind"] == c
        if not rows["y"][m].any():
            continue
        sub = {k: v[m] for k, v in rows.items()}
        out[KIND_NAMES[c]] = recall_at_false_alarm_rate(sub, name, reference, None, hours)
    return out


def recall_at_false_alarm_rate(rows, name: str, reference: str, zero: np.ndarray, hours: float) -> dict:
    """Recall of ``name`` at the lowest threshold whose false alarms per hour do not exceed those
    of ``reference`` at 0.5 (for CV: any warning), next to the reference's recall."""
    y = rows["y"]
    ref_warn = rows[f"p_{reference}"] >= 0.5
    ref_fa = false_alarm_episodes(rows["key"], rows["tick"], ref_warn, y)
    pos = max(int(y.sum()), 1)
    best = None
    for thr in np.round(np.arange(0.05, 1.0001, 0.05), 2):
        warn = rows[f"p_{name}"] >= thr
        fa = false_alarm_episodes(rows["key"], rows["tick"], warn, y)
        if fa <= ref_fa:
            best = {"threshold": float(thr), "false_alarms": fa, "recall": float((warn & y).sum() / pos)}
            break
    return {
        "reference": reference, "reference_false_alarms": ref_fa,
        "reference_false_alarms_per_hour": ref_fa / hours if hours > 0 else None,
        "reference_recall": float((ref_warn & y).sum() / pos), "model_at_equal_false_alarms": best,
    }
