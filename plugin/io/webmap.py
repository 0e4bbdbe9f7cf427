"""The interactive energy map of the reports: one self-contained Leaflet page part.

:func:`edge_geometry` takes every normal edge of a network from what
:func:`roadload.io.net.read_net` read (one polyline per edge: its first lane's shape,
as :class:`roadload.routing.router.RoadGraph` draws it, simplified by Douglas-Peucker
to :data:`TOLERANCE_M`), with its length and mean grade; :func:`map_html` draws them
coloured by the measured energy per km (and, as a second layer, by grade), with a
legend in units and a tooltip per edge (id, length, grade, energy, traversals), and
optionally routes as layers to switch on and off with their origins and destinations.

Coordinates: where the network has a projection (SUMO's ``<location>``,
``projParameter`` a UTM zone: :func:`roadload.elevation.dem.utm_inverse`; another
projection through pyproj when it is installed) the map is in WGS84 longitude and
latitude (Web Mercator), with OpenStreetMap tiles as a layer that is off until it is
switched on (fetched only then, and only online); otherwise in the network's x/y
metres (``L.CRS.Simple``) without tiles.

Offline: the page carries Leaflet's script and style sheet inline (Leaflet 1.9.4, BSD-2,
vendored from the npm package in ``roadload/data/leaflet/``, its control images as
data: URIs), so it opens from disk without a network. Leaflet rather than folium: folium
writes pages that load Leaflet, jQuery, Bootstrap and Font Awesome from CDNs; the map
needs only polylines, tooltips, a layer control and a legend, which Leaflet alone
gives in 160 KB.
"""

from __future__ import annotations

import base64
import html
import json
import logging
import math
import re
from functools import lru_cache
from importlib import resources
from typing import NamedTuple

import numpy as np

log = logging.getLogger(__name__)

#: Douglas-Peucker tolerance of the drawn edge shapes [m] (a tenth of a lane's width
#: would not show at any zoom at which a whole edge is on the screen).
TOLERANCE_M = 0.5
#: The vendored Leaflet release (roadload/data/leaflet/, from ``npm pack leaflet@1.9.4``).
LEAFLET_VERSION = "1.9.4"

#: ColorBrewer's RdYlBu (11 classes) reversed: blue for energy recovered, red for much used.
ENERGY_PALETTE = ("#313695", "#4575b4", "#74add1", "#abd9e9", "#e0f3f8", "#ffffbf",
                  "#fee090", "#fdae61", "#f46d43", "#d73027", "#a50026")
#: ColorBrewer's PuOr (11 classes) reversed: purple downhill, orange uphill.
GRADE_PALETTE = ("#2d004b", "#542788", "#8073ac", "#b2abd2", "#d8daeb", "#f7f7f7",
                 "#fee0b6", "#fdb863", "#e08214", "#b35806", "#7f3b08")
#: Colour of an edge no vehicle drove on (the map's background is mid grey, so that the
#: palettes' light middle colours show as well as their dark ends).
NOT_DRIVEN = "#6f7378"


class EdgeGeometry(NamedTuple):
    """The normal edges of a network, for drawing (in the network's order)."""

    ids: list            #: edge ids
    xy: list             #: per edge an (n, 2) array, simplified [m] (network x/y)
    length_m: np.ndarray  #: the first lane's length [m]
    grade_pct: np.ndarray  #: (z at the end − z at the start) / length × 100 [%]
    location: dict       #: the network's <location> attributes


# ------------------------------------------------------------------ geometry
def simplify(points: np.ndarray, tolerance_m: float = TOLERANCE_M) -> np.ndarray:
    """Douglas-Peucker: the points of a polyline (n × 2) that keep every other point
    within ``tolerance_m`` of the simplified line; the ends are always kept."""
    n = len(points)
    if n <= 2:
        return points
    keep = np.zeros(n, dtype=bool)
    keep[0] = keep[-1] = True
    stack = [(0, n - 1)]
    while stack:
        a, b = stack.pop()
        if b - a < 2:
            continue
        p, q = points[a], points[b]
        d = q - p
        seg = math.hypot(d[0], d[1])
        mid = points[a + 1:b] - p
        if seg > 0:
            dist = np.abs(d[0] * mid[:, 1] - d[1] * mid[:, 0]) / seg
        else:
            dist = np.hypot(mid[:, 0], mid[:, 1])
        k = int(np.argmax(dist))
        if dist[k] > tolerance_m:
            keep[a + 1 + k] = True
            stack += [(a, a + 1 + k), (a + 1 + k, b)]
    return points[keep]


def edge_geometry(net, tolerance_m: float = TOLERANCE_M) -> EdgeGeometry:
    """The normal edges of a :class:`roadload.io.net.NetLanes` (function ``""``): one
    polyline each (the first lane's shape), simplified, with length and mean grade."""
    first = {}
    for lane, eid in enumerate(net.lane_edge_ids):
        first.setdefault(eid, lane)
    ids, xy, length, grade = [], [], [], []
    for eid, function, _, _ in net.edges:
        lane = first.get(eid)
        if function != "" or lane is None:
            continue
        pts = net.points[net.lane_start[lane]:net.lane_start[lane + 1]]
        if len(pts) == 0:
            continue
        ids.append(eid)
        xy.append(simplify(pts[:, :2], tolerance_m))
        ln = float(net.lane_length_m[lane])
        length.append(ln)
        grade.append(100.0 * (pts[-1, 2] - pts[0, 2]) / ln if ln > 0 else 0.0)
    return EdgeGeometry(ids, xy, np.array(length), np.array(grade),
                        dict(getattr(net, "location", None) or {}))


def projection(location: dict):
    """A function (x, y) [m, network] → (lon, lat) [deg] for a network's ``<location>``,
    or None when the network has no geographic projection (``projParameter="!"``) or
    one that neither a UTM zone nor pyproj can invert (logged)."""
    proj = (location or {}).get("projParameter", "!").strip()
    if not proj or proj == "!":
        return None
    try:
        ox, oy = (float(v) for v in location.get("netOffset", "0,0").split(","))
    except ValueError:
        log.warning("the network's netOffset %r is not two numbers: map in x/y",
                    location.get("netOffset"))
        return None
    words = {w.split("=")[0]: (w.split("=", 1)[1] if "=" in w else True)
             for w in proj.split() if w.startswith("+")}
    if words.get("+proj") == "utm" and str(words.get("+zone", "")).isdigit() \
            and words.get("+ellps", "WGS84") == "WGS84" \
            and words.get("+datum", "WGS84") == "WGS84":
        from roadload.elevation.dem import utm_inverse

        zone, south = int(words["+zone"]), "+south" in words

        def to_lonlat(x, y):
            lat, lon = utm_inverse(np.asarray(x) - ox, np.asarray(y) - oy, zone, south)
            return lon, lat
        return to_lonlat
    try:
        import pyproj
    except ImportError:
        log.warning("the network's projection %r is not a UTM zone and pyproj is not "
                    "installed: the map is drawn in x/y", proj)
        return None
    try:
        inverse = pyproj.Transformer.from_proj(pyproj.Proj(proj), "EPSG:4326",
                                               always_xy=True)
    except Exception as exc:  # noqa: BLE001 - pyproj's errors for a bad projection
        log.warning("cannot invert the network's projection %r (%s): map in x/y", proj, exc)
        return None

    def to_lonlat(x, y):
        return inverse.transform(np.asarray(x) - ox, np.asarray(y) - oy)
    return to_lonlat


# ------------------------------------------------------------------ the data
def colour_scale(values, palette, *, symmetric: bool, unit: str, title: str) -> dict:
    """A colour scale over the 2nd to 98th percentile of the finite values (symmetric
    about zero for grades)."""
    v = np.asarray([x for x in values if x is not None and math.isfinite(x)], dtype=float)
    if v.size == 0:
        lo, hi = -1.0, 1.0
    elif symmetric:
        m = float(np.percentile(np.abs(v), 98)) or float(np.abs(v).max()) or 1.0
        lo, hi = -m, m
    else:
        lo, hi = (float(x) for x in np.percentile(v, [2, 98]))
        if not hi > lo:
            lo, hi = lo - 1.0, hi + 1.0
    # a diverging palette's middle colour at zero when the values straddle it
    mid = 0.0 if lo < 0.0 < hi else 0.5 * (lo + hi)
    return {"min": _round(lo, 3), "mid": _round(mid, 3), "max": _round(hi, 3),
            "palette": list(palette),
            "none": NOT_DRIVEN, "unit": unit, "title": title}


def _round(x, digits):
    return None if x is None or not math.isfinite(x) else float(f"{x:.{digits}g}")


def map_data(geometry: EdgeGeometry, edges: dict | None = None, *, routes=(), ods=(),
             energy_title: str = "battery energy per km") -> dict:
    """The map's data (JSON-able).

    ``edges``: the report table of :func:`roadload.io.reports.edge_table` (``edge_id``,
    ``traversals``, ``wh_per_traversal``, ``wh_per_km``), or None. ``routes``: dicts
    with ``group`` (layer name), ``label`` (tooltip), ``color``, ``dash``, ``weight`` and
    ``edges`` (edge ids in order). ``ods``: dicts with ``id``, ``from_edge``, ``to_edge``.
    """
    to_lonlat = projection(geometry.location)
    geo = to_lonlat is not None
    code = {e: i for i, e in enumerate(geometry.ids)}
    n = len(geometry.ids)

    def coords_of(shapes):
        """Flat [x0, y0, x1, ...] lists of the shapes (lon/lat rounded to 1e-6 deg,
        about 0.1 m; x/y to 0.1 m), projected in one call."""
        if not shapes:
            return []
        xy = np.vstack(shapes)
        if geo:
            lon, lat = to_lonlat(xy[:, 0], xy[:, 1])
            xy = np.round(np.column_stack([lon, lat]), 6)
        else:
            xy = np.round(xy, 1)
        flat = xy.ravel().tolist()
        bounds = np.cumsum([0] + [2 * len(s) for s in shapes]).tolist()
        return [flat[a:b] for a, b in zip(bounds[:-1], bounds[1:])]

    def coords(xy):
        return coords_of([xy])[0]

    wpk = [None] * n
    wpt = [None] * n
    trav = [0] * n
    if edges is not None and len(edges.get("edge_id", ())):
        for eid, t, w, k in zip(*(np.asarray(edges[c]).tolist() for c in (
                "edge_id", "traversals", "wh_per_traversal", "wh_per_km"))):
            i = code.get(eid)
            if i is None:
                continue
            trav[i] = int(t)
            wpk[i] = _round(k, 5)
            wpt[i] = _round(w, 5)
    out = {
        "crs": "geo" if geo else "xy",
        "ids": list(geometry.ids),
        "xy": coords_of(geometry.xy),
        "length_m": [_round(x, 5) for x in geometry.length_m.tolist()],
        "grade_pct": [_round(x, 3) for x in geometry.grade_pct.tolist()],
        "wh_per_km": wpk, "wh_per_traversal": wpt, "traversals": trav,
        "energy_scale": colour_scale(wpk, ENERGY_PALETTE, symmetric=False, unit="Wh/km",
                                     title=energy_title),
        "grade_scale": colour_scale(geometry.grade_pct.tolist(), GRADE_PALETTE,
                                    symmetric=True, unit="%", title="road grade"),
        "routes": [], "ods": [],
    }
    for r in routes:
        pts = [geometry.xy[code[e]] for e in r["edges"] if e in code]
        if not pts:
            continue
        out["routes"].append({k: r[k] for k in ("group", "label", "color", "dash", "weight")
                              if k in r} | {"xy": coords(np.vstack(pts))})
    for od in ods:
        a, b = code.get(od["from_edge"]), code.get(od["to_edge"])
        if a is None or b is None:
            continue
        ends = np.vstack([geometry.xy[a][:1], geometry.xy[b][-1:]])
        c = coords(ends)
        out["ods"].append({"id": od["id"], "from_edge": od["from_edge"],
                           "to_edge": od["to_edge"], "origin": c[:2], "destination": c[2:]})
    return out


# ------------------------------------------------------------------ the page
@lru_cache(maxsize=1)
def _leaflet() -> tuple[str, str]:
    """Leaflet's script and style sheet (the style's images as data: URIs)."""
    base = resources.files("roadload") / "data" / "leaflet"
    js = (base / "leaflet.js").read_text(encoding="utf-8")
    css = (base / "leaflet.css").read_text(encoding="utf-8")
    for name in ("layers-2x.png", "layers.png", "marker-icon.png"):
        uri = "data:image/png;base64," + base64.b64encode((base / name).read_bytes()).decode()
        css = css.replace(f"images/{name}", uri)
    return js, css


def _inline(text: str) -> str:
    """JSON or script text safe inside a ``<script>`` element (no ``</script``, no
    ``<!--``: escaped as ``<\\/`` and ``\\x3C!--``, which mean the same in JSON strings
    and scripts)."""
    return re.sub(r"</(?=script)", r"<\\/", text, flags=re.I).replace("<!--", "\\x3C!--")


MAP_CSS = """
#rl-map{height:620px;width:100%;border:1px solid #bbb;background:#a3a8ad}
.rl-legend{background:rgba(255,255,255,.92);padding:6px 8px;font:12px sans-serif;
 border-radius:4px;box-shadow:0 0 4px rgba(0,0,0,.3);min-width:190px}
.rl-legend .bar{height:12px;margin:4px 0 2px}
.rl-legend .ticks{display:flex;justify-content:space-between}
.rl-od{border-radius:50%;color:#fff;font:bold 11px/18px sans-serif;text-align:center;
 border:2px solid #fff;box-shadow:0 0 3px #000}
.rl-tip{font:12px sans-serif}
"""

MAP_JS = r"""
(function () {
  var D = JSON.parse(document.getElementById('rl-map-data').textContent);
  var geo = D.crs === 'geo';
  var map = L.map('rl-map', geo ? {zoomSnap: 0.25}
      : {crs: L.CRS.Simple, minZoom: -8, maxZoom: 6, zoomSnap: 0.25});
  function latlngs(a) {
    var out = [];
    for (var i = 0; i + 1 < a.length; i += 2) out.push([a[i + 1], a[i]]);
    return out;
  }
  function rgb(h) { return [1, 3, 5].map(function (i) { return parseInt(h.substr(i, 2), 16); }); }
  function colour(s, v) {
    if (v === null || v === undefined || !isFinite(v)) return s.none;
    var t = v < s.mid ? 0.5 * (v - s.min) / (s.mid - s.min)
                      : 0.5 + 0.5 * (v - s.mid) / (s.max - s.mid);
    t = Math.max(0, Math.min(1, t)) * (s.palette.length - 1);
    var i = Math.min(Math.floor(t), s.palette.length - 2), f = t - i;
    var a = rgb(s.palette[i]), b = rgb(s.palette[i + 1]);
    return 'rgb(' + a.map(function (x, k) { return Math.round(x + f * (b[k] - x)); }).join(',') + ')';
  }
  function num(v, d) { return v === null || v === undefined ? '–' : v.toFixed(d); }
  function tip(i) {
    var g = D.grade_pct[i];
    var t = '<b>edge ' + D.ids[i].replace(/&/g, '&amp;').replace(/</g, '&lt;') + '</b><br>' +
      'length ' + num(D.length_m[i], 1) + ' m<br>' +
      'grade ' + (g > 0 ? '+' : '') + num(g, 2) + ' %<br>';
    if (D.traversals[i] > 0 || D.wh_per_km[i] !== null) {
      t += 'energy ' + num(D.wh_per_km[i], 1) + ' Wh/km (' + num(D.wh_per_traversal[i], 2) +
        ' Wh per traversal)<br>traversals ' + D.traversals[i];
    } else {
      t += 'not driven (traversals 0)';
    }
    return t;
  }
  var n = D.ids.length, shapes = D.xy.map(latlngs);
  // one layer per colouring, its polylines made when it is first shown; one tooltip
  // for the whole layer (its content from the edge under the pointer)
  function edgeLayer(key, scale) {
    var g = L.featureGroup(), made = false;
    g.on('add', function () {
      if (made) return;
      made = true;
      for (var i = 0; i < n; i++) {
        var pl = L.polyline(shapes[i], {color: colour(scale, D[key][i]), weight: 3,
          opacity: 0.9, className: 'rl-edge'});
        pl.rlIndex = i;
        g.addLayer(pl);
      }
    });
    g.bindTooltip(function (l) { return tip(l.rlIndex); }, {sticky: true, className: 'rl-tip'});
    return g;
  }
  var bounds = L.latLngBounds([]);
  shapes.forEach(function (s) { s.forEach(function (p) { bounds.extend(p); }); });
  var energyName = 'edges: ' + D.energy_scale.title + ' [' + D.energy_scale.unit + ']';
  var gradeName = 'edges: ' + D.grade_scale.title + ' [' + D.grade_scale.unit + ']';
  var bases = {}, scales = {};
  bases[energyName] = edgeLayer('wh_per_km', D.energy_scale); scales[energyName] = D.energy_scale;
  bases[gradeName] = edgeLayer('grade_pct', D.grade_scale); scales[gradeName] = D.grade_scale;
  var overlays = {};
  if (geo) {
    overlays['OpenStreetMap background (fetched online)'] = L.tileLayer(
      'https://tile.openstreetmap.org/{z}/{x}/{y}.png',
      {maxZoom: 19, attribution: '&copy; OpenStreetMap contributors'});
  }
  var routeGroups = {};
  D.routes.forEach(function (r) {
    var g = routeGroups[r.group] || (routeGroups[r.group] = L.featureGroup());
    L.polyline(latlngs(r.xy), {color: r.color, weight: r.weight || 5, opacity: 0.85,
      dashArray: r.dash || null, className: 'rl-route'}).bindTooltip(r.label, {sticky: true})
      .addTo(g);
  });
  Object.keys(routeGroups).forEach(function (k) { overlays[k] = routeGroups[k]; });
  if (D.ods.length) {
    var m = L.featureGroup();
    D.ods.forEach(function (o) {
      [['O', o.origin, '#1a7f37', 'origin of ' + o.id + ' (edge ' + o.from_edge + ')'],
       ['D', o.destination, '#b42318', 'destination of ' + o.id + ' (edge ' + o.to_edge + ')']]
        .forEach(function (e) {
          L.marker([e[1][1], e[1][0]], {icon: L.divIcon({className: '', iconSize: [22, 22],
            html: '<div class="rl-od" style="background:' + e[2] + '">' + e[0] + '</div>'}),
            title: e[3]}).bindTooltip(e[3]).addTo(m);
        });
    });
    overlays['origins (O) and destinations (D)'] = m;
  }
  var legend = L.control({position: 'bottomright'});
  legend.onAdd = function () { this._div = L.DomUtil.create('div', 'rl-legend'); return this._div; };
  legend.show = function (name) {
    var s = scales[name], stops = s.palette.map(function (c, i) {
      return c + ' ' + (100 * i / (s.palette.length - 1)).toFixed(1) + '%'; }).join(',');
    this._div.innerHTML = '<b>' + s.title + ' [' + s.unit + ']</b>' +
      '<div class="bar" style="background:linear-gradient(to right,' + stops + ')"></div>' +
      '<div class="ticks"><span>&le; ' + s.min + '</span><span>' + s.mid +
      '</span><span>&ge; ' + s.max + '</span></div>' +
      (s.none ? '<div><span style="display:inline-block;width:24px;height:4px;vertical-align:middle;background:' +
        s.none + '"></span> not driven</div>' : '');
  };
  map.fitBounds(bounds, {padding: [10, 10]});  // the view first: the edges are drawn once
  bases[energyName].addTo(map);
  legend.addTo(map);
  legend.show(energyName);
  map.on('baselayerchange', function (e) { legend.show(e.name); });
  Object.keys(routeGroups).forEach(function (k) { routeGroups[k].addTo(map); });
  if (overlays['origins (O) and destinations (D)']) overlays['origins (O) and destinations (D)'].addTo(map);
  L.control.layers(bases, overlays, {collapsed: false}).addTo(map);
  L.control.scale({imperial: false}).addTo(map);
  window.roadloadMap = {map: map, edges: n, layers: bases, routes: routeGroups, data: D,
                       readyMs: performance.now()};
})();
"""


def map_html(data: dict) -> str:
    """The map as an HTML fragment (a ``<div>`` and inline scripts and styles) for the
    body of a page; :func:`head_html` goes into the page's head."""
    payload = json.dumps(data, separators=(",", ":"), allow_nan=False).replace("</", "<\\/")
    note = ("longitude/latitude (WGS84) from the network's projection"
            if data["crs"] == "geo" else "the network's x/y coordinates [m] (no projection)")
    return (f"<div id='rl-map'></div>\n<p class='rl-note'>{len(data['ids'])} edges in {note}; "
            "hover an edge for its numbers; switch layers at the top right. Edges no "
            "vehicle drove on are grey. The colour scales span the 2nd to 98th percentile."
            "</p>\n"
            f"<script type='application/json' id='rl-map-data'>{payload}</script>\n"
            f"<script>{_inline(MAP_JS)}</script>\n")


def head_html() -> str:
    """Leaflet's style sheet and script, and the map's styles, for the page's head."""
    js, css = _leaflet()
    return (f"<style>{css}\n{MAP_CSS}</style>\n"
            f"<!-- Leaflet {LEAFLET_VERSION} (BSD-2-Clause, https://leafletjs.com), inline -->\n"
            f"<script>{_inline(js)}</script>\n")


def page(title: str, body: str) -> str:
    """A whole HTML page with Leaflet inline."""
    return ("<!DOCTYPE html><html><head><meta charset='utf-8'>"
            f"<title>{html.escape(title)}</title>"
            "<meta name='viewport' content='width=device-width'>"
            "<style>body{font-family:sans-serif;max-width:1200px;margin:1em auto;padding:0 1em;"
            "font-size:13px}table{border-collapse:collapse}td,th{border:1px solid #ccc;"
            "padding:2px 6px;text-align:right}th{background:#eee}img{max-width:100%}</style>\n"
            f"{head_html()}</head><body>\n<h1>{html.escape(title)}</h1>\n{body}</body></html>\n")


# ------------------------------------------------------------------ roadload run's page
def run_index(path, net, edges: dict, summary: dict, figures=()) -> "Path":
    """``index.html`` of a ``roadload run`` report: the headline numbers, the map of
    the measured energy per edge (``edges``: the report's edge table; ``net``: the
    network as :func:`roadload.io.net.read_net` read it), the figures."""
    from pathlib import Path

    data = map_data(edge_geometry(net), edges)
    wpk = summary.get("wh_per_km_fleet")
    rows = [("electric vehicles", summary.get("vehicles")),
            ("arrived / still running", f"{summary.get('arrived')} / {summary.get('running')}"),
            ("battery energy [Wh]", f"{summary.get('battery_wh_total', 0.0):.1f}"),
            ("distance [km]", f"{summary.get('distance_km_total', 0.0):.2f}"),
            ("fleet energy per km [Wh/km]", "–" if wpk is None else f"{wpk:.1f}"),
            ("simulated until [s]", f"{summary.get('end_time_s', 0.0):g}"),
            ("status", summary.get("status"))]
    limits = summary.get("limits") or {}
    if limits:  # what SUMO was allowed (docs/vehicles.md, "Drivetrain limits in traffic")
        mode = str(limits.get("mode"))
        if mode == "enforce":
            mode += (f" ({limits.get('vehicles_limited')} vehicles limited in "
                     f"{limits.get('limited_vehicle_steps')} vehicle-steps)")
        rows.append(("drivetrain limits (--limits)", mode))
    drive = summary.get("drivetrain") or {}
    if "traction_deficit_wh_total" in drive:
        rows.append(("traction deficit [Wh] (asked beyond the motors' limits)",
                     f"{drive['traction_deficit_wh_total']:.1f} in "
                     f"{drive.get('vehicles_at_a_motoring_limit')} vehicles"))
    body = ["<table>" + "".join(f"<tr><th>{html.escape(k)}</th><td>{html.escape(str(v))}</td></tr>"
                                for k, v in rows) + "</table>",
            "<h2>Energy per edge</h2>", map_html(data)]
    figs = [Path(p).name for p in figures]
    if figs:
        body.append("<h2>Figures</h2>" + "".join(
            f"<p><img src='{html.escape(f)}' alt='{html.escape(f)}'></p>" for f in figs))
    files = ["vehicles.csv", "routes.csv", "edges.csv", "edgedata.xml", "summary.json"]
    body.append("<h2>Tables</h2><ul>" + "".join(f"<li><a href='{f}'>{f}</a></li>" for f in files)
                + "</ul>")
    path = Path(path)
    path.write_text(page(f"roadload run: {Path(str(summary.get('config', ''))).name}",
                         "\n".join(body)), encoding="utf-8")
    return path


# ------------------------------------------------------------------ roadload compare's map
#: Line styles of the strategies' routes (dash pattern, weight [px]): the widest below,
#: so that routes that share edges all show.
ROUTE_STYLE = {"shortest": (None, 9), "fastest": ("10 6", 7), "eco-static": ("2 6", 5),
               "eco-dynamic": (None, 3)}
#: Routes drawn per OD pair and strategy (the most frequent ones).
MAX_ROUTES = 3


def measured_edges(pooled: dict) -> dict:
    """An edge table (``edge_id``, ``traversals``, ``wh_per_traversal``, ``wh_per_km``)
    of energies summed over runs: {edge id: [battery J, distance m, traversals]}."""
    from roadload.physics.battery import J_PER_WH

    ids = sorted(pooled)
    j = np.array([pooled[e][0] for e in ids], dtype=float)
    d = np.array([pooled[e][1] for e in ids], dtype=float)
    t = np.array([pooled[e][2] for e in ids], dtype=np.int64)
    with np.errstate(divide="ignore", invalid="ignore"):
        return {"edge_id": ids, "traversals": t,
                "wh_per_traversal": np.where(t > 0, j / J_PER_WH / np.maximum(t, 1), np.nan),
                "wh_per_km": np.where(d > 0, j / J_PER_WH / (d / 1000.0), np.nan)}


def compare_map(net_file, pooled: dict, trips, pairs, colors: dict, *, net=None) -> str:
    """The map section of ``roadload compare``'s ``index.html``: the network coloured by
    the energy per km measured over all runs (every electric vehicle), and per OD pair
    and strategy the routes the fleet drove (up to :data:`MAX_ROUTES`, with their share
    of the trips), each pair and strategy a layer, with the origins and destinations.

    ``trips``: :func:`roadload.compare.statistics.trips_frame`; ``pairs``: the
    :class:`roadload.compare.od.ODPair` list; ``colors``: strategy -> colour; ``net``:
    the network as :func:`roadload.io.net.read_net` read it (read here if not given).
    """
    from roadload.io.net import read_net

    routes = []
    if not trips.empty:
        for (od, strategy), sub in trips.groupby(["od", "strategy"], sort=False):
            counts = sub["route"].value_counts()
            dash, weight = ROUTE_STYLE.get(strategy, (None, 4))
            order = sorted(counts.items(), key=lambda kv: (-kv[1], kv[0]))
            for rank, (route, count) in enumerate(order[:MAX_ROUTES]):
                edges = route.split()
                share = 100.0 * count / len(sub)
                routes.append({"group": f"{od}: {strategy}", "color": colors.get(strategy, "#000"),
                               "dash": dash, "weight": max(weight - 2 * rank, 2), "edges": edges,
                               "label": f"{od}, {strategy}: route {rank + 1} of {len(counts)}, "
                                        f"{count} of {len(sub)} trips ({share:.0f} %), "
                                        f"{len(edges)} edges"})
    ods = [{"id": p.id, "from_edge": p.from_edge, "to_edge": p.to_edge} for p in pairs]
    data = map_data(edge_geometry(net if net is not None else read_net(net_file)),
                    measured_edges(pooled), routes=routes,
                    ods=ods, energy_title="battery energy per km, all runs")
    return head_html() + map_html(data)
