"""Sampling schemes: per-step marginals kept, time correlation as named, the evaluation path
integrates displacements (a dropped cumulative sum fails here), quasi-random coverage."""

from __future__ import annotations

import math

import pytest
import torch
from torch import nn

from sfem_sumo.data.batching import Batch
from sfem_sumo.errors import UserError
from sfem_sumo.nets.calibration import RadialCalibration
from sfem_sumo.nets.gaussian import (
    SAMPLING_SCHEMES,
    check_sampling,
    sample_displacements,
    sample_paths,
    standard_normals,
)
from sfem_sumo.nets.sfem_gcn import SFEMGCNConfig
from sfem_sumo.predict import predict_batch

LOG_SIGMA = (math.log(0.3), math.log(0.2))


def calibration_for(scheme: str, n_steps: int = 12) -> RadialCalibration | None:
    """The calibration a scheme needs: the Gaussian's own radius law for ``calibrated``."""
    return RadialCalibration.identity(n_steps) if scheme == "calibrated" else None


def constant_raw(shape: tuple[int, ...], mu=(1.0, -0.5), log_sigma=LOG_SIGMA, r=0.4) -> torch.Tensor:
    """Raw Gaussian parameters, the same at every position: (..., 5)."""
    row = torch.tensor([*mu, *log_sigma, r])
    return row.expand(*shape, 5).clone()


class FixedHead(nn.Module):
    """A 'model' whose output is a fixed raw tensor: isolates predict_batch's integration."""

    def __init__(self, raw: torch.Tensor, coord_scale: float) -> None:
        super().__init__()
        self.raw = raw
        self.cfg = SFEMGCNConfig(coord_scale=coord_scale)

    def forward(self, obs, class_id, mask):
        return self.raw


def test_unknown_scheme_is_refused():
    with pytest.raises(ValueError, match="independent, shared, correlated, sobol, calibrated"):
        check_sampling("antithetic")


@pytest.mark.parametrize("scheme", SAMPLING_SCHEMES)
def test_evaluation_path_integrates_steps_from_the_last_observation(scheme: str):
    """With (almost) no spread every sample is last + scale * cumsum(mu): fails if the cumulative
    sum over steps is dropped or the scale / start is wrong."""
    B, T, N = 2, 12, 3
    raw = constant_raw((B, T, N), log_sigma=(-10.0, -10.0))
    obs = torch.zeros((B, 8, N, 2))
    obs[:, -1] = torch.tensor([5.0, 7.0])
    batch = Batch(obs, torch.zeros((B, T, N, 2)), torch.zeros((B, N), dtype=torch.long),
                  torch.ones((B, N), dtype=torch.bool), torch.zeros((B, N), dtype=torch.long))
    pred = predict_batch(FixedHead(raw, coord_scale=10.0), batch, 4, torch.Generator().manual_seed(0), scheme,
                         calibration_for(scheme))
    steps = torch.arange(1, T + 1, dtype=torch.float32)[:, None]  # (T, 1)
    expected = torch.tensor([5.0, 7.0]) + 10.0 * steps * torch.tensor([1.0, -0.5])  # (T, 2)
    assert torch.allclose(pred.mean[0, :, 0], expected, atol=1e-4)
    assert torch.allclose(pred.samples[:, 0, :, 0], expected.expand(4, T, 2), atol=1e-2)


@pytest.mark.parametrize("scheme", ["independent", "shared"])
def test_each_step_keeps_its_gaussian(scheme: str):
    """Step t's displacement is N(mu_t, Sigma_t) when the steps are drawn from their Gaussians
    (the correlated schemes keep the positions' distributions instead: tested below)."""
    raw = constant_raw((1, 4, 50))
    d = sample_displacements(raw, 4000, torch.Generator().manual_seed(2), scheme)  # (K, 1, T, N, 2)
    flat = d.permute(2, 0, 1, 3, 4).reshape(4, -1, 2)  # (T, K·N, 2)
    sx, sy, rho = 0.3, 0.2, math.tanh(0.4) * 0.999
    for t in range(4):
        x = flat[t]
        assert torch.allclose(x.mean(0), torch.tensor([1.0, -0.5]), atol=0.01)
        cov = torch.cov(x.T)
        expected = torch.tensor([[sx * sx, rho * sx * sy], [rho * sx * sy, sy * sy]])
        assert torch.allclose(cov, expected, atol=0.004, rtol=0.05)


@pytest.mark.parametrize("scheme, power", [("independent", 1.0), ("shared", 2.0), ("correlated", 1.0), ("sobol", 1.0)])
def test_spread_of_the_final_position_grows_as_named(scheme: str, power: float):
    """Var of the position after T unit steps: T for a random walk and for the schemes that keep
    its marginals (correlated, sobol), T² when one draw scales every step (shared)."""
    T = 12
    raw = constant_raw((200, T), mu=(0.0, 0.0), log_sigma=(0.0, 0.0), r=0.0)
    paths = sample_paths(raw, 2000, torch.Generator().manual_seed(3), scheme=scheme)  # (K, A, T, 2)
    var = paths[:, :, -1].reshape(-1, 2).var(0)
    assert torch.allclose(var, torch.full((2,), T**power), rtol=0.08)


def test_correlated_positions_have_the_random_walk_covariance_at_every_step():
    """Correlated sampling keeps each position's full 2x2 covariance (with rho and varying sigma)."""
    T = 6
    g = torch.Generator().manual_seed(7)
    raw = torch.cat([torch.zeros(1, T, 2), torch.randn((1, T, 2), generator=g) * 0.5, torch.randn((1, T, 1), generator=g)], -1)
    ind = sample_paths(raw, 200_000, torch.Generator().manual_seed(1), scheme="independent")[:, 0]  # (K, T, 2)
    cor = sample_paths(raw, 200_000, torch.Generator().manual_seed(2), scheme="correlated")[:, 0]
    for t in range(T):
        assert torch.allclose(torch.cov(cor[:, t].T), torch.cov(ind[:, t].T), rtol=0.03, atol=1e-3)


@pytest.mark.parametrize("scheme", ["shared", "correlated", "sobol"])
def test_a_path_is_one_draw_scaled_over_time(scheme: str):
    """Offsets from the mean path are the same normal pair at every step, scaled per step: the
    ratio of offsets at two steps is the same for every sample (never a fresh draw per step)."""
    raw = constant_raw((5, 12), r=0.0)
    paths = sample_paths(raw, 50, torch.Generator().manual_seed(4), scheme=scheme)  # (K, A, T, 2)
    mean = torch.cumsum(raw[..., :2], dim=1)
    off = paths - mean[None]
    ratio = off[:, :, 7, 0] / off[:, :, 0, 0]  # (K, A)
    assert torch.allclose(ratio, ratio[:1].expand_as(ratio), rtol=1e-3)
    independent = sample_paths(raw, 50, torch.Generator().manual_seed(4), scheme="independent") - mean[None]
    r_ind = independent[:, :, 7, 0] / independent[:, :, 0, 0]
    assert not torch.allclose(r_ind, r_ind[:1].expand_as(r_ind), rtol=1e-3)


def test_displacements_and_paths_agree_in_distribution():
    """The batch path (displacements, summed by predict_batch) and the live path give the same
    position marginals for the correlated scheme."""
    raw = constant_raw((1, 12, 300))  # (B, T, N, 5)
    d = sample_displacements(raw, 400, torch.Generator().manual_seed(5), "correlated").cumsum(2)  # (K, 1, T, N, 2)
    p = sample_paths(raw[0].transpose(0, 1), 400, torch.Generator().manual_seed(6), scheme="correlated")  # (K, N, T, 2)
    a = d[:, 0, -1].reshape(-1, 2)
    b = p[:, :, -1].reshape(-1, 2)
    assert torch.allclose(a.mean(0), b.mean(0), atol=0.02)
    assert torch.allclose(torch.cov(a.T), torch.cov(b.T), rtol=0.05, atol=1e-3)


def test_sobol_samples_cover_the_distribution_evenly():
    """Per agent the K quasi-random normals have a sample mean far closer to 0 than iid draws
    (error ~1/K instead of ~1/sqrt(K)), and agents get different points."""
    K, A = 64, 400
    sob = standard_normals("sobol", K, A, 1, torch.Generator().manual_seed(5))[..., 0]  # (2, K, A)
    iid = standard_normals("correlated", K, A, 1, torch.Generator().manual_seed(5))[..., 0]  # (2, K, A)
    assert sob.mean(1).abs().mean() < 0.4 * iid.mean(1).abs().mean()
    assert not torch.allclose(sob[:, :, 0], sob[:, :, 1])
    assert torch.isfinite(sob).all()


def test_same_seed_same_samples():
    raw = constant_raw((3, 12))
    cls = torch.zeros(3, dtype=torch.long)
    for scheme in SAMPLING_SCHEMES:
        a = sample_paths(raw, 5, torch.Generator().manual_seed(9), scheme=scheme, calibration=calibration_for(scheme), class_id=cls)
        b = sample_paths(raw, 5, torch.Generator().manual_seed(9), scheme=scheme, calibration=calibration_for(scheme), class_id=cls)
        assert torch.equal(a, b)


def test_predictor_refuses_an_unknown_scheme_with_a_user_error():
    from sfem_sumo.checkpoint import DataSpec
    from sfem_sumo.nets.sfem_gcn import SFEMGCN
    from sfem_sumo.predict import Predictor

    data = DataSpec(units="m", time_step=0.4, meters_per_unit=1.0)
    with pytest.raises(UserError, match="sampling scheme"):
        Predictor(SFEMGCN(SFEMGCNConfig(coord_scale=1.0)), data, sampling="nope")


@pytest.mark.parametrize("scheme", SAMPLING_SCHEMES)
def test_live_predictor_is_reproducible_for_every_scheme(scheme: str):
    """Same seed, same samples, with the prefetching helper thread on (sobol draws on the calling
    thread only, so nothing races for the generator)."""
    import numpy as np

    from sfem_sumo.checkpoint import DataSpec
    from sfem_sumo.nets.sfem_gcn import SFEMGCN
    from sfem_sumo.predict import Predictor

    torch.manual_seed(0)
    model = SFEMGCN(SFEMGCNConfig(coord_scale=1.0, txp_agent_kernel=1, interaction_radius=20.0))
    data = DataSpec(units="m", time_step=0.4, meters_per_unit=1.0)
    rng = np.random.default_rng(0)
    hist = np.cumsum(rng.normal(size=(30, 8, 2)), axis=1) + rng.uniform(0, 60, size=(30, 1, 2))
    cls = rng.integers(0, 4, 30)
    runs = []
    for _ in range(2):
        p = Predictor(model, data, samples=6, seed=3, sampling=scheme, calibration=calibration_for(scheme))
        runs.append([p.predict(hist, cls).samples for _ in range(3)])
    for a, b in zip(*runs):
        assert np.array_equal(a, b)
