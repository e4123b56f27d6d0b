"""``sfem-sumo evaluate --checkpoint CKPT --data DIR``: metric tables of a trained model."""

from __future__ import annotations

import argparse
import time
from pathlib import Path

import numpy as np

from sfem_sumo.checkpoint import DataSpec, load_checkpoint
from sfem_sumo.classes import CLASS_NAMES
from sfem_sumo.commands import add_command, validate
from sfem_sumo.data.resample import load_windows_converted
from sfem_sumo.data.units import data_spec_for
from sfem_sumo.data.windows import WindowSet, concat_windows, load_window_dirs, split_windows_by_radius, thin_windows
from sfem_sumo.errors import UserError
from sfem_sumo.evaluate import evaluate_model
from sfem_sumo.kinematic import CV_STEPS, constant_velocity_baselines
from sfem_sumo.metrics import METRIC_KEYS
from sfem_sumo.nets.gaussian import DEFAULT_SAMPLING, SAMPLING_SCHEMES, resolve_sampling
from sfem_sumo.nets.sfem_gcn import count_parameters


def add_parser(sub) -> None:
    p = add_command(sub, "evaluate", run, help="evaluate a checkpoint on a folder of trajectory files",
                    doc=__doc__)
    p.add_argument("--checkpoint", required=True, type=Path)
    p.add_argument("--data", required=True, type=Path, nargs="+", metavar="DIR", help="folder(s) of trajectory files (e.g. the test split)")
    p.add_argument("--samples", type=validate.integer(), default=20, help="K samples per agent (default 20)")
    p.add_argument("--seeds", type=validate.integer(), default=5, help="evaluation seeds 0..N-1 (default 5)")
    p.add_argument("--sampling", choices=SAMPLING_SCHEMES, default=None,
                   help="how the K paths are drawn: independent per step (the paper), correlated (one draw "
                        "per path), sobol (correlated, quasi-random), calibrated (sobol with the radius law "
                        "fitted by `sfem-sumo calibrate`); default: calibrated for a checkpoint that has a "
                        f"calibration, else {DEFAULT_SAMPLING}")
    p.add_argument("--json", type=Path, default=None, help="write the metrics as JSON here")
    p.add_argument("--save-samples", type=Path, default=None, metavar="OUT.npz", help="write arrays to recompute every metric")
    p.add_argument("--batch-size", type=validate.integer(), default=1024, help="windows per forward pass")
    p.add_argument("--device", default="cpu")
    p.add_argument("--scene-radius", type=validate.positive, default=None, metavar="R",
                   help="split windows into neighbourhoods closer than R (model units) as 'run' does")
    p.add_argument("--max-scene", type=validate.integer(), default=64)
    p.add_argument("--window-stride", type=validate.integer(), default=1, metavar="N",
                   help="keep every N-th window start (as train's option): long generated SUMO runs have "
                        "windows overlapping in 19 of 20 frames; default 1 keeps all")
    p.add_argument("--cache-dir", type=Path, default=None)


def format_table(result: dict) -> str:
    """A plain-text table: rows overall + classes, columns the metric keys (mean ± std)."""
    head = f"{'':12s}{'agents':>8s}" + "".join(f"{k:>16s}" for k in METRIC_KEYS)
    lines = [head]
    blocks = [("overall", result["overall"])] + [(n, result["per_class"][n]) for n in CLASS_NAMES if n in result["per_class"]]
    for name, block in blocks:
        cells = "".join(f"{block[k]['mean']:9.2f} ±{block[k]['std']:5.2f}" for k in METRIC_KEYS)
        lines.append(f"{name:12s}{block['n_agents']:8d}{cells}")
    return "\n".join(lines)


def format_cv_comparison(result: dict) -> str:
    """ADE/FDE of the model's mean against each deterministic CV, overall and per class, with the
    relative difference (negative: the model is better)."""
    lines = [f"{'mean vs CV':12s}{'agents':>8s}{'ADE':>9s}" + "".join(f"{'CV' + str(n) + ' ADE':>11s}{'':>8s}" for n in CV_STEPS)
             + f"{'FDE':>9s}" + "".join(f"{'CV' + str(n) + ' FDE':>11s}{'':>8s}" for n in CV_STEPS)]
    names = ["overall"] + [n for n in CLASS_NAMES if n in result["per_class"]]
    for name in names:
        ours = result["overall"] if name == "overall" else result["per_class"][name]
        cells = ""
        for metric in ("ADE", "FDE"):
            mine = ours[metric]["mean"]
            cells += f"{mine:9.2f}"
            for n in CV_STEPS:
                cv_block = result["constant_velocity"][f"last_{n}"]
                cv = (cv_block["overall"] if name == "overall" else cv_block["per_class"][name])[metric]
                change = 100.0 * (mine - cv) / cv if cv > 0 else float("nan")
                cells += f"{cv:11.2f}{change:+7.1f}%"
        lines.append(f"{name:12s}{ours['n_agents']:8d}{cells}")
    return "\n".join(lines)


def windows_in_model_units(dirs: list[Path], model: DataSpec, cache_dir: Path | None) -> tuple[WindowSet, str]:
    """Windows of ``dirs``, converted to the model's units and time step when the data differ."""
    specs = [data_spec_for(d) for d in dirs]
    same = all(s.units == model.units and abs(s.time_step - model.time_step) < 1e-6 for s in specs)
    if same:
        return load_window_dirs(dirs, cache_dir=cache_dir), f"data in the model's units ({model.units})"
    parts = [load_windows_converted(d, model) for d in dirs]
    return concat_windows([p[0] for p in parts]), parts[0][1]


def run(args: argparse.Namespace) -> int:
    from sfem_sumo.closed_loop import check_memory
    from sfem_sumo.run_folder import check_writable, write_json

    if args.samples < 1 or args.seeds < 1 or args.batch_size < 1 or args.max_scene < 1 or args.window_stride < 1:
        raise UserError("--samples, --seeds, --batch-size, --max-scene and --window-stride must be at least 1")
    if args.scene_radius is not None and not (args.scene_radius > 0 and np.isfinite(args.scene_radius)):
        raise UserError(f"--scene-radius {args.scene_radius!r}: must be a positive finite number")
    for option, path in (("--json", args.json), ("--save-samples", args.save_samples)):
        if path is not None:  # fail before the evaluation, not after it
            if path.is_dir():
                raise UserError(f"{option} {path}: is a folder; give a file name")
            check_writable(path.parent if str(path.parent) else Path("."), f"{option} folder")
    ckpt = load_checkpoint(args.checkpoint, args.device)
    model = ckpt.model
    try:
        args.sampling = resolve_sampling(args.sampling, ckpt.calibration)
    except ValueError as exc:
        raise UserError(f"{args.checkpoint}: {exc}") from None
    ws, units_note = windows_in_model_units(args.data, ckpt.data, args.cache_dir)
    if args.window_stride > 1:
        ws = thin_windows(ws, args.window_stride)
        units_note += f"; every {args.window_stride}th window start"
    if args.scene_radius is not None:
        ws = split_windows_by_radius(ws, args.scene_radius, args.max_scene)
        units_note += f"; windows split into neighbourhoods of radius {args.scene_radius:g} {ckpt.data.units}"
    if ws.n_windows == 0:
        raise UserError(f"{args.data}: no 20-frame windows with at least 2 agents")
    # samples of every agent are kept (K, A, 12, 2) float32, plus about as much in working arrays
    check_memory(2 * args.samples * ws.n_agents * ws.config.pred_len * 2 * 4,
                 f"--samples {args.samples} for {ws.n_agents:,} agents")
    t0 = time.perf_counter()
    summary, first = evaluate_model(
        model, ws, args.samples, args.seeds, args.batch_size, args.device, args.sampling, ckpt.calibration
    )
    seconds = time.perf_counter() - t0
    result = {
        **summary,
        "n_windows": ws.n_windows,
        "n_agents": ws.n_agents,
        "params": count_parameters(model),
        "samples": args.samples,
        "seeds": args.seeds,
        "sampling": args.sampling,
        "window_stride": args.window_stride,
        "units": ckpt.data.units,
        "meters_per_unit": ckpt.data.meters_per_unit,
        "time_step": ckpt.data.time_step,
        "units_note": units_note,
        "checkpoint": str(args.checkpoint),
        "data": [str(d) for d in args.data],
        "seconds": seconds,
        "note": "mean and std over evaluation seeds; NLL is per future step in model units",
        "constant_velocity": constant_velocity_baselines(ws),
    }
    print(
        f"{args.checkpoint}: {result['params']:,} parameters, {ws.n_windows:,} windows, {ws.n_agents:,} agents, "
        f"K={args.samples} ({args.sampling} sampling), {args.seeds} seeds, units {ckpt.data.units}, {seconds:.1f} s"
    )
    print(units_note)
    print(format_table(result))
    print(format_cv_comparison(result))
    if args.json:
        write_json(args.json, result)  # strict JSON: a non-finite number is written as null
    if args.save_samples:
        args.save_samples.parent.mkdir(parents=True, exist_ok=True)
        obs_len = ws.config.obs_len
        np.savez_compressed(
            args.save_samples,
            samples=first.samples,  # (K, A, T_pred, 2), seed 0
            mean=first.mean,  # (A, T_pred, 2)
            truth=ws.traj[:, obs_len:],  # (A, T_pred, 2)
            observed=ws.traj[:, :obs_len],  # (A, T_obs, 2)
            class_id=ws.class_id,
            window_id=ws.agent_window,
            nll=first.nll,
            class_names=np.asarray(CLASS_NAMES),
            units=np.asarray(ckpt.data.units),
        )
    return 0
