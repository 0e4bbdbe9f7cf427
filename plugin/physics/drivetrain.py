"""MMPEVEM electric drivetrain: gear, motor loss map, torque/power limits, battery resistance.

A re-implementation of SUMO 1.28's MMPEVEM model (RWTH Aachen, Institute for Mechatronic
Systems; Koch et al., "Accurate physics-based modeling of electric vehicle energy
consumption in the SUMO traffic microsimulator", ITSC 2021, DOI
10.1109/ITSC48978.2021.9564463). Pure NumPy; nothing here imports SUMO. numba is never
imported by this module: :func:`point_functions` compiles the scalar functions with a
``jit`` the caller passes in (:mod:`roadload.physics.kernel` passes its own).

SUMO source files and functions this follows, in the same order of operations:

* ``src/utils/emissions/HelpersMMPEVEM.cpp`` — ``calcPowerConsumption()`` (road load,
  gear, limits, loss map, battery) and ``HelpersMMPEVEM::compute()`` (parameters and
  their defaults, Wh/s);
* ``src/utils/emissions/CharacteristicMap.cpp`` — the string format of
  ``powerLossMap`` (constructor, ``determineStrides()``) and its interpolation
  (``eval()``, ``findNearestNeighborIdxs()``);
* ``src/microsim/devices/MSDevice_Battery.cpp`` — ``notifyMoveInternal()``: the energy of a
  step is ``compute(...)·TS`` with v the end-of-step speed, a = (v − v_prev)/TS and the
  slope in degrees.

The drivetrain, from the wheel force F [N] and the wheel speed v [m/s] of a step::

    n     = v / (2π r) · 60 · i                [rpm]     motor speed
    ω     = 2π n / 60, ω := 1e-6 when 0        [rad/s]
    M     = F r / i  /η  (F ≥ 0)   ·η (F < 0)  [N·m]     motor torque through the gear
    P     = M ω                                [W]       mechanical motor power
    drive:  M > M_max → M = M_max;  P > P_max → P = P_max      (SUMO: state invalid)
    brake:  M < −M_rec → M = −M_rec; P < −P_rec → P = −P_rec   (rest: friction brakes)
    P_loss = map(n, M)                         [W]       motor + inverter loss
    P_bat  = P + P_loss + P_aux                [W]       at the battery terminals
    P_cell = U²/(2R) − U·sqrt((U² − 4 R P_bat)/(4R²))     = U·I with P_bat = U·I − R·I²

SUMO computes neither the gear loss nor the friction-brake power nor the traction
deficit; they are defined here so that the energies add up (:class:`DrivetrainPower`).
Where SUMO returns NaN (a motoring limit reached, the loss map undefined, U² < 4RP)
this module keeps the capped, finite value and flags the step (``valid`` is SUMO's
``b_stateValid``): see docs/vehicles.md, "When the cycle asks for more than the motor
can give".
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass, field
from typing import NamedTuple, Sequence

import numpy as np

#: HelpersMMPEVEM.cpp calcPowerConsumption(): ``const double EPS = 1e-6``.
EPS = 1e-6
#: HelpersMMPEVEM.cpp: ``const double RHO_AIR = 1.204`` [kg/m³].
RHO_AIR_KGPM3 = 1.204
#: StdDefs.h GRAVITY, used by HelpersMMPEVEM since 2023 [m/s²].
GRAVITY_MPS2 = 9.80665
#: CharacteristicMap::eval(..., double eps = 1e-6).
MAP_EPS = 1e-6

#: Default of ``powerLossMap`` (EnergyParams.cpp): no loss anywhere.
DEFAULT_POWER_LOSS_MAP = "2,1|-1e9,1e9;-1e9,1e9|0,0,0,0"


# --------------------------------------------------------------------------- the map


class PowerLossMapError(ValueError):
    """A malformed ``powerLossMap``; ``position`` is the 0-based character offset."""

    def __init__(self, message: str, position: int):
        super().__init__(message)
        self.position = position


@dataclass(frozen=True)
class PowerLossMap:
    """Motor + inverter power loss P_loss(n, M), SUMO's ``powerLossMap``.

    Attributes
    ----------
    text : str
        The map as written (two maps are equal when their texts are).
    speed_rpm : numpy.ndarray
        Motor speed axis, strictly ascending. [rpm]
    torque_nm : numpy.ndarray
        Motor torque axis, strictly ascending. [N·m]
    loss_w : numpy.ndarray
        ``loss_w[j, i]`` is the loss at (speed_rpm[i], torque_nm[j]); NaN where the map
        is undefined. [W]

    Notes
    -----
    In SUMO's flat list the first axis (speed) varies fastest: entry ``i + len(speed)·j``
    (CharacteristicMap::determineStrides: stride[0] = 1, stride[1] = len(axis 0)).
    """

    text: str
    speed_rpm: np.ndarray = field(compare=False, repr=False)
    torque_nm: np.ndarray = field(compare=False, repr=False)
    loss_w: np.ndarray = field(compare=False, repr=False)

    def __call__(self, speed_rpm, torque_nm):
        """The loss by SUMO's interpolation (:func:`loss_map_numpy`). [rpm, N·m] → [W]"""
        n, m = np.broadcast_arrays(np.asarray(speed_rpm, float), np.asarray(torque_nm, float))
        out = loss_map_numpy(n.ravel(), m.ravel(), np.zeros(n.size, np.intp), stack_maps([self]))
        return out.reshape(n.shape) if n.shape else float(out[0])


_NUMBER = re.compile(r"[+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?|[+-]?(?:nan|inf|infinity)",
                     re.IGNORECASE)


def _split(text: str, start: int, sep: str):
    """The pieces of ``text`` between ``sep`` with their offsets, counted from ``start``."""
    out, pos = [], start
    for piece in text.split(sep):
        out.append((piece, pos))
        pos += len(piece) + 1
    return out


def parse_power_loss_map(text: str) -> PowerLossMap:
    """Parse SUMO's ``powerLossMap`` string ``"2,1|n_1,…,n_k;M_1,…,M_l|P_1,…,P_kl"``.

    Parameters
    ----------
    text : str
        Dimensions (input 2: motor speed and torque; output 1: loss), the speed axis
        [rpm] and the torque axis [N·m] separated by ``;``, then the k·l losses [W] with
        the speed varying fastest. ``nan`` marks an undefined entry.

    Returns
    -------
    PowerLossMap

    Raises
    ------
    PowerLossMapError
        With the part, the entry (0-based) and the character offset, for a wrong number
        of parts, dimensions other than ``2,1``, an axis with fewer than two values or
        not strictly ascending, a non-number, an infinite value, or a wrong number of
        entries. Stricter than SUMO, whose ``std::stod`` reads ``12abc`` as 12 and which
        does not check that the axes ascend (CharacteristicMap.cpp).
    """
    parts = _split(text, 0, "|")
    if len(parts) != 3:
        raise PowerLossMapError(f"expected 3 '|'-separated parts (dimensions|axes|losses), "
                                f"found {len(parts)}", 0)
    (dims, dims_at), (axes, axes_at), (flat, flat_at) = parts

    def number(token, at, what, index, allow_nan):
        lead = len(token) - len(token.lstrip())
        word = token.strip()
        if not word:
            raise PowerLossMapError(f"{what} entry {index} at character {at} is empty", at)
        if not _NUMBER.fullmatch(word):
            raise PowerLossMapError(f"{what} entry {index} at character {at + lead} is not "
                                    f"a number: '{word}'", at + lead)
        value = float(word)
        if math.isinf(value) or (math.isnan(value) and not allow_nan):
            raise PowerLossMapError(f"{what} entry {index} at character {at + lead} must be "
                                    f"finite, got '{word}'", at + lead)
        return value

    dim_tokens = _split(dims, dims_at, ",")
    if [t.strip() for t, _ in dim_tokens] != ["2", "1"]:
        raise PowerLossMapError(f"dimensions at character {dims_at} must be '2,1' (motor "
                                f"speed and torque -> loss), got '{dims}'", dims_at)
    axis_tokens = _split(axes, axes_at, ";")
    if len(axis_tokens) != 2:
        raise PowerLossMapError(f"axes at character {axes_at} must be 2 ';'-separated lists "
                                f"(rpm;Nm), found {len(axis_tokens)}", axes_at)
    grid = []
    for name, (axis, axis_at) in zip(("speed axis (rpm)", "torque axis (Nm)"), axis_tokens):
        tokens = _split(axis, axis_at, ",")
        values = [number(t, at, name, k, False) for k, (t, at) in enumerate(tokens)]
        if len(values) < 2:
            raise PowerLossMapError(f"{name} at character {axis_at} needs at least 2 values, "
                                    f"got {len(values)}", axis_at)
        for k in range(1, len(values)):
            if not values[k] > values[k - 1]:
                at = tokens[k][1]
                raise PowerLossMapError(f"{name} entry {k} at character {at} ({values[k]:g}) "
                                        f"is not greater than entry {k - 1} "
                                        f"({values[k - 1]:g}); axes must ascend", at)
        grid.append(np.array(values))
    tokens = _split(flat, flat_at, ",")
    expected = len(grid[0]) * len(grid[1])
    if len(tokens) != expected:
        raise PowerLossMapError(f"losses at character {flat_at}: {len(tokens)} entries, "
                                f"expected {len(grid[0])} x {len(grid[1])} = {expected}",
                                flat_at)
    losses = np.array([number(t, at, "loss", k, True) for k, (t, at) in enumerate(tokens)])
    return PowerLossMap(text, grid[0], grid[1], losses.reshape(len(grid[1]), len(grid[0])))


class MapStack(NamedTuple):
    """Several loss maps padded into arrays, for vehicles with different maps.

    speed_rpm : (K, L_n) speed axes, padded with +inf. [rpm]
    speed_len : (K,) axis lengths.
    torque_nm : (K, L_M) torque axes, padded with +inf. [N·m]
    torque_len : (K,) axis lengths.
    loss_w : (K, L_M, L_n) losses, padded with NaN. [W]
    """

    speed_rpm: np.ndarray
    speed_len: np.ndarray
    torque_nm: np.ndarray
    torque_len: np.ndarray
    loss_w: np.ndarray


def stack_maps(maps: Sequence[PowerLossMap]) -> MapStack:
    """Pad ``maps`` into one :class:`MapStack` (map k is row k)."""
    k = len(maps)
    ln = max(len(m.speed_rpm) for m in maps)
    lm = max(len(m.torque_nm) for m in maps)
    n_ax, m_ax = np.full((k, ln), np.inf), np.full((k, lm), np.inf)
    loss = np.full((k, lm, ln), np.nan)
    for row, m in enumerate(maps):
        n_ax[row, :len(m.speed_rpm)] = m.speed_rpm
        m_ax[row, :len(m.torque_nm)] = m.torque_nm
        loss[row, :len(m.torque_nm), :len(m.speed_rpm)] = m.loss_w
    return MapStack(n_ax, np.array([len(m.speed_rpm) for m in maps], np.intp), m_ax,
                    np.array([len(m.torque_nm) for m in maps], np.intp), loss)


def _nearest_numpy(axis, length, p, eps):
    """CharacteristicMap::findNearestNeighborIdxs on one axis, per row; −1 outside."""
    rows = np.arange(p.shape[0])
    first, last = axis[:, 0], axis[rows, length - 1]
    j = np.sum(axis <= p[:, None], axis=1) - 1          # a_j <= p < a_(j+1)
    jc = np.clip(j, 0, length - 2)
    lo, hi = axis[rows, jc], axis[rows, jc + 1]
    inner = np.where(p - lo <= hi - p, jc, jc + 1)      # a tie takes the lower index
    idx = np.where((j >= 0) & (j <= length - 2), inner, -1)
    idx = np.where((last <= p) & (p < last + eps), length - 1, idx)
    return np.where((first - eps <= p) & (p < first), 0, idx)


def _slope_term_numpy(axis, length, p, nn, y, y_lo, y_hi, eps):
    """One axis's linear correction of CharacteristicMap::eval (the loop body)."""
    rows = np.arange(p.shape[0])
    a = axis[rows, nn]
    s = p - a
    down = ((s < 0) & (nn > 0)) | ((s >= 0) & (nn == length - 1) & (nn > 0))
    up = ((s < 0) & (nn == 0) & (nn < length - 1)) | ((s >= 0) & (nn < length - 1))
    a_lo = axis[rows, np.maximum(nn - 1, 0)]
    a_hi = axis[rows, np.minimum(nn + 1, length - 1)]
    with np.errstate(invalid="ignore", divide="ignore"):
        t = np.where(down, s * (y - y_lo) / (a - a_lo), np.where(up, s * (y_hi - y) / (a_hi - a), 0.0))
    return np.where(np.abs(s) <= eps, 0.0, t)


def loss_map_numpy(speed_rpm, torque_nm, map_index, maps: MapStack, eps=MAP_EPS):
    """Motor loss by SUMO's CharacteristicMap::eval, vectorised.

    Not bilinear: take the nearest grid point (ties to the lower index), then add, for
    each axis separately, the slope towards the neighbour on the side of the point
    times the offset: y = f(i,j) + s_n·Δ_n f/Δn + s_M·Δ_M f/ΔM. Outside the axes (beyond
    ``eps``), or with a NaN in the entries used, the result is NaN.

    Parameters
    ----------
    speed_rpm : numpy.ndarray
        Motor speed n, 1-D. [rpm]
    torque_nm : numpy.ndarray
        Motor torque M, 1-D. [N·m]
    map_index : numpy.ndarray of int
        Row of ``maps`` for each entry.
    maps : MapStack
    eps : float
        CharacteristicMap's tolerance. [rpm, N·m]

    Returns
    -------
    numpy.ndarray
        Loss. [W]
    """
    n, m = np.asarray(speed_rpm, float), np.asarray(torque_nm, float)
    n_ax, n_len = maps.speed_rpm[map_index], maps.speed_len[map_index]
    m_ax, m_len = maps.torque_nm[map_index], maps.torque_len[map_index]
    i = _nearest_numpy(n_ax, n_len, n, eps)
    j = _nearest_numpy(m_ax, m_len, m, eps)
    ok = (i >= 0) & (j >= 0)
    i, j = np.where(ok, i, 0), np.where(ok, j, 0)
    t = maps.loss_w
    y = t[map_index, j, i]
    out = y + _slope_term_numpy(n_ax, n_len, n, i, y, t[map_index, j, np.maximum(i - 1, 0)],
                                t[map_index, j, np.minimum(i + 1, n_len - 1)], eps)
    out = out + _slope_term_numpy(m_ax, m_len, m, j, y, t[map_index, np.maximum(j - 1, 0), i],
                                  t[map_index, np.minimum(j + 1, m_len - 1), i], eps)
    return np.where(ok, out, np.nan)


# --------------------------------------------------------------------- the drivetrain


@dataclass(frozen=True)
class MMPEVEMDrivetrain:
    """The drivetrain parameters of an MMPEVEM vType (SUMO names in brackets), SI units.

    The wheel radius (``wheelRadius``) and the constant auxiliary power
    (``constantPowerIntake``) are :class:`roadload.physics.vehicle.VehicleParams` fields.

    Attributes
    ----------
    gear_ratio : float
        Motor speed / wheel speed (``gearRatio``). [-]
    gear_efficiency : float
        Gearbox efficiency, both directions (``gearEfficiency``), in (0, 1]. [-]
    max_torque_nm : float
        Maximum motor torque when driving (``maximumTorque``). [N·m]
    max_power_w : float
        Maximum mechanical motor power when driving (``maximumPower``). [W]
    max_recuperation_torque_nm : float
        Maximum braking torque of the motor, positive (``maximumRecuperationTorque``). [N·m]
    max_recuperation_power_w : float
        Maximum recuperated mechanical power, positive (``maximumRecuperationPower``). [W]
    battery_resistance_ohm : float
        Internal resistance of the battery (``internalBatteryResistance``). [Ω]
    battery_voltage_v : float
        Nominal (open-circuit) battery voltage (``nominalBatteryVoltage``). [V]
    moment_of_inertia_kgm2 : float
        Moment of inertia of the rotating parts, referred to the wheels
        (``internalMomentOfInertia``); the road load's rotating mass is Θ/r². [kg·m²]
    power_loss_map : PowerLossMap
        Motor + inverter loss over (rpm, N·m) (``powerLossMap``).
    """

    gear_ratio: float = 10.0
    gear_efficiency: float = 0.96
    max_torque_nm: float = 310.0
    max_power_w: float = 107000.0
    max_recuperation_torque_nm: float = 95.5
    max_recuperation_power_w: float = 42800.0
    battery_resistance_ohm: float = 0.1142
    battery_voltage_v: float = 396.0
    moment_of_inertia_kgm2: float = 12.5
    power_loss_map: PowerLossMap = field(
        default_factory=lambda: parse_power_loss_map(DEFAULT_POWER_LOSS_MAP))


#: SUMO's parameter name, unit and validity rule of each numeric
#: :class:`MMPEVEMDrivetrain` field (``positive``, ``nonneg`` or ``efficiency``: in (0, 1]).
SUMO_NAMES = (
    ("gear_ratio", "gearRatio", "-", "positive"),
    ("gear_efficiency", "gearEfficiency", "-", "efficiency"),
    ("max_torque_nm", "maximumTorque", "N·m", "positive"),
    ("max_power_w", "maximumPower", "W", "positive"),
    ("max_recuperation_torque_nm", "maximumRecuperationTorque", "N·m", "nonneg"),
    ("max_recuperation_power_w", "maximumRecuperationPower", "W", "nonneg"),
    ("battery_resistance_ohm", "internalBatteryResistance", "Ω", "nonneg"),
    ("battery_voltage_v", "nominalBatteryVoltage", "V", "positive"),
    ("moment_of_inertia_kgm2", "internalMomentOfInertia", "kg·m²", "nonneg"),
)

#: Numeric fields of :class:`MMPEVEMDrivetrain` that :class:`DrivetrainArrays` carries.
DRIVETRAIN_FIELDS = ("gear_ratio", "gear_efficiency", "max_torque_nm", "max_power_w",
                     "max_recuperation_torque_nm", "max_recuperation_power_w",
                     "battery_resistance_ohm", "battery_voltage_v")


class DrivetrainArrays(NamedTuple):
    """Drivetrain parameters as one array per quantity over vehicles.

    The fields of :data:`DRIVETRAIN_FIELDS`, plus ``wheel_radius_m`` [m], ``aux_power_w``
    [W], ``map_index`` (row of ``maps`` per vehicle) and ``maps`` (:class:`MapStack`).
    """

    gear_ratio: np.ndarray
    gear_efficiency: np.ndarray
    max_torque_nm: np.ndarray
    max_power_w: np.ndarray
    max_recuperation_torque_nm: np.ndarray
    max_recuperation_power_w: np.ndarray
    battery_resistance_ohm: np.ndarray
    battery_voltage_v: np.ndarray
    wheel_radius_m: np.ndarray
    aux_power_w: np.ndarray
    map_index: np.ndarray
    maps: MapStack

    @classmethod
    def from_params(cls, params, type_index=None) -> "DrivetrainArrays":
        """From :class:`~roadload.physics.vehicle.VehicleParams` with a drivetrain, one per
        type, and each vehicle's type (``type_index``; one vehicle per type if None)."""
        params = list(params)
        idx = np.arange(len(params)) if type_index is None else np.asarray(type_index, np.intp)
        rows, stack = map_rows([p.drivetrain for p in params])
        cols = {name: np.array([getattr(p.drivetrain, name) for p in params], float)[idx]
                for name in DRIVETRAIN_FIELDS}
        cols["wheel_radius_m"] = np.array([p.wheel_radius_m for p in params], float)[idx]
        cols["aux_power_w"] = np.array([p.aux_power_w for p in params], float)[idx]
        return cls(**cols, map_index=np.array(rows, np.intp)[idx], maps=stack)


class DrivetrainPower(NamedTuple):
    """Where the power of one step goes in an MMPEVEM drivetrain; arrays over vehicles.

    battery_w : power drawn from the cells, incl. the internal loss (SUMO's P_total). [W]
    terminal_w : power at the battery terminals (SUMO's P_battery). [W]
    motor_w : mechanical motor power after the limits (negative recuperating). [W]
    motor_loss_w : motor + inverter loss from the map (0 where the map is undefined, as
        in SUMO). [W]
    gear_loss_w : gearbox loss, P_motor·(1 − η) driving, |P_motor|·(1/η − 1) braking. [W]
    battery_loss_w : R·I² = battery_w − terminal_w. [W]
    friction_brake_w : wheel braking power the motor does not take (≥ 0). [W]
    traction_deficit_w : wheel power demanded but not delivered at a motoring limit (≥ 0;
        0 in a step at no limit). [W]
    motor_speed_rpm : n. [rpm]
    motor_torque_nm : M after the limits. [N·m]
    torque_limited : bool, M capped at maximumTorque or −maximumRecuperationTorque.
    power_limited : bool, P capped at maximumPower or −maximumRecuperationPower.
    map_undefined : bool, the loss map is NaN or has no entry at (n, M).
    valid : bool, SUMO's ``b_stateValid`` and U² ≥ 4RP: where False SUMO returns NaN.
    """

    battery_w: np.ndarray
    terminal_w: np.ndarray
    motor_w: np.ndarray
    motor_loss_w: np.ndarray
    gear_loss_w: np.ndarray
    battery_loss_w: np.ndarray
    friction_brake_w: np.ndarray
    traction_deficit_w: np.ndarray
    motor_speed_rpm: np.ndarray
    motor_torque_nm: np.ndarray
    torque_limited: np.ndarray
    power_limited: np.ndarray
    map_undefined: np.ndarray
    valid: np.ndarray


def battery_cell_power(terminal_w, resistance_ohm, voltage_v):
    """Power drawn from the cells for a terminal power, with internal resistance.

    P_terminal = U·I − R·I² solved for the smaller current; P_cell = U·I
    (HelpersMMPEVEM.cpp: ``P_total = U²/(2R) − U·sqrt((U² − 4 R P_battery)/(4R²))``).

    Parameters
    ----------
    terminal_w : numeric
        Power at the terminals, negative while charging. [W]
    resistance_ohm : numeric
        Internal resistance R; R = 0 gives P_cell = P_terminal (SUMO: NaN). [Ω]
    voltage_v : numeric
        Nominal voltage U. [V]

    Returns
    -------
    numpy.ndarray
        P_cell; NaN where U² < 4 R P (more than the battery can deliver). [W]
    """
    p, r, u = (np.asarray(x, float) for x in (terminal_w, resistance_ohm, voltage_v))
    with np.errstate(invalid="ignore", divide="ignore"):
        cell = (u * u) / (2.0 * r) - u * np.sqrt((u * u - 4.0 * r * p) / (4.0 * r * r))
    return np.where(r > 0, cell, p)


def drivetrain_power(wheel_force_n, speed_mps, d: DrivetrainArrays) -> DrivetrainPower:
    """The MMPEVEM drivetrain for one step, all vehicles at once (HelpersMMPEVEM.cpp).

    Parameters
    ----------
    wheel_force_n : numpy.ndarray
        Tractive force at the wheels, negative braking (SUMO's F_tractive). [N]
    speed_mps : numpy.ndarray
        Speed that turns the wheels in the step (SUMO: the step's mean speed). [m/s]
    d : DrivetrainArrays
        One entry per vehicle.

    Returns
    -------
    DrivetrainPower
        [W, rpm, N·m, bool]; arrays of the shape of the inputs.
    """
    f = np.asarray(wheel_force_n, float)
    v = np.asarray(speed_mps, float)
    r, i_g, eta = d.wheel_radius_m, d.gear_ratio, d.gear_efficiency
    n = v / (2 * np.pi * r) * 60 * i_g
    omega = 2 * np.pi * n / 60
    omega = np.where(omega == 0, EPS, omega)
    m = f * r / i_g
    m = np.where(f < 0, m * eta, m / eta)
    p = m * omega
    drive = m >= 0
    # driving: torque limit first, then power (SUMO's order); SUMO flags both invalid
    t_drive = drive & (m > d.max_torque_nm)
    m = np.where(t_drive, d.max_torque_nm, m)
    p = np.where(t_drive, m * omega, p)
    p_drive = drive & (p > d.max_power_w)
    p = np.where(p_drive, d.max_power_w, p)
    m = np.where(p_drive, p / omega, m)
    # recuperating: the same limits, still valid; the rest goes to the friction brakes
    t_brake = ~drive & (m < -d.max_recuperation_torque_nm)
    m = np.where(t_brake, -d.max_recuperation_torque_nm, m)
    p = np.where(t_brake, m * omega, p)
    p_brake = ~drive & (p < -d.max_recuperation_power_w)
    p = np.where(p_brake, -d.max_recuperation_power_w, p)
    m = np.where(p_brake, p / omega, m)
    loss = loss_map_numpy(np.ravel(n), np.ravel(m), np.ravel(d.map_index), d.maps).reshape(np.shape(n))
    undefined = np.isnan(loss)
    loss = np.where(undefined, 0.0, loss)
    terminal = p + loss + d.aux_power_w
    cell = battery_cell_power(terminal, d.battery_resistance_ohm, d.battery_voltage_v)
    valid = ~(t_drive | p_drive | undefined | np.isnan(cell))
    wheel = f * v
    return DrivetrainPower(
        cell, terminal, p, loss,
        np.where(drive, p * (1.0 - eta), -p * (1.0 / eta - 1.0)),
        cell - terminal,
        np.where(drive, 0.0, np.maximum(0.0, p / eta - wheel)),
        np.where(t_drive | p_drive, np.maximum(0.0, wheel - p * eta), 0.0),
        n, m, t_drive | t_brake, p_drive | p_brake, undefined, valid)


# ---------------------------------------------------------------- SUMO's road load


def sumo_road_load(speed_mps, accel_mps2, slope_deg, dt_s, mass_kg, wheel_radius_m,
                   moment_of_inertia_kgm2, roll_coefficient, drag_coefficient, front_area_m2):
    """Tractive force as SUMO's MMPEVEM computes it (HelpersMMPEVEM.cpp calcPowerConsumption).

    Parameters
    ----------
    speed_mps : numeric
        Speed at the end of the step (``veh.getSpeed()``). [m/s]
    accel_mps2 : numeric
        (v − v_prev)/Δt (``veh.getAcceleration()``). [m/s²]
    slope_deg : numeric
        ``veh.getSlope()``, positive uphill. [deg]
    dt_s : float
        Step length TS. [s]
    mass_kg : numeric
        vType ``mass`` + ``loading``. [kg]
    wheel_radius_m, moment_of_inertia_kgm2 : numeric
        r [m] and Θ (``internalMomentOfInertia``) [kg·m²]; mass factor 1 + Θ/(m r²).
    roll_coefficient, drag_coefficient, front_area_m2 : numeric
        c_rr [-], c_d [-], A [m²].

    Returns
    -------
    force_n, mean_speed_mps : numpy.ndarray
        F = m·a·e_i + m·g·sin α + m·g·cos α·c_rr (0 at a mean speed ≤ 1e-6) + ½ρ c_d A v̄²
        [N], and v̄ = v − a·Δt/2, the speed SUMO turns the motor with [m/s].

    Notes
    -----
    g = 9.80665 m/s², ρ = 1.204 kg/m³, no wind. Not the road load of this project's
    default mode (:func:`roadload.physics.step.evaluate_step`); used with ``--sumo-compat``
    and to check the drivetrain against SUMO. :func:`sumo_traction` with sin α and cos α.
    """
    alpha = np.asarray(slope_deg, float) * (np.pi / 180.0)
    return sumo_traction(np.asarray(speed_mps, float), np.asarray(accel_mps2, float),
                         np.sin(alpha), np.cos(alpha), dt_s, mass_kg, wheel_radius_m,
                         moment_of_inertia_kgm2, roll_coefficient, drag_coefficient,
                         front_area_m2)


def sumo_traction(v_end, a_step, sin_alpha, cos_alpha, dt_s, mass_kg, wheel_radius_m,
                  moment_of_inertia_kgm2, roll_coefficient, drag_coefficient, front_area_m2):
    """:func:`sumo_road_load` from sin α and cos α of SUMO's slope, written (like
    :mod:`roadload.physics.core`) with operations that act alike on arrays and on one
    vehicle's scalars, so that :mod:`roadload.physics.kernel` compiles this very
    function for its loop (HelpersMMPEVEM.cpp calcPowerConsumption, lines 83-99).

    [m/s], [m/s²], [-], [-], [s], [kg], [m], [kg·m²], [-], [-], [m²] -> (F [N], v̄ [m/s])."""
    inertia, grade, rolling, drag, v_mean = sumo_traction_parts(
        v_end, a_step, sin_alpha, cos_alpha, dt_s, mass_kg, wheel_radius_m,
        moment_of_inertia_kgm2, roll_coefficient, drag_coefficient, front_area_m2)
    return inertia + grade + rolling + drag, v_mean


def sumo_traction_parts(v_end, a_step, sin_alpha, cos_alpha, dt_s, mass_kg, wheel_radius_m,
                        moment_of_inertia_kgm2, roll_coefficient, drag_coefficient,
                        front_area_m2):
    """:func:`sumo_traction`'s force in its parts, for the report's split of the wheel
    energy (the parts times v̄·Δt add up to F·v̄·Δt, the wheel energy the drivetrain is
    fed): inertia m·a·e_i, grade m·g·sin α, rolling m·g·cos α·c_rr (0 at a mean speed
    ≤ 1e-6) and drag ½ρ c_d A v̄²; :func:`sumo_traction`'s F is
    ((inertia + grade) + rolling) + drag.
    Scalars or arrays alike (compiled by :mod:`roadload.physics.kernel`).

    [m/s], [m/s²], [-], [-], [s], [kg], [m], [kg·m²], [-], [-], [m²]
    -> (inertia [N], grade [N], rolling [N], drag [N], v̄ [m/s])."""
    e_i = 1.0 + moment_of_inertia_kgm2 / (mass_kg * wheel_radius_m * wheel_radius_m)
    v_mean = v_end - 0.5 * a_step * dt_s
    rolling = (mass_kg * GRAVITY_MPS2 * cos_alpha * roll_coefficient) * (
        1.0 * (np.abs(v_mean) > EPS))
    return (mass_kg * a_step * e_i, mass_kg * GRAVITY_MPS2 * sin_alpha, rolling,
            0.5 * drag_coefficient * front_area_m2 * RHO_AIR_KGPM3 * v_mean * v_mean, v_mean)


def wheel_input(v_eval_mps, wheel_j, total_n, dt_s):
    """What this project's road load hands the drivetrain in a step (default mode): the
    wheel force F = E_wheel/(Δt·v̄) at the step's evaluation speed v̄, so that F·v̄·Δt is
    the step's wheel energy (with the exact climb and the midpoint rule), and the
    tractive force itself at standstill. Scalars or arrays alike (compiled by
    :mod:`roadload.physics.kernel`).

    [m/s], [J], [N], [s] -> (F [N], v̄ [m/s])."""
    moving = 1.0 * (v_eval_mps > 0.0)
    safe = v_eval_mps + (1.0 - moving)
    return moving * (wheel_j / (dt_s * safe)) + (1.0 - moving) * total_n, v_eval_mps


def road_load_summary(settings) -> dict:
    """What the MMPEVEM vehicles' road load was in a run with ``settings``
    (``summary.json``'s ``drivetrain`` block): with SUMO's rule (``--sumo-compat``)
    SUMO's MMPEVEM road load (:func:`sumo_traction`: its own ρ = 1.204 kg/m³ and
    g = 9.80665 m/s², not the Energy model's ρ = 1.2041), else this project's, with the
    settings' ρ and g. Names the identity the report's columns satisfy in both."""
    if settings.rule == "sumo":
        out = {"road_load": "SUMO's MMPEVEM (HelpersMMPEVEM.cpp)",
               "air_density_kgpm3": RHO_AIR_KGPM3, "g_mps2": GRAVITY_MPS2}
    else:
        out = {"road_load": "roadload (the settings')",
               "air_density_kgpm3": settings.air_density_kgpm3, "g_mps2": settings.g_mps2}
    out["energy_identity"] = ("battery_wh = wheel_wh + gear_loss_wh + friction_brake_wh"
                              " - traction_deficit_wh + motor_loss_wh + aux_wh"
                              " + battery_loss_wh")
    return out


def map_rows(drivetrains) -> tuple[list[int], MapStack]:
    """Each drivetrain's row in one :class:`MapStack` of the distinct loss maps (None
    entries, vTypes without a drivetrain, get row 0; the stack holds SUMO's default
    map when there is no drivetrain at all)."""
    maps: list[PowerLossMap] = []
    rows = []
    for d in drivetrains:
        if d is None:
            rows.append(0)
            continue
        if d.power_loss_map not in maps:
            maps.append(d.power_loss_map)
        rows.append(maps.index(d.power_loss_map))
    return rows, stack_maps(maps or [parse_power_loss_map(DEFAULT_POWER_LOSS_MAP)])


# ------------------------------------------------------------ the scalar functions


def point_functions(jit=None):
    """The scalar drivetrain, written in the subset numba compiles.

    Parameters
    ----------
    jit : callable, optional
        Applied to each function (e.g. ``numba.njit(nogil=True)``); by default none, which
        gives plain Python functions with the same arithmetic.

    Returns
    -------
    loss_at, point : callable
        ``loss_at(n_ax, n_len, m_ax, m_len, loss, n, m)`` — CharacteristicMap::eval for
        one map (``loss[j, i]``) [rpm, N·m → W]; ``point(f, v, n_ax, n_len, m_ax, m_len,
        loss, r, i_g, eta, m_max, p_max, m_rec, p_rec, res, u, p_aux)`` — one vehicle's
        step, returning the 14 values of :class:`DrivetrainPower` in order, the flags as
        0.0/1.0 [N, m/s, m, -, -, N·m, W, N·m, W, Ω, V, W].
    """
    jit = jit or (lambda fn: fn)

    def nearest(axis, length, p, eps):
        if axis[0] - eps <= p < axis[0]:
            return 0
        if axis[length - 1] <= p < axis[length - 1] + eps:
            return length - 1
        for j in range(length - 1):
            if axis[j] <= p < axis[j + 1]:
                return j if p - axis[j] <= axis[j + 1] - p else j + 1
        return -1

    nearest = jit(nearest)

    def loss_at(n_ax, n_len, m_ax, m_len, loss, n, m):
        eps = MAP_EPS
        i = nearest(n_ax, n_len, n, eps)
        j = nearest(m_ax, m_len, m, eps)
        if i < 0 or j < 0:
            return np.nan
        y0 = loss[j, i]
        y = y0
        s = n - n_ax[i]
        if not abs(s) <= eps:
            if (s < 0 and i > 0) or (s >= 0 and i == n_len - 1 and i > 0):
                y += s * (y0 - loss[j, i - 1]) / (n_ax[i] - n_ax[i - 1])
            elif i < n_len - 1:
                y += s * (loss[j, i + 1] - y0) / (n_ax[i + 1] - n_ax[i])
        s = m - m_ax[j]
        if not abs(s) <= eps:
            if (s < 0 and j > 0) or (s >= 0 and j == m_len - 1 and j > 0):
                y += s * (y0 - loss[j - 1, i]) / (m_ax[j] - m_ax[j - 1])
            elif j < m_len - 1:
                y += s * (loss[j + 1, i] - y0) / (m_ax[j + 1] - m_ax[j])
        return y

    loss_at = jit(loss_at)

    def point(f, v, n_ax, n_len, m_ax, m_len, loss, r, i_g, eta, m_max, p_max, m_rec, p_rec,
              res, u, p_aux):
        n = v / (2 * np.pi * r) * 60 * i_g
        omega = 2 * np.pi * n / 60
        if omega == 0:
            omega = EPS
        m = f * r / i_g
        if f < 0:
            m *= eta
        else:
            m /= eta
        p = m * omega
        t_lim = 0.0
        p_lim = 0.0
        ok = 1.0
        drive = m >= 0
        if drive:
            if m > m_max:
                m = m_max
                p = m * omega
                t_lim = 1.0
                ok = 0.0
            if p > p_max:
                p = p_max
                m = p / omega
                p_lim = 1.0
                ok = 0.0
        else:
            if m < -m_rec:
                m = -m_rec
                p = m * omega
                t_lim = 1.0
            if p < -p_rec:
                p = -p_rec
                m = p / omega
                p_lim = 1.0
        p_loss = loss_at(n_ax, n_len, m_ax, m_len, loss, n, m)
        undefined = 0.0
        if np.isnan(p_loss):
            p_loss = 0.0
            undefined = 1.0
            ok = 0.0
        terminal = p + p_loss + p_aux
        if res > 0:
            radicand = (u * u - 4.0 * res * terminal) / (4.0 * res * res)
            if radicand >= 0:
                cell = (u * u) / (2.0 * res) - u * np.sqrt(radicand)
            else:  # more than the battery can deliver: SUMO's sqrt gives NaN
                cell = np.nan
                ok = 0.0
        else:
            cell = terminal
        wheel = f * v
        if drive:
            gear = p * (1.0 - eta)
            brake = 0.0
            deficit = max(0.0, wheel - p * eta) if t_lim + p_lim > 0.0 else 0.0
        else:
            gear = -p * (1.0 / eta - 1.0)
            brake = max(0.0, p / eta - wheel)
            deficit = 0.0
        return (cell, terminal, p, p_loss, gear, cell - terminal, brake, deficit, n, m,
                t_lim, p_lim, undefined, ok)

    return loss_at, jit(point)
