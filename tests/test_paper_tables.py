"""``sfem-sumo tables paper`` (sfem_sumo.tables.paper): only the text between its markers is ever
rewritten; the model specs and their training commands; the stored numbers render to the
published tables; ``tables cv-noise`` stores the val-chosen noise in the checkpoint."""

from __future__ import annotations

import json
import shutil

import numpy as np
import pytest
from conftest import REPO

from sfem_sumo import cli
from sfem_sumo.commands.tables import PASS_THROUGH
from sfem_sumo.tables import paper as pt


def _args(*argv):
    return cli.build_parser().parse_args(["tables", "paper", *argv])


def test_write_results_touches_only_the_marked_block(tmp_path):
    path = tmp_path / "results.md"
    pt.write_results(path, f"{pt.BEGIN}\nfirst\n{pt.END}")
    assert path.read_text() == f"{pt.BEGIN}\nfirst\n{pt.END}\n"
    path.write_text(f"# Results\n\nabove\n\n{pt.BEGIN}\nold\n{pt.END}\n\nbelow, by someone else\n")
    pt.write_results(path, f"{pt.BEGIN}\nnew\n{pt.END}\n")
    assert path.read_text() == f"# Results\n\nabove\n\n{pt.BEGIN}\nnew\n{pt.END}\n\nbelow, by someone else\n"
    other = tmp_path / "other.md"
    other.write_text("# no markers yet\n")
    pt.write_results(other, f"{pt.BEGIN}\nx\n{pt.END}")
    assert other.read_text() == f"# no markers yet\n\n{pt.BEGIN}\nx\n{pt.END}\n"


def test_specs_and_their_cli_commands():
    specs = {s.key: s for s in pt.model_specs(_args("--skip-train"))}
    assert len([k for k in specs if k.startswith("grid_")]) == 25
    assert specs["wo_pg"].cli("D", "V") == (
        "sfem-sumo train --data D --val V --out model/sfem_gcn_sdd_wo_pg.pt --set use_position_graph=false "
        "--epochs 60 --lr-decay-epoch 40"
    )
    assert specs["social"].cli("D", "V").endswith("--model SocialSTGCNN --epochs 60 --lr-decay-epoch 40")
    assert not specs["sfem"].trainable


def test_the_given_options_are_recorded_as_a_command_line():
    from sfem_sumo.commands.tables import _given

    assert _given(_args("--only", "ablations,grid", "--skip-train", "--complete-only")) == [
        "--only", "ablations,grid", "--skip-train", "--complete-only"]
    assert _given(_args()) == []


def test_the_published_tables_are_the_stored_numbers_rendered(tmp_path):
    """docs/paper_tables.md's marked section is exactly what ``--only render`` makes of the store."""
    doc = REPO / "docs" / "paper_tables.md"
    out = tmp_path / "paper_tables.md"
    shutil.copy(doc, out)
    store = tmp_path / "store.json"
    shutil.copy(REPO / "docs" / "data" / "paper_tables.json", store)
    assert cli.main(["tables", "paper", "--only", "render", "--results", str(out), "--store", str(store),
                     "--search-json", "docs/data/kinematic_search.json"]) == 0
    assert out.read_text() == doc.read_text()


def test_cv_noise_is_chosen_on_val_and_stored_in_the_checkpoint(tmp_path, random_sumo_checkpoint, capsys):
    from sfem_sumo.checkpoint import load_checkpoint

    data = tmp_path / "val"
    data.mkdir()
    rng = np.random.default_rng(0)
    rows = []
    for agent in range(6):  # walkers at 1.2 m/s with a little heading noise, 40 frames of 0.4 s
        xy, heading = rng.uniform(0, 30, 2), rng.uniform(0, 2 * np.pi)
        for frame in range(40):
            heading += rng.normal(0, 0.05)
            xy = xy + 0.48 * np.array([np.cos(heading), np.sin(heading)])
            rows.append(f"{frame} {agent}.0 {xy[0]:.3f} {xy[1]:.3f} Pedestrian")
    (data / "walk.txt").write_text("\n".join(rows) + "\n")
    (data / "meta.json").write_text(json.dumps({"units": "m", "time_step": 0.4}))
    ck = tmp_path / "ck.pt"
    shutil.copy(random_sumo_checkpoint, ck)
    before = load_checkpoint(ck)
    assert "cv_noise" not in before.info
    assert cli.main(["tables", "cv-noise", "--checkpoint", str(ck), "--val", str(data), "--samples", "4",
                     "--json", str(tmp_path / "search.json")]) == 0
    search = json.loads((tmp_path / "search.json").read_text())
    after = load_checkpoint(ck)
    stored = after.info["cv_noise"]
    best = min(search["grid"], key=lambda r: r["mADE"])
    assert (stored["sigma_heading"], stored["sigma_speed"]) == (best["sigma_heading"], best["sigma_speed"])
    assert stored["n_last"] == min(search["n_last_rows"], key=lambda r: r["ADE"])["n_last"] and stored["windows"] > 0
    for a, b in zip(before.model.state_dict().values(), after.model.state_dict().values(), strict=True):
        assert (a == b).all()  # the weights are untouched
    assert "info['cv_noise']" in capsys.readouterr().out


def test_cv_noise_refuses_a_file_that_is_not_a_checkpoint(tmp_path, capsys):
    bad = tmp_path / "x.pt"
    bad.write_text("not a checkpoint")
    assert cli.main(["tables", "cv-noise", "--checkpoint", str(bad), "--val", str(tmp_path)]) == 2
    assert len(capsys.readouterr().err.strip().splitlines()) == 1


@pytest.mark.parametrize("only", ["nope", ""])
def test_bad_parts_are_one_line_errors(only, capsys):
    assert cli.main(["tables", "paper", "--only", only, "--store", "/nonexistent/s.json"]) == 2
    assert "choose from" in capsys.readouterr().err


@pytest.mark.parametrize("name", [n for n, _, _ in PASS_THROUGH])
def test_every_table_command_parses_its_own_options(name, capsys):
    with pytest.raises(SystemExit) as e:
        cli.main(["tables", name, "--help"])
    assert e.value.code == 0 and f"usage: sfem-sumo tables {name}" in capsys.readouterr().out


def test_tables_metrics_renders_an_evaluate_json(capsys):
    assert cli.main(["tables", "metrics", str(REPO / "docs" / "data" / "sdd_test.json")]) == 0
    assert "| overall | 61,205 | 10.28 ± 0.03 | 18.80 ± 0.06 |" in capsys.readouterr().out
