"""Small inline-SVG charts: axes with ticks, line panels, a histogram, a scatter, HTML legends.

No dependencies beyond numpy. Every text label is escaped; coordinates are rounded to keep the
page small.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from sfem_sumo.report.fmt import esc, fcoord

MODEL_COLOUR = "#1f5fbf"
CV_COLOUR = "#d9690e"
GRID = "#e6e6e6"
AXIS = "#777"
TEXT = "#333"


def nice_ticks(lo: float, hi: float, n: int = 5, cover: bool = True) -> list[float]:
    """About ``n`` round tick values: spanning [lo, hi] (``cover``) or lying inside it."""
    if not (math.isfinite(lo) and math.isfinite(hi)):
        return []
    if hi <= lo:
        hi = lo + 1.0
    raw = (hi - lo) / max(n, 1)
    mag = 10 ** math.floor(math.log10(raw))
    step = next(m * mag for m in (1, 2, 2.5, 5, 10) if m * mag >= raw)
    eps = step * 1e-6
    if cover:
        first, last = math.floor(lo / step + 1e-9) * step, math.ceil(hi / step - 1e-9) * step
    else:
        first, last = math.ceil(lo / step - 1e-9) * step, math.floor(hi / step + 1e-9) * step
    count = int(round((last - first) / step)) + 1
    return [round(first + i * step, 10) for i in range(count) if first + i * step <= last + eps]


def tick_label(v: float) -> str:
    if v == 0:
        return "0"
    if abs(v) >= 1000:
        return f"{v:,.0f}"
    if float(v).is_integer():
        return str(int(v))
    return f"{v:g}"


@dataclass
class Frame:
    """Maps data coordinates to pixels inside a chart of ``width`` x ``height`` px."""

    width: int
    height: int
    x0: float
    x1: float
    y0: float
    y1: float
    left: int = 48
    right: int = 12
    top: int = 12
    bottom: int = 36

    @property
    def pw(self) -> float:
        return self.width - self.left - self.right

    @property
    def ph(self) -> float:
        return self.height - self.top - self.bottom

    def sx(self, x: float) -> float:
        span = (self.x1 - self.x0) or 1.0
        return self.left + (x - self.x0) / span * self.pw

    def sy(self, y: float) -> float:
        span = (self.y1 - self.y0) or 1.0
        return self.top + self.ph - (y - self.y0) / span * self.ph

    def axes(
        self,
        xticks: Sequence[float],
        yticks: Sequence[float],
        xlabel: str = "",
        ylabel: str = "",
        xfmt=tick_label,
        yfmt=tick_label,
    ) -> list[str]:
        out = []
        b = self.top + self.ph
        for t in yticks:
            y = fcoord(self.sy(t), 1)
            out.append(
                f'<line x1="{self.left}" x2="{fcoord(self.left + self.pw, 1)}" y1="{y}" y2="{y}" '
                f'stroke="{GRID}"/>'
                f'<text x="{self.left - 5}" y="{y}" dy="0.32em" text-anchor="end">{esc(yfmt(t))}</text>'
            )
        for t in xticks:
            x = fcoord(self.sx(t), 1)
            out.append(
                f'<line x1="{x}" x2="{x}" y1="{b}" y2="{b + 4}" stroke="{AXIS}"/>'
                f'<text x="{x}" y="{b + 15}" text-anchor="middle">{esc(xfmt(t))}</text>'
            )
        out.append(
            f'<path d="M{self.left},{self.top}V{fcoord(b, 1)}H{fcoord(self.left + self.pw, 1)}" '
            f'fill="none" stroke="{AXIS}"/>'
        )
        if xlabel:
            out.append(
                f'<text x="{fcoord(self.left + self.pw / 2, 1)}" y="{self.height - 4}" '
                f'text-anchor="middle">{esc(xlabel)}</text>'
            )
        if ylabel:
            cy = fcoord(self.top + self.ph / 2, 1)
            out.append(
                f'<text transform="translate(12,{cy}) rotate(-90)" text-anchor="middle">'
                f"{esc(ylabel)}</text>"
            )
        return out


def svg_open(width: int, height: int, label: str, cls: str = "chart") -> str:
    return (
        f'<svg class="{cls}" role="img" aria-label="{esc(label)}" width="{width}" height="{height}" '
        f'viewBox="0 0 {width} {height}" font-size="11" fill="{TEXT}">'
    )


def polyline(
    frame: Frame,
    xs: Sequence[float],
    ys: Sequence[float],
    colour: str,
    dash: str = "",
    width: float = 2.0,
    title: str = "",
) -> str:
    """A polyline through the finite points (non-finite points break the line)."""
    segments: list[list[str]] = [[]]
    for x, y in zip(xs, ys):
        if math.isfinite(x) and math.isfinite(y):
            segments[-1].append(f"{fcoord(frame.sx(x), 1)},{fcoord(frame.sy(y), 1)}")
        elif segments[-1]:
            segments.append([])
    d = "".join("M" + "L".join(s) for s in segments if s)
    if not d:
        return ""
    dash_attr = f' stroke-dasharray="{dash}"' if dash else ""
    dots = "".join(
        f'<circle cx="{p.split(",")[0]}" cy="{p.split(",")[1]}" r="2.2" fill="{colour}"/>'
        for s in segments
        for p in s
    )
    t = f"<title>{esc(title)}</title>" if title else ""
    return (
        f'<g><path d="{d}" fill="none" stroke="{colour}" stroke-width="{width}"{dash_attr} '
        f'stroke-linejoin="round">{t}</path>{dots}</g>'
    )


def legend(items: Sequence[tuple], kind: str = "line") -> str:
    """HTML legend; items are (label, colour, dash[, kind]); kind "line", "box" or "dot"."""
    parts = []
    for item in items:
        label, colour, dash = item[:3]
        kind = item[3] if len(item) > 3 else kind
        dash_attr = f' stroke-dasharray="{dash}"' if dash else ""
        if kind == "box":
            sw = (
                f'<svg width="18" height="12"><rect x="1" y="1" width="16" height="10" '
                f'fill="{colour}" fill-opacity="0.45" stroke="{colour}"{dash_attr}/></svg>'
            )
        elif kind == "dot":
            sw = f'<svg width="14" height="12"><circle cx="7" cy="6" r="4" fill="{colour}"/></svg>'
        else:
            sw = (
                f'<svg width="30" height="12"><line x1="1" y1="6" x2="29" y2="6" stroke="{colour}" '
                f'stroke-width="2.5"{dash_attr}/></svg>'
            )
        parts.append(f'<span class="lg">{sw}{esc(label)}</span>')
    return f'<div class="legend">{"".join(parts)}</div>'


def line_panel(
    title: str,
    series: Sequence[tuple[str, Sequence[float], Sequence[float], str, str]],
    xlabel: str,
    ylabel: str,
    width: int = 340,
    height: int = 230,
    xfmt=tick_label,
) -> str:
    """One small chart; series are (name, xs, ys, colour, dash)."""
    xs_all = [x for _, xs, ys, _, _ in series for x, y in zip(xs, ys) if math.isfinite(y)]
    ys_all = [y for _, _, ys, _, _ in series for y in ys if math.isfinite(y)]
    if not ys_all:
        return ""
    x0, x1 = min(xs_all), max(xs_all)
    if x1 <= x0:
        x1 = x0 + 1
    yt = nice_ticks(0.0, max(ys_all) * 1.05 or 1.0, 4)
    frame = Frame(width, height, x0, x1, 0.0, yt[-1] if yt else 1.0, top=26)
    xt = nice_ticks(x0, x1, 6, cover=False)
    out = [svg_open(width, height, title)]
    out.append(
        f'<text x="{frame.left}" y="15" font-weight="600" font-size="12.5">{esc(title)}</text>'
    )
    out += frame.axes(xt, yt, xlabel, ylabel, xfmt=xfmt)
    for name, xs, ys, colour, dash in series:
        out.append(polyline(frame, xs, ys, colour, dash, title=name))
    out.append("</svg>")
    return "".join(out)


def log_ticks(lo: float, hi: float) -> list[float]:
    """1-2-5 ticks between lo and hi (both > 0) for a log axis."""
    out = []
    for e in range(math.floor(math.log10(lo)) - 1, math.ceil(math.log10(hi)) + 1):
        for m in (1, 2, 5):
            v = m * 10.0**e
            if lo * (1 - 1e-9) <= v <= hi * (1 + 1e-9):
                out.append(float(f"{v:.10g}"))
    if len(out) > 9:  # a wide range: decades only
        out = [v for v in out if float(round(math.log10(v), 9)).is_integer()]
    return out


def histogram(
    values: Sequence[tuple[str, np.ndarray, str, str]],
    xlabel: str,
    width: int = 760,
    height: int = 300,
    bins: int = 36,
) -> str:
    """Overlaid histograms on shared logarithmic bins; values are (name, data, colour, dash).

    Errors span decades (a pedestrian's centimetres, a turning car's metres), so the x axis is
    logarithmic, from the 0.5th percentile of all data (at least 1 cm) to the 99.5th; smaller and larger values
    are counted in the first and last bins, which the chart says.
    """
    data = [np.asarray(v, float) for _, v, _, _ in values]
    data = [d[np.isfinite(d)] for d in data]
    pooled = np.concatenate(data) if data else np.zeros(0)
    if pooled.size == 0:
        return ""
    pos = pooled[pooled > 0]
    if pos.size == 0:
        pos = np.array([1e-3, 1.0])
    lo = max(float(np.percentile(pos, 0.5)), 0.01)  # below 1 cm: "exact", first bin
    hi = float(np.percentile(pos, 99.5))
    if hi <= lo * 1.5:
        lo, hi = lo / 2, hi * 2
    lo, hi = 10 ** (math.floor(math.log10(lo) * 4) / 4), 10 ** (math.ceil(math.log10(hi) * 4) / 4)
    edges = np.logspace(math.log10(lo), math.log10(hi), bins + 1)
    counts = []
    for d in data:
        c, _ = np.histogram(np.clip(d, lo, hi * 0.999999), bins=edges)
        counts.append(c)
    top = max(int(c.max()) for c in counts) or 1
    yt = nice_ticks(0, top * 1.05, 4)
    lx0, lx1 = math.log10(lo), math.log10(hi)
    frame = Frame(width, height, lx0, lx1, 0.0, yt[-1] if yt else top, left=54)
    xt = [math.log10(v) for v in log_ticks(lo, hi)]
    out = [svg_open(width, height, "histogram of final errors")]
    out += frame.axes(
        xt, yt, xlabel, "predictions", xfmt=lambda v: tick_label(float(f"{10**v:.3g}"))
    )
    lx = np.log10(edges)
    for k, ((name, _, colour, dash), c) in enumerate(zip(values, counts)):
        if k == 0:  # filled bars
            for i, n in enumerate(c):
                if n == 0:
                    continue
                x = frame.sx(lx[i]) + 0.5
                w = frame.sx(lx[i + 1]) - frame.sx(lx[i]) - 1
                y = frame.sy(n)
                out.append(
                    f'<rect x="{fcoord(x, 1)}" y="{fcoord(y, 1)}" width="{fcoord(w, 1)}" '
                    f'height="{fcoord(frame.sy(0) - y, 1)}" fill="{colour}" fill-opacity="0.45">'
                    f"<title>{esc(name)}: {n} in [{edges[i]:.3g}, {edges[i + 1]:.3g})</title></rect>"
                )
        else:  # outlined steps
            pts = [f"{fcoord(frame.sx(lx0), 1)},{fcoord(frame.sy(0), 1)}"]
            for i, n in enumerate(c):
                y = fcoord(frame.sy(n), 1)
                pts.append(f"{fcoord(frame.sx(lx[i]), 1)},{y}")
                pts.append(f"{fcoord(frame.sx(lx[i + 1]), 1)},{y}")
            pts.append(f"{fcoord(frame.sx(lx1), 1)},{fcoord(frame.sy(0), 1)}")
            dash_attr = f' stroke-dasharray="{dash}"' if dash else ""
            out.append(
                f'<polyline points="{" ".join(pts)}" fill="none" stroke="{colour}" '
                f'stroke-width="2"{dash_attr}><title>{esc(name)}</title></polyline>'
            )
    out.append(
        f'<text x="{fcoord(frame.sx(lx1), 1)}" y="{frame.top + 2}" text-anchor="end" fill="#777">'
        f"log scale; first bin includes errors &lt; {edges[1]:.3g}, last bin \u2265 "
        f"{edges[-2]:.3g}</text>"
    )
    out.append("</svg>")
    return "".join(out)


def scatter(
    xs: np.ndarray,
    ys: np.ndarray,
    xlabel: str,
    ylabel: str,
    hlines: Sequence[tuple[str, float, str]] = (),
    width: int = 760,
    height: int = 300,
    max_points: int = 3000,
    colour: str = MODEL_COLOUR,
    y_cap: float | None = None,
) -> str:
    """A scatter of at most ``max_points`` points (evenly thinned) with labelled horizontal lines.

    Points above ``y_cap`` are drawn as triangles on the top edge (outliers such as a warm-up
    tick would otherwise flatten everything else)."""
    ok = np.isfinite(xs) & np.isfinite(ys)
    xs, ys = np.asarray(xs, float)[ok], np.asarray(ys, float)[ok]
    if xs.size == 0:
        return ""
    if xs.size > max_points:
        idx = np.linspace(0, xs.size - 1, max_points).round().astype(int)
        xs, ys = xs[idx], ys[idx]
    hl = [(n, v, c) for n, v, c in hlines if math.isfinite(v)]
    ymax = max(float(ys.max()), *(v for _, v, _ in hl)) if hl else float(ys.max())
    if y_cap is not None and math.isfinite(y_cap) and y_cap > 0:
        ymax = min(ymax, y_cap)
    x0, x1 = float(xs.min()), float(xs.max())
    pad = max((x1 - x0) * 0.03, 0.5)
    xt = nice_ticks(max(0.0, x0 - pad), x1 + pad, 6)
    yt = nice_ticks(0.0, ymax * 1.08 or 1.0, 4)
    top = yt[-1]
    frame = Frame(width, height, xt[0], xt[-1], 0.0, top, left=54)
    out = [svg_open(width, height, "latency against agents per tick")]
    out += frame.axes(xt, yt, xlabel, ylabel)
    inside = ys <= top
    pts = "".join(
        f'<circle cx="{fcoord(frame.sx(x), 1)}" cy="{fcoord(frame.sy(y), 1)}" r="2.4"/>'
        for x, y in zip(xs[inside], ys[inside])
    )
    out.append(f'<g fill="{colour}" fill-opacity="0.45">{pts}</g>')
    above = "".join(
        f'<path d="M{fcoord(frame.sx(x), 1)},{frame.top - 1}l-4,7h8z"><title>{y:.1f}</title></path>'
        for x, y in zip(xs[~inside], ys[~inside])
    )
    if above:
        out.append(f'<g fill="#b22222">{above}</g>')
    for name, v, c in hl:
        if v > top:
            continue
        y = fcoord(frame.sy(v), 1)
        out.append(
            f'<line x1="{frame.left}" x2="{fcoord(frame.left + frame.pw, 1)}" y1="{y}" y2="{y}" '
            f'stroke="{c}" stroke-dasharray="5 3"/>'
            f'<text x="{fcoord(frame.left + frame.pw - 3, 1)}" y="{y}" dy="-3" text-anchor="end" '
            f'fill="{c}">{esc(name)}</text>'
        )
    out.append("</svg>")
    return "".join(out)
