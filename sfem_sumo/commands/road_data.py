"""``sfem-sumo road-data``: training windows with observable road context from SUMO runs.

Simulate each SCENARIO for each seed with road context read every 0.4 s tick and write one .npz of
windows: 8 observed and 12 true future positions per agent, its lanes ahead, their signals, blinkers
and leader (sfem_sumo/road_data.py). Never the routes.
"""

from __future__ import annotations

import argparse
from pathlib import Path

from sfem_sumo.commands import add_command, add_no_progress, add_seeds, validate


def add_parser(subparsers) -> argparse.ArgumentParser:
    """Register ``road-data``."""
    p = add_command(subparsers, "road-data", run,
                    help="simulate scenarios and write windows with road context (for sfem-sumo train-road)",
                    doc=__doc__)
    p.add_argument("scenarios", nargs="+", type=Path, metavar="SCENARIO")
    add_seeds(p, " (default 0)", default="0")
    p.add_argument("--duration", type=validate.number(lo=0.0, hi=1e7, lo_open=True), default=600.0, metavar="SECONDS", help="simulated seconds per run (default 600)")
    p.add_argument("--stride", type=validate.positive_int, default=10, metavar="TICKS", help="a window every this many ticks (default 10)")
    p.add_argument("--all-agents", action="store_true",
                   help="also agents with no lane ahead (persons, vehicles off the network); default: only those on lanes")
    p.add_argument("--out", type=Path, required=True, metavar="FILE.npz")
    add_no_progress(p)
    return p


def run(args: argparse.Namespace) -> int:
    import numpy as np
    from tqdm import tqdm

    from sfem_sumo.errors import UserError
    from sfem_sumo.generate import parse_seeds
    from sfem_sumo.io import atomic_write
    from sfem_sumo.road_data import collect, merge

    for s in args.scenarios:
        if not s.is_file():
            raise UserError(f"{s}: scenario not found")
    seeds = parse_seeds(args.seeds)
    runs = [(s, seed) for s in args.scenarios for seed in seeds]
    ticks = int(round(args.duration / 0.4))
    blocks = []
    with tqdm(total=ticks * len(runs), unit="tick", disable=args.no_progress) as bar:
        for scenario, seed in runs:
            bar.set_postfix_str(f"{scenario.stem} seed {seed}")
            blocks.append(collect(scenario, seed, args.duration, args.stride, progress=bar.update,
                                  lanes_only=not args.all_agents))
    windows = merge(blocks)
    if not windows:
        raise UserError("no agent was present for 20 ticks in any run: no windows to write")
    atomic_write(args.out, lambda f: np.savez(f, **windows))
    print(f"wrote {len(windows['obs'])} windows from {len(runs)} runs to {args.out}")
    return 0
