"""How fast the machine is right now: one fixed workload that the benchmarks time before and
after their runs, so runs on a drifting, shared machine can be told apart (fast and quiet, or
slowed by other tenants); and a busy wait that keeps a core working without memory traffic of
its own, for timing code that runs after a gap of other work (the caches)."""

from __future__ import annotations

import time

import numpy as np


def reference_ms() -> float:
    """A fixed numpy workload (256² matmul ×20, best of 5), ms. numpy's BLAS uses the threads
    ``OMP_NUM_THREADS`` allows: compare values taken under the same setting."""
    a = np.random.default_rng(0).random((256, 256))
    best = 1e9
    for _ in range(5):
        t = time.perf_counter()
        for _ in range(20):
            a @ a
        best = min(best, time.perf_counter() - t)
    return best * 1000


_SMALL = np.ones(4096)  # 32 KB, about one core's first-level data cache


def busy_wait(ms: float) -> None:
    """Keep the core busy for ``ms`` milliseconds while touching no more than 32 KB."""
    until = time.perf_counter() + ms / 1000.0
    while time.perf_counter() < until:
        _SMALL.sum()
