"""Social-STGCNN and Semantics-STGCNN: parameter counts, the published graph operator, padding."""

from __future__ import annotations

import math

import pytest
import torch

from sfem_sumo.checkpoint import DataSpec, load_checkpoint, save_checkpoint
from sfem_sumo.nets.baselines import (
    SemanticsSTGCNN,
    SemanticsSTGCNNConfig,
    SocialSTGCNN,
    SocialSTGCNNConfig,
    displacements,
    social_laplacian,
)
from sfem_sumo.nets.registry import MODELS
from sfem_sumo.nets.sfem_gcn import count_parameters


def test_social_stgcnn_has_the_published_7563_parameters():
    model = SocialSTGCNN()
    assert count_parameters(model) == 7563
    # 142 (one st_gcn 2->5) + 876 (8->12) + 4 x 1308 (12->12) + 1308 (output) + 5 PReLUs
    assert count_parameters(model.backbone.stgcn) == 142
    assert len(model.backbone.txp.convs) == 5
    assert count_parameters(model.backbone.txp) == 876 + 4 * 1308 + 1308 + 5


def test_semantics_stgcnn_exact_parameter_count():
    model = SemanticsSTGCNN()
    # graph: dist norm 72+1, semantic 13+1, semantic norm 72+1, fusion 136
    assert count_parameters(model.fused) == 296
    assert count_parameters(model) == 7859


def _laplacian_oracle(vel, mask, eps):
    """Slow loop: networkx's normalized_laplacian_matrix of the published per-frame graph."""
    B, T, N, _ = vel.shape
    out = torch.zeros(B, T, N, N, dtype=torch.float64)
    for b in range(B):
        real = [i for i in range(N) if mask[b, i]]
        for t in range(T):
            a = {}
            for i in real:
                for j in real:
                    if i == j:
                        a[i, j] = 1.0
                    else:
                        d = math.dist(vel[b, t, i].tolist(), vel[b, t, j].tolist())
                        a[i, j] = 0.0 if d == 0 else 1.0 / max(d, eps)
            deg = {i: sum(a[i, j] for j in real) for i in real}
            for i in real:
                for j in real:
                    lap = (deg[i] if i == j else 0.0) - a[i, j]  # D - A
                    out[b, t, i, j] = lap / math.sqrt(deg[i] * deg[j])
    return out


def test_social_laplacian_by_hand_three_agents():
    # step 0: all displacements zero -> every agent isolated -> zero operator
    # step 1: v = (1,0), (0,1), (1,0): a01 = a12 = 1/sqrt2, a02 = 0 (equal displacements)
    vel = torch.tensor([[[[0.0, 0.0]] * 3, [[1.0, 0.0], [0.0, 1.0], [1.0, 0.0]]]])  # (1, 2, 3, 2)
    mask = torch.ones(1, 3, dtype=torch.bool)
    lap = social_laplacian(vel, mask, eps=0.01)[0]
    assert torch.equal(lap[0], torch.zeros(3, 3))
    r = 1 / math.sqrt(2)
    d0, d1 = 1 + r, 1 + 2 * r
    want = torch.tensor(
        [
            [1 - 1 / d0, -r / math.sqrt(d0 * d1), 0.0],
            [-r / math.sqrt(d0 * d1), 1 - 1 / d1, -r / math.sqrt(d0 * d1)],
            [0.0, -r / math.sqrt(d0 * d1), 1 - 1 / d0],
        ]
    )
    assert torch.allclose(lap[1], want, atol=1e-6)
    assert torch.allclose(lap[1], _laplacian_oracle(vel, mask, 0.01)[0, 1].float(), atol=1e-6)


def test_social_laplacian_against_loop_oracle_with_padding_and_isolated_agents():
    torch.manual_seed(0)
    vel = torch.randn(2, 4, 5, 2)
    vel[0, 1, 2] = vel[0, 1, 3]  # equal displacements: no edge
    vel[1, 2, :] = 0.5  # everyone equal at one step: all isolated
    vel[1, 3, 1] = vel[1, 3, 0] + 1e-4  # nearly equal: capped at 1/eps
    mask = torch.tensor([[True] * 5, [True] * 3 + [False] * 2])
    vel = vel * mask[:, None, :, None]
    got = social_laplacian(vel, mask, eps=0.01)
    want = _laplacian_oracle(vel, mask, 0.01)
    assert torch.allclose(got.double(), want, atol=1e-5)
    assert torch.equal(got[1, 2], torch.zeros(5, 5))
    assert torch.equal(got[1, :, 3:], torch.zeros(4, 2, 5)) and torch.equal(got[1, :, :, 3:], torch.zeros(4, 5, 2))


def _scene(seed=0, n=4):
    g = torch.Generator().manual_seed(seed)
    obs = torch.cumsum(torch.randn(1, 8, n, 2, generator=g) * 5, dim=1) + 100
    cls = torch.randint(0, 6, (1, n), generator=g)
    return obs, cls


@pytest.mark.parametrize("model_cls", [SocialSTGCNN, SemanticsSTGCNN])
def test_padded_scene_gives_the_result_of_the_scene_alone(model_cls):
    torch.manual_seed(0)
    model = model_cls().eval()
    obs, cls = _scene()
    alone = model(obs, cls, torch.ones(1, 4, dtype=torch.bool))
    pad_obs = torch.cat([obs, torch.full((1, 8, 3, 2), 7.0)], dim=2)
    pad_cls = torch.cat([cls, torch.tensor([[2, 2, 2]])], dim=1)
    pad_mask = torch.tensor([[True] * 4 + [False] * 3])
    padded = model(pad_obs, pad_cls, pad_mask)
    assert alone.shape == (1, 12, 4, 5)
    assert torch.allclose(padded[:, :, :4], alone, atol=1e-6)
    assert torch.equal(padded[:, :, 4:], torch.zeros(1, 12, 3, 5))


def test_semantic_graph_is_nonnegative_normalised_and_uses_classes():
    torch.manual_seed(0)
    model = SemanticsSTGCNN().eval()
    with torch.no_grad():
        model.fused.fusion.bias.fill_(-50.0)  # a fusion that would go negative without softplus
    obs, cls = _scene(n=5)
    mask = torch.ones(1, 5, dtype=torch.bool)
    vel = displacements(obs / 10, mask)
    adj = model.graph(vel, cls, mask)
    assert torch.isfinite(adj).all() and (adj >= 0).all()
    # semantic part by hand: Linear([onehot_i, onehot_j]) + PReLU
    w, b = model.fused.semantic.weight[0], model.fused.semantic.bias[0]
    i, j = 1, 3
    x = w[cls[0, i]] + w[6 + cls[0, j]] + b
    with torch.no_grad():
        want = model.fused.sem_act(x)
        onehot = torch.nn.functional.one_hot(cls, 6).float()
        tiled = torch.cat([onehot[:, :, None].expand(1, 5, 5, 6), onehot[:, None].expand(1, 5, 5, 6)], -1)
        got = model.fused.sem_act(model.fused.semantic(tiled))[0, i, j, 0]
    assert torch.allclose(got, want)
    # changing one agent's class changes the graph
    cls2 = cls.clone()
    cls2[0, 0] = (cls[0, 0] + 1) % 6
    with torch.no_grad():
        model.fused.fusion.bias.zero_()
        assert not torch.allclose(model.graph(vel, cls, mask), model.graph(vel, cls2, mask))


def test_no_nan_with_equal_displacements():
    obs = torch.zeros(1, 8, 3, 2)
    obs[0, :, 0] = torch.arange(8.0)[:, None]
    obs[0, :, 1] = obs[0, :, 0] + 3.0  # same displacements
    obs[0, :, 2] = obs[0, :, 0] + 1e-6
    mask = torch.ones(1, 3, dtype=torch.bool)
    for model in (SocialSTGCNN(), SemanticsSTGCNN()):
        out = model(obs, torch.tensor([[0, 1, 2]]), mask)
        out.sum().backward()
        assert torch.isfinite(out).all()
        assert all(torch.isfinite(p.grad).all() for p in model.parameters() if p.grad is not None)


@pytest.mark.parametrize("name", ["SocialSTGCNN", "SemanticsSTGCNN"])
def test_registered_and_checkpoint_round_trip(tmp_path, name):
    model_cls, cfg_cls = MODELS[name]
    torch.manual_seed(0)
    model = model_cls(cfg_cls(coord_scale=1.0, n_txpcnn=3)).eval()
    save_checkpoint(tmp_path / "m.pt", model, DataSpec(units="m", time_step=0.4))
    loaded = load_checkpoint(tmp_path / "m.pt")
    assert loaded.model_name == name and loaded.model.cfg == model.cfg
    obs, cls = _scene()
    mask = torch.ones(1, 4, dtype=torch.bool)
    assert torch.equal(loaded.model(obs, cls, mask), model(obs, cls, mask))


def test_config_validation():
    with pytest.raises(ValueError):
        SocialSTGCNNConfig(n_txpcnn=0)
    with pytest.raises(ValueError):
        SemanticsSTGCNNConfig(kernel_eps=0.0)
    assert SemanticsSTGCNNConfig().kernel_eps == 0.1 and SocialSTGCNNConfig().kernel_eps == 0.01
