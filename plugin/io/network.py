"""SUMO networks with elevation on their lanes, built with ``netconvert``.

Three ways to get z onto the lanes, all ending in one netconvert run that this module
controls (and checks):

* :func:`build_from_profile` — a road from an elevation profile: plain-XML nodes and
  edges whose shapes carry (x, y, z) at every resampled point. With WGS84 positions the
  road lies at its real place (netconvert projects lon/lat to UTM, ``--proj.utm``, and
  writes the ``<location>`` that keeps the geo-reference); without, a straight road.
* :func:`apply_dem` — an existing network over a GeoTIFF DEM: densify the geometry,
  write it out as plain XML, set z from the DEM (read by :mod:`roadload.elevation.dem`, bilinear)
  at every node and shape point, and rebuild.
* :func:`apply_profile` — an existing network and a profile matched to a chain of edges
  (edge ids in order): distance along the chain -> z.

netconvert facts this relies on (SUMO 1.28; see docs/elevation.md, "SUMO networks"):

* ``--geometry.max-grade.fix`` is **on** by default: edges steeper than
  ``--geometry.max-grade`` (default 10 %) are smoothed. Off here: the grades are data.
* ``--precision`` defaults to 2 decimals, for z too: 1 cm steps, i.e. ±0.5 % of grade
  noise on 2 m pieces. Written with 4 here.
* Heights are kept only at shape points; a segment is straight between them. So the
  geometry is densified (``--geometry.max-segment-length``) before a DEM is applied.
* ``--heightmap.geotiff`` exists in the wheel (it has GDAL), but it reads the raster as
  16-bit integers (whole metres), expects it in WGS84 lon/lat whatever its CRS, and
  interpolates on a triangle of three pixel centres: too coarse for grades of a
  few per cent, so the DEM is read and sampled here instead.
* A lane's ``length`` is the 3-D length of its shape, so the length-geometry factor is
  1 unless a length is given; lane shapes are offset sideways from the edge's line
  and cut back at junctions.
* Where a lane is cut back at a real junction, netconvert gives the cut point the
  node's z (``NBEdge::startShapeAt``), a few metres from the node: a step in the piece
  next to every junction. After netconvert, :func:`_relevel_lanes` puts the surface's
  own z back on those points and on the internal lanes of the junction.
"""

from __future__ import annotations

import logging
import os
import subprocess
import tempfile
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from pathlib import Path
from typing import Iterable, Sequence

import numpy as np

from roadload.errors import UserError
from roadload.io.outputs import atomic_file
from roadload.io.sumo_tools import binary, proj_data_env
from roadload.physics.constants import KMH_PER_MPS

from roadload.elevation.lane_index import NOISE_PARAM, LaneIndex
from roadload.io.net import lane_index
from roadload.elevation.profile import Profile
from roadload.elevation.surface import DEFAULT_NOISE_M, DEFAULT_SPACING_M, estimate_surface

log = logging.getLogger(__name__)

#: Grade above which a warning names the edge: AASHTO, "A Policy on Geometric Design of
#: Highways and Streets" (the Green Book), chapter 5, local urban streets: grades should
#: stay below 15 %. netconvert's own warning threshold is 10 % (``--geometry.max-grade``).
DEFAULT_MAX_GRADE_PERCENT = 15.0
#: Default spacing of shape points when a DEM or profile is applied to a network. [m]
DEFAULT_SEGMENT_M = 2.0
#: Decimals of every coordinate netconvert writes (its default, 2, quantises z to 1 cm).
PRECISION = 4

#: Options for every netconvert run that writes z (see the module docstring).
NETCONVERT_OPTIONS = (
    "--geometry.max-grade.fix", "false",
    "--precision", str(PRECISION),
)


@dataclass
class BuildReport:
    """What a build produced, for the command's summary."""

    net_file: Path
    n_edges: int = 0
    n_lanes: int = 0
    has_elevation: bool = False
    z_min_m: float = float("nan")
    z_max_m: float = float("nan")
    max_grade_percent: dict = field(default_factory=dict)   # edge id -> max |grade| [%]
    steep_edges: list = field(default_factory=list)         # edges above the limit
    notes: list = field(default_factory=list)

    def summary(self) -> dict:
        steepest = max(self.max_grade_percent.items(), key=lambda kv: kv[1], default=(None, 0.0))
        return {"net_file": str(self.net_file), "edges": self.n_edges, "lanes": self.n_lanes,
                "has_elevation": self.has_elevation, "z_min_m": self.z_min_m,
                "z_max_m": self.z_max_m, "steepest_edge": steepest[0],
                "steepest_grade_percent": steepest[1], "steep_edges": list(self.steep_edges),
                "notes": list(self.notes)}


# --------------------------------------------------------------------------- netconvert

def run_netconvert(args: Sequence[str], *, where: str) -> str:
    """Run netconvert; a failure is a :class:`UserError` quoting its error lines."""
    cmd = [binary("netconvert"), *map(str, args)]
    log.debug("running %s", " ".join(cmd))
    env = proj_data_env(dict(os.environ))
    proc = subprocess.run(cmd, capture_output=True, text=True, env=env)
    out = (proc.stdout or "") + (proc.stderr or "")
    for line in out.splitlines():
        if line.startswith("Warning:") and "SUMO_HOME" not in line:
            log.debug("netconvert: %s", line)
    if proc.returncode != 0:
        errors = [ln for ln in out.splitlines() if ln.startswith("Error")] or out.splitlines()[-3:]
        raise UserError("netconvert failed: " + " | ".join(errors), where=where)
    return out


def _atomic_file(out_path: Path):
    """Yield a temporary path next to ``out_path``; rename it into place on success."""
    return atomic_file(out_path, flag="-o/--output", default_suffix=".xml")


def _fmt(v: float) -> str:
    return f"{v:.{PRECISION}f}"


def _shape_str(xyz: np.ndarray, geo: bool = False) -> str:
    if geo:  # lon, lat to 1e-8 degree (about 1 mm)
        return " ".join(f"{x:.8f},{y:.8f},{z:.{PRECISION}f}" for x, y, z in xyz)
    return " ".join(",".join(_fmt(c) for c in p) for p in xyz)


def _write_xml(root: ET.Element, path: Path) -> None:
    ET.indent(root)
    ET.ElementTree(root).write(path, encoding="UTF-8", xml_declaration=True)


# --------------------------------------------------------------------------- checks

def check_network(net_file, *, max_grade_percent: float = DEFAULT_MAX_GRADE_PERCENT,
                  index: LaneIndex | None = None, name: str | None = None) -> BuildReport:
    """Grades and elevation of a built network; warns (does not fail) on steep edges.

    Parameters
    ----------
    net_file : path
        The network.
    max_grade_percent : float
        Grade above which an edge is named in a warning. [%]
    name : str, optional
        The name to use in messages (the final file, when checking a temporary one).

    Returns
    -------
    BuildReport
    """
    index = index or lane_index(net_file, warn_flat=False)
    name = name or str(net_file)
    report = BuildReport(Path(net_file), has_elevation=index.has_elevation)
    z = index.elevation_pt_m
    if z.size:
        report.z_min_m, report.z_max_m = float(z.min()), float(z.max())
    grade = np.abs(np.tan(index.grade_rad)) * 100.0
    # the last point of each lane repeats the lane's last piece: no harm for a max
    lane_max = np.maximum.reduceat(grade, index.lane_start[:-1]) if grade.size else grade
    per_edge: dict[str, float] = {}
    for code, g in enumerate(lane_max):
        edge = index.edge_ids[index.lane_edge_code[code]]
        per_edge[edge] = max(per_edge.get(edge, 0.0), float(g))
    report.n_lanes = len(index)
    report.n_edges = sum(1 for e in per_edge if not e.startswith(":"))
    report.max_grade_percent = {e: round(g, 3) for e, g in sorted(per_edge.items())}
    for edge, g in sorted(per_edge.items(), key=lambda kv: -kv[1]):
        if g > max_grade_percent:
            what = (f"junction '{edge[1:].rsplit('_', 1)[0]}' (internal edge '{edge}')"
                    if edge.startswith(":") else f"edge '{edge}'")
            log.warning("%s: %s has a grade of %.1f %% (above %.0f %%, implausible for a road: "
                        "check the elevation data)", name, what, g, max_grade_percent)
            report.steep_edges.append(edge)
    if not index.has_elevation:
        log.warning("%s: the network has no elevation (no z on any lane): every grade will "
                    "be zero", name)
        report.notes.append("no elevation: every grade is zero")
    return report


# --------------------------------------------------------------------------- lane z after netconvert

def _read_net_tree(path: Path) -> ET.ElementTree:
    parser = ET.XMLParser(target=ET.TreeBuilder(insert_comments=True))
    try:
        return ET.parse(path, parser=parser)
    except ET.ParseError as exc:
        raise UserError(f"not a readable SUMO network ({exc})", where=str(path)) from None


def _relevel_lanes(net_path: Path, pick, z_at) -> int:
    """Set the z of chosen lane points in a built network, in place.

    netconvert sets the point where a lane is cut back at a junction to the junction
    node's z (``NBEdge::startShapeAt``: "make 'real' intersections flat"), a few metres
    from the node, which turns the piece next to every junction into a step. This puts
    the surface's own z back on those points (and on the internal lanes between them).

    Parameters
    ----------
    net_path : path
        The network, rewritten in place.
    pick : callable(edge_element, lane_element, n_points) -> bool mask or None
        Which points of a lane to re-level (None: none).
    z_at : callable(xy (n, 2) array) -> z array (NaN: keep)
        The surface height at the chosen points. [m]

    Returns
    -------
    int
        The number of points changed.
    """
    tree = _read_net_tree(net_path)
    jobs, chunks = [], []
    for edge in tree.getroot().iter("edge"):
        for lane in edge.iter("lane"):
            pts = _parse_shape(lane.get("shape"))
            mask = pick(edge, lane, len(pts))
            if mask is None or not np.any(mask):
                continue
            jobs.append((lane, pts, np.asarray(mask, dtype=bool)))
            chunks.append(pts[mask, :2])
    if not jobs:
        return 0
    z = np.asarray(z_at(np.concatenate(chunks)), dtype=float)
    parts = np.split(z, np.cumsum([len(c) for c in chunks])[:-1])
    changed = 0
    for (lane, pts, mask), zn in zip(jobs, parts):
        keep = ~np.isfinite(zn)
        new = pts.copy()
        new[mask, 2] = np.where(keep, pts[mask, 2], zn)
        if np.array_equal(new, pts):
            continue
        old_len = float(np.sum(np.linalg.norm(np.diff(pts, axis=0), axis=1)))
        new_len = float(np.sum(np.linalg.norm(np.diff(new, axis=0), axis=1)))
        lane.set("shape", _shape_str(new))
        # SUMO's lane length is the 3-D shape length unless it was given: follow it
        if abs(float(lane.get("length", old_len)) - old_len) <= 0.011:
            lane.set("length", f"{max(new_len, 0.1):.2f}")
        changed += int(np.count_nonzero(np.abs(new[:, 2] - pts[:, 2]) > 1e-3))
    tree.write(net_path, encoding="UTF-8", xml_declaration=True)
    return changed


def _road_lines(net_path: Path, edge_ids: Sequence[str]) -> np.ndarray:
    """The (x, y, z) centre line of a chain of edges of a built network (edge shapes)."""
    tree = _read_net_tree(net_path)
    junctions = {j.get("id"): j for j in tree.getroot().iter("junction")}
    edges = {e.get("id"): e for e in tree.getroot().iter("edge")}
    line = []
    for eid in edge_ids:
        e = edges[eid]
        if e.get("shape"):
            pts = _parse_shape(e.get("shape"))
        else:
            a, b = junctions[e.get("from")], junctions[e.get("to")]
            pts = np.array([[float(a.get(k, 0.0)) for k in "xyz"],
                            [float(b.get(k, 0.0)) for k in "xyz"]])
        line.append(pts if not line else pts[1:])
    return np.concatenate(line)


def _relevel_along(net_path: Path, chain: Sequence[str], road_edges: set[str],
                   nodes: set[str], z_along) -> int:
    """Re-level the lanes of ``road_edges``, the internal lanes of ``nodes`` and the cut
    ends of the other lanes at ``nodes`` with ``z_along(station)`` along ``chain``."""
    line = _road_lines(net_path, chain)
    station = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(line[:, :2], axis=0).T))])

    def pick(edge, lane, n):
        eid = edge.get("id")
        if eid in road_edges:
            return np.ones(n, dtype=bool)
        if edge.get("function") == "internal":
            return np.ones(n, dtype=bool) if eid[1:].rsplit("_", 1)[0] in nodes else None
        mask = np.zeros(n, dtype=bool)
        mask[0] = edge.get("from") in nodes
        mask[-1] |= edge.get("to") in nodes
        return mask

    def z_at(xy):
        s, _ = _project(xy, line[:, :2], station)
        return z_along(s)

    return _relevel_lanes(net_path, pick, z_at)

# --------------------------------------------------------------------------- from a profile

def build_from_profile(profile: Profile, out_net, *, spacing_m: float = DEFAULT_SPACING_M,
                       smooth_m: float | None = None, road_id: str = "road",
                       two_way: bool = True, lanes: int = 1, speed_mps: float = 50 / KMH_PER_MPS,
                       lefthand: bool = False, split_at_m: Iterable[float] = (),
                       extra_nodes: Sequence[Path] = (), extra_edges: Sequence[Path] = (),
                       extra_connections: Sequence[Path] = (),
                       noise_m: float = DEFAULT_NOISE_M,
                       max_grade_percent: float = DEFAULT_MAX_GRADE_PERCENT,
                       netconvert_args: Sequence[str] = ()) -> BuildReport:
    """Build a SUMO network of the road described by an elevation profile.

    The profile is resampled at ``spacing_m`` (:func:`roadload.elevation.surface.estimate_surface`,
    optionally smoothed); every sample becomes a shape point (x, y, z) of the road's
    edges, so the lanes reproduce the resampled profile piece by piece (eq 35).

    Parameters
    ----------
    profile : Profile
        Elevation along the road; with ``lat_deg``/``lon_deg`` the road is placed at
        its real position (UTM, netconvert ``--proj.utm``), else along the x axis.
    out_net : path
        The ``.net.xml`` to write (written atomically).
    spacing_m : float
        Spacing d of the shape points (section 4.4.2: d ≤ wheelbase). [m]
    smooth_m : float or None
        Smoothing window, as in :func:`roadload.elevation.surface.estimate_surface`. [m]
    road_id : str
        Edge id of the road (``-road_id`` the other direction); with splits the edges
        are ``road_id_1``, ``road_id_2``, ... and the nodes ``road_id_n0``, ``_n1``, ...
    two_way : bool
        Also build the opposite direction, with the same z (the same road).
    lanes : int
        Lanes per direction.
    speed_mps : float
        Speed limit. [m/s]
    lefthand : bool
        Left-hand traffic (India, UK, ...).
    split_at_m : iterable of float
        Distances where the road is split into separate edges (nodes where side streets
        can join; snapped to the nearest sample). [m]
    extra_nodes, extra_edges, extra_connections : sequence of path
        More plain-XML files for netconvert (side streets). Give them in the same
        coordinates as the road: lon/lat when the profile has positions.
    noise_m : float
        Bound on the error of the profile's elevations, recorded on the edges
        (``roadload.elevationNoise``) for the lane index's straight threshold. [m]
    max_grade_percent : float
        Grade above which an edge is named in a warning. [%]
    netconvert_args : sequence of str
        More netconvert options.

    Returns
    -------
    BuildReport
    """
    where = profile.source
    if lanes < 1:
        raise UserError(f"lanes must be at least 1, got {lanes}", where=where)
    if not speed_mps > 0:
        raise UserError(f"speed must be positive, got {speed_mps} m/s", where=where)
    surface = estimate_surface(profile, spacing_m, smooth_m=smooth_m, noise_m=noise_m)
    dist = surface.distance_m - surface.distance_m[0]
    z = surface.elevation_m
    geo = surface.lat_deg is not None and surface.lon_deg is not None
    if geo:
        xy = np.column_stack([surface.lon_deg, surface.lat_deg])
    else:
        xy = np.column_stack([dist, np.zeros_like(dist)])
    xyz = np.column_stack([xy, z])

    # split points -> sample indices
    splits = [float(v) for v in split_at_m]
    for v in splits:
        if not 0 < v < dist[-1]:
            raise UserError(f"split at {v:g} m is outside the road (0 … {dist[-1]:.1f} m)",
                            where=where)
    cuts = sorted({int(np.argmin(np.abs(dist - v))) for v in splits})
    if len(cuts) != len(splits) or (cuts and (cuts[0] == 0 or cuts[-1] == len(dist) - 1)):
        raise UserError(f"splits {', '.join(f'{v:g}' for v in splits)} m must lie inside the "
                        f"road and at least one sample ({surface.spacing_m:.3g} m) apart",
                        where=where)
    bounds = [0, *cuts, len(dist) - 1]
    n_parts = len(bounds) - 1
    node_ids = [f"{road_id}_n{k}" for k in range(n_parts + 1)]
    edge_ids = [road_id] if n_parts == 1 else [f"{road_id}_{k + 1}" for k in range(n_parts)]

    with tempfile.TemporaryDirectory(prefix="roadload-build-") as tmp:
        tmp = Path(tmp)
        nodes = ET.Element("nodes")
        for nid, i in zip(node_ids, bounds):
            ET.SubElement(nodes, "node", id=nid, x=f"{xy[i, 0]:.8f}" if geo else _fmt(xy[i, 0]),
                          y=f"{xy[i, 1]:.8f}" if geo else _fmt(xy[i, 1]), z=_fmt(z[i]))
        edges = ET.Element("edges")
        for k, eid in enumerate(edge_ids):
            i0, i1 = bounds[k], bounds[k + 1]
            part = xyz[i0:i1 + 1]
            for rev, (fid, tid, shp) in enumerate([(node_ids[k], node_ids[k + 1], part),
                                                   (node_ids[k + 1], node_ids[k], part[::-1])]):
                if rev and not two_way:
                    continue
                e = ET.SubElement(edges, "edge", id=("-" + eid) if rev else eid, **{
                    "from": fid, "to": tid, "numLanes": str(lanes), "speed": f"{speed_mps:.4f}",
                    "priority": "10", "shape": _shape_str(shp, geo)})
                ET.SubElement(e, "param", key=NOISE_PARAM, value=repr(float(noise_m)))
                ET.SubElement(e, "param", key="roadload.elevationSource",
                              value=Path(str(profile.source)).name)
        nod, edg = tmp / "road.nod.xml", tmp / "road.edg.xml"
        _write_xml(nodes, nod)
        _write_xml(edges, edg)
        args = ["--node-files", ",".join(map(str, [nod, *extra_nodes])),
                "--edge-files", ",".join(map(str, [edg, *extra_edges]))]
        if extra_connections:
            args += ["--connection-files", ",".join(map(str, extra_connections))]
        if geo:
            args += ["--proj.utm"]
        if lefthand:
            args += ["--lefthand"]
        args += [*NETCONVERT_OPTIONS, "--geometry.max-grade", repr(float(max_grade_percent)),
                 *netconvert_args]
        with _atomic_file(Path(out_net)) as tmp_net:
            run_netconvert([*args, "--output-file", str(tmp_net)], where=where)
            forward = list(edge_ids)
            road = set(forward) | ({"-" + e for e in forward} if two_way else set())
            line = _road_lines(tmp_net, forward)
            station = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(line[:, :2], axis=0).T))])
            n_fixed = _relevel_along(tmp_net, forward, road, set(node_ids),
                                     lambda s_: np.interp(s_, station, line[:, 2]))
            report = check_network(tmp_net, max_grade_percent=max_grade_percent,
                                   name=str(out_net))
    report.net_file = Path(out_net)
    report.notes.append(f"{len(dist)} samples at {surface.spacing_m:.4g} m from {where}")
    if n_fixed:
        report.notes.append(f"{n_fixed} lane points at junctions re-levelled to the profile")
    return report


# --------------------------------------------------------------------------- plain XML round trip

@dataclass
class _Plain:
    """A network as netconvert's plain XML (nodes, edges, connections, ... + config)."""

    dir: Path
    prefix: Path
    nodes: ET.ElementTree
    edges: ET.ElementTree

    @property
    def config(self) -> Path:
        return self.prefix.with_name(self.prefix.name + ".netccfg")

    def save(self) -> None:
        self.nodes.write(self.prefix.with_name(self.prefix.name + ".nod.xml"),
                         encoding="UTF-8", xml_declaration=True)
        self.edges.write(self.prefix.with_name(self.prefix.name + ".edg.xml"),
                         encoding="UTF-8", xml_declaration=True)


def _to_plain(net_file: Path, tmp: Path, max_segment_m: float | None) -> _Plain:
    """Write the network as plain XML, its geometry split into pieces ≤ max_segment_m."""
    if not Path(net_file).is_file():
        raise UserError("network file not found", where=str(net_file))
    prefix = tmp / "plain"
    args = ["--sumo-net-file", str(net_file), "--plain-output-prefix", str(prefix),
            "--output-file", str(tmp / "densified.net.xml"), *NETCONVERT_OPTIONS]
    if max_segment_m:
        args += ["--geometry.max-segment-length", repr(float(max_segment_m))]
    run_netconvert(args, where=str(net_file))
    _keep_lanes_as_they_are(Path(f"{prefix}.typ.xml"))
    return _Plain(tmp, prefix, ET.parse(f"{prefix}.nod.xml"), ET.parse(f"{prefix}.edg.xml"))


#: Attributes of an edge type that make netconvert add lanes to every edge of the type.
_LANE_ADDING_TYPE_ATTRS = ("sidewalkWidth", "bikeLaneWidth")


def _keep_lanes_as_they_are(types_file: Path) -> None:
    """Drop the sidewalk and bike-lane widths from the plain types.

    The plain edges list every lane the network has, sidewalks and bike lanes included.
    A type's ``sidewalkWidth`` (an OSM import records the typemap's, also for streets
    that got no sidewalk) would make the rebuild add a sidewalk to every edge of that
    type: on SUMO's Berlin network (tools/game/DRT) 28 new lanes that move the road lane
    to index 1 and leave trips without a route.
    """
    if not types_file.is_file():
        return
    tree = ET.parse(types_file)
    changed = False
    for t in tree.getroot().iter("type"):
        for attr in _LANE_ADDING_TYPE_ATTRS:
            if attr in t.attrib:
                del t.attrib[attr]
                changed = True
    if changed:
        tree.write(types_file, encoding="UTF-8", xml_declaration=True)


def _parse_shape(s: str) -> np.ndarray:
    pts = [tuple(map(float, p.split(","))) for p in s.split()]
    return np.array([p if len(p) == 3 else (p[0], p[1], 0.0) for p in pts], dtype=float)


def _plain_points(plain: _Plain):
    """Every (x, y) the plain network has: nodes, edge shapes, custom lane shapes.

    Returns the (n, 2) array and a list of setters that write z back, one per element.
    """
    chunks, setters = [], []
    for node in plain.nodes.getroot().iter("node"):
        chunks.append(np.array([[float(node.get("x")), float(node.get("y"))]]))
        setters.append(("node", node))
    for edge in plain.edges.getroot().iter("edge"):
        if edge.get("shape"):
            chunks.append(_parse_shape(edge.get("shape"))[:, :2])
            setters.append(("shape", edge))
        for lane in edge.iter("lane"):
            if lane.get("shape"):
                chunks.append(_parse_shape(lane.get("shape"))[:, :2])
                setters.append(("shape", lane))
    return chunks, setters


def _write_z(chunks, setters, z_chunks) -> None:
    for (kind, el), xy, z in zip(setters, chunks, z_chunks):
        if kind == "node":
            el.set("z", _fmt(float(z[0])))
        else:
            el.set("shape", _shape_str(np.column_stack([xy, z])))


def _set_noise(plain: _Plain, noise_m: float, source: str) -> None:
    for edge in plain.edges.getroot().iter("edge"):
        for p in [p for p in edge.findall("param") if p.get("key") in
                  (NOISE_PARAM, "roadload.elevationSource")]:
            edge.remove(p)
        ET.SubElement(edge, "param", key=NOISE_PARAM, value=repr(float(noise_m)))
        ET.SubElement(edge, "param", key="roadload.elevationSource", value=source)


def _rebuild(plain: _Plain, out_net: Path, max_grade_percent: float, where: str,
             netconvert_args: Sequence[str] = (), relevel=None) -> BuildReport:
    """Build the network from the edited plain XML; ``relevel(tmp_net)`` then fixes the
    lane points netconvert flattened at junctions (see :func:`_relevel_lanes`)."""
    plain.save()
    with _atomic_file(Path(out_net)) as tmp_net:
        run_netconvert(["--configuration-file", str(plain.config), "--output-file", str(tmp_net),
                        *NETCONVERT_OPTIONS, "--geometry.max-grade", repr(float(max_grade_percent)),
                        *netconvert_args], where=where)
        n_fixed = relevel(tmp_net) if relevel else 0
        report = check_network(tmp_net, max_grade_percent=max_grade_percent, name=str(out_net))
    if n_fixed:
        report.notes.append(f"{n_fixed} lane points at junctions re-levelled")
    report.net_file = Path(out_net)
    return report


def _location(plain: _Plain) -> dict:
    loc = plain.nodes.getroot().find("location")
    return dict(loc.attrib) if loc is not None else {}


# --------------------------------------------------------------------------- from a DEM

def apply_dem(net_file, dem_file, out_net, *, max_segment_m: float = DEFAULT_SEGMENT_M,
              noise_m: float = DEFAULT_NOISE_M,
              max_grade_percent: float = DEFAULT_MAX_GRADE_PERCENT,
              netconvert_args: Sequence[str] = ()) -> BuildReport:
    """Put the heights of a GeoTIFF DEM on an existing network.

    The geometry is first split into pieces of at most ``max_segment_m`` (netconvert
    keeps heights only at shape points, so a bump between two far-apart points would
    be lost); then every node and shape point gets z from the DEM, bilinear
    (:class:`roadload.elevation.dem.Dem`), and the network is rebuilt.

    Positions: a network with a geo-reference (``<location projParameter="+proj=utm
    ...">``, as netconvert writes for OSM) is matched to a DEM in WGS84 lon/lat or in
    any WGS84 UTM zone; a network without one is taken to be in the DEM's own
    (projected) coordinates, shifted by the network's ``netOffset``.

    Parameters
    ----------
    net_file, dem_file, out_net : path
    max_segment_m : float
        Longest piece between shape points after densifying. [m]
    noise_m : float
        Bound on the DEM's height error, recorded on the edges for the lane index. [m]
    max_grade_percent : float
        Grade above which an edge is named in a warning. [%]

    Returns
    -------
    BuildReport
    """
    from roadload.elevation.dem import Dem, net_xy_to_dem

    dem = Dem.read(dem_file)
    if not max_segment_m > 0:
        raise UserError(f"segment length must be positive, got {max_segment_m} m", where=str(net_file))
    with tempfile.TemporaryDirectory(prefix="roadload-dem-") as tmp:
        plain = _to_plain(Path(net_file), Path(tmp), max_segment_m)
        chunks, setters = _plain_points(plain)
        xy = np.concatenate(chunks) if chunks else np.zeros((0, 2))
        dx, dy = net_xy_to_dem(xy[:, 0], xy[:, 1], _location(plain), dem, where=str(net_file))
        z = dem.sample(dx, dy)
        outside = ~np.isfinite(z)
        if outside.all():
            raise UserError(f"the network lies entirely outside the DEM {dem.source} "
                            f"(DEM bounds {dem.bounds_text()})", where=str(net_file))
        if outside.any():
            log.warning("%s: %d of %d points lie outside the DEM or on no-data cells; they "
                        "get the height of the nearest point that has one", net_file,
                        int(outside.sum()), outside.size)
            good = np.flatnonzero(~outside)
            from scipy.spatial import cKDTree

            _, nearest = cKDTree(xy[good]).query(xy[outside])
            z[outside] = z[good[nearest]]
        z_chunks = np.split(z, np.cumsum([len(c) for c in chunks])[:-1])
        _write_z(chunks, setters, z_chunks)
        _set_noise(plain, noise_m, Path(str(dem_file)).name)
        location = _location(plain)

        def dem_z(xy):
            return dem.sample(*net_xy_to_dem(xy[:, 0], xy[:, 1], location, dem, where=str(net_file)))

        def relevel(path):  # every lane point on the DEM (no data: keep netconvert's z)
            return _relevel_lanes(path, lambda edge, lane, n: np.ones(n, dtype=bool), dem_z)

        report = _rebuild(plain, Path(out_net), max_grade_percent, str(net_file),
                          netconvert_args, relevel)
    report.notes.append(f"heights from {Path(str(dem_file)).name}, geometry densified to "
                        f"≤ {max_segment_m:g} m")
    return report


# --------------------------------------------------------------------------- profile on a chain

def apply_profile(net_file, profile: Profile, edge_ids: Sequence[str], out_net, *,
                  max_segment_m: float | None = None, noise_m: float = DEFAULT_NOISE_M,
                  lateral_tolerance_m: float = 15.0,
                  max_grade_percent: float = DEFAULT_MAX_GRADE_PERCENT,
                  netconvert_args: Sequence[str] = ()) -> BuildReport:
    """Put a profile on a chain of edges of an existing network.

    The chain (edge ids in driving order, each starting where the previous one ends)
    is measured along its geometry from the start of the first edge; the profile's
    distance 0 is that start, and a point at distance s along the chain gets the
    profile's elevation at s (linear between samples). The geometry is first split
    into pieces no longer than ``max_segment_m`` (default: the profile's own mean
    spacing). Other points of the network within ``lateral_tolerance_m`` of the chain
    (the other direction of a two-way road, junction nodes) get the z of their
    projection onto it; when the network had no elevation at all, every point
    farther away gets the z of the nearest chain point (so that side streets do not
    drop to z = 0 at the junction); otherwise they keep their own z.

    Parameters
    ----------
    net_file : path
    profile : Profile
    edge_ids : sequence of str
        The chain, in order.
    out_net : path
    max_segment_m : float or None
        Longest piece after densifying. [m]
    noise_m : float
        Bound on the profile's height error, recorded on the edges. [m]
    lateral_tolerance_m : float
        How far from the chain a point still counts as on the same road. [m]
    max_grade_percent : float
        Grade above which an edge is named in a warning. [%]

    Returns
    -------
    BuildReport
    """
    where = str(net_file)
    edge_ids = [e.strip() for e in edge_ids if e.strip()]
    if not edge_ids:
        raise UserError("no edges given for the profile", where=where)
    if max_segment_m is None:
        max_segment_m = max(profile.length_m / (len(profile) - 1), 0.1)
    with tempfile.TemporaryDirectory(prefix="roadload-chain-") as tmp:
        plain = _to_plain(Path(net_file), Path(tmp), max_segment_m)
        nodes = {n.get("id"): n for n in plain.nodes.getroot().iter("node")}
        edges = {e.get("id"): e for e in plain.edges.getroot().iter("edge")}
        line = []
        prev_to = None
        for eid in edge_ids:
            e = edges.get(eid)
            if e is None:
                raise UserError(f"edge '{eid}' of the chain is not in the network", where=where)
            if prev_to is not None and e.get("from") != prev_to:
                raise UserError(f"edge '{eid}' does not start where the previous edge of the "
                                f"chain ends (node '{prev_to}')", where=where)
            prev_to = e.get("to")
            if e.get("shape"):
                pts = _parse_shape(e.get("shape"))[:, :2]
            else:
                a, b = nodes[e.get("from")], nodes[e.get("to")]
                pts = np.array([[float(a.get("x")), float(a.get("y"))],
                                [float(b.get("x")), float(b.get("y"))]])
            line.append(pts if not line else pts[1:])
        chain = np.concatenate(line)
        seg = np.hypot(*np.diff(chain, axis=0).T)
        station = np.concatenate([[0.0], np.cumsum(seg)])
        length = station[-1]
        d0 = profile.distance_m[0]
        if abs(profile.length_m - length) > max(0.02 * length, 5.0):
            log.warning("%s: the profile is %.1f m long but the chain %s is %.1f m; the "
                        "profile is applied from the chain's start by distance", where,
                        profile.length_m, ",".join(edge_ids), length)

        chunks, setters = _plain_points(plain)
        xy = np.concatenate(chunks)
        s, lateral = _project(xy, chain, station)
        had_z = lane_index(net_file, warn_flat=False).has_elevation
        z_old = _old_z(chunks, setters)
        on = lateral <= lateral_tolerance_m
        z = np.interp(np.clip(s, 0, length) + d0, profile.distance_m, profile.elevation_m)
        if had_z:
            z = np.where(on, z, z_old)
        z_chunks = np.split(z, np.cumsum([len(c) for c in chunks])[:-1])
        _write_z(chunks, setters, z_chunks)
        _set_noise(plain, noise_m, Path(str(profile.source)).name)
        chain_nodes = {edges[e].get("from") for e in edge_ids} | {edges[e].get("to") for e in edge_ids}
        ends = {(edges[e].get("from"), edges[e].get("to")) for e in edge_ids}
        twins = {eid for eid, e in edges.items() if (e.get("to"), e.get("from")) in ends}

        def z_along(s_):
            return np.interp(np.clip(s_, 0, length) + d0, profile.distance_m, profile.elevation_m)

        def relevel(path):
            return _relevel_along(path, edge_ids, set(edge_ids) | twins, chain_nodes, z_along)

        report = _rebuild(plain, Path(out_net), max_grade_percent, where, netconvert_args,
                          relevel)
    report.notes.append(f"profile {Path(str(profile.source)).name} on {len(edge_ids)} edges "
                        f"({length:.1f} m), geometry densified to ≤ {max_segment_m:.3g} m")
    return report


def _old_z(chunks, setters) -> np.ndarray:
    out = []
    for (kind, el), xy in zip(setters, chunks):
        if kind == "node":
            out.append([float(el.get("z", 0.0))])
        else:
            out.append(_parse_shape(el.get("shape"))[:, 2])
    return np.concatenate(out) if out else np.zeros(0)


def _project(xy: np.ndarray, line: np.ndarray, station: np.ndarray):
    """Station along a polyline and distance from it of each point (nearest segment)."""
    a = line[:-1]
    ab = np.diff(line, axis=0)
    L2 = np.maximum(np.sum(ab ** 2, axis=1), 1e-12)
    best_s = np.zeros(len(xy))
    best_d = np.full(len(xy), np.inf)
    # chunk over points to bound memory (points × segments)
    for lo in range(0, len(xy), 2048):
        p = xy[lo:lo + 2048, None, :]
        t = np.clip(np.sum((p - a) * ab, axis=2) / L2, 0.0, 1.0)
        foot = a + t[..., None] * ab
        d = np.hypot(*(p - foot).transpose(2, 0, 1))
        k = np.argmin(d, axis=1)
        rows = np.arange(len(k))
        best_d[lo:lo + 2048] = d[rows, k]
        best_s[lo:lo + 2048] = station[k] + t[rows, k] * np.sqrt(L2[k])
    return best_s, best_d


# --------------------------------------------------------------------------- scenarios

def scenario_build_args(name: str) -> tuple[list[str], Path]:
    """The ``roadload build`` arguments that rebuild a shipped scenario's network.

    They are kept in the scenario directory as ``build.args`` (one argument per line,
    paths relative to the directory), so that the shipped network and a fresh build
    come from the same command.
    """
    from roadload.scenarios import scenario_dir

    d = scenario_dir(name)
    spec = d / "build.args"
    if not spec.is_file():
        raise UserError(f"scenario '{name}' has no build.args: its network is not built by "
                        "roadload build", where=str(d))
    args = [ln.strip() for ln in spec.read_text().splitlines()
            if ln.strip() and not ln.lstrip().startswith("#")]
    return args, d
