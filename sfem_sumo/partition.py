"""Neighbourhoods of a large scene: connected components of the graph "distance < radius".

The live loop predicts every agent of a tick in one padded batch. Feeding all N agents of a big
network as one graph costs O(N²) (every layer of the model builds dense N×N adjacencies), so the
agents are split into neighbourhoods, one scene each:

- :func:`components` - connected components of the radius graph at the last observed tick,
  found with a uniform grid (cell size = radius, only the 3×3 neighbouring cells are compared)
  and a vectorised union-find (hooking of roots + full path compression, repeated until no edge
  joins two components). Memory and time grow with the number of close pairs, about linearly
  with N at a fixed density; no N×N matrix is ever formed.
- :func:`partition` - the same, with an optional bound on scene size: a component larger than
  ``max_size`` is split again with half the radius (recursively), and, once the radius is too
  small to help, into spatially sorted chunks. Only components above the bound are touched, so
  predictions for the others are exactly those of the components on their own.
- :func:`close_pairs` - the candidate pairs themselves (i < j, distance < radius).

Everything is numpy, except the walk over the grid's cells (a compiled loop,
:func:`~sfem_sumo.nets.kernels.grid_pairs`; ``compiled=False`` gives the numpy version, which
looks the five neighbour cells of all points up at once); there is no Python loop over agents
(only over the union-find rounds, O(log N) of them in practice).
"""

from __future__ import annotations

import numpy as np

#: Neighbour cell offsets compared with each cell (the cell itself and half of its 8
#: neighbours; the other half is covered from the other side).
_OFFSETS = ((0, 0), (1, -1), (1, 0), (1, 1), (0, 1))


def close_pairs(xy: np.ndarray, radius: float, compiled: bool = True) -> tuple[np.ndarray, np.ndarray]:
    """All pairs ``(i, j)``, ``i != j``, with ``||xy_i - xy_j|| < radius``, each pair once.

    Args:
        xy: (N, 2) positions.
        radius: positive distance.
        compiled: walk the grid's cells with the compiled
            :func:`~sfem_sumo.nets.kernels.grid_pairs` (the same pairs in the same order;
            several times faster than the numpy candidate arrays).

    Returns:
        ``(i, j)``: two (P,) int64 arrays.
    """
    xy = np.asarray(xy, dtype=np.float64).reshape(-1, 2)
    n = xy.shape[0]
    empty = np.empty(0, dtype=np.int64)
    if n < 2:
        return empty, empty
    if not radius > 0:
        raise ValueError(f"radius must be positive, got {radius}")
    cell = np.floor((xy - xy.min(0)) / radius).astype(np.int64)  # (N, 2) >= 0
    width = int(cell[:, 1].max()) + 3  # room for offsets -1..+1 without wrapping
    key = (cell[:, 0] + 1) * width + (cell[:, 1] + 1)  # (N,)
    order = np.argsort(key, kind="stable")
    sorted_key = key[order]
    offsets = np.array([dx * width + dy for dx, dy in _OFFSETS], dtype=np.int64)  # (5,)
    if compiled:
        from sfem_sumo.nets.kernels import grid_pairs

        return grid_pairs(np.ascontiguousarray(xy), float(radius), key, order.astype(np.int64), sorted_key, offsets)
    # all five neighbour cells of every point at once: (N·5,) targets, (N·5,) runs in sorted_key
    target = (key[:, None] + offsets[None, :]).reshape(-1)
    lo = np.searchsorted(sorted_key, target, side="left")
    count = np.searchsorted(sorted_key, target, side="right") - lo  # (N·5,)
    total = int(count.sum())
    if total == 0:
        return empty, empty
    run = np.repeat(np.arange(len(target)), count)  # (P,) which (point, offset) each candidate is
    start = np.cumsum(count) - count  # (N·5,) first candidate of each run
    dst = order[lo[run] + np.arange(total) - start[run]]
    src = run // len(_OFFSETS)
    same_cell = run % len(_OFFSETS) == 0  # offset (0, 0): each unordered pair once, no self pairs
    keep = ~same_cell | (src < dst)
    src, dst = src[keep], dst[keep]
    d = xy[src] - xy[dst]
    near = (d * d).sum(1) < radius * radius
    return src[near], dst[near]


def union_find(n: int, i: np.ndarray, j: np.ndarray) -> np.ndarray:
    """Component labels 0..C-1 of the graph on ``n`` nodes with edges ``(i, j)``.

    Labels are numbered in order of each component's smallest node index.
    """
    parent = np.arange(n, dtype=np.int64)
    i = np.asarray(i, dtype=np.int64)
    j = np.asarray(j, dtype=np.int64)
    while i.size:
        pi, pj = parent[i], parent[j]  # roots (parent is fully compressed)
        differ = pi != pj
        if not differ.any():
            break
        i, j, pi, pj = i[differ], j[differ], pi[differ], pj[differ]  # finished edges never return
        hi, lo = np.maximum(pi, pj), np.minimum(pi, pj)
        np.minimum.at(parent, hi, lo)  # hook each root under its smallest neighbouring root
        while True:  # full path compression
            grand = parent[parent]
            if np.array_equal(grand, parent):
                break
            parent = grand
    _, labels = np.unique(parent, return_inverse=True)
    return labels.astype(np.int64).reshape(n)


def components(xy: np.ndarray, radius: float) -> np.ndarray:
    """(N,) component label of each agent in the graph "distance < radius" (0..C-1)."""
    xy = np.asarray(xy, dtype=np.float64).reshape(-1, 2)
    i, j = close_pairs(xy, radius)
    return union_find(xy.shape[0], i, j)


def partition(xy: np.ndarray, radius: float | None, max_size: int | None = None) -> np.ndarray:
    """(N,) scene label of each agent: radius components, large ones split to ``max_size``.

    ``radius=None`` puts every agent in one scene (then ``max_size`` is ignored). Labels are
    0..S-1. Components of at most ``max_size`` agents are exactly the radius components.
    """
    xy = np.asarray(xy, dtype=np.float64).reshape(-1, 2)
    n = xy.shape[0]
    if radius is None:
        return np.zeros(n, dtype=np.int64)
    labels = components(xy, radius)
    if max_size is None or n <= max_size:
        return labels
    if max_size < 1:
        raise ValueError("max_size must be >= 1")
    sizes = np.bincount(labels)
    big = np.flatnonzero(sizes > max_size)
    if big.size == 0:
        return labels
    out = labels.copy()
    next_label = int(labels.max()) + 1
    for b in big:  # few: each holds more than max_size agents
        members = np.flatnonzero(labels == b)
        if radius > 1.0:
            sub = partition(xy[members], radius / 2.0, max_size)
        else:  # agents packed closer than the bound allows: chunk along the longer axis
            pts = xy[members]
            axis = int(np.argmax(np.ptp(pts, axis=0)))
            rank = np.empty(len(members), dtype=np.int64)
            rank[np.argsort(pts[:, axis], kind="stable")] = np.arange(len(members))
            sub = rank // max_size
        out[members] = sub + next_label
        next_label += int(sub.max()) + 1
    _, dense = np.unique(out, return_inverse=True)
    return dense.astype(np.int64).reshape(n)
