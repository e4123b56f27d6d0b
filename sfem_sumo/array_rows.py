"""A mixin for frozen dataclasses whose array fields hold one row per item (agent, pair, file row).

Such a dataclass keeps N items as parallel numpy arrays that share their first axis (N); its
other fields (a tick, a source name) describe all rows at once.
"""

from __future__ import annotations

import dataclasses

import numpy as np


class ArrayRows:
    """``len()`` and ``take()`` for a dataclass of parallel arrays (one row per item).

    The number of rows is the first axis of the first field that holds a numpy array.
    """

    def __len__(self) -> int:
        for f in dataclasses.fields(self):
            value = getattr(self, f.name)
            if isinstance(value, np.ndarray):
                return int(value.shape[0])
        raise TypeError(f"{type(self).__name__} has no array field")

    def take(self, rows: np.ndarray):
        """The items at ``rows`` (an index or boolean array over the N rows), in that order: every
        array field indexed, a nested row dataclass (one with its own ``take``, such as another
        :class:`ArrayRows`) taken the same way, other fields kept."""
        values = {}
        for f in dataclasses.fields(self):
            value = getattr(self, f.name)
            if isinstance(value, np.ndarray):
                value = value[rows]
            elif dataclasses.is_dataclass(value) and callable(getattr(value, "take", None)):
                value = value.take(rows)
            values[f.name] = value
        return type(self)(**values)
