"""Fault injection: real runs stopped by SIGINT, SIGTERM and SIGKILL at random (seeded) ticks, and
malformed inputs, each ending in a one-line error (exit 2) and never a traceback."""

from __future__ import annotations

import json
import signal
from pathlib import Path

import numpy as np
import pytest
from support.fault_injection import (
    ERROR_CASES,
    EXPECTED_STATUS,
    FaultConfig,
    check_stopped,
    damaged_part_run,
    disk_full_run,
    run_error_case,
    run_reference,
    second_run,
    start,
    stop_at_random_tick,
)

from sfem_sumo.cli import main

REPO = Path(__file__).resolve().parents[1]
CROSSROADS = REPO / "sumo_scenarios" / "crossroads"

pytestmark = [pytest.mark.sumo, pytest.mark.cli]


@pytest.fixture(scope="module")
def fault_setup(tmp_path_factory, random_sumo_checkpoint):
    from support.fault_injection import _context

    work = tmp_path_factory.mktemp("faults")
    # 120 s = 300 ticks: the signal (at most 5 commits = 15 ticks in, plus up to 0.05 s) lands while
    # the loop runs also on a quiet machine, where the loop runs at 100x real time or more
    cfg = FaultConfig(scenario=str(CROSSROADS / "crossroads.sumocfg"), duration=120.0, commit_ticks=3,
                      samples=2, checkpoint=str(random_sumo_checkpoint))
    ctx = _context()
    return cfg, work, ctx, run_reference(cfg, work / "reference", ctx)


@pytest.mark.parametrize("signum", [signal.SIGINT, signal.SIGTERM, signal.SIGHUP, signal.SIGQUIT, signal.SIGKILL],
                         ids=lambda s: signal.Signals(s).name)
def test_run_stopped_by_a_signal_at_a_random_tick_loses_nothing(fault_setup, signum):
    """Every terminating signal a user or the system sends ends like SIGTERM: the tick finished, the
    folder complete, exit 128+N; SIGKILL leaves parts that `sfem-sumo report` completes."""
    cfg, work, ctx, reference = fault_setup
    out = work / signal.Signals(signum).name
    proc = start(cfg, out, ctx)
    rng = np.random.default_rng(int(signum))  # seeded: the same ticks every time
    assert stop_at_random_tick(proc, out, signum, rng, max_commit=5, max_extra=0.05)
    proc.join(120)
    result = check_stopped(out, reference, signum, proc.exitcode)
    assert result.problems == []
    assert result.ticks_recorded >= 3 and result.predictions > 0 and result.lost_predictions == 0
    assert result.status == EXPECTED_STATUS[signum]


def test_a_damaged_part_after_kill_9_is_set_aside_and_the_rest_recovered(fault_setup):
    cfg, work, ctx, reference = fault_setup
    result = damaged_part_run(cfg, work / "damaged", reference, np.random.default_rng(7), ctx)
    assert result.problems == [] and result.lost_predictions == 0 and result.predictions > 0


def test_a_second_run_into_a_running_folder_is_refused_and_the_first_completes(fault_setup):
    cfg, work, ctx, reference = fault_setup
    result = second_run(cfg, work / "second", reference, ctx)
    assert result.problems == [] and result.lost_predictions == 0


def test_a_full_disk_stops_the_run_with_one_line_and_report_completes_it_elsewhere(fault_setup):
    cfg, work, ctx, reference = fault_setup
    result = disk_full_run(cfg, work / "disk_full", reference, ctx=ctx)
    if isinstance(result, str):
        pytest.skip(result)
    assert result.problems == [] and result.lost_predictions == 0 and result.predictions > 0


# ----------------------------------------------------------------------------- bad input


@pytest.mark.parametrize("case", ERROR_CASES, ids=[c.name for c in ERROR_CASES])
def test_bad_input_ends_in_one_line_error(tmp_path, random_sumo_checkpoint, case):
    rc, lines = run_error_case(case, tmp_path, random_sumo_checkpoint)
    text = "\n".join(lines)
    assert rc == 2, text
    assert "Traceback" not in text
    assert [line for line in lines if line.startswith("sfem-sumo: error:")] == lines[-1:], text
    assert case.expect in lines[-1]


def test_nothing_half_written_by_a_failed_sdd_convert(tmp_path, random_sumo_checkpoint):
    case = next(c for c in ERROR_CASES if c.name == "sdd convert: a NaN value")
    run_error_case(case, tmp_path, random_sumo_checkpoint)
    assert not (tmp_path / "out").exists() or not any((tmp_path / "out").iterdir())
    ok = next(c for c in ERROR_CASES if c.name == "sdd convert: OUT_DIR holds other files")
    run_error_case(ok, tmp_path / "again", random_sumo_checkpoint)
    assert sorted(p.name for p in (tmp_path / "again" / "out").iterdir()) == ["old.txt"]  # left as it was
    assert main(["sdd", "convert", str(tmp_path / "again" / "raw"), str(tmp_path / "new")]) == 0
    assert main(["sdd", "convert", str(tmp_path / "again" / "raw"), str(tmp_path / "new")]) == 0  # its own files


def test_failed_run_still_leaves_its_folder(tmp_path, random_sumo_checkpoint):
    case = next(c for c in ERROR_CASES if c.name.startswith("run: route to an unknown edge"))
    run_error_case(case, tmp_path, random_sumo_checkpoint)
    m = json.loads((tmp_path / "run" / "metrics.json").read_text())
    assert m["status"].startswith("error:") and "nowhere" in m["status"]


def test_corrupt_window_cache_is_rebuilt_with_a_warning(tmp_path, caplog):
    from support.fault_injection import _tiny_data

    from sfem_sumo.data.windows import load_windows

    data = _tiny_data(tmp_path)
    first = load_windows(data, cache_dir=tmp_path / "cache")
    (entry,) = (tmp_path / "cache" / "windows").glob("*.npz")
    entry.write_bytes(entry.read_bytes()[:100])  # a torn write
    again = load_windows(data, cache_dir=tmp_path / "cache")
    assert "corrupt" in caplog.text and np.array_equal(first.traj, again.traj)
    assert np.array_equal(load_windows(data, cache_dir=tmp_path / "cache").traj, first.traj)  # rebuilt entry


def test_evaluate_json_is_strict(tmp_path, random_sumo_checkpoint):
    from support.fault_injection import _tiny_data

    data = _tiny_data(tmp_path)
    out = tmp_path / "e.json"
    assert main(["evaluate", "--checkpoint", str(random_sumo_checkpoint), "--data", str(data), "--seeds", "1",
                 "--samples", "2", "--json", str(out), "--cache-dir", str(tmp_path / "cache")]) == 0
    json.loads(out.read_text(), parse_constant=lambda c: pytest.fail(f"{c} in strict JSON"))


def test_an_ssh_session_that_drops_ends_the_run_like_sigterm(tmp_path, random_sumo_checkpoint):
    """The run's terminal goes away (its pty master closed, as when an ssh session drops): the kernel
    sends SIGHUP and later writes to the terminal fail (EIO). The run ends like SIGTERM: the tick
    finished, the folder complete, exit 129; the progress bar and messages on the dead terminal do
    not stop it (before 2026-12-22: exit 129 at once, nothing kept since the last commit)."""
    import fcntl
    import os
    import subprocess
    import sys
    import termios
    import time

    import pandas as pd

    master, slave = os.openpty()
    out = tmp_path / "run"

    def controlling_tty():  # the child leads a new session whose terminal is the pty
        fcntl.ioctl(0, termios.TIOCSCTTY, 0)

    argv = [sys.executable, "-m", "sfem_sumo.cli", "run", str(CROSSROADS / "crossroads.sumocfg"), "--out", str(out),
            "--duration", "600", "--commit-ticks", "3", "--samples", "2", "--checkpoint", str(random_sumo_checkpoint)]
    proc = subprocess.Popen(argv, stdin=slave, stdout=slave, stderr=slave, start_new_session=True,
                            preexec_fn=controlling_tty, cwd=REPO)
    os.close(slave)
    deadline = time.monotonic() + 120
    try:
        while time.monotonic() < deadline and proc.poll() is None:
            try:
                os.read(master, 65536)  # keep the terminal drained while it lives
            except OSError:
                break
            m = out / "metrics.json"
            if m.is_file() and json.loads(m.read_text() or "{}").get("commit", {}).get("index", 0) >= 2:
                break
            time.sleep(0.05)
        os.close(master)  # the terminal hangs up
        rc = proc.wait(120)
    finally:
        if proc.poll() is None:
            proc.kill()
    m = json.loads((out / "metrics.json").read_text())
    assert rc == 129 and m["status"] == "interrupted (SIGHUP)", (rc, m["status"])
    preds = pd.read_parquet(out / "predictions.parquet")
    assert (out / "predictions.parquet").is_file() and (out / "report.html").is_file()
    assert len(preds) == 12 * m["counts"]["predictions_made"]


def test_generate_into_a_folder_in_use_is_refused_naming_the_holder(tmp_path, capsys):
    import subprocess
    import sys

    out = tmp_path / "gen"
    code = ("import sys, time; from pathlib import Path; from sfem_sumo.run_folder import lock_folder; "
            "Path(sys.argv[1]).mkdir(); lock = lock_folder(sys.argv[1], 'generate'); print('locked', flush=True); "
            "time.sleep(120)")
    holder = subprocess.Popen([sys.executable, "-c", code, str(out)], stdout=subprocess.PIPE, text=True, cwd=REPO)
    try:
        assert holder.stdout.readline().strip() == "locked"
        rc = main(["generate", str(CROSSROADS / "crossroads.sumocfg"), "--seeds", "0:1", "--out", str(out),
                   "--duration", "4", "--no-progress"])
        err = capsys.readouterr().err.strip().splitlines()
        assert rc == 2 and len(err) == 1 and f"in use by process {holder.pid} (sfem-sumo generate)" in err[0], err
        assert not list(out.glob("*.txt"))
    finally:
        holder.kill()
        holder.wait()
