"""Batches of scenes of different sizes: padded dense tensors with an agent mask.

Training and evaluation never loop over scenes in Python: a batch of B windows becomes arrays of
shape (B, T, N, 2) with N the largest scene in the batch and ``mask`` marking real agents.
Batches are formed from windows of similar size (bucketing) so that padding stays small.
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass

import numpy as np
import torch

from sfem_sumo.data.windows import WindowSet


@dataclass(frozen=True)
class Batch:
    """A padded batch of scenes, in data units.

    Attributes:
        obs: (B, T_obs, N, 2) observed positions.
        fut: (B, T_pred, N, 2) future positions (zeros where unknown, e.g. live prediction).
        class_id: (B, N) int64 class ids (0 at padding).
        mask: (B, N) bool, True for real agents.
        agent_index: (B, N) int64 index of each agent in the source's flat agent order, -1 at padding.
    """

    obs: torch.Tensor
    fut: torch.Tensor
    class_id: torch.Tensor
    mask: torch.Tensor
    agent_index: torch.Tensor

    def to(self, device: torch.device | str) -> Batch:
        return Batch(*(t.to(device) for t in (self.obs, self.fut, self.class_id, self.mask, self.agent_index)))

    @property
    def n_agents(self) -> int:
        return int(self.mask.sum())


def collate_windows(ws: WindowSet, windows: np.ndarray) -> Batch:
    """Padded batch of the given window indices of ``ws`` (vectorised, no loop over windows)."""
    windows = np.asarray(windows, dtype=np.int64)
    sizes = ws.window_sizes[windows]  # (B,)
    B, N = len(windows), int(sizes.max())
    T_obs = ws.config.obs_len
    slot = np.arange(N)[None, :]  # (1, N)
    mask = slot < sizes[:, None]  # (B, N)
    flat = np.where(mask, ws.window_ptr[windows][:, None] + slot, -1)  # (B, N)
    traj = np.zeros((B, N, ws.config.seq_len, 2), dtype=np.float32)
    traj[mask] = ws.traj[flat[mask]]
    cls = np.zeros((B, N), dtype=np.int64)
    cls[mask] = ws.class_id[flat[mask]]
    traj_t = torch.from_numpy(traj).permute(0, 2, 1, 3)  # (B, T, N, 2)
    return Batch(
        obs=traj_t[:, :T_obs].contiguous(),
        fut=traj_t[:, T_obs:].contiguous(),
        class_id=torch.from_numpy(cls),
        mask=torch.from_numpy(mask),
        agent_index=torch.from_numpy(flat),
    )


def batch_from_arrays(obs: np.ndarray, class_id: np.ndarray, scene_of_agent: np.ndarray, pred_len: int) -> Batch:
    """Padded batch from flat live arrays: obs (A, T_obs, 2), class_id (A,), scene id per agent (A,).

    Scenes are ordered by id; agents keep their given order inside a scene.
    """
    scene_ids, inverse, sizes = np.unique(scene_of_agent, return_inverse=True, return_counts=True)
    order = np.argsort(inverse, kind="stable")
    B, N = len(scene_ids), int(sizes.max()) if len(sizes) else 0
    slot = np.arange(N)[None, :]
    mask = slot < sizes[:, None]
    flat = np.full((B, N), -1, dtype=np.int64)
    flat[mask] = order
    T_obs = obs.shape[1]
    o = np.zeros((B, N, T_obs, 2), dtype=np.float32)
    o[mask] = obs[flat[mask]]
    c = np.zeros((B, N), dtype=np.int64)
    c[mask] = class_id[flat[mask]]
    return Batch(
        obs=torch.from_numpy(o).permute(0, 2, 1, 3).contiguous(),
        fut=torch.zeros((B, pred_len, N, 2), dtype=torch.float32),
        class_id=torch.from_numpy(c),
        mask=torch.from_numpy(mask),
        agent_index=torch.from_numpy(flat),
    )


def bucketed_batches(
    sizes: np.ndarray, batch_size: int, rng: np.random.Generator | None = None, max_pairs: int | None = None
) -> Iterator[np.ndarray]:
    """Window indices grouped into batches of similar scene size.

    With ``rng`` (training): windows are sorted by size with random tie-breaking, cut into batches
    and the batch order shuffled. Without (evaluation): deterministic, by size.

    ``max_pairs``: a batch of B windows padded to N agents holds B * N * N pair entries per step;
    batches of large scenes are cut shorter than ``batch_size`` so that this stays at most
    ``max_pairs`` (at least one window per batch), which bounds the memory of a forward pass.
    """
    n = len(sizes)
    if rng is None:
        order = np.argsort(sizes, kind="stable")
    else:
        order = np.lexsort((rng.random(n), sizes))
    if max_pairs is None:
        batches = [order[i : i + batch_size] for i in range(0, n, batch_size)]
    else:
        sorted_sizes = np.asarray(sizes, dtype=np.int64)[order]
        batches, i = [], 0
        while i < n:  # sizes ascend along ``order``, so pairs of windows i..j grow with j
            candidate = sorted_sizes[i : i + batch_size]
            pairs = np.arange(1, len(candidate) + 1) * candidate**2  # (b,) of the batches i..i+b-1
            stop = i + max(1, int(np.searchsorted(pairs, max_pairs, side="right")))
            batches.append(order[i:stop])
            i = stop
    if rng is not None:
        batches = [batches[i] for i in rng.permutation(len(batches))]
    yield from batches


def pinned_batches(sizes: np.ndarray, batch_size: int, seed: int) -> list[np.ndarray]:
    """Training batches built once per seed: windows sorted by size with ties broken by
    ``default_rng([seed])``, cut into batches of ``batch_size`` (in size order).

    Training reuses them every epoch in the order :func:`epoch_order` gives, so everything that
    depends only on the data can be computed once per dataset.
    """
    rng = np.random.default_rng([seed])
    order = np.lexsort((rng.random(len(sizes)), sizes))
    return [order[i : i + batch_size] for i in range(0, len(sizes), batch_size)]


def epoch_order(n_batches: int, seed: int, epoch: int) -> np.ndarray:
    """(n_batches,) the batch order of epoch ``epoch``: a permutation drawn from
    ``default_rng([seed, epoch])``, so a resumed run visits the batches as an uninterrupted one."""
    return np.random.default_rng([seed, epoch]).permutation(n_batches)
