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
(:meth:`Router.matrix`: the lane connections that the vehicle class may use, the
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
        self.graph = router.graph
        self._key = None
        self._reversed = None
        self._next: dict[int, np.ndarray] = {}
        self.searches = 0   # destinations searched
        self.clamped = 0    # arcs clamped in the graph last searched

    def _prepare(self, costs) -> None:
        if self._key is costs:
            return
        matrix, self.clamped = self.router.matrix(costs)
        self._reversed = matrix.T.tocsr()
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
