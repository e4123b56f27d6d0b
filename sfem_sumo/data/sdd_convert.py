"""Raw Stanford Drone Dataset annotations -> the processed multi-class split.

Raw ``annotations.txt`` lines are ``track_id xmin ymin xmax ymax frame lost occluded generated
"label"``. The processed file of a video follows the rule of ``../shared/sdd/README.md``
(verified there row for row on 6 videos; a test checks it on ``quad/video3``):

1. centre ``x = (xmin+xmax)/2``, ``y = (ymin+ymax)/2``;
2. keep every 10th video frame (``frame % 10 == 0``), write ``frame // 10``;
3. drop rows near the border: keep ``maxX/10 <= x <= maxX - maxX/10`` (and likewise for y),
   where ``maxX, maxY`` are the largest centres of the video (over all its rows);
4. keep lost/occluded/generated rows; strip the label's quotes.

Rows are written grouped by track, in the raw file's order.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from sfem_sumo.classes import CLASS_NAMES, SDD_LABEL_TO_ID
from sfem_sumo.errors import DataFormatError

RAW_COLUMNS = 10
FRAME_STRIDE = 10
BORDER_FRACTION = 0.1


def convert_raw_annotations(path: str | Path) -> str:
    """Convert one raw SDD annotation file to processed-format text."""
    path = Path(path)
    if not path.is_file():
        raise DataFormatError(f"{path}: no such file")
    rows = []
    labels = []
    for i, line in enumerate(path.read_text(encoding="utf-8").splitlines(), start=1):
        parts = line.split()
        if not parts:
            continue
        if len(parts) != RAW_COLUMNS:
            raise DataFormatError(
                f"{path}:{i}: expected {RAW_COLUMNS} columns "
                f"'track_id xmin ymin xmax ymax frame lost occluded generated \"label\"', got {len(parts)}"
            )
        label = parts[9].strip('"')
        if label not in SDD_LABEL_TO_ID:
            raise DataFormatError(
                f"{path}:{i}: unknown label {label!r}; expected one of {', '.join(CLASS_NAMES)}"
            )
        try:
            values = [float(v) for v in parts[:9]]
        except ValueError:
            raise DataFormatError(f"{path}:{i}: non-numeric field in {line.strip()[:80]!r}") from None
        if not all(math.isfinite(v) for v in values):
            raise DataFormatError(f"{path}:{i}: non-finite number (NaN or inf) in {line.strip()[:80]!r}")
        if values[5] != int(values[5]) or values[5] < 0:
            raise DataFormatError(f"{path}:{i}: frame {parts[5]!r} is not a whole number >= 0")
        rows.append(values[:6])
        labels.append(label)
    if not rows:
        raise DataFormatError(f"{path}: no annotation rows")
    table = np.asarray(rows)  # (R, 6): track, xmin, ymin, xmax, ymax, frame
    label_arr = np.asarray(labels, dtype=object)
    x = (table[:, 1] + table[:, 3]) / 2.0
    y = (table[:, 2] + table[:, 4]) / 2.0
    frame = table[:, 5].astype(np.int64)
    max_x, max_y = x.max(), y.max()
    keep = frame % FRAME_STRIDE == 0
    if not keep.any():
        raise DataFormatError(
            f"{path}: no frame number is divisible by {FRAME_STRIDE} (the processed split keeps every "
            f"{FRAME_STRIDE}th video frame); is this an SDD annotation file?"
        )
    keep &= (x >= max_x * BORDER_FRACTION) & (x <= max_x - max_x * BORDER_FRACTION)
    keep &= (y >= max_y * BORDER_FRACTION) & (y <= max_y - max_y * BORDER_FRACTION)
    out = [
        f"{f // FRAME_STRIDE} {t:.1f} {xx} {yy} {lab}\n"
        for f, t, xx, yy, lab in zip(
            frame[keep].tolist(), table[keep, 0].tolist(), x[keep].tolist(), y[keep].tolist(), label_arr[keep]
        )
    ]
    return "".join(out)


def convert_raw_tree(raw_root: str | Path, out_dir: str | Path) -> list[Path]:
    """Convert ``RAW_ROOT/<scene>/video<N>/annotations.txt`` to ``OUT_DIR/stan_<scene>_<N>.txt``."""
    raw_root, out_dir = Path(raw_root), Path(out_dir)
    if not raw_root.is_dir():
        raise DataFormatError(f"{raw_root}: not a directory")
    sources = sorted(raw_root.glob("*/video*/annotations.txt"))
    if not sources:
        raise DataFormatError(
            f"{raw_root}: no '<scene>/video<N>/annotations.txt' files found (expected the raw SDD layout)"
        )
    targets = [out_dir / f"stan_{src.parent.parent.name}_{src.parent.name.removeprefix('video')}.txt" for src in sources]
    if out_dir.is_dir():
        others = sorted(p.name for p in out_dir.iterdir() if p not in targets)
        if others:
            raise DataFormatError(
                f"{out_dir}: holds other files ({', '.join(others[:3])}{', ...' if len(others) > 3 else ''}); "
                "convert into an empty folder so that old and new files are not mixed"
            )
    from sfem_sumo.run_folder import check_writable, write_text

    check_writable(out_dir, "OUT_DIR")
    texts = [convert_raw_annotations(src) for src in sources]  # every file checked before any is written
    for target, text in zip(targets, texts, strict=True):
        write_text(target, text)
    return targets
