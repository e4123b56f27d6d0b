"""What each scored prediction's true future does, and the error table by class x motion kind.

The motion kind is computed from the **truth** (the observed future), for analysis only: it
tells where a predictor fails (cruising cars, turning cars, ...), never what a predictor sees.

Definitions (``docs/road.md``, "Error by motion kind"), with v0 the speed from the last observed
position to the first future one, v1 the speed between the last two future positions (m/s), and
the heading change the angle between those two displacements:

===============  ==========================================================================
``standing``     v0 < 1 and v1 < 1
``stopping``     v0 > 3 and v1 < 1
``starting``     v0 < 1 and v1 > 3
``turning``      v0 >= 1 and v1 >= 1 and the heading changes by more than 30 degrees
``slowing``      v1 < v0 - 2
``speeding up``  v1 > v0 + 2
``cruising``     otherwise (moving)
===============  ==========================================================================

The first rule that holds decides.
"""

from __future__ import annotations

import numpy as np

from sfem_sumo.classes import CLASS_NAMES, NUM_CLASSES
from sfem_sumo.sim.config import TICK_SECONDS

#: motion kinds of the true future, in table order
KINDS = ("standing", "cruising", "turning", "slowing", "stopping", "starting", "speeding up")
STANDING, CRUISING, TURNING, SLOWING, STOPPING, STARTING, SPEEDING_UP = range(len(KINDS))
#: thresholds of the definitions (m/s, degrees)
STILL_MS, MOVING_MS, CHANGE_MS, TURN_DEG = 1.0, 3.0, 2.0, 30.0


def motion_kinds(last_xy: np.ndarray, truth: np.ndarray, tick_s: float = TICK_SECONDS) -> np.ndarray:
    """(A,) kind index (:data:`KINDS`) of each agent's true future.

    Args:
        last_xy: (A, 2) last observed positions, metres.
        truth: (A, T, 2) the observed future, T >= 2, metres, finite.
        tick_s: seconds between positions.
    """
    first = truth[:, 0] - last_xy  # (A, 2)
    last = truth[:, -1] - truth[:, -2]  # (A, 2)
    v0 = np.hypot(first[:, 0], first[:, 1]) / tick_s  # (A,)
    v1 = np.hypot(last[:, 0], last[:, 1]) / tick_s
    cross = first[:, 0] * last[:, 1] - first[:, 1] * last[:, 0]
    dot = first[:, 0] * last[:, 0] + first[:, 1] * last[:, 1]
    turn = np.degrees(np.abs(np.arctan2(cross, dot)))  # (A,) 0..180
    kind = np.full(len(v0), CRUISING, np.int64)
    rules = [  # the first that holds decides: assign in reverse order
        (v0 < STILL_MS) & (v1 < STILL_MS),
        (v0 > MOVING_MS) & (v1 < STILL_MS),
        (v0 < STILL_MS) & (v1 > MOVING_MS),
        (v0 >= STILL_MS) & (v1 >= STILL_MS) & (turn > TURN_DEG),
        v1 < v0 - CHANGE_MS,
        v1 > v0 + CHANGE_MS,
    ]
    for value, rule in reversed(list(zip((STANDING, STOPPING, STARTING, TURNING, SLOWING, SPEEDING_UP), rules))):
        kind[rule] = value
    return kind


class Breakdown:
    """Sums of ADE and FDE per (predictor, class, motion kind) over a run (no per-agent storage).

    Args:
        predictors: names, the first one the model (its error sum gives each cell's share).
    """

    def __init__(self, predictors: tuple[str, ...]):
        self.predictors = tuple(predictors)
        shape = (len(self.predictors), NUM_CLASSES, len(KINDS))
        self.ade = np.zeros(shape)  # (P, classes, kinds) sums, metres
        self.fde = np.zeros(shape)
        self.count = np.zeros(shape[1:], np.int64)  # (classes, kinds)

    def add(self, class_id: np.ndarray, kind: np.ndarray, ade: dict[str, np.ndarray], fde: dict[str, np.ndarray]) -> None:
        """Scored agents: class_id, kind (A,); ade/fde: predictor -> (A,) errors."""
        cell = class_id * len(KINDS) + kind  # (A,)
        size = NUM_CLASSES * len(KINDS)
        self.count += np.bincount(cell, minlength=size).reshape(self.count.shape)
        for p, name in enumerate(self.predictors):
            self.ade[p] += np.bincount(cell, ade[name], minlength=size).reshape(self.count.shape)
            self.fde[p] += np.bincount(cell, fde[name], minlength=size).reshape(self.count.shape)

    def summary(self) -> dict:
        """The ``metrics.json`` block: every non-empty cell with n, share and each predictor's ADE/FDE."""
        return breakdown_table(self.predictors, self.count, self.ade, self.fde)


def breakdown_table(predictors, count: np.ndarray, ade: np.ndarray, fde: np.ndarray) -> dict:
    """``metrics.json``'s ``breakdown`` from (classes, kinds) counts and (P, classes, kinds) sums."""
    total = float(ade[0].sum()) or 1.0
    cells = []
    for c in range(count.shape[0]):
        for k in range(count.shape[1]):
            n = int(count[c, k])
            if not n:
                continue
            cells.append({
                "class": CLASS_NAMES[c], "kind": KINDS[k], "n": n, "share": round(float(ade[0, c, k]) / total, 6),
                "ADE": {p: float(ade[i, c, k] / n) for i, p in enumerate(predictors)},
                "FDE": {p: float(fde[i, c, k] / n) for i, p in enumerate(predictors)},
            })
    return {"predictors": list(predictors), "kinds": list(KINDS), "cells": cells,
            "definitions": "docs/road.md, 'Error by motion kind' (from the true future; analysis only)"}


def pool_breakdowns(blocks: list[dict]) -> dict | None:
    """Several runs' ``breakdown`` blocks pooled (sums over runs of n x mean); ``None`` if none.

    Predictors missing from a run are left out of the pooled table."""
    blocks = [b for b in blocks if b and b.get("cells") is not None]
    if not blocks:
        return None
    predictors = [p for p in blocks[0]["predictors"] if all(p in b["predictors"] for b in blocks)]
    index_c = {name: i for i, name in enumerate(CLASS_NAMES)}
    index_k = {name: i for i, name in enumerate(KINDS)}
    count = np.zeros((NUM_CLASSES, len(KINDS)), np.int64)
    ade = np.zeros((len(predictors), NUM_CLASSES, len(KINDS)))
    fde = np.zeros_like(ade)
    for b in blocks:
        for cell in b["cells"]:
            c, k, n = index_c[cell["class"]], index_k[cell["kind"]], int(cell["n"])
            count[c, k] += n
            for i, p in enumerate(predictors):
                ade[i, c, k] += cell["ADE"][p] * n
                fde[i, c, k] += cell["FDE"][p] * n
    return breakdown_table(tuple(predictors), count, ade, fde)


def breakdown_overall(block: dict | None) -> dict | None:
    """Each predictor's overall mean-path error from a ``breakdown`` block: name -> {n, ADE, FDE}."""
    if not block or not block.get("cells"):
        return None
    n = sum(int(c["n"]) for c in block["cells"])
    return {p: {"n": n, "ADE": sum(c["ADE"][p] * c["n"] for c in block["cells"]) / n,
                "FDE": sum(c["FDE"][p] * c["n"] for c in block["cells"]) / n} for p in block["predictors"]}
