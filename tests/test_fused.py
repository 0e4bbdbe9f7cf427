"""The compiled per-step loops (plugin/physics/kernel.py, plugin/sim/loops.py) against the
NumPy functions that define the model (roadload.physics.step.evaluate_step and
roadload.physics.accounting), without SUMO.

Each test without SUMO runs twice: with the loops compiled ahead of time at installation
(roadload.sim._kernel_aot, what a run uses; skipped where it was not built, unless
ROADLOAD_REQUIRE_BUILT=1) and with numba's at run time (ROADLOAD_KERNEL=aot / jit,
roadload.sim.loops.load); the lane tracking's loops also uncompiled (what the NumPy
stepper runs).

Two EnergyBooks get the same vehicles and the same steps; one books them with
EnergyBook.account (NumPy), the other with EnergyBook.account_compiled. Every
accumulator, counter, per-edge total, depletion record and trace row must agree to
rounding (the loops do the same floating-point operations in the same order; numba and
NumPy may differ in the last bit of a transcendental function or a contraction)."""

from __future__ import annotations

import numpy as np
import pytest
from numpy.testing import assert_allclose, assert_array_equal

import built
from roadload.elevation.lane_index import LaneIndex
from roadload.io import vtypes
from roadload.physics.accounting import INT_COLUMNS
from roadload.physics.constants import DEFAULT_SETTINGS, MODEL_NOTES_SUMO_RULE, SUMO_COMPAT
from roadload.sim.book import EnergyBook
from roadload.sim import loops
from roadload.sim.listener import LANE_CHECK_EVERY, LANE_END_MARGIN_M
from roadload.physics.vehicle import VehicleParams

RTOL = 1e-12


@pytest.fixture(params=["aot", "jit"])
def fused(request, monkeypatch):
    """The compiled loops of one kind; the books built in the test load the same kind."""
    if request.param == "aot":
        built.aot_loops()  # (skip or fail where it was not built)
    monkeypatch.setenv("ROADLOAD_KERNEL", request.param)
    ns = loops.load()
    assert ns.source == request.param
    return ns


@pytest.fixture(params=["aot", "jit", "python"])
def tracking(request, monkeypatch):
    """The lane tracking's loops: compiled either way, or uncompiled (NumpyStepper's)."""
    if request.param == "python":
        return loops.PLAIN
    if request.param == "aot":
        built.aot_loops()
    monkeypatch.setenv("ROADLOAD_KERNEL", request.param)
    return loops.load()

TYPES = {
    # front drive, SUMO defaults
    "car": VehicleParams(name="car", mass_kg=1830.0),
    # rear drive, tall CG, a regen cap and a small battery that runs out
    "van": VehicleParams(name="van", mass_kg=3200.0, drive_axle="rear", cg_height_m=0.9,
                         max_regen_power_w=8000.0, battery_capacity_wh=60.0,
                         initial_charge_wh=20.0, aux_power_w=900.0, cg_to_front_m=1.1),
    # all-wheel drive, low friction (slips), its own yaw sensitivity
    "awd": VehicleParams(name="awd", mass_kg=2100.0, drive_axle="all", mu_peak=0.12,
                         yaw_drag_k=5.0, propulsion_efficiency=0.9,
                         recuperation_efficiency=0.7, cg_to_left_m=0.7),
    # MMPEVEM drivetrains from SUMO's files, two loss maps (the e-C4 reaches its torque
    # limit on the random steps' accelerations)
    "id3": vtypes.mmpevem_vtype("VW_ID3").to_params(),
    "ec4": vtypes.mmpevem_vtype("Citroen_e-C4").to_params(),
}
#: The vTypes of the vehicles, in turn ("ice": not electric, skipped).
ROTATION = ("car", "van", "awd", "ice", "id3", "ec4")


def lanes() -> LaneIndex:
    """Six lanes on five edges: a two-lane edge whose lanes differ in length, a crest, a
    junction lane, a dip with a shape longer than the lane's length, and a flat lane."""
    x = np.linspace(0.0, 200.0, 9)
    crest = np.column_stack([x, np.zeros_like(x), 8.0 * np.sin(np.pi * x / 200.0)])
    dip = np.column_stack([x, np.full_like(x, 50.0), -6.0 * np.sin(np.pi * x / 200.0)])
    return LaneIndex(
        ["a_0", "a_1", "b_0", ":j_0", "c_0", "d_0"], ["a", "a", "b", ":j", "c", "d"],
        [100.0, 98.0, 200.0, 12.0, 190.0, 50.0],
        [[(0, 0, 0), (100, 0, 5)], [(0, 3, 0), (98, 3, 5)], crest,
         [(0, 0, 0), (6, 2, 0.3), (12, 3, 0.4)], dip, [(0, 0, 1), (50, 0, 1)]])


def params(type_id):
    return TYPES.get(type_id), "" if type_id in TYPES else "not electric"


def book(settings, **kw) -> EnergyBook:
    return EnergyBook(lanes(), params, 1.0, settings=settings, capacity=4, **kw)


def drive(settings, *, steps=25, n=40, wind=0.0, grade_source="lanes", roll=False,
          exact_climb=None, accel_given=True, trace=()):
    """Run the same random steps through both books; returns (NumPy book, compiled book)."""
    rng = np.random.default_rng(7)
    kw = dict(wind_speed_mps=wind, wind_from_deg=250.0, grade_source=grade_source,
              exact_climb=exact_climb, trace=trace)
    if roll:
        kw["rolling_factor"] = np.array([1.0, 1.6, 0.8, 2.0, 1.0])
    ref, cmp_ = book(settings, **kw), book(settings, **kw)
    ids = [f"v{i}" for i in range(n)]
    types = [ROTATION[i % len(ROTATION)] for i in range(n)]
    for b in (ref, cmp_):
        b.depart(ids, types, ["r"] * n, 0.0)
    running = [v for v in ids if ref.slot_of(v) is not None]
    slots = ref.slots_of(running)
    assert_array_equal(slots, cmp_.slots_of(running))
    m = len(running)
    # where the vehicles are first seen (their first climb starts there)
    code0 = rng.integers(0, 6, m)
    pos0 = rng.uniform(0.0, 90.0, m)
    for b in (ref, cmp_):
        b.seen_at(slots, code0, pos0)
    last = rng.uniform(0.0, 5.0, m)
    last_cmp = last.copy()
    for k in range(steps):
        t = float(k + 1)
        speed = np.maximum(last + rng.normal(0.0, 2.5, m), 0.0)
        speed[rng.random(m) < 0.15] = 0.0          # standstill and stopping in a step
        speed[:3] = [0.0, 30.0, 0.0] if k % 2 else [35.0, 0.0, 0.0]  # hard braking
        accel = (speed - last) / 1.0
        code = rng.integers(-1, 6, m)              # −1: a lane the index does not know
        pos = rng.uniform(-2.0, 210.0, m)          # also before and past the lane ends
        angle = rng.uniform(0.0, 360.0, m)
        slope = rng.uniform(-6.0, 6.0, m)
        order = rng.permutation(m)                 # the compute set's order changes
        s, c, p = slots[order], code[order], pos[order]
        vtype = ref.slot_types[s]
        mask = np.array([running[i] in ref.trace_ids for i in order])
        ids_now = [running[i] for i in order]
        lane_ids_now = [ref.lanes.lane_ids[x] if x >= 0 else "?" for x in c]
        ref.account(t, s, ref.gather(s), speed[order], accel[order], c, p,
                    angle_deg=angle[order], slope_deg=slope[order], trace_mask=mask,
                    ids=ids_now, lane_ids=lane_ids_now)
        lc = last_cmp[order]
        cmp_.account_compiled(t, s, vtype, speed[order], accel[order] if accel_given else None,
                              c, p, last_speed=None if accel_given else lc,
                              angle_deg=angle[order], slope_deg=slope[order],
                              trace_idx=np.flatnonzero(mask), ids=ids_now,
                              lane_ids=lane_ids_now)
        if not accel_given:
            assert_array_equal(lc, speed[order])   # last_speed moved on
            last_cmp[order] = lc
        last = speed
    return ref, cmp_


def assert_same(ref: EnergyBook, cmp_: EnergyBook):
    assert_allclose(cmp_.table.floats, ref.table.floats, rtol=RTOL, atol=1e-9)
    counted = [k for k, c in enumerate(INT_COLUMNS) if c != "piece"]  # piece: a hint
    assert_array_equal(cmp_.table.ints[:, counted], ref.table.ints[:, counted])
    assert_array_equal(cmp_.table.depleted, ref.table.depleted)
    for name in ("battery_j", "wheel_j", "distance_m", "time_s"):
        assert_allclose(getattr(cmp_.edges, name), getattr(ref.edges, name), rtol=RTOL,
                        atol=1e-9)
    assert_array_equal(cmp_.edges.traversals, ref.edges.traversals)
    assert cmp_.depletions == ref.depletions
    tr, tc = ref.traces(), cmp_.traces()
    assert tc["vehicle_id"] == tr["vehicle_id"] and tc["lane_id"] == tr["lane_id"]
    for col in tr:
        if col not in ("vehicle_id", "lane_id"):
            assert_allclose(tc[col], tr[col], rtol=RTOL, atol=1e-9, err_msg=col)


@pytest.mark.parametrize("settings", [DEFAULT_SETTINGS, SUMO_COMPAT, MODEL_NOTES_SUMO_RULE,
                                      DEFAULT_SETTINGS.with_(rolling_cos_grade=False)],
                         ids=["midpoint", "sumo-1.28", "model-notes-sumo", "no-cos"])
def test_compiled_step_books_what_the_numpy_step_books(settings, fused):
    ref, cmp_ = drive(settings, trace=("v1", "v6", "v5"))
    assert_same(ref, cmp_)
    # the scenario exercised what it is meant to
    t = ref.table
    assert t.depleted.any() and (t.slip_steps > 0).any() and (t.friction_brake_j > 0).any()
    assert (t.regen_j > 0).any() and len(ref.traces()["vehicle_id"]) == 75
    # and the drivetrains: losses, their limits both ways, friction brakes beyond them
    ev = np.isin(ref.slot_types, [ref._types["id3"], ref._types["ec4"]]) & (t.steps > 0)
    assert ev.sum() == 12 and (t.motor_loss_j[ev] > 0).all() and (t.battery_loss_j[ev] > 0).all()
    recuperation_limit = t.recuperation_torque_limit_steps + t.recuperation_power_limit_steps
    assert (t.torque_limit_steps[ev] > 0).any() and (recuperation_limit[ev] > 0).any()
    assert (t.traction_deficit_j[ev] > 0).any() and (t.friction_brake_j[ev] > 0).any()
    assert not t.motor_loss_j[~ev].any() and not t.torque_limit_steps[~ev].any()


@pytest.mark.parametrize("case", [
    dict(wind=9.0), dict(wind=9.0, settings=SUMO_COMPAT), dict(grade_source="sumo"),
    dict(roll=True), dict(exact_climb=False), dict(exact_climb=True, settings=SUMO_COMPAT),
    dict(accel_given=False), dict(accel_given=False, settings=SUMO_COMPAT),
], ids=["wind", "wind-sumo", "sumo-slope", "surfaces", "sampled-grade", "exact-climb-sumo",
        "accel-from-speed", "accel-from-speed-sumo"])
def test_compiled_step_options(case, fused):
    case = dict(case)
    settings = case.pop("settings", DEFAULT_SETTINGS)
    ref, cmp_ = drive(settings, trace=("v2",), **case)
    assert_same(ref, cmp_)


def test_flat_network_and_empty_step(fused):
    ref, cmp_ = book(DEFAULT_SETTINGS), book(DEFAULT_SETTINGS)
    for b in (ref, cmp_):
        b.depart(["a", "b"], ["car", "van"], ["r", "r"], 0.0)
    s = ref.slots_of(["a", "b"])
    v, a = np.array([10.0, 4.0]), np.array([0.5, -1.0])
    code = np.array([2, 4])
    ref.account(1.0, s, ref.gather(s), v, a, code, None)
    cmp_.account_compiled(1.0, s, ref.slot_types[s], v, a, code, None)
    cmp_.account_compiled(2.0, s[:0], s[:0], v[:0], a[:0], code[:0], None)
    assert_same(ref, cmp_)
    assert (ref.table.grade_j[s] == 0).all()


def test_advance_and_reread_checks_match_the_listener_rules(tracking):
    """advance_positions / strays / check_rereads against the rules of
    lane_reads="on-change" (RoadLoadListener._advance), written out here."""
    fused = tracking
    rng = np.random.default_rng(3)
    n = 300
    # four lanes: 0 and 1 end in junction lane 2 (predictable: one successor), which
    # leads to lane 3; lane 3 has no predictable successor
    length = np.array([60.0, 60.0, 10.0, 100.0])
    successor = np.array([-1, -1, 3, -1])
    end_by_code = np.append(length - LANE_END_MARGIN_M, -np.inf)
    code = rng.integers(-1, 4, n)
    pos = rng.uniform(0.0, 1.0, n) * np.where(code >= 0, length[code], 50.0)
    pos[:3], code[:3] = [9.5, 9.5, 9.999], [2, 2, 2]
    speed = rng.uniform(0.0, 20.0, n)
    speed[:3] = [1.0, 200.0, 0.0005]  # into lane 3; past lane 3 too; not past the end
    end = end_by_code[code]
    traced = rng.random(n) < 0.02
    first = 17
    # expected: advanced; on lane 2 past its end -> lane 3 at pos - 10 unless past 3 too
    p = pos + speed * 1.0
    want = p >= end
    moved = want & (code == 2) & (p > 10.0) & (p - 10.0 < end_by_code[3])
    exp_code = np.where(moved, 3, code)
    exp_pos = np.where(moved, p - 10.0, p)
    # on lanes 0 and 3 (one of several lanes of their edge) also read where the next
    # step can reach the end, at most (v + accel·Δt)·Δt further: on lane 3 also right
    # after the move onto it
    ahead = np.array([True, False, False, True])
    vtype, accel = rng.integers(0, 2, n), np.array([1.0, 3.0])
    early = ~(want & ~moved) & np.append(ahead, False)[exp_code] & (
        exp_pos + (speed + accel[vtype]) * 1.0 >= end_by_code[exp_code])
    check = (want & ~moved) | traced  # lane and position read
    early = early & ~check  # ... the lane alone
    assert 0 < early[code == 0].sum() < ((code == 0) & ~want).sum()
    pos[3], code[3], speed[3] = 9.9, 2, 95.0  # moved onto lane 3 within reach of its end
    p, exp_pos[3], exp_code[3] = pos + speed * 1.0, 94.9, 3
    early[3] = moved[3] = True
    check[3] = False
    end[3] = end_by_code[2]
    rotating = np.zeros(n, dtype=bool)
    rotating[first::LANE_CHECK_EVERY] = True
    assert moved[0] and not moved[1] and not moved[2] and check[1] and check[2]
    out, out_check = np.empty(n, dtype=np.int64), np.empty(n, dtype=np.int64)
    out_ahead = np.empty(n, dtype=np.int64)
    k, k_check, n_moved, k_ahead = fused.advance_positions(
        pos, speed, 1.0, code, end, successor, length, end_by_code, ahead, vtype, accel,
        first, LANE_CHECK_EVERY, traced, True, out, out_check, out_ahead)
    assert n_moved == moved.sum()
    assert_array_equal(pos, exp_pos)
    assert_array_equal(code, exp_code)
    assert_array_equal(end, end_by_code[exp_code])
    assert_array_equal(out[:k], np.flatnonzero(check))
    assert_array_equal(out_ahead[:k_ahead], np.flatnonzero(early))
    assert_array_equal(out_check[:k_check], np.flatnonzero(rotating & ~check & ~early))
    # the check: positions read back, one of them 1 mm off
    chk = out_check[:k_check].copy()
    read_back = pos[chk].copy()
    read_back[1] += 1e-3
    off = np.empty(chk.size, dtype=np.int64)
    assert_array_equal(off[:fused.strays(chk, read_back, pos, 1e-6, off)], chk[1:2])
    # re-reads: three lanes on edge 0 (shortest 80 m), one on edge 1
    code_edge = np.array([0, 0, 1, -1])
    end_by_code = np.array([80.0, 80.0, 40.0, -np.inf]) - LANE_END_MARGIN_M
    idx = np.array([0, 1, 2, 3])
    code = np.array([0, 0, 1, -1, 2])
    p = np.array([50.0, 81.0, 82.0, 5.0, 1.0])
    lane_end = np.zeros(5)
    # sideways, crossed, crossed, unknown lane
    good = (np.array([1, 2, 2, 0]), np.array([50.0, 1.0, 2.0, 7.0]))
    c2, p2, e2 = code.copy(), p.copy(), lane_end.copy()
    assert fused.check_rereads(idx, c2, p2, e2, *good, code_edge, end_by_code,
                               LANE_END_MARGIN_M, 1e-6)
    assert_array_equal(c2[:4], good[0])
    assert_array_equal(p2[:4], good[1])
    assert_array_equal(e2[:4], end_by_code[good[0]])
    for bad in ((np.array([1, 2, 2, 0]), np.array([50.5, 1.0, 2.0, 7.0])),  # moved sideways 0.5 m
                (np.array([1, 2, 2, 0]), np.array([50.0, 1.5, 2.0, 7.0]))):  # crossed, too far on
        c3, p3 = code.copy(), p.copy()
        assert not fused.check_rereads(idx, c3, p3, lane_end.copy(), *bad, code_edge,
                                       end_by_code, LANE_END_MARGIN_M, 1e-6)
        assert_array_equal(c3, code)  # nothing stored
        assert_array_equal(p3, p)


@pytest.mark.parametrize("seen", [False, True], ids=["flat", "climb"])
def test_departures_open_and_join_as_the_numpy_path_does(seen, fused):
    """open_join against SlotTable.reset + _ComputeSet.add + the elevation of seen_at,
    on slots that held a finished vehicle (every field dirty) and an unknown lane."""
    from roadload.physics.accounting import SlotTable
    from roadload.sim.listener import _ComputeSet

    li = lanes()
    ref = EnergyBook(li, params, 1.0, capacity=8)
    ref._load_kernels()
    lane_end = np.append(np.asarray(li.lane_length_m) - LANE_END_MARGIN_M, -np.inf)
    types = (VehicleParams(name="a", mass_kg=1500.0, battery_capacity_wh=900.0,
                           initial_charge_wh=300.0), VehicleParams(name="b", mass_kg=1830.0))
    cap = np.array([t.battery_capacity_wh for t in types])
    init = np.array([t.initial_charge_wh for t in types])
    slots, tix = np.array([5, 2, 7]), np.array([1, 0, 1])
    speed, code = np.array([3.0, 0.0, 12.5]), np.array([2, -1, 4])
    pos, traced = np.array([40.0, 1.0, 150.0]), np.array([False, True, False])
    tables, sets, slot_types = [], [], []
    for _ in range(2):
        t = SlotTable(8)
        t.floats[:] = 7.0  # what a finished vehicle left behind
        t.ints[:] = 3
        t.depleted[:] = True
        c = _ComputeSet(8)
        c.add(["x", "y"], np.array([0, 1]), np.array([1, 1]), np.array([1.0, 2.0]), False,
              np.array([0, 1]), np.array([5.0, 6.0]), np.array([9.0, 9.0]))
        tables.append(t), sets.append(c), slot_types.append(np.full(8, -5))
    # the NumPy path
    t, c = tables[0], sets[0]
    t.reset(slots, cap[tix], init[tix])
    slot_types[0][slots] = tix
    c.add(["p", "q", "r"], slots, tix, speed, traced, code, pos, lane_end[code])
    if seen:
        z = np.empty(3)
        fused.elevations(code, pos, ref._lane_rows, ref._piece_rows, z)
        t.z_prev_m[slots], t.pos_prev_m[slots] = z, pos
        t.lane[slots] = t.climb_lane[slots] = code
    # the compiled pass: the reader writes speeds and places into the next rows
    # (StateReader.depart_into), open_join completes them, the listener sets the traced
    t, c = tables[1], sets[1]
    n0 = c.reserve(3)
    cols = c.cols
    rows = slice(n0, n0 + 3)
    cols["last_speed"][rows], cols["lane_code"][rows], cols["lane_pos"][rows] = speed, code, pos
    cols["traced"][rows] = True  # (what a gone vehicle left there)
    # (the first 3 of longer buffers, as the listener reuses them)
    fused.open_join(3, np.append(slots, 6), np.append(tix, 0), n0, t.floats, t.ints, t.active,
                    t.depleted, t.FRESH_FLOATS, t.FRESH_INTS, cap, init, slot_types[1],
                    cols["slot"], cols["vtype"], cols["traced"], cols["lane_code"],
                    cols["lane_pos"], cols["lane_end"], lane_end, seen, ref._lane_rows,
                    ref._piece_rows)
    assert not cols["traced"][rows].any()
    cols["traced"][rows] = traced
    c.extend(["p", "q", "r"])
    a, b = tables
    assert_array_equal(a.floats, b.floats)
    assert_array_equal(a.ints, b.ints)
    assert_array_equal(a.active, b.active)
    assert_array_equal(a.depleted, b.depleted)
    assert_array_equal(slot_types[0], slot_types[1])
    for name, _ in _ComputeSet.COLUMNS:
        assert_array_equal(sets[0].col(name), sets[1].col(name))
    assert sets[0].ids == sets[1].ids and sets[0].pos == sets[1].pos
    assert np.isfinite(b.z_prev_m[[5, 7]]).all() == seen and np.isnan(b.z_prev_m[2])
    assert b.charge_wh[2] == 300.0 and b.capacity_wh[5] == types[1].battery_capacity_wh


@pytest.mark.sumo
@pytest.mark.parametrize("wind", [0.0, 7.0], ids=["calm", "wind"])
def test_compiled_listener_reports_what_the_numpy_listener_reports(wind):
    """hilltown in traffic (junctions, lane changes, departures and arrivals): the run
    with the compiled loops and the run with the NumPy functions, same seed."""
    from pathlib import Path

    from roadload.sim.runner import RunOptions, run

    cfg = Path(__file__).resolve().parents[1] / "sumo_scenarios" / "hilltown" / "hilltown.sumocfg"
    res = {}
    for compiled in (True, False):
        r = run(RunOptions(config=cfg, end_s=240.0, compiled=compiled, wind_speed_mps=wind,
                           wind_from_deg=300.0, trace=("bg_medium_5",), progress=False))
        meta, tot = r.listener.vehicle_totals()
        res[compiled] = (r.listener, meta, tot)
    (lc, mc, tc), (ln, mn, tn) = res[True], res[False]
    assert len(mc) > 100 and [m["vehicle_id"] for m in mc] == [m["vehicle_id"] for m in mn]
    assert sum(m["status"] == "arrived" for m in mc) > 20
    # the lane tracking: the same loops, compiled and not, read the same lanes
    counts = [(x.lane_rereads, x.lane_checks, x.lane_predictions) for x in (lc, ln)]
    assert counts[0] == counts[1] and min(counts[0]) > 50, counts
    for k in tn:
        assert_allclose(tc[k], tn[k], rtol=1e-9, atol=1e-6, err_msg=k)
    for name in ("battery_j", "wheel_j", "distance_m", "time_s", "traversals"):
        assert_allclose(getattr(lc.edges, name), getattr(ln.edges, name), rtol=1e-9,
                        atol=1e-6, err_msg=name)
    trc, trn = lc.traces(), ln.traces()
    assert len(trc["vehicle_id"]) > 100 and trc["lane_id"] == trn["lane_id"]
    for col in trn:
        if col not in ("vehicle_id", "lane_id"):
            assert_allclose(trc[col], trn[col], rtol=1e-9, atol=1e-6, err_msg=col)


@pytest.mark.sumo
def test_tracked_lanes_and_positions_are_sumos():
    """lane_reads="on-change" with its predictions (a vehicle that leaves a junction lane
    is put on the lane that follows it without asking SUMO): after every step, every
    vehicle's tracked edge and lane position are SUMO's (hilltown traffic, 0.2 s steps)."""
    from pathlib import Path

    from roadload.sim.runner import RunOptions, run

    checked, wrong = [0], []

    def compare(lis, time_s):
        cs = lis._cs
        ids = list(cs.ids)
        lane_ids, pos = lis.reader.places(ids)
        code = lis.lane_codes(lane_ids)
        tracked_code, tracked_pos = cs.col("lane_code"), cs.col("lane_pos")
        same_edge = lis._code_edge[code] == lis._code_edge[tracked_code]
        bad = ~same_edge | (np.abs(pos - tracked_pos) > 1e-9)
        wrong.extend((time_s, ids[i]) for i in np.flatnonzero(bad))
        checked[0] += len(ids)

    cfg = Path(__file__).resolve().parents[1] / "sumo_scenarios" / "hilltown" / "hilltown.sumocfg"
    res = run(RunOptions(config=cfg, end_s=240.0, hooks=(compare,), progress=False))
    lis = res.listener
    assert lis.lane_reads == "on-change" and checked[0] > 20_000
    assert wrong == []
    assert lis.lane_predictions > 100  # the check covered junction lanes left without a read


@pytest.mark.sumo
def test_without_numba_the_listener_runs_the_ahead_of_time_loops_or_the_numpy_step(
        tmp_path, monkeypatch, caplog):
    """numba missing (or broken): the loops built at installation run as before, with the
    same totals; without those too, one warning, and the NumPy step gives the same totals."""
    import sys

    built.aot_loops()  # (skip or fail where it was not built)

    from roadload.sim.runner import RunOptions, run
    from sumo_builders import hill_scenario

    cfg = hill_scenario(tmp_path)
    ref = run(RunOptions(config=cfg, surfaces=False, progress=False))
    import roadload.physics

    monkeypatch.setitem(sys.modules, "roadload.physics.kernel", None)  # the import fails
    monkeypatch.delattr(roadload.physics, "kernel", raising=False)
    monkeypatch.setitem(sys.modules, "numba", None)
    aot_only = run(RunOptions(config=cfg, surfaces=False, progress=False))
    assert aot_only.listener.fused and aot_only.listener._kernels.source == "aot"
    import roadload.sim

    monkeypatch.setitem(sys.modules, f"roadload.sim.{loops.MODULE}", None)
    monkeypatch.delattr(roadload.sim, loops.MODULE, raising=False)
    res = run(RunOptions(config=cfg, surfaces=False, progress=False))
    assert not res.listener.fused and ref.listener.fused
    assert "the compiled step is not available" in caplog.text
    (_, a), (_, b), (_, c) = (r.listener.vehicle_totals() for r in (ref, res, aot_only))
    for k in a:
        assert_array_equal(c[k], a[k], err_msg=k)
        assert_allclose(b[k], a[k], rtol=1e-9, atol=1e-9, err_msg=k)


@pytest.mark.sumo
@pytest.mark.parametrize("compat", [False, True], ids=["default", "sumo-compat"])
def test_compiled_listener_runs_the_mmpevem_drivetrain_as_the_numpy_listener(tmp_path, compat):
    """hilltown's heavy traffic with the ID.3 and the ë-C4 (tests/mmpevem_sumo.py): the
    drivetrain's totals, limit counts and trace columns of the two listeners agree."""
    import mmpevem_sumo as ms

    from roadload.sim.runner import RunOptions, run

    ms.build(tmp_path, ["VW_ID3", "Citroen_e-C4"], depart_until_s=60.0)
    cfg = ms.write_config(tmp_path, 0.5, 240.0)
    kw = dict(settings=SUMO_COMPAT, surfaces=False, grade_source="sumo") if compat else {}
    res = {}
    for compiled in (True, False):
        r = run(RunOptions(config=cfg, compiled=compiled, trace=("bg_heavy_1", "bg_heavy_2"),
                           progress=False, **kw))
        res[compiled] = (r.listener, *r.listener.vehicle_totals())
    (lc, mc, tc), (ln, mn, tn) = res[True], res[False]
    assert len(mc) > 50 and [m["vehicle_id"] for m in mc] == [m["vehicle_id"] for m in mn]
    assert tc["torque_limit_steps"].sum() > 0 and tc["motor_loss_j"].min() > 0
    for k in tn:
        assert_allclose(tc[k], tn[k], rtol=1e-9, atol=1e-6, err_msg=k)
    trc, trn = lc.traces(), ln.traces()
    assert "motor_loss_w" in trn and len(trc["vehicle_id"]) > 100
    for col in trn:
        if col not in ("vehicle_id", "lane_id"):
            assert_allclose(trc[col], trn[col], rtol=1e-9, atol=1e-6, err_msg=col)


def test_the_lookup_finds_the_same_piece_from_any_hint():
    """The compiled lane-index lookup starts from the vehicle's last piece (a hint kept in
    the slot table); from no hint, a hint before, at or after the right piece, on
    another lane or out of range it finds the same piece, and so the same grade,
    curvature and elevation, bit for bit: the binary search's answer."""
    from pathlib import Path

    from roadload.io.net import lane_index
    from roadload.physics import kernel

    net = Path(__file__).resolve().parents[1] / "sumo_scenarios" / "hilltown" / "hilltown.net.xml"
    checked = 0
    for index in (lanes(), lane_index(net)):
        checked += _hints_agree(kernel, index)
    assert checked > 40_000


def _hints_agree(kernel, index) -> int:
    from roadload.physics import tables

    book_ = EnergyBook(index, params, 1.0)
    book_._load_kernels()
    lr, pr = book_._lane_rows, book_._piece_rows
    rng = np.random.default_rng(3)
    n_lanes = lr.shape[0]
    checked = 0
    for _ in range(3000):
        c = int(rng.integers(n_lanes))
        first, end = int(lr[c, tables.L_FIRST]), int(lr[c, tables.L_END])
        length = lr[c, tables.L_SHAPE_LENGTH] / max(lr[c, tables.L_GEOMETRY], 1e-9)
        pos = float(rng.uniform(-1.0, length + 1.0))
        ref = kernel._road_at(c, pos, lr, pr, -1)
        j = ref[4]
        for hint in {-1, first, j, j - 1, j - 3, j - 7, j + 1, end - 1, end, first - 1,
                     int(rng.integers(pr.shape[0])), pr.shape[0] + 5}:
            got = kernel._road_at(c, pos, lr, pr, hint)
            assert got == ref or (np.isnan(got[3]) and np.isnan(ref[3]) and
                                  got[:3] == ref[:3] and got[4] == ref[4]), (c, pos, hint)
            checked += 1
    return checked
