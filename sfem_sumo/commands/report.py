"""``sfem-sumo report RUN_DIR``: complete a run folder (also one left by ``kill -9``) and rewrite its report."""

from __future__ import annotations

import argparse
from pathlib import Path


def add_parser(sub) -> None:
    p = sub.add_parser(
        "report",
        help="complete a run folder (after kill -9 too) and rewrite its report.html",
        description=(
            "Rebuild RUN_DIR from what a `sfem-sumo run` left: after a kill -9 the last committed "
            "parts of predictions.parquet and tracks.parquet are merged, the predictions still "
            "waiting for their future become unscored rows, metrics.json is rewritten with "
            f"status '{_recovered()}'; then report.html is written. A finished run folder only "
            "gets a new report.html."
        ),
    )
    p.add_argument("run_dir", type=Path, metavar="RUN_DIR", help="a folder written by `sfem-sumo run`")
    p.add_argument("--force", action="store_true",
                   help="recover even though the run's process number is in use (reused by another process)")
    p.add_argument("--net", type=Path, default=None, metavar="NET_FILE",
                   help="SUMO network for the map (default: metrics.json's net_file)")
    p.set_defaults(func=run)


def _recovered() -> str:
    from sfem_sumo.run_folder import STATUS_RECOVERED

    return STATUS_RECOVERED


def run(args: argparse.Namespace) -> int:
    from sfem_sumo.errors import UserError
    from sfem_sumo.report import write_report
    from sfem_sumo.run_folder import recover

    doc = recover(args.run_dir, force=args.force)
    try:
        path = write_report(args.run_dir, args.net)
    except OSError as exc:
        raise UserError(f"{args.run_dir}: cannot write report.html ({exc.strerror or exc})") from None
    counts = doc.get("counts") or {}
    print(f"{doc.get('status')}: {counts.get('scored', 0)} predictions scored, "
          f"{counts.get('unscored', 0)} unscored -> {path}")
    return 0
