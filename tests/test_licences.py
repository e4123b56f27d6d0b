"""The licence files: the code's MIT licence, and each model card's licence of its training data."""

from __future__ import annotations

import re

import pytest
import tomllib
from conftest import REPO

CARDS = sorted((REPO / "model").glob("*.md"))


def _licence_section(card) -> str:
    text = card.read_text(encoding="utf-8")
    match = re.search(r"^## Licence\n(.*?)(?=^## |\Z)", text, flags=re.M | re.S)
    assert match, f"{card.name}: no '## Licence' section"
    return " ".join(match.group(1).split())


def test_license_file_matches_pyproject():
    meta = tomllib.loads((REPO / "pyproject.toml").read_text())["project"]
    assert meta["license"] == {"text": "MIT"}
    assert (REPO / "LICENSE").read_text().splitlines()[0] == "MIT License"


def test_every_card_is_checked():
    assert {"sfem_gcn_sdd.md", "sfem_gcn_sdd_paper.md", "sfem_gcn_sumo.md", "baselines.md"} <= {c.name for c in CARDS}


@pytest.mark.parametrize("card", CARDS, ids=[c.stem for c in CARDS])
def test_card_states_its_training_data_licence(card):
    section = _licence_section(card)
    title = card.read_text(encoding="utf-8").splitlines()[0]
    if "SDD" in title or "Stanford Drone" in title:
        assert "CC BY-NC-SA 3.0" in section
        assert "non-commercial" in section.lower()
        assert "same licence" in section
    else:  # the SUMO checkpoint: generated data, the project's own licence
        assert "MIT" in section
        assert "CC BY-NC-SA" not in section
