"""The command line as SUMO users know it (issue 27): SUMO's options after ``--`` and
the global flags anywhere (SIGINT in a background job: tests/test_run_cli.py).

Every test here runs ``roadload`` in a fresh process, as a user does.
"""

from __future__ import annotations

import json
import xml.etree.ElementTree as ET

import pytest

from sumo_builders import HILLTOWN_TEST, cli, hill_scenario

pytestmark = pytest.mark.sumo


def one_line_error(r, *fragments):
    assert r.returncode == 2, (r.stdout, r.stderr)
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1, r.stderr
    assert lines[0].startswith("roadload: error: ")
    for f in fragments:
        assert f in lines[0], lines[0]


# ------------------------------------------------------------------ SUMO's options after --
def test_run_passes_sumo_options_through(tmp_path):
    cfg = hill_scenario(tmp_path, n_cars=3)
    info = tmp_path / "tripinfo.xml"
    r = cli("-q", "run", cfg, "--out", tmp_path / "out", "--no-figures", "--json",
            "--", "--time-to-teleport", "100", "--seed", "3", "--tripinfo-output", info)
    assert r.returncode == 0, r.stderr
    assert json.loads(r.stdout)["vehicles"] == 3
    # SUMO wrote the output it was asked for: the option reached it
    trips = ET.parse(info).getroot().findall("tripinfo")
    assert sorted(t.get("id") for t in trips) == ["car0", "ev0", "ev1", "ev2"]


def test_run_a_bad_sumo_option_is_sumo_s_message_on_one_line(tmp_path):
    cfg = hill_scenario(tmp_path, n_cars=1)
    out = tmp_path / "out"
    r = cli("-q", "run", cfg, "--out", out, "--", "--time-to-teleprot", "100")
    one_line_error(r, "time-to-teleprot")
    assert not out.exists()
    # roadload's own --seed/--end and the same option after --: which one? refused
    r = cli("-q", "run", cfg, "--out", out, "--seed", "7", "--", "--seed", "3")
    one_line_error(r, "--seed", "given twice")
    assert not out.exists()
    r = cli("-q", "run", cfg, "--out", out, "--end", "50", "--", "--end", "60")
    one_line_error(r, "--end", "given twice")
    assert not out.exists()
    # a value SUMO reads only when it loads: its message when the simulation starts
    r = cli("-q", "run", cfg, "--out", out, "--", "--time-to-teleport", "soon")
    one_line_error(r, "SUMO", "soon")
    assert not out.exists()


def test_compare_and_sweep_check_sumo_options_before_any_run(tmp_path):
    out = tmp_path / "cmp"
    r = cli("-q", "compare", HILLTOWN_TEST, "--replications", "1", "--out", out,
            "--", "--no-such-option", "1")
    one_line_error(r, "no-such-option")
    assert not out.exists()
    spec = tmp_path / "s.toml"
    spec.write_text(f'scenario = "{HILLTOWN_TEST}"\nend = 20\n')
    r = cli("-q", "sweep", spec, "--out", tmp_path / "sw", "--", "--no-such-option", "1")
    one_line_error(r, "no-such-option")
    assert not (tmp_path / "sw").exists()
    # the seed of compare's replications is its own --seed
    r = cli("-q", "compare", HILLTOWN_TEST, "--out", out, "--", "--seed", "3")
    one_line_error(r, "--seed", "roadload compare")


def test_a_command_without_sumo_refuses_sumo_options(tmp_path):
    r = cli("cycle", "--", "--seed", "3")
    one_line_error(r, "roadload cycle", "SUMO options")


def test_sweep_passes_sumo_options_to_every_run(tmp_path):
    cfg = hill_scenario(tmp_path, n_cars=2)
    spec = tmp_path / "s.toml"
    spec.write_text(f'scenario = "{cfg}"\nseeds = [1, 2]\n')
    out = tmp_path / "sw"
    # --scale 0: SUMO loads no vehicle at all
    r = cli("-q", "sweep", spec, "--out", out, "--no-figures", "--json", "--", "--scale", "0")
    assert r.returncode == 0, r.stderr
    import pandas as pd

    runs = pd.read_csv(out / "runs.csv")
    assert (runs["status"] == "ok").all() and (runs["vehicles"] == 0).all()
    # the same sweep without the option is another sweep: its runs are not the stored ones
    r = cli("-q", "sweep", spec, "--out", out, "--no-figures", "--json")
    assert r.returncode == 0, r.stderr
    assert json.loads(r.stdout)["stored_before"] == 0
    assert (pd.read_csv(out / "runs.csv")["vehicles"] == 2).all()


# ------------------------------------------------------------------ global flags
def test_global_flags_work_after_the_sub_command(tmp_path):
    cfg = hill_scenario(tmp_path, n_cars=1)
    quiet = cli("run", cfg, "-q", "--out", tmp_path / "a", "--no-figures")
    assert quiet.returncode == 0, quiet.stderr
    assert quiet.stderr == ""
    loud = cli("run", cfg, "--out", tmp_path / "b", "--no-figures", "--verbose")
    assert loud.returncode == 0, loud.stderr
    assert "DEBUG" in loud.stderr
    # before the sub-command as before
    before = cli("-q", "run", cfg, "--out", tmp_path / "c", "--no-figures")
    assert before.returncode == 0 and before.stderr == ""
    version = cli("run", "--version")
    assert version.returncode == 0 and version.stdout.startswith("sumo-roadload ")


@pytest.mark.parametrize("command", ["run", "compare", "sweep"])
def test_the_help_tells_of_sumo_s_options_and_of_sigint(command):
    r = cli(command, "--help")
    assert r.returncode == 0
    text = " ".join(r.stdout.split())
    assert "Options after -- are SUMO's" in text
    assert "started with SIGINT ignored" in text and "kill -INT" in text
