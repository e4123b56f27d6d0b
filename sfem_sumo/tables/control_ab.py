"""Control policies side by side over seeds: A/B rows (severe VRU conflicts, travel time) per policy.

Runs (or reuses, when its ``metrics.json`` says completed) one control-off run per seed and one
control-on run per policy and seed, each a plain ``sfem-sumo run``, then prints one markdown row
per policy: severe vehicle-pedestrian + vehicle-cyclist conflicts off -> on summed over the seeds,
and travel time over the control-off run's trips (unfinished control-on trips at their time so
far; ``compare_ab``'s ``travel_time_with_unfinished``), per seed and pooled::

    sfem-sumo tables control-ab sumo_scenarios/crossroads/crossroads.sumocfg --seeds 1,2,3 \\
        --careless 0.5 --out-root runs/control_sweep \\
        --policy "stop=--control stop --control-approach-only" \\
        --policy "slow=--control slow"

``--run-args`` adds options to every run, control off and on (e.g. ``"--duration 600 --cv-noise 0.1,0.1"``).
"""

from __future__ import annotations

import argparse
import json
import os
import shlex
import subprocess
import sys
from pathlib import Path

from sfem_sumo.safety.cli import compare_ab

VRU_SEVERE = ("vehicle-pedestrian severe", "vehicle-cyclist severe")


def _done(folder: Path) -> bool:
    try:
        return json.loads((folder / "metrics.json").read_text()).get("status") == "completed"
    except (OSError, ValueError):
        return False


def _run(cfg: str, out: Path, seed: int, careless: float, extra: list[str]) -> None:
    if _done(out):
        return
    cmd = [sys.executable, "-c", "import sys; from sfem_sumo.cli import main; sys.exit(main())", "run", cfg, "--out", str(out), "--careless", str(careless),
           "--seed", str(seed), "--quiet", "--ssm", *extra]
    print("$", shlex.join(cmd), file=sys.stderr, flush=True)
    out.parent.mkdir(parents=True, exist_ok=True)
    with open(out.parent / f"{out.name}.log", "w") as log:  # SUMO's warnings, one file per run
        subprocess.run(cmd, check=True, env=os.environ | {"OMP_NUM_THREADS": "1"}, stdout=log, stderr=subprocess.STDOUT)


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="sfem-sumo tables control-ab", description=__doc__.splitlines()[0])
    p.add_argument("config")
    p.add_argument("--seeds", default="1,2,3")
    p.add_argument("--careless", type=float, default=0.5)
    p.add_argument("--out-root", type=Path, default=Path("runs/control_sweep"))
    p.add_argument("--policy", action="append", default=[], metavar="NAME=OPTIONS",
                   help="a control-on variant: a name and its run options")
    p.add_argument("--run-args", default="", metavar="OPTIONS", help="options for every run (control off and on)")
    a = p.parse_args(argv)
    common = shlex.split(a.run_args)
    seeds = [int(s) for s in a.seeds.split(",")]
    policies = [tuple(spec.split("=", 1)) for spec in a.policy]
    print("| policy | options | severe VRU conflicts off -> on | change | travel time change per seed | pooled | unfinished trips |")
    print("|---|---|---|---|---|---|---|")
    for name, options in policies:
        sev_off = sev_on = 0
        tt, off_sum, on_sum, unfinished = [], 0.0, 0.0, 0
        for seed in seeds:
            off = a.out_root / f"off_s{seed}"
            on = a.out_root / f"{name}_s{seed}"
            _run(a.config, off, seed, a.careless, common)
            _run(a.config, on, seed, a.careless, common + shlex.split(options))
            t = compare_ab(off, on)
            sev_off += sum(t["rows"][r]["off"] or 0 for r in VRU_SEVERE)
            sev_on += sum(t["rows"][r]["on"] or 0 for r in VRU_SEVERE)
            b = t["travel_time_with_unfinished"].get("all", {})
            tt.append(b.get("change"))
            off_sum += b.get("off_s", 0.0) * b.get("trips", 0)
            on_sum += b.get("on_s", 0.0) * b.get("trips", 0)
            unfinished += b.get("unfinished_on", 0)
        change = (sev_on - sev_off) / sev_off if sev_off else float("nan")
        per_seed = " / ".join("n/a" if c is None else f"{c:+.1%}" for c in tt)
        pooled = (on_sum - off_sum) / off_sum if off_sum else float("nan")
        print(f"| {name} | `{options}` | {sev_off} -> {sev_on} | {change:+.0%} | {per_seed} | {pooled:+.1%} | {unfinished} |")
    return 0
