"""``roadload fcd``: the road-load reports from the FCD of a plain ``sumo`` run.

Record the FCD with::

    sumo -c scenario.sumocfg --fcd-output fcd.xml --fcd-output.acceleration --precision 6

(or ``--fcd-output fcd.parquet``), then::

    roadload fcd fcd.xml --net scenario.net.xml --vtypes vehicles.rou.xml --out report/

See :mod:`roadload.sim.fcd` for the options and how rows are counted.
"""

from __future__ import annotations

import json
import logging
import xml.etree.ElementTree as ET
from pathlib import Path

from roadload.errors import UserError
from roadload.io.outputs import check_destination
from roadload.cli.run import comma_list, add_model_arguments, print_summary
from roadload.settings import settings_from_options

log = logging.getLogger(__name__)


def add_arguments(parser) -> None:
    parser.add_argument("fcd_file", metavar="FCD_FILE",
                        help="SUMO FCD output: .xml(.gz), .parquet or xml2csv .csv")
    parser.add_argument("--net", required=True, help="the SUMO network the FCD was recorded on")
    parser.add_argument("--vtypes", default="", metavar="FILE[,FILE]",
                        help="SUMO files with the <vType> definitions (routes or additional)")
    parser.add_argument("--routes", default="", metavar="FILE[,FILE]",
                        help="route files: vTypes and the vehicles' route ids (else the OD)")
    parser.add_argument("--step-length", type=float, default=None, metavar="S",
                        help="simulation step [s] (default: from the FCD times)")
    parser.add_argument("--out", default=None, help="output directory (default: "
                        "roadload-out/<FCD file name>)")
    parser.add_argument("--json", action="store_true", help="print the summary as JSON")
    add_model_arguments(parser)
    parser.add_argument("--trace", default="", metavar="VEH_ID,...",
                        help="keep every step of these vehicles (traces.parquet)")
    parser.add_argument("--figures", default=None, metavar="VEH_ID",
                        help="trace this vehicle and draw the chapter's Figs 4.14-4.17")


def route_ids(files) -> dict:
    """Vehicle id -> route id from route files (named routes only)."""
    out = {}
    for p in files:
        try:
            for _, el in ET.iterparse(p, events=("end",)):
                if el.tag == "vehicle" and el.get("route") and el.get("id"):
                    out[el.get("id")] = el.get("route")
                elif el.tag == "flow" and el.get("route") and el.get("id"):
                    out[("flow", el.get("id"))] = el.get("route")
        except ET.ParseError as exc:
            raise UserError(f"malformed route file: {exc}", where=str(p)) from None
    return out


def main(options) -> int:
    from roadload.io.net import cached_lane_index
    from roadload.sim.fcd import read_fcd_columns, replay
    from roadload.sim.runner import VTypeCatalog
    from roadload.io.surfaces import edge_rolling_factors
    from roadload.cli.run import write_book_reports

    settings = settings_from_options(options)
    vfiles = [Path(p) for p in comma_list(options.vtypes)]
    rfiles = [Path(p) for p in comma_list(options.routes)]
    for p in vfiles + rfiles + [Path(options.net)]:
        if not p.is_file():
            raise UserError(f"file not found: {p}")
    if not vfiles and not rfiles:
        raise UserError("no vType definitions: give --vtypes FILE (or --routes FILE)")
    if options.step_length is not None and not options.step_length > 0:
        raise UserError(f"--step-length must be positive, got {options.step_length}")
    catalog = VTypeCatalog(vfiles + rfiles, comma_list(options.exclude_vtypes))
    catalog.check()
    # the heading only for wind, the slope only for SUMO's grades (two columns fewer)
    fcd = read_fcd_columns(options.fcd_file, skip=[
        c for c, needed in (("angle_deg", options.wind_speed_mps > 0),
                            ("slope_deg", options.grade_source == "sumo")) if not needed])
    # read once for the lanes and the surfaces, or from the cache (keyed by content)
    lanes, surfaces = cached_lane_index(options.net)
    use_surfaces = not (options.no_surfaces or options.sumo_compat)
    factors = edge_rolling_factors(options.net, lanes.edge_ids,
                                   surfaces) if use_surfaces else None
    trace = list(comma_list(options.trace))
    if options.figures and options.figures not in trace:
        trace.append(options.figures)
    routes = route_ids(rfiles) if rfiles else None
    if routes is not None:  # flows: vehicles are named <flow id>.<n>
        flows = {k[1]: v for k, v in routes.items() if isinstance(k, tuple)}
        for vid in fcd.vehicle_names:
            head = vid.rsplit(".", 1)[0]
            if vid not in routes and head in flows:
                routes[vid] = flows[head]
    out = Path(options.out) if options.out else Path("roadload-out") / Path(
        options.fcd_file).name.split(".")[0]
    check_destination(out, marker="summary.json")  # before the replay, not after it
    res = replay(fcd, lanes, catalog, dt_s=options.step_length, settings=settings,
                 wind_speed_mps=options.wind_speed_mps, wind_from_deg=options.wind_from_deg,
                 grade_source=options.grade_source, rolling_factor=factors, trace=trace,
                 route_of=routes)
    path = write_book_reports(res.book, out, status=res.status, end_time_s=res.end_time_s,
                              fig_vehicle=options.figures, source="fcd",
                              fcd_file=str(options.fcd_file), net_file=str(options.net),
                              fcd_rows=res.rows, surfaces=use_surfaces)
    summary = json.loads((path / "summary.json").read_text())
    if options.json:
        print(json.dumps(summary, indent=2))
    else:
        print_summary(summary, path)
    return 0
