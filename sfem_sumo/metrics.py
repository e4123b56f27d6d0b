"""Batched, masked displacement metrics: ADE/FDE, best-of-K per agent and per scene, per class.

Definitions (all in data units; pixels for SDD):

- ``ADE_k(a)`` = mean over future steps of the Euclidean error of sample k for agent a;
  ``FDE_k(a)`` = error at the last step.
- ``mADE``/``mFDE`` (the paper's protocol): per agent, the best of K samples, chosen separately
  for ADE and FDE; averaged over agents.
- ``aADE``/``aFDE``: per agent, the mean over the K samples; averaged over agents.
- ``joint_mADE``/``joint_mFDE``: one sample index per *scene* (window): the k minimising the
  scene's mean ADE (resp. FDE); then averaged over agents.
- ``ADE``/``FDE``: error of the predicted mean trajectory.
- ``ES``: the energy score of the K samples, ``mean_k |s_k − y| − ½ mean_{k≠l} |s_k − s_l|`` per
  future step, averaged over the steps (lower is better). Unlike aADE (minimised by putting
  every sample on the median) and mADE (rewarded by spreading them), it is a *proper* scoring
  rule: its expectation is lowest when the samples come from the true distribution. NaN for K < 2.
  The pair term's K(K−1) divisor is unbiased only for **independent** samples: stratified ones
  (the ``sobol`` and ``calibrated`` schemes) lie farther apart than independent draws and give
  a score about 4 % too low (a 2-D normal, K = 20: 0.851 against the true 0.886). So
  :func:`sfem_sumo.evaluate.evaluate_model` scores ES on independent draws from the same
  predictive distribution for those schemes (``independent_draws`` of the samplers).

Everything is computed on whole arrays: no Python loop over agents or windows. The energy
score's K(K−1)/2 sample pairs run in a compiled kernel (numba), one agent at a time; the numpy
version stays as its reference (``energy_scores(..., compiled=False)``).
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from sfem_sumo.classes import CLASS_NAMES

METRIC_KEYS = ("mADE", "mFDE", "aADE", "aFDE", "joint_mADE", "joint_mFDE", "ADE", "FDE", "NLL", "ES")


def sample_errors(samples: np.ndarray, truth: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Per-sample ADE and FDE. samples (K, A, T, 2), truth (A, T, 2) -> (K, A), (K, A)."""
    err = np.sqrt(((samples - truth[None]) ** 2).sum(-1))  # (K, A, T)
    return err.mean(-1), err[..., -1]


@njit(cache=True, nogil=True, error_model="numpy")
def _energy_scores_kernel(samples, truth, out):
    """:func:`energy_scores` into ``out`` (A,), sums in float64. samples (K, A, T, 2), truth (A, T, 2)."""
    K, A, T, _ = samples.shape
    n_pairs = K * (K - 1) / 2.0
    xs = np.empty(K)
    ys = np.empty(K)
    for a in range(A):
        total = 0.0
        for t in range(T):
            for k in range(K):
                xs[k] = samples[k, a, t, 0]
                ys[k] = samples[k, a, t, 1]
            to_truth = 0.0
            between = 0.0
            for k in range(K):
                to_truth += math.sqrt((xs[k] - truth[a, t, 0]) ** 2 + (ys[k] - truth[a, t, 1]) ** 2)
                for m in range(k + 1, K):
                    between += math.sqrt((xs[k] - xs[m]) ** 2 + (ys[k] - ys[m]) ** 2)
            total += to_truth / K - 0.5 * between / n_pairs
        out[a] = total / T


def energy_scores(samples: np.ndarray, truth: np.ndarray, chunk: int = 2048, compiled: bool = True) -> np.ndarray:
    """Energy score per agent, averaged over steps. samples (K, A, T, 2), truth (A, T, 2) -> (A,).

    ``mean_k |s_k − y| − ½ · 2/(K(K−1)) Σ_{k<l} |s_k − s_l|`` at each step; NaN when K < 2.
    ``compiled``: the numba kernel (float64 sums); else numpy on ``chunk`` agents at a time (the
    reference)."""
    K, A = samples.shape[:2]
    if K < 2:
        return np.full(A, np.nan)
    if compiled:
        out = np.empty(A, dtype=np.float64)
        _energy_scores_kernel(np.ascontiguousarray(samples), np.ascontiguousarray(truth, dtype=np.float64), out)
        return out
    first, second = np.triu_indices(K, 1)  # the K(K-1)/2 pairs
    out = np.empty(A, dtype=np.float64)
    for a in range(0, A, chunk):  # bounded memory: (pairs, chunk, T) at a time
        s, y = samples[:, a : a + chunk], truth[a : a + chunk]
        to_truth = np.sqrt(((s - y[None]) ** 2).sum(-1)).mean(0)  # (a, T)
        between = np.sqrt(((s[first] - s[second]) ** 2).sum(-1)).mean(0)  # (a, T) mean over pairs k < l
        out[a : a + chunk] = (to_truth - 0.5 * between).mean(-1)
    return out


def joint_best(errors: np.ndarray, window_of_agent: np.ndarray, n_windows: int) -> np.ndarray:
    """Per agent, the error of the sample that is best for its whole window.

    errors (K, A), window_of_agent (A,) in [0, n_windows) -> (A,).
    """
    K = errors.shape[0]
    scene_sum = np.zeros((K, n_windows))
    np.add.at(scene_sum, (slice(None), window_of_agent), errors)  # (K, W) sum over agents
    best_k = scene_sum.argmin(0)  # (W,) — the mean's argmin equals the sum's
    return errors[best_k[window_of_agent], np.arange(errors.shape[1])]


def agent_metrics(
    samples: np.ndarray,
    mean_pred: np.ndarray,
    truth: np.ndarray,
    window_of_agent: np.ndarray,
    nll: np.ndarray | None = None,
    keys: tuple[str, ...] = METRIC_KEYS,
) -> dict[str, np.ndarray]:
    """Per-agent values of the metric ``keys`` (default: every key of :data:`METRIC_KEYS`).

    Args:
        samples: (K, A, T, 2) sampled future positions.
        mean_pred: (A, T, 2) mean prediction.
        truth: (A, T, 2) true future.
        window_of_agent: (A,) window index (scene) of each agent.
        nll: (A,) mean NLL per agent (model units), or ``None`` (then NaN).
        keys: the metrics to compute, in :data:`METRIC_KEYS`'s order in the result; the others
            are not computed (training's validation needs five of them, and the energy score
            costs more than all the rest together).

    Returns:
        dict key -> (A,) array.
    """
    wanted = set(keys)
    unknown = wanted - set(METRIC_KEYS)
    if unknown:
        raise ValueError(f"unknown metric keys {sorted(unknown)}; known: {', '.join(METRIC_KEYS)}")
    out: dict[str, np.ndarray] = {}
    if {"mADE", "mFDE", "aADE", "aFDE", "joint_mADE", "joint_mFDE"} & wanted:
        ade_k, fde_k = sample_errors(samples, truth)  # (K, A) each
        out |= {"mADE": ade_k.min(0), "mFDE": fde_k.min(0), "aADE": ade_k.mean(0), "aFDE": fde_k.mean(0)}
        if {"joint_mADE", "joint_mFDE"} & wanted:
            _, dense_w = np.unique(np.asarray(window_of_agent), return_inverse=True)
            n_w = int(dense_w.max()) + 1 if len(dense_w) else 0
            out |= {"joint_mADE": joint_best(ade_k, dense_w, n_w), "joint_mFDE": joint_best(fde_k, dense_w, n_w)}
    if {"ADE", "FDE"} & wanted:
        mean_err = np.sqrt(((mean_pred - truth) ** 2).sum(-1))  # (A, T)
        out |= {"ADE": mean_err.mean(-1), "FDE": mean_err[:, -1]}
    if "NLL" in wanted:
        out["NLL"] = np.full(truth.shape[0], np.nan) if nll is None else np.asarray(nll, dtype=np.float64)
    if "ES" in wanted:
        out["ES"] = energy_scores(samples, truth)
    return {k: out[k] for k in METRIC_KEYS if k in wanted}


def summarise(per_agent: dict[str, np.ndarray], class_id: np.ndarray) -> dict:
    """Means over agents, overall and per class: ``{"overall": {...}, "per_class": {name: {...}}}``.

    Classes without agents are left out of ``per_class``; ``n_agents`` is given for each block.
    """
    class_id = np.asarray(class_id)
    out = {"overall": {k: float(np.mean(v)) for k, v in per_agent.items()}, "per_class": {}}
    out["overall"]["n_agents"] = int(len(class_id))
    for cid, name in enumerate(CLASS_NAMES):
        sel = class_id == cid
        if sel.any():
            block = {k: float(np.mean(v[sel])) for k, v in per_agent.items()}
            block["n_agents"] = int(sel.sum())
            out["per_class"][name] = block
    return out


def mean_and_spread(runs: list[dict]) -> dict:
    """Combine summaries of several evaluation seeds: each metric -> ``{"mean", "std", "values"}``."""

    def combine(blocks: list[dict]) -> dict:
        res = {}
        for key in blocks[0]:
            vals = [b[key] for b in blocks]
            if key == "n_agents":
                res[key] = vals[0]
                continue
            arr = np.asarray(vals, dtype=np.float64)
            res[key] = {
                "mean": float(arr.mean()),
                "std": float(arr.std(ddof=1)) if len(arr) > 1 else 0.0,
                "values": [float(v) for v in arr],
            }
        return res

    out = {"overall": combine([r["overall"] for r in runs]), "per_class": {}}
    for name in runs[0]["per_class"]:
        out["per_class"][name] = combine([r["per_class"][name] for r in runs])
    return out
