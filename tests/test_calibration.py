"""The ``calibrated`` sampling scheme: the radial quantile map, fitting, checkpoints, the CLI, and
the energy score that chose it."""

from __future__ import annotations

import json
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import torch

from sfem_sumo.checkpoint import DataSpec, load_checkpoint, save_checkpoint
from sfem_sumo.classes import CLASS_NAMES
from sfem_sumo.errors import UserError
from sfem_sumo.metrics import energy_scores
from sfem_sumo.nets.calibration import (
    RadialCalibration,
    normalised_radii,
    quantile_levels,
    rayleigh_quantiles,
)
from sfem_sumo.nets.gaussian import (
    default_sampling,
    path_factors,
    sample_displacements,
    sample_paths,
    split_params,
)
from sfem_sumo.nets.sfem_gcn import SFEMGCN, SFEMGCNConfig

REPO = Path(__file__).resolve().parents[1]
T = 12


def random_raw(A: int, seed: int = 0) -> torch.Tensor:
    """(A, T, 5) raw Gaussian parameters with varying spread and correlation."""
    g = torch.Generator().manual_seed(seed)
    mu = torch.randn((A, T, 2), generator=g) * 0.5
    log_sigma = torch.randn((A, T, 2), generator=g) * 0.3 - 1.0
    r = torch.randn((A, T, 1), generator=g)
    return torch.cat([mu, log_sigma, r], -1)


def scaled_rayleigh(factor_per_class: dict[int, float]) -> RadialCalibration:
    """A table whose class ``c`` radii are ``factor_per_class[c]`` times the Gaussian's (default 1)."""
    q = torch.tensor(rayleigh_quantiles(quantile_levels()), dtype=torch.float32)
    rows = [q.expand(T, -1) * factor_per_class.get(c, 1.0) for c in range(len(CLASS_NAMES))]
    return RadialCalibration(torch.stack(rows), torch.ones(len(CLASS_NAMES), dtype=torch.bool), 1)


def sample_radii(raw: torch.Tensor, paths: torch.Tensor) -> torch.Tensor:
    """(K, A, T) normalised radii of sampled paths (K, A, T, 2) around raw's mean path."""
    mu, sigma, rho = split_params(raw)
    f11, f21, f22 = path_factors(sigma, rho, "correlated")  # (A, T)
    return normalised_radii(paths - mu.cumsum(1)[None], f11, f21, f22)


def test_normalised_radius_inverts_the_path_factors():
    """Offsets built as C_t ε give back |ε| exactly, and a hand case: C = [[2, 0], [0, 1]],
    offset (2, 1) -> ε = (1, 1), radius √2."""
    raw = random_raw(40)
    mu, sigma, rho = split_params(raw)
    f11, f21, f22 = path_factors(sigma, rho, "correlated")
    eps = torch.randn((2, 40, 1), generator=torch.Generator().manual_seed(1), dtype=torch.float64)
    offset = torch.stack([f11 * eps[0], f21 * eps[0] + f22 * eps[1]], -1).double()  # (A, T, 2)
    r = normalised_radii(offset, f11.double(), f21.double(), f22.double())
    assert torch.allclose(r, eps.norm(dim=0).expand(40, T), atol=1e-6)
    one = torch.ones(1)
    assert math.isclose(float(normalised_radii(torch.tensor([[2.0, 1.0]]), 2 * one, 0 * one, one)), math.sqrt(2), rel_tol=1e-6)


def test_the_gaussians_own_table_leaves_every_radius_as_it_is():
    """With the Rayleigh quantiles as the table the factor is 1 (between the outer levels)."""
    eps = torch.randn((2, 50, 300), generator=torch.Generator().manual_seed(2))
    f = RadialCalibration.identity(T).radius_factors(eps, torch.zeros(300, dtype=torch.long), T)  # (K, A, T)
    u = 1 - torch.exp(-0.5 * (eps**2).sum(0))
    inside = (u > 0.01) & (u < 0.99)
    assert f.shape == (50, 300, T)
    assert torch.allclose(f[inside], torch.ones(()), atol=5e-3)  # interpolation between 200 levels


def test_identity_calibration_samples_equal_sobol():
    """Same generator, same Sobol points: ``calibrated`` with the Gaussian's table is ``sobol``
    for every path whose radius lies between the outer quantile levels."""
    raw, A, K = random_raw(30), 30, 20
    cls = torch.zeros(A, dtype=torch.long)
    sob = sample_paths(raw, K, torch.Generator().manual_seed(4), scheme="sobol")
    cal = sample_paths(raw, K, torch.Generator().manual_seed(4), scheme="calibrated",
                       calibration=RadialCalibration.identity(T), class_id=cls)
    r = sample_radii(raw, sob)[..., 0]  # (K, A): one radius per path
    inside = (r > 0.2) & (r < 3.0)
    assert inside.float().mean() > 0.9
    mean = split_params(raw)[0].cumsum(1)[None]  # (1, A, T, 2)
    assert torch.allclose((cal - mean)[inside], (sob - mean)[inside], rtol=5e-3, atol=1e-4)


def test_calibrated_samples_follow_the_table_per_class_and_step():
    """Class 1's table is three times the Gaussian's radii, class 0's the Gaussian's: the sampled
    paths' radii have those quantiles at every step, and keep the Sobol directions."""
    A, K = 200, 400
    raw = random_raw(A, seed=5)
    cls = torch.tensor([0, 1] * (A // 2))
    paths = sample_paths(raw, K, torch.Generator().manual_seed(6), scheme="calibrated",
                         calibration=scaled_rayleigh({1: 3.0}), class_id=cls)
    r = sample_radii(raw, paths)  # (K, A, T)
    levels = torch.tensor([0.1, 0.5, 0.9])
    gauss = torch.tensor(rayleigh_quantiles(levels.numpy()), dtype=torch.float32)
    for c, factor in ((0, 1.0), (1, 3.0)):
        for t in (0, 5, T - 1):
            got = torch.quantile(r[:, cls == c, t].reshape(-1), levels)
            assert torch.allclose(got, factor * gauss, rtol=0.04), (c, t, got)
    sob = sample_paths(raw, K, torch.Generator().manual_seed(6), scheme="sobol")
    off_c, off_s = paths - paths.mean(0), sob - sob.mean(0)  # directions: offsets are parallel
    cos = (off_c * off_s).sum(-1) / (off_c.norm(dim=-1) * off_s.norm(dim=-1) + 1e-12)
    assert (cos[..., 0] > 0.99).float().mean() > 0.95


def test_batch_and_live_sampling_agree_for_the_calibrated_scheme():
    """``sample_displacements`` summed over steps (evaluate) equals ``sample_paths`` (the live
    loop) for the same draws: same agents in the same order, same class rows."""
    A, K = 25, 8
    raw = random_raw(A, seed=7)
    cls = torch.arange(A) % len(CLASS_NAMES)
    cal = scaled_rayleigh({c: 1.0 + 0.3 * c for c in range(len(CLASS_NAMES))})
    live = sample_paths(raw, K, torch.Generator().manual_seed(8), scheme="calibrated", calibration=cal, class_id=cls)
    batch = sample_displacements(raw.transpose(0, 1)[None], K, torch.Generator().manual_seed(8), "calibrated",
                                 cal, cls[None]).cumsum(2)  # (K, 1, T, A, 2)
    assert torch.allclose(batch[:, 0].transpose(1, 2), live, atol=1e-5)


def test_calibrated_needs_a_calibration():
    with pytest.raises(ValueError, match="calibration"):
        sample_paths(random_raw(3), 4, torch.Generator().manual_seed(0), scheme="calibrated")
    assert default_sampling(None) == "sobol"
    assert default_sampling(RadialCalibration.identity(T)) == "calibrated"


def test_fit_takes_quantiles_per_class_and_pools_small_classes():
    rng = np.random.default_rng(0)
    A = 6000
    cls = np.where(np.arange(A) < 5000, 0, 1)  # class 0: 5,000 agents (own table); class 1: 1,000 (pooled)
    radii = rng.exponential(1.0, size=(A, T)) * np.where(cls == 0, 1.0, 4.0)[:, None] * np.arange(1, T + 1)
    cal = RadialCalibration.fit(radii, cls)
    levels = quantile_levels()
    assert bool(cal.per_class[0]) and not bool(cal.per_class[1])
    np.testing.assert_allclose(cal.radii[0, 3].numpy(), np.quantile(radii[cls == 0, 3], levels), rtol=1e-5)
    np.testing.assert_allclose(cal.radii[1, 3].numpy(), np.quantile(radii[:, 3], levels), rtol=1e-5)
    np.testing.assert_allclose(cal.radii[4, 3].numpy(), cal.radii[1, 3].numpy())  # no agents: pooled


def test_malformed_tables_are_refused():
    good = RadialCalibration.identity(T)
    with pytest.raises(ValueError, match="non-decreasing"):
        RadialCalibration(good.radii.flip(-1).contiguous(), good.per_class, 1)
    with pytest.raises(ValueError, match="classes"):
        RadialCalibration(good.radii[:2], good.per_class, 1)


def test_checkpoint_keeps_the_calibration(tmp_path: Path):
    model = SFEMGCN(SFEMGCNConfig(coord_scale=1.0))
    data = DataSpec(units="m", time_step=0.4)
    cal = scaled_rayleigh({2: 1.5})
    save_checkpoint(tmp_path / "c.pt", model, data, calibration=cal)
    got = load_checkpoint(tmp_path / "c.pt").calibration
    assert torch.equal(got.radii, cal.radii) and torch.equal(got.per_class, cal.per_class)
    save_checkpoint(tmp_path / "plain.pt", model, data)
    assert load_checkpoint(tmp_path / "plain.pt").calibration is None
    payload = torch.load(tmp_path / "c.pt", weights_only=True)
    payload["sampling_calibration"]["radii"] = cal.radii[:, :5].contiguous()  # 5 steps, the model predicts 12
    torch.save(payload, tmp_path / "bad.pt")
    with pytest.raises(UserError, match="covers 5 steps"):
        load_checkpoint(tmp_path / "bad.pt")


def test_predictor_defaults_to_the_checkpoints_scheme():
    from sfem_sumo.predict import Predictor

    model = SFEMGCN(SFEMGCNConfig(coord_scale=1.0, txp_agent_kernel=1))
    data = DataSpec(units="m", time_step=0.4, meters_per_unit=1.0)
    assert Predictor(model, data).sampling == "sobol"
    assert Predictor(model, data, calibration=RadialCalibration.identity(T)).sampling == "calibrated"
    with pytest.raises(UserError, match="calibrate"):
        Predictor(model, data, sampling="calibrated")


def energy_oracle(samples: np.ndarray, truth: np.ndarray) -> np.ndarray:
    """Loop over agents, steps and sample pairs."""
    K, A, Tn, _ = samples.shape
    out = np.zeros(A)
    for a in range(A):
        total = 0.0
        for t in range(Tn):
            first = sum(np.linalg.norm(samples[k, a, t] - truth[a, t]) for k in range(K)) / K
            pairs = sum(np.linalg.norm(samples[k, a, t] - samples[j, a, t]) for k in range(K) for j in range(K) if j != k)
            total += first - 0.5 * pairs / (K * (K - 1))
        out[a] = total / Tn
    return out


def test_energy_score_hand_cases_and_loop_oracle():
    """Two samples at x = ±1: truth at 0 scores 1 − ½·2 = 0, truth at (3, 0) scores 3 − 1 = 2."""
    s = np.array([[[[1.0, 0.0]]], [[[-1.0, 0.0]]]])  # (K=2, A=1, T=1, 2)
    rng = np.random.default_rng(3)
    samples, truth = rng.normal(size=(5, 7, 3, 2)), rng.normal(size=(7, 3, 2))
    for compiled in (True, False):  # the numba kernel and its numpy reference
        assert energy_scores(s, np.zeros((1, 1, 2)), compiled=compiled)[0] == pytest.approx(0.0)
        assert energy_scores(s, np.array([[[3.0, 0.0]]]), compiled=compiled)[0] == pytest.approx(2.0)
        np.testing.assert_allclose(energy_scores(samples, truth, chunk=3, compiled=compiled),
                                   energy_oracle(samples, truth), rtol=1e-10)
        assert np.isnan(energy_scores(samples[:1], truth, compiled=compiled)).all()
    # float32 samples (as predictions are): the kernel sums in float64, the reference in float32
    s32 = (rng.normal(size=(20, 50, 12, 2)) * 30).astype(np.float32)
    y = rng.normal(size=(50, 12, 2)) * 30
    np.testing.assert_allclose(energy_scores(s32, y), energy_oracle(s32.astype(np.float64), y), rtol=1e-9)
    np.testing.assert_allclose(energy_scores(s32, y), energy_scores(s32, y, compiled=False), rtol=1e-5)


def test_energy_score_prefers_the_true_distribution():
    """Samples from the truth's own law beat samples too narrow or too wide (a proper score)."""
    rng = np.random.default_rng(4)
    A, K = 4000, 20
    truth = rng.normal(size=(A, 1, 2))
    scores = {w: energy_scores(rng.normal(size=(K, A, 1, 2)) * w, truth).mean() for w in (0.3, 1.0, 3.0)}
    assert scores[1.0] < scores[0.3] and scores[1.0] < scores[3.0]


@pytest.mark.cli
def test_calibrate_command_on_an_sdd_slice(tmp_path: Path, sdd_dir: Path):
    """``calibrate`` writes a checkpoint that ``evaluate`` then samples with ``calibrated`` by
    default, on one SDD training video; the uncalibrated one refuses ``--sampling calibrated``."""
    data = tmp_path / "data"
    data.mkdir()
    src = sorted((sdd_dir / "train").glob("*.txt"))[0]
    (data / src.name).symlink_to(src.resolve())
    out = tmp_path / "cal.pt"
    cli = [sys.executable, "-m", "sfem_sumo.cli"]
    run = subprocess.run([*cli, "calibrate", "--checkpoint", str(REPO / "model/sfem_gcn_sdd_paper.pt"), "--data",
                          str(data), "--out", str(out)], capture_output=True, text=True, cwd=REPO)
    assert run.returncode == 0, run.stderr
    assert "radial calibration on" in run.stdout and load_checkpoint(out).calibration is not None
    ev = subprocess.run([*cli, "evaluate", "--checkpoint", str(out), "--data", str(data), "--seeds", "1",
                         "--json", str(tmp_path / "m.json")], capture_output=True, text=True, cwd=REPO)
    assert ev.returncode == 0, ev.stderr
    doc = json.loads((tmp_path / "m.json").read_text())
    assert doc["sampling"] == "calibrated" and math.isfinite(doc["overall"]["ES"]["mean"])
    bad = subprocess.run([*cli, "evaluate", "--checkpoint", str(REPO / "model/sfem_gcn_sdd_paper.pt"), "--data",
                          str(data), "--sampling", "calibrated"], capture_output=True, text=True, cwd=REPO)
    assert bad.returncode != 0 and "sfem-sumo calibrate" in bad.stderr and "Traceback" not in bad.stderr
    # --spread scales the fitted radii and says so in the checkpoint
    half = tmp_path / "half.pt"
    run = subprocess.run([*cli, "calibrate", "--checkpoint", str(REPO / "model/sfem_gcn_sdd_paper.pt"), "--data",
                          str(data), "--out", str(half), "--spread", "0.5"], capture_output=True, text=True, cwd=REPO)
    assert run.returncode == 0, run.stderr
    full_ck, half_ck = load_checkpoint(out), load_checkpoint(half)
    assert torch.allclose(half_ck.calibration.radii, 0.5 * full_ck.calibration.radii)
    assert half_ck.info["sampling_calibration"]["spread"] == 0.5
    bad = subprocess.run([*cli, "calibrate", "--checkpoint", str(REPO / "model/sfem_gcn_sdd_paper.pt"), "--data",
                          str(data), "--out", str(half), "--spread", "0"], capture_output=True, text=True, cwd=REPO)
    assert bad.returncode != 0 and "--spread" in bad.stderr and "Traceback" not in bad.stderr


def test_a_scaled_table_equals_scaled_sigmas():
    """``RadialCalibration.scaled(tau)`` samples exactly what the unscaled table samples with every
    predicted σ multiplied by tau (log σ + log tau), same generator."""
    raw, K, tau = random_raw(25, seed=8), 20, 0.6
    cls = torch.tensor([0, 1, 2, 3, 4] * 5)
    table = scaled_rayleigh({1: 2.0, 3: 0.5})
    narrow = raw.clone()
    narrow[..., 2:4] += math.log(tau)
    a = sample_paths(raw, K, torch.Generator().manual_seed(9), scheme="calibrated", calibration=table.scaled(tau), class_id=cls)
    b = sample_paths(narrow, K, torch.Generator().manual_seed(9), scheme="calibrated", calibration=table, class_id=cls)
    assert torch.allclose(a, b, atol=1e-5)
    assert not torch.allclose(a, sample_paths(raw, K, torch.Generator().manual_seed(9), scheme="calibrated",
                                              calibration=table, class_id=cls), atol=1e-3)
    with pytest.raises(ValueError):
        table.scaled(0.0)
