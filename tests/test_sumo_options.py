"""SUMO options the project must honour or refuse with the reason: a gzipped ``-c`` config (SUMO
1.28 reads only plain XML, so a decompressed copy with absolute paths goes to the run folder) and
``--step-length`` given through ``--sumo-args`` (honoured when it divides the 0.4 s tick)."""

from __future__ import annotations

import gzip
import hashlib
import shutil
from pathlib import Path

import pytest

from sfem_sumo.errors import UserError
from sfem_sumo.sim.config import plain_config, read_sumocfg

REPO = Path(__file__).resolve().parents[1]
CROSSROADS = REPO / "sumo_scenarios" / "crossroads"


def _digest(folder: Path) -> dict[str, str]:
    return {str(p.relative_to(folder)): hashlib.sha256(p.read_bytes()).hexdigest()
            for p in sorted(folder.rglob("*")) if p.is_file()}


def _gzipped_crossroads(tmp_path: Path) -> Path:
    scen = tmp_path / "scen"
    shutil.copytree(CROSSROADS, scen)
    cfg = scen / "crossroads.sumocfg"
    gz = scen / "crossroads.sumocfg.gz"
    gz.write_bytes(gzip.compress(cfg.read_bytes()))
    cfg.unlink()
    return gz


def test_a_gzipped_config_gets_a_plain_copy_naming_the_same_files(tmp_path):
    gz = _gzipped_crossroads(tmp_path)
    copy = plain_config(gz, tmp_path / "out")
    assert copy == tmp_path / "out" / "inputs" / "crossroads.sumocfg"
    text = copy.read_text()
    assert f'value="{(gz.parent / "crossroads.net.xml").resolve()}"' in text  # absolute: the copy lives elsewhere
    assert 'value="0.2"' in text and 'value="striping"' in text  # other values as they were
    assert read_sumocfg(copy).net_file == read_sumocfg(gz).net_file
    plain = gz.with_name("plain.sumocfg")
    plain.write_bytes(gzip.decompress(gz.read_bytes()))
    assert plain_config(plain, tmp_path / "out2") == plain  # a plain config is used as it is


@pytest.mark.sumo
def test_sumo_runs_a_gzipped_config_without_writing_beside_it(tmp_path):
    from sfem_sumo.sim import SimConfig, Simulator

    gz = _gzipped_crossroads(tmp_path)
    before = _digest(gz.parent)
    with Simulator(SimConfig(gz, output_dir=tmp_path / "out")) as sim:
        counts = [len(sim.step()) for _ in range(50)]
    assert max(counts) > 0 and _digest(gz.parent) == before


@pytest.mark.sumo
def test_a_step_length_in_the_sumo_options_that_divides_the_tick_is_honoured(tmp_path):
    from sfem_sumo.sim import SimConfig, Simulator

    with Simulator(SimConfig(CROSSROADS / "crossroads.sumocfg", extra_args=("--step-length", "0.1"),
                             output_dir=tmp_path / "out")) as sim:
        times = [sim.step().time for _ in range(5)]
        assert sim.step_length == 0.1 and sim.substeps == 4  # four SUMO steps a tick
    assert times == pytest.approx([0.4 * (i + 1) for i in range(5)])


@pytest.mark.parametrize("value", ["0.3", "0.25", "-0.1", "0", "1e308", "1e-300"])
def test_a_step_length_that_does_not_divide_the_tick_is_refused_with_the_reason(value):
    with pytest.raises(UserError, match=r"must divide the model's 0.4 s tick"):
        read_sumocfg(CROSSROADS / "crossroads.sumocfg", ("--step-length", value))


@pytest.mark.parametrize("value, reason", [("fast", "not a number"), ("nan", "not a finite number"),
                                           ("inf", "not a finite number")])
def test_a_step_length_that_is_not_a_finite_number_is_refused(value, reason):
    with pytest.raises(UserError, match=f"--step-length '{value}' is {reason}"):
        read_sumocfg(CROSSROADS / "crossroads.sumocfg", ("--step-length", value))
