"""Closed-loop table for docs/closed_loop.md: ``sfem-sumo sweep`` over the bundled scenarios, as Markdown.

    OMP_NUM_THREADS=1 sfem-sumo tables closed-loop                 # seed 9, 300 s
    OMP_NUM_THREADS=1 sfem-sumo tables closed-loop --seeds 9,0     # + a seed-0 check
    sfem-sumo tables closed-loop --render-only --seeds 9,0         # re-render, no runs

A thin wrapper: the runs are one ``sfem-sumo sweep`` (as a subprocess, so the printed command is
exactly what ran; resumable, finished cells are kept)

    sfem-sumo sweep sumo_scenarios/<s>/<s>.sumocfg ... --seeds 9,0 --duration D --samples K \
        --out runs/closed_loop/sweep --jobs N

and each cell equals ``sfem-sumo run sumo_scenarios/<s>/<s>.sumocfg --duration D --seed N
--samples K`` (``tests/test_sweep.py`` checks it). This script reads the cells' results
(``runs/closed_loop/sweep/results/*.json``) and writes a Markdown section into ``docs/closed_loop.md``
between ``<!-- closed-loop:begin -->`` and ``<!-- closed-loop:end -->`` (the markers are
appended at the end of the file when absent; text outside them is never touched). The sweep's
own report (``runs/closed_loop/sweep/report.html``) has the same numbers with 95 % intervals.

Default seed 9: the shipped ``model/sfem_gcn_sumo.pt`` was trained on data generated from these
same four scenarios with SUMO seeds 0-5 (6-7 = val, 9 = test), so a seed-0 run overlaps the
training traffic; seed 9 is the held-out one. ``--seed`` of ``sfem-sumo run`` is also the
sampling seed.
"""

from __future__ import annotations

import argparse
import json
import os
import shlex
import subprocess
import sys
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]  # the checkout: a maintainer command, run from it
SCENARIOS = ("crossroads", "roundabout", "campus", "bus_corridor")
CLASS_ORDER = ("Pedestrian", "Biker", "Car", "Bus", "Skater", "Cart")
BEGIN, END = "<!-- closed-loop:begin -->", "<!-- closed-loop:end -->"
#: SUMO seeds of the bundled scenarios in the shipped checkpoint's data (model/sfem_gcn_sumo.md): train, val, test
TRAIN_SEEDS, VAL_SEEDS, TEST_SEED = range(0, 6), range(6, 8), 9


def command(scenario: str, seed: int, duration: float, samples: int, checkpoint: str | None) -> list[str]:
    """The ``sfem-sumo run`` command that one sweep cell equals."""
    cmd = [".venv/bin/sfem-sumo", "run", f"sumo_scenarios/{scenario}/{scenario}.sumocfg",
           "--duration", f"{duration:g}", "--seed", str(seed), "--samples", str(samples)]
    if checkpoint:
        cmd += ["--checkpoint", checkpoint]
    return cmd + ["--quiet"]


def sweep_command(scenarios: list[str], seeds: list[int], args, out: Path) -> list[str]:
    cmd = [".venv/bin/sfem-sumo", "sweep", *(f"sumo_scenarios/{s}/{s}.sumocfg" for s in scenarios),
           "--seeds", ",".join(map(str, seeds)), "--duration", f"{args.duration:g}", "--samples", str(args.samples)]
    if args.checkpoint:
        cmd += ["--checkpoint", args.checkpoint]
    return cmd + ["--out", os.path.relpath(out, REPO) if out.is_absolute() else str(out), "--jobs", str(args.jobs)]


def run_sweep(cmd: list[str]) -> None:
    env = dict(os.environ, OMP_NUM_THREADS=os.environ.get("OMP_NUM_THREADS", "1"))
    print("$ OMP_NUM_THREADS=1 " + shlex.join(cmd), flush=True)
    t = time.perf_counter()
    proc = subprocess.run(cmd, cwd=REPO, env=env)
    if proc.returncode != 0:
        raise SystemExit(f"command failed with exit code {proc.returncode}: {shlex.join(cmd)}")
    print(f"  done in {time.perf_counter() - t:.0f} s", flush=True)


def cell_result(out: Path, scenario: str, seed: int) -> dict:
    """The result of one sweep cell (any checkpoint label: the sweep has one checkpoint)."""
    found = sorted((out / "results").glob(f"{scenario}__*__seed{seed}.json"))
    if len(found) != 1:
        raise SystemExit(f"{out}/results: {len(found)} results for {scenario} seed {seed} (run without --render-only)")
    return json.loads(found[0].read_text())


def fmt(v, nd=2) -> str:
    return "–" if v is None else f"{v:.{nd}f}"


def bold_better(a, b) -> tuple[str, str]:
    """The two numbers formatted, the lower one in bold (neither when equal as printed)."""
    fa, fb = fmt(a), fmt(b)
    if a is None or b is None or fa == fb:
        return fa, fb
    return (f"**{fa}**", fb) if a < b else (fa, f"**{fb}**")


def rows_of(doc: dict) -> list[tuple[str, dict, dict]]:
    """(name, SFEM-GCN block, CV block) for overall and each scored class, in a fixed order."""
    cv = doc["baseline_cv"]
    rows = [("overall", doc["overall"], cv["overall"])]
    names = [c for c in CLASS_ORDER if c in doc["per_class"]] + sorted(set(doc["per_class"]) - set(CLASS_ORDER))
    rows += [(c, doc["per_class"][c], cv["per_class"].get(c, {})) for c in names]
    return rows


def scenario_table(doc: dict) -> str:
    head = ("| class | scored | ADE | CV ADE | FDE | CV FDE | mADE | mFDE | aADE | aFDE |\n"
            "|---|---|---|---|---|---|---|---|---|---|\n")
    body = ""
    for name, m, c in rows_of(doc):
        n = f"{m['n']:,}"
        label = f"**{name}**" if name == "overall" else name
        ade, cade = bold_better(m.get("ADE"), c.get("ADE"))
        fde, cfde = bold_better(m.get("FDE"), c.get("FDE"))
        body += (f"| {label} | {n} | {ade} | {cade} | {fde} | {cfde} | {fmt(m.get('mADE'))} | {fmt(m.get('mFDE'))} "
                 f"| {fmt(m.get('aADE'))} | {fmt(m.get('aFDE'))} |\n")
    return head + body


def pooled(docs: list[dict]) -> dict[str, dict]:
    """Scored-count-weighted means over scenarios (ADE etc. are means over predictions, so this is
    the mean over all predictions of all runs): {row name: {n, ADE, FDE, cv_ADE, cv_FDE, mADE, ...}}."""
    acc: dict[str, dict] = {}
    for doc in docs:
        for name, m, c in rows_of(doc):
            a = acc.setdefault(name, {"n": 0})
            a["n"] += m["n"]
            for k in ("ADE", "FDE", "mADE", "mFDE", "aADE", "aFDE"):
                if m.get(k) is not None:
                    a[k] = a.get(k, 0.0) + m[k] * m["n"]
            for k in ("ADE", "FDE"):
                if c.get(k) is not None:
                    a["cv_" + k] = a.get("cv_" + k, 0.0) + c[k] * c["n"]
    for a in acc.values():
        for k in list(a):
            if k != "n":
                a[k] /= a["n"]
    return acc


def pooled_table(acc: dict[str, dict]) -> str:
    head = ("| class | scored | ADE | CV ADE | ΔADE | FDE | CV FDE | ΔFDE | mADE | mFDE | aADE | aFDE |\n"
            "|---|---|---|---|---|---|---|---|---|---|---|---|\n")
    body = ""
    names = ["overall"] + [c for c in CLASS_ORDER if c in acc] + sorted(set(acc) - set(CLASS_ORDER) - {"overall"})
    for name in names:
        a = acc[name]
        label = f"**{name}**" if name == "overall" else name
        dade, dfde = a["ADE"] - a["cv_ADE"], a["FDE"] - a["cv_FDE"]
        body += (f"| {label} | {a['n']:,} | {fmt(a['ADE'])} | {fmt(a['cv_ADE'])} | {dade:+.2f} ({100 * dade / a['cv_ADE']:+.0f} %) "
                 f"| {fmt(a['FDE'])} | {fmt(a['cv_FDE'])} | {dfde:+.2f} ({100 * dfde / a['cv_FDE']:+.0f} %) "
                 f"| {fmt(a.get('mADE'))} | {fmt(a.get('mFDE'))} | {fmt(a.get('aADE'))} | {fmt(a.get('aFDE'))} |\n")
    return head + body


def verdict(docs: dict[str, dict]) -> str:
    """Plain statement: where the mean prediction beats CV and where it loses (ADE and FDE), by how much."""

    def item(label, n, ade, fde, cade, cfde):
        d_a, d_f = ade - cade, fde - cfde
        kind = "wins" if d_a < 0 and d_f < 0 else "loses" if d_a >= 0 and d_f >= 0 else "mixed"
        return kind, (f"{label} (n = {n:,}): ADE {ade:.2f} vs {cade:.2f} m ({d_a:+.2f} m, {100 * d_a / cade:+.0f} %), "
                      f"FDE {fde:.2f} vs {cfde:.2f} m ({d_f:+.2f} m, {100 * d_f / cfde:+.0f} %)")

    out = []
    if len(docs) > 1:
        acc = pooled(list(docs.values()))
        names = ["overall"] + [c for c in CLASS_ORDER if c in acc] + sorted(set(acc) - set(CLASS_ORDER) - {"overall"})
        out.append(f"Pooled over the {len(docs)} scenarios (SFEM-GCN vs CV, mean prediction):")
        out.append("")
        for name in names:
            a = acc[name]
            kind, txt = item(name, a["n"], a["ADE"], a["FDE"], a["cv_ADE"], a["cv_FDE"])
            word = {"wins": "**SFEM-GCN better**", "loses": "**CV better**", "mixed": "**mixed**"}[kind]
            out.append(f"- {word}: {txt}")
        out.append("")
    groups: dict[str, list[str]] = {"wins": [], "loses": [], "mixed": []}
    total = 0
    for scen, doc in docs.items():
        for name, m, c in rows_of(doc):
            if m.get("ADE") is not None and c.get("ADE") is not None:
                kind, txt = item(f"{scen}/{name}", m["n"], m["ADE"], m["FDE"], c["ADE"], c["FDE"])
                groups[kind].append(txt)
                total += 1
    out.append(f"Per scenario and class ({total} rows, overall rows included):")
    out.append("")
    out.append(f"- SFEM-GCN better than CV on both ADE and FDE in {len(groups['wins'])} of {total}: "
               + ("; ".join(groups["wins"]) if groups["wins"] else "none") + ".")
    out.append(f"- mixed (better on one, worse on the other) in {len(groups['mixed'])}: "
               + ("; ".join(groups["mixed"]) if groups["mixed"] else "none") + ".")
    out.append(f"- CV better on both in {len(groups['loses'])}: "
               + ("; ".join(groups["loses"]) if groups["loses"] else "none") + ".")
    return "\n".join(out)


def run_line(doc: dict) -> str:
    agents = doc.get("agents_per_tick") or {}
    lat, cpu = doc["latency_ms"], doc.get("cpu_ms", {})
    return (f"{doc['duration']:.0f} s simulated in {doc['wall_seconds']:.1f} s wall: real-time factor "
            f"**{doc['real_time_factor']:.1f}x**; tick latency p50 / p99 **{fmt(lat['p50'])} / {fmt(lat['p99'])} ms** "
            f"(CPU time {fmt(cpu.get('p50'))} / {fmt(cpu.get('p99'))} ms); agents per tick mean {agents.get('mean', 0):.0f}, "
            f"max {agents.get('max', 0)}; {doc['counts']['predictions_made']:,} predictions made, {doc['counts']['scored']:,} scored, "
            f"{doc['counts']['unscored']:,} unscored; status `{doc['status']}`")


def seed_note(seed: int) -> str:
    if seed == TEST_SEED:
        return "held-out SUMO seed 9 (the checkpoint's test seed: never seen in training or model selection)"
    if seed in VAL_SEEDS:
        return f"SUMO seed {seed} (a validation seed of the checkpoint: used for model selection, not for training)"
    if seed in TRAIN_SEEDS:
        return (f"SUMO seed {seed}: **overlaps the training seeds 0-5** (the checkpoint's training data was "
                "generated from these same scenarios with seeds 0-5), so this is not held-out data")
    return f"SUMO seed {seed} (not one of the checkpoint's data seeds 0-9)"


def render(results: dict[int, dict[str, tuple[list[str], dict]]], args, tool_cmd: str, env: dict) -> str:
    seeds = list(results)
    ck = args.checkpoint or "model/sfem_gcn_sumo.pt (the default)"
    s = [BEGIN, "", "## Closed loop in SUMO: SFEM-GCN vs constant velocity, live", ""]
    s.append(
        f"Generated by `sfem-sumo tables closed-loop` (last run: `{tool_cmd}`, {env['date']}; machine: "
        f"{env['cpus']} CPUs" + ("" if env["load"] != env["load"] else f", load average {env['load']:.1f} at the start") + "). Each scenario is run with "
        f"`sfem-sumo run` (one cell of a `sfem-sumo sweep`; the equivalent `run` command is printed with each table) for {args.duration:g} s simulated from the "
        f"config's begin, K = {args.samples} samples, checkpoint {ck}, default scene options "
        "(a checkpoint with an interaction radius predicts on the exact components of its own graph; one "
        "without uses `--radius 20 --max-scene 64`; each run's `metrics.json` says which in `graph_note`), "
        "libsumo. Every 0.4 s tick every agent with 8 ticks of history is predicted 12 ticks (4.8 s) ahead "
        "and scored once its future has happened (agents that leave before that are unscored); all "
        "errors in **metres**. ADE/FDE: the mean prediction (the better of SFEM-GCN and CV in bold); "
        "CV: deterministic constant velocity (last displacement) for the same agents and ticks; "
        f"mADE/mFDE: best of K = {args.samples} per agent; aADE/aFDE: mean over the K samples. "
        "CV has no samples, so mADE (best of 20 guesses) against CV ADE (one guess) is not a like-for-like "
        "comparison; the fair comparison with CV is ADE/FDE."
    )
    s.append("")
    s.append(
        "Seeds: the shipped checkpoint was trained on windows generated from these four scenarios with SUMO "
        "seeds 0-5 (seeds 6-7 validation; seed 9 is never used). The headline tables use the **held-out seed 9**. "
        + ("A seed-0 run (the `sfem-sumo run` default) overlaps the training seeds; it is shown after "
           "the seed-9 tables as an in-sample check only." if 0 in seeds[1:] else
           "A seed-0 run (the `sfem-sumo run` default) would overlap the training seeds.")
        + " The scenario files are the same across seeds (flows with per-second departure probabilities); "
        "SUMO's `--seed` changes who departs when and the speed factors (`docs/sumo.md`), so seed 9 is new "
        "traffic on the four maps the model was trained on, not a new map. `--seed` is also the sampling seed."
    )
    for seed in seeds:
        runs = results[seed]
        docs = {k: v[1] for k, v in runs.items()}
        s += ["", f"### Seed {seed}" + (" (held-out)" if seed == TEST_SEED else " (overlaps training)" if seed in TRAIN_SEEDS else ""),
              "", seed_note(seed)[0].upper() + seed_note(seed)[1:] + ".", ""]
        s += [f"All {len(docs)} scenarios pooled (scored-count-weighted means over all {sum(d['counts']['scored'] for d in docs.values()):,} "
              f"scored predictions; Δ = SFEM-GCN − CV, negative = SFEM-GCN better):", ""]
        s.append(pooled_table(pooled(list(docs.values()))))
        for scen, (cmd, doc) in runs.items():
            s += [f"#### {scen} (seed {seed})", "", f"`{shlex.join(cmd)}`", "", run_line(doc) + ".", ""]
            s.append(scenario_table(doc))
        s += [f"**Where SFEM-GCN beats CV and where it loses, seed {seed}** (mean prediction; differences "
              "SFEM-GCN − CV, negative = SFEM-GCN better).", "", verdict(docs), ""]
    s += ["Timing context: the real-time factor and latencies were measured on a shared 2-core machine "
          "(other jobs running; see the load average above and `docs/performance.md` for the benchmark "
          "with a reference workload); CPU time per tick is less affected by the load than wall time.", "", END]
    return "\n".join(s) + "\n"


def write_section(doc_path: Path, section: str) -> None:
    text = doc_path.read_text(encoding="utf-8") if doc_path.exists() else ""
    if BEGIN in text and END in text and text.index(BEGIN) < text.index(END):
        i, j = text.index(BEGIN), text.index(END) + len(END)
        new = text[:i] + section.rstrip("\n") + text[j:]
    else:
        sep = "" if text.endswith("\n\n") or not text else ("\n" if text.endswith("\n") else "\n\n")
        new = text + sep + section
    doc_path.write_text(new, encoding="utf-8")


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="sfem-sumo tables closed-loop", description=__doc__.splitlines()[1])
    ap.add_argument("--duration", type=float, default=300.0, help="simulated seconds per run (default 300)")
    ap.add_argument("--seeds", default=str(TEST_SEED),
                    help="comma-separated SUMO seeds; the first is the headline (default 9 = held-out test seed)")
    ap.add_argument("--samples", type=int, default=20, help="K (default 20)")
    ap.add_argument("--scenarios", default=",".join(SCENARIOS))
    ap.add_argument("--checkpoint", default=None, help="default: sfem-sumo run's default (model/sfem_gcn_sumo.pt)")
    ap.add_argument("--out-root", type=Path, default=Path("runs/closed_loop"), help="the sweep goes into OUT_ROOT/sweep")
    ap.add_argument("--jobs", type=int, default=1, help="parallel runs of the sweep (default 1: timings as one run alone)")
    ap.add_argument("--doc", type=Path, default=REPO / "docs" / "closed_loop.md")
    ap.add_argument("--render-only", action="store_true", help="read the existing sweep results, run nothing")
    ap.add_argument("--json", type=Path, default=None, help="also write the collected numbers here")
    args = ap.parse_args(argv)
    seeds = [int(v) for v in args.seeds.split(",")]
    scenarios = args.scenarios.split(",")
    root = args.out_root if args.out_root.is_absolute() else REPO / args.out_root
    out = root / "sweep"
    env = {"date": time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime()), "cpus": os.cpu_count(), "load": os.getloadavg()[0]}
    if not args.render_only:
        run_sweep(sweep_command(scenarios, seeds, args, out))
    results: dict[int, dict[str, tuple[list[str], dict]]] = {}
    made = []
    for seed in seeds:
        results[seed] = {}
        for scen in scenarios:
            res = cell_result(out, scen, seed)
            if res.get("status") != "completed":
                raise SystemExit(f"{scen} seed {seed}: status {res.get('status')!r}: {res.get('error')}")
            results[seed][scen] = (command(scen, seed, args.duration, args.samples, args.checkpoint), res["metrics"])
            made.append(res.get("finished", ""))
    shown = [a for a in (sys.argv[3:] if argv is None else argv) if a != "--render-only"]
    tool_cmd = "OMP_NUM_THREADS=1 " + shlex.join(["sfem-sumo", "tables", "closed-loop", *shown])
    if args.render_only:  # the numbers come from the runs already in the folder: say when they were made
        made = sorted(m for m in made if m)
        env["date"] = (f"runs made {made[0]} .. {made[-1]}, " if made else "") + f"re-rendered {env['date']} with --render-only"
        env["load"] = float("nan")
    section = render(results, args, tool_cmd, env)
    write_section(args.doc, section)
    print(f"wrote the closed-loop section of {args.doc}")
    if args.json:
        slim = {str(seed): {scen: {"command": shlex.join(cmd), **doc} for scen, (cmd, doc) in runs.items()}
                for seed, runs in results.items()}
        args.json.write_text(json.dumps(slim, indent=1))
    return 0
