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

import warnings
from dataclasses import dataclass

import numpy as np
import torch
import torch.nn.functional as F

from sfem_sumo.nets.layers import MaskedBatchNorm2d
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

    i, j = close_pairs(xy, radius)
    self_pairs = np.arange(len(xy), dtype=np.int64)
    return np.concatenate([i, j, self_pairs]), np.concatenate([j, i, self_pairs])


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
        perm = np.lexsort((src, dst))
        src, dst = src[perm], dst[perm]
        A, E, T = int(n_agents), len(src), int(n_steps)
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


def _fold_conv(conv: torch.nn.Conv2d, bn: MaskedBatchNorm2d | None = None) -> tuple[torch.Tensor, torch.Tensor]:
    """A Conv2d with a (k, 1) kernel (then an optional eval batch norm) as one matrix over ``k``
    shifted copies of the input (:func:`_taps`): weight (C_out, k·C_in), tap-major, and bias
    (C_out, 1)."""
    w = conv.weight[..., 0]  # (C_out, C_in, k)
    weight = w.permute(0, 2, 1).reshape(w.shape[0], -1)  # (C_out, k·C_in)
    bias = conv.bias if conv.bias is not None else torch.zeros(w.shape[0])
    if bn is not None:
        scale, shift = _bn_affine(bn)
        weight, bias = weight * scale[:, None], bias * scale + shift
    return weight.detach().clone(), bias.detach().clone()[:, None]


def _taps(x: torch.Tensor, k: int) -> torch.Tensor:
    """(C, L, B) -> (k·C, L·B): the ``k`` shifts of ``x`` along L (zero padded, tap-major),
    the input of a (k, 1) convolution along L as one matrix product."""
    C, L, B = x.shape
    if k == 1:
        return x.reshape(C, L * B)
    half = k // 2
    padded = F.pad(x, (0, 0, half, half))  # (C, L + 2·half, B)
    return torch.cat([padded[:, i : i + L] for i in range(k)], dim=0).reshape(k * C, L * B)


def _linear(weight: torch.Tensor, bias: torch.Tensor, x: torch.Tensor) -> torch.Tensor:
    """``weight @ x + bias`` with features first: (C_out, C_in) @ (C_in, M) -> (C_out, M).

    Wide products are several times faster on CPU than ``F.linear`` on (M, C_in) for the few
    channels of this model."""
    return torch.addmm(bias, weight, x)


class FlatSFEMGCN:
    """An SFEM-GCN prepared for edge-list inference: batch norms folded into the convolutions,
    every convolution one matrix product with features first, (C, T, A) node and (T, E) edge
    layouts.

    Computes ``model``'s eval-mode function (:func:`supports_flat` must hold); later changes to
    the model's weights are not seen (prepare again).
    """

    def __init__(self, model: SFEMGCN) -> None:
        if not supports_flat(model):
            raise ValueError("flat inference needs an SFEM-GCN with txp_agent_kernel = 1")
        cfg, g = model.cfg, model.graph
        self.cfg = cfg
        self.k_t = int(cfg.temporal_kernel)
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
            self.blocks = []
            for b in model.stgcn:
                s1, t1 = _bn_affine(b.bn1)
                gw, gb = _fold_conv(b.gcn)
                self.blocks.append({
                    "res": None if b.res_conv is None else _fold_conv(b.res_conv, b.res_bn),
                    "gcn": (gw * s1[:, None], gb * s1[:, None]),  # bn1's scale commutes with the aggregation
                    "shift1": t1.detach().clone()[:, None],
                    "prelu1": b.prelu1.weight.clone(),
                    "tconv": _fold_conv(b.tconv, b.bn2),
                    "prelu_out": b.prelu_out.weight.clone(),
                })
            txp = model.txp
            self.txp = [(_fold_conv(c), p.weight.clone()) for c, p in zip(txp.convs, txp.prelus)]
            self.txp_out = _fold_conv(txp.out)

    def _adjacency(self, pos: torch.Tensor, vel: torch.Tensor, class_id: torch.Tensor, graph: FlatGraph) -> torch.Tensor:
        """Normalised fused adjacency per edge, (T, E): ``Â_t[src, dst]`` of the padded model.

        pos, vel: (T, A, 2) model units; class_id: (A,)."""
        src, dst = graph.src, graph.dst
        eps = self.cfg.kernel_eps
        both = torch.cat([pos, vel], dim=-1)  # (T, A, 4)
        diff = both.index_select(1, src) - both.index_select(1, dst)  # (T, E, 4)
        sq = diff * diff
        dist = torch.sqrt(sq[..., 0::2] + sq[..., 1::2])  # (T, E, 2): position, velocity
        kern = torch.where(dist > 0, 1.0 / dist.clamp(min=eps), torch.zeros_like(dist))  # (T, E, 2)
        fused = self.fusion_bias  # (T, 1), broadcast over edges
        if self.pos is not None:
            w, b, a = self.pos
            fused = fused + self.fusion["p"] @ F.prelu(_linear(w, b, kern[..., 0]), a)  # (T, E)
        if self.vel is not None:
            w, b, a = self.vel
            fused = fused + self.fusion["v"] @ F.prelu(_linear(w, b, kern[..., 1]), a)
        if self.cfg.use_semantic_graph:
            onehot = F.one_hot(class_id, self.cfg.num_classes).to(pos.dtype)  # (A, L)
            a_s = F.prelu((onehot @ self.sem_row)[src] + (onehot @ self.sem_col)[dst] + self.sem_bias, self.sem_act)
            fused = fused + self.fusion["s"] * a_s[None, :]  # (T, E)
        adj = F.softplus(fused) + (src == dst).to(fused.dtype)[None, :]  # (T, E): A^f + I
        deg = torch.zeros((adj.shape[0], pos.shape[1]), dtype=adj.dtype).index_add_(1, src, adj)  # (T, A) row sums
        d = deg.rsqrt()
        return d.index_select(1, src) * adj * d.index_select(1, dst)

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
            pos = obs.transpose(0, 1) / self.cfg.coord_scale  # (T, A, 2)
            vel = torch.cat([torch.zeros_like(pos[:1]), pos[1:] - pos[:-1]], dim=0)  # (T, A, 2)
            M = graph.matrix(self._adjacency(pos, vel, class_id, graph))  # (T·A, T·A)
            x = vel.permute(2, 0, 1).reshape(2, T * A)  # (C, T·A) features first
            for b in self.blocks:
                res = x if b["res"] is None else _linear(*b["res"], x)
                h = _linear(*b["gcn"], x)  # (C_out, T·A)
                agg = (M @ h.t()).t()  # Σ_v Â_t[v,w] h_(t,v)
                h = F.prelu(agg + b["shift1"], b["prelu1"])
                h = _linear(*b["tconv"], _taps(h.reshape(-1, T, A), self.k_t))  # temporal conv + bn2
                x = F.prelu(h + res, b["prelu_out"])
            C = x.shape[0]
            v = x.reshape(C, T, A).transpose(0, 1)  # (T_obs, C, A): time as channels, C as length
            (w, bias), a = self.txp[0]
            v = F.prelu(_linear(w, bias, _taps(v, 3)), a).reshape(-1, C, A)  # (T_pred, C, A)
            for (w, bias), a in self.txp[1:]:
                v = (F.prelu(_linear(w, bias, _taps(v, 3)), a)).reshape(-1, C, A) + v
            out = _linear(*self.txp_out, _taps(v, 3)).reshape(-1, C, A)  # (T_pred, 5, A)
            return out.permute(2, 0, 1)  # (A, T_pred, 5)


def flat_forward(
    model: SFEMGCN, obs: torch.Tensor, class_id: torch.Tensor, src: np.ndarray, dst: np.ndarray
) -> torch.Tensor:
    """One-off :class:`FlatSFEMGCN` call on the edges ``(src, dst)`` (every self pair included);
    prepare a :class:`FlatSFEMGCN` once for repeated use. Returns (A, T_pred, 5)."""
    graph = FlatGraph.build(src, dst, obs.shape[0], model.cfg.obs_len)
    return FlatSFEMGCN(model)(obs, class_id, graph)
