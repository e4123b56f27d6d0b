"""What a run keeps (``--save full|mean|compact|none``, ``--save-every N``), how it is encoded,
the rows read back whatever was kept (:class:`~sfem_sumo.run_tables.PredictionRows`), and the
report from each level."""

from __future__ import annotations

import json

import numpy as np
import pandas as pd
import pyarrow.compute as pc
import pyarrow.parquet as pq
import pytest
from fakes import FakePredictor, scripted_snapshots

from sfem_sumo.closed_loop import ClosedLoop
from sfem_sumo.run_folder import RunWriter
from sfem_sumo.run_schema import (
    DEFAULT_SAVE,
    PRED_COLUMNS,
    PRED_GRID,
    STEP_CODED,
    TRACK_COLUMNS,
    SavePolicy,
    decode_steps,
    encode_steps,
    on_grid,
)
from sfem_sumo.run_tables import DERIVED, PredictionRows

T = 12


def test_save_policy_validates_and_reads_config():
    assert SavePolicy().keeps(7) and SavePolicy("mean", 3).keeps(9) and not SavePolicy("mean", 3).keeps(10)
    assert not SavePolicy("none").keeps(0)
    for bad in (("all", 1), ("mean", 0), ("mean", 1.5), ("mean", True)):
        with pytest.raises(ValueError):
            SavePolicy(*bad)
    assert SavePolicy.from_config({"save": "full", "save_every": 4}) == SavePolicy("full", 4)
    # a folder that does not say was written before --save existed: it kept the truth and the baseline
    assert SavePolicy.from_config(None) == SavePolicy.from_config({"save": "bogus"}) == SavePolicy("mean")
    assert [n for n, _ in SavePolicy("full").prediction_fields()][-2:] == ["sample_x", "sample_y"]
    assert DEFAULT_SAVE == SavePolicy().level == "compact"
    assert [n for n, _ in SavePolicy("compact").prediction_fields()] == [STEP_CODED.get(c, c) for c in PRED_COLUMNS
                                                                         if c not in DERIVED]


def test_step_coding_gives_the_grid_positions_back_exactly():
    """compact's pred_dx/pred_dy: small moves on the grid, decoded to on_grid(paths) bit for bit,
    NaN steps anywhere (a model horizon shorter than 12 ticks, a path with a hole, all NaN)."""
    rng = np.random.default_rng(0)
    paths = rng.normal(0, 1, (40, T, 2)).cumsum(1) * 3 + np.array([2500.0, -1300.0])  # (A, T, 2) metres
    paths[3, 8:] = np.nan
    paths[4, :2] = np.nan
    paths[5, 5, 0] = np.nan
    paths[6] = np.nan
    coded = encode_steps(paths)
    assert coded.dtype == np.float32 and np.nanmax(np.abs(coded[7:, 1:])) < 20  # moves, not positions
    step = np.tile(np.arange(1, T + 1), len(paths))
    for c in range(2):
        back, _ = decode_steps(coded[..., c].ravel(), step)
        assert np.array_equal(back.reshape(len(paths), T), on_grid(paths[..., c]), equal_nan=True)
        # in two pieces cut inside a prediction, the running sum carried from the first
        head, running = decode_steps(coded[..., c].ravel()[:101], step[:101])
        tail, _ = decode_steps(coded[..., c].ravel()[101:], step[101:], running)
        assert np.array_equal(np.concatenate([head, tail]), back, equal_nan=True)


def test_predicted_steps_read_the_stored_columns_of_either_level(tmp_path):
    """The horizon and the last predicted step (a model predicting 10 of 12 ticks): the same from
    pred_x and from compact's step-coded pred_dx, which is NaN at the same steps."""
    rng = np.random.default_rng(1)
    paths = rng.normal(0, 1, (5, T, 2)).cumsum(1) + 100.0
    paths[:, 10:] = np.nan
    keys = {"time": np.repeat(np.arange(5) * 0.4, T), "step": np.tile(np.arange(1, T + 1), 5).astype(np.int8),
            "track_id": np.repeat(np.arange(5), T)}
    coded = encode_steps(paths)
    for name, cols in (("mean", {"pred_x": paths[..., 0].ravel(), "pred_y": paths[..., 1].ravel()}),
                       ("compact", {"pred_dx": coded[..., 0].ravel(), "pred_dy": coded[..., 1].ravel()})):
        (tmp_path / name).mkdir()
        pd.DataFrame(keys | cols).to_parquet(tmp_path / name / "predictions.parquet", index=False)
        assert PredictionRows(tmp_path / name).predicted_steps() == (T, 10), name


def test_compact_is_the_run_commands_default():
    from sfem_sumo.cli import build_parser
    from sfem_sumo.closed_loop import RunConfig

    args = build_parser().parse_args(["run", "x.sumocfg"])
    assert args.save == "compact" == RunConfig.save


def _run(out, save: SavePolicy, n=30):
    """The scripted ticks through the loop into a folder kept as ``save`` says; the loop."""
    writer = RunWriter(out, background=False, save=save)
    loop = ClosedLoop(FakePredictor(), writer)
    for s in scripted_snapshots()[:n]:
        loop.process(s)
        if loop.ticks and len(loop.ticks) % 7 == 0:  # commits with pending predictions
            writer.commit({"status": "running"}, loop.scorer.pending)
    writer.close({"status": "completed"})
    return loop


def test_each_level_keeps_what_it_says(tmp_path):
    _run(tmp_path / "mean", SavePolicy("mean"))
    _run(tmp_path / "thin", SavePolicy("mean", 3))
    _run(tmp_path / "full", SavePolicy("full", 3))
    _run(tmp_path / "none", SavePolicy("none"))
    every = pd.read_parquet(tmp_path / "mean" / "predictions.parquet")
    thin = pd.read_parquet(tmp_path / "thin" / "predictions.parquet")
    full = pd.read_parquet(tmp_path / "full" / "predictions.parquet")
    none = pd.read_parquet(tmp_path / "none" / "predictions.parquet")
    assert list(every.columns) == list(PRED_COLUMNS) and list(full.columns) == [*PRED_COLUMNS, "sample_x", "sample_y"]
    # thinning keeps whole ticks, one in three, and nothing else changes
    times = np.unique(every["time"])
    kept = np.unique(thin["time"])
    assert 0 < len(kept) < len(times) and set(kept) <= set(times)
    step = np.diff(times).min()
    assert np.allclose(np.diff(kept), 3 * step)
    key = ["time", "track_id", "step"]
    same = every[every["time"].isin(kept)].sort_values(key).reset_index(drop=True)
    pd.testing.assert_frame_equal(thin.sort_values(key).reset_index(drop=True), same)
    # full: the same rows, with each row's K samples
    pd.testing.assert_frame_equal(full[list(PRED_COLUMNS)].sort_values(key).reset_index(drop=True), same)
    K = FakePredictor.samples
    assert (full["sample_x"].map(len) == K).all() and np.isfinite(np.stack(full["sample_x"].to_numpy())).all()
    # none: no prediction rows, the same tracks
    assert len(none) == 0 and list(none.columns) == list(PRED_COLUMNS)
    pd.testing.assert_frame_equal(pd.read_parquet(tmp_path / "none" / "tracks.parquet"),
                                  pd.read_parquet(tmp_path / "mean" / "tracks.parquet"))


def _same_rows(compact_dir, mean_dir):
    """The rows of a compact folder read back (truth and baseline rebuilt from its tracks) against
    the stored ones of a mean folder of the same run: the truth equal bit for bit, the baseline
    within 2 mm (rebuilt from float32 positions, the run's from float64 ones), the mean paths
    within half the grid (compact rounds them). Returns the two frames, sorted alike."""
    key = ["time", "track_id", "step"]
    rows = PredictionRows(compact_dir)
    assert rows.rebuilt == list(DERIVED) and not PredictionRows(mean_dir).rebuilt
    got = rows.read().sort_values(key).reset_index(drop=True)
    want = pd.read_parquet(mean_dir / "predictions.parquet").sort_values(key).reset_index(drop=True)
    assert list(got.columns) == list(want.columns) == list(PRED_COLUMNS)
    pd.testing.assert_frame_equal(got[["time", "agent_id", "track_id", "class", "step"]],
                                  want[["time", "agent_id", "track_id", "class", "step"]])
    for c in ("true_x", "true_y"):
        assert got[c].dtype == want[c].dtype == np.float32
        assert np.array_equal(got[c].to_numpy(), want[c].to_numpy(), equal_nan=True), c
    for c in ("cv_x", "cv_y"):
        assert np.array_equal(np.isnan(got[c]), np.isnan(want[c])) and np.nanmax(np.abs(got[c] - want[c])) <= 2e-3
    for c in ("pred_x", "pred_y"):
        assert np.nanmax(np.abs(got[c] - want[c])) <= 0.5 / PRED_GRID + 1e-6
        assert np.array_equal(np.round(got[c] * PRED_GRID), got[c] * PRED_GRID, equal_nan=True)  # on the grid
    return got, want


def test_compact_rows_read_back_with_the_truth_and_baseline_of_mean(tmp_path):
    """Agents that stay, leave, arrive, teleport, ticks with nobody, commits with pending
    predictions: the compact folder, read back, has the truth of the mean folder (NaN for every
    unscored prediction) and its baseline; the stored file is the mean paths only."""
    _run(tmp_path / "mean", SavePolicy("mean"))
    loop = _run(tmp_path / "compact", SavePolicy("compact"))
    stored = pd.read_parquet(tmp_path / "compact" / "predictions.parquet")
    assert list(stored.columns) == [n for n, _ in SavePolicy("compact").prediction_fields()]
    got, want = _same_rows(tmp_path / "compact", tmp_path / "mean")
    c = loop.scorer.counts()
    assert got["true_x"].notna().sum() == T * c["scored"] > 0 and c["unscored"] > 0
    # thinned: the kept ticks' rows, read back alike
    _run(tmp_path / "thin", SavePolicy("compact", 3))
    thin = PredictionRows(tmp_path / "thin").read()
    key = ["time", "track_id", "step"]
    same = got[got["time"].isin(np.unique(thin["time"]))].reset_index(drop=True)
    pd.testing.assert_frame_equal(thin.sort_values(key).reset_index(drop=True), same)
    # streaming: batches of a few rows, a filter applied before the rebuild
    rows = PredictionRows(tmp_path / "compact")
    last = pd.concat([b.to_pandas() for b in rows.batches(["time", "track_id", "step", "true_x"], batch_rows=50,
                                                          where=lambda b: pc.equal(b.column("step"), T))])
    expect = got[got["step"] == T][["time", "track_id", "step", "true_x"]]
    pd.testing.assert_frame_equal(last.sort_values(key).reset_index(drop=True), expect.reset_index(drop=True))
    # the mean paths decoded across batch ends (batches of 7 rows cut every prediction), filtered after
    cut = pd.concat([b.to_pandas() for b in rows.batches(["time", "track_id", "step", "pred_x", "pred_y"], batch_rows=7,
                                                         where=lambda b: pc.greater(b.column("step"), 5))])
    expect = got[got["step"] > 5][["time", "track_id", "step", "pred_x", "pred_y"]]
    pd.testing.assert_frame_equal(cut.sort_values(key).reset_index(drop=True), expect.reset_index(drop=True))


def test_compact_without_tracks_reads_nan_truth(tmp_path):
    _run(tmp_path, SavePolicy("compact"))
    (tmp_path / "tracks.parquet").unlink()
    rows = PredictionRows(tmp_path)
    got = rows.read(["step", "true_x", "cv_y"])
    assert len(got) > 0 and got[["true_x", "cv_y"]].isna().all().all() and "tracks.parquet" in rows.tracks_problem


def test_full_samples_are_the_slots_samples(tmp_path):
    """Each row's sample lists are the K samples of that agent and step, in sample order."""
    from sfem_sumo.run_folder import prediction_rows
    from sfem_sumo.scoring import PendingPredictions

    rng = np.random.default_rng(0)
    K, A = 4, 3
    samples = rng.normal(size=(K, A, T, 2)).astype(np.float32)
    slot = PendingPredictions(tick=0, time=0.0, track_ids=np.arange(A), agent_ids=np.array(["a", "b", "c"], object),
                              class_id=np.zeros(A, int), mean=samples.mean(0), samples=samples,
                              cv_mean=samples.mean(0), cv_samples=None)
    rows = prediction_rows(slot, level="full")
    got = np.array(rows["sample_y"].to_pylist())  # (A·T, K)
    assert np.array_equal(got, samples[..., 1].transpose(1, 2, 0).reshape(A * T, K))


def test_tables_are_float32_zstd_with_dictionary_ids(tmp_path):
    _run(tmp_path, SavePolicy("mean"))
    for name, columns in (("predictions.parquet", PRED_COLUMNS), ("tracks.parquet", TRACK_COLUMNS)):
        pf = pq.ParquetFile(tmp_path / name)
        schema = pf.schema_arrow
        assert tuple(schema.names) == columns
        floats = {n: str(schema.field(n).type) for n in columns if n.endswith(("_x", "_y")) or n in ("x", "y")}
        assert set(floats.values()) == {"float"}, floats  # float32
        meta = pf.metadata.row_group(0)
        for c in range(meta.num_columns):
            col = meta.column(c)
            assert col.compression == "ZSTD"
            if col.path_in_schema in ("agent_id", "class"):
                assert "RLE_DICTIONARY" in col.encodings
            if col.path_in_schema in floats:
                assert "BYTE_STREAM_SPLIT" in col.encodings
        assert str(pd.read_parquet(tmp_path / name)["agent_id"].dtype) in ("object", "string", "str")


@pytest.mark.sumo
@pytest.mark.parametrize("level", ["full", "mean", "compact", "none"])
def test_run_and_report_from_each_level(tmp_path, level, random_sumo_checkpoint, monkeypatch):
    """``sfem-sumo run --save LEVEL --save-every 2`` then ``sfem-sumo report``: the report says
    what was kept and draws what is there."""
    from pathlib import Path

    from sfem_sumo.cli import main

    monkeypatch.chdir(Path(__file__).resolve().parents[1])
    out = tmp_path / level
    rc = main(["run", "sumo_scenarios/crossroads/crossroads.sumocfg", "--checkpoint", str(random_sumo_checkpoint),
               "--out", str(out), "--duration", "24", "--samples", "3", "--quiet", "--workers", "1",
               "--save", level, "--save-every", "2"])
    assert rc == 0
    m = json.loads((out / "metrics.json").read_text())
    assert json.loads((out / "config.json").read_text())["save"] == level
    preds = pd.read_parquet(out / "predictions.parquet")
    made = m["counts"]["predictions_made"]
    assert made > 0 and (len(preds) == 0 if level == "none" else 0 < len(preds) < T * made)
    (out / "report.html").unlink()
    assert main(["report", str(out)]) == 0
    html = (out / "report.html").read_text()
    assert ("kept no prediction rows" in html) == (level == "none")
    assert ("one tick in 2" in html) == (level != "none")
    assert len(pd.read_parquet(out / "tracks.parquet")) > 0


@pytest.mark.sumo
def test_a_real_compact_run_reads_back_as_its_mean_run(tmp_path, random_sumo_checkpoint, monkeypatch):
    """The same SUMO run (scenario, seed, checkpoint) kept as ``mean`` and as ``compact`` (the
    default): the same tracks, and the compact rows read back with the mean run's truth exactly
    and its baseline within 2 mm; the report of the compact folder has the histogram and the map."""
    from pathlib import Path

    from sfem_sumo.cli import main
    from sfem_sumo.report.inputs import load_run

    monkeypatch.chdir(Path(__file__).resolve().parents[1])
    args = ["run", "sumo_scenarios/crossroads/crossroads.sumocfg", "--checkpoint", str(random_sumo_checkpoint),
            "--duration", "30", "--samples", "2", "--quiet", "--workers", "1"]
    assert main([*args, "--out", str(tmp_path / "mean"), "--save", "mean"]) == 0
    assert main([*args, "--out", str(tmp_path / "compact")]) == 0  # the default level
    assert json.loads((tmp_path / "compact" / "config.json").read_text())["save"] == "compact"
    pd.testing.assert_frame_equal(pd.read_parquet(tmp_path / "compact" / "tracks.parquet"),
                                  pd.read_parquet(tmp_path / "mean" / "tracks.parquet"))
    got, _ = _same_rows(tmp_path / "compact", tmp_path / "mean")
    m = json.loads((tmp_path / "compact" / "metrics.json").read_text())
    assert got["true_x"].notna().sum() == T * m["counts"]["scored"] > 0
    compact, mean = load_run(tmp_path / "compact"), load_run(tmp_path / "mean")
    assert not [n for n in compact.notes if "predictions" in n or "tracks" in n]
    assert len(compact.final) == len(mean.final) > 0 and len(compact.selected) == len(mean.selected) > 0
    np.testing.assert_allclose(compact.final["err_cv"], mean.final["err_cv"], atol=4e-3)
    np.testing.assert_allclose(compact.final["err_model"], mean.final["err_model"], atol=np.sqrt(2) * 0.5 / PRED_GRID + 1e-4)


@pytest.mark.parametrize("save", [SavePolicy("none"), SavePolicy("mean", 3), SavePolicy("full", 2),
                                  SavePolicy("compact"), SavePolicy("compact", 2)])
def test_recover_after_kill_from_each_level(tmp_path, save):
    """A run killed after its commits (pending predictions included) is completed by recover():
    nothing reported damaged, the prediction rows those of the kept ticks, the tracks all there."""
    from sfem_sumo.run_folder import STATUS_RECOVERED, recover

    writer = RunWriter(tmp_path, save=save)
    loop = ClosedLoop(FakePredictor(), writer)
    snaps = scripted_snapshots()[:33]
    for n, s in enumerate(snaps, start=1):
        loop.process(s)
        if n % 5 == 0:
            writer.commit({"status": "running", "counts": loop.scorer.counts(), "ticks": list(loop.ticks)},
                          loop.scorer.pending)
    writer.wait()  # then "kill -9": the ticks after the last commit are lost
    (tmp_path / "metrics.json").write_text("{}")
    doc = recover(tmp_path)
    assert doc["status"] == STATUS_RECOVERED and "recovery" not in doc
    preds = pd.read_parquet(tmp_path / "predictions.parquet")
    assert list(preds.columns) == [n for n, _ in save.prediction_fields()]
    if save.level == "none":
        assert len(preds) == 0
    else:
        made = doc["counts"]["predictions_made"]
        assert 0 < len(preds) and len(preds) % T == 0
        assert len(preds) == T * made if save.every == 1 else len(preds) < T * made
        # the truth read back (stored, or rebuilt from the recovered tracks): the scored predictions'
        # of the kept ticks, none for the pending ones the kill left unscored
        with_truth = int(PredictionRows(tmp_path).read(["true_x"])["true_x"].notna().sum())
        assert 0 < with_truth <= T * doc["counts"]["scored"] and with_truth % T == 0
        if save.every == 1:
            assert with_truth == T * doc["counts"]["scored"]
    assert len(pd.read_parquet(tmp_path / "tracks.parquet")) == sum(len(s) for s in snaps[:30])
