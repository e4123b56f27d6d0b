"""``sfem-sumo calibrate --checkpoint CKPT --data DIR``: fit the ``calibrated`` sampling scheme's table.

Measure, per class and future step, how far the true futures of DIR lie from the checkpoint's mean
path in units of its predicted spread, and store the quantiles in the checkpoint. The checkpoint
then samples with the 'calibrated' scheme by default (same mean and covariance shape, the measured
radius law instead of the Gaussian's). Fit on the training split, never on the data you report on.
"""

from __future__ import annotations

import argparse
import math
import time
from pathlib import Path

from sfem_sumo.checkpoint import load_checkpoint, save_checkpoint
from sfem_sumo.commands import add_command, validate
from sfem_sumo.errors import UserError


def add_parser(sub) -> None:
    p = add_command(sub, "calibrate", run,
                    help="fit a checkpoint's radial sampling calibration on its training data",
                    doc=__doc__)
    p.add_argument("--checkpoint", required=True, type=Path)
    p.add_argument("--data", required=True, type=Path, nargs="+", metavar="DIR",
                   help="folder(s) of trajectory files: the checkpoint's training split")
    p.add_argument("--out", type=Path, default=None, help="write the calibrated checkpoint here (default: in place)")
    p.add_argument("--window-stride", type=validate.integer(), default=1, metavar="N", help="keep every N-th window start (default 1)")
    p.add_argument("--scene-radius", type=validate.positive, default=None, metavar="R",
                   help="split windows into neighbourhoods closer than R (model units), as the model was trained")
    p.add_argument("--max-scene", type=validate.integer(), default=64)
    p.add_argument("--spread", type=validate.positive, default=1.0, metavar="TAU",
                   help="scale the fitted radii by TAU (default 1: the measured law). Below 1 the samples lie "
                   "closer to the mean path: average-over-K errors (aADE) fall and best-of-K errors (mADE) rise; "
                   "choose TAU on val (sfem-sumo tables spread), never on the data you report on")
    p.add_argument("--batch-size", type=validate.integer(), default=1024, help="windows per forward pass")
    p.add_argument("--device", default="cpu")
    p.add_argument("--cache-dir", type=Path, default=None)


def run(args: argparse.Namespace) -> int:
    from sfem_sumo.calibrate import fit_calibration
    from sfem_sumo.commands.evaluate import windows_in_model_units
    from sfem_sumo.data.windows import split_windows_by_radius, thin_windows
    from sfem_sumo.nets.calibration import describe
    from sfem_sumo.run_folder import check_writable

    if args.window_stride < 1 or args.batch_size < 1 or args.max_scene < 1:
        raise UserError("--window-stride, --batch-size and --max-scene must be at least 1")
    if not (args.spread > 0 and math.isfinite(args.spread)):
        raise UserError(f"--spread {args.spread!r}: must be a positive finite number")
    if args.scene_radius is not None and not (args.scene_radius > 0 and math.isfinite(args.scene_radius)):
        raise UserError(f"--scene-radius {args.scene_radius!r}: must be a positive finite number")
    out = args.out or args.checkpoint
    if out.is_dir():
        raise UserError(f"--out {out}: is a folder; give a file name")
    check_writable(out.parent if str(out.parent) else Path("."), "--out folder")
    ckpt = load_checkpoint(args.checkpoint, args.device)
    if not hasattr(ckpt.model.cfg, "coord_scale"):
        raise UserError(f"{args.checkpoint}: a {ckpt.model_name} has no Gaussian path head to calibrate")
    ws, units_note = windows_in_model_units(args.data, ckpt.data, args.cache_dir)
    if args.window_stride > 1:
        ws = thin_windows(ws, args.window_stride)
    if args.scene_radius is not None:
        ws = split_windows_by_radius(ws, args.scene_radius, args.max_scene)
    if ws.n_windows == 0:
        raise UserError(f"{args.data}: no 20-frame windows with at least 2 agents")
    t0 = time.perf_counter()
    cal = fit_calibration(ckpt.model, ws, args.batch_size, args.device)
    if args.spread != 1.0:
        cal = cal.scaled(args.spread)
    info = dict(ckpt.info)
    info["sampling_calibration"] = {
        "data": [str(d) for d in args.data], "window_stride": args.window_stride, "agent_windows": cal.n_agents,
        "scene_radius": args.scene_radius, "max_scene": args.max_scene if args.scene_radius is not None else None,
        "spread": args.spread,
    }
    save_checkpoint(out, ckpt.model, ckpt.data, info, calibration=cal)
    print(units_note)
    spread = f", radii scaled by {args.spread:g}" if args.spread != 1.0 else ""
    print(f"{describe(cal)}{spread}; {time.perf_counter() - t0:.1f} s")
    print(f"wrote {out}: it now samples with --sampling calibrated by default")
    return 0
