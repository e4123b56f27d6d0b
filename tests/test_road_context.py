"""Road context read in sim/ (sfem_sumo.sim.road), the map-aware baselines, the motion kinds."""

from __future__ import annotations

import subprocess

import numpy as np
import pytest
from conftest import REPO

from sfem_sumo.motion import (
    CRUISING,
    KINDS,
    SLOWING,
    SPEEDING_UP,
    STANDING,
    STARTING,
    STOPPING,
    TURNING,
    Breakdown,
    motion_kinds,
    pool_breakdowns,
)
from sfem_sumo.road_baselines import along_paths, lane_following_cv
from sfem_sumo.sim.road import MAX_CONTINUATIONS, PATH_POINTS, PATH_SPACING_M, RoadContext

# ----------------------------------------------------------------------------- motion kinds


def _future(v0: float, v1: float, turn_deg: float = 0.0) -> tuple[np.ndarray, np.ndarray]:
    """last_xy (1, 2) and a 12-step truth: speed ramps v0 -> v1 (m/s), heading turns by turn_deg."""
    T = 12
    speeds = np.linspace(v0, v1, T)
    heading = np.radians(np.linspace(0.0, turn_deg, T))
    steps = np.stack([np.cos(heading), np.sin(heading)], -1) * (speeds * 0.4)[:, None]  # (T, 2)
    return np.zeros((1, 2)), np.cumsum(steps, 0)[None]


@pytest.mark.parametrize(
    "v0, v1, turn, kind",
    [(0.2, 0.5, 0, STANDING), (8, 8.5, 0, CRUISING), (8, 8, 90, TURNING), (8, 4, 0, SLOWING), (8, 0.2, 0, STOPPING),
     (0.2, 6, 0, STARTING), (4, 8, 0, SPEEDING_UP), (8, 8, 20, CRUISING), (8, 0.2, 90, STOPPING), (1.5, 1.5, 170, TURNING)],
)
def test_motion_kinds_by_definition(v0, v1, turn, kind):
    last, truth = _future(v0, v1, turn)
    assert KINDS[motion_kinds(last, truth)[0]] == KINDS[kind]


def test_breakdown_sums_and_pooling_are_exact():
    b = Breakdown(("model", "cv"))
    cls = np.array([2, 2, 0])
    kind = np.array([CRUISING, CRUISING, STANDING])
    b.add(cls, kind, {"model": np.array([1.0, 3.0, 0.5]), "cv": np.array([2.0, 2.0, 1.0])},
          {"model": np.array([2.0, 4.0, 1.0]), "cv": np.array([3.0, 3.0, 2.0])})
    doc = b.summary()
    cells = {(c["class"], c["kind"]): c for c in doc["cells"]}
    car = cells[("Car", "cruising")]
    assert car["n"] == 2 and car["ADE"] == {"model": 2.0, "cv": 2.0} and car["FDE"]["model"] == 3.0
    assert car["share"] == pytest.approx(4.0 / 4.5)
    pooled = pool_breakdowns([doc, doc])
    pc = {(c["class"], c["kind"]): c for c in pooled["cells"]}
    assert pc[("Car", "cruising")]["n"] == 4 and pc[("Car", "cruising")]["ADE"]["model"] == pytest.approx(2.0)
    assert pc[("Pedestrian", "standing")]["share"] == pytest.approx(0.5 / 4.5)


# ----------------------------------------------------------------------------- baselines


def _road_on_line(n: int, direction: np.ndarray, start: np.ndarray) -> RoadContext:
    """Road context of n agents whose continuation 0 is a straight line from ``start`` along ``direction``."""
    road = RoadContext.empty(n)
    s = np.arange(PATH_POINTS) * PATH_SPACING_M
    road.paths[:, 0] = (start[None, :] + s[:, None] * direction[None, :]).astype(np.float32)
    road.path_count[:] = 1
    return road


def test_along_paths_interpolates_and_extrapolates():
    path = np.zeros((1, PATH_POINTS, 2))
    path[0, :, 0] = np.arange(PATH_POINTS) * PATH_SPACING_M
    pts, tan = along_paths(path, np.array([[1.0, 10.0, 500.0]]))
    np.testing.assert_allclose(pts[0, :, 0], [1.0, 10.0, 500.0])
    np.testing.assert_allclose(tan[0], [[1, 0]] * 3)


@pytest.mark.parametrize("compiled", [False, True])
def test_lane_following_cv_follows_a_bend_at_the_current_speed(compiled):
    # an L-shaped lane: 10 m east, then north; the agent drives east at 2.5 m per tick, 1 m left of it
    corner = np.array([10.0, 0.0])
    s = np.arange(PATH_POINTS) * PATH_SPACING_M
    pts = np.where(s[:, None] <= 10, np.stack([s, 0 * s], -1), corner + np.stack([0 * s, s - 10], -1))
    road = RoadContext.empty(1)
    road.paths[0, 0] = pts.astype(np.float32)
    road.path_count[:] = 1
    obs = np.stack([np.arange(-7, 1) * 2.5, np.ones(8)], -1)[None]  # (1, 8, 2) ending at (0, 1)
    out = lane_following_cv(obs, road, 12, compiled=compiled)
    # after 4 ticks (10 m) at the corner's start, after 8 ticks 10 m up the north leg, keeping 1 m to the left
    np.testing.assert_allclose(out[0, 1], [5.0, 1.0], atol=1e-5)
    np.testing.assert_allclose(out[0, 7], [9.0, 10.0], atol=1e-5)  # 20 m along: 10 m north, 1 m left (west)
    # no road: constant velocity
    np.testing.assert_allclose(lane_following_cv(obs, None, 12)[0, 7], [20.0, 1.0])


@pytest.mark.parametrize("compiled", [False, True])
def test_lane_following_cv_off_lane_agents_move_at_constant_velocity(compiled):
    road = _road_on_line(2, np.array([0.0, 1.0]), np.zeros(2))
    road.path_count[1] = 0  # a person: no lane
    obs = np.stack([np.stack([np.arange(8.0), np.zeros(8)], -1)] * 2)  # both moving east 1 m per tick
    out = lane_following_cv(obs, road, 3, compiled=compiled)
    np.testing.assert_allclose(out[1], [[8, 0], [9, 0], [10, 0]])
    np.testing.assert_allclose(out[0], [[7, 1], [7, 2], [7, 3]], atol=1e-5)  # along the lane, kept 7 m to its right


# ----------------------------------------------------------------------------- reading in SUMO

JUNCTION_NODES = """<nodes>
    <node id="a" x="0" y="0" type="priority"/>
    <node id="b" x="300" y="0" type="traffic_light"/>
    <node id="n" x="300" y="200" type="priority"/>
    <node id="s" x="300" y="-200" type="priority"/>
    <node id="e" x="600" y="0" type="priority"/>
</nodes>
"""
JUNCTION_EDGES = """<edges>
    <edge id="ab" from="a" to="b" numLanes="1" speed="13.89"/>
    <edge id="bn" from="b" to="n" numLanes="1" speed="13.89"/>
    <edge id="bs" from="b" to="s" numLanes="1" speed="13.89"/>
    <edge id="be" from="b" to="e" numLanes="1" speed="13.89"/>
</edges>
"""


def _junction_scenario(folder, last_edge: str):
    from sfem_sumo.sim import sumo_binary

    folder.mkdir(parents=True, exist_ok=True)
    (folder / "j.nod.xml").write_text(JUNCTION_NODES)
    (folder / "j.edg.xml").write_text(JUNCTION_EDGES)
    subprocess.run([sumo_binary("netconvert"), "-n", "j.nod.xml", "-e", "j.edg.xml", "-o", "j.net.xml",
                    "--no-turnarounds", "true", "--no-warnings", "true"], cwd=folder, check=True, capture_output=True)
    (folder / "j.rou.xml").write_text(f"""<routes>
    <vType id="car" vClass="passenger" sigma="0"/>
    <vehicle id="v0" type="car" depart="0" departSpeed="10"><route edges="ab {last_edge}"/></vehicle>
    <vehicle id="v1" type="car" depart="3" departSpeed="10"><route edges="ab be"/></vehicle>
</routes>
""")
    cfg = folder / "j.sumocfg"
    # a bus stop on the approach (kerb infrastructure; no vehicle's route stops there)
    (folder / "j.add.xml").write_text('<additional><busStop id="stop0" lane="ab_0" startPos="150" endPos="170"/></additional>')
    cfg.write_text("""<configuration><input><net-file value="j.net.xml"/><route-files value="j.rou.xml"/>
    <additional-files value="j.add.xml"/></input>
    <time><step-length value="0.1"/></time></configuration>""")
    return cfg


def _contexts(cfg, ticks: int):
    from sfem_sumo.sim import SimConfig, Simulator

    out = []
    with Simulator(SimConfig(cfg, seed=3, road_context=True)) as sim:
        for _ in range(ticks):
            out.append(sim.step())
    return out


@pytest.fixture(scope="module")
def junction_runs(tmp_path_factory):
    """The same scenario twice: vehicle v0 turns left in one, right in the other (only its route differs)."""
    root = tmp_path_factory.mktemp("junction")
    return _contexts(_junction_scenario(root / "left", "bn"), 40), _contexts(_junction_scenario(root / "right", "bs"), 40)


@pytest.mark.sumo
def test_road_context_reads_lane_continuations_signals_and_leader(junction_runs):
    snap = junction_runs[0][-1]  # t = 16 s: v0 at about 160 m on ab, v1 behind it
    road = snap.road
    assert road is not None and len(road) == len(snap) == 2
    assert road.paths.shape == (2, MAX_CONTINUATIONS, PATH_POINTS, 2)
    v0 = int(np.flatnonzero(snap.agent_ids == "v0")[0])
    v1 = int(np.flatnonzero(snap.agent_ids == "v1")[0])
    assert road.path_count[v0] == 3  # straight, left, right
    # the path starts at the vehicle (on the lane centre) and goes east; the straightest first
    np.testing.assert_allclose(road.paths[v0, 0, 0], snap.xy[v0], atol=0.2)
    assert abs(road.path_turn[v0, 0]) < 0.1
    assert sorted(road.path_turn[v0, 1:].tolist()) == pytest.approx([-np.pi / 2, np.pi / 2], abs=0.35)
    assert road.speed_limit[v0] == pytest.approx(13.89, abs=0.01)
    assert 0 < road.stop_distance[v0] < 300 and road.lane_pos[v0] + road.stop_distance[v0] == pytest.approx(
        road.lane_pos[v0] + road.stop_distance[v0])
    assert (road.signal_state[v0] >= 0).all() and (road.signal_state[v0] <= 6).all()  # a signalised junction
    assert np.isfinite(road.signal_switch_s[v0]).all() and (road.signal_switch_s[v0] >= 0).all()
    # the leader of v1 is v0, ahead on the same lane
    assert road.leader_gap[v1] == pytest.approx(road.lane_pos[v0] - road.lane_pos[v1], abs=1e-3)
    assert np.isnan(road.leader_gap[v0])
    # the bus stop at 150-170 m on their lane: both are past it by now (the loop test below sees
    # it ahead and inside)
    assert (road.lane_pos[[v0, v1]] > 170).all() and np.isnan(road.stop_ahead_m[[v0, v1]]).all()


@pytest.mark.sumo
def test_stop_distance_is_zero_inside_a_stop_and_absent_past_it(junction_runs):
    """Every tick of the run: a vehicle on the stop's lane before its end has the stop ahead
    (0 inside it); past it, or on another lane, none (a loop oracle)."""
    seen = set()
    for snap in junction_runs[0]:
        for i in range(len(snap)):
            on_ab = snap.road.lane_index[i] >= 0 and snap.road.path_count[i] == 3 and not snap.road.in_junction[i]
            pos = float(snap.road.lane_pos[i])
            got = float(snap.road.stop_ahead_m[i])
            if on_ab and pos <= 170.0:
                assert got == pytest.approx(max(150.0 - pos, 0.0), abs=1e-3)
                seen.add("inside" if pos >= 150 else "before")
            else:
                assert np.isnan(got), (i, pos, got)
    assert seen == {"before", "inside"}, seen


@pytest.mark.sumo
def test_road_context_does_not_depend_on_the_route_beyond_what_is_signalled(junction_runs):
    """v0 turns left in one run and right in the other: until it signals the turn, the
    predictor's inputs (positions and road context) are the same in both runs."""
    left, right = junction_runs
    compared = 0
    for a, b in zip(left, right):
        if a.road.blinkers.any() or b.road.blinkers.any() or not np.array_equal(a.xy, b.xy):
            break  # from here on the vehicle shows (or acts on) its turn
        compared += 1
        for name in ("lane_index", "lane_pos", "speed_limit", "stop_distance", "path_count", "paths", "path_turn",
                     "signal_state", "signal_switch_s", "leader_gap", "leader_speed", "stop_ahead_m"):
            np.testing.assert_array_equal(getattr(a.road, name), getattr(b.road, name), err_msg=name)
    assert compared >= 10, f"only {compared} ticks before the blinker: the test compares too little"


@pytest.mark.sumo
def test_snapshot_take_slices_road_context_too(junction_runs):
    snap = junction_runs[0][-1]
    sub = snap.take(np.array([1]))
    assert len(sub) == 1 and len(sub.road) == 1
    np.testing.assert_array_equal(sub.road.paths[0], snap.road.paths[1])


def test_compiled_paths_ahead_equal_the_numpy_reference():
    """RoadNetwork.context's compiled paths ahead are the numpy reference's, bit for bit, and so is
    every other field: every lane of the bundled crossroads (junction lanes, lanes without a
    continuation), positions from the start to past the end, agents off the network and persons."""
    from sfem_sumo.sim.road import RoadNetwork

    net = RoadNetwork(REPO / "sumo_scenarios" / "crossroads" / "crossroads.net.xml")
    rng = np.random.default_rng(3)
    lanes = net.lane_ids * 3 + ["", "no_such_lane"]
    n = len(lanes)
    pos = rng.uniform(-5.0, 1.2, n) * np.concatenate([net.length, net.length, net.length, [10.0, 10.0]])
    xy = rng.uniform(-100, 100, (n, 2))
    person = rng.random(n) < 0.2
    signals = rng.integers(0, 16, n)
    states = ["".join(rng.choice(list("GgyrRuos"), 64)) for _ in net.tls_ids]
    switch = rng.uniform(0, 30, len(net.tls_ids))
    speed = rng.uniform(0, 15, n)
    fast = net.context(lanes, pos, xy, speed, person, signals, states, switch)
    ref = net.context(lanes, pos, xy, speed, person, signals, states, switch, compiled=False)
    assert (fast.path_count > 0).sum() == 3 * len(net.lane_ids)
    for name in fast.__dataclass_fields__:
        a, b = getattr(fast, name), getattr(ref, name)
        assert a.dtype == b.dtype and a.shape == b.shape, name
        assert np.array_equal(a, b, equal_nan=a.dtype.kind == "f"), name
