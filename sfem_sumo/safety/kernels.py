"""The conflict detector's per-pair work as one compiled loop (numba).

:func:`sfem_sumo.safety.conflicts.detect` in numpy builds (…, P, S, S) segment grids and a dozen
(…, P, S) temporaries per chunk of pairs; on Bologna's busiest ticks that was ~90 ms per tick
with K = 20 samples. :func:`detect_pairs` walks each (sample) pair once, with the same
arithmetic in the same dtypes as the numpy version (float32 paths: float32 differences, products
and square roots; the angle and distance thresholds compared in float64, as numpy promotes
them), so the two agree exactly (``tests/test_safety_conflicts.py``).
"""

from __future__ import annotations

import numpy as np
from numba import njit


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
    M, S = pi.shape[0], pi.shape[1]
    n = S - 1
    has_jumps = jumps_i.shape[0] > 0
    conflict = np.zeros(M, dtype=np.bool_)
    severe = np.zeros(M, dtype=np.bool_)
    ongoing = np.zeros(M, dtype=np.bool_)
    ttc = np.full(M, np.nan)
    min_sep_out = np.full(M, np.inf)
    pet_out = np.full(M, np.nan)
    for m in range(M):
        k = kind[m]
        d_thr, s_thr = dist_thr[k], severe_thr[k]
        dx = pi[m, 0, 0] - pj[m, 0, 0]
        dy = pi[m, 0, 1] - pj[m, 0, 1]
        ongoing[m] = np.sqrt(dx * dx + dy * dy) < d_thr
        # separations where the vehicle (vehicle-vehicle: either) moves; the first close step
        min_sep = np.inf
        first_close = np.inf
        for s in range(1, S):
            dx = pi[m, s, 0] - pj[m, s, 0]
            dy = pi[m, s, 1] - pj[m, s, 1]
            sep = np.sqrt(dx * dx + dy * dy)
            ax = pi[m, s, 0] - pi[m, s - 1, 0]
            ay = pi[m, s, 1] - pi[m, s - 1, 1]
            bx = pj[m, s, 0] - pj[m, s - 1, 0]
            by = pj[m, s, 1] - pj[m, s - 1, 1]
            li2 = ax * ax + ay * ay
            lj2 = bx * bx + by * by
            moves = li2 > least2
            if k == vv_kind and lj2 > least2:
                moves = True
            if not moves:
                sep = np.inf
            if sep < min_sep:
                min_sep = sep
            along = False
            if k == ped_kind and li2 > least2 and lj2 > least2:
                cross = ax * by - ay * bx
                along = cross * cross < sin2_angle * li2 * lj2
            near = np.inf if along else sep
            if first_close == np.inf and (near < d_thr or sep < s_thr):
                first_close = float(s)
        min_sep_out[m] = min_sep
        # crossings: the smallest passage gap over segment pairs (first in (s, t) order on ties)
        best_gap = np.inf
        later = np.nan
        # j's whole path box: a segment of i outside it meets none of j's segments (exact skip)
        bminx, bmaxx, bminy, bmaxy = pj[m, 0, 0], pj[m, 0, 0], pj[m, 0, 1], pj[m, 0, 1]
        for t in range(1, S):
            bminx, bmaxx = min(bminx, pj[m, t, 0]), max(bmaxx, pj[m, t, 0])
            bminy, bmaxy = min(bminy, pj[m, t, 1]), max(bmaxy, pj[m, t, 1])
        for s in range(n):
            a0x, a0y, a1x, a1y = pi[m, s, 0], pi[m, s, 1], pi[m, s + 1, 0], pi[m, s + 1, 1]
            alox, ahix = min(a0x, a1x), max(a0x, a1x)
            aloy, ahiy = min(a0y, a1y), max(a0y, a1y)
            if not (alox <= bmaxx and bminx <= ahix and aloy <= bmaxy and bminy <= ahiy):
                continue
            if has_jumps and jumps_i[m, s]:
                continue
            for t in range(n):
                b0x, b0y, b1x, b1y = pj[m, t, 0], pj[m, t, 1], pj[m, t + 1, 0], pj[m, t + 1, 1]
                if not (alox <= max(b0x, b1x) and min(b0x, b1x) <= ahix
                        and aloy <= max(b0y, b1y) and min(b0y, b1y) <= ahiy):
                    continue
                if has_jumps and jumps_j[m, t]:
                    continue
                vax, vay = a1x - a0x, a1y - a0y
                vbx, vby = b1x - b0x, b1y - b0y
                rx, ry = b0x - a0x, b0y - a0y
                la = np.sqrt(vax * vax + vay * vay)
                lb = np.sqrt(vbx * vbx + vby * vby)
                den = vax * vby - vay * vbx
                norm = la * lb
                if not (abs(den) >= sin_angle * norm and la > moving and lb > moving and norm > 0):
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
        has_cross = np.isfinite(best_gap)
        pet_conflict = False
        if has_cross:
            pet = best_gap * dt
            pet_out[m] = pet
            pet_conflict = pet < pet_limit and later > 0
        c = first_close != np.inf or pet_conflict
        conflict[m] = c
        severe[m] = min_sep < s_thr or (pet_conflict and best_gap * dt < severe_pet)
        if c:
            onset = first_close
            if pet_conflict and later < onset:
                onset = later
            ttc[m] = onset * dt
    return conflict, severe, ttc, min_sep_out, pet_out, ongoing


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
