"""Report sections: every baseline beside the model, and the error by class x motion kind.

Both read ``metrics.json`` only (``baselines``, ``breakdown``; :mod:`sfem_sumo.motion`), so
``sfem-sumo report`` renders them for any completed or recovered run, and the sweep page uses the
same table for its pooled breakdown.
"""

from __future__ import annotations

import math
from typing import Any

from sfem_sumo.report.fmt import DASH, esc, fint, fnum, num

#: column titles of the predictors (metrics.json names)
PREDICTOR_TITLES = {"model": "SFEM-GCN", "cv": "CV", "lane_cv": "lane CV", "kinematic": "kinematic"}


def _get(d: Any, *keys: str) -> Any:
    for k in keys:
        if not isinstance(d, dict):
            return None
        d = d.get(k)
    return d


def _rel(a: float, b: float) -> str:
    if not (math.isfinite(a) and math.isfinite(b)) or b == 0:
        return DASH
    return f"{(a - b) / b * 100:+.0f}\u2009%".replace("-", "\u2212")


def baselines_table(metrics: dict) -> str:
    """Overall and per-class ADE/FDE of the model, CV and every further baseline."""
    blocks = {"model": metrics, "cv": metrics.get("baseline_cv") or {}}
    for name, block in (metrics.get("baselines") or {}).items():
        if isinstance(block, dict):
            blocks[str(name)] = block
    if not _get(metrics, "overall", "n"):
        return '<p class="muted">No scored predictions.</p>'
    names = list(blocks)
    classes = ["Overall"] + [c for c in (metrics.get("per_class") or {})]
    head = "".join(f"<th>{esc(PREDICTOR_TITLES.get(n, n))}</th>" for n in names)
    rows = []
    for cls in classes:
        cells = [f'<td class="name">{esc(cls)}</td>']
        for key in ("ADE", "FDE"):
            vals = [num(_get(b, "overall", key) if cls == "Overall" else _get(b, "per_class", cls, key)) for b in blocks.values()]
            best = min((v for v in vals if math.isfinite(v)), default=math.nan)
            cells += [f'<td class="v{" better" if v == best else ""}" data-key="{key}" data-model="{esc(n)}">{fnum(v)}</td>'
                      for n, v in zip(names, vals)]
        rows.append(f'<tr{" class=overall" if cls == "Overall" else ""}>{"".join(cells)}</tr>')
    kinds = "; ".join(f"{esc(PREDICTOR_TITLES.get(n, n))}: {esc(_get(b, 'kind') or '')}" for n, b in blocks.items() if n != "model")
    return (f'<table class="summary"><thead><tr><th rowspan="2" class="name">Class</th><th colspan="{len(names)}">ADE (m)</th>'
            f'<th colspan="{len(names)}">FDE (m)</th></tr><tr>{head}{head}</tr></thead><tbody>{"".join(rows)}</tbody></table>'
            f'<p class="muted small">Mean-path errors; the lowest of each row is highlighted. {kinds}.</p>')


def breakdown_table(block: dict | None, min_n: int = 1) -> str:
    """The class x motion kind table of a ``breakdown`` block: count, share of the model's
    error, each predictor's ADE and the model against CV and lane CV."""
    if not isinstance(block, dict) or not block.get("cells"):
        return '<p class="muted">No breakdown by motion kind in metrics.json (runs before it was added).</p>'
    names = [str(p) for p in block.get("predictors", [])]
    head = "".join(f"<th>{esc(PREDICTOR_TITLES.get(n, n))}</th>" for n in names)
    rel = [n for n in ("cv", "lane_cv") if n in names]
    rel_head = "".join(f"<th>vs {esc(PREDICTOR_TITLES[n])}</th>" for n in rel)
    rows = []
    for cell in block["cells"]:
        n = int(cell.get("n", 0))
        if n < min_n:
            continue
        ade = cell.get("ADE") or {}
        vals = [num(ade.get(p)) for p in names]
        best = min((v for v in vals if math.isfinite(v)), default=math.nan)
        cells = [f'<td class="name">{esc(cell.get("class"))}</td>', f'<td class="name">{esc(cell.get("kind"))}</td>',
                 f"<td>{fint(n)}</td>", f'<td>{fnum(100 * num(cell.get("share")), 1)}\u2009%</td>']
        cells += [f'<td class="v{" better" if v == best else ""}" data-model="{esc(p)}">{fnum(v)}</td>' for p, v in zip(names, vals)]
        model = num(ade.get("model"))
        for r in rel:
            worse = math.isfinite(model) and model > num(ade.get(r))
            cells.append(f'<td class="delta{" worse" if worse else ""}">{_rel(model, num(ade.get(r)))}</td>')
        rows.append(f"<tr>{''.join(cells)}</tr>")
    return (f'<table class="summary"><thead><tr><th class="name">Class</th><th class="name">Motion</th><th>Scored</th>'
            f'<th>Share of error</th>{head}{rel_head}</tr></thead><tbody>{"".join(rows)}</tbody></table>'
            f'<p class="muted small">ADE (m) of each mean path by class and by what the true future does '
            f'({esc(block.get("definitions", ""))}); the lowest of each row is highlighted. Share: of the model\'s '
            f'total mean-path error. The last columns: the model against CV and lane-following CV (negative: the model '
            f'is better).</p>')
