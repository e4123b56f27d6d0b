"""Metrics: hand-computed cases and a slow loop oracle."""

from __future__ import annotations

import math

import numpy as np
import pytest

from sfem_sumo.metrics import agent_metrics, mean_and_spread, summarise


def test_hand_case_per_agent_versus_joint():
    # Two agents in one scene, K = 2, T = 1. Sample 0 is perfect for agent 0 and 10 px off for
    # agent 1; sample 1 the other way round, with errors 3 and 1.
    truth = np.zeros((2, 1, 2))
    samples = np.array([[[[0, 0]], [[10, 0]]], [[[3, 0]], [[1, 0]]]], dtype=float)  # (K, A, T, 2)
    m = agent_metrics(samples, samples[0], truth, np.array([0, 0]))
    assert m["mADE"].tolist() == [0.0, 1.0]  # each agent picks its own best sample
    assert m["joint_mADE"].tolist() == [3.0, 1.0]  # one sample for the scene: sample 1 (sum 4 < 10)
    assert m["aADE"].tolist() == [1.5, 5.5]
    assert m["ADE"].tolist() == [0.0, 10.0]


def test_against_loop_oracle():
    rng = np.random.default_rng(0)
    K, A, T = 5, 9, 4
    samples = rng.normal(size=(K, A, T, 2))
    mean = rng.normal(size=(A, T, 2))
    truth = rng.normal(size=(A, T, 2))
    window = np.array([4, 4, 7, 7, 7, 9, 2, 2, 2])
    m = agent_metrics(samples, mean, truth, window)
    for a in range(A):
        ade = [np.mean([math.dist(samples[k, a, t], truth[a, t]) for t in range(T)]) for k in range(K)]
        fde = [math.dist(samples[k, a, -1], truth[a, -1]) for k in range(K)]
        peers = [b for b in range(A) if window[b] == window[a]]
        scene_ade = [sum(np.mean([math.dist(samples[k, b, t], truth[b, t]) for t in range(T)]) for b in peers) for k in range(K)]
        scene_fde = [sum(math.dist(samples[k, b, -1], truth[b, -1]) for b in peers) for k in range(K)]
        assert m["mADE"][a] == pytest.approx(min(ade))
        assert m["mFDE"][a] == pytest.approx(min(fde))
        assert m["aADE"][a] == pytest.approx(np.mean(ade))
        assert m["aFDE"][a] == pytest.approx(np.mean(fde))
        assert m["joint_mADE"][a] == pytest.approx(ade[int(np.argmin(scene_ade))])
        assert m["joint_mFDE"][a] == pytest.approx(fde[int(np.argmin(scene_fde))])
        assert m["ADE"][a] == pytest.approx(np.mean([math.dist(mean[a, t], truth[a, t]) for t in range(T)]))


def test_summary_per_class_and_seeds():
    per_agent = {"mADE": np.array([1.0, 2.0, 4.0])}
    s = summarise(per_agent, np.array([0, 0, 2]))
    assert s["overall"]["mADE"] == pytest.approx(7 / 3)
    assert s["per_class"]["Pedestrian"] == {"mADE": 1.5, "n_agents": 2}
    assert s["per_class"]["Car"] == {"mADE": 4.0, "n_agents": 1}
    assert "Biker" not in s["per_class"]
    s2 = summarise({"mADE": np.array([3.0, 2.0, 4.0])}, np.array([0, 0, 2]))
    c = mean_and_spread([s, s2])
    assert c["overall"]["mADE"]["mean"] == pytest.approx((7 / 3 + 3) / 2)
    assert c["per_class"]["Pedestrian"]["mADE"]["std"] == pytest.approx(np.std([1.5, 2.5], ddof=1))


def test_a_subset_of_keys_gives_the_same_values_and_nothing_else():
    """``keys`` skips the metrics not asked for (training's validation skips the energy score)
    and leaves the others as the full computation gives them, in METRIC_KEYS order."""
    from sfem_sumo.metrics import METRIC_KEYS
    from sfem_sumo.train import VALIDATION_KEYS

    rng = np.random.default_rng(3)
    K, A, T = 6, 9, 12
    samples, mean, truth = rng.normal(size=(K, A, T, 2)), rng.normal(size=(A, T, 2)), rng.normal(size=(A, T, 2))
    window, nll = rng.integers(0, 4, A), rng.normal(size=A)
    full = agent_metrics(samples, mean, truth, window, nll)
    assert tuple(full) == METRIC_KEYS
    for keys in (VALIDATION_KEYS, ("ES",), ("joint_mFDE", "NLL"), ("FDE",)):
        part = agent_metrics(samples, mean, truth, window, nll, keys)
        assert tuple(part) == tuple(k for k in METRIC_KEYS if k in keys)
        for k in keys:
            assert np.array_equal(part[k], full[k])
    with pytest.raises(ValueError, match="unknown metric keys"):
        agent_metrics(samples, mean, truth, window, nll, ("mADE", "brier"))
