"""Drivetrain limits in traffic (``--limits enforce``): SUMO may not move a vehicle faster
than its motor could.

:class:`DrivetrainLimiter` is a listener hook (``RunOptions.hooks``; ``hook(listener,
time_s)`` at the end of every step). After each step it computes, for every vehicle of
a vType with limits, the highest acceleration its drivetrain allows in the next step
(:func:`roadload.physics.limits.max_acceleration`, at the speed SUMO has just given it,
on the steepest grade it may meet in that step) and, for the vehicles where that is
below the vType's ``accel`` (the most SUMO's car-following model may ask for), lowers
the vehicle's ``accel`` to it (:func:`roadload.sim.adapter.set_accels`: ``vehicle.setAccel``,
which gives the vehicle a type of its own). SUMO's model then still decides everything
else, with that lower maximum: car following, junctions, lane changes, dawdling. A
vehicle that is no longer limited gets its vType's ``accel`` back. Where the drivetrain
cannot even hold the speed (a ≤ 0: too little power for the climb), the speed is set
for that step (``vehicle.setSpeed`` with the default speed mode, which still obeys the
safe speed) and released after. docs/vehicles.md, "Drivetrain limits in traffic".

Which vehicles have limits:
- an MMPEVEM vType: ``maximumTorque`` (or the top of its loss map's torque axis, where
  that is lower: :func:`roadload.physics.limits.drivetrain_limits`) and
  ``maximumPower`` through the gear (``gearRatio``, ``gearEfficiency``, ``wheelRadius``);
- an Energy-model vType whose ``maximumPower`` is set (in SUMO: ``vehicletype.getParameter``):
  that power at the wheels.

The grade: the lane index's sin θ, the largest of those under the vehicle's front now,
under its back (SUMO's slope is the chord from the back to the front) and where the
front can be at the end of the next step, and where that is past the lane's end the
steepest of the lanes its links lead to (:func:`roadload.sim.adapter.lane_successors`,
asked once per lane), so that the limit holds over the step SUMO books; with the
default mode's exact climb the grade force the book hands the drivetrain
(``exact_climb`` of :func:`~roadload.physics.limits.max_acceleration`); the road load
as the energy book's (the run's g and
air density, the surface's rolling factor). The caps are aimed at
(1 − :data:`LIMIT_MARGIN`) of the limits, so that the step's energy accounting and
SUMO's own MMPEVEM (its ρ = 1.204 kg/m³, its slope) see the vehicle within them.

Only the vehicles whose limit can bind are looked at closely: a first pass
(:func:`roadload.sim.loops.drivetrain_screen`) takes the steepest grade of any lane of
each vehicle's edge (and past their ends, near them); the vehicles for which even that
leaves the drivetrain above ``accel`` need nothing (no call into SUMO). For the others
the lane and lane position are read from SUMO, not taken from the listener, which
follows most vehicles' lanes between lane ends and reads the traced ones every step:
so the caps (:func:`roadload.sim.loops.drivetrain_caps`), and the traffic, do not
depend on ``--trace``. No call is made for a vehicle whose ``accel`` in SUMO is at most
0.01 % below its new limit (one waiting on a hill).
"""

from __future__ import annotations

import logging
import math
import time

import numpy as np

from roadload.physics import limits as phys
from roadload.sim import adapter, loops

log = logging.getLogger(__name__)

#: The caps are aimed this far below the limits (relative). [-]
LIMIT_MARGIN = 1e-3

#: ``--limits`` values.
LIMIT_MODES = ("off", "enforce")


def _loops():
    """The compiled loops (:func:`roadload.sim.loops.load`), else the same Python
    functions uncompiled (:data:`roadload.sim.loops.PLAIN`)."""
    try:
        return loops.load()
    except ImportError:
        return loops.PLAIN


def add_limits_argument(parser) -> None:
    """``--limits`` (``roadload run`` and ``roadload compare``)."""
    parser.add_argument("--limits", choices=LIMIT_MODES, default="off",
                        help="enforce: SUMO may not accelerate a vehicle beyond what its "
                             "drivetrain allows (MMPEVEM torque/power limits, an Energy "
                             "vType's maximumPower); default off (docs/vehicles.md)")


class DrivetrainLimiter:
    """Listener hook that keeps SUMO's vehicles within their drivetrain (module notes).

    Parameters
    ----------
    conn : roadload.sim.adapter.Connection
    margin : float
        Relative margin below the limits (:data:`LIMIT_MARGIN`). [-]

    Attributes
    ----------
    limited_steps : int
        Vehicle-steps in which SUMO's ``accel`` was lowered (or the speed held).
    held_steps : int
        ... of which the speed was held (the drivetrain could not keep it).
    calls : int
        Calls into SUMO (set and release).
    vehicles : set
        Ids of the vehicles limited at least once.
    time_s : float
        Wall time spent in the hook (its own cost, SUMO's calls included). [s]
    """

    def __init__(self, conn, margin: float = LIMIT_MARGIN):
        self.conn = conn
        self.margin = float(margin)
        self.limited_steps = 0
        self.held_steps = 0
        self.calls = 0
        self.time_s = 0.0
        self.vehicles: set = set()
        self._state: dict = {}  # vehicle id -> the accel set in SUMO [m/s²], or "speed"
        self._n_types = 0
        self._table = np.zeros((0, len(loops.CAP_COLUMNS)))  # loops.CAP_COLUMNS per vType
        self._lanes = None  # per lane code (+1 for −1): loops.drivetrain_caps's lane arrays
        self._loops = None
        self._out = (np.zeros(0, np.int64), np.zeros(0), np.zeros(0, np.int64))

    # ------------------------------------------------------------ set-up
    def _types(self, lis) -> None:
        """Rows of the vType table for the listener's vTypes that appeared since the last
        step."""
        if lis.type_count() == self._n_types:
            return
        types = lis.type_params()
        rho = lis.settings.air_density_kgpm3
        rows = []
        for idx in range(self._n_types, len(types)):
            p, type_id = types[idx]
            accel, length, max_power = adapter.vtype_limits(self.conn, type_id)
            d = p.drivetrain
            if d is not None:
                f_max, p_max = phys.drivetrain_limits(d, p.wheel_radius_m)
            else:
                f_max, p_max = math.inf, max_power
            has = math.isfinite(f_max) or math.isfinite(p_max)
            row = {"has": float(has), "f_max": f_max * (1.0 - self.margin),
                   "p_max": p_max * (1.0 - self.margin), "mass": p.mass_kg,
                   "m_i": p.mass_kg + p.rotating_mass_kg, "c_rr": p.roll_coefficient,
                   "k": 0.5 * rho * p.drag_coefficient * p.front_area_m2,
                   "ceiling": accel, "length": length}
            rows.append([row[c] for c in loops.CAP_COLUMNS])
            if has:
                log.info("vType '%s': drivetrain limits enforced (wheel force %.0f N, wheel "
                         "power %.0f W, SUMO accel %.2f m/s²)", type_id, f_max, p_max, accel)
        self._table = np.ascontiguousarray(np.vstack([self._table, np.array(rows, float)]))
        self._n_types = len(types)

    def _lane_tables(self, lis) -> tuple:
        """Per lane code, the last entry for −1 (an unknown lane): the lane's steepest
        sin θ (for −1 the network's steepest), its surface's rolling factor, its length
        (inf for −1) and the steepest sin θ past its end (NaN until asked of SUMO; for −1
        the network's steepest); with the lane and piece rows of the road."""
        if self._lanes is None:
            lanes = lis.lanes
            n = len(lanes.lane_ids)
            sin = np.asarray(getattr(lanes, "sin_grade", np.zeros(0)), float)
            start = np.asarray(getattr(lanes, "lane_start", np.zeros(n + 1, np.int64)))
            steep = np.zeros(n)
            if sin.size and n:
                has = start[1:] > start[:-1]
                steep[has] = np.maximum.reduceat(sin, start[:-1][has])
            steep = np.append(steep, steep.max() if n else 0.0)
            factor = np.ones(n + 1)
            roll = lis.rolling_factors()
            edge = np.asarray(lanes.lane_edge_code, np.int64)
            if roll is not None:
                factor[:n] = roll[edge]
                factor[n] = roll.max()
            after = np.full(n + 1, np.nan)
            after[n] = steep[n]
            length = np.append(np.asarray(lanes.lane_length_m, float), np.inf)
            road = lis.road_tables() if self._has_elevation(lis) else (
                np.zeros((0, 8)), np.zeros((0, 8)))
            self._lanes = (steep, factor, np.ascontiguousarray(length), after, *road)
            # per lane, its edge's (drivetrain_screen): the steepest grade and shortest
            # length of its lanes, the steepest past their ends (NaN: not asked yet)
            self._edge_of = edge
            self._edge_steep, self._edge_length = steep.copy(), length.copy()
            if n:
                top = np.full(edge.max() + 1, -np.inf)
                np.maximum.at(top, edge, steep[:n])
                short = np.full(edge.max() + 1, np.inf)
                np.minimum.at(short, edge, length[:n])
                self._edge_steep[:n], self._edge_length[:n] = top[edge], short[edge]
            self._edge_after = after.copy()
            self._edge_lanes = {}  # edge code -> its lane codes (filled as asked)
            self._loops = _loops()
        return self._lanes

    @staticmethod
    def _has_elevation(lis) -> bool:
        return bool(getattr(lis.lanes, "has_elevation", True))

    def _ask_after_end(self, lis, codes) -> None:
        """The steepest sin θ a vehicle can meet past the end of each lane of ``codes``
        (its links' internal lanes, the lanes they lead to, and the internal lanes that
        follow those), asked of SUMO once per lane, into the lane table."""
        lanes = lis.lanes
        steep, after = self._lanes[0], self._lanes[3]
        code_of, succ = lanes.code_of, getattr(lanes, "successor_code", None)
        for c in np.unique(codes).tolist():
            if not np.isnan(after[c]):
                continue
            found = [code_of.get(x, -1) for x in adapter.lane_successors(
                self.conn, lanes.lane_ids[c])]
            seen = [x for x in found if x >= 0]
            chain = list(seen)
            for _ in range(3):  # a junction's internal lanes may come in pieces
                chain = [int(succ[x]) for x in chain if succ is not None and succ[x] >= 0]
                seen += chain
            after[c] = max((steep[x] for x in seen), default=0.0)

    def _ask_edges(self, lis, codes) -> None:
        """The steepest sin θ on each lane's edge or past the end of any of its lanes
        (``drivetrain_screen``'s ``edge_steep``), for the lanes ``codes``."""
        edge_of = self._edge_of
        if not self._edge_lanes:
            order = np.argsort(edge_of, kind="stable")
            bounds = np.flatnonzero(np.diff(edge_of[order])) + 1
            for group in np.split(order, bounds):
                if group.size:
                    self._edge_lanes[int(edge_of[group[0]])] = group
        after = self._lanes[3]
        for e in np.unique(edge_of[codes]).tolist():
            group = self._edge_lanes[e]
            self._ask_after_end(lis, group)
            self._edge_after[group] = after[group].max()

    # ------------------------------------------------------------ the step
    def __call__(self, lis, time_s: float) -> None:
        t0 = time.perf_counter()
        try:
            self._step(lis)
        finally:
            self.time_s += time.perf_counter() - t0

    def _step(self, lis) -> None:
        lis.keep_step_state = True  # (the first step's vehicles have just joined)
        self._types(lis)
        ids, vtype, speed, code, pos = lis.step_state()
        if not ids:
            return
        self._apply(lis, ids, self._limits(lis, ids, vtype, speed, code, pos), speed, vtype)

    def _limits(self, lis, ids, vtype, speed, code, pos) -> dict:
        """{row: a_max} for the vehicles the drivetrain limits below SUMO's accel: a
        first pass on the steepest grade of each vehicle's edge (the listener's lane
        codes and positions, :func:`roadload.sim.loops.drivetrain_screen`), then, for
        those it leaves,
        their lane and lane position read from SUMO (the listener's are followed, not
        read, between lane ends: so the caps, and the traffic, do not depend on which
        vehicles are traced) and :func:`roadload.sim.loops.drivetrain_caps`."""
        steep, factor, length, after, lanes, pieces = self._lane_tables(lis)
        n = len(vtype)
        rows, accel, unknown = self._out
        if rows.size < n:
            rows, accel, unknown = self._out = (np.zeros(2 * n, np.int64), np.zeros(2 * n),
                                                np.zeros(2 * n, np.int64))
        dt, g, climb = float(lis.dt_s), float(lis.settings.g_mps2), bool(lis.exact_climb)
        fns = self._loops
        have_pos = pos is not None and self._has_elevation(lis)
        screen = (vtype, speed, code, pos if have_pos else np.full(n, -np.inf), self._table,
                  self._edge_steep, self._edge_after, self._edge_length, factor, dt, g, climb,
                  rows, unknown)
        k, n_unknown = fns.drivetrain_screen(*screen)
        if n_unknown:  # edges that a limited vehicle is on for the first time
            self._ask_edges(lis, unknown[:n_unknown].copy())
            k, n_unknown = fns.drivetrain_screen(*screen)
        if not k:
            return {}
        near = rows[:k].copy()
        if have_pos:
            lane, pos = lis.reader.lane_codes_at(ids, near)
        else:
            lane, pos = code[near], np.zeros(k)
        caps = (near, vtype, speed, lane, pos, have_pos, self._table, steep, factor, length,
                after, lanes, pieces, dt, g, climb, rows, accel, unknown)
        k, n_unknown = fns.drivetrain_caps(*caps)
        if n_unknown:
            self._ask_after_end(lis, unknown[:n_unknown].copy())
            k, n_unknown = fns.drivetrain_caps(*caps)
        return dict(zip(rows[:k].tolist(), accel[:k].tolist()))

    def _apply(self, lis, ids, want: dict, speed, vtype) -> None:
        """Tell SUMO: lower ``accel`` (or hold the speed) where ``want`` says, restore
        the vehicles that were limited and are not any more."""
        dt = lis.dt_s
        state = self._state
        set_ids, set_a, hold_ids, hold_v, free_ids, free_a, unhold = [], [], [], [], [], [], []
        ceiling = self._table[:, loops.CAP_COLUMNS.index("ceiling")]
        for row, a in want.items():
            vid = ids[row]
            was = state.get(vid)
            if a > 0.0:
                if isinstance(was, float) and 0.0 <= a - was <= 1e-4 * was:
                    continue  # what SUMO has is at most 0.01 % below: no call
                set_ids.append(vid)
                set_a.append(a)
                if was == "speed":
                    unhold.append(vid)
                state[vid] = a
            else:
                hold_ids.append(vid)
                hold_v.append(max(0.0, float(speed[row]) + a * dt))
                state[vid] = "speed"
                self.held_steps += 1
            self.vehicles.add(vid)
        self.limited_steps += len(want)
        if len(state) > len(want):
            row_of = lis.row_of
            wanted = {ids[r] for r in want}
            for vid in [v for v in state if v not in wanted] if wanted else list(state):
                row = row_of(vid)
                if row is None:  # teleporting (set again or freed when back), or gone
                    if lis.slot_of(vid) is None:
                        del state[vid]
                    continue
                was = state.pop(vid)
                if was == "speed":
                    unhold.append(vid)
                free_ids.append(vid)
                free_a.append(float(ceiling[vtype[row]]))
        if unhold:
            adapter.release_speeds(self.conn, unhold)
        if set_ids or free_ids:  # the new caps and the vTypes' accel back, in one call
            adapter.set_accels(self.conn, set_ids + free_ids, set_a + free_a)
        if hold_ids:
            adapter.hold_speeds(self.conn, hold_ids, hold_v)
        self.calls += len(unhold) + len(set_ids) + len(hold_ids) + len(free_ids)

    def summary(self) -> dict:
        """The report's ``limits`` block."""
        return {"mode": "enforce", "vehicles_limited": len(self.vehicles),
                "limited_vehicle_steps": self.limited_steps,
                "speed_held_vehicle_steps": self.held_steps, "sumo_calls": self.calls,
                "margin": self.margin, "hook_time_s": round(self.time_s, 3)}

