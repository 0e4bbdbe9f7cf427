"""Energy-aware routing on a SUMO network: edge energy costs, a potential, Dijkstra.

The graph
---------
A SUMO route is a sequence of normal edges; a vehicle may go from edge A to edge B only
where the network has a *lane connection* from a lane of A to a lane of B, and only if
the from-lane, the to-lane and the internal (``:junction``) lanes of that connection all
allow the vehicle's class. :class:`RoadGraph` is that graph: one node per normal edge,
one *arc* per lane connection (several connections between the same two edges are
merged into the cheapest one when a cost matrix is built). It is built from the
network's tables (:class:`NetworkTables`, :meth:`RoadGraph.from_tables`), which the I/O
layer's one reader of ``.net.xml`` gives (:func:`roadload.io.net.road_graph`); everything
here is NumPy and :mod:`scipy.sparse.csgraph`. Nothing here parses files or imports
sumolib, libsumo or traci.

Costs
-----
An arc A→B carries what it takes to get from the end of A to the end of B: the
*junction chain* (the internal lanes of the connection, from the last point of A to the
first point of B), the expected *stop penalty* at that junction, and edge B itself. A
route's cost is the cost of its first edge plus the costs of its arcs.

*Static energy* (:func:`static_costs`): cruising at ``min(speed limit, vType maxSpeed)``
over the 3-D lane shape, with the road-load model (:func:`roadload.physics.step.evaluate_step`
with zero acceleration, one call for every piece of every edge and junction at once).
The stop penalty at a junction is documented in :class:`StopModel`.

*Dynamic energy* (:class:`CostSmoother`): the battery energy the plugin measured per
complete traversal of each edge in recent traffic (:class:`TraversalMeter`), smoothed
over time as SUMO's rerouting device smooths edge speeds, falling back to the static
cost where nothing was measured yet. The plugin books a step on an internal junction
lane on the normal edge before it (:func:`roadload.physics.accounting.accounting_edges`), so a
measured edge cost covers the edge and the junction after it, whatever the turn; the
dynamic arc A→B costs what was measured on B (:func:`dynamic_arc_costs`), and its
static fallback is B plus the mean junction cost over B's exits
(:func:`booked_static_costs`).

The potential and the proof
---------------------------
Energy can be negative downhill (regeneration), and it is *not* clamped to zero: a
clamp overstates the cost of every route with a descent and biases the choice (NREL
RouteE-Compass does clamp; see its issue #75). Dijkstra needs non-negative weights,
so the search runs on reduced costs with the potential

    φ(e) = η_rec · m · g · z_end(e)        (z_end: elevation of the last point of edge e)

    c'(A→B) = c(A→B) − (φ(B) − φ(A)).

Along any route from O to D the reduced costs sum to the true cost minus
φ(D) − φ(O), a constant for the OD pair, so the optimum is unchanged.

**Claim.** For the static cost, c'(A→B) ≥ 0 for every arc, provided that

1. the air speed along the vehicle is not negative, u = v + w_head ≥ 0 (no tail wind
   faster than the vehicle), so the aerodynamic force is ≥ 0;
2. the rolling coefficient is ≥ 0 (so F_roll = μ·m·g·cos θ ≥ 0, |θ| < 90°);
3. 0 < η_prop ≤ 1 and 0 < η_rec ≤ 1 (:class:`roadload.physics.vehicle.VehicleParams` enforces both);
4. the auxiliary power is ≥ 0;
5. the stop penalty is ≥ 0 (it is, see :class:`StopModel`);
6. φ uses the model's own g and the vehicle's mass m (not m + m_rot: cruising at
   constant speed has no inertia term).

*Proof.* The arc's chain of points runs continuously from the end of A to the end of B
(the chain's first and last z are taken from A's and B's lanes), so its pieces' height
gains Δz_i add up to z_end(B) − z_end(A). It is enough to show that every piece i, of
3-D length s_i, costs E_i ≥ η_rec·m·g·Δz_i. At constant speed v > 0 the wheel energy is
W_i = (F_roll + F_aero)·s_i + m·g·sin θ_i·s_i = R_i·s_i + m·g·Δz_i with R_i ≥ 0 by (1)
and (2) (eqs 36–39 of the chapter, exact forms of MODEL-NOTES). The battery energy
(:func:`roadload.physics.battery.battery_power`) is, with t_i = s_i/v and P_aux ≥ 0 (4):

* W_i ≥ 0: E_i = W_i/η_prop + P_aux·t_i ≥ W_i. If Δz_i ≤ 0 then
  η_rec·m·g·Δz_i ≤ 0 ≤ E_i. If Δz_i > 0 then W_i ≥ m·g·Δz_i ≥ η_rec·m·g·Δz_i (3).
* W_i < 0: the regenerated part is capped, so E_i = η_rec·max(W_i, −P_max·t_i) + P_aux·t_i
  ≥ η_rec·W_i = η_rec·(R_i·s_i + m·g·Δz_i) ≥ η_rec·m·g·Δz_i.

With SUMO's rule (auxiliaries added before the efficiency) the same two cases hold for
W_i + P_aux·t_i ≥ W_i. Summing over the pieces and adding the stop penalty (5) gives
c(A→B) ≥ η_rec·m·g·(z_end(B) − z_end(A)) = φ(B) − φ(A). ∎

A *measured* cost obeys no such bound: a vehicle can carry kinetic energy from one edge
into the next (it brakes, and regenerates, on the edge after a descent), or it is
measured with a tail wind. There the reduced cost is clamped at zero and
:class:`RouteResult` reports how many arcs of the search were clamped.

SUMO's ``simulation.findRoute`` with an effort routing mode is not used: it ignores the
efforts (SUMO issue #16792). Routes are computed here and set with ``vehicle.setRoute``.
"""

from __future__ import annotations

import logging
import math
from dataclasses import dataclass, field
from typing import NamedTuple, Sequence

import numpy as np
import scipy.sparse as sp
from scipy.sparse.csgraph import dijkstra

from roadload.physics.constants import DEFAULT_SETTINGS, ModelSettings
from roadload.errors import UserError
from roadload.physics.step import evaluate_step
from roadload.physics.forces import wind_components
from roadload.physics.vehicle import VehicleArrays, VehicleParams

log = logging.getLogger(__name__)

#: Pieces shorter than this (3-D) are dropped. [m]
_MIN_PIECE_M = 1.0e-6


@dataclass(frozen=True)
class StopModel:
    """Expected energy of stopping at a junction, added to the static cost of an arc.

    A vehicle that stops at the junction between edge A (speed v_in) and edge B
    (speed v_out) brakes to 0 and accelerates again. Against passing at cruising speed
    (which already changes speed from v_in to v_out), the extra battery energy is, for
    either order of v_in and v_out,

        ΔE_kin = ½ · (m + m_rot) · min(v_in, v_out)² · (1/η_prop − η_rec)  ≥ 0

    (the kinetic energy is bought at 1/η_prop and at most a fraction η_rec of it comes
    back when braking), plus the auxiliary power over the mean wait, P_aux · t_wait ≥ 0.
    The expected penalty is p_stop · (ΔE_kin + P_aux · t_wait), with p_stop and t_wait by
    the kind of link (SUMO's link state, or a traffic light when the connection has one).

    The probabilities are assumptions, not measurements: a fixed-time signal with about
    half of the cycle red for an approach stops about half the arrivals (Webster's
    uniform-arrival picture; with a 90 s cycle and 45 s red the wait of a stopped
    vehicle is on average half the red, 22.5 s); a yield sign (``m``) or a
    right-before-left junction (``=``) stops a fraction that grows with the conflicting
    flow, taken as 0.3 and 0.5; a stop sign (``s``) and an all-way stop (``w``) stop every
    vehicle; a major link (``M``) never stops. Set them to zero for pure cruising costs.
    Measured (dynamic) costs need none of this: they contain the real stops.

    Attributes
    ----------
    p_traffic_light, p_minor, p_equal, p_stop_sign, p_major : float
        Stop probabilities by link kind. [-]
    wait_traffic_light_s, wait_minor_s, wait_stop_sign_s : float
        Mean wait of a vehicle that does stop. [s]
    """

    p_traffic_light: float = 0.5
    p_minor: float = 0.3
    p_equal: float = 0.5
    p_stop_sign: float = 1.0
    p_major: float = 0.0
    wait_traffic_light_s: float = 22.5
    wait_minor_s: float = 3.0
    wait_stop_sign_s: float = 2.0

    def __post_init__(self):
        for name in ("p_traffic_light", "p_minor", "p_equal", "p_stop_sign", "p_major"):
            val = getattr(self, name)
            if not 0.0 <= val <= 1.0:
                raise UserError(f"stop model: {name} must be in [0, 1], got {val}")
        for name in ("wait_traffic_light_s", "wait_minor_s", "wait_stop_sign_s"):
            val = getattr(self, name)
            if not (val >= 0.0 and math.isfinite(val)):
                raise UserError(f"stop model: {name} must be a finite number >= 0, got {val}")

    def probability_and_wait(self, link_state: np.ndarray, has_tls: np.ndarray):
        """Stop probability [-] and mean wait [s] of each link."""
        state = np.asarray(link_state)
        p = np.zeros(state.shape)
        wait = np.zeros(state.shape)
        for states, prob, w in (("m", self.p_minor, self.wait_minor_s),
                                ("=", self.p_equal, self.wait_minor_s),
                                ("sw", self.p_stop_sign, self.wait_stop_sign_s),
                                ("M", self.p_major, self.wait_minor_s)):
            sel = np.isin(state, list(states))
            p[sel], wait[sel] = prob, w
        tls = np.asarray(has_tls, dtype=bool)
        p[tls], wait[tls] = self.p_traffic_light, self.wait_traffic_light_s
        return p, wait


NO_STOPS = StopModel(p_traffic_light=0.0, p_minor=0.0, p_equal=0.0, p_stop_sign=0.0)


def _pieces(points: np.ndarray):
    """Pieces of a 3-D polyline: 3-D length [m], Δz [m], horizontal length [m], heading [deg]."""
    d = np.diff(points, axis=0)
    horiz = np.hypot(d[:, 0], d[:, 1])
    length = np.sqrt(horiz * horiz + d[:, 2] * d[:, 2])
    keep = length > _MIN_PIECE_M
    heading = np.degrees(np.arctan2(d[:, 0], d[:, 1])) % 360.0
    return length[keep], d[keep, 2], horiz[keep], heading[keep]


class NetworkTables(NamedTuple):
    """A SUMO network as the tables :meth:`RoadGraph.from_tables` builds the graph from.

    :func:`roadload.io.net.road_graph` reads them from a ``.net.xml`` (with SUMO's rules:
    which edges and connections count, a lane's vClasses from ``allow``/``disallow``).
    Lanes and connections are in the file's order.
    """

    edge_ids: list            #: every edge: normal, internal, crossing, walking area
    edge_function: list       #: SUMO's ``function`` of each edge ("" for a normal edge)
    edge_from_node: list      #: ``from`` junction of each edge
    edge_to_node: list        #: ``to`` junction of each edge
    lane_ids: list            #: ``<edge>_<index>`` of every lane of those edges
    lane_edge: np.ndarray     #: edge index of each lane (int)
    lane_length_m: np.ndarray  #: SUMO length of each lane [m]
    lane_speed_mps: np.ndarray  #: speed limit of each lane [m/s]
    lane_permissions: list    #: frozenset of the vClasses each lane allows
    lane_start: np.ndarray    #: lane i's points are points[lane_start[i]:lane_start[i+1]]
    points: np.ndarray        #: (n, 3) shape points of all lanes, x, y, z [m]
    conn_from_lane: np.ndarray  #: from-lane of each connection (lane index)
    conn_to_lane: np.ndarray  #: to-lane of each connection (lane index)
    conn_via_lane: np.ndarray  #: internal lane the connection passes first, −1 for none
    conn_state: list          #: SUMO link state character of each connection
    conn_tls: np.ndarray      #: whether a traffic light controls the connection (bool)


class RoadGraph:
    """The lane-connection graph of a SUMO network, with 3-D geometry, as flat arrays.

    Attributes
    ----------
    edge_ids : list of str
        Normal edges (graph nodes); ``code_of`` maps id → index.
    edge_length_m, edge_speed_mps : numpy.ndarray
        SUMO length and speed limit of each edge's first lane. [m], [m/s]
    z_start_m, z_end_m : numpy.ndarray
        Elevation of the first and last point of each edge's first lane. [m]
    edge_xy : list of numpy.ndarray
        The (x, y) shape of each edge's first lane, for drawing. [m]
    arc_from, arc_to : numpy.ndarray of int
        One arc per lane connection (edge codes).
    arc_length_m, arc_speed_mps : numpy.ndarray
        SUMO length of the connection's internal lanes (0 without internal lanes) and
        the speed limit on them (that of B without internal lanes). [m], [m/s]
    arc_state, arc_tls : numpy.ndarray
        SUMO link state character and whether a traffic light controls the link.
    arc_internal : list of tuple of str
        The internal edges (``:junction_i``) the connection passes, in order.
    """

    def __init__(self):
        self.edge_ids: list[str] = []
        self.code_of: dict[str, int] = {}
        self.edge_xy: list[np.ndarray] = []
        self.source = ""

    # ---------------------------------------------------------------- construction
    @classmethod
    def from_tables(cls, net: "NetworkTables", source: str = "") -> "RoadGraph":
        """Build the graph from a network's tables (:func:`roadload.io.net.road_graph`
        reads them from a ``.net.xml``).

        Edges of a function other than ``""`` (internal, crossing, walking area) are no
        nodes; a connection to or from one is no arc, and an internal lane is entered
        only as the ``via`` of a connection between normal edges.
        """
        g = cls()
        g.source = source
        normal = sorted((i for i, f in enumerate(net.edge_function) if f == ""),
                        key=lambda i: net.edge_ids[i])
        g.edge_ids = [net.edge_ids[i] for i in normal]
        g.code_of = {eid: i for i, eid in enumerate(g.edge_ids)}
        n = len(normal)
        g.edge_length_m = np.empty(n)
        g.edge_speed_mps = np.empty(n)
        g.z_start_m = np.empty(n)
        g.z_end_m = np.empty(n)
        g.edge_from_node = []
        g.edge_to_node = []
        g.edge_permissions: list[frozenset] = []
        points, lane_start = net.points, net.lane_start

        def shape(lane):
            return points[lane_start[lane]:lane_start[lane + 1]]

        lanes_of: dict[int, list] = {}
        for lane, e in enumerate(net.lane_edge.tolist()):
            lanes_of.setdefault(e, []).append(lane)
        edge_shapes = []
        for i, e in enumerate(normal):
            eid = net.edge_ids[e]
            lanes = lanes_of.get(e)
            if not lanes:
                raise UserError(f"edge '{eid}' has no lanes", where=source or None)
            lane0 = lanes[0]  # lanes are in file order: index 0 first
            pts = shape(lane0)
            if len(pts) == 0:
                raise UserError(f"lane '{eid}_0' has no shape", where=source or None)
            edge_shapes.append(pts)
            g.edge_xy.append(pts[:, :2].copy())
            g.edge_length_m[i] = net.lane_length_m[lane0]
            g.edge_speed_mps[i] = net.lane_speed_mps[lane0]
            g.z_start_m[i] = pts[0, 2]
            g.z_end_m[i] = pts[-1, 2]
            g.edge_from_node.append(net.edge_from_node[e])
            g.edge_to_node.append(net.edge_to_node[e])
            perms = set()
            for lane in lanes:
                perms |= net.lane_permissions[lane]
            g.edge_permissions.append(frozenset(perms))
        g.has_elevation = bool(np.any(np.concatenate([s[:, 2] for s in edge_shapes]) != 0.0)) if n else False
        if n and not g.has_elevation:
            log.warning("%s has no elevation (all z = 0): energy costs ignore grades", source)

        # the connections of each lane, and of each edge by target edge, in file order
        lane_edge = net.lane_edge
        conn_to_edge = lane_edge[net.conn_to_lane].tolist() if len(net.conn_to_lane) else []
        from_edge = lane_edge[net.conn_from_lane].tolist() if len(net.conn_from_lane) else []
        from_lane, to_lane = net.conn_from_lane.tolist(), net.conn_to_lane.tolist()
        via_lane = net.conn_via_lane.tolist()
        out_of_lane: dict[int, list] = {}
        out_of_edge: dict[int, dict] = {}
        for c in range(len(from_lane)):
            out_of_lane.setdefault(from_lane[c], []).append(c)
            out_of_edge.setdefault(from_edge[c], {}).setdefault(conn_to_edge[c], []).append(c)

        # arcs: one per lane connection
        arc_from, arc_to, arc_len, arc_speed, arc_state, arc_tls = [], [], [], [], [], []
        arc_perm, arc_internal, arc_chains = [], [], []
        for a_code, e in enumerate(normal):
            targets = out_of_edge.get(e, {})
            for to_e in sorted(targets, key=lambda t: net.edge_ids[t]):
                b_code = g.code_of.get(net.edge_ids[to_e])
                if b_code is None:
                    continue
                for c in targets[to_e]:
                    target = to_lane[c]
                    perm = net.lane_permissions[from_lane[c]] & net.lane_permissions[target]
                    chain = [edge_shapes[a_code][-1:]]
                    length = 0.0
                    speeds = []
                    internal_edges = []
                    via = via_lane[c]
                    seen = 0
                    while via >= 0 and seen < 8:
                        perm &= net.lane_permissions[via]
                        chain.append(shape(via)[1:-1])
                        length += float(net.lane_length_m[via])
                        speeds.append(float(net.lane_speed_mps[via]))
                        internal_edges.append(net.edge_ids[lane_edge[via]])
                        # an internal lane's own connection to B may pass a second
                        # internal lane (an internal junction, e.g. for left turns)
                        outs = [k for k in out_of_lane.get(via, ()) if to_lane[k] == target]
                        via = via_lane[outs[0]] if outs else -1
                        seen += 1
                    chain.append(edge_shapes[b_code][:1])
                    arc_from.append(a_code)
                    arc_to.append(b_code)
                    arc_len.append(length)
                    arc_speed.append(min(speeds) if speeds else g.edge_speed_mps[b_code])
                    arc_state.append(net.conn_state[c] or "M")
                    arc_tls.append(bool(net.conn_tls[c]))
                    arc_perm.append(frozenset(perm))
                    arc_internal.append(tuple(internal_edges))
                    arc_chains.append(np.concatenate(chain).astype(float))
        g.arc_from = np.asarray(arc_from, dtype=np.int64)
        g.arc_to = np.asarray(arc_to, dtype=np.int64)
        g.arc_length_m = np.asarray(arc_len, dtype=float)
        g.arc_speed_mps = np.asarray(arc_speed, dtype=float)
        g.arc_state = np.asarray(arc_state if arc_state else [], dtype="U1")
        g.arc_tls = np.asarray(arc_tls, dtype=bool)
        g.arc_permissions = arc_perm
        g.arc_internal = arc_internal
        g._build_pieces(edge_shapes, arc_chains)
        log.debug("road graph of %s: %d edges, %d connections", source, n, len(g.arc_from))
        return g

    def _build_pieces(self, edge_shapes, arc_chains) -> None:
        """Flatten the pieces of all edges and of all junction chains into arrays."""
        owners, lengths, dzs, horiz, heads, kinds = [], [], [], [], [], []
        for u, pts in enumerate(edge_shapes):
            length, dz, h, hd = _pieces(pts)
            owners.append(np.full(len(length), u))
            lengths.append(length), dzs.append(dz), horiz.append(h), heads.append(hd)
            kinds.append(np.zeros(len(length), dtype=np.int8))
        for a, pts in enumerate(arc_chains):
            length, dz, h, hd = _pieces(pts)
            owners.append(np.full(len(length), a))
            lengths.append(length), dzs.append(dz), horiz.append(h), heads.append(hd)
            kinds.append(np.ones(len(length), dtype=np.int8))
        cat = (lambda xs, dt=float: np.concatenate(xs).astype(dt) if xs else np.zeros(0, dt))
        self.piece_owner = cat(owners, np.int64)
        self.piece_kind = cat(kinds, np.int8)  # 0: edge, 1: junction chain
        self.piece_length_m = cat(lengths)
        self.piece_dz_m = cat(dzs)
        self.piece_horizontal_m = cat(horiz)
        self.piece_heading_deg = cat(heads)
        # the speed limit that applies on each piece
        speed = np.empty(len(self.piece_owner))
        unit = self.piece_kind == 0
        speed[unit] = self.edge_speed_mps[self.piece_owner[unit]]
        speed[~unit] = self.arc_speed_mps[self.piece_owner[~unit]] if len(self.arc_speed_mps) else 0.0
        self.piece_speed_mps = speed

    # ---------------------------------------------------------------- queries
    @property
    def n_edges(self) -> int:
        return len(self.edge_ids)

    @property
    def n_arcs(self) -> int:
        return len(self.arc_from)

    def edge_code(self, edge_id: str, what: str = "edge") -> int:
        try:
            return self.code_of[edge_id]
        except KeyError:
            raise UserError(f"{what} '{edge_id}' is not a normal edge of the network",
                            where=self.source or None) from None

    def edge_mask(self, vclass: str | None) -> np.ndarray:
        """Edges that have at least one lane allowing ``vclass`` (all when None)."""
        if vclass is None:
            return np.ones(self.n_edges, dtype=bool)
        return np.fromiter((vclass in p for p in self.edge_permissions), bool, self.n_edges)

    def arc_mask(self, vclass: str | None) -> np.ndarray:
        """Connections whose from-lane, to-lane and internal lanes all allow ``vclass``."""
        if vclass is None:
            return np.ones(self.n_arcs, dtype=bool)
        return np.fromiter((vclass in p for p in self.arc_permissions), bool, self.n_arcs)

    def route_steps(self, edges: Sequence) -> tuple[list[int], list[np.ndarray]]:
        """The edge codes of a route (codes or ids) and, for each step between two
        consecutive edges, the indices of the arcs that connect them.

        Raises :class:`UserError` naming the two edges of a step that no arc connects.
        """
        codes = [self.code_of[e] if isinstance(e, str) else int(e) for e in edges]
        steps = []
        for a, b in zip(codes[:-1], codes[1:]):
            arcs = np.flatnonzero((self.arc_from == a) & (self.arc_to == b))
            if len(arcs) == 0:
                raise UserError(f"edges '{self.edge_ids[a]}' and '{self.edge_ids[b]}' are not connected")
            steps.append(arcs)
        return codes, steps

    def route_length_m(self, edges: Sequence[int]) -> float:
        """SUMO length of a route: its edges plus the internal lanes between them. [m]"""
        codes, steps = self.route_steps(edges)
        total = float(self.edge_length_m[codes].sum()) if codes else 0.0
        for arcs in steps:
            total += float(self.arc_length_m[arcs].min())
        return total


class EdgeCosts(NamedTuple):
    """Costs of one vehicle type on a :class:`RoadGraph`.

    edge_j : cost of each edge alone (what the first edge of a route costs). [J]
    junction_j : cost of each arc's junction chain and expected stop. [J]
    arc_j : cost of each arc, junction plus edge B (``junction_j + edge_j[arc_to]``). [J]
    potential_j : φ(e) = η_rec·m·g·z_end(e) of each normal edge (zeros when the cost is
        not an energy). [J]
    unit : name of the cost's unit ("J", "m", "s").
    """

    edge_j: np.ndarray
    junction_j: np.ndarray
    arc_j: np.ndarray
    potential_j: np.ndarray
    unit: str = "J"


def cruise_speed(graph: RoadGraph, max_speed_mps: float = math.inf, speed_factor: float = 1.0):
    """Cruising speed on every piece: min(speed limit · speed factor, maxSpeed). [m/s]"""
    return np.minimum(graph.piece_speed_mps * speed_factor, max_speed_mps)


def static_costs(graph: RoadGraph, vehicle: VehicleParams, settings: ModelSettings = DEFAULT_SETTINGS,
                 *, stops: StopModel = StopModel(), max_speed_mps: float = math.inf,
                 speed_factor: float = 1.0, wind_speed_mps: float = 0.0,
                 wind_from_deg: float = 0.0) -> EdgeCosts:
    """Static battery energy of every edge, junction and arc for one vehicle type.

    One call to :func:`roadload.physics.step.evaluate_step` over all pieces of the network:
    speed = cruise speed, acceleration 0, dt = s/v, grade from the 3-D shape
    (sin θ = Δz/s, cos θ = horizontal/s), no vertical curvature (it moves load between
    the axles but does no work). See the module docstring for the proof that the
    reduced costs are never negative.

    Parameters
    ----------
    graph : RoadGraph
    vehicle : VehicleParams
    settings : ModelSettings
        g, ρ, the rolling form and where P_aux enters.
    stops : StopModel
        Expected stop penalty at junctions.
    max_speed_mps : float
        The vType's maxSpeed. [m/s]
    speed_factor : float
        The vType's mean speedFactor. [-]
    wind_speed_mps, wind_from_deg : float
        A uniform wind (meteorological direction). [m/s], [deg]

    Returns
    -------
    EdgeCosts
        [J]
    """
    n = len(graph.piece_length_m)
    v = cruise_speed(graph, max_speed_mps, speed_factor)
    if np.any(v <= 0):
        raise UserError(f"vType '{vehicle.name}': cruising speed must be positive "
                        f"(maxSpeed {max_speed_mps} m/s, speedFactor {speed_factor})")
    s = graph.piece_length_m
    with np.errstate(invalid="ignore", divide="ignore"):
        sin_g = np.where(s > 0, graph.piece_dz_m / s, 0.0)
        cos_g = np.where(s > 0, graph.piece_horizontal_m / s, 1.0)
    dt = s / v
    head = cross = 0.0
    if wind_speed_mps:
        head, cross = wind_components(wind_speed_mps, wind_from_deg, graph.piece_heading_deg)
        if np.any(v + head < 0):
            log.warning("a tail wind faster than the vehicle on some pieces: the static "
                        "reduced cost may be negative there (it is then clamped)")
    arrays = VehicleArrays.filled(n, vehicle)
    # evaluate_step wants dt as a scalar or an array broadcasting over vehicles
    step = evaluate_step(v, np.zeros(n), None, np.zeros(n), np.where(dt > 0, dt, 1.0),
                         arrays, settings, head, cross, sin_grade=sin_g, cos_grade=cos_g)
    piece_j = np.where(dt > 0, step.battery_j, 0.0)
    unit = graph.piece_kind == 0
    edge_j = np.bincount(graph.piece_owner[unit], weights=piece_j[unit], minlength=graph.n_edges)
    junction_j = np.bincount(graph.piece_owner[~unit], weights=piece_j[~unit], minlength=graph.n_arcs)
    junction_j = junction_j + stop_penalty_j(graph, vehicle, stops, max_speed_mps, speed_factor)
    arc_j = junction_j + edge_j[graph.arc_to]
    potential = vehicle.recuperation_efficiency * vehicle.mass_kg * settings.g_mps2 * graph.z_end_m
    return EdgeCosts(edge_j, junction_j, arc_j, potential, "J")


def stop_penalty_j(graph: RoadGraph, vehicle: VehicleParams, stops: StopModel = StopModel(),
                   max_speed_mps: float = math.inf, speed_factor: float = 1.0) -> np.ndarray:
    """Expected extra battery energy of stopping at each arc's junction (≥ 0). [J]

    See :class:`StopModel`: p_stop·(½(m + m_rot)·min(v_in, v_out)²·(1/η_prop − η_rec)
    + P_aux·t_wait).
    """
    if graph.n_arcs == 0:
        return np.zeros(0)
    p, wait = stops.probability_and_wait(graph.arc_state, graph.arc_tls)
    v_in = np.minimum(graph.edge_speed_mps[graph.arc_from] * speed_factor, max_speed_mps)
    v_out = np.minimum(graph.edge_speed_mps[graph.arc_to] * speed_factor, max_speed_mps)
    vmin = np.minimum(v_in, v_out)
    m_eff = vehicle.mass_kg + vehicle.rotating_mass_kg
    kin = 0.5 * m_eff * vmin * vmin * (1.0 / vehicle.propulsion_efficiency - vehicle.recuperation_efficiency)
    return p * (kin + vehicle.aux_power_w * wait)


def length_costs(graph: RoadGraph) -> EdgeCosts:
    """SUMO lengths (the ``shortest`` strategy): edge length, internal lanes on the arcs. [m]"""
    edge = graph.edge_length_m
    junction = graph.arc_length_m.copy()
    return EdgeCosts(edge, junction, junction + edge[graph.arc_to], np.zeros(graph.n_edges), "m")


def free_flow_time_costs(graph: RoadGraph, max_speed_mps: float = math.inf,
                         speed_factor: float = 1.0) -> EdgeCosts:
    """Free-flow travel times length/speed (the ``fastest`` strategy without data). [s]"""
    edge = graph.edge_length_m / np.minimum(graph.edge_speed_mps * speed_factor, max_speed_mps)
    junction = graph.arc_length_m / np.minimum(graph.arc_speed_mps * speed_factor, max_speed_mps)
    return EdgeCosts(edge, junction, junction + edge[graph.arc_to], np.zeros(graph.n_edges), "s")


def booked_static_costs(graph: RoadGraph, static: EdgeCosts, arc_mask=None) -> np.ndarray:
    """Static cost of each edge as the plugin books it: the edge plus the junction after it.

    The junction part is the mean junction cost over the edge's allowed exits (0 at a
    dead end). This is the fallback of the measured (dynamic) cost of an edge.
    """
    mask = np.ones(graph.n_arcs, dtype=bool) if arc_mask is None else np.asarray(arc_mask, bool)
    total = np.bincount(graph.arc_from[mask], weights=static.junction_j[mask], minlength=graph.n_edges)
    count = np.bincount(graph.arc_from[mask], minlength=graph.n_edges)
    return static.edge_j + np.divide(total, count, out=np.zeros(graph.n_edges), where=count > 0)


def dynamic_arc_costs(graph: RoadGraph, static: EdgeCosts, edge_values) -> EdgeCosts:
    """Arc costs from per-edge values that cover an edge and the junction after it.

    ``edge_values`` are e.g. smoothed measurements (:class:`CostSmoother`). The arc A→B
    costs ``edge_values[B]`` (A's own junction is in A's value, paid when leaving the
    origin); a route costs the sum of its edges' values. The potential is the static one,
    so a measured value below the static bound gives a negative reduced cost, which the
    :class:`Router` clamps and counts.
    """
    values = np.asarray(edge_values, dtype=float)
    return EdgeCosts(values, np.zeros(graph.n_arcs), values[graph.arc_to], static.potential_j, static.unit)


class RouteResult(NamedTuple):
    """A route found by :class:`Router`.

    edges : edge ids, origin first.
    cost : true (not reduced) cost of the route, its first edge included. [J, m or s]
    clamped_arcs : arcs of the searched graph whose reduced cost was negative and was
        clamped to zero.
    arcs_searched : arcs in the searched graph.
    """

    edges: tuple[str, ...]
    cost: float
    clamped_arcs: int
    arcs_searched: int


def reduced_arc_costs(graph: RoadGraph, costs: EdgeCosts) -> np.ndarray:
    """c'(A→B) = c(A→B) − (φ(B) − φ(A)) for every arc (not clamped). [J]"""
    phi = costs.potential_j
    return costs.arc_j - (phi[graph.arc_to] - phi[graph.arc_from])


class Router:
    """Least-cost routes for one vehicle class on a :class:`RoadGraph`.

    ``route(origin, destination, costs)`` runs :func:`scipy.sparse.csgraph.dijkstra` on
    the reduced costs (clamped at zero where negative, and counted), over the arcs whose
    lanes allow the class. Results per origin and cost set are cached while the same
    ``costs`` object is passed.
    """

    def __init__(self, graph: RoadGraph, vclass: str | None = None):
        self.graph = graph
        self.vclass = vclass
        self._arcs = np.flatnonzero(graph.arc_mask(vclass) & graph.edge_mask(vclass)[graph.arc_to]
                                    & graph.edge_mask(vclass)[graph.arc_from])
        self._cache_key = None
        self._matrix = None
        self._clamped = 0
        self._trees: dict[int, tuple[np.ndarray, np.ndarray]] = {}

    def _prepare(self, costs: EdgeCosts) -> None:
        if self._cache_key is costs:
            return
        g = self.graph
        arcs = self._arcs
        reduced = reduced_arc_costs(g, costs)[arcs]
        negative = reduced < 0
        self._clamped = int(negative.sum())
        if self._clamped:
            log.debug("%d of %d reduced costs clamped at zero", self._clamped, len(arcs))
        reduced = np.where(negative, 0.0, reduced)
        if np.any(~np.isfinite(reduced)):
            raise ValueError("non-finite arc cost")
        # several connections between the same two edges: keep the cheapest
        a, b = g.arc_from[arcs], g.arc_to[arcs]
        order = np.lexsort((reduced, b, a))
        a, b, r = a[order], b[order], reduced[order]
        first = np.ones(len(a), dtype=bool)
        first[1:] = (a[1:] != a[:-1]) | (b[1:] != b[:-1])
        self._matrix = sp.csr_matrix((r[first], (a[first], b[first])), shape=(g.n_edges, g.n_edges))
        self._cache_key = costs
        self._trees = {}

    @property
    def arcs(self) -> np.ndarray:
        """The arcs searched: those whose lanes allow the class (indices into the graph's)."""
        return self._arcs

    def tree(self, origin: int, costs: EdgeCosts):
        """Reduced distances and predecessors from one origin edge code."""
        self._prepare(costs)
        if origin not in self._trees:
            dist, pred = dijkstra(self._matrix, directed=True, indices=origin, return_predecessors=True)
            self._trees[origin] = (dist, pred)
        return self._trees[origin]

    def route(self, origin: str, destination: str, costs: EdgeCosts) -> RouteResult:
        """The least-cost route from edge ``origin`` to edge ``destination``."""
        g = self.graph
        o = g.edge_code(origin, "origin edge")
        d = g.edge_code(destination, "destination edge")
        allowed = g.edge_mask(self.vclass)
        for code, what in ((o, "origin"), (d, "destination")):
            if not allowed[code]:
                raise UserError(f"{what} edge '{g.edge_ids[code]}' does not allow vClass '{self.vclass}'")
        dist, pred = self.tree(o, costs)
        if not np.isfinite(dist[d]):
            raise UserError(f"no route from edge '{origin}' to edge '{destination}'"
                            + (f" for vClass '{self.vclass}'" if self.vclass else ""))
        path = [d]
        while path[-1] != o:
            path.append(int(pred[path[-1]]))
        path.reverse()
        return RouteResult(tuple(g.edge_ids[c] for c in path), route_cost(g, costs, path),
                           self._clamped, len(self._arcs))


def measured_costs(graph: RoadGraph, static: EdgeCosts, measured_j, measured) -> EdgeCosts:
    """Costs with measured values where there are measurements, static ones elsewhere.

    ``measured_j`` is, per edge, the mean measured cost of one traversal of the edge
    and of the junction after it (the plugin books a junction passage on the edge
    before it); ``measured`` (bool per edge) says where it counts. The arc A→B costs
    the junction (A's measured value has it already: 0 when A is measured, else the
    static junction chain and stop) plus B (measured, else static): a route's cost is
    the sum over its edges of the measured value or the static edge and the static
    junction after it, each junction counted once. With no measurement this is
    ``static`` itself. The potential is the static one. [J]
    """
    m = np.asarray(measured, dtype=bool)
    values = np.where(m, np.asarray(measured_j, dtype=float), static.edge_j)
    junction = np.where(m[graph.arc_from], 0.0, static.junction_j)
    return EdgeCosts(values, junction, junction + values[graph.arc_to], static.potential_j,
                     static.unit)


class ElementWeights(NamedTuple):
    """Non-negative per-edge weights for an edge-based router such as SUMO's duarouter,
    with the same least-cost routes as :class:`Router` on the same costs
    (:func:`element_weights`).

    edge : weight of each normal edge (graph codes). [J]
    internal : weight of each internal edge (``:junction_i``) that a connection passes;
        0 for all but the first internal edge of a connection. [J]
    unplaced_arcs : allowed arcs whose weight above their edge's (the turn's share) had
        no internal edge to go on (a network without internal links); 0 means exact.
    shared_internal : internal edges that are the first of connections to different
        edges with different shares (the smallest share is kept); 0 means exact.
    """

    edge: np.ndarray
    internal: dict
    unplaced_arcs: int
    shared_internal: int


def element_weights(graph: RoadGraph, costs: EdgeCosts, vclass: str | None = None) -> ElementWeights:
    """Split the reduced arc costs :class:`Router` searches on into weights of edges.

    SUMO's routers add up weights of edges: a route's effort is the sum over its edges
    but the last, each with the internal edges (``via``) of the connection that leaves
    it (``SUMOAbstractRouter::updateViaEdgeCost``). Here the reduced cost r(A→B) of each
    arc (:func:`reduced_arc_costs`, clamped at zero where negative as :class:`Router`
    clamps it) is split into

        w(B) = min over the arcs A→B of r(A→B)          (on the normal edge B)
        x(A→B) = r(A→B) − w(B) ≥ 0                      (on the connection's first
                                                          internal edge)

    Along a route O, B1, ..., D the edges but the last and the internal edges sum to
    w(O) + Σ r(arc) − w(D): the arcs' reduced costs plus a constant of the OD pair, so
    an edge-based router that reads these weights minimises what :class:`Router`
    minimises, and (reduced costs summing to the true cost minus φ(D) − φ(O)) the true
    cost. An edge that no allowed arc enters gets w = 0 (it can only be an origin,
    whose weight is a constant of the OD pair). Several connections between A and B
    through the same internal edge are merged into the cheapest, as :class:`Router`
    merges them.

    Parameters
    ----------
    graph : RoadGraph
    costs : EdgeCosts
        Energy (or other) costs with their potential. [J]
    vclass : str, optional
        Only the arcs and edges this vClass may use (as :class:`Router`).

    Returns
    -------
    ElementWeights
        [J]
    """
    arcs = Router(graph, vclass)._arcs
    r = np.maximum(reduced_arc_costs(graph, costs)[arcs], 0.0)
    to = graph.arc_to[arcs]
    edge = np.full(graph.n_edges, np.inf)
    np.minimum.at(edge, to, r)
    edge[~np.isfinite(edge)] = 0.0
    share = r - edge[to]
    internal: dict[str, float] = {}
    first_to: dict[str, int] = {}
    for chain in graph.arc_internal:
        for x in chain:
            internal.setdefault(x, 0.0)
    unplaced = 0
    shared = 0
    best: dict[str, float] = {}
    for k, a in enumerate(arcs.tolist()):
        chain = graph.arc_internal[a]
        if not chain:
            unplaced += int(share[k] > 0.0)
            continue
        x = chain[0]
        b = int(to[k])
        if x in best:
            if first_to[x] != b and share[k] != best[x]:
                shared += 1
            best[x] = min(best[x], float(share[k]))
        else:
            best[x] = float(share[k])
            first_to[x] = b
    internal.update(best)
    return ElementWeights(edge, internal, unplaced, shared)


def route_cost(graph: RoadGraph, costs: EdgeCosts, edges: Sequence) -> float:
    """True cost of a route (codes or ids): first edge plus the cheapest arc of each step."""
    codes, steps = graph.route_steps(edges)
    if not codes:
        return 0.0
    total = float(costs.edge_j[codes[0]])
    for arcs in steps:
        total += float(costs.arc_j[arcs].min())
    return total


# -------------------------------------------------------------------- measured costs
@dataclass
class CostSmoother:
    """Per-edge costs smoothed over time like SUMO's rerouting device smooths edge speeds.

    SUMO (``MSRoutingEngine::adaptEdgeEfforts``) updates every
    ``device.rerouting.adaptation-interval`` seconds, and only the edges with vehicles
    on them: with ``adaptation-steps`` N > 0 a moving average of the last N samples,
    otherwise an exponential moving average new = w·old + (1 − w)·sample with
    ``adaptation-weight`` w. Here the sample of an edge is the mean cost of the traversals
    of it completed in the interval; edges without a completed traversal keep their
    value (SUMO, too, updates only edges with vehicles on them). Every value starts at
    the static cost, which is therefore what an edge without data costs.

    The defaults are SUMO 1.28's (``sumo --save-template``): interval 1 s, weight 0,
    180 steps, i.e. a moving average over the last three minutes.

    Attributes
    ----------
    initial : numpy.ndarray
        Static cost of each edge. [J or s]
    interval_s : float
        Adaptation interval. [s]
    weight : float
        Adaptation weight w in [0, 1) (used when ``steps`` is 0). [-]
    steps : int
        Adaptation steps N (moving average); 0 for the exponential average.
    """

    initial: np.ndarray
    interval_s: float = 1.0
    weight: float = 0.0
    steps: int = 180
    values: np.ndarray = field(init=False)
    samples_used: int = field(init=False, default=0)

    def __post_init__(self):
        if not self.interval_s > 0:
            raise UserError(f"adaptation interval must be positive, got {self.interval_s} s")
        if not 0.0 <= self.weight < 1.0:
            raise UserError(f"adaptation weight must be in [0, 1), got {self.weight}")
        if self.steps < 0:
            raise UserError(f"adaptation steps must be >= 0, got {self.steps}")
        self.initial = np.asarray(self.initial, dtype=float)
        self.values = self.initial.copy()
        if self.steps:
            self._past = np.tile(self.initial, (self.steps, 1))
            self._index = 0

    def update(self, sum_cost: np.ndarray, count: np.ndarray) -> None:
        """Fold in one interval: per edge, the sum and number of completed traversals."""
        count = np.asarray(count, dtype=float)
        has = count > 0
        sample = np.divide(sum_cost, count, out=np.zeros_like(self.values), where=has)
        self.samples_used += int(has.sum())
        if self.steps:
            old = self._past[self._index]
            self.values[has] += (sample[has] - old[has]) / self.steps
            old[has] = sample[has]
            self._index = (self._index + 1) % self.steps
        else:
            self.values[has] = self.weight * self.values[has] + (1.0 - self.weight) * sample[has]


class TraversalMeter:
    """Energy and time of complete edge traversals, from the plugin's per-slot totals.

    Each step, :meth:`step` gets for every counted vehicle slot its booking edge (the
    plugin books internal junction lanes on the edge before them), its running totals of
    battery energy and of driving time, its step count since departure and its teleport
    count. A traversal is complete when the booking edge changes after the vehicle
    entered that edge from another one: the first edge of a trip (entered mid-way at
    insertion), the edge a vehicle arrives on and any traversal with a teleport in it
    are not counted. The sums since :meth:`reset_interval` are in ``energy_sum_j``,
    ``time_sum_s`` and ``count``. Pure NumPy, no loop over vehicles.
    """

    def __init__(self, n_edges: int, capacity: int = 256):
        self.n_edges = int(n_edges)
        self._edge = np.full(capacity, -1, dtype=np.int64)
        self._entry_j = np.zeros(capacity)
        self._entry_s = np.zeros(capacity)
        self._last_j = np.zeros(capacity)
        self._last_s = np.zeros(capacity)
        self._teleports = np.zeros(capacity, dtype=np.int64)
        self._valid = np.zeros(capacity, dtype=bool)
        self.completed = 0
        self.reset_interval()

    def reset_interval(self) -> None:
        self.energy_sum_j = np.zeros(self.n_edges)
        self.time_sum_s = np.zeros(self.n_edges)
        self.count = np.zeros(self.n_edges)

    def _grow(self, n: int) -> None:
        cap = len(self._edge)
        if n <= cap:
            return
        extra = max(n, 2 * cap) - cap
        self._edge = np.concatenate([self._edge, np.full(extra, -1, dtype=np.int64)])
        for name in ("_entry_j", "_entry_s", "_last_j", "_last_s"):
            setattr(self, name, np.concatenate([getattr(self, name), np.zeros(extra)]))
        self._teleports = np.concatenate([self._teleports, np.zeros(extra, dtype=np.int64)])
        self._valid = np.concatenate([self._valid, np.zeros(extra, dtype=bool)])

    def step(self, slots, edge, total_j, total_s, steps, teleports) -> None:
        """Fold in one step.

        Parameters
        ----------
        slots : numpy.ndarray of int
            Slots of the vehicles counted in this step.
        edge : numpy.ndarray of int
            Booking edge of each (−1: none).
        total_j, total_s : numpy.ndarray
            Battery energy and driving time of each since its departure. [J], [s]
        steps : numpy.ndarray of int
            Counted steps of each since its departure (1 on its first).
        teleports : numpy.ndarray of int
            Teleports of each since its departure.
        """
        slots = np.asarray(slots, dtype=np.int64)
        if len(slots) == 0:
            return
        self._grow(int(slots.max()) + 1)
        edge = np.asarray(edge, dtype=np.int64)
        total_j = np.asarray(total_j, dtype=float)
        total_s = np.asarray(total_s, dtype=float)
        teleports = np.asarray(teleports, dtype=np.int64)
        fresh = np.asarray(steps) <= 1
        prev = np.where(fresh, -1, self._edge[slots])
        jumped = ~fresh & (teleports != self._teleports[slots])
        changed = ~fresh & (edge != prev)
        done = changed & self._valid[slots] & ~jumped & (prev >= 0)
        if done.any():
            s, e = slots[done], prev[done]
            np.add.at(self.energy_sum_j, e, self._last_j[s] - self._entry_j[s])
            np.add.at(self.time_sum_s, e, self._last_s[s] - self._entry_s[s])
            np.add.at(self.count, e, 1.0)
            self.completed += int(done.sum())
        # the step that enters an edge is booked on it: the traversal starts at the
        # totals before this step
        start = slots[changed]
        self._entry_j[start] = self._last_j[start]
        self._entry_s[start] = self._last_s[start]
        self._valid[start] = (prev[changed] >= 0) & (edge[changed] >= 0)
        self._valid[slots[fresh | jumped]] = False
        self._edge[slots] = edge
        self._last_j[slots] = total_j
        self._last_s[slots] = total_s
        self._teleports[slots] = teleports
