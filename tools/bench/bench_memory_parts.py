"""Resident memory of the loop's two big parts apart, on a real scenario: a table.

- ``simulator``: :class:`~sfem_sumo.sim.Simulator` stepping the scenario (with road context) and
  nothing else, RSS and agents every ``--every`` simulated seconds;
- ``predictor``: the checkpoint's predictor (road head included) on the scenario's tick with
  about ``--agents`` agents, ``--ticks`` times on a random subset of 45-100 % of them (the sizes
  change every tick, as in a run), RSS every ``--ticks // 6`` ticks.

RSS is this process's (``/proc/self/statm``); the predictor part runs after the simulator is
closed. Usage: OMP_NUM_THREADS=1 .venv/bin/python tools/bench/bench_memory_parts.py --scenario /tmp/bp/run_all_modes.sumocfg
"""

from __future__ import annotations

import argparse
import os

import numpy as np
import torch


def rss_mb() -> float:
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * os.sysconf("SC_PAGE_SIZE") / 1e6


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scenario", default="/tmp/bp/run_all_modes.sumocfg")
    ap.add_argument("--checkpoint", default="model/sfem_gcn_sumo.pt")
    ap.add_argument("--seconds", type=float, default=600.0, help="simulated seconds of the simulator part")
    ap.add_argument("--every", type=float, default=100.0, help="simulated seconds between two samples")
    ap.add_argument("--agents", type=int, default=660)
    ap.add_argument("--ticks", type=int, default=1200)
    args = ap.parse_args()
    torch.set_num_threads(1)
    from sfem_sumo.constants import TICK_SECONDS
    from sfem_sumo.predict import Predictor
    from sfem_sumo.sim import SimConfig, Simulator
    from sfem_sumo.sim.history import HistoryBuffer

    predictor = Predictor.from_checkpoint(args.checkpoint, samples=20)
    predictor.warm_up()
    history = HistoryBuffer(max(predictor.history_ticks, 8))
    print(f"{'part':<10} {'at':>10} {'agents':>7} {'RSS MB':>8}")
    print(f"{'start':<10} {'':>10} {'':>7} {rss_mb():>8.1f}", flush=True)
    tick_at, hist, road = None, None, None
    every = max(1, round(args.every / TICK_SECONDS))
    with Simulator(SimConfig(args.scenario, seed=0, road_context=True)) as sim:
        for i in range(1, round(args.seconds / TICK_SECONDS) + 1):
            snap = sim.step()
            history.update(snap)
            if hist is None and len(snap) >= args.agents:  # the predictor part's tick
                hist = history.get(predictor.history_ticks)
                road = snap.road.take(np.searchsorted(snap.track_ids, hist.track_ids))
                tick_at = snap.time
            if i % every == 0:
                print(f"{'simulator':<10} {f'{i * TICK_SECONDS:.0f} s':>10} {len(snap):>7} {rss_mb():>8.1f}", flush=True)
            if sim.is_over:
                break
    if hist is None:
        print(f"no tick with {args.agents} agents within {args.seconds:g} s")
        return
    rng = np.random.default_rng(0)
    n_all = len(hist.xy)
    for t in range(1, args.ticks + 1):
        n = int(rng.integers(int(0.45 * n_all), n_all + 1))
        rows = np.sort(rng.choice(n_all, n, replace=False))
        predictor.predict(hist.xy[rows] + rng.normal(0, 0.01, (n, 1, 2)), hist.class_id[rows], road=road.take(rows))
        if t % max(1, args.ticks // 6) == 0:
            print(f"{'predictor':<10} {f'tick {t}':>10} {n:>7} {rss_mb():>8.1f}", flush=True)
    print(f"(the predictor's agents: the tick at {tick_at:.1f} s, {n_all} predicted)")


if __name__ == "__main__":
    main()
