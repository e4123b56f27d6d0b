"""``sfem-sumo run`` safety options: ``--careless``, ``--control``, ``--ab``, SSM cross-check.

:func:`add_arguments` adds the options to the ``run`` parser; :func:`run_with_safety` runs one
run (or the A/B pair: the same scenario and seed with control off, then on, into
``<out>/control_off`` and ``<out>/control_on``) and writes ``ab.json``.

:class:`SafetyPlugin` is the safety layer as a plugin of the loop
(:class:`~sfem_sumo.pipeline.interfaces.RunPlugin`; the loop never imports this package): on the
prediction side a :class:`ConflictObserver` scores predicted conflicts
(:class:`~sfem_sumo.safety.scoring.SafetyMonitor`); on SUMO's side a :class:`SafetyActuation`
makes drivers careless as they appear, acts on each tick's conflict probabilities through TraCI
(``--control``) and, once SUMO has closed, reads its SSM and collision outputs into the
``conflicts`` block, before ``metrics.json`` and the report are written.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import logging
import math
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from pathlib import Path

from sfem_sumo.errors import UserError
from sfem_sumo.safety.control import (
    POLICIES,
    STOP_AT,
    TRIGGERS,
    Careless,
    ControlConfig,
    SlowDownPolicy,
)

logger = logging.getLogger("sfem_sumo.safety")


def _number(text: str, ok, what: str):
    try:
        v = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected {what}, got {text!r}") from None
    if not (math.isfinite(v) and ok(v)):  # inf is no speed, deceleration or time
        raise argparse.ArgumentTypeError(f"expected {what} (finite), got {text!r}")
    return v


def _share(text: str) -> float:
    return _number(text, lambda v: 0.0 <= v <= 1.0, "a share in [0, 1]")


def _positive(text: str) -> float:
    return _number(text, lambda v: v > 0, "a number > 0")


def _positive_or_zero(text: str) -> float:
    return _number(text, lambda v: v >= 0, "a number >= 0")


def _positive_int(text: str) -> int:
    return int(_number(text, lambda v: v >= 1 and v == int(v), "a whole number >= 1"))


def _non_negative_int(text: str) -> int:
    return int(_number(text, lambda v: v >= 0 and v == int(v), "a whole number >= 0"))


#: The deprecated ``--control-*`` knob options: (option, ControlConfig field, add_argument keywords).
#: They still work and override a preset and a ``--control-config`` file; each is one key there.
def _knob_options(d: ControlConfig) -> tuple[tuple[str, str, dict], ...]:
    return (
        ("--control-threshold", "threshold", dict(type=_share, metavar="P",
         help=f"conflict probability at which --control acts (default {d.threshold})")),
        ("--control-trigger", "trigger", dict(choices=TRIGGERS,
         help=f"which probability the threshold applies to: any conflict within the horizon, or a severe one (default {d.trigger})")),
        ("--control-speed", "speed", dict(type=_positive_or_zero, metavar="M_S",
         help="speed a warned vehicle is brought to (default 2 m/s for slow, 0 for stop)")),
        ("--control-decel", "decel", dict(type=_positive, metavar="M_S2",
         help=f"brake at this deceleration (m/s²) instead of reaching the speed within {d.slow_time:g} s")),
        ("--control-max-ttc", "max_ttc", dict(type=_positive, metavar="S",
         help=f"act only on conflicts expected within this many seconds (default {d.max_ttc:g}, the horizon)")),
        ("--control-release", "release_ticks", dict(type=_positive_int, metavar="TICKS",
         help=f"ticks without a warning before a held vehicle is released (default {d.release_ticks})")),
        ("--control-approach-only", "approach_only", dict(action=argparse.BooleanOptionalAction,
         help=f"slow a vehicle only for a pedestrian or cyclist in front of it (default {d.approach_only})")),
        ("--control-junction-max-ttc", "junction_max_ttc", dict(type=_positive_or_zero, metavar="S",
         help="hold a vehicle already inside a junction only for conflicts expected within S seconds (0: never)")),
        ("--control-stop-at", "stop_at", dict(choices=STOP_AT,
         help=f"where a warned vehicle stops: 'here' (brake at once) or 'line' (before the junction; default {d.stop_at})")),
        ("--control-hold", "hold", dict(action=argparse.BooleanOptionalAction,
         help="with stop_at here: keep the vehicle at the target speed until released")),
        ("--control-line-decel", "line_decel", dict(type=_positive, metavar="M_S2",
         help=f"deceleration of a stop at the line (m/s², default {d.line_decel:g})")),
        ("--control-alert-brake-ttc", "alert_brake_ttc", dict(type=_positive_or_zero, metavar="S",
         help="with alert: also brake any warned vehicle whose conflict is expected within S seconds")),
        ("--control-confirm", "confirm_ticks", dict(type=_positive_int, metavar="TICKS",
         help=f"act on a pair only once it has been warned this many consecutive ticks (default {d.confirm_ticks})")),
    )


def _explicit_knobs(args: argparse.Namespace) -> dict:
    """The ControlConfig fields set by deprecated ``--control-*`` options on the command line."""
    knobs = {}
    for option, name, _ in _knob_options(ControlConfig()):
        value = getattr(args, option[2:].replace("-", "_"), None)
        if value is not None:
            knobs[name] = value
    if "line_decel" in knobs:  # a harder stop at the line than the default limit raises the limit
        knobs.setdefault("line_max_decel", max(ControlConfig().line_max_decel, float(knobs["line_decel"])))
    return knobs


def control_preset_name(args: argparse.Namespace) -> str:
    """The preset a run's control starts from: ``--control``, else the ``--control-config`` file's
    ``preset``, else ``"none"``."""
    from sfem_sumo.safety.control import read_control_file

    if getattr(args, "control", None):
        return args.control
    file = getattr(args, "control_config", None)
    return (read_control_file(file)[0] if file is not None else None) or "none"


def control_config(args: argparse.Namespace, policy: str | None = None) -> ControlConfig:
    """The :class:`ControlConfig` of ``--control``, ``--control-config`` and the deprecated
    ``--control-*`` options (``policy``, a preset name, replaces ``--control``: the A/B runs)."""
    from sfem_sumo.safety.control import configured_control

    return configured_control(policy or control_preset_name(args), getattr(args, "control_config", None),
                              _explicit_knobs(args))


def warn_deprecated_knobs(args: argparse.Namespace) -> None:
    """One warning line naming the deprecated ``--control-*`` options given (they still apply)."""
    knobs = _explicit_knobs(args)
    used = [f"{o} (key {n})" for o, n, _ in _knob_options(ControlConfig()) if n in knobs]
    if used:
        logger.warning("%s: deprecated, still applied; the same keys go in a --control-config FILE "
                       "(docs/safety.md, 'Control presets')", ", ".join(used))


def add_arguments(p: argparse.ArgumentParser) -> None:
    """The safety options of ``sfem-sumo run``."""
    from sfem_sumo.safety.control import PRESETS

    g = p.add_argument_group("safety (docs/safety.md)")
    g.add_argument("--careless", type=_share, default=0.0, metavar="SHARE",
                   help="make this share of the motor vehicles careless: they ignore foes and pedestrians "
                   "(junction-model parameters set at run time; the scenario files are not changed)")
    g.add_argument("--control", choices=tuple(PRESETS), default=None, metavar="PRESET",
                   help="prediction-aware control of a vehicle whose predicted path conflicts with a pedestrian's "
                   f"or cyclist's ahead of it, a named preset: {', '.join(PRESETS)}; each a policy of "
                   f"{', '.join(POLICIES)} with its knobs ('stop' or 'slow' it through "
                   "TraCI, or 'alert' its driver: a --careless driver drives by SUMO's rules again until released). "
                   "Each preset's knobs: docs/safety.md, 'Control presets' (default none)")
    g.add_argument("--control-config", type=Path, default=None, metavar="FILE",
                   help="TOML file of control knobs on top of the preset (preset = \"NAME\", threshold = 0.2, "
                   "release_ticks = 25, ...: any ControlConfig field; docs/safety.md)")
    k = p.add_argument_group("control knobs (deprecated: each still works; use the same key in --control-config FILE)")
    for option, name, kwargs in _knob_options(ControlConfig()):
        k.add_argument(option, default=None, **(kwargs | {"help": kwargs["help"] + f" [key {name}]"}))
    g.add_argument("--ab", action="store_true",
                   help="A/B: run twice with the same seed, control off then on (--control, default stop), "
                   "into OUT/control_off and OUT/control_on, and compare them in OUT/ab.json")
    g.add_argument("--ssm", action="store_true",
                   help="SUMO's SSM device and junction collision checks on (implied by --careless, --control, --ab)")
    g.add_argument("--warning-hold", type=_non_negative_int, default=0, metavar="TICKS",
                   help="keep a pair's conflict warning on for this many ticks after its probability last reached "
                   "the threshold, for every predictor alike (scores, false alarms and lead times; not --control; "
                   "default 0: each tick on its own)")
    g.add_argument("--warning-confirm", type=_positive_int, default=1, metavar="TICKS",
                   help="a pair's conflict warning sounds only after this many consecutive ticks at the threshold, "
                   "for every predictor alike (scores, false alarms and lead times; not --control; default 1: each "
                   "tick on its own)")
    g.add_argument("--conflicts", action="store_true",
                   help="score predicted conflicts as warnings (implied by --careless, --control, --ab, --ssm; "
                   "adds about 50 ms per tick at Bologna's 660 agents with K = 20 and the noisy CV, see docs/safety.md)")


# ============================================================================ the plugin


@dataclass(frozen=True)
class SafetyPlugin:
    """The safety layer of a run (see the module docstring); settings only, so that it pickles
    into the prediction process."""

    careless: float = 0.0  # share of careless drivers (Careless)
    control: ControlConfig = field(default_factory=ControlConfig)  # policy "none": no control
    seed: int = 0
    warning_hold: int = 0  # WarningConfig.hold_ticks
    warning_confirm: int = 1  # WarningConfig.confirm_ticks
    sumo_outputs: bool = False  # SSM device and junction collision checks into <out>/sumo/

    @classmethod
    def of(cls, cfg) -> SafetyPlugin:
        """The plugin of a :class:`~sfem_sumo.closed_loop.RunConfig`'s safety fields."""
        return cls(cfg.careless, cfg.control or ControlConfig(), cfg.seed, cfg.warning_hold, cfg.warning_confirm,
                   cfg.safety_outputs)

    @property
    def acts(self) -> bool:
        return self.control.policy != "none"

    def sumo_args(self, out: Path) -> tuple[str, ...]:
        if not self.sumo_outputs:
            return ()
        from sfem_sumo.safety.control import sumo_safety_args

        (Path(out) / "sumo").mkdir(parents=True, exist_ok=True)
        return sumo_safety_args(Path(out) / "sumo")

    def warm_up(self) -> None:
        from sfem_sumo.safety.conflicts import warm_up

        warm_up()

    def tick_observer(self) -> ConflictObserver:
        from sfem_sumo.safety.scoring import SafetyMonitor, WarningConfig

        return ConflictObserver(SafetyMonitor(WarningConfig(confirm_ticks=self.warning_confirm, hold_ticks=self.warning_hold)))

    def sim_observer(self, sim) -> SafetyActuation:
        return SafetyActuation(self, sim)


class ConflictObserver:
    """The prediction side of the safety layer (a
    :class:`~sfem_sumo.pipeline.interfaces.TickObserver`): a
    :class:`~sfem_sumo.safety.scoring.SafetyMonitor` whose feedback is the tick's pairs and
    conflict probabilities (:attr:`SafetyMonitor.latest`)."""

    def __init__(self, monitor):
        self.monitor = monitor

    def on_tick(self, snap, hist, slot, done) -> dict:
        return self.monitor.on_tick(snap, hist, slot, done)

    def feedback(self) -> dict | None:
        return self.monitor.latest

    def finish(self) -> None:
        self.monitor.finish()

    def metrics(self) -> dict:
        return self.monitor.metrics()

    def tables(self) -> dict:
        return self.monitor.tables()


class SafetyActuation:
    """SUMO's side of the safety layer (a :class:`~sfem_sumo.pipeline.interfaces.SimObserver`):
    careless drivers as they appear, ``--control`` acting on the conflict probabilities, and
    SUMO's SSM and collision outputs in the ``conflicts`` block at the end."""

    def __init__(self, plugin: SafetyPlugin, sim):
        self.sim = sim
        self.careless = Careless(sim, plugin.careless, plugin.seed) if plugin.careless > 0 else None
        self.policy = SlowDownPolicy(sim, plugin.control, careless=self.careless) if plugin.acts else None

    def on_snapshot(self, snap) -> None:
        if self.careless is not None:
            self.careless.on_snapshot(snap)

    def on_feedback(self, feedback) -> None:
        if self.policy is not None and feedback is not None:
            self.policy.act(feedback)

    def metrics(self) -> dict:
        return {"conflicts": {"careless": self.careless.summary() if self.careless is not None else None,
                              "control": self.policy.summary() if self.policy is not None else {"policy": "none"}}}

    def finish(self, out: Path, doc: dict) -> None:
        block = doc.get("conflicts")
        if isinstance(block, dict):
            block.update(self.metrics()["conflicts"])
            block.update(sumo_outputs_block(Path(out), block, **self._output_files()))

    def _output_files(self) -> dict[str, Path]:
        """Where SUMO wrote the SSM and collision outputs (the simulator's output plan may have
        moved them within the run folder)."""
        plan = self.sim.output_plan
        found = {}
        for what, _, written_to in (plan.redirected if plan is not None else ()):
            if what.endswith("collision-output"):
                found["coll_file"] = Path(written_to)
            elif what.endswith("device.ssm.file"):
                found["ssm_file"] = Path(written_to)
        return found


def run_one(cfg, predictor=None, simulator=None) -> dict:
    """One run of ``cfg`` (a :class:`~sfem_sumo.closed_loop.RunConfig`), with the safety layer
    when ``cfg.conflicts``; returns its metrics."""
    from sfem_sumo.closed_loop import run_closed_loop

    plugins = (SafetyPlugin.of(cfg),) if cfg.conflicts else ()
    return run_closed_loop(cfg, simulator=simulator, predictor=predictor, plugins=plugins)


def run_with_safety(cfg, args: argparse.Namespace, predictor, make_predictor) -> dict:
    """Run ``cfg`` with the safety options of ``args``; returns the (last) run's metrics."""
    from sfem_sumo.closed_loop import prepare_out

    careless, control = float(getattr(args, "careless", 0.0)), control_preset_name(args)
    ab = bool(getattr(args, "ab", False))
    if control_config(args).policy == "alert" and careless <= 0:
        logger.warning("--control alert acts on careless drivers only, and --careless is 0: the control changes nothing")
    outputs = bool(careless > 0 or control != "none" or ab or getattr(args, "ssm", False))
    cfg = dataclasses.replace(
        cfg, conflicts=outputs or bool(getattr(args, "conflicts", False)), careless=careless,
        control=control_config(args), safety_outputs=outputs, warning_hold=int(getattr(args, "warning_hold", 0)),
        warning_confirm=int(getattr(args, "warning_confirm", 1)),
    )
    if not ab:
        return run_one(cfg, predictor)
    out = Path(cfg.out)
    policy = control if control != "none" else "stop"
    docs = {}
    for name, pol, pred in (("control_off", "none", predictor), ("control_on", policy, None)):
        sub = out / name
        prepare_out(sub, True)
        docs[name] = run_one(dataclasses.replace(cfg, out=str(sub), control=control_config(args, pol)),
                             pred if pred is not None else make_predictor())
    table = compare_ab(out / "control_off", out / "control_on")
    text = json.dumps(table, indent=1)
    from sfem_sumo import io

    for folder in (out, out / "control_on"):
        io.write_text(folder / "ab.json", text)
    try:  # the control-on report shows the A/B table
        from sfem_sumo.report import write_report

        write_report(out / "control_on")
    except Exception:  # noqa: BLE001 - the runs are done; the report must not hide them
        logger.exception("report with the A/B table failed")
    if not getattr(args, "quiet", False):
        print(format_ab(table))
    return docs["control_on"]


# ============================================================================ SUMO outputs


def read_ssm(path: Path) -> list[dict]:
    """Conflicts of a SUMO SSM output file: ego, foe, begin, end, min TTC, PET (None if absent)."""
    rows = []
    if not path.is_file() or path.stat().st_size == 0:
        return rows
    try:
        root = ET.parse(path).getroot()
    except ET.ParseError as exc:
        raise UserError(f"{path}: not a readable SSM output: {exc}") from None
    def value(c, tag):
        e = c.find(tag)
        v = None if e is None else e.get("value")
        try:
            return float(v) if v not in (None, "NA") else None
        except ValueError:
            return None

    for c in root.iter("conflict"):
        rows.append({"ego": c.get("ego"), "foe": c.get("foe"), "begin": float(c.get("begin", "nan")),
                     "end": float(c.get("end", "nan")), "min_ttc": value(c, "minTTC"), "pet": value(c, "PET")})
    return rows


def read_collisions(path: Path) -> list[dict]:
    """Collisions of a SUMO collision output file (attributes as strings)."""
    if not path.is_file() or path.stat().st_size == 0:
        return []
    try:
        root = ET.parse(path).getroot()
    except ET.ParseError as exc:
        raise UserError(f"{path}: not a readable collision output: {exc}") from None
    return [dict(c.attrib) for c in root.iter("collision")]


def _is_person_type(t: str | None) -> bool:
    return bool(t) and ("PED" in t.upper() or "pedestrian" in t.lower() or t.lower() == "ped")


def sumo_outputs_block(run_dir: Path, block: dict, ssm_file: Path | None = None, coll_file: Path | None = None) -> dict:
    """Cross-check SSM (vehicle-vehicle) against the ``conflicts`` ``block`` and count
    collisions, from SUMO's outputs (complete once SUMO has closed; default
    ``run_dir/sumo/ssm.xml`` and ``collisions.xml``)."""
    ssm_file = run_dir / "sumo" / "ssm.xml" if ssm_file is None else ssm_file
    coll_file = run_dir / "sumo" / "collisions.xml" if coll_file is None else coll_file
    extra = {}
    if ssm_file.is_file():
        ssm = read_ssm(ssm_file)
        pet = [r for r in ssm if r["pet"] is not None and r["pet"] < 2.0]
        ttc = [r for r in ssm if r["min_ttc"] is not None and r["min_ttc"] < 3.0]
        ssm_pairs = {frozenset((r["ego"], r["foe"])) for r in pet + ttc}
        ev = block.get("events", {})
        ours = {frozenset(a) for a, k in zip(ev.get("agents", []), ev.get("kind", []), strict=False) if k == "vehicle-vehicle"}
        extra["ssm"] = {
            "file": str(ssm_file.relative_to(run_dir)), "encounters": len(ssm), "pet_below_2s": len(pet),
            "ttc_below_3s": len(ttc), "pairs": len(ssm_pairs), "our_vehicle_pairs": len(ours),
            "our_pairs_also_in_ssm": len(ours & ssm_pairs), "ssm_pairs_also_ours": len(ssm_pairs & ours),
        }
    if coll_file.is_file():
        col = read_collisions(coll_file)
        inter = [c for c in col if _is_person_type(c.get("victimType")) or _is_person_type(c.get("colliderType"))
                 or c.get("type", "").startswith("sharedLane") or "walkingarea" in c.get("lane", "") or "crossing" in c.get("type", "")]
        extra["collisions"] = {"file": str(coll_file.relative_to(run_dir)), "total": len(col), "intermodal": len(inter),
                               "by_type": _count(c.get("type", "?") for c in col)}
    return extra


def _count(items) -> dict:
    out: dict[str, int] = {}
    for x in items:
        out[x] = out.get(x, 0) + 1
    return out


# ============================================================================ A/B


def _get(d, *keys, default=None):
    for k in keys:
        if not isinstance(d, dict) or k not in d:
            return default
        d = d[k]
    return d


def _travel_rows(off: dict, on: dict, keys: list, unfinished: set | None = None) -> dict:
    """Mean travel time with control off and on over the trips ``keys``, per class and ``all``.

    ``off``: agent id -> (class, seconds); ``on``: agent id -> seconds; ``unfinished``: the ids
    whose control-on time is a time so far (counted per row as ``unfinished_on``)."""
    import numpy as np

    groups = [(cls, [k for k in keys if off[k][0] == cls]) for cls in sorted({off[k][0] for k in keys})]
    out = {}
    for name, ks in groups + ([("all", keys)] if keys else []):
        mean_off = float(np.mean([off[k][1] for k in ks]))
        mean_on = float(np.mean([on[k] for k in ks]))
        row = {"trips": len(ks)}
        if unfinished is not None:
            row["unfinished_on"] = sum(k in unfinished for k in ks)
        out[name] = row | {"off_s": mean_off, "on_s": mean_on, "change": (mean_on - mean_off) / mean_off if mean_off else None}
    return out


def compare_ab(off_dir: Path, on_dir: Path) -> dict:
    """The A/B table: conflicts by severity, min separation, collisions, hard braking, travel time.

    ``travel_time``: trips completed in both runs (same agent id). ``travel_time_with_unfinished``:
    the trips completed in the control-off run, counting in the control-on run those still under
    way at its end at their time so far (a lower bound: a control that holds vehicles until the
    run ends would otherwise look free); trips not yet begun in the control-on run are left out.
    """

    docs = {}
    for side, folder in (("off", off_dir), ("on", on_dir)):
        try:
            docs[side] = json.loads((folder / "metrics.json").read_text())
        except (OSError, ValueError) as exc:
            raise UserError(f"{folder}: no readable metrics.json ({exc}); is it a run folder?") from None
        if "partial" in docs[side].get("conflicts", {}):
            raise UserError(f"{folder}: the run has not finished (status {docs[side].get('status')!r}), so its "
                            "conflicts are not scored yet; compare it once it has ended")
    a, b = docs["off"].get("conflicts", {}), docs["on"].get("conflicts", {})
    rows = {}

    def row(name, va, vb):
        rel = (vb - va) / va if isinstance(va, (int, float)) and isinstance(vb, (int, float)) and va else None
        rows[name] = {"off": va, "on": vb, "change": rel}

    row("true conflicts", _get(a, "true_conflicts", "overall"), _get(b, "true_conflicts", "overall"))
    row("severe conflicts", _get(a, "true_conflicts", "severe"), _get(b, "true_conflicts", "severe"))
    for kind in ("vehicle-pedestrian", "vehicle-cyclist", "vehicle-vehicle"):
        for what in ("events", "severe"):
            row(f"{kind} {'conflicts' if what == 'events' else 'severe'}",
                _get(a, "true_conflicts", "per_kind", kind, what, default=0), _get(b, "true_conflicts", "per_kind", kind, what, default=0))
    for kind in ("vehicle-pedestrian", "vehicle-cyclist"):
        for lim, upto in (("< 1 m", 2), ("< 2 m", 4)):
            ca, cb = _get(a, "min_separation", kind, "counts"), _get(b, "min_separation", kind, "counts")
            row(f"{kind} encounters closer than {lim}", sum(ca[:upto]) if ca else 0, sum(cb[:upto]) if cb else 0)
    row("intermodal collisions (SUMO)", _get(a, "collisions", "intermodal"), _get(b, "collisions", "intermodal"))
    row("collisions (SUMO)", _get(a, "collisions", "total"), _get(b, "collisions", "total"))
    row("hard braking events", _get(a, "traffic", "hard_braking", "total"), _get(b, "traffic", "hard_braking", "total"))
    # travel time per class over the trips completed in both runs (same agent id)
    ta, tb = _get(a, "traffic", "trips", default={}) or {}, _get(b, "traffic", "trips", default={}) or {}
    da = dict(zip(ta.get("agent_id", []), zip(ta.get("class", []), ta.get("duration", []), strict=True), strict=True))
    db = dict(zip(tb.get("agent_id", []), tb.get("duration", []), strict=True))
    travel = _travel_rows(da, db, sorted(set(da) & set(db)))
    # the same off-run trips, with the on-run's unfinished ones at their time so far (a lower bound)
    ua = _get(b, "traffic", "unfinished", default={}) or {}
    so_far = dict(zip(ua.get("agent_id", []), ua.get("duration", []), strict=True))
    on_bounded = so_far | db
    bounded = _travel_rows(da, on_bounded, [k for k in da if k in on_bounded], unfinished=set(so_far) - set(db))
    return {"off": str(off_dir), "on": str(on_dir),
            "status": {"off": docs["off"].get("status"), "on": docs["on"].get("status")}, "rows": rows, "travel_time": travel,
            "travel_time_with_unfinished": bounded,
            "control": _get(b, "control"), "careless": _get(b, "careless")}


def format_ab(table: dict) -> str:
    """The A/B table as aligned text."""
    def f(v):
        if v is None:
            return "n/a"
        return f"{v:+.1%}" if isinstance(v, float) and abs(v) <= 100 else f"{v}"

    lines = [f"{'A/B (control off -> on)':<48} {'off':>8} {'on':>8} {'change':>8}"]
    for name, r in table["rows"].items():
        lines.append(f"{name:<48} {r['off'] if r['off'] is not None else 'n/a':>8} {r['on'] if r['on'] is not None else 'n/a':>8} {f(r['change']):>8}")
    for cls, r in table["travel_time"].items():
        lines.append(f"{'travel time ' + cls + ' (s, ' + str(r['trips']) + ' trips)':<48} {r['off_s']:>8.1f} {r['on_s']:>8.1f} {f(r['change']):>8}")
    for cls, r in (table.get("travel_time_with_unfinished") or {}).items():
        name = f"travel time {cls} with unfinished (s, {r['trips']}, {r['unfinished_on']} unf.)"
        lines.append(f"{name:<48} {r['off_s']:>8.1f} {r['on_s']:>8.1f} {f(r['change']):>8}")
    return "\n".join(lines)
