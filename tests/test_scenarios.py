"""The bundled scenarios: byte-identical rebuild, required content, and all classes in motion."""

from __future__ import annotations

import subprocess
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest

from sfem_sumo.classes import CLASS_NAMES
from sfem_sumo.cli import main
from sfem_sumo.data.trajectories import read_trajectory_file
from sfem_sumo.sim import read_sumocfg, sumo_binary

REPO = Path(__file__).resolve().parents[1]
ROOT = REPO / "sumo_scenarios"
NAMES = ("crossroads", "roundabout", "campus", "bus_corridor")
SUFFIXES = (".nod.xml", ".edg.xml", ".net.xml", ".rou.xml", ".add.xml", ".sumocfg")


def _builder():
    from sfem_sumo.synth import bundled

    return bundled


@pytest.mark.sumo
def test_rebuild_is_byte_identical(tmp_path):
    assert _builder().main(["--out", str(tmp_path)]) == 0
    for name in NAMES:
        committed = sorted(p.name for p in (ROOT / name).iterdir())
        rebuilt = sorted(p.name for p in (tmp_path / name).iterdir())
        assert rebuilt == committed == sorted(name + s for s in SUFFIXES)
        for f in committed:
            assert (tmp_path / name / f).read_bytes() == (ROOT / name / f).read_bytes(), f


@pytest.mark.parametrize("name", NAMES)
def test_scenario_content(name):
    folder = ROOT / name
    info = read_sumocfg(folder / f"{name}.sumocfg")
    assert info.step_length in (0.1, 0.2, 0.4)
    assert info.end == 600.0
    cfg = ET.parse(folder / f"{name}.sumocfg").getroot()
    assert cfg.find(".//pedestrian.model").get("value") == "striping"
    assert float(cfg.find(".//time-to-teleport").get("value")) > 0
    net = ET.parse(info.net_file).getroot()
    assert net.findall(".//edge[@function='crossing']")  # pedestrians cross the traffic
    assert net.findall(".//edge[@function='walkingarea']")
    lanes = [lane.get("allow", "") for lane in net.iter("lane")]
    assert any("bicycle" in a.split() for a in lanes)
    assert sum(p.stat().st_size for p in folder.iterdir()) < 300_000
    routes = ET.parse(folder / f"{name}.rou.xml").getroot()
    vclasses = {t.get("id"): t.get("vClass") for t in routes.iter("vType")}
    used = {vclasses[f.get("type")] for f in routes.iter("flow")}
    assert {"passenger", "bicycle", "bus"} <= used
    assert routes.findall(".//personFlow/walk") and routes.findall(".//personFlow/ride")
    assert all(f.find("stop") is not None for f in routes.iter("flow") if f.get("type") == "bus")
    stops = {s.get("id") for s in ET.parse(folder / f"{name}.add.xml").getroot().iter("busStop")}
    assert {r.get("busStop") for r in routes.iter("ride")} <= stops
    if name == "campus":
        assert {"scooter", "delivery"} <= used


@pytest.mark.sumo
@pytest.mark.parametrize("name", NAMES)
def test_people_board_and_alight_buses(name, tmp_path):
    out = tmp_path / "tripinfo.xml"
    subprocess.run(
        [sumo_binary("sumo"), "-c", str(ROOT / name / f"{name}.sumocfg"), "--no-warnings", "true",
         "--tripinfo-output", str(out)],
        check=True, capture_output=True, timeout=60,
    )
    rides = [r for r in ET.parse(out).getroot().iter("ride") if r.get("vehicle", "").startswith("bus_")]
    assert len(rides) >= 2, name  # finished bus rides within 600 s


@pytest.mark.sumo
@pytest.mark.slow
@pytest.mark.parametrize("name", ["roundabout", "campus", "bus_corridor"])
def test_generate_bundled_scenario_has_all_classes(name, tmp_path, capsys):
    cfg = ROOT / name / f"{name}.sumocfg"
    out = tmp_path / name
    assert main(["generate", str(cfg), "--seeds", "0:1", "--out", str(out), "--duration", "100",
                 "--no-progress"]) == 0
    t = read_trajectory_file(out / "seed_0000.txt")
    present = {CLASS_NAMES[c] for c in np.unique(t.class_id)}
    expected = {"Pedestrian", "Biker", "Car", "Bus"} | ({"Skater", "Cart"} if name == "campus" else set())
    assert expected <= present
    assert len(np.unique(t.agent_id)) >= 60  # busy: tens of tracks per 100 s, hundreds in 600 s
