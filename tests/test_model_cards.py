"""Each shipped checkpoint reproduces, on a small slice, the numbers its model card states.

The cards' ``<!-- slice-check {...} -->`` blocks are written by ``sfem-sumo tables card-slice``;
this test reruns the same ``sfem-sumo evaluate`` on the same slice (an SDD test video read in
place from ``../shared``, or a short SUMO run generated here) and compares every number.
"""

from __future__ import annotations

from pathlib import Path

import pytest
from conftest import REPO, SHARED, _need

pytestmark = pytest.mark.slow


def _tool():
    from sfem_sumo.tables import card_slice

    return card_slice


CARDS = sorted((REPO / "model").glob("*.md"))
CHECKED = [c for c in CARDS if "slice-check" in c.read_text()]


def test_the_shipped_default_checkpoints_have_a_slice_check():
    names = {c.name for c in CHECKED}
    assert {"sfem_gcn_sdd.md", "sfem_gcn_sumo.md"} <= names


@pytest.mark.cli
@pytest.mark.parametrize("card", CHECKED, ids=[c.stem for c in CHECKED])
def test_checkpoint_reproduces_its_card(card: Path):
    tool = _tool()
    block = tool.read_block(card)
    if "sdd_file" in block:
        _need(SHARED / "sdd" / block["sdd_file"])
    got = tool.measure(card.with_suffix(".pt"), block, SHARED)
    expect = block["expect"]
    assert got["agents"] == expect["agents"]
    assert got["sampling"] == expect["sampling"]
    for name in ["overall", *expect["per_class"]]:
        want = expect["overall"] if name == "overall" else expect["per_class"][name]
        have = got["overall"] if name == "overall" else got["per_class"][name]
        for key, value in want.items():
            assert have[key] == pytest.approx(value, rel=2e-3, abs=2e-3), (name, key)
