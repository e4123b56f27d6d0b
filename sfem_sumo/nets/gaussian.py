"""Bivariate Gaussian output head: parameters, negative log-likelihood, sampling.

The network emits 5 raw numbers per agent per future step: ``μx, μy, s_x, s_y, r`` with
``σ = exp(s)`` and ``ρ = tanh(r)`` (Social-STGCNN's parameterisation), describing that step's
displacement. Positions follow by cumulative sum from the last observed position.
"""

from __future__ import annotations

import math

import torch

LOG_SIGMA_BOUND = 10.0  # exp(±10): keeps σ finite whatever the raw output
RHO_BOUND = 0.999


def split_params(raw: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
    """(…, 5) raw outputs -> mean (…, 2), sigma (…, 2), rho (…)."""
    mu = raw[..., 0:2]
    sigma = torch.exp(raw[..., 2:4].clamp(-LOG_SIGMA_BOUND, LOG_SIGMA_BOUND))
    rho = torch.tanh(raw[..., 4]) * RHO_BOUND
    return mu, sigma, rho


def gaussian_nll(raw: torch.Tensor, target: torch.Tensor) -> torch.Tensor:
    """Elementwise NLL of ``target`` (…, 2) under the bivariate Gaussian ``raw`` (…, 5). Returns (…)."""
    mu, sigma, rho = split_params(raw)
    d = (target - mu) / sigma  # (…, 2)
    one_minus = 1.0 - rho * rho
    z = d[..., 0] ** 2 + d[..., 1] ** 2 - 2.0 * rho * d[..., 0] * d[..., 1]
    return (
        math.log(2.0 * math.pi)
        + torch.log(sigma[..., 0])
        + torch.log(sigma[..., 1])
        + 0.5 * torch.log(one_minus)
        + z / (2.0 * one_minus)
    )


def sample_displacements(raw: torch.Tensor, n_samples: int, generator: torch.Generator | None) -> torch.Tensor:
    """K samples of each step's displacement. raw (B, T, N, 5) -> (K, B, T, N, 2)."""
    mu, sigma, rho = split_params(raw)
    eps = torch.randn((n_samples, *mu.shape), generator=generator, dtype=mu.dtype, device=mu.device)
    dx = mu[..., 0] + sigma[..., 0] * eps[..., 0]
    dy = mu[..., 1] + sigma[..., 1] * (rho * eps[..., 0] + torch.sqrt(1.0 - rho * rho) * eps[..., 1])
    return torch.stack((dx, dy), dim=-1)
