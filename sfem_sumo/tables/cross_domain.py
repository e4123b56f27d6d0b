"""Real and synthetic, side by side: SDD- and SUMO-trained SFEM-GCN on SDD test and held-out SUMO seeds.

Every (model, test set) pair is evaluated on the test data converted into the model's units and
time step (`sfem_sumo.data.resample`: SDD pixels -> metres with each video's estimated scale from
`../shared/sdd/estimated_scales.yaml`, then into the model's units; tracks resampled by linear
interpolation in time from 1/3 s to 0.4 s or back). Errors are then reported in **metres**
(model units x the model's metres per unit). Horizons are the model's: 12 x 1/3 s = 4 s for the
SDD model, 12 x 0.4 s = 4.8 s for the SUMO model. SUMO windows are split into 20 m
neighbourhoods as `sfem-sumo run` does. A deterministic constant-velocity baseline (last observed
displacement) is scored on exactly the same windows as each model.

Usage: ``sfem-sumo tables cross-domain [--seeds 3] [--write docs/results.md] [--render-only]``; the
numbers are kept in ``docs/data/cross_domain.json`` and every sentence of the section is computed
from them (:func:`statement`).
"""

from __future__ import annotations

import argparse
import json
import re
from pathlib import Path

import numpy as np
import torch

from sfem_sumo import io
from sfem_sumo.checkpoint import load_checkpoint
from sfem_sumo.classes import CLASS_NAMES
from sfem_sumo.data.resample import load_windows_converted
from sfem_sumo.data.windows import concat_windows, split_windows_by_radius
from sfem_sumo.evaluate import evaluate_predictions, predict_windows
from sfem_sumo.kinematic import predict_constant_velocity
from sfem_sumo.metrics import mean_and_spread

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


def run(args: argparse.Namespace) -> int:
    """``sfem-sumo tables cross-domain``: evaluate (or ``--render-only``: read ``--json``), print
    the section and, with ``--write``, replace it in that Markdown file."""
    torch.set_num_threads(args.threads)
    with np.errstate(all="ignore"):
        results = json.loads(args.json.read_text()) if args.render_only else evaluate_all(args)
    text = render(results, args.seeds, args.samples)
    print(text)
    if args.write:
        old = args.write.read_text() if args.write.is_file() else ""
        block = f"{BEGIN}\n{text}\n{END}"
        if BEGIN in old:
            new = re.sub(re.escape(BEGIN) + ".*?" + re.escape(END), lambda _: block, old, flags=re.S)
        else:
            new = old.rstrip() + "\n\n" + block + "\n"
        io.write_text(args.write, new)
    return 0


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
    io.write_text(args.json, json.dumps(results, indent=1))
    return results


def render(results: dict, seeds: int, samples: int) -> str:
    """The Markdown section of ``results`` (the JSON of :func:`evaluate_all`)."""
    out = ["## Real and synthetic, side by side (metres)", "",
           f"Made by `sfem-sumo tables cross-domain --seeds {seeds} --write docs/results.md`. "
           f"K = {samples}; mean over {seeds} evaluation seeds (spreads in `docs/data/cross_domain.json`). "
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
    out += ["", statement(results)]
    return "\n".join(out)


def _ade(r: dict, name: str | None = None) -> tuple[float, float] | None:
    """(model, CV) mean-prediction ADE in metres, overall or for class ``name`` (None: no agents)."""
    f = r["meters_per_unit"]
    if name is None:
        return r["model"]["overall"]["ADE"]["mean"] * f, r["cv"]["overall"]["ADE"] * f
    b, c = r["model"]["per_class"].get(name), r["cv"]["per_class"].get(name)
    return None if b is None or c is None else (b["ADE"]["mean"] * f, c["ADE"] * f)


def _versus(model: float, cv: float) -> str:
    """"ahead"/"behind" by the relative difference to CV, "level" within 1 %."""
    rel = (model - cv) / cv
    return "level" if abs(rel) < 0.01 else ("ahead" if rel < 0 else "behind")


def statement(results: dict) -> str:
    """The section's reading of ``results``, every number and word computed from them: per (model,
    test set) the mean prediction's ADE against CV's, overall and which classes are ahead, level or
    behind (within 1 %: level)."""
    parts = ["What this shows (mean-prediction ADE against the deterministic CV on the same windows; "
             "computed from `docs/data/cross_domain.json`, a class within 1 % of CV counted as level)."]
    for key, r in results.items():
        model, test = key.split(" | ")
        m, cv = _ade(r)
        rel = (m - cv) / cv
        word = {"ahead": f"{abs(rel) * 100:.0f} % ahead of", "behind": f"{abs(rel) * 100:.0f} % behind",
                "level": "level with"}[_versus(m, cv)]
        groups: dict[str, list[str]] = {"ahead": [], "level": [], "behind": []}
        for name in CLASS_NAMES:
            pair = _ade(r, name)
            if pair is not None:
                groups[_versus(*pair)].append(f"{name} ({pair[0]:.2f} vs {pair[1]:.2f} m)")
        classes = "; ".join(f"{g} for {', '.join(v)}" for g, v in groups.items() if v)
        parts.append(f"{test}: the {model} model is {word} CV (ADE {m:.2f} vs {cv:.2f} m at "
                     f"{r['horizon_s']:.1f} s); {classes}.")
    best = {}  # test set -> the model with the lowest ADE relative to CV there
    for key, r in results.items():
        model, test = key.split(" | ")
        m, cv = _ade(r)
        if test not in best or m / cv < best[test][1]:
            best[test] = (model, m / cv)
    parts.append("Relative to CV, " + "; ".join(f"on {test} the {model} model does better" for test, (model, _) in best.items()) + ".")
    return " ".join(parts)
