"""The simulator handle: one SUMO run through libsumo (in-process) or TraCI (socket).

This is the only module of the project that imports ``libsumo`` or ``traci``, and it does so
lazily in :meth:`Simulator.start`. Everything it hands out is plain Python/numpy
(:class:`~sfem_sumo.sim.snapshot.Snapshot`).
"""

from __future__ import annotations

import itertools
import logging
import os
import shutil
import subprocess
import sys
import tempfile
import time
from contextlib import contextmanager
from pathlib import Path
from typing import Any

import numpy as np

from sfem_sumo.classes import PEDESTRIAN, sumo_class_id, sumo_skip_reason
from sfem_sumo.errors import UserError
from sfem_sumo.sim.config import (
    TICK_SECONDS,
    OutputPlan,
    SimConfig,
    SumoCfgInfo,
    plan_outputs,
    read_sumocfg,
    resolve_step_length,
)
from sfem_sumo.sim.environment import sumo_binary
from sfem_sumo.sim.road import RoadNetwork
from sfem_sumo.sim.snapshot import Snapshot
from sfem_sumo.stages import StageClock

logger = logging.getLogger(__name__)

#: Positions below this are SUMO's INVALID_DOUBLE_VALUE (an agent off the network).
_INVALID_COORD = -1e9


@contextmanager
def _stderr_to(path: str):
    """Redirect file descriptor 2 (SUMO's C++ messages) into ``path`` for the duration."""
    sys.stderr.flush()
    saved = os.dup(2)
    with open(path, "ab") as sink:
        os.dup2(sink.fileno(), 2)
    try:
        yield
    finally:
        sys.stderr.flush()
        os.dup2(saved, 2)
        os.close(saved)


def _sumo_errors(*texts: str) -> list[str]:
    """The ``Error: ...`` messages in SUMO output, without the prefix, non-empty, in order."""
    found = []
    for text in texts:
        for line in text.splitlines():
            line = line.strip()
            if line.startswith("Error:"):
                msg = line[len("Error:") :].strip()
                if msg and msg not in found:
                    found.append(msg)
    return found


def _import_libsumo():
    """Import libsumo (lazily), hiding its pyarrow version notice (we write no parquet)."""
    import contextlib
    import io

    with contextlib.redirect_stdout(io.StringIO()):
        import libsumo
    return libsumo


def _without_outputs(args) -> list[str]:
    """``args`` minus output options (``start`` adds each one redirected into the output folder) and
    ``--step-length`` (:meth:`Simulator.command` passes the one it runs with, the user's if it divides 0.4 s)."""
    from sfem_sumo.sim.config import OUTPUT_OPTIONS

    kept, skip = [], False
    for a in args:
        if skip:
            skip = False
            continue
        if a.startswith("-") and a.lstrip("-").split("=", 1)[0] in OUTPUT_OPTIONS + ("step-length",):
            skip = "=" not in a
            continue
        kept.append(a)
    return kept


def _read(path: str | None) -> str:
    if not path:
        return ""
    try:
        return Path(path).read_text(encoding="utf-8", errors="replace")
    except OSError:
        return ""


class Simulator:
    """One SUMO simulation that advances in ticks of 0.4 s of simulated time.

    Use as a context manager (or call :meth:`start` / :meth:`close`)::

        with Simulator(SimConfig("sumo_scenarios/crossroads/crossroads.sumocfg", seed=1)) as sim:
            while not sim.is_over:
                snap = sim.step()    # Snapshot: snap.xy (N, 2), snap.class_id (N,), ...

    libsumo allows one simulation per process at a time (it can be restarted after
    :meth:`close`); use the TraCI backend for ``sumo-gui`` or several simulations at once.
    SUMO errors (bad input at start, failures during a step) raise :class:`UserError` with a
    one-line message naming the problem.
    """

    def __init__(self, config: SimConfig):
        self.config = config
        self.info: SumoCfgInfo | None = read_sumocfg(config.sumocfg, config.extra_args)
        #: SUMO's step length in seconds (divides 0.4 s).
        self.step_length, self.step_overridden = resolve_step_length(config, self.info)
        self._init_state()

    def _init_state(self) -> None:
        self.substeps = max(1, round(TICK_SECONDS / self.step_length))
        self._attached = False
        self._known_vehicles: set[str] = set()
        self._known_persons: set[str] = set()
        #: where SUMO's outputs went (:class:`~sfem_sumo.sim.config.OutputPlan`), after start
        self.output_plan: OutputPlan | None = None
        self._temp_outputs: str | None = None
        self._module: Any = None
        self._exceptions: tuple[type[BaseException], ...] = ()
        self._tc: Any = None
        self._error_log: str | None = None
        self._tick = -1
        self._t0 = 0.0
        self._vclass: dict[str, int] = {}  # subscribed (or, with getters, known) vehicle id -> class id
        #: read the agents with libsumo's getters, not subscriptions (:attr:`SimConfig.libsumo_getters`)
        self._getters = False
        self._skipped_ids: set[str] = set()
        self._skipped: dict[str, int] = {}  # vClass -> distinct agents skipped
        # the last snapshot's agents: (is_person, id) -> row of the arrays below
        self._tracks: dict[tuple[bool, str], int] = {}
        self._track_rows = np.empty((0, 3))  # (N, 3) track id, x, y of the last snapshot
        self._next_track = 0
        self.teleport_count = 0
        #: the static network for road context (``SimConfig.road_context``), read at start
        self.road_network: RoadNetwork | None = None
        #: time of the last :meth:`step`'s stages: ``sumo``, ``read``, ``snapshot`` (:mod:`sfem_sumo.stages`)
        self.stage_clock = StageClock()

    @classmethod
    def attach(cls, module: Any, jump_limit_m: float = 25.0, person_jump_limit_m: float = 3.0,
               road_context: bool = False) -> Simulator:
        """A simulator handle on a simulation that *you* started and step (the plugin API).

        ``module`` is what you started: ``libsumo``, ``traci`` or a TraCI connection. Read the
        agents with :meth:`observe` after your ``simulationStep`` calls of each 0.4 s tick; the
        handle never steps or closes your simulation (:meth:`close` only detaches). Agents are
        read with the same code as :meth:`step`: class table, track ids, jump detection.
        """
        self = cls.__new__(cls)
        self.config = SimConfig("<attached>", jump_limit_m=jump_limit_m, person_jump_limit_m=person_jump_limit_m)
        self.info = None
        self.step_length, self.step_overridden = TICK_SECONDS, False
        self._init_state()
        self._attached = True
        self._module = module
        self._exceptions = _exceptions_of(module)
        import traci.constants as tc  # plain constants

        self._tc = tc
        self._t0 = float(module.simulation.getTime())
        if road_context:  # the network the simulation loaded (SUMO gives its resolved path)
            try:
                net = str(module.simulation.getOption("net-file"))
            except self._exceptions as exc:
                raise UserError(f"road context: SUMO did not give its net-file option ({' '.join(str(exc).split())})") from None
            if not Path(net).is_file():
                raise UserError(f"road context: the simulation's network {net!r} is not a readable file")
            self.road_network = RoadNetwork(net)
            self.road_network.set_stops(self._read_stops(module))
        return self

    def observe(self) -> Snapshot:
        """The agents present now, without a simulation step (for an :meth:`attach` handle).

        Departures are found by comparing ``getIDList()`` with the previous call (the caller
        may run several SUMO steps per tick, so SUMO's per-step departure lists are not enough).
        Raises :class:`UserError` when not called on a 0.4 s tick boundary.
        """
        m, tc = self._require(), self._tc
        try:
            now = float(m.simulation.getTime())
            vids = set(m.vehicle.getIDList())
            for vid in sorted(vids - self._known_vehicles):
                self._subscribe_vehicle(vid)
            for vid in self._known_vehicles - vids:
                self._vclass.pop(vid, None)
            self._known_vehicles = vids
            pids = set(m.person.getIDList())
            for pid in sorted(pids - self._known_persons):
                self._subscribe_person(pid)
            self._known_persons = pids
            teleported = set(m.simulation.getStartingTeleportIDList()) | set(m.simulation.getEndingTeleportIDList())
            wanted = (tc.VAR_POSITION, tc.VAR_SPEED, tc.VAR_ANGLE)
            vehicles = {k: r for k, r in m.vehicle.getAllSubscriptionResults().items() if all(w in r for w in wanted)}
            persons = {k: r for k, r in m.person.getAllSubscriptionResults().items() if all(w in r for w in wanted)}
        except self._exceptions as exc:
            raise UserError(f"SUMO call failed: {' '.join(str(exc).split())}") from None
        ticks = (now - self._t0) / TICK_SECONDS
        tick = int(round(ticks))
        if abs(ticks - tick) > 1e-6:
            raise UserError(
                f"observe() at t={now:g} s: call it every 0.4 s of simulated time (started at t={self._t0:g} s)"
            )
        self._tick = tick
        self.teleport_count += len(teleported)
        rows = self._rows(vehicles, persons)
        try:
            lanes = self._read_lanes(m, rows[0], now) if self.road_network is not None else None
        except self._exceptions as exc:
            raise UserError(f"SUMO call failed: {' '.join(str(exc).split())}") from None
        return self._snapshot(now, *rows, teleported, lanes)

    # ----------------------------------------------------------------- lifecycle

    @property
    def net_file(self) -> Path:
        """The network file named by the config (absolute path)."""
        return self.info.net_file

    @property
    def module(self) -> Any:
        """The underlying ``libsumo`` module or TraCI connection (for advanced use)."""
        return self._require()

    @property
    def running(self) -> bool:
        """True between :meth:`start` and :meth:`close`."""
        return self._module is not None

    def command(self) -> list[str]:
        """The SUMO command line this simulator starts (without the error log)."""
        binary = sumo_binary("sumo-gui" if self.config.gui else "sumo")
        config = self.output_plan.config if self.output_plan is not None and self.output_plan.config else self.info.path
        cmd = [binary, "-c", str(config), "--step-length", repr(self.step_length)]  # a gzipped config: its plain copy
        cmd += ["--no-step-log", "true"]
        if self.config.seed is not None:
            cmd += ["--seed", str(int(self.config.seed))]
        if self.config.gui:
            cmd += ["--start", "true", "--quit-on-end", "true"]
        return cmd + _without_outputs(self.config.extra_args)

    def start(self) -> Simulator:
        """Start SUMO; raises :class:`UserError` when SUMO rejects the input."""
        if self._module is not None:
            raise UserError("simulation already started")
        if self.step_overridden and self.config.step_length is None:
            logger.warning(
                "%s: step length %g s does not divide %g s; running with --step-length %g",
                self.info.path,
                self.info.step_length,
                TICK_SECONDS,
                self.step_length,
            )
        fd, self._error_log = tempfile.mkstemp(prefix="sfem_sumo_", suffix=".log")
        os.close(fd)
        out_dir = self.config.output_dir
        if out_dir is None:  # outputs switched off: a private folder, removed by close()
            self._temp_outputs = out_dir = tempfile.mkdtemp(prefix="sfem_sumo_out_")
        self.output_plan = plan_outputs(self.info, Path(out_dir))
        for what, original, dest in self.output_plan.redirected:
            logger.info("SUMO output %s %r -> %s", what, original, dest if self._temp_outputs is None else "(off)")
        cmd = self.command() + list(self.output_plan.args) + ["--error-log", self._error_log]
        if self.config.backend == "libsumo":
            module = _import_libsumo()
            import traci.constants as tc  # plain constants, no connection

            self._exceptions = (module.TraCIException, module.FatalTraCIError)
            captured = self._error_log + ".stderr"
            try:
                with _stderr_to(captured):
                    module.start(cmd)
            except self._exceptions as exc:
                try:
                    module.close()
                except self._exceptions:
                    pass
                error = self._error("SUMO could not start", exc, _read(captured))
                self.close()  # temporary files and folders
                raise error from None
            finally:
                text = _read(captured)
                Path(captured).unlink(missing_ok=True)
            for line in text.splitlines():  # pass SUMO's load-time warnings on
                if line.strip() and not line.startswith("Error"):
                    print(line, file=sys.stderr)
            self._module = module
            self._getters = bool(self.config.libsumo_getters)
        else:
            import traci  # lazy on purpose
            import traci.constants as tc

            self._exceptions = (traci.TraCIException, traci.FatalTraCIError)
            label = f"sfem_sumo_{id(self)}"
            captured = self._error_log + ".stderr"  # the SUMO process keeps this as its stderr
            proc = None
            try:
                with _stderr_to(captured):
                    # SUMO started here and connected to with its process known: a SUMO that exits
                    # (bad input) fails at once, one still loading a big network is waited for
                    # (up to a minute); traci.start would relaunch a failing SUMO on every retry
                    from sumolib.miscutils import getFreeSocketPort

                    port = getFreeSocketPort()
                    proc = subprocess.Popen(cmd + ["--remote-port", str(port)])
                    traci.init(port, numRetries=60, label=label, proc=proc, doSwitch=False)
            except self._exceptions as exc:
                if proc is not None and proc.poll() is None:  # never answered: do not leave it running
                    proc.kill()
                    proc.wait()
                error = self._error("SUMO could not start", exc, _read(captured))
                self.close()
                raise error from None
            self._module = traci.getConnection(label)
        self._tc = tc
        self._tick = -1
        self._t0 = float(self._module.simulation.getTime())
        if self.config.road_context and self.road_network is None:
            self.road_network = RoadNetwork(self.info.net_file)
        if self.road_network is not None:
            self.road_network.set_stops(self._read_stops(self._module))
        try:
            self._module.simulation.subscribe(
                [
                    tc.VAR_DEPARTED_VEHICLES_IDS,
                    tc.VAR_ARRIVED_VEHICLES_IDS,
                    tc.VAR_DEPARTED_PERSONS_IDS,
                    tc.VAR_TELEPORT_STARTING_VEHICLES_IDS,
                    tc.VAR_TELEPORT_ENDING_VEHICLES_IDS,
                ]
            )
            for vid in self._module.vehicle.getIDList():
                self._subscribe_vehicle(vid)
            for pid in self._module.person.getIDList():
                self._subscribe_person(pid)
        except self._exceptions as exc:
            self.close()
            raise self._error("SUMO failed after start", exc) from None
        return self

    def close(self) -> None:
        """End the simulation (safe to call twice)."""
        module, self._module = self._module, None
        if module is not None and not self._attached:  # an attached simulation is the caller's
            try:
                module.close()
            except self._exceptions:
                pass
        if self._error_log:
            Path(self._error_log).unlink(missing_ok=True)
            Path(self._error_log + ".stderr").unlink(missing_ok=True)
            self._error_log = None
        if self._temp_outputs:
            shutil.rmtree(self._temp_outputs, ignore_errors=True)
            self._temp_outputs = None
        self._vclass.clear()
        self._tracks.clear()

    def __enter__(self) -> Simulator:
        return self.start()

    def __exit__(self, *exc_info) -> None:
        self.close()

    # ----------------------------------------------------------------- state

    @property
    def time(self) -> float:
        """Current simulation time in seconds."""
        return float(self._call(lambda m: m.simulation.getTime()))

    @property
    def tick(self) -> int:
        """Index of the last tick taken (-1 before the first :meth:`step`)."""
        return self._tick

    @property
    def min_expected_number(self) -> int:
        """Agents running or still to come (SUMO's ``getMinExpectedNumber``)."""
        return int(self._call(lambda m: m.simulation.getMinExpectedNumber()))

    @property
    def is_over(self) -> bool:
        """True when no agent is left or expected, or the config's end time is reached."""
        if self.info is not None and self.info.end is not None and self.time >= self.info.end - 1e-9:
            return True
        return self.min_expected_number <= 0

    @property
    def skipped_by_vclass(self) -> dict[str, int]:
        """Distinct agents skipped so far because their vClass has no class id."""
        return dict(self._skipped)

    @property
    def skipped(self) -> list[dict]:
        """What was skipped and why: ``[{"vclass", "agents", "reason"}]`` (for the run folder)."""
        return [{"vclass": v, "agents": n, "reason": sumo_skip_reason(v)} for v, n in sorted(self._skipped.items())]

    # ----------------------------------------------------------------- stepping

    def step(self) -> Snapshot:
        """Advance one tick (0.4 s) and return the agents present after it."""
        module = self._require()
        tc = self._tc
        teleported: set[str] = set()
        clock = self.stage_clock
        clock.start()
        try:
            # One call runs all SUMO steps of the tick; SUMO collects the departed/arrived/
            # teleport lists over the whole call and updates subscriptions once at its end.
            target = self._t0 + (self._tick + 2) * TICK_SECONDS
            module.simulationStep(round(target, 6) if self.substeps > 1 else 0.0)
            clock.mark("sumo")
            events = module.simulation.getSubscriptionResults()
            for vid in events.get(tc.VAR_DEPARTED_VEHICLES_IDS, ()):
                self._subscribe_vehicle(vid)
            for pid in events.get(tc.VAR_DEPARTED_PERSONS_IDS, ()):
                self._subscribe_person(pid)
            for vid in events.get(tc.VAR_ARRIVED_VEHICLES_IDS, ()):
                self._vclass.pop(vid, None)
            teleported.update(events.get(tc.VAR_TELEPORT_STARTING_VEHICLES_IDS, ()))
            teleported.update(events.get(tc.VAR_TELEPORT_ENDING_VEHICLES_IDS, ()))
            if self._getters:
                rows = self._read_with_getters(module)
            else:
                rows = self._rows(module.vehicle.getAllSubscriptionResults(), module.person.getAllSubscriptionResults())
            now = float(module.simulation.getTime())
            lanes = self._read_lanes(module, rows[0], now) if self.road_network is not None else None
        except self._exceptions as exc:
            raise self._error("SUMO failed during the simulation", exc) from None
        self._tick += 1
        self.teleport_count += len(teleported)
        clock.mark("read")
        snap = self._snapshot(now, *rows, teleported, lanes)
        clock.mark("snapshot")
        return snap

    def _rows(self, vehicles: dict, persons: dict) -> tuple[list[str], list[str], list[tuple]]:
        """The agents from subscription results: vehicle ids, walking person ids (both sorted:
        track ids do not depend on the backend's result order) and their (x, y, speed, angle)
        rows, vehicles first."""
        tc = self._tc
        pos, spd, ang = tc.VAR_POSITION, tc.VAR_SPEED, tc.VAR_ANGLE
        vclass = self._vclass
        vids = [v for v in sorted(vehicles) if v in vclass]
        pids = [p for p in sorted(persons) if not persons[p].get(tc.VAR_VEHICLE)]  # not riding
        rows = [(*(r := vehicles[v])[pos][:2], r[spd], r[ang]) for v in vids]
        rows += [(*(r := persons[p])[pos][:2], r[spd], r[ang]) for p in pids]
        return vids, pids, rows

    def _read_with_getters(self, module) -> tuple[list[str], list[str], list[tuple]]:
        """:meth:`_rows` from libsumo's getters (no per-agent subscriptions)."""
        V, P = module.vehicle, module.person
        vclass = self._vclass
        vids = [v for v in sorted(V.getIDList()) if v in vclass]
        pids = [p for p in sorted(P.getIDList()) if not P.getVehicle(p)]  # not riding
        rows = [(*V.getPosition(v), V.getSpeed(v), V.getAngle(v)) for v in vids]
        rows += [(*P.getPosition(p), P.getSpeed(p), P.getAngle(p)) for p in pids]
        return vids, pids, rows

    def _read_stops(self, module) -> list[tuple[str, float, float]]:
        """The loaded public-transport stops as (lane, start, end): kerb infrastructure for road context."""
        S = module.busstop
        try:
            return [(S.getLaneID(s), float(S.getStartPos(s)), float(S.getEndPos(s))) for s in S.getIDList()]
        except self._exceptions:
            return []

    def _read_lanes(self, module, vids: list[str], now: float) -> dict:
        """The vehicles' lanes, lane positions and signals, and the traffic lights' states (road context)."""
        V, T = module.vehicle, module.trafficlight
        net = self.road_network
        return {
            "lane_ids": [V.getLaneID(v) for v in vids],
            "lane_pos": np.fromiter((V.getLanePosition(v) for v in vids), np.float64, len(vids)),
            "signals": np.fromiter((V.getSignals(v) for v in vids), np.int64, len(vids)),
            "tls_states": [T.getRedYellowGreenState(t) for t in net.tls_ids],
            "tls_switch_s": np.fromiter((T.getNextSwitch(t) - now for t in net.tls_ids), np.float64, len(net.tls_ids)),
        }

    def _road(self, lanes: dict, n_rows: int, table: np.ndarray, is_person: np.ndarray):
        """The road context of all rows (vehicles first, as read), before the validity filter."""
        nv = len(lanes["lane_ids"])
        lane_ids = lanes["lane_ids"] + [""] * (n_rows - nv)
        pos = np.zeros(n_rows)
        pos[:nv] = lanes["lane_pos"]
        sig = np.zeros(n_rows, np.int64)
        sig[:nv] = lanes["signals"]
        return self.road_network.context(lane_ids, pos, table[:, :2], table[:, 2], is_person, sig,
                                         lanes["tls_states"], lanes["tls_switch_s"])

    def _snapshot(self, now: float, vids: list[str], pids: list[str], rows: list[tuple], teleported: set[str],
                  lanes: dict | None = None) -> Snapshot:
        vclass = self._vclass
        table = np.array(rows, dtype=np.float64).reshape(-1, 4)  # (N, 4) x, y, speed, angle
        class_id = np.full(len(rows), PEDESTRIAN, dtype=np.int64)
        class_id[: len(vids)] = np.fromiter(map(vclass.__getitem__, vids), np.int64, len(vids))
        is_person = np.zeros(len(rows), dtype=bool)
        is_person[len(vids) :] = True
        ids = np.asarray(vids + pids, dtype=object)
        road = self._road(lanes, len(rows), table, is_person) if lanes is not None else None
        valid = table[:, 0] > _INVALID_COORD  # teleporting / off the network: left out
        if not valid.all():
            table, class_id, is_person, ids = table[valid], class_id[valid], is_person[valid], ids[valid]
            road = road.take(valid) if road is not None else None
        keys = list(zip(is_person.tolist(), ids.tolist(), strict=True))
        n = len(keys)
        # continue a track when the agent was there last tick, did not teleport and did not jump
        row = np.fromiter(map(self._tracks.get, keys, itertools.repeat(-1)), np.int64, n)  # (N,) -1: new
        prev = np.where((row >= 0)[:, None], self._track_rows[np.maximum(row, 0)] if len(self._track_rows)
                        else np.nan, np.array([-1.0, np.nan, np.nan]))  # (N, 3) track id, x, y
        d2 = ((table[:, :2] - prev[:, 1:3]) ** 2).sum(axis=1)  # NaN (no previous) compares False
        limit = np.where(is_person, self.config.person_jump_limit_m, self.config.jump_limit_m)
        keep = d2 <= limit**2  # (N,)
        if teleported:
            keep &= ~np.array([not p and a in teleported for p, a in keys], dtype=bool)
        track_ids = prev[:, 0].astype(np.int64)
        fresh = np.flatnonzero(~keep)
        track_ids[fresh] = np.arange(self._next_track, self._next_track + len(fresh))
        self._next_track += len(fresh)
        self._tracks = dict(zip(keys, range(n)))
        self._track_rows = np.column_stack([track_ids, table[:, :2]])  # (N, 3)
        order = np.argsort(track_ids, kind="stable")
        return Snapshot(
            time=now,
            tick=self._tick,
            agent_ids=ids[order],
            is_person=is_person[order],
            track_ids=track_ids[order],
            xy=table[order, 0:2],
            speed=table[order, 2],
            heading=table[order, 3],
            class_id=class_id[order],
            teleported=tuple(sorted(teleported)),
            skipped_by_vclass=dict(self._skipped),
            road=road.take(order) if road is not None else None,
        )

    def _subscribe_vehicle(self, vid: str) -> None:
        vclass = self._module.vehicle.getVehicleClass(vid)  # once per departure
        cid = sumo_class_id(vclass)
        if cid is None:
            if vid not in self._skipped_ids:
                self._skipped_ids.add(vid)
                self._skipped[vclass] = self._skipped.get(vclass, 0) + 1
            return
        tc = self._tc
        if not self._getters:
            try:
                self._module.vehicle.subscribe(vid, [tc.VAR_POSITION, tc.VAR_SPEED, tc.VAR_ANGLE])
            except self._exceptions:  # left again within the same step
                return
        self._vclass[vid] = cid

    def _subscribe_person(self, pid: str) -> None:
        if self._getters:  # read with the getters each tick
            return
        tc = self._tc
        try:
            self._module.person.subscribe(
                pid, [tc.VAR_POSITION, tc.VAR_SPEED, tc.VAR_ANGLE, tc.VAR_VEHICLE]
            )
        except self._exceptions:
            pass

    # ----------------------------------------------------------------- acting on vehicles

    def slow_down(self, vehicle_id: str, speed: float, duration: float) -> bool:
        """Brake a vehicle towards ``speed`` (m/s) over ``duration`` s (TraCI ``vehicle.slowDown``;
        no harder than its vType's ``decel``). When the ramp is over SUMO's driver model takes
        over again: :meth:`set_speed` holds a speed. False when the vehicle is gone."""

        def act(module):
            module.vehicle.slowDown(vehicle_id, float(speed), float(duration))

        return self._vehicle_call(act)

    def set_speed(self, vehicle_id: str, speed: float) -> bool:
        """Hold a vehicle at ``speed`` m/s (TraCI ``setSpeed``); -1 gives control back to SUMO."""
        return self._vehicle_call(lambda m: m.vehicle.setSpeed(vehicle_id, float(speed)))

    def release(self, vehicle_id: str) -> bool:
        """End :meth:`slow_down` / :meth:`set_speed`: SUMO's driver model decides again."""
        return self.set_speed(vehicle_id, -1.0)

    def vehicle_lane(self, vehicle_id: str) -> str | None:
        """The lane a vehicle is on (TraCI ``vehicle.getLaneID``; ids of lanes inside a junction
        start with ``:``), or ``None`` when it is gone."""
        module = self._require()
        try:
            return str(module.vehicle.getLaneID(vehicle_id))
        except self._exceptions:
            return None

    def lane_end_distance(self, vehicle_id: str) -> tuple[str, float] | None:
        """(lane id, metres left to the end of that lane) of a vehicle (TraCI ``getLaneID``,
        ``getLanePosition``, ``lane.getLength``; a lane ends at a junction, so this is the
        distance to the stop line, unless the lane id starts with ``:`` and the vehicle is
        already inside the junction), or ``None`` when it is gone."""
        module = self._require()
        try:
            lane = str(module.vehicle.getLaneID(vehicle_id))
            return lane, float(module.lane.getLength(lane)) - float(module.vehicle.getLanePosition(vehicle_id))
        except self._exceptions:
            return None

    def set_vehicle_parameter(self, vehicle_id: str, key: str, value: str) -> bool:
        """``vehicle.setParameter`` (e.g. ``junctionModel.jmIgnoreFoeProb``); False when gone."""
        return self._vehicle_call(lambda m: m.vehicle.setParameter(vehicle_id, key, str(value)))

    def set_speed_mode(self, vehicle_id: str, mode: int) -> bool:
        """TraCI ``vehicle.setSpeedMode`` (bit field; 31 is SUMO's default); False when gone."""
        return self._vehicle_call(lambda m: m.vehicle.setSpeedMode(vehicle_id, int(mode)))

    def vehicle_types(self, vclasses: tuple[str, ...]) -> list[str]:
        """Ids of the loaded vehicle types whose vClass is one of ``vclasses`` (persons' too)."""
        return self._call(lambda m: [t for t in m.vehicletype.getIDList() if m.vehicletype.getVehicleClass(t) in vclasses])

    def _vehicle_call(self, fn) -> bool:
        module = self._require()
        try:
            fn(module)
        except self._exceptions:  # the vehicle left the network meanwhile
            return False
        return True

    # ----------------------------------------------------------------- drawing (GUI)

    def draw_polyline(
        self,
        polyline_id: str,
        xy: np.ndarray,
        color: tuple[int, int, int, int] | tuple[int, int, int] = (255, 0, 0, 255),
        line_width: float = 0.3,
        layer: int = 100,
    ) -> None:
        """Draw (or replace) an open polyline through (K, 2) points in metres."""
        shape = [(float(x), float(y)) for x, y in np.asarray(xy, dtype=np.float64).reshape(-1, 2)]
        color = tuple(int(c) for c in color) + ((255,) if len(color) == 3 else ())

        def draw(module):
            if polyline_id in module.polygon.getIDList():
                module.polygon.setShape(polyline_id, shape)
                module.polygon.setColor(polyline_id, color)
            else:
                module.polygon.add(
                    polyline_id, shape, color, fill=False, layer=layer, lineWidth=line_width
                )

        self._call(draw)

    def remove_polyline(self, polyline_id: str) -> None:
        """Remove a polyline drawn by :meth:`draw_polyline` (no error when absent)."""

        def remove(module):
            if polyline_id in module.polygon.getIDList():
                module.polygon.remove(polyline_id)

        self._call(remove)

    # ----------------------------------------------------------------- helpers

    def _require(self) -> Any:
        if self._module is None:
            raise UserError("simulation not started (call start() or use 'with Simulator(...)')")
        return self._module

    def _call(self, fn):
        module = self._require()
        try:
            return fn(module)
        except self._exceptions as exc:
            raise self._error("SUMO call failed", exc) from None

    def _error(self, what: str, exc: BaseException, extra: str = "") -> UserError:
        messages = _sumo_errors(_read(self._error_log), extra)
        if not messages and self.config.backend == "traci" and self._error_log:
            # the SUMO process may still be starting or writing its messages while it quits (an
            # option error goes to its stderr, captured beside the error log)
            deadline = time.monotonic() + 10.0
            while not messages and time.monotonic() < deadline:
                time.sleep(0.05)
                messages = _sumo_errors(_read(self._error_log), _read(self._error_log + ".stderr"))
        text = "; ".join(messages) if messages else " ".join(str(exc).split())
        if not text:
            text = type(exc).__name__
        text = " ".join(text.split())  # one line
        if what != "SUMO could not start":
            self.close()
        name = self.info.path.name if self.info is not None else "SUMO"
        return UserError(f"{name}: {what}: {text}")


def _exceptions_of(module: Any) -> tuple[type[BaseException], ...]:
    """TraCI's exception classes as ``module`` (libsumo, traci or a connection) raises them."""
    found = tuple(e for e in (getattr(module, "TraCIException", None), getattr(module, "FatalTraCIError", None)) if e)
    if found:
        return found
    import traci.exceptions as te

    return (te.TraCIException, te.FatalTraCIError)


