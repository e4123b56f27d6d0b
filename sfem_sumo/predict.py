"""From observed positions to predicted futures, in data units.

:func:`predict_batch` turns the network's Gaussian displacement parameters into positions
(mean and K samples) for padded batches (training's validation, ``evaluate``); :class:`Predictor`
does the same for live agents in metres (the SUMO loop and the plugin).
"""

from __future__ import annotations

import dataclasses
import math
import time
import warnings
from dataclasses import dataclass

import numpy as np
import torch

from sfem_sumo.constants import HORIZON_STEPS, OBS_STEPS, TICK_SECONDS
from sfem_sumo.data.batching import Batch, batch_from_arrays
from sfem_sumo.errors import UserError
from sfem_sumo.nets.gaussian import (
    DEFAULT_SAMPLING,
    QUASI_RANDOM,
    gaussian_nll,
    resolve_sampling,
    sample_displacements,
    sample_paths,
)
from sfem_sumo.rng import NormalStream
from sfem_sumo.stages import StageClock


@dataclass(frozen=True)
class Prediction:
    """Predicted futures of a padded batch, data units.

    Attributes:
        mean: (B, T_pred, N, 2) positions of the mean displacements, accumulated.
        samples: (K, B, T_pred, N, 2) sampled positions (K may be 0).
        raw: (B, T_pred, N, 5) the network's raw Gaussian parameters (model units).
    """

    mean: torch.Tensor
    samples: torch.Tensor
    raw: torch.Tensor


def predict_batch(
    model: torch.nn.Module,
    batch: Batch,
    n_samples: int,
    generator: torch.Generator | None = None,
    sampling: str = DEFAULT_SAMPLING,
    calibration=None,
    independent_draws: bool = False,
) -> Prediction:
    """Run the model on a batch (no grad) and integrate displacements from the last observation.

    ``sampling``: how the K paths' normals are tied over time (see
    :data:`sfem_sumo.nets.gaussian.SAMPLING_SCHEMES`); ``calibration``: the checkpoint's
    :class:`~sfem_sumo.nets.calibration.RadialCalibration` (needed by ``calibrated``)."""
    scale = model.cfg.coord_scale
    with torch.no_grad():
        raw = model(batch.obs, batch.class_id, batch.mask)  # (B, T, N, 5)
        last = batch.obs[:, -1:]  # (B, 1, N, 2)
        mean = last + torch.cumsum(raw[..., :2], dim=1) * scale
        if n_samples > 0:
            disp = sample_displacements(raw, n_samples, generator, sampling, calibration, batch.class_id,
                                        independent_draws=independent_draws)  # (K, B, T, N, 2)
            samples = last[None] + torch.cumsum(disp, dim=2) * scale
        else:
            samples = mean.new_zeros((0, *mean.shape))
    return Prediction(mean=mean, samples=samples, raw=raw)


def future_displacements(batch: Batch, scale: float) -> torch.Tensor:
    """(B, T_pred, N, 2) true per-step future displacements in model units (the NLL's target)."""
    full = torch.cat([batch.obs[:, -1:], batch.fut], dim=1)
    return (full[:, 1:] - full[:, :-1]) / scale


def batch_nll(raw: torch.Tensor, batch: Batch, scale: float) -> torch.Tensor:
    """(B, N) mean NLL over future steps per agent (0 at padding)."""
    nll = gaussian_nll(raw, future_displacements(batch, scale))  # (B, T, N)
    return nll.mean(1) * batch.mask


# --------------------------------------------------------------------------------------------
# Live prediction in metres at 0.4 s ticks (the SUMO loop and the plugin)


def _interp_matrix(t_out: np.ndarray, t_in: np.ndarray) -> np.ndarray:
    """(len(t_out), len(t_in)) linear-interpolation weights; ``t_in`` ascending, no extrapolation
    beyond its ends (rows outside are NaN)."""
    W = np.zeros((len(t_out), len(t_in)))
    for r, t in enumerate(t_out):  # tiny (<= 20 rows), computed once per predictor
        if t < t_in[0] - 1e-9 or t > t_in[-1] + 1e-9:
            W[r] = np.nan
            continue
        k = int(np.clip(np.searchsorted(t_in, t, side="right") - 1, 0, len(t_in) - 2))
        w = (t - t_in[k]) / (t_in[k + 1] - t_in[k])
        w = min(max(w, 0.0), 1.0)
        W[r, k], W[r, k + 1] = 1.0 - w, w
    return W


@dataclass(frozen=True)
class LivePrediction:
    """Predictions for A agents at the next ``horizon`` ticks, metres.

    Attributes:
        mean: (A, horizon, 2) float64 mean prediction; NaN at ticks beyond the model's horizon.
        samples: (K, A, horizon, 2) float32 samples (NaN likewise); K may be 0.
        scene: (A,) int64 scene (neighbourhood) of each agent in the batch.
        n_scenes: number of scenes.
        n_passes: forward passes used (scenes of similar size share one).
        mixture_mean: (A, horizon, 2) the probability-weighted mean of the road head's modes
            (SFEM-GCN's mean off the lanes), or ``None`` without a road head; ``mean`` is then
            the most likely mode's path.
        mode_prob: (A, C) the road head's mode probabilities (0 off the lanes), or ``None``.
    """

    mean: np.ndarray
    samples: np.ndarray
    scene: np.ndarray
    n_scenes: int
    n_passes: int
    mixture_mean: np.ndarray | None = None
    mode_prob: np.ndarray | None = None


class Predictor:
    """A trained model predicting live road users in metres on the 0.4 s tick grid.

    Wraps a model and its :class:`~sfem_sumo.checkpoint.DataSpec`:

    - units: "m" models get metres; "px" models get ``x / meters_per_unit`` and
      ``-y / meters_per_unit`` (image rows grow downwards, SUMO's y grows north) and their output
      is mapped back. Positions are centred on each scene's mean last position first (the model
      only sees differences, so this is exact and keeps float32 precise far from the origin).
    - time step: when the model's step differs from 0.4 s, its ``obs_len`` observations are
      linearly interpolated in time from the last :attr:`history_ticks` ticks, and its predicted
      positions (plus the current one at t=0) are interpolated back to the ticks
      0.4, 0.8, ... s. Ticks later than the model's horizon (``pred_len · time_step``) are NaN:
      :attr:`valid_steps` of the :attr:`horizon` ticks are predicted.
    - scenes: up to ``max_scene`` agents form one graph (the whole scene, as in SDD training; a
      model trained on neighbourhoods always partitions, see :attr:`always_partition`); more
      are partitioned into neighbourhoods (:func:`sfem_sumo.partition.partition`, ``radius``
      metres, scenes bounded by ``max_scene`` agents; ``radius=None``: always one graph). Scenes are batched (padded) into as few forward passes as the padding cost
      allows, usually one or two.

    Example::

        p = Predictor.from_checkpoint("model/sfem_gcn_sumo.pt", samples=20)
        pred = p.predict(history_xy, class_id)   # history_xy (A, p.history_ticks, 2) metres
        pred.mean                                # (A, 12, 2) metres
    """

    def __init__(
        self,
        model: torch.nn.Module,
        data,
        samples: int = 20,
        radius: float | None = 20.0,
        max_scene: int | None = 64,
        seed: int = 0,
        horizon: int = HORIZON_STEPS,
        tick_seconds: float = TICK_SECONDS,
        obs_ticks: int = OBS_STEPS,
        jit: bool = True,
        fold: bool = True,
        flat: bool = True,
        compiled: bool = True,
        prefetch_normals: bool = True,
        sampling: str | None = None,
        calibration=None,
        road_head=None,
    ):
        if samples < 0:
            raise UserError("the number of samples must be >= 0")
        try:
            #: how the K paths' normals are tied over time (:data:`~sfem_sumo.nets.gaussian.SAMPLING_SCHEMES`);
            #: default ``calibrated`` when a ``calibration`` is given, else ``sobol``
            self.sampling = resolve_sampling(sampling, calibration)
        except ValueError as exc:
            raise UserError(str(exc)) from None
        #: the checkpoint's :class:`~sfem_sumo.nets.calibration.RadialCalibration`, or None
        self.calibration = calibration
        #: the checkpoint's :class:`~sfem_sumo.nets.road_head.RoadHead` (mean paths along the
        #: lanes, one mode per continuation, when :meth:`predict` gets road context), or None
        self.road_head = road_head
        if radius is not None and not radius > 0:
            raise UserError(f"radius must be positive, got {radius}")
        if data.units not in ("m", "px"):
            raise UserError(f"checkpoint units {data.units!r} are neither 'm' nor 'px'")
        if data.units == "px" and not data.meters_per_unit:
            raise UserError("a pixel checkpoint needs meters_per_unit to run in metres; this one has none")
        self.model = model.eval()
        self.data = data
        self.samples = int(samples)
        self.radius = radius
        self.max_scene = max_scene
        self.horizon = int(horizon)
        self.tick_seconds = float(tick_seconds)
        self.generator = torch.Generator().manual_seed(int(seed))
        #: the samples' standard normals, drawn one chunk ahead on a helper thread (``prefetch_normals``);
        #: none for ``sobol``, whose points come from ``generator`` on the calling thread (sharing
        #: one generator between two threads would make the draws depend on timing)
        pseudo_random = samples > 0 and self.sampling not in QUASI_RANDOM
        self.normals = NormalStream(self.generator, background=prefetch_normals) if pseudo_random else None
        cfg = model.cfg
        self.obs_len, self.pred_len = int(cfg.obs_len), int(cfg.pred_len)
        dt = float(data.time_step)
        self.resampled = not math.isclose(dt, self.tick_seconds, rel_tol=1e-6)
        span = (self.obs_len - 1) * dt
        self.history_ticks = max(int(obs_ticks), int(math.ceil(span / self.tick_seconds - 1e-9)) + 1)
        t_hist = (np.arange(self.history_ticks) - (self.history_ticks - 1)) * self.tick_seconds
        t_obs = (np.arange(self.obs_len) - (self.obs_len - 1)) * dt
        self._w_in = _interp_matrix(t_obs, t_hist)  # (obs_len, H)
        t_model = np.arange(self.pred_len + 1) * dt  # 0 = the current position
        t_tick = np.arange(1, self.horizon + 1) * self.tick_seconds
        self._w_out = _interp_matrix(t_tick, t_model)  # (horizon, pred_len + 1), NaN rows beyond
        self.valid_steps = int(np.isfinite(self._w_out[:, 0]).sum())
        if self.valid_steps == 0:
            raise UserError(f"the model's horizon ({self.pred_len * dt:.2f} s) is shorter than one tick")
        self._scale = 1.0 if data.units == "m" else 1.0 / float(data.meters_per_unit)
        self._flip = data.units == "px"
        self.jit = jit
        self.fold = fold
        #: use the edge-list forward when the model allows it (:mod:`sfem_sumo.nets.flat`)
        self.flat = flat
        #: the compiled kernels (:mod:`sfem_sumo.nets.kernels`) for the edge-list pass, the sampled
        #: paths, the close pairs and the live scorer; ``False``: their torch/numpy references
        self.compiled = bool(compiled)
        #: partition into radius neighbourhoods even when all agents would fit one scene
        self.always_partition = False
        #: the checkpoint's free-form ``info`` (training data, validation metrics, ...)
        self.info: dict = {}
        #: time of the last :meth:`predict`'s stages: ``graph``, ``model``, ``sampling`` (:mod:`sfem_sumo.stages`)
        self.stage_clock = StageClock()
        self._net = None  # the module called: TorchScript-frozen (jit) or the model itself
        self._flat_net = None  # FlatSFEMGCN, prepared on first use

    def _network(self) -> torch.nn.Module:
        """The model for inference, built once: width-1 convolutions batch-folded (``fold``),
        then traced and frozen (``jit``: fewer Python calls per forward). The result is checked
        against the model itself on a probe batch of other shapes; the model is used when they
        differ or anything fails."""
        if self._net is not None:
            return self._net
        self._net = self.model
        if not (self.fold or self.jit):
            return self._net
        g = torch.Generator().manual_seed(0)
        obs = torch.randn((3, self.obs_len, 5, 2), generator=g).cumsum(1)
        cls = torch.randint(0, int(getattr(self.model.cfg, "num_classes", 1)), (3, 5), generator=g)
        mask = torch.ones((3, 5), dtype=torch.bool)
        mask[1, 3:] = False
        probe = (obs[:2, :, :4], cls[:2, :4], mask[:2, :4])
        try:
            with warnings.catch_warnings(), torch.no_grad():
                warnings.simplefilter("ignore")
                net = _fold_convolutions(self.model) if self.fold else self.model
                if self.jit:
                    net = torch.jit.freeze(torch.jit.trace(net, (obs, cls, mask), check_trace=False))
                if torch.allclose(net(*probe), self.model(*probe), atol=1e-4, rtol=1e-4):
                    self._net = net
        except Exception:  # any tracing problem: the model as it is
            self._net = self.model
        return self._net

    @classmethod
    def from_checkpoint(cls, path, device: str = "cpu", **kwargs) -> Predictor:
        """Load a checkpoint (:func:`~sfem_sumo.checkpoint.load_checkpoint`) and wrap it."""
        from sfem_sumo.checkpoint import load_checkpoint

        ckpt = load_checkpoint(path, device)
        if not hasattr(ckpt.model, "cfg") or not hasattr(ckpt.model.cfg, "obs_len"):
            raise UserError(f"{path}: model {ckpt.model_name} has no trajectory config")
        predictor = cls(ckpt.model, ckpt.data, calibration=ckpt.calibration, road_head=ckpt.road_head, **kwargs)
        predictor.info = dict(ckpt.info)
        # A model trained on radius neighbourhoods (``sfem-sumo train --scene-radius``) always
        # predicts on neighbourhoods, as it was trained; one trained on whole scenes (SDD) sees
        # whole scenes up to ``max_scene`` agents.
        predictor.always_partition = predictor.info.get("data", {}).get("scene_radius") is not None
        return predictor

    @property
    def units_note(self) -> str:
        """One paragraph on how metres and ticks map to the model's units and steps."""
        d = self.data
        if d.units == "m":
            units = "model in metres: SUMO coordinates used directly (centred per scene)"
        else:
            units = (
                f"model in pixels: x_px = x_m / {d.meters_per_unit:g}, y_px = -y_m / {d.meters_per_unit:g} "
                "(image y grows downwards), centred per scene; predictions mapped back to metres"
            )
        if not self.resampled:
            step = f"time step {d.time_step:g} s = the 0.4 s tick: {self.obs_len} ticks observed, {self.pred_len} predicted"
        else:
            step = (
                f"time step {d.time_step:.4g} s != 0.4 s: the {self.obs_len} observations are linearly interpolated "
                f"from the last {self.history_ticks} ticks and predictions interpolated back to 0.4 s ticks"
            )
        if self.valid_steps < self.horizon:
            step += (
                f"; the model's horizon ({self.pred_len * d.time_step:.2f} s) covers {self.valid_steps} of "
                f"{self.horizon} ticks: later ticks are not predicted (NaN) and not scored for the model"
            )
        return f"{units}; {step}"

    @property
    def graph_note(self) -> str:
        """One sentence on how agents are grouped into graphs and which forward pass runs."""
        r = self.interaction_radius_m
        forward = (
            "one edge-list forward pass over all agents" if self._use_flat()
            else "padded forward passes, scenes of similar size batched together"
        )
        if r is not None:
            return (
                f"model with a {r:g} m interaction radius: scenes are the connected components of its own graph "
                f"(agents closer than {r:g} m at the last tick, chained), so they give exactly the predictions of "
                f"one graph over all agents; {forward}"
            )
        if self.radius is None:
            scenes = "all agents of a tick form one graph"
        elif self.always_partition:
            scenes = f"agents are split into {self.radius:g} m neighbourhoods (as in training) of at most {self.max_scene} agents"
        else:
            scenes = (f"up to {self.max_scene} agents form one graph, more are split into {self.radius:g} m neighbourhoods"
                      if self.max_scene is not None else "all agents of a tick form one graph")
        return (
            f"{scenes}; the model has edges at any distance, so neighbourhoods change its predictions "
            f"compared with one graph; {forward}"
        )

    # ----------------------------------------------------------------- prediction

    def scenes(self, last_xy: np.ndarray) -> np.ndarray:
        """(A,) scene label of each agent from its last position (metres).

        Up to ``max_scene`` agents in all are one scene (the whole scene, as in SDD training);
        more are partitioned into radius neighbourhoods of at most ``max_scene`` agents. With
        :attr:`always_partition` (models trained on neighbourhoods) the radius always applies.
        A model with an ``interaction_radius`` gets the connected components of its own graph
        (agents closer than that radius, chained), whatever their size: its predictions are then
        exactly those of one graph over all agents.
        """
        from sfem_sumo.partition import partition

        n = len(last_xy)
        if self.interaction_radius_m is not None:  # the model's own graph: components are exact
            return self._components(last_xy)[0]
        small = self.max_scene is not None and n <= self.max_scene and not self.always_partition
        if self.radius is None or small:
            return np.zeros(n, dtype=np.int64)
        return partition(last_xy, self.radius, self.max_scene)

    def predict(
        self, history_xy: np.ndarray, class_id: np.ndarray, scene: np.ndarray | None = None, road=None
    ) -> LivePrediction:
        """Predict A agents from their last :attr:`history_ticks` tick positions.

        Args:
            history_xy: (A, H, 2) metres, oldest first, H >= :attr:`history_ticks` (the last
                :attr:`history_ticks` are used); consecutive 0.4 s ticks.
            class_id: (A,) int class ids.
            scene: (A,) scene labels, or ``None`` to partition with :meth:`scenes`.
            road: the agents' :class:`~sfem_sumo.sim.road.RoadContext` (rows as ``history_xy``);
                with a :attr:`road_head`, agents on a lane get its modes (:meth:`_on_road`).
        """
        clock = self.stage_clock
        clock.start()
        history_xy = np.asarray(history_xy, dtype=np.float64)
        A = history_xy.shape[0]
        K, T = self.samples, self.horizon
        if A == 0:
            return LivePrediction(np.empty((0, T, 2)), np.empty((K, 0, T, 2)), np.empty(0, np.int64), 0, 0)
        if history_xy.shape[1] < self.history_ticks:
            raise ValueError(f"need {self.history_ticks} ticks of history, got {history_xy.shape[1]}")
        hist = history_xy[:, -self.history_ticks :]  # (A, H, 2)
        last = hist[:, -1]  # (A, 2)
        pairs = None  # close pairs (i < j) of a radius model, computed once for scenes and edges
        if scene is None and self.interaction_radius_m is not None:
            scene, pairs = self._components(last)  # labels 0..S-1 already
        else:
            scene = self.scenes(last) if scene is None else np.asarray(scene, dtype=np.int64)
            _, scene = np.unique(scene, return_inverse=True)
            scene = scene.reshape(A)
        n_scenes = int(scene.max()) + 1
        counts = np.bincount(scene, minlength=n_scenes)
        origin = np.stack(
            [np.bincount(scene, last[:, c], n_scenes) / counts for c in range(2)], axis=1
        )  # (S, 2) scene centre
        local = hist - origin[scene][:, None, :]  # (A, H, 2) metres, centred
        if self.resampled:
            local = np.matmul(self._w_in, local)  # (A, obs_len, 2)
        obs = local * self._scale
        if self._flip:
            obs = obs * np.array([1.0, -1.0])
        class_id = np.asarray(class_id, dtype=np.int64)
        obs32 = obs.astype(np.float32)
        if self._use_flat():
            raw = self._raw_flat(obs32, class_id, scene, last, pairs)  # (A, P, 5)
            n_passes = 1
        else:
            clock.mark("graph")
            raw, n_passes = self._raw_padded(obs32, class_id, scene, counts)  # (A, P, 5)
        clock.mark("model")
        # model units -> data units, integrated from the last observation
        coord_scale = self.model.cfg.coord_scale
        cur = torch.from_numpy(obs32[:, -1])  # (A, 2)
        mean_m = (cur[:, None, :] + torch.cumsum(raw[..., :2], dim=1) * coord_scale).numpy()  # (A, P, 2)
        identity = not self._flip and self._scale == 1.0
        same_grid = not self.resampled and self.pred_len >= T
        if K:
            # metres models on the tick grid: paths start straight at SUMO coordinates
            start = cur + torch.from_numpy(origin[scene].astype(np.float32)) if identity and same_grid else cur
            samp_m = sample_paths(
                raw[:, :T] if same_grid else raw, K, self.generator, coord_scale, start, self.normals, self.sampling,
                self.calibration, torch.from_numpy(class_id), compiled=self.compiled,
            ).numpy()
        else:
            samp_m = np.zeros((0, A, self.pred_len, 2), dtype=np.float32)
        shift = origin[scene]  # (A, 2) float64
        factor = (np.array([1.0, -1.0]) if self._flip else np.ones(2)) / self._scale
        if same_grid:  # the first T steps as they are
            mean_out = (mean_m[:, :T] if identity else mean_m[:, :T] * factor) + shift[:, None, :]
            if identity or not K:
                samp_out = samp_m[:, :, :T]  # already shifted
            else:
                samp_out = samp_m[:, :, :T] * factor.astype(np.float32) + shift.astype(np.float32)[None, :, None, :]
        else:
            cur = obs[:, -1].astype(np.float32)  # (A, 2) current position, model units (the mean's start)
            mean_full = np.concatenate([cur[:, None], mean_m], axis=1)  # (A, P+1, 2)
            mean_out = np.matmul(self._w_out, mean_full) * factor + shift[:, None, :]
            samp_full = np.concatenate([np.broadcast_to(cur[None, :, None], (K, A, 1, 2)), samp_m], axis=2)
            w = self._w_out.astype(np.float32)
            samp_out = np.matmul(w, samp_full) * factor.astype(np.float32) + shift.astype(np.float32)[None, :, None, :]
        clock.mark("sampling")
        if self.road_head is not None and road is not None and self.valid_steps == T:
            return self._on_road(history_xy[:, -8:], class_id, road, LivePrediction(mean_out, samp_out, scene, n_scenes, n_passes))
        return LivePrediction(mean_out, samp_out, scene, n_scenes, n_passes)

    def _on_road(self, obs: np.ndarray, class_id: np.ndarray, road, pred: LivePrediction) -> LivePrediction:
        """The road head's modes for the agents on a lane: the most likely mode as the mean, the
        mixture mean kept, and each sample moved onto the mode it draws (stratified over the mode
        probabilities) with the graph network's spread around it."""
        from sfem_sumo.nets.road_head import live_road_outputs, mode_of_samples, predict_modes

        if self.compiled:  # one compiled pass (the reference below, to float32 rounding)
            samples = np.ascontiguousarray(pred.samples, np.float32)  # (K, A, T, 2), moved in place
            mean, mixture, prob = live_road_outputs(self.road_head, obs, class_id, road, pred.mean, samples, prior=pred.mean)
            self.stage_clock.mark("road")
            return dataclasses.replace(pred, mean=mean, samples=samples, mixture_mean=mixture, mode_prob=prob)
        modes = predict_modes(self.road_head, obs, class_id, road, compiled=self.compiled, prior=pred.mean)
        on = modes.on_road  # (A,)
        mean = np.where(on[:, None, None], modes.mean(), pred.mean)
        mixture = np.where(on[:, None, None], modes.mixture_mean(), pred.mean)
        samples = pred.samples
        if len(samples) and on.any():
            # each sample's move from the graph network's mean onto its mode (0 off the lanes)
            move = np.where(on[:, None, None, None], modes.paths - pred.mean[:, None], 0.0).astype(samples.dtype)  # (A, C, T, 2)
            pick = mode_of_samples(modes.prob, len(samples))  # (K, A)
            samples = samples + move[np.arange(len(on))[None, :], pick]  # (K, A, T, 2)
        self.stage_clock.mark("road")
        return dataclasses.replace(pred, mean=mean, samples=samples, mixture_mean=mixture, mode_prob=modes.prob)

    def _components(self, last_xy: np.ndarray) -> tuple[np.ndarray, tuple[np.ndarray, np.ndarray]]:
        """Components of a radius model's graph at ``last_xy`` (metres): (A,) labels 0..S-1 and
        the close pairs ``(i, j)``, i < j, they were made of (the graph's edges)."""
        from sfem_sumo.partition import close_pairs, union_find

        pairs = close_pairs(last_xy, self.interaction_radius_m, compiled=self.compiled)
        return union_find(len(last_xy), *pairs), pairs

    def warm_up(self) -> float:
        """Compile (or load from numba's cache) the kernels this predictor uses, on a tiny made-up
        tick, so that the first real tick does not pay for it; returns the seconds it took.

        The run's random draws are untouched: the samples are drawn from a throwaway generator.
        Nothing to do with ``compiled=False``."""
        t0 = time.perf_counter()
        if not self.compiled:
            return 0.0
        steps = np.arange(self.history_ticks, dtype=np.float64)[None, :, None]  # (1, H, 1)
        start = np.array([[0.0, 0.0], [3.0, 1.0], [60.0, 0.0]])  # two close agents, one far off
        hist = start[:, None, :] + steps * np.array([1.0, 0.2])  # (3, H, 2) metres, moving
        own, self.generator = self.generator, torch.Generator().manual_seed(0)
        own_normals, self.normals = self.normals, None
        try:
            pred = self.predict(hist, np.array([2, 0, 1]))
        finally:
            self.generator, self.normals = own, own_normals
        if pred.samples.shape[0]:  # the live scorer's sample errors
            from sfem_sumo.nets.kernels import path_errors

            path_errors(pred.samples, np.ascontiguousarray(pred.mean[:, : self.valid_steps], dtype=np.float32),
                        self.valid_steps)
        if self.road_head is not None and hist.shape[1] >= 8:  # the road head's kernels: one agent on a straight lane
            from sfem_sumo.nets.road_head import predict_modes
            from sfem_sumo.sim.road import PATH_POINTS, PATH_SPACING_M, RoadContext

            road = RoadContext.empty(1)
            road.path_count[:] = 1
            road.paths[0, 0, :, 0] = np.arange(PATH_POINTS) * PATH_SPACING_M
            road.paths[0, 0, :, 1] = 0.0
            predict_modes(self.road_head, hist[:1, -8:], np.array([2]), road, compiled=True)
        self.stage_clock.take()  # the made-up tick's stage times are no tick's
        return time.perf_counter() - t0

    def _use_flat(self) -> bool:
        """Whether the edge-list forward (:mod:`sfem_sumo.nets.flat`) computes this model."""
        from sfem_sumo.nets.flat import supports_flat

        return self.flat and supports_flat(self.model)

    @property
    def interaction_radius_m(self) -> float | None:
        """The model's ``interaction_radius`` in metres (``None``: edges at any distance)."""
        r = getattr(self.model.cfg, "interaction_radius", None)
        return None if r is None else float(r) / self._scale

    def _raw_flat(
        self, obs: np.ndarray, class_id: np.ndarray, scene: np.ndarray, last: np.ndarray, pairs=None
    ) -> torch.Tensor:
        """(A, P, 5) raw parameters from one edge-list pass over all agents.

        obs: (A, obs_len, 2) float32 model data units, centred per scene; last: (A, 2) metres;
        pairs: the close pairs ``(i, j)``, i < j, of a radius model when already known.
        """
        from sfem_sumo.nets.flat import (
            FlatGraph,
            FlatSFEMGCN,
            edges_from_pairs,
            radius_edges,
            scene_edges,
        )

        radius = self.interaction_radius_m
        if radius is None:
            src, dst = scene_edges(scene)  # every pair of each scene
        else:
            if pairs is None:
                src, dst = radius_edges(last, radius)  # metres, float64: no centring involved
                same = scene[src] == scene[dst]
                src, dst = src[same], dst[same]
            else:  # the pairs the scenes were made of: all within a scene
                src, dst = edges_from_pairs(*pairs, len(obs))
        if self._flat_net is None:
            self._flat_net = FlatSFEMGCN(self.model, compiled=self.compiled)
        graph = FlatGraph.build(src, dst, len(obs), self.obs_len)
        self.stage_clock.mark("graph")
        return self._flat_net(torch.from_numpy(obs), torch.from_numpy(class_id), graph)

    def _raw_padded(
        self, obs: np.ndarray, class_id: np.ndarray, scene: np.ndarray, counts: np.ndarray
    ) -> tuple[torch.Tensor, int]:
        """(A, P, 5) raw parameters from padded passes (scenes of similar size share one)."""
        A = len(obs)
        raw_all = torch.zeros((A, self.pred_len, 5))
        groups = _size_groups(counts)
        group_of_scene = np.empty(len(counts), dtype=np.int64)
        for g, group in enumerate(groups):
            group_of_scene[group] = g
        group_of_agent = group_of_scene[scene]  # (A,)
        for g in range(len(groups)):  # few passes: scenes of similar size
            agents = np.flatnonzero(group_of_agent == g) if len(groups) > 1 else np.arange(A)
            batch = batch_from_arrays(obs[agents], class_id[agents], scene[agents], self.pred_len)
            with warnings.catch_warnings(), torch.no_grad():
                warnings.simplefilter("ignore")  # torch's notice about oneDNN TF32 on Intel GPUs
                with torch.backends.mkldnn.flags(enabled=False):  # faster for these tiny convolutions
                    raw = self._network()(batch.obs, batch.class_id, batch.mask)  # (B, P, N, 5)
            flat = batch.agent_index.reshape(-1)  # (B*N,) agent (in `agents`) per slot, -1 padding
            slots = torch.nonzero(flat >= 0).reshape(-1)
            idx = torch.from_numpy(agents[flat[slots].numpy()])  # (A_g,)
            raw_all[idx] = raw.permute(0, 2, 1, 3).reshape(-1, self.pred_len, 5).index_select(0, slots)
        return raw_all, len(groups)


class _FoldedConv(torch.nn.Module):
    """A convolution whose kernel has width 1, applied with the batch folded into the width axis.

    ``Conv2d`` on CPU loops over the batch, which is slow for many tiny scenes; a width-1 kernel
    never mixes columns, so ``(B, C, H, W) -> (1, C, H, B·W)`` gives exactly the same result.
    """

    def __init__(self, conv: torch.nn.Conv2d):
        super().__init__()
        self.conv = conv

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        B, C, H, W = x.shape
        y = self.conv(x.permute(1, 2, 0, 3).reshape(1, C, H, B * W))
        return y.reshape(y.shape[1], y.shape[2], B, W).permute(2, 0, 1, 3)


def _fold_convolutions(model: torch.nn.Module) -> torch.nn.Module:
    """A copy of ``model`` with every width-1, stride-1, ungrouped ``Conv2d`` batch-folded."""
    import copy

    net = copy.deepcopy(model).eval()
    for parent in list(net.modules()):
        for name, child in list(parent.named_children()):
            if (
                type(child) is torch.nn.Conv2d
                and child.kernel_size[1] == 1
                and child.padding[1] == 0
                and child.stride == (1, 1)
                and child.dilation == (1, 1)
                and child.groups == 1
                and isinstance(child.padding, tuple)
            ):
                setattr(parent, name, _FoldedConv(child))
    return net


def _size_groups(counts: np.ndarray, overhead: float = 60.0, pair_cost: float = 1.0 / 60.0) -> list[np.ndarray]:
    """Scene ids grouped into forward passes by size, trading padding against pass overhead.

    A pass over B scenes padded to N agents costs about ``overhead + B·N·(1 + pair_cost·N)``
    agent slots (measured on CPU: a pass costs ~60 slots, a pair of agents in a scene 1/60 of a
    slot). Scenes sorted by size are cut into contiguous groups by dynamic programming over the
    distinct sizes (at most ``max_scene`` of them), minimising the total cost.
    """
    if len(counts) == 0:
        return []
    sizes, inverse = np.unique(counts, return_inverse=True)  # ascending distinct sizes
    n_of = np.bincount(inverse.reshape(-1), minlength=len(sizes)).astype(np.float64)  # scenes per size
    cum = np.concatenate([[0.0], np.cumsum(n_of)])
    D = len(sizes)
    best = np.full(D + 1, np.inf)
    best[0] = 0.0
    cut = np.zeros(D + 1, dtype=np.int64)
    for j in range(1, D + 1):  # group = sizes[i:j], padded to sizes[j-1]
        n = float(sizes[j - 1])
        i = np.arange(j)
        cost = best[i] + overhead + (cum[j] - cum[i]) * n * (1.0 + pair_cost * n)
        k = int(np.argmin(cost))
        best[j], cut[j] = cost[k], k
    bounds = []
    j = D
    while j > 0:
        bounds.append((cut[j], j))
        j = cut[j]
    groups = []
    for i, j in reversed(bounds):
        groups.append(np.flatnonzero((inverse >= i) & (inverse < j)))
    return groups
