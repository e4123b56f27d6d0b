"""The sweep's ``report.html``: per scenario x class tables with 95 % intervals, plots, cells.

Input: the aggregate of :func:`sfem_sumo.sweep.aggregate`. One self-contained page (inline CSS
and SVG, no scripts). Every text that comes from files (scenario and checkpoint names, errors,
conflict keys) is escaped with :func:`~sfem_sumo.report.fmt.esc`.
"""

from __future__ import annotations

import math
from typing import Any

from sfem_sumo.report import charts
from sfem_sumo.report.breakdown import breakdown_table
from sfem_sumo.report.fmt import DASH, esc, fint, fnum, num
from sfem_sumo.report.page import CSS

MODEL = "SFEM-GCN"
BASE = "CV"
EXTRA_CSS = """
td.ci{color:#666;font-size:12px;text-align:left;padding-left:0}
th.grp{border-left:2px solid #ccc}td.grp{border-left:2px solid #ccc}
tr.failed td{background:#fdecec}
.wide{overflow-x:auto}.wide table{font-size:13px}.wide th,.wide td{padding:3px 5px}.wide td.ci{font-size:11.5px}
td.err{text-align:left;white-space:normal;max-width:560px;overflow-wrap:anywhere}
"""


def _ci(stat: dict | None, digits: int = 2) -> tuple[str, str]:
    """(mean, "[lo, hi]") of an interval; the bounds are empty with one seed."""
    stat = stat or {}
    mean = fnum(stat.get("mean"), digits)
    if stat.get("lo") is None or stat.get("hi") is None:
        return mean, ""
    return mean, f"[{fnum(stat['lo'], digits)}, {fnum(stat['hi'], digits)}]"


def _pct(v: Any) -> str:
    x = num(v)
    return DASH if not math.isfinite(x) else f"{100 * x:+.1f} %"


def _pair_cells(model: dict, cv: dict, rel: Any) -> str:
    """Model and CV means with intervals; the lower mean marked; the relative difference."""
    (ma, mci), (ca, cci) = _ci(model), _ci(cv)
    a, b = num((model or {}).get("mean")), num((cv or {}).get("mean"))
    better_m = math.isfinite(a) and math.isfinite(b) and ma != ca and a < b
    better_c = math.isfinite(a) and math.isfinite(b) and ma != ca and b < a
    return (
        f'<td class="grp{" better" if better_m else ""}">{ma}</td><td class="ci">{mci}</td>'
        f'<td{" class=better" if better_c else ""}>{ca}</td><td class="ci">{cci}</td>'
        f'<td class="delta">{_pct(rel)}</td>'
    )


def group_table(group: dict) -> str:
    """Rows overall + classes: scored, ADE and FDE vs CV (with Δ), mADE, mFDE; 95 % intervals."""
    head = (
        '<div class="wide"><table><thead><tr><th class="name" rowspan="2">class</th><th rowspan="2">scored</th>'
        f'<th class="grp" colspan="5">ADE (m): {MODEL} | {BASE} | Δ</th>'
        f'<th class="grp" colspan="5">FDE (m): {MODEL} | {BASE} | Δ</th>'
        '<th class="grp" colspan="2">mADE (m)</th><th colspan="2">mFDE (m)</th></tr>'
        "<tr>" + "<th class=grp>mean</th><th>95 %</th><th>mean</th><th>95 %</th><th></th>" * 2
        + "<th class=grp>mean</th><th>95 %</th><th>mean</th><th>95 %</th></tr></thead><tbody>"
    )
    body = []
    for r in group["rows"]:
        cls = ' class="overall"' if r["row"] == "overall" else ""
        m_ade, m_ci = _ci(r.get("mADE"))
        f_ade, f_ci = _ci(r.get("mFDE"))
        body.append(
            f'<tr{cls}><td class="name">{esc(r["row"])}</td><td>{fint(r.get("scored"))}</td>'
            + _pair_cells(r.get("ADE"), r.get("cv_ADE"), r.get("rel_ADE"))
            + _pair_cells(r.get("FDE"), r.get("cv_FDE"), r.get("rel_FDE"))
            + f'<td class="grp">{m_ade}</td><td class="ci">{m_ci}</td><td>{f_ade}</td><td class="ci">{f_ci}</td></tr>'
        )
    return head + "".join(body) + "</tbody></table></div>"


def _bars(groups: list[dict], key: str, title: str, width: int = 760, height: int = 260) -> str:
    """Grouped bars per scenario (overall row): model and CV means with 95 % whiskers."""
    items = []
    for g in groups:
        row = next((r for r in g["rows"] if r["row"] == "overall"), None)
        if row is not None:
            items.append((g["scenario"], row.get(key) or {}, row.get("cv_" + key) or {}))
    vals = [num(s.get(f)) for _, m, c in items for s in (m, c) for f in ("mean", "hi")]
    vals = [v for v in vals if math.isfinite(v)]
    if not vals:
        return ""
    yt = charts.nice_ticks(0.0, max(vals) * 1.05, 4)
    frame = charts.Frame(width, height, 0.0, float(len(items)), 0.0, yt[-1] if yt else 1.0, left=54, top=26)
    out = [charts.svg_open(width, height, title)]
    out.append(f'<text x="{frame.left}" y="15" font-weight="600" font-size="12.5">{esc(title)}</text>')
    out += frame.axes([], yt, "", "metres")
    slot = frame.pw / max(len(items), 1)
    bar_w = min(40.0, slot * 0.32)
    for i, (name, m, c) in enumerate(items):
        centre = frame.left + slot * (i + 0.5)
        for j, (stat, colour, label) in enumerate(((m, charts.MODEL_COLOUR, MODEL), (c, charts.CV_COLOUR, BASE))):
            mean = num(stat.get("mean"))
            if not math.isfinite(mean):
                continue
            x = centre + (j - 1) * bar_w
            y = frame.sy(mean)
            tip = f"{name}: {label} {fnum(mean)} m"
            out.append(
                f'<rect x="{x:.1f}" y="{y:.1f}" width="{bar_w - 2:.1f}" height="{frame.sy(0) - y:.1f}" '
                f'fill="{colour}" fill-opacity="0.75"><title>{esc(tip)}</title></rect>'
            )
            lo, hi = num(stat.get("lo")), num(stat.get("hi"))
            if math.isfinite(lo) and math.isfinite(hi):
                cx = x + (bar_w - 2) / 2
                out.append(
                    f'<path d="M{cx:.1f},{frame.sy(lo):.1f}V{frame.sy(hi):.1f}M{cx - 4:.1f},{frame.sy(lo):.1f}'
                    f'h8M{cx - 4:.1f},{frame.sy(hi):.1f}h8" stroke="#222" stroke-width="1.2"/>'
                )
        out.append(
            f'<text x="{centre:.1f}" y="{frame.top + frame.ph + 15:.1f}" text-anchor="middle">{esc(name)}</text>'
        )
    out.append("</svg>")
    return "".join(out)


def _horizon(groups: list[dict]) -> str:
    """Mean error by horizon step per scenario (means over seeds), model vs CV."""
    panels = []
    for g in groups:
        h = g.get("per_horizon") or {}
        m, c = h.get("model") or [], h.get("cv") or []
        xs = [0.4 * (i + 1) for i in range(max(len(m), len(c)))]
        series = [(MODEL, xs, [num(v) for v in m], charts.MODEL_COLOUR, ""),
                  (BASE, xs, [num(v) for v in c], charts.CV_COLOUR, "5 3")]
        panel = charts.line_panel(str(g["scenario"]), series, "seconds ahead", "error (m)")
        if panel:
            panels.append(panel)
    if not panels:
        return ""
    legend = charts.legend([(MODEL, charts.MODEL_COLOUR, ""), (BASE, charts.CV_COLOUR, "5 3")])
    return legend + f'<div class="panels">{"".join(panels)}</div>'


def speed_table(groups: list[dict]) -> str:
    """Real-time factor, wall seconds and agents per tick per scenario (95 % intervals)."""
    rows = []
    for g in groups:
        rtf, rci = _ci(g.get("real_time_factor"), 1)
        wall, wci = _ci(g.get("wall_seconds"), 1)
        ag, aci = _ci(g.get("agents_per_tick"), 0)
        rows.append(
            f'<tr><td class="name">{esc(g["checkpoint"])}</td><td class="name">{esc(g["scenario"])}</td>'
            f'<td>{len(g["seeds"])}</td><td>{rtf}x</td><td class="ci">{rci}</td><td>{wall}</td>'
            f'<td class="ci">{wci}</td><td>{ag}</td><td class="ci">{aci}</td></tr>'
        )
    return (
        '<table><thead><tr><th class="name">checkpoint</th><th class="name">scenario</th><th>seeds</th>'
        "<th>real-time factor</th><th>95 %</th><th>wall s per run</th><th>95 %</th>"
        "<th>agents per tick</th><th>95 %</th></tr></thead><tbody>" + "".join(rows) + "</tbody></table>"
    )


def conflicts_block(groups: list[dict]) -> str:
    """Conflict scores (the ``*_auc`` values of each run's ``metrics.json`` ``conflicts`` block)."""
    keys = sorted({k for g in groups for k in g.get("conflicts", {})})
    if not keys:
        return (
            '<p class="empty">No conflict scores: these runs\' metrics.json have no "conflicts" block '
            "with *_auc values.</p>"
        )
    head = '<tr><th class="name">checkpoint</th><th class="name">scenario</th>' + "".join(
        f'<th class="grp">{esc(k)}</th><th>95 %</th>' for k in keys
    ) + "</tr>"
    rows = []
    for g in groups:
        cells = "".join('<td class="grp">{}</td><td class="ci">{}</td>'.format(*_ci(g["conflicts"].get(k), 3)) for k in keys)
        rows.append(f'<tr><td class="name">{esc(g["checkpoint"])}</td><td class="name">{esc(g["scenario"])}</td>{cells}</tr>')
    return f"<table><thead>{head}</thead><tbody>{''.join(rows)}</tbody></table>"


def cells_table(cells: list[dict]) -> str:
    """Every cell: status, attempts, headline numbers, a link to its run report, its error."""
    rows = []
    for c in cells:
        failed = c.get("status") != "completed"
        link = ""
        if c.get("run_dir") and not failed:
            href = esc(str(c["run_dir"]).replace("\\", "/") + "/report.html")
            link = f'<a href="{href}">report</a>'
        rows.append(
            f'<tr{" class=failed" if failed else ""}><td class="name">{esc(c.get("scenario"))}</td>'
            f'<td class="name">{esc(c.get("checkpoint"))}</td><td>{esc(c.get("seed"))}</td>'
            f'<td class="name">{esc(c.get("status"))}</td><td>{esc(c.get("attempts"))}</td>'
            f'<td>{fint(c.get("scored"))}</td><td>{fnum(c.get("ADE"))}</td><td>{fnum(c.get("cv_ADE"))}</td>'
            f'<td>{fnum(c.get("FDE"))}</td><td>{fnum(c.get("cv_FDE"))}</td>'
            f'<td>{fnum(c.get("real_time_factor"), 1)}</td><td class="name">{link}</td>'
            f'<td class="err">{esc(c.get("error") or "")}</td></tr>'
        )
    return (
        '<table><thead><tr><th class="name">scenario</th><th class="name">checkpoint</th><th>seed</th>'
        '<th class="name">status</th><th>attempts</th><th>scored</th><th>ADE</th><th>CV ADE</th><th>FDE</th>'
        '<th>CV FDE</th><th>RTF</th><th class="name">run</th><th class="name">error</th></tr></thead><tbody>'
        + "".join(rows) + "</tbody></table>"
    )


def _section(title: str, body: str, sid: str) -> str:
    return f'<section id="{esc(sid)}"><h2>{esc(title)}</h2>{body}</section>'


def render_sweep(summary: dict) -> str:
    """The whole page as a string."""
    cfg = summary.get("config") or {}
    groups = summary.get("groups") or []
    n_failed = len(summary.get("failed") or [])
    badge = (f'<span class="badge bad">{n_failed} failed</span>' if n_failed
             else '<span class="badge ok">all cells completed</span>')
    seeds = cfg.get("seeds") or sorted({c["seed"] for c in summary.get("cells", [])})
    sub = (
        f"{fint(summary.get('n_completed'))} of {fint(summary.get('n_cells'))} cells completed {badge}; "
        f"seeds {esc(', '.join(map(str, seeds)))}; duration "
        f"{esc(DASH if cfg.get('duration') is None else fnum(cfg.get('duration'), 0) + ' s simulated')}; "
        f"K = {esc(cfg.get('samples', DASH))}; engine {esc(cfg.get('engine', DASH))}; made {esc(summary.get('created'))}"
    )
    parts = [
        "<!doctype html><html lang=en><head><meta charset=utf-8>"
        '<meta name="viewport" content="width=device-width, initial-scale=1">'
        f"<title>sfem-sumo sweep</title><style>{CSS}{EXTRA_CSS}</style></head><body><main>",
        f'<h1>Closed-loop sweep: {MODEL} vs constant velocity</h1><p class="sub">{sub}</p>',
        '<section class="notes"><ul>'
        f"<li>Errors in metres over the 4.8 s horizon. Mean and {esc(summary.get('intervals', ''))}.</li>"
        f"<li>Δ: {esc(summary.get('relative_difference', ''))}. The lower of {MODEL} and {BASE} is marked.</li>"
        f"<li>{BASE} is deterministic constant velocity for the same agents and ticks; mADE/mFDE are best of K "
        "samples and have no CV counterpart here.</li>"
        f"<li>'{esc('all scenarios')}': per seed the mean over every scored prediction of all scenarios, then "
        "the interval over seeds.</li></ul></section>",
    ]
    if not groups:
        parts.append(_section("Results", '<p class="empty">No completed cell yet.</p>', "results"))
    by_ck: dict[str, list[dict]] = {}
    for g in groups:
        by_ck.setdefault(g["checkpoint"], []).append(g)
    for ck, gs in by_ck.items():
        scen = [g for g in gs if not g.get("pooled")]
        body = _bars(scen, "ADE", f"ADE by scenario, overall ({ck})") + _bars(scen, "FDE", f"FDE by scenario, overall ({ck})")
        body += charts.legend([(MODEL, charts.MODEL_COLOUR, "", "box"), (BASE, charts.CV_COLOUR, "", "box"),
                               ("95 % interval over seeds", "#222", "")])
        parts.append(_section(f"Overview: checkpoint {ck}", body, f"overview-{ck}"))
        for g in gs:
            title = f"{g['scenario']} ({ck}; seeds {', '.join(map(str, g['seeds']))})"
            parts.append(_section(title, group_table(g), f"g-{ck}-{g['scenario']}"))
        parts.append(_section(f"Error by horizon ({ck})", _horizon(scen), f"horizon-{ck}"))
        for g in gs:
            if g.get("breakdown"):
                title = f"Where it fails: {g['scenario']} ({ck}), every seed pooled, by class and motion kind"
                parts.append(_section(title, breakdown_table(g["breakdown"]), f"breakdown-{ck}-{g['scenario']}"))
    parts.append(_section("Speed", speed_table(groups) + '<p class="small muted">Measured on the machine '
                          "that ran each cell; on a shared machine the wall time includes waiting for a core.</p>",
                          "speed"))
    parts.append(_section("Conflicts", conflicts_block(groups), "conflicts"))
    parts.append(_section("Cells", cells_table(summary.get("cells") or []), "cells"))
    parts.append("<footer>sfem-sumo sweep: sweep.json, sweep.csv and cells.csv beside this page hold the same numbers"
                 "</footer></main></body></html>")
    return "".join(parts)
