"""Measure a shipped checkpoint on its model card's small slice and print the card's check block.

A model card (``model/*.md``) ends with a "Slice check" section: a small, fixed piece of data
(one SDD test video read in place from ``../shared``, or a short SUMO run generated on the spot),
the ``sfem-sumo evaluate`` options, and the numbers measured on it, in a machine-readable comment
``<!-- slice-check {...} -->``. ``tests/test_model_cards.py`` recomputes them from the shipped
checkpoint, so a card can never drift from its checkpoint.

Usage:
    sfem-sumo tables card-slice model/sfem_gcn_sdd.pt --sdd-file test/stan_little_0.txt
    sfem-sumo tables card-slice model/sfem_gcn_sumo.pt \
        --sumo sumo_scenarios/crossroads/crossroads.sumocfg --seed 9 --duration 90 \
        --args=--scene-radius=20 --args=--max-scene=1000
"""

from __future__ import annotations

import argparse
import json
import re
import subprocess
import sys
import tempfile
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]  # the checkout: a maintainer command, run from it
SHARED = REPO.parent / "shared"
#: metrics a check block records (overall and per class present in the slice)
KEYS = ("mADE", "mFDE", "aADE", "aFDE", "ADE", "FDE")
BLOCK = re.compile(r"<!-- slice-check (\{.*?\}) -->", re.S)


def slice_data(spec: dict, work: Path, shared: Path = SHARED) -> Path:
    """A folder holding the check's data: a symlink to an SDD file, or a generated SUMO seed."""
    data = work / "data"
    data.mkdir(parents=True, exist_ok=True)
    if "sdd_file" in spec:
        src = shared / "sdd" / spec["sdd_file"]
        (data / src.name).symlink_to(src.resolve())
        return data
    g = spec["generate"]
    cmd = [sys.executable, "-m", "sfem_sumo.cli", "generate", str(REPO / g["scenario"]), "--seeds", str(g["seed"]),
           "--duration", str(g["duration"]), "--out", str(data), "--no-progress"]
    subprocess.run(cmd, check=True, cwd=REPO, capture_output=True)
    return data


def measure(checkpoint: Path, spec: dict, shared: Path = SHARED) -> dict:
    """``sfem-sumo evaluate`` on the check's slice: {"overall": {key: value}, "per_class": {...}}."""
    with tempfile.TemporaryDirectory() as tmp:
        work = Path(tmp)
        data = slice_data(spec, work, shared)
        out = work / "metrics.json"
        cmd = [sys.executable, "-m", "sfem_sumo.cli", "evaluate", "--checkpoint", str(checkpoint), "--data", str(data),
               "--seeds", "1", "--json", str(out), "--cache-dir", str(work / "cache"), *spec.get("args", [])]
        subprocess.run(cmd, check=True, cwd=REPO, capture_output=True)
        doc = json.loads(out.read_text())
    def pick(block: dict) -> dict:
        return {k: round(float(block[k]["mean"]), 4) for k in KEYS}

    return {
        "overall": pick(doc["overall"]),
        "per_class": {name: pick(b) for name, b in sorted(doc["per_class"].items())},
        "sampling": doc.get("sampling"),
        "agents": int(doc["n_agents"]),
    }


def read_block(card: Path) -> dict:
    """The card's check block (``ValueError`` if it has none)."""
    m = BLOCK.search(card.read_text())
    if m is None:
        raise ValueError(f"{card} has no <!-- slice-check {{...}} --> block")
    return json.loads(m.group(1))


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="sfem-sumo tables card-slice", description=__doc__.splitlines()[0])
    ap.add_argument("checkpoint", type=Path)
    ap.add_argument("--sdd-file", help="an SDD file under ../shared/sdd, e.g. test/stan_little_0.txt")
    ap.add_argument("--sumo", help="a bundled scenario to generate the slice from")
    ap.add_argument("--seed", type=int, default=9)
    ap.add_argument("--duration", type=float, default=90)
    ap.add_argument("--args", action="append", default=[], help="extra 'sfem-sumo evaluate' options")
    a = ap.parse_args(argv)
    if a.sdd_file:
        spec = {"sdd_file": a.sdd_file}
    else:
        spec = {"generate": {"scenario": a.sumo, "seed": a.seed, "duration": a.duration}}
    spec["args"] = a.args
    spec["expect"] = measure(a.checkpoint, spec)
    print(f"<!-- slice-check {json.dumps(spec)} -->")
    print("\n| slice | agents | mADE | mFDE | aADE | aFDE | ADE | FDE |\n|---|---|---|---|---|---|---|---|")
    e = spec["expect"]
    print(f"| overall | {e['agents']:,} | " + " | ".join(f"{e['overall'][k]:.2f}" for k in KEYS) + " |")
    return 0
