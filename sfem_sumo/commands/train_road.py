"""``sfem-sumo train-road``: fit the road head of the mean paths on windows with road context.

Fit the road head (sfem_sumo/nets/road_head.py: one mode per lane continuation, its speed profile,
lateral offset and probability from lanes, signals, blinkers and the leader) on windows written by
'sfem-sumo road-data', choose the epoch on --val, and write --out: the --checkpoint with the head
attached.
"""

from __future__ import annotations

import argparse
from pathlib import Path

from sfem_sumo.commands import add_command, validate


def add_parser(subparsers) -> argparse.ArgumentParser:
    """Register ``train-road``."""
    p = add_command(subparsers, "train-road", run,
                    help="fit the road head (mean paths along lane continuations) and attach it to a checkpoint",
                    doc=__doc__)
    p.add_argument("--train", type=Path, nargs="+", required=True, metavar="FILE.npz", help="training windows")
    p.add_argument("--val", type=Path, nargs="+", required=True, metavar="FILE.npz", help="validation windows (model selection)")
    p.add_argument("--checkpoint", type=Path, required=True, metavar="CKPT", help="the SFEM-GCN checkpoint to extend")
    p.add_argument("--out", type=Path, required=True, metavar="CKPT", help="the checkpoint written")
    p.add_argument("--epochs", type=validate.positive_int, default=12)
    p.add_argument("--lr", type=validate.positive, default=1e-3)
    p.add_argument("--batch", type=validate.positive_int, default=512)
    p.add_argument("--cls-weight", type=validate.number(lo=0.0, hi=1e6), default=0.5, help="weight of the best mode's cross-entropy (default 0.5)")
    p.add_argument("--expected-weight", type=validate.number(lo=0.0, hi=1e6), default=1.0,
                   help="weight of the expected ADE under the mode probabilities (default 1, the shipped head's)")
    p.add_argument("--hidden", type=validate.integer(1, 4096), default=64)
    p.add_argument("--stay-mode", action=argparse.BooleanOptionalAction, default=False,
                   help="a mode for staying put besides the lane continuations (default: off, as in the shipped head)")
    p.add_argument("--prior-mode", action=argparse.BooleanOptionalAction, default=False,
                   help="a mode that is the --checkpoint's own mean path, from the agent's past alone (default: off)")
    p.add_argument("--continuations", type=validate.integer(1, 3), default=3,
                   help="lane continuations the head may take, the straightest first (default 3; 1: one path, an ablation)")
    p.add_argument("--ablate", type=_ablations, default=(), metavar="GROUP[,GROUP]",
                   help="inputs left out, for ablations: signals, blinkers, leader, stop (default: none)")
    p.add_argument("--seed", type=validate.seed, default=0)
    p.add_argument("--max-windows", type=validate.count, default=0, help="at most this many training windows per file (0: all)")
    return p


def _ablations(text: str) -> tuple[str, ...]:
    from sfem_sumo.nets.road_head import ABLATIONS

    names = tuple(t for t in text.split(",") if t)
    unknown = [n for n in names if n not in ABLATIONS]
    if unknown:
        raise argparse.ArgumentTypeError(f"unknown input group {', '.join(unknown)} (known: {', '.join(ABLATIONS)})")
    return names


def run(args: argparse.Namespace) -> int:
    import json

    from sfem_sumo.checkpoint import with_road_head
    from sfem_sumo.errors import UserError
    from sfem_sumo.nets.road_head import RoadHeadConfig
    from sfem_sumo.train_road import RoadTrainConfig, fit, road_set

    for f in [*args.train, *args.val, args.checkpoint]:
        if not f.is_file():
            raise UserError(f"{f}: not found")
    head = RoadHeadConfig(hidden=args.hidden, stay_mode=args.stay_mode, prior_mode=args.prior_mode,
                          continuations=args.continuations, ablate=args.ablate)
    cfg = RoadTrainConfig(epochs=args.epochs, batch=args.batch, lr=args.lr, cls_weight=args.cls_weight,
                          expected_weight=args.expected_weight, head=head, seed=args.seed, max_windows=args.max_windows)
    model = None
    if cfg.head.prior_mode:
        from sfem_sumo.checkpoint import load_checkpoint
        from sfem_sumo.nets.sfem_gcn import SFEMGCN

        model = load_checkpoint(args.checkpoint).model
        if not isinstance(model, SFEMGCN) or model.cfg.prior_net_hidden is None or model.cfg.graph_mean:
            raise UserError(f"{args.checkpoint}: --prior-mode needs a checkpoint whose mean is its learned prior "
                            "(prior_net_hidden set, graph_mean false)")
    try:
        train = road_set(args.train, cfg.max_windows, cfg.seed, model=model)
        val = road_set(args.val, model=model)
    except (KeyError, ValueError) as exc:
        raise UserError(f"road windows: {exc}") from None
    print(f"{len(train)} training and {len(val)} validation windows on lanes")
    args.out.parent.mkdir(parents=True, exist_ok=True)
    head, record = fit(train, val, cfg, log_path=args.out.with_suffix(".road.log.csv"))
    info = record | {"train_files": [str(p) for p in args.train], "val_files": [str(p) for p in args.val],
                     "train_windows": len(train), "val_windows": len(val), "base": str(args.checkpoint)}
    with_road_head(args.checkpoint, args.out, head, info)
    print(f"best epoch {record['epoch']}: val ADE {record['val']['ADE']:.3f} m, FDE {record['val']['FDE']:.3f} m "
          f"(lane-following CV {record['init_val']['ADE']:.3f} / {record['init_val']['FDE']:.3f}) -> {args.out}")
    print(json.dumps(record["val"]))
    return 0
