"""``sfem-sumo tables paper`` (the paper's tables on SDD), ``sfem-sumo tables cv-noise`` (the noisy
constant-velocity baseline's noise, chosen on val and stored in the checkpoint it is for) and
``sfem-sumo tables cross-domain`` (SDD- and SUMO-trained models on each other's test data)."""

from __future__ import annotations

import argparse
import json
import shlex
from pathlib import Path

from sfem_sumo.commands import validate
from sfem_sumo.errors import UserError


def _paper_options(p: argparse.ArgumentParser) -> None:
    p.add_argument("--sdd", type=Path, default=Path("../shared/sdd"), help="SDD split folder (train/ val/ test/)")
    p.add_argument("--sfem", default="model/sfem_gcn_sdd_paper.pt", help="SFEM-GCN main (paper) checkpoint (never trained here)")
    p.add_argument("--sfem-epochs", type=validate.integer(1), default=60, help="planned epochs of the main run (for the tables)")
    p.add_argument("--sfem-decay", type=validate.integer(1), default=40, help="lr decay epoch of the main run")
    p.add_argument("--only", default="all",
                   help="comma-separated parts: kinematic, baselines, ablations, grid, timing, render (default all)")
    p.add_argument("--skip-train", action="store_true", help="evaluate the checkpoints that exist, train nothing")
    p.add_argument("--epochs", type=validate.integer(1), default=60, help="Social-/Semantics-STGCNN budget")
    p.add_argument("--lr-decay-epoch", type=validate.integer(1), default=40)
    p.add_argument("--epochs-ablation", type=validate.integer(1), default=60)
    p.add_argument("--ablation-decay", type=validate.integer(1), default=40)
    p.add_argument("--epochs-grid", type=validate.integer(1), default=2)
    p.add_argument("--grid-decay", type=validate.integer(1), default=1)
    p.add_argument("--samples", type=validate.integer(1), default=20)
    p.add_argument("--sampling", default="independent",
                   help="sampling scheme of the learned models (default: the paper's independent per-step draws)")
    p.add_argument("--seeds", type=validate.integer(1), default=5)
    p.add_argument("--timing-scenes", type=validate.integer(1), default=300)
    p.add_argument("--timing-rounds", type=validate.integer(1), default=3)
    p.add_argument("--complete-only", action="store_true", help="evaluate only finished training runs")
    p.add_argument("--force-eval", action="store_true", help="re-evaluate unchanged checkpoints")
    p.add_argument("--threads", type=validate.integer(1, validate.MAX_WORKERS), default=1, help="torch CPU threads")
    p.add_argument("--device", default="cpu")
    p.add_argument("--results", type=Path, default=Path("docs/paper_tables.md"),
                   help="the Markdown file whose paper-tables section is rewritten")
    p.add_argument("--store", type=Path, default=Path("docs/data/paper_tables.json"), help="the numbers")
    p.add_argument("--search-json", type=Path, default=Path("docs/data/kinematic_search.json"),
                   help="the noisy CV's val search")
    p.add_argument("--cache-dir", type=Path, default=None)


def add_parser(sub) -> None:
    p = sub.add_parser("tables", help="experiments behind published tables: the paper tables, the noisy CV's noise",
                       description="Experiments whose numbers the docs publish.")
    tables = p.add_subparsers(dest="table", metavar="TABLE", required=True, parser_class=type(p))
    paper = tables.add_parser(
        "paper", help="the SFEM-GCN paper's tables on SDD (train what is missing, evaluate, write)",
        description="The paper's tables reproduced on SDD: every model on the same test windows and seeds; "
        "the numbers go to --store, the tables into --results (docs/paper_tables.md).")
    _paper_options(paper)
    paper.set_defaults(func=run_paper, paper_defaults=paper.parse_args([]))
    cv = tables.add_parser(
        "cv-noise", help="choose the noisy CV's noise on val windows and store it in the checkpoint",
        description="Choose the noisy constant-velocity baseline's velocity window (by ADE) and heading and "
        "log-speed noise (by mADE at K samples) on validation windows in the checkpoint's units, and store "
        "the choice in the checkpoint's info['cv_noise'] (the default of run's and sweep's --cv-noise). "
        "Use validation data only.")
    cv.add_argument("--checkpoint", type=Path, required=True, help="the checkpoint the baseline is compared with")
    cv.add_argument("--val", type=Path, nargs="+", required=True, metavar="DIR", help="validation trajectory folder(s)")
    cv.add_argument("--samples", type=validate.integer(1), default=20, metavar="K")
    cv.add_argument("--json", type=Path, default=None, help="also write the whole search here")
    cv.add_argument("--dry-run", action="store_true", help="print the choice, do not write the checkpoint")
    cv.add_argument("--cache-dir", type=Path, default=None)
    cv.set_defaults(func=run_cv_noise)
    cd = tables.add_parser(
        "cross-domain", help="SDD- and SUMO-trained models on SDD test and held-out SUMO seeds, in metres",
        description="Evaluate the SDD- and the SUMO-trained checkpoint on SDD test and on held-out SUMO seeds, "
        "each converted into the model's units and time step, beside deterministic CV on the same windows; "
        "the numbers go to --json, the section (every sentence computed from them) to stdout and --write.")
    cd.add_argument("--sdd-model", type=Path, default=Path("model/sfem_gcn_sdd.pt"))
    cd.add_argument("--sumo-model", type=Path, default=Path("model/sfem_gcn_sumo.pt"))
    cd.add_argument("--sdd", type=Path, default=Path("../shared/sdd"), help="SDD split folder")
    cd.add_argument("--sumo-data", type=Path, default=Path("artifacts/sumo_data"),
                    help="folder with <scenario>/test/ from 'sfem-sumo generate --split'")
    cd.add_argument("--seeds", type=validate.integer(1), default=3)
    cd.add_argument("--samples", type=validate.integer(1), default=20)
    cd.add_argument("--threads", type=validate.integer(1, validate.MAX_WORKERS), default=2, help="torch threads (default 2)")
    cd.add_argument("--write", type=Path, default=None, help="replace the cross-domain section of this Markdown file")
    cd.add_argument("--json", type=Path, default=Path("docs/data/cross_domain.json"), help="the numbers")
    cd.add_argument("--render-only", action="store_true", help="render the section from --json, evaluate nothing")
    cd.set_defaults(func=run_cross_domain)
    for name, module, what in PASS_THROUGH:
        q = tables.add_parser(name, help=what, add_help=False, prefix_chars="\x01",  # every argument is its own parser's
                              description=f"{what} (the options: sfem-sumo tables {name} --help)")
        q.add_argument("rest", nargs=argparse.REMAINDER)
        q.set_defaults(func=_pass_through(module))


#: Table commands with their own option parser (``sfem-sumo tables NAME --help``): name, module, what.
PASS_THROUGH = (
    ("closed-loop", "sfem_sumo.tables.closed_loop",
     "closed-loop runs of the bundled scenarios through sweep, as the tables of docs/closed_loop.md"),
    ("road", "sfem_sumo.tables.road", "the road head's closed-loop tables (docs/road.md) from its sweep and the sweep before it"),
    ("sweep", "sfem_sumo.tables.sweep_table", "mean-prediction ADE/FDE against CV of sweep folders, as a Markdown table"),
    ("control-ab", "sfem_sumo.tables.control_ab", "control policies side by side over seeds: A/B rows per policy"),
    ("spread", "sfem_sumo.tables.spread", "best-of-K against average-over-K when the predicted spread is scaled"),
    ("prior-grid", "sfem_sumo.tables.prior_grid", "the kinematic prior's per-class choice on validation windows"),
    ("metrics", "sfem_sumo.tables.metrics_table", "an `evaluate --json` file as Markdown tables"),
    ("card-slice", "sfem_sumo.tables.card_slice", "a checkpoint on its model card's small slice: the card's check block"),
)


def _pass_through(module: str):
    def run(args: argparse.Namespace) -> int:
        import importlib

        return int(importlib.import_module(module).main(args.rest) or 0)

    return run


def _given(args: argparse.Namespace) -> list[str]:
    """The ``tables paper`` options of ``args`` that differ from their defaults, as a command line
    (recorded with the numbers they made)."""
    out = []
    for key, default in vars(args.paper_defaults).items():
        value = getattr(args, key, default)
        if value == default:
            continue
        option = "--" + key.replace("_", "-")
        out += [option] if value is True else [option, shlex.quote(str(value))]
    return out


def run_paper(args: argparse.Namespace) -> int:
    from sfem_sumo.tables.paper import run

    return run(args, _given(args))


def run_cv_noise(args: argparse.Namespace) -> int:
    from sfem_sumo.checkpoint import load_checkpoint
    from sfem_sumo.commands.evaluate import windows_in_model_units
    from sfem_sumo.tables.cv_noise import search_cv_noise, write_cv_noise

    ck = load_checkpoint(args.checkpoint)
    ws, note = windows_in_model_units(list(args.val), ck.data, args.cache_dir)
    if ws.n_windows == 0:
        raise UserError(f"{', '.join(map(str, args.val))}: no windows (8 observed + 12 future frames) to choose on")
    print(f"{ws.n_windows:,} val windows, {ws.n_agents:,} agents ({note})", flush=True)
    search = search_cv_noise(ws, args.samples, say=lambda s: print(s, flush=True))
    if args.json is not None:
        from sfem_sumo import io

        io.write_text(args.json, json.dumps(io.finite(search), indent=1) + "\n")
    data = ", ".join(str(d) for d in args.val)
    if args.dry_run:
        print(f"chosen {search['chosen']} (not written: --dry-run)")
        return 0
    entry = write_cv_noise(args.checkpoint, search, data)
    print(f"{args.checkpoint}: info['cv_noise'] = {entry}")
    return 0


def run_cross_domain(args: argparse.Namespace) -> int:
    from sfem_sumo.tables.cross_domain import run

    if args.render_only and not args.json.is_file():
        raise UserError(f"--json {args.json}: not found; run without --render-only to make it")
    return run(args)
