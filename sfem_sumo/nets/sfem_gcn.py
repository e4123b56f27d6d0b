"""SFEM-GCN (the paper ``../shared/paper/sfem-gcn.tex``), with the ablation switches.

Per scene (T_obs observed steps, N agents):

1. node features: per-step displacements ``v_t = p_t - p_{t-1}`` (first step 0), in model units
   (data units divided by ``coord_scale``; 10 for SDD pixels as in the lineage's code);
2. position graph ``A^p_t`` and velocity graph ``A^v_t`` (bounded ``1/d`` kernels,
   :mod:`sfem_sumo.nets.graphs`), each passed through a small linear layer over time + PReLU
   (Semantics-STGCNN's "norm" layers);
3. semantic graph ``A^s``: one-hot classes tiled to (N, N, 2L), a linear 2L -> 1 + PReLU, the same
   for every step;
4. fusion: the graphs stacked along a feature axis (per pair: the 3·T_obs values) and a fully
   connected layer 3T -> T, then ``softplus`` so the fused adjacency ``A^f`` is non-negative
   (the paper's linear fusion may go negative, which leaves ``Λ^{-1/2}`` undefined);
5. ``Â_t = Λ_t^{-1/2}(A^f_t + I)Λ_t^{-1/2}``;
6. ``n_stgcn`` ST-GCNN layers (2 -> 5 channels, then 5 -> 5), residual;
7. TXP-CNN with ``n_txpcnn`` layers (T_obs -> T_pred), residual, PReLU, and an output conv;
8. output ``(B, T_pred, N, 5)``: bivariate Gaussian parameters of each future displacement.

The default (4 ST-GCNN, 2 TXP-CNN, all three graphs) has 4,392 trainable parameters
(paper: 4,420). ``tests/test_model.py`` pins the count.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass

import torch
import torch.nn.functional as F
from torch import nn

from sfem_sumo.nets.graphs import inverse_distance_kernel, nonnegative_normalized, within_radius
from sfem_sumo.nets.layers import TXPCNN, STGCNBlock, check_stack_config, residual_base
from sfem_sumo.nets.prior import LearnedPrior

OUTPUT_CHANNELS = 5


@dataclass(frozen=True)
class SFEMGCNConfig:
    """Architecture of SFEM-GCN. Defaults are the paper's model.

    Attributes:
        obs_len, pred_len: observed / predicted steps.
        num_classes: L, length of the one-hot class vector.
        n_stgcn, n_txpcnn: layer counts.
        use_position_graph, use_velocity_graph, use_semantic_graph: ablation switches
            (``False`` = the paper's "without PG / VG / SG"). At least one must be on.
        kernel_eps: lower bound on distances inside the ``1/d`` kernels, model units.
        txp_agent_kernel: TXP-CNN kernel width along the agent axis (3 = lineage; 1 = agent
            order independent).
        temporal_kernel: ST-GCNN temporal kernel.
        coord_scale: data units per model unit (10 for SDD pixels).
        interaction_radius: ``None`` (the paper): every pair of agents in a scene has an edge.
            A distance in data units: only agents closer than this at the last observed step
            are connected (in all graphs and steps), so the model's receptive field is finite
            and splitting a scene into radius neighbourhoods leaves its predictions unchanged
            (see ``docs/run.md``).
        velocity_residual: ``False`` (the paper): the network outputs each future step's
            displacement. ``True``: it outputs the difference from the last observed
            displacement (constant velocity), which is added back; the output layer then starts
            at zero, so an untrained network predicts exactly constant velocity (with unit
            Gaussians) and training moves away from it only where the data say so.
        residual_steps: with ``velocity_residual``, the constant velocity added back is the mean
            of the last ``residual_steps`` observed displacements (1: the last one; 4: the SDD
            baseline "CV over the last 4 steps", less noisy). At most ``obs_len - 1``.
        prior_mean_steps, prior_accel_damping, prior_accel_lag: with ``velocity_residual``, a
            class-aware kinematic base instead of constant velocity (``None``: not used; see
            :func:`~sfem_sumo.nets.layers.kinematic_prior`): per class id, the observed
            displacements averaged for the velocity, and the share of the recent acceleration
            (speed change over ``prior_accel_lag`` steps) carried into the future, the speed
            never below 0. Chosen per class on the SUMO val windows for the SUMO model
            (``docs/sumo.md``).
        prior_net_hidden, prior_net_layers: with ``velocity_residual``, a learned per-agent
            correction of that base in each agent's heading frame
            (:class:`~sfem_sumo.nets.prior.LearnedPrior`; ``None``: not used), an MLP of
            ``prior_net_layers`` hidden layers of ``prior_net_hidden`` units. Fitted first on
            the ADE of its own path, then frozen while the rest trains (``sfem-sumo train
            --prior-epochs``).
        graph_mean: with ``velocity_residual``, whether the graph network's mean output is added
            to the base (``True``, as before) or dropped (``False``): the mean path is then the
            base's (the learned prior's) and the graph network gives only the distribution
            around it (σ, ρ).
    """

    obs_len: int = 8
    pred_len: int = 12
    num_classes: int = 6
    n_stgcn: int = 4
    n_txpcnn: int = 2
    use_position_graph: bool = True
    use_velocity_graph: bool = True
    use_semantic_graph: bool = True
    kernel_eps: float = 0.1
    txp_agent_kernel: int = 3
    temporal_kernel: int = 3
    coord_scale: float = 10.0
    interaction_radius: float | None = None
    velocity_residual: bool = False
    residual_steps: int = 1
    prior_mean_steps: tuple[int, ...] | None = None
    prior_accel_damping: tuple[float, ...] | None = None
    prior_accel_lag: int = 2
    prior_net_hidden: int | None = None
    prior_net_layers: int = 2
    graph_mean: bool = True

    def __post_init__(self) -> None:
        # JSON (checkpoints, --set) gives lists; the config keeps tuples so that it stays hashable
        if self.prior_mean_steps is not None:
            object.__setattr__(self, "prior_mean_steps", tuple(int(v) for v in self.prior_mean_steps))
        if self.prior_accel_damping is not None:
            object.__setattr__(self, "prior_accel_damping", tuple(float(v) for v in self.prior_accel_damping))
        if not (self.use_position_graph or self.use_velocity_graph or self.use_semantic_graph):
            raise ValueError("SFEM-GCN needs at least one of the position, velocity, semantic graphs")
        check_stack_config(self)
        if self.interaction_radius is not None and not self.interaction_radius > 0:
            raise ValueError("interaction_radius must be positive or None")
        if not 1 <= self.residual_steps <= self.obs_len - 1:
            raise ValueError(f"residual_steps must be in 1..{self.obs_len - 1} (observed displacements)")
        for name in ("prior_mean_steps", "prior_accel_damping"):
            values = getattr(self, name)
            if values is None:
                continue
            if not self.velocity_residual:
                raise ValueError(f"{name} needs velocity_residual = true")
            if len(values) != self.num_classes:
                raise ValueError(f"{name} needs one value per class ({self.num_classes}), got {len(values)}")
        if self.prior_mean_steps is not None and not all(1 <= v <= self.obs_len - 1 for v in self.prior_mean_steps):
            raise ValueError(f"prior_mean_steps must be in 1..{self.obs_len - 1} (observed displacements)")
        if self.prior_accel_damping is not None and not all(0.0 <= v <= 2.0 for v in self.prior_accel_damping):
            raise ValueError("prior_accel_damping values must be in 0..2")
        if not 1 <= self.prior_accel_lag <= self.obs_len - 2:
            raise ValueError(f"prior_accel_lag must be in 1..{self.obs_len - 2}")
        if not self.graph_mean and not self.velocity_residual:
            raise ValueError("graph_mean = false needs velocity_residual = true (the mean is the base's)")
        if self.prior_net_hidden is not None:
            if not self.velocity_residual:
                raise ValueError("prior_net_hidden needs velocity_residual = true")
            if self.prior_net_hidden < 1 or self.prior_net_layers < 1:
                raise ValueError("prior_net_hidden and prior_net_layers must be >= 1")

    def to_dict(self) -> dict:
        return asdict(self)


class FusedGraph(nn.Module):
    """Position, velocity and semantic graphs fused into one non-negative adjacency per step."""

    def __init__(self, cfg: SFEMGCNConfig) -> None:
        super().__init__()
        self.cfg = cfg
        T = cfg.obs_len
        n_graphs = 0
        if cfg.use_position_graph:
            self.pos_norm = nn.Linear(T, T)
            self.pos_act = nn.PReLU()
            n_graphs += 1
        if cfg.use_velocity_graph:
            self.vel_norm = nn.Linear(T, T)
            self.vel_act = nn.PReLU()
            n_graphs += 1
        if cfg.use_semantic_graph:
            self.semantic = nn.Linear(2 * cfg.num_classes, 1)
            self.sem_act = nn.PReLU()
            n_graphs += 1
        self.fusion = nn.Linear(n_graphs * T, T)

    def semantic_graph(self, class_id: torch.Tensor) -> torch.Tensor:
        """(B, N) class ids -> (B, N, N) ``A^s``: linear over [onehot_i, onehot_j], PReLU."""
        onehot = F.one_hot(class_id, self.cfg.num_classes).to(self.semantic.weight.dtype)  # (B, N, L)
        w = self.semantic.weight[0]  # (2L,)
        L = self.cfg.num_classes
        # Linear([e_i, e_j]) = e_i·w[:L] + e_j·w[L:] + b, computed without the (N, N, 2L) tensor.
        row = onehot @ w[:L]  # (B, N)
        col = onehot @ w[L:]  # (B, N)
        return self.sem_act(row[:, :, None] + col[:, None, :] + self.semantic.bias)

    def forward(
        self, pos: torch.Tensor, vel: torch.Tensor, class_id: torch.Tensor, mask: torch.Tensor
    ) -> torch.Tensor:
        """pos, vel: (B, T, N, 2) model units; class_id, mask: (B, N). Returns ``Â``: (B, T, N, N)."""
        B, T, N, _ = pos.shape
        pair = (mask[:, :, None] & mask[:, None, :])[:, None]  # (B, 1, N, N)
        if self.cfg.interaction_radius is not None:
            pair = pair & within_radius(pos[:, -1], self.cfg.interaction_radius / self.cfg.coord_scale)[:, None]
        feats = []  # each (B, N, N, T)
        if self.cfg.use_position_graph:
            a_p = inverse_distance_kernel(pos, pair, self.cfg.kernel_eps).permute(0, 2, 3, 1)
            feats.append(self.pos_act(self.pos_norm(a_p)))
        if self.cfg.use_velocity_graph:
            a_v = inverse_distance_kernel(vel, pair, self.cfg.kernel_eps).permute(0, 2, 3, 1)
            feats.append(self.vel_act(self.vel_norm(a_v)))
        if self.cfg.use_semantic_graph:
            a_s = self.semantic_graph(class_id)  # (B, N, N)
            feats.append(a_s[..., None].expand(B, N, N, T))
        return nonnegative_normalized(self.fusion(torch.cat(feats, dim=-1)), pair, mask)


class SFEMGCN(nn.Module):
    """SFEM-GCN. ``forward`` maps observed positions to Gaussian parameters; it does not train."""

    def __init__(self, cfg: SFEMGCNConfig = SFEMGCNConfig()) -> None:
        super().__init__()
        self.cfg = cfg
        self.graph = FusedGraph(cfg)
        blocks = [STGCNBlock(2, OUTPUT_CHANNELS, cfg.temporal_kernel)]
        blocks += [
            STGCNBlock(OUTPUT_CHANNELS, OUTPUT_CHANNELS, cfg.temporal_kernel) for _ in range(cfg.n_stgcn - 1)
        ]
        self.stgcn = nn.ModuleList(blocks)
        self.txp = TXPCNN(cfg.obs_len, cfg.pred_len, cfg.n_txpcnn, cfg.txp_agent_kernel)
        self.prior_net = (
            LearnedPrior(cfg.obs_len, cfg.pred_len, cfg.num_classes, cfg.prior_net_hidden, cfg.prior_net_layers)
            if cfg.prior_net_hidden is not None else None
        )
        if cfg.velocity_residual:  # start exactly at constant velocity (unit Gaussians around it)
            nn.init.zeros_(self.txp.out.weight)
            nn.init.zeros_(self.txp.out.bias)

    def forward(self, obs: torch.Tensor, class_id: torch.Tensor, mask: torch.Tensor) -> torch.Tensor:
        """Gaussian parameters of future displacements.

        Computed on packed agents (:func:`sfem_sumo.nets.packed.packed_forward`): the same
        function as :meth:`forward_padded`, in training and eval mode, about twice as fast.

        Args:
            obs: (B, T_obs, N, 2) observed positions in data units.
            class_id: (B, N) int64 class ids.
            mask: (B, N) bool real agents.

        Returns:
            (B, T_pred, N, 5) raw parameters in model units (see :mod:`sfem_sumo.nets.gaussian`),
            zero at padded agents.
        """
        from sfem_sumo.nets.packed import packed_forward

        return packed_forward(self, obs, class_id, mask)

    def prepare(self, obs: torch.Tensor, class_id: torch.Tensor, mask: torch.Tensor, fut: torch.Tensor | None = None):
        """The data-only part of :meth:`forward` (kernels, masks, index maps), reusable across
        steps: a :class:`~sfem_sumo.nets.packed.PreparedBatch`. ``fut`` (B, T_pred, N, 2),
        data units, adds the packed training target."""
        from sfem_sumo.nets.packed import prepare_batch

        return prepare_batch(self.cfg, obs, class_id, mask, fut)

    def forward_prepared(self, prep) -> torch.Tensor:
        """:meth:`forward` on a prepared batch; returns (A, T_pred, 5) packed real agents."""
        from sfem_sumo.nets.packed import prepared_forward

        return prepared_forward(self, prep)

    def forward_padded(self, obs: torch.Tensor, class_id: torch.Tensor, mask: torch.Tensor) -> torch.Tensor:
        """:meth:`forward` on padded ``(B, C, T, N)`` tensors layer by layer: the reference
        implementation the packed and edge-list passes are tested against."""
        pos = obs / self.cfg.coord_scale  # (B, T, N, 2)
        vel = torch.cat([torch.zeros_like(pos[:, :1]), pos[:, 1:] - pos[:, :-1]], dim=1)  # (B, T, N, 2)
        m = mask[:, None, None, :].to(pos.dtype)  # (B, 1, 1, N)
        vel = vel * m.permute(0, 2, 3, 1)
        adj = self.graph(pos, vel, class_id, mask)  # (B, T, N, N)
        x = vel.permute(0, 3, 1, 2)  # (B, 2, T, N)
        for block in self.stgcn:
            x = block(x, adj, m)  # (B, 5, T, N)
        v = self.txp(x.permute(0, 2, 1, 3), m).permute(0, 1, 3, 2)  # (B, T_pred, N, 5)
        if self.cfg.velocity_residual:  # + constant velocity (or the kinematic prior), every future step
            B, T, N, _ = vel.shape
            base = residual_base(vel.permute(0, 2, 1, 3).reshape(B * N, T, 2), class_id.reshape(B * N), self.cfg,
                                 self.prior_net)
            base = base.reshape(B, N, -1, 2).permute(0, 2, 1, 3) * m.permute(0, 1, 3, 2)  # (B, T_pred or 1, N, 2); 0 at padding
            if not self.cfg.graph_mean:  # the mean is the base's alone
                v = torch.cat([torch.zeros_like(v[..., :2]), v[..., 2:]], dim=-1)
            v = v + F.pad(base, (0, 3))  # (vx, vy, 0, 0, 0)
        return v


def count_parameters(model: nn.Module) -> int:
    """Number of trainable parameters."""
    return sum(p.numel() for p in model.parameters() if p.requires_grad)
