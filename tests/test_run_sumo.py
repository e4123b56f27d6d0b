"""``sfem-sumo run`` end to end in SUMO (short runs), and its one-line errors."""

from __future__ import annotations

import json

import numpy as np
import pandas as pd
import pytest

from sfem_sumo.cli import main

try:
    from conftest_sumo import build_net, write_cfg
except ImportError:  # tests/ as a package
    from tests.conftest_sumo import build_net, write_cfg

pytestmark = pytest.mark.sumo

CROSSROADS = "sumo_scenarios/crossroads/crossroads.sumocfg"

TELEPORT_ROUTES = """<routes>
    <vType id="car" vClass="passenger"/>
    <vehicle id="block" type="car" depart="2" departPos="80"><route edges="ab bc"/>
        <stop lane="ab_1" endPos="100" duration="60"/></vehicle>
    <vehicle id="follow" type="car" depart="6"><route edges="ab bc"/></vehicle>
    <vehicle id="late" type="car" depart="20"><route edges="ab bc"/></vehicle>
</routes>"""


@pytest.fixture(scope="module")
def checkpoint(random_sumo_checkpoint):
    return random_sumo_checkpoint


@pytest.fixture(scope="module")
def repo_cwd():
    from pathlib import Path

    return Path(__file__).resolve().parents[1]


def test_run_end_to_end_writes_all_outputs(tmp_path, checkpoint, repo_cwd, monkeypatch):
    monkeypatch.chdir(repo_cwd)
    out = tmp_path / "run"
    rc = main(["run", CROSSROADS, "--checkpoint", str(checkpoint), "--out", str(out), "--duration", "30",
               "--samples", "4", "--quiet"])
    assert rc == 0
    for name in ("predictions.parquet", "tracks.parquet", "metrics.json", "config.json", "run.log"):
        assert (out / name).is_file(), name
    m = json.loads((out / "metrics.json").read_text())
    assert m["status"] == "completed" and m["scenario"] == "crossroads"
    assert m["duration"] == pytest.approx(30.0) and len(m["ticks"]) == 75
    assert m["units"] == "m" and m["units_note"] and m["samples"] == 4 and m["sumo_version"]
    c = m["counts"]
    assert c["predictions_made"] == c["scored"] + c["unscored"] and c["scored"] > 50
    for block in (m, m["baseline_cv"]):
        assert set(block) >= {"overall", "per_class", "per_horizon"}
        assert len(block["per_horizon"]["overall"]) == 12
        assert block["overall"]["n"] == c["scored"]
    assert m["overall"]["mADE"] <= m["overall"]["aADE"]
    assert m["real_time_factor"] > 0 and m["latency_ms"]["p50"] > 0
    preds = pd.read_parquet(out / "predictions.parquet")
    assert len(preds) == 12 * c["predictions_made"]
    scored = preds.dropna(subset=["true_x"])
    assert len(scored) == 12 * c["scored"]
    assert scored["step"].between(1, 12).all() and np.isfinite(scored[["pred_x", "pred_y", "cv_x", "cv_y"]]).all().all()
    tracks = pd.read_parquet(out / "tracks.parquet")
    assert tracks["time"].max() == pytest.approx(30.0) and set(tracks["class"]) <= {
        "Pedestrian", "Biker", "Car", "Bus", "Skater", "Cart"}
    assert json.loads((out / "config.json").read_text())["duration"] == 30.0
    # an existing non-empty --out is refused (before SUMO starts)
    assert main(["run", CROSSROADS, "--checkpoint", str(checkpoint), "--out", str(out), "--quiet"]) == 2


def test_run_with_teleports_and_empty_ticks(tmp_path, checkpoint):
    build_net(tmp_path)
    cfg = write_cfg(tmp_path, routes=TELEPORT_ROUTES, step_length=0.2, name="tele", additional=None,
                    processing='<time-to-teleport value="4"/>')
    out = tmp_path / "run"
    assert main(["run", str(cfg), "--checkpoint", str(checkpoint), "--out", str(out), "--duration", "40",
                 "--samples", "2", "--quiet", "--region=-10,-50,500,50"]) == 0
    m = json.loads((out / "metrics.json").read_text())
    assert m["status"] == "completed" and m["teleports"] >= 1
    n = [t["n_agents"] for t in m["ticks"]]
    assert n[0] == 0 and 1 in n
    assert m["counts"]["predicted"] == 4  # block, follow (before and after its teleport), late
    assert m["counts"]["unscored"] > m["counts"]["unscored_at_end"]  # the teleport cut a future


def _error_line(capsys):
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "Traceback" not in err[0] and err[0].startswith("sfem-sumo: error:"), err
    return err[0]


def test_bad_inputs_give_one_line_errors(tmp_path, checkpoint, capsys):
    out = str(tmp_path / "o")
    assert main(["run", str(tmp_path / "missing.sumocfg"), "--checkpoint", str(checkpoint), "--out", out]) == 2
    assert "no such SUMO config" in _error_line(capsys)
    bad = tmp_path / "bad.sumocfg"
    bad.write_text("<configuration><input>")
    assert main(["run", str(bad), "--checkpoint", str(checkpoint), "--out", out]) == 2
    assert "malformed XML" in _error_line(capsys)
    fake = tmp_path / "fake.pt"
    fake.write_bytes(b"not a checkpoint")
    assert main(["run", CROSSROADS_ABS, "--checkpoint", str(fake), "--out", out]) == 2
    assert "checkpoint" in _error_line(capsys)
    assert main(["run", CROSSROADS_ABS, "--checkpoint", str(tmp_path / "none.pt"), "--out", out]) == 2
    assert "not found" in _error_line(capsys)
    assert main(["run", CROSSROADS_ABS, "--checkpoint", str(checkpoint), "--region", "1,2", "--out", out]) == 2
    assert "--region" in _error_line(capsys)
    with pytest.raises(SystemExit) as exc:
        main(["run", CROSSROADS_ABS, "--no-such-option"])
    assert exc.value.code == 2
    assert "unrecognized arguments" in _error_line(capsys)
    assert not (tmp_path / "o").exists()  # nothing written for bad input


def test_sumo_error_at_start_is_one_line(tmp_path, checkpoint, capsys):
    build_net(tmp_path)
    cfg = write_cfg(tmp_path, routes='<routes><vehicle id="v" depart="0"><route edges="nope"/></vehicle></routes>',
                    name="broken", additional=None)
    out = tmp_path / "run"
    assert main(["run", str(cfg), "--checkpoint", str(checkpoint), "--out", str(out), "--quiet"]) == 2
    assert "nope" in _error_line(capsys)
    m = json.loads((out / "metrics.json").read_text())
    assert m["status"].startswith("error:")


from pathlib import Path as _Path  # noqa: E402

CROSSROADS_ABS = str(_Path(__file__).resolve().parents[1] / CROSSROADS)
