#!/usr/bin/env python
"""Benchmark the SDD pipeline on this machine and print tables.

Measures, in one process (so the ratios are fair on a noisy machine):
  1. one training epoch of SFEM-GCN (paper model) on SDD train (batch 128, the paper's optimiser)
     through three paths, alternating them, at each ``--threads`` count, from the same initial
     weights, with the machine's load average before each epoch and the reference workload
     (``tools/bench/machine.py``) just before and after it, so that epochs run while the machine was
     fast can be told from those it was slowed in:
     - ``padded``: the padded reference pass (``SFEMGCN.forward_padded``), batches collated at
       each step (the training loop before pinned batches);
     - ``previous``: the packed pass of ``--previous-rev`` (loaded from git): training as it was
       at that revision (on batches prepared once where that revision has ``prepare_batch``,
       else collated at each step);
     - ``torch``: training as it is, but the packed pass all in torch
       (``prepared_forward(..., compiled=False)``: the same layouts without the compiled kernels);
     - ``new``: training as it is (``sfem_sumo.train``): batches built once per run
       (``TrainBatches``: kernels, masks, index maps, targets) and the packed pass on them, with
       its compiled kernels (``sfem_sumo.nets.packed_kernels``, warmed up before the first
       epoch); the one-off build is timed apart (``build``) and is not part of the epoch.
     Each epoch is reported in wall seconds and in CPU seconds of this process (which a loaded
     machine inflates much less; with one thread it estimates the epoch on a quiet machine).
     With ``--paired``, the paths are instead interleaved chunk by chunk within each epoch
     (8 batches through every path in turn, the first path rotating; each path its own model and
     optimiser from the same weights), and the table gives each path's seconds an epoch, its
     ratio to new, and the median and quartiles of the per-chunk ratios: a slowdown of the
     machine lasting seconds then hits every path alike (whole epochs one after another
     differed by up to 20 % between neighbours on the same path on 2026-12-20).
  2. a full evaluation of the test split at K=20 (prediction + all metrics, one seed), the
     energy score compiled against its numpy reference, and an epoch's validation now and as
     it was before 2026-12-20;
  3. per-scene inference latency (one window per forward pass, median and p90 over scenes);
  4. with ``--step-phases``: where a training step of ``new`` goes, phase by phase (forward and
     loss, zero_grad, backward, gradient clipping, optimiser step): wall ms per step timed around
     each phase over an epoch's batches, and the operator calls per step that ``torch.profiler``
     counts in each phase over a few batches (the fixed per-step cost that a fused block would cut).

Usage: .venv/bin/python tools/bench/bench_sdd.py [--sdd ../shared/sdd] [--checkpoint model/sfem_gcn_sdd.pt]
                                           [--threads 1,2] [--rounds 1] [--scenes 300] [--skip-eval]
                                           [--max-batches K] [--previous-rev 005983d]
                                           [--paths padded,previous,torch,new] [--paired] [--step-phases]
"""

from __future__ import annotations

import argparse
import os
import platform
import time
from pathlib import Path

import numpy as np
import torch
from machine import reference_ms  # tools/, this script's folder
from revision import module_at

from sfem_sumo.checkpoint import load_checkpoint
from sfem_sumo.data.batching import collate_windows, epoch_order, pinned_batches
from sfem_sumo.data.windows import load_windows
from sfem_sumo.evaluate import evaluate_predictions, predict_windows
from sfem_sumo.metrics import METRIC_KEYS, agent_metrics, energy_scores, summarise
from sfem_sumo.nets.packed import prepare_batch, prepared_forward
from sfem_sumo.nets.sfem_gcn import SFEMGCN
from sfem_sumo.predict import predict_batch
from sfem_sumo.train import (
    TrainBatches,
    TrainConfig,
    make_optimizer,
    step_loss,
    train_one_epoch,
    validate,
)

REPO = Path(__file__).resolve().parents[2]
PATHS = ("padded", "previous", "torch", "new")


class OtherPass(torch.nn.Module):
    """An SFEM-GCN whose ``forward`` is another pass (same parameters, same cfg): ``fn(model,
    obs, class_id, mask)``. It has no ``prepare``, so training collates its batches per step."""

    def __init__(self, model: SFEMGCN, fn) -> None:
        super().__init__()
        self.inner = model
        self.cfg = model.cfg
        self.fn = fn

    def forward(self, obs, class_id, mask):
        return self.fn(self.inner, obs, class_id, mask)


class PreparedPass(torch.nn.Module):
    """An SFEM-GCN trained as ``sfem_sumo.train`` does (batches prepared once), through another
    pair of functions: ``prepare_fn(cfg, obs, class_id, mask, fut)`` and ``forward_fn(model, prep)``."""

    def __init__(self, model: SFEMGCN, prepare_fn, forward_fn) -> None:
        super().__init__()
        self.inner = model
        self.cfg = model.cfg
        self.prepare_fn, self.forward_fn = prepare_fn, forward_fn

    def prepare(self, *args):
        return self.prepare_fn(self.cfg, *args)

    def forward_prepared(self, prep):
        return self.forward_fn(self.inner, prep)


def previous_packed(rev: str):
    """``sfem_sumo/nets/packed.py`` at git revision ``rev``, as a module."""
    return module_at(rev, "sfem_sumo/nets/packed.py")


def path_net(path: str, previous, seed: int = 0) -> torch.nn.Module:
    """A fresh SFEM-GCN (weights from ``seed``, the same for every path) training through
    ``path``. ``previous``: the module :func:`previous_packed` returned (``path`` "previous"); a
    revision with ``prepare_batch`` trains on prepared batches, an older one collates at each
    step. Nets without ``prepare`` take collated batches."""
    torch.manual_seed(seed)
    model = SFEMGCN()
    if path == "new":
        return model
    if path == "torch":
        return PreparedPass(model, prepare_batch, lambda m, prep: prepared_forward(m, prep, compiled=False))
    if path == "previous" and hasattr(previous, "prepare_batch"):
        return PreparedPass(model, previous.prepare_batch, previous.prepared_forward)
    fn = previous.packed_forward if path == "previous" else (lambda m, *a: m.forward_padded(*a))
    return OtherPass(model, fn)


def epoch_seconds(path: str, train_ws, previous, seed: int = 0) -> tuple[float, float, float]:
    """(wall s, CPU s, build wall s) of one training epoch through ``path`` (:func:`path_net`)
    from the same initial weights."""
    net = path_net(path, previous, seed)
    cfg = TrainConfig(epochs=1)
    prepared = hasattr(net, "prepare")
    opt = make_optimizer(net, cfg)  # as sfem-sumo train makes it
    batches, build = None, 0.0
    if prepared:
        t0 = time.perf_counter()
        batches = TrainBatches(net, train_ws, cfg)
        build = time.perf_counter() - t0
    t0, c0 = time.perf_counter(), time.process_time()
    train_one_epoch(net, opt, train_ws, cfg, 0, progress=False, batches=batches, per_epoch_batches=not prepared)
    return time.perf_counter() - t0, time.process_time() - c0, build


def paired_epochs(train_ws, previous, paths: tuple[str, ...], threads: int, rounds: int, chunk: int = 8) -> None:
    """Print each path's training time an epoch with the paths interleaved chunk by chunk: every
    epoch visits the batches in ``epoch_order``, and each run of ``chunk`` consecutive batches is
    stepped through every path in turn (the first path rotating), so that a slowdown of the
    machine lasting seconds hits all paths alike. Reports per path the seconds an epoch (its
    chunks summed, mean over ``rounds``), the ratio of its total to new's, and the median and
    quartiles of the per-chunk ratios (how much the comparison itself varies), and the least time
    of each batch over the epochs, summed: an estimate of the epoch on a quiet machine (another
    tenant only adds time; needs ``rounds`` ≥ 2 to mean more than one epoch). Each path has its
    own model and optimiser from the same initial weights; prepared paths step on batches built
    once (not timed), padded and older paths on batches collated at the step (timed)."""
    torch.set_num_threads(threads)
    cfg = TrainConfig(epochs=1)
    pinned = pinned_batches(train_ws.window_sizes, cfg.batch_size, cfg.seed)
    steps = {}
    for path in paths:
        net = path_net(path, previous)
        net.train()
        items = TrainBatches(net, train_ws, cfg).items if hasattr(net, "prepare") else None
        steps[path] = (net, make_optimizer(net, cfg), list(net.parameters()), items)

    least: dict[str, dict[int, float]] = {p: {} for p in paths}  # path -> batch -> least seconds

    def run(path: str, batch_ids) -> float:
        net, opt, params, items = steps[path]
        t0 = time.perf_counter()
        for i in batch_ids:
            t_batch = time.perf_counter()
            item = items[i] if items is not None else collate_windows(train_ws, pinned[i])
            loss, _ = step_loss(net, item, cfg)
            opt.zero_grad(set_to_none=True)
            loss.backward()
            torch.nn.utils.clip_grad_norm_(params, cfg.clip_grad, foreach=True)
            opt.step()
            seconds = time.perf_counter() - t_batch
            least[path][i] = min(seconds, least[path].get(i, seconds))
        return time.perf_counter() - t0

    for path in paths:  # warm-up: first-call caches and compilations out of the timing
        run(path, range(min(4, len(pinned))))
    total = dict.fromkeys(paths, 0.0)
    ratios: dict[str, list[float]] = {p: [] for p in paths}
    k = 0
    for epoch in range(rounds):
        order = epoch_order(len(pinned), cfg.seed, epoch)
        for start in range(0, len(order), chunk):
            batch_ids = order[start:start + chunk]
            turn = paths[k % len(paths):] + paths[:k % len(paths)]
            k += 1
            seconds = {p: run(p, batch_ids) for p in turn}
            for p in paths:
                total[p] += seconds[p]
                ratios[p].append(seconds[p] / seconds["new"])
    print(f"\n| threads | path, paired ({len(pinned)} batches in chunks of {chunk}, {rounds} epochs) | s per epoch "
          f"| ratio to new (totals) | per-chunk ratio to new: median (quartiles) "
          f"| least of each batch over the epochs, summed (s) | its ratio to new |\n|---|---|---|---|---|---|---|")
    quiet_new = sum(least["new"].values())
    for p in paths:
        q1, q2, q3 = np.percentile(ratios[p], [25, 50, 75])
        quiet = sum(least[p].values())
        print(f"| {threads} | {p} | {total[p] / rounds:.2f} | {total[p] / total['new']:.2f}x | {q2:.2f}x ({q1:.2f}-{q3:.2f}) "
              f"| {quiet:.2f} | {quiet / quiet_new:.2f}x |", flush=True)


PHASES = ("forward and loss", "zero_grad", "backward", "clip", "optimiser step")


def step_phases(train_ws, threads: int, profiled_steps: int = 10, seed: int = 0) -> None:
    """Print where a training step of the ``new`` path goes: per phase, the mean wall ms per step
    over the epoch's batches (timed around each phase, no profiler; the batches' sizes vary, so
    the mean times the steps is the epoch), its share of the step, the phase's seconds an epoch,
    and the operator calls per step ``torch.profiler`` counts in it over ``profiled_steps``
    batches (after the timed pass). The step is ``sfem_sumo.train.train_one_epoch``'s."""
    from torch.profiler import ProfilerActivity, profile, record_function

    torch.set_num_threads(threads)
    torch.manual_seed(seed)
    model = SFEMGCN()
    cfg = TrainConfig(epochs=1)
    opt = make_optimizer(model, cfg)
    batches = TrainBatches(model, train_ws, cfg)
    params = list(model.parameters())
    model.train()

    def step(item, mark) -> None:
        mark(0)
        loss, _ = step_loss(model, item, cfg)
        mark(1)
        opt.zero_grad(set_to_none=True)
        mark(2)
        loss.backward()
        mark(3)
        torch.nn.utils.clip_grad_norm_(params, cfg.clip_grad, foreach=True)
        mark(4)
        opt.step()
        mark(5)

    times = np.zeros((len(batches), len(PHASES)))  # (steps, phases) seconds
    for i, item in enumerate(batches.items):
        stamps = [0.0] * (len(PHASES) + 1)

        def mark(k, stamps=stamps):
            stamps[k] = time.perf_counter()

        step(item, mark)
        times[i] = np.diff(stamps)
    calls = dict.fromkeys(PHASES, 0)
    with profile(activities=[ProfilerActivity.CPU]) as prof:
        ranges: list = [None]

        def labelled(k):  # phase k ends, phase k + 1 starts
            if ranges[0] is not None:
                ranges[0].__exit__(None, None, None)
            ranges[0] = record_function(PHASES[k]).__enter__() if k < len(PHASES) else None

        for item in batches.items[:profiled_steps]:
            step(item, labelled)
    labels = [e for e in prof.events() if e.name in calls]
    for e in prof.events():
        if e.name.startswith("aten::"):
            for lab in labels:
                if lab.time_range.start <= e.time_range.start and e.time_range.end <= lab.time_range.end:
                    calls[lab.name] += 1
                    break
    n_prof = min(profiled_steps, len(batches))
    mean, total = times.mean(axis=0), times.sum(axis=0)
    print(f"\n| step phase ({threads} threads, {len(batches)} steps) | ms per step, mean | share | s per epoch "
          f"| operator calls per step (profiled, {n_prof} steps) |\n|---|---|---|---|---|")
    for k, name in enumerate(PHASES):
        print(f"| {name} | {mean[k] * 1000:.2f} | {mean[k] / mean.sum():.0%} | {total[k]:.2f} "
              f"| {calls[name] / n_prof:.0f} |")
    print(f"| step | {mean.sum() * 1000:.2f} | 100% | {total.sum():.2f} | {sum(calls.values()) / n_prof:.0f} |",
          flush=True)


def epoch_table(train_ws, previous, paths: tuple[str, ...], threads_arg: str, rounds: int) -> None:
    """Print one whole training epoch per path, alternating the paths, ``rounds`` times at each
    thread count of ``threads_arg`` (comma-separated), with the machine's load and the reference
    workload around each epoch, and the ratios of the medians to new."""
    print("\n| threads | path | epoch wall (s) | epoch CPU (s) | batch build, once (s) | load avg (1 min) before "
          "| reference workload before / after (ms) |\n|---|---|---|---|---|---|---|")
    for threads in (int(t) for t in threads_arg.split(",")):
        torch.set_num_threads(threads)
        wall: dict[str, list[float]] = {p: [] for p in paths}
        cpu: dict[str, list[float]] = {p: [] for p in paths}
        for _ in range(rounds):
            for path in paths:  # alternating, so drift hits every path
                load, ref_before = os.getloadavg()[0], reference_ms()
                w, c, build = epoch_seconds(path, train_ws, previous)
                wall[path].append(w)
                cpu[path].append(c)
                print(f"| {threads} | {path} | {w:.2f} | {c:.2f} | {build:.2f} | {load:.2f} "
                      f"| {ref_before:.1f} / {reference_ms():.1f} |", flush=True)
        med = {p: (float(np.median(wall[p])), float(np.median(cpu[p]))) for p in paths}
        print(f"| {threads} | median of {rounds}: ratio to new (wall; CPU) | "
              + ", ".join(f"{p} {med[p][0] / med['new'][0]:.2f}x; {med[p][1] / med['new'][1]:.2f}x"
                          for p in paths if p != "new")
              + " | | | | |", flush=True)


def validation_before_2026_12_20(model, ws) -> dict:
    """An epoch's validation as :func:`~sfem_sumo.train.validate` made it before 2026-12-20: the
    same predictions, then every metric, the energy score by its numpy reference."""
    pred = predict_windows(model, ws, TrainConfig().val_samples, seed=12345, sampling="independent")
    truth = ws.traj[:, ws.config.obs_len :]
    per_agent = agent_metrics(pred.samples, pred.mean, truth, ws.agent_window, pred.nll,
                              tuple(k for k in METRIC_KEYS if k != "ES"))
    per_agent["ES"] = energy_scores(pred.samples, truth, compiled=False)
    return summarise(per_agent, ws.class_id)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sdd", type=Path, default=REPO.parent / "shared" / "sdd")
    ap.add_argument("--checkpoint", type=Path, default=REPO / "model" / "sfem_gcn_sdd.pt")
    ap.add_argument("--default-allocator", action="store_true",
                    help="leave glibc's allocator as it is (the sfem-sumo command keeps freed memory: sfem_sumo.allocator)")
    ap.add_argument("--threads", default="1,2", help="comma-separated torch thread counts for the epochs")
    ap.add_argument("--rounds", type=int, default=1, help="epochs per path and thread count")
    ap.add_argument("--scenes", type=int, default=300)
    ap.add_argument("--skip-eval", action="store_true", help="training epochs only")
    ap.add_argument("--max-batches", type=int, default=0,
                    help="train on this many of the 128-window batches only (spread over scene sizes); 0 = all")
    ap.add_argument("--previous-rev", default="005983d",
                    help="git revision whose sfem_sumo/nets/packed.py is the 'previous' path")
    ap.add_argument("--paths", default=",".join(PATHS), help=f"comma-separated subset of {', '.join(PATHS)}")
    ap.add_argument("--paired", action="store_true",
                    help="time the paths interleaved chunk by chunk within each epoch (tighter ratios on a noisy "
                         "machine) instead of whole epochs one after another")
    ap.add_argument("--step-phases", action="store_true",
                    help="also print where a training step of new goes, phase by phase, at each --threads count")
    args = ap.parse_args()
    paths = tuple(p for p in PATHS if p in args.paths.split(","))
    if "new" not in paths:
        ap.error("--paths must include new (the ratios are to it)")
    if not args.default_allocator:  # as the sfem-sumo command does (sfem_sumo.allocator)
        from sfem_sumo.allocator import retain_freed_memory

        retain_freed_memory()
    print(f"machine: {platform.processor() or platform.machine()}, {os.cpu_count()} CPUs, torch {torch.__version__}; "
          f"reference workload {reference_ms():.1f} ms (tools/bench/machine.py; lower = faster, quieter)", flush=True)
    train_ws = load_windows(args.sdd / "train")
    if args.max_batches:  # a spread of whole batches across scene sizes, the same for every path
        all_batches = pinned_batches(train_ws.window_sizes, 128, seed=0)
        picks = np.linspace(0, len(all_batches) - 1, min(args.max_batches, len(all_batches))).round().astype(int)
        train_ws = train_ws.subset(np.concatenate([all_batches[i] for i in picks]))
    print(f"training windows: {train_ws.n_windows:,} ({train_ws.n_agents:,} agents); previous = {args.previous_rev}")
    previous = previous_packed(args.previous_rev) if "previous" in paths else None
    if "new" in paths:  # compile (or load from numba's cache) the kernels before any timing
        warm = train_ws.subset(np.arange(min(256, train_ws.n_windows)))
        epoch_seconds("new", warm, previous)

    if args.paired:
        for threads in (int(t) for t in args.threads.split(",")):
            paired_epochs(train_ws, previous, paths, threads, args.rounds)
    else:
        epoch_table(train_ws, previous, paths, args.threads, args.rounds)
    print(f"\nreference workload after the epochs: {reference_ms():.1f} ms", flush=True)
    if args.step_phases:
        for threads in (int(t) for t in args.threads.split(",")):
            step_phases(train_ws, threads)
    if args.skip_eval:
        return

    torch.set_num_threads(1)
    test_ws = load_windows(args.sdd / "test")
    rows = []
    model = load_checkpoint(args.checkpoint).model if args.checkpoint.is_file() else SFEMGCN().eval()
    energy_scores(np.zeros((2, 1, 12, 2), np.float32), np.zeros((1, 12, 2)))  # its kernel compiled (or loaded) first
    t0 = time.perf_counter()
    pred = predict_windows(model, test_ws, 20, seed=0)
    t_pred = time.perf_counter() - t0
    evaluate_predictions(test_ws, pred)
    t_all = time.perf_counter() - t0
    rows.append(("test evaluation, K=20 (predict)", f"{test_ws.n_windows:,} windows", t_pred, "s"))
    rows.append(("test evaluation, K=20 (predict + metrics)", f"{test_ws.n_agents:,} agents", t_all, "s"))
    truth = test_ws.traj[:, test_ws.config.obs_len :]
    for compiled in (True, False):  # the energy score's kernel against its numpy reference, same samples
        t0 = time.perf_counter()
        energy_scores(pred.samples, truth, compiled=compiled)
        rows.append((f"energy score, {'compiled' if compiled else 'numpy reference'}", f"{test_ws.n_agents:,} agents",
                     time.perf_counter() - t0, "s"))
    val_ws = load_windows(args.sdd / "val")
    t0 = time.perf_counter()
    validate(model, val_ws, TrainConfig())
    rows.append(("an epoch's validation (predict + its 5 metrics), SDD val", f"{val_ws.n_agents:,} agents",
                 time.perf_counter() - t0, "s"))
    t0 = time.perf_counter()
    validation_before_2026_12_20(model, val_ws)
    rows.append(("the same as before 2026-12-20 (every metric, numpy energy score)", f"{val_ws.n_agents:,} agents",
                 time.perf_counter() - t0, "s"))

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
