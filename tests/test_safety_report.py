"""The report's safety section: drawn from a real conflicts block, file contents escaped."""

from __future__ import annotations

import json

from test_safety_scoring import _LinePredictor, _snapshots


def test_safety_section_renders_and_escapes(tmp_path):
    from sfem_sumo.closed_loop import ClosedLoop
    from sfem_sumo.report.inputs import RunInputs
    from sfem_sumo.report.safety import safety_section
    from sfem_sumo.safety.scoring import SafetyMonitor

    loop = ClosedLoop(_LinePredictor())
    loop.observers.append(SafetyMonitor())
    for snap in _snapshots(40):
        loop.process(snap)
    loop.finish()
    block = loop.metrics()["conflicts"]
    block["events"]["kind"][0] = "<script>alert(1)</script>"
    ab = {"rows": {"<b>x</b>": {"off": 3, "on": 1, "change": -2 / 3}},
          "travel_time": {"Car": {"trips": 2, "off_s": 10.0, "on_s": 10.5, "change": 0.05}}, "control": {"policy": "<i>slow</i>"}}
    (tmp_path / "ab.json").write_text(json.dumps(ab))
    html = safety_section(RunInputs(run_dir=tmp_path, metrics={"conflicts": block}))
    assert "<script>" not in html and "&lt;script&gt;" in html
    assert "<b>x</b>" not in html and "&lt;b&gt;x&lt;/b&gt;" in html and "&lt;i&gt;slow&lt;/i&gt;" in html
    assert "True conflicts in this run: <b>1</b>" in html
    assert html.count("<svg") >= 3  # PR curves, lead-time histogram, conflict map
    assert "-66.7%" in html and "5.0%" in html
    assert "Warnings filtered" not in html
    block["definition"]["warning_confirm_ticks"] = 2
    assert "sounds after 2 consecutive tick(s)" in safety_section(RunInputs(run_dir=tmp_path, metrics={"conflicts": block}))
    empty = safety_section(RunInputs(run_dir=tmp_path, metrics={}))
    assert "did not score conflicts" in empty
