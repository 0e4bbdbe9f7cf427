"""The step listener in real SUMO traffic: slots, teleports, removals, depletion, wind,
surfaces, and the same numbers over libsumo and traci."""

from __future__ import annotations

import subprocess
import xml.etree.ElementTree as ET
from collections import defaultdict

import numpy as np
import pytest
from numpy.testing import assert_allclose

from roadload.sim import adapter
from roadload.physics.constants import SUMO_COMPAT
from roadload.sim.listener import RoadLoadListener
from roadload.sim.runner import RunOptions, VTypeCatalog, prepare, run, sumo_arguments
from sumo_builders import EDGES, hill_scenario, routes_xml

pytestmark = pytest.mark.sumo


def totals(res):
    meta, tot = res.listener.vehicle_totals()
    return {m["vehicle_id"]: {**m, **{k: v[i] for k, v in tot.items()}} for i, m in enumerate(meta)}


def fcd_rows(path):
    rows = defaultdict(list)
    for ts in ET.parse(path).getroot():
        for v in ts:
            rows[v.get("id")].append((float(ts.get("time")), float(v.get("speed"))))
    return rows


def listener_run(cfg, *, attach=False, from_files=True):
    """Run ``cfg`` with a RoadLoadListener built by hand (not roadload.sim.runner.run): stepped
    by this loop, or called by SUMO itself (``attach``); vTypes from the configuration's
    files or, with ``from_files=False``, read from the simulation. Returns (listener,
    vType catalog)."""
    files, catalog, lanes, factors = prepare(RunOptions(config=cfg))
    conn = adapter.start(sumo_arguments(files, RunOptions()))
    try:
        if from_files:
            catalog.conn = conn
        else:
            catalog = VTypeCatalog([], conn=conn)
        lis = RoadLoadListener(conn, lanes, catalog, rolling_factor=factors)
        if attach:
            adapter.attach_listener(conn, lis)
        while conn.running():
            conn.step()
            if not attach:
                lis.step()
        lis.finish()
    finally:
        conn.close()
    return lis, catalog


def test_a_teleport_jump_is_not_driving(tmp_path):
    extra = """    <vehicle id="blocker" type="ev" route="r" depart="0" departSpeed="0">
        <stop lane="AB_0" endPos="200" duration="100"/>
    </vehicle>
    <vehicle id="stuck" type="ev" route="r" depart="5"/>
"""
    routes = routes_xml(0).replace('    <vehicle id="car0" type="ice" route="r" depart="3"/>\n', "")
    routes = routes.replace("</routes>", extra + "</routes>")
    cfg = hill_scenario(tmp_path, routes=routes)
    fcd = tmp_path / "fcd.xml"
    res = run(RunOptions(config=cfg, settings=SUMO_COMPAT, surfaces=False,
                         sumo_args=("--time-to-teleport", "10", "--fcd-output", str(fcd),
                                    "--precision", "6")))
    t = totals(res)
    assert t["stuck"]["teleports"] == 1 and t["blocker"]["teleports"] == 0
    assert "Teleporting vehicle 'stuck'" in res.sumo_log
    rows = fcd_rows(fcd)
    # SUMO's rule (end-of-step speed): distance = Σ v·Δt over the counted steps. The
    # insertion row is not counted; for 'stuck' the row where the teleport ended (it
    # reappears 200 m further on, at full speed) is counted at rest, as SUMO's battery
    # device counts it (test_the_step_a_teleport_ends_is_charged_as_by_sumo): no distance.
    jump_row = [r for r in rows["stuck"] if r[1] > 19.0 and r[0] < 40]
    assert len(jump_row) == 1
    expected = sum(v for _, v in rows["stuck"][1:]) - jump_row[0][1]
    assert t["stuck"]["distance_m"] == pytest.approx(expected, rel=1e-9)
    assert t["blocker"]["distance_m"] == pytest.approx(sum(v for _, v in rows["blocker"][1:]),
                                                       rel=1e-9)
    assert t["stuck"]["distance_m"] < t["blocker"]["distance_m"] - 150.0
    assert t["stuck"]["steps"] == len(rows["stuck"]) - 1


def test_the_step_a_teleport_ends_is_charged_as_by_sumo(tmp_path):
    """SUMO's battery device charges the step in which a teleport ends (the auxiliaries
    at rest, though the vehicle is put back at full speed); so does the listener, and
    every step of both vehicles is SUMO's (--sumo-compat --grade-source sumo; issue 27:
    on the city 227 such steps, 6.4 Wh, were missing)."""
    import xml.etree.ElementTree as ET

    extra = """    <vehicle id="blocker" type="ev" route="r" depart="0" departSpeed="0">
        <stop lane="AB_0" endPos="200" duration="100"/>
    </vehicle>
    <vehicle id="stuck" type="ev" route="r" depart="5"/>
"""
    routes = routes_xml(0).replace('    <vehicle id="car0" type="ice" route="r" depart="3"/>\n', "")
    cfg = hill_scenario(tmp_path, routes=routes.replace("</routes>", extra + "</routes>"))
    battery = tmp_path / "battery.xml"
    steps = {}

    def per_step(lis, time_s):
        for vid in ("blocker", "stuck"):
            s = lis.slot_of(vid)
            if s is not None:
                steps[(vid, time_s)] = lis.table.battery_j[s] / 3600.0

    res = run(RunOptions(config=cfg, settings=SUMO_COMPAT, surfaces=False,
                         grade_source="sumo", hooks=(per_step,),
                         sumo_args=("--time-to-teleport", "10", "--device.battery.probability",
                                    "1", "--battery-output", str(battery),
                                    "--battery-output.precision", "8")))
    end = [l for l in res.sumo_log.splitlines() if "'stuck' ends teleporting" in l]
    assert len(end) == 1
    t_end = float(end[0].rsplit("time=", 1)[1].rstrip("."))
    sumo = {(v.get("id"), float(ts.get("time"))): (float(v.get("energyConsumed")),
                                                    float(v.get("speed")))
            for ts in ET.parse(battery).getroot() for v in ts}
    wh, speed = sumo[("stuck", t_end)]
    assert speed > 15.0 and wh > 0  # put back at speed, charged the auxiliaries (200 W)
    assert wh == pytest.approx(200.0 / 3600.0, abs=5.1e-9)
    ours = {}
    for vid in ("blocker", "stuck"):
        times = sorted(t for v, t in steps if v == vid)
        ours.update({(vid, t): steps[(vid, t)] - steps.get((vid, p), 0.0)
                     for p, t in zip([None] + times[:-1], times)})
    assert ours[("stuck", t_end)] == pytest.approx(wh, abs=5.1e-9)
    for key, (e, _) in sumo.items():
        assert ours.get(key, 0.0) == pytest.approx(e, abs=5.1e-9), key


def test_removed_and_arrived_vehicles_keep_their_totals(tmp_path):
    cfg = hill_scenario(tmp_path, n_cars=8)
    removed = {}

    seen_types = set()

    def remove_ev2(lis, time_s):
        running = [v for v in lis.conn.api.vehicle.getIDList() if lis.slot_of(v) is not None]
        seen_types.update(lis.slot_vtypes([lis.slot_of(v) for v in running]))
        if time_s == 30.0 and "ev2" in running:
            removed["energy_j"] = lis.table.battery_j[lis.slot_of("ev2")]
            lis.conn.api.vehicle.remove("ev2")

    files, catalog, lanes, factors = prepare(RunOptions(config=cfg))
    conn = adapter.start(sumo_arguments(files, RunOptions()))
    try:
        catalog.conn = conn
        lis = RoadLoadListener(conn, lanes, catalog, hooks=[remove_ev2], capacity=1)
        while conn.running():
            conn.step()
            lis.step()
        lis.finish()
    finally:
        conn.close()
    meta, tot = lis.vehicle_totals()
    by_id = {m["vehicle_id"]: i for i, m in enumerate(meta)}
    assert sorted(by_id) == sorted(f"ev{i}" for i in range(8))
    assert seen_types == {"ev"}
    i = by_id["ev2"]
    # removed after step 30 (by the hook): noticed, and closed, in step 31
    assert meta[i]["status"] == "removed" and meta[i]["arrival_s"] == 31.0
    assert tot["battery_j"][i] == pytest.approx(removed["energy_j"])
    assert tot["distance_m"][i] < 500
    assert all(tot["distance_m"][by_id[f"ev{k}"]] > 1400 for k in (0, 1, 3))
    assert lis.skipped["ice"].vehicles == 1


def test_a_freed_slot_is_reused_and_each_vehicle_keeps_its_own_totals(tmp_path, monkeypatch):
    """Three vehicles drive the route one after the other (each departs after the one
    before has arrived). Closed slots are freed in batches of CLOSE_BATCH (64): in the
    default run each vehicle has a slot of its own; with a batch of one each slot is
    freed at arrival, and the second and third vehicle get the slot the first one had.
    The totals of the two runs are the same, number for number."""
    import roadload.sim.book

    vehicles = "".join(f'    <vehicle id="late{k}" type="ev" route="r" depart="{400 * k}" '
                       f'departSpeed="0"/>\n' for k in (1, 2))
    cfg = hill_scenario(tmp_path, routes=routes_xml(1, extra_vehicles=vehicles))
    ids = ("ev0", "late1", "late2")
    runs = {}
    for batch in (64, 1):
        monkeypatch.setattr(roadload.sim.book, "CLOSE_BATCH", batch)
        slot_users = defaultdict(list)

        def record(lis, time_s):
            for v in ids:
                s = lis.slot_of(v)
                if s is not None and v not in slot_users[s]:
                    slot_users[s].append(v)

        res = run(RunOptions(config=cfg, surfaces=False, hooks=(record,)))
        runs[batch] = (totals(res), sorted(slot_users.values()))
    (own, own_slots), (reused, reused_slots) = runs[64], runs[1]
    assert own_slots == [["ev0"], ["late1"], ["late2"]]
    assert reused_slots == [["ev0", "late1", "late2"]]
    assert own["late1"]["depart_s"] > own["ev0"]["arrival_s"]
    assert own["late2"]["depart_s"] > own["late1"]["arrival_s"]
    assert all(own[v]["status"] == "arrived" and own[v]["distance_m"] > 1400 for v in ids)
    assert sorted(own) == sorted(reused)
    for v in own:
        for key, value in own[v].items():
            assert reused[v][key] == value or (value != value and reused[v][key] != reused[v][key]), (v, key)


def test_depletion_is_reported_with_time_and_place_and_energy_not_hidden(tmp_path):
    routes = routes_xml(2).replace('value="40000"', 'value="60"').replace(
        'key="device.battery.chargeLevel" value="30000"', 'key="device.battery.chargeLevel" value="60"')
    cfg = hill_scenario(tmp_path, routes=routes)
    res = run(RunOptions(config=cfg, surfaces=False))
    t = totals(res)
    for vid in ("ev0", "ev1"):
        v = t[vid]
        assert v["depleted"]
        # clamped at 0 when it ran out; regeneration downhill may recharge it later
        assert 0.0 <= v["charge_wh"] < 60.0
        assert v["battery_j"] / 3600 > 60.0              # what it needed, not clamped
        assert v["depleted_edge"] >= 0 and 0 <= v["depleted_pos_m"] <= 410
        assert 0 < v["depleted_time_s"] - v["depart_s"] < 60
    dep = {d["vehicle_id"]: d for d in res.listener.depletions}
    assert set(dep) == {"ev0", "ev1"} and dep["ev0"]["edge"] in ("AB", "BC")


def test_traci_gives_the_same_numbers_as_libsumo(tmp_path):
    cfg = hill_scenario(tmp_path, n_cars=3)
    a = totals(run(RunOptions(config=cfg, backend="libsumo")))
    b = totals(run(RunOptions(config=cfg, backend="traci")))
    assert a.keys() == b.keys()
    for k in a:
        assert_allclose(b[k]["battery_j"], a[k]["battery_j"], rtol=1e-12)
        assert_allclose(b[k]["distance_m"], a[k]["distance_m"], rtol=1e-12)


def test_traci_and_libsumo_on_hilltown_differ_only_by_the_lane_tracking():
    """Over traci the listener reads every lane every step; over libsumo it tracks the
    lanes (lane_reads="on-change") and sees a sideways lane change only at its next lane
    read. On hilltown's curved two-lane edges the lanes differ in length, so a vehicle
    on the neighbouring lane is looked up at another point: 39 of 125 vehicles differ,
    by up to 2.9e-5 of their energy (issue 27, docs/plugin.md "Lanes read on change").
    With lane_reads="always" libsumo gives traci's numbers to the last bit."""
    from sumo_builders import HILLTOWN_TEST

    def energies(**kw):
        meta, tot = run(RunOptions(config=HILLTOWN_TEST, end_s=200, **kw)).listener.vehicle_totals()
        return {m["vehicle_id"]: (tot["battery_j"][i], tot["distance_m"][i])
                for i, m in enumerate(meta)}

    traci = energies(backend="traci")
    always = energies(lane_reads="always")
    tracked = energies()
    assert always.keys() == traci.keys() == tracked.keys()
    assert always == traci
    rel = np.array([abs(tracked[k][0] - traci[k][0]) / abs(traci[k][0]) for k in traci])
    assert 0 < (rel > 0).sum() < len(rel) // 2
    assert rel.max() < 5e-5
    # the distances are the same: only the road under the vehicle differs
    assert all(tracked[k][1] == pytest.approx(traci[k][1], rel=1e-12) for k in traci)


@pytest.mark.parametrize("backend", ["libsumo", "traci"])
def test_acceleration_from_the_speeds_equals_sumos(tmp_path, backend):
    cfg = hill_scenario(tmp_path, n_cars=4)
    a = totals(run(RunOptions(config=cfg, accel_source="speed", backend=backend)))
    b = totals(run(RunOptions(config=cfg, accel_source="sumo", backend=backend)))
    for k in a:
        assert_allclose(a[k]["inertia_j"], b[k]["inertia_j"], rtol=1e-9)
        assert_allclose(a[k]["battery_j"], b[k]["battery_j"], rtol=1e-9)


def test_as_a_sumo_step_listener(tmp_path):
    """attach_listener: SUMO itself calls step() at the end of each simulationStep."""
    cfg = hill_scenario(tmp_path, n_cars=3)
    direct = totals(run(RunOptions(config=cfg)))
    lis, _ = listener_run(cfg, attach=True)
    meta, tot = lis.vehicle_totals()
    for i, m in enumerate(meta):
        assert_allclose(tot["battery_j"][i], direct[m["vehicle_id"]]["battery_j"], rtol=1e-12)


def test_head_wind_costs_and_tail_wind_saves(tmp_path):
    # the road runs east (heading 90°): wind from 90° is a head wind
    cfg = hill_scenario(tmp_path, n_cars=1)
    base = totals(run(RunOptions(config=cfg)))["ev0"]
    head = totals(run(RunOptions(config=cfg, wind_speed_mps=5.0, wind_from_deg=90.0)))["ev0"]
    tail = totals(run(RunOptions(config=cfg, wind_speed_mps=5.0, wind_from_deg=270.0)))["ev0"]
    cross = totals(run(RunOptions(config=cfg, wind_speed_mps=5.0, wind_from_deg=0.0)))["ev0"]
    assert head["aero_j"] > base["aero_j"] * 1.3 and tail["aero_j"] < base["aero_j"] * 0.8
    assert cross["aero_j"] > base["aero_j"]                # yaw raises C_d
    assert head["roll_j"] == pytest.approx(base["roll_j"])  # wind changes only the drag


def test_surface_param_scales_rolling_resistance(tmp_path):
    cfg = hill_scenario(tmp_path, n_cars=1)
    plain = totals(run(RunOptions(config=cfg)))["ev0"]
    edges = EDGES.replace('<edge id="BC" from="B" to="C" numLanes="1" speed="19.44"/>',
                          '<edge id="BC" from="B" to="C" numLanes="1" speed="19.44">'
                          '<param key="surface" value="gravel"/></edge>')
    import sumo_builders

    sumo_builders.EDGES, old = edges, sumo_builders.EDGES
    try:
        cfg2 = hill_scenario(tmp_path / "gravel", n_cars=1)
    finally:
        sumo_builders.EDGES = old
    gravel = run(RunOptions(config=cfg2))
    g = totals(gravel)["ev0"]
    off = totals(run(RunOptions(config=cfg2, surfaces=False)))["ev0"]
    assert off["roll_j"] == pytest.approx(plain["roll_j"], rel=1e-9)
    # BC is about 400 m of the 1490 m: rolling grows by (0.02/0.013 − 1) on that share
    edge_df = gravel.listener.edges
    assert g["roll_j"] > plain["roll_j"] * 1.1
    assert g["roll_j"] < plain["roll_j"] * (1 + (0.02 / 0.013 - 1) * 0.35)
    assert edge_df.battery_j.sum() > 0


def test_osm_surface_tags_reach_the_network_with_all_attributes(tmp_path):
    """netconvert keeps OSM's ``surface`` as an edge param only with --osm.all-attributes."""
    from roadload.io.sumo_tools import binary
    from roadload.io.surfaces import edge_rolling_factors, read_edge_surfaces

    osm = tmp_path / "t.osm"
    osm.write_text("""<?xml version="1.0" encoding="UTF-8"?>
<osm version="0.6">
  <node id="1" lat="26.6300" lon="92.8000"/>
  <node id="2" lat="26.6300" lon="92.8050"/>
  <node id="3" lat="26.6300" lon="92.8100"/>
  <way id="10"><nd ref="1"/><nd ref="2"/><tag k="highway" v="residential"/><tag k="surface" v="gravel"/></way>
  <way id="11"><nd ref="2"/><nd ref="3"/><tag k="highway" v="residential"/><tag k="surface" v="asphalt"/></way>
</osm>
""")
    for flag, expect in (([], None), (["--osm.all-attributes"], "gravel")):
        net = tmp_path / f"n{len(flag)}.net.xml"
        subprocess.run([binary("netconvert"), "--osm-files", str(osm), *flag, "-o", str(net)],
                       check=True, capture_output=True)
        assert read_edge_surfaces(net)["10"][0] == expect
    f = edge_rolling_factors(net, ["10", "11", ":2_0"])
    assert f.tolist() == pytest.approx([0.02 / 0.013, 1.0, 1.0])


def test_vtypes_read_from_the_simulation_match_the_files(tmp_path):
    """A vType no file defines is read from SUMO (vehicletype.getParameter/getMass)."""
    cfg = hill_scenario(tmp_path, n_cars=3)
    from_files = totals(run(RunOptions(config=cfg)))
    lis, catalog = listener_run(cfg, from_files=False)  # no files: everything from SUMO
    assert catalog("ice") == (None, "not electric")
    params, _ = catalog("ev")
    assert params.mass_kg == 1500.0 and params.aux_power_w == 200.0
    assert params.battery_capacity_wh == 40000.0 and params.initial_charge_wh == 30000.0
    meta, tot = lis.vehicle_totals()
    for i, m in enumerate(meta):
        assert_allclose(tot["battery_j"][i], from_files[m["vehicle_id"]]["battery_j"], rtol=1e-12)


def test_flat_network_skips_the_position_but_not_the_place_of_a_depletion(tmp_path):
    routes = routes_xml(1).replace('value="40000"', 'value="60"').replace(
        'key="device.battery.chargeLevel" value="30000"', 'key="device.battery.chargeLevel" value="60"')
    flat = hill_scenario(tmp_path / "flat", routes=routes, with_z=False)
    res = run(RunOptions(config=flat, surfaces=False))
    assert res.listener._need_pos is False
    t = totals(res)["ev0"]
    assert t["depleted"] and np.isfinite(t["depleted_pos_m"]) and t["depleted_pos_m"] > 0
    assert res.listener.depletions[0]["pos_m"] == t["depleted_pos_m"]
    assert t["grade_j"] == 0.0
    # the same vehicle traced: positions are read for the trace
    res2 = run(RunOptions(config=flat, surfaces=False, trace=("ev0",)))
    tr = res2.listener.traces()
    assert np.isfinite(tr["pos_m"]).all() and len(tr["pos_m"]) > 10
    assert_allclose(totals(res2)["ev0"]["battery_j"], t["battery_j"], rtol=1e-12)


def _fcd_z(path):
    """Per vehicle: SUMO's own front z of its first (insertion) and last FCD row."""
    first, last = {}, {}
    for ts in ET.parse(path).getroot():
        for v in ts:
            z = float(v.get("z"))
            first.setdefault(v.get("id"), z)
            last[v.get("id")] = z
    return first, last


@pytest.mark.parametrize("exact", [True, False])
def test_grade_energy_of_a_trip_is_m_g_dz_at_1s_steps(tmp_path, exact):
    """At 1 s steps the grade sampled once per step under the front bumper misses the
    kinks of the hill road (AB +3 %, BC −2.5 %, CD +1.5 %, DE −2.7 %); with the climb
    per step (the default) a trip's grade energy is m·g·(z_last − z_insertion) exactly.
    Reference: SUMO's own z of the vehicle in its FCD (10 decimals), the insertion row
    and the last row (the arrival step has no row and is not counted)."""
    cfg = hill_scenario(tmp_path, n_cars=6)
    fcd = tmp_path / "fcd.xml"
    res = run(RunOptions(config=cfg, surfaces=False, exact_climb=None if exact else False,
                         sumo_args=("--fcd-output", str(fcd), "--precision", "10")))
    assert res.listener.exact_climb is exact
    t = totals(res)
    z0, z1 = _fcd_z(fcd)
    ids = [f"ev{i}" for i in range(6)]
    mgdz = np.array([1500.0 * 9.80665 * (z1[v] - z0[v]) for v in ids])  # vType mass 1500 kg
    grade = np.array([t[v]["grade_j"] for v in ids])
    assert np.all(np.abs(mgdz) > 100.0)  # the trips start and end at different heights
    if exact:
        # SUMO's z and the lane index's z of the same point agree to about 1e-10 m
        # (1.5 µJ at 1500 kg): hence the absolute floor of 1e-5 J (7e-10 m)
        assert_allclose(grade, mgdz, rtol=1e-9, atol=1e-5)
    else:
        # sampled once per step the kinks are missed by up to a step's length
        assert np.max(np.abs(grade - mgdz)) > 100.0


def _two_lane_hill(d):
    """The hill road with two lanes per edge and a mixed flow that overtakes."""
    from sumo_builders import NODES, overtaking_scenario

    return overtaking_scenario(d, NODES, EDGES.replace('numLanes="1"', 'numLanes="2"'),
                               "AB BC CD DE")


def test_lane_reads_on_change_gives_the_energies_of_reading_every_step(tmp_path):
    """``lane_reads="on-change"`` reads lane and position only near lane ends: on a
    two-lane graded road with overtaking the energies equal those of reading every
    vehicle's lane every step (the lanes of an edge share its elevation profile)."""
    cfg = _two_lane_hill(tmp_path)
    fcd = tmp_path / "fcd.xml"
    a = run(RunOptions(config=cfg, surfaces=False, lane_reads="always",
                       sumo_args=("--fcd-output", str(fcd), "--seed", "3")))
    b = run(RunOptions(config=cfg, surfaces=False, sumo_args=("--seed", "3")))
    assert a.listener.lane_reads == "always" and b.listener.lane_reads == "on-change"
    # the flow does change lanes sideways (same edge, other lane) many times
    lanes = defaultdict(list)
    for ts in ET.parse(fcd).getroot():
        for v in ts:
            lanes[v.get("id")].append(v.get("lane"))
    sideways = sum(1 for seq in lanes.values() for x, y in zip(seq, seq[1:])
                   if x != y and x.rsplit("_", 1)[0] == y.rsplit("_", 1)[0])
    assert sideways > 20
    ta, tb = totals(a), totals(b)
    assert sorted(ta) == sorted(tb) and len(ta) > 60
    for key in ("battery_j", "grade_j", "roll_j", "aero_j", "wheel_j", "distance_m"):
        assert_allclose([tb[v][key] for v in ta], [ta[v][key] for v in ta], rtol=1e-9,
                        atol=1e-6, err_msg=key)
    assert all(tb[v]["steps"] == ta[v]["steps"] for v in ta)
    assert_allclose(b.listener.edges.battery_j, a.listener.edges.battery_j, rtol=1e-9)
    assert (b.listener.edges.traversals == a.listener.edges.traversals).all()
    # and it read far fewer lanes than one per vehicle and step
    steps = sum(ta[v]["steps"] for v in ta)
    assert b.listener.lane_rereads < 0.5 * steps
    print(f"sideways lane changes {sideways}, vehicle-steps {steps}, "
          f"lane re-reads {b.listener.lane_rereads}")


def test_lane_reads_on_change_falls_back_when_a_hook_moves_a_vehicle(tmp_path, caplog):
    cfg = hill_scenario(tmp_path, n_cars=4)

    def move(lis, time_s):
        if time_s == 20.0 and lis.slot_of("ev0") is not None:
            lis.conn.api.vehicle.moveTo("ev0", "BC_0", 50.0)

    with caplog.at_level("WARNING", logger="roadload.sim.listener"):
        res = run(RunOptions(config=cfg, surfaces=False, hooks=(move,)))
    assert res.listener.lane_reads == "always"
    assert "do not advance by v·Δt" in caplog.text


def test_lane_reads_always_with_the_ballistic_update(tmp_path):
    """The ballistic update does not advance positions by v·Δt: every lane is read."""
    cfg = hill_scenario(tmp_path, n_cars=2)
    res = run(RunOptions(config=cfg, surfaces=False,
                         sumo_args=("--step-method.ballistic", "true")))
    assert res.listener.lane_reads == "always"
    assert all(t["steps"] > 50 for t in totals(res).values())


def test_a_run_stops_at_the_configurations_end(tmp_path):
    """<end value="40"/> in the .sumocfg: the last step is the one from 39 s to 40 s
    (labelled 39 s, as SUMO labels its outputs), and the vehicles still driving are
    reported as running with what they drove until then."""
    cfg = hill_scenario(tmp_path, n_cars=4, end_s=40)
    res = run(RunOptions(config=cfg, surfaces=False))
    assert res.status == "complete" and res.end_time_s == 39.0
    assert res.listener.steps == 40
    t = totals(res)
    assert sorted(t) == [f"ev{i}" for i in range(4)]  # departures at 0, 6, 12, 18 s
    for i in range(4):
        v = t[f"ev{i}"]
        assert v["status"] == "running" and v["arrival_s"] != v["arrival_s"]  # NaN
        # counted from the step after its insertion to the last one (an 8 s stop for
        # ev1 and ev3 counts: the vehicle is on the road)
        assert v["steps"] == 39 - 6 * i
    # and without the <end>, the same vehicles drive on
    longer = totals(run(RunOptions(config=hill_scenario(tmp_path / "all", n_cars=4),
                                   surfaces=False)))
    assert all(longer[f"ev{i}"]["status"] == "arrived" for i in range(4))
    assert all(longer[f"ev{i}"]["steps"] > t[f"ev{i}"]["steps"] for i in range(4))


def test_vehicles_inserted_where_their_route_ends(tmp_path):
    """A vehicle inserted at (or past) its arrival position leaves the network in the
    next step without moving: it is reported, arrived, with no counted step and no
    energy (SUMO's battery device books nothing for it either)."""
    extra = ('    <vehicle id="blink" type="ev" depart="5" departPos="last" arrivalPos="1" '
             'departSpeed="0"><route edges="AB"/></vehicle>\n'
             '    <vehicle id="blink2" type="ev" depart="7" departPos="200" arrivalPos="100" '
             'departSpeed="max"><route edges="AB"/></vehicle>\n')
    cfg = hill_scenario(tmp_path, routes=routes_xml(1, extra_vehicles=extra))
    batt = tmp_path / "battery.xml"
    res = run(RunOptions(config=cfg, settings=SUMO_COMPAT, surfaces=False,
                         grade_source="sumo", sumo_args=("--device.battery.probability", "1",
                                                         "--battery-output", str(batt))))
    t = totals(res)
    for vid, depart in (("blink", 5.0), ("blink2", 7.0)):
        v = t[vid]
        assert v["status"] == "arrived" and v["depart_s"] == depart
        assert v["arrival_s"] == depart + 1.0
        assert v["steps"] == 0 and v["distance_m"] == 0.0 and v["battery_j"] == 0.0
        assert v["charge_wh"] == v["initial_charge_wh"]
        rows = [float(x.get("energyConsumed")) for ts in ET.parse(batt).getroot()
                for x in ts if x.get("id") == vid]
        assert rows and all(r == 0.0 for r in rows)
    assert t["ev0"]["steps"] > 50  # the run itself went on
