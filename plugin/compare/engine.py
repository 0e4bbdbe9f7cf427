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

With ``penetrations`` a share of the configuration's own EV trips is routed as well, and
with ``reroute_periods_s`` the routed vehicles are re-planned on the way
(:mod:`roadload.compare.penetration`); each (demand level, penetration, reroute period)
is a *case*, named in the ``demand`` of the fleet's rows, and the configuration's EVs
come back as ``vehicles`` (:mod:`roadload.compare.network`).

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
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from roadload.compare.fleet import FLEET_PREFIX, STRATEGIES, FleetController
from roadload.compare.od import ODPair, od_file_for, read_od_pairs
from roadload.compare.penetration import route_file_evs, threshold
from roadload.errors import UserError
from roadload.io.sumo_tools import check_sumo_options
from roadload.io.vtypes import speed_kwargs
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
    sumo_args: tuple = ()            # SUMO's own options, for every run (checked by plan)
    penetrations: tuple | None = None  # shares of the configuration's EV trips routed
    reroute_periods_s: tuple = (0.0,)  # re-plan every S s (0: at departure only)
    limits: str = "off"              # "enforce": drivetrain limits in traffic (roadload.sim.limits)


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
    sumo_args: tuple                 # SUMO's own options (after roadload's)
    level: str = ""                  # the demand level ("" for the configuration's files)
    penetration: float | None = None  # share of the configuration's EV trips routed
    route_threshold: float = -1.0    # ... those whose draw is at most this
    reroute_period_s: float = 0.0    # re-plan every S s (0: at departure only)
    route_vtypes: tuple = ()         # the configuration's electric vTypes (penetration)
    shared: bool = False             # p = 0 without a fleet: one run serves every strategy
    limits: str = "off"


@dataclass
class Plan:
    """A checked comparison: the runs to do, in a fixed order."""

    options: CompareOptions
    config: Path
    net_file: Path
    pairs: list
    demands: tuple
    tasks: list
    cases: list = field(default_factory=list)  # (label, level, penetration, reroute period)
    routed_trips: dict = field(default_factory=dict)  # level -> EV trips that can be routed
    multi: bool = False              # cases beyond the demand levels (penetration, rerouting)


def plan(options: CompareOptions) -> Plan:
    """Check every input and list the runs; nothing is simulated yet.

    Raises
    ------
    UserError
        An unknown strategy or demand level, ``replications`` or ``jobs`` below 1, a
        missing file, an unknown vType, an OD pair without a route for its vType, a
        ``max_end_s`` before the end, a penetration outside [0, 1], a negative reroute
        period, or (with penetrations) route files without EV trips.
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
    check_sumo_options(options.sumo_args, own=_own_sumo_options(options))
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
    network = options.penetrations is not None
    periods = tuple(float(x) for x in (options.reroute_periods_s or (0.0,)))
    for period in periods:
        if not (period >= 0 and math.isfinite(period)):
            raise UserError(f"--reroute-period must be a number of seconds >= 0, got {_num(period)}")
    if network:
        if not options.penetrations:
            raise UserError("--penetration: no share given")
        for share in options.penetrations:
            if not 0.0 <= share <= 1.0:
                raise UserError(f"--penetration must be a share in [0, 1], got {_num(share)}")
    no_od = options.od_file is not None and str(options.od_file).lower() == "none"
    od_path = Path(options.od_file) if options.od_file and not no_od else od_file_for(config)
    if no_od or (network and options.od_file is None and not od_path.is_file()):
        pairs = []  # penetration alone: no OD fleet
        if not network:
            raise UserError("--od none without --penetration: there is nothing to route")
    else:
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
    last = max((p.departures()[-1] for p in pairs), default=0.0)
    max_end_s = options.max_end_s
    if max_end_s is None and (end_s is not None or pairs):
        max_end_s = (end_s if end_s is not None else last) + DEFAULT_OVERTIME_S
    tasks = []
    levels = demands or ("",)
    routable, route_vtypes = _routable_trips(config, files, levels, graph) if network else ({}, {})
    multi = network or periods != (0.0,)
    cases = [(case_label(level, share, period, multi), level, share, period)
             for level in levels for share in (options.penetrations if network else (None,))
             for period in periods]
    shared_done = set()
    thresholds = {}
    for label, level, share, period in cases:
        for r in range(options.replications):
            seed = options.seed + r
            # p = 0 without an OD fleet routes nothing: one run serves every strategy and period
            shared = network and share == 0 and not pairs
            if shared:
                if (level, r) in shared_done:
                    continue
                shared_done.add((level, r))
            if network and (level, r, share) not in thresholds:
                thresholds[(level, r, share)] = threshold(seed, routable[level][0], share)
            for s in options.strategies[:1] if shared else options.strategies:
                tasks.append(RunTask(len(tasks), str(config), label,
                                     str(demand_file(config, level)) if level else "", r,
                                     seed, s, tuple(pairs), end_s, max_end_s,
                                     options.adaptation_interval_s, options.adaptation_weight,
                                     options.adaptation_steps, stops, options.backend,
                                     tuple(options.sumo_args),
                                     level=level, penetration=share,
                                     route_threshold=thresholds.get((level, r, share), -1.0),
                                     reroute_period_s=0.0 if shared else period,
                                     route_vtypes=route_vtypes.get(level, ()), shared=shared,
                                     limits=options.limits))
    # smoother settings are checked here too, before anything runs
    routing.CostSmoother(np.zeros(1), options.adaptation_interval_s, options.adaptation_weight,
                         options.adaptation_steps)
    return Plan(options, config, files.net_file, pairs,
                tuple(c[0] for c in cases) if multi else levels, tasks, cases,
                {level: len(ids) + flows for level, (ids, flows) in routable.items()}, multi)


def _own_sumo_options(options: CompareOptions) -> dict:
    """The SUMO options that compare sets itself in every run (refused after ``--``)."""
    own = {"seed": "roadload compare gives each replication its own seed (its --seed)",
           "end": "roadload compare ends the runs itself (its --end and --max-end)"}
    if options.demands:
        own["route-files"] = "roadload compare takes the route files of --demand"
    return own


def _num(x: float) -> str:
    return f"{x:g}"


def case_label(level: str, penetration: float | None, period_s: float, multi: bool) -> str:
    """The name of one case of the comparison: the demand level, and with a penetration
    or rerouting its share and period ("(config) p=0.5 reroute=60s")."""
    if not multi:
        return level
    text = level or "(config)"
    if penetration is not None:
        text += f" p={penetration:g}"
    return text + f" reroute={period_s:g}s"


def _routable_trips(config: Path, files, levels, graph) -> tuple[dict, dict]:
    """Per demand level: (EV trip ids, EV flows) of its route files, and their vTypes;
    a level without any EV trip is an error."""
    from roadload.sim.runner import VTypeCatalog

    trips, vtypes = {}, {}
    for level in levels:
        rfiles = (demand_file(config, level),) if level else tuple(files.route_files)
        catalog = VTypeCatalog(rfiles + tuple(files.additional_files))
        ids, flows, types = route_file_evs(
            rfiles, lambda t: t in catalog.defs and catalog.defs[t].electric)
        if not ids and not flows:
            raise UserError("--penetration: no EV trips to route (no <vehicle>, <trip> or <flow> "
                            "of an electric vType)", where=", ".join(str(f) for f in rfiles) or str(config))
        for t in types:
            catalog(t)  # a broken electric vType fails here, before anything runs
        trips[level] = (ids, flows)
        vtypes[level] = tuple(sorted(types))
    return trips, vtypes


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
    own = (Path(task.route_file),) if task.route_file else ()
    catalog = VTypeCatalog(files.route_files + own + files.additional_files)
    controller = FleetController(task, graph, catalog)
    sumo_args = (["--route-files", task.route_file] if task.route_file else []) + list(task.sumo_args)
    cpu0 = time.process_time()
    with tempfile.TemporaryDirectory(prefix="roadload-compare-") as tmp:
        result = run(RunOptions(config=task.config, end_s=task.end_s, seed=task.seed,
                                sumo_args=tuple(sumo_args), progress=False,
                                hooks=(controller,), backend=task.backend,
                                log_path=Path(tmp) / "sumo.log", max_end_s=task.max_end_s,
                                limits=task.limits))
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
                "battery_j": edges.battery_j[used].tolist(), "distance_m": edges.distance_m[used].tolist(),
                "traversals": edges.traversals[used].tolist()}  # (JSON: the store of runs)
    net = controller.network
    vehicles = _network_vehicles(task, meta, totals, net, end) if task.penetration is not None else []
    extra = {}
    if net is not None:
        # the routing of the configuration's vehicles and the re-plans
        extra = {"network_routings": net.routings, "routes_changed": net.changed,
                 "no_route_found": net.unreachable, "searches": net.searches}
        controller.clamped += net.clamped
        controller.searched += net.searched
        controller.routes_with_clamp += net.routes_with_clamp
    return {"index": task.index, "trips": trips, "status": result.status, "edges": measured,
            "end_time_s": result.end_time_s, "sumo_log": result.sumo_log,
            "vehicles": vehicles,
            # (timings: for bench/bench_penetration.py, never in a report, which would then
            # depend on the clock)
            "timing": {"wall_s": result.wall_s, "cpu_s": time.process_time() - cpu0,
                       "routing_cpu_s": net.cpu_s if net is not None else 0.0},
            "routing": {"demand": task.demand, "replication": task.replication,
                        "strategy": task.strategy, "routings": controller.routings,
                        "clamped_arcs": controller.clamped, "arcs_searched": controller.searched,
                        "routes_with_clamp": controller.routes_with_clamp,
                        "not_departed": unrouted + sum(math.isnan(t["depart_s"]) for t in trips),
                        "background_kept_out_after_end": controller.background_removed,
                        "run_end_s": result.end_time_s,
                        "measured_traversals": controller.measured_traversals(),
                        "edges_measured": controller.edges_measured(), **extra}}


def _network_vehicles(task: RunTask, meta, totals, net, end_s: float) -> list:
    """One row per EV of the configuration (not the OD fleet) that departed in the run."""
    rows = []
    base = {"demand": task.level or "(config)", "penetration": task.penetration,
            "reroute_period_s": task.reroute_period_s, "replication": task.replication,
            "seed": task.seed, "strategy": task.strategy}
    routed = net.routed if net is not None else {}
    reroutes = net.reroutes if net is not None else {}
    for i, m in enumerate(meta):
        vid = m["vehicle_id"]
        if vid.startswith(FLEET_PREFIX):
            continue
        done = m.get("status") == "arrived"
        arrival = float(m["arrival_s"]) if done else math.nan
        depart = float(m["depart_s"])
        rows.append({**base, "vehicle": vid, "vtype": m.get("vtype", ""),
                     "routed": vid in routed, "depart_s": depart, "arrival_s": arrival,
                     "travel_time_s": arrival - depart if done else math.nan,
                     "distance_m": float(totals["distance_m"][i]),
                     "energy_wh": float(totals["battery_j"][i]) / J_PER_WH,
                     "teleports": int(totals["teleports"][i]), "completed": done,
                     "arrived_by_end": done and arrival < end_s - 1e-6,
                     "reroutes": reroutes.get(vid, 0)})
    return rows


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
    interrupted: bool = False        # Ctrl-C: the runs below were not run
    runs_not_run: int = 0
    vehicles: list = field(default_factory=list)  # the configuration's EVs (--penetration)
    #: every run's electric vehicles' energy per edge, summed over the runs (edge id ->
    #: [battery J, distance m, traversals]): the report's map
    edges: dict = field(default_factory=dict)


def execute(p: Plan, store=None) -> CompareResult:
    """Run every task of the plan on the study engine (Dask) and collect the trips.

    ``options.jobs`` local worker processes, or the cluster at ``options.scheduler``
    (:class:`roadload.study.engine.Engine`). A run that fails stops the comparison with
    its message, after the others have finished: a comparison with a strategy missing
    in one replication would not be paired.

    ``store``: a folder (compare's ``--out``) whose store of finished runs
    (:mod:`roadload.study.store`, as ``roadload sweep``'s) is read first and written as
    each run finishes: the runs stored there are not run again. Ctrl-C cancels the runs
    not yet finished and returns what finished (:attr:`CompareResult.interrupted`);
    without a store it raises KeyboardInterrupt.
    """
    from roadload.study.engine import Engine

    labels = [f"{t.demand or 'config'}/r{t.replication}/{t.strategy}" for t in p.tasks]
    results, todo = {}, []
    files = _input_files(p) if store is not None else ""
    for t in p.tasks:
        got = stored_run(store, t, files) if store is not None else None
        if got is None:
            todo.append(t)
        else:
            results[t.index] = got
    if results:
        log.info("%d of %d runs are stored from before; running the other %d",
                 len(results), len(p.tasks), len(todo))

    def finished(outcome):
        if outcome.ok and store is not None:
            store_run(store, todo[outcome.index], outcome.value, files)

    with Engine(p.options.jobs, p.options.scheduler, p.options.progress) as engine:
        outcomes = engine.run(_run_task, todo, labels=[labels[t.index] for t in todo],
                              on_result=finished, done=len(results))
    if engine.interrupted and store is None:
        raise KeyboardInterrupt
    failed = [o for o in outcomes if not o.ok]
    if failed and not engine.interrupted:
        first = failed[0]
        raise UserError(f"{len(failed)} of {len(p.tasks)} simulations failed; the first, "
                        f"{labels[todo[first.index].index]}: {first.error}")
    results.update((todo[o.index].index, o.value) for o in outcomes if o.ok)
    result = collect(p, list(results.values()))
    result.interrupted = engine.interrupted
    result.runs_not_run = len(p.tasks) - len(results)
    return result


# ------------------------------------------------------------------ the store of runs
#: Metadata key of a stored compare run (:mod:`roadload.study.store`).
STORE_META_KEY = b"roadload.compare.run"
#: Version of a run's key; change it when a run's meaning changes for the same task.
STORE_KEY_VERSION = 1


def _input_files(p: Plan) -> str:
    """A hash of the contents of the files that the runs read: the configuration, its
    network, route and additional files, and the demand levels' route files."""
    from roadload.sim.runner import read_sumocfg
    from roadload.study.store import files_digest

    f = read_sumocfg(p.config)
    demand = [demand_file(p.config, d) for d in p.demands if d]
    return files_digest([p.config, f.net_file, *f.route_files, *f.additional_files, *demand])


def task_key(task: RunTask, files: str = "") -> str:
    """The store's key of a run: every field of its task but its place in the plan, and
    the hash of the files it reads (:func:`_input_files`)."""
    from dataclasses import asdict

    from roadload.study.store import run_key

    fields = asdict(task)
    del fields["index"]
    if not fields["sumo_args"]:
        del fields["sumo_args"]
    return run_key({"v": STORE_KEY_VERSION, "files": files, **fields})


def store_run(out, task: RunTask, value: dict, files: str = "") -> None:
    """Write what :func:`_run_task` returned into the store of ``out``."""
    import pandas as pd

    from roadload.study import store

    info = {k: v for k, v in value.items() if k not in ("trips", "index")}
    store.save(out, task_key(task, files), pd.DataFrame(value["trips"]), info, STORE_META_KEY)


def stored_run(out, task: RunTask, files: str = "") -> dict | None:
    """A run of the store of ``out`` as :func:`_run_task` returned it, or None."""
    from roadload.study import store

    got = store.load(out, task_key(task, files), STORE_META_KEY)
    if got is None:
        return None
    frame, info = got
    info.pop("key", None)
    return {**info, "index": task.index, "trips": frame.to_dict(orient="records")}


def collect(p: Plan, results: list) -> CompareResult:
    """The :class:`CompareResult` of the dicts that :func:`_run_task` returned (any order)."""
    results = sorted(results, key=lambda r: r["index"])
    trips = [t for r in results for t in r["trips"]]
    order = {s: i for i, s in enumerate(STRATEGIES)}
    trips.sort(key=lambda t: (t["demand"], t["od"], order[t["strategy"]], t["replication"], t["vehicle"]))
    logs = [(p.tasks[r["index"]], r["sumo_log"]) for r in results]
    vehicles = []
    for r in results:
        task = p.tasks[r["index"]]
        rows = r.get("vehicles", [])
        if task.shared:  # p = 0 without a fleet: the same run for every strategy and period
            periods = sorted({c[3] for c in p.cases if c[1] == task.level and c[2] == 0})
            rows = [{**v, "strategy": s, "reroute_period_s": period}
                    for s in p.options.strategies for period in periods for v in rows]
        vehicles.extend(rows)
    vehicles.sort(key=lambda v: (v["demand"], v["penetration"], v["reroute_period_s"],
                                 order[v["strategy"]], v["replication"], v["vehicle"]))
    edges: dict = {}
    for r in results:
        e = r.get("edges") or {"edge_id": []}
        for k, eid in enumerate(e["edge_id"]):
            acc = edges.setdefault(eid, [0.0, 0.0, 0])
            acc[0] += float(e["battery_j"][k])
            acc[1] += float(e["distance_m"][k])
            acc[2] += int(e["traversals"][k])
    return CompareResult(p, trips, [r["routing"] for r in results],
                         sum(r["status"] != "complete" for r in results), logs, vehicles=vehicles,
                         edges=edges)
