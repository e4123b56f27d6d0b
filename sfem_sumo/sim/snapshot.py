"""One tick of the simulation as plain numpy arrays (no simulator types)."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from sfem_sumo.array_rows import ArrayRows
from sfem_sumo.sim.road import RoadContext


@dataclass(frozen=True)
class Snapshot(ArrayRows):
    """The road users present at one tick (N agents), ordered by ``track_ids``.

    Coordinates are SUMO's network coordinates in metres, as-is (x east, y **up**/north).

    Attributes:
        time: simulation time in seconds after this tick.
        tick: tick index, 0 for the first tick after start (one tick = 0.4 s).
        agent_ids: (N,) SUMO ids (str); a vehicle and a person may share an id, see ``is_person``.
        is_person: (N,) bool, True for walking persons.
        track_ids: (N,) int64, unique within the run; a new track starts when an agent appears,
            after a teleport or a jump, or when a person gets off a vehicle.
        xy: (N, 2) float64 position in metres.
        speed: (N,) float64 speed in m/s.
        heading: (N,) float64 SUMO angle in degrees (0 = north, clockwise).
        class_id: (N,) int64 class id (:mod:`sfem_sumo.classes`).
        teleported: SUMO ids of vehicles that started or ended a teleport during this tick.
        skipped_by_vclass: agents skipped so far because their vClass has no class id
            (cumulative count of distinct agents, by vClass).
        road: the agents' observable road context (:class:`~sfem_sumo.sim.road.RoadContext`,
            rows in this order), or ``None`` when not read; ``take`` takes its rows too.
    """

    time: float
    tick: int
    agent_ids: np.ndarray
    is_person: np.ndarray
    track_ids: np.ndarray
    xy: np.ndarray
    speed: np.ndarray
    heading: np.ndarray
    class_id: np.ndarray
    teleported: tuple[str, ...] = ()
    skipped_by_vclass: dict[str, int] = field(default_factory=dict)
    road: RoadContext | None = None

    @staticmethod
    def empty(time: float = 0.0, tick: int = 0) -> Snapshot:
        """A snapshot with no agents."""
        return Snapshot(
            time=time,
            tick=tick,
            agent_ids=np.empty(0, dtype=object),
            is_person=np.empty(0, dtype=bool),
            track_ids=np.empty(0, dtype=np.int64),
            xy=np.empty((0, 2), dtype=np.float64),
            speed=np.empty(0, dtype=np.float64),
            heading=np.empty(0, dtype=np.float64),
            class_id=np.empty(0, dtype=np.int64),
        )
