"""Per-track history of positions, for building model inputs from successive snapshots."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from sfem_sumo.array_rows import ArrayRows
from sfem_sumo.sim.snapshot import Snapshot


@dataclass(frozen=True)
class History(ArrayRows):
    """The last H ticks of N tracks (oldest first; the last entry is the current tick).

    Attributes:
        tick: the current tick.
        xy: (N, H, 2) float64 positions in metres.
        class_id: (N,) int64.
        track_ids: (N,) int64, ascending.
        agent_ids: (N,) SUMO ids (str).
    """

    tick: int
    xy: np.ndarray
    class_id: np.ndarray
    track_ids: np.ndarray
    agent_ids: np.ndarray


class HistoryBuffer:
    """Ring buffer of positions for every track present in the latest snapshot.

    Feed it every snapshot in tick order with :meth:`update`; :meth:`get` returns the tracks
    with at least H consecutive ticks of history. A track absent from a snapshot is forgotten
    (departed, teleported into a new track, ...), and a skipped tick resets everything, so no
    history ever spans a gap.

    Example::

        buffer = HistoryBuffer(max_length=20)
        for snap in snapshots:
            buffer.update(snap)
            hist = buffer.get(8)    # hist.xy: (N, 8, 2)
    """

    def __init__(self, max_length: int):
        if max_length < 1:
            raise ValueError("max_length must be >= 1")
        self.max_length = int(max_length)
        self._tick: int | None = None
        self._track_ids = np.empty(0, dtype=np.int64)  # (M,) ascending
        self._count = np.empty(0, dtype=np.int64)  # (M,) ticks of history, <= max_length
        self._ring = np.empty((0, self.max_length, 2), dtype=np.float64)  # (M, L, 2)
        self._class_id = np.empty(0, dtype=np.int64)  # (M,)
        self._agent_ids = np.empty(0, dtype=object)  # (M,)

    @property
    def tick(self) -> int | None:
        """Tick of the latest snapshot, ``None`` before the first."""
        return self._tick

    def __len__(self) -> int:
        return int(self._track_ids.shape[0])

    def reset(self) -> None:
        """Forget everything."""
        self.__init__(self.max_length)

    def update(self, snapshot: Snapshot) -> None:
        """Append one snapshot (the next tick, or any tick after a reset)."""
        order = np.argsort(snapshot.track_ids, kind="stable")
        ids = np.asarray(snapshot.track_ids, dtype=np.int64)[order]  # (N,)
        n = ids.shape[0]
        ring = np.zeros((n, self.max_length, 2), dtype=np.float64)  # (N, L, 2)
        count = np.zeros(n, dtype=np.int64)
        consecutive = self._tick is not None and snapshot.tick == self._tick + 1
        if consecutive and len(self._track_ids):
            pos = np.searchsorted(self._track_ids, ids)  # (N,)
            pos_c = np.minimum(pos, len(self._track_ids) - 1)
            found = self._track_ids[pos_c] == ids  # (N,)
            ring[found] = self._ring[pos_c[found]]
            count[found] = self._count[pos_c[found]]
        slot = snapshot.tick % self.max_length
        ring[:, slot] = np.asarray(snapshot.xy, dtype=np.float64)[order]
        self._count = np.minimum(count + 1, self.max_length)
        self._ring = ring
        self._track_ids = ids
        self._class_id = np.asarray(snapshot.class_id, dtype=np.int64)[order]
        self._agent_ids = np.asarray(snapshot.agent_ids, dtype=object)[order]
        self._tick = int(snapshot.tick)

    def get(self, length: int) -> History:
        """Tracks with at least ``length`` ticks of history, as (N, length, 2) positions."""
        if not 1 <= length <= self.max_length:
            raise ValueError(f"length must be in 1..{self.max_length}, got {length}")
        tick = -1 if self._tick is None else self._tick
        keep = self._count >= length  # (M,)
        slots = (np.arange(tick - length + 1, tick + 1)) % self.max_length  # (H,) oldest first
        return History(
            tick=tick,
            xy=self._ring[keep][:, slots],
            class_id=self._class_id[keep],
            track_ids=self._track_ids[keep],
            agent_ids=self._agent_ids[keep],
        )
