"""tools/paper_tables.py: only the text between its markers is ever rewritten."""

from __future__ import annotations

import importlib.util
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]


def _tool():
    spec = importlib.util.spec_from_file_location("paper_tables", REPO / "tools" / "paper_tables.py")
    mod = importlib.util.module_from_spec(spec)
    sys.modules["paper_tables"] = mod  # dataclasses look their module up
    spec.loader.exec_module(mod)
    return mod


def test_write_results_touches_only_the_marked_block(tmp_path):
    pt = _tool()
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
    pt = _tool()
    specs = {s.key: s for s in pt.model_specs(pt.parse_args(["--skip-train"]))}
    assert len([k for k in specs if k.startswith("grid_")]) == 25
    assert specs["wo_pg"].cli("D", "V") == (
        "sfem-sumo train --data D --val V --out model/sfem_gcn_sdd_wo_pg.pt --set use_position_graph=false "
        "--epochs 60 --lr-decay-epoch 40"
    )
    assert specs["social"].cli("D", "V").endswith("--model SocialSTGCNN --epochs 60 --lr-decay-epoch 40")
    assert not specs["sfem"].trainable
