"""duarouter on edgedata.xml's ``routing_wh`` returns the routes of roadload's router.

SUMO's routers add up non-negative edge weights; ``routing_wh`` (roadload.io.edgedata)
is the energy reduced by a potential and split over the normal and internal edges
(roadload.routing.router.element_weights). On hilltown (hills up to 12 % grade, edges
that regenerate downhill), for the documented OD pairs and random ones:

- with nothing measured (the static model everywhere), duarouter's routes are those of
  the ``eco-static`` strategy of ``roadload compare`` (the same static_costs call as
  roadload.compare.fleet);
- on a run's edgedata.xml (measured energies where vehicles drove, the static model on
  the rest), duarouter's routes are those of roadload's Router on the same costs,
  rebuilt here from the run's edges.csv.

The real duarouter of the eclipse-sumo wheel; no mock.
"""

from __future__ import annotations

import random
import subprocess
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from roadload.io.vtypes import speed_kwargs
from roadload.io import edgedata
from roadload.io.net import road_graph
from roadload.io.reports import edge_table, write_edgedata
from roadload.io.sumo_tools import binary
from roadload.physics.accounting import EdgeTable
from roadload.physics.constants import DEFAULT_SETTINGS
from roadload.routing import router as routing
from roadload.sim.runner import VTypeCatalog
from sumo_builders import cli

pytestmark = pytest.mark.sumo

HERE = Path(__file__).resolve().parents[1] / "sumo_scenarios" / "hilltown"
NET = HERE / "hilltown.net.xml"
VTYPES = HERE / "vtypes.add.xml"
N_RANDOM = 30


@pytest.fixture(scope="module")
def graph():
    return road_graph(NET)


@pytest.fixture(scope="module")
def ev():
    catalog = VTypeCatalog([VTYPES])
    params, _ = catalog("ev_car")
    return params, catalog.defs["ev_car"]


@pytest.fixture(scope="module")
def pairs(graph):
    """The OD pairs of hilltown.od.xml and random pairs of edges with a route."""
    out = [(p.get("from"), p.get("to")) for p in ET.parse(HERE / "hilltown.od.xml").getroot()]
    rng = random.Random(27)
    router = routing.Router(graph, "passenger")
    length = routing.length_costs(graph)
    while len(out) < 8 + N_RANDOM:
        o, d = rng.sample(graph.edge_ids, 2)
        try:
            router.route(o, d, length)
        except Exception:
            continue
        out.append((o, d))
    return out


def duarouter(tmp: Path, weights: Path, pairs, depart_s: float = 0.0, extra=()):
    trips = tmp / "trips.xml"
    trips.write_text("<routes>\n" + "".join(
        f'    <trip id="t{k}" type="ev_car" depart="{depart_s}" from="{o}" to="{d}"/>\n'
        for k, (o, d) in enumerate(pairs)) + "</routes>\n")
    out = tmp / "routed.rou.xml"
    p = subprocess.run([binary("duarouter"), "-n", str(NET), "--additional-files", str(VTYPES),
                        "--route-files", str(trips), "--weight-files", str(weights),
                        "--weight-attribute", edgedata.ROUTING_ATTRIBUTE, "-o", str(out),
                        "--no-step-log", *extra], capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    routes = {v.get("id"): tuple(v.find("route").get("edges").split())
              for v in ET.parse(out).getroot().iter("vehicle")}
    return [routes[f"t{k}"] for k in range(len(pairs))], p.stderr


def test_with_nothing_measured_duarouter_gives_the_eco_static_routes(tmp_path, graph, ev, pairs):
    params, d = ev
    empty = EdgeTable(len(graph.edge_ids))
    w = edgedata.routing_weights(graph, "ev_car", params, d.attrs, edge_ids=graph.edge_ids,
                                 edges=empty, settings=DEFAULT_SETTINGS)
    assert w.measured_edges == 0 and w.clamped_arcs == 0
    assert w.unplaced_arcs == 0 and w.shared_internal == 0
    assert min(w.edge_wh.values()) >= 0 and min(w.internal_wh.values()) >= 0
    path = tmp_path / "edgedata.xml"
    write_edgedata(path, edge_table(empty, graph.edge_ids), 0.0, 600.0, routing=w)
    got, stderr = duarouter(tmp_path, path, pairs)
    assert "No interval matches" not in stderr
    # roadload compare's eco-static strategy (roadload.compare.fleet.FleetController)
    static = routing.static_costs(graph, params, stops=routing.StopModel(),
                                  **speed_kwargs(d.attrs, d.where))
    router = routing.Router(graph, d.attrs.get("vClass", "passenger"))
    want = [router.route(o, dd, static).edges for o, dd in pairs]
    assert got == want
    # the energy itself routed the same would not be: duarouter on the static energy
    # per edge (negative downhill) takes other routes for some pairs
    raw = tmp_path / "raw.xml"
    raw.write_text("<meandata><interval begin=\"0\" end=\"600\">\n" + "".join(
        f'<edge id="{e}" {edgedata.ROUTING_ATTRIBUTE}="{v / 3600.0!r}"/>\n'
        for e, v in zip(graph.edge_ids, static.edge_j)) + "</interval></meandata>\n")
    naive, _ = duarouter(tmp_path, raw, pairs)
    assert naive != want


@pytest.fixture(scope="module")
def run_report(tmp_path_factory):
    out = tmp_path_factory.mktemp("edgedata") / "out"
    r = cli("-q", "run", "hilltown", "--end", "300", "--out", out, "--no-figures")
    assert r.returncode == 0, r.stderr
    return out


def test_on_a_run_duarouter_gives_the_routes_on_the_measured_energies(
        tmp_path, graph, ev, pairs, run_report):
    params, d = ev
    root = ET.parse(run_report / "edgedata.xml").getroot()
    interval = root.find("interval")
    # the interval covers the whole run: from 0 to the end of its last step
    assert float(interval.get("begin")) == 0.0 and float(interval.get("end")) == 300.0
    rows = {e.get("id"): e.attrib for e in interval.iter("edge")}
    # every normal edge and every internal edge of a connection has a weight >= 0
    internal = {x for chain in graph.arc_internal for x in chain}
    assert set(rows) == set(graph.edge_ids) | internal
    assert all(float(a[edgedata.ROUTING_ATTRIBUTE]) >= 0 for a in rows.values())
    # energy_wh only where vehicles drove; some edges regenerate (negative)
    measured = pd.read_csv(run_report / "edges.csv").set_index("edge_id")
    driven = measured.index[measured["traversals"] > 0]
    assert {e for e, a in rows.items() if "energy_wh" in a} == set(driven)
    assert (measured["wh_per_traversal"] < 0).any()
    assert 0 < len(driven) < graph.n_edges
    # the same costs, built here from edges.csv: measured where driven, static elsewhere
    static = routing.static_costs(graph, params, stops=routing.StopModel(),
                                  **speed_kwargs(d.attrs, d.where))
    mask = np.zeros(graph.n_edges, dtype=bool)
    value = np.zeros(graph.n_edges)
    for e in driven:
        mask[graph.code_of[e]] = True
        value[graph.code_of[e]] = measured.loc[e, "battery_wh"] / measured.loc[e, "traversals"] * 3600.0
    costs = routing.measured_costs(graph, static, value, mask)
    router = routing.Router(graph, d.attrs.get("vClass", "passenger"))
    want = [router.route(o, dd, costs).edges for o, dd in pairs]
    got, stderr = duarouter(tmp_path, run_report / "edgedata.xml", pairs)
    assert "No interval matches" not in stderr
    assert got == want
    # a trip that departs at the end of the run reads the weights with --weights.expand
    late, stderr = duarouter(tmp_path, run_report / "edgedata.xml", pairs[:8], depart_s=299.0,
                             extra=("--weights.expand",))
    assert late == want[:8] and "No interval matches" not in stderr


def test_element_weights_sum_to_the_reduced_route_cost(graph, ev, pairs):
    """The split is exact: along any route, the weights of its edges but the last and of
    the connections' internal edges are the reduced arc costs plus w(O) − w(D)."""
    params, d = ev
    static = routing.static_costs(graph, params, **speed_kwargs(d.attrs, d.where))
    w = routing.element_weights(graph, static, "passenger")
    reduced = routing.reduced_arc_costs(graph, static)
    for o, dd in pairs[:10]:
        route = routing.Router(graph, "passenger").route(o, dd, static).edges
        codes, steps = graph.route_steps(route)
        total = 0.0
        arcs_sum = 0.0
        for k, arcs in enumerate(steps):
            best = arcs[np.argmin(reduced[arcs])]
            total += w.edge[codes[k]] + w.internal[graph.arc_internal[best][0]]
            arcs_sum += reduced[best]
        assert total == pytest.approx(arcs_sum + w.edge[codes[0]] - w.edge[codes[-1]],
                                      rel=1e-12, abs=1e-6)
