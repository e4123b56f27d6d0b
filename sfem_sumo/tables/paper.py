"""The paper's tables, reproduced on SDD: every model on the same test windows and seeds.

Usage (from the repository root)::

    sfem-sumo tables paper                 # train what is missing, evaluate, write
    sfem-sumo tables paper --skip-train    # use the checkpoints that exist
    sfem-sumo tables paper --only grid     # one part; the others keep their stored numbers

Parts (``--only``): ``kinematic`` (constant velocity / least squares; the stochastic CV's noise is
searched on **val** only), ``baselines`` (SFEM-GCN, Social-STGCNN, Semantics-STGCNN),
``ablations`` (w/o SG / PG / VG and a full model at the same budget), ``grid`` (ST-GCNN x TXP-CNN
layer counts 1..5), ``timing`` (inference time, all timed models in one process), ``render``
(only rewrite the tables from the stored numbers).

Training goes through :func:`sfem_sumo.train.train` with exactly the settings of
``sfem-sumo train`` (so an interrupted CLI run resumes here and vice versa); checkpoints go to
``model/``. The SFEM-GCN main checkpoint (``--sfem``) is never trained here.

Numbers are stored in ``docs/data/paper_tables.json`` (with each checkpoint's SHA-256, so an unchanged
checkpoint is not evaluated again) and rendered into ``docs/paper_tables.md`` between
``<!-- paper-tables:begin -->`` and ``<!-- paper-tables:end -->``; the rest of that file is
left untouched. The kinematic search is kept in ``docs/data/kinematic_search.json``
(:func:`sfem_sumo.tables.cv_noise.search_cv_noise`).
"""

from __future__ import annotations

import argparse
import csv
import hashlib
import json
import math
import shlex
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import torch

from sfem_sumo.checkpoint import load_checkpoint
from sfem_sumo.classes import CLASS_NAMES
from sfem_sumo.data.batching import bucketed_batches, collate_windows
from sfem_sumo.data.units import data_spec_for
from sfem_sumo.data.windows import WindowSet, load_windows
from sfem_sumo.errors import UserError
from sfem_sumo.evaluate import evaluate_model, evaluate_predictions
from sfem_sumo.kinematic import (
    constant_velocity,
    predict_constant_velocity,
    predict_linear,
)
from sfem_sumo.metrics import mean_and_spread
from sfem_sumo.nets.registry import MODELS
from sfem_sumo.nets.sfem_gcn import count_parameters
from sfem_sumo.predict import predict_batch
from sfem_sumo.tables.cv_noise import search_cv_noise
from sfem_sumo.train import TrainConfig, train

BEGIN, END = "<!-- paper-tables:begin -->", "<!-- paper-tables:end -->"

#: The paper's numbers (``../shared/paper/sfem-gcn.tex`` Tables I-V; ``../shared/sdd/README.md``).
PAPER_MAIN = {  # key -> (mADE, mFDE, aADE, aFDE, params, inference time s)
    "linear": (37.11, 63.51, None, None, None, None),
    "social": (26.46, 42.71, 49.96, 90.10, 7563, 0.302),
    "semantics": (18.12, 29.70, 33.14, 61.14, 7852, 0.309),
    "sfem": (15.31, 25.72, 25.45, 48.28, 4420, 0.276),
}
PAPER_ABLATION = {  # key -> (mADE, mFDE, aADE, aFDE)
    "wo_sg": (17.46, 28.68, 33.04, 61.36),
    "wo_pg": (26.65, 52.09, 39.11, 78.16),
    "wo_vg": (19.88, 28.25, 29.36, 56.58),
    "sfem": (15.31, 25.72, 25.45, 48.28),
}
#: Paper Table IV: rows ST-GCNN layers 1..5, columns TXP-CNN layers 1..5, "mADE/mFDE".
PAPER_GRID = [
    ["18.35/31.16", "19.27/34.61", "18.89/32.98", "20.72/37.34", "20.25/32.76"],
    ["16.85/29.11", "20.61/30.33", "17.29/28.65", "18.88/33.28", "21.25/34.71"],
    ["20.67/36.94", "15.95/27.88", "21.15/37.38", "20.84/29.71", "18.16/31.50"],
    ["17.68/31.22", "15.31/25.72", "21.75/38.64", "17.48/27.81", "17.50/31.72"],
    ["24.51/34.91", "20.28/33.95", "25.84/45.93", "20.11/31.06", "19.99/33.61"],
]


@dataclass(frozen=True)
class ModelSpec:
    """A learned model of the tables: how it is trained and where its checkpoint lives."""

    key: str
    label: str
    group: str  # "baselines" | "ablations" | "grid"
    model: str  # registry name
    overrides: tuple[tuple[str, object], ...]
    out: Path
    epochs: int
    decay: int
    trainable: bool = True  # False: the SFEM-GCN main checkpoint, trained elsewhere

    def cli(self, data: str, val: str) -> str:
        """The equivalent ``sfem-sumo train`` command."""
        sets = "".join(f" --set {k}={str(v).lower() if isinstance(v, bool) else v}" for k, v in self.overrides)
        model = "" if self.model == "SFEMGCN" else f" --model {self.model}"
        return (
            f"sfem-sumo train --data {data} --val {val} --out {self.out}{model}{sets} "
            f"--epochs {self.epochs} --lr-decay-epoch {self.decay}"
        )


def model_specs(args: argparse.Namespace) -> list[ModelSpec]:
    """Every learned model the tables use."""
    e, d = args.epochs, args.lr_decay_epoch
    ea, da = args.epochs_ablation, args.ablation_decay
    eg, dg = args.epochs_grid, args.grid_decay
    specs = [
        ModelSpec(
            "sfem", "SFEM-GCN", "baselines", "SFEMGCN", (), Path(args.sfem), args.sfem_epochs, args.sfem_decay,
            trainable=False,
        ),
        ModelSpec("social", "Social-STGCNN", "baselines", "SocialSTGCNN", (), Path("model/social_stgcnn_sdd.pt"), e, d),
        ModelSpec(
            "semantics", "Semantics-STGCNN", "baselines", "SemanticsSTGCNN", (),
            Path("model/semantics_stgcnn_sdd.pt"), e, d,
        ),
    ]
    for key, label, flag in (
        ("wo_sg", "w/o SG", "use_semantic_graph"),
        ("wo_pg", "w/o PG", "use_position_graph"),
        ("wo_vg", "w/o VG", "use_velocity_graph"),
    ):
        specs.append(
            ModelSpec(key, label, "ablations", "SFEMGCN", ((flag, False),), Path(f"model/sfem_gcn_sdd_{key}.pt"), ea, da)
        )
    for s in range(1, 6):
        for t in range(1, 6):
            specs.append(
                ModelSpec(
                    f"grid_s{s}_t{t}", f"ST-GCNN {s}, TXP-CNN {t}", "grid", "SFEMGCN",
                    (("n_stgcn", s), ("n_txpcnn", t)), Path(f"model/grid/sfem_gcn_s{s}_t{t}.pt"), eg, dg,
                )
            )
    return specs


# ----------------------------------------------------------------------------- small helpers


def sha256(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


def epochs_done(out: Path) -> int:
    """Completed epochs of a training run, from its ``.log.csv`` (0 when absent)."""
    log = out.with_name(out.stem + ".log.csv")
    if not log.is_file():
        return 0
    with open(log) as f:
        return sum(1 for _ in csv.DictReader(f))


def val_curve(out: Path) -> list[float]:
    """Val mADE of every completed epoch, from the run's ``.log.csv`` (empty when absent)."""
    log = out.with_name(out.stem + ".log.csv")
    if not log.is_file():
        return []
    with open(log) as f:
        return [float(r["val_mADE"]) for r in csv.DictReader(f)]


def _clean(x):
    """JSON-safe copy: NaN/inf -> None, numpy scalars -> floats."""
    if isinstance(x, dict):
        return {k: _clean(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [_clean(v) for v in x]
    if isinstance(x, (float, np.floating)):
        return None if not math.isfinite(float(x)) else float(x)
    if isinstance(x, np.integer):
        return int(x)
    return x


def _slim(summary: dict) -> dict:
    """Drop per-seed values from per-class blocks (kept for the overall block)."""
    out = {"overall": summary["overall"], "per_class": {}}
    for name, block in summary["per_class"].items():
        out["per_class"][name] = {
            k: ({"mean": v["mean"], "std": v["std"]} if isinstance(v, dict) else v) for k, v in block.items()
        }
    return out


def load_store(path: Path) -> dict:
    if path.is_file():
        return json.loads(path.read_text())
    return {"models": {}, "kinematic": {}, "timing": {}, "meta": {}}


def save_store(path: Path, store: dict) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps(_clean(store), indent=1) + "\n")


# ----------------------------------------------------------------------------- training


def train_spec(spec: ModelSpec, args: argparse.Namespace, train_ws: WindowSet, val_ws: WindowSet) -> None:
    """Train (or resume) one model exactly as ``sfem-sumo train`` would."""
    model_cls, cfg_cls = MODELS[spec.model]
    data = data_spec_for(args.train_dir, train_ws.files)
    cfg = TrainConfig(epochs=spec.epochs, lr_decay_epoch=spec.decay, device=args.device)
    base = {"coord_scale": 10.0 if data.units == "px" else 1.0}
    torch.manual_seed(cfg.seed)
    model = model_cls(cfg_cls(**base, **dict(spec.overrides))).to(cfg.device)
    print(f"training {spec.label}: {count_parameters(model):,} parameters -> {spec.out}", flush=True)
    info = {
        "train_dir": str(args.train_dir),
        "val_dir": str(args.val_dir),
        "train_files": list(train_ws.files),
        "val_files": list(val_ws.files),
        "train_windows": train_ws.n_windows,
        "val_windows": val_ws.n_windows,
    }
    train(model, train_ws, val_ws, cfg, spec.out, data, info, progress=False)


# ----------------------------------------------------------------------------- evaluation


def evaluate_spec(spec: ModelSpec, args: argparse.Namespace, test_ws: WindowSet, store: dict) -> None:
    """Evaluate one checkpoint on test (skipped when its SHA and the protocol are unchanged)."""
    entry = {
        "label": spec.label,
        "group": spec.group,
        "model": spec.model,
        "checkpoint": str(spec.out),
        "epochs_planned": spec.epochs,
        "lr_decay_epoch": spec.decay,
        "command": spec.cli(str(args.train_dir), str(args.val_dir)) if spec.trainable else None,
    }
    if not spec.out.is_file():
        store["models"][spec.key] = entry | {"status": "missing"}
        print(f"{spec.label}: no checkpoint at {spec.out}", flush=True)
        return
    digest = sha256(spec.out)
    old = store["models"].get(spec.key, {})
    protocol = {"samples": args.samples, "seeds": args.seeds, "test_windows": test_ws.n_windows, "sampling": args.sampling}
    done = epochs_done(spec.out) if spec.trainable else None
    entry["val_mADE_curve"] = val_curve(spec.out)
    if old.get("sha256") == digest and old.get("protocol") == protocol and not args.force_eval:
        old.update(entry | ({"epochs_done": done} if done is not None else {}))
        old["status"] = _status(old)
        print(f"{spec.label}: unchanged checkpoint, stored numbers kept", flush=True)
        return
    ckpt = load_checkpoint(spec.out, args.device)
    t0 = time.perf_counter()
    summary, _ = evaluate_model(ckpt.model, test_ws, args.samples, args.seeds, device=args.device, sampling=args.sampling)
    train_cfg = ckpt.info.get("train_config", {})
    entry |= {
        "sha256": digest,
        "protocol": protocol,
        "params": count_parameters(ckpt.model),
        "model_config": ckpt.model.cfg.to_dict(),
        "selected_epoch": ckpt.info.get("epoch"),
        "epochs_planned": train_cfg.get("epochs", spec.epochs),
        "lr_decay_epoch": train_cfg.get("lr_decay_epoch", spec.decay),
        "epochs_done": done,
        "summary": _slim(summary),
        "eval_seconds": time.perf_counter() - t0,
    }
    if not spec.trainable:  # the main checkpoint: epochs done from its own log when there is one
        entry["epochs_done"] = epochs_done(spec.out) or None
    entry["status"] = _status(entry)
    store["models"][spec.key] = entry
    o = summary["overall"]
    print(
        f"{spec.label}: mADE {o['mADE']['mean']:.2f} mFDE {o['mFDE']['mean']:.2f} "
        f"aADE {o['aADE']['mean']:.2f} ({entry['status']}, {entry['eval_seconds']:.0f} s)",
        flush=True,
    )


def _status(entry: dict) -> str:
    done, planned = entry.get("epochs_done"), entry.get("epochs_planned")
    if done is None or planned is None:
        return "ok"
    return "complete" if done >= planned else f"partial: {done} of {planned} epochs"


def _runs_summary(runs: list[dict]) -> dict:
    return _slim(mean_and_spread(runs))


def run_kinematic(args: argparse.Namespace, val_ws: WindowSet, test_ws: WindowSet, store: dict) -> None:
    """CV velocity window and stochastic CV noise chosen on val; all kinematic models on test."""
    search = search_cv_noise(val_ws, args.samples, say=lambda s: print(s, flush=True))
    n_last, best = search["n_last"], search["chosen"]
    Path(args.search_json).write_text(json.dumps(_clean(search), indent=1) + "\n")
    det_cv = _runs_summary([evaluate_predictions(test_ws, predict_constant_velocity(test_ws, n_last=1))])
    det_cv_n = _runs_summary([evaluate_predictions(test_ws, predict_constant_velocity(test_ws, n_last=n_last))])
    linear = _runs_summary([evaluate_predictions(test_ws, predict_linear(test_ws))])
    stoch = _runs_summary(
        [
            evaluate_predictions(
                test_ws,
                predict_constant_velocity(
                    test_ws, args.samples, seed, best["sigma_heading"], best["sigma_speed"], n_last
                ),
            )
            for seed in range(args.seeds)
        ]
    )
    store["kinematic"] = {
        "search": {k: search[k] for k in ("n_last", "chosen", "noise_objective")},
        "models": {
            "cv_last": {"label": "CV (last step)", "summary": det_cv},
            "cv": {"label": f"CV (mean of last {n_last} steps)", "summary": det_cv_n},
            "cv_noise": {
                "label": f"CV + noise (σθ={best['sigma_heading']}, σs={best['sigma_speed']})",
                "summary": stoch,
            },
            "linear": {"label": "Linear (least squares)", "summary": linear},
        },
    }


# ----------------------------------------------------------------------------- timing


def run_timing(args: argparse.Namespace, test_ws: WindowSet, store: dict, specs: list[ModelSpec]) -> None:
    """Inference time of the main models and the stochastic CV, in one process, same batches.

    Whole split: the size-bucketed batches of 256 scenes (prebuilt), model + K sampling through
    :func:`predict_batch`. Per scene: ``--timing-scenes`` scenes drawn once (seeded), each as its
    own batch. Each measurement is repeated ``--timing-rounds`` times, models interleaved, and
    the fastest round is kept (the least disturbed on a shared machine). One CPU thread.
    """
    torch.set_num_threads(1)
    models = {}
    for spec in specs:
        if spec.group == "baselines" and spec.out.is_file():
            models[spec.key] = (spec.label, load_checkpoint(spec.out, args.device).model.eval())
    if "sfem" not in models:
        print("timing: no SFEM-GCN checkpoint; skipped", flush=True)
        return
    batches = [collate_windows(test_ws, idx).to(args.device) for idx in bucketed_batches(test_ws.window_sizes, 256)]
    rng = np.random.default_rng(0)
    scenes = rng.choice(test_ws.n_windows, size=min(args.timing_scenes, test_ws.n_windows), replace=False)
    singles = [collate_windows(test_ws, np.array([w])).to(args.device) for w in scenes]
    cv = store.get("kinematic", {}).get("search", {}).get("chosen", {"sigma_heading": 0.1, "sigma_speed": 0.1, "n_last": 1})
    obs_all = test_ws.traj[:, : test_ws.config.obs_len]
    single_obs = [
        obs_all[test_ws.window_ptr[w] : test_ws.window_ptr[w + 1]] for w in scenes
    ]

    def time_model(model, group) -> float:
        gen = torch.Generator(device=args.device).manual_seed(0)
        t0 = time.perf_counter()
        for b in group:
            predict_batch(model, b, args.samples, gen, args.sampling)
        return time.perf_counter() - t0

    def time_cv(group) -> float:
        r = np.random.default_rng(0)
        t0 = time.perf_counter()
        for obs in group:
            constant_velocity(obs, test_ws.config.pred_len, args.samples, cv["sigma_heading"], cv["sigma_speed"], r, cv["n_last"])
        return time.perf_counter() - t0

    whole = {k: [] for k in [*models, "cv_noise"]}
    per = {k: [] for k in [*models, "cv_noise"]}
    for _ in range(args.timing_rounds):
        for key, (_, model) in models.items():
            whole[key].append(time_model(model, batches))
            per[key].append(time_model(model, singles) / len(singles))
        whole["cv_noise"].append(time_cv([obs_all]))
        per["cv_noise"].append(time_cv(single_obs) / len(single_obs))
    ref_w, ref_s = min(whole["sfem"]), min(per["sfem"])
    rows = {}
    for key in whole:
        label = models[key][0] if key in models else "CV + noise"
        rows[key] = {
            "label": label,
            "whole_split_s": min(whole[key]),
            "per_scene_ms": 1000 * min(per[key]),
            "ratio_whole": min(whole[key]) / ref_w,
            "ratio_scene": min(per[key]) / ref_s,
            "params": count_parameters(models[key][1]) if key in models else 0,
        }
    store["timing"] = {
        "rows": rows,
        "rounds": args.timing_rounds,
        "scenes": len(singles),
        "batches": len(batches),
        "samples": args.samples,
        "threads": 1,
        "device": str(args.device),
    }
    for r in rows.values():
        print(f"timing {r['label']}: {r['whole_split_s']:.2f} s whole, {r['per_scene_ms']:.2f} ms/scene", flush=True)


# ----------------------------------------------------------------------------- rendering


def _m(block: dict | None, key: str, spread: bool = True) -> str:
    if block is None:
        return "–"
    v = block.get(key)
    if v is None:
        return "–"
    if isinstance(v, dict):
        if v.get("mean") is None or not math.isfinite(v["mean"]):
            return "n/a"
        if spread and v.get("std"):
            return f"{v['mean']:.2f} ± {v['std']:.2f}"
        return f"{v['mean']:.2f}"
    return "n/a" if not math.isfinite(v) else f"{v:.2f}"


def _p(x) -> str:
    return "–" if x is None else (f"{x:,}" if isinstance(x, int) else f"{x:.2f}")


def _mean(block: dict, key: str) -> float | None:
    v = block.get(key) if block else None
    return v.get("mean") if isinstance(v, dict) else None


def _per_class_table(rows, classes: list[str], headers: list[str], ade: str, fde: str) -> list[str]:
    """A Markdown table, one row per method: ``ade``/``fde`` of each class, then a blank line."""
    L = ["| method | " + " | ".join(headers) + " |", "|---" * (len(classes) + 1) + "|"]
    for _, label, _, e in rows:
        pc = e["summary"]["per_class"]
        cells = [f"{_m(pc.get(c), ade, False)}/{_m(pc.get(c), fde, False)}" for c in classes]
        L.append(f"| {label} | " + " | ".join(cells) + " |")
    return L + [""]


def _rows(store: dict) -> list[tuple[str, str, dict, dict]]:
    """(key, label, overall, entry) of the main comparison, in table order."""
    out = []
    for key in ("sfem", "semantics", "social"):
        e = store["models"].get(key)
        if e and e.get("summary"):
            out.append((key, e["label"], e["summary"]["overall"], e))
    for key in ("cv_noise", "cv", "cv_last", "linear"):
        e = store.get("kinematic", {}).get("models", {}).get(key)
        if e:
            out.append((key, e["label"], e["summary"]["overall"], e))
    return out


def _budget(e: dict) -> str:
    if "epochs_planned" not in e:
        return "–"
    done, planned = e.get("epochs_done"), e.get("epochs_planned")
    sel = e.get("selected_epoch")
    s = f"{planned}" if done is None or done >= planned else f"{done} of {planned}"
    return s + (f" (best {sel})" if sel else "")


def _made_by(store: dict, *parts: str) -> str:
    cmds = store.get("commands", {})
    got = sorted({_legacy(cmds[p]) for p in parts if p in cmds})
    return "Made by: " + " and ".join(f"`{c}`" for c in got) + "." if got else "Not made yet."


def render(store: dict, command: str, search_json: Path) -> str:
    meta = store.get("meta", {})
    L = [BEGIN, "", "## Paper tables, reproduced (SDD multi-class split)", ""]
    L.append(
        f"Generated by `sfem-sumo tables paper` (last run: `{command}`; each table names the run that made its "
        "numbers; training commands at the end). All numbers in pixels on the "
        f"SDD **test** split ({meta.get('test_windows', 0):,} windows, {meta.get('test_agents', 0):,} agents), "
        f"K = {meta.get('samples', 20)} samples ({_sampling_note(meta.get('sampling', 'independent'))}), "
        f"evaluation seeds 0..{meta.get('seeds', 5) - 1} "
        "(mean ± std over seeds; deterministic models have no spread). Model selection used val only "
        "(best-on-val NLL checkpoints; the CV noise searched on val). NLL: mean per future step in model units; "
        "n/a for the kinematic models, which are not density models. Stored numbers: `docs/data/paper_tables.json`."
    )
    L.append("")
    # --- main table
    L += ["### Table I/II — mADE/mFDE and aADE/aFDE (ours beside the paper's)", "", _made_by(store, "baselines", "kinematic"), ""]
    L.append(
        "| method | epochs | mADE | mFDE | aADE | aFDE | joint mADE | joint mFDE | ADE (mean) | FDE (mean) | NLL "
        "| params | paper mADE/mFDE | paper aADE/aFDE |"
    )
    L.append("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for key, label, o, e in _rows(store):
        paper = PAPER_MAIN.get(key)
        pm = f"{paper[0]:.2f}/{paper[1]:.2f}" if paper else "–"
        pa = f"{paper[2]:.2f}/{paper[3]:.2f}" if paper and paper[2] else "–"
        L.append(
            f"| {label} | {_budget(e)} | {_m(o, 'mADE')} | {_m(o, 'mFDE')} | {_m(o, 'aADE')} | {_m(o, 'aFDE')} "
            f"| {_m(o, 'joint_mADE')} | {_m(o, 'joint_mFDE')} | {_m(o, 'ADE')} | {_m(o, 'FDE')} | {_m(o, 'NLL')} "
            f"| {_p(e.get('params', 0))} | {pm} | {pa} |"
        )
    lin = PAPER_MAIN["linear"]
    L.append(f"| *paper: Linear* | | | | | | | | | | | | {lin[0]:.2f}/{lin[1]:.2f} | |")
    L += [
        "",
        "mADE/mFDE: per agent the best of K (each agent picks its own sample, the paper's protocol); "
        "aADE/aFDE: per agent the mean over the K samples; joint: one sample index per scene; ADE/FDE (mean): "
        "the mean prediction. Epochs: planned budget (done of planned when unfinished) and the selected epoch.",
        "",
    ]
    L += _statement(store)
    # --- per class
    L += ["### Per class — mADE/mFDE (test, agents per class in the header)", "", _made_by(store, "baselines", "kinematic"), ""]
    rows = _rows(store)
    if rows:
        classes = [c for c in CLASS_NAMES if c in rows[0][3]["summary"]["per_class"]]
        n = {c: rows[0][3]["summary"]["per_class"][c]["n_agents"] for c in classes}
        L += _per_class_table(rows, classes, [f"{c} ({n[c]:,})" for c in classes], "mADE", "mFDE")
        L += ["aADE/aFDE per class:", ""]
        L += _per_class_table(rows, classes, classes, "aADE", "aFDE")
    # --- parameters and timing
    L += ["### Table III — parameters and inference time", "", _made_by(store, "timing"), ""]
    tm = store.get("timing", {})
    if tm.get("rows"):
        L.append(
            f"Measured in one process on this machine's CPU ({tm['threads']} thread), K = {tm['samples']} samples "
            f"included, fastest of {tm['rounds']} interleaved rounds (a shared machine: take ratios, not absolute "
            f"times). Whole split: the {tm['batches']} size-bucketed batches of up to 256 scenes; per scene: "
            f"{tm['scenes']} random test scenes one at a time. Paper: seconds, protocol unstated."
        )
        L.append("")
        L.append(
            "| method | params (ours) | params (paper) | whole test split, s | ratio to SFEM-GCN | per scene, ms "
            "| ratio to SFEM-GCN | paper time, s | paper ratio |"
        )
        L.append("|---|---|---|---|---|---|---|---|---|")
        for key, r in tm["rows"].items():
            paper = PAPER_MAIN.get(key)
            pt = f"{paper[5]:.3f}" if paper and paper[5] else "–"
            pr = f"{paper[5] / PAPER_MAIN['sfem'][5]:.2f}" if paper and paper[5] else "–"
            pp = _p(paper[4]) if paper else "–"
            L.append(
                f"| {r['label']} | {r['params']:,} | {pp} | {r['whole_split_s']:.2f} | {r['ratio_whole']:.2f} "
                f"| {r['per_scene_ms']:.2f} | {r['ratio_scene']:.2f} | {pt} | {pr} |"
            )
        L.append("")
    else:
        L += ["(not measured yet: run `--only timing`)", ""]
    # --- ablations
    L += ["### Table V — ablation of the graphs", "", _made_by(store, "ablations", "baselines"), ""]
    abl = [(k, store["models"].get(k)) for k in ("wo_sg", "wo_pg", "wo_vg", "sfem")]
    L.append("| variant | epochs | params | mADE | mFDE | aADE | aFDE | joint mADE | paper mADE | paper mFDE | paper aADE | paper aFDE |")
    L.append("|---|---|---|---|---|---|---|---|---|---|---|---|")
    for k, e in abl:
        if not e:
            continue
        paper = PAPER_ABLATION[k]
        pcells = " | ".join(f"{x:.2f}" for x in paper)
        if not e.get("summary"):
            L.append(f"| {e['label']} | {e.get('status', 'missing')} | | | | | | | {pcells} |")
            continue
        o = e["summary"]["overall"]
        L.append(
            f"| {e['label']} | {_budget(e)} | {_p(e.get('params'))} | {_m(o, 'mADE')} | {_m(o, 'mFDE')} "
            f"| {_m(o, 'aADE')} | {_m(o, 'aFDE')} | {_m(o, 'joint_mADE')} | {pcells} |"
        )
    L.append("")
    full = store["models"].get("sfem", {}).get("summary")
    if full:
        parts = []
        for k in ("wo_sg", "wo_pg", "wo_vg"):
            e = store["models"].get(k)
            if not e or not e.get("summary"):
                continue
            ours = _mean(e["summary"]["overall"], "mADE") / _mean(full["overall"], "mADE") - 1
            paper = PAPER_ABLATION[k][0] / PAPER_ABLATION["sfem"][0] - 1
            parts.append(f"{e['label']}: {ours * 100:+.1f}% (paper {paper * 100:+.1f}%)")
        if parts:
            L += ["Change of mADE when a graph is removed, relative to the full SFEM-GCN: " + "; ".join(parts) + ".", ""]
    full_curve = store["models"].get("sfem", {}).get("val_mADE_curve") or []
    same = []
    for k in ("wo_sg", "wo_pg", "wo_vg"):
        e = store["models"].get(k)
        curve = (e or {}).get("val_mADE_curve") or []
        if curve and len(full_curve) >= len(curve):
            n = len(curve)
            same.append(f"{e['label']} {min(curve):.2f} vs full {min(full_curve[:n]):.2f} (epochs 1..{n})")
    if same:
        L += [
            "Same-budget check on **val** (best val mADE over the epochs each ablation run completed, against the "
            "full model's best over the same epochs, from the training logs): " + "; ".join(same) + ".",
            "",
        ]
    L += _commands(store, ("wo_sg", "wo_pg", "wo_vg"))
    # --- grid
    L += ["### Table IV — layer grid (rows ST-GCNN layers, columns TXP-CNN layers), mADE/mFDE", "", _made_by(store, "grid"), ""]
    grid_e = [store["models"].get(f"grid_s{s}_t{t}") for s in range(1, 6) for t in range(1, 6)]
    have = [e for e in grid_e if e and e.get("summary")]
    if have:
        L.append(
            f"Reduced budget: {have[0]['epochs_planned']} epochs each (lr 0.01, 0.002 from epoch "
            f"{have[0]['lr_decay_epoch'] + 1}); compare cells with each other, not with the main table."
        )
        L.append("")
    L.append("| ST-GCNN \\ TXP-CNN | 1 | 2 | 3 | 4 | 5 |")
    L.append("|---|---|---|---|---|---|")
    best = min((e["summary"]["overall"]["mADE"]["mean"], e["label"]) for e in have) if have else None
    for s in range(1, 6):
        cells = []
        for t in range(1, 6):
            e = store["models"].get(f"grid_s{s}_t{t}")
            if not e or not e.get("summary"):
                cells.append("not trained" if not e else e.get("status", "missing"))
                continue
            o = e["summary"]["overall"]
            c = f"{_m(o, 'mADE', False)}/{_m(o, 'mFDE', False)}"
            if not e.get("status", "").startswith("complete"):
                c += f" ({e['status']})"
            if best and e["label"] == best[1]:
                c = f"**{c}**"
            cells.append(c)
        L.append(f"| {s} | " + " | ".join(cells) + " |")
    L += ["", "Paper (Table IV):", "", "| ST-GCNN \\ TXP-CNN | 1 | 2 | 3 | 4 | 5 |", "|---|---|---|---|---|---|"]
    for s, row in enumerate(PAPER_GRID, 1):
        L.append(f"| {s} | " + " | ".join(row) + " |")
    L.append("")
    if have:
        L.append("Parameters: " + ", ".join(f"{e['label'].replace('ST-GCNN ', 's').replace(', TXP-CNN ', '/t')}: {e['params']:,}" for e in have))
        L.append("")
    L += [
        f"Grid checkpoints: `model/grid/sfem_gcn_s{{S}}_t{{T}}.pt`, each made by "
        f"`sfem-sumo train --data ../shared/sdd/train --val ../shared/sdd/val --out model/grid/sfem_gcn_sS_tT.pt "
        f"--set n_stgcn=S --set n_txpcnn=T --epochs {have[0]['epochs_planned'] if have else '?'} "
        f"--lr-decay-epoch {have[0]['lr_decay_epoch'] if have else '?'}`.",
        "",
    ]
    # --- kinematic search
    L += _search_table(store, search_json)
    L += ["### How the learned checkpoints were made", ""]
    L += _commands(store, ("sfem", "social", "semantics"))
    L.append(END)
    return "\n".join(L) + "\n"


def _commands(store: dict, keys) -> list[str]:
    out = []
    for k in keys:
        e = store["models"].get(k)
        if not e:
            continue
        cmd = e.get("command") or (
            f"the main run (`sfem-sumo train --data ../shared/sdd/train --val ../shared/sdd/val --out {e['checkpoint']} "
            f"--epochs {e.get('epochs_planned')} --lr-decay-epoch {e.get('lr_decay_epoch')}`, not made by this tool)"
        )
        out.append(f"- {e['label']} (`{e['checkpoint']}`, {e.get('status', '?')}): `{cmd}`" if e.get("command") else f"- {e['label']} (`{e['checkpoint']}`, {e.get('status', '?')}): {cmd}")
    return out + [""]


def _search_table(store: dict, path: Path) -> list[str]:
    if not path.is_file():
        return []
    s = json.loads(path.read_text())
    L = [
        "### Constant-velocity baselines: choices made on val",
        "",
        _made_by(store, "kinematic"),
        "",
        f"Velocity window (deterministic CV, objective ADE on val, {s['n_windows']:,} windows): "
        + ", ".join(f"last {r['n_last']}: {r['ADE']:.2f}" for r in s["n_last_rows"])
        + f" → **{s['n_last']}**.",
        "",
        f"Noise grid (objective {s['noise_objective']}, val): mADE; rows σθ (rad), columns σs (log-speed std).",
        "",
        "| σθ \\ σs | " + " | ".join(f"{x:g}" for x in s["sigmas_speed"]) + " |",
        "|---" * (len(s["sigmas_speed"]) + 1) + "|",
    ]
    table = {(r["sigma_heading"], r["sigma_speed"]): r for r in s["grid"]}
    ch = s["chosen"]
    for sh in s["sigmas_heading"]:
        cells = []
        for ss in s["sigmas_speed"]:
            v = f"{table[(sh, ss)]['mADE']:.2f}"
            cells.append(f"**{v}**" if (sh, ss) == (ch["sigma_heading"], ch["sigma_speed"]) else v)
        L.append(f"| {sh:g} | " + " | ".join(cells) + " |")
    L += ["", f"Full grid with mFDE/aADE/aFDE/joint: `{path.as_posix()}`.", ""]
    return L


def _statement(store: dict) -> list[str]:
    sfem = store["models"].get("sfem")
    if not sfem or not sfem.get("summary"):
        return ["**Where SFEM-GCN wins or loses:** no SFEM-GCN checkpoint evaluated yet.", ""]
    o = sfem["summary"]["overall"]
    L = ["**Where SFEM-GCN wins or loses** (test, relative difference = (other − SFEM-GCN) / other):", ""]
    rows = _rows(store)
    best = []
    for k in ("mADE", "mFDE", "aADE", "aFDE", "joint_mADE", "ADE"):
        vals = [(_mean(ob, k), label) for _, label, ob, _ in rows if _mean(ob, k) is not None]
        if vals:
            v, label = min(vals)
            best.append(f"{k}: {label} ({v:.2f})")
    L.append("- Best per metric: " + "; ".join(best) + ".")
    if sfem.get("status", "").startswith("partial"):
        L.append(f"- Caution: the SFEM-GCN checkpoint is from an unfinished run ({sfem['status']}).")
    for key, label, ob, _ in _rows(store):
        if key == "sfem":
            continue
        parts = []
        for k in ("mADE", "mFDE", "aADE", "aFDE", "joint_mADE", "ADE"):
            a, b = _mean(o, k), _mean(ob, k)
            if a is None or b is None:
                continue
            rel = (b - a) / b
            parts.append(f"{k} {a:.2f} vs {b:.2f} ({'wins' if a < b else 'loses'}, {abs(rel) * 100:.0f}% {'lower' if a < b else 'higher'})")
        L.append(f"- vs {label}: " + "; ".join(parts) + ".")
    ps = PAPER_MAIN["sfem"]
    claims = [
        f"{PAPER_MAIN[k][0]:.2f} → {ps[0]:.2f} mADE ({(PAPER_MAIN[k][0] - ps[0]) / PAPER_MAIN[k][0] * 100:.0f}% lower) vs {name}"
        for k, name in (("social", "Social-STGCNN"), ("semantics", "Semantics-STGCNN"), ("linear", "Linear"))
    ]
    L.append(
        "- The paper's table gives: " + "; ".join(claims) + " (its text says 11%/17% lower mADE/mFDE than "
        "Social-STGCNN and 3%/4% lower than Semantics-STGCNN, which its own table does not give)."
    )
    L.append("")
    return L


def write_results(path: Path, block: str) -> None:
    """Replace the text between the markers (create the file, or append the markers, if needed)."""
    text = path.read_text() if path.is_file() else f"{BEGIN}\n{END}\n"
    if BEGIN not in text or END not in text:
        text = text.rstrip("\n") + f"\n\n{BEGIN}\n{END}\n"
    head, rest = text.split(BEGIN, 1)
    _, tail = rest.split(END, 1)
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(head + block.rstrip("\n") + tail)


# ----------------------------------------------------------------------------- main


PARTS = ("all", "kinematic", "baselines", "ablations", "grid", "timing", "render")


def _prepare(args: argparse.Namespace) -> argparse.Namespace:
    """``args`` with the parts and split folders resolved; ``UserError`` for a bad ``--only``."""
    args.parts = {x.strip() for x in args.only.split(",") if x.strip()}
    if not args.parts or not args.parts <= set(PARTS):
        raise UserError(f"--only {args.only!r}: choose from {', '.join(PARTS)}")
    args.train_dir, args.val_dir, args.test_dir = args.sdd / "train", args.sdd / "val", args.sdd / "test"
    return args


def _legacy(command: str) -> str:
    """A stored command of the former ``tools/paper_tables.py`` as the equivalent package command."""
    return command.replace("python tools/paper_tables.py", "sfem-sumo tables paper", 1)


def _sampling_note(scheme: str) -> str:
    """How the tables' samples were drawn, in words."""
    if scheme == "independent":
        return "independent draws per future step, the paper's scheme"
    return f"{scheme} sampling, not the paper's scheme"


def run(args: argparse.Namespace, argv: list[str]) -> int:
    """``sfem-sumo tables paper``: train what is missing, evaluate, write the tables (``argv``: the
    command's own arguments, recorded with the numbers they made)."""
    args = _prepare(args)
    torch.set_num_threads(args.threads)
    command = " ".join(["sfem-sumo tables paper", *(shlex.quote(a) for a in argv)]).strip()
    store = load_store(args.store)
    specs = model_specs(args)
    parts = {"kinematic", "baselines", "ablations", "grid", "timing"} if "all" in args.parts else args.parts - {"render"}
    parts = parts or {"render"}
    if parts == {"render"}:  # the tables name the last run that made numbers
        command = _legacy(store.get("last_command", command))
    else:
        store["last_command"] = command
        store.setdefault("commands", {}).update({part: command for part in parts})
        test_ws = load_windows(args.test_dir, cache_dir=args.cache_dir)
        store["meta"] = {
            "test_windows": test_ws.n_windows,
            "test_agents": test_ws.n_agents,
            "samples": args.samples,
            "seeds": args.seeds,
        }
        need_val = "kinematic" in parts or not args.skip_train
        val_ws = load_windows(args.val_dir, cache_dir=args.cache_dir) if need_val else None
        if "kinematic" in parts:
            run_kinematic(args, val_ws, test_ws, store)
            save_store(args.store, store)
        todo = [s for s in specs if s.group in parts]
        if not args.skip_train:
            untrained = [s for s in todo if s.trainable and epochs_done(s.out) < s.epochs]
            if untrained:
                train_ws = load_windows(args.train_dir, cache_dir=args.cache_dir)
                for spec in untrained:
                    train_spec(spec, args, train_ws, val_ws)
        for spec in todo:
            if args.complete_only and spec.trainable and epochs_done(spec.out) < spec.epochs:
                print(f"{spec.label}: run not complete, not evaluated now (--complete-only)", flush=True)
                continue
            evaluate_spec(spec, args, test_ws, store)
            save_store(args.store, store)
        if "timing" in parts:
            run_timing(args, test_ws, store, specs)
            save_store(args.store, store)
    write_results(args.results, render(store, command, args.search_json))
    print(f"tables written to {args.results} (between the paper-tables markers); numbers in {args.store}")
    return 0
