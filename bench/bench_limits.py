"""Drivetrain limits in traffic (``--limits``): what they change on a city, and what they cost.

Usage::

    python bench/bench_limits.py effect CFG.sumocfg --out DIR [--end S] [--sumo-compat]
    python bench/bench_limits.py cost CFG.sumocfg [--end S] [--rounds 3] [--sumo-compat]

``effect`` runs the configuration twice in this process (``roadload.sim.runner.run``),
``--limits off`` and ``--limits enforce``, with SUMO's own battery device on every
vehicle (``--device.battery.probability 1``) and its ``--tripinfo-output`` (unfinished
trips too), writes both reports under DIR (``off/``, ``enforce/``) and prints, for each:

- the MMPEVEM traction deficit (kWh) and the vehicles at a motoring limit;
- the steps at which SUMO's MMPEVEM would return NaN for this project's road load
  (``sumo_nan_steps``; with ``--sumo-compat`` the road load and slope are SUMO's, and
  tests/test_mmpevem_sim.py holds these steps equal to SUMO's own, vehicle for
  vehicle), and SUMO's own count: the vehicles whose battery device reports NaN in the
  tripinfo (``actualBatteryCapacity`` or ``totalEnergyRegenerated``);
- travel time and battery energy of the trips that arrived in both runs (paired by
  vehicle id): totals, median of the per-trip differences, and their ratio.

``cost`` times the whole command as a user runs it, ``roadload -q run CFG --out D
--end S --limits X`` in a fresh process, X alternating off/enforce (the order swapped
every round, after one untimed run of each), wall and CPU time (user + system of the
child), and prints each round's ratio enforce/off with the median and range, and the
share of the enforce run's wall time spent in the limiter's hook (``summary.json``
``limits.hook_time_s``, its calls into SUMO included): on this VM whole runs of the same
command differ by up to ±15 % from one run to the next, so the ratio of two whole runs
is noise-bound where the hook's share is a few per cent. Record ``uptime`` with the
numbers.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time
import xml.etree.ElementTree as ET
from pathlib import Path


def _tripinfo_nan(path: Path) -> tuple[int, int]:
    """(vehicles with a battery element, of which NaN) in a SUMO tripinfo file."""
    n = nan = 0
    for _, el in ET.iterparse(path):
        if el.tag == "battery":
            n += 1
            vals = [el.get(k, "0") for k in ("actualBatteryCapacity", "totalEnergyRegenerated",
                                              "totalEnergyConsumed")]
            if any(v.lower() in ("nan", "-nan") for v in vals):
                nan += 1
        el.clear()
    return n, nan


def effect(args) -> None:
    import pandas as pd

    from roadload.cli.run import write_run_reports
    from roadload.sim.runner import RunOptions, run

    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    res = {}
    for mode in ("off", "enforce"):
        trip = out / f"tripinfo-{mode}.xml"
        compat = {}
        if args.sumo_compat:  # SUMO's own road load and slope: sumo_nan_steps are SUMO's
            from roadload.physics.constants import SUMO_COMPAT

            compat = dict(settings=SUMO_COMPAT, surfaces=False, grade_source="sumo")
        opts = RunOptions(config=args.config, end_s=args.end, limits=mode, **compat,
                          sumo_args=("--device.battery.probability", "1",
                                     "--tripinfo-output", str(trip),
                                     "--tripinfo-output.write-unfinished", "true"))
        t0 = time.perf_counter()
        r = run(opts)
        write_run_reports(r, out / mode)
        wall = time.perf_counter() - t0
        v = pd.read_csv(out / mode / "vehicles.csv")
        n_bat, n_nan = _tripinfo_nan(trip)
        summary = json.loads((out / mode / "summary.json").read_text())
        res[mode] = (v, summary)
        d = summary.get("drivetrain", {})
        print(f"{mode}: {len(v)} vehicles, wall {wall:.0f} s; traction deficit "
              f"{d.get('traction_deficit_wh_total', 0) / 1000:.3f} kWh, "
              f"{d.get('vehicles_at_a_motoring_limit')} vehicles at a motoring limit; "
              f"predicted SUMO NaN: {int(v['sumo_nan_steps'].sum())} steps in "
              f"{int((v['sumo_nan_steps'] > 0).sum())} vehicles; SUMO's tripinfo: "
              f"{n_nan} of {n_bat} batteries NaN; limits {summary.get('limits')}")
    (v0, s0), (v1, s1) = res["off"], res["enforce"]
    d0 = s0["drivetrain"]["traction_deficit_wh_total"]
    d1 = s1["drivetrain"]["traction_deficit_wh_total"]
    print(f"traction deficit enforce/off: {d1:.1f} / {d0:.1f} Wh = "
          f"{(d1 / d0 if d0 else math.nan):.4%}")
    a = v0[v0.status == "arrived"].set_index("vehicle_id")
    b = v1[v1.status == "arrived"].set_index("vehicle_id")
    both = a.index.intersection(b.index)
    tt0 = a.loc[both, "travel_time_s"]
    tt1 = b.loc[both, "travel_time_s"]
    e0, e1 = a.loc[both, "battery_wh"], b.loc[both, "battery_wh"]
    print(f"arrived in both: {len(both)} trips (off {len(a)}, enforce {len(b)})")
    print(f"  travel time: off {tt0.sum() / 3600:.2f} h, enforce {tt1.sum() / 3600:.2f} h "
          f"({tt1.sum() / tt0.sum() - 1:+.2%}); per trip median {(tt1 - tt0).median():+.1f} s, "
          f"p95 {(tt1 - tt0).quantile(0.95):+.1f} s, max {(tt1 - tt0).max():+.1f} s")
    print(f"  battery energy: off {e0.sum() / 1000:.2f} kWh, enforce {e1.sum() / 1000:.2f} kWh "
          f"({e1.sum() / e0.sum() - 1:+.2%}); per trip median {(e1 - e0).median():+.2f} Wh")
    print(f"  all vehicles: energy off {v0.battery_wh.sum() / 1000:.2f} kWh over "
          f"{v0.distance_m.sum() / 1000:.1f} km, enforce {v1.battery_wh.sum() / 1000:.2f} kWh "
          f"over {v1.distance_m.sum() / 1000:.1f} km")


def _timed(cmd, env) -> tuple[float, float]:
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    subprocess.run(cmd, check=True, env=env, stdout=subprocess.DEVNULL)
    wall = time.perf_counter() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    return wall, (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)


def cost(args) -> None:
    exe = str(Path(sys.executable).with_name("roadload"))
    env = dict(os.environ)
    with tempfile.TemporaryDirectory(prefix="bench-limits-") as tmp:
        def cmd(mode, k):
            c = [exe, "-q", "run", args.config, "--out", f"{tmp}/{mode}{k}", "--limits", mode,
                 "--no-figures"]
            if args.sumo_compat:  # the same traffic with and without (the limits bind less)
                c += ["--sumo-compat", "--grade-source", "sumo"]
            return c + (["--end", str(args.end)] if args.end else [])

        for mode in ("off", "enforce"):  # untimed: caches, the lane index, the page cache
            _timed(cmd(mode, "w"), env)
        ratios_wall, ratios_cpu, shares = [], [], []
        for k in range(args.rounds):
            order = ("off", "enforce") if k % 2 == 0 else ("enforce", "off")
            t = {m: _timed(cmd(m, k), env) for m in order}
            rw = t["enforce"][0] / t["off"][0]
            rc = t["enforce"][1] / t["off"][1]
            ratios_wall.append(rw)
            ratios_cpu.append(rc)
            # the option's own work: the hook's time (its calls into SUMO included)
            hook = json.loads(Path(f"{tmp}/enforce{k}/summary.json").read_text())[
                "limits"]["hook_time_s"]
            shares.append(hook / t["enforce"][0])
            print(f"round {k + 1} ({' '.join(order)}): off {t['off'][0]:.1f} s wall "
                  f"{t['off'][1]:.1f} s CPU, enforce {t['enforce'][0]:.1f} s wall "
                  f"{t['enforce'][1]:.1f} s CPU; enforce/off wall {rw:.3f}, CPU {rc:.3f}; "
                  f"hook {hook:.2f} s = {shares[-1]:.1%} of the enforce run", flush=True)
        for name, r in (("wall", ratios_wall), ("CPU", ratios_cpu)):
            print(f"enforce/off {name}: median {statistics.median(r):.3f} "
                  f"(range {min(r):.3f}-{max(r):.3f}, {len(r)} rounds)")
        print(f"hook share of the enforce runs' wall time: median {statistics.median(shares):.1%} "
              f"(range {min(shares):.1%}-{max(shares):.1%})")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("what", choices=("effect", "cost"))
    ap.add_argument("config")
    ap.add_argument("--end", type=float, default=None)
    ap.add_argument("--out", default="bench-limits")
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--sumo-compat", action="store_true",
                    help="--sumo-compat --grade-source sumo (effect: then the predicted NaN "
                         "steps are SUMO's own, tests/test_mmpevem_sim.py)")
    args = ap.parse_args()
    print(f"uptime: {os.popen('uptime').read().strip()}")
    (effect if args.what == "effect" else cost)(args)


if __name__ == "__main__":
    main()
