"""Benchmark: routing every EV with rerouting every 60 s, against SUMO's own rerouting device.

Usage::

    python bench/bench_penetration.py CFG.sumocfg [--rounds 3] [--seed 1] [--period 60]
                                      [--strategy fastest] [--work DIR]
                                      [--cross-seeds 2,3 [--cross-only]]

Method
------
Every run is a fresh process, timed from its start to its exit (the report written):
wall clock with ``time.perf_counter``, and CPU time (user + system) summed over the
process and every process it starts (compare's Dask scheduler and worker, which runs
the simulation), polled every 0.1 s with psutil (a process's last 0.1 s can be
missed). Four kinds:

- ``A``: ``roadload -q compare CFG --od none --penetration 0 --strategies S
  --replications 1 --jobs 1`` (the configuration unchanged: one run);
- ``B``: the same with ``--penetration 1 --reroute-period P`` (every EV routed at
  departure by strategy S and re-planned every P s): one run;
- ``C``: ``sumo -c CFG`` (SUMO's C++ binary) with ``--tripinfo-output``;
- ``D``: ``C`` with SUMO's rerouting device on every vehicle,
  ``--device.rerouting.probability 1 --device.rerouting.period P``.

All with ``--seed``. After one untimed run of each kind, the kinds run in rounds whose
order alternates (A B C D, D C B A, ...). Per round the ratios B/A and D/C, and the
differences B − A and D − C; the script prints their medians and ranges over the rounds.
The goal (issue 24): B/A no more than D/C.

The routing's share: ``B`` once more in this process's child with the library
(``roadload.compare.engine._run_task``), which returns the time spent in the routing
hook (``routing_cpu_s``, the CPU time of its thread: the departures' routes, the
re-plans, the searches and the ``setRoute`` calls) and the run's CPU and wall time.

Cross-check (the last round's B and D, and B and D once more for each of
``--cross-seeds``): mean travel time and completion (arrived of
departed) of the EVs under compare's strategy S at p = 1 with rerouting, and under
SUMO's device, on the same configuration and seed; and of A and C (no routing: the
same routes, so they should agree closely).

Give the configuration no end (or an end past the last arrival) and no departures after
it for the cross-check: compare goes on past the end until every EV that departed has
arrived, and ``sumo`` stops at the end.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time
import xml.etree.ElementTree as ET
from pathlib import Path


def timed(cmd, env=None) -> tuple[float, float]:
    """Wall and CPU time of a command and every process it starts. The CPU time is
    polled (psutil, every 0.1 s) over the process tree and summed per process (its own
    user + system time, last seen): compare's Dask worker, which runs the simulation, is
    not among the children whose times ``getrusage`` collects."""
    import psutil

    seen: dict[int, float] = {}
    t0 = time.perf_counter()
    proc = subprocess.Popen(cmd, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    root = psutil.Process(proc.pid)

    def poll():
        try:
            procs = [root] + root.children(recursive=True)
        except psutil.NoSuchProcess:
            return
        for p in procs:
            try:
                t = p.cpu_times()
                seen[p.pid] = t.user + t.system
            except psutil.NoSuchProcess:
                pass

    while proc.poll() is None:
        poll()
        time.sleep(0.1)
    wall = time.perf_counter() - t0
    err = proc.stderr.read()
    if proc.returncode != 0:
        sys.exit(f"failed ({proc.returncode}): {' '.join(map(str, cmd))}\n{err[-2000:]}")
    return wall, sum(seen.values())


def tripinfo(path: Path) -> dict:
    """vehicle id -> duration [s] of the vehicles that arrived (SUMO's tripinfo)."""
    out = {}
    for _, el in ET.iterparse(path):
        if el.tag == "tripinfo":
            out[el.get("id")] = float(el.get("duration"))
            el.clear()
    return out


def compare_trips(report: Path) -> tuple[dict, int]:
    """vehicle id -> travel time [s] of the EVs that arrived, and how many departed."""
    import csv

    done, n = {}, 0
    with open(report / "vehicles.csv") as f:
        for row in csv.DictReader(f):
            n += 1
            if row["completed"] == "True":
                done[row["vehicle"]] = float(row["travel_time_s"])
    return done, n


def departed(path: Path) -> int:
    """Vehicles that departed in a SUMO run (``--statistic-output``)."""
    root = ET.parse(path).getroot()
    return int(root.find("vehicles").get("inserted"))


def stats(values) -> str:
    return f"median {statistics.median(values):.3f} (range {min(values):.3f}-{max(values):.3f})"


def routing_share(cfg: Path, strategy: str, period: float, seed: int) -> dict:
    code = f"""
import json
from roadload.compare.engine import CompareOptions, _run_task, plan
p = plan(CompareOptions(config={str(cfg)!r}, strategies=({strategy!r},), replications=1, seed={seed},
                        od_file="none", penetrations=(1.0,), reroute_periods_s=({period!r},)))
r = _run_task(p.tasks[0])
print(json.dumps({{**r["timing"], **r["routing"]}}))
"""
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    return json.loads(out.stdout.strip().splitlines()[-1])


def main(argv=None) -> int:
    from roadload.io.sumo_tools import binary

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("config", type=Path)
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--period", type=float, default=60.0)
    ap.add_argument("--strategy", default="fastest")
    ap.add_argument("--work", type=Path, default=None)
    ap.add_argument("--cross-seeds", default="", help="further seeds for the cross-check only "
                    "(B and D once each, untimed), e.g. 2,3")
    ap.add_argument("--cross-only", action="store_true", help="only the cross-check of --cross-seeds")
    args = ap.parse_args(argv)
    cfg = args.config.resolve()
    work = args.work or Path(tempfile.mkdtemp(prefix="bench-penetration-"))
    work.mkdir(parents=True, exist_ok=True)
    roadload = str(Path(sys.executable).with_name("roadload"))
    sumo = str(binary("sumo"))
    period = f"{args.period:g}"

    def cmd(kind: str, k, seed: int = args.seed):
        base = ["-q", "compare", str(cfg), "--od", "none", "--strategies", args.strategy,
                "--replications", "1", "--jobs", "1", "--seed", str(seed)]
        if kind == "A":
            return [roadload, *base, "--penetration", "0", "--out", str(work / f"A{k}")]
        if kind == "B":
            return [roadload, *base, "--penetration", "1", "--reroute-period", period,
                    "--out", str(work / f"B{k}")]
        extra = (["--device.rerouting.probability", "1", "--device.rerouting.period", period]
                 if kind == "D" else [])
        return [sumo, "-c", str(cfg), "--seed", str(seed), "--no-step-log", "true",
                "--tripinfo-output", str(work / f"{kind}{k}.tripinfo.xml"),
                "--statistic-output", str(work / f"{kind}{k}.stats.xml"), *extra]

    print(f"# {cfg}; host: {os.uname().nodename}; load before: {os.getloadavg()}")
    extra = [int(x) for x in args.cross_seeds.split(",") if x.strip()]
    if args.cross_only:
        for seed in extra:
            for kind in "BD":
                timed(cmd(kind, f"s{seed}", seed))
            cross_check(work, f"s{seed}", f"seed {seed}: {args.strategy} p=1 reroute {period} s "
                        "vs SUMO's device (B vs D)", "B", "D")
        return 0
    for kind in "ABCD":  # warm-up (caches, the lane index)
        timed(cmd(kind, 0))
    times = {k: [] for k in "ABCD"}
    cpus = {k: [] for k in "ABCD"}
    for r in range(1, args.rounds + 1):
        order = "ABCD" if r % 2 else "DCBA"
        for kind in order:
            w, c = timed(cmd(kind, r))
            times[kind].append(w)
            cpus[kind].append(c)
        print(f"round {r} ({order}): " + ", ".join(
            f"{k} {times[k][-1]:.1f} s wall / {cpus[k][-1]:.1f} s CPU" for k in "ABCD"), flush=True)
    print(f"# load after: {os.getloadavg()}")
    for what, d in (("wall", times), ("CPU", cpus)):
        ours = [b / a for a, b in zip(d["A"], d["B"])]
        sumos = [dd / c for c, dd in zip(d["C"], d["D"])]
        print(f"{what}: compare p=1 reroute {period} s over p=0 (B/A): {stats(ours)}")
        print(f"{what}: SUMO rerouting device over plain SUMO (D/C):   {stats(sumos)}")
        print(f"{what}: B - A {stats([b - a for a, b in zip(d['A'], d['B'])])} s; "
              f"D - C {stats([dd - c for c, dd in zip(d['C'], d['D'])])} s")
    share = routing_share(cfg, args.strategy, args.period, args.seed)
    print(f"routing share of the p=1 run: {share['routing_cpu_s']:.2f} s CPU of the run's "
          f"{share['cpu_s']:.1f} s CPU ({100 * share['routing_cpu_s'] / share['cpu_s']:.1f} %; wall "
          f"{share['wall_s']:.1f} s), {share['network_routings']} routes computed, "
          f"{share['searches']} searches, {share['routes_changed']} routes changed")
    k = args.rounds
    cross_check(work, k, f"seed {args.seed}: no routing (A vs C)", "A", "C")
    cross_check(work, k, f"seed {args.seed}: {args.strategy} p=1 reroute {period} s vs SUMO's "
                "device (B vs D)", "B", "D")
    for seed in extra:
        for kind in "BD":
            timed(cmd(kind, f"s{seed}", seed))
        cross_check(work, f"s{seed}", f"seed {seed}: {args.strategy} p=1 reroute {period} s "
                    "vs SUMO's device (B vs D)", "B", "D")
    print(f"# files in {work}")
    return 0


def cross_check(work: Path, k, label: str, ours: str, theirs: str) -> None:
    """Completion and mean travel times of a compare run and a SUMO run."""
    mine, n_mine = compare_trips(work / f"{ours}{k}")
    sumo_done = tripinfo(work / f"{theirs}{k}.tripinfo.xml")
    n_sumo = departed(work / f"{theirs}{k}.stats.xml")
    both = sorted(set(mine) & set(sumo_done))
    print(f"cross-check, {label}: completion {len(mine)}/{n_mine} against {len(sumo_done)}/{n_sumo}; "
          f"mean travel time {statistics.fmean(mine.values()):.1f} s against "
          f"{statistics.fmean(sumo_done.values()):.1f} s; over the {len(both)} vehicles arrived in "
          f"both: {statistics.fmean(mine[v] for v in both):.1f} s against "
          f"{statistics.fmean(sumo_done[v] for v in both):.1f} s", flush=True)


if __name__ == "__main__":
    raise SystemExit(main())
