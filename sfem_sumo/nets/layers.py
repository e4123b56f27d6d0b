"""Building blocks shared by SFEM-GCN and the Social-STGCNN lineage.

Tensors inside the network are ``(B, C, T, N)`` (batch, channels, time, agents) as in
Social-STGCNN, with a float agent mask ``(B, 1, 1, N)``.
"""

from __future__ import annotations

import torch
from torch import nn


class MaskedBatchNorm2d(nn.Module):
    """BatchNorm over (B, T, N) that ignores padded agents.

    Identical to ``nn.BatchNorm2d`` (same parameters, buffers, momentum and eval behaviour) when
    there is no padding. Statistics in training come from the real agents of the whole batch
    (the lineage normalised one scene at a time; batching scenes is our choice, see docs/model.md).
    """

    def __init__(self, channels: int, eps: float = 1e-5, momentum: float = 0.1) -> None:
        super().__init__()
        self.eps, self.momentum = eps, momentum
        self.weight = nn.Parameter(torch.ones(channels))
        self.bias = nn.Parameter(torch.zeros(channels))
        self.register_buffer("running_mean", torch.zeros(channels))
        self.register_buffer("running_var", torch.ones(channels))
        self.register_buffer("num_batches_tracked", torch.tensor(0, dtype=torch.long))

    def forward(self, x: torch.Tensor, mask: torch.Tensor) -> torch.Tensor:
        # x: (B, C, T, N); mask: (B, 1, 1, N) float
        if self.training:
            m = mask.expand(x.shape[0], 1, x.shape[2], x.shape[3])
            count = m.sum().clamp(min=1.0)
            mean = (x * m).sum(dim=(0, 2, 3)) / count  # (C,)
            centred = (x - mean[None, :, None, None]) * m
            var = (centred * centred).sum(dim=(0, 2, 3)) / count  # biased, (C,)
            with torch.no_grad():
                unbiased = var * count / (count - 1).clamp(min=1.0)
                self.running_mean.mul_(1 - self.momentum).add_(self.momentum * mean)
                self.running_var.mul_(1 - self.momentum).add_(self.momentum * unbiased)
                self.num_batches_tracked += 1
        else:
            mean, var = self.running_mean, self.running_var
        inv = (var + self.eps).rsqrt()
        y = (x - mean[None, :, None, None]) * (inv * self.weight)[None, :, None, None]
        return (y + self.bias[None, :, None, None]) * mask


class STGCNBlock(nn.Module):
    """One ST-GCNN layer (Social-STGCNN's ``st_gcn``): graph conv, temporal conv, residual.

    ``out = PReLU( TCN( GCN(x, Â) ) + residual(x) )`` with
    ``GCN(x, Â)[b,c,t,w] = Σ_v (W x)[b,c,t,v] Â[b,t,v,w]`` (1×1 conv then aggregation),
    ``TCN = BN → PReLU → Conv(kernel (k_t, 1)) → BN``, and ``residual`` the identity when the
    channel count is unchanged, else ``Conv 1×1 → BN``.
    """

    def __init__(self, in_channels: int, out_channels: int, temporal_kernel: int = 3) -> None:
        super().__init__()
        if temporal_kernel % 2 != 1:
            raise ValueError("temporal_kernel must be odd")
        self.gcn = nn.Conv2d(in_channels, out_channels, kernel_size=1)
        self.bn1 = MaskedBatchNorm2d(out_channels)
        self.prelu1 = nn.PReLU()
        self.tconv = nn.Conv2d(
            out_channels, out_channels, (temporal_kernel, 1), padding=(temporal_kernel // 2, 0)
        )
        self.bn2 = MaskedBatchNorm2d(out_channels)
        if in_channels == out_channels:
            self.res_conv, self.res_bn = None, None
        else:
            self.res_conv = nn.Conv2d(in_channels, out_channels, kernel_size=1)
            self.res_bn = MaskedBatchNorm2d(out_channels)
        self.prelu_out = nn.PReLU()

    def forward(self, x: torch.Tensor, adj: torch.Tensor, mask: torch.Tensor) -> torch.Tensor:
        # x: (B, C_in, T, N); adj: (B, T, N, N); mask: (B, 1, 1, N)
        res = x if self.res_conv is None else self.res_bn(self.res_conv(x), mask)
        h = torch.einsum("bctv,btvw->bctw", self.gcn(x), adj)  # (B, C_out, T, N)
        h = self.prelu1(self.bn1(h, mask))
        h = self.bn2(self.tconv(h), mask)
        return self.prelu_out(h + res) * mask


class TXPCNN(nn.Module):
    """Time-extrapolator CNN: convolutions with time as channels, T_obs -> T_pred.

    Input ``(B, T_obs, C, N)``; ``n_layers`` convolutions (the first maps T_obs -> T_pred, each
    later one is residual), each followed by PReLU, then an output convolution. Kernels are
    ``(3, agent_kernel)`` over (C, N) as in the lineage (``agent_kernel=3`` reproduces its
    parameter counts; it mixes agents adjacent in index order, so ``agent_kernel=1`` is offered
    for order-independent prediction). Every layer is applied, unlike the lineage's loop that
    skips the last of them. Padded agents are zeroed after each layer, so a padded scene gives
    exactly the result of the scene alone.
    """

    def __init__(self, obs_len: int, pred_len: int, n_layers: int, agent_kernel: int = 3) -> None:
        super().__init__()
        if n_layers < 1:
            raise ValueError("n_layers must be >= 1")
        k = (3, agent_kernel)
        pad = (1, agent_kernel // 2)
        self.convs = nn.ModuleList(
            [nn.Conv2d(obs_len if i == 0 else pred_len, pred_len, k, padding=pad) for i in range(n_layers)]
        )
        self.prelus = nn.ModuleList([nn.PReLU() for _ in range(n_layers)])
        self.out = nn.Conv2d(pred_len, pred_len, k, padding=pad)

    def forward(self, v: torch.Tensor, mask: torch.Tensor) -> torch.Tensor:
        # v: (B, T_obs, C, N); mask: (B, 1, 1, N)
        v = self.prelus[0](self.convs[0](v)) * mask  # (B, T_pred, C, N)
        for conv, prelu in zip(self.convs[1:], self.prelus[1:]):
            v = (prelu(conv(v)) + v) * mask
        return self.out(v) * mask


def check_stack_config(cfg) -> None:
    """Refuse a config whose ST-GCNN/TXP-CNN stack cannot be built (``ValueError``): the fields
    every model of this lineage shares (``n_stgcn``, ``n_txpcnn``, ``kernel_eps``,
    ``coord_scale``, ``txp_agent_kernel``)."""
    if cfg.n_stgcn < 1 or cfg.n_txpcnn < 1:
        raise ValueError("n_stgcn and n_txpcnn must be >= 1")
    if cfg.kernel_eps <= 0 or cfg.coord_scale <= 0:
        raise ValueError("kernel_eps and coord_scale must be positive")
    if cfg.txp_agent_kernel % 2 != 1:
        raise ValueError("txp_agent_kernel must be odd")


def kinematic_prior(
    vel: torch.Tensor,
    class_id: torch.Tensor,
    mean_steps: tuple[int, ...],
    accel_damping: tuple[float, ...],
    accel_lag: int,
    pred_len: int,
) -> torch.Tensor:
    """The class-aware base of the velocity residual: each future step's displacement.

    Per agent of class c: velocity ``v`` = mean of the last ``mean_steps[c]`` observed
    displacements, speed ``s = |v|``, heading ``v / s``; acceleration ``a`` = (speed of the last
    displacement - speed of the one ``accel_lag`` steps before) / ``accel_lag``. Future step
    t = 1..pred_len moves along the heading at ``max(s + accel_damping[c] * a * t, 0)``. With
    ``accel_damping[c] = 0`` this is constant velocity over the last ``mean_steps[c]`` steps.

    Args:
        vel: (A, T_obs, 2) observed displacements (first step 0), any units.
        class_id: (A,) int64 class ids.

    Returns:
        (A, T_pred, 2) displacements, in ``vel``'s units and dtype.
    """
    A = vel.shape[0]
    steps = torch.as_tensor(mean_steps, device=vel.device)[class_id]  # (A,)
    damping = torch.as_tensor(accel_damping, dtype=vel.dtype, device=vel.device)[class_id]  # (A,)
    recent_sums = vel.flip(1).cumsum(1)  # (A, T, 2): sum of the last 1, 2, ... displacements
    v = recent_sums[torch.arange(A, device=vel.device), steps - 1] / steps[:, None].to(vel.dtype)  # (A, 2)
    speed = v.norm(dim=-1)  # (A,)
    heading = v / speed.clamp_min(torch.finfo(vel.dtype).tiny)[:, None]  # (A, 2), 0 where speed is 0
    step_speed = vel.norm(dim=-1)  # (A, T)
    accel = (step_speed[:, -1] - step_speed[:, -1 - accel_lag]) / accel_lag  # (A,)
    t = torch.arange(1, pred_len + 1, dtype=vel.dtype, device=vel.device)  # (T_pred,)
    future_speed = (speed[:, None] + (damping * accel)[:, None] * t).clamp_min(0.0)  # (A, T_pred)
    return future_speed[..., None] * heading[:, None, :]  # (A, T_pred, 2)


def kinematic_base(vel: torch.Tensor, class_id: torch.Tensor, cfg) -> torch.Tensor:
    """The non-learned base of the velocity residual, for an SFEM-GCN config ``cfg``: constant
    velocity over the last ``cfg.residual_steps`` displacements, or, when
    ``cfg.prior_mean_steps`` / ``cfg.prior_accel_damping`` are set, :func:`kinematic_prior`.

    Args:
        vel: (A, T_obs, 2) observed displacements; class_id: (A,).

    Returns:
        (A, T_pred, 2), or (A, 1, 2) for plain constant velocity (broadcast over the steps).
    """
    if cfg.prior_mean_steps is None and cfg.prior_accel_damping is None:
        return residual_velocity(vel, cfg.residual_steps, dim=1)[:, None, :]
    n = cfg.num_classes
    mean_steps = cfg.prior_mean_steps if cfg.prior_mean_steps is not None else (cfg.residual_steps,) * n
    damping = cfg.prior_accel_damping if cfg.prior_accel_damping is not None else (0.0,) * n
    return kinematic_prior(vel, class_id, mean_steps, damping, cfg.prior_accel_lag, cfg.pred_len)


def residual_base(vel: torch.Tensor, class_id: torch.Tensor, cfg, prior_net=None) -> torch.Tensor:
    """What the velocity residual adds back to every future step: :func:`kinematic_base`, corrected
    by the learned prior ``prior_net`` (:class:`~sfem_sumo.nets.prior.LearnedPrior`) when the
    config has one (``cfg.prior_net_hidden``).

    Args:
        vel: (A, T_obs, 2) observed displacements; class_id: (A,).

    Returns:
        (A, T_pred, 2), or (A, 1, 2) for plain constant velocity without a learned prior.
    """
    base = kinematic_base(vel, class_id, cfg)
    if cfg.prior_net_hidden is None:
        return base
    if prior_net is None:
        raise ValueError("this configuration has a learned prior (prior_net_hidden); pass the model's prior_net")
    return prior_net(vel, class_id, base.expand(-1, cfg.pred_len, -1))


def residual_velocity(vel: torch.Tensor, steps: int, dim: int) -> torch.Tensor:
    """The constant velocity of the velocity residual: the mean of the last ``steps`` observed
    displacements along the time axis ``dim`` of ``vel`` (that axis removed)."""
    if steps == 1:
        return vel.select(dim, -1)
    return vel.narrow(dim, vel.shape[dim] - steps, steps).mean(dim)
