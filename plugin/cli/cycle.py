"""``roadload cycle``: run the road-load model over drive cycles.

    roadload cycle UDDS NEDC my_trip.csv --vehicle chapter-ev [--grade-deg 1.5]
                   [--json] [--out DIR [--format csv|parquet]]

Each CYCLE is a shipped cycle (UDDS, HWFET, NEDC, WLTC3B, MIDC, CBD; ``--list`` shows
them) or a CSV file (``time_s`` + ``speed_mps``/``speed_kmh``/``speed_mph``, optionally
``grade_percent``/``grade_deg``/``elevation_m``). The report per cycle: duration,
distance, battery energy (Wh, Wh/km), the energy at the wheels split into rolling,
grade, aero and inertia, traction, regenerated and auxiliary energy at the battery, peak
wheel force and peak power. ``--out`` writes one time series per cycle, ``summary.json``
and the figures ``fig_4_18_force.png`` and ``fig_4_19_power.png``.
"""

from __future__ import annotations

import argparse
import json
from dataclasses import asdict
import logging
import math
import sys

from roadload.physics.constants import DEFAULT_SETTINGS, KMH_PER_MPS, SUMO_COMPAT
from roadload.errors import UserError

logger = logging.getLogger(__name__)


# ------------------------------------------------------------- shared with `range`


def add_vehicle_arguments(parser) -> None:
    """--vehicle, wind, air and integration options (shared by `cycle` and `range`)."""
    parser.add_argument("--vehicle", default="chapter-ev", metavar="PRESET|FILE.xml[:VTYPE]",
                        help="vehicle preset or SUMO vType file (default: chapter-ev)")
    parser.add_argument("--wind-speed-mps", type=float, default=0.0, metavar="W",
                        help="wind speed over ground [m/s] (default 0)")
    parser.add_argument("--wind-from-deg", type=float, default=0.0, metavar="D",
                        help="direction the wind comes from, clockwise from north [deg]")
    parser.add_argument("--heading-deg", type=float, default=0.0, metavar="H",
                        help="heading of the vehicle, clockwise from north [deg] (default 0)")
    parser.add_argument("--air-density-kgpm3", type=float, default=None, metavar="RHO",
                        help=f"air density [kg/m³] (default {DEFAULT_SETTINGS.air_density_kgpm3})")
    parser.add_argument("--sumo-compat", action="store_true",
                        help="configure the model like SUMO 1.28's Energy model (g = 9.80665, "
                             "no cos θ on rolling, end-of-step speed, P_aux after the "
                             "efficiency); for an MMPEVEM vehicle SUMO's MMPEVEM road load "
                             "feeds its drivetrain")
    # the option's former name here, kept working for a while: one warning line
    parser.add_argument("--sumo-rules", action=DeprecatedFlag, dest="sumo_compat",
                        help=argparse.SUPPRESS)


class DeprecatedFlag(argparse.Action):
    """A former name of a flag (``--sumo-rules`` of ``--sumo-compat``): sets ``dest`` and
    prints one line on stderr naming the option to use."""

    def __init__(self, option_strings, dest, **kwargs):
        kwargs.pop("nargs", None)
        super().__init__(option_strings, dest, nargs=0, **kwargs)

    def __call__(self, parser, namespace, values, option_string=None):
        setattr(namespace, self.dest, True)
        name = "--" + self.dest.replace("_", "-")
        print(f"roadload: WARNING: {option_string} is deprecated, use {name} (the same)",
              file=sys.stderr)


def settings_from(options):
    """The ModelSettings of the options."""
    settings = SUMO_COMPAT if options.sumo_compat else DEFAULT_SETTINGS
    if options.air_density_kgpm3 is not None:
        settings = settings.with_(air_density_kgpm3=options.air_density_kgpm3)
    return settings


def vehicle_from(options):
    """The VehicleParams of ``--vehicle``."""
    from roadload.io.vtypes import resolve_vehicle

    return resolve_vehicle(options.vehicle)


def check_wind(options) -> None:
    for name in ("wind_speed_mps", "wind_from_deg", "heading_deg"):
        val = getattr(options, name)
        if not math.isfinite(val):
            raise UserError(f"--{name.replace('_', '-')} must be a finite number, got {val}")
    if options.wind_speed_mps < 0:
        raise UserError(f"--wind-speed-mps must be >= 0, got {options.wind_speed_mps}")


def load_cycles(specs, grade_deg=None):
    """Load the cycles; apply a constant ``--grade-deg`` to those without their own grade."""
    import numpy as np

    from roadload.io.cycles import load_cycle

    cycles = []
    for spec in specs:
        c = load_cycle(spec)
        if grade_deg is not None:
            if not -90 < grade_deg < 90:
                raise UserError(f"--grade-deg must be in (-90, 90), got {grade_deg}")
            if c.grade_rad is not None:
                raise UserError("the cycle has its own grade/elevation column; "
                                "--grade-deg would replace it (drop one of the two)",
                                where=f"cycle '{c.name}'")
            c = c.with_grade(np.deg2rad(grade_deg), name=c.name if grade_deg == 0
                             else f"{c.name} @ {grade_deg:g}°")
        cycles.append(c)
    names = [c.name for c in cycles]
    dup = {n for n in names if names.count(n) > 1}
    if dup:
        raise UserError(f"cycle named twice: {', '.join(sorted(dup))}")
    return cycles


def clean_json(obj):
    """Replace NaN/inf by None (JSON has neither)."""
    if isinstance(obj, dict):
        return {k: clean_json(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [clean_json(v) for v in obj]
    if isinstance(obj, float) and not math.isfinite(obj):
        return None
    return obj


def print_table(headers, rows, file=None) -> None:
    """A plain, aligned text table."""
    file = file or sys.stdout
    cells = [headers] + [[str(c) for c in r] for r in rows]
    widths = [max(len(r[i]) for r in cells) for i in range(len(headers))]
    for j, r in enumerate(cells):
        print("  ".join(c.ljust(w) if i == 0 else c.rjust(w)
                        for i, (c, w) in enumerate(zip(r, widths))).rstrip(), file=file)
        if j == 0:
            print("  ".join("-" * w for w in widths), file=file)


def fmt(x, digits=1):
    if x is None or (isinstance(x, float) and not math.isfinite(x)):
        return "-" if x is None or math.isnan(x) else ("inf" if x > 0 else "-inf")
    text = f"{x:.{digits}f}"
    return text[1:] if text.startswith("-") and float(text) == 0 else text


# ------------------------------------------------------------------------ command


def add_arguments(parser) -> None:
    parser.add_argument("cycles", nargs="*", metavar="CYCLE",
                        help="shipped cycle name or CSV file (see --list)")
    parser.add_argument("--list", action="store_true", help="list the shipped cycles and exit")
    add_vehicle_arguments(parser)
    parser.add_argument("--grade-deg", type=float, default=None, metavar="G",
                        help="constant road grade for cycles without their own [deg]")
    parser.add_argument("--initial-soc", type=float, default=None, metavar="S",
                        help="state of charge at the start, 0..1 (default: the vType's "
                             "device.battery.chargeLevel)")
    parser.add_argument("--json", action="store_true", help="print the report as JSON")
    parser.add_argument("--out", metavar="DIR", help="write time series, summary and figures here")
    parser.add_argument("--format", choices=("csv", "parquet"), default="csv",
                        help="time-series format for --out (default csv)")


#: Columns of the terminal table: (header, summary key, scale, digits).
TABLE = (
    ("cycle", "cycle", None, 0),
    ("time[s]", "duration_s", 1.0, 0),
    ("dist[km]", "distance_m", 1e-3, 3),
    ("batt[Wh]", "battery_wh", 1.0, 1),
    ("[Wh/km]", "battery_wh_per_km", 1.0, 1),
    ("roll[Wh]", "rolling_wh", 1.0, 1),
    ("grade[Wh]", "grade_wh", 1.0, 1),
    ("aero[Wh]", "aero_wh", 1.0, 1),
    ("inert[Wh]", "inertia_wh", 1.0, 1),
    ("trac[Wh]", "traction_wh", 1.0, 1),
    ("regen[Wh]", "regenerated_wh", 1.0, 1),
    ("aux[Wh]", "auxiliary_wh", 1.0, 1),
    ("Ft_max[N]", "peak_tractive_force_n", 1.0, 0),
    ("Fwhl_max[N]", "peak_wheel_force_n", 1.0, 0),
    ("P_max[kW]", "peak_wheel_power_w", 1e-3, 2),
)


def report_rows(summaries):
    rows = []
    for s in summaries:
        row = []
        for _, key, scale, digits in TABLE:
            val = s[key]
            row.append(val if scale is None else fmt(val * scale, digits))
        rows.append(row)
    return rows


def main(options) -> int:
    from roadload.io.cycles import standard_cycles

    if options.list:
        from roadload.io.cycles import load_cycle

        rows = []
        for name in standard_cycles():
            c = load_cycle(name)
            rows.append([name, fmt(c.duration_s, 0), fmt(c.distance_m / 1000, 3),
                         fmt(c.max_speed_mps * KMH_PER_MPS, 1), c.source])
        print_table(["name", "time[s]", "dist[km]", "vmax[km/h]", "source"], rows)
        return 0
    if not options.cycles:
        raise UserError("no cycle given (e.g. `roadload cycle UDDS`; `--list` shows the shipped ones)")
    check_wind(options)
    if options.initial_soc is not None and not 0 <= options.initial_soc <= 1:
        raise UserError(f"--initial-soc must be in [0, 1], got {options.initial_soc}")
    from roadload.cycles.model import run_cycle

    settings = settings_from(options)
    cycles = load_cycles(options.cycles, options.grade_deg)
    vehicle = vehicle_from(options)
    q0 = None if options.initial_soc is None else options.initial_soc * vehicle.battery_capacity_wh
    runs = [run_cycle(c, vehicle, settings, wind_speed_mps=options.wind_speed_mps,
                      wind_from_deg=options.wind_from_deg, heading_deg=options.heading_deg,
                      initial_charge_wh=q0) for c in cycles]
    summaries = [r.summary() for r in runs]
    for s in summaries:
        if math.isfinite(s["depleted_at_s"]):
            logger.warning("cycle %s: the battery runs empty at t = %.0f s (SoC clamped at 0)",
                           s["cycle"], s["depleted_at_s"])
        if s["slip_steps"]:
            logger.warning("cycle %s: the demand exceeds the tyre grip (wheel slip) in %d steps",
                           s["cycle"], s["slip_steps"])
        limited = s.get("torque_limit_steps", 0) + s.get("power_limit_steps", 0)
        if limited:
            logger.warning("cycle %s: the demand exceeds the motor's torque or power limit in "
                           "%d steps; the motor delivers its limit there and %.1f Wh of "
                           "traction are missing (traction_deficit_wh)", s["cycle"], limited,
                           s["traction_deficit_wh"])
    if options.out:
        write_outputs(options.out, runs, summaries, options.format)
    if options.json:
        doc = {"vehicle": vehicle.name, "settings": asdict(settings), "cycles": summaries}
        print(json.dumps(clean_json(doc), indent=2))
    else:
        print(f"vehicle {vehicle.name}: {vehicle.mass_kg:g} kg, battery {vehicle.battery_capacity_wh:g} Wh"
              f" (energies: components at the wheels, traction/regen/aux at the battery)")
        print_table([h for h, *_ in TABLE], report_rows(summaries))
        if vehicle.mmpevem:
            print(f"\nMMPEVEM drivetrain of {vehicle.name} (energy lost per part, steps at a limit):")
            print_table([h for h, *_ in DRIVETRAIN_TABLE],
                        [[s["cycle"]] + [fmt(s[k] * scale, d) for _, k, scale, d in DRIVETRAIN_TABLE[1:]]
                         for s in summaries])
    return 0


#: Columns of the MMPEVEM table: (header, summary key, scale, digits).
DRIVETRAIN_TABLE = (
    ("cycle", "cycle", 1.0, 0),
    ("motor[Wh]", "motor_loss_wh", 1.0, 1),
    ("gear[Wh]", "gear_loss_wh", 1.0, 1),
    ("batt_R[Wh]", "battery_loss_wh", 1.0, 1),
    ("fric[Wh]", "friction_brake_wh", 1.0, 1),
    ("deficit[Wh]", "traction_deficit_wh", 1.0, 1),
    ("M_lim", "torque_limit_steps", 1, 0),
    ("P_lim", "power_limit_steps", 1, 0),
    ("M_rec_lim", "recuperation_torque_limit_steps", 1, 0),
    ("P_rec_lim", "recuperation_power_limit_steps", 1, 0),
)


def write_outputs(out_dir, runs, summaries, fmt_name) -> None:
    """Time series per cycle, summary.json and Figs 4.18/4.19, written all at once."""
    from roadload.io.cycle_figures import force_figure, power_figure
    from roadload.io.cycles import safe_filename, timeseries_frame, write_frame
    from roadload.io.outputs import staged_dir

    with staged_dir(out_dir, flag="--out") as tmp:
        for r in runs:
            write_frame(timeseries_frame(r), tmp / f"{safe_filename(r.cycle.name)}.{fmt_name}", fmt_name)
        with open(tmp / "summary.json", "w", encoding="utf-8") as fh:
            json.dump(clean_json({"cycles": summaries}), fh, indent=2)
        force_figure(runs, tmp / "fig_4_18_force.png")
        power_figure(runs, tmp / "fig_4_19_power.png")
    logger.info("wrote %d time series and 2 figures to %s", len(runs), out_dir)
