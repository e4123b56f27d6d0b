"""Markdown tables of a run's conflict scores and A/B comparison (for docs/safety.md).

    python -m sfem_sumo.safety.tables RUN_DIR [--threshold 0.5] [--confirm TICKS]

``RUN_DIR`` is a run folder, or an ``--ab`` folder (then both runs' scores and the A/B table).
``--confirm TICKS`` rescores the run's ``conflict_rows.parquet`` with a TICKS-tick persistence
filter on every predictor (``sfem_sumo.safety.scoring.confirm_rows``) and prints the comparison
at CV's false-alarm count, overall and per pair kind.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from pathlib import Path

from sfem_sumo.safety.scoring import PREDICTORS

_LABEL = {"model": "SFEM-GCN", "model_mean": "SFEM-GCN mean", "cv": "CV", "cv_noisy": "noisy CV"}


def _f(v, digits=3) -> str:
    if v is None or (isinstance(v, float) and not math.isfinite(v)):
        return "n/a"
    return f"{v:.{digits}f}" if isinstance(v, float) else str(v)


_EQUAL_FA_HEADER = ["| pairs | CV false alarms (/h) | CV recall | SFEM-GCN threshold | SFEM-GCN false alarms | SFEM-GCN recall |",
                    "|---|---|---|---|---|---|"]


def _equal_false_alarm_row(kind: str, mv: dict) -> str:
    """One row of the at-CV's-false-alarm-count table from a ``recall_at_false_alarm_rate`` block."""
    m = mv.get("model_at_equal_false_alarms") or {}
    return (f"| {kind} | {mv['reference_false_alarms']} ({_f(mv['reference_false_alarms_per_hour'], 0)}) | "
            f"{_f(mv['reference_recall'])} | "
            + (f"{m.get('threshold')} | {m.get('false_alarms')} | {_f(m.get('recall'))} |" if m
               else "more at every threshold | | |"))


def scores(block: dict, threshold: str = "0.5") -> str:
    """Per pair kind: events, PR-AUC, Brier, precision/recall, false alarms/h, lead time."""
    names = [n for n in PREDICTORS if isinstance(block.get(n), dict)]
    lines = [f"Precision, recall, false alarms and lead times at p >= {threshold}.", "",
             "| pairs | true conflicts (severe) | predictor | PR-AUC | severe PR-AUC | Brier | precision | recall | "
             "false alarms/h | lead time median / mean (s) |", "|---|---|---|---|---|---|---|---|---|---|"]
    tc = block.get("true_conflicts", {})
    kinds = ["overall"] + list(tc.get("per_kind", {}))
    for kind in kinds:
        ev = tc if kind == "overall" else tc["per_kind"][kind]
        count = f"{ev.get('overall', ev.get('events'))} ({ev.get('severe')})"
        for n in names:
            b = block[n]["overall"] if kind == "overall" else block[n]["per_kind"].get(kind)
            if b is None:
                continue
            a = b["at"].get(threshold, {})
            lt = a.get("lead_time_s", {})
            lines.append(f"| {kind} | {count} | {_LABEL[n]} | {_f(b['pr_auc'])} | {_f(b['severe_pr_auc'])} | {_f(b['brier'], 4)} | "
                         f"{_f(a.get('precision'))} | {_f(a.get('recall'))} | {_f(a.get('false_alarms_per_hour'), 0)} | "
                         f"{_f(lt.get('median'), 1)} / {_f(lt.get('mean'), 1)} |")
    for key, label in (("model_vs_cv", "SFEM-GCN"), ("model_mean_vs_cv", "SFEM-GCN's mean path")):
        mv = block.get(key)
        if not mv:
            continue
        m = mv.get("model_at_equal_false_alarms") or {}
        lines.append("")
        head = (f"At CV's false-alarm count ({mv['reference_false_alarms']} episodes, "
                f"{_f(mv['reference_false_alarms_per_hour'], 0)}/h) CV's recall is {_f(mv['reference_recall'])}; ")
        if m:
            lines.append(head + f"{label} at p >= {m.get('threshold')} has {m.get('false_alarms')} false alarms and "
                                f"recall {_f(m.get('recall'))}.")
        else:
            lines.append(head + f"{label} raises more false alarms than that at every threshold.")
    per_kind = block.get("model_vs_cv_per_kind") or {}
    if per_kind:
        lines += ["", "Per pair kind, at CV's false-alarm count of that kind:", "", *_EQUAL_FA_HEADER]
        lines += [_equal_false_alarm_row(kind, mv) for kind, mv in per_kind.items()]
    extra = []
    for key in ("ssm", "collisions"):
        if isinstance(block.get(key), dict):
            extra.append(f"{key}: " + ", ".join(f"{k} {v}" for k, v in block[key].items() if k != "file"))
    cost = block.get("cost_ms", {})
    extra.append(f"safety cost per tick (wall): mean {_f(cost.get('mean'), 1)} ms, p50 {_f(cost.get('p50'), 1)} ms")
    return "\n".join(lines + [""] + [f"- {e}" for e in extra])


def ab(table: dict) -> str:
    """The A/B table of ``ab.json`` as markdown."""
    lines = ["| | control off | control on | change |", "|---|---|---|---|"]
    for name, r in table["rows"].items():
        ch = r.get("change")
        lines.append(f"| {name} | {_f(r.get('off'))} | {_f(r.get('on'))} | {'n/a' if ch is None else f'{ch:+.1%}'} |")
    for cls, r in table["travel_time"].items():
        ch = r.get("change")
        lines.append(f"| travel time {cls} ({r['trips']} trips in both), s | {r['off_s']:.1f} | {r['on_s']:.1f} | "
                     f"{'n/a' if ch is None else f'{ch:+.1%}'} |")
    for cls, r in (table.get("travel_time_with_unfinished") or {}).items():
        ch = r.get("change")
        lines.append(f"| travel time {cls}, trips completed with control off ({r['trips']}; {r['unfinished_on']} unfinished "
                     f"with control on, at their time so far), s | {r['off_s']:.1f} | {r['on_s']:.1f} | "
                     f"{'n/a' if ch is None else f'{ch:+.1%}'} |")
    c = table.get("control") or {}
    lines.append("")
    lines.append("Control: " + ", ".join(f"{k} {v}" for k, v in c.items() if not isinstance(v, (dict, list))))
    return "\n".join(lines)


def confirmed(run_dir: Path, confirm_ticks: int) -> str:
    """The model-against-CV comparison of a run rescored with a persistence filter (markdown)."""
    import numpy as np
    import pandas as pd

    from sfem_sumo.safety.scoring import (
        average_precision,
        confirm_rows,
        recall_at_false_alarm_rate,
        recall_at_false_alarm_rate_per_kind,
    )

    path = run_dir / "conflict_rows.parquet"
    if not path.is_file():
        return f"{path}: not there (a run with conflict scoring writes it since 2026-12-17)"
    block = json.loads((run_dir / "metrics.json").read_text())["conflicts"]
    frame = pd.read_parquet(path)
    rows = confirm_rows({c: frame[c].to_numpy() for c in frame.columns}, confirm_ticks)
    zero = sum(block.get("pair_ticks_zero_per_kind", {}).values())
    hours = block["simulated_hours"]
    lines = [f"Rescored with a {confirm_ticks}-tick confirmation (every predictor): PR-AUC SFEM-GCN "
             f"{_f(average_precision(rows['p_model'].astype(np.float64), rows['y'], zero))}, CV "
             f"{_f(average_precision(rows['p_cv'].astype(np.float64), rows['y'], zero))}.", "", *_EQUAL_FA_HEADER]
    per = {"overall": recall_at_false_alarm_rate(rows, "model", "cv", None, hours)}
    per |= recall_at_false_alarm_rate_per_kind(rows, "model", "cv", hours)
    lines += [_equal_false_alarm_row(kind, mv) for kind, mv in per.items()]
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("run_dir", type=Path)
    p.add_argument("--threshold", default="0.5")
    p.add_argument("--confirm", type=int, default=None, metavar="TICKS",
                   help="rescore conflict_rows.parquet with this persistence filter (ticks >= 1)")
    a = p.parse_args(argv)
    if a.confirm is not None and a.confirm < 1:
        p.error("--confirm must be at least 1")
    dirs = [a.run_dir / "control_off", a.run_dir / "control_on"] if (a.run_dir / "control_off").is_dir() else [a.run_dir]
    for d in dirs:
        if not (d / "metrics.json").is_file():
            p.error(f"{d}: no metrics.json (is it a run folder of sfem-sumo run?)")
        block = json.loads((d / "metrics.json").read_text()).get("conflicts")
        print(f"### {d.name}\n")
        print(scores(block, a.threshold) if block else "no conflicts block")
        print()
        if a.confirm is not None and block:
            print(confirmed(d, a.confirm))
            print()
    if (a.run_dir / "ab.json").is_file():
        print("### A/B\n")
        print(ab(json.loads((a.run_dir / "ab.json").read_text())))
    return 0


if __name__ == "__main__":
    sys.exit(main())
