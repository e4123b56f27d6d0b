"""Neighbourhood partition: radius components vs a brute-force oracle, size bound, edge cases."""

from __future__ import annotations

import numpy as np
import pytest

from sfem_sumo.partition import close_pairs, components, partition, union_find


def brute_components(xy: np.ndarray, radius: float) -> np.ndarray:
    """Slow oracle: dense distances + depth-first search, labels by smallest member."""
    n = len(xy)
    d = np.sqrt(((xy[:, None] - xy[None]) ** 2).sum(-1))
    adj = (d < radius) & ~np.eye(n, dtype=bool)
    label = np.full(n, -1)
    c = 0
    for s in range(n):
        if label[s] >= 0:
            continue
        stack, label[s] = [s], c
        while stack:
            u = stack.pop()
            for v in np.flatnonzero(adj[u]):
                if label[v] < 0:
                    label[v] = c
                    stack.append(v)
        c += 1
    return label


@pytest.mark.parametrize("seed", range(12))
def test_components_match_brute_force(seed):
    rng = np.random.default_rng(seed)
    n = int(rng.integers(2, 120))
    xy = rng.uniform(-50, rng.uniform(5, 300), (n, 2))
    if seed % 3 == 0:
        xy = np.round(xy / 5) * 5  # exact ties on the radius and duplicates
    radius = float(rng.choice([5.0, 7.5, rng.uniform(0.5, 40)]))
    assert np.array_equal(components(xy, radius), brute_components(xy, radius))


def test_close_pairs_are_exactly_the_pairs_within_radius():
    rng = np.random.default_rng(1)
    xy = rng.uniform(0, 60, (200, 2))
    i, j = close_pairs(xy, 6.0)
    got = {(min(a, b), max(a, b)) for a, b in zip(i.tolist(), j.tolist())}
    assert len(got) == len(i)  # each pair once
    d = np.sqrt(((xy[:, None] - xy[None]) ** 2).sum(-1))
    want = {(a, b) for a, b in zip(*np.nonzero(np.triu(d < 6.0, 1)))}
    assert got == want


def test_edge_cases():
    assert components(np.empty((0, 2)), 5.0).shape == (0,)
    assert components(np.array([[3.0, 4.0]]), 5.0).tolist() == [0]
    assert components(np.array([[0.0, 0], [4.9, 0], [20, 0]]), 5.0).tolist() == [0, 0, 1]
    assert components(np.array([[0.0, 0], [5.0, 0]]), 5.0).tolist() == [0, 1]  # strictly less
    assert partition(np.zeros((4, 2)), None).tolist() == [0, 0, 0, 0]
    assert union_find(4, np.array([3, 1]), np.array([2, 0])).tolist() == [0, 0, 1, 1]
    # a long chain needs many union-find rounds
    chain = np.stack([np.arange(500) * 1.0, np.zeros(500)], 1)[np.random.default_rng(0).permutation(500)]
    assert (components(chain, 1.5) == 0).all()


def test_partition_bounds_scene_size_and_keeps_small_components():
    rng = np.random.default_rng(3)
    jam = np.stack([np.arange(300) * 7.5, np.zeros(300)], 1)  # a 2.2 km queue: one component
    far = rng.uniform(0, 30, (20, 2)) + [0, 10_000]  # small groups far away
    xy = np.concatenate([jam, far])
    labels = partition(xy, 20.0, max_size=64)
    sizes = np.bincount(labels)
    assert sizes.max() <= 64 and labels.max() + 1 == len(sizes)  # dense labels
    far_labels = labels[300:]
    far_ref = components(far, 20.0)
    # the far agents' components are untouched (same grouping)
    assert len(set(zip(far_labels.tolist(), far_ref.tolist()))) == len(set(far_ref.tolist()))
    assert not set(far_labels.tolist()) & set(labels[:300].tolist())
    # coincident agents beyond the bound are chunked
    assert np.bincount(partition(np.zeros((10, 2)), 5.0, max_size=3)).max() <= 3
