"""``sfem-sumo report RUN_DIR``: complete a run folder (also one left by ``kill -9``) and rewrite its report.

Rebuild RUN_DIR from what a `sfem-sumo run` left: after a kill -9 the last committed parts of
predictions.parquet and tracks.parquet are merged, the predictions still waiting for their future
become unscored rows, metrics.json is rewritten with status 'killed (recovered by sfem-sumo
report)'; then report.html is written. A finished run folder only gets a new report.html.
"""

from __future__ import annotations

import argparse
from pathlib import Path

from sfem_sumo.commands import add_command


def add_parser(sub) -> None:
    p = add_command(sub, "report", run,
                    help="complete a run folder (after kill -9 too) and rewrite its report.html",
                    doc=__doc__)
    p.add_argument("run_dir", type=Path, metavar="RUN_DIR", help="a folder written by `sfem-sumo run`")
    p.add_argument("--force", action="store_true",
                   help="recover even though the run's process number is in use (reused by another process)")
    p.add_argument("--net", type=Path, default=None, metavar="NET_FILE",
                   help="SUMO network for the map (default: metrics.json's net_file)")


def run(args: argparse.Namespace) -> int:
    import sys

    from sfem_sumo.errors import UserError
    from sfem_sumo.report import write_report
    from sfem_sumo.run_folder import lock_folder, recover

    if not args.run_dir.is_dir():
        raise UserError(f"{args.run_dir}: no such run folder")
    with lock_folder(args.run_dir, "report") as lock:  # refused while a run (or another report) has the folder
        # a lock a run took and the kernel released: that run has ended, whatever its process number is now
        doc = recover(args.run_dir, force=args.force or lock.proves_ended)
        try:
            path = write_report(args.run_dir, args.net)
        except OSError as exc:
            raise UserError(f"{args.run_dir}: cannot write report.html ({exc.strerror or exc})") from None
    for bad in (doc.get("recovery") or {}).get("damaged", []):
        print(f"sfem-sumo: warning: {args.run_dir / bad['file']}: {bad['reason']}; set aside in "
              f"{args.run_dir / bad['set_aside_in']}, the other parts recovered", file=sys.stderr)
    counts = doc.get("counts") or {}
    print(f"{doc.get('status')}: {counts.get('scored', 0)} predictions scored, "
          f"{counts.get('unscored', 0)} unscored -> {path}")
    return 0
