"""The training loss's optional mean-path term, by hand, and the training optimiser."""

from __future__ import annotations

import pytest
import torch

from sfem_sumo.data.batching import Batch
from sfem_sumo.errors import UserError
from sfem_sumo.train import TrainConfig, mean_path_ade


def test_mean_path_ade_by_hand():
    """One agent moving +1 in x per step; the model says +2 per step: errors 1, 2, 3 (model
    units = data / scale), mean 2. A padded agent contributes 0."""
    T = 3
    obs = torch.zeros(1, 8, 2, 2)
    fut = torch.zeros(1, T, 2, 2)
    fut[0, :, 0, 0] = torch.arange(1, T + 1, dtype=torch.float32) * 10.0  # data units, scale 10
    raw = torch.zeros(1, T, 2, 5)
    raw[0, :, :, 0] = 2.0  # model units per step
    mask = torch.tensor([[True, False]])
    batch = Batch(obs, fut, torch.zeros(1, 2, dtype=torch.long), mask, torch.zeros(1, 2, dtype=torch.long))
    ade = mean_path_ade(raw, batch, scale=10.0)
    assert ade[0, 0].item() == pytest.approx(2.0, abs=1e-5)
    assert ade[0, 1].item() == 0.0


def test_mean_loss_weight_must_be_finite_and_non_negative():
    for bad in (-1.0, float("nan"), float("inf")):
        with pytest.raises(UserError, match="mean-loss-weight"):
            TrainConfig(mean_loss_weight=bad)


def test_the_foreach_optimiser_updates_as_the_per_parameter_loop():
    """:func:`make_optimizer`'s SGD (foreach, with momentum) gives the same weights, bit for bit,
    as torch's per-parameter SGD after a few steps, and leaves frozen parameters out."""
    from sfem_sumo.train import make_optimizer

    cfg = TrainConfig(momentum=0.9)
    results = []
    for foreach in (True, False):
        torch.manual_seed(0)
        net = torch.nn.Sequential(torch.nn.Linear(6, 5), torch.nn.PReLU(), torch.nn.Linear(5, 2))
        net[2].bias.requires_grad_(False)
        opt = make_optimizer(net, cfg) if foreach else torch.optim.SGD(
            [p for p in net.parameters() if p.requires_grad], lr=cfg.lr, momentum=cfg.momentum, foreach=False)
        x = torch.randn((32, 6), generator=torch.Generator().manual_seed(1))
        for _ in range(4):
            opt.zero_grad(set_to_none=True)
            net(x).pow(2).sum().backward()
            opt.step()
        results.append([p.detach().clone() for p in net.parameters()])
        assert all(p is not net[2].bias for group in opt.param_groups for p in group["params"])
    assert all(torch.equal(a, b) for a, b in zip(*results))
