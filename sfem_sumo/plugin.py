"""Plugin API: SFEM-GCN predictions inside *your own* SUMO loop (TraCI or libsumo).

::

    import libsumo as traci                      # or: import traci
    from sfem_sumo.plugin import SFEMPredictor

    traci.start(["sumo", "-c", "my.sumocfg", "--step-length", "0.2"])
    p = SFEMPredictor.attach(traci, samples=20)  # default checkpoint: model/sfem_gcn_sumo.pt
    while traci.simulation.getMinExpectedNumber() > 0:
        traci.simulationStep(traci.simulation.getTime() + 0.4)   # advance one 0.4 s tick
        preds = p.step()                          # every agent with 8 ticks of history
        preds.mean                                # (A, 12, 2) metres, next 12 ticks
    traci.close()

Call :meth:`SFEMPredictor.step` once per 0.4 s of simulated time (after your
``simulationStep`` calls for that tick). Agents are read with the project's simulator code
(:meth:`Simulator.attach <sfem_sumo.sim.Simulator.attach>` and
:meth:`~sfem_sumo.sim.Simulator.observe`, the simulator's public API): the same class table, the same track ids (a teleport or a jump starts a
new track), riding persons are not agents. To read them the plugin subscribes every vehicle to
position, speed and angle and every person to position, speed, angle and vehicle; if your own
code subscribes the same agents to other variables, include these in your subscription (a
later ``subscribe`` of the same object replaces the earlier one).
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from sfem_sumo.constants import OBS_STEPS, TICK_SECONDS
from sfem_sumo.sim.history import HistoryBuffer
from sfem_sumo.sim.simulator import Simulator
from sfem_sumo.sim.snapshot import Snapshot


@dataclass(frozen=True)
class PluginPrediction:
    """Predictions of one tick for A agents, metres, SUMO coordinates.

    Attributes:
        time: simulation time (s).
        agent_ids: (A,) SUMO ids (str); ``is_person`` tells vehicles from persons.
        is_person: (A,) bool.
        track_ids: (A,) int64 track ids.
        class_id: (A,) int64 class ids (:data:`sfem_sumo.classes.CLASS_NAMES`).
        position: (A, 2) current positions.
        mean: (A, 12, 2) mean prediction for the next 12 ticks (0.4 ... 4.8 s).
        samples: (K, A, 12, 2) samples.
        conflicts: nearby pairs' predicted conflict probabilities
            (:class:`sfem_sumo.safety.conflicts.ConflictPairs`) when switched on with
            ``predictor.conflicts = True``, else ``None``.
    """

    time: float
    agent_ids: np.ndarray
    is_person: np.ndarray
    track_ids: np.ndarray
    class_id: np.ndarray
    position: np.ndarray
    mean: np.ndarray
    samples: np.ndarray
    conflicts: Any = None

    def __len__(self) -> int:
        return int(self.track_ids.shape[0])


class SFEMPredictor:
    """Predicts every road user of a running simulation, one call per 0.4 s tick.

    Create with :meth:`attach`. :attr:`last` holds the latest snapshot (all agents, also those
    without enough history yet).
    """

    def __init__(self, reader: Simulator, predictor):
        self.reader = reader
        self.predictor = predictor
        self.history = HistoryBuffer(max(predictor.history_ticks, OBS_STEPS))
        self.last: Snapshot | None = None
        self._last_pred: PluginPrediction | None = None
        self._warned_cadence = False  # the skipped-tick warning is given once
        self.conflicts = False  # True: pair conflict probabilities in every step() (docs/safety.md)

    @classmethod
    def attach(
        cls,
        module: Any,
        checkpoint: str | Path | None = None,
        samples: int = 20,
        radius: float | None = 20.0,
        max_scene: int | None = 64,
        seed: int = 0,
        predictor=None,
        sampling: str | None = None,
        road_context: bool | None = None,
    ) -> SFEMPredictor:
        """Attach to a started ``traci``/``libsumo`` module (or a TraCI connection object).

        Args:
            module: what you ``import``ed and ``start``ed (``traci``, ``libsumo``, or
                ``traci.getConnection(label)``).
            checkpoint: model checkpoint; default ``model/sfem_gcn_sumo.pt`` of the repository.
            samples: K samples per agent.
            radius, max_scene: neighbourhood partition (see :mod:`sfem_sumo.partition`).
            seed: sampling seed.
            sampling: how the K paths are drawn (one of
                :data:`sfem_sumo.nets.gaussian.SAMPLING_SCHEMES`; default: the checkpoint's, see
                :func:`~sfem_sumo.nets.gaussian.default_sampling`).
            predictor: a ready :class:`~sfem_sumo.predict.Predictor` (then ``checkpoint``,
                ``samples``, ``radius``, ``max_scene``, ``seed`` and ``sampling`` are ignored).
            road_context: read each tick's road context (lanes ahead, signals, blinkers; the
                network the simulation loaded) for the checkpoint's road head; default: when
                the predictor has a road head (the shipped checkpoint has).
        """
        if predictor is None:
            from sfem_sumo.predict import Predictor
            from sfem_sumo.resources import default_checkpoint

            path = Path(checkpoint) if checkpoint is not None else default_checkpoint()
            predictor = Predictor.from_checkpoint(
                path, samples=samples, radius=radius, max_scene=max_scene, seed=seed, sampling=sampling
            )
        if hasattr(predictor, "warm_up"):  # the kernels compiled now, not inside the first step()
            predictor.warm_up()
        if road_context is None:
            from sfem_sumo.predict import Predictor

            road_context = isinstance(predictor, Predictor) and predictor.road_head is not None
        return cls(Simulator.attach(module, road_context=road_context), predictor)

    def step(self) -> PluginPrediction:
        """Read the agents now, predict those with enough history (8 ticks). Call every 0.4 s."""
        snap = self.reader.observe()
        if self.last is not None and snap.tick == self.last.tick and self._last_pred is not None:
            return self._last_pred  # called twice in the same tick
        if self.last is not None and snap.tick > self.last.tick + 1 and not self._warned_cadence:
            self._warned_cadence = True
            gap = snap.tick - self.last.tick
            warnings.warn(
                f"SFEMPredictor.step() called {gap} ticks ({gap * TICK_SECONDS:g} s) after the last call: the model needs "
                f"{self.predictor.history_ticks} consecutive 0.4 s ticks of history, and a skipped tick starts it "
                "over, so at this cadence no agent is ever predicted; call step() every 0.4 s of simulated time "
                "(this warning is given once)", RuntimeWarning, stacklevel=2)
        self.last = snap
        self.history.update(snap)
        hist = self.history.get(self.predictor.history_ticks)
        order = np.searchsorted(snap.track_ids, hist.track_ids)  # snapshot is sorted by track id
        road = snap.road.take(order) if snap.road is not None else None
        pred = self.predictor.predict(hist.xy, hist.class_id, road=road)
        self._last_pred = PluginPrediction(
            time=snap.time,
            agent_ids=hist.agent_ids,
            is_person=snap.is_person[order] if len(snap) else np.empty(0, dtype=bool),
            track_ids=hist.track_ids,
            class_id=hist.class_id,
            position=hist.xy[:, -1] if len(hist) else np.empty((0, 2)),
            mean=pred.mean,
            samples=pred.samples,
            conflicts=self._conflicts(hist, pred) if self.conflicts else None,
        )
        return self._last_pred

    @staticmethod
    def _conflicts(hist, pred):
        from sfem_sumo.safety.conflicts import predicted_pairs

        samples = pred.samples if pred.samples.shape[0] else np.asarray(pred.mean)[None]
        last = hist.xy[:, -1] if len(hist) else np.empty((0, 2))
        return predicted_pairs(last, hist.class_id, hist.agent_ids, samples)
