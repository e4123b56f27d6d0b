"""Build synthetic SUMO scenarios with SUMO's own tools: ``netgenerate``, ``netconvert`` and
``randomTrips.py``.

One scenario folder ``OUT/<name>/`` holds ``<name>.net.xml`` (sidewalks, crossings, walking
areas; traffic lights on some junctions; bus lanes on some edges; bike lanes on some networks),
``<name>.add.xml`` (bus stops, when the spec has them), one route file per class
(``<name>.{ped,bike,car,bus}.rou.xml``), ``<name>.sumocfg`` and ``spec.json``. A folder is built
under a temporary name and renamed when complete, so an interrupted run leaves no half scenario;
a rerun skips scenarios whose ``spec.json`` matches and rebuilds nothing else. The tools' header
comments (timestamps, paths) are stripped, so a rebuild with the same seed is byte-identical.
"""

from __future__ import annotations

import json
import os
import re
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from sfem_sumo.errors import UserError
from sfem_sumo.synth.spec import DEFAULT_STEP_LENGTHS, KINDS, ScenarioSpec, draw_spec

#: Route files, one per class: (suffix, randomTrips.py options besides density/period).
_CLASS_TRIPS: tuple[tuple[str, tuple[str, ...]], ...] = (
    ("ped", ("--persons",)),
    ("bike", ("--vehicle-class", "bicycle", "--vclass", "bicycle",
              "--trip-attributes", 'departLane="best" departSpeed="max"')),
    ("car", ("--vehicle-class", "passenger", "--vclass", "passenger", "--fringe-factor", "5",
             "--trip-attributes", 'departLane="best" departSpeed="max"')),
    ("bus", ("--vehicle-class", "bus", "--vclass", "bus", "--fringe-factor", "10",
             "--trip-attributes", 'departLane="best"')),
)
_HEADER_COMMENT = re.compile(r"<!--.*?-->\s*", re.S)
#: Bus stops: edges at least this long (m) can hold one; stop length (m); dwell time (s).
_STOP_MIN_EDGE, _STOP_LENGTH, _STOP_DWELL = 40.0, 15.0, 20
_MAX_STOPS_PER_BUS = 4


@dataclass(frozen=True)
class SynthConfig:
    """Options of one ``synth`` run.

    Attributes:
        out: output folder (one subfolder per scenario).
        networks: how many scenarios.
        seed: the set's seed; scenario ``i`` depends on ``(seed, i)`` only.
        kinds: network kinds, cycled over the scenarios.
        sizes: network sizes, cycled (more slowly) over the scenarios.
        step_lengths: SUMO step lengths written into the configs, cycled.
        end: simulated seconds of demand (the configs' ``end``).
        split: (train, val, test) network counts, or ``None``: no ``splits.json``.
        force: rebuild scenarios that exist with another spec.
        progress: show a progress bar.
    """

    out: Path
    networks: int
    seed: int = 0
    kinds: tuple[str, ...] = KINDS
    sizes: tuple[str, ...] = ("small", "medium", "large")
    step_lengths: tuple[float, ...] = DEFAULT_STEP_LENGTHS
    end: float = 600.0
    split: tuple[int, int, int] | None = None
    force: bool = False
    progress: bool = True

    def __post_init__(self):
        if self.networks < 1:
            raise UserError(f"--networks {self.networks}: must be >= 1")
        if self.seed < 0:
            raise UserError(f"--seed {self.seed}: must be >= 0")
        if not (self.end >= 60):
            raise UserError(f"--end {self.end:g}: must be at least 60 s")
        if not self.kinds or not self.sizes or not self.step_lengths:
            raise UserError("--kinds, --sizes and --step-lengths must each name at least one value")


def specs_of(config: SynthConfig) -> list[ScenarioSpec]:
    """The scenario specs of a run, in index order (kinds, sizes, step lengths cycled)."""
    nk = len(config.kinds)
    return [
        draw_spec(
            config.seed,
            i,
            config.kinds[i % nk],
            config.sizes[(i // nk) % len(config.sizes)],
            config.step_lengths[i % len(config.step_lengths)],
            config.end,
        )
        for i in range(config.networks)
    ]


def assign_network_splits(names: Sequence[str], kinds: Sequence[str], counts: tuple[int, int, int], seed: int) -> dict[str, list[str]]:
    """Whole networks into train/val/test, deterministic for ``seed``.

    Networks are shuffled within each kind and then interleaved (kind by kind), so held-out
    sets mix kinds; test takes the first ``counts[2]``, val the next ``counts[1]``, train the rest.
    """
    rng = np.random.default_rng([int(seed), 0x5B1])
    order = rng.permutation(len(names))  # (n,)
    rank: dict[str, int] = {}
    position = {}
    for i in order:
        position[names[i]] = rank.get(kinds[i], 0)
        rank[kinds[i]] = position[names[i]] + 1
    kind_index = {k: j for j, k in enumerate(dict.fromkeys(kinds))}
    ordered = sorted(range(len(names)), key=lambda i: (position[names[i]], kind_index[kinds[i]]))
    n_train, n_val, n_test = counts
    test = [names[i] for i in ordered[:n_test]]
    val = [names[i] for i in ordered[n_test : n_test + n_val]]
    train = [names[i] for i in ordered[n_test + n_val :]]
    return {"train": sorted(train), "val": sorted(val), "test": sorted(test)}


# ------------------------------------------------------------------ tools


def _run_tool(cmd: list[str], cwd: Path, what: str) -> None:
    """Run a SUMO tool; its failure becomes a one-line :class:`UserError`."""
    from sfem_sumo.sim import sumo_home

    env = dict(os.environ, SUMO_HOME=str(sumo_home()))
    proc = subprocess.run(cmd, cwd=cwd, capture_output=True, text=True, env=env)
    if proc.returncode != 0:
        lines = [ln.strip() for ln in (proc.stderr + proc.stdout).splitlines() if ln.strip()]
        errors = [ln for ln in lines if ln.startswith("Error")] or [ln for ln in lines if "rror" in ln]
        message = (errors or lines or ["(no output)"])[0]
        raise UserError(f"{what} failed (exit {proc.returncode}): {message[:300]}")


def _strip_header(path: Path) -> None:
    """Remove the tools' comments (timestamps, absolute paths): rebuilds are byte-identical."""
    text = path.read_text(encoding="utf-8")
    path.write_text(_HEADER_COMMENT.sub("", text), encoding="utf-8")


def _xml_bytes(root: ET.Element) -> bytes:
    ET.indent(root, space="    ")
    return b'<?xml version="1.0" encoding="UTF-8"?>\n' + ET.tostring(root, encoding="utf-8") + b"\n"


def _drop_schema(root: ET.Element) -> None:
    for key in [k for k in root.attrib if k.endswith("noNamespaceSchemaLocation")]:
        del root.attrib[key]


# ------------------------------------------------------------------ network


def _edit_plain_network(spec: ScenarioSpec, work: Path, rng: np.random.Generator) -> dict:
    """Traffic lights and junction types on the nodes, bus lanes on the edges (plain XML)."""
    nodes_tree = ET.parse(work / "plain.nod.xml")
    edges_tree = ET.parse(work / "plain.edg.xml")
    nodes, edges = nodes_tree.getroot(), edges_tree.getroot()
    _drop_schema(nodes)
    _drop_schema(edges)
    neighbours: dict[str, set[str]] = {}
    for e in edges.findall("edge"):
        a, b = e.get("from"), e.get("to")
        neighbours.setdefault(a, set()).add(b)
        neighbours.setdefault(b, set()).add(a)
    n_tls = 0
    for n in nodes.findall("node"):
        if len(neighbours.get(n.get("id"), ())) >= 3:
            if rng.random() < spec.tls_fraction:
                n.set("type", "traffic_light")
                n_tls += 1
            else:
                n.set("type", spec.other_junction_type)
    n_bus = 0
    for e in edges.findall("edge"):
        for lane in list(e):  # netconvert recomputes lane shapes after adding sidewalks
            e.remove(lane)
        if int(e.get("numLanes", "1")) >= 2 and rng.random() < spec.bus_lane_fraction:
            ET.SubElement(e, "lane", {"index": "0", "allow": "bus"})
            n_bus += 1
    (work / "edit.nod.xml").write_bytes(_xml_bytes(nodes))
    (work / "edit.edg.xml").write_bytes(_xml_bytes(edges))
    return {"tls_junctions": n_tls, "bus_lane_edges": n_bus}


def _build_network(spec: ScenarioSpec, work: Path, net_file: Path, rng: np.random.Generator) -> dict:
    from sfem_sumo.sim import sumo_binary

    _run_tool(
        [sumo_binary("netgenerate"), *spec.netgenerate_args, "--no-warnings",
         "-o", "raw.net.xml", "-p", "plain"],
        work, f"{spec.name}: netgenerate",
    )
    stats = _edit_plain_network(spec, work, rng)
    cmd = [
        sumo_binary("netconvert"), "-n", "edit.nod.xml", "-e", "edit.edg.xml",
        "--sidewalks.guess", "--sidewalks.guess.min-speed", "0",
        "--crossings.guess", "--walkingareas", "--no-warnings", "-o", str(net_file),
    ]
    if spec.bike_lanes:
        cmd += ["--bikelanes.guess", "--bikelanes.guess.min-speed", "0"]
    _run_tool(cmd, work, f"{spec.name}: netconvert")
    _strip_header(net_file)
    return stats


def _bus_stops(net_file: Path, rng: np.random.Generator) -> list[dict]:
    """Bus stops on a random share of the long edges with a bus-allowing lane."""
    import sumolib

    net = sumolib.net.readNet(str(net_file))
    stops = []
    for edge in sorted(net.getEdges(), key=lambda e: e.getID()):
        if edge.getLength() < _STOP_MIN_EDGE or rng.random() >= 0.35:
            continue
        lanes = [ln for ln in edge.getLanes() if ln.allows("bus")]
        if not lanes:
            continue
        lane = lanes[0]  # the rightmost lane buses may use: a bus lane where there is one
        start = round(edge.getLength() * 0.4, 2)
        end = round(min(start + _STOP_LENGTH, lane.getLength() - 2.0), 2)
        if end - start >= 10.0:
            stops.append({"id": f"bs_{edge.getID()}", "lane": lane.getID(), "edge": edge.getID(),
                          "startPos": f"{start:.2f}", "endPos": f"{end:.2f}"})
    return stops


def _write_stops(stops: list[dict], path: Path) -> None:
    root = ET.Element("additional")
    for s in stops:
        ET.SubElement(root, "busStop", {k: s[k] for k in ("id", "lane", "startPos", "endPos")})
    path.write_bytes(_xml_bytes(root))


def _add_bus_stops(route_file: Path, stops: list[dict]) -> int:
    """Make each routed bus stop at the bus stops on its route (in route order, at most 4)."""
    by_edge: dict[str, list[str]] = {}
    for s in stops:
        by_edge.setdefault(s["edge"], []).append(s["id"])
    tree = ET.parse(route_file)
    root = tree.getroot()
    n = 0
    for vehicle in root.findall("vehicle"):
        route = vehicle.find("route")
        if route is None:
            continue
        edges = route.get("edges", "").split()
        chosen = [sid for e in edges[1:-1] for sid in by_edge.get(e, ())][:_MAX_STOPS_PER_BUS]
        for sid in chosen:
            ET.SubElement(vehicle, "stop", {"busStop": sid, "duration": str(_STOP_DWELL)})
            n += 1
    _drop_schema(root)
    route_file.write_bytes(_xml_bytes(root))
    return n


# ------------------------------------------------------------------ demand and config


def _build_demand(spec: ScenarioSpec, work: Path, folder: Path) -> dict[str, Path]:
    """One route file per class from ``randomTrips.py``; returns suffix -> path."""
    from sfem_sumo.sim import sumo_tools_dir

    script = sumo_tools_dir() / "randomTrips.py"
    if not script.is_file():
        raise UserError(f"randomTrips.py not found in {script.parent} (install the 'eclipse-sumo' package)")
    net = folder / f"{spec.name}.net.xml"
    rate = {"ped": spec.ped_density, "bike": spec.bike_density, "car": spec.car_density}
    out = {}
    for k, (suffix, options) in enumerate(_CLASS_TRIPS):
        path = folder / f"{spec.name}.{suffix}.rou.xml"
        if suffix == "bus":
            amount = ["--period", repr(spec.bus_period)]
            target = ["-r", str(path), "-o", str(work / "bus.trips.xml")]
        else:
            amount = ["--insertion-density", repr(rate[suffix])]
            target = ["-o", str(path)]
        _run_tool(
            [sys.executable, str(script), "-n", str(net), *options, *amount, *target,
             "--prefix", suffix, "-b", "0", "-e", repr(spec.end),
             "--seed", str(spec.trips_seed + k), "--validate"],
            work, f"{spec.name}: randomTrips.py ({suffix})",
        )
        if not path.is_file():  # randomTrips writes nothing when no edge fits the class
            path.write_text('<?xml version="1.0" encoding="UTF-8"?>\n<routes>\n</routes>\n', encoding="utf-8")
        _strip_header(path)
        out[suffix] = path
    return out


def _count_trips(path: Path) -> int:
    root = ET.parse(path).getroot()
    return sum(1 for el in root if el.tag in ("person", "trip", "vehicle", "flow", "personFlow"))


def sumocfg_text(spec: ScenarioSpec, route_files: Sequence[str], additional: str | None) -> str:
    """The ``.sumocfg`` of a scenario (root ``<configuration>``; paths relative to its folder)."""
    add = f'        <additional-files value="{additional}"/>\n' if additional else ""
    return (
        '<?xml version="1.0" encoding="UTF-8"?>\n'
        "<configuration>\n"
        "    <input>\n"
        f'        <net-file value="{spec.name}.net.xml"/>\n'
        f'        <route-files value="{",".join(route_files)}"/>\n'
        f"{add}"
        "    </input>\n"
        "    <time>\n"
        '        <begin value="0"/>\n'
        f'        <end value="{spec.end:g}"/>\n'
        f'        <step-length value="{spec.step_length:g}"/>\n'
        "    </time>\n"
        "    <processing>\n"
        f'        <time-to-teleport value="{spec.time_to_teleport:g}"/>\n'
        '        <pedestrian.model value="striping"/>\n'
        f'        <scale value="{spec.scale:g}"/>\n'
        '        <ignore-route-errors value="true"/>\n'
        "    </processing>\n"
        "    <report>\n"
        '        <no-step-log value="true"/>\n'
        "    </report>\n"
        "</configuration>\n"
    )


def build_scenario(spec: ScenarioSpec, folder: Path) -> dict:
    """Build one scenario into ``folder`` (created); returns its statistics."""
    import sumolib

    folder = folder.resolve()
    folder.mkdir(parents=True)
    work = folder / ".work"
    work.mkdir()
    rng = np.random.default_rng([spec.trips_seed, 0xED17])
    net_file = folder / f"{spec.name}.net.xml"
    stats = _build_network(spec, work, net_file, rng)
    stops = _bus_stops(net_file, rng) if spec.bus_stops else []
    additional = None
    if stops:
        additional = f"{spec.name}.add.xml"
        _write_stops(stops, folder / additional)
    routes = _build_demand(spec, work, folder)
    stats["bus_stops"] = len(stops)
    stats["bus_stop_calls"] = _add_bus_stops(routes["bus"], stops) if stops else 0
    stats["trips"] = {k: _count_trips(p) for k, p in routes.items()}
    net = sumolib.net.readNet(str(net_file))
    stats["junctions"] = sum(1 for n in net.getNodes() if n.getType() != "dead_end")
    stats["traffic_lights"] = len(net.getTrafficLights())
    stats["road_km"] = round(sum(e.getLength() for e in net.getEdges() if e.allows("passenger")) / 1000, 3)
    shutil.rmtree(work)
    (folder / f"{spec.name}.sumocfg").write_text(
        sumocfg_text(spec, [p.name for p in routes.values()], additional), encoding="utf-8"
    )
    return stats


def _write_json(path: Path, data: dict) -> None:
    """Strict JSON, atomically (:func:`sfem_sumo.io.write_json`)."""
    from sfem_sumo import io

    io.write_json(path, data, indent=2)


def synth(config: SynthConfig) -> dict:
    """Build every scenario of ``config`` (skipping finished ones) and write ``synth.json``.

    Returns the manifest: options, and per scenario its spec, config path and statistics.
    With ``config.split``, ``splits.json`` lists the networks of train/val/test.
    """
    from tqdm import tqdm

    out = Path(config.out).resolve()  # the tools run inside a work folder
    if out.exists() and not out.is_dir():
        raise UserError(f"{out}: exists and is not a directory")
    out.mkdir(parents=True, exist_ok=True)
    specs = specs_of(config)
    entries = []
    for spec in tqdm(specs, desc="networks", unit="net", disable=not config.progress):
        folder = out / spec.name
        spec_file = folder / "spec.json"
        if spec_file.is_file():
            done = json.loads(spec_file.read_text(encoding="utf-8"))
            if done.get("spec") == spec.as_dict():
                entries.append(done)
                continue
            if not config.force:
                raise UserError(
                    f"{folder}: built with another spec (other --seed, --kinds, --sizes, "
                    "--step-lengths or --end); use --force to rebuild it or choose another OUT_DIR"
                )
        building = out / f".building_{spec.name}"
        if building.exists():
            shutil.rmtree(building)
        stats = build_scenario(spec, building)
        entry = {"spec": spec.as_dict(), "sumocfg": f"{spec.name}/{spec.name}.sumocfg", "stats": stats}
        _write_json(building / "spec.json", entry)
        if folder.exists():
            shutil.rmtree(folder)
        building.replace(folder)
        entries.append(entry)
    manifest = {
        "seed": config.seed,
        "networks": config.networks,
        "kinds": list(config.kinds),
        "sizes": list(config.sizes),
        "step_lengths": list(config.step_lengths),
        "end": config.end,
        "scenarios": entries,
    }
    _write_json(out / "synth.json", manifest)
    if config.split is not None:
        names = [s.name for s in specs]
        splits = assign_network_splits(names, [s.kind for s in specs], config.split, config.seed)
        _write_json(out / "splits.json", {
            "seed": config.seed,
            **splits,
            "sumocfg": {n: f"{n}/{n}.sumocfg" for n in names},
        })
        manifest["splits"] = splits
    return manifest
