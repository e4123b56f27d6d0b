"""The report's safety section: predicted conflicts scored as warnings, and the A/B table.

Reads the ``conflicts`` block of ``metrics.json`` (see :mod:`sfem_sumo.safety.scoring`) and,
when present, ``ab.json`` beside it (``sfem-sumo run --ab``). Everything read from files is
escaped before it reaches the HTML.
"""

from __future__ import annotations

import json
import math
from typing import Any

from sfem_sumo.report import charts
from sfem_sumo.report.fmt import esc, fcoord, fint, fnum
from sfem_sumo.report.inputs import RunInputs, get

NAMES = {"model": "SFEM-GCN", "model_mean": "SFEM-GCN mean (deterministic)", "cv": "CV (deterministic)",
         "cv_noisy": "CV (noisy samples)"}
COLOURS = {"model": "#d62728", "model_mean": "#ff9896", "cv": "#1f77b4", "cv_noisy": "#17becf"}
KIND_COLOURS = {"vehicle-pedestrian": "#d62728", "vehicle-cyclist": "#ff7f0e", "vehicle-vehicle": "#7f7f7f"}


def _pct(v: Any) -> str:
    return "n/a" if not isinstance(v, (int, float)) or not math.isfinite(v) else f"{v:.1%}"


def _predictors(block: dict) -> list[str]:
    return [n for n in NAMES if isinstance(block.get(n), dict)]


def scores_table(block: dict) -> str:
    """PR-AUC, Brier and the scores at each threshold, per pair kind and predictor."""
    names = _predictors(block)
    thresholds = [f"{t:g}" for t in get(block, "definition", "thresholds", default=[]) or []]
    head = "<tr><th>pairs</th><th>predictor</th><th>pair-ticks</th><th>with conflict</th><th>PR-AUC</th><th>severe PR-AUC</th><th>Brier</th>"
    head += "".join(f"<th>P / R @{esc(t)}</th><th>false alarms/h @{esc(t)}</th><th>lead time median (s) @{esc(t)}</th>" for t in thresholds)
    rows = [head + "</tr>"]
    kinds = ["overall"] + list(get(block, names[0], "per_kind", default={}) or {}) if names else []
    for kind in kinds:
        for n in names:
            b = get(block, n, "overall") if kind == "overall" else get(block, n, "per_kind", kind)
            if not isinstance(b, dict):
                continue
            cells = [esc(kind), esc(NAMES[n]), fint(b.get("n")), fint(b.get("positives")), fnum(b.get("pr_auc"), 3),
                     fnum(b.get("severe_pr_auc"), 3), fnum(b.get("brier"), 4)]
            for t in thresholds:
                a = get(b, "at", t, default={}) or {}
                cells += [f"{_pct(a.get('precision'))} / {_pct(a.get('recall'))}", fnum(a.get("false_alarms_per_hour"), 0),
                          fnum(get(a, "lead_time_s", "median"), 1)]
            rows.append("<tr>" + "".join(f"<td>{c}</td>" for c in cells) + "</tr>")
    return f'<table class="metrics">{"".join(rows)}</table>'


def pr_curves(block: dict) -> str:
    """Precision against recall, model and CV, overall and per pair kind."""
    names = _predictors(block)
    panels = []
    kinds = ["overall"] + list(get(block, names[0], "per_kind", default={}) or {}) if names else []
    for kind in kinds:
        series = []
        for n in names:
            b = get(block, n, "overall") if kind == "overall" else get(block, n, "per_kind", kind)
            curve = get(b, "pr_curve", default={}) or {}
            r, p = curve.get("recall") or [], curve.get("precision") or []
            if r:
                series.append((f"{NAMES[n]} (AUC {fnum(get(b, 'pr_auc'), 3)})", [float(x) for x in r], [float(y) for y in p],
                               COLOURS[n], "" if n == "model" else "5 3"))
        if series:
            panels.append(charts.line_panel(f"{kind}", series, "recall", "precision"))
    legend = charts.legend([(NAMES[n], COLOURS[n], "" if n == "model" else "5 3") for n in names])
    return legend + "".join(panels) if panels else ""


def lead_histogram(block: dict, threshold: str = "0.5", width: int = 420, height: int = 220) -> str:
    """Histogram of warning lead times (0.4 s bins) of the model and CV at ``threshold``."""
    names = _predictors(block)
    data = {n: [float(v) for v in get(block, n, "overall", "at", threshold, "lead_times", default=[]) or []] for n in names}
    if not any(data.values()):
        return ""
    edges = [0.4 * k for k in range(0, 14)]
    counts = {n: [sum(1 for v in vals if lo - 1e-9 < v <= hi + 1e-9) for lo, hi in zip(edges[:-1], edges[1:], strict=True)]
              for n, vals in data.items()}
    top = max(max(c) for c in counts.values()) or 1
    yt = charts.nice_ticks(0, top, 4)
    frame = charts.Frame(width, height, 0.0, edges[-1], 0.0, yt[-1] if yt else 1.0, top=26)
    out = [charts.svg_open(width, height, "lead time histogram")]
    out.append(f'<text x="{frame.left}" y="15" font-weight="600" font-size="12.5">warning lead time at p &gt;= {esc(threshold)}</text>')
    out += frame.axes([0, 1, 2, 3, 4, 5], yt, "seconds from the first warning to the conflict", "events")
    bw = (frame.sx(0.4) - frame.sx(0.0)) / max(1, len(names))
    for k, n in enumerate(names):
        for lo, c in zip(edges[:-1], counts[n], strict=True):
            if c:
                x = frame.sx(lo) + k * bw
                y = frame.sy(c)
                out.append(f'<rect x="{fcoord(x, 1)}" y="{fcoord(y, 1)}" width="{fcoord(bw * 0.9, 1)}" '
                           f'height="{fcoord(frame.sy(0) - y, 1)}" fill="{COLOURS[n]}"><title>{esc(NAMES[n])}: {c}</title></rect>')
    out.append("</svg>")
    return charts.legend([(NAMES[n], COLOURS[n], "") for n in names]) + "".join(out)


def conflict_map(run: RunInputs, block: dict, max_w: int = 900, max_h: int = 640) -> str:
    """True conflicts on the network: a dot per event where it happened (severe ones larger)."""
    ev = block.get("events") or {}
    xs, ys = ev.get("x") or [], ev.get("y") or []
    if not xs:
        return ""
    x0, x1, y0, y1 = min(xs), max(xs), min(ys), max(ys)
    if run.net is not None:
        try:
            from sfem_sumo.report.netmap import net_bbox

            bb = net_bbox(run.net)
            if bb is not None:
                x0, y0, x1, y1 = min(x0, bb[0]), min(y0, bb[1]), max(x1, bb[2]), max(y1, bb[3])
        except Exception:  # noqa: BLE001 - the dots alone are still a map
            pass
    w, h = max(x1 - x0, 20.0) * 1.06, max(y1 - y0, 20.0) * 1.06
    cx, cy = (x0 + x1) / 2, (y0 + y1) / 2
    s = min(max_w / w, max_h / h)
    W, H = max(1, round(w * s)), max(1, round(h * s))
    mpp = w / W
    out = [f'<svg class="map" role="img" aria-label="conflict map" width="{W}" height="{H}" '
           f'viewBox="{fcoord(cx - w / 2)} {fcoord(-(cy + h / 2))} {fcoord(w)} {fcoord(h)}">',
           f'<rect x="{fcoord(cx - w / 2)}" y="{fcoord(-(cy + h / 2))}" width="{fcoord(w)}" height="{fcoord(h)}" fill="#f7f7f4"/>']
    if run.net is not None:
        out.append('<use href="#sfem-net"/>')  # drawn once by the map section
    kinds, severe = ev.get("kind") or [], ev.get("severe") or []
    times, seps = ev.get("time") or [], ev.get("min_sep") or []
    for k, (x, y) in enumerate(zip(xs, ys, strict=False)):
        kind = str(kinds[k]) if k < len(kinds) else "?"
        sev = bool(severe[k]) if k < len(severe) else False
        r = (6 if sev else 3.5) * mpp
        title = f"{kind}{' (severe)' if sev else ''} at t = {fnum(times[k] if k < len(times) else None, 1)} s, min separation {fnum(seps[k] if k < len(seps) else None, 2)} m"
        out.append(f'<circle cx="{fcoord(x)}" cy="{fcoord(-y)}" r="{fcoord(r, 3)}" fill="{KIND_COLOURS.get(kind, "#000")}" '
                   f'fill-opacity="0.6" stroke="#000" stroke-width="{fcoord(0.6 * mpp if sev else 0, 3)}"><title>{esc(title)}</title></circle>')
    out.append("</svg>")
    lg = charts.legend([(k, c, "") for k, c in KIND_COLOURS.items()])
    return lg + "".join(out) + '<p class="muted small">Larger, outlined dots: severe conflicts. North is up.</p>'


def ab_table(run: RunInputs) -> str:
    """The A/B table of ``ab.json`` (control off against on), when the run has one."""
    path = run.run_dir / "ab.json"
    if not path.is_file():
        return ""
    try:
        ab = json.loads(path.read_text())
    except (OSError, ValueError):
        run.note("ab.json could not be read.")
        return ""
    rows = ["<tr><th>A/B: control off &rarr; on</th><th>off</th><th>on</th><th>change</th></tr>"]
    for name, r in (ab.get("rows") or {}).items():
        if isinstance(r, dict):
            rows.append(f"<tr><td>{esc(name)}</td><td>{esc(r.get('off'))}</td><td>{esc(r.get('on'))}</td><td>{_pct(r.get('change'))}</td></tr>")
    for cls, r in (ab.get("travel_time") or {}).items():
        if isinstance(r, dict):
            rows.append(f"<tr><td>travel time {esc(cls)} ({fint(r.get('trips'))} trips in both runs), s</td>"
                        f"<td>{fnum(r.get('off_s'), 1)}</td><td>{fnum(r.get('on_s'), 1)}</td><td>{_pct(r.get('change'))}</td></tr>")
    for cls, r in (ab.get("travel_time_with_unfinished") or {}).items():
        if isinstance(r, dict):
            rows.append(f"<tr><td>travel time {esc(cls)}, trips completed with control off ({fint(r.get('trips'))}; "
                        f"{fint(r.get('unfinished_on'))} unfinished with control on, at their time so far), s</td>"
                        f"<td>{fnum(r.get('off_s'), 1)}</td><td>{fnum(r.get('on_s'), 1)}</td><td>{_pct(r.get('change'))}</td></tr>")
    policy = ab.get("control") or {}
    note = ", ".join(f"{esc(k)} {esc(v)}" for k, v in policy.items() if not isinstance(v, (dict, list))) if isinstance(policy, dict) else ""
    return f'<table class="metrics">{"".join(rows)}</table><p class="muted small">Control: {note}.</p>'


def safety_section(run: RunInputs) -> str:
    """The whole section (empty-state text when the run scored no conflicts)."""
    block = get(run.metrics, "conflicts")
    if not isinstance(block, dict):
        return '<p class="muted">This run did not score conflicts.</p>'
    tc = block.get("true_conflicts") or {}
    per = tc.get("per_kind") or {}
    counts = "; ".join(f"{esc(k)} {fint(get(v, 'events'))} ({fint(get(v, 'severe'))} severe)" for k, v in per.items())
    d = block.get("definition") or {}
    intro = (f"<p>True conflicts in this run: <b>{fint(tc.get('overall'))}</b> ({fint(tc.get('severe'))} severe){': ' + counts if counts else ''}. "
             f"A conflict: a vehicle and another road user closer than {esc(d.get('distance'))} m (vehicle-pedestrian, -cyclist, "
             f"-vehicle) within 4.8 s while the vehicle moves, or crossing paths with a post-encroachment time under {fnum(d.get('pet'), 1)} s "
             f"(severe: under {esc(d.get('severe_distance'))} m or {fnum(d.get('severe_pet'), 1)} s); scored over "
             f"{fint(block.get('pair_ticks_scored'))} pair-ticks, {fnum(block.get('simulated_hours'), 3)} simulated hours. "
             f"Cost: {fnum(get(block, 'cost_ms', 'mean'), 1)} ms per tick on average.</p>")
    extra = []
    ssm, col = block.get("ssm"), block.get("collisions")
    if isinstance(ssm, dict):
        extra.append(f"SUMO SSM: {fint(ssm.get('encounters'))} encounters, {fint(ssm.get('ttc_below_3s'))} with TTC &lt; 3 s, "
                     f"{fint(ssm.get('pet_below_2s'))} with PET &lt; 2 s; of our {fint(ssm.get('our_vehicle_pairs'))} vehicle-vehicle "
                     f"conflict pairs {fint(ssm.get('our_pairs_also_in_ssm'))} are SSM conflicts too.")
    if isinstance(col, dict):
        extra.append(f"SUMO collisions: {fint(col.get('total'))}, {fint(col.get('intermodal'))} intermodal.")
    confirm, hold = d.get("warning_confirm_ticks") or 1, d.get("warning_hold_ticks") or 0
    if confirm > 1 or hold > 0:
        extra.append(f"Warnings filtered, every predictor alike: a warning sounds after {fint(confirm)} consecutive "
                     f"tick(s) at the threshold and stays on {fint(hold)} tick(s) after its last reason.")
    careless = block.get("careless")
    if isinstance(careless, dict):
        extra.append(f"Careless drivers: {fint(careless.get('careless'))} of {fint(careless.get('vehicles'))} vehicles.")
    parts = [intro, f"<p class='muted small'>{' '.join(extra)}</p>" if extra else "", scores_table(block),
             f'<div class="charts">{pr_curves(block)}</div>', lead_histogram(block), conflict_map(run, block), ab_table(run)]
    return "".join(parts)
