"""Fakes shared by the tests: scripted snapshots, a simulator that replays them, and stand-in models.

Import them as ``from fakes import ...`` (pytest puts ``tests/`` on the path). Nothing here starts
SUMO or loads a checkpoint.
"""

from __future__ import annotations

import numpy as np

from sfem_sumo.sim.snapshot import Snapshot

T = 12  # the horizon in ticks


def snap(tick, rows):
    """rows: list of (agent_id, track_id, class_id, x, y)."""
    rows = sorted(rows, key=lambda r: r[1])
    n = len(rows)
    return Snapshot(
        time=0.4 * (tick + 1), tick=tick,
        agent_ids=np.array([r[0] for r in rows], dtype=object),
        is_person=np.array([r[2] == 0 for r in rows], dtype=bool),
        track_ids=np.array([r[1] for r in rows], dtype=np.int64),
        xy=np.array([[r[3], r[4]] for r in rows], dtype=np.float64).reshape(n, 2),
        speed=np.zeros(n), heading=np.zeros(n), class_id=np.array([r[2] for r in rows], dtype=np.int64),
    )


def scripted_snapshots(n_ticks=64, seed=0):
    """Agents that stay, leave, arrive, teleport (new track id), ticks with zero and one agent."""
    rng = np.random.default_rng(seed)
    pos = {}
    out = []
    for t in range(n_ticks):
        rows = []
        alive = {
            ("car", 0 if t < 20 else 100, 2): True,  # teleports at tick 20: new track 100
            ("walker", 1, 0): 3 <= t < 30,  # leaves at 30
            ("bike", 2, 1): 10 <= t,
            ("bus", 3, 3): t < 14,
        }
        if 34 <= t < 36:  # nobody
            alive = {k: False for k in alive}
        if 36 <= t < 38:  # only the bike
            alive = {k: (k[0] == "bike") for k in alive}
        for (aid, tid, cls), on in alive.items():
            if not on:
                pos.pop(tid, None)
                continue
            p = pos.get(tid, rng.uniform(0, 50, 2))
            p = p + rng.normal([1.0, 0.3], 0.4)
            pos[tid] = p
            rows.append((aid, tid, cls, p[0], p[1]))
        out.append(snap(t, rows))
    return out


class FakePredictor:
    """Deterministic 'model': a damped velocity from the last two ticks, K shifted samples."""

    history_ticks, horizon, valid_steps, samples = 8, T, T, 3

    class data:  # noqa: N801 - mimics DataSpec
        units, time_step = "m", 0.4

    units_note = "fake"
    # the rest of sfem_sumo.pipeline.interfaces.PredictionModel
    compiled, stage_clock, sampling, graph_note = True, None, None, None

    def warm_up(self):
        return 0.0

    def predict(self, hist, cls, road=None):
        from sfem_sumo.predict import LivePrediction

        hist = np.asarray(hist)
        A = len(hist)
        if A == 0:
            return LivePrediction(np.empty((0, T, 2)), np.empty((3, 0, T, 2)), np.empty(0, np.int64), 0, 0)
        mean = fake_mean(hist)
        samples = mean[None] + np.arange(3)[:, None, None, None] * np.array([0.5, -0.25])
        return LivePrediction(mean, samples, np.zeros(A, np.int64), 1, 1)


def fake_mean(hist):
    v = hist[:, -1] - hist[:, -2]
    return hist[:, -1][:, None] + 0.9 * np.arange(1, T + 1)[None, :, None] * v[:, None]


class FakeSim:
    """A simulator stand-in: replays snapshots, can raise at a given tick, records polylines."""

    def __init__(self, snaps, raise_at=None, exc=KeyboardInterrupt):
        self.snaps, self.raise_at, self.exc = snaps, raise_at, exc
        self.i = -1
        self.running = False
        self.info = None
        # the rest of sfem_sumo.pipeline.interfaces.SimulatorSide
        self.output_plan = self.stage_clock = self.teleport_count = None
        self.skipped_by_vclass, self.skipped = {}, []
        self.polylines = {}
        self.calls = []
        self.closed = False

    def start(self):
        self.running = True

    @property
    def time(self):
        return 0.0 if self.i < 0 else self.snaps[self.i].time

    @property
    def is_over(self):
        return self.i + 1 >= len(self.snaps)

    def step(self):
        if self.raise_at is not None and self.i + 1 == self.raise_at:
            raise self.exc("injected") if self.exc is not KeyboardInterrupt else KeyboardInterrupt()
        self.i += 1
        return self.snaps[self.i]

    def close(self):
        self.closed = True

    def draw_polyline(self, pid, xy, color=(255, 0, 0, 255)):
        self.calls.append(("draw", pid))
        self.polylines[pid] = np.asarray(xy)

    def remove_polyline(self, pid):
        self.calls.append(("remove", pid))
        self.polylines.pop(pid, None)


class LinePredictor:
    """Straight lines at the last tick's velocity; K identical samples (``samples``, default 2)."""

    history_ticks, horizon, valid_steps = 8, T, T

    class data:  # noqa: N801 - mimics DataSpec
        units, time_step = "m", 0.4

    units_note = "straight lines"
    # the rest of sfem_sumo.pipeline.interfaces.PredictionModel
    compiled, stage_clock, sampling, graph_note = True, None, None, None

    def warm_up(self):
        return 0.0

    def __init__(self, samples: int = 2):
        self.samples = samples

    def predict(self, hist, cls, road=None):
        from sfem_sumo.predict import LivePrediction

        hist = np.asarray(hist)  # (A, history, 2)
        A = len(hist)
        if A == 0:
            return LivePrediction(np.empty((0, T, 2)), np.empty((self.samples, 0, T, 2), np.float32), np.empty(0, np.int64), 0, 0)
        v = hist[:, -1] - hist[:, -2]
        mean = hist[:, -1][:, None] + np.arange(1, T + 1)[None, :, None] * v[:, None]  # (A, T, 2)
        samples = np.broadcast_to(mean, (self.samples,) + mean.shape).astype(np.float32)  # (K, A, T, 2)
        return LivePrediction(mean, samples, np.zeros(A, np.int64), 1, 1)
