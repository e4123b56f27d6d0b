"""Non-learned baselines: constant velocity (deterministic and noisy) and least-squares lines.

All functions work on whole arrays (A agents at once, no Python loop over agents or windows),
positions in data units:

- :func:`constant_velocity`: velocity = mean displacement over the last ``n_last`` observed steps
  (``n_last = 1``: the last displacement), carried forward; with ``n_samples > 0`` each sample
  turns that velocity by a Gaussian heading angle (std ``sigma_heading`` rad) and scales it by a
  lognormal speed factor ``exp(sigma_speed * z)`` (median 1), both drawn once per sample and
  agent and held over the whole future. An agent that does not move stays put in every sample.
  The SUMO side calls it on live arrays.
- :func:`linear_fit`: per agent, ``x(t) = a + b t`` fitted by least squares to the observed
  steps (closed form), extrapolated.
- :func:`predict_constant_velocity`, :func:`predict_linear`: the same on a
  :class:`~sfem_sumo.data.windows.WindowSet`, returning
  :class:`~sfem_sumo.evaluate.WindowPredictions` for :func:`~sfem_sumo.evaluate.evaluate_predictions`.
- :func:`constant_velocity_baselines`: deterministic CV over the last 1 and 4 steps, scored.
- :func:`search_noise`: the grid search of ``(sigma_heading, sigma_speed)`` on a (validation)
  window set, objective mADE at K samples.

NLL: these are not density models; their ``nll`` is NaN (the metric tables show "n/a").
Randomness comes only from the ``numpy.random.Generator`` passed in (or ``seed``), so the same
seed gives the same samples.
"""

from __future__ import annotations

import numpy as np

from sfem_sumo.data.windows import WindowSet
from sfem_sumo.evaluate import WindowPredictions, evaluate_predictions


def last_velocity(obs: np.ndarray, n_last: int = 1) -> np.ndarray:
    """(A, T_obs, 2) -> (A, 2) mean displacement per step over the last ``n_last`` steps."""
    if not 1 <= n_last < obs.shape[1]:
        raise ValueError(f"n_last must be in [1, {obs.shape[1] - 1}], not {n_last}")
    return (obs[:, -1] - obs[:, -1 - n_last]) / n_last


def constant_velocity_from_noise(
    obs: np.ndarray, pred_len: int, heading: np.ndarray, speed_factor: np.ndarray, n_last: int = 1
) -> tuple[np.ndarray, np.ndarray]:
    """Constant-velocity futures for given per-sample noise.

    Args:
        obs: (A, T_obs, 2) observed positions.
        pred_len: T, future steps.
        heading: (K, A) angles (rad) added to each agent's heading in sample k.
        speed_factor: (K, A) factors multiplying each agent's speed in sample k.
        n_last: steps averaged for the velocity.

    Returns:
        mean (A, T, 2) noise-free future; samples (K, A, T, 2).
    """
    v = last_velocity(obs, n_last)  # (A, 2)
    steps = np.arange(1, pred_len + 1, dtype=obs.dtype)  # (T,)
    last = obs[:, -1]  # (A, 2)
    mean = last[:, None, :] + steps[None, :, None] * v[:, None, :]  # (A, T, 2)
    c, s = np.cos(heading), np.sin(heading)  # (K, A)
    vx = speed_factor * (c * v[None, :, 0] - s * v[None, :, 1])  # (K, A)
    vy = speed_factor * (s * v[None, :, 0] + c * v[None, :, 1])  # (K, A)
    v_k = np.stack([vx, vy], axis=-1).astype(obs.dtype)  # (K, A, 2)
    samples = last[None, :, None, :] + steps[None, None, :, None] * v_k[:, :, None, :]  # (K, A, T, 2)
    return mean, samples


def draw_noise(
    rng: np.random.Generator, n_samples: int, n_agents: int, sigma_heading: float, sigma_speed: float
) -> tuple[np.ndarray, np.ndarray]:
    """(K, A) heading angles ~ N(0, sigma_heading²) and speed factors exp(sigma_speed · N(0, 1)).

    Draw order (fixed, so a seed pins the samples): all headings, then all speed normals.
    """
    heading = rng.standard_normal((n_samples, n_agents)) * sigma_heading
    speed = np.exp(rng.standard_normal((n_samples, n_agents)) * sigma_speed)
    return heading, speed


def constant_velocity(
    obs: np.ndarray,
    pred_len: int,
    n_samples: int = 0,
    sigma_heading: float = 0.0,
    sigma_speed: float = 0.0,
    rng: np.random.Generator | None = None,
    n_last: int = 1,
) -> tuple[np.ndarray, np.ndarray]:
    """Constant-velocity prediction on plain arrays, optionally with heading/speed noise.

    Args:
        obs: (A, T_obs, 2) observed positions (any units; the noise is relative).
        pred_len: T, future steps.
        n_samples: K samples (0: none).
        sigma_heading: std of the heading noise, rad.
        sigma_speed: std of the log speed factor.
        rng: random generator (required when K > 0 and a sigma is positive).
        n_last: steps averaged for the velocity.

    Returns:
        mean (A, T, 2); samples (K, A, T, 2) (all equal to ``mean`` when both sigmas are 0).
    """
    obs = np.asarray(obs)
    A = obs.shape[0]
    if sigma_heading < 0 or sigma_speed < 0:
        raise ValueError("noise levels must be >= 0")
    if n_samples and (sigma_heading > 0 or sigma_speed > 0):
        if rng is None:
            raise ValueError("a random generator is needed for noisy samples")
        heading, speed = draw_noise(rng, n_samples, A, sigma_heading, sigma_speed)
    else:
        heading, speed = np.zeros((n_samples, A)), np.ones((n_samples, A))
    return constant_velocity_from_noise(obs, pred_len, heading, speed, n_last)


def linear_fit(obs: np.ndarray, pred_len: int) -> np.ndarray:
    """Least-squares line through each agent's observed positions, extrapolated.

    Fits ``p(t) = a + b t`` on ``t = 0..T_obs-1`` per agent and coordinate (closed form) and
    evaluates it at ``t = T_obs..T_obs+pred_len-1``. (A, T_obs, 2) -> (A, pred_len, 2).
    """
    obs = np.asarray(obs, dtype=np.float64)
    T_obs = obs.shape[1]
    t = np.arange(T_obs, dtype=np.float64)
    tc = t - t.mean()  # (T_obs,)
    mean_p = obs.mean(1)  # (A, 2)
    slope = np.einsum("t,atc->ac", tc, obs - mean_p[:, None, :]) / (tc * tc).sum()  # (A, 2)
    t_fut = np.arange(T_obs, T_obs + pred_len, dtype=np.float64) - t.mean()  # (T,)
    return mean_p[:, None, :] + t_fut[None, :, None] * slope[:, None, :]  # (A, T, 2)


def _observed(ws: WindowSet) -> np.ndarray:
    return ws.traj[:, : ws.config.obs_len]  # (A, T_obs, 2)


def predict_constant_velocity(
    ws: WindowSet,
    n_samples: int = 20,
    seed: int = 0,
    sigma_heading: float = 0.0,
    sigma_speed: float = 0.0,
    n_last: int = 1,
) -> WindowPredictions:
    """Constant velocity on every agent-window of ``ws``; NLL NaN.

    With both sigmas 0 the model is deterministic and one sample is returned (K = 1: best-of-K
    and mean-over-K metrics equal the mean's).
    """
    noisy = sigma_heading > 0 or sigma_speed > 0
    k = n_samples if noisy else 1
    mean, samples = constant_velocity(
        _observed(ws), ws.config.pred_len, k, sigma_heading, sigma_speed, np.random.default_rng(seed), n_last
    )
    return WindowPredictions(
        samples=samples.astype(np.float32), mean=mean.astype(np.float32), nll=np.full(ws.n_agents, np.nan)
    )


CV_STEPS = (1, 4)
"""Deterministic constant-velocity baselines reported beside a model: over the last observed
displacement (the SUMO loop's CV) and over the mean of the last 4 (the SDD baseline)."""


def constant_velocity_baselines(ws: WindowSet, steps: tuple[int, ...] = CV_STEPS) -> dict[str, dict]:
    """Deterministic CV on the windows of ``ws``: ``{"last_N": summary}`` for each N of ``steps``,
    each summary the ``overall`` and ``per_class`` blocks of
    :func:`~sfem_sumo.evaluate.evaluate_predictions` (K = 1, so best-of-K equals the mean)."""
    return {f"last_{n}": evaluate_predictions(ws, predict_constant_velocity(ws, n_last=n)) for n in steps}


def predict_linear(ws: WindowSet) -> WindowPredictions:
    """Least-squares line on every agent-window of ``ws`` (deterministic, K = 1); NLL NaN."""
    mean = linear_fit(_observed(ws), ws.config.pred_len).astype(np.float32)
    return WindowPredictions(samples=mean[None], mean=mean, nll=np.full(ws.n_agents, np.nan))


def search_noise(
    ws: WindowSet,
    sigmas_heading: list[float],
    sigmas_speed: list[float],
    n_samples: int = 20,
    seed: int = 0,
    n_last: int = 1,
) -> list[dict]:
    """Grid search of the stochastic CV's noise on ``ws`` (use the validation split only).

    Returns one row per pair, ``{"sigma_heading", "sigma_speed", "mADE", "mFDE", "aADE", "aFDE",
    "joint_mADE", "joint_mFDE"}``; the caller picks the row with the lowest mADE.
    """
    rows = []
    for sh in sigmas_heading:
        for ss in sigmas_speed:
            pred = predict_constant_velocity(ws, n_samples, seed, sh, ss, n_last)
            o = evaluate_predictions(ws, pred)["overall"]
            rows.append(
                {"sigma_heading": float(sh), "sigma_speed": float(ss)}
                | {k: o[k] for k in ("mADE", "mFDE", "aADE", "aFDE", "joint_mADE", "joint_mFDE")}
            )
    return rows
