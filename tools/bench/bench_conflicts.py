#!/usr/bin/env python
"""Benchmark of the conflict scoring of one tick, the current code against a git revision.

The conflict work :class:`~sfem_sumo.safety.scoring.SafetyMonitor` does per tick: the candidate
pairs within 50 m (``candidate_pairs``), the conflict probabilities of the model's K samples, of
its mean path and of the constant-velocity path (``pair_probabilities`` three times) and the
truth of a tick resolved 12 ticks later (``truth_conflicts`` on the same pairs). The inputs are a
synthetic crowd at city density (``--density`` agents per hectare; a third vehicles, the rest
pedestrians and cyclists, moving at their speeds along a grid of streets, or anywhere with
``--anywhere``): K sampled futures of 12 steps (constant
velocity plus a random walk of ``--noise`` m per step), the mean path, and one more walk as the
truth. The code of ``--previous-rev`` (``safety/conflicts.py`` with its own ``safety/kernels.py``,
loaded from git) and the current code run the same inputs, interleaved round by round (the
machine's speed drifts), and the table gives the median milliseconds per tick of each, the
ratio, and whether every output is identical (element by element, NaN equal to NaN). Times are
the thread's CPU time (``time.thread_time``): on a shared machine the wall time of a few
milliseconds mostly measures the other processes; on a quiet one the two agree.

Usage: OMP_NUM_THREADS=1 .venv/bin/python tools/bench/bench_conflicts.py [--agents 660,1320]
           [--samples 20] [--density 25] [--anywhere] [--repeat 9] [--previous-rev ca7121e]
"""

from __future__ import annotations

import argparse
import os
import subprocess
import sys
import time
import types
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO))

from sfem_sumo.classes import BIKER, CAR, PEDESTRIAN  # noqa: E402
from sfem_sumo.safety import conflicts  # noqa: E402

STEPS = 12
PARTS = ("pairs", "model K", "model mean", "cv", "truth")


def previous_modules(rev: str) -> types.ModuleType:
    """``sfem_sumo/safety/conflicts.py`` at ``rev``, importing its kernels from ``kernels.py`` at
    ``rev`` too (compiled here, uncached), under the names ``conflicts_<rev>``, ``kernels_<rev>``."""

    def load(path: str, name: str, edit) -> types.ModuleType:
        source = subprocess.run(["git", "-C", str(REPO), "show", f"{rev}:{path}"],
                                check=True, capture_output=True, text=True).stdout
        module = types.ModuleType(name)
        module.__file__ = f"<{rev}:{path}>"
        sys.modules[name] = module  # dataclasses and lazy imports look it up
        exec(compile(edit(source), module.__file__, "exec"), module.__dict__)
        return module

    kernels = f"kernels_{rev}"
    load("sfem_sumo/safety/kernels.py", kernels, lambda s: s.replace("cache=True", "cache=False"))
    return load("sfem_sumo/safety/conflicts.py", f"conflicts_{rev}",
                lambda s: s.replace("from sfem_sumo.safety.kernels import", f"from {kernels} import"))


def crowd(n: int, k: int, density_per_ha: float, noise: float, seed: int = 0, streets: bool = True) -> dict[str, np.ndarray]:
    """A synthetic tick: ``samples`` (K, A, 12, 2) float32, ``mean`` (A, 12, 2) float32, ``truth``
    (A, 12, 2) float64, ``last`` (A, 2), ``cls`` (A,) class ids.

    ``streets``: a grid of streets 100 m apart, as a city has: vehicles and cyclists in the lanes
    (3.2 m apart, both ways), pedestrians on the pavements 6 m off the centre line, one in ten
    crossing the street; else every road user anywhere, heading anywhere (many more crossings)."""
    rng = np.random.default_rng(seed)
    side = np.sqrt(n / density_per_ha) * 100.0  # metres
    cls = rng.choice([CAR, PEDESTRIAN, BIKER], size=n, p=[1 / 3, 1 / 2, 1 / 6])
    speed = np.where(cls == CAR, rng.uniform(0, 14, n), np.where(cls == BIKER, rng.uniform(2, 6, n), rng.uniform(0.5, 1.6, n)))
    if streets:
        along_x = rng.random(n) < 0.5  # the street runs along x (else along y)
        sign = rng.choice([-1.0, 1.0], n)  # which way
        street = rng.integers(0, max(1, int(side // 100)) + 1, n) * 100.0  # its centre line
        offset = np.where(cls == PEDESTRIAN, rng.choice([-6.0, 6.0], n), sign * 1.6)  # right-hand traffic
        crossing = (cls == PEDESTRIAN) & (rng.random(n) < 0.1)
        pos = rng.uniform(0, side, n)
        across = street + np.where(crossing, rng.uniform(-6, 6, n), offset)
        last = np.where(along_x[:, None], np.c_[pos, across], np.c_[across, pos])
        heading = np.where(along_x, 0.0, np.pi / 2) + np.where(sign < 0, np.pi, 0.0) + np.where(crossing, np.pi / 2, 0.0)
    else:
        last = rng.uniform(0, side, (n, 2))
        heading = rng.uniform(0, 2 * np.pi, n)
    step = 0.4 * speed[:, None] * np.c_[np.cos(heading), np.sin(heading)]  # (A, 2) per 0.4 s
    mean = last[None, :, None] + step[None, :, None] * np.arange(1, STEPS + 1)[None, None, :, None]  # (1, A, 12, 2)
    walk = rng.normal(0, noise, (k + 1, n, STEPS, 2)).cumsum(2)
    futures = (mean + walk).astype(np.float32)
    return {"samples": futures[:k], "truth": futures[k].astype(np.float64), "mean": mean[0].astype(np.float32),
            "last": last, "cls": cls}


def tick(mod, d: dict[str, np.ndarray]) -> tuple[list[float], list[np.ndarray]]:
    """One tick's conflict work with module ``mod``: (milliseconds per part, every output array)."""
    cfg = mod.ConflictConfig()
    times, outs = [], []
    t0 = time.thread_time()
    i, j, kind = mod.candidate_pairs(d["last"], d["cls"], cfg)
    times.append(time.thread_time() - t0)
    outs += [i, j, kind]
    for fut in (d["samples"], d["mean"][None], d["cv"][None]):
        t0 = time.thread_time()
        r = mod.pair_probabilities(fut, d["last"], i, j, kind, cfg)
        times.append(time.thread_time() - t0)
        outs += [r["prob"], r["severe"], r["ttc"]]
    t0 = time.thread_time()
    r = mod.truth_conflicts(d["truth"], d["last"], i, j, kind, cfg)
    times.append(time.thread_time() - t0)
    outs += [r.conflict, r.severe, r.ttc, r.min_sep, r.pet, r.ongoing]
    return [t * 1e3 for t in times], outs


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--agents", default="660,1320")
    ap.add_argument("--samples", type=int, default=20)
    ap.add_argument("--density", type=float, default=25.0, help="agents per hectare (default 25)")
    ap.add_argument("--anywhere", action="store_true", help="road users anywhere, any heading, instead of on streets")
    ap.add_argument("--noise", type=float, default=0.15, help="random-walk step of the samples (m)")
    ap.add_argument("--repeat", type=int, default=9, help="rounds (each runs both versions once per tick)")
    ap.add_argument("--ticks", type=int, default=3, help="different crowds (seeds) per size")
    ap.add_argument("--previous-rev", default="ca7121e")
    a = ap.parse_args()
    previous = previous_modules(a.previous_rev)
    versions = (("previous", previous), ("now", conflicts))
    print(f"load average {os.getloadavg()[0]:.2f}; {a.samples} samples; {'anywhere' if a.anywhere else 'streets'}, "
          f"{a.density:g} per ha; previous = {a.previous_rev}; "
          f"median of {a.repeat} rounds x {a.ticks} crowds\n")
    print("| agents | pairs | previous (CPU ms/tick) | now (CPU ms/tick) | ratio | now: " + " / ".join(PARTS) + " (ms) | identical |")
    print("|---|---|---|---|---|---|---|")
    for n in (int(x) for x in a.agents.split(",")):
        ticks = [crowd(n, a.samples, a.density, a.noise, seed, streets=not a.anywhere) for seed in range(a.ticks)]
        for d in ticks:  # the constant-velocity path: the mean's first step repeated
            d["cv"] = (d["last"][:, None] + (d["mean"][:, :1] - d["last"][:, None]) * np.arange(1, STEPS + 1)[None, :, None]).astype(np.float32)
        for _, mod in versions:  # compile (or load) the kernels outside the timing
            tick(mod, ticks[0])
        totals = {name: [] for name, _ in versions}
        parts = []
        same = True
        for _ in range(a.repeat):
            for d in ticks:
                outs = {}
                for name, mod in versions:
                    ms, outs[name] = tick(mod, d)
                    totals[name].append(sum(ms))
                    if name == "now":
                        parts.append(ms)
                same &= all(np.array_equal(x, y, equal_nan=x.dtype.kind == "f") for x, y in zip(outs["previous"], outs["now"]))
        pairs = np.mean([len(conflicts.candidate_pairs(d["last"], d["cls"], conflicts.ConflictConfig())[0]) for d in ticks])
        prev, now = float(np.median(totals["previous"])), float(np.median(totals["now"]))
        split = " / ".join(f"{v:.2f}" for v in np.median(np.array(parts), axis=0))
        print(f"| {n:,} | {pairs:,.0f} | {prev:.1f} | {now:.1f} | {prev / now:.1f}x | {split} | {same} |", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
