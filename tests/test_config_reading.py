"""Config reading as ``sumo -c`` reads it, the vClass table, and SUMO outputs kept out of scenarios."""

from __future__ import annotations

import gzip
import hashlib
import os
import shutil
from pathlib import Path

import pytest

from sfem_sumo.classes import (
    SUMO_VCLASS_SKIPPED,
    SUMO_VCLASS_TO_ID,
    sumo_class_id,
    sumo_skip_reason,
)
from sfem_sumo.errors import UserError
from sfem_sumo.sim.config import (
    command_line_options,
    plan_outputs,
    read_sumocfg,
    split_file_list,
)

REPO = Path(__file__).resolve().parents[1]
SHARED = Path(os.environ.get("SFEM_SUMO_SHARED", REPO.parent / "shared"))
CROSSROADS = REPO / "sumo_scenarios" / "crossroads"


def _scenario(tmp_path: Path, root: str = "configuration", routes: str = "r1.rou.xml, r2.rou.xml") -> Path:
    for name in ("n.net.xml", "r1.rou.xml", "r2.rou.xml", "a.add.xml"):
        (tmp_path / name).write_text("<x/>")
    cfg = tmp_path / "s.sumocfg"
    cfg.write_text(
        f'<?xml version="1.0"?>\n<{root} xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance">'
        f'<input><net-file value="n.net.xml"/><route-files value="{routes}"/></input>'
        f'<time><end value="90"/></time></{root}>'
    )
    return cfg


@pytest.mark.parametrize("root", ["configuration", "sumoConfiguration"])
def test_both_root_names_and_list_separators(tmp_path, root):
    info = read_sumocfg(_scenario(tmp_path, root, routes="r1.rou.xml  r2.rou.xml"))
    assert [p.name for p in info.route_files] == ["r1.rou.xml", "r2.rou.xml"]
    assert info.net_file == (tmp_path / "n.net.xml").resolve() and info.end == 90.0


def test_other_root_refused(tmp_path):
    cfg = tmp_path / "x.sumocfg"
    cfg.write_text("<routes/>")
    with pytest.raises(UserError, match="not a SUMO config.*<routes>"):
        read_sumocfg(cfg)


def test_gzipped_config_and_paths_relative_to_it(tmp_path, monkeypatch):
    (tmp_path / "sub").mkdir()
    plain = _scenario(tmp_path / "sub")
    gz = plain.with_name("s.sumocfg.gz")
    gz.write_bytes(gzip.compress(plain.read_bytes()))
    monkeypatch.chdir(tmp_path)  # paths are relative to the config, not to the working directory
    info = read_sumocfg(Path("sub") / gz.name)
    assert info.net_file == (tmp_path / "sub" / "n.net.xml").resolve()


def test_truncated_gzip_is_a_user_error(tmp_path):
    gz = tmp_path / "s.sumocfg"
    gz.write_bytes(gzip.compress(b"<configuration>" * 50)[:20])
    with pytest.raises(UserError, match="cannot be read|malformed"):
        read_sumocfg(gz)


def test_command_line_options_override_and_complete_the_config(tmp_path, monkeypatch):
    cfg = tmp_path / "s.sumocfg"
    cfg.write_text('<configuration><input><route-files value="r1.rou.xml"/></input></configuration>')
    for name in ("n.net.xml", "r1.rou.xml", "a.add.xml"):
        (tmp_path / name).write_text("<x/>")
    with pytest.raises(UserError, match="no <net-file>"):
        read_sumocfg(cfg)
    monkeypatch.chdir(tmp_path)  # command-line paths are relative to the working directory
    info = read_sumocfg(cfg, ("-n", "n.net.xml", "--additional-files=a.add.xml", "--end", "30", "--begin", "-5"))
    assert info.net_file.name == "n.net.xml" and [p.name for p in info.additional_files] == ["a.add.xml"]
    assert (info.begin, info.end) == (-5.0, 30.0)


def test_command_line_parsing():
    assert command_line_options(["--seed", "3", "-W", "--scale=2", "-e", "7"]) == [
        ("seed", "3"), ("W", "true"), ("scale", "2"), ("end", "7")
    ]
    assert split_file_list(" a.xml,b.xml  c.xml,,") == ["a.xml", "b.xml", "c.xml"]


def test_non_finite_end_refused(tmp_path):
    cfg = _scenario(tmp_path)
    with pytest.raises(UserError, match="end 'nan' is not a finite number"):
        read_sumocfg(cfg, ("--end", "nan"))


# ----------------------------------------------------------------------------- classes

#: SUMO's vClass list (sumolib's, without the deprecated names) and SUMO's default "ignoring".
def _sumo_vclasses() -> set[str]:
    from sumolib.net.lane import SUMO_VEHICLE_CLASSES, SUMO_VEHICLE_CLASSES_DEPRECATED

    return (set(SUMO_VEHICLE_CLASSES) - set(SUMO_VEHICLE_CLASSES_DEPRECATED)) | {"ignoring"}


def test_every_sumo_vclass_is_mapped_or_skipped_with_a_reason():
    classes = _sumo_vclasses()
    assert classes - set(SUMO_VCLASS_TO_ID) - set(SUMO_VCLASS_SKIPPED) == set()
    assert not set(SUMO_VCLASS_TO_ID) & set(SUMO_VCLASS_SKIPPED)
    assert sumo_class_id("ignoring") == sumo_class_id("passenger") == 2
    assert "no SDD counterpart" in sumo_skip_reason("truck")
    assert "not in SUMO's list" in sumo_skip_reason("hovercraft")


# ----------------------------------------------------------------------------- outputs


def test_plan_outputs_redirects_options_and_detector_files(tmp_path):
    src = tmp_path / "scen"
    src.mkdir()
    (src / "n.net.xml").write_text("<x/>")
    (src / "rr.xml").write_text("<x/>")
    (src / "det.add.xml").write_text(
        '<additional><e1Detector id="d" lane="l" pos="1" freq="60" file="out/e1.xml"/>'
        '<edgeData id="m" file="md.xml"/><rerouter id="r" edges="e" file="rr.xml"/></additional>'
    )
    (src / "plain.add.xml").write_text('<additional><busStop id="b" lane="l" startPos="1" endPos="9"/></additional>')
    cfg = src / "s.sumocfg"
    cfg.write_text(
        '<sumoConfiguration><input><net-file value="n.net.xml"/>'
        '<additional-files value="plain.add.xml,det.add.xml"/></input>'
        '<output><tripinfo-output value="trips.xml"/><stop-output value="stops.xml"/></output>'
        '<report><log value="log.txt"/></report></sumoConfiguration>'
    )
    out = tmp_path / "run" / "sumo"
    plan = plan_outputs(read_sumocfg(cfg), out)
    args = dict(zip(plan.args[::2], plan.args[1::2], strict=True))
    assert args["--tripinfo-output"] == str(out.resolve() / "trips.xml")
    assert args["--stop-output"] == str(out.resolve() / "stops.xml")
    assert args["--log"] == str(out.resolve() / "log.txt")
    adds = args["--additional-files"].split(",")
    assert adds[0] == str((src / "plain.add.xml").resolve())  # no outputs: used as it is
    copy = Path(adds[1])
    assert copy.parent == out.resolve() / "inputs"
    text = copy.read_text()
    assert f'file="{out.resolve() / "out" / "e1.xml"}"' in text and f'file="{out.resolve() / "md.xml"}"' in text
    assert f'file="{(src / "rr.xml").resolve()}"' in text  # an input: absolute, still the scenario's
    assert len(plan.redirected) == 5


def _digest(folder: Path) -> dict[str, str]:
    return {str(p.relative_to(folder)): hashlib.sha256(p.read_bytes()).hexdigest()
            for p in sorted(folder.rglob("*")) if p.is_file()}


@pytest.fixture(scope="module")
def bologna() -> Path:
    """The shared real-city scenario (read-only: tests copy it before running it)."""
    path = SHARED / "scenarios" / "bologna_pasubio"
    if not path.is_dir():
        reason = f"{path} is absent (the shared data folder beside the repository)"
        if os.environ.get("SFEM_SUMO_REQUIRE_SHARED") == "1":
            pytest.fail(reason + "; SFEM_SUMO_REQUIRE_SHARED=1 demands it")
        pytest.skip(reason)
    return path


@pytest.mark.parametrize("name", ["run.sumocfg", "run_all_modes.sumocfg"])
def test_bologna_configs_read(bologna, name):
    info = read_sumocfg(bologna / name)
    assert info.net_file.name == "pasubio_buslanes.net.xml" and len(info.additional_files) == 5


@pytest.mark.sumo
def test_bologna_copy_runs_without_writing_into_its_folder(bologna, tmp_path):
    from sfem_sumo.sim import SimConfig, Simulator

    scen = tmp_path / "bologna"
    shutil.copytree(bologna, scen)
    before = _digest(scen)
    out = tmp_path / "out"
    cfg = SimConfig(scen / "run_all_modes.sumocfg", output_dir=out, extra_args=("--no-warnings", "true"))
    with Simulator(cfg) as sim:
        counts = [len(sim.step()) for _ in range(100)]  # 40 s
    assert max(counts) > 50
    assert _digest(scen) == before  # byte for byte, no file added
    assert {"tripinfos.xml", "sumo_log.txt", "e1_output.xml"} <= {p.name for p in out.iterdir()}


@pytest.mark.sumo
def test_outputs_off_without_output_dir(tmp_path):
    from sfem_sumo.sim import SimConfig, Simulator

    scen = tmp_path / "x"
    shutil.copytree(CROSSROADS, scen)
    cfg = scen / "crossroads.sumocfg"
    cfg.write_text(cfg.read_text().replace("</configuration>", '<output><tripinfo-output value="t.xml"/></output></configuration>'))
    before = _digest(scen)
    with Simulator(SimConfig(cfg)) as sim:
        sim.step()
        private = Path(sim.output_plan.args[1]).parent
        assert private.is_dir()
    assert not private.exists() and _digest(scen) == before
