"""Eco-routes against shortest and fastest routes in traffic: the ``roadload compare`` engine.

One *run* is one SUMO simulation of a scenario at one demand level, with one random
seed (the replication) and one routing strategy for the EV fleet. Across the
strategies of a replication everything else is the same: the background traffic file,
the seed, the fleet, its vehicle types and its departure times
(:class:`roadload.compare.od.ODPair`). Only the routes the fleet is given differ.

:func:`plan` checks every input and lists the runs (:class:`RunTask`, picklable);
:func:`_run_task` does one run in whatever process it is given (the fleet is routed and
inserted by :class:`roadload.compare.fleet.FleetController`) and returns the fleet's
trips as plain dicts; :func:`execute` runs them on the study engine
(:mod:`roadload.study.engine`, Dask distributed: ``jobs`` local worker processes, one
simulation per process at a time since libsumo allows one, or an existing cluster at
``scheduler``), and :func:`collect` gathers the trips. The
statistics are in :mod:`roadload.compare.statistics`, the files in
:mod:`roadload.compare.report`.

A run goes on past the configured end until every fleet vehicle has arrived, up to
``max_end_s`` (default: the end plus :data:`DEFAULT_OVERTIME_S`); see
:mod:`roadload.compare.fleet`. Each trip records whether it arrived by the
configured end as well (``arrived_by_end``), which is what a run that stops at the end
would have counted.

Library use::

    from roadload.compare.engine import CompareOptions, execute, plan
    from roadload.compare.report import write_report

    result = execute(plan(CompareOptions(config="hilltown", replications=3)))
    doc = write_report(result, "compare-report")
"""

from __future__ import annotations

import logging
import math
import tempfile
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from roadload.compare.fleet import FLEET_PREFIX, STRATEGIES, FleetController, speed_kwargs
from roadload.compare.od import ODPair, od_file_for, read_od_pairs
from roadload.errors import UserError
from roadload.physics.battery import J_PER_WH

log = logging.getLogger(__name__)

DEMAND_LEVELS = ("light", "medium", "heavy")
#: How long past the configured end a run may go on for the fleet to arrive, unless
#: ``--max-end`` says otherwise. [s]
DEFAULT_OVERTIME_S = 3600.0

__all__ = ["CompareOptions", "CompareResult", "DEFAULT_OVERTIME_S", "DEMAND_LEVELS",
           "FLEET_PREFIX", "ODPair", "Plan", "RunTask", "STRATEGIES", "execute",
           "od_file_for", "parse_list", "plan", "read_od_pairs"]



# ------------------------------------------------------------------ inputs
def demand_file(config: Path, level: str) -> Path:
    return config.parent / f"background_{level}.rou.xml"


def parse_list(text: str | None, allowed, what: str) -> tuple[str, ...]:
    """A comma-separated list, each entry checked against ``allowed``."""
    if text is None:
        return ()
    items = tuple(s.strip() for s in str(text).split(",") if s.strip())
    if not items:
        raise UserError(f"empty {what} list")
    for item in items:
        if allowed is not None and item not in allowed:
            raise UserError(f"unknown {what} '{item}' (expected one of {', '.join(allowed)})")
    if len(set(items)) != len(items):
        raise UserError(f"{what} listed twice in '{text}'")
    return items


@dataclass(frozen=True)
class CompareOptions:
    """Everything a comparison needs (see ``roadload compare --help``)."""

    config: str | Path | None = "hilltown"
    strategies: tuple = STRATEGIES
    replications: int = 5
    demands: tuple = ()              # () -> the configuration's own route files
    jobs: int = 1
    seed: int = 1                    # replication r uses seed + r
    od_file: str | Path | None = None
    end_s: float | None = None       # None: the configuration's end
    max_end_s: float | None = None   # None: the end + DEFAULT_OVERTIME_S
    adaptation_interval_s: float = 1.0   # SUMO 1.28's defaults: a moving average of
    adaptation_weight: float = 0.0       # the last 180 one-second samples
    adaptation_steps: int = 180
    stop_model: object = None        # roadload.routing.router.StopModel; None: the default
    backend: str = "libsumo"
    progress: bool | None = None     # None: only on a terminal
    scheduler: str | None = None     # a Dask scheduler's address (None: a local cluster)


@dataclass(frozen=True)
class RunTask:
    """One simulation: what a worker process needs (picklable)."""

    index: int
    config: str
    demand: str                      # "" for the configuration's own route files
    route_file: str                  # "" for the configuration's own route files
    replication: int
    seed: int
    strategy: str
    pairs: tuple
    end_s: float | None              # the configured end (or --end); None: none
    max_end_s: float | None          # the run stops here, fleet or not
    adaptation_interval_s: float
    adaptation_weight: float
    adaptation_steps: int
    stop_model: object
    backend: str


@dataclass
class Plan:
    """A checked comparison: the runs to do, in a fixed order."""

    options: CompareOptions
    config: Path
    net_file: Path
    pairs: list
    demands: tuple
    tasks: list


def plan(options: CompareOptions) -> Plan:
    """Check every input and list the runs; nothing is simulated yet.

    Raises
    ------
    UserError
        An unknown strategy or demand level, ``replications`` or ``jobs`` below 1, a
        missing file, an unknown vType, an OD pair without a route for its vType, or
        a ``max_end_s`` before the end.
    """
    from roadload.io.net import road_graph
    from roadload.routing import router as routing
    from roadload.sim.runner import VTypeCatalog, read_sumocfg, resolve_scenario

    for s in options.strategies:
        if s not in STRATEGIES:
            raise UserError(f"unknown strategy '{s}' (expected one of {', '.join(STRATEGIES)})")
    if not options.strategies:
        raise UserError("no strategy given")
    for d in options.demands:
        if d not in DEMAND_LEVELS:
            raise UserError(f"unknown demand level '{d}' (expected one of {', '.join(DEMAND_LEVELS)})")
    if not isinstance(options.replications, int) or options.replications < 1:
        raise UserError(f"--replications must be at least 1, got {options.replications}")
    if not isinstance(options.jobs, int) or options.jobs < 1:
        raise UserError(f"--jobs must be at least 1, got {options.jobs}")
    if options.end_s is not None and not options.end_s > 0:
        raise UserError(f"--end must be positive, got {options.end_s}")
    config = resolve_scenario(None if options.config is None else str(options.config)).resolve()
    files = read_sumocfg(config)
    end_s = options.end_s if options.end_s is not None else files.end_s
    if options.max_end_s is not None:
        if end_s is not None and not options.max_end_s >= end_s:
            raise UserError(f"--max-end ({_num(options.max_end_s)} s) is before the end of the "
                            f"simulation ({_num(end_s)} s)")
        if not options.max_end_s > 0:
            raise UserError(f"--max-end must be positive, got {options.max_end_s}")
    demands = tuple(options.demands)
    for d in demands:
        if not demand_file(config, d).is_file():
            raise UserError(f"demand level '{d}': no file {demand_file(config, d).name} next to {config}")
    od_path = Path(options.od_file) if options.od_file else od_file_for(config)
    pairs = read_od_pairs(od_path)
    catalog = VTypeCatalog(files.route_files + files.additional_files)
    graph = road_graph(files.net_file)
    stops = options.stop_model or routing.StopModel()
    static = {}
    for p in pairs:
        where = f"{od_path}: odPair '{p.id}'"
        if p.vtype not in catalog.defs:
            raise UserError(f"vType '{p.vtype}' is not defined in the scenario's files", where=where)
        params, reason = catalog(p.vtype)
        if params is None:
            raise UserError(f"vType '{p.vtype}' is {reason}: the fleet must be electric", where=where)
        for edge in (p.from_edge, p.to_edge):
            if edge not in graph.code_of:
                raise UserError(f"edge '{edge}' is not a normal edge of {files.net_file.name}", where=where)
        if end_s is not None and p.begin_s >= end_s:
            raise UserError(f"the first departure ({p.begin_s} s) is after the end of the "
                            f"simulation ({end_s} s)", where=where)
        late = p.departures()[p.departures() >= end_s] if end_s is not None else ()
        if len(late):
            log.warning("%s: %d departure(s) from %s s on are at or after the end (%s s), when "
                        "no more background traffic enters", where, len(late), _num(late[0]),
                        _num(end_s))
        d = catalog.defs[p.vtype]
        router = routing.Router(graph, d.attrs.get("vClass", "passenger"))
        try:
            short = router.route(p.from_edge, p.to_edge, routing.length_costs(graph))
        except UserError as exc:
            raise UserError(f"{exc}", where=where) from None
        key = (p.vtype, d.attrs.get("vClass", "passenger"))
        if key not in static:
            static[key] = routing.static_costs(graph, params, stops=stops,
                                               **speed_kwargs(d.attrs, d.where))
        eco = router.route(p.from_edge, p.to_edge, static[key])
        log.debug("odPair %s: shortest %d edges, eco-static %d edges", p.id, len(short.edges), len(eco.edges))
    last = max(p.departures()[-1] for p in pairs)
    max_end_s = options.max_end_s
    if max_end_s is None:
        max_end_s = (end_s if end_s is not None else last) + DEFAULT_OVERTIME_S
    tasks = []
    levels = demands or ("",)
    for demand in levels:
        for r in range(options.replications):
            for s in options.strategies:
                tasks.append(RunTask(len(tasks), str(config), demand,
                                     str(demand_file(config, demand)) if demand else "", r,
                                     options.seed + r, s, tuple(pairs), end_s, max_end_s,
                                     options.adaptation_interval_s, options.adaptation_weight,
                                     options.adaptation_steps, stops, options.backend))
    # smoother settings are checked here too, before anything runs
    routing.CostSmoother(np.zeros(1), options.adaptation_interval_s, options.adaptation_weight,
                         options.adaptation_steps)
    return Plan(options, config, files.net_file, pairs, levels, tasks)


def _num(x: float) -> str:
    return f"{x:g}"


# ------------------------------------------------------------------ one run
ENERGY_PARTS = ("traction", "regen", "aux", "friction_brake", "grade", "roll", "aero", "inertia")


def _run_task(task: RunTask) -> dict:
    """Run one simulation (in whatever process calls it) and return the fleet's trips.

    Returns a dict of plain values: ``index``, ``trips`` (one dict per fleet vehicle),
    ``status``, ``routing`` (counts of this run), ``end_time_s`` (when it stopped) and
    ``sumo_log`` (SUMO's messages).
    """
    from roadload.io.net import road_graph
    from roadload.sim.runner import RunOptions, VTypeCatalog, read_sumocfg, run

    files = read_sumocfg(Path(task.config))
    graph = road_graph(files.net_file)
    catalog = VTypeCatalog(files.route_files + files.additional_files)
    controller = FleetController(task, graph, catalog)
    sumo_args = ["--route-files", task.route_file] if task.route_file else []
    with tempfile.TemporaryDirectory(prefix="roadload-compare-") as tmp:
        result = run(RunOptions(config=task.config, end_s=task.end_s, seed=task.seed,
                                sumo_args=tuple(sumo_args), progress=False,
                                hooks=(controller,), backend=task.backend,
                                log_path=Path(tmp) / "sumo.log", max_end_s=task.max_end_s))
    meta, totals = result.listener.vehicle_totals()
    end = task.end_s if task.end_s is not None else math.inf
    base = {"demand": task.demand, "replication": task.replication, "seed": task.seed,
            "strategy": task.strategy}
    trips = []
    for i, m in enumerate(meta):
        rec = controller.records.get(m["vehicle_id"])
        if rec is None:
            continue
        done = m.get("status") == "arrived"
        trips.append(_trip(base, m["vehicle_id"], rec, depart_s=float(m["depart_s"]),
                           arrival_s=float(m["arrival_s"]) if done else math.nan,
                           distance_m=float(totals["distance_m"][i]),
                           energy={k: float(totals[f"{k}_j"][i]) / J_PER_WH
                                   for k in ("battery",) + ENERGY_PARTS},
                           teleports=int(totals["teleports"][i]), end_s=end))
    seen = {t["vehicle"] for t in trips}
    for vid in sorted(set(controller.records) - seen):  # added, never departed (no room)
        trips.append(_trip(base, vid, controller.records[vid], depart_s=math.nan,
                           arrival_s=math.nan, distance_m=0.0,
                           energy=dict.fromkeys(("battery",) + ENERGY_PARTS, 0.0),
                           teleports=0, end_s=end))
    unrouted = len(controller._schedule) - controller._next
    edges = result.listener.edges  # every EV's energy per edge, for the report's map
    used = np.flatnonzero((edges.traversals > 0) | (edges.distance_m > 0))
    measured = {"edge_id": [result.listener.edge_ids[i] for i in used],
                "battery_j": edges.battery_j[used], "distance_m": edges.distance_m[used],
                "traversals": edges.traversals[used]}
    return {"index": task.index, "trips": trips, "status": result.status, "edges": measured,
            "end_time_s": result.end_time_s, "sumo_log": result.sumo_log,
            "routing": {"demand": task.demand, "replication": task.replication,
                        "strategy": task.strategy, "routings": controller.routings,
                        "clamped_arcs": controller.clamped, "arcs_searched": controller.searched,
                        "routes_with_clamp": controller.routes_with_clamp,
                        "not_departed": unrouted + sum(math.isnan(t["depart_s"]) for t in trips),
                        "background_kept_out_after_end": controller.background_removed,
                        "run_end_s": result.end_time_s,
                        "measured_traversals": controller.measured_traversals(),
                        "edges_measured": controller.edges_measured()}}


def _trip(base: dict, vid: str, rec: dict, *, depart_s, arrival_s, distance_m, energy,
          teleports, end_s) -> dict:
    """One row of ``trips.csv``; ``completed`` = arrived before the run stopped,
    ``arrived_by_end`` = arrived before the configured end (what a run that stops there
    counts). ``paired`` is set later, over all runs (:mod:`roadload.compare.statistics`)."""
    done = bool(np.isfinite(arrival_s))
    return {**base, "od": rec["od"], "vehicle": vid, "planned_depart_s": rec["planned_depart_s"],
            "depart_s": depart_s, "arrival_s": arrival_s,
            "travel_time_s": arrival_s - depart_s if done else math.nan,
            "distance_m": distance_m, "energy_wh": energy["battery"],
            **{f"{k}_wh": energy[k] for k in ENERGY_PARTS},
            "completed": done, "arrived_by_end": done and arrival_s < end_s - 1e-6,
            "teleports": teleports, "route": rec["route"], "route_length_m": rec["route_length_m"]}


# ------------------------------------------------------------------ orchestration
@dataclass
class CompareResult:
    """What the runs gave: the fleet's trips (dicts, in a fixed order), the routing
    counts per run, how many runs were interrupted, and (task, SUMO's messages) per run."""

    plan: Plan
    trips: list
    routing: list
    partial_runs: int
    sumo_logs: list = field(default_factory=list)
    #: every run's electric vehicles' energy per edge, summed over the runs (edge id ->
    #: [battery J, distance m, traversals]): the report's map
    edges: dict = field(default_factory=dict)


def execute(p: Plan) -> CompareResult:
    """Run every task of the plan on the study engine (Dask) and collect the trips.

    ``options.jobs`` local worker processes, or the cluster at ``options.scheduler``
    (:class:`roadload.study.engine.Engine`). A run that fails stops the comparison with
    its message, after the others have finished: a comparison with a strategy missing
    in one replication would not be paired. Ctrl-C cancels the runs not yet finished.
    """
    from roadload.study.engine import Engine

    tasks = p.tasks
    labels = [f"{t.demand or 'config'}/r{t.replication}/{t.strategy}" for t in tasks]
    with Engine(p.options.jobs, p.options.scheduler, p.options.progress) as engine:
        outcomes = engine.run(_run_task, tasks, labels=labels)
    if engine.interrupted:
        raise KeyboardInterrupt
    failed = [o for o in outcomes if not o.ok]
    if failed:
        first = failed[0]
        raise UserError(f"{len(failed)} of {len(tasks)} simulations failed; the first, "
                        f"{labels[first.index]}: {first.error}")
    return collect(p, [o.value for o in outcomes])


def collect(p: Plan, results: list) -> CompareResult:
    """The :class:`CompareResult` of the dicts that :func:`_run_task` returned (any order)."""
    results = sorted(results, key=lambda r: r["index"])
    trips = [t for r in results for t in r["trips"]]
    order = {s: i for i, s in enumerate(STRATEGIES)}
    trips.sort(key=lambda t: (t["demand"], t["od"], order[t["strategy"]], t["replication"], t["vehicle"]))
    logs = [(p.tasks[r["index"]], r["sumo_log"]) for r in results]
    edges: dict = {}
    for r in results:
        e = r.get("edges") or {"edge_id": []}
        for k, eid in enumerate(e["edge_id"]):
            acc = edges.setdefault(eid, [0.0, 0.0, 0])
            acc[0] += float(e["battery_j"][k])
            acc[1] += float(e["distance_m"][k])
            acc[2] += int(e["traversals"][k])
    return CompareResult(p, trips, [r["routing"] for r in results],
                         sum(r["status"] != "complete" for r in results), logs, edges)
