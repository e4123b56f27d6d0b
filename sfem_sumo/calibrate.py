"""Fit a checkpoint's radial sampling calibration (the ``calibrated`` scheme) on trajectory windows.

:func:`true_radii` runs the model over every window and measures, per agent and future step,
the true future's normalised radius under the model's path distribution (the distance from the
mean path in units of the position covariance, :func:`~sfem_sumo.nets.calibration.normalised_radii`);
:func:`fit_calibration` turns them into a :class:`~sfem_sumo.nets.calibration.RadialCalibration`.
Fit on the checkpoint's **training** split: val stays free for choosing, test for reporting.
"""

from __future__ import annotations

import numpy as np
import torch

from sfem_sumo.data.batching import bucketed_batches, collate_windows
from sfem_sumo.data.windows import WindowSet
from sfem_sumo.nets.calibration import RadialCalibration, normalised_radii
from sfem_sumo.nets.gaussian import path_factors, split_params
from sfem_sumo.predict import predict_batch


def true_radii(
    model: torch.nn.Module, ws: WindowSet, batch_size: int = 1024, device: str | torch.device = "cpu"
) -> np.ndarray:
    """(A, T_pred) normalised radius of each agent's true future, in ``ws``'s flat agent order."""
    model.eval()
    scale = float(model.cfg.coord_scale)
    out = np.zeros((ws.n_agents, ws.config.pred_len), dtype=np.float64)
    with torch.no_grad():
        for idx in bucketed_batches(ws.window_sizes, batch_size):
            batch = collate_windows(ws, idx).to(device)
            pred = predict_batch(model, batch, 0)  # mean (B, T, N, 2) data units, raw (B, T, N, 5)
            _, sigma, rho = split_params(pred.raw)
            offset = ((batch.fut - pred.mean) / scale).transpose(1, 2)  # (B, N, T, 2) model units
            f11, f21, f22 = path_factors(sigma.transpose(1, 2), rho.transpose(1, 2), "correlated")  # (B, N, T)
            r = normalised_radii(offset.double(), f11.double(), f21.double(), f22.double())  # (B, N, T)
            m = batch.mask.cpu().numpy()
            out[batch.agent_index.cpu().numpy()[m]] = r.cpu().numpy()[m]
    return out


def fit_calibration(
    model: torch.nn.Module, ws: WindowSet, batch_size: int = 1024, device: str | torch.device = "cpu"
) -> RadialCalibration:
    """The radial calibration of ``model`` on the windows ``ws`` (per class where there are enough agents)."""
    return RadialCalibration.fit(true_radii(model, ws, batch_size, device), ws.class_id)
