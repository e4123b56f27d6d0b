"""Simulator configuration and the parts of a ``.sumocfg`` that the project needs.

All simulation in this project ticks every :data:`TICK_SECONDS` (0.4 s) of simulated time, the
sampling interval of the trajectory model. SUMO's own step length must divide it.
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path

from sfem_sumo.errors import UserError

#: Simulated seconds per tick (one frame of the trajectory data).
TICK_SECONDS: float = 0.4

BACKENDS = ("libsumo", "traci")


@dataclass(frozen=True)
class SimConfig:
    """How to run one SUMO simulation.

    Attributes:
        sumocfg: path of the ``.sumocfg`` file.
        backend: ``"libsumo"`` (in-process, fast, default) or ``"traci"`` (socket; required for
            ``sumo-gui``).
        gui: run ``sumo-gui`` instead of ``sumo`` (TraCI backend only).
        step_length: SUMO step length in seconds; must divide 0.4 s. ``None`` keeps the config's
            step length when it divides 0.4 s, else uses 0.4 s (with a warning).
        seed: SUMO's random seed (``--seed``); ``None`` keeps SUMO's default.
        extra_args: further SUMO command-line arguments, e.g. ``("--no-warnings", "true")``.
        jump_limit_m: a vehicle moving more than this within one tick jumped (teleport) and
            starts a new track. Default 25 m per 0.4 s tick = 62.5 m/s (225 km/h).
        person_jump_limit_m: the same for walking persons. Default 3 m per tick = 7.5 m/s (a
            sprint); SUMO moves a person who reaches a bus stop onto the stop's waiting spot,
            often several metres away, and that waiting spot starts a new track.
    """

    sumocfg: str | Path
    backend: str = "libsumo"
    gui: bool = False
    step_length: float | None = None
    seed: int | None = None
    extra_args: tuple[str, ...] = ()
    jump_limit_m: float = 25.0
    person_jump_limit_m: float = 3.0

    def __post_init__(self):
        if self.backend not in BACKENDS:
            raise UserError(f"unknown SUMO backend {self.backend!r}; expected one of {BACKENDS}")
        if self.gui and self.backend != "traci":
            raise UserError("sumo-gui needs the TraCI backend (backend='traci')")
        if self.step_length is not None and not divides_tick(self.step_length):
            raise UserError(
                f"step length {self.step_length} s cannot tick at {TICK_SECONDS} s "
                f"(it must divide {TICK_SECONDS} s, e.g. 0.1, 0.2 or 0.4)"
            )
        object.__setattr__(self, "extra_args", tuple(str(a) for a in self.extra_args))


def divides_tick(step_length: float) -> bool:
    """True when ``step_length`` (s) is positive and a whole number of steps make 0.4 s."""
    if not (step_length > 0 and math.isfinite(step_length)):
        return False
    ratio = TICK_SECONDS / step_length
    return abs(ratio - round(ratio)) < 1e-6 and round(ratio) >= 1


@dataclass(frozen=True)
class SumoCfgInfo:
    """What the project reads from a ``.sumocfg`` (paths absolute).

    Attributes:
        path: the config file.
        net_file: the network file.
        route_files: route/demand files (may be empty).
        additional_files: additional files (bus stops, ...).
        step_length: the config's step length in seconds (SUMO's default 1 s when absent).
        begin: simulation begin time (s), default 0.
        end: simulation end time (s) or ``None`` when not set.
    """

    path: Path
    net_file: Path
    route_files: tuple[Path, ...]
    additional_files: tuple[Path, ...]
    step_length: float
    begin: float
    end: float | None


def _value(root: ET.Element, names: tuple[str, ...]) -> str | None:
    for element in root.iter():
        if element.tag in names and "value" in element.attrib:
            return element.attrib["value"]
    return None


def _float(path: Path, name: str, text: str | None, default: float | None) -> float | None:
    if text is None:
        return default
    try:
        return float(text)
    except ValueError:
        raise UserError(f"{path}: {name} {text!r} is not a number") from None


def read_sumocfg(path: str | Path) -> SumoCfgInfo:
    """Parse a ``.sumocfg``; raises :class:`UserError` for a missing or malformed file or net."""
    path = Path(path)
    if not path.is_file():
        raise UserError(f"{path}: no such SUMO config file")
    try:
        root = ET.parse(path).getroot()
    except ET.ParseError as exc:
        raise UserError(f"{path}: malformed XML ({exc})") from None
    if root.tag != "configuration":
        raise UserError(f"{path}: not a SUMO config (root element <{root.tag}>, expected <configuration>)")
    base = path.parent

    def files(names: tuple[str, ...]) -> tuple[Path, ...]:
        text = _value(root, names)
        if not text:
            return ()
        return tuple((base / p.strip()).resolve() for p in text.split(",") if p.strip())

    nets = files(("net-file", "sumo-net-file"))
    if not nets:
        raise UserError(f"{path}: no <net-file> given")
    net = nets[0]
    if not net.is_file():
        raise UserError(f"{path}: net file {net} does not exist")
    routes = files(("route-files",))
    additionals = files(("additional-files",))
    for f in routes + additionals:
        if not f.is_file():
            raise UserError(f"{path}: input file {f} does not exist")
    return SumoCfgInfo(
        path=path.resolve(),
        net_file=net,
        route_files=routes,
        additional_files=additionals,
        step_length=_float(path, "step-length", _value(root, ("step-length",)), 1.0),
        begin=_float(path, "begin", _value(root, ("begin",)), 0.0),
        end=_float(path, "end", _value(root, ("end",)), None),
    )


def resolve_step_length(config: SimConfig, info: SumoCfgInfo) -> tuple[float, bool]:
    """SUMO step length to run with, and whether it overrides the config's own.

    The user's choice (``config.step_length``) wins; otherwise the config's step length is kept
    when it divides 0.4 s, else 0.4 s is used.
    """
    if config.step_length is not None:
        return float(config.step_length), not math.isclose(config.step_length, info.step_length)
    if divides_tick(info.step_length):
        return info.step_length, False
    return TICK_SECONDS, True
