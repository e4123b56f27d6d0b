"""Best-of-K against average-over-K when the predicted spread is scaled (an experiment table).

Scales every predicted σ of a checkpoint by τ at sampling time (``log σ + log τ`` on the raw
output; the mean is untouched) and prints mADE/mFDE/aADE/aFDE per τ, on the windows given
(use val: this is for choosing, and docs/results.md reports the result)::

    sfem-sumo tables spread --checkpoint model/sfem_gcn_sdd.pt --data ../shared/sdd/val --tau 1,0.9,0.8,0.7 --sampling sobol
    sfem-sumo tables spread --checkpoint model/sfem_gcn_sdd.pt --data ../shared/sdd/val --tau 1,0.8,0.6,0.5 --sampling calibrated

(with ``calibrated`` the checkpoint's calibration radii are in units of the predicted σ, so the
paths' offsets scale by τ too).
"""

from __future__ import annotations

import argparse
import math
from pathlib import Path

import torch

from sfem_sumo.checkpoint import load_checkpoint
from sfem_sumo.commands.evaluate import windows_in_model_units
from sfem_sumo.evaluate import evaluate_model


class SpreadScaled(torch.nn.Module):
    """``model`` with every σ of its output multiplied by ``tau`` (raw output (B, T, N, 5))."""

    def __init__(self, model: torch.nn.Module, tau: float):
        super().__init__()
        self.model, self.cfg, self.log_tau = model, model.cfg, math.log(tau)

    def forward(self, obs, class_id, mask):
        raw = self.model(obs, class_id, mask).clone()  # (B, T, N, 5)
        raw[..., 2:4] += self.log_tau
        return raw


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="sfem-sumo tables spread", description=__doc__.splitlines()[0])
    p.add_argument("--checkpoint", type=Path, required=True)
    p.add_argument("--data", type=Path, required=True)
    p.add_argument("--tau", default="1,0.9,0.8,0.7")
    p.add_argument("--seeds", type=int, default=2)
    p.add_argument("--sampling", default="sobol", help="a scheme of sfem_sumo.nets.gaussian (calibrated: the checkpoint's)")
    a = p.parse_args(argv)
    torch.set_num_threads(1)
    ck = load_checkpoint(a.checkpoint)
    ws, _ = windows_in_model_units([a.data], ck.data, None)
    keys = ("mADE", "mFDE", "aADE", "aFDE", "ES", "ADE")
    print(f"{'tau':>5}" + "".join(f" {k:>7}" for k in keys))
    for tau in (float(t) for t in a.tau.split(",")):
        summary, _ = evaluate_model(
            SpreadScaled(ck.model, tau).eval(), ws, 20, a.seeds, 1024, "cpu", a.sampling, ck.calibration
        )
        o = summary["overall"]
        print(f"{tau:5.2f}" + "".join(f" {o[k]['mean']:7.3f}" for k in keys), flush=True)
    return 0
