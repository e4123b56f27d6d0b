"""Benchmark of ``sfem-sumo run``: SUMO scenarios, synthetic crowds, partition exactness.

    OMP_NUM_THREADS=1 .venv/bin/python tools/bench_run.py --checkpoint model/sfem_gcn_sumo.pt

1. each bundled scenario for ``--sim-seconds`` (120) simulated seconds through
   :func:`sfem_sumo.closed_loop.run_closed_loop`: real-time factor, p50/p99 tick latency;
2. synthetic agents (100, 500, 2,000, 5,000) spread over a plane at ``--density`` agents per
   hectare, moving at walking to driving speeds: per-tick latency of :class:`ClosedLoop`
   (scoring + history + partition + model + CV), without SUMO;
3. exactness: all neighbourhoods in one padded batch vs each alone (must agree to float32
   resolution), and partitioned vs one-graph predictions for groups 10 km apart (SFEM-GCN has
   distance-independent edges, so these differ: the number says by how much).

Prints a table; ``--json`` writes the numbers. Also prints the machine's load average and a
fixed numpy reference timing, because the machine may be shared.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))

from sfem_sumo.closed_loop import ClosedLoop, RunConfig, prepare_out, run_closed_loop  # noqa: E402
from sfem_sumo.predict import Predictor  # noqa: E402
from sfem_sumo.sim.snapshot import Snapshot  # noqa: E402

SCENARIOS = ("crossroads", "roundabout", "campus", "bus_corridor")


def reference_ms() -> float:
    """A fixed single-thread numpy workload (256² matmul ×20), to compare machines/loads."""
    a = np.random.default_rng(0).random((256, 256))
    best = 1e9
    for _ in range(5):
        t = time.perf_counter()
        for _ in range(20):
            a @ a
        best = min(best, time.perf_counter() - t)
    return best * 1000


def synthetic_snapshots(n: int, ticks: int, density_per_ha: float, seed: int = 0):
    """n agents on a square plane (wrapping around), classes mixed, steady velocities."""
    rng = np.random.default_rng(seed)
    side = np.sqrt(n / density_per_ha * 1e4)  # metres
    cls = rng.choice(6, n, p=[0.4, 0.15, 0.3, 0.05, 0.05, 0.05])
    speed = np.array([1.3, 4.5, 9.0, 8.0, 3.0, 4.0])[cls] * rng.uniform(0.6, 1.2, n)
    ang = rng.uniform(0, 2 * np.pi, n)
    pos = rng.uniform(0, side, (n, 2))
    tid = np.arange(n, dtype=np.int64)
    ids = np.array([f"a{i}" for i in range(n)], dtype=object)
    for t in range(ticks):
        ang += rng.normal(0, 0.05, n)
        pos = (pos + 0.4 * speed[:, None] * np.stack([np.cos(ang), np.sin(ang)], 1)) % side
        yield Snapshot(time=0.4 * (t + 1), tick=t, agent_ids=ids, is_person=cls == 0, track_ids=tid,
                       xy=pos.copy(), speed=speed, heading=np.degrees(ang), class_id=cls)


def bench_synthetic(predictor, sizes, ticks, density, repeat=1):
    """Per size, ``repeat`` runs; the run with the lowest median latency is reported (on a shared
    machine that is the least disturbed one)."""
    rows = []
    for n in sizes:
        snaps = list(synthetic_snapshots(n, ticks, density))
        best = None
        for _ in range(repeat):
            loop = ClosedLoop(predictor, None)
            scenes = []
            for s in snaps:
                r = loop.process(s)
                if r.n_predicted:
                    scenes.append(r.n_scenes)
            used = [t for t in loop.ticks if t["n_predicted"]][2:]  # the first ones warm up allocators
            p50 = float(np.median([t["latency_ms"] for t in used]))
            if best is None or p50 < best[0]:
                best = (p50, loop, used, scenes)
        _, loop, used, scenes = best
        lat = np.array([t["latency_ms"] for t in used])
        cpu = np.array([t["cpu_ms"] for t in used])
        rows.append({"agents": n, "p50_ms": float(np.percentile(lat, 50)), "p99_ms": float(np.percentile(lat, 99)),
                     "mean_ms": float(lat.mean()), "cpu_p50_ms": float(np.percentile(cpu, 50)),
                     "cpu_p99_ms": float(np.percentile(cpu, 99)), "scenes": float(np.mean(scenes)),
                     "cpu_us_per_agent": float(np.percentile(cpu, 50)) * 1000 / n, "scored": loop.scorer.scored})
        r = rows[-1]
        print(f"  synthetic {n:5d} agents: wall p50 {r['p50_ms']:8.2f} ms p99 {r['p99_ms']:8.2f} ms | "
              f"cpu p50 {r['cpu_p50_ms']:8.2f} ms p99 {r['cpu_p99_ms']:8.2f} ms "
              f"({r['cpu_us_per_agent']:.1f} us/agent cpu, {r['scenes']:.0f} scenes)", flush=True)
    return rows


def bench_sumo(checkpoint, scenarios, seconds, radius, samples):
    rows = []
    for name in scenarios:
        cfg_path = REPO / "sumo_scenarios" / name / f"{name}.sumocfg"
        with tempfile.TemporaryDirectory() as tmp:
            out = Path(tmp) / "run"
            prepare_out(out, force=False)
            cfg = RunConfig(scenario=str(cfg_path), checkpoint=str(checkpoint), out=str(out), duration=seconds,
                            samples=samples, radius=radius, quiet=True)
            doc = run_closed_loop(cfg)
        n = [t["n_agents"] for t in doc["ticks"]]
        rows.append({"scenario": name, "radius": radius, "sim_s": doc["duration"], "wall_s": doc["wall_seconds"],
                     "rtf": doc["real_time_factor"], "p50_ms": doc["latency_ms"]["p50"],
                     "p99_ms": doc["latency_ms"]["p99"], "cpu_p50_ms": doc["cpu_ms"]["p50"],
                     "cpu_p99_ms": doc["cpu_ms"]["p99"], "mean_agents": float(np.mean(n)), "max_agents": int(max(n)),
                     "ADE": doc["overall"]["ADE"], "cv_ADE": doc["baseline_cv"]["overall"]["ADE"],
                     "mADE": doc["overall"].get("mADE"), "scored": doc["counts"]["scored"]})
        r = rows[-1]
        print(f"  {name:13s} radius {radius}: {r['sim_s']:.0f} s in {r['wall_s']:.1f} s = {r['rtf']:.1f}x real time, "
              f"p50 {r['p50_ms']:.2f} ms p99 {r['p99_ms']:.2f} ms (cpu p50 {r['cpu_p50_ms']:.2f} p99 {r['cpu_p99_ms']:.2f}), agents mean {r['mean_agents']:.0f} max {r['max_agents']}, "
              f"ADE {r['ADE']:.2f} (CV {r['cv_ADE']:.2f})", flush=True)
    return rows


def exactness(predictor):
    """Max abs differences (metres): batched vs alone; partitioned vs one graph (far groups)."""
    rng = np.random.default_rng(1)
    groups, size = 6, 7
    centres = np.stack([np.arange(groups) * 10_000.0, np.zeros(groups)], 1)  # 10 km apart
    scene = np.repeat(np.arange(groups), size)
    A = groups * size
    hist = centres[scene][:, None] + rng.uniform(0, 30, (A, 1, 2)) + np.cumsum(rng.normal(0.8, 0.5, (A, 8, 2)), 1)
    cls = rng.integers(0, 6, A)
    p0 = Predictor(predictor.model, predictor.data, samples=0, radius=20.0, max_scene=None)
    batched = p0.predict(hist, cls, scene=scene).mean
    alone = np.empty_like(batched)
    for s in range(groups):
        idx = np.flatnonzero(scene == s)
        alone[idx] = p0.predict(hist[idx], cls[idx], scene=np.zeros(len(idx))).mean
    one_graph = p0.predict(hist, cls, scene=np.zeros(A)).mean
    spread = np.abs(batched - hist[:, -1:, :]).max()
    return {"batched_vs_alone_m": float(np.abs(batched - alone).max()),
            "partitioned_vs_one_graph_m": float(np.abs(batched - one_graph).max()),
            "partitioned_vs_one_graph_mean_m": float(np.linalg.norm(batched - one_graph, axis=-1).mean()),
            "prediction_extent_m": float(spread)}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--checkpoint", type=Path, default=REPO / "model" / "sfem_gcn_sumo.pt")
    ap.add_argument("--sim-seconds", type=float, default=120.0)
    ap.add_argument("--scenarios", default=",".join(SCENARIOS))
    ap.add_argument("--sizes", default="100,500,2000,5000")
    ap.add_argument("--ticks", type=int, default=30, help="synthetic ticks per size (8 without predictions)")
    ap.add_argument("--density", type=float, default=25.0, help="synthetic agents per hectare (default 25)")
    ap.add_argument("--repeat", type=int, default=3, help="synthetic runs per size, the least disturbed reported")
    ap.add_argument("--samples", type=int, default=20)
    ap.add_argument("--radius", type=float, default=20.0)
    ap.add_argument("--compare-one-graph", action="store_true", help="also run the scenarios with --radius none")
    ap.add_argument("--skip-sumo", action="store_true")
    ap.add_argument("--json", type=Path, default=None)
    args = ap.parse_args()
    import torch

    torch.set_num_threads(1)
    if not args.checkpoint.is_file():
        print(f"checkpoint {args.checkpoint} not found (pass --checkpoint)", file=sys.stderr)
        return 2
    predictor = Predictor.from_checkpoint(args.checkpoint, samples=args.samples, radius=args.radius)
    env = {"load_average": os.getloadavg(), "cpus": os.cpu_count(), "reference_ms": reference_ms(),
           "command": " ".join(["tools/bench_run.py", *sys.argv[1:]]), "checkpoint": str(args.checkpoint)}
    print(f"machine: {env['cpus']} cpus, load average {env['load_average'][0]:.1f}, "
          f"reference workload {env['reference_ms']:.1f} ms", flush=True)
    result = {"env": env}
    print("exactness:", flush=True)
    result["exactness"] = exactness(predictor)
    print("  " + json.dumps(result["exactness"]), flush=True)
    print("synthetic (ClosedLoop, no SUMO):", flush=True)
    result["synthetic"] = bench_synthetic(
        predictor, [int(s) for s in args.sizes.split(",")], args.ticks, args.density, args.repeat
    )
    if not args.skip_sumo:
        print("SUMO scenarios:", flush=True)
        names = args.scenarios.split(",")
        result["sumo"] = bench_sumo(args.checkpoint, names, args.sim_seconds, args.radius, args.samples)
        if args.compare_one_graph:
            result["sumo_one_graph"] = bench_sumo(args.checkpoint, names, args.sim_seconds, None, args.samples)
    env["reference_ms_after"] = reference_ms()
    env["load_average_after"] = os.getloadavg()
    print(f"machine after: load average {env['load_average_after'][0]:.1f}, reference {env['reference_ms_after']:.1f} ms")
    if args.json:
        args.json.write_text(json.dumps(result, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
