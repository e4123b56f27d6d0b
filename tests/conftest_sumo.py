"""Helpers for SUMO tests: tiny networks written and built in a temporary folder.

Not a conftest: test modules import these functions. Networks are built with netconvert from
the ``sumo`` pip package.
"""

from __future__ import annotations

import subprocess
from pathlib import Path

NODES = """<nodes>
    <node id="a" x="0" y="0" type="priority"/>
    <node id="b" x="200" y="0" type="priority"/>
    <node id="c" x="400" y="0" type="priority"/>
</nodes>
"""

# lane 0: sidewalk, lane 1: road (everything but pedestrians)
EDGES = """<edges>
    <edge id="ab" from="a" to="b" numLanes="2" speed="13.89">
        <lane index="0" allow="pedestrian" width="2"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="bc" from="b" to="c" numLanes="2" speed="13.89">
        <lane index="0" allow="pedestrian" width="2"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
</edges>
"""

STOPS = """<additional>
    <busStop id="bs1" lane="ab_1" startPos="40" endPos="60" lines="L"/>
    <busStop id="bs2" lane="bc_1" startPos="100" endPos="120" lines="L"/>
</additional>
"""

#: Two cars, a bicycle, a walker, a truck (no class id), a bus with a rider.
ROUTES = """<routes>
    <vType id="car" vClass="passenger"/>
    <vType id="bike" vClass="bicycle"/>
    <vType id="bus" vClass="bus"/>
    <vType id="truck" vClass="truck"/>
    <person id="walker" depart="0"><walk from="ab" to="bc"/></person>
    <person id="rider" depart="0"><walk from="ab" busStop="bs1"/><ride busStop="bs2" lines="L"/><walk to="bc"/></person>
    <vehicle id="car0" type="car" depart="0" departSpeed="max"><route edges="ab bc"/></vehicle>
    <vehicle id="car1" type="car" depart="0.2" departPos="100"><route edges="ab bc"/></vehicle>
    <vehicle id="bike0" type="bike" depart="1"><route edges="ab bc"/></vehicle>
    <vehicle id="truck0" type="truck" depart="2" departPos="60"><route edges="ab bc"/></vehicle>
    <vehicle id="bus0" type="bus" depart="45" line="L"><route edges="ab bc"/>
        <stop busStop="bs1" duration="5"/><stop busStop="bs2" duration="5"/>
    </vehicle>
</routes>
"""


def build_net(folder: Path) -> Path:
    """Write nodes/edges XML and build ``net.net.xml`` with netconvert in ``folder``."""
    from sfem_sumo.sim import sumo_binary

    folder.mkdir(parents=True, exist_ok=True)
    (folder / "net.nod.xml").write_text(NODES)
    (folder / "net.edg.xml").write_text(EDGES)
    subprocess.run(
        [sumo_binary("netconvert"), "-n", "net.nod.xml", "-e", "net.edg.xml", "-o", "net.net.xml",
         "--no-turnarounds", "true", "--no-warnings", "true"],
        cwd=folder, check=True, capture_output=True,
    )
    return folder / "net.net.xml"


def write_cfg(
    folder: Path,
    routes: str = ROUTES,
    step_length: float | None = None,
    name: str = "test",
    additional: str | None = STOPS,
    processing: str = '<pedestrian.model value="striping"/>',
) -> Path:
    """Write routes and a sumocfg next to an existing ``net.net.xml``; returns the sumocfg.

    ``step_length=None`` leaves it out (SUMO's default of 1 s).
    """
    (folder / f"{name}.rou.xml").write_text(routes)
    add = ""
    if additional is not None:
        (folder / f"{name}.add.xml").write_text(additional)
        add = f'<additional-files value="{name}.add.xml"/>'
    time = f'<time><step-length value="{step_length}"/></time>' if step_length is not None else ""
    cfg = folder / f"{name}.sumocfg"
    cfg.write_text(
        f"""<configuration>
    <input><net-file value="net.net.xml"/><route-files value="{name}.rou.xml"/>{add}</input>
    {time}
    <processing>{processing}</processing>
</configuration>
"""
    )
    return cfg
