"""Where tasks run: a local process pool or a Ray cluster. The only module that knows which.

``sweep`` and ``generate`` hand a picklable top-level function and a list of items to
:func:`run_tasks` and get one :class:`TaskOutcome` per item back, in completion order; neither
knows which engine ran them.

- ``local`` (default): spawned worker processes (one simulation each at a time: libsumo allows
  one per process). Workers end when the parent dies: ``prctl(PR_SET_PDEATHSIG, SIGKILL)`` on
  Linux, plus a watchdog thread that exits the worker when its parent process id changes (any
  platform, and the case where the parent died before the prctl call). Ctrl-C is handled by the
  parent, which then ends the workers at once.
- ``ray``: one Ray task per item (1 CPU each) on the cluster at ``address`` (``ray start
  --head`` / ``ray://host:10001`` / ``auto``), or, without an address, on a Ray instance started
  here with ``jobs`` CPUs and shut down at the end. Ray is an optional extra (``pip install
  'sfem-sumo[ray]'``), imported only here and only when this engine is chosen.

Tasks must write their files atomically themselves (temp name + rename): a worker that is killed
leaves no file that reads as finished.
"""

from __future__ import annotations

import os
import threading
import time
from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass
from typing import Any

from sfem_sumo.errors import UserError

ENGINES = ("local", "ray")


@dataclass(frozen=True)
class EngineConfig:
    """How to run tasks.

    Attributes:
        engine: ``"local"`` (process pool) or ``"ray"``.
        jobs: parallel tasks: worker processes (local), or CPUs of a Ray instance started here
            (ray without ``address``). With a Ray cluster the cluster's size decides.
        address: Ray cluster address (``auto``, ``HOST:6379``, ``ray://HOST:10001``); only with
            ``engine="ray"``. ``None``: start a local Ray instance for this run.
    """

    engine: str = "local"
    jobs: int = 1
    address: str | None = None

    def __post_init__(self) -> None:
        if self.engine not in ENGINES:
            raise UserError(f"--engine {self.engine!r}: expected one of {', '.join(ENGINES)}")
        if self.jobs < 1:
            raise UserError(f"--jobs {self.jobs}: must be >= 1")
        if self.address is not None and self.engine != "ray":
            raise UserError("--address needs --engine ray")


@dataclass(frozen=True)
class TaskOutcome:
    """One finished task: ``value`` when it returned, ``error`` (and ``exception``) when it raised.

    Attributes:
        index: position of the item in the list given to :func:`run_tasks`.
        value: what the function returned (``None`` on error).
        error: one line, ``"ExceptionType: message"`` (a :class:`UserError` without its type).
        exception: the exception itself (for re-raising), ``None`` when the task returned.
    """

    index: int
    value: Any = None
    error: str | None = None
    exception: BaseException | None = None

    @property
    def ok(self) -> bool:
        return self.error is None


def describe_error(exc: BaseException) -> str:
    """One line for a failed task: a :class:`UserError`'s message, else ``Type: message``."""
    text = " ".join(str(exc).split())
    if isinstance(exc, UserError):
        return text or type(exc).__name__
    return f"{type(exc).__name__}: {text}" if text else type(exc).__name__


def run_tasks(fn: Callable[[Any], Any], items: Sequence[Any], config: EngineConfig) -> Iterator[TaskOutcome]:
    """Run ``fn(item)`` for every item; yield a :class:`TaskOutcome` per item as each finishes.

    ``fn`` must be a module-level function and the items picklable. A failing task does not stop
    the others; to stop early, stop iterating (``break``, an exception, Ctrl-C): the generator's
    cleanup cancels the tasks not yet finished and ends the workers.
    """
    if not items:
        return
    if config.engine == "ray":
        yield from _run_ray(fn, list(items), config)
    else:
        yield from _run_local(fn, list(items), config)


# ------------------------------------------------------------------ local process pool


def _set_parent_death_signal() -> bool:
    """Linux: ask the kernel to SIGKILL this process when its parent dies. False elsewhere."""
    import sys

    if not sys.platform.startswith("linux"):
        return False
    try:
        import ctypes
        import signal

        libc = ctypes.CDLL(None, use_errno=True)
        PR_SET_PDEATHSIG = 1
        return libc.prctl(PR_SET_PDEATHSIG, int(signal.SIGKILL), 0, 0, 0) == 0
    except (OSError, AttributeError):
        return False


def _watch_parent(parent_pid: int, interval: float) -> None:
    """Exit this process at once when its parent is no longer ``parent_pid`` (it died)."""
    while True:
        if os.getppid() != parent_pid:
            os._exit(1)
        time.sleep(interval)


def worker_init(parent_pid: int, interval: float = 0.5) -> None:
    """Initializer of a local worker: die with the parent, leave Ctrl-C to the parent."""
    import signal

    signal.signal(signal.SIGINT, signal.SIG_IGN)
    _set_parent_death_signal()
    if os.getppid() != parent_pid:  # the parent died before the prctl call took effect
        os._exit(1)
    threading.Thread(target=_watch_parent, args=(parent_pid, interval), name="parent-watchdog", daemon=True).start()


def _terminate(pool) -> None:
    """End a ProcessPoolExecutor's workers now (running tasks are lost) and shut it down."""
    terminate = getattr(pool, "terminate_workers", None)  # Python >= 3.14
    if terminate is not None:
        terminate()
        return
    processes = list((getattr(pool, "_processes", None) or {}).values())
    for process in processes:
        process.terminate()
    pool.shutdown(wait=True, cancel_futures=True)


def _run_local(fn, items: list, config: EngineConfig) -> Iterator[TaskOutcome]:
    from concurrent.futures import ProcessPoolExecutor, as_completed
    from concurrent.futures.process import BrokenProcessPool
    from multiprocessing import get_context

    pool = ProcessPoolExecutor(
        max_workers=min(config.jobs, len(items)),
        mp_context=get_context("spawn"),  # a fresh interpreter: no inherited SUMO or torch state
        initializer=worker_init,
        initargs=(os.getpid(),),
    )
    finished = False
    try:
        futures = {pool.submit(fn, item): i for i, item in enumerate(items)}
        for future in as_completed(futures):
            i = futures[future]
            try:
                value = future.result()
            except BrokenProcessPool as exc:  # a worker died (killed, crashed inside SUMO)
                yield TaskOutcome(i, error=f"worker process died ({describe_error(exc)})", exception=exc)
            except Exception as exc:
                yield TaskOutcome(i, error=describe_error(exc), exception=exc)
            else:
                yield TaskOutcome(i, value=value)
        finished = True
    finally:
        if finished:
            pool.shutdown(wait=True)
        else:  # stopped early (break, error, Ctrl-C): no task keeps running
            _terminate(pool)


# ------------------------------------------------------------------ Ray


def import_ray():
    """``ray``, or a :class:`UserError` saying how to install it."""
    try:
        import ray
    except ImportError:
        raise UserError(
            "--engine ray needs Ray: pip install 'sfem-sumo[ray]' (or pip install ray); "
            "--engine local needs nothing extra"
        ) from None
    return ray


def _ray_call(fn, item):
    """What a Ray worker runs (one remote function for every task function)."""
    return fn(item)


def _run_ray(fn, items: list, config: EngineConfig) -> Iterator[TaskOutcome]:
    ray = import_ray()
    started_here = False
    if not ray.is_initialized():
        kwargs: dict[str, Any] = {"include_dashboard": False, "log_to_driver": False, "logging_level": "WARNING"}
        if config.address is None:
            # a Ray instance of this machine: its workers import what this process imports
            # (as spawned local workers do); cluster nodes need the package installed
            import sys

            kwargs["num_cpus"] = config.jobs
            kwargs["runtime_env"] = {"env_vars": {"PYTHONPATH": os.pathsep.join(p for p in sys.path if p)}}
        else:
            kwargs["address"] = config.address
        # Ray gives a starting node a fixed 30 s; on a busy machine a local instance can miss it
        # (plain ``Exception``): try a local start twice
        tries = 2 if config.address is None else 1
        for attempt in range(tries):
            try:
                ray.init(**kwargs)
                break
            except Exception as exc:
                ray.shutdown()
                if attempt + 1 < tries:
                    continue
                where = config.address or "a local instance"
                raise UserError(f"--engine ray: could not start or reach {where}: {describe_error(exc)}") from None
        started_here = True
    remote = ray.remote(num_cpus=1, max_retries=0)(_ray_call)
    pending: dict[Any, int] = {}
    try:
        fn_ref = ray.put(fn)
        for i, item in enumerate(items):
            pending[remote.remote(fn_ref, item)] = i
        while pending:
            done, _ = ray.wait(list(pending), num_returns=1)
            for ref in done:
                i = pending.pop(ref)
                try:
                    value = ray.get(ref)
                except ray.exceptions.RayTaskError as exc:
                    cause = exc.as_instanceof_cause() if hasattr(exc, "as_instanceof_cause") else exc
                    original = getattr(exc, "cause", None)
                    err = original if isinstance(original, BaseException) else cause
                    yield TaskOutcome(i, error=describe_error(err), exception=err)
                except ray.exceptions.RayError as exc:  # worker died, node lost, unpicklable
                    first = (str(exc).strip().splitlines() or [""])[0][:300]
                    yield TaskOutcome(i, error=f"Ray: {type(exc).__name__}: {first}", exception=exc)
                else:
                    yield TaskOutcome(i, value=value)
    finally:
        for ref in pending:  # stopped early: cancel what still runs
            try:
                ray.cancel(ref, force=True)
            except Exception:  # already finished or gone
                pass
        if started_here:
            ray.shutdown()
