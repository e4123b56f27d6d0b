"""Assembling report.html: header, summary table, charts, map; atomic write."""

from __future__ import annotations

import logging
import math
from collections.abc import Callable
from datetime import datetime, timezone
from pathlib import Path
from typing import Any

import numpy as np

from sfem_sumo.classes import CLASS_NAMES
from sfem_sumo.report import charts
from sfem_sumo.report.breakdown import baselines_table, breakdown_table
from sfem_sumo.report.fmt import DASH, esc, fint, fnum, num
from sfem_sumo.report.inputs import OBS_STEPS, RunInputs, get, load_run
from sfem_sumo.report.netmap import CV, PAST, PRED, TRUE, class_colour, closeups, overview_map

log = logging.getLogger(__name__)

REPORT_NAME = "report.html"
MODEL = "SFEM-GCN"
UNIT = "m"  # predictions, tracks and metrics are in SUMO metres (the model's units may differ)
BASE = "constant velocity"
SECTION_FAILED = "This section could not be rendered"

CSS = """
*{box-sizing:border-box}
body{font-family:system-ui,-apple-system,"Segoe UI",Roboto,"DejaVu Sans",Arial,sans-serif;
 margin:0;background:#f3f4f6;color:#222;font-size:14px;line-height:1.4}
main{max-width:1180px;margin:0 auto;padding:18px 20px 40px}
h1{font-size:22px;margin:4px 0 2px}h2{font-size:17px;margin:0 0 8px}
.sub{color:#555;margin:0 0 12px;overflow-wrap:anywhere}
section{background:#fff;border:1px solid #ddd;border-radius:6px;padding:14px 16px;margin:14px 0}
dl.meta{display:grid;grid-template-columns:max-content 1fr max-content 1fr;gap:4px 14px;margin:0}
dl.meta dt{color:#555}dl.meta dt.wide{grid-column:1}dl.meta dd.wide{grid-column:2 / -1}dl.meta dd{margin:0;overflow-wrap:anywhere;font-variant-numeric:tabular-nums}
.badge{display:inline-block;padding:1px 8px;border-radius:10px;font-weight:600;font-size:12.5px}
.ok{background:#d9f2dd;color:#1d6b2a}.warn{background:#fff1cc;color:#7a5600}.bad{background:#fbd9d9;color:#8f1d1d}
.notes{background:#fff8e6;border-color:#f0d58a}.notes ul{margin:4px 0 0 18px;padding:0}
table{border-collapse:collapse;font-variant-numeric:tabular-nums;margin-top:6px}
th,td{padding:4px 9px;border-bottom:1px solid #e4e4e4;text-align:right;white-space:nowrap}
th{background:#f5f6f8;font-weight:600}thead th{text-align:center}
td.name,th.name{text-align:left}tr.overall td{font-weight:600;border-bottom:2px solid #ccc}
td.better{background:#dcf3de;color:#14561f;font-weight:700}td.worse{color:#a3141a;font-weight:700}
td.delta{color:#666;font-size:12.5px}
.muted{color:#666}.small{font-size:12.5px}
.legend{display:flex;flex-wrap:wrap;gap:4px 16px;margin:4px 0 8px}
.lg{display:inline-flex;align-items:center;gap:5px}
.panels{display:flex;flex-wrap:wrap;gap:6px 14px}
svg{display:block;max-width:100%;height:auto}
svg.chart text{font-family:inherit}
svg.map{border:1px solid #ddd}
.closeups{display:grid;grid-template-columns:repeat(auto-fill,minmax(250px,1fr));gap:12px;margin-top:12px}
figure{margin:0}figure svg{border:1px solid #ddd}
figcaption{font-size:12.5px;color:#333;margin-top:3px}
figcaption code{word-break:break-all}
.swatch{display:inline-block;width:10px;height:10px;border-radius:2px;margin:0 3px 0 2px}
.empty{color:#8a5a00;font-style:italic}
footer{color:#777;font-size:12px;text-align:center}
"""


# -- helpers ------------------------------------------------------------------------------------


def _empty(text: str) -> str:
    return f'<p class="empty">{esc(text)}</p>'


def _section(title: str, body: Callable[[], str], sid: str) -> str:
    """A page section; a failure while rendering it is logged and shown instead of raised."""
    try:
        inner = body()
    except Exception as e:  # noqa: BLE001 - one bad section must not lose the whole report
        log.exception("report: section %r failed", title)
        inner = _empty(f"{SECTION_FAILED} ({type(e).__name__}: {e}).")
    return f'<section id="{sid}"><h2>{esc(title)}</h2>{inner}</section>'


def ordered_classes(*names_sets: Any) -> list[str]:
    """Class names: the project's order first, then any others alphabetically."""
    names: set[str] = set()
    for ns in names_sets:
        if isinstance(ns, dict):
            names |= {str(k) for k in ns}
    known = [c for c in CLASS_NAMES if c in names]
    return known + sorted(names - set(known))


def n_scored(block: Any) -> Any:
    """Scored agents of a metrics block: ``n_agents`` (or ``n``, as ``sfem-sumo run`` writes)."""
    v = get(block, "n_agents")
    return get(block, "n") if v is None else v


def _status(status: Any) -> str:
    if not isinstance(status, str) or not status:
        return '<span class="badge warn">unknown</span>'
    cls = "ok" if status == "completed" else "bad" if status.startswith("error") else "warn"
    return f'<span class="badge {cls}">{esc(status)}</span>'


def _latency(lat: Any) -> str:
    vals = [get(lat, k) for k in ("p50", "p99", "mean")]
    if not any(math.isfinite(num(v)) for v in vals):
        return DASH
    return " / ".join(fnum(v, 1) for v in vals) + " ms"


def _text(v: Any) -> str:
    if v is None or v == "":
        return DASH
    return esc(v)


# -- sections ------------------------------------------------------------------------------------


def header(run: RunInputs) -> str:
    m = run.metrics
    scen = get(m, "scenario")
    title = Path(scen).stem if isinstance(scen, str) and scen else run.run_dir.name
    counts = get(m, "counts", default={})
    lat = get(m, "latency_ms", default={})
    rtf = num(get(m, "real_time_factor"))
    net = run.net_path if run.net_path is not None else get(m, "net_file")
    units = UNIT
    model_units = get(m, "units")
    ticks = get(m, "ticks")
    scen_path = get(m, "scenario_path")
    cv_kind = get(m, "baseline_cv", "kind")
    steps = get(m, "scored_steps")
    rows = [
        ("Scenario", _text(scen)),
        ("Status", _status(get(m, "status"))),
        *([("Scenario file", _text(scen_path))] if scen_path and scen_path != scen else []),
        ("Network", _text(net)),
        ("Checkpoint", _text(get(m, "checkpoint"))),
        (
            "SUMO",
            _text(get(m, "sumo_version"))
            + (f" ({esc(get(m, 'backend'))})" if get(m, "backend") else ""),
        ),
        ("Simulated", fnum(get(m, "duration"), 1, " s")),
        ("Samples K", fint(get(m, "samples")) + (f" ({esc(get(m, 'sampling'))} sampling)" if get(m, "sampling") else "")),
        ("Radius", fnum(get(m, "radius"), 1, f" {esc(units)}")),
        (
            "Step",
            f"{run.dt:g} s"
            + (f"; model scored on {fint(steps)} steps" if steps is not None else ""),
        ),
        ("Agents predicted", fint(get(counts, "predicted"))),
        ("Predictions made", fint(get(counts, "predictions_made"))),
        ("Predictions scored", fint(get(counts, "scored"))),
        ("Predictions unscored", fint(get(counts, "unscored"))),
        ("Real-time factor", fnum(rtf, 2, "\u00d7") if math.isfinite(rtf) else DASH),
        ("Latency p50 / p99 / mean", _latency(lat)),
        *(
            [("CPU time p50 / p99 / mean", _latency(get(m, "cpu_ms")))]
            if isinstance(get(m, "cpu_ms"), dict)
            else []
        ),
        ("Ticks recorded", fint(len(ticks)) if isinstance(ticks, list) else DASH),
        ("Baseline", _text(cv_kind) if cv_kind else "constant velocity"),
        (
            "Units",
            "positions and errors in metres (SUMO)"
            + (f"; model units: {esc(model_units)}" if model_units and model_units != UNIT else ""),
        ),
    ]
    note = get(m, "units_note")
    if note:
        rows.append(("Units note", esc(note)))
    graphs = get(m, "graph_note")
    if graphs:
        rows.append(("Scene graphs", esc(graphs)))
    wide = {"Units", "Units note", "Scene graphs"}
    dl = "".join(
        f"<dt{' class=wide' if k in wide else ''}>{k}</dt>"
        f"<dd{' class=wide' if k in wide else ''}>{v}</dd>"
        for k, v in rows
    )
    return (
        f"<header><h1>SFEM-GCN in SUMO \u2014 {esc(title)}</h1>"
        f'<p class="sub">Run folder <code>{esc(run.run_dir)}</code></p>'
        f'<section id="run"><dl class="meta">{dl}</dl></section></header>'
    )


def metrics_notes(run: RunInputs) -> list[str]:
    """What the metrics say is missing (in addition to the loaders' notes)."""
    m = run.metrics
    if not m:
        return []
    out = []
    status = get(m, "status")
    if isinstance(status, str) and status and status != "completed":
        out.append(f"The run did not complete (status: {status}); numbers cover what was recorded.")
    if not isinstance(get(m, "overall"), dict) or not get(m, "overall"):
        out.append("metrics.json has no overall metrics.")
    if not isinstance(get(m, "baseline_cv"), dict) or not get(m, "baseline_cv"):
        out.append("metrics.json has no constant-velocity baseline (baseline_cv).")
    scored = num(get(m, "counts", "scored"))
    if scored == 0 or num(n_scored(get(m, "overall"))) == 0:
        out.append("No agent was scored (none stayed in view for the whole prediction horizon).")
    ticks = get(m, "ticks")
    if not isinstance(ticks, list) or not ticks:
        out.append("No ticks were recorded: no latency chart.")
    return out


def notes_box(run: RunInputs) -> str:
    notes = run.notes + metrics_notes(run)
    if not notes:
        return ""
    items = "".join(f"<li>{esc(n)}</li>" for n in notes)
    return f'<section class="notes" id="missing"><h2>Missing or partial inputs</h2><ul>{items}</ul></section>'


def _better(a: float, b: float) -> tuple[str, str]:
    if not (math.isfinite(a) and math.isfinite(b)) or a == b:
        return "", ""
    return (" better", "") if a < b else ("", " better")


def _delta(a: float, b: float) -> str:
    if not (math.isfinite(a) and math.isfinite(b)) or b == 0:
        return DASH
    return f"{(a - b) / b * 100:+.0f}\u2009%".replace("-", "\u2212")


def summary_table(run: RunInputs) -> str:
    m = run.metrics
    per = get(m, "per_class", default={})
    per_cv = get(m, "baseline_cv", "per_class", default={})
    per = per if isinstance(per, dict) else {}
    per_cv = per_cv if isinstance(per_cv, dict) else {}
    rows = [
        ("Overall", get(m, "overall", default={}), get(m, "baseline_cv", "overall", default={}))
    ]
    rows += [(c, per.get(c, {}), per_cv.get(c, {})) for c in ordered_classes(per, per_cv)]
    if not any(isinstance(blk, dict) and blk for _, a, b in rows for blk in (a, b)):
        return _empty(
            "No metrics to tabulate (metrics.json is missing or holds no overall/per-class blocks)."
        )
    K = fint(get(m, "samples"))
    units = UNIT
    head = (
        "<thead><tr>"
        '<th rowspan="2" class="name">Class</th><th rowspan="2">Scored<br>predictions</th>'
        f'<th colspan="3">ADE ({units}), mean prediction</th>'
        f'<th colspan="3">FDE ({units}), mean prediction</th>'
        f'<th colspan="4">{MODEL}, K = {K} samples ({units})</th></tr><tr>'
        f"<th>{MODEL}</th><th>CV</th><th>\u0394</th><th>{MODEL}</th><th>CV</th><th>\u0394</th>"
        "<th>mADE</th><th>mFDE</th><th>aADE</th><th>aFDE</th></tr></thead>"
    )
    body = []
    for i, (name, a, b) in enumerate(rows):
        a = a if isinstance(a, dict) else {}
        b = b if isinstance(b, dict) else {}
        n = n_scored(a) if n_scored(a) is not None else n_scored(b)
        cells = [f'<td class="name">{esc(name)}</td>', f'<td data-key="n_agents">{fint(n)}</td>']
        for key in ("ADE", "FDE"):
            va, vb = num(get(a, key)), num(get(b, key))
            ca, cb = _better(va, vb)
            cells.append(f'<td class="v{ca}" data-key="{key}" data-model="sfem">{fnum(va)}</td>')
            cells.append(f'<td class="v{cb}" data-key="{key}" data-model="cv">{fnum(vb)}</td>')
            cells.append(f'<td class="delta">{_delta(va, vb)}</td>')
        for key in ("mADE", "mFDE", "aADE", "aFDE"):
            cells.append(f'<td data-key="{key}" data-model="sfem">{fnum(get(a, key))}</td>')
        tr_cls = ' class="overall"' if i == 0 else ""
        body.append(f'<tr{tr_cls} data-class="{esc(name)}">{"".join(cells)}</tr>')
    return (
        f'<table class="summary">{head}<tbody>{"".join(body)}</tbody></table>'
        f'<p class="muted small">ADE/FDE: error of the mean prediction (average over the horizon / at '
        f"its last step), for {MODEL} and the constant-velocity baseline; the lower of the two is "
        f"highlighted, \u0394 is {MODEL} relative to CV. mADE/mFDE: best of K samples per agent; "
        f"aADE/aFDE: average over the K samples. Scored predictions: agent and prediction-time pairs "
        "whose whole future was observed.</p>"
    )


def _horizon_series(block: Any) -> list[float]:
    if not isinstance(block, list):
        return []
    return [num(v) for v in block]


def horizon_charts(run: RunInputs) -> str:
    m = run.metrics
    ph = get(m, "per_horizon", default={})
    ph_cv = get(m, "baseline_cv", "per_horizon", default={})
    pc = get(ph, "per_class", default={})
    pc_cv = get(ph_cv, "per_class", default={})
    pc = pc if isinstance(pc, dict) else {}
    pc_cv = pc_cv if isinstance(pc_cv, dict) else {}
    units = UNIT
    panels = [("Overall", get(ph, "overall"), get(ph_cv, "overall"))]
    panels += [(c, pc.get(c), pc_cv.get(c)) for c in ordered_classes(pc, pc_cv)]
    out = []
    for name, a, b in panels:
        series = []
        for who, values, colour, dash in ((MODEL, _horizon_series(a), charts.MODEL_COLOUR, ""),
                                          ("CV", _horizon_series(b), charts.CV_COLOUR, "6 4")):
            if values:
                steps = [run.dt * (i + 1) for i in range(len(values))]
                series.append((f"{name} {who}", steps, values, colour, dash))
        svg = charts.line_panel(name, series, "prediction horizon (s)", f"mean error ({units})")
        if svg:
            out.append(svg)
    if not out:
        return _empty("No per-horizon errors in metrics.json (per_horizon is missing or empty).")
    lg = charts.legend(
        [(f"{MODEL} (mean prediction)", charts.MODEL_COLOUR, ""), (BASE, charts.CV_COLOUR, "6 4")]
    )
    return (
        f'{lg}<div class="panels">{"".join(out)}</div>'
        f'<p class="muted small">Mean displacement error at each of the horizon steps '
        f"(1 step = {run.dt:g} s), over scored agents.</p>"
    )


def _stats_row(name: str, a: np.ndarray, b: np.ndarray) -> str:
    def q(x, p):
        return float(np.percentile(x, p)) if x.size else math.nan

    cells = [f'<td class="name">{esc(name)}</td>', f"<td>{fint(a.size)}</td>"]
    for p in (50, 90):
        va, vb = q(a, p), q(b, p)
        ca, cb = _better(va, vb)
        cells += [f'<td class="v{ca}">{fnum(va)}</td>', f'<td class="v{cb}">{fnum(vb)}</td>']
    return f"<tr>{''.join(cells)}</tr>"


def final_error_hist(run: RunInputs) -> str:
    f = run.final
    if f is None or f.empty:
        return _empty(
            "No scored predictions (predictions.parquet is missing, empty, or has no observed futures)."
        )
    units = UNIT
    S = run.eval_step
    last = "" if S == run.horizon else f", the model's last scored step of {run.horizon}"
    em = f["err_model"].to_numpy(dtype=float)
    ec = f["err_cv"].to_numpy(dtype=float)
    svg = charts.histogram(
        [(MODEL, em, charts.MODEL_COLOUR, ""), (BASE, ec, charts.CV_COLOUR, "6 4")],
        f"displacement error at step {S} ({S * run.dt:g} s{last}), {units}",
    )
    lg = charts.legend(
        [(MODEL, charts.MODEL_COLOUR, "", "box"), (BASE, charts.CV_COLOUR, "6 4", "line")]
    )
    rows = [_stats_row("All", em[np.isfinite(em)], ec[np.isfinite(ec)])]
    for c in ordered_classes(dict.fromkeys(f["class"].unique())):
        sel = (f["class"] == c).to_numpy()
        a, b = em[sel], ec[sel]
        rows.append(_stats_row(c, a[np.isfinite(a)], b[np.isfinite(b)]))
    table = (
        '<table class="small"><thead><tr><th class="name">Class</th><th>Predictions</th>'
        f"<th>median {MODEL}</th><th>median CV</th><th>p90 {MODEL}</th><th>p90 CV</th></tr></thead>"
        f"<tbody>{''.join(rows)}</tbody></table>"
    )
    return (
        f'{lg}{svg}{table}<p class="muted small">Final error of every scored prediction in '
        "predictions.parquet (one per agent and prediction time whose whole future was observed), "
        f"at step {S} for both {MODEL} and the baseline. Errors in {units}.</p>"
    )


def latency_chart(run: RunInputs) -> str:
    ticks = get(run.metrics, "ticks")
    if not isinstance(ticks, list) or not ticks:
        return _empty("No ticks recorded in metrics.json: no latency data.")
    xs, ys = [], []
    for t in ticks:
        if isinstance(t, dict):
            n = get(t, "n_agents")
            xs.append(num(n if n is not None else get(t, "n_predicted")))
            ys.append(num(get(t, "latency_ms")))
    xs_a, ys_a = np.array(xs, float), np.array(ys, float)
    ok = np.isfinite(xs_a) & np.isfinite(ys_a)
    if not ok.any():
        return _empty("The recorded ticks hold no latency values.")
    lat = get(run.metrics, "latency_ms", default={})
    p50 = num(get(lat, "p50"))
    p99 = num(get(lat, "p99"))
    if not math.isfinite(p50):
        p50 = float(np.percentile(ys_a[ok], 50))
    if not math.isfinite(p99):
        p99 = float(np.percentile(ys_a[ok], 99))
    y = ys_a[ok]
    # robust top of the chart: a warm-up tick can be 100x the rest and also lift p99
    cap = max(10 * float(np.median(y)), 1.3 * float(np.percentile(y, 90)))
    n_above = int((y > cap).sum())
    svg = charts.scatter(
        xs_a,
        ys_a,
        "agents in the simulation at the tick",
        "prediction latency (ms)",
        hlines=[(f"p50 {p50:.1f} ms", p50, "#2a7a2a"), (f"p99 {p99:.1f} ms", p99, "#b22222")],
        y_cap=cap if n_above else None,
    )
    thinned = " (thinned evenly to 3,000 points)" if ok.sum() > 3000 else ""
    many = n_above != 1
    outl = (
        f" Ticks slower than {cap:.0f} ms (often the first tick's warm-up): {fint(n_above)}, "
        f"up to {y.max():,.0f} ms, marked by red triangle{'s' if many else ''} on the top edge."
        if n_above
        else ""
    )
    if n_above and p99 > cap:
        outl += f" The p99 ({p99:,.1f} ms) lies above the chart."
    return (
        f'{svg}<p class="muted small">One point per tick: {fint(ok.sum())} ticks{thinned}. '
        "Latency is the wall time of one prediction step for all agents in the tick."
        f"{outl}</p>"
    )


def map_section(run: RunInputs) -> str:
    svg, has_net = overview_map(run)
    if not svg:
        return _empty("Nothing to draw: no network, no tracks and no predictions.")
    lg = charts.legend(
        [
            (f"observed past ({OBS_STEPS} ticks)", PAST, ""),
            ("true future", TRUE, ""),
            (f"{MODEL} mean prediction", PRED, "6 3"),
            (f"{BASE} (close-ups)", CV, "2 3"),
        ]
    )
    cls_lg = ""
    if run.tracks is not None and len(run.tracks):
        names = ordered_classes(dict.fromkeys(run.tracks["class"].unique()))
        cls_lg = charts.legend([(f"{c} tracks", class_colour(c), "") for c in names])
    figs = closeups(run, has_net)
    if run.selected:
        sel = (
            f"Numbers mark the {len(run.selected)} agents drawn, at their present position: the "
            "most moving scored agent of each class first, then the most moving of the rest, each "
            "at the prediction time with its largest true motion."
        )
    else:
        sel = "No scored agent to draw (no prediction has an observed future)."
    no_net = "" if has_net else " No road network could be drawn."
    close = f'<div class="closeups">{"".join(figs)}</div>' if figs else ""
    return (
        f'{lg}{cls_lg}{svg}<p class="muted small">{esc(sel)}{esc(no_net)} Pale lines: observed '
        f"tracks of all agents (thinned). North is up; SUMO coordinates in metres.</p>{close}"
    )


# -- page ------------------------------------------------------------------------------------


def render(run: RunInputs) -> str:
    """The whole page as a string."""
    head = _section_raw(lambda: header(run))
    sections = [
        _section(f"Summary: {MODEL} vs {BASE}", lambda: summary_table(run), "summary"),
        _section("Every baseline: lane-following CV and the kinematic prior beside CV",
                 lambda: baselines_table(run.metrics if isinstance(run.metrics, dict) else {}), "baselines"),
        _section("Where it fails: error by class and motion kind of the true future",
                 lambda: breakdown_table(get(run.metrics, "breakdown")), "breakdown"),
        _section("Error against prediction horizon", lambda: horizon_charts(run), "horizon"),
        _section("Distribution of final errors", lambda: final_error_hist(run), "final"),
        _section("Latency against number of agents", lambda: latency_chart(run), "latency"),
        _section("Map: past, predicted and true trajectories", lambda: map_section(run), "map"),
        _section("Safety: predicted conflicts as warnings", lambda: _safety(run), "safety"),
    ]
    notes = _section_raw(lambda: notes_box(run))  # after the sections: drawing may add notes
    stamp = datetime.now(timezone.utc).strftime("%Y-%m-%d %H:%M UTC")
    return (
        '<!DOCTYPE html><html lang="en"><head><meta charset="utf-8">'
        '<meta name="viewport" content="width=device-width,initial-scale=1">'
        f"<title>SFEM-GCN run report \u2014 {esc(get(run.metrics, 'scenario') or run.run_dir.name)}</title>"
        f"<style>{CSS}</style></head><body><main>{head}{notes}{''.join(sections)}"
        f"<footer>Generated by sfem_sumo.report on {stamp}.</footer></main></body></html>\n"
    )


def _safety(run: RunInputs) -> str:
    from sfem_sumo.report.safety import safety_section

    return safety_section(run)


def _section_raw(body: Callable[[], str]) -> str:
    try:
        return body()
    except Exception as e:  # noqa: BLE001
        log.exception("report: header failed")
        return _empty(f"{SECTION_FAILED} ({type(e).__name__}: {e}).")


def write_report(run_dir: Path, net_file: Path | None = None) -> Path:
    """Write ``run_dir/report.html`` (one self-contained file) and return its path.

    Missing or partial inputs (no metrics.json, no predictions or tracks, an unreadable network,
    an interrupted run) never raise: they are logged and listed on the page, which shows what is
    there. ``net_file`` overrides ``metrics.json``'s ``net_file``. The file is written to a
    temporary file in ``run_dir`` and renamed into place.
    """
    run_dir = Path(run_dir)
    run = load_run(run_dir, Path(net_file) if net_file is not None else None)
    page = render(run)
    run_dir.mkdir(parents=True, exist_ok=True)
    out = run_dir / REPORT_NAME
    from sfem_sumo import io

    io.write_text(out, page)
    log.info("report: wrote %s (%d kB)", out, len(page.encode()) // 1024)
    return out
