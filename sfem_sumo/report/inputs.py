"""Reading a run folder for the report, tolerating anything missing or partial.

Every loader returns ``None`` (or an empty result) instead of raising for absent, unreadable or
malformed inputs, and appends a human-readable line to ``notes``; the page lists those lines.
"""

from __future__ import annotations

import json
import logging
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from sfem_sumo.constants import HORIZON_STEPS, OBS_STEPS, TICK_SECONDS
from sfem_sumo.run_schema import PRED_COLUMNS as _PRED_SCHEMA_COLUMNS
from sfem_sumo.run_schema import PRED_XY, SavePolicy
from sfem_sumo.run_schema import TRACK_COLUMNS as TRACK_COLUMNS
from sfem_sumo.run_tables import BATCH_ROWS as BATCH_ROWS  # rows per batch of predictions.parquet
from sfem_sumo.run_tables import PredictionRows

log = logging.getLogger(__name__)

DT = TICK_SECONDS  # s per prediction step (the model's tick)

#: the columns of predictions.parquet (sfem_sumo.run_schema) the report needs
PRED_COLUMNS = tuple(c for c in _PRED_SCHEMA_COLUMNS if c != "track_id")


@dataclass
class Selected:
    """One agent at one prediction time, drawn on the map."""

    agent_id: str
    cls: str
    time: float
    motion: float  # metres travelled (start to end) over the true future
    past: np.ndarray  # (P, 2), observed positions up to and including ``time``
    pred: np.ndarray  # (T, 2) mean prediction, steps 1..T
    true: np.ndarray  # (T, 2) observed future (NaN where unobserved)
    cv: np.ndarray  # (T, 2) constant-velocity baseline

    def errors(self, which: str, steps: int | None = None) -> tuple[float, float]:
        """(ADE, FDE) of ``which`` ("pred" or "cv") over the first ``steps`` steps (all when
        ``None``): mean over the finite steps, and the error at the last of them."""
        p = self.pred if which == "pred" else self.cv
        e = np.hypot(*(p - self.true).T)[:steps]
        ok = np.isfinite(e)
        if not ok.any():
            return math.nan, math.nan
        return float(e[ok].mean()), float(e[-1]) if ok[-1] else math.nan


@dataclass
class RunInputs:
    run_dir: Path
    metrics: dict[str, Any] = field(default_factory=dict)
    final: pd.DataFrame | None = None  # one row per scored prediction: class, err_model, err_cv
    horizon: int = HORIZON_STEPS  # predicted steps in predictions.parquet
    eval_step: int = HORIZON_STEPS  # the step of the final error: the model's last scored step
    tick: float | None = None  # seconds between ticks, from metrics.json's ticks or the tracks
    n_prediction_rows: int = 0
    selected: list[Selected] = field(default_factory=list)
    tracks: pd.DataFrame | None = None
    net: Any = None  # sumolib Net
    net_path: Path | None = None
    save: SavePolicy = field(default_factory=SavePolicy)  # what the run kept (config.json's --save, --save-every)
    notes: list[str] = field(default_factory=list)

    @property
    def dt(self) -> float:
        """Seconds per prediction step (one tick): from the recorded ticks, else 0.4 s."""
        return self.tick if self.tick is not None else DT

    def note(self, text: str) -> None:
        log.warning("report: %s", text)
        self.notes.append(text)


def get(d: Any, *keys: str, default: Any = None) -> Any:
    """Nested dict lookup that never raises."""
    for k in keys:
        if not isinstance(d, dict) or k not in d:
            return default
        d = d[k]
    return d


def load_metrics(run: RunInputs) -> None:
    path = run.run_dir / "metrics.json"
    if not path.is_file():
        run.note("metrics.json is missing: no summary numbers, horizon curves or latency.")
        return
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError, ValueError) as e:
        run.note(f"metrics.json could not be read ({type(e).__name__}: {e}).")
        return
    if not isinstance(data, dict):
        run.note("metrics.json does not hold an object.")
        return
    run.metrics = data
    ticks = data.get("ticks")
    if isinstance(ticks, list):
        times = pd.to_numeric(
            pd.Series(
                [t.get("time") if isinstance(t, dict) else None for t in ticks], dtype=object
            ),
            errors="coerce",
        ).dropna()
        if times.size >= 2:
            run.tick = _tick(times)


def load_config(run: RunInputs) -> None:
    """What the run kept of its predictions (``config.json``: ``save``, ``save_every``; the
    defaults for a folder without them)."""
    path = run.run_dir / "config.json"
    try:
        doc = json.loads(path.read_text(encoding="utf-8")) if path.is_file() else None
    except (OSError, UnicodeDecodeError, ValueError):
        doc = None
    run.save = SavePolicy.from_config(doc)
    if run.save.level != "none" and run.save.every > 1:
        run.note(f"predictions.parquet keeps the predictions of one tick in {run.save.every} (--save-every "
                 f"{run.save.every}): the error histogram and the map use those; the summary numbers use all.")


def _parquet_columns(path: Path) -> list[str] | None:
    import pyarrow.parquet as pq

    try:
        return list(pq.read_schema(path).names)
    except Exception as e:  # noqa: BLE001 - any reader failure means "unreadable input"
        log.warning("report: cannot read the schema of %s: %s", path, e)
        return None


def read_agents(rows: PredictionRows, columns: list[str], agent_ids, batch_rows: int | None = None) -> pd.DataFrame | None:
    """The prediction rows of ``agent_ids``, in file order, read batch by batch so that only the
    matching rows are held (a filtered whole-file read decoded every row group at once: about
    290 MB of arrow memory for a 600 s city run's predictions), with the truth and the baseline
    whatever the run kept (:class:`~sfem_sumo.run_tables.PredictionRows`); ``None`` if the file
    cannot be read."""
    import pyarrow as pa
    import pyarrow.compute as pc

    want = pa.array(sorted({str(a) for a in agent_ids}), pa.string())

    def theirs(b):
        ids = b.column("agent_id")
        return pc.is_in(ids.cast(pa.string()) if pa.types.is_dictionary(ids.type) else ids, value_set=want)

    try:
        return rows.read(columns, where=theirs, batch_rows=batch_rows or BATCH_ROWS)
    except Exception as e:  # noqa: BLE001 - corrupt or truncated files are expected here
        log.warning("report: cannot read %s: %s", rows.path, e)
        return None


XY = PRED_XY


def _np(col) -> np.ndarray:
    """A pyarrow column as a float64 numpy array (nulls -> NaN)."""
    import pyarrow.compute as pc

    return pc.cast(col, "float64").to_numpy(zero_copy_only=False)


def load_predictions(run: RunInputs, max_selected: int = 8) -> None:
    """Final errors of every scored prediction, and the few predictions drawn on the map.

    The file is streamed (two passes over a few columns, then one over the rows of two steps), so
    memory stays bounded however long the run was."""
    import pyarrow as pa
    import pyarrow.compute as pc

    path = run.run_dir / "predictions.parquet"
    if run.save.level == "none":
        run.note("The run kept no prediction rows (--save none): no error histogram and no predicted "
                 "trajectories on the map; the summary numbers are those of every prediction.")
        return
    if not path.is_file():
        run.note(
            "predictions.parquet is missing: no error histogram and no trajectories on the map."
        )
        return
    try:
        rows = PredictionRows(run.run_dir)
        cols = rows.columns
    except Exception as e:  # noqa: BLE001 - corrupt or truncated file
        log.warning("report: cannot open %s: %s", path, e)
        run.note("predictions.parquet could not be read.")
        return
    missing = [c for c in PRED_COLUMNS if c not in cols]
    if missing:
        run.note(f"predictions.parquet lacks columns {', '.join(missing)}.")
        return
    run.n_prediction_rows = rows.num_rows
    if run.n_prediction_rows == 0:
        run.note("predictions.parquet holds no predictions.")
        return
    try:
        # pass 1: the horizon H and the last step the model predicts
        H, last_predicted = rows.predicted_steps()
        if H < 1:
            run.note("predictions.parquet has no valid step numbers.")
            return
        run.horizon = H
        sc = get(run.metrics, "scored_steps")
        S = sc if isinstance(sc, int) and not isinstance(sc, bool) and 1 <= sc <= H else H
        run.eval_step = S = min(S, last_predicted or H)
        # pass 2: rows of steps 1 and S; a prediction is scored when its truth is known
        classes: dict[str, int] = {}
        codes, e_model, e_cv, cands = [], [], [], []
        read = ["time", "agent_id", "track_id", "class", "step", *XY]
        read = [c for c in read if c in cols]
        steps = pa.array(sorted({1, S}))

        def first_and_last(b):
            return pc.is_in(b.column("step"), value_set=steps.cast(b.column("step").type))

        for b in rows.batches(read, BATCH_ROWS, where=first_and_last):
            if b.num_rows == 0:
                continue
            df = pd.DataFrame({c: _np(b.column(c)) for c in ("time", "step", *XY)})
            df["agent_id"] = b.column("agent_id").to_pandas().astype(str).to_numpy()
            df["class"] = b.column("class").to_pandas().astype(str).to_numpy()
            at_s = df[(df["step"] == S) & np.isfinite(df["true_x"]) & np.isfinite(df["true_y"])]
            if at_s.empty:
                continue
            cls = at_s["class"].to_numpy()
            codes.append(np.array([classes.setdefault(c, len(classes)) for c in cls], np.int32))
            e_model.append(
                np.hypot(at_s.pred_x - at_s.true_x, at_s.pred_y - at_s.true_y).to_numpy()
            )
            e_cv.append(np.hypot(at_s.cv_x - at_s.true_x, at_s.cv_y - at_s.true_y).to_numpy())
            first = df[df["step"] == 1][["time", "agent_id", "true_x", "true_y"]]
            both = at_s[["time", "agent_id", "class", "true_x", "true_y"]].merge(
                first, on=["time", "agent_id"], suffixes=("", "_1")
            )
            both["motion"] = np.hypot(both.true_x - both.true_x_1, both.true_y - both.true_y_1)
            both = both[np.isfinite(both["motion"])]
            cands.append(pick_agents(both, max_selected))  # the batch's best: bounded
    except Exception as e:  # noqa: BLE001 - a file truncated mid-way
        log.warning("report: cannot read %s: %s", path, e)
        run.note(f"predictions.parquet could not be read completely ({type(e).__name__}).")
        return
    if rows.tracks_problem:
        run.note(f"{rows.tracks_problem}: the truth and the constant-velocity baseline, which this folder "
                 "rebuilds from it, are missing.")
    if not codes:
        run.note(
            "No prediction has an observed future (no scored predictions): no error histogram."
        )
        return
    names = np.array(list(classes), dtype=object)
    run.final = pd.DataFrame(
        {
            "class": names[np.concatenate(codes)],
            "err_model": np.concatenate(e_model),
            "err_cv": np.concatenate(e_cv),
        }
    )
    picks = pick_agents(pd.concat(cands, ignore_index=True), max_selected)
    if not picks.empty:
        _load_selected(run, rows, picks)


def _load_selected(run: RunInputs, source: PredictionRows, picks: pd.DataFrame) -> None:
    rows = read_agents(source, list(PRED_COLUMNS), picks["agent_id"])
    if rows is None:
        return
    rows["agent_id"] = rows["agent_id"].astype(str)
    for c in ("time", "step", *XY):
        rows[c] = pd.to_numeric(rows[c], errors="coerce")
    by_agent = dict(tuple(rows.groupby("agent_id", sort=False)))
    for p in picks.rename(columns={"class": "cls"}).itertuples(index=False):
        r = by_agent.get(p.agent_id)
        if r is None:
            continue
        r = r[np.isclose(r["time"].to_numpy(), p.time)].sort_values("step")
        xy = r[list(XY)].to_numpy(dtype=float)
        run.selected.append(
            Selected(
                agent_id=p.agent_id,
                cls=str(p.cls),
                time=float(p.time),
                motion=float(p.motion),
                past=np.zeros((0, 2)),
                pred=xy[:, 0:2],
                true=xy[:, 2:4],
                cv=xy[:, 4:6],
            )
        )


def pick_agents(cands: pd.DataFrame, n: int) -> pd.DataFrame:
    """Up to ``n`` agents, one prediction each (its largest motion): first the most moving agent of
    each class (so slow classes appear beside cars), then the most moving of the rest."""
    if cands.empty or n <= 0:
        return cands.iloc[:0]
    best = cands.sort_values(["motion", "time"], ascending=[False, True]).drop_duplicates(
        "agent_id"
    )
    firsts = best.drop_duplicates("class").head(n)
    rest = best[~best["agent_id"].isin(firsts["agent_id"])].head(n - len(firsts))
    return pd.concat([firsts, rest]).sort_values("motion", ascending=False)


def load_tracks(run: RunInputs, max_points: int = 6000) -> None:
    """Tracks for the map background (thinned to ``max_points``) and the selected agents' pasts."""
    path = run.run_dir / "tracks.parquet"
    if not path.is_file():
        run.note("tracks.parquet is missing: the map shows no observed tracks.")
        return
    cols = _parquet_columns(path)
    if cols is None:
        run.note("tracks.parquet could not be read.")
        return
    missing = [c for c in ("time", "agent_id", "x", "y") if c not in cols]
    if missing:
        run.note(f"tracks.parquet lacks columns {', '.join(missing)}.")
        return
    use = [c for c in TRACK_COLUMNS if c in cols]
    try:  # strings as dictionaries (categoricals): a long run's ids cost little memory
        import pyarrow.parquet as pq

        table = pq.read_table(
            path, columns=use, read_dictionary=[c for c in ("agent_id", "class") if c in use]
        )
        df = pd.DataFrame(
            {
                c: (
                    _np(table.column(c)) if c in ("time", "x", "y") else table.column(c).to_pandas()
                )
                for c in use
            }
        )
        del table
    except Exception as e:  # noqa: BLE001 - corrupt or truncated file
        log.warning("report: cannot read %s: %s", path, e)
        run.note("tracks.parquet could not be read.")
        return
    if df.empty:
        run.note("tracks.parquet holds no positions.")
        return
    if "class" not in df:
        df["class"] = ""
    if "track_id" not in df:
        df["track_id"] = pd.factorize(df["agent_id"])[0]
    df = df[np.isfinite(df["x"]) & np.isfinite(df["y"]) & np.isfinite(df["time"])]
    df = df.sort_values(["track_id", "time"], kind="stable")
    if run.tick is None and df["time"].nunique() >= 2:
        run.tick = _tick(df["time"])
    for s in run.selected:
        mine = df[
            (df["agent_id"] == s.agent_id)  # a categorical compares its categories: cheap
            & (df["time"] <= s.time + 1e-6)
            & (df["time"] >= s.time - (OBS_STEPS - 1) * run.dt - 1e-6)
        ]
        s.past = mine[["x", "y"]].to_numpy(dtype=float)
    # a line breaks where the track has a time gap or jumps (a person leaving a bus, a teleport):
    # counted before the thinning, so a break between two kept points is not lost
    breaks = np.cumsum(track_breaks(df, run.dt))
    k = max(1, math.ceil(len(df) / max_points))
    if k > 1:
        idx = df.groupby("track_id", sort=False).cumcount().to_numpy()
        is_last = ~df["track_id"].duplicated(keep="last").to_numpy()
        keep = (idx % k == 0) | is_last
        df, breaks = df[keep], breaks[keep]
    out = df[["track_id", "class", "x", "y"]].reset_index(drop=True)
    out["class"] = out["class"].astype(str)
    out["segment"] = breaks  # (rows,) a new value where a line starts
    run.tracks = out


#: a track's step faster than this (m/s) is a jump, not a movement (no road user moves at 216 km/h)
JUMP_SPEED = 60.0


def track_breaks(df: pd.DataFrame, tick: float) -> np.ndarray:
    """(rows,) bool for tracks sorted by ``track_id`` then ``time``: the row starts a new line -
    a new track, a time gap over 1.5 ticks since the track's previous row, or a jump (faster
    than :data:`JUMP_SPEED` since it)."""
    tid = df["track_id"].to_numpy()
    t = df["time"].to_numpy(dtype=float)
    xy = df[["x", "y"]].to_numpy(dtype=float)
    out = np.ones(len(df), dtype=bool)
    if len(df) > 1:
        dt = np.diff(t)
        step = np.hypot(*np.diff(xy, axis=0).T)
        out[1:] = (tid[1:] != tid[:-1]) | (dt > 1.5 * tick) | (step > JUMP_SPEED * np.maximum(dt, tick))
    return out


def _tick(times: pd.Series) -> float:
    u = np.unique(times.to_numpy())
    if u.size < 2:
        return DT
    return float(np.median(np.diff(u)))


def resolve_net(run: RunInputs, net_file: Path | None) -> Path | None:
    """The network file: the argument, else ``metrics.json``'s ``net_file`` (tried as given,
    relative to the run folder and its parent, and beside the scenario), else the ``net-file`` of
    the scenario's ``.sumocfg`` (``scenario_path`` or ``scenario``)."""
    given = net_file if net_file is not None else get(run.metrics, "net_file")
    if given and isinstance(given, (str, Path)):
        p = Path(given)
        cands = [p]
        if not p.is_absolute():
            cands += [run.run_dir / p, run.run_dir.parent / p]
            for key in ("scenario_path", "scenario"):
                scen = get(run.metrics, key)
                if isinstance(scen, str) and scen:
                    cands.append(Path(scen).parent / p)
        for c in cands:
            if c.is_file():
                return c
        run.note(f"Network file {given} was not found: the map has no roads.")
        return None
    from_cfg = _net_of_scenario(run)
    if from_cfg is not None:
        return from_cfg
    run.note("No network file was given (net_file is null or absent): the map has no roads.")
    return None


def _net_of_scenario(run: RunInputs) -> Path | None:
    for key in ("scenario_path", "scenario"):
        scen = get(run.metrics, key)
        if not isinstance(scen, str) or not scen.endswith(".sumocfg"):
            continue
        for cfg in (Path(scen), run.run_dir / scen):
            if not cfg.is_file():
                continue
            try:
                from sfem_sumo.sim.config import read_sumocfg

                return read_sumocfg(cfg).net_file
            except Exception as e:  # noqa: BLE001 - a broken config only costs the roads
                log.warning("report: cannot read the network of %s: %s", cfg, e)
    return None


def load_net(run: RunInputs, net_file: Path | None) -> None:
    path = resolve_net(run, net_file)
    if path is None:
        return
    try:
        import sumolib

        run.net = sumolib.net.readNet(
            str(path), withInternal=True, withConnections=False, withFoes=False
        )
        run.net_path = path
    except Exception as e:  # noqa: BLE001 - a broken net must not stop the report
        run.note(f"Network file {path} could not be read ({type(e).__name__}: {e}).")


def load_run(run_dir: Path, net_file: Path | None = None) -> RunInputs:
    """Everything the report needs from ``run_dir``; never raises for bad inputs."""
    run = RunInputs(run_dir=Path(run_dir))
    if not run.run_dir.is_dir():
        run.note(f"Run folder {run_dir} does not exist.")
    else:
        for step in (load_metrics, load_config, load_predictions, load_tracks):
            _guard(run, step)
    _guard(run, lambda r: load_net(r, net_file))
    return run


def _guard(run: RunInputs, step) -> None:
    try:
        step(run)
    except Exception as e:  # noqa: BLE001 - odd data must not stop the report; logged in full
        log.exception("report: loading step failed")
        run.note(f"An input could not be loaded ({type(e).__name__}: {e}).")
