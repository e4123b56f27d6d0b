"""``sfem-sumo run`` end to end in SUMO (short runs), and its one-line errors."""

from __future__ import annotations

import json
import os
import shutil
import subprocess

import numpy as np
import pandas as pd
import pytest

from sfem_sumo.cli import main
from sfem_sumo.run_tables import PredictionRows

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
    # every stage of the tick is timed, SUMO's own step included
    assert {"sumo", "read", "snapshot", "scoring", "history", "graph", "model", "sampling", "cv", "rows"} <= set(m["stages_ms"])
    busiest = m["stages_ms_busiest"]
    assert busiest["min_agents"] >= 0.9 * busiest["max_agents"] and busiest["stages"]["sumo"]["mean"] > 0
    preds = PredictionRows(out).read()  # compact (the default): truth and baseline rebuilt from the tracks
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


@pytest.fixture()
def virtual_display(monkeypatch):
    """An Xvfb screen for sumo-gui (skipped where Debian's xvfb is not installed)."""
    if shutil.which("Xvfb") is None:
        reason = "Xvfb not installed (apt-get install xvfb): sumo-gui needs a screen"
        if os.environ.get("SFEM_SUMO_REQUIRE_SHARED") == "1":  # CI installs it: there it must run
            pytest.fail(reason + "; .ci/run installs it")
        pytest.skip(reason)
    read, write = os.pipe()
    proc = subprocess.Popen(["Xvfb", "-displayfd", str(write), "-screen", "0", "1024x768x24", "-nolisten", "tcp"],
                            pass_fds=(write,), stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    os.close(write)
    with os.fdopen(read) as f:
        number = f.readline().strip()
    monkeypatch.setenv("DISPLAY", f":{number}")
    yield
    proc.terminate()
    proc.wait(timeout=10)


def test_gui_draws_prediction_polylines_in_sumo_gui(virtual_display, checkpoint, repo_cwd, monkeypatch):
    """--gui in a real sumo-gui: the predicted means appear as polygons, at most N, reshaped each tick."""
    from sfem_sumo.closed_loop import ClosedLoop, GuiView
    from sfem_sumo.predict import Predictor
    from sfem_sumo.sim import SimConfig, Simulator

    monkeypatch.chdir(repo_cwd)
    predictor = Predictor.from_checkpoint(checkpoint, samples=0)
    loop = ClosedLoop(predictor, None)
    with Simulator(SimConfig(CROSSROADS, backend="traci", gui=True, seed=0)) as sim:
        view = GuiView(sim, max_agents=3)
        drawn = []
        for _ in range(60):
            result = loop.process(sim.step())
            view.draw(result)
            ids = [p for p in sim.module.polygon.getIDList() if p.startswith("sfem-pred-")]
            drawn.append(len(ids))
            if ids:
                shape = sim.module.polygon.getShape(ids[0])
                assert len(shape) == 13  # the current position and 12 predicted ticks
                assert np.allclose(shape[0], result.current_xy[0], atol=0.01)
        assert max(drawn) == 3 and all(n <= 3 for n in drawn)
        view.clear()
        assert not [p for p in sim.module.polygon.getIDList() if p.startswith("sfem-pred-")]


def test_sumo_args_reach_sumo(tmp_path, checkpoint, repo_cwd, monkeypatch):
    """--sumo-args '--scale 3' triples the demand (more agents than the same run without it)."""
    monkeypatch.chdir(repo_cwd)
    agents = {}
    for name, extra in (("plain", []), ("scaled", ["--sumo-args", "--scale 3"])):
        out = tmp_path / name
        assert main(["run", CROSSROADS, "--checkpoint", str(checkpoint), "--out", str(out), "--duration", "20",
                     "--samples", "0", "--quiet", *extra]) == 0
        agents[name] = max(t["n_agents"] for t in json.loads((out / "metrics.json").read_text())["ticks"])
    assert agents["scaled"] > 2 * agents["plain"]
    assert main(["run", CROSSROADS, "--checkpoint", str(checkpoint), "--out", str(tmp_path / "bad"),
                 "--duration", "2", "--quiet", "--sumo-args", "--no-such-option 1"]) == 2
