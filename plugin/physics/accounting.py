"""Energy bookkeeping in traffic: per-vehicle slots, per-edge totals, depletion (pure).

No simulator here: the step listener (:mod:`roadload.sim.listener`) and the FCD reader
(:mod:`roadload.sim.fcd`) feed arrays in, one call per step for all vehicles.

Vehicles live in *slots*: a vehicle keeps its slot from departure to arrival, a freed
slot is reused by a later departure, and the tables grow by doubling. A vehicle that
arrives (or is removed) is *closed*: its totals are copied out into a finished record
and survive the reuse of its slot.

Sign conventions follow :mod:`roadload.physics.step`: every energy is at the wheels or at the
battery as named, in joules inside, positive when drawn from the battery.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from roadload.physics.battery import J_PER_WH, update_charge
from roadload.physics.step import StepResult
from roadload.physics.tables import aligned

#: Per-slot accumulators (float), all summed over the steps a vehicle is driven.
ENERGY_FIELDS = (
    "battery_j",         # net battery energy (traction − regen + aux)
    "traction_j",        # battery energy spent on driving
    "regen_j",           # energy recovered into the battery
    "aux_j",             # auxiliary energy
    "friction_brake_j",  # wheel energy lost in the friction brakes
    "wheel_j",           # energy at the wheels (sum of the four components)
    "roll_j", "grade_j", "aero_j", "inertia_j",
    "distance_m",        # distance driven (Σ v·Δt; a teleport's jump is not in it)
    "driving_s",         # time in steps that were counted
    # height SUMO moved the vehicle by without its driving along a lane (a lane change
    # onto a lane of another height, a position past a lane's end carried onto the next
    # lane), not charged as a climb (roadload.physics.tables.climb_start) [m]
    "climb_not_driven_m",
    # MMPEVEM drivetrains (roadload.physics.drivetrain.DrivetrainPower; 0 for the others)
    "motor_loss_j",      # motor + inverter loss (the loss map)
    "gear_loss_j",       # gearbox loss
    "battery_loss_j",    # the battery's internal loss R·I²
    "traction_deficit_j",  # wheel energy asked for beyond the motoring limits
)
#: Per-slot counters (int); the last six for MMPEVEM drivetrains: steps at the motoring
#: torque or power limit, at the recuperation torque or power limit, with the loss map
#: undefined, and in which SUMO's MMPEVEM returns NaN (``DrivetrainPower.valid`` false).
COUNT_FIELDS = ("steps", "slip_steps", "teleports", "torque_limit_steps", "power_limit_steps",
                "recuperation_torque_limit_steps", "recuperation_power_limit_steps",
                "loss_map_undefined_steps", "sumo_nan_steps")
#: The drivetrain's accumulators and counters (:data:`ENERGY_FIELDS`, :data:`COUNT_FIELDS`).
DRIVETRAIN_FLOATS = ENERGY_FIELDS[-4:]
DRIVETRAIN_COUNTS = COUNT_FIELDS[-6:]
#: Per-slot state besides the accumulators (float, then int).
STATE_FIELDS = ("charge_wh", "capacity_wh", "initial_charge_wh", "depleted_time_s",
                "depleted_pos_m",
                # the road's elevation under the vehicle, on its climb lane, at its last
                # step seen (NaN: unknown) [m], and its lane position there [m]
                "z_prev_m", "pos_prev_m")
INT_STATE_FIELDS = ("depleted_edge", "edge",
                    # the lane-index piece of its last compiled lookup (a hint; −1: none)
                    "piece",
                    "lane",  # the lane code of its last step seen (−1: unknown)
                    # ... and the lane whose elevation its climbs are taken on: the one it
                    # entered its edge on (roadload.physics.tables.climb_start)
                    "climb_lane")
#: Column order of :attr:`SlotTable.floats` and :attr:`SlotTable.ints`: the fields every
#: counted step updates first (:data:`HOT_FLOATS` floats, two cache lines; :data:`HOT_INTS`
#: ints, one), the others (depletion, MMPEVEM drivetrains, the charge at departure) and
#: padding after them, so that a row of either table spans whole cache lines
#: (:func:`roadload.physics.tables.aligned`) and a step touches only its first lines.
FLOAT_COLUMNS = (
    "battery_j", "traction_j", "regen_j", "aux_j", "friction_brake_j", "wheel_j", "roll_j",
    "grade_j", "aero_j", "inertia_j", "distance_m", "driving_s", "charge_wh", "capacity_wh",
    "z_prev_m", "pos_prev_m",
    "initial_charge_wh", "depleted_time_s", "depleted_pos_m", "motor_loss_j", "gear_loss_j",
    "battery_loss_j", "traction_deficit_j", "climb_not_driven_m")
INT_COLUMNS = ("steps", "slip_steps", "edge", "piece", "lane", "climb_lane",
               "teleports", "depleted_edge", "torque_limit_steps", "power_limit_steps",
               "recuperation_torque_limit_steps", "recuperation_power_limit_steps",
               "loss_map_undefined_steps", "sumo_nan_steps")
HOT_FLOATS, HOT_INTS = 16, 6
#: The fields of a slot's totals, in the reports' order.
TOTAL_FIELDS = ENERGY_FIELDS + STATE_FIELDS[:-2] + COUNT_FIELDS + INT_STATE_FIELDS[:1]
assert sorted(FLOAT_COLUMNS) == sorted(ENERGY_FIELDS + STATE_FIELDS)
assert sorted(INT_COLUMNS) == sorted(COUNT_FIELDS + INT_STATE_FIELDS)
assert (len(FLOAT_COLUMNS) * 8) % 64 == 0 and HOT_FLOATS <= 16 and HOT_INTS <= 8


class SlotTable:
    """Accumulators for vehicles in stable slots.

    Storage: one row per slot in two arrays, :attr:`floats` (columns
    :data:`FLOAT_COLUMNS`) and :attr:`ints` (:data:`INT_COLUMNS`), so that a vehicle's
    numbers share a few cache lines and a slot is opened or copied out in one operation.
    Each column is also an attribute (a view: ``table.battery_j[slots] += ...``).

    Attributes
    ----------
    capacity : int
        Number of slots; grows by doubling.
    active : numpy.ndarray of bool
        Slot in use.
    charge_wh, capacity_wh : numpy.ndarray
        Battery charge now and usable capacity. [Wh]
    depleted : numpy.ndarray of bool
        The battery ran out at some step.
    depleted_time_s, depleted_pos_m : numpy.ndarray
        When and at which lane position it ran out (NaN if never). [s], [m]
    depleted_edge : numpy.ndarray of int
        Edge code where it ran out (−1 if never).
    edge : numpy.ndarray of int
        Edge code the vehicle is accounted on now (−1 before its first counted step).
    piece : numpy.ndarray of int
        The row of the lane index's piece table that the compiled step found under the
        vehicle last (:func:`roadload.physics.kernel.step_account`): where its next
        lookup starts. Only a hint: any value gives the same result.
    """

    #: A freshly opened slot's rows (:attr:`floats`, :attr:`ints`): accumulators and
    #: counters 0, state NaN / −1.
    FRESH_FLOATS = np.array([np.nan if c in STATE_FIELDS else 0.0 for c in FLOAT_COLUMNS])
    FRESH_INTS = np.array([-1 if c in INT_STATE_FIELDS else 0 for c in INT_COLUMNS],
                          dtype=np.int64)

    def __init__(self, capacity: int = 256):
        self.capacity = 0
        self._free: list[int] = []
        self.floats = np.zeros((0, len(FLOAT_COLUMNS)))
        self.ints = np.zeros((0, len(INT_COLUMNS)), dtype=np.int64)
        self.active = np.zeros(0, dtype=bool)
        self.depleted = np.zeros(0, dtype=bool)
        self._grow(max(int(capacity), 1))

    def _grow(self, new_capacity: int) -> None:
        old = self.capacity
        extra = new_capacity - old
        self.floats = aligned(np.concatenate([self.floats,
                                              np.tile(self.FRESH_FLOATS, (extra, 1))]))
        self.ints = aligned(np.concatenate([self.ints, np.tile(self.FRESH_INTS, (extra, 1))]))
        for k, name in enumerate(FLOAT_COLUMNS):
            setattr(self, name, self.floats[:, k])
        for k, name in enumerate(INT_COLUMNS):
            setattr(self, name, self.ints[:, k])
        self.active = np.concatenate([self.active, np.zeros(extra, dtype=bool)])
        self.depleted = np.concatenate([self.depleted, np.zeros(extra, dtype=bool)])
        self._free.extend(range(new_capacity - 1, old - 1, -1))  # pop() takes the lowest
        self.capacity = new_capacity

    def open(self, n: int, capacity_wh, initial_charge_wh) -> np.ndarray:
        """Allocate ``n`` slots for departing vehicles and reset them.

        Parameters
        ----------
        n : int
            Number of vehicles.
        capacity_wh, initial_charge_wh : numeric
            Battery capacity and charge at departure of each vehicle. [Wh]

        Returns
        -------
        numpy.ndarray of int
            The slots, in the order of the vehicles.
        """
        slots = np.array(self.take(n), dtype=np.int64)
        self.reset(slots, capacity_wh, initial_charge_wh)
        return slots

    def take(self, n: int) -> list[int]:
        """Allocate ``n`` free slots (growing the table if needed) without resetting
        them (:meth:`reset` does; :meth:`open` does both)."""
        while len(self._free) < n:
            self._grow(self.capacity * 2)
        free = self._free
        slots = free[len(free) - n:][::-1]
        del free[len(free) - n:]
        return slots

    def reset(self, slots, capacity_wh, initial_charge_wh) -> None:
        """Make ``slots`` fresh, active slots with the given battery (capacity and
        charge at departure per slot). [Wh]"""
        self.floats[slots] = self.FRESH_FLOATS
        self.ints[slots] = self.FRESH_INTS
        self.active[slots] = True
        self.depleted[slots] = False
        self.capacity_wh[slots] = capacity_wh
        self.initial_charge_wh[slots] = initial_charge_wh
        self.charge_wh[slots] = initial_charge_wh

    def close(self, slots) -> dict:
        """Free ``slots`` and return their totals (a dict of arrays, one entry per slot)."""
        slots = np.asarray(slots, dtype=np.int64)
        out = self.snapshot(slots)
        self.active[slots] = False
        self._free.extend(int(s) for s in slots[::-1])
        return out

    def snapshot(self, slots) -> dict:
        """Copy of the totals of ``slots`` (the vehicles keep running)."""
        slots = np.asarray(slots, dtype=np.int64)
        f, i = self.floats[slots], self.ints[slots]
        out = {name: (f[:, FLOAT_COLUMNS.index(name)] if name in FLOAT_COLUMNS
                      else i[:, INT_COLUMNS.index(name)]) for name in TOTAL_FIELDS}
        out["depleted"] = self.depleted[slots]
        return out

    def add_step(self, slots, step: StepResult, dt_s: float) -> None:
        """Add one step's energies of the vehicles in ``slots`` (distinct slots).

        Parameters
        ----------
        slots : numpy.ndarray of int
            Slot of each entry of ``step``.
        step : StepResult
            The step as computed by :func:`roadload.physics.step.evaluate_step`.
        dt_s : float
            Step length. [s]
        """
        b = step.battery
        self.battery_j[slots] += step.battery_j
        self.traction_j[slots] += b.traction_w * dt_s
        self.regen_j[slots] += b.regen_w * dt_s
        self.aux_j[slots] += b.aux_w * dt_s
        self.friction_brake_j[slots] += b.friction_brake_w * dt_s
        self.wheel_j[slots] += step.wheel_j
        self.roll_j[slots] += step.roll_j
        self.grade_j[slots] += step.grade_j
        self.aero_j[slots] += step.aero_j
        self.inertia_j[slots] += step.inertia_j
        self.distance_m[slots] += step.distance_m
        self.driving_s[slots] += dt_s
        self.steps[slots] += 1
        self.slip_steps[slots] += step.traction.slip

    def add_drivetrain(self, slots, d, dt_s: float) -> None:
        """Add one step of MMPEVEM drivetrains (:class:`roadload.physics.drivetrain.DrivetrainPower`
        of the vehicles in ``slots``): the losses [J] and the limit counters. [s]"""
        self.motor_loss_j[slots] += d.motor_loss_w * dt_s
        self.gear_loss_j[slots] += d.gear_loss_w * dt_s
        self.battery_loss_j[slots] += d.battery_loss_w * dt_s
        self.traction_deficit_j[slots] += d.traction_deficit_w * dt_s
        drive = d.motor_w >= 0.0
        self.torque_limit_steps[slots] += d.torque_limited & drive
        self.power_limit_steps[slots] += d.power_limited & drive
        self.recuperation_torque_limit_steps[slots] += d.torque_limited & ~drive
        self.recuperation_power_limit_steps[slots] += d.power_limited & ~drive
        self.loss_map_undefined_steps[slots] += d.map_undefined
        self.sumo_nan_steps[slots] += ~d.valid

    def update_charge(self, slots, battery_j, time_s: float, edge, pos_m) -> np.ndarray:
        """Advance the state of charge and record where batteries run out.

        The charge is clamped to [0, capacity] (:func:`roadload.physics.battery.update_charge`);
        the energy totals are not, so a depleted vehicle keeps counting what it would
        have drawn, and the report flags it with the time and place it ran out.

        Parameters
        ----------
        slots : numpy.ndarray of int
        battery_j : numpy.ndarray
            Net battery energy of the step. [J]
        time_s : float
            Simulation time at the end of the step. [s]
        edge : numpy.ndarray of int
            Edge code of each vehicle.
        pos_m : numpy.ndarray
            Lane position of each vehicle. [m]

        Returns
        -------
        numpy.ndarray of int
            The slots whose battery ran out in this step.
        """
        charge, now = update_charge(self.charge_wh[slots], battery_j, self.capacity_wh[slots])
        self.charge_wh[slots] = charge
        if now.any():
            hit = slots[now]
            first = ~self.depleted[hit]
            hit = hit[first]
            self.depleted[hit] = True
            self.depleted_time_s[hit] = time_s
            self.depleted_edge[hit] = np.asarray(edge)[now][first]
            self.depleted_pos_m[hit] = np.asarray(pos_m, dtype=float)[now][first]
            return hit
        return np.zeros(0, dtype=np.int64)


class EdgeTable:
    """Per-edge totals: traversals, battery and wheel energy, distance, time.

    Attributes (arrays over edge codes)
    -----------------------------------
    traversals : int
        Vehicles that entered the edge (a departure on it counts).
    battery_j, wheel_j : float
        Energy spent on the edge. [J]
    distance_m, time_s : float
        Vehicle distance and vehicle time on the edge. [m], [s]
    """

    #: Columns of :attr:`floats` (one row per edge: one cache line per step's update).
    COLUMNS = ("battery_j", "wheel_j", "distance_m", "time_s")

    def __init__(self, n_edges: int):
        self.n_edges = int(n_edges)
        self.traversals = aligned(np.zeros(self.n_edges, dtype=np.int64))
        self.floats = aligned(np.zeros((self.n_edges, len(self.COLUMNS))))
        for k, name in enumerate(self.COLUMNS):
            setattr(self, name, self.floats[:, k])

    def add_step(self, edge, entered, battery_j, wheel_j, distance_m, dt_s: float) -> None:
        """Add one step for all counted vehicles.

        Parameters
        ----------
        edge : numpy.ndarray of int
            Edge code of each vehicle; entries < 0 are ignored.
        entered : numpy.ndarray of bool
            The vehicle is on this edge for the first step of a traversal.
        battery_j, wheel_j : numpy.ndarray
            Energies of the step. [J]
        distance_m : numpy.ndarray
            Distance of the step. [m]
        dt_s : float
            Step length. [s]
        """
        edge = np.asarray(edge, dtype=np.int64)
        ok = edge >= 0
        if not ok.all():
            edge, entered = edge[ok], np.asarray(entered)[ok]
            battery_j, wheel_j, distance_m = battery_j[ok], wheel_j[ok], distance_m[ok]
        np.add.at(self.battery_j, edge, battery_j)
        np.add.at(self.wheel_j, edge, wheel_j)
        np.add.at(self.distance_m, edge, distance_m)
        np.add.at(self.time_s, edge, dt_s)
        np.add.at(self.traversals, edge[entered], 1)

    def per_traversal_wh(self) -> np.ndarray:
        """Mean battery energy of one traversal; NaN where none. [Wh]"""
        with np.errstate(divide="ignore", invalid="ignore"):
            return np.where(self.traversals > 0,
                            self.battery_j / J_PER_WH / np.maximum(self.traversals, 1), np.nan)

    def wh_per_km(self) -> np.ndarray:
        """Battery energy per vehicle-kilometre; NaN where no distance. [Wh/km]"""
        with np.errstate(divide="ignore", invalid="ignore"):
            return np.where(self.distance_m > 0,
                            self.battery_j / J_PER_WH / (self.distance_m / 1000.0), np.nan)


class EdgeCodes(NamedTuple):
    """Edge accounting codes per lane: internal junction lanes count on the edge before."""

    lane_edge: np.ndarray    # lane code -> edge code
    internal: np.ndarray     # lane code -> bool (a ':' junction lane)


def accounting_edges(lane_code, previous_edge, codes: EdgeCodes):
    """The edge each vehicle's step is booked on, and whether it just entered it.

    A step on an internal junction lane is booked on the normal edge the vehicle came
    from, so that an edge's energy covers the junction passage that follows it (the
    cost a router needs). A vehicle on an unknown lane (code −1) keeps its previous
    edge.

    Parameters
    ----------
    lane_code : numpy.ndarray of int
        Lane code of each vehicle (−1: unknown).
    previous_edge : numpy.ndarray of int
        Edge each vehicle was booked on in its previous counted step (−1: none).
    codes : EdgeCodes

    Returns
    -------
    edge : numpy.ndarray of int
    entered : numpy.ndarray of bool
    """
    lane_code = np.asarray(lane_code, dtype=np.int64)
    known = lane_code >= 0
    c = np.where(known, lane_code, 0)
    if len(codes.lane_edge) == 0:
        edge = np.full(lane_code.shape, -1, dtype=np.int64)
    else:
        keep = ~known | codes.internal[c]
        edge = np.where(keep, previous_edge, codes.lane_edge[c])
    entered = (edge != previous_edge) & (edge >= 0)
    return edge, entered


def wh(joules):
    """J → Wh."""
    return np.asarray(joules, dtype=float) / J_PER_WH


class FinishedStore:
    """Totals of the vehicles that have left, in growable column arrays.

    One row per vehicle: the numeric totals of :meth:`SlotTable.close` in arrays that
    double when full, and the metadata (id, vType, route, times, status) in lists, so a
    long run holds a few hundred bytes per finished vehicle and nothing per step.
    """

    META = ("vehicle_id", "vtype", "route", "depart_s", "arrival_s", "status")

    def __init__(self, capacity: int = 1024):
        self.n = 0
        self._cols: dict[str, np.ndarray] = {}
        self._cap = int(capacity)
        self.meta: dict[str, list] = {k: [] for k in self.META}

    def __len__(self) -> int:
        return self.n

    def add(self, totals: dict, metas: list[dict]) -> None:
        k = len(metas)
        if not k:
            return
        if not self._cols:
            self._cols = {name: np.zeros(self._cap, dtype=np.asarray(v).dtype)
                          for name, v in totals.items()}
        while self.n + k > self._cap:
            self._cap *= 2
            for name, a in self._cols.items():
                b = np.zeros(self._cap, dtype=a.dtype)
                b[:self.n] = a[:self.n]
                self._cols[name] = b
        for name, v in totals.items():
            self._cols[name][self.n:self.n + k] = v
        for m in metas:
            for key in self.META:
                self.meta[key].append(m[key])
        self.n += k

    def totals(self) -> dict:
        """Copies of the numeric columns, one entry per finished vehicle."""
        return {name: a[:self.n].copy() for name, a in self._cols.items()}

    def metas(self) -> list[dict]:
        return [dict(zip(self.META, row)) for row in zip(*(self.meta[k] for k in self.META))]
