"""``sfem-sumo synth``: tiny netgenerate + randomTrips scenarios that SUMO runs with all 4 classes."""

from __future__ import annotations

import json
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

from sfem_sumo.classes import BIKER, BUS, CAR, PEDESTRIAN
from sfem_sumo.cli import main
from sfem_sumo.errors import UserError
from sfem_sumo.synth import (
    SynthConfig,
    assign_network_splits,
    build_scenario,
    draw_spec,
    parse_split_counts,
    parse_step_lengths,
    specs_of,
    synth,
)

pytestmark = pytest.mark.sumo

TINY = dict(networks=3, seed=5, sizes=("tiny",), step_lengths=(0.2, 0.4, 1.0), end=120.0, progress=False)


@pytest.fixture(scope="module")
def built(tmp_path_factory):
    out = tmp_path_factory.mktemp("synth")
    return out, synth(SynthConfig(out=out, split=(1, 1, 1), **TINY))


def _files(folder: Path) -> dict[str, bytes]:
    return {p.name: p.read_bytes() for p in sorted(folder.iterdir()) if p.is_file()}


def test_one_scenario_per_kind_with_sidewalks_crossings_and_4_class_demand(built):
    out, manifest = built
    assert [e["spec"]["kind"] for e in manifest["scenarios"]] == ["grid", "spider", "rand"]
    for entry in manifest["scenarios"]:
        cfg = out / entry["sumocfg"]
        root = ET.parse(cfg).getroot()
        assert root.tag == "configuration"
        assert root.find("time/step-length").get("value") == f"{entry['spec']['step_length']:g}"
        net = (cfg.parent / f"{cfg.stem}.net.xml").read_text()
        assert 'function="crossing"' in net and 'function="walkingarea"' in net
        assert 'allow="pedestrian"' in net  # sidewalks
        assert "generated on" not in net  # the tools' timestamps are stripped
        trips = entry["stats"]["trips"]
        assert all(trips[k] > 0 for k in ("ped", "bike", "car", "bus")), trips
        routes = root.find("input/route-files").get("value").split(",")
        assert all((cfg.parent / r).is_file() for r in routes) and len(routes) == 4
    assert sorted(s for e in manifest["scenarios"] for s in [e["spec"]["step_length"]]) == [0.2, 0.4, 1.0]


def test_splits_file_holds_whole_networks(built):
    out, manifest = built
    splits = json.loads((out / "splits.json").read_text())
    names = sorted(e["spec"]["name"] for e in manifest["scenarios"])
    assert sorted(splits["train"] + splits["val"] + splits["test"]) == names
    assert [len(splits[k]) for k in ("train", "val", "test")] == [1, 1, 1]


def test_deterministic_for_a_seed(built, tmp_path):
    out, manifest = built
    config = SynthConfig(out=out, **TINY)
    assert specs_of(config) == specs_of(SynthConfig(out=tmp_path, **TINY))
    assert specs_of(config) != specs_of(SynthConfig(out=tmp_path, **{**TINY, "seed": 6}))
    spec = specs_of(config)[2]  # the random network: rebuilt byte for byte
    build_scenario(spec, tmp_path / "again")
    original = _files(out / spec.name)
    original.pop("spec.json")
    assert _files(tmp_path / "again") == original
    # a rerun skips finished scenarios (nothing rewritten) ...
    stamp = (out / spec.name / f"{spec.name}.net.xml").stat().st_mtime_ns
    synth(SynthConfig(out=out, split=(1, 1, 1), **TINY))
    assert (out / spec.name / f"{spec.name}.net.xml").stat().st_mtime_ns == stamp
    # ... and refuses to mix in scenarios of another seed
    with pytest.raises(UserError, match="another spec"):
        synth(SynthConfig(out=out, **{**TINY, "seed": 6}))


def test_each_kind_runs_with_all_four_classes(built):
    from sfem_sumo.sim import SimConfig, Simulator

    out, manifest = built
    for entry in manifest["scenarios"]:
        seen: set[int] = set()
        with Simulator(SimConfig(out / entry["sumocfg"], seed=0, extra_args=("--no-warnings", "true"))) as sim:
            for _ in range(60):  # 24 s
                seen.update(sim.step().class_id.tolist())
                if {PEDESTRIAN, BIKER, CAR, BUS} <= seen:
                    break
        assert {PEDESTRIAN, BIKER, CAR, BUS} <= seen, (entry["spec"]["name"], seen)


def test_generate_accepts_a_synthetic_scenario(built, tmp_path):
    out, manifest = built
    cfg = out / manifest["scenarios"][0]["sumocfg"]
    assert main(["generate", str(cfg), "--seeds", "0:1", "--out", str(tmp_path), "--duration", "20", "--no-progress"]) == 0
    meta = json.loads((tmp_path / "meta.json").read_text())
    assert meta["sumo_step_length"] == 0.2 and meta["total"]["tracks"]["Pedestrian"] > 0


def test_network_splits_mix_kinds_and_are_deterministic():
    names = [f"n{i}" for i in range(9)]
    kinds = ["grid", "spider", "rand"] * 3
    a = assign_network_splits(names, kinds, (5, 2, 2), seed=1)
    assert a == assign_network_splits(names, kinds, (5, 2, 2), seed=1)
    assert sorted(a["train"] + a["val"] + a["test"]) == sorted(names)
    assert [len(a[k]) for k in ("train", "val", "test")] == [5, 2, 2]
    kind_of = dict(zip(names, kinds))
    assert len({kind_of[n] for n in a["test"]}) == 2 and len({kind_of[n] for n in a["val"]}) == 2


def test_spec_depends_on_seed_and_index_only():
    assert draw_spec(3, 7, "spider", "small", 0.5) == draw_spec(3, 7, "spider", "small", 0.5)
    assert draw_spec(3, 7, "spider", "small", 0.5) != draw_spec(3, 8, "spider", "small", 0.5)
    assert draw_spec(3, 7, "spider", "small", 0.5).name == "synth_007_spider"
    assert parse_step_lengths("1, 0.5,0.2") == (1.0, 0.5, 0.2)
    assert parse_split_counts("20,5,5", 30) == (20, 5, 5)


@pytest.mark.parametrize(
    "args, message",
    [
        (["--networks", "0"], "--networks 0: must be >= 1"),
        (["--networks", "2", "--kinds", "grid,maze"], "unknown value 'maze'"),
        (["--networks", "2", "--kinds", "grid,grid"], "values repeat"),
        (["--networks", "2", "--sizes", "huge"], "unknown value 'huge'"),
        (["--networks", "2", "--step-lengths", "1,fast"], "expected numbers"),
        (["--networks", "2", "--step-lengths", "2"], "outside 0.01..1 s"),
        (["--networks", "3", "--split", "2,1"], "three non-negative network counts"),
        (["--networks", "3", "--split", "2,1,1"], "counts sum to 4, not --networks 3"),
        (["--networks", "2", "--seed", "-1"], "--seed -1: must be >= 0"),
    ],
)
def test_bad_options_give_one_line_errors(tmp_path, capsys, args, message):
    assert main(["synth", str(tmp_path / "out"), *args, "--no-progress"]) == 2
    err = capsys.readouterr().err
    assert message in err and err.count("\n") == 1, err
    assert not (tmp_path / "out").exists()


def test_out_dir_that_is_a_file_is_refused(tmp_path, capsys):
    target = tmp_path / "file"
    target.write_text("x")
    assert main(["synth", str(target), "--networks", "1", "--no-progress"]) == 2
    assert "exists and is not a directory" in capsys.readouterr().err
