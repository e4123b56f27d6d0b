#!/usr/bin/env python3
"""Benchmark: simulated seconds per wall second for each bundled scenario.

Two modes per scenario, each in a fresh spawned process (libsumo: one simulation per process):

- ``sumo``: SUMO alone - start, advance in 0.4 s ticks with no subscriptions, close;
- ``record``: what ``sfem-sumo generate`` does for one seed - start, subscribe, build a
  Snapshot every tick, write the trajectory file.

Usage::

    python tools/bench/bench_generate.py [--duration 600] [--seed 0] [--only NAME ...]
"""

from __future__ import annotations

import argparse
import sys
import tempfile
import time
from concurrent.futures import ProcessPoolExecutor
from multiprocessing import get_context
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
if str(REPO) not in sys.path:
    sys.path.insert(0, str(REPO))

SCENARIOS = ("crossroads", "roundabout", "campus", "bus_corridor")


def sumo_alone(sumocfg: str, seed: int, duration: float) -> float:
    """Wall seconds to start, run ``duration`` s in 0.4 s ticks without recording, and close."""
    from sfem_sumo.sim import TICK_SECONDS, SimConfig, Simulator

    t = time.perf_counter()
    sim = Simulator(SimConfig(sumocfg, seed=seed, extra_args=("--no-warnings", "true")))
    with sim:
        module = sim.module  # raw stepping, no agent subscriptions
        t0 = sim.time
        for k in range(1, int(round(duration / TICK_SECONDS)) + 1):
            module.simulationStep(round(t0 + k * TICK_SECONDS, 6))
    return time.perf_counter() - t


def record(sumocfg: str, seed: int, duration: float) -> tuple[float, int]:
    """Wall seconds of one ``generate`` seed (start, snapshots, file write) and rows written."""
    from sfem_sumo.generate import SeedJob, simulate_seed
    from sfem_sumo.sim import SimConfig, Simulator

    sim = Simulator(SimConfig(sumocfg))
    with tempfile.TemporaryDirectory() as tmp:
        job = SeedJob(
            sumocfg=sumocfg,
            seed=seed,
            begin=sim.info.begin,
            duration=duration,
            out_file=str(Path(tmp) / "seed.txt"),
            stats_file=str(Path(tmp) / "seed.json"),
            backend="libsumo",
            step_length=sim.step_length,
        )
        t = time.perf_counter()
        stats = simulate_seed(job)
        return time.perf_counter() - t, sum(stats["rows"].values())


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--duration", type=float, default=600.0, help="simulated seconds")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--only", nargs="*", choices=SCENARIOS, default=None)
    args = parser.parse_args(argv)
    ctx = get_context("spawn")
    print(f"simulated {args.duration:g} s per run, seed {args.seed}; sim-s per wall-s")
    print(f"{'scenario':<14} {'step':>5} {'sumo alone':>11} {'recording':>10} {'rows':>8}")
    for name in args.only or SCENARIOS:
        cfg = str(REPO / "sumo_scenarios" / name / f"{name}.sumocfg")
        with ProcessPoolExecutor(1, mp_context=ctx) as pool:
            alone = pool.submit(sumo_alone, cfg, args.seed, args.duration).result()
        with ProcessPoolExecutor(1, mp_context=ctx) as pool:
            rec, rows = pool.submit(record, cfg, args.seed, args.duration).result()
        from sfem_sumo.sim import read_sumocfg

        step = read_sumocfg(cfg).step_length
        print(
            f"{name:<14} {step:>5g} {args.duration / alone:>11.0f} {args.duration / rec:>10.0f} "
            f"{rows:>8d}",
            flush=True,
        )
    return 0


if __name__ == "__main__":
    sys.exit(main())
