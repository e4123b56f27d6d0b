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


# ---------------------------------------------------------------- test lanes
#
# Markers (registered in pyproject.toml): `sumo` starts a SUMO process or libsumo simulation,
# `cli` runs the `sfem-sumo` command in a subprocess, `wheel` builds a wheel, `train` runs the
# training loop; each of them implies `slow`. The quick lane is `pytest -m "not slow"`.
# `_lane_guard` makes the markers checkable: a test that starts SUMO through the simulator
# handle, or launches a SUMO tool, the CLI or a wheel build through `subprocess`, or runs a
# training epoch, without the marker for it fails and says which marker to add.

IMPLY_SLOW = ("sumo", "cli", "wheel", "train")
SUMO_TOOLS = {"sumo", "sumo-gui", "netconvert", "netgenerate", "duarouter", "jtrrouter", "od2trips", "polyconvert"}


def mark_slow(items) -> None:
    """Add ``slow`` to every item marked sumo, cli, wheel or train."""
    for item in items:
        if any(item.get_closest_marker(name) for name in IMPLY_SLOW) and not item.get_closest_marker("slow"):
            item.add_marker(pytest.mark.slow)


def pytest_collection_modifyitems(config, items):
    mark_slow(items)


def _launch_kind(args) -> str | None:
    """Which marker a subprocess command line needs (None: none)."""
    argv = [str(a) for a in ([args] if isinstance(args, (str, os.PathLike)) else list(args))]
    if not argv:
        return None
    text = " ".join(argv)
    if Path(argv[0]).name in SUMO_TOOLS or "randomTrips" in text:
        return "sumo"
    if Path(argv[0]).name == "sfem-sumo" or "sfem_sumo.cli" in text or any(
        a == "-m" and b == "sfem_sumo" for a, b in zip(argv, argv[1:])
    ):  # (other `-m sfem_sumo.X` modules, such as the run's worker process, are not the CLI)
        return "cli"
    if " wheel " in f" {text} " or "bdist_wheel" in text or " -m build" in text:
        return "wheel"
    if "libsumo.start" in text or "traci.start" in text:  # Python code that starts a simulation
        return "sumo"
    return None


@pytest.fixture(autouse=True)
def _lane_guard(request, monkeypatch):
    import subprocess

    def need(kind: str, what: str) -> None:
        if not request.node.get_closest_marker(kind):
            pytest.fail(f"{request.node.nodeid} {what} but is not marked: add @pytest.mark.{kind} "
                        f"(tests/conftest.py, 'test lanes')", pytrace=False)

    real_popen = subprocess.Popen

    class GuardedPopen(real_popen):
        def __init__(self, args, *rest, **kw):
            kind = _launch_kind(args)
            if kind:
                need(kind, f"launches {kind!r} work in a subprocess ({str(args)[:80]})")
            super().__init__(args, *rest, **kw)

    monkeypatch.setattr(subprocess, "Popen", GuardedPopen)

    from sfem_sumo.sim import simulator

    real_start = simulator.Simulator.start

    def start(self, *a, **kw):
        need("sumo", "starts SUMO")
        return real_start(self, *a, **kw)

    monkeypatch.setattr(simulator.Simulator, "start", start)
    import sfem_sumo.train as train_module

    real_epoch = train_module.train_one_epoch

    def epoch(*a, **kw):
        need("train", "runs a training epoch")
        return real_epoch(*a, **kw)

    monkeypatch.setattr(train_module, "train_one_epoch", epoch)
