"""Training windows with road context: what the road-aware head learns from.

Each window is one agent at one tick t0 of a SUMO run: its last 8 tick positions (t0-7 .. t0),
its observable road context at t0 (:class:`~sfem_sumo.sim.road.RoadContext`, read as in
``sfem-sumo run``) and its true next 12 tick positions (t0+1 .. t0+12). Agents that were not
present (on the same track) at all 20 ticks are left out, as the online scorer leaves them
unscored. Positions and paths are stored relative to the agent's position at t0 (float32; the
paths float16, centimetres at 100 m), so a window's numbers do not depend on where the network
lies.

``sfem-sumo road-data SCENARIO... --seeds A:B --duration S --out FILE.npz`` writes them; the
file is one ``.npz`` of arrays with the window count as first axis (:data:`FIELDS`).
"""

from __future__ import annotations

import dataclasses
from collections import deque
from pathlib import Path

import numpy as np

from sfem_sumo.sim.config import SimConfig
from sfem_sumo.sim.road import RoadContext
from sfem_sumo.sim.simulator import Simulator

OBS, FUT = 8, 12
#: arrays of a window file besides the road context's own fields (``road_<name>``)
FIELDS = ("obs", "truth", "class_id", "scenario", "seed", "tick")


def windows_of(snaps: list, stride_ok: bool = True, lanes_only: bool = True) -> dict[str, np.ndarray] | None:
    """The windows of the agents at ``snaps[OBS - 1]`` (its t0) from 20 consecutive snapshots
    (``lanes_only``: only agents with a lane ahead, the road head's).

    Returns arrays (n first) or ``None`` when no agent was present at all 20 ticks."""
    assert len(snaps) == OBS + FUT
    now = snaps[OBS - 1]
    if now.road is None or not len(now) or not stride_ok:
        return None
    tids = now.track_ids
    xy = np.full((len(tids), OBS + FUT, 2), np.nan)
    for k, snap in enumerate(snaps):
        rows = np.searchsorted(snap.track_ids, tids)
        rows = np.minimum(rows, max(len(snap.track_ids) - 1, 0))
        found = (snap.track_ids[rows] == tids) if len(snap.track_ids) else np.zeros(len(tids), bool)
        xy[found, k] = snap.xy[rows[found]]
    keep = np.isfinite(xy).all(axis=(1, 2))
    if lanes_only:
        keep &= now.road.path_count > 0
    if not keep.any():
        return None
    xy = xy[keep]
    origin = xy[:, OBS - 1 : OBS]  # (n, 1, 2) the position at t0
    road = now.road.take(keep)
    out = {"obs": (xy[:, :OBS] - origin).astype(np.float32), "truth": (xy[:, OBS:] - origin).astype(np.float32),
           "class_id": now.class_id[keep].astype(np.int8), "tick": np.full(int(keep.sum()), now.tick, np.int32)}
    for f in dataclasses.fields(road):
        v = getattr(road, f.name)
        if f.name == "paths":
            v = (v - origin[:, :, None, :].astype(np.float32)).astype(np.float16)  # (n, C, P, 2)
        elif f.name == "crossing_offset":
            v = v.astype(np.float16)
        out[f"road_{f.name}"] = v
    return out


def collect(scenario: str | Path, seed: int, duration: float, stride: int = 10, progress=None,
            lanes_only: bool = True) -> dict[str, np.ndarray]:
    """Windows of one SUMO run (``duration`` simulated seconds), every ``stride``-th tick as t0."""
    parts: list[dict[str, np.ndarray]] = []
    recent: deque = deque(maxlen=OBS + FUT)
    cfg = SimConfig(scenario, seed=seed, road_context=True)
    with Simulator(cfg) as sim:
        ticks = int(round(duration / 0.4))
        for _ in range(ticks):
            if sim.is_over:
                break
            recent.append(sim.step())
            if progress is not None:
                progress(1)
            if len(recent) == OBS + FUT:
                w = windows_of(list(recent), stride_ok=recent[OBS - 1].tick % stride == 0, lanes_only=lanes_only)
                if w is not None:
                    parts.append(w)
    if not parts:
        return {}
    out = {k: np.concatenate([p[k] for p in parts]) for k in parts[0]}
    n = len(out["obs"])
    out["scenario"] = np.full(n, Path(scenario).stem)
    out["seed"] = np.full(n, seed, np.int32)
    return out


def merge(blocks: list[dict[str, np.ndarray]]) -> dict[str, np.ndarray]:
    """Window blocks concatenated (empty blocks skipped)."""
    blocks = [b for b in blocks if b]
    if not blocks:
        return {}
    return {k: np.concatenate([b[k] for b in blocks]) for k in blocks[0]}


def load_windows(path: str | Path) -> dict[str, np.ndarray]:
    """A window file as arrays (no pickled objects allowed); :class:`UserError` naming the file
    when it is not one ``sfem-sumo road-data`` wrote."""
    import zipfile

    from sfem_sumo.errors import UserError

    try:
        with np.load(path, allow_pickle=False) as z:
            out = {k: z[k] for k in z.files}
    except (OSError, ValueError, EOFError, zipfile.BadZipFile) as exc:
        raise UserError(f"{path}: not a readable window file ({type(exc).__name__}); write one with sfem-sumo road-data") from None
    missing = [k for k in ("obs", "truth", "class_id", "road_paths", "road_path_count") if k not in out]
    if missing:
        raise UserError(f"{path}: not a window file of sfem-sumo road-data (no {', '.join(missing)})")
    return out


def road_of(windows: dict[str, np.ndarray], rows=slice(None)) -> RoadContext:
    """The road context of some windows, paths relative to each window's t0 position (float32)."""
    values = {}
    n = len(windows["obs"][rows])
    for f in dataclasses.fields(RoadContext):
        if f"road_{f.name}" not in windows:  # a file from before the field existed: its empty value
            values[f.name] = getattr(RoadContext.empty(n), f.name)
            continue
        v = windows[f"road_{f.name}"][rows]
        values[f.name] = v.astype(np.float32) if v.dtype == np.float16 else v
    return RoadContext(**values)
