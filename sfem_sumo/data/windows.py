"""Windowing by the evaluation protocol, vectorised, with an on-disk cache.

Protocol (``../shared/docs/model.md``; the published Multiclass-SGCN loader):

- slide a window of ``T_obs + T_pred`` (8 + 12 = 20) frames by one over each file's *distinct*
  frame indices (sorted);
- an agent qualifies for a window when it has a row at every one of the window's 20 frames
  (no gap);
- keep the window when at least ``min_agents`` (2) agents qualify.

Agents inside a window are ordered by agent id (as the published loader's ``np.unique``).
The result for a set of files is cached on disk as ``.npz``, keyed by the SHA-256 of the files'
contents and the protocol parameters, so a second run starts at once.
"""

from __future__ import annotations

import hashlib
import json
import logging
import os
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np

from sfem_sumo.constants import HORIZON_STEPS, OBS_STEPS
from sfem_sumo.data.trajectories import Trajectories, list_trajectory_files, read_trajectory_file

CACHE_FORMAT = 1


@dataclass(frozen=True)
class WindowConfig:
    """Window protocol. ``obs_len`` observed + ``pred_len`` future frames, ``min_agents`` per window."""

    obs_len: int = OBS_STEPS
    pred_len: int = HORIZON_STEPS
    min_agents: int = 2

    @property
    def seq_len(self) -> int:
        return self.obs_len + self.pred_len

    def __post_init__(self) -> None:
        if self.obs_len < 2 or self.pred_len < 1 or self.min_agents < 1:
            raise ValueError(f"invalid window config {self}")


@dataclass(frozen=True)
class WindowSet:
    """All windows of a data set, agents flattened (W windows, A agent-windows in total).

    Attributes:
        traj: (A, T, 2) float32 positions in data units, T = obs_len + pred_len.
        class_id: (A,) int64 class of each agent-window.
        agent_id: (A,) int64 agent id within its file.
        window_ptr: (W + 1,) int64; window w holds agents ``window_ptr[w]:window_ptr[w+1]``.
        window_file: (W,) int64 index into ``files``.
        window_start: (W,) int64 first frame index of each window.
        files: names of the source files.
        config: the window protocol used.
    """

    traj: np.ndarray
    class_id: np.ndarray
    agent_id: np.ndarray
    window_ptr: np.ndarray
    window_file: np.ndarray
    window_start: np.ndarray
    files: tuple[str, ...]
    config: WindowConfig

    @property
    def n_windows(self) -> int:
        return int(self.window_ptr.shape[0] - 1)

    @property
    def n_agents(self) -> int:
        return int(self.traj.shape[0])

    @property
    def window_sizes(self) -> np.ndarray:
        """(W,) number of agents in each window."""
        return np.diff(self.window_ptr)

    @property
    def agent_window(self) -> np.ndarray:
        """(A,) window index of each agent-window."""
        return np.repeat(np.arange(self.n_windows), self.window_sizes)

    def subset(self, windows: np.ndarray) -> WindowSet:
        """The windows with the given indices, in that order."""
        windows = np.asarray(windows, dtype=np.int64)
        sizes = self.window_sizes[windows]
        starts = self.window_ptr[windows]
        idx = np.repeat(starts - np.concatenate([[0], np.cumsum(sizes)[:-1]]), sizes) + np.arange(
            sizes.sum()
        )
        return WindowSet(
            traj=self.traj[idx],
            class_id=self.class_id[idx],
            agent_id=self.agent_id[idx],
            window_ptr=np.concatenate([[0], np.cumsum(sizes)]).astype(np.int64),
            window_file=self.window_file[windows],
            window_start=self.window_start[windows],
            files=self.files,
            config=self.config,
        )


def windows_of_trajectories(tr: Trajectories, config: WindowConfig) -> dict[str, np.ndarray]:
    """Windows of one file, vectorised. Returns the per-file arrays of :class:`WindowSet`."""
    L = config.seq_len
    frames, rank = np.unique(tr.frame, return_inverse=True)  # rank: (R,) index into distinct frames
    order = np.lexsort((rank, tr.agent_id))  # rows sorted by agent, then frame
    agent = tr.agent_id[order]
    r = rank[order]
    n = len(order)
    # A row starts a complete run of L frames when the row L-1 further on is the same agent and
    # exactly L-1 distinct frames later (rows of one agent have distinct frames, checked below).
    if n >= L:
        same = agent[L - 1 :] == agent[: n - L + 1]
        span = r[L - 1 :] - r[: n - L + 1] == L - 1
        starts = np.flatnonzero(same & span)  # (S,) row positions (in sorted order)
    else:
        starts = np.zeros(0, dtype=np.int64)
    dup = (agent[1:] == agent[:-1]) & (r[1:] == r[:-1])
    if dup.any():
        from sfem_sumo.errors import DataFormatError

        k = int(np.flatnonzero(dup)[0])
        raise DataFormatError(
            f"{tr.source}: agent {int(agent[k])} has two rows at frame {int(frames[r[k]])}"
        )
    start_rank = r[starts]  # (S,) window start (distinct-frame index) of each candidate
    counts = np.bincount(start_rank, minlength=len(frames))
    good = counts >= config.min_agents
    keep = good[start_rank]
    starts, start_rank = starts[keep], start_rank[keep]
    # Sort candidates by window, then agent id (agents already sorted within equal windows).
    by_window = np.argsort(start_rank, kind="stable")
    starts, start_rank = starts[by_window], start_rank[by_window]
    rows = order[starts[:, None] + np.arange(L)[None, :]]  # (A, L) original row indices
    window_ranks, sizes = np.unique(start_rank, return_counts=True)
    return {
        "traj": tr.xy[rows].astype(np.float32),  # (A, L, 2)
        "class_id": tr.class_id[rows[:, 0]],
        "agent_id": tr.agent_id[rows[:, 0]],
        "sizes": sizes.astype(np.int64),
        "window_start": frames[window_ranks].astype(np.int64),
    }


def _cache_key(files: list[Path], config: WindowConfig) -> str:
    h = hashlib.sha256()
    h.update(json.dumps({"format": CACHE_FORMAT, **asdict(config)}, sort_keys=True).encode())
    for f in files:
        h.update(f.name.encode())
        h.update(hashlib.sha256(f.read_bytes()).digest())
    return h.hexdigest()[:32]


def default_cache_dir() -> Path:
    """``$SFEM_SUMO_CACHE`` or ``~/.cache/sfem-sumo``."""
    env = os.environ.get("SFEM_SUMO_CACHE")
    return Path(env) if env else Path.home() / ".cache" / "sfem-sumo"


def window_set_from_parts(parts: list[dict[str, np.ndarray]], names: tuple[str, ...], config: WindowConfig) -> WindowSet:
    """One :class:`WindowSet` from per-file results of :func:`windows_of_trajectories`."""
    sizes = np.concatenate([p["sizes"] for p in parts]) if parts else np.zeros(0, np.int64)
    return WindowSet(
        traj=np.concatenate([p["traj"] for p in parts]),
        class_id=np.concatenate([p["class_id"] for p in parts]),
        agent_id=np.concatenate([p["agent_id"] for p in parts]),
        window_ptr=np.concatenate([[0], np.cumsum(sizes)]).astype(np.int64),
        window_file=np.concatenate(
            [np.full(len(p["sizes"]), i, dtype=np.int64) for i, p in enumerate(parts)]
        ),
        window_start=np.concatenate([p["window_start"] for p in parts]),
        files=names,
        config=config,
    )


def build_windows(files: list[Path], config: WindowConfig) -> WindowSet:
    """Read, validate and window the given trajectory files (no cache)."""
    parts = [windows_of_trajectories(read_trajectory_file(f), config) for f in files]
    return window_set_from_parts(parts, tuple(f.name for f in files), config)


def load_windows(
    data_dir: str | Path, config: WindowConfig = WindowConfig(), cache_dir: Path | None = None
) -> WindowSet:
    """Windows of every ``*.txt`` file in ``data_dir``, from the cache when the files are unchanged.

    ``cache_dir=None`` uses :func:`default_cache_dir`. :func:`build_windows` bypasses the cache.
    """
    files = list_trajectory_files(data_dir)
    cache_dir = default_cache_dir() if cache_dir is None else Path(cache_dir)
    path = cache_dir / "windows" / f"{_cache_key(files, config)}.npz"
    if path.is_file():
        try:
            with np.load(path, allow_pickle=False) as z:
                cached = WindowSet(
                    traj=z["traj"],
                    class_id=z["class_id"],
                    agent_id=z["agent_id"],
                    window_ptr=z["window_ptr"],
                    window_file=z["window_file"],
                    window_start=z["window_start"],
                    files=tuple(str(s) for s in z["files"]),
                    config=config,
                )
            if len(cached.window_ptr) and int(cached.window_ptr[-1]) > len(cached.traj):
                raise ValueError("window pointers beyond the trajectories")
            return cached
        except Exception as exc:  # noqa: BLE001 - BadZipFile, EOFError, zlib errors, ...: rebuild
            logging.getLogger(__name__).warning(
                "window cache %s is corrupt (%s); rebuilding it", path, type(exc).__name__
            )
            try:
                path.unlink(missing_ok=True)
            except OSError:
                pass  # a read-only cache: the entry is rebuilt in memory only
    ws = build_windows(files, config)
    from sfem_sumo import io
    from sfem_sumo.errors import WriteError

    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        io.atomic_write(path, lambda fh: np.savez(
            fh,
            traj=ws.traj,
            class_id=ws.class_id,
            agent_id=ws.agent_id,
            window_ptr=ws.window_ptr,
            window_file=ws.window_file,
            window_start=ws.window_start,
            files=np.asarray(ws.files),
        ))
    except (OSError, WriteError):
        pass  # caching is an optimisation; a read-only home (or a full disk) must not stop the run
    return ws


def concat_windows(sets: list[WindowSet]) -> WindowSet:
    """One window set from several (e.g. the train splits of several scenarios), in order."""
    if len(sets) == 1:
        return sets[0]
    offsets = np.cumsum([0] + [len(s.files) for s in sets[:-1]])
    sizes = np.concatenate([s.window_sizes for s in sets])
    return WindowSet(
        traj=np.concatenate([s.traj for s in sets]),
        class_id=np.concatenate([s.class_id for s in sets]),
        agent_id=np.concatenate([s.agent_id for s in sets]),
        window_ptr=np.concatenate([[0], np.cumsum(sizes)]).astype(np.int64),
        window_file=np.concatenate([s.window_file + o for s, o in zip(sets, offsets)]),
        window_start=np.concatenate([s.window_start for s in sets]),
        files=tuple(f for s in sets for f in s.files),
        config=sets[0].config,
    )


def load_window_dirs(
    dirs: list[str | Path], config: WindowConfig = WindowConfig(), cache_dir: Path | None = None
) -> WindowSet:
    """Windows of several data directories, concatenated (each cached on its own)."""
    return concat_windows([load_windows(d, config, cache_dir) for d in dirs])


def thin_windows(ws: WindowSet, stride: int) -> WindowSet:
    """Keep the windows whose start frame is a multiple of ``stride`` (1 keeps all).

    Windows sliding by one frame overlap in 19 of 20 frames; on long synthetic runs a stride
    cuts training cost with little loss of information.
    """
    if stride < 1:
        raise ValueError("stride must be >= 1")
    if stride == 1:
        return ws
    return ws.subset(np.flatnonzero(ws.window_start % stride == 0))


def split_windows_by_radius(ws: WindowSet, radius: float, max_size: int | None = None) -> WindowSet:
    """Split every window into neighbourhoods, as the live loop does.

    Agents closer than ``radius`` at the last observed frame (chained) stay in one scene
    (:func:`sfem_sumo.partition.partition`, with its ``max_size`` bound). Single agents become
    scenes of one. Used for synthetic SUMO data, where a whole network is one "window".
    """
    from sfem_sumo.partition import partition

    obs_last = ws.traj[:, ws.config.obs_len - 1]  # (A, 2)
    labels = np.zeros(ws.n_agents, dtype=np.int64)
    offset = 0
    for w in range(ws.n_windows):  # per window: partition needs each window's own geometry
        lo, hi = ws.window_ptr[w], ws.window_ptr[w + 1]
        lab = partition(obs_last[lo:hi], radius, max_size)
        labels[lo:hi] = lab + offset
        offset += int(lab.max()) + 1
    order = np.lexsort((np.arange(ws.n_agents), labels))  # group agents by new scene, stable
    labels_sorted = labels[order]
    sizes = np.bincount(labels_sorted)
    parent = ws.agent_window[order]
    first = np.concatenate([[0], np.cumsum(sizes)[:-1]])
    return WindowSet(
        traj=ws.traj[order],
        class_id=ws.class_id[order],
        agent_id=ws.agent_id[order],
        window_ptr=np.concatenate([[0], np.cumsum(sizes)]).astype(np.int64),
        window_file=ws.window_file[parent[first]],
        window_start=ws.window_start[parent[first]],
        files=ws.files,
        config=ws.config,
    )
