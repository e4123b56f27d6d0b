"""Synthetic trajectory data from SUMO: one simulation per seed, sampled every 0.4 s.

Seeds run in spawned worker processes (libsumo allows one simulation per process at a time).
Each writes one file ``seed_NNNN.txt`` in the processed format ``frame agent_id x y label``
(metres, SUMO coordinates as-is with y up; frame = tick index; agent_id = the simulator's track
id, so an agent that teleports becomes a new track). ``meta.json`` beside the files records units, time
step, scenario, seeds, SUMO version, class counts and duration. With a split, files go into
``train/``, ``val/``, ``test/`` subfolders.

Writes are atomic, and seeds whose file exists are skipped unless ``force``: an interrupted run
keeps its finished seeds and a rerun completes the rest.
"""

from __future__ import annotations

import json
import math
import os
import time
from collections.abc import Sequence
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np

from sfem_sumo.classes import CLASS_NAMES
from sfem_sumo.errors import UserError

SPLIT_NAMES = ("train", "val", "test")
DEFAULT_DURATION_S = 600.0
#: Per-seed statistics live here (the final meta.json is assembled from them).
STATS_DIR = ".seeds"


@dataclass(frozen=True)
class GenerateConfig:
    """Options of one ``generate`` run.

    Attributes:
        sumocfg: the scenario's ``.sumocfg``.
        seeds: seeds to run (SUMO ``--seed``).
        out: output directory.
        duration: simulated seconds per seed; ``None``: the config's end - begin, else 600 s.
        jobs: simulations run in parallel (processes).
        split: (train, val, test) fractions, or ``None`` to write all files into ``out``.
        force: rerun seeds whose file already exists.
        backend: ``"libsumo"`` or ``"traci"``.
        step_length: SUMO step length (must divide 0.4 s); ``None`` keeps/overrides as
            :class:`~sfem_sumo.sim.SimConfig` does.
        progress: show a progress bar.
        engine: where seeds run: ``"local"`` (process pool) or ``"ray"``
            (:mod:`sfem_sumo.execution`).
        address: Ray cluster address (``engine="ray"``); ``None``: a Ray instance started here.
    """

    sumocfg: Path
    seeds: tuple[int, ...]
    out: Path
    duration: float | None = None
    jobs: int = 1
    split: tuple[float, float, float] | None = None
    force: bool = False
    backend: str = "libsumo"
    step_length: float | None = None
    progress: bool = True
    engine: str = "local"
    address: str | None = None


@dataclass(frozen=True)
class SeedJob:
    """One seed's simulation, as sent to a worker process."""

    sumocfg: str
    seed: int
    begin: float
    duration: float
    out_file: str
    stats_file: str
    backend: str
    step_length: float


# ------------------------------------------------------------------ option parsing


def parse_seeds(text: str) -> tuple[int, ...]:
    """``"A:B"`` -> A..B-1 (Python range); ``"1,5,7"`` -> those seeds."""
    text = text.strip()
    try:
        if ":" in text:
            a, b = (int(p) for p in text.split(":"))
            seeds = tuple(range(a, b))
        else:
            seeds = tuple(int(p) for p in text.split(",") if p.strip())
    except ValueError:
        raise UserError(f"--seeds {text!r}: expected A:B (seeds A..B-1) or a list like 1,5,7") from None
    if not seeds:
        raise UserError(f"--seeds {text!r} selects no seed (A:B means A..B-1; B must exceed A)")
    if any(s < 0 for s in seeds):
        raise UserError(f"--seeds {text!r}: seeds must be >= 0")
    if len(set(seeds)) != len(seeds):
        raise UserError(f"--seeds {text!r}: seeds repeat")
    return seeds


def parse_split(text: str) -> tuple[float, float, float]:
    """``"0.8,0.1,0.1"`` or ``"0.8:0.1:0.1"`` -> (train, val, test) fractions summing to 1."""
    parts = text.replace(":", ",").split(",")
    try:
        values = tuple(float(p) for p in parts)
    except ValueError:
        raise UserError(f"--split {text!r}: expected three fractions train,val,test") from None
    if len(values) != 3 or any(v < 0 or not math.isfinite(v) for v in values):
        raise UserError(f"--split {text!r}: expected three non-negative fractions train,val,test")
    total = sum(values)
    if not math.isclose(total, 1.0, abs_tol=1e-6):
        raise UserError(f"--split {text!r}: fractions sum to {total:g}, not 1")
    return values  # type: ignore[return-value]


def assign_splits(seeds: Sequence[int], fractions: tuple[float, float, float]) -> dict[int, str]:
    """Seed -> split name, deterministic: sorted seeds fill train, then val, then test.

    Counts are the largest-remainder rounding of ``fractions * len(seeds)``; every split with a
    non-zero fraction gets at least one seed when there are enough seeds.
    """
    ordered = sorted(seeds)
    n = len(ordered)
    exact = [f * n for f in fractions]
    counts = [math.floor(e) for e in exact]
    for i in sorted(range(3), key=lambda i: (counts[i] - exact[i], i))[: n - sum(counts)]:
        counts[i] += 1
    nonzero = [i for i in range(3) if fractions[i] > 0]
    if n >= len(nonzero):
        for i in nonzero:
            if counts[i] == 0:
                donor = max(range(3), key=lambda j: (counts[j], -j))
                counts[donor] -= 1
                counts[i] += 1
    names = [SPLIT_NAMES[i] for i in range(3) for _ in range(counts[i])]
    return dict(zip(ordered, names, strict=True))


def seed_file_name(seed: int) -> str:
    """File name of one seed's trajectories."""
    return f"seed_{seed:04d}.txt"


# ------------------------------------------------------------------ one seed (worker process)


def simulate_seed(job: SeedJob) -> dict:
    """Run one seed and write its trajectory file and statistics; returns the statistics."""
    from sfem_sumo.data.trajectories import write_trajectory_file
    from sfem_sumo.sim import TICK_SECONDS, SimConfig, Simulator

    start = time.perf_counter()
    config = SimConfig(
        job.sumocfg,
        backend=job.backend,
        step_length=job.step_length,
        seed=job.seed,
        extra_args=("--no-warnings", "true", "--end", repr(job.begin + job.duration)),
    )
    frames, tracks, xys, classes = [], [], [], []
    n_ticks = int(round(job.duration / TICK_SECONDS))
    with Simulator(config) as sim:
        for _ in range(n_ticks):
            if sim.min_expected_number <= 0:
                break
            snap = sim.step()
            if len(snap):
                frames.append(np.full(len(snap), snap.tick, dtype=np.int64))
                tracks.append(snap.track_ids)
                xys.append(snap.xy)
                classes.append(snap.class_id)
        simulated = (sim.tick + 1) * TICK_SECONDS
        skipped = sim.skipped_by_vclass
        skipped_why = sim.skipped
        teleports = sim.teleport_count
    if not frames:
        raise UserError(
            f"{Path(job.sumocfg).name}: seed {job.seed}: no road user of a known class appeared "
            f"in {simulated:g} s"
        )
    frame = np.concatenate(frames)  # (R,)
    track = np.concatenate(tracks)  # (R,)
    xy = np.concatenate(xys)  # (R, 2)
    cls = np.concatenate(classes)  # (R,)
    out_file = Path(job.out_file)
    out_file.parent.mkdir(parents=True, exist_ok=True)
    stats = {
        "seed": job.seed,
        "file": out_file.name,
        "sumocfg": job.sumocfg,
        "duration_s": job.duration,
        "step_length": job.step_length,
        "rows": _count_by_class(cls),
        "tracks": _count_by_class(_track_classes(track, cls)),
        "ticks": int(frame.max()) + 1,
        "simulated_s": simulated,
        "teleports": teleports,
        "skipped_by_vclass": skipped,
        "skipped": skipped_why,  # [{vclass, agents, reason}]
        "wall_s": round(time.perf_counter() - start, 3),
    }
    _write_json(Path(job.stats_file), stats)  # first the stats: a file without stats is rerun
    write_trajectory_file(out_file, frame, track, xy, cls)
    return stats


def _copies(out: Path, seed: int) -> list[Path]:
    """Existing files of ``seed`` in ``out`` and its split folders."""
    name = seed_file_name(seed)
    return [p for p in [out / name] + [out / s / name for s in SPLIT_NAMES] if p.is_file()]


def _finished(job: SeedJob, out: Path) -> bool:
    """True when ``job``'s file and statistics exist and were made with the same settings.

    Raises :class:`UserError` when the seed exists with other settings or in another split.
    """
    copies = _copies(out, job.seed)
    stats_file = Path(job.stats_file)
    if not copies or not stats_file.is_file():
        return False
    if copies != [Path(job.out_file)]:
        raise UserError(
            f"{out}: seed {job.seed} was written as {copies[0].relative_to(out)}, but this run puts it "
            f"in {Path(job.out_file).relative_to(out)} (another --split or seed range); use --force "
            "to rewrite it or choose another --out"
        )
    try:
        stats = json.loads(stats_file.read_text(encoding="utf-8"))
    except (OSError, ValueError):  # a half-written or corrupt statistics file: run the seed again
        return False
    if not isinstance(stats, dict):
        return False
    made = (stats.get("sumocfg"), stats.get("duration_s"), stats.get("step_length"))
    wanted = (job.sumocfg, job.duration, job.step_length)
    if made != wanted:
        raise UserError(
            f"{out}: seed {job.seed} was made with other settings (scenario, duration, step length "
            f"= {made}, now {wanted}); use --force to rewrite it or choose another --out"
        )
    return True


def _track_classes(track: np.ndarray, cls: np.ndarray) -> np.ndarray:
    _, first = np.unique(track, return_index=True)
    return cls[first]


def _count_by_class(cls: np.ndarray) -> dict[str, int]:
    counts = np.bincount(cls, minlength=len(CLASS_NAMES))
    return {name: int(counts[i]) for i, name in enumerate(CLASS_NAMES)}


def _write_json(path: Path, data: dict) -> None:
    """Strict JSON, atomically (:func:`sfem_sumo.io.write_json`), its folder made."""
    from sfem_sumo import io

    path.parent.mkdir(parents=True, exist_ok=True)
    io.write_json(path, data, indent=2)


# ------------------------------------------------------------------ the whole run


def generate(config: GenerateConfig) -> dict:
    """Run all seeds (skipping finished ones unless ``force``) and write ``meta.json``.

    Returns the metadata written. Raises :class:`UserError` for bad input; the first failing
    seed stops the run (finished seeds stay on disk).
    """
    from sfem_sumo.sim import (
        TICK_SECONDS,
        SimConfig,
        read_sumocfg,
        resolve_step_length,
        sumo_version,
    )

    info = read_sumocfg(config.sumocfg)
    sim_config = SimConfig(config.sumocfg, backend=config.backend, step_length=config.step_length)
    step_length, overridden = resolve_step_length(sim_config, info)
    if overridden and config.step_length is None:
        import logging

        logging.getLogger(__name__).warning(
            "%s: step length %g s does not divide %g s; running with --step-length %g",
            info.path, info.step_length, TICK_SECONDS, step_length,
        )
    if config.duration is not None:
        duration = float(config.duration)
    elif info.end is not None and info.end > info.begin:
        duration = info.end - info.begin
    else:
        duration = DEFAULT_DURATION_S
    if not (duration >= TICK_SECONDS and math.isfinite(duration)):
        raise UserError(f"--duration {duration:g}: must be at least {TICK_SECONDS} s")
    if config.jobs < 1:
        raise UserError(f"--jobs {config.jobs}: must be >= 1")
    out = Path(config.out)
    if out.exists() and not out.is_dir():
        raise UserError(f"--out {out}: exists and is not a directory")
    from sfem_sumo.run_folder import check_writable, lock_folder

    check_writable(out)  # before any seed runs
    lock = lock_folder(out, "generate")  # noqa: F841 - one generate per folder, held until this function returns
    splits = assign_splits(config.seeds, config.split) if config.split else {}

    jobs = []
    for seed in config.seeds:
        folder = out / splits[seed] if splits else out
        out_file = folder / seed_file_name(seed)
        stats_file = out / STATS_DIR / f"seed_{seed:04d}.json"
        jobs.append(
            SeedJob(
                sumocfg=str(info.path),
                seed=seed,
                begin=info.begin,
                duration=duration,
                out_file=str(out_file),
                stats_file=str(stats_file),
                backend=config.backend,
                step_length=step_length,
            )
        )
    todo = [j for j in jobs if config.force or not _finished(j, out)]
    out.mkdir(parents=True, exist_ok=True)
    for j in todo:  # a forced rerun, or a seed now in another split: drop stale copies
        for stale in _copies(out, j.seed):
            if stale != Path(j.out_file):
                stale.unlink()
    from sfem_sumo.execution import EngineConfig

    _run_jobs(todo, EngineConfig(config.engine, config.jobs, config.address), config.progress)

    per_file = {}
    for j in jobs:
        stats = json.loads(Path(j.stats_file).read_text(encoding="utf-8"))
        rel = os.path.relpath(j.out_file, out)
        per_file[rel] = stats
    total_rows = {n: sum(s["rows"][n] for s in per_file.values()) for n in CLASS_NAMES}
    total_tracks = {n: sum(s["tracks"][n] for s in per_file.values()) for n in CLASS_NAMES}
    meta = {
        "format": "frame agent_id x y label",
        "units": "m",
        "time_step": TICK_SECONDS,
        "coordinates": "SUMO network coordinates, x east, y up (north)",
        "agent_id": "track id: unique per file; a teleported agent starts a new track",
        "scenario": info.path.stem,
        "scenario_path": str(info.path),
        "seeds": list(config.seeds),
        "split": {name: [s for s in config.seeds if splits[s] == name] for name in SPLIT_NAMES}
        if splits
        else None,
        "split_fractions": list(config.split) if config.split else None,
        "duration_s": duration,
        "sumo_step_length": step_length,
        "backend": config.backend,
        "sumo_version": sumo_version(),
        "files": per_file,
        "total": {"rows": total_rows, "tracks": total_tracks},
    }
    _write_json(out / "meta.json", meta)
    return meta


def _run_jobs(jobs: list[SeedJob], engine, progress: bool) -> None:
    """Run seeds through :func:`sfem_sumo.execution.run_tasks` (one simulation per process).

    The first failure, or Ctrl-C, cancels the remaining seeds and ends the workers at once;
    seeds already finished stay on disk.
    """
    if not jobs:
        return
    from tqdm import tqdm

    from sfem_sumo.execution import run_tasks

    bar = tqdm(total=len(jobs), desc="seeds", unit="seed", disable=not progress)
    outcomes = run_tasks(simulate_seed, jobs, engine)
    try:
        for outcome in outcomes:
            if outcome.exception is not None:
                raise outcome.exception  # the worker's UserError
            bar.update(1)
    finally:
        outcomes.close()  # stopped early: the remaining seeds are cancelled, workers ended
        bar.close()


def config_as_dict(config: GenerateConfig) -> dict:
    """The run options as JSON-friendly values."""
    d = asdict(config)
    d["sumocfg"], d["out"] = str(config.sumocfg), str(config.out)
    return d
