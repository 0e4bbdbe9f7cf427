"""The one reader of .net.xml (roadload.io.net) against sumolib's readNet.

The reader replaces ``sumolib.net.readNet(withInternal=True)`` for the lane index and
the road surfaces (issue 14: the network was parsed three times). It must give what
sumolib gives, lane for lane, bit for bit: these tests compare the two on the shipped
scenarios (a real town with elevation, a hilly grid with traffic lights) and on a
network with 2-D shapes, edge params and a gzip file.
"""

from __future__ import annotations

import gzip
import shutil
from pathlib import Path

import numpy as np
import pytest
import sumolib

from roadload import scenarios
from roadload.errors import UserError
from roadload.io.net import read_net
from roadload.io.surfaces import read_edge_surfaces

SCENARIOS = Path(scenarios.__file__).parent


def _sumolib_lanes(path):
    net = sumolib.net.readNet(str(path), withInternal=True)
    ids, edges, lengths, shapes, succ, params = [], [], [], [], [], {}
    for edge in net.getEdges(withInternal=True):
        params[edge.getID()] = dict(edge.getParams())
        for lane in edge.getLanes():
            ids.append(lane.getID())
            edges.append(edge.getID())
            lengths.append(lane.getLength())
            shapes.append(np.asarray(lane.getShape3D(), dtype=float))
            nxt = {c.getViaLaneID() or c.getToLane().getID() for c in lane.getOutgoing()}
            succ.append(nxt.pop() if len(nxt) == 1 else None)
    return ids, edges, lengths, shapes, succ, params, net._location


def _assert_as_sumolib(path):
    ids, edges, lengths, shapes, succ, params, location = _sumolib_lanes(path)
    got = read_net(path)
    assert got.location == location
    assert got.lane_ids == ids
    assert got.lane_edge_ids == edges
    assert got.lane_length_m.tobytes() == np.array(lengths).tobytes()
    for i, s in enumerate(shapes):
        assert got.points[got.lane_start[i]:got.lane_start[i + 1]].tobytes() == s.tobytes()
    assert got.successor_ids == succ
    assert got.edge_params == params


@pytest.mark.parametrize("net", ["hilltown/hilltown.net.xml", "tezpur/tezpur.net.xml"])
def test_reader_gives_what_sumolib_gives(net):
    _assert_as_sumolib(SCENARIOS / net)


NET_2D = """<?xml version="1.0" encoding="UTF-8"?>
<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50">
    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,200.00,0.00" origBoundary="0,0,200,0" projParameter="!"/>
    <edge id=":B_0" function="internal">
        <lane id=":B_0_0" index="0" speed="13.89" length="0.10" shape="100.00,-1.60 100.00,-1.60"/>
    </edge>
    <edge id="AB" from="A" to="B" priority="-1" type="highway.track">
        <param key="surface" value="asphalt"/>
        <lane id="AB_0" index="0" speed="13.89" length="100.00" shape="0.00,-1.60 50.00,-1.60,2.5 100.00,-1.60">
            <param key="surface" value="gravel"/>
            <param key="other" value="lane"/>
        </lane>
        <param key="roadload.elevationNoise" value="0.4"/>
        <param key="roadload.elevationNoise" value="0.5"/>
    </edge>
    <edge id="BC" from="B" to="C" priority="-1">
        <lane id="BC_0" index="0" speed="13.89" length="100.00" shape="100.00,-1.60  200.00,-1.60"/>
        <lane id="BC_1" index="1" speed="13.89" length="100.00" shape="100.00,1.60 200.00,1.60"/>
    </edge>
    <edge id="X" function="connector" from="C" to="A">
        <lane id="X_0" index="0" speed="13.89" length="10.00" shape="200.00,0.00 0.00,0.00"/>
    </edge>
    <junction id="A" type="dead_end" x="0.00" y="0.00" incLanes="" intLanes="" shape="0.00,0.00"/>
    <junction id="B" type="priority" x="100.00" y="0.00" incLanes="AB_0" intLanes=":B_0_0" shape="100.00,0.00"/>
    <junction id="C" type="dead_end" x="200.00" y="0.00" incLanes="BC_0" intLanes="" shape="200.00,0.00"/>
    <connection from="AB" to="BC" fromLane="0" toLane="0" via=":B_0_0" dir="s" state="M"/>
    <connection from="AB" to="BC" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B_0" to="BC" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="BC" to="X" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
"""


def test_two_d_points_params_connectors_and_gzip(tmp_path):
    plain = tmp_path / "t.net.xml"
    plain.write_text(NET_2D)
    packed = tmp_path / "t.net.xml.gz"
    with open(plain, "rb") as f, gzip.open(packed, "wb") as g:
        shutil.copyfileobj(f, g)
    for path in (plain, packed):
        _assert_as_sumolib(path)
        got = read_net(path)
        assert got.successor_ids[got.lane_ids.index("AB_0")] is None  # two targets
        assert got.successor_ids[got.lane_ids.index(":B_0_0")] == "BC_0"
        assert got.edge_params["AB"]["roadload.elevationNoise"] == "0.5"  # the last one
        assert "X" not in got.lane_edge_ids                               # a macro connector
    # surfaces: the last surface param written inside the edge, lanes' included; every edge
    assert read_edge_surfaces(plain) == {":B_0": (None, None), "AB": ("gravel", "highway.track"),
                                         "BC": (None, None), "X": (None, None)}


def test_bad_network_is_one_user_error(tmp_path):
    bad = tmp_path / "bad.net.xml"
    bad.write_text("<net><edge id='a'><lane length='1' shape='0,0 1,0'>")
    with pytest.raises(UserError, match="cannot read the SUMO network"):
        read_net(bad)
    with pytest.raises(UserError, match="not found"):
        read_net(tmp_path / "missing.net.xml")
    broken = tmp_path / "shape.net.xml"
    broken.write_text("<net><edge id='a'><lane length='1' shape='0,0 1,x'/></edge></net>")
    with pytest.raises(UserError, match="malformed shape point"):
        read_net(broken)


# ------------------------------------------------------------------ the cache


def _same_index(a, b):
    va, vb = vars(a), vars(b)
    assert va.keys() == vb.keys()
    for k in va:
        x, y = va[k], vb[k]
        if isinstance(x, np.ndarray):
            assert x.dtype == y.dtype and x.shape == y.shape and x.tobytes() == y.tobytes(), k
        else:
            assert x == y, k


def test_cached_index_is_the_built_one_and_follows_the_content(tmp_path, monkeypatch):
    from roadload.io.net import cached_lane_index, lane_index

    cache = tmp_path / "cache"
    monkeypatch.setenv("ROADLOAD_CACHE_DIR", str(cache))
    net = tmp_path / "h.net.xml"
    shutil.copy(SCENARIOS / "hilltown/hilltown.net.xml", net)
    built = lane_index(net)
    first, s1 = cached_lane_index(net)          # builds and writes the entry
    assert len(list(cache.glob("lanes-*.npz"))) == 1
    again, s2 = cached_lane_index(net)          # reads it
    _same_index(first, built)
    _same_index(again, built)
    surfaces = read_edge_surfaces(net)
    assert s1 == surfaces                        # as read
    assert s2 == {e: surfaces[e] for e in again.edge_ids if e in surfaces} | {
        e: (None, None) for e in again.edge_ids if e not in surfaces}  # the index's edges
    # a changed network is a new key: never the old index
    text = net.read_text().replace('length="', 'length="1', 1)
    net.write_text(text)
    changed, _ = cached_lane_index(net)
    _same_index(changed, lane_index(net))
    assert changed.lane_length_m.tobytes() != built.lane_length_m.tobytes()
    assert len(list(cache.glob("lanes-*.npz"))) == 2
    # a damaged entry is passed over and replaced
    for p in cache.glob("lanes-*.npz"):
        p.write_bytes(b"not a cache entry")
    _same_index(cached_lane_index(net)[0], lane_index(net))
    _same_index(cached_lane_index(net)[0], lane_index(net))


def test_no_cache_or_an_unwritable_one_still_builds(tmp_path, monkeypatch):
    from roadload.io.net import cached_lane_index, lane_index

    net = SCENARIOS / "tezpur/tezpur.net.xml"
    monkeypatch.setenv("ROADLOAD_CACHE_DIR", "")
    _same_index(cached_lane_index(net)[0], lane_index(net))
    blocker = tmp_path / "file"
    blocker.write_text("a file where the cache directory would be")
    monkeypatch.setenv("ROADLOAD_CACHE_DIR", str(blocker / "cache"))
    _same_index(cached_lane_index(net)[0], lane_index(net))


def test_two_processes_starting_at_once_share_the_cache(tmp_path):
    import os
    import subprocess
    import sys

    cache = tmp_path / "cache"
    code = ("import sys, hashlib; from roadload.io.net import cached_lane_index; "
            "ix, _ = cached_lane_index(sys.argv[1]); "
            "print(hashlib.sha1(ix._table.tobytes() + ix.successor_code.tobytes() + "
            "'|'.join(ix.lane_ids).encode()).hexdigest())")
    env = dict(os.environ, ROADLOAD_CACHE_DIR=str(cache))
    net = str(SCENARIOS / "hilltown/hilltown.net.xml")
    for _ in range(2):  # both build (no entry yet), then both read
        procs = [subprocess.Popen([sys.executable, "-c", code, net], env=env, text=True,
                                  stdout=subprocess.PIPE, stderr=subprocess.PIPE)
                 for _ in range(3)]
        outs = [p.communicate(timeout=120) for p in procs]
        assert all(p.returncode == 0 for p in procs), outs
        assert len({o for o, _ in outs}) == 1
        assert [p.name for p in cache.iterdir()] == [next(cache.glob("lanes-*.npz")).name]
