"""``sfem-sumo run SCENARIO.sumocfg``: predict every road user live inside SUMO and score it.

Run SCENARIO.sumocfg, predict the next 4.8 s (12 ticks of 0.4 s) of every road user with 8 ticks of
history at every tick, score predictions online against what SUMO does, side by side with a
constant-velocity baseline, and write predictions.parquet, tracks.parquet, metrics.json,
config.json, run.log and report.html into --out.
"""

from __future__ import annotations

import argparse
import math
import shlex
from pathlib import Path

from sfem_sumo.commands import add_command, add_duration, validate
from sfem_sumo.errors import UserError
from sfem_sumo.run_schema import DEFAULT_SAVE, DEFAULT_SAVE_EVERY, SAVE_LEVELS
from sfem_sumo.nets.gaussian import DEFAULT_SAMPLING, SAMPLING_SCHEMES


def _radius(text: str) -> float | None:
    if text.lower() in ("none", "off", "0"):
        return None
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"invalid radius {text!r}") from None
    if not (value > 0 and math.isfinite(value)):
        raise argparse.ArgumentTypeError(f"radius must be positive, got {text!r}")
    return value


_noise = validate.numbers(2, "SIGMA_HEADING,SIGMA_SPEED", lo=0.0)  # both finite and >= 0


def add_parser(sub) -> None:
    p = add_command(sub, "run", run,
                    help="run a SUMO scenario with live SFEM-GCN prediction, score it, write a report",
                    doc=__doc__)
    p.add_argument("scenario", metavar="SCENARIO.sumocfg")
    pred = p.add_argument_group("prediction")
    sumo = p.add_argument_group("SUMO")
    p.add_argument("--checkpoint", type=Path, default=None, metavar="CKPT",
                   help="model checkpoint (default: model/sfem_gcn_sumo.pt of the repository)")
    p.add_argument("--out", type=Path, default=None, metavar="DIR",
                   help="output folder (default runs/<scenario>-<YYYYmmdd-HHMMSS>)")
    p.add_argument("--force", action="store_true", help="write into a non-empty --out")
    add_duration(p, "simulated seconds from the config's begin (default: as the config says)")
    pred.add_argument("--samples", type=validate.count, default=20, metavar="K", help="samples per agent (default 20)")
    pred.add_argument("--sampling", choices=SAMPLING_SCHEMES, default=None,
                   help="how the K paths are drawn: independent per step (the paper), correlated (one draw "
                        "per path), sobol (correlated, quasi-random), calibrated (sobol with the checkpoint's "
                        "fitted radius law); default: calibrated for a checkpoint with a calibration "
                        f"(`sfem-sumo calibrate`), else {DEFAULT_SAMPLING}")
    sumo.add_argument("--backend", choices=("libsumo", "traci"), default=None,
                   help="SUMO interface (default libsumo; traci with --gui)")
    sumo.add_argument("--gui", action="store_true", help="run sumo-gui and draw predicted trajectories")
    sumo.add_argument("--max-gui-agents", type=validate.count, default=20, metavar="N",
                   help="agents drawn per tick with --gui (default 20)")
    sumo.add_argument("--region", default=None, metavar="x0,y0,x1,y1",
                   help="predict and score only agents inside this box (metres)")
    pred.add_argument("--radius", type=_radius, default=20.0, metavar="METRES",
                   help="neighbourhood radius: agents closer than this (chained) share a scene graph; "
                   "'none' = one graph for all agents (default 20). A checkpoint with an interaction "
                   "radius uses its own radius instead, which is exact")
    pred.add_argument("--max-scene", type=validate.positive_int, default=64, metavar="N",
                   help="largest scene; bigger neighbourhoods are split with half the radius (default 64; "
                   "not used with an interaction-radius checkpoint)")
    pred.add_argument("--cv-noise", type=_noise, default=None, metavar="SIGMA_HEADING,SIGMA_SPEED",
                   help="give the constant-velocity baseline K noisy samples (choose the noise on "
                   "validation data, e.g. with kinematic.search_noise); default: the checkpoint's "
                   "info['cv_noise'] when present, else deterministic CV only")
    p.add_argument("--seed", type=validate.seed, default=0, help="SUMO and sampling seed (default 0)")
    sumo.add_argument("--sumo-args", default=None, metavar="'OPTIONS'",
                   help="further SUMO options, quoted, e.g. --sumo-args '--scale 4' (4x the demand)")
    p.add_argument("--threads", type=validate.workers, default=1, help="torch threads (default 1)")
    p.add_argument("--workers", type=int, choices=(1, 2), default=None,
                   help="processes: 2 runs SUMO and the prediction side by side (SUMO steps ahead while earlier "
                   "ticks are predicted and scored; --control then acts one tick later), 1 the serial loop "
                   "(default 2 where two cores are free: at least two usable and the load average leaves one "
                   "idle; else 1; always 1 with --gui)")
    p.add_argument("--commit-ticks", type=validate.positive_int, default=50, metavar="N",
                   help="ticks between two commits of the run folder: parquet parts closed and "
                   "metrics.json refreshed, what survives a kill -9 (default 50 = 20 s simulated)")
    p.add_argument("--save", choices=SAVE_LEVELS, default=DEFAULT_SAVE,
                   help="what predictions.parquet keeps: full (mean paths and every sample), mean (mean paths, "
                   "the truth and constant velocity), compact (mean paths to 1/128 m, step by step; the truth "
                   "and constant velocity are rebuilt from tracks.parquet when read (sfem_sumo.run_tables.PredictionRows); "
                   "the whole folder of a 600 s Bologna run 33 MB, about 200 MB per simulated hour), none (no prediction rows; tracks and metrics still); "
                   f"default {DEFAULT_SAVE}")
    p.add_argument("--save-every", type=validate.positive_int, default=DEFAULT_SAVE_EVERY, metavar="N",
                   help="keep the predictions of every N-th tick (metrics use all of them; "
                   f"default {DEFAULT_SAVE_EVERY})")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    from sfem_sumo.safety.cli import add_arguments

    add_arguments(p)  # --careless, --control, --ab


def run(args: argparse.Namespace) -> int:
    from sfem_sumo.closed_loop import (
        MEMORY_CHECK_AGENTS,
        RunConfig,
        check_memory,
        default_checkpoint,
        default_out,
        parse_region,
        prepare_out,
        samples_memory,
    )
    from sfem_sumo.pipeline.engine import default_workers
    from sfem_sumo.predict import Predictor
    from sfem_sumo.safety.cli import (  # --careless, --control, --ab
        control_config,
        run_with_safety,
        warn_deprecated_knobs,
    )
    from sfem_sumo.sim import read_sumocfg

    if args.samples < 0:
        raise UserError("--samples must be >= 0")
    check_memory(samples_memory(args.samples), f"--samples {args.samples} at {MEMORY_CHECK_AGENTS} agents per tick")
    if args.duration is not None and not (args.duration > 0 and math.isfinite(args.duration)):
        raise UserError("--duration must be a positive number of seconds")
    if args.max_gui_agents < 0 or args.max_scene < 1 or args.threads < 1 or args.commit_ticks < 1:
        raise UserError("--max-gui-agents must be >= 0, --max-scene, --threads and --commit-ticks >= 1")
    backend = args.backend or ("traci" if args.gui else "libsumo")
    if args.gui and backend != "traci":
        raise UserError("--gui needs --backend traci")
    if args.gui:
        validate.check_display()
    region = parse_region(args.region)
    try:
        sumo_args = tuple(shlex.split(args.sumo_args or ""))
    except ValueError as exc:  # e.g. an unbalanced quote
        raise UserError(f"--sumo-args {args.sumo_args!r}: {exc}") from None
    read_sumocfg(args.scenario, sumo_args)  # bad input fails before anything is written
    control_config(args)  # so does a bad --control-config file
    warn_deprecated_knobs(args)
    checkpoint = args.checkpoint
    if checkpoint is None:
        checkpoint = default_checkpoint()
        if not checkpoint.is_file():
            raise UserError(f"default checkpoint {checkpoint} not found; train one or pass --checkpoint")
    predictor = Predictor.from_checkpoint(
        checkpoint, samples=args.samples, radius=args.radius, max_scene=args.max_scene, seed=args.seed,
        sampling=args.sampling
    )
    cv_noise = args.cv_noise
    if cv_noise is None:  # validation-chosen noise stored with the checkpoint, if any
        noise = predictor.info.get("cv_noise") if isinstance(predictor.info, dict) else None
        if isinstance(noise, dict) and {"sigma_heading", "sigma_speed"} <= set(noise):
            cv_noise = (float(noise["sigma_heading"]), float(noise["sigma_speed"]))
    out = args.out or default_out(args.scenario)
    lock = prepare_out(out, args.force)  # noqa: F841 - one run per folder: held until this command ends
    cfg = RunConfig(
        scenario=str(args.scenario), checkpoint=str(checkpoint), out=str(out), duration=args.duration,
        samples=args.samples, sampling=args.sampling, backend=backend, gui=args.gui, region=region, radius=args.radius,
        max_scene=args.max_scene, seed=args.seed, max_gui_agents=args.max_gui_agents, quiet=args.quiet,
        cv_noise=cv_noise, threads=args.threads, sumo_args=sumo_args, commit_ticks=args.commit_ticks,
        workers=args.workers if args.workers is not None else default_workers(),
        save=args.save, save_every=args.save_every,
    )
    doc = run_with_safety(cfg, args, predictor, lambda: Predictor.from_checkpoint(
        checkpoint, samples=args.samples, radius=args.radius, max_scene=args.max_scene, seed=args.seed,
        sampling=args.sampling))
    if not args.quiet:
        o, b, c = doc.get("overall", {}), doc.get("baseline_cv", {}).get("overall", {}), doc.get("counts", {})

        def f(v):
            return "n/a" if v is None else f"{v:.2f}"

        print(
            f"{doc['status']}: {doc['duration']:.1f} s simulated, {c.get('scored', 0)} predictions scored "
            f"({c.get('unscored', 0)} unscored); ADE {f(o.get('ADE'))} m (CV {f(b.get('ADE'))}), "
            f"FDE {f(o.get('FDE'))} m (CV {f(b.get('FDE'))}), mADE {f(o.get('mADE'))}; "
            f"real-time factor {f(doc.get('real_time_factor'))}; p50 tick {f(doc['latency_ms']['p50'])} ms -> {out}"
        )
    return 0
