"""Observable road context of each agent at a tick: what roadside or on-board sensors plus V2X know.

Read per tick beside the positions (:class:`~sfem_sumo.sim.simulator.Simulator` with
``SimConfig(road_context=True)``) and carried in :attr:`Snapshot.road`:

- the lane an agent is on and its position along it (what a map-matched position gives);
- the lane's speed limit and the distance to its end (the stop line, for a lane that ends at a
  junction);
- the lane's possible **continuations** through the junction ahead, from the network (every
  connection of the lane, U-turns left out unless nothing else exists, at most
  :data:`MAX_CONTINUATIONS`, the straightest first), each as a polyline ahead of the agent:
  :data:`PATH_POINTS` points every :data:`PATH_SPACING_M` metres of arc length, starting at the
  agent's projection on the lane centre line; after the first junction a path goes on along the
  straightest connection;
- for each continuation, the state of the signal head of its link (SUMO's link state letter,
  coded by :data:`SIGNAL_CODES`) and the seconds to that signal's next switch (what signal phase
  and timing messages give), or the priority rule of an unsignalised link;
- the vehicle's signals (``vehicle.getSignals``: blinkers, brake lights);
- the gap to and speed of the nearest agent ahead on the same lane (what a forward sensor sees);
- for persons, the nearest pedestrian crossing (its centre relative to the person) and its signal;
- the distance to the nearest public-transport stop ahead on the agent's lane (its place on the
  kerb is infrastructure, read once from the loaded scenario; whether a vehicle will stop there
  is its plan and is not read).

**Never** read: routes, destinations, stops, the next signal *on the route*, best lanes, SUMO's
planned lane changes. The network and the agents' positions are the only inputs besides the
signal states and the vehicles' own signals, so two runs that differ only in a route beyond what
the vehicle signals give the same context (``tests/test_road_context.py``).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from sfem_sumo.array_rows import ArrayRows

#: continuations kept per lane (the straightest first)
MAX_CONTINUATIONS = 3
#: points of each path ahead, and their spacing in metres of arc length (0 .. 117.5 m ahead)
PATH_POINTS = 48
PATH_SPACING_M = 2.5
#: the dense centre lines are sampled every this many metres
_DENSE_M = 1.0
#: link state letters -> codes (-1: no link / not known). 0-6 signalised, 7-9 priority rules.
SIGNAL_CODES = {"r": 0, "u": 1, "y": 2, "Y": 2, "g": 3, "G": 4, "s": 5, "o": 6, "O": 6,
                "M": 7, "m": 8, "=": 9, "w": 9}
_CODE_OF_BYTE = np.full(256, -1, np.int8)
for _letter, _code in SIGNAL_CODES.items():
    _CODE_OF_BYTE[ord(_letter)] = _code
#: direction letters of a connection, by how straight they are (lower: straighter)
_STRAIGHTNESS = {"s": 0, "R": 1, "L": 1, "r": 2, "l": 2, "t": 3, "invalid": 4}
#: crossings farther than this from a person are not reported (metres)
CROSSING_RADIUS_M = 15.0

#: bit of ``vehicle.getSignals`` (TraCI's VEH_SIGNAL_*)
BLINKER_RIGHT, BLINKER_LEFT, BRAKE_LIGHT = 1, 2, 8


@dataclass(frozen=True)
class RoadContext(ArrayRows):
    """The road context of N agents at one tick (rows in the snapshot's agent order).

    Every field is a numpy array whose first axis is the N agents (see
    ``/work/notes``-agreed contract: code that ships or slices snapshots handles them through
    :func:`dataclasses.fields`). C = :data:`MAX_CONTINUATIONS`, P = :data:`PATH_POINTS`.

    Attributes:
        lane_index: (N,) int32 index of the agent's lane in the run's :class:`RoadNetwork`
            (-1: not on a known lane).
        lane_pos: (N,) float32 metres from the lane's start.
        in_junction: (N,) bool, on a lane inside a junction.
        speed_limit: (N,) float32 m/s (NaN: not on a lane).
        stop_distance: (N,) float32 metres to the end of the lane (NaN: not on a lane).
        path_count: (N,) int8 continuations present (0: no lane ahead known).
        paths: (N, C, P, 2) float32 world metres, NaN past ``path_count``.
        path_turn: (N, C) float32 heading change of each continuation over its first 60 m,
            radians (left positive; NaN past ``path_count``).
        signal_state: (N, C) int8 the link's state code (:data:`SIGNAL_CODES`, -1 none).
        signal_switch_s: (N, C) float32 seconds to the signal's next switch (NaN: no signal).
        blinkers: (N,) int16 ``vehicle.getSignals`` bits (0 for persons).
        leader_gap: (N,) float32 metres to the nearest agent ahead on the same lane (NaN: none).
        leader_speed: (N,) float32 its speed in m/s (NaN: none).
        crossing_offset: (N, 2) float32 the nearest crossing's centre minus a person's position
            (NaN: not a person, or none within :data:`CROSSING_RADIUS_M`).
        crossing_signal: (N,) int8 that crossing's state code (-1: none or unsignalised rule).
        stop_ahead_m: (N,) float32 metres from the agent to the start of the nearest
            public-transport stop ahead on its lane, 0 inside one (NaN: none, or not on a lane).
    """

    lane_index: np.ndarray
    lane_pos: np.ndarray
    in_junction: np.ndarray
    speed_limit: np.ndarray
    stop_distance: np.ndarray
    path_count: np.ndarray
    paths: np.ndarray
    path_turn: np.ndarray
    signal_state: np.ndarray
    signal_switch_s: np.ndarray
    blinkers: np.ndarray
    leader_gap: np.ndarray
    leader_speed: np.ndarray
    crossing_offset: np.ndarray
    crossing_signal: np.ndarray
    stop_ahead_m: np.ndarray

    @staticmethod
    def empty(n: int = 0) -> RoadContext:
        """Context of ``n`` agents that are on no known lane (persons without a crossing near)."""
        C, P = MAX_CONTINUATIONS, PATH_POINTS
        nan = np.float32(np.nan)
        return RoadContext(
            lane_index=np.full(n, -1, np.int32), lane_pos=np.full(n, nan, np.float32),
            in_junction=np.zeros(n, bool), speed_limit=np.full(n, nan, np.float32),
            stop_distance=np.full(n, nan, np.float32), path_count=np.zeros(n, np.int8),
            paths=np.full((n, C, P, 2), nan, np.float32), path_turn=np.full((n, C), nan, np.float32),
            signal_state=np.full((n, C), -1, np.int8), signal_switch_s=np.full((n, C), nan, np.float32),
            blinkers=np.zeros(n, np.int16), leader_gap=np.full(n, nan, np.float32),
            leader_speed=np.full(n, nan, np.float32), crossing_offset=np.full((n, 2), nan, np.float32),
            crossing_signal=np.full(n, -1, np.int8), stop_ahead_m=np.full(n, nan, np.float32),
        )


def _resample(shape: np.ndarray, spacing: float) -> np.ndarray:
    """(K, 2) polyline -> points every ``spacing`` metres of arc length from its start (incl. 0)."""
    seg = np.sqrt((np.diff(shape, axis=0) ** 2).sum(1))  # (K-1,)
    s = np.concatenate([[0.0], np.cumsum(seg)])  # (K,)
    if s[-1] <= 0:
        return shape[:1].copy()
    at = np.arange(0.0, s[-1] + 1e-9, spacing)
    return np.column_stack([np.interp(at, s, shape[:, 0]), np.interp(at, s, shape[:, 1])])


def _heading_change(points: np.ndarray, over_m: float = 60.0) -> float:
    """Heading change (rad, left positive) between a dense path's first and last step within ``over_m``."""
    n = min(len(points) - 1, int(over_m / _DENSE_M))
    if n < 2:
        return 0.0
    a, b = points[1] - points[0], points[n] - points[n - 1]
    return float(np.arctan2(a[0] * b[1] - a[1] * b[0], a[0] * b[0] + a[1] * b[1]))


@dataclass(frozen=True)
class _Link:
    """A lane's connection: where it leads (via the junction) and its signal or priority rule."""

    to_lane: str
    via_lane: str | None
    direction: str
    tls: str | None
    link_index: int
    state: str


class RoadNetwork:
    """The static road network of a run, read once from the ``.net.xml`` with sumolib.

    Lanes get indices (``lane_index``); the dense centre line of each (lane, continuation) pair
    - the lane from its start, the junction's internal lane(s), the next lanes along the
    straightest connections, up to :data:`PATH_POINTS` x :data:`PATH_SPACING_M` metres past the
    lane's end - is built the first time an agent needs it and kept.
    """

    def __init__(self, net_file: str | Path):
        import sumolib  # lazy: only runs with road context read the network

        net = sumolib.net.readNet(str(net_file), withInternal=True, withPedestrianConnections=True)
        self._net = net
        self.lane_ids: list[str] = []
        shapes, lengths, speeds, internal = [], [], [], []
        self._links: list[list[_Link]] = []
        for edge in net.getEdges(withInternal=True):
            for lane in edge.getLanes():
                self.lane_ids.append(lane.getID())
                shapes.append(np.asarray(lane.getShape(), dtype=np.float64).reshape(-1, 2))
                lengths.append(float(lane.getLength()))
                speeds.append(float(lane.getSpeed()))
                internal.append(edge.getFunction() == "internal" or lane.getID().startswith(":"))
        self.index = {lid: i for i, lid in enumerate(self.lane_ids)}
        self._shapes = shapes
        self.length = np.asarray(lengths, np.float32)  # (L,)
        self.speed_limit = np.asarray(speeds, np.float32)  # (L,)
        self.is_internal = np.asarray(internal, bool)  # (L,)
        self._links = [self._lane_links(net, lid) for lid in self.lane_ids]
        tls_ids = sorted({k.tls for links in self._links for k in links if k.tls})
        #: traffic light ids whose states the reader asks SUMO for each tick
        self.tls_ids: tuple[str, ...] = tuple(tls_ids)
        tls_of = {t: i for i, t in enumerate(tls_ids)}
        L, C = len(self.lane_ids), MAX_CONTINUATIONS
        self.cont_count = np.zeros(L, np.int8)  # (L,)
        self.cont_tls = np.full((L, C), -1, np.int32)  # (L, C) index into tls_ids
        self.cont_link = np.full((L, C), -1, np.int32)  # (L, C) the TLS link index
        self.cont_rule = np.full((L, C), -1, np.int8)  # (L, C) code of an unsignalised link
        self._chosen: list[list[_Link]] = []
        for i, links in enumerate(self._links):
            kept = self._continuations(links)
            self._chosen.append(kept)
            self.cont_count[i] = len(kept)
            for c, k in enumerate(kept):
                if k.tls:
                    self.cont_tls[i, c], self.cont_link[i, c] = tls_of[k.tls], k.link_index
                else:
                    self.cont_rule[i, c] = SIGNAL_CODES.get(k.state, -1)
        self._path_offset = np.full((L, C), -1, np.int64)  # (L, C) into the dense flat array
        self._path_len = np.zeros((L, C), np.int64)  # (L, C) points
        self.path_turn = np.full((L, C), np.nan, np.float32)  # (L, C) radians
        self._dense: list[np.ndarray] = []
        self._flat = np.zeros((0, 2), np.float32)
        self._flat_size = 0
        self._crossings(net)
        self.set_stops([])

    def set_stops(self, stops: list[tuple[str, float, float]]) -> None:
        """The scenario's public-transport stops as ``(lane id, start m, end m)`` (the simulator
        reads them once from SUMO: they live in additional files, not in the network)."""
        known = [(self.index[lane], a, b) for lane, a, b in stops if lane in self.index]
        self.stop_lane = np.asarray([k[0] for k in known], np.int32)  # (S,)
        self.stop_start = np.asarray([k[1] for k in known], np.float64)  # (S,)
        self.stop_end = np.asarray([k[2] for k in known], np.float64)  # (S,)

    # ---------------------------------------------------------------- building

    @staticmethod
    def _lane_links(net, lane_id: str) -> list[_Link]:
        lane = net.getLane(lane_id)
        out = []
        for conn in lane.getOutgoing():
            via = conn.getViaLaneID() or None
            tls = conn.getTLSID() or None
            out.append(_Link(conn.getToLane().getID(), via, conn.getDirection() or "invalid", tls,
                             int(conn.getTLLinkIndex()), conn.getState() or ""))
        return out

    @staticmethod
    def _continuations(links: list[_Link]) -> list[_Link]:
        """One link per target edge, the straightest first, U-turns only when nothing else."""
        ranked = sorted(links, key=lambda k: (_STRAIGHTNESS.get(k.direction, 4), k.to_lane))
        no_uturn = [k for k in ranked if k.direction != "t"]
        ranked = no_uturn or ranked
        kept, edges = [], set()
        for k in ranked:
            edge = k.to_lane.rsplit("_", 1)[0]
            if edge not in edges:
                edges.add(edge)
                kept.append(k)
        return kept[:MAX_CONTINUATIONS]

    def _chain(self, first: _Link | None, start_lane: int, reach_m: float) -> np.ndarray:
        """Dense centre line from ``start_lane``'s start through ``first`` and then the straightest links."""
        pieces = [self._shapes[start_lane]]
        total = float(self.length[start_lane])
        link, visited = first, {start_lane}
        while link is not None and total < reach_m:
            for lid in (link.via_lane, link.to_lane):
                if lid is None or lid not in self.index:
                    continue
                j = self.index[lid]
                pieces.append(self._shapes[j])
                total += float(self.length[j])
            j = self.index.get(link.to_lane)
            if j is None or j in visited:
                break
            visited.add(j)
            nxt = self._chosen[j]
            link = nxt[0] if nxt else None
        line = np.concatenate(pieces)
        keep = np.ones(len(line), bool)
        keep[1:] = np.any(np.abs(np.diff(line, axis=0)) > 1e-6, axis=1)  # joints repeat a point
        return _resample(line[keep], _DENSE_M).astype(np.float32)

    def _ensure_paths(self, lanes: np.ndarray) -> None:
        """Build the dense centre lines of every continuation of ``lanes`` (unique indices) not built yet."""
        reach = PATH_POINTS * PATH_SPACING_M
        missing = lanes[self._path_offset[lanes, 0] < 0].tolist()
        if not missing:
            return
        for i in missing:
            kept = self._chosen[i] or [None]  # a lane with no connection: its own centre line
            for c, link in enumerate(kept):
                dense = self._chain(link, i, float(self.length[i]) + reach)
                self._append(i, c, dense)
                self.path_turn[i, c] = _heading_change(dense[int(self.length[i] / _DENSE_M):]) if link else 0.0
        self._flat_x = self._flat[: self._flat_size, 0].copy()  # (M,) the gathers run on 1-D arrays
        self._flat_y = self._flat[: self._flat_size, 1].copy()

    def _append(self, lane: int, c: int, dense: np.ndarray) -> None:
        need = self._flat_size + len(dense)
        if need > len(self._flat):
            grown = np.zeros((max(need, 2 * len(self._flat), 4096), 2), np.float32)
            grown[: self._flat_size] = self._flat[: self._flat_size]
            self._flat = grown
        self._flat[self._flat_size:need] = dense
        self._path_offset[lane, c] = self._flat_size
        self._path_len[lane, c] = len(dense)
        self._flat_size = need

    def _crossings(self, net) -> None:
        """Centres of the pedestrian crossings and their links' signal (or -1)."""
        centres, tls, link = [], [], []
        tls_of = {t: i for i, t in enumerate(self.tls_ids)}
        for edge in net.getEdges(withInternal=True):
            if edge.getFunction() != "crossing":
                continue
            for lane in edge.getLanes():
                shape = np.asarray(lane.getShape(), np.float64).reshape(-1, 2)
                centres.append(shape.mean(0))
                t, k = -1, -1
                for inc in lane.getIncoming() if hasattr(lane, "getIncoming") else []:
                    for conn in inc.getOutgoing():
                        if conn.getToLane().getID() == lane.getID() and conn.getTLSID():
                            t, k = tls_of.get(conn.getTLSID(), -1), int(conn.getTLLinkIndex())
                tls.append(t)
                link.append(k)
        self.crossing_centre = np.asarray(centres, np.float64).reshape(-1, 2)  # (X, 2)
        self.crossing_tls = np.asarray(tls, np.int32)  # (X,)
        self.crossing_link = np.asarray(link, np.int32)  # (X,)

    # ---------------------------------------------------------------- per tick

    def context(
        self,
        lane_ids: list[str],
        lane_pos: np.ndarray,
        xy: np.ndarray,
        speed: np.ndarray,
        is_person: np.ndarray,
        signals: np.ndarray,
        tls_states: list[str],
        tls_switch_s: np.ndarray,
        compiled: bool = True,
    ) -> RoadContext:
        """The context of N agents.

        Args:
            lane_ids: (N,) the lane each agent is on (``""``: none).
            lane_pos: (N,) metres along it.
            xy: (N, 2) positions; speed: (N,) m/s; is_person: (N,) bool.
            signals: (N,) ``vehicle.getSignals`` bits (0 for persons).
            tls_states: the state string of each of :attr:`tls_ids`, this tick.
            tls_switch_s: (len(tls_ids),) seconds to each one's next switch.
            compiled: the paths ahead in one compiled pass (:func:`sfem_sumo.sim.kernels.paths_ahead`);
                ``False``: the numpy reference it equals bit for bit.
        """
        N, C, P = len(lane_ids), MAX_CONTINUATIONS, PATH_POINTS
        out = RoadContext.empty(N)
        idx = np.fromiter((self.index.get(lid, -1) for lid in lane_ids), np.int32, N)  # (N,)
        on = idx >= 0
        out.lane_index[:] = idx
        out.blinkers[:] = np.asarray(signals, np.int64).astype(np.int16)
        if on.any():
            li = idx[on]
            pos = np.clip(np.asarray(lane_pos, np.float64)[on], 0.0, self.length[li])
            out.lane_pos[on] = pos
            out.in_junction[on] = self.is_internal[li]
            out.speed_limit[on] = self.speed_limit[li]
            out.stop_distance[on] = self.length[li] - pos
            self._ensure_paths(np.unique(li))
            count = np.maximum(self.cont_count[li], 1)  # a lane with no link: its centre line
            has = np.arange(C)[None, :] < count[:, None]  # (n, C)
            if compiled:
                from sfem_sumo.sim.kernels import paths_ahead

                pts = paths_ahead(pos, li.astype(np.int64), count.astype(np.int64), self._path_offset, self._path_len,
                                  self._flat_x, self._flat_y, P, PATH_SPACING_M, _DENSE_M)
            else:
                pts = self._paths_ahead_reference(li, pos, count, has)
            out.paths[on] = pts
            out.path_turn[on] = np.where(has, self.path_turn[li], np.nan)
            out.path_count[on] = count
            # signals of the continuations
            tls = self.cont_tls[li]  # (n, C)
            code = self.cont_rule[li].copy()  # (n, C) int8
            sig = tls >= 0
            if sig.any():
                code[sig] = self._letter_codes(tls_states, tls[sig], self.cont_link[li][sig])
                sw = np.full(tls.shape, np.nan, np.float32)
                sw[sig] = np.asarray(tls_switch_s, np.float32)[tls[sig]]
                out.signal_switch_s[on] = sw
            code[np.arange(C)[None, :] >= count[:, None]] = -1
            out.signal_state[on] = code
            # the nearest agent ahead on the same lane
            order = np.lexsort((pos, li))  # by lane, then position
            sl, sp = li[order], pos[order]
            same = sl[1:] == sl[:-1]  # (n-1,) the next one in order is on the same lane, ahead
            gap = np.full(len(li), np.nan, np.float32)
            lead_v = np.full(len(li), np.nan, np.float32)
            sp_on = np.asarray(speed, np.float64)[on][order]
            gap_sorted = np.where(same, sp[1:] - sp[:-1], np.nan)
            vel_sorted = np.where(same, sp_on[1:], np.nan)
            gap[order[:-1]] = gap_sorted
            lead_v[order[:-1]] = vel_sorted
            out.leader_gap[on] = gap
            out.leader_speed[on] = lead_v
            if len(self.stop_lane):
                out.stop_ahead_m[on] = self._stop_ahead(li, pos)
        persons = np.flatnonzero(np.asarray(is_person, bool))
        if len(persons) and len(self.crossing_centre):
            d = self.crossing_centre[None, :, :] - np.asarray(xy, np.float64)[persons, None, :]  # (p, X, 2)
            dist = np.sqrt((d * d).sum(-1))
            near = dist.argmin(1)
            ok = dist[np.arange(len(persons)), near] <= CROSSING_RADIUS_M
            rows = persons[ok]
            out.crossing_offset[rows] = d[np.flatnonzero(ok), near[ok]]
            t, k = self.crossing_tls[near[ok]], self.crossing_link[near[ok]]
            codes = np.full(len(t), -1, np.int8)
            codes[t >= 0] = self._letter_codes(tls_states, t[t >= 0], k[t >= 0])
            out.crossing_signal[rows] = codes
        return out

    def _paths_ahead_reference(self, li: np.ndarray, pos: np.ndarray, count: np.ndarray, has: np.ndarray) -> np.ndarray:
        """(n, C, P, 2) float32 points ahead: the numpy reference of :func:`sfem_sumo.sim.kernels.paths_ahead`."""
        C, P = MAX_CONTINUATIONS, PATH_POINTS
        # the paths ahead: dense points at pos + k·spacing, linear between the 1 m samples
        u = (pos[:, None] + np.arange(P) * PATH_SPACING_M) / _DENSE_M  # (n, P) dense steps from the lane start
        off = np.where(has, self._path_offset[li], 0)  # (n, C)
        last = np.maximum(np.where(has, self._path_len[li], 1) - 2, 0)  # (n, C) last step's start
        k = np.minimum(np.floor(u).astype(np.int64)[:, None, :], last[:, :, None])  # (n, C, P)
        f = (u[:, None, :] - k).astype(np.float32)  # (n, C, P); past the end: extrapolated along the last step
        base = (off[:, :, None] + k).reshape(-1)
        nxt = base + (last > 0)[:, :, None].repeat(P, 2).reshape(-1)
        g = 1.0 - f.reshape(-1)
        fx, fy = self._flat_x, self._flat_y
        pts = np.empty((len(li), C, P, 2), np.float32)
        pts[..., 0] = (fx.take(base) * g + fx.take(nxt) * f.reshape(-1)).reshape(len(li), C, P)
        pts[..., 1] = (fy.take(base) * g + fy.take(nxt) * f.reshape(-1)).reshape(len(li), C, P)
        pts[~has] = np.nan
        return pts

    def _stop_ahead(self, lane: np.ndarray, pos: np.ndarray) -> np.ndarray:
        """(n,) metres to the nearest stop ahead on each agent's lane (0 inside; NaN none)."""
        ahead = (lane[:, None] == self.stop_lane[None, :]) & (self.stop_end[None, :] >= pos[:, None])  # (n, S)
        dist = np.where(ahead, np.maximum(self.stop_start[None, :] - pos[:, None], 0.0), np.inf)
        near = dist.min(1) if dist.shape[1] else np.full(len(lane), np.inf)
        return np.where(np.isfinite(near), near, np.nan).astype(np.float32)

    @staticmethod
    def _letter_codes(tls_states: list[str], tls: np.ndarray, link: np.ndarray) -> np.ndarray:
        """Codes (:data:`SIGNAL_CODES`) of link ``link[i]`` of traffic light ``tls[i]`` (-1 past its state)."""
        letters = np.frombuffer("".join(tls_states).encode("ascii", "replace"), np.uint8)
        start = np.concatenate([[0], np.cumsum([len(x) for x in tls_states])]).astype(np.int64)
        at = start[tls] + link
        inside = (link >= 0) & (at < start[tls + 1])
        codes = np.full(len(tls), -1, np.int8)
        codes[inside] = _CODE_OF_BYTE[letters[at[inside]]]
        return codes
