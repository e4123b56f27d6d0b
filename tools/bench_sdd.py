#!/usr/bin/env python
"""Benchmark the SDD pipeline on this machine and print tables.

Measures, in one process (so the ratios are fair on a noisy machine):
  1. one training epoch of SFEM-GCN on SDD train (batch 128, the paper's optimiser), through the
     padded reference pass (``SFEMGCN.forward_padded``) and the packed pass (``SFEMGCN.forward``,
     the one training uses), at each ``--threads`` count, alternating the two paths, with the
     machine's load average before each epoch;
  2. a full evaluation of the test split at K=20 (prediction + all metrics, one seed);
  3. per-scene inference latency (one window per forward pass, median and p90 over scenes).

Usage: .venv/bin/python tools/bench_sdd.py [--sdd ../shared/sdd] [--checkpoint model/sfem_gcn_sdd.pt]
                                           [--threads 1,2] [--rounds 1] [--scenes 300] [--skip-eval]
"""

from __future__ import annotations

import argparse
import os
import platform
import time
from pathlib import Path

import numpy as np
import torch

from sfem_sumo.checkpoint import load_checkpoint
from sfem_sumo.data.batching import collate_windows
from sfem_sumo.data.windows import load_windows
from sfem_sumo.evaluate import evaluate_predictions, predict_windows
from sfem_sumo.nets.sfem_gcn import SFEMGCN
from sfem_sumo.predict import predict_batch
from sfem_sumo.train import TrainConfig, train_one_epoch

REPO = Path(__file__).resolve().parents[1]


class PaddedPass(torch.nn.Module):
    """An SFEM-GCN whose ``forward`` is the padded reference pass (same parameters, same cfg)."""

    def __init__(self, model: SFEMGCN) -> None:
        super().__init__()
        self.inner = model
        self.cfg = model.cfg

    def forward(self, obs, class_id, mask):
        return self.inner.forward_padded(obs, class_id, mask)


def epoch_seconds(path: str, train_ws, seed: int = 0) -> float:
    """Seconds of one training epoch from the same initial weights and batch order."""
    torch.manual_seed(seed)
    model = SFEMGCN()
    net = model if path == "packed" else PaddedPass(model)
    opt = torch.optim.SGD(net.parameters(), lr=0.01)
    t0 = time.perf_counter()
    train_one_epoch(net, opt, train_ws, TrainConfig(epochs=1), 0, progress=False)
    return time.perf_counter() - t0


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sdd", type=Path, default=REPO.parent / "shared" / "sdd")
    ap.add_argument("--checkpoint", type=Path, default=REPO / "model" / "sfem_gcn_sdd.pt")
    ap.add_argument("--threads", default="1,2", help="comma-separated torch thread counts for the epochs")
    ap.add_argument("--rounds", type=int, default=1, help="epochs per path and thread count")
    ap.add_argument("--scenes", type=int, default=300)
    ap.add_argument("--skip-eval", action="store_true", help="training epochs only")
    args = ap.parse_args()
    print(f"machine: {platform.processor() or platform.machine()}, {os.cpu_count()} CPUs, torch {torch.__version__}")
    train_ws = load_windows(args.sdd / "train")

    print("\n| threads | path | epoch (s) | load avg (1 min) before | ratio padded / packed |\n|---|---|---|---|---|")
    for threads in (int(t) for t in args.threads.split(",")):
        torch.set_num_threads(threads)
        times: dict[str, list[float]] = {"padded": [], "packed": []}
        for _ in range(args.rounds):
            for path in ("padded", "packed"):  # alternating, so drift hits both
                load = os.getloadavg()[0]
                times[path].append(epoch_seconds(path, train_ws))
                print(f"| {threads} | {path} | {times[path][-1]:.2f} | {load:.2f} | |", flush=True)
        ratio = np.median(times["padded"]) / np.median(times["packed"])
        print(f"| {threads} | median of {args.rounds} | padded {np.median(times['padded']):.2f}, packed "
              f"{np.median(times['packed']):.2f} | | **{ratio:.2f}x** |", flush=True)
    if args.skip_eval:
        return

    torch.set_num_threads(1)
    test_ws = load_windows(args.sdd / "test")
    rows = []
    model = load_checkpoint(args.checkpoint).model if args.checkpoint.is_file() else SFEMGCN().eval()
    t0 = time.perf_counter()
    pred = predict_windows(model, test_ws, 20, seed=0)
    t_pred = time.perf_counter() - t0
    evaluate_predictions(test_ws, pred)
    t_all = time.perf_counter() - t0
    rows.append(("test evaluation, K=20 (predict)", f"{test_ws.n_windows:,} windows", t_pred, "s"))
    rows.append(("test evaluation, K=20 (predict + metrics)", f"{test_ws.n_agents:,} agents", t_all, "s"))

    rng = np.random.default_rng(0)
    picks = rng.choice(test_ws.n_windows, size=min(args.scenes, test_ws.n_windows), replace=False)
    gen = torch.Generator().manual_seed(0)
    lat = []
    for w in picks:
        batch = collate_windows(test_ws, np.array([w]))
        t0 = time.perf_counter()
        predict_batch(model, batch, 20, gen)
        lat.append(time.perf_counter() - t0)
    lat_ms = np.asarray(lat) * 1000
    mean_agents = test_ws.window_sizes[picks].mean()
    rows.append((f"per-scene inference, K=20, median ({mean_agents:.1f} agents avg)", f"{len(picks)} scenes", float(np.median(lat_ms)), "ms"))
    rows.append(("per-scene inference, K=20, p90", f"{len(picks)} scenes", float(np.percentile(lat_ms, 90)), "ms"))

    print("\n| measurement (1 thread) | size | time |\n|---|---|---|")
    for name, size, value, unit in rows:
        print(f"| {name} | {size} | {value:.3f} {unit} |")


if __name__ == "__main__":
    main()
