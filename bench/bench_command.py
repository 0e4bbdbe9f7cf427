"""Benchmark: the whole ``roadload run`` (and ``roadload fcd``) as a user runs it.

Usage::

    python bench/bench_command.py run CFG.sumocfg [--end S] [--pairs 5] [--battery] [--paired]
    python bench/bench_command.py grid [--end 600] [--pairs 5] [--battery] [--paired]
    python bench/bench_command.py fcd CFG.sumocfg [--end S] [--pairs 5]
    python bench/bench_command.py profile CFG.sumocfg [--end S]
    python bench/bench_command.py duel CFG.sumocfg --baseline DIR [--end S] [--pairs 3]

Method
------
Every run is a fresh process, timed from its start to its exit (the reports written),
wall clock with ``time.perf_counter`` around ``subprocess.run`` and CPU time (user +
system) from ``resource.getrusage(RUSAGE_CHILDREN)`` before and after: on a shared
host the CPU time is the steadier of the two, the wall time what a user waits for.

``run`` and ``grid`` compare, on the same configuration and the same end:

- ``A``, a bare libsumo loop (``python -c``): glibc's malloc thresholds as ``roadload
  run`` sets them (:func:`roadload.sim.perf.keep_freed_memory`: SUMO's own allocations
  profit from them too, so without them the ratio B/A would hide part of the plugin's
  cost), ``libsumo.start`` with the configuration, ``--no-step-log true`` and
  ``--end``, then ``simulationStep`` while ``simulation.getTime() <
  simulation.getEndTime()`` and vehicles are expected (libsumo does not stop by
  itself, MODEL-NOTES "SUMO facts"), then ``close``;
- ``B``, ``roadload -q run CFG --out DIR --end S`` (the console script of the
  environment), which stops at the same time by the same rule (it draws figures only
  for the built-in scenarios);
- ``C`` (``--battery``), ``A`` with SUMO's C++ battery device on every vehicle
  (``--device.battery.probability 1``), the yardstick of a built-in energy model. A
  vType with the param ``has.battery.device=true`` (the EV types of the city and of
  the grid here) equips its vehicles in A already; the script says so, and C is then
  the same run as A.

``--baseline DIR`` adds ``B0``, the same ``roadload run`` with ``PYTHONPATH=DIR`` (the
package tree of another version, e.g. the one before a change), and checks that its
reports equal B's (all but the wall time).

After one untimed run of each kind, the kinds run in rounds, in an order that rotates from round to round (A B C, B C A,
C A B, ...); the ratio B/A (and C/A) of each round is formed from runs a minute apart,
and the median and range over the rounds are reported, for wall and for CPU time.

``--paired`` (run, grid) runs each other kind at the same time as A instead, one per core
(and B beside B0), so that the two see the host's load at the same moment; their ratio is
the round's. Each process's CPU time is its own (``os.wait4``). The two contend for the
shared cache and memory, which slows both: the ratio is then that of two commands on a
busy machine. (On this VM, where single runs scatter by up to 1.5x from minute to
minute, the pairs' ratios scattered about as much as the rotating rounds'.)

``grid`` builds the hilly grid of ``bench/bench_plugin.py`` (``netgenerate`` 12×12,
rolling hills of ±12 m, one EV every 0.25 s) and writes a ``.sumocfg`` for it.

``fcd`` compares ``sumo -c CFG --end S --fcd-output fcd.parquet
--fcd-output.acceleration`` (the plain SUMO run that records the FCD, docs/plugin.md)
with ``roadload -q fcd fcd.parquet --net NET --vtypes FILES --routes FILES`` on the FCD
the round's own ``sumo`` run wrote; the ratio is the replay's time over the SUMO run's.

``duel`` runs two versions of the listener on one simulation: this one and the one of
``--baseline DIR`` (a package tree, as for ``--baseline`` above), each built as
``roadload run`` builds it. After each SUMO step one of them processes the step (timed)
and then the other (untimed), which one goes first alternating in blocks of four steps
(A B B A or B A A B at random), so that each is timed in its own steps right after
SUMO's step, as in a run, under the same host load. Both must book the same totals (the
script checks them bit for bit). ``--pairs`` simulations in a row; per simulation the
mean and median listener time of each over the steps with at least 300 vehicles, its
share of SUMO's step, and the ratio of the means.

``profile`` runs ``roadload run`` once under ``python -X importtime`` (the modules
imported, by their cumulative time) and once in this process, phase by phase: imports,
the network read, the lane index, the surfaces, SUMO's start, the listener's start (it
loads the compiled loops), the first step, then every step with the listener's time and
SUMO's time summed separately (the per-step breakdown), and the reports, in wall and CPU
time; "start-up beyond SUMO" sums the phases before the first step that a bare libsumo
loop does not have (with the lane index from its cache, as in every run after the first
on a network), "end beyond SUMO" those after the last (the listener's finish, the
reports; SUMO's own close, which the bare loop has too, is SUMO's). It also times, in fresh
processes, the load of the compiled loops built ahead of time (what a run does) and, for
comparison, numba's import and the first call of each function it compiles at run time
(``ROADLOAD_KERNEL=jit``).
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
WORK = Path(os.environ.get("ROADLOAD_BENCH_DIR", "/tmp/roadload-bench"))

BARE_LOOP = """
import sys
from roadload.sim.perf import keep_freed_memory
keep_freed_memory()  # the malloc thresholds of roadload run
import libsumo
cfg, end, extra = sys.argv[1], sys.argv[2], sys.argv[3:]
libsumo.start(["sumo", "-c", cfg, "--no-step-log", "true", "--end", end] + extra)
sim = libsumo.simulation
stop = sim.getEndTime()
while not (stop >= 0 and sim.getTime() >= stop) and sim.getMinExpectedNumber() > 0:
    libsumo.simulationStep()
libsumo.close()
"""


def _roadload() -> list[str]:
    exe = Path(sys.executable).parent / "roadload"
    if exe.is_file():
        return [str(exe)]
    found = shutil.which("roadload")
    return [found] if found else [sys.executable, "-m", "roadload.cli.main"]


#: name -> environment of that kind's runs (the baseline's PYTHONPATH)
ENV: dict = {}


def timed(cmd, **kw) -> tuple[float, float]:
    """(wall s, CPU s) of one child process, from its start to its exit."""
    r0 = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    p = subprocess.run([str(c) for c in cmd], capture_output=True, text=True, **kw)
    wall = time.perf_counter() - t0
    r1 = resource.getrusage(resource.RUSAGE_CHILDREN)
    if p.returncode != 0:
        raise SystemExit(f"failed ({p.returncode}): {' '.join(map(str, cmd))}\n{p.stderr}")
    cpu = (r1.ru_utime - r0.ru_utime) + (r1.ru_stime - r0.ru_stime)
    return wall, cpu


def _summary(values) -> str:
    return (f"median {statistics.median(values):.3f}, range {min(values):.3f}-{max(values):.3f}"
            if values else "-")


def rounds(kinds: dict, n: int, label: str) -> dict:
    """Run ``kinds`` (name -> command factory) ``n`` rounds in rotating order, after one
    untimed run of each (file caches, numba's cache of a fresh tree)."""
    names = list(kinds)
    times = {k: [] for k in names}
    for k in names:
        timed(kinds[k]("warm"), env=ENV.get(k))
    for r in range(n):
        order = names[r % len(names):] + names[:r % len(names)]
        for k in order:
            times[k].append(timed(kinds[k](r), env=ENV.get(k)))
        row = "  ".join(f"{k} {times[k][-1][0]:6.2f} s ({times[k][-1][1]:6.2f} cpu)" for k in names)
        print(f"{label} round {r + 1}/{n} [{' '.join(order)}]: {row}", flush=True)
    return times


def together(cmds: dict) -> dict:
    """Start the commands (name -> (argv, env)) at once, one per core, and return each
    one's (wall s, CPU s) from its start to its exit (``os.wait4``: its own rusage)."""
    procs, t0, err, out = {}, {}, {}, {}
    for k, (cmd, env) in cmds.items():
        err[k] = tempfile.TemporaryFile()  # not a pipe: SUMO's warnings could fill one
        t0[k] = time.perf_counter()
        procs[k] = subprocess.Popen([str(c) for c in cmd], stdout=subprocess.DEVNULL,
                                    stderr=err[k], env=env)
    by_pid = {p.pid: k for k, p in procs.items()}
    while by_pid:
        pid, status, ru = os.wait4(-1, 0)
        k = by_pid.pop(pid, None)
        if k is None:
            continue
        wall = time.perf_counter() - t0[k]
        procs[k].returncode = os.waitstatus_to_exitcode(status)
        if procs[k].returncode != 0:
            err[k].seek(0)
            raise SystemExit(f"failed ({procs[k].returncode}): {cmds[k][0]}\n"
                             f"{err[k].read()[-2000:].decode(errors='replace')}")
        out[k] = (wall, ru.ru_utime + ru.ru_stime)
    for f in err.values():
        f.close()
    return out


def paired_rounds(kinds: dict, n: int, label: str, base: str) -> dict:
    """``--paired``: each other kind runs at the same time as ``base``, the two on the
    two cores, so that both see the host's load at the same moment (this VM's runs
    scatter by up to 1.5x from minute to minute, while the two of a pair are within a few
    per cent of each other); the pairs of a round in rotating order, which process starts
    first alternating; with B0 also B beside B0. Returns per kind the times of its runs
    beside ``base`` and per pair the ratios (``ratios["B/A"]`` = list of (wall, CPU) of
    B over the A beside it)."""
    others = [k for k in kinds if k != base]
    # (kind, reference) pairs: every kind beside the base; B beside B0 (before/after)
    pairs = [(k, base) for k in others] + ([("B", "B0")] if "B0" in kinds else [])
    times = {k: [] for k in kinds}
    ratios = {f"{k}/{ref}": [] for k, ref in pairs}
    for k, ref in pairs:  # warm: file caches
        together({ref: (kinds[ref]("warm"), ENV.get(ref)), k: (kinds[k]("warm"), ENV.get(k))})
    for r in range(n):
        order = pairs[r % len(pairs):] + pairs[:r % len(pairs)]
        row = []
        for j, (k, ref) in enumerate(order):
            pair = [(ref, kinds[ref](f"{r}{k}")), (k, kinds[k](f"{r}{ref}") if ref != base
                                                    else kinds[k](r))]
            got = together({name: (cmd, ENV.get(name))
                            for name, cmd in (pair if (r + j) % 2 == 0 else pair[::-1])})
            if ref == base:
                times[base].append(got[base])
                times[k].append(got[k])
            ratios[f"{k}/{ref}"].append((got[k][0] / got[ref][0], got[k][1] / got[ref][1]))
            row.append(f"{k} {got[k][0]:6.2f} s ({got[k][1]:6.2f} cpu) with {ref} "
                       f"{got[ref][0]:6.2f} s ({got[ref][1]:6.2f} cpu)")
        print(f"{label} round {r + 1}/{n}: " + ";  ".join(row), flush=True)
    return {"times": times, "ratios": ratios}


def _kind_times(times: dict) -> dict:
    """Print and return each kind's wall and CPU times (median and range)."""
    out = {}
    for k, v in times.items():
        wall, cpu = [w for w, _ in v], [c for _, c in v]
        print(f"  {k}: wall {_summary(wall)} s; CPU {_summary(cpu)} s")
        out[k] = {"wall_s": wall, "cpu_s": cpu}
    return out


def paired_report(res: dict, base: str) -> dict:
    out = _kind_times(res["times"])
    for name, rr in res["ratios"].items():
        rw, rc = [w for w, _ in rr], [c for _, c in rr]
        print(f"  {name}, each against the run beside it: wall {_summary(rw)}; "
              f"CPU {_summary(rc)}")
        out[name] = {"wall": rw, "cpu": rc}
    return out


def report(times: dict, base: str) -> dict:
    out = _kind_times(times)
    for k in times:
        if k == base:
            continue
        rw = [b[0] / a[0] for a, b in zip(times[base], times[k])]
        rc = [b[1] / a[1] for a, b in zip(times[base], times[k])]
        print(f"  {k}/{base}: wall {_summary(rw)}; CPU {_summary(rc)}")
        out[f"{k}/{base}"] = {"wall": rw, "cpu": rc}
    return out


def bench_run(cfg: Path, end: float, pairs: int, battery: bool, out_dir: Path,
              baseline: Path | None = None, paired: bool = False) -> dict:
    out_dir.mkdir(parents=True, exist_ok=True)
    end_s = repr(float(end))
    kinds = {
        "A": lambda r: [sys.executable, "-c", BARE_LOOP, cfg, end_s],
        "B": lambda r: _roadload() + ["-q", "run", cfg, "--out", out_dir / f"run{r}", "--end",
                                      end_s],
    }
    if battery:
        kinds["C"] = lambda r: [sys.executable, "-c", BARE_LOOP, cfg, end_s,
                                "--device.battery.probability", "1"]
    if baseline is not None:  # B0: the same command from another source tree
        kinds["B0"] = lambda r: [sys.executable, "-m", "roadload.cli.main", "-q", "run", cfg,
                                 "--out", out_dir / f"base{r}", "--end", end_s]
        ENV["B0"] = dict(os.environ, PYTHONPATH=str(baseline))
    print(f"{cfg} to t = {end} s, {pairs} rounds; A bare libsumo loop, B roadload run"
          + (", C bare loop with SUMO's battery device" if battery else ""))
    if _has_battery_param(cfg):
        print("  note: a vType of the configuration has the param has.battery.device=true, so "
              "SUMO's battery device runs in A too (C adds nothing)")
    res = (paired_report(paired_rounds(kinds, pairs, "run", "A"), "A") if paired
           else report(rounds(kinds, pairs, "run"), "A"))
    summary = json.loads((out_dir / "run0" / "summary.json").read_text())
    print(f"  (B: {summary['vehicles']} EVs, end {summary['end_time_s']} s)")
    if baseline is not None:
        same = _same_reports(out_dir / "run0", out_dir / "base0")
        print(f"  B and B0 reports identical (but wall_s): {same}")
        res["B_B0_identical"] = same
    return res


def _same_reports(a: Path, b: Path) -> bool:
    names = sorted(p.name for p in a.iterdir())
    if names != sorted(p.name for p in b.iterdir()):
        return False
    for n in names:
        x, y = (a / n).read_bytes(), (b / n).read_bytes()
        if n == "summary.json":
            x, y = (json.loads(t) for t in (x, y))
            for d in (x, y):
                d.pop("wall_s", None)
        if x != y:
            return False
    return True


def _has_battery_param(cfg: Path) -> bool:
    """A vType of the configuration's files equips its vehicles with SUMO's battery
    device (``<param key="has.battery.device" value="true"/>``)."""
    import re

    sys.path.insert(0, str(ROOT))
    from roadload.sim.runner import read_sumocfg

    files = read_sumocfg(cfg)
    pat = re.compile(r'key="has\.battery\.device"\s+value="true"')
    return any(pat.search(p.read_text(errors="replace"))
               for p in files.route_files + files.additional_files)


def bench_fcd(cfg: Path, end: float, pairs: int, out_dir: Path) -> dict:
    sys.path.insert(0, str(ROOT))
    from roadload.io.sumo_tools import binary
    from roadload.sim.runner import read_sumocfg

    files = read_sumocfg(cfg)
    out_dir.mkdir(parents=True, exist_ok=True)
    end_s = repr(float(end))
    vtypes = ",".join(map(str, files.route_files + files.additional_files))
    routes = ",".join(map(str, files.route_files))
    kinds = {
        "sumo": lambda r: [binary("sumo"), "-c", cfg, "--no-step-log", "true", "--end", end_s,
                           "--fcd-output", out_dir / f"fcd{r}.parquet",
                           "--fcd-output.acceleration"],
        "fcd": lambda r: _roadload() + ["-q", "fcd", out_dir / f"fcd{r}.parquet", "--net",
                                        files.net_file, "--vtypes", vtypes, "--routes", routes,
                                        "--out", out_dir / f"rep{r}"],
    }
    print(f"{cfg} to t = {end} s, {pairs} rounds; sumo writing Parquet FCD, then roadload fcd on it")
    # the replay needs its round's FCD: sumo always first within a round
    times = {k: [] for k in kinds}
    for r in range(pairs):
        for k in kinds:
            times[k].append(timed(kinds[k](r)))
        print(f"fcd round {r + 1}/{pairs}: sumo {times['sumo'][-1][0]:.2f} s "
              f"({times['sumo'][-1][1]:.2f} cpu), fcd {times['fcd'][-1][0]:.2f} s "
              f"({times['fcd'][-1][1]:.2f} cpu)", flush=True)
    return report(times, "sumo")


# ------------------------------------------------------------------ grid


def grid_config(end: float) -> Path:
    """The hilly grid of bench_plugin.py with a .sumocfg (built once in WORK/grid)."""
    sys.path.insert(0, str(ROOT / "bench"))
    import bench_plugin as bp

    d = WORK / "grid"
    net, trips, vt = bp.build_grid(d, 0.25, end)
    hilly = bp.add_hills(net, d / "grid-hills.net.xml")
    cfg = d / f"grid-hills-{end:g}.sumocfg"
    cfg.write_text(f"""<configuration>
    <input>
        <net-file value="{hilly.name}"/>
        <route-files value="{Path(trips).name}"/>
        <additional-files value="{Path(vt).name}"/>
    </input>
    <time><begin value="0"/><end value="{end:g}"/></time>
    <random_number><seed value="1"/></random_number>
    <report><no-step-log value="true"/></report>
</configuration>
""")
    return cfg


# ------------------------------------------------------------------ profile


def profile(cfg: Path, end: float, out_dir: Path) -> dict:
    """Start-up and per-step breakdown of one ``roadload run`` (see the module notes)."""
    out_dir.mkdir(parents=True, exist_ok=True)
    res = {}
    # 1. imports of the real command, by python -X importtime
    cmd = [sys.executable, "-X", "importtime", "-m", "roadload.cli.main", "-q", "run", cfg,
           "--out", out_dir / "importtime", "--end", repr(float(end)), "--no-figures"]
    p = subprocess.run([str(c) for c in cmd], capture_output=True, text=True)
    top = []
    for line in p.stderr.splitlines():
        if line.startswith("import time:") and "|" in line:
            _, cum, name = (s.strip() for s in line[len("import time:"):].split("|"))
            if cum.isdigit() and not name.startswith(" ") and \
                    line.split("|")[2][:2] != "  ":  # top level: one blank before the name
                top.append((int(cum) / 1e6, name))
    total = sum(t for t, _ in top)
    print(f"imports of `roadload run` (python -X importtime, top level): {total:.3f} s")
    for t, name in sorted(top, reverse=True)[:12]:
        print(f"  {t:7.3f} s  {name}")
    res["imports_s"] = total
    res["imports_top"] = sorted(top, reverse=True)[:12]
    # 2. the phases, in a fresh process
    code = PHASES.replace("@CFG@", repr(str(cfg))).replace("@END@", repr(float(end)))
    p = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                       cwd=str(out_dir))
    if p.returncode != 0:
        raise SystemExit(p.stderr)
    phases = json.loads(p.stdout.strip().splitlines()[-1])
    print("phases of one run, in one process [s wall, s CPU]:")
    for k, v in phases.items():
        text = (f"{v[0]:8.3f} {v[1]:8.3f}" if isinstance(v, list)
                else f"{v:>8s}" if isinstance(v, str) else f"{v:8.4g}")
        print(f"  {k:44s} {text}")
    res["phases"] = phases
    return res


PHASES = r"""
import json, time
T = {}
w0, c0 = time.perf_counter(), time.process_time()
def mark(name):
    global w0, c0
    w, c = time.perf_counter(), time.process_time()
    T[name] = [w - w0, c - c0]
    w0, c0 = w, c
import libsumo; mark("import libsumo, numpy [SUMO]")  # libsumo's traci imports numpy
from roadload.sim import runner, adapter; mark("import roadload.sim.runner")
from roadload.io.net import cached_lane_index, lane_index, read_net
from roadload.io.surfaces import edge_rolling_factors
files = runner.read_sumocfg(@CFG@)
catalog = runner.VTypeCatalog(files.route_files + files.additional_files)
catalog.check(); mark("vTypes read")
net = read_net(files.net_file); mark("network read, cold (roadload.io.net)")
lanes = lane_index(files.net_file, net=net); mark("lane index built, cold")
lanes, surfaces = cached_lane_index(files.net_file); mark("lane index + surfaces, cache")
factors = edge_rolling_factors(files.net_file, lanes.edge_ids, surfaces)
mark("surfaces")
opts = runner.RunOptions(config=@CFG@, end_s=@END@)
from roadload.sim.perf import import_in_background  # as roadload run does
import_in_background("roadload.io.reports")
conn = adapter.start(runner.sumo_arguments(files, opts), log_path="sumo.log")
mark("SUMO start [SUMO]")
catalog.conn = conn
lis = runner.RoadLoadListener(conn, lanes, catalog, rolling_factor=factors)
mark("listener start (loads the compiled loops)")
T["compiled loops"] = lis._kernels.source if lis.fused else "numpy"
T["libsumo's C++ functions (reads, step)"] = "direct" if adapter.direct(conn) else "swig"
conn.step(); mark("SUMO step 1 [SUMO]")
lis.step(); mark("listener step 1")
n_sumo = n_lis = 0.0
steps = 0
while conn.running():
    a = time.perf_counter(); conn.step(); b = time.perf_counter(); lis.step()
    c = time.perf_counter()
    n_sumo += b - a; n_lis += c - b; steps += 1
mark("steps 2.. (SUMO + listener)")
lis.finish(); mark("listener finish (the running vehicles closed)")
conn.close(); mark("close [SUMO]")  # libsumo.close, as the bare loop's (and the log's fd)
from roadload.cli.run import write_book_reports
import roadload.io.reports; mark("import reports (what the background import left)")
write_book_reports(lis, "report", status="complete", end_time_s=lis.time_s, source="run")
mark("reports written")
beyond = [k for k in T if "[SUMO]" not in k and "cold" not in k and not k.startswith("steps")
          and isinstance(T[k], list)]
ends = ("listener finish (the running vehicles closed)",
        "import reports (what the background import left)", "reports written")
for name, keys in (("start-up beyond SUMO (warm cache)", [k for k in beyond if k not in ends]),
                   ("end beyond SUMO", [k for k in beyond if k in ends]),
                   ("start-up and end beyond SUMO (warm cache)", beyond)):
    T[name] = [sum(T[k][0] for k in keys), sum(T[k][1] for k in keys)]
T["per step: SUMO [ms]"] = 1e3 * n_sumo / max(steps, 1)
T["per step: listener [ms]"] = 1e3 * n_lis / max(steps, 1)
T["per step: listener / SUMO"] = n_lis / n_sumo if n_sumo else float("nan")
T["steps timed"] = steps
print(json.dumps(T))
"""


NUMBA = r"""
import json, sys, time
cpu = time.process_time
c = cpu(); import numba; T = {"import numba [s CPU]": cpu() - c}
from numba.core import dispatcher
loads = []
compile_ = dispatcher.Dispatcher.compile
def timed(self, sig):  # a cached function's first call: load its machine code
    c = cpu()
    try:
        return compile_(self, sig)
    finally:
        loads.append([self.py_func.__name__, cpu() - c, sum(self.stats.cache_hits.values()),
                      sum(self.stats.cache_misses.values())])
dispatcher.Dispatcher.compile = timed
c = cpu(); from roadload.physics import kernel; T["import roadload.physics.kernel [s CPU]"] = cpu() - c
from roadload.sim import runner, adapter
from roadload.io.net import cached_lane_index
files = runner.read_sumocfg(@CFG@)
cat = runner.VTypeCatalog(files.route_files + files.additional_files); cat.check()
lanes, _ = cached_lane_index(files.net_file)
conn = adapter.start(runner.sumo_arguments(files, runner.RunOptions(config=@CFG@, end_s=@END@)),
                     log_path="numba-sumo.log")
cat.conn = conn
lis = runner.RoadLoadListener(conn, lanes, cat)
while conn.running():
    conn.step(); lis.step()
conn.close()
T["loads [name, s CPU, cache hits, cache misses]"] = loads
T["compiled functions in roadload.physics.kernel"] = sorted(
    n for n in dir(kernel) if isinstance(getattr(kernel, n), dispatcher.Dispatcher))
print(json.dumps(T))
"""


AOT = r"""
import json, time
import numpy
cpu = time.process_time
c = cpu(); from roadload.sim import loops; k = loops.load_aot()
print(json.dumps({"load of the ahead-of-time module, digest checked [s CPU]": cpu() - c}))
"""


def numba_costs(cfg: Path, end: float, out_dir: Path) -> dict:
    """What the compiled loops cost a process: the ahead-of-time module's load (what a run
    does, :func:`roadload.sim.loops.load_aot`), and for comparison numba's import and the first
    call of each of its compiled functions (``ROADLOAD_KERNEL=jit``: loads its cached
    machine code; the first of the process also sets up numba's compiler), in fresh
    processes over a whole run."""
    out = {}
    p = subprocess.run([sys.executable, "-c", AOT], capture_output=True, text=True,
                       cwd=str(out_dir))
    out.update(json.loads(p.stdout.strip().splitlines()[-1]) if p.returncode == 0
               else {"ahead-of-time module": p.stderr[-300:]})
    code = NUMBA.replace("@CFG@", repr(str(cfg))).replace("@END@", repr(float(end)))
    p = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                       cwd=str(out_dir), env=dict(os.environ, ROADLOAD_KERNEL="jit"))
    if p.returncode != 0:
        out["numba error"] = p.stderr[-600:]
        return out
    out.update({f"numba (ROADLOAD_KERNEL=jit): {k}": v
                for k, v in json.loads(p.stdout.strip().splitlines()[-1]).items()})
    return out


# ------------------------------------------------------------------ duel


def _swap_in(mods: dict) -> dict:
    """Put the modules ``mods`` (name -> module) under the names ``roadload...`` in
    ``sys.modules``; returns the ones they replace."""
    mine = [k for k in sys.modules if k == "roadload" or k.startswith("roadload.")]
    out = {k: sys.modules.pop(k) for k in mine}
    sys.modules.update(mods)
    return out


class _Tree:
    """``with tree:`` imports resolve to one version of the package (its modules, and
    the ones it imports lazily meanwhile, kept for the next time)."""

    def __init__(self, mods: dict):
        self.mods = mods

    def __enter__(self):
        self.saved = _swap_in(self.mods)

    def __exit__(self, *exc):
        self.mods = _swap_in(self.saved)


def duel(cfg: Path, end: float | None, baseline: Path, rounds: int,
         min_vehicles: int = 300) -> dict:
    """Two listener versions on one simulation (module notes, ``duel``): this package
    (new) and the package tree ``baseline`` (old). Each is built with its own modules
    (the old under ``sys.modules`` names of its own while the new runs); to be called
    before anything imported roadload in the process."""
    import numpy as np

    if any(k == "roadload" or k.startswith("roadload.") for k in sys.modules):
        raise SystemExit("duel: roadload was imported already")
    sys.path.insert(0, str(baseline))
    import roadload as o_pkg

    if not o_pkg.__file__.startswith(str(baseline)):
        raise SystemExit(f"duel: {baseline} has no roadload package")
    sys.path.remove(str(baseline))
    old_tree = _Tree(_swap_in({}))
    import roadload  # noqa: F401  (this one)

    new_tree = _Tree({})
    rng = np.random.default_rng()
    pc = time.perf_counter
    out = []
    for r in range(rounds):
        with old_tree:
            from roadload.sim import adapter as o_adapter, runner as o_runner

            options = o_runner.RunOptions(config=cfg, end_s=end)
            files, catalog, lanes, factors = o_runner.prepare(options)
            conn = o_adapter.start(o_runner.sumo_arguments(files, options))
            catalog.conn = conn
            old = o_runner.RoadLoadListener(conn, lanes, catalog, rolling_factor=factors)
        try:
            from roadload.sim import adapter as n_adapter, runner as n_runner

            conn_new = n_adapter.Connection(conn.api, conn.backend, conn.log_path, None)
            new = n_runner.RoadLoadListener(conn_new, lanes, catalog, rolling_factor=factors)
            lis_t = {True: [], False: []}
            sumo_t = {True: [], False: []}
            k, flip = 0, False
            while conn.running():
                if k % 4 == 0:
                    flip = bool(rng.integers(2))
                a = (k % 4 in (0, 3)) != flip
                k += 1
                t0 = pc()
                conn.step()
                t1 = pc()
                first, second = (new, old) if a else (old, new)
                first.step()
                t2 = pc()
                second.step()
                if new._cs.n >= min_vehicles:
                    lis_t[a].append(t2 - t1)
                    sumo_t[a].append(t1 - t0)
            old.finish()
            new.finish()
        finally:
            conn.close()
        (mo, to), (mn, tn) = old.vehicle_totals(), new.vehicle_totals()
        same = mo == mn and all(np.array_equal(to[c], tn[c], equal_nan=True) for c in to)
        res = {"same_totals": bool(same), "vehicles": len(mn)}
        for a, name in ((True, "new"), (False, "old")):
            li, su = np.asarray(lis_t[a]), np.asarray(sumo_t[a])
            res[name] = {"steps": int(li.size), "listener_ms": 1e3 * float(li.mean()),
                         "median_ms": 1e3 * float(np.median(li)),
                         "sumo_ms": 1e3 * float(su.mean()), "share": float(li.sum() / su.sum())}
        res["new_over_old"] = res["new"]["listener_ms"] / res["old"]["listener_ms"]
        print(f"round {r + 1}: totals {'equal' if same else 'DIFFER'} ({len(mn)} vehicles); "
              + "; ".join(f"{nm} {res[nm]['listener_ms']:.3f} ms (median "
                          f"{res[nm]['median_ms']:.3f}), {100 * res[nm]['share']:.2f} % of "
                          f"SUMO's {res[nm]['sumo_ms']:.2f} ms" for nm in ("new", "old"))
              + f"; new/old {res['new_over_old']:.3f}", flush=True)
        out.append(res)
    ratios = [r["new_over_old"] for r in out]
    print(f"new/old listener time: median {statistics.median(ratios):.3f} "
          f"({min(ratios):.3f}–{max(ratios):.3f}) over {len(ratios)} simulations")
    return {"rounds": out}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("mode", choices=("run", "grid", "fcd", "profile", "duel"))
    ap.add_argument("config", nargs="?", default=None, help=".sumocfg (run, fcd, profile)")
    ap.add_argument("--end", type=float, default=None, help="end time [s] (default: the "
                    "configuration's; grid: 600)")
    ap.add_argument("--pairs", type=int, default=5, help="rounds")
    ap.add_argument("--battery", action="store_true", help="also C: SUMO's battery device")
    ap.add_argument("--json", default=None, help="write the numbers to this file")
    ap.add_argument("--baseline", default=None, metavar="DIR",
                    help="also B0: roadload run with PYTHONPATH=DIR (another version's "
                         "package tree), and check that its reports are B's")
    ap.add_argument("--paired", action="store_true",
                    help="run and grid: each kind at the same time as A, one per core "
                         "(the two see the host's load at the same moment)")
    a = ap.parse_args(argv)
    if a.mode == "duel":  # (before this process imports roadload)
        if not (a.config and a.baseline):
            ap.error("duel needs a .sumocfg and --baseline DIR")
        res = duel(Path(a.config).resolve(), a.end, Path(a.baseline).resolve(), a.pairs)
        if a.json:
            Path(a.json).write_text(json.dumps(res, indent=1))
        return 0
    tmp = Path(tempfile.mkdtemp(prefix="bench-command-"))
    try:
        if a.mode == "grid":
            cfg = grid_config(a.end or 600.0)
        else:
            if not a.config:
                ap.error(f"{a.mode} needs a .sumocfg")
            cfg = Path(a.config).resolve()
        end = a.end
        if end is None:
            sys.path.insert(0, str(ROOT))
            from roadload.sim.runner import read_sumocfg

            end = read_sumocfg(cfg).end_s
            if end is None:
                ap.error("the configuration has no end: give --end")
        if a.mode in ("run", "grid"):
            res = bench_run(cfg, end, a.pairs, a.battery, tmp,
                            Path(a.baseline).resolve() if a.baseline else None, a.paired)
        elif a.mode == "fcd":
            res = bench_fcd(cfg, end, a.pairs, tmp)
        else:
            res = profile(cfg, end, tmp)
            res["numba"] = numba_costs(cfg, end, tmp)
            print("the compiled loops, in fresh processes:")
            for k, v in res["numba"].items():
                print(f"  {k}: {v}")
        if a.json:
            Path(a.json).write_text(json.dumps(res, indent=1, default=str))
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
