"""Benchmark of ``sfem-sumo run``: SUMO scenarios, synthetic crowds, partition exactness.

    OMP_NUM_THREADS=1 .venv/bin/python tools/bench/bench_run.py --checkpoint model/sfem_gcn_sumo.pt

1. each bundled scenario for ``--sim-seconds`` (120) simulated seconds through
   :func:`sfem_sumo.closed_loop.run_closed_loop`: real-time factor, p50/p99 tick latency, the
   crowd's density (neighbours within 20 m per agent) and the time per tick outside the loop
   (SUMO + file writing); then one dense crowd, ``--dense campus:8`` = campus with SUMO's
   ``--scale 8`` (eight times the demand);
2. synthetic agents (100, 500, 2,000, 5,000) spread over a plane at ``--density`` agents per
   hectare, moving at walking to driving speeds: per-tick latency of :class:`ClosedLoop`
   (scoring + history + partition + model + CV), without SUMO; the edge-list forward pass
   (default) and the padded one it replaced run the same ticks, interleaved, and each row gives
   its CPU time as a ratio to the first variant (``--also CKPT`` adds checkpoints,
   ``--compare-reference`` the same checkpoint without the compiled kernels);
3. exactness on one synthetic tick: edge-list vs padded forward on the same neighbourhoods, and
   the neighbourhoods ``run`` uses vs one dense graph over all agents (exact for a checkpoint
   with an interaction radius; not for one without);
4. ``--pipeline CFG``: how much the two processes of ``run --workers 2`` overlap: per round SUMO
   alone, the serial loop (``--workers 1``) and the pipelined one (``--workers 2``) on the same
   seed and seconds, in alternating order (the machine's speed drifts), each as real time
   (simulated seconds over the tick loop's wall time, ``loop_seconds``: without the start and
   the folder's final merge); the ratios pipelined/serial, and the share of
   the ideal saving the pipeline realises (serial tick minus the larger of its SUMO and
   prediction parts). ``--rounds`` rounds; run it more than once for the spread.

Prints a table; ``--json`` writes the numbers. Also prints the machine's load average and a
fixed numpy reference timing, because the machine may be shared.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO))

from machine import busy_wait, reference_ms  # noqa: E402  (tools/, this script's folder)

from sfem_sumo.closed_loop import ClosedLoop, RunConfig, prepare_out, run_closed_loop  # noqa: E402
from sfem_sumo.predict import Predictor  # noqa: E402
from sfem_sumo.sim.snapshot import Snapshot  # noqa: E402

SCENARIOS = ("crossroads", "roundabout", "campus", "bus_corridor")


def synthetic_snapshots(n: int, ticks: int, density_per_ha: float, seed: int = 0):
    """n agents on a square plane (bouncing off its edges), classes mixed, steady velocities."""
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
        pos = pos + 0.4 * speed[:, None] * np.stack([np.cos(ang), np.sin(ang)], 1)
        low, high = pos < 0, pos > side  # bounce off the edges (no jumps in the tracks)
        pos = np.where(low, -pos, np.where(high, 2 * side - pos, pos))
        ang = np.where(low[:, 0] | high[:, 0], np.pi - ang, ang)
        ang = np.where(low[:, 1] | high[:, 1], -ang, ang)
        yield Snapshot(time=0.4 * (t + 1), tick=t, agent_ids=ids, is_person=cls == 0, track_ids=tid,
                       xy=pos.copy(), speed=speed, heading=np.degrees(ang), class_id=cls)


def replayed_snapshots(tracks_parquet: Path, busiest_share: float = 0.0):
    """The ticks of a finished run again, from its ``tracks.parquet`` (positions, track ids,
    classes; speed and heading, which the loop does not use, are 0), oldest first. With
    ``busiest_share`` > 0 only the stretch from 20 ticks before the first tick with at least that
    share of the run's most agents to its last such tick."""
    import pandas as pd

    from sfem_sumo.classes import CLASS_NAMES, PEDESTRIAN

    t = pd.read_parquet(tracks_parquet, columns=["time", "agent_id", "track_id", "class", "x", "y"])
    class_of = {name: i for i, name in enumerate(CLASS_NAMES)}
    frames = [f for _, f in t.groupby("time", sort=True)]
    if busiest_share > 0:
        n = np.array([len(f) for f in frames])
        busy = np.flatnonzero(n >= busiest_share * n.max())
        frames = frames[max(0, busy[0] - 20) : busy[-1] + 1]
    for tick, f in enumerate(frames):
        cls = f["class"].map(class_of).to_numpy(np.int64)
        yield Snapshot(time=float(f["time"].iloc[0]), tick=tick, agent_ids=f["agent_id"].to_numpy(object),
                       is_person=cls == PEDESTRIAN, track_ids=f["track_id"].to_numpy(np.int64),
                       xy=f[["x", "y"]].to_numpy(np.float64), speed=np.zeros(len(f)), heading=np.zeros(len(f)),
                       class_id=cls)


def bench_synthetic(predictors: dict, sizes, ticks, density, repeat=1, replay: Path | None = None):
    """Per size, every variant of ``predictors`` (name -> Predictor) runs the same snapshots,
    interleaved tick by tick (so a change of machine load hits all variants alike); ``repeat``
    runs, the one with the lowest median latency per variant reported. Returns rows per
    (variant, size) with the CPU-time ratio to the first variant."""
    rows = []
    names = list(predictors)
    for n in sizes if replay is None else [0]:
        snaps = list(synthetic_snapshots(n, ticks, density)) if replay is None else list(replayed_snapshots(replay, 0.9))
        n = n or max(len(x) for x in snaps)
        best: dict = {}
        for _ in range(repeat):
            loops = {k: ClosedLoop(p, None) for k, p in predictors.items()}
            scenes = {k: [] for k in names}
            for s in snaps:
                for k in names:
                    r = loops[k].process(s)
                    if r.n_predicted:
                        scenes[k].append(r.n_scenes)
            for k in names:
                used = [t for t in loops[k].ticks if t["n_predicted"]][2:]  # the first ones warm up allocators
                p50 = float(np.median([t["cpu_ms"] for t in used]))
                if k not in best or p50 < best[k][0]:
                    best[k] = (p50, loops[k], used, scenes[k])
        base = None
        for k in names:
            _, loop, used, sc = best[k]
            lat = np.array([t["latency_ms"] for t in used])
            cpu = np.array([t["cpu_ms"] for t in used])
            cpu50 = float(np.percentile(cpu, 50))
            base = cpu50 if base is None else base
            rows.append({"variant": k, "agents": n, "p50_ms": float(np.percentile(lat, 50)),
                         "p99_ms": float(np.percentile(lat, 99)), "mean_ms": float(lat.mean()), "cpu_p50_ms": cpu50,
                         "cpu_p99_ms": float(np.percentile(cpu, 99)), "scenes": float(np.mean(sc)),
                         "cpu_us_per_agent": cpu50 * 1000 / n, "scored": loop.scorer.scored,
                         "ratio_to_first": cpu50 / base, "ADE": loop.scorer.model_acc.summary()["overall"]["ADE"],
                         "stages": loop.stages.summary()})
            r = rows[-1]
            print(f"  {k:>22s} {n:5d} agents: wall p50 {r['p50_ms']:8.2f} ms p99 {r['p99_ms']:8.2f} ms | "
                  f"cpu p50 {r['cpu_p50_ms']:8.2f} ms p99 {r['cpu_p99_ms']:8.2f} ms "
                  f"({r['cpu_us_per_agent']:.1f} us/agent, {r['scenes']:.0f} scenes, x{r['ratio_to_first']:.2f} of {names[0]})",
                  flush=True)
            print("      stages, p50 ms per tick: " + " | ".join(
                f"{name} {v['p50']:.2f}" for name, v in r["stages"].items() if v["p50"] >= 0.01), flush=True)
    return rows


def close_pairs_per_agent(tracks_parquet: Path, radius: float, every: int = 10) -> float:
    """Mean number of agents within ``radius`` of an agent (every ``every``-th tick of a run):
    how dense the crowd is, i.e. how many graph edges the model has per agent."""
    import pandas as pd

    from sfem_sumo.partition import close_pairs

    tracks = pd.read_parquet(tracks_parquet, columns=["time", "x", "y"])
    counts = []
    for k, (_, frame) in enumerate(tracks.groupby("time", sort=True)):
        if k % every == 0 and len(frame) > 1:
            i, _ = close_pairs(frame[["x", "y"]].to_numpy(), radius)
            counts.append(2 * len(i) / len(frame))
    return float(np.mean(counts)) if counts else 0.0


def bench_sumo(checkpoint, scenarios, seconds, radius, samples, threads=1, sumo_args=()):
    rows = []
    for name in scenarios:
        cfg_path = REPO / "sumo_scenarios" / name / f"{name}.sumocfg"
        with tempfile.TemporaryDirectory() as tmp:
            out = Path(tmp) / "run"
            prepare_out(out, force=False)
            cfg = RunConfig(scenario=str(cfg_path), checkpoint=str(checkpoint), out=str(out), duration=seconds,
                            samples=samples, radius=radius, quiet=True, threads=threads,
                            sumo_args=tuple(sumo_args))
            doc = run_closed_loop(cfg)
            pairs_per_agent = close_pairs_per_agent(out / "tracks.parquet", radius or 20.0)
        n = [t["n_agents"] for t in doc["ticks"]]
        loop_s = sum(t["latency_ms"] for t in doc["ticks"]) / 1000.0
        rows.append({"scenario": name + ("" if not sumo_args else " " + " ".join(sumo_args)), "radius": radius,
                     "close_pairs_per_agent": pairs_per_agent,
                     "outside_loop_ms_per_tick": (doc["wall_seconds"] - loop_s) * 1000.0 / max(1, len(doc["ticks"])), "sim_s": doc["duration"], "wall_s": doc["wall_seconds"],
                     "rtf": doc["real_time_factor"], "p50_ms": doc["latency_ms"]["p50"],
                     "p99_ms": doc["latency_ms"]["p99"], "cpu_p50_ms": doc["cpu_ms"]["p50"],
                     "cpu_p99_ms": doc["cpu_ms"]["p99"], "mean_agents": float(np.mean(n)), "max_agents": int(max(n)),
                     "ADE": doc["overall"]["ADE"], "cv_ADE": doc["baseline_cv"]["overall"]["ADE"],
                     "mADE": doc["overall"].get("mADE"), "scored": doc["counts"]["scored"]})
        r = rows[-1]
        print(f"  {name:13s} radius {radius}: {r['sim_s']:.0f} s in {r['wall_s']:.1f} s = {r['rtf']:.1f}x real time, "
              f"p50 {r['p50_ms']:.2f} ms p99 {r['p99_ms']:.2f} ms (cpu p50 {r['cpu_p50_ms']:.2f} p99 {r['cpu_p99_ms']:.2f}), agents mean {r['mean_agents']:.0f} max {r['max_agents']}, "
              f"ADE {r['ADE']:.2f} (CV {r['cv_ADE']:.2f}); {r['close_pairs_per_agent']:.1f} neighbours within 20 m per agent; SUMO + writing {r['outside_loop_ms_per_tick']:.1f} ms per tick", flush=True)
    return rows


# ============================================================================ city scale


class RssSampler:
    """Resident memory of this process, sampled every ``every`` seconds on a helper thread."""

    def __init__(self, every: float = 0.5):
        import threading

        self.every = every
        self.samples: list[tuple[float, float]] = []  # (perf_counter, MB)
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._run, daemon=True)

    @staticmethod
    def rss_mb() -> float:
        with open("/proc/self/statm") as f:
            return int(f.read().split()[1]) * os.sysconf("SC_PAGE_SIZE") / 2**20

    def _run(self):
        while not self._stop.is_set():
            self.samples.append((time.perf_counter(), self.rss_mb()))
            self._stop.wait(self.every)

    def __enter__(self):
        self._thread.start()
        return self

    def __exit__(self, *exc):
        self._stop.set()
        self._thread.join()


def sumo_alone(cfg_path: Path, seconds: float, seed: int, sumo_args=(), gap_ms: float = 0.0,
               block: int = 25) -> dict:
    """SUMO by itself in this process: the same command line ``run`` starts (outputs switched
    off), a plain ``simulationStep`` loop to each 0.4 s tick; ms per tick and agents per tick.

    ``gap_ms`` > 0: in alternate blocks of ``block`` ticks, the process busy-waits that long
    between two steps on a 32 KB array (no memory traffic of its own; not timed), as the loop's
    own work separates SUMO's steps; ``gapped`` marks the ticks whose step came after a gap.
    Both kinds of tick come from the same run, interleaved, so the machine's drift hits both.
    On the development machine a step after a 10 ms gap took about twice as long as one right
    after the previous step, whatever filled the gap (docs/run.md, "SUMO's step inside the loop").
    """
    import libsumo

    from sfem_sumo.sim import SimConfig, Simulator
    from sfem_sumo.sim.config import plan_outputs

    sim = Simulator(SimConfig(str(cfg_path), seed=seed, extra_args=tuple(sumo_args)))
    with tempfile.TemporaryDirectory() as tmp:
        libsumo.start(sim.command() + list(plan_outputs(sim.info, Path(tmp)).args))
        try:
            t0 = libsumo.simulation.getTime()
            ms, agents, gapped = [], [], []
            for k in range(int(round(seconds / 0.4))):
                gap = gap_ms > 0 and (k // block) % 2 == 1
                if gap:
                    busy_wait(gap_ms)
                t = time.perf_counter()
                libsumo.simulationStep(round(t0 + (k + 1) * 0.4, 6))
                ms.append((time.perf_counter() - t) * 1000.0)
                agents.append(libsumo.vehicle.getIDCount() + libsumo.person.getIDCount())
                gapped.append(gap)
        finally:
            libsumo.close()
    return {"ms": np.array(ms), "agents": np.array(agents), "gapped": np.array(gapped, dtype=bool)}


def bench_city(cfg_path: Path, checkpoint: Path, scales, seconds: float, samples: int, threads: int = 1,
               seed: int = 0, gap_ms: float = 10.0) -> list[dict]:
    """A real city config at each SUMO ``--scale``: SUMO alone, then ``sfem-sumo run`` (prediction,
    scoring, writing) on the same seed and seconds, in this process; per stage p50/p99 ms per tick
    over the busiest ticks (>= 90 % of the run's most agents), real-time factors, close pairs per
    agent and resident memory. ``gap_ms``: SUMO alone is also timed with that long a gap between
    its steps (:func:`sumo_alone`), as inside the loop."""
    rows = []
    for scale in scales:
        extra = () if float(scale) == 1 else ("--scale", str(scale))
        alone = sumo_alone(cfg_path, seconds, seed, extra, gap_ms)
        with tempfile.TemporaryDirectory() as tmp:
            out = Path(tmp) / "run"
            prepare_out(out, force=False)
            rss_before = RssSampler.rss_mb()
            cfg = RunConfig(scenario=str(cfg_path), checkpoint=str(checkpoint), out=str(out), duration=seconds,
                            samples=samples, quiet=True, threads=threads, seed=seed, sumo_args=extra)
            with RssSampler() as rss:
                doc = run_closed_loop(cfg)
            pairs = close_pairs_per_agent(out / "tracks.parquet", 20.0)
        agents = np.array([t["n_agents"] for t in doc["ticks"]])
        busiest = doc["stages_ms_busiest"]
        stages = busiest["stages"]
        busy_alone = alone["agents"] >= 0.9 * alone["agents"].max()
        sumo_ms = float(np.mean(alone["ms"][busy_alone & ~alone["gapped"]]))
        gapped_ms = float(np.mean(alone["ms"][busy_alone & alone["gapped"]])) if alone["gapped"].any() else None
        tick_ms = sum(v["mean"] for v in stages.values())
        outside = sum(v["mean"] for k, v in stages.items() if k not in ("sumo", "model"))
        mem = np.array([m for _, m in rss.samples])
        third = max(1, len(mem) // 3)
        rows.append({
            "scale": scale, "sim_s": seconds, "max_agents": int(agents.max()), "mean_agents": float(agents.mean()),
            "busiest_ticks": busiest["ticks"], "busiest_min_agents": busiest["min_agents"],
            "close_pairs_per_agent": pairs,
            "sumo_alone_ms": sumo_ms, "sumo_alone_rtf_busiest": 400.0 / sumo_ms,
            "sumo_alone_after_gap_ms": gapped_ms, "gap_ms": gap_ms,
            "ratio_to_sumo_alone_after_gap": None if gapped_ms is None else tick_ms / gapped_ms,
            "sumo_alone_rtf_run": 400.0 / float(np.mean(alone["ms"][~alone["gapped"]])),
            "tick_ms": tick_ms, "rtf_busiest": 400.0 / tick_ms, "rtf_run": doc["real_time_factor"],
            "ratio_to_sumo_alone": tick_ms / sumo_ms, "outside_model_and_sumo_share": outside / tick_ms,
            "stages": stages, "stages_all_ticks": doc["stages_ms"],
            "rss_before_mb": rss_before, "rss_peak_mb": float(mem.max()),
            "rss_per_1000_agents_mb": (float(mem.max()) - rss_before) / agents.max() * 1000.0,
            "rss_first_third_mb": float(mem[:third].max()), "rss_last_third_mb": float(mem[-third:].max()),
            "ADE": doc["overall"]["ADE"], "cv_ADE": doc["baseline_cv"]["overall"]["ADE"],
        })
        r = rows[-1]
        print(f"  scale {scale}: {seconds:.0f} s, agents max {r['max_agents']} (busiest {r['busiest_ticks']} ticks "
              f">= {r['busiest_min_agents']}), {pairs:.1f} neighbours within 20 m per agent", flush=True)
        print(f"    SUMO alone {sumo_ms:.2f} ms/tick = {r['sumo_alone_rtf_busiest']:.0f}x | full loop {tick_ms:.2f} ms/tick "
              f"= {r['rtf_busiest']:.1f}x (whole run {r['rtf_run']:.1f}x), {r['ratio_to_sumo_alone']:.1f}x SUMO alone; "
              f"outside model and SUMO {100 * r['outside_model_and_sumo_share']:.0f} %", flush=True)
        if gapped_ms is not None:
            print(f"    SUMO alone with {gap_ms:g} ms between steps: {gapped_ms:.2f} ms/tick = {400.0 / gapped_ms:.0f}x; "
                  f"full loop {tick_ms / gapped_ms:.1f}x that (the loop's SUMO stage: p50 {stages['sumo']['p50']:.2f} ms)",
                  flush=True)
        print("    " + " | ".join(f"{k} {v['p50']:.2f}/{v['p99']:.2f}" for k, v in stages.items()) + "  (p50/p99 ms)")
        print(f"    RSS {r['rss_before_mb']:.0f} MB before, peak {r['rss_peak_mb']:.0f} MB "
              f"({r['rss_per_1000_agents_mb']:.0f} MB per 1,000 agents above the start); "
              f"first/last third of the run {r['rss_first_third_mb']:.0f}/{r['rss_last_third_mb']:.0f} MB", flush=True)
    return rows


#: the simulator's own stages of a tick (the rest is the prediction side's)
SUMO_STAGES = ("sumo", "read", "snapshot")


def _loop_run(cfg_path: Path, checkpoint: Path, seconds: float, samples: int, workers: int, seed: int,
              sumo_args=(), conflicts: bool = False) -> dict:
    """One ``run`` in this process (no report: it is not part of the loop); its metrics."""
    import sfem_sumo.closed_loop as closed_loop
    from sfem_sumo.safety.cli import run_one

    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "run"
        lock = prepare_out(out, force=False)
        cfg = RunConfig(scenario=str(cfg_path), checkpoint=str(checkpoint), out=str(out), duration=seconds,
                        samples=samples, quiet=True, seed=seed, sumo_args=tuple(sumo_args), workers=workers,
                        conflicts=conflicts)
        write_report, closed_loop._write_report = closed_loop._write_report, lambda out: None
        try:
            doc = run_one(cfg)
        finally:
            closed_loop._write_report = write_report
            lock.release()
    return doc


_PROBE = ("import time, numpy as np; a = np.random.default_rng(0).random((192, 192)); t = time.perf_counter()\n"
          "for _ in range(400): a @ a\nprint(time.perf_counter() - t)")


def parallelism(copies: int = 2) -> float:
    """How many cores this process can really get now: a fixed workload (one thread) timed
    alone, then ``copies`` of it at once; ``copies`` x alone / together (2.0: two free cores,
    1.0: the second one is taken by other work)."""
    def run(n: int) -> float:
        procs = [subprocess.Popen([sys.executable, "-c", _PROBE], stdout=subprocess.PIPE, text=True,
                                  env=os.environ | {"OMP_NUM_THREADS": "1"}) for _ in range(n)]
        return float(np.mean([float(p.communicate()[0]) for p in procs]))

    alone = run(1)
    return copies * alone / run(copies)


def bench_pipeline(cfg_path: Path, checkpoint: Path, seconds: float, samples: int, rounds: int, seed: int = 0,
                   sumo_args=(), conflicts: bool = False) -> list[dict]:
    """SUMO alone, the serial loop and the pipelined loop, interleaved over ``rounds`` rounds
    (the order of the two loops alternates); see the module docstring, item 4."""
    rows = []
    for r in range(rounds):
        row = {"round": r + 1, "cores_available": parallelism()}
        alone = sumo_alone(cfg_path, seconds, seed, sumo_args)
        row["sumo_alone_x"] = seconds / (alone["ms"].sum() / 1000.0)
        for workers in ((1, 2) if r % 2 == 0 else (2, 1)):
            doc = _loop_run(cfg_path, checkpoint, seconds, samples, workers, seed, sumo_args, conflicts)
            ticks = len(doc["ticks"])
            st = doc["stages_ms"]
            sumo_ms = sum(st[k]["mean"] for k in SUMO_STAGES if k in st)
            # the tick loop's own time (the folder's final merge and the start are not in it)
            row[workers] = {"x": doc["duration"] / doc["loop_seconds"], "tick_ms": 1000.0 * doc["loop_seconds"] / ticks,
                            "x_whole_run": doc["real_time_factor"],
                            "sumo_ms": sumo_ms, "prediction_ms": sum(v["mean"] for k, v in st.items() if k not in SUMO_STAGES),
                            "max_agents": max(t["n_agents"] for t in doc["ticks"]), "ticks": ticks,
                            "pipeline": doc["pipeline"]}
        ser, pipe = row[1], row[2]
        ideal = max(ser["sumo_ms"], ser["tick_ms"] - ser["sumo_ms"])  # ms a tick with perfect overlap
        row["speedup"] = pipe["x"] / ser["x"]
        row["ideal_speedup"] = ser["tick_ms"] / ideal
        row["saving_realised"] = (ser["tick_ms"] - pipe["tick_ms"]) / (ser["tick_ms"] - ideal)
        row["sumo_slowdown_in_pipeline"] = pipe["sumo_ms"] / ser["sumo_ms"]
        rows.append(row)
        print(f"  round {r + 1}: {row['cores_available']:.2f} cores free for two processes (a fixed workload, "
              "twice at once vs alone)", flush=True)
        print(f"    SUMO alone {row['sumo_alone_x']:.0f}x | serial {ser['x']:.1f}x "
              f"({ser['tick_ms']:.2f} ms/tick: SUMO {ser['sumo_ms']:.2f}, prediction side {ser['tick_ms'] - ser['sumo_ms']:.2f}) | "
              f"pipelined {pipe['x']:.1f}x ({pipe['tick_ms']:.2f} ms/tick; SUMO in it {pipe['sumo_ms']:.2f}, "
              f"prediction process {pipe['prediction_ms']:.2f}) | speedup {row['speedup']:.2f} of an ideal "
              f"{row['ideal_speedup']:.2f} ({100 * row['saving_realised']:.0f} % of the ideal saving); "
              f"agents max {ser['max_agents']}", flush=True)
        q = pipe["pipeline"]
        print(f"    per tick: SUMO's side sends {q['send_ms']:.2f} ms and waits {q['wait_ms']:.2f} ms; the prediction "
              f"process waits {q['worker_idle_ms']:.2f} ms, reads {q['worker_recv_ms']:.2f} ms and works "
              f"{q['worker_busy_ms']:.2f} ms", flush=True)
    sp = np.array([r["speedup"] for r in rows])
    print(f"  pipelined/serial over {len(rows)} rounds: {sp.min():.2f}-{sp.max():.2f} (median {np.median(sp):.2f})", flush=True)
    return rows


def bench_memory(predictor, agents: int, ticks: int, density: float, every: int = 500) -> list[dict]:
    """Resident memory over a long run without SUMO: ``agents`` synthetic agents for ``ticks``
    ticks through :class:`ClosedLoop` and a :class:`RunWriter` committing every 50 ticks, as
    ``run`` does; RSS every ``every`` ticks."""
    from sfem_sumo.run_folder import RunWriter

    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        loop = ClosedLoop(predictor, RunWriter(Path(tmp)))
        t0 = time.perf_counter()
        for k, snap in enumerate(synthetic_snapshots(agents, ticks, density), start=1):
            loop.process(snap)
            if k % 50 == 0:
                loop.writer.commit({"ticks": loop.ticks}, loop.scorer.pending)
            if k % every == 0:
                rows.append({"tick": k, "sim_s": 0.4 * k, "rss_mb": RssSampler.rss_mb(), "wall_s": time.perf_counter() - t0})
                print(f"  tick {k:6d} ({0.4 * k / 60:5.1f} min simulated): RSS {rows[-1]['rss_mb']:7.1f} MB", flush=True)
        loop.writer.wait()
    return rows


def exactness(predictor, n_agents: int = 300, density: float = 25.0):
    """Max/mean abs differences (metres) of mean predictions on one synthetic tick of
    ``n_agents`` agents: the edge-list forward vs the padded one on the same neighbourhoods, and
    the neighbourhoods ``run`` uses vs one dense graph over all agents."""
    snaps = list(synthetic_snapshots(n_agents, 8, density, seed=2))
    hist = np.stack([s.xy for s in snaps], axis=1)  # (A, 8, 2)
    cls = snaps[-1].class_id
    model, data = predictor.model, predictor.data

    def make(**kw):
        p = Predictor(model, data, samples=0, radius=predictor.radius, max_scene=predictor.max_scene, **kw)
        p.always_partition = predictor.always_partition
        return p

    parts = make(flat=predictor._use_flat()).predict(hist, cls)
    padded = make(flat=False).predict(hist, cls, scene=parts.scene)
    one = Predictor(model, data, samples=0, radius=None, flat=False).predict(hist, cls, scene=np.zeros(len(hist), np.int64))
    gap = np.linalg.norm(parts.mean - one.mean, axis=-1)  # (A, T)
    return {"agents": int(len(hist)), "neighbourhoods": int(parts.n_scenes),
            "interaction_radius_m": predictor.interaction_radius_m,
            "edge_list_vs_padded_m": float(np.abs(parts.mean - padded.mean).max()),
            "partitioned_vs_one_graph_m": float(gap.max()),
            "partitioned_vs_one_graph_mean_m": float(gap.mean()),
            "prediction_extent_m": float(np.abs(one.mean - hist[:, -1:, :]).max())}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--checkpoint", type=Path, default=REPO / "model" / "sfem_gcn_sumo.pt")
    ap.add_argument("--also", type=Path, nargs="*", default=[], metavar="CKPT",
                    help="more checkpoints timed beside --checkpoint on the same synthetic ticks")
    ap.add_argument("--compare-reference", action="store_true",
                    help="also run the synthetic ticks without the compiled kernels (their torch/numpy references)")
    ap.add_argument("--no-padded", action="store_true",
                    help="skip the padded-batch variant (the forward pass used before the edge-list one)")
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
    ap.add_argument("--dense", default="campus:8", metavar="SCENARIO:SCALE",
                    help="also run SCENARIO with SUMO's --scale SCALE (a dense crowd; default campus:8; 'none' to skip)")
    ap.add_argument("--default-allocator", action="store_true",
                    help="leave glibc's allocator as it is (the sfem-sumo command keeps freed memory: sfem_sumo.allocator)")
    ap.add_argument("--threads", type=int, default=1, help="torch threads (default 1, as sfem-sumo run)")
    ap.add_argument("--skip-exactness", action="store_true")
    ap.add_argument("--city", type=Path, default=None, metavar="CFG.sumocfg",
                    help="only the city-scale benchmark on this config (run it from a copy of the scenario folder)")
    ap.add_argument("--replay", type=Path, default=None, metavar="RUN_FOLDER",
                    help="instead of synthetic agents, the busiest ticks of a finished run (its tracks.parquet), "
                         "every variant interleaved on them")
    ap.add_argument("--scale", default="1,2,4", help="SUMO demand scales for --city (default 1,2,4)")
    ap.add_argument("--city-seconds", type=float, default=300.0, help="simulated seconds per --city run (default 300)")
    ap.add_argument("--gap-ms", type=float, default=10.0,
                    help="--city: SUMO alone is also timed with this long a busy wait between its steps, in "
                         "alternate blocks of 25 ticks, as the loop's own work separates them (default 10; 0 to skip)")
    ap.add_argument("--memory", type=int, default=0, metavar="TICKS",
                    help="only the memory benchmark: 900 synthetic agents for TICKS ticks (9000 = 1 h simulated)")
    ap.add_argument("--pipeline", type=Path, default=None, metavar="CFG.sumocfg",
                    help="only the overlap of the two processes on this config (item 4 of the docstring)")
    ap.add_argument("--pipeline-seconds", type=float, default=120.0, help="simulated seconds per --pipeline run")
    ap.add_argument("--rounds", type=int, default=2, help="--pipeline rounds (default 2)")
    ap.add_argument("--conflicts", action="store_true", help="--pipeline runs score conflicts too")
    ap.add_argument("--json", type=Path, default=None)
    args = ap.parse_args()
    if not args.default_allocator:  # as the sfem-sumo command does (sfem_sumo.allocator)
        from sfem_sumo.allocator import retain_freed_memory

        retain_freed_memory()
    import torch

    torch.set_num_threads(args.threads)
    if not args.checkpoint.is_file():
        print(f"checkpoint {args.checkpoint} not found (pass --checkpoint)", file=sys.stderr)
        return 2
    predictor = Predictor.from_checkpoint(args.checkpoint, samples=args.samples, radius=args.radius)
    env = {"load_average": os.getloadavg(), "cpus": os.cpu_count(), "reference_ms": reference_ms(),
           "command": " ".join(["tools/bench/bench_run.py", *sys.argv[1:]]), "checkpoint": str(args.checkpoint),
           "threads": args.threads}
    print(f"machine: {env['cpus']} cpus, load average {env['load_average'][0]:.1f}, "
          f"reference workload {env['reference_ms']:.1f} ms", flush=True)
    result = {"env": env}
    if args.pipeline is not None:
        print(f"two processes ({args.pipeline}, {args.pipeline_seconds:g} s, K = {args.samples}"
              f"{', conflicts' if args.conflicts else ''}):", flush=True)
        result["pipeline"] = bench_pipeline(args.pipeline, args.checkpoint, args.pipeline_seconds, args.samples,
                                            args.rounds, conflicts=args.conflicts)
        env["load_average_after"] = os.getloadavg()
        print(f"machine after: load average {env['load_average_after'][0]:.1f}")
        if args.json:
            args.json.write_text(json.dumps(result, indent=1, default=str))
        return 0
    if args.memory:
        print(f"memory (900 synthetic agents, {args.memory} ticks):", flush=True)
        result["memory"] = bench_memory(predictor, 900, args.memory, args.density)
        if args.json:
            args.json.write_text(json.dumps(result, indent=1))
        return 0
    if args.city is not None:
        print(f"city scale ({args.city}):", flush=True)
        result["city"] = bench_city(args.city, args.checkpoint, args.scale.split(","), args.city_seconds,
                                    args.samples, args.threads, gap_ms=args.gap_ms)
        if args.json:
            args.json.write_text(json.dumps(result, indent=1))
        return 0
    if not args.skip_exactness:
        print("exactness:", flush=True)
        result["exactness"] = exactness(predictor)
        print("  " + json.dumps(result["exactness"]), flush=True)
    print("synthetic (ClosedLoop, no SUMO):", flush=True)
    variants = {"edge-list": predictor}
    if not args.no_padded and predictor._use_flat():
        variants["padded"] = Predictor.from_checkpoint(args.checkpoint, samples=args.samples, radius=args.radius, flat=False)
    if args.compare_reference:
        variants["edge-list, reference ops"] = Predictor.from_checkpoint(
            args.checkpoint, samples=args.samples, radius=args.radius, compiled=False)
    for extra in args.also:
        variants[f"edge-list {extra.stem}"] = Predictor.from_checkpoint(extra, samples=args.samples, radius=args.radius)
    if args.replay is not None:
        print(f"replayed ticks of {args.replay} (its busiest stretch; 'agents' = its most):", flush=True)
        result["replay"] = bench_synthetic(variants, [], 0, 0.0, args.repeat, replay=args.replay / "tracks.parquet")
        if args.json:
            args.json.write_text(json.dumps(result, indent=1))
        return 0
    result["synthetic"] = bench_synthetic(
        variants, [int(s) for s in args.sizes.split(",")], args.ticks, args.density, args.repeat
    )
    if not args.skip_sumo:
        print("SUMO scenarios:", flush=True)
        names = args.scenarios.split(",")
        result["sumo"] = bench_sumo(args.checkpoint, names, args.sim_seconds, args.radius, args.samples, args.threads)
        if args.dense and args.dense != "none":
            name, _, scale = args.dense.partition(":")
            print(f"SUMO, dense ({name} with --scale {scale}):", flush=True)
            result["sumo_dense"] = bench_sumo(args.checkpoint, [name], args.sim_seconds, args.radius, args.samples,
                                              args.threads, ("--scale", scale))
        if args.compare_one_graph:
            result["sumo_one_graph"] = bench_sumo(args.checkpoint, names, args.sim_seconds, None, args.samples, args.threads)
    env["reference_ms_after"] = reference_ms()
    env["load_average_after"] = os.getloadavg()
    print(f"machine after: load average {env['load_average_after'][0]:.1f}, reference {env['reference_ms_after']:.1f} ms")
    if args.json:
        args.json.write_text(json.dumps(result, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
