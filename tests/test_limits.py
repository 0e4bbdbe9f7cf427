"""Drivetrain limits in traffic (``--limits enforce``): the pure computation
(roadload.physics.limits) against hand-computed references, and the loop with the real
SUMO (roadload.sim.limits): one VW ID.3 from rest up a 1 km 12 % climb against the
limited motor's equation of motion integrated independently (scipy's solve_ivp)."""

from __future__ import annotations

import json
import math
import subprocess
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest

from roadload.physics import limits
from roadload.physics.drivetrain import DrivetrainArrays, drivetrain_power
from sumo_builders import HILLTOWN

G = 9.80665


# ------------------------------------------------------------------ pure computation

def test_torque_limit_without_drag_is_newtons_second_law():
    # m_i·a = F_max − m·g·sin θ (c_rr = 0, no drag): (3000 − 1000·10·0.1)/1000 = 2.0 m/s²
    a = limits.max_acceleration(10.0, 0.1, 1.0, 1.0, 1000.0, 1000.0, 0.0, 0.0, 3000.0,
                                math.inf, 9.0, g_mps2=10.0)
    assert a == pytest.approx(2.0, rel=1e-11) and a <= 2.0  # (admissible: just below)


def test_torque_limit_with_drag_is_the_root_of_the_quadratic():
    # v̄ = 10 + a/2 (Δt = 1 s), k = 0.5 kg/m: 1000·a + 1000 + 0.5·(10 + a/2)² = 3000, i.e.
    # 0.125·a² + 1005·a − 1950 = 0, a = (−1005 + √(1005² + 975))/0.25 = 1.9398304798 m/s²
    a = limits.max_acceleration(10.0, 0.1, 1.0, 1.0, 1000.0, 1000.0, 0.0, 0.5, 3000.0,
                                math.inf, 9.0, g_mps2=10.0)
    assert a == pytest.approx(1.9398304798146, rel=1e-11)


def test_power_limit_is_the_root_of_the_cubic():
    # no drag: (1000·a + 1000)·(10 + a/2) = 20000 W, i.e. a² + 21·a − 20 = 0,
    # a = (−21 + √521)/2 = 0.9127122105 m/s²
    a = limits.max_acceleration(10.0, 0.1, 1.0, 1.0, 1000.0, 1000.0, 0.0, 0.0, math.inf,
                                20000.0, 9.0, g_mps2=10.0)
    assert a == pytest.approx(0.9127122105133, rel=1e-11)


def test_the_exact_climb_charges_the_grade_over_sumo_s_displacement():
    # w = v_end/v̄ = (10 + a)/(10 + a/2): 1000·a + 1000·(10 + a)/(10 + a/2) = 3000, i.e.
    # 500·a² + 9500·a − 20000 = 0, a² + 19·a − 40 = 0, a = (−19 + √521)/2 = 1.9127122105
    a = limits.max_acceleration(10.0, 0.1, 1.0, 1.0, 1000.0, 1000.0, 0.0, 0.0, 3000.0,
                                math.inf, 9.0, g_mps2=10.0, exact_climb=True)
    assert a == pytest.approx(1.9127122105133, rel=1e-11)
    # from rest w = 2: 1000·a + 2000 = 3000, a = 1 m/s²
    a = limits.max_acceleration(0.0, 0.1, 1.0, 1.0, 1000.0, 1000.0, 0.0, 0.0, 3000.0,
                                math.inf, 9.0, g_mps2=10.0, exact_climb=True)
    assert a == pytest.approx(1.0, rel=1e-11)
    # downhill w = 1 (the demand is not lowered)
    a = limits.max_acceleration(10.0, -0.1, 1.0, 1.0, 1000.0, 1000.0, 0.0, 0.0, 3000.0,
                                math.inf, 9.0, g_mps2=10.0, exact_climb=True)
    assert a == pytest.approx(4.0, rel=1e-11)


def test_the_smaller_limit_and_the_ceiling_win():
    args = (10.0, 0.1, 1.0, 1.0, 1000.0, 1000.0, 0.0, 0.0)
    assert limits.max_acceleration(*args, 3000.0, 20000.0, 9.0, g_mps2=10.0) == pytest.approx(
        0.9127122105133, rel=1e-11)
    assert limits.max_acceleration(*args, 1500.0, 20000.0, 9.0, g_mps2=10.0) == pytest.approx(
        0.5, rel=1e-11)  # (1500 − 1000)/1000
    assert limits.max_acceleration(*args, 3000.0, 20000.0, 0.3, g_mps2=10.0) == 0.3
    assert limits.max_acceleration(*args, math.inf, math.inf, 2.6, g_mps2=10.0) == 2.6


def test_too_little_power_for_the_climb_decelerates_but_never_backwards():
    # (1000·a + 1000)·(20 + a/2) = 10000: 500·a² + 20500·a + 10000 = 0, i.e.
    # a² + 41·a + 20 = 0, a = (−41 + √1601)/2 = −0.4937509763 m/s²
    a = limits.max_acceleration(20.0, 0.1, 1.0, 1.0, 1000.0, 1000.0, 0.0, 0.0, math.inf,
                                10000.0, 9.0, g_mps2=10.0)
    assert a == pytest.approx(-0.4937509762574, rel=1e-11)
    # a torque limit below the grade force: (100 − 1000)/1000 = −0.9 m/s², and from
    # 0.5 m/s the vehicle stops within the step (a = −v0/Δt = −0.5 m/s²)
    assert limits.max_acceleration(2.0, 0.1, 1.0, 1.0, 1000.0, 1000.0, 0.0, 0.0, 100.0,
                                   math.inf, 9.0, g_mps2=10.0) == pytest.approx(-0.9, rel=1e-11)
    assert limits.max_acceleration(0.5, 0.1, 1.0, 1.0, 1000.0, 1000.0, 0.0, 0.0, 100.0,
                                   math.inf, 9.0, g_mps2=10.0) == -0.5


def test_vectorised_equals_one_vehicle_at_a_time():
    rng = np.random.default_rng(3)
    n = 200
    v0 = rng.uniform(0, 35, n)
    th = rng.uniform(-0.15, 0.15, n)
    args = (np.sin(th), np.cos(th), 0.5, rng.uniform(900, 2500, n), None,
            rng.uniform(0.006, 0.015, n), rng.uniform(0.3, 0.9, n),
            np.where(rng.random(n) < 0.3, np.inf, rng.uniform(3000, 9000, n)),
            np.where(rng.random(n) < 0.3, np.inf, rng.uniform(20e3, 150e3, n)),
            rng.uniform(1.5, 3.0, n))
    m = args[3]
    args = args[:4] + (m * 1.05,) + args[5:]
    a = limits.max_acceleration(v0, *args)
    one = [limits.max_acceleration(v0[i], *(x if np.ndim(x) == 0 else x[i] for x in args))
           for i in range(n)]
    np.testing.assert_array_equal(a, np.array(one, dtype=float))
    assert (a <= args[-1]).all() and (a >= -v0 / 0.5).all()
    # a_max is admissible; where it is below the ceiling, 1e-9 m/s² more is not
    for climb in (False, True):
        a = limits.max_acceleration(v0, *args, exact_climb=climb)
        assert limits.within_limits(a, v0, *args[:-1], exact_climb=climb).all()
        bound = (a < args[-1]) & (a > -v0 / 0.5)
        assert bound.sum() > 20
        assert not limits.within_limits(a + 1e-9, v0, *args[:-1], exact_climb=climb)[bound].any()


def _id3():
    from roadload.io.vtypes import resolve_vehicle

    return resolve_vehicle("mmpevem:VW_ID3")


@pytest.mark.parametrize("v0, sin_g", [(0.0, 0.119), (5.0, 0.119), (12.0, 0.06), (25.0, 0.119),
                                       (30.0, 0.02)])
def test_the_booked_step_at_the_limit_is_just_within_the_id3_drivetrain(v0, sin_g):
    """At a_max the step's wheel force at v̄ (the booked step: v_end = v0 + a·Δt) is at the
    MMPEVEM drivetrain's limit: just below it passes, 1 % more is capped (and SUMO would
    give NaN)."""
    p = _id3()
    d = p.drivetrain
    dt = 1.0
    cos_g = math.sqrt(1 - sin_g ** 2)
    k = 0.5 * 1.2041 * p.drag_coefficient * p.front_area_m2
    m_i = p.mass_kg + p.rotating_mass_kg
    f_max, p_max = limits.drivetrain_limits(d, p.wheel_radius_m)
    a = float(limits.max_acceleration(v0, sin_g, cos_g, dt, p.mass_kg, m_i, p.roll_coefficient,
                                      k, f_max, p_max, 50.0))
    arrays = DrivetrainArrays.from_params([p])

    def flagged(scale):
        v_mean = v0 + 0.5 * a * scale * dt
        force = (m_i * a * scale + p.mass_kg * G * (sin_g + p.roll_coefficient * cos_g)
                 + k * v_mean ** 2)
        out = drivetrain_power(np.array([force]), np.array([v_mean]), arrays)
        return bool(out.torque_limited[0] or out.power_limited[0]), out

    below, out = flagged(1 - 1e-9)
    assert not below and out.valid[0]
    above, out = flagged(1.01)
    assert above and not out.valid[0]


# ------------------------------------------------------------------ with the real SUMO

CLIMB_GRADE = 0.12
ROAD_M = 1100.0  # along the road: the 1 km of the climb and some more to drive on


def _climb(directory: Path, vtype: ET.Element, step_s: float, depart_speed: str = "0") -> Path:
    """A straight one-lane road rising at 12 % (3-D length 1100 m, lane speed 50 m/s), one
    vehicle from its start, the given vType; returns the .sumocfg."""
    from roadload.io.sumo_tools import binary

    th = math.atan(CLIMB_GRADE)
    (directory / "n.nod.xml").write_text(
        f'<nodes><node id="a" x="0" y="0" z="0"/><node id="b" x="{ROAD_M * math.cos(th):.6f}" '
        f'y="0" z="{ROAD_M * math.sin(th):.6f}"/></nodes>')
    (directory / "n.edg.xml").write_text(
        '<edges><edge id="climb" from="a" to="b" numLanes="1" speed="50"/></edges>')
    subprocess.run([str(binary("netconvert")), "-n", "n.nod.xml", "-e", "n.edg.xml", "-o",
                    "n.net.xml", "--no-turnarounds"], cwd=directory, check=True,
                   capture_output=True)
    root = ET.Element("routes")
    root.append(vtype)
    ET.SubElement(root, "route", id="r", edges="climb")
    ET.SubElement(root, "vehicle", id="ev", type=vtype.get("id"), route="r", depart="0",
                  departSpeed=depart_speed, departPos="0")
    ET.ElementTree(root).write(directory / "r.rou.xml")
    cfg = directory / "climb.sumocfg"
    cfg.write_text(f'<configuration><input><net-file value="n.net.xml"/><route-files '
                   f'value="r.rou.xml"/></input><time><begin value="0"/><end value="300"/>'
                   f'<step-length value="{step_s}"/></time></configuration>')
    return cfg


def _id3_vtype() -> ET.Element:
    """SUMO's own VW_ID3.xml vType, with a car-following model that asks for more than the
    motor can give (accel 5 m/s², no dawdling, 50 m/s top speed)."""
    from roadload.io.sumo_tools import sumo_home

    vt = ET.parse(sumo_home() / "data/emissions/MMPEVEM/VW_ID3.xml").getroot().find("vType")
    for k, v in dict(id="id3", accel="5", decel="4.5", sigma="0", maxSpeed="50",
                     speedFactor="1", speedDev="0").items():
        vt.set(k, v)
    return vt


def _drive(cfg: Path, mode: str, tripinfo: Path | None = None, exact_climb=None):
    from roadload.sim.runner import RunOptions, run

    extra = ("--tripinfo-output", str(tripinfo)) if tripinfo else ()
    r = run(RunOptions(config=cfg, limits=mode, trace=("ev",), surfaces=False, progress=False,
                       sumo_args=extra, exact_climb=exact_climb))
    tr = r.listener.traces()
    return r, {k: np.asarray(tr[k]) for k in ("time_s", "speed_mps", "pos_m", "wheel_power_w",
                                               "accel_mps2")}


def _at_1km(tr) -> tuple[float, float]:
    """Time and speed where SUMO's lane position has advanced 1000 m from the start."""
    d = tr["pos_m"] - 0.0  # departPos 0: the front starts at 0
    i = int(np.searchsorted(d, 1000.0))
    w = (1000.0 - d[i - 1]) / (d[i] - d[i - 1])
    t0 = tr["time_s"][0] - (tr["time_s"][1] - tr["time_s"][0])  # the insertion step
    return (tr["time_s"][i - 1] + w * (tr["time_s"][i] - tr["time_s"][i - 1]) - t0,
            tr["speed_mps"][i - 1] + w * (tr["speed_mps"][i] - tr["speed_mps"][i - 1]))


def _reference(mass, m_i, c_rr, k, f_max, p_max, a_ceiling):
    """The limited motor's equation of motion on the climb, integrated by scipy:
    m_i·dv/dt = min(F_max, P_max/v, m_i·a_ceiling + R(v)) − R(v), R = m·g·(sin θ + c_rr·cos θ)
    + k·v², dx/dt = v, from rest; returns (dense solution, time and speed at 1000 m)."""
    from scipy.integrate import solve_ivp

    th = math.atan(CLIMB_GRADE)
    grade = mass * G * (math.sin(th) + c_rr * math.cos(th))

    def rhs(t, y):
        v = y[1]
        resist = grade + k * v * v
        drive = min(f_max, p_max / v if v > 0 else math.inf, m_i * a_ceiling + resist)
        return [v, (drive - resist) / m_i]

    def at_1km(t, y):
        return y[0] - 1000.0
    at_1km.terminal = True
    sol = solve_ivp(rhs, (0.0, 300.0), [0.0, 0.0], events=at_1km, rtol=1e-10, atol=1e-10,
                    max_step=0.05, dense_output=True)
    return sol, float(sol.t_events[0][0]), float(sol.y_events[0][0][1])


@pytest.fixture(scope="module")
def id3_climb(tmp_path_factory):
    d = tmp_path_factory.mktemp("climb")
    cfg = _climb(d, _id3_vtype(), step_s=0.1)
    return d, cfg, {m: _drive(cfg, m, d / f"tripinfo-{m}.xml") for m in ("off", "enforce")}


def test_id3_up_a_12_percent_climb_follows_the_limited_motor(id3_climb):
    from roadload.physics.constants import DEFAULT_SETTINGS

    p = _id3()
    d = p.drivetrain
    k = 0.5 * DEFAULT_SETTINGS.air_density_kgpm3 * p.drag_coefficient * p.front_area_m2
    # VW_ID3.xml: maximumTorque 310 N·m, but its loss map ends at 308.2079 N·m (above it
    # SUMO's MMPEVEM is NaN), i 10, η 0.96, r 0.3588 m -> 308.2079·9.6/0.3588 = 8246.4 N;
    # the default maximumPower 107 kW (the file's device.battery.maxPower is not read)
    # -> 0.96·107 kW = 102.72 kW at the wheels
    f_max = 308.2079 * d.gear_ratio * d.gear_efficiency / p.wheel_radius_m
    p_max = d.max_power_w * d.gear_efficiency
    assert (f_max, p_max) == pytest.approx(limits.drivetrain_limits(d, p.wheel_radius_m))
    assert f_max == pytest.approx(8246.4, abs=0.1) and p_max == pytest.approx(102720.0)
    sol, t_ref, v_ref = _reference(p.mass_kg, p.mass_kg + p.rotating_mass_kg,
                                   p.roll_coefficient, k, f_max, p_max, 5.0)
    _, _, runs = id3_climb
    r, tr = runs["enforce"]
    t_1km, v_1km = _at_1km(tr)
    assert abs(t_1km / t_ref - 1) < 0.01, (t_1km, t_ref)
    assert abs(v_1km / v_ref - 1) < 0.01, (v_1km, v_ref)
    # the whole speed profile up to 1 km, and where the torque limit gives way to power
    t = tr["time_s"] - (tr["time_s"][0] - 0.1)
    upto = t <= t_ref
    v_ode = sol.sol(t[upto])[1]
    assert np.max(np.abs(tr["speed_mps"][upto] - v_ode)) < 0.01 * v_ref
    corner = p_max / f_max  # 12.46 m/s: below it the torque limits, above it the power
    torque_phase = (tr["speed_mps"] < corner - 0.5) & upto
    assert torque_phase.sum() > 20
    # the road load's energy is the drivetrain's: no deficit, no step SUMO cannot evaluate
    assert r.info["limits"]["vehicles_limited"] == 1
    totals = r.listener.vehicle_totals()[1]
    assert totals["traction_deficit_j"][0] == 0.0 and totals["sumo_nan_steps"][0] == 0
    # without the option the car-following model's 5 m/s² takes it up faster, beyond
    # the motor (deficit, SUMO's NaN)
    free_run, free = runs["off"]
    assert _at_1km(free)[0] < 0.75 * t_ref
    totals = free_run.listener.vehicle_totals()[1]
    assert totals["traction_deficit_j"][0] > 1e6 and totals["sumo_nan_steps"][0] > 10


def test_sumo_s_own_mmpevem_has_no_nan_with_the_limits(id3_climb):
    d, _, _ = id3_climb
    bat = {m: ET.parse(d / f"tripinfo-{m}.xml").getroot().find("tripinfo/battery")
           for m in ("off", "enforce")}
    assert math.isnan(float(bat["off"].get("totalEnergyRegenerated")))  # torque limit passed
    for key in ("actualBatteryCapacity", "totalEnergyConsumed", "totalEnergyRegenerated"):
        assert math.isfinite(float(bat["enforce"].get(key))), key
    assert float(bat["enforce"].get("totalEnergyConsumed")) > 0


def _energy_vtype(power_w: float) -> ET.Element:
    vt = ET.Element("vType", id="ev", vClass="passenger", emissionClass="Energy", mass="1500",
                    accel="4", decel="4.5", sigma="0", maxSpeed="50", speedFactor="1",
                    speedDev="0")
    for k, v in (("frontSurfaceArea", "2.6"), ("airDragCoefficient", "0.35"),
                 ("rollDragCoefficient", "0.01"), ("rotatingMass", "40"),
                 ("radialDragCoefficient", "0"), ("constantPowerIntake", "100"),
                 ("maximumPower", repr(power_w))):
        ET.SubElement(vt, "param", key=k, value=v)
    return vt


def test_an_energy_vtype_with_maximum_power_climbs_at_that_power(tmp_path):
    from roadload.physics.constants import DEFAULT_SETTINGS

    power = 40000.0
    cfg = _climb(tmp_path, _energy_vtype(power), step_s=0.1)
    r, tr = _drive(cfg, "enforce")
    k = 0.5 * DEFAULT_SETTINGS.air_density_kgpm3 * 0.35 * 2.6
    _, t_ref, v_ref = _reference(1500.0, 1540.0, 0.01, k, math.inf, power, 4.0)
    t_1km, v_1km = _at_1km(tr)
    assert abs(t_1km / t_ref - 1) < 0.01 and abs(v_1km / v_ref - 1) < 0.01
    # every step's mean wheel power within the limit (the margin of 0.1 % aside)
    assert tr["wheel_power_w"].max() <= power
    assert tr["wheel_power_w"].max() > 0.99 * power


def test_too_little_power_for_the_speed_slows_the_vehicle_down(tmp_path):
    """Departing at 20 m/s up the 12 % climb with 15 kW: the drivetrain cannot hold the
    speed (a_max < 0), the speed is set step by step, falling towards the speed at which
    15 kW carry the climb, and the wheel power never exceeds 15 kW. (Without the exact
    climb, so that the trace's wheel power F_t·v̄ is the power the step is booked with.)"""
    power = 15000.0
    cfg = _climb(tmp_path, _energy_vtype(power), step_s=1.0, depart_speed="20")
    r, tr = _drive(cfg, "enforce", exact_climb=False)
    assert r.info["limits"]["speed_held_vehicle_steps"] > 5
    v = tr["speed_mps"]
    assert v[0] < 20 and (np.diff(v[:10]) < 0).all()
    assert tr["wheel_power_w"].max() <= power
    # P = (m·g·(sin θ + c_rr·cos θ) + k·v²)·v at the end: 15 kW carry 1500 kg at ~7.9 m/s
    th = math.atan(CLIMB_GRADE)
    k = 0.5 * 1.2041 * 0.35 * 2.6
    resist = lambda u: (1500 * G * (math.sin(th) + 0.01 * math.cos(th)) + k * u * u) * u  # noqa: E731
    from scipy.optimize import brentq
    v_t = brentq(lambda u: resist(u) - power, 1.0, 30.0)
    assert v[-1] == pytest.approx(v_t, rel=0.01)


def test_limits_off_is_the_run_of_before_and_enforce_without_limits_changes_nothing():
    """hilltown's EVs (an Energy vType without ``maximumPower``) have no limits: with
    ``--limits enforce`` the hook runs every step and leaves the books equal to the last
    bit to those of the default (off), in SUMO's own configuration (--sumo-compat)."""
    from numpy.testing import assert_array_equal

    from roadload.physics.constants import SUMO_COMPAT
    from roadload.sim.runner import RunOptions, run
    from sumo_builders import HILLTOWN_TEST

    books = {}
    for mode in ("off", "enforce"):
        r = run(RunOptions(config=HILLTOWN_TEST, end_s=300.0, settings=SUMO_COMPAT,
                           surfaces=False, progress=False, limits=mode))
        assert r.listener.keep_step_state is (mode == "enforce")
        books[mode] = (r.listener.vehicle_totals(), r.listener.edges.floats.copy(), r.info)
    (ma, ta), ea, ia = books["off"]
    (mb, tb), eb, ib = books["enforce"]
    assert len(ma) > 20 and ma == mb
    for k in ta:
        assert_array_equal(ta[k], tb[k], err_msg=k)
    assert_array_equal(ea, eb)
    assert ia["limits"] == {"mode": "off"}
    assert ib["limits"]["mode"] == "enforce" and ib["limits"]["vehicles_limited"] == 0


def test_run_reports_the_mode_and_rejects_an_unknown_one(tmp_path):
    from roadload.errors import UserError
    from roadload.sim.runner import RunOptions, run
    from sumo_builders import cli

    cfg = _climb(tmp_path, _id3_vtype(), step_s=1.0)
    res = cli("run", cfg, "--out", tmp_path / "out", "--limits", "enforce", "--no-figures")
    assert res.returncode == 0, res.stderr
    s = json.loads((tmp_path / "out" / "summary.json").read_text())
    assert s["limits"]["mode"] == "enforce" and s["limits"]["vehicles_limited"] == 1
    assert s["drivetrain"]["traction_deficit_wh_total"] == 0.0
    assert "drivetrain limits enforced: 1 vehicles" in res.stdout
    page = (tmp_path / "out" / "index.html").read_text()
    assert "<td>enforce (1 vehicles limited in " in page
    assert "<td>0.0 in 0 vehicles</td>" in page
    res = cli("run", cfg, "--out", tmp_path / "out2", "--limits", "maybe")
    assert res.returncode == 2 and "invalid choice: 'maybe'" in res.stderr
    assert not (tmp_path / "out2").exists()
    with pytest.raises(UserError, match="unknown limits mode 'maybe'"):
        run(RunOptions(config=cfg, limits="maybe"))


def _id3_ev_car(path: Path, root: str) -> Path:
    """SUMO's ID.3 as hilltown's ``ev_car`` (accel 2.6 m/s², maxSpeed 29 m/s) in a file
    with the root element ``root``; returns hilltown's folder."""
    vt = _id3_vtype()
    vt.set("id", "ev_car")
    vt.set("accel", "2.6")
    vt.set("maxSpeed", "29")
    path.write_text(f"<{root}>\n" + ET.tostring(vt, encoding="unicode") + f"\n</{root}>\n")
    return HILLTOWN


def test_compare_passes_the_mode_to_its_runs_and_reports_it(tmp_path):
    """``roadload compare --limits enforce`` on hilltown's network with a fleet of SUMO's
    ID.3 (the OD file's vType): every run enforces the limits, compare.json says so; the
    default is off."""
    from roadload.cli import main as cli
    from roadload.compare.engine import CompareOptions, plan

    hill = _id3_ev_car(tmp_path / "vtypes.rou.xml", "routes")
    (tmp_path / "fleet.od.xml").write_text((hill / "hilltown_test.od.xml").read_text())
    cfg = tmp_path / "fleet.sumocfg"
    cfg.write_text(f'<configuration><input><net-file value="{hill / "hilltown.net.xml"}"/>'
                   f'<route-files value="vtypes.rou.xml"/></input><time><end value="200"/>'
                   f'<step-length value="1"/></time></configuration>')
    assert {t.limits for t in plan(CompareOptions(config=str(cfg), replications=1)).tasks} == {"off"}
    p = plan(CompareOptions(config=str(cfg), replications=1, limits="enforce"))
    assert {t.limits for t in p.tasks} == {"enforce"}
    out = tmp_path / "r"
    assert cli.main(["-q", "compare", str(cfg), "--strategies", "shortest", "--replications",
                     "1", "--jobs", "1", "--out", str(out), "--limits", "enforce"]) == 0
    doc = json.loads((out / "compare.json").read_text())
    assert doc["settings"]["drivetrain limits"] == "enforce"
    trips = (out / "trips.csv").read_text().splitlines()
    assert len(trips) == 1 + 8  # hilltown_test's two OD pairs, four departures each


def test_the_limiters_loops_compiled_and_uncompiled_and_against_the_lane_index(tmp_path):
    """roadload.sim.loops.drivetrain_screen and drivetrain_caps, the limiter's step:
    compiled (ahead of time or numba's) and as plain Python the same to the last bit;
    the screen leaves out only vehicles that can take the vType's accel on their
    edge's steepest grade (and past its lanes' ends, near them); each vehicle the caps cap gets max_acceleration on the
    steepest of the lane index's grades (LaneIndex.lookup, the NumPy lookup) under its
    back, its front and its front at the end of the step; the others can take accel on
    their lane's steepest grade."""
    from roadload.io.net import lane_index
    from roadload.physics import tables
    from roadload.sim import loops
    from sumo_builders import build_net

    lanes = lane_index(build_net(tmp_path))
    n_lanes = len(lanes.lane_ids)
    zeros = np.zeros(n_lanes, np.int64)
    road = (tables.lane_rows(lanes, zeros, zeros), tables.piece_rows(lanes))
    start = np.asarray(lanes.lane_start)
    has = start[1:] > start[:-1]
    steep = np.zeros(n_lanes)
    steep[has] = np.maximum.reduceat(np.asarray(lanes.sin_grade), start[:-1][has])
    steep = np.append(steep, steep.max())
    length = np.append(np.asarray(lanes.lane_length_m, float), np.inf)
    after = np.append(np.full(n_lanes, 0.02), steep.max())  # (all known)
    edge = np.append(np.asarray(lanes.lane_edge_code, np.int64), -1)
    edge_steep = np.array([steep[edge == e].max() for e in edge])
    edge_after = np.array([after[edge == e].max() for e in edge])
    edge_length = np.array([length[edge == e].min() for e in edge])
    factor = np.ones(n_lanes + 1)
    id3 = _id3()
    f_max, p_max = limits.drivetrain_limits(id3.drivetrain, id3.wheel_radius_m)
    #      has  f_max  p_max  mass       m_i                       c_rr  k     accel len
    types = np.array([[0.0, np.inf, np.inf, 1500.0, 1550.0, 0.01, 0.4, 2.6, 4.5],
                      [1.0, f_max, p_max, id3.mass_kg, id3.mass_kg + id3.rotating_mass_kg,
                       id3.roll_coefficient, 0.35, 2.6, 4.3],
                      [1.0, 2500.0, 30e3, 1800.0, 1850.0, 0.012, 0.45, 3.0, 4.6]])
    rng = np.random.default_rng(5)
    n = 400
    vtype = rng.integers(0, 3, n).astype(np.int64)
    code = rng.integers(-1, n_lanes, n).astype(np.int64)
    pos = rng.uniform(0.0, 1.0, n) * np.where(code >= 0, length[code], 50.0)
    speed = rng.uniform(0.0, 25.0, n)
    dt, g = 1.0, 9.81
    results = []
    for fns in (loops.load(), loops.PLAIN):
        for climb in (False, True):
            near = np.zeros(n, np.int64)
            k, unknown = fns.drivetrain_screen(vtype, speed, code, pos, types, edge_steep,
                                               edge_after, edge_length, factor, dt, g, climb,
                                               near, np.zeros(n, np.int64))
            assert unknown == 0
            near = near[:k].copy()
            out = (np.zeros(n, np.int64), np.zeros(n), np.zeros(n, np.int64))
            k, unknown = fns.drivetrain_caps(near, vtype, speed, code[near], pos[near], True,
                                             types, steep, factor, length, after, *road, dt, g,
                                             climb, *out)
            assert unknown == 0
            results.append((climb, near, out[0][:k].copy(), out[1][:k].copy()))
    for (c1, n1, r1, a1), (c2, n2, r2, a2) in zip(results[:2], results[2:]):
        assert c1 == c2
        np.testing.assert_array_equal(n1, n2)
        np.testing.assert_array_equal(r1, r2)
        np.testing.assert_array_equal(a1, a2)

    def can_take_accel(i, s, climb):
        t = types[vtype[i]]
        return limits.within_limits(t[:, 7], speed[i], s, np.sqrt(1 - s * s), dt, t[:, 3],
                                    t[:, 4], t[:, 5], t[:, 6], t[:, 1], t[:, 2], g_mps2=g,
                                    exact_climb=climb)

    for climb, near, rows, a in results[:2]:
        assert rows.size > 20 and not (vtype[rows] == 0).any() and np.isin(rows, near).all()
        lane_of = np.where(code >= 0, code, n_lanes)
        out = np.setdiff1d(np.flatnonzero(vtype > 0), near)
        lane = lane_of[out]
        ends = pos[out] + (speed[out] + types[vtype[out], 7] * dt) * dt > edge_length[lane] - 0.01
        s = np.maximum(edge_steep[lane], np.where(ends, edge_after[lane], -1.0))
        assert can_take_accel(out, s, climb).all()
        t = types[vtype[rows]]
        i = rows
        c = code[i]
        known = c >= 0
        reach = (speed[i] + t[:, 7] * dt) * dt
        kk = np.where(known, c, 0)
        sins = np.stack([lanes.lookup(kk, pos[i] + d).sin_grade
                         for d in (-t[:, 8], 0.0, reach)]).max(axis=0)
        past = pos[i] + reach > length[lane_of[i]]
        s = np.where(known, sins, steep[-1])
        s = np.maximum(s, np.where(past, after[lane_of[i]], -1.0))
        ref = limits.max_acceleration(speed[i], s, np.sqrt(1 - s * s), dt, t[:, 3], t[:, 4],
                                      t[:, 5], t[:, 6], t[:, 1], t[:, 2], t[:, 7], g_mps2=g,
                                      exact_climb=climb)
        np.testing.assert_allclose(a, ref, rtol=0, atol=1e-9)
        left = np.setdiff1d(near, rows)
        lane = lane_of[left]
        s = np.maximum(steep[lane], np.where(pos[left] + (speed[left] + types[vtype[left], 7]
                                                            * dt) * dt > length[lane],
                                             after[lane], -1.0))
        assert can_take_accel(left, s, climb).all()


#: A two-lane climb whose lanes differ in grade at each place (lane 0: 8 m over the first
#: 300 m, then 32 m; lane 1 the other way round), for the lane-following test.
_TWO_LANE_NODES = """<nodes><node id="a" x="0" y="0" z="0"/><node id="b" x="200" y="0" z="0"/>
<node id="c" x="800" y="0" z="40"/><node id="d" x="1000" y="0" z="40"/></nodes>"""
_TWO_LANE_EDGES = """<edges><edge id="ab" from="a" to="b" numLanes="2" speed="25"/>
<edge id="bc" from="b" to="c" numLanes="2" speed="25">
<lane index="0" shape="200,-4.8,0 500,-4.8,8 800,-4.8,40"/>
<lane index="1" shape="200,-1.6,0 500,-1.6,32 800,-1.6,40"/></edge>
<edge id="cd" from="c" to="d" numLanes="2" speed="25"/></edges>"""


def test_tracing_vehicles_does_not_change_the_limited_traffic(tmp_path):
    """A flow of ID.3s (σ 0.5, spread speed factors: they overtake) up a two-lane climb
    whose lanes differ in grade, limits enforced: the same traffic with and without
    ``--trace``. The listener follows an untraced vehicle on its lane between lane ends
    and reads a traced one's every step; the limiter reads the lane and position of the
    vehicles it looks at closely from SUMO. (With the followed lane, trips took another
    time when every third vehicle was traced.)"""
    import pandas as pd

    from roadload.cli.run import write_run_reports
    from roadload.io.sumo_tools import binary
    from roadload.sim.runner import RunOptions, run

    (tmp_path / "n.nod.xml").write_text(_TWO_LANE_NODES)
    (tmp_path / "n.edg.xml").write_text(_TWO_LANE_EDGES)
    subprocess.run([binary("netconvert"), "-n", str(tmp_path / "n.nod.xml"), "-e",
                    str(tmp_path / "n.edg.xml"), "-o", str(tmp_path / "n.net.xml"),
                    "--no-turnarounds", "true", "--no-warnings", "true"],
                   check=True, capture_output=True)
    vt = _id3_vtype()
    for k, v in (("id", "ev"), ("accel", "2.6"), ("maxSpeed", "29"), ("sigma", "0.5"),
                 ("speedFactor", "normc(1,0.2,0.5,1.5)"), ("lcSpeedGain", "2")):
        vt.set(k, v)
    del vt.attrib["speedDev"]  # (it would override the speed factors' spread)
    (tmp_path / "r.rou.xml").write_text(
        "<routes>\n" + ET.tostring(vt, encoding="unicode") + '\n<route id="r" edges="ab bc cd"/>'
        '\n<flow id="f" type="ev" route="r" begin="0" end="400" period="4" '
        'departLane="random" departSpeed="max"/>\n</routes>\n')
    cfg = tmp_path / "c.sumocfg"
    cfg.write_text('<configuration><input><net-file value="n.net.xml"/><route-files '
                   'value="r.rou.xml"/></input><time><end value="500"/><step-length value="1"/>'
                   '</time><random_number><seed value="3"/></random_number></configuration>')
    books = {}
    for name, trace in (("plain", ()), ("traced", ("f.3", "f.7", "f.11", "f.20", "f.30"))):
        res = run(RunOptions(config=cfg, limits="enforce", trace=trace))
        assert res.listener.hooks[0].summary()["vehicles_limited"] > 50
        write_run_reports(res, tmp_path / name)
        books[name] = pd.read_csv(tmp_path / name / "vehicles.csv").set_index("vehicle_id")
    a, b = books["plain"], books["traced"]
    assert len(a) == 100 and list(a.index) == list(b.index)
    for col in ("status", "depart_s", "travel_time_s", "distance_m"):
        pd.testing.assert_series_equal(a[col], b[col])
