"""Pure tests of the per-vehicle and per-edge bookkeeping (no SUMO)."""

from __future__ import annotations

import numpy as np
import pytest
from numpy.testing import assert_allclose

from roadload.physics.accounting import EdgeCodes, EdgeTable, SlotTable, accounting_edges
from roadload.physics.constants import STANDARD_GRAVITY_MPS2, SUMO_COMPAT
from roadload.physics.step import evaluate_step
from roadload.physics.vehicle import VehicleArrays, VehicleParams

CAR = VehicleParams(name="car", mass_kg=1500.0, battery_capacity_wh=10.0, initial_charge_wh=1.0)


def step(n, speed=10.0, accel=0.0):
    va = VehicleArrays.filled(n, CAR)
    return evaluate_step(np.full(n, speed), np.full(n, accel), np.zeros(n), np.zeros(n), 1.0, va)


def test_open_close_reuse_keeps_the_totals_of_closed_vehicles():
    t = SlotTable(capacity=2)
    a = t.open(2, [10.0, 10.0], [5.0, 5.0])
    assert sorted(a.tolist()) == [0, 1]
    t.add_step(a, step(2), 1.0)
    first = t.battery_j[a[0]]
    assert first > 0
    closed = t.close(a[:1])
    assert closed["battery_j"][0] == first and closed["steps"][0] == 1
    b = t.open(1, [10.0], [5.0])  # reuses the freed slot, reset
    assert b[0] == a[0]
    assert t.battery_j[b[0]] == 0 and t.steps[b[0]] == 0 and t.charge_wh[b[0]] == 5.0
    assert closed["battery_j"][0] == first  # the copy is not touched by the reuse


def test_growing_keeps_running_vehicles():
    t = SlotTable(capacity=1)
    s0 = t.open(1, [10.0], [5.0])
    t.add_step(s0, step(1), 1.0)
    before = t.battery_j[s0[0]]
    s1 = t.open(5, np.full(5, 10.0), np.full(5, 5.0))
    assert t.capacity >= 6 and len(set(s1.tolist()) | {int(s0[0])}) == 6
    assert t.battery_j[s0[0]] == before and t.active.sum() == 6


def test_add_step_sums_components_and_counts_slip():
    t = SlotTable()
    s = t.open(3, np.full(3, 10.0), np.full(3, 5.0))
    r = step(3, speed=10.0, accel=0.5)
    t.add_step(s, r, 1.0)
    t.add_step(s, r, 1.0)
    assert_allclose(t.battery_j[s], 2 * r.battery_j)
    assert_allclose(t.roll_j[s] + t.grade_j[s] + t.aero_j[s] + t.inertia_j[s], t.wheel_j[s])
    assert_allclose(t.distance_m[s], 2 * r.distance_m)
    assert (t.steps[s] == 2).all() and (t.driving_s[s] == 2.0).all()
    # battery = traction − regen + aux, by construction of the battery model
    assert_allclose(t.battery_j[s], t.traction_j[s] - t.regen_j[s] + t.aux_j[s])


def test_charge_is_clamped_and_depletion_recorded_once_with_time_and_place():
    t = SlotTable()
    s = t.open(2, [10.0, 10.0], [1.0, 9.0])
    # 2 Wh = 7200 J drawn per step: vehicle 0 runs out in the first step
    hit = t.update_charge(s, np.array([7200.0, 7200.0]), 12.0, np.array([3, 4]),
                          np.array([15.5, 2.0]))
    assert hit.tolist() == [s[0]]
    assert t.charge_wh[s[0]] == 0.0 and t.charge_wh[s[1]] == pytest.approx(7.0)
    assert t.depleted_time_s[s[0]] == 12.0 and t.depleted_edge[s[0]] == 3
    assert t.depleted_pos_m[s[0]] == 15.5
    hit = t.update_charge(s, np.array([7200.0, -3600.0 * 100]), 13.0, np.array([5, 4]),
                          np.array([1.0, 3.0]))
    assert hit.size == 0                                    # reported once
    assert t.depleted_time_s[s[0]] == 12.0                  # first time kept
    assert t.charge_wh[s[1]] == 10.0                        # clamped at the capacity


def test_edge_table_sums_repeated_edges_and_counts_entries():
    e = EdgeTable(3)
    e.add_step(np.array([0, 0, 2, -1]), np.array([True, False, True, True]),
               np.array([1.0, 2.0, 3.0, 99.0]), np.array([1.0, 1.0, 1.0, 1.0]),
               np.array([10.0, 10.0, 5.0, 1.0]), 1.0)
    assert_allclose(e.battery_j, [3.0, 0.0, 3.0])
    assert e.traversals.tolist() == [1, 0, 1]
    assert_allclose(e.time_s, [2.0, 0.0, 1.0])
    assert_allclose(e.per_traversal_wh(), [3.0 / 3600, np.nan, 3.0 / 3600])
    assert_allclose(e.wh_per_km(), [3.0 / 3600 / 0.02, np.nan, 3.0 / 3600 / 0.005])


def test_internal_lanes_are_booked_on_the_edge_before():
    # lanes 0, 1 on edges 0, 1; lane 2 is the junction lane ':J_0_0' (edge 2)
    codes = EdgeCodes(np.array([0, 1, 2]), np.array([False, False, True]))
    edge, entered = accounting_edges(np.array([0, 2, 1, -1, 2]),
                                     np.array([-1, 0, 0, 1, -1]), codes)
    assert edge.tolist() == [0, 0, 1, 1, -1]
    assert entered.tolist() == [True, False, True, False, False]


def test_sumo_energy_settings():
    assert SUMO_COMPAT.g_mps2 == STANDARD_GRAVITY_MPS2
    assert not SUMO_COMPAT.aux_before_efficiency
    assert not SUMO_COMPAT.rolling_cos_grade and SUMO_COMPAT.rule == "sumo"


def test_empty_inputs():
    t = SlotTable()
    empty = np.zeros(0, dtype=np.int64)
    t.add_step(empty, step(0), 1.0)
    assert t.update_charge(empty, np.zeros(0), 0.0, empty, np.zeros(0)).size == 0
    e = EdgeTable(0)
    e.add_step(empty, np.zeros(0, bool), np.zeros(0), np.zeros(0), np.zeros(0), 1.0)
    assert t.close(empty)["battery_j"].size == 0


def test_finished_store_grows_and_keeps_every_row():
    from roadload.physics.accounting import FinishedStore

    fs = FinishedStore(capacity=2)
    t = SlotTable()
    for k in range(5):
        s = t.open(1, [10.0], [5.0])
        t.add_step(s, step(1, speed=float(k + 1)), 1.0)
        fs.add(t.close(s), [{"vehicle_id": f"v{k}", "vtype": "car", "route": "r",
                             "depart_s": float(k), "arrival_s": k + 1.0, "status": "arrived"}])
    assert len(fs) == 5
    tot = fs.totals()
    assert_allclose(tot["distance_m"], [1.0, 2.0, 3.0, 4.0, 5.0])
    assert [m["vehicle_id"] for m in fs.metas()] == [f"v{k}" for k in range(5)]
