"""The fleet in the simulation: a listener hook that routes and inserts it.

:class:`FleetController` is a hook of the road-load listener
(:mod:`roadload.sim.listener`, run by :func:`roadload.sim.runner.run`). At each
departure time it routes the vehicle on the network graph (:mod:`roadload.routing.router`)
with the cost of the run's strategy, inserts it over the connection with a one-edge
route and then sets the whole route, all through the adapter
(:class:`roadload.sim.adapter.Connection`: ``add_route``, ``add_vehicle``,
``set_route``). SUMO's ``findRoute`` with an effort mode is not used: it ignores
efforts (SUMO issue #16792).

Strategies
----------
``shortest``
    Least SUMO length (edges plus internal lanes).
``fastest``
    Least travel time as SUMO's rerouting device estimates it: the free-flow time,
    replaced by the travel times measured in the running simulation and smoothed the
    same way as the energies below.
``eco-static``
    Least static energy (:func:`roadload.routing.router.static_costs`: cruising over the 3-D
    road at the speed limit, plus the expected stops).
``eco-dynamic``
    Least energy as measured by the plugin on each edge in recent traffic, smoothed
    like SUMO's rerouting device smooths edge speeds (adaptation interval, weight or
    steps; :class:`roadload.routing.router.CostSmoother`); the static energy where there is no
    measurement yet. Measurements come from the vehicles of the routed vType only.

Running past the end
--------------------
The fleet keeps the simulation going (:meth:`FleetController.holds_simulation`, which
:func:`roadload.sim.runner.run` asks before every step): while a fleet vehicle is still
to depart or on its way, the runner steps on, even when no other vehicle is expected
(a configuration whose route files hold only vTypes) and past the configured end, up to
the run's ``max_end_s``. The background traffic stays as configured: from the end on,
no background vehicle enters the network (those waiting to depart, and any loaded
later, are removed before they enter; a ``<flow>`` creates its vehicles as it inserts
them, so those are removed after their first step). The background vehicles already
on the road drive on.
"""

from __future__ import annotations

import numpy as np

from roadload.io.vtypes import speed_kwargs

STRATEGIES = ("shortest", "fastest", "eco-static", "eco-dynamic")
#: Prefix of the ids of the fleet vehicles (and of their routes).
FLEET_PREFIX = "fleet."


class FleetController:
    """A listener hook that routes and inserts the fleet and keeps the measured costs.

    Called as ``hook(listener, time_s)`` at the end of every step. It measures complete
    edge traversals (:class:`roadload.routing.router.TraversalMeter`) of every vehicle for the
    travel times and of the fleet's vTypes for the energies, folds them into the
    smoothed costs every adaptation interval, and inserts the vehicles that depart in
    the next step on the route of the run's strategy.

    Parameters
    ----------
    task : roadload.compare.engine.RunTask
        The run: strategy, OD pairs, smoothing, stop model, ``end_s`` (the configured
        end, None for none: from then on no background vehicle enters).
    graph : roadload.routing.router.RoadGraph
    catalog : roadload.sim.runner.VTypeCatalog
    """

    def __init__(self, task, graph, catalog):
        from roadload.routing import router as routing

        self.task = task
        self.end_s = task.end_s
        self.background_removed = 0  # background vehicles kept out after the end
        self._in_flight: set[str] = set()  # fleet vehicles added and not yet arrived
        self._past_end = False
        self.graph = graph
        self.routing = routing
        self.strategy = task.strategy
        self.records: dict[str, dict] = {}
        self.clamped = 0
        self.searched = 0
        self.routings = 0
        self.routes_with_clamp = 0
        self._schedule = sorted(
            (float(t), p.id, k, p) for p in task.pairs for k, t in enumerate(p.departures()))
        self._next = 0
        self._routers = {}
        self._static = {}
        self._booked = {}
        self._vtype_code = {}
        # the OD fleet's vTypes and, with a penetration, the configuration's electric ones
        for vtype in [p.vtype for p in task.pairs] + list(task.route_vtypes):
            if vtype in self._vtype_code:
                continue
            params, _ = catalog(vtype)
            d = catalog.defs[vtype]
            vclass = d.attrs.get("vClass", "passenger")
            code = len(self._vtype_code)
            self._vtype_code[vtype] = code
            self._routers[code] = routing.Router(graph, vclass)
            st = routing.static_costs(graph, params, stops=task.stop_model, **speed_kwargs(d.attrs, d.where))
            self._static[code] = st
            self._booked[code] = routing.booked_static_costs(graph, st, graph.arc_mask(vclass))
        self._length = routing.length_costs(graph)
        self._free = routing.free_flow_time_costs(graph)
        booked_time = routing.booked_static_costs(graph, self._free)
        smooth = dict(interval_s=task.adaptation_interval_s, weight=task.adaptation_weight,
                      steps=task.adaptation_steps)
        self._time_smoother = routing.CostSmoother(booked_time, **smooth)
        self._energy_smoothers = {c: routing.CostSmoother(b, **smooth) for c, b in self._booked.items()}
        self._time_meter = routing.TraversalMeter(graph.n_edges)
        self._energy_meters = {c: routing.TraversalMeter(graph.n_edges) for c in self._booked}
        self._slot_type = np.full(256, -1, dtype=np.int64)
        self._edge_map = None
        self._next_update = None
        self._costs_cache = {}
        self.network = None
        if task.penetration is not None or task.reroute_period_s > 0:
            from roadload.compare.penetration import NetworkRouting

            self.network = NetworkRouting(self, task, FLEET_PREFIX)

    # -- measurements
    def _measure(self, listener, time_s: float) -> None:
        table = listener.table
        if self._edge_map is None:
            self._edge_map = np.array([self.graph.code_of.get(e, -1) for e in listener.edge_ids], dtype=np.int64)
        slots = np.flatnonzero(table.active[: table.capacity] & (table.steps[: table.capacity] >= 1))
        if len(slots) == 0:
            return
        if len(self._slot_type) < table.capacity:
            self._slot_type = np.concatenate([self._slot_type, np.full(table.capacity - len(self._slot_type), -1)])
        new = slots[table.steps[slots] == 1]
        if len(new):
            # the vType of a vehicle is read once, in its first counted step
            self._slot_type[new] = [self._vtype_code.get(t, -1) for t in listener.slot_vtypes(new)]
        booked = table.edge[slots]
        edge = np.where(booked >= 0, self._edge_map[np.maximum(booked, 0)], -1)
        args = (edge, table.battery_j[slots], table.driving_s[slots], table.steps[slots], table.teleports[slots])
        self._time_meter.step(slots, *args)
        types = self._slot_type[slots]
        for code, meter in self._energy_meters.items():
            mine = types == code
            if mine.any():
                meter.step(slots[mine], *(a[mine] for a in args))
        if self._next_update is None:
            self._next_update = time_s + self.task.adaptation_interval_s
        if time_s >= self._next_update - 1e-9:
            m = self._time_meter
            self._time_smoother.update(m.time_sum_s, m.count)
            m.reset_interval()
            for code, meter in self._energy_meters.items():
                self._energy_smoothers[code].update(meter.energy_sum_j, meter.count)
                meter.reset_interval()
            self._costs_cache = {}
            self._next_update += self.task.adaptation_interval_s

    def _costs(self, code: int):
        r = self.routing
        if self.strategy == "shortest":
            return self._length
        if self.strategy == "eco-static":
            return self._static[code]
        key = (self.strategy, code)
        if key not in self._costs_cache:
            if self.strategy == "fastest":
                self._costs_cache[key] = r.dynamic_arc_costs(self.graph, self._free, self._time_smoother.values)
            else:
                self._costs_cache[key] = r.dynamic_arc_costs(self.graph, self._static[code],
                                                             self._energy_smoothers[code].values)
        return self._costs_cache[key]

    def measured_traversals(self) -> int:
        """Complete traversals measured for the costs of this run's strategy."""
        if self.strategy == "fastest":
            return self._time_meter.completed
        if self.strategy == "eco-dynamic":
            return sum(m.completed for m in self._energy_meters.values())
        return 0

    def edges_measured(self) -> int:
        """Edges whose smoothed cost has taken in at least one measurement."""
        if self.strategy == "fastest":
            return int(np.sum(self._time_smoother.values != self._time_smoother.initial))
        if self.strategy == "eco-dynamic":
            return int(max((np.sum(sm.values != sm.initial) for sm in self._energy_smoothers.values()),
                           default=0))
        return 0

    def holds_simulation(self) -> bool:
        """Fleet vehicles are still to depart or on their way (the runner steps on)."""
        return (self._next < len(self._schedule) or bool(self._in_flight)
                or (self.network is not None and self.network.holds()))

    # -- the hook
    def __call__(self, listener, time_s: float) -> None:
        conn = listener.conn
        self._measure(listener, time_s)
        if self._in_flight:
            self._in_flight.difference_update(conn.arrived_ids())
        if self.end_s is not None and conn.time_s() >= self.end_s - 1e-9 and self.holds_simulation():
            self._keep_background_out(conn)  # the run goes on past the end for the fleet
        dt = listener.dt_s
        while self._next < len(self._schedule) and self._schedule[self._next][0] <= time_s + dt + 1e-9:
            t, od, k, p = self._schedule[self._next]
            self._next += 1
            code = self._vtype_code[p.vtype]
            res = self._routers[code].route(p.from_edge, p.to_edge, self._costs(code))
            self.routings += 1
            if self.strategy in ("fastest", "eco-dynamic"):
                self.clamped += res.clamped_arcs
                self.searched += res.arcs_searched
                self.routes_with_clamp += res.clamped_arcs > 0
            vid = f"{FLEET_PREFIX}{od}.{k}"
            conn.add_route(vid + ".r", [p.from_edge])
            conn.add_vehicle(vid, vid + ".r", p.vtype)
            conn.set_route(vid, res.edges)
            self._in_flight.add(vid)
            self.records[vid] = {"od": od, "index": k, "planned_depart_s": t,
                                 "route": " ".join(res.edges),
                                 "route_length_m": self.graph.route_length_m(res.edges),
                                 "vtype": p.vtype, "to_code": self.graph.code_of[p.to_edge]}
        if self.network is not None:
            self.network.step(conn, listener, time_s)

    def _keep_background_out(self, conn) -> None:
        """From the configured end on, no background vehicle enters: remove those
        waiting (at the end) and those loaded since (every step after it)."""
        ids = conn.loaded_ids() if self._past_end else conn.waiting_ids()
        self._past_end = True
        gone = [v for v in ids if not v.startswith(FLEET_PREFIX)]
        if gone:
            conn.remove_vehicles(gone)
            self.background_removed += len(gone)
