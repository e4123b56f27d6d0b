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


def sample_paths(
    raw: torch.Tensor,
    n_samples: int,
    generator: torch.Generator | None,
    scale: float = 1.0,
    start: torch.Tensor | None = None,
    normals=None,
) -> torch.Tensor:
    """K sampled paths of A agents: cumulative sums of sampled per-step displacements.

    The same distribution as :func:`sample_displacements` followed by a cumulative sum, in the
    (K, A, T) layout of the live loop and with fewer passes over the K-sized arrays: each step's
    displacement is ``μ + L ε`` with ``L`` the Cholesky factor ``[[σx, 0], [ρσy, σy√(1-ρ²)]]``,
    computed one coordinate plane at a time.

    Args:
        raw: (A, T, 5) raw parameters.
        n_samples: K.
        generator: torch random generator.
        scale: data units per model unit, applied to the paths.
        start: (A, 2) positions the paths start from (default: 0, i.e. relative paths).
        normals: a :class:`~sfem_sumo.rng.NormalStream` to take the standard normals from
            (default: ``torch.randn`` with ``generator``).

    Returns:
        (K, A, T, 2) positions, data units.
    """
    mu, sigma, rho = split_params(raw)  # (A, T, 2), (A, T, 2), (A, T)
    base = mu * scale  # (A, T, 2)
    if start is not None:
        base = base.clone()
        base[:, 0] += start  # the first step starts from ``start``: the cumulative sum carries it
    sx, sy = sigma[..., 0] * scale, sigma[..., 1] * scale  # (A, T)
    K = int(n_samples)
    shape = (2, K, *rho.shape)
    if normals is not None:
        eps = normals.take(shape).to(dtype=mu.dtype, device=mu.device)  # (2, K, A, T)
    else:
        eps = torch.randn(shape, generator=generator, dtype=mu.dtype, device=mu.device)
    # one contiguous plane per coordinate: dx = μx + σx ε0, dy = μy + σy (ρ ε0 + √(1-ρ²) ε1)
    dx = torch.addcmul(base[..., 0], eps[0], sx)  # (K, A, T)
    dy = torch.addcmul(base[..., 1], eps[0], rho * sy)
    dy.addcmul_(eps[1], torch.sqrt(1.0 - rho * rho) * sy)
    out = torch.empty((K, *mu.shape), dtype=mu.dtype, device=mu.device)  # (K, A, T, 2)
    torch.cumsum(dx, dim=2, out=out[..., 0])
    torch.cumsum(dy, dim=2, out=out[..., 1])
    return out
