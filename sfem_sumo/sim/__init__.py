"""The simulator interface: the only code in the project that talks to SUMO.

``libsumo``/``traci`` are imported lazily when a simulation starts, never at package import.

Public API:

- :class:`SimConfig` - frozen run configuration (config file, backend, GUI, step length, seed);
- :class:`Simulator` - the handle: ``start``/``step``/``close``, context manager;
- :class:`Snapshot` - one 0.4 s tick as numpy arrays;
- :class:`HistoryBuffer` / :class:`History` - per-track position history;
- :func:`read_sumocfg`, :data:`TICK_SECONDS`, :func:`sumo_binary`, :func:`sumo_version`.
"""

from sfem_sumo.sim.config import (
    TICK_SECONDS,
    SimConfig,
    SumoCfgInfo,
    divides_tick,
    read_sumocfg,
    resolve_step_length,
)
from sfem_sumo.sim.environment import sumo_binary, sumo_home, sumo_tools_dir, sumo_version
from sfem_sumo.sim.history import History, HistoryBuffer
from sfem_sumo.sim.simulator import Simulator
from sfem_sumo.sim.snapshot import Snapshot

__all__ = [
    "TICK_SECONDS",
    "History",
    "HistoryBuffer",
    "SimConfig",
    "Simulator",
    "Snapshot",
    "SumoCfgInfo",
    "divides_tick",
    "read_sumocfg",
    "resolve_step_length",
    "sumo_binary",
    "sumo_home",
    "sumo_tools_dir",
    "sumo_version",
]
