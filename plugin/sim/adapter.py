"""The one module that talks to SUMO through libsumo or traci.

Everything else in the package is either pure computation or file I/O. This module
starts and closes a simulation, turns SUMO's errors into :class:`roadload.errors.UserError`
with SUMO's own message, attaches a step listener, and reads the state of many vehicles
per step in batches.

The connection
--------------
:class:`Connection` wraps either the ``libsumo`` module (SUMO in this process, the
fast path) or a ``traci`` connection to a ``sumo``/``sumo-gui`` process. Both expose
the same domain API (``conn.api.vehicle.getSpeed(...)``), so the step listener only
ever sees a :class:`Connection`.

Reading vehicle state
---------------------
Measured on a 12×12 grid with about 1,150 vehicles at once (libsumo 1.28, this
machine, best of 20; ``bench/bench_plugin.py --reads`` repeats it):

=============================================  ===========================
read speed, acceleration, lane, lane position  time per step
=============================================  ===========================
direct getters, one call per vehicle each      ≈ 1.2 ms (≈ 0.26 µs a call)
``subscribe`` + ``getAllSubscriptionResults``  ≈ 1.1 ms to unpack, but the
                                               subscribed step itself is
                                               ≈ 3 ms slower (SUMO builds
                                               the result dicts every step)
a junction context subscription over the net   ≈ 1.1 ms, step ≈ 5 ms slower
=============================================  ===========================

Direct getters, mapped over the id list, are the fastest with libsumo, in line with
MODEL-NOTES. Over a traci socket every getter is a round trip, so there the reader uses
subscriptions (one message per step). :class:`StateReader` picks by backend.

libsumo's C++ functions, many vehicles a call
---------------------------------------------
A SWIG getter costs about twice SUMO's own work for the value: the Python call, the id
turned into a ``std::string``, a Python float built. The extension module
``roadload.sim._sumo_direct`` (plugin/sim/_sumo_direct.cpp, built at installation on
Linux) calls the same C++ functions of libsumo's public API
(``libsumo::Vehicle::getSpeed(const std::string&)`` and the other float getters, and
``getLaneID`` with the lane's code looked up in C++), found by name in the libsumo
module already loaded (the same simulation), for a whole list of ids in one call, into
NumPy arrays. The values are the same; on the Berlin city (about 860 vehicles at once,
after SUMO's step) a speed costs about 180 ns a vehicle instead of 360 ns. The module
also runs SUMO's step with Python's GIL released (:meth:`Connection.step`). It calls
libsumo's public functions only (no SUMO internals, no object layouts). Where the
module is missing or does not find the functions (another C++ ABI), the reader maps
SWIG's getters and the step is libsumo's, with the same values. ``ROADLOAD_LIBSUMO``
chooses (:func:`direct`).
"""

from __future__ import annotations

import contextlib
import io
import logging
import math
import os
import subprocess
import sys
import tempfile
import time
from itertools import repeat
from pathlib import Path
from typing import NamedTuple

import numpy as np

from roadload.errors import UserError
from roadload.io.sumo_tools import binary, proj_data_env, sumo_messages_in

log = logging.getLogger(__name__)

BACKENDS = ("libsumo", "traci")


def _api(backend: str):
    if backend == "libsumo":
        import libsumo

        return libsumo
    if backend == "traci":
        import traci

        return traci
    raise UserError(f"unknown SUMO backend '{backend}' (expected one of {', '.join(BACKENDS)})")


def _error_types():
    """SUMO's exception classes of both backends (imported lazily)."""
    types = []
    with contextlib.suppress(ImportError):
        import libsumo

        types += [libsumo.TraCIException, libsumo.FatalTraCIError]
    with contextlib.suppress(ImportError):
        import traci.exceptions

        types += [traci.exceptions.TraCIException, traci.exceptions.FatalTraCIError]
    return tuple(types)


class _FdCapture:
    """Send file descriptors 1 and 2 (C++ stdout and stderr, where libsumo writes) to a
    log file.

    libsumo prints SUMO's messages from C++ straight to fd 1 ("Loading net-file ...",
    with ``verbose``) and fd 2 (warnings, errors); Python's own stdout and stderr (a
    command's JSON, our log lines, the progress bar) are restored between the captured
    calls, so stdout carries only what the command prints.
    """

    FDS = (1, 2)

    def __init__(self, path: Path):
        self.path = path
        self._file = open(path, "ab", buffering=0)
        self._saved = None

    def __enter__(self):
        sys.stdout.flush()
        sys.stderr.flush()
        self._saved = [os.dup(fd) for fd in self.FDS]
        for fd in self.FDS:
            os.dup2(self._file.fileno(), fd)
        return self

    def __exit__(self, *exc):
        for fd, saved in zip(self.FDS, self._saved):
            os.dup2(saved, fd)
            os.close(saved)
        self._saved = None
        return False

    def close(self):
        self._file.close()


def sumo_messages(log_path: Path | None) -> tuple[list[str], list[str]]:
    """SUMO's error and warning lines from its log. ([errors], [warnings])"""
    if log_path is None or not Path(log_path).is_file():
        return [], []
    return sumo_messages_in(Path(log_path).read_text(errors="replace"))


class Connection:
    """A running SUMO simulation, over libsumo or traci.

    Attributes
    ----------
    api : module or traci.Connection
        The domain API (``api.vehicle``, ``api.simulation``, ...).
    backend : str
        ``"libsumo"`` or ``"traci"``.
    log_path : pathlib.Path
        File that receives SUMO's messages.
    """

    def __init__(self, api, backend: str, log_path: Path, capture: _FdCapture | None):
        self.api = api
        self.backend = backend
        self.log_path = log_path
        self._capture = capture
        self._closed = False
        self._direct = False  # roadload.sim._sumo_direct, bound on first use (direct())
        self._step = None  # the step function (Connection.step)

    def _guard(self):
        return self._capture if self._capture is not None else contextlib.nullcontext()

    def step(self) -> None:
        """Advance one simulation step; SUMO errors become :class:`UserError`.

        With libsumo, SUMO computes the step with Python's GIL released where
        :func:`direct` binds (its module notes); then, as ``libsumo.simulationStep``
        does, libsumo's step listeners are called (:func:`attach_listener`).
        """
        if self._step is None:
            self._step = _step_function(self)
        try:
            with self._guard():
                self._step()
        except _error_types() as exc:
            raise self.error(exc, "the simulation failed") from None

    def error(self, exc, what: str) -> UserError:
        errors, _ = sumo_messages(self.log_path)
        detail = errors[-1] if errors else (str(exc) or type(exc).__name__)
        return UserError(f"{what}: SUMO: {' '.join(detail.split())}")

    def time_s(self) -> float:
        return self.api.simulation.getTime()

    def end_time_s(self) -> float:
        """The configuration's end time; −1 when it has none. [s]"""
        return self.api.simulation.getEndTime()

    def step_length_s(self) -> float:
        return self.api.simulation.getDeltaT()

    def ballistic(self) -> bool | None:
        """SUMO moves vehicles by the ballistic update (``--step-method.ballistic``);
        None when SUMO cannot tell."""
        try:
            value = self.api.simulation.getOption("step-method.ballistic")
        except (AttributeError, *_error_types()):
            return None
        return str(value).strip().lower() in ("true", "1", "yes", "on", "x")

    def running(self) -> bool:
        """Vehicles still expected and the configured end not reached."""
        sim = self.api.simulation
        end = sim.getEndTime()
        if end >= 0 and sim.getTime() >= end:
            return False
        return sim.getMinExpectedNumber() > 0

    # -- vehicles that a hook adds and removes (``roadload compare``'s fleet)
    def _call(self, what: str, fn, *args, **kwargs):
        try:
            with self._guard():
                return fn(*args, **kwargs)
        except _error_types() as exc:
            detail = " ".join((str(exc) or type(exc).__name__).split())
            raise UserError(f"{what}: SUMO: {detail}") from None

    def add_route(self, route_id: str, edges) -> None:
        """Define the route ``route_id`` over ``edges`` (``route.add``)."""
        self._call(f"route '{route_id}'", self.api.route.add, route_id, list(edges))

    def add_vehicle(self, vehicle_id: str, route_id: str, type_id: str, *, depart: str = "now",
                    depart_lane: str = "best", depart_pos: str = "base",
                    depart_speed: str = "0") -> None:
        """Add a vehicle to the insertion queue (``vehicle.add``; SUMO's depart values)."""
        self._call(f"vehicle '{vehicle_id}'", self.api.vehicle.add, vehicle_id, route_id,
                   typeID=type_id, depart=depart, departLane=depart_lane,
                   departPos=depart_pos, departSpeed=depart_speed)

    def set_route(self, vehicle_id: str, edges) -> None:
        """Give a vehicle a new route, which starts with its current edge (``vehicle.setRoute``)."""
        self._call(f"vehicle '{vehicle_id}'", self.api.vehicle.setRoute, vehicle_id, list(edges))

    def departed_ids(self) -> list:
        """Vehicles that entered the network in the last step."""
        return list(self.api.simulation.getDepartedIDList())

    def route_state(self, vehicle_id: str) -> tuple[tuple, int, str]:
        """A driving vehicle's route, the index of its current edge in it, and the road
        it is on (an internal ``:junction`` edge between two edges of the route, "" while
        teleporting): ``vehicle.getRoute``, ``getRouteIndex``, ``getRoadID``."""
        v = self.api.vehicle
        return self._call(f"vehicle '{vehicle_id}'", lambda: (
            tuple(v.getRoute(vehicle_id)), v.getRouteIndex(vehicle_id), v.getRoadID(vehicle_id)))

    def arrived_ids(self) -> list:
        """Vehicles that arrived (or were removed) in the last step."""
        return list(self.api.simulation.getArrivedIDList())

    def loaded_ids(self) -> list:
        """Vehicles loaded in the last step (from the route files, a flow, or ``add_vehicle``)."""
        return list(self.api.simulation.getLoadedIDList())

    def waiting_ids(self) -> list:
        """Vehicles loaded but not (yet) in the network: their departure is to come, or
        there was no room to insert them."""
        v = self.api.vehicle
        running = set(v.getIDList()) | set(v.getTeleportingIDList())
        return [i for i in v.getLoadedIDList() if i not in running]

    def remove_vehicles(self, ids) -> None:
        """Take vehicles out of the simulation, whether waiting or driving (``vehicle.remove``)."""
        remove = self.api.vehicle.remove
        for vid in ids:
            self._call(f"vehicle '{vid}'", remove, vid)

    def close(self) -> None:
        if self._closed:
            return
        self._closed = True
        try:
            with self._guard():
                self.api.close()
        except _error_types():  # already closed by SUMO after a fatal error
            pass
        finally:
            if self._capture is not None:
                self._capture.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
        return False


def start(sumo_args: list[str], *, backend: str = "libsumo", log_path: Path | None = None,
          label: str | None = None, program: str = "sumo") -> Connection:
    """Start SUMO with ``sumo_args`` (everything after the binary name).

    Parameters
    ----------
    sumo_args : list of str
        SUMO options, e.g. ``["-c", "scenario.sumocfg", "--seed", "1"]``.
    backend : {"libsumo", "traci"}
        SUMO in this process (libsumo) or a ``sumo`` process over a socket (traci).
    log_path : path, optional
        Where SUMO's messages go; a temporary file by default.
    label : str, optional
        traci connection label (several traci simulations at once).
    program : {"sumo", "sumo-gui"}
        The binary: ``sumo-gui`` opens SUMO's window, over traci only (the wheel's
        libsumo can drive its GUI too, but until its scenario has loaded, in a thread
        of its own, the simulation expects no vehicles, and runs hung after their last
        step three times in about 25 under Xvfb); :func:`gui_boundary` and the other
        sumo-gui functions below work on it.

    Raises
    ------
    UserError
        When SUMO refuses to load, with SUMO's own message.
    """
    if program != "sumo" and backend != "traci":
        raise UserError(f"{program} runs over traci (backend 'traci'), not {backend}")
    api = _api(backend)
    proj_data_env()  # libsumo's libproj (and a traci child's) finds its proj.db
    if log_path is None:
        fd, name = tempfile.mkstemp(prefix="roadload-sumo-", suffix=".log")
        os.close(fd)
        log_path = Path(name)
    log_path = Path(log_path)
    cmd = [binary(program)] + list(sumo_args)
    capture = None
    try:
        if backend == "libsumo":
            capture = _FdCapture(log_path)
            with capture:
                api.start(cmd)
            conn = Connection(api, backend, log_path, capture)
        else:
            kwargs = {"label": label} if label else {}
            # SUMO writes every message to --log; its stdout (the verbose "Loading ..."
            # lines) would land on ours, which carries a command's JSON
            # (and traci prints its connection retries with print())
            said = io.StringIO()
            with contextlib.redirect_stdout(said):
                api.start(cmd + ["--log", str(log_path)], stdout=subprocess.DEVNULL, **kwargs)
            if said.getvalue().strip():
                log.debug("traci: %s", " ".join(said.getvalue().split()))
            conn = Connection(api.getConnection(label) if label else api.getConnection(),
                              backend, log_path, None)
    except _error_types() as exc:
        if capture is not None:
            capture.close()
        errors, _ = sumo_messages(log_path)
        detail = "; ".join(errors[:2]) if errors else (str(exc) or type(exc).__name__)
        raise UserError(f"SUMO could not start: {' '.join(detail.split())}") from None
    _, warnings = sumo_messages(log_path)
    for w in warnings[:5]:
        log.warning("SUMO: %s", w)
    if len(warnings) > 5:
        log.warning("SUMO: %d more warnings in %s", len(warnings) - 5, log_path)
    return conn


def attach_listener(conn: Connection, listener) -> int:
    """Register ``listener`` (anything with ``step(t) -> bool``) as SUMO step listener.

    SUMO then calls ``listener.step(t)`` at the end of every ``simulationStep``. The
    wrapper subclasses the backend's own ``StepListener`` (libsumo's is a SWIG
    director class, traci's a Python class); the listener itself imports neither.
    Returns the listener id for :func:`detach_listener`.
    """
    base = _api(conn.backend).StepListener

    class _Bridge(base):
        def __init__(self, target):
            super().__init__()
            self.target = target

        def step(self, t=0):
            return bool(self.target.step(t))

    bridge = _Bridge(listener)
    listener._sumo_bridge = bridge  # keep the SWIG director alive
    return conn.api.addStepListener(bridge)


def detach_listener(conn: Connection, listener_id: int) -> None:
    conn.api.removeStepListener(listener_id)


def _step_function(conn: Connection):
    """What :meth:`Connection.step` calls: with libsumo and :func:`direct`, SUMO's C++
    step without the GIL followed by libsumo's own call of its step listeners (what
    ``libsumo.simulationStep`` does after the step); else the backend's
    ``simulationStep``."""
    mod = direct(conn) if conn.backend == "libsumo" else None
    manage = getattr(getattr(conn.api, "_stepManager", None), "manageStepListeners", None)
    if mod is None or manage is None:  # (a libsumo laid out otherwise: its own step)
        return conn.api.simulationStep
    sumo_step = mod.step

    def step():
        sumo_step(0.0)
        manage(0.0)

    return step


# ------------------------------------------------------------------ batched reads


class StepEvents(NamedTuple):
    """What happened to vehicles in the last step (lists of ids), and SUMO's time now
    (``simulation.getTime``, read in the same call where the reader can; else None). [s]"""

    departed: list
    arrived: list
    teleport_start: list
    teleport_end: list
    time_s: float | None = None


class VehicleState(NamedTuple):
    """The state of the vehicles asked for, after the step (arrays in the asked order)."""

    speed_mps: np.ndarray
    accel_mps2: np.ndarray | None  # None when not read (derived from the speeds)
    lane_ids: list
    pos_m: np.ndarray | None       # None when not asked for
    angle_deg: np.ndarray | None
    slope_deg: np.ndarray | None


class DepartInfo(NamedTuple):
    """Per departed vehicle: type id, route key (:func:`route_key`) and the speed it was
    inserted with (:meth:`StateReader.depart_info`)."""

    type_ids: list
    route_keys: list
    speeds: np.ndarray


def route_key(route_id: str, edges) -> str:
    """The reports' route key of a vehicle: its route's id, but for a route of its own
    (SUMO's ``"!" + id``: a trip's, or a route given inside the vehicle; or none) the
    first and last edge of ``edges`` as ``"first->last"`` (the trip's origin and
    destination)."""
    if route_id and not route_id.startswith("!"):
        return route_id
    return f"{edges[0]}->{edges[-1]}" if len(edges) else "->"


def _getters(conn: Connection, domain: str, methods) -> tuple:
    """The functions ``conn.api.<domain>.<method>``; with libsumo its SWIG functions
    ``_libsumo.<domain>_<method>`` themselves, of which libsumo's Python methods are
    one-line wrappers (calling them directly saves about 40 % of a getter's time)."""
    raw = getattr(conn.api, "_libsumo", None) if conn.backend == "libsumo" else None
    names = [f"{domain}_{m}" for m in methods]
    if raw is not None and all(hasattr(raw, n) for n in names):
        return tuple(getattr(raw, n) for n in names)
    api = getattr(conn.api, domain)
    return tuple(getattr(api, m) for m in methods)


DIRECT = ("auto", "direct", "swig")
#: The float getters of libsumo.vehicle that the bulk reads call (their C++ names).
BULK_GETTERS = ("getSpeed", "getAcceleration", "getLanePosition", "getAngle", "getSlope")


def direct(conn: Connection):
    """``roadload.sim._sumo_direct`` bound to ``conn``'s libsumo (module notes: bulk reads
    of :data:`BULK_GETTERS`, SUMO's step without the GIL), or None: traci, the module not
    built, or libsumo without the functions (an INFO line says why). Bound once a
    connection. ``ROADLOAD_LIBSUMO`` chooses: ``auto`` (default: the module where it
    binds, else SWIG's functions), ``direct`` (the module, else a :class:`UserError`),
    ``swig`` (libsumo's Python functions only)."""
    if conn._direct is not False:
        return conn._direct
    choice = os.environ.get("ROADLOAD_LIBSUMO", "auto").strip().lower() or "auto"
    if choice not in DIRECT:
        raise UserError(f"environment variable ROADLOAD_LIBSUMO={choice!r}: expected "
                        f"{', '.join(DIRECT)}")
    mod = None
    if conn.backend != "libsumo":
        if choice == "direct":
            raise UserError(f"ROADLOAD_LIBSUMO={choice}: needs the libsumo backend")
    elif choice != "swig":
        try:
            from roadload.sim import _sumo_direct as mod

            raw = getattr(conn.api, "_libsumo", None)
            if raw is None or not getattr(raw, "__file__", None):
                raise ImportError("libsumo has no extension module file")
            mod.bind(raw.__file__, conn.api.TraCIException, conn.api.FatalTraCIError,
                     list(BULK_GETTERS))
        except (ImportError, OSError) as exc:
            if choice == "direct":
                raise UserError(f"ROADLOAD_LIBSUMO={choice}: libsumo's C++ functions are not "
                                f"available ({exc})") from None
            log.info("libsumo through its Python functions only (%s)", exc)
            mod = None
    conn._direct = mod
    return mod


def _bulk_getters(conn: Connection) -> tuple:
    """For each of :data:`BULK_GETTERS` a function of a list of ids that returns their
    values as a float array: one call of :func:`direct`'s module, else SWIG's getters
    mapped over the ids."""
    mod = direct(conn)
    if mod is None:
        def mapped(get):
            return lambda ids: np.fromiter(map(get, ids), float, len(ids))

        return tuple(mapped(g) for g in _getters(conn, "vehicle", BULK_GETTERS))
    read = mod.read

    def bulk(k):
        def get(ids):
            out = np.empty(len(ids))
            read(k, ids, out)
            return out
        return get

    return tuple(bulk(k) for k in range(len(BULK_GETTERS)))


class StateReader:
    """Batched reads of vehicle state for the step listener.

    ``mode="getters"`` calls each getter once per vehicle (fastest with libsumo, see
    the module notes); ``mode="subscriptions"`` subscribes each vehicle on departure
    and reads ``getAllSubscriptionResults`` (one message per step over traci).
    """

    def __init__(self, conn: Connection, *, angle: bool = False, slope: bool = False,
                 accel: bool = True, mode: str | None = None):
        self.conn = conn
        self.angle = angle
        self.slope = slope
        self.accel = accel
        self.mode = mode or ("getters" if conn.backend == "libsumo" else "subscriptions")
        if self.mode not in ("getters", "subscriptions"):
            raise UserError(f"unknown read mode '{self.mode}' (getters, subscriptions)")
        c = _api(conn.backend).constants
        self._vars = [c.VAR_SPEED, c.VAR_ACCELERATION, c.VAR_LANE_ID, c.VAR_LANEPOSITION]
        if not accel:
            self._vars.remove(c.VAR_ACCELERATION)
        if angle:
            self._vars.append(c.VAR_ANGLE)
        if slope:
            self._vars.append(c.VAR_SLOPE)
        self._lane_id, self._lane_index = _getters(conn, "vehicle", ("getLaneID",
                                                                     "getLaneIndex"))
        # speed, acceleration, lane position, angle, slope of a list of ids at once
        self._bulk = _bulk_getters(conn)
        self._events = _getters(conn, "simulation", (
            "getDepartedIDList", "getArrivedIDList", "getStartingTeleportIDList",
            "getEndingTeleportIDList"))
        self._info = _getters(conn, "vehicle", ("getTypeID", "getRouteID", "getRoute"))

    def events(self) -> StepEvents:
        mod = direct(self.conn)
        if mod is not None:
            return StepEvents(*mod.events())
        dep, arr, t_start, t_end = self._events
        return StepEvents(dep(), arr(), t_start(), t_end())

    def depart_info(self, ids) -> DepartInfo:
        """:class:`DepartInfo` of ``ids`` (subscribing them in subscriptions mode)."""
        mod = direct(self.conn)
        if mod is not None:  # one call, no Python string for every edge of the routes
            types, keys = mod.depart_info(ids)
        else:
            type_id, route_id, route = self._info
            types = list(map(type_id, ids))
            keys = [route_key(r, route(i) if not r or r.startswith("!") else ())
                    for i, r in zip(ids, map(route_id, ids))]
        if self.mode == "subscriptions":
            v = self.conn.api.vehicle
            for i in ids:
                v.subscribe(i, self._vars)
        return DepartInfo(types, keys, self.speeds(ids))

    def depart_into(self, ids, codes, pos, speeds, row: int) -> tuple[list, list]:
        """The type ids and route keys (:func:`route_key`) of the departed ``ids``, and
        their lane codes, lane positions [m] and speeds [m/s] written at rows ``row``,
        ``row + 1``, ... of the arrays given (the listener's compute set, which reserved
        them): one call of :func:`direct`'s module, else :meth:`depart_info` and
        :meth:`lane_codes_at`."""
        mod = direct(self.conn)
        if mod is not None and self.mode == "getters":
            return mod.depart_info(ids, codes, pos, speeds, row)
        info = self.depart_info(ids)
        rows = slice(row, row + len(ids))
        speeds[rows] = info.speeds
        codes[rows], pos[rows] = self.lane_codes_at(ids)
        return info.type_ids, info.route_keys

    def speeds(self, ids) -> np.ndarray:
        """Current speed of ``ids``. [m/s]"""
        return self._bulk[0](ids)

    def positions(self, ids, rows=None) -> np.ndarray:
        """Lane position of ``ids`` (of ``ids[rows]`` with ``rows``, an int64 array). [m]"""
        if rows is not None:
            ids = [ids[i] for i in rows.tolist()]
        return self._bulk[2](ids)

    def bind_lanes(self, code_of: dict) -> None:
        """The lane codes :meth:`lane_codes_at` returns: ``code_of`` maps lane id -> code
        (0, 1, ...; the listener's lane index)."""
        self._code_of = code_of
        mod = direct(self.conn)
        if mod is not None:
            names = [""] * (max(code_of.values(), default=-1) + 1)  # "" binds no code
            for name, code in code_of.items():
                names[code] = name
            mod.bind_lanes(names)

    def lane_codes_at(self, ids, rows=None) -> tuple[np.ndarray, np.ndarray]:
        """The lane code (:meth:`bind_lanes`; −1: a lane not among them) and lane position
        of ``ids``: (int64 array, float array [m]); no lane id strings. ``rows`` (int64
        array): read only ``ids[rows]`` (gathered in C++ where :func:`direct` binds)."""
        mod = direct(self.conn)
        if mod is not None:
            n = len(ids) if rows is None else len(rows)
            codes, pos = np.empty(n, dtype=np.int64), np.empty(n)
            if rows is None:
                mod.read_lanes(ids, codes, pos)
            else:
                mod.read_lanes(ids, codes, pos, rows)
            return codes, pos
        if rows is not None:
            ids = [ids[i] for i in rows.tolist()]
        lane_ids, pos = self.places(ids)
        return np.fromiter(map(self._code_of.get, lane_ids, repeat(-1)), np.int64, len(ids)), pos

    def lane_indices_at(self, ids, rows) -> np.ndarray:
        """The index of each vehicle's lane on its edge (``vehicle.getLaneIndex``) of
        ``ids[rows]`` (``rows``: an int64 array; gathered in C++ where :func:`direct`
        binds): an int64 array, no lane id strings (cheaper than :meth:`lane_codes_at`)."""
        mod = direct(self.conn)
        if mod is not None:
            out = np.empty(len(rows), dtype=np.int64)
            mod.read_lane_indices(ids, out, rows)
            return out
        get = self._lane_index
        return np.array([get(ids[i]) for i in rows.tolist()], dtype=np.int64)

    def vtype_accels(self, type_ids) -> np.ndarray:
        """SUMO's ``accel`` of each vType (the most its car-following model may gain in
        speed per second). [m/s²]"""
        get = self.conn.api.vehicletype.getAccel
        return np.array([float(get(t)) for t in type_ids])

    def places(self, ids) -> tuple[list, np.ndarray]:
        """Lane id and lane position of ``ids`` (direct getters, with either backend). [m]"""
        return list(map(self._lane_id, ids)), self.positions(ids)

    def read(self, ids, pos: bool = True, lanes: bool = True) -> VehicleState:
        """Speed, acceleration, lane and lane position (and angle, slope) of ``ids``.

        ``pos=False`` skips the lane position (``pos_m`` is then None), ``lanes=False``
        the lane (``lane_ids`` is then None; with getters only).
        """
        n = len(ids)
        if self.mode == "getters":
            gs, ga, gp, gang, gsl = self._bulk
            speed = gs(ids)
            accel = ga(ids) if self.accel else None
            lanes = list(map(self._lane_id, ids)) if lanes else None
            pos = gp(ids) if pos else None
            angle = gang(ids) if self.angle else None
            slope = gsl(ids) if self.slope else None
            return VehicleState(speed, accel, lanes, pos, angle, slope)
        res = self.conn.api.vehicle.getAllSubscriptionResults()
        rows = [res[i] for i in ids]
        c = _api(self.conn.backend).constants
        speed = np.fromiter((r[c.VAR_SPEED] for r in rows), float, n)
        accel = (np.fromiter((r[c.VAR_ACCELERATION] for r in rows), float, n)
                 if self.accel else None)
        lanes = [r[c.VAR_LANE_ID] for r in rows]
        pos = np.fromiter((r[c.VAR_LANEPOSITION] for r in rows), float, n)
        angle = np.fromiter((r[c.VAR_ANGLE] for r in rows), float, n) if self.angle else None
        slope = np.fromiter((r[c.VAR_SLOPE] for r in rows), float, n) if self.slope else None
        return VehicleState(speed, accel, lanes, pos, angle, slope)


def read_vtype(conn: Connection, type_id: str, param_keys) -> tuple[dict, dict]:
    """A vType as SUMO loaded it: (attributes, params) in SUMO's names.

    Attributes read: ``emissionClass``, ``vClass``, ``mass``. Params: the values of
    ``param_keys`` that are set (SUMO returns "" for an unset key).
    """
    t = conn.api.vehicletype
    attrs = {"emissionClass": t.getEmissionClass(type_id), "vClass": t.getVehicleClass(type_id),
             "mass": repr(t.getMass(type_id))}
    params = {}
    for key in param_keys:
        val = t.getParameter(type_id, key)
        if val != "":
            params[key] = val
    return attrs, params


def vtype_limits(conn: Connection, type_id: str) -> tuple[float, float, float]:
    """What :class:`roadload.sim.limits.DrivetrainLimiter` needs of a vType, as SUMO
    loaded it: ``accel`` [m/s²], ``length`` [m] and the ``maximumPower`` param [W]
    (inf where it is not set)."""
    t = conn.api.vehicletype
    raw = t.getParameter(type_id, "maximumPower")
    try:
        power = float(raw) if raw != "" else math.inf
    except ValueError:
        raise UserError(f"vType '{type_id}': parameter 'maximumPower' is not a number: "
                        f"'{raw}'") from None
    if not power > 0:
        raise UserError(f"vType '{type_id}': parameter 'maximumPower' must be > 0 W, got {raw}")
    return float(t.getAccel(type_id)), float(t.getLength(type_id)), power


def lane_successors(conn: Connection, lane_id: str) -> list:
    """The lanes a vehicle can be on next after the end of ``lane_id``: each link's
    internal (via) lane and the lane it leads to (``lane.getLinks``)."""
    out = []
    for link in conn.api.lane.getLinks(lane_id):
        out.append(link[0])
        if len(link) > 4 and link[4]:
            out.append(link[4])
    return out


def set_accels(conn: Connection, ids, accels_mps2) -> None:
    """``vehicle.setAccel`` for each vehicle: its maximum acceleration [m/s²] from the
    next step on (SUMO gives the vehicle a vType of its own, ``type@vehicle``; its
    car-following model keeps every other decision)."""
    f = conn.api.vehicle.setAccel
    for vid, a in zip(ids, accels_mps2):
        f(vid, a)


def hold_speeds(conn: Connection, ids, speeds_mps) -> None:
    """``vehicle.setSpeed`` for each vehicle [m/s], in the default speed mode (SUMO still
    keeps to the safe speed and the deceleration bounds)."""
    f = conn.api.vehicle.setSpeed
    for vid, v in zip(ids, speeds_mps):
        f(vid, v)


def release_speeds(conn: Connection, ids) -> None:
    """Give the speed back to SUMO's model (``vehicle.setSpeed(id, -1)``)."""
    f = conn.api.vehicle.setSpeed
    for vid in ids:
        f(vid, -1.0)


def vehicle_ids(conn: Connection) -> set:
    """Ids of the vehicles in the network now."""
    return set(conn.api.vehicle.getIDList())


def is_sumo_error(exc: BaseException) -> bool:
    return isinstance(exc, _error_types())


# ------------------------------------------------------------------ sumo-gui (roadload run --gui)
#: sumo-gui's first (only) view.
GUI_VIEW = "View #0"


def set_vehicle_parameter(conn: Connection, ids, key: str, values) -> None:
    """Set the generic parameter ``key`` of vehicles (``vehicle.setParameter``), e.g.
    for sumo-gui's colouring "by param (numerical)"; values are written with 4
    decimals. A vehicle that left meanwhile is passed over."""
    set_param = conn.api.vehicle.setParameter
    for vid, value in zip(ids, values):
        try:
            set_param(vid, key, f"{value:.4f}")
        except _error_types():
            pass


def vehicle_xy(conn: Connection, ids) -> np.ndarray:
    """(n, 2) positions of vehicles in the network's coordinates. [m]"""
    get = conn.api.vehicle.getPosition
    return np.array([get(v) for v in ids], dtype=float).reshape(-1, 2)


def gui_boundary(conn: Connection) -> tuple:
    """The network area sumo-gui's view shows: (xmin, ymin, xmax, ymax). [m]"""
    (x0, y0), (x1, y1) = conn.api.gui.getBoundary(GUI_VIEW)
    return float(x0), float(y0), float(x1), float(y1)


#: The last chunk of a complete PNG file (its IEND chunk with its CRC).
_PNG_END = b"IEND\xaeB`\x82"


def _png_drawn(path: Path) -> bool | None:
    """Whether ``path`` is a complete PNG of a laid-out view (both sides above 16 px);
    None while it is not there or not complete."""
    try:
        with open(path, "rb") as f:
            head = f.read(24)
            f.seek(-len(_PNG_END), os.SEEK_END)
            if f.read() != _PNG_END:
                return None
    except OSError:  # not there yet, or shorter than the chunk
        return None
    width, height = int.from_bytes(head[16:20], "big"), int.from_bytes(head[20:24], "big")
    return width > 16 and height > 16


def show_in_gui(sumo_args: list[str], *, until_png=None, timeout_s: float = 600.0):
    """Open a sumo-gui of its own with ``sumo_args`` (no simulation through this
    process; e.g. a network with ``--edgedata-files`` to colour by) and wait for it to
    end (the user closes the window, or ``--quit-on-end``); its exit code.

    ``until_png``: the PNG files of the snapshots its settings file asks for, in the
    order of their times; sumo-gui is closed (SIGTERM) at the first that is complete
    and shows a laid-out view, within ``timeout_s``, and that file is returned. (Not
    ``--quit-on-end``: sumo-gui 1.28 under Xvfb crashed in its simulation thread while
    quitting, after the snapshot was written, in 5 of 30 runs on a loaded host.)"""
    proj_data_env()
    pngs = [Path(p) for p in until_png or ()]
    for png in pngs:
        png.unlink(missing_ok=True)  # (an old one would close it at once)
    with tempfile.TemporaryFile("w+") as err:  # (a file: no pipe to fill while polling)
        proc = subprocess.Popen([binary("sumo-gui")] + list(sumo_args),
                                stdout=subprocess.DEVNULL, stderr=err, text=True)
        try:
            if pngs:
                shot = _close_at_png(proc, pngs, timeout_s)
                if shot is not None:
                    return shot
            proc.wait()
        except KeyboardInterrupt:
            proc.terminate()
            proc.wait()
            return proc.returncode
        err.seek(0)
        _raise_for_gui(proc.returncode, err.read())
    if pngs:
        raise UserError(f"sumo-gui ended without saving a snapshot of its view ({pngs[0]}, ...)")
    return proc.returncode


def _close_at_png(proc, pngs: list, timeout_s: float):
    """Wait for the first of ``pngs`` that shows a laid-out view, then close sumo-gui
    and return it; None where sumo-gui ended first."""
    deadline = time.monotonic() + timeout_s
    left = list(pngs)
    while proc.poll() is None:
        while left and (drawn := _png_drawn(left[0])) is not None:
            shot = left.pop(0)
            if drawn:
                proc.terminate()
                proc.wait()
                return shot
        if not left or time.monotonic() > deadline:
            proc.kill()
            proc.wait()
            raise UserError(f"sumo-gui did not save a snapshot of its view ({pngs[0]}, ...) "
                            + ("in a laid-out window" if not left else
                               f"within {timeout_s:.0f} s"))
        time.sleep(0.05)
    return None


def _raise_for_gui(returncode: int, err: str | None) -> None:
    if returncode:
        lines = [ln for ln in (err or "").splitlines()
                 if ln.strip() and not ln.startswith("Fontconfig")]
        errors = [ln for ln in lines if ln.startswith("Error")] or lines[-1:]
        raise UserError(f"sumo-gui failed (exit code {returncode})"
                        + (f": {errors[0]}" if errors else ""))
