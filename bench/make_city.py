"""Build the hilly city that the benchmarks and the docs' city figures use.

Usage::

    python bench/make_city.py [DIR] [--period 0.7] [--end 1800] [--seed 1]

The network is SUMO's own OpenStreetMap import of part of Berlin
(``$SUMO_HOME/tools/game/DRT/osm.net.xml``, shipped in the eclipse-sumo wheel: about
9,000 lanes). The real terrain there is flat, so the elevation is **synthetic**: three
Gaussian hills in a GeoTIFF DEM (written here with tifffile, WGS84), put on the lanes
with ``roadload build --net osm.net.xml --dem hills.tif`` (lanes densified to 2 m
pieces). Demand: ``randomTrips.py`` (one trip every ``--period`` s until ``--end``,
at least 1 km, validated by duarouter), every vehicle the same battery-electric
``ev_car`` as hilltown's (``has.battery.device=true``, so SUMO's battery device runs
too). An OD file of 8 pairs (``city.od.xml``) is written for ``roadload compare``.

It writes into DIR (default ``$ROADLOAD_CITY_DIR`` or ``/tmp/roadload-city``):
``city.net.xml``, ``city.rou.xml`` (with the vType), ``ev.add.xml``, ``city.sumocfg`` (1 s steps,
``--time-to-teleport 300``), ``city.od.xml``. Built files are kept; a second call with
the same arguments does nothing.
"""

from __future__ import annotations

import argparse
import math
import os
import re
import subprocess
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np

VTYPES = """<?xml version="1.0" encoding="UTF-8"?>
<additional>
    <vType id="ev_car" vClass="passenger" emissionClass="Energy/unknown" mass="1830"
           maxSpeed="29.06" accel="2.6" decel="4.5" sigma="0" speedDev="0.1">
        <param key="has.battery.device" value="true"/>
        <param key="device.battery.capacity" value="35000"/>
        <param key="device.battery.chargeLevel" value="30000"/>
        <param key="frontSurfaceArea" value="2.6"/>
        <param key="airDragCoefficient" value="0.35"/>
        <param key="rotatingMass" value="40"/>
        <param key="rollDragCoefficient" value="0.01"/>
        <param key="constantPowerIntake" value="100"/>
        <param key="propulsionEfficiency" value="0.90"/>
        <param key="recuperationEfficiency" value="0.65"/>
        <param key="radialDragCoefficient" value="0"/>
    </vType>
</additional>
"""

# three hills: (lon offset, lat offset) as fractions of the network's box, height [m], sigma [m]
HILLS = [((0.30, 0.35), 95.0, 450.0), ((0.70, 0.60), 70.0, 380.0), ((0.45, 0.80), 55.0, 300.0)]
BASE_M = 40.0


def _geotiff(path: Path, z, lon0, lat0, dlon, dlat):
    import tifffile

    keys = [1, 1, 0, 3, 1024, 0, 1, 2, 1025, 0, 1, 1, 2048, 0, 1, 4326]
    tags = [(33550, "d", 3, (dlon, dlat, 0.0), True),
            (33922, "d", 6, (0.0, 0.0, 0.0, lon0, lat0, 0.0), True),
            (34735, "H", len(keys), keys, True)]
    tifffile.imwrite(path, np.asarray(z, dtype=np.float32), extratags=tags)


def build(d: Path, period: float = 0.7, end: float = 1800.0, seed: int = 1) -> Path:
    from roadload.io.sumo_tools import sumo_home, tool

    d.mkdir(parents=True, exist_ok=True)
    src = sumo_home() / "tools" / "game" / "DRT" / "osm.net.xml"
    net = d / "city.net.xml"
    if not net.exists():
        from roadload.elevation.dem import utm_inverse

        for _, el in ET.iterparse(src):
            if el.tag == "location":
                loc = el.attrib
                break
        ox, oy = map(float, loc["netOffset"].split(","))
        x0, y0, x1, y1 = map(float, loc["convBoundary"].split(","))
        zone = int(re.search(r"zone=(\d+)", loc["projParameter"]).group(1))
        # the road network's box in lon/lat (UTM, the network's own projection)
        lat_a, lon_a = utm_inverse(x0 - ox, y0 - oy, zone)
        lat_b, lon_b = utm_inverse(x1 - ox, y1 - oy, zone)
        step = 0.0003
        lons = np.arange(lon_a - 0.01, lon_b + 0.01, step)
        lats = np.arange(lat_b + 0.01, lat_a - 0.01, -step)
        lo, la = np.meshgrid(lons, lats)
        m_lat = 111_320.0
        m_lon = 111_320.0 * math.cos(math.radians(0.5 * (lat_a + lat_b)))
        z = np.full(lo.shape, BASE_M)
        for (fx, fy), h, sigma in HILLS:
            cx, cy = lon_a + fx * (lon_b - lon_a), lat_a + fy * (lat_b - lat_a)
            r2 = ((lo - cx) * m_lon) ** 2 + ((la - cy) * m_lat) ** 2
            z += h * np.exp(-r2 / (2 * sigma ** 2))
        dem = d / "hills.tif"
        _geotiff(dem, z, lons[0] - step / 2, lats[0] + step / 2, step, step)
        subprocess.run([sys.executable, "-m", "roadload.cli.main", "-q", "build", "--net", str(src),
                        "--dem", str(dem), "-o", str(net), "--max-segment-m", "2"], check=True)
    vt = d / "ev.add.xml"
    vt.write_text(VTYPES)
    routes = d / "city.rou.xml"
    if not routes.exists():
        subprocess.run([sys.executable, str(tool("randomTrips.py")), "-n", str(net),
                        "-o", str(d / "city.trips.xml"), "-r", str(routes), "-e", str(end),
                        "-p", str(period), "--seed", str(seed), "--validate",
                        "--min-distance", "1000", "--vclass", "passenger",
                        "--trip-attributes", 'type="ev_car" departLane="best"',
                        "--additional-file", str(vt)], check=True,
                       stdout=subprocess.DEVNULL)
    cfg = d / "city.sumocfg"
    cfg.write_text(f"""<?xml version="1.0" encoding="UTF-8"?>
<configuration>
    <input>
        <net-file value="city.net.xml"/>
        <!-- the vType is in the routes: duarouter (randomTrips validate) writes it there -->
        <route-files value="city.rou.xml"/>
    </input>
    <time><begin value="0"/><end value="{end:g}"/><step-length value="1"/></time>
    <processing><time-to-teleport value="300"/></processing>
    <random_number><seed value="{seed}"/></random_number>
    <report><no-step-log value="true"/><no-warnings value="true"/></report>
</configuration>
""")
    od = d / "city.od.xml"
    if not od.exists():
        _od_pairs(net, od, seed)
    return cfg


def _od_pairs(net: Path, out: Path, seed: int, n: int = 8):
    """8 OD pairs of 1.2–2.5 km between passenger edges, chosen at random (seeded) among
    pairs whose origin and destination differ in height by more than 15 m."""
    import sumolib

    g = sumolib.net.readNet(str(net))
    edges = [e for e in g.getEdges() if e.allows("passenger") and e.getLength() > 30
             and e.getFunction() == ""]
    rng = np.random.default_rng(seed)
    pairs = []
    tries = 0
    while len(pairs) < n and tries < 5000:
        tries += 1
        a, b = rng.choice(len(edges), 2, replace=False)
        ea, eb = edges[a], edges[b]
        za = np.mean([p[2] for p in ea.getLane(0).getShape3D()])
        zb = np.mean([p[2] for p in eb.getLane(0).getShape3D()])
        path, cost = g.getShortestPath(ea, eb, vClass="passenger")
        if path is None or not (1200 < cost < 2500) or abs(za - zb) < 15:
            continue
        pairs.append((ea.getID(), eb.getID()))
    lines = [f'    <odPair id="od{i}" from="{a}" to="{b}" type="ev_car" begin="60" end="900" '
             f'period="120"/>' for i, (a, b) in enumerate(pairs)]
    out.write_text("<odPairs>\n" + "\n".join(lines) + "\n</odPairs>\n")


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("dir", nargs="?", default=os.environ.get("ROADLOAD_CITY_DIR",
                                                              "/tmp/roadload-city"))
    ap.add_argument("--period", type=float, default=0.7)
    ap.add_argument("--end", type=float, default=1800.0)
    ap.add_argument("--seed", type=int, default=1)
    o = ap.parse_args(argv)
    print(build(Path(o.dir), o.period, o.end, o.seed))


if __name__ == "__main__":
    main()
