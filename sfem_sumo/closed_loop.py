"""Closed-loop prediction inside SUMO: predict every tick, score when the future is observed.

Layers (each usable without the next):

- :class:`~sfem_sumo.scoring.OnlineScorer` (in :mod:`sfem_sumo.scoring`) - pending predictions
  waiting for their observed future, scored when it is complete.
- :class:`ClosedLoop` - one snapshot in, everything done for that tick: history buffer, scene
  partition, model prediction (:class:`~sfem_sumo.predict.Predictor`), constant-velocity
  baseline (:mod:`sfem_sumo.kinematic`) on the same agents, scoring, output rows.
- :class:`~sfem_sumo.run_folder.RunWriter` (in :mod:`sfem_sumo.run_folder`, the run folder's
  owner) - ``predictions.parquet`` and ``tracks.parquet`` committed as parts every few ticks,
  readable after any stop.
- :class:`GuiView` - predicted means as polylines in ``sumo-gui``.
- :func:`run_closed_loop` - the ``sfem-sumo run`` command's body: SUMO + loop + outputs
  (``metrics.json``, ``config.json``, ``run.log``, report).
"""

from __future__ import annotations

import json
import logging
import math
import sys
import time
from contextlib import contextmanager
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from sfem_sumo.errors import Terminated, UserError
from sfem_sumo.pipeline.engine import PipelinedEngine, SerialEngine, TickOutcome
from sfem_sumo.pipeline.interfaces import (
    FolderWriter,
    PredictionModel,
    RunPlugin,
    Scorer,
    SimObserver,
    SimulatorSide,
    TickObserver,
)
from sfem_sumo.road_baselines import ROAD_BASELINE_KINDS, ROAD_BASELINES, road_baseline_paths
from sfem_sumo.run_folder import RunWriter, StopSignals, prepare_out, write_columns, write_json
from sfem_sumo.run_schema import DEFAULT_SAVE
from sfem_sumo.scoring import HORIZON, METRICS, FinalBlock, OnlineScorer, PendingPredictions  # noqa: F401 - re-exported
from sfem_sumo.sim.history import HistoryBuffer
from sfem_sumo.sim.snapshot import Snapshot
from sfem_sumo.stages import StageClock, StageStats

if TYPE_CHECKING:
    from sfem_sumo.safety.control import ControlConfig

__all__ = ["ClosedLoop", "GuiView", "OnlineScorer", "RunConfig", "RunWriter", "prepare_out", "run_closed_loop"]

logger = logging.getLogger("sfem_sumo.run")


# ============================================================================ the loop


def parse_region(text: str | None) -> tuple[float, float, float, float] | None:
    """``"x0,y0,x1,y1"`` -> (xmin, ymin, xmax, ymax); :class:`UserError` when malformed."""
    if text is None:
        return None
    try:
        vals = [float(v) for v in str(text).split(",")]
    except ValueError:
        vals = []
    if len(vals) != 4 or not all(math.isfinite(v) for v in vals):
        raise UserError(f"--region {text!r}: expected four numbers x0,y0,x1,y1 (metres)")
    x0, y0, x1, y1 = vals
    if x0 == x1 or y0 == y1:
        raise UserError(f"--region {text!r}: the box is empty")
    return min(x0, x1), min(y0, y1), max(x0, x1), max(y0, y1)


def filter_region(snap: Snapshot, region: tuple[float, float, float, float] | None) -> Snapshot:
    """The agents of ``snap`` inside ``region`` (all when ``None``)."""
    if region is None or len(snap) == 0:
        return snap
    x, y = snap.xy[:, 0], snap.xy[:, 1]
    keep = (x >= region[0]) & (x <= region[2]) & (y >= region[1]) & (y <= region[3])
    if keep.all():
        return snap
    return snap.take(keep)


@dataclass
class TickResult:
    """What one tick did (for the progress bar, the GUI and ``metrics.json``)."""

    time: float
    n_agents: int
    n_predicted: int
    n_scenes: int
    latency_ms: float
    track_ids: np.ndarray
    class_id: np.ndarray
    current_xy: np.ndarray  # (A, 2)
    mean: np.ndarray  # (A, T, 2)


class ClosedLoop:
    """Everything done per tick, without SUMO: feed :class:`Snapshot` objects in tick order.

    Args:
        predictor: a :class:`~sfem_sumo.pipeline.interfaces.PredictionModel`
            (:class:`~sfem_sumo.predict.Predictor`).
        writer: a :class:`~sfem_sumo.pipeline.interfaces.FolderWriter` (:class:`RunWriter`), or
            ``None`` to keep no rows.
        region: keep only agents inside this box (xmin, ymin, xmax, ymax), metres.
        cv_noise: ``(sigma_heading, sigma_speed)`` for K stochastic CV samples, or ``None``
            (deterministic CV only).
        seed: seed of the CV noise.
    """

    def __init__(self, predictor: PredictionModel, writer: FolderWriter | None = None, region=None, cv_noise=None,
                 seed: int = 0):
        self.predictor = predictor
        self.writer = writer
        self.region = region
        self.cv_noise = cv_noise
        self.rng = np.random.default_rng(seed)
        self.history = HistoryBuffer(max(predictor.history_ticks, 8))
        self.scorer: Scorer = OnlineScorer(
            predictor.horizon, predictor.valid_steps, model_samples=predictor.samples > 0, cv_samples=cv_noise is not None,
            compiled=predictor.compiled, baselines=ROAD_BASELINES,
        )
        self.ticks: list[dict] = []
        self._unwritten: list[FinalBlock] = []  # final blocks of the current tick, not written yet
        #: :class:`~sfem_sumo.pipeline.interfaces.TickObserver` objects, e.g.
        #: :class:`sfem_sumo.safety.cli.ConflictObserver`; their time counts in the tick's latency
        self.observers: list[TickObserver] = []
        self.stage_clock = StageClock()
        #: milliseconds per stage and tick (:mod:`sfem_sumo.stages`), summarised in ``metrics.json``
        self.stages = StageStats()

    def process(self, snap: Snapshot, stages: dict[str, float] | None = None) -> TickResult:
        """One tick: update history, score what became final, predict the agents with history.

        ``stages``: milliseconds of stages done before this call for the same tick (the
        simulator's ``sumo``, ``read``, ``snapshot``), recorded with this tick's own in
        :attr:`stages` (:mod:`sfem_sumo.stages`)."""
        from sfem_sumo.kinematic import constant_velocity

        snap = filter_region(snap, self.region)
        clock = self.stage_clock
        clock.start()
        t0 = time.perf_counter()
        c0 = time.process_time()  # all threads of the process (the normals helper included)
        done = self.scorer.observe(snap)
        self._unwritten = done  # counted as final: written even if this tick fails (finish())
        clock.mark("scoring")
        self.history.update(snap)
        hist = self.history.get(self.predictor.history_ticks)
        A = len(hist)
        # the predicted agents' road context (their rows of the snapshot), timed with the history
        hist_road = snap.road.take(np.searchsorted(snap.track_ids, hist.track_ids)) if snap.road is not None else None
        clock.mark("history")
        pred = self.predictor.predict(hist.xy, hist.class_id, road=hist_road)
        predictor_clock = self.predictor.stage_clock
        predictor_stages = predictor_clock.take() if predictor_clock is not None else {}
        if predictor_stages:  # the predictor timed its own stages
            clock.start()
        else:
            clock.mark("model")
        obs8 = hist.xy[:, -8:]  # CV on the 0.4 s ticks themselves
        baselines = road_baseline_paths(obs8, hist.class_id, hist_road, self.predictor.horizon,
                                        compiled=self.predictor.compiled)
        if self.cv_noise is not None and self.predictor.samples > 0:
            cv_mean, cv_samples = constant_velocity(
                obs8, self.predictor.horizon, self.predictor.samples, self.cv_noise[0], self.cv_noise[1], self.rng
            )
        else:
            cv_mean, _ = constant_velocity(obs8, self.predictor.horizon, 0)
            cv_samples = None
        clock.mark("cv")
        slot = PendingPredictions(snap.tick, snap.time, hist.track_ids, hist.agent_ids, hist.class_id, pred.mean,
                     pred.samples if self.predictor.samples > 0 else None, cv_mean, cv_samples,
                     last_xy=hist.xy[:, -1], baselines=baselines)
        self.scorer.add(slot)
        clock.mark("scoring")
        extra = {}
        for observer in self.observers:
            extra |= observer.on_tick(snap, hist, slot, done) or {}
        clock.mark("observers")
        latency = (time.perf_counter() - t0) * 1000.0
        cpu = (time.process_time() - c0) * 1000.0
        if self.writer is not None:
            self.writer.add_tracks(snap)
            for block in done:
                self.writer.add_final(block)
        self._unwritten = []
        clock.mark("rows")
        tick_stages = dict(stages or {})
        for part in (predictor_stages, clock.take()):
            for name, ms in part.items():
                tick_stages[name] = tick_stages.get(name, 0.0) + ms
        self.stages.add(tick_stages)
        self.ticks.append({
            "time": round(float(snap.time), 6), "n_agents": len(snap), "n_predicted": A,
            "n_scenes": int(pred.n_scenes), "latency_ms": round(latency, 4), "cpu_ms": round(cpu, 4), **extra,
        })
        return TickResult(snap.time, len(snap), A, int(pred.n_scenes), latency, hist.track_ids, hist.class_id,
                          hist.xy[:, -1] if A else np.empty((0, 2)), pred.mean)

    def finish(self) -> None:
        """End of run: pending predictions become unscored rows (and a failed tick's final ones)."""
        for block in self._unwritten + self.scorer.finish():
            if self.writer is not None:
                self.writer.add_final(block)
        for observer in self.observers:
            observer.finish()

    def _busiest_stages(self) -> dict:
        """Stage times over the busiest ticks (at least 90 % of the run's most agents)."""
        n = np.array([t["n_agents"] for t in self.ticks[: self.stages.ticks]], dtype=np.int64)
        if not len(n) or len(n) != self.stages.ticks:
            return {}
        busy = n >= 0.9 * n.max()
        return {"ticks": int(busy.sum()), "min_agents": int(n[busy].min()), "max_agents": int(n.max()),
                "stages": self.stages.summary(busy)}

    def metrics(self) -> dict:
        """The scoring part of ``metrics.json``."""
        m = self.scorer.model_acc.summary()
        lat = np.array([t["latency_ms"] for t in self.ticks]) if self.ticks else np.zeros(0)
        cpu = np.array([t["cpu_ms"] for t in self.ticks]) if self.ticks else np.zeros(0)
        return {
            **m,
            **{k: v for observer in self.observers for k, v in observer.metrics().items()},
            "baseline_cv": self.scorer.cv_acc.summary() | {
                "kind": "constant velocity (last displacement)" + (
                    f", {self.predictor.samples} samples, sigma_heading {self.cv_noise[0]:g} rad, sigma_speed {self.cv_noise[1]:g}"
                    if self.cv_noise is not None else ", deterministic (no samples)"),
            },
            "baselines": {name: acc.summary() | {"kind": ROAD_BASELINE_KINDS[name]}
                          for name, acc in self.scorer.baseline_acc.items()},
            "breakdown": self.scorer.breakdown.summary(),
            "scored_steps": int(self.scorer.valid),
            "stages_ms": self.stages.summary(),
            "stages_ms_busiest": self._busiest_stages(),
            "counts": self.scorer.counts(),
            "latency_ms": {
                "p50": float(np.percentile(lat, 50)) if len(lat) else None,
                "p99": float(np.percentile(lat, 99)) if len(lat) else None,
                "mean": float(lat.mean()) if len(lat) else None,
            },
            # the same work in CPU time of the process (all its threads, the helper drawing the
            # samples' normals included): what the latency is on a machine that is not shared
            # (wall-clock latency includes waiting for a core)
            "cpu_ms": {
                "p50": float(np.percentile(cpu, 50)) if len(cpu) else None,
                "p99": float(np.percentile(cpu, 99)) if len(cpu) else None,
                "mean": float(cpu.mean()) if len(cpu) else None,
            },
        }


# ============================================================================ GUI


class GuiView:
    """Draws predicted means as polylines in ``sumo-gui`` and removes the previous tick's.

    Polylines are named ``sfem-pred-<slot>`` for slots 0..n-1: an existing slot is reshaped,
    slots no longer needed are removed. The agents drawn are those with the lowest track ids
    (the longest present), so the selection is stable from tick to tick.
    """

    COLORS = {0: (0, 200, 255), 1: (0, 255, 0), 2: (255, 60, 60), 3: (255, 160, 0), 4: (200, 0, 255), 5: (255, 255, 0)}

    def __init__(self, sim, max_agents: int = 20):
        self.sim = sim
        self.max_agents = int(max_agents)
        self.drawn = 0  # slots currently on screen

    def draw(self, result: TickResult) -> None:
        n = min(self.max_agents, len(result.track_ids))
        for i in range(n):  # at most max_agents (20) calls per tick
            pts = np.concatenate([result.current_xy[i : i + 1], result.mean[i]], axis=0)
            pts = pts[np.isfinite(pts).all(1)]
            self.sim.draw_polyline(f"sfem-pred-{i}", pts, self.COLORS.get(int(result.class_id[i]), (255, 0, 0)))
        for i in range(n, self.drawn):
            self.sim.remove_polyline(f"sfem-pred-{i}")
        self.drawn = n

    def clear(self) -> None:
        for i in range(self.drawn):
            self.sim.remove_polyline(f"sfem-pred-{i}")
        self.drawn = 0


# ============================================================================ the command


@dataclass
class RunConfig:
    """Options of ``sfem-sumo run`` (see ``docs/run.md``)."""

    scenario: str
    checkpoint: str
    out: str
    duration: float | None = None
    samples: int = 20
    sampling: str | None = None  # how the K paths are drawn (nets.gaussian); None: the checkpoint's default
    backend: str = "libsumo"
    gui: bool = False
    region: tuple[float, float, float, float] | None = None
    radius: float | None = 20.0
    max_scene: int | None = 64
    seed: int = 0
    max_gui_agents: int = 20
    quiet: bool = False
    cv_noise: tuple[float, float] | None = None
    threads: int = 1
    sumo_args: tuple[str, ...] = ()  # further SUMO options, e.g. ("--scale", "4")
    commit_ticks: int = 50  # ticks between two commits of the run folder (parts + metrics.json)
    conflicts: bool = False  # score predicted conflicts (sfem_sumo.safety; "conflicts" in metrics.json)
    careless: float = 0.0  # share of careless drivers (sfem_sumo.safety.control.Careless)
    control: ControlConfig | None = None  # prediction-aware control (sfem_sumo.safety.control; None or policy "none": off)
    warning_hold: int = 0  # ticks a pair's conflict warning stays on (sfem_sumo.safety.scoring.WarningConfig.hold_ticks)
    warning_confirm: int = 1  # consecutive ticks before a pair's warning sounds (WarningConfig.confirm_ticks)
    safety_outputs: bool = False  # SSM device and junction collision checks into <out>/sumo/
    workers: int = 1  # processes: 1 serial, 2 SUMO and the prediction side side by side (the CLI's default where two cores exist)
    save: str = DEFAULT_SAVE  # what predictions.parquet keeps: full, mean, compact, none (run_schema.SavePolicy; the writer reads it from config.json)
    save_every: int = 1  # keep the predictions of every N-th tick (run_schema.SavePolicy.every)


def default_checkpoint() -> Path:
    """The shipped SUMO checkpoint (kept here for old imports): :func:`sfem_sumo.resources.default_checkpoint`."""
    from sfem_sumo.resources import default_checkpoint as shipped

    return shipped()


def available_memory() -> int | None:
    """Bytes of memory available to a new allocation (Linux ``MemAvailable``), or ``None``."""
    try:
        with open("/proc/meminfo", encoding="ascii") as fh:
            for line in fh:
                if line.startswith("MemAvailable:"):
                    return int(line.split()[1]) * 1024
    except (OSError, ValueError, IndexError):
        pass
    try:
        import os

        return os.sysconf("SC_AVPHYS_PAGES") * os.sysconf("SC_PAGE_SIZE")
    except (OSError, ValueError, AttributeError):
        return None


def check_memory(need: float, what: str, fraction: float = 0.8) -> None:
    """:class:`UserError` when ``need`` bytes exceed ``fraction`` of the available memory."""
    have = available_memory()
    if have is not None and need > fraction * have:
        raise UserError(
            f"{what} needs about {need / 2**30:.1f} GiB of memory, more than the {have / 2**30:.1f} GiB "
            "available; use fewer samples"
        )


#: agents per tick assumed by the ``--samples`` memory check of ``run`` (a busy junction)
MEMORY_CHECK_AGENTS = 100


def samples_memory(samples: int, agents: int = MEMORY_CHECK_AGENTS, horizon: int = HORIZON) -> int:
    """Bytes the samples of ``agents`` take in a run: 12 pending ticks of (K, A, 12, 2) float32,
    for the model and (with ``--cv-noise``) the baseline, plus the tick's working arrays."""
    return (horizon + 2) * 2 * samples * agents * horizon * 2 * 4


def default_out(scenario: str | Path) -> Path:
    stem = Path(scenario).name.removesuffix(".sumocfg")
    return Path("runs") / f"{stem}-{time.strftime('%Y%m%d-%H%M%S')}"


def _say(cfg: RunConfig, text: str) -> None:
    """A line on the console (stderr) about what the run does now, unless ``cfg.quiet``: the
    finishing steps of a long run take seconds to minutes after the progress bar is full."""
    if not cfg.quiet:
        try:
            print(text, file=sys.stderr, flush=True)
        except OSError:  # no terminal any more (SIGHUP) or a closed pipe: the folder is finished all the same
            pass


def _write_report(out: Path) -> Path | None:
    try:
        from sfem_sumo.report import write_report
    except ImportError:
        logger.info("report: sfem_sumo.report.write_report not available; report.html not written")
        return None
    try:
        return write_report(out)
    except Exception as exc:  # the report must not hide the run's own outcome
        logger.exception("report failed: %s", exc)
        return None


# ============================================================================ the prediction side


@dataclass(frozen=True)
class PredictionSpec:
    """What the prediction side of a run is made of; pickled into the prediction process when
    there is one (:class:`~sfem_sumo.pipeline.engine.PipelinedEngine`)."""

    out: str
    predictor: PredictionModel
    region: tuple[float, float, float, float] | None = None
    cv_noise: tuple[float, float] | None = None
    seed: int = 0
    plugins: tuple[RunPlugin, ...] = ()
    feedback: bool = False  # ship the tick observers' feedback (a SimObserver acts on it)
    keep_result: bool = False  # keep each tick's TickResult in the outcome (the GUI; this process only)
    own_process: bool = False  # the prediction side is a process of its own: its own log handler and threads
    threads: int = 1

    def build(self) -> PredictionSide:
        return PredictionSide(self)


class PredictionSide:
    """History, scenes, model, sampling, scoring, tick observers and the run folder's rows of a
    run (:class:`~sfem_sumo.pipeline.engine.PredictionStage`), in whichever process runs them."""

    def __init__(self, spec: PredictionSpec):
        self.spec = spec
        self.out = Path(spec.out)
        if spec.own_process:
            import torch

            torch.set_num_threads(max(1, int(spec.threads)))
            _log_to(self.out / "run.log")
        self.writer = RunWriter(self.out)
        self.loop = ClosedLoop(spec.predictor, self.writer, spec.region, spec.cv_noise, spec.seed)
        #: (plugin index, its tick observer): the feedback of each goes to that plugin's simulator side
        self.plugin_observers = [(i, o) for i, p in enumerate(spec.plugins) if (o := p.tick_observer()) is not None]
        self.loop.observers.extend(o for _, o in self.plugin_observers)
        self.last_time: float | None = None  # simulation time of the last tick processed

    def start(self) -> dict:
        predictor = self.loop.predictor
        logger.info("kernels ready in %.1f s", predictor.warm_up())  # compiled before the first tick
        for plugin in self.spec.plugins:
            plugin.warm_up()
        return {"units": predictor.data.units, "units_note": predictor.units_note, "graph_note": predictor.graph_note,
                "model_time_step": float(predictor.data.time_step), "sampling": predictor.sampling}

    def tick(self, snap: Snapshot, stages: dict[str, float]) -> TickOutcome:
        result = self.loop.process(snap, stages)
        self.last_time = float(snap.time)
        feedback = {i: o.feedback() for i, o in self.plugin_observers} if self.spec.feedback else None
        return TickOutcome(snap.tick, float(snap.time), result.n_agents, result.n_predicted, result.latency_ms,
                           feedback, result if self.spec.keep_result else None)

    def part(self) -> dict:
        """The prediction side's part of ``metrics.json``."""
        return {"metrics": self.loop.metrics(), "ticks": self.loop.ticks, "last_time": self.last_time,
                "finished": self.writer.finished}

    def commit(self, run: dict) -> None:
        t_commit = time.perf_counter()
        # parts, state and metrics.json (the same counts as the parts) written on the writer's
        # helper thread, in that order, while the next ticks run
        self.writer.commit(metrics_document(run, self.part()), self.loop.scorer.pending, metrics_path=self.out / "metrics.json")
        self.loop.stages.add_to_last("commit", (time.perf_counter() - t_commit) * 1000.0)

    def finish(self, run: dict) -> dict:
        """Pending predictions become unscored rows, the folder is closed (parts merged), the
        tick observers' tables written; returns :meth:`part`."""
        self.loop.finish()
        t_close = time.perf_counter()
        # the final state goes with the last part: a stop during the merge leaves a folder that
        # `sfem-sumo report` completes
        self.writer.close(metrics_document(run, self.part()), metrics_path=self.out / "metrics.json")
        logger.info("run folder finished in %.1f s", time.perf_counter() - t_close)
        for observer in self.loop.observers:
            for name, columns in observer.tables().items():
                try:
                    write_columns(self.out / name, columns)
                except UserError as exc:  # the run's other files are written; say what is missing
                    logger.error("%s", exc)
        return self.part()


def _log_to(path: Path) -> logging.Handler:
    """``sfem_sumo``'s log (INFO and up) appended to ``path``; returns the handler."""
    handler = logging.FileHandler(path, encoding="utf-8")
    handler.setFormatter(logging.Formatter("%(asctime)s %(levelname)s %(name)s: %(message)s"))
    root = logging.getLogger("sfem_sumo")
    root.addHandler(handler)
    root.setLevel(logging.INFO)
    return handler


# ============================================================================ metrics.json


#: keys of ``metrics.json`` from the main process, before and after the prediction side's
_HEAD = ("status", "scenario", "scenario_path", "net_file", "checkpoint", "units", "units_note", "graph_note",
         "model_time_step", "samples", "sampling", "radius", "max_scene", "region")
_MIDDLE = ("duration_requested", "begin", "sumo_version", "backend", "workers", "control_latency_ticks", "pipeline",
           "loop_seconds")
_TAIL = ("teleports", "skipped_by_vclass", "skipped", "sumo_outputs")


def metrics_document(run: dict, part: dict | None) -> dict:
    """``metrics.json``: the main process's part ``run`` (:meth:`_RunState.run_part`) and the
    prediction side's ``part`` (:meth:`PredictionSide.part`; ``None`` before it exists)."""
    part = part or {"metrics": {}, "ticks": [], "last_time": None}
    last, begin, wall = part["last_time"], run["begin"], run["wall_seconds"]
    duration = float(last) - float(begin) if last is not None and begin is not None else 0.0
    doc = ({k: run[k] for k in _HEAD} | {"duration": duration} | {k: run[k] for k in _MIDDLE}
           | {"wall_seconds": wall, "real_time_factor": (duration / wall) if wall > 0 and duration > 0 else None}
           | part["metrics"] | {k: run[k] for k in _TAIL} | {"ticks": part["ticks"]})
    for key, block in run["patches"].items():  # the simulator side's observers (e.g. the control's summary)
        doc[key] = (doc[key] | block) if isinstance(doc.get(key), dict) and isinstance(block, dict) else block
    return doc


@dataclass
class _RunState:
    """What the main process knows of a run, as it goes (see :func:`run_closed_loop`)."""

    cfg: RunConfig
    status: str = "error: did not start"
    sim: SimulatorSide | None = None
    facts: dict = field(default_factory=dict)  # the predictor's (PredictionSide.start)
    observers: list[tuple[int, SimObserver]] = field(default_factory=list)  # (plugin index, its simulator side)
    workers: int | None = None
    latency_ticks: int | None = None
    engine: SerialEngine | PipelinedEngine | None = None  # its stats() go into metrics.json ("pipeline")
    ticks: _Ticks | None = None
    loop_seconds: float | None = None  # wall time of the tick loop (the whole run's, less start and finish)
    begin: float | None = None
    started: float = field(default_factory=time.perf_counter)
    scenario: tuple[str, str | None] = ("", None)

    def run_part(self) -> dict:
        cfg, sim = self.cfg, self.sim
        try:
            from sfem_sumo.sim import sumo_version

            version = sumo_version()
        except Exception:
            version = "unknown"
        plan = sim.output_plan if sim is not None else None
        patches: dict = {}
        for _, observer in self.observers:
            for key, block in observer.metrics().items():
                patches[key] = (patches.get(key) or {}) | block if isinstance(block, dict) else block
        return {
            "status": self.status, "scenario": self.scenario[0], "scenario_path": str(Path(cfg.scenario).resolve()),
            "net_file": self.scenario[1], "checkpoint": str(cfg.checkpoint),
            "units": self.facts.get("units"), "units_note": self.facts.get("units_note"),
            "graph_note": self.facts.get("graph_note"), "model_time_step": self.facts.get("model_time_step"),
            "samples": cfg.samples, "sampling": self.facts.get("sampling") or cfg.sampling, "radius": cfg.radius,
            "max_scene": cfg.max_scene, "region": cfg.region, "duration_requested": cfg.duration, "begin": self.begin,
            "sumo_version": version, "backend": cfg.backend, "workers": self.workers,
            "control_latency_ticks": self.latency_ticks,
            "pipeline": self.engine.stats() if self.engine is not None else None,
            "loop_seconds": self.loop_seconds,
            "wall_seconds": time.perf_counter() - self.started,
            "teleports": sim.teleport_count if sim is not None else None,
            "skipped_by_vclass": sim.skipped_by_vclass if sim is not None else {},
            # what was left out, and why (vClasses without a class id; SUMO outputs moved)
            "skipped": sim.skipped if sim is not None else [],
            "sumo_outputs": [{"what": w, "scenario_name": o, "written_to": d} for w, o, d in plan.redirected]
            if plan is not None else [],
            "patches": patches,
        }


def _scenario_names(scenario: str) -> tuple[str, str | None]:
    from sfem_sumo.sim import read_sumocfg

    try:
        info = read_sumocfg(scenario)
        return info.path.name.removesuffix(".sumocfg"), str(info.net_file)
    except Exception:
        return Path(scenario).name, None


# ============================================================================ the run


def resolve_workers(cfg: RunConfig) -> int:
    """Processes of a run: ``cfg.workers`` (1 or 2; ``sfem-sumo run``'s default is
    :func:`~sfem_sumo.pipeline.engine.default_workers`), but 1 with ``--gui`` (it draws each
    tick's prediction before the next step)."""
    return 1 if cfg.gui else max(1, min(2, int(cfg.workers)))


def _progress_bar(cfg: RunConfig, total):
    from tqdm import tqdm

    return tqdm(total=total, unit="sim s", disable=cfg.quiet, dynamic_ncols=True, bar_format=(
        "{l_bar}{bar}| {n:.1f}/{total:.1f} s simulated [{elapsed}<{remaining}{postfix}]" if total
        else "{n:.1f} s simulated [{elapsed}{postfix}]"))


class _Ticks:
    """The tick loop of the main process: step SUMO, hand each snapshot to the engine, act on
    what comes back, commit every ``cfg.commit_ticks`` ticks."""

    def __init__(self, cfg: RunConfig, state: _RunState, engine, stop: StopSignals):
        self.cfg, self.state, self.engine, self.stop = cfg, state, engine, stop
        self.bar = None
        self.gui: GuiView | None = None
        self.done = 0  # ticks whose outcome came back
        self._carry_ms = 0.0  # the simulator side's observers since the last tick sent

    def run(self, sim: SimulatorSide) -> None:
        cfg, state = self.cfg, self.state
        state.begin = begin = float(sim.time)
        end = None if cfg.duration is None else begin + float(cfg.duration)
        total = sim.info.end - begin if end is None and sim.info is not None and sim.info.end is not None else cfg.duration
        self.total = total
        if cfg.gui:
            self.gui = GuiView(sim, cfg.max_gui_agents)
        self.bar = _progress_bar(cfg, total)
        state.status = "running"
        state.started = time.perf_counter()
        sent = 0
        while True:
            self.stop.check()  # SIGINT / SIGTERM: stop here, between two ticks
            if end is not None and sim.time >= end - 1e-6:
                break
            if sim.is_over:
                break
            snap = sim.step()
            stages = sim.stage_clock.take() if sim.stage_clock is not None else {}
            t0 = time.perf_counter()
            for _, observer in state.observers:
                observer.on_snapshot(snap)
            if state.observers:
                stages["observers"] = stages.get("observers", 0.0) + self._carry_ms + (time.perf_counter() - t0) * 1000.0
                self._carry_ms = 0.0
            self._handle(self.engine.submit(snap, stages))
            sent += 1
            if sent % max(1, int(cfg.commit_ticks)) == 0:  # a consistent point: between ticks
                self.engine.commit(state.run_part())
        self._handle(self.engine.drain())
        state.loop_seconds = time.perf_counter() - state.started

    def _handle(self, outcomes) -> None:
        cfg, state = self.cfg, self.state
        for outcome in outcomes:
            self.done += 1
            t0 = time.perf_counter()
            if outcome.feedback is not None:
                for i, observer in state.observers:
                    if i in outcome.feedback:
                        observer.on_feedback(outcome.feedback[i])
            self._carry_ms += (time.perf_counter() - t0) * 1000.0
            if self.gui is not None and outcome.result is not None:
                self.gui.draw(outcome.result)
            sim_seconds = outcome.time - state.begin
            if not cfg.quiet:
                # Set n to the clamped target rather than accumulating rounded increments: float sums
                # drift a hair past total and tqdm then warns "clamping frac to range [0, 1]".
                target = min(sim_seconds, self.total) if self.total else sim_seconds
                if target > self.bar.n:
                    self.bar.n = target
                    self.bar.update(0)
                if self.done % 10 == 1:
                    wall = time.perf_counter() - state.started
                    self.bar.set_postfix(agents=outcome.n_agents, rtf=f"{sim_seconds / wall:.0f}x" if wall > 0 else "-",
                                         refresh=False)
            if self.done % 250 == 0:
                logger.info("t=%.1f s agents=%d predicted=%d latency=%.2f ms", outcome.time, outcome.n_agents,
                            outcome.n_predicted, outcome.latency_ms)

    def close(self) -> None:
        if self.bar is not None:
            self.bar.close()
        if self.gui is not None:
            try:
                self.gui.clear()
            except Exception:  # the GUI may be gone already
                pass


def _build_predictor(cfg: RunConfig) -> PredictionModel:
    from sfem_sumo.predict import Predictor

    return Predictor.from_checkpoint(cfg.checkpoint, samples=cfg.samples, radius=cfg.radius, max_scene=cfg.max_scene,
                                     seed=cfg.seed, sampling=cfg.sampling)


def _build_simulator(cfg: RunConfig, out: Path, plugins: tuple[RunPlugin, ...]) -> SimulatorSide:
    from sfem_sumo.sim import SimConfig, Simulator

    extra = tuple(cfg.sumo_args) + tuple(a for p in plugins for a in p.sumo_args(out))
    return Simulator(SimConfig(cfg.scenario, backend=cfg.backend, gui=cfg.gui, seed=cfg.seed, extra_args=extra,
                               output_dir=out / "sumo", road_context=True))


def _completed_by_recovery(out: Path, status: str) -> dict | None:
    """After the prediction process died: the folder completed from its last commit (as
    ``sfem-sumo report`` would), ``status`` saying what happened; ``None`` if there is no commit."""
    from sfem_sumo.run_folder import recover

    try:
        doc = recover(out, force=True)
    except UserError as exc:
        logger.error("%s", exc)
        return None
    return doc | {"status": status}


def run_closed_loop(cfg: RunConfig, simulator: SimulatorSide | None = None, predictor: PredictionModel | None = None,
                    plugins: tuple[RunPlugin, ...] = ()) -> dict:
    """Run SUMO with live prediction and write the run folder ``cfg.out``; returns metrics.

    ``simulator`` / ``predictor`` may be given (tests: fakes); by default they are built from
    ``cfg``. ``plugins`` add optional features on both sides (:class:`RunPlugin`; the safety
    layer, :mod:`sfem_sumo.safety.cli`). With two processes (:func:`resolve_workers`) the
    prediction side runs in the second one and SUMO steps ahead of it
    (:mod:`sfem_sumo.pipeline.engine`); the results are the same as with one, bit for bit,
    except that feedback to SUMO (``--control``) acts one tick later.

    The folder is written as :mod:`sfem_sumo.run_folder` describes: parts committed every
    ``cfg.commit_ticks`` ticks with ``metrics.json`` refreshed (``status: running``), SIGINT and
    SIGTERM stopping at a tick boundary, the outputs completed in a ``finally``: a SUMO error
    (:class:`UserError`), Ctrl-C (``KeyboardInterrupt``) or SIGTERM (:class:`Terminated`) is
    re-raised after leaving valid files with ``status`` saying so; the plugins' simulator-side
    ``finish`` runs after SUMO has closed and before ``metrics.json`` and the report are written.
    The output folder must be prepared (:func:`prepare_out`).
    """
    if cfg.conflicts and not plugins:
        raise ValueError("cfg.conflicts needs the safety plugin: run through sfem_sumo.safety.cli.run_one")
    out = Path(cfg.out)
    state = _RunState(cfg, sim=simulator, scenario=_scenario_names(cfg.scenario))
    stop = StopSignals()
    with _run_log(out, cfg.threads):
        try:
            stop.__enter__()
            logger.info("run %s", json.dumps(asdict(cfg), default=str))
            write_json(out / "config.json", asdict(cfg) | {"created": time.strftime("%Y-%m-%dT%H:%M:%S%z")})
            _start(cfg, state, predictor, tuple(plugins))
            state.ticks = _Ticks(cfg, state, state.engine, stop)
            state.ticks.run(state.sim)
            state.status = "completed"
        except BaseException as exc:
            state.status = _stopped_by(exc, state.status)
            raise
        finally:
            doc = _finish(cfg, state, stop)
    stop.check()  # a signal while the run finished: the folder is complete, the command still ends with 128+N
    return doc


@contextmanager
def _run_log(out: Path, threads: int):
    """``run.log`` and the run's torch threads while the run goes; both restored after."""
    import torch

    threads_before = torch.get_num_threads()
    torch.set_num_threads(max(1, int(threads)))
    root = logging.getLogger("sfem_sumo")
    old_level = root.level
    handler = _log_to(out / "run.log")
    try:
        yield
    finally:
        root.removeHandler(handler)
        root.setLevel(old_level)
        handler.close()
        torch.set_num_threads(threads_before)


def _start(cfg: RunConfig, state: _RunState, predictor: PredictionModel | None, plugins: tuple[RunPlugin, ...]) -> None:
    """The run's stages composed: predictor and simulator (given or from ``cfg``), the engine
    of the prediction side (this process or a second one, :func:`resolve_workers`), SUMO
    started, the plugins' simulator sides; returns once the prediction side is warm."""
    out = Path(cfg.out)
    predictor = predictor if predictor is not None else _build_predictor(cfg)
    if state.sim is None:
        state.sim = _build_simulator(cfg, out, plugins)
    state.workers = workers = resolve_workers(cfg)
    feedback = any(p.acts for p in plugins)
    spec = PredictionSpec(str(out), predictor, cfg.region, cfg.cv_noise, cfg.seed, plugins, feedback,
                          keep_result=cfg.gui, own_process=workers > 1, threads=cfg.threads)
    state.engine = engine = PipelinedEngine(spec, feedback=feedback) if workers > 1 else SerialEngine(spec)
    state.latency_ticks = engine.latency_ticks if feedback else None
    engine.start()  # a second process builds and warms up the prediction side while SUMO starts
    if not state.sim.running:
        state.sim.start()
    state.observers = [(i, o) for i, p in enumerate(plugins) if (o := p.sim_observer(state.sim)) is not None]
    state.facts = engine.ready()
    logger.info("units: %s; %d process%s", state.facts["units_note"], workers, "es" if workers > 1 else "")
    if state.facts["graph_note"]:
        logger.info("graphs: %s", state.facts["graph_note"])


def _stopped_by(exc: BaseException, status: str) -> str:
    """The run's status after ``exc`` ended it (logged); ``status`` for anything else."""
    if isinstance(exc, Terminated):  # SIGTERM, SIGHUP, SIGQUIT
        logger.warning("terminated (%s)", exc.signal_name)
        return f"interrupted ({exc.signal_name})"
    if isinstance(exc, KeyboardInterrupt):
        logger.warning("interrupted by the user")
        return "interrupted"
    if isinstance(exc, UserError):
        logger.error("%s", exc)
        return f"error: {exc}"
    if isinstance(exc, Exception):
        logger.exception("run failed")
        return f"error: {type(exc).__name__}: {' '.join(str(exc).split())}"
    return status


def _finish(cfg: RunConfig, state: _RunState, stop: StopSignals) -> dict:
    """The end of every run, however it ended: the prediction side finishes the folder (or, if
    its process died, the folder is completed from its last commit), SUMO closes, the plugins'
    simulator sides amend the metrics (SUMO's own outputs are complete now), ``metrics.json``
    and the report are written; returns ``metrics.json``."""
    out, engine, part = Path(cfg.out), state.engine, None
    finishing_failed = False  # the folder's parts were not merged (a second signal, a full disk): no report
    try:
        if state.ticks is not None:
            state.ticks.close()
        if engine is not None and engine.started and not engine.dead:
            _say(cfg, "finishing: the last rows, and the parts merged into predictions.parquet and tracks.parquet ...")
            finishing_failed = True
            try:
                part = engine.finish(state.run_part())
            except (KeyboardInterrupt, Terminated):  # a second Ctrl-C / SIGTERM while finishing
                engine.kill()
                logger.warning("stopped while finishing the run folder; `sfem-sumo report %s` completes it", out)
                print(f"stopped while finishing: `sfem-sumo report {out}` completes the run folder",
                      file=sys.stderr, flush=True)
                raise
            finishing_failed = bool(part is not None and not part["finished"])
    finally:
        stop.__exit__(None, None, None)
        if engine is not None:
            engine.close()
        if state.sim is not None:
            try:
                state.sim.close()
            except Exception:
                logger.exception("closing SUMO failed")
        doc = metrics_document(state.run_part(), part)
        if engine is not None and engine.dead:  # the folder completed from its last commit, as `report` does
            doc = _completed_by_recovery(out, state.status) or doc
        for _, observer in state.observers:  # after SUMO closed (its outputs are complete), before metrics.json
            try:
                observer.finish(out, doc)
            except Exception:
                logger.exception("finishing %s failed", type(observer).__name__)
        if not finishing_failed:
            write_json(out / "metrics.json", doc)
        for skip in doc.get("skipped", []):
            logger.info("skipped %d agents of vClass %s: %s", skip["agents"], skip["vclass"], skip["reason"])
        logger.info("status %s; %s", state.status, json.dumps(doc.get("counts", {})))
        t_report = time.perf_counter()
        if part is not None and not finishing_failed:  # a run that got going (not one refused before its first tick)
            _say(cfg, "writing report.html ...")
        try:
            if not finishing_failed:  # not over parts a full disk or a second signal left unmerged
                _write_report(out)
            logger.info("report written in %.1f s", time.perf_counter() - t_report)
        except (KeyboardInterrupt, Terminated):  # the run folder is complete; only the report is missing
            print(f"stopped while writing the report: `sfem-sumo report {out}` writes it", file=sys.stderr,
                  flush=True)
            raise
    return doc
