"""MMPEVEM vTypes: reading SUMO's files, the presets, errors, and drive cycles.

References: the vType files SUMO ships (read here with ElementTree, independently of
roadload.io.vtypes), SUMO 1.28's HelpersMMPEVEM::compute() defaults, and SUMO's own
``emissionsDrivingCycle`` binary (its MMPEVEM consumption over a cycle) for the cycle
runs with SUMO's rules.
"""

import json
import math
import subprocess
import xml.etree.ElementTree as ET

import numpy as np
import pytest

from roadload.cli import main as cli
from roadload.cycles.model import Cycle, run_cycle
from roadload.errors import UserError
from roadload.io import sumo_tools, vtypes
from roadload.io.cycles import load_cycle, timeseries_frame
from roadload.physics.constants import SUMO_COMPAT
from roadload.physics.drivetrain import MMPEVEMDrivetrain

@pytest.fixture(autouse=True)
def _restore_logging():
    """cli.main puts a handler on the (captured) stderr of the test; take it off again so
    that later tests in this worker do not log into a closed stream."""
    import logging

    root = logging.getLogger()
    handlers, level = root.handlers[:], root.level
    yield
    root.handlers[:] = handlers
    root.setLevel(level)


SHIPPED = ["BMW_i3", "Citroen_e-C4", "Hyundai_Ioniq_5", "Opel_Corsa_Electric", "Opel_Mokka-e",
           "Peugeot_e-2008", "Peugeot_e-208", "SUV", "VW_ID3", "VW_ID4", "VW_eUp"]


def _write(tmp_path, vtype_body, attrs='emissionClass="MMPEVEM" mass="1500"'):
    path = tmp_path / "t.add.xml"
    path.write_text(f'<additional>\n  <vType id="m" {attrs}>\n{vtype_body}\n  </vType>\n</additional>\n')
    return path


def _param(key, value):
    return f'    <param key="{key}" value="{value}"/>'


# ------------------------------------------------------------------------ reading

def test_presets_are_sumo_files_read_at_run_time():
    assert vtypes.list_mmpevem_presets() == ["mmpevem:" + n for n in SHIPPED]
    assert vtypes.mmpevem_dir() == sumo_tools.sumo_home() / "data" / "emissions" / "MMPEVEM"
    assert set(vtypes.MMPEVEM_GEOMETRY) == set(SHIPPED)


@pytest.mark.parametrize("name", SHIPPED)
def test_preset_has_the_files_values(name):
    path = vtypes.mmpevem_files()[name]
    el = ET.parse(path).getroot().find("vType")
    p = {e.get("key"): e.get("value") for e in el.iter("param")}
    v = vtypes.resolve_vehicle("mmpevem:" + name)
    d = v.drivetrain
    assert v.mass_kg == float(el.get("mass"))
    assert v.wheel_radius_m == float(p["wheelRadius"])
    assert v.aux_power_w == float(p["constantPowerIntake"])
    assert d.gear_ratio == float(p["gearRatio"]) and d.gear_efficiency == float(p["gearEfficiency"])
    assert d.max_torque_nm == float(p["maximumTorque"])
    assert d.max_recuperation_power_w == float(p["maximumRecuperationPower"])
    assert d.battery_resistance_ohm == float(p["internalBatteryResistance"])
    assert d.battery_voltage_v == float(p["nominalBatteryVoltage"])
    # SUMO reads maximumPower, which no file sets; device.battery.maxPower is not it
    assert "maximumPower" not in p and d.max_power_w == 107000.0
    # internalMomentOfInertia is Θ [kg·m²]; the road load's rotating mass is Θ/r²
    theta = float(p["internalMomentOfInertia"])
    assert v.rotating_mass_kg == pytest.approx(theta / float(p["wheelRadius"]) ** 2, rel=1e-15)
    axes = p["powerLossMap"].split("|")[1].split(";")
    assert d.power_loss_map.loss_w.shape == (len(axes[1].split(",")), len(axes[0].split(",")))
    geometry = vtypes.MMPEVEM_GEOMETRY[name][0]
    assert v.wheelbase_m == geometry["roadload.wheelbase"]
    assert v.drive_axle == geometry["roadload.driveAxle"]


def test_defaults_are_sumo_code_defaults(tmp_path):
    # HelpersMMPEVEM::compute(): getWeight() = 1794, getDoubleOptional defaults (VW ID.3)
    path = _write(tmp_path, "", attrs='emissionClass="MMPEVEM"')
    v = vtypes.resolve_vehicle(str(path))
    assert (v.mass_kg, v.roll_coefficient, v.drag_coefficient, v.front_area_m2, v.aux_power_w,
            v.wheel_radius_m) == (1794.0, 0.007, 0.26, 2.36, 360.0, 0.3588)
    assert v.drivetrain == MMPEVEMDrivetrain()
    d = v.drivetrain
    assert (d.gear_ratio, d.gear_efficiency, d.max_torque_nm, d.max_power_w,
            d.max_recuperation_torque_nm, d.max_recuperation_power_w, d.battery_resistance_ohm,
            d.battery_voltage_v, d.moment_of_inertia_kgm2) == (
        10.0, 0.96, 310.0, 107000.0, 95.5, 42800.0, 0.1142, 396.0, 12.5)
    assert float(d.power_loss_map(5000.0, 100.0)) == 0.0      # "2,1|-1e9,1e9;-1e9,1e9|0,0,0,0"
    assert v.rotating_mass_kg == pytest.approx(12.5 / 0.3588 ** 2)


def test_energy_vtypes_are_unchanged(tmp_path):
    # for the Energy model internalMomentOfInertia is the old name of rotatingMass [kg]
    path = _write(tmp_path, _param("internalMomentOfInertia", "55") + "\n" + _param("gearRatio", "7"),
                  attrs='emissionClass="Energy" mass="1500"')
    v = vtypes.resolve_vehicle(str(path))
    assert v.drivetrain is None and not v.mmpevem
    assert v.rotating_mass_kg == 55.0 and v.aux_power_w == 100.0 and v.drag_coefficient == 0.35


def test_bad_power_loss_map_names_file_line_vtype_and_position(tmp_path):
    text = "2,1|0,1000;0,100|0,1x0,200,400"
    path = _write(tmp_path, _param("powerLossMap", text))
    with pytest.raises(UserError) as e:
        vtypes.resolve_vehicle(str(path))
    msg = str(e.value)
    assert f"{path}:2: vType 'm'" in msg and "parameter 'powerLossMap'" in msg
    assert "loss entry 1 at character 19 is not a number: '1x0'" in msg
    assert text[19:22] == "1x0"


def test_bad_power_loss_map_cli_one_line_exit_2(tmp_path, capsys):
    path = _write(tmp_path, _param("powerLossMap", "2,1|0,1000;0,100|0,100,200"))
    rc = cli.main(["vehicles", str(path)])
    err = capsys.readouterr().err.strip().splitlines()
    assert rc == 2 and len(err) == 1 and "Traceback" not in err[0]
    assert "vType 'm'" in err[0] and "3 entries, expected 2 x 2 = 4" in err[0]


@pytest.mark.parametrize("key,value,needle", [
    ("gearEfficiency", "1.2", "must be in (0, 1]"),
    ("gearRatio", "0", "must be positive"),
    ("internalBatteryResistance", "-0.1", "must be >= 0"),
    ("maximumTorque", "abc", "is not a number"),
])
def test_bad_drivetrain_values(tmp_path, key, value, needle):
    path = _write(tmp_path, _param(key, value))
    with pytest.raises(UserError) as e:
        vtypes.resolve_vehicle(str(path))
    assert f"parameter '{key}'" in str(e.value) and needle in str(e.value)


def test_unknown_mmpevem_preset():
    with pytest.raises(UserError, match="unknown MMPEVEM vehicle 'VW_Golf'.*mmpevem:VW_ID3"):
        vtypes.resolve_vehicle("mmpevem:VW_Golf")


def test_vehicles_cli_lists_and_shows(capsys):
    assert cli.main(["vehicles"]) == 0
    out = capsys.readouterr().out
    assert all(f"mmpevem:{n}" in out for n in SHIPPED)
    assert cli.main(["vehicles", "mmpevem:VW_ID3", "--json"]) == 0
    rec = json.loads(capsys.readouterr().out)["vehicles"][0]
    assert rec["drivetrain"]["max_torque_nm"] == {"key": "maximumTorque", "value": 310.0,
                                                  "unit": "N·m", "default": False}
    assert rec["drivetrain"]["max_power_w"]["default"] is True
    assert rec["parameters"]["wheelbase_m"]["default"] == "preset geometry"


# ------------------------------------------------------------------------- cycles

def _edc(tmp_path, cycle, name, slope_deg):
    """SUMO's emissionsDrivingCycle: MMPEVEM Wh per second of the cycle."""
    timeline = tmp_path / "cycle.csv"
    timeline.write_text("".join(f"{t:g};{v:.10g}\n" for t, v in zip(cycle.time_s, cycle.speed_mps)))
    subprocess.run([sumo_tools.binary("emissionsDrivingCycle"), "-t", str(timeline),
                    "--additional-files", str(vtypes.mmpevem_files()[name]), "--vtype", name,
                    "-e", "MMPEVEM", "-a", "--slope", str(slope_deg), "-o", str(tmp_path / "o.csv")],
                   check=True, capture_output=True, timeout=60)
    return np.loadtxt(tmp_path / "o.csv", delimiter=";")[:, -1]   # electricity [Wh] per step


@pytest.mark.parametrize("name,slope_deg", [("VW_ID3", 0.0), ("Citroen_e-C4", 3.0)])
def test_sumo_compat_cycle_equals_emissions_driving_cycle(tmp_path, name, slope_deg):
    # SUMO's own tool drives the WLTC class 3b with the vType from SUMO's file; with
    # SUMO's rules our cycle run must give its energy step by step (it prints 6 digits)
    c = load_cycle("WLTC3b")
    c = c.with_grade(np.full(len(c), math.radians(slope_deg)))
    sumo_wh = _edc(tmp_path, c, name, slope_deg)
    r = run_cycle(c, vtypes.resolve_vehicle("mmpevem:" + name), SUMO_COMPAT)
    ours_wh = r.battery_j / 3600.0
    assert len(sumo_wh) == len(ours_wh) and r.drivetrain.valid.all()
    np.testing.assert_allclose(ours_wh, sumo_wh, rtol=5e-6, atol=6e-5)
    assert ours_wh.sum() == pytest.approx(sumo_wh.sum(), rel=1e-6)


def test_default_cycle_energy_balance_and_fields():
    r = run_cycle(load_cycle("WLTC3b"), vtypes.resolve_vehicle("mmpevem:VW_ID3"))
    d, s, dt = r.drivetrain, r.summary(), r.dt_s
    # battery = wheel + gear + friction − deficit + motor + aux + R·I², step by step [J]
    rhs = r.wheel_j + (d.gear_loss_w + d.friction_brake_w - d.traction_deficit_w
                       + d.motor_loss_w + r.aux_w + d.battery_loss_w) * dt
    np.testing.assert_allclose(r.battery_j, rhs, rtol=1e-9, atol=1e-6)
    assert s["drivetrain"] == "MMPEVEM" and s["battery_wh"] == pytest.approx(r.battery_j.sum() / 3600)
    assert s["battery_wh"] == pytest.approx(s["traction_wh"] - s["regenerated_wh"] + s["auxiliary_wh"])
    assert s["torque_limit_steps"] == s["power_limit_steps"] == 0
    assert s["motor_loss_wh"] > 0 and s["gear_loss_wh"] > 0 and s["battery_loss_wh"] > 0
    cols = timeseries_frame(r).columns
    assert {"motor_loss_w", "gear_loss_w", "battery_loss_w", "torque_limited"} <= set(cols)


def test_constant_efficiency_vehicle_has_no_drivetrain_fields():
    r = run_cycle(load_cycle("UDDS"), vtypes.resolve_vehicle("chapter-ev"))
    assert r.drivetrain is None and "motor_loss_wh" not in r.summary()
    assert "motor_loss_w" not in timeseries_frame(r).columns


def test_demand_beyond_the_torque_limit_is_capped_counted_and_reported():
    # e-up!: 212 N·m through i = 9, η = 0.96, r = 0.3105 m is at most
    # 212·9·0.96/0.3105 = 5899 N at the wheels; 6 m/s² asks for about 1235·6 + 64·6 ≈ 7800 N
    t = np.arange(0.0, 8.0)
    v = np.array([0, 6, 12, 18, 18, 18, 12, 0], float)
    r = run_cycle(Cycle("launch", t, v), vtypes.resolve_vehicle("mmpevem:VW_eUp"))
    s, d = r.summary(), r.drivetrain
    assert s["torque_limit_steps"] == 3 and d.torque_limited[:3].all()
    assert np.all(d.motor_torque_nm[:3] == 212.0)
    assert np.all(np.isfinite(r.battery_w))
    # the deficit is what the wheels asked for minus what the capped motor delivered
    deficit = r.wheel_j[:3] / r.dt_s[:3] - d.motor_w[:3] * 0.96
    np.testing.assert_allclose(d.traction_deficit_w[:3], deficit, rtol=1e-12)
    assert s["traction_deficit_wh"] == pytest.approx(deficit.sum() / 3600)


def test_cycle_cli_json_and_out(tmp_path, capsys):
    rc = cli.main(["cycle", "WLTC3b", "--vehicle", "mmpevem:VW_ID3", "--json"])
    doc = json.loads(capsys.readouterr().out)
    s = doc["cycles"][0]
    assert rc == 0 and doc["vehicle"] == "VW_ID3"
    for key in ("motor_loss_wh", "gear_loss_wh", "battery_loss_wh", "friction_brake_wh",
                "traction_deficit_wh", "torque_limit_steps", "power_limit_steps"):
        assert key in s
    assert cli.main(["cycle", "WLTC3b", "--vehicle", "mmpevem:VW_ID3", "--out", str(tmp_path / "o")]) == 0
    head = (tmp_path / "o" / "WLTC3B.csv").read_text().splitlines()[0].split(",")
    assert "motor_loss_w" in head and "traction_deficit_w" in head


def test_range_uses_the_drivetrain_and_refuses_grades_beyond_its_limits():
    from roadload.cycles.model import constant_speed_range
    from roadload.physics.drivetrain import DrivetrainArrays, drivetrain_power

    v = vtypes.resolve_vehicle("mmpevem:VW_eUp")
    g = np.radians([0.0, 6.0, 24.0])
    r = constant_speed_range(v, 120 / 3.6, g)
    # flat: the wheel power through the drivetrain (F = P_wheel/v at 33.3 m/s)
    d = drivetrain_power(r.wheel_power_w / (120 / 3.6), np.full(3, 120 / 3.6),
                         DrivetrainArrays.from_params([v], np.zeros(3, np.intp)))
    assert r.battery_power_w[0] == pytest.approx(d.battery_w[0], rel=1e-12)
    assert r.battery_power_w[0] > r.wheel_power_w[0] + v.aux_power_w
    # 24° at 120 km/h asks for 182 kW at the wheels, beyond maximumPower (107 kW)
    assert d.power_limited[2] and math.isnan(r.battery_power_w[2]) and math.isnan(r.range_km[2])
