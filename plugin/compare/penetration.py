"""Eco-routing at traffic scale: a share of the configuration's own EVs, and en-route rerouting.

``roadload compare CFG --penetration 0,0.1,0.5,1 --reroute-period 0,60`` routes, in
each run, a share p of the configuration's own EV trips by the run's strategy (besides
the OD-file fleet, if any), and re-plans the routed vehicles' remaining routes every
S seconds. The other vehicles keep their routes from the files.

Which vehicles
--------------
Every EV trip of the route files (a ``<vehicle>`` or ``<trip>`` whose vType is
electric; :func:`route_file_evs`) draws a number u ∈ [0, 1) from a hash of the
replication's seed and its id (:func:`draw`). At penetration p the k = round(p·N)
trips with the smallest u are routed (:func:`threshold`): the same vehicles for every
strategy of a replication, another draw in each replication, and the routed sets of
the penetrations nested (the vehicles routed at 0.1 are routed at 0.5 too). Vehicles a
``<flow>`` of an electric vType creates (their ids are known only in the run) draw
the same way and are routed when their u is at most the threshold, so about a share p
of them. p = 0 routes nothing: the run is the configuration unchanged.

A chosen vehicle is routed when it enters the network (in the hook after its first
step, from the edge it is on, to the last edge of the route it was given), with the
strategy's costs at that time, and every rerouting period after that. Vehicles with
stops in their route are routed like the others (their stops are not kept as vias).

Rerouting
---------
With a period S > 0 each routed vehicle (OD-file fleet included) is re-planned at
depart + S, depart + 2S, ...: as SUMO's rerouting device with
``--device.rerouting.period S`` does, from the edge it is on (from the next edge of
its route while it crosses a junction: the connection is taken), with the strategy's
current weights (``fastest`` and ``eco-dynamic``: the measured costs so far, smoothed
as in :class:`roadload.routing.router.CostSmoother`; ``shortest`` and ``eco-static``
have fixed weights, so a re-plan finds the route it has). A vehicle on its last edge
or teleporting is not re-planned then. A new route is set only where it differs.

The searches (:class:`roadload.routing.search.DestinationTrees`) go to the destinations:
one reversed Dijkstra per destination and cost state serves every vehicle bound there.

The whole network
-----------------
With a penetration given, the run goes on past the end until every EV of the
configuration that departed by then has arrived (up to ``--max-end``), as it does for
the OD fleet, so that slow routes are not cut off; the per-vehicle results are in
``vehicles.csv`` and the statistics in :mod:`roadload.compare.network`.
"""

from __future__ import annotations

import hashlib
import heapq
import logging
import time
import xml.parsers.expat
from pathlib import Path

import numpy as np

from roadload.errors import UserError
from roadload.io.vtypes import parse_xml_file

log = logging.getLogger(__name__)

__all__ = ["NetworkRouting", "draw", "route_file_evs", "threshold"]


def draw(seed: int, vehicle_id: str) -> float:
    """The vehicle's number u ∈ [0, 1) in the replication with this seed (a hash: the
    same in every process and for every strategy)."""
    h = hashlib.blake2b(f"{int(seed)}\0{vehicle_id}".encode(), digest_size=8).digest()
    return int.from_bytes(h, "big") / 2.0 ** 64


def threshold(seed: int, ids, p: float) -> float:
    """The largest u routed at penetration ``p``: the round(p·N)-th smallest draw of the
    N ids; −1 (none) at p = 0 and 1 (all) at p = 1."""
    if p <= 0:
        return -1.0
    if p >= 1:
        return 1.0
    u = np.sort([draw(seed, v) for v in ids])
    k = int(round(p * len(u)))
    return float(u[k - 1]) if k >= 1 else -1.0


def route_file_evs(paths, is_electric) -> tuple[list[str], int, set]:
    """The EV trips of route files: the ids of the ``<vehicle>`` and ``<trip>`` elements
    whose ``type`` is electric (``is_electric(type_id)``), the number of ``<flow>``
    elements of an electric type, and those types. A missing ``type`` is SUMO's
    ``DEFAULT_VEHTYPE``."""
    ids, flows, types = [], 0, set()
    for path in paths:
        path = Path(path)
        parser = xml.parsers.expat.ParserCreate()
        found = []

        def start(name, attrs, found=found):
            if name in ("vehicle", "trip", "flow"):
                found.append((name, attrs.get("id", ""), attrs.get("type", "DEFAULT_VEHTYPE")))

        parser.StartElementHandler = start
        parse_xml_file(path, parser, "route file")
        for kind, vid, vtype in found:
            if is_electric(vtype):
                types.add(vtype)
                if kind == "flow":
                    flows += 1
                else:
                    ids.append(vid)
    return ids, flows, types


class NetworkRouting:
    """The penetration and rerouting part of a run's fleet hook.

    Called by :class:`roadload.compare.fleet.FleetController` at the end of every step,
    after the OD fleet is inserted; uses its costs (``fleet._costs``), routers and
    vType codes.

    Parameters
    ----------
    fleet : roadload.compare.fleet.FleetController
    task : roadload.compare.engine.RunTask
        ``penetration`` (None: no vehicle of the configuration is routed, and the run
        is not held for them), ``route_threshold`` (:func:`threshold`), ``seed``,
        ``reroute_period_s``.
    prefix : str
        The ids of the OD fleet's vehicles start with it.
    """

    def __init__(self, fleet, task, prefix: str):
        from roadload.routing.search import DestinationTrees

        self.fleet = fleet
        self.prefix = prefix
        self.graph = fleet.graph
        self.seed = task.seed
        self.penetration = task.penetration
        self.limit = task.route_threshold if task.penetration is not None else -1.0
        self.period = float(task.reroute_period_s or 0.0)
        self.trees = {code: DestinationTrees(r) for code, r in fleet._routers.items()}
        self.routed: dict[str, int] = {}       # vehicle -> vType code (chosen, departed)
        self.reroutes: dict[str, int] = {}     # vehicle -> routes changed after departure
        self._dest: dict[str, int] = {}        # vehicle -> destination edge code
        self._due: list = []                   # heap of (next re-plan [s], vehicle)
        self._gone: set[str] = set()           # arrived (their re-plans are dropped)
        self._in_flight: set[str] = set()      # the configuration's EVs on their way
        self.routings = 0                      # routes computed (departures and re-plans)
        self.changed = 0                       # ... that changed a vehicle's route
        self.unreachable = 0                   # ... that found no route (kept its own)
        self.cpu_s = 0.0                       # CPU time in this hook (its thread's) [s]
        self.clamped = 0
        self.searched = 0
        self.routes_with_clamp = 0

    @property
    def searches(self) -> int:
        return sum(t.searches for t in self.trees.values())

    def holds(self) -> bool:
        return bool(self._in_flight)

    def _chosen(self, vid: str) -> bool:
        return self.limit >= 0 and draw(self.seed, vid) <= self.limit

    def step(self, conn, listener, time_s: float) -> None:
        t0 = time.thread_time()

        fleet = self.fleet
        arrived = conn.arrived_ids() if (self._in_flight or self._due) else ()
        for vid in arrived:
            self._in_flight.discard(vid)
        if self._due:
            self._gone.update(v for v in arrived if v in self._dest)
        want = []  # (vehicle, code, at departure)
        if self.penetration is not None or self.period > 0:
            for vid in conn.departed_ids():
                if vid.startswith(self.prefix):
                    if self.period > 0 and vid in fleet.records:
                        self._dest[vid] = fleet.records[vid]["to_code"]
                        heapq.heappush(self._due, (time_s + self.period, vid))
                    continue
                slot = listener.slot_of(vid)
                if slot is None or self.penetration is None:
                    continue  # not an EV (not computed), or arrived in its first step
                self._in_flight.add(vid)
                code = fleet._vtype_code.get(listener.slot_vtypes([slot])[0])
                if code is not None and self._chosen(vid):
                    self.routed[vid] = code
                    want.append((vid, code, True))
                    if self.period > 0:
                        heapq.heappush(self._due, (time_s + self.period, vid))
        due = self._due
        while due and due[0][0] <= time_s + 1e-9:
            t, vid = heapq.heappop(due)
            if vid in self._gone:
                self._gone.discard(vid)
                continue
            code = self.routed.get(vid)
            if code is None:
                code = fleet._vtype_code[fleet.records[vid]["vtype"]]
            want.append((vid, code, False))
            heapq.heappush(due, (t + self.period, vid))
        if want:
            self._route(conn, want)
        self.cpu_s += time.thread_time() - t0

    def _route(self, conn, want) -> None:
        g = self.graph
        code_of = g.code_of
        by_code: dict[int, list] = {}
        for vid, code, first in want:
            try:
                edges, index, road = conn.route_state(vid)
            except UserError:
                continue  # (gone in between)
            if not road:
                continue  # teleporting
            if first:
                self._dest[vid] = code_of.get(edges[-1], -1)
            dest = self._dest.get(vid, -1)
            # on a junction: the connection is taken, re-plan from the next edge
            k = index + 1 if road.startswith(":") else index
            if k >= len(edges) or dest < 0 or edges[k] not in code_of:
                continue
            origin = code_of[edges[k]]
            if origin == dest:
                continue
            by_code.setdefault(code, []).append((vid, edges, index, k, origin, dest, first))
        for code, items in by_code.items():
            costs = self.fleet._costs(code)
            trees = self.trees[code]
            # the vehicle's own remaining route bounds its search (where it ends at the
            # destination)
            bounds = [trees.route_bound([code_of.get(e, -1) for e in edges[k:]], costs)
                      if edges[-1] == g.edge_ids[dest] else float("inf")
                      for vid, edges, index, k, origin, dest, first in items]
            paths = trees.routes([it[4] for it in items], [it[5] for it in items], costs, bounds)
            if self.fleet.strategy in ("fastest", "eco-dynamic"):
                n = len(self.fleet._routers[code].arcs)
                self.clamped += trees.clamped * len(items)
                self.searched += n * len(items)
                self.routes_with_clamp += len(items) if trees.clamped else 0
            for (vid, edges, index, k, origin, dest, first), path in zip(items, paths):
                self.routings += 1
                if path is None:
                    self.unreachable += 1
                    continue
                new = edges[index:k] + tuple(g.edge_ids[c] for c in path)
                if new == edges[index:]:
                    continue
                conn.set_route(vid, new)
                self.changed += 1
                if not first:
                    self.reroutes[vid] = self.reroutes.get(vid, 0) + 1
