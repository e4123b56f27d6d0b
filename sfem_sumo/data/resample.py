"""Converting trajectories between data sets: units (pixels <-> metres) and time steps.

Used to evaluate a model on data from the other domain (an SDD-trained model on SUMO data, a
SUMO-trained model on SDD). Positions are scaled by the ratio of metres per unit; each agent's
track is cut at gaps and resampled by linear interpolation in time onto the target step
(frame ``k`` of the result is time ``k * target_step``). Vectorised over all rows.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from sfem_sumo.data.spec import DataSpec
from sfem_sumo.data.trajectories import Trajectories, list_trajectory_files, read_trajectory_file
from sfem_sumo.data.units import data_spec_for, sdd_scales
from sfem_sumo.data.windows import (
    WindowConfig,
    WindowSet,
    window_set_from_parts,
    windows_of_trajectories,
)
from sfem_sumo.errors import UserError


def resample_trajectories(tr: Trajectories, src_step: float, dst_step: float, factor: float) -> Trajectories:
    """Resample every contiguous run of an agent's frames onto the grid ``k * dst_step``.

    Args:
        tr: rows in source frames (step ``src_step`` seconds) and source units.
        factor: multiply positions by this (source units -> target units).

    Returns:
        Rows at target frames; agent ids are renumbered per run (``agent*1000 + run``) so that a
        gap never joins two pieces of a track.
    """
    order = np.lexsort((tr.frame, tr.agent_id))
    agent, frame, xy, cls = tr.agent_id[order], tr.frame[order], tr.xy[order] * factor, tr.class_id[order]
    new_run = np.ones(len(order), dtype=bool)
    new_run[1:] = (agent[1:] != agent[:-1]) | (frame[1:] != frame[:-1] + 1)
    run_id = np.cumsum(new_run) - 1  # (R,)
    starts = np.flatnonzero(new_run)
    ends = np.concatenate([starts[1:], [len(order)]]) - 1  # inclusive
    t0, t1 = frame[starts] * src_step, frame[ends] * src_step
    k0 = np.ceil(t0 / dst_step - 1e-9).astype(np.int64)
    k1 = np.floor(t1 / dst_step + 1e-9).astype(np.int64)
    counts = np.maximum(k1 - k0 + 1, 0)
    run_of_new = np.repeat(np.arange(len(starts)), counts)
    k = k0[run_of_new] + (np.arange(counts.sum()) - np.repeat(np.cumsum(counts) - counts, counts))
    u = k * dst_step / src_step - frame[starts][run_of_new]  # position in source frames within the run
    base = np.minimum(np.floor(u + 1e-9).astype(np.int64), (ends - starts)[run_of_new])
    frac = np.clip(u - base, 0.0, 1.0)[:, None]
    i0 = starts[run_of_new] + base
    i1 = np.minimum(i0 + 1, ends[run_of_new])
    new_xy = xy[i0] * (1 - frac) + xy[i1] * frac
    first_run_of_agent = run_id[np.searchsorted(agent, agent, side="left")]
    run_index = (run_id - first_run_of_agent)[starts][run_of_new]
    return Trajectories(
        source=tr.source,
        frame=k,
        agent_id=agent[starts][run_of_new] * 1000 + run_index,
        xy=new_xy,
        class_id=cls[starts][run_of_new],
    )


def meters_per_unit_of_files(data_dir: Path, files: list[Path], spec: DataSpec) -> list[float]:
    """Metres per data unit for each file: 1 for metres; SDD's per-video estimated scale for pixels."""
    if spec.units == "m":
        return [1.0] * len(files)
    scales_file = Path(data_dir).parent / "estimated_scales.yaml"
    if not scales_file.is_file():
        raise UserError(f"{data_dir}: pixel data needs {scales_file} to convert units")
    scales = sdd_scales(scales_file)
    missing = [f.name for f in files if f.stem not in scales]
    if missing:
        raise UserError(f"{scales_file}: no scale for {', '.join(missing[:3])}")
    return [scales[f.stem] for f in files]


def load_windows_converted(
    data_dir: str | Path, target: DataSpec, config: WindowConfig | None = None
) -> tuple[WindowSet, str]:
    """Windows of ``data_dir`` converted into ``target``'s units and time step.

    Returns the windows and a one-line note saying what was done.
    """
    config = config or WindowConfig()
    data_dir = Path(data_dir)
    files = list_trajectory_files(data_dir)
    source = data_spec_for(data_dir, tuple(f.name for f in files))
    if target.meters_per_unit is None:
        raise UserError("the checkpoint does not record metres per unit; cannot convert units")
    mpus = meters_per_unit_of_files(data_dir, files, source)
    parts = [
        windows_of_trajectories(
            resample_trajectories(read_trajectory_file(f), source.time_step, target.time_step, mpu / target.meters_per_unit),
            config,
        )
        for f, mpu in zip(files, mpus)
    ]
    ws = window_set_from_parts(parts, tuple(f.name for f in files), config)
    note = (
        f"data converted from {source.units} at {source.time_step:.3f} s/step to the model's {target.units} at "
        f"{target.time_step:.3f} s/step (scale {'per video from estimated_scales.yaml' if source.units == 'px' else '1 m'}"
        f" -> {target.meters_per_unit:.5f} m/{target.units}; linear interpolation in time)"
    )
    return ws, note
