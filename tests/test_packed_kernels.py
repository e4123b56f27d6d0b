"""The packed pass's compiled kernels (``sfem_sumo.nets.packed_kernels``) against torch: the
training batch norm (with residual and PReLU) and the fused adjacency, forward and gradients,
and the whole packed training pass with ``compiled=True`` against ``compiled=False``."""

from __future__ import annotations

import copy

import pytest
import torch
import torch.nn.functional as F
from test_packed import random_batch  # tests/, this file's folder

from sfem_sumo.nets import packed
from sfem_sumo.nets.layers import MaskedBatchNorm2d
from sfem_sumo.nets.sfem_gcn import SFEMGCN, SFEMGCNConfig


@pytest.mark.parametrize("with_res", [False, True])
@pytest.mark.parametrize("with_prelu", [False, True])
@pytest.mark.parametrize("steps", [8, 3])  # 37·3 rows leave a tail after the last stretch of 8 rows
def test_compiled_batch_norm_equals_torch(with_res: bool, with_prelu: bool, steps: int):
    g = torch.Generator().manual_seed(0)
    x0 = torch.randn((37, steps, 5), generator=g, dtype=torch.float64) * 3 + 1
    res0 = torch.randn((37, steps, 5), generator=g, dtype=torch.float64)
    gy = torch.randn((37, steps, 5), generator=g, dtype=torch.float64)
    results = []
    for compiled in (True, False):
        torch.manual_seed(1)
        bn = MaskedBatchNorm2d(5).double().train()
        with torch.no_grad():
            bn.weight.uniform_(0.5, 1.5)
            bn.bias.uniform_(-0.5, 0.5)
        prelu = torch.nn.PReLU(init=0.3).double() if with_prelu else None
        x = x0.clone().requires_grad_()
        res = res0.clone().requires_grad_() if with_res else None
        y = packed._batch_norm(x, bn, compiled, res=res, prelu=prelu)
        y.backward(gy)
        grads = [x.grad, bn.weight.grad, bn.bias.grad]
        grads += [res.grad] if with_res else []
        grads += [prelu.weight.grad] if with_prelu else []
        results.append((y, grads, bn.running_mean.clone(), bn.running_var.clone(), int(bn.num_batches_tracked)))
    (ya, ga, ma, va, na), (yb, gb, mb, vb, nb) = results
    assert torch.allclose(ya, yb, atol=1e-12, rtol=1e-12)
    for a, b in zip(ga, gb):
        assert torch.allclose(a, b, atol=1e-11, rtol=1e-11)
    assert torch.allclose(ma, mb, atol=1e-13) and torch.allclose(va, vb, atol=1e-13) and na == nb == 1


def test_compiled_batch_norm_propagates_nan_as_torch_does():
    """A diverged training (a NaN in the features) gives NaN in that channel, as torch's batch
    norm does, instead of an exception from the compiled kernel (fastmath once turned the NaN
    into a ZeroDivisionError)."""
    x = torch.randn((20, 8, 5), generator=torch.Generator().manual_seed(0), dtype=torch.float64)
    x[3, 2, 1] = float("nan")
    outs = []
    for compiled in (True, False):
        bn = MaskedBatchNorm2d(5).double().train()
        y = packed._batch_norm(x.clone().requires_grad_(), bn, compiled)
        y.sum().backward()
        outs.append((y.detach(), bn.running_mean.clone()))
    (ya, ma), (yb, mb) = outs
    assert torch.equal(torch.isnan(ya), torch.isnan(yb)) and torch.isnan(ya[..., 1]).all()
    assert torch.allclose(ya[..., [0, 2, 3, 4]], yb[..., [0, 2, 3, 4]], atol=1e-12)
    assert torch.equal(torch.isnan(ma), torch.isnan(mb))


def test_compiled_batch_norm_backward_against_a_hand_oracle():
    """One channel, rows x = (0, 2): mean 1, biased variance 1, ``xhat = (−1, 1)·r`` with
    ``r = 1/sqrt(1 + eps)``; y = xhat (w = 1, b = 0). With gy = (1, 0): Σgy = 1, Σgy·xhat = −r,
    so ∂L/∂x = r/2·(2·gy − 1 − xhat·(−r)) = r/2·(1 − r², −(1 − r²)): only eps keeps it off 0
    (a shift of both rows would not change the output)."""
    eps = 1e-5
    bn = MaskedBatchNorm2d(1, eps=eps).double().train()
    x = torch.tensor([[[0.0]], [[2.0]]], dtype=torch.float64, requires_grad=True)  # (A=2, T=1, C=1)
    y = packed._batch_norm(x, bn, True)
    y.backward(torch.tensor([[[1.0]], [[0.0]]], dtype=torch.float64))
    r = 1 / (1.0 + eps) ** 0.5
    k = r / 2 * (1 - r * r)
    assert torch.allclose(y.flatten(), torch.tensor([-r, r], dtype=torch.float64), atol=1e-15)
    assert torch.allclose(x.grad.flatten(), torch.tensor([k, -k], dtype=torch.float64), atol=1e-15, rtol=1e-9)
    assert torch.allclose(bn.weight.grad, torch.tensor([-r], dtype=torch.float64))
    assert torch.allclose(bn.bias.grad, torch.tensor([1.0], dtype=torch.float64))
    assert torch.allclose(bn.running_mean, torch.tensor([0.1], dtype=torch.float64))
    assert torch.allclose(bn.running_var, torch.tensor([0.9 + 0.1 * 2.0], dtype=torch.float64))  # unbiased var 2


@pytest.mark.parametrize("cfg", [SFEMGCNConfig(), SFEMGCNConfig(use_semantic_graph=False),
                                 SFEMGCNConfig(use_position_graph=False, use_velocity_graph=False),
                                 SFEMGCNConfig(interaction_radius=12.0)],
                         ids=["paper", "w/o SG", "semantic only", "radius"])
def test_compiled_fused_adjacency_equals_torch(cfg: SFEMGCNConfig):
    torch.manual_seed(2)
    model = SFEMGCN(cfg).double()
    b = random_batch(B=5, N=10, seed=3)
    prep = model.prepare(b.obs.double(), b.class_id, b.mask)
    g = torch.randn((5, cfg.obs_len, 10, 10), dtype=torch.float64)
    outs = []
    for compiled in (True, False):
        model.zero_grad()
        adj = packed.fused_adjacency(model.graph, prep, compiled)
        adj.backward(g)
        outs.append((adj.detach(), {n: p.grad.clone() for n, p in model.graph.named_parameters() if p.grad is not None}))
    (adj_a, grads_a), (adj_b, grads_b) = outs
    assert torch.allclose(adj_a, adj_b, atol=1e-13, rtol=1e-12)
    assert grads_a.keys() == grads_b.keys() and grads_a
    for name in grads_a:
        assert torch.allclose(grads_a[name], grads_b[name], atol=1e-11, rtol=1e-10), name


def test_compiled_training_step_equals_the_torch_reference_in_float32():
    """A whole training step of the paper model, float32 as training runs: outputs, loss,
    every gradient and the running statistics, compiled against ``compiled=False``."""
    torch.manual_seed(5)
    model = SFEMGCN().train()
    other = copy.deepcopy(model)
    b = random_batch(B=16, N=12, seed=4, prefix_mask=True)
    prep = model.prepare(b.obs, b.class_id, b.mask, b.fut)
    losses = []
    for net, compiled in ((model, True), (other, False)):
        raw = packed.prepared_forward(net, prep, compiled)  # (A, T_pred, 5)
        loss = F.mse_loss(raw, torch.cat([prep.target, prep.target, prep.target[..., :1]], dim=-1))
        loss.backward()
        losses.append((raw, loss))
    (raw_a, loss_a), (raw_b, loss_b) = losses
    assert torch.allclose(raw_a, raw_b, atol=1e-5, rtol=1e-4)
    assert torch.allclose(loss_a, loss_b, rtol=1e-5)
    for (name, pa), pb in zip(model.named_parameters(), other.parameters()):
        scale = pb.grad.abs().max().clamp(min=1e-3)
        assert (pa.grad - pb.grad).abs().max() <= 2e-3 * scale, name
    for (name, ba), bb in zip(model.named_buffers(), other.buffers()):
        assert torch.allclose(ba.double(), bb.double(), atol=1e-5, rtol=1e-4), name


def test_serial_and_parallel_adjacency_kernels_give_the_same_numbers():
    """The per-scene kernels' two drivers (one thread; scenes on numba's threads) agree bit for bit."""
    import numpy as np

    from sfem_sumo.nets import packed_kernels as K

    rng = np.random.default_rng(0)
    T, B, N = 8, 7, 6
    sp = rng.random((T, B, N, N)).astype(np.float32)
    pair = (rng.random((B, N, N)) > 0.3).astype(np.float32)
    outs = []
    for normalise in (K.normalise_adjacency, K.normalise_adjacency_parallel):
        adj, d = np.empty((B, T, N, N), np.float32), np.empty((B, T, N), np.float32)
        normalise(sp, pair, adj, d)
        outs.append((adj, d))
    assert np.array_equal(outs[0][0], outs[1][0]) and np.array_equal(outs[0][1], outs[1][1])
    adj, d = outs[0]
    g = rng.standard_normal((B, T, N, N)).astype(np.float32)
    sig = rng.random((T, B, N, N)).astype(np.float32)
    a_s = rng.random((B, N, N)).astype(np.float32)
    grads = []
    for backward in (K.adjacency_backward, K.adjacency_backward_parallel):
        gf, gbf, gc = np.empty((T, B, N, N), np.float32), np.empty(T, np.float32), np.empty(T, np.float32)
        backward(g, adj, d, sig, pair, a_s, gf, gbf, gc)
        grads.append((gf, gbf, gc))
    for a, b in zip(*grads):
        assert np.array_equal(a, b)


def _graph_conv_case(dtype=torch.float64):
    """Four scenes of 3, 0, 6 and 1 agents in their first slots (N = 6), features, a 1×1 conv and
    an adjacency with entries at padded slots too (which the result must ignore)."""
    g = torch.Generator().manual_seed(7)
    mask = torch.arange(6)[None] < torch.tensor([3, 0, 6, 1])[:, None]  # (B, N)
    scenes = packed.PackedScenes(mask, half_width=1)
    x = torch.randn((scenes.A, 8, 2), generator=g, dtype=dtype)  # (A, T, C_in)
    conv = torch.nn.Conv2d(2, 5, kernel_size=1).to(dtype)
    adj = torch.rand((4, 8, 6, 6), generator=g, dtype=dtype)  # (B, T, N, N)
    return scenes, x, conv, adj


def test_compiled_graph_conv_equals_torch_and_passes_gradcheck():
    scenes, x0, conv, adj0 = _graph_conv_case()
    assert scenes.slots_leading and list(scenes.start) == [0, 3, 3, 9, 10]
    gy = torch.randn((scenes.A, 8, 5), generator=torch.Generator().manual_seed(8), dtype=torch.float64)
    results = []
    for compiled in (True, False):
        conv.zero_grad()
        x, adj = x0.clone().requires_grad_(), adj0.clone().requires_grad_()
        y = packed._pointwise_graph_conv(x, conv, adj, scenes, compiled)
        y.backward(gy)
        results.append((y.detach(), x.grad, adj.grad, conv.weight.grad.clone(), conv.bias.grad.clone()))
    for a, b in zip(*results):
        assert torch.allclose(a, b, atol=1e-12, rtol=1e-12)
    grad_adj = results[0][2]
    # padded slots get no gradient: scene 0's slots 3-5, all of scene 1, scene 3's slots 1-5
    assert grad_adj[0, :, 3:].abs().max() == grad_adj[0, :, :, 3:].abs().max() == grad_adj[1].abs().max() == 0
    assert grad_adj[3, :, 1:].abs().max() == grad_adj[3, :, :, 1:].abs().max() == 0 < grad_adj[0, :, :3, :3].abs().min()
    weight = conv.weight[:, :, 0, 0].detach().clone().requires_grad_()
    bias = conv.bias.detach().clone().requires_grad_()
    assert torch.autograd.gradcheck(
        lambda x, w, b, a: packed._CompiledGraphConv.apply(x, w, b, a, scenes.start),
        (x0.clone().requires_grad_(), weight, bias, adj0.clone().requires_grad_()))


def test_graph_conv_falls_back_to_torch_where_padding_lies_between_agents():
    mask = torch.tensor([[True, False, True, True], [True, True, False, False]])
    scenes = packed.PackedScenes(mask, half_width=1)
    assert not scenes.slots_leading
    x = torch.randn((scenes.A, 8, 2), dtype=torch.float64, requires_grad=True)
    conv = torch.nn.Conv2d(2, 5, kernel_size=1).double()
    adj = torch.rand((2, 8, 4, 4), dtype=torch.float64)
    y = packed._pointwise_graph_conv(x, conv, adj, scenes, compiled=True)
    assert torch.allclose(y, packed._graph_conv(packed._pointwise(x, conv), adj, scenes), atol=1e-14)


def test_serial_and_parallel_graph_conv_kernels_give_the_same_numbers():
    import numpy as np

    from sfem_sumo.nets import packed_kernels as K

    scenes, x, conv, adj = _graph_conv_case(torch.float32)
    x, adj = x.numpy(), adj.numpy()
    w, b = conv.weight[:, :, 0, 0].detach().numpy().copy(), conv.bias.detach().numpy()
    g = np.random.default_rng(0).standard_normal((scenes.A, 8, 5)).astype(np.float32)
    runs = []
    for forward, backward in ((K.graph_conv, K.graph_conv_backward),
                              (K.graph_conv_parallel, K.graph_conv_backward_parallel)):
        out, gx, gadj = np.empty((scenes.A, 8, 5), np.float32), np.empty_like(x), np.empty_like(adj)
        gw, gb = np.empty_like(w), np.empty_like(b)
        forward(x, w, b, adj, scenes.start, out)
        backward(g, x, w, b, adj, scenes.start, gx, gadj, gw, gb)
        runs.append((out, gx, gadj, gw, gb))
    for a, c in zip(*runs):
        assert np.array_equal(a, c)


def _block_case(c_in: int, dtype=torch.float64):
    """Five scenes of 3, 0, 6, 1 and 2 agents in their first slots (N = 6), an ST-GCNN block with
    perturbed parameters (so that no weight is 1 and no bias 0), its input and an adjacency."""
    from sfem_sumo.nets.layers import STGCNBlock

    g = torch.Generator().manual_seed(11)
    mask = torch.arange(6)[None] < torch.tensor([3, 0, 6, 1, 2])[:, None]  # (B, N)
    scenes = packed.PackedScenes(mask, half_width=1)
    block = STGCNBlock(c_in, 5).to(dtype).train()
    with torch.no_grad():
        for p in block.parameters():
            p.add_(0.3 * torch.randn(p.shape, generator=g, dtype=dtype))
    x = torch.randn((scenes.A, 8, c_in), generator=g, dtype=dtype)  # (A, T, C_in)
    adj = torch.rand((5, 8, 6, 6), generator=g, dtype=dtype)  # (B, T, N, N)
    gy = torch.randn((scenes.A, 8, 5), generator=g, dtype=dtype)
    return scenes, block, x, adj, gy


@pytest.mark.parametrize("c_in", [2, 5])  # with a residual branch (the first block) and the identity
@pytest.mark.parametrize("dtype", [torch.float32, torch.float64])
def test_fused_stgcn_block_gives_the_bits_of_its_parts(c_in: int, dtype, monkeypatch):
    """One autograd node for the block (:class:`_CompiledSTGCNBlock`) against the same compiled
    parts chained by autograd: output, every gradient and the running statistics bit for bit."""
    scenes, block, x0, adj0, gy = _block_case(c_in, dtype)
    other = copy.deepcopy(block)
    assert packed._fused_block_applies(block, x0, scenes, compiled=True)
    runs = []
    for net, fused in ((block, True), (other, False)):
        if not fused:
            monkeypatch.setattr(packed, "_fused_block_applies", lambda *args: False)
        x, adj = x0.clone().requires_grad_(), adj0.clone().requires_grad_()
        y = packed._stgcn_block(net, x, adj, scenes, compiled=True)
        y.backward(gy)
        runs.append([y.detach(), x.grad, adj.grad] + [p.grad for p in net.parameters()] + list(net.buffers()))
    names = ["output", "x.grad", "adj.grad"] + [n for n, _ in block.named_parameters()] + [n for n, _ in block.named_buffers()]
    for name, a, b in zip(names, *runs):
        assert torch.equal(a, b), name


def test_fused_stgcn_block_equals_torch_and_passes_gradcheck():
    scenes, block, x0, adj0, gy = _block_case(5)
    other = copy.deepcopy(block)
    outs = []
    for net, compiled in ((block, True), (other, False)):
        x, adj = x0.clone().requires_grad_(), adj0.clone().requires_grad_()
        y = packed._stgcn_block(net, x, adj, scenes, compiled)
        y.backward(gy)
        outs.append([y.detach(), x.grad, adj.grad] + [p.grad for p in net.parameters()] + list(net.buffers()))
    for a, b in zip(*outs):
        assert torch.allclose(a, b, atol=1e-10, rtol=1e-10)
    norms = packed._BlockNorms(block.bn1.running_mean.clone(), block.bn1.running_var.clone(), 0.1, 1e-5,
                               block.bn2.running_mean.clone(), block.bn2.running_var.clone(), 0.1, 1e-5)
    params = [block.gcn.weight[:, :, 0, 0], block.gcn.bias, block.bn1.weight, block.bn1.bias, block.prelu1.weight,
              block.tconv.weight[..., 0], block.tconv.bias, block.bn2.weight, block.bn2.bias, block.prelu_out.weight]
    params = [p.detach().clone().requires_grad_() for p in params]
    res0 = torch.randn(x0.shape, generator=torch.Generator().manual_seed(3), dtype=x0.dtype)

    def block_fn(x, res, adj, gw, gb, w1, b1, s1, tw, tb, w2, b2, s2):
        return packed._CompiledSTGCNBlock.apply(x, res, gw, gb, adj, w1, b1, s1, tw, tb, w2, b2, s2, scenes.start, norms)

    inputs = (x0.clone().requires_grad_(), res0.requires_grad_(), adj0.clone().requires_grad_(), *params)
    assert torch.autograd.gradcheck(block_fn, inputs)


def test_fused_stgcn_block_is_left_to_the_parts_where_it_does_not_apply():
    scenes, block, x, adj, _ = _block_case(5)
    assert packed._fused_block_applies(block, x, scenes, compiled=True)
    assert not packed._fused_block_applies(block, x, scenes, compiled=False)
    with torch.no_grad():
        assert not packed._fused_block_applies(block, x, scenes, compiled=True)
    assert not packed._fused_block_applies(copy.deepcopy(block).eval(), x, scenes, compiled=True)
    wide = copy.deepcopy(block)
    wide.prelu1 = torch.nn.PReLU(5).double()
    assert not packed._fused_block_applies(wide, x, scenes, compiled=True)
    gapped = packed.PackedScenes(torch.tensor([[True, False, True]]), half_width=1)
    assert not packed._fused_block_applies(block, x[:2], gapped, compiled=True)


@pytest.mark.parametrize("k_a,n_layers", [(3, 2), (3, 1), (1, 2), (5, 3)])
def test_fused_txpcnn_equals_its_parts_and_passes_gradcheck(k_a: int, n_layers: int):
    """The TXP-CNN as one autograd node (:class:`_CompiledTXPCNN`) against its convolutions,
    PReLUs and residuals chained by autograd: the same output bits, gradients to rounding; and
    ``gradcheck`` in float64."""
    from sfem_sumo.nets.layers import TXPCNN

    g = torch.Generator().manual_seed(13)
    mask = torch.arange(7)[None] < torch.tensor([3, 0, 7, 1, 2])[:, None]  # (B, N): a scene of one agent too
    scenes = packed.PackedScenes(mask, half_width=k_a // 2)
    txp = TXPCNN(8, 12, n_layers, k_a).double()
    with torch.no_grad():
        for p in txp.parameters():
            p.add_(0.3 * torch.randn(p.shape, generator=g, dtype=p.dtype))
    x0 = torch.randn((scenes.A, 8, 5), generator=g, dtype=torch.float64)
    gy = torch.randn((scenes.A, 12, 5), generator=g, dtype=torch.float64)

    def chained(x):
        v = txp.prelus[0](packed._txp_conv(txp.convs[0], x, scenes, True))
        for conv, prelu in zip(txp.convs[1:], txp.prelus[1:]):
            v = prelu(packed._txp_conv(conv, v, scenes, True)) + v
        return packed._txp_conv(txp.out, v, scenes, True)

    runs = []
    for forward in (lambda x: packed._txpcnn(txp, x, scenes, True), chained):
        txp.zero_grad()
        x = x0.clone().requires_grad_()
        y = forward(x)
        y.backward(gy)
        runs.append([y.detach(), x.grad] + [p.grad.clone() for p in txp.parameters()])
    assert type(packed._txpcnn(txp, x0.clone().requires_grad_(), scenes, True).grad_fn).__name__ == "_CompiledTXPCNNBackward"
    (y_a, *grads_a), (y_b, *grads_b) = runs
    assert torch.equal(y_a, y_b)
    for a, b in zip(grads_a, grads_b):
        assert torch.allclose(a, b, atol=1e-13, rtol=1e-12)
    params = [p.detach().clone().requires_grad_() for p in txp.parameters()]  # convs' weight, bias; prelus; out
    n = len(txp.convs)
    weights, slopes, out = params[: 2 * n], params[2 * n: 3 * n], params[3 * n:]
    ordered = [t for i in range(n) for t in (weights[2 * i], weights[2 * i + 1], slopes[i])] + out
    exists = scenes.neighbour_exists.double()
    assert torch.autograd.gradcheck(lambda x, *ps: packed._CompiledTXPCNN.apply(n, x, exists, *ps),
                                    (x0.clone().requires_grad_(), *ordered))


def test_fused_txpcnn_is_left_to_the_parts_without_gradients_or_with_gathered_neighbours():
    from sfem_sumo.nets.layers import TXPCNN

    txp = TXPCNN(8, 12, 2, 3)
    adjacent = packed.PackedScenes(torch.tensor([[True, True, False], [True, False, False]]), half_width=1)
    x = torch.randn(adjacent.A, 8, 5, requires_grad=True)
    assert type(packed._txpcnn(txp, x, adjacent, True).grad_fn).__name__ == "_CompiledTXPCNNBackward"
    assert type(packed._txpcnn(txp, x, adjacent, False).grad_fn).__name__ != "_CompiledTXPCNNBackward"
    with torch.no_grad():
        assert packed._txpcnn(txp, x, adjacent, True).grad_fn is None
    wide = packed.PackedScenes(torch.tensor([[True, False, True, True, True]]), half_width=2)
    assert not wide.neighbours_adjacent
    y = packed._txpcnn(TXPCNN(8, 12, 2, 5), torch.randn(wide.A, 8, 5, requires_grad=True), wide, True)
    assert type(y.grad_fn).__name__ != "_CompiledTXPCNNBackward"
