"""Stop ``sfem-sumo run`` by SIGINT, SIGTERM, SIGHUP, SIGQUIT and SIGKILL at random ticks, damage a part
after SIGKILL, start a second run into a running one's folder, fill a small disk; print what survived.

    .venv/bin/python tests/support/run_faults.py --runs 5 --seed 0 [--work /tmp/faults]
    .venv/bin/python tests/support/run_faults.py --errors

Prints a markdown table (runs per case, runs whose folder passed every check, predictions of
the recorded ticks lost; for a damaged part, lost outside that part) and one line per run with a problem. The checks are those of
:mod:`fault_injection` beside this file (docs/reliability.md). ``--errors`` instead runs every bad-input
case (``ERROR_CASES``) and prints command, exit code, the one-line message and what is kept.
"""

from __future__ import annotations

import argparse
import signal
import sys
import tempfile
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO))
sys.path.insert(0, str(Path(__file__).resolve().parent))  # fault_injection.py: test-only code, not in the wheel

from fault_injection import (  # noqa: E402
    ERROR_CASES,
    FaultConfig,
    _context,
    damaged_part_run,
    disk_full_run,
    inject,
    run_error_case,
    second_run,
    table,
)


def error_table(checkpoint: Path) -> int:
    """Run every bad-input case; print a markdown table; 0 when all answered exit 2 in one line."""
    print("| case | exit | message (stderr, one line) | what is kept |")
    print("|---|---|---|---|")
    bad = 0
    for case in ERROR_CASES:
        with tempfile.TemporaryDirectory() as tmp:
            rc, lines = run_error_case(case, Path(tmp), checkpoint)
        msg = lines[-1] if lines else ""
        ok = rc == 2 and case.expect in msg and sum(ln.startswith("sfem-sumo: error:") for ln in lines) == 1
        bad += not ok
        msg = msg.replace(tmp, "$TMP").replace("|", "\\|")
        print(f"| {case.name} | {rc} | `{msg}` | {case.kept} |" + ("" if ok else " **FAILED**"))
    return 1 if bad else 0


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=5, help="runs stopped by each signal (default 5)")
    ap.add_argument("--seed", type=int, default=0, help="seed of the random stop ticks (default 0)")
    ap.add_argument("--duration", type=float, default=24.0, help="simulated seconds per run (default 24)")
    ap.add_argument("--commit-ticks", type=int, default=5, help="--commit-ticks of the runs (default 5)")
    ap.add_argument("--work", type=Path, default=None, help="folder for the runs (default: a temporary one)")
    ap.add_argument("--errors", action="store_true", help="print the bad-input table instead")
    args = ap.parse_args()
    if args.errors:
        from sfem_sumo.closed_loop import default_checkpoint

        return error_table(default_checkpoint())
    work = args.work or Path(tempfile.mkdtemp(prefix="sfem_faults_"))
    cfg = FaultConfig(duration=args.duration, commit_ticks=args.commit_ticks)
    signals = [signal.SIGINT, signal.SIGTERM, signal.SIGHUP, signal.SIGQUIT, signal.SIGKILL]
    results = inject(cfg, work, signals, args.runs, args.seed)
    import numpy as np

    rng = np.random.default_rng(args.seed + 1)
    ctx = _context()
    reference = work / "reference"
    results += [damaged_part_run(cfg, work / f"damaged-{i}", reference, rng, ctx) for i in range(args.runs)]
    results += [second_run(cfg, work / f"second-{i}", reference, ctx) for i in range(args.runs)]
    full = disk_full_run(cfg, work / "disk_full", reference, ctx=ctx)
    if isinstance(full, str):
        print(f"disk full: skipped ({full})")
    else:
        results.append(full)
    print(f"scenario {cfg.scenario}, {cfg.duration:g} s simulated, commit every {cfg.commit_ticks} ticks, "
          f"{args.runs} runs per signal, seed {args.seed}; runs in {work}")
    print(table(results))
    for r in results:
        if r.problems:
            print(f"{r.signal}: {'; '.join(r.problems)}")
    return 0 if all(not r.problems for r in results) else 1


if __name__ == "__main__":
    sys.exit(main())
