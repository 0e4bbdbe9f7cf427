"""libsumo's C++ functions called directly (roadload.sim._sumo_direct, built at installation
by setup.py; roadload.sim.adapter's notes): there, bulk reads of the very values of
libsumo's Python getters, SUMO's errors as libsumo raises them, SUMO's step without the
GIL, and runs that give the same bits either way."""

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


@pytest.mark.sumo
def test_lane_codes_read_in_one_call_are_the_lane_ids_codes(hilltown):
    """Every vehicle of 300 s of hilltown: read_lanes' code is the code of libsumo's lane
    id among the lanes bound (−1 for the lanes left out: here every third, and the
    junction lanes), its position libsumo's lane position."""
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
    assert -1 in seen and len(seen) > 10
    with pytest.raises(ValueError, match="int64"):
        _sumo_direct.read_lanes(ids[:2], np.empty(2), np.empty(2))
    with pytest.raises(TypeError):
        _sumo_direct.read_lanes("ab", np.empty(2, dtype=np.int64), np.empty(2))
    with pytest.raises(conn.api.TraCIException, match="not known"):
        _sumo_direct.read_lanes(["no-such-car"], np.empty(1, dtype=np.int64), np.empty(1))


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
    refused; swig binds nothing (SWIG's step and getters)."""
    monkeypatch.setenv("ROADLOAD_LIBSUMO", "fast")
    with pytest.raises(UserError, match="ROADLOAD_LIBSUMO='fast'"):
        adapter.direct(hilltown)
    monkeypatch.setenv("ROADLOAD_LIBSUMO", "direct")

    class Traci:
        backend = "traci"
        _direct = False

    with pytest.raises(UserError, match="needs the libsumo backend"):
        adapter.direct(Traci())
    monkeypatch.setenv("ROADLOAD_LIBSUMO", "swig")
    hilltown._direct, hilltown._step = False, None  # bound again, as by a new connection
    assert adapter.direct(hilltown) is None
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
    vehicle and edge equal to the last bit with libsumo's C++ functions (step and reads)
    and with its Python functions only."""
    books = {}
    for kind in ("direct", "swig"):
        monkeypatch.setenv("ROADLOAD_LIBSUMO", kind)
        books[kind] = windy_hilltown_books()
    assert_same_books(books["direct"], books["swig"])
