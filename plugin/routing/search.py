"""Many least-cost routes at once: one reversed Dijkstra per destination.

En-route rerouting (``roadload compare --reroute-period``) and the routing of a share
of a configuration's own vehicles (``--penetration``) ask for thousands of routes a
run, from wherever each vehicle is to wherever it is going. :class:`DestinationTrees`
answers them in batches: the destinations of a batch are searched in one call of
:func:`scipy.sparse.csgraph.dijkstra` (compiled) on the *reversed* graph, so that one
search gives the least cost from every edge to that destination and serves every
vehicle bound for it, wherever it is. The trees are kept while the same cost object
is passed (static costs: for the whole run; measured costs: until they are next
updated).

The graph and the weights are exactly those of :class:`roadload.routing.router.Router`
(:attr:`Router.arcs`: the lane connections that the vehicle class may use, the
reduced costs c'(A→B) = c(A→B) − (φ(B) − φ(A)) clamped at zero where a measured cost
falls below the bound, the cheapest of parallel connections). Reversing the arcs
changes no route's reduced cost, and the reduced costs of any route from O to D add up
to its true cost minus φ(D) − φ(O), so the routes are least-cost routes of the true
costs, as the router's are. Where two routes cost exactly the same, the forward search
of :meth:`Router.route` and the reversed one may pick different ones of them
(``tests/test_search.py`` checks that the costs are the same for every pair and the
routes too where the costs have no ties).
"""

from __future__ import annotations

import numpy as np
import scipy.sparse as sp
from scipy.sparse.csgraph import dijkstra

__all__ = ["DestinationTrees"]


class DestinationTrees:
    """Least-cost routes to destinations on a :class:`roadload.routing.router.Router`'s graph.

    Parameters
    ----------
    router : roadload.routing.router.Router
        The graph, the vehicle class and the cost transformation.
    """

    def __init__(self, router):
        self.router = router
        g = self.graph = router.graph
        arcs = router.arcs
        a, b = g.arc_from[arcs], g.arc_to[arcs]
        # the reversed graph's fixed structure: a row per destination end b, a column per
        # a; parallel connections (same a and b) are one entry, the cheapest of them
        order = np.lexsort((a, b))
        self._arcs = arcs[order]
        b, a = b[order], a[order]
        first = np.ones(len(a), dtype=bool)
        first[1:] = (a[1:] != a[:-1]) | (b[1:] != b[:-1])
        self._groups = np.flatnonzero(first)
        self._indices = a[first].astype(np.int32)
        self._indptr = np.searchsorted(b[first], np.arange(g.n_edges + 1)).astype(np.int32)
        #: (from edge, to edge) -> entry of the reversed graph's data
        self._entry = {(int(x), int(y)): k for k, (x, y) in enumerate(zip(a[first], b[first]))}
        n = g.n_edges
        self._reversed = sp.csr_matrix((np.zeros(len(self._indices)), self._indices, self._indptr),
                                       shape=(n, n))
        self._weights = None
        self._key = None
        self._trees: dict[int, tuple] = {}  # destination -> (distances, next edges, limit)
        self.searches = 0   # destinations searched
        self.clamped = 0    # arcs clamped in the graph last searched

    def _prepare(self, costs) -> None:
        """The reversed graph's weights for ``costs``: the reduced costs of
        :class:`roadload.routing.router.Router`, clamped and counted as it does."""
        if self._key is costs:
            return
        from roadload.routing.router import reduced_arc_costs

        reduced = reduced_arc_costs(self.graph, costs)[self._arcs]
        negative = reduced < 0
        self.clamped = int(negative.sum())
        reduced[negative] = 0.0
        if not np.all(np.isfinite(reduced)):
            raise ValueError("non-finite arc cost")
        if len(reduced):
            self._reversed.data[:] = np.minimum.reduceat(reduced, self._groups)
        self._weights = self._reversed.data.tolist()
        self._trees = {}
        self._key = costs

    def route_bound(self, codes, costs) -> float:
        """The reduced cost of a route (edge codes) under ``costs``: an upper bound of the
        least one between its ends; infinite where an arc of it is not in the graph."""
        self._prepare(costs)
        entry, w = self._entry, self._weights
        total = 0.0
        for x, y in zip(codes[:-1], codes[1:]):
            k = entry.get((x, y))
            if k is None:
                return float("inf")
            total += w[k]
        return total

    def routes(self, origins, destinations, costs, bounds=None) -> list:
        """The least-cost route from each origin to its destination (edge codes).

        Parameters
        ----------
        origins, destinations : sequence of int
            Edge codes, one pair per route wanted.
        costs : roadload.routing.router.EdgeCosts
        bounds : sequence of float, optional
            An upper bound of each least reduced cost (:meth:`route_bound` of a route the
            vehicle has): the search from a destination stops at the largest bound of
            its vehicles (``limit`` of :func:`scipy.sparse.csgraph.dijkstra`; the edges
            within it have the distances and tree of the whole search). Without bounds,
            whole trees.

        Returns
        -------
        list of (list of int or None)
            Each route as edge codes from its origin to its destination, or None where
            the destination cannot be reached.
        """
        self._prepare(costs)
        if bounds is None:
            bounds = [np.inf] * len(origins)
        # per destination not yet searched far enough: the limit its vehicles need
        need: dict[int, float] = {}
        for o, d, bound in zip(origins, destinations, bounds):
            o, d = int(o), int(d)
            tree = self._trees.get(d)
            if tree is not None and (np.isfinite(tree[0][o]) or tree[2] == np.inf):
                continue
            # (a little over the bound: the origin itself is then surely settled)
            limit = bound * (1.0 + 1e-9) + 1e-9 if np.isfinite(bound) else np.inf
            need[d] = max(need.get(d, 0.0), limit)
        for limit in sorted(set(need.values())):
            dests = sorted(d for d, x in need.items() if x == limit)
            dist, pred = dijkstra(self._reversed, directed=True, indices=dests,
                                  return_predecessors=True, limit=limit)
            self.searches += len(dests)
            for d, dr, pr in zip(dests, np.atleast_2d(dist), np.atleast_2d(pred)):
                self._trees[d] = (dr, pr, limit)
        out = []
        for o, d in zip(origins, destinations):
            o, d = int(o), int(d)
            nxt = self._trees[d][1]
            path = [o]
            while o != d:
                o = int(nxt[o])
                if o < 0:
                    path = None
                    break
                path.append(o)
            out.append(path)
        return out
