"""Compiled passes of the simulator side (numba, one thread), each beside the numpy reference it
equals bit for bit (``tests/test_road_context.py``).

- :func:`paths_ahead`: the points ahead of each agent along each continuation of its lane
  (:meth:`sfem_sumo.sim.road.RoadNetwork.context`), in one pass instead of a dozen full-array
  operations over (agents, continuations, points).

Compiled on first use and cached on disk (numba's ``cache=True``).
"""

from __future__ import annotations

import numpy as np
from numba import njit


@njit(cache=True, nogil=True, error_model="numpy", fastmath=False)
def paths_ahead(pos, lane, count, path_offset, path_len, flat_x, flat_y, n_points, spacing, dense_m):
    """Points every ``spacing`` metres from each agent's position along each continuation's dense
    centre line, linear between its ``dense_m`` samples, extrapolated along the last step past its
    end.

    Args:
        pos: (n,) float64 metres along the lane (within it); lane: (n,) int64 lane indices.
        count: (n,) int64 continuations of each agent's lane (at least 1).
        path_offset, path_len: (L, C) int64 where each (lane, continuation)'s dense line starts in
            ``flat_x``/``flat_y`` and how many samples it has.
        flat_x, flat_y: (M,) float32 the dense lines, end to end.

    Returns:
        (n, C, n_points, 2) float32; NaN for continuations past ``count``.
    """
    n, C = pos.shape[0], path_offset.shape[1]
    out = np.empty((n, C, n_points, 2), dtype=np.float32)
    one = np.float32(1.0)
    for i in range(n):
        li = lane[i]
        for c in range(C):
            if c >= count[i]:
                out[i, c, :, :] = np.nan
                continue
            off = path_offset[li, c]
            last = max(path_len[li, c] - 2, 0)  # the last step's start
            step = 1 if last > 0 else 0
            for p in range(n_points):
                u = (pos[i] + p * spacing) / dense_m  # dense steps from the lane's start
                k = min(np.int64(np.floor(u)), last)
                f = np.float32(u - k)
                g = one - f
                b = off + k
                out[i, c, p, 0] = flat_x[b] * g + flat_x[b + step] * f
                out[i, c, p, 1] = flat_y[b] * g + flat_y[b + step] * f
    return out
