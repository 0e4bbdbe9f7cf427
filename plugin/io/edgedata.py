"""The weight ``edgedata.xml`` gives SUMO's routers: ``routing_wh``.

``energy_wh`` (the measured battery energy of one traversal) cannot be routed on
directly: downhill edges regenerate and have negative energies, which SUMO's routers do
not handle (Dijkstra assumes weights of at least zero; a route came back with 22 edges,
revisiting junctions, where the plain one has 6), and edges nobody drove have no value,
for which duarouter takes the travel time in seconds instead.

``routing_wh`` is, for one vType (:func:`reference_vtype`), the cost that
:class:`roadload.routing.router.Router` searches on, split over the edges: the energy
(measured where vehicles drove, the static model elsewhere:
:func:`roadload.routing.router.measured_costs`) reduced by the potential
η_rec·m·g·z, which is never negative for the static cost and leaves the best routes as
they are, then divided between each normal edge and the internal edges (``via``) of
the connections into it (:func:`roadload.routing.router.element_weights`). Every
normal edge and every internal edge a connection passes gets a value, so that
duarouter never falls back to the travel time::

    duarouter -n NET --route-files TRIPS --weight-files edgedata.xml \\
              --weight-attribute routing_wh -o routes.xml

returns the routes that minimise the energy. A route's sum of ``routing_wh`` is its
energy minus η_rec·m·g·(z_D − z_O) (a constant of the OD pair) and minus the weights of
its origin and destination edges, so read energies from ``energy_wh``, not from
``routing_wh``.
"""

from __future__ import annotations

import logging
import math
from collections import Counter
from dataclasses import dataclass

import numpy as np

from roadload.errors import UserError
from roadload.physics.battery import J_PER_WH

log = logging.getLogger(__name__)

#: The edgeData attribute to route on (duarouter's ``--weight-attribute``).
ROUTING_ATTRIBUTE = "routing_wh"


@dataclass
class RoutingWeights:
    """``routing_wh`` of every normal and internal edge, for one vType.

    edge_wh : normal edge id -> weight [Wh]
    internal_wh : internal edge id -> weight [Wh]
    free_flow_s : normal edge id -> free-flow travel time of the vType [s] (the
        ``traveltime`` of edges without a measurement)
    """

    vtype: str
    edge_wh: dict
    internal_wh: dict
    free_flow_s: dict
    measured_edges: int
    static_edges: int
    clamped_arcs: int
    unplaced_arcs: int
    shared_internal: int

    def summary(self) -> dict:
        """``summary.json``'s ``edgedata`` block."""
        return {"routing_attribute": ROUTING_ATTRIBUTE, "vtype": self.vtype,
                "measured_edges": self.measured_edges, "static_edges": self.static_edges,
                "clamped_arcs": self.clamped_arcs, "unplaced_arcs": self.unplaced_arcs,
                "shared_internal_edges": self.shared_internal}


def reference_vtype(vtypes) -> str | None:
    """The vType ``routing_wh`` is computed for: the one with the most vehicles in the
    report (the first by id among equals); None without vehicles."""
    counts = Counter(str(v) for v in vtypes)
    if not counts:
        return None
    return min(counts, key=lambda k: (-counts[k], k))


def routing_weights(graph, vtype: str, params, attrs: dict, *, edge_ids, edges,
                    settings, wind_speed_mps: float = 0.0, wind_from_deg: float = 0.0,
                    stops=None) -> RoutingWeights:
    """``routing_wh`` for one vType on a network.

    Parameters
    ----------
    graph : roadload.routing.router.RoadGraph
    vtype, params, attrs
        The vType's id, :class:`roadload.physics.vehicle.VehicleParams` and XML attributes
        (``vClass``, ``maxSpeed``, ``speedFactor``).
    edge_ids, edges
        The run's edges and their :class:`roadload.physics.accounting.EdgeTable`
        (measured battery energy per traversal of an edge and the junction after it).
    settings, wind_speed_mps, wind_from_deg
        The run's model, for the static cost where nothing was measured.
    stops : roadload.routing.router.StopModel, optional
    """
    from roadload.io.vtypes import speed_kwargs
    from roadload.routing import router as routing

    vclass = attrs.get("vClass", "passenger")
    try:
        speed = speed_kwargs(attrs, f"vType '{vtype}'")
    except UserError as exc:  # (after the run: its reports are still written)
        log.warning("%s; routing_wh cruises at the speed limits", exc)
        speed = {}
    static = routing.static_costs(graph, params, settings, stops=stops or routing.StopModel(),
                                  wind_speed_mps=wind_speed_mps, wind_from_deg=wind_from_deg,
                                  **speed)
    measured_j = np.zeros(graph.n_edges)
    measured = np.zeros(graph.n_edges, dtype=bool)
    traversals = np.asarray(edges.traversals)
    for k, eid in enumerate(edge_ids):
        code = graph.code_of.get(eid)
        if code is not None and traversals[k] > 0:
            measured[code] = True
            measured_j[code] = edges.battery_j[k] / traversals[k]
    costs = routing.measured_costs(graph, static, measured_j, measured)
    arcs = routing.Router(graph, vclass)._arcs
    clamped = int((routing.reduced_arc_costs(graph, costs)[arcs] < 0).sum())
    w = routing.element_weights(graph, costs, vclass)
    free = routing.free_flow_time_costs(graph, **speed).edge_j
    return RoutingWeights(
        vtype, dict(zip(graph.edge_ids, (w.edge / J_PER_WH).tolist())),
        {k: v / J_PER_WH for k, v in w.internal.items()},
        dict(zip(graph.edge_ids, free.tolist())), int(measured.sum()),
        int(graph.n_edges - measured.sum()), clamped, w.unplaced_arcs, w.shared_internal)


def _num(x: float) -> str:
    """A weight with every digit that matters (``repr``), 0 as ``0``."""
    return "0" if x == 0 else repr(float(x))


def edge_lines(edges: dict, routing: RoutingWeights | None, quoteattr) -> list[str]:
    """The ``<edge>`` lines of the interval: the measured edges (``energy_wh``,
    ``wh_per_km``, ``traversals``, ``traveltime``, ``sampledSeconds``) and, with
    ``routing``, ``routing_wh`` on every normal edge (``traversals="0"`` and the
    free-flow ``traveltime`` where nothing was measured) and every internal edge."""
    rows = {}
    n = len(edges["edge_id"]) if edges else 0
    if n:
        used = np.flatnonzero(np.asarray(edges["traversals"]) > 0)
        for eid, trav, wh, wpk, time_s in zip(
                *(np.asarray(edges[c])[used].tolist() for c in (
                    "edge_id", "traversals", "wh_per_traversal", "wh_per_km", "time_s"))):
            rows[eid] = (f'energy_wh="{wh:.6f}" wh_per_km="{wpk:.4f}" traversals="{trav}" '
                         f'traveltime="{time_s / trav:.3f}" sampledSeconds="{time_s:.2f}"')
    if routing is None:
        return [f"        <edge id={quoteattr(e)} {a}/>\n" for e, a in rows.items()]
    out = []
    for eid in sorted(routing.edge_wh):
        rest = rows.get(eid)
        if rest is None:
            tt = routing.free_flow_s[eid]
            rest = f'traversals="0" traveltime="{tt:.3f}"' if math.isfinite(tt) else 'traversals="0"'
        out.append(f"        <edge id={quoteattr(eid)} {ROUTING_ATTRIBUTE}="
                   f"\"{_num(routing.edge_wh[eid])}\" {rest}/>\n")
    for eid in sorted(routing.internal_wh):
        out.append(f"        <edge id={quoteattr(eid)} {ROUTING_ATTRIBUTE}="
                   f"\"{_num(routing.internal_wh[eid])}\"/>\n")
    return out
