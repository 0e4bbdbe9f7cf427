"""``roadload run --gui``: the run in sumo-gui, the model in the loop, then the edges.

The same simulation as ``roadload run`` (sumo-gui is a process of its own, driven over
traci; the listener reads it value by value, as it reads libsumo), with

- every electric vehicle coloured by its battery power over the last step [kW] (or its
  state of charge [%], ``--gui-color soc``): :class:`VehicleColours`, a listener hook,
  sets the vehicle parameter ``roadload.battery_kw`` (``roadload.soc_pct``) each step,
  and sumo-gui colours by it with its own scheme "by param (numerical)" and shows the
  scale in its vehicle colour legend (:func:`write_run_settings`);
- at the end, a second sumo-gui window with the network coloured by the measured energy
  per km: the run's ``edgedata.xml`` loaded with ``--edgedata-files``, coloured by
  SUMO's "by edgeData (numerical, streetwise)" on ``wh_per_km``, with its legend
  (:func:`write_edge_settings`), so that the window shows what ``edges.csv`` holds.

Nothing the model counts depends on the colouring (a vehicle parameter changes no
motion) and the reads are libsumo's, getter by getter with the same lane tracking
(``read_mode="getters"``): the reports are byte for byte those of the same run without
``--gui`` (``tests/test_gui.py``).

sumo-gui's settings select colour schemes by their place in its list; the places below
are those of SUMO 1.28 (read back from the legend's title in sumo-gui 1.28's
screenshots, which ``tests/test_gui.py`` checks by the colours drawn).
"""

from __future__ import annotations

import json
import logging
import math
import shutil
from dataclasses import dataclass
from pathlib import Path
from xml.sax.saxutils import quoteattr

import numpy as np

from roadload.errors import UserError
from roadload.sim import adapter

log = logging.getLogger(__name__)

#: sumo-gui 1.28's vehicle colour scheme "by param (numerical)" (``vehicleMode``).
VEHICLE_MODE_BY_PARAM = 34
#: sumo-gui 1.28's lane colour scheme "by edgeData (numerical, streetwise)" (``laneEdgeMode``).
LANE_MODE_BY_EDGEDATA = 33


@dataclass(frozen=True)
class Scale:
    """A colour scale for sumo-gui: (threshold, (r, g, b)) entries, interpolated."""

    param: str       #: the vehicle parameter sumo-gui colours by
    title: str
    unit: str
    entries: tuple   #: ((value, (r, g, b)), ...), increasing values
    resolution: float  #: a vehicle's parameter is set again when its value moved by more

    def rgb(self, value: float) -> tuple:
        """The colour sumo-gui draws for ``value`` (linear between the entries, the end
        colours beyond them)."""
        vals = [e[0] for e in self.entries]
        cols = np.array([e[1] for e in self.entries], dtype=float)
        return tuple(int(round(np.interp(value, vals, cols[:, k]))) for k in range(3))


#: Battery power over the step [kW]: recuperation blue, 0 grey, traction yellow to red.
POWER = Scale("roadload.battery_kw", "battery power", "kW", (
    (-40.0, (49, 54, 149)), (-10.0, (116, 173, 209)), (0.0, (210, 210, 210)),
    (10.0, (254, 224, 144)), (30.0, (244, 109, 67)), (60.0, (165, 0, 38))), 0.25)
#: State of charge [%]: red empty, green full.
SOC = Scale("roadload.soc_pct", "state of charge", "%", (
    (0.0, (215, 48, 39)), (20.0, (252, 141, 89)), (50.0, (254, 224, 139)),
    (80.0, (145, 207, 96)), (100.0, (26, 152, 80))), 0.1)
SCALES = {"power": POWER, "soc": SOC}


def _entries(entries) -> str:
    return "".join(f'        <entry color="{r},{g},{b}" threshold="{v:g}"/>\n'
                   for v, (r, g, b) in entries)


def write_run_settings(path: Path, scale: Scale, snapshot=None) -> Path:
    """sumo-gui settings for the run: vehicles coloured by ``scale.param`` with the
    vehicle colour legend, drawn six times their size so that they show on a city;
    ``snapshot`` (file, time [s]): sumo-gui saves its view then."""
    shot = ""
    if snapshot is not None:
        shot = f'  <snapshot file={quoteattr(str(snapshot[0]))} time="{snapshot[1]:.3f}"/>\n'
    path.write_text(
        '<viewsettings>\n  <scheme name="roadload">\n'
        # roads mid grey, so that light and dark vehicle colours both show
        '    <edges laneEdgeMode="0">\n      <colorScheme name="uniform">\n'
        '        <entry color="110,110,110" name="road"/>\n      </colorScheme>\n    </edges>\n'
        f'    <vehicles vehicleMode="{VEHICLE_MODE_BY_PARAM}" vehicleParam={quoteattr(scale.param)} '
        'vehicle_exaggeration="6" vehicle_minSize="1" vehicleQuality="0">\n'
        '      <colorScheme name="by param (numerical)" interpolated="1">\n'
        f"{_entries(scale.entries)}      </colorScheme>\n    </vehicles>\n"
        '    <legend showSizeLegend="1" showColorLegend="0" showVehicleColorLegend="1"/>\n'
        f"  </scheme>\n{shot}</viewsettings>\n", encoding="utf-8")
    return path


def edge_entries(edges: dict) -> tuple:
    """The edge colour scale for ``wh_per_km``: the web map's palette
    (:data:`roadload.io.webmap.ENERGY_PALETTE`) over its range (2nd to 98th percentile,
    the middle colour at zero where the values straddle it)."""
    from roadload.io import webmap

    s = webmap.colour_scale(np.asarray(edges.get("wh_per_km", []), dtype=float).tolist(),
                      webmap.ENERGY_PALETTE, symmetric=False, unit="Wh/km", title="")
    pal = s["palette"]
    half = (len(pal) - 1) // 2
    lo, mid, hi = s["min"], s["mid"], s["max"]
    values = [lo + (mid - lo) * k / half for k in range(half)] + \
             [mid + (hi - mid) * k / half for k in range(half + 1)]
    return tuple((round(v, 3), tuple(int(c[i:i + 2], 16) for i in (1, 3, 5)))
                 for v, c in zip(values, pal))


def write_edge_settings(path: Path, edges: dict, snapshots=()) -> Path:
    """sumo-gui settings for the end view: lanes coloured by the loaded edgeData's
    ``wh_per_km`` (missing data light grey), with the edge colour legend;
    ``snapshots``: (file, time [s]) pairs, sumo-gui saves its view into each file then."""
    shots = "".join(f'  <snapshot file={quoteattr(str(f))} time="{t:.3f}"/>\n'
                    for f, t in snapshots)
    path.write_text(
        '<viewsettings>\n  <scheme name="roadload energy per edge">\n'
        f'    <edges laneEdgeMode="{LANE_MODE_BY_EDGEDATA}" edgeData="wh_per_km" '
        'widthExaggeration="2">\n'
        '      <colorScheme name="by edgeData (numerical, streetwise)" interpolated="1">\n'
        '        <entry color="215,215,215" name="missing data"/>\n'
        f"{_entries(edge_entries(edges))}      </colorScheme>\n    </edges>\n"
        '    <legend showSizeLegend="1" showColorLegend="1" showVehicleColorLegend="0"/>\n'
        f"  </scheme>\n{shots}</viewsettings>\n", encoding="utf-8")
    return path


#: The end view's snapshot is tried at sumo-gui's steps 0, 1, ... (``--delay`` apart), and
#: the first drawn in a window that has its size is kept: sumo-gui can draw its first
#: step before its window is laid out (a 1×1 black image, seen on a loaded host).
SNAPSHOT_TRIES = 60
SNAPSHOT_DELAY_MS = 250


def show_edges(net_file, edgedata: Path, edges: dict, work_dir: Path, *,
               snapshot: Path | None = None, window=(1280, 800)) -> None:
    """The end view: a sumo-gui with the network and the run's edgeData, coloured by
    energy per km (:func:`write_edge_settings`, into ``work_dir``); waits until its
    window is closed. With ``snapshot`` (a PNG), until that view is saved there, then
    closes it."""
    tries = [(Path(work_dir) / f"edges.{k}.png", float(k)) for k in range(SNAPSHOT_TRIES)]
    settings = write_edge_settings(Path(work_dir) / "edges.settings.xml", edges,
                                   tries if snapshot is not None else ())
    args = ["-n", str(net_file), "--edgedata-files", str(edgedata), "--gui-settings-file",
            str(settings), "--window-size", f"{window[0]},{window[1]}", "--no-step-log"]
    if snapshot is None:
        adapter.show_in_gui(args)
        return
    args += ["--start", "--end", str(SNAPSHOT_TRIES), "--delay", str(SNAPSHOT_DELAY_MS)]
    shot = adapter.show_in_gui(args, until_png=[f for f, _ in tries])
    try:
        Path(snapshot).parent.mkdir(parents=True, exist_ok=True)
        shutil.move(shot, snapshot)
    except OSError as exc:
        raise UserError(f"cannot write the edges' screenshot {snapshot}: "
                        f"{exc.strerror or exc}") from None


class VehicleColours:
    """Listener hook: each step, every electric vehicle's battery power over the step
    (from the listener's accumulated battery energy) or state of charge, as the vehicle
    parameter sumo-gui colours by. Vehicles the model does not compute keep sumo-gui's
    "missing data" colour.

    ``screenshot``: (path, time_s) of the snapshot that the settings file
    (:func:`write_run_settings`) asks sumo-gui for: ``<path>.json`` gets, per vehicle,
    the value it was drawn with and its position. sumo-gui draws the snapshot of time
    t as its step from t begins, with the values this hook set after the step to t
    (found so: the colours in the snapshot match these values, and not those of a step
    before); the positions (SUMO's, the vehicle's front) are those drawn and, as
    ``x_after_m``, one step later.
    """

    def __init__(self, scale: Scale, screenshot=None):
        self.scale = scale
        self.screenshot = screenshot
        self._last_j: dict = {}
        self._set: dict = {}  # vehicle -> the value its parameter holds
        self._shot_rows = None
        self._shot_time = None
        self.shot_taken = False

    def values(self, listener, ids):
        """(ids shown, values) of the vehicles in ``ids`` that the model computes."""
        slots = listener.slots_of(ids)
        mine = slots >= 0
        ids = [v for v, m in zip(ids, mine) if m]
        slots = slots[mine]
        t = listener.table
        if self.scale is SOC:
            return ids, 100.0 * t.charge_wh[slots] / t.capacity_wh[slots]
        now = t.battery_j[slots].tolist()
        last = self._last_j
        shown, values = [], []
        for vid, j in zip(ids, now):
            before = last.get(vid)
            if before is not None:
                shown.append(vid)
                values.append((j - before) / listener.dt_s / 1000.0)
        self._last_j = dict(zip(ids, now))
        return shown, np.array(values)

    def __call__(self, listener, time_s: float) -> None:
        conn = listener.conn
        shown, values = self.values(listener, sorted(adapter.vehicle_ids(conn)))
        # a traci call per vehicle and step is most of a --gui run's time: a parameter
        # is set again only when the value moved by more than the scale's resolution
        held, res = self._set, self.scale.resolution
        change = [(v, x) for v, x in zip(shown, np.asarray(values).tolist())
                  if not abs(x - held.get(v, math.inf)) <= res]
        adapter.set_vehicle_parameter(conn, [v for v, _ in change], self.scale.param,
                                      [x for _, x in change])
        held.update(change)
        if len(held) > 2 * len(shown) + 64:  # forget the vehicles gone
            self._set = {v: held[v] for v in shown}
        if self.screenshot is not None and not self.shot_taken:
            self._record(conn, listener.dt_s, time_s, shown, values)

    def _record(self, conn, dt_s, time_s, shown, values) -> None:
        path, at_s = self.screenshot
        if self._shot_rows is None and time_s >= at_s - 1.5 * dt_s:
            # the values in place when sumo-gui draws time at_s (set after the step to it)
            xy = adapter.vehicle_xy(conn, shown)
            self._shot_time = time_s
            # "value": what the parameter holds (what sumo-gui draws); "model_value":
            # the model's value of this step (within the scale's resolution of it)
            self._shot_rows = [{"vehicle_id": v, "value": self._set[v], "model_value": val,
                                "x_m": x, "y_m": y}
                               for v, val, (x, y) in zip(shown, np.asarray(values).tolist(),
                                                         xy.tolist()) if math.isfinite(val)]
        elif self._shot_rows is not None:  # the step sumo-gui drew
            ids = [r["vehicle_id"] for r in self._shot_rows]
            gone = set(ids) - adapter.vehicle_ids(conn)
            rows = [r for r in self._shot_rows if r["vehicle_id"] not in gone]
            xy = adapter.vehicle_xy(conn, [r["vehicle_id"] for r in rows])
            for r, (x, y) in zip(rows, xy.tolist()):
                r["x_after_m"], r["y_after_m"] = x, y
            x0, y0, x1, y1 = adapter.gui_boundary(conn)
            Path(str(path) + ".json").write_text(json.dumps(
                {"time_s": self._shot_time, "drawn_at_s": at_s, "param": self.scale.param,
                 "unit": self.scale.unit, "view_boundary_m": [x0, y0, x1, y1],
                 "vehicles": rows}, indent=1) + "\n")
            self.shot_taken = True


def gui_arguments(settings: Path, *, window=(1280, 800)) -> list:
    """sumo-gui's options for the run: start at once, close at the end (the reports
    and the edge view follow), the settings file, the window size."""
    return ["--start", "--quit-on-end", "--gui-settings-file", str(settings),
            "--window-size", f"{window[0]},{window[1]}"]
