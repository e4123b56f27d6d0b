"""Fitting the learned prior (:class:`~sfem_sumo.nets.prior.LearnedPrior`) before the graph
network trains: the first stage of ``sfem-sumo train`` for a model with ``prior_net_hidden``.

The prior works per agent, so its data are the agent-windows of the training set, not scenes:
its features are computed once, and Adam fits it on the ADE of its mean path (model units),
``epochs`` passes over the rows in an order drawn from ``seed``. The epoch with the lowest ADE on
the validation agent-windows is kept; the prior is then frozen (``requires_grad`` off) so that
the graph network's training (NLL + mean loss) cannot pull its mean away.

Deterministic: the same data, seed and settings give the same weights, so a training run killed
during this stage redoes it identically when restarted.
"""

from __future__ import annotations

import copy
import time

import torch
from tqdm import tqdm

from sfem_sumo.data.windows import WindowSet
from sfem_sumo.nets.layers import kinematic_base


def prior_inputs(model, ws: WindowSet, device: str = "cpu") -> dict[str, torch.Tensor]:
    """The learned prior's fixed inputs on every agent-window of ``ws``.

    Returns ``feats`` (A, F), ``frames`` (A, 2, 2), ``base`` (A, T_pred, 2) per-step displacements
    of the kinematic base and ``target`` (A, T_pred, 2) the true ones, all model units.
    """
    cfg = model.cfg
    traj = torch.as_tensor(ws.traj, dtype=torch.float32) / cfg.coord_scale  # (A, T_obs + T_pred, 2)
    obs = traj[:, : cfg.obs_len]
    vel = torch.cat([torch.zeros_like(obs[:, :1]), obs[:, 1:] - obs[:, :-1]], dim=1)  # (A, T_obs, 2)
    target = traj[:, cfg.obs_len :] - traj[:, cfg.obs_len - 1 : -1]  # (A, T_pred, 2)
    class_id = torch.as_tensor(ws.class_id, dtype=torch.int64)
    with torch.no_grad():
        base = kinematic_base(vel, class_id, cfg).expand(-1, cfg.pred_len, -1).contiguous()
        feats, frames = model.prior_net.features(vel, class_id, base)
    return {k: v.to(device) for k, v in
            {"feats": feats, "frames": frames, "base": base, "target": target}.items()}


def path_ade(disp: torch.Tensor, target: torch.Tensor) -> torch.Tensor:
    """(A, T, 2) predicted and true per-step displacements -> (A,) ADE of the cumulated paths."""
    err = (disp - target).cumsum(1)  # (A, T, 2)
    return torch.sqrt((err * err).sum(-1) + 1e-12).mean(1)


def _rows_ade(prior, data: dict[str, torch.Tensor], rows) -> torch.Tensor:
    """(R,) ADE of the prior's path on rows ``rows`` (a slice or an index tensor) of ``data``."""
    return path_ade(prior.from_features(data["feats"][rows], data["frames"][rows], data["base"][rows]),
                    data["target"][rows])


def _ade(prior, data: dict[str, torch.Tensor], chunk: int = 65536) -> float:
    with torch.no_grad():
        n = data["feats"].shape[0]
        total = sum(_rows_ade(prior, data, slice(i, i + chunk)).sum().item() for i in range(0, n, chunk))
        return total / max(n, 1)


def fit_learned_prior(
    model,
    train_ws: WindowSet,
    val_ws: WindowSet,
    epochs: int,
    lr: float = 1e-3,
    batch_size: int = 1024,
    seed: int = 0,
    device: str = "cpu",
    progress: bool = True,
    log=print,
) -> dict:
    """Fit ``model.prior_net`` on the ADE of its path, keep its best epoch on val (epoch 0, the
    untrained prior, included), freeze it.

    Returns a summary: ``{"epochs", "val_ADE_base", "val_ADE", "best_epoch", "history", "seconds"}``
    (ADE in data units: the base's, i.e. the untrained prior's, and the fitted prior's).
    """
    prior = model.prior_net
    if prior is None:
        raise ValueError("the model has no learned prior (prior_net_hidden)")
    scale = float(model.cfg.coord_scale)
    t0 = time.perf_counter()
    train = prior_inputs(model, train_ws, device)
    val = prior_inputs(model, val_ws, device)
    prior.requires_grad_(True)
    opt = torch.optim.Adam(prior.parameters(), lr=lr)
    gen = torch.Generator().manual_seed(seed)
    torch.manual_seed(seed)
    base_ade = _ade(prior, val) * scale  # the output layer starts at zero: the base itself
    # epoch 0 (the untrained prior, i.e. its base) is a candidate too: the stage never makes it worse on val
    best, best_state, best_epoch, history = base_ade, copy.deepcopy(prior.state_dict()), 0, []
    n = train["feats"].shape[0]
    for epoch in range(epochs):
        prior.train()
        order = torch.randperm(n, generator=gen)
        total = 0.0
        bar = tqdm(range(0, n, batch_size), desc=f"prior {epoch + 1}/{epochs}", leave=False, disable=not progress,
                   unit="batch")
        for i in bar:
            idx = order[i : i + batch_size].to(device)
            loss = _rows_ade(prior, train, idx).mean()
            opt.zero_grad(set_to_none=True)
            loss.backward()
            opt.step()
            total += loss.item() * len(idx)
        prior.eval()
        val_ade = _ade(prior, val) * scale
        history.append({"epoch": epoch + 1, "train_ADE": total / n * scale, "val_ADE": val_ade})
        improved = val_ade < best
        if improved:
            best, best_state, best_epoch = val_ade, copy.deepcopy(prior.state_dict()), epoch + 1
        log(f"prior {epoch + 1:3d}  train ADE {total / n * scale:7.3f}  val ADE {val_ade:7.3f} "
            f"(untrained {base_ade:.3f})" + ("  *best" if improved else ""))
    prior.load_state_dict(best_state)
    prior.requires_grad_(False)
    return {"epochs": epochs, "val_ADE_base": base_ade, "val_ADE": best,
            "best_epoch": best_epoch, "history": history, "seconds": time.perf_counter() - t0}
