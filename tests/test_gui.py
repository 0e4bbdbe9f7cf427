"""``roadload run --gui``: the run in sumo-gui under Xvfb, checked through SUMO's own
screenshots (a gui settings file's ``<snapshot>``; traci's ``gui.screenshot`` is known
to hang sumo-gui at full speed, SUMO issue #10874).

The same run without ``--gui`` (over traci, as ``--gui`` runs) and with it gives
byte-identical reports; the vehicles'
screenshot is not blank and each strongly coloured vehicle is drawn, where SUMO says it
is, in the colour the scale gives its battery power (and not in the colour of the
opposite power); the value behind the colour is the traced battery power of that step;
the edges' screenshot carries the ends of the energy scale. Xvfb comes from Debian
(``.ci/run``); without it (and without a display) the tests skip, saying why.
"""

from __future__ import annotations

import csv
import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from roadload.sim import gui

PIL = pytest.importorskip("PIL.Image", reason="Pillow (matplotlib's dependency) reads the PNGs")

pytestmark = pytest.mark.sumo

END_S = "300"
REPORTS = ("vehicles.csv", "edges.csv", "routes.csv", "edgedata.xml")


@pytest.fixture(scope="module")
def display():
    """An X display: the session's own, else a private Xvfb (stopped at the end)."""
    if os.environ.get("DISPLAY"):
        yield os.environ["DISPLAY"]
        return
    xvfb = shutil.which("Xvfb")
    if xvfb is None:
        pytest.skip("no display and no Xvfb (Debian's xvfb package; .ci/run installs it)")
    read, write = os.pipe()
    proc = subprocess.Popen([xvfb, "-displayfd", str(write), "-screen", "0", "1600x1000x24",
                             "-nolisten", "tcp"], pass_fds=(write,),
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    os.close(write)
    with os.fdopen(read) as f:
        number = f.readline().strip()
    if not number:
        proc.kill()
        pytest.skip("Xvfb did not start")
    yield f":{number}"
    proc.terminate()
    proc.wait(timeout=10)


def _roadload(args, env=None, timeout=900):  # (a --gui run takes 15-90 s on a busy host)
    return subprocess.run([sys.executable, "-m", "roadload.cli.main", "-q", *args],
                          capture_output=True, text=True, env=env, timeout=timeout)


@pytest.fixture(scope="module")
def runs(display, tmp_path_factory):
    base = tmp_path_factory.mktemp("gui")
    first = _roadload(["run", "hilltown", "--end", END_S, "--no-figures", "--out", str(base / "first")])
    assert first.returncode == 0, first.stderr
    with open(base / "first" / "vehicles.csv", newline="") as f:
        running = [r["vehicle_id"] for r in csv.DictReader(f)
                   if r["status"] == "running" and float(r["depart_s"]) < 250]
    traced = running[0]
    # the run without --gui as a user runs it (libsumo), with the same vehicle traced
    plain = _roadload(["run", "hilltown", "--end", END_S, "--out", str(base / "plain"),
                       "--trace", traced])
    assert plain.returncode == 0, plain.stderr
    env = dict(os.environ, DISPLAY=display)
    shots = base / "shots"
    with_gui = _roadload(["run", "hilltown", "--end", END_S, "--out", str(base / "gui"),
                          "--gui-screenshots", str(shots), "--trace", traced], env=env)
    assert with_gui.returncode == 0, with_gui.stderr
    return base, shots, traced


def _image(path: Path) -> np.ndarray:
    return np.asarray(PIL.open(path).convert("RGB")).astype(int)


def test_the_reports_are_those_of_the_run_without_gui(runs):
    base, _, _ = runs
    for name in REPORTS:
        assert (base / "gui" / name).read_bytes() == (base / "plain" / name).read_bytes(), name


def test_the_vehicles_are_drawn_in_the_colours_of_the_power_scale(runs):
    _, shots, traced = runs
    im = _image(shots / "vehicles.png")
    shot = json.loads((shots / "vehicles.png.json").read_text())
    # not blank: many colours, and far from one colour everywhere
    assert len(np.unique(im.reshape(-1, 3), axis=0)) > 50
    assert im.std() > 20
    h, w = im.shape[:2]
    x0, y0, x1, y1 = shot["view_boundary_m"]

    def drawn_near(x, y, colour, r=10):
        cx, cy = (x - x0) / (x1 - x0) * w, (y1 - y) / (y1 - y0) * h
        patch = im[max(0, int(cy) - r):int(cy) + r + 1, max(0, int(cx) - r):int(cx) + r + 1]
        patch = patch.reshape(-1, 3)
        return patch.size > 0 and np.sqrt(((patch - colour) ** 2).sum(1)).min() < 12

    strong = [v for v in shot["vehicles"] if abs(v["value"]) >= 10]  # beyond ±10 kW
    assert len(strong) >= 5
    right = wrong = 0
    for v in strong:
        # SUMO draws the vehicle behind its front (the position) at the step drawn
        ends = ((v["x_m"], v["y_m"]), (v["x_after_m"], v["y_after_m"]))
        right += any(drawn_near(x, y, np.array(gui.POWER.rgb(v["value"]))) for x, y in ends)
        wrong += any(drawn_near(x, y, np.array(gui.POWER.rgb(-v["value"]))) for x, y in ends)
    assert right >= 0.8 * len(strong)
    assert wrong <= 0.2 * len(strong)
    # the colour's value is the model's battery power of that step (the trace)
    import pandas as pd

    tr = pd.read_parquet(runs[0] / "gui" / "traces.parquet")
    row = tr[(tr["vehicle_id"] == traced) & (np.isclose(tr["time_s"], shot["time_s"]))]
    mine = [v for v in shot["vehicles"] if v["vehicle_id"] == traced]
    assert len(row) == 1 and len(mine) == 1
    assert mine[0]["model_value"] == pytest.approx(row["battery_w"].iloc[0] / 1000.0,
                                                   rel=1e-9, abs=1e-9)
    # and what sumo-gui was given to draw is within the scale's resolution of the model
    for v in shot["vehicles"]:
        assert abs(v["value"] - v["model_value"]) <= gui.POWER.resolution


def test_the_edges_are_drawn_by_their_energy_with_sumos_edgedata_colouring(runs):
    base, shots, _ = runs
    im = _image(shots / "edges.png")
    assert len(np.unique(im.reshape(-1, 3), axis=0)) > 50
    with open(base / "gui" / "edges.csv", newline="") as f:
        wpk = [float(r["wh_per_km"]) for r in csv.DictReader(f) if r["wh_per_km"]]
    entries = gui.edge_entries({"wh_per_km": wpk})
    flat = im.reshape(-1, 3)
    for _, colour in (entries[0], entries[-1]):  # both ends of the scale are on the map
        close = np.sqrt(((flat - np.array(colour)) ** 2).sum(1)) < 12
        assert close.sum() > 30, colour


def test_gui_without_a_display_is_one_line(tmp_path):
    env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY")}
    res = _roadload(["run", "hilltown", "--end", "10", "--gui", "--out", str(tmp_path / "o")],
                    env=env)
    assert res.returncode == 2
    assert res.stderr.strip().count("\n") == 0 and "DISPLAY is not set" in res.stderr
    assert not (tmp_path / "o").exists()


def test_the_scale_interpolates_between_its_entries():
    # hand-worked: half-way between 0 kW (210,210,210) and 10 kW (254,224,144)
    assert gui.POWER.rgb(5.0) == (232, 217, 177)
    assert gui.POWER.rgb(-1000.0) == (49, 54, 149) and gui.POWER.rgb(1000.0) == (165, 0, 38)


def test_a_snapshot_counts_once_complete_and_of_a_laid_out_view(tmp_path):
    # the end view is closed at the first snapshot that is a whole PNG of a window with
    # its size (sumo-gui can save a 1×1 black image before its window is laid out)
    from roadload.sim import adapter

    PIL.new("RGB", (1, 1)).save(tmp_path / "tiny.png")
    PIL.new("RGB", (640, 400), (10, 20, 30)).save(tmp_path / "view.png")
    whole = (tmp_path / "view.png").read_bytes()
    (tmp_path / "part.png").write_bytes(whole[: len(whole) // 2])
    assert adapter._png_drawn(tmp_path / "view.png") is True
    assert adapter._png_drawn(tmp_path / "tiny.png") is False
    assert adapter._png_drawn(tmp_path / "part.png") is None
    assert adapter._png_drawn(tmp_path / "none.png") is None
