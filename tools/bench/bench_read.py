#!/usr/bin/env python
"""SUMO's step and the reading of the agents per tick: per-agent subscriptions against libsumo's getters.

Each mode is a fresh libsumo run of the same config and seed (the command line ``run`` starts,
outputs off) for ``--seconds``, in 0.4 s ticks; the modes alternate ``--rounds`` times, and the
table gives the mean ms per tick over the busiest ticks (>= 90 % of the most agents):

- ``alone``: ``simulationStep`` only;
- ``subscriptions``: what ``run`` did before 2026-12-17, every departing vehicle subscribed to
  position, speed and angle (persons also to their vehicle), all results read each tick;
- ``getters``: the same values with ``getIDList`` and one getter call per value (``run`` now,
  :attr:`sfem_sumo.sim.SimConfig.libsumo_getters`).

    OMP_NUM_THREADS=1 .venv/bin/python tools/bench/bench_read.py /tmp/bologna/run_all_modes.sumocfg --rounds 3
"""

from __future__ import annotations

import argparse
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO))

from sfem_sumo.sim import SimConfig, Simulator  # noqa: E402
from sfem_sumo.sim.config import plan_outputs  # noqa: E402

MODES = ("alone", "subscriptions", "getters")


def one_run(cfg: Path, mode: str, seconds: float, seed: int) -> dict:
    """ms per tick of SUMO's step and of the reading, and the agents, per tick."""
    import libsumo as ls
    import traci.constants as tc

    sim = Simulator(SimConfig(str(cfg), seed=seed))
    with tempfile.TemporaryDirectory() as tmp:
        ls.start(sim.command() + list(plan_outputs(sim.info, Path(tmp)).args))
        try:
            t0 = ls.simulation.getTime()
            ls.simulation.subscribe([tc.VAR_DEPARTED_VEHICLES_IDS, tc.VAR_DEPARTED_PERSONS_IDS])
            step, read, agents = [], [], []
            V, P = ls.vehicle, ls.person
            for k in range(int(round(seconds / 0.4))):
                t = time.perf_counter()
                ls.simulationStep(round(t0 + (k + 1) * 0.4, 6))
                t1 = time.perf_counter()
                if mode == "subscriptions":
                    events = ls.simulation.getSubscriptionResults()
                    for v in events.get(tc.VAR_DEPARTED_VEHICLES_IDS, ()):
                        V.subscribe(v, [tc.VAR_POSITION, tc.VAR_SPEED, tc.VAR_ANGLE])
                    for p in events.get(tc.VAR_DEPARTED_PERSONS_IDS, ()):
                        P.subscribe(p, [tc.VAR_POSITION, tc.VAR_SPEED, tc.VAR_ANGLE, tc.VAR_VEHICLE])
                    V.getAllSubscriptionResults()
                    P.getAllSubscriptionResults()
                elif mode == "getters":
                    ls.simulation.getSubscriptionResults()
                    rows = [(*V.getPosition(v), V.getSpeed(v), V.getAngle(v)) for v in V.getIDList()]
                    rows += [(*P.getPosition(p), P.getSpeed(p), P.getAngle(p), P.getVehicle(p)) for p in P.getIDList()]
                t2 = time.perf_counter()
                step.append((t1 - t) * 1000.0)
                read.append((t2 - t1) * 1000.0)
                agents.append(V.getIDCount() + P.getIDCount())  # the same ticks count as busiest in every mode
        finally:
            ls.close()
    agents = np.array(agents)
    busy = agents >= 0.9 * agents.max()
    return {"step": float(np.mean(np.array(step)[busy])), "read": float(np.mean(np.array(read)[busy])),
            "agents": int(agents.max()), "busy": int(busy.sum())}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("config", type=Path)
    ap.add_argument("--seconds", type=float, default=300.0)
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--seed", type=int, default=0)
    a = ap.parse_args()
    print("| round | mode | agents max (busiest ticks) | SUMO step (ms) | read (ms) | step + read (ms) |")
    print("|---|---|---|---|---|---|")
    for r in range(a.rounds):
        for mode in MODES:
            x = one_run(a.config, mode, a.seconds, a.seed)
            print(f"| {r + 1} | {mode} | {x['agents']} ({x['busy']}) | {x['step']:.2f} | {x['read']:.2f} | "
                  f"{x['step'] + x['read']:.2f} |", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
