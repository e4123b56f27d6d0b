#!/usr/bin/env python
"""Benchmark the SDD pipeline on this machine and print a table.

Measures, in one process:
  1. one training epoch of SFEM-GCN on SDD train (batch 128, the paper's optimiser);
  2. a full evaluation of the test split at K=20 (prediction + all metrics, one seed);
  3. per-scene inference latency (one window per forward pass, median and p90 over scenes).

Usage: .venv/bin/python tools/bench_sdd.py [--sdd ../shared/sdd] [--checkpoint model/sfem_gcn_sdd.pt]
                                             [--threads 2] [--scenes 300]
"""

from __future__ import annotations

import argparse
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


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sdd", type=Path, default=REPO.parent / "shared" / "sdd")
    ap.add_argument("--checkpoint", type=Path, default=REPO / "model" / "sfem_gcn_sdd.pt")
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--scenes", type=int, default=300)
    args = ap.parse_args()
    torch.set_num_threads(args.threads)
    print(f"machine: {platform.processor() or platform.machine()}, {torch.get_num_threads()} torch threads, torch {torch.__version__}")
    train_ws = load_windows(args.sdd / "train")
    test_ws = load_windows(args.sdd / "test")
    rows = []

    model = SFEMGCN()
    opt = torch.optim.SGD(model.parameters(), lr=0.01)
    t0 = time.perf_counter()
    train_one_epoch(model, opt, train_ws, TrainConfig(epochs=1), 0, progress=False)
    rows.append(("training epoch, SDD train", f"{train_ws.n_windows:,} windows", time.perf_counter() - t0, "s"))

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

    print("\n| measurement | size | time |\n|---|---|---|")
    for name, size, value, unit in rows:
        print(f"| {name} | {size} | {value:.3f} {unit} |")


if __name__ == "__main__":
    main()
