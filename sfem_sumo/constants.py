"""The time grid every part of the project shares: the 0.4 s tick, 8 observed and 12 predicted steps.

One tick of the simulation is one frame of the trajectory data (``sfem_sumo.sim`` steps SUMO in
ticks of :data:`TICK_SECONDS`); a model observes :data:`OBS_STEPS` frames (2.8 s) and predicts the
next :data:`HORIZON_STEPS` (4.8 s), the evaluation protocol of the SFEM-GCN paper. This module
imports nothing, so any layer may use it.
"""

#: Simulated seconds per tick (one frame of the trajectory data).
TICK_SECONDS: float = 0.4

#: Observed steps of history a model sees (8 ticks = 2.8 s from the first to the last).
OBS_STEPS: int = 8

#: Predicted steps (12 ticks = 4.8 s ahead).
HORIZON_STEPS: int = 12
