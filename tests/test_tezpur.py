"""Tests of the shipped Tezpur scenario (sumo_scenarios/tezpur).

What the chapter says about its test route (section 4.6) is the reference: about
500 m, elevation between about 72 m and 74.5 m above sea level, sampled every ≈ 2 m,
with crests and dips. The scenario's network must be what ``roadload build --scenario
tezpur`` makes from the shipped profile, and plain ``sumo -c`` must run it.
"""

from __future__ import annotations

import fnmatch
import re
import subprocess
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest
import sumolib
from numpy.testing import assert_allclose

from roadload.elevation.io import read_profile
from roadload.io.net import lane_index
from roadload.elevation.surface import estimate_surface
from roadload.cli.main import main as cli_main
from roadload.io.sumo_tools import binary
from roadload.scenarios import scenario_config, scenario_dir

HERE = scenario_dir("tezpur")
#: the repository (the tests check its files, whether roadload is installed from it
#: editable or not: installed, roadload.scenarios.ROOT is in site-packages)
REPO = Path(__file__).resolve().parents[1]
PRESETS = REPO / "plugin" / "presets"


def _runs(codes):
    """Number of separate runs of True in a boolean array."""
    c = np.asarray(codes, dtype=bool).astype(int)
    return int(np.sum(np.diff(np.concatenate([[0], c])) == 1))


def test_profile_matches_the_chapter():
    prof = read_profile(HERE / "tezpur.profile.csv")
    assert 495.0 <= prof.length_m <= 505.0
    assert_allclose([prof.elevation_m.min(), prof.elevation_m.max()], [72.0, 74.5], atol=1e-3)
    step = np.diff(prof.distance_m)
    assert_allclose(step, 2.0, atol=0.01)
    # near Tezpur University (26.70 N, 92.83 E)
    assert abs(prof.lat_deg.mean() - 26.70) < 0.01 and abs(prof.lon_deg.mean() - 92.83) < 0.01
    # "various dips and crests": separate crest and dip stretches, at the profile's own
    # precision (rounded to the millimetre: noise bound 0.5 mm, as in build.args)
    surface = estimate_surface(prof, 2.0, noise_m=0.0005)
    assert _runs(surface.point_code == 1) >= 3
    assert _runs(surface.point_code == -1) >= 2
    # "flat to the eye": gentle grades
    assert np.max(np.abs(np.tan(surface.grade_rad))) < 0.05


def test_csv_and_json_are_the_same_profile():
    a = read_profile(HERE / "tezpur.profile.csv")
    b = read_profile(HERE / "tezpur.profile.json")
    assert_allclose(a.distance_m, b.distance_m)
    assert_allclose(a.elevation_m, b.elevation_m)


def test_profile_script_reproduces_the_shipped_files(tmp_path):
    from roadload.scenarios.tezpur import make_profile

    make_profile.write(tmp_path)
    for name in ("tezpur.profile.csv", "tezpur.profile.json"):
        assert (tmp_path / name).read_text() == (HERE / name).read_text()


def _lanes(net_file):
    net = sumolib.net.readNet(str(net_file), withInternal=True)
    out = {}
    for edge in net.getEdges(withInternal=True):
        for lane in edge.getLanes():
            out[lane.getID()] = (lane.getLength(), np.array(lane.getShape3D()))
    return out, net._location


def test_shipped_network_is_a_fresh_build(tmp_path):
    fresh = tmp_path / "tezpur.net.xml"
    assert cli_main(["build", "--scenario", "tezpur", "-o", str(fresh)]) == 0
    shipped, loc_shipped = _lanes(HERE / "tezpur.net.xml")
    built, loc_built = _lanes(fresh)
    assert sorted(shipped) == sorted(built)
    for lane_id, (length, shape) in shipped.items():
        length_b, shape_b = built[lane_id]
        assert shape.shape == shape_b.shape, lane_id
        assert_allclose(shape_b, shape, atol=1e-4, err_msg=lane_id)
        assert_allclose(length_b, length, atol=0.011, err_msg=lane_id)
    assert loc_built == loc_shipped


def test_network_is_geo_referenced_and_carries_the_profile():
    net = sumolib.net.readNet(str(HERE / "tezpur.net.xml"))
    assert "+proj=utm +zone=46" in net._location["projParameter"]
    ix = lane_index(HERE / "tezpur.net.xml")
    assert ix.has_elevation and ix.noise_m == 0.0005
    z = np.concatenate([ix.lane_arrays(f"main_{k}_0")["elevation_m"] for k in (1, 2, 3)])
    assert 72.0 - 1e-3 <= z.min() and z.max() <= 74.5 + 1e-3
    kappa = np.concatenate([ix.lane_arrays(f"main_{k}_0")["curvature_pt_1pm"] for k in (1, 2, 3)])
    assert (kappa > 0).any() and (kappa < 0).any(), "the lane index sees crests and dips"
    # the test route is intact: main_1 main_2 main_3 is 500 m of road
    lengths = [net.getEdge(f"main_{k}").getLength() for k in (1, 2, 3)]
    assert 470.0 < sum(lengths) < 500.5


def test_vtypes_are_the_presets():
    mine = {v.get("id"): v for v in ET.parse(HERE / "vtypes.add.xml").getroot().iter("vType")}
    for name in ("chapter-ev", "chapter-prototype"):
        preset = next(ET.parse(PRESETS / f"{name}.xml").getroot().iter("vType"))
        copy = mine[name]
        assert copy.attrib == preset.attrib
        assert ({p.get("key"): p.get("value") for p in copy.iter("param")}
                == {p.get("key"): p.get("value") for p in preset.iter("param")})
    assert {"motorcycle", "car", "autorickshaw", "bus"} <= set(mine)


def test_demand_has_the_test_route_ev():
    root = ET.parse(HERE / "demand.rou.xml").getroot()
    routes = {r.get("id"): r.get("edges") for r in root.iter("route")}
    assert routes["east"] == "main_1 main_2 main_3"
    assert routes["west"] == "-main_3 -main_2 -main_1"
    ev = [v for v in root.iter("vehicle") if v.get("type") == "chapter-ev"]
    assert ev and ev[0].get("id") == "ev_test" and ev[0].get("route") == "east"
    types = {f.get("type") for f in root.iter("flow")}
    assert {"motorcycle", "car", "autorickshaw", "chapter-ev"} <= types


def test_all_files_are_package_data():
    import tomllib

    cfg = tomllib.loads((REPO / "pyproject.toml").read_text())
    patterns = cfg["tool"]["setuptools"]["package-data"]["roadload.scenarios"]
    source = REPO / "sumo_scenarios"
    for path in (source / "tezpur").iterdir():
        if path.name == "__pycache__":
            continue
        rel = path.relative_to(source).as_posix()
        assert any(fnmatch.fnmatch(rel, p) for p in patterns), rel


@pytest.mark.sumo
def test_plain_sumo_runs_it(tmp_path):
    cfg = scenario_config("tezpur")
    assert cfg.name == "tezpur.sumocfg"
    proc = subprocess.run([binary("sumo"), "-c", str(cfg), "--duration-log.statistics", "true",
                           "--tripinfo-output", str(tmp_path / "trips.xml")],
                          capture_output=True, text=True, cwd=tmp_path, timeout=120)
    out = proc.stdout + proc.stderr
    assert proc.returncode == 0, out
    assert "Error" not in out
    inserted = int(re.search(r"Inserted: (\d+)", out).group(1))
    assert 200 <= inserted <= 400
    trips = ET.parse(tmp_path / "trips.xml").getroot()
    ids = {t.get("id") for t in trips.iter("tripinfo")}
    assert "ev_test" in ids and "proto_test" in ids
    # the EV drove the whole test route
    ev = next(t for t in trips.iter("tripinfo") if t.get("id") == "ev_test")
    assert float(ev.get("routeLength")) > 490.0
    # nobody teleported
    assert "Teleports: 0" in out or "Teleports" not in out
