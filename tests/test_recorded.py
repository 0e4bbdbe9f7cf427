"""Recorded reports: the same inputs give the same reports, byte for byte.

A regression guard required by issue 14 (speed of the whole command): start-up and
reading changes must not change a result. The reports in ``tests/data/recorded/`` were
written by commit cfc15ae (see its README, which also gives the commands); these tests
run the same commands and compare every file byte for byte, except for the fields
named in :data:`VOLATILE` (wall time, and paths that depend on the test's directory)
and the bytes of ``traces.parquet``, whose table is compared exactly instead (schema
and every value; the bytes hold the Parquet writer's metadata).
"""

from __future__ import annotations

import json
import subprocess
from pathlib import Path

import pyarrow.parquet as pq
import pytest

from roadload import scenarios
from roadload.io.sumo_tools import binary
from sumo_builders import cli

pytestmark = pytest.mark.sumo

RECORDED = Path(__file__).parent / "data" / "recorded"
#: summary.json fields that differ between runs of the same inputs.
VOLATILE = ("wall_s", "config", "net_file", "fcd_file")
#: Report files added since the recording (no result in them changed): ``index.html``
#: of ``roadload run``, the map (issue 28; tests/test_webmap.py checks it). They are left
#: out of the comparison and out of summary.json's list of files.
ADDED = ("index.html",)


def _compare(out: Path, ref: Path) -> None:
    assert sorted(p.name for p in out.iterdir() if p.name not in ADDED) == sorted(
        p.name for p in ref.iterdir()), out
    for f in sorted(ref.iterdir()):
        got = out / f.name
        if f.name == "summary.json":
            a, b = json.loads(got.read_text()), json.loads(f.read_text())
            for k in VOLATILE:
                a.pop(k, None)
                b.pop(k, None)
            a["files"] = [n for n in a["files"] if n not in ADDED]
            assert a == b
            # and the rest of the file as written, byte for byte
            strip = lambda t: "\n".join(l for l in t.splitlines()  # noqa: E731
                                        if not any(l.strip().startswith(f'"{k}"')
                                                   for k in VOLATILE)
                                        and l.strip().rstrip(",") not in
                                        [f'"{n}"' for n in ADDED])
            assert strip(got.read_text()) == strip(f.read_text())
        elif f.suffix == ".parquet":
            ta, tb = pq.read_table(got), pq.read_table(f)
            assert ta.schema.equals(tb.schema, check_metadata=False)
            assert ta.equals(tb), f.name
        else:
            assert got.read_bytes() == f.read_bytes(), f.name


def test_run_reports_are_as_recorded(tmp_path):
    out = tmp_path / "run_hilltown"
    r = cli("-q", "run", "hilltown", "--end", "300", "--out", out,
            "--trace", "bg_medium_0,bg_medium_5", "--no-figures")
    assert r.returncode == 0, r.stderr
    _compare(out, RECORDED / "run_hilltown")


def test_fcd_reports_are_as_recorded(tmp_path):
    h = Path(scenarios.__file__).parent / "hilltown"
    fcd = tmp_path / "fcd.parquet"
    subprocess.run([binary("sumo"), "-c", str(h / "hilltown.sumocfg"), "--end", "200",
                    "--fcd-output", str(fcd), "--fcd-output.acceleration",
                    "--no-step-log", "true"], check=True, capture_output=True)
    out = tmp_path / "fcd_hilltown"
    r = cli("-q", "fcd", fcd, "--net", h / "hilltown.net.xml", "--vtypes",
            h / "vtypes.add.xml", "--routes", h / "background_medium.rou.xml",
            "--out", out, "--trace", "bg_medium_3")
    assert r.returncode == 0, r.stderr
    _compare(out, RECORDED / "fcd_hilltown")
