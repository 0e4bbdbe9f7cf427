"""The reports' interactive map (roadload.io.webmap) in a real browser, offline.

Headless Chromium from Debian (``.ci/run`` installs it), driven by playwright, loads
the ``index.html`` of a real ``roadload run`` and ``roadload compare`` from disk with
every request that is not a file aborted (and recorded: the page must ask for none).
It checks the edge features against the network read by sumolib, a hover's tooltip
against ``edges.csv``, the grade layer, the compare layers and their origins and
destinations, and that the console stays free of errors. Without a browser the
browser tests skip, saying why.
"""

from __future__ import annotations

import csv
import math
import re
import shutil
from pathlib import Path

import numpy as np
import pytest
import sumolib

from roadload import scenarios
from roadload.cli import main as cli
from roadload.io import webmap
from roadload.io.net import read_net

SCENARIOS = Path(scenarios.__file__).parent
HILLTOWN = SCENARIOS / "hilltown"
TEZPUR = SCENARIOS / "tezpur"
#: Chromium's switches for a headless run in a container without a network.
CHROMIUM_ARGS = ["--headless", "--no-sandbox", "--disable-gpu",
                 "--disable-background-networking", "--disable-component-update",
                 "--disable-sync", "--no-first-run"]


def chromium_path() -> str | None:
    for name in ("chromium", "chromium-browser"):
        found = shutil.which(name)
        if found:
            return found
    return "/usr/bin/chromium" if Path("/usr/bin/chromium").exists() else None


@pytest.fixture(scope="module")
def browser():
    sync_api = pytest.importorskip("playwright.sync_api",
                                   reason="playwright is not installed (the test extra)")
    exe = chromium_path()
    if exe is None:
        pytest.skip("no Chromium found (Debian's chromium package; .ci/run installs it)")
    with sync_api.sync_playwright() as p:
        try:
            b = p.chromium.launch(executable_path=exe, args=CHROMIUM_ARGS)
        except Exception as exc:  # noqa: BLE001 - any reason the browser cannot start
            pytest.skip(f"Chromium at {exe} does not start: {str(exc).splitlines()[0]}")
        yield b
        b.close()


class Offline:
    """A page loaded from disk with every other request aborted; its console errors."""

    def __init__(self, browser, path: Path):
        self.page = browser.new_page(viewport={"width": 1280, "height": 900})
        self.errors: list = []
        self.requests: list = []
        self.page.on("console", lambda m: m.type == "error" and self.errors.append(m.text))
        self.page.on("pageerror", lambda e: self.errors.append(str(e)))
        self.page.route("**/*", self._route)
        self.page.goto(path.resolve().as_uri(), wait_until="load")
        self.page.wait_for_function("window.roadloadMap !== undefined", timeout=20000)

    def _route(self, route):
        if route.request.url.startswith("file:"):
            route.continue_()
        else:
            self.requests.append(route.request.url)
            route.abort()

    def js(self, code, arg=None):
        return self.page.evaluate(code, arg)

    def close(self):
        self.page.close()


def _edges_csv(path: Path) -> dict:
    with open(path, newline="") as f:
        return {r["edge_id"]: r for r in csv.DictReader(f)}


def _normal_edges(net_file) -> list:
    """The network's normal edges, by sumolib (not by the code under test)."""
    return [e.getID() for e in sumolib.net.readNet(str(net_file)).getEdges()]


# ------------------------------------------------------------------ without a browser
def test_douglas_peucker_keeps_the_points_off_the_line_by_more_than_the_tolerance():
    # a straight run with one point 0.3 m off it and one 2 m off it: with 0.5 m the
    # first goes, the second stays; the ends stay always (hand-worked)
    pts = np.array([[0, 0], [10, 0.3], [20, 0], [30, 2.0], [40, 0], [50, 0]], dtype=float)
    assert webmap.simplify(pts, 0.5).tolist() == [[0, 0], [20, 0], [30, 2.0], [40, 0], [50, 0]]
    assert webmap.simplify(pts, 5.0).tolist() == [[0, 0], [50, 0]]
    assert webmap.simplify(pts[:2], 5.0).tolist() == pts[:2].tolist()


def test_geographic_where_the_network_has_a_projection_else_plain_xy():
    # tezpur: a UTM zone 46 network; its corners map into its origBoundary (lon/lat
    # that netconvert recorded from OSM), to within the grid's rotation (about 10 m)
    net = read_net(TEZPUR / "tezpur.net.xml")
    geom = webmap.edge_geometry(net)
    data = webmap.map_data(geom)
    assert data["crs"] == "geo"
    lon0, lat0, lon1, lat1 = (float(v) for v in net.location["origBoundary"].split(","))
    flat = np.concatenate([np.asarray(c) for c in data["xy"]])
    lon, lat = flat[0::2], flat[1::2]
    tol = 2e-4  # deg, about 20 m
    assert lon.min() > lon0 - tol and lon.max() < lon1 + tol
    assert lat.min() > lat0 - tol and lat.max() < lat1 + tol
    assert lon.max() - lon.min() > 0.8 * (lon1 - lon0)
    # hilltown: projParameter "!" -> the network's metres
    ht = webmap.map_data(webmap.edge_geometry(read_net(HILLTOWN / "hilltown.net.xml")))
    assert ht["crs"] == "xy"
    assert webmap.projection({"projParameter": "!"}) is None


def test_the_edges_are_the_networks_normal_edges_with_their_grade():
    net_file = HILLTOWN / "hilltown.net.xml"
    geom = webmap.edge_geometry(read_net(net_file))
    assert sorted(geom.ids) == sorted(_normal_edges(net_file))
    net = sumolib.net.readNet(str(net_file))
    for eid, length, grade in zip(geom.ids, geom.length_m, geom.grade_pct):
        shape = net.getEdge(eid).getLane(0).getShape3D()
        lane_length = net.getEdge(eid).getLane(0).getLength()
        assert length == lane_length
        assert grade == pytest.approx(100 * (shape[-1][2] - shape[0][2]) / lane_length)


# ------------------------------------------------------------------ roadload run
@pytest.fixture(scope="module")
def run_report(tmp_path_factory):
    out = tmp_path_factory.mktemp("webmap") / "run"
    assert cli.main(["-q", "run", "hilltown", "--end", "300", "--out", str(out)]) == 0
    return out


@pytest.mark.sumo
def test_run_writes_an_index_with_the_map(run_report):
    html = (run_report / "index.html").read_text()
    assert "Leaflet 1.9.4" in html
    # the headline says what SUMO was allowed
    assert "<th>drivetrain limits (--limits)</th><td>off</td>" in html
    # nothing is fetched: no script, style or image source outside the page
    assert not re.search(r"<script[^>]+src=|<link[^>]+href=|src=['\"]https?:", html)


@pytest.mark.sumo
def test_run_map_offline_in_chromium(browser, run_report):
    page = Offline(browser, run_report / "index.html")
    try:
        expected = _normal_edges(HILLTOWN / "hilltown.net.xml")
        assert page.js("window.roadloadMap.edges") == len(expected)
        assert page.page.locator("#rl-map path.rl-edge").count() == len(expected)
        rows = _edges_csv(run_report / "edges.csv")
        # hover the middle of the longest driven edge, zoomed to it
        data = page.js("window.roadloadMap.data")
        driven = [i for i, e in enumerate(data["ids"]) if e in rows and int(rows[e]["traversals"])]
        i = max(driven, key=lambda k: data["length_m"][k])
        x, y = page.js("""(i) => {
            const m = window.roadloadMap, layers = [];
            m.layers[Object.keys(m.layers)[0]].eachLayer(l => { if (l.rlIndex === i) layers.push(l); });
            m.map.fitBounds(layers[0].getBounds(), {padding: [200, 200], animate: false});
            const p = m.map.latLngToContainerPoint(layers[0].getCenter());
            const r = document.getElementById('rl-map').getBoundingClientRect();
            return [r.left + p.x, r.top + p.y];
        }""", i)
        page.page.mouse.move(x - 40, y - 40)
        page.page.mouse.move(x, y, steps=8)
        tip = page.page.locator(".leaflet-tooltip")
        tip.wait_for(timeout=5000)
        text = tip.inner_text()
        eid = data["ids"][i]
        assert f"edge {eid}" in text
        row = rows[eid]
        assert f"{float(row['wh_per_km']):.1f} Wh/km" in text
        assert f"traversals {row['traversals']}" in text
        assert f"length {data['length_m'][i]:.1f} m" in text
        assert "grade " in text
        # the legend names the quantity and its unit; the grade layer switches it
        legend = page.page.locator(".rl-legend")
        assert "battery energy per km [Wh/km]" in legend.inner_text()
        page.page.get_by_label(re.compile("road grade")).check()
        assert "road grade [%]" in legend.inner_text()
        assert page.page.locator("#rl-map path.rl-edge").count() == len(expected)
        assert page.errors == []
        assert page.requests == []
    finally:
        page.close()


@pytest.mark.sumo
def test_a_geographic_map_offline_asks_for_no_tiles(browser, tmp_path):
    out = tmp_path / "tezpur"
    assert cli.main(["-q", "run", "tezpur", "--end", "60", "--no-figures", "--out", str(out)]) == 0
    page = Offline(browser, out / "index.html")
    try:
        assert page.js("window.roadloadMap.data.crs") == "geo"
        assert page.js("window.roadloadMap.edges") == len(_normal_edges(TEZPUR / "tezpur.net.xml"))
        centre = page.js("[window.roadloadMap.map.getCenter().lat, window.roadloadMap.map.getCenter().lng]")
        assert centre[0] == pytest.approx(26.699, abs=0.01)
        assert centre[1] == pytest.approx(92.830, abs=0.01)
        # the tile layer is there to switch on, and off until then: nothing requested
        assert page.page.get_by_label(re.compile("OpenStreetMap")).is_checked() is False
        assert page.requests == []
        assert page.errors == []
    finally:
        page.close()


# ------------------------------------------------------------------ roadload compare
@pytest.fixture(scope="module")
def compare_report(tmp_path_factory):
    out = tmp_path_factory.mktemp("webmap") / "compare"
    assert cli.main(["-q", "compare", str(HILLTOWN / "hilltown_test.sumocfg"), "--strategies",
                     "shortest,eco-static", "--replications", "1", "--jobs", "1",
                     "--out", str(out)]) == 0
    return out


@pytest.mark.sumo
def test_compare_map_has_a_layer_per_od_pair_and_strategy(browser, compare_report):
    from roadload.compare.od import read_od_pairs

    pairs = read_od_pairs(HILLTOWN / "hilltown_test.od.xml")
    with open(compare_report / "trips.csv", newline="") as f:
        trips = list(csv.DictReader(f))
    page = Offline(browser, compare_report / "index.html")
    try:
        groups = page.js("Object.keys(window.roadloadMap.routes)")
        assert sorted(groups) == sorted(f"{p.id}: {s}" for p in pairs
                                        for s in ("shortest", "eco-static"))
        # every layer has its own checkbox, and switching one off removes its lines
        n_routes = page.page.locator("#rl-map path.rl-route").count()
        shown = page.js("window.roadloadMap.data.routes.length")
        assert n_routes == shown >= len(groups)
        first = f"{pairs[0].id}: eco-static"
        in_first = sum(1 for r in page.js("window.roadloadMap.data.routes") if r["group"] == first)
        page.page.get_by_label(first, exact=True).uncheck()
        assert page.page.locator("#rl-map path.rl-route").count() == n_routes - in_first
        # the routes drawn are the ones driven: the most frequent route's share is right
        label = page.js("window.roadloadMap.data.routes[0].label")
        od, strategy = page.js("window.roadloadMap.data.routes[0].group").split(": ")
        mine = [t["route"] for t in trips if t["od"] == od and t["strategy"] == strategy]
        top = max(set(mine), key=lambda r: (mine.count(r), r))
        assert f"{mine.count(top)} of {len(mine)} trips" in label
        # an origin and a destination per pair, where the pair's edges start and end
        markers = page.page.locator("#rl-map .rl-od")
        assert markers.count() == 2 * len(pairs)
        assert sorted(markers.all_inner_texts()) == ["D"] * len(pairs) + ["O"] * len(pairs)
        net = sumolib.net.readNet(str(HILLTOWN / "hilltown.net.xml"))
        for od in page.js("window.roadloadMap.data.ods"):
            pair = next(p for p in pairs if p.id == od["id"])
            start = net.getEdge(pair.from_edge).getLane(0).getShape()[0]
            end = net.getEdge(pair.to_edge).getLane(0).getShape()[-1]
            assert od["origin"] == pytest.approx(list(start), abs=0.06)
            assert od["destination"] == pytest.approx(list(end), abs=0.06)
        assert page.js("window.roadloadMap.edges") == len(net.getEdges())
        assert page.errors == []
        assert page.requests == []
    finally:
        page.close()


@pytest.mark.sumo
def test_compare_map_colours_the_edges_the_fleet_drove(compare_report):
    import json

    html = (compare_report / "index.html").read_text()
    data = json.loads(re.search(r"id='rl-map-data'>(.*?)</script>", html, re.S).group(1))
    code = {e: i for i, e in enumerate(data["ids"])}
    with open(compare_report / "trips.csv", newline="") as f:
        driven = {e for t in csv.DictReader(f) if t["completed"] == "True" for e in t["route"].split()}
    assert driven
    for e in driven:  # every edge of a completed trip was measured, with its energy
        assert data["traversals"][code[e]] > 0 and math.isfinite(data["wh_per_km"][code[e]])


def test_energies_pooled_over_runs_are_sums_then_ratios():
    # two runs on edge "a": 36 kJ over 1 km in 4 traversals, then 18 kJ over 1 km in
    # 2: 54 kJ = 15 Wh over 2 km -> 7.5 Wh/km, 2.5 Wh per traversal (hand-worked)
    from roadload.compare.engine import collect
    from types import SimpleNamespace

    run = lambda k, j, n: {"index": k, "trips": [], "status": "complete", "sumo_log": "",  # noqa: E731
                           "routing": {}, "edges": {"edge_id": ["a"], "battery_j": np.array([j]),
                                                    "distance_m": np.array([1000.0]),
                                                    "traversals": np.array([n])}}
    plan = SimpleNamespace(tasks=[SimpleNamespace(shared=False)] * 2)  # (no --penetration)
    pooled = collect(plan, [run(1, 18000.0, 2), run(0, 36000.0, 4)]).edges
    table = webmap.measured_edges(pooled)
    assert table["edge_id"] == ["a"] and table["traversals"].tolist() == [6]
    assert table["wh_per_km"][0] == pytest.approx(7.5)
    assert table["wh_per_traversal"][0] == pytest.approx(2.5)
