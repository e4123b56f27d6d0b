"""The road head's closed-loop tables (docs/road.md) from two ``sfem-sumo sweep`` results: the
checkpoint with its road head and the same checkpoint without it ("before").

``--json FILE`` reads both from one file holding ``{"road": SWEEP, "before": SWEEP}`` (each a
``sweep.json`` as the sweep wrote it; docs/data/closed_loop_road.json); ``--road DIR`` and
``--before DIR`` read sweep folders instead (or replace that part of ``--json``), and ``--write
FILE`` stores the result in that form (with ``--note``), so the published tables can be rendered
again from the repository.

Two Markdown tables are printed: per scenario (scored predictions; mean-path ADE of the model,
CV and lane-following CV; FDE; the ADE before; best-of-K mADE/mFDE with the before's), and by
class and motion kind of the true future (cells with at least ``--min-count`` scored
predictions), each cell's model against CV.

``--conflicts FILE`` prints the conflict-warning table of docs/road.md instead (recall at CV's
false-alarm count per SUMO seed and pair kind, from the runs' ``metrics.json`` ``conflicts``
blocks as docs/data/bologna_conflicts_road.json keeps them; ``--runs RUN_DIR...`` stores them there
first, from the run folders).

Usage: sfem-sumo tables road --json docs/data/closed_loop_road.json
       sfem-sumo tables road --conflicts docs/data/bologna_conflicts_road.json [--runs RUN_DIR...]
       sfem-sumo tables road --json docs/data/closed_loop_road.json --road artifacts/eval/road_sweep_v3 \\
           --write docs/data/closed_loop_road.json
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

ALL = "all scenarios"


def _rows(group: dict) -> dict[str, dict]:
    return {r["row"]: r for r in group["rows"]}


def _by_scenario(sweep: dict) -> dict[str, dict]:
    return {g["scenario"]: g for g in sweep["groups"]}


def _name(scenario: str) -> str:
    """A scenario as the table names it: a copy of ``bologna_pasubio`` by its folder's role."""
    return "`bologna_pasubio` (copy)" if scenario.startswith("run_all_modes") else scenario


def _rel(a: float, b: float) -> str:
    return f"{100 * (a / b - 1):+.0f} %".replace("+-", "-")


def scenario_table(road: dict, before: dict) -> list[str]:
    """Markdown lines: one row per scenario and the pooled one (bold), ADE/FDE in metres."""
    out = ["| scenario | scored | ADE: model / CV / lane CV | FDE: model / CV | ADE before (no road head) "
           "| mADE / mFDE (before) |",
           "|---|---|---|---|---|---|"]
    roads, befores = _by_scenario(road), _by_scenario(before)
    names = sorted(s for s in roads if s != ALL) + [ALL]
    names.sort(key=lambda s: (s == ALL, not s.startswith("run_all_modes"), s))
    for s in names:
        g, b = roads[s], befores[s]
        base = g["baselines_pooled"]
        m, cv, lane = base["model"], base["cv"], base["lane_cv"]
        r, rb = _rows(g)["overall"], _rows(b)["overall"]
        name = f"**{s}**" if s == ALL else _name(s)
        out.append(
            f"| {name} | {m['n']:,} | {m['ADE']:.2f} / {cv['ADE']:.2f} / {lane['ADE']:.2f} "
            f"({_rel(m['ADE'], cv['ADE'])} vs CV, {_rel(m['ADE'], lane['ADE'])} vs lane) "
            f"| {m['FDE']:.2f} / {cv['FDE']:.2f} ({_rel(m['FDE'], cv['FDE'])}) "
            f"| {b['baselines_pooled']['model']['ADE']:.2f} "
            f"| {r['mADE']['mean']:.2f} / {r['mFDE']['mean']:.2f} ({rb['mADE']['mean']:.2f} / {rb['mFDE']['mean']:.2f}) |")
    return out


def cell_table(road: dict, before: dict, min_count: int = 1000) -> list[str]:
    """Markdown lines: the pooled breakdown by class and motion kind, ADE in metres; a cell behind
    CV is marked **worse**."""
    pooled = _by_scenario(road)[ALL]["breakdown"]
    before_cells = {(c["class"], c["kind"]): c for c in _by_scenario(before)[ALL]["breakdown"]["cells"]}
    out = ["| class | motion | scored | share | model | CV | lane CV | before | model vs CV |",
           "|---|---|---|---|---|---|---|---|---|"]
    for c in pooled["cells"]:
        if c["n"] < min_count:
            continue
        ade = c["ADE"]
        prev = before_cells.get((c["class"], c["kind"]))
        prev_text = f"{prev['ADE']['model']:.2f}" if prev else ""
        rel = _rel(ade["model"], ade["cv"])
        if ade["model"] > ade["cv"]:
            rel += " **worse**"
        out.append(f"| {c['class']} | {c['kind']} | {c['n']:,} | {100 * c['share']:.1f} % | {ade['model']:.2f} "
                   f"| {ade['cv']:.2f} | {ade['lane_cv']:.2f} | {prev_text} | {rel} |")
    return out


def _recall_pair(block: dict) -> str:
    cv, model = block["reference_recall"], block["model_at_equal_false_alarms"]["recall"]
    return (f"{f'**{cv:.3f}**' if cv > model else f'{cv:.3f}'} / "
            f"{f'**{model:.3f}**' if model > cv else f'{model:.3f}'}")


def conflict_table(doc: dict) -> list[str]:
    """Markdown lines: per SUMO seed of docs/data/bologna_conflicts_road.json, the true conflicts and
    the recall of CV and SFEM-GCN at CV's false-alarm count, overall and per pair kind (the higher
    in bold)."""
    kinds = ("vehicle-pedestrian", "vehicle-cyclist", "vehicle-vehicle")
    out = ["| seed | true conflicts (severe) | recall at CV's false alarms, CV / SFEM-GCN | " + " | ".join(kinds) + " |",
           "|---|---|---|" + "---|" * len(kinds)]
    for seed, s in doc["seeds"].items():
        tc, per = s["true_conflicts"], s["model_vs_cv_per_kind"]
        cells = [_recall_pair(per[k]) if k in per else "n/a" for k in kinds]
        out.append(f"| {seed} | {tc['overall']} ({tc['severe']}) | {_recall_pair(s['model_vs_cv'])} | " + " | ".join(cells) + " |")
    return out


def collect_conflicts(run_dirs: list[Path]) -> dict[str, dict]:
    """Per SUMO seed (``config.json``'s ``seed``), the ``conflicts`` block's true conflicts and
    recall at CV's false-alarm count of each completed run folder."""
    seeds = {}
    for run in run_dirs:
        metrics = json.loads((run / "metrics.json").read_text())
        if metrics.get("status") != "completed" or "model_vs_cv" not in metrics.get("conflicts", {}):
            raise SystemExit(f"{run}: not a completed run with conflict scoring (metrics.json)")
        block = metrics["conflicts"]
        seed = json.loads((run / "config.json").read_text())["seed"]
        seeds[str(seed)] = {k: block[k] for k in ("true_conflicts", "model_vs_cv", "model_vs_cv_per_kind")}
    return dict(sorted(seeds.items(), key=lambda kv: int(kv[0])))


def behind_cv(road: dict, min_count: int = 1000) -> list[dict]:
    """The pooled cells with at least ``min_count`` predictions whose model ADE is above CV's."""
    cells = _by_scenario(road)[ALL]["breakdown"]["cells"]
    return [c for c in cells if c["n"] >= min_count and c["ADE"]["model"] > c["ADE"]["cv"]]


def _sweep(folder: Path) -> dict:
    path = folder / "sweep.json"
    if not path.is_file():
        raise SystemExit(f"{path}: not found (a folder `sfem-sumo sweep --out` wrote)")
    return json.loads(path.read_text())


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="sfem-sumo tables road", description=__doc__.splitlines()[0])
    ap.add_argument("--json", type=Path, metavar="FILE", help='{"road": SWEEP, "before": SWEEP} (docs/data/closed_loop_road.json)')
    ap.add_argument("--road", type=Path, metavar="DIR", help="the sweep folder of the checkpoint with its road head")
    ap.add_argument("--before", type=Path, metavar="DIR", help="the sweep folder of the checkpoint without it")
    ap.add_argument("--write", type=Path, metavar="FILE", help="store --road and --before as one --json file")
    ap.add_argument("--note", default="", help="what the stored file holds (with --write)")
    ap.add_argument("--min-count", type=int, default=1000, help="cells with fewer scored predictions are left out")
    ap.add_argument("--conflicts", type=Path, metavar="FILE",
                    help="print only the conflict-warning table of FILE (docs/data/bologna_conflicts_road.json)")
    ap.add_argument("--runs", type=Path, nargs="+", metavar="RUN_DIR",
                    help="with --conflicts: store these runs' conflict blocks in FILE first (one per SUMO seed)")
    args = ap.parse_args(argv)
    if args.conflicts:
        doc = json.loads(args.conflicts.read_text()) if args.conflicts.is_file() else {}
        if args.runs:
            from sfem_sumo.io import write_json

            doc["seeds"] = collect_conflicts(args.runs)
            write_json(args.conflicts, doc)
        print("\n".join(conflict_table(doc)))
        return 0
    doc = json.loads(args.json.read_text()) if args.json else {}
    for part, folder in (("road", args.road), ("before", args.before)):
        if folder:  # the sweep's groups, its config and time; the command stored before is kept
            sweep = _sweep(folder)
            kept = {"command": doc[part]["command"]} if "command" in doc.get(part, {}) else {}
            doc[part] = kept | {k: sweep[k] for k in ("created", "config", "groups")}
    if "road" not in doc or "before" not in doc:
        ap.error("give --json FILE, or --road DIR and --before DIR (or --json with either to replace it)")
    if args.note:
        doc["note"] = args.note
    if args.write:
        from sfem_sumo.io import write_json

        write_json(args.write, doc)
    road, before = doc["road"], doc["before"]
    print("\n".join(scenario_table(road, before)))
    print()
    print("\n".join(cell_table(road, before, args.min_count)))
    behind = behind_cv(road, args.min_count)
    print()
    print("cells behind CV: " + (", ".join(f"{c['class']} {c['kind']} ({c['ADE']['model']:.2f} vs "
                                             f"{c['ADE']['cv']:.2f} m)" for c in behind) or "none"))
    return 0
