"""Fitting the road head (:mod:`sfem_sumo.nets.road_head`) on windows with road context.

Loss per window (an agent on a lane): the ADE of the best of its modes (winner takes all) plus
``cls_weight`` times the cross-entropy of that mode under the head's mode probabilities, so the
most likely mode - the reported mean path - is the one closest to what the agent did. Model
selection on the validation windows only: the epoch with the lowest ADE of the most likely mode.
Each epoch's train loss and val metrics go to a CSV log beside the checkpoint.
"""

from __future__ import annotations

import csv
import math
import time
from dataclasses import asdict, dataclass, field, replace
from pathlib import Path

import numpy as np
import torch

from sfem_sumo.nets.road_head import RoadHead, RoadHeadConfig, head_paths, road_features
from sfem_sumo.road_data import load_windows, road_of


@dataclass(frozen=True)
class RoadTrainConfig:
    """How the road head is fitted."""

    epochs: int = 12
    batch: int = 512
    lr: float = 1e-3
    cls_weight: float = 0.5
    #: weight of the expected ADE under the mode probabilities (sum_c p_c ADE_c): pulls the
    #: probable modes, and so the reported most likely one, towards what agents do
    expected_weight: float = 1.0
    #: the head fitted (its ``pred_len`` is taken from the windows): size, optional modes,
    #: continuations, inputs left out (:class:`RoadHeadConfig`)
    head: RoadHeadConfig = field(default_factory=RoadHeadConfig)
    seed: int = 0
    #: at most this many training windows (a random subset; 0: all)
    max_windows: int = 0


@dataclass
class RoadSet:
    """Windows of agents on a lane, as tensors (n first)."""

    feats: torch.Tensor  # (n, C, F)
    valid: torch.Tensor  # (n, C) bool
    lateral: torch.Tensor  # (n, C)
    obs: torch.Tensor  # (n, 8, 2)
    paths: torch.Tensor  # (n, C, P, 2), zero where invalid
    truth: torch.Tensor  # (n, T, 2)
    class_id: torch.Tensor  # (n,)
    prior: torch.Tensor | None = None  # (n, T, 2) the base model's mean path (a head with a prior mode)

    def __len__(self) -> int:
        return int(self.obs.shape[0])

    def batch(self, idx: torch.Tensor) -> RoadSet:
        return RoadSet(*(None if getattr(self, f) is None else getattr(self, f)[idx] for f in self.__dataclass_fields__))


def prior_paths(model, obs: np.ndarray, class_id: np.ndarray) -> np.ndarray:
    """SFEM-GCN's mean path of each window's agent from its past alone, (n, T, 2) float32 in the
    frame of ``obs`` (n, 8, 2): the velocity residual's base (kinematic plus learned prior), which
    is the model's mean when ``graph_mean`` is off; the graph network is not run."""
    from sfem_sumo.nets.layers import residual_base

    cfg = model.cfg
    pos = torch.from_numpy(np.asarray(obs, np.float32)) / cfg.coord_scale  # (n, 8, 2) model units
    vel = torch.cat([torch.zeros_like(pos[:, :1]), pos[:, 1:] - pos[:, :-1]], dim=1)  # (n, 8, 2)
    with torch.no_grad():
        base = residual_base(vel, torch.from_numpy(np.asarray(class_id, np.int64)), cfg, model.prior_net)
        steps = base.expand(-1, cfg.pred_len, -1)  # (n, T, 2)
        path = pos[:, -1:] + torch.cumsum(steps, dim=1)
    return (path * cfg.coord_scale).numpy()


def road_set(paths: list[str | Path], max_windows: int = 0, seed: int = 0, chunk: int = 20000, model=None) -> RoadSet:
    """The windows of ``paths`` whose agent has a lane ahead, with their features; ``model``
    (an SFEM-GCN) adds its mean paths (:func:`prior_paths`, for a head with a prior mode)."""
    parts = []
    for p in paths:
        w = load_windows(p)
        on = np.flatnonzero(w["road_path_count"] > 0)
        if max_windows and len(on) > max_windows:
            on = np.sort(np.random.default_rng(seed).choice(on, max_windows, replace=False))
        for a in range(0, len(on), chunk):
            rows = on[a : a + chunk]
            road = road_of(w, rows)
            feats, valid, lateral = road_features(w["obs"][rows], w["class_id"][rows].astype(np.int64), road)
            truth = w["truth"][rows]
            prior = None if model is None else prior_paths(model, w["obs"][rows], w["class_id"][rows])[:, : truth.shape[1]]
            parts.append(RoadSet(
                feats=torch.from_numpy(feats), valid=torch.from_numpy(valid), lateral=torch.from_numpy(lateral.astype(np.float32)),
                obs=torch.from_numpy(w["obs"][rows]), paths=torch.from_numpy(np.where(valid[..., None, None], road.paths, 0.0).astype(np.float32)),
                truth=torch.from_numpy(truth), class_id=torch.from_numpy(w["class_id"][rows].astype(np.int64)),
                prior=None if prior is None else torch.from_numpy(prior),
            ))
    if not parts:
        raise ValueError("no window with a lane ahead")
    return RoadSet(*(None if getattr(parts[0], f) is None else torch.cat([getattr(p, f) for p in parts])
                     for f in RoadSet.__dataclass_fields__))


def _errors(head: RoadHead, s: RoadSet) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
    """(n, M) ADE and FDE of each mode (inf where absent) and the (n, M) masked logits."""
    pts, logit = head_paths(head, s.obs, s.paths, s.lateral, s.feats, s.valid, s.prior)  # (n, M, T, 2), (n, M)
    err = torch.sqrt(((pts - s.truth[:, None]) ** 2).sum(-1) + 1e-12)  # (n, M, T)
    present = torch.isfinite(logit)  # (n, M)
    inf = torch.full_like(err[..., 0], math.inf)
    ade = torch.where(present, err.mean(-1), inf)
    fde = torch.where(present, err[..., -1], inf)
    return ade, fde, logit


def loss(head: RoadHead, s: RoadSet, cls_weight: float, expected_weight: float = 0.0) -> torch.Tensor:
    """Best-mode ADE plus ``cls_weight`` x the cross-entropy of the best mode, plus
    ``expected_weight`` x the expected ADE under the mode probabilities."""
    ade, _, logit = _errors(head, s)
    best = ade.detach().argmin(1)
    reg = ade.gather(1, best[:, None]).mean()
    out = reg + cls_weight * torch.nn.functional.cross_entropy(logit, best)
    if expected_weight:
        prob = torch.softmax(logit, dim=1)
        out = out + expected_weight * (prob * torch.where(torch.isfinite(ade), ade, torch.zeros_like(ade))).sum(1).mean()
    return out


@torch.no_grad()
def evaluate(head: RoadHead, s: RoadSet, chunk: int = 8192) -> dict:
    """ADE/FDE (m) of the most likely mode, the best mode and the straightest continuation (mode 0)."""
    sums = np.zeros(6)
    for a in range(0, len(s), chunk):
        b = s.batch(torch.arange(a, min(a + chunk, len(s))))
        ade, fde, logit = _errors(head, b)
        top = logit.argmax(1)[:, None]
        sums += [ade.gather(1, top).sum(), fde.gather(1, top).sum(), ade.min(1).values.sum(), fde.min(1).values.sum(),
                 ade[:, 0].sum(), fde[:, 0].sum()]
    n = len(s)
    keys = ("ADE", "FDE", "minADE", "minFDE", "mode0_ADE", "mode0_FDE")
    return {k: float(v / n) for k, v in zip(keys, sums)} | {"n": n}


@torch.no_grad()
def breakdown(head: RoadHead, s: RoadSet, chunk: int = 8192) -> dict:
    """The val windows' ADE/FDE by class x motion kind of the true future (:mod:`sfem_sumo.motion`)
    for the head's most likely mode, constant velocity and lane-following CV (the untrained head)."""
    from sfem_sumo.motion import Breakdown, motion_kinds

    table = Breakdown(("model", "cv", "lane_cv"))
    lane_head = RoadHead(head.cfg)
    for a in range(0, len(s), chunk):
        b = s.batch(torch.arange(a, min(a + chunk, len(s))))
        ade, fde, logit = _errors(head, b)
        top = logit.argmax(1)[:, None]
        lane_ade, lane_fde, _ = _errors(lane_head, b)
        obs, truth = b.obs.double().numpy(), b.truth.double().numpy()
        cv = obs[:, -1:] + (obs[:, -1] - obs[:, -2])[:, None] * np.arange(1, truth.shape[1] + 1)[None, :, None]
        err = np.hypot(*(cv - truth).transpose(2, 0, 1))  # (n, T)
        kind = motion_kinds(obs[:, -1], truth)
        table.add(b.class_id.numpy(), kind,
                  {"model": ade.gather(1, top)[:, 0].double().numpy(), "cv": err.mean(1), "lane_cv": lane_ade[:, 0].double().numpy()},
                  {"model": fde.gather(1, top)[:, 0].double().numpy(), "cv": err[:, -1], "lane_cv": lane_fde[:, 0].double().numpy()})
    return table.summary()


def fit(train: RoadSet, val: RoadSet, cfg: RoadTrainConfig, log_path: Path | None = None, say=print) -> tuple[RoadHead, dict]:
    """Fit a head; returns the best head on val and its record (epoch, val metrics, init metrics)."""
    torch.manual_seed(cfg.seed)
    head = RoadHead(replace(cfg.head, pred_len=int(train.truth.shape[1])))
    opt = torch.optim.Adam(head.parameters(), lr=cfg.lr)
    sched = torch.optim.lr_scheduler.CosineAnnealingLR(opt, T_max=max(cfg.epochs, 1))
    init = evaluate(head, val)
    say(f"val before fitting (= lane-following CV): ADE {init['ADE']:.3f} FDE {init['FDE']:.3f}")
    best, best_state, rows = None, None, []
    gen = torch.Generator().manual_seed(cfg.seed)
    for epoch in range(1, cfg.epochs + 1):
        t0 = time.perf_counter()
        head.train()
        order = torch.randperm(len(train), generator=gen)
        total, count = 0.0, 0
        for a in range(0, len(train), cfg.batch):
            b = train.batch(order[a : a + cfg.batch])
            opt.zero_grad()
            value = loss(head, b, cfg.cls_weight, cfg.expected_weight)
            value.backward()
            torch.nn.utils.clip_grad_norm_(head.parameters(), 5.0)
            opt.step()
            total += float(value.detach()) * len(b)
            count += len(b)
        sched.step()
        head.eval()
        m = evaluate(head, val)
        row = {"epoch": epoch, "train_loss": total / count, **{f"val_{k}": v for k, v in m.items()}, "seconds": time.perf_counter() - t0}
        rows.append(row)
        say(f"epoch {epoch}: train loss {row['train_loss']:.3f}, val ADE {m['ADE']:.3f} FDE {m['FDE']:.3f} "
            f"(best mode {m['minADE']:.3f}), {row['seconds']:.0f} s")
        if best is None or m["ADE"] < best["val"]["ADE"]:
            best = {"epoch": epoch, "val": m}
            best_state = {k: v.detach().clone() for k, v in head.state_dict().items()}
        if log_path is not None:
            with open(log_path, "w", newline="") as f:
                w = csv.DictWriter(f, fieldnames=list(rows[0]))
                w.writeheader()
                w.writerows(rows)
    head.load_state_dict(best_state)
    head.eval()
    return head, best | {"init_val": init, "config": asdict(cfg), "val_breakdown": breakdown(head, val)}
