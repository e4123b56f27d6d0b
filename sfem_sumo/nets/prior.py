"""The learned prior: a per-agent network in each agent's own heading frame that corrects the
kinematic prior's mean path (an option of the improved SFEM-GCN, off in the paper's model).

Why: SFEM-GCN's node features are displacements in world coordinates, and its few channels mix
them linearly before each PReLU, so behaviour that is simple in an agent's own frame ("slowing
down", "turning left", "keeps to the kerb") is a different function for every heading. On the
SUMO val windows the trained SUMO network's mean was no better than its kinematic prior (0.536
against 0.535 m ADE), while a small per-agent network on heading-frame features, fitted on the
ADE of its path, cut the prior's ADE by 16 % (``docs/sumo.md``).

What it computes, per agent (model units, no interaction: the graph network adds that):

1. the frame: forward = direction of the last two observed displacements, left = forward turned
   by +90°; an agent that has not moved keeps the world axes;
2. features: the observed displacements in that frame (T_obs - 1 steps × 2), their lengths, the
   base path (the kinematic prior's cumulated displacements) in that frame at three future
   steps, and the one-hot class;
3. an MLP (ReLU) to a correction of every future step's displacement in the frame, turned back
   to world axes and added to the base. The output layer starts at zero, so an untrained
   network is exactly the kinematic prior.

It is fitted on its own first (:func:`sfem_sumo.train_prior.fit_learned_prior`, the ADE of its
mean path), then frozen while the graph network trains on top of it.
"""

from __future__ import annotations

import torch
from torch import nn


def _base_steps(pred_len: int) -> tuple[int, ...]:
    """Future steps (0-based) at which the base path enters the features: first, middle, last."""
    return (0, pred_len // 2 - 1, pred_len - 1) if pred_len >= 3 else tuple(range(pred_len))


def heading_frame(vel: torch.Tensor, eps: float = 1e-6) -> torch.Tensor:
    """(A, T_obs, 2) displacements -> (A, 2, 2) rotations whose rows are (forward, left).

    Forward is the direction of the sum of the last two displacements; where that is shorter
    than ``eps`` (the agent stands) the world axes are kept."""
    h = vel[:, -1] + vel[:, -2]  # (A, 2)
    n = h.norm(dim=-1, keepdim=True)  # (A, 1)
    moving = n > eps
    fwd = torch.where(moving, h / n.clamp_min(eps), torch.tensor([1.0, 0.0], dtype=vel.dtype, device=vel.device))
    left = torch.stack([-fwd[:, 1], fwd[:, 0]], dim=-1)  # (A, 2)
    return torch.stack([fwd, left], dim=1)  # (A, 2, 2)


class LearnedPrior(nn.Module):
    """The per-agent heading-frame correction of the base path (see the module docstring).

    Args:
        obs_len, pred_len: observed / predicted steps.
        num_classes: length of the one-hot class input.
        hidden: width of each hidden layer.
        layers: number of hidden layers (at least 1).
    """

    def __init__(self, obs_len: int, pred_len: int, num_classes: int, hidden: int, layers: int = 2) -> None:
        super().__init__()
        if hidden < 1 or layers < 1:
            raise ValueError("the learned prior needs hidden >= 1 and layers >= 1")
        self.obs_len, self.pred_len, self.num_classes = obs_len, pred_len, num_classes
        self.base_steps = _base_steps(pred_len)
        n_in = 3 * (obs_len - 1) + 2 * len(self.base_steps) + num_classes
        dims = [n_in] + [hidden] * layers
        mods: list[nn.Module] = []
        for a, b in zip(dims[:-1], dims[1:]):
            mods += [nn.Linear(a, b), nn.ReLU()]
        self.hidden = nn.Sequential(*mods)
        self.out = nn.Linear(hidden, 2 * pred_len)
        nn.init.zeros_(self.out.weight)  # an untrained prior network is exactly its base
        nn.init.zeros_(self.out.bias)

    def features(self, vel: torch.Tensor, class_id: torch.Tensor, base: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        """The network's input and each agent's frame.

        Args:
            vel: (A, T_obs, 2) observed displacements (first step 0), model units.
            class_id: (A,) int64.
            base: (A, T_pred, 2) the base's per-step displacements.

        Returns:
            features (A, F); frames (A, 2, 2).
        """
        R = heading_frame(vel)  # (A, 2, 2)
        steps = vel[:, 1:]  # (A, T_obs - 1, 2)
        local = torch.einsum("aij,atj->ati", R, steps)  # (A, T_obs - 1, 2)
        speed = steps.norm(dim=-1)  # (A, T_obs - 1)
        path = torch.einsum("aij,atj->ati", R, base.cumsum(1)[:, list(self.base_steps)])  # (A, 3, 2)
        onehot = nn.functional.one_hot(class_id, self.num_classes).to(vel.dtype)  # (A, L)
        A = vel.shape[0]
        return torch.cat([local.reshape(A, -1), speed, path.reshape(A, -1), onehot], dim=1), R

    def from_features(self, feats: torch.Tensor, R: torch.Tensor, base: torch.Tensor) -> torch.Tensor:
        """(A, F) features, (A, 2, 2) frames, (A, T_pred, 2) base -> (A, T_pred, 2) displacements."""
        corr = self.out(self.hidden(feats)).view(-1, self.pred_len, 2)  # (A, T_pred, 2) in the frame
        return base + torch.einsum("aji,atj->ati", R, corr)  # R^T: back to world axes

    def forward(self, vel: torch.Tensor, class_id: torch.Tensor, base: torch.Tensor) -> torch.Tensor:
        """(A, T_obs, 2) displacements, (A,) classes, (A, T_pred, 2) base -> (A, T_pred, 2)."""
        feats, R = self.features(vel, class_id, base)
        return self.from_features(feats, R, base)
