"""Closed-loop benchmark over scenarios x seeds x checkpoints: one ``run`` per cell, one report.

A *cell* is one closed-loop run (:func:`sfem_sumo.closed_loop.run_closed_loop`) of one scenario
with one SUMO seed (also the sampling seed) and one checkpoint. Cells run through
:mod:`sfem_sumo.execution` (a local process pool or Ray; one SUMO per process) and each writes
its own run folder. The layout of ``--out DIR``::

    DIR/runs/<cell>/          the run folder of one cell (metrics.json, report.html, ...) and
                              inputs/: the scenario files and checkpoint it ran on
    DIR/results/<cell>.json   what the driver got back: the cell's spec, status, error, attempts
                              and metrics (without the per-tick list); written atomically last,
                              so only a finished cell has one with status "completed"
    DIR/sweep.json, sweep.csv, cells.csv, report.html   the aggregate (see :func:`aggregate`)

The scenario files (the ``.sumocfg`` and the net, route and additional files it names) and the
checkpoint travel with each task as bytes, so a worker on another machine needs neither the
driver's files nor a shared filesystem; the metrics come back to the driver with the result.

Resumable: a cell whose result says "completed" with the same spec is skipped; one with another
spec (scenario or checkpoint content, duration, samples) stops the sweep with a
:class:`UserError` unless ``force``. A failed cell is recorded with its error and retried once.
"""

from __future__ import annotations

import csv
import hashlib
import io
import json
import math
import os
import shutil
import time
from collections.abc import Sequence
from dataclasses import asdict, dataclass, field, replace
from pathlib import Path

from sfem_sumo.classes import CLASS_NAMES
from sfem_sumo.errors import UserError
from sfem_sumo.execution import EngineConfig, run_tasks
from sfem_sumo.motion import breakdown_overall, pool_breakdowns

#: Model metrics aggregated per scenario x class (CV has ADE/FDE: the deterministic baseline).
MODEL_KEYS = ("ADE", "FDE", "mADE", "mFDE", "aADE", "aFDE")
CV_KEYS = ("ADE", "FDE")
OVERALL = "overall"
ALL_SCENARIOS = "all scenarios"
ATTEMPTS = 2  # a failed cell is retried once

# two-sided 95 % Student t quantiles t_{0.975, df}, df = 1..30 (standard tables)
_T975 = (
    12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228,
    2.201, 2.179, 2.160, 2.145, 2.131, 2.120, 2.110, 2.101, 2.093, 2.086,
    2.080, 2.074, 2.069, 2.064, 2.060, 2.056, 2.052, 2.048, 2.045, 2.042,
)


@dataclass(frozen=True)
class SweepConfig:
    """Options of ``sfem-sumo sweep``.

    Attributes:
        scenarios: ``.sumocfg`` files.
        seeds: SUMO seeds (each also the run's sampling seed).
        out: output folder.
        checkpoints: model checkpoints; every scenario x seed runs with each.
        duration: simulated seconds per run (``None``: as each config says).
        samples: K samples per agent.
        execution: where cells run (:class:`~sfem_sumo.execution.EngineConfig`).
        force: rerun finished cells, and cells made with other settings.
        progress: show a progress bar over cells.
    """

    scenarios: tuple[str, ...]
    seeds: tuple[int, ...]
    out: str
    checkpoints: tuple[str, ...]
    duration: float | None = None
    samples: int = 20
    execution: EngineConfig = field(default_factory=EngineConfig)
    force: bool = False
    progress: bool = True


@dataclass(frozen=True)
class CellSpec:
    """What identifies one cell (stored in its result; a resumed sweep compares it).

    Attributes:
        key: folder/file name of the cell, ``<scenario>__<checkpoint>__seed<N>``.
        scenario: the scenario's name (its ``.sumocfg`` stem, made unique).
        scenario_path: the ``.sumocfg`` as given (on the driver's machine).
        scenario_sha256: hash over the shipped scenario files (names and contents).
        checkpoint: the checkpoint's label (file stem, made unique).
        checkpoint_path: the checkpoint as given (on the driver's machine).
        checkpoint_sha256: hash of the checkpoint file.
        seed: SUMO seed and sampling seed.
        duration: simulated seconds (``None``: as the config says).
        samples: K.
    """

    key: str
    scenario: str
    scenario_path: str
    scenario_sha256: str
    checkpoint: str
    checkpoint_path: str
    checkpoint_sha256: str
    seed: int
    duration: float | None
    samples: int


@dataclass(frozen=True)
class CellTask:
    """A cell as sent to a worker: its spec, where to write, and the input files as bytes.

    Attributes:
        spec: the cell.
        run_dir: the run folder (absolute, the driver's path; on a worker of another machine it
            is created there).
        files: ``(relative path, bytes)`` of the scenario files, relative to a common root.
        sumocfg: the ``.sumocfg``'s path relative to that root.
        checkpoint_name: file name for the checkpoint in the run folder's ``inputs/``.
        checkpoint_bytes: the checkpoint file.
    """

    spec: CellSpec
    run_dir: str
    files: tuple[tuple[str, bytes], ...]
    sumocfg: str
    checkpoint_name: str
    checkpoint_bytes: bytes


# ------------------------------------------------------------------ inputs


def scenario_files(sumocfg: str | Path) -> tuple[Path, tuple[tuple[str, bytes], ...], str]:
    """The files a scenario needs, relative to their common folder: (root, files, sumocfg rel).

    The ``.sumocfg`` plus the net, route and additional files it names (files those name in turn
    are not followed). Raises :class:`UserError` for a missing or malformed config.
    """
    from sfem_sumo.sim import read_sumocfg

    info = read_sumocfg(sumocfg)
    paths = [info.path, info.net_file, *info.route_files, *info.additional_files]
    paths = list(dict.fromkeys(Path(p).resolve() for p in paths))
    root = Path(os.path.commonpath([p.parent for p in paths]))
    files = tuple((p.relative_to(root).as_posix(), p.read_bytes()) for p in paths)
    return root, files, info.path.relative_to(root).as_posix()


def _sha256_files(files: Sequence[tuple[str, bytes]]) -> str:
    h = hashlib.sha256()
    for name, data in sorted(files):
        h.update(name.encode() + b"\0" + len(data).to_bytes(8, "little") + data)
    return h.hexdigest()


def _unique_labels(paths: Sequence[str], suffix: str) -> list[str]:
    """File stems, with the parent folder's name prepended where stems repeat."""
    stems = [Path(p).name.removesuffix(suffix) for p in paths]
    out = []
    for p, s in zip(paths, stems):
        label = s if stems.count(s) == 1 else f"{Path(p).resolve().parent.name}-{s}"
        out.append("".join(c if c.isalnum() or c in "-_." else "_" for c in label))
    if len(set(out)) != len(out):
        raise UserError(f"two inputs have the same name: {', '.join(paths)}; rename one")
    return out


def plan_cells(config: SweepConfig) -> list[CellTask]:
    """Every (scenario, checkpoint, seed) cell of ``config``, inputs read and hashed."""
    if not config.scenarios:
        raise UserError("no SCENARIO.sumocfg given")
    if not config.checkpoints:
        raise UserError("no checkpoint given")
    if len(set(map(str, config.scenarios))) != len(config.scenarios):
        raise UserError("a scenario is given twice")
    if config.samples < 0:
        raise UserError("--samples must be >= 0")
    if config.duration is not None and not (config.duration > 0 and math.isfinite(config.duration)):
        raise UserError("--duration must be a positive number of seconds")
    scen_labels = _unique_labels([str(s) for s in config.scenarios], ".sumocfg")
    ck_labels = _unique_labels([str(c) for c in config.checkpoints], ".pt")
    checkpoints = []
    for path, label in zip(config.checkpoints, ck_labels):
        p = Path(path)
        if not p.is_file():
            raise UserError(f"--checkpoint {p}: no such file")
        data = p.read_bytes()
        checkpoints.append((str(path), label, data, hashlib.sha256(data).hexdigest()))
    out = Path(config.out).resolve()
    tasks = []
    for scen, s_label in zip(config.scenarios, scen_labels):
        _root, files, rel = scenario_files(scen)
        s_hash = _sha256_files(files)
        for ck_path, c_label, data, c_hash in checkpoints:
            for seed in config.seeds:
                key = f"{s_label}__{c_label}__seed{seed}"
                spec = CellSpec(key, s_label, str(scen), s_hash, c_label, ck_path, c_hash, int(seed),
                                config.duration, config.samples)
                tasks.append(CellTask(spec, str(out / "runs" / key), files, rel, Path(ck_path).name, data))
    return tasks


# ------------------------------------------------------------------ one cell (worker process)


def _cv_noise_of(predictor) -> tuple[float, float] | None:
    """The checkpoint's validation-chosen CV noise (``info['cv_noise']``), as ``run`` uses it."""
    noise = predictor.info.get("cv_noise") if isinstance(predictor.info, dict) else None
    if isinstance(noise, dict) and {"sigma_heading", "sigma_speed"} <= set(noise):
        return float(noise["sigma_heading"]), float(noise["sigma_speed"])
    return None


def run_cell(task: CellTask) -> dict:
    """Run one cell in this process: write its inputs and run folder, return its metrics.

    Raises when the run does not complete (the caller records the error). The returned metrics
    are ``metrics.json`` without the per-tick list (its agent counts summarised).
    """
    from sfem_sumo.closed_loop import RunConfig, prepare_out, run_closed_loop
    from sfem_sumo.predict import Predictor

    run_dir = Path(task.run_dir)
    if run_dir.exists():  # a previous attempt's leftovers
        shutil.rmtree(run_dir)
    inputs = run_dir / "inputs"
    scen_root = inputs / "scenario"
    for rel, data in task.files:
        dest = scen_root / rel
        dest.parent.mkdir(parents=True, exist_ok=True)
        dest.write_bytes(data)
    checkpoint = inputs / task.checkpoint_name
    checkpoint.write_bytes(task.checkpoint_bytes)
    spec = task.spec
    predictor = Predictor.from_checkpoint(checkpoint, samples=spec.samples, seed=spec.seed)
    prepare_out(run_dir, force=True)
    cfg = RunConfig(
        scenario=str(scen_root / task.sumocfg), checkpoint=str(checkpoint), out=str(run_dir),
        duration=spec.duration, samples=spec.samples, seed=spec.seed, quiet=True,
        cv_noise=_cv_noise_of(predictor),
    )
    doc = run_closed_loop(cfg, predictor=predictor)
    if doc.get("status") != "completed":
        raise RuntimeError(f"run ended with status {doc.get('status')!r}")
    ticks = doc.pop("ticks", []) or []
    agents = [t.get("n_agents", 0) for t in ticks] or [0]
    doc["agents_per_tick"] = {"mean": sum(agents) / len(agents), "max": max(agents), "ticks": len(ticks)}
    return doc


# ------------------------------------------------------------------ the sweep


def _write_text(path: Path, text: str) -> None:
    """Atomic (:func:`sfem_sumo.io.write_text`), its folder made."""
    from sfem_sumo import io

    path.parent.mkdir(parents=True, exist_ok=True)
    io.write_text(path, text)


def _write_json(path: Path, obj) -> None:
    _write_text(path, json.dumps(_finite(obj), indent=1, allow_nan=False) + "\n")


def _finite(obj):
    if isinstance(obj, float):
        return obj if math.isfinite(obj) else None
    if isinstance(obj, dict):
        return {str(k): _finite(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [_finite(v) for v in obj]
    return obj


def result_path(out: Path, key: str) -> Path:
    return out / "results" / f"{key}.json"


def _load_result(path: Path) -> dict | None:
    try:
        return json.loads(path.read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return None


def _finished(task: CellTask, out: Path, force: bool) -> bool:
    """True for a completed cell with the same spec; :class:`UserError` for another spec."""
    if force:
        return False
    res = _load_result(result_path(out, task.spec.key))
    if res is None or res.get("status") != "completed":
        return False
    made = res.get("spec", {})
    wanted = asdict(task.spec)
    differ = sorted(k for k in wanted if k not in ("scenario_path", "checkpoint_path") and made.get(k) != wanted[k])
    if differ:
        raise UserError(
            f"{out}: cell {task.spec.key} was made with other settings ({', '.join(differ)} differ); "
            "use --force to rerun it or choose another --out"
        )
    return True


def run_sweep(config: SweepConfig) -> dict:
    """Run every unfinished cell (failed ones retried once), then write the aggregate.

    Returns the aggregate (see :func:`aggregate`) with ``failed``: the cells that failed twice.
    """
    from tqdm import tqdm

    tasks = plan_cells(config)
    out = Path(config.out).resolve()
    if out.exists() and not out.is_dir():
        raise UserError(f"--out {out}: exists and is not a folder")
    todo = [t for t in tasks if not _finished(t, out, config.force)]
    out.mkdir(parents=True, exist_ok=True)
    attempts = {t.spec.key: 0 for t in todo}
    bar = tqdm(total=len(tasks), initial=len(tasks) - len(todo), desc="cells", unit="cell",
               disable=not config.progress, dynamic_ncols=True)
    try:
        for _round in range(ATTEMPTS):
            if not todo:
                break
            failed = []
            for outcome in run_tasks(run_cell, todo, config.execution):
                task = todo[outcome.index]
                attempts[task.spec.key] += 1
                record = {
                    "spec": asdict(task.spec), "status": "completed" if outcome.ok else "failed",
                    "error": outcome.error, "attempts": attempts[task.spec.key],
                    "engine": config.execution.engine,
                    "finished": time.strftime("%Y-%m-%dT%H:%M:%S%z"),
                    "run_dir": os.path.relpath(task.run_dir, out), "metrics": outcome.value,
                }
                _write_json(result_path(out, task.spec.key), record)
                if outcome.ok:
                    bar.update(1)
                else:
                    failed.append(task)
                    bar.set_postfix(failed=len(failed), refresh=True)
            todo = failed
    finally:
        bar.close()
    results = [_load_result(result_path(out, t.spec.key)) for t in tasks]
    summary = aggregate([r for r in results if r is not None], config)
    write_outputs(out, summary)
    return summary


# ------------------------------------------------------------------ aggregation


def t_quantile(df: int) -> float:
    """Two-sided 95 % Student t quantile for ``df`` degrees of freedom (df >= 1)."""
    if df < 1:
        return math.nan
    if df <= len(_T975):
        return _T975[df - 1]
    # Cornish-Fisher expansion around the normal quantile (error < 1e-3 for df > 30)
    z = 1.959964
    return z + (z**3 + z) / (4 * df) + (5 * z**5 + 16 * z**3 + 3 * z) / (96 * df**2)


def interval(values: Sequence[float]) -> dict:
    """Mean and 95 % t-interval over seeds: {n, mean, sd, lo, hi} (lo/hi None for n < 2)."""
    v = [float(x) for x in values if x is not None and math.isfinite(float(x))]
    n = len(v)
    if n == 0:
        return {"n": 0, "mean": None, "sd": None, "lo": None, "hi": None}
    mean = sum(v) / n
    if n < 2:
        return {"n": 1, "mean": mean, "sd": None, "lo": None, "hi": None}
    sd = math.sqrt(sum((x - mean) ** 2 for x in v) / (n - 1))
    half = t_quantile(n - 1) * sd / math.sqrt(n)
    return {"n": n, "mean": mean, "sd": sd, "lo": mean - half, "hi": mean + half}


def _rel(a: float | None, b: float | None) -> float | None:
    """(a - b) / b, None when undefined."""
    if a is None or b is None or not b:
        return None
    return (a - b) / b


def row_names(per_class_sets: Sequence[Sequence[str]]) -> list[str]:
    """``overall`` first, then classes in the project's class order, then any others sorted."""
    seen = {c for s in per_class_sets for c in s}
    return [OVERALL] + [c for c in CLASS_NAMES if c in seen] + sorted(seen - set(CLASS_NAMES) - {OVERALL})


def _blocks(metrics: dict, row: str) -> tuple[dict, dict]:
    """(model block, CV block) of one row (``overall`` or a class) of a run's metrics."""
    cv = metrics.get("baseline_cv") or {}
    if row == OVERALL:
        return metrics.get("overall") or {}, cv.get("overall") or {}
    return (metrics.get("per_class") or {}).get(row) or {}, (cv.get("per_class") or {}).get(row) or {}


def auc_values(conflicts, prefix: str = "") -> dict[str, float]:
    """Every number under a key ending in ``_auc`` in a run's ``conflicts`` block, by dotted path."""
    out: dict[str, float] = {}
    if isinstance(conflicts, dict):
        for k, v in conflicts.items():
            name = f"{prefix}{k}"
            if isinstance(v, dict):
                out |= auc_values(v, name + ".")
            elif str(k).endswith("_auc") and isinstance(v, (int, float)) and not isinstance(v, bool):
                out[name] = float(v)
    return out


def _row_stats(per_seed: list[tuple[dict, dict]]) -> dict:
    """Statistics over seeds of one scenario x class: model and CV metrics, relative differences."""
    stats = {"scored": sum(int(m.get("n") or 0) for m, _ in per_seed), "seeds": len(per_seed)}
    for k in MODEL_KEYS:
        stats[k] = interval([m.get(k) for m, _ in per_seed])
    for k in CV_KEYS:
        stats["cv_" + k] = interval([c.get(k) for _, c in per_seed])
        stats["rel_" + k] = _rel(stats[k]["mean"], stats["cv_" + k]["mean"])
    return stats


def _pooled(metric_docs: list[dict], row: str) -> tuple[dict, dict]:
    """Scored-count-weighted means over scenarios of one seed (= the mean over all predictions)."""
    model: dict = {"n": 0}
    cv: dict = {"n": 0}
    sums: dict[str, float] = {}
    for doc in metric_docs:
        m, c = _blocks(doc, row)
        for block, acc, keys, tag in ((m, model, MODEL_KEYS, ""), (c, cv, CV_KEYS, "cv_")):
            n = int(block.get("n") or 0)
            acc["n"] += n
            for k in keys:
                if block.get(k) is not None and n:
                    sums[tag + k] = sums.get(tag + k, 0.0) + block[k] * n
                    sums[tag + k + "#n"] = sums.get(tag + k + "#n", 0.0) + n
    for tag, acc, keys in (("", model, MODEL_KEYS), ("cv_", cv, CV_KEYS)):
        for k in keys:
            w = sums.get(tag + k + "#n", 0.0)
            acc[k] = sums[tag + k] / w if w else None
    return model, cv


def aggregate(results: list[dict], config: SweepConfig | None = None) -> dict:
    """The sweep's aggregate from the cells' results (see ``docs/scale.md``).

    ``groups``: one per checkpoint x scenario (scenario ``"all scenarios"``: per seed the
    scored-count-weighted mean over the scenarios, for seeds where every scenario completed),
    sorted by checkpoint then scenario; each with ``rows`` (overall first, then classes; per row
    the mean and 95 % t-interval over seeds of ADE, FDE, mADE, mFDE, aADE, aFDE and CV ADE/FDE,
    and the relative difference of the means ``rel_ADE`` = (model - CV) / CV), ``real_time_factor``,
    ``wall_seconds``, ``agents_per_tick`` and ``conflicts`` (every ``*_auc`` value of the runs'
    ``conflicts`` blocks, when present). ``cells``: every cell's status, error and headline numbers.
    """
    done = [r for r in results if r.get("status") == "completed" and r.get("metrics")]
    by_group: dict[tuple[str, str], dict[int, dict]] = {}
    for r in done:
        s = r["spec"]
        by_group.setdefault((s["checkpoint"], s["scenario"]), {})[int(s["seed"])] = r["metrics"]
    groups = []
    checkpoints = sorted({ck for ck, _ in by_group})
    for ck in checkpoints:
        scenarios = sorted(sc for c, sc in by_group if c == ck)
        for sc in scenarios:
            groups.append(_group(ck, sc, by_group[(ck, sc)]))
        if len(scenarios) > 1:
            seeds = sorted(set.intersection(*(set(by_group[(ck, sc)]) for sc in scenarios)))
            if seeds:
                per_seed = {seed: [by_group[(ck, sc)][seed] for sc in scenarios] for seed in seeds}
                groups.append(_group(ck, ALL_SCENARIOS, per_seed, pooled=True))
    cells = []
    for r in sorted(results, key=lambda r: (r["spec"]["checkpoint"], r["spec"]["scenario"], r["spec"]["seed"])):
        m = r.get("metrics") or {}
        o, c = _blocks(m, OVERALL)
        cells.append({
            "key": r["spec"]["key"], "scenario": r["spec"]["scenario"], "checkpoint": r["spec"]["checkpoint"],
            "seed": r["spec"]["seed"], "status": r.get("status"), "error": r.get("error"),
            "attempts": r.get("attempts"), "engine": r.get("engine"), "run_dir": r.get("run_dir"),
            "scored": o.get("n"), "ADE": o.get("ADE"), "FDE": o.get("FDE"), "mADE": o.get("mADE"),
            "cv_ADE": c.get("ADE"), "cv_FDE": c.get("FDE"), "real_time_factor": m.get("real_time_factor"),
            "wall_seconds": m.get("wall_seconds"), "duration": m.get("duration"),
            **{f"conflicts.{k}": v for k, v in auc_values(m.get("conflicts")).items()},
        })
    summary = {
        "created": time.strftime("%Y-%m-%dT%H:%M:%S%z"),
        "intervals": "95 % Student t-intervals over seeds (mean +- t_{0.975, n-1} * sd / sqrt(n)); none for one seed",
        "relative_difference": "rel_X = (SFEM-GCN X - CV X) / CV X, from the means over seeds; negative: SFEM-GCN better",
        "n_cells": len(results),
        "n_completed": len(done),
        "failed": [c for c in cells if c["status"] != "completed"],
        "groups": groups,
        "cells": cells,
    }
    if config is not None:
        summary["config"] = {
            "scenarios": [str(s) for s in config.scenarios], "seeds": list(config.seeds),
            "checkpoints": [str(c) for c in config.checkpoints], "duration": config.duration,
            "samples": config.samples, "engine": config.execution.engine, "jobs": config.execution.jobs,
            "address": config.execution.address,
        }
    return summary


def _group(checkpoint: str, scenario: str, per_seed: dict[int, dict | list[dict]], pooled: bool = False) -> dict:
    seeds = sorted(per_seed)
    docs = [per_seed[s] for s in seeds]
    if pooled:
        names = row_names([list(d.get("per_class") or {}) for ds in docs for d in ds])
        rows = {name: _row_stats([_pooled(ds, name) for ds in docs]) for name in names}
        flat = [d for ds in docs for d in ds]
        rtf = interval([_pooled_rtf(ds) for ds in docs])
        # per seed the mean over the scenarios, then the interval over seeds (not over scenarios)
        wall = interval([_mean([d.get("wall_seconds") for d in ds]) for ds in docs])
        agents = interval([_mean([(d.get("agents_per_tick") or {}).get("mean") for d in ds]) for ds in docs])
    else:
        names = row_names([list(d.get("per_class") or {}) for d in docs])
        rows = {name: _row_stats([_blocks(d, name) for d in docs]) for name in names}
        flat = docs
        rtf = interval([d.get("real_time_factor") for d in docs])
        wall = interval([d.get("wall_seconds") for d in docs])
        agents = interval([(d.get("agents_per_tick") or {}).get("mean") for d in docs])
    aucs = [auc_values(d.get("conflicts")) for d in flat]
    conflict_keys = sorted({k for a in aucs for k in a})
    horizon = {}
    if not pooled:
        for tag, get in (("model", lambda d: d.get("per_horizon")), ("cv", lambda d: (d.get("baseline_cv") or {}).get("per_horizon"))):
            curves = [(get(d) or {}).get("overall") or [] for d in docs]
            steps = max((len(c) for c in curves), default=0)
            horizon[tag] = [interval([c[i] if i < len(c) else None for c in curves])["mean"] for i in range(steps)]
    breakdown = pool_breakdowns([d.get("breakdown") for d in flat])
    return {
        "checkpoint": checkpoint, "scenario": scenario, "seeds": seeds, "pooled": pooled,
        "rows": [{"row": name, **stats} for name, stats in rows.items()],
        # every scored prediction of the group's runs pooled (all seeds, all scenarios): the
        # class x motion-kind table and each predictor's overall mean-path ADE/FDE from it
        "breakdown": breakdown,
        "baselines_pooled": breakdown_overall(breakdown),
        "real_time_factor": rtf,
        "wall_seconds": wall,
        "agents_per_tick": agents,
        "conflicts": {k: interval([a.get(k) for a in aucs]) for k in conflict_keys},
        "per_horizon": horizon,
    }


def _mean(values: list) -> float | None:
    return interval(values)["mean"]


def _pooled_rtf(docs: list[dict]) -> float | None:
    """Simulated seconds over wall seconds of one seed's runs together."""
    sim = sum(float(d.get("duration") or 0.0) for d in docs)
    wall = sum(float(d.get("wall_seconds") or 0.0) for d in docs)
    return sim / wall if wall > 0 and sim > 0 else None


# ------------------------------------------------------------------ outputs

_STAT_KEYS = ("mean", "lo", "hi")


def summary_csv(summary: dict) -> str:
    """One row per checkpoint x scenario x class: means, 95 % bounds, relative differences."""
    cols = ["checkpoint", "scenario", "row", "seeds", "scored"]
    for k in MODEL_KEYS:
        cols += [f"{k}_{s}" for s in _STAT_KEYS]
    for k in CV_KEYS:
        cols += [f"cv_{k}_{s}" for s in _STAT_KEYS] + [f"rel_{k}"]
    cols += [f"real_time_factor_{s}" for s in _STAT_KEYS]
    conflict_keys = sorted({k for g in summary["groups"] for k in g["conflicts"]})
    for k in conflict_keys:
        cols += [f"conflicts.{k}_{s}" for s in _STAT_KEYS]
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(cols)
    for g in summary["groups"]:
        for r in g["rows"]:
            line = [g["checkpoint"], g["scenario"], r["row"], r["seeds"], r["scored"]]
            for k in MODEL_KEYS:
                line += [r[k][s] for s in _STAT_KEYS]
            for k in CV_KEYS:
                line += [r["cv_" + k][s] for s in _STAT_KEYS] + [r["rel_" + k]]
            line += [g["real_time_factor"][s] for s in _STAT_KEYS]
            for k in conflict_keys:
                line += [(g["conflicts"].get(k) or {}).get(s) for s in _STAT_KEYS]
            w.writerow(["" if v is None else (f"{v:.6g}" if isinstance(v, float) else v) for v in line])
    return buf.getvalue()


def cells_csv(summary: dict) -> str:
    """One row per cell: status, error, headline numbers."""
    keys = list(dict.fromkeys(k for c in summary["cells"] for k in c))
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(keys)
    for c in summary["cells"]:
        w.writerow(["" if c.get(k) is None else (f"{c[k]:.6g}" if isinstance(c[k], float) else c[k]) for k in keys])
    return buf.getvalue()


def write_outputs(out: Path, summary: dict) -> None:
    """``sweep.json``, ``sweep.csv``, ``cells.csv`` and ``report.html`` in ``out`` (atomic)."""
    from sfem_sumo.report.sweep_page import render_sweep

    _write_json(out / "sweep.json", summary)
    _write_text(out / "sweep.csv", summary_csv(summary))
    _write_text(out / "cells.csv", cells_csv(summary))
    _write_text(out / "report.html", render_sweep(summary))


def with_execution(config: SweepConfig, execution: EngineConfig) -> SweepConfig:
    """The same sweep on another engine (tests, benchmarks)."""
    return replace(config, execution=execution)
