"""The step listener's per-step work as compiled loops over vehicles (pure, numba).

:func:`roadload.physics.step.evaluate_step` and the accounting of
:mod:`roadload.physics.accounting` are NumPy functions: about 150 array operations per
step. With 1,000–2,000 vehicles each operation is short, and right after SUMO's own step
(which evicts the caches) each costs 2–4 µs, so together they cost more than SUMO's C++
battery device costs SUMO. This module does the same work in one pass over the vehicles,
compiled with numba:

- :func:`step_account` — the lane-index lookup (grade, curvature, elevation), the climb
  since the previous step, then per vehicle the functions of :mod:`roadload.physics.core`
  (road load, axle loads, step energy, battery power, slip, state of charge), compiled
  from the very same Python functions that the NumPy step runs on arrays
  (:data:`compiled`), for a vehicle of an MMPEVEM vType its drivetrain
  (:func:`roadload.physics.drivetrain.point_functions` and the drivetrain's road-load
  inputs, compiled: one branch per vehicle on the vType's ``mmpevem`` column), and the
  per-vehicle and per-edge accumulators with the depletion record;
- :func:`elevations` (the road's z where vehicles join);
- :func:`compile_functions`, numba applied to plain Python functions of another module
  as they are (what :func:`roadload.sim.loops.load_jit` does to the listener's
  bookkeeping loops, :mod:`roadload.sim.loops`).

The physics has one definition, :mod:`roadload.physics.core`; the tests hold the loops
equal to the NumPy step and accounting (tests/test_fused.py, to 1e-12), which
:class:`roadload.sim.book.EnergyBook` uses for the FCD path. The tables the loops read
have named columns (:mod:`roadload.physics.tables`: ``TYPE_COLUMNS``, ``LANE_COLUMNS``, ``PIECE_COLUMNS``,
:data:`roadload.physics.accounting.FLOAT_COLUMNS` ...), indexed by the constants below.

No simulator here; numba compiles each function on its first call and caches the
machine code next to its source file (or in numba's user-wide cache), so only the first
run after an installation pays the compilation (a few seconds). Runs normally do not
import this module at all: the installation compiles the same functions ahead of time
(:mod:`roadload._build.aot`, loaded by :func:`roadload.sim.loops.load`), and numba at
run time is the fallback and the reference the tests hold that module to.
"""

from __future__ import annotations

import hashlib
import inspect
import types

import numpy as np
from llvmlite import ir
from llvmlite.binding import llvm_version_info
from numba import njit
from numba import types as nb_types
from numba.core import cgutils
from numba.extending import intrinsic

from roadload.physics import accounting, core, drivetrain, limits, tables
from roadload.physics.accounting import (FLOAT_COLUMNS, HOT_FLOATS, HOT_INTS, INT_COLUMNS,
                                         EdgeTable)
from roadload.physics.tables import (  # the tables' columns, compile-time constants
    L_EDGE, L_INTERNAL, L_ROLL_FACTOR, S_ACCEL_FROM_SPEED, S_AUX_BEFORE, S_CROSS, S_DT,
    S_EXACT_CLIMB, S_FLAT, S_G, S_HALF_RHO, S_HEAD, S_ROLL_FACTOR, S_ROLLING_COS,
    S_SUMO_RULE, S_SUMO_SLOPE, T_AREA, T_AUX, T_CD, T_CD_AREA, T_CRR, T_ETA_GEAR,
    T_ETA_PROP, T_ETA_REC, T_FRONT_SHARE, T_GEAR, T_INERTIAL_MASS, T_MAP, T_MASS,
    T_MASS_H_OVER_L, T_MAX_REGEN, T_MMPEVEM, T_MU_PEAK, T_M_MAX, T_M_REC, T_P_MAX, T_P_REC,
    T_RADIUS, T_RES, T_ROLL_MASS, T_THETA, T_VOLT, T_YAW_K)

_JIT = dict(nogil=True, error_model="numpy")

#: :func:`step_account` asks the memory for the rows of the vehicle this many ahead
#: (the slot rows and lane row of the one twice as far ahead, then its piece and edge
#: rows): after SUMO's step those rows are cache misses, which the loop otherwise waits
#: for one after another. Measured on the Berlin city (A/B within one run, numba, the
#: call's time per vehicle): 1 −36 %, 2 −39 to −41 %, 3 −27 %, 4 −29 %, 6 −18 %, 10 −10 %.
PREFETCH_AHEAD = 2


@intrinsic
def _prefetch_at(typingctx, arr, row, offset):
    """Ask for the cache line ``offset`` bytes into row ``row`` of ``arr`` (a 2-d
    C-contiguous array; ``row`` within it): LLVM's ``prefetch`` (read, keep in all cache
    levels). It changes no value (and, a hint, never faults)."""
    sig = nb_types.void(arr, row, offset)

    def codegen(context, builder, signature, args):
        ary = context.make_array(signature.args[0])(context, builder, args[0])
        zero = context.get_constant(nb_types.intp, 0)
        ptr = cgutils.get_item_pointer(context, builder, signature.args[0], ary,
                                       [args[1], zero], wraparound=False, boundscheck=False)
        i8p = ir.PointerType(ir.IntType(8))
        i32 = ir.IntType(32)
        at = builder.gep(builder.bitcast(ptr, i8p), [args[2]])
        # the intrinsic's name carries its pointer type: opaque pointers from LLVM 15
        name = "llvm.prefetch.p0" if llvm_version_info >= (15,) else "llvm.prefetch.p0i8"
        fn = cgutils.get_or_insert_function(
            builder.module, ir.FunctionType(ir.VoidType(), [i8p, i32, i32, i32]), name)
        builder.call(fn, [at, ir.Constant(i32, 0), ir.Constant(i32, 3), ir.Constant(i32, 1)])
        return context.get_dummy_value()

    return sig, codegen


@njit(inline="always")
def _prefetch_row(arr, row):
    """Ask for every cache line of ``arr[row]``: :func:`_prefetch_lines` of the row."""
    _prefetch_lines(arr, row, arr.shape[1] * arr.itemsize)


@njit(inline="always")
def _prefetch_lines(arr, row, nbytes):
    """Ask for the cache lines of the first ``nbytes`` of ``arr[row]``: :func:`_prefetch_at`
    at 64-byte steps and at the last of those bytes."""
    for offset in range(0, nbytes, 64):
        _prefetch_at(arr, row, offset)
    _prefetch_at(arr, row, nbytes - 1)


def _jit(fn, cache: bool = True):
    """numba's ``njit``, its machine code cached beside the function's source file (or in
    numba's user-wide cache directory); where neither can be written (or without
    ``cache``), compiled in each process."""
    try:
        return njit(cache=cache, **_JIT)(fn)
    except RuntimeError:  # numba: "cannot cache function ...: no locator available"
        return njit(cache=False, **_JIT)(fn)


def compile_functions(module, names, uncached=(), **overrides):
    """``numba.njit`` applied to the plain Python functions ``names`` of ``module``
    themselves, as pvlib compiles its ``spa`` module: each is a copy of the Python
    function whose globals name the compiled versions of the others (and ``overrides``:
    global name -> compiled function, for functions of other modules it calls), so a
    compiled function calls compiled ones; the module's functions stay as they are.
    ``uncached``: names compiled in each process (numba's cache does not notice a change
    of a function of another file that they call). Returns a namespace of the compiled
    functions."""
    scope = dict(vars(module))
    scope.update(overrides)
    for name in names:
        fn = getattr(module, name)
        twin = types.FunctionType(fn.__code__, scope, fn.__name__, fn.__defaults__,
                                  fn.__closure__)
        twin.__qualname__, twin.__module__, twin.__doc__ = fn.__qualname__, fn.__module__, fn.__doc__
        scope[name] = _jit(twin, cache=name not in uncached)
    return types.SimpleNamespace(**{name: scope[name] for name in names})


#: The compiled functions of :mod:`roadload.physics.core` (``compiled.road_load`` ...).
compiled = compile_functions(core, core.FUNCTIONS)
_kinematics, _road_load, _axle_loads = compiled.kinematics, compiled.road_load, compiled.axle_loads
_step_energy, _battery_flows = compiled.step_energy, compiled.battery_flows
_slips, _charge_after = compiled.slips, compiled.charge_after
#: The MMPEVEM drivetrain of one vehicle (:func:`roadload.physics.drivetrain.point_functions`,
#: the scalar twin of :func:`roadload.physics.drivetrain.drivetrain_power`) and the two
#: road-load inputs it takes, compiled from the functions the NumPy step runs on arrays.
_loss_at, _drive_point = drivetrain.point_functions(_jit)
_sumo_traction_parts = _jit(drivetrain.sumo_traction_parts)
_wheel_input = _jit(drivetrain.wheel_input)
#: The drivetrain limits of one vehicle (:func:`roadload.physics.limits.accel_cap` and the
#: check it uses), for :func:`roadload.sim.loops.drivetrain_caps`.
limits_compiled = compile_functions(limits, ("_demand", "_ok", "accel_cap"))

#: A digest of the source of the modules whose functions and constants :func:`step_account`
#: compiles in (:mod:`roadload.physics.core`, :mod:`~roadload.physics.drivetrain`,
#: :mod:`~roadload.physics.tables`, :mod:`~roadload.physics.accounting`). The loop closes
#: over it, so that numba's cache key for it (its bytecode and its closure's values)
#: changes with them: numba cannot see that machine code it cached for this file
#: inlines functions of another file.
CORE_DIGEST = hashlib.sha256("".join(inspect.getsource(m) for m in (
    core, drivetrain, tables, accounting)).encode()).hexdigest()

# columns of roadload.physics.accounting.SlotTable's per-slot rows (compile-time constants)
(_BATTERY, _TRACTION, _REGEN, _AUX, _FRICTION, _WHEEL, _ROLL, _GRADE, _AERO, _INERTIA,
 _DISTANCE, _DRIVING, _CHARGE, _CAPACITY, _INITIAL, _DEPL_TIME, _DEPL_POS, _Z_PREV) = (
    FLOAT_COLUMNS.index(c) for c in (
        "battery_j", "traction_j", "regen_j", "aux_j", "friction_brake_j", "wheel_j",
        "roll_j", "grade_j", "aero_j", "inertia_j", "distance_m", "driving_s",
        "charge_wh", "capacity_wh", "initial_charge_wh", "depleted_time_s",
        "depleted_pos_m", "z_prev_m"))
_POS_PREV, _NOT_DRIVEN = (FLOAT_COLUMNS.index(c) for c in ("pos_prev_m", "climb_not_driven_m"))
(_MOTOR_LOSS, _GEAR_LOSS, _BATTERY_LOSS, _DEFICIT) = (FLOAT_COLUMNS.index(c) for c in (
    "motor_loss_j", "gear_loss_j", "battery_loss_j", "traction_deficit_j"))
_STEPS, _SLIPS, _DEPL_EDGE, _EDGE, _PIECE, _LANE, _CLIMB_LANE = (
    INT_COLUMNS.index(c) for c in ("steps", "slip_steps", "depleted_edge", "edge", "piece",
                                   "lane", "climb_lane"))
_TORQUE_LIM, _POWER_LIM, _REC_TORQUE_LIM, _REC_POWER_LIM, _MAP_UNDEF, _SUMO_NAN = (
    INT_COLUMNS.index(c) for c in (
        "torque_limit_steps", "power_limit_steps", "recuperation_torque_limit_steps",
        "recuperation_power_limit_steps", "loss_map_undefined_steps", "sumo_nan_steps"))
# the bytes of a slot row that every counted step reads and writes (the first)
_HOT_FLOAT_BYTES, _HOT_INT_BYTES = 8 * HOT_FLOATS, 8 * HOT_INTS
# columns of roadload.physics.accounting.EdgeTable's per-edge rows
_E_BATTERY, _E_WHEEL, _E_DISTANCE, _E_TIME = (EdgeTable.COLUMNS.index(c) for c in (
    "battery_j", "wheel_j", "distance_m", "time_s"))


#: :func:`roadload.physics.tables.road_at` compiled: the road under one vehicle.
#: ... and :func:`roadload.physics.tables.climb_start` (which calls it): where a step's
#: climb starts.
_road_tables = compile_functions(tables, ("road_at", "climb_start"))
road_at = _road_at = _road_tables.road_at
_climb_start = _road_tables.climb_start


@_jit
def elevations(code, pos, lanes, pieces, out):
    """Road elevation at each (lane code, lane position) into ``out`` (NaN: unknown). [m]"""
    for i in range(code.shape[0]):
        out[i] = _road_at(code[i], pos[i], lanes, pieces, -1)[3]


def _step_account(digest=CORE_DIGEST):
    def step_account(
            # the step: its vehicles (the first n_vehicles entries of the per-vehicle
            # arrays), its time [s]; their speed, acceleration, speed at the last step,
            # lane code, lane position, slot and vType
            n_vehicles, time_s, speed, accel, last_speed, code, pos, slots, vtype,
            # SUMO's slope as sin and cos; the head and cross wind [m/s]
            sin_in, cos_in, head, cross,
            # the settings (tables.STEP_COLUMNS, tables.step_settings)
            settings,
            # the vTypes' parameters (tables.type_columns, TYPE_COLUMNS) and the
            # MMPEVEM loss maps (roadload.physics.drivetrain.MapStack's arrays)
            tp, drive_code, map_n, map_n_len, map_m, map_m_len, map_loss,
            # the lanes and the lane index's pieces (tables.lane_rows, tables.piece_rows),
            # and each lane's single successor (−1: none or several)
            lanes, pieces, successor,
            # per slot: roadload.physics.accounting.SlotTable's rows (with the elevation
            # at the previous step)
            sf, si, depleted,
            # per edge: roadload.physics.accounting.EdgeTable's rows and traversals
            ef, e_traversals,
            # outputs: the climb of each vehicle, the slots whose battery ran out
            climb_out, hits):
        """One listener step for all vehicles: what
        :meth:`roadload.sim.book.EnergyBook.account` does with
        :func:`roadload.physics.step.evaluate_step` and the accounting tables, with the
        same functions of :mod:`roadload.physics.core`, compiled, per vehicle.

        Units as in those functions: speeds m/s, accelerations m/s², lane positions m,
        times s, energies J (charge Wh), forces N. The vehicles are the first
        ``n_vehicles`` entries of the per-vehicle arrays (which may be longer: the
        listener's whole columns and buffers). ``settings`` holds the scalars by name
        (:data:`roadload.physics.tables.STEP_COLUMNS`). ``accel`` is not read with
        ``accel_from_speed`` (then a = (v − v_last)/Δt and ``last_speed`` becomes v),
        ``head`` and ``cross`` only with ``head_wind`` / ``cross_wind``, ``sin_in`` and
        ``cos_in`` only with ``sumo_slope``. Accumulates into the
        per-slot and per-edge arrays in place, writes each vehicle's climb Δz [m] (NaN
        when not booked exactly) into ``climb_out`` and returns the number of slots
        written to ``hits`` (batteries that ran out in this step).
        """
        digest  # noqa: B018 (numba's cache key: see CORE_DIGEST)
        dt = settings[S_DT]
        g = settings[S_G]
        half_rho = settings[S_HALF_RHO]
        rolling_cos = settings[S_ROLLING_COS] != 0.0
        rule_sumo = settings[S_SUMO_RULE] != 0.0
        aux_before = settings[S_AUX_BEFORE] != 0.0
        have_roll_factor = settings[S_ROLL_FACTOR] != 0.0
        exact_climb = settings[S_EXACT_CLIMB] != 0.0
        grade_given = settings[S_SUMO_SLOPE] != 0.0
        accel_from_speed = settings[S_ACCEL_FROM_SPEED] != 0.0
        flat = settings[S_FLAT] != 0.0
        have_head = settings[S_HEAD] != 0.0
        have_cross = settings[S_CROSS] != 0.0
        n_hits = 0
        n_lanes = lanes.shape[0]
        for i in range(n_vehicles):
            # the rows of the vehicles ahead, fetched while this one is computed: the
            # slot and lane rows 2·PREFETCH_AHEAD vehicles ahead, then (read from those
            # rows, in the cache by now) the piece and edge rows PREFETCH_AHEAD ahead
            far = i + 2 * PREFETCH_AHEAD
            if far < n_vehicles:  # (of the slot rows the fields a step updates)
                _prefetch_lines(sf, slots[far], _HOT_FLOAT_BYTES)
                _prefetch_lines(si, slots[far], _HOT_INT_BYTES)
                if 0 <= code[far] < n_lanes:
                    _prefetch_row(lanes, code[far])
            near = i + PREFETCH_AHEAD
            if near < n_vehicles:
                hint = si[slots[near], _PIECE]
                if 0 <= hint < pieces.shape[0]:
                    _prefetch_row(pieces, hint)
                if 0 <= code[near] < n_lanes:
                    edge_near = np.int64(lanes[code[near], L_EDGE])
                    if 0 <= edge_near < ef.shape[0]:
                        _prefetch_row(ef, edge_near)
            s = slots[i]
            t = vtype[i]
            v_end = speed[i]
            if accel_from_speed:
                a_in = (v_end - last_speed[i]) / dt
                last_speed[i] = v_end
            else:
                a_in = accel[i]
            v, a, v_prev = _kinematics(v_end, a_in, dt, rule_sumo)
            c = code[i]
            # the road under the front bumper
            if flat:
                sg, cg, kappa, z = 0.0, 1.0, 0.0, np.nan
            else:
                sg, cg, kappa, z, piece = _road_at(c, pos[i], lanes, pieces, si[s, _PIECE])
                si[s, _PIECE] = piece
            if grade_given:
                sg = sin_in[i]
                cg = cos_in[i]
            climb = np.nan
            if exact_climb:  # m·g·Δz on the vehicle's climb lane (tables.climb_start)
                z_from = sf[s, _Z_PREV]
                cl = si[s, _CLIMB_LANE]
                if not (0 <= c < n_lanes and 0 <= cl < n_lanes
                        and lanes[c, L_EDGE] == lanes[cl, L_EDGE]):  # a new edge
                    z_from, cl = _climb_start(c, pos[i], si[s, _LANE], sf[s, _POS_PREV],
                                              z_from, cl, lanes, pieces, successor)
                    jump = z_from - sf[s, _Z_PREV]
                    if jump == jump:  # (not NaN) the height not driven
                        sf[s, _NOT_DRIVEN] += jump
                    si[s, _CLIMB_LANE] = cl
                z_climb = z
                if cl != c:
                    z_climb = _road_at(cl, pos[i], lanes, pieces, -1)[3]
                climb = z_climb - z_from
                sf[s, _Z_PREV] = z_climb
                sf[s, _POS_PREV] = pos[i]
                si[s, _LANE] = c
                if not np.isfinite(climb):  # no elevation before or now: the step's grade
                    climb = (sg * v) * dt
            climb_out[i] = climb
            # the vehicle's parameters (μ·m times the surface's factor)
            roll_mass = tp[t, T_ROLL_MASS]
            if have_roll_factor and c >= 0:
                roll_mass = roll_mass * lanes[c, L_ROLL_FACTOR]
            mass = tp[t, T_MASS]
            inertial_mass = tp[t, T_INERTIAL_MASS]
            # forces, axle loads, energy, battery, slip (roadload.physics.core)
            roll, grade, aero, inertia, total, wheel_power, g_sin = _road_load(
                v, a, sg, cg, roll_mass, mass, half_rho * tp[t, T_CD_AREA], inertial_mass,
                tp[t, T_YAW_K], head[i] if have_head else 0.0,
                cross[i] if have_cross else 0.0, g, rolling_cos, have_head, have_cross)
            front, rear = _axle_loads(v, a, cg, g_sin, kappa, mass, tp[t, T_FRONT_SHARE],
                                      tp[t, T_MASS_H_OVER_L], g)
            vdt, e_wheel, mean_power, e_inertia, e_grade = _step_energy(
                v_end, v, v_prev, dt, total, grade, inertia, wheel_power, mass,
                inertial_mass, climb, g, rule_sumo, exact_climb)
            aux = tp[t, T_AUX]
            e_roll, e_aero = roll * vdt, aero * vdt
            p_battery, p_traction, p_regen, friction = _battery_flows(
                mean_power, aux, tp[t, T_ETA_PROP], tp[t, T_ETA_REC], tp[t, T_MAX_REGEN],
                aux_before)
            if tp[t, T_MMPEVEM] != 0.0:  # the MMPEVEM drivetrain (book.EnergyBook._drivetrain)
                if rule_sumo:
                    f_in, f_gr, f_rr, f_d, v_w = _sumo_traction_parts(
                        v_end, a, sg, cg, dt, mass, tp[t, T_RADIUS], tp[t, T_THETA],
                        tp[t, T_CRR], tp[t, T_CD], tp[t, T_AREA])
                    f_w = f_in + f_gr + f_rr + f_d
                    # the wheel columns are those of this road load, so that the split
                    # adds up to the battery energy (book.EnergyBook._sumo_wheel_split)
                    w_dt = v_w * dt
                    e_roll, e_grade, e_aero = f_rr * w_dt, f_gr * w_dt, f_d * w_dt
                    e_inertia, e_wheel = f_in * w_dt, f_w * w_dt
                    total = f_w  # (the force the wheels pass: slip)
                else:
                    f_w, v_w = _wheel_input(v, e_wheel, total, dt)
                k = int(tp[t, T_MAP])
                (cell, _, p_motor, motor_loss, gear_loss, battery_loss, friction, deficit, _,
                 _, t_lim, p_lim, undefined, ok) = _drive_point(
                    f_w, v_w, map_n[k], map_n_len[k], map_m[k], map_m_len[k], map_loss[k],
                    tp[t, T_RADIUS], tp[t, T_GEAR], tp[t, T_ETA_GEAR], tp[t, T_M_MAX],
                    tp[t, T_P_MAX], tp[t, T_M_REC], tp[t, T_P_REC], tp[t, T_RES],
                    tp[t, T_VOLT], aux)
                p_battery = cell
                net = cell - aux
                p_traction = max(net, 0.0)
                p_regen = max(-net, 0.0)
                sf[s, _MOTOR_LOSS] += motor_loss * dt
                sf[s, _GEAR_LOSS] += gear_loss * dt
                sf[s, _BATTERY_LOSS] += battery_loss * dt
                sf[s, _DEFICIT] += deficit * dt
                if p_motor >= 0.0:
                    si[s, _TORQUE_LIM] += int(t_lim)
                    si[s, _POWER_LIM] += int(p_lim)
                else:
                    si[s, _REC_TORQUE_LIM] += int(t_lim)
                    si[s, _REC_POWER_LIM] += int(p_lim)
                si[s, _MAP_UNDEF] += int(undefined)
                si[s, _SUMO_NAN] += 1 - int(ok)
            e_battery = p_battery * dt
            slip = _slips(total, front, rear, drive_code[t], tp[t, T_MU_PEAK])
            # per vehicle (roadload.physics.accounting.SlotTable.add_step)
            sf[s, _BATTERY] += e_battery
            sf[s, _TRACTION] += p_traction * dt
            sf[s, _REGEN] += p_regen * dt
            sf[s, _AUX] += aux * dt
            sf[s, _FRICTION] += friction * dt
            sf[s, _WHEEL] += e_wheel
            sf[s, _ROLL] += e_roll
            sf[s, _GRADE] += e_grade
            sf[s, _AERO] += e_aero
            sf[s, _INERTIA] += e_inertia
            sf[s, _DISTANCE] += vdt
            sf[s, _DRIVING] += dt
            si[s, _STEPS] += 1
            if slip:
                si[s, _SLIPS] += 1
            # the edge the step is booked on (roadload.physics.accounting.accounting_edges)
            prev = si[s, _EDGE]
            if n_lanes == 0:
                edge = -1
            elif c < 0 or lanes[c, L_INTERNAL] != 0.0:
                edge = prev
            else:
                edge = np.int64(lanes[c, L_EDGE])
            si[s, _EDGE] = edge
            if edge >= 0:  # roadload.physics.accounting.EdgeTable.add_step
                ef[edge, _E_BATTERY] += e_battery
                ef[edge, _E_WHEEL] += e_wheel
                ef[edge, _E_DISTANCE] += vdt
                ef[edge, _E_TIME] += dt
                if edge != prev:
                    e_traversals[edge] += 1
            # state of charge (roadload.physics.accounting.SlotTable.update_charge)
            charge, ran_out = _charge_after(sf[s, _CHARGE], e_battery, sf[s, _CAPACITY])
            if ran_out and not depleted[s]:
                depleted[s] = True
                sf[s, _DEPL_TIME] = time_s
                si[s, _DEPL_EDGE] = edge
                sf[s, _DEPL_POS] = pos[i]
                hits[n_hits] = s
                n_hits += 1
            sf[s, _CHARGE] = charge
        return n_hits
    return step_account


step_account = _jit(_step_account())

