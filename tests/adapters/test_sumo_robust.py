"""Users' networks on the traffic model's SUMO world (issue 14): what broke on netgenerate nets
not written here -- the lanes the route must change between -- on a small net made at test time
(the driver's side: tests/models/test_traffic_route_lanes.py)."""

from __future__ import annotations

import subprocess
from pathlib import Path

import numpy as np
import pytest

from aif_traffic.adapters.sumo_net import read_net
from aif_traffic.adapters.sumo_route import build_route, lane_ahead, lanes_beside, lanes_end, route_lane

pytest.importorskip("libsumo")
sumo = pytest.importorskip("sumo")
BIN = Path(sumo.SUMO_HOME) / "bin"


def _grid_world(folder: Path, stem: str):
    """The traffic world on the two-lane grid in ``folder`` (a config ``<stem>.sumocfg`` for it),
    the ego on A0B0 then B0B1, no warm-up."""
    from aif_traffic.adapters import make_world
    from aif_traffic.scenario import load_scenario
    from tests.conftest import SCENARIOS

    config = folder / f"{stem}.sumocfg"
    config.write_text('<configuration><input><net-file value="two.net.xml"/></input></configuration>')
    return make_world(load_scenario(SCENARIOS / "traffic" / "grid_sumo.toml",
                                    [f'world.sumo_config="{config}"', 'ego.route=""', 'ego.edges=["A0B0", "B0B1"]',
                                     "world.sumo_warmup=0.0"]))


@pytest.fixture(scope="module")
def two_lanes(tmp_path_factory) -> Path:
    """A 3 x 3 netgenerate grid, two 3.2 m lanes a direction."""
    folder = tmp_path_factory.mktemp("two_lanes")
    subprocess.run([str(BIN / "netgenerate"), "--grid", "--grid.number", "3", "--grid.length", "100", "-L", "2",
                    "--default.lanewidth", "3.2", "--no-turnarounds", "true", "-o", "two.net.xml"],
                   cwd=folder, check=True, capture_output=True)
    return folder


def test_the_driver_is_told_the_lane_its_route_turns_from_and_how_the_lanes_cross_the_frame(two_lanes):
    """East, right at B1 onto lane 0 of B1B0, left at B0 from its lane 1: along B1B0 the frame moves
    over (10 to 90 % of the edge); route_lane is lane 1's offset there, lane_ahead the lanes' offsets
    farther on (none where the lanes run parallel to the frame), lanes_end the edge's end (NaN in
    a junction)."""
    net = read_net(two_lanes / "two.net.xml", internal=True)
    route = build_route(net, ["A1B1", "B1B0", "B0C0"])
    first, middle = [p for p in route.pieces if not p.internal][:2]
    assert route_lane(net, route, 0.5 * (first.s0 + first.s1)) == 0.0  # no change needed: its own lane
    assert lane_ahead(net, route, 0.5 * (first.s0 + first.s1), 5.0, 16).shape == (0, 0)  # parallel lanes
    assert lanes_end(route, 0.5 * (first.s0 + first.s1)) == first.s1  # its lanes end at B1
    junction = next(p for p in route.pieces if p.internal)
    assert np.isnan(route_lane(net, route, 0.5 * (junction.s0 + junction.s1)))
    length = middle.s1 - middle.s0
    for u in (0.05, 0.3, 0.5, 0.7, 0.95):
        s = middle.s0 + u * length
        rows, _, _ = lanes_beside(net, route, s)
        lane1 = rows[1, 0]  # lanes right to left: lane 1 is the one B0's left turn leaves from
        assert route_lane(net, route, s) == pytest.approx(lane1, abs=1e-6)
        ahead = lane_ahead(net, route, s, 5.0, 16)
        assert ahead.shape == (2, 17) and ahead[:, 0] == pytest.approx(rows[:, 0], abs=1e-6)
        for k in (3, 8):  # 15 and 40 m on: where those lanes are then
            if s + 5.0 * k < middle.s1:
                later, _, _ = lanes_beside(net, route, s + 5.0 * k)
                assert ahead[:, k] == pytest.approx(later[:, 0], abs=1e-6)
        assert ahead[:, -1] == pytest.approx(lane_ahead(net, route, middle.s1 - 1e-3, 5.0, 0)[:, 0], abs=1e-2)  # held at the end
    assert route_lane(net, route, middle.s0 + 0.05 * length) == pytest.approx(3.2, abs=0.05)  # still to the left
    assert route_lane(net, route, middle.s1 - 0.05 * length) == pytest.approx(0.0, abs=0.05)  # the frame is in it
    assert np.isnan(lanes_end(route, 0.5 * (junction.s0 + junction.s1)))


def test_a_road_user_on_a_junction_turn_is_told_how_far_its_lane_still_turns(two_lanes):
    """On the internal lane of a left turn (about 90 degrees over a few metres) the remaining turn
    is the lane's heading change from the user's position to the lane's end: all of it at the
    start, none at the end, 0 on a straight edge, inf off the net's lanes."""
    from aif_traffic.adapters.sumo_route import lane_turn_left

    net = read_net(two_lanes / "two.net.xml", internal=True)
    route = build_route(net, ["A0B0", "B0B1"])  # left at B0

    def turned(piece) -> float:  # [rad] the heading change along an internal lane's shape
        d = np.diff(np.asarray(net.getLane(piece.lane).getShape()), axis=0)
        return float(np.unwrap(np.arctan2(d[:, 1], d[:, 0]))[-1] - np.arctan2(d[0, 1], d[0, 0]))

    turn = max((p for p in route.pieces if p.internal), key=turned)  # (a left turn's lanes: a stretch, then the bend)
    total, cache = turned(turn), {}
    assert total > np.radians(60.0)
    assert lane_turn_left(net, turn.lane, 0.0, cache) == pytest.approx(total, abs=0.05)
    assert 0.0 < lane_turn_left(net, turn.lane, 0.5 * turn.length, cache) < total
    assert lane_turn_left(net, turn.lane, turn.length, cache) == pytest.approx(0.0, abs=1e-6)
    assert lane_turn_left(net, "A0B0_0", 10.0, cache) == 0.0 and lane_turn_left(net, "nope", 0.0, cache) == np.inf


def test_sumo_inserts_the_ego_in_the_lane_its_route_frame_starts_on(two_lanes):
    """A route turning left at the end of its first edge starts on lane 1: SUMO inserts the ego
    there (departLane), so its check for room is made in the lane the ego then drives (it had
    inserted it on lane 0, beside a car in lane 1, into which the ego was put: a collision at t = 0)."""
    world = _grid_world(two_lanes, "two")
    try:
        world.reset(0)
        assert world.route.pieces[0].lane == "A0B0_1"
        assert world.traci.vehicle.getLaneID("ego") == "A0B0_1"
    finally:
        world.close()


def test_a_car_on_a_straight_lane_is_told_the_turn_its_route_takes_at_the_junction_ahead(two_lanes):
    """A SUMO car on the straight edge A1B1 whose route turns left at B1: its road user has the
    left turn's mean curvature (+, left) and angle (about 90 degrees) from where its lane ends
    (bend_at: its centre's distance to there); one going straight on at B1 has none."""
    from aif_traffic.records import Action

    world = _grid_world(two_lanes, "bend")
    try:
        world.reset(0)
        tr = world.traci
        tr.route.add("left", ["A1B1", "B1B2"])
        tr.route.add("straight", ["A1B1", "B1C1"])
        tr.vehicle.add("turner", "left", departPos="40", departLane="1", departSpeed="8")
        tr.vehicle.add("onward", "straight", departPos="40", departLane="0", departSpeed="8")
        world.step(Action(acceleration=0.0, lateral_acceleration=0.0))
        users = {u.key: u for u in world._users}
        turner = world._road_user(users["vehicle:turner"], 0.0)
        onward = world._road_user(users["vehicle:onward"], 0.0)
        left = users["vehicle:turner"]
        assert turner.turn == pytest.approx(np.pi / 2, abs=0.15) and turner.curvature > 0.02
        ahead = world.net.getLane(left.lane).getLength() - left.position + 2.5
        assert turner.bend_at == pytest.approx(ahead, abs=1e-6) and turner.bend_at > 5.0
        assert onward.bend_at == 0.0 and onward.curvature == 0.0
    finally:
        world.close()


def test_a_car_in_a_junction_turn_is_predicted_out_along_the_lane_it_turns_into(two_lanes):
    """While a SUMO car turns left through B1, the turn it is told it still has is measured from
    its body's centre, not its front bumper: its heading plus that turn is near the heading of
    the lane it turns into (within 0.3 rad at every step in the junction, 0.2 on average; from the
    front, 0.47 and 0.32: it fell short by about half its length over the turn's radius, and the
    prediction of a car turning right on red crossed a waiting ego's place).  What is left is the
    internal lane's first segment, which SUMO does not align with the lane before it."""
    from aif_traffic.records import Action

    world = _grid_world(two_lanes, "turning")
    try:
        world.reset(0)
        tr = world.traci
        tr.route.add("left", ["A1B1", "B1B2"])
        tr.vehicle.add("turner", "left", departPos="60", departLane="1", departSpeed="6")
        out = np.asarray(world.net.getLane("B1B2_0").getShape(), dtype=float)
        exit_heading = float(np.arctan2(*(out[1] - out[0])[::-1]))
        errors = []
        for _ in range(40):
            world.step(Action(acceleration=-1.0, lateral_acceleration=0.0))
            users = {u.key: u for u in world._users}
            car = users.get("vehicle:turner")
            if car is None or not car.lane.startswith(":"):
                continue
            told = world._road_user(car, 0.0)
            end = told.heading + np.sign(told.curvature) * told.turn  # where its predicted turn ends
            errors.append(abs((end - exit_heading + np.pi) % (2.0 * np.pi) - np.pi))
        assert len(errors) >= 3, errors  # it was in the junction for some steps
        assert max(errors) < 0.3 and np.mean(errors) < 0.2, errors  # from the front: 0.47 and 0.32
    finally:
        world.close()


def test_a_driver_without_lanes_changes_lanes_where_its_frame_does_over_a_short_window(two_lanes):
    """The frame of the occlusion and time-sharing worlds (change = LANE_CHANGE): along B1B0, where
    the route moves from lane 0 to lane 1, its centre line moves over within LANE_CHANGE m about
    the edge's middle (route.lane_changes) and lies on a lane's centre line everywhere else (a
    driver keeping to it stays within 0.5 m of a lane's centre outside its lane changes; over the
    traffic model's 10 to 90 % blend it was 1.4 to 1.7 m off for most of the edge)."""
    from aif_traffic.adapters.sumo_route import LANE_CHANGE, lane_on

    net = read_net(two_lanes / "two.net.xml", internal=True)
    ids = ["A1B1", "B1B0", "B0C0"]
    short, wide = build_route(net, ids, LANE_CHANGE), build_route(net, ids)
    middle = [p for p in short.pieces if not p.internal][1]
    (a, b), = short.lane_changes
    assert b - a == pytest.approx(LANE_CHANGE, rel=0.01) and 0.5 * (a + b) == pytest.approx(0.5 * (middle.s0 + middle.s1))
    (wa, wb), = wide.lane_changes
    wide_middle = [p for p in wide.pieces if not p.internal][1]
    assert wa == pytest.approx(wide_middle.s0 + 0.1 * (wide_middle.s1 - wide_middle.s0)) and wb - wa > 2.0 * LANE_CHANGE

    def off(route, s):
        x, y, _ = route.frame.to_world(s, 0.0)
        return abs(lane_on(net, route, s, float(x), float(y))[1])

    samples = np.arange(0.5, short.end - 0.5, 1.0)
    outside = [s for s in samples if not a - 0.5 <= s <= b + 0.5]
    assert max(off(short, s) for s in outside) < 0.05
    assert max(off(short, s) for s in samples if a <= s <= b) > 1.0  # (a lane change: it crosses between lanes)
    assert max(off(wide, s) for s in outside) > 0.5  # the wide blend: more than 0.5 m off outside that window


def test_a_car_that_changes_lanes_at_once_is_not_swept_across_the_ego(monkeypatch):
    """SUMO changes lanes within one step: a car overtaking 3.5 m to the ego's left that ends the
    step in the ego's lane 0.5 m ahead of its front was never across the ego's front corner, so
    the contact check does not latch a touch (r2 A seed 0 of the netgenerate checks), where a
    linear sweep across the lanes does; the same cut-in ending on the ego does touch, and a car
    sliding 0.8 m sideways is still swept (a continuous move)."""
    from aif_traffic.adapters import sumo
    from aif_traffic.geometry import body_box
    from aif_traffic.scenario import EGO_LENGTH

    world = object.__new__(sumo.SumoOcclusionWorld)  # only the contact geometry: no simulation
    ego_end = (2.0, 0.0, 0.0, 10.0)
    front = ego_end[0] + EGO_LENGTH / 2.0
    start = {"car": body_box(front - 3.5 - 2.0 + 2.25, 3.5, 4.5, 1.8)}  # beside the ego, 17.5 m/s
    end = {"car": body_box(front + 0.5 + 2.25, 0.0, 4.5, 1.8)}  # in its lane, rear 0.5 m ahead of its front
    world._last_pose, world._last_bodies = (0.0, 0.0, 0.0, 10.0), start
    assert world._first_touching_frame(ego_end, end) is None
    monkeypatch.setattr(sumo, "LANE_JUMP", np.inf)  # the sweep the check did before
    assert world._first_touching_frame(ego_end, end) == pytest.approx(2.0 / 3.0)
    monkeypatch.undo()
    onto = {"car": body_box(front - 1.0, 0.0, 4.5, 1.8)}
    assert world._first_touching_frame(ego_end, onto) == 1.0
    world._last_bodies = {"car": body_box(1.0, 2.6, 4.5, 1.8)}
    assert world._first_touching_frame(ego_end, {"car": body_box(1.5, 1.8, 4.5, 1.8)}) is not None


def test_a_car_before_a_bend_of_its_own_lane_is_predicted_along_the_bend(tmp_path):
    """A two-lane road straight for 60 m, then bending left by 0.5 rad: a car on its straight part
    (local curvature 0) is told the mean curvature of its lane's rest (the bend's heading change
    over the length left), not 0 -- on SUMO's Ingolstadt net a car in the left lane before a bend,
    predicted straight on, cut into the ego's lane in its prediction and the ego swerved 1.2 m."""
    from aif_traffic.adapters.sumo_route import lane_curvature, lane_rest_curvature
    from aif_traffic.adapters.sumo_traffic import SumoTrafficWorld
    from aif_traffic.adapters.sumo_users import SumoUser

    (tmp_path / "b.nod.xml").write_text('<nodes><node id="A" x="0" y="0"/><node id="B" x="110" y="25"/></nodes>')
    (tmp_path / "b.edg.xml").write_text('<edges><edge id="AB" from="A" to="B" numLanes="2" speed="13.89" '
                                        'shape="0,0 60,0 75,1.9 90,7.5 110,25"/></edges>')
    subprocess.run([str(BIN / "netconvert"), "-n", "b.nod.xml", "-e", "b.edg.xml", "-o", "b.net.xml",
                    "--offset.disable-normalization", "true"], cwd=tmp_path, check=True, capture_output=True)
    net = read_net(tmp_path / "b.net.xml", internal=True)
    cache: dict = {}
    lane = net.getLane("AB_1")
    rest = lane_rest_curvature(net, "AB_1", 10.0, cache)
    turned = np.arctan2(25.0 - 7.5, 110.0 - 90.0)  # the last segment's heading: the bend's heading change
    assert lane_curvature(net, "AB_1", 10.0, cache) == pytest.approx(0.0, abs=1e-3)
    assert rest == pytest.approx(turned / (lane.getLength() - 10.0), rel=0.25) and rest > 0.0
    assert lane_rest_curvature(net, "AB_1", lane.getLength(), cache) == 0.0
    world = SumoTrafficWorld.__new__(SumoTrafficWorld)  # _bend reads only the net, its cache and the links
    world.net, world._curvatures, world._links = net, cache, {}
    box = np.array([[12.0, 1.6, 5.0, 1.8, 0.0]])
    kappa, turn, bend_at = world._bend(SumoUser("vehicle:car", 1, "car", box, 12.0, "AB_1", 14.5))
    assert kappa == pytest.approx(lane_rest_curvature(net, "AB_1", 14.5, cache)) and turn > 0.3 and bend_at == 0.0
