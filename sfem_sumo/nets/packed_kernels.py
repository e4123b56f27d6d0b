"""Compiled kernels of the packed training pass (numba), forward and backward.

:mod:`sfem_sumo.nets.packed` keeps SFEM-GCN's per-agent tensors packed ``(A, T, C)`` with
``C = 5`` channels, and its fused adjacency ``(B, T, N, N)``. Some of its operations cost far
more in torch than their arithmetic, because the tensors are thin or the chain of elementwise
operations is long:

- the fused adjacency's normalisation and the elementwise part of its backward pass (a dozen
  torch passes over ``(B, T, N, N)`` each): :func:`normalise_adjacency`,
  :func:`adjacency_backward` and :func:`prelu_backward` (the linear maps over time, the softplus
  and the sigmoid stay in torch: its matrix products and vectorised ``exp``/``log1p`` are faster
  than numba's scalar ones);
- batch normalisation over ``(A·T, C)``: ``F.batch_norm`` on a 2-D input with 5 channels took
  ~250 µs forward and ~225 µs backward for 8,192 rows; :func:`batch_norm_train` and
  :func:`batch_norm_backward` (with the PReLU and the residual that follow it in a block) take
  a few contiguous passes;
- the ST-GCNN blocks' 1×1 convolution and graph aggregation in training (:func:`graph_conv`,
  :func:`graph_conv_backward`): scene by scene on the packed rows, where torch scattered them
  into padded scenes for a batched product of tiny matrices and gathered them back (an earlier
  numba version, with the channels innermost instead of a row of ``Â``, was twice as slow as
  that; this one took a median batch's block from 4.9 to 2.7 ms forward and backward);
- the training loss's arithmetic and gradient (:func:`gaussian_nll_quadratic`,
  :func:`gaussian_nll_backward`; the ``exp``, ``tanh`` and ``log`` stay in torch, whose
  vectorised versions are several times faster than numba's scalar calls).

Not everything gained: a compiled TXP-CNN layer (neighbour rows gathered, PReLU and residual
fused around torch's product) was 5-10 % slower than torch's roll, mask and concatenation on all
but the smallest batches (about 3 % faster with its kernels on numba's threads), and stayed out;
so did batch norm split into row ranges for numba's threads (each range's sums in its own row of
a shared array: 4-5x slower per call, 2026-12-20).

The kernels write into arrays the caller allocates (so they work for float32 and float64 alike:
numba compiles one version per dtype) and sum in float64, except the graph convolution's sums
over one scene's few agents or channels, which stay in the input's dtype (so they vectorise);
its parameters' gradients, summed over the whole batch, are float64. ``tests/test_packed_kernels.py`` checks
them against a hand-computed case and the torch reference pass
(``prepared_forward(..., compiled=False)``); ``tests/test_packed.py`` checks the compiled pass
against the padded reference model.
"""

from __future__ import annotations

import numpy as np
from numba import njit, prange

# Batch norm over (M, C) rows with few channels (C = 5): a loop over channels strides through
# memory and each per-channel sum is one long chain of dependent additions (~4 ns per element).
# The kernels below read the rows ``ROWS_PER_LANE`` at a time as one contiguous stretch of
# ``L = ROWS_PER_LANE·C`` numbers, keep one partial sum per position ``j`` of the stretch (the
# channel of position j is ``j % C``), and fold the L partial sums into C at the end: the inner
# loops are contiguous, independent and vectorise (~0.7 ns per element). Rows past the last full
# stretch are done one by one.
ROWS_PER_LANE = 8


@njit(cache=True, nogil=True, error_model="numpy")
def _fold(partial, C):
    """(L,) partial sums by stretch position -> (C,) sums by channel (position j is channel j % C)."""
    out = np.zeros(C)
    for j in range(partial.shape[0]):
        out[j % C] += partial[j]
    return out


@njit(cache=True, nogil=True, error_model="numpy")
def _lanes(per_channel, L, dtype):
    """(C,) per-channel values -> (L,) per stretch position, in ``dtype``."""
    C = per_channel.shape[0]
    out = np.empty(L, dtype=dtype)
    for j in range(L):
        out[j] = per_channel[j % C]
    return out


@njit(cache=True, nogil=True, error_model="numpy", fastmath=True)
def _channel_sums(x, centre):
    """(C,) float64 ``Σ_rows (x − centre)`` and ``Σ_rows (x − centre)²`` of x (M, C)."""
    M, C = x.shape
    L = ROWS_PER_LANE * C
    n_full = M // ROWS_PER_LANE
    flat = x.reshape(M * C)
    centre_l = _lanes(centre, L, np.float64)
    s1 = np.zeros(L)
    s2 = np.zeros(L)
    for blk in range(n_full):
        base = blk * L
        for j in range(L):
            d = flat[base + j] - centre_l[j]
            s1[j] += d
            s2[j] += d * d
    t1, t2 = _fold(s1, C), _fold(s2, C)
    for m in range(n_full * ROWS_PER_LANE, M):
        for c in range(C):
            d = x[m, c] - centre[c]
            t1[c] += d
            t2[c] += d * d
    return t1, t2


@njit(cache=True, nogil=True, error_model="numpy", fastmath=True)
def batch_norm_train(x, weight, bias, eps, res, slope, y, mean, var, running_mean, running_var, momentum):
    """Batch normalisation with batch statistics over the rows of ``x`` (M, C), then optionally a
    residual and a PReLU: ``y = PReLU_slope((x − mean)/sqrt(var + eps)·weight + bias + res)``.

    Args:
        x: (M, C) contiguous; weight, bias: (C,); eps: the variance's offset.
        res: (M, C) added before the PReLU, or (0, C) for none.
        slope: the PReLU's slope (1.0: no activation).
        y: (M, C), overwritten with the output.
        mean, var: (C,), overwritten with the batch's mean and biased variance.
        running_mean, running_var, momentum: the running statistics (C,), updated in place as
            ``F.batch_norm`` does: ``r ← (1 − momentum)·r + momentum·batch``, with the unbiased
            variance ``var·M/(M − 1)``.

    The mean comes from a first pass and the variance from the second, centred on it (two
    passes, as torch's batch norm), summed in float64.
    """
    M, C = x.shape
    L = ROWS_PER_LANE * C
    n_full = M // ROWS_PER_LANE
    total, _ = _channel_sums(x, np.zeros(C))
    mu = total / M
    shift, square = _channel_sums(x, mu)
    v = (square - shift * shift / M) / M  # the centred second moment (the shift term is ~0)
    scale_c = np.empty(C)
    offset_c = np.empty(C)
    unbias = M / (M - 1) if M > 1 else 1.0
    for c in range(C):
        mean[c] = mu[c]
        var[c] = v[c]
        running_mean[c] = (1.0 - momentum) * running_mean[c] + momentum * mu[c]
        running_var[c] = (1.0 - momentum) * running_var[c] + momentum * v[c] * unbias
        inv = 1.0 / np.sqrt(v[c] + eps)
        scale_c[c] = inv * weight[c]
        offset_c[c] = bias[c] - mu[c] * inv * weight[c]
    scale, offset = _lanes(scale_c, L, x.dtype), _lanes(offset_c, L, x.dtype)
    residual = res.shape[0] > 0
    flat, out = x.reshape(M * C), y.reshape(M * C)
    res_flat = res.reshape(res.shape[0] * C)
    zero = x.dtype.type(0.0)
    for blk in range(n_full):
        base = blk * L
        for j in range(L):
            p = flat[base + j] * scale[j] + offset[j]
            if residual:
                p += res_flat[base + j]
            out[base + j] = max(p, zero) + slope * min(p, zero)
    for m in range(n_full * ROWS_PER_LANE, M):
        for c in range(C):
            p = x[m, c] * scale[c] + offset[c]
            if residual:
                p += res[m, c]
            y[m, c] = max(p, zero) + slope * min(p, zero)


@njit(cache=True, nogil=True, error_model="numpy", fastmath=True)
def batch_norm_backward(gy, x, res, mean, var, weight, bias, eps, slope, grad_x, grad_pre, grad_weight, grad_bias):
    """The gradients of :func:`batch_norm_train` for the upstream gradient ``gy`` (M, C).

    Recomputes the PReLU's input ``pre`` and ``xhat = (x − mean)/sqrt(var + eps)`` from ``x``,
    ``res`` and the statistics. Writes ``grad_pre`` (M, C) (``gy`` through the PReLU: also the
    residual's gradient), ``grad_x = w·inv/M · (M·g − Σg − xhat·Σ(g·xhat))`` with
    ``g = grad_pre``, ``grad_weight = Σ g·xhat`` and ``grad_bias = Σ g`` (C,); returns the slope's
    gradient ``Σ gy·pre`` over ``pre ≤ 0``.
    """
    M, C = x.shape
    L = ROWS_PER_LANE * C
    n_full = M // ROWS_PER_LANE
    inv_c = np.empty(C)
    scale_c = np.empty(C)
    offset_c = np.empty(C)
    for c in range(C):
        inv_c[c] = 1.0 / np.sqrt(var[c] + eps)
        scale_c[c] = inv_c[c] * weight[c]
        offset_c[c] = bias[c] - mean[c] * inv_c[c] * weight[c]
    scale, offset = _lanes(scale_c, L, np.float64), _lanes(offset_c, L, np.float64)
    inv, mu = _lanes(inv_c, L, np.float64), _lanes(mean.astype(np.float64), L, np.float64)
    residual = res.shape[0] > 0
    flat, gflat, pflat = x.reshape(M * C), gy.reshape(M * C), grad_pre.reshape(M * C)
    res_flat = res.reshape(res.shape[0] * C)
    s_g = np.zeros(L)
    s_gx = np.zeros(L)
    s_slope = np.zeros(L)
    for blk in range(n_full):
        base = blk * L
        for j in range(L):
            xv = flat[base + j]
            p = xv * scale[j] + offset[j]
            if residual:
                p += res_flat[base + j]
            g = gflat[base + j]
            neg = p <= 0.0
            s_slope[j] += g * p if neg else 0.0
            g = g * slope if neg else g
            pflat[base + j] = g
            s_g[j] += g
            s_gx[j] += g * (xv - mu[j]) * inv[j]
    sg, sgx = _fold(s_g, C), _fold(s_gx, C)
    gslope = 0.0
    for j in range(L):
        gslope += s_slope[j]
    for m in range(n_full * ROWS_PER_LANE, M):
        for c in range(C):
            p = x[m, c] * scale_c[c] + offset_c[c]
            if residual:
                p += res[m, c]
            g = gy[m, c]
            if p <= 0.0:
                gslope += g * p
                g = g * slope
            grad_pre[m, c] = g
            sg[c] += g
            sgx[c] += g * (x[m, c] - mean[c]) * inv_c[c]
    # grad_x = k (M g − Σg − xhat Σg·xhat) = (kM) g + (−k inv Σg·xhat) x + k (inv Σg·xhat · mean − Σg)
    a_c = np.empty(C)
    b_c = np.empty(C)
    d_c = np.empty(C)
    for c in range(C):
        grad_weight[c] = sgx[c]
        grad_bias[c] = sg[c]
        k = weight[c] * inv_c[c] / M
        a_c[c] = k * M
        b_c[c] = -k * inv_c[c] * sgx[c]
        d_c[c] = k * (inv_c[c] * sgx[c] * mean[c] - sg[c])
    a, b, d = _lanes(a_c, L, x.dtype), _lanes(b_c, L, x.dtype), _lanes(d_c, L, x.dtype)
    out = grad_x.reshape(M * C)
    for blk in range(n_full):
        base = blk * L
        for j in range(L):
            out[base + j] = a[j] * pflat[base + j] + b[j] * flat[base + j] + d[j]
    for m in range(n_full * ROWS_PER_LANE, M):
        for c in range(C):
            grad_x[m, c] = a_c[c] * grad_pre[m, c] + b_c[c] * x[m, c] + d_c[c]
    return gslope


@njit(cache=True, nogil=True, error_model="numpy", fastmath=True)
def prelu_rows(z, alpha_rows, h):
    """``h = PReLU(z)`` with one slope per row: z, h (R, P); alpha_rows (R,)."""
    R, P = z.shape
    zero = z.dtype.type(0.0)
    for r in range(R):
        a = alpha_rows[r]
        for p in range(P):
            x = z[r, p]
            h[r, p] = max(x, zero) + a * min(x, zero)


@njit(cache=True, nogil=True, error_model="numpy")
def _normalise_scene(sp, pair, adj, d, b):
    """:func:`normalise_adjacency` for scene ``b``."""
    T, _, N, _ = sp.shape
    for t in range(T):
        for i in range(N):
            s = 1.0
            for j in range(N):
                s += sp[t, b, i, j] * pair[b, i, j]
            d[b, t, i] = 1.0 / np.sqrt(s)
        for i in range(N):
            di = d[b, t, i]
            for j in range(N):
                a = sp[t, b, i, j] * pair[b, i, j]
                if i == j:
                    a += 1.0
                adj[b, t, i, j] = a * di * d[b, t, j]


@njit(cache=True, nogil=True, error_model="numpy")
def normalise_adjacency(sp, pair, adj, d):
    """The fused adjacency's normalisation ``Â = Λ^{-1/2}(softplus(f)·pair + I)Λ^{-1/2}``.

    Args:
        sp: (T, B, N, N) ``softplus(f)``; pair: (B, N, N) 1 for real pairs, else 0.
        adj: (B, T, N, N), overwritten with ``Â``; d: (B, T, N), overwritten with
            ``Λ^{-1/2}`` (row sums of ``softplus(f)·pair + I`` to the power −½).
    """
    for b in range(sp.shape[1]):
        _normalise_scene(sp, pair, adj, d, b)


@njit(cache=True, nogil=True, error_model="numpy", parallel=True)
def normalise_adjacency_parallel(sp, pair, adj, d):
    """:func:`normalise_adjacency` with the scenes on numba's threads (the same numbers)."""
    for b in prange(sp.shape[1]):
        _normalise_scene(sp, pair, adj, d, b)


@njit(cache=True, nogil=True, error_model="numpy")
def _adjacency_backward_scene(g, adj, d, sig, pair, a_s, gf, sums_b, sums_c, b):
    """:func:`adjacency_backward` for scene ``b``: writes its ``gf`` and its sums
    ``sums_b[b, t]``, ``sums_c[b, t]``."""
    _, T, N, _ = g.shape
    semantic = a_s.shape[0] > 0
    u = np.empty(N, dtype=np.float64)
    for t in range(T):
        u[:] = 0.0
        for i in range(N):
            for j in range(N):
                m = g[b, t, i, j] * adj[b, t, i, j]
                u[i] += m
                u[j] += m
        sb = 0.0
        sc = 0.0
        for i in range(N):
            di = d[b, t, i]
            half = 0.5 * di * u[i]
            for j in range(N):
                v = di * (g[b, t, i, j] * d[b, t, j] - half) * sig[t, b, i, j] * pair[b, i, j]
                gf[t, b, i, j] = v
                sb += v
                if semantic:
                    sc += v * a_s[b, i, j]
        sums_b[b, t] = sb
        sums_c[b, t] = sc


@njit(cache=True, nogil=True, error_model="numpy")
def _fold_scenes(sums_b, sums_c, gbf, gc):
    """gbf[t] = Σ_b sums_b[b, t], gc[t] = Σ_b sums_c[b, t], in scene order."""
    B, T = sums_b.shape
    for t in range(T):
        sb = 0.0
        sc = 0.0
        for b in range(B):
            sb += sums_b[b, t]
            sc += sums_c[b, t]
        gbf[t] = sb
        gc[t] = sc


@njit(cache=True, nogil=True, error_model="numpy")
def adjacency_backward(g, adj, d, sig, pair, a_s, gf, gbf, gc):
    """The gradient of :func:`normalise_adjacency` (and the softplus before it) for ``g = ∂L/∂Â``.

    With ``u_i = Σ_k (g∘Â)_{ik} + Σ_k (g∘Â)_{ki}``: ``∂L/∂f_{ij} = d_i (g_{ij} d_j − ½ d_i u_i)
    σ(f_{ij}) pair_{ij}``, written to ``gf`` (T, B, N, N). Also writes ``gbf[t] = Σ ∂L/∂f`` (T,)
    and, when ``a_s`` (B, N, N) has rows (it is (0, 0, 0) without the semantic graph),
    ``gc[t] = Σ ∂L/∂f · A^s`` (T,).

    g, adj: (B, T, N, N); d: (B, T, N); sig: (T, B, N, N) ``σ(f)``; pair: (B, N, N).
    """
    B, T = g.shape[0], g.shape[1]
    sums_b = np.zeros((B, T))
    sums_c = np.zeros((B, T))
    for b in range(B):
        _adjacency_backward_scene(g, adj, d, sig, pair, a_s, gf, sums_b, sums_c, b)
    _fold_scenes(sums_b, sums_c, gbf, gc)


@njit(cache=True, nogil=True, error_model="numpy", parallel=True)
def adjacency_backward_parallel(g, adj, d, sig, pair, a_s, gf, gbf, gc):
    """:func:`adjacency_backward` with the scenes on numba's threads (the same numbers: the sums
    are still added in scene order)."""
    B, T = g.shape[0], g.shape[1]
    sums_b = np.zeros((B, T))
    sums_c = np.zeros((B, T))
    for b in prange(B):
        _adjacency_backward_scene(g, adj, d, sig, pair, a_s, gf, sums_b, sums_c, b)
    _fold_scenes(sums_b, sums_c, gbf, gc)


@njit(cache=True, nogil=True, error_model="numpy", fastmath=True)
def prelu_backward(gh, z, alpha_rows, gz, galpha, gb, T):
    """The gradient through :func:`prelu_rows` with one slope per graph (T rows each).

    Args:
        gh, z: (G·T, P) upstream gradient and the PReLU's input (graph g on rows g·T..g·T+T−1).
        alpha_rows: (G·T,) each row's slope; T: rows per graph.
        gz: (G·T, P), overwritten with ``∂L/∂z``; galpha: (G,) ``Σ gh·z`` where z ≤ 0;
        gb: (G·T,) ``Σ_p ∂L/∂z`` (the linear layers' bias gradients).
    """
    R, P = gh.shape
    for g in range(galpha.shape[0]):
        galpha[g] = 0.0
    zero = z.dtype.type(0.0)
    for r in range(R):
        a = alpha_rows[r]
        s_alpha = 0.0
        s_b = 0.0
        for p in range(P):
            x = z[r, p]
            y = gh[r, p]
            neg = min(x, zero)  # z where z <= 0, else 0 (z = 0 contributes 0 either way)
            v = y * a if x <= zero else y
            s_alpha += y * neg
            gz[r, p] = v
            s_b += v
        galpha[r // T] += s_alpha
        gb[r] = s_b


# The graph convolution of an ST-GCNN block, on packed agents: ``out[w] = Σ_v Â[v, w]·(W x[v] + b)``
# per scene and step. Agents of scene ``b`` are the packed rows ``start[b]..start[b+1]−1`` and sit
# in its first slots (the caller checks), so one scene's step is a small dense product with the
# ``(n, n)`` corner of its ``Â``; the loops keep a row of ``Â`` innermost (contiguous, vectorised).
# torch needed a scatter into ``(B·T, C, N)``, a batched product of tiny matrices and a gather
# back, and as many again for the gradients.


@njit(cache=True, nogil=True, error_model="numpy", fastmath=True)
def _pointwise_rows(x, W, bias, s0, n, t, y):
    """y[i] = W x[s0 + i, t] + bias for the n agents of a scene at step t. y: (n, C_out)."""
    c_out, c_in = W.shape
    for i in range(n):
        for c in range(c_out):
            acc = bias[c]
            for k in range(c_in):
                acc += W[c, k] * x[s0 + i, t, k]
            y[i, c] = acc


@njit(cache=True, nogil=True, error_model="numpy", fastmath=True)
def _graph_conv_scene(x, W, bias, adj, start, out, b):
    """:func:`graph_conv` for scene ``b``."""
    T = x.shape[1]
    c_out = W.shape[0]
    s0 = start[b]
    n = start[b + 1] - s0
    y = np.empty((n, c_out), dtype=x.dtype)
    out_t = np.empty((c_out, n), dtype=x.dtype)  # the output transposed: rows of Â innermost
    for t in range(T):
        _pointwise_rows(x, W, bias, s0, n, t, y)
        out_t[:, :] = 0.0
        for v in range(n):
            row = adj[b, t, v]
            for c in range(c_out):
                yc = y[v, c]
                for w in range(n):
                    out_t[c, w] += yc * row[w]
        for w in range(n):
            for c in range(c_out):
                out[s0 + w, t, c] = out_t[c, w]


@njit(cache=True, nogil=True, error_model="numpy", fastmath=True)
def graph_conv(x, W, bias, adj, start, out):
    """The pointwise map and graph aggregation of an ST-GCNN block on packed agents.

    Args:
        x: (A, T, C_in) packed features; W: (C_out, C_in), bias: (C_out,) the 1×1 convolution.
        adj: (B, T, N, N) with ``[b, t, v, w] = Â_t[v, w]``.
        start: (B + 1,) int64, scene b's agents are packed rows ``start[b]..start[b+1]−1``, in
            its slots ``0..n_b−1``.
        out: (A, T, C_out), overwritten with ``out[w, t] = Σ_v Â_t[v, w]·(W x[v, t] + bias)``.
    """
    for b in range(start.shape[0] - 1):
        _graph_conv_scene(x, W, bias, adj, start, out, b)


@njit(cache=True, nogil=True, error_model="numpy", fastmath=True, parallel=True)
def graph_conv_parallel(x, W, bias, adj, start, out):
    """:func:`graph_conv` with the scenes on numba's threads (the same numbers)."""
    for b in prange(start.shape[0] - 1):
        _graph_conv_scene(x, W, bias, adj, start, out, b)


@njit(cache=True, nogil=True, error_model="numpy", fastmath=True)
def _graph_conv_backward_scene(g, x, W, bias, adj, start, grad_x, grad_adj, grad_w_part, grad_b_part, b):
    """:func:`graph_conv_backward` for scene ``b``: its rows of ``grad_x``, its ``grad_adj[b]`` and
    its shares ``grad_w_part[b]``, ``grad_b_part[b]`` of the parameters' gradients.

    Per step, the scene's input, ``y = W x + bias``, upstream gradient, ``∂L/∂y`` and ``∂L/∂x``
    are held transposed, ``(C, n)``, so that every inner loop runs along the agents (contiguous); the
    parameters' shares are summed in float64 over the scene's steps and agents and written once;
    ``∂L/∂Â`` and ``∂L/∂y`` share one pass per channel (together 1.3-1.5x faster over an epoch's
    batches than one agent at a time with the channels innermost, and 14-16 % more with ``∂L/∂x``
    transposed too, 2026-12-20)."""
    T = x.shape[1]
    c_out, c_in = W.shape
    s0 = start[b]
    n = start[b + 1] - s0
    y_t = np.empty((c_out, n), dtype=x.dtype)  # y = W x + bias, transposed
    g_t = np.empty((c_out, n), dtype=x.dtype)  # the upstream gradient, transposed
    gy_t = np.empty((c_out, n), dtype=x.dtype)  # ∂L/∂y, transposed
    x_t = np.empty((c_in, n), dtype=x.dtype)  # the input, transposed
    gx_t = np.empty((c_in, n), dtype=x.dtype)  # ∂L/∂x, transposed
    sum_w = np.zeros((c_out, c_in))
    sum_b = np.zeros(c_out)
    zero = x.dtype.type(0.0)
    for t in range(T):
        if n < adj.shape[2]:
            grad_adj[b, t] = 0.0  # padded slots get no gradient
        for v in range(n):
            for k in range(c_in):
                x_t[k, v] = x[s0 + v, t, k]
            for c in range(c_out):
                acc = bias[c]
                for k in range(c_in):
                    acc += W[c, k] * x_t[k, v]
                y_t[c, v] = acc
                g_t[c, v] = g[s0 + v, t, c]
        for v in range(n):
            row = adj[b, t, v]
            grad_row = grad_adj[b, t, v]
            # one pass along the agents per channel: ∂L/∂Â[v, w] = y[v]·g[w] and ∂L/∂y[v] = Σ_w Â[v, w] g[w]
            y0 = y_t[0, v]
            acc = zero
            for w in range(n):
                gw = g_t[0, w]
                grad_row[w] = y0 * gw
                acc += row[w] * gw
            gy_t[0, v] = acc
            for c in range(1, c_out):
                yc = y_t[c, v]
                acc = zero
                for w in range(n):
                    gw = g_t[c, w]
                    grad_row[w] += yc * gw
                    acc += row[w] * gw
                gy_t[c, v] = acc
        for k in range(c_in):  # ∂L/∂x[v] = Wᵀ ∂L/∂y[v]
            w0 = W[0, k]
            for v in range(n):
                gx_t[k, v] = w0 * gy_t[0, v]
            for c in range(1, c_out):
                wck = W[c, k]
                for v in range(n):
                    gx_t[k, v] += wck * gy_t[c, v]
        for v in range(n):
            for k in range(c_in):
                grad_x[s0 + v, t, k] = gx_t[k, v]
        for c in range(c_out):
            total = 0.0
            for v in range(n):
                total += gy_t[c, v]
            sum_b[c] += total
            for k in range(c_in):
                total = 0.0
                for v in range(n):
                    total += gy_t[c, v] * x_t[k, v]
                sum_w[c, k] += total
    for c in range(c_out):
        grad_b_part[b, c] = sum_b[c]
        for k in range(c_in):
            grad_w_part[b, c, k] = sum_w[c, k]


@njit(cache=True, nogil=True, error_model="numpy")
def _fold_parameter_parts(grad_w_part, grad_b_part, grad_w, grad_b):
    """grad_w = Σ_b grad_w_part[b], grad_b = Σ_b grad_b_part[b], in scene order."""
    B, c_out, c_in = grad_w_part.shape
    for c in range(c_out):
        s = 0.0
        for b in range(B):
            s += grad_b_part[b, c]
        grad_b[c] = s
        for k in range(c_in):
            s = 0.0
            for b in range(B):
                s += grad_w_part[b, c, k]
            grad_w[c, k] = s


@njit(cache=True, nogil=True, error_model="numpy", fastmath=True)
def graph_conv_backward(g, x, W, bias, adj, start, grad_x, grad_adj, grad_w, grad_b):
    """The gradients of :func:`graph_conv` for the upstream gradient ``g`` (A, T, C_out).

    With ``y[v] = W x[v] + bias``: ``∂L/∂y[v] = Σ_w Â[v, w] g[w]``, written through ``W`` to
    ``grad_x`` (A, T, C_in); ``grad_adj[b, t, v, w] = y[v]·g[w]`` (B, T, N, N), 0 at padded
    slots; ``grad_w = Σ ∂L/∂y ⊗ x`` (C_out, C_in) and ``grad_b = Σ ∂L/∂y`` (C_out,), summed per
    scene in float64, then over scenes in order.
    """
    B = start.shape[0] - 1
    c_out, c_in = W.shape
    grad_w_part = np.zeros((B, c_out, c_in))
    grad_b_part = np.zeros((B, c_out))
    for b in range(B):
        _graph_conv_backward_scene(g, x, W, bias, adj, start, grad_x, grad_adj, grad_w_part, grad_b_part, b)
    _fold_parameter_parts(grad_w_part, grad_b_part, grad_w, grad_b)


@njit(cache=True, nogil=True, error_model="numpy", fastmath=True, parallel=True)
def graph_conv_backward_parallel(g, x, W, bias, adj, start, grad_x, grad_adj, grad_w, grad_b):
    """:func:`graph_conv_backward` with the scenes on numba's threads (the same numbers)."""
    B = start.shape[0] - 1
    c_out, c_in = W.shape
    grad_w_part = np.zeros((B, c_out, c_in))
    grad_b_part = np.zeros((B, c_out))
    for b in prange(B):
        _graph_conv_backward_scene(g, x, W, bias, adj, start, grad_x, grad_adj, grad_w_part, grad_b_part, b)
    _fold_parameter_parts(grad_w_part, grad_b_part, grad_w, grad_b)



# The training loss, the bivariate Gaussian NLL of each agent-step (sfem_sumo.nets.gaussian): torch
# computes its transcendental parts (exp, tanh, log: vectorised there, scalar calls in numba), these
# kernels the arithmetic around them and the whole gradient, one pass each, instead of about thirty
# torch operations. Not fastmath: a diverged raw output must give NaN or inf as torch's does.


@njit(cache=True, nogil=True, error_model="numpy")
def gaussian_nll_quadratic(raw, target, inv_sigma, tanh_r, rho_bound, log_sigma_bound, partial, q):
    """The NLL per row but for its ``½ log q`` and constant: ``partial = z/(2q) + s'_x + s'_y``,
    ``q = 1 − ρ²``, with ``s' = clamp(s, ±log_sigma_bound)`` (NaN stays NaN), ``ρ =
    rho_bound·tanh_r``, ``d = (target − μ)·inv_sigma``, ``z = dx² + dy² − 2ρ dx dy``.

    raw: (M, 5) ``μx, μy, s_x, s_y, r``; target, inv_sigma: (M, 2); tanh_r: (M,);
    partial, q: (M,) overwritten."""
    for m in range(raw.shape[0]):
        rho = tanh_r[m] * rho_bound
        one_minus = 1.0 - rho * rho
        dx = (target[m, 0] - raw[m, 0]) * inv_sigma[m, 0]
        dy = (target[m, 1] - raw[m, 1]) * inv_sigma[m, 1]
        log_sigmas = 0.0
        for j in (2, 3):
            s = raw[m, j]
            if s < -log_sigma_bound:
                s = -log_sigma_bound
            elif s > log_sigma_bound:
                s = log_sigma_bound
            log_sigmas += s
        partial[m] = (dx * dx + dy * dy - 2.0 * rho * dx * dy) / (2.0 * one_minus) + log_sigmas
        q[m] = one_minus


@njit(cache=True, nogil=True, error_model="numpy")
def gaussian_nll_backward(g, raw, target, inv_sigma, tanh_r, rho_bound, log_sigma_bound, grad_raw):
    """The gradient of the NLL ``s'_x + s'_y + ½ log q + z/(2q)`` (+ const) for the upstream
    gradient ``g`` (M,): grad_raw (M, 5).

    ``∂/∂dx = (dx − ρ dy)/q``, ``∂/∂μx = −∂/∂dx·inv_sigma_x``, ``∂/∂s_x = 1 − dx·∂/∂dx`` where
    the clamp passes the raw value (``|s_x| ≤ log_sigma_bound``; not for NaN), else 0;
    ``∂/∂ρ = −ρ/q − dx dy/q + zρ/q²``, ``∂ρ/∂r = rho_bound (1 − tanh² r)``.
    """
    for m in range(raw.shape[0]):
        t = tanh_r[m]
        rho = t * rho_bound
        q = 1.0 - rho * rho
        dx = (target[m, 0] - raw[m, 0]) * inv_sigma[m, 0]
        dy = (target[m, 1] - raw[m, 1]) * inv_sigma[m, 1]
        z = dx * dx + dy * dy - 2.0 * rho * dx * dy
        gm = g[m]
        g_dx = (dx - rho * dy) / q
        g_dy = (dy - rho * dx) / q
        inside_x = -log_sigma_bound <= raw[m, 2] <= log_sigma_bound
        inside_y = -log_sigma_bound <= raw[m, 3] <= log_sigma_bound
        grad_raw[m, 0] = -gm * g_dx * inv_sigma[m, 0]
        grad_raw[m, 1] = -gm * g_dy * inv_sigma[m, 1]
        grad_raw[m, 2] = gm * (1.0 - dx * g_dx) if inside_x else 0.0
        grad_raw[m, 3] = gm * (1.0 - dy * g_dy) if inside_y else 0.0
        grad_raw[m, 4] = gm * (-rho / q - dx * dy / q + z * rho / (q * q)) * rho_bound * (1.0 - t * t)
