"""The control policy's choices on hand-built pairs (no SUMO: a recording stand-in)."""

from __future__ import annotations

import numpy as np
import pytest

from sfem_sumo.classes import BIKER, CAR, PEDESTRIAN
from sfem_sumo.safety.conflicts import VEH_CYC, VEH_PED, VEH_VEH
from sfem_sumo.safety.control import ControlConfig, SlowDownPolicy


class RecordingSim:
    def __init__(self):
        self.slowed: list[tuple[str, float, float]] = []
        self.released: list[str] = []
        self.in_junction: set[str] = set()

    def slow_down(self, vid, speed, duration):
        self.slowed.append((vid, speed, duration))
        return True

    def release(self, vid):
        self.released.append(vid)
        return True

    def vehicle_lane(self, vid):
        return ":C_3_0" if vid in self.in_junction else "N2C_0"


def _latest(prob, severe, ttc, kind, cls_i, cls_j, xy_i, xy_j, step_i, step_j, speed_i, speed_j):
    n = len(prob)
    return {"agent_i": np.array([f"i{k}" for k in range(n)], dtype=object),
            "agent_j": np.array([f"j{k}" for k in range(n)], dtype=object),
            "prob": np.asarray(prob, float), "severe": np.asarray(severe, float), "ttc": np.asarray(ttc, float),
            "kind": np.asarray(kind), "class_i": np.asarray(cls_i), "class_j": np.asarray(cls_j),
            "xy_i": np.asarray(xy_i, float), "xy_j": np.asarray(xy_j, float),
            "step_i": np.asarray(step_i, float), "step_j": np.asarray(step_j, float),
            "speed_i": np.asarray(speed_i, float), "speed_j": np.asarray(speed_j, float)}


# pair 0: car i drives east at 10 m/s towards a walker j ahead; pair 1: a cyclist i rides behind
# car j (both east); pair 2: car-car, above threshold (never acted on); pair 3: a car and a walker
# with a low probability; pair 4: a car and a walker whose conflict is 4 s away.
LATEST = _latest(
    prob=[0.6, 0.7, 0.9, 0.1, 0.8], severe=[0.4, 0.1, 0.9, 0.0, 0.5], ttc=[1.5, 1.0, 1.0, 2.0, 4.0],
    kind=[VEH_PED, VEH_CYC, VEH_VEH, VEH_PED, VEH_PED], cls_i=[CAR, BIKER, CAR, CAR, CAR],
    cls_j=[PEDESTRIAN, CAR, CAR, PEDESTRIAN, PEDESTRIAN],
    xy_i=[[0, 0], [0, 0], [0, 0], [0, 0], [0, 0]], xy_j=[[8, 1], [6, 0], [5, 0], [5, 0], [20, 0]],
    step_i=[[4, 0], [2, 0], [4, 0], [4, 0], [4, 0]], step_j=[[0, 0.5], [4, 0], [4, 0], [0, 0], [0, 0.5]],
    speed_i=[10, 5, 10, 10, 10], speed_j=[1.2, 10, 10, 1, 1.2],
)


def test_default_policy_slows_every_vehicle_of_a_hot_vru_pair():
    sim = RecordingSim()
    SlowDownPolicy(sim, ControlConfig(policy="slow", threshold=0.5, approach_only=False)).act(LATEST)
    assert sorted(v for v, _, _ in sim.slowed) == ["i0", "i4", "j1"]  # the vehicle side of each VRU pair
    assert all(s == 2.0 and d == 1.0 for _, s, d in sim.slowed)


def test_approach_only_max_ttc_severe_trigger_and_decel():
    sim = RecordingSim()
    cfg = ControlConfig(policy="slow", threshold=0.5, approach_only=True)
    SlowDownPolicy(sim, cfg).act(LATEST)
    assert sorted(v for v, _, _ in sim.slowed) == ["i0", "i4"]  # car j1 has the cyclist behind it

    sim = RecordingSim()
    SlowDownPolicy(sim, ControlConfig(policy="slow", threshold=0.5, max_ttc=3.0, approach_only=False)).act(LATEST)
    assert sorted(v for v, _, _ in sim.slowed) == ["i0", "j1"]

    sim = RecordingSim()
    SlowDownPolicy(sim, ControlConfig(policy="slow", threshold=0.45, trigger="severe", approach_only=False)).act(LATEST)
    assert [v for v, _, _ in sim.slowed] == ["i4"]

    sim = RecordingSim()
    SlowDownPolicy(sim, ControlConfig(policy="stop", threshold=0.5, decel=4.0, approach_only=True, max_ttc=3.0)).act(LATEST)
    assert sim.slowed == [("i0", 0.0, pytest.approx(10 / 4.0))]  # (v - 0) / decel seconds


def test_held_vehicle_is_released_after_release_ticks_without_a_warning():
    sim = RecordingSim()
    policy = SlowDownPolicy(sim, ControlConfig(policy="slow", threshold=0.5, max_ttc=3.0, approach_only=True, release_ticks=2))
    policy.act(LATEST)
    quiet = {k: v[:0] for k, v in LATEST.items()}
    policy.act(quiet)
    assert sim.released == []
    policy.act(quiet)
    assert sim.released == ["i0"] and policy.held == {}
    assert policy.summary()["slowdown_log"]["vehicle"] == ["i0"]
    assert policy.summary()["slowdowns"] == 1 and policy.summary()["vehicle_seconds_held"] == pytest.approx(0.8)


def test_confirm_acts_only_after_consecutive_hot_ticks_of_the_same_pair():
    sim = RecordingSim()
    policy = SlowDownPolicy(sim, ControlConfig(policy="slow", threshold=0.5, approach_only=False, confirm_ticks=2))
    policy.act(LATEST)
    assert sim.slowed == []  # every pair hot for one tick only
    only_pair_0 = {k: v[:1] for k, v in LATEST.items()}
    policy.act(only_pair_0)
    assert [v for v, _, _ in sim.slowed] == ["i0"]  # pair 0 hot twice in a row; j1 and i4 were not
    policy.act({k: v[:0] for k, v in LATEST.items()})
    policy.act(only_pair_0)  # the streak was broken by a tick without the pair
    assert [v for v, _, _ in sim.slowed] == ["i0"]


@pytest.mark.parametrize("bad", [dict(policy="brake"), dict(trigger="any"), dict(threshold=1.5), dict(speed=-1.0),
                                 dict(decel=0.0), dict(max_ttc=0.0), dict(release_ticks=0),
                                 dict(junction_max_ttc=-1.0), dict(confirm_ticks=0)])
def test_control_config_rejects_bad_values(bad):
    with pytest.raises(ValueError):
        ControlConfig(**bad)


def test_ab_travel_time_counts_trips_the_control_left_unfinished(tmp_path):
    import json

    from sfem_sumo.safety.cli import compare_ab, format_ab

    def write(name, trips, unfinished):
        folder = tmp_path / name
        folder.mkdir()
        traffic = {"trips": {"agent_id": [t[0] for t in trips], "class": [t[1] for t in trips], "duration": [t[2] for t in trips]},
                   "unfinished": {"agent_id": [u[0] for u in unfinished], "duration": [u[1] for u in unfinished]}}
        (folder / "metrics.json").write_text(json.dumps({"conflicts": {"traffic": traffic}}))
        return folder

    off = write("off", [("a", "Car", 10.0), ("b", "Car", 20.0), ("c", "Car", 30.0)], [])
    on = write("on", [("a", "Car", 12.0)], [("b", 50.0)])  # b held to the end; c never departed
    t = compare_ab(off, on)
    assert t["travel_time"]["Car"] == {"trips": 1, "off_s": 10.0, "on_s": 12.0, "change": pytest.approx(0.2)}
    b = t["travel_time_with_unfinished"]["Car"]
    assert (b["trips"], b["unfinished_on"], b["off_s"], b["on_s"]) == (2, 1, 15.0, 31.0)
    assert "with unfinished" in format_ab(t)

    # a run still going (its conflicts are scored only when it ends) is refused, not read as zeros
    from sfem_sumo.errors import UserError

    (on / "metrics.json").write_text(json.dumps({"status": "running", "conflicts": {"partial": "scores are computed when the run ends"}}))
    with pytest.raises(UserError, match="has not finished"):
        compare_ab(off, on)


def test_junction_max_ttc_holds_vehicles_inside_a_junction_only_for_imminent_conflicts():
    sim = RecordingSim()
    policy = SlowDownPolicy(sim, ControlConfig(policy="stop", threshold=0.5, junction_max_ttc=2.0, approach_only=False))
    policy.act(LATEST)
    assert sorted(v for v, _, _ in sim.slowed) == ["i0", "i4", "j1"]
    sim.in_junction = {"i0", "i4"}  # i0's conflict is 1.5 s ahead: kept; i4's 4 s: released at once
    sim.slowed.clear()
    policy.act(LATEST)
    assert sim.released == ["i4"] and sim.slowed == [] and set(policy.held) == {"i0", "j1"}
    sim = RecordingSim()
    sim.in_junction = {"i0", "i4", "j1"}
    SlowDownPolicy(sim, ControlConfig(policy="stop", threshold=0.5, junction_max_ttc=0.0, approach_only=False)).act(LATEST)
    assert sim.slowed == []


class LaneSim(RecordingSim):
    """A stand-in that also knows each vehicle's lane and distance to the lane's end."""

    def __init__(self, left: dict[str, float]):
        super().__init__()
        self.left = dict(left)
        self.speeds: list[tuple[str, float]] = []

    def set_speed(self, vid, speed):
        self.speeds.append((vid, speed))
        return True

    def lane_end_distance(self, vid):
        lane = ":C_3_0" if vid in self.in_junction else "N2C_0"
        return lane, self.left[vid]


def _one_pair(speed=10.0, prob=0.6, time=0.0):
    latest = _latest(prob=[prob], severe=[0.4], ttc=[1.5], kind=[VEH_PED], cls_i=[CAR], cls_j=[PEDESTRIAN],
                     xy_i=[[0, 0]], xy_j=[[8, 1]], step_i=[[4, 0]], step_j=[[0, 0.5]], speed_i=[speed], speed_j=[1.2])
    latest["time"] = time
    return latest


def test_stop_at_line_caps_speed_on_the_braking_curve_and_waits_there():
    sim = LaneSim({"i0": 25.0})
    policy = SlowDownPolicy(sim, ControlConfig(policy="stop", threshold=0.5, stop_at="line", line_decel=3.0, line_margin=1.0))
    policy.act(_one_pair(speed=10.0))
    assert sim.slowed == []  # no slowDown: a speed cap
    assert sim.speeds == [("i0", pytest.approx(np.sqrt(2 * 3.0 * 24.0)))]  # 12 m/s: no braking yet at 10 m/s
    sim.left["i0"] = 6.0
    policy.act(_one_pair(speed=8.0, time=0.4))
    assert sim.speeds[-1] == ("i0", pytest.approx(np.sqrt(2 * 3.0 * 5.0)))
    sim.left["i0"] = 0.5  # at the line: held at 0 while warned, and while the release ticks run
    policy.act(_one_pair(speed=1.0, time=0.8))
    policy.act(_one_pair(prob=0.0, time=1.2))
    assert sim.speeds[-2:] == [("i0", 0.0), ("i0", 0.0)] and sim.released == []
    policy.act(_one_pair(prob=0.0, time=1.6))
    policy.act(_one_pair(prob=0.0, time=2.0))
    assert sim.released == ["i0"] and policy.actions == 1 and not policy.held


def test_stop_at_line_leaves_a_vehicle_too_close_to_stop_and_stops_one_inside_the_junction():
    sim = LaneSim({"i0": 5.0})  # 10 m/s needs 10 m/s² to stop within 4 m: not held
    policy = SlowDownPolicy(sim, ControlConfig(policy="stop", threshold=0.5, stop_at="line"))
    policy.act(_one_pair(speed=10.0))
    assert sim.speeds == [] and sim.slowed == [] and policy.actions == 0
    sim.in_junction.add("i0")  # inside the junction: braked where it is, as with stop_at="here"
    policy.act(_one_pair(speed=10.0, time=0.4))
    assert sim.slowed == [("i0", 0.0, 1.0)] and policy.actions == 1


def test_hold_keeps_the_target_speed_once_the_ramp_is_over():
    sim = LaneSim({"i0": 50.0})
    policy = SlowDownPolicy(sim, ControlConfig(policy="stop", threshold=0.5, hold=True, slow_time=1.0))
    policy.act(_one_pair(time=0.0))
    policy.act(_one_pair(time=0.4))
    assert sim.slowed == [("i0", 0.0, 1.0)] and sim.speeds == []
    policy.act(_one_pair(time=1.2))
    assert sim.speeds == [("i0", 0.0)]
    policy.act(_one_pair(time=1.6))
    assert sim.speeds == [("i0", 0.0)]  # set once

    sim = LaneSim({"i0": 50.0})  # without hold, SUMO takes over after the ramp (a braking pulse)
    policy = SlowDownPolicy(sim, ControlConfig(policy="stop", threshold=0.5, hold=False))
    for t in (0.0, 0.4, 1.2, 1.6):
        policy.act(_one_pair(time=t))
    assert sim.slowed == [("i0", 0.0, 1.0)] and sim.speeds == []


def test_line_config_validation():
    with pytest.raises(ValueError, match="stop_at"):
        ControlConfig(policy="stop", stop_at="there")
    with pytest.raises(ValueError, match="line decelerations"):
        ControlConfig(policy="stop", line_decel=6.0, line_max_decel=4.5)


class DriverSim(LaneSim):
    """A stand-in that records speed modes and vehicle parameters."""

    def __init__(self):
        super().__init__({})
        self.modes: list[tuple[str, int]] = []
        self.params: list[tuple[str, str, str]] = []

    def set_speed_mode(self, vid, mode):
        self.modes.append((vid, mode))
        return True

    def set_vehicle_parameter(self, vid, key, value):
        self.params.append((vid, key, value))
        return True

    def vehicle_types(self, vclasses):
        return ["ped_t", "bike_t"]


def test_alert_makes_a_careless_driver_attentive_until_released_and_leaves_others_alone():
    from sfem_sumo.safety.control import CARELESS_SPEED_MODE, DEFAULT_SPEED_MODE, Careless

    sim = DriverSim()
    drivers = Careless(sim, share=1.0, seed=0)
    drivers.ignored_types = "ped_t bike_t"
    drivers.careless_ids.add("i0")
    policy = SlowDownPolicy(sim, ControlConfig(policy="alert", threshold=0.5, release_ticks=2), careless=drivers)
    policy.act(_one_pair(time=0.0))
    assert sim.modes == [("i0", DEFAULT_SPEED_MODE)] and sim.params == [("i0", "junctionModel.ignoreTypes", "")]
    assert sim.slowed == [] and sim.speeds == [] and policy.actions == 1
    policy.act(_one_pair(prob=0.0, time=0.4))
    policy.act(_one_pair(prob=0.0, time=0.8))  # released: careless again
    assert sim.modes[-1] == ("i0", CARELESS_SPEED_MODE) and sim.params[-1] == ("i0", "junctionModel.ignoreTypes", "ped_t bike_t")
    assert sim.released == [] and not policy.held

    drivers.careless_ids.clear()  # an attentive driver: nothing to do
    policy.act(_one_pair(time=1.2))
    assert len(sim.modes) == 2 and policy.actions == 1 and not policy.held


def test_alert_brakes_any_vehicle_whose_conflict_is_imminent():
    from sfem_sumo.safety.control import Careless

    sim = DriverSim()
    drivers = Careless(sim, share=1.0, seed=0)
    drivers.ignored_types = "ped_t"
    cfg = ControlConfig(policy="alert", threshold=0.5, release_ticks=1, alert_brake_ttc=2.0)
    policy = SlowDownPolicy(sim, cfg, careless=drivers)
    policy.act(_one_pair(time=0.0))  # an attentive driver, conflict in 1.5 s: braked, not alerted
    assert sim.slowed == [("i0", 0.0, 1.0)] and sim.modes == [] and policy.actions == 1
    policy.act(_one_pair(time=0.4))  # still warned: not braked again
    assert len(sim.slowed) == 1
    policy.act(_one_pair(prob=0.0, time=0.8))
    assert sim.released == ["i0"] and not policy.held

    far = _one_pair(time=1.2)
    far["ttc"] = np.array([4.0])  # not imminent: no braking, and nothing to alert
    policy.act(far)
    assert len(sim.slowed) == 1 and policy.actions == 1
