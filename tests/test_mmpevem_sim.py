"""The MMPEVEM drivetrain in the simulation (the step listener, libsumo) against SUMO's own
MMPEVEM consumption in a plain ``sumo`` run with the battery device.

hilltown (hills up to about 8 %, the heavy background demand: queues at the junctions),
vehicles departing in the first 60 s, 420 s at a 0.5 s step, the VW ID.3 and the Citroën
ë-C4 from SUMO's files (tests/mmpevem_sumo.py builds the routes). The reference is a
plain ``sumo`` run (``--device.battery.probability 1``, its battery output); ours is
``roadload run``'s listener in a libsumo run of the same configuration with
``--sumo-compat --grade-source sumo`` (SUMO's MMPEVEM road load, SUMO's slope, the
acceleration from the speeds read), which computes every step itself. Issue 15: per vehicle within 0.3 Wh/km
at p95, fleet within 0.1 %. SUMO returns NaN in a step at a motoring limit (the ë-C4 in
hill starts); those vehicles are compared on their counts of such steps, the others on
their energy.
"""

import json

import numpy as np
import pytest

import mmpevem_sumo as ms
from roadload.io.reports import vehicle_frame
from roadload.physics.constants import SUMO_COMPAT
from roadload.sim.runner import RunOptions, run

pytestmark = pytest.mark.sumo

STEP_S = 0.5
END_S = 420.0


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    d = tmp_path_factory.mktemp("mmpevem_sim")
    types = ms.build(d, ["VW_ID3", "Citroen_e-C4"], depart_until_s=60.0)
    ms.run_sumo(d, STEP_S, end_s=END_S)
    cfg = ms.write_config(d, STEP_S, END_S)
    # the battery device on every vehicle in our run too, so that SUMO draws the same
    # random numbers as in the reference run (its output is not read)
    # what `roadload run --sumo-compat --grade-source sumo` runs
    res = run(RunOptions(config=cfg, settings=SUMO_COMPAT, surfaces=False, grade_source="sumo",
                         sumo_args=("--device.battery.probability", "1")))
    book = res.listener
    meta, totals = book.vehicle_totals()
    ours = vehicle_frame(meta, totals, book.edge_ids, res.end_time_s,
                         book.mmpevem_vtypes).set_index("vehicle_id")
    from roadload.cli.run import write_run_reports

    summary = json.loads((write_run_reports(res, d / "out") / "summary.json").read_text())
    return (types, ours, ms.sumo_totals(ms.read_battery(d / "battery.xml")), ms.arrived_ids(d),
            summary)


def comparison(runs):
    types, ours, sumo, arrived = runs[:4]
    done = ours[(ours["status"] == "arrived") & ours.index.isin(list(arrived))
                & (ours["distance_m"] > 200.0)]
    clean = done[done["sumo_nan_steps"] == 0]
    diff = np.array([abs(r.battery_wh - sumo[vid][0]) / (r.distance_m / 1000.0)
                     for vid, r in clean.iterrows()])
    return done, clean, diff


def test_every_vehicle_has_the_drivetrain_and_the_run_is_the_reference_run(runs):
    types, ours, sumo, arrived = runs[:4]
    assert set(ours["vtype"]) == {"VW_ID3", "Citroen_e-C4"}
    assert ours["motor_loss_wh"].notna().all() and (ours["motor_loss_wh"] > 0).all()
    # the same traffic: the same vehicles arrived in both runs
    assert set(ours.index[ours["status"] == "arrived"]) == arrived & set(ours.index)


def test_per_vehicle_p95_within_0_3_whpkm(runs):
    done, clean, diff = comparison(runs)
    assert len(clean) >= 50
    print(f"libsumo listener vs plain sumo: {len(clean)} vehicles, p50 "
          f"{np.percentile(diff, 50):.3g} p95 {np.percentile(diff, 95):.3g} max "
          f"{diff.max():.3g} Wh/km")
    assert np.percentile(diff, 95) <= 0.3


def test_fleet_within_0_1_percent(runs):
    types, ours, sumo, arrived = runs[:4]
    done, clean, diff = comparison(runs)
    s = sum(sumo[v][0] for v in clean.index)
    o = float(clean["battery_wh"].sum())
    print(f"fleet SUMO {s:.3f} Wh, ours {o:.3f} Wh, {100 * (o - s) / s:+.5f} %")
    assert abs(o - s) / s <= 1e-3


def test_the_steps_at_which_sumo_returns_nan_are_counted(runs):
    types, ours, sumo, arrived = runs[:4]
    done, clean, diff = comparison(runs)
    nan_sumo = np.array([sumo[v][1] for v in done.index])
    assert (nan_sumo > 0).sum() >= 3  # the ë-C4's hill starts
    # SUMO's NaN steps are the motoring-limit (or undefined-map) steps we count
    np.testing.assert_array_equal(done["sumo_nan_steps"].to_numpy(int), nan_sumo)
    at_limit = done["torque_limit_steps"] + done["power_limit_steps"] + done[
        "loss_map_undefined_steps"]
    assert (at_limit[nan_sumo > 0] > 0).all()


def energy_flow(vehicles):
    """P_cells = P_wheel + P_gear + P_friction − P_deficit + P_loss + P_aux + R·I², summed
    over a trip (see test_default_mode_energy_flow_adds_up)."""
    return (vehicles["wheel_wh"] + vehicles["gear_loss_wh"] + vehicles["friction_brake_wh"]
            - vehicles["traction_deficit_wh"] + vehicles["motor_loss_wh"]
            + vehicles["aux_wh"] + vehicles["battery_loss_wh"])


def test_sumo_compat_energy_flow_adds_up(runs):
    """Under --sumo-compat the wheel columns are those of SUMO's MMPEVEM road load, the
    one the drivetrain is fed with (they were the Energy model's, 22 Wh off on one
    vehicle of the city, issue 27), and its parts add up to the wheel energy."""
    ours = runs[1]
    np.testing.assert_allclose(ours["battery_wh"], energy_flow(ours), rtol=0, atol=1e-3)
    parts = ours["roll_wh"] + ours["grade_wh"] + ours["aero_wh"] + ours["inertia_wh"]
    np.testing.assert_allclose(parts, ours["wheel_wh"], rtol=1e-9, atol=1e-9)


def test_sumo_compat_summary_names_the_mmpevem_road_load(runs):
    """summary.json's settings are the Energy model's (ρ 1.2041); the MMPEVEM vehicles'
    road load has SUMO's MMPEVEM constants (HelpersMMPEVEM.cpp: RHO_AIR = 1.204, and
    GRAVITY), which its drivetrain block says (issue 27)."""
    summary = runs[4]
    assert summary["settings"]["air_density_kgpm3"] == 1.2041
    d = summary["drivetrain"]
    assert d["road_load"].startswith("SUMO's MMPEVEM")
    assert d["air_density_kgpm3"] == 1.204 and d["g_mps2"] == 9.80665
    assert d["energy_identity"].startswith("battery_wh = wheel_wh + gear_loss_wh")


def test_sumo_compat_help_names_both_models(capsys):
    from roadload.cli.main import main

    with pytest.raises(SystemExit):
        main(["run", "--help"])
    text = " ".join(capsys.readouterr().out.split())
    assert "Energy model" in text and "MMPEVEM road load (ρ 1.204" in text


@pytest.fixture(scope="module")
def default_run(tmp_path_factory):
    """``roadload run`` of the same configuration in the default mode, one vehicle traced."""
    import json

    import pandas as pd

    from roadload.cli.main import main

    d = tmp_path_factory.mktemp("mmpevem_default")
    ms.build(d, ["VW_ID3", "Citroen_e-C4"], depart_until_s=60.0)
    cfg = ms.write_config(d, STEP_S, END_S)
    out = d / "out"
    assert main(["run", str(cfg), "--out", str(out), "--trace", "bg_heavy_1",
                 "--no-figures"]) == 0
    return (pd.read_csv(out / "vehicles.csv"), pd.read_csv(out / "routes.csv"),
            json.loads((out / "summary.json").read_text()),
            pd.read_parquet(out / "traces.parquet"))


def test_default_mode_energy_flow_adds_up(default_run):
    vehicles = default_run[0]
    # per step P_motor = P_wheel + P_gear + P_friction − P_deficit (drivetrain_power's
    # definitions: driving P_gear = P_motor·(1 − η), P_deficit = P_wheel − P_motor·η;
    # braking P_gear = |P_motor|·(1/η − 1), P_friction = P_motor/η − P_wheel) and
    # P_cells = P_motor + P_loss + P_aux + R·I², so over a trip:
    expected = energy_flow(vehicles)
    # (at standstill the motor turns at SUMO's ω = 1e-6 rad/s: P_motor = M·1e-6, not 0)
    np.testing.assert_allclose(vehicles["battery_wh"], expected, rtol=0, atol=1e-3)
    assert (vehicles["gear_loss_wh"] > 0).all() and (vehicles["battery_loss_wh"] > 0).all()
    assert (vehicles["friction_brake_wh"] > 0).any()
    # the ë-C4 at its torque limit in hill starts: the limit delivered, the rest reported
    c4 = vehicles[vehicles["vtype"] == "Citroen_e-C4"]
    assert (c4["torque_limit_steps"] > 0).any() and (c4["traction_deficit_wh"] > 0).any()
    assert (vehicles.loc[vehicles["torque_limit_steps"] + vehicles["power_limit_steps"] == 0,
                         "traction_deficit_wh"] == 0).all()


def test_default_mode_reports_carry_the_drivetrain(default_run):
    vehicles, routes, summary, traces = default_run
    d = summary["drivetrain"]
    assert d["road_load"].startswith("roadload") and d["air_density_kgpm3"] == 1.2041
    assert d["vehicles"] == len(vehicles)
    assert d["motor_loss_wh_total"] == pytest.approx(vehicles["motor_loss_wh"].sum())
    assert d["torque_limit_steps_total"] == vehicles["torque_limit_steps"].sum() > 0
    assert {"motor_loss_wh_mean", "friction_brake_wh_mean"} <= set(routes.columns)
    t = traces[traces["time_s"] > 0]
    assert len(t) > 100 and t["motor_loss_w"].notna().all()
    # the trace's battery power is the cells' power: P_motor + P_loss + P_aux + R·I²
    aux = 360.0  # the ID.3's constantPowerIntake (VW_ID3.xml)
    np.testing.assert_allclose(t["battery_w"], t["motor_w"] + t["motor_loss_w"] + aux
                               + t["battery_loss_w"], rtol=1e-9, atol=1e-6)
    assert t["torque_limited"].dtype == bool
