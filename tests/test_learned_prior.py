"""The learned prior (sfem_sumo.nets.prior) and its fitting stage (sfem_sumo.train_prior)."""

from __future__ import annotations

import math

import numpy as np
import pytest
import torch

from sfem_sumo.data.windows import WindowConfig, WindowSet
from sfem_sumo.nets.layers import kinematic_base
from sfem_sumo.nets.prior import LearnedPrior, heading_frame
from sfem_sumo.nets.sfem_gcn import SFEMGCN, SFEMGCNConfig, count_parameters
from sfem_sumo.train_prior import fit_learned_prior, path_ade, prior_inputs


def _rotation(angle: float) -> torch.Tensor:
    c, s = math.cos(angle), math.sin(angle)
    return torch.tensor([[c, -s], [s, c]], dtype=torch.float64)


def _random_prior(seed: int = 0) -> LearnedPrior:
    torch.manual_seed(seed)
    prior = LearnedPrior(8, 12, 6, hidden=16, layers=2).double()
    prior.out.reset_parameters()  # it starts at zero otherwise
    return prior


def test_heading_frame_hand_cases():
    vel = torch.zeros(3, 8, 2, dtype=torch.float64)
    vel[0, -2:] = torch.tensor([0.0, 2.0])  # heading north
    vel[1, -2:] = torch.tensor([-1.0, 0.0])  # heading west
    R = heading_frame(vel)  # rows: forward, left
    assert torch.allclose(R[0], torch.tensor([[0.0, 1.0], [-1.0, 0.0]], dtype=torch.float64))
    assert torch.allclose(R[1], torch.tensor([[-1.0, 0.0], [0.0, -1.0]], dtype=torch.float64))
    assert torch.equal(R[2], torch.eye(2, dtype=torch.float64))  # standing: the world axes


def test_untrained_prior_is_exactly_its_base():
    torch.manual_seed(1)
    prior = LearnedPrior(8, 12, 6, hidden=8)
    vel = torch.randn(30, 8, 2)
    cls = torch.randint(0, 6, (30,))
    base = torch.randn(30, 12, 2)
    assert torch.equal(prior(vel, cls, base), base)


def test_rotating_the_agent_rotates_the_prediction():
    """The prior works in the agent's own frame: a rotated history gives the rotated output."""
    prior = _random_prior()
    g = torch.Generator().manual_seed(2)
    vel = torch.randn(20, 8, 2, generator=g, dtype=torch.float64) + torch.tensor([1.0, 0.5], dtype=torch.float64)
    cls = torch.randint(0, 6, (20,), generator=g)
    base = torch.randn(20, 12, 2, generator=g, dtype=torch.float64)
    out = prior(vel, cls, base)
    for angle in (0.3, 2.0, -1.2):
        Q = _rotation(angle)
        rot = prior(vel @ Q.T, cls, base @ Q.T)
        assert torch.allclose(rot, out @ Q.T, atol=1e-10)
    assert not torch.allclose(out, base)  # the correction is not zero: the test sees it


def test_prior_changes_the_parameter_count_and_the_model_still_starts_at_its_base():
    plain = SFEMGCN(SFEMGCNConfig(txp_agent_kernel=1, velocity_residual=True))
    with_prior = SFEMGCN(SFEMGCNConfig(txp_agent_kernel=1, velocity_residual=True, prior_net_hidden=16, prior_net_layers=1))
    n_in = 3 * 7 + 2 * 3 + 6
    assert count_parameters(with_prior) - count_parameters(plain) == (n_in * 16 + 16) + (16 * 24 + 24)
    obs = torch.randn(2, 8, 5, 2).cumsum(1) * 3
    cls = torch.randint(0, 6, (2, 5))
    mask = torch.ones(2, 5, dtype=torch.bool)
    with torch.no_grad():
        a, b = plain.eval()(obs, cls, mask), with_prior.eval()(obs, cls, mask)
    assert torch.allclose(a[..., :2], b[..., :2], atol=1e-6)


def test_config_needs_the_velocity_residual():
    with pytest.raises(ValueError, match="velocity_residual"):
        SFEMGCNConfig(prior_net_hidden=8)
    with pytest.raises(ValueError, match=">= 1"):
        SFEMGCNConfig(velocity_residual=True, prior_net_hidden=0)


def _turning_windows(n: int, seed: int) -> WindowSet:
    """Agents on circles (constant speed, a per-agent turn rate): constant velocity misses the
    turn, a prior in the agent's frame can learn it."""
    rng = np.random.default_rng(seed)
    speed = rng.uniform(0.5, 2.0, n)
    turn = rng.choice([-0.15, 0.15], n)
    heading0 = rng.uniform(-np.pi, np.pi, n)
    t = np.arange(20)
    heading = heading0[:, None] + turn[:, None] * t  # (n, 20)
    steps = np.stack([np.cos(heading), np.sin(heading)], -1) * speed[:, None, None]
    traj = (rng.uniform(0, 100, (n, 1, 2)) + np.cumsum(steps, 1)).astype(np.float32)  # (n, 20, 2)
    n_windows = n // 2  # pairs of agents
    return WindowSet(
        traj=traj[: 2 * n_windows],
        class_id=rng.integers(0, 6, 2 * n_windows).astype(np.int64),
        agent_id=np.arange(2 * n_windows, dtype=np.int64),
        window_ptr=np.arange(0, 2 * n_windows + 1, 2, dtype=np.int64),
        window_file=np.zeros(n_windows, dtype=np.int64),
        window_start=np.arange(n_windows, dtype=np.int64),
        files=("synthetic",),
        config=WindowConfig(),
    )


def test_fitting_learns_a_turn_keeps_its_best_epoch_and_freezes_it():
    cfg = SFEMGCNConfig(txp_agent_kernel=1, velocity_residual=True, coord_scale=1.0, prior_net_hidden=32)
    train_ws, val_ws = _turning_windows(2000, 0), _turning_windows(500, 1)
    torch.manual_seed(0)
    model = SFEMGCN(cfg)
    summary = fit_learned_prior(model, train_ws, val_ws, epochs=8, lr=3e-3, batch_size=256, seed=0, progress=False,
                                log=lambda *_: None)
    assert summary["val_ADE"] < 0.5 * summary["val_ADE_base"]  # the turn is learned
    assert summary["val_ADE"] == min(row["val_ADE"] for row in summary["history"])
    assert not any(p.requires_grad for p in model.prior_net.parameters())
    data = prior_inputs(model, val_ws)
    with torch.no_grad():
        ade = path_ade(model.prior_net.from_features(data["feats"], data["frames"], data["base"]), data["target"]).mean().item()
    assert ade == pytest.approx(summary["val_ADE"], rel=1e-5)
    # deterministic: the same seed gives the same weights
    torch.manual_seed(0)
    again = SFEMGCN(cfg)
    fit_learned_prior(again, train_ws, val_ws, epochs=8, lr=3e-3, batch_size=256, seed=0, progress=False,
                      log=lambda *_: None)
    for a, b in zip(model.prior_net.parameters(), again.prior_net.parameters()):
        assert torch.equal(a, b)


def test_prior_inputs_use_the_kinematic_base():
    cfg = SFEMGCNConfig(txp_agent_kernel=1, velocity_residual=True, coord_scale=1.0, prior_net_hidden=8,
                        prior_mean_steps=(4, 1, 1, 1, 1, 1), prior_accel_damping=(0, 0.5, 0.5, 0.75, 0.25, 0))
    ws = _turning_windows(50, 2)
    model = SFEMGCN(cfg)
    data = prior_inputs(model, ws)
    traj = torch.from_numpy(ws.traj)
    vel = torch.cat([torch.zeros_like(traj[:, :1]), traj[:, 1:8] - traj[:, :7]], 1)
    assert torch.allclose(data["base"], kinematic_base(vel, torch.from_numpy(ws.class_id), cfg), atol=1e-6)
    assert torch.allclose(data["target"].cumsum(1) + traj[:, 7:8], traj[:, 8:], atol=1e-4)


def test_without_the_graph_mean_the_mean_path_is_the_learned_prior():
    """graph_mean = false: whatever the graph network's weights, the mean is the prior's."""
    torch.manual_seed(3)
    model = SFEMGCN(SFEMGCNConfig(txp_agent_kernel=1, velocity_residual=True, coord_scale=1.0, prior_net_hidden=8,
                                  graph_mean=False)).eval()
    with torch.no_grad():
        model.txp.out.reset_parameters()
        model.prior_net.out.reset_parameters()
    obs = torch.randn(2, 8, 5, 2).cumsum(1) * 3
    cls = torch.randint(0, 6, (2, 5))
    mask = torch.ones(2, 5, dtype=torch.bool)
    with torch.no_grad():
        raw = model(obs, cls, mask)  # (B, T_pred, N, 5)
        vel = torch.cat([torch.zeros_like(obs[:, :1]), obs[:, 1:] - obs[:, :-1]], 1).permute(0, 2, 1, 3).reshape(10, 8, 2)
        expected = model.prior_net(vel, cls.reshape(10), kinematic_base(vel, cls.reshape(10), model.cfg).expand(-1, 12, -1))
    assert torch.allclose(raw[..., :2].permute(0, 2, 1, 3).reshape(10, 12, 2), expected, atol=1e-5)
    assert raw[..., 2:].abs().sum() > 0  # the distribution still comes from the graph network


def test_module_apply_still_reaches_the_prior():
    """``nn.Module.apply`` (e.g. a custom initialisation) recurses into the learned prior."""
    model = SFEMGCN(SFEMGCNConfig(txp_agent_kernel=1, velocity_residual=True, prior_net_hidden=8))
    seen = []
    model.apply(lambda m: seen.append(type(m).__name__))
    assert "LearnedPrior" in seen
