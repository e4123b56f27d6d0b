"""HistoryBuffer, step-length rules, sumocfg parsing, seed/split parsing (no SUMO started)."""

from __future__ import annotations

import numpy as np
import pytest

from sfem_sumo.errors import UserError
from sfem_sumo.generate import assign_splits, parse_seeds, parse_split
from sfem_sumo.sim import (
    HistoryBuffer,
    SimConfig,
    Snapshot,
    divides_tick,
    read_sumocfg,
    resolve_step_length,
)


def snap(tick: int, tracks: list[int], classes: list[int] | None = None) -> Snapshot:
    """Snapshot whose track t sits at (t * 100 + tick, -t)."""
    t = np.asarray(tracks, dtype=np.int64)
    xy = np.stack([t * 100.0 + tick, -t.astype(float)], axis=1).reshape(-1, 2)
    cls = np.asarray(classes if classes is not None else [0] * len(tracks), dtype=np.int64)
    return Snapshot(
        time=0.4 * (tick + 1),
        tick=tick,
        agent_ids=np.asarray([f"a{x}" for x in tracks], dtype=object),
        is_person=np.zeros(len(tracks), dtype=bool),
        track_ids=t,
        xy=xy,
        speed=np.zeros(len(tracks)),
        heading=np.zeros(len(tracks)),
        class_id=cls,
    )


def test_history_returns_only_tracks_with_enough_ticks_oldest_first():
    buf = HistoryBuffer(max_length=4)
    buf.update(snap(0, [1, 2], [0, 2]))
    buf.update(snap(1, [2, 1], [2, 0]))  # order in the snapshot does not matter
    buf.update(snap(2, [1, 3], [0, 1]))  # track 2 left, track 3 new
    h = buf.get(3)
    assert h.track_ids.tolist() == [1]
    assert h.xy.shape == (1, 3, 2)
    assert h.xy[0].tolist() == [[100.0, -1.0], [101.0, -1.0], [102.0, -1.0]]
    assert h.class_id.tolist() == [0]
    assert h.agent_ids.tolist() == ["a1"]
    h1 = buf.get(1)
    assert h1.track_ids.tolist() == [1, 3]
    assert h1.xy[:, 0].tolist() == [[102.0, -1.0], [302.0, -3.0]]
    assert h1.class_id.tolist() == [0, 1]
    buf.update(snap(3, [1, 2]))  # track 2 is back but was forgotten: history restarts
    assert buf.get(2).track_ids.tolist() == [1]


def test_history_ring_wraps_and_keeps_last_positions():
    buf = HistoryBuffer(max_length=4)
    for tick in range(10):
        buf.update(snap(tick, [5]))
    h = buf.get(4)
    assert h.tick == 9
    assert h.xy[0, :, 0].tolist() == [506.0, 507.0, 508.0, 509.0]
    assert buf.get(2).xy[0, :, 0].tolist() == [508.0, 509.0]


def test_history_gap_in_ticks_resets():
    buf = HistoryBuffer(max_length=8)
    for tick in range(3):
        buf.update(snap(tick, [1]))
    buf.update(snap(5, [1]))  # ticks 3, 4 missing
    assert len(buf.get(2)) == 0
    assert buf.get(1).xy[0, 0].tolist() == [105.0, -1.0]


def test_history_empty_and_bad_length():
    buf = HistoryBuffer(max_length=3)
    assert buf.get(2).xy.shape == (0, 2, 2)
    buf.update(Snapshot.empty(tick=0))
    assert len(buf.get(1)) == 0
    with pytest.raises(ValueError):
        buf.get(4)
    with pytest.raises(ValueError):
        HistoryBuffer(0)


@pytest.mark.parametrize("step, ok", [(0.1, True), (0.2, True), (0.4, True), (0.05, True),
                                      (0.3, False), (1.0, False), (0.8, False), (0.0, False),
                                      (-0.1, False), (0.15, False)])
def test_divides_tick(step, ok):
    assert divides_tick(step) is ok


def _cfg(tmp_path, step=None, net=True):
    if net:
        (tmp_path / "n.net.xml").write_text("<net/>")
    t = f'<time><step-length value="{step}"/><end value="50"/></time>' if step else ""
    p = tmp_path / "x.sumocfg"
    p.write_text(f'<configuration><input><net-file value="n.net.xml"/></input>{t}</configuration>')
    return p


def test_step_length_kept_overridden_or_chosen(tmp_path):
    p = _cfg(tmp_path, step=0.1)
    info = read_sumocfg(p)
    assert (info.step_length, info.end, info.begin) == (0.1, 50.0, 0.0)
    assert info.net_file == (tmp_path / "n.net.xml").resolve()
    assert resolve_step_length(SimConfig(p), info) == (0.1, False)
    assert resolve_step_length(SimConfig(p, step_length=0.2), info) == (0.2, True)
    p3 = _cfg(tmp_path, step=0.3)
    assert resolve_step_length(SimConfig(p3), read_sumocfg(p3)) == (0.4, True)
    p1 = _cfg(tmp_path)  # SUMO default 1 s
    assert read_sumocfg(p1).step_length == 1.0
    assert resolve_step_length(SimConfig(p1), read_sumocfg(p1)) == (0.4, True)


def test_bad_config_values(tmp_path):
    with pytest.raises(UserError, match="cannot tick at 0.4"):
        SimConfig("x.sumocfg", step_length=0.3)
    with pytest.raises(UserError, match="TraCI"):
        SimConfig("x.sumocfg", gui=True)
    with pytest.raises(UserError, match="backend"):
        SimConfig("x.sumocfg", backend="socket")
    with pytest.raises(UserError, match="no such SUMO config"):
        read_sumocfg(tmp_path / "missing.sumocfg")
    bad = tmp_path / "bad.sumocfg"
    bad.write_text("<configuration><input>")
    with pytest.raises(UserError, match="malformed XML"):
        read_sumocfg(bad)
    with pytest.raises(UserError, match="net file .* does not exist"):
        read_sumocfg(_cfg(tmp_path, net=False))


def test_parse_seeds_and_split():
    assert parse_seeds("0:3") == (0, 1, 2)
    assert parse_seeds("4,1,9") == (4, 1, 9)
    for bad in ("3:3", "a:b", "1,1", "-1:2", ""):
        with pytest.raises(UserError):
            parse_seeds(bad)
    assert parse_split("0.8,0.1,0.1") == (0.8, 0.1, 0.1)
    assert parse_split("0.5:0.5:0") == (0.5, 0.5, 0.0)
    for bad in ("0.8,0.1", "0.5,0.5,0.5", "x,y,z", "-0.1,0.6,0.5"):
        with pytest.raises(UserError):
            parse_split(bad)


def test_assign_splits_is_deterministic_and_fills_every_split():
    assert assign_splits([2, 0, 1], (0.8, 0.1, 0.1)) == {0: "train", 1: "val", 2: "test"}
    got = assign_splits(range(10), (0.8, 0.1, 0.1))
    assert [got[s] for s in range(10)] == ["train"] * 8 + ["val", "test"]
    got = assign_splits(range(5), (0.6, 0.4, 0.0))
    assert [got[s] for s in range(5)] == ["train"] * 3 + ["val"] * 2


def test_command_line_for_gui_and_options(tmp_path):
    from sfem_sumo.sim import Simulator

    p = _cfg(tmp_path, step=0.1)
    sim = Simulator(SimConfig(p, backend="traci", gui=True, seed=7, extra_args=("--no-warnings", 1)))
    cmd = sim.command()
    assert cmd[0].endswith("sumo-gui")
    assert cmd[cmd.index("-c") + 1] == str(p.resolve())
    assert cmd[cmd.index("--step-length") + 1] == "0.1"
    assert cmd[cmd.index("--seed") + 1] == "7"
    assert cmd[-2:] == ["--no-warnings", "1"] and "--start" in cmd
    assert not sim.running
    assert Simulator(SimConfig(_cfg(tmp_path))).command()[0].endswith("sumo")


def test_importing_the_package_does_not_load_a_simulator():
    import subprocess
    import sys
    from pathlib import Path

    repo = Path(__file__).resolve().parents[1]
    code = (
        "import sys, sfem_sumo.sim, sfem_sumo.generate, sfem_sumo.commands.generate;"
        "bad = [m for m in ('libsumo', 'traci') if m in sys.modules];"
        "sys.exit(1 if bad else 0)"
    )
    proc = subprocess.run([sys.executable, "-c", code], cwd=repo, timeout=60)
    assert proc.returncode == 0
