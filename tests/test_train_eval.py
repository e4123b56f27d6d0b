"""End to end on a slice of SDD: train, resume, evaluate (JSON keys, samples file)."""

from __future__ import annotations

import json
import shutil

import numpy as np
import pytest

from sfem_sumo.cli import main
from sfem_sumo.errors import UserError
from sfem_sumo.metrics import METRIC_KEYS, agent_metrics

pytestmark = [pytest.mark.slow, pytest.mark.train]


@pytest.fixture()
def sdd_slice(tmp_path, sdd_dir):
    """Two small SDD videos: one for training, one for val/test."""
    tr, va = tmp_path / "train", tmp_path / "val"
    tr.mkdir()
    va.mkdir()
    shutil.copy(sdd_dir / "test" / "stan_quad_3.txt", tr)  # copies into tmp only, never the repo
    lines = (sdd_dir / "test" / "stan_coupa_0.txt").read_text().splitlines()[:3000]
    (va / "stan_coupa_0.txt").write_text("\n".join(lines) + "\n")
    return tr, va


def _killed_in_epoch_2(argv: list[str]) -> int:
    """``main(argv)`` with a Ctrl-C raised as epoch 2 starts; returns its exit code."""
    import sfem_sumo.train as train_mod

    calls = {"n": 0}
    real = train_mod.train_one_epoch

    def dying(*a, **k):
        calls["n"] += 1
        if calls["n"] == 2:
            raise KeyboardInterrupt
        return real(*a, **k)

    train_mod.train_one_epoch = dying
    try:
        return main(argv)
    finally:
        train_mod.train_one_epoch = real


def test_train_resume_evaluate(tmp_path, sdd_slice, capsys):
    tr, va = sdd_slice

    def cmd(name):
        out = tmp_path / f"{name}.pt"
        return out, ["train", "--data", str(tr), "--val", str(va), "--out", str(out), "--quiet",
                     "--cache-dir", str(tmp_path / "c"), "--epochs", "2"]

    out, straight_cmd = cmd("straight")
    assert main(straight_cmd) == 0
    straight = json.loads(out.with_name("straight.log.json").read_text())
    assert [r["epoch"] for r in straight] == [1, 2]

    # A run killed (Ctrl-C) during epoch 2 and rerun continues after epoch 1 and ends where the
    # uninterrupted run ended.
    killed, killed_cmd = cmd("killed")
    assert _killed_in_epoch_2(killed_cmd) == 130
    assert json.loads(killed.with_name("killed.log.json").read_text())[-1]["epoch"] == 1
    assert main(killed_cmd) == 0
    resumed = json.loads(killed.with_name("killed.log.json").read_text())
    assert [r["epoch"] for r in resumed] == [1, 2]
    assert resumed[-1]["val_nll"] == pytest.approx(straight[-1]["val_nll"], rel=1e-5)
    assert "resuming" in capsys.readouterr().out

    js, npz = tmp_path / "metrics.json", tmp_path / "samples.npz"
    assert main(["evaluate", "--checkpoint", str(out), "--data", str(va), "--samples", "4", "--seeds", "2",
                 "--json", str(js), "--save-samples", str(npz), "--cache-dir", str(tmp_path / "c")]) == 0
    result = json.loads(js.read_text())
    for key in ("n_windows", "n_agents", "params", "samples", "seeds", "units"):
        assert key in result
    assert set(METRIC_KEYS) <= set(result["overall"]) and result["units"] == "px"
    assert result["samples"] == 4 and result["seeds"] == 2
    for block in result["per_class"].values():
        assert set(METRIC_KEYS) <= set(block)
    # The saved arrays recompute the seed-0 metrics independently.
    z = np.load(npz)
    assert z["samples"].shape == (4, result["n_agents"], 12, 2) and z["observed"].shape[1:] == (8, 2)
    m = agent_metrics(z["samples"], z["mean"], z["truth"], z["window_id"], z["nll"])
    assert m["mADE"].mean() == pytest.approx(result["overall"]["mADE"]["values"][0], rel=1e-5)
    assert m["joint_mFDE"].mean() == pytest.approx(result["overall"]["joint_mFDE"]["values"][0], rel=1e-5)
    # Deterministic CV on the same windows, recomputed from the saved observations.
    obs, truth = z["observed"], z["truth"]
    for n in (1, 4):
        step = (obs[:, -1] - obs[:, -1 - n]) / n  # (A, 2)
        cv = obs[:, -1:] + step[:, None] * np.arange(1, 13)[None, :, None]
        ade = np.linalg.norm(cv - truth, axis=-1).mean()
        assert result["constant_velocity"][f"last_{n}"]["overall"]["ADE"] == pytest.approx(ade, rel=1e-4)
    assert "mean vs CV" in capsys.readouterr().out
    # --window-stride keeps every N-th window start
    js2 = tmp_path / "thin.json"
    assert main(["evaluate", "--checkpoint", str(out), "--data", str(va), "--samples", "2", "--seeds", "1",
                 "--window-stride", "3", "--json", str(js2), "--cache-dir", str(tmp_path / "c")]) == 0
    thin = json.loads(js2.read_text())
    assert thin["window_stride"] == 3 and 0 < thin["n_windows"] < result["n_windows"]


def test_learned_prior_is_fitted_once_frozen_and_a_resumed_run_equals_a_straight_one(tmp_path, sdd_slice, capsys):
    """A model with a learned prior: the prior stage runs before epoch 1, only in a fresh run; a
    run killed in epoch 2 resumes without refitting and ends where the uninterrupted one did."""
    import torch

    from sfem_sumo.checkpoint import load_checkpoint

    tr, va = sdd_slice

    def cmd(name):
        out = tmp_path / f"{name}.pt"
        return out, ["train", "--data", str(tr), "--val", str(va), "--out", str(out), "--quiet",
                     "--cache-dir", str(tmp_path / "c"), "--epochs", "2", "--prior-epochs", "2",
                     "--set", "txp_agent_kernel=1", "--set", "velocity_residual=true", "--set", "prior_net_hidden=8"]

    out, straight_cmd = cmd("straight")
    assert main(straight_cmd) == 0
    assert capsys.readouterr().out.count("fitting the learned prior") == 1
    straight = json.loads(out.with_name("straight.log.json").read_text())
    loaded = load_checkpoint(out)
    fit = loaded.info["prior_fit"]
    assert fit["epochs"] == 2 and fit["val_ADE"] <= fit["val_ADE_base"] * 1.0001

    killed, killed_cmd = cmd("killed")
    assert _killed_in_epoch_2(killed_cmd) == 130
    capsys.readouterr()
    assert main(killed_cmd) == 0
    out_text = capsys.readouterr().out
    assert "resuming" in out_text and "fitting the learned prior" not in out_text
    resumed = json.loads(killed.with_name("killed.log.json").read_text())
    assert resumed[-1]["val_nll"] == pytest.approx(straight[-1]["val_nll"], rel=1e-5)
    a, b = load_checkpoint(out).model.prior_net, load_checkpoint(killed).model.prior_net
    for pa, pb in zip(a.parameters(), b.parameters()):
        assert torch.equal(pa, pb)


def test_evaluate_rejects_a_file_that_is_not_a_checkpoint(tmp_path, sdd_slice, capsys):
    bad = tmp_path / "x.pt"
    bad.write_bytes(b"\x00garbage")
    assert main(["evaluate", "--checkpoint", str(bad), "--data", str(sdd_slice[1])]) == 2
    assert "not a readable sfem-sumo checkpoint" in capsys.readouterr().err


def test_a_state_from_before_a_new_model_option_resumes_with_its_default():
    """Run ids stored before an option existed (e.g. residual_steps) match the default config."""
    from sfem_sumo.nets.sfem_gcn import SFEMGCNConfig
    from sfem_sumo.train import _with_config_defaults

    cfg = SFEMGCNConfig(velocity_residual=True)
    old = {"train": {"epochs": 3}, "model": {k: v for k, v in cfg.to_dict().items() if k != "residual_steps"}}
    assert _with_config_defaults(old, cfg)["model"] == json.loads(json.dumps(cfg.to_dict()))
    assert _with_config_defaults(old, SFEMGCNConfig(velocity_residual=True, residual_steps=4))["model"] != \
        SFEMGCNConfig(velocity_residual=True, residual_steps=4).to_dict()  # a real difference stays one
    foreign = {"model": {"no_such_option": 1}}
    assert _with_config_defaults(foreign, cfg) == foreign


def test_set_overrides_are_typed_by_the_config():
    """--set values take the config field's type; lists for the per-class tuples; bad values are
    a UserError naming the option."""
    from sfem_sumo.commands.train import parse_overrides
    from sfem_sumo.nets.sfem_gcn import SFEMGCNConfig

    got = parse_overrides(SFEMGCNConfig, ["velocity_residual=true", "residual_steps=4", "interaction_radius=none",
                                          "prior_accel_damping=[0, 0.5, 0.5, 0.75, 0.25, 0]"])
    assert got == {"velocity_residual": True, "residual_steps": 4, "interaction_radius": None,
                   "prior_accel_damping": (0, 0.5, 0.5, 0.75, 0.25, 0)}
    assert SFEMGCNConfig(**got).prior_accel_damping == (0.0, 0.5, 0.5, 0.75, 0.25, 0.0)
    for bad in ("prior_mean_steps=4", "prior_mean_steps=[4,", "residual_steps=x", "nope=1"):
        with pytest.raises(UserError, match="--set"):
            parse_overrides(SFEMGCNConfig, [bad])


def test_a_diverged_training_stops_with_a_clear_error(tmp_path, sdd_slice, capsys):
    """A learning rate far too high turns the weights to NaN: the run stops in that epoch with
    a one-line error (exit 2) naming the epoch and what to change, instead of training on."""
    tr, va = sdd_slice
    out = tmp_path / "diverged.pt"
    code = main(["train", "--data", str(tr), "--val", str(va), "--out", str(out), "--quiet", "--cache-dir",
                 str(tmp_path / "c"), "--epochs", "3", "--lr", "1e9", "--clip-grad", "0"])
    err = capsys.readouterr().err
    assert code == 2
    assert "training diverged in epoch " in err and "--lr" in err and "Traceback" not in err
    logged = out.with_name("diverged.log.json")
    assert not logged.exists() or len(json.loads(logged.read_text())) < 3  # stopped, not trained on


def test_divergence_after_good_epochs_keeps_the_best_checkpoint(tmp_path, sdd_slice, capsys):
    import sfem_sumo.train as train_mod

    tr, va = sdd_slice
    out = tmp_path / "m.pt"
    real, calls = train_mod.train_one_epoch, {"n": 0}

    def nan_in_epoch_2(*a, **k):
        calls["n"] += 1
        loss = real(*a, **k)
        return float("nan") if calls["n"] == 2 else loss

    train_mod.train_one_epoch = nan_in_epoch_2
    try:
        code = main(["train", "--data", str(tr), "--val", str(va), "--out", str(out), "--quiet", "--cache-dir",
                     str(tmp_path / "c"), "--epochs", "3"])
    finally:
        train_mod.train_one_epoch = real
    err = capsys.readouterr().err
    assert code == 2 and "training diverged in epoch 2" in err and f"{out}" in err and "after epoch 1" in err
    assert out.exists() and [r["epoch"] for r in json.loads(out.with_name("m.log.json").read_text())] == [1]


def test_a_ctrl_c_while_the_kernels_compile_stops_before_the_first_epoch(tmp_path, sdd_slice, capsys):
    """numba's compiler swallows a KeyboardInterrupt raised inside it, so a Ctrl-C during a first
    run's compile used to be lost and the training went on. The signal is now held through the
    warm-up and stops the run once it ends: exit 130, no epoch trained, no traceback."""
    import os
    import signal

    import sfem_sumo.train as train_mod

    real = train_mod.warm_up_training
    epochs = {"n": 0}
    real_epoch = train_mod.train_one_epoch

    def compiling(*a, **k):  # a Ctrl-C arrives mid-compile, and the compiler swallows what it raises
        try:
            os.kill(os.getpid(), signal.SIGINT)
        except KeyboardInterrupt:
            pass
        return real(*a, **k)

    def counted(*a, **k):
        epochs["n"] += 1
        return real_epoch(*a, **k)

    before = signal.getsignal(signal.SIGINT)  # default_int_handler, or SIG_IGN under a shell's background job
    train_mod.warm_up_training, train_mod.train_one_epoch = compiling, counted
    try:
        code = main(["train", "--data", str(sdd_slice[0]), "--val", str(sdd_slice[1]), "--out",
                     str(tmp_path / "m.pt"), "--quiet", "--cache-dir", str(tmp_path / "c"), "--epochs", "2"])
    finally:
        train_mod.warm_up_training, train_mod.train_one_epoch = real, real_epoch
    err = capsys.readouterr().err
    assert code == 130 and "interrupted" in err and "Traceback" not in err
    assert epochs["n"] == 0
    assert signal.getsignal(signal.SIGINT) is before  # the handlers are put back


def test_recipes_fill_what_the_user_did_not_give():
    """``train --recipe``: the recipe's options where none was given, explicit options and --set win."""
    import argparse
    from pathlib import Path

    from sfem_sumo.commands.train import RECIPE_DEFAULTS, resolve_recipe

    base = {k: None for k in RECIPE_DEFAULTS} | {"data": [Path("x")], "set": ["n_stgcn=2"]}
    sumo = resolve_recipe(argparse.Namespace(**base, recipe="sumo"))
    assert (sumo.epochs, sumo.window_stride, sumo.scene_radius, sumo.recipe) == (12, 40, 20.0, "sumo")
    assert sumo.set[-1] == "n_stgcn=2" and "graph_mean=false" in sumo.set
    mine = resolve_recipe(argparse.Namespace(**(base | {"epochs": 3}), recipe="sumo"))
    assert mine.epochs == 3 and mine.lr_decay_epoch == 8
    paper = resolve_recipe(argparse.Namespace(**base, recipe="paper"))
    assert (paper.epochs, paper.lr_decay_epoch, paper.window_stride, paper.set) == (250, 150, 1, ["n_stgcn=2"])
