"""The stages of ``sfem-sumo run`` as declared interfaces (structural: nothing needs to inherit).

A tick flows through them in this order::

    SimulatorSide.step() -> Snapshot
        -> SimObserver.on_snapshot()         (main process: SUMO-side observers, e.g. careless drivers)
        -> PredictionModel.predict()         (prediction side: history, scenes, model, sampling)
        -> Scorer.observe() / add()          (prediction side: online scoring)
        -> TickObserver.on_tick()            (prediction side: e.g. conflict scoring)
        -> FolderWriter.add_tracks/add_final (prediction side: the run folder's rows)
        -> SimObserver.on_feedback()         (main process: actuation, e.g. braking through TraCI)

The *prediction side* runs in the main process (``--workers 1``) or in a second process
(:mod:`sfem_sumo.pipeline.worker`); the main process always owns SUMO. A :class:`RunPlugin`
adds both halves of an optional feature (the safety layer is one) without the loop importing
it: imports run from the plugins to the loop, never back.
"""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING, Any, Protocol

import numpy as np

if TYPE_CHECKING:
    from sfem_sumo.predict import LivePrediction
    from sfem_sumo.scoring import FinalBlock, PendingPredictions
    from sfem_sumo.sim.history import History
    from sfem_sumo.sim.snapshot import Snapshot
    from sfem_sumo.stages import StageClock


class SimulatorSide(Protocol):
    """SUMO as the loop drives it (:class:`sfem_sumo.sim.Simulator`): step, read, actuate.

    Actuation (``slow_down``, ``set_speed``, ...) is the business of the plugins that act; the
    loop itself only steps, reads and reports."""

    #: the parsed config (``end`` is used for the progress bar), or ``None``
    info: Any
    #: SUMO outputs moved into the run folder (``redirected``: (what, name, written to)), or ``None``
    output_plan: Any
    #: the simulator's own stages of the last tick (``sumo``, ``read``, ``snapshot``), or ``None``
    stage_clock: StageClock | None
    teleport_count: int | None

    @property
    def running(self) -> bool: ...
    @property
    def time(self) -> float: ...
    @property
    def is_over(self) -> bool: ...
    @property
    def skipped_by_vclass(self) -> dict[str, int]: ...
    @property
    def skipped(self) -> list[dict]: ...

    def start(self) -> Any: ...
    def step(self) -> Snapshot: ...
    def close(self) -> None: ...


class DataSpecLike(Protocol):
    units: str
    time_step: float


class PredictionModel(Protocol):
    """The model side of a tick (:class:`sfem_sumo.predict.Predictor`): from histories to paths."""

    history_ticks: int
    horizon: int
    valid_steps: int
    samples: int
    #: whether the compiled kernels run (the scorer's sample errors, the rule baselines) or their references
    compiled: bool
    #: the predictor's own stages (``graph``, ``model``, ``sampling``), or ``None``
    stage_clock: StageClock | None
    #: how the K paths are drawn, or ``None`` (the run's ``--sampling``)
    sampling: str | None
    data: DataSpecLike

    @property
    def units_note(self) -> str: ...
    @property
    def graph_note(self) -> str | None: ...

    def predict(self, xy: np.ndarray, class_id: np.ndarray, road=None) -> LivePrediction:
        """xy (A, H, 2) metres, class_id (A,), the agents' road context (a
        :class:`~sfem_sumo.sim.road.RoadContext` or ``None``) -> the A agents' predicted futures."""
    def warm_up(self) -> float:
        """Compile what the first tick would compile; returns the seconds it took."""


class Summary(Protocol):
    def summary(self) -> dict:
        """The block of ``metrics.json`` it sums up."""


class Scorer(Protocol):
    """Online scoring (:class:`sfem_sumo.scoring.OnlineScorer`)."""

    valid: int
    pending: list[PendingPredictions]
    #: the errors summed so far: the model's, the constant-velocity baseline's, the other
    #: baselines' (by name), and by motion kind
    model_acc: Summary
    cv_acc: Summary
    baseline_acc: dict[str, Summary]
    breakdown: Summary

    def observe(self, snap: Snapshot) -> list[FinalBlock]: ...
    def add(self, slot: PendingPredictions) -> None: ...
    def finish(self) -> list[FinalBlock]: ...
    def counts(self) -> dict: ...


class TickObserver(Protocol):
    """Extra work of the prediction side per tick (e.g. :class:`~sfem_sumo.safety.cli.ConflictObserver`)."""

    def on_tick(self, snap: Snapshot, hist: History, slot: PendingPredictions, done: list[FinalBlock]) -> dict:
        """One tick, after its predictions; returns fields of the tick's timing row."""
    def feedback(self) -> object | None:
        """What its plugin's simulator side acts on after this tick (shipped only when the plugin
        :attr:`~RunPlugin.acts`), or ``None``."""
    def finish(self) -> None:
        """End of run (before the final :meth:`metrics`)."""
    def metrics(self) -> dict:
        """Top-level blocks merged into ``metrics.json``."""
    def tables(self) -> dict[str, dict[str, np.ndarray]]:
        """Files for the run folder once the run has ended (name -> columns)."""


class SimObserver(Protocol):
    """Work of the main process around SUMO (careless drivers, control through TraCI)."""

    def on_snapshot(self, snap: Snapshot) -> None:
        """Right after SUMO's step of a tick, before it is predicted."""
    def on_feedback(self, feedback: object) -> None:
        """The feedback of its plugin's tick observer for a predicted tick (the tick just
        stepped with ``--workers 1``, the one before it with a prediction process)."""
    def metrics(self) -> dict:
        """Blocks merged one level deep into ``metrics.json`` (e.g. ``{"conflicts": {"control": ...}}``)."""
    def finish(self, out: Path, doc: dict) -> None:
        """End of run, after SUMO has closed and before ``metrics.json`` and the report are
        written: amend ``doc`` (e.g. with what SUMO's own outputs say)."""


class FolderWriter(Protocol):
    """The run folder's rows (:class:`sfem_sumo.run_folder.RunWriter`)."""

    def add_tracks(self, snap: Snapshot) -> None: ...
    def add_final(self, block: FinalBlock) -> None: ...
    def commit(self, state: dict | None = None, pending=(), metrics_path: Path | None = None) -> dict: ...
    def close(self, state: dict | None = None, metrics_path: Path | None = None) -> None: ...


class RunPlugin(Protocol):
    """An optional feature of a run with a part on each side. Pickled into the prediction
    process when there is one, so it holds settings only (a frozen dataclass)."""

    #: its simulator side acts on its tick observer's feedback (``--control``): the engine ships
    #: the feedback, and a prediction process keeps at most one tick in flight
    acts: bool

    def sumo_args(self, out: Path) -> tuple[str, ...]:
        """Further SUMO options (e.g. SSM outputs into ``out/sumo``)."""
    def warm_up(self) -> None:
        """Compile the prediction side's kernels (called where the prediction side runs)."""
    def tick_observer(self) -> TickObserver | None:
        """The prediction side's part, built where the prediction side runs."""
    def sim_observer(self, sim: SimulatorSide) -> SimObserver | None:
        """The main process's part."""
