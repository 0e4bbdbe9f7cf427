"""Reading vehicles the SUMO way: vType XML, SUMO's names and defaults, presets, errors.

The SUMO defaults asserted here are those of SUMO's documentation (Models/Electric:
"the defaults are from the Kia below"; Models/MMPEVEM for wheelRadius), not values read
back from this code. The SUMO-marked tests run the real SUMO 1.28 binaries.
"""

import logging
import math
import os
import re
import subprocess
import xml.etree.ElementTree as ET

import pytest
from numpy.testing import assert_allclose

from roadload.io import sumo_tools
from roadload.io import vtypes
from roadload.errors import UserError
from roadload.physics.vehicle import VehicleParams
from roadload.io.vtypes import (is_electric, list_presets, load_vtypes, params_from_sumo,
                           read_vtypes, resolve_vehicle)

PRESETS = ["chapter-ev", "chapter-prototype", "ebus-12m", "sumo-default"]


def _write(tmp_path, body, name="types.add.xml", root="additional"):
    path = tmp_path / name
    path.write_text(f'<?xml version="1.0" encoding="UTF-8"?>\n<{root}>\n{body}\n</{root}>\n')
    return path


def _vtype(vid="ev", attrs='emissionClass="Energy/unknown"', params=None):
    inner = "".join(f'\n    <param key="{k}" value="{v}"/>' for k, v in (params or {}).items())
    return f'  <vType id="{vid}" {attrs}>{inner}\n  </vType>'


# ----------------------------------------------------------------------------- presets

def test_list_presets():
    assert list_presets() == sorted(PRESETS)


def test_chapter_ev_has_the_chapters_values():
    # chapter section 4.3: wheelbase 200 cm, track 150 cm, tyre radius 33 cm, kerb
    # 150 kg, two rear motors; 4.6: CG symmetric. The preset adds a 75 kg driver as 'loading'.
    v = resolve_vehicle("chapter-ev")
    assert v.name == "chapter-ev"
    assert_allclose([v.mass_kg, v.wheelbase_m, v.track_m, v.wheel_radius_m],
                    [150.0 + 75.0, 2.0, 1.5, 0.33], rtol=1e-12)
    assert_allclose([v.cg_to_front_m, v.cg_to_left_m], [1.0, 0.75], rtol=1e-12)
    assert v.drive_axle == "rear"


def test_chapter_prototype_has_the_chapters_values():
    # chapter section 4.2.2.1: kerb 120 kg, track 103 cm, wheelbase 145 cm, wheel
    # diameter 42 cm, rear-wheel driven (+ 75 kg driver as 'loading')
    v = resolve_vehicle("chapter-prototype")
    assert_allclose([v.mass_kg, v.wheelbase_m, v.track_m, v.wheel_radius_m],
                    [120.0 + 75.0, 1.45, 1.03, 0.42 / 2], rtol=1e-12)
    assert_allclose([v.cg_to_front_m, v.cg_to_left_m], [1.45 / 2, 1.03 / 2], rtol=1e-12)
    assert v.drive_axle == "rear"


def test_sumo_default_preset_has_sumos_documented_defaults():
    # SUMO Models/Electric table (Kia Soul EV defaults) and Models/MMPEVEM (wheelRadius)
    v = resolve_vehicle("sumo-default")
    expected = dict(mass_kg=1830.0, front_area_m2=2.6, drag_coefficient=0.35,
                    rotating_mass_kg=40.0, roll_coefficient=0.01, aux_power_w=100.0,
                    propulsion_efficiency=0.98, recuperation_efficiency=0.96,
                    battery_capacity_wh=35000.0, wheel_radius_m=0.3588,
                    initial_charge_wh=0.5 * 35000.0)
    for name, value in expected.items():
        assert_allclose(getattr(v, name), value, rtol=1e-12, err_msg=name)


def test_ebus_preset_is_a_12m_bus():
    tree = ET.parse(vtypes.preset_path("ebus-12m"))
    (vt,) = tree.getroot().iter("vType")
    assert vt.get("vClass") == "bus" and float(vt.get("length")) == 12.0
    v = resolve_vehicle("ebus-12m")
    # Solaris Urbino 12 electric: wheelbase 5.9 m, 300 kWh, 2 x 125 kW; kerb 13 000 kg + driver
    assert_allclose([v.wheelbase_m, v.battery_capacity_wh, v.max_regen_power_w, v.mass_kg],
                    [5.9, 300e3, 250e3, 13075.0], rtol=1e-12)
    assert v.drive_axle == "rear"


@pytest.mark.parametrize("name", PRESETS)
def test_presets_are_plain_sumo_files_with_one_electric_vtype(name):
    path = vtypes.preset_path(name)
    found = read_vtypes(path)
    assert list(found) == [name]
    assert found[name].electric
    # loaded by the same reader as a user's file
    assert load_vtypes(path)[name] == resolve_vehicle(name) == resolve_vehicle(f"{path}:{name}")


def test_every_preset_value_has_a_comment_with_its_source():
    # each <param> line of a preset carries an XML comment (its source or assumption)
    for name in PRESETS:
        for line in vtypes.preset_path(name).read_text().splitlines():
            if "<param " in line and "has.battery.device" not in line:
                assert "<!--" in line, f"{name}: {line.strip()}"


# ------------------------------------------------------------- SUMO names and defaults

def test_only_sumo_names_gives_sumo_defaults_for_the_rest(tmp_path):
    body = _vtype("soul", 'emissionClass="Energy/unknown" mass="1830"',
                  {"has.battery.device": "true", "frontSurfaceArea": "2.4",
                   "airDragCoefficient": "0.3", "device.battery.capacity": "64000"})
    v = load_vtypes(_write(tmp_path, body))["soul"]
    assert_allclose([v.mass_kg, v.front_area_m2, v.drag_coefficient, v.battery_capacity_wh],
                    [1830.0, 2.4, 0.3, 64000.0])
    # the rest: SUMO's defaults (Models/Electric) and SUMO's half-full battery
    assert_allclose([v.rotating_mass_kg, v.roll_coefficient, v.aux_power_w,
                     v.propulsion_efficiency, v.recuperation_efficiency, v.initial_charge_wh],
                    [40.0, 0.01, 100.0, 0.98, 0.96, 32000.0])
    assert v.wheel_radius_m == 0.3588


def test_empty_vtype_equals_sumo_default_preset():
    bare = params_from_sumo("sumo-default", {}, {})
    assert bare == resolve_vehicle("sumo-default")


def test_loading_is_added_to_mass():
    v = params_from_sumo("t", {"mass": "1000"}, {"loading": "250"})
    assert v.mass_kg == 1250.0


@pytest.mark.parametrize("attrs,params,mass", [
    ({}, {"vehicleMass": "1200"}, 1200.0),                 # deprecated name still read
    ({"mass": "1500"}, {"vehicleMass": "1200"}, 1500.0),   # the attribute wins, as in SUMO
    ({}, {}, 1830.0),                                       # SUMO's default
])
def test_mass_attribute_and_old_vehicle_mass(attrs, params, mass):
    assert params_from_sumo("t", attrs, params).mass_kg == mass


def test_old_sumo_names_are_read():
    v = params_from_sumo("t", {}, {"internalMomentOfInertia": "12",
                                   "maximumBatteryCapacity": "20000",
                                   "actualBatteryCapacity": "15000"})
    assert (v.rotating_mass_kg, v.battery_capacity_wh, v.initial_charge_wh) == (12, 20000, 15000)
    # rotatingMass beats internalMomentOfInertia; for the battery SUMO 1.28 uses the old name
    v = params_from_sumo("t", {}, {"rotatingMass": "40", "internalMomentOfInertia": "12",
                                   "device.battery.capacity": "20000",
                                   "maximumBatteryCapacity": "30000"})
    assert (v.rotating_mass_kg, v.battery_capacity_wh) == (40, 30000)


def test_geometry_pairs():
    v = params_from_sumo("t", {}, {"roadload.wheelbase": "2.5", "roadload.cgToRearAxle": "1.5"})
    assert_allclose([v.cg_to_front_m, v.cg_to_rear_m], [1.0, 1.5])
    v = params_from_sumo("t", {}, {"roadload.cgToFrontAxle": "1.2",
                                   "roadload.cgToRearAxle": "1.3"})
    assert_allclose(v.wheelbase_m, 2.5)
    v = params_from_sumo("t", {}, {"roadload.track": "1.6", "roadload.cgToRightWheels": "0.7"})
    assert_allclose([v.cg_to_left_m, v.cg_to_right_m], [0.9, 0.7])
    v = params_from_sumo("t", {}, {"roadload.driveAxle": " All "})
    assert v.drive_axle == "all"
    assert params_from_sumo("t", {}, {"roadload.maxRegenPower": "inf"}).max_regen_power_w == math.inf


def _default_lines(caplog, level):
    return [r.getMessage() for r in caplog.records
            if r.levelno == level and r.name == "roadload.io.vtypes" and "default" in r.getMessage()]


def test_defaults_are_logged_in_one_line_per_vtype_once(caplog):
    vtypes.reset_default_log()
    with caplog.at_level(logging.INFO, logger="roadload.io.vtypes"):
        for vid in ("a", "a", "a", "b"):
            params_from_sumo(vid, {"mass": "1000"}, {"airDragCoefficient": "0.3"})
    lines = _default_lines(caplog, logging.INFO)
    # one line per vType, a vType read again with the same parameters is not reported again
    assert len(lines) == 2
    assert lines[0].startswith("vType 'a': ") and lines[1].startswith("vType 'b': ")
    n_missing = len(vtypes.PARAMETERS) - 2
    assert f"{n_missing} parameters not given" in lines[0]
    assert "frontSurfaceArea" in lines[0] and "roadload.wheelbase" in lines[0]
    # given values are never reported as defaults
    assert "airDragCoefficient" not in lines[0] and "mass," not in lines[0]
    assert not _default_lines(caplog, logging.DEBUG)  # details only at DEBUG
    # the same vType with another set of missing parameters is reported again
    caplog.clear()
    with caplog.at_level(logging.INFO, logger="roadload.io.vtypes"):
        params_from_sumo("a", {}, {})
    lines = _default_lines(caplog, logging.INFO)
    assert len(lines) == 1 and f"{n_missing + 2} parameters not given" in lines[0]
    assert "mass" in lines[0] and "airDragCoefficient" in lines[0]


def test_default_values_and_sources_at_debug(caplog):
    vtypes.reset_default_log()
    with caplog.at_level(logging.DEBUG, logger="roadload.io.vtypes"):
        params_from_sumo("a", {"mass": "1000"}, {"airDragCoefficient": "0.3"})
        params_from_sumo("a", {"mass": "1000"}, {"airDragCoefficient": "0.3"})
    debug = _default_lines(caplog, logging.DEBUG)
    assert len(debug) == len(vtypes.PARAMETERS) - 2  # one per defaulted parameter, once
    area = [m for m in debug if "'frontSurfaceArea'" in m]
    # SUMO's documented default (Models/Electric) with its unit and source
    assert area == ["vType 'a': default 'frontSurfaceArea' = 2.6 m² "
                    "[SUMO Energy-model default (Models/Electric, the Kia Soul EV values)]"]
    assert not [m for m in debug if "'mass'" in m or "'airDragCoefficient'" in m]


# ---------------------------------------------------------------------------- is_electric

@pytest.mark.parametrize("attrs,params,expected", [
    ({"emissionClass": "Energy/unknown"}, {}, True),
    ({"emissionClass": "Energy/default"}, {}, True),
    ({"emissionClass": "Energy"}, {}, True),
    ({"emissionClass": "MMPEVEM"}, {}, True),
    ({}, {"has.battery.device": "true"}, True),           # SUMO assigns Energy/default
    ({}, {"device.battery.probability": "1"}, True),
    ({}, {"device.battery.probability": "0"}, False),
    ({}, {}, False),                                       # SUMO: HBEFA4/PC_petrol_Euro-4
    ({"vClass": "evehicle"}, {}, False),                   # SUMO: Zero/default
    ({"emissionClass": "HBEFA4/PC_petrol_Euro-4"}, {"has.battery.device": "true"}, False),
    ({"emissionClass": "Zero"}, {}, False),
])
def test_is_electric(attrs, params, expected):
    assert is_electric(attrs, params) is expected


def test_load_electric_only(tmp_path):
    body = "\n".join([_vtype("ev"), _vtype("car", 'vClass="passenger"'),
                      _vtype("bev", "", {"has.battery.device": "true"})])
    path = _write(tmp_path, body, "mixed.rou.xml", root="routes")
    found = read_vtypes(path)
    assert {k: v.electric for k, v in found.items()} == {"ev": True, "car": False, "bev": True}
    assert list(load_vtypes(path, electric_only=True)) == ["ev", "bev"]
    assert list(load_vtypes(path)) == ["ev", "car", "bev"]


def test_file_without_vtypes(tmp_path):
    path = _write(tmp_path, '  <route id="r" edges="e"/>', "only.rou.xml", root="routes")
    assert read_vtypes(path, require=False) == {}
    with pytest.raises(UserError, match=r"only\.rou\.xml: no <vType>"):
        read_vtypes(path)


def test_vtype_distribution_members_are_read(tmp_path):
    body = f'  <vTypeDistribution id="mix">\n{_vtype("a")}\n{_vtype("b")}\n  </vTypeDistribution>'
    assert list(read_vtypes(_write(tmp_path, body))) == ["a", "b"]


# ------------------------------------------------------------------------- bad definitions

BAD = [
    ("zero-mass", 'emissionClass="Energy" mass="0"', {}, "mass"),
    ("neg-mass", 'emissionClass="Energy" mass="-10"', {}, "mass"),
    ("old-neg-mass", 'emissionClass="Energy"', {"vehicleMass": "-1"}, "vehicleMass"),
    ("text-mass", 'emissionClass="Energy" mass="heavy"', {}, "mass"),
    ("eff-high", 'emissionClass="Energy"', {"propulsionEfficiency": "1.2"}, "propulsionEfficiency"),
    ("eff-zero", 'emissionClass="Energy"', {"recuperationEfficiency": "0"}, "recuperationEfficiency"),
    ("a1-outside", 'emissionClass="Energy"',
     {"roadload.wheelbase": "2.0", "roadload.cgToFrontAxle": "2.2"}, "roadload.cgToFrontAxle"),
    ("a1-negative", 'emissionClass="Energy"', {"roadload.cgToFrontAxle": "-0.1"},
     "roadload.cgToFrontAxle"),
    ("a1a2-sum", 'emissionClass="Energy"', {"roadload.wheelbase": "2.0",
     "roadload.cgToFrontAxle": "1.2", "roadload.cgToRearAxle": "1.0"}, "roadload.cgToFrontAxle"),
    ("a2-too-long", 'emissionClass="Energy"', {"roadload.wheelbase": "2.0",
     "roadload.cgToRearAxle": "2.5"}, "roadload.cgToRearAxle"),
    ("b1-outside", 'emissionClass="Energy"', {"roadload.track": "1.5",
     "roadload.cgToLeftWheels": "1.6"}, "roadload.cgToLeftWheels"),
    ("axle", 'emissionClass="Energy"', {"roadload.driveAxle": "middle"}, "roadload.driveAxle"),
    ("nan-area", 'emissionClass="Energy"', {"frontSurfaceArea": "nan"}, "frontSurfaceArea"),
    ("text-cd", 'emissionClass="Energy"', {"airDragCoefficient": "low"}, "airDragCoefficient"),
    ("inf-cr", 'emissionClass="Energy"', {"rollDragCoefficient": "inf"}, "rollDragCoefficient"),
    ("neg-radius", 'emissionClass="Energy"', {"wheelRadius": "-0.3"}, "wheelRadius"),
    ("zero-capacity", 'emissionClass="Energy"', {"device.battery.capacity": "0"},
     "device.battery.capacity"),
    ("overcharged", 'emissionClass="Energy"', {"device.battery.capacity": "1000",
     "device.battery.chargeLevel": "2000"}, "device.battery.chargeLevel"),
    ("neg-loading", 'emissionClass="Energy"', {"loading": "-5"}, "loading"),
    ("misspelt", 'emissionClass="Energy"', {"roadload.wheelBase": "2.0"}, "roadload.wheelBase"),
    ("neg-regen", 'emissionClass="Energy"', {"roadload.maxRegenPower": "-1"},
     "roadload.maxRegenPower"),
    ("old-capacity", 'emissionClass="Energy"', {"maximumBatteryCapacity": "0"},
     "maximumBatteryCapacity"),
    ("old-rotating", 'emissionClass="Energy"', {"internalMomentOfInertia": "-1"},
     "internalMomentOfInertia"),
]


@pytest.mark.parametrize("vid,attrs,params,param", BAD, ids=[b[0] for b in BAD])
def test_bad_definition_names_file_vtype_and_parameter(tmp_path, vid, attrs, params, param):
    # a good vType first, so that the line number of the bad one is not 1
    path = _write(tmp_path, _vtype("good") + "\n" + _vtype(vid, attrs, params))
    with pytest.raises(UserError) as err:
        load_vtypes(path)
    msg = str(err.value)
    assert str(path) in msg and f"vType '{vid}'" in msg and f"'{param}'" in msg, msg
    assert f"{path}:5:" in msg  # the line of the bad <vType> (declaration, root, good x2)
    assert "\n" not in msg
    # and through resolve_vehicle
    with pytest.raises(UserError, match=f"vType '{vid}'"):
        resolve_vehicle(f"{path}:{vid}")


def test_malformed_xml_names_file_and_line(tmp_path):
    path = tmp_path / "broken.xml"
    path.write_text('<additional>\n  <vType id="a" mass="1000">\n  </vTyp>\n</additional>\n')
    with pytest.raises(UserError, match=r"broken\.xml:3: malformed XML"):
        read_vtypes(path)


@pytest.mark.parametrize("body,match", [
    ('  <vType mass="1000"/>', "without an 'id'"),
    (_vtype("a") + "\n" + _vtype("a"), "defined twice"),
    ('  <vType id="a"><param value="1"/></vType>', "without a 'key'"),
    ('  <route id="r" edges="e"/>', "no <vType>"),
])
def test_structural_errors(tmp_path, body, match):
    with pytest.raises(UserError, match=match):
        read_vtypes(_write(tmp_path, body))


# -------------------------------------------------------------------------- resolve_vehicle

def test_resolve_forms(tmp_path):
    one = _write(tmp_path, _vtype("mine", 'emissionClass="Energy" mass="1400"'), "one.xml")
    assert resolve_vehicle(str(one)).mass_kg == 1400.0
    assert resolve_vehicle(f"{one}:mine").name == "mine"
    two = _write(tmp_path, _vtype("x") + "\n" + _vtype("y"), "two.rou.xml", root="routes")
    assert resolve_vehicle(f"{two}:y").name == "y"
    with pytest.raises(UserError, match=r"2 vTypes.*x, y"):
        resolve_vehicle(str(two))
    with pytest.raises(UserError, match=r"no vType 'z'.*x, y"):
        resolve_vehicle(f"{two}:z")
    with pytest.raises(UserError, match="not found"):
        resolve_vehicle(str(tmp_path / "missing.xml"))
    with pytest.raises(UserError, match="unknown vehicle preset 'nope'.*chapter-ev"):
        resolve_vehicle("nope")
    with pytest.raises(UserError, match="no vehicle given"):
        resolve_vehicle("")


def test_resolve_gzipped_file(tmp_path):
    import gzip

    path = tmp_path / "t.add.xml.gz"
    with gzip.open(path, "wt") as fh:
        fh.write("<additional>" + _vtype("z", 'emissionClass="Energy" mass="999"') + "</additional>")
    assert resolve_vehicle(str(path)).mass_kg == 999.0


def test_non_electric_vtype_loads_with_a_warning(tmp_path, caplog):
    path = _write(tmp_path, _vtype("petrol", 'emissionClass="HBEFA4/PC_petrol_Euro-4"'))
    with caplog.at_level(logging.WARNING, logger="roadload.io.vtypes"):
        v = resolve_vehicle(str(path))
    assert isinstance(v, VehicleParams)
    assert any("not an electric vType" in r.getMessage() for r in caplog.records)


# ----------------------------------------------------------------------- the real SUMO

def _sumo_env():
    env = dict(os.environ)
    env["SUMO_HOME"] = str(sumo_tools.sumo_home())  # local XML schemas for -X always
    return env


@pytest.mark.sumo
def test_sumo_runs_every_preset(tmp_path):
    """SUMO validates each preset against its schema and drives a vehicle of each."""
    net = tmp_path / "grid.net.xml"
    subprocess.run([sumo_tools.binary("netgenerate"), "--grid", "--grid.number", "2",
                    "--grid.length", "200", "-o", str(net)], check=True, capture_output=True,
                   env=_sumo_env())
    routes = tmp_path / "v.rou.xml"
    routes.write_text("<routes>\n" + "".join(
        f'  <vehicle id="v_{p}" type="{p}" depart="{i}"><route edges="A0A1 A1B1"/></vehicle>\n'
        for i, p in enumerate(PRESETS)) + "</routes>\n")
    tripinfo = tmp_path / "tripinfo.xml"
    adds = ",".join(str(vtypes.preset_path(p)) for p in PRESETS)
    proc = subprocess.run([sumo_tools.binary("sumo"), "-n", str(net), "-a", adds, "-r",
                           str(routes), "--xml-validation", "always", "--end", "120",
                           "--tripinfo-output", str(tripinfo), "--no-step-log"],
                          capture_output=True, text=True, env=_sumo_env(), timeout=60)
    assert proc.returncode == 0, proc.stderr
    assert "Error" not in proc.stderr and "Warning" not in proc.stderr, proc.stderr
    trips = {t.get("id"): t for t in ET.parse(tripinfo).getroot().iter("tripinfo")}
    assert set(trips) == {f"v_{p}" for p in PRESETS}
    for p in PRESETS:
        battery = trips[f"v_{p}"].find("battery")
        assert battery is not None and float(battery.get("totalEnergyConsumed")) > 0
        # SUMO reads the same capacity; it starts at half of it (SUMO's default)
        assert_allclose(float(battery.get("actualBatteryCapacity")),
                        resolve_vehicle(p).initial_charge_wh, rtol=0.05)


def _sumo_energy_wh(tmp_path, add_file, vtype_id):
    """SUMO's own electricity use of a vType over a fixed speed trace (emissionsDrivingCycle)."""
    cycle = tmp_path / "cycle.csv"
    speeds = [0, 2, 4, 6, 8, 10, 12, 14, 14, 14, 14, 12, 10, 8, 6, 4, 2, 0]
    cycle.write_text("\n".join(f"{t};{v}" for t, v in enumerate(speeds)) + "\n")
    out = tmp_path / f"{vtype_id}.sum.csv"
    proc = subprocess.run([sumo_tools.binary("emissionsDrivingCycle"), "-t", str(cycle),
                           "--additional-files", str(add_file), "--vtype", vtype_id,
                           "--compute-a", "--sum-output", str(out),
                           "-o", str(tmp_path / f"{vtype_id}.csv")],
                          capture_output=True, text=True, env=_sumo_env(), timeout=30)
    assert proc.returncode == 0, proc.stderr
    header, row = out.read_text().strip().splitlines()[:2]
    return float(dict(zip(header.split(","), row.split(",")))["FCel"])


@pytest.mark.sumo
def test_sumo_agrees_on_defaults_and_loading(tmp_path):
    """The sumo-default preset is SUMO's default vehicle, and SUMO adds 'loading' to mass."""
    path = _write(tmp_path, "\n".join([
        _vtype("bare", 'emissionClass="Energy/unknown"'),
        _vtype("kerb_plus_driver", 'emissionClass="Energy/unknown" mass="150"',
               {"loading": "75"}),
        _vtype("total", 'emissionClass="Energy/unknown" mass="225"')]))
    default = _sumo_energy_wh(tmp_path, vtypes.preset_path("sumo-default"), "sumo-default")
    bare = _sumo_energy_wh(tmp_path, path, "bare")
    assert default > 0
    assert_allclose(bare, default, rtol=1e-9)
    assert_allclose(_sumo_energy_wh(tmp_path, path, "kerb_plus_driver"),
                    _sumo_energy_wh(tmp_path, path, "total"), rtol=1e-9)
    # and our reader says the same
    loaded = load_vtypes(path)
    assert loaded["kerb_plus_driver"].mass_kg == loaded["total"].mass_kg == 225.0
    assert params_from_sumo("sumo-default", {}, {}) == resolve_vehicle("sumo-default")


# ------------------------------------------------------------------------------- the docs

def test_docs_cover_every_parameter_and_their_example_loads(tmp_path):
    from pathlib import Path

    doc = (Path(__file__).resolve().parent.parent / "docs" / "vehicles.md").read_text()
    for spec in vtypes.PARAMETERS:
        assert f"`{spec.key}`" in doc, spec.key
    for name in PRESETS:
        assert f"| {name} |" in doc, name
    example = doc.split("```xml\n", 1)[1].split("```", 1)[0]
    path = tmp_path / "myEV.add.xml"
    path.write_text(example)
    v = resolve_vehicle(str(path))
    assert (v.name, v.mass_kg, v.cg_to_rear_m, v.drive_axle) == ("myEV", 1600.0, 2.77 - 1.30, "rear")


# ------------------------------------------------------------------ unknown names (issue 27)
def _sumo_help_device_options() -> set:
    import re

    text = subprocess.run([sumo_tools.binary("sumo"), "--help"], capture_output=True,
                          text=True, check=True).stdout
    return set(re.findall(r"--device\.([A-Za-z0-9._-]+)", text))


def test_the_device_options_are_those_of_the_installed_sumo():
    assert vtypes.SUMO_DEVICE_OPTIONS == _sumo_help_device_options()
    assert {"battery", "rerouting", "emissions", "ssm", "taxi"} <= vtypes.SUMO_DEVICES


def _schema_vtype_attributes() -> set:
    """The attributes of <vType> in the installed SUMO's schema (vTypeBaseType, with the
    car-following models' attributes)."""
    x = "{http://www.w3.org/2001/XMLSchema}"
    root = ET.parse(sumo_tools.sumo_home() / "data" / "xsd" / "types" / "route.xsd").getroot()
    base = next(t for t in root.iter(f"{x}complexType") if t.get("name") == "vTypeBaseType")
    return {a.get("name") for a in base.iter(f"{x}attribute")}


def test_the_vtype_attributes_are_those_of_sumo_s_schema():
    xsd = _schema_vtype_attributes()
    assert {"mass", "accel", "speedFactor", "tau", "delta", "lcStrategic"} <= xsd
    assert vtypes.SUMO_SCHEMA_VTYPE_ATTRIBUTES == xsd - vtypes.SUMO_VTYPE_ATTRIBUTES
    for a in sorted(xsd - {"id"}):
        assert vtypes.vtype_key_kind(a) == "attr", a
        vtypes.check_attribute_key(a)


@pytest.mark.parametrize("key", ["device.battery.capacity", "device.battery.chargeLevel",
                                 "device.battery.maxPower", "device.rerouting.period",
                                 "has.battery.device", "roadload.cgHeight", "myOwnParam",
                                 "airDragCoefficient", "maximumBatteryCapacity", "gearRatio"])
def test_known_and_free_param_keys_pass(key):
    vtypes.check_param_key(key)


@pytest.mark.parametrize("key, needle", [
    ("device.battery.chargLevel", "did you mean 'device.battery.chargeLevel'?"),
    ("device.battery.stateOfHealth", "not a parameter of SUMO 1.28's devices"),
    ("device.rerouting.perod", "did you mean 'device.rerouting.period'?"),
    ("has.battery", "did you mean 'has.battery.device'?"),
    ("roadload.cgHieght", "did you mean 'roadload.cgHeight'?"),
    ("airdragcoefficient", "did you mean 'airDragCoefficient'?"),
    ("rollDragCoeficient", "did you mean 'rollDragCoefficient'?"),
    ("propulsionEfficency", "did you mean 'propulsionEfficiency'?"),
])
def test_a_misspelt_key_in_an_interpreted_namespace_is_refused(key, needle):
    with pytest.raises(UserError, match=re.escape(needle)):
        vtypes.check_param_key(key)


def test_a_vtype_file_with_a_misspelt_device_parameter_is_one_line_naming_file_and_vtype(tmp_path):
    f = tmp_path / "ev.add.xml"
    f.write_text('<additional>\n  <vType id="ev" emissionClass="Energy">\n'
                 '    <param key="has.battery.device" value="true"/>\n'
                 '    <param key="device.battery.chargLevel" value="20000"/>\n'
                 '    <param key="myOwnNote" value="anything"/>\n'
                 '  </vType>\n</additional>\n')
    with pytest.raises(UserError) as exc:
        load_vtypes(f)
    text = str(exc.value)
    assert "\n" not in text
    assert f"{f}:2" in text and "vType 'ev'" in text
    assert "'device.battery.chargLevel'" in text and "'device.battery.chargeLevel'" in text


def test_every_shipped_and_sumo_vehicle_passes_the_check():
    try:
        for name in vtypes.list_presets() + vtypes.list_mmpevem_presets():
            vtypes.resolve_vehicle(name)
    finally:
        vtypes.reset_default_log()   # the defaults of these vTypes are logged once a process


def test_a_vtype_attribute_sumo_does_not_have_is_refused(tmp_path):
    """SUMO 1.28 ignores an unknown vType attribute silently (checked with masss)."""
    f = tmp_path / "ev.add.xml"
    f.write_text('<additional>\n  <vType id="ev" emissionClass="Energy" masss="1700" '
                 'speedFactor="1.1" tau="1" delta="4">\n'
                 '    <param key="has.battery.device" value="true"/>\n  </vType>\n</additional>\n')
    with pytest.raises(UserError, match=re.escape("attribute 'masss' is not a vType attribute of "
                                                  "SUMO 1.28 (did you mean 'mass'?)")) as exc:
        load_vtypes(f)
    assert f"{f}:2" in str(exc.value)
    f.write_text(f.read_text().replace(' masss="1700"', ""))   # delta: a car-following attribute
    assert load_vtypes(f)["ev"].mass_kg == 1830.0
