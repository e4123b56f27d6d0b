"""The map: SUMO network, thinned observed tracks and a few agents' past, predicted and true futures.

Drawn in world coordinates: SVG x = SUMO x, SVG y = -SUMO y (SUMO's y axis points up), with a
viewBox around the area, so the aspect ratio is the true one. Lane strokes are in metres (their
real width); trajectory strokes use ``vector-effect: non-scaling-stroke`` so they stay a few pixels
wide at any zoom. The network is drawn once, inside the overview map's ``<defs>``, and reused by
the close-ups with ``<use>``.
"""

from __future__ import annotations

import logging
import math
from collections.abc import Sequence

import numpy as np

from sfem_sumo.report.fmt import esc, fcoord, fnum
from sfem_sumo.report.inputs import RunInputs, Selected

log = logging.getLogger(__name__)

NET_ID = "sfem-net"
PAST = "#444444"
TRUE = "#1a9641"
PRED = "#1f5fbf"
CV = "#d9690e"
CLASS_COLOURS = {
    "Pedestrian": "#7b3294",
    "Biker": "#008837",
    "Car": "#2b83ba",
    "Bus": "#d7191c",
    "Skater": "#e08214",
    "Cart": "#8c510a",
}
OTHER_COLOUR = "#666666"
MAX_NET_POINTS = 40000  # above this, lanes are thinned (every k-th shape point kept)


def class_colour(name: str) -> str:
    return CLASS_COLOURS.get(name, OTHER_COLOUR)


def _pts(shape: Sequence[Sequence[float]], k: int = 1, digits: int = 1) -> str:
    shape = list(shape)
    if k > 1 and len(shape) > 2:
        shape = shape[:-1:k] + [shape[-1]]
    return " ".join(f"{fcoord(p[0], digits)},{fcoord(-p[1], digits)}" for p in shape)


def _path(xy: np.ndarray, digits: int = 2) -> str:
    """SVG path data through the finite points of an (N, 2) array; NaNs break the line."""
    out, pen = [], "M"
    for x, y in xy:
        if math.isfinite(x) and math.isfinite(y):
            out.append(f"{pen}{fcoord(x, digits)},{fcoord(-y, digits)}")
            pen = "L"
        else:
            pen = "M"
    return "".join(out)


def net_bbox(net) -> tuple[float, float, float, float] | None:
    xs, ys = [], []
    for e in net.getEdges():
        for lane in e.getLanes():
            for x, y in lane.getShape():
                xs.append(x)
                ys.append(y)
    for n in net.getNodes():
        for x, y in n.getShape() or []:
            xs.append(x)
            ys.append(y)
    if not xs:
        return None
    return min(xs), min(ys), max(xs), max(ys)


def net_layer(net) -> str:
    """The network as an SVG group (world coordinates): junctions, walking areas, roads,
    sidewalks and bike lanes lighter, zebra crossings. Internal (junction) lanes are skipped: the
    junction polygons cover them."""
    n_points = sum(len(lane.getShape()) for e in net.getEdges() for lane in e.getLanes())
    k = max(1, math.ceil(n_points / MAX_NET_POINTS))
    junctions, walking, roads, side, bike, cross = [], [], [], [], [], []
    for node in net.getNodes():
        shape = node.getShape() or []
        if len(shape) >= 3 and node.getType() != "internal":
            junctions.append(f'<polygon points="{_pts(shape, k)}"/>')
    for e in net.getEdges():
        fn = e.getFunction()
        if fn == "internal":
            continue
        for lane in e.getLanes():
            shape = lane.getShape()
            if len(shape) < 2:
                continue
            w = fcoord(lane.getWidth(), 2)
            if fn == "walkingarea":
                if len(shape) >= 3:
                    walking.append(f'<polygon points="{_pts(shape, k)}"/>')
                continue
            line = f'<polyline points="{_pts(shape, k)}" stroke-width="{w}"/>'
            if fn == "crossing":
                cross.append(line)
                continue
            perms = lane.getPermissions()
            if perms == {"pedestrian"}:
                side.append(line)
            elif perms == {"bicycle"}:
                bike.append(line)
            else:
                roads.append(line)
    return (
        f'<g id="{NET_ID}" fill="none" stroke-linejoin="round">'
        f'<g fill="#d6d6d6" stroke="#d6d6d6" stroke-width="0.3">{"".join(junctions)}</g>'
        f'<g fill="#e6e1d3">{"".join(walking)}</g>'
        f'<g stroke="#c4c4c4">{"".join(roads)}</g>'
        f'<g stroke="#e6e1d3">{"".join(side)}</g>'
        f'<g stroke="#cfdde6">{"".join(bike)}</g>'
        f'<g stroke="#fafafa" stroke-dasharray="0.5 0.5">{"".join(cross)}</g>'
        "</g>"
    )


def _bbox_of(arrays: Sequence[np.ndarray]) -> tuple[float, float, float, float] | None:
    pts = [a[np.isfinite(a).all(axis=1)] for a in arrays if a.size]
    pts = [p for p in pts if p.size]
    if not pts:
        return None
    allp = np.concatenate(pts)
    return (
        float(allp[:, 0].min()),
        float(allp[:, 1].min()),
        float(allp[:, 0].max()),
        float(allp[:, 1].max()),
    )


def _union(a, b):
    if a is None:
        return b
    if b is None:
        return a
    return min(a[0], b[0]), min(a[1], b[1]), max(a[2], b[2]), max(a[3], b[3])


def _viewbox(bb, pad_frac=0.03, min_span=10.0):
    x0, y0, x1, y1 = bb
    cx, cy = (x0 + x1) / 2, (y0 + y1) / 2
    w, h = max(x1 - x0, min_span), max(y1 - y0, min_span)
    w, h = w * (1 + 2 * pad_frac), h * (1 + 2 * pad_frac)
    return cx - w / 2, -(cy + h / 2), w, h  # SVG y = -SUMO y


def _size(w: float, h: float, max_w: int, max_h: int) -> tuple[int, int]:
    s = min(max_w / w, max_h / h)
    return max(1, round(w * s)), max(1, round(h * s))


def _agent_paths(s: Selected, mpp: float, with_cv: bool) -> str:
    """Past, true future, prediction (and CV) of one agent; the future lines start at the
    present position when it is known."""
    now = s.past[-1:] if len(s.past) else np.zeros((0, 2))
    ns = ' vector-effect="non-scaling-stroke"'
    out = []
    if len(s.past) >= 2:
        out.append(f'<path d="{_path(s.past)}" stroke="{PAST}" stroke-width="2.2"{ns}/>')
    if with_cv:
        out.append(
            f'<path d="{_path(np.vstack([now, s.cv]))}" stroke="{CV}" stroke-width="1.6" '
            f'stroke-dasharray="2 3"{ns}/>'
        )
    out.append(
        f'<path d="{_path(np.vstack([now, s.true]))}" stroke="{TRUE}" stroke-width="2.2"{ns}/>'
    )
    out.append(
        f'<path d="{_path(np.vstack([now, s.pred]))}" stroke="{PRED}" stroke-width="2.2" '
        f'stroke-dasharray="6 3"{ns}/>'
    )
    r = fcoord(3.0 * mpp, 3)
    for arr, colour in ((s.true, TRUE), (s.pred, PRED)):
        ok = arr[np.isfinite(arr).all(axis=1)]
        if len(ok):
            out.append(
                f'<circle cx="{fcoord(ok[-1, 0])}" cy="{fcoord(-ok[-1, 1])}" r="{r}" fill="{colour}"/>'
            )
    if len(now):
        out.append(
            f'<circle cx="{fcoord(now[0, 0])}" cy="{fcoord(-now[0, 1])}" r="{r}" fill="#fff" '
            f'stroke="{PAST}" stroke-width="1.5"{ns}/>'
        )
    return "".join(out)


def _anchor(s: Selected) -> np.ndarray | None:
    for arr in (s.past[-1:], s.true[:1], s.pred[:1]):
        if len(arr) and np.isfinite(arr[0]).all():
            return arr[0]
    return None


def _scale_bar(vx, vy, vw, vh, mpp) -> str:
    target = 120 * mpp  # about 120 px
    mag = 10 ** math.floor(math.log10(target))
    length = max(m * mag for m in (1, 2, 5) if m * mag <= target)
    x = vx + 14 * mpp
    y = vy + vh - 14 * mpp
    return (
        f'<g><path d="M{fcoord(x)},{fcoord(y - 4 * mpp)}V{fcoord(y)}H{fcoord(x + length)}'
        f'V{fcoord(y - 4 * mpp)}" fill="none" stroke="#333" stroke-width="1.5" '
        'vector-effect="non-scaling-stroke"/>'
        f"{_label(x + length / 2, -(y - 6 * mpp), f'{length:g} m', mpp, anchor='middle')}</g>"
    )


def overview_map(run: RunInputs, max_w: int = 1140, max_h: int = 860) -> tuple[str, bool]:
    """The overview SVG; returns (svg, has_net_defs). Empty string when there is nothing to draw."""
    bb_net = None
    net_svg = ""
    if run.net is not None:
        try:
            bb_net = net_bbox(run.net)
            net_svg = net_layer(run.net)
        except Exception as e:  # noqa: BLE001 - an odd net must not cost the rest of the map
            log.warning("report: cannot draw network %s: %s", run.net_path, e)
            run.note(f"The network could not be drawn ({type(e).__name__}: {e}).")
            net_svg, bb_net = "", None
    tr = run.tracks
    bb_tracks = None
    if tr is not None and len(tr):
        bb_tracks = (
            float(tr["x"].min()),
            float(tr["y"].min()),
            float(tr["x"].max()),
            float(tr["y"].max()),
        )
    bb_sel = _bbox_of([a for s in run.selected for a in (s.past, s.pred, s.true)])
    bb = _union(_union(bb_net, bb_tracks), bb_sel)
    if bb is None:
        return "", False
    vx, vy, vw, vh = _viewbox(bb)
    W, H = _size(vw, vh, max_w, max_h)
    mpp = vw / W
    out = [
        f'<svg class="map" role="img" aria-label="network map" width="{W}" height="{H}" '
        f'viewBox="{fcoord(vx)} {fcoord(vy)} {fcoord(vw)} {fcoord(vh)}" '
        'fill="none" stroke-linecap="round" stroke-linejoin="round">'
    ]
    if net_svg:
        out.append(f"<defs>{net_svg}</defs>")
    out.append(
        f'<rect x="{fcoord(vx)}" y="{fcoord(vy)}" width="{fcoord(vw)}" height="{fcoord(vh)}" fill="#f7f7f4"/>'
    )
    if net_svg:
        out.append(f'<use href="#{NET_ID}"/>')
    if tr is not None and len(tr):
        out.append(_track_layer(tr))
    for s in run.selected:
        out.append(f"<g>{_agent_paths(s, mpp, with_cv=False)}</g>")
    placed: list[tuple[float, float]] = []
    for i, s in enumerate(run.selected, 1):
        a = _anchor(s)
        if a is None:
            continue
        x, y = a[0] + 5 * mpp, a[1] + 5 * mpp
        while any(abs(x - px) < 12 * mpp and abs(y - py) < 14 * mpp for px, py in placed):
            y -= 14 * mpp  # move down (SUMO y up) until clear of the labels already placed
        placed.append((x, y))
        out.append(_label(x, y, str(i), mpp, px=13, bold=True))
    out.append(_scale_bar(vx, vy, vw, vh, mpp))
    out.append("</svg>")
    return "".join(out), bool(net_svg)


def _track_layer(tr) -> str:
    """Observed tracks, thin and pale, coloured by class (rows sorted by track, then time); a
    line breaks where ``segment`` changes (a time gap or a jump, :func:`~sfem_sumo.report.inputs.track_breaks`)."""
    tid = tr["segment"].to_numpy() if "segment" in tr else tr["track_id"].to_numpy()
    cls = tr["class"].to_numpy()
    xy = tr[["x", "y"]].to_numpy(dtype=float)
    cuts = np.flatnonzero((tid[1:] != tid[:-1]) | (cls[1:] != cls[:-1])) + 1
    groups: dict[str, list[str]] = {}
    for lo, hi in zip(np.r_[0, cuts], np.r_[cuts, len(tid)]):
        if hi - lo < 2:
            continue
        d = _path(xy[lo:hi], 1)
        groups.setdefault(str(cls[lo]), []).append(
            f'<path d="{d}" vector-effect="non-scaling-stroke"/>'
        )
    return "".join(
        f'<g stroke="{class_colour(c)}" stroke-opacity="0.3" stroke-width="1">{"".join(p)}</g>'
        for c, p in groups.items()
    )


def _label(
    x: float,
    y: float,
    text: str,
    mpp: float,
    px: float = 11,
    anchor: str = "start",
    bold: bool = False,
) -> str:
    """Text at SUMO (x, y) with a white halo, sized in screen pixels."""
    weight = ' font-weight="700"' if bold else ""
    return (
        f'<text x="{fcoord(x)}" y="{fcoord(-y)}" font-size="{fcoord(px * mpp, 3)}" '
        f'text-anchor="{anchor}"{weight} fill="#222" stroke="#fff" '
        f'stroke-width="{fcoord(3 * mpp, 3)}" paint-order="stroke">{esc(text)}</text>'
    )


def closeups(run: RunInputs, has_net: bool, size: int = 250) -> list[str]:
    """One zoomed panel per selected agent (HTML figure with the SVG and a caption)."""
    figs = []
    for i, s in enumerate(run.selected, 1):
        bb = _bbox_of([s.past, s.pred, s.true, s.cv])
        if bb is None:
            continue
        x0, y0, x1, y1 = bb
        span = max(x1 - x0, y1 - y0, 12.0) * 1.25
        cx, cy = (x0 + x1) / 2, (y0 + y1) / 2
        vx, vy, vw, vh = cx - span / 2, -cy - span / 2, span, span
        mpp = span / size
        net = f'<use href="#{NET_ID}"/>' if has_net else ""
        svg = (
            f'<svg class="closeup" role="img" aria-label="agent {i}" width="{size}" height="{size}" '
            f'viewBox="{fcoord(vx)} {fcoord(vy)} {fcoord(vw)} {fcoord(vh)}" fill="none" '
            'stroke-linecap="round" stroke-linejoin="round">'
            f'<rect x="{fcoord(vx)}" y="{fcoord(vy)}" width="{fcoord(vw)}" height="{fcoord(vh)}" fill="#f7f7f4"/>'
            f"{net}{_agent_paths(s, mpp, with_cv=True)}{_scale_bar(vx, vy, vw, vh, mpp)}</svg>"
        )
        ade, fde = s.errors("pred", run.eval_step)
        cade, cfde = s.errors("cv", run.eval_step)
        cap = (
            f'<figcaption><b>{i}</b> <span class="swatch" style="background:{class_colour(s.cls)}"></span>'
            f"{esc(s.cls)} <code>{esc(s.agent_id)}</code> at t = {fnum(s.time, 1)} s<br>"
            f"FDE {fnum(fde)} vs CV {fnum(cfde)} m; ADE {fnum(ade)} vs {fnum(cade)} m</figcaption>"
        )
        figs.append(f"<figure>{svg}{cap}</figure>")
    return figs
