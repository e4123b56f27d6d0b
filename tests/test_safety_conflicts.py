"""Conflict detection on hand-built pairs, and the vectorised detector against a loop oracle."""

from __future__ import annotations

import math

import numpy as np
import pytest

from sfem_sumo.classes import BIKER, BUS, CAR, PEDESTRIAN, SKATER
from sfem_sumo.safety.conflicts import (
    VEH_CYC,
    VEH_PED,
    VEH_VEH,
    ConflictConfig,
    candidate_pairs,
    detect,
    pair_kind,
    pair_probabilities,
    position_jumps,
)

CFG = ConflictConfig()
T = 12


def line(start, velocity, steps=T + 1, dt=0.4):
    """(steps, 2) straight path from ``start`` at ``velocity`` m/s."""
    t = np.arange(steps)[:, None] * dt
    return np.asarray(start, float)[None] + t * np.asarray(velocity, float)[None]


def oracle(pi, pj, kind, cfg=CFG):
    """One pair, plain loops over steps and segments: (conflict, severe, ttc, min_sep, pet, ongoing)."""
    S = len(pi)
    dist, sev_d = cfg.distance[kind], cfg.severe_distance[kind]
    seps = [math.dist(pi[s], pj[s]) for s in range(S)]

    def moves(path, s):
        return math.dist(path[s], path[s - 1]) > cfg.moving_speed * cfg.dt

    # separations count where the vehicle moves (i; for vehicle-vehicle either of them)
    counted = [seps[s] if moves(pi, s) or (kind == VEH_VEH and moves(pj, s)) else math.inf for s in range(S)]
    min_sep = min(counted[1:])

    def alongside(s):  # a walker moving alongside the vehicle: the conflict distance does not count
        if kind != VEH_PED or not (moves(pi, s) and moves(pj, s)):
            return False
        ax, ay = pi[s][0] - pi[s - 1][0], pi[s][1] - pi[s - 1][1]
        bx, by = pj[s][0] - pj[s - 1][0], pj[s][1] - pj[s - 1][1]
        return abs(ax * by - ay * bx) < math.sin(math.radians(cfg.min_crossing_angle_deg)) * math.hypot(ax, ay) * math.hypot(bx, by)

    close = [s for s in range(1, S) if (counted[s] < dist and not alongside(s)) or counted[s] < sev_d]

    def jump(path, s):  # segment s moves sideways faster than max_lateral_speed against each neighbour
        if S - 1 < 2:
            return False
        d = [(path[k + 1][0] - path[k][0], path[k + 1][1] - path[k][1]) for k in range(S - 1)]
        limit = cfg.max_lateral_speed * cfg.dt
        for k in (s - 1, s + 1):
            if not 0 <= k < S - 1:
                continue
            if math.hypot(*d[k]) <= cfg.moving_speed * cfg.dt:
                sideways = math.hypot(*d[s])
            else:
                sideways = abs(d[s][0] * d[k][1] - d[s][1] * d[k][0]) / math.hypot(*d[k])
            if sideways <= limit:
                return False
        return True

    first = close[0] if close else None
    best = None  # (gap, later passage) in steps
    for s in range(S - 1):
        ax, ay = pi[s]
        dax, day = pi[s + 1][0] - ax, pi[s + 1][1] - ay
        for t in range(S - 1):
            bx, by = pj[t]
            dbx, dby = pj[t + 1][0] - bx, pj[t + 1][1] - by
            la, lb = math.hypot(dax, day), math.hypot(dbx, dby)
            if la <= cfg.moving_speed * cfg.dt or lb <= cfg.moving_speed * cfg.dt or jump(pi, s) or jump(pj, t):
                continue
            den = dax * dby - day * dbx
            if abs(den) < math.sin(math.radians(cfg.min_crossing_angle_deg)) * la * lb:
                continue
            rx, ry = bx - ax, by - ay
            u = (rx * dby - ry * dbx) / den
            w = (rx * day - ry * dax) / den
            if 0 <= u <= 1 and 0 <= w <= 1:
                cand = (abs((s + u) - (t + w)), max(s + u, t + w))
                if best is None or cand[0] < best[0]:
                    best = cand
    pet = None if best is None else best[0] * cfg.dt
    pet_conflict = pet is not None and pet < cfg.pet and best[1] > 0
    conflict = first is not None or pet_conflict
    severe = min_sep < sev_d or (pet_conflict and pet < cfg.severe_pet)
    onsets = [s for s in (first, best[1] if pet_conflict else None) if s is not None]
    ttc = min(onsets) * cfg.dt if conflict else None
    return conflict, severe, ttc, min_sep, pet, seps[0] < dist


def check_against_oracle(pi, pj, kind):
    r = detect(pi[None], pj[None], np.array([kind]), CFG)
    c, s, ttc, ms, pet, ongoing = oracle(pi.tolist(), pj.tolist(), kind)
    assert bool(r.conflict[0]) == c and bool(r.severe[0]) == s and bool(r.ongoing[0]) == ongoing
    assert r.min_sep[0] == pytest.approx(ms) or r.min_sep[0] == ms == math.inf
    assert (np.isnan(r.ttc[0]) and ttc is None) or r.ttc[0] == pytest.approx(ttc)
    assert (np.isnan(r.pet[0]) and pet is None) or r.pet[0] == pytest.approx(pet)
    return r


def test_pair_kinds():
    ci = np.array([CAR, PEDESTRIAN, BUS, BIKER, PEDESTRIAN, CAR])
    cj = np.array([PEDESTRIAN, CAR, BIKER, BIKER, PEDESTRIAN, BUS])
    assert pair_kind(ci, cj).tolist() == [VEH_PED, VEH_PED, VEH_CYC, -1, -1, VEH_VEH]


def test_crossing_at_the_same_time_is_a_severe_conflict():
    car = line((-20, 0), (10, 0))  # reaches x = 0 at 2.0 s (step 5)
    ped = line((0, -2.5), (0, 1.25))  # reaches y = 0 at 2.0 s
    r = check_against_oracle(car, ped, VEH_PED)
    assert r.conflict[0] and r.severe[0] and r.pet[0] == pytest.approx(0.0)
    # first step closer than 2 m: |(-20 + 4 s, -2.5 + 0.5 s)| < 2 from s = 5 - ...
    assert r.ttc[0] == pytest.approx(0.4 * min(s for s in range(1, 13) if math.hypot(-20 + 4 * s, -2.5 + 0.5 * s) < 2))


def test_crossing_with_a_gap_is_a_pet_conflict_only_below_two_seconds():
    car = line((-20, 0), (10, 0))  # at x = 0 at step 5
    ped_late = line((0, -7.2), (0, 2.0))  # at y = 0 at 3.6 s: PET 1.6 s
    r = check_against_oracle(car, ped_late, VEH_PED)
    assert r.conflict[0] and not r.severe[0] and r.pet[0] == pytest.approx(1.6)
    assert r.min_sep[0] == pytest.approx(3.2) and r.ttc[0] == pytest.approx(3.6)  # the later passage
    ped_later = line((0, -8.8), (0, 2.0))  # PET 2.4 s
    r = check_against_oracle(car, ped_later, VEH_PED)
    assert not r.conflict[0] and r.pet[0] == pytest.approx(2.4)


def test_parallel_lanes_are_no_conflict():
    a = line((0, 0), (10, 0))
    b = line((2, 3.2), (10, 0))
    r = check_against_oracle(a, b, VEH_VEH)
    assert not r.conflict[0] and np.isnan(r.pet[0]) and r.min_sep[0] == pytest.approx(math.hypot(2, 3.2))


def test_following_in_one_lane_is_no_crossing():
    leader = line((10, 0), (10, 0))
    follower = line((0, 0), (10, 0))  # 1 s behind: same points, same direction
    r = check_against_oracle(leader, follower, VEH_VEH)
    assert not r.conflict[0] and np.isnan(r.pet[0])


def test_head_on_and_passing():
    a = line((0, 0), (10, 0))
    head_on = line((80, 0), (-10, 0))  # meet at 4 s in the same lane
    r = check_against_oracle(a, head_on, VEH_VEH)
    assert r.conflict[0] and r.severe[0] and np.isnan(r.pet[0])  # oncoming is not a crossing
    passing = line((80, 3.2), (-10, 0))  # the next lane: pass 3.2 m apart
    r = check_against_oracle(a, passing, VEH_VEH)
    assert not r.conflict[0] and r.min_sep[0] == pytest.approx(3.2)


def test_standing_pedestrian_beside_the_road_and_ongoing():
    car = line((-20, 0), (10, 0))
    ped = line((0, 1.5), (0, 0))  # standing 1.5 m from the car's path
    r = check_against_oracle(car, ped, VEH_PED)
    assert r.conflict[0] and not r.severe[0] and np.isnan(r.pet[0])  # a standing person crosses nothing
    close = line((0.5, 0.5), (0, 0))
    r = check_against_oracle(line((0, 0), (0, 0)), close, VEH_PED)
    assert r.ongoing[0]


def test_a_walker_alongside_the_road_is_no_conflict_a_close_pass_of_a_cyclist_is():
    car = line((-20, 0), (10, 0))
    for vx in (1.3, -1.3):  # on the pavement 1.7 m from the car's path, either direction; level at 2 s
        r = check_against_oracle(car, line((-2 * vx, 1.7), (vx, 0)), VEH_PED)
        assert not r.conflict[0] and r.min_sep[0] == pytest.approx(1.7)
    r = check_against_oracle(car, line((-2.6, 0.8), (1.3, 0)), VEH_PED)  # 0.8 m: severe, alongside or not
    assert r.conflict[0] and r.severe[0]
    r = check_against_oracle(car, line((0, 1.7), (0, 0)), VEH_PED)  # standing at the kerb: counted
    assert r.conflict[0] and not r.severe[0]
    r = check_against_oracle(car, line((-8, 1.3), (4.0, 0)), VEH_CYC)  # a cyclist passed at 1.3 m
    assert r.conflict[0] and not r.severe[0]


def test_a_standing_vehicle_is_no_conflict_and_the_vehicle_comes_first():
    walker = line((-3.0, 0.5), (1.25, 0))  # walks past the car's front bumper, 0.5 m away
    waiting = line((0.0, 0.0), (0, 0))
    r = check_against_oracle(waiting, walker, VEH_PED)
    assert not r.conflict[0] and not r.severe[0] and r.min_sep[0] == math.inf
    creeping = line((0.0, -1.5), (0, 1.0))  # the same car edging forward at 1 m/s
    assert check_against_oracle(creeping, walker, VEH_PED).severe[0]
    # vehicle-vehicle: one of the two moving is enough (a car running into a standing one)
    assert check_against_oracle(line((0.0, 4.0), (0, -5.0)), waiting, VEH_VEH).severe[0]
    assert check_against_oracle(waiting, line((0.0, 4.0), (0, -5.0)), VEH_VEH).severe[0]
    # candidate pairs put the vehicle first whatever the agents' order
    i, j, kind = candidate_pairs(np.array([[0.0, 0.5], [0.0, 0.0], [3.0, 0.0]]), np.array([PEDESTRIAN, CAR, BIKER]), CFG)
    assert sorted(zip(i.tolist(), j.tolist(), kind.tolist())) == [(1, 0, VEH_PED), (1, 2, VEH_CYC)]


def test_vectorised_detector_matches_the_loop_oracle_on_random_pairs():
    rng = np.random.default_rng(3)
    P = 300
    start_i = rng.uniform(-15, 15, (P, 2))
    start_j = rng.uniform(-15, 15, (P, 2))
    vel_i = rng.normal(0, 5, (P, 2))
    vel_j = rng.normal(0, 2, (P, 2))
    turn = rng.normal(0, 0.3, (P, 1))
    t = np.arange(T + 1)[None, :, None] * 0.4
    pi = start_i[:, None] + t * vel_i[:, None]  # (P, S, 2) straight
    ang = turn * np.arange(T + 1)[None]  # (P, S) curving j
    step_j = np.stack([np.cos(ang), np.sin(ang)], -1) * np.linalg.norm(vel_j, axis=1)[:, None, None] * 0.4
    pj = start_j[:, None] + np.cumsum(step_j, axis=1) - step_j[:, :1]
    pj[rng.random(P) < 0.2] = start_j[rng.random(P) < 1.0][:1, None]  # some stand still
    pi[rng.random(P) < 0.15] = start_i[:1, None]  # some vehicles stand still
    stop = rng.random(P) < 0.15  # and some stop half way
    pi[stop, 6:] = pi[stop, 6:7]
    along = rng.random(P) < 0.25  # some walk (or ride) alongside, 0.5-3 m off the vehicle's line
    offset = np.stack([-vel_i[:, 1], vel_i[:, 0]], 1) / np.linalg.norm(vel_i, axis=1)[:, None] * rng.uniform(0.5, 2.5, (P, 1))
    lateral = start_i + offset + rng.uniform(-10, 10, (P, 1)) * vel_i / np.linalg.norm(vel_i, axis=1)[:, None]
    pj[along] = (lateral[:, None] + t * (vel_i * rng.choice([-0.2, 0.15], (P, 1)))[:, None])[along]
    kind = rng.integers(0, 3, P)
    kind[along & (rng.random(P) < 0.6)] = VEH_PED  # mostly walkers beside the road
    jumper = rng.random(P) < 0.25  # some change lanes the SUMO way: a sideways jump in one step
    at = rng.integers(0, T, P)
    side = np.stack([-vel_i[:, 1], vel_i[:, 0]], 1) / np.linalg.norm(vel_i, axis=1)[:, None] * rng.uniform(0.5, 4, (P, 1))
    for p in np.flatnonzero(jumper):
        pi[p, at[p] + 1:] += side[p]
    small = ConflictConfig(chunk_elements=5000)  # several chunks
    r = detect(pi, pj, kind, small)
    n_conf = 0
    for p in range(P):
        c, s, ttc, ms, pet, ongoing = oracle(pi[p].tolist(), pj[p].tolist(), int(kind[p]))
        n_conf += c
        assert (bool(r.conflict[p]), bool(r.severe[p]), bool(r.ongoing[p])) == (c, s, ongoing), p
        assert r.min_sep[p] == pytest.approx(ms) or r.min_sep[p] == ms == math.inf
        assert (np.isnan(r.ttc[p]) and ttc is None) or r.ttc[p] == pytest.approx(ttc)
        assert (np.isnan(r.pet[p]) and pet is None) or r.pet[p] == pytest.approx(pet)
    assert 10 < n_conf < P - 10  # both outcomes are exercised


def test_probabilities_count_samples_and_pruning_is_exact():
    car_now, ped_now = np.array([-20.0, 0.0]), np.array([0.0, -2.5])
    last = np.stack([car_now, ped_now, [500.0, 500.0]])  # a far car: never a candidate
    hits = line(car_now, (10, 0))[1:]
    misses = line(car_now, (2, 0))[1:]  # too slow to meet the pedestrian
    ped = line(ped_now, (0, 1.25))[1:]
    far = np.full((T, 2), 500.0)
    samples = np.stack([np.stack([hits, ped, far])] * 3 + [np.stack([misses, ped, far])])  # (K=4, A=3, T, 2)
    cls = np.array([CAR, PEDESTRIAN, CAR])
    i, j, kind = candidate_pairs(last, cls, CFG)
    assert list(zip(i.tolist(), j.tolist(), kind.tolist())) == [(0, 1, VEH_PED)]
    out = pair_probabilities(samples.astype(np.float32), last, i, j, kind, CFG)
    assert out["prob"][0] == pytest.approx(0.75) and out["severe"][0] == pytest.approx(0.75)
    assert np.isfinite(out["ttc"][0])
    # a pair pruned by the reach bound has probability 0, as the detector says
    i2, j2, k2 = np.array([0]), np.array([2]), np.array([VEH_VEH])
    assert pair_probabilities(samples, last, i2, j2, k2, CFG)["prob"][0] == 0.0
    assert not detect(samples[:, [0]], samples[:, [2]], k2, CFG).conflict.any()


def test_pruned_probabilities_equal_the_detector_on_every_sample_and_pair():
    rng = np.random.default_rng(5)
    A, K = 40, 8
    last = rng.uniform(0, 60, (A, 2))
    v = rng.normal(0, 4, (A, 2))
    steps = np.arange(1, T + 1)[None, None, :, None] * 0.4
    samples = last[None, :, None] + steps * (v[None, :, None] + rng.normal(0, 1.0, (K, A, 1, 2)))  # (K, A, T, 2)
    cls = rng.choice([CAR, BUS, PEDESTRIAN, BIKER], A)
    i, j, kind = candidate_pairs(last, cls, CFG)
    out = pair_probabilities(samples, last, i, j, kind, CFG)
    paths = np.concatenate([np.broadcast_to(last[None, :, None], (K, A, 1, 2)), samples], axis=2).astype(np.float32)
    full = detect(paths[:, i], paths[:, j], kind, CFG)  # (K, P), no pruning
    n = full.conflict.sum(0)
    assert 0 < (n > 0).sum() < len(i)
    assert np.array_equal(out["prob"], n / K)
    assert np.array_equal(out["severe"], full.severe.sum(0) / K)
    with np.errstate(invalid="ignore"):
        ttc = np.where(n > 0, np.where(full.conflict, full.ttc, 0.0).sum(0) / np.maximum(n, 1), np.nan)
    np.testing.assert_allclose(out["ttc"], ttc, rtol=1e-6, equal_nan=True)


def test_a_lane_change_jump_crosses_nothing_a_gradual_one_does():
    """SUMO changes lanes in one step: a car 3.2 m to the side jumps into the cyclist's lane
    behind it. The jump's segment would 'cross' the cyclist's path a moment after the cyclist
    passed (a severe PET); it is a position jump and crosses nothing. A lane change at 2 m/s
    sideways over four steps is a real crossing and stays a conflict."""
    from sfem_sumo.safety.conflicts import position_jumps

    bike = line((0.0, 0.0), (4.0, 0.0))  # 4 m/s along y = 0
    car = line((-2.0, 3.2), (4.0, 0.0))
    car[4:, 1] -= 3.2  # jumps into the bike's lane between steps 3 and 4
    jumps = position_jumps(car, CFG)
    assert jumps.tolist() == [s == 3 for s in range(T)]
    r = check_against_oracle(car, bike, VEH_CYC)
    assert not r.severe[0] and np.isnan(r.pet[0]) and r.min_sep[0] > 1.5
    slow = line((-1.0, 3.2), (2.0, 0.0))  # 2 m/s ahead, and 0.8 m (2 m/s) sideways per step over four steps
    slow[:, 1] -= np.clip(np.arange(T + 1) - 1, 0, 4) * 0.8
    assert not position_jumps(slow, CFG).any()
    r = check_against_oracle(slow, bike, VEH_CYC)
    assert r.conflict[0] and not np.isnan(r.pet[0])
    standing = np.zeros((T + 1, 2))
    standing[6:] = (0.0, 2.0)  # a person standing, then 2 m away one step later
    assert position_jumps(standing, CFG).tolist() == [s == 5 for s in range(T)]


def test_lane_changes_against_the_loop_oracle():
    """Random lane changes beside a road user in the target lane: sideways jumps of 0.5-4 m in
    one step, or the same change spread over three steps; the detector equals the oracle, and the
    jump rule changes the outcome of some pairs (so the oracle comparison exercises it)."""
    import dataclasses

    rng = np.random.default_rng(11)
    P = 400
    t = np.arange(T + 1)[None, :, None] * 0.4
    vel = np.stack([rng.uniform(1, 12, P), np.zeros(P)], 1)  # (P, 2) along x
    pi = rng.uniform(-10, 0, (P, 1, 2)) + t * vel[:, None]
    side = rng.uniform(0.5, 4.0, P) * rng.choice([-1, 1], P)
    at = rng.integers(0, T - 2, P)
    gradual = rng.random(P) < 0.4
    for p in range(P):
        if gradual[p]:
            pi[p, at[p] + 1 : at[p] + 4, 1] += side[p] * np.array([1, 2, 3]) / 3
            pi[p, at[p] + 4 :, 1] += side[p]
        else:
            pi[p, at[p] + 1 :, 1] += side[p]
    offset = pi[:, :1, :] + np.stack([rng.uniform(-8, 8, P), side * rng.uniform(0.2, 0.8, P)], 1)[:, None]
    pj = offset + t * np.stack([rng.uniform(0.5, 8, P), np.zeros(P)], 1)[:, None]  # in the target lane, same way
    kind = rng.choice([VEH_CYC, VEH_VEH, VEH_PED], P)
    r = detect(pi, pj, kind, CFG)
    for p in range(P):
        c, s, ttc, ms, pet, ongoing = oracle(pi[p].tolist(), pj[p].tolist(), int(kind[p]))
        assert (bool(r.conflict[p]), bool(r.severe[p])) == (c, s), p
        assert (np.isnan(r.pet[p]) and pet is None) or r.pet[p] == pytest.approx(pet)
        assert (np.isnan(r.ttc[p]) and ttc is None) or r.ttc[p] == pytest.approx(ttc)
    no_rule = detect(pi, pj, kind, dataclasses.replace(CFG, max_lateral_speed=math.inf))
    changed = np.isnan(r.pet) & ~np.isnan(no_rule.pet)
    assert changed.sum() > 10 and not changed[gradual & (np.abs(side) / 3 < CFG.max_lateral_speed * CFG.dt)].any()


def test_compiled_detector_equals_the_numpy_grids_exactly():
    """float32 sample paths (as the live loop's), position jumps included: the compiled pass
    gives the numpy version's booleans and times bit for bit."""
    rng = np.random.default_rng(11)
    K, P = 6, 400
    start = rng.uniform(-12, 12, (2, P, 2))
    vel = rng.normal(0, [[[4.0]], [[1.5]]], (2, P, 2))
    t = np.arange(T + 1)[:, None] * 0.4
    paths = start[:, None, :, None] + t[None, None] * vel[:, None, :, None] + rng.normal(0, 0.3, (2, K, P, T + 1, 2))
    stand = rng.random(P) < 0.2  # some vehicles stand
    paths[0][:, stand] = start[0][stand][None, :, None, :]
    jumpers = rng.random(P) < 0.2
    paths[0][:, jumpers, 7:] += 3.0  # a sideways jump
    pi, pj = paths.astype(np.float32)
    kind = rng.integers(0, 3, P)
    jumps = (position_jumps(pi, CFG), position_jumps(pj, CFG))
    assert jumps[0].any()
    fast = detect(pi, pj, kind, CFG, jumps, compiled=True)
    slow = detect(pi, pj, kind, ConflictConfig(chunk_elements=20_000), jumps, compiled=False)
    for name in ("conflict", "severe", "ongoing", "ttc", "min_sep", "pet"):
        assert np.array_equal(getattr(fast, name), getattr(slow, name), equal_nan=name in ("ttc", "pet")), name
    assert 50 < fast.conflict.sum() < fast.conflict.size - 50


def _city_tick(rng, A=120, K=6, jumpers=0.1, nan_agents=0):
    """A random tick: vehicles and road users in lanes and across them, K float32 samples each,
    some standing, some with sideways jumps, some crossing at angles near the 30 degree limit."""
    cls = rng.choice([CAR, BUS, PEDESTRIAN, BIKER], A, p=[0.4, 0.1, 0.35, 0.15])
    last = rng.uniform(0, 60, (A, 2))
    heading = rng.choice([0.0, np.pi / 2, np.pi, 1.5 * np.pi], A) + rng.choice([0.0, 0.0, np.deg2rad(29.0), np.deg2rad(31.0)], A)
    speed = np.where(rng.random(A) < 0.15, 0.0, rng.uniform(0.5, 12, A))
    v = speed[:, None] * np.c_[np.cos(heading), np.sin(heading)]
    steps = np.arange(1, T + 1)[None, None, :, None] * 0.4
    samples = last[None, :, None] + steps * (v[None, :, None] + rng.normal(0, 0.4, (K, A, 1, 2)))
    samples += rng.normal(0, 0.05, samples.shape).cumsum(2)
    jump = rng.random(A) < jumpers
    at = rng.integers(1, T, A)
    for a in np.flatnonzero(jump):
        samples[:, a, at[a]:] += rng.normal(0, 2.5, 2)
    if nan_agents:
        samples[:, :nan_agents, T - 2:] = np.nan  # beyond a model's horizon
    return last, cls, samples.astype(np.float32)


def test_compiled_probabilities_equal_the_numpy_path_exactly():
    """pair_probabilities' one compiled pass (sample pairs, skips of parallel paths and of
    crossings too far apart in time to be a PET conflict) gives the numpy pruning + detector's
    probabilities and times bit for bit, for K samples and for one path (K = 1)."""
    rng = np.random.default_rng(21)
    seen = 0
    for trial in range(6):
        last, cls, samples = _city_tick(rng, nan_agents=3 if trial == 5 else 0)
        i, j, kind = candidate_pairs(last, cls, CFG)
        for fut in (samples, samples[:1]):
            fast = pair_probabilities(fut, last, i, j, kind, CFG)
            slow = pair_probabilities(fut, last, i, j, kind, CFG, compiled=False)
            for name in ("prob", "severe", "ttc"):
                assert np.array_equal(fast[name], slow[name], equal_nan=True), (trial, name)
            seen += int((fast["prob"] > 0).sum())
    assert seen > 50


def test_compiled_truth_equals_the_numpy_path_exactly():
    from sfem_sumo.safety.conflicts import truth_conflicts

    rng = np.random.default_rng(22)
    for trial in range(4):
        last, cls, samples = _city_tick(rng, K=1, jumpers=0.3)
        i, j, kind = candidate_pairs(last, cls, CFG)
        truth = samples[0].astype(np.float64) + rng.normal(0, 0.01, samples[0].shape)
        fast = truth_conflicts(truth, last, i, j, kind, CFG)
        slow = truth_conflicts(truth, last, i, j, kind, CFG, compiled=False)
        for name in ("conflict", "severe", "ongoing", "ttc", "min_sep", "pet"):
            assert np.array_equal(getattr(fast, name), getattr(slow, name), equal_nan=True), (trial, name)
        assert fast.conflict.any() and np.isfinite(fast.pet).any()


def test_compiled_position_jumps_equal_the_numpy_passes():
    rng = np.random.default_rng(23)
    paths = rng.normal(0, 1.0, (500, T + 1, 2)).cumsum(1)  # rough: many pass the cheap bound
    paths[:100] = line((0, 0), (5, 0))[None] + rng.normal(0, 0.02, (100, T + 1, 2))  # smooth
    paths[100:150, 7:, 1] += 3.2  # lane-change jumps
    for p in (paths, paths.astype(np.float32)):
        fast, slow = position_jumps(p, CFG), position_jumps(p, CFG, compiled=False)
        assert np.array_equal(fast, slow) and fast.any() and not fast.all()


def test_nearly_parallel_paths_are_skipped_only_below_the_crossing_angle():
    """Two straight paths crossing at 28-32 degrees: the compiled detector (which skips pairs
    of paths closer to parallel than 29 degrees) finds the crossings at 30 degrees or more, as
    the numpy grids and the loop oracle do."""
    angles = np.deg2rad(np.linspace(28.0, 32.0, 41))
    car = line((-20.0, 0.0), (10.0, 0.0))
    bikes = np.stack([line((-10 * np.cos(a), -10 * np.sin(a)), (5 * np.cos(a), 5 * np.sin(a))) for a in angles])
    cars = np.broadcast_to(car, bikes.shape)
    kind = np.full(len(angles), VEH_CYC)
    fast = detect(cars, bikes, kind, CFG)
    slow = detect(cars, bikes, kind, CFG, compiled=False)
    for name in ("conflict", "severe", "ttc", "min_sep", "pet"):
        assert np.array_equal(getattr(fast, name), getattr(slow, name), equal_nan=True), name
    crossing = np.isfinite(fast.pet)
    assert crossing[angles >= np.deg2rad(30.0) + 1e-9].all() and not crossing[angles < np.deg2rad(30.0) - 1e-9].any()
    for p in (0, 20, 40):
        check_against_oracle(cars[p], bikes[p], VEH_CYC)


def test_candidate_pairs_equal_the_definition():
    """The looked-up kinds and the one-key sort give the pairs of pair_kind, sorted by the lower
    index then the higher, the vehicle first."""
    rng = np.random.default_rng(24)
    last = rng.uniform(0, 200, (400, 2))
    cls = rng.integers(0, 6, 400)
    i, j, kind = candidate_pairs(last, cls, CFG)
    d = np.linalg.norm(last[:, None] - last[None], axis=-1)
    lo, hi = np.nonzero(np.triu(d < CFG.search_radius, 1))
    k = pair_kind(cls[lo], cls[hi])
    lo, hi, k = lo[k >= 0], hi[k >= 0], k[k >= 0]  # np.nonzero: sorted by lo, then hi
    swap = np.isin(cls[lo], [PEDESTRIAN, BIKER, SKATER])  # a road user who is no vehicle first: swap
    assert np.array_equal(np.where(swap, hi, lo), i) and np.array_equal(np.where(swap, lo, hi), j)
    assert np.array_equal(k, kind) and len(i) > 500
