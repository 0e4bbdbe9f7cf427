"""The step listener's bookkeeping loops, and the loader of every compiled loop.

The loops here are plain Python over arrays (no numba import), written so that numba
compiles them as they are: the lane tracking of ``lane_reads="on-change"``
(:func:`advance_positions`, :func:`strays`, :func:`check_rereads`), the compute set's
rows (:func:`move_rows`), the departures (:func:`open_join`), the FCD replay's row
flags (:func:`fcd_row_flags`) and the drivetrain limiter's two passes
(:func:`drivetrain_screen`, :func:`drivetrain_caps`, on
:func:`roadload.physics.limits.accel_cap`). Each rule is written once, here:

- :class:`roadload.sim.listener.CompiledStepper` runs them compiled (:func:`load`);
- :class:`roadload.sim.listener.NumpyStepper` (``fused=False``, or no compiled loops
  at all) runs the very same functions uncompiled (:data:`PLAIN`, as pvlib runs its
  ``spa`` module without numba), so the two steppers cannot disagree on a rule.

:func:`load` gives these loops together with :func:`roadload.physics.kernel.step_account`
and :func:`~roadload.physics.kernel.elevations` (the step's physics and accounting):

- the ahead-of-time module ``roadload.sim._kernel_aot`` (built at installation by
  :mod:`roadload._build.aot` with ``numba.pycc``: no numba and no LLVM in a run), when
  it was built from the code installed now (:func:`file_digest`, else
  :func:`code_digest`: a change of a docstring or a comment keeps the module);
- else numba's just-in-time functions (:func:`load_jit`, an INFO line says why);
- else ImportError (the listener then runs the NumPy step).

``ROADLOAD_KERNEL`` chooses: ``auto`` (default, the order above), ``aot`` (the
ahead-of-time module or ImportError), ``jit`` (numba's, even when the module is there;
the tests hold the two equal to the last bit).
"""

from __future__ import annotations

import ast
import functools
import hashlib
import logging
import os
import sys
import types
from pathlib import Path

import numpy as np

from roadload.physics.accounting import FLOAT_COLUMNS, INT_COLUMNS
from roadload.physics.limits import _ok, accel_cap
from roadload.physics.tables import road_at

log = logging.getLogger(__name__)

#: The ahead-of-time module (in this package).
MODULE = "_kernel_aot"

# C-contiguous arrays, as the listener and the book pass them (and numba's own compilation
# of the same calls sees them)
_F1, _F2, _F3 = "float64[::1]", "float64[:, ::1]", "float64[:, :, ::1]"
_I1, _I2, _I8, _B1 = "int64[::1]", "int64[:, ::1]", "int8[::1]", "boolean[::1]"

#: name -> (result, argument types) of each exported loop; see the loops' docstrings in
#: :mod:`roadload.physics.kernel` and :mod:`roadload.sim.loops` for what the arguments are.
SIGNATURES = {
    "step_account": ("int64", [
        # n_vehicles, time_s, speed, accel, last_speed, code, pos, slots, vtype
        "int64", "float64", _F1, _F1, _F1, _I1, _F1, _I1, _I1,
        # sin_in, cos_in, head, cross, settings
        _F1, _F1, _F1, _F1, _F1,
        # tp, drive_code, map_n, map_n_len, map_m, map_m_len, map_loss
        _F2, _I8, _F2, _I1, _F2, _I1, _F3,
        # lanes, pieces, successor, sf, si, depleted, ef, e_traversals, climb_out, hits
        _F2, _F2, _I1, _F2, _I2, _B1, _F2, _I1, _F1, _I1]),
    "elevations": ("void", [_I1, _F1, _F2, _F2, _F1]),
    "advance_positions": ("UniTuple(int64, 4)", [
        # pos, speed, dt, code, lane_end, successor, lane_length, end_by_code
        _F1, _F1, "float64", _I1, _F1, _I1, _F1, _F1,
        # ahead, vtype, accel
        _B1, _I1, _F1,
        # first_check, every, traced, have_traced, out, out_check, out_ahead
        "int64", "int64", _B1, "boolean", _I1, _I1, _I1]),
    "strays": ("int64", [_I1, _F1, _F1, "float64", _I1]),
    "check_rereads": ("boolean", [_I1, _I1, _F1, _F1, _I1, _F1, _I1, _F1, "float64",
                                  "float64"]),
    "move_rows": ("void", [_I1, _I1, _I1, _I1, _F1, _B1, _I1, _F1, _F1]),
    "open_join": ("void", [
        # n_new, slots, tix, n0
        "int64", _I1, _I1, "int64",
        # sf, si, active, depleted, fresh_f, fresh_i, capacity_wh, initial_wh, slot_type
        _F2, _I2, _B1, _B1, _F1, _I1, _F1, _F1, _I1,
        # cs_slot, cs_vtype, cs_traced, cs_code, cs_pos, cs_end, end_by_code
        _I1, _I1, _B1, _I1, _F1, _F1, _F1,
        # seen, lanes, pieces
        "boolean", _F2, _F2]),
    "fcd_row_flags": ("void", [_I1, _F1, _F1, _F1, _F1, _F1, "boolean", "float64", "float64",
                               "int64", _B1, _B1]),
    "drivetrain_screen": ("UniTuple(int64, 2)", [
        # vtype, speed, code, pos, types, edge_steep, edge_after, edge_length, lane_factor,
        _I1, _F1, _I1, _F1, _F2, _F1, _F1, _F1, _F1,
        # dt, g, exact_climb, out_rows, out_lanes
        "float64", "float64", "boolean", _I1, _I1]),
    "drivetrain_caps": ("UniTuple(int64, 2)", [
        # rows, vtype, speed, code, pos, have_pos, types, lane_steep, lane_factor,
        _I1, _I1, _F1, _I1, _F1, "boolean", _F2, _F1, _F1,
        # lane_length, lane_after, lanes, pieces, dt, g, exact_climb, out_rows, out_a,
        _F1, _F1, _F2, _F2, "float64", "float64", "boolean", _I1, _F1,
        # out_lanes
        _I1]),
}
#: The loops of this module that :func:`load` compiles ...
FUNCTIONS = ("advance_positions", "strays", "check_rereads", "move_rows", "open_join",
             "fcd_row_flags", "drivetrain_screen", "drivetrain_caps")
#: ... and those of :mod:`roadload.physics.kernel` it gives with them.
KERNEL_FUNCTIONS = ("step_account", "elevations")

# columns of roadload.physics.accounting.SlotTable's rows that open_join sets
_CHARGE, _CAPACITY, _INITIAL, _Z_PREV, _POS_PREV = (FLOAT_COLUMNS.index(c) for c in (
    "charge_wh", "capacity_wh", "initial_charge_wh", "z_prev_m", "pos_prev_m"))
_LANE, _CLIMB_LANE = INT_COLUMNS.index("lane"), INT_COLUMNS.index("climb_lane")


def advance_positions(pos, speed, dt, code, lane_end, successor, lane_length, end_by_code,
                      ahead, vtype, accel, first_check, every, traced, have_traced, out,
                      out_check, out_ahead):
    """Advance the lane positions by v·Δt (SUMO's Euler update), move the vehicles that
    crossed into a lane that can only be the next one, and list those whose lane must be
    read again.

    A vehicle whose position passed the end of its lane (``pos > lane_length[c]``, the
    test of SUMO's ``MSVehicle::executeMove``) while its lane has a single successor
    (``successor[c] >= 0``: every junction lane, and a road lane with one connection) is
    on that successor at ``pos − lane_length[c]`` (SUMO subtracts the same length), unless
    that is past the successor's end too. The lane and position of the other vehicles
    within reach of their lane's end (``pos >= lane_end``) and of the traced ones are
    read again (``out``), and on a lane marked ``ahead`` (one of several of its edge)
    also of a vehicle that can reach ``lane_end`` in the next step (at most
    (v + a·Δt)·Δt further, ``a`` its vType's ``accel``: SUMO's largest speed gain): a
    lane change it made on that edge is then seen before it leaves the edge, so that
    its height is not taken for a climb (:func:`roadload.physics.tables.climb_start`)
    and the vehicle is followed onto the lane it takes next. Of these only the lane is
    read (``out_ahead``: the position is the advanced one).
    Of every ``every``-th from ``first_check`` the position is checked (``out_check``).
    ``code``, ``pos``, ``lane_end`` and ``vtype`` are per vehicle; ``successor``,
    ``lane_length``, ``end_by_code`` and ``ahead`` per lane code (``end_by_code`` has a
    last entry for code −1), ``accel`` per vType index. Returns (entries written to
    ``out``, to ``out_check``, vehicles moved on, entries written to ``out_ahead``).
    [m], [m/s], [s], [m/s²]"""
    k = 0
    k_check = 0
    n_moved = 0
    k_ahead = 0
    n_lanes = successor.shape[0]
    for i in range(pos.shape[0]):
        p = pos[i] + speed[i] * dt
        pos[i] = p
        read = have_traced and traced[i]
        if p >= lane_end[i]:
            c = code[i]
            nxt = successor[c] if 0 <= c < n_lanes else -1
            if nxt >= 0 and p > lane_length[c] and p - lane_length[c] < end_by_code[nxt]:
                code[i] = nxt
                pos[i] = p - lane_length[c]
                lane_end[i] = end_by_code[nxt]
                n_moved += 1
            else:
                read = True
        c = code[i]
        if read:
            out[k] = i
            k += 1
        elif (0 <= c < n_lanes and ahead[c]  # (also on the lane it was moved on to)
              and pos[i] + (speed[i] + accel[vtype[i]] * dt) * dt >= lane_end[i]):
            out_ahead[k_ahead] = i
            k_ahead += 1
        elif i >= first_check and (i - first_check) % every == 0:
            out_check[k_check] = i
            k_check += 1
    return k, k_check, n_moved, k_ahead


def strays(idx, read_pos, pos, tol, out):
    """Of the vehicles ``idx``, those whose read position differs from the advanced one
    ``pos[idx]`` by more than ``tol`` (into ``out``; returns how many). [m]"""
    k = 0
    for j in range(idx.shape[0]):
        if abs(read_pos[j] - pos[idx[j]]) > tol:
            out[k] = idx[j]
            k += 1
    return k


def check_rereads(idx, code, pos, lane_end, read_code, read_pos, code_edge, end_by_code,
                  margin, tol):
    """Store the lanes and positions re-read for the vehicles ``idx`` if they are what
    SUMO's update allows: on the same edge (the same lane or sideways) the advanced
    position itself, on a new edge the advanced position less at least the old edge's
    shortest lane (the vehicle crossed its end; unknown lanes are not checked).
    ``code``, ``pos`` and ``lane_end`` are per vehicle, ``code_edge`` and ``end_by_code``
    per lane code (their last entry for an unknown lane, code −1). Returns False,
    storing nothing, if a vehicle moved otherwise. [m]"""
    last = end_by_code.shape[0] - 1
    for k in range(idx.shape[0]):
        i = idx[k]
        c, rc = code[i], read_code[k]
        if c < 0 or rc < 0:
            continue
        if code_edge[c] == code_edge[rc]:
            if abs(read_pos[k] - pos[i]) > tol:
                return False
        elif read_pos[k] > pos[i] - (end_by_code[c] + margin) + tol:
            return False
    for k in range(idx.shape[0]):
        i = idx[k]
        rc = read_code[k]
        code[i] = rc
        pos[i] = read_pos[k]
        lane_end[i] = end_by_code[rc] if rc >= 0 else end_by_code[last]
    return True


def move_rows(holes, src, slot, vtype, last_speed, traced, lane_code, lane_pos, lane_end):
    """``a[holes] = a[src]`` for each column of the listener's compute set (one pass
    instead of one NumPy call per column)."""
    for k in range(holes.shape[0]):
        h, j = holes[k], src[k]
        slot[h] = slot[j]
        vtype[h] = vtype[j]
        last_speed[h] = last_speed[j]
        traced[h] = traced[j]
        lane_code[h] = lane_code[j]
        lane_pos[h] = lane_pos[j]
        lane_end[h] = lane_end[j]


def open_join(n_new, slots, tix, n0,
              sf, si, active, depleted, fresh_f, fresh_i, capacity_wh, initial_wh, slot_type,
              cs_slot, cs_vtype, cs_traced, cs_code, cs_pos, cs_end, end_by_code,
              seen, lanes, pieces):
    """Departed vehicles (the first ``n_new`` entries of ``slots`` and ``tix``), in one
    pass: each slot's rows made fresh with its vType's
    battery (:meth:`roadload.physics.accounting.SlotTable.reset`), and its row ``n0 + k``
    of the listener's compute set, where the reader has written its lane code, lane
    position and speed, completed (``_ComputeSet.add``: slot, vType, no trace
    flag, and the position from which its lane is read again, ``end_by_code[code]``)
    and, with ``seen``, the road's elevation under it kept as the start of its first
    counted climb, with its lane and position, also its climb lane
    (:meth:`roadload.sim.book.EnergyBook.seen_at`). Battery [Wh], lane positions [m]."""
    for k in range(n_new):
        s = slots[k]
        t = tix[k]
        for c in range(sf.shape[1]):
            sf[s, c] = fresh_f[c]
        for c in range(si.shape[1]):
            si[s, c] = fresh_i[c]
        active[s] = True
        depleted[s] = False
        sf[s, _CAPACITY] = capacity_wh[t]
        sf[s, _INITIAL] = initial_wh[t]
        sf[s, _CHARGE] = initial_wh[t]
        slot_type[s] = t
        j = n0 + k
        c = cs_code[j]
        cs_slot[j] = s
        cs_vtype[j] = t
        cs_traced[j] = False
        cs_end[j] = end_by_code[c]  # an unknown lane (−1): the last entry
        if seen:
            sf[s, _Z_PREV] = road_at(c, cs_pos[j], lanes, pieces, -1)[3]
            sf[s, _POS_PREV] = cs_pos[j]
            si[s, _LANE] = si[s, _CLIMB_LANE] = c


def fcd_row_flags(code, t, x, y, v, a, have_xy, dt, slack, n_codes, first, tele):
    """Per row of time-ordered FCD: the first row of its vehicle, and a teleport (a gap in
    its rows, or, with ``have_xy``, a jump farther than its speed allows) — what
    :func:`roadload.sim.fcd.row_flags` computes with arrays, in one pass: each row
    against its vehicle's previous row (``code``: the vehicles' codes 0 .. ``n_codes``
    − 1). Times [s], x/y [m], speed [m/s], acceleration [m/s²], ``slack`` [m]."""
    last = np.full(n_codes, -1, dtype=np.int64)
    for i in range(code.shape[0]):
        c = code[i]
        j = last[c]
        last[c] = i
        if j < 0:
            first[i] = True
            tele[i] = False
            continue
        first[i] = False
        gap = t[i] - t[j] > 1.5 * dt
        jump = False
        if have_xy and not gap:  # (speeds and accelerations are numbers: read_fcd)
            vmax = max(v[i], v[i] - a[i] * dt)
            jump = np.hypot(x[i] - x[j], y[i] - y[j]) > vmax * dt * 1.05 + slack
        tele[i] = gap or jump


#: Columns of the limiter's per-vType table (:func:`drivetrain_caps`'s ``types``): whether
#: the vType has limits, F_max [N], P_max [W] (both with the margin), m [kg], m_i [kg],
#: c_rr [-], ½ρc_dA [kg/m], SUMO's accel [m/s²], length [m].
CAP_COLUMNS = ("has", "f_max", "p_max", "mass", "m_i", "c_rr", "k", "ceiling", "length")
_C_HAS, _C_FMAX, _C_PMAX, _C_MASS, _C_MI, _C_CRR, _C_K, _C_TOP, _C_LEN = range(len(CAP_COLUMNS))
#: :func:`drivetrain_screen` looks past the end of an edge's lanes from this far before the
#: end of its shortest lane on (the listener's followed lane positions are SUMO's to
#: :data:`roadload.sim.listener.LANE_POS_TOLERANCE_M`). [m]
SCREEN_MARGIN_M = 0.01


def drivetrain_screen(vtype, speed, code, pos, types, edge_steep, edge_after, edge_length,
                      lane_factor, dt, g, exact_climb, out_rows, out_lanes):
    """The drivetrain limiter's first pass (:class:`roadload.sim.limits.DrivetrainLimiter`):
    of the vehicles of a vType with limits (``types``, rows of :data:`CAP_COLUMNS`),
    those whose drivetrain could not give SUMO's ``accel`` over the next step on the
    steepest grade of any lane of their edge (``edge_steep``) and, where their front
    can come within :data:`SCREEN_MARGIN_M` of the end of its shortest lane
    (``edge_length``), past the end of any of them (``edge_after``), into
    ``out_rows``. Only the edge of the lane code is used, and the lane position
    ``pos`` with that margin: so the pass holds for the lane and place the listener
    follows a vehicle on between lane ends as for those SUMO has. A vehicle whose
    ``edge_after`` is needed and NaN (not known yet) is left out and its lane written
    to ``out_lanes``: the caller asks SUMO and runs the pass again. Per lane code (a last
    entry for −1, an unknown lane): the ``edge_*`` arrays of the lane's edge and
    ``lane_factor`` (the surface's rolling factor). Returns (vehicles written, lanes
    unknown). [m/s], [m], [s], [m/s²]"""
    n_lanes = edge_steep.shape[0] - 1
    n = 0
    n_unknown = 0
    h = 0.5 * dt
    for i in range(vtype.shape[0]):
        t = vtype[i]
        if types[t, _C_HAS] == 0.0:
            continue
        c = code[i]
        lane = c if 0 <= c < n_lanes else n_lanes
        top = types[t, _C_TOP]
        s = edge_steep[lane]
        if pos[i] + (speed[i] + top * dt) * dt > edge_length[lane] - SCREEN_MARGIN_M:
            after = edge_after[lane]
            if np.isnan(after):
                out_lanes[n_unknown] = lane
                n_unknown += 1
                continue
            s = max(s, after)
        mg = types[t, _C_MASS] * g
        if not _ok(top, speed[i], h, types[t, _C_MI], mg * s,
                   mg * types[t, _C_CRR] * lane_factor[lane] * np.sqrt(1.0 - s * s),
                   types[t, _C_K], types[t, _C_FMAX], types[t, _C_PMAX], exact_climb):
            out_rows[n] = i
            n += 1
    return n, n_unknown


def drivetrain_caps(rows, vtype, speed, code, pos, have_pos, types, lane_steep, lane_factor,
                    lane_length, lane_after, lanes, pieces, dt, g, exact_climb,
                    out_rows, out_a, out_lanes):
    """The drivetrain limiter's caps, for the vehicles ``rows`` (of
    :func:`drivetrain_screen`) on the lanes ``code`` at the lane positions ``pos``, as
    SUMO has them (both per entry of ``rows``; ``vtype`` and ``speed`` per vehicle):
    the highest acceleration of each (:func:`roadload.physics.limits.accel_cap`) on the
    steepest of the grades under its back, its front and its front at the end of the
    step (:func:`road_at`; with ``have_pos``) and, where that front is past its lane's
    end, of ``lane_after``; written to ``out_rows``/``out_a`` where it is below the
    vType's ``accel``.

    Per lane code, with a last entry for an unknown lane (−1): ``lane_steep``, the
    lane's steepest sin θ; ``lane_factor``, its surface's rolling factor;
    ``lane_length`` [m] (inf for −1); ``lane_after``, the steepest sin θ past its end
    (NaN: not known yet). A vehicle that can pass the end of a lane whose
    ``lane_after`` is NaN is left out and the lane written to ``out_lanes``: the caller
    asks SUMO and runs the pass again. Returns (vehicles capped, lanes unknown).
    Speeds [m/s], positions [m], Δt [s], g [m/s²]."""
    n_lanes = lane_steep.shape[0] - 1
    n = 0
    n_unknown = 0
    h = 0.5 * dt
    for j in range(rows.shape[0]):
        i = rows[j]
        t = vtype[i]
        c = code[j]
        lane = c if 0 <= c < n_lanes else n_lanes
        v0 = speed[i]
        top = types[t, _C_TOP]
        reach = (v0 + top * dt) * dt  # the farthest the front can go in the step
        after = -1.0  # the steepest past the lane's end (−1: not reached)
        if have_pos and pos[j] + reach > lane_length[lane]:
            after = lane_after[lane]
            if np.isnan(after):
                out_lanes[n_unknown] = lane
                n_unknown += 1
                continue
        s = max(lane_steep[lane], after)
        m = types[t, _C_MASS]
        m_i = types[t, _C_MI]
        c_rr = types[t, _C_CRR] * lane_factor[lane]
        k = types[t, _C_K]
        f_max = types[t, _C_FMAX]
        p_max = types[t, _C_PMAX]
        mg = m * g
        if _ok(top, v0, h, m_i, mg * s, mg * c_rr * np.sqrt(1.0 - s * s), k, f_max, p_max,
               exact_climb):
            continue  # even on its lane's steepest grade the drivetrain gives accel
        if have_pos and lane < n_lanes:
            # the grade under the back, the front and the front at the end of the step
            p = pos[j]
            s = road_at(c, p - types[t, _C_LEN], lanes, pieces, -1)[0]
            s = max(s, road_at(c, p, lanes, pieces, -1)[0])
            s = max(s, road_at(c, p + reach, lanes, pieces, -1)[0])
            s = max(s, after)
        a = accel_cap(v0, s, np.sqrt(1.0 - s * s), dt, m, m_i, c_rr, k, f_max, p_max, top, g,
                      exact_climb)
        if a < top:
            out_rows[n] = i
            out_a[n] = a
            n += 1
    return n, n_unknown

#: The loops of this module uncompiled (what the NumPy stepper runs).
PLAIN = types.SimpleNamespace(**{name: globals()[name] for name in FUNCTIONS}, source="python")


# ------------------------------------------------------------------ the compiled loops

def compiled_sources() -> list[Path]:
    """The files the compiled loops are compiled from: every module of
    :mod:`roadload.physics` (:mod:`~roadload.physics.kernel` and the modules whose
    functions and constants it compiles) and this one."""
    here = Path(__file__).resolve()
    return sorted(here.parent.parent.joinpath("physics").glob("*.py")) + [here]


def code_digest(sources) -> int:
    """A 63-bit digest of the code of Python sources (``(name, text)`` pairs): of their
    syntax trees without docstrings and other lone strings, so comments, docstrings,
    blank lines and line numbers do not count; any change to a statement or an
    expression does."""
    h = hashlib.blake2b(digest_size=8)
    for name, text in sources:
        tree = ast.parse(text)
        for node in ast.walk(tree):
            body = getattr(node, "body", None)
            if isinstance(body, list):
                kept = [s for s in body if not (isinstance(s, ast.Expr)
                                                and isinstance(s.value, ast.Constant)
                                                and isinstance(s.value.value, str))]
                node.body = kept or [ast.Pass()]
        h.update(name.encode() + b"\0" + ast.dump(tree).encode() + b"\0")
    return int.from_bytes(h.digest(), "little") >> 1


@functools.lru_cache(maxsize=None)
def file_digest() -> int:
    """A 63-bit digest of the bytes of :func:`compiled_sources` installed now, read once a
    process: what every run compares with the ahead-of-time module's (quick); only where
    they differ is :func:`code_digest` compared (about 0.15 s)."""
    h = hashlib.blake2b(digest_size=8)
    for p in compiled_sources():
        h.update(p.name.encode() + b"\0" + p.read_bytes() + b"\0")
    return int.from_bytes(h.digest(), "little") >> 1


@functools.lru_cache(maxsize=None)
def code_digest_now() -> int:
    """:func:`code_digest` of :func:`compiled_sources` installed now."""
    return code_digest((p.name, p.read_bytes()) for p in compiled_sources())


def _checked(fn, name: str, args):
    """``fn`` (an ahead-of-time loop) behind a check of its array arguments' dtype, number
    of dimensions and C order. numba.pycc's wrappers convert arrays without that check (an
    array of another dtype would be read as the signature's: wrong numbers, or a crash),
    where numba's dispatcher would compile another version.

    The check costs about 0.3 µs an array, so it runs on the first :data:`CHECK_EVERY`
    calls of each loop and then on every :data:`CHECK_EVERY`-th: the package's callers
    build their arrays with fixed dtypes, so a wrong array is a bug of the caller's code
    path, which then fails with a TypeError within :data:`CHECK_EVERY` calls instead of
    running on with wrong numbers."""
    spec = _array_args(args)
    nd = np.ndarray
    calls = 0

    def call(*a):
        nonlocal calls
        calls += 1
        if calls <= CHECK_EVERY or calls % CHECK_EVERY == 0:
            for i, dtype, ndim in spec:
                x = a[i]
                if (x.__class__ is not nd or (x.dtype is not dtype and x.dtype != dtype)
                        or x.ndim != ndim or not x.flags.c_contiguous):
                    raise TypeError(f"roadload.sim.{MODULE}.{name}: argument {i} must be "
                                    f"a C-contiguous {ndim}-d {dtype} array, not "
                                    f"{getattr(x, 'dtype', type(x).__name__)!s} "
                                    f"{getattr(x, 'shape', '')}")
        return fn(*a)

    call.__name__ = call.__qualname__ = name
    call.__doc__ = fn.__doc__
    return call


#: :func:`_checked` checks the first calls of a loop and then one call in this many.
CHECK_EVERY = 64

_DTYPES = {"float64": "float64", "int64": "int64", "int8": "int8", "boolean": "bool"}


def _array_args(args) -> list[tuple[int, object, int]]:
    """(position, dtype, ndim) of each array argument of a signature's argument list."""
    out = []
    for i, a in enumerate(args):
        if "[" in a:
            base = a[:a.index("[")]
            out.append((i, np.dtype(_DTYPES[base]), a.count(",") + 1))
    return out


def load_aot():
    """The ahead-of-time loops, or ImportError (missing, or built from other code)."""
    import importlib

    mod = importlib.import_module(f"roadload.sim.{MODULE}")
    built_files, built_code = mod.file_digest(), mod.code_digest()
    if built_files != file_digest():
        # the sources' bytes changed since the build: their code may not have
        now = code_digest_now()
        if built_code != now:
            raise ImportError(f"roadload.sim.{MODULE} was built from other code (digest "
                              f"{built_code:x}, now {now:x}): reinstall, or python -m "
                              "roadload._build.aot, to rebuild it")
        log.debug("roadload.sim.%s: the sources differ from the build's in docstrings or "
                  "comments only", MODULE)
    ns = types.SimpleNamespace(**{name: _checked(getattr(mod, name), name, args)
                                  for name, (_, args) in SIGNATURES.items()})
    ns.source = "aot"
    return ns


def load_jit():
    """numba's just-in-time loops: :mod:`roadload.physics.kernel`'s and this module's
    compiled by numba (:func:`roadload.physics.kernel.compile_functions`), or ImportError
    (numba missing or broken)."""
    from roadload.physics import kernel

    return _jit_loops(kernel)


@functools.lru_cache(maxsize=None)
def _jit_loops(kernel):
    """:func:`load_jit`'s namespace, compiled once a process."""
    # open_join calls the compiled lookup, drivetrain_caps it and the limits' functions (both
    # are compiled in each process: numba's cache would not see a change of a function
    # they call in another file)
    compiled = kernel.compile_functions(sys.modules[__name__], FUNCTIONS,
                                        road_at=kernel.road_at,
                                        accel_cap=kernel.limits_compiled.accel_cap,
                                        _ok=kernel.limits_compiled._ok,
                                        uncached=("open_join", "drivetrain_screen",
                                                  "drivetrain_caps"))
    ns = types.SimpleNamespace(**{name: getattr(kernel, name) for name in KERNEL_FUNCTIONS},
                               **vars(compiled))
    ns.source = "jit"
    return ns


def load():
    """The compiled loops: ahead of time, else numba's (``ROADLOAD_KERNEL``, module notes).
    Raises ImportError when neither is available, :class:`roadload.errors.UserError` for
    an unknown ``ROADLOAD_KERNEL``."""
    choice = os.environ.get("ROADLOAD_KERNEL", "auto").strip().lower() or "auto"
    if choice not in ("auto", "aot", "jit"):
        from roadload.errors import UserError

        raise UserError(f"environment variable ROADLOAD_KERNEL={choice!r}: expected auto, "
                        "aot or jit")
    if choice == "jit":
        return load_jit()
    try:
        return load_aot()
    except ImportError as exc:
        if choice == "aot":
            raise
        log.info("compiled loops: numba at run time (%s)", exc)
    return load_jit()
