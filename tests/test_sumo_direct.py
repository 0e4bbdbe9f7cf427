"""libsumo's C++ functions called directly (roadload.sim._sumo_direct, built at installation
by setup.py; roadload.sim.adapter's notes): there, bulk reads of the very values of
libsumo's Python getters, speeds read from SUMO's vehicle objects that are libsumo's
getSpeed and never outlive a vehicle, SUMO's errors as libsumo raises them, SUMO's step
without the GIL, and runs that give the same bits every way."""

from __future__ import annotations

import sys

import numpy as np
import pytest
from numpy.testing import assert_array_equal

from roadload.errors import UserError
from roadload.sim import adapter
from roadload.sim.runner import RunOptions, read_sumocfg, sumo_arguments
from sumo_builders import HILLTOWN_TEST as HILLTOWN, assert_same_books, windy_hilltown_books

pytestmark = pytest.mark.skipif(not sys.platform.startswith("linux"),
                                reason="the module is built on Linux only (setup.py)")


def test_the_installation_built_the_module():
    """`pip install` (setup.py's build_ext) compiled it (an editable install builds it in
    place with `pip install -e .`): without it every read falls back to SWIG's getters."""
    from roadload.sim import _sumo_direct

    assert callable(_sumo_direct.bind) and callable(_sumo_direct.read)


@pytest.fixture
def hilltown():
    files = read_sumocfg(HILLTOWN)
    conn = adapter.start(sumo_arguments(files, RunOptions(config=HILLTOWN, end_s=400.0)))
    try:
        yield conn
    finally:
        conn.close()


@pytest.mark.sumo
def test_bulk_reads_are_libsumos_own_values(hilltown):
    """Every vehicle, every step of 400 s of hilltown (hills, so slopes and angles vary):
    speed, acceleration, lane position, angle and slope through the C++ functions equal
    libsumo's Python getters to the last bit, in any order of the ids."""
    conn = hilltown
    bulk = adapter._bulk_getters(conn)
    assert adapter.direct(conn) is not None
    conn._direct = None  # as without the module
    swig = adapter._bulk_getters(conn)
    v = conn.api.vehicle
    getters = [getattr(v, m) for m in adapter.BULK_GETTERS]
    rng = np.random.default_rng(3)
    compared = 0
    while conn.running():
        conn.step()
        ids = list(v.getIDList())
        rng.shuffle(ids)
        for get, b, s in zip(getters, bulk, swig):
            got = b(ids)
            assert got.dtype == np.float64 and got.shape == (len(ids),)
            assert_array_equal(got, np.array([get(i) for i in ids], dtype=float))
            assert_array_equal(got, s(ids))
        compared += len(ids)
    assert compared > 5000
    assert bulk[0]([]).shape == (0,)


class Rows:
    """Ids and handles as the listener's compute set keeps them: arrivals swap-removed,
    departures appended with handle 0, the rows shuffled now and then (handles move with
    their vehicle)."""

    def __init__(self):
        self.ids, self.handles = [], np.zeros(0, dtype=np.int64)

    def update(self, conn, rng):
        present = set(conn.api.vehicle.getIDList())
        keep = [k for k, v in enumerate(self.ids) if v in present]
        new = sorted(present - set(self.ids))
        self.ids = [self.ids[k] for k in keep] + new
        self.handles = np.concatenate([self.handles[keep], np.zeros(len(new), np.int64)])
        if rng.random() < 0.1:
            order = rng.permutation(len(self.ids))
            self.ids = [self.ids[k] for k in order]
            self.handles = self.handles[order]


def object_reader(conn):
    reader = adapter.StateReader(conn, accel=False)
    assert conn._objects and reader._read_speeds is not None
    return reader


def read_speeds(reader, rows):
    return reader.read(rows.ids, pos=False, lanes=False, handles=rows.handles).speed_mps


def read_along(conn, reader, steps, seed):
    """``steps`` steps, the speeds read after each as the listener reads them: (the rows,
    their random generator)."""
    rows, rng = Rows(), np.random.default_rng(seed)
    for _ in range(steps):
        conn.step()
        rows.update(conn, rng)
        read_speeds(reader, rows)
    return rows, rng


@pytest.mark.sumo
def test_speeds_from_vehicle_objects_are_libsumos_getspeed(hilltown):
    """Every vehicle, every step of 400 s of hilltown, its rows moving as in the listener:
    the speed read from the kept vehicle object is libsumo's getSpeed to the last bit; a
    vehicle keeps its handle from step to step (no lookup by id again) unless SUMO told
    of a change of its state."""
    conn = hilltown
    reader = object_reader(conn)
    rows, rng = Rows(), np.random.default_rng(5)
    kept = compared = 0
    handle_of = {}
    while conn.running():
        conn.step()
        rows.update(conn, rng)
        speed = read_speeds(reader, rows)
        assert_array_equal(speed, [conn.api.vehicle.getSpeed(v) for v in rows.ids])
        assert (rows.handles != 0).all()
        for v, h in zip(rows.ids, rows.handles.tolist()):
            kept += handle_of.get(v) == h
            handle_of[v] = h
        compared += len(rows.ids)
    assert compared > 5000 and kept > 0.9 * compared


@pytest.mark.sumo
def test_a_removed_vehicle_is_not_read_from_its_freed_object(hilltown):
    """libsumo's vehicle.remove deletes a departed vehicle at once, between steps: the next
    read of its lane or of its speed raises SUMO's error for it, as libsumo's getters do
    (the listener's "removed" path), though its handle was valid a moment before; the
    other vehicles read on; a vehicle added after it (maybe in its memory) reads as
    itself."""
    conn = hilltown
    reader = object_reader(conn)
    rows, rng = read_along(conn, reader, 80, seed=1)
    gone = rows.ids[len(rows.ids) // 2]
    conn.api.route.add("newcomer.r", conn.api.vehicle.getRoute(gone))
    vtype = conn.api.vehicle.getTypeID(gone)
    conn.api.vehicle.remove(gone)
    k = rows.ids.index(gone)
    with pytest.raises(conn.api.TraCIException, match=f"Vehicle '{gone}' is not known"):
        reader.lane_codes_at([gone], rows.handles[k:k + 1].copy())
    with pytest.raises(conn.api.TraCIException, match=f"Vehicle '{gone}' is not known"):
        read_speeds(reader, rows)
    conn.api.vehicle.add("newcomer", "newcomer.r", typeID=vtype)
    for _ in range(5):
        conn.step()
        rows.update(conn, rng)
        assert gone not in rows.ids
        assert_array_equal(read_speeds(reader, rows),
                           [conn.api.vehicle.getSpeed(v) for v in rows.ids])
    assert "newcomer" in rows.ids


@pytest.mark.sumo
def test_a_read_that_raised_keeps_what_sumo_said_for_the_next(hilltown):
    """Two vehicles removed; the read raises for the first in row order. A caller that
    drops only that one and reads again gets SUMO's error for the second (the state
    changes the failed read had taken are kept for the next read)."""
    conn = hilltown
    reader = object_reader(conn)
    rows, _ = read_along(conn, reader, 80, seed=3)
    assert len(rows.ids) > 4
    a, b = rows.ids[1], rows.ids[-2]
    conn.api.vehicle.remove(a)
    conn.api.vehicle.remove(b)
    with pytest.raises(conn.api.TraCIException, match=f"Vehicle '{a}' is not known"):
        read_speeds(reader, rows)
    keep = [k for k, v in enumerate(rows.ids) if v != a]
    rows.ids = [rows.ids[k] for k in keep]
    rows.handles = rows.handles[keep]
    with pytest.raises(conn.api.TraCIException, match=f"Vehicle '{b}' is not known"):
        read_speeds(reader, rows)


@pytest.mark.sumo
def test_another_reader_in_between_drops_the_kept_objects(hilltown):
    """Two readers of one simulation: the second one's read consumes SUMO's news of a
    removal, yet the first one's next read still raises SUMO's error for the removed
    vehicle (every handle looked up again when another reader read in between)."""
    conn = hilltown
    first, second = object_reader(conn), object_reader(conn)
    rows, _ = read_along(conn, first, 60, seed=2)
    gone = rows.ids[0]
    conn.api.vehicle.remove(gone)
    others = Rows()
    others.ids = rows.ids[1:]
    others.handles = np.zeros(len(others.ids), dtype=np.int64)
    read_speeds(second, others)
    with pytest.raises(conn.api.TraCIException, match=f"Vehicle '{gone}' is not known"):
        read_speeds(first, rows)


@pytest.mark.sumo
def test_kept_objects_do_not_survive_a_loaded_state(hilltown, tmp_path):
    """simulation.loadState replaces every vehicle (SUMO's time goes back): the handles
    kept before are not used; the speeds are those of the vehicles of the state."""
    conn = hilltown
    reader = object_reader(conn)
    rows, rng = Rows(), np.random.default_rng(4)
    state = tmp_path / "state.xml"
    for k in range(100):
        conn.step()
        rows.update(conn, rng)
        read_speeds(reader, rows)
        if k == 50:
            conn.api.simulation.saveState(str(state))
    t = conn.time_s()
    conn.api.simulation.loadState(str(state))
    assert conn.time_s() < t
    rows.ids = [v for v in rows.ids if v in set(conn.api.vehicle.getIDList())]
    rows.handles = rows.handles[:len(rows.ids)].copy()  # stale handles, some moved rows
    assert rows.ids
    assert_array_equal(read_speeds(reader, rows),
                       [conn.api.vehicle.getSpeed(v) for v in rows.ids])


@pytest.mark.sumo
def test_kept_objects_do_not_survive_a_state_loaded_from_later(tmp_path):
    """A state of a later time loaded (SUMO's time jumps ahead; every vehicle replaced,
    without a word to the state listeners): the handles kept before are not used (they
    would read freed objects: without the time rule this test crashed)."""
    files = read_sumocfg(HILLTOWN)
    args = sumo_arguments(files, RunOptions(config=HILLTOWN, end_s=400.0))
    state = tmp_path / "later.xml"
    conn = adapter.start(args)
    try:
        for _ in range(150):
            conn.step()
        conn.api.simulation.saveState(str(state))
    finally:
        conn.close()
    conn = adapter.start(args)
    try:
        reader = object_reader(conn)
        rows, _ = read_along(conn, reader, 100, seed=9)
        t = conn.time_s()
        conn.api.simulation.loadState(str(state))
        present = set(conn.api.vehicle.getIDList())
        keep = [k for k, v in enumerate(rows.ids) if v in present]
        assert keep and conn.time_s() == t + 50 * conn.step_length_s()
        rows.ids = [rows.ids[k] for k in keep]
        rows.handles = rows.handles[keep]
        assert (rows.handles != 0).all()  # the old simulation's vehicles' handles
        assert_array_equal(read_speeds(reader, rows),
                           [conn.api.vehicle.getSpeed(v) for v in rows.ids])
    finally:
        conn.close()


@pytest.mark.sumo
def test_a_simulation_loaded_anew_is_listened_to():
    """libsumo.load in the middle of a run (a new MSNet; should it be where the old one
    was, SUMO's time going back to the begin makes the read register the listener
    again all the same): the lane codes are those of the new simulation's lanes, and a
    vehicle removed later raises SUMO's error, it is not read from its freed object."""
    files = read_sumocfg(HILLTOWN)
    args = sumo_arguments(files, RunOptions(config=HILLTOWN, end_s=400.0))
    conn = adapter.start(args)
    try:
        reader = object_reader(conn)
        lanes = [lane for lane in conn.api.lane.getIDList() if not lane.startswith(":")]
        code_of = {lane: k for k, lane in enumerate(sorted(lanes))}
        reader.bind_lanes(code_of)
        read_along(conn, reader, 60, seed=10)
        conn.api.load(args)
        rows, _ = read_along(conn, reader, 60, seed=11)
        codes, pos = reader.lane_codes_at(rows.ids, rows.handles.copy())
        v = conn.api.vehicle
        assert_array_equal(codes, [code_of.get(v.getLaneID(i), -1) for i in rows.ids])
        assert_array_equal(pos, [v.getLanePosition(i) for i in rows.ids])
        gone = rows.ids[len(rows.ids) // 3]
        conn.api.vehicle.remove(gone)
        with pytest.raises(conn.api.TraCIException, match=f"Vehicle '{gone}' is not known"):
            read_speeds(reader, rows)
    finally:
        conn.close()


@pytest.mark.sumo
def test_kept_objects_do_not_survive_their_simulation():
    """A reader's handles of a closed simulation, read in the next one (the same ids, the
    reader's epoch and number carried over): looked up again, so the values are the new
    simulation's."""
    files = read_sumocfg(HILLTOWN)
    args = sumo_arguments(files, RunOptions(config=HILLTOWN, end_s=400.0))
    rows = Rows()
    carried = None
    for seed in ("1", "2"):
        conn = adapter.start(args + ["--seed", seed, "--default.speeddev", "0.3"])
        try:
            reader = object_reader(conn)
            if carried:
                reader._epoch, reader._token = carried
            for _ in range(90):
                conn.step()
            old = dict(zip(rows.ids, rows.handles.tolist()))
            rows.ids = list(conn.api.vehicle.getIDList())
            rows.handles = np.array([old.get(v, 0) for v in rows.ids], dtype=np.int64)
            assert_array_equal(read_speeds(reader, rows),
                               [conn.api.vehicle.getSpeed(v) for v in rows.ids])
            carried = reader._epoch, reader._token
        finally:
            conn.close()
    assert (rows.handles != 0).all()


@pytest.mark.sumo
def test_meso_vehicles_are_read_by_id():
    """SUMO's mesoscopic vehicles are not MSVehicles: read through libsumo's getSpeed,
    with no handle kept."""
    files = read_sumocfg(HILLTOWN)
    conn = adapter.start(sumo_arguments(files, RunOptions(config=HILLTOWN, end_s=200.0))
                         + ["--mesosim"])
    try:
        reader = object_reader(conn)
        rows, rng = Rows(), np.random.default_rng(7)
        compared = 0
        while conn.running():
            conn.step()
            rows.update(conn, rng)
            assert_array_equal(read_speeds(reader, rows),
                               [conn.api.vehicle.getSpeed(v) for v in rows.ids])
            assert (rows.handles == 0).all()
            compared += len(rows.ids)
        assert compared > 1000
    finally:
        conn.close()


@pytest.mark.sumo
def test_lane_codes_read_in_one_call_are_the_lane_ids_codes(hilltown):
    """Every vehicle of 300 s of hilltown: read_lanes' code is the code of libsumo's lane
    id among the lanes bound (−1 for the lanes left out: here every third, and the
    junction lanes), its position libsumo's lane position; so are read_lanes_at's from
    the vehicle objects, for a third of the rows (moving as in the listener) each step."""
    from roadload.sim import _sumo_direct

    conn = hilltown
    v = conn.api.vehicle
    lanes = [lane for lane in conn.api.lane.getIDList() if not lane.startswith(":")]
    code_of = {lane: k for k, lane in enumerate(lanes) if k % 3}
    code_of = {lane: k for k, lane in enumerate(sorted(code_of))}
    reader = adapter.StateReader(conn)
    reader.bind_lanes(code_of)
    fallback = adapter.StateReader(conn)
    fallback.bind_lanes(code_of)
    fallback.conn = type("NoDirect", (), {"_direct": None, "backend": "libsumo"})()
    objects = object_reader(conn)
    objects.bind_lanes(code_of)
    rows, rng = Rows(), np.random.default_rng(8)
    seen = set()
    for k in range(300):
        conn.step()
        ids = list(v.getIDList())
        codes, pos = reader.lane_codes_at(ids)
        assert codes.dtype == np.int64 and codes.shape == pos.shape == (len(ids),)
        assert_array_equal(codes, [code_of.get(v.getLaneID(i), -1) for i in ids])
        assert_array_equal(pos, [v.getLanePosition(i) for i in ids])
        f_codes, f_pos = fallback.lane_codes_at(ids)
        assert_array_equal(codes, f_codes)
        assert_array_equal(pos, f_pos)
        seen.update(codes.tolist())
        # through the vehicle objects: a gather of the rows, before or after the speeds
        rows.update(conn, rng)
        if k % 2:
            read_speeds(objects, rows)
        some = rng.permutation(len(rows.ids))[:max(1, len(rows.ids) // 3)]
        sub = [rows.ids[i] for i in some]
        if k % 3:  # a gather of the rows' handles, scattered back
            gathered = rows.handles[some]
            o_codes, o_pos = objects.lane_codes_at(sub, gathered)
            assert (gathered != 0).all()
            rows.handles[some] = gathered
            assert_array_equal(objects.positions(sub, gathered), o_pos)
        else:  # the rows named, all ids and handles passed (what the listener does)
            o_codes, o_pos = objects.lane_codes_at(rows.ids, rows.handles, some)
            assert (rows.handles[some] != 0).all()
            assert_array_equal(objects.positions(rows.ids, rows.handles, some), o_pos)
            assert_array_equal(reader.positions(rows.ids, rows.handles, some), o_pos)
        assert_array_equal(o_codes, [code_of.get(v.getLaneID(i), -1) for i in sub])
        assert_array_equal(o_pos, [v.getLanePosition(i) for i in sub])
    assert -1 in seen and len(seen) > 10
    with pytest.raises(IndexError, match="not a row"):
        objects.lane_codes_at(rows.ids, rows.handles, np.array([len(rows.ids)]))
    with pytest.raises(ValueError, match="int64"):
        _sumo_direct.read_lanes(ids[:2], np.empty(2), np.empty(2))
    with pytest.raises(TypeError):
        _sumo_direct.read_lanes("ab", np.empty(2, dtype=np.int64), np.empty(2))
    with pytest.raises(conn.api.TraCIException, match="not known"):
        _sumo_direct.read_lanes(["no-such-car"], np.empty(1, dtype=np.int64), np.empty(1))


@pytest.mark.sumo
def test_one_pass_read_and_advance_tracks_sumos_lanes_and_refuses_bad_arguments(hilltown):
    """read_advance over 60 steps of hilltown (0.2 s) from the lanes and positions read once:
    every vehicle's tracked position and edge are SUMO's after each step (lanes read
    again near their ends, every 7th position checked); the period and the lane tables
    are checked; an unknown vehicle raises SUMO's error before any position moved (the
    listener then closes it and reads again)."""
    from roadload.sim import _sumo_direct

    conn = hilltown
    reader = object_reader(conn)
    lanes = [lane for lane in conn.api.lane.getIDList() if not lane.startswith(":")]
    code_of = {lane: k for k, lane in enumerate(lanes)}
    reader.bind_lanes(code_of)
    edge_ids = sorted({lane.rsplit("_", 1)[0] for lane in lanes})
    edge = np.array([edge_ids.index(lane.rsplit("_", 1)[0]) for lane in lanes] + [-1])
    length = np.array([conn.api.lane.getLength(lane) for lane in lanes])
    ends = np.append(length - 0.001, -np.inf)
    rules = adapter.LaneRules(np.full(len(lanes), -1, np.int64), length, ends, edge, 7,
                              0.001, 1e-6)
    rows, _ = read_along(conn, reader, 60, seed=3)
    code, pos = reader.lane_codes_at(rows.ids, rows.handles)
    end = ends[code]
    v = conn.api.vehicle
    dt = conn.step_length_s()
    checks = rereads = 0
    for step in range(60):
        conn.step()
        present = set(v.getIDList())
        keep = [k for k, i in enumerate(rows.ids) if i in present]
        rows.ids, rows.handles = [rows.ids[k] for k in keep], rows.handles[keep]
        code, pos, end = code[keep], pos[keep], end[keep]
        state, done = reader.read_advance(rows.ids, rows.handles, pos, code, end, dt,
                                          step % 7, rules)
        assert done.ok and done.moved == 0
        checks, rereads = checks + done.checks, rereads + done.rereads
        n = len(rows.ids)  # (the speeds: the reader's buffer, its first n entries)
        assert_array_equal(state.speed_mps[:n], [v.getSpeed(i) for i in rows.ids])
        assert_array_equal(pos, [v.getLanePosition(i) for i in rows.ids])
        real = [code_of.get(v.getLaneID(i), -1) for i in rows.ids]
        assert_array_equal(edge[code], edge[real])  # (a sideways change is not seen)
    assert len(rows.ids) > 5 and checks > 20 and rereads > 5
    n, m = len(rows.ids), len(lanes)
    args = [rows.ids, rows.handles, np.empty(n), pos, code, end, 0, 0, 1.0, 0]
    succ = rules.successor
    with pytest.raises(ValueError, match="every"):
        _sumo_direct.read_advance(*args, 0, 0.001, 1e-6, succ, length, ends, edge)
    with pytest.raises(ValueError, match="one entry per lane code"):
        _sumo_direct.read_advance(*args, 7, 0.001, 1e-6, succ, length, ends[:m], edge)
    pos = np.append(pos, 0.0)
    before = pos.copy()
    with pytest.raises(conn.api.TraCIException, match="not known"):
        reader.read_advance(rows.ids + ["no-such-car"], np.append(rows.handles, 0), pos,
                            np.append(code, 0), np.append(end, 0.0), 1.0, 0, rules)
    assert_array_equal(pos, before)


@pytest.mark.sumo
def test_departure_info_in_one_call_is_libsumos(hilltown):
    """Every vehicle that departs in 400 s of hilltown (their own routes, and one added on
    a named route): vType and route key (route_key of libsumo's getRouteID and getRoute),
    the same through the module and through SWIG's getters; with the places (through
    the vehicle objects, in the same call, written at the rows asked for) its lane code,
    position and a handle that reads its speed; the step's id lists (departed, arrived,
    teleports) in one call as libsumo's."""
    from roadload.sim import _sumo_direct

    conn = hilltown
    reader = adapter.StateReader(conn)
    objects = object_reader(conn)
    swig_conn = adapter.Connection(conn.api, conn.backend, conn.log_path, None)
    swig_conn._direct = None  # libsumo's Python getters only
    swig = adapter.StateReader(swig_conn)
    lanes = [lane for lane in conn.api.lane.getIDList() if not lane.startswith(":")]
    code_of = {lane: k for k, lane in enumerate(sorted(lanes))}
    objects.bind_lanes(code_of)
    v = conn.api.vehicle
    departed = arrived = 0
    keys = set()
    added = False
    while conn.running():
        conn.step()
        ids = list(conn.api.simulation.getDepartedIDList())
        if ids and not added:
            conn.add_route("r_named", v.getRoute(ids[0]))
            conn.add_vehicle("named_0", "r_named", v.getTypeID(ids[0]))
            added = True
        info = reader.depart_info(ids)
        assert info.type_ids == [v.getTypeID(i) for i in ids]
        assert info.route_keys == [adapter.route_key(v.getRouteID(i), v.getRoute(i))
                                   for i in ids]
        by_swig = swig.depart_info(ids)
        assert by_swig[:2] == info[:2]
        assert_array_equal(by_swig.speeds, info.speeds)
        assert_array_equal(info.speeds, [v.getSpeed(i) for i in ids])
        assert info._fields == ("type_ids", "route_keys", "speeds")  # (no places read)
        keys.update(info.route_keys)
        m = len(ids)
        handles, codes = np.zeros(m, dtype=np.int64), np.empty(m, dtype=np.int64)
        pos, speeds = np.empty(m), np.empty(m)
        assert objects.depart_into(ids, handles, codes, pos, speeds, 0) == tuple(info[:2])
        assert_array_equal(speeds, info.speeds)
        assert_array_equal(codes, [code_of.get(v.getLaneID(i), -1) for i in ids])
        assert_array_equal(pos, [v.getLanePosition(i) for i in ids])
        assert (handles != 0).all()
        # into the rows 3, 4, ... of longer arrays, as the listener's compute set
        n = len(ids) + 5
        cols = (np.full(n, 7, np.int64), np.full(n, 7, np.int64), np.full(n, 7.0),
                np.full(n, 7.0))
        assert objects.depart_into(ids, *cols, 3) == tuple(info[:2])
        for col, want in zip(cols, (handles, codes, pos, speeds)):
            assert_array_equal(col[3:3 + len(ids)], want)
            assert (col[:3] == 7).all() and (col[3 + len(ids):] == 7).all()
        rows = Rows()
        rows.ids, rows.handles = list(ids), handles.copy()
        assert_array_equal(read_speeds(objects, rows), info.speeds)
        departed += len(ids)
        ev = reader.events()
        assert ev.departed == ids
        assert ev.arrived == list(conn.api.simulation.getArrivedIDList())
        assert ev.teleport_start == list(conn.api.simulation.getStartingTeleportIDList())
        assert ev.teleport_end == list(conn.api.simulation.getEndingTeleportIDList())
        # the time in the same call, through the vehicle objects' binding
        assert objects.events().time_s == conn.api.simulation.getTime()
        arrived += len(ev.arrived)
    assert departed > 30 and arrived > 10
    assert "r_named" in keys and any(k.count("->") == 1 for k in keys)
    with pytest.raises(conn.api.TraCIException, match="not known"):
        _sumo_direct.depart_info(["no-such-car"])
    with pytest.raises(TypeError):
        _sumo_direct.depart_info("ab")
    with pytest.raises(TypeError, match="go together"):
        _sumo_direct.depart_info([], np.zeros(0, np.int64))
    with pytest.raises(conn.api.TraCIException, match="not known"):
        objects.depart_into(["no-such-car"], np.zeros(1, np.int64), np.zeros(1, np.int64),
                            np.zeros(1), np.zeros(1), 0)


@pytest.mark.sumo
def test_a_subscriptions_reader_reads_its_subscriptions_not_the_objects(hilltown):
    """A reader in subscriptions mode on libsumo (where the objects are available):
    departures are subscribed, also when their places are read (no object handle
    kept), and the speeds come from the subscriptions, handles or not."""
    conn = hilltown
    reader = adapter.StateReader(conn, mode="subscriptions")
    assert conn._objects and reader._read_speeds is None
    ids = []
    while not ids:
        conn.step()
        ids = list(conn.api.simulation.getDepartedIDList())
    n = len(ids)
    handles = np.full(n, 7, dtype=np.int64)
    codes, pos, speeds = np.empty(n, dtype=np.int64), np.empty(n), np.empty(n)
    reader.depart_into(ids, handles, codes, pos, speeds, 0)
    assert (handles == 0).all()  # no vehicle object kept
    assert_array_equal(pos, [conn.api.vehicle.getLanePosition(v) for v in ids])
    conn.step()
    st = reader.read(ids, handles=np.zeros(len(ids), dtype=np.int64))
    assert_array_equal(st.speed_mps, [conn.api.vehicle.getSpeed(v) for v in ids])


@pytest.mark.sumo
def test_sumo_errors_are_raised_as_libsumo_raises_them(hilltown):
    """An unknown id: libsumo.TraCIException with SUMO's message (what the listener's
    "removed between steps" path catches), and the next read works."""
    conn = hilltown
    for _ in range(60):
        conn.step()
    ids = list(conn.api.vehicle.getIDList())
    assert ids
    (speed, *_rest) = adapter._bulk_getters(conn)
    with pytest.raises(conn.api.TraCIException, match="Vehicle 'no-such-car' is not known"):
        speed(ids + ["no-such-car"])
    try:
        conn.api.vehicle.getSpeed("no-such-car")
    except conn.api.TraCIException as exc:
        swig_message = str(exc)
    with pytest.raises(conn.api.TraCIException) as info:
        speed(["no-such-car"])
    assert str(info.value) == swig_message
    assert adapter.is_sumo_error(info.value)
    assert_array_equal(speed(ids), [conn.api.vehicle.getSpeed(i) for i in ids])


def test_bad_arguments_are_refused():
    from roadload.sim import _sumo_direct

    with pytest.raises(TypeError):
        _sumo_direct.read(0, "not a list", np.empty(3))
    with pytest.raises(OSError, match="not loaded"):
        _sumo_direct.bind("/no/such/libsumo.so", RuntimeError, RuntimeError, ["getSpeed"])


@pytest.mark.sumo
def test_bad_arguments_with_a_bound_module(hilltown):
    from roadload.sim import _sumo_direct

    adapter._bulk_getters(hilltown)  # binds
    assert hilltown._objects
    with pytest.raises(ValueError, match="int64 buffer"):
        _sumo_direct.read_speeds(["a"], np.zeros(1), np.empty(1), 0, 1)
    with pytest.raises(ValueError, match="float64 buffer"):
        _sumo_direct.read_speeds(["a", "b"], np.zeros(2, np.int64), np.empty(1), 0, 1)
    with pytest.raises(TypeError):
        _sumo_direct.read_speeds("ab", np.zeros(2, np.int64), np.empty(2), 0, 1)
    with pytest.raises(ValueError, match="float64 buffer"):
        _sumo_direct.read(0, ["a", "b"], np.empty(1))
    with pytest.raises(ValueError, match="float64 buffer"):
        _sumo_direct.read(0, ["a"], np.empty(1, dtype=np.int32))
    with pytest.raises(TypeError):
        _sumo_direct.read(0, [1, 2], np.empty(2))
    with pytest.raises(IndexError):
        _sumo_direct.read(99, [], np.empty(0))
    with pytest.raises(OSError, match="getNoSuchValue"):
        _sumo_direct.bind(hilltown.api._libsumo.__file__, RuntimeError, RuntimeError,
                          ["getNoSuchValue"])


@pytest.mark.sumo
def test_the_choice(hilltown, monkeypatch):
    """ROADLOAD_LIBSUMO: an unknown value is a user error (one line); direct with traci is
    refused; objects and auto read the vehicle objects, direct only the public C++
    functions; swig binds nothing (SWIG's step and getters)."""
    monkeypatch.setenv("ROADLOAD_LIBSUMO", "fast")
    with pytest.raises(UserError, match="ROADLOAD_LIBSUMO='fast'"):
        adapter.direct(hilltown)
    monkeypatch.setenv("ROADLOAD_LIBSUMO", "direct")

    class Traci:
        backend = "traci"
        _direct = False

    with pytest.raises(UserError, match="needs the libsumo backend"):
        adapter.direct(Traci())
    for kind, objects in (("objects", True), ("direct", False), ("auto", True)):
        monkeypatch.setenv("ROADLOAD_LIBSUMO", kind)
        hilltown._direct = False  # bound again, as by a new connection
        assert adapter.direct(hilltown) is not None and hilltown._objects is objects
        assert (adapter.StateReader(hilltown)._read_speeds is not None) is objects
    monkeypatch.setenv("ROADLOAD_LIBSUMO", "swig")
    hilltown._direct, hilltown._step = False, None  # bound again, as by a new connection
    assert adapter.direct(hilltown) is None and not hilltown._objects
    hilltown.step()
    assert hilltown._step == hilltown.api.simulationStep


@pytest.mark.sumo
def test_the_step_without_the_gil_is_sumos_step(hilltown, monkeypatch):
    """The direct step advances SUMO's clock as libsumo's does, and calls the listeners
    attached to libsumo's step (as libsumo.simulationStep does), until detached."""
    conn = hilltown
    t0 = conn.time_s()
    from roadload.sim import _sumo_direct

    calls = []
    monkeypatch.setattr(_sumo_direct, "step", lambda t=0.0, real=_sumo_direct.step: (
        calls.append("direct"), real(t))[1])
    conn._step = None
    conn.step()
    assert calls == ["direct"] and conn.time_s() == t0 + conn.step_length_s()

    class Counter:
        def step(self, t=0):
            calls.append("listener")
            return True

    lid = adapter.attach_listener(conn, Counter())
    conn.step()
    conn.step()
    assert calls == ["direct"] + ["direct", "listener"] * 2
    adapter.detach_listener(conn, lid)
    conn.step()
    assert calls[-2:] == ["listener", "direct"]
    assert conn.time_s() == t0 + 4 * conn.step_length_s()


@pytest.mark.sumo
def test_runs_either_way_give_the_same_bits(monkeypatch):
    """hilltown's test demand with wind (so angles are read too): every total of every
    vehicle and edge equal to the last bit with the speeds from SUMO's vehicle objects,
    with libsumo's public C++ functions (step and reads) and with its Python functions
    only."""
    books = {}
    for kind in ("objects", "direct", "swig"):
        monkeypatch.setenv("ROADLOAD_LIBSUMO", kind)
        books[kind] = windy_hilltown_books()
    assert_same_books(books["objects"], books["swig"])
    assert_same_books(books["direct"], books["swig"])
