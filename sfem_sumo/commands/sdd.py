"""``sfem-sumo sdd convert RAW_ROOT OUT_DIR``: build the processed split from raw SDD annotations."""

from __future__ import annotations

import argparse
from pathlib import Path

from sfem_sumo.data.sdd_convert import convert_raw_tree


def add_parser(sub) -> None:
    p = sub.add_parser("sdd", help="Stanford Drone Dataset utilities")
    sdd_sub = p.add_subparsers(dest="sdd_command", metavar="SUBCOMMAND", required=True, parser_class=type(p))
    c = sdd_sub.add_parser("convert", help="raw RAW_ROOT/<scene>/video<N>/annotations.txt -> OUT_DIR/stan_<scene>_<N>.txt")
    c.add_argument("raw_root", type=Path, metavar="RAW_ROOT")
    c.add_argument("out_dir", type=Path, metavar="OUT_DIR")
    c.set_defaults(func=run_convert)


def run_convert(args: argparse.Namespace) -> int:
    written = convert_raw_tree(args.raw_root, args.out_dir)
    for path in written:
        print(path)
    print(f"converted {len(written)} videos into {args.out_dir}")
    return 0
