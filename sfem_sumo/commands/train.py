"""``sfem-sumo train --data DIR --val DIR --out CKPT``: train SFEM-GCN (or a baseline)."""

from __future__ import annotations

import argparse
import json
import math
from dataclasses import fields
from pathlib import Path

import torch

from sfem_sumo.commands import add_command, validate
from sfem_sumo.data.units import data_spec_for
from sfem_sumo.data.windows import WindowSet, load_window_dirs, split_windows_by_radius, thin_windows
from sfem_sumo.errors import UserError
from sfem_sumo.nets.registry import MODELS
from sfem_sumo.nets.sfem_gcn import count_parameters
from sfem_sumo.recipes import RECIPES, apply_recipe, get_recipe
from sfem_sumo.train import TrainConfig, train


def add_parser(sub) -> None:
    p = add_command(sub, "train", run, help="train a model on trajectory files (SDD or generated SUMO data)",
                    doc=__doc__)
    p.add_argument("--data", required=True, type=Path, nargs="+", metavar="DIR", help="folder(s) of training trajectory files")
    p.add_argument("--val", required=True, type=Path, nargs="+", metavar="DIR", help="folder(s) of validation trajectory files")
    p.add_argument("--out", required=True, type=Path, help="best-on-val checkpoint to write (e.g. model.pt)")
    d = TrainConfig()
    p.add_argument("--epochs", type=validate.positive_int, default=None)
    p.add_argument("--lr", type=float, default=d.lr)
    p.add_argument("--lr-decay-epoch", type=validate.count, default=None)
    p.add_argument("--lr-after", type=float, default=d.lr_after)
    p.add_argument("--batch-size", type=validate.positive_int, default=d.batch_size)
    p.add_argument("--momentum", type=float, default=d.momentum)
    p.add_argument("--clip-grad", type=float, default=d.clip_grad, help="gradient norm clip (0 = off)")
    p.add_argument("--mean-loss-weight", type=float, default=d.mean_loss_weight, metavar="W",
                   help="add W x the ADE of the mean path (model units) to the NLL loss (default 0 = the paper)")
    p.add_argument("--prior-epochs", type=validate.count, default=None, metavar="N",
                   help="with a learned prior (--set prior_net_hidden=H): Adam epochs that fit it first "
                        f"(default {d.prior_epochs})")
    p.add_argument("--prior-lr", type=float, default=None, help=f"its learning rate (default {d.prior_lr:g})")
    p.add_argument("--seed", type=validate.seed, default=d.seed)
    p.add_argument("--select-on", choices=("NLL", "mADE", "ADE"), default=None,
                   help="val metric that picks the saved epoch (ADE: of the mean prediction); default NLL")
    p.add_argument("--device", default=d.device, help="cpu (default) or cuda")
    p.add_argument("--model", default="SFEMGCN", choices=sorted(MODELS), help="model to train")
    p.add_argument(
        "--set",
        action="append",
        default=[],
        metavar="KEY=VALUE",
        help="model config override, e.g. --set n_stgcn=2 --set use_semantic_graph=false (repeatable)",
    )
    p.add_argument("--window-stride", type=validate.positive_int, default=None, metavar="N",
                   help="keep windows starting every N frames (default 1 = the SDD protocol)")
    p.add_argument("--scene-radius", type=validate.positive, default=None, metavar="R",
                   help="split windows into neighbourhoods of agents closer than R (data units) at the "
                        "last observed frame, as 'run' does; default: no split (the SDD protocol)")
    p.add_argument("--max-scene", type=validate.positive_int, default=None, help="largest neighbourhood with --scene-radius")
    p.add_argument("--cache-dir", type=Path, default=None, help="window cache (default ~/.cache/sfem-sumo)")
    p.add_argument("--threads", type=validate.workers, default=None, metavar="N",
                   help="CPU threads for PyTorch (default: PyTorch's, one per core). Give 1 to each of "
                        "two trainings sharing a 2-core machine: with more threads than cores they "
                        "wait on each other and can run 10-20x slower")
    p.add_argument("--recipe", default="auto", choices=("auto", *sorted(RECIPES)),
                   help="named settings of a shipped model: paper (the paper's schedule), sdd (the SDD product "
                        "model), sumo (the SUMO model); auto (default): sumo for data in metres (sfem-sumo "
                        "generate), paper for pixels (SDD). Options given explicitly and --set items win "
                        "(sfem_sumo/recipes.py)")
    p.add_argument("--quiet", action="store_true", help="no progress bar")

#: options a recipe may fill, with their values without one
RECIPE_DEFAULTS = {"epochs": TrainConfig.epochs, "lr_decay_epoch": TrainConfig.lr_decay_epoch,
                   "prior_epochs": TrainConfig.prior_epochs, "prior_lr": TrainConfig.prior_lr,
                   "select_on": TrainConfig.select_on, "window_stride": 1, "max_scene": 64, "scene_radius": None,
                   "threads": None}


def resolve_recipe(args: argparse.Namespace) -> argparse.Namespace:
    """``args`` with the recipe's values where the user gave none (and its ``--set`` items first)."""
    name = args.recipe
    if name == "auto":
        name = "sumo" if data_spec_for(args.data[0]).units == "m" else "paper"
    recipe = get_recipe(name)
    given = {k: getattr(args, k) for k in RECIPE_DEFAULTS}
    options, model_set = apply_recipe(recipe, given, RECIPE_DEFAULTS, args.set)
    return argparse.Namespace(**(vars(args) | options | {"set": model_set, "recipe": name}))


def parse_overrides(cfg_cls, items: list[str], base: dict | None = None) -> dict:
    """``["k=v", ...]`` -> dict typed by the dataclass ``cfg_cls``'s fields."""
    types = {f.name: f.type for f in fields(cfg_cls)}
    out = dict(base or {})
    for item in items:
        key, sep, value = item.partition("=")
        if not sep or key not in types:
            raise UserError(f"--set {item!r}: expected KEY=VALUE with KEY one of {', '.join(types)}")
        t = str(types[key])
        try:
            if "None" in t and value.lower() == "none":
                out[key] = None
            elif "tuple" in t:  # a JSON list, e.g. prior_mean_steps=[4,1,1,1,1,1]
                parsed = json.loads(value)
                if not isinstance(parsed, list):
                    raise ValueError
                out[key] = tuple(parsed)
            elif "bool" in t:
                if value.lower() not in ("true", "false", "1", "0"):
                    raise ValueError
                out[key] = value.lower() in ("true", "1")
            elif "int" in t:
                out[key] = int(value)
            elif "float" in t:
                out[key] = float(value)
            else:
                out[key] = json.loads(value) if value[:1] in "[{" else value
        except ValueError:  # json.JSONDecodeError is a ValueError
            raise UserError(f"--set {item!r}: {value!r} is not a valid {t}") from None
    return out


def prepare_windows(dirs: list[Path], args: argparse.Namespace) -> WindowSet:
    """Windows of ``dirs`` with the optional stride and neighbourhood split applied."""
    if args.window_stride < 1:
        raise UserError("--window-stride must be at least 1")
    ws = thin_windows(load_window_dirs(dirs, cache_dir=args.cache_dir), args.window_stride)
    if args.scene_radius is not None:
        if args.scene_radius <= 0 or args.max_scene < 1:
            raise UserError("--scene-radius and --max-scene must be positive")
        ws = split_windows_by_radius(ws, args.scene_radius, args.max_scene)
    return ws


def run(args: argparse.Namespace) -> int:
    from sfem_sumo.run_folder import check_writable

    args = resolve_recipe(args)

    if args.device.startswith("cuda") and not torch.cuda.is_available():
        raise UserError("--device cuda: no CUDA device is available on this machine")
    if args.out.is_dir():
        raise UserError(f"--out {args.out}: is a folder; give the checkpoint's file name (e.g. model.pt)")
    check_writable(args.out.parent if str(args.out.parent) else Path("."), "--out folder")  # now, not after an epoch
    if args.scene_radius is not None and not math.isfinite(args.scene_radius):
        raise UserError(f"--scene-radius {args.scene_radius!r}: must be a finite number")
    if args.threads is not None:
        if args.threads < 1:
            raise UserError(f"--threads {args.threads}: must be at least 1")
        torch.set_num_threads(args.threads)  # does not change the results, only the speed
    cfg = TrainConfig(
        epochs=args.epochs,
        lr=args.lr,
        lr_decay_epoch=args.lr_decay_epoch,
        lr_after=args.lr_after,
        batch_size=args.batch_size,
        momentum=args.momentum,
        clip_grad=args.clip_grad,
        seed=args.seed,
        select_on=args.select_on,
        mean_loss_weight=args.mean_loss_weight,
        prior_epochs=args.prior_epochs,
        prior_lr=args.prior_lr,
        device=args.device,
    )
    train_ws = prepare_windows(args.data, args)
    val_ws = prepare_windows(args.val, args)
    if train_ws.n_windows == 0 or val_ws.n_windows == 0:
        raise UserError("no 20-frame windows with at least 2 agents in the training or validation data")
    data = data_spec_for(args.data[0], train_ws.files)
    for other in args.data[1:] + args.val:
        if data_spec_for(other).units != data.units:
            raise UserError(f"{other}: units differ from {args.data[0]} ({data.units}); do not mix SDD and SUMO data")
    model_cls, cfg_cls = MODELS[args.model]
    base = {"coord_scale": 10.0 if data.units == "px" else 1.0}
    try:
        model_cfg = cfg_cls(**parse_overrides(cfg_cls, args.set, base))
    except ValueError as exc:
        raise UserError(f"invalid model configuration: {exc}") from None
    torch.manual_seed(cfg.seed)
    model = model_cls(model_cfg).to(cfg.device)
    if getattr(model, "prior_net", None) is None and (args.prior_epochs != TrainConfig.prior_epochs
                                                      or args.prior_lr != TrainConfig.prior_lr):
        print("note: --prior-epochs / --prior-lr do nothing without a learned prior (--set prior_net_hidden=H)")
    print(
        f"{args.model}: {count_parameters(model):,} parameters; train {train_ws.n_windows:,} windows "
        f"({train_ws.n_agents:,} agents), val {val_ws.n_windows:,}; units {data.units}, "
        f"step {data.time_step:.3f} s; recipe {args.recipe}; out {args.out}"
    )
    data_info = {
        "train_dirs": [str(d) for d in args.data],
        "val_dirs": [str(d) for d in args.val],
        "train_files": list(train_ws.files),
        "val_files": list(val_ws.files),
        "train_windows": train_ws.n_windows,
        "val_windows": val_ws.n_windows,
        "window_stride": args.window_stride,
        "scene_radius": args.scene_radius,
        "max_scene": args.max_scene if args.scene_radius is not None else None,
        "recipe": args.recipe,
    }
    train(model, train_ws, val_ws, cfg, args.out, data, data_info, progress=not args.quiet)
    print(f"best checkpoint: {args.out}")
    scenes = f" --scene-radius {args.scene_radius:g} --max-scene {args.max_scene}" if args.scene_radius is not None else ""
    stride = f" --window-stride {args.window_stride}" if args.window_stride > 1 else ""
    print("to sample it with its measured radius law (the 'calibrated' scheme): sfem-sumo calibrate "
          f"--checkpoint {args.out} --data {' '.join(str(d) for d in args.data)}{stride}{scenes}")
    return 0
