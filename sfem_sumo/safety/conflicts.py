"""Conflicts between pairs of road users over a 4.8 s horizon, vectorised over pairs and samples.

Definitions (documented with their reasons in ``docs/safety.md``), for a pair of paths ``p_i``,
``p_j`` given at steps 0..T (step 0: the current position; steps 1..T: the 0.4 s ticks ahead):

- **pair kinds**: vehicle (car, bus, cart) with pedestrian, vehicle with cyclist (bicycle,
  scooter), vehicle with vehicle. Pairs of vulnerable road users are not considered.
- **minimum separation** ``d_min``: the smallest distance between the two at the same step
  1..T. SUMO positions are a vehicle's front-bumper centre and a person's centre.
- **post-encroachment time** (PET): where the two paths cross (paths are straight between
  steps; a segment of one intersects a segment of the other, both moving, their directions at
  least ``min_crossing_angle`` apart so that following and oncoming traffic is no crossing), the
  time between the two passages of the crossing point, minimised over the crossings.
- **conflict**: ``d_min < distance`` of the pair kind, or ``PET < pet`` (SUMO SSM's default PET
  threshold, 2 s). **Severe**: ``d_min < severe_distance`` or ``PET < severe_pet`` (1 s).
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

from sfem_sumo.classes import BIKER, BUS, CAR, CART, NUM_CLASSES, PEDESTRIAN, SKATER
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

    dt: float = 0.4  # seconds per step
    search_radius: float = 50.0  # pairs considered: closer than this now (SUMO SSM's default range)
    distance: tuple[float, float, float] = (2.0, 2.0, 2.0)  # conflict: d_min below this
    severe_distance: tuple[float, float, float] = (1.0, 1.0, 1.0)  # severe: d_min below this
    pet: float = 2.0  # conflict: PET below this (SSM default)
    severe_pet: float = 1.0  # severe: PET below this
    min_crossing_angle_deg: float = 30.0  # crossing directions differ by at least this
    moving_speed: float = 0.5  # m/s: slower agents do not "pass" a crossing point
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


def candidate_pairs(last_xy: np.ndarray, class_id: np.ndarray, cfg: ConflictConfig) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Pairs ``(i, j, kind)`` closer than ``cfg.search_radius`` now, of a considered kind.

    ``last_xy``: (A, 2) current positions; ``class_id``: (A,). Each unordered pair once, ``i < j``.
    """
    i, j = close_pairs(last_xy, cfg.search_radius)
    lo, hi = np.minimum(i, j), np.maximum(i, j)
    kind = pair_kind(class_id[lo], class_id[hi]) if len(lo) else np.empty(0, dtype=np.int64)
    keep = kind >= 0
    lo, hi, kind = lo[keep], hi[keep], kind[keep]
    order = np.lexsort((hi, lo))
    return lo[order], hi[order], kind[order]


def with_start(last_xy: np.ndarray, future: np.ndarray) -> np.ndarray:
    """Paths from step 0: ``last_xy`` (A, 2) and ``future`` (..., A, T, 2) -> (..., A, T+1, 2)."""
    start = np.broadcast_to(last_xy[..., None, :], future.shape[:-2] + (1, 2)).astype(future.dtype)
    return np.concatenate([start, future], axis=-2)


def reach(paths: np.ndarray) -> np.ndarray:
    """(..., A, T+1, 2) -> (A,) the farthest any path of an agent gets from its step 0."""
    d = paths - paths[..., :1, :]
    r = np.sqrt((d * d).sum(-1)).max(-1)  # (..., A)
    return r.reshape(-1, r.shape[-1]).max(0) if r.ndim > 1 else r


def prune(last_xy: np.ndarray, i: np.ndarray, j: np.ndarray, reach_a: np.ndarray, cfg: ConflictConfig) -> np.ndarray:
    """(P,) bool: pairs that can conflict at all given each agent's reach (exact bound)."""
    d = last_xy[i] - last_xy[j]
    return np.sqrt((d * d).sum(1)) < reach_a[i] + reach_a[j] + cfg.reach_margin()


def detect(pi: np.ndarray, pj: np.ndarray, kind: np.ndarray, cfg: ConflictConfig) -> PairConflicts:
    """Conflicts of pairs of paths.

    Args:
        pi, pj: (..., P, T+1, 2) paths of the two agents of each pair, step 0 first (the
            leading axes, e.g. K samples, are matched element by element).
        kind: (P,) pair kind ids.
        cfg: thresholds.
    """
    pi, pj = np.broadcast_arrays(np.asarray(pi), np.asarray(pj))
    lead, P, S = pi.shape[:-3], pi.shape[-3], pi.shape[-2]
    kind = np.asarray(kind, dtype=np.int64)
    out = {k: np.empty(lead + (P,), dtype=t) for k, t in
           (("conflict", bool), ("severe", bool), ("ttc", np.float64), ("min_sep", np.float64),
            ("pet", np.float64), ("ongoing", bool))}
    per = max(1, int(np.prod(lead, dtype=np.int64)) * S * S)
    step = max(1, cfg.chunk_elements // per)
    for a in range(0, P, step):  # chunks of pairs bound the (..., P, S, S) temporaries
        b = min(P, a + step)
        part = _detect_chunk(pi[..., a:b, :, :], pj[..., a:b, :, :], kind[a:b], cfg)
        for k, v in part.items():
            out[k][..., a:b] = v
    return PairConflicts(**out)


def _cross(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """z component of the cross product over the last axis (size 2)."""
    return a[..., 0] * b[..., 1] - a[..., 1] * b[..., 0]


def _detect_chunk(pi, pj, kind, cfg: ConflictConfig) -> dict[str, np.ndarray]:
    dist_thr = np.asarray(cfg.distance)[kind]  # (P,)
    severe_thr = np.asarray(cfg.severe_distance)[kind]
    d = pi - pj
    sep = np.sqrt(d[..., 0] ** 2 + d[..., 1] ** 2)  # (..., P, S) synchronous distance
    min_sep = sep[..., 1:].min(-1)
    ongoing = sep[..., 0] < dist_thr
    close = sep[..., 1:] < dist_thr[:, None]  # (..., P, S-1)
    first_close = np.where(close.any(-1), np.argmax(close, axis=-1) + 1.0, np.inf)  # (..., P) steps
    # crossings: every segment s (steps s..s+1) of i against every segment t of j
    a0, da = pi[..., :-1, :], np.diff(pi, axis=-2)  # (..., P, S-1, 2)
    b0, db = pj[..., :-1, :], np.diff(pj, axis=-2)
    la, lb = np.sqrt((da * da).sum(-1)), np.sqrt((db * db).sum(-1))  # (..., P, S-1) metres per step
    r = b0[..., None, :, :] - a0[..., :, None, :]  # (..., P, S-1, S-1, 2)
    dam, dbm = da[..., :, None, :], db[..., None, :, :]
    den = _cross(dam, dbm)  # (..., P, S-1, S-1), |den| = la·lb·sin(angle)
    norm = la[..., :, None] * lb[..., None, :]
    moving = cfg.moving_speed * cfg.dt
    steep = np.abs(den) >= np.sin(np.deg2rad(cfg.min_crossing_angle_deg)) * norm
    valid = steep & (la[..., :, None] > moving) & (lb[..., None, :] > moving) & (norm > 0)
    with np.errstate(divide="ignore", invalid="ignore"):
        u = _cross(r, dbm) / den  # where along segment s of i
        w = _cross(r, dam) / den  # where along segment t of j
    hit = valid & (u >= 0) & (u <= 1) & (w >= 0) & (w <= 1)
    seg = np.arange(pi.shape[-2] - 1, dtype=np.float64)
    ti = seg[:, None] + np.where(hit, u, 0.0)  # (..., P, S-1, S-1) passage time of i, steps
    tj = seg[None, :] + np.where(hit, w, 0.0)
    gap = np.where(hit, np.abs(ti - tj), np.inf)
    flat = gap.reshape(gap.shape[:-2] + (-1,))
    at = np.argmin(flat, axis=-1)[..., None]
    best_gap = np.take_along_axis(flat, at, -1)[..., 0]  # (..., P) steps
    later = np.take_along_axis(np.maximum(ti, tj).reshape(flat.shape), at, -1)[..., 0]
    has_cross = np.isfinite(best_gap)
    pet = np.where(has_cross, best_gap * cfg.dt, np.nan)
    pet_s = np.where(has_cross, pet, np.inf)
    pet_conflict = has_cross & (pet_s < cfg.pet) & (later > 0)
    conflict = (min_sep < dist_thr) | pet_conflict
    severe = (min_sep < severe_thr) | (pet_conflict & (pet_s < cfg.severe_pet))
    onset = np.minimum(first_close, np.where(pet_conflict, later, np.inf))
    ttc = np.where(conflict, onset * cfg.dt, np.nan)
    return {"conflict": conflict, "severe": severe, "ttc": ttc, "min_sep": min_sep, "pet": pet, "ongoing": ongoing}


def pair_probabilities(
    samples: np.ndarray, last_xy: np.ndarray, i: np.ndarray, j: np.ndarray, kind: np.ndarray, cfg: ConflictConfig
) -> dict[str, np.ndarray]:
    """Probability of a conflict per pair from K joint samples.

    Args:
        samples: (K, A, T, 2) futures (K = 1: a deterministic prediction).
        last_xy: (A, 2) current positions.
        i, j, kind: (P,) candidate pairs.

    Returns:
        ``prob`` (P,) share of samples with a conflict, ``severe`` (P,) share with a severe
        one, ``ttc`` (P,) mean time to conflict over the conflicting samples (NaN when none),
        ``min_sep`` (P,) median minimum separation over samples.
    """
    K, P = samples.shape[0], len(i)
    prob, sev, ttc = np.zeros(P), np.zeros(P), np.full(P, np.nan)
    min_sep = np.full(P, np.inf)
    if P == 0 or samples.shape[1] == 0:
        return {"prob": prob, "severe": sev, "ttc": ttc, "min_sep": min_sep}
    paths = with_start(np.asarray(last_xy, dtype=np.float64), np.asarray(samples, dtype=np.float64))  # (K, A, S, 2)
    ok = prune(last_xy, i, j, reach(paths), cfg)
    idx = np.flatnonzero(ok)
    if len(idx):
        r = detect(paths[:, i[idx]], paths[:, j[idx]], kind[idx], cfg)  # (K, P') each
        n = r.conflict.sum(0)
        prob[idx] = n / K
        sev[idx] = r.severe.sum(0) / K
        with np.errstate(invalid="ignore"):
            ttc[idx] = np.where(n > 0, np.nansum(np.where(r.conflict, r.ttc, 0.0), 0) / np.maximum(n, 1), np.nan)
        min_sep[idx] = np.median(r.min_sep, axis=0)
    return {"prob": prob, "severe": sev, "ttc": ttc, "min_sep": min_sep}


def truth_conflicts(
    truth: np.ndarray, last_xy: np.ndarray, i: np.ndarray, j: np.ndarray, kind: np.ndarray, cfg: ConflictConfig
) -> PairConflicts:
    """Ground truth: :func:`detect` on the observed futures ``truth`` (A, T, 2) of pairs (P,)."""
    paths = with_start(np.asarray(last_xy, dtype=np.float64), np.asarray(truth, dtype=np.float64))  # (A, S, 2)
    return detect(paths[i], paths[j], kind, cfg)
