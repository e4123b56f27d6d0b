"""``sfem-sumo generate``: synthetic trajectory files from a SUMO scenario, one per seed.

Run SCENARIO.sumocfg once per seed (each in its own process), sample all road users every 0.4 s and
write one 'frame agent_id x y label' file per seed (metres, SUMO coordinates, y up) plus meta.json.
"""

from __future__ import annotations

import argparse
from pathlib import Path

from sfem_sumo.commands import add_command, add_duration, add_no_progress, add_ray, add_seeds, validate


def add_parser(subparsers) -> argparse.ArgumentParser:
    """Register ``generate``."""
    p = add_command(subparsers, "generate", run,
                    help="simulate a SUMO scenario for several seeds and write trajectory files",
                    doc=__doc__)
    p.add_argument("sumocfg", type=Path, metavar="SCENARIO.sumocfg")
    add_seeds(p, required=True)
    p.add_argument("--out", required=True, type=Path, metavar="DIR", help="output directory")
    add_duration(p, "simulated seconds per seed (default: the config's end - begin, else 600)")
    p.add_argument("--jobs", type=validate.workers, default=1, metavar="N",
                   help="parallel simulations: processes (local) or CPUs of a Ray instance started here (default 1)")
    add_ray(p, "local: a process pool here (default); ray: a Ray cluster (pip install 'sfem-sumo[ray]'; "
            "on several machines DIR and the scenario must be on a filesystem they share)")
    p.add_argument(
        "--split",
        default=None,
        metavar="TRAIN,VAL,TEST",
        help="fractions, e.g. 0.8,0.1,0.1: write DIR/train, DIR/val, DIR/test by seed",
    )
    p.add_argument("--force", action="store_true", help="rerun seeds whose file exists")
    p.add_argument(
        "--backend", choices=("libsumo", "traci"), default="libsumo", help="SUMO interface"
    )
    p.add_argument(
        "--step-length",
        type=validate.positive,
        default=None,
        metavar="SECONDS",
        help="SUMO step length, must divide 0.4 (default: the config's if it does, else 0.4)",
    )
    add_no_progress(p)
    return p


def run(args: argparse.Namespace) -> int:
    """Parse options into a :class:`~sfem_sumo.generate.GenerateConfig` and run it."""
    from sfem_sumo.generate import GenerateConfig, generate, parse_seeds, parse_split
    from sfem_sumo.sim import SimConfig

    if args.step_length is not None:
        SimConfig(args.sumocfg, step_length=args.step_length)  # validates the step length
    config = GenerateConfig(
        sumocfg=args.sumocfg,
        seeds=parse_seeds(args.seeds),
        out=args.out,
        duration=args.duration,
        jobs=args.jobs,
        split=parse_split(args.split) if args.split else None,
        force=args.force,
        backend=args.backend,
        step_length=args.step_length,
        progress=not args.no_progress,
        engine=args.engine,
        address=args.address,
    )
    meta = generate(config)
    total = meta["total"]["tracks"]
    summary = ", ".join(f"{n} {c}" for n, c in total.items() if c)
    print(f"wrote {len(meta['files'])} files to {args.out} (tracks: {summary})")
    return 0
