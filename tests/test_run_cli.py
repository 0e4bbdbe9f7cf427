"""``roadload run`` end to end: reports, edgeData for duarouter, Ctrl-C, bad input."""

from __future__ import annotations

import json
import signal
import subprocess
import sys
import time
import xml.etree.ElementTree as ET

import pandas as pd
import pytest

from roadload.cli.main import main
from roadload.io.reports import VEHICLE_COLUMNS
from roadload.io.sumo_tools import binary
from sumo_builders import cli, hill_scenario, routes_xml

pytestmark = pytest.mark.sumo


@pytest.fixture(scope="module")
def report(tmp_path_factory):
    d = tmp_path_factory.mktemp("run")
    cfg = hill_scenario(d, n_cars=4)
    out = d / "out"
    r = cli("-q", "run", cfg, "--out", out, "--json", "--trace", "ev0,ev1", "--seed", "3")
    return d, cfg, out, r


def test_run_writes_every_report(report):
    d, cfg, out, r = report
    assert r.returncode == 0, r.stderr
    assert r.stderr == ""                      # no progress bar when stderr is not a tty
    summary = json.loads(r.stdout)
    assert summary["status"] == "complete" and summary["vehicles"] == 4
    assert summary["skipped_by_vtype"] == {"ice": {"vehicles": 1, "reason": "not electric"}}
    assert sorted(p.name for p in out.iterdir()) == sorted(summary["files"])
    veh = pd.read_csv(out / "vehicles.csv")
    assert list(veh.columns) == list(VEHICLE_COLUMNS)
    assert (veh["status"] == "arrived").all() and (veh["distance_m"] > 1400).all()
    comp = veh["roll_wh"] + veh["grade_wh"] + veh["aero_wh"] + veh["inertia_wh"]
    assert comp.to_numpy() == pytest.approx(veh["wheel_wh"].to_numpy(), rel=1e-9)
    routes = pd.read_csv(out / "routes.csv")
    assert routes["vehicles"].tolist() == [4] and routes["route"].tolist() == ["r"]
    assert routes["battery_wh_mean"].iloc[0] == pytest.approx(veh["battery_wh"].mean())
    edges = pd.read_csv(out / "edges.csv")
    assert sorted(edges["edge_id"]) == ["AB", "BC", "CD", "DE"]
    assert (edges["traversals"] == 4).all()
    # the junction passages are booked on the edge before: edges add up to the vehicles
    assert edges["battery_wh"].sum() == pytest.approx(veh["battery_wh"].sum(), rel=1e-9)
    tr = pd.read_parquet(out / "traces.parquet")
    assert set(tr["vehicle_id"]) == {"ev0", "ev1"}
    for col in ("front_left_n", "front_right_n", "rear_left_n", "rear_right_n", "total_n",
                "wheel_power_w", "battery_w"):
        assert col in tr.columns


def test_duarouter_routes_on_the_edgedata(report):
    d, cfg, out, r = report
    root = ET.parse(out / "edgedata.xml").getroot()
    edges = {e.get("id"): float(e.get("energy_wh")) for e in root.iter("edge")
             if e.get("energy_wh") is not None}
    assert set(edges) == {"AB", "BC", "CD", "DE"}
    assert edges["BC"] < edges["AB"]          # downhill is cheaper than uphill
    trips = d / "trips.xml"
    trips.write_text('<routes><trip id="t0" depart="0" from="AB" to="DE"/></routes>')
    routed = d / "routed.rou.xml"
    p = subprocess.run([binary("duarouter"), "-n", str(d / "hill.net.xml"), "--route-files",
                        str(trips), "--weight-files", str(out / "edgedata.xml"),
                        "--weight-attribute", "routing_wh", "-o", str(routed)],
                       capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    route = ET.parse(routed).getroot().find("vehicle/route")
    assert route.get("edges") == "AB BC CD DE"


@pytest.mark.parametrize("started_ignoring_sigint", [False, True])
def test_ctrl_c_writes_a_partial_report(tmp_path, started_ignoring_sigint):
    """Ctrl-C (SIGINT) stops the run with a partial report; so does a SIGINT to a run that
    was started with SIGINT ignored, as a non-interactive shell starts a background job
    (inherited SIG_IGN, issue 27)."""
    routes = routes_xml(0).replace('    <vehicle id="car0" type="ice" route="r" depart="3"/>\n', "")
    routes = routes.replace("</routes>", '    <flow id="f" type="ev" route="r" begin="0" '
                            'end="1000000" period="4"/>\n</routes>')
    # SUMO writes a summary line every step (its header at load, the lines in buffered
    # blocks): once a step line is there, the run is stepping (a fixed sleep sent the
    # SIGINT during start-up on a loaded host)
    steps = tmp_path / "steps.xml"
    cfg = hill_scenario(tmp_path, routes=routes, extra_config=(
        f'    <output>\n        <summary-output value="{steps}"/>\n    </output>\n'))
    out = tmp_path / "out"
    p = subprocess.Popen([sys.executable, "-m", "roadload.cli.main", "-q", "run", str(cfg),
                          "--out", str(out)], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                         text=True, preexec_fn=(lambda: signal.signal(signal.SIGINT, signal.SIG_IGN))
                         if started_ignoring_sigint else None)
    deadline = time.monotonic() + 120
    while not (steps.is_file() and "<step " in steps.read_text(errors="replace")):
        assert p.poll() is None and time.monotonic() < deadline, "the run never started stepping"
        time.sleep(0.1)
    time.sleep(0.5)
    p.send_signal(signal.SIGINT)
    try:
        stdout, stderr = p.communicate(timeout=60)
    finally:
        p.kill()
    assert p.returncode == 130, (p.returncode, stderr[-2000:])
    assert "PARTIAL" in stdout and "PARTIAL" in stderr
    summary = json.loads((out / "summary.json").read_text())
    assert summary["status"] == "partial" and summary["vehicles"] > 0
    assert (out / "PARTIAL.txt").is_file()
    veh = pd.read_csv(out / "vehicles.csv")
    assert (veh["status"] == "running").any()


def one_line_error(r, *fragments):
    assert r.returncode == 2
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1, r.stderr
    assert lines[0].startswith("roadload: error: ")
    assert "Traceback" not in r.stderr
    for f in fragments:
        assert f in lines[0]


def test_unknown_scenario():
    one_line_error(cli("run", "no-such-town"), "unknown scenario 'no-such-town'")


def test_missing_file(tmp_path):
    one_line_error(cli("run", tmp_path / "nothing.sumocfg"), "not found")


def test_broken_vtype_names_file_line_and_parameter(tmp_path):
    cfg = hill_scenario(tmp_path, routes=routes_xml(2).replace('mass="1500"', 'mass="-5"'))
    out = tmp_path / "out"
    r = cli("-q", "run", cfg, "--out", out)
    one_line_error(r, "hill.rou.xml:2", "vType 'ev'", "mass")
    assert not out.exists() and not list(tmp_path.glob(".out.*"))


@pytest.mark.parametrize("late", [False, True])
def test_sumo_error_at_load_and_during_the_run(tmp_path, late):
    depart = 900 if late else 0
    routes = routes_xml(2).replace(
        "</routes>", f'    <vehicle id="bad" type="ev" depart="{depart}"><route edges="AB XX"/>'
        "</vehicle>\n</routes>")
    if not late:  # keep the file sorted by departure
        routes = routes.replace('<vehicle id="bad" type="ev" depart="0"><route edges="AB XX"/>'
                                "</vehicle>\n", "").replace(
            '    <vehicle id="ev0"', '    <vehicle id="bad" type="ev" depart="0"><route '
            'edges="AB XX"/></vehicle>\n    <vehicle id="ev0"', 1)
    cfg = hill_scenario(tmp_path, routes=routes)
    out = tmp_path / "out"
    r = cli("-q", "run", cfg, "--out", out)
    one_line_error(r, "SUMO", "'XX'")
    assert ("simulation failed" in r.stderr) == late
    assert not out.exists() and not list(tmp_path.glob(".out.*"))


def test_network_without_elevation_warns(tmp_path):
    cfg = hill_scenario(tmp_path, n_cars=1, with_z=False)
    r = cli("-q", "run", cfg, "--out", tmp_path / "out")
    assert r.returncode == 0
    assert "no elevation" in r.stderr and "Traceback" not in r.stderr
    summary = json.loads((tmp_path / "out" / "summary.json").read_text())
    assert summary["lane_index_has_elevation"] is False


def test_in_process_main_and_sumo_compat_options(tmp_path, capsys):
    cfg = hill_scenario(tmp_path, n_cars=1)
    assert main(["-q", "run", str(cfg), "--out", str(tmp_path / "o"), "--sumo-compat",
                 "--grade-source", "sumo", "--json"]) == 0
    s = json.loads(capsys.readouterr().out)
    assert s["settings"]["g_mps2"] == 9.80665 and s["settings"]["rule"] == "sumo"
    assert s["surfaces"] is False
    assert main(["-q", "run", str(cfg), "--sumo-compat", "--wind-speed-mps", "3"]) == 2
    assert main(["-q", "run", str(cfg), "--end", "-4"]) == 2


def test_default_tezpur_run_draws_figures_4_14_to_4_17(tmp_path):
    out = tmp_path / "tezpur"
    r = cli("-q", "run", "--out", out, "--json")
    assert r.returncode == 0, r.stderr
    s = json.loads(r.stdout)
    for name in ("fig4_14_rear_wheel.png", "fig4_15_front_wheel.png",
                 "fig4_16_front_rear.png", "fig4_17_power.png"):
        assert (out / name).stat().st_size > 10_000
    fig = s["figures"]
    assert fig["vehicle_id"] == "ev_test" and 400 < fig["distance_m"] < 600
    # four wheels carry the vehicle: the mean wheel load is a quarter of its weight
    tr = pd.read_parquet(out / "traces.parquet")
    t = tr[tr["vehicle_id"] == "ev_test"]
    total = t[["front_left_n", "front_right_n", "rear_left_n", "rear_right_n"]].sum(axis=1)
    assert total.mean() == pytest.approx(225.0 * 9.80665, rel=0.01)  # chapter-ev: 150 + 75 kg


def test_progress_bar_only_when_asked_or_on_a_terminal(tmp_path, capsys):
    from roadload.sim.runner import RunOptions, run

    cfg = hill_scenario(tmp_path, n_cars=1)
    run(RunOptions(config=cfg, progress=True))            # no end time: time only
    err = capsys.readouterr().err
    assert err.startswith("\rsimulated: 0 s [") and "vehicles" in err and err.endswith("\n")
    run(RunOptions(config=cfg, progress=True, end_s=300))
    err = capsys.readouterr().err
    assert "/300 s [" in err and "%|" in err and "vehicles" in err
    run(RunOptions(config=cfg))                 # pytest's stderr is not a terminal
    assert capsys.readouterr().err == ""


def test_out_holding_other_files_is_refused_before_the_run(report, tmp_path):
    d, cfg, _, _ = report
    mine = tmp_path / "my-results"
    mine.mkdir()
    (mine / "thesis.txt").write_text("do not lose me")
    r = cli("run", cfg, "--out", mine)
    assert r.returncode == 2
    assert "my-results" in r.stderr and "not an earlier output" in r.stderr
    assert "Traceback" not in r.stderr
    assert "simulation" not in r.stderr.lower()     # refused before SUMO started
    assert [p.name for p in mine.iterdir()] == ["thesis.txt"]
    assert (mine / "thesis.txt").read_text() == "do not lose me"
    # an earlier report is replaced as a whole
    again = tmp_path / "again"
    r = cli("-q", "run", cfg, "--out", again, "--seed", "3", "--trace", "ev0", "--no-figures")
    assert r.returncode == 0, r.stderr
    assert (again / "traces.parquet").exists()
    r = cli("-q", "run", cfg, "--out", again, "--seed", "3", "--no-figures")
    assert r.returncode == 0, r.stderr
    assert (again / "summary.json").exists() and not (again / "traces.parquet").exists()
