#!/usr/bin/env python
"""Benchmark of the conflict scoring per tick (``pair_probabilities``), now against a git revision.

A synthetic crowd at city density (``--density`` agents per hectare; a third vehicles, the rest
pedestrians and cyclists, moving at their speeds), K sampled futures of 12 steps (constant
velocity plus a random walk of ``--noise`` m per step), the candidate pairs of the grid search
within 50 m; the scoring of the current code and of ``--previous-rev`` (loaded from git) run
the same inputs, interleaved, and the table gives the median time of each and the ratio. Both
results are compared element by element (they must be identical).

Usage: OMP_NUM_THREADS=1 .venv/bin/python tools/bench/bench_conflicts.py [--agents 500,1000,2000]
           [--samples 20] [--density 25] [--repeat 5] [--previous-rev df9af03]
"""

from __future__ import annotations

import argparse
import os
import sys
import time
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO))

from revision import module_at  # noqa: E402 (tools/, this script's folder)

from sfem_sumo.classes import BIKER, CAR, PEDESTRIAN  # noqa: E402
from sfem_sumo.safety import conflicts  # noqa: E402


def crowd(n: int, k: int, density_per_ha: float, noise: float, seed: int = 0):
    """(samples (K, A, 12, 2), last (A, 2), class ids (A,)) of a synthetic crowd."""
    rng = np.random.default_rng(seed)
    side = np.sqrt(n / density_per_ha) * 100.0  # metres
    last = rng.uniform(0, side, (n, 2))
    cls = rng.choice([CAR, PEDESTRIAN, BIKER], size=n, p=[1 / 3, 1 / 2, 1 / 6])
    speed = np.where(cls == CAR, rng.uniform(0, 14, n), np.where(cls == BIKER, rng.uniform(2, 6, n), rng.uniform(0.5, 1.6, n)))
    heading = rng.uniform(0, 2 * np.pi, n)
    step = 0.4 * speed[:, None] * np.c_[np.cos(heading), np.sin(heading)]  # (A, 2) per 0.4 s
    mean = last[None, :, None] + step[None, :, None] * np.arange(1, 13)[None, None, :, None]  # (1, A, 12, 2)
    walk = rng.normal(0, noise, (k, n, 12, 2)).cumsum(2)
    return (mean + walk).astype(np.float32), last, cls


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--agents", default="500,1000,2000")
    ap.add_argument("--samples", type=int, default=20)
    ap.add_argument("--density", type=float, default=25.0)
    ap.add_argument("--noise", type=float, default=0.15, help="random-walk step of the samples (m)")
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--previous-rev", default="df9af03")
    a = ap.parse_args()
    previous = module_at(a.previous_rev, "sfem_sumo/safety/conflicts.py")
    cfg = conflicts.ConflictConfig()
    print(f"load average {os.getloadavg()[0]:.2f}; {a.samples} samples; previous = {a.previous_rev}\n")
    print("| agents | candidate pairs | pairs per agent | previous (ms) | now (ms) | ratio | identical |")
    print("|---|---|---|---|---|---|---|")
    for n in (int(x) for x in a.agents.split(",")):
        samples, last, cls = crowd(n, a.samples, a.density, a.noise)
        i, j, kind = conflicts.candidate_pairs(last, cls, cfg)
        times = {"previous": [], "now": []}
        outs = {}
        for _ in range(a.repeat):
            for name, mod in (("previous", previous), ("now", conflicts)):
                t0 = time.perf_counter()
                outs[name] = mod.pair_probabilities(samples, last, i, j, kind, mod.ConflictConfig())
                times[name].append((time.perf_counter() - t0) * 1e3)
        same = all(np.array_equal(outs["previous"][k], outs["now"][k], equal_nan=True) for k in ("prob", "severe", "ttc"))
        prev, now = float(np.median(times["previous"])), float(np.median(times["now"]))
        print(f"| {n:,} | {len(i):,} | {len(i) / n:.1f} | {prev:.1f} | {now:.1f} | {prev / now:.2f}x | {same} |", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
