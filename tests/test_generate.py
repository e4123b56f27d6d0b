"""``sfem-sumo generate`` on a user network (default 1 s step) and on the bundled scenarios."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from sfem_sumo.classes import CLASS_NAMES
from sfem_sumo.cli import main
from sfem_sumo.data.trajectories import read_trajectory_file

try:
    from conftest_sumo import build_net, write_cfg
except ImportError:  # tests/ as a package
    from tests.conftest_sumo import build_net, write_cfg

pytestmark = [pytest.mark.sumo, pytest.mark.cli]

REPO = Path(__file__).resolve().parents[1]

#: Flows with a per-second probability: SUMO's --seed changes who departs when.
FLOW_ROUTES = """<routes>
    <vType id="car" vClass="passenger"/>
    <vType id="bike" vClass="bicycle"/>
    <vType id="bus" vClass="bus"/>
    <personFlow id="w" begin="0" end="60" probability="0.3"><walk from="ab" to="bc"/></personFlow>
    <flow id="c" type="car" from="ab" to="bc" begin="0" end="60" probability="0.3"/>
    <flow id="b" type="bike" from="ab" to="bc" begin="0" end="60" probability="0.2"/>
    <flow id="bus" type="bus" from="ab" to="bc" begin="0" end="60" period="20"/>
</routes>
"""


@pytest.fixture(scope="module")
def user_cfg(tmp_path_factory):
    folder = tmp_path_factory.mktemp("usernet")
    build_net(folder)
    return write_cfg(folder, routes=FLOW_ROUTES, name="user", additional=None)  # 1 s default


def gen(*args: str) -> int:
    return main(["generate", *map(str, args), "--no-progress"])


def test_user_config_default_step_seeds_meta_and_resume(user_cfg, tmp_path, capsys):
    out = tmp_path / "out"
    assert gen(user_cfg, "--seeds", "0:2", "--out", out, "--duration", "40", "--jobs", "2") == 0
    files = sorted(p.name for p in out.glob("*.txt"))
    assert files == ["seed_0000.txt", "seed_0001.txt"]
    meta = json.loads((out / "meta.json").read_text())
    assert meta["units"] == "m" and meta["time_step"] == 0.4
    assert meta["seeds"] == [0, 1] and meta["split"] is None
    assert meta["scenario"] == "user" and meta["duration_s"] == 40.0
    assert meta["sumo_step_length"] == 0.4  # 1 s overridden
    assert meta["sumo_version"] == "1.28.0"
    data = {}
    for name in files:
        t = read_trajectory_file(out / name)
        data[name] = t
        assert t.frame.min() >= 0 and t.frame.max() == 99  # 40 s = 100 ticks of 0.4 s
        present = {CLASS_NAMES[c] for c in np.unique(t.class_id)}
        assert present == {"Pedestrian", "Biker", "Car", "Bus"}
        stats = meta["files"][name]
        assert sum(stats["rows"].values()) == len(t)
        assert stats["tracks"]["Bus"] == 2  # period 20 s over 40 s: departs at 0 and 20
        assert sum(stats["tracks"].values()) == len(np.unique(t.agent_id))
        # each (frame, track) once, and a track moves at most 25 m per tick
        key = t.frame * 100000 + t.agent_id
        assert len(np.unique(key)) == len(t)
        for a in np.unique(t.agent_id):
            sel = t.agent_id == a
            assert np.all(np.diff(t.frame[sel]) == 1)
            assert np.all(np.linalg.norm(np.diff(t.xy[sel], axis=0), axis=1) <= 25.0)
    total = meta["total"]["rows"]
    assert sum(total.values()) == sum(len(t) for t in data.values())
    a, b = data["seed_0000.txt"], data["seed_0001.txt"]
    assert len(a) != len(b) or not np.array_equal(a.xy, b.xy)  # seeds differ
    assert "wrote 2 files" in capsys.readouterr().out

    # rerun: finished seeds are skipped; --force reruns them (same seed, same content)
    before = {p: (out / p).stat().st_mtime_ns for p in files}
    content = (out / "seed_0000.txt").read_bytes()
    assert gen(user_cfg, "--seeds", "0:3", "--out", out, "--duration", "40") == 0
    assert {p: (out / p).stat().st_mtime_ns for p in files} == before
    assert (out / "seed_0002.txt").is_file()
    assert json.loads((out / "meta.json").read_text())["seeds"] == [0, 1, 2]
    os.utime(out / "seed_0000.txt", ns=(1, 1))
    assert gen(user_cfg, "--seeds", "0:1", "--out", out, "--duration", "40", "--force") == 0
    assert (out / "seed_0000.txt").stat().st_mtime_ns != 1
    assert (out / "seed_0000.txt").read_bytes() == content  # deterministic per seed


def test_split_writes_train_val_test(user_cfg, tmp_path):
    out = tmp_path / "split"
    args = (user_cfg, "--seeds", "0:3", "--out", out, "--duration", "8", "--split", "0.6,0.2,0.2")
    assert gen(*args, "--jobs", "2") == 0
    assert sorted(str(p.relative_to(out)) for p in out.rglob("*.txt")) == [
        "test/seed_0002.txt",
        "train/seed_0000.txt",
        "val/seed_0001.txt",
    ]
    meta = json.loads((out / "meta.json").read_text())
    assert meta["split"] == {"train": [0], "val": [1], "test": [2]}
    assert set(meta["files"]) == {"train/seed_0000.txt", "val/seed_0001.txt", "test/seed_0002.txt"}


def test_rerun_with_other_settings_is_refused_then_forced(user_cfg, tmp_path, capsys):
    out = tmp_path / "o"
    assert gen(user_cfg, "--seeds", "0:2", "--out", out, "--duration", "4") == 0
    assert gen(user_cfg, "--seeds", "0:2", "--out", out, "--duration", "8") == 2
    assert "other settings" in capsys.readouterr().err
    assert gen(user_cfg, "--seeds", "0:2", "--out", out, "--split", "0.5,0.5,0", "--duration", "4") == 2
    assert "another --split" in capsys.readouterr().err
    args = ("--seeds", "0:2", "--out", out, "--split", "0.5,0.5,0", "--duration", "8", "--force")
    assert gen(user_cfg, *args) == 0
    assert sorted(str(p.relative_to(out)) for p in out.rglob("*.txt")) == [
        "train/seed_0000.txt",
        "val/seed_0001.txt",
    ]
    assert read_trajectory_file(out / "val" / "seed_0001.txt").frame.max() == 19  # 8 s


BAD_EDGE = '<routes><vehicle id="v" depart="0"><route edges="ab zz"/></vehicle></routes>'


@pytest.mark.parametrize(
    "case, expect",
    [
        ("missing", "no such SUMO config file"),
        ("malformed", "malformed XML"),
        ("missing_edge", "zz"),
        ("step", "cannot tick at 0.4"),
        ("seeds", "selects no seed"),
    ],
)
def test_bad_input_is_one_line_and_exit_2(user_cfg, tmp_path, capsys, case, expect):
    cfg = user_cfg
    extra = []
    seeds = "0:1"
    if case == "missing":
        cfg = tmp_path / "nope.sumocfg"
    elif case == "malformed":
        cfg = tmp_path / "bad.sumocfg"
        cfg.write_text("<configuration><input><net-file value='x'/>")
    elif case == "missing_edge":
        cfg = write_cfg(user_cfg.parent, routes=BAD_EDGE, name="badedge", additional=None)
    elif case == "step":
        extra = ["--step-length", "0.3"]
    elif case == "seeds":
        seeds = "3:1"
    rc = gen(cfg, "--seeds", seeds, "--out", tmp_path / "o", "--duration", "4", *extra)
    err = capsys.readouterr().err.strip().splitlines()
    assert rc == 2
    assert err[-1].startswith("sfem-sumo: error: ") and expect in err[-1]
    assert not any("Traceback" in line for line in err)
    assert not list((tmp_path / "o").glob("*.txt")) if (tmp_path / "o").exists() else True


def test_bad_route_via_subprocess(user_cfg, tmp_path):
    cfg = write_cfg(user_cfg.parent, routes=BAD_EDGE, name="badedge_sub", additional=None)
    env = dict(os.environ, PYTHONPATH=str(REPO))
    proc = subprocess.run(
        [sys.executable, "-m", "sfem_sumo.cli", "generate", str(cfg), "--seeds", "0:1",
         "--out", str(tmp_path / "o"), "--no-progress"],
        capture_output=True, text=True, env=env, timeout=60,
    )
    assert proc.returncode == 2
    assert "Traceback" not in proc.stderr
    last = proc.stderr.strip().splitlines()[-1]
    assert last.startswith("sfem-sumo: error: badedge_sub.sumocfg") and "'zz'" in last


@pytest.mark.slow
def test_ctrl_c_keeps_finished_seeds_and_a_rerun_completes(tmp_path):
    """Also the done-when check: bundled crossroads, seeds 0:3, all four classes in each file."""
    import signal
    import time

    cfg = REPO / "sumo_scenarios" / "crossroads" / "crossroads.sumocfg"
    out = tmp_path / "intr"
    args = ["generate", str(cfg), "--seeds", "0:3", "--out", str(out), "--duration", "100",
            "--no-progress"]
    code = ("import signal, sys; signal.signal(signal.SIGINT, signal.default_int_handler);"
            "from sfem_sumo.cli import main; sys.exit(main(sys.argv[1:]))")
    env = dict(os.environ, PYTHONPATH=str(REPO))
    proc = subprocess.Popen([sys.executable, "-c", code, *args], env=env, text=True,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, start_new_session=True)
    deadline = time.monotonic() + 60
    while not (out / "seed_0000.txt").exists() and time.monotonic() < deadline:
        time.sleep(0.05)
    os.killpg(proc.pid, signal.SIGINT)  # Ctrl-C reaches the whole process group
    _, err = proc.communicate(timeout=60)
    assert proc.returncode == 130
    assert err.strip().splitlines()[-1] == "sfem-sumo: interrupted" and "Traceback" not in err
    done = sorted(p.name for p in out.glob("*.txt"))
    assert done[0] == "seed_0000.txt" and len(done) < 3
    mtime = (out / "seed_0000.txt").stat().st_mtime_ns
    assert main(args) == 0
    assert sorted(p.name for p in out.glob("*.txt")) == [f"seed_000{i}.txt" for i in range(3)]
    assert (out / "seed_0000.txt").stat().st_mtime_ns == mtime
    for p in sorted(out.glob("*.txt")):
        present = {CLASS_NAMES[c] for c in np.unique(read_trajectory_file(p).class_id)}
        assert {"Pedestrian", "Biker", "Car", "Bus"} <= present, p
