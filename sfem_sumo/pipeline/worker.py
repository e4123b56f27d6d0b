"""The prediction process of a pipelined run: ``python -m sfem_sumo.pipeline.worker RFD WFD PPID``.

Started by :class:`~sfem_sumo.pipeline.engine.PipelinedEngine` with two pipe ends (``RFD``
messages in, ``WFD`` messages out) and the parent's process id. Messages in, in order:
``start`` (the stage factory), ``tick`` (a snapshot and the simulator's stage times),
``commit`` and ``finish`` (the parent's part of ``metrics.json``). Out: ``ready`` (predictor
facts), one ``tick`` outcome per tick, ``finished`` (the prediction side's part of
``metrics.json``), or ``error`` (the exception; later ticks and commits are skipped, ``finish``
still completes the folder, as the serial loop's ``finally`` does).

SIGINT, SIGTERM, SIGHUP and SIGQUIT are ignored: the parent decides when the run stops. The process exits at
once when its parent is gone: end of file on ``RFD`` (the kernel closes the parent's end when it
dies, ``kill -9`` included), a broken pipe on ``WFD``, or (checked every 0.5 s by a watchdog
thread, for a parent that dies while this process computes) a parent process id other than
``PPID``.
"""

from __future__ import annotations

import logging
import os
import signal
import sys
import threading
import time
from multiprocessing.connection import Connection

#: exit code of a worker whose parent is gone
ORPHANED = 3


def _watch_parent(ppid: int) -> None:
    while True:
        if os.getppid() != ppid:
            os._exit(ORPHANED)
        time.sleep(0.5)


def _portable(exc: BaseException) -> BaseException:
    """``exc`` if it pickles, else a RuntimeError with its type and text."""
    import pickle

    try:
        pickle.loads(pickle.dumps(exc))
        return exc
    except Exception:  # noqa: BLE001 - any pickling failure
        return RuntimeError(f"{type(exc).__name__}: {exc}")


def serve(rx: Connection, tx: Connection) -> None:
    """Take messages until ``finish`` (see the module docstring)."""
    from sfem_sumo.pipeline import shipping

    log = logging.getLogger("sfem_sumo.run")

    #: ms: waiting for the last message, reading it; busy between the message before and it
    clock = {"idle": 0.0, "recv": 0.0, "busy": 0.0, "done": time.perf_counter()}

    def recv():
        t0 = time.perf_counter()
        rx.poll(None)
        t1 = time.perf_counter()
        kind, header, sizes, extra = rx.recv()
        obj = shipping.recv_payload(rx, header, sizes)
        t2 = time.perf_counter()
        clock.update(idle=(t1 - t0) * 1000.0, recv=(t2 - t1) * 1000.0, busy=(t0 - clock["done"]) * 1000.0, done=t2)
        return kind, obj, extra

    kind, factory, _ = recv()
    assert kind == "start", kind
    stage = None
    failed = False
    try:
        stage = factory.build()
        tx.send(("ready", stage.start()))
        clock["done"] = time.perf_counter()  # the first tick's "busy" is not the warm-up
    except Exception as exc:  # noqa: BLE001 - handed to the parent, which raises it
        log.exception("prediction process failed to start")
        failed = True
        tx.send(("error", _portable(exc)))
    while True:
        kind, obj, extra = recv()
        if kind == "finish":
            if stage is None:
                tx.send(("finished", None))
                return
            try:
                tx.send(("finished", stage.finish(obj)))
            except Exception as exc:  # noqa: BLE001
                log.exception("finishing the run folder failed")
                tx.send(("error", _portable(exc)))
            return
        if failed:
            continue
        try:
            if kind == "tick":
                busy_before = clock["busy"]  # the previous message's work (a tick, or a commit)
                outcome = stage.tick(obj, extra)
                outcome.idle_ms, outcome.recv_ms, outcome.busy_before_ms = clock["idle"], clock["recv"], busy_before
                tx.send(("tick", outcome))
            elif kind == "commit":
                stage.commit(obj)
        except Exception as exc:  # noqa: BLE001
            failed = True
            tx.send(("error", _portable(exc)))


def main(argv: list[str]) -> int:
    for s in (signal.SIGINT, signal.SIGTERM, signal.SIGHUP, signal.SIGQUIT):  # the parent's to handle
        signal.signal(s, signal.SIG_IGN)
    rfd, wfd, ppid = (int(a) for a in argv)
    threading.Thread(target=_watch_parent, args=(ppid,), name="sfem-sumo-parent-watch", daemon=True).start()
    rx, tx = Connection(rfd, writable=False), Connection(wfd, readable=False)
    try:
        serve(rx, tx)
    except (EOFError, BrokenPipeError, ConnectionResetError):
        os._exit(ORPHANED)  # the parent is gone: stop now, whatever threads are doing
    logging.shutdown()  # run.log flushed; then no interpreter teardown (the parent waits for this exit)
    os._exit(0)


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
