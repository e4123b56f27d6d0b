"""From observed positions to predicted futures, in data units.

:func:`predict_batch` is the single place that turns the network's Gaussian displacement
parameters into positions (mean and K samples); training's validation, ``evaluate`` and the SUMO
loop all use it.
"""

from __future__ import annotations

from dataclasses import dataclass

import torch

from sfem_sumo.data.batching import Batch
from sfem_sumo.nets.gaussian import gaussian_nll, sample_displacements


@dataclass(frozen=True)
class Prediction:
    """Predicted futures of a padded batch, data units.

    Attributes:
        mean: (B, T_pred, N, 2) positions of the mean displacements, accumulated.
        samples: (K, B, T_pred, N, 2) sampled positions (K may be 0).
        raw: (B, T_pred, N, 5) the network's raw Gaussian parameters (model units).
    """

    mean: torch.Tensor
    samples: torch.Tensor
    raw: torch.Tensor


def predict_batch(
    model: torch.nn.Module, batch: Batch, n_samples: int, generator: torch.Generator | None = None
) -> Prediction:
    """Run the model on a batch (no grad) and integrate displacements from the last observation."""
    scale = model.cfg.coord_scale
    with torch.no_grad():
        raw = model(batch.obs, batch.class_id, batch.mask)  # (B, T, N, 5)
        last = batch.obs[:, -1:]  # (B, 1, N, 2)
        mean = last + torch.cumsum(raw[..., :2], dim=1) * scale
        if n_samples > 0:
            disp = sample_displacements(raw, n_samples, generator)  # (K, B, T, N, 2)
            samples = last[None] + torch.cumsum(disp, dim=2) * scale
        else:
            samples = mean.new_zeros((0, *mean.shape))
    return Prediction(mean=mean, samples=samples, raw=raw)


def future_displacements(batch: Batch, scale: float) -> torch.Tensor:
    """(B, T_pred, N, 2) true per-step future displacements in model units (the NLL's target)."""
    full = torch.cat([batch.obs[:, -1:], batch.fut], dim=1)
    return (full[:, 1:] - full[:, :-1]) / scale


def batch_nll(raw: torch.Tensor, batch: Batch, scale: float) -> torch.Tensor:
    """(B, N) mean NLL over future steps per agent (0 at padding)."""
    nll = gaussian_nll(raw, future_displacements(batch, scale))  # (B, T, N)
    return nll.mean(1) * batch.mask
