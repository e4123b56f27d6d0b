"""``sfem-sumo run`` safety options: ``--careless``, ``--control``, ``--ab``, SSM cross-check.

:func:`add_arguments` adds the options to the ``run`` parser; :func:`run_with_safety` runs one
run (or the A/B pair: the same scenario and seed with control off, then on, into
``<out>/control_off`` and ``<out>/control_on``), then reads SUMO's SSM and collision outputs
into the ``conflicts`` block of each run's ``metrics.json`` and writes ``ab.json``.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import logging
import xml.etree.ElementTree as ET
from pathlib import Path

from sfem_sumo.errors import UserError
from sfem_sumo.safety.control import POLICIES, STOP_AT, TRIGGERS, ControlConfig

logger = logging.getLogger("sfem_sumo.safety")


def _number(text: str, ok, what: str):
    try:
        v = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected {what}, got {text!r}") from None
    if not ok(v):
        raise argparse.ArgumentTypeError(f"expected {what}, got {text!r}")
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


def control_config(args: argparse.Namespace, policy: str | None = None) -> ControlConfig:
    """The :class:`ControlConfig` of the ``--control*`` options (``policy`` overrides ``--control``)."""
    d = ControlConfig()
    return ControlConfig(
        policy=policy if policy is not None else getattr(args, "control", "none"),
        threshold=float(getattr(args, "control_threshold", d.threshold)),
        trigger=getattr(args, "control_trigger", d.trigger), speed=getattr(args, "control_speed", d.speed),
        decel=getattr(args, "control_decel", d.decel), max_ttc=float(getattr(args, "control_max_ttc", d.max_ttc)),
        release_ticks=int(getattr(args, "control_release", d.release_ticks)),
        approach_only=bool(getattr(args, "control_approach_only", d.approach_only)),
        junction_max_ttc=getattr(args, "control_junction_max_ttc", d.junction_max_ttc),
        stop_at=getattr(args, "control_stop_at", d.stop_at), hold=bool(getattr(args, "control_hold", d.hold)),
        line_decel=float(getattr(args, "control_line_decel", d.line_decel)),
        line_max_decel=max(d.line_max_decel, float(getattr(args, "control_line_decel", d.line_decel))),
        alert_brake_ttc=getattr(args, "control_alert_brake_ttc", d.alert_brake_ttc),
        confirm_ticks=int(getattr(args, "control_confirm", d.confirm_ticks)),
    )


def add_arguments(p: argparse.ArgumentParser) -> None:
    """The safety options of ``sfem-sumo run``."""
    defaults = ControlConfig()
    g = p.add_argument_group("safety (docs/safety.md)")
    g.add_argument("--careless", type=_share, default=0.0, metavar="SHARE",
                   help="make this share of the motor vehicles careless: they ignore foes and pedestrians "
                   "(junction-model parameters set at run time; the scenario files are not changed)")
    g.add_argument("--control", choices=POLICIES, default="none",
                   help="prediction-aware control of a vehicle whose predicted path conflicts with a pedestrian's "
                   "or cyclist's ahead of it: 'stop' it (or 'slow' it to 2 m/s) through TraCI, or 'alert' its "
                   "driver (a --careless driver drives by SUMO's rules again until released; default none; "
                   "docs/safety.md has the trade-off of the --control-* options against travel time)")
    g.add_argument("--control-threshold", type=_share, default=defaults.threshold, metavar="P",
                   help=f"conflict probability at which --control acts (default {defaults.threshold})")
    g.add_argument("--control-trigger", choices=TRIGGERS, default=defaults.trigger,
                   help="which probability --control-threshold applies to: of any conflict within the horizon, "
                   f"or of a severe one (default {defaults.trigger})")
    g.add_argument("--control-speed", type=_positive_or_zero, default=None, metavar="M_S",
                   help="speed a warned vehicle is brought to (default 2 m/s for slow, 0 for stop)")
    g.add_argument("--control-decel", type=_positive, default=defaults.decel, metavar="M_S2",
                   help=f"brake at this deceleration (m/s²) instead of reaching the speed within {defaults.slow_time:g} s")
    g.add_argument("--control-max-ttc", type=_positive, default=defaults.max_ttc, metavar="S",
                   help=f"act only on conflicts expected within this many seconds (default {defaults.max_ttc:g}, the horizon)")
    g.add_argument("--control-release", type=_positive_int, default=defaults.release_ticks, metavar="TICKS",
                   help=f"ticks without a warning before a held vehicle is released (default {defaults.release_ticks})")
    g.add_argument("--control-approach-only", action=argparse.BooleanOptionalAction, default=defaults.approach_only,
                   help="slow a vehicle only for a pedestrian or cyclist in front of it")
    g.add_argument("--control-junction-max-ttc", type=_positive_or_zero, default=defaults.junction_max_ttc, metavar="S",
                   help="hold a vehicle already inside a junction only for conflicts expected within S seconds "
                   "(0: never; it blocks the cross traffic; default: as outside)")
    g.add_argument("--control-stop-at", choices=STOP_AT, default=defaults.stop_at,
                   help="where a warned vehicle stops: 'here' (brake at once) or 'line' (brake as late as "
                   "--control-line-decel allows to stop before the junction it approaches, and wait there "
                   f"while warned; default {defaults.stop_at})")
    g.add_argument("--control-hold", action=argparse.BooleanOptionalAction, default=defaults.hold,
                   help="with --control-stop-at here: keep the vehicle at the target speed until released "
                   "(otherwise SUMO's driver model takes over once the braking ramp is over)")
    g.add_argument("--control-line-decel", type=_positive, default=defaults.line_decel, metavar="M_S2",
                   help=f"deceleration of a stop at the line (m/s², default {defaults.line_decel:g}; "
                   f"a vehicle that would need more than {defaults.line_max_decel:g} is not held)")
    g.add_argument("--control-alert-brake-ttc", type=_positive_or_zero, default=defaults.alert_brake_ttc, metavar="S",
                   help="with --control alert: also brake (as stop) any warned vehicle whose conflict is expected "
                   "within S seconds (default: never)")
    g.add_argument("--control-confirm", type=_positive_int, default=defaults.confirm_ticks, metavar="TICKS",
                   help="act on a vehicle-VRU pair only once it has been warned this many consecutive ticks "
                   f"(default {defaults.confirm_ticks}: every warned tick)")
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


def run_with_safety(cfg, args: argparse.Namespace, predictor, make_predictor) -> dict:
    """Run ``cfg`` with the safety options of ``args``; returns the (last) run's metrics."""
    from sfem_sumo.closed_loop import prepare_out, run_closed_loop

    careless, control = float(getattr(args, "careless", 0.0)), getattr(args, "control", "none")
    ab = bool(getattr(args, "ab", False))
    if control == "alert" and careless <= 0:
        logger.warning("--control alert acts on careless drivers only, and --careless is 0: the control changes nothing")
    outputs = bool(careless > 0 or control != "none" or ab or getattr(args, "ssm", False))
    cfg = dataclasses.replace(
        cfg, conflicts=outputs or bool(getattr(args, "conflicts", False)), careless=careless,
        control=control_config(args), safety_outputs=outputs, warning_hold=int(getattr(args, "warning_hold", 0)),
        warning_confirm=int(getattr(args, "warning_confirm", 1)),
    )
    if not ab:
        doc = run_closed_loop(cfg, predictor=predictor)
        add_sumo_outputs(Path(cfg.out))
        return doc
    out = Path(cfg.out)
    policy = control if control != "none" else "stop"
    docs = {}
    for name, pol, pred in (("control_off", "none", predictor), ("control_on", policy, None)):
        sub = out / name
        prepare_out(sub, True)
        docs[name] = run_closed_loop(dataclasses.replace(cfg, out=str(sub), control=control_config(args, pol)),
                                     predictor=pred if pred is not None else make_predictor())
        add_sumo_outputs(sub)
    table = compare_ab(out / "control_off", out / "control_on")
    text = json.dumps(table, indent=1)
    for folder in (out, out / "control_on"):
        tmp = folder / "ab.json.part"
        tmp.write_text(text)
        tmp.replace(folder / "ab.json")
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


def add_sumo_outputs(run_dir: Path) -> dict:
    """Cross-check SSM (vehicle-vehicle) and count collisions; added to ``metrics.json``."""
    from sfem_sumo.run_folder import write_json

    path = run_dir / "metrics.json"
    if not path.is_file():
        return {}
    doc = json.loads(path.read_text())
    block = doc.get("conflicts")
    if not isinstance(block, dict):
        return {}
    sumo = run_dir / "sumo"
    ssm_file, coll_file = sumo / "ssm.xml", sumo / "collisions.xml"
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
    if extra:
        block.update(extra)
        write_json(path, doc)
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
