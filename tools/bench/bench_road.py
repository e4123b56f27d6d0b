"""Road context and the road head per tick at city scale: a table.

Runs a scenario (default: a copy of bologna_pasubio's run_all_modes.sumocfg you made) to the
tick with about ``--agents`` agents, then times, interleaved over ``--repeats`` rounds on that
same tick's agents, with one torch thread:

- ``read``: the lanes, lane positions and signals of the vehicles and the traffic lights' states
  (the SUMO calls of the road context);
- ``context``: :meth:`RoadNetwork.context` (paths ahead, signals, leaders, crossings), and
  ``context_ref`` the same with the paths ahead from the numpy reference instead of the compiled pass;
- ``model``: the checkpoint's prediction without road context (graph network and sampling);
- ``model+road``: the same with the road head's modes (when the checkpoint has a head);
- ``lane_cv`` and ``kinematic``: the lane-following CV and kinematic prior baselines (their
  compiled passes, as the run scores them), ``lane_cv_ref`` and ``kinematic_ref`` their references;
- ``head``: the road head's whole live stage as the predictor runs it
  (:func:`sfem_sumo.nets.road_head.live_road_outputs`: features, MLP, modes, means and the samples
  moved onto their modes, a copy of the samples included); ``head_modes`` and ``head_ref``: the
  modes alone (:func:`sfem_sumo.nets.road_head.predict_modes`), compiled and the numpy/torch
  reference, without moving the samples.

Times are this thread's CPU time (``time.thread_time``), so other jobs on a shared machine do not
inflate them (cache sharing still may); wall time on an idle core is close to them.

Usage: OMP_NUM_THREADS=1 .venv/bin/python tools/bench/bench_road.py --scenario /tmp/bp/run_all_modes.sumocfg
"""

from __future__ import annotations

import argparse
import json
import time

import numpy as np
import torch


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scenario", default="/tmp/bp/run_all_modes.sumocfg")
    ap.add_argument("--checkpoint", default="model/sfem_gcn_sumo.pt")
    ap.add_argument("--agents", type=int, default=660)
    ap.add_argument("--repeats", type=int, default=30)
    ap.add_argument("--json", default=None)
    args = ap.parse_args()
    torch.set_num_threads(1)
    from sfem_sumo.predict import Predictor
    from sfem_sumo.road_baselines import kinematic_prior_path, lane_following_cv
    from sfem_sumo.sim import SimConfig, Simulator
    from sfem_sumo.sim.history import HistoryBuffer

    predictor = Predictor.from_checkpoint(args.checkpoint, samples=20)
    predictor.warm_up()
    history = HistoryBuffer(max(predictor.history_ticks, 8))
    with Simulator(SimConfig(args.scenario, seed=0, road_context=True)) as sim:
        while True:
            snap = sim.step()
            history.update(snap)
            if len(snap) >= args.agents or sim.is_over:
                break
        hist = history.get(predictor.history_ticks)
        road = snap.road.take(np.searchsorted(snap.track_ids, hist.track_ids))
        m = sim.module
        vids = [a for a, p in zip(snap.agent_ids, snap.is_person) if not p]
        lanes = sim._read_lanes(m, vids, m.simulation.getTime())  # noqa: SLF001 - the benchmark times the simulator's own step part
        net = sim.road_network
        n = len(snap)
        lane_ids = lanes["lane_ids"] + [""] * (n - len(vids))
        pos = np.concatenate([lanes["lane_pos"], np.zeros(n - len(vids))])
        sig = np.concatenate([lanes["signals"], np.zeros(n - len(vids), np.int64)])
        parts = {
            "read": lambda: sim._read_lanes(m, vids, m.simulation.getTime()),  # noqa: SLF001
            "context": lambda: net.context(lane_ids, pos, snap.xy, snap.speed, snap.is_person, sig,
                                           lanes["tls_states"], lanes["tls_switch_s"]),
            "context_ref": lambda: net.context(lane_ids, pos, snap.xy, snap.speed, snap.is_person, sig,
                                               lanes["tls_states"], lanes["tls_switch_s"], compiled=False),
            "model": lambda: predictor.predict(hist.xy, hist.class_id),
            "model+road": lambda: predictor.predict(hist.xy, hist.class_id, road=road),
            "lane_cv": lambda: lane_following_cv(hist.xy[:, -8:], road, 12, compiled=True),
            "lane_cv_ref": lambda: lane_following_cv(hist.xy[:, -8:], road, 12),
            "kinematic": lambda: kinematic_prior_path(hist.xy[:, -8:], hist.class_id, 12, compiled=True),
            "kinematic_ref": lambda: kinematic_prior_path(hist.xy[:, -8:], hist.class_id, 12),
        }
        if predictor.road_head is not None:  # the head alone: its compiled passes against the numpy/torch reference
            from sfem_sumo.nets.road_head import live_road_outputs, predict_modes

            obs = hist.xy[:, -8:]
            base = predictor.predict(hist.xy, hist.class_id)
            parts["head"] = lambda: live_road_outputs(predictor.road_head, obs, hist.class_id, road, base.mean,
                                                      base.samples.copy(), prior=base.mean)
            parts["head_modes"] = lambda: predict_modes(predictor.road_head, obs, hist.class_id, road, compiled=True)
            parts["head_ref"] = lambda: predict_modes(predictor.road_head, obs, hist.class_id, road, compiled=False)
        times = {k: [] for k in parts}
        for _ in range(args.repeats):
            for name, fn in parts.items():
                t0 = time.thread_time()  # CPU time of this thread: the machine's other load does not count
                fn()
                times[name].append((time.thread_time() - t0) * 1000)
    med = {k: float(np.median(v)) for k, v in times.items()}
    print(f"{n} agents ({len(hist)} predicted, {int((road.path_count > 0).sum())} on lanes), "
          f"checkpoint {args.checkpoint} (road head: {predictor.road_head is not None}), one thread")
    print(f"{'part':<14} {'median CPU ms':>14} {'p90':>8}")
    for k, v in times.items():
        print(f"{k:<14} {med[k]:>14.2f} {np.percentile(v, 90):>8.2f}")
    added = med["read"] + med["context"] + med["model+road"] - med["model"]
    print(f"road context + road head added to a tick: {added:.2f} ms (read + context + the head's share)")
    print(f"road context + the whole model: {med['read'] + med['context'] + med['model+road']:.2f} ms")
    if args.json:
        with open(args.json, "w") as f:
            json.dump({"agents": n, "predicted": len(hist), "median_ms": med}, f, indent=1)


if __name__ == "__main__":
    main()
