"""Control presets (``--control NAME``), ``--control-config FILE`` (TOML) and the deprecated
``--control-*`` options, which still work; ``run --help`` grouped by topic."""

from __future__ import annotations

import logging
import re

import pytest
from conftest import REPO

from sfem_sumo.cli import build_parser, main
from sfem_sumo.errors import UserError
from sfem_sumo.safety.cli import control_config, warn_deprecated_knobs
from sfem_sumo.safety.control import (
    PRESETS,
    ControlConfig,
    configured_control,
    control_preset,
    read_control_file,
)

CROSSROADS = str(REPO / "sumo_scenarios" / "crossroads" / "crossroads.sumocfg")


def _args(*options):
    return build_parser().parse_args(["run", CROSSROADS, *options])


def test_the_old_policies_are_presets_with_the_defaults():
    for name in ("none", "slow", "stop", "alert"):
        assert control_preset(name) == ControlConfig(policy=name)
        assert control_config(_args("--control", name)) == ControlConfig(policy=name)
    assert control_config(_args()) == ControlConfig()  # no --control: none


def test_every_preset_is_a_valid_config_of_its_knobs():
    for name, knobs in PRESETS.items():
        cfg = control_preset(name)
        assert all(getattr(cfg, k) == v for k, v in knobs.items()), name
    assert control_preset("alert-tuned") == ControlConfig(policy="alert", release_ticks=25, threshold=0.2)
    with pytest.raises(ValueError, match="unknown control preset 'brake'"):
        control_preset("brake")


def test_deprecated_options_give_what_they_gave_and_say_so(caplog):
    args = _args("--control", "alert", "--control-release", "25", "--control-threshold", "0.2")
    assert control_config(args) == control_preset("alert-tuned")
    args = _args("--control", "stop", "--no-control-approach-only", "--control-line-decel", "5",
                 "--control-stop-at", "line", "--control-hold", "--control-confirm", "2", "--control-speed", "1")
    assert control_config(args) == ControlConfig(policy="stop", approach_only=False, line_decel=5.0, line_max_decel=5.0,
                                                 stop_at="line", hold=True, confirm_ticks=2, speed=1.0)
    with caplog.at_level(logging.WARNING, logger="sfem_sumo.safety"):
        warn_deprecated_knobs(args)
        warn_deprecated_knobs(_args("--control", "stop"))
    lines = [r.getMessage() for r in caplog.records]
    assert len(lines) == 1 and "--control-line-decel (key line_decel)" in lines[0] and "deprecated" in lines[0]


def test_control_config_file_on_top_of_the_preset(tmp_path):
    f = tmp_path / "control.toml"
    f.write_text('preset = "alert-tuned"\nconfirm_ticks = 2\nthreshold = 0.25\n')
    assert read_control_file(f) == ("alert-tuned", {"confirm_ticks": 2, "threshold": 0.25})
    want = ControlConfig(policy="alert", release_ticks=25, threshold=0.25, confirm_ticks=2)
    assert control_config(_args("--control-config", str(f))) == want
    # --control names the preset instead of the file; a deprecated option overrides the file
    assert control_config(_args("--control-config", str(f), "--control", "stop")) == ControlConfig(
        policy="stop", threshold=0.25, confirm_ticks=2)
    assert control_config(_args("--control-config", str(f), "--control-threshold", "0.5")).threshold == 0.5
    # the A/B runs replace the preset, keep the file's knobs
    assert control_config(_args("--control-config", str(f)), "none").policy == "none"
    f.write_text("hold = true\n")  # no preset in the file: none, with the knob
    assert configured_control(None, f) == ControlConfig(hold=True)


@pytest.mark.parametrize("text, message", [
    ("threshold = 1.5\n", "control threshold must be in [0, 1]"),
    ("treshold = 0.2\n", "unknown key 'treshold'"),
    ("hold = 1\n", "hold = 1 should be bool"),
    ("release_ticks = 2.5\n", "release_ticks = 2.5 should be int"),
    ("threshold = true\n", "threshold = True should be int or float"),
    ('preset = "brake"\n', "preset 'brake' is not one of"),
    ("threshold = \n", "not a valid TOML file"),
])
def test_bad_control_config_is_one_user_error_naming_the_file(tmp_path, text, message):
    f = tmp_path / "c.toml"
    f.write_text(text)
    with pytest.raises(UserError, match=re.escape(message)) as e:
        configured_control(None, f)
    assert str(e.value).startswith(f"{f}: ") and "\n" not in str(e.value)


def test_run_refuses_a_bad_control_config_before_writing_anything(tmp_path, capsys):
    f = tmp_path / "c.toml"
    f.write_text("treshold = 0.2\n")
    out = tmp_path / "out"
    assert main(["run", CROSSROADS, "--out", str(out), "--control-config", str(f)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "unknown key 'treshold'" in err[0] and not out.exists()
    assert main(["run", CROSSROADS, "--out", str(out), "--control-config", str(tmp_path / "none.toml")]) == 2
    assert "cannot read the control config" in capsys.readouterr().err


def _help_groups(capsys) -> dict[str, list[str]]:
    """``run --help``'s option groups: title -> option names."""
    with pytest.raises(SystemExit) as e:
        main(["run", "--help"])
    assert e.value.code == 0
    groups: dict[str, list[str]] = {}
    for line in capsys.readouterr().out.splitlines():
        if line and not line.startswith(" ") and line.endswith(":"):
            current = groups.setdefault(line[:-1], [])
        elif line.startswith("  -") and groups:
            current.append(line.split()[0].rstrip(","))
    return groups


def test_run_help_is_grouped_with_a_short_main_group(capsys):
    groups = _help_groups(capsys)
    assert 5 <= len(groups["options"]) <= 25
    knobs = next(v for k, v in groups.items() if k.startswith("control knobs (deprecated"))
    assert "--control-threshold" in knobs and "--control-threshold" not in groups["options"]
    assert "--control" in groups["safety (docs/safety.md)"] and "--control-config" in groups["safety (docs/safety.md)"]
