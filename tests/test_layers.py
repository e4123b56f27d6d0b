"""Layering: the data layer never imports the checkpoint layer, and the time grid has one home."""

from __future__ import annotations

import ast
import inspect

from conftest import REPO

from sfem_sumo import constants


def _imports(path) -> set[str]:
    tree = ast.parse(path.read_text(encoding="utf-8"))
    out = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom) and node.module:
            out.add(node.module)
        elif isinstance(node, ast.Import):
            out.update(a.name for a in node.names)
    return out


def test_data_layer_does_not_import_the_checkpoint_layer():
    files = sorted((REPO / "sfem_sumo" / "data").glob("*.py"))
    assert files
    for path in files:
        assert "sfem_sumo.checkpoint" not in _imports(path), f"{path.name} imports sfem_sumo.checkpoint"


def test_dataspec_lives_in_the_data_layer():
    from sfem_sumo.checkpoint import DataSpec as from_checkpoint
    from sfem_sumo.data.spec import DataSpec

    assert from_checkpoint is DataSpec and DataSpec.__module__ == "sfem_sumo.data.spec"


def test_tick_and_horizon_have_one_home():
    from sfem_sumo import predict, scoring
    from sfem_sumo.data.windows import WindowConfig
    from sfem_sumo.report import inputs
    from sfem_sumo.safety.control import TrafficStats
    from sfem_sumo.sim import config

    assert (constants.TICK_SECONDS, constants.OBS_STEPS, constants.HORIZON_STEPS) == (0.4, 8, 12)
    assert config.TICK_SECONDS is constants.TICK_SECONDS and inputs.DT is constants.TICK_SECONDS
    assert scoring.HORIZON == constants.HORIZON_STEPS and inputs.OBS_STEPS == constants.OBS_STEPS
    defaults = inspect.signature(predict.Predictor.__init__).parameters
    assert defaults["horizon"].default == constants.HORIZON_STEPS
    assert defaults["tick_seconds"].default == constants.TICK_SECONDS
    assert defaults["obs_ticks"].default == constants.OBS_STEPS
    assert (WindowConfig().obs_len, WindowConfig().pred_len) == (constants.OBS_STEPS, constants.HORIZON_STEPS)
    assert inspect.signature(TrafficStats.__init__).parameters["dt"].default == constants.TICK_SECONDS
    from sfem_sumo.safety.conflicts import ConflictConfig

    assert ConflictConfig().dt == constants.TICK_SECONDS
