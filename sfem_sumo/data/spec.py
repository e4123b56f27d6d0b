"""What a data set's (and so a model's) coordinates mean: :class:`DataSpec`.

Defined here, in the data layer, so that readers and converters (``data.units``,
``data.resample``) describe data without importing the checkpoint layer; ``checkpoint`` stores a
model's ``DataSpec`` and imports it from here.
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class DataSpec:
    """What the model's coordinates mean: units and the time step of one frame.

    Attributes:
        units: "px" or "m".
        time_step: seconds per frame (SDD 1/3 s, SUMO 0.4 s).
        meters_per_unit: metres per unit when known (SDD's estimated scale), else None.
    """

    units: str = "px"
    time_step: float = 1.0 / 3.0
    meters_per_unit: float | None = None
