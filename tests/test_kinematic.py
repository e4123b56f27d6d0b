"""Constant-velocity and least-squares baselines: exact futures, loop oracles, seeding."""

from __future__ import annotations

import math

import numpy as np
import pytest

from sfem_sumo.data.windows import WindowConfig, WindowSet
from sfem_sumo.evaluate import evaluate_predictions
from sfem_sumo.kinematic import (
    constant_velocity,
    constant_velocity_from_noise,
    draw_noise,
    linear_fit,
    predict_constant_velocity,
    predict_linear,
    search_noise,
)


def _line(n_agents=3, T=20):
    p0 = np.array([[0.0, 0.0], [10.0, -5.0], [3.0, 3.0]])[:n_agents]
    v = np.array([[1.5, 0.5], [-2.0, 0.0], [0.0, 0.0]])[:n_agents]  # last agent stands still
    t = np.arange(T, dtype=np.float64)
    return p0[:, None, :] + t[None, :, None] * v[:, None, :], v  # (A, T, 2)


@pytest.mark.parametrize("n_last", [1, 3, 7])
def test_cv_on_straight_lines_is_exact(n_last):
    traj, _ = _line()
    mean, samples = constant_velocity(traj[:, :8], 12, n_samples=4, n_last=n_last)
    assert np.allclose(mean, traj[:, 8:], atol=1e-12)
    assert samples.shape == (4, 3, 12, 2) and np.array_equal(samples, np.broadcast_to(mean, samples.shape))


def test_cv_uses_the_mean_of_the_last_steps():
    obs = np.zeros((1, 8, 2))
    obs[0, 7] = [4.0, 0.0]  # one jump of 4 at the end: n_last=1 -> 4/step, n_last=4 -> 1/step
    m1, _ = constant_velocity(obs, 2, n_last=1)
    m4, _ = constant_velocity(obs, 2, n_last=4)
    assert np.array_equal(m1[0], [[8.0, 0.0], [12.0, 0.0]])
    assert np.array_equal(m4[0], [[5.0, 0.0], [6.0, 0.0]])
    with pytest.raises(ValueError):
        constant_velocity(obs, 2, n_last=8)


def test_noisy_cv_against_loop_oracle():
    rng = np.random.default_rng(3)
    obs = np.cumsum(rng.normal(size=(5, 8, 2)), axis=1)
    heading = rng.normal(size=(6, 5)) * 0.3
    speed = np.exp(rng.normal(size=(6, 5)) * 0.2)
    mean, samples = constant_velocity_from_noise(obs, 12, heading, speed, n_last=2)
    for k in range(6):
        for a in range(5):
            vx, vy = (obs[a, 7] - obs[a, 5]) / 2
            c, s = math.cos(heading[k, a]), math.sin(heading[k, a])
            w = speed[k, a] * np.array([c * vx - s * vy, s * vx + c * vy])
            for t in range(12):
                assert samples[k, a, t] == pytest.approx(obs[a, 7] + (t + 1) * w, abs=1e-9)
                assert mean[a, t] == pytest.approx(obs[a, 7] + (t + 1) * np.array([vx, vy]), abs=1e-9)


def test_noise_keeps_speed_and_heading_laws():
    # heading noise only: every sample's step length equals the observed speed
    traj, v = _line()
    _, samples = constant_velocity(traj[:, :8], 12, 50, sigma_heading=0.5, rng=np.random.default_rng(0))
    step = np.linalg.norm(samples[:, :, 0] - traj[None, :, 7], axis=-1)  # (K, A)
    assert np.allclose(step, np.linalg.norm(v, axis=-1)[None], atol=1e-9)
    assert np.array_equal(samples[:, 2], np.broadcast_to(traj[2, 7], (50, 12, 2)))  # still agent stays
    # speed noise only: every sample keeps the observed direction
    _, samples = constant_velocity(traj[:, :8], 12, 50, sigma_speed=0.5, rng=np.random.default_rng(0))
    d = samples[:, 0, -1] - traj[0, 7]
    cross = d[:, 0] * v[0, 1] - d[:, 1] * v[0, 0]
    assert np.allclose(cross, 0, atol=1e-9) and (d @ v[0] > 0).all()


def test_same_seed_same_samples_and_draw_order():
    traj, _ = _line()
    a = constant_velocity(traj[:, :8], 12, 5, 0.2, 0.3, np.random.default_rng(7))[1]
    b = constant_velocity(traj[:, :8], 12, 5, 0.2, 0.3, np.random.default_rng(7))[1]
    c = constant_velocity(traj[:, :8], 12, 5, 0.2, 0.3, np.random.default_rng(8))[1]
    assert np.array_equal(a, b) and not np.array_equal(a, c)
    h, s = draw_noise(np.random.default_rng(7), 5, 3, 0.2, 0.3)
    z = np.random.default_rng(7).standard_normal((2, 5, 3))
    assert np.array_equal(h, z[0] * 0.2) and np.array_equal(s, np.exp(z[1] * 0.3))
    with pytest.raises(ValueError):
        constant_velocity(traj[:, :8], 12, 5, 0.2, 0.0, None)


def test_least_squares_is_exact_on_lines_and_matches_polyfit():
    traj, _ = _line()
    assert np.allclose(linear_fit(traj[:, :8], 12), traj[:, 8:], atol=1e-10)
    rng = np.random.default_rng(0)
    obs = rng.normal(size=(4, 8, 2)) * 3
    got = linear_fit(obs, 12)
    t_fut = np.arange(8, 20)
    for a in range(4):
        for c in range(2):
            slope, icpt = np.polyfit(np.arange(8), obs[a, :, c], 1)
            assert np.allclose(got[a, :, c], icpt + slope * t_fut, atol=1e-9)


def _window_set():
    traj, _ = _line()
    traj = np.concatenate([traj, traj[::-1] + 1.0]).astype(np.float32)  # 6 agents
    return WindowSet(
        traj=traj,
        class_id=np.array([0, 1, 2, 0, 1, 2]),
        agent_id=np.arange(6),
        window_ptr=np.array([0, 3, 6]),
        window_file=np.zeros(2, dtype=np.int64),
        window_start=np.array([0, 1]),
        files=("a.txt",),
        config=WindowConfig(),
    )


def test_window_set_predictions_and_metrics():
    ws = _window_set()
    cv = predict_constant_velocity(ws)
    assert cv.samples.shape == (1, 6, 12, 2) and np.isnan(cv.nll).all()
    o = evaluate_predictions(ws, cv)["overall"]
    assert o["ADE"] == pytest.approx(0.0, abs=1e-5) and o["mADE"] == pytest.approx(0.0, abs=1e-5)
    lin = predict_linear(ws)
    assert evaluate_predictions(ws, lin)["overall"]["FDE"] == pytest.approx(0.0, abs=1e-4)
    noisy = predict_constant_velocity(ws, 20, seed=1, sigma_heading=0.2, sigma_speed=0.1)
    again = predict_constant_velocity(ws, 20, seed=1, sigma_heading=0.2, sigma_speed=0.1)
    assert noisy.samples.shape == (20, 6, 12, 2) and np.array_equal(noisy.samples, again.samples)
    rows = search_noise(ws, [0.0, 0.2], [0.0, 0.1])
    assert [(r["sigma_heading"], r["sigma_speed"]) for r in rows] == [(0.0, 0.0), (0.0, 0.1), (0.2, 0.0), (0.2, 0.1)]
    assert rows[0]["mADE"] == pytest.approx(0.0, abs=1e-5) and rows[-1]["aADE"] > 0
