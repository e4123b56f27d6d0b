"""``python -m sfem_sumo.report RUN_DIR [--net NET_FILE]``: (re)write RUN_DIR/report.html."""

from __future__ import annotations

import argparse
import logging
from pathlib import Path

from sfem_sumo.report import write_report


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m sfem_sumo.report", description=__doc__)
    ap.add_argument("run_dir", type=Path, help="a folder written by `sfem-sumo run`")
    ap.add_argument(
        "--net", type=Path, default=None, help="SUMO .net.xml (default: metrics.json's net_file)"
    )
    args = ap.parse_args(argv)
    logging.basicConfig(level=logging.INFO, format="%(levelname)s %(message)s")
    print(write_report(args.run_dir, args.net))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
