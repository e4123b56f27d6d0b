"""The HTML report: full and partial run folders, escaping, numbers, the map, a headless screenshot.

``make_run`` writes a realistic fake run folder: agents of every class follow lanes of a bundled
SUMO network (sidewalks, bike lanes, roads, through the junction), ``tracks.parquet`` holds every
tick, ``predictions.parquet`` a noisy prediction and the constant-velocity baseline for every agent
with 8 observed ticks, and ``metrics.json`` is computed from those rows.
"""

from __future__ import annotations

import json
import os
import re
import shutil
import struct
import subprocess
import sys
import time
import zlib
from html.parser import HTMLParser
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from sfem_sumo.report import write_report
from sfem_sumo.report.charts import nice_ticks
from sfem_sumo.report.fmt import DASH, esc, fnum
from sfem_sumo.report.page import SECTION_FAILED

REPO = Path(__file__).resolve().parents[1]
NETS = REPO / "sumo_scenarios"
DT, OBS, H = 0.4, 8, 12

# class -> (lane kind, speed m/s, lateral noise m)
KINDS = {
    "Pedestrian": ("walk", 1.3, 0.15),
    "Skater": ("walk", 3.0, 0.1),
    "Biker": ("bike", 4.5, 0.05),
    "Cart": ("bike", 3.5, 0.05),
    "Car": ("road", 11.0, 0.04),
    "Bus": ("road", 8.0, 0.04),
}


def _lanes(net_path: Path) -> dict[str, list[np.ndarray]]:
    import sumolib

    net = sumolib.net.readNet(str(net_path))
    out: dict[str, list[np.ndarray]] = {"walk": [], "bike": [], "road": []}
    for e in net.getEdges():
        if e.getFunction():
            continue
        for lane in e.getLanes():
            perms = lane.getPermissions()
            kind = "walk" if perms == {"pedestrian"} else "bike" if perms == {"bicycle"} else "road"
            if kind == "road" and "passenger" not in perms:
                continue
            out[kind].append(np.asarray(lane.getShape(), dtype=float))
    return out


def _route(lanes: list[np.ndarray], rng) -> np.ndarray:
    """A random lane continued by the lane that starts nearest its end (through the junction)."""
    i = int(rng.integers(len(lanes)))
    end = lanes[i][-1]
    gaps = [np.hypot(*(ln[0] - end)) if j != i else np.inf for j, ln in enumerate(lanes)]
    near = [j for j, g in enumerate(gaps) if g < 30]
    if not near:
        return lanes[i]
    return np.concatenate([lanes[i], lanes[int(rng.choice(near))]])


def _along(path: np.ndarray, s: np.ndarray) -> np.ndarray:
    seg = np.hypot(*np.diff(path, axis=0).T)
    cum = np.concatenate([[0.0], np.cumsum(seg)])
    return np.stack([np.interp(s, cum, path[:, 0]), np.interp(s, cum, path[:, 1])], axis=1)


def make_run(
    run_dir: Path,
    net: str = "crossroads",
    n_agents: int = 30,
    n_ticks: int = 90,
    seed: int = 0,
    agent_ids: dict[int, str] | None = None,
    class_names: dict[str, str] | None = None,
    status: str = "completed",
    scenario: str | None = None,
) -> dict:
    """Write metrics.json, predictions.parquet and tracks.parquet into ``run_dir``; return metrics.

    ``agent_ids`` renames agents by index (agent 0 is the fastest car); ``class_names`` renames
    classes (to test escaping)."""
    rng = np.random.default_rng(seed)
    net_path = NETS / net / f"{net}.net.xml"
    lanes = _lanes(net_path)
    names = list(KINDS)
    track_rows, pred_rows = [], []
    for a in range(n_agents):
        cls = "Car" if a == 0 else names[a % len(names)]
        kind, speed, lat = KINDS[cls]
        if a == 0:
            speed = 15.0
        path = _route(lanes[kind], rng)
        v = speed * rng.uniform(0.8, 1.2)
        start = 0 if a == 0 else int(rng.integers(0, n_ticks // 2))
        s0 = rng.uniform(0, 30)
        total = np.hypot(*np.diff(path, axis=0).T).sum()
        n = min(n_ticks - start, int((total - s0) / (v * DT)))
        if n < 2:
            continue
        xy = _along(path, s0 + v * DT * np.arange(n)) + rng.normal(0, lat, (n, 2))
        aid = (agent_ids or {}).get(a, f"{cls.lower()}_{a}")
        cname = (class_names or {}).get(cls, cls)
        t = (start + np.arange(n)) * DT
        track_rows.append(
            pd.DataFrame(
                {
                    "time": t,
                    "agent_id": aid,
                    "track_id": a,
                    "class": cname,
                    "x": xy[:, 0],
                    "y": xy[:, 1],
                }
            )
        )
        ks = np.arange(OBS - 1, n)  # prediction ticks (8 observed positions)
        steps = np.arange(1, H + 1)
        vel = (xy[ks] - xy[ks - 1]) / DT
        cv = xy[ks, None] + vel[:, None] * DT * steps[None, :, None]  # (P, H, 2)
        fut = ks[:, None] + steps[None]
        ok = fut < n
        true = np.where(ok[..., None], xy[np.minimum(fut, n - 1)], np.nan)
        ref = np.where(ok[..., None], true, cv)
        pred = ref + rng.normal(0, 1, ref.shape) * (0.04 * steps[None, :, None] * (1 + speed / 10))
        P = len(ks)
        pred_rows.append(
            pd.DataFrame(
                {
                    "time": np.repeat(t[ks], H),
                    "agent_id": aid,
                    "track_id": a,
                    "class": cname,
                    "step": np.tile(steps, P),
                    "pred_x": pred[..., 0].ravel(),
                    "pred_y": pred[..., 1].ravel(),
                    "true_x": true[..., 0].ravel(),
                    "true_y": true[..., 1].ravel(),
                    "cv_x": cv[..., 0].ravel(),
                    "cv_y": cv[..., 1].ravel(),
                }
            )
        )
    tracks = pd.concat(track_rows, ignore_index=True).sort_values(["time", "track_id"])
    preds = pd.concat(pred_rows, ignore_index=True)
    preds["step"] = preds["step"].astype("int8")  # the dtypes ``sfem-sumo run`` writes
    for df in (tracks, preds):
        df["agent_id"] = df["agent_id"].astype("string")
        df["class"] = df["class"].astype("string")
    run_dir.mkdir(parents=True, exist_ok=True)
    tracks.to_parquet(run_dir / "tracks.parquet", index=False)
    preds.to_parquet(run_dir / "predictions.parquet", index=False)

    # metrics from the rows: a prediction is scored when its whole future is observed
    full = np.repeat(
        preds["true_x"].notna().to_numpy().reshape(-1, H).all(axis=1), H
    )  # H rows each
    sc = preds[full].copy()
    sc["e"] = np.hypot(sc.pred_x - sc.true_x, sc.pred_y - sc.true_y)
    sc["ecv"] = np.hypot(sc.cv_x - sc.true_x, sc.cv_y - sc.true_y)

    def block(df, col, model):
        # as ``sfem-sumo run`` scores: one sample per scored prediction (agent and time)
        ade = df.groupby(["agent_id", "time"])[col].mean()
        fde = df[df.step == H][col]
        b = {"ADE": float(ade.mean()), "FDE": float(fde.mean()), "n_agents": int(ade.size)}
        if model:
            b.update(
                mADE=b["ADE"] * 0.62,
                mFDE=b["FDE"] * 0.55,
                aADE=b["ADE"] * 1.1,
                aFDE=b["FDE"] * 1.12,
            )
        return b

    def horizon(df, col):
        return [float(v) for v in df.groupby("step")[col].mean().reindex(range(1, H + 1))]

    classes = sorted(sc["class"].unique())
    n_ag = tracks.groupby("time").size()
    n_pr = (preds.groupby("time").size() // H).reindex(n_ag.index, fill_value=0)
    lat_ticks = [
        {
            "time": float(tk),
            "n_agents": int(na),
            "n_predicted": int(npr),
            "latency_ms": float(3 + 0.35 * npr + rng.gamma(2, 0.4)),
        }
        for tk, na, npr in zip(n_ag.index, n_ag.to_numpy(), n_pr.to_numpy())
    ]
    lats = np.array([t["latency_ms"] for t in lat_ticks])
    metrics = {
        "overall": block(sc, "e", True),
        "per_class": {c: block(sc[sc["class"] == c], "e", True) for c in classes},
        "per_horizon": {
            "overall": horizon(sc, "e"),
            "per_class": {c: horizon(sc[sc["class"] == c], "e") for c in classes},
        },
        "baseline_cv": {
            "overall": block(sc, "ecv", False),
            "per_class": {c: block(sc[sc["class"] == c], "ecv", False) for c in classes},
            "per_horizon": {
                "overall": horizon(sc, "ecv"),
                "per_class": {c: horizon(sc[sc["class"] == c], "ecv") for c in classes},
            },
        },
        "counts": {
            "predicted": int(preds.agent_id.nunique()),
            "scored": int(len(sc) // H),
            "unscored": int((len(preds) - len(sc)) // H),
            "predictions_made": int(len(preds) // H),
        },
        "latency_ms": {
            "p50": float(np.percentile(lats, 50)),
            "p99": float(np.percentile(lats, 99)),
            "mean": float(lats.mean()),
        },
        "real_time_factor": 7.31,
        "ticks": lat_ticks,
        "scenario": scenario or str(NETS / net / f"{net}.sumocfg"),
        "net_file": str(net_path),
        "checkpoint": "artifacts/sfem_gcn_best.pt",
        "units": "m",
        "units_note": "SUMO metres; the model ran on pixel-scaled inputs (1 m = 1 / 0.0322 px)",
        "samples": 20,
        "radius": 10.0,
        "duration": n_ticks * DT,
        "sumo_version": "1.28.0",
        "status": status,
    }
    (run_dir / "metrics.json").write_text(json.dumps(metrics, indent=1))
    return metrics


# -- helpers ------------------------------------------------------------------------------------


class _Table(HTMLParser):
    """Cells of the summary table: {row data-class: {(data-key, data-model): (text, classes)}}."""

    def __init__(self):
        super().__init__()
        self.rows: dict[str, dict[tuple, tuple[str, str]]] = {}
        self.in_table = False
        self.row = None
        self.cell = None
        self.text = ""

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        if tag == "table" and "summary" in (a.get("class") or ""):
            self.in_table = True
        elif self.in_table and tag == "tr" and "data-class" in a:
            self.row = a["data-class"]
            self.rows[self.row] = {}
        elif self.in_table and tag == "td" and self.row is not None and "data-key" in a:
            self.cell = ((a["data-key"], a.get("data-model")), a.get("class") or "")
            self.text = ""

    def handle_data(self, data):
        if self.cell is not None:
            self.text += data

    def handle_endtag(self, tag):
        if tag == "td" and self.cell is not None:
            self.rows[self.row][self.cell[0]] = (self.text, self.cell[1])
            self.cell = None
        elif tag == "table":
            self.in_table = False


def table(html: str) -> dict:
    p = _Table()
    p.feed(html)
    return p.rows


def assert_self_contained(html: str) -> None:
    """No scripts, external resources or links out of the page (checked on the tags only)."""
    tags = re.findall(r"<[^>]*>", html)
    names = {re.match(r"</?\s*([a-zA-Z0-9-]*)", t).group(1).lower() for t in tags}
    assert not names & {
        "script",
        "link",
        "img",
        "iframe",
        "object",
        "embed",
        "image",
        "foreignobject",
    }
    for t in tags:
        low = t.lower()
        assert " src=" not in low and " on" not in re.sub(r'"[^"]*"', '""', low), t
        for ref in re.findall(r'href="([^"]*)"', t):
            assert ref.startswith("#"), ref
    css = html[html.index("<style>") : html.index("</style>")].lower()
    assert "@import" not in css and "url(" not in css
    assert "http://" not in html and "https://" not in html


# -- tests ------------------------------------------------------------------------------------


def test_format_helpers():
    assert fnum(float("nan")) == DASH and fnum(None) == DASH and fnum("x") == DASH
    assert fnum(1234.567) == "1,234.57"
    assert esc('<a href="x">&</a>') == "&lt;a href=&quot;x&quot;&gt;&amp;&lt;/a&gt;"
    t = nice_ticks(0, 4.8, 5)
    assert t[0] == 0 and t[-1] >= 4.8 and len(t) <= 8


def test_full_report(tmp_path, caplog):
    run = tmp_path / "run"
    make_run(run)
    t0 = time.perf_counter()
    out = write_report(run)
    took = time.perf_counter() - t0
    assert out == run / "report.html" and out.is_file()
    html = out.read_text(encoding="utf-8")
    assert_self_contained(html)
    assert SECTION_FAILED not in html
    assert 'id="missing"' not in html  # nothing is missing
    for sid in ("summary", "horizon", "final", "latency", "map"):
        assert f'<section id="{sid}">' in html
    assert (
        html.count('class="chart"') >= 1 + 6 + 2
    )  # overall + 6 classes horizon, histogram, scatter
    assert 'stroke-dasharray="6 4"' in html  # CV dashed
    assert '<use href="#sfem-net"/>' in html and 'id="sfem-net"' in html
    assert html.count("<figure>") == 8  # close-ups: up to 8 agents
    assert "completed" in html and "7.31" in html
    assert len(html.encode()) < 1_500_000
    assert took < 10, took
    assert not [p for p in run.iterdir() if p.name.startswith(".report-")]  # temp file renamed


def test_table_numbers_match_metrics(tmp_path):
    run = tmp_path / "run"
    metrics = make_run(run)
    rows = table(write_report(run).read_text(encoding="utf-8"))
    blocks = {"Overall": (metrics["overall"], metrics["baseline_cv"]["overall"])}
    blocks |= {
        c: (metrics["per_class"][c], metrics["baseline_cv"]["per_class"][c])
        for c in metrics["per_class"]
    }
    assert set(rows) == set(blocks)
    assert list(rows)[:3] == ["Overall", "Pedestrian", "Biker"]  # project class order
    for name, (m, cv) in blocks.items():
        r = rows[name]
        assert r[("n_agents", None)][0] == f"{m['n_agents']:,}"
        for key in ("ADE", "FDE"):
            a, b = r[(key, "sfem")], r[(key, "cv")]
            assert a[0] == f"{m[key]:,.2f}" and b[0] == f"{cv[key]:,.2f}"
            assert ("better" in a[1]) == (m[key] < cv[key]) and ("better" in b[1]) == (
                cv[key] < m[key]
            )
        for key in ("mADE", "mFDE", "aADE", "aFDE"):
            assert r[(key, "sfem")][0] == f"{m[key]:,.2f}"


def test_nan_and_missing_numbers_show_dash(tmp_path):
    run = tmp_path / "run"
    make_run(run)
    m = json.loads((run / "metrics.json").read_text())
    m["per_class"]["Bus"]["ADE"] = float("nan")  # json writes NaN
    m["per_class"]["Bus"]["mFDE"] = None
    del m["latency_ms"]["p99"]
    (run / "metrics.json").write_text(json.dumps(m))
    html = write_report(run).read_text(encoding="utf-8")
    bus = table(html)["Bus"]
    assert bus[("ADE", "sfem")] == (DASH, "v") and "better" not in bus[("ADE", "cv")][1]
    assert bus[("mFDE", "sfem")][0] == DASH
    assert "nan" not in re.sub(r"<[^>]*>", "", html).lower().split("footer")[0]
    assert SECTION_FAILED not in html


def test_escaping(tmp_path):
    evil_id = "<script>alert(1)</script>"
    evil_cls = '<b class="x">Car&co</b>'
    scen = tmp_path / 'we&ird"<dir>' / "x.sumocfg"
    run = tmp_path / "run"
    make_run(
        run,
        agent_ids={0: evil_id},
        class_names={"Car": evil_cls},
        scenario=str(scen),
        status='error: <img src=x onerror="alert(2)"> & more',
    )
    m = json.loads((run / "metrics.json").read_text())
    m["checkpoint"] = "ck'<i>pt</i>.pt"
    (run / "metrics.json").write_text(json.dumps(m))
    html = write_report(run).read_text(encoding="utf-8")
    assert_self_contained(html)
    assert "<b " not in html and "<i>" not in html and 'onerror="' not in html
    assert esc(evil_id) in html  # the agent's id, in its close-up caption
    assert esc(evil_cls) in html  # table row, horizon panel, histogram table
    assert esc(str(scen)) in html and "we&amp;ird&quot;&lt;dir&gt;" in html
    assert "error: &lt;img src=x onerror=&quot;alert(2)&quot;&gt; &amp; more" in html
    assert "ck&#x27;&lt;i&gt;pt&lt;/i&gt;.pt" in html
    assert 'class="badge bad"' in html
    assert evil_cls in table(html)  # the parser unescapes the attribute: the name survives intact
    assert SECTION_FAILED not in html


def test_interrupted_run(tmp_path):
    """Zero scored agents, no ticks, empty predictions, no tracks file: still a page, saying so."""
    run = tmp_path / "run"
    run.mkdir()
    metrics = {
        "status": "interrupted",
        "overall": {},
        "per_class": {},
        "counts": {"predicted": 0, "scored": 0},
        "ticks": [],
        "scenario": "s.sumocfg",
        "net_file": str(NETS / "roundabout" / "roundabout.net.xml"),
        "units": "m",
    }
    (run / "metrics.json").write_text(json.dumps(metrics))
    cols = {
        "time": "float64",
        "agent_id": "str",
        "track_id": "int64",
        "class": "str",
        "step": "int64",
        **{c: "float64" for c in ("pred_x", "pred_y", "true_x", "true_y", "cv_x", "cv_y")},
    }
    pd.DataFrame({c: pd.Series(dtype=d) for c, d in cols.items()}).to_parquet(
        run / "predictions.parquet"
    )
    html = write_report(run).read_text(encoding="utf-8")
    assert SECTION_FAILED not in html
    assert 'id="missing"' in html
    for text in (
        "interrupted",
        "tracks.parquet is missing",
        "predictions.parquet holds no predictions",
        "No agent was scored",
        "No ticks were recorded",
        "no constant-velocity baseline",
        "No per-horizon errors",
        "No scored predictions",
        "No scored agent to draw",
    ):
        assert text in html, text
    assert '<use href="#sfem-net"/>' in html  # the network is still drawn
    assert 'class="badge warn">interrupted' in html


def test_empty_and_missing_folders(tmp_path):
    empty = tmp_path / "empty"
    empty.mkdir()
    html = write_report(empty).read_text(encoding="utf-8")
    assert "metrics.json is missing" in html and "predictions.parquet is missing" in html
    assert "Nothing to draw" in html and SECTION_FAILED not in html
    gone = write_report(tmp_path / "not" / "there")
    assert "does not exist" in gone.read_text(encoding="utf-8")


def test_corrupt_inputs(tmp_path):
    run = tmp_path / "run"
    make_run(run, n_agents=12, n_ticks=40)
    (run / "predictions.parquet").write_bytes(b"PAR1 not really")
    (run / "metrics.json").write_text(
        '{"overall": {"ADE": "oops"}, "ticks": [1, {"n_agents": "x"}], "status": 3}'
    )
    html = write_report(run, net_file=tmp_path / "missing.net.xml").read_text(encoding="utf-8")
    assert SECTION_FAILED not in html
    assert "predictions.parquet could not be read" in html
    assert "missing.net.xml was not found" in html
    assert "tracks" in html and 'class="map"' in html  # tracks alone still make a map


def test_map_aspect_and_flip(tmp_path):
    """The map's viewBox is the network's box (x, -y: SUMO's y axis points up) and the SVG's size
    keeps its aspect ratio (campus is about 400 m x 190 m)."""
    import sumolib

    run = tmp_path / "run"
    make_run(run, net="campus", n_agents=12, n_ticks=50)
    html = write_report(run).read_text(encoding="utf-8")
    svg = re.search(r'<svg class="map"[^>]*>', html).group(0)
    w, h = (float(re.search(rf' {k}="([\d.]+)"', svg).group(1)) for k in ("width", "height"))
    vx, vy, vw, vh = map(float, re.search(r'viewBox="([^"]+)"', svg).group(1).split())
    assert w / h == pytest.approx(vw / vh, rel=0.01)
    net = sumolib.net.readNet(str(NETS / "campus" / "campus.net.xml"), withInternal=True)
    pts = np.array(
        [p for e in net.getEdges() for ln in e.getLanes() for p in ln.getShape()]
        + [p for n in net.getNodes() for p in n.getShape()]
    )
    (x0, y0), (x1, y1) = pts.min(0), pts.max(0)
    assert vw == pytest.approx((x1 - x0) * 1.06, rel=1e-3) and vh == pytest.approx(
        (y1 - y0) * 1.06, rel=1e-3
    )
    assert vx == pytest.approx(x0 - 0.03 * (x1 - x0), abs=0.05)
    assert vy == pytest.approx(-y1 - 0.03 * (y1 - y0), abs=0.05)  # top edge = -(largest SUMO y)
    assert 2.0 < vw / vh < 2.4


def test_overrides_and_rewrite(tmp_path):
    run = tmp_path / "run"
    make_run(run, n_agents=10, n_ticks=40)
    first = write_report(run).read_text(encoding="utf-8")
    out = write_report(run, net_file=NETS / "roundabout" / "roundabout.net.xml")
    assert (
        "roundabout.net.xml" in out.read_text(encoding="utf-8")
        and "roundabout.net.xml" not in first
    )
    assert sorted(p.name for p in run.iterdir()) == [
        "metrics.json",
        "predictions.parquet",
        "report.html",
        "tracks.parquet",
    ]


# -- headless Chromium ----------------------------------------------------------------------------


def _png_pixels_vary(png: bytes) -> tuple[int, int, bool]:
    """(width, height, not uniform) from the PNG bytes, without an imaging library: the inflated
    IDAT stream of a one-colour image holds only a handful of distinct byte values."""
    assert png[:8] == b"\x89PNG\r\n\x1a\n"
    pos, idat, w, h = 8, [], 0, 0
    while pos < len(png):
        (n,) = struct.unpack(">I", png[pos : pos + 4])
        kind, data = png[pos + 4 : pos + 8], png[pos + 8 : pos + 8 + n]
        if kind == b"IHDR":
            w, h = struct.unpack(">II", data[:8])
        elif kind == b"IDAT":
            idat.append(data)
        pos += 12 + n
    raw = zlib.decompress(b"".join(idat))
    return w, h, len(set(raw[:4_000_000])) > 32


@pytest.mark.slow
def test_screenshot(tmp_path):
    chromium = shutil.which("chromium") or (
        "/usr/bin/chromium" if Path("/usr/bin/chromium").exists() else None
    )
    if chromium is None:
        reason = "chromium is not installed (apt-get install -y chromium)"
        if os.environ.get("SFEM_SUMO_REQUIRE_SHARED") == "1":
            pytest.fail(reason + "; SFEM_SUMO_REQUIRE_SHARED=1 demands it")
        pytest.skip(reason)
    run = tmp_path / "run"
    make_run(run)
    report = write_report(run)
    png = tmp_path / "shot.png"
    r = subprocess.run(
        [sys.executable, "-m", "sfem_sumo.report.screenshot", str(report), str(png)],
        capture_output=True,
        text=True,
        timeout=180,
    )
    assert r.returncode == 0, r.stdout + r.stderr
    data = png.read_bytes()
    assert len(data) > 50_000
    w, h, varies = _png_pixels_vary(data)
    assert (w, h) == (1400, 3000) and varies
    if os.environ.get("SFEM_SUMO_KEEP_SCREENSHOT"):
        shutil.copy(png, os.environ["SFEM_SUMO_KEEP_SCREENSHOT"])


def test_run_command_style_metrics(tmp_path):
    """What ``sfem-sumo run`` writes today: blocks count ``n`` (not ``n_agents``), ``scenario`` is a
    name with ``scenario_path`` beside it, no ``net_file`` (the network comes from the .sumocfg),
    NaN written as null, a ``model_time_step`` and the baseline's ``kind``."""
    run = tmp_path / "run"
    metrics = make_run(run, net="bus_corridor", n_agents=14, n_ticks=50)
    m = json.loads((run / "metrics.json").read_text())

    def rename(block):
        if isinstance(block, dict) and "n_agents" in block:
            block["n"] = block.pop("n_agents")
        return block

    for top in (m, m["baseline_cv"]):
        rename(top["overall"])
        for b in top["per_class"].values():
            rename(b)
    del m["net_file"]
    m["scenario"], m["scenario_path"] = (
        "bus_corridor",
        str(NETS / "bus_corridor" / "bus_corridor.sumocfg"),
    )
    m["model_time_step"] = 0.4
    m["baseline_cv"]["kind"] = "constant velocity (last displacement), deterministic (no samples)"
    m["per_horizon"]["overall"][-2:] = [None, None]
    m["scored_steps"] = 10  # the model predicts 10 of the 12 ticks: steps 11, 12 are NaN
    m["units"] = "px"  # the model's units; predictions and metrics stay in metres
    m["ticks"][0]["latency_ms"] = 4000.0  # warm-up
    m["cpu_ms"] = {"p50": 9.25, "p99": 12.0, "mean": 9.5}
    (run / "metrics.json").write_text(json.dumps(m))
    preds = pd.read_parquet(run / "predictions.parquet")
    preds.loc[preds.step > 10, ["pred_x", "pred_y"]] = np.nan
    preds.to_parquet(run / "predictions.parquet", index=False)
    html = write_report(run).read_text(encoding="utf-8")
    assert SECTION_FAILED not in html and 'id="missing"' not in html
    assert "at step 10 (4 s, the model&#x27;s last scored step of 12)" in html
    final = html[html.index('<section id="final">') :]
    final = final[: final.index("</section>")]
    assert f">{DASH}<" not in final  # the model's final errors exist (step 10, not 12)
    assert "ADE (m)" in html and "model units: px" in html
    assert "marked by red triangle" in html and "up to 4,000 ms" in html
    assert "CPU time p50 / p99 / mean</dt><dd>9.2 / 12.0 / 9.5 ms" in html
    assert '<use href="#sfem-net"/>' in html and "bus_corridor.net.xml" in html
    rows = table(html)
    assert rows["Overall"][("n_agents", None)][0] == f"{metrics['overall']['n_agents']:,}"
    assert "last displacement" in html


def test_predictions_are_streamed_in_batches(tmp_path, monkeypatch):
    """Small batches (predictions split across them) give the same final errors as one batch."""
    from sfem_sumo.report import inputs

    run = tmp_path / "run"
    make_run(run, n_agents=16, n_ticks=60)
    preds = pd.read_parquet(run / "predictions.parquet")
    last = preds[(preds.step == H) & preds.true_x.notna()]
    expect = np.sort(np.hypot(last.pred_x - last.true_x, last.pred_y - last.true_y).to_numpy())
    monkeypatch.setattr(inputs, "BATCH_ROWS", 1000)
    small = inputs.load_run(run)
    monkeypatch.setattr(inputs, "BATCH_ROWS", 10_000_000)
    big = inputs.load_run(run)
    for r in (small, big):
        assert not r.notes
        np.testing.assert_allclose(np.sort(r.final["err_model"].to_numpy()), expect)
        assert len(r.selected) == 8 and all(len(s.past) == OBS for s in r.selected)
    assert [s.agent_id for s in small.selected] == [s.agent_id for s in big.selected]


def test_read_agents_equals_a_filtered_whole_file_read(tmp_path):
    """The report's map rows of some agents, read batch by batch (bounded memory), are exactly what
    pandas' filtered read of the whole file gives: the same rows, order and dtypes."""
    import pyarrow as pa
    import pyarrow.parquet as pq

    from sfem_sumo.report.inputs import read_agents
    from sfem_sumo.run_tables import PredictionRows

    rng = np.random.default_rng(0)
    n = 5000
    table = pa.table({"time": np.repeat(np.arange(n // 10) * 0.4, 10), "agent_id": [f"a{i % 37}" for i in range(n)],
                      "step": (np.arange(n) % 12 + 1).astype(np.int8), "pred_x": rng.normal(size=n).astype(np.float32)})
    path = tmp_path / "predictions.parquet"
    pq.write_table(table, path, row_group_size=700)
    cols = ["time", "agent_id", "step", "pred_x"]
    want = ["a3", "a36", "a0", "nobody"]
    expected = pd.read_parquet(path, columns=cols, filters=[("agent_id", "in", want)])
    rows = PredictionRows(tmp_path)
    got = read_agents(rows, cols, want, batch_rows=128)
    pd.testing.assert_frame_equal(got, expected)
    assert set(got["agent_id"]) == {"a0", "a3", "a36"}
    assert len(got) == sum(a in ("a0", "a3", "a36") for a in table["agent_id"].to_pylist())
    assert read_agents(rows, cols, ["nobody"]).empty
    assert read_agents(rows, [*cols, "no_such_column"], want) is None
