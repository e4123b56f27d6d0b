"""The kinematic prior's per-class choice, on validation windows only: a table.

For every class, the ADE / FDE of the deterministic prior (:func:`sfem_sumo.nets.layers.kinematic_prior`)
over a grid of (displacements averaged, acceleration damping) at one acceleration lag, relative to
constant velocity over the last displacement (CV, the loop's baseline), and the best cell per class.
The SUMO model's ``prior_mean_steps`` / ``prior_accel_damping`` were read off this table
(``docs/sumo.md``). Never run it on test networks or on bologna_pasubio.

Usage: sfem-sumo tables prior-grid artifacts/sumo_data/val/* [--stride 20] [--lag 2]
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np
import torch

from sfem_sumo.classes import CLASS_NAMES, NUM_CLASSES
from sfem_sumo.data.windows import load_window_dirs, thin_windows
from sfem_sumo.nets.layers import kinematic_prior

MEAN_STEPS = (1, 2, 3, 4, 5, 6)
DAMPINGS = (0.0, 0.25, 0.4, 0.5, 0.6, 0.75, 1.0)


def errors(obs: torch.Tensor, fut: torch.Tensor, cls: torch.Tensor, steps: int, damping: float, lag: int):
    """Per-agent ADE and FDE of one prior cell (the same cell for every class)."""
    vel = torch.cat([torch.zeros_like(obs[:, :1]), obs[:, 1:] - obs[:, :-1]], dim=1)  # (A, T_obs, 2)
    disp = kinematic_prior(vel, cls, (steps,) * NUM_CLASSES, (damping,) * NUM_CLASSES, lag, fut.shape[1])
    pred = obs[:, -1:] + disp.cumsum(1)  # (A, T_pred, 2)
    dist = (pred - fut).norm(dim=-1)  # (A, T_pred)
    return dist.mean(1), dist[:, -1]


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="sfem-sumo tables prior-grid", description=__doc__.splitlines()[0])
    ap.add_argument("data", nargs="+", type=Path, help="validation folders of trajectory files")
    ap.add_argument("--stride", type=int, default=20, help="keep every N-th window start")
    ap.add_argument("--lag", type=int, default=2, help="acceleration lag (steps)")
    args = ap.parse_args(argv)
    ws = thin_windows(load_window_dirs(args.data), args.stride)
    traj = torch.from_numpy(ws.traj.astype(np.float64))
    obs, fut = traj[:, : ws.config.obs_len], traj[:, ws.config.obs_len :]
    cls = torch.from_numpy(ws.class_id.astype(np.int64))
    cells = [(m, 0.0) for m in MEAN_STEPS] + [(1, d) for d in DAMPINGS[1:]] + [(2, d) for d in DAMPINGS[1:]]
    results = {cell: errors(obs, fut, cls, *cell, args.lag) for cell in cells}
    print(f"{ws.n_agents:,} agent-windows (every {args.stride}th start) of {len(args.data)} folders, lag {args.lag}")
    print("cells: (displacements averaged, damping); values: ADE change vs CV (last step), %")
    print(f"{'class':11s}{'agents':>8s}{'CV ADE':>8s}" + "".join(f"{str(c):>10s}" for c in cells) + "   best (ADE %, FDE %)")
    for c, name in enumerate(CLASS_NAMES):
        sel = cls == c
        if not bool(sel.any()):
            continue
        base_ade, base_fde = (v[sel].mean().item() for v in results[(1, 0.0)])
        change = {cell: 100 * (results[cell][0][sel].mean().item() / base_ade - 1) for cell in cells}
        best = min(change, key=change.get)
        best_fde = 100 * (results[best][1][sel].mean().item() / base_fde - 1)
        print(f"{name:11s}{int(sel.sum()):8d}{base_ade:8.3f}" + "".join(f"{change[cell]:+10.1f}" for cell in cells)
              + f"   {best} ({change[best]:+.1f}, {best_fde:+.1f})")
    return 0
