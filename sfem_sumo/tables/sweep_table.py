"""Markdown table of mean-prediction ADE/FDE against constant velocity from ``sfem-sumo sweep`` results.

Each ``--sweep LABEL=DIR[@CHECKPOINT]`` names a sweep's output folder (its ``sweep.json``) and,
when the sweep compared several checkpoints, which one (the checkpoint name the sweep gives, e.g.
``sumo_prior-sfem_gcn_sumo``). Rows: per scenario (scenario names as the sweep gives them), then
"all scenarios" (weighted by scored predictions, as the sweep pools), one row per label. Columns:
scored predictions, ADE and FDE model / CV (relative difference), ADE per class, real-time factor.

Usage: sfem-sumo tables sweep --sweep previous=artifacts/eval/sweep_heldout_prior@sumo_prior-sfem_gcn_sumo \\
           --sweep new=artifacts/eval/sweep_heldout_learned
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

CLASSES = ("Pedestrian", "Biker", "Car", "Bus")


def _groups(spec: str) -> tuple[str, dict[str, dict]]:
    label, _, rest = spec.partition("=")
    folder, _, checkpoint = rest.partition("@")
    data = json.loads((Path(folder) / "sweep.json").read_text())
    groups = [g for g in data["groups"] if not checkpoint or g["checkpoint"] == checkpoint]
    names = {g["checkpoint"] for g in groups}
    if len(names) != 1:
        raise SystemExit(f"{folder}: {len(names)} checkpoints ({', '.join(sorted(names))}); name one with @CHECKPOINT")
    return label, {g["scenario"]: g for g in groups}


def _pair(row: dict, key: str) -> str:
    model, cv = row[key]["mean"], row[f"cv_{key}"]["mean"]
    return f"{model:.2f} / {cv:.2f} ({100 * (model / cv - 1):+.0f} %)"


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="sfem-sumo tables sweep", description=__doc__.splitlines()[0])
    ap.add_argument("--sweep", action="append", required=True, metavar="LABEL=DIR[@CHECKPOINT]")
    args = ap.parse_args(argv)
    sweeps = [_groups(s) for s in args.sweep]
    scenarios = sorted({s for _, g in sweeps for s in g if s != "all scenarios"}) + ["all scenarios"]
    print("| scenario | checkpoint | scored | ADE model / CV | FDE model / CV | "
          + " | ".join(f"{c} ADE" for c in CLASSES) + " | real-time factor |")
    print("|---|---|---|---|---|" + "---|" * len(CLASSES) + "---|")
    for scenario in scenarios:
        for label, groups in sweeps:
            g = groups.get(scenario)
            if g is None:
                continue
            rows = {r["row"]: r for r in g["rows"]}
            overall = rows["overall"]
            per_class = [(_pair(rows[c], "ADE") if c in rows else "") for c in CLASSES]
            rtf = g.get("real_time_factor") or {}
            rtf_text = f"{rtf['mean']:.0f}x" if isinstance(rtf, dict) and rtf.get("mean") else ""
            name = f"**{scenario}**" if scenario == "all scenarios" else scenario
            print(f"| {name} | {label} | {overall['scored']:,} | {_pair(overall, 'ADE')} | {_pair(overall, 'FDE')} | "
                  + " | ".join(per_class) + f" | {rtf_text} |")
    return 0
