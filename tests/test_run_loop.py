"""The closed loop without SUMO: online scoring vs a slow oracle, outputs, interrupt, GUI, Predictor."""

from __future__ import annotations

import dataclasses
import json
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import torch
from fakes import FakePredictor, FakeSim, T, fake_mean, scripted_snapshots

from sfem_sumo.checkpoint import DataSpec
from sfem_sumo.classes import CLASS_NAMES
from sfem_sumo.closed_loop import (
    ClosedLoop,
    GuiView,
    RunConfig,
    RunWriter,
    parse_region,
    prepare_out,
    run_closed_loop,
)
from sfem_sumo.data.batching import batch_from_arrays
from sfem_sumo.errors import UserError
from sfem_sumo.nets.sfem_gcn import SFEMGCN, SFEMGCNConfig
from sfem_sumo.predict import Predictor, predict_batch


def oracle(snaps, history=8):
    """Slow, loop-based: every prediction with its observed future, scored or not."""
    by_tick = [{int(t): (a, c, xy) for a, t, c, xy in zip(s.agent_ids, s.track_ids, s.class_id, s.xy)} for s in snaps]
    preds = []
    for t in range(len(snaps)):
        for tid, (aid, cls, _) in by_tick[t].items():
            if t - history + 1 < 0 or not all(tid in by_tick[u] for u in range(t - history + 1, t + 1)):
                continue
            hist = np.array([by_tick[u][tid][2] for u in range(t - history + 1, t + 1)])[None]
            mean = fake_mean(hist)[0]
            samples = mean[None] + np.arange(3)[:, None, None] * np.array([0.5, -0.25])
            cv = hist[0, -1] + np.arange(1, T + 1)[:, None] * (hist[0, -1] - hist[0, -2])
            fut = [by_tick[u].get(tid) if u < len(snaps) else None for u in range(t + 1, t + T + 1)]
            ok = all(f is not None for f in fut)
            truth = np.array([f[2] for f in fut]) if ok else None
            preds.append(dict(t=t, tid=tid, aid=aid, cls=int(cls), mean=mean, samples=samples, cv=cv, truth=truth))
    return preds


def oracle_metrics(preds):
    rows = []
    for p in preds:
        if p["truth"] is None:
            continue
        e = np.linalg.norm(p["mean"] - p["truth"], axis=1)
        ek = np.linalg.norm(p["samples"] - p["truth"][None], axis=2)  # (K, T)
        ecv = np.linalg.norm(p["cv"] - p["truth"], axis=1)
        rows.append(dict(cls=p["cls"], ADE=e.mean(), FDE=e[-1], mADE=ek.mean(1).min(), mFDE=ek[:, -1].min(),
                         aADE=ek.mean(1).mean(), aFDE=ek[:, -1].mean(), cvADE=ecv.mean(), cvFDE=ecv[-1],
                         h=e, hcv=ecv))
    return rows


def test_online_scoring_matches_slow_oracle(tmp_path):
    snaps = scripted_snapshots()
    writer = RunWriter(tmp_path)
    loop = ClosedLoop(FakePredictor(), writer)
    n_pred = []
    for s in snaps:
        n_pred.append(loop.process(s).n_predicted)
    loop.finish()
    writer.close()
    m = loop.metrics()
    preds = oracle(snaps)
    rows = oracle_metrics(preds)
    assert m["counts"]["predictions_made"] == len(preds)
    assert m["counts"]["scored"] == len(rows) >= 30
    assert m["counts"]["unscored"] == len(preds) - len(rows)
    assert m["counts"]["predicted"] == len({p["tid"] for p in preds})
    for k in ("ADE", "FDE", "mADE", "mFDE", "aADE", "aFDE"):
        assert m["overall"][k] == pytest.approx(np.mean([r[k] for r in rows]), rel=1e-9)
    assert m["baseline_cv"]["overall"]["ADE"] == pytest.approx(np.mean([r["cvADE"] for r in rows]), rel=1e-9)
    assert m["baseline_cv"]["overall"]["FDE"] == pytest.approx(np.mean([r["cvFDE"] for r in rows]), rel=1e-9)
    for c in {r["cls"] for r in rows}:
        sel = [r for r in rows if r["cls"] == c]
        block = m["per_class"][CLASS_NAMES[c]]
        assert block["n"] == len(sel)
        assert block["ADE"] == pytest.approx(np.mean([r["ADE"] for r in sel]), rel=1e-9)
        assert m["per_horizon"]["per_class"][CLASS_NAMES[c]] == pytest.approx(np.mean([r["h"] for r in sel], 0).tolist())
    assert m["per_horizon"]["overall"] == pytest.approx(np.mean([r["h"] for r in rows], 0).tolist())
    assert m["baseline_cv"]["per_horizon"]["overall"] == pytest.approx(np.mean([r["hcv"] for r in rows], 0).tolist())
    assert 0 in n_pred  # ticks without predictions passed through

    # predictions.parquet: 12 rows per prediction, truth NaN exactly for the unscored ones
    df = pd.read_parquet(tmp_path / "predictions.parquet")
    assert list(df.columns) == ["time", "agent_id", "track_id", "class", "step", "pred_x", "pred_y",
                                "true_x", "true_y", "cv_x", "cv_y"]
    assert len(df) == T * len(preds)
    assert str(df["track_id"].dtype) == "int64"
    want = {(round(0.4 * (p["t"] + 1), 6), p["tid"]): p for p in preds}
    for (time, tid), g in df.groupby(["time", "track_id"]):
        p = want[(round(time, 6), tid)]
        g = g.sort_values("step")
        assert g["step"].tolist() == list(range(1, T + 1))
        assert np.allclose(g[["pred_x", "pred_y"]].to_numpy(), p["mean"])
        assert np.allclose(g[["cv_x", "cv_y"]].to_numpy(), p["cv"])
        assert g["agent_id"].iloc[0] == p["aid"] and g["class"].iloc[0] == CLASS_NAMES[p["cls"]]
        if p["truth"] is None:
            assert g["true_x"].isna().all()
        else:
            assert np.allclose(g[["true_x", "true_y"]].to_numpy(), p["truth"])
    tracks = pd.read_parquet(tmp_path / "tracks.parquet")
    assert len(tracks) == sum(len(s) for s in snaps)
    assert list(tracks.columns) == ["time", "agent_id", "track_id", "class", "x", "y"]


def test_region_keeps_only_agents_inside():
    snaps = scripted_snapshots()
    region = parse_region("0,0,30,1000")
    loop = ClosedLoop(FakePredictor(), None, region)
    for s in snaps:
        loop.process(s)
    for s, tick in zip(snaps, loop.ticks):
        assert tick["n_agents"] == int(((s.xy[:, 0] >= 0) & (s.xy[:, 0] <= 30) & (s.xy[:, 1] >= 0) & (s.xy[:, 1] <= 1000)).sum())
    with pytest.raises(UserError):
        parse_region("1,2,3")



def _cfg(tmp_path, **kw):
    out = tmp_path / "run"
    prepare_out(out, force=False)
    return RunConfig(scenario=str(tmp_path / "none.sumocfg"), checkpoint="fake", out=str(out), quiet=True, **kw)


@pytest.mark.parametrize("exc, status", [(KeyboardInterrupt, "interrupted"), (UserError, "error: injected")])
def test_interrupt_or_error_still_leaves_valid_outputs(tmp_path, exc, status):
    sim = FakeSim(scripted_snapshots(), raise_at=30, exc=exc)
    cfg = _cfg(tmp_path)
    with pytest.raises(exc):
        run_closed_loop(cfg, simulator=sim, predictor=FakePredictor())
    out = Path(cfg.out)
    m = json.loads((out / "metrics.json").read_text())
    assert m["status"] == status
    assert m["counts"]["scored"] > 0 and len(m["ticks"]) == 30
    assert len(pd.read_parquet(out / "predictions.parquet")) == 12 * m["counts"]["predictions_made"]
    assert (out / "config.json").is_file() and (out / "run.log").read_text()
    assert sim.closed


@pytest.mark.parametrize("quiet", [False, True])
def test_the_finishing_steps_are_announced_unless_quiet(tmp_path, capsys, quiet):
    """After the progress bar, merging the parts and writing the report can take minutes: the
    console says so (not with --quiet), and run.log times both."""
    cfg = dataclasses.replace(_cfg(tmp_path, duration=4.0), quiet=quiet)
    run_closed_loop(cfg, simulator=FakeSim(scripted_snapshots()), predictor=FakePredictor())
    err = capsys.readouterr().err
    said = [line for line in err.splitlines() if line.startswith(("finishing:", "writing report.html"))]
    assert said == ([] if quiet else ["finishing: the last rows, and the parts merged into predictions.parquet and "
                                      "tracks.parquet ...", "writing report.html ..."])
    log = (Path(cfg.out) / "run.log").read_text()
    assert "run folder finished in" in log and "report written in" in log


def test_a_stop_while_the_report_is_written_says_how_to_write_it(tmp_path, capsys, monkeypatch):
    """SIGTERM (``timeout``) or Ctrl-C while report.html is written: the run folder is complete,
    so the command says that ``sfem-sumo report OUT`` writes the report, and it does."""
    import sfem_sumo.closed_loop as closed_loop
    from sfem_sumo.errors import Terminated

    def stopped(out):
        raise Terminated()

    cfg = _cfg(tmp_path, duration=4.0)
    monkeypatch.setattr(closed_loop, "_write_report", stopped)
    with pytest.raises(Terminated):
        run_closed_loop(cfg, simulator=FakeSim(scripted_snapshots()), predictor=FakePredictor())
    assert f"stopped while writing the report: `sfem-sumo report {cfg.out}` writes it" in capsys.readouterr().err
    assert not (Path(cfg.out) / "report.html").exists()
    monkeypatch.undo()
    from sfem_sumo.cli import main

    assert main(["report", str(cfg.out)]) == 0
    assert (Path(cfg.out) / "report.html").is_file()

def test_completed_run_with_gui_bookkeeping(tmp_path):
    snaps = scripted_snapshots()
    sim = FakeSim(snaps)
    cfg = _cfg(tmp_path, gui=True, max_gui_agents=2, duration=14.0)
    doc = run_closed_loop(cfg, simulator=sim, predictor=FakePredictor())
    assert doc["status"] == "completed" and doc["duration"] == pytest.approx(14.0)
    assert len(doc["ticks"]) == 35 and set(doc["latency_ms"]) == {"p50", "p99", "mean"}
    assert sim.polylines == {}  # cleared at the end
    assert not [c for c in sim.calls if c[0] == "draw" and int(c[1].rsplit("-", 1)[1]) >= 2]


def test_gui_view_draws_at_most_n_and_removes_stale():
    sim = FakeSim([])
    view = GuiView(sim, max_agents=3)

    class R:
        def __init__(self, n):
            self.track_ids = np.arange(n)
            self.class_id = np.zeros(n, np.int64)
            self.current_xy = np.zeros((n, 2))
            self.mean = np.ones((n, T, 2))

    view.draw(R(5))
    assert sorted(sim.polylines) == ["sfem-pred-0", "sfem-pred-1", "sfem-pred-2"]
    assert sim.polylines["sfem-pred-0"].shape == (T + 1, 2)
    view.draw(R(1))
    assert sorted(sim.polylines) == ["sfem-pred-0"]
    view.draw(R(0))
    assert sim.polylines == {}


def test_prepare_out_refuses_non_empty(tmp_path):
    (tmp_path / "x").mkdir()
    (tmp_path / "x" / "f").write_text("1")
    with pytest.raises(UserError, match="--force"):
        prepare_out(tmp_path / "x", force=False)
    prepare_out(tmp_path / "x", force=True)


# ---------------------------------------------------------------- Predictor


def tiny_model(seed=0, **kw):
    torch.manual_seed(seed)
    return SFEMGCN(SFEMGCNConfig(txp_agent_kernel=1, coord_scale=1.0, **kw)).eval()


def test_predictor_batched_scenes_equal_each_scene_alone():
    rng = np.random.default_rng(0)
    A = 40
    hist = rng.uniform(0, 200, (A, 1, 2)) + np.cumsum(rng.normal(0, 1, (A, 8, 2)), 1)
    cls = rng.integers(0, 6, A)
    scene = rng.integers(0, 9, A)
    model = tiny_model()
    p = Predictor(model, DataSpec("m", 0.4), samples=0, radius=None)
    got = p.predict(hist, cls, scene=scene)
    for s in np.unique(scene):
        idx = np.flatnonzero(scene == s)
        alone = p.predict(hist[idx], cls[idx], scene=np.zeros(len(idx)))
        assert np.abs(got.mean[idx] - alone.mean).max() < 1e-4
    # and equal to the plain predict_batch path on the same scene (no centring)
    idx = np.flatnonzero(scene == scene[0])
    b = batch_from_arrays(hist[idx].astype(np.float32), cls[idx], np.zeros(len(idx)), 12)
    ref = predict_batch(model, b, 0).mean[0].permute(1, 0, 2).numpy()[np.argsort(b.agent_index[0].numpy())]
    assert np.abs(got.mean[idx] - ref).max() < 1e-3  # float32 at 200 m


class LinearModel(torch.nn.Module):
    """Predicts a constant displacement (1, 2) model units per step, sigma tiny."""

    def __init__(self, obs_len=8, pred_len=12):
        super().__init__()
        self.cfg = SFEMGCNConfig(obs_len=obs_len, pred_len=pred_len, coord_scale=1.0)
        self.seen = None

    def forward(self, obs, class_id, mask):
        self.seen = obs.clone()
        B, _, N, _ = obs.shape
        raw = torch.zeros(B, self.cfg.pred_len, N, 5)
        raw[..., 0], raw[..., 1], raw[..., 2], raw[..., 3] = 1.0, 2.0, -20.0, -20.0
        return raw


def test_predictor_pixel_units_and_resampling():
    # SDD-like: pixels (0.05 m per px, image y down), 1/3 s per step, horizon 12 steps = 4 s
    model = LinearModel()
    p = Predictor(model, DataSpec("px", 1.0 / 3.0, 0.05), samples=2, radius=None, jit=False, fold=False)
    assert p.resampled and p.valid_steps == 10 and p.history_ticks == 8  # 4.0 s / 0.4 s
    assert "not scored" in p.units_note
    t = np.arange(8) * 0.4
    hist = np.stack([1000 + 2.0 * t, 500 - 1.0 * t], -1)[None]  # 2 m/s east, 1 m/s south
    pred = p.predict(hist, np.array([2]))
    # the model saw positions at 1/3 s steps, in px, y flipped: velocity (2/0.05/3, +1/0.05/3) px/step
    seen = model.seen[0, :, 0].numpy()
    assert np.allclose(np.diff(seen, axis=0), [[2 / 0.05 / 3, 1 / 0.05 / 3]], atol=1e-3)
    # displacement (1, 2) px per 1/3 s = (0.15, -0.3) m/s... per 0.4 s tick: (0.06, -0.12) m
    want = hist[0, -1] + np.arange(1, 13)[:, None] * np.array([0.05 * 1.2, -0.05 * 2 * 1.2])
    assert np.allclose(pred.mean[0, :10], want[:10], atol=1e-4)
    assert np.isnan(pred.mean[0, 10:]).all() and np.isnan(pred.samples[:, 0, 10:]).all()
    assert np.allclose(pred.samples[:, 0, :10], pred.mean[0, :10], atol=1e-3)  # sigma ~ 0


def test_predictor_rejects_pixels_without_scale():
    with pytest.raises(UserError, match="meters_per_unit"):
        Predictor(LinearModel(), DataSpec("px", 0.4, None))


def test_predictor_slow_model_needs_longer_history():
    p = Predictor(LinearModel(), DataSpec("m", 0.8), samples=0, radius=None)
    assert p.history_ticks == 15 and p.valid_steps == 12  # 7 steps of 0.8 s = 5.6 s = 14 ticks
    t = np.arange(15) * 0.4
    hist = np.stack([3.0 * t, 0 * t], -1)[None]
    pred = p.predict(hist, np.array([0]))
    assert np.allclose(pred.mean[0], hist[0, -1] + np.arange(1, 13)[:, None] * np.array([0.5, 1.0]), atol=1e-5)


def test_predictor_frozen_network_equals_eager():
    rng = np.random.default_rng(2)
    hist = rng.uniform(0, 100, (30, 1, 2)) + np.cumsum(rng.normal(0, 1, (30, 8, 2)), 1)
    cls = rng.integers(0, 6, 30)
    model = tiny_model(1)
    a = Predictor(model, DataSpec("m", 0.4), samples=0, radius=15.0, max_scene=8, jit=False, fold=False).predict(hist, cls)
    for fold, jit in ((True, False), (False, True), (True, True)):
        p = Predictor(model, DataSpec("m", 0.4), samples=0, radius=15.0, max_scene=8, jit=jit, fold=fold)
        b = p.predict(hist, cls)
        assert p._net is not model  # folded and/or traced and frozen
        assert np.array_equal(a.scene, b.scene) and np.abs(a.mean - b.mean).max() < 1e-3
    single = np.arange(30)  # many one-agent scenes: the folded convolutions' best case
    a1 = Predictor(model, DataSpec("m", 0.4), samples=0, jit=False, fold=False).predict(hist, cls, scene=single)
    b1 = p.predict(hist, cls, scene=single)
    assert np.abs(a1.mean - b1.mean).max() < 1e-3
    assert np.array_equal(a.scene, b.scene) and np.abs(a.mean - b.mean).max() < 1e-3


def test_noisy_cv_baseline_has_sample_metrics():
    snaps = scripted_snapshots()
    for noise in ((0.0, 0.0), (0.3, 0.2)):
        loop = ClosedLoop(FakePredictor(), None, cv_noise=noise, seed=1)
        for s in snaps:
            loop.process(s)
        b = loop.metrics()["baseline_cv"]["overall"]
        if noise == (0.0, 0.0):
            assert b["mADE"] == pytest.approx(b["ADE"]) and b["aFDE"] == pytest.approx(b["FDE"])
        else:
            assert b["mADE"] <= b["aADE"] and b["mFDE"] <= b["aFDE"]
    plain = ClosedLoop(FakePredictor(), None)
    for s in snaps:
        plain.process(s)
    assert set(plain.metrics()["baseline_cv"]["overall"]) == {"n", "ADE", "FDE"}


def test_size_groups_cover_every_scene_once():
    from sfem_sumo.predict import _size_groups

    rng = np.random.default_rng(0)
    for _ in range(20):
        counts = rng.integers(1, 65, rng.integers(1, 300))
        groups = _size_groups(counts)
        allids = np.concatenate(groups)
        assert np.array_equal(np.sort(allids), np.arange(len(counts)))
        maxes = [counts[g].max() for g in groups]
        assert maxes == sorted(maxes)  # contiguous in size
    assert len(_size_groups(np.array([1] * 100))) == 1
    assert _size_groups(np.zeros(0, np.int64)) == []


def test_negative_number_lists_parse_without_equals_sign():
    from sfem_sumo.cli import _join_number_lists, build_parser

    argv = _join_number_lists(["run", "x.sumocfg", "--region", "-50,-50,50,50", "--cv-noise", "0.1,0.2", "--quiet"])
    args = build_parser().parse_args(argv)
    assert args.region == "-50,-50,50,50" and args.quiet
    assert _join_number_lists(["run", "--region", "-5"]) == ["run", "--region", "-5"]  # not a list: untouched
