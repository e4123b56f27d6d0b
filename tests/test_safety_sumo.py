"""Safety in SUMO: a careless car meets a walker on a crossing; the control policy prevents it.

A tiny network is built in a temporary folder: a one-lane road west to east with a pedestrian
crossing at the junction, a walker crossing north, one car timed to reach the crossing with
him. A careful car yields; a careless one (``--careless 1``) hits the walker. With ``--control
stop`` the predicted conflict makes the policy stop the car and the conflict does not happen.
The predictor is a deterministic straight-line stand-in, so the test does not depend on the
shipped checkpoint.
"""

from __future__ import annotations

import json
import subprocess
from pathlib import Path

import numpy as np
import pytest
from fakes import LinePredictor

from sfem_sumo.safety.conflicts import VEH_PED

pytestmark = pytest.mark.sumo

pytest.importorskip("libsumo")

NODES = """<nodes>
    <node id="W" x="-150" y="0" type="priority"/>
    <node id="C" x="0" y="0" type="priority"/>
    <node id="E" x="100" y="0" type="priority"/>
    <node id="S" x="0" y="-40" type="priority"/>
    <node id="N" x="0" y="40" type="priority"/>
</nodes>
"""
EDGES = """<edges>
    <edge id="WC" from="W" to="C" numLanes="1" speed="13.89" priority="2" disallow="pedestrian"/>
    <edge id="CE" from="C" to="E" numLanes="1" speed="13.89" priority="2" disallow="pedestrian"/>
    <edge id="SC" from="S" to="C" numLanes="1" speed="5" allow="pedestrian" width="3" priority="1"/>
    <edge id="CN" from="C" to="N" numLanes="1" speed="5" allow="pedestrian" width="3" priority="1"/>
</edges>
"""
CONNECTIONS = """<connections>
    <crossing node="C" edges="WC" priority="true"/>
</connections>
"""
ROUTES = """<routes>
    <vType id="car" vClass="passenger"/>
    <vType id="ped" vClass="pedestrian"/>
    <person id="walker" depart="0" type="ped"><walk edges="SC CN"/></person>
    <vehicle id="car0" type="car" depart="18" departSpeed="max"><route edges="WC CE"/></vehicle>
</routes>
"""
CONFIG = """<configuration>
    <input><net-file value="n.net.xml"/><route-files value="r.rou.xml"/></input>
    <time><begin value="0"/><end value="60"/><step-length value="0.2"/></time>
</configuration>
"""


@pytest.fixture(scope="module")
def crossing(tmp_path_factory) -> Path:
    from sfem_sumo.sim import sumo_binary

    d = tmp_path_factory.mktemp("crossing")
    for name, text in (("n.nod.xml", NODES), ("n.edg.xml", EDGES), ("n.con.xml", CONNECTIONS), ("r.rou.xml", ROUTES),
                       ("t.sumocfg", CONFIG)):
        (d / name).write_text(text)
    subprocess.run([sumo_binary("netconvert"), "-n", "n.nod.xml", "-e", "n.edg.xml", "-x", "n.con.xml", "-o", "n.net.xml",
                    "--no-turnarounds", "true", "--offset.disable-normalization", "true"],
                   cwd=d, check=True, capture_output=True)
    return d / "t.sumocfg"


def _run(scenario: Path, out: Path, careless: float, control: str) -> dict:
    from sfem_sumo.closed_loop import RunConfig, prepare_out
    from sfem_sumo.safety.cli import run_one
    from sfem_sumo.safety.control import ControlConfig

    prepare_out(out, True)
    cfg = RunConfig(scenario=str(scenario), checkpoint="-", out=str(out), samples=2, quiet=True, conflicts=True, careless=careless,
                    control=ControlConfig(policy=control, threshold=0.5), safety_outputs=True)
    run_one(cfg, predictor=LinePredictor())  # SUMO's SSM and collision outputs are in metrics.json already
    return json.loads((out / "metrics.json").read_text())["conflicts"]


def test_careless_car_hits_the_walker_and_control_prevents_it(crossing, tmp_path):
    off = _run(crossing, tmp_path / "off", careless=1.0, control="none")
    assert off["careless"]["careless"] == 1
    ped = off["true_conflicts"]["per_kind"]["vehicle-pedestrian"]
    assert ped["events"] >= 1 and ped["severe"] >= 1
    assert off["collisions"]["intermodal"] >= 1  # SUMO saw the car hit the walker
    assert off["model"]["per_kind"]["vehicle-pedestrian"]["at"]["0.5"]["events_warned"] >= 1
    # the scored pair-ticks are in the run folder, and give back the run's scores
    import pandas as pd

    from sfem_sumo.safety.scoring import average_precision

    rows = pd.read_parquet(tmp_path / "off" / "conflict_rows.parquet")
    zero = sum(off["pair_ticks_zero_per_kind"].values())
    assert len(rows) + zero == off["pair_ticks_scored"] and rows["y"].any()
    assert average_precision(rows["p_model"].to_numpy(np.float64), rows["y"].to_numpy(), zero) == off["model"]["overall"]["pr_auc"]
    from sfem_sumo.safety.tables import confirmed

    text = confirmed(tmp_path / "off", 2)
    assert text.startswith("Rescored with a 2-tick confirmation") and "| vehicle-pedestrian |" in text

    on = _run(crossing, tmp_path / "on", careless=1.0, control="stop")
    assert on["control"]["policy"] == "stop" and on["control"]["slowdowns"] >= 1
    assert on["true_conflicts"]["per_kind"].get("vehicle-pedestrian", {"severe": 0})["severe"] == 0
    assert on["collisions"]["intermodal"] == 0
    near = on["min_separation"]["vehicle-pedestrian"]
    assert sum(near["counts"][:2]) == 0  # never closer than 1 m

    from sfem_sumo.safety.cli import compare_ab

    table = compare_ab(tmp_path / "off", tmp_path / "on")
    assert table["rows"]["intermodal collisions (SUMO)"]["off"] >= 1 and table["rows"]["intermodal collisions (SUMO)"]["on"] == 0


def test_plugin_step_returns_pair_probabilities(crossing):
    import libsumo

    from sfem_sumo.plugin import SFEMPredictor

    libsumo.start(["sumo", "-c", str(crossing), "--step-length", "0.4", "--no-step-log", "true"])
    try:
        pred = SFEMPredictor.attach(libsumo, predictor=LinePredictor())
        pred.conflicts = True
        pairs = 0
        for _ in range(75):  # 30 s
            libsumo.simulationStep()
            p = pred.step()
            c = p.conflicts
            assert len(c.prob) == len(c.i) == len(c.ttc)
            assert np.all(np.isin(c.prob, [0.0, 1.0]))  # identical samples: all or none conflict
            if len(c):
                assert {c.agent_i[0], c.agent_j[0]} == {"car0", "walker"}
                assert c.kind.tolist() == [VEH_PED] and c.agent_i[0] == "car0"  # the vehicle first
                pairs += 1
        assert pairs > 5
        pred.conflicts = False
        libsumo.simulationStep()
        assert pred.step().conflicts is None
    finally:
        libsumo.close()


def test_run_safety_options_are_checked(crossing, tmp_path, capsys):
    from sfem_sumo.cli import main

    for bad in (["--careless", "2"], ["--careless", "x"], ["--control", "brake"], ["--control-threshold", "-0.1"],
                ["--control-release", "0"], ["--control-release", "1.5"], ["--warning-hold", "-1"], ["--warning-hold", "0.5"], ["--control-decel", "0"],
                ["--control-speed", "-1"], ["--control-trigger", "any"], ["--control-junction-max-ttc", "x"]):
        with pytest.raises(SystemExit) as e:
            main(["run", str(crossing), "--out", str(tmp_path / "x"), *bad])
        assert e.value.code == 2
    with pytest.raises(SystemExit) as e:
        main(["run", str(crossing), "--out", str(tmp_path / "y"), "--no-conflicts"])
    assert e.value.code == 2 and "unrecognized arguments" in capsys.readouterr().err
