"""Escaping and number formatting for the report. Everything that reaches the page goes through here."""

from __future__ import annotations

import html
import math
from typing import Any

DASH = "\u2013"  # shown for a missing or non-finite number


def esc(value: Any) -> str:
    """HTML-escape any value (text and attributes alike: quotes are escaped too)."""
    return html.escape("" if value is None else str(value), quote=True)


def num(value: Any) -> float:
    """``value`` as a float, NaN when it is missing or not a number (bools are not numbers)."""
    if value is None or isinstance(value, bool):
        return math.nan
    try:
        return float(value)
    except (TypeError, ValueError):
        return math.nan


def finite(value: Any) -> bool:
    return math.isfinite(num(value))


def fnum(value: Any, digits: int = 2, suffix: str = "") -> str:
    """A number with ``digits`` decimals and thousands separators; "–" when missing or NaN."""
    v = num(value)
    if not math.isfinite(v):
        return DASH
    return f"{v:,.{digits}f}{suffix}"


def fint(value: Any) -> str:
    """An integer count with thousands separators; "–" when missing."""
    v = num(value)
    if not math.isfinite(v):
        return DASH
    return f"{int(round(v)):,}"


def fcoord(value: float, digits: int = 2) -> str:
    """A compact SVG coordinate: fixed decimals, trailing zeros stripped."""
    s = f"{value:.{digits}f}".rstrip("0").rstrip(".")
    return "0" if s in ("-0", "") else s
