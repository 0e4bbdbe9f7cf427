"""``roadload sweep``: a parameter study, the product of a spec's axes, on the study engine.

    roadload sweep SPEC.toml [--out DIR] [--jobs N | --scheduler ADDRESS] [--json]

The spec is checked before any run (docs/sweep.md); the runs that a folder already holds
(``DIR/store``) are not run again. Exit code 0 when every run finished, 1 when some
failed (their messages are in runs.csv), 130 after Ctrl-C (what finished is kept).
"""

from __future__ import annotations

import json
import logging
from pathlib import Path

from roadload.errors import UserError

log = logging.getLogger(__name__)

#: Options after ``--`` go to SUMO, in every run (roadload.cli.main).
SUMO_OPTIONS = True


def add_arguments(parser) -> None:
    from roadload.study.engine import add_engine_arguments

    parser.add_argument("spec", help="the sweep spec (TOML; docs/sweep.md)")
    parser.add_argument("--out", default=None,
                        help="output folder; holds the store of finished runs, so run the "
                             "same sweep into it again to resume (default: sweep-out/<spec name>)")
    add_engine_arguments(parser)
    parser.add_argument("--no-figures", action="store_true", help="draw no figures")
    parser.add_argument("--json", action="store_true", help="print the summary as JSON")


def main(options) -> int:
    from roadload.study import spec as spec_mod
    from roadload.study.sweep import check_out, run_sweep

    if options.jobs < 1:
        raise UserError(f"--jobs must be at least 1, got {options.jobs}")
    path = Path(options.spec)
    out = check_out(options.out or Path("sweep-out") / path.stem)  # before anything runs
    sweep = spec_mod.load(path, getattr(options, "sumo_args", ()))
    log.info("%d runs (%s)", len(sweep.runs),
             " x ".join(f"{len(v)} {a}" for a, v in sweep.axes.items()) or "no axes")
    result = run_sweep(sweep, out, jobs=options.jobs, scheduler=options.scheduler,
                       figures=not options.no_figures)
    s = result.summary
    if options.json:
        print(json.dumps(s, indent=1, default=str))
    else:
        before = f" ({s['stored_before']} from an earlier sweep)" if s["stored_before"] else ""
        print(f"roadload sweep: {s['runs']} runs: {s['ok']} ok{before}, {s['failed']} failed"
              + (f", {s['not_run']} not run (interrupted)" if s["not_run"] else ""))
        for f in s["failures"][:10]:
            print(f"  run {f['run']}: {f['error']}")
        if len(s["failures"]) > 10:
            print(f"  ... {len(s['failures']) - 10} more in runs.csv")
        print(f"  tables in {out} (vehicles.parquet, runs.csv)")
    if result.interrupted:
        return 130
    return 1 if s["failed"] else 0
