"""Small SUMO scenarios for the plugin's tests, built with the real netconvert.

``hill_scenario(dir)`` writes a 1.5 km one-lane road over a hill and a dip (plain XML
nodes with z, so the lanes carry the grades), a traffic light, a speed-limit change and
a bus-stop-like ``<stop>``, so that vehicles cruise, accelerate and brake on grades.
``drive_one_vehicle(net, routes)`` runs the real SUMO (libsumo) and records one
vehicle's lane, lane position and ``getSlope`` at every step.
"""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

from roadload.io.sumo_tools import binary

NODES = """<nodes>
    <node id="A" x="0" y="0" z="0"/>
    <node id="B" x="400" y="0" z="12"/>
    <node id="C" x="800" y="0" z="2"/>
    <node id="D" x="1200" y="0" z="8" type="traffic_light"/>
    <node id="E" x="1500" y="0" z="0"/>
</nodes>
"""

EDGES = """<edges>
    <edge id="AB" from="A" to="B" numLanes="1" speed="13.89"/>
    <edge id="BC" from="B" to="C" numLanes="1" speed="19.44"/>
    <edge id="CD" from="C" to="D" numLanes="1" speed="11.11"/>
    <edge id="DE" from="D" to="E" numLanes="1" speed="16.67"/>
</edges>
"""

EV_PARAMS = """        <param key="has.battery.device" value="true"/>
        <param key="frontSurfaceArea" value="2.6"/>
        <param key="airDragCoefficient" value="0.35"/>
        <param key="rollDragCoefficient" value="0.01"/>
        <param key="rotatingMass" value="40"/>
        <param key="radialDragCoefficient" value="0"/>
        <param key="propulsionEfficiency" value="0.9"/>
        <param key="recuperationEfficiency" value="0.8"/>
        <param key="constantPowerIntake" value="200"/>
        <param key="device.battery.capacity" value="40000"/>
        <param key="device.battery.chargeLevel" value="30000"/>
"""


def routes_xml(n_cars: int = 4, extra_vtypes: str = "", extra_vehicles: str = "") -> str:
    vehicles = []
    for i in range(n_cars):
        stop = '\n        <stop lane="BC_0" endPos="300" duration="8"/>' if i % 2 == 1 else ""
        vehicles.append(f'    <vehicle id="ev{i}" type="ev" route="r" depart="{i * 6}" '
                        f'departSpeed="{"max" if i % 3 == 0 else "0"}">{stop}\n    </vehicle>')
    return f"""<routes>
    <vType id="ev" vClass="passenger" emissionClass="Energy" mass="1500" accel="2.0" decel="4.0" sigma="0">
{EV_PARAMS}    </vType>
    <vType id="ice" vClass="passenger" emissionClass="HBEFA3/PC_G_EU4" sigma="0"/>
{extra_vtypes}    <route id="r" edges="AB BC CD DE"/>
{chr(10).join(vehicles[:1])}
    <vehicle id="car0" type="ice" route="r" depart="3"/>
{chr(10).join(vehicles[1:])}
{extra_vehicles}</routes>
"""


def build_net(directory: Path, *, with_z: bool = True) -> Path:
    directory = Path(directory)
    directory.mkdir(parents=True, exist_ok=True)
    nodes = NODES if with_z else NODES.replace(' z="12"', "").replace(' z="2"', "").replace(
        ' z="8"', "").replace(' z="0"', "")
    (directory / "hill.nod.xml").write_text(nodes)
    (directory / "hill.edg.xml").write_text(EDGES)
    net = directory / "hill.net.xml"
    subprocess.run([binary("netconvert"), "-n", str(directory / "hill.nod.xml"),
                    "-e", str(directory / "hill.edg.xml"), "-o", str(net),
                    "--no-turnarounds", "true", "--no-warnings", "true"],
                   check=True, capture_output=True)
    return net


def hill_scenario(directory: Path, *, n_cars: int = 4, end_s: float | None = None,
                  with_z: bool = True, routes: str | None = None,
                  extra_config: str = "") -> Path:
    """Write the hill scenario into ``directory``; returns its .sumocfg."""
    directory = Path(directory)
    build_net(directory, with_z=with_z)
    (directory / "hill.rou.xml").write_text(routes if routes is not None else routes_xml(n_cars))
    end = f'\n        <end value="{end_s}"/>' if end_s is not None else ""
    cfg = directory / "hill.sumocfg"
    cfg.write_text(f"""<configuration>
    <input>
        <net-file value="hill.net.xml"/>
        <route-files value="hill.rou.xml"/>
    </input>
    <time>
        <step-length value="1"/>{end}
    </time>
{extra_config}</configuration>
""")
    return cfg


def overtaking_scenario(d: Path, nodes_xml: str, edges_xml: str, route: str, *,
                        seed: int | None = None) -> Path:
    """A network from ``nodes_xml`` and ``edges_xml`` (netconvert) with a mixed flow
    that overtakes on route ``route`` (edge ids): fast EVs (σ 0.5, spread speed
    factors, ``lcSpeedGain`` 2) every 3 s and slow ones on lane 0 every 20 s, for 200 s,
    at 1 s steps. Returns the .sumocfg."""
    d.mkdir(parents=True, exist_ok=True)
    (d / "n.nod.xml").write_text(nodes_xml)
    (d / "n.edg.xml").write_text(edges_xml)
    subprocess.run([binary("netconvert"), "-n", str(d / "n.nod.xml"), "-e",
                    str(d / "n.edg.xml"), "-o", str(d / "n.net.xml"), "--no-turnarounds",
                    "true", "--no-warnings", "true"], check=True, capture_output=True)
    (d / "n.rou.xml").write_text(f"""<routes>
    <vType id="ev" vClass="passenger" emissionClass="Energy" mass="1500" sigma="0.5"
           speedFactor="normc(1,0.2,0.5,1.5)" lcSpeedGain="2">
{EV_PARAMS}    </vType>
    <vType id="slow" vClass="passenger" emissionClass="Energy" mass="1800" maxSpeed="8">
{EV_PARAMS}    </vType>
    <route id="r" edges="{route}"/>
    <flow id="slow" type="slow" route="r" begin="0" end="200" period="20" departLane="0"/>
    <flow id="f" type="ev" route="r" begin="0" end="200" period="3" departLane="random"
          departSpeed="max"/>
</routes>
""")
    seed_xml = "" if seed is None else f"<random_number><seed value=\"{seed}\"/></random_number>"
    cfg = d / "n.sumocfg"
    cfg.write_text('<configuration><input><net-file value="n.net.xml"/><route-files '
                   'value="n.rou.xml"/></input><time><step-length value="1"/></time>'
                   f"{seed_xml}</configuration>\n")
    return cfg


def drive_one_vehicle(net, routes, *, step_length_s: float, vehicle: str = "v"):
    """Run libsumo on ``net`` and ``routes`` until every vehicle has left; at each step on
    which ``vehicle`` is in the network record its lane id, lane position [m] and
    ``vehicle.getSlope`` [deg]. Returns (list of lane ids, positions, slopes)."""
    import libsumo
    import numpy as np

    lanes, pos, slope = [], [], []
    libsumo.start(["sumo", "-n", str(net), "-r", str(routes), "--step-length", str(step_length_s),
                   "--no-step-log", "true", "--no-warnings", "true"])
    try:
        while libsumo.simulation.getMinExpectedNumber() > 0:
            libsumo.simulationStep()
            if vehicle in libsumo.vehicle.getIDList():
                lanes.append(libsumo.vehicle.getLaneID(vehicle))
                pos.append(libsumo.vehicle.getLanePosition(vehicle))
                slope.append(libsumo.vehicle.getSlope(vehicle))
    finally:
        libsumo.close()
    return lanes, np.array(pos, dtype=float), np.array(slope, dtype=float)


def cli(*args, timeout_s: float = 120):
    """``roadload ARGS...`` in a fresh Python process, as a user runs it."""
    return subprocess.run([sys.executable, "-m", "roadload.cli.main", *map(str, args)],
                          capture_output=True, text=True, timeout=timeout_s)


#: The built-in hilltown scenario's folder and its short test configuration.
HILLTOWN = Path(__file__).resolve().parents[1] / "sumo_scenarios" / "hilltown"
HILLTOWN_TEST = HILLTOWN / "hilltown_test.sumocfg"


def run_cli(args, capsys):
    """``roadload ARGS`` in this process (``roadload.cli.main.main``): (exit code,
    stdout, stderr), read through pytest's ``capsys``."""
    from roadload.cli import main as cli_main

    code = cli_main.main(args)
    out, err = capsys.readouterr()
    return code, out, err


def windy_hilltown_books():
    """300 s of hilltown's test demand with wind (head- and cross-wind terms, so the
    headings are read too): (the run's result, its vehicles' metadata, their totals, the
    edge rows)."""
    from roadload.sim.runner import RunOptions, run

    r = run(RunOptions(config=HILLTOWN_TEST, end_s=300.0, wind_speed_mps=6.0,
                       wind_from_deg=250.0, progress=False))
    meta, totals = r.listener.vehicle_totals()
    return r, meta, totals, r.listener.edges.floats.copy()


def assert_same_books(a, b) -> None:
    """Two :func:`windy_hilltown_books` equal to the last bit: the same vehicles (more
    than 20), every total of every vehicle and every edge row."""
    from numpy.testing import assert_array_equal

    _, ma, ta, ea = a
    _, mb, tb, eb = b
    assert len(ma) > 20 and ma == mb
    for k in ta:
        assert_array_equal(ta[k], tb[k], err_msg=k)
    assert_array_equal(ea, eb)
