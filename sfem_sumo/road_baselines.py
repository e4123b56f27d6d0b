"""Map-aware and class-aware rule baselines scored beside constant velocity in every run.

- :func:`lane_following_cv`: the current speed (last observed displacement per tick) carried
  along the agent's current lane and its **straightest** continuation (continuation 0 of the
  tick's :class:`~sfem_sumo.sim.road.RoadContext`), from the agent's projection on that path
  (its offsets along and across the lane centre line kept); agents on no known lane (persons, vehicles off the network) move at constant
  velocity. A rule any map-aware system has: it shows what a learned predictor adds over the map.
- :func:`kinematic_prior_path`: the class-aware kinematic prior (per class: the velocity over
  the last few steps, a damped share of the last acceleration; chosen on SUMO val windows,
  ``docs/sumo.md``) as a path, the base that the SUMO model's learned prior corrects.

Both take live arrays in metres and return (A, T, 2) mean paths.
"""

from __future__ import annotations

import numpy as np

from sfem_sumo.sim.road import PATH_SPACING_M, RoadContext

#: the class-aware kinematic prior of the shipped SUMO model (``model/sfem_gcn_sumo.md``):
#: per class, in class-id order (pedestrian, biker, car, bus, skater, cart)
KINEMATIC_MEAN_STEPS = (4, 1, 1, 1, 1, 1)
KINEMATIC_ACCEL_DAMPING = (0.0, 0.5, 0.5, 0.75, 0.25, 0.0)
KINEMATIC_ACCEL_LAG = 2
#: the baselines every run scores beside constant velocity, and what each is (``metrics.json``)
ROAD_BASELINES = ("lane_cv", "kinematic")
ROAD_BASELINE_KINDS = {
    "lane_cv": "lane-following constant velocity (current speed along the lane and its straightest continuation; "
               "constant velocity off the lanes)",
    "kinematic": "class-aware kinematic prior (per-class velocity window and damped acceleration)",
}


def along_paths(paths: np.ndarray, s: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Points and unit tangents at arc lengths ``s`` along polylines sampled every
    :data:`~sfem_sumo.sim.road.PATH_SPACING_M` metres (past the last point: extrapolated).

    Args:
        paths: (A, P, 2) polylines; s: (A, T) metres from each polyline's first point (>= 0).

    Returns:
        points (A, T, 2) and tangents (A, T, 2).
    """
    A, P = paths.shape[:2]
    u = np.maximum(s, 0.0) / PATH_SPACING_M  # (A, T)
    k = np.minimum(np.floor(u).astype(np.int64), P - 2)  # (A, T) segment index
    f = (u - k)[..., None]  # (A, T, 1)
    rows = np.arange(A)[:, None]
    a, b = paths[rows, k], paths[rows, k + 1]  # (A, T, 2)
    seg = b - a
    norm = np.hypot(seg[..., 0], seg[..., 1])[..., None]
    tangent = np.divide(seg, norm, out=np.zeros_like(seg), where=norm > 1e-9)
    return a + f * seg, tangent


def lane_following_cv(obs: np.ndarray, road: RoadContext | None, pred_len: int, compiled: bool = False) -> np.ndarray:
    """(A, T_obs, 2) observed positions (metres, 0.4 s apart) -> (A, pred_len, 2) mean path.

    Agents with a path ahead (``road.path_count > 0``) follow continuation 0 at their current
    speed; the others (and all, when ``road`` is ``None``) move at constant velocity.
    ``compiled``: one compiled pass (:func:`sfem_sumo.nets.kernels.lane_cv_paths`, the live
    loop's) instead of the numpy code below (the reference; equal to float64 rounding,
    ``tests/test_road_head.py``)."""
    obs = np.asarray(obs, np.float64)
    if compiled and road is not None and len(obs):
        from sfem_sumo.nets.kernels import lane_cv_paths

        return lane_cv_paths(np.ascontiguousarray(obs[:, -1]), np.ascontiguousarray(obs[:, -2]),
                             np.asarray(road.path_count, np.int64), road.paths, int(pred_len), float(PATH_SPACING_M))
    step = obs[:, -1] - obs[:, -2]  # (A, 2) last displacement
    t = np.arange(1, pred_len + 1, dtype=np.float64)  # (T,)
    out = obs[:, -1][:, None, :] + t[None, :, None] * step[:, None, :]  # (A, T, 2) constant velocity
    if road is None or not len(obs):
        return out
    lane = np.flatnonzero(road.path_count > 0)
    if not len(lane):
        return out
    path = road.paths[lane, 0].astype(np.float64)  # (n, P, 2)
    speed = np.hypot(step[lane, 0], step[lane, 1])  # (n,) metres per tick
    start, tangent0 = along_paths(path, np.zeros((len(lane), 1)))
    offset = obs[lane, -1] - start[:, 0]  # (n, 2) from the path's first point
    lateral = offset[:, 0] * -tangent0[:, 0, 1] + offset[:, 1] * tangent0[:, 0, 0]  # (n,) left positive
    ahead = offset[:, 0] * tangent0[:, 0, 0] + offset[:, 1] * tangent0[:, 0, 1]  # (n,) along the lane
    points, tangent = along_paths(path, np.maximum(ahead, 0.0)[:, None] + speed[:, None] * t[None, :])  # (n, T, 2)
    normal = np.stack([-tangent[..., 1], tangent[..., 0]], axis=-1)  # (n, T, 2) left
    out[lane] = points + lateral[:, None, None] * normal
    return out


def kinematic_prior_path(obs: np.ndarray, class_id: np.ndarray, pred_len: int, compiled: bool = False) -> np.ndarray:
    """(A, T_obs, 2) observed positions, (A,) class ids -> (A, pred_len, 2) the class-aware
    kinematic prior's mean path (:func:`sfem_sumo.nets.layers.kinematic_prior` with the shipped
    SUMO model's per-class settings). ``compiled``: one compiled pass
    (:func:`sfem_sumo.nets.kernels.kinematic_prior_paths`, the live loop's) instead of the torch
    code below (the reference; equal to float64 rounding, ``tests/test_road_head.py``)."""
    import torch

    from sfem_sumo.nets.layers import kinematic_prior

    obs = np.asarray(obs, np.float64)
    if not len(obs):
        return np.zeros((0, pred_len, 2))
    if compiled:
        from sfem_sumo.nets.kernels import kinematic_prior_paths

        return kinematic_prior_paths(np.ascontiguousarray(obs), np.asarray(class_id, np.int64),
                                     np.asarray(KINEMATIC_MEAN_STEPS, np.int64), np.asarray(KINEMATIC_ACCEL_DAMPING, np.float64),
                                     int(KINEMATIC_ACCEL_LAG), int(pred_len))
    vel = np.zeros_like(obs)
    vel[:, 1:] = np.diff(obs, axis=1)  # (A, T_obs, 2) displacements, first 0
    with torch.no_grad():
        steps = kinematic_prior(torch.from_numpy(vel), torch.from_numpy(np.asarray(class_id, np.int64)),
                                KINEMATIC_MEAN_STEPS, KINEMATIC_ACCEL_DAMPING, KINEMATIC_ACCEL_LAG, pred_len).numpy()
    return obs[:, -1][:, None, :] + np.cumsum(steps, axis=1)


def road_baseline_paths(obs: np.ndarray, class_id: np.ndarray, road: RoadContext | None, pred_len: int,
                        compiled: bool = True) -> dict[str, np.ndarray]:
    """Every baseline of :data:`ROAD_BASELINES`: name -> (A, pred_len, 2) mean path
    (``compiled``: their compiled passes)."""
    return {"lane_cv": lane_following_cv(obs, road, pred_len, compiled=compiled),
            "kinematic": kinematic_prior_path(obs, class_id, pred_len, compiled=compiled)}
