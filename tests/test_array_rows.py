"""The array-rows mixin behind ``len()`` and ``take()`` of the row dataclasses."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pytest

from sfem_sumo.array_rows import ArrayRows
from sfem_sumo.data.trajectories import Trajectories
from sfem_sumo.sim.history import History


@dataclass(frozen=True)
class _Inner(ArrayRows):
    v: np.ndarray


@dataclass(frozen=True)
class _Outer(ArrayRows):
    name: str
    a: np.ndarray
    b: np.ndarray
    inner: _Inner | None = None


def test_len_is_the_first_array_fields_rows():
    t = Trajectories("f.txt", np.arange(3), np.zeros(3, np.int64), np.zeros((3, 2)), np.zeros(3, np.int64))
    assert len(t) == 3
    h = History(tick=4, xy=np.zeros((2, 8, 2)), class_id=np.zeros(2, np.int64), track_ids=np.array([1, 5]),
                agent_ids=np.array(["a", "b"], dtype=object))
    assert len(h) == 2
    assert len(_Outer("x", np.empty((0, 2)), np.empty(0))) == 0


def test_take_indexes_arrays_and_nested_rows_and_keeps_the_rest():
    o = _Outer("x", np.arange(4), np.arange(8).reshape(4, 2), _Inner(np.array([10, 11, 12, 13])))
    got = o.take(np.array([2, 0]))
    assert type(got) is _Outer and got.name == "x" and len(got) == 2
    np.testing.assert_array_equal(got.a, [2, 0])
    np.testing.assert_array_equal(got.b, [[4, 5], [0, 1]])
    np.testing.assert_array_equal(got.inner.v, [12, 10])
    mask = o.take(np.array([True, False, False, True]))
    np.testing.assert_array_equal(mask.a, [0, 3])
    assert o.take(np.array([1])).inner is not None and _Outer("y", np.arange(2), np.arange(2)).take([1]).inner is None


def test_a_dataclass_without_arrays_has_no_length():
    @dataclass(frozen=True)
    class _Empty(ArrayRows):
        name: str

    with pytest.raises(TypeError):
        len(_Empty("x"))
