"""``roadload compare``: input checks before any simulation, statistics, reproducibility.

The simulation tests run the real SUMO (libsumo) on the reduced hilltown configuration
(``hilltown_test.sumocfg``: 500 s, two OD pairs with four departures each), two
replications, two jobs.
"""

from __future__ import annotations

import json
import math
import re
import subprocess
from pathlib import Path

import pandas as pd
import pytest
from numpy.testing import assert_allclose

from roadload.cli import main as cli
from roadload.compare.engine import CompareOptions, parse_list, plan, read_od_pairs
from roadload.compare.statistics import mark_paired, t_interval
from roadload.errors import UserError
from roadload.io.sumo_tools import binary

from sumo_builders import HILLTOWN, HILLTOWN_TEST, run_cli

TEST_CFG = HILLTOWN_TEST


# ------------------------------------------------------------------ bad input, before any run
@pytest.mark.parametrize("args, needle", [
    (["--strategies", "shortest,greenest"], "unknown strategy 'greenest'"),
    (["--replications", "0"], "--replications must be at least 1, got 0"),
    (["--jobs", "0"], "--jobs must be at least 1, got 0"),
    (["--demand", "light,rushhour"], "unknown demand level 'rushhour'"),
    (["--max-end", "400"], "--max-end (400 s) is before the end of the simulation (500 s)"),
    (["--penetration", "0,1.5"], "--penetration must be a share in [0, 1], got 1.5"),
    (["--penetration", "-0.1"], "--penetration must be a share in [0, 1], got -0.1"),
    (["--penetration", "0,half"], "--penetration: 'half' is not a number"),
    (["--penetration", "0.5", "--reroute-period", "60,-5"],
     "--reroute-period must be a number of seconds >= 0, got -5"),
    (["--reroute-period", "-1"], "--reroute-period must be a number of seconds >= 0, got -1"),
    (["--od", "none"], "--od none without --penetration: there is nothing to route"),
])
def test_bad_options_fail_with_one_line_before_anything_runs(tmp_path, capsys, args, needle):
    out = tmp_path / "report"
    code, _, err = run_cli(["compare", str(TEST_CFG), "--out", str(out), *args], capsys)
    assert code == 2
    assert needle in err
    assert len(err.strip().splitlines()) == 1 and "Traceback" not in err
    assert not out.exists()


def test_out_holding_other_files_is_refused_before_anything_runs(tmp_path, capsys):
    out = tmp_path / "thesis"
    out.mkdir()
    (out / "chapter4.tex").write_text("mine")
    code, _, err = run_cli(["compare", str(TEST_CFG), "--out", str(out)], capsys)
    assert code == 2
    assert f"{out}: exists and is not an earlier output (no compare.json)" in err
    assert len(err.strip().splitlines()) == 1 and "Traceback" not in err
    assert sorted(p.name for p in out.iterdir()) == ["chapter4.tex"]


def _disconnected_scenario(tmp_path: Path, od_lines: str) -> Path:
    nod = tmp_path / "n.nod.xml"
    nod.write_text('<nodes><node id="A" x="0" y="0" z="0"/><node id="B" x="300" y="0" z="5"/>'
                   '<node id="C" x="0" y="200" z="0"/><node id="D" x="300" y="200" z="0"/></nodes>')
    edg = tmp_path / "n.edg.xml"
    edg.write_text('<edges><edge id="ab" from="A" to="B" numLanes="1" speed="13.9"/>'
                   '<edge id="cd" from="C" to="D" numLanes="1" speed="13.9"/></edges>')
    subprocess.run([binary("netconvert"), "-n", str(nod), "-e", str(edg), "-o", str(tmp_path / "n.net.xml"),
                    "--no-warnings"], check=True, capture_output=True)
    (tmp_path / "vtypes.add.xml").write_text(
        (HILLTOWN / "vtypes.add.xml").read_text())
    (tmp_path / "empty.rou.xml").write_text("<routes/>")
    cfg = tmp_path / "two.sumocfg"
    cfg.write_text('<configuration><input><net-file value="n.net.xml"/><route-files value="empty.rou.xml"/>'
                   '<additional-files value="vtypes.add.xml"/></input><time><end value="100"/></time>'
                   '</configuration>')
    (tmp_path / "two.od.xml").write_text(f"<odPairs>\n{od_lines}\n</odPairs>\n")
    return cfg


def test_an_od_pair_without_a_route_is_named_before_anything_runs(tmp_path, capsys):
    cfg = _disconnected_scenario(
        tmp_path, '<odPair id="ok" from="ab" to="ab" type="ev_car" begin="0" end="10" period="5"/>\n'
                  '<odPair id="across" from="ab" to="cd" type="ev_car" begin="0" end="10" period="5"/>')
    code, _, err = run_cli(["compare", str(cfg), "--replications", "1", "--out", str(tmp_path / "r")], capsys)
    assert code == 2
    assert "odPair 'across'" in err and "no route from edge 'ab' to edge 'cd'" in err
    assert not (tmp_path / "r").exists()


@pytest.mark.parametrize("line, needle", [
    ('<odPair id="x" from="ab" to="zz" type="ev_car" begin="0" end="10" period="5"/>',
     "edge 'zz' is not a normal edge"),
    ('<odPair id="x" from="ab" to="ab" type="truck" begin="0" end="10" period="5"/>',
     "vType 'truck' is not defined"),
    ('<odPair id="x" from="ab" to="ab" type="ev_car" begin="0" end="10" period="soon"/>',
     "period='soon' is not a number"),
    ('<odPair id="x" from="ab" to="ab" type="ev_car" begin="0" end="10"/>',
     "needs the attribute 'period'"),
])
def test_od_file_mistakes_name_file_line_and_value(tmp_path, line, needle):
    cfg = _disconnected_scenario(tmp_path, line)
    with pytest.raises(UserError, match=needle) as info:
        plan(CompareOptions(config=str(cfg), replications=1))
    assert "two.od.xml" in str(info.value)


def test_od_file_line_numbers(tmp_path):
    path = tmp_path / "od.xml"
    path.write_text('<odPairs>\n <odPair id="a" from="x" to="y" type="t" begin="0" end="5" period="1"/>\n'
                    ' <odPair id="a" from="x" to="y" type="t" begin="0" end="5" period="1"/>\n</odPairs>')
    with pytest.raises(UserError, match=r"od.xml:3: duplicate odPair id 'a'"):
        read_od_pairs(path)
    pairs = read_od_pairs(HILLTOWN / "hilltown.od.xml")
    assert len(pairs) >= 6
    assert list(pairs[0].departures()) == [60.0 + 60.0 * k for k in range(10)]


def test_t_interval_and_list_parsing():
    # mean 2.5, sample sd sqrt(5/3), t(0.975, 3) = 3.18245 (statistical tables)
    mean, half, n = t_interval([1.0, 2.0, 3.0, 4.0])
    assert n == 4
    assert_allclose(mean, 2.5)
    assert_allclose(half, 3.182446 * math.sqrt(5.0 / 3.0) / 2.0, rtol=1e-6)
    assert math.isnan(t_interval([1.0])[1])
    assert parse_list("shortest, eco-static", ("shortest", "eco-static"), "strategy") == ("shortest", "eco-static")
    with pytest.raises(UserError, match="listed twice"):
        parse_list("shortest,shortest", ("shortest",), "strategy")


# ------------------------------------------------------------------ real runs
@pytest.fixture(scope="module")
def two_reports(tmp_path_factory):
    base = tmp_path_factory.mktemp("compare")
    outs = []
    for k in range(2):
        out = base / f"r{k}"
        code = cli.main(["-q", "compare", str(TEST_CFG), "--strategies", "shortest,eco-static,eco-dynamic",
                         "--replications", "2", "--jobs", "2", "--demand", "medium", "--seed", "7",
                         "--out", str(out)])
        assert code == 0
        outs.append(out)
    return outs


@pytest.mark.sumo
def test_same_seed_gives_a_byte_identical_report(two_reports):
    a, b = two_reports
    names = sorted(p.name for p in a.iterdir())
    assert names == sorted(p.name for p in b.iterdir())
    for n in ("trips.csv", "summary.csv", "headline.csv", "routing.csv", "compare.json", "index.html",
              "energy_vs_time.png", "savings_by_od.png", "routes_map.png"):
        assert n in names
        assert (a / n).read_bytes() == (b / n).read_bytes(), n


@pytest.mark.sumo
def test_ctrl_c_keeps_the_finished_runs_and_the_same_command_resumes(two_reports, tmp_path):
    """Ctrl-C after some runs: exit 130, a report marked partial over the finished runs
    (paired only where every strategy ran), the runs kept in store/; the same command
    again runs only the others and writes the very report of an uninterrupted call."""
    import signal
    import sys
    import time

    out = tmp_path / "cmp"
    args = ["compare", str(TEST_CFG), "--strategies", "shortest,eco-static,eco-dynamic",
            "--replications", "2", "--jobs", "2", "--demand", "medium", "--seed", "7",
            "--out", str(out)]
    p = subprocess.Popen([sys.executable, "-m", "roadload.cli.main", "-q", *args],
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    deadline = time.monotonic() + 300
    while not list((out / "store").glob("*.parquet")):
        assert p.poll() is None and time.monotonic() < deadline, p.stderr.read()
        time.sleep(0.05)
    p.send_signal(signal.SIGINT)
    try:
        _, stderr = p.communicate(timeout=120)
    finally:
        p.kill()
    assert p.returncode == 130, stderr
    assert "Traceback" not in stderr and "PARTIAL" in stderr
    stored = len(list((out / "store").glob("*.parquet")))
    assert 1 <= stored < 6
    doc = json.loads((out / "compare.json").read_text())
    assert doc["status"] == "partial" and doc["runs_not_run"] == 6 - stored
    assert doc["completion_warnings"][0].startswith("PARTIAL REPORT")
    assert "PARTIAL REPORT" in (out / "PARTIAL.txt").read_text()
    assert "PARTIAL REPORT" in (out / "index.html").read_text()
    trips = pd.read_csv(out / "trips.csv")
    runs = trips.groupby(["replication", "strategy"]).size()
    assert len(runs) == stored
    # paired: only in a replication that every strategy finished
    full = {r for r, n in trips.groupby("replication")["strategy"].nunique().items() if n == 3}
    assert set(trips.loc[trips["paired"], "replication"]) <= full
    # the same command again: the stored runs are not run again; the whole report
    code = cli.main(["-q", *args])
    assert code == 0
    assert not (out / "PARTIAL.txt").exists()
    assert json.loads((out / "compare.json").read_text())["status"] == "complete"
    for n in ("trips.csv", "summary.csv", "headline.csv", "routing.csv", "index.html",
              "compare.json", "energy_vs_time.png", "savings_by_od.png", "routes_map.png"):
        assert (out / n).read_bytes() == (two_reports[0] / n).read_bytes(), n
    assert len(list((out / "store").glob("*.parquet"))) == 6


@pytest.mark.sumo
def test_report_contents_and_no_invented_savings(two_reports):
    out = two_reports[0]
    trips = pd.read_csv(out / "trips.csv")
    summary = pd.read_csv(out / "summary.csv")
    # same fleet, same departures in every strategy and replication
    plan_per_run = trips.groupby(["strategy", "replication"])["planned_depart_s"].apply(tuple)
    assert len(set(plan_per_run)) == 1
    assert trips["completed"].all() and trips["paired"].all()
    assert set(trips["seed"]) == {7, 8}
    for col in ("energy_wh", "energy_ci95_wh", "wh_per_km", "travel_time_s", "distance_m",
                "energy_saved_pct", "time_lost_pct"):
        assert summary[col].notna().all(), col
    # where the eco-route is the shortest route, the report must not claim a saving
    same = summary[(summary["od"] == "north_side") & (summary["strategy"] == "eco-static")].iloc[0]
    assert same["same_route_as_shortest"] == 1.0
    assert abs(same["energy_saved_pct"]) <= same["energy_saved_ci95_pct"]
    assert not same["saving_significant"]
    assert same["difference_from"] == "none"
    # and where it goes round the hill, it really drives another route
    detour = summary[(summary["od"] == "north_to_east") & (summary["strategy"] == "eco-static")].iloc[0]
    assert detour["same_route_as_shortest"] == 0.0
    # the trips' means are what the summary says (replication means, then their mean)
    sub = trips[(trips["od"] == "north_to_east") & (trips["strategy"] == "eco-static")]
    assert_allclose(detour["energy_wh"], sub.groupby("replication")["energy_wh"].mean().mean(), rtol=1e-5)
    doc = json.loads((out / "compare.json").read_text())
    assert doc["headline_notes"] and "medium: eco-dynamic" in doc["headline_notes"][0]
    html = (out / "index.html").read_text()
    for link in ("summary.csv", "trips.csv", "routes_map.png", "savings_by_od.png", "energy_vs_time.png"):
        assert link in html
    routing = pd.read_csv(out / "routing.csv")
    static = routing[routing["strategy"].isin(["shortest", "eco-static"])]
    assert (static["clamped_arcs"] == 0).all()
    dyn = routing[routing["strategy"] == "eco-dynamic"].iloc[0]
    assert dyn["arcs_searched"] > 0
    # the dynamic costs did take in measurements from the traffic
    assert dyn["measured_traversals"] > 100 and dyn["edges_measured_per_run"] > 10
    assert (static["measured_traversals"] == 0).all()


# ------------------------------------------------------------------ paired trips, past the end
def test_paired_trips_are_those_completed_under_every_strategy():
    # one vehicle per (demand, replication, vehicle id); by hand: v1 completed under both
    # strategies in replication 0, v2 only under shortest, v1 in replication 1 under neither
    trips = pd.DataFrame([
        ("", 0, "fleet.a.1", "shortest", True), ("", 0, "fleet.a.1", "eco-static", True),
        ("", 0, "fleet.a.2", "shortest", True), ("", 0, "fleet.a.2", "eco-static", False),
        ("", 1, "fleet.a.1", "shortest", False), ("", 1, "fleet.a.1", "eco-static", False),
        ("heavy", 0, "fleet.a.1", "shortest", True), ("heavy", 0, "fleet.a.1", "eco-static", True),
    ], columns=["demand", "replication", "vehicle", "strategy", "completed"])
    assert list(mark_paired(trips, ("shortest", "eco-static"))) == [
        True, True, False, False, False, False, True, True]
    # a strategy that is not compared does not count
    assert list(mark_paired(trips, ("shortest",))) == [True, True, True, True, False, False, True, True]


def _compare(cfg, out, *extra):
    return cli.main(["-q", "compare", str(cfg), "--strategies", "shortest,eco-static",
                     "--replications", "1", "--jobs", "2", "--out", str(out), *extra])


@pytest.fixture(scope="module")
def past_the_end(tmp_path_factory):
    """hilltown_test in heavy traffic, ended at 200 s: the fleet (departures 30-150 s,
    trips of 100-200 s) cannot finish by then. Once as it is now (runs on until the
    fleet has arrived), once stopped at the end (--max-end 200)."""
    base = tmp_path_factory.mktemp("past_end")
    args = ("--demand", "heavy", "--end", "200")
    assert _compare(TEST_CFG, base / "on", *args) == 0
    assert _compare(TEST_CFG, base / "stop", *args, "--max-end", "200") == 0
    return base / "on", base / "stop"


@pytest.mark.sumo
def test_a_fleet_that_cannot_finish_by_the_end_runs_on_until_it_has_arrived(past_the_end):
    on, _ = past_the_end
    trips = pd.read_csv(on / "trips.csv")
    # the scenario is what it claims: fewer than 90 % of the trips arrive by the end ...
    by_end = trips.groupby("strategy")["arrived_by_end"].mean()
    assert (by_end < 0.9).all(), by_end
    # ... and after the fix every one of them arrives, and all are paired
    assert trips["completed"].all() and trips["paired"].all()
    assert (trips.loc[~trips["arrived_by_end"], "arrival_s"] >= 200).all()
    routing = pd.read_csv(on / "routing.csv")
    assert (routing["last_run_end_s"] > 200).all()
    # the background stays as configured: its vehicles after 200 s were kept out
    assert (routing["background_kept_out_after_end"] > 0).all()
    head = pd.read_csv(on / "headline.csv")
    assert (head["paired"] == head["trips"]).all() and not head["pairing_below_90pct"].any()


@pytest.mark.sumo
def test_the_run_up_to_the_end_is_unchanged_by_running_on(past_the_end):
    on, stop = past_the_end
    a, b = pd.read_csv(on / "trips.csv"), pd.read_csv(stop / "trips.csv")
    key = ["strategy", "vehicle"]
    # what a run stopped at the end completed is what the longer run completed by the end,
    # with the same arrival times and energies
    done = b[b["completed"]].set_index(key).sort_index()
    early = a[a["arrived_by_end"]].set_index(key).sort_index()
    assert list(done.index) == list(early.index)
    for col in ("arrival_s", "energy_wh", "distance_m"):
        assert_allclose(done[col], early[col], rtol=1e-9, err_msg=col)


@pytest.mark.sumo
def test_savings_are_over_paired_trips_and_a_thin_pairing_is_flagged(past_the_end):
    _, stop = past_the_end
    trips = pd.read_csv(stop / "trips.csv")
    head = pd.read_csv(stop / "headline.csv").set_index("strategy")
    summary = pd.read_csv(stop / "summary.csv")
    completed = trips.groupby("strategy")["completed"].sum()
    assert (completed < len(trips) / 2).all()
    # paired = the vehicles completed under both strategies
    both = trips[trips["completed"]].groupby("vehicle")["strategy"].nunique()
    paired = set(both[both == 2].index)
    assert set(trips.loc[trips["paired"], "vehicle"]) == paired
    for s in ("shortest", "eco-static"):
        assert head.loc[s, "completed"] == completed[s]
        assert head.loc[s, "paired"] == len(paired)
        assert head.loc[s, "pairing_below_90pct"]
    # the saving: 1 - E(eco-static)/E(shortest), both means over the same paired trips
    # (the CSV files hold 6 significant digits: energies to about 1e-4 Wh, so the
    # saving to about 1e-4 percentage points)
    e = trips[trips["paired"]].groupby("strategy")["energy_wh"].mean()
    assert_allclose(head.loc["eco-static", "energy_saved_pct"],
                    100 * (1 - e["eco-static"] / e["shortest"]), atol=1e-3)
    assert_allclose(head.loc["shortest", "energy_wh"], e["shortest"], rtol=1e-5)
    rows = summary.set_index(["od", "strategy"])
    for od, sub in trips.groupby("od"):
        n = sub.loc[sub["strategy"] == "shortest", "paired"].sum()
        assert rows.loc[(od, "shortest"), "paired"] == n
        assert rows.loc[(od, "shortest"), "pairing_below_90pct"] == (n < 0.9 * (len(sub) / 2))
    doc = json.loads((stop / "compare.json").read_text())
    assert all(r["pairing_below_90pct"] for r in doc["headline"])
    assert doc["completion_warnings"] and f"uses {len(paired)} of" in doc["completion_warnings"][0]
    html = (stop / "index.html").read_text()
    assert html.index("class='warn'") < html.index("<h2>Headline")
    assert "<tr class='flag'>" in html and "energy per trip [Wh]" in html


# ------------------------------------------------------------------ fleet-only, verbose SUMO
def _fleet_only(tmp_path: Path, *, end_s=200, od=None, verbose=False) -> Path:
    """hilltown's network with a configuration whose route file holds only the vTypes:
    the whole fleet comes from the OD file."""
    d = tmp_path / "fleet_only"
    d.mkdir()
    vtype = re.search(r"<vType .*?</vType>", (HILLTOWN / "vtypes.add.xml").read_text(), re.S).group(0)
    (d / "vtypes.rou.xml").write_text(f"<routes>\n{vtype}\n</routes>\n")
    (d / "fleet.od.xml").write_text(od or (HILLTOWN / "hilltown_test.od.xml").read_text())
    report = '<report><verbose value="true"/></report>' if verbose else ""
    (d / "fleet.sumocfg").write_text(
        f'<configuration><input><net-file value="{HILLTOWN / "hilltown.net.xml"}"/>'
        f'<route-files value="vtypes.rou.xml"/></input><time><end value="{end_s}"/>'
        f'<step-length value="1"/></time>{report}</configuration>')
    return d / "fleet.sumocfg"


@pytest.mark.sumo
def test_a_fleet_only_configuration_runs_the_fleet(tmp_path):
    cfg = _fleet_only(tmp_path)
    assert _compare(cfg, tmp_path / "r") == 0
    trips = pd.read_csv(tmp_path / "r" / "trips.csv")
    assert len(trips) == 2 * 8 and trips["completed"].all() and trips["paired"].all()
    head = pd.read_csv(tmp_path / "r" / "headline.csv")
    assert (head["completed"] == 8).all() and head["energy_wh"].notna().all()


@pytest.mark.sumo
def test_a_strategy_that_completes_no_trip_fails_with_one_line(tmp_path, capsys):
    od = ('<odPairs><odPair id="north_to_east" from="n2_5ton2_4" to="n5_3ton6_3" type="ev_car" '
          'begin="10" end="40" period="10"/></odPairs>')
    cfg = _fleet_only(tmp_path, end_s=50, od=od)
    code = _compare(cfg, tmp_path / "r", "--max-end", "60")  # trips take over 100 s
    err = capsys.readouterr().err
    assert code == 1
    assert err.strip().splitlines() == [
        f"roadload: error: no fleet trip completed under shortest ((config)), eco-static ((config)) "
        f"by t = 60 s: nothing to compare (trips in {tmp_path / 'r' / 'trips.csv'})"]


@pytest.mark.sumo
@pytest.mark.parametrize("backend", ["libsumo", "traci"])
def test_json_on_stdout_and_nothing_else_with_a_verbose_configuration(tmp_path, backend):
    from sumo_builders import cli as fresh_cli, hill_scenario

    cfg = hill_scenario(tmp_path / "hill", extra_config='<report><verbose value="true"/></report>')
    assert "no-step-log" not in cfg.read_text()
    r = fresh_cli("run", cfg, "--json", "--no-figures", "--backend", backend, "--out", tmp_path / "run")
    assert r.returncode == 0, r.stderr
    assert json.loads(r.stdout)["vehicles"] == 4
    assert "Loading net-file" in (tmp_path / "run" / "sumo.log").read_text()
    # compare, with two worker processes
    cfg = _fleet_only(tmp_path, verbose=True)
    r = fresh_cli("compare", cfg, "--json", "--strategies", "shortest,eco-static", "--replications", "1",
                  "--jobs", "2", "--backend", backend, "--out", tmp_path / "cmp")
    assert r.returncode == 0, r.stderr
    assert json.loads(r.stdout)["headline"]
    assert (tmp_path / "cmp" / "sumo.log").read_text().count("Loading net-file") == 2


def test_a_stored_run_is_keyed_by_its_task_and_the_contents_of_its_files(tmp_path):
    import shutil

    from roadload.compare.engine import _input_files, task_key

    for f in HILLTOWN.iterdir():
        if f.suffix == ".xml" or f.suffix == ".sumocfg":
            shutil.copy(f, tmp_path / f.name)
    cfg = tmp_path / TEST_CFG.name
    opts = CompareOptions(config=str(cfg), replications=2, strategies=("shortest", "eco-static"))
    p = plan(opts)
    keys = [task_key(t, _input_files(p)) for t in p.tasks]
    assert len(set(keys)) == 4
    # the same task in another plan (one more replication) has the same key
    q = plan(CompareOptions(config=str(cfg), replications=3, strategies=("shortest", "eco-static")))
    assert [task_key(t, _input_files(q)) for t in q.tasks[:4]] == keys
    # a route file changed: every run is another run
    route = tmp_path / "background_medium.rou.xml"
    route.write_text(route.read_text() + "<!-- changed -->\n")
    assert not set(task_key(t, _input_files(p)) for t in p.tasks) & set(keys)


def test_the_routes_map_is_legible_in_index_html_and_marks_origin_and_destination(monkeypatch, tmp_path):
    """Eight OD pairs, as on the city: every text of routes_map.png is at least 10 px high
    at the width index.html shows it; each panel marks its origin and its destination."""
    from roadload.compare import report
    from roadload.io.net import road_graph
    from roadload.routing import router as routing

    p = plan(CompareOptions(config=str(TEST_CFG), replications=1, strategies=("shortest",)))
    graph = road_graph(p.net_file)
    r = routing.Router(graph, "passenger")
    routes, ids = {}, []
    for k in range(8):
        q = p.pairs[k % len(p.pairs)]
        od = f"{q.id}-{k}"
        ids.append(od)
        routes[(od, "_from")], routes[(od, "_to")] = q.from_edge, q.to_edge
        routes[(od, "shortest")] = r.route(q.from_edge, q.to_edge, routing.length_costs(graph)).edges
    saved = {}
    monkeypatch.setattr(report, "_save", lambda fig, path: saved.setdefault("fig", fig))
    report.figure_routes(graph, routes, ids, tmp_path / "routes_map.png")
    fig = saved["fig"]
    dpi = 110                                   # report._save
    scale = min(1.0, report.HTML_IMAGE_WIDTH_PX / (fig.get_figwidth() * dpi))
    px = lambda t: t.get_fontsize() * dpi / 72 * scale  # noqa: E731
    texts = []
    for ax in fig.axes:
        texts += [t for t in ax.get_xticklabels() + ax.get_yticklabels() if t.get_text()]
        legend = ax.get_legend()
        if legend is not None:
            texts += legend.get_texts()
    for legend in fig.legends:
        texts += legend.get_texts()
    assert len(texts) > 20 and "destination" in [t.get_text() for t in texts]
    assert min(px(t) for t in texts) >= 10
    panels = [ax for ax in fig.axes if ax.get_title() in ids]
    assert len(panels) == 8
    for ax, od in zip(panels, ids):
        ends = {line.get_marker(): tuple(line.get_xydata()[0]) for line in ax.get_lines()
                if line.get_marker() in ("o", "s")}
        q = p.pairs[ids.index(od) % len(p.pairs)]
        assert ends["o"] == pytest.approx(tuple(graph.edge_xy[graph.code_of[q.from_edge]][0]))
        assert ends["s"] == pytest.approx(tuple(graph.edge_xy[graph.code_of[q.to_edge]][-1]))


def test_the_measured_costs_section_only_when_a_strategy_routed_on_them():
    from roadload.compare.report import _routing_section

    rows = [{"demand": "", "strategy": s, "runs": 1, "routings": 8} for s in ("shortest", "eco-static")]
    assert _routing_section(pd.DataFrame(rows)) == []
    rows.append({"demand": "", "strategy": "eco-dynamic", "runs": 1, "routings": 8})
    assert "Routing on measured costs" in "".join(_routing_section(pd.DataFrame(rows)))


@pytest.mark.sumo
def test_index_html_leaves_out_the_measured_costs_without_a_dynamic_strategy(past_the_end, two_reports):
    on, _ = past_the_end                        # shortest and eco-static
    assert "Routing on measured costs" not in (on / "index.html").read_text()
    assert "Routing on measured costs" in (two_reports[0] / "index.html").read_text()
