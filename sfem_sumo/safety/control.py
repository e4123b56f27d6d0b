"""The SUMO side of safety: careless drivers, prediction-aware control, traffic statistics.

- :class:`Careless` - a share of the drivers (chosen by a hash of seed and vehicle id, so the
  same vehicles in an A/B pair of runs) ignore pedestrians, cyclists and right of way: set on
  each vehicle as it departs through TraCI (``junctionModel.ignoreTypes``, speed mode); the
  scenario's files are never touched.
- :class:`SlowDownPolicy` - ``--control stop``/``slow`` with the settings of a
  :class:`ControlConfig`: a vehicle whose predicted path conflicts with a pedestrian's or
  cyclist's ahead of it with probability >= ``threshold`` (within ``max_ttc``) is braked
  through TraCI towards 0 m/s (``slow``: 2 m/s): where it is (``stop_at="here"``:
  ``vehicle.slowDown``, then held with ``setSpeed`` when ``hold``) or at the end of its lane,
  the stop line before the junction (``stop_at="line"``: ``setSpeed`` along a braking curve
  every tick), and released (``setSpeed(-1)``) once no warning has concerned it for
  ``release_ticks`` ticks. ``--control alert`` brakes nothing: it warns the driver, and a
  careless one drives by SUMO's rules again (:meth:`Careless.make_attentive`) until released,
  then is careless again (a model of an in-vehicle warning that makes the driver attentive).
- :class:`TrafficStats` - hard-braking events and travel times per class, from the snapshots.
- :func:`sumo_safety_args` - SUMO options of a safety run: SSM device (vehicle-vehicle
  TTC/PET into ``ssm.xml``), junction collision checks with intermodal collisions reported
  (``collisions.xml``).
"""

from __future__ import annotations

import zlib
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from sfem_sumo.classes import BUS, CAR, CART, CLASS_NAMES
from sfem_sumo.constants import TICK_SECONDS
from sfem_sumo.safety.conflicts import VEH_CYC, VEH_PED, vehicle_side

POLICIES = ("none", "slow", "stop", "alert")
#: SUMO's default speed mode (every check on), which an alerted driver gets back.
DEFAULT_SPEED_MODE = 31

#: Speed mode of a careless driver: SUMO's default 31 without bit 3 (regard right of way at
#: intersections) and with bit 5 (disregard right of way within intersections): 0b110111.
CARELESS_SPEED_MODE = 55
#: vClasses whose vehicle types a careless driver ignores at junctions (``junctionModel.ignoreTypes``).
IGNORED_VCLASSES = ("pedestrian", "bicycle", "scooter")


def sumo_safety_args(out: Path) -> tuple[str, ...]:
    """SUMO options: SSM device on every vehicle, junction collision checks (warn only)."""
    return (
        "--device.ssm.probability", "1", "--device.ssm.file", str(out / "ssm.xml"),
        "--device.ssm.measures", "TTC PET", "--device.ssm.thresholds", "3.0 2.0",
        "--device.ssm.range", "50", "--device.ssm.trajectories", "false",
        "--collision.check-junctions", "true", "--collision.action", "warn",
        "--intermodal-collision.action", "warn", "--collision-output", str(out / "collisions.xml"),
    )


def _chosen(seed: int, agent_id: str, share: float) -> bool:
    return zlib.crc32(f"{seed}:{agent_id}".encode()) / 2.0**32 < share


@dataclass
class Careless:
    """Makes ``share`` of the motor vehicles (cars, buses, carts) careless as they appear.

    A careless driver ignores pedestrians and cyclists at junctions and crossings
    (``junctionModel.ignoreTypes`` = every loaded vType of :data:`IGNORED_VCLASSES`) and right
    of way (:data:`CARELESS_SPEED_MODE`); it still brakes for red lights and its leader.
    """

    sim: object
    share: float
    seed: int = 0
    seen: set = field(default_factory=set)
    considered: int = 0
    ignored_types: str | None = None
    careless_ids: set = field(default_factory=set)  # the vehicles made careless

    def on_snapshot(self, snap) -> None:
        motor = np.isin(snap.class_id, [CAR, BUS, CART]) & ~snap.is_person
        if self.ignored_types is None:
            self.ignored_types = " ".join(self.sim.vehicle_types(IGNORED_VCLASSES))
        for vid in snap.agent_ids[motor]:  # new vehicles only: a few per tick
            if vid in self.seen:
                continue
            self.seen.add(vid)
            self.considered += 1
            if _chosen(self.seed, str(vid), self.share) and self.make_careless(str(vid)):
                self.careless_ids.add(str(vid))

    def make_careless(self, vid: str) -> bool:
        """Set the careless driver's speed mode and ignored vTypes on ``vid``; False when gone."""
        ok = self.sim.set_speed_mode(vid, CARELESS_SPEED_MODE)
        if self.ignored_types:
            ok &= self.sim.set_vehicle_parameter(vid, "junctionModel.ignoreTypes", self.ignored_types)
        return ok

    def make_attentive(self, vid: str) -> bool:
        """SUMO's default driver again on ``vid`` (speed mode 31, no ignored vTypes)."""
        ok = self.sim.set_speed_mode(vid, DEFAULT_SPEED_MODE)
        if self.ignored_types:
            ok &= self.sim.set_vehicle_parameter(vid, "junctionModel.ignoreTypes", "")
        return ok

    def summary(self) -> dict:
        return {"share": self.share, "vehicles": self.considered, "careless": len(self.careless_ids),
                "speed_mode": CARELESS_SPEED_MODE, "ignored_types": self.ignored_types}


@dataclass(frozen=True)
class ControlConfig:
    """How ``--control`` acts on warnings (``run --control-*`` options; docs/safety.md).

    ``trigger`` picks the probability compared with ``threshold``: ``"conflict"`` (any conflict
    within the horizon) or ``"severe"`` (a severe one). ``speed`` is the target speed in m/s
    (``None``: 2 m/s for ``slow``, 0 for ``stop``); ``decel`` (m/s², or ``None`` for a fixed
    ``slow_time``) sets how fast the vehicle gets there; ``max_ttc`` ignores warnings whose
    expected time to conflict is later (s); ``release_ticks`` is how many ticks without a warning
    a held vehicle waits before SUMO's driver model takes over again. With ``approach_only`` a
    vehicle is slowed only for a VRU in front of it (the VRU's position within 90° of the
    vehicle's last displacement): slowing a vehicle that a cyclist follows makes the conflict.
    ``junction_max_ttc`` (s, or ``None``: no difference) treats vehicles already inside a junction
    (on one of its internal lanes) apart: they are held only for warnings expected within that
    many seconds, and one held there without such a warning is released at once. Held in the
    junction a vehicle blocks the cross traffic and the queues behind it; 0 never holds one there.

    ``stop_at`` says where a warned vehicle stops. ``"here"``: it brakes at once (``slowDown``
    over ``slow_time`` s or at ``decel``; SUMO caps it at the vType's ``decel``); with ``hold``
    it is then kept at the target speed (``setSpeed``) until released, without ``hold`` SUMO's
    driver model takes over when the ramp ends (a braking pulse). ``"line"``: a vehicle on a
    lane before a junction keeps going and brakes as late as ``line_decel`` (m/s²) allows to
    stand ``line_margin`` m before the lane's end (its speed capped every tick at
    ``sqrt(2·line_decel·gap)``), before the crossings, and waits there while warned; one that
    can no longer stop before the line even at ``line_max_decel`` is not held (braking would
    leave it on the crossing); one already inside a junction is treated as with ``"here"``.

    ``confirm_ticks``: a vehicle-VRU pair counts only once it has been hot (above the threshold,
    within ``max_ttc``, in front) on that many consecutive ticks, so a one-tick blip of the
    probability acts on nobody (1: every hot tick counts).

    ``policy="alert"`` brakes nothing by itself: a careless driver is made attentive while
    warned (:meth:`Careless.make_attentive`). With ``alert_brake_ttc`` (s) a vehicle, attentive
    or not, whose conflict is expected within that many seconds is also braked as with
    ``"stop"`` (``slowDown`` over ``slow_time``, held with ``hold``).
    """

    policy: str = "none"
    threshold: float = 0.3
    trigger: str = "conflict"
    speed: float | None = None
    slow_time: float = 1.0
    decel: float | None = None
    max_ttc: float = 4.8
    release_ticks: int = 3
    approach_only: bool = True
    junction_max_ttc: float | None = None
    stop_at: str = "here"
    hold: bool = False
    line_decel: float = 3.0
    line_max_decel: float = 4.5
    line_margin: float = 1.0
    alert_brake_ttc: float | None = None
    confirm_ticks: int = 1  # act on a vehicle-VRU pair only once it has been hot this many consecutive ticks

    def __post_init__(self) -> None:
        if self.confirm_ticks < 1:
            raise ValueError(f"control confirm_ticks must be >= 1, got {self.confirm_ticks}")
        if self.policy not in POLICIES:
            raise ValueError(f"control policy must be one of {', '.join(POLICIES)}, got {self.policy!r}")
        if self.trigger not in TRIGGERS:
            raise ValueError(f"control trigger must be one of {', '.join(TRIGGERS)}, got {self.trigger!r}")
        if not 0.0 <= self.threshold <= 1.0:
            raise ValueError(f"control threshold must be in [0, 1], got {self.threshold}")
        if self.speed is not None and self.speed < 0:
            raise ValueError(f"control speed must be >= 0 m/s, got {self.speed}")
        if self.decel is not None and self.decel <= 0:
            raise ValueError(f"control deceleration must be > 0 m/s², got {self.decel}")
        if self.junction_max_ttc is not None and self.junction_max_ttc < 0:
            raise ValueError(f"control junction_max_ttc must be >= 0 s, got {self.junction_max_ttc}")
        if self.slow_time <= 0 or self.max_ttc <= 0:
            raise ValueError("control slow_time and max_ttc must be > 0 s")
        if self.release_ticks < 1:
            raise ValueError(f"control release_ticks must be >= 1, got {self.release_ticks}")
        if self.stop_at not in STOP_AT:
            raise ValueError(f"control stop_at must be one of {', '.join(STOP_AT)}, got {self.stop_at!r}")
        if not 0 < self.line_decel <= self.line_max_decel:
            raise ValueError("control line decelerations must satisfy 0 < line_decel <= line_max_decel "
                             f"(got {self.line_decel}, {self.line_max_decel})")
        if self.alert_brake_ttc is not None and self.alert_brake_ttc < 0:
            raise ValueError(f"control alert_brake_ttc must be >= 0 s, got {self.alert_brake_ttc}")
        if self.line_margin < 0:
            raise ValueError(f"control line_margin must be >= 0 m, got {self.line_margin}")

    @property
    def target_speed(self) -> float:
        """The speed a held vehicle is brought to (m/s)."""
        if self.speed is not None:
            return self.speed
        return 0.0 if self.policy in ("stop", "alert") else 2.0


#: Which predicted probability a policy compares with its threshold.
TRIGGERS = ("conflict", "severe")
#: Where a warned vehicle is stopped (see :class:`ControlConfig`).
STOP_AT = ("here", "line")

#: Named control policies, ``sfem-sumo run --control NAME``: each is a policy and the knobs it
#: sets; a knob it leaves out keeps :class:`ControlConfig`'s default. The table with the measured
#: effect of each is docs/safety.md, "Control presets". ``alert-tuned`` is the policy chosen on the
#: crossroads (release after 25 ticks, threshold 0.2).
PRESETS: dict[str, dict] = {
    "none": {"policy": "none"},
    "slow": {"policy": "slow"},
    "stop": {"policy": "stop"},
    "alert": {"policy": "alert"},
    "alert-tuned": {"policy": "alert", "release_ticks": 25, "threshold": 0.2},
    "stop-hold": {"policy": "stop", "hold": True},
    "stop-line": {"policy": "stop", "stop_at": "line"},
}

#: The knobs a ``--control-config`` file may set (TOML keys), with the types they take.
_KNOB_TYPES: dict[str, tuple[type, ...]] = {
    "policy": (str,), "threshold": (int, float), "trigger": (str,), "speed": (int, float),
    "slow_time": (int, float), "decel": (int, float), "max_ttc": (int, float), "release_ticks": (int,),
    "approach_only": (bool,), "junction_max_ttc": (int, float), "stop_at": (str,), "hold": (bool,),
    "line_decel": (int, float), "line_max_decel": (int, float), "line_margin": (int, float),
    "alert_brake_ttc": (int, float), "confirm_ticks": (int,),
}


def control_preset(name: str, **knobs) -> ControlConfig:
    """The :class:`ControlConfig` of preset ``name`` (:data:`PRESETS`) with ``knobs`` on top.

    Raises ``ValueError`` for an unknown name or a bad knob value."""
    if name not in PRESETS:
        raise ValueError(f"unknown control preset {name!r}; choose one of {', '.join(PRESETS)}")
    return ControlConfig(**(PRESETS[name] | knobs))


def read_control_file(path: str | Path) -> tuple[str | None, dict]:
    """``(preset or None, knobs)`` of a ``--control-config`` TOML file.

    The file holds top-level keys: ``preset = "NAME"`` (optional, one of :data:`PRESETS`) and any
    :class:`ControlConfig` field (``threshold = 0.2``, ``release_ticks = 25``, ``hold = true``, ...).
    Raises :class:`~sfem_sumo.errors.UserError` naming the file and the key that is wrong."""
    import tomllib  # Python 3.11+

    from sfem_sumo.errors import UserError

    path = Path(path)
    try:
        doc = tomllib.loads(path.read_text(encoding="utf-8"))
    except OSError as exc:
        raise UserError(f"{path}: cannot read the control config ({exc.strerror or exc})") from None
    except (tomllib.TOMLDecodeError, UnicodeDecodeError) as exc:
        raise UserError(f"{path}: not a valid TOML file ({exc})") from None
    preset = doc.pop("preset", None)
    if preset is not None and preset not in PRESETS:
        raise UserError(f"{path}: preset {preset!r} is not one of {', '.join(PRESETS)}")
    for key, value in doc.items():
        types = _KNOB_TYPES.get(key)
        if types is None:
            raise UserError(f"{path}: unknown key {key!r}; the keys are preset, {', '.join(_KNOB_TYPES)}")
        if isinstance(value, bool) != (bool in types) or not isinstance(value, types):
            raise UserError(f"{path}: {key} = {value!r} should be {' or '.join(t.__name__ for t in types)}")
    return preset, doc


def configured_control(preset: str | None, file: str | Path | None = None, knobs: dict | None = None) -> ControlConfig:
    """The control of a run: ``preset``'s knobs (else the file's ``preset``, else ``"none"``),
    then the file's knobs, then ``knobs`` (the deprecated ``--control-*`` options) on top.

    Raises :class:`~sfem_sumo.errors.UserError` for a bad file or value."""
    from sfem_sumo.errors import UserError

    file_preset, file_knobs = read_control_file(file) if file is not None else (None, {})
    name = preset or file_preset or "none"
    try:
        return control_preset(name, **(file_knobs | (knobs or {})))
    except ValueError as exc:
        where = f"{file}: " if file is not None else ""
        raise UserError(f"{where}{exc}") from None


@dataclass
class SlowDownPolicy:
    """Acts on vehicles with a predicted conflict with a VRU: brakes them (``stop``, ``slow``)
    or alerts their drivers (``alert``); see the module docstring and :class:`ControlConfig`."""

    sim: object
    cfg: ControlConfig = field(default_factory=lambda: ControlConfig(policy="slow"))
    held: dict = field(default_factory=dict)  # vehicle id -> ticks since its last warning
    actions: int = 0
    held_ticks: int = 0
    log: list = field(default_factory=list)  # (time s, vehicle id, speed m/s) of the first slow-downs
    max_log: int = 5000
    careless: Careless | None = None  # for ``alert``: whose carelessness to suspend and restore
    _ramp_end: dict = field(default_factory=dict, repr=False)  # vehicle id -> time its slowDown ramp ends
    _line: set = field(default_factory=set, repr=False)  # vehicles braking to their stop line
    _braked: set = field(default_factory=set, repr=False)  # alert: vehicles also braked (imminent conflicts)
    _streak: dict = field(default_factory=dict, repr=False)  # (vehicle id, VRU id) -> consecutive hot ticks

    def warned_vehicles(self, latest: dict) -> dict[str, tuple[float, float]]:
        """Vehicle id -> (its speed m/s, the soonest expected time to conflict s) for the
        vehicles of this tick's hot VRU pairs."""
        cfg = self.cfg
        vru = np.isin(latest["kind"], [VEH_PED, VEH_CYC])
        prob = latest["severe"] if cfg.trigger == "severe" else latest["prob"]
        soon = np.nan_to_num(latest["ttc"], nan=np.inf) <= cfg.max_ttc
        hot = vru & (prob >= cfg.threshold) & soon
        side = vehicle_side(latest["class_i"], latest["class_j"])
        if cfg.approach_only and len(side):
            veh_first = (side == 0)[:, None]
            to_vru = np.where(veh_first, latest["xy_j"] - latest["xy_i"], latest["xy_i"] - latest["xy_j"])  # (P, 2)
            heading = np.where(veh_first, latest["step_i"], latest["step_j"])  # (P, 2) vehicle's last step
            hot &= (to_vru * heading).sum(axis=1) > 0.0
        ids = np.where(side == 0, latest["agent_i"], latest["agent_j"])[hot]
        vrus = np.where(side == 0, latest["agent_j"], latest["agent_i"])[hot]
        speeds = np.where(side == 0, latest["speed_i"], latest["speed_j"])[hot]
        ttc = np.nan_to_num(latest["ttc"], nan=np.inf)[hot]
        # consecutive hot ticks per pair (the hot pairs of a tick are few: a dict is enough)
        streak = {}
        for pair in zip((str(v) for v in ids), (str(u) for u in vrus), strict=True):
            streak[pair] = self._streak.get(pair, 0) + 1
        self._streak = streak
        out: dict[str, tuple[float, float]] = {}
        for vid, vru, v, t in zip((str(v) for v in ids), (str(u) for u in vrus), speeds.tolist(), ttc.tolist(), strict=True):
            if streak[(vid, vru)] < cfg.confirm_ticks:
                continue
            out[vid] = (v, min(t, out[vid][1])) if vid in out else (v, t)
        return out

    def act(self, latest: dict) -> None:
        cfg = self.cfg
        now = float(latest.get("time", float("nan")))
        warned = self.warned_vehicles(latest)
        inside: set[str] = set()
        if cfg.junction_max_ttc is not None or cfg.stop_at == "line":
            inside = {vid for vid in set(warned) | set(self.held) if (self.sim.vehicle_lane(vid) or "").startswith(":")}
        if cfg.junction_max_ttc is not None:
            warned = {vid: w for vid, w in warned.items() if vid not in inside or w[1] <= cfg.junction_max_ttc}
            for vid in (inside & set(self.held)) - set(warned):
                self._release(vid)
        for vid, (v, ttc) in warned.items():
            if cfg.policy == "alert":
                started = vid in self.held or self._alert(vid)
                if cfg.alert_brake_ttc is not None and ttc <= cfg.alert_brake_ttc and vid not in self._braked:
                    if self._brake_here(vid, v, now):  # imminent: brake as well, attentive or not
                        self._braked.add(vid)
                        started = True
            elif cfg.stop_at == "line" and vid not in inside:
                started = self._brake_to_line(vid, v, new=vid not in self.held)
            else:
                started = vid in self.held or self._brake_here(vid, v, now)
            if not started:
                continue
            if vid not in self.held:
                self.actions += 1
                if len(self.log) < self.max_log:
                    self.log.append((round(now, 2), vid, round(float(v), 2)))
            self.held[vid] = 0
        for vid in list(self.held):
            if vid not in warned:
                self.held[vid] += 1
                if self.held[vid] >= cfg.release_ticks:
                    self._release(vid)
                    continue
                if vid in self._line:  # keep braking to the line until released
                    self._brake_to_line(vid, None, new=False)
            if cfg.hold and vid in self._ramp_end and now >= self._ramp_end[vid] - 1e-6:
                del self._ramp_end[vid]  # the slowDown ramp is over: hold the speed
                self.sim.set_speed(vid, cfg.target_speed)
        self.held_ticks += len(self.held)

    def _brake_here(self, vid: str, v: float, now: float) -> bool:
        """``slowDown`` towards the target speed from where the vehicle is."""
        cfg, target = self.cfg, self.cfg.target_speed
        span = cfg.slow_time if cfg.decel is None else max(TICK_SECONDS, (v - target) / cfg.decel)
        if not self.sim.slow_down(vid, target, span):
            return False
        self._ramp_end[vid] = now + span
        return True

    def _brake_to_line(self, vid: str, v: float | None, new: bool) -> bool:
        """Cap the vehicle's speed at what stops it ``line_margin`` m before its lane's end at
        ``line_decel``. A new vehicle that cannot stop there at ``line_max_decel`` is left alone
        (False); one already braking keeps braking. One that entered the junction meanwhile is
        no longer capped (it stays held until released)."""
        cfg = self.cfg
        where = self.sim.lane_end_distance(vid)
        if where is None:
            return False
        lane, left = where
        if lane.startswith(":"):
            if vid in self._line:
                self._line.discard(vid)
                self.sim.release(vid)
            return not new
        gap = max(left - cfg.line_margin, 0.0)
        if new and v is not None and v * v > 2.0 * cfg.line_max_decel * gap + 1e-9:
            return False
        cap = max(float(np.sqrt(2.0 * cfg.line_decel * gap)), cfg.target_speed)
        if not self.sim.set_speed(vid, cap):
            return False
        self._line.add(vid)
        return True

    def _alert(self, vid: str) -> bool:
        """Warn the driver: a careless one drives by SUMO's rules again until released (a
        driver who already does is left alone: nothing to change)."""
        if self.careless is None or vid not in self.careless.careless_ids:
            return False
        return self.careless.make_attentive(vid)

    def _release(self, vid: str) -> None:
        if self.cfg.policy == "alert":
            if self.careless is not None and vid in self.careless.careless_ids:
                self.careless.make_careless(vid)
            if vid in self._braked:
                self.sim.release(vid)
                self._braked.discard(vid)
        else:
            self.sim.release(vid)
        self.held.pop(vid, None)
        self._ramp_end.pop(vid, None)
        self._line.discard(vid)

    def summary(self) -> dict:
        c = self.cfg
        return {"policy": c.policy, "threshold": c.threshold, "trigger": c.trigger, "speed": c.target_speed,
                "slow_time": c.slow_time, "decel": c.decel, "max_ttc": c.max_ttc, "release_ticks": c.release_ticks,
                "approach_only": c.approach_only, "junction_max_ttc": c.junction_max_ttc,
                "stop_at": c.stop_at, "hold": c.hold, "line_decel": c.line_decel, "line_max_decel": c.line_max_decel,
                "line_margin": c.line_margin, "alert_brake_ttc": c.alert_brake_ttc, "slowdowns": self.actions, "vehicle_seconds_held": self.held_ticks * TICK_SECONDS,
                "slowdown_log": {"time": [t for t, _, _ in self.log], "vehicle": [v for _, v, _ in self.log],
                                 "speed": [x for _, _, x in self.log]}}


class TrafficStats:
    """Hard braking (deceleration above ``hard_brake`` m/s² between ticks) and travel times.

    Travel time of a track: from its first to its last tick, for tracks that appeared after
    the first tick and disappeared before the run ended (complete trips).
    """

    def __init__(self, hard_brake: float = 4.5, dt: float = TICK_SECONDS):
        self.hard_brake = hard_brake
        self.dt = dt
        self.first = np.zeros(0)
        self.last = np.zeros(0)
        self.cls = np.zeros(0, dtype=np.int64)
        self.ids: dict[int, str] = {}
        self._prev_tracks = np.zeros(0, dtype=np.int64)
        self._prev_speed = np.zeros(0)
        self.hard_brakes = np.zeros(len(CLASS_NAMES), dtype=np.int64)
        self.t_begin: float | None = None
        self.t_end = 0.0

    def on_snapshot(self, snap) -> None:
        tids = np.asarray(snap.track_ids, dtype=np.int64)
        if self.t_begin is None:
            self.t_begin = float(snap.time)
        self.t_end = float(snap.time)
        if len(tids):
            n = int(tids.max()) + 1
            if n > len(self.first):
                grow = n - len(self.first)
                self.first = np.r_[self.first, np.full(grow, np.nan)]
                self.last = np.r_[self.last, np.full(grow, np.nan)]
                self.cls = np.r_[self.cls, np.full(grow, -1, dtype=np.int64)]
            new = np.isnan(self.first[tids])
            self.first[tids[new]] = snap.time
            self.cls[tids[new]] = snap.class_id[new]
            for t, a in zip(tids[new].tolist(), snap.agent_ids[new].tolist(), strict=True):
                self.ids[t] = str(a)
            self.last[tids] = snap.time
            # deceleration of tracks present in both ticks (tracks are sorted)
            pos = np.searchsorted(self._prev_tracks, tids)
            pos = np.minimum(pos, max(len(self._prev_tracks) - 1, 0))
            both = (len(self._prev_tracks) > 0) & (self._prev_tracks[pos] == tids) if len(self._prev_tracks) else np.zeros(len(tids), bool)
            decel = np.where(both, (self._prev_speed[pos] if len(self._prev_speed) else 0) - snap.speed, 0.0) / self.dt
            hard = both & (decel > self.hard_brake) & ~snap.is_person
            self.hard_brakes += np.bincount(snap.class_id[hard], minlength=len(CLASS_NAMES))
        self._prev_tracks, self._prev_speed = tids, np.asarray(snap.speed, dtype=np.float64)

    def trips(self) -> dict[str, np.ndarray]:
        """Complete trips: ``agent_id``, ``class`` (id), ``duration`` (s)."""
        if self.t_begin is None or not len(self.first):
            return {"agent_id": np.zeros(0, dtype=object), "class": np.zeros(0, np.int64), "duration": np.zeros(0)}
        ok = np.isfinite(self.first) & (self.first > self.t_begin + 1e-6) & (self.last < self.t_end - 1e-6)
        t = np.flatnonzero(ok)
        return {"agent_id": np.array([self.ids[int(k)] for k in t], dtype=object), "class": self.cls[t],
                "duration": self.last[t] - self.first[t]}

    def unfinished(self) -> dict[str, np.ndarray]:
        """Trips under way at the end: tracks that appeared after the first tick and were still
        there at the last; ``duration`` is the time so far (a lower bound of the trip's)."""
        if self.t_begin is None or not len(self.first):
            return {"agent_id": np.zeros(0, dtype=object), "duration": np.zeros(0)}
        ok = np.isfinite(self.first) & (self.first > self.t_begin + 1e-6) & (self.last >= self.t_end - 1e-6)
        t = np.flatnonzero(ok)
        return {"agent_id": np.array([self.ids[int(k)] for k in t], dtype=object), "duration": self.t_end - self.first[t]}

    def summary(self) -> dict:
        tr = self.trips()
        un = self.unfinished()
        per = {}
        for c in np.unique(tr["class"]):
            d = tr["duration"][tr["class"] == c]
            per[CLASS_NAMES[int(c)]] = {"trips": int(len(d)), "mean_s": float(d.mean())}
        return {
            "hard_braking": {"threshold_mps2": self.hard_brake, "total": int(self.hard_brakes.sum()),
                             "per_class": {CLASS_NAMES[c]: int(v) for c, v in enumerate(self.hard_brakes) if v}},
            "travel_time": per,
            "trips": {"agent_id": tr["agent_id"].tolist(), "class": [CLASS_NAMES[int(c)] for c in tr["class"]],
                      "duration": np.round(tr["duration"], 2).tolist()},
            "unfinished": {"agent_id": un["agent_id"].tolist(), "duration": np.round(un["duration"], 2).tolist()},
        }
