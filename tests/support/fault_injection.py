"""Fault injection for ``sfem-sumo run``: stop real runs by SIGINT, SIGTERM, SIGHUP, SIGQUIT or
SIGKILL at random ticks, damage a committed part, fill the disk, start a second run into the same
folder, and check what they leave (used by ``tests/test_faults.py`` and ``tests/support/run_faults.py``;
test-only code, not part of the package).

Each run is a child process forked from the caller (the project is imported once, so a child
costs no interpreter start-up); it runs ``sfem-sumo run`` exactly as the command line does. The parent waits until the run folder's ``metrics.json`` reports a randomly chosen commit
(so the stop lands at a random tick), waits a random fraction of a second more, and sends the
signal. :func:`check_stopped` then verifies the folder against a completed reference run of the
same scenario and seed:

- the exit code (130 SIGINT, 143 SIGTERM, 129 SIGHUP, 131 SIGQUIT, killed by SIGKILL) and, after SIGKILL,
  ``sfem-sumo report RUN_DIR`` completing the folder;
- ``predictions.parquet`` and ``tracks.parquet`` readable by ``pandas.read_parquet``,
  ``metrics.json`` strict JSON, ``report.html`` present;
- counts equal rows: ``12 x predictions_made`` prediction rows, ``12 x scored`` rows with a
  truth, one track row per agent of each recorded tick;
- nothing lost of the recorded ticks: every prediction the reference made at those ticks is
  there with the same mean, the scored ones with the same truth, and the same track rows.
"""

from __future__ import annotations

import json
import multiprocessing
import os
import signal
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

HORIZON = 12
EXPECTED_EXIT = {signal.SIGINT: 130, signal.SIGTERM: 143, signal.SIGHUP: 129, signal.SIGQUIT: 131,
                 signal.SIGKILL: -signal.SIGKILL}
#: the status each stop leaves in metrics.json
EXPECTED_STATUS = {signal.SIGINT: "interrupted", signal.SIGTERM: "interrupted (SIGTERM)",
                   signal.SIGHUP: "interrupted (SIGHUP)", signal.SIGQUIT: "interrupted (SIGQUIT)",
                   signal.SIGKILL: "killed (recovered by sfem-sumo report)"}


@dataclass(frozen=True)
class FaultConfig:
    """One scenario to stop: ``sfem-sumo run SCENARIO --duration D --commit-ticks N ...``."""

    scenario: str = "sumo_scenarios/crossroads/crossroads.sumocfg"
    duration: float = 24.0
    commit_ticks: int = 5
    samples: int = 4
    seed: int = 0
    checkpoint: str | None = None
    workers: int | None = None  # run --workers (None: the command's default)

    def argv(self, out: Path) -> list[str]:
        args = ["run", self.scenario, "--out", str(out), "--duration", repr(self.duration), "--quiet",
                "--commit-ticks", str(self.commit_ticks), "--samples", str(self.samples), "--seed", str(self.seed)]
        args += ["--workers", str(self.workers)] if self.workers is not None else []
        return args + (["--checkpoint", self.checkpoint] if self.checkpoint else [])


@dataclass
class FaultResult:
    """What one stopped run left and what the check found (``problems`` empty: all fine)."""

    signal: str
    exit_code: int | None
    ticks_recorded: int
    predictions: int
    lost_predictions: int
    status: str
    problems: list[str] = field(default_factory=list)


def _child(argv: list[str], log: str) -> None:
    """Run the CLI in a child process, its output into ``log``."""
    signal.signal(signal.SIGINT, signal.default_int_handler)  # as in a fresh interpreter
    fd = os.open(log, os.O_WRONLY | os.O_CREAT | os.O_APPEND, 0o644)
    os.dup2(fd, 1)
    os.dup2(fd, 2)
    sys.stdout = open(1, "w", buffering=1, closefd=False)  # noqa: SIM115 - the caller's (pytest's) streams are not fds 1, 2
    sys.stderr = open(2, "w", buffering=1, closefd=False)  # noqa: SIM115
    from sfem_sumo.cli import main

    sys.exit(main(argv))


def _context():
    """``fork`` where there is one (the children start with everything imported), else
    ``forkserver`` with the project preloaded. A child runs one thread for torch (``--threads 1``),
    so no OpenMP pool is needed after the fork."""
    if "fork" in multiprocessing.get_all_start_methods():
        return multiprocessing.get_context("fork")
    ctx = multiprocessing.get_context("forkserver")
    ctx.set_forkserver_preload(["sfem_sumo.cli", "sfem_sumo.closed_loop", "sfem_sumo.predict", "sfem_sumo.report"])
    return ctx


def start(cfg: FaultConfig, out: Path, ctx=None, log: Path | None = None):
    """Start ``sfem-sumo run`` into ``out`` in a child process (its output into ``log``, default
    ``OUT.log``); returns the process."""
    ctx = ctx or _context()
    proc = ctx.Process(target=_child, args=(cfg.argv(out), str(log or str(out) + ".log")), daemon=True)
    proc.start()
    return proc


def _commit(out: Path) -> int:
    try:
        doc = json.loads((out / "metrics.json").read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return 0
    return int(doc.get("commit", {}).get("index", 0)) if doc.get("status") == "running" else 0


def stop_at_random_tick(proc, out: Path, signum: int, rng: np.random.Generator, max_commit: int,
                        timeout: float = 120.0, max_extra: float = 0.3, min_commit: int = 1) -> bool:
    """Wait for a random commit (min_commit..max_commit) plus up to ``max_extra`` seconds, then send ``signum``.

    Returns False when the run ended before the signal could be sent."""
    target = int(rng.integers(min_commit, max_commit + 1))
    extra = float(rng.uniform(0.0, max_extra))
    deadline = time.monotonic() + timeout
    while _commit(out) < target:
        if not proc.is_alive() or time.monotonic() > deadline:
            return False
        time.sleep(0.05)
    time.sleep(extra)
    if not proc.is_alive():
        return False
    os.kill(proc.pid, signum)
    return True


def _read(out: Path):
    import pandas as pd

    from sfem_sumo.run_tables import PredictionRows

    # the prediction rows with their truth whatever the run kept (compact, the default: rebuilt from the tracks)
    return PredictionRows(out).read(), pd.read_parquet(out / "tracks.parquet")


def _report(out: Path) -> tuple[int, str]:
    """``sfem-sumo report OUT`` in this process: exit code and stderr."""
    import contextlib
    import io

    from sfem_sumo.cli import main

    err = io.StringIO()
    with contextlib.redirect_stdout(io.StringIO()), contextlib.redirect_stderr(err):
        rc = main(["report", str(out)])
    return rc, err.getvalue()


def check_stopped(out: Path, reference: Path, signum: int | None, exit_code: int | None, *, name: str | None = None,
                  expected_exit: int | None = None, report: bool | None = None, may_lose=None) -> FaultResult:
    """Check a stopped run folder against the reference run (see the module docstring).

    ``signum``: the signal sent (``None``: none; then ``name`` and ``expected_exit`` say what was
    done and how the run should have ended); ``report``: run ``sfem-sumo report`` first (default:
    after SIGKILL); ``may_lose``: keys ``(time, track_id, step)`` of rows allowed to be missing
    (those of a part damaged on purpose)."""
    problems = []
    name = name or signal.Signals(signum).name
    expected_exit = EXPECTED_EXIT[signum] if expected_exit is None else expected_exit
    if exit_code != expected_exit:
        problems.append(f"exit code {exit_code}, expected {expected_exit}")
    if report if report is not None else signum == signal.SIGKILL:
        rc, err = _report(out)
        if rc != 0:
            problems.append(f"sfem-sumo report exited {rc}: {err.strip()}")
    try:
        m = json.loads((out / "metrics.json").read_text(encoding="utf-8"))
        preds, tracks = _read(out)
    except Exception as exc:  # noqa: BLE001 - any failure to read is what this check reports
        return FaultResult(name, exit_code, 0, 0, -1, "unreadable", problems + [f"unreadable: {exc}"])
    if not (out / "report.html").is_file():
        problems.append("no report.html")
    c = m.get("counts", {})
    ticks = m.get("ticks", [])
    if len(preds) != HORIZON * c.get("predictions_made", -1):
        problems.append(f"{len(preds)} prediction rows for {c.get('predictions_made')} predictions")
    if int(preds["true_x"].notna().sum()) != HORIZON * c.get("scored", -1):
        problems.append(f"{int(preds['true_x'].notna().sum())} scored rows for {c.get('scored')} scored")
    if len(tracks) != sum(t["n_agents"] for t in ticks):
        problems.append(f"{len(tracks)} track rows for {sum(t['n_agents'] for t in ticks)} agents in the ticks")
    lost = 0
    if ticks:
        t_last = ticks[-1]["time"] + 1e-6
        ref_p, ref_t = _read(reference)
        ref_p, ref_t = ref_p[ref_p["time"] <= t_last], ref_t[ref_t["time"] <= t_last]
        key = ["time", "track_id", "step"]
        ours = preds.set_index(key).sort_index()
        theirs = ref_p.set_index(key).sort_index()
        missing = theirs.index.difference(ours.index)
        if may_lose is not None:
            missing = missing.difference(may_lose)
        lost = int(len(missing) // HORIZON)
        extra = len(ours.index.difference(theirs.index))
        if lost or extra:
            problems.append(f"{lost} predictions of recorded ticks missing, {extra} rows not in the reference")
        else:
            theirs = theirs.loc[ours.index]  # the same rows (all of them, unless may_lose allowed some missing)
            if not np.allclose(ours["pred_x"], theirs["pred_x"]) or not np.allclose(ours["pred_y"], theirs["pred_y"]):
                problems.append("predicted means differ from the reference")
            scored = ours["true_x"].notna().to_numpy()
            if not np.allclose(ours["true_x"].to_numpy()[scored], theirs["true_x"].to_numpy()[scored]):
                problems.append("observed futures differ from the reference")
        tk = ["time", "track_id"]
        if not tracks.sort_values(tk).reset_index(drop=True)[tk].equals(ref_t.sort_values(tk).reset_index(drop=True)[tk]):
            problems.append("track rows differ from the reference")
    return FaultResult(name, exit_code, len(ticks), int(c.get("predictions_made", 0)), lost, m.get("status", ""), problems)


def run_reference(cfg: FaultConfig, out: Path, ctx=None) -> Path:
    """A completed run of ``cfg`` (what the stopped runs are compared with)."""
    proc = start(cfg, out, ctx)
    proc.join()
    if proc.exitcode != 0:
        raise RuntimeError(f"reference run failed (exit {proc.exitcode}); see {out}.log")
    return out


def inject(cfg: FaultConfig, work: Path, signals: list[int], runs_per_signal: int, seed: int = 0) -> list[FaultResult]:
    """Reference run, then ``runs_per_signal`` runs stopped by each signal at random ticks."""
    work = Path(work)
    work.mkdir(parents=True, exist_ok=True)
    ctx = _context()
    reference = run_reference(cfg, work / "reference", ctx)
    n_commits = int(cfg.duration / 0.4) // cfg.commit_ticks
    rng = np.random.default_rng(seed)
    results = []
    for signum in signals:
        for i in range(runs_per_signal):
            out = work / f"{signal.Signals(signum).name.lower()}-{i}"
            proc = start(cfg, out, ctx)
            sent = stop_at_random_tick(proc, out, signum, rng, max(1, n_commits - 2))
            proc.join(120)
            if not sent:
                results.append(FaultResult(signal.Signals(signum).name, proc.exitcode, 0, 0, 0, "not stopped",
                                           ["the run ended before the signal"]))
                continue
            results.append(check_stopped(out, reference, signum, proc.exitcode))
    return results


# ============================================================================ other faults
#: each returns a FaultResult named for the case ("signal" column of the table)

KEY = ["time", "track_id", "step"]


def _wait_for_commit(proc, out: Path, index: int, timeout: float = 120.0) -> bool:
    deadline = time.monotonic() + timeout
    while _commit(out) < index:
        if not proc.is_alive() or time.monotonic() > deadline:
            return False
        time.sleep(0.02)
    return True


def _not_run(name: str, why: str) -> FaultResult:
    return FaultResult(name, None, 0, 0, 0, "not run", [why])


def damaged_part_run(cfg: FaultConfig, out: Path, reference: Path, rng: np.random.Generator, ctx=None) -> FaultResult:
    """``kill -9`` at a random commit, then one committed predictions part with rows cut to half its
    bytes (``truncate -s 50%``), then ``sfem-sumo report``: the part is named and set aside in
    ``damaged/``, and every other row of the recorded ticks is there (the damaged part's rows are
    the only ones allowed missing)."""
    import pandas as pd
    import pyarrow.parquet as pq

    name = "SIGKILL, then a part truncated to 50 %"
    proc = start(cfg, out, ctx)
    # a commit past tick 20, when the first predictions have their whole future, before the run's end
    first = -(-21 // cfg.commit_ticks)
    last = max(first, min(first + 4, int(cfg.duration / 0.4) // cfg.commit_ticks - 2))
    if not stop_at_random_tick(proc, out, signal.SIGKILL, rng, min_commit=first, max_commit=last, max_extra=0.05):
        return _not_run(name, "the run ended before the signal")
    proc.join(120)
    states = [int(p.stem.split("-")[1]) for p in (out / "predictions.parquet").glob("_state-*.json")]
    k = max(states, default=0)
    parts = [p for p in sorted((out / "predictions.parquet").glob("part-*.parquet"))
             if int(p.stem.split("-")[1]) <= k and pq.ParquetFile(p).metadata.num_rows]
    if not parts:
        return _not_run(name, "no committed part with rows")
    victim = parts[int(rng.integers(len(parts)))]
    may_lose = pd.read_parquet(victim).set_index(KEY).index
    os.truncate(victim, victim.stat().st_size // 2)
    result = check_stopped(out, reference, signal.SIGKILL, proc.exitcode, name=name, may_lose=may_lose)
    if not (out / "damaged" / "predictions.parquet" / victim.name).is_file():
        result.problems.append(f"{victim.name} not set aside in damaged/")
    if f"predictions.parquet/{victim.name}" not in result.status:
        result.problems.append(f"the status does not name {victim.name}: {result.status}")
    return result


def second_run(cfg: FaultConfig, out: Path, reference: Path, ctx=None) -> FaultResult:
    """A second ``sfem-sumo run --force`` into the ``--out`` of a running one: refused with one line
    naming the holder; the first run completes with every row."""
    import contextlib
    import io

    from sfem_sumo.cli import main

    name = "second run --force into a running one"
    proc = start(cfg, out, ctx)
    if not _wait_for_commit(proc, out, 1):
        return _not_run(name, "the first run ended before its first commit")
    err = io.StringIO()
    with contextlib.redirect_stderr(err), contextlib.redirect_stdout(io.StringIO()):
        rc = main(cfg.argv(out) + ["--force"])
    still_running = proc.is_alive()
    proc.join(120)
    result = check_stopped(out, reference, None, proc.exitcode, name=name, expected_exit=0)
    lines = [ln for ln in err.getvalue().splitlines() if ln.startswith("sfem-sumo:")]
    if not still_running:
        result.problems.append("the first run ended before the second was refused (inconclusive)")
    if rc != 2 or len(lines) != 1 or f"in use by process {proc.pid} (sfem-sumo run)" not in lines[0]:
        result.problems.append(f"second run: exit {rc}, {lines}")
    if result.status != "completed":
        result.problems.append(f"first run's status {result.status!r}")
    return result


def _listing(folder: Path) -> dict[str, bytes]:
    """Every file of ``folder`` and its bytes, but the lock file (which names its latest holder)."""
    return {str(p.relative_to(folder)): p.read_bytes() for p in sorted(folder.rglob("*"))
            if p.is_file() and p.name != ".lock"}


def disk_full_run(cfg: FaultConfig, work: Path, reference: Path, size: str | None = None, ctx=None) -> FaultResult | str:
    """A run with ``--out`` on a small file system (``mount -t tmpfs -o size=...``; default half the
    reference run's folder plus the run's reserve for metrics.json, so that it fills up midway) that fills up: exit 2
    with one line naming the folder, the space needed and ``sfem-sumo report``; ``metrics.json`` says
    so and not ``completed``; no report.html. ``report`` there completes it if the space the failed
    write left is enough, else fails the same way and changes nothing; copied to a disk with space,
    ``report`` completes it with every committed row.

    Returns the reason as a str when the platform cannot mount a small file system."""
    import shutil
    import subprocess

    if size is None:
        used = sum(p.stat().st_size for p in Path(reference).rglob("*") if p.is_file())
        from sfem_sumo.run_folder import RESERVE_BYTES

        # the reserve counts apart: with --save compact (the default) it is most of a small run's folder
        size = f"{max(256, used // 2048) + RESERVE_BYTES // 1024}k"
    name = f"disk full ({size} tmpfs), then report on a disk with space"
    mnt = Path(work) / "small_disk"
    mnt.mkdir(parents=True, exist_ok=True)
    try:
        mounted = subprocess.run(["mount", "-t", "tmpfs", "-o", f"size={size}", "tmpfs", str(mnt)],
                                 capture_output=True, text=True)
    except OSError as exc:
        return f"cannot run mount ({exc})"
    if mounted.returncode != 0:
        return f"mount -t tmpfs not permitted here ({' '.join(mounted.stderr.split()) or mounted.returncode})"
    try:
        out = mnt / "run1"
        log = Path(work) / "disk_full.log"
        proc = start(cfg, out, ctx, log=log)
        proc.join(300)
        lines = [ln for ln in log.read_text(errors="replace").splitlines() if ln.startswith("sfem-sumo:")]
        problems = []
        if len(lines) != 1 or "disk full" not in lines[0] or f"sfem-sumo report {out}" not in lines[0] \
                or "free at least" not in lines[0]:
            problems.append(f"run's message: {lines}")
        if "Traceback" in log.read_text(errors="replace"):
            problems.append("a traceback in the run's output")
        shown = json.loads((out / "metrics.json").read_text())
        if "disk full" not in shown.get("status", "") or "sfem-sumo report" not in shown.get("status", ""):
            problems.append(f"metrics.json status {shown.get('status')!r}")
        if (out / "report.html").exists():
            problems.append("report.html written over unmerged parts")
        before = _listing(out)
        # report where the disk filled up: it completes the folder if what the failed write left
        # free is enough, else it is refused with the same kind of line and changes nothing
        rc, err = _report(out)
        if rc != 0:
            if rc != 2 or "disk full" not in err or len(err.strip().splitlines()) != 1:
                problems.append(f"report on the full disk: exit {rc}, {err.strip()!r}")
            after = _listing(out)
            if after != before:
                changed = sorted(k for k in set(before) | set(after) if before.get(k) != after.get(k))
                problems.append(f"report on the full disk changed the folder: {changed}")
        copied = Path(work) / "disk_full_copied"
        shutil.rmtree(copied, ignore_errors=True)  # a work folder used before
        shutil.copytree(out, copied, symlinks=True)
    finally:
        subprocess.run(["umount", str(mnt)], capture_output=True)
    result = check_stopped(copied, reference, None, proc.exitcode, name=name, expected_exit=2, report=True)
    result.problems[:0] = problems
    if result.status != "disk full (recovered by sfem-sumo report)":
        result.problems.append(f"status after report {result.status!r}")
    return result


def table(results: list[FaultResult]) -> str:
    """Markdown table: per signal, runs, recovered (no problem), predictions lost from recorded ticks."""
    lines = ["| signal | runs | recovered | ticks recorded (min-max) | predictions lost from recorded ticks |",
             "|---|---|---|---|---|"]
    for name in dict.fromkeys(r.signal for r in results):
        rs = [r for r in results if r.signal == name]
        ok = sum(not r.problems for r in rs)
        ticks = [r.ticks_recorded for r in rs]
        lines.append(f"| {name} | {len(rs)} | {ok} | {min(ticks)}-{max(ticks)} | {sum(max(r.lost_predictions, 0) for r in rs)} |")
    return "\n".join(lines)


# ============================================================================ bad input


@dataclass(frozen=True)
class ErrorCase:
    """A user mistake and what ``sfem-sumo`` must answer: exit 2, one line containing ``expect``.

    ``setup(tmp, checkpoint)`` writes the inputs into ``tmp`` and returns the command's argv.
    """

    name: str
    setup: object
    expect: str
    kept: str


def _scenario(tmp: Path) -> Path:
    import shutil

    src = Path(__file__).resolve().parents[2] / "sumo_scenarios" / "crossroads"
    shutil.copytree(src, tmp / "scen", dirs_exist_ok=True)
    return tmp / "scen" / "crossroads.sumocfg"


def _with_config(text: str):
    def setup(tmp: Path, ckpt: Path) -> list[str]:
        cfg = _scenario(tmp)
        cfg.write_text(text)
        return ["run", str(cfg), "--checkpoint", str(ckpt), "--out", str(tmp / "run")]
    return setup


def _with_routes(text: str):
    def setup(tmp: Path, ckpt: Path) -> list[str]:
        cfg = _scenario(tmp)
        cfg.with_name("crossroads.rou.xml").write_text(text)
        return ["run", str(cfg), "--checkpoint", str(ckpt), "--out", str(tmp / "run"), "--quiet", "--duration", "10"]
    return setup


def _net_not_a_network(content: bytes | None):
    """The config's net file replaced by ``content`` (``None``: by the scenario's route file)."""
    def setup(tmp: Path, ckpt: Path) -> list[str]:
        cfg = _scenario(tmp)
        net = cfg.with_name("crossroads.net.xml")
        net.write_bytes(cfg.with_name("crossroads.rou.xml").read_bytes() if content is None else content)
        return ["run", str(cfg), "--checkpoint", str(ckpt), "--out", str(tmp / "run")]
    return setup


def _gz_config(tmp: Path, ckpt: Path) -> list[str]:
    import gzip

    cfg = _scenario(tmp)
    cfg.write_bytes(gzip.compress(cfg.read_bytes())[:30])
    return ["run", str(cfg), "--checkpoint", str(ckpt), "--out", str(tmp / "run")]


def _generate_config(tmp: Path, ckpt: Path) -> list[str]:
    cfg = _scenario(tmp)
    cfg.write_text("<routes/>")
    return ["generate", str(cfg), "--seeds", "0:1", "--out", str(tmp / "gen")]


def _sdd(line: str, other_file: bool = False, out: str | None = None):
    def setup(tmp: Path, ckpt: Path) -> list[str]:
        video = tmp / "raw" / "quad" / "video0"
        video.mkdir(parents=True, exist_ok=True)
        (video / "annotations.txt").write_text(line + "\n")
        if other_file:
            (tmp / "out").mkdir(exist_ok=True)
            (tmp / "out" / "old.txt").write_text("x")
        return ["sdd", "convert", str(tmp / "raw"), out or str(tmp / "out")]
    return setup


def _checkpoint(change):
    def setup(tmp: Path, ckpt: Path) -> list[str]:
        import torch

        payload = torch.load(ckpt, weights_only=True)
        path = tmp / "bad.pt"
        if change == "truncated":
            path.write_bytes(Path(ckpt).read_bytes()[:200])
        else:
            torch.save(change(payload), path)
        return ["run", str(_scenario(tmp)), "--checkpoint", str(path), "--out", str(tmp / "run")]
    return setup


def _nan_weights(payload: dict) -> dict:
    sd = dict(payload["state_dict"])
    name = next(k for k, v in sd.items() if v.is_floating_point())
    sd[name] = sd[name].clone().fill_(float("nan"))
    return payload | {"state_dict": sd}


def _tiny_data(tmp: Path) -> Path:
    """Two agents walking for 30 frames, SUMO format (metres, 0.4 s)."""
    d = tmp / "data"
    d.mkdir(exist_ok=True)
    (d / "meta.json").write_text('{"units": "m", "time_step": 0.4}')
    rows = [f"{f} {a}.0 {f * 0.5 + a} {a * 2.0} Pedestrian" for f in range(30) for a in (1, 2)]
    (d / "seed_0000.txt").write_text("\n".join(rows) + "\n")
    return d


def _absurd_coordinate(command: str):
    """Tiny data with one absurd but finite coordinate (line 8: x = 48,800,000 among values below 20)."""
    def setup(tmp: Path, ckpt: Path) -> list[str]:
        d = _tiny_data(tmp)
        f = d / "seed_0000.txt"
        lines = f.read_text().splitlines()
        lines[7] = "3 2.0 48800000.0 4.0 Pedestrian"
        f.write_text("\n".join(lines) + "\n")
        cache = ["--cache-dir", str(tmp / "cache")]
        return {"evaluate": ["evaluate", "--checkpoint", str(ckpt), "--data", str(d), "--seeds", "1", "--samples", "2"],
                "train": ["train", "--data", str(d), "--val", str(d), "--out", str(tmp / "m.pt"), "--epochs", "1",
                          "--quiet"],
                "calibrate": ["calibrate", "--checkpoint", str(ckpt), "--data", str(d), "--out", str(tmp / "c.pt")],
                }[command] + cache
    return setup


def _corrupt_state(tmp: Path, ckpt: Path) -> list[str]:
    d = _tiny_data(tmp)
    (tmp / "m.state.pt").write_bytes(b"PK\x03\x04 not a state")
    return ["train", "--data", str(d), "--val", str(d), "--out", str(tmp / "m.pt"), "--epochs", "1", "--quiet",
            "--cache-dir", str(tmp / "cache")]


def _fixed(argv: list[str]):
    def setup(tmp: Path, ckpt: Path) -> list[str]:
        crossroads = str(_scenario(tmp))
        return [a.replace("{ckpt}", str(ckpt)).replace("{cfg}", crossroads).replace("{tmp}", str(tmp)) for a in argv]
    return setup


def _no_display(argv: list[str]):
    """As :func:`_fixed`, in a session without a display (DISPLAY and WAYLAND_DISPLAY removed from
    this process's environment)."""
    fixed = _fixed(argv)

    def setup(tmp: Path, ckpt: Path) -> list[str]:
        for name in ("DISPLAY", "WAYLAND_DISPLAY"):
            os.environ.pop(name, None)
        return fixed(tmp, ckpt)
    return setup


#: every bad input of issue 10, each answered by exit 2 and one line (docs/reliability.md)
ERROR_CASES = (
    ErrorCase("run: config with another root element", _with_config("<routes/>"), "not a SUMO config",
              "nothing written (checked before --out)"),
    ErrorCase("run: config not XML", _with_config("<configuration><input>"), "malformed XML", "nothing written"),
    ErrorCase("run: config without a net file", _with_config("<configuration><input/></configuration>"),
              "no <net-file>", "nothing written"),
    ErrorCase("run: config naming a missing file",
              _with_config('<configuration><input><net-file value="gone.net.xml"/></input></configuration>'),
              "does not exist", "nothing written"),
    ErrorCase("run: end time not a number",
              _with_config('<sumoConfiguration><input><net-file value="crossroads.net.xml"/></input>'
                           '<time><end value="soon"/></time></sumoConfiguration>'), "is not a number", "nothing written"),
    ErrorCase("run: truncated gzipped config", _gz_config, "cannot be read", "nothing written"),
    ErrorCase("run: a net file that is a route file", _net_not_a_network(None),
              "crossroads.net.xml is not a SUMO network (root element <routes>, expected <net>)", "nothing written"),
    ErrorCase("run: a net file that is not XML", _net_not_a_network(b"\x00\x01 not xml"),
              "crossroads.net.xml is not a SUMO network (malformed XML", "nothing written"),
    ErrorCase("generate: not a SUMO config", _generate_config, "not a SUMO config", "nothing written"),
    ErrorCase("run: route to an unknown edge (SUMO's message)",
              _with_routes("<routes><vehicle id='a' depart='0'><route edges='nowhere'/></vehicle></routes>"),
              "nowhere", "run folder: config.json, run.log, metrics.json (status error: ...), report.html"),
    ErrorCase("run: route file not XML", _with_routes("<routes><vehicle id='a' depart='0'"), "crossroads.rou.xml",
              "run folder with status error: ..."),
    ErrorCase("run: checkpoint without model_config", _checkpoint(lambda p: {k: v for k, v in p.items() if k != "model_config"}),
              "'model_config' is missing", "nothing written"),
    ErrorCase("run: checkpoint field of the wrong type", _checkpoint(lambda p: p | {"time_step": "fast"}),
              "'time_step' is a str", "nothing written"),
    ErrorCase("run: checkpoint with NaN weights", _checkpoint(_nan_weights), "not finite", "nothing written"),
    ErrorCase("run: checkpoint config the model rejects",
              _checkpoint(lambda p: p | {"model_config": p["model_config"] | {"hidden": "wide"}}),
              "does not match its model", "nothing written"),
    ErrorCase("run: truncated checkpoint", _checkpoint("truncated"), "not a readable sfem-sumo checkpoint", "nothing written"),
    ErrorCase("run: unbalanced quote in --sumo-args", _fixed(["run", "{cfg}", "--sumo-args", "'--scale 4"]),
              "No closing quotation", "nothing written"),
    ErrorCase("run: --samples beyond memory", _fixed(["run", "{cfg}", "--samples", "10000000"]),
              "GiB of memory", "nothing written"),
    ErrorCase("run: unwritable --out", _fixed(["run", "{cfg}", "--checkpoint", "{ckpt}", "--out", "/proc/no/run"]),
              "cannot write there", "nothing written"),
    ErrorCase("run: TraCI start error (SUMO's message)",
              _fixed(["run", "{cfg}", "--checkpoint", "{ckpt}", "--backend", "traci", "--out", "{tmp}/run", "--quiet",
                      "--sumo-args", "--no-such-option 1"]),
              "Could not parse commandline options", "run folder with status error: ..."),
    ErrorCase("generate: unwritable --out", _fixed(["generate", "{cfg}", "--seeds", "0:1", "--out", "/proc/no/gen"]),
              "cannot write there", "nothing written (checked before any seed runs)"),
    ErrorCase("train: --lr nan", _fixed(["train", "--data", "x", "--val", "x", "--out", "{tmp}/m.pt", "--lr", "nan"]),
              "--lr nan", "nothing written"),
    ErrorCase("train: --momentum out of range",
              _fixed(["train", "--data", "x", "--val", "x", "--out", "{tmp}/m.pt", "--momentum", "1.5"]),
              "--momentum", "nothing written"),
    ErrorCase("train: unwritable --out", _fixed(["train", "--data", "x", "--val", "x", "--out", "/proc/no/m.pt"]),
              "cannot write there", "nothing written (checked before the first epoch)"),
    ErrorCase("train: corrupt training state file", _corrupt_state, "training state file is corrupt",
              "the state file and the best checkpoint are left as they are"),
    ErrorCase("evaluate: unwritable --json",
              _fixed(["evaluate", "--checkpoint", "{ckpt}", "--data", "x", "--json", "/proc/no/e.json"]),
              "cannot write there", "nothing written (checked before evaluating)"),
    ErrorCase("evaluate: --samples 0", _fixed(["evaluate", "--checkpoint", "{ckpt}", "--data", "x", "--samples", "0"]),
              "must be at least 1", "nothing written"),
    # numeric options at the edges of their types (issue 30): one line each, nothing written
    ErrorCase("run: --seed negative", _fixed(["run", "{cfg}", "--seed", "-1"]), "argument --seed: -1 must be in [0, 2147483647]",
              "nothing written"),
    ErrorCase("run: --seed beyond a C int", _fixed(["run", "{cfg}", "--seed", "99999999999999999999"]),
              "must be in [0, 2147483647]", "nothing written"),
    ErrorCase("run: --seed not an integer", _fixed(["run", "{cfg}", "--seed", "1e3"]), "'1e3' is not an integer",
              "nothing written"),
    ErrorCase("run: --cv-noise with a NaN", _fixed(["run", "{cfg}", "--cv-noise", "nan,0.1"]),
              "each of SIGMA_HEADING,SIGMA_SPEED must be a finite number at least 0", "nothing written"),
    ErrorCase("run: --cv-noise with an infinity", _fixed(["run", "{cfg}", "--cv-noise", "0.1,inf"]),
              "must be a finite number", "nothing written"),
    ErrorCase("run: --cv-noise negative", _fixed(["run", "{cfg}", "--cv-noise", "0.1,-0.2"]),
              "must be a finite number at least 0", "nothing written"),
    ErrorCase("run: --duration infinite", _fixed(["run", "{cfg}", "--duration", "inf"]), "must be a finite number > 0",
              "nothing written"),
    ErrorCase("run: --duration NaN", _fixed(["run", "{cfg}", "--duration", "nan"]), "must be a finite number > 0",
              "nothing written"),
    ErrorCase("run: --threads huge", _fixed(["run", "{cfg}", "--threads", "100000"]), "must be in [1, 1024]",
              "nothing written"),
    ErrorCase("run: --commit-ticks 0", _fixed(["run", "{cfg}", "--commit-ticks", "0"]), "must be in [1, 2147483647]",
              "nothing written"),
    ErrorCase("run: --step-length in --sumo-args that does not divide 0.4 s",
              _fixed(["run", "{cfg}", "--checkpoint", "{ckpt}", "--sumo-args", "--step-length 0.3"]),
              "must divide the model's 0.4 s tick", "nothing written"),
    ErrorCase("run: --control-decel infinite", _fixed(["run", "{cfg}", "--control-decel", "inf"]), "(finite)",
              "nothing written"),
    ErrorCase("run: --gui without a display", _no_display(["run", "{cfg}", "--checkpoint", "{ckpt}", "--gui"]),
              "--gui: no display (DISPLAY is not set)", "nothing written"),
    ErrorCase("generate: --jobs 0", _fixed(["generate", "{cfg}", "--seeds", "0:1", "--out", "{tmp}/gen", "--jobs", "0"]),
              "must be in [1, 1024]", "nothing written"),
    ErrorCase("generate: --duration NaN",
              _fixed(["generate", "{cfg}", "--seeds", "0:1", "--out", "{tmp}/gen", "--duration", "nan"]),
              "must be a finite number > 0", "nothing written"),
    ErrorCase("train: --seed negative", _fixed(["train", "--data", "x", "--val", "x", "--out", "{tmp}/m.pt", "--seed", "-5"]),
              "must be in [0, 2147483647]", "nothing written"),
    ErrorCase("synth: --end NaN", _fixed(["synth", "{tmp}/syn", "--networks", "1", "--end", "nan"]),
              "argument --end: nan must be a finite number > 0", "nothing written"),
    ErrorCase("evaluate: a data file with one absurd coordinate", _absurd_coordinate("evaluate"),
              "seed_0000.txt:8: implausible coordinate", "nothing written"),
    ErrorCase("train: a data file with one absurd coordinate", _absurd_coordinate("train"),
              "seed_0000.txt:8: implausible coordinate", "nothing written"),
    ErrorCase("calibrate: a data file with one absurd coordinate", _absurd_coordinate("calibrate"),
              "seed_0000.txt:8: implausible coordinate", "nothing written"),
    ErrorCase("sdd convert: a NaN value", _sdd('1 10 nan 20 20 30 0 0 0 "Pedestrian"'), "non-finite",
              "nothing written (every file checked first)"),
    ErrorCase("sdd convert: no frame divisible by 10", _sdd('1 10 10 20 20 31 0 0 0 "Pedestrian"'),
              "no frame number is divisible by 10", "nothing written"),
    ErrorCase("sdd convert: wrong column count", _sdd('1 10 10 20 20 30 0 0 0 "Pedestrian" extra'),
              "expected 10 columns", "nothing written"),
    ErrorCase("sdd convert: unknown label", _sdd('1 10 10 20 20 30 0 0 0 "Dragon"'), "unknown label", "nothing written"),
    ErrorCase("sdd convert: OUT_DIR holds other files", _sdd('1 10 10 20 20 30 0 0 0 "Pedestrian"', other_file=True),
              "holds other files", "the folder as it was"),
    ErrorCase("sdd convert: unwritable OUT_DIR", _sdd('1 10 10 20 20 30 0 0 0 "Pedestrian"', out="/proc/no/sdd"),
              "cannot write there", "nothing written"),
)


def run_error_case(case: ErrorCase, tmp: Path, checkpoint: Path) -> tuple[int, list[str]]:
    """Run one case in this process; returns (exit code, the non-warning lines on stderr)."""
    import contextlib
    import io

    from sfem_sumo.cli import main

    argv = case.setup(Path(tmp), Path(checkpoint))
    err = io.StringIO()
    with contextlib.redirect_stderr(err), contextlib.redirect_stdout(io.StringIO()):
        try:
            rc = main(argv)
        except SystemExit as exc:  # argparse refusing an option value (its one line, exit 2)
            rc = exc.code
    lines = [ln for ln in err.getvalue().splitlines() if ln.strip() and not ln.startswith(("Warning", "pj_obj"))]
    return rc, lines
