"""Simulator configuration and the parts of a ``.sumocfg`` that the project needs.

All simulation in this project ticks every :data:`TICK_SECONDS` (0.4 s) of simulated time, the
sampling interval of the trajectory model. SUMO's own step length must divide it.
"""

from __future__ import annotations

import gzip
import math
import re
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path

from sfem_sumo.constants import TICK_SECONDS  # noqa: F401 - simulated seconds per tick, re-exported here
from sfem_sumo.errors import UserError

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
        extra_args: further SUMO command-line arguments, e.g. ``("--no-warnings", "true")``;
            inputs given here (``-n``, ``-a``, ``--end`` ...) are read as SUMO reads them.
        output_dir: folder for every output the scenario names (tripinfo, log, detector
            files, ...; see :func:`plan_outputs`); ``None`` switches them off (a private
            temporary folder, removed when the simulation closes).
        jump_limit_m: a vehicle moving more than this within one tick jumped (teleport) and
            starts a new track. Default 25 m per 0.4 s tick = 62.5 m/s (225 km/h).
        person_jump_limit_m: the same for walking persons. Default 3 m per tick = 7.5 m/s (a
            sprint); SUMO moves a person who reaches a bus stop onto the stop's waiting spot,
            often several metres away, and that waiting spot starts a new track.
        libsumo_getters: with libsumo, read the agents each tick with its getters instead of
            per-agent subscriptions (the same snapshots; SUMO's step is 2-5 ms faster at 660
            agents without the subscriptions to update). TraCI always subscribes: a getter
            there is a socket round trip.
        road_context: read each tick's observable road context (lanes, continuations, signals,
            blinkers, leaders; :mod:`sfem_sumo.sim.road`) into :attr:`Snapshot.road`.
    """

    sumocfg: str | Path
    backend: str = "libsumo"
    gui: bool = False
    step_length: float | None = None
    seed: int | None = None
    extra_args: tuple[str, ...] = ()
    jump_limit_m: float = 25.0
    person_jump_limit_m: float = 3.0
    output_dir: str | Path | None = None
    libsumo_getters: bool = True
    road_context: bool = False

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
    """True when ``step_length`` (s) is at least SUMO's 1 ms time resolution and a whole number of
    steps make 0.4 s."""
    if not (step_length >= 0.001 and math.isfinite(step_length)):
        return False
    ratio = TICK_SECONDS / step_length
    return abs(ratio - round(ratio)) < 1e-6 and round(ratio) >= 1


@dataclass(frozen=True)
class SumoCfgInfo:
    """What the project reads from a ``.sumocfg`` and the command line (paths absolute).

    Attributes:
        path: the config file.
        net_file: the network file.
        route_files: route/demand files (may be empty).
        additional_files: additional files (bus stops, detectors, ...).
        step_length: the step length in seconds (SUMO's default 1 s when absent).
        begin: simulation begin time (s), default 0.
        end: simulation end time (s) or ``None`` when not set.
        options: every option of the config as ``(name, value)`` in file order, command-line
            options given to :func:`read_sumocfg` after them (later ones win, as in SUMO).
        option_dirs: the folder each of ``options`` is relative to (the config's for its own
            options, the working directory for command-line ones), in the same order.
    """

    path: Path
    net_file: Path
    route_files: tuple[Path, ...]
    additional_files: tuple[Path, ...]
    step_length: float
    begin: float
    end: float | None
    options: tuple[tuple[str, str], ...] = ()
    option_dirs: tuple[Path, ...] = ()

    def option(self, name: str) -> str | None:
        """The last value given for option ``name`` (long name without dashes), or ``None``."""
        found = None
        for key, value in self.options:
            if key == name:
                found = value
        return found

    def option_dir(self, name: str) -> Path:
        """The folder the last value of option ``name`` is relative to (the config's by default)."""
        found = self.path.parent
        for (key, _), folder in zip(self.options, self.option_dirs):
            if key == name:
                found = Path(folder)
        return found


#: Root elements ``sumo -c`` accepts (``<sumoConfiguration>`` is what ``sumo --save-configuration``
#: and many published scenarios write).
CONFIG_ROOTS = ("configuration", "sumoConfiguration")

#: SUMO's one-letter option abbreviations that name inputs this project reads.
_SHORT_OPTIONS = {"c": "configuration-file", "n": "net-file", "r": "route-files", "a": "additional-files",
                  "b": "begin", "e": "end", "l": "log", "C": "save-configuration"}
_ALIASES = {"sumo-net-file": "net-file", "additional": "additional-files", "routes": "route-files",
            "net": "net-file"}


def split_file_list(text: str) -> list[str]:
    """A SUMO file list: names separated by commas and/or white space (empty items dropped)."""
    return [p for p in re.split(r"[,\s]+", text.strip()) if p]


def _open_xml(path: Path) -> ET.Element:
    """The root of an XML file, gzipped or not (SUMO reads both)."""
    with open(path, "rb") as raw:
        gz = raw.read(2) == b"\x1f\x8b"
    try:
        if gz:
            with gzip.open(path, "rb") as fh:
                return ET.parse(fh).getroot()
        return ET.parse(path).getroot()
    except ET.ParseError as exc:
        raise UserError(f"{path}: malformed XML ({exc})") from None
    except (OSError, EOFError) as exc:  # a truncated or corrupt .gz
        raise UserError(f"{path}: cannot be read ({' '.join(str(exc).split())})") from None


#: root elements of the other SUMO files, a net file named by mistake (routes, additional, config, ...)
_NOT_NETWORKS = frozenset({"routes", "additional", "configuration", "sumoConfiguration", "netconvertConfiguration",
                           "edges", "nodes", "connections", "types", "tlLogics", "meandata", "tripinfos", "fcd-export"})


def _root_tag(path: Path) -> tuple[str | None, str | None]:
    """The root element's name of an XML file (gzipped or not), read without parsing the rest, or
    what is wrong with the file: ``(name, None)`` or ``(None, problem)``."""
    try:
        with open(path, "rb") as raw:
            gz = raw.read(2) == b"\x1f\x8b"
        with (gzip.open(path, "rb") if gz else open(path, "rb")) as fh:
            for _, element in ET.iterparse(fh, events=("start",)):
                return _local(element.tag), None
    except ET.ParseError as exc:
        return None, f"malformed XML: {exc}"
    except (OSError, EOFError) as exc:
        return None, f"cannot be read: {' '.join(str(exc).split())}"
    return None, "no root element"


def _local(tag: str) -> str:
    return tag.rsplit("}", 1)[-1] if isinstance(tag, str) else ""


def config_options(path: Path) -> list[tuple[str, str]]:
    """Every ``<option value="..."/>`` of a SUMO config in file order (section elements skipped)."""
    root = _open_xml(path)
    if _local(root.tag) not in CONFIG_ROOTS:
        raise UserError(
            f"{path}: not a SUMO config (root element <{_local(root.tag)}>, expected <configuration> "
            "or <sumoConfiguration>)"
        )
    found = []
    for element in root.iter():
        if element is root:
            continue
        name = _local(element.tag)
        if "value" in element.attrib:
            found.append((_ALIASES.get(name, name), element.attrib["value"]))
        elif len(element) == 0 and (element.text or "").strip():  # <net-file>x.net.xml</net-file>
            found.append((_ALIASES.get(name, name), element.text.strip()))
    return found


def command_line_options(args: tuple[str, ...] | list[str]) -> list[tuple[str, str]]:
    """``("--end", "60", "-n", "x.net.xml", "--seed=3")`` -> ``[("end", "60"), ("net-file", ...), ...]``.

    Flags without a value (the next word is another option) get ``"true"``.
    """
    found = []
    args = list(args)
    i = 0
    while i < len(args):
        word = args[i]
        i += 1
        if not word.startswith("-") or word == "-":
            continue
        name = word.lstrip("-")
        value = None
        if "=" in name:
            name, value = name.split("=", 1)
        elif i < len(args) and not (args[i].startswith("-") and not _is_number(args[i])):
            value = args[i]
            i += 1
        if not word.startswith("--"):
            name = _SHORT_OPTIONS.get(name, name)
        found.append((_ALIASES.get(name, name), "true" if value is None else value))
    return found


def _float(path: Path, name: str, text: str | None, default: float | None) -> float | None:
    if text is None:
        return default
    try:
        value = float(text)
    except ValueError:
        raise UserError(f"{path}: {name} {text!r} is not a number") from None
    if not math.isfinite(value):
        raise UserError(f"{path}: {name} {text!r} is not a finite number")
    return value


def _is_number(text: str) -> bool:
    try:
        float(text)
    except ValueError:
        return False
    return True


def read_sumocfg(path: str | Path, extra_args: tuple[str, ...] | list[str] = ()) -> SumoCfgInfo:
    """Parse a ``.sumocfg`` and SUMO command-line options as ``sumo -c`` would.

    Both root names (``<configuration>``, ``<sumoConfiguration>``), gzipped files, paths relative
    to the config (command-line paths relative to the working directory), file lists separated by
    commas or spaces. ``extra_args`` (e.g. ``("--end", "300", "-a", "more.add.xml")``) override
    the config. Raises :class:`UserError` for a missing or malformed file, or a missing input.
    """
    path = Path(path)
    if not path.is_file():
        raise UserError(f"{path}: no such SUMO config file")
    base = path.parent
    options = [(k, v, base) for k, v in config_options(path)]
    options += [(k, v, Path.cwd()) for k, v in command_line_options(extra_args)]

    def last(name: str) -> tuple[str, Path] | None:
        hits = [(v, b) for k, v, b in options if k == name]
        return hits[-1] if hits else None

    def files(name: str) -> tuple[Path, ...]:
        hit = last(name)
        if hit is None:
            return ()
        return tuple((hit[1] / p).resolve() for p in split_file_list(hit[0]))

    nets = files("net-file")
    if not nets:
        raise UserError(f"{path}: no <net-file> given (in the config or as -n/--net-file)")
    net = nets[0]
    if not net.is_file():
        raise UserError(f"{path}: net file {net} does not exist")
    root, problem = _root_tag(net)
    if problem or root in _NOT_NETWORKS:
        raise UserError(f"{path}: net file {net} is not a SUMO network ({problem or f'root element <{root}>'}, "
                        "expected <net>)")
    routes = files("route-files")
    additionals = files("additional-files")
    for f in routes + additionals:
        if not f.is_file():
            raise UserError(f"{path}: input file {f} does not exist")

    def number(name: str, default):
        hit = last(name)
        return _float(path, name, None if hit is None else hit[0], default)

    given = [v for k, v in command_line_options(extra_args) if k == "step-length"]
    if given and not divides_tick(_float(path, "--step-length", given[-1], None)):
        raise UserError(f"--step-length {given[-1]} (in the SUMO options): SUMO's step must divide the model's "
                        f"{TICK_SECONDS} s tick, so that a tick is a whole number of steps (e.g. 0.1, 0.2 or 0.4)")

    return SumoCfgInfo(
        path=path.resolve(),
        net_file=net,
        route_files=routes,
        additional_files=additionals,
        step_length=number("step-length", 1.0),
        begin=number("begin", 0.0),
        end=number("end", None),
        options=tuple((k, v) for k, v, _ in options),
        option_dirs=tuple(b for _, _, b in options),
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


# ============================================================================ outputs

#: SUMO options that name a file SUMO writes (``sumo --help``, SUMO 1.2x). Each is redirected. All
#: take one file name (spaces and commas are part of it, as ``sumo -c`` reads it), but those of
#: :data:`OUTPUT_LISTS` and the prefix ``save-state.prefix``.
OUTPUT_OPTIONS = (
    "log", "message-log", "save-configuration", "save-template", "save-schema", "netstate-dump",
    "emission-output", "battery-output", "elechybrid-output", "chargingstations-output",
    "overheadwiresegments-output", "substations-output", "fcd-output", "person-fcd-output",
    "full-output", "queue-output", "vtk-output", "amitran-output", "summary-output",
    "person-summary-output", "tripinfo-output", "personinfo-output", "vehroute-output",
    "personroute-output", "link-output", "railsignal-block-output", "railsignal-vehicle-output",
    "bt-output", "lanechange-output", "stop-output", "collision-output", "edgedata-output",
    "lanedata-output", "statistic-output", "deadlock-output", "save-state.files",
    "save-state.prefix", "pedestrian.jupedsim.wkt", "pedestrian.jupedsim.py",
    "device.rerouting.output", "device.ssm.file", "device.toc.file",
    "device.taxi.dispatch-algorithm.output", "device.taxi.idle-algorithm.output",
    "gui-testing.setting-output",
)
#: output options that take a list of files (``FILE[]`` in ``sumo --help``).
OUTPUT_LISTS = ("save-state.files",)

#: additional-file elements and the attribute that names a file SUMO writes.
OUTPUT_ELEMENTS = {
    "e1Detector": "file", "inductionLoop": "file", "instantInductionLoop": "file",
    "e2Detector": "file", "laneAreaDetector": "file", "e3Detector": "file",
    "entryExitDetector": "file", "edgeData": "file", "laneData": "file", "edgeRelations": "file",
    "tazRelations": "file", "routeProbe": "file", "vTypeProbe": "file", "calibrator": "output",
    "laneCalibrator": "output", "timedEvent": "dest",
}

#: attributes of other elements that name a file SUMO *reads* (made absolute in a rewritten copy).
_INPUT_ATTRIBUTES = ("file", "href", "imgFile")


@dataclass(frozen=True)
class OutputPlan:
    """Where SUMO's outputs go for one job.

    Attributes:
        args: SUMO command-line options that put every output into the job's folder (the
            config's own output options, and ``--additional-files`` with rewritten copies of the
            additional files that name outputs).
        redirected: ``(what, as named by the scenario, where it is written now)`` per output.
        config: the config SUMO reads with ``-c``: the scenario's, or for a gzipped one (which
            SUMO 1.28 cannot read) a decompressed copy in the job's folder (:func:`plain_config`).
    """

    args: tuple[str, ...]
    redirected: tuple[tuple[str, str, str], ...]
    config: Path | None = None


def plan_outputs(info: SumoCfgInfo, out_dir: Path) -> OutputPlan:
    """Send every output the scenario names into ``out_dir`` (never beside the scenario).

    Config-level outputs (``tripinfo-output``, ``log``, ...) become options with paths inside
    ``out_dir``. SUMO's ``--output-prefix`` cannot do this for additional-file outputs: it is
    glued to the last path component of a name that SUMO has already resolved against the
    additional file's own folder. So an additional file with detector / meandata / probe
    outputs is copied into ``out_dir/inputs`` with those names pointing into ``out_dir`` and its
    relative input references made absolute; files without outputs are used as they are.
    Writes the copies (atomically); ``out_dir`` is created.

    Names as SUMO names them: an option that takes one file keeps its value whole (``trip
    info.xml`` is one file); each output keeps its path relative to the config's folder under
    ``out_dir`` (``a/out.xml`` and ``b/out.xml`` stay apart as ``out_dir/a/out.xml`` and
    ``out_dir/b/out.xml``; a ``..`` step becomes ``_up``, so nothing leaves ``out_dir``), and
    the folders are made, as SUMO does not make them.
    """
    out_dir = Path(out_dir).resolve()
    out_dir.mkdir(parents=True, exist_ok=True)
    config_dir = info.path.parent
    args: list[str] = []
    redirected: list[tuple[str, str, str]] = []

    def target(original: str, base: Path) -> str:
        return str(output_path(original, base, config_dir, out_dir))

    for name in OUTPUT_OPTIONS:
        value = info.option(name)
        if value is None or value.strip().lower() in ("", "false"):
            continue
        base = info.option_dir(name)
        if name == "save-state.prefix":
            dest = target(value if Path(value).name else str(Path(value) / "state"), base)
        elif name in OUTPUT_LISTS:
            dest = ",".join(target(v, base) for v in split_file_list(value))
        else:
            dest = target(value.strip(), base)
        args += [f"--{name}", dest]
        redirected.append((f"option {name}", value, dest))
    new_additionals = []
    changed = False
    for index, source in enumerate(info.additional_files):
        copy, found = _rewrite_additional(source, index, out_dir, lambda original, s=source: target(original, s.parent))
        redirected += found
        new_additionals.append(str(copy))
        changed |= copy != source
    if changed:
        args += ["--additional-files", ",".join(new_additionals)]
    return OutputPlan(tuple(args), tuple(redirected), plain_config(info.path, out_dir))


def _gzipped(path: Path) -> bool:
    with open(path, "rb") as raw:
        return raw.read(2) == b"\x1f\x8b"


def plain_config(path: Path, out_dir: Path) -> Path:
    """``path`` itself, or for a gzipped config (SUMO 1.28's ``-c`` reads only plain XML: "invalid
    multi-byte sequence") a decompressed copy in ``out_dir/inputs`` whose file names that exist
    relative to the config's folder are made absolute, so that the copy names the same files."""
    path = Path(path)
    if not _gzipped(path):
        return path
    from sfem_sumo import io

    root = _open_xml(path)
    base = path.parent

    def absolute(value: str) -> str:
        if (base / value).exists():
            return str((base / value).resolve())
        items = split_file_list(value)
        if items and all((base / item).exists() for item in items):
            return ",".join(str((base / item).resolve()) for item in items)
        return value

    for element in root.iter():
        if element is root:
            continue
        if "value" in element.attrib:
            element.attrib["value"] = absolute(element.attrib["value"])
        elif len(element) == 0 and (element.text or "").strip():
            element.text = absolute(element.text.strip())
    inputs = Path(out_dir) / "inputs"
    inputs.mkdir(parents=True, exist_ok=True)
    dest = inputs / (path.name.removesuffix(".gz") if path.name.endswith(".gz") else path.name)
    io.write_bytes(dest, ET.tostring(root, encoding="utf-8", xml_declaration=True))
    return dest


def output_path(original: str, base: Path, config_dir: Path, out_dir: Path) -> Path:
    """Where an output SUMO would write at ``base / original`` goes: its path relative to the
    config's folder, under ``out_dir`` (``..`` steps as ``_up``); the folder is made."""
    import os

    written = (Path(base) / original).resolve()  # where SUMO would write it
    config_dir = Path(config_dir).resolve()
    rel = Path(os.path.relpath(written, config_dir)) if written.anchor == config_dir.anchor else Path(*written.parts[1:])
    parts = ["_up" if part == ".." else part for part in rel.parts if part not in ("", ".")] or ["output"]
    dest = Path(out_dir).joinpath(*parts)
    dest.parent.mkdir(parents=True, exist_ok=True)
    return dest


def _rewrite_additional(source: Path, index: int, out_dir: Path, target) -> tuple[Path, list[tuple[str, str, str]]]:
    root = _open_xml(source)
    found = []
    for element in root.iter():
        tag = _local(element.tag)
        attr = OUTPUT_ELEMENTS.get(tag)
        if attr and element.attrib.get(attr):
            original = element.attrib[attr]
            if original.upper() in ("NUL", "/DEV/NULL"):
                continue
            element.attrib[attr] = target(original)
            entry = (f"{source.name}: <{tag} {attr}>", original, element.attrib[attr])
            if entry not in found:  # one entry per output file, not per detector
                found.append(entry)
    if not found:
        return source, []
    for element in root.iter():  # the copy lives elsewhere: its relative inputs become absolute
        tag = _local(element.tag)
        for attr in _INPUT_ATTRIBUTES:
            value = element.attrib.get(attr)
            if value and OUTPUT_ELEMENTS.get(tag) != attr and not Path(value).is_absolute():
                element.attrib[attr] = str((source.parent / value).resolve())
    inputs = out_dir / "inputs"
    inputs.mkdir(exist_ok=True)
    dest = inputs / f"{index:02d}_{source.name.removesuffix('.gz')}"  # index: same names never collide
    from sfem_sumo import io

    io.atomic_write(dest, lambda fh: ET.ElementTree(root).write(fh, encoding="utf-8", xml_declaration=True))
    return dest, found
