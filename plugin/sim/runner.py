"""Run a SUMO scenario under libsumo (or traci) with the road-load listener in the loop.

:func:`run` is the library entry point that ``roadload run`` and ``roadload compare``
build on::

    from roadload.sim.runner import RunOptions, run
    result = run(RunOptions(config="scenario.sumocfg", end_s=600))
    result.listener.edges.per_traversal_wh()

The loop honours the configuration's end time (libsumo does not stop by itself;
MODEL-NOTES "SUMO facts"): it steps while ``simulation.getTime() < getEndTime()``
(−1: no end) and vehicles are still expected. A hook with a ``holds_simulation()``
method that returns True keeps it stepping beyond both (``roadload compare``'s fleet,
until every fleet vehicle has arrived), up to ``RunOptions.max_end_s``. A Ctrl-C ends
the loop; the result is then marked partial (``status == "partial"``) and still holds
everything counted.

Vehicle types come from the ``<vType>`` elements of the configuration's route and
additional files, read with :func:`roadload.io.vtypes.read_vtypes`, so that a broken
parameter is reported with its file and line before the simulation starts. A type the
simulation has that no file defines (``DEFAULT_VEHTYPE``, a type added over traci) is
read from the simulation itself (:func:`roadload.sim.adapter.read_vtype`).
"""

from __future__ import annotations

import logging
import os
import tempfile
import time
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from pathlib import Path

from roadload.sim import adapter
from roadload.physics.constants import DEFAULT_SETTINGS, ModelSettings
from roadload.errors import UserError
from roadload.io.progress import SimulatedTime
from roadload.sim.listener import RoadLoadListener
from roadload.sim.perf import keep_freed_memory

log = logging.getLogger(__name__)


# ------------------------------------------------------------------ configuration


@dataclass(frozen=True)
class ScenarioFiles:
    """The files a ``.sumocfg`` names, resolved against its directory."""

    config: Path
    net_file: Path
    route_files: tuple[Path, ...]
    additional_files: tuple[Path, ...]
    begin_s: float | None
    end_s: float | None
    step_length_s: float | None


def resolve_scenario(spec: str | None) -> Path:
    """A ``.sumocfg`` from a scenario name (``tezpur``), a file, or None (the default)."""
    from roadload import scenarios

    if spec is None:
        return scenarios.scenario_config()
    path = Path(spec)
    if spec.endswith(".sumocfg") or path.suffix == ".sumocfg" or path.exists():
        if not path.is_file():
            raise UserError(f"configuration file not found: {spec}")
        return path
    return scenarios.scenario_config(spec)


def read_sumocfg(config) -> ScenarioFiles:
    """Read the input files and times of a ``.sumocfg``.

    Raises
    ------
    UserError
        A missing or malformed file, or no ``net-file``.
    """
    path = Path(config)
    if not path.is_file():
        raise UserError(f"configuration file not found: {path}")
    try:
        root = ET.parse(path).getroot()
    except ET.ParseError as exc:
        raise UserError(f"malformed configuration: {exc}", where=str(path)) from None
    values = {}
    for el in root.iter():
        if "value" in el.attrib:
            values[el.tag] = el.attrib["value"]
    base = path.parent

    def files(key):
        raw = values.get(key, "")
        return tuple(base / p.strip() for p in raw.split(",") if p.strip())

    def number(key):
        raw = values.get(key)
        if raw is None:
            return None
        try:
            return float(raw)
        except ValueError:
            raise UserError(f"'{key}' is not a number: '{raw}'", where=str(path)) from None

    nets = files("net-file")
    if not nets:
        raise UserError("the configuration names no net-file", where=str(path))
    for p in nets + files("route-files") + files("additional-files"):
        if not p.is_file():
            raise UserError(f"file named in the configuration not found: {p}", where=str(path))
    return ScenarioFiles(path, nets[0], files("route-files"), files("additional-files"),
                         number("begin"), number("end"), number("step-length"))


class VTypeCatalog:
    """vType id -> :class:`roadload.physics.vehicle.VehicleParams` (or None and why it is skipped).

    Parameters
    ----------
    files : iterable of path
        Route and additional files to read ``<vType>`` elements from.
    exclude : iterable of str
        vType ids to skip even when electric.
    conn : roadload.sim.adapter.Connection, optional
        For types that no file defines: read from the simulation.
    """

    def __init__(self, files=(), exclude=(), conn=None):
        from roadload.io import vtypes

        self._vtypes = vtypes
        self.defs = {}
        seen = set()
        for p in files:
            key = Path(p).resolve()
            if key in seen:  # (a file given both as vTypes and as routes: read once)
                continue
            seen.add(key)
            try:
                found = vtypes.read_vtypes(p)
            except UserError as exc:
                if "no <vType>" in str(exc):
                    continue
                raise
            self.defs.update(found)
        self.exclude = set(exclude)
        self.conn = conn
        self._cache: dict[str, tuple] = {}

    def check(self) -> int:
        """Map every electric vType of the files now, so that a broken one fails early.

        Returns the number of electric vTypes.
        """
        n = 0
        for vid, d in self.defs.items():
            if d.electric and vid not in self.exclude:
                self(vid)
                n += 1
        return n

    def _param_keys(self):
        v = self._vtypes
        keys = set()
        for spec in v.PARAMETERS:
            if spec.kind == "param":
                keys.add(spec.key)
            keys.update(spec.old_keys)
        keys.update(v.KNOWN_ROADLOAD_KEYS)
        keys.update(spec.key for spec in v.MMPEVEM_PARAMETERS)
        keys.update({"has.battery.device", "device.battery.probability", "loading"})
        return sorted(keys)

    def __call__(self, type_id: str):
        if type_id in self._cache:
            return self._cache[type_id]
        if type_id in self.exclude:
            out = (None, "excluded by --exclude-vtypes")
        elif type_id in self.defs:
            d = self.defs[type_id]
            out = (d.to_params(), "") if d.electric else (None, "not electric")
        elif self.conn is not None:
            attrs, params = adapter.read_vtype(self.conn, type_id, self._param_keys())
            if self._vtypes.is_electric(attrs, params):
                out = (self._vtypes.params_from_sumo(type_id, attrs, params,
                                                     f"vType '{type_id}' (from the simulation)"), "")
            else:
                out = (None, "not electric")
        else:
            out = (None, "not defined in the vType files")
        self._cache[type_id] = out
        return out


# ------------------------------------------------------------------ running


@dataclass
class RunOptions:
    """Everything a run needs. Paths may be str or Path."""

    config: str | Path | None = None      # scenario name, .sumocfg, or None (tezpur)
    end_s: float | None = None            # override the configuration's end
    seed: int | None = None
    settings: ModelSettings = DEFAULT_SETTINGS
    wind_speed_mps: float = 0.0
    wind_from_deg: float = 0.0
    grade_source: str = "lanes"
    accel_source: str = "speed"           # or "sumo": vehicle.getAcceleration
    exact_climb: bool | None = None       # grade energy m·g·Δz (None: unless SUMO's rule/slope)
    lane_reads: str = "on-change"         # or "always" (RoadLoadListener)
    read_mode: str | None = None          # StateReader's: None (getters with libsumo,
                                          # subscriptions with traci), "getters", ...
    compiled: bool = True                 # per-step work in roadload.physics.kernel (False: NumPy)
    surfaces: bool = True                 # per-edge rolling factor from the network
    trace: tuple = ()
    exclude_vtypes: tuple = ()
    backend: str = "libsumo"
    sumo_args: tuple = ()                 # extra SUMO options
    progress: bool | None = None          # None: only when stderr is a terminal
    hooks: tuple = ()
    log_path: Path | None = None
    max_end_s: float | None = None        # never step past this time [s] (None: no cap)
    limits: str = "off"                   # "enforce": SUMO honours the drivetrains (sim.limits)
    program: str = "sumo"                 # or "sumo-gui" (roadload run --gui: roadload.sim.gui)


@dataclass
class RunResult:
    listener: RoadLoadListener
    files: ScenarioFiles
    status: str                           # "complete" or "partial"
    end_time_s: float
    wall_s: float
    sumo_warnings: int
    options: RunOptions
    sumo_log: str = ""
    info: dict = field(default_factory=dict)


def _go_on(conn, holders, max_end_s: float | None) -> bool:
    """Step once more? While vehicles are expected and the configured end is not
    reached, or while a hook holds the simulation (its own vehicles are still to
    depart or driving: compare's fleet), even past the end; never at ``max_end_s``."""
    if max_end_s is not None and conn.time_s() >= max_end_s - 1e-9:
        return False
    return any(h.holds_simulation() for h in holders) or conn.running()


def sumo_arguments(files: ScenarioFiles, options: RunOptions) -> list[str]:
    args = ["-c", str(files.config), "--no-step-log", "true"]
    if options.end_s is not None:
        args += ["--end", repr(float(options.end_s))]
    if options.seed is not None:
        args += ["--seed", str(int(options.seed))]
    return args + [str(a) for a in options.sumo_args]


def prepare(options: RunOptions):
    """Read the scenario, the lanes and the vTypes; nothing is started yet."""
    from roadload.io.net import cached_lane_index

    files = read_sumocfg(resolve_scenario(None if options.config is None else str(options.config)))
    catalog = VTypeCatalog(files.route_files + files.additional_files, options.exclude_vtypes)
    n_ev = catalog.check()
    # read once for the lanes and the surfaces, or from the cache (keyed by content)
    lanes, surfaces = cached_lane_index(files.net_file)
    factors = None
    if options.surfaces:
        from roadload.io.surfaces import edge_rolling_factors

        factors = edge_rolling_factors(files.net_file, lanes.edge_ids, surfaces)
    log.debug("%s: %d electric vTypes in the files, %d lanes", files.config, n_ev, len(lanes))
    return files, catalog, lanes, factors


def run(options: RunOptions) -> RunResult:
    """Run one simulation with the road-load listener; see the module notes."""
    t0 = time.perf_counter()
    from roadload.sim.limits import LIMIT_MODES

    if options.limits not in LIMIT_MODES:
        raise UserError(f"unknown limits mode '{options.limits}' ({', '.join(LIMIT_MODES)})")
    keep_freed_memory()  # steps reuse their arrays' memory (also in compare's workers)
    files, catalog, lanes, factors = prepare(options)
    log_path = options.log_path
    if log_path is None:
        fd, name = tempfile.mkstemp(prefix="roadload-sumo-", suffix=".log")
        os.close(fd)
        log_path = Path(name)
    try:
        conn = adapter.start(sumo_arguments(files, options), backend=options.backend,
                             log_path=log_path, program=options.program)
    except BaseException:
        if options.log_path is None:
            log_path.unlink(missing_ok=True)
        raise

    status = "complete"
    info = {}
    try:
        catalog.conn = conn
        hooks = tuple(options.hooks)
        limiter = None
        if options.limits == "enforce":
            from roadload.sim.limits import DrivetrainLimiter

            limiter = DrivetrainLimiter(conn)
            hooks = (limiter,) + hooks  # before the hooks that act on the fleet
        listener = RoadLoadListener(
            conn, lanes, catalog, settings=options.settings,
            wind_speed_mps=options.wind_speed_mps, wind_from_deg=options.wind_from_deg,
            grade_source=options.grade_source, rolling_factor=factors,
            trace=options.trace, hooks=hooks, accel_source=options.accel_source,
            exact_climb=options.exact_climb, lane_reads=options.lane_reads,
            read_mode=options.read_mode,
            fused=options.compiled)
        end = conn.end_time_s()
        begin = conn.time_s()
        holders = [h for h in options.hooks if callable(getattr(h, "holds_simulation", None))]
        bar = SimulatedTime(begin, end if end >= 0 else None, options.progress)
        try:
            while _go_on(conn, holders, options.max_end_s):
                conn.step()
                listener.step()
                bar.update(listener.time_s, listener.n_running)
        except KeyboardInterrupt:
            status = "partial"
            log.warning("interrupted at t = %.0f s: the report is PARTIAL", listener.time_s)
        finally:
            bar.update(listener.time_s, listener.n_running, force=True)
            bar.close()
        listener.finish()
        end_time = listener.time_s
        info["limits"] = limiter.summary() if limiter is not None else {"mode": "off"}
    finally:
        conn.close()
    errors, warnings = adapter.sumo_messages(conn.log_path)
    text = conn.log_path.read_text(errors="replace") if conn.log_path.is_file() else ""
    if options.log_path is None:
        conn.log_path.unlink(missing_ok=True)
    if warnings:
        log.info("SUMO reported %d warnings (teleports and the like); they are in the "
                 "report's sumo.log", len(warnings))
    return RunResult(listener, files, status, end_time, time.perf_counter() - t0,
                     len(warnings), options, text, info)
