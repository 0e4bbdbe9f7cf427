"""``roadload run``: a SUMO scenario with the road-load model in the loop, and its reports.

Examples::

    roadload run                                 # the built-in Tezpur scenario
    roadload run my.sumocfg --out out/ --end 3600 --seed 7
    roadload run hilltown --trace ev_0,ev_1 --wind-speed-mps 5 --wind-from-deg 270
    roadload run test.sumocfg --sumo-compat      # configured like SUMO's Energy model
    roadload run my.sumocfg -- --time-to-teleport 100 --step-length 0.5   # SUMO's options
"""

from __future__ import annotations

import json
import logging
from pathlib import Path

from roadload.errors import UserError
from roadload.io.outputs import check_destination
from roadload.io.sumo_tools import check_sumo_options
from roadload.settings import settings_from_options

log = logging.getLogger(__name__)

#: Options after ``--`` go to SUMO (roadload.cli.main).
SUMO_OPTIONS = True


def add_arguments(parser) -> None:
    parser.add_argument("scenario", nargs="?", default=None,
                        help="scenario name (default: tezpur) or a .sumocfg file")
    parser.add_argument("--out", default=None,
                        help="output directory (default: roadload-out/<scenario>)")
    parser.add_argument("--end", type=float, default=None, metavar="S",
                        help="end time of the simulation [s] (default: the configuration's)")
    parser.add_argument("--seed", type=int, default=None, help="SUMO's random seed")
    parser.add_argument("--json", action="store_true", help="print the summary as JSON")
    add_model_arguments(parser)
    parser.add_argument("--trace", default="", metavar="VEH_ID,...",
                        help="record every step of these vehicles (traces.parquet)")
    parser.add_argument("--figures", default=None, metavar="VEH_ID",
                        help="trace this vehicle and draw the chapter's Figs 4.14-4.17 "
                             "(default for the tezpur scenario: its test-route EV)")
    parser.add_argument("--no-figures", action="store_true", help="draw no figures")
    parser.add_argument("--backend", choices=("libsumo", "traci"), default="libsumo",
                        help="SUMO in this process (libsumo) or a sumo process (traci)")
    from roadload.sim.limits import add_limits_argument

    add_limits_argument(parser)
    g = parser.add_argument_group("sumo-gui")
    g.add_argument("--gui", action="store_true",
                   help="run in sumo-gui (over traci), vehicles coloured by the model, then "
                        "show the edges coloured by the measured energy (the reports are "
                        "those of the run without --gui)")
    g.add_argument("--gui-color", choices=("power", "soc"), default="power",
                   help="colour vehicles by battery power [kW] or state of charge [%%]")
    g.add_argument("--gui-screenshots", default=None, metavar="DIR",
                   help="save sumo-gui's view at the end of the run (vehicles.png, with "
                        "vehicles.png.json) and of the edges (edges.png) into DIR, and "
                        "close sumo-gui by itself (for scripts; needs an end time)")


def add_model_arguments(parser) -> None:
    """Options shared by ``run`` and ``fcd``: physics settings, wind, air, vTypes."""
    g = parser.add_argument_group("model")
    g.add_argument("--sumo-compat", action="store_true",
                   help="configure the model like SUMO 1.28's battery device: its Energy "
                        "model (g 9.80665, ρ 1.2041, no cos θ on rolling, SUMO's "
                        "integration rule, no surfaces, no wind) and, for MMPEVEM vTypes, "
                        "its MMPEVEM road load (ρ 1.204, the step's mean speed); use with "
                        "--grade-source sumo for SUMO's own slope")
    g.add_argument("--rule", choices=("midpoint", "sumo"), default=None,
                   help="step integration rule (default: midpoint; sumo with --sumo-compat)")
    g.add_argument("--grade-source", choices=("lanes", "sumo"), default="lanes",
                   help="grade from the lane index (default) or SUMO's vehicle slope")
    g.add_argument("--wind-speed-mps", type=float, default=0.0, help="wind speed [m/s]")
    g.add_argument("--wind-from-deg", type=float, default=0.0,
                   help="direction the wind comes from, clockwise from north [deg]")
    air = g.add_mutually_exclusive_group()
    air.add_argument("--air-density-kgpm3", type=float, default=None, help="air density [kg/m³]")
    air.add_argument("--temperature-c", type=float, default=None,
                     help="air temperature [°C] (with --pressure-pa, default 101325 Pa)")
    air.add_argument("--altitude-m", type=float, default=None,
                     help="altitude for an ISA air density [m]")
    g.add_argument("--pressure-pa", type=float, default=None, help="air pressure [Pa]")
    g.add_argument("--no-surfaces", action="store_true",
                   help="ignore road surfaces (one rolling coefficient per vType)")
    g.add_argument("--exclude-vtypes", default="", metavar="ID,...",
                   help="vTypes to skip even when electric")


def comma_list(text: str) -> tuple:
    """The items of a comma-separated option value (``--trace a,b``), blanks dropped."""
    return tuple(s.strip() for s in text.split(",") if s.strip())


#: vType whose first vehicle the built-in scenarios draw the figures for.
FIGURE_VTYPE = "chapter-ev"


def default_vehicle(config) -> str | None:
    """The vehicle to draw the figures for in a built-in scenario, else None.

    For a scenario shipped in :mod:`roadload.scenarios`, the first ``<vehicle>``/``<trip>``
    of vType ``chapter-ev`` in its route files (the test-route EV).
    """
    import xml.etree.ElementTree as ET

    from roadload import scenarios
    from roadload.sim.runner import read_sumocfg

    cfg = Path(config).resolve()
    if scenarios.ROOT not in cfg.parents:
        return None
    files = read_sumocfg(cfg)
    for path in files.route_files:
        try:
            for _, el in ET.iterparse(path, events=("end",)):
                if el.tag in ("vehicle", "trip") and el.get("type") == FIGURE_VTYPE:
                    return el.get("id")
        except ET.ParseError:
            return None
    return None


def main(options) -> int:
    from roadload.sim.perf import import_in_background
    from roadload.sim.runner import RunOptions, resolve_scenario, run

    settings = settings_from_options(options)
    cfg = resolve_scenario(options.scenario)
    # roadload-out/<scenario name>, or roadload-out/<config file stem> for a .sumocfg
    name = cfg.stem if options.scenario is None or cfg.exists() and str(
        options.scenario).endswith(".sumocfg") else options.scenario
    out = Path(options.out) if options.out else Path("roadload-out") / Path(name).name
    check_destination(out, marker="summary.json")  # before the run, not after it
    trace = list(comma_list(options.trace))
    fig_vehicle = None if options.no_figures else (options.figures or
                                                     default_vehicle(cfg))
    if fig_vehicle and fig_vehicle not in trace:
        trace.append(fig_vehicle)
    if options.end is not None and not options.end > 0:
        raise UserError(f"--end must be positive, got {options.end}")
    # an option given both as roadload's own flag and after -- would be SUMO's last word
    twice = {name: f"given twice: roadload run's own --{name} sets it (give one)"
             for name, value in (("seed", options.seed), ("end", options.end))
             if value is not None}
    check_sumo_options(getattr(options, "sumo_args", ()), own=twice)
    gui = _Gui(options, cfg) if options.gui or options.gui_screenshots else None
    ropts = RunOptions(config=cfg, end_s=options.end, seed=options.seed, settings=settings,
                       wind_speed_mps=options.wind_speed_mps,
                       wind_from_deg=options.wind_from_deg, grade_source=options.grade_source,
                       surfaces=not (options.no_surfaces or options.sumo_compat),
                       trace=tuple(trace), exclude_vtypes=comma_list(options.exclude_vtypes),
                       limits=options.limits, **_sumo_side(options, gui))
    # the report modules load on the other core while SUMO steps (pandas for the traces,
    # matplotlib for the figures); an error of the run waits for them too (no thread
    # left importing while the process exits)
    imports = import_in_background("roadload.io.reports", *(["pandas"] if trace else []),
                                   *(["matplotlib"] if fig_vehicle else []))
    try:
        try:
            result = run(ropts)
        finally:
            imports.join()
        path = write_run_reports(result, out, fig_vehicle)
        summary = json.loads((path / "summary.json").read_text())
        if options.json:
            print(json.dumps(summary, indent=2))
        else:
            print_summary(summary, path)
        if gui:
            gui.finish(result, path)
    finally:
        if gui:
            gui.close()
    return 0 if result.status == "complete" else 130


def _sumo_side(options, gui) -> dict:
    """RunOptions' backend, program, hooks and SUMO options: sumo-gui's (``--gui``) first,
    then the user's after ``--``."""
    user = tuple(getattr(options, "sumo_args", ()))
    if gui is None:
        return {"backend": options.backend, "sumo_args": user}
    side = gui.run_options()
    return {**side, "sumo_args": tuple(side["sumo_args"]) + user}


class _Gui:
    """``--gui``: sumo-gui's settings, the colouring hook, the end view."""

    def __init__(self, options, cfg):
        import os
        import tempfile

        from roadload.sim import gui
        from roadload.sim.runner import read_sumocfg

        if not (os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY")):
            raise UserError("--gui needs a display and DISPLAY is not set (for screenshots "
                            "without one: xvfb-run roadload run ... --gui-screenshots DIR)")
        self.gui = gui
        self.shots = Path(options.gui_screenshots) if options.gui_screenshots else None
        self.dir = Path(tempfile.mkdtemp(prefix="roadload-gui-"))
        scale = gui.SCALES[options.gui_color]
        shot = None
        if self.shots is not None:
            files = read_sumocfg(cfg)
            end = options.end if options.end is not None else files.end_s
            if end is None:
                raise UserError("--gui-screenshots needs an end time: give --end")
            self.shots.mkdir(parents=True, exist_ok=True)
            step = files.step_length_s or 1.0
            # the view at the end of the run: sumo-gui's snapshot of the last step but one
            shot = ((self.shots / "vehicles.png").resolve(), end - step)
        self.colours = gui.VehicleColours(scale, shot)
        self.settings = gui.write_run_settings(self.dir / "run.settings.xml", scale, shot)

    def run_options(self) -> dict:
        # traci, read value by value as libsumo is: the same lane tracking, so the same
        # reports as the run without --gui, to the last bit (subscriptions read every
        # lane every step, docs/plugin.md "traci and libsumo")
        return {"program": "sumo-gui", "backend": "traci", "read_mode": "getters",
                "hooks": (self.colours,),
                "sumo_args": tuple(self.gui.gui_arguments(self.settings))}

    def finish(self, result, path: Path) -> None:
        """After the reports: the edges coloured by energy in a sumo-gui of their own."""
        import csv
        import sys

        with open(path / "edges.csv", newline="") as f:
            wpk = [float(r["wh_per_km"]) for r in csv.DictReader(f) if r["wh_per_km"]]
        shot = self.shots / "edges.png" if self.shots is not None else None
        if shot is None:
            print("roadload: sumo-gui shows the energy per edge of edgedata.xml; close "
                  "its window to finish", file=sys.stderr)
        elif not self.colours.shot_taken:
            log.warning("the run ended before the time of the vehicles' screenshot")
        self.gui.show_edges(result.files.net_file, path / "edgedata.xml", {"wh_per_km": wpk},
                            self.dir, snapshot=shot)

    def close(self) -> None:
        import shutil

        shutil.rmtree(self.dir, ignore_errors=True)


def write_run_reports(result, out, fig_vehicle=None) -> Path:
    """Write the reports (and figures) of a :class:`roadload.sim.runner.RunResult`."""
    lis = result.listener
    return write_book_reports(
        lis, out, status=result.status, end_time_s=result.end_time_s,
        fig_vehicle=fig_vehicle, text_files={"sumo.log": result.sumo_log},
        source="run", config=str(result.files.config), net_file=str(result.files.net_file),
        surfaces=result.options.surfaces, sumo_warnings=result.sumo_warnings,
        limits=result.info.get("limits", {"mode": "off"}), wall_s=round(result.wall_s, 3),
        index_net=result.files.net_file)


def write_book_reports(book, out, *, status, end_time_s, fig_vehicle=None, text_files=None,
                       index_net=None, **extra) -> Path:
    """Write every report of an :class:`roadload.sim.book.EnergyBook` (run or FCD)."""
    from roadload.io import figures
    from roadload.io import reports

    meta, totals = book.vehicle_totals()
    vehicles = reports.vehicle_table(meta, totals, book.edge_ids, end_time_s,
                                     book.mmpevem_vtypes)
    edges = reports.edge_table(book.edges, book.edge_ids)
    net = None  # the network, read once for edgedata's routing_wh and the map
    if extra.get("net_file") or index_net is not None:
        from roadload.io.net import read_net

        net = read_net(index_net if index_net is not None else extra["net_file"])
    routing = edgedata_routing(book, meta, extra.get("net_file"), net=net)
    if routing is not None:
        extra["edgedata"] = routing.summary()
    traces = reports.trace_frame(book.traces()) if book.trace_ids else None
    s = book.settings
    info = {}
    writer = None
    if fig_vehicle and traces is not None and not traces.empty:
        if (traces["vehicle_id"] == fig_vehicle).any():
            writer = lambda d: figures.chapter_figures(traces, fig_vehicle, d)  # noqa: E731
            info["figures"] = figures.figure_numbers(traces, fig_vehicle)
        else:
            log.warning("vehicle '%s' was never driven: no figures", fig_vehicle)
    summary = reports.summarise(
        vehicles, status=status, skipped=book.skipped, depletions=book.depletions,
        end_time_s=end_time_s, **extra, step_length_s=book.dt_s,
        settings={"g_mps2": s.g_mps2, "air_density_kgpm3": s.air_density_kgpm3,
                  "rolling_cos_grade": s.rolling_cos_grade, "rule": s.rule,
                  "aux_before_efficiency": s.aux_before_efficiency},
        wind_speed_mps=book.wind_speed_mps, wind_from_deg=book.wind_from_deg,
        grade_source=book.grade_source,
        lane_index_has_elevation=bool(book.lanes.has_elevation),
        traced=sorted(book.trace_ids), **info)
    if "drivetrain" in summary:  # the MMPEVEM vehicles' road load: its ρ and g
        from roadload.physics.drivetrain import road_load_summary

        summary["drivetrain"].update(road_load_summary(s))
    if index_net is not None:  # index.html with the map of the network (roadload.io.webmap)
        writer = _with_index(writer, net, edges, summary)
    return reports.write_reports(out, vehicles=vehicles, edges=edges, summary=summary,
                                 traces=traces, begin_s=0.0, end_s=end_time_s + book.dt_s,
                                 text_files=text_files, figure_writer=writer, routing=routing)


def edgedata_routing(book, meta, net_file, net=None):
    """``routing_wh`` of edgedata.xml (:mod:`roadload.io.edgedata`) for the vType with
    the most vehicles; None without vehicles or network (``net``: the network as
    :func:`roadload.io.net.read_net` read it, else read here)."""
    from roadload.io import edgedata
    from roadload.io.net import road_graph

    vtype = edgedata.reference_vtype(m["vtype"] for m in meta)
    if vtype is None or not net_file:
        return None
    (params, _), attrs = book.vtype(vtype)
    return edgedata.routing_weights(
        road_graph(net_file, net=net), vtype, params, attrs, edge_ids=book.edge_ids,
        edges=book.edges,
        settings=book.settings, wind_speed_mps=book.wind_speed_mps,
        wind_from_deg=book.wind_from_deg)


def _with_index(figure_writer, net, edges, summary):
    """A figure writer that also writes ``index.html`` (after the figures, which it
    shows), with the map of ``net`` (:func:`roadload.io.net.read_net`'s)."""
    def write(directory):
        from roadload.io import webmap

        paths = list(figure_writer(directory)) if figure_writer is not None else []
        return paths + [webmap.run_index(directory / "index.html", net, edges, summary, paths)]
    return write


def print_summary(summary: dict, path: Path) -> None:
    status = "" if summary["status"] == "complete" else "  ** PARTIAL (interrupted) **"
    print(f"roadload: {summary['vehicles']} electric vehicles ({summary['arrived']} arrived, "
          f"{summary['running']} still running), {summary['skipped_vehicles']} skipped{status}")
    wpk = summary.get("wh_per_km_fleet")
    print(f"  battery energy {summary['battery_wh_total']:.1f} Wh over "
          f"{summary['distance_km_total']:.2f} km"
          + (f" = {wpk:.1f} Wh/km" if wpk is not None else ""))
    d = summary.get("drivetrain")
    if d:
        print(f"  {d['vehicles']} MMPEVEM vehicles: motor loss {d['motor_loss_wh_total']:.1f} Wh, "
              f"gear loss {d['gear_loss_wh_total']:.1f} Wh, battery loss "
              f"{d['battery_loss_wh_total']:.1f} Wh, friction brakes "
              f"{d['friction_brake_wh_total']:.1f} Wh; {d['vehicles_at_a_motoring_limit']} "
              f"reached a motoring limit (traction deficit "
              f"{d['traction_deficit_wh_total']:.1f} Wh)")
    lim = summary.get("limits") or {}
    if lim.get("mode") == "enforce":
        print(f"  drivetrain limits enforced: {lim['vehicles_limited']} vehicles limited in "
              f"{lim['limited_vehicle_steps']} vehicle-steps")
    if summary["depleted_vehicles"]:
        print(f"  {summary['depleted_vehicles']} batteries ran out (see vehicles.csv)")
    for k, v in summary["skipped_by_vtype"].items():
        print(f"  skipped vType '{k}': {v['vehicles']} vehicles, {v['reason']}")
    print(f"  reports in {path}")
