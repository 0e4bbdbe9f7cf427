"""One simulation step for all vehicles: forces, wheel loads, traction and energy.

This is the function the SUMO step listener, the FCD reader and the drive-cycle runner
all call, once per step with arrays over vehicles. Pure NumPy.

Integration rules
-----------------
A step of length Δt is described, as SUMO does, by the speed v at the *end* of the step
and the acceleration a over it; the speed at the start is v_prev = v − a·Δt (clipped at
0, since a vehicle that stops within a step reports the mean deceleration).

``midpoint`` (default)
    The forces are evaluated at the mid-step speed v_mid = (v_prev + v)/2 with the mean
    acceleration ā = (v − v_prev)/Δt, and E = F(v_mid, ā)·v_mid·Δt. The inertia term then
    equals ½·(m + m_rot)·(v² − v_prev²) exactly, and the resistive terms are integrated by
    the midpoint rule (second-order accurate).
``sumo``
    SUMO's ``Energy`` model (HelpersEnergy.cpp): the resistive forces at the end-of-step
    speed v, E = F(v)·v·Δt, plus the exact kinetic energy ½·(m + m_rot)·(v² − v_prev²).

Either way the energy components add up to the wheel energy, and the battery energy
follows from the mean wheel power E_wheel/Δt through :func:`roadload.physics.battery.battery_power`.
"""

from __future__ import annotations

import numpy as np

from roadload.physics import core
from roadload.physics.battery import battery_power
from roadload.physics.constants import DEFAULT_SETTINGS, ModelSettings
from roadload.physics.loads import AxleLoads, Traction, WheelLoads, traction, wheel_loads_by_share
from roadload.physics.forces import RoadLoad
from roadload.physics.vehicle import VehicleArrays


class StepResult:
    """Everything computed for one step; arrays over vehicles.

    Computed at once: ``speed_mps``, ``accel_mps2`` (the evaluation speed and acceleration
    of the rule) [m/s, m/s²]; ``forces`` (:class:`roadload.physics.forces.RoadLoad`) [N, W];
    ``axles`` (normal load per axle) [N]; ``battery`` (:class:`roadload.physics.battery.BatteryPower`
    for the mean step power) [W]; ``battery_j`` (net battery energy of the step) [J];
    ``wheel_j`` (energy at the wheels) [J]; ``distance_m`` [m].

    Derived on first access (each is a few array multiplications that a caller may not
    need every step, and at 10⁵ vehicles every array pass counts): ``wheels`` (normal
    force per wheel) [N]; ``traction`` (force and torque per wheel, slip flag) [N, N·m];
    ``roll_j``, ``grade_j``, ``aero_j``, ``inertia_j`` (energy of each component) [J].
    The components add up to ``wheel_j``.
    """

    __slots__ = ("speed_mps", "accel_mps2", "forces", "axles", "battery", "battery_j",
                 "wheel_j", "distance_m", "_vehicles", "_cache")

    def __init__(self, speed_mps, accel_mps2, forces, axles, battery, battery_j, wheel_j,
                 distance_m, vehicles, known=None):
        self.speed_mps = speed_mps
        self.accel_mps2 = accel_mps2
        self.forces = forces
        self.axles = axles
        self.battery = battery
        self.battery_j = battery_j
        self.wheel_j = wheel_j
        self.distance_m = distance_m
        self._vehicles = vehicles
        # components the step computed otherwise than force × distance (SUMO's kinetic
        # energy, the exact climb); the others are derived on first access
        self._cache = dict(known or {})

    def _cached(self, key, fn):
        try:
            return self._cache[key]
        except KeyError:
            value = self._cache[key] = fn()
            return value

    @property
    def wheels(self) -> WheelLoads:
        """Normal force under each wheel (eqs 7–10). [N]"""
        return self._cached("wheels", lambda: wheel_loads_by_share(
            self.axles, self._vehicles.left_share, self._vehicles.right_share))

    @property
    def traction(self) -> Traction:
        """Force and torque at each wheel, and the slip flag (eq 1, eqs 27/30)."""
        p = self._vehicles
        return self._cached("traction", lambda: traction(
            self.forces.total_n, self.axles, drive_code=p.drive_code,
            wheel_radius_m=p.wheel_radius_m, mu_peak=p.mu_peak))

    @property
    def roll_j(self):
        """Rolling-resistance energy of the step. [J]"""
        return self._cached("roll_j", lambda: self.forces.roll_n * self.distance_m)

    @property
    def grade_j(self):
        """Grade energy of the step (negative downhill); m·g·Δz when the climb was given. [J]"""
        return self._cached("grade_j", lambda: self.forces.grade_n * self.distance_m)

    @property
    def aero_j(self):
        """Aerodynamic energy of the step. [J]"""
        return self._cached("aero_j", lambda: self.forces.aero_n * self.distance_m)

    @property
    def inertia_j(self):
        """Inertia energy of the step, ½·(m + m_rot)·(v² − v_prev²). [J]"""
        # with the midpoint rule exactly F_inertia·distance
        return self._cached("inertia_j", lambda: self.forces.inertia_n * self.distance_m)


def step_kinematics(speed_mps, accel_mps2, dt_s, rule="midpoint"):
    """Evaluation speed and acceleration of a step, and the start-of-step speed.

    Parameters
    ----------
    speed_mps : numeric
        Speed at the end of the step. [m/s]
    accel_mps2 : numeric
        Acceleration over the step. [m/s²]
    dt_s : float
        Step length. [s]
    rule : {"midpoint", "sumo"}

    Returns
    -------
    v_eval, a_eval, v_prev : numpy.ndarray
        [m/s], [m/s²], [m/s]
    """
    return core.kinematics(np.asarray(speed_mps, dtype=float),
                           np.asarray(accel_mps2, dtype=float), dt_s, rule == "sumo")


def evaluate_step(speed_mps, accel_mps2, grade_rad, curvature_1pm, dt_s,
                  vehicles: VehicleArrays, settings: ModelSettings = DEFAULT_SETTINGS,
                  head_wind_mps=0.0, cross_wind_mps=0.0, *, sin_grade=None,
                  cos_grade=None, climb_m=None) -> StepResult:
    """Road load, wheel loads, traction and energy of one step for all vehicles.

    The functions of :mod:`roadload.physics.core` on arrays over vehicles (the step
    listener's compiled loop evaluates the same functions per vehicle), with the
    per-vehicle coefficients precomputed by :class:`VehicleArrays`; the documented
    :func:`roadload.physics.forces.road_load`, :func:`roadload.physics.loads.axle_loads`,
    :func:`roadload.physics.loads.traction` and :func:`roadload.physics.battery.battery_power`
    are built on the same functions.

    Parameters
    ----------
    speed_mps : numeric
        Speed at the end of the step. [m/s]
    accel_mps2 : numeric
        Acceleration over the step. [m/s²]
    grade_rad : numeric
        Grade under each vehicle, positive uphill. [rad]
    curvature_1pm : numeric
        Vertical curvature κ (+ crest, − dip). [1/m]
    dt_s : float
        Step length. [s]
    vehicles : VehicleArrays
        Parameters, one entry per vehicle.
    settings : ModelSettings
        g, ρ, the rolling form, the integration rule and where P_aux enters.
    head_wind_mps, cross_wind_mps : numeric
        Wind components along and across each vehicle. [m/s]
    sin_grade, cos_grade : numeric, optional
        sin θ and cos θ when the caller already has them (the lane index stores them
        per road piece); then ``grade_rad`` is not used. [-]
    climb_m : numeric, optional
        Height gained over the step, z_end − z_start. When given, the grade energy of
        the step is m·g·Δz exactly instead of m·g·sin θ·v·Δt with θ sampled once per
        step: over a trip the grade energy then telescopes to m·g·(z_arrival −
        z_departure) whatever the step length. The grade *force* (for the wheel loads,
        traction and the power) still comes from θ. [m]
    """
    p = vehicles
    g = settings.g_mps2
    rule_sumo = settings.rule == "sumo"
    v_end = np.asarray(speed_mps, dtype=float)
    v, a, v_prev = core.kinematics(v_end, np.asarray(accel_mps2, dtype=float), dt_s, rule_sumo)
    if sin_grade is None:
        sin_grade = np.sin(grade_rad)
    if cos_grade is None:
        cos_grade = np.cos(grade_rad)
    have_head, have_cross = bool(np.any(head_wind_mps)), bool(np.any(cross_wind_mps))
    roll, grade, aero, inertia, total, wheel_power, g_sin = core.road_load(
        v, a, sin_grade, cos_grade, p.roll_mass_kg, p.mass_kg,
        (0.5 * settings.air_density_kgpm3) * p.cd_area_m2, p.inertial_mass_kg, p.yaw_drag_k,
        head_wind_mps, cross_wind_mps, g, settings.rolling_cos_grade, have_head, have_cross)
    forces = RoadLoad(roll, grade, aero, inertia, total, wheel_power)
    axles = AxleLoads(*core.axle_loads(v, a, cos_grade, g_sin, curvature_1pm, p.mass_kg,
                                       p.front_static_share, p.mass_h_over_l_kg, g))
    exact = climb_m is not None
    vdt, wheel_j, mean_wheel_power, inertia_j, grade_j = core.step_energy(
        v_end, v, v_prev, dt_s, total, grade, inertia, wheel_power, p.mass_kg,
        p.inertial_mass_kg, climb_m, g, rule_sumo, exact)
    # the inertia and grade energy come with the step (SUMO's kinetic energy, the exact
    # climb); the other components are derived on first access
    known = {"inertia_j": inertia_j, "grade_j": grade_j}
    batt = battery_power(mean_wheel_power, propulsion_efficiency=p.propulsion_efficiency,
                         recuperation_efficiency=p.recuperation_efficiency,
                         aux_power_w=p.aux_power_w, max_regen_power_w=p.max_regen_power_w,
                         aux_before_efficiency=settings.aux_before_efficiency)
    return StepResult(v, a, forces, axles, batt, batt.battery_w * dt_s, wheel_j, vdt, p, known)


def drivetrain_step(vehicles: VehicleArrays, maps, speed_mps, accel_mps2, sin_grade, cos_grade,
                    eval_speed_mps, wheel_j, total_n, dt_s,
                    settings: ModelSettings = DEFAULT_SETTINGS):
    """The battery side of MMPEVEM vehicles: their drivetrain fed by the step's road load.

    Default (midpoint rule): this project's road load (cos θ, wind, the exact climb)
    as the wheel force F = E_wheel/(Δt·v̄) at the step's evaluation speed v̄
    (:func:`roadload.physics.drivetrain.wheel_input`). With SUMO's rule
    (``settings.rule == "sumo"``, ``--sumo-compat``): SUMO's MMPEVEM road load
    (:func:`roadload.physics.drivetrain.sumo_traction`: end-of-step speed and the
    step's acceleration, v̄ = v − a·Δt/2, ρ = 1.204 kg/m³, g = 9.80665 m/s², Θ/r² as
    the rotating mass, no wind), which is what SUMO's battery device integrates
    (MSDevice_Battery::notifyMoveInternal → HelpersMMPEVEM::compute). Then the
    drivetrain of :func:`roadload.physics.drivetrain.drivetrain_power` (gear, limits,
    loss map, battery resistance).

    Parameters
    ----------
    vehicles : VehicleArrays
        Their parameters, all with a drivetrain (``mmpevem`` 1).
    maps : roadload.physics.drivetrain.MapStack
        The loss maps ``vehicles.map_index`` points into.
    speed_mps, accel_mps2 : numpy.ndarray
        End-of-step speed and the step's acceleration (as given to :func:`evaluate_step`).
        [m/s], [m/s²]
    sin_grade, cos_grade : numpy.ndarray
        sin θ and cos θ of the step's grade (SUMO's slope with ``--grade-source sumo``). [-]
    eval_speed_mps, wheel_j, total_n : numpy.ndarray
        From :func:`evaluate_step` of these vehicles (``StepResult.speed_mps``,
        ``.wheel_j``, ``.forces.total_n``): the evaluation speed [m/s], the wheel energy
        [J] and the tractive force [N] of the step (not read with SUMO's rule).
    dt_s : float
        Step length. [s]
    settings : ModelSettings

    Returns
    -------
    DrivetrainPower, BatteryPower
        The drivetrain [W, rpm, N·m, flags], and its battery side as a
        :class:`roadload.physics.battery.BatteryPower` (battery = the cells' power incl.
        P_aux and R·I²; traction and regen = its part beyond P_aux either way; the
        friction brakes take what the recuperation limits leave). [W]
    """
    from roadload.physics.battery import BatteryPower
    from roadload.physics.drivetrain import (DrivetrainArrays, drivetrain_power,
                                             sumo_traction, wheel_input)

    p = vehicles
    if settings.rule == "sumo":
        force, speed = sumo_traction(np.asarray(speed_mps, float), np.asarray(accel_mps2, float),
                                     sin_grade, cos_grade, dt_s, p.mass_kg, p.wheel_radius_m,
                                     p.moment_of_inertia_kgm2, p.roll_coefficient,
                                     p.drag_coefficient, p.front_area_m2)
    else:
        force, speed = wheel_input(eval_speed_mps, wheel_j, total_n, dt_s)
    d = DrivetrainArrays(*(getattr(p, name) for name in DrivetrainArrays._fields[:-2]),
                         map_index=p.map_index, maps=maps)
    out = drivetrain_power(force, speed, d)
    net = out.battery_w - p.aux_power_w
    return out, BatteryPower(out.battery_w, np.maximum(net, 0.0), np.maximum(-net, 0.0),
                             p.aux_power_w, out.friction_brake_w)


def sumo_wheel_split(res: StepResult, mask, vehicles: VehicleArrays, speed_mps, accel_mps2,
                     sin_grade, cos_grade, dt_s: float) -> None:
    """With SUMO's rule, give the MMPEVEM entries of ``res`` (``mask``; ``vehicles`` are
    those entries) the forces and wheel energies of SUMO's MMPEVEM road load
    (:func:`roadload.physics.drivetrain.sumo_traction_parts`), the road load their
    drivetrain is fed with, so that the report's split adds up to the battery energy:
    battery = wheel + gear loss + friction brakes − deficit + motor loss + P_aux + R·I²
    (issue 27; before, the wheel columns were those of the Energy model). Each part's
    energy is part·(v̄·Δt), the wheel energy F·(v̄·Δt), as the compiled step
    (:mod:`roadload.physics.kernel`) books them. Changes ``res`` in place.

    [m/s], [m/s²], [-], [-], [s]"""
    from roadload.physics.drivetrain import sumo_traction_parts

    p = vehicles
    pick = lambda x: np.broadcast_to(np.asarray(x, float), mask.shape)[mask]  # noqa: E731
    f_in, f_gr, f_rr, f_d, v_mean = sumo_traction_parts(
        pick(speed_mps), pick(accel_mps2), pick(sin_grade), pick(cos_grade), dt_s, p.mass_kg,
        p.wheel_radius_m, p.moment_of_inertia_kgm2, p.roll_coefficient, p.drag_coefficient,
        p.front_area_m2)
    total = f_in + f_gr + f_rr + f_d
    w_dt = v_mean * dt_s
    energies = {"roll_j": f_rr * w_dt, "grade_j": f_gr * w_dt, "aero_j": f_d * w_dt,
                "inertia_j": f_in * w_dt}
    for key, value in energies.items():
        full = np.array(np.broadcast_to(getattr(res, key), mask.shape), dtype=float)
        full[mask] = value
        res._cache[key] = full
    wheel = np.array(np.broadcast_to(res.wheel_j, mask.shape), dtype=float)
    wheel[mask] = total * w_dt
    res.wheel_j = wheel
    forces = []
    for name, value in zip(RoadLoad._fields, (f_rr, f_gr, f_d, f_in, total, total * v_mean)):
        full = np.array(np.broadcast_to(getattr(res.forces, name), mask.shape), dtype=float)
        full[mask] = value
        forces.append(full)
    res.forces = RoadLoad(*forces)
