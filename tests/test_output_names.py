"""Outputs named as SUMO names them: one file per single-file option (spaces and commas included),
lists where SUMO takes a list, and outputs with the same base name kept apart under the run's
``sumo/`` folder with their folders relative to the config. One test per SUMO output family."""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest

from sfem_sumo.sim.config import OUTPUT_ELEMENTS, plan_outputs, read_sumocfg

REPO = Path(__file__).resolve().parents[1]
CROSSROADS = REPO / "sumo_scenarios" / "crossroads"


def _config(tmp_path: Path, output: str, additional: str = "") -> Path:
    src = tmp_path / "scen"
    src.mkdir(exist_ok=True)
    (src / "n.net.xml").write_text("<x/>")
    adds = f'<additional-files value="{additional}"/>' if additional else ""
    cfg = src / "s.sumocfg"
    cfg.write_text(f'<configuration><input><net-file value="n.net.xml"/>{adds}</input>'
                   f'<output>{output}</output></configuration>')
    return cfg


def _args(plan) -> dict[str, str]:
    return dict(zip(plan.args[::2], plan.args[1::2], strict=True))


def test_a_single_file_option_is_one_file_spaces_and_commas_included(tmp_path):
    cfg = _config(tmp_path, '<tripinfo-output value="trip info.xml"/><summary-output value="sum,mary.xml"/>')
    out = tmp_path / "sumo"
    args = _args(plan_outputs(read_sumocfg(cfg), out))
    assert args["--tripinfo-output"] == str(out.resolve() / "trip info.xml")
    assert args["--summary-output"] == str(out.resolve() / "sum,mary.xml")


def test_outputs_with_the_same_base_name_keep_their_folders(tmp_path):
    cfg = _config(tmp_path, '<tripinfo-output value="a/out.xml"/><summary-output value="b/out.xml"/>'
                            '<fcd-output value="../out.xml"/><stop-output value="/elsewhere/out.xml"/>')
    out = (tmp_path / "sumo").resolve()
    args = _args(plan_outputs(read_sumocfg(cfg), out))
    assert args["--tripinfo-output"] == str(out / "a" / "out.xml")
    assert args["--summary-output"] == str(out / "b" / "out.xml")
    assert args["--fcd-output"] == str(out / "_up" / "out.xml")  # never outside the run's folder
    assert Path(args["--stop-output"]).is_relative_to(out) and args["--stop-output"].endswith("out.xml")
    assert len(set(args.values())) == 4
    assert all(Path(v).parent.is_dir() for v in args.values())  # SUMO does not make folders


def test_a_list_option_and_the_state_prefix(tmp_path):
    cfg = _config(tmp_path, '<save-state.files value="s1.xml,b/s2.xml"/><save-state.prefix value="st/pre"/>')
    out = (tmp_path / "sumo").resolve()
    args = _args(plan_outputs(read_sumocfg(cfg), out))
    assert args["--save-state.files"].split(",") == [str(out / "s1.xml"), str(out / "b" / "s2.xml")]
    assert args["--save-state.prefix"] == str(out / "st" / "pre")


def test_a_command_line_output_is_relative_to_the_working_folder(tmp_path, monkeypatch):
    cfg = _config(tmp_path, "")
    monkeypatch.chdir(cfg.parent)
    out = (tmp_path / "sumo").resolve()
    args = _args(plan_outputs(read_sumocfg(cfg, ("--fcd-output", "x/f d.xml")), out))
    assert args["--fcd-output"] == str(out / "x" / "f d.xml")


@pytest.mark.parametrize("tag", sorted(OUTPUT_ELEMENTS))
def test_additional_file_outputs_with_the_same_name_in_two_folders_stay_apart(tmp_path, tag):
    """Every detector / meandata / probe / calibrator / timed-event family: two additional files in
    two folders, each naming ``out.xml`` relative to itself."""
    attr = OUTPUT_ELEMENTS[tag]
    src = tmp_path / "scen"
    for sub in ("a", "b"):
        (src / sub).mkdir(parents=True)
        (src / sub / "x.add.xml").write_text(f'<additional><{tag} id="{sub}" {attr}="out.xml"/></additional>')
    cfg = _config(tmp_path, "", additional="a/x.add.xml,b/x.add.xml")
    out = (tmp_path / "sumo").resolve()
    plan = plan_outputs(read_sumocfg(cfg), out)
    dests = sorted(dest for _, _, dest in plan.redirected)
    assert dests == [str(out / "a" / "out.xml"), str(out / "b" / "out.xml")]
    copies = _args(plan)["--additional-files"].split(",")
    assert len(copies) == 2 and all(f'{attr}="{d}"' in Path(c).read_text() for c, d in zip(copies, dests))


@pytest.mark.sumo
def test_sumo_writes_each_output_where_the_plan_says(tmp_path):
    """A real run: a name with a space, and two outputs named out.xml in two folders."""
    from sfem_sumo.sim import SimConfig, Simulator

    scen = tmp_path / "x"
    shutil.copytree(CROSSROADS, scen)
    cfg = scen / "crossroads.sumocfg"
    cfg.write_text(cfg.read_text().replace(
        "</configuration>", '<output><tripinfo-output value="trip info.xml"/><summary-output value="a/out.xml"/>'
                            '<fcd-output value="b/out.xml"/></output></configuration>'))
    out = tmp_path / "run" / "sumo"
    with Simulator(SimConfig(cfg, output_dir=out)) as sim:
        for _ in range(20):
            sim.step()
    for name in ("trip info.xml", "a/out.xml", "b/out.xml"):
        assert (out / name).is_file() and (out / name).stat().st_size > 0, name
    assert "<summary" in (out / "a" / "out.xml").read_text() and "<fcd-export" in (out / "b" / "out.xml").read_text()
    assert not (scen / "a").exists() and not (scen / "trip info.xml").exists()
