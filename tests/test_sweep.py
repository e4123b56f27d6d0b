"""``sfem-sumo sweep``: statistics by hand, the aggregate, the page, and real sweeps (local, Ray)."""

from __future__ import annotations

import json
import math
import shutil
from pathlib import Path

import pytest

from sfem_sumo.errors import UserError
from sfem_sumo.execution import EngineConfig
from sfem_sumo.report.sweep_page import render_sweep
from sfem_sumo.sweep import (
    ALL_SCENARIOS,
    SweepConfig,
    aggregate,
    auc_values,
    interval,
    run_sweep,
    t_quantile,
    with_execution,
)

REPO = Path(__file__).resolve().parents[1]
SCEN = REPO / "sumo_scenarios"


# ------------------------------------------------------------------ statistics by hand


def test_interval_by_hand():
    s = interval([1.0, 2.0, 3.0])  # mean 2, sd 1, half = 4.303 / sqrt(3)
    assert s["n"] == 3 and s["mean"] == 2.0 and s["sd"] == 1.0
    assert s["lo"] == pytest.approx(2.0 - 4.303 / math.sqrt(3), abs=1e-12)
    assert s["hi"] == pytest.approx(2.0 + 4.303 / math.sqrt(3), abs=1e-12)
    one = interval([5.0, None, float("nan")])
    assert one == {"n": 1, "mean": 5.0, "sd": None, "lo": None, "hi": None}
    assert interval([])["mean"] is None


def test_t_quantiles():
    assert t_quantile(1) == 12.706 and t_quantile(4) == 2.776 and t_quantile(30) == 2.042
    assert t_quantile(60) == pytest.approx(2.0003, abs=1e-3)  # table value 2.000
    assert t_quantile(1000) == pytest.approx(1.9623, abs=1e-3)
    assert math.isnan(t_quantile(0))


def test_auc_values_flatten_nested_blocks():
    conflicts = {"ttc_auc": 0.8, "pet": {"roc_auc": 0.7, "n": 3}, "flag_auc": True, "note": "x", "auc": 1.0}
    assert auc_values(conflicts) == {"ttc_auc": 0.8, "pet.roc_auc": 0.7}
    assert auc_values(None) == {}


def _metrics(n_ped, ade_ped, n_car, ade_car, cv_scale=1.0, rtf=100.0, conflicts=None):
    """A metrics.json-like block: two classes, overall = scored-weighted mean."""
    n = n_ped + n_car
    overall = (n_ped * ade_ped + n_car * ade_car) / n

    def block(k):
        return {"n": n, "ADE": overall * k, "FDE": 2 * overall * k, "mADE": overall / 2, "mFDE": overall}

    def cls(nn, a, k):
        return {"n": nn, "ADE": a * k, "FDE": 2 * a * k, "mADE": a / 2, "mFDE": a}

    doc = {
        "status": "completed", "overall": block(1.0),
        "per_class": {"Car": cls(n_car, ade_car, 1.0), "Pedestrian": cls(n_ped, ade_ped, 1.0)},
        "baseline_cv": {"overall": block(cv_scale),
                        "per_class": {"Car": cls(n_car, ade_car, cv_scale), "Pedestrian": cls(n_ped, ade_ped, cv_scale)}},
        "per_horizon": {"overall": [0.1, 0.2]}, "real_time_factor": rtf, "wall_seconds": 3.0, "duration": 300.0,
    }
    if conflicts is not None:
        doc["conflicts"] = conflicts
    return doc


def _result(scenario, seed, metrics, status="completed", error=None):
    spec = {"key": f"{scenario}__ck__seed{seed}", "scenario": scenario, "checkpoint": "ck", "seed": seed}
    return {"spec": spec, "status": status, "error": error, "attempts": 1, "metrics": metrics,
            "run_dir": f"runs/{spec['key']}"}


def test_aggregate_by_hand():
    results = [
        _result("b_scen", 0, _metrics(1, 1.0, 1, 3.0, cv_scale=2.0, conflicts={"ttc_auc": 0.6})),  # overall 2
        _result("b_scen", 1, _metrics(1, 2.0, 1, 4.0, cv_scale=2.0, conflicts={"ttc_auc": 0.8})),  # overall 3
        _result("a_scen", 0, _metrics(3, 1.0, 1, 5.0, rtf=50.0)),  # overall 2
        _result("a_scen", 1, None, status="failed", error="boom"),
    ]
    s = aggregate(results)
    assert s["n_cells"] == 4 and s["n_completed"] == 3
    assert [c["key"] for c in s["failed"]] == ["a_scen__ck__seed1"]
    assert [(g["scenario"], g["seeds"]) for g in s["groups"]] == [("a_scen", [0]), ("b_scen", [0, 1]), (ALL_SCENARIOS, [0])]
    b = s["groups"][1]
    assert [r["row"] for r in b["rows"]] == ["overall", "Pedestrian", "Car"]  # overall, then class order
    ov = b["rows"][0]
    assert ov["scored"] == 4 and ov["seeds"] == 2
    assert ov["ADE"]["mean"] == 2.5 and ov["cv_ADE"]["mean"] == 5.0 and ov["rel_ADE"] == -0.5
    half = 12.706 * math.sqrt(0.5) / math.sqrt(2)  # sd of (2, 3) = sqrt(0.5)
    assert ov["ADE"]["lo"] == pytest.approx(2.5 - half) and ov["ADE"]["hi"] == pytest.approx(2.5 + half)
    assert b["conflicts"]["ttc_auc"]["mean"] == pytest.approx(0.7)
    assert s["groups"][0]["conflicts"] == {}
    # pooled seed 0: a_scen (n 4, ADE 2) and b_scen (n 2, ADE 2): 2; pedestrians (3 x 1 + 1 x 1) / 4
    pooled = s["groups"][2]
    assert pooled["rows"][0]["ADE"]["mean"] == pytest.approx(2.0)
    assert pooled["rows"][1]["ADE"]["mean"] == pytest.approx(1.0)
    assert pooled["rows"][2]["ADE"]["mean"] == pytest.approx((1 * 5.0 + 1 * 3.0) / 2)
    assert pooled["real_time_factor"]["mean"] == pytest.approx(600.0 / 6.0)


def test_page_escapes_names_and_errors():
    results = [
        _result("<b>scen</b>", 0, _metrics(1, 1.0, 1, 3.0, conflicts={"<i>_auc": 0.5})),
        _result("x", 0, None, status="failed", error="<script>alert(1)</script>"),
    ]
    page = render_sweep(aggregate(results))
    assert "<script>" not in page and "&lt;script&gt;alert(1)&lt;/script&gt;" in page
    assert "<b>scen</b>" not in page and "&lt;b&gt;scen&lt;/b&gt;" in page
    assert "&lt;i&gt;_auc" in page and 'id="conflicts"' in page


def test_page_says_when_there_are_no_conflict_scores():
    page = render_sweep(aggregate([_result("s", 0, _metrics(1, 1.0, 1, 2.0))]))
    assert 'no "conflicts" block' in page.replace("&quot;", '"')


# ------------------------------------------------------------------ real sweeps


def _config(out: Path, scenarios, seeds, duration=20.0, **kw) -> SweepConfig:
    return SweepConfig(
        scenarios=tuple(str(s) for s in scenarios), seeds=tuple(seeds), out=str(out),
        checkpoints=(str(REPO / "model" / "sfem_gcn_sumo.pt"),), duration=duration, samples=kw.pop("samples", 4),
        execution=kw.pop("execution", EngineConfig(jobs=2)), progress=False, **kw,
    )


SCORED_KEYS = ("overall", "per_class", "baseline_cv", "per_horizon", "counts", "duration")


def _scores(out: Path) -> dict:
    """The cells' numbers that must not depend on the engine (not timings)."""
    res = {}
    for path in sorted((out / "results").glob("*.json")):
        doc = json.loads(path.read_text())
        assert doc["status"] == "completed", doc["error"]
        res[path.stem] = {k: doc["metrics"][k] for k in SCORED_KEYS}
    return res


@pytest.fixture(scope="module")
def local_sweep(tmp_path_factory):
    """2 bundled scenarios x 2 seeds, 20 s each, local pool of 2 workers."""
    out = tmp_path_factory.mktemp("sweep") / "local"
    cfg = _config(out, [SCEN / "crossroads/crossroads.sumocfg", SCEN / "bus_corridor/bus_corridor.sumocfg"], [0, 1])
    summary = run_sweep(cfg)
    return cfg, out, summary


@pytest.mark.slow
@pytest.mark.sumo
def test_local_sweep_writes_the_aggregate(local_sweep):
    _cfg, out, summary = local_sweep
    assert summary["n_completed"] == 4 and summary["failed"] == []
    for name in ("report.html", "sweep.json", "sweep.csv", "cells.csv"):
        assert (out / name).is_file()
    assert [g["scenario"] for g in summary["groups"]] == ["bus_corridor", "crossroads", ALL_SCENARIOS]
    csv_lines = (out / "sweep.csv").read_text().splitlines()
    assert csv_lines[0].startswith("checkpoint,scenario,row,seeds,scored,ADE_mean,ADE_lo,ADE_hi")
    assert len(csv_lines) == 1 + sum(len(g["rows"]) for g in summary["groups"])
    for key in ("crossroads__sfem_gcn_sumo__seed0", "bus_corridor__sfem_gcn_sumo__seed1"):
        run = out / "runs" / key
        assert json.loads((run / "metrics.json").read_text())["status"] == "completed"
        assert (run / "report.html").is_file() and (run / "inputs" / "sfem_gcn_sumo.pt").is_file()
    page = (out / "report.html").read_text()
    assert "runs/crossroads__sfem_gcn_sumo__seed0/report.html" in page


@pytest.mark.slow
@pytest.mark.sumo
def test_a_cell_equals_sfem_sumo_run(local_sweep, tmp_path):
    from sfem_sumo.cli import main

    _cfg, out, _ = local_sweep
    assert main(["run", str(SCEN / "crossroads/crossroads.sumocfg"), "--duration", "20", "--seed", "1",
                 "--samples", "4", "--out", str(tmp_path / "r"), "--quiet"]) == 0
    alone = json.loads((tmp_path / "r" / "metrics.json").read_text())
    cell = _scores(out)["crossroads__sfem_gcn_sumo__seed1"]
    assert {k: alone[k] for k in SCORED_KEYS} == cell


@pytest.mark.slow
@pytest.mark.sumo
def test_resume_skips_finished_cells_and_refuses_other_settings(local_sweep):
    cfg, out, _ = local_sweep
    before = {p.name: p.read_text() for p in (out / "results").glob("*.json")}
    run_sweep(cfg)  # nothing to do: every cell is finished
    assert {p.name: p.read_text() for p in (out / "results").glob("*.json")} == before
    with pytest.raises(UserError, match="other settings"):
        run_sweep(_config(out, cfg.scenarios, cfg.seeds, samples=5))


@pytest.mark.slow
@pytest.mark.sumo
def test_ray_sweep_numbers_equal_the_local_engine(local_sweep, tmp_path):
    pytest.importorskip("ray", reason="the ray extra is not installed (pip install 'sfem-sumo[ray]')")
    cfg, out, _ = local_sweep
    ray_out = tmp_path / "ray"
    summary = run_sweep(with_execution(_config(ray_out, cfg.scenarios, cfg.seeds), EngineConfig("ray", jobs=2)))
    assert summary["n_completed"] == 4
    assert _scores(ray_out) == _scores(out)
    assert {json.loads(p.read_text())["engine"] for p in (ray_out / "results").glob("*.json")} == {"ray"}


@pytest.mark.slow
@pytest.mark.sumo
def test_failed_cell_is_recorded_retried_once_and_reported(tmp_path, capsys):
    from sfem_sumo.cli import main

    broken = tmp_path / "broken"
    shutil.copytree(SCEN / "crossroads", broken)
    rou = broken / "crossroads.rou.xml"
    rou.write_text('<routes><vehicle id="v" depart="0"><route edges="no_such_edge"/></vehicle></routes>')
    out = tmp_path / "out"
    rc = main(["sweep", str(broken / "crossroads.sumocfg"), "--seeds", "3:4", "--duration", "4",
               "--samples", "2", "--out", str(out), "--no-progress"])
    assert rc == 1
    res = json.loads((out / "results" / "crossroads__sfem_gcn_sumo__seed3.json").read_text())
    assert res["status"] == "failed" and res["attempts"] == 2 and "no_such_edge" in res["error"]
    assert "no_such_edge" in capsys.readouterr().err
    assert "no_such_edge" in (out / "report.html").read_text()


def test_bad_options_are_user_errors(tmp_path):
    from sfem_sumo.cli import main

    cfg = str(SCEN / "crossroads/crossroads.sumocfg")
    assert main(["sweep", cfg, "--seeds", "2:1", "--out", str(tmp_path)]) == 2
    assert main(["sweep", cfg, "--seeds", "0:1", "--out", str(tmp_path), "--checkpoint", str(tmp_path / "no.pt")]) == 2
    assert main(["sweep", cfg, cfg, "--seeds", "0:1", "--out", str(tmp_path)]) == 2
    assert main(["sweep", str(tmp_path / "none.sumocfg"), "--seeds", "0:1", "--out", str(tmp_path)]) == 2
    assert main(["sweep", cfg, "--seeds", "0:1", "--out", str(tmp_path), "--address", "auto"]) == 2
