"""Compiled kernels of the live loop (numba, one thread).

Each kernel computes in one pass over its data what the torch or numpy reference beside its
caller computes in a dozen small array operations (each a full pass over memory and a few
microseconds of dispatch): on a 5,000-agent tick the fused adjacency alone was ~10 ms in torch.
The results equal the references to float32 rounding, most of them bit for bit
(``tests/test_kernels.py``, ``tests/test_flat.py``); ``Predictor(compiled=False)`` runs the
references.

Kernels are compiled on first use and cached on disk (numba's ``cache=True``: next to this
file, or in the user's cache directory where that is read-only), so only the first run on a
machine pays the compilation (a few seconds).

The edge-list pass (:class:`~sfem_sumo.nets.flat.FlatSFEMGCN`):

- :func:`edge_kernels`, :func:`semantic_edges` and :func:`normalise_adjacency`: the graphs per
  edge and step and the normalisation of the fused adjacency ``Â_t`` (the small dense products
  of the fusion and the softplus in between stay in torch, whose vectorised matrix products and
  ``exp``/``log1p`` are faster than numba's scalar loops);
- :func:`graph_conv`: the graph convolution of an ST-GCNN block;
- :func:`prior_inputs` and :func:`add_rotated_back`: the kinematic base path and the learned
  prior's per-agent features and frames, and its correction turned back to world axes (the
  prior's small MLP runs in torch in between).

Sampling, scoring, neighbours:

- :func:`correlated_paths`, :func:`calibrated_paths`: the K sampled paths from one normal pair
  per path (:func:`~sfem_sumo.nets.gaussian.sample_paths`); :func:`shifted_uniforms`: the
  shifted Sobol points behind those pairs;
- :func:`path_errors`: each sampled path's ADE and FDE (the live scorer);
- :func:`grid_pairs`: the walk over the grid's cells of :func:`sfem_sumo.partition.close_pairs`.
"""

from __future__ import annotations

import numpy as np
from numba import njit


@njit(cache=True, nogil=True, error_model="numpy", fastmath=True)
def edge_kernels(pos, vel, src, dst, eps):
    """The bounded inverse-distance kernels of every edge and step, positions and velocities.

    Args:
        pos, vel: (A, 2, T) float32 positions and displacements per agent, model units.
        src, dst: (E,) int64 edges.
        eps: the kernels' lower bound on distances (``kernel_eps``).

    Returns:
        (2, T, E) float32: ``1 / max(|x_src,t − x_dst,t|, eps)``, 0 where the two coincide;
        [0] positions, [1] velocities.
    """
    T = pos.shape[2]
    E = src.shape[0]
    out = np.empty((2, T, E), dtype=np.float32)
    one, zero = np.float32(1.0), np.float32(0.0)
    for e in range(E):
        s = src[e]
        d = dst[e]
        for g in range(2):
            x = pos if g == 0 else vel
            for t in range(T):
                dx = x[s, 0, t] - x[d, 0, t]
                dy = x[s, 1, t] - x[d, 1, t]
                r = np.sqrt(dx * dx + dy * dy)
                out[g, t, e] = one / max(r, eps) if r > zero else zero
    return out


@njit(cache=True, nogil=True, error_model="numpy", fastmath=True)
def semantic_edges(class_id, src, dst, row, col, bias, slope):
    """The semantic graph per edge, (E,) float32: ``prelu(row[c_src] + col[c_dst] + bias)``."""
    E = src.shape[0]
    out = np.empty(E, dtype=np.float32)
    for e in range(E):
        v = row[class_id[src[e]]] + col[class_id[dst[e]]] + bias
        out[e] = v if v >= 0 else slope * v
    return out


@njit(cache=True, nogil=True, error_model="numpy", fastmath=True)
def normalise_adjacency(adj, src, dst, n_agents):
    """In place: ``adj[t, e] ← d_t(src)^{-1/2} adj[t, e] d_t(dst)^{-1/2}``, ``d_t`` the sums of
    ``adj[t]`` over each source's edges (every self pair included, so ``d > 0``); returns adj.

    adj: (T, E) float32 non-negative edge weights (softplus of the fusion plus the identity)."""
    T, E = adj.shape
    deg = np.empty(n_agents, dtype=np.float32)
    for t in range(T):
        deg[:] = 0.0
        for e in range(E):
            deg[src[e]] += adj[t, e]
        for a in range(n_agents):
            deg[a] = np.float32(1.0) / np.sqrt(deg[a]) if deg[a] > 0 else np.float32(0.0)
        for e in range(E):
            adj[t, e] *= deg[src[e]] * deg[dst[e]]
    return adj


@njit(cache=True, nogil=True, error_model="numpy", fastmath=True)
def graph_conv(h, adj, src, dst, n_agents, shift, slope):
    """The graph convolution of an ST-GCNN block, then its shift and PReLU.

    Args:
        h: (C, T·A) float32 node features, laid out (C, T, A).
        adj: (T, E) float32 ``Â`` (:func:`normalise_adjacency`); src, dst: (E,) int64.
        n_agents: A.
        shift: (C,) float32 the block's folded batch-norm shift; slope: the PReLU's slope.

    Returns:
        (C, T·A) float32 ``prelu(Σ_v Â_t[v, w] h_(t, v) + shift)`` at node ``(t, w)``.
    """
    C = h.shape[0]
    T = adj.shape[0]
    E = src.shape[0]
    A = n_agents
    if E == 0:  # no agents
        return np.zeros((C, T * A), dtype=np.float32)
    out = np.empty((C, T * A), dtype=np.float32)
    for c in range(C):  # one (channel, step) row of A agents at a time: it stays in the L1 cache
        for t in range(T):
            base = t * A
            row = out[c, base : base + A]
            row[:] = 0.0
            hs = h[c, base : base + A]
            w = adj[t]
            # edges sorted by dst: one running sum per destination (no store-to-load chain)
            cur, acc = dst[0], np.float32(0.0)
            for e in range(E):
                if dst[e] != cur:
                    row[cur] = acc
                    cur, acc = dst[e], np.float32(0.0)
                acc += w[e] * hs[src[e]]
            row[cur] = acc
            sc = shift[c]
            for i in range(A):
                v = row[i] + sc
                row[i] = v if v >= 0 else slope * v
    return out


@njit(cache=True, nogil=True, error_model="numpy", fastmath=False)
def prior_inputs(vel, class_id, mean_steps, damping, lag, pred_len, base_steps, n_classes):
    """The kinematic base path and the learned prior's inputs, per agent in one pass.

    Computes :func:`~sfem_sumo.nets.layers.kinematic_prior` and
    :meth:`~sfem_sumo.nets.prior.LearnedPrior.features` (the same operations in the same
    order, float32).

    Args:
        vel: (A, T_obs, 2) float32 observed displacements (first step 0), model units.
        class_id: (A,) int64; mean_steps: (L,) int64 and damping: (L,) float32 per class.
        lag: the acceleration's lag in steps; pred_len: T_pred.
        base_steps: (S,) int64 future steps whose cumulated base enters the features.
        n_classes: L, the length of the one-hot class input.

    Returns:
        base (A, T_pred, 2), features (A, 3·(T_obs − 1) + 2·S + L), frames (A, 2, 2) float32.
    """
    A, T, _ = vel.shape
    S = base_steps.shape[0]
    n_feat = 3 * (T - 1) + 2 * S + n_classes
    base = np.empty((A, pred_len, 2), dtype=np.float32)
    feats = np.zeros((A, n_feat), dtype=np.float32)
    frames = np.empty((A, 2, 2), dtype=np.float32)
    tiny = np.float32(np.finfo(np.float32).tiny)
    zero = np.float32(0.0)
    for a in range(A):
        c = class_id[a]
        m = mean_steps[c]
        # velocity: the mean of the last m displacements (summed newest first, as flip + cumsum)
        vx, vy = zero, zero
        for k in range(m):
            vx += vel[a, T - 1 - k, 0]
            vy += vel[a, T - 1 - k, 1]
        vx /= np.float32(m)
        vy /= np.float32(m)
        speed = np.float32(np.sqrt(vx * vx + vy * vy))
        hx, hy = vx / max(speed, tiny), vy / max(speed, tiny)
        s_last = np.sqrt(vel[a, T - 1, 0] ** 2 + vel[a, T - 1, 1] ** 2)
        s_lag = np.sqrt(vel[a, T - 1 - lag, 0] ** 2 + vel[a, T - 1 - lag, 1] ** 2)
        accel = np.float32((s_last - s_lag) / np.float32(lag))
        da = damping[c] * accel
        for t in range(pred_len):
            fs = max(speed + da * np.float32(t + 1), zero)
            base[a, t, 0] = fs * hx
            base[a, t, 1] = fs * hy
        # the heading frame: the sum of the last two displacements, world axes when standing
        fx = vel[a, T - 1, 0] + vel[a, T - 2, 0]
        fy = vel[a, T - 1, 1] + vel[a, T - 2, 1]
        n = np.float32(np.sqrt(fx * fx + fy * fy))
        if n > np.float32(1e-6):
            fx, fy = fx / n, fy / n
        else:
            fx, fy = np.float32(1.0), zero
        frames[a, 0, 0], frames[a, 0, 1] = fx, fy
        frames[a, 1, 0], frames[a, 1, 1] = -fy, fx
        col = 0
        for t in range(1, T):  # the observed steps in the frame
            sx, sy = vel[a, t, 0], vel[a, t, 1]
            feats[a, col] = fx * sx + fy * sy
            feats[a, col + 1] = -fy * sx + fx * sy
            col += 2
        for t in range(1, T):  # their speeds
            feats[a, col] = np.sqrt(vel[a, t, 0] ** 2 + vel[a, t, 1] ** 2)
            col += 1
        px, py = zero, zero
        for t in range(pred_len):  # the cumulated base at the chosen steps, in the frame
            px += base[a, t, 0]
            py += base[a, t, 1]
            for k in range(S):
                if base_steps[k] == t:
                    feats[a, col + 2 * k] = fx * px + fy * py
                    feats[a, col + 2 * k + 1] = -fy * px + fx * py
        col += 2 * S
        feats[a, col + c] = 1.0
    return base, feats, frames


@njit(cache=True, nogil=True, error_model="numpy", fastmath=True)
def add_rotated_back(base, frames, corr):
    """``base + Rᵀ corr`` per agent and step: the learned prior's correction back in world
    axes. base, corr: (A, T, 2); frames: (A, 2, 2) rows (forward, left). Returns (A, T, 2)."""
    A, T, _ = base.shape
    out = np.empty_like(base)
    for a in range(A):
        r00, r01, r10, r11 = frames[a, 0, 0], frames[a, 0, 1], frames[a, 1, 0], frames[a, 1, 1]
        for t in range(T):
            cx, cy = corr[a, t, 0], corr[a, t, 1]
            out[a, t, 0] = base[a, t, 0] + r00 * cx + r10 * cy
            out[a, t, 1] = base[a, t, 1] + r01 * cx + r11 * cy
    return out


@njit(cache=True, nogil=True, error_model="numpy", fastmath=True)
def correlated_paths(mean, f11, f21, f22, e0, e1):
    """K sampled paths from one normal pair per path: ``mean + (f11 ε0, f21 ε0 + f22 ε1)``.

    Args:
        mean: (A, T, 2) float32 mean path; f11, f21, f22: (A, T) path factors
            (:func:`~sfem_sumo.nets.gaussian.path_factors`, scaled).
        e0, e1: (K, A) float32 the paths' standard normal pair.

    Returns:
        (K, A, T, 2) float32 positions.
    """
    K, A = e0.shape
    T = mean.shape[1]
    out = np.empty((K, A, T, 2), dtype=np.float32)
    for k in range(K):
        for a in range(A):
            x0, x1 = e0[k, a], e1[k, a]
            for t in range(T):
                out[k, a, t, 0] = mean[a, t, 0] + x0 * f11[a, t]
                out[k, a, t, 1] = mean[a, t, 1] + x0 * f21[a, t] + x1 * f22[a, t]
    return out


@njit(cache=True, nogil=True, error_model="numpy", fastmath=True)
def calibrated_paths(mean, f11, f21, f22, e0, e1, u, class_id, rows2, steps2, n_levels):
    """:func:`correlated_paths` with each path's radius moved to its calibrated quantile, step
    by step: offset_t = ``R_t(u) · ε / |ε|`` through the path factors.

    Args:
        mean, f11, f21, f22, e0, e1: as :func:`correlated_paths`.
        u: (K, A) float32 the quantile of ``|ε|`` under the Gaussian, ``1 − exp(−|ε|²/2)``.
        class_id: (A,) int64.
        rows2, steps2: (C·Q, T_all) float32 the squared radii per (class, level) row and the step
            to the next level (:meth:`~sfem_sumo.nets.calibration.RadialCalibration.squared_rows`).
        n_levels: Q.

    Returns:
        (K, A, T, 2) float32 positions; ``R_t`` interpolated linearly in ``R²`` between the
        levels and held at the outer ones, as
        :meth:`~sfem_sumo.nets.calibration.RadialCalibration.radii_at`.
    """
    K, A = e0.shape
    T = mean.shape[1]
    Q = n_levels
    out = np.empty((K, A, T, 2), dtype=np.float32)
    for k in range(K):
        for a in range(A):
            x0, x1 = e0[k, a], e1[k, a]
            inv = np.float32(1.0) / np.sqrt(max(x0 * x0 + x1 * x1, np.float32(1e-24)))
            d0, d1 = x0 * inv, x1 * inv
            pos = min(max(u[k, a] * np.float32(Q) - np.float32(0.5), np.float32(0.0)), np.float32(Q - 1))
            i0 = min(int(np.floor(pos)), Q - 2)
            w = pos - np.float32(i0)
            row = class_id[a] * Q + i0
            for t in range(T):
                r = np.sqrt(rows2[row, t] + steps2[row, t] * w)
                a0, a1 = r * d0, r * d1
                out[k, a, t, 0] = mean[a, t, 0] + a0 * f11[a, t]
                out[k, a, t, 1] = mean[a, t, 1] + a0 * f21[a, t] + a1 * f22[a, t]
    return out


@njit(cache=True, nogil=True, error_model="numpy", fastmath=False)
def path_errors(samples, truth, valid):
    """Each sampled path's average and final displacement error over the first ``valid`` steps.

    Args:
        samples: (K, A, T, 2) float32 sampled positions; truth: (A, T', 2) float32 the observed
            future (NaN where unknown), T, T' >= valid.

    Returns:
        ade (K, A) and fde (K, A) float32 (NaN where the truth is).
    """
    K, A = samples.shape[0], samples.shape[1]
    ade = np.empty((K, A), dtype=np.float32)
    fde = np.empty((K, A), dtype=np.float32)
    scale = np.float32(1.0 / valid)
    for k in range(K):
        for a in range(A):
            total = np.float32(0.0)
            d = np.float32(0.0)
            for t in range(valid):
                dx = samples[k, a, t, 0] - truth[a, t, 0]
                dy = samples[k, a, t, 1] - truth[a, t, 1]
                d = np.sqrt(dx * dx + dy * dy)
                total += d
            ade[k, a] = total * scale
            fde[k, a] = d
    return ade, fde


@njit(cache=True, nogil=True, error_model="numpy", fastmath=False)
def grid_pairs(xy, radius, key, order, sorted_key, offsets):
    """The close pairs of :func:`sfem_sumo.partition.close_pairs` from its cell grid, in its order.

    Args:
        xy: (N, 2) float64 positions; radius: the pair distance.
        key: (N,) int64 cell key of each point; order: (N,) its stable argsort; sorted_key:
            ``key[order]``; offsets: (5,) int64 key offsets of the compared cells, ``(0, 0)``
            first.

    Returns:
        ``(i, j)``: two (P,) int64 arrays, for each point i in turn, its cells in ``offsets``
        order and their points in ``sorted_key`` order (in its own cell only j > i).
    """
    n = xy.shape[0]
    cap = max(64, 4 * n)
    src = np.empty(cap, dtype=np.int64)
    dst = np.empty(cap, dtype=np.int64)
    m = 0
    r2 = radius * radius
    # where each cell's points start in sorted_key: a dense table over the keys when the grid is
    # not much larger than the crowd (a lookup per cell), else a binary search per cell
    n_keys = sorted_key[n - 1] + offsets.max() + 2 if n else 1
    dense = n_keys <= 16 * n + 4096
    first = np.zeros(n_keys + 1 if dense else 1, dtype=np.int64)
    if dense:
        for p in range(n):
            first[sorted_key[p] + 1] += 1
        for k in range(n_keys):
            first[k + 1] += first[k]
    for i in range(n):
        for o in range(offsets.shape[0]):
            target = key[i] + offsets[o]
            if dense:
                p = first[target]
            else:
                lo, hi = 0, n  # first position with sorted_key >= target
                while lo < hi:
                    mid = (lo + hi) >> 1
                    if sorted_key[mid] < target:
                        lo = mid + 1
                    else:
                        hi = mid
                p = lo
            while p < n and sorted_key[p] == target:
                j = order[p]
                p += 1
                if o == 0 and j <= i:
                    continue
                dx = xy[i, 0] - xy[j, 0]
                dy = xy[i, 1] - xy[j, 1]
                if dx * dx + dy * dy < r2:
                    if m == cap:  # grow
                        cap *= 2
                        src2 = np.empty(cap, dtype=np.int64)
                        dst2 = np.empty(cap, dtype=np.int64)
                        src2[:m] = src[:m]
                        dst2[:m] = dst[:m]
                        src, dst = src2, dst2
                    src[m] = i
                    dst[m] = j
                    m += 1
    return src[:m].copy(), dst[:m].copy()


@njit(cache=True, nogil=True, error_model="numpy", fastmath=False)
def shifted_uniforms(points, shift):
    """One shifted Sobol set per agent, as ``2u − 1`` ready for ``erfinv``: (2, K, A) float64.

    ``u = (points_k + shift_a) mod 1``, clamped to [1e-7, 1 − 1e-7] (the same float64 operations
    as the torch expression in :func:`~sfem_sumo.nets.gaussian._sobol_normals`, bit for bit).

    points: (K, 2) float64 Sobol points; shift: (A, 2) float64 uniform offsets."""
    K = points.shape[0]
    A = shift.shape[0]
    out = np.empty((2, K, A), dtype=np.float64)
    for c in range(2):
        for k in range(K):
            p = points[k, c]
            for a in range(A):
                u = p + shift[a, c]
                if u >= 1.0:
                    u -= 1.0
                u = min(max(u, 1e-7), 1.0 - 1e-7)
                out[c, k, a] = u * 2.0 - 1.0
    return out


@njit(cache=True, nogil=True, error_model="numpy", fastmath=False)
def _continuation_path(path, ox, oy, lx, ly, v0, lateral, dv, dlat, spacing, tick, out):
    """One continuation's mode positions into ``out`` (T, 2) float32, relative to ``(ox, oy)``:
    the arc length ahead of ``(lx, ly)`` (relative too) advanced by ``max(v0 + dv_t, 0) * tick``
    each step, offset ``lateral + dlat_t`` across the polyline ``path`` (P, 2) float32; the
    operations of :func:`sfem_sumo.nets.road_head.mode_paths` in float32. Returns False (``out``
    untouched) for an absent continuation (NaN start)."""
    P, T = path.shape[0], dv.shape[0]
    tiny, zero = np.float32(1e-12), np.float32(0.0)
    x0 = path[0, 0] - ox
    y0 = path[0, 1] - oy
    if np.isnan(x0) or np.isnan(y0):
        return False
    fx = (path[1, 0] - ox) - x0
    fy = (path[1, 1] - oy) - y0
    n = np.sqrt(fx * fx + fy * fy + tiny)
    ahead = (lx - x0) * (fx / n) + (ly - y0) * (fy / n)
    ahead = ahead if ahead > zero else zero
    progress = zero
    for t in range(T):
        v = v0 + dv[t]
        progress += (v if v > zero else zero) * tick
        u = (ahead + progress) / spacing
        k = min(max(int(np.floor(u)), 0), P - 2)
        f = u - np.float32(k)
        ax = path[k, 0] - ox
        ay = path[k, 1] - oy
        gx = (path[k + 1, 0] - ox) - ax
        gy = (path[k + 1, 1] - oy) - ay
        g = np.sqrt(gx * gx + gy * gy + tiny)
        off = lateral + dlat[t]
        out[t, 0] = ax + f * gx + off * (-gy / g)
        out[t, 1] = ay + f * gy + off * (gx / g)
    return True


@njit(cache=True, nogil=True, error_model="numpy", fastmath=False)
def road_mode_paths(last, prev, paths, lateral, dv, dlat, spacing, tick):
    """Each road-head mode's positions in one pass: the live twin of
    :func:`sfem_sumo.nets.road_head.mode_paths` (same float32 operations, one agent and
    continuation at a time instead of a dozen (A, C, T) tensor passes).

    Args:
        last, prev: (A, 2) float32 the last two observed positions.
        paths: (A, C, P, 2) float32 continuation polylines, ``spacing`` metres apart (NaN rows:
            absent continuations, whose modes come out NaN).
        lateral: (A, C) float32 offsets from each path's start; dv, dlat: (A, C, T) float32
            the head's speed changes (m/s) and lateral changes (m).
        spacing, tick: the path spacing (m) and the tick (s).

    Returns:
        (A, C, T, 2) float32 positions.
    """
    A, C = paths.shape[0], paths.shape[1]
    T = dv.shape[2]
    out = np.empty((A, C, T, 2), dtype=np.float32)
    tiny, zero = np.float32(1e-12), np.float32(0.0)
    sp, dt = np.float32(spacing), np.float32(tick)
    for i in range(A):
        sx = last[i, 0] - prev[i, 0]
        sy = last[i, 1] - prev[i, 1]
        v0 = np.sqrt(sx * sx + sy * sy + tiny) / dt
        for c in range(C):
            if not _continuation_path(paths[i, c], zero, zero, last[i, 0], last[i, 1], v0, lateral[i, c], dv[i, c],
                                      dlat[i, c], sp, dt, out[i, c]):
                out[i, c] = np.nan
    return out


@njit(cache=True, nogil=True, error_model="numpy", fastmath=False)
def road_live_outputs(on, origin, prev, paths, lateral, dv, dlat, extra, prob, spacing, tick, base_mean, samples):
    """The road head's live output in one pass: each continuation's mode path (the operations of
    :func:`road_mode_paths`, on the paths made relative to each agent's last position in float32
    as :func:`sfem_sumo.nets.road_head.predict_modes` does), the most likely mode as the mean,
    the mixture mean, and every sample moved from the graph network's mean onto the mode it draws
    (stratified over the mode probabilities as :func:`~sfem_sumo.nets.road_head.mode_of_samples`),
    without building the (A, M, T, 2) array of every mode.

    Args:
        on: (n,) int64 the rows (of the tick's A agents) the head predicts.
        origin: (n, 2) float64 their last observed positions (the frame of the float32 maths).
        prev: (n, 2) float32 their previous positions relative to ``origin``.
        paths: (n, C, P, 2) float32 continuation polylines in world coordinates (NaN: absent).
        lateral: (n, C) float32; dv, dlat: (n, C, T) float32 the head's outputs.
        extra: (n, E, T, 2) float32 the stay and prior modes' paths relative to ``origin`` (E may be 0).
        prob: (n, C + E) float64 mode probabilities (0 for absent continuations).
        spacing, tick: the path spacing (m) and the tick (s).
        base_mean: (A, T, 2) float64 the graph network's mean paths.
        samples: (K, A, T, 2) float32 the graph network's samples, moved in place.

    Returns:
        mean and mixture mean, (A, T, 2) float64 each: ``base_mean`` where the head does not predict.
    """
    n, C = paths.shape[0], paths.shape[1]
    T, E, K = dv.shape[2], extra.shape[1], samples.shape[0]
    M = C + E
    mean = base_mean.copy()
    mixture = base_mean.copy()
    tiny, zero = np.float32(1e-12), np.float32(0.0)
    sp, dt = np.float32(spacing), np.float32(tick)
    modes = np.empty((M, T, 2), dtype=np.float64)
    rel = np.empty((T, 2), dtype=np.float32)
    cum = np.empty(M, dtype=np.float64)
    for i in range(n):
        a = on[i]
        ox, oy = np.float32(origin[i, 0]), np.float32(origin[i, 1])
        v0 = np.sqrt(prev[i, 0] * prev[i, 0] + prev[i, 1] * prev[i, 1] + tiny) / dt  # the last position is 0
        for c in range(C):
            if not _continuation_path(paths[i, c], ox, oy, zero, zero, v0, lateral[i, c], dv[i, c], dlat[i, c], sp, dt, rel):
                modes[c] = np.nan
                continue
            for t in range(T):
                modes[c, t, 0] = np.float64(rel[t, 0]) + origin[i, 0]
                modes[c, t, 1] = np.float64(rel[t, 1]) + origin[i, 1]
        for e in range(E):
            for t in range(T):
                modes[C + e, t, 0] = np.float64(extra[i, e, t, 0]) + origin[i, 0]
                modes[C + e, t, 1] = np.float64(extra[i, e, t, 1]) + origin[i, 1]
        best, total = 0, 0.0
        for m in range(M):
            if prob[i, m] > prob[i, best]:
                best = m
            total += prob[i, m]
            cum[m] = total
        for t in range(T):
            for d in range(2):
                mean[a, t, d] = modes[best, t, d]
                acc = 0.0
                for m in range(M):
                    if prob[i, m] > 0.0:  # absent modes (NaN paths) have probability 0
                        acc += prob[i, m] * modes[m, t, d]
                mixture[a, t, d] = acc
        for j in range(K):
            q = (j + 0.5) / K
            m = 0
            for mm in range(M):
                if q > cum[mm]:
                    m += 1
            m = min(m, M - 1)
            for t in range(T):
                for d in range(2):
                    samples[j, a, t, d] += np.float32(modes[m, t, d] - base_mean[a, t, d])
    return mean, mixture


@njit(cache=True, nogil=True, error_model="numpy", fastmath=False)
def lane_cv_paths(last, prev, path_count, paths, pred_len, spacing):
    """The lane-following constant velocity in one pass: the live twin of
    :func:`sfem_sumo.road_baselines.lane_following_cv` (the same float64 operations, one agent
    at a time).

    Args:
        last, prev: (A, 2) float64 the last two observed positions.
        path_count: (A,) continuations known (0: constant velocity).
        paths: (A, C, P, 2) float32 continuation polylines (continuation 0 is followed).
        pred_len: T; spacing: the polylines' point spacing (m).

    Returns:
        (A, T, 2) float64 positions.
    """
    A, P = last.shape[0], paths.shape[2]
    out = np.empty((A, pred_len, 2), dtype=np.float64)
    for i in range(A):
        sx = last[i, 0] - prev[i, 0]
        sy = last[i, 1] - prev[i, 1]
        if path_count[i] <= 0:
            for t in range(pred_len):
                out[i, t, 0] = last[i, 0] + (t + 1.0) * sx
                out[i, t, 1] = last[i, 1] + (t + 1.0) * sy
            continue
        x0 = np.float64(paths[i, 0, 0, 0])
        y0 = np.float64(paths[i, 0, 0, 1])
        gx = np.float64(paths[i, 0, 1, 0]) - x0
        gy = np.float64(paths[i, 0, 1, 1]) - y0
        g = np.hypot(gx, gy)
        tx, ty = (gx / g, gy / g) if g > 1e-9 else (0.0, 0.0)
        ox = last[i, 0] - x0
        oy = last[i, 1] - y0
        lateral = ox * -ty + oy * tx
        ahead = max(ox * tx + oy * ty, 0.0)
        speed = np.hypot(sx, sy)
        for t in range(pred_len):
            u = max(ahead + speed * (t + 1.0), 0.0) / spacing
            k = min(int(np.floor(u)), P - 2)
            f = u - k
            ax = np.float64(paths[i, 0, k, 0])
            ay = np.float64(paths[i, 0, k, 1])
            gx = np.float64(paths[i, 0, k + 1, 0]) - ax
            gy = np.float64(paths[i, 0, k + 1, 1]) - ay
            g = np.hypot(gx, gy)
            tx, ty = (gx / g, gy / g) if g > 1e-9 else (0.0, 0.0)
            out[i, t, 0] = ax + f * gx + lateral * -ty
            out[i, t, 1] = ay + f * gy + lateral * tx
    return out


@njit(cache=True, nogil=True, error_model="numpy", fastmath=False)
def kinematic_prior_paths(obs, class_id, mean_steps, accel_damping, accel_lag, pred_len):
    """The class-aware kinematic prior as paths in one pass: the live twin of
    :func:`sfem_sumo.road_baselines.kinematic_prior_path` (the steps of
    :func:`sfem_sumo.nets.layers.kinematic_prior` from the observed positions, cumulated from the
    last one; float64).

    Args:
        obs: (A, T_obs, 2) float64 observed positions; class_id: (A,) int64.
        mean_steps: (classes,) int64 displacements averaged for the velocity; accel_damping:
            (classes,) float64; accel_lag: steps between the two speeds of the acceleration.
        pred_len: T.

    Returns:
        (A, T, 2) float64 positions.
    """
    A, H = obs.shape[0], obs.shape[1]
    out = np.empty((A, pred_len, 2), dtype=np.float64)
    tiny = np.finfo(np.float64).tiny
    for i in range(A):
        c = class_id[i]
        m = mean_steps[c]
        vx, vy = 0.0, 0.0
        for j in range(m):  # the last m displacements, the latest first (the first one is 0)
            t = H - 1 - j
            if t >= 1:
                vx += obs[i, t, 0] - obs[i, t - 1, 0]
                vy += obs[i, t, 1] - obs[i, t - 1, 1]
        vx /= m
        vy /= m
        speed = np.sqrt(vx * vx + vy * vy)
        hx, hy = vx / max(speed, tiny), vy / max(speed, tiny)
        lx = obs[i, H - 1, 0] - obs[i, H - 2, 0]
        ly = obs[i, H - 1, 1] - obs[i, H - 2, 1]
        t0 = H - 1 - accel_lag
        ex = obs[i, t0, 0] - obs[i, t0 - 1, 0] if t0 >= 1 else 0.0
        ey = obs[i, t0, 1] - obs[i, t0 - 1, 1] if t0 >= 1 else 0.0
        accel = (np.sqrt(lx * lx + ly * ly) - np.sqrt(ex * ex + ey * ey)) / accel_lag
        x, y = obs[i, H - 1, 0], obs[i, H - 1, 1]
        for t in range(pred_len):
            s = max(speed + (accel_damping[c] * accel) * (t + 1.0), 0.0)
            x += s * hx
            y += s * hy
            out[i, t, 0] = x
            out[i, t, 1] = y
    return out


@njit(cache=True, nogil=True, error_model="numpy", fastmath=False)
def _wrap_angle(a):
    return (a + np.pi) % (2.0 * np.pi) - np.pi


@njit(cache=True, nogil=True, error_model="numpy", fastmath=False)
def road_features(obs, class_id, speed_limit, stop_distance, in_junction, path_count, paths, path_turn,
                  signal_state, signal_switch_s, blinkers, leader_gap, leader_speed, stop_ahead,
                  heading_idx, starts, n_features, n_codes, tick):
    """The road head's features in one pass: the live twin of
    :func:`sfem_sumo.nets.road_head.road_features` (its numpy code is the reference; the same
    float64 arithmetic per agent and continuation, stored as float32).

    Args:
        obs: (A, 8, 2) float64 observed positions; class_id: (A,) int64; the rest the
            :class:`~sfem_sumo.sim.road.RoadContext` fields of the same names (``stop_ahead``:
            ``stop_ahead_m``).
        heading_idx: (H,) int64 path points at which the heading change enters the features.
        starts: (13,) int64 the first column of each group of ``FEATURE_LAYOUT``, in its order.
        n_features, n_codes: the feature count and the signal one-hot's width; tick: seconds.

    Returns:
        feats (A, C, F) float32 (zero for absent continuations), valid (A, C) bool, lateral
        (A, C) float64.
    """
    A, C = paths.shape[0], paths.shape[1]
    H = heading_idx.shape[0]
    n_obs = obs.shape[1]
    feats = np.zeros((A, C, n_features), dtype=np.float32)
    valid = np.zeros((A, C), dtype=np.bool_)
    lateral = np.zeros((A, C), dtype=np.float64)
    speeds = np.empty(n_obs - 1, dtype=np.float64)
    for i in range(A):
        for j in range(n_obs - 1):
            speeds[j] = np.hypot(obs[i, j + 1, 0] - obs[i, j, 0], obs[i, j + 1, 1] - obs[i, j, 1]) / tick
        lx, ly = obs[i, n_obs - 1, 0], obs[i, n_obs - 1, 1]
        hx = (obs[i, n_obs - 1, 0] - obs[i, n_obs - 2, 0]) + (obs[i, n_obs - 2, 0] - obs[i, n_obs - 3, 0])
        hy = (obs[i, n_obs - 1, 1] - obs[i, n_obs - 2, 1]) + (obs[i, n_obs - 2, 1] - obs[i, n_obs - 3, 1])
        heading = np.arctan2(hy, hx)  # direction of motion over the last two steps
        moving = (speeds[n_obs - 3] + speeds[n_obs - 2]) / 2.0 > 0.5
        limit = np.float64(speed_limit[i])
        limit = 0.0 if np.isnan(limit) else limit
        to_stop = np.float64(stop_distance[i])
        to_stop = min(max(100.0 if np.isnan(to_stop) else to_stop, 0.0), 100.0)
        bl = np.int64(blinkers[i])
        left, right, brake = (bl & 2) > 0, (bl & 1) > 0, (bl & 8) > 0
        gap = np.float64(leader_gap[i])
        has_leader = np.isfinite(gap)
        gap = min(max(100.0 if np.isnan(gap) else gap, 0.0), 100.0)
        lead_v = np.float64(leader_speed[i])
        lead_v = 0.0 if np.isnan(lead_v) else lead_v
        stop = np.float64(stop_ahead[i])
        near_stop = np.isfinite(stop) and stop <= 100.0
        count = np.int64(path_count[i])
        for c in range(min(count, C)):
            valid[i, c] = True
            row = feats[i, c]
            at = starts[0]
            for j in range(n_obs - 1):
                row[at + j] = speeds[j] / 10.0
            row[starts[1] + class_id[i]] = 1.0
            at = starts[2]
            row[at], row[at + 1], row[at + 2] = limit / 10.0, to_stop / 50.0, 1.0 if in_junction[i] else 0.0
            sx = np.float64(paths[i, c, 0, 0]) - lx
            sy = np.float64(paths[i, c, 0, 1]) - ly
            tx = np.float64(paths[i, c, 1, 0]) - lx - sx
            ty = np.float64(paths[i, c, 1, 1]) - ly - sy
            n = max(np.hypot(tx, ty), 1e-9)
            tx, ty = tx / n, ty / n
            lat = -sx * -ty - sy * tx
            lateral[i, c] = lat
            ang0 = np.arctan2(ty, tx)
            rel = _wrap_angle(heading - ang0) if moving else 0.0
            at = starts[3]
            row[at], row[at + 1], row[at + 2] = min(max(lat, -5.0), 5.0) / 2.0, np.sin(rel), np.cos(rel)
            at = starts[4]
            for h in range(H):
                k = heading_idx[h]
                ax = np.float64(paths[i, c, k, 0]) - lx
                ay = np.float64(paths[i, c, k, 1]) - ly
                bx = np.float64(paths[i, c, k + 1, 0]) - lx
                by = np.float64(paths[i, c, k + 1, 1]) - ly
                row[at + h] = _wrap_angle(np.arctan2(by - ay, bx - ax) - ang0)
            row[starts[5]] = count / C
            row[starts[6] + c] = 1.0
            code = min(max(np.int64(signal_state[i, c]) + 1, 0), n_codes - 1)
            row[starts[7] + code] = 1.0
            sw = np.float64(signal_switch_s[i, c])
            sw = -1.0 if np.isnan(sw) else min(max(sw, 0.0), 60.0)
            row[starts[8]], row[starts[8] + 1] = sw / 30.0, 1.0 if sw >= 0 else 0.0
            at = starts[9]
            row[at], row[at + 1], row[at + 2] = 1.0 if left else 0.0, 1.0 if right else 0.0, 1.0 if brake else 0.0
            turn = np.float64(path_turn[i, c])
            turn = 0.0 if np.isnan(turn) else turn
            agree = (left and turn > 0.3) or (right and turn < -0.3)
            disagree = (left and turn < -0.3) or (right and turn > 0.3) or ((left or right) and abs(turn) <= 0.3)
            row[starts[10]], row[starts[10] + 1] = 1.0 if agree else 0.0, 1.0 if disagree else 0.0
            at = starts[11]
            row[at], row[at + 1], row[at + 2] = 1.0 if has_leader else 0.0, gap / 50.0, lead_v / 10.0
            row[at + 3] = (speeds[n_obs - 2] - lead_v) / 10.0 if has_leader else 0.0
            at = starts[12]
            row[at], row[at + 1] = 1.0 if near_stop else 0.0, (stop if near_stop else 100.0) / 50.0
    return feats, valid, lateral
