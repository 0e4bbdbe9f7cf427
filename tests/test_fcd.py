"""``roadload fcd``: the same reports from a plain sumo run's FCD (XML and Parquet),
agreeing with ``roadload run`` on the same scenario."""

from __future__ import annotations

import json
import subprocess
import sys
import textwrap

import numpy as np
import pandas as pd
import pytest
from numpy.testing import assert_allclose

from roadload.errors import UserError
from roadload.sim.fcd import read_fcd, row_flags
from roadload.io.sumo_tools import binary
from sumo_builders import cli, hill_scenario, routes_xml

pytestmark = pytest.mark.sumo

TELEPORT = """    <vehicle id="blocker" type="ev" route="r" depart="40" departSpeed="0">
        <stop lane="AB_0" endPos="200" duration="60"/>
    </vehicle>
    <vehicle id="stuck" type="ev" route="r" depart="45"/>
"""
#: Inserted past its arrival position: one FCD row, gone in the next step (it departs
#: and arrives within one step of the FCD).
BLINK = """    <vehicle id="blink" type="ev" depart="5" departPos="last" arrivalPos="1" departSpeed="0">
        <route edges="AB"/>
    </vehicle>
"""
SUMO_OPTS = ("--time-to-teleport", "10")


@pytest.fixture(scope="module")
def scenario(tmp_path_factory):
    d = tmp_path_factory.mktemp("fcd")
    routes = routes_xml(5).replace("</routes>", TELEPORT + "</routes>")
    cfg = hill_scenario(d, routes=routes)
    # roadload run, writing the FCD of the very same simulation
    fcd = d / "run-fcd.xml"
    from roadload.cli.run import write_run_reports
    from roadload.sim.runner import RunOptions, run

    res = run(RunOptions(config=cfg, sumo_args=SUMO_OPTS + (
        "--fcd-output", str(fcd), "--fcd-output.acceleration", "--precision", "6")))
    write_run_reports(res, d / "run")
    # plain sumo runs: Parquet, and XML with SUMO's default precision (2 decimals)
    for name, extra in (("plain.parquet", ()), ("coarse.xml", ())):
        p = subprocess.run([binary("sumo"), "-c", str(cfg), *SUMO_OPTS, "--fcd-output",
                            str(d / name), "--fcd-output.acceleration", "--no-step-log",
                            *extra], capture_output=True, text=True)
        assert p.returncode == 0, p.stderr
    return d, cfg


def vehicles(path):
    return pd.read_csv(path / "vehicles.csv").set_index("vehicle_id")


@pytest.mark.parametrize("fcd_name", ["run-fcd.xml", "plain.parquet", "coarse.xml"])
def test_fcd_agrees_with_run_per_vehicle(scenario, fcd_name):
    d, cfg = scenario
    out = d / f"out-{fcd_name}"
    r = cli("-q", "fcd", d / fcd_name, "--net", d / "hill.net.xml", "--routes",
            d / "hill.rou.xml", "--out", out, "--json")
    assert r.returncode == 0, r.stderr
    a, b = vehicles(d / "run"), vehicles(out)
    assert sorted(a.index) == sorted(b.index)
    b = b.loc[a.index]
    rel = ((b["battery_wh"] - a["battery_wh"]) / a["battery_wh"]).abs()
    assert rel.max() < 5e-3                                  # the 0.5 %
    if fcd_name != "coarse.xml":  # full precision: the same arithmetic on the same data
        assert rel.max() < 1e-6
        # the grade energy is m·g·Δz per step on both paths (climbs from the same rows)
        assert_allclose(b["grade_wh"], a["grade_wh"], rtol=1e-6, atol=1e-6)
    assert (a["status"] == b["status"]).all() and (a["arrival_s"] == b["arrival_s"]).all()
    assert (a["teleports"] == b["teleports"]).all() and a.loc["stuck", "teleports"] == 1
    assert (a["steps"] == b["steps"]).all()
    assert (a["route"] == b["route"]).all()
    ea = pd.read_csv(d / "run" / "edges.csv").set_index("edge_id")
    eb = pd.read_csv(out / "edges.csv").set_index("edge_id")
    assert (ea["traversals"] == eb["traversals"]).all()
    assert json.loads(r.stdout)["source"] == "fcd"


def test_a_vehicle_that_departs_and_arrives_within_one_fcd_step(tmp_path):
    """One FCD row (inserted past its arrival position, gone in the next step): the
    FCD path reports it as ``roadload run`` does, arrived, with nothing counted."""
    extra = BLINK.replace('depart="5"', 'depart="8"')  # after ev0 and ev1 (sorted)
    cfg = hill_scenario(tmp_path, routes=routes_xml(2).replace("</routes>", extra + "</routes>"))
    fcd = tmp_path / "fcd.xml"
    p = subprocess.run([binary("sumo"), "-c", str(cfg), "--fcd-output", str(fcd),
                        "--fcd-output.acceleration", "--no-step-log"], capture_output=True,
                       text=True)
    assert p.returncode == 0, p.stderr
    df = read_fcd(fcd)
    assert (df["vehicle_id"] == "blink").sum() == 1
    r = cli("-q", "run", cfg, "--out", tmp_path / "run", "--no-figures")
    assert r.returncode == 0, r.stderr
    r = cli("-q", "fcd", fcd, "--net", tmp_path / "hill.net.xml", "--routes",
            tmp_path / "hill.rou.xml", "--out", tmp_path / "fcd")
    assert r.returncode == 0, r.stderr
    for v in (vehicles(tmp_path / "run").loc["blink"], vehicles(tmp_path / "fcd").loc["blink"]):
        assert v["status"] == "arrived" and v["depart_s"] == 8.0 and v["arrival_s"] == 9.0
        assert v["steps"] == 0 and v["battery_wh"] == 0.0 and v["distance_m"] == 0.0


def test_teleport_rows_are_found_by_the_jump(scenario):
    d, cfg = scenario
    df = read_fcd(d / "run-fcd.xml")
    first, tele, counted = row_flags(df, 1.0)
    assert set(df.loc[tele, "vehicle_id"]) == {"stuck"}
    assert first.sum() == df["vehicle_id"].nunique()


def test_row_flags_do_not_depend_on_the_row_order(scenario):
    """The flags of rows in time order (a stable sort by vehicle) are those of the same
    rows shuffled (lexsort by vehicle and time), row for row."""
    d, cfg = scenario
    df = read_fcd(d / "run-fcd.xml")
    flags = row_flags(df, 1.0)
    perm = np.random.default_rng(0).permutation(len(df))
    shuffled = df.iloc[perm].reset_index(drop=True)
    assert not (np.diff(shuffled["time_s"].to_numpy()) >= 0).all()
    for ordered, mixed in zip(flags, row_flags(shuffled, 1.0)):
        np.testing.assert_array_equal(ordered[perm], mixed)
    assert flags[1].any() and flags[0].sum() == df["vehicle_id"].nunique()


@pytest.mark.parametrize("with_xy", [True, False])
def test_row_flags_in_one_compiled_pass_are_the_array_flags(scenario, with_xy):
    """loops.fcd_row_flags (rows in time order, each against its vehicle's previous row)
    gives the flags of the array operations, with and without x/y (the jump test)."""
    from roadload.sim import loops

    d, cfg = scenario
    df = read_fcd(d / "run-fcd.xml")
    if not with_xy:
        df = df.drop(columns=["x_m", "y_m"])
    for compiled, arrays in zip(row_flags(df, 1.0, kernels=loops.load()), row_flags(df, 1.0)):
        np.testing.assert_array_equal(compiled, arrays)
    assert row_flags(df, 1.0)[1].any() == with_xy  # the teleport here is a jump, no gap


def test_fcd_without_acceleration_is_refused(scenario, tmp_path):
    d, cfg = scenario
    fcd = tmp_path / "noacc.xml"
    subprocess.run([binary("sumo"), "-c", str(cfg), "--fcd-output", str(fcd), "--end", "20",
                    "--no-step-log"], check=True, capture_output=True)
    with pytest.raises(UserError, match="--fcd-output.acceleration"):
        read_fcd(fcd)
    r = cli("fcd", fcd, "--net", d / "hill.net.xml", "--vtypes", d / "hill.rou.xml",
            "--out", tmp_path / "out")
    assert r.returncode == 2 and "--fcd-output.acceleration" in r.stderr
    assert "Traceback" not in r.stderr and not (tmp_path / "out").exists()


def test_fcd_bad_input(scenario, tmp_path):
    d, cfg = scenario
    r = cli("fcd", tmp_path / "none.xml", "--net", d / "hill.net.xml", "--vtypes",
            d / "hill.rou.xml")
    assert r.returncode == 2 and "not found" in r.stderr
    broken = tmp_path / "broken.xml"
    broken.write_text("<fcd-export><timestep time='0'><vehicle id='a'")
    r = cli("fcd", broken, "--net", d / "hill.net.xml", "--vtypes", d / "hill.rou.xml")
    assert r.returncode == 2 and "malformed" in r.stderr and "Traceback" not in r.stderr
    r = cli("fcd", d / "run-fcd.xml", "--net", d / "hill.net.xml")
    assert r.returncode == 2 and "--vtypes" in r.stderr


def test_fcd_of_a_plain_sumo_run_reproduces_sumos_battery_device(tmp_path):
    """No Python in the loop: sumo writes FCD and battery-output; the FCD replay with
    SUMO's settings and slope gives SUMO's energies."""
    import xml.etree.ElementTree as ET

    cfg = hill_scenario(tmp_path, n_cars=4)
    fcd, batt = tmp_path / "fcd.xml", tmp_path / "battery.xml"
    subprocess.run([binary("sumo"), "-c", str(cfg), "--device.battery.probability", "1",
                    "--battery-output", str(batt), "--battery-output.precision", "8",
                    "--fcd-output", str(fcd), "--fcd-output.acceleration", "--precision", "6",
                    "--no-step-log"], check=True, capture_output=True)
    r = cli("-q", "fcd", fcd, "--net", tmp_path / "hill.net.xml", "--vtypes",
            tmp_path / "hill.rou.xml", "--sumo-compat", "--grade-source", "sumo",
            "--out", tmp_path / "out")
    assert r.returncode == 0, r.stderr
    mine = vehicles(tmp_path / "out")["battery_wh"]
    sumo = {}
    for ts in ET.parse(batt).getroot():
        for v in ts:
            sumo[v.get("id")] = sumo.get(v.get("id"), 0.0) + float(v.get("energyConsumed"))
    for vid, wh in mine.items():
        assert wh == pytest.approx(sumo[vid], rel=1e-6)


def test_wind_needs_the_heading_and_agrees_with_run(scenario, tmp_path):
    d, cfg = scenario
    from roadload.cli.run import write_run_reports
    from roadload.sim.runner import RunOptions, run

    fcd = tmp_path / "fcd.xml"
    res = run(RunOptions(config=cfg, wind_speed_mps=6.0, wind_from_deg=60.0,
                         sumo_args=SUMO_OPTS + ("--fcd-output", str(fcd),
                                                "--fcd-output.acceleration", "--precision", "6")))
    write_run_reports(res, tmp_path / "run")
    r = cli("-q", "fcd", fcd, "--net", d / "hill.net.xml", "--vtypes", d / "hill.rou.xml",
            "--wind-speed-mps", "6", "--wind-from-deg", "60", "--out", tmp_path / "out")
    assert r.returncode == 0, r.stderr
    a, b = vehicles(tmp_path / "run"), vehicles(tmp_path / "out")
    assert ((b.loc[a.index, "aero_wh"] - a["aero_wh"]).abs() / a["aero_wh"]).max() < 1e-6
    assert (a["aero_wh"] > vehicles(d / "run").loc[a.index, "aero_wh"]).all()  # a head wind


@pytest.mark.parametrize("case", ["default", "sumo-compat+trace", "wind", "flat", "mmpevem"])
def test_the_compiled_replay_books_what_the_numpy_replay_books(scenario, tmp_path, case):
    """The replay books each time step with the listener's compiled loop (default) or with
    the NumPy step: every total of every vehicle and edge and every trace row the same,
    to the last bit (the FCD's teleports included; a network without elevation; MMPEVEM
    drivetrains on hilltown's heavy traffic)."""
    from numpy.testing import assert_array_equal

    from roadload.io.net import lane_index
    from roadload.physics.constants import SUMO_COMPAT
    from roadload.sim.fcd import replay
    from roadload.sim.runner import VTypeCatalog

    d, cfg = scenario
    net, vfile, fcd = d / "hill.net.xml", d / "hill.rou.xml", d / "plain.parquet"
    kw = {}
    if case == "sumo-compat+trace":
        kw = dict(settings=SUMO_COMPAT, trace=("car0", "stuck"))
    elif case == "wind":
        fcd = d / "run-fcd.xml"
        kw = dict(wind_speed_mps=7.0, wind_from_deg=300.0)
    elif case == "flat":
        flat = hill_scenario(tmp_path / "flat", with_z=False)
        net, vfile, fcd = flat.parent / "hill.net.xml", flat.parent / "hill.rou.xml", \
            tmp_path / "flat.parquet"
        p = subprocess.run([binary("sumo"), "-c", str(flat), "--fcd-output", str(fcd),
                            "--fcd-output.acceleration", "--no-step-log"],
                           capture_output=True, text=True)
        assert p.returncode == 0, p.stderr
    elif case == "mmpevem":
        import mmpevem_sumo as ms

        ms.build(tmp_path, ["VW_ID3", "Citroen_e-C4"], depart_until_s=40.0)
        mcfg = ms.write_config(tmp_path, 0.5, 150.0)
        fcd = tmp_path / "mmpevem.parquet"
        p = subprocess.run([binary("sumo"), "-c", str(mcfg), "--fcd-output", str(fcd),
                            "--fcd-output.acceleration", "--no-step-log"],
                           capture_output=True, text=True, cwd=tmp_path)
        assert p.returncode == 0, p.stderr
        from roadload.sim.runner import read_sumocfg

        files = read_sumocfg(mcfg)
        net, vfile = files.net_file, [*files.route_files, *files.additional_files]
    df = read_fcd(fcd)
    lanes = lane_index(net)
    out = {}
    for compiled in (True, False):
        catalog = VTypeCatalog(vfile if isinstance(vfile, list) else [vfile])
        r = replay(df, lanes, catalog, compiled=compiled, **kw)
        assert (r.book._kernels is not None) == compiled
        meta, totals = r.book.vehicle_totals()
        out[compiled] = (meta, totals, r.book.edges.floats.copy(), r.book.traces())
    (ma, ta, ea, tra), (mb, tb, eb, trb) = out[True], out[False]
    assert len(ma) >= 4 and ma == mb
    for k in ta:
        assert_array_equal(ta[k], tb[k], err_msg=k)
    assert_array_equal(ea, eb)
    if case == "sumo-compat+trace":
        assert len(tra["vehicle_id"]) > 100
    for k in tra:
        assert_array_equal(np.asarray(tra[k]), np.asarray(trb[k]), err_msg=k)


def test_read_fcd_sorts_by_time_stably_and_drops_rows_without_a_vehicle(tmp_path):
    """Rows out of time order are put in order, keeping the file's order within a time
    step (a sorted file is taken as it is); a row without a vehicle id (SUMO's empty last
    time step) is dropped; the index runs 0..n−1 either way. The frames are written by
    hand: the expected order is read off the rows."""
    from roadload.sim.fcd import read_fcd

    head = "timestep_time,vehicle_id,vehicle_type,vehicle_speed,vehicle_acceleration,vehicle_lane,vehicle_pos\n"
    rows = ["1.0,b,ev,2.0,0.1,AB_0,5.0", "0.0,a,ev,1.0,0.0,AB_0,1.0", "1.0,a,ev,1.5,0.5,AB_0,2.5",
            "0.0,b,ev,1.8,0.0,AB_0,3.0", "2.0,,,,,,"]
    shuffled = tmp_path / "shuffled.csv"
    shuffled.write_text(head + "\n".join(rows) + "\n")
    df = read_fcd(shuffled)
    assert list(df.index) == [0, 1, 2, 3]
    assert list(zip(df["time_s"], df["vehicle_id"])) == [(0.0, "a"), (0.0, "b"), (1.0, "b"),
                                                         (1.0, "a")]
    assert list(df["pos_m"]) == [1.0, 3.0, 5.0, 2.5]
    assert df.attrs["end_time_s"] == 2.0
    in_order = tmp_path / "sorted.csv"
    in_order.write_text(head + "\n".join([rows[1], rows[3], rows[0], rows[2]]) + "\n")
    pd.testing.assert_frame_equal(read_fcd(in_order), df)


def _assert_same_columns(a, b):
    """The same rows: numbers and vehicle codes equal, the vTypes and lanes the same
    values (their codes may number them in another order)."""
    from dataclasses import fields

    for f in fields(a):
        x, y = getattr(a, f.name), getattr(b, f.name)
        if f.name in ("vtype_code", "lane_code", "vtype_names", "lane_names"):
            continue
        if isinstance(x, np.ndarray):
            assert x.dtype == y.dtype and x.tolist() == y.tolist(), f.name
        else:
            assert x == y, f.name
    for c in ("vtype", "lane"):
        x = getattr(a, f"{c}_names")[getattr(a, f"{c}_code")]
        y = getattr(b, f"{c}_names")[getattr(b, f"{c}_code")]
        assert x.tolist() == y.tolist(), c


def test_parquet_read_without_pandas_gives_read_fcds_rows(scenario):
    """SUMO's Parquet FCD read into arrays directly (dictionary indices renumbered in
    the order of first appearance) is :func:`read_fcd`'s frame, column by column."""
    from roadload.sim.fcd import FcdColumns, _parquet_columns, _read_parquet, read_fcd_columns

    d, _ = scenario
    direct = _parquet_columns(_read_parquet(d / "plain.parquet"))
    assert direct is not None  # the file as SUMO writes it takes the direct path
    _assert_same_columns(direct, FcdColumns.from_frame(read_fcd(d / "plain.parquet")))
    _assert_same_columns(read_fcd_columns(d / "plain.parquet"), direct)
    lean = read_fcd_columns(d / "plain.parquet", skip=["angle_deg", "slope_deg"])
    assert direct.angle_deg is not None and direct.slope_deg is not None
    assert lean.angle_deg is None and lean.slope_deg is None
    assert lean.speed_mps.tolist() == direct.speed_mps.tolist()


def test_parquet_tables_off_the_direct_path_are_read_as_read_fcd_reads_them(tmp_path):
    """Hand-made tables: a row without a vehicle (SUMO's empty last step, dropped on both
    paths), integer times, a text column stored without a dictionary (read as one), rows
    out of time order (read by read_fcd, which sorts them), a row without a speed
    (read_fcd's message)."""
    import pyarrow as pa
    import pyarrow.parquet as pq

    from roadload.sim.fcd import FcdColumns, _parquet_columns, _read_parquet, read_fcd_columns

    def table(times, ids, speeds):
        n = len(times)
        return pa.table({
            "timestep_time": pa.array(times), "vehicle_id": pa.array(ids).dictionary_encode(),
            "vehicle_type": pa.array(["ev" if i else None for i in ids]).dictionary_encode(),
            "vehicle_speed": pa.array(speeds, pa.float32()),
            "vehicle_acceleration": pa.array([0.5] * n, pa.float32()),
            "vehicle_lane": pa.array(["AB_0" if i else None for i in ids]).dictionary_encode(),
            "vehicle_pos": pa.array([float(k) for k in range(n)], pa.float32())})

    cases = {
        "empty-last-step": table([0.0, 0.0, 1.0, 1.0, 2.0], ["b", "a", "a", "b", None],
                                 [1.0, 2.0, 3.0, 4.0, None]),
        "integer-times": table([0, 0, 1], ["a", "b", "a"], [1.0, 2.0, 3.0]),
        "out-of-order": table([1.0, 0.0, 1.0, 0.0], ["a", "a", "b", "b"], [1.0, 2.0, 3.0, 4.0]),
    }
    plain = table([0.0, 1.0], ["a", "a"], [1.0, 2.0])
    cases["plain-text"] = plain.set_column(1, "vehicle_id", pa.array(["a", "a"]))
    for name, tab in cases.items():
        path = tmp_path / f"{name}.parquet"
        pq.write_table(tab, path)
        ours = read_fcd_columns(path)
        _assert_same_columns(ours, FcdColumns.from_frame(read_fcd(path)))
        direct = _parquet_columns(_read_parquet(path))
        assert (direct is None) == (name == "out-of-order"), name
    assert read_fcd_columns(tmp_path / "empty-last-step.parquet").end_time_s == 2.0
    assert read_fcd_columns(tmp_path / "empty-last-step.parquet").vehicle_names.tolist() == \
        ["b", "a"]
    pq.write_table(table([0.0, 1.0], ["a", "a"], [1.0, None]), tmp_path / "hole.parquet")
    with pytest.raises(UserError, match="without a number for 'speed_mps'"):
        read_fcd_columns(tmp_path / "hole.parquet")


def test_roadload_fcd_on_parquet_imports_no_pandas(scenario, tmp_path):
    """The Parquet path of ``roadload fcd`` (reading, replay, reports) runs without
    pandas, whose import costs a quarter of the command on a city (issue 14)."""
    d, _ = scenario
    code = textwrap.dedent(f"""
        import sys
        from roadload.cli.main import main
        rc = main(["-q", "fcd", {str(d / "plain.parquet")!r}, "--net",
                   {str(d / "hill.net.xml")!r}, "--routes", {str(d / "hill.rou.xml")!r},
                   "--out", {str(tmp_path / "out")!r}])
        print(rc, "pandas" in sys.modules)
    """)
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    assert out.stdout.split()[-2:] == ["0", "False"]
    assert (tmp_path / "out" / "vehicles.csv").is_file()


def test_a_corrupt_parquet_fcd_is_one_line(scenario, tmp_path):
    """pyarrow's message on a damaged page header runs over two lines and quotes the
    file's byte (issue 27); the command prints one line."""
    d, _ = scenario
    data = bytearray((d / "plain.parquet").read_bytes())
    data[4] = 0x0F                       # the first page header, right after "PAR1"
    bad = tmp_path / "bad.parquet"
    bad.write_bytes(bytes(data))
    r = cli("-q", "fcd", bad, "--net", d / "hill.net.xml", "--routes", d / "hill.rou.xml",
            "--out", tmp_path / "out")
    assert r.returncode == 2
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1, r.stderr
    assert lines[0].startswith(f"roadload: error: {bad}: cannot read the FCD file: ")
    assert "Deserializing page header failed" in lines[0] and "\x0f" not in lines[0]
    assert not (tmp_path / "out").exists()
