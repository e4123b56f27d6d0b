"""The learned baselines of the SFEM-GCN paper: Social-STGCNN and Semantics-STGCNN.

Both are built from the blocks SFEM-GCN uses (:mod:`sfem_sumo.nets.layers`) and share its
interface: ``forward(obs (B, T_obs, N, 2) data units, class_id (B, N), mask (B, N)) ->
(B, T_pred, N, 5)`` raw Gaussian parameters of the future displacements in model units
(``data / cfg.coord_scale``), so :func:`sfem_sumo.predict.predict_batch` and
:func:`sfem_sumo.train.train` work unchanged.

**Social-STGCNN** (Mohamed et al., CVPR 2020), as published: node features are the per-step
displacements; the graph of step ``t`` is ``a_ij = 1/||v_i - v_j||`` over those displacements
(0 when equal; so it is a velocity graph, see ``docs/model.md``) with a self loop of weight 1,
and the published code replaces it by networkx's *normalised Laplacian*

    L_t = D^{-1/2} (D - A_t) D^{-1/2} = I - D^{-1/2} A_t D^{-1/2},   D = diag(row sums of A_t),

with the self loop counted in ``A_t`` and in ``D`` (so ``D >= 1`` and nothing is undefined).
That operator, not a normalised adjacency, is what its graph convolution multiplies by. Two
consequences reproduced exactly here (vectorised, no networkx): an agent with no edges at step
``t`` (all displacement gaps zero, e.g. everyone at step 0, where displacements are 0) has
``D = 1`` and a zero row, i.e. its features are dropped at that step; and the off-diagonal
entries are ``-a_ij / sqrt(D_i D_j)``. (Without the self loop, networkx would give
``I - D^{-1/2} A D^{-1/2}`` for connected nodes and a zero row, not 1 on the diagonal, for
isolated ones; the published graph always has the self loop.) Padded agents have no edges and
so zero rows, and a padded scene gives exactly the result of the scene alone. 1 ST-GCNN layer
(2 -> 5) + 5 TXP-CNN layers + output conv: 7,563 trainable parameters, the published count.
The distance is clamped below at ``kernel_eps`` (0.01 model units = 0.1 px): SDD positions are
bounding-box centres on a half-pixel grid, so a non-zero displacement gap is at least 0.05
model units and the clamp never changes an SDD graph; it only bounds the kernel on live data.

**Semantics-STGCNN** (Rainbow et al., 2021): Social-STGCNN's layers with a learned graph:

- distance kernel ``A^d`` (the same displacement kernel, bounded at ``kernel_eps``), passed
  through a linear "norm" layer over time ``T -> T`` + PReLU;
- semantic graph: the one-hot classes tiled to (N, N, 2L), a linear ``2L -> 1`` + PReLU,
  repeated over the ``T`` steps, then its own linear norm layer ``T -> T`` + PReLU;
- the two concatenated along time (``2T`` values per pair) and a linear ``2T -> T``;
- **choice**: ``softplus`` after that linear (instead of the published PReLU), so the fused
  adjacency is non-negative and the degree of ``A + I`` is at least 1, as in SFEM-GCN;
- ``Â_t = Λ^{-1/2}(A^f_t + I)Λ^{-1/2}`` (:func:`sfem_sumo.nets.graphs.normalized_adjacency`):
  a learned graph cannot go through networkx, and this is the normalisation its successor uses.

Its exact count is 7,859 trainable parameters (published: 7,852; the published code is not
available to pin the remaining 7: its split of biases/PReLUs over the small linear layers).
"""

from __future__ import annotations

from dataclasses import asdict, dataclass

import torch
import torch.nn.functional as F
from torch import nn

from sfem_sumo.nets.graphs import inverse_distance_kernel, nonnegative_normalized
from sfem_sumo.nets.layers import TXPCNN, STGCNBlock, check_stack_config

OUTPUT_CHANNELS = 5


def displacements(pos: torch.Tensor, mask: torch.Tensor) -> torch.Tensor:
    """Per-step displacements, first step 0, zero at padding. pos (B, T, N, 2), mask (B, N) bool."""
    vel = torch.cat([torch.zeros_like(pos[:, :1]), pos[:, 1:] - pos[:, :-1]], dim=1)  # (B, T, N, 2)
    return vel * mask[:, None, :, None].to(pos.dtype)


def social_laplacian(vel: torch.Tensor, mask: torch.Tensor, eps: float) -> torch.Tensor:
    """Social-STGCNN's graph operator: networkx's normalised Laplacian of ``1/||v_i - v_j|| + I``.

    Args:
        vel: (B, T, N, 2) per-step displacements, model units.
        mask: (B, N) bool real agents.
        eps: lower bound on the displacement gap inside ``1/d``.

    Returns:
        (B, T, N, N) ``L_t = I - D^{-1/2} A_t D^{-1/2}`` with ``A_t`` including the unit self
        loop of real agents and ``D`` its row sums (>= 1); zero rows/columns at padding.
    """
    pair = (mask[:, :, None] & mask[:, None, :])[:, None]  # (B, 1, N, N)
    N = vel.shape[2]
    eye = torch.eye(N, dtype=vel.dtype, device=vel.device)
    self_loop = eye * mask[:, None, :, None].to(vel.dtype)  # (B, 1, N, N), 1 on real diagonal
    a = inverse_distance_kernel(vel, pair, eps) + self_loop  # (B, T, N, N)
    deg = a.sum(-1)  # (B, T, N); >= 1 for real agents, 0 at padding
    inv_sqrt = torch.where(deg > 0, deg.clamp(min=1e-12).rsqrt(), torch.zeros_like(deg))
    norm = inv_sqrt[..., :, None] * a * inv_sqrt[..., None, :]  # D^-1/2 A D^-1/2
    return self_loop - norm  # padding rows: 0 - 0


@dataclass(frozen=True)
class SocialSTGCNNConfig:
    """Architecture of Social-STGCNN. Defaults are the published model (7,563 parameters)."""

    #: observed steps
    obs_len: int = 8
    #: predicted steps
    pred_len: int = 12
    #: length of the one-hot class vector (unused by Social-STGCNN; kept so every model's
    #: config reads the same)
    num_classes: int = 6
    #: ST-GCNN layers (published: 1)
    n_stgcn: int = 1
    #: TXP-CNN layers (published: 5)
    n_txpcnn: int = 5
    #: lower bound on displacement gaps inside ``1/d``, model units
    kernel_eps: float = 0.01
    #: TXP-CNN kernel width along the agent axis (3 = published)
    txp_agent_kernel: int = 3
    #: ST-GCNN temporal kernel
    temporal_kernel: int = 3
    #: data units per model unit (10 for SDD pixels)
    coord_scale: float = 10.0

    def __post_init__(self) -> None:
        check_stack_config(self)

    def to_dict(self) -> dict:
        return asdict(self)


@dataclass(frozen=True)
class SemanticsSTGCNNConfig(SocialSTGCNNConfig):
    """Architecture of Semantics-STGCNN: Social-STGCNN's layers with a learned semantic graph.

    Same fields as :class:`SocialSTGCNNConfig`; ``kernel_eps`` defaults to SFEM-GCN's 0.1 because
    the kernel here feeds a linear layer, where its size matters, not only its ratios.
    """

    kernel_eps: float = 0.1


class _STGCNNBackbone(nn.Module):
    """ST-GCNN stack + TXP-CNN on displacements, given a per-step graph operator."""

    def __init__(self, cfg: SocialSTGCNNConfig) -> None:
        super().__init__()
        blocks = [STGCNBlock(2, OUTPUT_CHANNELS, cfg.temporal_kernel)]
        blocks += [
            STGCNBlock(OUTPUT_CHANNELS, OUTPUT_CHANNELS, cfg.temporal_kernel) for _ in range(cfg.n_stgcn - 1)
        ]
        self.stgcn = nn.ModuleList(blocks)
        self.txp = TXPCNN(cfg.obs_len, cfg.pred_len, cfg.n_txpcnn, cfg.txp_agent_kernel)

    def forward(self, vel: torch.Tensor, adj: torch.Tensor, m: torch.Tensor) -> torch.Tensor:
        # vel: (B, T, N, 2); adj: (B, T, N, N); m: (B, 1, 1, N) float
        x = vel.permute(0, 3, 1, 2)  # (B, 2, T, N)
        for block in self.stgcn:
            x = block(x, adj, m)  # (B, 5, T, N)
        v = self.txp(x.permute(0, 2, 1, 3), m)  # (B, T_pred, 5, N)
        return v.permute(0, 1, 3, 2)  # (B, T_pred, N, 5)


class SocialSTGCNN(nn.Module):
    """Social-STGCNN with the published graph (normalised Laplacian of the displacement kernel)."""

    def __init__(self, cfg: SocialSTGCNNConfig = SocialSTGCNNConfig()) -> None:
        super().__init__()
        self.cfg = cfg
        self.backbone = _STGCNNBackbone(cfg)

    def graph(self, vel: torch.Tensor, class_id: torch.Tensor, mask: torch.Tensor) -> torch.Tensor:
        """(B, T, N, N) graph operator of each step (``class_id`` unused)."""
        return social_laplacian(vel, mask, self.cfg.kernel_eps)

    def forward(self, obs: torch.Tensor, class_id: torch.Tensor, mask: torch.Tensor) -> torch.Tensor:
        """obs (B, T_obs, N, 2) data units, class_id/mask (B, N) -> (B, T_pred, N, 5) model units."""
        vel = displacements(obs / self.cfg.coord_scale, mask)  # (B, T, N, 2)
        m = mask[:, None, None, :].to(vel.dtype)  # (B, 1, 1, N)
        return self.backbone(vel, self.graph(vel, class_id, mask), m)


class SemanticFusedGraph(nn.Module):
    """Semantics-STGCNN's graph: displacement kernel and semantic graph fused over time."""

    def __init__(self, cfg: SemanticsSTGCNNConfig) -> None:
        super().__init__()
        self.cfg = cfg
        T, L = cfg.obs_len, cfg.num_classes
        self.dist_norm = nn.Linear(T, T)
        self.dist_act = nn.PReLU()
        self.semantic = nn.Linear(2 * L, 1)
        self.sem_act = nn.PReLU()
        self.sem_norm = nn.Linear(T, T)
        self.sem_norm_act = nn.PReLU()
        self.fusion = nn.Linear(2 * T, T)

    def forward(self, vel: torch.Tensor, class_id: torch.Tensor, mask: torch.Tensor) -> torch.Tensor:
        """vel (B, T, N, 2) model units, class_id/mask (B, N) -> ``Â`` (B, T, N, N)."""
        B, T, N, _ = vel.shape
        L = self.cfg.num_classes
        pair = (mask[:, :, None] & mask[:, None, :])[:, None]  # (B, 1, N, N)
        a_d = inverse_distance_kernel(vel, pair, self.cfg.kernel_eps).permute(0, 2, 3, 1)  # (B, N, N, T)
        a_d = self.dist_act(self.dist_norm(a_d))
        onehot = F.one_hot(class_id, L).to(vel.dtype)  # (B, N, L)
        tiled = torch.cat(
            [onehot[:, :, None, :].expand(B, N, N, L), onehot[:, None, :, :].expand(B, N, N, L)], dim=-1
        )  # (B, N, N, 2L): [row agent's one-hot, column agent's]
        a_s = self.sem_act(self.semantic(tiled))  # (B, N, N, 1)
        a_s = self.sem_norm_act(self.sem_norm(a_s.expand(B, N, N, T)))  # (B, N, N, T)
        return nonnegative_normalized(self.fusion(torch.cat([a_d, a_s], dim=-1)), pair, mask)


class SemanticsSTGCNN(nn.Module):
    """Semantics-STGCNN: Social-STGCNN's layers on the learned semantic + distance graph."""

    def __init__(self, cfg: SemanticsSTGCNNConfig = SemanticsSTGCNNConfig()) -> None:
        super().__init__()
        self.cfg = cfg
        self.fused = SemanticFusedGraph(cfg)
        self.backbone = _STGCNNBackbone(cfg)

    def graph(self, vel: torch.Tensor, class_id: torch.Tensor, mask: torch.Tensor) -> torch.Tensor:
        """(B, T, N, N) normalised fused adjacency of each step."""
        return self.fused(vel, class_id, mask)

    def forward(self, obs: torch.Tensor, class_id: torch.Tensor, mask: torch.Tensor) -> torch.Tensor:
        """obs (B, T_obs, N, 2) data units, class_id/mask (B, N) -> (B, T_pred, N, 5) model units."""
        vel = displacements(obs / self.cfg.coord_scale, mask)  # (B, T, N, 2)
        m = mask[:, None, None, :].to(vel.dtype)  # (B, 1, 1, N)
        return self.backbone(vel, self.graph(vel, class_id, mask), m)
