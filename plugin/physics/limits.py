"""The highest acceleration a drivetrain allows in the next step (``--limits enforce``).

Pure NumPy, no simulator import. :mod:`roadload.sim.limits` calls
:func:`max_acceleration` every step for the vehicles whose vType has limits and hands
the result to SUMO (through :mod:`roadload.sim.adapter`) wherever it is below what
SUMO's car-following model may ask for; docs/vehicles.md, "Drivetrain limits in
traffic", describes the loop.

The step is the one the energy book charges (MODEL-NOTES, "SUMO facts"; both
integration rules): SUMO moves a vehicle from v0 to v_end = v0 + a·Δt, the energy
models book it with a = (v_end − v0)/Δt and turn the motor at the step's mean speed
v̄ = v0 + a·Δt/2 (the midpoint rule's evaluation speed; SUMO's MMPEVEM's
v̄ = v − a·Δt/2 is the same speed). At that speed the wheels need

    F(a) = m_i·a + w·m·g·sin θ + c_rr·m·g·cos θ + ½ρ·c_d·A·v̄²          [N]

(m_i = m + m_rot; MODEL-NOTES's road load, chapter eqs 36-39). w = 1, except with the
default mode's exact climb uphill: the book charges m·g·Δz over SUMO's displacement,
which is v_end·Δt (SUMO's position update), and hands the drivetrain F = E/(Δt·v̄)
(:func:`roadload.physics.drivetrain.wheel_input`), so the grade force it sees is
m·g·sin θ·v_end/v̄: w = v_end/v̄ (2 in the first step from rest). The drivetrain
delivers at most

    F ≤ F_max                   torque limit (MMPEVEM: F_max = M_max·i·η/r)
    F·v̄ ≤ P_max                 power limit  (MMPEVEM: P_max = η·maximumPower, the
                                 motor's mechanical power M·ω = F·v̄/η; Energy model:
                                 the vType's ``maximumPower`` at the wheels)

(:mod:`roadload.physics.drivetrain`: M = F·r/(i·η), ω = v̄·i/r). F and F·v̄ (where
F > 0) grow with a, so the admissible accelerations are an interval (−∞, a_max]. In
u = v̄ (a = (u − v0)/h, h = Δt/2, α = m_i/h, R the rolling force, G = m·g·sin θ) both
limits are cubics, F·u − F_max·u = 0 and F·u − P_max = 0 with

    F·u = k·u³ + α·u² + (R − α·v0 + 2G)·u − G·v0     (exact climb uphill; else
                                                     (R − α·v0 + G)·u)

(k = ½ρc_dA). The cubic term is small: the root of the quadratic without it lies just
above the cubic's root, from where Newton's method on the (convex, increasing) cubic
converges monotonically (:data:`NEWTON_ITERATIONS`); a last step of 1e-12 m/s² and a
check of the limits (:func:`within_limits`, with a bisection for any vehicle that
fails it) make a_max admissible. Braking is not limited: beyond the recuperation
limits the friction brakes take the rest.

Units: SI throughout; speeds [m/s], accelerations [m/s²], forces [N], powers [W],
masses [kg], times [s].
"""

from __future__ import annotations

import numpy as np

#: Newton iterations on the cubic, from the quadratic's root (each one squares the
#: relative error, which starts at about k·u/α ≲ 1e-3).
NEWTON_ITERATIONS = 3
#: Halvings of the bracket [−v0/Δt, a] for a vehicle whose Newton result fails the check
#: (2^−48 of 30 m/s² is 1e-13 m/s²).
BISECTIONS = 48


def wheel_force_limit_n(max_torque_nm, gear_ratio, gear_efficiency, wheel_radius_m):
    """Tractive force at the motor's torque limit: F = M_max·i·η/r (the inverse of
    MMPEVEM's M = F·r/(i·η) when driving; HelpersMMPEVEM.cpp).

    [N·m], [-], [-], [m] -> [N]"""
    return (np.asarray(max_torque_nm, float) * np.asarray(gear_ratio, float)
            * np.asarray(gear_efficiency, float) / np.asarray(wheel_radius_m, float))


def wheel_power_limit_w(max_power_w, gear_efficiency):
    """Wheel power F·v̄ at the motor's power limit: η·P_max (MMPEVEM's P = M·ω = F·v̄/η).

    [W], [-] -> [W]"""
    return np.asarray(max_power_w, float) * np.asarray(gear_efficiency, float)


def drivetrain_limits(drivetrain, wheel_radius_m) -> tuple[float, float]:
    """The wheel force and wheel power limits of an MMPEVEM drivetrain
    (:class:`roadload.physics.drivetrain.MMPEVEMDrivetrain`) and its wheel radius [m].

    The torque limit is ``maximumTorque`` or the top of the loss map's torque axis,
    whichever is lower: above the axis the loss is undefined and SUMO's MMPEVEM returns
    NaN (CharacteristicMap::eval; SUMO's VW_ID3.xml: 310 N·m against an axis that ends
    at 308.2079 N·m).

    Returns
    -------
    (float, float)
        F_max [N] (:func:`wheel_force_limit_n`) and the power limit F·v̄ [W]
        (:func:`wheel_power_limit_w`).
    """
    d = drivetrain
    torque = min(float(d.max_torque_nm), float(d.power_loss_map.torque_nm[-1]))
    return (float(wheel_force_limit_n(torque, d.gear_ratio, d.gear_efficiency, wheel_radius_m)),
            float(wheel_power_limit_w(d.max_power_w, d.gear_efficiency)))


def _demand(a, v0, h, inertial_mass_kg, grade_n, other_n, half_rho_cda, exact_climb):
    """F(a) and F(a)·v̄(a) of the step (module notes); scalars or arrays alike (compiled
    by :mod:`roadload.physics.kernel`). [N], [W]"""
    v_mean = v0 + h * a
    force = inertial_mass_kg * a + other_n + half_rho_cda * v_mean * v_mean
    if exact_climb:  # uphill: w = v_end/v̄ (= 2 from rest); downhill w = 1 (more demand)
        moving = 1.0 * (v_mean > 0.0)
        w = moving * ((v0 + 2.0 * h * a) / (v_mean + (1.0 - moving))) + (1.0 - moving) * 2.0
        up = 1.0 * (grade_n > 0.0)
        force = force + up * (grade_n * w) + (1.0 - up) * grade_n
    else:
        force = force + grade_n
    return force, force * v_mean


def _ok(a, v0, h, m_i, grade, roll, k, f_max, p_max, exact_climb):
    """Both limits hold at a (:func:`_demand`); scalars or arrays alike. [bool]"""
    f, p = _demand(a, v0, h, m_i, grade, roll, k, exact_climb)
    return (f <= f_max) & (p <= p_max)


def within_limits(accel_mps2, speed_mps, sin_grade, cos_grade, dt_s, mass_kg,
                  inertial_mass_kg, roll_coefficient, half_rho_cda, max_force_n, max_power_w,
                  g_mps2=9.80665, exact_climb=False):
    """Whether a step at ``accel_mps2`` [m/s²] keeps the wheels' demand within both limits
    (F ≤ F_max and F·v̄ ≤ P_max, module notes); the other parameters as for
    :func:`max_acceleration`. [bool]"""
    m = np.asarray(mass_kg, float) * g_mps2
    return _ok(np.asarray(accel_mps2, float), np.asarray(speed_mps, float), 0.5 * float(dt_s),
               inertial_mass_kg, m * sin_grade, m * roll_coefficient * cos_grade, half_rho_cda,
               max_force_n, max_power_w, exact_climb)


def accel_cap(v0, sin_g, cos_g, dt, m, m_i, c_rr, k, f_max, p_max, top, g, exact_climb):
    """:func:`max_acceleration` of one vehicle (scalars; its parameters in the same
    order, ``g`` for ``g_mps2``). Plain Python that numba compiles as it is
    (:mod:`roadload.physics.kernel`, for the drivetrain limiter's loop
    :func:`roadload.sim.loops.drivetrain_caps`). [m/s²]"""
    h = 0.5 * dt
    grade = m * g * sin_g
    roll = m * g * c_rr * cos_g
    alpha = m_i / h
    g_lin, g_const = grade, 0.0
    if exact_climb and grade > 0.0:
        g_lin, g_const = 2.0 * grade, -grade * v0
    b0 = roll - alpha * v0 + g_lin
    a = top
    for j in range(2):  # the torque limit F·u − F_max·u = 0, the power limit F·u − P_max = 0
        cap = f_max if j == 0 else p_max
        if not np.isfinite(cap):
            continue
        b = b0 - f_max if j == 0 else b0
        c = g_const if j == 0 else g_const - p_max
        u = (-b + np.sqrt(max(b * b - 4.0 * alpha * c, 0.0))) / (2.0 * alpha)
        for _ in range(NEWTON_ITERATIONS):
            u = u - ((k * u + alpha) * u * u + b * u + c) / ((3.0 * k * u + 2.0 * alpha) * u + b)
        if np.isfinite(u):
            a = min(a, (u - v0) / h)
    stop = -v0 / dt
    a = max(a - 1e-12 * (1.0 + abs(a)), stop) if a < top else top
    if a > stop and not _ok(a, v0, h, m_i, grade, roll, k, f_max, p_max, exact_climb):
        lo, hi = stop, a  # (rare) the Newton result is not admissible: bisect below it
        for _ in range(BISECTIONS):
            mid = 0.5 * (lo + hi)
            if _ok(mid, v0, h, m_i, grade, roll, k, f_max, p_max, exact_climb):
                lo = mid
            else:
                hi = mid
        a = lo
    return a


def max_acceleration(speed_mps, sin_grade, cos_grade, dt_s, mass_kg, inertial_mass_kg,
                     roll_coefficient, half_rho_cda, max_force_n, max_power_w, ceiling_mps2,
                     g_mps2=9.80665, exact_climb=False):
    """The highest step acceleration at which the wheels' demand stays within the limits.

    Parameters
    ----------
    speed_mps : array_like
        v0, the speed at the start of the step (the end of the step just done). [m/s]
    sin_grade, cos_grade : array_like
        sin θ and cos θ of the road grade under the vehicle, θ positive uphill. [-]
    dt_s : float
        Step length Δt. [s]
    mass_kg : array_like
        m, for grade and rolling. [kg]
    inertial_mass_kg : array_like
        m_i = m + m_rot, for the inertia. [kg]
    roll_coefficient : array_like
        c_rr (times the road surface's factor). [-]
    half_rho_cda : array_like
        ½·ρ·c_d·A. [kg/m]
    max_force_n : array_like
        F_max, the torque limit at the wheels (inf: none; :func:`wheel_force_limit_n`). [N]
    max_power_w : array_like
        P_max, the power limit at the wheels (inf: none; :func:`wheel_power_limit_w`). [W]
    ceiling_mps2 : array_like
        The highest acceleration of interest (SUMO's ``accel`` of the vType): the
        result is never above it. [m/s²]
    g_mps2 : float
        Gravitational acceleration. [m/s²]
    exact_climb : bool
        The book charges the grade as m·g·Δz (the default mode): w = v_end/v̄ uphill
        (module notes).

    Returns
    -------
    numpy.ndarray or float
        a_max: the ceiling where the demand at the ceiling is within both limits, else
        the highest admissible a (module notes: to about 1e-12 m/s² below the root), and
        −v0/Δt (the vehicle stops; it cannot go backwards) where even that is not
        admissible. [m/s²]

    Notes
    -----
    Each vehicle is :func:`accel_cap` (the one copy of the rule, which the limiter's
    compiled loop runs too).
    """
    inputs = np.broadcast_arrays(
        *(np.asarray(x, float) for x in (speed_mps, sin_grade, cos_grade, mass_kg,
                                         inertial_mass_kg, roll_coefficient, half_rho_cda,
                                         max_force_n, max_power_w, ceiling_mps2)))
    shape = inputs[0].shape
    v0, sin_g, cos_g, m, m_i, c_rr, k, f_max, p_max, top = (x.ravel().tolist() for x in inputs)
    dt, g, climb = float(dt_s), float(g_mps2), bool(exact_climb)
    with np.errstate(invalid="ignore", over="ignore", divide="ignore"):
        out = np.array([accel_cap(*x, g, climb) for x in zip(
            v0, sin_g, cos_g, [dt] * len(v0), m, m_i, c_rr, k, f_max, p_max, top)],
            dtype=float).reshape(shape)
    return out if shape else float(out)
