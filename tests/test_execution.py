"""The execution layer: local pool outcomes, no orphan workers, Ray gives the local results."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from sfem_sumo.errors import UserError
from sfem_sumo.execution import EngineConfig, describe_error, run_tasks


def square_or_fail(x: int) -> int:
    """A task: x*x, a UserError for 2, a ValueError for 3."""
    if x == 2:
        raise UserError("bad item 2")
    if x == 3:
        raise ValueError("boom\n  at  line 3")
    return x * x


def _outcomes(engine: EngineConfig) -> list[tuple]:
    return sorted((o.index, o.value, o.error, o.ok) for o in run_tasks(square_or_fail, [0, 1, 2, 3, 4], engine))


EXPECTED = [
    (0, 0, None, True), (1, 1, None, True), (2, None, "bad item 2", False),
    (3, None, "ValueError: boom at line 3", False), (4, 16, None, True),
]


def test_local_outcomes_values_and_errors():
    assert _outcomes(EngineConfig("local", jobs=2)) == EXPECTED


def test_no_items_runs_nothing():
    assert list(run_tasks(square_or_fail, [], EngineConfig())) == []


def test_engine_config_rejects_bad_options():
    with pytest.raises(UserError, match="--engine 'spark'"):
        EngineConfig("spark")
    with pytest.raises(UserError, match="--jobs 0"):
        EngineConfig(jobs=0)
    with pytest.raises(UserError, match="--address needs --engine ray"):
        EngineConfig("local", address="auto")


def test_describe_error_is_one_line():
    assert describe_error(UserError("a.sumocfg: no\nsuch file")) == "a.sumocfg: no such file"
    assert describe_error(KeyError("k")) == "KeyError: 'k'"
    assert describe_error(RuntimeError()) == "RuntimeError"


def _alive(pid: int) -> bool:
    """True while ``pid`` exists and is not a zombie."""
    try:
        state = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0]
    except (FileNotFoundError, ProcessLookupError, IndexError):
        return False
    return state != "Z"


def _wait(cond, timeout: float) -> bool:
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        if cond():
            return True
        time.sleep(0.1)
    return cond()


POOL_PARENT = """
import os, sys, time
from sfem_sumo.execution import EngineConfig, run_tasks

def sleeper(path):
    with open(path + ".part", "w") as f:
        f.write(str(os.getpid()))
    os.replace(path + ".part", path)
    time.sleep(300)

if __name__ == "__main__":
    folder = sys.argv[1]
    for _ in run_tasks(sleeper, [os.path.join(folder, f"w{i}") for i in range(2)], EngineConfig(jobs=2)):
        pass
"""


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="reads /proc")
def test_killing_the_parent_ends_every_worker(tmp_path):
    script = tmp_path / "parent.py"
    script.write_text(POOL_PARENT)
    parent = subprocess.Popen([sys.executable, str(script), str(tmp_path)])
    try:
        files = [tmp_path / "w0", tmp_path / "w1"]
        assert _wait(lambda: all(f.is_file() for f in files), 120), "the workers did not start"
        pids = [int(f.read_text()) for f in files]
        assert all(_alive(p) for p in pids) and parent.pid not in pids
        parent.send_signal(signal.SIGKILL)
        parent.wait()
        assert _wait(lambda: not any(_alive(p) for p in pids), 15), f"orphan workers {pids}"
    finally:
        parent.kill()


WATCHED_CHILD = """
import sys, time
import sfem_sumo.execution as ex
ex._set_parent_death_signal = lambda: False  # only the watchdog is left
ex.worker_init(int(sys.argv[1]), interval=0.1)
time.sleep(300)
"""
MIDDLE = """
import subprocess, sys, os, time
child = subprocess.Popen([sys.executable, sys.argv[1], str(os.getpid())])
with open(sys.argv[2] + ".part", "w") as f:
    f.write(str(child.pid))
os.replace(sys.argv[2] + ".part", sys.argv[2])
time.sleep(300)
"""


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="reads /proc")
def test_watchdog_alone_ends_a_worker_whose_parent_died(tmp_path):
    (tmp_path / "child.py").write_text(WATCHED_CHILD)
    (tmp_path / "middle.py").write_text(MIDDLE)
    pid_file = tmp_path / "child.pid"
    middle = subprocess.Popen([sys.executable, str(tmp_path / "middle.py"), str(tmp_path / "child.py"), str(pid_file)])
    try:
        assert _wait(pid_file.is_file, 60)
        child = int(pid_file.read_text())
        time.sleep(1.0)  # let the child reach its sleep
        assert _alive(child)
        middle.send_signal(signal.SIGKILL)
        middle.wait()
        assert _wait(lambda: not _alive(child), 10), "the watchdog did not end the worker"
    finally:
        middle.kill()


def test_worker_init_exits_when_the_parent_is_already_gone():
    code = "import sfem_sumo.execution as ex; ex.worker_init(1); import time; time.sleep(30)"
    # parent pid 1 is never this process's parent here (the test runner is)
    proc = subprocess.run([sys.executable, "-c", code], timeout=60)
    assert proc.returncode == 1


def pid_then_sleep(i: int) -> int:
    if i == 0:
        return os.getpid()
    time.sleep(300)
    return -1


def test_stopping_early_ends_the_running_workers():
    outcomes = run_tasks(pid_then_sleep, [0, 1], EngineConfig(jobs=2))
    first = next(outcomes)
    assert first.index == 0 and first.ok
    import multiprocessing

    children = [p.pid for p in multiprocessing.active_children()]
    outcomes.close()  # the sleeping task is cancelled, its worker ended
    assert _wait(lambda: not any(_alive(p) for p in children), 15)


@pytest.mark.slow  # starts a Ray cluster
def test_ray_gives_the_local_outcomes():
    pytest.importorskip("ray", reason="the ray extra is not installed (pip install 'sfem-sumo[ray]')")
    assert _outcomes(EngineConfig("ray", jobs=2)) == EXPECTED


def test_ray_missing_is_a_user_error(monkeypatch):
    import builtins

    real_import = builtins.__import__

    def no_ray(name, *args, **kwargs):
        if name == "ray":
            raise ImportError("No module named 'ray'")
        return real_import(name, *args, **kwargs)

    monkeypatch.setattr(builtins, "__import__", no_ray)
    monkeypatch.delitem(sys.modules, "ray", raising=False)
    with pytest.raises(UserError, match=r"pip install 'sfem-sumo\[ray\]'"):
        list(run_tasks(square_or_fail, [1], EngineConfig("ray")))




@pytest.mark.slow
@pytest.mark.sumo
def test_generate_on_ray_writes_the_local_files(tmp_path):
    pytest.importorskip("ray", reason="the ray extra is not installed (pip install 'sfem-sumo[ray]')")
    from sfem_sumo.generate import GenerateConfig, generate

    cfg = Path(__file__).resolve().parents[1] / "sumo_scenarios" / "crossroads" / "crossroads.sumocfg"
    files = {}
    for engine in ("local", "ray"):
        out = tmp_path / engine
        generate(GenerateConfig(cfg, seeds=(0, 1), out=out, duration=8.0, jobs=2, progress=False, engine=engine))
        files[engine] = {p.name: p.read_bytes() for p in sorted(out.glob("seed_*.txt"))}
    assert list(files["local"]) == ["seed_0000.txt", "seed_0001.txt"]
    assert files["ray"] == files["local"]
