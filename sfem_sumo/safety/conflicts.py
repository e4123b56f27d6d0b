"""Conflicts between pairs of road users over a 4.8 s horizon, vectorised over pairs and samples.

Definitions (documented with their reasons in ``docs/safety.md``), for a pair of paths ``p_i``,
``p_j`` given at steps 0..T (step 0: the current position; steps 1..T: the 0.4 s ticks ahead):

- **pair kinds**: vehicle (car, bus, cart) with pedestrian, vehicle with cyclist (bicycle,
  scooter), vehicle with vehicle. Pairs of vulnerable road users are not considered.
- **minimum separation** ``d_min``: the smallest distance between the two at the same step
  1..T, over the steps at which the vehicle moves (for vehicle-vehicle pairs: either vehicle;
  moving: at least ``moving_speed`` since the previous step). A standing vehicle threatens
  nobody: a pedestrian walking past a car that waits at a crossing is no conflict (``+inf``
  when the vehicle stands for the whole horizon). For vehicle-VRU pairs, agent ``i`` is the
  vehicle (:func:`candidate_pairs` orders them so). SUMO positions are a vehicle's
  front-bumper centre and a person's centre.
- **post-encroachment time** (PET): where the two paths cross (paths are straight between
  steps; a segment of one intersects a segment of the other, both moving, their directions at
  least ``min_crossing_angle`` apart so that following and oncoming traffic is no crossing), the
  time between the two passages of the crossing point, minimised over the crossings. A step in
  which an agent moves sideways faster than ``max_lateral_speed`` relative to its neighbouring
  steps is a **position jump**, not a movement (:func:`position_jumps`: SUMO's instantaneous
  lane changes move a vehicle 3.2 m sideways within one step, persons jump between walking
  areas); it crosses nothing.
- **conflict**: ``d_min < distance`` of the pair kind, or ``PET < pet`` (SUMO SSM's default PET
  threshold, 2 s). **Severe**: ``d_min < severe_distance`` or ``PET < severe_pet`` (1 s).
  For vehicle-pedestrian pairs the conflict distance (2 m) does not count at steps where the two
  move alongside (both moving, directions within ``min_crossing_angle_deg`` of parallel or
  opposite; :func:`alongside`): 2 m from a car's centreline is the pavement beside it; the
  severe distance (1 m) always counts. (Cyclists passed closer than 1.5 m stay conflicts.)
- **time to conflict**: the first step with a separation below ``distance``, or, for a crossing
  conflict, the time of the later passage of the crossing point, whichever is earlier.
- **ongoing**: the pair is closer than ``distance`` already at step 0; such pairs are reported
  but left out of warning scores (nothing is left to predict).

Everything is numpy on whole arrays: pairs come from the grid neighbour search
(:func:`sfem_sumo.partition.close_pairs`), samples and pairs are processed in chunks of arrays,
never one pair at a time.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from sfem_sumo.array_rows import ArrayRows
from sfem_sumo.classes import BIKER, BUS, CAR, CART, NUM_CLASSES, PEDESTRIAN, SKATER
from sfem_sumo.constants import TICK_SECONDS
from sfem_sumo.partition import close_pairs

#: Pair kinds, in id order.
KIND_NAMES: tuple[str, ...] = ("vehicle-pedestrian", "vehicle-cyclist", "vehicle-vehicle")
VEH_PED, VEH_CYC, VEH_VEH = range(len(KIND_NAMES))

_VEHICLE = np.zeros(NUM_CLASSES, dtype=bool)
_VEHICLE[[CAR, BUS, CART]] = True
_GROUP = np.full(NUM_CLASSES, -1, dtype=np.int64)  # VRU group: 0 pedestrian, 1 cyclist
_GROUP[PEDESTRIAN] = 0
_GROUP[[BIKER, SKATER]] = 1


@dataclass(frozen=True)
class ConflictConfig:
    """Thresholds of the conflict definitions (metres, seconds; per pair kind where a tuple).

    Tuples are indexed by pair kind (:data:`KIND_NAMES`).
    """

    dt: float = TICK_SECONDS  # seconds per step
    search_radius: float = 50.0  # pairs considered: closer than this now (SUMO SSM's default range)
    distance: tuple[float, float, float] = (2.0, 1.5, 2.0)  # conflict: d_min below this
    severe_distance: tuple[float, float, float] = (1.0, 0.75, 1.0)  # severe: d_min below this
    pet: float = 2.0  # conflict: PET below this (SSM default)
    severe_pet: float = 1.0  # severe: PET below this
    min_crossing_angle_deg: float = 30.0  # crossing directions differ by at least this
    moving_speed: float = 0.5  # m/s: slower agents do not "pass" a crossing point
    max_lateral_speed: float = 2.5  # m/s sideways within one step: faster is a position jump, which crosses nothing
    chunk_elements: int = 2_000_000  # float elements per temporary (K·P·(T+1)²) array

    def reach_margin(self) -> float:
        """The largest distance at which any definition can still fire (for pruning)."""
        return max(self.distance)


@dataclass(frozen=True)
class PairConflicts:
    """Per pair (and sample) results of :func:`detect`; leading axes ``(..., P)``.

    Attributes:
        conflict: bool, a conflict within the horizon (steps 1..T).
        severe: bool, a severe one.
        ttc: float, time to conflict in seconds (NaN without a conflict).
        min_sep: float, minimum separation over steps 1..T (metres).
        pet: float, smallest PET over crossings (NaN when the paths do not cross).
        ongoing: bool, closer than the conflict distance at step 0.
    """

    conflict: np.ndarray
    severe: np.ndarray
    ttc: np.ndarray
    min_sep: np.ndarray
    pet: np.ndarray
    ongoing: np.ndarray


def pair_kind(class_i: np.ndarray, class_j: np.ndarray) -> np.ndarray:
    """(P,) pair kind id (:data:`KIND_NAMES`) of class pairs, -1 for pairs not considered."""
    ci, cj = np.asarray(class_i, dtype=np.int64), np.asarray(class_j, dtype=np.int64)
    vi, vj = _VEHICLE[ci], _VEHICLE[cj]
    vru = np.where(vi, _GROUP[cj], _GROUP[ci])  # the other one's VRU group when one is a vehicle
    kind = np.where(vi & vj, VEH_VEH, np.where(vi ^ vj, vru, -1))
    return np.where((vi ^ vj) & (vru < 0), -1, kind).astype(np.int64)


def vehicle_side(class_i: np.ndarray, class_j: np.ndarray) -> np.ndarray:
    """(P,) 0 when agent i of the pair is the vehicle (or both are), 1 when j is."""
    return (~_VEHICLE[np.asarray(class_i, dtype=np.int64)]).astype(np.int64)


#: (NUM_CLASSES, NUM_CLASSES) :func:`pair_kind` of every pair of classes
_KIND_TABLE = pair_kind(*np.divmod(np.arange(NUM_CLASSES * NUM_CLASSES), NUM_CLASSES)).reshape(NUM_CLASSES, NUM_CLASSES)


def candidate_pairs(last_xy: np.ndarray, class_id: np.ndarray, cfg: ConflictConfig) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Pairs ``(i, j, kind)`` closer than ``cfg.search_radius`` now, of a considered kind.

    ``last_xy``: (A, 2) current positions; ``class_id``: (A,). Each unordered pair once, sorted
    by the lower index; ``i`` is the vehicle of a vehicle-VRU pair, else ``i < j``.
    """
    i, j = close_pairs(last_xy, cfg.search_radius)
    lo, hi = np.minimum(i, j), np.maximum(i, j)
    class_id = np.asarray(class_id, dtype=np.int64)
    kind = _KIND_TABLE[class_id[lo], class_id[hi]]  # pair_kind of every class pair, looked up
    keep = np.flatnonzero(kind >= 0)
    lo, hi, kind = lo[keep], hi[keep], kind[keep]
    order = np.argsort(lo * max(len(class_id), 1) + hi)  # by (lo, hi): each pair once, so the keys are unique
    lo, hi, kind = lo[order], hi[order], kind[order]
    swap = ~_VEHICLE[class_id[lo]]  # vehicle_side: the vehicle first
    return np.where(swap, hi, lo), np.where(swap, lo, hi), kind


def with_start(last_xy: np.ndarray, future: np.ndarray) -> np.ndarray:
    """Paths from step 0: ``last_xy`` (A, 2) and ``future`` (..., A, T, 2) -> (..., A, T+1, 2)."""
    start = np.broadcast_to(last_xy[..., None, :], future.shape[:-2] + (1, 2)).astype(future.dtype)
    return np.concatenate([start, future], axis=-2)


def extents(paths: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(..., S, 2) paths -> (..., 2) lower and (..., 2) upper corner of each path's bounding box.

    A running minimum over the S steps (compiled, :func:`sfem_sumo.safety.kernels.path_extents`,
    for contiguous float paths; else one elementwise pass per step over ``(..., 2)``, much faster
    than a numpy reduction along an inner axis of a few elements; the same numbers)."""
    if paths.dtype in (np.float32, np.float64) and paths.flags.c_contiguous and paths.ndim >= 2:
        from sfem_sumo.safety.kernels import path_extents

        lead, S = paths.shape[:-2], paths.shape[-2]
        lo, hi = path_extents(paths.reshape(-1, S, 2))
        return lo.reshape(lead + (2,)), hi.reshape(lead + (2,))
    lo = paths[..., 0, :].copy()
    hi = lo.copy()
    for s in range(1, paths.shape[-2]):
        np.minimum(lo, paths[..., s, :], out=lo)
        np.maximum(hi, paths[..., s, :], out=hi)
    return lo, hi


def boxes(paths: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(..., A, T+1, 2) -> (A, 2) lower and (A, 2) upper corner of each agent's paths' bounding box."""
    lo, hi = extents(paths)  # (..., A, 2)
    A = paths.shape[-3]
    return lo.reshape(-1, A, 2).min(0), hi.reshape(-1, A, 2).max(0)


def _overlap(lo: np.ndarray, hi: np.ndarray, i: np.ndarray, j: np.ndarray, margin: float) -> np.ndarray:
    """Boxes ``[lo, hi]`` (..., A, 2) of ``i`` and ``j`` (P,), grown by ``margin``, overlap: (..., P) bool."""
    return ((lo[..., i, :] <= hi[..., j, :] + margin) & (lo[..., j, :] <= hi[..., i, :] + margin)).all(-1)


def prune(paths: np.ndarray, i: np.ndarray, j: np.ndarray, cfg: ConflictConfig) -> np.ndarray:
    """(P,) bool: pairs that can conflict at all (exact bound: their paths' bounding boxes,
    grown by the largest conflict distance, overlap). ``paths``: (..., A, T+1, 2)."""
    lo, hi = boxes(paths)
    return _overlap(lo, hi, i, j, cfg.reach_margin())


def detect(
    pi: np.ndarray,
    pj: np.ndarray,
    kind: np.ndarray,
    cfg: ConflictConfig,
    jumps: tuple[np.ndarray, np.ndarray] | None = None,
    compiled: bool = True,
) -> PairConflicts:
    """Conflicts of pairs of paths.

    Args:
        pi, pj: (..., P, T+1, 2) paths of the two agents of each pair, step 0 first (the
            leading axes, e.g. K samples, are matched element by element).
        kind: (P,) pair kind ids.
        cfg: thresholds.
        jumps: the :func:`position_jumps` ``(jumps_i, jumps_j)``, each (..., P, T), when the
            caller has them (computed once per agent rather than once per pair), or
            :data:`NO_JUMPS` when it knows there are none; ``None``: computed here.
        compiled: one compiled pass over the pairs (:func:`sfem_sumo.safety.kernels.detect_pairs`,
            the same results) instead of the numpy grids below.
    """
    pi, pj = np.broadcast_arrays(np.asarray(pi), np.asarray(pj))
    if jumps is None:
        jumps = (position_jumps(pi, cfg), position_jumps(pj, cfg))
    if jumps is not NO_JUMPS and not (jumps[0].any() or jumps[1].any()):
        jumps = NO_JUMPS
    lead, P, S = pi.shape[:-3], pi.shape[-3], pi.shape[-2]
    kind = np.asarray(kind, dtype=np.int64)
    if compiled and np.result_type(pi, pj) in (np.float32, np.float64):
        return _detect_compiled(pi, pj, kind, cfg, jumps)
    out = {k: np.empty(lead + (P,), dtype=t) for k, t in
           (("conflict", bool), ("severe", bool), ("ttc", np.float64), ("min_sep", np.float64),
            ("pet", np.float64), ("ongoing", bool))}
    per = max(1, int(np.prod(lead, dtype=np.int64)) * S * S)
    step = max(1, cfg.chunk_elements // per)
    for a in range(0, P, step):  # chunks of pairs bound the (..., P, S, S) temporaries
        b = min(P, a + step)
        part_jumps = NO_JUMPS if jumps is NO_JUMPS else (jumps[0][..., a:b, :], jumps[1][..., a:b, :])
        part = _detect_chunk(pi[..., a:b, :, :], pj[..., a:b, :, :], kind[a:b], cfg, part_jumps)
        for k, v in part.items():
            out[k][..., a:b] = v
    return PairConflicts(**out)


def _detect_compiled(pi: np.ndarray, pj: np.ndarray, kind: np.ndarray, cfg: ConflictConfig, jumps: tuple) -> PairConflicts:
    """:func:`detect` through :func:`sfem_sumo.safety.kernels.detect_pairs` (all leading axes
    flattened; the constants in the dtypes numpy would compare them in)."""
    from sfem_sumo.safety.kernels import detect_pairs

    lead_p, S = pi.shape[:-2], pi.shape[-2]
    dtype = np.result_type(pi, pj)  # as numpy's pi - pj
    real = dtype.type
    a = np.ascontiguousarray(pi, dtype=dtype).reshape(-1, S, 2)
    b = np.ascontiguousarray(pj, dtype=dtype).reshape(-1, S, 2)
    k = np.ascontiguousarray(np.broadcast_to(kind, lead_p)).reshape(-1)
    if jumps is NO_JUMPS:
        ji = jj = np.zeros((0, 0), dtype=bool)
    else:
        ji, jj = (np.ascontiguousarray(x).reshape(-1, S - 1) for x in jumps)
    out = detect_pairs(a, b, k, ji, jj, *_thresholds(cfg, real))
    names = ("conflict", "severe", "ttc", "min_sep", "pet", "ongoing")
    return PairConflicts(**{name: v.reshape(lead_p) for name, v in zip(names, out)})


def _cross(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """z component of the cross product over the last axis (size 2)."""
    return a[..., 0] * b[..., 1] - a[..., 1] * b[..., 0]


#: ``detect(..., jumps=NO_JUMPS)``: the caller knows no path has a position jump
NO_JUMPS: tuple = ()


def position_jumps(paths: np.ndarray, cfg: ConflictConfig, compiled: bool = True) -> np.ndarray:
    """(..., S, 2) paths -> (..., S-1) bool: step s (s..s+1) is a position jump.

    The step moves sideways by more than ``max_lateral_speed · dt`` relative to the direction of
    *each* neighbouring step (s-1 and s+1, where they exist); relative to a neighbour that stands
    still (less than ``moving_speed``) its whole displacement counts as sideways. A smooth turn
    moves a step sideways by a few decimetres against its neighbours; SUMO's instantaneous lane
    change moves it by a lane width against both (the steps beside a jump keep one straight
    neighbour, so they are no jumps). Paths of one step have no neighbours and no jumps.

    ``compiled``: float paths go through :func:`sfem_sumo.safety.kernels.path_jumps` (the same
    arithmetic, one pass per path); ``False``: the numpy passes below."""
    lead, S = paths.shape[:-2], paths.shape[-2]
    n = S - 1
    if n < 2:
        return np.zeros(lead + (max(n, 0),), dtype=bool)
    limit = cfg.max_lateral_speed * cfg.dt
    moving = cfg.moving_speed * cfg.dt
    if compiled and paths.dtype in (np.float32, np.float64):
        from sfem_sumo.safety.kernels import path_jumps

        real = paths.dtype.type  # the bounds as numpy compares a python float with these paths
        flat = np.ascontiguousarray(paths).reshape(-1, S, 2)
        return path_jumps(flat, real((limit - moving) ** 2), real(limit * limit), real(moving * moving)).reshape(lead + (n,))
    # steps first, paths innermost: every slice below is a block of whole rows
    st = np.ascontiguousarray(paths.reshape(-1, S, 2).transpose(1, 2, 0))  # (S, 2, M)
    d = st[1:] - st[:-1]  # (n, 2, M) steps
    M = d.shape[-1]
    out = np.zeros((M, n), dtype=bool)
    # a necessary condition, cheap: a jump at s makes |d_s - d_k| > limit - moving for its
    # neighbours k (the sideways part against a moving d_k is at most |d_s - d_k|; against a
    # standing one, |d_s| > limit and |d_k| <= moving). Smooth paths (all predicted ones) stop here.
    a = d[1:] - d[:-1]  # (n-1, 2, M)
    rough = ((a[:, 0] * a[:, 0] + a[:, 1] * a[:, 1]) > (limit - moving) ** 2).any(0)  # (M,)
    cols = np.flatnonzero(rough)
    if len(cols) == 0:
        return out.reshape(lead + (n,))
    dx, dy = d[:, 0, cols], d[:, 1, cols]  # (n, M')
    d2 = dx * dx + dy * dy
    limit2 = limit * limit
    still = d2 <= moving * moving
    # sideways part of step s against step k: |cross(d_s, d_k)| / |d_k|, compared squared and
    # without the division; c[s] = cross(d_s, d_{s+1}) serves both neighbours
    c = dx[:-1] * dy[1:] - dy[:-1] * dx[1:]  # (n-1, M')
    c *= c
    long = d2 > limit2  # only a step longer than the limit can move further sideways
    jump = long.copy()
    # against the previous step (steps 1..n-1; step 0 has none) and the next (steps 0..n-2);
    # next to a standing neighbour the whole step counts, so the step's own length decides
    jump[1:] &= (still[:-1] & long[1:]) | (~still[:-1] & (c > limit2 * d2[:-1]))
    jump[:-1] &= (still[1:] & long[:-1]) | (~still[1:] & (c > limit2 * d2[1:]))
    out[cols] = jump.T
    return out.reshape(lead + (n,))


def _crossings(
    pi: np.ndarray, pj: np.ndarray, cfg: ConflictConfig, jumps: tuple = ()
) -> tuple[np.ndarray, np.ndarray]:
    """Smallest passage gap over crossing segments, and the later passage there (steps).

    Every segment s (steps s..s+1) of i against every segment t of j that is no position jump
    (:func:`position_jumps`), but the intersection is solved only where the two segments' bounding boxes overlap (few of the (S-1)² combinations).
    Ties of the gap go to the first (s, t) in row-major order. (..., P, S, 2) -> two (..., P);
    ``jumps``: the two paths' position jumps, (..., P, S-1) each, or :data:`NO_JUMPS`.

    The paths are laid out ``(S, 2, M)`` (M: all leading axes and pairs, innermost), so that
    the box tests over the ``(S-1, S-1, M)`` grid run as a few passes over long rows.
    """
    lead_shape, S = pi.shape[:-2], pi.shape[-2]
    n = S - 1
    a = pi.reshape(-1, S, 2)  # (M, S, 2)
    b = pj.reshape(-1, S, 2)
    M = a.shape[0]
    best_gap = np.full(M, np.inf)
    later = np.full(M, np.nan)
    if M == 0 or n < 1:
        return best_gap.reshape(lead_shape), later.reshape(lead_shape)
    at = np.ascontiguousarray(a.transpose(1, 2, 0))  # (S, 2, M)
    bt = np.ascontiguousarray(b.transpose(1, 2, 0))
    alo, ahi = np.minimum(at[:-1], at[1:]), np.maximum(at[:-1], at[1:])  # (n, 2, M) segment boxes
    blo, bhi = np.minimum(bt[:-1], bt[1:]), np.maximum(bt[:-1], bt[1:])
    overlap = alo[:, None, 0] <= bhi[None, :, 0]  # (n, n, M): segment s of i, t of j, pair m
    overlap &= blo[None, :, 0] <= ahi[:, None, 0]
    overlap &= alo[:, None, 1] <= bhi[None, :, 1]
    overlap &= blo[None, :, 1] <= ahi[:, None, 1]
    if jumps is not NO_JUMPS:  # a position jump crosses nothing (predicted paths rarely have one)
        overlap &= ~jumps[0].reshape(-1, n).T[:, None, :]
        overlap &= ~jumps[1].reshape(-1, n).T[None, :, :]
    st, m = np.divmod(np.flatnonzero(overlap), M)  # for each m, (s, t) in row-major order
    if len(m) == 0:
        return best_gap.reshape(lead_shape), later.reshape(lead_shape)
    s, t = np.divmod(st, n)
    ax, ay = at[s, 0, m], at[s, 1, m]  # (C,) start of segment s of i
    bx, by = bt[t, 0, m], bt[t, 1, m]
    vax, vay = at[s + 1, 0, m] - ax, at[s + 1, 1, m] - ay  # segment vectors
    vbx, vby = bt[t + 1, 0, m] - bx, bt[t + 1, 1, m] - by
    rx, ry = bx - ax, by - ay
    la, lb = np.sqrt(vax * vax + vay * vay), np.sqrt(vbx * vbx + vby * vby)
    den = vax * vby - vay * vbx  # |den| = la·lb·sin(angle)
    norm = la * lb
    moving = cfg.moving_speed * cfg.dt
    valid = (np.abs(den) >= np.sin(np.deg2rad(cfg.min_crossing_angle_deg)) * norm) & (la > moving) & (lb > moving) & (norm > 0)
    with np.errstate(divide="ignore", invalid="ignore"):
        u = (rx * vby - ry * vbx) / den  # where along segment s of i
        w = (rx * vay - ry * vax) / den  # where along segment t of j
    h = np.flatnonzero(valid & (u >= 0) & (u <= 1) & (w >= 0) & (w <= 1))
    if len(h) == 0:
        return best_gap.reshape(lead_shape), later.reshape(lead_shape)
    pass_i, pass_j = s[h] + u[h], t[h] + w[h]
    gap = np.abs(pass_i - pass_j)
    flat = m[h]
    order = np.lexsort((gap, flat))  # stable: ties keep the row-major (s, t) order
    first = np.r_[True, flat[order][1:] != flat[order][:-1]]
    pick = order[first]
    best_gap[flat[pick]] = gap[pick]
    later[flat[pick]] = np.maximum(pass_i, pass_j)[pick]
    return best_gap.reshape(lead_shape), later.reshape(lead_shape)


def separations(pi: np.ndarray, pj: np.ndarray, kind: np.ndarray, cfg: ConflictConfig) -> tuple[np.ndarray, np.ndarray]:
    """Distance now and at the steps ahead that count: (..., P, S, 2) paths -> (..., P) and
    (..., P, S-1), the latter ``+inf`` at steps where the vehicle (for vehicle-vehicle pairs:
    both vehicles) moved less than ``cfg.moving_speed`` since the previous step."""
    d = pi - pj
    sep = np.sqrt(d[..., 0] ** 2 + d[..., 1] ** 2)  # (..., P, S) synchronous distance
    least2 = (cfg.moving_speed * cfg.dt) ** 2  # compared squared: no square roots
    di = pi[..., 1:, :] - pi[..., :-1, :]  # (..., P, S-1, 2)
    moving = di[..., 0] ** 2 + di[..., 1] ** 2 > least2  # (..., P, S-1)
    vv = np.asarray(kind) == VEH_VEH
    if vv.any():
        dj = pj[..., 1:, :] - pj[..., :-1, :]
        moving |= vv[:, None] & (dj[..., 0] ** 2 + dj[..., 1] ** 2 > least2)
    return sep[..., 0], np.where(moving, sep[..., 1:], np.inf)


def alongside(pi: np.ndarray, pj: np.ndarray, kind: np.ndarray, cfg: ConflictConfig) -> np.ndarray:
    """(..., P, S-1) bool: at step s (1..S-1) a vehicle-pedestrian pair moves alongside, both
    moving (``cfg.moving_speed``) in directions within ``cfg.min_crossing_angle_deg`` of parallel
    or opposite: a walker on the pavement beside the road. Other pair kinds: never."""
    out = np.zeros(pi.shape[:-2] + (pi.shape[-2] - 1,), dtype=bool)
    ped = np.asarray(kind) == VEH_PED
    if not ped.any() or out.shape[-1] == 0:
        return out
    di = pi[..., 1:, :] - pi[..., :-1, :]  # (..., P, S-1, 2)
    dj = pj[..., 1:, :] - pj[..., :-1, :]
    li2 = di[..., 0] ** 2 + di[..., 1] ** 2
    lj2 = dj[..., 0] ** 2 + dj[..., 1] ** 2
    least2 = (cfg.moving_speed * cfg.dt) ** 2
    cross = di[..., 0] * dj[..., 1] - di[..., 1] * dj[..., 0]  # |cross| = |di|·|dj|·sin(angle)
    sin2 = np.sin(np.deg2rad(cfg.min_crossing_angle_deg)) ** 2
    return ped[:, None] & (li2 > least2) & (lj2 > least2) & (cross * cross < sin2 * li2 * lj2)


def _least(sep: np.ndarray, shape: tuple) -> np.ndarray:
    """(..., S-1) counted separations -> (...) their least, ``inf`` without one; a NaN separation
    (a position beyond a model's horizon) counts as none, as in the compiled kernels."""
    if sep.shape[-1] == 0:
        return np.full(shape, np.inf)
    return np.where(np.isnan(sep), np.inf, sep).min(-1)


def _detect_chunk(pi, pj, kind, cfg: ConflictConfig, jumps: tuple) -> dict[str, np.ndarray]:
    dist_thr = np.asarray(cfg.distance)[kind]  # (P,)
    severe_thr = np.asarray(cfg.severe_distance)[kind]
    sep_now, sep = separations(pi, pj, kind, cfg)  # (..., P), (..., P, S-1)
    min_sep = _least(sep, sep_now.shape)
    ongoing = sep_now < dist_thr
    # the conflict distance counts unless a walker moves alongside the vehicle; the severe one always
    near = np.where(alongside(pi, pj, kind, cfg), np.inf, sep)  # (..., P, S-1)
    close = (near < dist_thr[:, None]) | (sep < severe_thr[:, None])  # (..., P, S-1)
    first_close = np.where(close.any(-1), np.argmax(close, axis=-1) + 1.0, np.inf)  # (..., P) steps
    best_gap, later = _crossings(pi, pj, cfg, jumps)  # (..., P) steps; inf/NaN without a crossing
    has_cross = np.isfinite(best_gap)
    pet = np.where(has_cross, best_gap * cfg.dt, np.nan)
    pet_s = np.where(has_cross, pet, np.inf)
    pet_conflict = has_cross & (pet_s < cfg.pet) & (later > 0)
    conflict = close.any(-1) | pet_conflict
    severe = (min_sep < severe_thr) | (pet_conflict & (pet_s < cfg.severe_pet))
    onset = np.minimum(first_close, np.where(pet_conflict, later, np.inf))
    ttc = np.where(conflict, onset * cfg.dt, np.nan)
    return {"conflict": conflict, "severe": severe, "ttc": ttc, "min_sep": min_sep, "pet": pet, "ongoing": ongoing}


def pair_probabilities(
    samples: np.ndarray, last_xy: np.ndarray, i: np.ndarray, j: np.ndarray, kind: np.ndarray, cfg: ConflictConfig,
    compiled: bool = True,
) -> dict[str, np.ndarray]:
    """Probability of a conflict per pair from K joint samples.

    Args:
        samples: (K, A, T, 2) futures (K = 1: a deterministic prediction).
        last_xy: (A, 2) current positions.
        i, j, kind: (P,) candidate pairs.
        compiled: one compiled pass over the pairs and their samples
            (:func:`sfem_sumo.safety.kernels.sample_probabilities`, the same numbers);
            ``False``: the numpy pruning and gathers in front of :func:`detect`.

    Returns:
        ``prob`` (P,) share of samples with a conflict, ``severe`` (P,) share with a severe
        one, ``ttc`` (P,) mean time to conflict over the conflicting samples (NaN when none).

    Exact bounds skip work: sample-pairs whose paths' bounding boxes, grown by the largest
    conflict distance, do not overlap have no conflict (the numpy version first drops pairs
    whose boxes over all samples do not overlap).
    """
    K, P = samples.shape[0], len(i)
    prob, sev, ttc = np.zeros(P), np.zeros(P), np.full(P, np.nan)
    if P == 0 or samples.shape[1] == 0 or K == 0:
        return {"prob": prob, "severe": sev, "ttc": ttc}
    # float32 (the model's samples are): half the memory traffic
    last32, samples32 = np.asarray(last_xy, dtype=np.float32), np.asarray(samples, dtype=np.float32)
    if compiled:
        from sfem_sumo.safety.kernels import sample_paths, sample_probabilities

        flat, lo, hi = sample_paths(np.ascontiguousarray(last32), np.ascontiguousarray(samples32))  # (A·K, S, 2): row a·K + k; (A·K, 2)
        prob, sev, ttc = sample_probabilities(
            flat, position_jumps(flat, cfg), lo, hi, K, *_pair_indices(i, j, kind), np.float32(cfg.reach_margin()),
            *_thresholds(cfg, np.float32))
        return {"prob": prob, "severe": sev, "ttc": ttc}
    paths = with_start(last32, samples32)  # (K, A, S, 2)
    lo, hi = extents(paths)  # (K, A, 2) per sample path
    m = cfg.reach_margin()
    idx = np.flatnonzero(_overlap(lo.min(0), hi.max(0), i, j, m))  # over all samples: prune()
    if len(idx) == 0:
        return {"prob": prob, "severe": sev, "ttc": ttc}
    a, b = i[idx], j[idx]
    ov = _overlap(lo, hi, a, b, m)  # (K, P')
    kk, pp = np.nonzero(ov)  # sample-pairs that can conflict
    if len(pp):
        jumps = position_jumps(paths, cfg, compiled=False)  # (K, A, S-1): once per sample path, not per pair
        pair_jumps = (jumps[kk, a[pp]], jumps[kk, b[pp]]) if jumps.any() else NO_JUMPS
        r = detect(paths[kk, a[pp]], paths[kk, b[pp]], kind[idx][pp], cfg, pair_jumps, compiled=False)  # (C,) each
        n = np.bincount(pp, weights=r.conflict, minlength=len(idx))
        prob[idx] = n / K
        sev[idx] = np.bincount(pp, weights=r.severe, minlength=len(idx)) / K
        t_sum = np.bincount(pp, weights=np.where(r.conflict, r.ttc, 0.0), minlength=len(idx))
        with np.errstate(invalid="ignore", divide="ignore"):
            ttc[idx] = np.where(n > 0, t_sum / np.maximum(n, 1), np.nan)
    return {"prob": prob, "severe": sev, "ttc": ttc}


def truth_conflicts(
    truth: np.ndarray, last_xy: np.ndarray, i: np.ndarray, j: np.ndarray, kind: np.ndarray, cfg: ConflictConfig,
    compiled: bool = True,
) -> PairConflicts:
    """Ground truth: :func:`detect` on the observed futures ``truth`` (A, T, 2) of pairs (P,).

    ``compiled``: one compiled pass over the pairs (:func:`sfem_sumo.safety.kernels.indexed_pairs`,
    the same results); ``False``: numpy separations, pruning and :func:`detect`."""
    paths = with_start(np.asarray(last_xy, dtype=np.float64), np.asarray(truth, dtype=np.float64))  # (A, S, 2)
    P, S = len(i), paths.shape[-2]
    if compiled and P and S > 1:
        from sfem_sumo.safety.kernels import indexed_pairs

        paths = np.ascontiguousarray(paths)
        lo, hi = extents(paths)  # (A, 2)
        out = indexed_pairs(paths, *_pair_indices(i, j, kind), position_jumps(paths, cfg), lo, hi,
                            np.float64(cfg.reach_margin()), *_thresholds(cfg, np.float64))
        return PairConflicts(*out)
    sep_now, sep = separations(paths[i], paths[j], kind, cfg)  # (P,), (P, S-1)
    out = PairConflicts(conflict=np.zeros(P, bool), severe=np.zeros(P, bool), ttc=np.full(P, np.nan),
                        min_sep=_least(sep, (P,)), pet=np.full(P, np.nan),
                        ongoing=sep_now < np.asarray(cfg.distance)[kind])
    idx = np.flatnonzero(prune(paths, i, j, cfg))  # the others are far apart: no conflict, no crossing
    if len(idx):
        jumps = position_jumps(paths, cfg, compiled=compiled)  # (A, S-1)
        pair_jumps = (jumps[i[idx]], jumps[j[idx]]) if jumps.any() else NO_JUMPS
        r = detect(paths[i[idx]], paths[j[idx]], kind[idx], cfg, pair_jumps, compiled=compiled)
        for name in ("conflict", "severe", "ttc", "min_sep", "pet", "ongoing"):
            getattr(out, name)[idx] = getattr(r, name)
    return out


def _pair_indices(i: np.ndarray, j: np.ndarray, kind: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(P,) pair arrays as the kernels take them: contiguous int64."""
    return tuple(np.ascontiguousarray(x, dtype=np.int64) for x in (i, j, kind))


def _thresholds(cfg: ConflictConfig, real) -> tuple:
    """The kernels' threshold arguments (:func:`sfem_sumo.safety.kernels.detect_pairs`, from
    ``dist_thr`` on): lengths in the paths' dtype ``real`` as numpy compares them with a python
    float, angles and distances in float64, as numpy promotes them."""
    moving = cfg.moving_speed * cfg.dt
    sin_angle = float(np.sin(np.deg2rad(cfg.min_crossing_angle_deg)))
    return (np.asarray(cfg.distance, np.float64), np.asarray(cfg.severe_distance, np.float64), VEH_VEH, VEH_PED,
            real(moving), real(moving**2), sin_angle, sin_angle**2, float(cfg.dt), float(cfg.pet), float(cfg.severe_pet))


@dataclass(frozen=True)
class ConflictPairs(ArrayRows):
    """Nearby pairs of one tick and their predicted conflicts (P pairs).

    Attributes:
        i, j: (P,) indices of the two agents in the tick's prediction arrays, ``i`` the vehicle of a vehicle-VRU pair, else ``i < j``.
        agent_i, agent_j: (P,) their SUMO ids.
        kind: (P,) pair kind ids (:data:`KIND_NAMES`).
        prob: (P,) probability of a conflict within the horizon (share of the K samples).
        severe: (P,) probability of a severe conflict.
        ttc: (P,) expected time to conflict (s) over the conflicting samples, NaN when none.
    """

    i: np.ndarray
    j: np.ndarray
    agent_i: np.ndarray
    agent_j: np.ndarray
    kind: np.ndarray
    prob: np.ndarray
    severe: np.ndarray
    ttc: np.ndarray



def predicted_pairs(
    last_xy: np.ndarray, class_id: np.ndarray, agent_ids: np.ndarray, samples: np.ndarray, cfg: ConflictConfig | None = None
) -> ConflictPairs:
    """Candidate pairs of A agents and their conflict probabilities from ``samples`` (K, A, T, 2)."""
    cfg = cfg or ConflictConfig()
    last_xy = np.asarray(last_xy, dtype=np.float64).reshape(-1, 2)
    if len(last_xy):
        i, j, kind = candidate_pairs(last_xy, np.asarray(class_id, dtype=np.int64), cfg)
    else:
        i = j = kind = np.empty(0, dtype=np.int64)
    out = pair_probabilities(samples, last_xy, i, j, kind, cfg)
    ids = np.asarray(agent_ids, dtype=object)
    return ConflictPairs(i, j, ids[i], ids[j], kind, out["prob"], out["severe"], out["ttc"])


def warm_up(cfg: ConflictConfig | None = None) -> None:
    """Compile (or load from numba's cache) the detector's kernels on a made-up crossing, so that
    the first scored tick does not pay for it."""
    cfg = ConflictConfig() if cfg is None else cfg
    t = np.arange(1, 13, dtype=np.float32)[:, None]  # (T, 1)
    car = np.array([-20.0, 0.0], np.float32) + t * np.array([4.0, 0.0], np.float32)  # (T, 2)
    walker = np.array([0.0, -2.5], np.float32) + t * np.array([0.0, 0.5], np.float32)
    samples = np.stack([car, walker])[None]  # (K=1, A=2, T, 2)
    last = np.array([[-20.0, 0.0], [0.0, -2.5]])  # (A, 2) now
    pair, kind = (np.array([0]), np.array([1])), np.array([VEH_PED])
    pair_probabilities(samples, last, *pair, kind, cfg)
    truth_conflicts(samples[0].astype(np.float64), last, *pair, kind, cfg)  # the truth's float64 paths
    detect(samples[:, :1], samples[:, 1:], kind, cfg)  # detect() of float32 paths
