"""Edge-list inference (sfem_sumo.nets.flat) against the padded model, and the interaction radius."""

from __future__ import annotations

import numpy as np
import pytest
import torch

from sfem_sumo.checkpoint import DataSpec
from sfem_sumo.data.batching import batch_from_arrays
from sfem_sumo.nets.flat import FlatGraph, flat_forward, radius_edges, scene_edges, supports_flat
from sfem_sumo.nets.sfem_gcn import SFEMGCN, SFEMGCNConfig
from sfem_sumo.predict import Predictor


def random_model(**kw) -> SFEMGCN:
    """A model with random weights and random batch-norm statistics, in eval mode."""
    torch.manual_seed(0)
    model = SFEMGCN(SFEMGCNConfig(coord_scale=1.0, txp_agent_kernel=1, **kw))
    with torch.no_grad():
        for m in model.modules():
            if hasattr(m, "running_mean"):
                m.running_mean.uniform_(-1, 1)
                m.running_var.uniform_(0.5, 2)
                m.weight.uniform_(0.5, 2)
                m.bias.uniform_(-1, 1)
        model.txp.out.reset_parameters()  # a velocity-residual model starts at zero otherwise
        if model.prior_net is not None:
            model.prior_net.out.reset_parameters()
    return model.eval()


def scenes_of_agents(n: int = 40, n_scenes: int = 5, seed: int = 0):
    rng = np.random.default_rng(seed)
    scene = rng.integers(0, n_scenes, n)
    obs = (rng.uniform(0, 60, (n, 1, 2)) + np.cumsum(rng.normal(0, 1, (n, 8, 2)), 1)).astype(np.float32)
    return obs, rng.integers(0, 6, n), scene


def padded_output(model, obs, cls, scene) -> torch.Tensor:
    """(A, T_pred, 5) of the padded model, in agent order."""
    b = batch_from_arrays(obs, cls, scene, model.cfg.pred_len)
    with torch.no_grad():
        dense = model(b.obs, b.class_id, b.mask)  # (B, P, N, 5)
    slot = b.agent_index.reshape(-1)
    real = torch.nonzero(slot >= 0).reshape(-1)
    out = torch.empty(len(obs), model.cfg.pred_len, 5)
    out[slot[real]] = dense.permute(0, 2, 1, 3).reshape(-1, model.cfg.pred_len, 5)[real]
    return out


def test_scene_edges_hand_case():
    src, dst = scene_edges(np.array([1, 0, 1]))
    assert sorted(zip(src.tolist(), dst.tolist())) == [(0, 0), (0, 2), (1, 1), (2, 0), (2, 2)]


def test_radius_edges_match_brute_force():
    xy = np.random.default_rng(3).uniform(0, 50, (60, 2))
    src, dst = radius_edges(xy, 7.0)
    d = np.linalg.norm(xy[:, None] - xy[None], axis=-1)
    expected = {(i, j) for i in range(60) for j in range(60) if d[i, j] < 7.0}
    assert set(zip(src.tolist(), dst.tolist())) == expected
    assert len(src) == len(expected)


def test_flat_graph_matrix_is_the_transposed_block_adjacency():
    src, dst = np.array([0, 1, 1, 2, 0]), np.array([0, 0, 1, 1, 2])
    g = FlatGraph.build(src, dst, n_agents=3, n_steps=2)
    w = torch.arange(1.0, 11.0).reshape(2, 5)  # (T, E) in the sorted edge order
    M = g.matrix(w).to_dense()  # (T·A, T·A)
    expected = torch.zeros(6, 6)
    for t in range(2):
        for e, (v, u) in enumerate(zip(g.src.tolist(), g.dst.tolist())):
            expected[t * 3 + u, t * 3 + v] = w[t, e]
    assert torch.equal(M, expected)


@pytest.mark.parametrize("compiled", [True, False], ids=["compiled", "torch"])
@pytest.mark.parametrize("radius", [None, 20.0])
@pytest.mark.parametrize(
    "kw",
    [{}, {"use_semantic_graph": False}, {"use_position_graph": False, "n_stgcn": 2},
     {"use_velocity_graph": False}, {"temporal_kernel": 5, "n_txpcnn": 3}, {"velocity_residual": True},
     {"velocity_residual": True, "residual_steps": 4},
     {"velocity_residual": True, "prior_mean_steps": (4, 1, 2, 1, 1, 1),
      "prior_accel_damping": (0.0, 0.5, 0.5, 0.75, 1.0, 0.0)},
     {"velocity_residual": True, "prior_net_hidden": 16},
     {"velocity_residual": True, "prior_net_hidden": 16, "graph_mean": False},
     {"velocity_residual": True, "graph_mean": False}],
)
def test_flat_forward_equals_padded_model(radius, kw, compiled):
    model = random_model(interaction_radius=radius, **kw)
    obs, cls, scene = scenes_of_agents()
    ref = padded_output(model, obs, cls, scene)
    src, dst = scene_edges(scene)
    if radius is not None:
        near = np.linalg.norm(obs[src, -1] - obs[dst, -1], axis=1) < radius
        src, dst = src[near], dst[near]
    out = flat_forward(model, torch.from_numpy(obs), torch.from_numpy(cls), src, dst, compiled=compiled)
    assert out.shape == ref.shape
    assert torch.allclose(out, ref, atol=2e-5), (out - ref).abs().max()


def test_supports_flat_only_for_agent_independent_txpcnn():
    assert supports_flat(random_model())
    assert not supports_flat(SFEMGCN(SFEMGCNConfig(txp_agent_kernel=3)))
    with pytest.raises(ValueError):
        flat_forward(SFEMGCN(SFEMGCNConfig()), torch.zeros(1, 8, 2), torch.zeros(1, dtype=torch.int64),
                     np.zeros(1, np.int64), np.zeros(1, np.int64))


def live_history(n: int = 120, seed: int = 1):
    rng = np.random.default_rng(seed)
    start = rng.uniform(0, 150, (n, 1, 2))
    hist = start + np.cumsum(rng.normal(0.5, 0.4, (n, 8, 2)), 1)
    return hist, rng.integers(0, 6, n)


def test_predictor_flat_equals_padded_path():
    model = random_model()
    hist, cls = live_history()
    kw = dict(samples=0, radius=15.0, max_scene=16)
    flat = Predictor(model, DataSpec("m", 0.4), flat=True, **kw).predict(hist, cls)
    padded = Predictor(model, DataSpec("m", 0.4), flat=False, jit=False, fold=False, **kw).predict(hist, cls)
    assert np.array_equal(flat.scene, padded.scene)
    assert flat.n_passes == 1
    assert np.abs(flat.mean - padded.mean).max() < 1e-4


def test_interaction_radius_makes_the_partition_exact():
    """With an interaction radius, neighbourhoods (components of the model's own graph) give the
    predictions of one graph over all agents; without one they do not."""
    hist, cls = live_history()
    for radius, exact in ((12.0, True), (None, False)):
        model = random_model(interaction_radius=radius)
        p = Predictor(model, DataSpec("m", 0.4), samples=0, radius=12.0, max_scene=8)
        p.always_partition = True
        parts = p.predict(hist, cls)
        one = Predictor(model, DataSpec("m", 0.4), samples=0, radius=None, flat=False, jit=False, fold=False)
        one_graph = one.predict(hist, cls, scene=np.zeros(len(hist), np.int64))
        assert parts.n_scenes > 1
        diff = np.abs(parts.mean - one_graph.mean).max()
        assert (diff < 1e-3) if exact else (diff > 1e-2), diff


def test_interaction_radius_config_is_validated():
    with pytest.raises(ValueError):
        SFEMGCNConfig(interaction_radius=0.0)


def test_graph_note_says_whether_neighbourhoods_are_exact():
    exact = Predictor(random_model(interaction_radius=12.0), DataSpec("m", 0.4)).graph_note
    approx = Predictor(random_model(), DataSpec("m", 0.4)).graph_note
    assert "exactly" in exact and "12 m" in exact and "edge-list" in exact
    assert "change its predictions" in approx
