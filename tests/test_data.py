"""Processed-format reader, raw converter, windowing, batching."""

from __future__ import annotations

import numpy as np
import pytest
import torch

from sfem_sumo.cli import main
from sfem_sumo.data.batching import bucketed_batches, collate_windows
from sfem_sumo.data.sdd_convert import convert_raw_annotations, convert_raw_tree
from sfem_sumo.data.trajectories import parse_trajectory_text, read_trajectory_file
from sfem_sumo.data.windows import (
    WindowConfig,
    build_windows,
    load_windows,
    windows_of_trajectories,
)
from sfem_sumo.errors import DataFormatError


def write(tmp_path, name, text):
    p = tmp_path / name
    p.write_text(text)
    return p


@pytest.mark.parametrize(
    "line, message",
    [
        ("0 1.0 2.0 3.0", "expected 5 columns"),
        ("0 1.0 abc 3.0 Pedestrian", "x 'abc' is not a number"),
        ("0 1.0 2.0 3.0 Truck", "unknown label 'Truck'"),
        ("0.5 1.0 2.0 3.0 Biker", "integral"),
        ("0 1.0 nan 3.0 Biker", "finite"),
    ],
)
def test_malformed_lines_name_file_and_line(tmp_path, line, message):
    p = write(tmp_path, "bad.txt", "0 0.0 1.0 1.0 Pedestrian\n1 0.0 2.0 1.0 Pedestrian\n" + line + "\n")
    with pytest.raises(DataFormatError) as err:
        read_trajectory_file(p)
    assert f"{p}:3:" in str(err.value)
    assert message in str(err.value)


def test_cli_reports_malformed_file_in_one_line(tmp_path, capsys):
    train = tmp_path / "train"
    train.mkdir()
    write(train, "a.txt", "0 0.0 1.0 1.0 Pedestrian\n1 0.0 1.0 Pedestrian\n")
    code = main(["train", "--data", str(train), "--val", str(train), "--out", str(tmp_path / "m.pt"), "--cache-dir", str(tmp_path / "c")])
    err = capsys.readouterr().err.strip()
    assert code == 2
    assert len(err.splitlines()) == 1 and "a.txt:2:" in err


def test_reader_values():
    tr = parse_trajectory_text("3 7.0 1.5 2.5 Car\n4 7.0 2.5 3.5 Car\n", path="x")
    assert tr.frame.tolist() == [3, 4] and tr.agent_id.tolist() == [7, 7]
    assert tr.xy.tolist() == [[1.5, 2.5], [2.5, 3.5]] and tr.class_id.tolist() == [2, 2]


def test_converter_reproduces_shared_processed_file(sdd_dir):
    text = convert_raw_annotations(sdd_dir / "raw" / "quad_3_annotations.txt")
    assert text == (sdd_dir / "test" / "stan_quad_3.txt").read_text()


def test_convert_command_layout(tmp_path, sdd_dir):
    raw = tmp_path / "raw" / "quad" / "video3"
    raw.mkdir(parents=True)
    (raw / "annotations.txt").write_text((sdd_dir / "raw" / "quad_3_annotations.txt").read_text())
    assert main(["sdd", "convert", str(tmp_path / "raw"), str(tmp_path / "out")]) == 0
    assert (tmp_path / "out" / "stan_quad_3.txt").read_text() == (sdd_dir / "test" / "stan_quad_3.txt").read_text()
    assert convert_raw_tree(tmp_path / "raw", tmp_path / "out2")[0].name == "stan_quad_3.txt"


def _rows(spec):
    """spec: {agent: (label, [frames])} -> processed text with x = frame, y = agent."""
    return "".join(f"{f} {a}.0 {float(f)} {float(a)} {lab}\n" for a, (lab, fr) in spec.items() for f in fr)


def test_windows_hand_case():
    # Agents 0 and 1 cover frames 0..21; agent 2 has a gap at frame 5; agent 3 only 0..18.
    spec = {
        0: ("Pedestrian", range(22)),
        1: ("Biker", range(22)),
        2: ("Car", [f for f in range(22) if f != 5]),
        3: ("Bus", range(19)),
    }
    tr = parse_trajectory_text(_rows(spec), "hand")
    w = windows_of_trajectories(tr, WindowConfig())
    # Distinct frames 0..21 -> starts 0, 1, 2. Agent 2 (gap at 5) qualifies only for no window
    # that contains frame 5: starts 6.. would need frames up to 25. So every window has agents 0, 1.
    assert w["window_start"].tolist() == [0, 1, 2]
    assert w["sizes"].tolist() == [2, 2, 2]
    assert w["agent_id"].tolist() == [0, 1] * 3
    assert np.array_equal(w["traj"][0, :, 0], np.arange(20, dtype=np.float32))
    assert w["class_id"].tolist() == [0, 1] * 3


def test_windows_slide_over_distinct_frames():
    # Frames with a hole at 10 (no agent there): the 20 distinct frames 0..9, 11..20 form a window.
    frames = [f for f in range(21) if f != 10]
    tr = parse_trajectory_text(_rows({0: ("Pedestrian", frames), 1: ("Pedestrian", frames)}), "holes")
    w = windows_of_trajectories(tr, WindowConfig())
    assert w["window_start"].tolist() == [0] and w["sizes"].tolist() == [2]


def test_windows_vectorised_against_loop_oracle():
    rng = np.random.default_rng(0)
    lines = []
    for a in range(12):
        start = int(rng.integers(0, 15))
        frames = [f for f in range(start, start + int(rng.integers(15, 40))) if rng.random() > 0.03]
        lines += [f"{f} {a}.0 {rng.normal():.3f} {rng.normal():.3f} Pedestrian\n" for f in frames]
    rng.shuffle(lines)
    tr = parse_trajectory_text("".join(lines), "rand")
    w = windows_of_trajectories(tr, WindowConfig())
    frames = sorted(set(tr.frame.tolist()))
    expected = []
    for s in range(len(frames) - 19):
        win = set(frames[s : s + 20])
        ok = [a for a in sorted(set(tr.agent_id.tolist())) if win <= set(tr.frame[tr.agent_id == a].tolist())]
        if len(ok) >= 2:
            expected.append((frames[s], ok))
    assert w["window_start"].tolist() == [s for s, _ in expected]
    assert w["agent_id"].tolist() == [a for _, ok in expected for a in ok]


def test_duplicate_row_is_an_error():
    with pytest.raises(DataFormatError, match="two rows at frame 1"):
        windows_of_trajectories(parse_trajectory_text("1 0.0 1 1 Car\n1 0.0 2 2 Car\n", "dup"), WindowConfig())


def test_test_split_has_the_published_window_count(sdd_dir, cache_dir):
    ws = load_windows(sdd_dir / "test", cache_dir=cache_dir)
    assert ws.n_windows == 9435  # the published Multiclass-SGCN loader's count
    again = load_windows(sdd_dir / "test", cache_dir=cache_dir)  # from the cache
    assert len(list((cache_dir / "windows").glob("*.npz"))) == 1
    assert np.array_equal(again.traj, ws.traj) and np.array_equal(again.window_ptr, ws.window_ptr)


def test_collate_pads_and_masks(tmp_path):
    spec = {a: ("Pedestrian", range(21)) for a in range(3)}
    p = write(tmp_path, "s.txt", _rows(spec))
    ws = build_windows([p], WindowConfig())
    ws2 = ws.subset(np.array([1, 0]))
    assert ws2.window_start.tolist() == [1, 0]
    batch = collate_windows(ws, np.array([0, 1]))
    assert batch.obs.shape == (2, 8, 3, 2) and batch.fut.shape == (2, 12, 3, 2)
    assert batch.mask.all()
    assert torch.equal(batch.obs[1, :, 0, 0], torch.arange(1, 9, dtype=torch.float32))
    sizes = np.array([3, 1, 2, 3, 1])
    batches = list(bucketed_batches(sizes, 2))
    assert [b.tolist() for b in batches] == [[1, 4], [2, 0], [3]]
    shuffled = list(bucketed_batches(sizes, 2, np.random.default_rng(0)))
    assert sorted(np.concatenate(shuffled).tolist()) == [0, 1, 2, 3, 4]


def test_bucketed_batches_bound_padded_pairs():
    """max_pairs cuts batches of large scenes short: B * N_max^2 <= max_pairs, at least one window,
    every window once, small scenes batched as without the bound."""
    sizes = np.array([2, 2, 2, 2, 10, 10, 10, 30])
    batches = [b.tolist() for b in bucketed_batches(sizes, 4, max_pairs=250)]
    assert batches == [[0, 1, 2, 3], [4, 5], [6], [7]]  # 4*4 = 16; 2*100 = 200; 30^2 > 250: alone
    for b in batches:
        assert len(b) == 1 or len(b) * sizes[b].max() ** 2 <= 250
    assert [b.tolist() for b in bucketed_batches(sizes[:4], 4, max_pairs=250)] == \
        [b.tolist() for b in bucketed_batches(sizes[:4], 4)]


def test_resample_units_and_time_step_by_hand():
    from sfem_sumo.data.resample import resample_trajectories

    # Frames 0..6 and 9..12 at 0.4 s (a gap at 7, 8), x = 3 px per frame; to 1/3 s steps, x2 units.
    frames = list(range(7)) + list(range(9, 13))
    tr = parse_trajectory_text("".join(f"{f} 3.0 {f * 3.0} 1.0 Car\n" for f in frames), "r")
    r = resample_trajectories(tr, 0.4, 1 / 3, 2.0)
    assert r.frame.tolist() == [0, 1, 2, 3, 4, 5, 6, 7, 11, 12, 13, 14]
    assert r.agent_id.tolist() == [3000] * 8 + [3001] * 4  # the gap splits the track
    assert np.allclose(r.xy[:, 0], 15.0 * r.frame / 3.0)  # x = 6 units/frame = 15 units/s
    assert np.allclose(r.xy[:, 1], 2.0) and (r.class_id == 2).all()


def test_split_by_radius_and_thin(tmp_path):
    from sfem_sumo.data.windows import split_windows_by_radius, thin_windows

    # Three agents: 0 and 1 two metres apart, 2 far away. 22 frames -> 3 windows.
    lines = [f"{f} {a}.0 {x} 0.0 Pedestrian\n" for f in range(22) for a, x in ((0, 0.0), (1, 2.0), (2, 500.0))]
    ws = build_windows([write(tmp_path, "s.txt", "".join(lines))], WindowConfig())
    assert ws.n_windows == 3 and ws.window_sizes.tolist() == [3, 3, 3]
    split = split_windows_by_radius(ws, radius=10.0)
    assert split.window_sizes.tolist() == [2, 1, 2, 1, 2, 1]
    assert split.agent_id.tolist() == [0, 1, 2] * 3
    assert split.window_start.tolist() == [0, 0, 1, 1, 2, 2]
    assert thin_windows(ws, 2).window_start.tolist() == [0, 2]
