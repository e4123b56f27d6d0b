"""The run folder: parts readable at any stop, counts equal rows, recovery after kill -9, signals."""

from __future__ import annotations

import json
import os
import signal
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from test_run_loop import FakePredictor, FakeSim, scripted_snapshots

from sfem_sumo.closed_loop import ClosedLoop, RunConfig, run_closed_loop
from sfem_sumo.errors import Terminated, UserError
from sfem_sumo.run_folder import (
    STATUS_RECOVERED,
    RunWriter,
    StopSignals,
    merge_parts,
    prepare_out,
    recover,
    write_json,
    write_text,
)

T = 12


def _rows_of(counts: dict) -> int:
    return T * (counts["scored"] + counts["unscored"])


def _commit_state(loop: ClosedLoop) -> dict:
    return {"status": "running", "counts": loop.scorer.counts(), "ticks": list(loop.ticks)}


def _killed_run(out: Path, stop_after: int, every: int = 5) -> tuple[ClosedLoop, RunWriter]:
    """Ticks processed and committed as run_closed_loop does, then dropped as kill -9 would."""
    writer = RunWriter(out)
    loop = ClosedLoop(FakePredictor(), writer)
    for i, s in enumerate(scripted_snapshots()[:stop_after], start=1):
        loop.process(s)
        if i % every == 0:
            writer.commit(_commit_state(loop), loop.scorer.pending)
    writer.wait()  # the last commit landed (it is written on a helper thread) before the "kill"
    return loop, writer  # never closed: buffered rows since the last commit are lost


def test_parts_are_readable_and_match_their_commit_after_kill(tmp_path):
    _killed_run(tmp_path, stop_after=33)  # commits at 5, 10, ..., 30
    preds = pd.read_parquet(tmp_path / "predictions.parquet")  # a folder of parts
    tracks = pd.read_parquet(tmp_path / "tracks.parquet")
    state = json.loads((tmp_path / "predictions.parquet" / "_state-00006.json").read_text())
    assert state["commit"]["index"] == 6 and len(state["ticks"]) == 30
    assert len(preds) == state["commit"]["prediction_rows"] == _rows_of(state["counts"])
    assert len(tracks) == state["commit"]["track_rows"] == sum(len(s) for s in scripted_snapshots()[:30])
    assert not list((tmp_path / "predictions.parquet").glob("_state-00005.json"))  # older side files gone


def test_recover_keeps_every_prediction_of_the_committed_ticks(tmp_path):
    loop, _ = _killed_run(tmp_path / "killed", stop_after=33)
    (tmp_path / "killed" / "metrics.json").write_text("{}")
    doc = recover(tmp_path / "killed")
    assert doc["status"] == STATUS_RECOVERED
    c = doc["counts"]
    preds = pd.read_parquet(tmp_path / "killed" / "predictions.parquet")
    assert (tmp_path / "killed" / "predictions.parquet").is_file()  # merged into one file
    assert len(preds) == T * c["predictions_made"] == _rows_of(c) and c["pending"] == 0
    assert preds["true_x"].notna().sum() == T * c["scored"]

    # the same ticks run to the end: every prediction made at the 30 committed ticks is there
    full = RunWriter(tmp_path / "full")
    ref = ClosedLoop(FakePredictor(), full)
    for s in scripted_snapshots():
        ref.process(s)
    ref.finish()
    full.close()
    want = pd.read_parquet(tmp_path / "full" / "predictions.parquet")
    last = scripted_snapshots()[29].time
    want = want[want["time"] <= last + 1e-9]
    key = ["time", "track_id", "step"]
    got, want = preds.sort_values(key).reset_index(drop=True), want.sort_values(key).reset_index(drop=True)
    assert got[key].equals(want[key])
    assert np.allclose(got["pred_x"], want["pred_x"])
    scored = got["true_x"].notna()
    assert np.allclose(got.loc[scored, "true_x"], want.loc[scored, "true_x"])  # scored: the true future
    assert recover(tmp_path / "killed") == json.loads((tmp_path / "killed" / "metrics.json").read_text())


def test_recover_drops_a_half_written_commit(tmp_path):
    _killed_run(tmp_path, stop_after=29)  # last commit at tick 25
    preds, tracks = tmp_path / "predictions.parquet", tmp_path / "tracks.parquet"
    # kill -9 during commit 6: its tracks part is in place, its predictions part half written
    (tracks / "part-00006.parquet").write_bytes((tracks / "part-00005.parquet").read_bytes())
    (preds / ".part-00006.parquet.tmp").write_bytes(b"PAR1 half")
    doc = recover(tmp_path)
    assert len(doc["ticks"]) == 25
    assert len(pd.read_parquet(tmp_path / "tracks.parquet")) == sum(len(s) for s in scripted_snapshots()[:25])


def test_recover_repairs_a_half_merge_and_refuses_non_run_folders(tmp_path):
    _killed_run(tmp_path, stop_after=10)
    preds = tmp_path / "predictions.parquet"
    os.replace(preds, tmp_path / ".predictions.parquet.parts")  # stopped between the two renames
    recover(tmp_path)
    assert preds.is_file()
    (tmp_path / "x").mkdir()
    with pytest.raises(UserError, match="not a run folder"):
        recover(tmp_path / "x")
    with pytest.raises(UserError, match="no such run folder"):
        recover(tmp_path / "missing")


def test_a_failed_background_commit_is_raised_by_the_next_call(tmp_path):
    w = RunWriter(tmp_path)
    w.add_tracks(scripted_snapshots()[0])
    (tmp_path / "predictions.parquet").write_text("in the way")  # the parts folder cannot be made
    w.commit({"status": "running"}, metrics_path=tmp_path / "metrics.json")
    with pytest.raises(UserError, match="cannot write"):
        w.wait()
    assert not (tmp_path / "metrics.json").exists()  # no state without its parts
    w.wait()  # the error is raised once


def test_merge_parts_streams_into_one_file(tmp_path):
    w = RunWriter(tmp_path)
    for s in scripted_snapshots()[:7]:
        w.add_tracks(s)
        w.commit()
    w.wait()  # the last commit is written on the writer's thread
    assert merge_parts(w.tracks.folder, flush_rows=3) == sum(len(s) for s in scripted_snapshots()[:7])
    assert w.tracks.folder.is_file()


def _cfg(tmp_path, **kw) -> RunConfig:
    out = tmp_path / "run"
    prepare_out(out, force=False)
    return RunConfig(scenario=str(tmp_path / "none.sumocfg"), checkpoint="fake", out=str(out), quiet=True, **kw)


class WatchingSim(FakeSim):
    """Reads the run folder while the run goes, as a user would in another window."""

    def __init__(self, snaps, out: Path, signal_at: int | None = None, signum=signal.SIGTERM):
        super().__init__(snaps)
        self.out, self.signal_at, self.signum, self.seen = out, signal_at, signum, []

    def step(self):
        m = self.out / "metrics.json"
        if m.is_file():
            doc = json.loads(m.read_text())
            # parts are written on the writer's thread, a commit's part before its metrics.json:
            # parts 1..k of the commit metrics.json names hold exactly the rows it counts
            k = doc["commit"]["index"]
            parts = sorted((self.out / "predictions.parquet").glob("part-*.parquet"))[:k]
            rows = sum(len(pd.read_parquet(p)) for p in parts)
            self.seen.append((doc["status"], rows, _rows_of(doc["counts"])))
        if self.signal_at is not None and self.i + 1 == self.signal_at:
            os.kill(os.getpid(), self.signum)  # arrives during this tick; the run stops after it
        return super().step()


def test_metrics_refreshed_while_running_and_equal_to_the_files(tmp_path):
    cfg = _cfg(tmp_path, commit_ticks=4)
    sim = WatchingSim(scripted_snapshots(), Path(cfg.out))
    doc = run_closed_loop(cfg, simulator=sim, predictor=FakePredictor())
    assert doc["status"] == "completed" and len(sim.seen) > 10
    assert all(status == "running" and rows == counted for status, rows, counted in sim.seen)
    assert len(pd.read_parquet(Path(cfg.out) / "predictions.parquet")) == _rows_of(doc["counts"])


@pytest.mark.parametrize("signum, exc, status", [
    (signal.SIGTERM, Terminated, "interrupted (SIGTERM)"),
    (signal.SIGINT, KeyboardInterrupt, "interrupted"),
])
def test_signal_stops_after_the_tick_with_consistent_files(tmp_path, signum, exc, status):
    cfg = _cfg(tmp_path, commit_ticks=7)
    sim = WatchingSim(scripted_snapshots(), Path(cfg.out), signal_at=30, signum=signum)
    with pytest.raises(exc):
        run_closed_loop(cfg, simulator=sim, predictor=FakePredictor())
    m = json.loads((Path(cfg.out) / "metrics.json").read_text())
    assert m["status"] == status and len(m["ticks"]) == 31  # the tick in progress was finished
    preds = pd.read_parquet(Path(cfg.out) / "predictions.parquet")
    assert len(preds) == T * m["counts"]["predictions_made"] == _rows_of(m["counts"])
    assert preds["true_x"].notna().sum() == T * m["counts"]["scored"]
    assert signal.getsignal(signal.SIGTERM) is not None  # handlers restored (not ours)


def test_second_signal_stops_at_once():
    with StopSignals() as stop:
        os.kill(os.getpid(), signal.SIGTERM)
        assert stop.requested == signal.SIGTERM
        with pytest.raises(Terminated):
            os.kill(os.getpid(), signal.SIGTERM)
        with pytest.raises(Terminated):
            stop.check()


def test_atomic_writes(tmp_path):
    write_json(tmp_path / "m.json", {"a": float("nan"), "b": [np.float64(np.inf), np.int64(3)]})
    assert json.loads((tmp_path / "m.json").read_text()) == {"a": None, "b": [None, 3]}
    assert [p.name for p in tmp_path.iterdir()] == ["m.json"]  # no temporary left
    with pytest.raises(UserError, match="cannot write"):
        write_text(tmp_path / "no" / "such" / "x.txt", "x")


def test_unwritable_out_is_a_user_error(tmp_path):
    blocker = tmp_path / "file"
    blocker.write_text("x")
    with pytest.raises(UserError, match="not a folder"):
        prepare_out(blocker, force=True)
    with pytest.raises(UserError, match="cannot write there"):
        prepare_out(blocker / "sub", force=False)


def test_recover_refuses_a_run_that_is_still_going(tmp_path):
    _killed_run(tmp_path, stop_after=12)
    state = tmp_path / "predictions.parquet" / "_state-00002.json"
    doc = json.loads(state.read_text())
    assert doc["commit"]["pid"] == os.getpid()
    doc["commit"]["pid"] = os.getppid()  # a live process: the run's, as far as recover can tell
    state.write_text(json.dumps(doc))
    with pytest.raises(UserError, match="still going"):
        recover(tmp_path)
    assert (tmp_path / "predictions.parquet").is_dir()  # untouched
    assert recover(tmp_path, force=True)["status"] == STATUS_RECOVERED


def test_string_columns_from_coded_blocks_read_back_as_the_strings():
    import pyarrow as pa

    from sfem_sumo.run_folder import Coded, _string_column

    parts = [Coded(np.array(["b", "a"], dtype=object), np.array([0, 0, 1, 0])),
             np.array(["c", "a"], dtype=object),  # a plain block
             Coded(np.array([7, "b"], dtype=object), np.array([1, 0]))]  # a label that is not a str
    col = _string_column(parts)
    assert pa.types.is_dictionary(col.type)
    assert col.cast(pa.string()).to_pylist() == ["b", "b", "a", "b", "c", "a", "b", "7"]
    assert _string_column([]).to_pylist() == []


@pytest.mark.parametrize("stop_in", ["predictions", "tracks"])
def test_a_stop_during_the_final_merge_leaves_a_folder_recover_completes(tmp_path, monkeypatch, stop_in):
    """A second Ctrl-C (or kill -9) while a finished run merges its parts: the final state was
    committed with the last part, so :func:`recover` completes the folder with every row and the
    run's own status. (Before 2026-12-20 the states were deleted before the merge, and recover
    answered "stopped before its first commit".)"""
    import sfem_sumo.run_folder as rf

    def run(out, interrupt):
        writer = RunWriter(out)
        loop = ClosedLoop(FakePredictor(), writer)
        for i, s in enumerate(scripted_snapshots(), start=1):
            loop.process(s)
            if i % 5 == 0:
                writer.commit(_commit_state(loop), loop.scorer.pending)
        loop.finish()
        final = {"status": "completed", "counts": loop.scorer.counts(), "ticks": list(loop.ticks)}
        if interrupt:
            real = rf.merge_parts

            def stopping(path, *a, **k):
                path = Path(path)
                if path.name.startswith(stop_in):  # a second Ctrl-C while the merged file is half written
                    path.with_name(f".{path.name}.tmp").write_bytes(b"PAR1 half")
                    raise KeyboardInterrupt
                return real(path, *a, **k)

            monkeypatch.setattr(rf, "merge_parts", stopping)
            with pytest.raises(KeyboardInterrupt):
                writer.close(final, metrics_path=out / "metrics.json")
            monkeypatch.setattr(rf, "merge_parts", real)
        else:
            writer.close(final, metrics_path=out / "metrics.json")
        return final

    final = run(tmp_path / "full", interrupt=False)
    run(tmp_path / "stopped", interrupt=True)
    assert json.loads((tmp_path / "stopped" / "metrics.json").read_text())["status"] == "completed"
    doc = recover(tmp_path / "stopped")
    assert doc["status"] == "completed" and doc["counts"] == final["counts"]
    for table in ("predictions.parquet", "tracks.parquet"):
        assert (tmp_path / "stopped" / table).is_file()
        got, want = pd.read_parquet(tmp_path / "stopped" / table), pd.read_parquet(tmp_path / "full" / table)
        assert got.equals(want)
