"""Numeric command-line options checked over their whole type, for ``argparse``'s ``type=``.

Each function returns a converter that accepts a string and returns the number, or raises
``argparse.ArgumentTypeError`` with one line saying what is wrong (argparse then prints
``sfem-sumo: error: argument --NAME: ...`` and exits 2). Floats must be finite (NaN and
infinities are refused); integers must fit the range the code hands them to (a SUMO seed is a C
``int``; thread and process counts a small positive number).
"""

from __future__ import annotations

import argparse
import math
from collections.abc import Callable

#: the largest value a C ``int`` holds (SUMO's ``--seed``, numba's and torch's thread counts)
INT_MAX = 2**31 - 1
#: at most this many threads or processes (more than any machine this runs on has cores)
MAX_WORKERS = 1024


def integer(lo: int | None = None, hi: int | None = INT_MAX) -> Callable[[str], int]:
    """An integer in ``[lo, hi]`` (``None``: no bound on that side)."""

    def convert(text: str) -> int:
        try:
            value = int(text.strip())
        except ValueError:
            raise argparse.ArgumentTypeError(f"{text!r} is not an integer") from None
        if (lo is not None and value < lo) or (hi is not None and value > hi):
            raise argparse.ArgumentTypeError(f"{text} must be {_range(lo, hi)}")
        return value

    return convert


def number(lo: float | None = None, hi: float | None = None, lo_open: bool = False,
           hi_open: bool = False) -> Callable[[str], float]:
    """A finite float in the range ``lo .. hi`` (``lo_open``/``hi_open``: that bound excluded)."""

    def convert(text: str) -> float:
        try:
            value = float(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{text!r} is not a number") from None
        if not math.isfinite(value) or not _within(value, lo, hi, lo_open, hi_open):
            raise argparse.ArgumentTypeError(f"{text} must be a finite number {_range(lo, hi, lo_open, hi_open)}")
        return value

    return convert


def numbers(count: int, what: str, lo: float | None = None, lo_open: bool = False) -> Callable[[str], tuple[float, ...]]:
    """``count`` comma-separated finite numbers, each at least ``lo`` (``what`` names them for the message)."""
    one = number(lo=lo, lo_open=lo_open)

    def convert(text: str) -> tuple[float, ...]:
        items = text.split(",")
        if len(items) != count:
            raise argparse.ArgumentTypeError(f"expected {what}, got {text!r}")
        try:
            return tuple(one(item) for item in items)
        except argparse.ArgumentTypeError as exc:
            raise argparse.ArgumentTypeError(f"{text!r}: each of {what} {str(exc).split(' ', 1)[1]}") from None

    return convert


#: a random seed: SUMO's ``--seed`` is a C int, numpy's generators refuse negative seeds
seed = integer(0, INT_MAX)
#: a count of threads or processes
workers = integer(1, MAX_WORKERS)
#: a count of at least one (ticks, samples, scenes, epochs, ...)
positive_int = integer(1)
#: a count that may be zero
count = integer(0)
#: a duration or length in seconds or metres, > 0
positive = number(lo=0.0, lo_open=True)
#: a value >= 0
non_negative = number(lo=0.0)


def _within(value: float, lo, hi, lo_open: bool, hi_open: bool) -> bool:
    if lo is not None and (value <= lo if lo_open else value < lo):
        return False
    return not (hi is not None and (value >= hi if hi_open else value > hi))


def _fmt(v) -> str:
    return f"{v:g}" if isinstance(v, float) else str(v)


def _range(lo, hi, lo_open: bool = False, hi_open: bool = False) -> str:
    if lo is not None and hi is not None:
        return f"in {'(' if lo_open else '['}{_fmt(lo)}, {_fmt(hi)}{')' if hi_open else ']'}"
    if lo is not None:
        return f"{'>' if lo_open else 'at least'} {_fmt(lo)}"
    if hi is not None:
        return f"{'<' if hi_open else 'at most'} {_fmt(hi)}"
    return ""


def check_display(environ=None, platform: str | None = None) -> None:
    """``--gui`` needs a graphical session: on Linux (and other X11 systems) ``DISPLAY`` or
    ``WAYLAND_DISPLAY`` must be set, else sumo-gui exits at once and TraCI only says "TraCI server
    already finished". Raises :class:`~sfem_sumo.errors.UserError` with the cause."""
    import os
    import sys

    from sfem_sumo.errors import UserError

    environ = os.environ if environ is None else environ
    platform = sys.platform if platform is None else platform
    if platform.startswith(("win", "darwin")):
        return
    if not (environ.get("DISPLAY") or environ.get("WAYLAND_DISPLAY")):
        raise UserError("--gui: no display (DISPLAY is not set), so sumo-gui cannot open its window; run without "
                        "--gui, in a graphical session, with X forwarding (ssh -X) or under xvfb-run")
