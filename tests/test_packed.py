"""The packed forward pass (``SFEMGCN.forward``) against the padded reference (``forward_padded``):
outputs, training loss, gradients and batch-norm running statistics, for every ablation switch,
agent kernel width, radius and the velocity residual, on random padded scenes."""

from __future__ import annotations

import copy

import numpy as np
import pytest
import torch

from sfem_sumo.data.batching import Batch
from sfem_sumo.nets.packed import PackedScenes, _banded
from sfem_sumo.nets.sfem_gcn import SFEMGCN, SFEMGCNConfig
from sfem_sumo.predict import batch_nll

CONFIGS = {
    "paper": SFEMGCNConfig(),
    "w/o PG": SFEMGCNConfig(use_position_graph=False),
    "w/o VG": SFEMGCNConfig(use_velocity_graph=False),
    "w/o SG": SFEMGCNConfig(use_semantic_graph=False),
    "agent kernel 1, residual, radius": SFEMGCNConfig(txp_agent_kernel=1, velocity_residual=True, interaction_radius=12.0),
    "agent kernel 1, residual over 4 steps": SFEMGCNConfig(txp_agent_kernel=1, velocity_residual=True, residual_steps=4),
    "agent kernel 1, kinematic prior": SFEMGCNConfig(
        txp_agent_kernel=1, velocity_residual=True, prior_mean_steps=(4, 1, 2, 1, 1, 1),
        prior_accel_damping=(0.0, 0.5, 0.5, 0.75, 1.0, 0.0), prior_accel_lag=3),
    "agent kernel 1, learned prior": SFEMGCNConfig(
        txp_agent_kernel=1, velocity_residual=True, prior_mean_steps=(4, 1, 2, 1, 1, 1),
        prior_accel_damping=(0.0, 0.5, 0.5, 0.75, 1.0, 0.0), prior_net_hidden=8, prior_net_layers=2),
    "agent kernel 1, learned prior, mean from the prior": SFEMGCNConfig(
        txp_agent_kernel=1, velocity_residual=True, prior_net_hidden=8, prior_net_layers=1, graph_mean=False),
    "agent kernel 5, 3 TXP layers, temporal 5": SFEMGCNConfig(txp_agent_kernel=5, n_txpcnn=3, temporal_kernel=5),
}


def random_batch(B: int = 6, N: int = 9, seed: int = 0, prefix_mask: bool = False) -> Batch:
    """Random walks in pixels-like units with padding (prefix or scattered), a coincident pair
    and an agent standing still, so the kernels' 0 and eps branches are exercised."""
    g = torch.Generator().manual_seed(seed)
    full = (torch.randn((B, 20, N, 2), generator=g) * 4).cumsum(1) + torch.rand((B, 1, N, 2), generator=g) * 80
    full[0, :, 1] = full[0, :, 2]  # two agents at the same place
    full[-1, :, 3] = full[-1, :1, 3]  # an agent that never moves
    if prefix_mask:
        sizes = torch.randint(2, N + 1, (B,), generator=g)
        mask = torch.arange(N)[None] < sizes[:, None]
    else:
        mask = torch.rand((B, N), generator=g) > 0.3
        mask[:, :2] = True
    full = full * mask[:, None, :, None]
    return Batch(
        obs=full[:, :8].contiguous(),
        fut=full[:, 8:].contiguous(),
        class_id=torch.randint(0, 6, (B, N), generator=g) * mask,
        mask=mask,
        agent_index=torch.full((B, N), -1),
    )


def test_banded_matrix_against_a_loop_oracle():
    """``M[(i, o), (j, c)] = W[o, c, j − i + k//2]`` inside the band, 0 outside (zero padding),
    and its gradient sums each weight over the places it appears."""
    W = torch.arange(2 * 3 * 3, dtype=torch.float64).reshape(2, 3, 3).requires_grad_()  # (C_out, C_in, k)
    n = 4
    M = _banded(W, n)
    assert M.shape == (n * 2, n * 3)
    for i in range(n):
        for o in range(2):
            for j in range(n):
                for c in range(3):
                    tap = j - i + 1
                    want = W[o, c, tap].item() if 0 <= tap < 3 else 0.0
                    assert M[i * 2 + o, j * 3 + c].item() == want
    M.sum().backward()
    # tap 1 (the centre) appears at every i, taps 0 and 2 at n − 1 of them
    assert torch.equal(W.grad[..., 1], torch.full((2, 3), float(n), dtype=torch.float64))
    assert torch.equal(W.grad[..., 0], torch.full((2, 3), float(n - 1), dtype=torch.float64))
    assert torch.equal(W.grad[..., 2], torch.full((2, 3), float(n - 1), dtype=torch.float64))


def test_packed_neighbours_stay_inside_their_scene():
    mask = torch.tensor([[True, False, True, True], [True, True, False, False]])
    scenes = PackedScenes(mask, half_width=1)
    # packed order: (0,0) (0,2) (0,3) (1,0) (1,1); A = 5 is the zero row
    assert scenes.flat.tolist() == [0, 2, 3, 4, 5]
    assert scenes.neighbour[0].tolist() == [5, 5, 1, 5, 3]  # slot - 1: padding at (0,1) reads zero
    assert scenes.neighbour[2].tolist() == [5, 2, 5, 4, 5]  # slot + 1: never into the next scene
    assert scenes.neighbours_adjacent  # one slot away is one packed row away
    assert scenes.neighbour_exists[0, :, 0].tolist() == [0.0, 0.0, 1.0, 0.0, 1.0]
    # two slots away across the padding at (0, 1): (0, 0) -> (0, 2) is packed row 1, not 2
    assert not PackedScenes(mask, half_width=2).neighbours_adjacent
    assert PackedScenes(torch.tensor([[True, True, True, False]]), half_width=2).neighbours_adjacent


@pytest.mark.parametrize("name", list(CONFIGS))
@pytest.mark.parametrize("prefix_mask", [False, True])
def test_packed_equals_padded_in_training(name: str, prefix_mask: bool):
    """In float64, so that the comparison checks the maths and not float32 rounding (which batch
    norm over a few dozen agents amplifies to ~1e-3 relative in some gradients)."""
    torch.manual_seed(3)
    cfg = CONFIGS[name]
    packed = SFEMGCN(cfg).double().train()
    with torch.no_grad():  # a velocity-residual model starts with a silent output layer
        packed.txp.out.reset_parameters()
        if packed.prior_net is not None:
            packed.prior_net.out.reset_parameters()
    padded = copy.deepcopy(packed)
    b = random_batch(prefix_mask=prefix_mask)
    batch = Batch(b.obs.double(), b.fut.double(), b.class_id, b.mask, b.agent_index)
    losses = []
    for fwd in (packed.forward, padded.forward_padded):
        raw = fwd(batch.obs, batch.class_id, batch.mask)  # (B, T_pred, N, 5)
        loss = batch_nll(raw, batch, cfg.coord_scale).sum() / batch.mask.sum()
        loss.backward()
        losses.append((raw, loss))
    (raw_a, loss_a), (raw_b, loss_b) = losses
    assert torch.allclose(raw_a, raw_b * batch.mask[:, None, :, None], atol=1e-10, rtol=1e-9)
    assert torch.allclose(loss_a, loss_b, atol=1e-10, rtol=1e-10)
    for (pname, pa), pb in zip(packed.named_parameters(), padded.parameters()):
        assert torch.allclose(pa.grad, pb.grad, atol=1e-6, rtol=1e-7), pname  # a bias before a batch norm: 0 up to roundoff
    for (bname, ba), bb in zip(packed.named_buffers(), padded.buffers()):
        assert torch.allclose(ba.double(), bb.double(), atol=1e-10, rtol=1e-9), bname


@pytest.mark.parametrize("name", ["paper", "agent kernel 1, residual, radius"])
def test_packed_equals_padded_in_eval_after_a_training_step(name: str):
    torch.manual_seed(4)
    cfg = CONFIGS[name]
    model = SFEMGCN(cfg)
    with torch.no_grad():
        model.txp.out.reset_parameters()
    opt = torch.optim.SGD(model.parameters(), lr=0.01)
    batch = random_batch(seed=1)
    model.train()
    loss = batch_nll(model(batch.obs, batch.class_id, batch.mask), batch, cfg.coord_scale).sum() / batch.mask.sum()
    loss.backward()
    opt.step()
    model.eval()
    other = random_batch(B=4, N=11, seed=2)
    with torch.no_grad():
        a = model(other.obs, other.class_id, other.mask)
        b = model.forward_padded(other.obs, other.class_id, other.mask)
    assert torch.isfinite(a).all()
    assert torch.allclose(a, b * other.mask[:, None, :, None], atol=2e-5, rtol=1e-5)


def test_packed_agent_kernel_3_depends_on_agent_order_and_kernel_1_does_not():
    """The padded reference's order dependence is reproduced exactly, not smoothed over."""
    torch.manual_seed(5)
    batch = random_batch(B=1, N=6, prefix_mask=True)
    batch = Batch(batch.obs, batch.fut, batch.class_id, torch.ones_like(batch.mask), batch.agent_index)
    perm = torch.tensor([3, 0, 5, 1, 4, 2])
    for k, order_free in ((3, False), (1, True)):
        model = SFEMGCN(SFEMGCNConfig(txp_agent_kernel=k)).eval()
        with torch.no_grad():
            a = model(batch.obs, batch.class_id, batch.mask)[:, :, perm]
            b = model(batch.obs[:, :, perm], batch.class_id[:, perm], batch.mask[:, perm])
        assert torch.allclose(a, b, atol=1e-5) == order_free


@pytest.mark.parametrize("name", ["paper", "agent kernel 1, residual, radius", "agent kernel 1, residual over 4 steps", "w/o PG",
                                  "agent kernel 1, learned prior", "agent kernel 1, learned prior, mean from the prior"])
@pytest.mark.parametrize("mean_loss_weight", [0.0, 0.5])
def test_training_step_on_a_prepared_batch_equals_the_padded_loss(name: str, mean_loss_weight: float):
    """The training step's loss on a prepared batch (packed NLL and mean-path ADE, see
    ``sfem_sumo.train.step_loss``) and its gradients equal the padded pass's (float64)."""
    from sfem_sumo.train import TrainConfig, mean_path_ade, step_loss

    torch.manual_seed(6)
    cfg = CONFIGS[name]
    model = SFEMGCN(cfg).double().train()
    with torch.no_grad():
        model.txp.out.reset_parameters()
        if model.prior_net is not None:
            model.prior_net.out.reset_parameters()
    padded = copy.deepcopy(model)
    b = random_batch(seed=3)
    batch = Batch(b.obs.double(), b.fut.double(), b.class_id, b.mask, b.agent_index)
    prep = model.prepare(batch.obs, batch.class_id, batch.mask, batch.fut).to("cpu")
    loss_a, n = step_loss(model, prep, TrainConfig(mean_loss_weight=mean_loss_weight))
    loss_a.backward()
    raw = padded.forward_padded(batch.obs, batch.class_id, batch.mask)
    m = batch.mask.sum()
    loss_b = batch_nll(raw, batch, cfg.coord_scale).sum() / m
    loss_b = loss_b + mean_loss_weight * mean_path_ade(raw, batch, cfg.coord_scale).sum() / m
    loss_b.backward()
    assert n == int(m)
    assert torch.allclose(loss_a, loss_b, atol=1e-10, rtol=1e-10)
    for (pname, pa), pb in zip(model.named_parameters(), padded.parameters()):
        assert torch.allclose(pa.grad, pb.grad, atol=1e-6, rtol=1e-7), pname


def test_pinned_batches_cover_every_window_once_and_epochs_reorder_them():
    from sfem_sumo.data.batching import epoch_order, pinned_batches

    sizes = np.random.default_rng(0).integers(2, 30, 1000)
    batches = pinned_batches(sizes, 128, seed=4)
    assert sorted(np.concatenate(batches).tolist()) == list(range(1000))
    assert all(sizes[a].max() <= sizes[b].min() for a, b in zip(batches, batches[1:]))  # size buckets
    assert all(np.array_equal(x, y) for x, y in zip(batches, pinned_batches(sizes, 128, seed=4)))
    assert np.array_equal(epoch_order(8, 4, 3), epoch_order(8, 4, 3))
    assert not np.array_equal(epoch_order(8, 4, 3), epoch_order(8, 4, 2))
