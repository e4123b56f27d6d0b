"""The package ships its default checkpoint and scenarios: a wheel installed in a fresh venv runs
``sfem-sumo run`` (and ``sweep``) on a scenario outside the repository, from any folder."""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest

from sfem_sumo import resources

REPO = Path(__file__).resolve().parents[1]


def test_checkout_paths_and_env_override(monkeypatch):
    monkeypatch.delenv("SFEM_SUMO_CHECKPOINT", raising=False)
    assert resources.default_checkpoint() == REPO / "model" / "sfem_gcn_sumo.pt"
    assert resources.model_card() == REPO / "model" / "sfem_gcn_sumo.md"
    assert resources.scenarios_dir() == REPO / "sumo_scenarios"
    assert resources.bundled_scenarios() == {
        p.stem: p for p in sorted((REPO / "sumo_scenarios").glob("*/*.sumocfg"))
    }
    monkeypatch.setenv("SFEM_SUMO_CHECKPOINT", "/elsewhere/x.pt")
    assert resources.default_checkpoint() == Path("/elsewhere/x.pt")


def test_closed_loop_and_plugin_use_the_same_default(monkeypatch):
    from sfem_sumo.closed_loop import default_checkpoint

    monkeypatch.delenv("SFEM_SUMO_CHECKPOINT", raising=False)
    assert default_checkpoint() == resources.default_checkpoint()


def _run(cmd: list[str], cwd: Path, timeout: float, env: dict | None = None) -> subprocess.CompletedProcess:
    proc = subprocess.run(cmd, cwd=cwd, env=env, capture_output=True, text=True, timeout=timeout)
    assert proc.returncode == 0, f"{' '.join(map(str, cmd))} failed:\n{proc.stdout[-3000:]}\n{proc.stderr[-3000:]}"
    return proc


@pytest.mark.wheel
@pytest.mark.cli
@pytest.mark.slow
@pytest.mark.sumo
def test_wheel_in_a_fresh_venv_runs_from_any_folder(tmp_path):
    # 1. a wheel, built as `pip install .` would (build isolation: setuptools from the index)
    dist = tmp_path / "dist"
    _run([sys.executable, "-m", "pip", "wheel", str(REPO), "--no-deps", "-q", "-w", str(dist)], tmp_path, 600)
    (wheel,) = dist.glob("sfem_sumo-*.whl")
    with zipfile.ZipFile(wheel) as z:
        names = set(z.namelist())
        assert z.read("sfem_sumo/_bundled/model/sfem_gcn_sumo.pt") == (REPO / "model/sfem_gcn_sumo.pt").read_bytes()
        assert z.read("sfem_sumo/_bundled/model/sfem_gcn_sumo.md") == (REPO / "model/sfem_gcn_sumo.md").read_bytes()
    for cfg in (REPO / "sumo_scenarios").glob("*/*.sumocfg"):
        assert f"sfem_sumo/_bundled/scenarios/{cfg.parent.name}/{cfg.name}" in names
    assert not any(n.startswith(("model/", "sumo_scenarios/", "tests/")) for n in names)

    # 2. a fresh venv without the system's packages; torch==2.13.0 first (the CPU wheel)
    venv = tmp_path / "venv"
    _run([sys.executable, "-m", "venv", str(venv)], tmp_path, 300)
    py = venv / "bin" / "python"
    _run([str(py), "-m", "pip", "install", "-q", "torch==2.13.0", str(wheel)], tmp_path, 1200)

    # 3. a user's folder with their own copy of a bundled scenario, no repository in sight
    user = tmp_path / "user"
    user.mkdir()
    shutil.copytree(REPO / "sumo_scenarios" / "crossroads", user / "my_junction")
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "SFEM_SUMO_CHECKPOINT")}
    exe = str(venv / "bin" / "sfem-sumo")
    _run([exe, "run", "my_junction/crossroads.sumocfg", "--duration", "8", "--out", "out", "--quiet"], user, 600, env)
    doc = json.loads((user / "out" / "metrics.json").read_text())
    assert doc["status"] == "completed" and doc["counts"]["predictions_made"] > 0
    ck = Path(doc["checkpoint"])
    assert ck.name == "sfem_gcn_sumo.pt" and "site-packages" in ck.parts and REPO not in ck.parents
    assert (user / "out" / "report.html").is_file()

    # 4. the installed package finds its bundled scenarios, and sweep runs there too
    code = "from sfem_sumo.resources import bundled_scenarios as b; print(','.join(sorted(b())))"
    listed = _run([str(py), "-c", code], user, 120, env).stdout.strip()
    assert listed == ",".join(sorted(p.stem for p in (REPO / "sumo_scenarios").glob("*/*.sumocfg")))
    _run([exe, "sweep", "my_junction/crossroads.sumocfg", "--seeds", "0:1", "--duration", "4", "--samples", "2",
          "--out", "sw", "--no-progress"], user, 600, env)
    assert json.loads((user / "sw" / "sweep.json").read_text())["n_completed"] == 1


@pytest.mark.cli
def test_output_piped_into_a_closed_reader_ends_quietly(tmp_path, sdd_dir):
    """``sfem-sumo evaluate … | head -1``: the reader closes the pipe; the command stops without
    a BrokenPipe traceback, with the shell's 141 (128 + SIGPIPE) convention."""
    data = tmp_path / "data"
    data.mkdir()
    src = sorted((sdd_dir / "test").glob("*.txt"))[0]
    (data / src.name).symlink_to(src.resolve())
    repo = Path(__file__).resolve().parents[1]
    cmd = [sys.executable, "-m", "sfem_sumo.cli", "evaluate", "--checkpoint", str(repo / "model" / "sfem_gcn_sdd_paper.pt"),
           "--data", str(data), "--seeds", "1", "--samples", "2"]
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, cwd=repo)
    proc.stdout.close()  # the reader is gone before anything is written
    _, err = proc.communicate(timeout=300)
    assert b"Traceback" not in err and b"BrokenPipe" not in err, err[-500:]
    assert proc.returncode == 141


def test_pyarrow_is_pinned_to_the_libarrow_libsumo_is_built_against():
    """libsumo warns at import when pyarrow's major.minor differs from its build's libarrow."""
    import tomllib

    libsumo = pytest.importorskip("libsumo")
    so = libsumo.simulation.getParameter("", "buildConfig.ARROW_SO_VERSION")  # e.g. "2300" = 23.0
    major, minor = int(so[:-2]), int(so[-2:])
    deps = tomllib.loads((REPO / "pyproject.toml").read_text())["project"]["dependencies"]
    assert f"pyarrow>={major}.{minor},<{major}.{minor + 1}" in deps
