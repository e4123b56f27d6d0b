"""How much slower SUMO's step (and a plain array sum) runs after a gap of other work.

Inside ``sfem-sumo run`` SUMO's step took about twice as long as in a tight loop of steps on
the development machine. This prints, for each gap length, the time of a ``simulationStep``
that follows that long a busy wait on a 32 KB array (no memory traffic of the process's own),
then the same for summing numpy arrays of 1, 4 and 16 MB: a step, or a sum, right after the
previous one finds its data in the caches; after a few milliseconds of anything else it does
not (on a shared machine, other tenants' work goes on meanwhile). Gap lengths alternate in
blocks of ticks within one SUMO run, so the machine's drift hits them all.

Usage (a copy of the scenario folder, never the shared one):

    OMP_NUM_THREADS=1 .venv/bin/python tools/bench/bench_gap.py /tmp/bologna/run_all_modes.sumocfg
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

from machine import busy_wait, reference_ms  # noqa: E402  (tools/, this script's folder)

from sfem_sumo.sim import SimConfig, Simulator  # noqa: E402
from sfem_sumo.sim.config import plan_outputs  # noqa: E402


def sumo_steps(cfg_path: Path, gaps: list[float], ticks: int, warm: int, block: int) -> dict[float, np.ndarray]:
    """ms of each ``simulationStep`` after each gap length (the first ``warm`` ticks skipped)."""
    import libsumo

    sim = Simulator(SimConfig(str(cfg_path), seed=0))
    times: dict[float, list[float]] = {g: [] for g in gaps}
    with tempfile.TemporaryDirectory() as tmp:
        libsumo.start(sim.command() + list(plan_outputs(sim.info, Path(tmp)).args))
        try:
            t0 = libsumo.simulation.getTime()
            for k in range(warm + ticks):
                gap = gaps[(k // block) % len(gaps)]
                busy_wait(gap)
                t = time.perf_counter()
                libsumo.simulationStep(round(t0 + (k + 1) * 0.4, 6))
                if k >= warm:
                    times[gap].append((time.perf_counter() - t) * 1000.0)
        finally:
            libsumo.close()
    return {g: np.array(v) for g, v in times.items()}


def array_sums(gaps: list[float], sizes_mb=(1, 4, 16), rounds: int = 200) -> dict[tuple[int, float], float]:
    """Median ms of ``a.sum()`` over an array of each size right after each gap length."""
    out = {}
    for mb in sizes_mb:
        a = np.ones(mb * 2**20 // 8)
        for gap in gaps:
            ts = []
            for _ in range(rounds):
                busy_wait(gap)
                t = time.perf_counter()
                a.sum()
                ts.append((time.perf_counter() - t) * 1000.0)
            out[mb, gap] = float(np.median(ts))
    return out


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("config", type=Path, help="a .sumocfg (run it from a copy of the scenario folder)")
    ap.add_argument("--gaps", default="0,1,3,6,10,20", help="gap lengths, ms (default 0,1,3,6,10,20)")
    ap.add_argument("--ticks", type=int, default=720, help="timed ticks (default 720)")
    ap.add_argument("--warm", type=int, default=250, help="ticks stepped first, untimed (default 250: 100 s)")
    ap.add_argument("--block", type=int, default=10, help="consecutive ticks per gap length (default 10)")
    args = ap.parse_args()
    gaps = [float(g) for g in args.gaps.split(",")]
    if not args.config.is_file():
        print(f"{args.config}: no such file", file=sys.stderr)
        return 2
    print(f"reference workload {reference_ms():.1f} ms (tools/bench/machine.py)", flush=True)
    steps = sumo_steps(args.config, gaps, args.ticks, args.warm, args.block)
    print(f"\nSUMO's step after a gap ({args.config.name}, ticks {args.warm + 1}-{args.warm + args.ticks}, "
          f"gap lengths in turn, {args.block} ticks each)\n")
    print("| gap (ms) | ticks | step mean (ms) | step p50 (ms) | p50 / no gap |\n|---|---|---|---|---|")
    base = float(np.median(steps[gaps[0]]))
    for g in gaps:
        p50 = float(np.median(steps[g]))
        print(f"| {g:g} | {len(steps[g])} | {steps[g].mean():.2f} | {p50:.2f} | {p50 / base:.2f}x |")
    sums = array_sums(gaps)
    print("\nnumpy `a.sum()` after a gap, median ms\n")
    print("| array | " + " | ".join(f"gap {g:g} ms" for g in gaps) + " |\n|---|" + "---|" * len(gaps))
    for mb in sorted({mb for mb, _ in sums}):
        print(f"| {mb} MB | " + " | ".join(f"{sums[mb, g]:.3f}" for g in gaps) + " |")
    print(f"\nreference workload after: {reference_ms():.1f} ms", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
