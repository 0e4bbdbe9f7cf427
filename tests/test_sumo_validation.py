"""The plugin against SUMO's own EV model (battery device, emission class Energy).

One libsumo run carries both: SUMO's battery device on every vehicle
(``--device.battery.probability 1``, ``radialDragCoefficient`` 0 in the vType) and the
plugin configured like SUMO (:data:`roadload.physics.constants.SUMO_COMPAT`, SUMO's slope).
The plugin computes its own energy from speed, acceleration and grade; SUMO's figures
are read only from ``--battery-output`` as the reference.

Which steps: the comparison follows ``--battery-output``, which has a zero row for the
insertion step and no row for the arrival step (MODEL-NOTES "SUMO facts"), the same
steps the listener sees. ``--tripinfo-output`` would count the arrival step too.

The road (tests/sumo_builders.py) climbs 12 m, drops 10 m, climbs 6 m and drops 8 m
(grades up to 3 %), with a traffic light, a speed-limit change and a stop, so the
vehicles cruise, accelerate, brake (regenerating) and stand.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET

import numpy as np
import pandas as pd
import pytest

from roadload.physics.constants import MODEL_NOTES_SUMO_RULE, SUMO_COMPAT
from roadload.io.reports import trace_frame
from roadload.sim.runner import RunOptions, run
from sumo_builders import hill_scenario

pytestmark = pytest.mark.sumo

N_CARS = 6
#: --battery-output is written with 8 decimals (Wh): each row is SUMO's figure to within
#: half a unit of the last decimal, 5e-9 Wh (plus a float's rounding).
ROW_ATOL_WH = 5.1e-9
VEHICLE_LENGTH_M = 5.0  # SUMO's default passenger length (the vType sets none)


def battery_rows(path) -> pd.DataFrame:
    rows = []
    for ts in ET.parse(path).getroot():
        t = float(ts.get("time"))
        for v in ts:
            rows.append((v.get("id"), t, float(v.get("energyConsumed"))))
    return pd.DataFrame(rows, columns=["vehicle_id", "time_s", "sumo_wh"])


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    d = tmp_path_factory.mktemp("validation")
    cfg = hill_scenario(d, n_cars=N_CARS)
    out = {}
    ids = tuple(f"ev{i}" for i in range(N_CARS))
    for source in ("sumo", "lanes"):
        batt = d / f"battery-{source}.xml"
        res = run(RunOptions(
            config=cfg, settings=SUMO_COMPAT, surfaces=False, grade_source=source,
            trace=ids, sumo_args=("--device.battery.probability", "1",
                                  "--battery-output", str(batt),
                                  "--battery-output.precision", "8")))
        rows = battery_rows(batt)
        # the battery device equips every vehicle, the petrol car too; the plugin skips it
        assert "car0" in set(rows["vehicle_id"])
        assert res.listener.skipped["ice"].vehicles == 1
        out[source] = (res, rows[rows["vehicle_id"].str.startswith("ev")])
    return out


def per_vehicle(res) -> pd.Series:
    meta, tot = res.listener.vehicle_totals()
    return pd.Series(tot["battery_j"] / 3600.0, index=[m["vehicle_id"] for m in meta])


def test_the_road_has_grades_and_the_vehicles_cruise_accelerate_brake_and_stand(runs):
    tr = trace_frame(runs["sumo"][0].listener.traces())
    assert tr["grade_rad"].max() > 0.025 and tr["grade_rad"].min() < -0.025
    assert (tr["accel_mps2"] > 1.0).sum() > 10
    assert (tr["accel_mps2"] < -2.0).sum() > 5
    assert ((tr["accel_mps2"] == 0) & (tr["speed_mps"] > 10)).sum() > 50  # cruising
    assert (tr["speed_mps"] == 0).sum() > 5                                # standing
    assert (tr["battery_w"] < 0).sum() > 5                                 # regenerating


def test_total_energy_per_vehicle_matches_sumo_battery_device(runs):
    res, batt = runs["sumo"]
    mine = per_vehicle(res)
    sumo = batt.groupby("vehicle_id")["sumo_wh"].sum()
    assert sorted(mine.index) == sorted(sumo.index) == [f"ev{i}" for i in range(N_CARS)]
    rel = ((mine - sumo[mine.index]) / sumo[mine.index]).abs()
    # the issue asks for 0.5 %; the two implement the same formula, so they agree to
    # the 8 printed decimals of battery-output (5e-9 Wh a row): measured 1.2e-9 relative
    assert rel.max() < 5e-3
    np.testing.assert_allclose(mine.to_numpy(), sumo[mine.index].to_numpy(), rtol=2e-9)


def test_every_step_matches_sumo(runs):
    res, batt = runs["sumo"]
    tr = trace_frame(res.listener.traces())
    tr["mine_wh"] = tr["battery_w"] * res.listener.dt_s / 3600.0
    j = batt.merge(tr[["vehicle_id", "time_s", "mine_wh"]], on=["vehicle_id", "time_s"],
                   how="left")
    # battery-output's only rows the listener does not see are the insertion steps, zero
    missing = j[j["mine_wh"].isna()]
    assert (missing["sumo_wh"] == 0).all()
    assert len(missing) == N_CARS
    seen = j.dropna()
    np.testing.assert_allclose(seen["mine_wh"], seen["sumo_wh"], rtol=0, atol=ROW_ATOL_WH)


def test_model_notes_sumo_rule_is_off_by_g_and_aux(runs):
    """MODEL-NOTES's SUMO rule (g 9.81, aux before η) does not match SUMO 1.28."""
    res, batt = runs["sumo"]
    tr = trace_frame(res.listener.traces())
    cruise = tr[(tr["accel_mps2"] == 0) & (tr["speed_mps"] > 10)].iloc[0]
    # SUMO 1.28's step energy in cruise, from its own battery-output
    row = batt[(batt["vehicle_id"] == cruise["vehicle_id"]) & (batt["time_s"] == cruise["time_s"])]
    sumo_w = float(row["sumo_wh"].iloc[0]) * 3600.0
    assert cruise["battery_w"] == pytest.approx(sumo_w, rel=1e-6)
    wheel = cruise["wheel_power_w"]
    old = (wheel * MODEL_NOTES_SUMO_RULE.g_mps2 / SUMO_COMPAT.g_mps2 + 200.0) / 0.9
    assert abs(old - sumo_w) / sumo_w > 1e-3


def test_lane_index_grade_differs_from_sumo_only_where_a_vehicle_straddles_two_lanes(runs):
    """SUMO's vehicle slope is the chord from the back to the front bumper; the lane
    index gives the grade under the front. They differ only in the steps where the
    vehicle's back is still on the previous lane (lane position < vehicle length)."""
    res, batt = runs["lanes"]
    tr = trace_frame(res.listener.traces())
    tr["mine_wh"] = tr["battery_w"] * res.listener.dt_s / 3600.0
    j = batt.merge(tr[["vehicle_id", "time_s", "mine_wh", "pos_m", "lane_id"]],
                   on=["vehicle_id", "time_s"]).dropna()
    inside = j[j["pos_m"] >= VEHICLE_LENGTH_M]
    np.testing.assert_allclose(inside["mine_wh"], inside["sumo_wh"], rtol=0, atol=ROW_ATOL_WH)
    straddling = j[j["pos_m"] < VEHICLE_LENGTH_M]
    assert (np.abs(straddling["mine_wh"] - straddling["sumo_wh"]) > 1e-3).any()
