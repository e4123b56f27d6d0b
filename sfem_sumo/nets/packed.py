"""SFEM-GCN's forward pass on packed agents: the padded model's function, with fewer, larger ops.

:class:`~sfem_sumo.nets.sfem_gcn.SFEMGCN` keeps its tensors padded as ``(B, C, T, N)``: every
per-agent layer (1×1 and temporal convolutions, masked batch norms, PReLUs, the TXP-CNN) then
runs as many small convolutions and mask multiplications. This module computes *the same
function with the same parameters*, in training (batch statistics, running-stat updates) and in
eval mode, with autograd, on the real agents only. It has two halves:

- :func:`prepare_batch` computes everything that depends only on the data and the model's
  configuration (a :class:`PreparedBatch`): the packed displacements, the position and velocity
  ``1/d`` kernels, the pair mask, the index maps between packed agents and padded scenes.
  Training builds these once per dataset and reuses them every epoch (``sfem_sumo.train``);
- :func:`prepared_forward` runs the network on a :class:`PreparedBatch`:

  - per-agent tensors are packed ``(A, T, C)`` (A = real agents of the batch, time-major);
  - the 1×1 convolutions are one matrix product over ``(A·T, C)``; the temporal convolution
    (kernel ``k_t`` along time) is one product with a banded ``(T·C_out, T·C_in)`` matrix
    gathered from the conv weight (:func:`_banded`: ``Σ_k shift_k ⊗ W_k``), so gradients reach
    the same weight;
  - masked batch norm over real agents is batch norm on ``(A·T, C)`` (same batch statistics,
    same unbiased running-variance update, ``num_batches_tracked`` incremented): ``F.batch_norm``,
    or in training a compiled kernel fused with the PReLU and residual after it;
  - the fused adjacency ``Â`` is one autograd function (:class:`_FusedAdjacency`) with its
    backward written out (the chain of the linear layers over time, PReLU, fusion, softplus and
    the symmetric normalisation): its pair tensors are time-major over all pairs, so its linear
    maps are single matrix products, and its output is laid out ``(B, T, N, N)`` for the
    aggregation;
  - the graph aggregation scatters the packed features straight into ``(B·T, C, N)`` and uses
    one batched product ``H^T Â`` per step and scene; in training (``compiled``, each scene's
    agents in its first slots) the 1×1 convolution before it and the aggregation are one
    autograd function whose forward and backward run scene by scene on the packed rows in
    compiled kernels (:class:`_CompiledGraphConv`: no scatter, no product of tiny matrices);
  - in training (``compiled``, the same conditions) each ST-GCNN block after its residual
    branch is a single autograd node (:class:`_CompiledSTGCNBlock`) that chains those kernels,
    the batch norms' and the temporal product, with the backward pass written out;
  - the TXP-CNN's ``(3, k_a)`` kernels over (channels, agents) become one product with
    ``[x_{a-k}, ..., x_{a+k}]`` (the agents beside ``a`` in its scene's slot order, zero beyond
    the scene, as the padded model's zero padding), each against a banded ``(T_out·C, T_in·C)``
    matrix; in training (``compiled``, neighbours adjacent in packed order) the whole TXP-CNN is
    one autograd node (:class:`_CompiledTXPCNN`) with its backward pass written out.

``compiled=True`` (the default; CPU tensors) runs the parts named above in the numba kernels
of :mod:`~sfem_sumo.nets.packed_kernels`; ``compiled=False`` runs them in torch (the reference;
``tests/test_packed_kernels.py`` compares the two).

The padded pass (:meth:`SFEMGCN.forward_padded`) stays the reference: ``tests/test_packed.py``
checks outputs, loss and gradients of both to float tolerance for every ablation switch and
agent kernel, and the running statistics after a training step.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass

import numba
import numpy as np
import torch
import torch.nn.functional as F

from sfem_sumo.nets import packed_kernels
from sfem_sumo.nets.graphs import within_radius
from sfem_sumo.nets.layers import TXPCNN, MaskedBatchNorm2d, STGCNBlock, residual_base


def _kernel_for_threads(serial, parallel):
    """``parallel`` (the scenes on numba's threads, as many as torch may use) where torch runs
    more than one thread, else ``serial``: the same numbers, and one thread means one thread
    (numba's OpenMP threads would spin on the other core)."""
    threads = min(torch.get_num_threads(), numba.config.NUMBA_NUM_THREADS)
    if threads <= 1:
        return serial
    numba.set_num_threads(threads)
    return parallel


def _numpy(t: torch.Tensor) -> np.ndarray:
    """A contiguous CPU tensor's memory as a numpy array (no copy)."""
    return t.detach().numpy()


@functools.lru_cache(maxsize=64)
def _band_index(c_out: int, c_in: int, k: int, n: int, device: torch.device) -> torch.Tensor:
    """(n·C_out·n·C_in,) int64: for entry ``[(i, o), (j, c)]`` of :func:`_banded`'s matrix, the
    position of ``W[o, c, j − i + k//2]`` in ``W.flatten()``, or ``C_out·C_in·k`` (an appended
    zero) outside the band. Cached: it depends on the shapes only."""
    i = np.arange(n)[:, None, None, None]
    o = np.arange(c_out)[None, :, None, None]
    j = np.arange(n)[None, None, :, None]
    c = np.arange(c_in)[None, None, None, :]
    tap = j - i + k // 2  # (n, 1, n, 1)
    index = np.where((tap >= 0) & (tap < k), (o * c_in + c) * k + tap, c_out * c_in * k)  # (n, C_out, n, C_in)
    return torch.from_numpy(index.reshape(-1)).to(device)


@functools.lru_cache(maxsize=64)
def _txp_index(t_out: int, t_in: int, k_c: int, k_a: int, channels: int, device: torch.device) -> torch.Tensor:
    """(T_out·C·k_a·T_in·C,) int64: for entry ``[(o, c), (d, i, c')]`` of a TXP-CNN convolution's
    matrix (:func:`_txp_conv`), the position of ``W[o, i, c' − c + k_c//2, d]`` in
    ``W.flatten()`` (W: (T_out, T_in, k_c, k_a)), or ``W.numel()`` (an appended zero) outside the
    band over channels. Cached: it depends on the shapes only."""
    o = np.arange(t_out)[:, None, None, None, None]
    c = np.arange(channels)[None, :, None, None, None]
    d = np.arange(k_a)[None, None, :, None, None]
    i = np.arange(t_in)[None, None, None, :, None]
    c2 = np.arange(channels)[None, None, None, None, :]
    tap = c2 - c + k_c // 2  # (1, C, 1, 1, C)
    position = ((o * t_in + i) * k_c + tap) * k_a + d
    index = np.where((tap >= 0) & (tap < k_c), position, t_out * t_in * k_c * k_a)  # (T_out, C, k_a, T_in, C)
    return torch.from_numpy(index.reshape(-1)).to(device)


def _banded(W: torch.Tensor, n: int) -> torch.Tensor:
    """``Σ_k S_k ⊗ W_k`` for a kernel ``W: (C_out, C_in, k)`` along an axis of length ``n``, with
    ``S_k`` the shift by ``k − k//2`` (zero beyond the ends, i.e. zero padding):
    ``(n·C_out, n·C_in)`` with ``M[(i, o), (j, c)] = W[o, c, j - i + k//2]`` (zero outside the
    band). One gather from ``W`` (its gradient one scatter-add back)."""
    c_out, c_in, k = W.shape
    flat = torch.cat([W.reshape(-1), W.new_zeros(1)])  # the last entry is the zero outside the band
    return flat.index_select(0, _band_index(c_out, c_in, k, n, W.device)).view(n * c_out, n * c_in)


def _temporal_apply(x: torch.Tensor, conv: torch.nn.Conv2d) -> torch.Tensor:
    """``conv`` (kernel ``(k_t, 1)``, padding ``k_t // 2``) along time on packed features.

    x: (A, T, C_in) -> (A, T, C_out).
    """
    A, T, C_in = x.shape
    M = _banded(conv.weight[..., 0], T)  # (T·C_out, T·C_in)
    out = torch.addmm(conv.bias.repeat(T), x.reshape(A, T * C_in), M.t())  # (A, T·C_out)
    return out.view(A, T, -1)


def _pointwise(x: torch.Tensor, conv: torch.nn.Conv2d) -> torch.Tensor:
    """1×1 ``conv`` on packed features. x: (A, T, C_in) -> (A, T, C_out)."""
    return F.linear(x, conv.weight[:, :, 0, 0], conv.bias)


def _batch_norm_forward(x, weight, bias, eps, res, slope, running_mean, running_var, momentum):
    """:func:`~sfem_sumo.nets.packed_kernels.batch_norm_train` on contiguous (M, C) rows ``x``:
    ``PReLU_slope(BN(x) + res)`` with ``res`` (M, C), or (0, C) for none, and ``slope`` a float
    (1.0: no PReLU). Returns y (M, C) and the batch's mean and variance (C,); updates the running
    statistics in place."""
    C = x.shape[1]
    y = torch.empty_like(x)
    mean, var = x.new_empty(C), x.new_empty(C)
    packed_kernels.batch_norm_train(_numpy(x), _numpy(weight), _numpy(bias), eps, _numpy(res), slope, _numpy(y),
                                    _numpy(mean), _numpy(var), running_mean.numpy(), running_var.numpy(), momentum)
    return y, mean, var


def _batch_norm_grads(gy, x, res, mean, var, weight, bias, eps, slope):
    """The gradients of :func:`_batch_norm_forward` for ``gy`` (M, C), contiguous: those of x and
    of the residual (M, C), of the weight and bias (C,), and of the slope (a float)."""
    gx, g_res = torch.empty_like(gy), torch.empty_like(gy)
    gw, gb = torch.empty_like(weight), torch.empty_like(bias)
    g_slope = packed_kernels.batch_norm_backward(
        _numpy(gy), _numpy(x), _numpy(res), _numpy(mean), _numpy(var), _numpy(weight), _numpy(bias), eps, slope,
        _numpy(gx), _numpy(g_res), _numpy(gw), _numpy(gb))
    return gx, g_res, gw, gb, g_slope


class _CompiledBatchNorm(torch.autograd.Function):
    """Training batch normalisation of (M, C) rows, then optionally a residual (M, C) and a
    PReLU with one slope, forward and backward in compiled kernels
    (:func:`~sfem_sumo.nets.packed_kernels.batch_norm_train`), which also update the running
    statistics ``running_mean``, ``running_var`` (C,) in place as ``F.batch_norm`` does."""

    @staticmethod
    def forward(ctx, x, weight, bias, res, slope, running_mean, running_var, momentum, eps):
        x = x.contiguous()
        M, C = x.shape
        res = x.new_empty((0, C)) if res is None else res.contiguous()
        slope_value = 1.0 if slope is None else slope.item()
        y, mean, var = _batch_norm_forward(x, weight, bias, eps, res, slope_value, running_mean, running_var, momentum)
        ctx.save_for_backward(x, res, mean, var, weight, bias)
        ctx.eps, ctx.slope_value, ctx.has_slope = eps, slope_value, slope is not None
        return y

    @staticmethod
    def backward(ctx, gy):
        x, res, mean, var, weight, bias = ctx.saved_tensors
        gx, gpre, gw, gb, gslope = _batch_norm_grads(gy.contiguous(), x, res, mean, var, weight, bias, ctx.eps,
                                                     ctx.slope_value)
        g_res = gpre if res.shape[0] else None
        g_slope = weight.new_full((1,), gslope) if ctx.has_slope else None
        return gx, gw, gb, g_res, g_slope, None, None, None, None


def _batch_norm(
    x: torch.Tensor, bn: MaskedBatchNorm2d, compiled: bool, res: torch.Tensor | None = None,
    prelu: torch.nn.PReLU | None = None,
) -> torch.Tensor:
    """:class:`MaskedBatchNorm2d` on packed real agents, then ``+ res`` and ``prelu`` if given.
    x, res: (A, T, C) -> (A, T, C).

    ``compiled``: in training on the CPU, all of it in compiled kernels
    (:class:`_CompiledBatchNorm`, the running statistics updated as ``F.batch_norm`` does);
    else ``F.batch_norm`` and torch (the reference)."""
    A, T, C = x.shape
    if bn.training:
        bn.num_batches_tracked.add_(1)  # a buffer: no gradient to record
    n = A * T
    single_slope = prelu is None or prelu.weight.numel() == 1
    if compiled and bn.training and x.device.type == "cpu" and n > 1 and single_slope:
        y = _CompiledBatchNorm.apply(
            x.reshape(n, C), bn.weight, bn.bias, None if res is None else res.reshape(n, C),
            None if prelu is None else prelu.weight, bn.running_mean, bn.running_var, float(bn.momentum), float(bn.eps))
        return y.view(A, T, C)
    y = F.batch_norm(
        x.reshape(n, C), bn.running_mean, bn.running_var, bn.weight, bn.bias,
        training=bn.training, momentum=bn.momentum, eps=bn.eps,
    ).view(A, T, C)
    if res is not None:
        y = y + res
    return y if prelu is None else prelu(y)


class PackedScenes:
    """Where the real agents of a padded batch sit.

    Attributes:
        flat: (A,) int64 index of each real agent in the flattened ``(B·N)`` agent axis.
        B, N, A: batch size, padded scene size, number of real agents.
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
        self.neighbour_t = self.neighbour.t().contiguous()  # (A, 2h+1)
        offsets = torch.arange(-half_width, half_width + 1, device=mask.device)[:, None]  # (2h+1, 1)
        exists = self.neighbour < A  # (2h+1, A)
        #: whether every neighbour sits ``d - h`` places away in packed order too (always for
        #: agent kernel 3; for wider kernels, when no padding lies between agents of a scene),
        #: so that the TXP-CNN can shift rows instead of gathering them
        self.neighbours_adjacent = bool((self.neighbour == torch.arange(A, device=mask.device) + offsets)[exists].all())
        self.neighbour_exists = exists[..., None].float()  # (2h+1, A, 1)
        self._spread: dict[tuple[int, int], torch.Tensor] = {}
        scene, slot = self.flat // N, self.flat % N  # (A,)
        counts = torch.bincount(scene, minlength=B)  # (B,)
        #: (B + 1,) int64 numpy: scene b's agents are the packed rows ``start[b]..start[b+1]−1``
        self.start = np.concatenate([[0], counts.cumsum(0).cpu().numpy()]).astype(np.int64)
        #: whether every scene's agents sit in its first slots (no padding between them), so that
        #: the compiled graph convolution can work on each scene's ``(n, n)`` corner of ``Â``
        self.slots_leading = bool((slot == torch.arange(A, device=mask.device) - torch.from_numpy(
            self.start[:-1]).to(mask.device)[scene]).all())

    def spread_index(self, T: int, C: int) -> torch.Tensor:
        """(A·T·C,) int64: where packed ``(A, T, C)`` element ``[a, t, c]`` sits in a flattened
        ``(B, T, C, N)`` tensor (the layout of the graph aggregation). Cached per ``(T, C)``."""
        key = (T, C)
        if key not in self._spread:
            b, n = self.flat // self.N, self.flat % self.N  # (A,)
            t = torch.arange(T, device=self.flat.device)
            c = torch.arange(C, device=self.flat.device)
            idx = ((b[:, None, None] * T + t[None, :, None]) * C + c[None, None, :]) * self.N + n[:, None, None]
            self._spread[key] = idx.reshape(-1)  # (A·T·C,)
        return self._spread[key]

    def pack(self, padded: torch.Tensor) -> torch.Tensor:
        """(B, N, ...) -> (A, ...)."""
        return padded.reshape(self.B * self.N, *padded.shape[2:])[self.flat]

    def unpack(self, packed: torch.Tensor) -> torch.Tensor:
        """(A, ...) -> (B, N, ...), zeros at padding."""
        out = packed.new_zeros((self.B * self.N, *packed.shape[1:]))
        out = out.index_copy(0, self.flat, packed)
        return out.view(self.B, self.N, *packed.shape[1:])


@dataclass
class PreparedBatch:
    """What the network needs of a batch that depends only on the data and the model config.

    Attributes:
        scenes: the packed-agent index maps.
        vel: (A, T_obs, 2) packed per-step displacements, model units (first step 0).
        kernels: (G, T_obs, B, N, N) the ``1/d`` kernels of the G distance graphs in use
            (position, velocity; masked to real pairs within the radius), or None when G = 0.
        pair: (B, 1, N, N) float, 1 for real pairs (within the radius when one is set).
        class_id, mask: (B, N) the batch's class ids and agent mask.
        target: (A, T_pred, 2) packed true future displacements, model units, or None
            (prediction only).
    """

    scenes: PackedScenes
    vel: torch.Tensor
    kernels: torch.Tensor | None
    pair: torch.Tensor
    class_id: torch.Tensor
    mask: torch.Tensor
    target: torch.Tensor | None = None

    @property
    def n_agents(self) -> int:
        return self.scenes.A

    def to(self, device: torch.device | str) -> PreparedBatch:
        """This batch on ``device`` (the index maps move with it)."""
        scenes = self.scenes
        if scenes.flat.device != torch.device(device):
            moved = object.__new__(PackedScenes)
            moved.B, moved.N, moved.A = scenes.B, scenes.N, scenes.A
            moved.flat, moved.neighbour = scenes.flat.to(device), scenes.neighbour.to(device)
            moved.neighbour_t, moved._spread = scenes.neighbour_t.to(device), {}
            moved.neighbours_adjacent = scenes.neighbours_adjacent
            moved.start, moved.slots_leading = scenes.start, scenes.slots_leading
            moved.neighbour_exists = scenes.neighbour_exists.to(device)
            scenes = moved

        def move(t):
            return None if t is None else t.to(device)

        return PreparedBatch(scenes, move(self.vel), move(self.kernels), move(self.pair), move(self.class_id),
                             move(self.mask), move(self.target))


def _pair_kernel(x: torch.Tensor, pair: torch.Tensor, eps: float) -> torch.Tensor:
    """:func:`~sfem_sumo.nets.graphs.inverse_distance_kernel` (same numbers).

    x: (B, T, N, 2) coordinates; pair: (B, 1, N, N) bool. Returns (B, T, N, N) with
    ``1/max(||x_i - x_j||, eps)``, 0 where the points are equal or the pair is masked.
    """
    dx = x[..., 0][:, :, :, None] - x[..., 0][:, :, None, :]  # (B, T, N, N)
    dy = x[..., 1][:, :, :, None] - x[..., 1][:, :, None, :]
    dist = dx.mul_(dx).addcmul_(dy, dy).sqrt_()  # (B, T, N, N)
    kernel = dist.clamp(min=eps).reciprocal_()
    return kernel.masked_fill_((dist == 0) | ~pair, 0.0)


@torch.no_grad()
def prepare_batch(
    cfg, obs: torch.Tensor, class_id: torch.Tensor, mask: torch.Tensor, fut: torch.Tensor | None = None
) -> PreparedBatch:
    """The data-only part of the forward pass (no parameters, no gradient).

    Args:
        cfg: the model's :class:`~sfem_sumo.nets.sfem_gcn.SFEMGCNConfig`.
        obs: (B, T_obs, N, 2) observed positions, data units; class_id, mask: (B, N).
        fut: (B, T_pred, N, 2) future positions, data units (training), or None.
    """
    B, T, N, _ = obs.shape
    pos = obs / cfg.coord_scale  # (B, T, N, 2)
    vel = torch.cat([torch.zeros_like(pos[:, :1]), pos[:, 1:] - pos[:, :-1]], dim=1)  # (B, T, N, 2)
    vel = vel * mask[:, None, :, None].to(pos.dtype)
    pair = mask[:, :, None] & mask[:, None, :]  # (B, N, N)
    if cfg.interaction_radius is not None:
        pair = pair & within_radius(pos[:, -1], cfg.interaction_radius / cfg.coord_scale)
    pair = pair[:, None]  # (B, 1, N, N)
    kernels = []
    if cfg.use_position_graph:
        kernels.append(_pair_kernel(pos, pair, cfg.kernel_eps))
    if cfg.use_velocity_graph:
        kernels.append(_pair_kernel(vel, pair, cfg.kernel_eps))
    scenes = PackedScenes(mask, int(cfg.txp_agent_kernel) // 2)
    target = None
    if fut is not None:
        full = torch.cat([obs[:, -1:], fut], dim=1)  # (B, 1 + T_pred, N, 2)
        target = scenes.pack(((full[:, 1:] - full[:, :-1]) / cfg.coord_scale).permute(0, 2, 1, 3))
    return PreparedBatch(
        scenes=scenes,
        vel=scenes.pack(vel.permute(0, 2, 1, 3)),  # (A, T, 2)
        # time-major over all pairs, so that the graphs' linear maps over time are single matrix products
        kernels=torch.stack(kernels).transpose(1, 2).contiguous() if kernels else None,  # (G, T, B, N, N)
        pair=pair.to(pos.dtype),
        class_id=class_id,
        mask=mask,
        target=None if target is None else target.contiguous(),
    )


class _FusedAdjacency(torch.autograd.Function):
    """``Â = Λ^{-1/2}(softplus(f)·pair + I)Λ^{-1/2}`` with the fusion
    ``f = Σ_g Wf_g PReLU_g(W_g k_g + b_g) + c·A^s + bf`` (all linear maps over the time axis),
    forward and analytic backward.

    The pair-level tensors are time-major over all pairs, ``(G·T, P)`` and ``(T, P)`` with
    columns ``p = (b, i, j)`` (P = B·N·N): the G graphs' linear maps are one batched product
    ``(G, T, T) @ (G, T, P)`` (a block-diagonal ``(G·T, G·T)`` matrix would multiply zeros for
    half its products), the fusion one product with ``Wf``, and their gradients single products
    too, all with the long axis where BLAS wants it (a ``(P, 8) @ (8, 16)`` product ran ~3x
    slower than its transpose). The output is laid out ``(B, T, N, N)`` for the graph
    aggregation.

    Inputs: kernels (G, T, B, N, N) data or None; pair (B, 1, N, N) float; a_s (B, N, N) or None;
    W (G, T, T), b (G, T), alpha (G,) the distance graphs' linear layers and PReLU slopes;
    Wf (T, G·T) their fusion columns; c (T,) the semantic column sums (``A^s`` is the same at
    every step) or None; bf (T,); ``compiled``: the PReLUs, the normalisation and the elementwise
    part of the backward pass in compiled kernels (:mod:`~sfem_sumo.nets.packed_kernels`)
    instead of torch. Output (B, T, N, N), ``[b, t, v, w] = Â_t[v, w]``.

    Backward, with ``g = ∂L/∂Â``, ``d = Λ^{-1/2}``, ``u_i = Σ_k (g∘Â)_{ik} + Σ_k (g∘Â)_{ki}``:
    ``∂L/∂a_{ij} = d_i (g_{ij} d_j - ½ d_i u_i)``; ``∂L/∂f = ∂L/∂a · σ(f) · pair``; then the
    linear layers and PReLUs as usual.
    """

    @staticmethod
    def forward(ctx, kernels, pair, a_s, W, b, alpha, Wf, c, bf, compiled):
        B, _, N, _ = pair.shape
        T = bf.shape[0]
        P = B * N * N
        Kf = z = h = alpha_t = None
        if kernels is not None:
            G = W.shape[0]
            Kf = kernels.view(G * T, P)
            alpha_t = alpha.repeat_interleave(T)  # (G·T,) each graph's slope on its T rows
            z = torch.baddbmm(b[:, :, None], W, kernels.view(G, T, P)).view(G * T, P)  # each graph's W_g k_g + b_g
            if compiled:
                h = torch.empty_like(z)
                packed_kernels.prelu_rows(_numpy(z), _numpy(alpha_t), _numpy(h))
            else:
                h = torch.where(z > 0, z, z * alpha_t[:, None])
            f = torch.addmm(bf[:, None], Wf, h)  # (T, P)
        else:
            f = bf[:, None].expand(T, P).clone()
        if a_s is not None:
            f.addr_(c, a_s.reshape(P))
        sig = torch.sigmoid(f)  # (T, P)
        sp = F.softplus(f)
        if compiled:
            adj, d = sp.new_empty((B, T, N, N)), sp.new_empty((B, T, N))
            normalise = _kernel_for_threads(packed_kernels.normalise_adjacency, packed_kernels.normalise_adjacency_parallel)
            normalise(_numpy(sp.view(T, B, N, N)), _numpy(pair.contiguous().view(B, N, N)),
                                               _numpy(adj), _numpy(d))
        else:
            a = (sp.view(T, B, N, N) * pair.view(1, B, N, N)).transpose(0, 1).contiguous()  # (B, T, N, N) >= 0
            a.diagonal(dim1=-2, dim2=-1).add_(1.0)
            d = a.sum(-1).rsqrt_()  # (B, T, N)
            adj = a.mul_(d[..., :, None]).mul_(d[..., None, :])
        ctx.compiled = compiled
        ctx.save_for_backward(Kf, z, h, sig, pair, a_s, adj, d, alpha_t, Wf, c)
        return adj

    @staticmethod
    def backward(ctx, g):
        Kf, z, h, sig, pair, a_s, adj, d, alpha_t, Wf, c = ctx.saved_tensors
        B, T, N, _ = adj.shape
        P = B * N * N
        if ctx.compiled:
            gf, gbf, gc = g.new_empty((T, P)), g.new_empty(T), g.new_empty(T)
            no_semantic = g.new_empty((0, 0, 0))
            backward = _kernel_for_threads(packed_kernels.adjacency_backward, packed_kernels.adjacency_backward_parallel)
            backward(
                _numpy(g.contiguous()), _numpy(adj), _numpy(d), _numpy(sig.view(T, B, N, N)),
                _numpy(pair.contiguous().view(B, N, N)), _numpy(no_semantic if a_s is None else a_s.contiguous()),
                _numpy(gf.view(T, B, N, N)), _numpy(gbf), _numpy(gc))
        else:
            Gm = g * adj
            u = Gm.sum(-1).add_(Gm.sum(-2))  # (B, T, N)
            ga = (g * d[..., None, :]).sub_((0.5 * d * u)[..., :, None]).mul_(d[..., :, None])  # (B, T, N, N)
            gf = ga.transpose(0, 1).reshape(T, P).mul_(sig).mul_(pair.view(1, P))  # (T, P) ∂L/∂f
            gbf = gf.sum(1)
            gc = None if a_s is None else torch.mv(gf, a_s.reshape(P))
        ga_s = gW = gb = galpha = gWf = None
        if a_s is not None:
            ga_s = torch.mv(gf.t(), c).view(B, N, N)
        else:
            gc = None
        if Kf is not None:
            GT = Kf.shape[0]
            G = GT // T
            gWf = torch.mm(gf, h.t())  # (T, G·T)
            gh = torch.mm(Wf.t(), gf)  # (G·T, P)
            if ctx.compiled:
                gz, galpha, gb = torch.empty_like(gh), gh.new_empty(G), gh.new_empty(GT)
                packed_kernels.prelu_backward(_numpy(gh), _numpy(z), _numpy(alpha_t), _numpy(gz), _numpy(galpha),
                                              _numpy(gb), T)
            else:
                neg = z <= 0
                galpha = (gh * z).masked_fill_(~neg, 0.0).sum(1).view(G, T).sum(1)  # (G,)
                gz = torch.where(neg, gh * alpha_t[:, None], gh)
                gb = gz.sum(1)  # (G·T,)
            gW = torch.bmm(gz.view(G, T, P), Kf.view(G, T, P).transpose(1, 2))  # (G, T, T)
            gb = gb.view(G, T)
        return None, None, ga_s, gW, gb, galpha, gWf, gc, gbf, None


def fused_adjacency(graph, prep: PreparedBatch, compiled: bool = False) -> torch.Tensor:
    """``graph`` (a :class:`~sfem_sumo.nets.sfem_gcn.FusedGraph`) on a prepared batch:
    (B, T, N, N) ``Â`` with ``[b, t, v, w] = Â_t[v, w]``, differentiable in the graph's parameters.
    ``compiled`` (CPU tensors): the normalisation and the elementwise backward in compiled kernels
    (:mod:`~sfem_sumo.nets.packed_kernels`); else the torch reference."""
    cfg = graph.cfg
    T = cfg.obs_len
    layers = []
    if cfg.use_position_graph:
        layers.append((graph.pos_norm, graph.pos_act))
    if cfg.use_velocity_graph:
        layers.append((graph.vel_norm, graph.vel_act))
    G = len(layers)
    Wf = graph.fusion.weight  # (T, n_graphs·T), column blocks position, velocity, semantic
    if G:
        W = torch.stack([norm.weight for norm, _ in layers])  # (G, T, T)
        b = torch.stack([norm.bias for norm, _ in layers])  # (G, T)
        alpha = torch.cat([act.weight for _, act in layers])  # (G,): one slope each
        Wf_d = Wf[:, : G * T]
    else:
        W = b = alpha = Wf_d = None
    a_s = c = None
    if cfg.use_semantic_graph:
        a_s = graph.semantic_graph(prep.class_id)  # (B, N, N), the same at every step
        c = Wf[:, G * T :].sum(1)  # (T,)
    compiled = compiled and prep.pair.device.type == "cpu"
    return _FusedAdjacency.apply(prep.kernels, prep.pair, a_s, W, b, alpha, Wf_d, c, graph.fusion.bias, compiled)


def _graph_conv(h: torch.Tensor, adj: torch.Tensor, scenes: PackedScenes) -> torch.Tensor:
    """``out[w] = Σ_v Â[v, w] h[v]`` per scene and step.

    h: (A, T, C) packed; adj: (B, T, N, N) with ``[b, t, v, w] = Â_t[v, w]``. Returns (A, T, C).
    """
    A, T, C = h.shape
    B, N = scenes.B, scenes.N
    idx = scenes.spread_index(T, C)  # (A·T·C,)
    H = h.new_zeros(B * T * C * N).index_copy(0, idx, h.reshape(-1)).view(B * T, C, N)  # (B·T, C, N)
    out = torch.bmm(H, adj.view(B * T, N, N))  # (B·T, C, N)
    return out.view(-1).index_select(0, idx).view(A, T, C)


def _graph_conv_forward(x, weight, bias, adj, start) -> torch.Tensor:
    """:func:`~sfem_sumo.nets.packed_kernels.graph_conv` on contiguous x (A, T, C_in), weight
    (C_out, C_in), bias, adj (B, T, N, N) and ``start`` (:attr:`PackedScenes.start`), on numba's
    threads where torch has more than one. Returns (A, T, C_out)."""
    out = x.new_empty((x.shape[0], x.shape[1], weight.shape[0]))
    kernel = _kernel_for_threads(packed_kernels.graph_conv, packed_kernels.graph_conv_parallel)
    kernel(_numpy(x), _numpy(weight), _numpy(bias), _numpy(adj), start, _numpy(out))
    return out


def _graph_conv_grads(g, x, weight, bias, adj, start):
    """The gradients of :func:`_graph_conv_forward` for ``g`` (A, T, C_out), contiguous: those of
    x, the weight, the bias and adj (0 at padded slots)."""
    gx, gadj = torch.empty_like(x), torch.empty_like(adj)
    gw, gb = torch.empty_like(weight), torch.empty_like(bias)
    kernel = _kernel_for_threads(packed_kernels.graph_conv_backward, packed_kernels.graph_conv_backward_parallel)
    kernel(_numpy(g), _numpy(x), _numpy(weight), _numpy(bias), _numpy(adj), start, _numpy(gx), _numpy(gadj),
           _numpy(gw), _numpy(gb))
    return gx, gw, gb, gadj


class _CompiledGraphConv(torch.autograd.Function):
    """The 1×1 convolution and graph aggregation of an ST-GCNN block,
    ``out[w] = Σ_v Â[v, w]·(W x[v] + b)`` per scene and step, forward and backward in compiled
    kernels (:func:`~sfem_sumo.nets.packed_kernels.graph_conv`) on the packed rows: no scatter
    into padded scenes, no batched product of tiny matrices. Needs every scene's agents in its
    first slots (:attr:`PackedScenes.slots_leading`).

    Inputs: x (A, T, C_in); W (C_out, C_in), bias (C_out,); adj (B, T, N, N); start (B + 1,)
    int64 numpy (:attr:`PackedScenes.start`). Output (A, T, C_out)."""

    @staticmethod
    def forward(ctx, x, weight, bias, adj, start):
        x, weight, adj = x.contiguous(), weight.contiguous(), adj.contiguous()
        out = _graph_conv_forward(x, weight, bias, adj, start)
        ctx.save_for_backward(x, weight, bias, adj)
        ctx.start = start
        return out

    @staticmethod
    def backward(ctx, g):
        x, weight, bias, adj = ctx.saved_tensors
        return (*_graph_conv_grads(g.contiguous(), x, weight, bias, adj, ctx.start), None)


def _pointwise_graph_conv(
    x: torch.Tensor, conv: torch.nn.Conv2d, adj: torch.Tensor, scenes: PackedScenes, compiled: bool
) -> torch.Tensor:
    """``_graph_conv(_pointwise(x, conv), adj, scenes)``. x: (A, T, C_in) -> (A, T, C_out).

    ``compiled``: while gradients are recorded on the CPU and each scene's agents sit in its
    first slots, one :class:`_CompiledGraphConv` (training's path); else torch (the reference,
    and inference, whose forward pass alone torch's batched product serves as well)."""
    if (compiled and torch.is_grad_enabled() and x.device.type == "cpu" and scenes.slots_leading
            and scenes.A > 0 and (x.requires_grad or adj.requires_grad or conv.weight.requires_grad)):
        return _CompiledGraphConv.apply(x, conv.weight[:, :, 0, 0], conv.bias, adj, scenes.start)
    return _graph_conv(_pointwise(x, conv), adj, scenes)


@dataclass(frozen=True)
class _BlockNorms:
    """What :class:`_CompiledSTGCNBlock` needs of a block's two batch norms besides their
    affine parameters: the running statistics it updates in place (C_out,) and their settings."""

    running_mean1: torch.Tensor
    running_var1: torch.Tensor
    momentum1: float
    eps1: float
    running_mean2: torch.Tensor
    running_var2: torch.Tensor
    momentum2: float
    eps2: float


class _CompiledSTGCNBlock(torch.autograd.Function):
    """A whole :class:`STGCNBlock` in training after its residual branch,
    ``PReLU₂(BN₂(TCN(PReLU₁(BN₁(GCN(x, Â))))) + res)``, as one autograd node: the graph
    convolution and both batch norms (with their PReLUs and the residual) in the compiled kernels
    of :class:`_CompiledGraphConv` and :class:`_CompiledBatchNorm`, the temporal convolution as
    torch's banded product (:func:`_temporal_apply`), and the backward pass written out: one
    autograd node instead of a dozen, and fewer operator calls. The same bits as those parts
    chained (``tests/test_packed_kernels.py``). Measured 2026-12-20: the four blocks' forward and
    backward took 1.36 ms instead of 1.58 ms on a two-agent batch (Python's share), and 5.7 %
    less over an epoch's batches (per-batch ratio quartiles 1.02-1.11).

    Inputs: x (A, T, C_in); res (A, T, C_out) the residual (``x`` itself for the identity);
    gcn_w (C_out, C_in), gcn_b (C_out,); adj (B, T, N, N); the batch norms' weights and biases
    (C_out,), the PReLUs' single slopes (1,); tconv_w (C_out, C_out, k_t), tconv_b (C_out,);
    start (B + 1,) int64 numpy (:attr:`PackedScenes.start`); norms (:class:`_BlockNorms`).
    Output (A, T, C_out)."""

    @staticmethod
    def forward(ctx, x, res, gcn_w, gcn_b, adj, bn1_w, bn1_b, slope1, tconv_w, tconv_b, bn2_w, bn2_b, slope2,
                start, norms):
        x, res, gcn_w, adj, tconv_w = x.contiguous(), res.contiguous(), gcn_w.contiguous(), adj.contiguous(), tconv_w.contiguous()
        A, T, _ = x.shape
        C = gcn_w.shape[0]
        M = A * T
        h = _graph_conv_forward(x, gcn_w, gcn_b, adj, start)  # (A, T, C), BN₁'s input
        s1, s2 = slope1.item(), slope2.item()
        y1, mean1, var1 = _batch_norm_forward(  # PReLU₁(BN₁(h)), the temporal convolution's input
            h.view(M, C), bn1_w, bn1_b, norms.eps1, x.new_empty((0, C)), s1, norms.running_mean1, norms.running_var1,
            norms.momentum1)
        band = _banded(tconv_w, T)  # (T·C, T·C)
        z = torch.addmm(tconv_b.repeat(T), y1.view(A, T * C), band.t())  # (A, T·C), BN₂'s input
        out, mean2, var2 = _batch_norm_forward(
            z.view(M, C), bn2_w, bn2_b, norms.eps2, res.view(M, C), s2, norms.running_mean2, norms.running_var2,
            norms.momentum2)
        ctx.save_for_backward(x, res, gcn_w, gcn_b, adj, h, y1, z, band, mean1, var1, mean2, var2, bn1_w, bn1_b,
                              bn2_w, bn2_b, tconv_w)
        ctx.start, ctx.norms, ctx.slopes = start, norms, (s1, s2)
        return out.view(A, T, C)

    @staticmethod
    def backward(ctx, g):
        (x, res, gcn_w, gcn_b, adj, h, y1, z, band, mean1, var1, mean2, var2, bn1_w, bn1_b, bn2_w, bn2_b,
         tconv_w) = ctx.saved_tensors
        norms, (s1, s2) = ctx.norms, ctx.slopes
        A, T, C = h.shape
        M = A * T
        # BN₂, the residual and PReLU₂: g -> gz, g_res
        gz, g_res, g_bn2_w, g_bn2_b, g_slope2 = _batch_norm_grads(
            g.contiguous().view(M, C), z.view(M, C), res.view(M, C), mean2, var2, bn2_w, bn2_b, norms.eps2, s2)
        # the temporal convolution z = y1 bandᵀ + bias: -> g_y1, the band's gradient folded onto the kernel
        gz_rows = gz.view(A, T * C)
        g_y1 = gz_rows.mm(band)  # (A, T·C)
        g_band = gz_rows.t().mm(y1.view(A, T * C))  # (T·C, T·C)
        c_out, c_in, k = tconv_w.shape
        g_tconv_w = _band_weight_gradient(g_band, tconv_w, _band_index(c_out, c_in, k, T, tconv_w.device))
        g_tconv_b = gz_rows.sum(0).view(T, C).sum(0)  # as autograd sums it: over agents, then steps
        # BN₁ and PReLU₁: g_y1 -> gh
        gh, _, g_bn1_w, g_bn1_b, g_slope1 = _batch_norm_grads(
            g_y1.view(M, C), h.view(M, C), x.new_empty((0, C)), mean1, var1, bn1_w, bn1_b, norms.eps1, s1)
        # the graph convolution: gh -> gx, g_adj, its weight and bias
        gx, g_gcn_w, g_gcn_b, g_adj = _graph_conv_grads(gh.view(A, T, C), x, gcn_w, gcn_b, adj, ctx.start)
        return (gx, g_res.view(A, T, C), g_gcn_w, g_gcn_b, g_adj, g_bn1_w, g_bn1_b, bn1_w.new_full((1,), g_slope1), g_tconv_w,
                g_tconv_b, g_bn2_w, g_bn2_b, bn2_w.new_full((1,), g_slope2), None, None)


def _fused_block_applies(block: STGCNBlock, x: torch.Tensor, scenes: PackedScenes, compiled: bool) -> bool:
    """Whether :class:`_CompiledSTGCNBlock` can run ``block``: ``compiled``, recording gradients
    on the CPU, both batch norms training with a momentum, single-slope PReLUs, and each scene's
    agents in its first slots (what its kernels need)."""
    return (compiled and torch.is_grad_enabled() and x.device.type == "cpu" and scenes.slots_leading
            and scenes.A > 0 and x.shape[0] * x.shape[1] > 1
            and block.bn1.training and block.bn2.training
            and block.bn1.momentum is not None and block.bn2.momentum is not None
            and block.prelu1.weight.numel() == 1 and block.prelu_out.weight.numel() == 1)


def _stgcn_block(
    block: STGCNBlock, x: torch.Tensor, adj: torch.Tensor, scenes: PackedScenes, compiled: bool
) -> torch.Tensor:
    """:class:`STGCNBlock` on packed features. x: (A, T, C_in) -> (A, T, C_out).

    ``compiled`` in training on the CPU: all but the residual branch in one
    :class:`_CompiledSTGCNBlock` (where :func:`_fused_block_applies`); else the parts one by
    one (their compiled kernels where they apply, else torch: the reference)."""
    res = x if block.res_conv is None else _batch_norm(_pointwise(x, block.res_conv), block.res_bn, compiled)
    if _fused_block_applies(block, x, scenes, compiled):
        bn1, bn2 = block.bn1, block.bn2
        bn1.num_batches_tracked.add_(1)  # buffers: no gradient to record
        bn2.num_batches_tracked.add_(1)
        norms = _BlockNorms(bn1.running_mean, bn1.running_var, float(bn1.momentum), float(bn1.eps),
                            bn2.running_mean, bn2.running_var, float(bn2.momentum), float(bn2.eps))
        return _CompiledSTGCNBlock.apply(
            x, res, block.gcn.weight[:, :, 0, 0], block.gcn.bias, adj, bn1.weight, bn1.bias, block.prelu1.weight,
            block.tconv.weight[..., 0], block.tconv.bias, bn2.weight, bn2.bias, block.prelu_out.weight,
            scenes.start, norms)
    h = _pointwise_graph_conv(x, block.gcn, adj, scenes, compiled)  # (A, T, C_out)
    h = _batch_norm(h, block.bn1, compiled, prelu=block.prelu1)
    return _batch_norm(_temporal_apply(h, block.tconv), block.bn2, compiled, res=res, prelu=block.prelu_out)


def _band_weight_gradient(g_band: torch.Tensor, W: torch.Tensor, index: torch.Tensor) -> torch.Tensor:
    """The gradient of a kernel ``W`` from that of the banded matrix gathered from it with
    ``index`` (:func:`_banded`, :func:`_txp_matrix`: one entry past ``W``'s is the zero outside
    the band): the gather's scatter-add back, as autograd computes it."""
    return W.new_zeros(W.numel() + 1).index_add_(0, index, g_band.reshape(-1))[:-1].view_as(W)


def _txp_matrix(W: torch.Tensor, C: int) -> torch.Tensor:
    """A TXP-CNN convolution's weight ``W: (T_out, T_in, k_c, k_a)`` as the banded map over (time
    channel, feature), one block per agent offset: ``(T_out·C, k_a·T_in·C)`` (one gather, its
    gradient one scatter-add back)."""
    T_out, T_in, k_c, k_a = W.shape
    flat_w = torch.cat([W.reshape(-1), W.new_zeros(1)])  # the last entry is the zero outside the band
    return flat_w.index_select(0, _txp_index(T_out, T_in, k_c, k_a, C, W.device)).view(T_out * C, k_a * T_in * C)


def _txp_conv(conv: torch.nn.Conv2d, x: torch.Tensor, scenes: PackedScenes, compiled: bool) -> torch.Tensor:
    """One TXP-CNN convolution on packed features. x: (A, T_in, C) -> (A, T_out, C).

    The weight ``(T_out, T_in, 3, k_a)`` becomes, per agent offset, a banded map over
    (time channel, feature): ``(T_out·C, k_a·T_in·C)`` against ``[x_{a-h}, ..., x_{a+h}]``.
    With ``compiled`` and neighbours adjacent in packed order, those rows are the packed rows
    shifted (``torch.roll``, masked where a neighbour does not exist) instead of gathered: the
    same numbers, with cheaper gradients than indexing's scatter-add.
    """
    A, T_in, C = x.shape
    T_out, _, _, k_a = conv.weight.shape  # (T_out, T_in, k_c, k_a)
    M = _txp_matrix(conv.weight, C)  # (T_out·C, k_a·T_in·C)
    flat = x.reshape(A, T_in * C)
    if k_a == 1:
        stacked = flat
    elif compiled and scenes.neighbours_adjacent:  # each neighbour's row shifted into place, 0 where none
        stacked = _stack_neighbours(flat, scenes.neighbour_exists.to(flat.dtype))  # (A, k_a·T_in·C)
    else:
        ext = torch.cat([flat, flat.new_zeros((1, T_in * C))])  # (A + 1, T_in·C): row A is zero
        stacked = ext[scenes.neighbour_t].view(A, k_a * T_in * C)  # (A, k_a·T_in·C)
    out = torch.addmm(conv.bias.repeat_interleave(C), stacked, M.t())  # (A, T_out·C)
    return out.view(A, T_out, C)


def _stack_neighbours(flat: torch.Tensor, exists: torch.Tensor) -> torch.Tensor:
    """``[x_{a-h}, ..., x_{a+h}]`` per packed row, each neighbour's row shifted into place and
    zero where it does not exist (neighbours adjacent in packed order, :func:`_txp_conv`).
    flat: (A, F); exists: (k_a, A, 1) -> (A, k_a·F)."""
    k_a = exists.shape[0]
    h = k_a // 2
    return torch.cat([flat if d == h else torch.roll(flat, h - d, 0) * exists[d] for d in range(k_a)], dim=1)


def _unstack_neighbours(g_stacked: torch.Tensor, exists: torch.Tensor) -> torch.Tensor:
    """The gradient of :func:`_stack_neighbours` for its input: (A, k_a·F) -> (A, F)."""
    k_a = exists.shape[0]
    h = k_a // 2
    parts = g_stacked.view(g_stacked.shape[0], k_a, -1)  # (A, k_a, F)
    g = parts[:, h].clone()
    for d in range(k_a):
        if d != h:
            g += torch.roll(parts[:, d] * exists[d], d - h, 0)
    return g


class _CompiledTXPCNN(torch.autograd.Function):
    """A whole :class:`TXPCNN` in training as one autograd node: each convolution as
    :func:`_txp_conv` computes it (neighbour rows shifted into place, one product with the banded
    matrix), the PReLUs and residuals between them, and the backward pass written out (the same
    products' transposes, the band folded back onto each kernel, the shifts undone), instead of
    some forty autograd nodes. The same forward bits as :func:`_txp_conv` chained, gradients to
    float rounding (``tests/test_packed_kernels.py``).

    Inputs: n_layers (the residual stack's depth); x (A, T_obs, C); exists (k_a, A, 1)
    (:attr:`PackedScenes.neighbour_exists`); then per layer its weight (T_out, T_in, k_c, k_a),
    bias (T_out,) and PReLU slope (1,), and last the output convolution's weight and bias.
    Output (A, T_pred, C)."""

    @staticmethod
    def forward(ctx, n_layers, x, exists, *params):
        A, _, C = x.shape
        v = x.reshape(A, -1)  # (A, T·C)
        saved = []
        for layer in range(n_layers + 1):
            last = layer == n_layers
            W, b = params[3 * layer], params[3 * layer + 1]
            stacked = _stack_neighbours(v, exists)  # (A, k_a·T_in·C)
            M = _txp_matrix(W, C)  # (T_out·C, k_a·T_in·C)
            u = torch.addmm(b.repeat_interleave(C), stacked, M.t())  # (A, T_out·C)
            saved += [stacked, M, u]
            if last:
                v = u
            else:
                act = F.prelu(u, params[3 * layer + 2])
                v = act if layer == 0 else act + v
        ctx.save_for_backward(exists, *saved, *params)
        ctx.n_layers, ctx.C = n_layers, C
        return v.view(A, -1, C)

    @staticmethod
    def backward(ctx, g):
        n_layers, C = ctx.n_layers, ctx.C
        exists, *rest = ctx.saved_tensors
        saved, params = rest[: 3 * (n_layers + 1)], rest[3 * (n_layers + 1):]
        A = g.shape[0]
        g_v = g.reshape(A, -1)  # ∂L/∂(the current layer's output), (A, T·C)
        grads: list[torch.Tensor | None] = [None] * len(params)
        for layer in range(n_layers, -1, -1):
            stacked, M, u = saved[3 * layer: 3 * layer + 3]
            W = params[3 * layer]
            T_out, T_in, k_c, k_a = W.shape
            if layer == n_layers:
                g_u = g_v
            else:  # v = PReLU(u) (+ the layer's input, for layer > 0)
                g_u, g_slope = torch.ops.aten._prelu_kernel_backward(g_v, u, params[3 * layer + 2])  # as autograd's
                grads[3 * layer + 2] = g_slope.sum().view(1)
            g_M = g_u.t().mm(stacked)  # (T_out·C, k_a·T_in·C)
            index = _txp_index(T_out, T_in, k_c, k_a, C, W.device)
            grads[3 * layer] = _band_weight_gradient(g_M, W, index)
            grads[3 * layer + 1] = g_u.sum(0).view(T_out, C).sum(1)
            g_in = _unstack_neighbours(g_u.mm(M), exists)  # (A, T_in·C)
            g_v = g_in if layer == 0 or layer == n_layers else g_in + g_v
        return (None, g_v.view(A, -1, C), None, *grads)


def _txpcnn(txp: TXPCNN, x: torch.Tensor, scenes: PackedScenes, compiled: bool) -> torch.Tensor:
    """:class:`TXPCNN` on packed features. x: (A, T_obs, C) -> (A, T_pred, C). ``compiled``: see
    :func:`_txp_conv`; while gradients are recorded on the CPU, with neighbours adjacent and
    single-slope PReLUs, the whole of it as one :class:`_CompiledTXPCNN`."""
    if (compiled and torch.is_grad_enabled() and x.device.type == "cpu" and scenes.neighbours_adjacent
            and scenes.A > 0 and all(p.weight.numel() == 1 for p in txp.prelus)):
        params = []
        for conv, prelu in zip(txp.convs, txp.prelus):
            params += [conv.weight, conv.bias, prelu.weight]
        params += [txp.out.weight, txp.out.bias]
        return _CompiledTXPCNN.apply(len(txp.convs), x, scenes.neighbour_exists.to(x.dtype), *params)
    v = txp.prelus[0](_txp_conv(txp.convs[0], x, scenes, compiled))
    for conv, prelu in zip(txp.convs[1:], txp.prelus[1:]):
        v = prelu(_txp_conv(conv, v, scenes, compiled)) + v
    return _txp_conv(txp.out, v, scenes, compiled)


def prepared_forward(model, prep: PreparedBatch, compiled: bool = True) -> torch.Tensor:
    """The network on a :class:`PreparedBatch`. Returns (A, T_pred, 5) packed raw Gaussian
    parameters (the rows of :meth:`SFEMGCN.forward_padded`'s real agents).

    ``compiled`` (CPU tensors): the fused adjacency's elementwise passes and the training batch
    norms in compiled kernels (:mod:`~sfem_sumo.nets.packed_kernels`); False runs the torch
    reference (the same function to float rounding, ``tests/test_packed.py``)."""
    adj = fused_adjacency(model.graph, prep, compiled)  # (B, T, N, N)
    x = prep.vel  # (A, T, 2)
    for block in model.stgcn:
        x = _stgcn_block(block, x, adj, prep.scenes, compiled)  # (A, T, 5)
    v = _txpcnn(model.txp, x, prep.scenes, compiled)  # (A, T_pred, 5)
    if model.cfg.velocity_residual:  # + constant velocity (or the kinematic prior), every future step
        base = residual_base(prep.vel, prep.scenes.pack(prep.class_id), model.cfg, model.prior_net)  # (A, T_pred or 1, 2)
        if not model.cfg.graph_mean:  # the mean is the base's alone
            v = torch.cat([torch.zeros_like(v[..., :2]), v[..., 2:]], dim=-1)
        v = v + F.pad(base, (0, 3))  # (vx, vy, 0, 0, 0)
    return v


def packed_forward(
    model, obs: torch.Tensor, class_id: torch.Tensor, mask: torch.Tensor, compiled: bool = True
) -> torch.Tensor:
    """:meth:`SFEMGCN.forward_padded`'s result, computed on packed agents.

    Args:
        model: an :class:`~sfem_sumo.nets.sfem_gcn.SFEMGCN` (its modules and parameters are used).
        obs: (B, T_obs, N, 2) observed positions, data units; class_id, mask: (B, N).
        compiled: see :func:`prepared_forward`.

    Returns:
        (B, T_pred, N, 5) raw Gaussian parameters, zero at padded agents.
    """
    prep = prepare_batch(model.cfg, obs, class_id, mask)
    return prep.scenes.unpack(prepared_forward(model, prep, compiled)).permute(0, 2, 1, 3)  # (B, T_pred, N, 5)
