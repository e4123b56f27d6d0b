"""The loop as a pipeline: snapshots through a pipe, serial == pipelined bit for bit, and faults.

The pipelined runs start the prediction process (``python -m sfem_sumo.pipeline.worker``), so
every test that runs one is marked ``cli``; the ones on ``sumo_scenarios/crossroads`` also ``sumo``.
"""

from __future__ import annotations

import dataclasses
import json
import os
import signal
import subprocess
import sys
import time
from multiprocessing import Pipe
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from fakes import FakePredictor, FakeSim, scripted_snapshots

from sfem_sumo.closed_loop import RunConfig, prepare_out, run_closed_loop
from sfem_sumo.pipeline import shipping
from sfem_sumo.run_tables import PredictionRows
from sfem_sumo.sim.road import RoadContext
from sfem_sumo.sim.snapshot import Snapshot

ROOT = Path(__file__).resolve().parents[1]
CROSSROADS = ROOT / "sumo_scenarios" / "crossroads" / "crossroads.sumocfg"
#: metrics.json keys (at any depth) that measure time or say how the run was made, not what it computed
TIMING = {"wall_seconds", "real_time_factor", "latency_ms", "cpu_ms", "stages_ms", "stages_ms_busiest", "workers",
          "control_latency_ticks", "pipeline", "loop_seconds", "cost_ms", "safety_ms", "safety_cpu_ms"}


def _untimed(obj):
    if isinstance(obj, dict):
        return {k: _untimed(v) for k, v in obj.items() if k not in TIMING}
    if isinstance(obj, list):
        return [_untimed(v) for v in obj]
    return obj


def _road(n: int) -> RoadContext:
    """A road context of ``n`` agents with every field filled with distinct values (whatever fields it has)."""
    rng = np.random.default_rng(n)
    empty = RoadContext.empty(n)
    return RoadContext(**{f.name: (rng.normal(size=getattr(empty, f.name).shape) * 10).astype(getattr(empty, f.name).dtype)
                          for f in dataclasses.fields(RoadContext)})


def test_a_snapshot_goes_through_the_pipe_whole_with_fields_it_does_not_know():
    """Every field arrives (road context included), arrays equal, dtypes kept, writable; a
    Snapshot subclass with a field added later travels the same (nothing lists the fields)."""
    Later = dataclasses.make_dataclass("Later", [("extra", np.ndarray, dataclasses.field(default=None))],
                                       bases=(Snapshot,), frozen=True)
    globals()["Later"] = Later  # picklable by name
    Later.__module__ = __name__
    base = scripted_snapshots(12)[11]
    n = len(base)
    snap = Later(**{f.name: getattr(base, f.name) for f in dataclasses.fields(Snapshot)} | {"road": _road(n)},
                 extra=np.arange(n * 4, dtype=np.int16).reshape(n, 2, 2))
    a, b = Pipe()
    shipping.send(a, "tick", snap, {"sumo": 1.5})
    kind, header, sizes, extra = b.recv()
    got = shipping.recv_payload(b, header, sizes)
    assert kind == "tick" and extra == {"sumo": 1.5} and type(got) is Later and len(sizes) >= 8
    for f in dataclasses.fields(snap):
        mine, theirs = getattr(snap, f.name), getattr(got, f.name)
        if isinstance(mine, np.ndarray):
            assert theirs.dtype == mine.dtype and theirs.shape == mine.shape and np.array_equal(theirs, mine), f.name
            if mine.dtype != object:
                assert theirs.flags.writeable, f.name
        elif isinstance(mine, RoadContext):
            for g in dataclasses.fields(mine):
                assert np.array_equal(getattr(theirs, g.name), getattr(mine, g.name), equal_nan=True), g.name
        else:
            assert theirs == mine, f.name


def _cfg(tmp_path: Path, name: str, **kw) -> RunConfig:
    out = tmp_path / name
    prepare_out(out, force=False)
    return RunConfig(scenario=str(tmp_path / "none.sumocfg"), checkpoint="fake", out=str(out), quiet=True, **kw)


def _same_folder(a: Path, b: Path, tables=("predictions.parquet", "tracks.parquet")) -> None:
    """The two run folders hold the same rows and the same metrics (timing apart)."""
    for name in tables:
        x, y = pd.read_parquet(a / name), pd.read_parquet(b / name)
        pd.testing.assert_frame_equal(x, y, check_exact=True)
    ma, mb = (json.loads((f / "metrics.json").read_text()) for f in (a, b))
    assert ma["workers"] == 1 and mb["workers"] == 2
    ua, ub = _untimed(ma), _untimed(mb)
    assert set(ua) == set(ub)
    for key in ua:
        assert ua[key] == ub[key], key


@pytest.mark.cli
def test_pipelined_run_equals_the_serial_one_on_fakes(tmp_path):
    docs = {}
    for workers in (1, 2):
        cfg = _cfg(tmp_path, f"w{workers}", commit_ticks=7, workers=workers)
        docs[workers] = run_closed_loop(cfg, simulator=FakeSim(scripted_snapshots()), predictor=FakePredictor())
    assert docs[1]["status"] == docs[2]["status"] == "completed" and docs[2]["counts"]["scored"] >= 30
    _same_folder(tmp_path / "w1", tmp_path / "w2")


class FailingPredictor(FakePredictor):
    """Raises in its 20th prediction (in whichever process predicts)."""

    def __init__(self):
        self.calls = 0

    def predict(self, hist, cls, road=None):
        self.calls += 1
        if self.calls == 20:
            raise ValueError("broken model")
        return super().predict(hist, cls, road=road)


@pytest.mark.cli
def test_an_error_in_the_prediction_process_ends_the_run_as_the_serial_loop_does(tmp_path):
    """The worker's exception is raised in the parent (same type and text), and the folder is
    finished the same way: every tick before the failing one, nothing after it."""
    for workers in (1, 2):
        cfg = _cfg(tmp_path, f"w{workers}", commit_ticks=5, workers=workers)
        with pytest.raises(ValueError, match="broken model"):
            run_closed_loop(cfg, simulator=FakeSim(scripted_snapshots()), predictor=FailingPredictor())
    m1, m2 = (json.loads((tmp_path / f"w{w}" / "metrics.json").read_text()) for w in (1, 2))
    assert m1["status"] == m2["status"] == "error: ValueError: broken model"
    assert len(m1["ticks"]) == len(m2["ticks"]) == 19
    _same_folder(tmp_path / "w1", tmp_path / "w2")


@dataclasses.dataclass(frozen=True)
class TickEcho:
    """A plugin whose tick observer's feedback is the tick it saw, and whose simulator side
    records (the tick SUMO last stepped, the tick of the feedback) as it acts."""

    acts: bool = True

    def sumo_args(self, out):
        return ()

    def warm_up(self):
        pass

    def tick_observer(self):
        return EchoObserver()

    def sim_observer(self, sim):
        return FeedbackRecorder(sim)


class EchoObserver:
    def on_tick(self, snap, hist, slot, done):
        self.tick = int(snap.tick)
        return {}

    def feedback(self):
        return self.tick

    def finish(self):
        pass

    def metrics(self):
        return {}

    def tables(self):
        return {}


class FeedbackRecorder:
    def __init__(self, sim):
        self.sim, self.seen = sim, []

    def on_snapshot(self, snap):
        pass

    def on_feedback(self, feedback):
        self.seen.append((self.sim.i, feedback))  # FakeSim.i: the tick just stepped

    def metrics(self):
        return {"echo": {"seen": self.seen}}

    def finish(self, out, doc):
        pass


@pytest.mark.cli
@pytest.mark.parametrize("workers", [1, 2])
def test_feedback_reaches_sumo_at_once_serial_and_exactly_one_tick_later_pipelined(tmp_path, workers):
    """With one process SUMO acts on a tick's feedback before the next step; with two, on the
    feedback of the tick before the one just stepped, at every tick (not as the timing falls)."""
    snaps = scripted_snapshots()
    cfg = _cfg(tmp_path, "echo", workers=workers)
    doc = run_closed_loop(cfg, simulator=FakeSim(snaps), predictor=FakePredictor(), plugins=(TickEcho(),))
    seen = [tuple(x) for x in doc["echo"]["seen"]]
    n = len(snaps)
    assert [fb for _, fb in seen] == list(range(n))  # every tick's feedback, once, in order
    if workers == 1:
        assert seen == [(k, k) for k in range(n)] and doc["control_latency_ticks"] == 0
    else:  # the last one after the loop, when SUMO steps no more
        assert seen == [(k + 1, k) for k in range(n - 1)] + [(n - 1, n - 1)] and doc["control_latency_ticks"] == 1


# ============================================================================ on SUMO


def _run_cli(out: Path, *extra: str, duration: float = 30.0) -> subprocess.Popen:
    """``sfem-sumo run`` on crossroads in a new session (its own process group, like a terminal job)."""
    cmd = [sys.executable, "-m", "sfem_sumo.cli", "run", str(CROSSROADS), "--out", str(out), "--duration",
           str(duration), "--samples", "4", "--seed", "0", "--quiet", "--commit-ticks", "5", *extra]
    return subprocess.Popen(cmd, cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            start_new_session=True)


def _children(pid: int) -> list[int]:
    try:
        return [int(c) for c in Path(f"/proc/{pid}/task/{pid}/children").read_text().split()]
    except OSError:
        return []


def _alive(pid: int) -> bool:
    try:
        stat = Path(f"/proc/{pid}/stat").read_text()
    except OSError:
        return False
    return stat.rsplit(")", 1)[1].split()[0] != "Z"


def _wait_for_commit(out: Path, proc: subprocess.Popen, index: int = 3, timeout: float = 120.0) -> None:
    t0 = time.monotonic()
    while time.monotonic() - t0 < timeout:
        try:
            doc = json.loads((out / "metrics.json").read_text())
            if doc.get("commit", {}).get("index", 0) >= index:
                return
        except (OSError, ValueError):
            pass
        assert proc.poll() is None, proc.communicate()
        time.sleep(0.05)
    raise AssertionError("no commit in time")


def _worker_of(proc: subprocess.Popen) -> int:
    kids = [c for c in _children(proc.pid) if "sfem_sumo.pipeline.worker" in Path(f"/proc/{c}/cmdline").read_text()]
    assert len(kids) == 1, kids
    return kids[0]


@pytest.mark.sumo
@pytest.mark.cli
def test_crossroads_pipelined_equals_serial_bit_for_bit_with_conflicts(tmp_path):
    """The shipped checkpoint on crossroads, seed 0, conflicts scored: the same predictions,
    tracks, conflict rows and metrics with one process and with two."""
    for workers in (1, 2):
        proc = _run_cli(tmp_path / f"w{workers}", "--workers", str(workers), "--conflicts", duration=40.0)
        _, err = proc.communicate(timeout=300)
        assert proc.returncode == 0, err
    _same_folder(tmp_path / "w1", tmp_path / "w2", ("predictions.parquet", "tracks.parquet", "conflict_rows.parquet"))


@pytest.fixture(scope="module")
def pipelined_faults(tmp_path_factory, random_sumo_checkpoint):
    """tests/test_faults.py's set-up with ``--workers 2``; the reference run is serial, so the
    checks also compare what the pipelined runs recorded with the serial run's."""
    from support.fault_injection import FaultConfig, _context, run_reference

    work = tmp_path_factory.mktemp("pipelined-faults")
    cfg = FaultConfig(scenario=str(CROSSROADS), duration=120.0, commit_ticks=3, samples=2,
                      checkpoint=str(random_sumo_checkpoint), workers=2)
    ctx = _context()
    return cfg, work, ctx, run_reference(dataclasses.replace(cfg, workers=1), work / "reference", ctx)


@pytest.mark.sumo
@pytest.mark.cli
@pytest.mark.parametrize("signum", [signal.SIGINT, signal.SIGTERM, signal.SIGHUP, signal.SIGQUIT, signal.SIGKILL],
                         ids=lambda s: signal.Signals(s).name)
def test_a_pipelined_run_stopped_by_a_signal_at_a_random_tick_loses_nothing(pipelined_faults, signum):
    """tests/test_faults.py's random-tick stops with the prediction side in a second process."""
    from support.fault_injection import EXPECTED_STATUS, check_stopped, start, stop_at_random_tick

    cfg, work, ctx, reference = pipelined_faults
    out = work / signal.Signals(signum).name
    proc = start(cfg, out, ctx)
    rng = np.random.default_rng(int(signum))
    assert stop_at_random_tick(proc, out, signum, rng, max_commit=5, max_extra=0.05)
    proc.join(120)
    result = check_stopped(out, reference, signum, proc.exitcode)
    assert result.problems == []
    assert result.ticks_recorded >= 3 and result.predictions > 0 and result.lost_predictions == 0
    assert result.status == EXPECTED_STATUS[signum]
    assert json.loads((out / "metrics.json").read_text())["workers"] == 2


@pytest.mark.sumo
@pytest.mark.cli
@pytest.mark.parametrize("workers", [1, 2])
@pytest.mark.parametrize("how", ["ctrl-c", "sigterm"])
def test_a_stop_by_signal_completes_the_folder_in_both_modes(tmp_path, workers, how):
    """Ctrl-C in the terminal (SIGINT to the whole process group, the worker included) or
    SIGTERM to the run: exit 130 / 143, the folder finished, counts equal rows, no process left."""
    out = tmp_path / "run"
    proc = _run_cli(out, "--workers", str(workers), duration=200.0)
    _wait_for_commit(out, proc)
    worker = _worker_of(proc) if workers == 2 else None
    if how == "ctrl-c":
        os.killpg(proc.pid, signal.SIGINT)
    else:
        proc.send_signal(signal.SIGTERM)
    _, err = proc.communicate(timeout=120)
    assert proc.returncode == (130 if how == "ctrl-c" else 143), err
    m = json.loads((out / "metrics.json").read_text())
    assert m["status"] == ("interrupted" if how == "ctrl-c" else "interrupted (SIGTERM)") and m["workers"] == workers
    preds = PredictionRows(out).read(["true_x"])  # compact (the default): the truth rebuilt from the tracks
    assert len(preds) == 12 * m["counts"]["predictions_made"] and preds["true_x"].notna().sum() == 12 * m["counts"]["scored"]
    assert len(pd.read_parquet(out / "tracks.parquet")) == sum(t["n_agents"] for t in m["ticks"])
    assert (out / "report.html").is_file()
    assert worker is None or not _alive(worker)


@pytest.mark.sumo
@pytest.mark.cli
@pytest.mark.parametrize("workers", [1, 2])
def test_kill_9_of_the_run_leaves_no_worker_and_report_completes_the_folder(tmp_path, workers):
    out = tmp_path / "run"
    proc = _run_cli(out, "--workers", str(workers), duration=200.0)
    _wait_for_commit(out, proc)
    worker = _worker_of(proc) if workers == 2 else None
    proc.kill()
    proc.communicate(timeout=60)
    if worker is not None:  # it sees its pipe close (or its parent change) and exits at once
        t0 = time.monotonic()
        while _alive(worker) and time.monotonic() - t0 < 5:
            time.sleep(0.05)
        assert not _alive(worker), "the prediction process outlived its parent"
    from sfem_sumo.cli import main

    assert main(["report", str(out)]) == 0
    m = json.loads((out / "metrics.json").read_text())
    assert m["status"].startswith("killed")
    preds = pd.read_parquet(out / "predictions.parquet")
    assert len(preds) == 12 * (m["counts"]["scored"] + m["counts"]["unscored"])
    assert (out / "report.html").is_file()


@pytest.mark.sumo
@pytest.mark.cli
def test_a_prediction_process_that_dies_ends_the_run_with_one_line(tmp_path):
    """kill -9 of the worker: exit 2, one line naming it, and a folder completed from its last
    commit (which `sfem-sumo report` then leaves as it is)."""
    out = tmp_path / "run"
    proc = _run_cli(out, "--workers", "2", duration=200.0)
    _wait_for_commit(out, proc)
    os.kill(_worker_of(proc), signal.SIGKILL)
    _, err = proc.communicate(timeout=120)
    assert proc.returncode == 2, err
    lines = [line for line in err.splitlines() if line.startswith("sfem-sumo:")]
    assert len(lines) == 1 and "prediction process" in lines[0] and "killed by SIGKILL" in lines[0], err
    assert "Traceback" not in err
    m = json.loads((out / "metrics.json").read_text())
    assert m["status"].startswith("error: the prediction process") and m["counts"]["predictions_made"] > 0
    preds = pd.read_parquet(out / "predictions.parquet")
    assert len(preds) == 12 * (m["counts"]["scored"] + m["counts"]["unscored"])
    assert (out / "report.html").is_file()
    from sfem_sumo.cli import main

    assert main(["report", str(out)]) == 0


@pytest.mark.parametrize("cores, load, want", [(2, 0.3, 2), (2, 1.0, 2), (2, 1.6, 1), (1, 0.0, 1), (16, 9.0, 2)])
def test_two_processes_by_default_only_where_a_second_core_is_free(monkeypatch, cores, load, want):
    from sfem_sumo.pipeline import engine

    monkeypatch.setattr(engine.os, "sched_getaffinity", lambda pid: set(range(cores)))
    monkeypatch.setattr(engine.os, "getloadavg", lambda: (load, load, load))
    assert engine.default_workers() == want


def test_the_loop_does_not_import_the_safety_layer():
    """Imports run one way: the loop's modules never import sfem_sumo.safety."""
    code = ("import sys, sfem_sumo.closed_loop, sfem_sumo.pipeline.engine, sfem_sumo.pipeline.worker; "
            "print(sorted(m for m in sys.modules if m.startswith('sfem_sumo.safety')))")
    out = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "[]"


def test_conflicts_without_the_safety_plugin_is_refused(tmp_path):
    with pytest.raises(ValueError, match="safety plugin"):
        run_closed_loop(_cfg(tmp_path, "c", conflicts=True), simulator=FakeSim(scripted_snapshots()), predictor=FakePredictor())


# ============================================================================ the safety layer as a plugin

from test_safety_sumo import crossing  # noqa: E402, F401 - the fixture: a careless car meets a walker


def _safety_run(scenario: Path, out: Path, control: str, workers: int) -> dict:
    from fakes import LinePredictor

    from sfem_sumo.safety.cli import run_one
    from sfem_sumo.safety.control import ControlConfig

    lock = prepare_out(out, True)
    cfg = RunConfig(scenario=str(scenario), checkpoint="-", out=str(out), samples=2, quiet=True, conflicts=True,
                    careless=1.0, control=ControlConfig(policy=control, threshold=0.5), safety_outputs=True,
                    workers=workers)
    try:
        run_one(cfg, predictor=LinePredictor())
    finally:
        lock.release()
    return json.loads((out / "metrics.json").read_text())


@pytest.mark.sumo
def test_a_safety_run_reports_sumo_collisions_in_its_own_report(crossing, tmp_path):  # noqa: F811
    """SUMO's collision and SSM outputs are read once SUMO has closed and before metrics.json and
    report.html are written (they used to be added to metrics.json after the report was written)."""
    m = _safety_run(crossing, tmp_path / "off", "none", workers=1)
    assert m["conflicts"]["collisions"]["intermodal"] >= 1 and "ssm" in m["conflicts"]
    html = (tmp_path / "off" / "report.html").read_text()
    assert "SUMO collisions: " in html and "SUMO SSM: " in html


@pytest.mark.sumo
@pytest.mark.cli
def test_control_with_two_processes_acts_one_tick_later_and_still_stops_the_car(crossing, tmp_path):  # noqa: F811
    m = _safety_run(crossing, tmp_path / "on", "stop", workers=2)
    assert m["workers"] == 2 and m["control_latency_ticks"] == 1 and m["pipeline"]["depth"] == 2
    c = m["conflicts"]
    assert c["control"]["policy"] == "stop" and c["control"]["slowdowns"] >= 1 and c["careless"]["careless"] == 1
    assert c["true_conflicts"]["per_kind"].get("vehicle-pedestrian", {"severe": 0})["severe"] == 0
    assert c["collisions"]["intermodal"] == 0
