"""Reports of a run: per vehicle, per route, per edge (CSV), traces (Parquet), edgeData.

Every report is first written into a temporary directory beside the output directory
and moved into place at the end (:func:`write_reports`), so that a report that exists
is complete, or says in ``summary.json`` (``"status": "partial"``) and in a
``PARTIAL.txt`` file that it is not.

The SUMO ``edgeData`` file (``edgedata.xml``) has one interval over the run and per
edge the attributes ``energy_wh`` (mean battery energy of one traversal, for reading),
``wh_per_km``, ``traversals``, ``traveltime`` (mean seconds per traversal),
``sampledSeconds`` and ``routing_wh``, the weight to route on
(:mod:`roadload.io.edgedata`: never negative, on every normal and internal edge, the
static model where nothing was measured). It is a SUMO meandata file, so::

    duarouter -n NET --route-files TRIPS --weight-files edgedata.xml \\
              --weight-attribute routing_wh -o routes.xml

routes on the energy.
"""

from __future__ import annotations

import csv
import json
import logging
import math
import os
from pathlib import Path

import numpy as np

from roadload.physics.battery import J_PER_WH
from roadload.io.outputs import staged_dir

log = logging.getLogger(__name__)

#: Per-vehicle columns, in order.
VEHICLE_COLUMNS = (
    "vehicle_id", "vtype", "route", "status", "depart_s", "arrival_s", "travel_time_s",
    "distance_m", "driving_s", "battery_wh", "traction_wh", "regen_wh", "aux_wh",
    "friction_brake_wh", "wheel_wh", "roll_wh", "grade_wh", "aero_wh", "inertia_wh",
    "wh_per_km", "initial_charge_wh", "charge_end_wh", "soc_end", "steps", "slip_steps",
    "teleports", "climb_not_driven_m", "depleted", "depleted_time_s", "depleted_edge",
    "depleted_pos_m",
)

#: Per-vehicle columns of a run with MMPEVEM vehicles, after :data:`VEHICLE_COLUMNS`
#: (empty for the other vehicles): the drivetrain's losses [Wh], the wheel energy the
#: motoring limits did not deliver [Wh], and the steps at each limit, with the loss map
#: undefined and in which SUMO's MMPEVEM returns NaN. ``friction_brake_wh`` is among
#: :data:`VEHICLE_COLUMNS`.
DRIVETRAIN_COLUMNS = (
    "motor_loss_wh", "gear_loss_wh", "battery_loss_wh", "traction_deficit_wh",
    "torque_limit_steps", "power_limit_steps", "recuperation_torque_limit_steps",
    "recuperation_power_limit_steps", "loss_map_undefined_steps", "sumo_nan_steps",
)

#: The per-vehicle quantities summarised per route (mean and standard deviation).
ROUTE_STATS = ("battery_wh", "wh_per_km", "distance_m", "travel_time_s", "traction_wh",
               "regen_wh", "aux_wh", "roll_wh", "grade_wh", "aero_wh", "inertia_wh",
               "soc_end")

#: Added to :data:`ROUTE_STATS` when the vehicles have :data:`DRIVETRAIN_COLUMNS` (the
#: means over a route's MMPEVEM vehicles).
DRIVETRAIN_ROUTE_STATS = ("friction_brake_wh", "motor_loss_wh", "gear_loss_wh",
                          "battery_loss_wh", "traction_deficit_wh")

# A report table is a dict of equally long NumPy columns, in the report's column order
# (text as object arrays of str). The reports are built and written without pandas:
# importing it costs 0.25-0.3 s, the tenth of a `roadload fcd`. :func:`vehicle_frame`
# and :func:`trace_frame` give pandas frames to the callers that want them.


def _length(table: dict) -> int:
    return len(next(iter(table.values()))) if table else 0


def _take(table: dict, rows) -> dict:
    return {k: v[rows] for k, v in table.items()}


def _text(values) -> np.ndarray:
    """Strings as an object array (never NumPy's fixed-width text)."""
    values = list(values)
    out = np.empty(len(values), dtype=object)
    out[:] = values
    return out


def vehicle_table(meta: list[dict], totals: dict, edge_ids, end_time_s: float,
                  mmpevem_vtypes=()) -> dict:
    """One row per vehicle, sorted by id: SI units with suffixes, energies in Wh; with
    ``mmpevem_vtypes`` (the run's MMPEVEM vType ids) also :data:`DRIVETRAIN_COLUMNS`,
    empty (NaN) for the vehicles of the other vTypes. A report table (column name ->
    array, in the order of :data:`VEHICLE_COLUMNS`)."""
    columns = list(VEHICLE_COLUMNS) + (list(DRIVETRAIN_COLUMNS) if mmpevem_vtypes else [])
    n = len(meta)
    if not n:
        return {c: np.zeros(0, dtype=object) for c in columns}
    t = {}
    for c in ("vehicle_id", "vtype", "route", "status"):
        t[c] = _text([m[c] for m in meta])
    for c in ("depart_s", "arrival_s"):
        t[c] = np.array([m[c] for m in meta], dtype=float)
    for name in ("battery", "traction", "regen", "aux", "friction_brake", "wheel", "roll",
                 "grade", "aero", "inertia"):
        t[f"{name}_wh"] = totals[f"{name}_j"] / J_PER_WH
    t["distance_m"] = totals["distance_m"]
    t["driving_s"] = totals["driving_s"]
    until = np.where(t["status"] != "running", t["arrival_s"], end_time_s)
    t["travel_time_s"] = until - t["depart_s"]
    with np.errstate(divide="ignore", invalid="ignore"):
        t["wh_per_km"] = np.where(t["distance_m"] > 0,
                                  t["battery_wh"] / (t["distance_m"] / 1000.0), np.nan)
    t["initial_charge_wh"] = totals["initial_charge_wh"]
    t["charge_end_wh"] = totals["charge_wh"]
    t["soc_end"] = totals["charge_wh"] / totals["capacity_wh"]
    for name in ("steps", "slip_steps", "teleports", "climb_not_driven_m"):
        t[name] = totals[name]
    t["depleted"] = totals["depleted"].astype(bool)
    t["depleted_time_s"] = totals["depleted_time_s"]
    t["depleted_edge"] = _text(edge_ids[c] if c >= 0 else "" for c in totals["depleted_edge"])
    t["depleted_pos_m"] = totals["depleted_pos_m"]
    if mmpevem_vtypes:
        mine = np.isin(t["vtype"], list(mmpevem_vtypes))
        for name in DRIVETRAIN_COLUMNS:
            if name.endswith("_wh"):
                value = totals[name[:-3] + "_j"] / J_PER_WH
            else:
                value = totals[name].astype(float)
            t[name] = np.where(mine, value, np.nan)
    order = np.argsort(t["vehicle_id"], kind="stable")
    return {c: np.asarray(t[c])[order] for c in columns}


def vehicle_frame(meta: list[dict], totals: dict, edge_ids, end_time_s: float,
                  mmpevem_vtypes=()):
    """:func:`vehicle_table` as a :class:`pandas.DataFrame`."""
    import pandas as pd

    table = vehicle_table(meta, totals, edge_ids, end_time_s, mmpevem_vtypes)
    if not _length(table):
        return pd.DataFrame(columns=list(table))
    return pd.DataFrame(table)


def _group_mean_std(labels: np.ndarray, n_groups: int, values: np.ndarray):
    """Per group of rows (``labels``, 0 … ``n_groups``−1) and column of ``values`` (rows ×
    columns): the mean and the standard deviation (ddof 1) over the non-NaN entries,
    NaN where there are none (or one, for the deviation).

    The arithmetic is pandas' ``groupby(...).mean()`` and ``.std()``, row by row in
    the rows' order: Kahan summation for the mean, Welford's update for the variance;
    so the routes report is what it was when pandas computed it, to the bit. The rows
    are taken by their rank within their group (one vectorised update per rank)."""
    k = values.shape[1]
    total = np.zeros((n_groups, k))
    comp = np.zeros((n_groups, k))
    count = np.zeros((n_groups, k))
    mean = np.zeros((n_groups, k))
    m2 = np.zeros((n_groups, k))
    order = np.argsort(labels, kind="stable")
    sorted_labels = labels[order]
    starts = np.r_[0, np.flatnonzero(sorted_labels[1:] != sorted_labels[:-1]) + 1]
    rank = np.arange(labels.size) - np.repeat(starts, np.diff(np.r_[starts, labels.size]))
    for r in range(int(rank.max()) + 1 if rank.size else 0):
        rows = order[rank == r]
        g = labels[rows]
        v = values[rows]
        ok = ~np.isnan(v)
        vv = np.where(ok, v, 0.0)
        n = count[g] + ok
        # Kahan: y = v - c; t = s + y; c = (t - s) - y (reset where c is NaN); s = t
        s, c = total[g], comp[g]
        y = vv - c
        t = s + y
        c_new = t - s - y
        c_new[np.isnan(c_new)] = 0.0
        total[g] = np.where(ok, t, s)
        comp[g] = np.where(ok, c_new, c)
        # Welford: mean += (v - mean)/n; m2 += (v - mean_new)(v - mean_old)
        old = mean[g]
        with np.errstate(invalid="ignore", divide="ignore"):
            new = np.where(ok, old + (vv - old) / n, old)
        m2[g] = np.where(ok, m2[g] + (vv - new) * (vv - old), m2[g])
        mean[g] = new
        count[g] = n
    with np.errstate(invalid="ignore", divide="ignore"):
        means = np.where(count > 0, total / count, np.nan)
        stds = np.sqrt(np.where(count > 1, m2 / (count - 1), np.nan))
    return means, stds


def route_table(vehicles: dict) -> dict:
    """Per route (sorted): vehicle count, mean and standard deviation of
    :data:`ROUTE_STATS` (and of :data:`DRIVETRAIN_ROUTE_STATS` in a run with MMPEVEM
    vehicles), and the vehicles whose battery ran out. A report table."""
    stats = ROUTE_STATS + (DRIVETRAIN_ROUTE_STATS if "motor_loss_wh" in vehicles else ())
    cols = ["route", "vehicles"] + [f"{c}_{s}" for c in stats for s in ("mean", "std")]
    if not _length(vehicles):
        return {c: np.zeros(0, dtype=object) for c in cols + ["depleted"]}
    routes, labels = np.unique(vehicles["route"], return_inverse=True)
    labels = labels.ravel()
    means, stds = _group_mean_std(labels, len(routes), np.column_stack(
        [np.asarray(vehicles[c], dtype=float) for c in stats]))
    out = {"route": _text(routes), "vehicles": np.bincount(labels, minlength=len(routes))}
    for j, c in enumerate(stats):
        out[f"{c}_mean"] = means[:, j]
        out[f"{c}_std"] = stds[:, j]
    out["depleted"] = np.bincount(labels, weights=vehicles["depleted"].astype(np.int64),
                                  minlength=len(routes)).astype(int)
    return out


def edge_table(edges, edge_ids) -> dict:
    """Per edge that was driven on (sorted by id): traversals, energy per traversal,
    Wh/km. A report table."""
    used = np.flatnonzero((edges.traversals > 0) | (edges.distance_m > 0))
    ids = _text(edge_ids[i] for i in used)
    with np.errstate(divide="ignore", invalid="ignore"):
        t = {
            "edge_id": ids,
            "traversals": edges.traversals[used],
            "battery_wh": edges.battery_j[used] / J_PER_WH,
            "wheel_wh": edges.wheel_j[used] / J_PER_WH,
            "wh_per_traversal": edges.per_traversal_wh()[used],
            "wh_per_km": edges.wh_per_km()[used],
            "distance_m": edges.distance_m[used],
            "time_s": edges.time_s[used],
            "mean_speed_mps": np.where(edges.time_s[used] > 0,
                                       edges.distance_m[used] / edges.time_s[used], np.nan),
        }
    return _take(t, np.argsort(ids, kind="stable"))


def _csv_strings(col: np.ndarray, float_format: str) -> list:
    """A column's CSV fields as pandas' ``to_csv(float_format=...)`` writes them: floats
    with ``float_format`` (NaN empty), integers and booleans as Python prints them, text
    as it is (None and NaN empty)."""
    if col.dtype.kind == "f":
        return ["" if x != x else float_format % x for x in col.tolist()]
    if col.dtype.kind in "iub":
        return [str(x) for x in col.tolist()]
    return ["" if x is None or (isinstance(x, float) and x != x) else str(x)
            for x in col.tolist()]


def write_csv(path, table: dict, float_format: str = "%.10g") -> None:
    """A report table as CSV, as pandas' ``to_csv(index=False, float_format=...)`` writes
    it (the csv module's minimal quoting, the platform's line ends)."""
    with open(path, "w", encoding="utf-8", newline="") as f:
        w = csv.writer(f, lineterminator=os.linesep)
        w.writerow(list(table))
        w.writerows(zip(*(_csv_strings(np.asarray(v), float_format)
                          for v in table.values())))


def quoteattr(text: str) -> str:
    """An XML attribute value with its quotes, as :func:`xml.sax.saxutils.quoteattr` makes
    it (``&``, ``<``, ``>``, newlines and tabs escaped; double quotes, or single quotes
    around a value with double quotes and no single quote). Not imported from there:
    ``xml.sax.saxutils`` imports ``urllib.request`` (25 ms)."""
    text = (text.replace("&", "&amp;").replace(">", "&gt;").replace("<", "&lt;")
            .replace("\n", "&#10;").replace("\r", "&#13;").replace("\t", "&#9;"))
    if '"' in text:
        if "'" in text:
            return '"%s"' % text.replace('"', "&quot;")
        return "'%s'" % text
    return '"%s"' % text


def write_edgedata(path, edges: dict, begin_s: float, end_s: float,
                   interval_id: str = "roadload", routing=None) -> None:
    """A SUMO meandata (edgeData) file with the energy per traversal as ``energy_wh``
    (``edges``: :func:`edge_table`) and, with ``routing``
    (:class:`roadload.io.edgedata.RoutingWeights`), the weight to route on,
    ``routing_wh``, on every edge (:mod:`roadload.io.edgedata`)."""
    from roadload.io.edgedata import ROUTING_ATTRIBUTE, edge_lines

    with open(path, "w", encoding="utf-8") as f:
        f.write('<?xml version="1.0" encoding="UTF-8"?>\n')
        # (no double hyphen inside an XML comment)
        if routing is None:
            f.write("<!-- sumo-roadload: measured battery energy per edge traversal [Wh]; route "
                    "on it with the duarouter options weight-files (this file) and "
                    "weight-attribute energy_wh -->\n")
        else:
            f.write("<!-- sumo-roadload: energy_wh is the measured battery energy per edge "
                    "traversal [Wh]; route with the duarouter options weight-files (this "
                    f"file) and weight-attribute {ROUTING_ATTRIBUTE}: the energy of vType "
                    f"'{routing.vtype}' (measured, else the static model) reduced by a "
                    "potential, never negative, on every normal and internal edge -->\n")
        # no schema reference: SUMO's meandata schema does not declare energy_wh, and
        # duarouter validates against a referenced schema ("attribute not declared")
        f.write("<meandata>\n")
        f.write(f'    <interval begin="{begin_s:.2f}" end="{max(end_s, begin_s):.2f}" '
                f'id={quoteattr(interval_id)}>\n')
        f.writelines(edge_lines(edges, routing, quoteattr))
        f.write("    </interval>\n</meandata>\n")


def trace_frame(traces: dict, edge_of_lane=None):
    """The per-step traces as a :class:`pandas.DataFrame` (one row per vehicle and step)."""
    import pandas as pd

    df = pd.DataFrame(traces)
    if not df.empty:
        df.insert(2, "edge_id", [lid.rsplit("_", 1)[0] if lid else "" for lid in df["lane_id"]])
    return df


def _json_default(o):
    if isinstance(o, (np.integer,)):
        return int(o)
    if isinstance(o, (np.floating,)):
        return None if not np.isfinite(o) else float(o)
    if isinstance(o, Path):
        return str(o)
    raise TypeError(type(o).__name__)


def write_reports(out_dir, *, vehicles: dict, edges: dict, summary: dict, traces=None,
                  begin_s: float = 0.0, end_s: float = 0.0, text_files=None,
                  figure_writer=None, routing=None) -> Path:
    """Write every report into ``out_dir`` at once, through :func:`roadload.io.outputs.staged_dir`.

    ``vehicles`` and ``edges`` are report tables (:func:`vehicle_table`,
    :func:`edge_table`), ``traces`` a frame (:func:`trace_frame`) or None.
    ``out_dir`` is replaced as a whole when it is new, empty or an earlier report (it holds
    ``summary.json``); a folder of other files is refused with a :class:`UserError` and
    left as it was. Nothing is written on an error.

    Files: ``vehicles.csv``, ``routes.csv``, ``edges.csv``, ``edgedata.xml``,
    ``summary.json``, ``traces.parquet`` (when traces were asked for), figures from
    ``figure_writer(directory)``, and ``PARTIAL.txt`` when ``summary["status"]`` is
    ``"partial"``. ``text_files`` maps further file names to their text (SUMO's log).
    """
    with staged_dir(out_dir, marker="summary.json", flag="--out") as tmp:
        write_csv(tmp / "vehicles.csv", vehicles)
        write_csv(tmp / "routes.csv", route_table(vehicles))
        write_csv(tmp / "edges.csv", edges)
        write_edgedata(tmp / "edgedata.xml", edges, begin_s, end_s, routing=routing)
        files = ["vehicles.csv", "routes.csv", "edges.csv", "edgedata.xml"]
        if traces is not None and not traces.empty:
            traces.to_parquet(tmp / "traces.parquet", index=False)
            files.append("traces.parquet")
        if figure_writer is not None:
            files += [p.name for p in figure_writer(tmp)]
        for name, text in (text_files or {}).items():
            (tmp / name).write_text(text)
            files.append(name)
        if summary.get("status") == "partial":
            (tmp / "PARTIAL.txt").write_text(partial_text(summary.get("end_time_s")))
            files.append("PARTIAL.txt")
        summary = dict(summary, files=sorted(files + ["summary.json"]))
        (tmp / "summary.json").write_text(json.dumps(summary, indent=2, default=_json_default,
                                                     allow_nan=False) + "\n")
    return Path(out_dir)


def time_text(t_s) -> str:
    """A simulation time for people: ``1031.4 s (17 min 11 s)``; SUMO's times are
    multiples of its step (at most milliseconds), so three decimals at most, without
    trailing zeros (``1031.3999999999999`` is 1031.4)."""
    if t_s is None or not math.isfinite(float(t_s)):
        return "an unknown time"
    t = float(t_s)
    text = f"{t:.3f}".rstrip("0").rstrip(".")
    if abs(t) < 60:
        return f"{text} s"
    m, sec = divmod(round(abs(t)), 60)
    h, m = divmod(m, 60)
    clock = (f"{h} h {m} min {sec} s" if h else f"{m} min {sec} s")
    return f"{text} s ({'-' if t < 0 else ''}{clock})"


def partial_text(end_time_s) -> str:
    """The text of ``PARTIAL.txt``."""
    return (f"PARTIAL REPORT: the run was interrupted at t = {time_text(end_time_s)}. Vehicles "
            "with status 'running' had not arrived; every total covers only the simulated "
            "time up to the interruption.\n")


def _sum(values) -> float:
    """The sum of a column as pandas' ``Series.sum`` takes it (NaN as 0, NumPy's
    pairwise summation)."""
    v = np.asarray(values, dtype=float)
    return float(np.where(np.isnan(v), 0.0, v).sum())


def summarise(vehicles: dict, *, status: str, skipped: dict, depletions: list,
              end_time_s: float, **extra) -> dict:
    """The run summary written to ``summary.json`` (and printed with ``--json``), from the
    vehicles' report table (:func:`vehicle_table`)."""
    n = _length(vehicles)
    status_of = np.asarray(vehicles["status"]) if n else np.zeros(0, dtype=object)
    arrived = int((status_of == "arrived").sum())
    removed = int((status_of == "removed").sum())
    out = {
        "status": status,
        "end_time_s": float(end_time_s),
        "vehicles": int(n),
        "arrived": arrived,
        "removed": removed,
        "running": int(n - arrived - removed),
        "skipped_vehicles": int(sum(s.vehicles for s in skipped.values())),
        "skipped_by_vtype": {k: {"vehicles": s.vehicles, "reason": s.reason}
                             for k, s in sorted(skipped.items())},
        "depleted_vehicles": int(np.asarray(vehicles["depleted"]).sum()) if n else 0,
        "depletions": depletions,
        "battery_wh_total": _sum(vehicles["battery_wh"]) if n else 0.0,
        "distance_km_total": _sum(vehicles["distance_m"]) / 1000.0 if n else 0.0,
    }
    out["wh_per_km_fleet"] = (out["battery_wh_total"] / out["distance_km_total"]
                              if out["distance_km_total"] > 0 else None)
    if "motor_loss_wh" in vehicles:
        out["drivetrain"] = drivetrain_summary(vehicles)
    out.update(extra)
    return out


def drivetrain_summary(vehicles: dict) -> dict:
    """``summary.json``'s ``drivetrain`` block of a run with MMPEVEM vehicles: their count,
    battery energy and distance, the sums of :data:`DRIVETRAIN_COLUMNS` and of their
    friction-brake energy, over the MMPEVEM vehicles. [Wh], [km], steps"""
    mine = ~np.isnan(np.asarray(vehicles["motor_loss_wh"], dtype=float))
    ev = {c: np.asarray(v)[mine] for c, v in vehicles.items()}
    out = {"model": "MMPEVEM", "vehicles": int(mine.sum()),
           "battery_wh_total": _sum(ev["battery_wh"]),
           "distance_km_total": _sum(ev["distance_m"]) / 1000.0,
           "friction_brake_wh_total": _sum(ev["friction_brake_wh"])}
    for name in DRIVETRAIN_COLUMNS:
        total = _sum(ev[name])
        out[f"{name}_total"] = float(total) if name.endswith("_wh") else int(total)
    out["vehicles_at_a_motoring_limit"] = int(
        ((ev["torque_limit_steps"] + ev["power_limit_steps"]) > 0).sum())
    out["vehicles_with_sumo_nan"] = int((ev["sumo_nan_steps"] > 0).sum())
    return out
