"""The report map's tracks break at time gaps and jumps: no straight line across the map."""

from __future__ import annotations

import re

import numpy as np
import pandas as pd

from sfem_sumo.report.inputs import RunInputs, load_tracks
from sfem_sumo.report.netmap import _track_layer


def _track_file(tmp_path):
    """One person walking east 1.4 m/s for 4 s, unseen for 20 s (on a bus), seen 300 m away for
    4 s, then teleported 500 m in one tick and walking on; and a car without any gap."""
    rows = []
    t = np.round(np.arange(0, 4.0, 0.4), 1)
    rows += [(tt, "p1", 1, "Pedestrian", 1.4 * tt, 0.0) for tt in t]  # 10 points
    rows += [(tt + 24.0, "p1", 1, "Pedestrian", 300 + 1.4 * tt, 50.0) for tt in t]  # after a 20 s gap
    rows += [(tt + 28.0, "p1", 1, "Pedestrian", 800 + 1.4 * tt, 50.0) for tt in t]  # a jump of 500 m in 0.4 s
    rows += [(tt, "c1", 2, "Car", 10.0 * tt, 20.0) for tt in np.round(np.arange(0, 12.0, 0.4), 1)]
    df = pd.DataFrame(rows, columns=["time", "agent_id", "track_id", "class", "x", "y"])
    df.to_parquet(tmp_path / "tracks.parquet")
    return df


def _lines(svg: str) -> list[list[tuple[float, float]]]:
    """The polylines of the layer's paths (each M starts one)."""
    out = []
    for d in re.findall(r'd="([^"]+)"', svg):
        for part in re.findall(r"M[^M]+", d):
            out.append([tuple(map(float, p.split(","))) for p in re.findall(r"-?[\d.]+,-?[\d.]+", part)])
    return out


def test_a_track_with_a_gap_and_a_jump_is_three_lines(tmp_path):
    _track_file(tmp_path)
    run = RunInputs(run_dir=tmp_path)
    load_tracks(run)
    lines = _lines(_track_layer(run.tracks))
    assert len(lines) == 4  # the person's three pieces and the car
    longest = max(max(np.hypot(*np.diff(np.array(line), axis=0).T), default=0) for line in lines)
    assert longest < 10.0  # no segment spans the gap (300 m) or the jump (500 m)


def test_breaks_survive_thinning(tmp_path):
    _track_file(tmp_path)
    run = RunInputs(run_dir=tmp_path)
    load_tracks(run, max_points=12)  # every 6th point kept: the gap and the jump lie between kept points
    lines = _lines(_track_layer(run.tracks))
    steps = [np.hypot(*np.diff(np.array(line), axis=0).T) for line in lines if len(line) > 1]
    assert max(s.max() for s in steps) < 70.0  # at most the car's thinned step, never 300 or 500 m
