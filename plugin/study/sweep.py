"""``roadload sweep``: run a spec's simulations on the study engine, store, tabulate, draw.

The output folder (``--out``)
-----------------------------
``store/<run key>.parquet``
    One file per finished run: its vehicles (the columns of ``roadload run``'s
    vehicles.csv) with what the run was in the file's metadata. Written atomically as
    each run finishes, so a sweep that is interrupted (Ctrl-C, a lost node) keeps every
    run that finished, and the same sweep started again runs only the others. The key
    is a hash of the run's parameters (:mod:`roadload.study.spec`): a run of another
    sweep with the very same parameters is found too.
``vehicles.parquet``
    The tidy table: one row per vehicle per run, with ``run`` (the run's place in the
    product), ``run_key`` and one column per axis, then the vehicle columns.
``runs.csv`` (and ``runs.parquet``)
    One row per run: the axes, ``status`` (``ok``, ``failed``, ``not run`` after
    Ctrl-C), the error message, the wall time in its worker [s] and the run's totals.
``figures/energy_per_km_<axis>.png``
    For every numeric axis with at least two values: the fleet's energy per km against
    the axis (all runs with that value), each run's value, and the spread of the
    vehicles (10th to 90th percentile of the per-vehicle Wh/km, vehicles that drove at
    least :data:`MIN_DISTANCE_M`).
``sweep.json``
    The spec, the counts and the columns.

The tables are sorted by the run's place in the product and the vehicle id, so the same
spec gives the same tables whatever the number of workers and the order in which the
runs finish (``wall_s`` aside).
"""

from __future__ import annotations

import json
import logging
import math
import re
import tempfile
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path

from roadload.errors import UserError
from roadload.study import store
from roadload.study.spec import Run, Sweep

log = logging.getLogger(__name__)

STORE = store.STORE
MARKER = "sweep.json"
#: Vehicles shorter than this are left out of the per-vehicle spread (their Wh/km is noise).
MIN_DISTANCE_M = 100.0
#: Metadata key of a stored run.
META_KEY = b"roadload.sweep.run"


# ------------------------------------------------------------------ one run (in a worker)
def write_run_config(run: Run, tmp: Path) -> tuple[Path, dict]:
    """The run's ``.sumocfg`` in ``tmp``: the scenario's, with absolute paths, the run's
    route files, and changed copies of the files that define the changed vTypes.

    Returns the configuration and {original file: its changed copy}.
    """
    from roadload.io import vtypes as vt
    from roadload.sim.runner import read_sumocfg

    files = read_sumocfg(run.config)
    routes = tuple(Path(p) for p in run.routes) or files.route_files
    replaced: dict[Path, Path] = {}
    if run.preset or run.vtype_changes:
        base = vt.vtype_def(run.preset) if run.preset else None
        defs = {}
        for p in routes + files.additional_files:
            defs.update({i: Path(d.path) for i, d in vt.read_vtypes(p, require=False).items()})
        for t in run.vtypes:
            if t not in defs:
                raise UserError(f"vType '{t}' is not defined in this run's route and additional files")
        for n, src in enumerate(sorted({defs[t] for t in run.vtypes})):
            dst = tmp / f"changed{n}.{src.name.removesuffix('.gz')}"
            vt.write_changed_vtypes(src, dst, run.vtypes, base=base,
                                    changes=dict(run.vtype_changes))
            replaced[src] = dst
    config = Path(run.config)
    root = ET.parse(config).getroot()
    lists = {"route-files": routes, "additional-files": files.additional_files}
    for el in root.iter():
        value = el.get("value")
        if value is None:
            continue
        if el.tag in lists:
            el.set("value", ",".join(str(replaced.get(p, p).resolve()) for p in lists[el.tag]))
        elif el.tag == "net-file" or (value and (config.parent / value).exists()
                                      and "output" not in el.tag):
            el.set("value", ",".join(str((config.parent / v.strip()).resolve())
                                     for v in value.split(",")))
    if run.routes and not any(el.tag == "route-files" for el in root.iter()):
        inp = root.find("input")
        if inp is None:
            inp = ET.SubElement(root, "input")
        ET.SubElement(inp, "route-files", {"value": ",".join(str(p) for p in routes)})
    out = tmp / "run.sumocfg"
    ET.ElementTree(root).write(out, encoding="UTF-8", xml_declaration=True)
    return out, replaced


def simulate(run: Run) -> dict:
    """Run one simulation of a sweep (in a worker process); its vehicles and totals."""
    from roadload.io import reports
    from roadload.sim.runner import RunOptions, run as run_simulation
    from roadload.study.spec import run_settings

    s = dict(run.settings)
    with tempfile.TemporaryDirectory(prefix="roadload-sweep-") as tmp:
        replaced = {}
        try:
            config, replaced = write_run_config(run, Path(tmp))
            result = run_simulation(RunOptions(
                config=config, end_s=run.end_s, seed=run.seed, settings=run_settings(s),
                wind_speed_mps=float(s.get("wind_speed_mps", 0.0)),
                wind_from_deg=float(s.get("wind_from_deg", 0.0)),
                grade_source=s.get("grade_source", "lanes"),
                surfaces=bool(s.get("surfaces", True)) and not s.get("sumo_compat", False),
                progress=False, log_path=Path(tmp) / "sumo.log", sumo_args=run.sumo_args))
        except UserError as exc:
            # the run's own copies are gone with it: name the files they were made from
            text = str(exc)
            for src, copy in replaced.items():
                text = re.sub(re.escape(str(copy)) + r"(:\d+)?", f"{src} (as the run changed it)", text)
            raise UserError(text.replace(tmp, "(the run's folder)")) from None
    if result.status != "complete":
        raise RuntimeError("interrupted before the end of the simulation")
    lis = result.listener
    meta, totals = lis.vehicle_totals()
    vehicles = reports.vehicle_frame(meta, totals, lis.edge_ids, result.end_time_s)
    return {"vehicles": vehicles, "end_time_s": float(result.end_time_s),
            "sumo_warnings": int(result.sumo_warnings)}


# ------------------------------------------------------------------ the store
def store_result(out: Path, run: Run, value: dict, wall_s: float) -> None:
    """Write a finished run into the store (:mod:`roadload.study.store`), atomically."""
    info = {"axes": [[a, v] for a, v in run.axes], "wall_s": round(wall_s, 3),
            "end_time_s": value["end_time_s"], "sumo_warnings": value["sumo_warnings"]}
    store.save(out, run.key, value["vehicles"], info, META_KEY)


def load_result(out: Path, run: Run):
    """A stored run as (vehicles, info), or None if it is not stored (or unreadable)."""
    return store.load(out, run.key, META_KEY)


# ------------------------------------------------------------------ the sweep
@dataclass
class SweepResult:
    sweep: Sweep
    out: Path
    status: dict            # run index -> "ok" | "failed" | "not run"
    errors: dict            # run index -> message
    stored_before: int
    interrupted: bool
    summary: dict


def check_out(out) -> Path:
    """``--out`` must be new, empty, or an earlier sweep's folder (before any run)."""
    out = Path(out)
    if out.exists() and not out.is_dir():
        raise UserError("exists and is not a folder", where=str(out))
    if out.is_dir() and any(out.iterdir()) and not ((out / MARKER).exists() or (out / STORE).is_dir()):
        raise UserError(f"exists and is not an earlier sweep's output (no {MARKER} or {STORE}/); "
                        "give a new or empty folder", where=str(out))
    return out


def run_sweep(sweep: Sweep, out, *, jobs: int = 1, scheduler: str | None = None,
              progress: bool | None = None, figures: bool = True, engine=None) -> SweepResult:
    """Run the runs that are not stored yet, then write the tables and figures.

    ``engine``: an :class:`roadload.study.engine.Engine` to use (and leave open), e.g. to
    run several sweeps on one cluster; by default one of ``jobs`` or ``scheduler``.
    """
    from roadload.study.engine import Engine

    out = check_out(out)
    results, todo = {}, []
    for run in sweep.runs:
        stored = load_result(out, run)
        if stored is None:
            todo.append(run)
        else:
            results[run.index] = stored
    stored_before = len(results)
    if stored_before:
        log.info("%d of %d runs are stored from before; running the other %d",
                 stored_before, len(sweep.runs), len(todo))
    errors = {}

    def finished(outcome):
        run = todo[outcome.index]
        if outcome.ok:
            store_result(out, run, outcome.value, outcome.wall_s)
            results[run.index] = load_result(out, run)
        else:
            errors[run.index] = outcome.error
            log.warning("run %d (%s) failed: %s", run.index, _label(run), outcome.error)

    own = engine is None
    engine = Engine(jobs, scheduler, progress) if own else engine
    try:
        engine.run(simulate, todo, labels=[f"{r.index} ({_label(r)})" for r in todo],
                   on_result=finished, done=stored_before)
    finally:
        if own:
            engine.close()
    for run in todo:  # a Ctrl-C between storing a run and taking it in
        if run.index not in results and run.index not in errors:
            got = load_result(out, run)
            if got is not None:
                results[run.index] = got
    status = {r.index: "ok" if r.index in results else "failed" if r.index in errors else "not run"
              for r in sweep.runs}
    summary = write_tables(sweep, out, results, status, errors, stored_before,
                           engine.interrupted, figures)
    return SweepResult(sweep, out, status, errors, stored_before, engine.interrupted, summary)


def _label(run: Run) -> str:
    return ", ".join(f"{a}={v}" for a, v in run.axes) or "the scenario"


# ------------------------------------------------------------------ tables and figures
def tables(sweep: Sweep, results: dict, status: dict, errors: dict):
    """The tidy vehicles table and the runs table (pandas), in the product's order."""
    import pandas as pd

    from roadload.io.reports import VEHICLE_COLUMNS

    axes = list(sweep.axes)
    frames, rows = [], []
    for run in sweep.runs:
        row = {"run": run.index, "run_key": run.key, **run.values, "status": status[run.index],
               "error": errors.get(run.index, "")}
        got = results.get(run.index)
        if got is not None:
            vehicles, info = got
            dist_km = float(vehicles["distance_m"].sum()) / 1000.0
            energy = float(vehicles["battery_wh"].sum())
            row.update(wall_s=info["wall_s"], end_time_s=info["end_time_s"],
                       vehicles=len(vehicles), distance_km=dist_km, battery_wh=energy,
                       wh_per_km=energy / dist_km if dist_km > 0 else math.nan,
                       sumo_warnings=info["sumo_warnings"])
            v = vehicles.copy()
            for name, value in reversed([("run", run.index), ("run_key", run.key), *run.axes]):
                v.insert(0, name, value)
            frames.append(v)
        rows.append(row)
    cols = ["run", "run_key", *axes]
    vehicles = (pd.concat(frames, ignore_index=True) if frames
                else pd.DataFrame(columns=cols + list(VEHICLE_COLUMNS)))
    vehicles = vehicles[cols + list(VEHICLE_COLUMNS)]
    runs = pd.DataFrame(rows, columns=cols + ["status", "error", "wall_s", "end_time_s", "vehicles",
                                              "distance_km", "battery_wh", "wh_per_km",
                                              "sumo_warnings"])
    runs["vehicles"] = runs["vehicles"].astype("Int64")
    runs["sumo_warnings"] = runs["sumo_warnings"].astype("Int64")
    return vehicles, runs


#: Units of SUMO's numeric vType attributes that a sweep may vary (SUMO's documentation,
#: Definition_of_Vehicles,_Vehicle_Types,_and_Routes: "vType attributes"); the
#: parameters' units are those of roadload.io.vtypes' tables.
SUMO_ATTRIBUTE_UNITS = {
    "mass": "kg", "length": "m", "minGap": "m", "width": "m", "height": "m",
    "maxSpeed": "m/s", "desiredMaxSpeed": "m/s", "maxSpeedLat": "m/s", "minGapLat": "m",
    "accel": "m/s²", "decel": "m/s²", "apparentDecel": "m/s²", "emergencyDecel": "m/s²",
    "tau": "s", "actionStepLength": "s", "startupDelay": "s", "boardingDuration": "s",
    "loadingDuration": "s", "carriageLength": "m", "locomotiveLength": "m",
    "carriageGap": "m", "sigma": "-", "speedFactor": "-", "speedDev": "-",
}
#: Units of the [settings] axes (their names carry them, as the command's options do).
SETTING_UNITS = {"wind_speed_mps": "m/s", "wind_from_deg": "°", "temperature_c": "°C",
                 "pressure_pa": "Pa", "air_density_kgpm3": "kg/m³", "altitude_m": "m"}


def axis_unit(axis: str) -> str | None:
    """The unit of a sweep axis (``vtype.mass`` -> ``kg``), None where it has none
    (a seed, a name) or is dimensionless."""
    from roadload.io import vtypes as vt

    if axis in SETTING_UNITS:
        return SETTING_UNITS[axis]
    if not axis.startswith("vtype."):
        return None
    key = axis[len("vtype."):]
    units = {**{k: p.unit for p in vt.PARAMETERS + vt.MMPEVEM_PARAMETERS
                for k in (p.key, *p.old_keys)}, **SUMO_ATTRIBUTE_UNITS}
    unit = units.get(key)
    return None if unit in (None, "-") else unit


def axis_label(axis: str) -> str:
    """An axis name with its unit, for the figures: ``vtype.mass [kg]``."""
    unit = axis_unit(axis)
    return f"{axis} [{unit}]" if unit else axis


def energy_figure(vehicles, runs, axis: str, path: Path) -> None:
    """Energy per km against one axis: the fleet's, each run's, and the vehicles' spread."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np

    ok = runs[runs["status"] == "ok"]
    x = sorted(ok[axis].unique())
    fleet, lo, hi = [], [], []
    for value in x:
        sel = vehicles[vehicles[axis] == value]
        dist = sel["distance_m"].sum() / 1000.0
        fleet.append(sel["battery_wh"].sum() / dist if dist > 0 else np.nan)
        driven = sel.loc[sel["distance_m"] >= MIN_DISTANCE_M, "wh_per_km"].dropna()
        lo.append(np.percentile(driven, 10) if len(driven) else np.nan)
        hi.append(np.percentile(driven, 90) if len(driven) else np.nan)
    fig, ax = plt.subplots(figsize=(6.4, 4.2), dpi=110)
    ax.fill_between(x, lo, hi, color="tab:blue", alpha=0.18,
                    label="vehicles, 10th to 90th percentile")
    ax.plot(ok[axis], ok["wh_per_km"], "o", color="tab:gray", ms=4, alpha=0.7,
            label="each run (fleet)")
    ax.plot(x, fleet, "-o", color="tab:blue", lw=2, label="all runs (fleet)")
    others = [a for a in runs.columns[2:runs.columns.get_loc("status")] if a != axis]
    ax.set_xlabel(axis_label(axis))
    ax.set_ylabel("battery energy per km [Wh/km]")
    ax.set_title(f"Energy per km against {axis}"
                 + (f"\n(over {', '.join(others)})" if others else ""), fontsize=10)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)


def write_tables(sweep: Sweep, out: Path, results: dict, status: dict, errors: dict,
                 stored_before: int, interrupted: bool, figures: bool = True) -> dict:
    """Write vehicles.parquet, runs.csv/.parquet, the figures and sweep.json into ``out``
    (staged: they switch into place together; the store is left alone)."""
    from roadload.io.outputs import staged_dir

    vehicles, runs = tables(sweep, results, status, errors)
    counts = {s: sum(v == s for v in status.values()) for s in ("ok", "failed", "not run")}
    drawn = []
    with staged_dir(out, flag="--out") as stage:
        vehicles.to_parquet(stage / "vehicles.parquet", index=False)
        runs.to_parquet(stage / "runs.parquet", index=False)
        runs.to_csv(stage / "runs.csv", index=False)
        if figures:
            (stage / "figures").mkdir()  # replaces an earlier sweep's figures as a whole
        if figures and counts["ok"]:
            for axis in sweep.numeric_axes:
                if runs.loc[runs["status"] == "ok", axis].nunique() >= 2:
                    energy_figure(vehicles, runs, axis, stage / "figures" / f"energy_per_km_{axis}.png")
                    drawn.append(axis)
        summary = {
            "spec": str(sweep.path), "config": str(sweep.config),
            "status": "partial" if interrupted else "complete",
            "runs": len(sweep.runs), **{k.replace(" ", "_"): v for k, v in counts.items()},
            "stored_before": stored_before,
            "axes": {a: list(v) for a, v in sweep.axes.items()}, "zip": sweep.zips,
            "figures": [f"figures/energy_per_km_{a}.png" for a in drawn],
            "vehicle_rows": len(vehicles),
            "failures": [{"run": i, "error": errors[i]} for i in sorted(errors)],
        }
        (stage / MARKER).write_text(json.dumps(summary, indent=1, default=str) + "\n")
    return summary
