"""The run folder: parts readable at any stop, counts equal rows, recovery after kill -9, signals."""

from __future__ import annotations

import json
import os
import signal
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from fakes import FakePredictor, FakeSim, scripted_snapshots

from sfem_sumo.closed_loop import ClosedLoop, RunConfig, run_closed_loop
from sfem_sumo.errors import DiskFull, Terminated, UserError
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
from sfem_sumo.run_schema import SavePolicy
from sfem_sumo.run_tables import PredictionRows

T = 12


def _rows_of(counts: dict) -> int:
    return T * (counts["scored"] + counts["unscored"])


def _commit_state(loop: ClosedLoop) -> dict:
    return {"status": "running", "counts": loop.scorer.counts(), "ticks": list(loop.ticks)}


def _killed_run(out: Path, stop_after: int, every: int = 5, save: SavePolicy | None = None) -> tuple[ClosedLoop, RunWriter]:
    """Ticks processed and committed as run_closed_loop does, then dropped as kill -9 would."""
    writer = RunWriter(out, save=save)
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
    (signal.SIGHUP, Terminated, "interrupted (SIGHUP)"),
    (signal.SIGQUIT, Terminated, "interrupted (SIGQUIT)"),
])
def test_signal_stops_after_the_tick_with_consistent_files(tmp_path, signum, exc, status):
    cfg = _cfg(tmp_path, commit_ticks=7)
    sim = WatchingSim(scripted_snapshots(), Path(cfg.out), signal_at=30, signum=signum)
    with pytest.raises(exc):
        run_closed_loop(cfg, simulator=sim, predictor=FakePredictor())
    m = json.loads((Path(cfg.out) / "metrics.json").read_text())
    assert m["status"] == status and len(m["ticks"]) == 31  # the tick in progress was finished
    preds = PredictionRows(Path(cfg.out)).read()  # compact (the default): the truth rebuilt from the tracks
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


def test_a_full_disk_in_any_write_is_disk_full_and_leaves_no_temporary(tmp_path):
    import errno

    from sfem_sumo import io

    def full(fh):
        fh.write(b"half")
        raise OSError(errno.ENOSPC, "No space left on device")

    (tmp_path / "keep.txt").write_text("old")
    with pytest.raises(DiskFull, match=rf"{tmp_path}: disk full while writing keep.txt \(.* free\)"):
        io.atomic_write(tmp_path / "keep.txt", full)
    assert [p.name for p in tmp_path.iterdir()] == ["keep.txt"] and (tmp_path / "keep.txt").read_text() == "old"
    with pytest.raises(UserError, match="cannot write"):
        io.write_json(tmp_path / "missing" / "x.json", {})
    assert Terminated(signal.SIGHUP).exit_code == 129 and Terminated().exit_code == 143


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


def _finished_run(out: Path, stop=None, monkeypatch=None) -> dict:
    """A run of the scripted ticks closed as run_closed_loop closes it; ``stop(monkeypatch)``
    patches a finishing step to raise, and the close is expected to raise."""
    writer = RunWriter(out)
    loop = ClosedLoop(FakePredictor(), writer)
    for i, s in enumerate(scripted_snapshots(), start=1):
        loop.process(s)
        if i % 5 == 0:
            writer.commit(_commit_state(loop), loop.scorer.pending)
    loop.finish()
    final = {"status": "completed", "counts": loop.scorer.counts(), "ticks": list(loop.ticks)}
    if stop is None:
        writer.close(final, metrics_path=out / "metrics.json")
        assert writer.finished
        return final
    with monkeypatch.context() as m:
        error = stop(m)
        with pytest.raises(error):
            writer.close(final, metrics_path=out / "metrics.json")
    assert not writer.finished
    return final


def _raise_in(target: str, error=KeyboardInterrupt, when=lambda *a, **k: True):
    """A patch that makes ``run_folder.<target>`` raise ``error`` (after a half-written merged file,
    for ``_merge_files``) when ``when(*args)`` holds; returns the exception type to expect."""
    import sfem_sumo.run_folder as rf

    real = getattr(rf, target)

    def patch(m):
        def stopping(*a, **k):
            if not when(*a, **k):
                return real(*a, **k)
            if target == "_merge_files":
                Path(a[1]).write_bytes(b"PAR1 half")
            raise error() if isinstance(error, type) else error
        m.setattr(rf, target, stopping)
        return error if isinstance(error, type) else DiskFull  # a full disk is said as one
    return patch


def _full_disk():
    import errno

    return OSError(errno.ENOSPC, "No space left on device")


#: every step of a finish (RunWriter.close) or a recovery where a stop can land
FINISH_STOPS = {
    "merging predictions": _raise_in("_merge_files", when=lambda src, dest, *a: "predictions" in dest.name),
    "merging tracks": _raise_in("_merge_files", when=lambda src, dest, *a: "tracks" in dest.name),
    "after the swap, before metrics.json": _raise_in("write_json"),
    "before the parts are discarded": _raise_in("discard_parked"),
    "a full disk while merging": _raise_in("_merge_files", error=_full_disk()),
}


def _tables_equal(a: Path, b: Path) -> None:
    for table in ("predictions.parquet", "tracks.parquet"):
        assert (a / table).is_file()
        assert pd.read_parquet(a / table).equals(pd.read_parquet(b / table)), table


@pytest.mark.parametrize("stop", FINISH_STOPS, ids=list(FINISH_STOPS))
def test_a_stop_at_any_finishing_step_leaves_a_folder_recover_completes(tmp_path, monkeypatch, stop):
    """A second Ctrl-C, kill -9 or a full disk while a finished run merges its parts: the final
    state was committed with the last part and nothing is removed before its replacement is in
    place, so :func:`recover` completes the folder with every row and the run's own status; and
    metrics.json never says ``completed`` while the merged files are not there. (Before
    2026-12-20 the states were deleted before the merge; before 2026-12-22 metrics.json said
    ``completed`` during the merge.)"""
    final = _finished_run(tmp_path / "full")
    _finished_run(tmp_path / "stopped", FINISH_STOPS[stop], monkeypatch)
    shown = json.loads((tmp_path / "stopped" / "metrics.json").read_text())
    if shown["status"] == "completed":  # only once both merged files are in place
        assert all((tmp_path / "stopped" / t).is_file() for t in ("predictions.parquet", "tracks.parquet"))
    if "full disk" in stop:
        assert "disk full" in shown["status"] and "sfem-sumo report" in shown["status"]
    doc = recover(tmp_path / "stopped")
    assert doc["status"] == "completed" and doc["counts"] == final["counts"]
    _tables_equal(tmp_path / "stopped", tmp_path / "full")
    assert sorted(p.name for p in (tmp_path / "stopped").iterdir()) == ["metrics.json", "predictions.parquet",
                                                                        "tracks.parquet"]


def _listing(folder: Path) -> dict[str, bytes]:
    return {str(p.relative_to(folder)): p.read_bytes() for p in sorted(folder.rglob("*")) if p.is_file()}


@pytest.mark.parametrize("stop", FINISH_STOPS, ids=list(FINISH_STOPS))
def test_a_recovery_stopped_at_any_step_can_be_completed_later(tmp_path, monkeypatch, stop):
    """A folder that ``report`` could complete before a failed ``report`` can still be completed after
    it, with the same rows: a stop (a signal, a full disk) inside :func:`recover` removes nothing
    that the next recovery needs."""
    _killed_run(tmp_path / "once", stop_after=33)
    _killed_run(tmp_path / "twice", stop_after=33)
    for d in ("once", "twice"):
        (tmp_path / d / "metrics.json").write_text("{}")
    want = recover(tmp_path / "once")
    before = _listing(tmp_path / "twice")
    with monkeypatch.context() as m:
        error = FINISH_STOPS[stop](m)
        with pytest.raises(error) as raised:
            recover(tmp_path / "twice")
    if "full disk" in stop:  # one line: the folder, the space free and needed, what to run; nothing removed
        assert isinstance(raised.value, DiskFull) and "sfem-sumo report" in str(raised.value)
        assert _listing(tmp_path / "twice") == before
    got = recover(tmp_path / "twice")
    assert (got["status"], got["counts"], len(got["ticks"])) == (want["status"], want["counts"], len(want["ticks"]))
    _tables_equal(tmp_path / "twice", tmp_path / "once")


@pytest.mark.parametrize("level", ["mean", "compact"])
@pytest.mark.parametrize("table", ["predictions.parquet", "tracks.parquet"])
def test_a_damaged_part_is_named_set_aside_and_the_rest_recovered(tmp_path, table, level):
    """``truncate -s 50%`` on a committed part after kill -9: recover names it in the status and in
    ``recovery``, moves it to ``damaged/``, and recovers every other row; the counts are those of the
    rows kept (for ``compact``, whose truth comes from the tracks, a damaged tracks part also takes
    the truth of the predictions whose future it held). (Before 2026-12-22: an ArrowInvalid
    traceback, and the folder refused from then on.)"""
    import pyarrow.parquet as pq

    _killed_run(tmp_path, stop_after=33, save=SavePolicy(level))  # commits at 5, ..., 30
    name = "part-00005.parquet"  # ticks 21-25: predictions made final there
    part = tmp_path / table / name
    lost = pq.ParquetFile(part).metadata.num_rows
    rows_before = len(pd.read_parquet(tmp_path / table))
    os.truncate(part, part.stat().st_size // 2)
    doc = recover(tmp_path)
    assert f"{table}/{name}" in doc["status"] and "damaged" in doc["status"]
    (entry,) = doc["recovery"]["damaged"]
    assert entry["file"] == f"{table}/{name}" and entry["reason"]
    assert (tmp_path / "damaged" / table / name).is_file()  # set aside, not deleted
    got = pd.read_parquet(tmp_path / table)
    c = doc["counts"]
    truth = PredictionRows(tmp_path).read(["true_x"])["true_x"]  # stored (mean) or rebuilt (compact)
    assert len(truth) == T * c["predictions_made"] == _rows_of(c) and truth.notna().sum() == T * c["scored"] > 0
    if table == "predictions.parquet":
        assert doc["recovery"]["prediction_rows_lost"] == lost > 0
    else:
        assert len(got) == rows_before - lost == sum(len(s) for s in scripted_snapshots()[:30]) - lost
        assert doc["recovery"]["track_rows_lost"] == lost
    assert recover(tmp_path) == doc  # done: a second report leaves it as it is


def test_a_full_disk_during_the_run_says_so_and_report_completes_the_folder(tmp_path, monkeypatch):
    """ENOSPC at a commit: the run ends with DiskFull (one line naming the folder, the free space
    needed, what to run), metrics.json says so, no report.html over unmerged parts; after space is
    freed, recover completes the folder with every committed row."""
    import sfem_sumo.run_folder as rf

    cfg = _cfg(tmp_path, commit_ticks=4)
    out = Path(cfg.out)
    real = rf._write_parquet

    def filling(path, table):
        if Path(path).name == "part-00006.parquet":  # commits 1-5 written, then the disk is full
            raise rf._io.write_error(Path(path), _full_disk())
        return real(path, table)

    with monkeypatch.context() as m:
        m.setattr(rf, "_write_parquet", filling)
        with pytest.raises(DiskFull) as raised:
            run_closed_loop(cfg, simulator=FakeSim(scripted_snapshots()), predictor=FakePredictor())
    message = str(raised.value)
    assert str(out) in message and "free at least" in message and f"sfem-sumo report {out}" in message
    shown = json.loads((out / "metrics.json").read_text())
    assert shown["status"] == f"error: {message}"
    assert not (out / "report.html").exists()
    doc = recover(out)
    assert doc["status"] == "disk full (recovered by sfem-sumo report)"
    assert len(doc["ticks"]) == 20  # commits 1-5 of 4 ticks
    preds = pd.read_parquet(out / "predictions.parquet")
    assert len(preds) == T * doc["counts"]["predictions_made"] == _rows_of(doc["counts"])




# ----------------------------------------------------------------------------- one run per folder


def _holder(folder: Path, command: str = "run"):
    """Another process holding the folder's lock (as `sfem-sumo run` does) until it is killed."""
    import subprocess
    import sys

    code = ("import sys, time; from sfem_sumo.run_folder import prepare_out; "
            "lock = prepare_out(sys.argv[1], True, sys.argv[2]); print('locked', flush=True); time.sleep(120)")
    proc = subprocess.Popen([sys.executable, "-c", code, str(folder), command], stdout=subprocess.PIPE, text=True,
                            cwd=Path(__file__).resolve().parents[1])
    assert proc.stdout.readline().strip() == "locked"
    return proc


def test_a_folder_in_use_is_refused_naming_its_holder_force_included(tmp_path, capsys):
    from sfem_sumo.cli import main
    from sfem_sumo.run_folder import lock_folder

    out = tmp_path / "run"
    proc = _holder(out)
    try:
        for force in (False, True):
            with pytest.raises(UserError, match=rf"in use by process {proc.pid} \(sfem-sumo run\)"):
                prepare_out(out, force=force)
        with pytest.raises(UserError, match=f"process {proc.pid}"):
            lock_folder(out, "report")
        assert main(["report", str(out)]) == 2
        err = capsys.readouterr().err.strip().splitlines()
        assert len(err) == 1 and f"in use by process {proc.pid} (sfem-sumo run)" in err[0]
    finally:
        proc.kill()  # kill -9: the kernel releases the lock
        proc.wait()
    lock = prepare_out(out, force=True)
    assert lock.proves_ended  # the lock named a holder and was free
    assert (out / ".lock").read_text().strip() == f"process {os.getpid()} (sfem-sumo run)"
    lock.release()


def test_a_non_empty_folder_without_a_lock_is_still_refused_without_force(tmp_path):
    (tmp_path / "old.txt").write_text("x")
    with pytest.raises(UserError, match="not empty"):
        prepare_out(tmp_path, force=False)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["old.txt"]  # no lock file left in a folder it refused


# ----------------------------------------------------------------------------- the plugin's cadence


def test_the_plugin_warns_once_when_its_cadence_skips_ticks():
    """step() every 0.8 s: each call skips a tick, the history starts over, no agent is ever
    predicted; the plugin says so once instead of returning nothing forever in silence."""
    import warnings

    from sfem_sumo.plugin import SFEMPredictor

    class Reader:
        def __init__(self, snaps):
            self.snaps = iter(snaps)

        def observe(self):
            return next(self.snaps)

    every_other = scripted_snapshots()[::2]
    plugin = SFEMPredictor(Reader(every_other), FakePredictor())
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        sizes = [len(plugin.step()) for _ in range(20)]
    assert sizes == [0] * 20
    (w,) = [c for c in caught if issubclass(c.category, RuntimeWarning)]
    assert "called 2 ticks (0.8 s) after the last call" in str(w.message) and "every 0.4 s" in str(w.message)
    plugin = SFEMPredictor(Reader(scripted_snapshots()), FakePredictor())
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # every tick: no warning
        assert max(len(plugin.step()) for _ in range(20)) > 0
