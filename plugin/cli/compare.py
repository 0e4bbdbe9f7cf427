"""``roadload compare``: eco-routes against shortest and fastest routes in traffic.

    roadload compare [SCENARIO|FILE.sumocfg] --strategies shortest,fastest,eco-static,eco-dynamic
                     --replications N [--demand light,medium,heavy] [--jobs J | --scheduler ADDRESS]
                     [--out DIR] [--json]

Every input is checked before the first simulation starts; see :mod:`roadload.compare.engine`
for what a run is and :mod:`roadload.compare.report` for the files written. Each run is
stored in ``OUT/store/`` as it finishes (:mod:`roadload.study.store`, as ``roadload
sweep`` does): after Ctrl-C (exit code 130) the report is written over the finished runs
and marked partial, and the same command again runs only the others.
"""

from __future__ import annotations

import json
import logging
import sys

log = logging.getLogger(__name__)

#: Options after ``--`` go to SUMO, in every run (roadload.cli.main).
SUMO_OPTIONS = True


def add_arguments(parser) -> None:
    from roadload.sim.limits import add_limits_argument
    from roadload.compare.engine import DEMAND_LEVELS, STRATEGIES
    from roadload.study.engine import add_engine_arguments

    parser.add_argument("scenario", nargs="?", default="hilltown",
                        help="scenario name or .sumocfg (default: hilltown)")
    parser.add_argument("--strategies", default=",".join(STRATEGIES),
                        help=f"comma-separated routing strategies (default: all: {','.join(STRATEGIES)})")
    parser.add_argument("--replications", type=int, default=5,
                        help="replications (seeds) per demand level and strategy (default: 5)")
    parser.add_argument("--demand", default=None,
                        help=f"comma-separated background demand levels ({','.join(DEMAND_LEVELS)}); "
                             "each needs background_<level>.rou.xml next to the .sumocfg "
                             "(default: the configuration's own route files)")
    add_engine_arguments(parser)
    parser.add_argument("--seed", type=int, default=1, help="seed of the first replication (default: 1)")
    parser.add_argument("--od", default=None,
                        help="OD pair file (default: <config>.od.xml or od.xml next to the .sumocfg; "
                             "'none': no OD fleet, with --penetration)")
    parser.add_argument("--end", type=float, default=None, metavar="S",
                        help="end of every simulation [s]: no background vehicle enters after "
                             "it (default: the configuration's end)")
    parser.add_argument("--max-end", type=float, default=None, metavar="S",
                        help="runs go on past the end until every fleet vehicle has arrived, "
                             "but stop at this time [s] (default: the end + 3600 s; the end "
                             "itself stops the fleet at the end)")
    parser.add_argument("--adaptation-interval", type=float, default=1.0,
                        help="seconds between updates of the measured costs, as SUMO's "
                             "--device.rerouting.adaptation-interval (default: 1, SUMO's)")
    parser.add_argument("--adaptation-weight", type=float, default=0.0,
                        help="weight of the old value in the exponential average, as SUMO's "
                             "--device.rerouting.adaptation-weight; used when "
                             "--adaptation-steps is 0 (default: 0, SUMO's)")
    parser.add_argument("--adaptation-steps", type=int, default=180,
                        help="moving average over this many updates, as SUMO's "
                             "--device.rerouting.adaptation-steps; 0 for the exponential "
                             "average (default: 180, SUMO's)")
    parser.add_argument("--penetration", default=None, metavar="P[,P...]",
                        help="route this share (0 to 1) of the configuration's own EV trips by "
                             "each strategy too, e.g. 0,0.1,0.5,1; the same vehicles for every "
                             "strategy of a replication (default: none; the OD fleet only)")
    parser.add_argument("--reroute-period", default="0", metavar="S[,S...]",
                        help="re-plan every routed vehicle's remaining route every S seconds, as "
                             "SUMO's --device.rerouting.period (default: 0, at departure only)")
    parser.add_argument("--backend", choices=("libsumo", "traci"), default="libsumo")
    add_limits_argument(parser)
    parser.add_argument("--out", default="compare-report", help="output directory (default: compare-report)")
    parser.add_argument("--json", action="store_true", help="print the summary as JSON on stdout")


def options_from(args):
    from roadload.compare.engine import DEMAND_LEVELS, STRATEGIES, CompareOptions, parse_list

    return CompareOptions(
        config=args.scenario, strategies=parse_list(args.strategies, STRATEGIES, "strategy"),
        replications=args.replications,
        demands=parse_list(args.demand, DEMAND_LEVELS, "demand level") if args.demand else (),
        jobs=args.jobs, scheduler=args.scheduler, seed=args.seed, od_file=args.od, end_s=args.end,
        max_end_s=args.max_end,
        adaptation_interval_s=args.adaptation_interval, adaptation_weight=args.adaptation_weight,
        adaptation_steps=args.adaptation_steps, backend=args.backend,
        sumo_args=tuple(getattr(args, "sumo_args", ())),
        penetrations=None if args.penetration is None else _numbers(args.penetration, "--penetration"),
        reroute_periods_s=_numbers(args.reroute_period, "--reroute-period"),
        limits=args.limits)


def _numbers(text: str, flag: str) -> tuple:
    """A comma-separated list of numbers (duplicates dropped, order kept)."""
    from roadload.errors import UserError

    out = []
    for item in str(text).split(","):
        try:
            value = float(item)
        except ValueError:
            raise UserError(f"{flag}: '{item.strip()}' is not a number") from None
        if value not in out:
            out.append(value)
    return tuple(out)


def main(options) -> int:
    from roadload.compare.engine import execute, plan
    from roadload.compare.report import REPORT_MARKER, write_report
    from roadload.compare.statistics import strategies_without_trips
    from roadload.io.outputs import check_destination
    from roadload.study.store import STORE

    # fail before the simulations; the store of finished runs is kept (and resumed)
    out = check_destination(options.out, marker=REPORT_MARKER, keep=(STORE,))
    opts = options_from(options)
    p = plan(opts)
    log.info("%d simulations (%d %s x %d replication(s) x %d strategies%s), %d at a time",
             len(p.tasks), len(p.demands), "case(s)" if p.multi else "demand level(s)",
             opts.replications,
             len(opts.strategies), "; p = 0 once per replication" if any(t.shared for t in p.tasks)
             else "", opts.jobs)
    result = execute(p, store=out)
    doc = write_report(result, out)
    if options.json:
        print(json.dumps(doc, indent=1, sort_keys=True))
    else:
        for line in doc["completion_warnings"]:
            print(f"warning: {line}")
        for line in doc["headline_notes"]:
            print(line)
        print(f"report: {out / 'index.html'}")
    if result.interrupted:
        done = len(p.tasks) - result.runs_not_run
        print(f"roadload compare: interrupted: the report is PARTIAL ({done} of "
              f"{len(p.tasks)} runs); the same command again runs the others", file=sys.stderr)
        return 130
    empty = strategies_without_trips(doc["headline"], opts.strategies, p.demands) if p.pairs else []
    if empty:
        what = ", ".join(f"{s} ({d})" for d, s in empty)
        print(f"roadload: error: no fleet trip completed under {what} by t = "
              f"{p.tasks[0].max_end_s:g} s: nothing to compare (trips in {out / 'trips.csv'})",
              file=sys.stderr)
        return 1
    return 0
