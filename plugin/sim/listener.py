"""The step listener: road load and energy of every vehicle, every SUMO step.

:class:`RoadLoadListener` has the semantics of ``libsumo.StepListener``: SUMO (or the
runner) calls :meth:`RoadLoadListener.step` after each simulation step, and it returns
True to stay attached. It does not import libsumo or traci: the connection
(:class:`roadload.sim.adapter.Connection`, over libsumo or traci) is passed in, and
:func:`roadload.sim.adapter.attach_listener` registers it with either backend.

Per step, for all vehicles at once:

1. the step's events: arrivals close their slots (the totals are kept), teleports
   start and end, departures open slots;
2. one batched read of the speeds (plus the heading when there is wind, SUMO's slope
   when asked for, SUMO's acceleration with ``accel_source="sumo"``; by default the
   acceleration is the change of speed over the step, which is what SUMO reports); the
   lanes and lane positions are tracked and read only where they may have changed
   (``lane_reads``), by the rules of :mod:`roadload.sim.loops`;
3. the step's physics and accounting for all vehicles, by the stepper chosen at
   construction: :class:`CompiledStepper` (default), one compiled pass over the
   vehicles (:func:`roadload.physics.kernel.step_account`, compiled ahead of time at
   installation or by numba at run time, :func:`roadload.sim.loops.load`): the lane-index
   lookup for grade and vertical curvature, the functions of :mod:`roadload.physics.core` (road
   load, wheel loads, traction, power) and the accounting of
   :mod:`roadload.physics.accounting` (per vehicle, per edge, state of charge); or
   :class:`NumpyStepper` (``fused=False``, or no compiled loops), the same functions on
   arrays (:meth:`roadload.sim.book.EnergyBook.account`, the FCD path's code) and the
   loops of :mod:`roadload.sim.loops` uncompiled. The tests hold the two equal.

Which steps count (the same rules as SUMO's battery device, MODEL-NOTES "SUMO facts"):

- a vehicle's insertion step is not charged: it appears with its departure speed;
- the step in which it arrives is not seen (it has left the network when the step
  ends), just as SUMO's ``--battery-output`` has no row for it;
- while teleporting the vehicle is not driving: the jump is not counted in its distance
  or energy; the teleport is counted. The step in which the teleport ends is charged as
  SUMO's battery device charges it: at rest, without acceleration, where the vehicle is
  put back (:meth:`RoadLoadListener._charge_teleport_end`).
"""

from __future__ import annotations

import logging
from itertools import repeat
from typing import Callable

import numpy as np

from roadload.errors import UserError
from roadload.sim import loops
from roadload.sim.book import EnergyBook, log_depletion

log = logging.getLogger(__name__)

#: How the listener reads the lanes of the vehicles (see :class:`RoadLoadListener`).
LANE_READS = ("on-change", "always")
#: With ``lane_reads="on-change"``, a vehicle's lane is read again once its position is
#: within this distance of the end of the shortest lane of its edge. [m]
LANE_END_MARGIN_M = 0.001
#: ... and every step the position of a rotating 1/LANE_CHECK_EVERY of the others (the check).
LANE_CHECK_EVERY = 64
#: A re-read position on the same lane that differs from the advanced one by more
#: than this ends "on-change". [m]
LANE_POS_TOLERANCE_M = 1e-6


#: Arrivals that fill at most this many holes of the compute set move its rows element
#: by element (no index arrays made; more are moved in one compiled pass).
SCALAR_MOVES = 2


class _ComputeSet:
    """The vehicles computed every step, packed densely (order changes by swap-remove).

    Holds each vehicle's slot in the accounting tables, its vType index, its last
    speed, its trace flag and (``lane_reads="on-change"``) its lane code, advanced lane
    position and re-read position, so that a step needs no gather: the arrays are
    contiguous views ``[:n]``. A departure appends; arrivals move vehicles from the end
    into the holes, all columns at once. (The accounting slots stay stable.)
    """

    COLUMNS = (("slot", np.int64), ("vtype", np.int64), ("last_speed", float),
               ("traced", bool),
               ("lane_code", np.int64),  # lanes="on-change": the lane code kept between reads
               ("lane_pos", float),      # ... and the lane position, advanced by v·Δt
               ("lane_end", float))      # ... the position from which the lane is read again

    def __init__(self, capacity: int = 256):
        self.n = 0
        self.ids: list[str] = []
        self.pos: dict[str, int] = {}
        self.capacity = 0
        self.cols: dict[str, np.ndarray] = {}
        self.moved = 0  # vehicles moved into holes since the last sort()
        self.kernels = None  # roadload.sim.loops.load(), with the compiled loops
        self._grow(max(int(capacity), 1))

    def _grow(self, cap: int) -> None:
        for name, dtype in self.COLUMNS:
            old = self.cols.get(name)
            new = np.zeros(cap, dtype=dtype)
            if old is not None:
                new[:self.n] = old[:self.n]
            self.cols[name] = new
        self.capacity = cap
        self._arrays = list(self.cols.values())

    def add(self, ids, slots, vtype, speed, traced, lane_code=-1, lane_pos=np.nan,
            lane_end=-np.inf) -> None:
        k = len(ids)
        if not k:
            return
        sl = slice(self.reserve(k), self.n + k)
        c = self.cols
        c["slot"][sl] = slots
        c["vtype"][sl] = vtype
        c["last_speed"][sl] = speed
        c["traced"][sl] = traced
        c["lane_code"][sl] = lane_code
        c["lane_pos"][sl] = lane_pos
        c["lane_end"][sl] = lane_end
        self.extend(ids)

    def reserve(self, k: int) -> int:
        """Room for ``k`` more vehicles; returns the row of the first (their columns are
        filled by the caller, then :meth:`extend` adds their ids)."""
        while self.n + k > self.capacity:
            self._grow(self.capacity * 2)
        return self.n

    def extend(self, ids) -> None:
        """Append ``ids`` whose columns are filled at rows ``n``, ``n + 1``, ..."""
        n = self.n
        for j, vid in enumerate(ids):
            self.pos[vid] = n + j
        self.ids.extend(ids)
        self.n = n + len(ids)

    def remove(self, ids) -> None:
        gone = [i for i in map(self.pos.pop, ids, repeat(None)) if i is not None]
        if not gone:
            return
        n = self.n
        keep = n - len(gone)
        # holes below the new end are filled from the survivors above it
        holes = sorted(i for i in gone if i < keep)
        if holes:
            tail = gone if len(gone) < 8 else set(gone)
            src = [j for j in range(keep, n) if j not in tail]
            if len(holes) <= SCALAR_MOVES:  # (no arrays made right after SUMO's step)
                for a in self._arrays:
                    for h, j in zip(holes, src):
                        a[h] = a[j]
            else:
                h, j_ = np.array(holes, dtype=np.int64), np.array(src, dtype=np.int64)
                if self.kernels is not None:
                    self.kernels.move_rows(h, j_, *self._arrays)
                else:
                    for a in self._arrays:
                        a[h] = a[j_]
            ids = self.ids
            for h, j in zip(holes, src):
                vid = ids[j]
                ids[h] = vid
                self.pos[vid] = h
            self.moved += len(holes)
        del self.ids[keep:]
        self.n = keep

    def sort(self) -> None:
        """Put the vehicles in the order of their ids.

        That is the order of SUMO's vehicle dictionary (a ``std::map`` by id, which each
        getter searches): reading the speeds in it costs measurably less than in the
        order that swap-removes leave behind (grid, 1,265 vehicles, right after SUMO's
        step: 0.29 ms sorted, 0.31 ms in departure order, 0.37 ms shuffled).
        """
        n = self.n
        order = sorted(range(n), key=self.ids.__getitem__)
        perm = np.array(order, dtype=np.int64)
        for a in self._arrays:
            a[:n] = a[perm]
        self.ids = [self.ids[i] for i in order]
        self.pos = {vid: k for k, vid in enumerate(self.ids)}
        self.moved = 0

    def col(self, name: str) -> np.ndarray:
        return self.cols[name][:self.n]


class NumpyStepper:
    """The listener's per-step work with NumPy array operations: the book's
    :meth:`~roadload.sim.book.EnergyBook.account`, the lane-position rules of
    ``lane_reads="on-change"`` (the loops of :mod:`roadload.sim.loops`, uncompiled:
    :data:`roadload.sim.loops.PLAIN`), departures through
    :meth:`~roadload.sim.book.EnergyBook.depart` and the listener's join. Used where
    the compiled loops are not available (or with ``fused=False``); it gives the same
    results as :class:`CompiledStepper`, more slowly."""

    compiled = False

    def __init__(self, lis: "RoadLoadListener"):
        self.lis = lis
        self.loops = loops.PLAIN  # the lane tracking's loops (compiled: CompiledStepper)

    def seen_at(self, slots, lane_code, pos_m) -> None:
        """:meth:`roadload.sim.book.EnergyBook.seen_at` (batched into the next step's lookup)."""
        EnergyBook.seen_at(self.lis, slots, lane_code, pos_m)

    def depart(self, ids, time_s: float, both) -> None:
        """Open slots for the departed vehicles and join them to the compute set;
        ``both`` (inserted and gone in one step) are closed at once."""
        lis = self.lis
        info = lis.reader.depart_info(ids)
        lis.depart(ids, info.type_ids, info.route_keys, time_s)
        if both:
            lis._close(both, time_s, "arrived")
        lis._join(ids, info.speeds)

    def account(self, time_s: float, st, code, pos_m, lane_ids, traced) -> None:
        """Book the step of the compute set's vehicles (``st``: the state read)."""
        lis = self.lis
        cs = lis._cs
        last = cs.col("last_speed")
        accel = ((st.speed_mps - last) / lis.dt_s if st.accel_mps2 is None
                 else st.accel_mps2)
        last[:] = st.speed_mps
        lis.account(time_s, cs.col("slot"), lis._type_arrays.take(cs.col("vtype")),
                    st.speed_mps, accel,
                    code, pos_m, angle_deg=st.angle_deg, slope_deg=st.slope_deg,
                    trace_mask=traced, ids=cs.ids, lane_ids=lane_ids,
                    flat_road=not lis._need_pos)

    def advance(self, pos, speed, code, end, first, traced):
        """:func:`roadload.sim.loops.advance_positions` on the compute set's columns.
        Returns (vehicles whose lane and position are read again, vehicles whose
        position is checked, vehicles whose lane alone is read)."""
        lis = self.lis
        n = len(pos)
        out, out_ahead = np.empty(n, dtype=np.int64), np.empty(n, dtype=np.int64)
        out_check = lis._scratch(n)[1]  # (consumed before the step's accounting uses it)
        k, k_check, n_moved, k_ahead = self.loops.advance_positions(
            pos, speed, lis.dt_s, code, end, lis._next_lane, lis._lane_length,
            lis._lane_end, lis._ahead, lis._cs.col("vtype"), lis._accels(), first,
            LANE_CHECK_EVERY,
            traced if traced is not None else lis._no_bool, traced is not None, out,
            out_check, out_ahead)
        lis.lane_predictions += n_moved
        return out[:k], out_check[:k_check], out_ahead[:k_ahead]

    def strays(self, checked, at, pos):
        """Of the vehicles ``checked``, those read at ``at`` off their advanced ``pos``
        (:func:`roadload.sim.loops.strays`)."""
        off = np.empty(checked.size, dtype=np.int64)
        return off[:self.loops.strays(checked, at, pos, LANE_POS_TOLERANCE_M, off)]

    def store_rereads(self, idx, code, pos, end, read_code, read_pos) -> bool:
        """Store the lanes and positions re-read for the vehicles ``idx`` if they moved
        as SUMO's update allows, else store nothing and return False
        (:func:`roadload.sim.loops.check_rereads`)."""
        lis = self.lis
        return self.loops.check_rereads(idx, code, pos, end, read_code, read_pos,
                                        lis._code_edge, lis._lane_end, LANE_END_MARGIN_M,
                                        LANE_POS_TOLERANCE_M)


class CompiledStepper(NumpyStepper):
    """The listener's per-step work in the compiled loops (the default,
    :func:`roadload.sim.loops.load`): the book's
    :meth:`~roadload.sim.book.EnergyBook.account_compiled`, the lane tracking of
    :class:`NumpyStepper` compiled (:func:`~roadload.sim.loops.advance_positions`,
    :func:`~roadload.sim.loops.strays`, :func:`~roadload.sim.loops.check_rereads`) and the
    departures in one pass (:func:`~roadload.sim.loops.open_join`). Raises ImportError
    where neither the ahead-of-time module nor numba is available."""

    compiled = True

    def __init__(self, lis: "RoadLoadListener"):
        super().__init__(lis)
        lis._load_kernels()  # ImportError without the ahead-of-time module and numba
        self.k = self.loops = lis._kernels
        lis._cs.kernels = self.k  # the compute set's holes filled in one pass
        self._slot_buf = self._tix_buf = np.zeros(0, np.int64)  # depart_compiled's

    def seen_at(self, slots, lane_code, pos_m) -> None:
        lis = self.lis
        if lis.exact_climb and len(slots):
            # the compiled loops look the elevation up at once (no batching needed)
            z = np.empty(len(slots))
            self.k.elevations(np.asarray(lane_code, dtype=np.int64),
                              np.asarray(pos_m, dtype=float), lis._lane_rows,
                              lis._piece_rows, z)
            lis._set_places(np.asarray(slots, dtype=np.int64), lane_code, pos_m, z)

    def depart(self, ids, time_s: float, both) -> None:
        if both or not self.lis._joins_read_places():
            super().depart(ids, time_s, both)
        else:
            self.depart_compiled(ids, time_s)

    def depart_compiled(self, ids, time_s: float) -> None:
        """:meth:`NumpyStepper.depart` with fewer operations right after SUMO's step: the
        reader writes the departed vehicles' lanes, positions and speeds into the
        compute set's next rows (:meth:`roadload.sim.adapter.StateReader.depart_into`),
        one compiled pass (:func:`roadload.sim.loops.open_join`) opens their slots
        and completes the rows. For vehicles that stay in the network (none inserted and
        gone in one step) whose places are read."""
        lis = self.lis
        cs = lis._cs
        n0 = cs.reserve(len(ids))
        c = cs.cols
        types, routes = lis.reader.depart_into(ids, c["lane_code"], c["lane_pos"],
                                               c["last_speed"], n0)
        admitted = lis._admit(ids, types, routes, time_s)
        if admitted is None:
            return
        keep, slots, tix = admitted
        k = len(keep)
        if k < len(ids):  # vehicles of vTypes not computed: their rows closed up
            ids = [ids[j] for j in keep]
            rows = np.add(keep, n0)
            for name in ("lane_code", "lane_pos", "last_speed"):
                c[name][n0:n0 + k] = c[name][rows]
        # the slots and vTypes into reused buffers, element by element (as the arrivals
        # move rows: no new array right after SUMO's step)
        if self._slot_buf.size < k:
            self._slot_buf, self._tix_buf = np.empty(2 * k, np.int64), np.empty(2 * k, np.int64)
        sb, tb = self._slot_buf, self._tix_buf
        for j in range(k):
            sb[j] = slots[j]
            tb[j] = tix[j]
        t, types = lis.table, lis._type_arrays
        self.k.open_join(
            k, sb, tb, n0, t.floats, t.ints, t.active, t.depleted, t.FRESH_FLOATS,
            t.FRESH_INTS, types.battery_capacity_wh, types.initial_charge_wh, lis.slot_types,
            c["slot"], c["vtype"], c["traced"], c["lane_code"], c["lane_pos"], c["lane_end"],
            lis._lane_end, lis.exact_climb and lis._need_pos, lis._lane_rows, lis._piece_rows)
        if lis.trace_ids:
            c["traced"][n0:n0 + k] = [v in lis.trace_ids for v in ids]
        cs.extend(ids)

    def account(self, time_s: float, st, code, pos_m, lane_ids, traced) -> None:
        lis = self.lis
        c = lis._cs.cols  # (whole columns: the compiled loop reads the first n entries)
        lis.account_compiled(
            time_s, c["slot"], c["vtype"], st.speed_mps, st.accel_mps2, code,
            pos_m, last_speed=c["last_speed"], angle_deg=st.angle_deg,
            slope_deg=st.slope_deg, ids=lis._cs.ids, lane_ids=lane_ids, n=lis._cs.n,
            trace_idx=None if traced is None else np.flatnonzero(traced),
            flat_road=not lis._need_pos)


class RoadLoadListener(EnergyBook):
    """Road load and energy of every vehicle in a running SUMO simulation.

    Parameters
    ----------
    conn : roadload.sim.adapter.Connection
        The simulation (libsumo or traci).
    lanes, vtype_params, settings, wind_speed_mps, wind_from_deg, grade_source,
    rolling_factor, trace, capacity
        As for :class:`EnergyBook`.
    accel_source : {"speed", "sumo"}
        The step's acceleration as (v − v_previous)/Δt from the speeds read (default;
        one getter fewer per vehicle) or read with ``vehicle.getAcceleration``. SUMO
        sets its acceleration to exactly that difference (``MSVehicle::updateState``;
        checked on FCD: equal to 3e-15 m/s²), so the two give the same energy.
    hooks : iterable of callable
        ``hook(listener, time_s)`` called at the end of every step (e.g. rerouting
        on the measured edge energies).
    lane_reads : {"on-change", "always"}
        ``"always"`` reads every vehicle's lane and lane position every step.
        ``"on-change"`` (default) reads only the speed of every vehicle: SUMO's default
        (Euler) update advances a vehicle's lane position by exactly v·Δt (measured:
        bit-equal over 350,000 vehicle-steps, lane changes included), and a vehicle
        can only be on a new lane of its route after its position has passed the end
        of its lane. So the lane and position are read only for the vehicles whose
        advanced position has come within :data:`LANE_END_MARGIN_M` of the end of the
        shortest lane of their edge and for traced vehicles; a vehicle that passes the
        end of a lane with a single successor (every junction lane) is moved on to it
        at ``pos − length`` as SUMO does, without a read; and the position of a
        rotating 1/64 of the others is read each step (the check; their lane too if the
        position is off). A sideways lane change is not seen until then: the vehicle
        keeps the lane code of its edge's neighbouring lane, which has the same
        elevation profile and the same edge (netconvert offsets the lanes of an edge
        sideways with the edge's z). Whenever a re-read position on an
        unchanged lane differs from the advanced one (``--step-method.ballistic``, a
        hook that moves vehicles) the listener logs a warning and reads everything
        from then on. Over traci (subscriptions) or with the ballistic update it is
        ``"always"``.
    fused : bool
        Do each step's physics and accounting in the compiled loops of
        :func:`roadload.sim.loops.load` (default, :class:`CompiledStepper`), or with NumPy
        array operations (:class:`NumpyStepper`; what :mod:`roadload.sim.fcd` uses; the
        tests hold the two equal). Both give the same reports; the compiled loops take
        a fraction of the time per step. Without the compiled loops (neither the
        ahead-of-time module nor numba) the NumPy step runs.

    Attributes
    ----------
    stepper : NumpyStepper or CompiledStepper
        The per-step work, chosen at construction.
    """

    def __init__(self, conn, lanes, vtype_params: Callable, *, hooks=(),
                 accel_source: str = "speed", lane_reads: str = "on-change",
                 fused: bool = True, read_mode: str | None = None, **kw):
        from roadload.sim.adapter import StateReader  # the adapter owns every SUMO call

        super().__init__(lanes, vtype_params, conn.step_length_s(), **kw)
        if accel_source not in ("speed", "sumo"):
            raise UserError(f"unknown acceleration source '{accel_source}' (speed, sumo)")
        self.conn = conn
        self.accel_source = accel_source
        self.reader = StateReader(conn, angle=self.windy, slope=self.sumo_slope,
                                  accel=accel_source == "sumo", mode=read_mode)
        self.reader.bind_lanes(self._code_of)
        self.hooks = list(hooks)
        self._cs = _ComputeSet(kw.get("capacity", 256))
        self.time_s = float(conn.time_s()) - self.dt_s
        # on a network without elevation the lane position only serves traces and the
        # place of a depletion: it is then read only for those vehicles
        self._need_pos = bool(getattr(lanes, "has_elevation", True))
        if lane_reads not in LANE_READS:
            raise UserError(f"unknown lane_reads '{lane_reads}' ({', '.join(LANE_READS)})")
        if lane_reads == "on-change" and self.reader.mode != "getters":
            lane_reads = "always"  # one subscription message brings everything anyway
        if lane_reads == "on-change" and conn.ballistic() is not False:
            log.info("ballistic (or unknown) position update: reading every lane every step")
            lane_reads = "always"
        self.lane_reads = lane_reads
        self.lane_rereads = 0  # vehicle reads of lane and position with "on-change"
        self.lane_predictions = 0  # ... and vehicles moved on to a junction lane's successor
        self.lane_checks = 0  # ... and positions read to check the advanced ones
        self.lane_ahead_reads = 0  # ... and lanes read ahead of a multi-lane edge's end
        #: hooks that read :meth:`step_state` set this (the step leaves its state in the
        #: compute set)
        self.keep_step_state = False
        # the lane is read again from this position on: the shortest lane of its edge
        # (lanes of one edge may differ in length), less a margin; an unknown lane
        # (code −1, the last entry) every step
        length = np.asarray(lanes.lane_length_m, dtype=float)
        edge = np.asarray(lanes.lane_edge_code, dtype=np.int64)
        shortest = np.full(len(self.edge_ids), np.inf)
        np.minimum.at(shortest, edge, length)
        self._lane_end = np.append(shortest[edge] - LANE_END_MARGIN_M, -np.inf)
        self._code_edge = np.append(edge, -1)
        self._lane_length = np.ascontiguousarray(length)
        self._next_lane = self._predictable_successors(lanes, edge, length)
        self._ahead = self._multi_lane(edge, self.exact_climb and self._need_pos)
        self._edge_first_code, self._edge_lanes = self._lane_numbering(lanes.lane_ids, edge)
        self._type_accel = np.zeros(0)  # SUMO's accel of each vType index [m/s²]
        self.stepper = NumpyStepper(self)
        if fused:
            try:
                self.stepper = CompiledStepper(self)
            except ImportError as exc:  # no ahead-of-time module, numba missing or broken
                log.warning("the compiled step is not available (%s): running the NumPy "
                            "step, which gives the same results more slowly", exc)

    @property
    def fused(self) -> bool:
        """Whether the step runs in the compiled loops (:class:`CompiledStepper`)."""
        return self.stepper.compiled

    @staticmethod
    def _predictable_successors(lanes, edge, length) -> np.ndarray:
        """Per lane code, the lane a vehicle that passes its end is on without asking
        SUMO (−1: ask). That is the lane's single successor
        (:attr:`roadload.elevation.lane_index.LaneIndex.successor_code`), where every lane of its
        edge has the same length and a single successor on the same edge: a sideways
        lane change that the listener has not seen then changes neither when the vehicle
        leaves the edge nor the edge it enters."""
        succ = np.asarray(getattr(lanes, "successor_code", np.full(len(edge), -1)),
                          dtype=np.int64)
        if succ.size == 0:
            return succ
        n_edges = int(edge.max()) + 1
        succ_edge = np.where(succ >= 0, edge[np.maximum(succ, 0)], -1)
        lo_len, hi_len = np.full(n_edges, np.inf), np.full(n_edges, -np.inf)
        lo_se, hi_se = np.full(n_edges, n_edges), np.full(n_edges, -2)
        np.minimum.at(lo_len, edge, length)
        np.maximum.at(hi_len, edge, length)
        np.minimum.at(lo_se, edge, succ_edge)
        np.maximum.at(hi_se, edge, succ_edge)
        ok = (lo_len == hi_len) & (lo_se == hi_se) & (lo_se >= 0)
        return np.ascontiguousarray(np.where(ok[edge], succ, -1))

    @staticmethod
    def _multi_lane(edge, climb: bool) -> np.ndarray:
        """Per lane code, whether its edge has more than one lane (with ``climb``, the
        exact climb on a network with elevation; else none): there a vehicle's lane is
        read once more the step before it can reach the edge's end
        (:func:`roadload.sim.loops.advance_positions`), so that a lane change it made on
        the edge is seen there, where the lanes' heights are those it changed between
        (:func:`roadload.physics.tables.climb_start`), and it is followed onto the lane
        it really takes next."""
        if not climb or edge.size == 0:
            return np.zeros(len(edge), dtype=bool)
        return np.ascontiguousarray(np.bincount(edge)[edge] > 1)

    def _accels(self) -> np.ndarray:
        """SUMO's ``accel`` of every vType index (:meth:`type_count`), read from SUMO for
        the vTypes that are new. [m/s²]"""
        n = self.type_count()
        if len(self._type_accel) < n:
            ids = {i: t for t, i in self._types.items() if i is not None}
            new = self.reader.vtype_accels([ids[i] for i in range(len(self._type_accel), n)])
            self._type_accel = np.ascontiguousarray(np.append(self._type_accel, new))
        return self._type_accel

    def _close(self, ids, time_s: float, status: str) -> None:
        self._cs.remove(ids)
        super()._close(ids, time_s, status)

    def _joins_read_places(self) -> bool:
        """Whether joining vehicles have their lane and position read (the lanes are
        tracked, or the exact climb needs their first elevation)."""
        return self.lane_reads == "on-change" or (self.exact_climb and self._need_pos)

    def _join(self, ids, speeds) -> None:
        """Vehicles that are computed from the next step on (departed, teleport ended)."""
        slot_of = self._slot_of
        keep = [k for k, v in enumerate(ids) if v in slot_of]
        if not keep:
            return
        if len(keep) < len(ids):
            ids = [ids[k] for k in keep]
            speeds = np.asarray(speeds, float)[keep]
        slots = np.array([slot_of[v] for v in ids], dtype=np.int64)
        traced = (np.array([v in self.trace_ids for v in ids], dtype=bool) if self.trace_ids
                  else False)
        if self._joins_read_places():
            code, pos = self.reader.lane_codes_at(ids)
            self._cs.add(ids, slots, self.slot_types[slots], speeds, traced, code, pos,
                         self._lane_end[code])
            if self._need_pos:  # where the first counted step's climb starts
                self.seen_at(slots, code, pos)
        else:
            self._cs.add(ids, slots, self.slot_types[slots], speeds, traced)

    def seen_at(self, slots, lane_code, pos_m) -> None:
        self.stepper.seen_at(slots, lane_code, pos_m)

    def step(self, t=0) -> bool:
        """Process the step that SUMO has just done. Returns True (stay attached)."""
        # SUMO labels a step's outputs (FCD, battery-output, depart times) with the time
        # at which the step began; getTime() already reports the next step's time.
        ev = self.reader.events()
        now = ev.time_s if ev.time_s is not None else self.conn.time_s()
        time_s = float(now) - self.dt_s
        self.time_s = time_s
        if ev.arrived:
            self._close(ev.arrived, time_s, "arrived")
        if ev.teleport_start:
            tele = [v for v in ev.teleport_start if v in self._slot_of]
            for vid in tele:
                self.table.teleports[self._slot_of[vid]] += 1
            self.lost([self._slot_of[v] for v in tele])
            self._cs.remove(tele)
        if self._cs.n:
            self._compute(time_s)
        if ev.teleport_end:  # back on the road: charged now, computed from the next step on
            back = [v for v in ev.teleport_end if v in self._slot_of and v not in self._cs.pos]
            self._join(back, self._charge_teleport_end(back, time_s))
        if ev.departed:
            slot_of = self._slot_of
            ids = [v for v in ev.departed if v not in slot_of]
            both = []  # inserted and gone in one step
            if ev.arrived:
                arrived = set(ev.arrived)
                both = [v for v in ids if v in arrived]
            self.stepper.depart(ids, time_s, both)
        self.steps += 1
        for hook in self.hooks:
            hook(self, time_s)
        return True

    def _charge_teleport_end(self, ids, time_s: float) -> np.ndarray:
        """Charge the step in which a teleport ends as SUMO's battery device charges it:
        at rest and without acceleration, where the vehicle is put back (SUMO's
        ``--battery-output`` has the auxiliaries alone there with the Energy model, also
        for a vehicle put back at 19.4 m/s; on the city 227 such steps, 6.4 Wh, issue 27);
        the jump itself is neither distance nor energy. (SUMO charges what it charged in
        the vehicle's last step before the teleport: the same with the Energy model, at
        rest; with MMPEVEM the holding loss on the old slope, which this does not repeat:
        docs/plugin.md.) Returns the speeds the vehicles are put back with. [m/s]"""
        if not ids:
            return np.zeros(0)
        st = self.reader.read(ids, pos=True, lanes=True)
        slots = np.array([self._slot_of[v] for v in ids], dtype=np.int64)
        rest = np.zeros(len(ids))
        self.account(time_s, slots, self._type_arrays.take(self.slot_types[slots]), rest,
                     rest, self.lane_codes(st.lane_ids), st.pos_m, angle_deg=st.angle_deg,
                     slope_deg=st.slope_deg, flat_road=not self._need_pos)
        return st.speed_mps

    def _compute(self, time_s: float) -> None:
        cs = self._cs
        if cs.moved > max(64, cs.n // 4):  # arrivals have shuffled the read order
            cs.sort()
        on_change = self.lane_reads == "on-change"
        want_pos = not on_change and (
            self._need_pos or (bool(self.trace_ids) and cs.col("traced").any()))
        st = self._read_state(time_s, lambda: self.reader.read(
            cs.ids, pos=want_pos, lanes=not on_change))
        if st is None:
            return
        traced = cs.col("traced") if self.trace_ids else None
        if on_change:
            code, pos_m, lane_ids = self._advance(st.speed_mps, traced)
        else:
            code, pos_m, lane_ids = self.lane_codes(st.lane_ids), st.pos_m, st.lane_ids
        n_dep = len(self.depletions)
        self.stepper.account(time_s, st, code, pos_m, lane_ids, traced)
        if self.keep_step_state:
            self._keep_step_state(st, code, pos_m, on_change)
        if pos_m is None and len(self.depletions) > n_dep:  # the place of a depletion
            new = self.depletions[n_dep:]
            pos = self.reader.positions([d["vehicle_id"] for d in new])
            for d, p in zip(new, pos.tolist()):
                d["pos_m"] = p
                self.table.depleted_pos_m[self._slot_of[d["vehicle_id"]]] = p
                log_depletion(d)

    def _keep_step_state(self, st, code, pos_m, on_change: bool) -> None:
        """Leave the step's speeds, lanes and positions in the compute set's columns for
        :meth:`step_state` (with ``"on-change"`` the lane columns are already the step's,
        and where the acceleration came from the speeds both steppers have set the speeds
        already)."""
        cs = self._cs
        if st.accel_mps2 is not None:  # SUMO's acceleration: the speeds were not kept
            cs.col("last_speed")[:] = st.speed_mps
        if not on_change:
            cs.col("lane_code")[:] = code
            if pos_m is not None:
                cs.col("lane_pos")[:] = pos_m

    def step_state(self):
        """The vehicles computed from the next step on, after the step just processed
        (for hooks that act on SUMO, :class:`roadload.sim.limits.DrivetrainLimiter`;
        set ``keep_step_state``): (ids, vType index, speed [m/s], lane code (−1:
        unknown), lane position [m] or None when positions are not read). Arrays are
        views, valid until the next step."""
        cs = self._cs
        pos = cs.col("lane_pos") if self.lane_reads == "on-change" or self._need_pos else None
        return cs.ids, cs.col("vtype"), cs.col("last_speed"), cs.col("lane_code"), pos

    def row_of(self, vehicle_id: str) -> int | None:
        """The row of a vehicle in :meth:`step_state` (None: not computed now)."""
        return self._cs.pos.get(vehicle_id)

    def type_count(self) -> int:
        """How many vType indices :meth:`step_state` may hold (a new vType adds one)."""
        return len(self._type_list)

    def type_params(self) -> list:
        """(VehicleParams, vType id) of every vType index of :meth:`step_state`."""
        ids = {i: t for t, i in self._types.items() if i is not None}
        return [(p, ids[i]) for i, p in enumerate(self._type_list)]

    def rolling_factors(self):
        """The road surfaces' factors on the rolling coefficient per edge code, or None."""
        return self._roll_factor

    def _read_state(self, time_s: float, read):
        """``read()`` (the compute set's state); where a vehicle was removed between steps
        (e.g. over traci) it is closed as removed and the others are read again. None
        when no vehicle is left."""
        try:
            return read()
        except Exception as exc:
            from roadload.sim.adapter import is_sumo_error, vehicle_ids

            if not is_sumo_error(exc):
                raise
            cs = self._cs
            present = vehicle_ids(self.conn)
            gone = [v for v in cs.ids if v not in present]
            if not gone:
                raise
            self._close(gone, time_s, "removed")
            return read() if cs.n else None

    def _read_lanes_always(self) -> list:
        """From now on every vehicle's lane and position is read every step (``"always"``):
        a re-read position was not where v·Δt put it. Reads them now; returns the lane ids."""
        log.warning("lane positions do not advance by v·Δt (ballistic update, or vehicles "
                    "moved by a hook?): reading every vehicle's lane and position from "
                    "t = %.1f s on", self.time_s)
        self.lane_reads = "always"
        cs = self._cs
        read_ids, read_pos = self.reader.places(cs.ids)
        read_code = self.lane_codes(read_ids)
        cs.col("lane_code")[:] = read_code
        cs.col("lane_pos")[:] = read_pos
        cs.col("lane_end")[:] = self._lane_end[read_code]
        return read_ids

    def _advance(self, speed, traced):
        """Lane codes and positions after the step, reading only where they may have
        changed (``lane_reads="on-change"``). Returns (codes, positions, lane ids or
        None); the lane ids are filled for traced vehicles only."""
        cs = self._cs
        n = cs.n
        code = cs.col("lane_code")
        pos = cs.col("lane_pos")
        end = cs.col("lane_end")
        first = (-self.steps) % LANE_CHECK_EVERY
        idx, checked, ahead = self.stepper.advance(pos, speed, code, end, first, traced)
        want_ids = traced is not None and traced.any()  # the trace rows' lane ids
        read_code = None
        if checked.size:
            # the check: a vehicle short of its lane's end is where v·Δt put it; one
            # that is not has its lane read too (and the rule below ends "on-change").
            # Read in one call with the vehicles read again (idx, first), unless the
            # trace wants their lane ids
            both = idx.size > 0 and not want_ids
            rows = np.concatenate((idx, checked)) if both else checked
            r_code, r_pos = self._read_rows(rows, self.reader.lane_codes_at)
            k = idx.size if both else 0
            self.lane_checks += checked.size
            off = self.stepper.strays(checked, r_pos[k:], pos)
            if off.size:
                idx = np.union1d(idx, off)
            elif both:
                read_code, read_pos = r_code[:k], r_pos[:k]
        lane_ids = None
        if idx.size:
            ids = cs.ids
            if want_ids:
                read_ids, read_pos = self.reader.places([ids[i] for i in idx.tolist()])
                read_code = self.lane_codes(read_ids)
            elif read_code is None:
                read_code, read_pos = self._read_rows(idx, self.reader.lane_codes_at)
            self.lane_rereads += idx.size
            if not self.stepper.store_rereads(idx, code, pos, end, read_code, read_pos):
                idx = np.arange(n)
                read_ids = self._read_lanes_always()
            if traced is not None and traced.any():
                lane_ids = [""] * n
                where = dict(zip(idx.tolist(), read_ids))
                for i in np.flatnonzero(traced).tolist():
                    lane_ids[i] = where[i]
        if ahead.size and self.lane_reads == "on-change":
            # the lane alone: the vehicle has not left its edge (the position is the
            # advanced one), so its lane index there gives the lane code
            self.lane_ahead_reads += ahead.size
            if self._edge_first_code is not None:
                index = self._read_rows(ahead, self.reader.lane_indices_at)
                a_code = self._lane_on_edge(code[ahead], index)
            else:
                a_code = self._read_rows(ahead, self.reader.lane_codes_at)[0]
            if not self.stepper.store_rereads(ahead, code, pos, end, a_code, pos[ahead]):
                self._read_lanes_always()
        return code, pos, lane_ids

    @staticmethod
    def _lane_numbering(lane_ids, edge):
        """Per lane code (with a last entry for code −1): the code of lane 0 of its edge
        and its edge's number of lanes, where every edge's lanes ``EDGE_0``, ``EDGE_1``,
        ... have consecutive codes (sumolib's order, :func:`roadload.io.net.read_net`);
        (None, None) otherwise."""
        n = len(lane_ids)
        if n == 0:
            return None, None
        try:
            index = np.array([int(lane.rsplit("_", 1)[1]) for lane in lane_ids])
        except (IndexError, ValueError):
            return None, None
        first = np.arange(n) - index
        count = np.bincount(edge)[edge]
        if (first < 0).any() or (edge[np.maximum(first, 0)] != edge).any() or (
                index >= count).any():
            return None, None
        return np.append(first, 0), np.append(count, 0)

    def _lane_on_edge(self, code, index) -> np.ndarray:
        """The lane codes of lane ``index`` on the edge of each lane ``code`` (−1 where
        the edge has no such lane): the lanes of an edge have consecutive codes in
        index order (checked at construction, else every lane is read)."""
        first = self._edge_first_code[code]
        ok = (index >= 0) & (index < self._edge_lanes[code])
        return np.where(ok, first + index, -1)

    def _read_rows(self, rows, read):
        """``read(ids, rows)`` (the reader's :meth:`~roadload.sim.adapter.StateReader.positions`
        or :meth:`~roadload.sim.adapter.StateReader.lane_codes_at`) of the compute set's
        ``rows``: all the ids are passed (the reader gathers them only where it has to)."""
        return read(self._cs.ids, np.ascontiguousarray(rows, dtype=np.int64))
