"""Warning scores on hand-computed cases, and the monitor in a ClosedLoop on synthetic snapshots."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
from fakes import LinePredictor

from sfem_sumo.classes import CAR, PEDESTRIAN
from sfem_sumo.safety.scoring import (
    SafetyMonitor,
    WarningConfig,
    WarningFilter,
    average_precision,
    events,
    false_alarm_episodes,
    lead_times,
    pair_keys,
    recall_at_false_alarm_rate,
    recall_at_false_alarm_rate_per_kind,
)


def test_average_precision_by_hand():
    p = np.array([0.9, 0.8, 0.7, 0.1])
    y = np.array([1, 0, 1, 0], bool)
    # thresholds 0.9: P 1, R .5; 0.8: P .5, R .5; 0.7: P 2/3, R 1; 0.1: P .5, R 1
    assert average_precision(p, y) == pytest.approx(0.5 * 1 + 0.5 * 2 / 3)
    # ties form one threshold: both at 0.5 -> P .5 at R 1
    assert average_precision(np.array([0.5, 0.5]), np.array([1, 0], bool)) == pytest.approx(0.5)
    # unlisted zero-score negatives only add to the last (score 0) threshold
    p0 = np.array([0.9, 0.0])
    y0 = np.array([1, 1], bool)
    assert average_precision(p0, y0, zero_neg=2) == pytest.approx(0.5 * 1 + 0.5 * 2 / 4)
    assert average_precision(p, np.zeros(4, bool)) is None


def test_false_alarm_episodes_and_lead_times():
    key = np.array([1, 1, 1, 1, 2, 2, 2], dtype=np.int64)
    tick = np.array([0, 1, 2, 5, 0, 1, 2])
    y = np.array([0, 0, 1, 0, 0, 0, 0], bool)
    warn = np.array([1, 1, 0, 1, 1, 0, 1], bool)
    # episodes: pair 1 ticks 0-1 (no conflict ahead: false), tick 5 (false); pair 2 ticks 0 and 2 (both false)
    assert false_alarm_episodes(key, tick, warn, y) == 4
    warn2 = np.array([1, 1, 1, 0, 0, 0, 0], bool)  # one episode 0-2 that contains the conflict
    assert false_alarm_episodes(key, tick, warn2, y) == 0
    rows = {
        "key": np.array([7, 7, 7, 9], np.int64), "tick": np.array([3, 4, 5, 4]), "time": np.array([1.2, 1.6, 2.0, 1.6]),
        "y": np.array([1, 1, 1, 1], bool), "y_severe": np.array([0, 1, 0, 0], bool), "ttc_true": np.array([2.0, 1.6, 1.2, 0.4]),
        "kind": np.array([0, 0, 0, 2], np.int8), "min_sep": np.array([1.5, 1.2, 1.0, 1.9], np.float32),
        "x": np.zeros(4, np.float32), "y_pos": np.zeros(4, np.float32),
    }
    ev = events(rows)
    assert len(ev["start"]) == 2 and ev["onset"].tolist() == pytest.approx([3.2, 2.0])
    assert ev["severe"].tolist() == [True, False] and ev["min_sep"].tolist() == pytest.approx([1.0, 1.9])
    lead = lead_times(rows, np.array([0, 1, 1, 0], bool))  # first warning of event 1 at 1.6 s; event 2 missed
    assert lead[0] == pytest.approx(3.2 - 1.6) and np.isnan(lead[1])


def test_recall_at_cv_false_alarms_overall_and_per_kind_by_hand():
    """Two pair kinds: kind 0 (vehicle-pedestrian) has the conflict, kind 2 (vehicle-vehicle) only
    false alarms of CV. Overall, the model must stay under CV's 3 episodes; per kind, under
    CV's own episodes of that kind."""
    rows = {
        "key": np.array([1, 1, 2, 3, 4, 5], np.int64), "tick": np.array([0, 1, 0, 0, 0, 0]),
        "kind": np.array([0, 0, 0, 2, 2, 2], np.int8),
        "y": np.array([0, 1, 0, 0, 0, 0], bool),
        "p_cv": np.array([0, 1, 1, 1, 1, 0], np.float32),  # kind 0: pair 2 is CV's false alarm; kind 2: pairs 3, 4
        "p_model": np.array([0.9, 0.9, 0.3, 0.6, 0.2, 0.7], np.float32),
    }
    overall = recall_at_false_alarm_rate(rows, "model", "cv", None, 1.0)
    assert overall["reference_false_alarms"] == 3 and overall["reference_recall"] == 1.0
    # p >= 0.05: pairs 2, 3, 4, 5 warned without a conflict = 4 > 3; p >= 0.25: pairs 2, 3, 5 = 3
    assert overall["model_at_equal_false_alarms"] == {"threshold": 0.25, "false_alarms": 3, "recall": 1.0}
    per_kind = recall_at_false_alarm_rate_per_kind(rows, "model", "cv", 1.0)
    assert list(per_kind) == ["vehicle-pedestrian"]  # the kind without conflicts is left out
    vp = per_kind["vehicle-pedestrian"]
    assert vp["reference_false_alarms"] == 1
    # within the kind: pair 2 (p 0.3) is the only false alarm, at every threshold up to 0.3
    assert vp["model_at_equal_false_alarms"] == {"threshold": 0.05, "false_alarms": 1, "recall": 1.0}


def test_warning_filter_hold_by_hand():
    hold = WarningFilter(hold_ticks=2)
    # tick 0: pairs 5 and 9; tick 1: pair 5 only; tick 2: pairs 9 and 5; tick 3: 5; tick 5: 9
    assert hold.apply(0, np.array([9, 5]), {"m": np.array([0.6, 0.1])})["m"].tolist() == [0.6, 0.1]
    assert hold.apply(1, np.array([5]), {"m": np.array([0.0])})["m"].tolist() == [0.1]
    assert hold.apply(2, np.array([9, 5]), {"m": np.array([0.2, 0.05])})["m"].tolist() == [0.6, 0.1]  # tick 0 is 2 back
    assert hold.apply(3, np.array([5]), {"m": np.array([0.0])})["m"].tolist() == [0.05]  # tick 0 has left the hold
    assert hold.apply(5, np.array([9]), {"m": np.array([0.0])})["m"].tolist() == [0.0]  # tick 2 is 3 back
    none = WarningFilter()
    assert none.apply(0, np.array([1]), {"m": np.array([0.7])})["m"].tolist() == [0.7]
    assert none.apply(1, np.array([1]), {"m": np.array([0.0])})["m"].tolist() == [0.0]
    with pytest.raises(ValueError):
        WarningFilter(hold_ticks=-1)
    with pytest.raises(ValueError):
        WarningFilter(confirm_ticks=0)


def test_warning_filter_confirm_by_hand():
    f = WarningFilter(confirm_ticks=2)
    assert f.apply(0, np.array([3, 4]), {"m": np.array([0.9, 0.5])})["m"].tolist() == [0.0, 0.0]  # no tick before
    assert f.apply(1, np.array([4, 3]), {"m": np.array([0.7, 0.2])})["m"].tolist() == [0.5, 0.2]
    assert f.apply(2, np.array([3]), {"m": np.array([0.8])})["m"].tolist() == [0.2]  # pair 4 gone: nothing of it kept
    assert f.apply(4, np.array([3]), {"m": np.array([0.8])})["m"].tolist() == [0.0]  # tick 3 missing
    both = WarningFilter(confirm_ticks=2, hold_ticks=1)  # confirm, then hold the confirmed value
    both.apply(0, np.array([1]), {"m": np.array([0.9])})
    assert both.apply(1, np.array([1]), {"m": np.array([0.8])})["m"].tolist() == [0.8]
    assert both.apply(2, np.array([1]), {"m": np.array([0.1])})["m"].tolist() == [0.8]  # held from tick 1
    assert both.apply(3, np.array([1]), {"m": np.array([0.0])})["m"].tolist() == [0.1]


@pytest.mark.parametrize("confirm,hold", [(1, 3), (3, 0), (2, 2)])
def test_warning_filter_matches_a_loop_oracle(confirm, hold):
    rng = np.random.default_rng(3 + confirm + hold)
    ticks = 30
    seen: list[dict[int, float]] = []
    conf_seen: list[dict[int, float]] = []
    f = WarningFilter(confirm, hold)
    for t in range(ticks):
        keys = rng.choice(40, size=rng.integers(0, 25), replace=False).astype(np.int64)
        p = rng.random(len(keys)) * (rng.random(len(keys)) < 0.7)
        got = f.apply(t, keys, {"m": p, "s": p / 2})
        seen.append(dict(zip(keys.tolist(), p.tolist())))
        conf = {k: min(seen[u].get(k, 0.0) if u >= 0 else 0.0 for u in range(t - confirm + 1, t + 1)) for k in keys.tolist()}
        conf_seen.append(conf)
        for n, k in enumerate(keys.tolist()):
            want = max(conf_seen[u].get(k, 0.0) for u in range(max(0, t - hold), t + 1))
            assert got["m"][n] == want and got["s"][n] == want / 2


def test_pair_keys_are_symmetric():
    assert pair_keys(np.array([3, 9]), np.array([9, 3])).tolist() == [(3 << 32) | 9] * 2


# ---------------------------------------------------------------- the monitor in a loop


class _LinePredictor(LinePredictor):
    """Straight lines, K = 4 identical samples (the shared fake)."""

    def __init__(self):
        super().__init__(samples=4)


def _snapshots(n_ticks: int):
    """A car driving east at 10 m/s through x = 0 at 8 s, a pedestrian crossing north there at the same time."""
    from sfem_sumo.sim.snapshot import Snapshot

    for k in range(n_ticks):
        t = 0.4 * (k + 1)
        xy = np.array([[-80.0 + 10 * t, 0.0], [0.0, -10.0 + 1.25 * t]])
        yield Snapshot(time=t, tick=k, agent_ids=np.array(["car", "ped"], dtype=object), is_person=np.array([False, True]),
                       track_ids=np.array([0, 1]), xy=xy, speed=np.array([10.0, 1.25]), heading=np.zeros(2),
                       class_id=np.array([CAR, PEDESTRIAN]))


def _monitored(predictor, cfg: WarningConfig, snapshots) -> SafetyMonitor:
    """A finished SafetyMonitor of a ClosedLoop over ``snapshots``."""
    from sfem_sumo.closed_loop import ClosedLoop

    loop = ClosedLoop(predictor)
    monitor = SafetyMonitor(cfg)
    loop.observers.append(monitor)
    for snap in snapshots:
        loop.process(snap)
    loop.finish()
    return monitor


def test_monitor_finds_the_crossing_and_warns_ahead():
    from sfem_sumo.closed_loop import ClosedLoop

    loop = ClosedLoop(_LinePredictor())
    monitor = SafetyMonitor()
    loop.observers.append(monitor)
    for snap in _snapshots(40):
        loop.process(snap)
    assert "partial" in loop.metrics()["conflicts"]  # scores only once the run ends
    loop.finish()
    m = loop.metrics()["conflicts"]
    assert m["true_conflicts"]["overall"] == 1 and m["true_conflicts"]["per_kind"]["vehicle-pedestrian"]["events"] == 1
    at = m["model"]["overall"]["at"]["0.5"]
    # a perfect straight-line predictor: warned as soon as the conflict enters the 4.8 s horizon
    assert at["recall"] == 1.0 and at["precision"] == 1.0 and at["false_alarms"] == 0
    assert at["lead_time_s"]["n"] == 1 and 4.0 <= at["lead_time_s"]["mean"] <= 4.8
    assert m["model"]["overall"]["pr_auc"] == pytest.approx(1.0) and m["cv"]["overall"]["pr_auc"] == pytest.approx(1.0)
    # the model's mean path is scored as a deterministic warning too, and here it is CV's line
    assert m["model_mean"]["overall"]["pr_auc"] == pytest.approx(1.0)
    assert m["model_mean"]["overall"]["at"]["0.5"] == m["cv"]["overall"]["at"]["0.5"]
    assert m["model_mean_vs_cv"]["reference_recall"] == 1.0
    assert "safety_ms" in loop.ticks[-1] and loop.ticks[15]["n_pairs"] == 1 and loop.ticks[-1]["n_pairs"] == 0  # 80 m apart


def test_monitor_hold_merges_a_flickering_warning_and_confirm_drops_it():
    """A predictor whose warning on a pair that never conflicts comes and goes every other tick:
    without a hold every warned tick is its own false-alarm episode, with a hold of one tick
    they are one episode."""

    class Flicker(_LinePredictor):
        calls = 0

        def predict(self, xy, class_id, road=None):
            out = super().predict(xy, class_id)
            Flicker.calls += 1
            if Flicker.calls % 2 and out.samples.shape[1] == 2:  # every other tick the pedestrian's samples are moved onto the car's path
                samples = out.samples.copy()
                samples[:, 1] = samples[:, 0]
                out = dataclasses.replace(out, samples=samples)
            return out

    def snapshots(n):  # the car and a pedestrian walking parallel 6 m away: no conflict ever
        from sfem_sumo.sim.snapshot import Snapshot

        for k in range(n):
            t = 0.4 * (k + 1)
            yield Snapshot(time=t, tick=k, agent_ids=np.array(["car", "ped"], dtype=object), is_person=np.array([False, True]),
                           track_ids=np.array([0, 1]), xy=np.array([[10 * t, 0.0], [1.25 * t + 5, 6.0]]),
                           speed=np.array([10.0, 1.25]), heading=np.zeros(2), class_id=np.array([CAR, PEDESTRIAN]))

    fa = {}
    for hold in (0, 1):
        Flicker.calls = 0
        m = _monitored(Flicker(), WarningConfig(hold_ticks=hold), snapshots(30)).metrics()["conflicts"]
        assert m["true_conflicts"]["overall"] == 0 and m["definition"]["warning_hold_ticks"] == hold
        fa[hold] = m["model"]["overall"]["at"]["0.5"]["false_alarms"]
    assert fa[0] > 3 and fa[1] == 1
    # a 2-tick confirmation: the one-tick warnings never sound
    Flicker.calls = 0
    m = _monitored(Flicker(), WarningConfig(confirm_ticks=2), snapshots(30)).metrics()["conflicts"]
    assert m["definition"]["warning_confirm_ticks"] == 2 and m["pair_ticks_scored"] >= 5
    # no scored pair-tick kept a probability above 0 (nothing to score: no warning ever sounded)
    assert "model" not in m or m["model"]["overall"]["at"]["0.5"]["false_alarms"] == 0


def test_offline_confirm_equals_a_run_with_the_filter():
    """``confirm_rows`` on a run's rows gives the probabilities a run with ``confirm_ticks`` scores
    (the pair-ticks only one of them keeps have probability 0 in every predictor)."""
    from sfem_sumo.safety.scoring import confirm_rows

    class Noisy(_LinePredictor):
        def __init__(self):
            super().__init__()
            self.rng = np.random.default_rng(7)

        def predict(self, xy, class_id, road=None):
            out = super().predict(xy, class_id)
            return dataclasses.replace(out, samples=(out.samples + self.rng.normal(0, 1.5, out.samples.shape)).astype(np.float32))

    offline = confirm_rows(_monitored(Noisy(), WarningConfig(confirm_ticks=1), _snapshots(40)).rows(), 2)
    online = _monitored(Noisy(), WarningConfig(confirm_ticks=2), _snapshots(40)).rows()
    at_off = {(k, t): n for n, (k, t) in enumerate(zip(offline["key"].tolist(), offline["tick"].tolist()))}
    at_on = {(k, t): n for n, (k, t) in enumerate(zip(online["key"].tolist(), online["tick"].tolist()))}
    assert len(at_on) > 10 and (0 < online["p_model"]).any() and (online["p_model"] < 1).any()
    for col in ("p_model", "s_model", "p_cv", "p_model_mean"):
        for kt in at_off.keys() | at_on.keys():
            a = offline[col][at_off[kt]] if kt in at_off else 0.0
            b = online[col][at_on[kt]] if kt in at_on else 0.0
            assert a == b, (col, kt, a, b)
    with pytest.raises(ValueError):
        confirm_rows(online, 0)
