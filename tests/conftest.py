"""Shared fixtures. Tests that need ``../shared`` skip when it is absent (a user's machine),
unless ``SFEM_SUMO_REQUIRE_SHARED=1`` (set by ``.ci/run``), where its absence is a failure."""

from __future__ import annotations

import os
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
SHARED = Path(os.environ.get("SFEM_SUMO_SHARED", REPO.parent / "shared"))


def _need(path: Path) -> Path:
    if path.exists():
        return path
    reason = f"{path} is absent (the shared data folder beside the repository)"
    if os.environ.get("SFEM_SUMO_REQUIRE_SHARED") == "1":
        pytest.fail(reason + "; SFEM_SUMO_REQUIRE_SHARED=1 demands it")
    pytest.skip(reason)


@pytest.fixture(scope="session")
def sdd_dir() -> Path:
    """The processed SDD split (``../shared/sdd``)."""
    return _need(SHARED / "sdd")


@pytest.fixture()
def cache_dir(tmp_path: Path) -> Path:
    return tmp_path / "cache"


@pytest.fixture(scope="session")
def random_sumo_checkpoint(tmp_path_factory) -> Path:
    """Random weights, SUMO-style data spec (metres, 0.4 s), agent-order independent TXP-CNN."""
    import torch

    from sfem_sumo.checkpoint import DataSpec, save_checkpoint
    from sfem_sumo.nets.sfem_gcn import SFEMGCN, SFEMGCNConfig

    torch.manual_seed(0)
    model = SFEMGCN(SFEMGCNConfig(txp_agent_kernel=1, coord_scale=1.0)).eval()
    path = tmp_path_factory.mktemp("ckpt") / "random.pt"
    save_checkpoint(path, model, DataSpec(units="m", time_step=0.4, meters_per_unit=None))
    return path
