"""The tables the compiled loops read: their column names and the functions that build
them (pure NumPy, no numba), and the lookup of a lane's road in them (:func:`road_at`).

:mod:`roadload.physics.kernel` (numba) and :mod:`roadload.sim.loops` (compiled at run
time or ahead of time, :func:`roadload.sim.loops.load`) index these tables with the
column constants below, so the listener and the book can build them without importing
numba.
"""

from __future__ import annotations

import numpy as np


#: Cache-line size [bytes]: the rows of the lane and piece tables (64 bytes each) start at
#: multiples of it (:func:`aligned`), so that a lookup touches one line, not two.
CACHE_LINE = 64


def aligned(a, align: int = CACHE_LINE) -> np.ndarray:
    """A C-contiguous copy of ``a`` whose data starts at a multiple of ``align`` bytes.

    NumPy's buffers start 16 bytes past a page (glibc's header of an ``mmap``-ed block),
    so rows of 64 bytes there straddle two cache lines: the compiled loops, which read
    one lane row and one piece row per vehicle in a random order right after SUMO's step
    has evicted them, would wait for two lines each."""
    a = np.asarray(a)
    raw = np.empty(a.nbytes + align, dtype=np.uint8)
    start = -raw.ctypes.data % align
    out = raw[start:start + a.nbytes].view(a.dtype).reshape(a.shape)
    out[...] = a
    return out


#: Column order of :func:`type_columns` (per-vType parameters the loop reads).
TYPE_COLUMNS = ("roll_mass_kg", "mass_kg", "cd_area_m2", "inertial_mass_kg",
                "front_static_share", "mass_h_over_l_kg", "mu_peak",
                "propulsion_efficiency", "recuperation_efficiency", "aux_power_w",
                "max_regen_power_w", "yaw_drag_k",
                # the MMPEVEM drivetrain (roadload.physics.vehicle.DRIVETRAIN_ARRAY_FIELDS)
                "mmpevem", "map_index", "gear_ratio", "gear_efficiency", "max_torque_nm",
                "max_power_w", "max_recuperation_torque_nm", "max_recuperation_power_w",
                "battery_resistance_ohm", "battery_voltage_v", "moment_of_inertia_kgm2",
                "wheel_radius_m", "roll_coefficient", "drag_coefficient", "front_area_m2")
(T_ROLL_MASS, T_MASS, T_CD_AREA, T_INERTIAL_MASS, T_FRONT_SHARE, T_MASS_H_OVER_L,
 T_MU_PEAK, T_ETA_PROP, T_ETA_REC, T_AUX, T_MAX_REGEN, T_YAW_K,
 T_MMPEVEM, T_MAP, T_GEAR, T_ETA_GEAR, T_M_MAX, T_P_MAX, T_M_REC, T_P_REC, T_RES,
 T_VOLT, T_THETA, T_RADIUS, T_CRR, T_CD, T_AREA) = range(len(TYPE_COLUMNS))


def type_columns(types) -> np.ndarray:
    """The per-vType parameters of a :class:`roadload.physics.vehicle.VehicleArrays` as one
    (n_types, len(TYPE_COLUMNS)) array in :data:`TYPE_COLUMNS` order (SI units as named
    there; ``mmpevem`` 1.0 / 0.0, ``map_index`` the loss map's row)."""
    return np.ascontiguousarray(np.column_stack(
        [np.broadcast_to(np.asarray(getattr(types, c), dtype=float), types.mass_kg.shape)
         for c in TYPE_COLUMNS]))


#: Columns of the per-lane rows that :func:`step_account` reads (:func:`lane_rows`).
LANE_COLUMNS = ("geometry_factor", "shape_length_m", "lane_base_m", "first_point",
                "end_point", "edge_code", "internal", "rolling_factor")
(L_GEOMETRY, L_SHAPE_LENGTH, L_BASE, L_FIRST, L_END, L_EDGE, L_INTERNAL,
 L_ROLL_FACTOR) = range(len(LANE_COLUMNS))


def lane_rows(lanes, edge_code, internal, rolling_factor=None) -> np.ndarray:
    """Everything the loop needs of a lane, one row of 8 numbers (64 bytes, one cache
    line: :func:`aligned`) per lane code, in :data:`LANE_COLUMNS` order: the lane index's geometry factor, shape
    length [m], base station of its flattened stations [m], its first and end point in
    the point arrays, the accounting edge code, whether it is a junction lane, and the
    factor on the rolling coefficient of its edge (1 without surfaces)."""
    n, gf, shape_len, base, _, start, _ = lanes.kernel_arrays()
    factor = (np.ones(n) if rolling_factor is None
              else np.asarray(rolling_factor, dtype=float)[np.asarray(edge_code)])
    return aligned(np.column_stack(
        [gf, shape_len, base, start[:-1], start[1:], edge_code, internal, factor]
    ).astype(float).reshape(n, len(LANE_COLUMNS)))


#: Columns of the piece rows (:func:`piece_rows`): the lane index's piece table and the
#: flattened station.
PIECE_COLUMNS = ("theta_rad", "sin_theta", "cos_theta", "curvature_1pm", "dcurvature_1pm2",
                 "station_m", "elevation_m", "flat_station_m")
(P_THETA, P_SIN, P_COS, P_KAPPA, P_DKAPPA, P_STATION, P_Z, P_KEY) = range(
    len(PIECE_COLUMNS))


def piece_rows(lanes) -> np.ndarray:
    """The lane index's piece table with the flattened station as an 8th column (64
    bytes per piece, one cache line: :func:`aligned`), in :data:`PIECE_COLUMNS` order: θ, sin θ, cos θ, κ at the start
    [1/m], dκ/ds [1/m²], start station [m], start elevation [m], flattened station [m]."""
    _, _, _, _, station, _, table = lanes.kernel_arrays()
    return aligned(np.column_stack([table, station]).reshape(
        len(station), len(PIECE_COLUMNS)))


def road_at(c, pos, lanes, pieces, hint):
    """(sin θ, cos θ, κ, z, piece) at lane code ``c``, lane position ``pos``
    (:meth:`roadload.elevation.lane_index.LaneIndex.lookup` for one vehicle, on
    :func:`lane_rows` and :func:`piece_rows`; unknown lane: (0, 1, 0, NaN, −1)).
    ``hint``: a piece row to start from (the vehicle's last, −1: none); the piece found
    is the same whatever it is. Plain Python that numba compiles as it is
    (:data:`roadload.physics.kernel.road_at`). [m], [1/m]"""
    if c < 0 or c >= lanes.shape[0]:
        return 0.0, 1.0, 0.0, np.nan, -1
    off = min(pos * lanes[c, L_GEOMETRY], lanes[c, L_SHAPE_LENGTH])
    off = max(off, 0.0)
    key = lanes[c, L_BASE] + off
    # the last point at or before key among the lane's points (searchsorted "right" − 1
    # on the flattened stations: the key always falls within its own lane's points)
    lo = int(lanes[c, L_FIRST])
    end = int(lanes[c, L_END])
    hi = end
    if lo <= hint < end and pieces[hint, P_KEY] <= key:
        # from the last piece forward (a standing vehicle stays on it, a moving one
        # passes a few in a step): the stations do not decrease within a lane, so the
        # last point at or before key is at or after the hint
        lo = hint + 1
        for _ in range(4):
            if lo >= end or pieces[lo, P_KEY] > key:
                hi = lo
                break
            lo += 1
    while lo < hi:
        mid = (lo + hi) >> 1
        if pieces[mid, P_KEY] <= key:
            lo = mid + 1
        else:
            hi = mid
    j = min(lo - 1, end - 2)
    along = off - pieces[j, P_STATION]
    kappa = pieces[j, P_DKAPPA] * along
    kappa += pieces[j, P_KAPPA]
    z = pieces[j, P_SIN] * along
    z += pieces[j, P_Z]
    return pieces[j, P_SIN], pieces[j, P_COS], kappa, z, lo - 1


#: A lane position past its lane's end by more than this counts as past it
#: (:func:`climb_start`). [m]
PAST_END_M = 1e-9


def climb_start(c, pos, lane_prev, pos_prev, z_prev, climb_lane, lanes, pieces, successor):
    """Where the climb of a step starts, for a vehicle on lane code ``c`` at lane
    position ``pos`` that is on another edge than its ``climb_lane`` (the exact climb,
    m·g·Δz, ``exact_climb``). Returns (z_from [m], the vehicle's new climb lane).

    A vehicle's climbs along an edge are taken on one lane, its climb lane: the lane it
    entered the edge on (:meth:`roadload.sim.book.EnergyBook.account` and
    :func:`roadload.physics.kernel.step_account` keep it while the vehicle is on that
    edge). ``z_prev`` is the climb lane's elevation at the vehicle's last step seen, on
    lane ``lane_prev`` at ``pos_prev``. A lane change on an edge therefore changes no
    height: the lanes of one edge may differ in height (a DEM sampled lane by lane),
    and SUMO's lane change is a jump sideways, not a drive. Where the vehicle leaves
    the edge, the climb starts from where it really was:

    - the elevation of ``lane_prev`` at ``pos_prev``: the height between that and
      ``z_prev`` (its lane changes on the edge) is not driven;
    - past the end of ``lane_prev`` (SUMO lets a vehicle that changes lane at a
      standstill onto a shorter lane keep its position; the lane index reads the lane's
      end there): the new climb lane's elevation that far into it (the vehicle jumped
      that far along the road), when the vehicle is at least that far along it now.

    The new climb lane is the lane the vehicle drove into: ``lane_prev``'s single
    successor (``successor``, per lane code; −1: none or several) where that is on the
    new edge (SUMO may change lanes in the step it enters an edge), else ``c``. Where
    ``lane_prev`` is unknown, the climb starts at ``z_prev`` on ``c``; where it is on
    ``c``'s edge (the climb lane not known, −1, while the last lane is: the places set
    where a vehicle is seen give both), at ``z_prev`` on ``lane_prev``. The height z_from − ``z_prev`` is not charged (a teleport's jump
    is not either). Plain Python that numba compiles as it is, on :func:`lane_rows` and
    :func:`piece_rows`. [m]"""
    n = lanes.shape[0]
    if c < 0 or c >= n:
        return z_prev, -1
    if lane_prev < 0 or lane_prev >= n or not z_prev == z_prev:
        return z_prev, c
    if lanes[c, L_EDGE] == lanes[lane_prev, L_EDGE]:
        return z_prev, lane_prev
    nxt = successor[lane_prev]
    new = c
    if 0 <= nxt < n and nxt != c and lanes[nxt, L_EDGE] == lanes[c, L_EDGE]:
        new = nxt
    gf_prev = lanes[lane_prev, L_GEOMETRY]
    past = (pos_prev * gf_prev - lanes[lane_prev, L_SHAPE_LENGTH]) / gf_prev  # [m]
    if past > PAST_END_M and past <= pos:
        return road_at(new, past, lanes, pieces, -1)[3], new
    if lane_prev == climb_lane:
        return z_prev, new
    return road_at(lane_prev, pos_prev, lanes, pieces, -1)[3], new


#: Columns of the step's settings (:func:`step_settings`), one float64 array that
#: :func:`roadload.physics.kernel.step_account` reads: the step length [s], g [m/s²],
#: ½ρ [kg/m³]; then flags (1.0 / 0.0): cos θ on rolling, SUMO's integration rule, the
#: auxiliary power before the efficiencies, surface factors on rolling, the exact climb
#: (m·g·Δz), SUMO's slope given (``sin_in``, ``cos_in``), the acceleration from the
#: speeds (else ``accel`` is read), a flat road (no lookup), a head wind and a cross wind
#: given (``head``, ``cross``).
STEP_COLUMNS = ("dt_s", "g_mps2", "half_rho_kgpm3", "rolling_cos_grade", "sumo_rule",
                "aux_before_efficiency", "roll_factor", "exact_climb", "sumo_slope",
                "accel_from_speed", "flat", "head_wind", "cross_wind")
(S_DT, S_G, S_HALF_RHO, S_ROLLING_COS, S_SUMO_RULE, S_AUX_BEFORE, S_ROLL_FACTOR,
 S_EXACT_CLIMB, S_SUMO_SLOPE, S_ACCEL_FROM_SPEED, S_FLAT, S_HEAD, S_CROSS) = range(
    len(STEP_COLUMNS))


def step_settings(**values) -> np.ndarray:
    """The settings array of :data:`STEP_COLUMNS` from their values by name (every
    column; flags as bool). ``KeyError`` names a missing column, ``TypeError`` an
    unknown one."""
    unknown = set(values) - set(STEP_COLUMNS)
    if unknown:
        raise TypeError(f"unknown step settings: {', '.join(sorted(unknown))}")
    return np.array([float(values[c]) for c in STEP_COLUMNS])
