"""Reader and writer of the processed trajectory format ``frame agent_id x y label``.

One line per agent per frame, whitespace separated, e.g. ``0 0.0 488.5 221.5 Pedestrian``.
The same format holds SDD (pixels, one frame ~ 1/3 s) and synthetic SUMO data (metres, 0.4 s);
the units live beside the files (SDD: known; SUMO: ``meta.json``).

Every line is validated: wrong column count, a non-numeric or non-finite field, a non-integer
frame, an unknown label, or an implausible coordinate (farther from the file's median than
:data:`PLAUSIBLE_SPREADS` times its interquartile range, see :func:`implausible_rows`) raise
:class:`~sfem_sumo.errors.DataFormatError` naming file and line.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from sfem_sumo.array_rows import ArrayRows
from sfem_sumo.classes import CLASS_NAMES, SDD_LABEL_TO_ID
from sfem_sumo.errors import DataFormatError

N_COLUMNS = 5
#: a coordinate farther than this many interquartile ranges (at least 1 unit) from the file's
#: median is a typo or a corrupt value, not a position: SDD scenes span about 2 IQRs, a SUMO city
#: a few, so a real position is never near 1000 (one absurd value made `train` report an NLL of
#: 97 million and `evaluate` NaN metrics)
PLAUSIBLE_SPREADS = 1000.0


def implausible_rows(xy: np.ndarray) -> np.ndarray:
    """Rows of ``xy`` (R, 2) with a coordinate farther than :data:`PLAUSIBLE_SPREADS` interquartile
    ranges (each axis; at least 1 unit) from the median; returns their indices, ascending."""
    q1, median, q3 = np.percentile(xy, [25, 50, 75], axis=0)  # (2,) each; robust to a quarter of outliers
    bound = PLAUSIBLE_SPREADS * np.maximum(q3 - q1, 1.0)  # (2,)
    return np.flatnonzero((np.abs(xy - median) > bound).any(axis=1))


@dataclass(frozen=True)
class Trajectories(ArrayRows):
    """All rows of one trajectory file, as plain arrays (R rows).

    Attributes:
        source: the file the rows came from.
        frame: (R,) int64 frame index.
        agent_id: (R,) int64 agent id (the file's float ids are integral).
        xy: (R, 2) float64 position.
        class_id: (R,) int64 class id (see :mod:`sfem_sumo.classes`).
    """

    source: str
    frame: np.ndarray
    agent_id: np.ndarray
    xy: np.ndarray
    class_id: np.ndarray



def _fail(path: Path, line_no: int, what: str, line: str) -> DataFormatError:
    return DataFormatError(f"{path}:{line_no}: {what} (line: {line.strip()[:80]!r})")


def parse_trajectory_text(text: str, path: Path) -> Trajectories:
    """Parse the processed format from ``text``; ``path`` is used in error messages."""
    lines = text.splitlines()
    rows = []
    line_numbers = []
    for i, line in enumerate(lines, start=1):
        parts = line.split()
        if not parts:
            continue  # blank lines are tolerated
        if len(parts) != N_COLUMNS:
            raise _fail(
                path, i, f"expected {N_COLUMNS} columns 'frame agent_id x y label', got {len(parts)}", line
            )
        rows.append(parts)
        line_numbers.append(i)
    if not rows:
        raise DataFormatError(f"{path}: no data rows")
    table = np.array(rows, dtype=object)  # (R, 5)
    try:
        numeric = table[:, :4].astype(np.float64)
    except ValueError:
        for parts, i in zip(rows, line_numbers):
            for name, field in zip(("frame", "agent_id", "x", "y"), parts[:4]):
                try:
                    float(field)
                except ValueError:
                    raise _fail(path, i, f"{name} {field!r} is not a number", " ".join(parts)) from None
        raise
    bad = ~np.isfinite(numeric).all(axis=1)
    bad |= numeric[:, 0] != np.round(numeric[:, 0])
    bad |= numeric[:, 1] != np.round(numeric[:, 1])
    if bad.any():
        k = int(np.flatnonzero(bad)[0])
        raise _fail(
            path, line_numbers[k], "fields must be finite, frame and agent_id integral", " ".join(rows[k])
        )
    far = implausible_rows(numeric[:, 2:4])
    if len(far):
        k = int(far[0])
        q1, q3 = np.percentile(numeric[:, 2:4], [25, 75], axis=0)
        raise _fail(path, line_numbers[k], f"implausible coordinate ({len(far)} such line{'s' if len(far) > 1 else ''}): "
                    f"more than {PLAUSIBLE_SPREADS:g} times the file's interquartile range (x {q3[0] - q1[0]:.4g}, "
                    f"y {q3[1] - q1[1]:.4g}) from its median; fix or drop the line", " ".join(rows[k]))
    labels = table[:, 4]
    uniq, inverse = np.unique(labels.astype(str), return_inverse=True)
    lookup = np.empty(len(uniq), dtype=np.int64)
    for j, label in enumerate(uniq.tolist()):
        if label not in SDD_LABEL_TO_ID:
            k = int(np.flatnonzero(inverse == j)[0])
            raise _fail(
                path,
                line_numbers[k],
                f"unknown label {label!r}; expected one of {', '.join(CLASS_NAMES)}",
                " ".join(rows[k]),
            )
        lookup[j] = SDD_LABEL_TO_ID[label]
    return Trajectories(
        source=str(path),
        frame=numeric[:, 0].astype(np.int64),
        agent_id=numeric[:, 1].astype(np.int64),
        xy=numeric[:, 2:4].copy(),
        class_id=lookup[inverse],
    )


def read_trajectory_file(path: str | Path) -> Trajectories:
    """Read and validate one processed trajectory file."""
    path = Path(path)
    if not path.is_file():
        raise DataFormatError(f"{path}: no such file")
    try:
        text = path.read_text(encoding="utf-8")
    except UnicodeDecodeError as exc:
        raise DataFormatError(f"{path}: not a text file ({exc.reason})") from None
    return parse_trajectory_text(text, path)


def list_trajectory_files(directory: str | Path) -> list[Path]:
    """The ``*.txt`` trajectory files of a data directory, sorted by name.

    Raises :class:`DataFormatError` when the directory does not exist or holds no ``.txt`` file.
    """
    directory = Path(directory)
    if not directory.is_dir():
        raise DataFormatError(f"{directory}: not a directory")
    files = sorted(p for p in directory.glob("*.txt") if p.is_file())
    if not files:
        raise DataFormatError(f"{directory}: no trajectory files (*.txt) found")
    return files


def format_rows(frame: np.ndarray, agent_id: np.ndarray, xy: np.ndarray, class_id: np.ndarray) -> str:
    """Rows in the processed format (one ``frame agent_id x y label`` line each)."""
    names = np.asarray(CLASS_NAMES, dtype=object)[np.asarray(class_id, dtype=np.int64)]
    out = []
    for f, a, (x, y), n in zip(frame.tolist(), agent_id.tolist(), np.asarray(xy).tolist(), names):
        out.append(f"{int(f)} {float(a):.1f} {x:.3f} {y:.3f} {n}\n")
    return "".join(out)


def write_trajectory_file(
    path: str | Path, frame: np.ndarray, agent_id: np.ndarray, xy: np.ndarray, class_id: np.ndarray
) -> None:
    """Write rows in the processed format, atomically (a temp file renamed into place)."""
    from sfem_sumo import io

    io.write_text(Path(path), format_rows(frame, agent_id, xy, class_id))
