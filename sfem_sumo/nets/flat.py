"""SFEM-GCN inference on a flat set of agents and an edge list, without padding.

:class:`~sfem_sumo.nets.sfem_gcn.SFEMGCN` works on padded scenes: every layer builds dense
``(B, T, N, N)`` adjacencies, so a tick with many small neighbourhoods pays for padding and for
several forward passes. This module computes *the same function* (same weights, eval mode) on
all A agents of a tick at once:

- the graph is an edge list ``(src, dst)`` of ordered pairs, self pairs included: all pairs of
  each scene (:func:`scene_edges`), or, for a model with an ``interaction_radius``, the pairs
  closer than the radius (:func:`radius_edges`), which is the same graph with far fewer edges;
- every graph kernel, the fusion layer and the normalisation are computed per edge ``(E, T)``;
  the graph convolution is a gather over ``src`` and a scatter-add over ``dst``;
- the temporal convolutions, batch norms (running statistics) and the TXP-CNN act per agent.

Its cost grows with A + E instead of B·N². It needs a TXP-CNN that does not mix agents
(``txp_agent_kernel = 1``); :func:`supports_flat` says whether a model qualifies.
``tests/test_flat.py`` checks it against the padded model.
"""

from __future__ import annotations

import copy
import warnings
from dataclasses import dataclass

import numpy as np
import torch
import torch.nn.functional as F

from sfem_sumo.nets.layers import MaskedBatchNorm2d, residual_base
from sfem_sumo.nets.sfem_gcn import SFEMGCN


def supports_flat(model: torch.nn.Module) -> bool:
    """Whether :func:`flat_forward` computes ``model``'s function (an SFEM-GCN with a 1-wide
    TXP-CNN agent kernel)."""
    return type(model) is SFEMGCN and int(model.cfg.txp_agent_kernel) == 1


def scene_edges(scene: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """All ordered pairs ``(i, j)`` of agents in the same scene, self pairs included.

    Args:
        scene: (A,) int scene label per agent.

    Returns:
        ``(src, dst)``: two (E,) int64 arrays, E = Σ_scenes n².
    """
    scene = np.asarray(scene, dtype=np.int64).reshape(-1)
    if len(scene) == 0:
        return np.empty(0, np.int64), np.empty(0, np.int64)
    order = np.argsort(scene, kind="stable")  # agents grouped by scene
    _, start, size = np.unique(scene[order], return_index=True, return_counts=True)
    n_of = np.repeat(size, size)  # (A,) scene size of each sorted agent
    first = np.repeat(start, size)  # (A,) position of its scene's first agent
    src_sorted = np.repeat(np.arange(len(scene)), n_of)  # (E,) each agent once per partner
    # partner index inside the scene: 0..n-1 for each source
    offset = np.arange(len(src_sorted)) - np.repeat(np.cumsum(n_of) - n_of, n_of)
    dst_sorted = np.repeat(first, n_of) + offset
    return order[src_sorted], order[dst_sorted]


def radius_edges(xy: np.ndarray, radius: float) -> tuple[np.ndarray, np.ndarray]:
    """Ordered pairs closer than ``radius`` (both directions) plus every self pair.

    Args:
        xy: (A, 2) positions (the last observed step), the model's data units.
        radius: the model's ``interaction_radius``, same units.
    """
    from sfem_sumo.partition import close_pairs

    return edges_from_pairs(*close_pairs(xy, radius), len(xy))


def edges_from_pairs(i: np.ndarray, j: np.ndarray, n_agents: int) -> tuple[np.ndarray, np.ndarray]:
    """Unordered pairs ``(i, j)`` -> ordered edges ``(src, dst)``: both directions plus every
    self pair of the ``n_agents`` agents."""
    own = np.arange(n_agents, dtype=np.int64)
    return np.concatenate([i, j, own]), np.concatenate([j, i, own])


@dataclass(frozen=True)
class FlatGraph:
    """An edge list prepared for the graph convolution.

    Edges are sorted by (dst, src). The aggregation of all steps is one sparse CSR matrix
    ``M[(t, w), (t, v)] = Â_t[v, w]`` over nodes ``t · A + agent`` (block diagonal in t), so
    that ``M @ h`` is the graph convolution of features ``h`` laid out as (T·A, C). With edge
    weights laid out (T, E), the CSR values are those weights in memory order.

    Attributes:
        n_agents, n_steps: A and T.
        src, dst: (E,) int64 tensors, sorted by (dst, src).
        crow, col: CSR row pointers (T·A + 1,) and column indices (T·E,) of ``M``.
    """

    n_agents: int
    n_steps: int
    src: torch.Tensor
    dst: torch.Tensor
    crow: torch.Tensor
    col: torch.Tensor

    @classmethod
    def build(cls, src: np.ndarray, dst: np.ndarray, n_agents: int, n_steps: int) -> FlatGraph:
        """From ordered edges (every self pair included) over ``n_agents`` agents."""
        src, dst = np.asarray(src, np.int64), np.asarray(dst, np.int64)
        A = int(n_agents)
        perm = np.argsort(dst * A + src)  # sorted by (dst, src): one int64 key (pairs are unique)
        src, dst = src[perm], dst[perm]
        E, T = len(src), int(n_steps)
        first = np.concatenate([[0], np.cumsum(np.bincount(dst, minlength=A))])  # (A + 1,) row starts at t = 0
        step = np.arange(T)[:, None]
        crow = np.concatenate([(step * E + first[None, :-1]).reshape(-1), [T * E]])  # (T·A + 1,)
        col = (step * A + src[None, :]).reshape(-1)  # (T·E,)
        as_t = torch.from_numpy
        return cls(A, T, as_t(src), as_t(dst), as_t(crow), as_t(col))

    def matrix(self, weight: torch.Tensor) -> torch.Tensor:
        """(T, E) edge weights -> the sparse CSR (T·A, T·A) aggregation matrix ``M``."""
        n = self.n_agents * self.n_steps
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")  # "sparse CSR support is in beta"
            return torch.sparse_csr_tensor(self.crow, self.col, weight.reshape(-1), (n, n))


def _bn_affine(bn: MaskedBatchNorm2d) -> tuple[torch.Tensor, torch.Tensor]:
    """Eval-mode batch norm as ``y = x·scale + shift`` per channel: two (C,) tensors."""
    scale = (bn.running_var + bn.eps).rsqrt() * bn.weight
    return scale, bn.bias - bn.running_mean * scale


def _banded(conv: torch.nn.Conv2d, length: int, bn: MaskedBatchNorm2d | None = None) -> tuple[torch.Tensor, torch.Tensor]:
    """A Conv2d whose kernel is (k, 1), along an axis of ``length`` (zero padding k // 2), then
    an optional eval batch norm, as one matrix on features laid out (C, length, ·) and flattened
    to (C·length, ·): weight (C_out·length, C_in·length), bias (C_out·length, 1).

    The matrix is banded (k nonzero taps per row block); at the sizes of this model one dense
    matrix product is faster than padding, shifting and a product per tap.
    """
    w = conv.weight[..., 0].detach()  # (C_out, C_in, k)
    c_out, c_in, k = w.shape
    half = conv.padding[0]
    big = torch.zeros(c_out, length, c_in, length)
    for tap in range(k):  # output position l reads input position l + tap - half
        for pos in range(length):
            src = pos + tap - half
            if 0 <= src < length:
                big[:, pos, :, src] = w[:, :, tap]
    bias = conv.bias.detach() if conv.bias is not None else torch.zeros(c_out)
    if bn is not None:
        scale, shift = _bn_affine(bn)
        big, bias = big * scale[:, None, None, None], bias * scale + shift
    return big.reshape(c_out * length, c_in * length).contiguous(), bias.repeat_interleave(length)[:, None].clone()


def _txp_banded(conv: torch.nn.Conv2d, channels: int) -> tuple[torch.Tensor, torch.Tensor]:
    """A TXP-CNN convolution (time as channels, a (3, 1) kernel along the ``channels`` = 5 axis)
    as one matrix from features (C, T_in, ·) to (C, T_out, ·), flattened: weight
    (C·T_out, C·T_in), bias (C·T_out, 1)."""
    w = conv.weight[..., 0].detach()  # (T_out, T_in, k) over the C axis
    t_out, t_in, k = w.shape
    half = conv.padding[0]
    big = torch.zeros(channels, t_out, channels, t_in)
    for tap in range(k):
        for c in range(channels):
            src = c + tap - half
            if 0 <= src < channels:
                big[c, :, src, :] = w[:, :, tap]
    bias = conv.bias.detach().repeat(channels)[:, None].clone()  # row c·T_out + p -> bias[p]
    return big.reshape(channels * t_out, channels * t_in).contiguous(), bias


def _linear(weight: torch.Tensor, bias: torch.Tensor, x: torch.Tensor) -> torch.Tensor:
    """``weight @ x + bias`` with features first: (F_out, F_in) @ (F_in, A) -> (F_out, A).

    Wide products are several times faster on CPU than ``F.linear`` on (A, F_in) for the few
    features of this model."""
    return torch.addmm(bias, weight, x)


class FlatSFEMGCN:
    """An SFEM-GCN prepared for edge-list inference.

    Node features are laid out (C, T, A), viewed as (C, T·A) for the 1×1 convolutions and as
    (C·T, A) for the temporal and TXP-CNN ones (banded matrices), so each convolution (batch
    norms folded in) is one dense matrix product; edge quantities are (T, E); the graph
    convolution is one sparse product (:class:`FlatGraph`).

    Computes ``model``'s eval-mode function (:func:`supports_flat` must hold); later changes to
    the model's weights are not seen (prepare again).
    """

    def __init__(self, model: SFEMGCN, compiled: bool = True) -> None:
        if not supports_flat(model):
            raise ValueError("flat inference needs an SFEM-GCN with txp_agent_kernel = 1")
        cfg, g = model.cfg, model.graph
        self.cfg = cfg
        #: whether the adjacency and the graph convolutions run as the compiled kernels of
        #: :mod:`sfem_sumo.nets.kernels` (else the torch reference, the same function)
        self.compiled = bool(compiled)
        T = cfg.obs_len
        with torch.no_grad():
            def norm(lin, act):
                return lin.weight.clone(), lin.bias.clone()[:, None], act.weight.clone()

            self.pos = norm(g.pos_norm, g.pos_act) if cfg.use_position_graph else None
            self.vel = norm(g.vel_norm, g.vel_act) if cfg.use_velocity_graph else None
            fw, self.fusion_bias = g.fusion.weight.clone(), g.fusion.bias.clone()[:, None]  # (T, n·T), (T, 1)
            used = [n for n, on in zip("pvs", (cfg.use_position_graph, cfg.use_velocity_graph, cfg.use_semantic_graph)) if on]
            self.fusion = {name: fw[:, i * T : (i + 1) * T].contiguous() for i, name in enumerate(used)}
            if cfg.use_semantic_graph:
                L = cfg.num_classes
                w = g.semantic.weight[0]
                self.sem_row, self.sem_col = w[:L].clone(), w[L:].clone()
                self.sem_bias, self.sem_act = g.semantic.bias.clone(), g.sem_act.weight.clone()
                self.fusion["s"] = self.fusion["s"].sum(1, keepdim=True)  # (T, 1): A^s is the same at every step

            def pointwise(conv, bn=None):  # 1×1 conv (+ bn) on (C, T·A)
                wt, bias = conv.weight[:, :, 0, 0], conv.bias
                if bn is not None:
                    scale, shift = _bn_affine(bn)
                    wt, bias = wt * scale[:, None], bias * scale + shift
                return wt.contiguous().clone(), bias[:, None].clone()

            self.blocks = []
            for b in model.stgcn:
                s1, t1 = _bn_affine(b.bn1)
                gw, gb = pointwise(b.gcn)
                self.blocks.append({
                    "res": None if b.res_conv is None else pointwise(b.res_conv, b.res_bn),
                    "gcn": (gw * s1[:, None], gb * s1[:, None]),  # bn1's scale commutes with the aggregation
                    "shift1": t1[:, None].clone(),
                    "prelu1": b.prelu1.weight.clone(),
                    "tconv": _banded(b.tconv, T, b.bn2),
                    "prelu_out": b.prelu_out.weight.clone(),
                })
            txp, C = model.txp, self.blocks[-1]["gcn"][0].shape[0]
            self.channels = C
            self.txp = [(_txp_banded(c, C), p.weight.clone()) for c, p in zip(txp.convs, txp.prelus)]
            self.txp_out = _txp_banded(txp.out, C)
            # the learned prior (a small per-agent MLP) runs as it is, a frozen copy
            self.prior_net = None if model.prior_net is None else copy.deepcopy(model.prior_net).eval()

    def _adjacency(self, pos: torch.Tensor, vel: torch.Tensor, class_id: torch.Tensor, graph: FlatGraph) -> torch.Tensor:
        """Normalised fused adjacency per edge, (T, E): ``Â_t[src, dst]`` of the padded model.

        pos, vel: (2, T, A) model units (x and y planes); class_id: (A,)."""
        if self.compiled:
            return self._adjacency_compiled(pos, vel, class_id, graph)
        return self._adjacency_reference(pos, vel, class_id, graph)

    def _adjacency_compiled(self, pos: torch.Tensor, vel: torch.Tensor, class_id: torch.Tensor, graph: FlatGraph) -> torch.Tensor:
        """:meth:`_adjacency` with the per-edge gathers, kernels and normalisation compiled
        (:mod:`sfem_sumo.nets.kernels`) and the fusion's small matrix products in torch."""
        from sfem_sumo.nets.kernels import edge_kernels, normalise_adjacency, semantic_edges

        src, dst = graph.src.numpy(), graph.dst.numpy()
        per_agent = [np.ascontiguousarray(x.numpy().transpose(2, 0, 1)) for x in (pos, vel)]  # (A, 2, T) each
        kern = torch.from_numpy(edge_kernels(*per_agent, src, dst, np.float32(self.cfg.kernel_eps)))  # (2, T, E)
        fused = self._fused_kernels(kern)  # (T, E)
        if self.cfg.use_semantic_graph:
            a_s = semantic_edges(class_id.numpy(), src, dst, self.sem_row.numpy(), self.sem_col.numpy(),
                                 np.float32(self.sem_bias.item()), np.float32(self.sem_act.item()))  # (E,)
            fused = fused + self.fusion["s"] * torch.from_numpy(a_s)[None, :]  # (T, E)
        adj = F.softplus(fused).add_(graph.src == graph.dst)  # (T, E): A^f + I
        return torch.from_numpy(normalise_adjacency(adj.numpy(), src, dst, pos.shape[2]))  # (T, E)

    def _fused_kernels(self, kern: torch.Tensor) -> torch.Tensor:
        """The fusion layer's bias plus its terms of the position and velocity graphs:
        (2, T, E) inverse-distance kernels -> (T, E) (or (T, 1) with neither graph)."""
        fused = self.fusion_bias  # (T, 1), broadcast over edges
        if self.pos is not None:
            w, b, a = self.pos
            fused = fused + self.fusion["p"] @ F.prelu(_linear(w, b, kern[0]), a)  # (T, E)
        if self.vel is not None:
            w, b, a = self.vel
            fused = fused + self.fusion["v"] @ F.prelu(_linear(w, b, kern[1]), a)
        return fused

    def _adjacency_reference(self, pos: torch.Tensor, vel: torch.Tensor, class_id: torch.Tensor, graph: FlatGraph) -> torch.Tensor:
        """:meth:`_adjacency` in torch operations (the reference of the compiled kernel)."""
        src, dst = graph.src, graph.dst
        T, A = pos.shape[1], pos.shape[2]
        # rows of one (A, 4·T) table are gathered per edge (row gathers are fast; column gathers are not)
        table = torch.cat([pos, vel], dim=0).reshape(4 * T, A).t().contiguous()  # (A, 4·T): px, py, vx, vy
        diff = (table.index_select(0, src) - table.index_select(0, dst)).reshape(-1, 4, T)  # (E, 4, T)
        sq = diff * diff
        dist = torch.sqrt(sq[:, 0::2] + sq[:, 1::2]).permute(1, 2, 0).contiguous()  # (2, T, E): position, velocity
        positive = dist > 0
        kern = dist.clamp_(min=self.cfg.kernel_eps).reciprocal_().mul_(positive)  # 1/d, 0 where d = 0
        fused = self._fused_kernels(kern)  # (T, E)
        if self.cfg.use_semantic_graph:
            row, col = self.sem_row[class_id], self.sem_col[class_id]  # (A,) each: the one-hot products
            a_s = F.prelu(row[src] + col[dst] + self.sem_bias, self.sem_act)  # (E,)
            fused = fused + self.fusion["s"] * a_s[None, :]  # (T, E)
        adj = F.softplus(fused) + (src == dst).to(fused.dtype)[None, :]  # (T, E): A^f + I
        deg = torch.zeros((A, T), dtype=adj.dtype).index_add_(0, src, adj.t())  # (A, T) row sums
        d = deg.rsqrt()
        return adj * (d.index_select(0, src) * d.index_select(0, dst)).t()  # (T, E)

    def _learned_prior_compiled(self, steps: torch.Tensor, class_id: torch.Tensor) -> torch.Tensor:
        """:func:`~sfem_sumo.nets.layers.residual_base` with a learned prior: its base path,
        features and frames from :func:`~sfem_sumo.nets.kernels.prior_inputs`, its MLP in torch.

        steps: (A, T_obs, 2) observed displacements; class_id: (A,). Returns (A, T_pred, 2)."""
        from sfem_sumo.nets.kernels import add_rotated_back, prior_inputs

        cfg, net = self.cfg, self.prior_net
        n = cfg.num_classes
        mean_steps = cfg.prior_mean_steps if cfg.prior_mean_steps is not None else (cfg.residual_steps,) * n
        damping = cfg.prior_accel_damping if cfg.prior_accel_damping is not None else (0.0,) * n
        base, feats, frames = prior_inputs(
            steps.numpy(), class_id.numpy(), np.asarray(mean_steps, np.int64), np.asarray(damping, np.float32),
            int(cfg.prior_accel_lag), int(cfg.pred_len), np.asarray(net.base_steps, np.int64), int(net.num_classes))
        corr = net.out(net.hidden(torch.from_numpy(feats))).view(-1, net.pred_len, 2)  # (A, T_pred, 2) in the frames
        return torch.from_numpy(add_rotated_back(base, frames, corr.numpy()))

    def __call__(self, obs: torch.Tensor, class_id: torch.Tensor, graph: FlatGraph) -> torch.Tensor:
        """Gaussian parameters for A agents connected by the edges of ``graph``.

        Args:
            obs: (A, T_obs, 2) observed positions, data units.
            class_id: (A,) int64.
            graph: the edges (:meth:`FlatGraph.build`, every self pair included, T = T_obs).

        Returns:
            (A, T_pred, 5) (a view), equal to the padded model's output at the real agents of the
            same scenes.
        """
        with torch.no_grad():
            A, T = obs.shape[:2]
            pos = (obs.permute(2, 1, 0) / self.cfg.coord_scale).contiguous()  # (2, T, A)
            vel = torch.zeros_like(pos)  # (2, T, A), the first step's displacement is 0
            torch.sub(pos[:, 1:], pos[:, :-1], out=vel[:, 1:])
            adj = self._adjacency(pos, vel, class_id, graph)  # (T, E)
            M = None if self.compiled else graph.matrix(adj)  # (T·A, T·A) sparse, for the reference
            x = vel.reshape(2, T * A)  # (C, T·A): the (C, T, A) layout, flattened two ways below
            for b in self.blocks:
                res = x if b["res"] is None else _linear(*b["res"], x)
                h = _linear(*b["gcn"], x)  # (C_out, T·A)
                c_out = h.shape[0]
                if self.compiled:  # Σ_v Â_t[v,w] h_(t,v), + shift, PReLU in one pass
                    from sfem_sumo.nets.kernels import graph_conv

                    h = torch.from_numpy(graph_conv(
                        h.numpy(), adj.numpy(), graph.src.numpy(), graph.dst.numpy(), A,
                        b["shift1"].numpy()[:, 0], np.float32(b["prelu1"].item()))).reshape(c_out * T, A)
                else:
                    agg = (M @ h.t()).t()  # (C_out, T·A) Σ_v Â_t[v,w] h_(t,v)
                    h = F.prelu(agg + b["shift1"], b["prelu1"]).reshape(c_out * T, A)
                h = _linear(*b["tconv"], h)  # (C_out·T, A) temporal conv + bn2
                x = F.prelu(h.reshape(c_out, T * A) + res, b["prelu_out"])
            x = x.reshape(-1, A)  # (C·T_obs, A)
            (w, bias), a = self.txp[0]
            v = F.prelu(_linear(w, bias, x), a)  # (C·T_pred, A)
            for (w, bias), a in self.txp[1:]:
                v = F.prelu(_linear(w, bias, v), a) + v
            out = _linear(*self.txp_out, v).reshape(self.channels, -1, A)  # (C, T_pred, A), C = the 5 outputs
            if self.cfg.velocity_residual:  # + constant velocity (or the kinematic prior), every future step
                # (A, T_obs, 2) made contiguous first: reductions over the last axis of the strided view are
                # ten times slower (a 5,000-agent tick spent ~20 ms in two norms)
                steps = vel.permute(2, 1, 0).contiguous()  # (A, T_obs, 2)
                if self.compiled and self.prior_net is not None:
                    base = self._learned_prior_compiled(steps, class_id)  # (A, T_pred, 2)
                else:
                    base = residual_base(steps, class_id, self.cfg, self.prior_net)  # (A, T_pred or 1, 2)
                base = base.permute(2, 1, 0)  # (2, T_pred or 1, A)
                mean = out[:2] + base if self.cfg.graph_mean else base.expand(2, out.shape[1], A)
                out = torch.cat([mean, out[2:]], dim=0)
            return out.permute(2, 1, 0)  # (A, T_pred, 5)


def flat_forward(
    model: SFEMGCN, obs: torch.Tensor, class_id: torch.Tensor, src: np.ndarray, dst: np.ndarray, compiled: bool = True
) -> torch.Tensor:
    """One-off :class:`FlatSFEMGCN` call on the edges ``(src, dst)`` (every self pair included);
    prepare a :class:`FlatSFEMGCN` once for repeated use. Returns (A, T_pred, 5)."""
    graph = FlatGraph.build(src, dst, obs.shape[0], model.cfg.obs_len)
    return FlatSFEMGCN(model, compiled=compiled)(obs, class_id, graph)
