"""The road head: SFEM-GCN's mean paths for road vehicles, one mode per lane continuation.

Why: a mean path in each agent's own heading frame hedges between braking, turning and going
straight, because the agent's past alone cannot tell them apart; the lane ahead, its signal,
the blinkers and the car in front can. SUMO gives them exactly (:mod:`sfem_sumo.sim.road`).

What it computes, per agent on a lane (``path_count > 0``) and per continuation c (at most
:data:`~sfem_sumo.sim.road.MAX_CONTINUATIONS`, the straightest first):

1. features (:func:`road_features`, :data:`FEATURES` of them): the agent's observed speeds and
   class; its lateral offset and heading relative to the continuation's path; the lane's speed
   limit, distance to the stop line, being inside a junction; the path's heading change at
   several distances ahead; the link's signal state and time to its next switch; the blinkers
   and brake light (and whether a blinker points the path's way); the leader's gap, speed and
   closing speed; the distance to a public-transport stop ahead on the lane;
2. an MLP (ReLU) to 2T + 1 numbers (2T + 2 with the stay mode): a speed change for each future
   step (the agent's progress along the path is the cumulated ``max(v0 + dv_t, 0) * tick``), a
   lateral offset change for each step, the mode's logit (and a stay logit). The output layer
   starts at zero, so an untrained head is the lane-following constant velocity on the
   straightest continuation (:func:`sfem_sumo.road_baselines.lane_following_cv`);
3. the mode's path: those arc lengths along the continuation, offset across it;
4. with ``stay_mode``, one more mode: the agent stays at its last position (logit: the largest
   stay output over the continuations). A vehicle waiting at a stop or a red light either stays
   or leaves; one regressed path per continuation would be the average of the two, a slow creep
   that is wrong both ways;
5. with ``prior_mode``, one more mode: SFEM-GCN's own mean path (the learned prior's, from the
   agent's past alone; its logit likewise the largest of an extra output). Where the lane does
   not explain the motion (a queue creeping, a vehicle leaving its lane) the head can fall back
   on the model it extends.

The **mean path** of an agent is its most likely mode's; the mixture mean (probability-weighted)
is kept too. Samples are drawn from the mixture: each of the K samples takes a mode (stratified
over the mode probabilities) and the graph network's spread around that mode's path. Agents with
no lane (persons, vehicles off the network) keep SFEM-GCN's own mean. The head is fitted on
windows with road context (:mod:`sfem_sumo.road_data`) with the best mode's ADE plus the
cross-entropy of that mode (``sfem-sumo train-road``).
"""

from __future__ import annotations

from dataclasses import asdict, dataclass

import numpy as np
import torch
from torch import nn

from sfem_sumo.classes import NUM_CLASSES
from sfem_sumo.constants import TICK_SECONDS
from sfem_sumo.sim.road import MAX_CONTINUATIONS, PATH_SPACING_M, SIGNAL_CODES, RoadContext

#: arc distances (m) at which the path's heading change enters the features
_HEADING_AT_M = (5.0, 10.0, 20.0, 30.0, 45.0, 60.0, 80.0, 100.0)
_N_CODES = max(SIGNAL_CODES.values()) + 2  # the codes and -1 (no link)
OBS = 8
#: the columns of :func:`road_features`, in order: (group, width)
FEATURE_LAYOUT = (
    ("speeds", OBS - 1), ("class", NUM_CLASSES), ("lane", 3), ("pose", 3), ("path_heading", len(_HEADING_AT_M)),
    ("path_count", 1), ("which", MAX_CONTINUATIONS), ("signal", _N_CODES), ("signal_switch", 2), ("blinkers", 3),
    ("blinker_agrees", 2), ("leader", 4), ("stop", 2),
)
#: feature count of :func:`road_features`
FEATURES = sum(width for _, width in FEATURE_LAYOUT)
#: the first column of each group of :data:`FEATURE_LAYOUT` (the compiled features' layout)
_GROUP_STARTS = np.cumsum([0] + [width for _, width in FEATURE_LAYOUT[:-1]]).astype(np.int64)
#: feature count of the first heads (before the public-transport stop columns); a checkpoint's
#: head reads the first ``RoadHeadConfig.features`` columns, so those heads still load
FEATURES_V1 = FEATURES - 2
#: what ``RoadHeadConfig.ablate`` can leave out (ablations): name -> feature groups
ABLATIONS = {"signals": ("signal", "signal_switch"), "blinkers": ("blinkers", "blinker_agrees"), "leader": ("leader",),
             "stop": ("stop",)}


def feature_columns(groups: tuple[str, ...]) -> list[int]:
    """The column indices of some :data:`FEATURE_LAYOUT` groups."""
    return [c for (name, width), start in zip(FEATURE_LAYOUT, _GROUP_STARTS) if name in groups
            for c in range(start, start + width)]


@dataclass(frozen=True)
class RoadHeadConfig:
    """Size of the road head (stored in the checkpoint)."""

    hidden: int = 64
    layers: int = 2
    pred_len: int = 12
    #: input columns of :func:`road_features` the head reads (the first ones)
    features: int = FEATURES
    #: one more mode besides the continuations: the agent stays where it is (its logit the
    #: largest over the continuations of an extra output), so a standing vehicle's mean path is
    #: not a hedge between waiting and leaving
    stay_mode: bool = False
    #: one more mode after those: SFEM-GCN's own mean path (given to the head, not computed by it)
    prior_mode: bool = False
    #: continuations the head may take (the straightest first; 1: a single-path head, an ablation)
    continuations: int = MAX_CONTINUATIONS
    #: inputs left out (zeroed), names of :data:`ABLATIONS` (ablations)
    ablate: tuple[str, ...] = ()

    def __post_init__(self) -> None:
        object.__setattr__(self, "ablate", tuple(self.ablate))  # a checkpoint stores a list
        unknown = sorted(set(self.ablate) - set(ABLATIONS))
        if unknown or not 1 <= self.continuations <= MAX_CONTINUATIONS:
            raise ValueError(f"road head config: unknown ablation {unknown} or continuations {self.continuations}")

    @property
    def extra_modes(self) -> int:
        """Modes besides the continuations: the stay mode, then the prior's, where present."""
        return int(self.stay_mode) + int(self.prior_mode)

    @property
    def modes(self) -> int:
        """Modes per agent: the continuations, then the stay and prior modes when present."""
        return MAX_CONTINUATIONS + self.extra_modes

    def to_dict(self) -> dict:
        return asdict(self)


def _angle(v: np.ndarray) -> np.ndarray:
    return np.arctan2(v[..., 1], v[..., 0])


def _wrap(a: np.ndarray) -> np.ndarray:
    return (a + np.pi) % (2 * np.pi) - np.pi


def road_features(obs: np.ndarray, class_id: np.ndarray, road: RoadContext,
                  compiled: bool = False) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Features of every (agent, continuation), and what the path construction needs.

    Args:
        obs: (A, 8, 2) observed positions, metres, 0.4 s apart, in the same frame as ``road.paths``.
        class_id: (A,) class ids.
        road: the agents' road context.
        compiled: one compiled pass (:func:`sfem_sumo.nets.kernels.road_features`, the live
            loop's) instead of the numpy code below (the reference, and what training runs);
            equal to float32 rounding (``tests/test_road_head.py``).

    Returns:
        feats (A, C, F) float32 (zero for absent continuations); valid (A, C) bool (continuation
        present); lateral (A, C) float64 each agent's signed offset (left positive) from each
        path's start (only the present continuations' are meant to be read).
    """
    obs = np.asarray(obs, np.float64)
    A, C, H = obs.shape[0], MAX_CONTINUATIONS, len(_HEADING_AT_M)
    idx = np.minimum((np.asarray(_HEADING_AT_M) / PATH_SPACING_M).astype(int), road.paths.shape[2] - 2)
    if compiled:
        from sfem_sumo.nets.kernels import road_features as kernel

        return kernel(np.ascontiguousarray(obs[:, -OBS:]), np.asarray(class_id, np.int64), road.speed_limit,
                      road.stop_distance, road.in_junction, road.path_count, road.paths, road.path_turn,
                      road.signal_state, road.signal_switch_s, road.blinkers, road.leader_gap, road.leader_speed,
                      road.stop_ahead_m, idx.astype(np.int64), _GROUP_STARTS, FEATURES, _N_CODES, TICK_SECONDS)
    last = obs[:, -1]  # (A, 2)
    disp = np.diff(obs[:, -OBS:], axis=1)  # (A, 7, 2)
    speeds = np.hypot(disp[..., 0], disp[..., 1]) / TICK_SECONDS  # (A, 7) m/s
    valid = np.arange(C)[None, :] < road.path_count[:, None]  # (A, C)
    cols = np.concatenate([[0, 1], idx, idx + 1])
    pts = np.nan_to_num(road.paths[:, :, cols].astype(np.float64) - last[:, None, None, :])  # (A, C, 2 + 2H, 2) from the agent
    start, t0 = pts[:, :, 0], pts[:, :, 1] - pts[:, :, 0]  # (A, C, 2)
    t0 /= np.maximum(np.hypot(t0[..., 0], t0[..., 1]), 1e-9)[..., None]
    lateral = -start[..., 0] * -t0[..., 1] - start[..., 1] * t0[..., 0]  # (A, C) the agent's offset, left positive
    ang0 = _angle(t0)  # (A, C)
    heading = _angle(disp[:, -1] + disp[:, -2])  # (A,) direction of motion
    moving = speeds[:, -2:].mean(1) > 0.5
    rel = np.where(moving[:, None], _wrap(heading[:, None] - ang0), 0.0)  # (A, C)
    seg = pts[:, :, 2 + H:] - pts[:, :, 2 : 2 + H]  # (A, C, H, 2)
    bl = road.blinkers.astype(np.int64)
    left, right, brake = (bl & 2) > 0, (bl & 1) > 0, (bl & 8) > 0  # (A,)
    path_turn = np.nan_to_num(road.path_turn.astype(np.float64))  # (A, C)
    gap = road.leader_gap.astype(np.float64)
    has_leader = np.isfinite(gap)
    lead_v = np.nan_to_num(road.leader_speed.astype(np.float64))
    switch = np.nan_to_num(np.clip(road.signal_switch_s.astype(np.float64), 0, 60), nan=-1.0)  # (A, C)
    feats = np.zeros((A, C, FEATURES), np.float32)
    put = _Columns(feats)
    # per agent, the same for each continuation
    put(speeds[:, None, :] / 10.0, "speeds")
    onehot = np.zeros((A, NUM_CLASSES))
    onehot[np.arange(A), np.asarray(class_id, np.int64)] = 1.0
    put(onehot[:, None, :], "class")
    put(np.stack([np.nan_to_num(road.speed_limit.astype(np.float64)) / 10.0,
                  np.clip(np.nan_to_num(road.stop_distance.astype(np.float64), nan=100.0), 0, 100) / 50.0,
                  road.in_junction.astype(np.float64)], 1)[:, None, :], "lane")
    # per continuation
    put(np.stack([np.clip(lateral, -5, 5) / 2.0, np.sin(rel), np.cos(rel)], -1), "pose")
    put(_wrap(_angle(seg) - ang0[..., None]), "path_heading")  # the path's heading change ahead
    put((road.path_count[:, None, None] / C).astype(np.float64), "path_count")
    put(np.eye(C)[None], "which")  # which continuation (the straightest first)
    code = np.clip(road.signal_state.astype(np.int64) + 1, 0, _N_CODES - 1)  # (A, C): -1 -> 0
    signal = np.zeros((A, C, _N_CODES))
    np.put_along_axis(signal, code[..., None], 1.0, axis=2)
    put(signal, "signal")
    put(np.stack([switch / 30.0, (switch >= 0).astype(np.float64)], -1), "signal_switch")
    put(np.stack([left, right, brake], -1)[:, None, :].astype(np.float64), "blinkers")
    agree = (left[:, None] & (path_turn > 0.3)) | (right[:, None] & (path_turn < -0.3))
    disagree = (left[:, None] & (path_turn < -0.3)) | (right[:, None] & (path_turn > 0.3)) | \
        ((left | right)[:, None] & (np.abs(path_turn) <= 0.3))
    put(np.stack([agree, disagree], -1).astype(np.float64), "blinker_agrees")
    put(np.stack([has_leader, np.clip(np.nan_to_num(gap, nan=100.0), 0, 100) / 50.0, lead_v / 10.0,
                  np.where(has_leader, speeds[:, -1] - lead_v, 0.0) / 10.0], 1)[:, None, :], "leader")
    stop = road.stop_ahead_m.astype(np.float64)
    near_stop = np.isfinite(stop) & (stop <= 100.0)
    put(np.stack([near_stop, np.where(near_stop, stop, 100.0) / 50.0], 1)[:, None, :], "stop")  # a stop ahead on the lane
    assert put.at == FEATURES, (put.at, FEATURES)
    feats[~valid] = 0.0
    return feats, valid, lateral


class _Columns:
    """Writes consecutive feature columns of a (A, C, F) array (broadcasting over A and C)."""

    def __init__(self, out: np.ndarray) -> None:
        self.out, self.at, self.group = out, 0, 0

    def __call__(self, values: np.ndarray, name: str) -> None:
        n = values.shape[-1]
        assert FEATURE_LAYOUT[self.group] == (name, n), (FEATURE_LAYOUT[self.group], name, n)
        self.out[..., self.at : self.at + n] = values
        self.at += n
        self.group += 1


class RoadHead(nn.Module):
    """The per-(agent, continuation) MLP of the module docstring."""

    def __init__(self, cfg: RoadHeadConfig = RoadHeadConfig()) -> None:
        super().__init__()
        self.cfg = cfg
        layers, width = [], cfg.features
        for _ in range(cfg.layers):
            layers += [nn.Linear(width, cfg.hidden), nn.ReLU()]
            width = cfg.hidden
        self.body = nn.Sequential(*layers)
        self.out = nn.Linear(width, 2 * cfg.pred_len + 1 + cfg.extra_modes)
        nn.init.zeros_(self.out.weight)
        nn.init.zeros_(self.out.bias)
        self._ablated = feature_columns(tuple(g for a in cfg.ablate for g in ABLATIONS[a]))
        if cfg.extra_modes:  # an untrained head is still the lane-following CV (the extra modes unlikely)
            nn.init.constant_(self.out.bias[2 * cfg.pred_len + 1 :], -4.0)

    def forward(self, feats: torch.Tensor, valid: torch.Tensor | None = None,
                present_only: bool = False) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
        """(A, C, F) -> speed changes (A, C, T) m/s, lateral changes (A, C, T) m, logits (A, M).

        M is :attr:`RoadHeadConfig.modes`: the C continuations' logits (``-inf`` where ``valid``,
        (A, C) bool, says a continuation is absent), then the stay and prior modes', each the
        largest of its output over the present continuations. ``present_only`` (inference, with
        ``valid``): the MLP runs on the present continuations' rows alone (about half of them on a
        city tick); the absent ones get zero speed and lateral changes, which no output reads."""
        feats = feats[..., : self.cfg.features]
        if self.cfg.ablate:
            feats = feats.clone()
            feats[..., self._ablated] = 0.0
        if self.cfg.continuations < feats.shape[1]:
            keep = torch.arange(feats.shape[1]) < self.cfg.continuations  # (C,)
            valid = keep[None, :] if valid is None else valid & keep[None, :]
            valid = valid.expand(feats.shape[0], -1)
        if present_only and valid is not None:
            A, C, F = feats.shape
            rows = torch.from_numpy(np.flatnonzero(valid.reshape(-1).numpy()))  # (R,) present (agent, continuation) rows
            y = feats.new_zeros((A * C, self.out.out_features))
            y = y.index_copy_(0, rows, self.out(self.body(feats.reshape(A * C, F).index_select(0, rows))))
            y = y.view(A, C, -1)  # (A, C, 2T + 1 [+ 1])
        else:
            y = self.out(self.body(feats))  # (A, C, 2T + 1 [+ 1])
        T = self.cfg.pred_len
        logit = y[..., 2 * T]
        if valid is not None:
            logit = logit.masked_fill(~valid, float("-inf"))
        extras = []
        for j in range(self.cfg.extra_modes):
            out = y[..., 2 * T + 1 + j] if valid is None else y[..., 2 * T + 1 + j].masked_fill(~valid, float("-inf"))
            extras.append(out.max(1, keepdim=True).values)  # (A, 1)
        if extras:
            logit = torch.cat([logit, *extras], dim=1)
        return y[..., :T] * 2.0, y[..., T : 2 * T], logit


def head_paths(head: RoadHead, obs: torch.Tensor, paths: torch.Tensor, lateral: torch.Tensor,
               feats: torch.Tensor, valid: torch.Tensor, prior: torch.Tensor | None = None) -> tuple[torch.Tensor, torch.Tensor]:
    """Every mode's positions (A, M, T, 2) and masked logits (A, M) (:meth:`RoadHead.forward`):
    the continuations' :func:`mode_paths`, then the stay mode's (the last observed position) and
    the prior mode's (``prior``, (A, T, 2): SFEM-GCN's mean path in the frame of ``obs``)."""
    dv, dlat, logit = head(feats, valid)
    pts = mode_paths(obs, paths, lateral, dv, dlat)  # (A, C, T, 2)
    return torch.cat([pts, *_extra_paths(head.cfg, obs[:, -1], prior, pts.shape[2])], dim=1), logit


def _relative_prior(cfg: RoadHeadConfig, prior, on: np.ndarray, origin: np.ndarray) -> np.ndarray | None:
    """(n, T, 2) float32 the prior mode's paths (SFEM-GCN's mean, ``prior`` (A, T, 2)) of the rows
    ``on`` relative to their ``origin`` (n, 2); ``None`` for a head without a prior mode."""
    if prior is None or not cfg.prior_mode:
        return None
    return (np.asarray(prior)[on, : cfg.pred_len] - origin[:, None, :]).astype(np.float32)


def _extra_paths(cfg: RoadHeadConfig, last, prior, steps: int) -> list:
    """The stay and prior modes' paths, (A, 1, T, 2) each (torch tensors or numpy arrays)."""
    out = []
    if cfg.stay_mode:
        out.append(last[:, None, None, :].expand(-1, 1, steps, -1) if isinstance(last, torch.Tensor)
                   else np.broadcast_to(last[:, None, None, :], (len(last), 1, steps, 2)))
    if cfg.prior_mode:
        if prior is None:
            raise ValueError("this road head has a prior mode: pass SFEM-GCN's mean paths (prior)")
        out.append(prior[:, None])
    return out


def mode_paths(obs: torch.Tensor, paths: torch.Tensor, lateral: torch.Tensor, dv: torch.Tensor,
               dlat: torch.Tensor) -> torch.Tensor:
    """Each mode's positions (A, C, T, 2), differentiable in ``dv`` and ``dlat``.

    Args:
        obs: (A, 8, 2) observed positions; paths: (A, C, P, 2) (absent ones zero-filled, or NaN
        when no gradient is needed: their modes come out NaN);
        lateral: (A, C) offsets from each path's start; dv, dlat: (A, C, T) head outputs.
    """
    A, C, P, _ = paths.shape
    T = dv.shape[-1]
    step = obs[:, -1] - obs[:, -2]  # (A, 2)
    v0 = torch.sqrt((step * step).sum(-1) + 1e-12) / TICK_SECONDS  # (A,) m/s
    first = paths[:, :, 1] - paths[:, :, 0]
    t0 = first / torch.sqrt((first * first).sum(-1, keepdim=True) + 1e-12)  # (A, C, 2)
    off = obs[:, None, -1] - paths[:, :, 0]  # (A, C, 2)
    ahead = torch.clamp(torch.nan_to_num((off * t0).sum(-1)), min=0.0)  # (A, C); NaN paths (absent) give 0
    progress = torch.cumsum(torch.relu(v0[:, None, None] + dv) * TICK_SECONDS, dim=-1)  # (A, C, T)
    s = ahead[..., None] + progress  # (A, C, T) metres along the path
    u = s / PATH_SPACING_M
    k = torch.clamp(torch.floor(u).long(), min=0, max=P - 2)  # (A, C, T)
    f = (u - k)[..., None]
    at = k[..., None].expand(A, C, T, 2)
    a = torch.gather(paths, 2, at)  # (A, C, T, 2) the point before, and after
    b = torch.gather(paths, 2, at + 1)
    seg = b - a
    tangent = seg / torch.sqrt((seg * seg).sum(-1, keepdim=True) + 1e-12)
    normal = torch.stack([-tangent[..., 1], tangent[..., 0]], dim=-1)
    return a + f * seg + (lateral[..., None] + dlat)[..., None] * normal


@dataclass(frozen=True)
class RoadModes:
    """The road head's modes for A agents (metres, the frame of the inputs).

    Attributes:
        paths: (A, M, T, 2) each mode's positions (the C continuations, then the stay and prior
        modes when the head has them); prob: (A, M) mode probabilities (0 for absent continuations);
        on_road: (A,) agents the head predicts (a lane ahead known)."""

    paths: np.ndarray
    prob: np.ndarray
    on_road: np.ndarray

    @property
    def best(self) -> np.ndarray:
        """(A,) index of each agent's most likely mode."""
        return self.prob.argmax(1)

    def mean(self) -> np.ndarray:
        """(A, T, 2) the most likely mode's path."""
        return self.paths[np.arange(len(self.paths)), self.best]

    def mixture_mean(self) -> np.ndarray:
        """(A, T, 2) the probability-weighted mean of the modes (absent modes, probability 0 and
        NaN paths, left out; NaN for the agents the head does not predict)."""
        present = self.prob > 0.0  # (A, M)
        weighted = np.where(present[:, :, None, None], self.prob[:, :, None, None] * self.paths, 0.0).sum(1)
        return np.where(present.any(1)[:, None, None], weighted, np.nan)


def predict_modes(head: RoadHead, obs: np.ndarray, class_id: np.ndarray, road: RoadContext,
                  compiled: bool = True, prior: np.ndarray | None = None) -> RoadModes:
    """The road head on live arrays (no grad); agents without a lane get zero probabilities and
    NaN mode paths. Paths are built relative to each agent's position (float32 stays exact far
    from the network's origin) and shifted back. ``compiled``: the continuations' paths in one
    compiled pass (:func:`sfem_sumo.nets.kernels.road_mode_paths`); else :func:`head_paths`, the
    training's torch code (the reference; equal to float32 rounding, ``tests/test_road_head.py``).
    ``prior``: (A, T, 2) SFEM-GCN's mean paths, the prior mode's (needed when the head has one)."""
    obs = np.asarray(obs, np.float64)
    A, M, T = obs.shape[0], head.cfg.modes, head.cfg.pred_len
    on = np.flatnonzero(road.path_count > 0)
    paths_out = np.full((A, M, T, 2), np.nan)
    prob = np.zeros((A, M))
    if len(on):
        sub = road.take(on)
        feats, valid, lateral = road_features(obs[on], np.asarray(class_id)[on], sub, compiled=compiled)
        origin = obs[on, -1]  # (n, 2)
        rel_obs = (obs[on] - origin[:, None, :]).astype(np.float32)  # (n, 8, 2)
        rel_paths = sub.paths - origin[:, None, None, :].astype(np.float32)  # (n, C, P, 2), NaN for absent ones
        rel_prior = _relative_prior(head.cfg, prior, on, origin)
        with torch.no_grad():
            if compiled:
                from sfem_sumo.nets.kernels import road_mode_paths

                dv, dlat, logit = head(torch.from_numpy(feats), torch.from_numpy(valid))
                pts = road_mode_paths(rel_obs[:, -1], rel_obs[:, -2], np.ascontiguousarray(rel_paths, np.float32),
                                      lateral.astype(np.float32), dv.numpy(), dlat.numpy(), PATH_SPACING_M, TICK_SECONDS)
                pts = np.concatenate([pts, *_extra_paths(head.cfg, rel_obs[:, -1], rel_prior, T)], axis=1)  # (n, M, T, 2)
            else:
                pts, logit = head_paths(head, torch.from_numpy(rel_obs), torch.from_numpy(rel_paths),
                                        torch.from_numpy(lateral.astype(np.float32)), torch.from_numpy(feats), torch.from_numpy(valid),
                                        None if rel_prior is None else torch.from_numpy(rel_prior))
                pts = pts.numpy()
            prob[on] = torch.softmax(logit, dim=1).numpy()  # (n, M)
        pts = pts.astype(np.float64) + origin[:, None, None, :]  # (n, M, T, 2)
        pts[:, :MAX_CONTINUATIONS][~valid] = np.nan
        paths_out[on] = pts
    return RoadModes(paths=paths_out, prob=prob, on_road=road.path_count > 0)


def mode_of_samples(prob: np.ndarray, k: int) -> np.ndarray:
    """(k, A) the mode each of the k samples takes: stratified over each agent's mode probabilities
    (sample j takes the mode whose cumulative probability first exceeds (j + 0.5) / k), so the
    share of samples per mode follows the probabilities as closely as k allows."""
    cum = np.cumsum(prob, axis=1)  # (A, C)
    q = (np.arange(k) + 0.5) / k  # (k,)
    mode = (q[:, None, None] > cum[None, :, :]).sum(-1)  # (k, A)
    return np.minimum(mode, prob.shape[1] - 1)


def live_road_outputs(head: RoadHead, obs: np.ndarray, class_id: np.ndarray, road: RoadContext,
                      base_mean: np.ndarray, samples: np.ndarray,
                      prior: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The live loop's road stage (:meth:`sfem_sumo.predict.Predictor.predict` with road context):
    what :func:`predict_modes` followed by moving the samples onto their modes gives, with the
    features, the head's MLP on the present continuations only, and the modes, means and samples in one
    compiled pass (:func:`sfem_sumo.nets.kernels.road_live_outputs`; equal to that reference to
    float32 rounding, ``tests/test_road_head.py``).

    Args:
        obs: (A, 8, 2) observed positions; class_id: (A,); road: the agents' road context.
        base_mean: (A, T, 2) float64 the graph network's mean paths (kept off the lanes).
        samples: (K, A, T, 2) float32 its samples: moved onto the modes **in place**.
        prior: (A, T, 2) SFEM-GCN's mean paths for a head with a prior mode.

    Returns:
        mean (A, T, 2) (the most likely mode's path on a lane), mixture mean (A, T, 2), mode
        probabilities (A, M) (0 off the lanes).
    """
    from sfem_sumo.nets.kernels import road_live_outputs

    obs = np.asarray(obs, np.float64)
    A, M, T = obs.shape[0], head.cfg.modes, head.cfg.pred_len
    on = np.flatnonzero(road.path_count > 0)
    prob = np.zeros((A, M))
    if not len(on):
        return np.array(base_mean, np.float64), np.array(base_mean, np.float64), prob
    sub = road.take(on)
    feats, valid, lateral = road_features(obs[on], np.asarray(class_id)[on], sub, compiled=True)
    origin = obs[on, -1]  # (n, 2)
    prev = (obs[on, -2] - origin).astype(np.float32)  # (n, 2) the last position is the origin
    with torch.no_grad():
        dv, dlat, logit = head(torch.from_numpy(feats), torch.from_numpy(valid), present_only=True)
        prob_on = torch.softmax(logit, dim=1).numpy().astype(np.float64)  # (n, M)
    rel_last = np.zeros((len(on), 2), np.float32)
    extra = _extra_paths(head.cfg, rel_last, _relative_prior(head.cfg, prior, on, origin), T)
    extra = np.ascontiguousarray(np.concatenate(extra, axis=1), np.float32) if extra else np.zeros((len(on), 0, T, 2), np.float32)
    mean, mixture = road_live_outputs(on.astype(np.int64), np.ascontiguousarray(origin), prev, sub.paths,
                                      lateral.astype(np.float32), dv.numpy(), dlat.numpy(), extra, prob_on,
                                      PATH_SPACING_M, TICK_SECONDS, np.ascontiguousarray(base_mean, np.float64), samples)
    prob[on] = prob_on
    return mean, mixture, prob
