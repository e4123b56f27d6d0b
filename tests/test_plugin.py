"""The plugin API: the documented example runs as written; the attached reader on libsumo."""

from __future__ import annotations

import os
import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

REPO = Path(__file__).resolve().parents[1]


def plugin_example() -> tuple[Path, str]:
    """The fenced code block after the line containing ``plugin-example`` (README.md first)."""
    for doc in (REPO / "README.md", REPO / "docs" / "run.md"):
        if not doc.is_file():
            continue
        text = doc.read_text(encoding="utf-8")
        idx = text.find("plugin-example")
        if idx < 0:
            continue
        m = re.compile(r"```[a-z]*\n(.*?)```", re.S).search(text, idx)
        assert m, f"{doc}: no fenced block after 'plugin-example'"
        return doc, m.group(1)
    raise AssertionError("no 'plugin-example' block in README.md or docs/run.md")


def test_example_is_short_and_uses_the_api():
    doc, code = plugin_example()
    assert "SFEMPredictor.attach" in code and ".step()" in code
    assert len([ln for ln in code.splitlines() if ln.strip()]) <= 14, doc


@pytest.fixture(scope="module")
def checkpoint(random_sumo_checkpoint):
    return random_sumo_checkpoint


@pytest.mark.sumo
def test_documented_example_runs(tmp_path, checkpoint):
    """Executes the exact block, in its own process (libsumo: one simulation per process)."""
    doc, code = plugin_example()
    probe = (
        "\nimport numpy as _np\n"
        "assert preds.mean.shape == (len(preds), 12, 2) and preds.samples.shape[1:] == (len(preds), 12, 2)\n"
        "assert len(preds) > 0 and _np.isfinite(preds.mean).all()\n"
        "print('EXAMPLE-OK', len(preds))\n"
    )
    script = tmp_path / "example.py"
    script.write_text(code + probe)
    env = dict(os.environ)
    if not (REPO / "model" / "sfem_gcn_sumo.pt").is_file():
        env["SFEM_SUMO_CHECKPOINT"] = str(checkpoint)  # the trained default is not there yet
    env.setdefault("OMP_NUM_THREADS", "1")
    res = subprocess.run([sys.executable, str(script)], cwd=REPO, env=env, capture_output=True, text=True, timeout=120)
    assert res.returncode == 0, f"{doc}: example failed\n{res.stdout[-2000:]}\n{res.stderr[-3000:]}"
    assert "EXAMPLE-OK" in res.stdout


@pytest.mark.sumo
def test_attached_reader_matches_simulator_snapshots(checkpoint):
    """The plugin sees the same agents and track ids as the project's own Simulator."""
    from sfem_sumo.plugin import SFEMPredictor
    from sfem_sumo.predict import Predictor
    from sfem_sumo.sim import SimConfig, Simulator

    cfg = REPO / "sumo_scenarios" / "crossroads" / "crossroads.sumocfg"
    with Simulator(SimConfig(cfg, seed=3, road_context=True)) as sim:
        ref = [sim.step() for _ in range(30)]
    with Simulator(SimConfig(cfg, seed=3)) as sim:  # the user's loop, the plugin only reads
        p = SFEMPredictor.attach(sim.module, predictor=Predictor.from_checkpoint(checkpoint, samples=2), road_context=True)
        module = sim.module
        got = []
        for _ in range(30):
            module.simulationStep(round(module.simulation.getTime() + 0.4, 6))
            pred = p.step()
            got.append(p.last)
        assert p.step() is pred  # a second call in the same tick returns the same predictions
    for a, b in zip(ref, got):
        assert list(a.agent_ids) == list(b.agent_ids)
        assert np.array_equal(a.track_ids, b.track_ids) and np.allclose(a.xy, b.xy)
        assert np.array_equal(a.class_id, b.class_id)
        # with road context the plugin reads the same context as the project's Simulator
        assert b.road is not None
        np.testing.assert_array_equal(a.road.lane_index, b.road.lane_index)
        np.testing.assert_array_equal(a.road.paths, b.road.paths)
        np.testing.assert_array_equal(a.road.signal_state, b.road.signal_state)
    assert len(pred) > 0 and pred.samples.shape == (2, len(pred), 12, 2)
    assert set(pred.track_ids) <= set(got[-1].track_ids.tolist())


@pytest.mark.sumo
def test_the_shipped_checkpoint_gets_road_context_in_the_plugin_by_default():
    """The shipped checkpoint has a road head, so attach() reads road context unless told not to,
    and the agents on lanes get the head's modes."""
    from sfem_sumo.plugin import SFEMPredictor
    from sfem_sumo.sim import SimConfig, Simulator

    cfg = REPO / "sumo_scenarios" / "crossroads" / "crossroads.sumocfg"
    with Simulator(SimConfig(cfg, seed=3)) as sim:
        p = SFEMPredictor.attach(sim.module, samples=2)
        module = sim.module
        for _ in range(40):
            module.simulationStep(round(module.simulation.getTime() + 0.4, 6))
            pred = p.step()
        assert p.last.road is not None and len(pred) > 0
        off = SFEMPredictor.attach(sim.module, samples=2, road_context=False)
        module.simulationStep(round(module.simulation.getTime() + 0.4, 6))
        assert off.step() is not None and off.last.road is None
