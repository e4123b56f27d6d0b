"""Data set + model -> predictions in flat agent order -> metric tables.

:func:`predict_windows` runs the model over all windows in size-bucketed batches and scatters the
results back to the window set's flat agent order, so metrics are computed on whole arrays.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import torch

from sfem_sumo.data.batching import bucketed_batches, collate_windows
from sfem_sumo.data.windows import WindowSet
from sfem_sumo.metrics import METRIC_KEYS, agent_metrics, mean_and_spread, summarise
from sfem_sumo.nets.gaussian import DEFAULT_SAMPLING, QUASI_RANDOM
from sfem_sumo.predict import batch_nll, predict_batch

MAX_PAIRS_PER_WINDOW = 128 * 128
"""Padded agent pairs per window of a full batch: a batch of windows larger than 128 agents is
cut shorter (the SDD splits' windows stay below it, so their batches are unchanged)."""


@dataclass(frozen=True)
class WindowPredictions:
    """Predictions for every agent-window of a :class:`WindowSet` (A agents, data units).

    Attributes:
        samples: (K, A, T_pred, 2); mean: (A, T_pred, 2); nll: (A,) mean NLL per agent.
    """

    samples: np.ndarray
    mean: np.ndarray
    nll: np.ndarray


def predict_windows(
    model: torch.nn.Module,
    ws: WindowSet,
    n_samples: int,
    seed: int,
    batch_size: int = 1024,
    device: str | torch.device = "cpu",
    sampling: str = DEFAULT_SAMPLING,
    calibration=None,
    independent_draws: bool = False,
) -> WindowPredictions:
    """Predict every window of ``ws``; seeded so the same call gives the same samples.

    ``sampling``: one of :data:`sfem_sumo.nets.gaussian.SAMPLING_SCHEMES` (``calibrated`` needs
    the checkpoint's ``calibration``). Batches hold at most
    ``batch_size`` windows and at most :data:`MAX_PAIRS_PER_WINDOW` ``* batch_size`` padded agent
    pairs, so large scenes (hundreds of agents) are predicted in shorter batches."""
    model.eval()
    T = ws.config.pred_len
    A = ws.n_agents
    samples = np.zeros((n_samples, A, T, 2), dtype=np.float32)
    mean = np.zeros((A, T, 2), dtype=np.float32)
    nll = np.zeros(A, dtype=np.float64)
    gen = torch.Generator(device=device)
    gen.manual_seed(seed)
    scale = model.cfg.coord_scale
    for idx in bucketed_batches(ws.window_sizes, batch_size, max_pairs=batch_size * MAX_PAIRS_PER_WINDOW):
        batch = collate_windows(ws, idx).to(device)
        pred = predict_batch(model, batch, n_samples, gen, sampling, calibration, independent_draws)
        m = batch.mask.cpu().numpy()  # (B, N)
        flat = batch.agent_index.cpu().numpy()[m]  # (a,)
        mean[flat] = pred.mean.permute(0, 2, 1, 3).cpu().numpy()[m]
        if n_samples:
            samples[:, flat] = pred.samples.permute(0, 1, 3, 2, 4).cpu().numpy()[:, m]
        nll[flat] = batch_nll(pred.raw, batch, scale).cpu().numpy()[m]
    return WindowPredictions(samples=samples, mean=mean, nll=nll)


def evaluate_predictions(ws: WindowSet, pred: WindowPredictions, keys: tuple[str, ...] = METRIC_KEYS,
                         es_pred: WindowPredictions | None = None) -> dict:
    """Metric summary (overall and per class) of one set of predictions: the metric ``keys``
    (default all, :data:`~sfem_sumo.metrics.METRIC_KEYS`). ``es_pred``: independent draws from
    the same predictive distribution, on which the energy score is computed instead (its pair
    term is unbiased only for independent samples; the quasi-random schemes' are stratified)."""
    truth = ws.traj[:, ws.config.obs_len :]
    per_agent = agent_metrics(pred.samples, pred.mean, truth, ws.agent_window, pred.nll, keys)
    if es_pred is not None and "ES" in per_agent:
        from sfem_sumo.metrics import energy_scores

        per_agent["ES"] = energy_scores(es_pred.samples, truth)
    return summarise(per_agent, ws.class_id)


def evaluate_model(
    model: torch.nn.Module,
    ws: WindowSet,
    n_samples: int = 20,
    seeds: int = 5,
    batch_size: int = 1024,
    device: str | torch.device = "cpu",
    sampling: str = DEFAULT_SAMPLING,
    calibration=None,
) -> tuple[dict, WindowPredictions]:
    """Metrics over ``seeds`` evaluation seeds (0..seeds-1) as mean and spread.

    Returns the combined summary and the predictions of the first seed.
    """
    runs, first = [], None
    for seed in range(seeds):
        pred = predict_windows(model, ws, n_samples, seed, batch_size, device, sampling, calibration)
        es_pred = None
        if sampling in QUASI_RANDOM and n_samples > 1:  # the energy score on independent draws
            es_pred = predict_windows(model, ws, n_samples, seed, batch_size, device, sampling, calibration,
                                      independent_draws=True)
        runs.append(evaluate_predictions(ws, pred, es_pred=es_pred))
        if first is None:
            first = pred
    return mean_and_spread(runs), first
