"""The one reader of a SUMO ``.net.xml(.gz)``: the lane index, the road surfaces and the
routing graph.

:func:`read_net` streams the file once with the C expat parser and keeps only what
:class:`roadload.elevation.lane_index.LaneIndex`, :mod:`roadload.io.surfaces` and
:class:`roadload.routing.router.RoadGraph` need: every lane's id, edge, length, speed,
``allow``/``disallow`` and 3-D shape, the kept edges' function and junctions, the
connections (with their ``via`` lanes, state and traffic light), the lane a vehicle
at each lane's end moves on to, the edges' ``roadload.elevationNoise`` params, and each
edge's type and OSM ``surface`` param. It builds no network objects: on a real city of about 9,000
lanes it takes about a quarter of the time of ``sumolib.net.readNet``, which parses
the network into Python objects (measured in ``bench/bench_command.py --profile``).

What it reads is what ``sumolib.net.readNet(net, withInternal=True)`` gives (sumolib
1.28, ``sumolib/net/__init__.py``), so that the lane index is bit for bit the one built
from sumolib before:

- edges of every function but ``connector`` (macro connectors), internal junction
  edges, crossings and walking areas included, in file order;
- a lane's id is its edge's id and its position in the edge (``Lane.getID``), its
  length the ``length`` attribute, its shape the ``shape`` attribute, with z = 0 for a
  point written with two coordinates (``convertShape``);
- a ``<param>`` belongs to the innermost lane or edge it is written in; of two with the
  same key the last one counts;
- connections from or to a macro connector are left out; a lane's successors are its
  connections' ``via`` lanes, or their target lanes where there is no ``via``.

:func:`lane_index` builds the index from what the reader returns, :func:`road_graph` the
routing graph (through :func:`network_tables`, with sumolib's rule for a lane's vClasses,
:func:`permissions`); nothing in :mod:`roadload.elevation` or :mod:`roadload.routing`
parses XML.
"""

from __future__ import annotations

import gzip
import json
import logging
import sys
from pathlib import Path
from typing import NamedTuple
from xml.parsers import expat

import numpy as np

from roadload.errors import UserError

log = logging.getLogger(__name__)

#: Edge functions that sumolib's ``readNet(withInternal=True)`` keeps.
_KEPT_FUNCTIONS = frozenset(("", "internal", "crossing", "walkingarea"))


class NetLanes(NamedTuple):
    """What :func:`read_net` reads from a network (lanes in sumolib's order)."""

    lane_ids: list            #: lane id of every lane
    lane_edge_ids: list       #: edge id of every lane
    lane_length_m: np.ndarray  #: the lanes' ``length`` attributes [m]
    lane_start: np.ndarray    #: lane i's points are points[lane_start[i]:lane_start[i+1]]
    points: np.ndarray        #: (n, 3) shape points of all lanes, x, y, z [m]
    successor_ids: list       #: the one lane after each lane's end, or None (none/several)
    edge_params: dict         #: edge id -> {key: value} of its own <param>s (kept edges)
    edge_surfaces: dict       #: edge id -> (OSM surface param or None, type or None), all edges
    source: str               #: the file, for messages
    lane_speed: list          #: the lanes' ``speed`` attributes (text, None where missing)
    lane_allow: list          #: the lanes' ``allow`` attributes (None where missing)
    lane_disallow: list       #: the lanes' ``disallow`` attributes (None where missing)
    edges: list               #: (id, function, from, to) of every kept edge, in file order
    connections: list         #: the attributes of every connection kept (not to/from a connector)
    location: dict = {}       #: the attributes of the <location> element (netOffset, projParameter, ...)


def _open(path: Path):
    with open(path, "rb") as f:
        gz = f.read(2) == b"\x1f\x8b"
    return gzip.open(path, "rb") if gz else open(path, "rb")


def read_net(net_file) -> NetLanes:
    """Read the lanes, connections and edge params of a ``.net.xml(.gz)`` in one pass.

    Raises
    ------
    UserError
        The file is missing, not XML, or a lane has no length or a malformed shape.
    """
    path = Path(net_file)
    if not path.is_file():
        raise UserError("network file not found", where=str(path))
    source = str(path)
    lane_ids: list = []
    lane_edges: list = []
    lengths: list = []
    shapes: list = []
    speeds: list = []
    allows: list = []
    disallows: list = []
    edges: list = []
    connections: list = []
    edge_params: dict = {}
    edge_surfaces: dict = {}
    connectors: set = set()
    outgoing: dict = {}
    location: dict = {}
    # parser state: the kept edge being read, its lane count, the element a <param>
    # belongs to ("lane", "edge" or None) and, for surfaces, the edge element open
    state = {"edge": None, "n_lanes": 0, "in_lane": False, "any_edge": None}

    def start(name, attrs):
        if name == "lane":
            edge = state["edge"]
            state["in_lane"] = True
            if edge is not None:
                lane_ids.append(f"{edge}_{state['n_lanes']}")
                state["n_lanes"] += 1
                lane_edges.append(edge)
                lengths.append(attrs["length"])
                shapes.append(attrs.get("shape", ""))
                speeds.append(attrs.get("speed"))
                allows.append(attrs.get("allow"))
                disallows.append(attrs.get("disallow"))
        elif name == "param":
            key = attrs.get("key")
            any_edge = state["any_edge"]
            if any_edge is not None and key == "surface":  # the last one under the edge
                edge_surfaces[any_edge] = (attrs.get("value"), edge_surfaces[any_edge][1])
            if state["edge"] is not None and not state["in_lane"]:
                edge_params[state["edge"]][key] = attrs.get("value")
        elif name == "edge":
            eid = attrs["id"]
            function = attrs.get("function", "")
            state["any_edge"] = eid
            edge_surfaces[eid] = (None, attrs.get("type"))
            if function in _KEPT_FUNCTIONS:
                state["edge"] = eid
                state["n_lanes"] = 0
                edge_params.setdefault(eid, {})
                edges.append((eid, function, attrs.get("from"), attrs.get("to")))
            else:
                state["edge"] = None
                if function == "connector":
                    connectors.add(eid)
        elif name == "connection":
            f, t = attrs["from"], attrs["to"]
            if f in connectors or t in connectors:
                return
            connections.append(attrs)
            nxt = attrs.get("via") or f"{t}_{int(attrs['toLane'])}"
            outgoing.setdefault(f"{f}_{int(attrs['fromLane'])}", set()).add(nxt)
        elif name == "location":
            location.update(attrs)

    def end(name):
        if name == "lane":
            state["in_lane"] = False
        elif name == "edge":
            state["edge"] = None
            state["any_edge"] = None

    parser = expat.ParserCreate()
    parser.buffer_text = True  # fewer calls for the blanks between elements
    parser.StartElementHandler = start
    parser.EndElementHandler = end
    try:
        with _open(path) as f:
            data = f.read()
        parser.Parse(data, True)  # in one piece: faster than ParseFile's chunks
    except (OSError, EOFError, expat.ExpatError) as exc:
        raise UserError(f"cannot read the SUMO network: {exc}", where=source) from None
    except (KeyError, ValueError) as exc:
        raise UserError(f"malformed SUMO network: bad or missing attribute {exc}",
                        where=source) from None
    if not lane_ids:
        raise UserError("the network has no lanes", where=source)
    try:
        length_m = np.array([float(x) for x in lengths])
    except ValueError as exc:
        raise UserError(f"a lane length is not a number: {exc}", where=source) from None
    lane_start, points = _parse_shapes(shapes, lane_ids, source)
    successors = []
    for lane in lane_ids:
        nxt = outgoing.get(lane)
        successors.append(next(iter(nxt)) if nxt is not None and len(nxt) == 1 else None)
    return NetLanes(lane_ids, lane_edges, length_m, lane_start, points, successors,
                    edge_params, edge_surfaces, source, speeds, allows, disallows, edges,
                    connections, location)


def _parse_shapes(shapes: list, lane_ids: list, source: str):
    """CSR offsets and (n, 3) points of the lanes' ``shape`` strings (sumolib's
    ``convertShape``: z = 0 where a point has two coordinates)."""
    counts = np.fromiter((s.count(" ") + 1 if s.strip() else 0 for s in shapes),
                         dtype=np.int64, count=len(shapes))
    # split() collapses repeated blanks; count on the split where the text is irregular
    lane_start = np.zeros(len(shapes) + 1, dtype=np.int64)
    np.cumsum(counts, out=lane_start[1:])
    commas = sum(s.count(",") for s in shapes)
    text = " ".join(shapes)
    if commas == 2 * int(lane_start[-1]) and len(text.split()) == lane_start[-1]:
        # every point has three coordinates: one parse for all of them
        values = text.replace(",", " ").split()
        try:
            points = np.array(values, dtype=float).reshape(-1, 3)
        except ValueError:
            points = None
        if points is not None:
            return lane_start, points
    return _parse_shapes_by_point(shapes, lane_ids, source)


def _parse_shapes_by_point(shapes, lane_ids, source):
    rows, counts = [], []
    for s, lane in zip(shapes, lane_ids):
        pts = s.split()
        counts.append(len(pts))
        for p in pts:
            try:
                c = [float(e) for e in p.split(",")]
            except ValueError:
                raise UserError(f"lane '{lane}' has a malformed shape point '{p}'",
                                where=source) from None
            if len(c) == 2:
                c.append(0.0)
            elif len(c) != 3:
                raise UserError(f"lane '{lane}' has a malformed shape point '{p}'",
                                where=source)
            rows.append(c)
    lane_start = np.zeros(len(shapes) + 1, dtype=np.int64)
    np.cumsum(counts, out=lane_start[1:])
    points = np.array(rows, dtype=float).reshape(-1, 3)
    return lane_start, points


#: SUMO's vehicle classes, as ``sumolib.net.lane.SUMO_VEHICLE_CLASSES`` (sumolib 1.28;
#: ``tests/test_road_graph_reader.py`` checks that they are the same): what a lane without
#: ``allow`` and ``disallow`` allows, and what ``disallow`` is taken from.
VEHICLE_CLASSES = frozenset((
    "public_emergency", "public_authority", "public_army", "public_transport", "transport",
    "lightrail", "cityrail", "rail_slow", "rail_fast",  # deprecated, still in the set
    "private", "emergency", "authority", "army", "vip", "passenger", "hov", "taxi", "bus",
    "coach", "delivery", "truck", "trailer", "tram", "rail_urban", "rail", "rail_electric",
    "motorcycle", "moped", "bicycle", "pedestrian", "evehicle", "ship", "container",
    "cable_car", "subway", "aircraft", "wheelchair", "scooter", "drone", "custom1", "custom2"))


def permissions(allow: str | None, disallow: str | None) -> frozenset:
    """The vClasses a lane allows, by sumolib's rule (``sumolib.net.lane.get_allowed``):
    neither attribute: every class; only ``allow``: its classes; ``disallow="all"``:
    none; else every class but the disallowed ones (``disallow`` wins over ``allow``)."""
    if allow is None and disallow is None:
        return VEHICLE_CLASSES
    if disallow is None:
        return frozenset(allow.split())
    if disallow == "all":
        return frozenset()
    return VEHICLE_CLASSES.difference(disallow.split())


def network_tables(net: NetLanes):
    """The :class:`roadload.routing.router.NetworkTables` of what :func:`read_net` read:
    the edges, lanes and connections of ``sumolib.net.readNet(net, withInternal=True)``
    (a lane's speed its ``speed``, its vClasses :func:`permissions`; a connection's
    ``via`` lane, its ``state`` and whether it has a ``tl``).

    Raises
    ------
    UserError
        A lane has no speed, or a connection names a lane the network does not have.
    """
    from roadload.routing.router import NetworkTables

    source = net.source
    edge_ids = [e[0] for e in net.edges]
    edge_code = {eid: i for i, eid in enumerate(edge_ids)}
    lane_code = {lane: i for i, lane in enumerate(net.lane_ids)}
    try:
        speed = np.array([float(x) for x in net.lane_speed])
    except (TypeError, ValueError):
        bad = next(i for i, x in enumerate(net.lane_speed) if not _is_number(x))
        raise UserError(f"lane '{net.lane_ids[bad]}' has no speed or a speed that is not "
                        f"a number ({net.lane_speed[bad]!r})", where=source) from None
    memo: dict = {}
    perms = []
    for key in zip(net.lane_allow, net.lane_disallow):
        p = memo.get(key)
        if p is None:
            p = memo[key] = permissions(*key)
        perms.append(p)
    n = len(net.connections)
    from_lane = np.empty(n, dtype=np.int64)
    to_lane = np.empty(n, dtype=np.int64)
    via_lane = np.empty(n, dtype=np.int64)
    tls = np.empty(n, dtype=bool)
    states = []
    for c, attrs in enumerate(net.connections):
        try:
            ends = (f"{attrs['from']}_{int(attrs['fromLane'])}",
                    f"{attrs['to']}_{int(attrs['toLane'])}", attrs.get("via") or None)
        except (KeyError, ValueError) as exc:
            raise UserError(f"connection {c + 1} of the network has a bad or missing "
                            f"attribute {exc}", where=source) from None
        codes = []
        for lane in ends:
            code = -1 if lane is None else lane_code.get(lane)
            if code is None:
                raise UserError(f"the connection from '{attrs['from']}' to '{attrs['to']}' "
                                f"names lane '{lane}', which the network does not have",
                                where=source)
            codes.append(code)
        from_lane[c], to_lane[c], via_lane[c] = codes
        states.append(attrs.get("state", ""))
        tls[c] = bool(attrs.get("tl"))
    return NetworkTables(
        edge_ids=edge_ids, edge_function=[e[1] for e in net.edges],
        edge_from_node=[e[2] for e in net.edges], edge_to_node=[e[3] for e in net.edges],
        lane_ids=list(net.lane_ids),
        lane_edge=np.array([edge_code[e] for e in net.lane_edge_ids], dtype=np.int64),
        lane_length_m=net.lane_length_m, lane_speed_mps=speed, lane_permissions=perms,
        lane_start=net.lane_start, points=net.points, conn_from_lane=from_lane,
        conn_to_lane=to_lane, conn_via_lane=via_lane, conn_state=states, conn_tls=tls)


def _is_number(x) -> bool:
    try:
        float(x)
    except (TypeError, ValueError):
        return False
    return True


def road_graph(net_file, *, net: NetLanes | None = None):
    """The :class:`roadload.routing.router.RoadGraph` of a network (its normal edges and
    lane connections, with the internal lanes between them and 3-D shapes).

    Parameters
    ----------
    net_file : str or path
        The SUMO network (``.net.xml`` or ``.net.xml.gz``).
    net : NetLanes, optional
        What :func:`read_net` already read from ``net_file`` (not read again).
    """
    from roadload.routing.router import RoadGraph

    if net is None:
        net = read_net(net_file)
    return RoadGraph.from_tables(network_tables(net), source=net.source)


def lane_index(net_file, *, curvature_threshold_rad: float | None = None,
               noise_m: float | None = None, warn_flat: bool = True, net: NetLanes | None = None):
    """The :class:`roadload.elevation.lane_index.LaneIndex` of a network.

    Parameters
    ----------
    net_file : str or path
        The SUMO network (``.net.xml`` or ``.net.xml.gz``); internal lanes are included.
    curvature_threshold_rad : float, optional
        |Δθ| at or below which a shape point counts as straight; by default derived
        from the elevation noise at each point. [rad]
    noise_m : float, optional
        Bound on the error of the network's z. By default the largest
        ``roadload.elevationNoise`` recorded on its edges by ``roadload build``,
        else :data:`roadload.elevation.surface.DEFAULT_NOISE_M`. [m]
    warn_flat : bool
        Log a warning when the network has no z at all (every grade zero).
    net : NetLanes, optional
        What :func:`read_net` already read from ``net_file`` (not read again).
    """
    from roadload.elevation.lane_index import NOISE_PARAM, LaneIndex, PackedShapes

    if net is None:
        net = read_net(net_file)
    source = net.source
    if noise_m is None:
        recorded = []
        for eid, params in net.edge_params.items():
            value = params.get(NOISE_PARAM)
            if value is not None:
                try:
                    recorded.append(float(value))
                except ValueError:
                    raise UserError(f"edge '{eid}': {NOISE_PARAM} is not a number "
                                    f"({value!r})", where=source) from None
        if recorded:
            noise_m = max(recorded)
    index = LaneIndex(net.lane_ids, net.lane_edge_ids, net.lane_length_m,
                      PackedShapes(net.lane_start, net.points),
                      curvature_threshold_rad=curvature_threshold_rad, noise_m=noise_m,
                      source=source)
    code_of = index.code_of
    index.successor_code = np.array([code_of.get(x, -1) if x else -1
                                     for x in net.successor_ids], dtype=np.int64)
    if warn_flat and not index.has_elevation:
        log.warning("%s: the network has no elevation (no z on any lane): every grade "
                    "will be zero", source)
    return index


# ------------------------------------------------------------------ the cache

#: Cached indexes kept; the least recently written beyond this are removed.
_CACHE_KEEP = 8


def cache_dir() -> Path | None:
    """Where lane indexes are cached: ``$ROADLOAD_CACHE_DIR``, else
    ``$XDG_CACHE_HOME/roadload`` (``~/.cache/roadload``); None (no cache) when
    ``ROADLOAD_CACHE_DIR`` is set to an empty string."""
    import os

    env = os.environ.get("ROADLOAD_CACHE_DIR")
    if env is not None:
        return Path(env) if env.strip() else None
    base = os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache"
    return Path(base) / "roadload"


def _cache_key(data: bytes, **options) -> str:
    import hashlib

    import roadload.elevation.lane_index
    import roadload.elevation.surface
    import roadload.io.surfaces

    h = hashlib.blake2b(data, digest_size=20)
    # the code that decides what the index holds: a change in it is a new key
    for module in (roadload.elevation.lane_index, roadload.elevation.surface,
                   roadload.io.surfaces, sys.modules[__name__]):
        h.update(Path(module.__file__).read_bytes())
    h.update(np.__version__.encode())
    h.update(repr(sorted(options.items())).encode())
    return h.hexdigest()


#: LaneIndex attributes rebuilt rather than stored.
_DERIVED = ("code_of", "source")


def _index_state(index, surfaces) -> dict:
    arrays = {}
    for k, v in vars(index).items():
        if k in _DERIVED:
            continue
        if isinstance(v, np.ndarray):
            arrays[f"a_{k}"] = v
        elif isinstance(v, list):  # of str: one text and the offsets of its pieces
            arrays[f"l_{k}"] = np.array("".join(v))
            arrays[f"o_{k}"] = np.cumsum([0] + [len(x) for x in v], dtype=np.int64)
        else:  # bool, float, None
            arrays[f"s_{k}"] = np.array(json.dumps(v))
    surf = [surfaces.get(e, (None, None)) for e in index.edge_ids]
    arrays["surfaces"] = np.array(json.dumps(surf))
    return arrays


def _index_from_state(state, source: str):
    from roadload.elevation.lane_index import LaneIndex

    index = LaneIndex.__new__(LaneIndex)
    d = {}
    for k in state.files:
        if k.startswith("a_"):
            d[k[2:]] = state[k]
        elif k.startswith("l_"):
            text, offsets = str(state[k]), state["o_" + k[2:]].tolist()
            d[k[2:]] = [text[a:b] for a, b in zip(offsets[:-1], offsets[1:])]
        elif k.startswith("s_"):
            d[k[2:]] = json.loads(str(state[k]))
    d["code_of"] = {lane: i for i, lane in enumerate(d["lane_ids"])}
    d["source"] = source
    index.__dict__.update(d)
    surfaces = {e: tuple(s) for e, s in zip(d["edge_ids"], json.loads(str(state["surfaces"])))}
    return index, surfaces


def cached_lane_index(net_file, *, warn_flat: bool = True):
    """The lane index of a network and its edges' surfaces, from the cache when it holds
    this network: ``(LaneIndex, {edge id: (surface, type)})``.

    The cache is keyed by the network file's content (BLAKE2b of its bytes) and by the
    code that builds the index (the sources of this module, the lane index and the
    surface modules, and NumPy's version), so an entry is never stale: a changed
    network or a changed reader is a new key. Entries are written to a temporary file
    and renamed into place, so that two runs starting at once never read half a file
    (both may build the index; the last rename wins, with the same content). A cache
    that cannot be read or written is passed over (logged at debug level): the index
    is then built from the file as without a cache. The loaded index is identical,
    array for array, to the one :func:`lane_index` builds (``tests/test_net_reader.py``).
    """
    import os
    import tempfile

    path = Path(net_file)
    if not path.is_file():
        raise UserError("network file not found", where=str(path))
    directory = cache_dir()
    key = None
    if directory is not None:
        with open(path, "rb") as f:
            key = _cache_key(f.read())
        entry = directory / f"lanes-{key}.npz"
        try:
            with np.load(entry, allow_pickle=False) as state:
                index, surfaces = _index_from_state(state, str(path))
            if warn_flat and not index.has_elevation:
                log.warning("%s: the network has no elevation (no z on any lane): every "
                            "grade will be zero", path)
            log.debug("%s: lane index from the cache %s", path, entry)
            return index, surfaces
        except FileNotFoundError:
            pass
        except Exception as exc:  # a damaged entry: build again, replace it
            log.debug("lane index cache %s not usable (%s): building the index", entry, exc)
    net = read_net(path)
    index = lane_index(path, net=net, warn_flat=warn_flat)
    surfaces = net.edge_surfaces
    if key is not None:
        try:
            directory.mkdir(parents=True, exist_ok=True)
            fd, tmp = tempfile.mkstemp(dir=directory, prefix=".lanes-", suffix=".npz.tmp")
            try:
                with os.fdopen(fd, "wb") as f:
                    np.savez(f, **_index_state(index, surfaces))
                os.replace(tmp, entry)
            except BaseException:
                Path(tmp).unlink(missing_ok=True)
                raise
            _prune(directory)
        except OSError as exc:
            log.debug("lane index not cached in %s: %s", directory, exc)
    return index, surfaces


def _prune(directory: Path) -> None:
    entries = sorted(directory.glob("lanes-*.npz"), key=lambda p: p.stat().st_mtime)
    for p in entries[:-_CACHE_KEEP]:
        p.unlink(missing_ok=True)
