"""``sfem-sumo synth``: build synthetic SUMO scenarios (netgenerate networks, randomTrips demand).

Build N SUMO scenarios into OUT_DIR: networks from netgenerate (grid, spider, random; sidewalks,
crossings, traffic lights, bus lanes and stops), randomTrips.py demand for walkers, cyclists, cars
and buses, and one .sumocfg each, ready for 'sfem-sumo generate' and 'sfem-sumo run'. Deterministic
for a seed; finished scenarios are skipped on a rerun.
"""

from __future__ import annotations

import argparse
from pathlib import Path

from sfem_sumo.commands import add_command, add_no_progress, validate


def add_parser(subparsers) -> argparse.ArgumentParser:
    """Register ``synth``."""
    p = add_command(subparsers, "synth", run,
                    help="build synthetic SUMO scenarios (grid/spider/random networks, 4-class demand)",
                    doc=__doc__)
    p.add_argument("out", type=Path, metavar="OUT_DIR")
    p.add_argument("--networks", type=int, required=True, metavar="N", help="number of scenarios")
    p.add_argument("--seed", type=int, default=0, metavar="S", help="seed of the set (default 0)")
    p.add_argument("--kinds", default="grid,spider,rand", help="network kinds, cycled (default grid,spider,rand)")
    p.add_argument(
        "--sizes", default="small,medium,large", help="network sizes, cycled: tiny,small,medium,large "
        "(default small,medium,large)"
    )
    p.add_argument(
        "--step-lengths", default="1,0.5,0.2,0.4", metavar="LIST",
        help="SUMO step lengths (s) written into the configs, cycled (default 1,0.5,0.2,0.4)",
    )
    p.add_argument("--end", type=validate.positive, default=600.0, metavar="SECONDS", help="simulated seconds of demand (default 600)")
    p.add_argument(
        "--split", default=None, metavar="TRAIN,VAL,TEST",
        help="network counts, e.g. 20,5,5: write OUT_DIR/splits.json (whole networks per split)",
    )
    p.add_argument("--force", action="store_true", help="rebuild scenarios made with another spec")
    add_no_progress(p)
    return p


def run(args: argparse.Namespace) -> int:
    """Parse options into a :class:`~sfem_sumo.synth.SynthConfig` and build the scenarios."""
    from sfem_sumo.synth import (
        SynthConfig,
        parse_kinds,
        parse_sizes,
        parse_split_counts,
        parse_step_lengths,
        synth,
    )

    config = SynthConfig(
        out=args.out,
        networks=args.networks,
        seed=args.seed,
        kinds=parse_kinds(args.kinds),
        sizes=parse_sizes(args.sizes),
        step_lengths=parse_step_lengths(args.step_lengths),
        end=args.end,
        split=parse_split_counts(args.split, args.networks) if args.split else None,
        force=args.force,
        progress=not args.no_progress,
    )
    manifest = synth(config)
    trips = {k: sum(e["stats"]["trips"][k] for e in manifest["scenarios"]) for k in ("ped", "bike", "car", "bus")}
    print(
        f"wrote {len(manifest['scenarios'])} scenarios to {args.out} (trips: walkers {trips['ped']}, "
        f"cyclists {trips['bike']}, cars {trips['car']}, buses {trips['bus']})"
    )
    return 0
