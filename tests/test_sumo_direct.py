"""libsumo's public C++ functions called directly (roadload.sim._sumo_direct, built at
installation by setup.py; roadload.sim.adapter's notes): there, bulk reads of the very
values of libsumo's Python getters, SUMO's errors as libsumo raises them, SUMO's step
without the GIL, runs that give the same bits either way, and a run whose module fails
to import or to bind writing the same reports through SWIG."""

from __future__ import annotations

import sys

import numpy as np
import pytest
from numpy.testing import assert_array_equal

import built
from roadload.errors import UserError
from roadload.sim import adapter
from roadload.sim.runner import RunOptions, read_sumocfg, sumo_arguments
from sumo_builders import HILLTOWN_TEST as HILLTOWN, assert_same_books, windy_hilltown_books

pytestmark = pytest.mark.skipif(not sys.platform.startswith("linux"),
                                reason="the module is built on Linux only (setup.py)")


def test_the_installation_built_the_module():
    """`pip install` (setup.py's build_ext) compiled it (an editable install builds it in
    place with `pip install -e .`): without it every read falls back to SWIG's getters
    (skipped, saying so, unless ROADLOAD_REQUIRE_BUILT=1)."""
    mod = built.module("roadload.sim._sumo_direct")
    assert callable(mod.bind) and callable(mod.read)
    assert not hasattr(mod, "read_speeds")  # libsumo's public functions only


@pytest.fixture
def direct_module():
    """roadload.sim._sumo_direct, or skip (fail with ROADLOAD_REQUIRE_BUILT=1)."""
    return built.module("roadload.sim._sumo_direct")


@pytest.fixture
def hilltown():
    files = read_sumocfg(HILLTOWN)
    conn = adapter.start(sumo_arguments(files, RunOptions(config=HILLTOWN, end_s=400.0)))
    try:
        yield conn
    finally:
        conn.close()


@pytest.mark.sumo
def test_bulk_reads_are_libsumos_own_values(hilltown, direct_module):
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


@pytest.mark.sumo
def test_lane_codes_read_in_one_call_are_the_lane_ids_codes(hilltown, direct_module):
    """Every vehicle of 300 s of hilltown: read_lanes' code is the code of libsumo's lane
    id among the lanes bound (−1 for the lanes left out: here every third, and the
    junction lanes), its position libsumo's lane position, the same through SWIG's
    getters; so for a third of the rows named (what the listener's re-reads pass)."""
    _sumo_direct = direct_module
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
    rng = np.random.default_rng(8)
    seen = set()
    for _ in range(300):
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
        some = rng.permutation(len(ids))[:max(1, len(ids) // 3)].astype(np.int64)
        sub = [ids[i] for i in some]
        r_codes, r_pos = reader.lane_codes_at(ids, some)
        assert_array_equal(r_codes, [code_of.get(v.getLaneID(i), -1) for i in sub])
        assert_array_equal(r_pos, [v.getLanePosition(i) for i in sub])
        assert_array_equal(reader.positions(ids, some), r_pos)
        for got, want in zip(fallback.lane_codes_at(ids, some), (r_codes, r_pos)):
            assert_array_equal(got, want)
        # the lane index on the edge alone, both ways
        for r in (reader, fallback):
            assert_array_equal(r.lane_indices_at(ids, some), [v.getLaneIndex(i) for i in sub])
    assert -1 in seen and len(seen) > 10
    with pytest.raises(IndexError, match="not a row"):
        reader.lane_codes_at(ids, np.array([len(ids)], dtype=np.int64))
    with pytest.raises(ValueError, match="int64"):
        _sumo_direct.read_lanes(ids[:2], np.empty(2), np.empty(2))
    with pytest.raises(TypeError):
        _sumo_direct.read_lanes("ab", np.empty(2, dtype=np.int64), np.empty(2))
    with pytest.raises(conn.api.TraCIException, match="not known"):
        _sumo_direct.read_lanes(["no-such-car"], np.empty(1, dtype=np.int64), np.empty(1))


@pytest.mark.sumo
def test_departure_info_in_one_call_is_libsumos(hilltown, direct_module):
    """Every vehicle that departs in 400 s of hilltown (their own routes, and one added on
    a named route): vType and route key (route_key of libsumo's getRouteID and getRoute),
    the same through the module and through SWIG's getters; with the places (in the same
    call, written at the rows asked for) its lane code, position and speed; the step's
    id lists (departed, arrived, teleports) and SUMO's time in one call as libsumo's."""
    _sumo_direct = direct_module
    conn = hilltown
    reader = adapter.StateReader(conn)
    swig_conn = adapter.Connection(conn.api, conn.backend, conn.log_path, None)
    swig_conn._direct = None  # libsumo's Python getters only
    swig = adapter.StateReader(swig_conn)
    lanes = [lane for lane in conn.api.lane.getIDList() if not lane.startswith(":")]
    code_of = {lane: k for k, lane in enumerate(sorted(lanes))}
    reader.bind_lanes(code_of)
    swig.bind_lanes(code_of)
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
        keys.update(info.route_keys)
        # into the rows 3, 4, ... of longer arrays, as the listener's compute set
        n = len(ids) + 5
        for r in (reader, swig):
            cols = (np.full(n, 7, np.int64), np.full(n, 7.0), np.full(n, 7.0))
            assert r.depart_into(ids, *cols, 3) == tuple(info[:2])
            want = ([code_of.get(v.getLaneID(i), -1) for i in ids],
                    [v.getLanePosition(i) for i in ids], info.speeds)
            for col, w in zip(cols, want):
                assert_array_equal(col[3:3 + len(ids)], w)
                assert (col[:3] == 7).all() and (col[3 + len(ids):] == 7).all()
        departed += len(ids)
        ev = reader.events()
        assert ev.departed == ids
        assert ev.arrived == list(conn.api.simulation.getArrivedIDList())
        assert ev.teleport_start == list(conn.api.simulation.getStartingTeleportIDList())
        assert ev.teleport_end == list(conn.api.simulation.getEndingTeleportIDList())
        assert ev.time_s == conn.api.simulation.getTime()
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
        reader.depart_into(["no-such-car"], np.zeros(1, np.int64), np.zeros(1), np.zeros(1), 0)


@pytest.mark.sumo
def test_a_subscriptions_reader_reads_its_subscriptions(hilltown):
    """A reader in subscriptions mode on libsumo: departures are subscribed, also when
    their places are read, and the speeds come from the subscriptions."""
    conn = hilltown
    reader = adapter.StateReader(conn, mode="subscriptions")
    reader.bind_lanes({})
    ids = []
    while not ids:
        conn.step()
        ids = list(conn.api.simulation.getDepartedIDList())
    n = len(ids)
    codes, pos, speeds = np.empty(n, dtype=np.int64), np.empty(n), np.empty(n)
    reader.depart_into(ids, codes, pos, speeds, 0)
    assert_array_equal(pos, [conn.api.vehicle.getLanePosition(v) for v in ids])
    assert set(conn.api.vehicle.getAllSubscriptionResults()) == set(ids)
    conn.step()
    st = reader.read(ids)
    assert_array_equal(st.speed_mps, [conn.api.vehicle.getSpeed(v) for v in ids])


@pytest.mark.sumo
def test_sumo_errors_are_raised_as_libsumo_raises_them(hilltown, direct_module):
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


def test_bad_arguments_are_refused(direct_module):
    _sumo_direct = direct_module

    with pytest.raises(TypeError):
        _sumo_direct.read(0, "not a list", np.empty(3))
    with pytest.raises(OSError, match="not loaded"):
        _sumo_direct.bind("/no/such/libsumo.so", RuntimeError, RuntimeError, ["getSpeed"])


@pytest.mark.sumo
def test_bad_arguments_with_a_bound_module(hilltown, direct_module):
    _sumo_direct = direct_module
    adapter._bulk_getters(hilltown)  # binds
    assert adapter.direct(hilltown) is _sumo_direct
    with pytest.raises(ValueError, match="int64 buffer"):
        _sumo_direct.read_lanes(["a"], np.zeros(1), np.empty(1))
    with pytest.raises(ValueError, match="float64 buffer"):
        _sumo_direct.depart_info(["a", "b"], np.zeros(2, np.int64), np.empty(1), np.empty(2))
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
def test_the_choice(hilltown, monkeypatch, direct_module):
    """ROADLOAD_LIBSUMO: an unknown value (the former "objects" too) is a user error (one
    line); direct with traci is refused; auto and direct bind the module; swig binds
    nothing (SWIG's step and getters)."""
    for bad in ("fast", "objects"):
        monkeypatch.setenv("ROADLOAD_LIBSUMO", bad)
        with pytest.raises(UserError, match=f"ROADLOAD_LIBSUMO='{bad}'"):
            adapter.direct(hilltown)
    monkeypatch.setenv("ROADLOAD_LIBSUMO", "direct")

    class Traci:
        backend = "traci"
        _direct = False

    with pytest.raises(UserError, match="needs the libsumo backend"):
        adapter.direct(Traci())
    for kind in ("direct", "auto"):
        monkeypatch.setenv("ROADLOAD_LIBSUMO", kind)
        hilltown._direct = False  # bound again, as by a new connection
        assert adapter.direct(hilltown) is direct_module
    monkeypatch.setenv("ROADLOAD_LIBSUMO", "swig")
    hilltown._direct, hilltown._step = False, None  # bound again, as by a new connection
    assert adapter.direct(hilltown) is None
    hilltown.step()
    assert hilltown._step == hilltown.api.simulationStep


@pytest.mark.sumo
def test_the_step_without_the_gil_is_sumos_step(hilltown, monkeypatch, direct_module):
    """The direct step advances SUMO's clock as libsumo's does, and calls the listeners
    attached to libsumo's step (as libsumo.simulationStep does), until detached."""
    conn = hilltown
    t0 = conn.time_s()
    _sumo_direct = direct_module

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
def test_runs_either_way_give_the_same_bits(monkeypatch, direct_module):
    """hilltown's test demand with wind (so angles are read too): every total of every
    vehicle and edge equal to the last bit with libsumo's public C++ functions (step and
    reads) and with its Python functions only."""
    books = {}
    for kind in ("direct", "swig"):
        monkeypatch.setenv("ROADLOAD_LIBSUMO", kind)
        books[kind] = windy_hilltown_books()
    assert_same_books(books["direct"], books["swig"])


#: ``roadload run`` of hilltown's test demand in a fresh process, the module's import or
#: bind made to fail first (``how``), printing which connections bound the module
_FALLBACK_RUN = """
import sys
how, out = sys.argv[1], sys.argv[2]
if how == "import":
    sys.modules["roadload.sim._sumo_direct"] = None  # the import fails
elif how == "bind":
    import roadload.sim._sumo_direct as mod

    def bind(*args):
        raise OSError("libsumo::Vehicle::getSpeed(std::string const&) not found (test)")

    mod.bind = bind
from roadload.sim import adapter

bound = []
direct = adapter.direct
adapter.direct = lambda conn: (lambda m: (bound.append(m is not None), m)[1])(direct(conn))
from roadload.cli.main import main

rc = main(["-v", "run", {config!r}, "--end", "300", "--out", out, "--no-figures"])
print("BOUND", any(bound), rc)
"""


@pytest.mark.sumo
def test_a_module_that_fails_to_import_or_bind_gives_the_same_reports(tmp_path, direct_module):
    """The automatic fallback: where roadload.sim._sumo_direct cannot be imported (not
    built) or does not bind (another libsumo), the run reads through SWIG's getters (an
    INFO line says why) and writes the same vehicles.csv, edges.csv and routes.csv, byte
    for byte, as the run through the module (each in its own process, as a user runs
    it)."""
    import subprocess

    from sumo_builders import HILLTOWN_TEST

    code = _FALLBACK_RUN.format(config=str(HILLTOWN_TEST))
    runs = {}
    for how in ("none", "import", "bind"):
        out = tmp_path / how
        p = subprocess.run([sys.executable, "-c", code, how, str(out)], capture_output=True,
                           text=True, cwd=tmp_path, timeout=600)
        assert p.returncode == 0, p.stderr[-2000:]
        runs[how] = (p.stdout.split()[-2:], p.stderr, out)
    assert runs["none"][0] == ["True", "0"]  # (the module binds: the fixture found it)
    for how in ("import", "bind"):
        assert runs[how][0] == ["False", "0"], how
        assert "libsumo through its Python functions only" in runs[how][1], how
        for name in ("vehicles.csv", "edges.csv", "routes.csv"):
            a, b = (runs[k][2] / name for k in ("none", how))
            assert a.read_bytes() == b.read_bytes(), (how, name)
    assert "not found (test)" in runs["bind"][1]
