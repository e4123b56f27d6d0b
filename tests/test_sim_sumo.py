"""The simulator handle on tiny networks built in a temporary folder (libsumo and TraCI)."""

from __future__ import annotations

import numpy as np
import pytest

from sfem_sumo.classes import BIKER, BUS, CAR, PEDESTRIAN
from sfem_sumo.errors import UserError
from sfem_sumo.sim import SimConfig, Simulator

try:
    from conftest_sumo import build_net, write_cfg
except ImportError:  # tests/ as a package
    from tests.conftest_sumo import build_net, write_cfg

pytestmark = pytest.mark.sumo


@pytest.fixture(scope="module")
def net_dir(tmp_path_factory):
    folder = tmp_path_factory.mktemp("net")
    build_net(folder)
    return folder


def run_ticks(cfg, n, **kw):
    with Simulator(SimConfig(cfg, **kw)) as sim:
        snaps = [sim.step() for _ in range(n)]
        return snaps, sim.skipped_by_vclass


def test_default_step_is_overridden_and_ticks_are_0_4_s(net_dir, caplog):
    cfg = write_cfg(net_dir, name="default")  # no step-length: SUMO's 1 s
    with caplog.at_level("WARNING"), Simulator(SimConfig(cfg)) as sim:
        assert (sim.step_length, sim.step_overridden, sim.substeps) == (0.4, True, 1)
        assert sim.net_file == (net_dir / "net.net.xml").resolve()
        times = [sim.step().time for _ in range(3)]
        assert sim.tick == 2
    assert times == pytest.approx([0.4, 0.8, 1.2])
    assert "does not divide 0.4" in caplog.text


def test_small_step_runs_several_sumo_steps_per_tick(net_dir):
    cfg = write_cfg(net_dir, step_length=0.1, name="fine")
    with Simulator(SimConfig(cfg)) as sim:
        assert (sim.step_length, sim.step_overridden, sim.substeps) == (0.1, False, 4)
        first = sim.step()
        assert first.time == pytest.approx(0.4)
        # car1 departs at 0.2 s, in the middle of tick 0: it is there after the tick
        assert {"car0", "car1", "walker", "rider"} <= set(first.agent_ids)
        for _ in range(4):
            last = sim.step()
        assert last.time == pytest.approx(2.0) and last.tick == 4


def test_snapshot_content_classes_and_skipped_truck(net_dir):
    cfg = write_cfg(net_dir, step_length=0.2, name="content")
    snaps, skipped = run_ticks(cfg, 20)
    s = snaps[-1]  # t = 8 s: the truck is out (inserted at 5 s)
    assert skipped == {"truck": 1}
    assert s.skipped_by_vclass == {"truck": 1}
    assert "truck0" not in set(s.agent_ids)
    by_id = {a: i for i, a in enumerate(s.agent_ids)}
    assert s.class_id[by_id["car0"]] == CAR
    assert s.class_id[by_id["bike0"]] == BIKER
    assert s.class_id[by_id["walker"]] == PEDESTRIAN and s.is_person[by_id["walker"]]
    assert not s.is_person[by_id["car0"]]
    n = len(s)
    assert s.xy.shape == (n, 2) and s.speed.shape == (n,) and s.heading.shape == (n,)
    assert s.track_ids.dtype == np.int64 and s.class_id.dtype == np.int64
    assert np.all(np.diff(s.track_ids) > 0)  # sorted, unique
    # the road lies on y < 0 (right of the centre line), going east: heading 90 degrees
    car = by_id["car0"]
    assert 0 < s.xy[car, 0] < 400 and -10 < s.xy[car, 1] < 0
    assert s.heading[car] == pytest.approx(90.0)
    assert s.speed[car] > 5
    # track ids stay the same from tick to tick for agents that keep going
    prev = dict(zip(snaps[-2].agent_ids, snaps[-2].track_ids, strict=True))
    assert all(prev[a] == t for a, t in zip(s.agent_ids, s.track_ids, strict=True) if a in prev)


def test_rider_is_not_an_agent_while_on_the_bus_and_gets_a_new_track(net_dir):
    cfg = write_cfg(net_dir, step_length=0.2, name="ride")
    before, after, riding_ticks, bus_seen = set(), set(), 0, False
    with Simulator(SimConfig(cfg)) as sim:
        while sim.time < 120:
            s = sim.step()
            ids = list(s.agent_ids)
            if "bus0" in ids:
                bus_seen = True
                assert s.class_id[ids.index("bus0")] == BUS
            if "rider" in ids:
                assert s.class_id[ids.index("rider")] == PEDESTRIAN
                (after if riding_ticks else before).add(int(s.track_ids[ids.index("rider")]))
            elif "rider" in sim.module.person.getIDList():
                assert sim.module.person.getVehicle("rider") == "bus0"  # absent only while riding
                riding_ticks += 1
    assert bus_seen and riding_ticks > 10
    assert before and after and not before & after  # walking on after the ride is a new track
    assert len(after) == 1


def test_jump_starts_a_new_track(net_dir):
    cfg = write_cfg(net_dir, step_length=0.2, name="jump")
    with Simulator(SimConfig(cfg)) as sim:
        for _ in range(5):
            s = sim.step()
        before = int(s.track_ids[list(s.agent_ids).index("car0")])
        s = sim.step()
        assert int(s.track_ids[list(s.agent_ids).index("car0")]) == before  # small move
        sim.module.vehicle.moveTo("car0", "bc_1", 150.0)  # ~ 200 m ahead
        s = sim.step()
        after = int(s.track_ids[list(s.agent_ids).index("car0")])
        assert after > int(s.track_ids.max()) - 1 >= before  # a fresh id, the newest one
        assert sim.teleport_count == 0  # found by the jump check, not by SUMO's teleport list
        walker = int(s.track_ids[list(s.agent_ids).index("walker")])
        x, y = s.xy[list(s.agent_ids).index("walker")]
        sim.module.person.moveToXY("walker", "ab", x + 2.0, y, keepRoute=2)  # 2 m: a fast step
        s = sim.step()
        assert int(s.track_ids[list(s.agent_ids).index("walker")]) == walker
        x, y = s.xy[list(s.agent_ids).index("walker")]
        sim.module.person.moveToXY("walker", "ab", x + 6.0, y, keepRoute=2)  # 6 m: a jump
        s = sim.step()
        assert int(s.track_ids[list(s.agent_ids).index("walker")]) > walker


TELEPORT_ROUTES = """<routes>
    <vType id="car" vClass="passenger"/>
    <vehicle id="blocker" type="car" depart="0"><route edges="ab bc"/>
        <stop lane="ab_1" endPos="150" duration="60"/></vehicle>
    <vehicle id="stuck" type="car" depart="1"><route edges="ab bc"/></vehicle>
</routes>
"""


def test_teleport_is_reported_and_starts_a_new_track(net_dir):
    cfg = write_cfg(
        net_dir,
        routes=TELEPORT_ROUTES,
        step_length=0.2,
        name="teleport",
        additional=None,
        processing='<time-to-teleport value="5"/>',
    )
    with Simulator(SimConfig(cfg)) as sim:
        tracks, reported = set(), False
        for _ in range(100):
            s = sim.step()
            reported |= "stuck" in s.teleported
            ids = list(s.agent_ids)
            if "stuck" in ids:
                tracks.add(int(s.track_ids[ids.index("stuck")]))
        assert sim.teleport_count >= 1
    assert reported
    assert len(tracks) == 2


def test_traci_backend_gives_the_same_snapshots(net_dir):
    cfg = write_cfg(net_dir, step_length=0.2, name="backends")
    a, _ = run_ticks(cfg, 25, seed=3)
    b, _ = run_ticks(cfg, 25, seed=3, backend="traci")
    for x, y in zip(a, b, strict=True):
        assert x.time == y.time and list(x.agent_ids) == list(y.agent_ids)
        np.testing.assert_array_equal(x.track_ids, y.track_ids)
        np.testing.assert_allclose(x.xy, y.xy, atol=1e-6)
        np.testing.assert_array_equal(x.class_id, y.class_id)


def test_polyline_helpers_and_restart(net_dir):
    cfg = write_cfg(net_dir, step_length=0.4, name="poly")
    for _ in range(2):  # libsumo can be restarted after close
        with Simulator(SimConfig(cfg)) as sim:
            sim.step()
            sim.draw_polyline("pred", np.array([[0.0, 0.0], [10.0, 1.0], [20.0, 3.0]]), (0, 255, 0))
            assert "pred" in sim.module.polygon.getIDList()
            assert sim.module.polygon.getShape("pred") == ((0.0, 0.0), (10.0, 1.0), (20.0, 3.0))
            sim.draw_polyline("pred", np.array([[1.0, 1.0], [2.0, 2.0]]))
            assert sim.module.polygon.getShape("pred") == ((1.0, 1.0), (2.0, 2.0))
            sim.remove_polyline("pred")
            sim.remove_polyline("pred")  # absent: no error
            assert "pred" not in sim.module.polygon.getIDList()
            assert sim.min_expected_number > 0 and not sim.is_over
    assert not sim.running
    with pytest.raises(UserError, match="not started"):
        sim.step()


BAD_EDGE_ROUTES = """<routes>
    <vehicle id="v" depart="0"><route edges="ab zz"/></vehicle>
</routes>
"""


@pytest.mark.parametrize("backend", ["libsumo", "traci"])
def test_route_over_missing_edge_is_a_user_error(net_dir, backend):
    cfg = write_cfg(net_dir, routes=BAD_EDGE_ROUTES, name=f"bad_{backend}", additional=None)
    with pytest.raises(UserError) as info:
        with Simulator(SimConfig(cfg, backend=backend)):
            pass
    msg = str(info.value)
    assert "zz" in msg and "\n" not in msg and msg.startswith(f"bad_{backend}.sumocfg")
    # the failed start leaves no simulation behind: a good one starts in the same process
    snaps, _ = run_ticks(write_cfg(net_dir, name="after_bad"), 1)
    assert len(snaps) == 1


def test_simulation_over(net_dir):
    routes = '<routes><vehicle id="v" depart="0"><route edges="ab"/></vehicle></routes>'
    cfg = write_cfg(net_dir, routes=routes, step_length=0.4, name="over", additional=None)
    with Simulator(SimConfig(cfg)) as sim:
        n = 0
        while not sim.is_over:
            sim.step()
            n += 1
            assert n < 500
        assert sim.min_expected_number == 0 and sim.time > 10


def test_error_during_a_step_is_a_user_error(net_dir):
    # SUMO reads routes ahead in steps: the bad route of 240 s is read, and fails, at ~220 s
    routes = """<routes>
    <vehicle id="ok" depart="0"><route edges="ab bc"/></vehicle>
    <vehicle id="ok2" depart="220"><route edges="ab bc"/></vehicle>
    <vehicle id="late" depart="240"><route edges="ab zz"/></vehicle>
</routes>"""
    cfg = write_cfg(net_dir, routes=routes, step_length=0.4, name="late", additional=None)
    sim = Simulator(SimConfig(cfg))
    sim.start()
    with pytest.raises(UserError, match="failed during the simulation: .*'zz'") as info:
        for _ in range(800):
            sim.step()
    assert "\n" not in str(info.value)
    assert 150 <= sim.tick * 0.4 <= 240 and not sim.running  # closed after the failure


def test_skipped_agents_are_listed_with_a_reason(net_dir):
    cfg = write_cfg(net_dir, step_length=0.2, name="skipped")
    with Simulator(SimConfig(cfg)) as sim:
        for _ in range(20):
            sim.step()
        assert sim.skipped == [{"vclass": "truck", "agents": 1, "reason": "heavy goods vehicle: no SDD counterpart"}]


def test_attach_reads_a_simulation_stepped_by_its_owner(net_dir):
    import libsumo

    cfg = write_cfg(net_dir, step_length=0.2, name="attached")
    with Simulator(SimConfig(cfg)) as own:
        reference = [own.step() for _ in range(10)]
    libsumo.start(["sumo", "-c", str(cfg), "--no-step-log", "true"])
    try:
        handle = Simulator.attach(libsumo)
        snaps = []
        for tick in range(10):
            libsumo.simulationStep((tick + 1) * 0.4)  # the owner steps
            snaps.append(handle.observe())
        handle.close()  # detaches only
        assert libsumo.simulation.getTime() == pytest.approx(4.0)
    finally:
        libsumo.close()
    for a, b in zip(snaps, reference, strict=True):
        assert a.time == pytest.approx(b.time) and list(a.agent_ids) == list(b.agent_ids)
        assert np.allclose(a.xy, b.xy) and list(a.track_ids) == list(b.track_ids)


@pytest.mark.parametrize("name,routes,extra", [
    ("ride_getters", None, {}),
    ("teleport_getters", TELEPORT_ROUTES, {"additional": None, "processing": '<time-to-teleport value="5"/>'}),
])
def test_libsumo_getters_and_subscriptions_give_the_same_snapshots(net_dir, name, routes, extra):
    """Riders, departures, arrivals and a teleport: bit-identical snapshots both ways."""
    kw = {"routes": routes} if routes is not None else {}
    cfg = write_cfg(net_dir, step_length=0.2, name=name, **kw, **extra)
    a, _ = run_ticks(cfg, 300, seed=3, libsumo_getters=True)
    b, _ = run_ticks(cfg, 300, seed=3, libsumo_getters=False)
    assert sum(len(s) for s in a) > 300
    for x, y in zip(a, b, strict=True):
        assert x.time == y.time and list(x.agent_ids) == list(y.agent_ids) and x.teleported == y.teleported
        for field in ("track_ids", "xy", "speed", "heading", "class_id", "is_person"):
            np.testing.assert_array_equal(getattr(x, field), getattr(y, field))
