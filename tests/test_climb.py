"""The exact climb's starting point: heights SUMO moves a vehicle by without its driving
(a lane change between lanes of different height, a position past a lane's end) are
not charged (:func:`roadload.physics.tables.climb_start`, issue 25).

The pure rule is checked on hand-built straight lanes, whose elevations are linear and
computed here by hand; the run on a real SUMO network whose two lanes differ in height
by 0.1-0.3 m, against SUMO's own z of every vehicle (FCD)."""

from __future__ import annotations

import xml.etree.ElementTree as ET

import numpy as np
import pytest
from numpy.testing import assert_allclose

from roadload.elevation.lane_index import LaneIndex
from roadload.physics import tables
from roadload.physics.tables import climb_start

# edge "E": lane E_0 rises from 0 to 10 m over 100 m, E_1 beside it 0.3 m higher;
# edge "F" (lanes F_0, F_1) goes on from 10 and 10.3 m to 12 and 12.3 m over 200 m
_SHAPES = {"E_0": [(0, 0, 0.0), (100, 0, 10.0)], "E_1": [(0, 3, 0.3), (100, 3, 10.3)],
           "F_0": [(100, 0, 10.0), (300, 0, 12.0)], "F_1": [(100, 3, 10.3), (300, 3, 12.3)]}


def _road():
    ids = list(_SHAPES)
    # SUMO's lengths: the shapes' horizontal length (a geometry factor of sqrt(1 + s²))
    lengths = [100.0, 100.0, 200.0, 200.0]
    lanes = LaneIndex(ids, [i[0] for i in ids], lengths,
                      [np.array(s, dtype=float) for s in _SHAPES.values()])
    rows = tables.lane_rows(lanes, lanes.lane_edge_code, np.zeros(len(ids), dtype=bool))
    successor = np.array([2, 3, -1, -1])  # E_0 -> F_0, E_1 -> F_1
    return lanes.code_of, rows, tables.piece_rows(lanes), successor


def _z(lane: str, pos: float) -> float:
    """The elevation of a straight lane of _SHAPES at lane position ``pos`` (SUMO's
    length, the horizontal one here). [m]"""
    (x0, _, z0), (x1, _, z1) = _SHAPES[lane]
    return z0 + (z1 - z0) * pos / (x1 - x0)


def test_climb_start_by_hand():
    code, lanes, pieces, succ = _road()
    e0, e1, f0, f1 = (code[k] for k in ("E_0", "E_1", "F_0", "F_1"))

    def start(c, pos, lane_prev, pos_prev, climb_lane, z_prev=None):
        if z_prev is None:  # the climb lane's elevation where the vehicle was
            z_prev = _z(("E_0", "E_1", "F_0", "F_1")[climb_lane], pos_prev)
        return climb_start(c, pos, lane_prev, pos_prev, z_prev, climb_lane, lanes, pieces,
                           succ)

    # on its climb lane's edge it is not asked; a vehicle seen on E_1 that is on E_0
    # now (it changed lane before its first counted step): the climb goes on from where
    # it was seen, on the lane it was seen on
    assert start(e0, 50.0, e1, 49.0, -1, z_prev=5.2) == (5.2, e1)
    # an unknown lane now: nothing to take a climb on
    z, lane = start(-1, 5.0, e0, 99.0, e0)
    assert lane == -1 and z == pytest.approx(9.9)
    # an unknown lane before: from z_prev, on the lane it is on now
    assert start(f0, 5.0, -1, np.nan, -1, z_prev=7.0) == (7.0, f0)
    # from E_0 (its climb lane) into F_0: driven, from z_prev on
    assert start(f0, 4.0, e0, 95.0, e0) == (pytest.approx(9.5), f0)
    # it changed onto E_1 on edge E (its climbs were on E_0): the climb into F starts at
    # E_1's height where it was, 0.3 m above z_prev, which is not driven; it drove into
    # F_1, E_1's successor
    z, lane = start(f1, 4.0, e1, 95.0, e0)
    assert lane == f1 and z == pytest.approx(_z("E_1", 95.0)) and z - _z("E_0", 95.0) == \
        pytest.approx(0.3)
    # ... and changed lane again in the step it entered F (SUMO moves first, then
    # changes lanes): its climbs on F are on F_1, where it drove in
    assert start(f0, 4.0, e1, 95.0, e0)[1] == f1
    # past the end of E_0 by 2.18 m (a lane change at a standstill onto a shorter lane
    # keeps the position; the lane index reads E_0's end there), now 2.5 m into F_0: the
    # climb starts 2.18 m into F_0, not at E_0's end
    z, lane = start(f0, 2.5, e0, 102.18, e0, z_prev=10.0)
    assert lane == f0 and z == pytest.approx(_z("F_0", 2.18))
    # past the end by more than it is along the next lane now: not a jump (driven on)
    assert start(f0, 2.0, e0, 102.18, e0, z_prev=10.0) == (10.0, f0)


# --------------------------------------------------------------------- in SUMO
_NODES = """<nodes><node id="A" x="0" y="0" z="0"/><node id="B" x="400" y="0" z="12"/>
<node id="C" x="800" y="0" z="2"/><node id="D" x="1000" y="0" z="0"/></nodes>"""
# lane 1 of AB is 0.3 m above lane 0 all along, lane 1 of BC from 0.3 m at B to 0.1 m
# at C (a DEM sampled lane by lane); CD has one lane, so that every trip ends on the
# lane its climbs are taken on
_EDGES = """<edges>
<edge id="AB" from="A" to="B" numLanes="2" speed="19.44">
<lane index="0" shape="0,-4.8,0 400,-4.8,12"/><lane index="1" shape="0,-1.6,0.3 400,-1.6,12.3"/>
</edge>
<edge id="BC" from="B" to="C" numLanes="2" speed="19.44">
<lane index="0" shape="400,-4.8,12 800,-4.8,2"/><lane index="1" shape="400,-1.6,12.3 800,-1.6,2.1"/>
</edge>
<edge id="CD" from="C" to="D" numLanes="1" speed="13.89"/></edges>"""


@pytest.fixture(scope="module")
def two_heights(tmp_path_factory):
    from sumo_builders import overtaking_scenario

    return overtaking_scenario(tmp_path_factory.mktemp("two_heights"), _NODES, _EDGES,
                               "AB BC CD", seed=3)


def _fcd_z(path):
    """Per vehicle: SUMO's z of its first (insertion) and last FCD row. [m]"""
    first, last = {}, {}
    for ts in ET.parse(path).getroot():
        for v in ts:
            first.setdefault(v.get("id"), float(v.get("z")))
            last[v.get("id")] = float(v.get("z"))
    return first, last


def _books(cfg, **kw):
    from roadload.sim.runner import RunOptions, run

    res = run(RunOptions(config=cfg, surfaces=False, **kw))
    meta, tot = res.listener.vehicle_totals()
    return res, {m["vehicle_id"]: {k: tot[k][i] for k in ("grade_j", "climb_not_driven_m")}
                 for i, m in enumerate(meta)}


@pytest.mark.sumo
def test_lane_change_heights_are_not_charged(two_heights, tmp_path):
    """Over every trip, grade energy / (m·g) + the height not driven is SUMO's own z at
    the last row less z at insertion (to 1e-9); the flow changes lanes between the two
    heights, so that some of it is not driven; and reading the lanes only where they may
    have changed gives the same to 1e-9 as reading every vehicle's lane every step."""
    fcd = tmp_path / "fcd.xml"
    res, on_change = _books(two_heights, sumo_args=("--fcd-output", str(fcd), "--precision",
                                                    "10"))
    assert res.listener.lane_reads == "on-change"
    z0, z1 = _fcd_z(fcd)
    mass = {"f": 1500.0, "slow": 1800.0}
    assert len(on_change) > 60
    not_driven = []
    for vid, t in on_change.items():
        mg = mass[vid.split(".")[0]] * 9.80665
        assert_allclose(t["grade_j"] / mg + t["climb_not_driven_m"], z1[vid] - z0[vid],
                        rtol=1e-9, atol=1e-9, err_msg=vid)
        not_driven.append(t["climb_not_driven_m"])
    # the lane changes between heights 0.1-0.3 m apart leave as much not driven (and,
    # at the lane drop at C, a position past a lane's end)
    assert (np.abs(np.array(not_driven)) > 0.09).sum() > 10
    _, always = _books(two_heights, lane_reads="always")
    assert sorted(always) == sorted(on_change)
    for key in ("grade_j", "climb_not_driven_m"):
        assert_allclose([on_change[v][key] for v in always], [always[v][key] for v in always],
                        rtol=1e-9, atol=1e-9, err_msg=key)


@pytest.mark.sumo
def test_without_the_read_before_the_edge_end_on_change_would_differ(two_heights,
                                                                     monkeypatch):
    """The read the step before a vehicle can reach the end of a multi-lane edge is
    what makes ``lane_reads="on-change"`` see a lane change on that edge: without it
    (here switched off) vehicles are followed onto the wrong lane and their heights
    not driven differ from reading every lane every step."""
    from roadload.sim.listener import RoadLoadListener

    _, always = _books(two_heights, lane_reads="always")
    monkeypatch.setattr(RoadLoadListener, "_multi_lane",
                        staticmethod(lambda edge, climb: np.zeros(len(edge), dtype=bool)))
    _, blind = _books(two_heights)
    diff = [abs(blind[v]["climb_not_driven_m"] - always[v]["climb_not_driven_m"])
            for v in always]
    assert max(diff) > 0.05
