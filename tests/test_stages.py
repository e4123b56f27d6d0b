"""Per-stage tick timing: the clock, the per-run table and what a run reports."""

import numpy as np
import pytest

from sfem_sumo.stages import STAGES, StageClock, StageStats


def test_clock_counts_each_interval_once_towards_its_stage(monkeypatch):
    times = iter([0.0, 0.0, 0.002, 0.005, 0.006, 0.010])
    monkeypatch.setattr("sfem_sumo.stages.time.perf_counter", lambda: next(times))
    clock = StageClock()  # t = 0.0
    clock.start()  # 0.0
    clock.mark("sumo")  # 2 ms
    clock.mark("read")  # 3 ms
    clock.mark("sumo")  # 1 ms more
    assert clock.take() == pytest.approx({"sumo": 3.0, "read": 3.0})
    clock.mark("model")  # 4 ms since the last mark
    assert clock.take() == pytest.approx({"model": 4.0})
    assert clock.take() == {}


def test_stats_summary_against_numpy_and_busiest_ticks():
    stats = StageStats()
    rng = np.random.default_rng(0)
    rows = rng.random((3000, 3)) * [10.0, 2.0, 1.0]  # more ticks than the first allocation
    for sumo, model, rows_ms in rows:
        stats.add({"sumo": sumo, "model": model, "rows": rows_ms})
    stats.add_to_last("commit", 50.0)
    s = stats.summary()
    assert set(s) == {"sumo", "model", "rows", "commit"}  # stages never seen are left out
    assert s["sumo"]["mean"] == pytest.approx(rows[:, 0].mean(), abs=1e-3)
    assert s["model"]["p99"] == pytest.approx(np.percentile(rows[:, 1], 99), abs=1e-3)
    assert s["commit"]["mean"] == pytest.approx(50.0 / 3000, abs=1e-3)
    assert sum(v["share"] for v in s.values()) == pytest.approx(1.0, abs=1e-3)
    busy = np.zeros(3000, bool)
    busy[-1] = True
    assert stats.summary(busy)["commit"]["mean"] == pytest.approx(50.0)
    with pytest.raises(KeyError):
        stats.add({"modle": 1.0})  # a typo would hide time
    assert list(STAGES)[:3] == ["sumo", "read", "snapshot"]
