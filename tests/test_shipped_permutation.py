"""The shipped checkpoints do not depend on the order in which agents are listed, through each
of the three forward paths: the packed pass (training and evaluation, ``SFEMGCN.forward``), the
edge-list pass (``nets.flat``) and the live ``Predictor`` (partition, resampling, edge list).
Permuting the agents permutes the outputs, to float32 rounding."""

from __future__ import annotations

import numpy as np
import pytest
import torch
from conftest import REPO

from sfem_sumo.checkpoint import load_checkpoint
from sfem_sumo.nets.flat import flat_forward, radius_edges, scene_edges
from sfem_sumo.predict import Predictor

SHIPPED = ["sfem_gcn_sdd.pt", "sfem_gcn_sumo.pt"]  # the product checkpoints (1-wide TXP-CNN agent kernel)
N_AGENTS = 24


@pytest.fixture(scope="module", params=SHIPPED)
def shipped(request):
    path = REPO / "model" / request.param
    if not path.is_file():
        pytest.skip(f"{path} is absent")
    ck = load_checkpoint(path)
    assert ck.model.cfg.txp_agent_kernel == 1
    return ck


def _walks(n: int, step: float, spread: float, seed: int = 3) -> np.ndarray:
    """(n, 8, 2) float32 random walks: starts within ``spread``, steps of about ``step``."""
    rng = np.random.default_rng(seed)
    start = rng.uniform(0, spread, (n, 1, 2))
    heading = rng.normal(step, step / 3, (n, 1, 2))
    return (start + np.cumsum(heading + rng.normal(0, step / 4, (n, 8, 2)), 1)).astype(np.float32)


def _units(ck) -> tuple[float, float]:
    """(step, spread) of plausible walks in the checkpoint's units: a few px or about 1 m per step."""
    return (4.0, 400.0) if ck.data.units == "px" else (1.0, 60.0)


PERM = np.random.default_rng(11).permutation(N_AGENTS)


def test_packed_pass_is_agent_order_independent(shipped):
    step, spread = _units(shipped)
    obs = torch.from_numpy(_walks(N_AGENTS, step, spread)).permute(1, 0, 2)[None]  # (1, 8, N, 2)
    cls = torch.from_numpy(np.arange(N_AGENTS) % 6)[None]  # (1, N)
    mask = torch.ones(1, N_AGENTS, dtype=torch.bool)
    perm = torch.from_numpy(PERM)
    with torch.no_grad():
        a = shipped.model(obs, cls, mask)[:, :, perm]  # (1, 12, N, 5)
        b = shipped.model(obs[:, :, perm], cls[:, perm], mask)
    assert torch.isfinite(a).all()
    assert torch.allclose(a, b, atol=1e-4, rtol=1e-4), (a - b).abs().max()


def _edges(model, obs: np.ndarray):
    radius = model.cfg.interaction_radius
    return radius_edges(obs[:, -1], radius) if radius else scene_edges(np.zeros(len(obs), np.int64))


def test_edge_list_pass_is_agent_order_independent(shipped):
    step, spread = _units(shipped)
    obs = _walks(N_AGENTS, step, spread)  # (A, 8, 2)
    cls = np.arange(N_AGENTS) % 6
    with torch.no_grad():
        a = flat_forward(shipped.model, torch.from_numpy(obs), torch.from_numpy(cls), *_edges(shipped.model, obs))
        p_obs, p_cls = obs[PERM], cls[PERM]
        b = flat_forward(shipped.model, torch.from_numpy(p_obs), torch.from_numpy(p_cls), *_edges(shipped.model, p_obs))
    assert a.shape == (N_AGENTS, shipped.model.cfg.pred_len, 5)
    assert torch.allclose(a[torch.from_numpy(PERM)], b, atol=1e-4, rtol=1e-4), (a[torch.from_numpy(PERM)] - b).abs().max()


def test_live_predictor_is_agent_order_independent(shipped):
    hist = _walks(N_AGENTS, 1.0, 60.0).astype(np.float64)  # (A, 8, 2) metres at 0.4 s ticks
    cls = np.arange(N_AGENTS) % 6
    predictor = Predictor(shipped.model, shipped.data, samples=0, radius=20.0, max_scene=64,
                          calibration=shipped.calibration, prefetch_normals=False)
    a = predictor.predict(hist, cls)
    b = predictor.predict(hist[PERM], cls[PERM])
    assert np.isfinite(a.mean).any()
    assert np.allclose(a.mean[PERM], b.mean, atol=1e-4, rtol=1e-4, equal_nan=True), np.nanmax(np.abs(a.mean[PERM] - b.mean))
