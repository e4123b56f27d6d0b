"""The training loop: seeded, resumable, best-on-val checkpoints, CSV/JSON logs.

No argparse here; ``sfem-sumo train`` builds a :class:`TrainConfig` and calls :func:`train`.

Files, for ``out = model.pt``:

- ``model.pt``: the best-on-val checkpoint (see :mod:`sfem_sumo.checkpoint`);
- ``model.state.pt``: the state after the last completed epoch (weights, optimizer, scheduler,
  history); a rerun of the same command continues from it, so Ctrl-C or a kill loses at most
  the epoch in progress;
- ``model.log.csv`` and ``model.log.json``: one row per epoch.

Batches: the training windows are cut into batches of similar scene size once per run (the
composition drawn from ``seed``), and everything about them that depends only on the data (the
collated arrays; for SFEM-GCN the ``1/d`` kernels, masks, index maps and targets) is built then
and reused every epoch (:class:`TrainBatches`); each epoch visits them in an order drawn from
``(seed, epoch)``. State files of runs started before this (batches redrawn every epoch) resume
with that scheme, so they too stay on their path.

Reproducibility: epoch ``e``'s batch order and every random draw derive from ``(seed, e)``, so a
resumed run follows the same path as an uninterrupted one.
"""

from __future__ import annotations

import csv
import json
import math
import time
from copy import deepcopy
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np
import torch
from tqdm import tqdm

from sfem_sumo.checkpoint import DataSpec, save_checkpoint
from sfem_sumo.data.batching import (
    Batch,
    bucketed_batches,
    collate_windows,
    epoch_order,
    pinned_batches,
)
from sfem_sumo.data.windows import WindowSet
from sfem_sumo.errors import UserError
from sfem_sumo.evaluate import evaluate_predictions, predict_windows
from sfem_sumo.nets.gaussian import gaussian_nll
from sfem_sumo.predict import batch_nll, future_displacements
from sfem_sumo.run_folder import StopSignals


@dataclass(frozen=True)
class TrainConfig:
    """Optimisation settings. Defaults are the paper's schedule.

    SGD (no momentum, as the lineage), ``lr`` until ``lr_decay_epoch`` then ``lr_after``,
    ``epochs`` in all, ``batch_size`` scenes per step, gradient norm clipped at ``clip_grad``.
    Selection: the epoch with the lowest val ``select_on`` ("NLL", "mADE", or "ADE" of the mean
    prediction) is kept.

    Loss: the mean NLL per agent-step (the paper), plus ``mean_loss_weight`` times the ADE of the
    mean path in model units (0 = the paper's loss; ours, for models whose users read the mean
    prediction: under the NLL alone, agents with small σ dominate how the mean is fitted).

    A model with a learned prior (``prior_net_hidden``) first fits it alone for ``prior_epochs``
    epochs of Adam at ``prior_lr`` on the ADE of its path (:mod:`sfem_sumo.train_prior`), then
    freezes it; the SGD epochs above train the rest.
    """

    #: epochs in all
    epochs: int = 250
    #: SGD learning rate until ``lr_decay_epoch``
    lr: float = 0.01
    #: the epoch from which ``lr_after`` applies
    lr_decay_epoch: int = 150
    #: learning rate from ``lr_decay_epoch`` on
    lr_after: float = 0.002
    #: scenes per optimiser step
    batch_size: int = 128
    #: SGD momentum (0, as the lineage)
    momentum: float = 0.0
    #: gradient norm clip (0 = off)
    clip_grad: float = 10.0
    #: seed of the initial weights, the batches and every random draw of training
    seed: int = 0
    #: val metric that picks the saved epoch: "NLL", "mADE", or "ADE" of the mean prediction
    select_on: str = "NLL"
    #: samples per agent in the val metrics
    val_samples: int = 20
    #: torch device ("cpu" or "cuda")
    device: str = "cpu"
    #: weight of the mean path's ADE (model units) added to the NLL loss (0 = the paper's loss)
    mean_loss_weight: float = 0.0
    #: Adam epochs that fit a learned prior alone before SGD (with ``prior_net_hidden``)
    prior_epochs: int = 6
    #: learning rate of those epochs
    prior_lr: float = 1e-3

    def __post_init__(self) -> None:
        if self.epochs < 1 or self.batch_size < 1 or self.lr_decay_epoch < 0 or self.val_samples < 1:
            raise UserError("epochs, batch size and val samples must be positive, lr decay epoch >= 0")
        for name, value, low, high in (("lr", self.lr, 0.0, None), ("lr_after", self.lr_after, 0.0, None),
                                       ("momentum", self.momentum, None, 1.0), ("clip_grad", self.clip_grad, None, None)):
            if not math.isfinite(value) or (low is not None and value <= low) or (high is not None and value >= high):
                raise UserError(f"--{name.replace('_', '-')} {value!r}: must be a finite number"
                                + (" > 0" if low is not None else " in [0, 1)" if high is not None else ""))
        if not (math.isfinite(self.mean_loss_weight) and self.mean_loss_weight >= 0):
            raise UserError(f"--mean-loss-weight {self.mean_loss_weight!r}: must be a finite number >= 0")
        if self.momentum < 0 or self.clip_grad < 0:
            raise UserError("--momentum and --clip-grad must be >= 0")
        if self.prior_epochs < 0 or not (math.isfinite(self.prior_lr) and self.prior_lr > 0):
            raise UserError("--prior-epochs must be >= 0 and --prior-lr a finite number > 0")
        if self.select_on not in ("NLL", "mADE", "ADE"):
            raise UserError(f"select_on must be NLL, mADE or ADE, not {self.select_on!r}")


def _lr_at(cfg: TrainConfig, epoch: int) -> float:
    return cfg.lr if epoch < cfg.lr_decay_epoch else cfg.lr_after


def state_path(out: Path) -> Path:
    return out.with_name(out.stem + ".state.pt")


def _write_logs(out: Path, history: list[dict]) -> None:
    if not history:
        return
    import io

    from sfem_sumo.run_folder import write_json, write_text

    text = io.StringIO()
    writer = csv.DictWriter(text, fieldnames=list(history[0]))
    writer.writeheader()
    writer.writerows(history)
    write_text(out.with_name(out.stem + ".log.csv"), text.getvalue())  # atomic: temp name + rename
    write_json(out.with_name(out.stem + ".log.json"), history)


def mean_path_ade(raw: torch.Tensor, batch, scale: float) -> torch.Tensor:
    """(B, N) ADE of the mean path (cumulated ``μ``) against the true future, model units, 0 at padding."""
    err = torch.cumsum(raw[..., :2] - future_displacements(batch, scale), dim=1)  # (B, T, N, 2)
    return torch.sqrt((err * err).sum(-1) + 1e-12).mean(1) * batch.mask


def _packed_mean_path_ade(raw: torch.Tensor, target: torch.Tensor) -> torch.Tensor:
    """:func:`mean_path_ade` on packed agents: raw (A, T, 5), target (A, T, 2) -> (A,)."""
    err = torch.cumsum(raw[..., :2] - target, dim=1)  # (A, T, 2)
    return torch.sqrt((err * err).sum(-1) + 1e-12).mean(1)


class TrainBatches:
    """The training windows cut into batches once (composition fixed by the seed, see
    :func:`~sfem_sumo.data.batching.pinned_batches`), each kept ready for the step: for a model
    with ``prepare``/``forward_prepared`` (SFEM-GCN) its prepared batch (kernels, masks, index
    maps and the packed target, computed once), else the collated :class:`Batch`. Every epoch
    visits them in the order :func:`~sfem_sumo.data.batching.epoch_order` draws.

    Attributes:
        windows: the window indices of each batch.
        items: per batch, what the step consumes, on ``cfg.device``.
    """

    def __init__(self, model: torch.nn.Module, ws: WindowSet, cfg: TrainConfig) -> None:
        self.windows = pinned_batches(ws.window_sizes, cfg.batch_size, cfg.seed)
        self.items = [_step_input(model, ws, idx, cfg.device) for idx in self.windows]

    def __len__(self) -> int:
        return len(self.items)


def _step_input(model: torch.nn.Module, ws: WindowSet, idx: np.ndarray, device: str):
    """What one step consumes for windows ``idx``: a prepared batch (models with ``prepare``)
    or the collated :class:`Batch`."""
    batch = collate_windows(ws, idx)
    if hasattr(model, "prepare"):
        return model.prepare(batch.obs, batch.class_id, batch.mask, batch.fut).to(device)
    return batch.to(device)


def step_loss(model: torch.nn.Module, item, cfg: TrainConfig) -> tuple[torch.Tensor, int]:
    """Training loss of one batch and its number of agents: the mean NLL per agent-step, plus
    ``cfg.mean_loss_weight`` times the mean-path ADE (model units)."""
    if isinstance(item, Batch):
        scale = model.cfg.coord_scale
        raw = model(item.obs, item.class_id, item.mask)  # (B, T, N, 5)
        n = item.mask.sum()
        loss = batch_nll(raw, item, scale).sum() / n
        if cfg.mean_loss_weight > 0:
            loss = loss + cfg.mean_loss_weight * (mean_path_ade(raw, item, scale).sum() / n)
        return loss, int(n)
    raw = model.forward_prepared(item)  # (A, T, 5) packed real agents
    n = item.n_agents
    loss = gaussian_nll(raw, item.target, compiled=True).mean(1).sum() / n  # (A, T) NLL -> scalar
    if cfg.mean_loss_weight > 0:
        loss = loss + cfg.mean_loss_weight * (_packed_mean_path_ade(raw, item.target).sum() / n)
    return loss, n


def make_optimizer(model: torch.nn.Module, cfg: TrainConfig) -> torch.optim.Optimizer:
    """The training optimiser: SGD at ``cfg.lr`` with ``cfg.momentum`` over the parameters that
    require gradients (the learning rate is set per epoch by :func:`train`).

    ``foreach``: one update per kind of operation over all tensors instead of one per parameter,
    the same arithmetic element by element (torch's default on the CPU is the per-parameter loop).
    """
    params = [p for p in model.parameters() if p.requires_grad]
    return torch.optim.SGD(params, lr=cfg.lr, momentum=cfg.momentum, foreach=True)


def train_one_epoch(
    model: torch.nn.Module,
    optimizer: torch.optim.Optimizer,
    ws: WindowSet,
    cfg: TrainConfig,
    epoch: int,
    progress: bool = True,
    batches: TrainBatches | None = None,
    per_epoch_batches: bool = False,
) -> float:
    """One pass over the training windows. Returns the mean training NLL (per agent-step).

    ``batches``: the run's :class:`TrainBatches` (built here when None). ``per_epoch_batches``:
    the scheme of runs started before batches were pinned (composition redrawn every epoch from
    ``(seed, epoch)``, each batch built at its step); :func:`train` uses it to resume them.
    """
    model.train()
    torch.manual_seed(cfg.seed * 100003 + epoch)
    if per_epoch_batches:
        rng = np.random.default_rng([cfg.seed, epoch])
        steps = (_step_input(model, ws, idx, cfg.device) for idx in bucketed_batches(ws.window_sizes, cfg.batch_size, rng))
        n_steps = -(-ws.n_windows // cfg.batch_size)
    else:
        batches = TrainBatches(model, ws, cfg) if batches is None else batches
        steps = (batches.items[i] for i in epoch_order(len(batches), cfg.seed, epoch))
        n_steps = len(batches)
    params = list(model.parameters())  # walked once, not at every step's clipping
    total, count = 0.0, 0
    bar = tqdm(steps, total=n_steps, desc=f"epoch {epoch + 1}/{cfg.epochs}", leave=False, disable=not progress,
               unit="batch")
    for item in bar:
        loss, n = step_loss(model, item, cfg)
        optimizer.zero_grad(set_to_none=True)
        loss.backward()
        if cfg.clip_grad > 0:
            torch.nn.utils.clip_grad_norm_(params, cfg.clip_grad, foreach=True)  # one norm over all grads
        optimizer.step()
        total += loss.item() * n
        count += n
        bar.set_postfix(nll=f"{total / count:.3f}", refresh=False)  # shown at the bar's own pace
    return total / max(count, 1)


def warm_up_training(model: torch.nn.Module, batches: TrainBatches, cfg: TrainConfig) -> float:
    """One training step's loss and backward pass on a copy of ``model`` (on its smallest
    batch), so that the compiled kernels of the training pass are compiled (about 30 s on a
    machine's first run; numba caches them) or loaded before the first epoch, not inside its
    first step. ``model`` itself is left as it was. Returns the seconds it took."""
    t0 = time.perf_counter()
    if batches.items:
        scratch = deepcopy(model)
        scratch.train()
        smallest = min(batches.items, key=lambda item: getattr(item, "n_agents", 0))
        loss, _ = step_loss(scratch, smallest, cfg)
        loss.backward()
    return time.perf_counter() - t0


#: the metrics an epoch's validation computes: those its log row and the selection use
VALIDATION_KEYS = ("mADE", "mFDE", "ADE", "FDE", "NLL")


def validate(model: torch.nn.Module, ws: WindowSet, cfg: TrainConfig) -> dict:
    """Val metrics with a fixed sampling seed: NLL, ADE/FDE of the mean, mADE/mFDE at K samples."""
    # the paper's independent sampling, so val mADE stays comparable across checkpoints' logs
    pred = predict_windows(model, ws, cfg.val_samples, seed=12345, device=cfg.device, sampling="independent")
    return evaluate_predictions(ws, pred, VALIDATION_KEYS)["overall"]


def _with_config_defaults(stored_id, model_cfg):
    """A stored run id with the model config options added since it was written set to their
    defaults (a run started before an option existed resumes: it ran with the default)."""
    if not isinstance(stored_id, dict) or not isinstance(stored_id.get("model"), dict):
        return stored_id
    try:
        full = json.loads(json.dumps(type(model_cfg)(**stored_id["model"]).to_dict()))
    except (TypeError, ValueError):  # options this version does not know: a different run
        return stored_id
    return stored_id | {"model": full}


def train(
    model: torch.nn.Module,
    train_ws: WindowSet,
    val_ws: WindowSet,
    cfg: TrainConfig,
    out: str | Path,
    data: DataSpec,
    data_info: dict | None = None,
    progress: bool = True,
    log=print,
) -> list[dict]:
    """Train ``model`` and write the best-on-val checkpoint to ``out``. Returns the epoch history.

    If ``out``'s state file exists from the same configuration, training continues after its
    last completed epoch.
    """
    out = Path(out)
    torch.manual_seed(cfg.seed)
    prior_net = getattr(model, "prior_net", None)
    if prior_net is not None:  # fitted in its own stage below, frozen while the rest trains
        prior_net.requires_grad_(False)
    optimizer = make_optimizer(model, cfg)
    history: list[dict] = []
    best = float("inf")
    start_epoch = 0
    sp = state_path(out)
    train_id = asdict(cfg) | {"device": None}
    if cfg.mean_loss_weight == 0.0:  # added later: in the id only when used, so older states resume
        del train_id["mean_loss_weight"]
    if prior_net is None:  # the same: only models with a learned prior have these in their id
        del train_id["prior_epochs"], train_id["prior_lr"]
    run_id = {"train": train_id, "model": model.cfg.to_dict(), "model_name": type(model).__name__,
              "batches": "pinned"}
    per_epoch_batches = False  # True only to resume a run started before batches were pinned
    prior_fit = None
    if sp.is_file():
        try:
            state = torch.load(sp, map_location=cfg.device, weights_only=True)
            if not isinstance(state, dict) or not {"run_id", "model", "optimizer", "history", "best", "epoch"} <= set(state):
                raise ValueError("fields missing")
        except Exception as exc:  # noqa: BLE001 - truncated, foreign or corrupt file
            raise UserError(
                f"{sp}: training state file is corrupt ({type(exc).__name__}); delete it to start over "
                f"(the best checkpoint {out.name}, if any, is kept)"
            ) from None
        stored_id = _with_config_defaults(state.get("run_id"), model.cfg)
        legacy_id = {k: v for k, v in run_id.items() if k != "batches"}
        per_epoch_batches = stored_id == json.loads(json.dumps(legacy_id))
        if not per_epoch_batches and stored_id != json.loads(json.dumps(run_id)):
            raise UserError(
                f"{sp} holds a run with other settings; delete it (and {out.name}) to start over, "
                "or choose another --out"
            )
        model.load_state_dict(state["model"])
        optimizer.load_state_dict(state["optimizer"])
        history, best, start_epoch = state["history"], state["best"], state["epoch"]
        prior_fit = state.get("prior_fit")
        log(f"resuming from {sp} after epoch {start_epoch}"
            + (" (a run started with batches redrawn every epoch: it keeps them)" if per_epoch_batches else ""))
    if prior_net is not None and prior_fit is None:  # a fresh run (or one killed before its first epoch)
        from sfem_sumo.train_prior import fit_learned_prior

        log(f"fitting the learned prior: {cfg.prior_epochs} epochs of Adam on the ADE of its path")
        prior_fit = fit_learned_prior(model, train_ws, val_ws, cfg.prior_epochs, cfg.prior_lr, seed=cfg.seed,
                                      device=cfg.device, progress=progress, log=log)
    batches = None if per_epoch_batches else TrainBatches(model, train_ws, cfg)  # built once, reused every epoch
    if batches is not None and start_epoch < cfg.epochs:
        # numba's compiler swallows a KeyboardInterrupt raised inside it (a Ctrl-C during a first
        # run's compile was lost): the signals are held and take effect once the kernels are ready
        with StopSignals(when="once the training kernels are compiled") as stop:
            warm = warm_up_training(model, batches, cfg)
        stop.check()
        if warm > 2.0:
            log(f"compiled the training kernels in {warm:.0f} s (once per machine: numba caches them)")
    info_base = {"train_config": asdict(cfg), "data": data_info or {}}
    if prior_fit is not None:
        info_base["prior_fit"] = prior_fit
    for epoch in range(start_epoch, cfg.epochs):
        for group in optimizer.param_groups:
            group["lr"] = _lr_at(cfg, epoch)
        t0 = time.perf_counter()
        train_nll = train_one_epoch(model, optimizer, train_ws, cfg, epoch, progress, batches, per_epoch_batches)
        t_train = time.perf_counter() - t0
        if not math.isfinite(train_nll):  # NaN weights from here on: every later epoch would be lost time
            if history and math.isfinite(best):
                kept = f"kept: the best checkpoint so far, {out} (val {cfg.select_on} {best:.4g}), and the state after epoch {epoch}"
            elif history:
                kept = f"kept: the state after epoch {epoch}"
            else:
                kept = "nothing was saved"
            raise UserError(
                f"training diverged in epoch {epoch + 1}: its mean training NLL is {train_nll} ({kept}). "
                f"Start a new run with a lower --lr (now {_lr_at(cfg, epoch)}) or a gradient clip "
                f"(--clip-grad, now {cfg.clip_grad}); resuming this one repeats the same steps")
        val = validate(model, val_ws, cfg)
        row = {
            "epoch": epoch + 1,
            "lr": _lr_at(cfg, epoch),
            "train_nll": train_nll,
            "val_nll": val["NLL"],
            "val_ADE": val["ADE"],
            "val_FDE": val["FDE"],
            "val_mADE": val["mADE"],
            "val_mFDE": val["mFDE"],
            "train_seconds": t_train,
            "epoch_seconds": time.perf_counter() - t0,
        }
        history.append(row)
        score = val[cfg.select_on]
        improved = bool(np.isfinite(score) and score < best)
        if improved:
            best = float(score)
            save_checkpoint(
                out, model, data, info_base | {"epoch": epoch + 1, "val": val, "selected_on": cfg.select_on}
            )
        log(
            f"epoch {epoch + 1:4d}  lr {row['lr']:.4f}  train NLL {train_nll:7.3f}  val NLL {val['NLL']:7.3f}  "
            f"val ADE {val['ADE']:7.2f}  val mADE {val['mADE']:7.2f}  {row['epoch_seconds']:5.1f}s (train {t_train:.1f}s)"
            + ("  *best" if improved else "")
        )
        state = {
            "run_id": run_id,
            "model": model.state_dict(),
            "optimizer": optimizer.state_dict(),
            "history": history,
            "best": best,
            "epoch": epoch + 1,
        }
        if prior_fit is not None:
            state["prior_fit"] = prior_fit
        from sfem_sumo import io

        io.atomic_write(sp, lambda fh, state=state: torch.save(state, fh))  # one line on failure (WriteError, DiskFull)
        _write_logs(out, history)
    return history
