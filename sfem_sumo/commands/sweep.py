"""``sfem-sumo sweep SCENARIO... --seeds A:B --out DIR``: closed-loop runs over scenarios x seeds.

Run 'sfem-sumo run' for every SCENARIO x seed x checkpoint (one SUMO per process, each cell in
DIR/runs/<cell>/), on this machine (--engine local) or a Ray cluster (--engine ray), and write
DIR/report.html, DIR/sweep.json, DIR/sweep.csv and DIR/cells.csv: per scenario x class ADE/FDE and
mADE with 95 % intervals over seeds, constant velocity side by side, real-time factor. Resumable:
finished cells are skipped; a failed cell is recorded and retried once.
"""

from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path

from sfem_sumo.commands import add_command, add_duration, add_no_progress, add_ray, add_seeds, validate
from sfem_sumo.errors import UserError


def add_parser(subparsers) -> argparse.ArgumentParser:
    """Register ``sweep``."""
    p = add_command(subparsers, "sweep", run,
                    help="closed-loop benchmark: one run per scenario x seed x checkpoint, one aggregated report",
                    doc=__doc__)
    p.add_argument("scenarios", nargs="+", metavar="SCENARIO.sumocfg")
    add_seeds(p, " (SUMO and sampling seed)", required=True)
    p.add_argument("--out", required=True, type=Path, metavar="DIR", help="output folder")
    add_duration(p, "simulated seconds per run (default: as each config says)")
    p.add_argument("--checkpoint", action="append", default=None, metavar="CKPT",
                   help="model checkpoint; repeat to compare several (default: the shipped SUMO checkpoint)")
    p.add_argument("--samples", type=validate.count, default=20, metavar="K", help="samples per agent (default 20)")
    add_ray(p, "local: a process pool here (default); ray: a Ray cluster (pip install 'sfem-sumo[ray]')")
    p.add_argument("--jobs", type=validate.workers, default=1, metavar="N",
                   help="parallel runs: processes (local) or CPUs of a Ray instance started here (default 1)")
    p.add_argument("--force", action="store_true", help="rerun finished cells and cells made with other settings")
    add_no_progress(p)
    return p


def run(args: argparse.Namespace) -> int:
    """Build a :class:`~sfem_sumo.sweep.SweepConfig`, run it, print where the report is."""
    from sfem_sumo.execution import EngineConfig
    from sfem_sumo.generate import parse_seeds
    from sfem_sumo.resources import default_checkpoint
    from sfem_sumo.sweep import SweepConfig, run_sweep

    if args.duration is not None and not (args.duration > 0 and math.isfinite(args.duration)):
        raise UserError("--duration must be a positive number of seconds")
    checkpoints = args.checkpoint or [str(default_checkpoint())]
    config = SweepConfig(
        scenarios=tuple(str(s) for s in args.scenarios),
        seeds=parse_seeds(args.seeds),
        out=str(args.out),
        checkpoints=tuple(str(c) for c in checkpoints),
        duration=args.duration,
        samples=args.samples,
        execution=EngineConfig(engine=args.engine, jobs=args.jobs, address=args.address),
        force=args.force,
        progress=not args.no_progress,
    )
    summary = run_sweep(config)
    failed = summary["failed"]
    print(f"{summary['n_completed']} of {summary['n_cells']} cells completed -> {args.out / 'report.html'}")
    for cell in failed:
        print(f"failed: {cell['key']}: {cell['error']}", file=sys.stderr)
    return 1 if failed else 0
