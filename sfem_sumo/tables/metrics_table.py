"""Print the metrics JSON of ``sfem-sumo evaluate --json`` as Markdown tables (mean ± std over seeds).

Usage: sfem-sumo tables metrics RESULT.json [--keys mADE,mFDE,aADE,aFDE,...] [--scale S --unit m]
``--scale`` multiplies every distance metric (e.g. metres per pixel) and relabels it with ``--unit``.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

from sfem_sumo.classes import CLASS_NAMES
from sfem_sumo.metrics import METRIC_KEYS


def table(result: dict, keys: list[str], scale: float = 1.0) -> str:
    head = "| | agents | " + " | ".join(keys) + " |\n|---|---|" + "---|" * len(keys) + "\n"
    rows = [("overall", result["overall"])] + [(n, result["per_class"][n]) for n in CLASS_NAMES if n in result["per_class"]]
    body = ""
    for name, block in rows:
        cells = []
        for k in keys:
            f = 1.0 if k == "NLL" else scale
            cells.append(f"{block[k]['mean'] * f:.2f} ± {block[k]['std'] * f:.2f}")
        body += f"| {name} | {block['n_agents']:,} | " + " | ".join(cells) + " |\n"
    return head + body


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="sfem-sumo tables metrics", description=__doc__.splitlines()[0])
    ap.add_argument("json", type=Path)
    ap.add_argument("--keys", default=",".join(METRIC_KEYS))
    ap.add_argument("--scale", type=float, default=1.0)
    args = ap.parse_args(argv)
    result = json.loads(args.json.read_text())
    print(table(result, args.keys.split(","), args.scale))
    return 0
