"""The compiled kernels of the edge-list pass (sfem_sumo.nets.kernels): hand cases and loop or
torch oracles. The whole compiled pass against the padded model is in tests/test_flat.py."""

from __future__ import annotations

import numpy as np
import torch

from sfem_sumo.nets.kernels import (
    add_rotated_back,
    edge_kernels,
    graph_conv,
    normalise_adjacency,
    path_errors,
    prior_inputs,
    semantic_edges,
)
from sfem_sumo.nets.layers import kinematic_prior
from sfem_sumo.nets.prior import LearnedPrior


def per_agent(xy: np.ndarray) -> np.ndarray:
    """(A, T, 2) -> the kernels' (A, 2, T) float32 layout."""
    return np.ascontiguousarray(np.asarray(xy, np.float32).transpose(0, 2, 1))


def test_edge_kernels_hand_case():
    """3-4-5 triangle: 1/5; the same point: 0; closer than eps: 1/eps. Velocities apart."""
    pos = per_agent([[[0.0, 0.0]], [[3.0, 4.0]], [[0.0, 0.05]]])  # (3, 2, T=1)
    vel = per_agent([[[1.0, 0.0]], [[1.0, 0.0]], [[0.0, 2.0]]])
    src = np.array([0, 1, 0, 0], np.int64)
    dst = np.array([1, 0, 0, 2], np.int64)
    k = edge_kernels(pos, vel, src, dst, np.float32(0.1))  # (2, T, E)
    assert np.allclose(k[0, 0], [0.2, 0.2, 0.0, 10.0])
    assert np.allclose(k[1, 0], [0.0, 0.0, 0.0, 1 / np.sqrt(5.0)])


def test_semantic_edges_hand_case():
    cls = np.array([0, 2], np.int64)
    row, col = np.array([1.0, 0.0, -3.0], np.float32), np.array([0.5, 0.0, 1.0], np.float32)
    out = semantic_edges(cls, np.array([0, 1], np.int64), np.array([1, 0], np.int64), row, col,
                         np.float32(0.25), np.float32(0.1))
    assert np.allclose(out, [1.0 + 1.0 + 0.25, 0.1 * (-3.0 + 0.5 + 0.25)])


def random_edges(n_agents: int, n_pairs: int, seed: int):
    """Both directions of random pairs plus every self pair, sorted by (dst, src), no repeats."""
    rng = np.random.default_rng(seed)
    i, j = rng.integers(0, n_agents, (2, n_pairs))
    keep = i != j
    pairs = {(int(a), int(b)) for a, b in zip(i[keep], j[keep])}
    pairs |= {(b, a) for a, b in pairs} | {(a, a) for a in range(n_agents)}
    src, dst = np.array(sorted(pairs, key=lambda p: (p[1], p[0])), np.int64).T
    return np.ascontiguousarray(src), np.ascontiguousarray(dst)


def test_normalise_adjacency_equals_the_dense_formula():
    A, T = 7, 3
    src, dst = random_edges(A, 10, seed=1)
    w = np.random.default_rng(2).uniform(0.1, 2.0, (T, len(src))).astype(np.float32)
    got = normalise_adjacency(w.copy(), src, dst, A)
    for t in range(T):
        dense = np.zeros((A, A))
        dense[src, dst] = w[t]
        d = dense.sum(1) ** -0.5  # row sums over each source's edges
        expected = (d[:, None] * dense * d[None, :])[src, dst]
        assert np.allclose(got[t], expected, rtol=1e-5)


def test_graph_conv_equals_a_loop_oracle():
    A, T, C = 9, 4, 3
    src, dst = random_edges(A, 12, seed=3)
    rng = np.random.default_rng(4)
    adj = rng.uniform(0, 1, (T, len(src))).astype(np.float32)
    h = rng.normal(0, 1, (C, T * A)).astype(np.float32)
    shift = rng.normal(0, 1, C).astype(np.float32)
    got = graph_conv(h, adj, src, dst, A, shift, np.float32(0.25))
    expected = np.zeros((C, T * A))
    for c in range(C):
        for t in range(T):
            for e in range(len(src)):
                expected[c, t * A + dst[e]] += adj[t, e] * h[c, t * A + src[e]]
    expected += shift[:, None]
    expected = np.where(expected >= 0, expected, 0.25 * expected)
    assert np.allclose(got, expected, atol=1e-5)
    assert graph_conv(h[:, :0], adj[:, :0], src[:0], dst[:0], 0, shift, np.float32(0.25)).shape == (C, 0)


def test_prior_inputs_equal_the_torch_prior():
    """Base path, features and frames of the learned prior, standing agents included."""
    A, T, P = 50, 8, 12
    rng = np.random.default_rng(5)
    vel = rng.normal(0, 1, (A, T, 2)).astype(np.float32)
    vel[:, 0] = 0.0
    vel[:5] = 0.0  # standing: world axes, zero speed
    vel[5:8, -2:] = 0.0  # stopped in the last two steps only
    cls = rng.integers(0, 6, A)
    steps, damping, lag = (4, 1, 2, 1, 3, 1), (0.0, 0.5, 0.5, 0.75, 1.0, 0.0), 2
    net = LearnedPrior(T, P, 6, hidden=8)
    base, feats, frames = prior_inputs(vel, cls.astype(np.int64), np.array(steps, np.int64),
                                       np.array(damping, np.float32), lag, P,
                                       np.array(net.base_steps, np.int64), 6)
    v, c = torch.from_numpy(vel), torch.from_numpy(cls)
    ref_base = kinematic_prior(v, c, steps, damping, lag, P)
    ref_feats, ref_frames = net.features(v, c, ref_base)
    assert np.allclose(base, ref_base.numpy(), atol=1e-5)
    assert np.allclose(feats, ref_feats.numpy(), atol=1e-5)
    assert np.allclose(frames, ref_frames.numpy(), atol=1e-6)
    corr = rng.normal(0, 1, (A, P, 2)).astype(np.float32)
    ref = ref_base + torch.einsum("aji,atj->ati", ref_frames, torch.from_numpy(corr))
    assert np.allclose(add_rotated_back(base, frames, corr), ref.numpy(), atol=1e-5)


def test_path_errors_equal_numpy_and_keep_nan():
    rng = np.random.default_rng(6)
    K, A, T, V = 4, 6, 12, 10
    samples = rng.normal(0, 5, (K, A, T, 2)).astype(np.float32)
    truth = rng.normal(0, 5, (A, T, 2)).astype(np.float32)
    truth[2] = np.nan  # an unscored agent
    ade, fde = path_errors(samples[:, :, :V], np.ascontiguousarray(truth[:, :V]), V)
    d = np.linalg.norm(samples[:, :, :V] - truth[None, :, :V], axis=-1)  # (K, A, V)
    ok = np.arange(A) != 2
    assert np.allclose(ade[:, ok], d.mean(2)[:, ok], rtol=1e-5)
    assert np.allclose(fde[:, ok], d[:, :, -1][:, ok], rtol=1e-6)
    assert np.isnan(ade[:, 2]).all() and np.isnan(fde[:, 2]).all()


def test_grid_pairs_equal_the_numpy_walk_in_order():
    """The compiled walk over the grid gives close_pairs' numpy pairs in the same order, with the
    dense cell table (a compact crowd) and with the binary search (one far outlier)."""
    from sfem_sumo.partition import close_pairs

    rng = np.random.default_rng(7)
    compact = rng.uniform(0, 200, (400, 2))
    sparse = np.concatenate([compact, [[1e6, 1e6], [1e6 + 3.0, 1e6]]])
    for xy in (compact, sparse):
        fast = close_pairs(xy, 12.0, compiled=True)
        slow = close_pairs(xy, 12.0, compiled=False)
        assert len(fast[0]) > 100
        assert all(np.array_equal(a, b) for a, b in zip(fast, slow))
    assert (399 + 1, 399 + 2) in set(zip(*close_pairs(sparse, 12.0)))


def test_shifted_uniforms_equal_the_torch_expression_bit_for_bit():
    from sfem_sumo.nets.kernels import shifted_uniforms

    g = torch.Generator().manual_seed(8)
    points = torch.rand((20, 2), generator=g, dtype=torch.float64)
    shift = torch.rand((300, 2), generator=g, dtype=torch.float64)
    shift[:3] = torch.tensor([[0.0, 1.0 - 1e-9], [1.0 - points[0, 0].item(), 0.5], [1e-12, 0.0]], dtype=torch.float64)
    u = points[:, None, :] + shift[None]  # (K, A, 2)
    u -= (u >= 1.0).to(u.dtype)
    u.clamp_(1e-7, 1.0 - 1e-7).mul_(2.0).sub_(1.0)
    assert torch.equal(torch.from_numpy(shifted_uniforms(points.numpy(), shift.numpy())), u.permute(2, 0, 1))


def test_warm_up_leaves_the_run_s_draws_and_stage_times_alone():
    """A predictor warmed up draws the same samples as one that was not, and its first tick's
    stage times are its own."""
    from sfem_sumo.predict import Predictor
    from sfem_sumo.resources import default_checkpoint

    hist = np.cumsum(np.random.default_rng(9).normal(0.5, 0.3, (12, 8, 2)), 1) + np.arange(12)[:, None, None] * 4.0
    cls = np.arange(12) % 3
    cold = Predictor.from_checkpoint(default_checkpoint(), samples=5, seed=3)
    warm = Predictor.from_checkpoint(default_checkpoint(), samples=5, seed=3)
    assert warm.warm_up() >= 0.0
    assert warm.stage_clock.take() == {}
    a, b = cold.predict(hist, cls), warm.predict(hist, cls)
    assert np.array_equal(a.samples, b.samples) and np.array_equal(a.mean, b.mean)
