"""The noisy constant-velocity baseline's noise, chosen on validation windows, and stored in the
checkpoint it is compared with (``info["cv_noise"]``, which ``sfem-sumo run`` and ``sweep`` read
as the default of ``--cv-noise``).

The choice (the protocol of the paper tables): the deterministic CV's velocity window ``n_last``
by its ADE, then the heading and log-speed noise (``sigma_heading`` rad, ``sigma_speed``) on a grid
by mADE at K samples (:func:`sfem_sumo.kinematic.search_noise`), all on **val** windows only.
"""

from __future__ import annotations

import time
from pathlib import Path

from sfem_sumo.data.windows import WindowSet
from sfem_sumo.errors import UserError
from sfem_sumo.evaluate import evaluate_predictions
from sfem_sumo.kinematic import predict_constant_velocity, search_noise

SIGMAS_HEADING = [0.0, 0.05, 0.1, 0.15, 0.2, 0.25, 0.3, 0.4, 0.5]
SIGMAS_SPEED = [0.0, 0.05, 0.1, 0.15, 0.2, 0.3, 0.4]
N_LAST_CHOICES = [1, 2, 3, 4, 5, 7]
SEARCH_SEED = 12345  # val search seed, distinct from the test seeds 0..S-1


def search_cv_noise(val_ws: WindowSet, samples: int = 20, seed: int = SEARCH_SEED,
                    sigmas_heading: list[float] = SIGMAS_HEADING, sigmas_speed: list[float] = SIGMAS_SPEED,
                    n_last_choices: list[int] = N_LAST_CHOICES, say=print) -> dict:
    """The search on ``val_ws``: ``{"n_last_rows", "n_last", "grid", "chosen", ...}`` (JSON-ready;
    ``chosen`` = ``{"sigma_heading", "sigma_speed", "n_last"}``)."""
    n_last_rows = []
    for n in n_last_choices:
        o = evaluate_predictions(val_ws, predict_constant_velocity(val_ws, n_last=n))["overall"]
        n_last_rows.append({"n_last": n, "ADE": o["ADE"], "FDE": o["FDE"]})
        say(f"val CV n_last={n}: ADE {o['ADE']:.3f} FDE {o['FDE']:.3f}")
    n_last = min(n_last_rows, key=lambda r: r["ADE"])["n_last"]
    t0 = time.perf_counter()
    grid = search_noise(val_ws, sigmas_heading, sigmas_speed, samples, seed, n_last)
    best = min(grid, key=lambda r: r["mADE"])
    say(f"val noise search ({len(grid)} pairs, {time.perf_counter() - t0:.0f} s): best sigma_heading "
        f"{best['sigma_heading']} sigma_speed {best['sigma_speed']} mADE {best['mADE']:.3f}")
    return {
        "split": "val",
        "n_windows": val_ws.n_windows,
        "n_agents": val_ws.n_agents,
        "n_last_objective": "ADE of the deterministic CV",
        "n_last_rows": n_last_rows,
        "n_last": n_last,
        "noise_objective": f"mADE at K={samples}, seed {seed}",
        "sigmas_heading": list(sigmas_heading),
        "sigmas_speed": list(sigmas_speed),
        "grid": grid,
        "chosen": {"sigma_heading": best["sigma_heading"], "sigma_speed": best["sigma_speed"], "n_last": n_last},
    }


def write_cv_noise(checkpoint: str | Path, search: dict, data: str) -> dict:
    """Store ``search``'s choice in ``checkpoint``'s ``info["cv_noise"]`` (the weights and every
    other entry unchanged; written atomically) and return the stored entry. ``data``: the val
    windows it was chosen on, for the record."""
    import torch

    from sfem_sumo import io
    from sfem_sumo.checkpoint import load_checkpoint

    path = Path(checkpoint)
    load_checkpoint(path)  # checked as any checkpoint (UserError when it is not one)
    payload = torch.load(path, map_location="cpu", weights_only=True)
    chosen = search["chosen"]
    entry = {"sigma_heading": float(chosen["sigma_heading"]), "sigma_speed": float(chosen["sigma_speed"]),
             "n_last": int(chosen["n_last"]), "chosen_on": str(data), "objective": search["noise_objective"],
             "windows": int(search["n_windows"])}
    payload.setdefault("info", {})["cv_noise"] = entry
    io.atomic_write(path, lambda f: torch.save(payload, f))
    if load_checkpoint(path).info.get("cv_noise") != entry:
        raise UserError(f"{path}: cv_noise was not stored")
    return entry
