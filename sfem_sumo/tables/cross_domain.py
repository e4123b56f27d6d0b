#!/usr/bin/env python
"""Real and synthetic, side by side: SDD- and SUMO-trained SFEM-GCN on SDD test and held-out SUMO seeds.

Every (model, test set) pair is evaluated on the test data converted into the model's units and
time step (`sfem_sumo.data.resample`: SDD pixels -> metres with each video's estimated scale from
`../shared/sdd/estimated_scales.yaml`, then into the model's units; tracks resampled by linear
interpolation in time from 1/3 s to 0.4 s or back). Errors are then reported in **metres**
(model units x the model's metres per unit). Horizons are the model's: 12 x 1/3 s = 4 s for the
SDD model, 12 x 0.4 s = 4.8 s for the SUMO model. SUMO windows are split into 20 m
neighbourhoods as `sfem-sumo run` does. A deterministic constant-velocity baseline (last observed
displacement) is scored on exactly the same windows as each model.

Usage: .venv/bin/python tools/cross_domain.py [--seeds 3] [--write docs/results.md]
"""

from __future__ import annotations

import argparse
import json
import re
from pathlib import Path

import numpy as np
import torch

from sfem_sumo.checkpoint import load_checkpoint
from sfem_sumo.classes import CLASS_NAMES
from sfem_sumo.data.resample import load_windows_converted
from sfem_sumo.data.windows import concat_windows, split_windows_by_radius
from sfem_sumo.evaluate import evaluate_predictions, predict_windows
from sfem_sumo.kinematic import predict_constant_velocity
from sfem_sumo.metrics import mean_and_spread

REPO = Path(__file__).resolve().parents[1]
SCENARIOS = ("crossroads", "roundabout", "campus", "bus_corridor")
BEGIN, END = "<!-- cross-domain:begin -->", "<!-- cross-domain:end -->"
KEYS = ("mADE", "mFDE", "ADE", "FDE")


def test_windows(name: str, spec, sdd: Path, sumo: Path):
    if name == "SDD test":
        ws, note = load_windows_converted(sdd / "test", spec)
        return ws, note
    parts = [load_windows_converted(sumo / s / "test", spec) for s in SCENARIOS]
    ws = concat_windows([p[0] for p in parts])
    radius = 20.0 / spec.meters_per_unit  # 20 m in model units
    return split_windows_by_radius(ws, radius, None), parts[0][1] + "; 20 m neighbourhoods"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sdd-model", type=Path, default=REPO / "model" / "sfem_gcn_sdd.pt")
    ap.add_argument("--sumo-model", type=Path, default=REPO / "model" / "sfem_gcn_sumo.pt")
    ap.add_argument("--sdd", type=Path, default=REPO.parent / "shared" / "sdd")
    ap.add_argument("--sumo-data", type=Path, default=REPO / "artifacts" / "sumo_data",
                    help="folder with <scenario>/test/ from 'sfem-sumo generate --split'")
    ap.add_argument("--seeds", type=int, default=3)
    ap.add_argument("--samples", type=int, default=20)
    ap.add_argument("--write", type=Path, default=None, help="replace the cross-domain section of this Markdown file")
    ap.add_argument("--json", type=Path, default=REPO / "docs" / "cross_domain.json")
    ap.add_argument("--render-only", action="store_true", help="re-render the tables from --json")
    args = ap.parse_args()
    torch.set_num_threads(2)
    results = json.loads(args.json.read_text()) if args.render_only else evaluate_all(args)
    text = render(results, args)
    print(text)
    if args.write:
        old = args.write.read_text() if args.write.is_file() else ""
        block = f"{BEGIN}\n{text}\n{END}"
        if BEGIN in old:
            new = re.sub(re.escape(BEGIN) + ".*?" + re.escape(END), lambda _: block, old, flags=re.S)
        else:
            new = old.rstrip() + "\n\n" + block + "\n"
        args.write.write_text(new)


def evaluate_all(args) -> dict:
    """Every (model, test set) pair: model metrics over seeds and CV on the same windows."""
    results = {}
    for model_name, path in (("SDD-trained", args.sdd_model), ("SUMO-trained", args.sumo_model)):
        ckpt = load_checkpoint(path)
        mpu = ckpt.data.meters_per_unit
        for test_name in ("SDD test", "SUMO held-out"):
            ws, note = test_windows(test_name, ckpt.data, args.sdd, args.sumo_data)
            runs = [evaluate_predictions(ws, predict_windows(ckpt.model, ws, args.samples, s)) for s in range(args.seeds)]
            cv = evaluate_predictions(ws, predict_constant_velocity(ws, n_samples=1))
            results[f"{model_name} | {test_name}"] = {
                "model": mean_and_spread(runs), "cv": cv, "meters_per_unit": mpu, "note": note,
                "n_windows": ws.n_windows, "n_agents": ws.n_agents,
                "horizon_s": ws.config.pred_len * ckpt.data.time_step,
            }
            print(f"{model_name} on {test_name}: {ws.n_windows} scenes, {ws.n_agents} agents; {note}")
    args.json.write_text(json.dumps(results, indent=1))
    return results


def render(results: dict, args) -> str:
    out = ["## Real and synthetic, side by side (metres)", "",
           f"Made by `python tools/cross_domain.py --seeds {args.seeds} --write docs/results.md`. "
           f"K = {args.samples}; mean over {args.seeds} evaluation seeds (spreads in `docs/cross_domain.json`). "
           "Each model sees the test data converted into its own units and time step (SDD pixels -> metres "
           "with each video's estimated scale; tracks resampled linearly in time between 1/3 s and 0.4 s), so "
           "the SDD model predicts 4.0 s ahead (12 x 1/3 s) and the SUMO model 4.8 s (12 x 0.4 s); CV is the "
           "deterministic constant-velocity baseline on exactly the same windows. SUMO held-out = seed 9 of each "
           "bundled scenario, split into 20 m neighbourhoods (connected components at the last observed tick, "
           "unbounded in size, as `sfem-sumo run` forms them for a checkpoint with an interaction radius).", "",
           "| model | test set | horizon | scenes | agents | mADE | mFDE | ADE | FDE | CV ADE | CV FDE |",
           "|---|---|---|---|---|---|---|---|---|---|---|"]
    for key, r in results.items():
        m, f = r["model"]["overall"], r["meters_per_unit"]
        cells = " | ".join(f"{m[k]['mean'] * f:.2f}" for k in KEYS)
        cv = r["cv"]["overall"]
        out.append(f"| {key.split(' | ')[0]} | {key.split(' | ')[1]} | {r['horizon_s']:.1f} s | {r['n_windows']:,} | "
                   f"{r['n_agents']:,} | {cells} | {cv['ADE'] * f:.2f} | {cv['FDE'] * f:.2f} |")
    out += ["", "Per class: the model's mean-prediction ADE / FDE, CV's ADE / FDE in brackets, then the model's "
            "mADE at K = 20; metres:", "",
            "| model | test set | " + " | ".join(CLASS_NAMES) + " |", "|---|---|" + "---|" * len(CLASS_NAMES)]
    for key, r in results.items():
        f = r["meters_per_unit"]
        cells = []
        for name in CLASS_NAMES:
            b, c = r["model"]["per_class"].get(name), r["cv"]["per_class"].get(name)
            cells.append("–" if b is None else
                         f"{b['ADE']['mean'] * f:.2f} / {b['FDE']['mean'] * f:.2f} ({c['ADE'] * f:.2f} / {c['FDE'] * f:.2f}); "
                         f"{b['mADE']['mean'] * f:.2f}; n={b['n_agents']:,}")
        out.append(f"| {key.split(' | ')[0]} | {key.split(' | ')[1]} | " + " | ".join(cells) + " |")
    out += ["", STATEMENT]
    return "\n".join(out)


STATEMENT = (
    "What this shows (measured 2026-12-17 with the learned-prior checkpoints; mean prediction against deterministic CV "
    "over the last displacement, on the same windows). Real SDD test: the SDD-trained model beats CV overall (ADE 0.66 "
    "vs 0.78 m, -15 %) and for every class (buses level: 1.17 vs 1.18 m). The SUMO-trained model, which never saw real "
    "data, is 6 % behind CV there (0.89 vs 0.84 m): ahead for pedestrians (0.61 vs 0.65 m) and buses, behind for "
    "bikers, cars, skaters and carts, whose real motion its simulated training traffic does not have. Held-out SUMO "
    "seeds: the SUMO model is 32 % ahead of CV (0.54 vs 0.79 m at 4.8 s) and ahead for every class (the checkpoint "
    "before the learned prior was 5 % behind here: 0.83 vs 0.79 m); the SDD model is behind CV on simulated traffic "
    "(0.80 vs 0.56 m at 4.0 s) for every class but pedestrians (0.16 vs 0.19 m). Each model is best on its own "
    "domain; neither transfers to the other's vehicles."
)


if __name__ == "__main__":
    np.seterr(all="ignore")
    main()
