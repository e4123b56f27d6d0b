#!/usr/bin/env python
"""Live-loop sampling cost per tick: ``sobol`` against ``calibrated`` (one process, alternating).

Times :func:`sfem_sumo.nets.gaussian.sample_paths` (the loop's sampling stage without the
mapping back to metres) on random raw outputs for A agents, K samples, 12 steps, one thread,
with the shipped SUMO checkpoint's calibration, and prints a table with the ratio::

    OMP_NUM_THREADS=1 .venv/bin/python tools/bench/bench_sampling.py --agents 500,900,2000 --repeat 30
"""

from __future__ import annotations

import argparse
import os
import time
from pathlib import Path

import torch

from sfem_sumo.checkpoint import load_checkpoint
from sfem_sumo.nets.gaussian import sample_paths

REPO = Path(__file__).resolve().parents[2]


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--checkpoint", type=Path, default=REPO / "model" / "sfem_gcn_sumo.pt")
    p.add_argument("--agents", default="500,900,2000")
    p.add_argument("--samples", type=int, default=20)
    p.add_argument("--repeat", type=int, default=30)
    a = p.parse_args()
    torch.set_num_threads(1)
    cal = load_checkpoint(a.checkpoint).calibration
    if cal is None:
        raise SystemExit(f"{a.checkpoint} has no sampling calibration")
    print(f"load average {os.getloadavg()[0]:.2f}; K = {a.samples}; best of {a.repeat}, ms per call")
    print("| agents | sobol | calibrated | ratio |\n|---|---|---|---|")
    for n in (int(x) for x in a.agents.split(",")):
        g = torch.Generator().manual_seed(0)
        raw = torch.randn((n, 12, 5), generator=g) * 0.3  # (A, T, 5)
        cls = torch.randint(0, 4, (n,), generator=g)
        best = {"sobol": float("inf"), "calibrated": float("inf")}
        for _ in range(a.repeat):
            for scheme in best:  # alternating, so drift of the machine's speed hits both
                t = time.perf_counter()
                sample_paths(raw, a.samples, g, 1.0, None, None, scheme, cal, cls)
                best[scheme] = min(best[scheme], (time.perf_counter() - t) * 1000)
        print(f"| {n:,} | {best['sobol']:.2f} | {best['calibrated']:.2f} | {best['calibrated'] / best['sobol']:.2f}x |")


if __name__ == "__main__":
    main()
