"""The energy book: per-vehicle and per-edge energy of vehicles in slots, one step at a
time (pure: no simulator).

:class:`EnergyBook` holds the vTypes, the slots of the vehicles (:mod:`roadload.physics.accounting`),
the per-edge totals, the depletion records and the traces. The step listener
(:class:`roadload.sim.listener.RoadLoadListener`) feeds it from SUMO, :mod:`roadload.sim.fcd`
from an FCD file, with the same rules. A step is booked either with the NumPy
functions (:meth:`EnergyBook.account`) or in one compiled pass
(:meth:`EnergyBook.account_compiled`, :func:`roadload.physics.kernel.step_account`); both
evaluate the per-vehicle formulas of :mod:`roadload.physics.core`.
"""

from __future__ import annotations

import logging
from itertools import repeat
from typing import Callable, NamedTuple

import numpy as np

from roadload.physics.accounting import EdgeCodes, EdgeTable, FinishedStore, SlotTable, accounting_edges
from roadload.physics.battery import BatteryPower, state_of_charge
from roadload.physics.constants import DEFAULT_SETTINGS, ModelSettings
from roadload.errors import UserError
from roadload.physics.drivetrain import map_rows
from roadload.physics import tables
from roadload.physics.step import (drivetrain_step, evaluate_step, step_kinematics,
                                   sumo_wheel_split)
from roadload.physics.forces import wind_components
from roadload.physics.vehicle import VehicleArrays, VehicleParams

log = logging.getLogger(__name__)

GRADE_SOURCES = ("lanes", "sumo")

#: Columns of a per-step trace row (see :meth:`EnergyBook.traces`).
TRACE_COLUMNS = (
    "time_s", "distance_m", "pos_m", "speed_mps", "accel_mps2", "grade_rad", "curvature_1pm",
    "elevation_m", "roll_n", "grade_n", "aero_n", "inertia_n", "total_n", "wheel_power_w",
    "front_left_n", "front_right_n", "rear_left_n", "rear_right_n",
    "front_wheel_force_n", "rear_wheel_force_n", "front_torque_nm", "rear_torque_nm",
    "battery_w", "soc", "slip",
)
#: Trace columns of a run with MMPEVEM vehicles (after :data:`TRACE_COLUMNS`; NaN, and
#: False for the flags, for the other vehicles, except the friction brakes' power):
#: motor speed [rpm] and torque [N·m], mechanical motor power, motor + inverter loss,
#: gear loss, the battery's R·I², friction-brake power, traction deficit [W], and
#: whether the step was at a torque limit, at a power limit (either direction), or one
#: in which SUMO's MMPEVEM returns NaN.
DRIVETRAIN_TRACE_COLUMNS = (
    "motor_speed_rpm", "motor_torque_nm", "motor_w", "motor_loss_w", "gear_loss_w",
    "battery_loss_w", "friction_brake_w", "traction_deficit_w", "torque_limited",
    "power_limited", "sumo_nan",
)
_DRIVETRAIN_FLAGS = ("torque_limited", "power_limited", "sumo_nan")


class _FlatRoad(NamedTuple):
    """What the lane index would answer on a network without elevation."""

    grade_rad: np.ndarray
    sin_grade: np.ndarray
    cos_grade: np.ndarray
    curvature_1pm: np.ndarray
    elevation_m: np.ndarray


#: Closed vehicles whose totals are copied out together (fewer small NumPy calls).
CLOSE_BATCH = 64


def log_depletion(rec: dict) -> None:
    """Log a depletion record (:attr:`EnergyBook.depletions`) as a warning."""
    log.warning("vehicle '%s': battery depleted at t = %.1f s on edge '%s' at %.1f m",
                rec["vehicle_id"], rec["time_s"], rec["edge"], rec["pos_m"])


class SkippedType(NamedTuple):
    vehicles: int
    reason: str


class EnergyBook:
    """Per-vehicle and per-edge energy of vehicles in slots, one step at a time (pure).

    The part of the listener that needs no simulator:
    :class:`roadload.sim.listener.RoadLoadListener` feeds it from SUMO, :mod:`roadload.sim.fcd` from an FCD file, with the same rules.

    Parameters
    ----------
    lanes : roadload.elevation.lane_index.LaneIndex
        Grade and curvature of the network's lanes.
    vtype_params : callable
        ``vtype_params(type_id) -> (VehicleParams | None, reason)``; None skips the
        vehicles of that type (not electric, excluded), ``reason`` says why.
    dt_s : float
        Step length. [s]
    settings : ModelSettings
        Physics settings (g, ρ, integration rule, ...).
    wind_speed_mps, wind_from_deg : float
        Wind speed and the direction it comes from (clockwise from north). [m/s], [deg]
    grade_source : {"lanes", "sumo"}
        Grade from the lane index (default) or SUMO's ``vehicle.getSlope``; the
        curvature always comes from the lane index.
    rolling_factor : numpy.ndarray, optional
        Factor on each vehicle's rolling coefficient, per edge code of ``lanes``
        (:func:`roadload.io.surfaces.edge_rolling_factors`).
    trace : iterable of str
        Vehicle ids whose every step is recorded (forces, wheel loads, power).
    exact_climb : bool, optional
        Book the grade energy of a step as m·g·Δz, Δz the change of the road's
        elevation under the vehicle since its previous step (``climb_m`` of
        :func:`roadload.physics.step.evaluate_step`), so that over a trip it adds up to
        m·g·(z_end − z_start) whatever the step length. Where the previous elevation is
        not known (an unknown lane) the grade sampled in the step is used. By default
        on, except with SUMO's integration rule or SUMO's slope (the SUMO-compatible
        configuration reproduces SUMO's sampled grade exactly).
    """

    def __init__(self, lanes, vtype_params: Callable, dt_s: float, *,
                 settings: ModelSettings = DEFAULT_SETTINGS, wind_speed_mps: float = 0.0,
                 wind_from_deg: float = 0.0, grade_source: str = "lanes",
                 rolling_factor=None, trace=(), capacity: int = 256,
                 exact_climb: bool | None = None):
        if grade_source not in GRADE_SOURCES:
            raise UserError(f"unknown grade source '{grade_source}' "
                            f"(expected one of {', '.join(GRADE_SOURCES)})")
        if not wind_speed_mps >= 0:
            raise UserError(f"wind speed must be >= 0 m/s, got {wind_speed_mps}")
        self.lanes = lanes
        self.settings = settings
        self.wind_speed_mps = float(wind_speed_mps)
        self.wind_from_deg = float(wind_from_deg)
        self.grade_source = grade_source
        self.dt_s = float(dt_s)
        # what the book's inputs are, decided here once (the listener, the FCD replay and
        # both steps ask these):
        #: the grade is SUMO's slope of each vehicle (``grade_source="sumo"``) ...
        self.sumo_slope = grade_source == "sumo"
        #: ... the wind needs each vehicle's heading ...
        self.windy = self.wind_speed_mps > 0
        #: ... SUMO's integration rule (``settings.rule``) ...
        self.sumo_rule = settings.rule == "sumo"
        if exact_climb is None:
            exact_climb = settings.rule == "midpoint" and not self.sumo_slope
        #: ... the grade energy as m·g·Δz
        self.exact_climb = bool(exact_climb)
        self._vtype_params = vtype_params
        self._code_of = lanes.code_of
        internal = np.array([lid.startswith(":") for lid in lanes.lane_ids], dtype=bool)
        self.edge_codes = EdgeCodes(np.asarray(lanes.lane_edge_code, dtype=np.int64), internal)
        self.edge_ids = list(lanes.edge_ids)
        self.edges = EdgeTable(len(self.edge_ids))
        self._roll_factor = None
        if rolling_factor is not None:
            f = np.asarray(rolling_factor, dtype=float)
            if f.shape != (len(self.edge_ids),):
                raise ValueError("rolling_factor needs one entry per edge of the lane index")
            if np.any(f != 1.0):
                self._roll_factor = f
        #: the compiled step's settings (:data:`roadload.physics.tables.STEP_COLUMNS`); the
        #: flags of one step's inputs are set by :meth:`_step_settings`
        self._settings = tables.step_settings(
            dt_s=self.dt_s, g_mps2=settings.g_mps2,
            half_rho_kgpm3=0.5 * settings.air_density_kgpm3,
            rolling_cos_grade=settings.rolling_cos_grade, sumo_rule=self.sumo_rule,
            aux_before_efficiency=settings.aux_before_efficiency,
            roll_factor=self._roll_factor is not None, exact_climb=self.exact_climb,
            sumo_slope=self.sumo_slope, accel_from_speed=True, flat=False, head_wind=False,
            cross_wind=False)
        self._flags = (True, False, False, False)  # (accel from speed, flat, head, cross)
        self.table = SlotTable(capacity)
        self._pending_z: list[tuple] = []  # (slots, lane codes, positions) of seen_at
        #: each slot's vType (an index into the types' parameter arrays)
        self.slot_types = np.zeros(self.table.capacity, dtype=np.int64)
        self._slot_of: dict[str, int] = {}
        self._slot_id = [""] * self.table.capacity
        self._slot_meta: dict[int, dict] = {}
        self._types: dict[str, int | None] = {}
        self._type_list: list[VehicleParams] = []
        self._type_arrays: VehicleArrays | None = None
        self._maps = map_rows([])[1]  # the MMPEVEM vTypes' loss maps (VehicleArrays.map_index)
        #: ids of the MMPEVEM vTypes met so far (their battery power comes from the drivetrain)
        self.mmpevem_vtypes: list[str] = []
        self.skipped: dict[str, SkippedType] = {}
        self._finished = FinishedStore()
        self._closing: list[tuple] = []  # (slot, meta) closed, totals not yet copied out
        self.trace_ids = set(trace)
        self._trace_rows: list[tuple] = []
        self.depletions: list[dict] = []
        self.steps = 0
        self.time_s = 0.0
        self._kernels = None  # roadload.sim.loops.load(), by the first account_compiled
        self._scratch_arrays = (np.zeros(0), np.zeros(0, dtype=np.int64))  # _scratch's
        self._no_float = np.zeros(0)  # (an input the loops do not read)
        self._no_bool = np.zeros(0, dtype=bool)

    # ------------------------------------------------------------ vTypes
    def _type_index(self, type_id: str) -> int | None:
        if type_id in self._types:
            return self._types[type_id]
        params, reason = self._vtype_params(type_id)
        if params is None:
            self._types[type_id] = None
            self.skipped[type_id] = SkippedType(0, reason)
            log.info("vType '%s': %s; its vehicles are skipped", type_id, reason)
            return None
        self._type_list.append(params)
        self._type_arrays = VehicleArrays.from_params(self._type_list)
        if params.mmpevem:
            self._maps = map_rows([p.drivetrain for p in self._type_list])[1]
            self.mmpevem_vtypes.append(type_id)
        self._types[type_id] = len(self._type_list) - 1
        return self._types[type_id]

    # ------------------------------------------------------------ slots
    def _set_places(self, slots, lane_code, pos_m, z_m) -> None:
        """Where each slot's vehicle was seen in a step that is not charged (insertion,
        teleport end), from which its next step's climb starts: lane code (also its
        climb lane, :func:`roadload.physics.tables.climb_start`), lane position [m] and
        the road's elevation there [m] (NaN: unknown)."""
        t = self.table
        t.z_prev_m[slots] = z_m
        t.pos_prev_m[slots] = pos_m
        t.lane[slots] = lane_code
        t.climb_lane[slots] = lane_code

    def _ensure_capacity(self) -> None:
        cap = self.table.capacity
        if len(self.slot_types) < cap:
            old = len(self.slot_types)
            self.slot_types = np.concatenate([self.slot_types, np.zeros(cap - old, np.int64)])
            self._slot_id.extend([""] * (cap - old))

    def depart(self, ids, type_ids, route_keys, time_s: float) -> None:
        """Open slots for departing vehicles (their first step is not charged).

        Parameters
        ----------
        ids, type_ids, route_keys : list of str
            Vehicle id, vType id and route (or OD) key of each vehicle.
        time_s : float or sequence of float
            Departure time, of all or of each vehicle. [s]
        """
        admitted = self._admit(ids, type_ids, route_keys, time_s)
        if admitted is None:
            return
        slots, tix = np.array(admitted[1], dtype=np.int64), np.array(admitted[2], dtype=np.int64)
        types = self._type_arrays
        self.table.reset(slots, types.battery_capacity_wh[tix], types.initial_charge_wh[tix])
        self.slot_types[slots] = tix

    def _admit(self, ids, type_ids, route_keys, time_s):
        """The bookkeeping of :meth:`depart` without the slots' rows: the vehicles of
        known electric vTypes get a slot, their id and report metadata; the others are
        counted as skipped. Returns None (no vehicle admitted) or (their indices in
        ``ids``, their slots, their vType indices), lists of int; the slots' rows are
        still to be reset."""
        keep, tidx = [], []
        known = self._types
        for k, tid in enumerate(type_ids):
            ti = known[tid] if tid in known else self._type_index(tid)
            if ti is None:
                s = self.skipped[tid]
                self.skipped[tid] = SkippedType(s.vehicles + 1, s.reason)
                continue
            keep.append(k)
            tidx.append(ti)
        if not keep:
            return None
        slots = self.table.take(len(keep))
        if len(self.slot_types) < self.table.capacity:
            self._ensure_capacity()
        each = not isinstance(time_s, (float, int, np.number))  # (np.ndim: 1 µs a call)
        slot_of, slot_id, metas = self._slot_of, self._slot_id, self._slot_meta
        for k, slot in zip(keep, slots):
            vid = ids[k]
            slot_of[vid] = slot
            slot_id[slot] = vid
            metas[slot] = {"vehicle_id": vid, "vtype": type_ids[k], "route": route_keys[k],
                           "depart_s": float(time_s[k]) if each else time_s}
        return keep, slots, tidx

    def close(self, ids, time_s: float, status: str) -> None:
        """Close the slots of vehicles that left (``arrived``, ``removed``, ``running``)."""
        self._close(ids, time_s, status)

    def _close(self, ids, time_s: float, status: str) -> None:
        slots = [self._slot_of.pop(v) for v in ids if v in self._slot_of]
        if not slots:
            return
        # the totals are copied out in batches (:meth:`_flush_closed`): until then the
        # slots are inactive but not free, so nothing overwrites them
        active = self.table.active
        arrival = time_s if status in ("arrived", "removed") else np.nan
        for s in slots:
            active[s] = False  # (one by one: no index array right after SUMO's step)
            meta = self._slot_meta.pop(s)
            meta["arrival_s"] = arrival
            meta["status"] = status
            self._closing.append((s, meta))
            self._slot_id[s] = ""
        if len(self._closing) >= CLOSE_BATCH:
            self._flush_closed()

    def _flush_closed(self) -> None:
        if self._closing:
            slots, metas = zip(*self._closing)
            self._closing = []
            self._finished.add(self.table.close(list(slots)), list(metas))

    @property
    def finished(self) -> FinishedStore:
        """Totals of the vehicles that have left (:class:`roadload.physics.accounting.FinishedStore`)."""
        self._flush_closed()
        return self._finished

    # ------------------------------------------------------------ one step
    def seen_at(self, slots, lane_code, pos_m) -> None:
        """Where vehicles are in a step that is not charged (insertion, teleport end).

        Their next step's climb starts from the road's elevation there (with
        ``exact_climb``); an unknown lane or position (NaN) leaves it unknown.

        Parameters
        ----------
        slots : numpy.ndarray of int
        lane_code : numpy.ndarray of int
            Lane code (:meth:`lane_codes`).
        pos_m : numpy.ndarray
            Lane position. [m]
        """
        slots = np.asarray(slots, dtype=np.int64)
        if not self.exact_climb or slots.size == 0:
            return
        # looked up with the next step's vehicles, in the same call (see :meth:`account`)
        self._pending_z.append((slots, np.asarray(lane_code, dtype=np.int64),
                                np.asarray(pos_m, dtype=float)))

    def lost(self, slots) -> None:
        """Vehicles whose place is no longer followed (a teleport began)."""
        self._set_places(np.asarray(slots, dtype=np.int64), -1, np.nan, np.nan)

    def gather(self, slots) -> VehicleArrays:
        """Parameters of the vehicles in ``slots`` (for :meth:`account`)."""
        return self._type_arrays.take(self.slot_types[np.asarray(slots, dtype=np.int64)])

    def lane_codes(self, lane_ids) -> np.ndarray:
        """Lane codes of lane ids (−1 for a lane the index does not know)."""
        return np.fromiter(map(self._code_of.get, lane_ids, repeat(-1)), np.int64,
                           len(lane_ids))

    def account(self, time_s: float, slots, va: VehicleArrays, speed_mps, accel_mps2,
                lane_code, pos_m, *, angle_deg=None, slope_deg=None, base_roll=None,
                trace_mask=None, ids=None, lane_ids=None, flat_road: bool = False) -> None:
        """Road load and energy of one step for the vehicles in ``slots`` (pure NumPy).

        Parameters
        ----------
        time_s : float
            The step's time (SUMO's output label). [s]
        slots : numpy.ndarray of int
            Slot of each vehicle counted in this step (distinct).
        va : VehicleArrays
            Their parameters (:meth:`gather`).
        speed_mps, accel_mps2 : numpy.ndarray
            Speed at the end of the step and acceleration over it. [m/s], [m/s²]
        lane_code : numpy.ndarray of int
            Lane code (:meth:`lane_codes`).
        pos_m : numpy.ndarray or None
            Lane position; None on a network without elevation (grade and curvature
            are then zero without a lookup). [m]
        angle_deg, slope_deg : numpy.ndarray, optional
            Heading (needed with wind) and SUMO's slope (needed with grade source
            ``sumo``). [deg]
        base_roll : numpy.ndarray, optional
            ``va.roll_mass_kg`` before the surface factor (kept by the caller when
            ``va`` is reused over steps).
        trace_mask : numpy.ndarray of bool, optional
            Entries whose step is recorded; ``ids`` and ``lane_ids`` are then needed.
        flat_road : bool
            The network has no elevation: no lookup, ``pos_m`` serves only the traces
            and the place of a depletion.
        """
        code = lane_code
        flat = pos_m is None or flat_road
        if flat:  # a network without elevation: flat everywhere
            n = len(code)
            road = self._flat_road(n)
            if pos_m is None:
                pos_m = np.full(n, np.nan)
        elif self._pending_z:
            # the places of seen_at in the same lookup (one call instead of two)
            n = len(code)
            p_slots, p_code, p_pos = self._take_pending()
            both = self.lanes.lookup(np.concatenate([code, p_code]),
                                     np.concatenate([pos_m, p_pos]))
            self._set_places(p_slots, p_code, p_pos, both.elevation_m[n:])
            road = type(both)(*(a[:n] for a in both))
        else:
            road = self.lanes.lookup(code, pos_m)
        grade, sin_g, cos_g = self._grade(road, slope_deg)
        self._apply_roll_factor(va, base_roll, code)
        head, cross = self._wind(angle_deg)
        climb = None
        if self.exact_climb and not flat:
            climb = self._climbs(slots, code, pos_m, road.elevation_m)
            unknown = ~np.isfinite(climb)
            if unknown.any():  # no elevation before or now: the grade of the step
                v_eval = step_kinematics(speed_mps, accel_mps2, self.dt_s, self.settings.rule)[0]
                climb[unknown] = (sin_g * v_eval)[unknown] * self.dt_s
        res = evaluate_step(speed_mps, accel_mps2, grade, road.curvature_1pm, self.dt_s,
                            va, self.settings, head, cross, sin_grade=sin_g, cos_grade=cos_g,
                            climb_m=climb)
        drive = self._drivetrain(res, va, speed_mps, accel_mps2, sin_g, cos_g)
        table = self.table
        table.add_step(slots, res, self.dt_s)
        if drive is not None:
            table.add_drivetrain(slots[drive[0]], drive[1], self.dt_s)
        edge, entered = accounting_edges(code, table.edge[slots], self.edge_codes)
        table.edge[slots] = edge
        self.edges.add_step(edge, entered, res.battery_j, res.wheel_j, res.distance_m, self.dt_s)
        hit = table.update_charge(slots, res.battery_j, time_s, edge, pos_m)
        self._record_depletions(hit.tolist(), time_s)
        if trace_mask is not None and trace_mask.any():
            idx = np.flatnonzero(trace_mask)
            self._record_trace(time_s, idx, slots[idx], [ids[i] for i in idx],
                               [lane_ids[i] for i in idx], speed_mps, accel_mps2, pos_m,
                               road, grade, res, drive)

    def _drivetrain(self, res, va: VehicleArrays, speed_mps, accel_mps2, sin_g, cos_g):
        """The MMPEVEM vehicles' battery side from their drivetrain
        (:func:`roadload.physics.step.drivetrain_step`), written into ``res.battery`` and
        ``res.battery_j``. Returns None (no MMPEVEM vehicle) or (their mask,
        :class:`roadload.physics.drivetrain.DrivetrainPower` of those entries)."""
        if not self.mmpevem_vtypes:
            return None
        mask = va.mmpevem != 0.0
        if not mask.any():
            return None
        n = mask.size
        pick = lambda x: np.broadcast_to(np.asarray(x, float), (n,))[mask]  # noqa: E731
        drive, batt = drivetrain_step(
            va.take(mask), self._maps, pick(speed_mps), pick(accel_mps2), pick(sin_g),
            pick(cos_g), pick(res.speed_mps), pick(res.wheel_j), pick(res.forces.total_n),
            self.dt_s, self.settings)
        full = BatteryPower(*(np.array(np.broadcast_to(np.asarray(x, float), (n,)))
                              for x in res.battery))
        for col, part in zip(full, batt):
            col[mask] = part
        res.battery = full
        res.battery_j = full.battery_w * self.dt_s
        if self.settings.rule == "sumo":  # the wheel columns of the road load fed (issue 27)
            sumo_wheel_split(res, mask, va.take(mask), speed_mps, accel_mps2, sin_g, cos_g,
                             self.dt_s)
        return mask, drive

    # the parts of a step that account() and the compiled step share
    @staticmethod
    def _flat_road(n: int) -> _FlatRoad:
        zero = np.zeros(n)
        return _FlatRoad(zero, zero, np.ones(n), zero, np.full(n, np.nan))

    def _climbs(self, slots, code, pos_m, z) -> np.ndarray:
        """Each vehicle's climb in this step [m], on its climb lane (the lane it entered
        its edge on), from where the climb starts: what
        :func:`roadload.physics.kernel.step_account` does, with
        :func:`roadload.physics.tables.climb_start` for the vehicles on a new edge (and
        the height they did not drive added to ``climb_not_driven_m``). ``z``: the
        elevation under each vehicle on its lane. [m]"""
        t = self.table
        z_from = t.z_prev_m[slots]
        climb_lane = t.climb_lane[slots]
        edge = self.edge_codes.lane_edge
        known = (code >= 0) & (climb_lane >= 0)
        same = known & (edge[np.maximum(code, 0)] == edge[np.maximum(climb_lane, 0)])
        new = np.flatnonzero(~same)
        if new.size:
            lanes, pieces = self.road_tables()
            succ = self._successors()
            for i in new.tolist():
                s = slots[i]
                z_from[i], climb_lane[i] = tables.climb_start(
                    int(code[i]), float(pos_m[i]), int(t.lane[s]), float(t.pos_prev_m[s]),
                    float(z_from[i]), int(climb_lane[i]), lanes, pieces, succ)
            jump = z_from[new] - t.z_prev_m[slots[new]]
            ok = np.isfinite(jump)
            t.climb_not_driven_m[slots[new[ok]]] += jump[ok]
            t.climb_lane[slots[new]] = climb_lane[new]
        z_climb = z.copy()
        other = np.flatnonzero(climb_lane != code)
        if other.size:
            z_climb[other] = self.lanes.lookup(climb_lane[other], pos_m[other]).elevation_m
        climb = z_climb - z_from
        t.z_prev_m[slots] = z_climb
        t.pos_prev_m[slots] = pos_m
        t.lane[slots] = code
        return climb

    def _successors(self) -> np.ndarray:
        """Each lane code's single successor (−1: none or several;
        :attr:`roadload.elevation.lane_index.LaneIndex.successor_code`)."""
        succ = getattr(self, "_succ", None)
        if succ is None:
            n = len(self.edge_codes.lane_edge)
            succ = getattr(self.lanes, "successor_code", None)
            succ = np.full(n, -1, np.int64) if succ is None else succ
            self._succ = succ = np.ascontiguousarray(succ, dtype=np.int64)
        return succ

    def _take_pending(self):
        """(slots, lane codes, positions) of the seen_at calls since the last step."""
        pending = self._pending_z
        out = pending[0] if len(pending) == 1 else tuple(
            np.concatenate(a) for a in zip(*pending))
        pending.clear()
        return out

    def _grade(self, road, slope_deg):
        """(θ, sin θ, cos θ): the lane index's, or SUMO's slope with grade source sumo."""
        if self.sumo_slope:
            grade = np.deg2rad(slope_deg)
            return grade, np.sin(grade), np.cos(grade)
        return road.grade_rad, road.sin_grade, road.cos_grade

    def _apply_roll_factor(self, va: VehicleArrays, base_roll, code) -> None:
        """The surface's factor on each vehicle's μ·m (per edge; none on unknown lanes)."""
        if self._roll_factor is not None:
            if base_roll is None:
                base_roll = va.roll_mass_kg
            lane_edge = self.edge_codes.lane_edge[np.maximum(code, 0)]
            va.roll_mass_kg = base_roll * np.where(code >= 0, self._roll_factor[lane_edge], 1.0)

    def _wind(self, angle_deg):
        """(head wind, cross wind) along and across each vehicle. [m/s]"""
        if self.windy:
            return wind_components(self.wind_speed_mps, self.wind_from_deg, angle_deg)
        return 0.0, 0.0

    def _record_depletions(self, hit_slots, time_s: float) -> None:
        table = self.table
        for s in hit_slots:
            e = int(table.depleted_edge[s])
            rec = {"vehicle_id": self._slot_id[s], "time_s": time_s,
                   "edge": self.edge_ids[e] if e >= 0 else "",
                   "pos_m": float(table.depleted_pos_m[s])}
            self.depletions.append(rec)
            if np.isfinite(rec["pos_m"]):  # else the caller reads the place first
                log_depletion(rec)

    def _record_trace(self, time_s, idx, slots, ids, lane_ids, speed, accel, pos, road,
                      grade, res, drive=None) -> None:
        """One trace row per entry ``idx`` of the step's arrays (``slots``, ``ids`` and
        ``lane_ids`` are already those entries'; ``drive`` as :meth:`_drivetrain`
        returns it)."""
        f, w, tr = res.forces, res.wheels, res.traction
        soc = state_of_charge(self.table.charge_wh[slots], self.table.capacity_wh[slots])
        cols = (np.full(idx.size, time_s), self.table.distance_m[slots], np.asarray(pos)[idx],
                np.asarray(speed)[idx], np.asarray(accel)[idx], np.asarray(grade)[idx],
                road.curvature_1pm[idx], road.elevation_m[idx], f.roll_n[idx], f.grade_n[idx],
                f.aero_n[idx], f.inertia_n[idx], f.total_n[idx], f.wheel_power_w[idx],
                w.front_left_n[idx], w.front_right_n[idx], w.rear_left_n[idx],
                w.rear_right_n[idx], tr.front_wheel_n[idx], tr.rear_wheel_n[idx],
                tr.front_torque_nm[idx], tr.rear_torque_nm[idx], res.battery.battery_w[idx],
                soc, tr.slip[idx]) + self._drivetrain_trace(idx, res, drive)
        self._trace_rows.append((list(ids), list(lane_ids),
                                 np.column_stack([np.broadcast_to(np.asarray(c, dtype=float),
                                                                  idx.shape) for c in cols])))

    def _drivetrain_trace(self, idx, res, drive) -> tuple:
        """The :data:`DRIVETRAIN_TRACE_COLUMNS` of the trace rows ``idx``."""
        n = len(res.wheel_j)
        cols = {c: np.full(n, 0.0 if c in _DRIVETRAIN_FLAGS else np.nan)
                for c in DRIVETRAIN_TRACE_COLUMNS}
        cols["friction_brake_w"] = np.array(np.broadcast_to(res.battery.friction_brake_w, (n,)),
                                            dtype=float)
        if drive is not None:
            mask, d = drive
            for c in DRIVETRAIN_TRACE_COLUMNS:
                cols[c][mask] = ~d.valid if c == "sumo_nan" else getattr(d, c)
        return tuple(cols[c][idx] for c in DRIVETRAIN_TRACE_COLUMNS)

    def _types_for_kernel(self):
        """The vTypes' parameters as :func:`roadload.physics.tables.type_columns` (cached per set of
        vTypes)."""
        arrays, cols, drive = self._type_table
        if arrays is not self._type_arrays:
            arrays = self._type_arrays
            cols = tables.type_columns(arrays)
            drive = np.ascontiguousarray(arrays.drive_code, dtype=np.int8)
            self._type_table = (arrays, cols, drive)
        return cols, drive

    def _static_kernel_args(self) -> tuple:
        """The arguments of :func:`roadload.physics.kernel.step_account` after its settings
        that change only when a table grows or a new vType arrives (built again then)."""
        t, e = self.table, self.edges
        cached = self._static_args
        if cached is not None and cached[0] is t.floats and cached[1] is self._type_arrays:
            return cached[2]
        tp, drive = self._types_for_kernel()
        args = (tp, drive, *(np.ascontiguousarray(a) for a in self._maps), self._lane_rows,
                self._piece_rows, self._successors(), t.floats, t.ints, t.depleted, e.floats,
                e.traversals)
        self._static_args = (t.floats, self._type_arrays, args)
        return args

    def _step_settings(self, accel_from_speed: bool, flat: bool, head: bool,
                       cross: bool) -> np.ndarray:
        """The settings array of :func:`roadload.physics.kernel.step_account` with the
        flags of this step's inputs: the acceleration from the speeds, a flat road (no
        lookup, no exact climb), a head and a cross wind given (written only when they
        change)."""
        flags = (accel_from_speed, flat, head, cross)
        if flags != self._flags:
            st = self._settings
            st[tables.S_ACCEL_FROM_SPEED] = accel_from_speed
            st[tables.S_FLAT] = flat
            st[tables.S_EXACT_CLIMB] = self.exact_climb and not flat
            st[tables.S_HEAD] = head
            st[tables.S_CROSS] = cross
            self._flags = flags
        return self._settings

    def account_compiled(self, time_s: float, slots, vtype, speed_mps, accel_mps2,
                         lane_code, pos_m, *, last_speed=None, angle_deg=None,
                         slope_deg=None, trace_idx=None, ids=None, lane_ids=None,
                         flat_road: bool = False, n: int | None = None) -> None:
        """:meth:`account` in one compiled loop (:func:`roadload.physics.kernel.step_account`).

        The same step, the same tables and the same results (the tests hold the two
        equal), in a fraction of the time: what the step listener uses.

        Parameters
        ----------
        time_s, speed_mps, lane_code, pos_m, angle_deg, slope_deg, flat_road
            As for :meth:`account` (all arrays contiguous, one entry per vehicle).
        n : int, optional
            The vehicles are the first ``n`` entries of every per-vehicle array (default
            ``len(speed_mps)``): the arrays may be longer, so that the listener can pass
            its compute set's columns and its reader's buffer without views of them.
        slots : numpy.ndarray of int64
            Slot of each vehicle (distinct).
        vtype : numpy.ndarray of int64
            Each vehicle's vType index (``self.slot_types[slots]``).
        accel_mps2 : numpy.ndarray or None
            Acceleration over the step [m/s²]; None: (v − ``last_speed``)/Δt, and
            ``last_speed`` [m/s] is set to the speeds of this step.
        trace_idx : numpy.ndarray of int, optional
            Entries whose step is recorded; ``ids`` and ``lane_ids`` are then needed
            (``lane_ids`` may be None: no lane ids in the rows).
        """
        if self._kernels is None:
            self._load_kernels()
        k = self._kernels
        if n is None:
            n = len(speed_mps)
        speed = speed_mps
        if (trace_idx is None and self._plain_step and pos_m is not None and not flat_road
                and not self._pending_z):  # the listener's usual step, in fewer operations
            climb, hits = self._scratch(n)
            accel_from_speed = accel_mps2 is None
            none = self._no_float
            n_hits = k.step_account(
                n, time_s, speed, speed if accel_from_speed else accel_mps2,
                speed if last_speed is None else last_speed, lane_code, pos_m, slots, vtype,
                none, none, none, none,
                self._step_settings(accel_from_speed, False, False, False),
                *self._static_kernel_args(), climb, hits)
            if n_hits:
                self._record_depletions(hits[:n_hits].tolist(), time_s)
            return
        speed = speed_mps[:n]
        flat = pos_m is None or flat_road
        if pos_m is None:
            pos_m = np.full(n, np.nan)
        last = last_speed
        exact = self.exact_climb and not flat
        if exact and self._pending_z:  # where the vehicles that joined start their climb
            p_slots, p_code, p_pos = self._take_pending()
            z = np.empty(p_slots.size)
            k.elevations(p_code, p_pos, self._lane_rows, self._piece_rows, z)
            self._set_places(p_slots, p_code, p_pos, z)
        tracing = trace_idx is not None and len(trace_idx) > 0
        accel_from_speed = accel_mps2 is None
        if tracing:  # the trace rows' acceleration, before the loop moves last_speed
            accel_all = (speed - last[:n]) / self.dt_s if accel_from_speed else accel_mps2
        none = self._no_float
        sin_in = cos_in = none
        if self.sumo_slope:
            grade = np.deg2rad(slope_deg)
            sin_in, cos_in = np.sin(grade), np.cos(grade)
        have_head = have_cross = False
        head = cross = none
        if self.windy:
            head, cross = self._wind(angle_deg)
            have_head, have_cross = bool(np.any(head)), bool(np.any(cross))
            head = np.ascontiguousarray(head, dtype=float) if have_head else none
            cross = np.ascontiguousarray(cross, dtype=float) if have_cross else none
        climb, hits = self._scratch(n)
        n_hits = k.step_account(
            n, time_s, speed, speed if accel_from_speed else accel_mps2,
            speed if last is None else last, lane_code, pos_m, slots, vtype, sin_in, cos_in,
            head, cross, self._step_settings(accel_from_speed, flat, have_head, have_cross),
            *self._static_kernel_args(), climb, hits)
        if n_hits:
            self._record_depletions(hits[:n_hits].tolist(), time_s)
        if tracing:
            idx = np.asarray(trace_idx, dtype=np.int64)
            self._trace_compiled(time_s, idx, slots[idx], vtype[idx], [ids[i] for i in idx],
                                 ["" if lane_ids is None else lane_ids[i] for i in idx],
                                 speed[idx], np.asarray(accel_all)[idx], lane_code[idx],
                                 pos_m[idx], None if slope_deg is None else slope_deg[idx],
                                 None if angle_deg is None else angle_deg[idx],
                                 climb[idx] if exact else None, flat)

    def _trace_compiled(self, time_s, idx, slots, vtype, ids, lane_ids, speed, accel, code,
                        pos, slope_deg, angle_deg, climb, flat) -> None:
        """The trace rows of a compiled step: the traced vehicles' step evaluated again
        with :func:`roadload.physics.step.evaluate_step` for its forces, wheel loads and traction
        (the accounting was done once, in the loop; the climb is the loop's)."""
        road = self._flat_road(idx.size) if flat else self.lanes.lookup(code, pos)
        grade, sin_g, cos_g = self._grade(road, slope_deg)
        va = self._type_arrays.take(vtype)
        self._apply_roll_factor(va, None, code)
        head, cross = self._wind(angle_deg)
        res = evaluate_step(speed, accel, grade, road.curvature_1pm, self.dt_s, va,
                            self.settings, head, cross, sin_grade=sin_g, cos_grade=cos_g,
                            climb_m=climb)
        drive = self._drivetrain(res, va, speed, accel, sin_g, cos_g)
        self._record_trace(time_s, np.arange(idx.size), slots, ids, lane_ids, speed, accel,
                           pos, road, grade, res, drive)

    def _scratch(self, n: int):
        """Reused per-step buffers of at least ``n`` entries (float, int64; whole, not
        views of ``n``: each new array right after SUMO's step costs microseconds)."""
        f, i = self._scratch_arrays
        if f.size < n:
            f, i = np.empty(2 * n), np.empty(2 * n, dtype=np.int64)
            self._scratch_arrays = (f, i)
        return f, i

    def load_compiled(self) -> bool:
        """Load the compiled loops for :meth:`account_compiled`; False (and an INFO line)
        where neither the ahead-of-time module nor numba is available, and the NumPy
        :meth:`account` is then the way to book a step."""
        try:
            self._load_kernels()
        except ImportError as exc:
            log.info("the compiled step is not available (%s): the NumPy step, which "
                     "gives the same results more slowly", exc)
            return False
        return True

    def road_tables(self) -> tuple:
        """The lane and piece rows the compiled loops read the road from
        (:func:`roadload.physics.tables.lane_rows`, :func:`~roadload.physics.tables.piece_rows`),
        built on the first call."""
        if getattr(self, "_lane_rows", None) is None:
            self._lane_rows = tables.lane_rows(self.lanes, self.edge_codes.lane_edge,
                                               self.edge_codes.internal, self._roll_factor)
            self._piece_rows = tables.piece_rows(self.lanes)
        return self._lane_rows, self._piece_rows

    def _load_kernels(self) -> None:
        """The compiled loops (:func:`roadload.sim.loops.load`: built ahead of time at
        installation, else numba's, imported here on the first compiled step) and the
        arrays they read. ImportError when neither is available."""
        if self._kernels is not None:
            return
        from roadload.sim import loops

        self._kernels = loops.load()
        self.road_tables()
        self._type_table = (None, None, None)  # (VehicleArrays, columns, drive codes)
        self._static_args = None
        #: a step of account_compiled without SUMO's slope and without wind (no inputs of
        #: either for the loop)
        self._plain_step = not self.sumo_slope and not self.windy

    # ------------------------------------------------------------ results
    def finish(self) -> None:
        """Close every vehicle still in the network (status ``running``)."""
        if self._slot_of:
            self._close(list(self._slot_of), self.time_s, "running")

    def vehicle_totals(self) -> tuple[list[dict], dict]:
        """(metadata per vehicle, totals as arrays) of every closed vehicle.

        Call :meth:`finish` first to include the vehicles still running.
        """
        if not len(self.finished):
            return [], {}
        return self.finished.metas(), self.finished.totals()

    def traces(self) -> dict:
        """The recorded trace rows: ``vehicle_id``, ``lane_id``, :data:`TRACE_COLUMNS` and,
        in a run with MMPEVEM vehicles, :data:`DRIVETRAIN_TRACE_COLUMNS`."""
        columns = TRACE_COLUMNS + (DRIVETRAIN_TRACE_COLUMNS if self.mmpevem_vtypes else ())
        if not self._trace_rows:
            return {"vehicle_id": [], "lane_id": [], **{c: np.zeros(0) for c in columns}}
        vids = [v for r in self._trace_rows for v in r[0]]
        lanes = [v for r in self._trace_rows for v in r[1]]
        data = np.vstack([r[2] for r in self._trace_rows])
        out = {"vehicle_id": vids, "lane_id": lanes}
        for i, c in enumerate(columns):
            out[c] = data[:, i]
        for c in ("slip",) + (_DRIVETRAIN_FLAGS if self.mmpevem_vtypes else ()):
            out[c] = out[c].astype(bool)
        return out

    @property
    def n_running(self) -> int:
        """Vehicles with an open slot (on the road or teleporting)."""
        return len(self._slot_of)

    def slot_of(self, vehicle_id: str) -> int | None:
        """The accounting slot of a running vehicle (``table.<field>[slot]``), or None."""
        return self._slot_of.get(vehicle_id)

    def slots_of(self, vehicle_ids) -> np.ndarray:
        """The slots of vehicles (:meth:`slot_of`; −1 where a vehicle has none)."""
        get = self._slot_of.get
        return np.fromiter((get(v, -1) for v in vehicle_ids), np.int64, len(vehicle_ids))

    def slot_vtypes(self, slots) -> list:
        """vType id of the vehicle in each slot ("" for a free slot)."""
        return [self._slot_meta.get(int(s), {}).get("vtype", "") for s in slots]

    def vtype(self, type_id: str):
        """``(VehicleParams or None, reason)`` of a vType, and its XML attributes ({} for a
        type no file defines), as the run mapped it (its ``vtype_params``)."""
        defs = getattr(self._vtype_params, "defs", {})
        return self._vtype_params(type_id), (defs[type_id].attrs if type_id in defs else {})
