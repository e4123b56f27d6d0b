"""Compiled kernels of the packed training pass (numba, one thread), forward and backward.

:mod:`sfem_sumo.nets.packed` keeps SFEM-GCN's per-agent tensors packed ``(A, T, C)`` with
``C = 5`` channels. Two of its operations cost far more in torch than their arithmetic, because
the tensors are thin (a few thousand agents, five channels):

- the graph aggregation ``out[w] = Σ_v Â_t[v, w] h[v]`` within each scene: in torch a scatter
  into ``(B·T, C, N)``, ``B·T`` tiny matrix products (``bmm`` with 5×N×N blocks runs at ~1
  GFLOP/s) and a gather back, and twice that in the backward pass;
  :func:`graph_aggregate` and :func:`graph_aggregate_backward` read the packed agents in place;
- batch normalisation over ``(A·T, C)``: ``F.batch_norm`` on a 2-D input with 5 channels took
  ~250 µs forward and ~225 µs backward for 8,192 rows; :func:`batch_norm_train` and
  :func:`batch_norm_backward` take one or two passes.

The kernels write into arrays the caller allocates (so they work for float32 and float64 alike:
numba compiles one version per dtype) and sum in float64. ``tests/test_packed_kernels.py`` checks
them against loop oracles and the torch reference pass (``prepared_forward(..., compiled=False)``).

Scenes are given as ``starts`` (B + 1,) int64, the first packed agent of each scene (packed agents
are in scene order), and ``slot`` (A,) int64, each agent's slot in its padded scene.
"""

from __future__ import annotations

import numpy as np
from numba import njit


@njit(cache=True, nogil=True)
def batch_norm_train(x, weight, bias, eps, res, slope, y, xhat, pre, mean, var):
    """Batch normalisation with batch statistics over the rows of ``x`` (M, C), then optionally a
    residual and a PReLU: ``y = PReLU_slope(xhat·weight + bias + res)``.

    Args:
        x: (M, C); weight, bias: (C,); eps: the variance's offset.
        res: (M, C) added before the PReLU, or (0, C) for none.
        slope: the PReLU's slope (1.0: no activation).
        y, xhat, pre: (M, C), overwritten: the output, ``(x − mean)/sqrt(var + eps)`` and the
            PReLU's input.
        mean, var: (C,), overwritten with the batch's mean and biased variance (the caller
            updates the running statistics).
    """
    M, C = x.shape
    residual = res.shape[0] > 0
    for c in range(C):
        s = 0.0
        for m in range(M):
            s += x[m, c]
        mu = s / M
        q = 0.0
        for m in range(M):
            d = x[m, c] - mu
            q += d * d
        v = q / M
        inv = 1.0 / np.sqrt(v + eps)
        mean[c] = mu
        var[c] = v
        w, b0 = weight[c], bias[c]
        for m in range(M):
            n = (x[m, c] - mu) * inv
            xhat[m, c] = n
            p = n * w + b0
            if residual:
                p += res[m, c]
            pre[m, c] = p
            y[m, c] = p if p > 0 else p * slope


@njit(cache=True, nogil=True)
def batch_norm_backward(gy, xhat, pre, var, weight, eps, slope, grad_x, grad_pre, grad_weight, grad_bias):
    """The gradients of :func:`batch_norm_train` for the upstream gradient ``gy`` (M, C).

    Writes ``grad_pre`` (M, C) (the PReLU's input gradient, which is also the residual's),
    ``grad_x = w·inv/M · (M·g − Σg − xhat·Σ(g·xhat))`` with ``g = grad_pre``,
    ``grad_weight = Σ g·xhat``, ``grad_bias = Σ g`` (C,); returns the slope's gradient
    ``Σ gy·pre`` where ``pre ≤ 0``.
    """
    M, C = gy.shape
    gslope = 0.0
    for c in range(C):
        sg = 0.0
        sgx = 0.0
        for m in range(M):
            g = gy[m, c]
            p = pre[m, c]
            if p <= 0:
                gslope += g * p
                g = g * slope
            grad_pre[m, c] = g
            sg += g
            sgx += g * xhat[m, c]
        grad_weight[c] = sgx
        grad_bias[c] = sg
        k = weight[c] / np.sqrt(var[c] + eps) / M
        for m in range(M):
            grad_x[m, c] = k * (M * grad_pre[m, c] - sg - xhat[m, c] * sgx)
    return gslope


@njit(cache=True, nogil=True)
def normalise_adjacency(sp, pair, adj, d):
    """The fused adjacency's normalisation ``Â = Λ^{-1/2}(softplus(f)·pair + I)Λ^{-1/2}``.

    Args:
        sp: (B, T, N, N) ``softplus(f)``; pair: (B, 1, N, N) 1 for real pairs, else 0.
        adj: (B, T, N, N), overwritten with ``Â``; d: (B, T, N), overwritten with
            ``Λ^{-1/2}`` (row sums of ``softplus(f)·pair + I`` to the power −½).
    """
    B, T, N, _ = sp.shape
    for b in range(B):
        for t in range(T):
            for i in range(N):
                s = 1.0
                for j in range(N):
                    s += sp[b, t, i, j] * pair[b, 0, i, j]
                d[b, t, i] = 1.0 / np.sqrt(s)
            for i in range(N):
                di = d[b, t, i]
                for j in range(N):
                    a = sp[b, t, i, j] * pair[b, 0, i, j]
                    if i == j:
                        a += 1.0
                    adj[b, t, i, j] = a * di * d[b, t, j]


@njit(cache=True, nogil=True)
def adjacency_backward(g, adj, d, sig, pair, a_s, gf, gbf, gc):
    """The gradient of :func:`normalise_adjacency` (and the softplus before it) for ``g = ∂L/∂Â``.

    With ``u_i = Σ_k (g∘Â)_{ik} + Σ_k (g∘Â)_{ki}``: ``∂L/∂f_{ij} = d_i (g_{ij} d_j − ½ d_i u_i)
    σ(f_{ij}) pair_{ij}``, written to ``gf`` (B, T, N, N). Also writes ``gbf[t] = Σ ∂L/∂f`` (T,) and,
    when ``a_s`` (B, N, N) has rows (it is (0, 0, 0) without the semantic graph),
    ``gc[t] = Σ ∂L/∂f · A^s`` (T,).
    """
    B, T, N, _ = g.shape
    semantic = a_s.shape[0] > 0
    u = np.empty(N, dtype=np.float64)
    for t in range(T):
        gbf[t] = 0.0
        gc[t] = 0.0
    for b in range(B):
        for t in range(T):
            for i in range(N):
                u[i] = 0.0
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
                    v = di * (g[b, t, i, j] * d[b, t, j] - half) * sig[b, t, i, j] * pair[b, 0, i, j]
                    gf[b, t, i, j] = v
                    sb += v
                    if semantic:
                        sc += v * a_s[b, i, j]
            gbf[t] += sb
            gc[t] += sc


@njit(cache=True, nogil=True)
def prelu_backward(gh, z, alpha, gz, galpha, gb):
    """The gradient through ``h = PReLU_g(z)`` with one slope per graph.

    Args:
        gh, z: (B, G, T, P) upstream gradient and the PReLU's input.
        alpha: (G,) slopes.
        gz: (B, G, T, P), overwritten with ``∂L/∂z``; galpha: (G,) ``Σ gh·z`` where z ≤ 0;
        gb: (G, T) ``Σ ∂L/∂z`` over the batch and the pairs (the linear layers' bias gradients).
    """
    B, G, T, P = gh.shape
    for g in range(G):
        galpha[g] = 0.0
        for t in range(T):
            gb[g, t] = 0.0
    for g in range(G):
        a = alpha[g]
        sa = 0.0
        for t in range(T):
            sbt = 0.0
            for b in range(B):
                for p in range(P):
                    x = z[b, g, t, p]
                    y = gh[b, g, t, p]
                    if x > 0:
                        gz[b, g, t, p] = y
                        sbt += y
                    else:
                        sa += y * x
                        gz[b, g, t, p] = y * a
                        sbt += y * a
            gb[g, t] = sbt
        galpha[g] = sa
