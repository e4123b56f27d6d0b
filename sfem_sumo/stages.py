"""Where a tick's time goes: wall-clock milliseconds per named stage.

Each part of the loop owns a :class:`StageClock` and marks the end of each of its stages; the
loop collects the stages of a tick with :meth:`StageClock.take`. :class:`StageStats` keeps the
per-tick values of a run in a fixed number of growing float32 columns (4 bytes per stage and tick)
and summarises them for ``metrics.json`` and ``tools/bench_run.py``.

Stages of ``sfem-sumo run`` (in tick order):

==============  ======================================================================
``sumo``        SUMO's ``simulationStep`` (all its sub-steps of the tick)
``read``        subscription results and new subscriptions (departures)
``snapshot``    the subscription results as arrays, track ids (:class:`~sfem_sumo.sim.Snapshot`)
``scoring``     filling in the observed future of pending predictions, scoring final ones
``history``     the ring buffer of the last ticks, the tracks with enough history
``graph``       neighbourhoods / the radius graph's components and edges
``model``       the forward pass
``sampling``    the K sampled paths and the mapping back to metres
``road``        the road head's modes for agents on a lane (a checkpoint with a road head)
``cv``          the constant-velocity baseline
``observers``   optional per-tick observers (safety scoring, control)
``rows``        output rows of the tick (tracks, final predictions) into the writer's buffers
``commit``      parquet parts and ``metrics.json`` written (every ``--commit-ticks`` ticks)
==============  ======================================================================
"""

from __future__ import annotations

import time

import numpy as np

#: the stages of one tick, in order (``metrics.json`` ``stages_ms`` lists these that were seen)
STAGES = ("sumo", "read", "snapshot", "scoring", "history", "graph", "model", "sampling", "road", "cv",
          "observers", "rows", "commit")


class StageClock:
    """Milliseconds per stage since the last :meth:`take`, marked at the end of each stage.

    Example::

        clock = StageClock()
        clock.start()
        step()
        clock.mark("sumo")          # time since start() counted as "sumo"
        read()
        clock.mark("read")
        clock.take()                # {"sumo": 1.9, "read": 0.4}, and reset
    """

    def __init__(self) -> None:
        self._t = time.perf_counter()
        self._ms: dict[str, float] = {}

    def start(self) -> None:
        """Begin timing the next stage now."""
        self._t = time.perf_counter()

    def mark(self, stage: str) -> None:
        """Count the time since the last mark (or :meth:`start`) towards ``stage``."""
        now = time.perf_counter()
        self._ms[stage] = self._ms.get(stage, 0.0) + (now - self._t) * 1000.0
        self._t = now

    def take(self) -> dict[str, float]:
        """The stages marked since the last call, and start afresh."""
        out, self._ms = self._ms, {}
        return out


class StageStats:
    """Per-tick stage times of a run: one float32 column per stage (missing stages count 0)."""

    def __init__(self, stages: tuple[str, ...] = STAGES) -> None:
        self.stages = tuple(stages)
        self._index = {s: i for i, s in enumerate(self.stages)}
        self._rows = np.zeros((1024, len(self.stages)), dtype=np.float32)  # (capacity, S) ms
        self.ticks = 0

    def add(self, stage_ms: dict[str, float]) -> None:
        """Record one tick (stage -> ms); unknown stages are an error (a typo would hide time)."""
        if self.ticks == len(self._rows):
            self._rows = np.concatenate([self._rows, np.zeros_like(self._rows)])
        row = self._rows[self.ticks]
        for stage, ms in stage_ms.items():
            row[self._index[stage]] += ms
        self.ticks += 1

    def add_to_last(self, stage: str, ms: float) -> None:
        """Add ``ms`` to the latest tick (a stage timed after the tick was recorded, e.g. commit)."""
        if self.ticks:
            self._rows[self.ticks - 1, self._index[stage]] += ms

    def table(self) -> np.ndarray:
        """(ticks, S) milliseconds."""
        return self._rows[: self.ticks]

    def summary(self, ticks: np.ndarray | None = None) -> dict[str, dict[str, float]]:
        """stage -> {mean, p50, p99, share} over the ticks (share: of the sum of the means);
        stages never seen are left out. ``ticks``: (ticks,) bool, the ticks to summarise
        (default all)."""
        rows = self.table().astype(np.float64)
        if ticks is not None:
            rows = rows[np.asarray(ticks, dtype=bool)]
        if not len(rows):
            return {}
        means = rows.mean(0)
        total = float(means.sum()) or 1.0
        out = {}
        for i, stage in enumerate(self.stages):
            if not rows[:, i].any():
                continue
            out[stage] = {"mean": round(float(means[i]), 4), "p50": round(float(np.percentile(rows[:, i], 50)), 4),
                          "p99": round(float(np.percentile(rows[:, i], 99)), 4),
                          "share": round(float(means[i]) / total, 4)}
        return out
