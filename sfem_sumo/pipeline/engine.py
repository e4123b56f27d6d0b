"""Where the prediction side of ``sfem-sumo run`` runs: in this process, or in a second one.

Both engines take the ticks' snapshots in order and give back each tick's
:class:`TickOutcome`; the main process owns SUMO either way.

- :class:`SerialEngine` (``--workers 1``): the prediction side is called in this process, so a
  tick's outcome (and any feedback to SUMO, e.g. ``--control``) is there before the next step.
- :class:`PipelinedEngine` (``--workers 2``): the prediction side runs in a child process
  (:mod:`sfem_sumo.pipeline.worker`, a fresh interpreter); each snapshot goes to it through a pipe
  as raw numpy buffers (:mod:`sfem_sumo.pipeline.shipping`) while SUMO steps on. Up to
  ``depth - 1`` ticks are predicted while SUMO steps the next (3 by default); with feedback
  (``--control``) exactly one: SUMO acts on tick t once it has sent tick t + 1, then steps
  t + 2 while t + 1 is predicted, one tick of latency whatever the timing.

The child ignores SIGINT, SIGTERM, SIGHUP and SIGQUIT (a Ctrl-C in the terminal reaches the whole process group):
the parent alone decides when to stop and tells it to finish, so a stop ends the same way in
both modes. The child exits when its parent is gone (end of file on its pipe, or a new parent
process id), so it never outlives the run; a child that dies ends the run with
:class:`WorkerDied` (one line).
"""

from __future__ import annotations

import logging
import os
import queue
import signal
import subprocess
import sys
import threading
import time
from dataclasses import dataclass
from multiprocessing.connection import Connection
from pathlib import Path
from typing import TYPE_CHECKING, Protocol

from sfem_sumo.errors import UserError
from sfem_sumo.pipeline import shipping

if TYPE_CHECKING:
    from sfem_sumo.sim.snapshot import Snapshot

logger = logging.getLogger("sfem_sumo.run")

#: the signals that stop a run (:class:`~sfem_sumo.run_folder.StopSignals`): the parent's alone to handle
STOP_SIGNALS = (signal.SIGINT, signal.SIGTERM, signal.SIGHUP, signal.SIGQUIT)


class WorkerDied(UserError):
    """The prediction process ended without being asked to (killed, out of memory, crashed)."""


@dataclass
class TickOutcome:
    """What the prediction side did with one tick (for the progress bar, the log, SUMO)."""

    tick: int
    time: float
    n_agents: int
    n_predicted: int
    latency_ms: float
    #: the tick observers' feedback (``TickObserver.feedback``), when asked for; else ``None``
    feedback: list | None = None
    #: the :class:`~sfem_sumo.closed_loop.TickResult` (only in this process: the GUI draws it)
    result: object | None = None
    #: a prediction process's wait for this tick's snapshot, and its time to read it (ms)
    idle_ms: float = 0.0
    recv_ms: float = 0.0
    busy_before_ms: float = 0.0  # its work on the message before this tick's (the tick before, or a commit)


class PredictionStage(Protocol):
    """The prediction side of a run as an engine drives it (built by a picklable factory)."""

    def start(self) -> dict:
        """Warm up; returns facts about the predictor for ``metrics.json`` and the log."""
    def tick(self, snap: Snapshot, stages: dict[str, float]) -> TickOutcome: ...
    def commit(self, run: dict) -> None:
        """Commit the run folder (``run``: the main process's part of ``metrics.json``)."""
    def finish(self, run: dict) -> dict:
        """End of run: final rows, folder closed; returns the prediction side's part of ``metrics.json``."""


class StageFactory(Protocol):
    def build(self) -> PredictionStage: ...


class SerialEngine:
    """The prediction side in this process: each tick done before the next step."""

    workers = 1
    latency_ticks = 0
    dead = False  # never: it is this process

    def __init__(self, factory: StageFactory):
        self.factory = factory
        self.stage: PredictionStage | None = None

    @property
    def started(self) -> bool:
        """The prediction side was built (there is a run folder to finish)."""
        return self.stage is not None

    def start(self) -> None:
        self.stage = self.factory.build()

    def ready(self) -> dict:
        return self.stage.start()

    def submit(self, snap: Snapshot, stages: dict[str, float]) -> list[TickOutcome]:
        return [self.stage.tick(snap, stages)]

    def commit(self, run: dict) -> None:
        self.stage.commit(run)

    def drain(self) -> list[TickOutcome]:
        return []

    def finish(self, run: dict) -> dict:
        return self.stage.finish(run)

    def stats(self) -> dict | None:
        return None

    def close(self) -> None:
        pass

    def kill(self) -> None:
        pass


class PipelinedEngine:
    """The prediction side in a child process; SUMO runs up to ``depth`` ticks ahead of it."""

    workers = 2

    def __init__(self, factory: StageFactory, depth: int = 4, feedback: bool = False):
        self.factory = factory
        #: ticks sent and not yet back, counted right after a tick is sent: with feedback 2, so that
        #: SUMO acts on tick t after sending tick t + 1 and steps t + 2 while t + 1 is predicted
        self.depth = 2 if feedback else max(2, int(depth))
        self.feedback = feedback
        self.latency_ticks = 1 if feedback else 0
        self.proc: subprocess.Popen | None = None
        self._tx: Connection | None = None
        self._rx: Connection | None = None
        self._inbox: queue.Queue = queue.Queue()
        self._reader: threading.Thread | None = None
        self.in_flight = 0
        self._dead = False
        self._ms = {"send": 0.0, "wait": 0.0, "worker_idle": 0.0, "worker_recv": 0.0, "worker_busy": 0.0}  # summed over ticks
        self._ticks = 0

    @property
    def started(self) -> bool:
        """The child was started (it finishes the folder when told to)."""
        return self.proc is not None

    @property
    def dead(self) -> bool:
        """The child died (the run folder is as it was at its last commit)."""
        return self._dead

    # ------------------------------------------------------------------ the child

    def start(self) -> None:
        """Start the child (a fresh interpreter; it builds the prediction side and warms up
        while SUMO starts here) and send it the factory."""
        to_child_r, to_child_w = os.pipe()
        from_child_r, from_child_w = os.pipe()
        _widen(to_child_w)
        cmd = [sys.executable, "-m", "sfem_sumo.pipeline.worker", str(to_child_r), str(from_child_w), str(os.getpid())]
        main_thread = threading.current_thread() is threading.main_thread()
        saved = {}
        try:
            if main_thread:  # the child starts with both signals ignored (inherited through exec)
                for s in STOP_SIGNALS:
                    saved[s] = signal.signal(s, signal.SIG_IGN)
            # the parent's import path, so that the pickled factory's classes import there too
            env = os.environ | {"PYTHONPATH": os.pathsep.join(p for p in sys.path if p)}
            self.proc = subprocess.Popen(cmd, pass_fds=(to_child_r, from_child_w), close_fds=True, env=env)
        finally:
            for s, h in saved.items():
                signal.signal(s, h)
            os.close(to_child_r)
            os.close(from_child_w)
        self._tx = Connection(to_child_w, readable=False)
        self._rx = Connection(from_child_r, writable=False)
        self._reader = threading.Thread(target=self._read, name="sfem-sumo-pipeline", daemon=True)
        self._reader.start()
        self._send("start", self.factory)

    def _read(self) -> None:
        """Every message of the child into the inbox; ``("died",)`` at end of file."""
        try:
            while True:
                self._inbox.put(self._rx.recv())
        except (EOFError, OSError):
            self._inbox.put(("died",))

    def _message(self):
        if self._dead:
            raise WorkerDied(self._death_note())
        msg = self._inbox.get()
        if msg[0] == "died":
            self._dead = True
            raise WorkerDied(self._death_note())
        if msg[0] == "error":
            raise msg[1]
        return msg

    def _death_note(self) -> str:
        code = None
        if self.proc is not None:
            try:
                code = self.proc.wait(timeout=5)
            except subprocess.TimeoutExpired:
                code = None
        how = (f"killed by {signal.Signals(-code).name}" if code is not None and code < 0
               else f"exit code {code}" if code is not None else "its pipe closed")
        return (f"the prediction process (pid {self.proc.pid if self.proc else '?'}) died ({how}); the run "
                "folder keeps the ticks up to its last commit")

    def ready(self) -> dict:
        kind, facts = self._message()
        assert kind == "ready", kind
        return facts

    # ------------------------------------------------------------------ ticks

    def _send(self, kind: str, obj: object, extra: object = None) -> None:
        if self._dead:
            raise WorkerDied(self._death_note())
        try:
            shipping.send(self._tx, kind, obj, extra)
        except (BrokenPipeError, OSError):
            self._dead = True
            raise WorkerDied(self._death_note()) from None

    def submit(self, snap: Snapshot, stages: dict[str, float]) -> list[TickOutcome]:
        """Send one tick; returns the outcomes that came back meanwhile (waits while ``depth``
        ticks are in flight)."""
        t0 = time.perf_counter()
        self._send("tick", snap, stages)
        t1 = time.perf_counter()
        self.in_flight += 1
        done = []
        # with feedback exactly one tick stays in flight (the latency does not depend on timing);
        # without, outcomes already back are taken too (the progress bar)
        while self.in_flight >= self.depth or (not self.feedback and not self._inbox.empty()):
            done.append(self._outcome())
        self._ms["send"] += (t1 - t0) * 1000.0
        self._ms["wait"] += (time.perf_counter() - t1) * 1000.0
        return done

    def _outcome(self) -> TickOutcome:
        kind, outcome = self._message()
        assert kind == "tick", kind
        self.in_flight -= 1
        self._ticks += 1
        self._ms["worker_idle"] += outcome.idle_ms
        self._ms["worker_recv"] += outcome.recv_ms
        self._ms["worker_busy"] += outcome.busy_before_ms
        return outcome

    def stats(self) -> dict:
        """Mean ms per tick: this process sending a snapshot and waiting for outcomes (SUMO's
        side idle), the prediction process waiting for a snapshot (its side idle), reading it and
        working (ticks and commits)."""
        n = max(1, self._ticks)
        return {"ticks": self._ticks, "depth": self.depth} | {f"{k}_ms": v / n for k, v in self._ms.items()}

    def commit(self, run: dict) -> None:
        self._send("commit", run)

    def drain(self) -> list[TickOutcome]:
        """The outcomes of every tick still in flight."""
        return [self._outcome() for _ in range(self.in_flight)]

    def finish(self, run: dict) -> dict:
        """Let the child finish the folder; returns its part of ``metrics.json``. Ticks in
        flight are done first (the child takes messages in order; their outcomes are dropped)."""
        self._send("finish", run)
        while True:
            msg = self._message()
            if msg[0] == "tick":
                self.in_flight -= 1
                continue
            if msg[0] == "ready":  # the run stopped before it was ready (SUMO did not start)
                continue
            assert msg[0] == "finished", msg[0]
            return msg[1]

    def close(self) -> None:
        """End the child: it exits at the end of file on its pipe; killed if it has not after 10 s."""
        if self._tx is not None:
            try:
                self._tx.close()
            except OSError:
                pass
            self._tx = None
        if self.proc is not None and self.proc.poll() is None:
            try:
                self.proc.wait(timeout=10)
            except subprocess.TimeoutExpired:
                logger.warning("the prediction process did not exit; killing it")
                self.kill()
        if self._reader is not None:
            self._reader.join(timeout=5)  # it sees the end of file once the child is gone
        if self._rx is not None and (self._reader is None or not self._reader.is_alive()):
            self._rx.close()
            self._rx = None

    def kill(self) -> None:
        """Stop the child at once (a second Ctrl-C while it finishes the folder)."""
        if self.proc is not None and self.proc.poll() is None:
            self.proc.kill()
            self.proc.wait()


def _widen(fd: int) -> None:
    """Give the pipe of ``fd`` the largest buffer an unprivileged process may (Linux
    ``/proc/sys/fs/pipe-max-size``, 1 MiB by default; 64 KiB otherwise): a snapshot then goes in
    one write while the prediction process is busy, instead of in 64 KiB pieces, each waiting
    for the other process to be scheduled and take the last one."""
    import fcntl

    try:
        limit = int(Path("/proc/sys/fs/pipe-max-size").read_text())
        fcntl.fcntl(fd, fcntl.F_SETPIPE_SZ, min(limit, 16 << 20))
    except (OSError, ValueError, AttributeError):
        pass


def default_workers() -> int:
    """2 where two cores are free for this run, else 1: this process may use at least two
    (``sched_getaffinity``) and the machine's 1-minute load average leaves one of them idle
    (``load <= cores - 1``). On a machine whose cores are busy with other work the second
    process gets no core of its own and both run slower than the serial loop
    (``tools/bench/bench_run.py --pipeline``, docs/run.md)."""
    try:
        cores = len(os.sched_getaffinity(0))
    except (AttributeError, OSError):
        cores = os.cpu_count() or 1
    try:
        load = os.getloadavg()[0]
    except (AttributeError, OSError):
        load = 0.0
    return 2 if cores >= 2 and load <= cores - 1 else 1
