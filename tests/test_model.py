"""SFEM-GCN graphs, layers, model, checkpoints."""

from __future__ import annotations

import math

import numpy as np
import pytest
import torch

from sfem_sumo.checkpoint import DataSpec, load_checkpoint, save_checkpoint
from sfem_sumo.errors import UserError
from sfem_sumo.nets.gaussian import gaussian_nll, sample_displacements, sample_paths
from sfem_sumo.nets.graphs import inverse_distance_kernel, normalized_adjacency
from sfem_sumo.nets.sfem_gcn import SFEMGCN, SFEMGCNConfig, count_parameters


def test_three_agent_kernel_by_hand():
    # Agents at (0,0), (3,4), (0,1): distances 5, 1, sqrt(18)
    pos = torch.tensor([[[[0.0, 0.0], [3.0, 4.0], [0.0, 1.0]]]])  # (1, 1, 3, 2)
    pair = torch.ones(1, 1, 3, 3, dtype=torch.bool)
    a = inverse_distance_kernel(pos, pair, eps=0.1)[0, 0]
    r18 = 1 / math.sqrt(18)
    expected = torch.tensor([[0, 0.2, 1.0], [0.2, 0, r18], [1.0, r18, 0]])
    assert torch.allclose(a, expected)
    # normalised: D^-1/2 (A + I) D^-1/2 with row sums 2.2, 1.2 + r18, 2 + r18
    n = normalized_adjacency(a[None, None], torch.ones(1, 3, dtype=torch.bool))[0, 0]
    d = torch.tensor([2.2, 1.2 + r18, 2.0 + r18])
    assert torch.allclose(n, (expected + torch.eye(3)) / torch.sqrt(d[:, None] * d[None, :]))


def test_kernel_against_loop_oracle():
    torch.manual_seed(0)
    x = torch.randn(2, 3, 5, 2) * 4
    x[0, 0, 1] = x[0, 0, 2]  # coincident pair -> 0
    x[1, 2, 3] = x[1, 2, 4] + 1e-4  # nearly coincident -> capped at 1/eps
    mask = torch.tensor([[True] * 5, [True] * 4 + [False]])
    pair = (mask[:, :, None] & mask[:, None, :])[:, None]
    a = inverse_distance_kernel(x, pair, eps=0.1)
    for b in range(2):
        for t in range(3):
            for i in range(5):
                for j in range(5):
                    d = math.dist(x[b, t, i].tolist(), x[b, t, j].tolist())
                    want = 0.0 if d == 0 or not (mask[b, i] and mask[b, j]) else 1 / max(d, 0.1)
                    assert a[b, t, i, j].item() == pytest.approx(want, rel=1e-5)


def test_no_nan_with_coincident_agents_and_equal_velocities():
    model = SFEMGCN().eval()
    obs = torch.zeros(1, 8, 3, 2)
    obs[0, :, 0] = torch.arange(8.0)[:, None]  # two agents in exactly the same place, moving equally
    obs[0, :, 1] = obs[0, :, 0]
    obs[0, :, 2] = obs[0, :, 0] + 1e-6  # and a third almost on top of them
    out = model(obs, torch.tensor([[0, 2, 3]]), torch.ones(1, 3, dtype=torch.bool))
    assert torch.isfinite(out).all()
    model.train()
    out = model(obs, torch.tensor([[0, 2, 3]]), torch.ones(1, 3, dtype=torch.bool))
    out.sum().backward()
    assert all(torch.isfinite(p.grad).all() for p in model.parameters() if p.grad is not None)


def test_fused_adjacency_is_non_negative_even_with_negative_weights():
    model = SFEMGCN()
    with torch.no_grad():
        model.graph.fusion.weight.fill_(-5.0)
        model.graph.fusion.bias.fill_(-5.0)
    obs = torch.randn(2, 8, 4, 2) * 10
    mask = torch.ones(2, 4, dtype=torch.bool)
    pos, vel = obs / 10, torch.zeros_like(obs)
    adj = model.graph(pos, vel, torch.zeros(2, 4, dtype=torch.long), mask)
    assert (adj >= 0).all() and torch.isfinite(adj).all()


def test_parameter_count_and_switches():
    assert count_parameters(SFEMGCN()) == 4392  # paper: 4,420; must stay at or below
    assert count_parameters(SFEMGCN(SFEMGCNConfig(use_semantic_graph=False))) == 4392 - 14 - 64
    assert count_parameters(SFEMGCN(SFEMGCNConfig(n_stgcn=1))) == 4392 - 3 * 132
    with pytest.raises(ValueError):
        SFEMGCNConfig(use_position_graph=False, use_velocity_graph=False, use_semantic_graph=False)


@pytest.mark.parametrize("agent_kernel", [3, 1])
def test_padded_scene_equals_scene_alone(agent_kernel):
    torch.manual_seed(1)
    model = SFEMGCN(SFEMGCNConfig(txp_agent_kernel=agent_kernel)).eval()
    for p in model.modules():  # non-trivial running statistics
        if hasattr(p, "running_mean"):
            p.running_mean.uniform_(-0.5, 0.5)
            p.running_var.uniform_(0.5, 2.0)
    obs = torch.randn(1, 8, 3, 2).cumsum(1) * 20
    cls = torch.tensor([[0, 1, 2]])
    alone = model(obs, cls, torch.ones(1, 3, dtype=torch.bool))
    padded_obs = torch.cat([obs, torch.randn(1, 8, 2, 2) * 99], dim=2)
    mask = torch.tensor([[True, True, True, False, False]])
    padded = model(padded_obs, torch.cat([cls, torch.tensor([[4, 5]])], 1), mask)
    assert torch.allclose(padded[:, :, :3], alone, atol=1e-5)


def test_gaussian_nll_matches_torch_distribution():
    torch.manual_seed(0)
    raw = torch.randn(4, 5)
    target = torch.randn(4, 2)
    sx, sy, rho = raw[:, 2].exp(), raw[:, 3].exp(), torch.tanh(raw[:, 4]) * 0.999
    cov = torch.stack([torch.stack([sx * sx, rho * sx * sy], -1), torch.stack([rho * sx * sy, sy * sy], -1)], -2)
    ref = -torch.distributions.MultivariateNormal(raw[:, :2], cov).log_prob(target)
    assert torch.allclose(gaussian_nll(raw, target), ref, atol=1e-5)
    assert torch.allclose(gaussian_nll(raw, target, compiled=True), ref, atol=1e-5)
    samples = sample_displacements(raw[None, None, None].expand(1, 1, 1, 4, 5).clone()[0], 20000, torch.Generator().manual_seed(0))
    emp_cov = torch.cov(samples[:, 0, 0, 1].T)
    assert torch.allclose(emp_cov, cov[1], rtol=0.1, atol=0.02)


def test_sample_paths_are_cumulated_gaussian_steps():
    """sample_paths: step k of a path minus step k-1 follows the step's Gaussian (mean, covariance),
    scaled; the first step starts at 0."""
    torch.manual_seed(0)
    raw = torch.randn(3, 2, 5) * 0.5  # (A, T, 5)
    paths = sample_paths(raw, 40000, torch.Generator().manual_seed(1), scale=2.0)  # (K, A, T, 2)
    steps = torch.diff(paths, dim=2, prepend=torch.zeros_like(paths[:, :, :1]))
    sx, sy = raw[..., 2].exp(), raw[..., 3].exp()
    rho = torch.tanh(raw[..., 4]) * 0.999
    for a in range(3):
        for t in range(2):
            s = steps[:, a, t]  # (K, 2)
            cov = 4.0 * torch.tensor([[sx[a, t] ** 2, rho[a, t] * sx[a, t] * sy[a, t]],
                                      [rho[a, t] * sx[a, t] * sy[a, t], sy[a, t] ** 2]])
            assert torch.allclose(s.mean(0), 2.0 * raw[a, t, :2], atol=0.03 * cov.diag().sqrt().max())
            assert torch.allclose(torch.cov(s.T), cov, rtol=0.05, atol=0.1)
    start = torch.tensor([[100.0, -50.0], [0.0, 1.0], [3.0, 3.0]])
    shifted = sample_paths(raw, 40000, torch.Generator().manual_seed(1), scale=2.0, start=start)
    assert torch.allclose(shifted, paths + start[None, :, None, :], atol=1e-4)


def test_checkpoint_round_trip(tmp_path):
    model = SFEMGCN(SFEMGCNConfig(n_stgcn=2, use_velocity_graph=False)).eval()
    path = tmp_path / "m.pt"
    save_checkpoint(path, model, DataSpec("px", 1 / 3, 0.04), {"epoch": 3})
    loaded = load_checkpoint(path)
    assert loaded.model.cfg == model.cfg and loaded.data == DataSpec("px", 1 / 3, 0.04)
    assert loaded.info["epoch"] == 3
    obs = torch.randn(1, 8, 2, 2)
    args = (obs, torch.tensor([[0, 1]]), torch.ones(1, 2, dtype=torch.bool))
    assert torch.equal(loaded.model(*args), model(*args))


def test_bad_checkpoints_are_user_errors(tmp_path):
    bad = tmp_path / "bad.pt"
    bad.write_text("not a checkpoint")
    with pytest.raises(UserError, match="not a readable"):
        load_checkpoint(bad)
    torch.save({"hello": 1}, tmp_path / "foreign.pt")
    with pytest.raises(UserError, match="not an sfem-sumo checkpoint"):
        load_checkpoint(tmp_path / "foreign.pt")
    with pytest.raises(UserError, match="not found"):
        load_checkpoint(tmp_path / "missing.pt")


def test_velocity_residual_starts_at_constant_velocity():
    """A new velocity-residual model has a silent output layer: exactly constant velocity."""
    torch.manual_seed(0)
    model = SFEMGCN(SFEMGCNConfig(coord_scale=1.0, velocity_residual=True)).eval()
    obs = torch.randn(2, 8, 3, 2).cumsum(1)
    raw = model(obs, torch.zeros(2, 3, dtype=torch.int64), torch.ones(2, 3, dtype=torch.bool))
    last_step = obs[:, -1] - obs[:, -2]  # (B, N, 2)
    assert torch.allclose(raw[..., :2], last_step[:, None].expand(-1, 12, -1, -1), atol=1e-6)
    assert torch.equal(raw[..., 2:], torch.zeros_like(raw[..., 2:]))


def test_velocity_residual_over_4_steps_starts_at_the_sdd_cv_baseline():
    """residual_steps=4: the untrained model is CV over the last 4 steps, (x_7 - x_3) / 4 per step."""
    torch.manual_seed(0)
    model = SFEMGCN(SFEMGCNConfig(coord_scale=1.0, velocity_residual=True, residual_steps=4)).eval()
    obs = torch.randn(2, 8, 3, 2).cumsum(1)
    mask = torch.ones(2, 3, dtype=torch.bool)
    raw = model(obs, torch.zeros(2, 3, dtype=torch.int64), mask)
    cv4 = (obs[:, -1] - obs[:, -5]) / 4  # (B, N, 2)
    assert torch.allclose(raw[..., :2], cv4[:, None].expand(-1, 12, -1, -1), atol=1e-6)
    assert torch.allclose(model.forward_padded(obs, torch.zeros(2, 3, dtype=torch.int64), mask), raw, atol=1e-6)
    with pytest.raises(ValueError, match="residual_steps"):
        SFEMGCNConfig(velocity_residual=True, residual_steps=8)


def _kinematic_prior_loop(obs: np.ndarray, cls: np.ndarray, mean_steps, damping, lag: int) -> np.ndarray:
    """Loop oracle of the kinematic prior: (N, 8, 2) positions -> (N, 12, 2) displacements."""
    out = np.zeros((len(obs), 12, 2))
    for i, (track, c) in enumerate(zip(obs, cls)):
        steps = np.diff(track, axis=0)  # (7, 2)
        v = steps[-mean_steps[c]:].mean(axis=0)
        speed = float(np.hypot(*v))
        heading = v / speed if speed > 0 else np.zeros(2)
        accel = (np.hypot(*steps[-1]) - np.hypot(*steps[-1 - lag])) / lag
        for t in range(1, 13):
            out[i, t - 1] = heading * max(speed + damping[c] * accel * t, 0.0)
    return out


def test_kinematic_prior_by_hand():
    """A car speeding up 1 -> 2 -> 3 m per step with damping 0.5 and lag 1 moves 3.5, 4, 4.5, ...
    per step; a walker (mean over 4 steps) of steps 1, 1, 3, 3 moves 2 per step; a braking car
    stops and stays stopped (speed floored at 0)."""
    from sfem_sumo.nets.layers import kinematic_prior

    car = np.zeros((8, 2))
    car[5:, 0] = [1.0, 3.0, 6.0]  # steps ..., 1, 2, 3 along x (x_4 = 0)
    car[:5, 0] = [-4.0, -3.0, -2.0, -1.0, 0.0]
    walker = np.zeros((8, 2))
    walker[:, 1] = np.cumsum([0, 1, 1, 1, 1, 1, 3, 3]) * 1.0
    braker = np.zeros((8, 2))
    braker[:, 0] = np.cumsum([0, 5, 5, 5, 5, 5, 4, 3])
    obs = np.stack([car, walker, braker])  # (3, 8, 2)
    cls = np.array([2, 0, 2])
    mean_steps, damping = (4, 1, 1, 1, 1, 1), (0.0, 0.5, 0.5, 0.5, 0.5, 0.5)
    vel = torch.from_numpy(np.concatenate([np.zeros((3, 1, 2)), np.diff(obs, axis=1)], axis=1))
    got = kinematic_prior(vel, torch.from_numpy(cls), mean_steps, damping, 1, 12).numpy()
    assert np.allclose(got[0, :, 0], 3.0 + 0.5 * np.arange(1, 13)) and np.allclose(got[0, :, 1], 0)
    assert np.allclose(got[1], [[0.0, 2.0]] * 12)
    assert np.allclose(got[2, :, 0], np.maximum(3.0 - 0.5 * np.arange(1, 13), 0)) and got[2, -1, 0] == 0
    assert np.allclose(got, _kinematic_prior_loop(obs, cls, mean_steps, damping, 1))


def test_untrained_model_with_kinematic_prior_is_the_prior():
    """A new velocity-residual model with the kinematic prior predicts exactly the prior (random
    tracks and classes, against the loop oracle), in the packed and the padded pass."""
    rng = np.random.default_rng(3)
    cfg = SFEMGCNConfig(coord_scale=1.0, velocity_residual=True, prior_mean_steps=(4, 1, 2, 1, 3, 1),
                        prior_accel_damping=(0.0, 0.5, 0.5, 0.75, 0.25, 1.0), prior_accel_lag=2)
    model = SFEMGCN(cfg).eval()
    obs = rng.normal(size=(2, 8, 6, 2)).cumsum(1) * 2  # (B, T, N, 2)
    cls = np.tile(np.arange(6), (2, 1))
    mask = torch.ones(2, 6, dtype=torch.bool)
    with torch.no_grad():
        raw = model(torch.from_numpy(obs).float(), torch.from_numpy(cls), mask)  # (B, 12, N, 5)
        padded = model.forward_padded(torch.from_numpy(obs).float(), torch.from_numpy(cls), mask)
    for b in range(2):
        expected = _kinematic_prior_loop(obs[b].transpose(1, 0, 2), cls[b], cfg.prior_mean_steps,
                                         cfg.prior_accel_damping, cfg.prior_accel_lag)  # (N, 12, 2)
        assert np.allclose(raw[b, :, :, :2].numpy().transpose(1, 0, 2), expected, atol=1e-5)
    assert torch.allclose(padded, raw, atol=1e-5)


def test_kinematic_prior_config_is_checked():
    with pytest.raises(ValueError, match="needs velocity_residual"):
        SFEMGCNConfig(prior_mean_steps=(1,) * 6)
    with pytest.raises(ValueError, match="one value per class"):
        SFEMGCNConfig(velocity_residual=True, prior_accel_damping=(0.5, 0.5))
    with pytest.raises(ValueError, match="prior_mean_steps"):
        SFEMGCNConfig(velocity_residual=True, prior_mean_steps=(8, 1, 1, 1, 1, 1))
    with pytest.raises(ValueError, match="prior_accel_lag"):
        SFEMGCNConfig(velocity_residual=True, prior_accel_lag=7)
    cfg = SFEMGCNConfig(velocity_residual=True, prior_mean_steps=[4, 1, 1, 1, 1, 1])  # JSON gives lists
    assert cfg.prior_mean_steps == (4, 1, 1, 1, 1, 1) and SFEMGCNConfig(**cfg.to_dict()) == cfg


def test_normal_stream_is_the_generator_stream_cut_anywhere():
    """Takes of any sizes return the generator's chunks in order, with or without the helper thread."""
    from sfem_sumo.rng import NormalStream

    for chunk, background in ((1000, False), (64, True), (7, True)):
        ref = torch.Generator().manual_seed(5)
        expected = torch.cat([torch.randn(chunk, generator=ref) for _ in range(-(-1000 // chunk))])[:1000]
        stream = NormalStream(torch.Generator().manual_seed(5), chunk=chunk, background=background)
        takes = [stream.take((3, 5)), stream.take((100,)), stream.take((2, 0)), stream.take((885,))]
        stream.close()
        assert [t.shape for t in takes] == [(3, 5), (100,), (2, 0), (885,)]
        assert torch.equal(torch.cat([t.reshape(-1) for t in takes]), expected)


def test_masked_batch_norm_in_training_uses_real_agents_only():
    """Training-mode MaskedBatchNorm2d = nn.BatchNorm2d over the real agents alone (output and
    running statistics); padded values, however large, change nothing."""
    from sfem_sumo.nets.layers import MaskedBatchNorm2d

    torch.manual_seed(2)
    real = torch.randn(1, 5, 8, 6) * 3 + 1  # (B, C, T, N) six real agents
    padded = torch.cat([real, torch.randn(1, 5, 8, 3) * 1e3], dim=3)  # three padded agents
    mask = torch.tensor([True] * 6 + [False] * 3)[None, None, None, :].float()
    ours, ref = MaskedBatchNorm2d(5).train(), torch.nn.BatchNorm2d(5).train()
    out = ours(padded, mask)
    expected = ref(real)
    assert torch.allclose(out[..., :6], expected, atol=1e-5)
    assert torch.equal(out[..., 6:], torch.zeros_like(out[..., 6:]))
    assert torch.allclose(ours.running_mean, ref.running_mean, atol=1e-6)
    assert torch.allclose(ours.running_var, ref.running_var, atol=1e-5)
    assert int(ours.num_batches_tracked) == 1


def test_improved_configuration_is_agent_order_independent():
    """1-wide TXP agent kernel (the product model): permuting a scene's agents permutes the
    outputs, to 1e-5; the paper's 3-wide kernel does not."""
    torch.manual_seed(6)
    obs = torch.randn(2, 8, 7, 2).cumsum(1) * 15
    cls = torch.randint(0, 6, (2, 7))
    mask = torch.ones(2, 7, dtype=torch.bool)
    perm = torch.randperm(7)
    for k, invariant in ((1, True), (3, False)):
        model = SFEMGCN(SFEMGCNConfig(txp_agent_kernel=k, velocity_residual=k == 1)).eval()
        model.txp.out.reset_parameters()
        with torch.no_grad():
            a = model(obs, cls, mask)[:, :, perm]
            b = model(obs[:, :, perm], cls[:, perm], mask)
        assert torch.allclose(a, b, atol=1e-5) == invariant


def test_compiled_gaussian_nll_equals_torch_with_its_gradient_at_the_bounds():
    """Training's loss (``compiled=True``) against the torch reference in float64: values and
    gradients, with log σ beyond, at and inside the clamp's bounds (torch's clamp passes the
    gradient at the bound itself), a correlation near ±1, and NaN where the output diverged."""
    g = torch.Generator().manual_seed(0)
    raw0 = torch.randn((40, 12, 5), generator=g, dtype=torch.float64) * 2
    raw0[0, 0, 2], raw0[0, 1, 3], raw0[0, 2, 2], raw0[0, 3, 3] = 12.0, -11.0, 10.0, -10.0
    raw0[0, 4, 4], raw0[0, 5, 4] = 8.0, -8.0
    target = torch.randn((40, 12, 2), generator=g, dtype=torch.float64)
    upstream = torch.randn((40, 12), generator=g, dtype=torch.float64)
    results = []
    for compiled in (True, False):
        raw = raw0.clone().requires_grad_()
        nll = gaussian_nll(raw, target, compiled=compiled)
        nll.backward(upstream)
        results.append((nll.detach(), raw.grad))
    (nll_a, grad_a), (nll_b, grad_b) = results
    assert torch.allclose(nll_a, nll_b, rtol=1e-12, atol=1e-12)
    assert torch.allclose(grad_a, grad_b, rtol=1e-10, atol=1e-12)
    assert grad_a[0, 0, 2] == grad_a[0, 1, 3] == 0 and grad_a[0, 2, 2] != 0 and grad_a[0, 3, 3] != 0
    raw = raw0[1:3].clone().requires_grad_()
    assert torch.autograd.gradcheck(lambda r: gaussian_nll(r, target[1:3], compiled=True), (raw,))
    diverged = raw0.clone()
    diverged[5, 6, 4] = float("nan")
    assert torch.equal(torch.isnan(gaussian_nll(diverged, target, compiled=True)), torch.isnan(gaussian_nll(diverged, target)))
