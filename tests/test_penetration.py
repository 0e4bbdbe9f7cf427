"""``roadload compare --penetration / --reroute-period``: the configuration's own EVs routed,
en-route rerouting, the whole network's statistics.

The simulation tests run the real SUMO (libsumo) on the reduced hilltown configuration
(``hilltown_test.sumocfg``, 0.2 s steps, its medium background demand, every background
vehicle an ``ev_car``), ended early to keep them short.
"""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from numpy.testing import assert_array_equal

from roadload.cli import main as cli
from roadload.compare.engine import CompareOptions, _run_task, plan
from roadload.compare.network import network_summary, vehicles_frame
from roadload.compare.penetration import draw, route_file_evs, threshold
from roadload.errors import UserError
from roadload.io.net import road_graph
from roadload.physics.battery import J_PER_WH
from roadload.routing import router as routing
from roadload.routing.search import DestinationTrees
from roadload.sim.runner import RunOptions, VTypeCatalog, read_sumocfg, run

from sumo_builders import HILLTOWN, HILLTOWN_TEST, run_cli

TEST_CFG = HILLTOWN_TEST


def _vtype_only_config(tmp_path: Path) -> Path:
    """hilltown's network, a route file with the vType and no vehicle."""
    import re

    vtype = re.search(r"<vType .*?</vType>", (HILLTOWN / "vtypes.add.xml").read_text(), re.S).group(0)
    (tmp_path / "v.rou.xml").write_text(f"<routes>\n{vtype}\n</routes>\n")
    cfg = tmp_path / "empty.sumocfg"
    cfg.write_text(f'<configuration><input><net-file value="{HILLTOWN / "hilltown.net.xml"}"/>'
                   f'<route-files value="v.rou.xml"/></input><time><end value="100"/></time>'
                   f'</configuration>')
    return cfg


# ------------------------------------------------------------------ bad input
# (the options' own mistakes: tests/test_compare.py, test_bad_options_fail_with_one_line...)
def test_a_configuration_without_ev_trips_is_refused(tmp_path, capsys):
    cfg = _vtype_only_config(tmp_path)
    out = tmp_path / "report"
    code, _, err = run_cli(["compare", str(cfg), "--od", "none", "--penetration", "0.5",
                            "--out", str(out)], capsys)
    assert code == 2
    assert "no EV trips to route" in err and "v.rou.xml" in err
    assert len(err.strip().splitlines()) == 1 and "Traceback" not in err
    assert not out.exists()


def test_a_malformed_or_missing_route_file_is_one_message_with_its_place(tmp_path):
    bad = tmp_path / "bad.rou.xml"
    bad.write_text('<routes>\n<vehicle id="a" type="x">\n</routes>\n')
    with pytest.raises(UserError, match=r"bad\.rou\.xml:3: malformed XML: mismatched tag"):
        route_file_evs([bad], lambda t: True)
    with pytest.raises(UserError, match=r"none\.rou\.xml: cannot read route file"):
        route_file_evs([tmp_path / "none.rou.xml"], lambda t: True)


# ------------------------------------------------------------------ choosing the vehicles
def test_the_chosen_share_is_exact_nested_and_seeded():
    files = read_sumocfg(TEST_CFG)
    catalog = VTypeCatalog(files.route_files + files.additional_files)
    ids, flows, types = route_file_evs(files.route_files, lambda t: catalog.defs[t].electric)
    assert flows == 0 and types == {"ev_car"} and len(ids) == 938  # every <vehicle> of the file
    chosen = {}
    for seed in (1, 2):
        for p in (0.0, 0.1, 0.5, 1.0):
            t = threshold(seed, ids, p)
            chosen[seed, p] = {v for v in ids if draw(seed, v) <= t}
            assert len(chosen[seed, p]) == round(p * len(ids))
    for seed in (1, 2):
        assert chosen[seed, 0.1] <= chosen[seed, 0.5] <= chosen[seed, 1.0]
    assert chosen[1, 0.5] != chosen[2, 0.5]  # another draw in another replication
    assert draw(1, "bg_medium_0") == draw(1, "bg_medium_0")  # a hash, not a random state


# ------------------------------------------------------------------ the searches
def test_destination_trees_find_the_routers_least_cost_routes():
    graph = road_graph(HILLTOWN / "hilltown.net.xml")
    files = read_sumocfg(TEST_CFG)
    catalog = VTypeCatalog(files.route_files + files.additional_files)
    params, _ = catalog("ev_car")
    router = routing.Router(graph, "passenger")
    trees = DestinationTrees(router)
    rng = np.random.default_rng(7)
    allowed = np.flatnonzero(graph.edge_mask("passenger"))
    origins = rng.choice(allowed, 300)
    dests = rng.choice(allowed, 300)
    for costs in (routing.length_costs(graph), routing.static_costs(graph, params)):
        paths = trees.routes(origins, dests, costs)
        same = 0
        for o, d, path in zip(origins, dests, paths):
            try:
                ref = router.route(graph.edge_ids[o], graph.edge_ids[d], costs)
            except UserError:
                assert path is None
                continue
            got = tuple(graph.edge_ids[c] for c in path)
            assert got[0] == ref.edges[0] and got[-1] == ref.edges[-1]
            assert routing.route_cost(graph, costs, path) == pytest.approx(ref.cost, rel=1e-12, abs=1e-9)
            same += got == ref.edges
        if costs.unit == "J":  # no ties among energies: the very same routes
            assert same == len([p for p in paths if p is not None])
        # a search bounded by a route each vehicle has (here: the route found, so the
        # bound is tight) finds the same routes in fresh trees
        bounded = DestinationTrees(router)
        bounds = [bounded.route_bound(p, costs) if p is not None else np.inf for p in paths]
        assert bounded.routes(origins, dests, costs, bounds) == paths
    # one search per destination and cost set, however many vehicles go there
    assert trees.searches == 2 * len(set(dests.tolist()))
    assert bounded.searches >= len(set(dests.tolist()))


# ------------------------------------------------------------------ p = 0 is `roadload run`
@pytest.mark.sumo
@pytest.mark.parametrize("max_end", [100.0, None])
def test_p0_equals_a_plain_roadload_run_vehicle_for_vehicle(max_end):
    p = plan(CompareOptions(config=str(TEST_CFG), strategies=("shortest", "eco-dynamic"),
                            replications=1, seed=3, od_file="none", penetrations=(0.0,),
                            end_s=100.0, max_end_s=max_end, reroute_periods_s=(0.0, 30.0)))
    assert len(p.tasks) == 1 and p.tasks[0].shared  # one run serves every strategy and period
    got = _run_task(p.tasks[0])
    plain = run(RunOptions(config=str(TEST_CFG), end_s=100.0, seed=3))
    meta, totals = plain.listener.vehicle_totals()
    ref = {m["vehicle_id"]: (float(totals["battery_j"][i]) / J_PER_WH, m["status"], float(totals["distance_m"][i]))
           for i, m in enumerate(meta)}
    rows = {v["vehicle"]: v for v in got["vehicles"]}
    assert not any(v["routed"] for v in rows.values())
    if max_end == 100.0:  # stopped at the end as `roadload run` is: every vehicle
        assert set(rows) == set(ref) and len(ref) > 50
        keys = sorted(ref)
    else:  # running on past the end changes nothing before it
        keys = sorted(k for k, v in rows.items() if v["arrived_by_end"])
        assert len(keys) > 0 and {k for k in ref if ref[k][1] == "arrived"} == set(keys)
        assert got["end_time_s"] > 100.0
    assert_array_equal([rows[k]["energy_wh"] for k in keys], [ref[k][0] for k in keys])
    assert_array_equal([rows[k]["distance_m"] for k in keys], [ref[k][2] for k in keys])


@pytest.mark.sumo
def test_p0_through_the_command_line_equals_roadload_run(tmp_path):
    assert cli.main(["-q", "run", str(TEST_CFG), "--end", "100", "--seed", "3", "--no-figures",
                     "--out", str(tmp_path / "run")]) == 0
    assert cli.main(["-q", "compare", str(TEST_CFG), "--od", "none", "--penetration", "0",
                     "--strategies", "shortest", "--replications", "1", "--seed", "3", "--end", "100",
                     "--max-end", "100", "--out", str(tmp_path / "cmp")]) == 0
    ran = pd.read_csv(tmp_path / "run" / "vehicles.csv").set_index("vehicle_id").sort_index()
    cmp = pd.read_csv(tmp_path / "cmp" / "vehicles.csv").set_index("vehicle").sort_index()
    assert list(ran.index) == list(cmp.index)
    # compare's tables carry 6 significant digits, run's 10
    assert np.allclose(cmp["energy_wh"], ran["battery_wh"], rtol=5e-6, atol=1e-9)


# ------------------------------------------------------------------ the whole network
@pytest.fixture(scope="module")
def network_report(tmp_path_factory):
    out = tmp_path_factory.mktemp("network") / "report"
    code = cli.main(["-q", "compare", str(TEST_CFG), "--od", "none", "--penetration", "0,0.5,1",
                     "--reroute-period", "0,20", "--strategies", "shortest,eco-dynamic",
                     "--adaptation-steps", "0", "--adaptation-interval", "10",
                     "--replications", "2", "--jobs", "2", "--end", "120", "--out", str(out)])
    assert code == 0
    return out


@pytest.mark.sumo
def test_the_same_vehicles_are_routed_under_every_strategy(network_report):
    v = pd.read_csv(network_report / "vehicles.csv")
    assert set(v["penetration"]) == {0, 0.5, 1}
    assert not v[v["penetration"] == 0]["routed"].any()
    for (share, period, rep), sub in v.groupby(["penetration", "reroute_period_s", "replication"]):
        sets = [frozenset(s[s["routed"]]["vehicle"]) for _, s in sub.groupby("strategy")]
        assert len(sets) == 2 and sets[0] == sets[1]
        if share == 1:
            assert sub["routed"].all()
        seed = int(sub["seed"].iloc[0])
        files = read_sumocfg(TEST_CFG)
        ids, _, _ = route_file_evs(files.route_files, lambda t: True)
        t = threshold(seed, ids, share)
        assert sets[0] == {x for x in sub["vehicle"] if draw(seed, x) <= t}
    r0 = v[(v["penetration"] == 0.5) & (v["replication"] == 0)]
    r1 = v[(v["penetration"] == 0.5) & (v["replication"] == 1)]
    assert set(r0[r0["routed"]]["vehicle"]) != set(r1[r1["routed"]]["vehicle"])


@pytest.mark.sumo
def test_rerouting_replans_every_period_from_the_current_edge(network_report):
    routing_df = pd.read_csv(network_report / "routing.csv")
    doc = json.loads((network_report / "compare.json").read_text())
    v = pd.read_csv(network_report / "vehicles.csv")
    assert "network" in doc and doc["network"]
    # the reroutes column: only with a period, and eco-dynamic's noisy weights move some
    assert v[v["reroute_period_s"] == 0]["reroutes"].sum() == 0
    dyn = v[(v["reroute_period_s"] == 20) & (v["strategy"] == "eco-dynamic") & (v["penetration"] == 1)]
    assert dyn["reroutes"].sum() > 0
    # a vehicle is re-planned at most at depart + k·20 s before it arrives
    assert (dyn["reroutes"] <= np.floor(dyn["travel_time_s"].fillna(1e9) / 20)).all()
    assert "routings" in routing_df.columns


@pytest.mark.sumo
def test_network_statistics_are_paired_and_p0_is_the_baseline(network_report):
    net = pd.read_csv(network_report / "network.csv")
    v = pd.read_csv(network_report / "vehicles.csv")
    assert (network_report / "saving_vs_penetration.png").stat().st_size > 10_000
    html = (network_report / "index.html").read_text()
    assert "saving_vs_penetration.png" in html and "The whole network" in html
    base = net[net["penetration"] == 0]
    assert np.allclose(base["energy_saved_all_pct"], 0.0)  # p = 0 against itself
    # the same p = 0 run for every strategy and period
    assert base["energy_all_kwh"].nunique() == 1
    # recompute one case by hand: paired = completed under both strategies here and at p = 0
    case = v[(v["penetration"] == 0.5) & (v["reroute_period_s"] == 20)]
    zero = v[(v["penetration"] == 0) & (v["reroute_period_s"] == 20)]
    savings = {"shortest": [], "eco-dynamic": []}
    for rep in (0, 1):
        c, z = case[case["replication"] == rep], zero[zero["replication"] == rep]
        ok = None
        for frame in (c, z):
            for s in ("shortest", "eco-dynamic"):
                done = set(frame[(frame["strategy"] == s) & frame["completed"]]["vehicle"])
                ok = done if ok is None else ok & done
        for s in savings:
            e = c[(c["strategy"] == s) & c["vehicle"].isin(ok)]["energy_wh"].sum()
            e0 = z[(z["strategy"] == s) & z["vehicle"].isin(ok)]["energy_wh"].sum()
            savings[s].append(100 * (1 - e / e0))
    for s, vals in savings.items():
        row = net[(net["penetration"] == 0.5) & (net["reroute_period_s"] == 20) & (net["strategy"] == s)]
        assert row["energy_saved_all_pct"].iloc[0] == pytest.approx(np.mean(vals), rel=1e-4, abs=1e-4)
        assert math.isfinite(row["energy_saved_all_ci95_pct"].iloc[0])
        # all = routed + rest
        assert row["energy_all_kwh"].iloc[0] == pytest.approx(
            row["energy_routed_kwh"].iloc[0] + row["energy_rest_kwh"].iloc[0], rel=1e-5)


def test_pairing_drops_a_vehicle_that_did_not_finish_somewhere():
    """A synthetic result: vehicle b did not complete under eco-static at p = 1."""
    class Opts:
        strategies = ("shortest", "eco-static")

    class Plan:
        options = Opts()

    def row(vid, s, p, done, e, routed):
        return {"demand": "(config)", "penetration": p, "reroute_period_s": 0.0, "replication": 0,
                "seed": 1, "strategy": s, "vehicle": vid, "vtype": "ev", "routed": routed,
                "depart_s": 0.0, "arrival_s": 10.0 if done else math.nan,
                "travel_time_s": 10.0 if done else math.nan, "distance_m": 100.0, "energy_wh": e,
                "teleports": 0, "completed": done, "arrived_by_end": done, "reroutes": 0}

    class Result:
        plan = Plan()
        vehicles = [row(x, s, 0.0, True, 10.0, False) for x in "abc" for s in Opts.strategies] + [
            row("a", "shortest", 1.0, True, 9.0, True), row("b", "shortest", 1.0, True, 9.0, True),
            row("c", "shortest", 1.0, True, 9.0, True), row("a", "eco-static", 1.0, True, 8.0, True),
            row("b", "eco-static", 1.0, False, 1.0, True), row("c", "eco-static", 1.0, True, 8.0, True)]

    v = vehicles_frame(Result())
    paired = v[v["paired"]]
    assert set(paired[paired["penetration"] == 1]["vehicle"]) == {"a", "c"}
    net = network_summary(Result(), v).set_index(["penetration", "strategy"])
    assert net.loc[(1.0, "eco-static"), "energy_saved_all_pct"] == pytest.approx(20.0)
    assert net.loc[(1.0, "shortest"), "energy_saved_all_pct"] == pytest.approx(10.0)
    assert net.loc[(1.0, "eco-static"), "paired"] == 2 and net.loc[(1.0, "eco-static"), "pairing_below_90pct"]


@pytest.mark.sumo
def test_the_od_fleet_and_penetration_together(tmp_path):
    out = tmp_path / "report"
    assert cli.main(["-q", "compare", str(TEST_CFG), "--penetration", "0,0.5", "--reroute-period", "30",
                     "--strategies", "shortest,eco-static", "--replications", "1", "--end", "160",
                     "--out", str(out)]) == 0
    trips = pd.read_csv(out / "trips.csv")
    v = pd.read_csv(out / "vehicles.csv")
    head = pd.read_csv(out / "headline.csv")
    # the fleet's statistics per case; the fleet is not among the configuration's EVs
    assert set(head["demand"]) == {"(config) p=0 reroute=30s", "(config) p=0.5 reroute=30s"}
    assert set(trips["demand"]) == set(head["demand"]) and trips["vehicle"].str.startswith("fleet.").all()
    assert not v["vehicle"].str.startswith("fleet.").any()
    assert len(trips) == 2 * 2 * 8  # 2 cases x 2 strategies x the 8 fleet trips
    # with a fleet, p = 0 differs by strategy (the fleet's routes): one run each
    routing_df = pd.read_csv(out / "routing.csv")
    assert len(routing_df) == 4
    # the same vehicles chosen under both strategies (those that departed in both runs)
    half = v[v["penetration"] == 0.5].pivot(index="vehicle", columns="strategy", values="routed").dropna()
    assert half["shortest"].sum() > 20 and (half["shortest"] == half["eco-static"]).all()


@pytest.mark.sumo
def test_the_same_inputs_give_a_byte_identical_network_report(tmp_path):
    args = ["-q", "compare", str(TEST_CFG), "--od", "none", "--penetration", "0,0.5",
            "--reroute-period", "20", "--strategies", "fastest", "--replications", "1",
            "--end", "60"]
    for name in ("a", "b"):
        assert cli.main([*args, "--out", str(tmp_path / name)]) == 0
    files = sorted(p.name for p in (tmp_path / "a").iterdir() if p.is_file())  # (not store/)
    assert {"vehicles.csv", "network.csv", "saving_vs_penetration.png", "compare.json"} <= set(files)
    for name in files:
        if name != "sumo.log":  # (where SUMO may write its timings)
            assert (tmp_path / "a" / name).read_bytes() == (tmp_path / "b" / name).read_bytes(), name
