"""SFEM-GCN's forward pass on packed agents: the padded model's function, with fewer, larger ops.

:class:`~sfem_sumo.nets.sfem_gcn.SFEMGCN` keeps its tensors padded as ``(B, C, T, N)``: every
per-agent layer (1×1 and temporal convolutions, masked batch norms, PReLUs, the TXP-CNN) then
runs as many small convolutions and mask multiplications. This module computes *the same
function with the same parameters*, in training (batch statistics, running-stat updates) and in
eval mode, with autograd, on the real agents only:

- per-agent tensors are packed ``(A, T, C)`` (A = real agents of the batch, time-major);
- the 1×1 convolutions are one matrix product over ``(A·T, C)``; the temporal convolution
  (kernel ``k_t`` along time) is one product with a banded ``(T·C_out, T·C_in)`` matrix built
  from the conv weight (``Σ_k shift_k ⊗ W_k``), so gradients reach the same weight;
- masked batch norm over real agents is plain ``F.batch_norm`` on ``(A·T, C)`` (same batch
  statistics, same unbiased running-variance update, ``num_batches_tracked`` incremented);
- the fused adjacency ``Â`` is built with the parameters of the model's
  :class:`~sfem_sumo.nets.sfem_gcn.FusedGraph` in one pair layout ``(B, N, N, T)`` throughout
  (no ``(B, T, N, N, 2)`` difference tensor, no permuted copies before the linear layers, the
  fusion as one product per graph instead of a concatenation, and the semantic graph, constant
  over time, as one outer product), then transposed once for the aggregation;
- the graph aggregation scatters the packed features into ``(B·T, N, C)`` and uses one batched
  product with ``Â``;
- the TXP-CNN's ``(3, k_a)`` kernels over (channels, agents) become one product with
  ``[x_{a-k}, ..., x_{a+k}]`` (the agents beside ``a`` in its scene's slot order, zero beyond
  the scene, as the padded model's zero padding), each against a banded ``(T_out·C, T_in·C)``
  matrix.

The padded pass (:meth:`SFEMGCN.forward_padded`) stays the reference: ``tests/test_packed.py``
checks outputs, loss and gradients of both to float tolerance for every ablation switch and
agent kernel, and the running statistics after a training step.
"""

from __future__ import annotations

import torch
import torch.nn.functional as F

from sfem_sumo.nets.graphs import within_radius
from sfem_sumo.nets.layers import TXPCNN, MaskedBatchNorm2d, STGCNBlock


def _shift_matrices(n: int, width: int, dtype: torch.dtype, device: torch.device) -> torch.Tensor:
    """(width, n, n) with ``S[k, i, i + k - width//2] = 1``: output ``i`` reads input
    ``i + k - width//2`` (zero beyond the ends, i.e. zero padding)."""
    half = width // 2
    eye = torch.eye(n + 2 * half, dtype=dtype, device=device)
    return torch.stack([eye[k : k + n, half : half + n] for k in range(width)])


def _temporal_apply(x: torch.Tensor, conv: torch.nn.Conv2d) -> torch.Tensor:
    """``conv`` (kernel ``(k_t, 1)``, padding ``k_t // 2``) along time on packed features.

    x: (A, T, C_in) -> (A, T, C_out).
    """
    A, T, C_in = x.shape
    W = conv.weight[..., 0]  # (C_out, C_in, k_t)
    k_t = W.shape[-1]
    S = _shift_matrices(T, k_t, W.dtype, W.device)  # (k_t, T, T)
    # M[(t, o), (s, c)] = Σ_k S[k, t, s] W[o, c, k]
    M = torch.einsum("kts,ock->tosc", S, W).reshape(T * W.shape[0], T * C_in)
    out = x.reshape(A, T * C_in) @ M.t()  # (A, T·C_out)
    return out.view(A, T, -1) + conv.bias


def _pointwise(x: torch.Tensor, conv: torch.nn.Conv2d) -> torch.Tensor:
    """1×1 ``conv`` on packed features. x: (A, T, C_in) -> (A, T, C_out)."""
    return F.linear(x, conv.weight[:, :, 0, 0], conv.bias)


def _batch_norm(x: torch.Tensor, bn: MaskedBatchNorm2d) -> torch.Tensor:
    """:class:`MaskedBatchNorm2d` on packed real agents. x: (A, T, C) -> (A, T, C)."""
    A, T, C = x.shape
    if bn.training:
        with torch.no_grad():
            bn.num_batches_tracked += 1
    y = F.batch_norm(
        x.reshape(A * T, C), bn.running_mean, bn.running_var, bn.weight, bn.bias,
        training=bn.training, momentum=bn.momentum, eps=bn.eps,
    )
    return y.view(A, T, C)


class PackedScenes:
    """Where the real agents of a padded batch sit.

    Attributes:
        flat: (A,) int64 index of each real agent in the flattened ``(B·N)`` agent axis.
        B, N: batch size and padded scene size.
        neighbour: (2h+1, A) int64 packed index of the agent ``d - h`` slots away in the same
            scene (``d = 0..2h``), or A (a zero row) where that slot is padding or outside.
    """

    def __init__(self, mask: torch.Tensor, half_width: int) -> None:
        B, N = mask.shape
        self.B, self.N = B, N
        self.flat = mask.reshape(-1).nonzero().squeeze(1)  # (A,)
        A = self.flat.numel()
        self.A = A
        where = torch.full((B * N,), A, dtype=torch.long, device=mask.device)  # packed index or A
        where[self.flat] = torch.arange(A, device=mask.device)
        slot = self.flat % N
        rows = []
        for d in range(-half_width, half_width + 1):
            other = slot + d
            ok = (other >= 0) & (other < N)
            idx = torch.where(ok, self.flat + d, torch.zeros_like(self.flat))
            rows.append(torch.where(ok, where[idx], torch.full_like(idx, A)))
        self.neighbour = torch.stack(rows)  # (2h+1, A)

    def pack(self, padded: torch.Tensor) -> torch.Tensor:
        """(B, N, ...) -> (A, ...)."""
        return padded.reshape(self.B * self.N, *padded.shape[2:])[self.flat]

    def unpack(self, packed: torch.Tensor) -> torch.Tensor:
        """(A, ...) -> (B, N, ...), zeros at padding."""
        out = packed.new_zeros((self.B * self.N, *packed.shape[1:]))
        out = out.index_copy(0, self.flat, packed)
        return out.view(self.B, self.N, *packed.shape[1:])


def _pair_kernel(x: torch.Tensor, pair: torch.Tensor, eps: float) -> torch.Tensor:
    """:func:`~sfem_sumo.nets.graphs.inverse_distance_kernel` in pair layout.

    x: (B, T, N, 2) coordinates; pair: (B, N, N) bool. Returns (B, N, N, T) with
    ``1/max(||x_i - x_j||, eps)``, 0 where the points are equal or the pair is masked.
    """
    xs = x.permute(0, 2, 3, 1)  # (B, N, 2, T)
    dx = xs[:, :, None, 0] - xs[:, None, :, 0]  # (B, N, N, T)
    dy = xs[:, :, None, 1] - xs[:, None, :, 1]
    dist = dx.mul_(dx).addcmul_(dy, dy).sqrt_()  # (B, N, N, T)
    kernel = dist.clamp(min=eps).reciprocal_()
    return kernel.masked_fill_((dist == 0) | ~pair[..., None], 0.0)


def fused_adjacency_t(graph, pos: torch.Tensor, vel: torch.Tensor, class_id: torch.Tensor, mask: torch.Tensor) -> torch.Tensor:
    """``graph(pos, vel, class_id, mask)`` (a :class:`FusedGraph`), transposed for aggregation.

    pos, vel: (B, T, N, 2) model units; class_id, mask: (B, N).
    Returns (B·T, N, N) with ``[b·T + t, w, v] = Â[b, t, v, w]``.
    """
    cfg = graph.cfg
    B, T, N, _ = pos.shape
    pair = mask[:, :, None] & mask[:, None, :]  # (B, N, N)
    if cfg.interaction_radius is not None:
        pair = pair & within_radius(pos[:, -1], cfg.interaction_radius / cfg.coord_scale)
    W = graph.fusion.weight  # (T, n_graphs·T), column blocks in the order position, velocity, semantic
    fused = graph.fusion.bias  # broadcasts to (B, N, N, T)
    block = 0
    with torch.no_grad():  # the kernels have no parameters (and their inputs need no gradient)
        kernels = []
        if cfg.use_position_graph:
            kernels.append(_pair_kernel(pos, pair, cfg.kernel_eps))
        if cfg.use_velocity_graph:
            kernels.append(_pair_kernel(vel, pair, cfg.kernel_eps))
    norms = []
    if cfg.use_position_graph:
        norms.append((graph.pos_norm, graph.pos_act))
    if cfg.use_velocity_graph:
        norms.append((graph.vel_norm, graph.vel_act))
    for kernel, (norm, act) in zip(kernels, norms):
        feat = act(F.linear(kernel, norm.weight, norm.bias))  # (B, N, N, T)
        fused = F.linear(feat, W[:, block * T : (block + 1) * T]) + fused
        block += 1
    if cfg.use_semantic_graph:
        a_s = graph.semantic_graph(class_id)  # (B, N, N), the same at every step
        fused = fused + a_s[..., None] * W[:, block * T : (block + 1) * T].sum(1)
    a = F.softplus(fused) * pair[..., None]  # (B, N, N, T), >= 0
    a = a + torch.eye(N, dtype=a.dtype, device=a.device)[None, :, :, None]
    deg_inv_sqrt = a.sum(2).rsqrt()  # (B, N, T): row sums
    adj = deg_inv_sqrt[:, :, None, :] * a * deg_inv_sqrt[:, None, :, :]  # (B, v, w, T)
    return adj.permute(0, 3, 2, 1).reshape(B * T, N, N)


def _graph_conv(h: torch.Tensor, adj_t: torch.Tensor, scenes: PackedScenes) -> torch.Tensor:
    """``out[w] = Σ_v Â[v, w] h[v]`` per scene and step.

    h: (A, T, C) packed; adj_t: (B·T, N, N) with ``adj_t[bt, w, v] = Â[b, t, v, w]``.
    Returns (A, T, C).
    """
    A, T, C = h.shape
    H = scenes.unpack(h)  # (B, N, T, C)
    H = H.permute(0, 2, 1, 3).reshape(scenes.B * T, scenes.N, C)  # (B·T, N, C)
    out = torch.bmm(adj_t, H).view(scenes.B, T, scenes.N, C).permute(0, 2, 1, 3)  # (B, N, T, C)
    return scenes.pack(out)


def _stgcn_block(block: STGCNBlock, x: torch.Tensor, adj_t: torch.Tensor, scenes: PackedScenes) -> torch.Tensor:
    """:class:`STGCNBlock` on packed features. x: (A, T, C_in) -> (A, T, C_out)."""
    res = x if block.res_conv is None else _batch_norm(_pointwise(x, block.res_conv), block.res_bn)
    h = _graph_conv(_pointwise(x, block.gcn), adj_t, scenes)  # (A, T, C_out)
    h = block.prelu1(_batch_norm(h, block.bn1))
    h = _batch_norm(_temporal_apply(h, block.tconv), block.bn2)
    return block.prelu_out(h + res)


def _txp_matrix(conv: torch.nn.Conv2d, C: int) -> torch.Tensor:
    """TXP conv weight ``(T_out, T_in, 3, k_a)`` -> ``(k_a, T_out·C, T_in·C)``: for each agent
    offset, the banded map over (time channel, feature) of time-major packed features."""
    W = conv.weight  # (T_out, T_in, k_c, k_a)
    T_out, T_in, k_c, _ = W.shape
    S = _shift_matrices(C, k_c, W.dtype, W.device)  # (k_c, C, C)
    # M[d, (o, c), (i, c')] = Σ_k W[o, i, k, d] S[k, c, c']
    M = torch.einsum("oikd,kcs->docis", W, S)
    return M.reshape(W.shape[-1], T_out * C, T_in * C)


def _txp_conv(conv: torch.nn.Conv2d, x: torch.Tensor, scenes: PackedScenes) -> torch.Tensor:
    """One TXP-CNN convolution on packed features. x: (A, T_in, C) -> (A, T_out, C)."""
    A, T_in, C = x.shape
    M = _txp_matrix(conv, C)  # (k_a, T_out·C, T_in·C)
    k_a = M.shape[0]
    flat = x.reshape(A, T_in * C)
    if k_a == 1:
        out = flat @ M[0].t()
    else:
        ext = torch.cat([flat, flat.new_zeros((1, T_in * C))])  # (A + 1, T_in·C): row A is zero
        stacked = torch.cat([ext[scenes.neighbour[d]] for d in range(k_a)], dim=1)  # (A, k_a·T_in·C)
        out = stacked @ M.permute(1, 0, 2).reshape(M.shape[1], -1).t()
    T_out = conv.weight.shape[0]
    return out.view(A, T_out, C) + conv.bias[:, None]


def _txpcnn(txp: TXPCNN, x: torch.Tensor, scenes: PackedScenes) -> torch.Tensor:
    """:class:`TXPCNN` on packed features. x: (A, T_obs, C) -> (A, T_pred, C)."""
    v = txp.prelus[0](_txp_conv(txp.convs[0], x, scenes))
    for conv, prelu in zip(txp.convs[1:], txp.prelus[1:]):
        v = prelu(_txp_conv(conv, v, scenes)) + v
    return _txp_conv(txp.out, v, scenes)


def packed_forward(model, obs: torch.Tensor, class_id: torch.Tensor, mask: torch.Tensor) -> torch.Tensor:
    """:meth:`SFEMGCN.forward_padded`'s result, computed on packed agents.

    Args:
        model: an :class:`~sfem_sumo.nets.sfem_gcn.SFEMGCN` (its modules and parameters are used).
        obs: (B, T_obs, N, 2) observed positions, data units; class_id, mask: (B, N).

    Returns:
        (B, T_pred, N, 5) raw Gaussian parameters, zero at padded agents.
    """
    cfg = model.cfg
    B, T, N, _ = obs.shape
    pos = obs / cfg.coord_scale  # (B, T, N, 2)
    vel = torch.cat([torch.zeros_like(pos[:, :1]), pos[:, 1:] - pos[:, :-1]], dim=1)  # (B, T, N, 2)
    vel = vel * mask[:, None, :, None].to(pos.dtype)
    adj_t = fused_adjacency_t(model.graph, pos, vel, class_id, mask)  # (B·T, N, N): [bt, w, v] = Â[b, t, v, w]
    scenes = PackedScenes(mask, int(cfg.txp_agent_kernel) // 2)
    x = scenes.pack(vel.permute(0, 2, 1, 3))  # (A, T, 2)
    for block in model.stgcn:
        x = _stgcn_block(block, x, adj_t, scenes)  # (A, T, 5)
    v = _txpcnn(model.txp, x, scenes)  # (A, T_pred, 5)
    if cfg.velocity_residual:  # + the last observed displacement, every future step
        v = v + F.pad(scenes.pack(vel[:, -1]), (0, 3))[:, None]  # (A, 1, 5): (vx, vy, 0, 0, 0)
    return scenes.unpack(v).permute(0, 2, 1, 3)  # (B, T_pred, N, 5)
