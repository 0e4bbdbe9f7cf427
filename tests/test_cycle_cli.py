"""`roadload cycle` / `roadload range` and the cycle CSV reader: outputs, and one clear
error naming file and line for each kind of bad input, with nothing written."""

import json
import math

import numpy as np
import pandas as pd
import pytest
from numpy.testing import assert_allclose

from roadload.cli import main as cli
from roadload.io.cycles import load_cycle, read_cycle_csv
from roadload.cycles.model import constant_speed_range, run_cycle
from roadload.errors import UserError
from roadload.physics.constants import SUMO_COMPAT
from roadload.io.vtypes import resolve_vehicle


def write(tmp_path, text, name="trip.csv"):
    p = tmp_path / name
    p.write_text(text)
    return p


def run_cli(args, capsys):
    rc = cli.main(args)
    out, err = capsys.readouterr()
    return rc, out, err


# ------------------------------------------------------------------- CSV reader


def test_reads_kmh_with_grade_percent(tmp_path):
    p = write(tmp_path, "# my trip\ntime_s,speed_kmh,grade_percent,note\n0,0,0,a\n1,36,5,b\n2,72,5,c\n")
    c = read_cycle_csv(p)
    assert c.name == "trip" and c.source == "my trip"
    assert_allclose(c.speed_mps, [0, 10, 20])
    assert_allclose(c.grade_rad, np.arctan([0, 0.05, 0.05]))


def test_reads_mps_with_elevation(tmp_path):
    # 10 m/s for 2 s covers 10 m then 20 m... rising 1 m and 2 m: sin θ = 0.1 both steps
    p = write(tmp_path, "time_s,speed_mps,elevation_m\n0,0,0\n1,10,0.5\n2,10,1.5\n")
    c = read_cycle_csv(p)
    assert_allclose(np.sin(c.grade_rad[1:]), [0.1, 0.1])


@pytest.mark.parametrize("text,line,pattern", [
    ("time_s,speed_kmh\n0,0\n1,abc\n2,0\n", 3, "column speed_kmh: 'abc' is not a number"),
    ("time_s,speed_kmh\n0,0\n1,5\n1,0\n", 4, "time_s 1 does not increase"),
    ("time_s,speed_kmh\n0,0\n1,-5\n2,0\n", 3, "negative speed"),
    ("time,speed_kmh\n0,0\n1,5\n", 1, "missing column time_s"),
    ("time_s,velocity\n0,0\n1,5\n", 1, "missing speed column"),
    ("time_s,speed_kmh\n0,0\n1,\n", 3, "missing value"),
    ("time_s,speed_kmh\n0,0\n1,nan\n", 3, "not a finite number"),
    ("time_s,speed_mps,elevation_m\n0,0,0\n1,0,3\n", 3, "elevation_m changes"),
])
def test_bad_file_names_file_and_line(tmp_path, text, line, pattern):
    p = write(tmp_path, text)
    with pytest.raises(UserError) as exc:
        read_cycle_csv(p)
    msg = str(exc.value)
    assert msg.startswith(f"{p}: line {line}: "), msg
    assert pattern in msg
    assert "\n" not in msg


def test_cli_bad_file_one_line_exit_2_nothing_written(tmp_path, capsys):
    p = write(tmp_path, "time_s,speed_kmh\n0,0\n1,abc\n")
    out_dir = tmp_path / "out"
    rc, out, err = run_cli(["cycle", "UDDS", str(p), "--out", str(out_dir)], capsys)
    assert rc == 2
    errors = [ln for ln in err.splitlines() if "error" in ln]
    assert len(errors) == 1 and f"{p}: line 3" in errors[0]
    assert "Traceback" not in err
    assert not out_dir.exists()
    assert list(tmp_path.iterdir()) == [p]     # no temporary folder left behind


def test_unknown_cycle_name(capsys):
    rc, _, err = run_cli(["cycle", "NOPE"], capsys)
    assert rc == 2 and "unknown cycle 'NOPE'" in err


def test_names_are_case_insensitive_with_aliases():
    assert load_cycle("wltc").name == "WLTC3B"
    assert load_cycle("udds").duration_s == 1369


# ---------------------------------------------------------------- roadload cycle


def test_cycle_table_and_json(capsys):
    rc, out, _ = run_cli(["cycle", "UDDS", "CBD", "--vehicle", "chapter-ev"], capsys)
    assert rc == 0
    assert "UDDS" in out and "CBD" in out and "[Wh/km]" in out
    rc, out, _ = run_cli(["cycle", "UDDS", "--vehicle", "chapter-ev", "--json"], capsys)
    doc = json.loads(out)
    s = doc["cycles"][0]
    ref = run_cycle(load_cycle("UDDS"), resolve_vehicle("chapter-ev")).summary()
    for key in ("duration_s", "distance_m", "battery_wh", "battery_wh_per_km", "rolling_wh",
                "grade_wh", "aero_wh", "inertia_wh", "traction_wh", "regenerated_wh",
                "auxiliary_wh", "peak_wheel_force_n", "peak_wheel_power_w"):
        assert s[key] == pytest.approx(ref[key]), key


@pytest.mark.parametrize("fmt", ["csv", "parquet"])
def test_cycle_out_writes_timeseries_and_figures(tmp_path, capsys, fmt):
    out_dir = tmp_path / "res"
    rc, _, _ = run_cli(["cycle", "UDDS", "MIDC", "--vehicle", "chapter-ev", "--out", str(out_dir),
                        "--format", fmt, "--grade-deg", "1"], capsys)
    assert rc == 0
    names = sorted(p.name for p in out_dir.iterdir())
    assert {f"UDDS_1deg.{fmt}", f"MIDC_1deg.{fmt}"} <= set(names)
    assert {"fig_4_18_force.png", "fig_4_19_power.png", "summary.json"} <= set(names)
    ts_files = [p for p in out_dir.iterdir() if p.suffix == f".{fmt}"]
    assert len(ts_files) == 2
    df = pd.read_csv(ts_files[0]) if fmt == "csv" else pd.read_parquet(ts_files[0])
    for col in ("time_s", "speed_mps", "accel_mps2", "roll_force_n", "grade_force_n",
                "aero_force_n", "inertia_force_n", "front_left_normal_n", "rear_right_normal_n",
                "wheel_power_w", "soc"):
        assert col in df.columns
    # the normal forces add up to m·g·cos θ on a straight road (no curvature)
    m = resolve_vehicle("chapter-ev").mass_kg
    total = df[["front_left_normal_n", "front_right_normal_n", "rear_left_normal_n",
                "rear_right_normal_n"]].sum(axis=1)
    assert_allclose(total, m * 9.80665 * math.cos(math.radians(1.0)), rtol=1e-5)
    for png in ("fig_4_18_force.png", "fig_4_19_power.png"):
        assert (out_dir / png).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_grade_deg_on_cycle_with_own_grade_is_refused(tmp_path, capsys):
    p = write(tmp_path, "time_s,speed_kmh,grade_deg\n0,0,0\n1,10,1\n2,0,1\n")
    rc, _, err = run_cli(["cycle", str(p), "--grade-deg", "2"], capsys)
    assert rc == 2 and "own grade" in err


def test_unknown_vehicle(capsys):
    rc, _, err = run_cli(["cycle", "UDDS", "--vehicle", "no-such-preset"], capsys)
    assert rc == 2 and "no-such-preset" in err


# ---------------------------------------------------------------- roadload range


def test_range_against_grade_json_and_png(tmp_path, capsys):
    out_dir = tmp_path / "rng"
    rc, out, _ = run_cli(["range", "--vehicle", "chapter-ev", "--speed-kmh", "40",
                          "--grade-deg", "0:3:0.25", "--json", "--out", str(out_dir)], capsys)
    assert rc == 0
    doc = json.loads(out)
    cs = doc["constant_speed"][0]
    assert_allclose(cs["grade_deg"], np.arange(0, 3.0001, 0.25))
    veh = resolve_vehicle("chapter-ev")
    ref = constant_speed_range(veh, 40 / 3.6, np.deg2rad(cs["grade_deg"]))
    assert_allclose(cs["range_km"], ref.range_km, rtol=1e-12)
    assert np.all(np.diff(cs["range_km"]) < 0)     # range falls with grade
    assert (out_dir / "fig_4_12_range.png").read_bytes()[:4] == b"\x89PNG"
    assert len(pd.read_csv(out_dir / "range.csv")) == 13


def test_range_per_cycle_table(capsys):
    rc, out, _ = run_cli(["range", "--vehicle", "chapter-ev", "--cycle", "UDDS"], capsys)
    assert rc == 0 and "UDDS" in out and "range[km]" in out


@pytest.mark.parametrize("args,pattern", [
    (["range"], "give --speed-kmh"),
    (["range", "--speed-kmh", "0"], "must lie in"),
    (["range", "--speed-kmh", "40", "--grade-deg", "3:0:1"], "START:STOP:STEP"),
    (["range", "--speed-kmh", "fast"], "expected a number"),
])
def test_range_bad_arguments(capsys, args, pattern):
    rc, _, err = run_cli(args, capsys)
    assert rc == 2 and pattern in err


# ------------------------------------------- --sumo-compat: one name in every command


def test_cycle_sumo_compat_runs_sumos_rules(capsys):
    rc, out, err = run_cli(["cycle", "UDDS", "--vehicle", "chapter-ev", "--sumo-compat", "--json"],
                           capsys)
    assert rc == 0 and "deprecated" not in err
    s = json.loads(out)["cycles"][0]
    veh = resolve_vehicle("chapter-ev")
    compat = run_cycle(load_cycle("UDDS"), veh, SUMO_COMPAT).summary()
    default = run_cycle(load_cycle("UDDS"), veh).summary()
    assert s["battery_wh"] == pytest.approx(compat["battery_wh"], rel=1e-12)
    # the rules differ enough to tell (g, the integration rule, P_aux after the efficiency)
    assert abs(compat["battery_wh"] - default["battery_wh"]) > 1e-3 * default["battery_wh"]


def test_sumo_rules_is_a_deprecated_name_of_sumo_compat(capsys):
    args = ["cycle", "UDDS", "--vehicle", "chapter-ev", "--json"]
    rc, compat, err = run_cli(args + ["--sumo-compat"], capsys)
    assert rc == 0 and err == ""
    rc, old, err = run_cli(args + ["--sumo-rules"], capsys)
    assert rc == 0 and old == compat
    assert err.splitlines() == ["roadload: WARNING: --sumo-rules is deprecated, use --sumo-compat "
                                "(the same)"]
    # range takes both names too (the options are shared)
    rc, out, err = run_cli(["range", "--speed-kmh", "40", "--grade-deg", "2", "--json",
                            "--sumo-rules"], capsys)
    assert rc == 0 and "deprecated" in err
    assert json.loads(out)["settings"]["rule"] == SUMO_COMPAT.rule == "sumo"


def test_help_names_sumo_compat_only(capsys):
    for command in ("cycle", "range", "run", "fcd"):
        with pytest.raises(SystemExit):
            cli.main([command, "--help"])
        out, _ = capsys.readouterr()
        assert "--sumo-compat" in out and "--sumo-rules" not in out, command


def test_range_sumo_compat(capsys):
    rc, out, _ = run_cli(["range", "--vehicle", "chapter-ev", "--speed-kmh", "40", "--grade-deg",
                          "0:2:1", "--json", "--sumo-compat"], capsys)
    assert rc == 0
    cs = json.loads(out)["constant_speed"][0]
    ref = constant_speed_range(resolve_vehicle("chapter-ev"), 40 / 3.6, np.deg2rad([0, 1, 2]),
                               SUMO_COMPAT)
    assert_allclose(cs["range_km"], ref.range_km, rtol=1e-12)
