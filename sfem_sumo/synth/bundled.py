"""Build the bundled SUMO scenarios in ``sumo_scenarios/`` from code.

Each scenario ``<name>`` gets a folder with the plain network sources (``.nod.xml``,
``.edg.xml``), the network built by netconvert (``.net.xml``), bus stops (``.add.xml``),
demand (``.rou.xml``: car, bicycle, bus flows, walking persons, persons riding the bus) and
``<name>.sumocfg``. Demand uses flows with a per-second ``probability``, so SUMO's ``--seed``
changes who departs when; the files themselves contain no randomness, and a rebuild is
byte-identical (netconvert's header comment, which holds a timestamp and paths, is removed).

Usage::

    python -m sfem_sumo.synth.bundled [--out sumo_scenarios] [--only NAME ...]
"""

from __future__ import annotations

import argparse
import re
import subprocess
import sys
from dataclasses import dataclass, field
from pathlib import Path

from sfem_sumo.sim.environment import sumo_binary

#: the checkout that holds this package: ``--out`` defaults to its ``sumo_scenarios/``
REPO = Path(__file__).resolve().parents[2]

END = 600  # simulated seconds of demand

# Lane layouts (index 0 = rightmost). Bus stops go on the first lane that allows buses.
LAYOUTS = {
    # sidewalk, bike lane, one general lane
    "road": [
        {"allow": "pedestrian", "width": 2.0},
        {"allow": "bicycle", "width": 1.5},
        {"disallow": "pedestrian", "width": 3.2},
    ],
    # sidewalk, bike lane, bus lane, general lane
    "arterial": [
        {"allow": "pedestrian", "width": 2.5},
        {"allow": "bicycle", "width": 1.5},
        {"allow": "bus", "width": 3.2},
        {"disallow": "pedestrian bicycle", "width": 3.2},
    ],
    # campus shared space: everyone but cars and buses on one wide lane
    "path": [
        {"allow": "pedestrian bicycle scooter delivery", "width": 4.0},
    ],
}
BUS_LANE = {"road": 2, "arterial": 2}
SPEED = {"road": 13.89, "arterial": 13.89, "path": 5.0}


@dataclass
class Scenario:
    """Network and demand of one scenario, as plain data."""

    name: str
    step_length: float
    nodes: list[tuple[str, float, float, str]] = field(default_factory=list)  # id, x, y, type
    edges: list[tuple[str, str, str, str]] = field(default_factory=list)  # id, from, to, layout
    roundabouts: list[tuple[list[str], list[str]]] = field(default_factory=list)  # nodes, edges
    bus_stops: list[tuple[str, str, float, float]] = field(default_factory=list)  # id, edge, s0, s1
    bus_lines: list[tuple[str, list[str], list[str], float]] = field(default_factory=list)
    #: class ("car", "bike", "scooter", "cart"; "walk": persons) -> (from edge, to edge, prob)
    flows: dict[str, list[tuple[str, str, float]]] = field(default_factory=dict)
    rides: list[tuple[str, str, str, str, str, float]] = field(default_factory=list)
    # (from edge, board stop, line, alight stop, to edge, prob)

    def two_way(self, a: str, b: str, layout: str) -> None:
        """Edges ``a_b`` and ``b_a`` with the same layout."""
        self.edges.append((f"{a}_{b}", a, b, layout))
        self.edges.append((f"{b}_{a}", b, a, layout))

    def layout_of(self, edge: str) -> str:
        return next(e[3] for e in self.edges if e[0] == edge)


# ------------------------------------------------------------------ scenario definitions
#
# A scenario is its network, built by a function that adds the nodes and edges and returns the
# edges where road users enter and leave it (per group of origin-destination pairs), and its
# demand and bus service, rows of the tables below; :func:`scenario` puts the two together.


def _crossroads(s: Scenario) -> dict[str, tuple[list[str], list[str]]]:
    """One signalised four-arm crossroads with a bus line through it."""
    s.nodes.append(("C", 0, 0, "traffic_light"))
    arms = {"N": (0, 150), "S": (0, -150), "E": (150, 0), "W": (-150, 0)}
    for arm, (x, y) in arms.items():
        s.nodes.append((arm, x, y, "priority"))
        s.two_way(arm, "C", "road")
    return {"arms": ([f"{a}_C" for a in arms], [f"C_{a}" for a in arms])}


def _roundabout(s: Scenario) -> dict[str, tuple[list[str], list[str]]]:
    """A four-arm roundabout (like SDD's deathCircle) crossed by walkers and cyclists."""
    r = 22.0
    ring = {"rN": (0, r), "rW": (-r, 0), "rS": (0, -r), "rE": (r, 0)}
    for nid, (x, y) in ring.items():
        s.nodes.append((nid, x, y, "priority"))
    order = ["rN", "rW", "rS", "rE"]  # counter-clockwise (right-hand traffic)
    ring_edges = []
    for a, b in zip(order, order[1:] + order[:1], strict=True):
        s.edges.append((f"{a}_{b}", a, b, "road"))
        ring_edges.append(f"{a}_{b}")
    s.roundabouts = [(order, ring_edges)]
    arms = {"N": (0, 140), "W": (-140, 0), "S": (0, -140), "E": (140, 0)}
    for arm, (x, y) in arms.items():
        s.nodes.append((arm, x, y, "priority"))
        s.two_way(arm, "r" + arm, "road")
    return {"arms": ([f"{a}_r{a}" for a in arms], [f"r{a}_{a}" for a in arms])}


#: the campus quad's nodes: a road along the south side (R*), paths north of it (P*, Q*)
CAMPUS_NODES = {"RW": (-200, 0), "R1": (-60, 0), "R2": (60, 0), "RE": (200, 0), "P1": (-60, 90),
                "P2": (60, 90), "Q1": (-60, 180), "Q2": (60, 180), "PW": (-160, 90), "PE": (160, 90)}
CAMPUS_PATHS = ("R1 P1", "R2 P2", "P1 P2", "P1 Q1", "P2 Q2", "Q1 Q2", "PW P1", "P2 PE")


def _campus(s: Scenario) -> dict[str, tuple[list[str], list[str]]]:
    """Campus quad: shared paths (walkers, cyclists, scooters, delivery carts) and a bus road."""
    s.nodes = [(nid, x, y, "priority") for nid, (x, y) in CAMPUS_NODES.items()]
    for a, b in [("RW", "R1"), ("R1", "R2"), ("R2", "RE")]:
        s.two_way(a, b, "road")
    for ends in CAMPUS_PATHS:
        s.two_way(*ends.split(), "path")
    return {
        "road": (["RW_R1", "RE_R2"], ["R1_RW", "R2_RE"]),  # cars stay off the paths
        "paths": (["PW_P1", "PE_P2", "Q1_P1", "Q2_P2", "R1_P1", "R2_P2"],
                  ["P1_PW", "P2_PE", "Q1_Q2", "Q2_Q1", "P1_R1", "P2_R2"]),
    }


def _bus_corridor(s: Scenario) -> dict[str, tuple[list[str], list[str]]]:
    """An arterial with a bus lane, three junctions (the middle one signalised) and side streets."""
    xs = [-300, -120, 60, 240, 420]
    main = ["A0", "A1", "A2", "A3", "A4"]
    for i, (nid, x) in enumerate(zip(main, xs, strict=True)):
        kind = "traffic_light" if i == 2 else "priority"
        s.nodes.append((nid, x, 0, kind))
    for a, b in zip(main, main[1:], strict=False):
        s.two_way(a, b, "arterial")
    for nid, x in zip(main[1:4], xs[1:4], strict=True):
        s.nodes.append((f"{nid}n", x, 120, "priority"))
        s.nodes.append((f"{nid}s", x, -120, "priority"))
        s.two_way(f"{nid}n", nid, "road")
        s.two_way(f"{nid}s", nid, "road")
    ins = ["A0_A1", "A4_A3"] + [f"{n}{d}_{n}" for n in main[1:4] for d in "ns"]
    outs = ["A1_A0", "A3_A4"] + [f"{n}_{n}{d}" for n in main[1:4] for d in "ns"]
    return {"streets": (ins, outs)}


#: scenario -> (the function that builds its network, SUMO step length in seconds)
NETWORKS = {
    "crossroads": (_crossroads, 0.2),
    "roundabout": (_roundabout, 0.2),
    "campus": (_campus, 0.2),
    "bus_corridor": (_bus_corridor, 0.4),
}
SCENARIOS = tuple(NETWORKS)

#: scenario -> flows: (class, group of origin-destination pairs, probability per second, every
#: n-th pair of the group); a class is a vType of routes_xml, or "walk"
FLOWS = {
    "crossroads": (("car", "arms", 0.025, 1), ("bike", "arms", 0.012, 1), ("walk", "arms", 0.02, 1)),
    "roundabout": (("car", "arms", 0.02, 1), ("bike", "arms", 0.015, 1), ("walk", "arms", 0.022, 1)),
    "campus": (("car", "road", 0.04, 1), ("bike", "paths", 0.006, 1), ("scooter", "paths", 0.004, 2),
               ("cart", "paths", 0.002, 3), ("walk", "paths", 0.01, 1)),
    "bus_corridor": (("car", "streets", 0.006, 1), ("bike", "streets", 0.003, 1),
                     ("walk", "streets", 0.004, 2)),
}

#: scenario -> bus stops: (id, edge, start and end position in metres)
BUS_STOPS = {
    "crossroads": (("bs_W", "W_C", 60, 80), ("bs_E", "C_E", 70, 90), ("bs_N", "C_N", 70, 90)),
    "roundabout": (("bs_S", "S_rS", 50, 70), ("bs_E", "rE_E", 60, 80)),
    "campus": (("bs_R", "R1_R2", 40, 60), ("bs_RE", "R2_RE", 60, 80)),
    "bus_corridor": (("bs_1", "A0_A1", 100, 120), ("bs_2", "A1_A2", 100, 120), ("bs_3", "A2_A3", 100, 120),
                     ("bs_4", "A3_A4", 100, 120), ("bs_4r", "A4_A3", 40, 60), ("bs_2r", "A2_A1", 40, 60)),
}

#: scenario -> bus lines: (id, "route edges", "stops", period in seconds)
BUS_LINES = {
    "crossroads": (("L1", "W_C C_E", "bs_W bs_E", 60), ("L2", "W_C C_N", "bs_W bs_N", 90)),
    "roundabout": (("L1", "S_rS rS_rE rE_E", "bs_S bs_E", 60),),
    "campus": (("C1", "RW_R1 R1_R2 R2_RE", "bs_R bs_RE", 80),),
    "bus_corridor": (("B1", "A0_A1 A1_A2 A2_A3 A3_A4", "bs_1 bs_2 bs_3 bs_4", 45),
                     ("B2", "A4_A3 A3_A2 A2_A1 A1_A0", "bs_4r bs_2r", 60)),
}

#: scenario -> persons riding the bus: (from edge, board stop, line(s), alight stop, to edge,
#: probability per second); in bus_corridor riders of B2 walk to bs_4r on A4_A3 first
RIDES = {
    "crossroads": (("S_C", "bs_W", "L1", "bs_E", "E_C", 0.020), ("N_C", "bs_W", "L2", "bs_N", "N_C", 0.016),
                   ("W_C", "bs_W", "L1 L2", "bs_E", "C_E", 0.016)),
    "roundabout": (("W_rW", "bs_S", "L1", "bs_E", "rE_E", 0.030), ("S_rS", "bs_S", "L1", "bs_E", "E_rE", 0.035)),
    "campus": (("Q1_P1", "bs_R", "C1", "bs_RE", "R2_RE", 0.024), ("PW_P1", "bs_R", "C1", "bs_RE", "RE_R2", 0.016)),
    "bus_corridor": (("A1n_A1", "bs_2", "B1", "bs_4", "A3_A3s", 0.024), ("A3s_A3", "bs_3", "B1", "bs_4", "A3_A4", 0.016),
                     ("A2s_A2", "bs_4r", "B2", "bs_2r", "A1_A1n", 0.012)),
}


def od_pairs(entries: list[str], exits: list[str]) -> list[tuple[str, str]]:
    """Every entry edge to every exit edge but the one back to the node it came from."""
    return [(a, b) for a in entries for b in exits if a.split("_")[0] != b.split("_")[1]]


def scenario(name: str) -> Scenario:
    """The scenario ``name``: its network and, from the tables, its flows, bus service and riders."""
    build_network, step_length = NETWORKS[name]
    s = Scenario(name, step_length=step_length, bus_stops=list(BUS_STOPS[name]),
                 bus_lines=[(line, edges.split(), stops.split(), period)
                            for line, edges, stops, period in BUS_LINES[name]],
                 rides=list(RIDES[name]))
    groups = build_network(s)
    for kind, group, p, every in FLOWS[name]:
        s.flows.setdefault(kind, []).extend((a, b, p) for a, b in od_pairs(*groups[group])[::every])
    return s

# ------------------------------------------------------------------ XML writers


def _f(v: float) -> str:
    return f"{v:.2f}"


def _document(root: str, body: list[str]) -> str:
    """An XML file: the declaration, ``<root>``, the body's lines, ``</root>``."""
    return "\n".join(['<?xml version="1.0" encoding="UTF-8"?>', f"<{root}>", *body, f"</{root}>"]) + "\n"


def nodes_xml(s: Scenario) -> str:
    return _document("nodes", [f'    <node id="{nid}" x="{_f(x)}" y="{_f(y)}" type="{kind}"/>' for nid, x, y, kind in s.nodes])


def edges_xml(s: Scenario) -> str:
    body = []
    for eid, a, b, layout in s.edges:
        lanes = LAYOUTS[layout]
        body.append(
            f'    <edge id="{eid}" from="{a}" to="{b}" numLanes="{len(lanes)}" '
            f'speed="{_f(SPEED[layout])}" priority="{2 if layout == "arterial" else 1}">'
        )
        for i, lane in enumerate(lanes):
            perm = " ".join(f'{k}="{v}"' for k, v in lane.items() if k != "width")
            body.append(f'        <lane index="{i}" {perm} width="{_f(lane["width"])}"/>')
        body.append("    </edge>")
    body += [f'    <roundabout nodes="{" ".join(nodes)}" edges="{" ".join(edges)}"/>' for nodes, edges in s.roundabouts]
    return _document("edges", body)


def additional_xml(s: Scenario) -> str:
    lines = []
    for sid, edge, s0, s1 in s.bus_stops:
        lane = f"{edge}_{BUS_LANE[s.layout_of(edge)]}"
        lines.append(
            f'    <busStop id="{sid}" lane="{lane}" startPos="{_f(s0)}" endPos="{_f(s1)}" '
            f'lines="{" ".join(line[0] for line in s.bus_lines)}"/>'
        )
    return _document("additional", lines)


def routes_xml(s: Scenario) -> str:
    out = [
        '    <vType id="car" vClass="passenger"/>',
        '    <vType id="bus" vClass="bus"/>',
        '    <vType id="bike" vClass="bicycle"/>',
        '    <vType id="scooter" vClass="scooter" maxSpeed="5.5"/>',
        '    <vType id="cart" vClass="delivery" maxSpeed="4.5" length="3.0" width="1.4"/>',
        '    <vType id="ped" vClass="pedestrian"/>',
    ]
    flows: list[tuple[str, str]] = []  # (sort key, xml) written in a fixed order
    for name, edges, stops, period in s.bus_lines:
        body = [
            f'    <flow id="bus_{name}" type="bus" line="{name}" begin="0" end="{END}" '
            f'period="{_f(period)}" departLane="best">',
            f'        <route edges="{" ".join(edges)}"/>',
        ]
        body += [f'        <stop busStop="{st}" duration="12"/>' for st in stops]
        body.append("    </flow>")
        out += body
    for kind in ("car", "bike", "scooter", "cart"):
        for i, (a, b, p) in enumerate(s.flows.get(kind, ())):
            flows.append(
                (
                    kind,
                    f'    <flow id="{kind}_{i}" type="{kind}" from="{a}" to="{b}" begin="0" '
                    f'end="{END}" probability="{p:.4f}" departLane="best" departSpeed="max"/>',
                )
            )
    out += [xml for _, xml in flows]
    for i, (a, b, p) in enumerate(s.flows.get("walk", ())):
        out.append(
            f'    <personFlow id="walk_{i}" type="ped" begin="0" end="{END}" probability="{p:.4f}">'
            f'<walk from="{a}" to="{b}"/></personFlow>'
        )
    for i, (a, board, lines, alight, b, p) in enumerate(s.rides):
        out.append(
            f'    <personFlow id="ride_{i}" type="ped" begin="0" end="{END}" probability="{p:.4f}">'
            f'<walk from="{a}" busStop="{board}"/><ride busStop="{alight}" lines="{lines}"/>'
            f'<walk to="{b}"/></personFlow>'
        )
    return _document("routes", out)


def sumocfg_xml(s: Scenario) -> str:
    n = s.name
    return f"""<?xml version="1.0" encoding="UTF-8"?>
<configuration>
    <input>
        <net-file value="{n}.net.xml"/>
        <route-files value="{n}.rou.xml"/>
        <additional-files value="{n}.add.xml"/>
    </input>
    <time>
        <begin value="0"/>
        <end value="{END}"/>
        <step-length value="{s.step_length}"/>
    </time>
    <processing>
        <time-to-teleport value="90"/>
        <pedestrian.model value="striping"/>
    </processing>
    <report>
        <no-step-log value="true"/>
    </report>
</configuration>
"""


_HEADER = re.compile(rb"<!-- generated on .*?-->\s*", re.DOTALL)


def build(s: Scenario, out_root: Path) -> Path:
    """Write all files of one scenario into ``out_root/<name>/``; returns that folder."""
    folder = out_root / s.name
    folder.mkdir(parents=True, exist_ok=True)
    n = s.name
    (folder / f"{n}.nod.xml").write_text(nodes_xml(s), encoding="utf-8")
    (folder / f"{n}.edg.xml").write_text(edges_xml(s), encoding="utf-8")
    cmd = [
        sumo_binary("netconvert"),
        "--node-files", f"{n}.nod.xml",
        "--edge-files", f"{n}.edg.xml",
        "--output-file", f"{n}.net.xml",
        "--crossings.guess", "true",
        "--walkingareas", "true",
        "--no-turnarounds", "true",
        "--tls.default-type", "static",
        "--junctions.corner-detail", "5",
        "--offset.disable-normalization", "true",
        "--no-warnings", "true",
    ]
    proc = subprocess.run(cmd, cwd=folder, capture_output=True, text=True)
    if proc.returncode != 0:
        raise SystemExit(f"netconvert failed for {n}:\n{proc.stderr}")
    net = folder / f"{n}.net.xml"
    net.write_bytes(_HEADER.sub(b"", net.read_bytes(), count=1))
    (folder / f"{n}.add.xml").write_text(additional_xml(s), encoding="utf-8")
    (folder / f"{n}.rou.xml").write_text(routes_xml(s), encoding="utf-8")
    (folder / f"{n}.sumocfg").write_text(sumocfg_xml(s), encoding="utf-8")
    return folder


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=REPO / "sumo_scenarios")
    parser.add_argument("--only", nargs="*", choices=sorted(SCENARIOS), default=None)
    args = parser.parse_args(argv)
    for name in args.only or SCENARIOS:
        folder = build(scenario(name), args.out)
        print(f"built {folder}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
