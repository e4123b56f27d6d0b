"""The README's and the docs' headline numbers equal the JSON they come from (docs/data/), and the
generated sections are their JSON rendered. A number edited by hand, or a JSON remeasured without
the docs, fails here."""

from __future__ import annotations

import json
import re

import pytest

from conftest import REPO

from sfem_sumo.tables import cross_domain
from sfem_sumo.tables import road as road_tables
from sfem_sumo.tables.paper import PAPER_MAIN

DATA = REPO / "docs" / "data"


def _text(path) -> str:
    return " ".join(path.read_text(encoding="utf-8").split())  # line breaks as spaces


def _mean(block: dict, key: str) -> float:
    v = block[key]
    return v["mean"] if isinstance(v, dict) else v


def test_readme_sdd_product_numbers_are_the_evaluate_json():
    doc = json.loads((DATA / "sdd_test.json").read_text())
    assert doc["checkpoint"] == "model/sfem_gcn_sdd.pt" and doc["sampling"] == "calibrated" and doc["seeds"] == 5
    o, cv4 = doc["overall"], doc["constant_velocity"]["last_4"]["overall"]
    readme = _text(REPO / "README.md")
    m = {k: _mean(o, k) for k in ("mADE", "mFDE", "aADE", "aFDE", "ES", "ADE", "FDE")}
    assert (f"mADE {m['mADE']:.2f} / mFDE {m['mFDE']:.2f} / aADE {m['aADE']:.2f} / aFDE {m['aFDE']:.2f}, "
            f"energy score {m['ES']:.2f}") in readme
    gain_ade, gain_fde = (1 - m["ADE"] / cv4["ADE"]) * 100, (1 - m["FDE"] / cv4["FDE"]) * 100
    assert (f"the mean path is {gain_ade:.0f} % / {gain_fde:.0f} % ahead of deterministic CV (ADE / FDE "
            f"{m['ADE']:.2f} / {m['FDE']:.2f} against {cv4['ADE']:.2f} / {cv4['FDE']:.2f})") in readme
    row = _text(REPO / "docs" / "results.md")
    cells = " | ".join(f"**{o[k]['mean']:.2f} ± {o[k]['std']:.2f}**" if k in ("mADE", "mFDE", "ES") else
                       f"{o[k]['mean']:.2f} ± {o[k]['std']:.2f}" for k in ("mADE", "mFDE", "aADE", "aFDE", "ES"))
    assert f"| **`sfem_gcn_sdd.pt`, `calibrated` (the product default)** | {cells} | **{m['ADE']:.2f}** | **{m['FDE']:.2f}** |" in row


def test_readme_paper_protocol_numbers_are_the_paper_tables_json():
    store = json.loads((DATA / "paper_tables.json").read_text())
    o = store["models"]["sfem"]["summary"]["overall"]
    noisy = store["kinematic"]["models"]["cv_noise"]["summary"]["overall"]
    paper = PAPER_MAIN["sfem"]
    readme = _text(REPO / "README.md")
    assert (f"mADE {_mean(o, 'mADE'):.2f} / mFDE {_mean(o, 'mFDE'):.2f} / aADE {_mean(o, 'aADE'):.2f} / "
            f"aFDE {_mean(o, 'aFDE'):.2f} against the paper's {paper[0]:.2f} / {paper[1]:.2f} / {paper[2]:.2f} / "
            f"{paper[3]:.2f}") in readme
    assert f"CV scores mADE {_mean(noisy, 'mADE'):.2f} / mFDE {_mean(noisy, 'mFDE'):.2f}" in readme
    assert store["models"]["sfem"]["checkpoint"] in readme  # the model those numbers are of


def test_the_cross_domain_section_is_its_json_rendered():
    results = json.loads((DATA / "cross_domain.json").read_text())
    doc = (REPO / "docs" / "results.md").read_text(encoding="utf-8")
    section = re.search(re.escape(cross_domain.BEGIN) + "\n(.*?)\n" + re.escape(cross_domain.END), doc, flags=re.S)
    assert section, "no cross-domain section in docs/results.md"
    made_by = re.search(r"--seeds (\d+) .*?K = (\d+);", section.group(1))
    assert section.group(1) == cross_domain.render(results, int(made_by.group(1)), int(made_by.group(2)))


def test_the_cross_domain_statement_is_computed():
    """A hand case: the words and percentages follow the numbers."""
    def entry(model_ade, cv_ade, per_class):
        return {"meters_per_unit": 1.0, "horizon_s": 4.8,
                "model": {"overall": {"ADE": {"mean": model_ade}},
                          "per_class": {k: {"ADE": {"mean": a}} for k, (a, _) in per_class.items()}},
                "cv": {"overall": {"ADE": cv_ade}, "per_class": {k: {"ADE": c} for k, (_, c) in per_class.items()}}}

    text = cross_domain.statement({
        "A-trained | A test": entry(0.5, 1.0, {"Pedestrian": (0.2, 0.4), "Car": (1.0, 1.005)}),
        "B-trained | A test": entry(1.2, 1.0, {"Pedestrian": (0.5, 0.4)}),
    })
    assert "A test: the A-trained model is 50 % ahead of CV (ADE 0.50 vs 1.00 m at 4.8 s); ahead for Pedestrian (0.20 vs 0.40 m); level for Car (1.00 vs 1.00 m)." in text
    assert "A test: the B-trained model is 20 % behind CV (ADE 1.20 vs 1.00 m at 4.8 s); behind for Pedestrian (0.50 vs 0.40 m)." in text
    assert text.endswith("Relative to CV, on A test the A-trained model does better.")


def _pooled(groups: list[dict], scenario: str = "all scenarios") -> tuple[dict, dict]:
    g = next(g for g in groups if g["scenario"] == scenario)
    rows = {r["row"]: r for r in g["rows"]}
    overall = rows.get("overall") or rows.get("Overall")
    return g["baselines_pooled"], overall


def test_readme_sumo_closed_loop_numbers_are_the_sweep_json():
    """README's SUMO line: the road head's sweep and the sweep of the checkpoint without it
    (docs/data/closed_loop_road.json, both `sfem-sumo sweep`'s groups as written)."""
    doc = json.loads((DATA / "closed_loop_road.json").read_text())
    road, before = doc["road"]["groups"], doc["before"]["groups"]
    base, overall = _pooled(road)
    _, overall_before = _pooled(before)
    m, cv, lane = base["model"], base["cv"], base["lane_cv"]
    gain_ade, gain_fde = (1 - m["ADE"] / cv["ADE"]) * 100, (1 - m["FDE"] / cv["FDE"]) * 100
    gain_lane = (1 - m["ADE"] / lane["ADE"]) * 100
    made = (1 - _mean(overall, "mADE") / _mean(overall_before, "mADE")) * 100
    readme = _text(REPO / "README.md")
    assert (f"**{gain_ade:.0f} % ahead of CV on ADE and {gain_fde:.0f} % on FDE** ({m['ADE']:.2f} vs "
            f"{cv['ADE']:.2f} m over 4.8 s), {gain_lane:.0f} % ahead of lane-following CV") in readme
    assert f"best-of-20 mADE {made:.0f} % below the checkpoint without the road head" in readme
    behind = road_tables.behind_cv(doc["road"])
    if behind:
        listed = " and ".join(f"{c['class'].lower()} {c['kind']} ({c['ADE']['model']:.2f} vs {c['ADE']['cv']:.2f} m)"
                              for c in behind)
        assert f"{listed} stay behind CV" in readme
    else:
        assert "no class × motion-kind cell with 1,000 predictions or more is behind CV" in readme

def test_road_doc_tables_are_the_sweep_json_rendered():
    """docs/road.md's two closed-loop tables, and the model card's scenario table, are `sfem-sumo
    tables road --json docs/data/closed_loop_road.json`, line for line."""
    doc = json.loads((DATA / "closed_loop_road.json").read_text())
    text = (REPO / "docs" / "road.md").read_text(encoding="utf-8")
    lines = road_tables.scenario_table(doc["road"], doc["before"]) + road_tables.cell_table(doc["road"], doc["before"])
    missing = [line for line in lines if line not in text.splitlines()]
    assert not missing, missing
    card = (REPO / "model" / "sfem_gcn_sumo.md").read_text(encoding="utf-8").splitlines()
    assert all(line in card for line in road_tables.scenario_table(doc["road"], doc["before"]))


def test_road_doc_conflict_table_is_its_json_rendered():
    """docs/road.md's conflict-warning table is `sfem-sumo tables road --conflicts
    docs/data/bologna_conflicts_road.json`, and what it says of vehicle-pedestrian recall holds."""
    doc = json.loads((DATA / "bologna_conflicts_road.json").read_text())
    text = (REPO / "docs" / "road.md").read_text(encoding="utf-8").splitlines()
    lines = road_tables.conflict_table(doc)
    assert all(line in text for line in lines), [line for line in lines if line not in text]
    vp = [s["model_vs_cv_per_kind"]["vehicle-pedestrian"] for s in doc["seeds"].values()]
    assert all(b["model_at_equal_false_alarms"]["recall"] >= b["reference_recall"] for b in vp)


def test_conflict_blocks_are_collected_per_seed_from_run_folders(tmp_path):
    """`tables road --conflicts FILE --runs DIR...` keeps each completed run's conflict block under
    its SUMO seed, in seed order, and refuses a run without conflict scoring."""
    doc = json.loads((DATA / "bologna_conflicts_road.json").read_text())
    runs = []
    for seed in reversed(list(doc["seeds"])):  # given out of order
        run = tmp_path / f"run{seed}"
        run.mkdir()
        (run / "config.json").write_text(json.dumps({"seed": int(seed)}))
        (run / "metrics.json").write_text(json.dumps({"status": "completed", "conflicts": {**doc["seeds"][seed], "events": {}}}))
        runs.append(run)
    collected = road_tables.collect_conflicts(runs)
    assert list(collected) == sorted(doc["seeds"], key=int) and collected == doc["seeds"]
    (runs[0] / "metrics.json").write_text(json.dumps({"status": "completed", "conflicts": {}}))
    with pytest.raises(SystemExit, match="conflict scoring"):
        road_tables.collect_conflicts(runs)
