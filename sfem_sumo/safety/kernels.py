"""The conflict detector's per-pair work as compiled loops (numba).

:func:`sfem_sumo.safety.conflicts.detect` in numpy builds (…, P, S, S) segment grids and a dozen
(…, P, S) temporaries per chunk of pairs. The loops here walk each (sample) pair once, with the
same arithmetic in the same dtypes as the numpy version (float32 paths: float32 differences,
products and square roots; the angle and distance thresholds compared in float64, as numpy
promotes them), so the two agree exactly (``tests/test_safety_conflicts.py``):

- :func:`detect_pairs` - M pairs of paths given as two (M, S, 2) arrays (:func:`~sfem_sumo.safety.conflicts.detect`);
- :func:`indexed_pairs` - pairs ``(i, j)`` of the rows of one (N, S, 2) array of paths, with the
  reach bound's pruning (the truth of :func:`~sfem_sumo.safety.conflicts.truth_conflicts`);
- :func:`sample_probabilities` - the K samples of every candidate pair of a tick, counted into
  probabilities in one pass (:func:`~sfem_sumo.safety.conflicts.pair_probabilities`), without
  (K, P) gathers, and looking only for the crossings that can still be a PET conflict;
- :func:`path_flags`, :func:`path_jumps` and :func:`path_extents` - per path, once: whether each
  segment moves and can cross (and how far from straight the path is), its position jumps, its
  bounding box; :func:`sample_paths` the paths of K samples with their boxes.

All three run their pairs through one loop, :func:`_scan` (one call per kernel: a call per pair
costs more than a pair's work). It skips work that cannot change a result: square roots of
separations that cannot be close (a bound 0.1 % above the thresholds; the least separation is
the root of the least square, the root being monotonic), segments that do not move or jump
(they cross nothing), segments outside the other path's box, and segment pairs ``(s, t)`` whose
passages lie as far apart as the smallest gap found so far or more (at least ``|s - t| - 1``
steps).
"""

from __future__ import annotations

import numpy as np
from numba import njit

MOVES, CROSSES = 1, 2  # bits of path_flags


@njit(cache=True, nogil=True, fastmath=False)
def path_flags(paths, jumps, moving, least2, rows):
    """Per segment s (steps s..s+1) of N paths (N, S, 2): ``flags`` (N, S-1) uint8 with bit
    :data:`MOVES` (its squared length is above ``least2``) and bit :data:`CROSSES` (its length,
    in the paths' dtype, is above ``moving`` and it is no position jump: it can cross a segment);
    ``any_cross`` (N,) bool; ``heading`` (N, 4) float64: the unit vector from the path's first to
    its last point and the sine and cosine of the largest angle between its line and the line of
    a segment that can cross (90 degrees when the path has no length). ``jumps`` (N, S-1) bool,
    or (0, 0): none. ``rows`` (N,) bool: the paths to do (the others stay zero), or (0,): all."""
    N, S = paths.shape[0], paths.shape[1]
    n = max(S - 1, 0)
    has_jumps = jumps.shape[0] > 0
    flags = np.zeros((N, n), dtype=np.uint8)
    any_cross = np.zeros(N, dtype=np.bool_)
    heading = np.zeros((N, 4))
    every = rows.shape[0] == 0
    for m in range(N):
        if not (every or rows[m]):
            continue
        ex = np.float64(paths[m, n, 0]) - np.float64(paths[m, 0, 0])
        ey = np.float64(paths[m, n, 1]) - np.float64(paths[m, 0, 1])
        chord = np.sqrt(ex * ex + ey * ey)
        ok = chord > 1e-6
        if ok:
            ex, ey = ex / chord, ey / chord
        dev2 = 0.0  # the largest squared sine of the angle between the chord and a segment that can cross
        cross_any = False
        for s in range(n):
            vx = paths[m, s + 1, 0] - paths[m, s, 0]
            vy = paths[m, s + 1, 1] - paths[m, s, 1]
            l2 = vx * vx + vy * vy
            c = np.sqrt(l2) > moving and not (has_jumps and jumps[m, s])
            flags[m, s] = (MOVES if l2 > least2 else 0) | (CROSSES if c else 0)
            cross_any |= c
            wx, wy = np.float64(vx), np.float64(vy)
            cross = ex * wy - ey * wx
            dev2 = max(dev2, cross * cross / (wx * wx + wy * wy) if c else 0.0)
        any_cross[m] = cross_any
        dev = min(np.sqrt(dev2), 1.0) if ok else 1.0
        heading[m, 0], heading[m, 1], heading[m, 2], heading[m, 3] = ex, ey, dev, np.sqrt(1.0 - dev * dev)
    return flags, any_cross, heading


@njit(cache=True, nogil=True, fastmath=False)
def _parallel(heading, a, b, sin_beta, cos_beta):
    """Every segment of path a is closer than the angle beta to parallel with every segment of
    path b (lines: opposite directions are parallel), from their :func:`path_flags` headings:
    the angle between their chords plus the two largest deviations from them (the angle between
    lines is a metric) stays below beta."""
    sin_phi = abs(heading[a, 0] * heading[b, 1] - heading[a, 1] * heading[b, 0])  # the chords' angle, <= 90 degrees
    sa, ca, sb, cb = heading[a, 2], heading[a, 3], heading[b, 2], heading[b, 3]
    cos_dev = ca * cb - sa * sb  # the two deviations together
    if cos_dev <= 0:
        return False
    sin_dev = sa * cb + ca * sb
    sin_rest = sin_beta * cos_dev - cos_beta * sin_dev  # sin(beta - deviations)
    return sin_rest > 0 and sin_phi < sin_rest


@njit(cache=True, nogil=True, fastmath=False)
def _scan(X, flags, any_cross, heading, lo, hi, ra, rb, kind, dist_thr, severe_thr, vv_kind, ped_kind,
          sin_angle, sin2_angle, gap_bound):
    """Separations and crossings of the M pairs of paths ``X[ra[m]]``, ``X[rb[m]]``.

    ``X`` (N, S, 2) paths; ``flags``, ``any_cross``, ``heading``: their :func:`path_flags`; ``lo``, ``hi``
    (N, 2): their boxes; ``ra``, ``rb``, ``kind`` (M,). ``gap_bound``: crossings whose passages
    lie ``gap_bound`` steps apart or more are not looked for (``inf``: all; the smallest gap
    is the PET).

    Returns (M,) each: ``min_sep`` the least counted separation (``inf`` when none),
    ``first_close`` the first close step (``inf`` when none), ``best_gap`` the smallest passage
    gap over the crossings in steps (``inf`` without one), ``later`` the later passage there
    (NaN without one), ``ongoing`` bool.
    """
    M, S = ra.shape[0], X.shape[1]
    n = S - 1
    min_sep_out = np.full(M, np.inf)
    first_out = np.full(M, np.inf)
    gap_out = np.full(M, np.inf)
    later_out = np.full(M, np.nan)
    ongoing_out = np.zeros(M, dtype=np.bool_)
    cand_a = np.empty(max(n, 0), dtype=np.int64)
    cand_b = np.empty(max(n, 0), dtype=np.int64)
    # paths whose segments are all within 29 degrees of parallel cross nowhere at 30 degrees or more: a
    # margin of 1 degree over the float32 rounding of the crossing test (|den| >= sin_angle·la·lb)
    beta = np.arcsin(min(sin_angle, 1.0)) - np.pi / 180
    sin_beta, cos_beta = np.sin(beta), np.cos(beta)
    for m in range(M):
        a, b, k = ra[m], rb[m], kind[m]
        d_thr, s_thr = dist_thr[k], severe_thr[k]
        near = max(d_thr, s_thr) * 1.001
        near2 = near * near  # float64: a squared separation at or above it is neither close nor severe
        vv = k == vv_kind
        ped = k == ped_kind
        dx = X[a, 0, 0] - X[b, 0, 0]
        dy = X[a, 0, 1] - X[b, 0, 1]
        ongoing_out[m] = np.sqrt(dx * dx + dy * dy) < d_thr
        # separations where the vehicle (vehicle-vehicle: either) moves; the first close step
        min_d2 = np.inf
        for t in range(n):
            ma = (flags[a, t] & MOVES) != 0
            mb = (flags[b, t] & MOVES) != 0
            if not (ma or (vv and mb)):
                continue
            s = t + 1
            dx = X[a, s, 0] - X[b, s, 0]
            dy = X[a, s, 1] - X[b, s, 1]
            d2 = dx * dx + dy * dy
            if d2 < min_d2:
                min_d2 = d2
                min_sep_out[m] = np.sqrt(d2)
            if first_out[m] == np.inf and d2 < near2:
                sep = np.sqrt(d2)
                along = False
                if ped and ma and mb:
                    ax, ay = X[a, s, 0] - X[a, t, 0], X[a, s, 1] - X[a, t, 1]
                    bx, by = X[b, s, 0] - X[b, t, 0], X[b, s, 1] - X[b, t, 1]
                    cross = ax * by - ay * bx
                    along = cross * cross < sin2_angle * (ax * ax + ay * ay) * (bx * bx + by * by)
                near_sep = np.inf if along else sep
                if near_sep < d_thr or sep < s_thr:
                    first_out[m] = float(s)
        # crossings: the smallest passage gap over segment pairs (first in (s, t) order on ties)
        if not (any_cross[a] and any_cross[b] and lo[a, 0] <= hi[b, 0] and lo[b, 0] <= hi[a, 0]
                and lo[a, 1] <= hi[b, 1] and lo[b, 1] <= hi[a, 1]) or _parallel(heading, a, b, sin_beta, cos_beta):
            continue
        # the segments of each that can cross and meet the other path's box, in order
        axlo, axhi, aylo, ayhi = lo[a, 0], hi[a, 0], lo[a, 1], hi[a, 1]
        bxlo, bxhi, bylo, byhi = lo[b, 0], hi[b, 0], lo[b, 1], hi[b, 1]
        nb = 0
        for t in range(n):
            if flags[b, t] & CROSSES:
                x0, x1, y0, y1 = X[b, t, 0], X[b, t + 1, 0], X[b, t, 1], X[b, t + 1, 1]
                if min(x0, x1) <= axhi and axlo <= max(x0, x1) and min(y0, y1) <= ayhi and aylo <= max(y0, y1):
                    cand_b[nb] = t
                    nb += 1
        if nb == 0:
            continue
        best_gap = gap_bound
        later = np.nan
        found = False
        for s in range(n):
            if not flags[a, s] & CROSSES:
                continue
            a0x, a0y, a1x, a1y = X[a, s, 0], X[a, s, 1], X[a, s + 1, 0], X[a, s + 1, 1]
            alox, ahix = min(a0x, a1x), max(a0x, a1x)
            aloy, ahiy = min(a0y, a1y), max(a0y, a1y)
            if not (alox <= bxhi and bxlo <= ahix and aloy <= byhi and bylo <= ahiy):
                continue
            vax, vay = a1x - a0x, a1y - a0y
            la = np.sqrt(vax * vax + vay * vay)
            for q in range(nb):
                t = cand_b[q]
                if abs(s - t) - 1 >= best_gap:  # its gap is at least |s - t| - 1 steps: no better
                    continue
                b0x, b0y, b1x, b1y = X[b, t, 0], X[b, t, 1], X[b, t + 1, 0], X[b, t + 1, 1]
                if not (alox <= max(b0x, b1x) and min(b0x, b1x) <= ahix
                        and aloy <= max(b0y, b1y) and min(b0y, b1y) <= ahiy):
                    continue
                vbx, vby = b1x - b0x, b1y - b0y
                rx, ry = b0x - a0x, b0y - a0y
                lb = np.sqrt(vbx * vbx + vby * vby)
                den = vax * vby - vay * vbx
                norm = la * lb
                if not (abs(den) >= sin_angle * norm and norm > 0):
                    continue
                u = (rx * vby - ry * vbx) / den
                w = (rx * vay - ry * vax) / den
                if u >= 0 and u <= 1 and w >= 0 and w <= 1:
                    pass_i = s + u
                    pass_j = t + w
                    gap = abs(pass_i - pass_j)
                    if gap < best_gap:
                        best_gap = gap
                        later = max(pass_i, pass_j)
                        found = True
        if found:
            gap_out[m] = best_gap
            later_out[m] = later
    return min_sep_out, first_out, gap_out, later_out, ongoing_out


@njit(cache=True, nogil=True, fastmath=False)
def _outcome(min_sep, first_close, best_gap, later, s_thr, dt, pet_limit, severe_pet):
    """(conflict, severe, onset in steps) of one pair from its :func:`_scan` results."""
    pet_conflict = np.isfinite(best_gap) and best_gap * dt < pet_limit and later > 0
    conflict = first_close != np.inf or pet_conflict
    severe = min_sep < s_thr or (pet_conflict and best_gap * dt < severe_pet)
    onset = first_close
    if pet_conflict and later < onset:
        onset = later
    return conflict, severe, onset


@njit(cache=True, nogil=True, fastmath=False)
def indexed_pairs(paths, i, j, kind, jumps, lo, hi, margin, dist_thr, severe_thr, vv_kind, ped_kind,
                  moving, least2, sin_angle, sin2_angle, dt, pet_limit, severe_pet):
    """Conflicts of the pairs ``(i[p], j[p])`` of rows of ``paths`` (N, S, 2).

    ``jumps`` (N, S-1) bool per row, or (0, 0): none; ``lo``, ``hi`` (N, 2) the rows' boxes: a
    pair whose boxes, grown by ``margin`` (in the paths' dtype), do not overlap has no conflict,
    no severe one and no crossing (only its separations count). The other arguments and the
    results are those of :func:`detect_pairs`, for P pairs.
    """
    P = i.shape[0]
    flags, any_cross, heading = path_flags(paths, jumps, moving, least2, np.zeros(0, dtype=np.bool_))
    min_sep, first_close, best_gap, later, ongoing = _scan(
        paths, flags, any_cross, heading, lo, hi, i, j, kind, dist_thr, severe_thr, vv_kind, ped_kind, sin_angle, sin2_angle, np.inf)
    conflict = np.zeros(P, dtype=np.bool_)
    severe = np.zeros(P, dtype=np.bool_)
    ttc = np.full(P, np.nan)
    pet = np.full(P, np.nan)
    for p in range(P):
        a, b = i[p], j[p]
        if not (lo[a, 0] <= hi[b, 0] + margin and lo[b, 0] <= hi[a, 0] + margin
                and lo[a, 1] <= hi[b, 1] + margin and lo[b, 1] <= hi[a, 1] + margin):
            continue
        c, sv, onset = _outcome(min_sep[p], first_close[p], best_gap[p], later[p], severe_thr[kind[p]], dt,
                                pet_limit, severe_pet)
        if np.isfinite(best_gap[p]):
            pet[p] = best_gap[p] * dt
        conflict[p] = c
        severe[p] = sv
        if c:
            ttc[p] = onset * dt
    return conflict, severe, ttc, min_sep, pet, ongoing


@njit(cache=True, nogil=True, fastmath=False)
def detect_pairs(pi, pj, kind, jumps_i, jumps_j, dist_thr, severe_thr, vv_kind, ped_kind,
                 moving, least2, sin_angle, sin2_angle, dt, pet_limit, severe_pet):
    """Conflicts of M pairs of paths; the definitions of :func:`~sfem_sumo.safety.conflicts.detect`.

    Args:
        pi, pj: (M, S, 2) paths, step 0 first (float32 or float64).
        kind: (M,) int64 pair kinds; vv_kind, ped_kind: the vehicle-vehicle and
            vehicle-pedestrian kind ids.
        jumps_i, jumps_j: (M, S-1) bool position jumps, or (0, 0) arrays for none.
        dist_thr, severe_thr: (kinds,) float64 conflict and severe distances.
        moving, least2: a step's least length to count as moving, and its square, in the
            paths' dtype; sin_angle, sin2_angle: float64 sine of the least crossing angle and
            its square; dt, pet_limit, severe_pet: seconds.

    Returns:
        conflict, severe (M,) bool; ttc, min_sep, pet (M,) float64; ongoing (M,) bool.
    """
    M = pi.shape[0]
    paths = np.concatenate((pi, pj))  # (2M, S, 2): pair m is rows m and M + m
    jumps = np.concatenate((jumps_i, jumps_j)) if jumps_i.shape[0] > 0 else jumps_i
    lo, hi = path_extents(paths)
    i = np.arange(M)
    return indexed_pairs(paths, i, i + M, kind, jumps, lo, hi, np.inf, dist_thr, severe_thr, vv_kind, ped_kind,
                         moving, least2, sin_angle, sin2_angle, dt, pet_limit, severe_pet)


@njit(cache=True, nogil=True, fastmath=False)
def sample_probabilities(paths, jumps, lo, hi, K, i, j, kind, margin, dist_thr, severe_thr, vv_kind, ped_kind,
                         moving, least2, sin_angle, sin2_angle, dt, pet_limit, severe_pet):
    """Conflict probabilities of pairs ``(i[p], j[p])`` of A agents over K >= 1 sampled paths each.

    ``paths`` (A·K, S, 2): sample k of agent a in row ``a·K + k`` (a pair's samples lie side by
    side in memory); ``jumps`` (A·K, S-1) and ``lo``, ``hi`` (A·K, 2) per row as in :func:`indexed_pairs`. A pair whose boxes over all
    samples, then a sample pair whose own boxes (grown by ``margin``) do not overlap has no
    conflict; crossings are looked for only up to passage gaps that can still be a PET
    conflict (``pet_limit / dt + 1`` steps).

    Returns ``prob``, ``severe`` (P,): the shares of the K samples with a conflict and with a
    severe one; ``ttc`` (P,): the mean time to conflict over the conflicting samples (summed in
    sample order), NaN when none.
    """
    P = i.shape[0]
    A = paths.shape[0] // K
    # each agent's box over all samples: pairs apart over all of them are skipped at once
    ulo = np.empty((A, 2), dtype=lo.dtype)
    uhi = np.empty((A, 2), dtype=hi.dtype)
    for a in range(A):
        for c in range(2):
            low, high = lo[a * K, c], hi[a * K, c]
            for q in range(1, K):
                low = min(low, lo[a * K + q, c])
                high = max(high, hi[a * K + q, c])
            ulo[a, c], uhi[a, c] = low, high
    # the sample pairs left, pair by pair in sample order
    ra = np.empty(P * K, dtype=np.int64)
    rb = np.empty(P * K, dtype=np.int64)
    owner = np.empty(P * K, dtype=np.int64)
    C = 0
    for p in range(P):
        a, b = i[p], j[p]
        if not (ulo[a, 0] <= uhi[b, 0] + margin and ulo[b, 0] <= uhi[a, 0] + margin
                and ulo[a, 1] <= uhi[b, 1] + margin and ulo[b, 1] <= uhi[a, 1] + margin):
            continue
        for q in range(K):
            x, y = a * K + q, b * K + q
            if (lo[x, 0] <= hi[y, 0] + margin and lo[y, 0] <= hi[x, 0] + margin
                    and lo[x, 1] <= hi[y, 1] + margin and lo[y, 1] <= hi[x, 1] + margin):
                ra[C], rb[C], owner[C] = x, y, p
                C += 1
    ra, rb, owner = ra[:C], rb[:C], owner[:C]
    used = np.zeros(paths.shape[0], dtype=np.bool_)  # only the rows of sample pairs left need their segments
    used[ra] = True
    used[rb] = True
    flags, any_cross, heading = path_flags(paths, jumps, moving, least2, used)
    min_sep, first_close, best_gap, later, _ = _scan(
        paths, flags, any_cross, heading, lo, hi, ra, rb, kind[owner], dist_thr, severe_thr, vv_kind, ped_kind, sin_angle,
        sin2_angle, pet_limit / dt + 1.0)
    n_conflict = np.zeros(P)
    n_severe = np.zeros(P)
    t_sum = np.zeros(P)
    for c in range(C):
        p = owner[c]
        conflict, severe, onset = _outcome(min_sep[c], first_close[c], best_gap[c], later[c], severe_thr[kind[p]], dt,
                                           pet_limit, severe_pet)
        if conflict:
            n_conflict[p] += 1.0
            t_sum[p] += onset * dt
        if severe:
            n_severe[p] += 1.0
    ttc = np.full(P, np.nan)
    for p in range(P):
        if n_conflict[p] > 0:
            ttc[p] = t_sum[p] / max(n_conflict[p], 1.0)
    return n_conflict / K, n_severe / K, ttc


@njit(cache=True, nogil=True, fastmath=False)
def sample_paths(last, samples):
    """Paths from step 0 of K samples of A agents: ``last`` (A, 2) and ``samples`` (K, A, T, 2),
    of one dtype, -> ``paths`` (A·K, T+1, 2) (sample k of agent a in row ``a·K + k``) and their
    boxes' ``lo``, ``hi`` (A·K, 2), as :func:`path_extents` gives them."""
    K, A, T = samples.shape[0], samples.shape[1], samples.shape[2]
    paths = np.empty((K * A, T + 1, 2), dtype=samples.dtype)
    lo = np.empty((K * A, 2), dtype=samples.dtype)
    hi = np.empty((K * A, 2), dtype=samples.dtype)
    for k in range(K):  # reads in order; each row written whole
        for a in range(A):
            r = a * K + k
            for c in range(2):
                v = last[a, c]
                paths[r, 0, c] = v
                low, high = v, v
                for t in range(T):
                    v = samples[k, a, t, c]
                    paths[r, t + 1, c] = v
                    low = min(low, v)
                    high = max(high, v)
                lo[r, c] = low
                hi[r, c] = high
    return paths, lo, hi


@njit(cache=True, nogil=True, fastmath=False)
def path_jumps(paths, rough2, limit2, moving2):
    """(M, S, 2) paths -> (M, S-1) bool position jumps, the arithmetic of the numpy
    :func:`~sfem_sumo.safety.conflicts.position_jumps`: ``rough2``, ``limit2``, ``moving2`` are
    its squared bounds ``(limit - moving)²``, ``limit²``, ``moving²``, in the paths' dtype."""
    M, S = paths.shape[0], paths.shape[1]
    n = S - 1
    out = np.zeros((M, max(n, 0)), dtype=np.bool_)
    if n < 2:
        return out
    dx = np.empty(n, dtype=paths.dtype)
    dy = np.empty(n, dtype=paths.dtype)
    d2 = np.empty(n, dtype=paths.dtype)
    for m in range(M):
        for s in range(n):
            dx[s] = paths[m, s + 1, 0] - paths[m, s, 0]
            dy[s] = paths[m, s + 1, 1] - paths[m, s, 1]
        rough = False
        for s in range(n - 1):
            ax = dx[s + 1] - dx[s]
            ay = dy[s + 1] - dy[s]
            if ax * ax + ay * ay > rough2:
                rough = True
                break
        if not rough:
            continue
        for s in range(n):
            d2[s] = dx[s] * dx[s] + dy[s] * dy[s]
        for s in range(n):
            jump = d2[s] > limit2
            if jump and s > 0:  # against the previous step
                c = dx[s - 1] * dy[s] - dy[s - 1] * dx[s]
                c *= c
                jump = (d2[s - 1] <= moving2) or (c > limit2 * d2[s - 1])
            if jump and s < n - 1:  # against the next step
                c = dx[s] * dy[s + 1] - dy[s] * dx[s + 1]
                c *= c
                jump = (d2[s + 1] <= moving2) or (c > limit2 * d2[s + 1])
            out[m, s] = jump
    return out


@njit(cache=True, nogil=True, fastmath=False)
def path_extents(paths):
    """(M, S, 2) paths -> (M, 2) lower and (M, 2) upper corners of their bounding boxes."""
    M, S = paths.shape[0], paths.shape[1]
    lo = np.empty((M, 2), dtype=paths.dtype)
    hi = np.empty((M, 2), dtype=paths.dtype)
    for m in range(M):
        for c in range(2):
            a = paths[m, 0, c]
            b = a
            for s in range(1, S):
                v = paths[m, s, c]
                a = min(a, v)
                b = max(b, v)
            lo[m, c] = a
            hi[m, c] = b
    return lo, hi
