"""The road head: features, mode paths, sampling over modes, checkpoint round trip, the predictor."""

from __future__ import annotations

import numpy as np
import pytest
import torch

from sfem_sumo.nets.road_head import (
    FEATURES,
    FEATURES_V1,
    RoadHead,
    RoadHeadConfig,
    RoadModes,
    live_road_outputs,
    mode_of_samples,
    mode_paths,
    predict_modes,
    road_features,
)
from sfem_sumo.road_baselines import kinematic_prior_path, lane_following_cv
from sfem_sumo.sim.road import MAX_CONTINUATIONS, PATH_POINTS, PATH_SPACING_M, RoadContext


def _road(n: int = 3, seed: int = 0) -> tuple[np.ndarray, RoadContext]:
    """n agents driving east at various speeds; continuation 0 straight east, 1 a left bend."""
    rng = np.random.default_rng(seed)
    speed = rng.uniform(0.5, 5.0, n)  # metres per tick
    obs = np.stack([np.stack([np.arange(-7, 1) * v, np.full(8, rng.uniform(-0.5, 0.5))], -1) for v in speed])
    road = RoadContext.empty(n)
    s = np.arange(PATH_POINTS) * PATH_SPACING_M
    straight = np.stack([s, 0 * s], -1)
    bend = np.where(s[:, None] <= 20, straight, np.stack([np.full_like(s, 20.0), s - 20], -1))
    road.paths[:, 0] = straight.astype(np.float32)
    road.paths[:, 1] = bend.astype(np.float32)
    road.path_count[:] = 2
    road.path_turn[:, :2] = [0.0, np.pi / 2]
    road.signal_state[:, :2] = [4, 0]
    road.blinkers[1::2] = 2  # every second agent blinks left
    road.speed_limit[:] = 13.9
    road.stop_distance[:] = 20.0
    return obs, road


def test_features_have_the_declared_size_and_mask_absent_continuations():
    obs, road = _road()
    feats, valid, lateral = road_features(obs, np.full(3, 2), road)
    assert feats.shape == (3, MAX_CONTINUATIONS, FEATURES) and np.isfinite(feats).all()
    assert valid[:, :2].all() and not valid[:, 2].any() and not feats[:, 2].any()
    np.testing.assert_allclose(lateral[:, 0], obs[:, -1, 1], atol=1e-6)  # left of an eastward path: +y


def _varied_road(n: int = 200, seed: int = 1) -> tuple[np.ndarray, np.ndarray, RoadContext]:
    """n agents with every kind of context value: 0-3 continuations, no lane, standing agents,
    NaN and infinite gaps, every signal code, blinkers and brake lights, stops ahead or not."""
    rng = np.random.default_rng(seed)
    v = rng.uniform(0, 3, (n, 1)) * (rng.random((n, 1)) > 0.2)  # metres per tick, some standing
    heading = rng.uniform(-np.pi, np.pi, n)
    steps = np.arange(-7, 1)[None, :, None] * v[:, :, None] * np.stack([np.cos(heading), np.sin(heading)], -1)[:, None]
    obs = steps + rng.uniform(-500, 500, (n, 1, 2)) + rng.normal(0, 0.05, (n, 8, 2))  # (n, 8, 2)
    road = RoadContext.empty(n)
    road.path_count[:] = rng.integers(0, MAX_CONTINUATIONS + 1, n)
    s = np.arange(PATH_POINTS) * PATH_SPACING_M
    for i in range(n):
        for c in range(road.path_count[i]):
            turn = rng.uniform(-0.05, 0.05)
            ang = heading[i] + rng.uniform(-0.3, 0.3) + turn * s
            xy = np.cumsum(np.stack([np.cos(ang), np.sin(ang)], -1) * PATH_SPACING_M, 0) + obs[i, -1] + rng.normal(0, 1.5, 2)
            road.paths[i, c] = xy.astype(np.float32)
            road.path_turn[i, c] = turn * 40
            road.signal_state[i, c] = rng.integers(-1, 10)
            road.signal_switch_s[i, c] = rng.choice([np.nan, rng.uniform(0, 90)])
    road.speed_limit[:] = rng.choice([np.nan, 8.3, 13.9], n)
    road.stop_distance[:] = rng.choice([np.nan, 3.0, 250.0, -1.0], n)
    road.in_junction[:] = rng.random(n) > 0.7
    road.blinkers[:] = rng.choice([0, 1, 2, 8, 10], n)
    road.leader_gap[:] = rng.choice([np.nan, np.inf, 4.0, 180.0], n)
    road.leader_speed[:] = np.where(np.isfinite(road.leader_gap), rng.uniform(0, 15, n), np.nan)
    road.stop_ahead_m[:] = rng.choice([np.nan, 0.0, 40.0, 150.0], n)
    return obs, rng.integers(0, 6, n), road


def test_compiled_features_equal_the_numpy_reference():
    obs, class_id, road = _varied_road()
    ref, ref_valid, ref_lateral = road_features(obs, class_id, road)
    out, valid, lateral = road_features(obs, class_id, road, compiled=True)
    assert out.dtype == ref.dtype and out.shape == ref.shape
    np.testing.assert_array_equal(valid, ref_valid)
    np.testing.assert_allclose(out, ref, rtol=0, atol=1e-6)
    np.testing.assert_allclose(lateral[valid], ref_lateral[valid], rtol=0, atol=1e-9)


@pytest.mark.parametrize("cfg", [RoadHeadConfig(stay_mode=True), RoadHeadConfig(), RoadHeadConfig(stay_mode=True, continuations=1),
                                 RoadHeadConfig(features=FEATURES_V1), RoadHeadConfig(prior_mode=True),
                                 RoadHeadConfig(stay_mode=True, prior_mode=True)])
def test_compiled_modes_equal_the_torch_reference(cfg):
    obs, class_id, road = _varied_road()
    torch.manual_seed(0)
    head = RoadHead(cfg)
    with torch.no_grad():  # a head that is not the identity: random output weights
        head.out.weight.normal_(0, 0.3)
        head.out.bias.normal_(0, 0.3)
    prior = obs[:, -1:] + np.random.default_rng(2).normal(0, 1, (len(obs), 12, 2)).cumsum(1)  # (A, T, 2) any paths
    ref = predict_modes(head, obs, class_id, road, compiled=False, prior=prior)
    out = predict_modes(head, obs, class_id, road, compiled=True, prior=prior)
    np.testing.assert_array_equal(np.isnan(out.paths), np.isnan(ref.paths))
    np.testing.assert_allclose(out.paths, ref.paths, rtol=0, atol=1e-4)  # metres, float32 arc lengths
    np.testing.assert_allclose(out.prob, ref.prob, rtol=0, atol=1e-6)
    assert (np.isnan(out.paths[road.path_count == 0])).all() and (out.prob[road.path_count == 0] == 0).all()


@pytest.mark.parametrize("cfg", [RoadHeadConfig(), RoadHeadConfig(stay_mode=True), RoadHeadConfig(continuations=1),
                                 RoadHeadConfig(stay_mode=True, prior_mode=True)])
def test_the_live_road_stage_equals_modes_then_moved_samples(cfg):
    """live_road_outputs (one compiled pass, the MLP on present continuations only) against the
    reference: predict_modes, the most likely mode, the mixture mean and each sample moved onto
    the mode it draws; agents off the lanes keep the base mean and samples."""
    obs, class_id, road = _varied_road()
    torch.manual_seed(0)
    head = RoadHead(cfg)
    with torch.no_grad():
        head.out.weight.normal_(0, 0.3)
        head.out.bias.normal_(0, 0.3)
    rng = np.random.default_rng(3)
    base_mean = obs[:, -1:] + rng.normal(0, 1, (len(obs), 12, 2)).cumsum(1)  # (A, T, 2)
    base_samples = (base_mean[None] + rng.normal(0, 0.5, (20, len(obs), 12, 2))).astype(np.float32)  # (K, A, T, 2)
    samples = base_samples.copy()
    mean, mixture, prob = live_road_outputs(head, obs, class_id, road, base_mean, samples, prior=base_mean)
    ref = predict_modes(head, obs, class_id, road, compiled=False, prior=base_mean)
    on = road.path_count > 0
    assert on.any() and (~on).any() and ((road.path_count > 0) & (road.path_count < MAX_CONTINUATIONS)).any()
    np.testing.assert_allclose(prob, ref.prob, rtol=0, atol=1e-6)
    np.testing.assert_allclose(mean[on], ref.mean()[on], rtol=0, atol=1e-4)
    np.testing.assert_allclose(mixture[on], ref.mixture_mean()[on], rtol=0, atol=1e-4)
    assert np.isfinite(mixture).all() and np.array_equal(mean[~on], base_mean[~on]) and np.array_equal(mixture[~on], base_mean[~on])
    pick = mode_of_samples(ref.prob, 20)  # (K, A)
    moved = base_samples + (ref.paths[np.arange(len(obs))[None, :], pick] - base_mean[None]).astype(np.float32)
    np.testing.assert_allclose(samples[:, on], moved[:, on], rtol=0, atol=2e-4)
    assert np.array_equal(samples[:, ~on], base_samples[:, ~on])


def test_compiled_lane_following_cv_equals_the_numpy_reference():
    obs, _, road = _varied_road(300, seed=4)
    ref = lane_following_cv(obs, road, 12)
    np.testing.assert_allclose(lane_following_cv(obs, road, 12, compiled=True), ref, rtol=0, atol=1e-9)


def test_compiled_kinematic_prior_equals_the_torch_reference():
    obs, _, _ = _varied_road(300, seed=5)
    class_id = np.random.default_rng(5).integers(0, 6, len(obs))
    ref = kinematic_prior_path(obs, class_id, 12)
    np.testing.assert_allclose(kinematic_prior_path(obs, class_id, 12, compiled=True), ref, rtol=0, atol=1e-9)


def test_the_mixture_mean_leaves_out_absent_modes():
    paths = np.full((2, 3, 2, 2), np.nan)
    paths[0, 0], paths[0, 1] = 1.0, 3.0  # agent 0: two continuations, the third absent; agent 1: off the lanes
    m = RoadModes(paths=paths, prob=np.array([[0.25, 0.75, 0.0], [0.0, 0.0, 0.0]]), on_road=np.array([True, False]))
    np.testing.assert_allclose(m.mixture_mean()[0], 2.5)
    assert np.isnan(m.mixture_mean()[1]).all()


def test_an_untrained_head_is_lane_following_cv_on_the_straightest_continuation():
    obs, road = _road()
    modes = predict_modes(RoadHead(), obs, np.full(3, 2), road)
    np.testing.assert_allclose(modes.prob[:, :2], 0.5) and np.testing.assert_allclose(modes.prob[:, 2], 0.0)
    assert (modes.best == 0).all()
    np.testing.assert_allclose(modes.mean(), lane_following_cv(obs, road, 12), atol=1e-6)


def test_a_stay_mode_head_starts_as_lane_cv_and_its_stay_path_is_the_last_position():
    obs, road = _road()
    modes = predict_modes(RoadHead(RoadHeadConfig(stay_mode=True)), obs, np.full(3, 2), road)
    assert modes.paths.shape == (3, MAX_CONTINUATIONS + 1, 12, 2) and modes.prob.shape == (3, MAX_CONTINUATIONS + 1)
    np.testing.assert_allclose(modes.prob.sum(1), 1.0)
    assert (modes.prob[:, 2] == 0).all() and (modes.prob[:, 3] < 0.02).all()  # absent continuation; stay unlikely
    assert (modes.best == 0).all()
    np.testing.assert_allclose(modes.mean(), lane_following_cv(obs, road, 12), atol=1e-6)
    np.testing.assert_allclose(modes.paths[:, 3], np.broadcast_to(obs[:, -1:], (3, 12, 2)), atol=1e-5)


def test_a_prior_mode_head_starts_as_lane_cv_and_its_prior_path_is_the_one_given():
    obs, road = _road()
    head = RoadHead(RoadHeadConfig(stay_mode=True, prior_mode=True))
    prior = obs[:, -1:] + np.arange(1, 13)[None, :, None] * np.array([0.3, 0.1])  # (3, 12, 2)
    modes = predict_modes(head, obs, np.full(3, 2), road, prior=prior)
    assert modes.paths.shape == (3, MAX_CONTINUATIONS + 2, 12, 2) and (modes.prob[:, 3:] < 0.02).all()
    assert (modes.best == 0).all()
    np.testing.assert_allclose(modes.paths[:, 4], prior, atol=1e-5)
    np.testing.assert_allclose(modes.paths[:, 3], np.broadcast_to(obs[:, -1:], (3, 12, 2)), atol=1e-5)
    with pytest.raises(ValueError, match="prior mode"):
        predict_modes(head, obs, np.full(3, 2), road)


def test_prior_paths_are_the_checkpoints_mean():
    """train-road's prior paths (the base's learned prior, no graph) are what the live predictor
    reports as SFEM-GCN's mean (agents far apart, so no graph joins them either way)."""
    from sfem_sumo.checkpoint import load_checkpoint
    from sfem_sumo.predict import Predictor
    from sfem_sumo.train_road import prior_paths

    obs, _, _ = _varied_road(40)
    obs = obs + np.arange(40)[:, None, None] * np.array([5000.0, 0.0])
    class_id = np.arange(40) % 4
    live = Predictor.from_checkpoint("model/sfem_gcn_sumo.pt", samples=4).predict(obs, class_id)
    ours = prior_paths(load_checkpoint("model/sfem_gcn_sumo.pt").model, obs - obs[:, -1:], class_id) + obs[:, -1:]
    np.testing.assert_allclose(ours, live.mean, atol=1e-4)


def test_a_head_of_the_first_feature_set_reads_only_its_columns():
    """Checkpoints from before the stop columns keep working: the head reads the first columns."""
    obs, road = _road()
    old = RoadHead(RoadHeadConfig(features=FEATURES_V1))
    torch.nn.init.normal_(old.out.weight, std=0.1, generator=torch.Generator().manual_seed(0))
    road.stop_ahead_m[:] = 10.0
    a = predict_modes(old, obs, np.full(3, 2), road)
    road.stop_ahead_m[:] = np.nan
    b = predict_modes(old, obs, np.full(3, 2), road)
    np.testing.assert_array_equal(a.paths, b.paths)
    assert FEATURES == FEATURES_V1 + 2


def test_ablations_zero_their_inputs_and_a_one_path_head_has_one_continuation():
    from sfem_sumo.nets.road_head import ABLATIONS, FEATURE_LAYOUT, feature_columns

    obs, road = _road()
    assert sum(w for _, w in FEATURE_LAYOUT) == FEATURES
    cols = feature_columns(("leader",))
    assert cols == list(range(FEATURES - 6, FEATURES - 2))  # the four leader columns before the stop's two
    head = RoadHead(RoadHeadConfig(ablate=("leader",)))
    torch.nn.init.normal_(head.out.weight, std=0.1, generator=torch.Generator().manual_seed(0))
    torch.nn.init.normal_(head.body[0].weight, std=0.3, generator=torch.Generator().manual_seed(1))
    a = predict_modes(head, obs, np.full(3, 2), road)
    road.leader_gap[:], road.leader_speed[:] = 5.0, 1.0
    b = predict_modes(head, obs, np.full(3, 2), road)
    np.testing.assert_array_equal(a.paths, b.paths)  # the leader does not reach an ablated head
    one = predict_modes(RoadHead(RoadHeadConfig(continuations=1, stay_mode=True)), obs, np.full(3, 2), road)
    assert (one.prob[:, 1:MAX_CONTINUATIONS] == 0).all() and (one.prob[:, 0] > 0.9).all()
    with pytest.raises(ValueError):
        RoadHeadConfig(ablate=("route",))
    assert set(ABLATIONS) == {"signals", "blinkers", "leader", "stop"}


def test_mode_paths_follow_a_bend():
    obs, road = _road(1)
    obs = np.stack([np.arange(-7, 1) * 2.5, np.zeros(8)], -1)[None]  # 2.5 m per tick = 6.25 m/s
    dv = torch.zeros(1, MAX_CONTINUATIONS, 12, dtype=torch.float64)
    pts = mode_paths(torch.from_numpy(obs), torch.from_numpy(np.nan_to_num(road.paths.astype(np.float64))),
                     torch.zeros(1, MAX_CONTINUATIONS, dtype=torch.float64), dv, dv.clone())
    np.testing.assert_allclose(pts[0, 1, 11].numpy(), [20.0, 10.0], atol=1e-6)  # 30 m along the bend
    np.testing.assert_allclose(pts[0, 0, 11].numpy(), [30.0, 0.0], atol=1e-6)


def test_samples_take_modes_in_proportion_to_their_probabilities():
    prob = np.array([[0.7, 0.3, 0.0], [0.0, 0.0, 1.0], [1 / 3, 1 / 3, 1 / 3]])
    pick = mode_of_samples(prob, 20)
    assert pick.shape == (20, 3)
    assert (pick[:, 0] == 0).sum() == 14 and (pick[:, 0] == 1).sum() == 6
    assert (pick[:, 1] == 2).all()
    assert sorted(np.bincount(pick[:, 2], minlength=3).tolist()) == [6, 7, 7]


def test_road_modes_mean_and_mixture():
    paths = np.zeros((1, 3, 2, 2))
    paths[0, 0, :, 0], paths[0, 1, :, 0] = 1.0, 3.0
    m = RoadModes(paths=paths, prob=np.array([[0.25, 0.75, 0.0]]), on_road=np.array([True]))
    np.testing.assert_allclose(m.mean()[0, :, 0], 3.0)
    np.testing.assert_allclose(m.mixture_mean()[0, :, 0], 2.5)


@pytest.mark.train
def test_fitting_reduces_the_error_on_a_learnable_case():
    """Agents that always take the left bend while blinking left: the head learns it."""
    from sfem_sumo.train_road import RoadSet, RoadTrainConfig, evaluate, fit

    obs, road = _road(200, seed=1)
    left = road.blinkers.copy()
    left[:] = 0
    left[::2] = 2
    road = RoadContext(**{**road.__dict__, "blinkers": left.astype(np.int16)})
    truth_modes = predict_modes(RoadHead(), obs, np.full(200, 2), road).paths  # lane CV along each path
    truth = np.where((left == 2)[:, None, None], truth_modes[:, 1], truth_modes[:, 0])
    feats, valid, lateral = road_features(obs, np.full(200, 2), road)
    s = RoadSet(torch.from_numpy(feats), torch.from_numpy(valid), torch.from_numpy(lateral.astype(np.float32)),
                torch.from_numpy(obs.astype(np.float32)),
                torch.from_numpy(np.where(valid[..., None, None], road.paths, 0.0).astype(np.float32)),
                torch.from_numpy(truth.astype(np.float32)), torch.full((200,), 2))
    before = evaluate(RoadHead(), s)
    head, record = fit(s, s, RoadTrainConfig(epochs=10, batch=50, lr=3e-3, head=RoadHeadConfig(hidden=64)), say=lambda _: None)
    after = evaluate(head, s)
    assert after["ADE"] < 0.5 * before["ADE"], (before, after)
    assert record["epoch"] >= 1 and record["init_val"]["ADE"] == pytest.approx(before["ADE"])


@pytest.mark.train
def test_fitting_learns_when_to_stay():
    """Agents at a red signal stay where they are, at a green one they drive on: with a stay mode
    the most likely mode of the red ones becomes staying and their error falls far below the lane CV."""
    from sfem_sumo.train_road import RoadSet, RoadTrainConfig, evaluate, fit

    n = 200
    obs, road = _road(n, seed=2)
    red = np.arange(n) % 2 == 0
    road.signal_state[:, 0] = np.where(red, 0, 4)
    lane_cv = predict_modes(RoadHead(), obs, np.full(n, 2), road).paths[:, 0]
    truth = np.where(red[:, None, None], obs[:, -1:], lane_cv)
    feats, valid, lateral = road_features(obs, np.full(n, 2), road)
    s = RoadSet(torch.from_numpy(feats), torch.from_numpy(valid), torch.from_numpy(lateral.astype(np.float32)),
                torch.from_numpy(obs.astype(np.float32)),
                torch.from_numpy(np.where(valid[..., None, None], road.paths, 0.0).astype(np.float32)),
                torch.from_numpy(truth.astype(np.float32)), torch.full((n,), 2))
    head, _ = fit(s, s, RoadTrainConfig(epochs=15, batch=50, lr=3e-3, head=RoadHeadConfig(hidden=64, stay_mode=True)), say=lambda _: None)
    modes = predict_modes(head, obs, np.full(n, 2), road)
    assert (modes.best[red] == MAX_CONTINUATIONS).mean() > 0.9
    assert (modes.best[~red] == 0).mean() > 0.9
    assert evaluate(head, s)["ADE"] < 0.2 * evaluate(RoadHead(), s)["ADE"]


@pytest.mark.train
def test_fitting_learns_when_to_take_the_prior():
    """Agents blinking right leave the lane along a path the prior gives (here a drift to the
    right), the others follow the lane: the prior mode becomes the blinkers' most likely mode."""
    from sfem_sumo.train_road import RoadSet, RoadTrainConfig, evaluate, fit

    n = 200
    obs, road = _road(n, seed=3)
    right = np.arange(n) % 2 == 0
    road.blinkers[:] = np.where(right, 1, 0)
    lane_cv = predict_modes(RoadHead(), obs, np.full(n, 2), road).paths[:, 0]
    prior = lane_cv + np.arange(1, 13)[None, :, None] * np.array([0.0, -0.4])  # (n, 12, 2) drifting right
    truth = np.where(right[:, None, None], prior, lane_cv)
    feats, valid, lateral = road_features(obs, np.full(n, 2), road)
    s = RoadSet(torch.from_numpy(feats), torch.from_numpy(valid), torch.from_numpy(lateral.astype(np.float32)),
                torch.from_numpy(obs.astype(np.float32)),
                torch.from_numpy(np.where(valid[..., None, None], road.paths, 0.0).astype(np.float32)),
                torch.from_numpy(truth.astype(np.float32)), torch.full((n,), 2), torch.from_numpy(prior.astype(np.float32)))
    head, _ = fit(s, s, RoadTrainConfig(epochs=15, batch=50, lr=3e-3, head=RoadHeadConfig(hidden=64, prior_mode=True)),
                  say=lambda _: None)
    modes = predict_modes(head, obs, np.full(n, 2), road, prior=prior)
    assert (modes.best[right] == MAX_CONTINUATIONS).mean() > 0.9
    assert (modes.best[~right] == 0).mean() > 0.9
    assert evaluate(head, s)["ADE"] < 0.2 * evaluate(RoadHead(), s)["ADE"]


@pytest.mark.parametrize("stay_mode,prior_mode", [(False, False), (True, False), (False, True)])
def test_checkpoint_round_trip_and_predictor_uses_the_head(tmp_path, stay_mode, prior_mode):
    from sfem_sumo.checkpoint import load_checkpoint, with_road_head
    from sfem_sumo.predict import Predictor

    head = RoadHead(RoadHeadConfig(hidden=16, layers=1, stay_mode=stay_mode, prior_mode=prior_mode))
    torch.nn.init.normal_(head.out.weight, std=0.05, generator=torch.Generator().manual_seed(0))
    out = tmp_path / "with_road.pt"
    with_road_head("model/sfem_gcn_sumo.pt", out, head, {"note": "test"})
    ckpt = load_checkpoint(out)
    assert ckpt.road_head is not None and ckpt.info["road_head"] == {"note": "test"}
    for a, b in zip(head.state_dict().values(), ckpt.road_head.state_dict().values()):
        assert torch.equal(a, b)
    p = Predictor.from_checkpoint(out, samples=10)
    obs, road = _road(3)
    hist = np.concatenate([obs[:, :1]] * 4 + [obs], axis=1)[:, -p.history_ticks:]
    plain = Predictor.from_checkpoint(out, samples=10).predict(hist, np.full(3, 2))  # the same draws, no road
    with_road = p.predict(hist, np.full(3, 2), road=road)
    modes = predict_modes(ckpt.road_head, hist[:, -8:], np.full(3, 2), road, prior=plain.mean)
    np.testing.assert_allclose(with_road.mean, modes.mean(), atol=1e-9)
    np.testing.assert_allclose(with_road.mixture_mean, modes.mixture_mean(), atol=1e-9)
    assert plain.mixture_mean is None and with_road.samples.shape == plain.samples.shape
    # each sample sits on its mode with the graph network's spread around it
    pick = mode_of_samples(modes.prob, 10)
    shift = modes.paths[np.arange(3)[None, :], pick] - plain.mean[None]
    np.testing.assert_allclose(with_road.samples, plain.samples + shift.astype(np.float32), atol=1e-4)


def test_energy_score_of_stratified_samples_is_biased_and_independent_draws_fix_it():
    """Issue 29, item 7: for a 2-D standard normal truth distribution and K = 20, the energy score of
    Sobol-stratified samples comes out lower than its true expectation; independent draws of the
    same distribution are unbiased (checked by averaging over many agents)."""
    from sfem_sumo.metrics import energy_scores
    from sfem_sumo.nets.gaussian import sample_displacements

    A, K = 4000, 20
    raw = torch.zeros((1, 1, A, 5))  # mu 0, log sigma 0 -> sigma 1, rho 0 (as split_params reads them)
    g = torch.Generator().manual_seed(0)
    truth = torch.randn((A, 1, 2), generator=g).numpy().astype(np.float64)
    strat = sample_displacements(raw, K, g, "sobol")[:, 0].permute(0, 2, 1, 3).numpy()  # (K, A, 1, 2)
    indep = sample_displacements(raw, K, g, "sobol", independent_draws=True)[:, 0].permute(0, 2, 1, 3).numpy()
    exact = energy_scores(torch.randn((2000, A, 1, 2), generator=g).numpy()[:200], truth).mean()  # many samples
    es_strat, es_indep = energy_scores(strat, truth).mean(), energy_scores(indep, truth).mean()
    assert es_strat < exact - 0.02  # about 4 % low
    assert abs(es_indep - exact) < 0.015


@pytest.mark.sumo
@pytest.mark.train
def test_road_data_and_train_road_commands_end_to_end(tmp_path, capsys):
    """sfem-sumo road-data on the bundled crossroads, then train-road: a checkpoint with a road head
    whose record says how it did on val; bad inputs end in one line (exit 2)."""
    from sfem_sumo.checkpoint import load_checkpoint
    from sfem_sumo.cli import main

    data = tmp_path / "w.npz"
    assert main(["road-data", "sumo_scenarios/crossroads/crossroads.sumocfg", "--duration", "40", "--stride", "5",
                 "--out", str(data), "--no-progress"]) == 0
    from sfem_sumo.road_data import load_windows

    w = load_windows(data)
    assert len(w["obs"]) > 50 and (w["road_path_count"] > 0).all()
    np.testing.assert_array_equal(w["obs"][:, -1], 0.0)  # relative to the position at t0
    out = tmp_path / "road.pt"
    assert main(["train-road", "--train", str(data), "--val", str(data), "--checkpoint", "model/sfem_gcn_sumo.pt",
                 "--out", str(out), "--epochs", "1"]) == 0
    ckpt = load_checkpoint(out)
    assert ckpt.road_head is not None and ckpt.info["road_head"]["epoch"] == 1
    assert (tmp_path / "road.road.log.csv").is_file()
    (tmp_path / "bad.npz").write_text("not a zip")
    assert main(["train-road", "--train", str(tmp_path / "bad.npz"), "--val", str(data), "--checkpoint",
                 "model/sfem_gcn_sumo.pt", "--out", str(out)]) == 2
    assert "not a readable window file" in capsys.readouterr().err
