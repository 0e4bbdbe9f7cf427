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
        self._key = None
        self._reversed = None
        self._next: dict[int, np.ndarray] = {}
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
        data = np.minimum.reduceat(reduced, self._groups) if len(reduced) else reduced
        n = self.graph.n_edges
        self._reversed = sp.csr_matrix((data, self._indices, self._indptr), shape=(n, n))
        self._next = {}
        self._key = costs

    def routes(self, origins, destinations, costs) -> list:
        """The least-cost route from each origin to its destination (edge codes).

        Parameters
        ----------
        origins, destinations : sequence of int
            Edge codes, one pair per route wanted.
        costs : roadload.routing.router.EdgeCosts

        Returns
        -------
        list of (list of int or None)
            Each route as edge codes from its origin to its destination, or None where
            the destination cannot be reached.
        """
        self._prepare(costs)
        missing = sorted({int(d) for d in destinations} - self._next.keys())
        if missing:
            _, pred = dijkstra(self._reversed, directed=True, indices=missing,
                               return_predecessors=True)
            self.searches += len(missing)
            for d, row in zip(missing, np.atleast_2d(pred)):
                self._next[d] = row
        out = []
        for o, d in zip(origins, destinations):
            o, d = int(o), int(d)
            nxt = self._next[d]
            path = [o]
            while o != d:
                o = int(nxt[o])
                if o < 0:
                    path = None
                    break
                path.append(o)
            out.append(path)
        return out
