"""The test lanes' guard (tests/conftest.py): work that needs a marker fails a test without it."""

from __future__ import annotations

import subprocess
import sys

import pytest
from conftest import _launch_kind, mark_slow


@pytest.mark.parametrize("argv, kind", [
    (["/x/bin/sumo", "-c", "a.sumocfg"], "sumo"),
    (["netconvert", "-n", "n.nod.xml"], "sumo"),
    ([sys.executable, "/x/tools/randomTrips.py", "-n", "net.xml"], "sumo"),
    ([sys.executable, "-m", "sfem_sumo.cli", "evaluate"], "cli"),
    ([sys.executable, "-m", "sfem_sumo", "run"], "cli"),
    (["/venv/bin/sfem-sumo", "run", "x.sumocfg"], "cli"),
    ([sys.executable, "-m", "sfem_sumo.pipeline.worker", "14", "17"], None),
    ([sys.executable, "-m", "pip", "wheel", ".", "--no-deps"], "wheel"),
    ([sys.executable, "-c", "import libsumo; libsumo.start(['sumo'])"], "sumo"),
    ([sys.executable, "-c", "import sys; bad = [m for m in ('libsumo', 'traci') if m in sys.modules]"], None),
    ([sys.executable, "-m", "venv", "/tmp/v"], None),
    (["chromium", "--headless"], None),
])
def test_launch_kind(argv, kind):
    assert _launch_kind(argv) == kind


def test_unmarked_sumo_start_fails_before_starting():
    from sfem_sumo.sim.simulator import Simulator

    with pytest.raises(pytest.fail.Exception, match=r"add @pytest.mark.sumo"):
        Simulator.start(object())  # the guard fires before the real start would touch its argument


def test_unmarked_cli_subprocess_fails_before_spawning():
    with pytest.raises(pytest.fail.Exception, match=r"add @pytest.mark.cli"):
        subprocess.run([sys.executable, "-m", "sfem_sumo.cli", "--help"], capture_output=True)


def test_unmarked_training_epoch_fails():
    from sfem_sumo import train

    with pytest.raises(pytest.fail.Exception, match=r"add @pytest.mark.train"):
        train.train_one_epoch(None, None, None)


@pytest.mark.cli
def test_marked_cli_subprocess_runs():
    proc = subprocess.run([sys.executable, "-m", "sfem_sumo.cli", "--help"], capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0 and "run" in proc.stdout


class _Item:
    """The two methods of a collected test item that ``mark_slow`` uses."""

    def __init__(self, *names):
        self.names = set(names)

    def get_closest_marker(self, name):
        return name if name in self.names else None

    def add_marker(self, mark):
        self.names.add(mark.name)


def test_markers_imply_slow(request):
    assert request.node.get_closest_marker("slow") is None  # this test is in the quick lane
    items = [_Item("cli"), _Item("sumo", "slow"), _Item("wheel"), _Item("train"), _Item(), _Item("parametrize")]
    mark_slow(items)
    assert [("slow" in i.names) for i in items] == [True, True, True, True, False, False]
