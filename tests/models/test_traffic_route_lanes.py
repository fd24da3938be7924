"""The traffic model on users' SUMO networks (issue 14): it pulls away through a junction from a
stop at its edge, keeps to the lane its route turns from and follows lanes that cross its route's
frame (no simulator needed: the ego's point mass is integrated by hand in the frame)."""

import numpy as np
import pytest

from aif_traffic.kinematics import step_point_mass
from aif_traffic.models import make_agent
from aif_traffic.records import LANE_AHEAD_STEP, Observation
from aif_traffic.route import FramePose, RouteFrame
from aif_traffic.scenario import DT, EGO_LENGTH, scenario_from_dict

EAST = RouteFrame.from_points(np.stack([np.linspace(0.0, 300.0, 301), np.zeros(301)], axis=1))


def _right_turn() -> RouteFrame:
    """60 m east, a right turn of radius 6 m, then 60 m south (points every 0.5 m)."""
    arc = np.linspace(0.0, np.pi / 2, 20)
    pts = np.concatenate([np.stack([np.arange(0.0, 60.0, 0.5), np.zeros(120)], axis=1),
                          np.stack([60.0 + 6.0 * np.sin(arc), -6.0 + 6.0 * np.cos(arc)], axis=1),
                          np.stack([np.full(120, 66.0), -6.5 - np.arange(0.0, 60.0, 0.5)], axis=1)])
    frame = RouteFrame.from_points(pts)
    return frame


@pytest.fixture()
def agent():
    """The traffic driver as on SUMO (its kinematics and zone cost are the SUMO world's)."""
    return make_agent(scenario_from_dict({"name": "lanes", "model": "traffic", "duration": 10.0,
                                          "world": {"backend": "sumo"}}), 0)


def _observe(frame, state, lanes, speed_limit: float = 13.9, **extra) -> Observation:
    s, vs, r, vr = state
    x, y, _ = frame.to_world(s, r)
    return Observation(t=0.0, x=float(x), y=float(y), heading=0.0, speed=vs, vx=vs, vy=vr, ax=0.0, ay=0.0,
                       lanes=np.asarray(lanes, dtype=float), lane_width=3.2, speed_limit=speed_limit, route=frame,
                       frame_pose=FramePose(s=s, vs=vs, as_=0.0, r=r, vr=vr, ar=0.0), **extra)


def _drive(agent, frame, state, steps, lanes_at, **extra):
    """Integrate the ego's point mass in the frame for ``steps`` steps; lanes_at(s) -> (lanes, extra)."""
    path = []
    for k in range(steps):
        lanes, more = lanes_at(state[0])
        obs = _observe(frame, state, lanes, **extra, **more)
        if k == 0:
            agent.reset(obs)
        action, _ = agent.act(obs)
        s, vs, _, r, vr, _ = step_point_mass(state[0], state[1], state[2], state[3], action.acceleration,
                                             action.lateral_acceleration, DT)
        state = (float(s), float(vs), float(r), float(vr))
        path.append(state)
    return np.array(path)


def test_the_zone_cost_spares_a_start_through_the_zone_and_not_a_creep_into_it(agent):
    model = agent.model
    model.zones = np.array([[60.0, 80.0]])
    h = 20
    t = DT * np.arange(1, h + 1)
    front = 60.0 - EGO_LENGTH / 2.0 - 0.1  # standing with its front at the zone's edge
    go_a = np.full(h, 1.5)
    go_v, go_s = 1.5 * t, front + 0.75 * t * t
    creep_a = np.where(t <= 1.0, 1.0, np.where(t <= 2.0, -1.0, 0.0))
    creep_v = np.maximum(np.cumsum(creep_a) * DT, 0.0)
    creep_s = front + np.cumsum(creep_v) * DT
    assert model.zone_log_prob(go_s, go_v, go_a).sum() == 0.0  # pulling away: it is through at the horizon
    assert model.zone_log_prob(creep_s, creep_v, creep_a).sum() < -20.0  # creeping in and stopping: it waits there
    assert model.zone_log_prob(go_s, go_v).sum() < -20.0  # without accelerations: the old per-step cost


def test_on_a_living_street_driving_through_a_junction_at_the_limit_is_not_waiting(agent):
    """A 2.8 m/s limit (SUMO's highway.living_street): the zone's waiting speed is 0.8 of the
    preferred speed there, not 5 m/s, so driving through at the limit costs nothing and a standing
    ego pulls away and goes through (at 5 m/s every step in the zone cost, no 4 s horizon got
    through the junction at the limit, and the ego stood before it for ever: an OSM net of SUMO's)."""
    model = agent.model
    model.zones = np.array([[60.0, 75.0]])
    h = 20
    v = np.full(h, 2.78)
    s = 55.0 + 2.78 * DT * np.arange(1, h + 1)
    assert model.zone_log_prob(s, v).sum() < -20.0  # at the default preferred speed, 2.8 m/s is a crawl
    model.set_preferred_speed(2.78)
    assert model.zone_log_prob(s, v).sum() == 0.0
    assert model.zone_log_prob(s, 0.5 * v).sum() < -10.0  # crawling at half the limit still waits
    slow = make_agent(agent.model.scenario, 0)
    slow.model.set_preferred_speed(2.78)
    zones = np.array([[40.0, 51.0]])
    path = _drive(slow, EAST, (40.0 - EGO_LENGTH / 2.0 - 0.1, 0.0, 0.0, 0.0), 60, lambda s: ([[0.0, 1.0]], {}),
                  conflict_zones=zones, speed_limit=2.78)
    assert path[-1][0] > zones[0, 1] + EGO_LENGTH / 2.0  # through the junction within 12 s


def test_a_standing_ego_pulls_away_into_a_long_zone_with_a_tight_turn(agent):
    """Stopped at the edge of a 17 m conflict zone around a right turn of 6 m radius (a user's
    netgenerate junction with a crossing before it): before, every start cost more in the zone and
    the curve over the horizon than standing did, and the ego stood there for ever."""
    frame = _right_turn()
    zones = np.array([[57.5, 74.5]])
    path = _drive(agent, frame, (57.5 - EGO_LENGTH / 2.0 - 0.1, 0.0, 0.0, 0.0), 50,
                  lambda s: ([[0.0, 1.0]], {}), conflict_zones=zones)
    assert path[-1, 0] > zones[0, 1] + 5.0  # through the turn within 10 s
    assert np.abs(path[:, 2]).max() < 0.5


def test_the_ego_changes_into_the_lane_its_route_turns_from(agent):
    """Two lanes; the route leaves the road by the left one (route_lane 3.2 m): the ego, on the
    right one, changes over and stays; with no route lane it stays where it is."""
    two = [[0.0, 1.0], [3.2, 1.0]]
    path = _drive(agent, EAST, (10.0, 10.0, 0.0, 0.0), 40, lambda s: (two, {}), route_lane=3.2)
    assert abs(path[-1, 2] - 3.2) < 0.3 and abs(path[-1, 3]) < 0.3
    agent2 = make_agent(agent.model.scenario, 0)
    path = _drive(agent2, EAST, (10.0, 10.0, 0.0, 0.0), 40, lambda s: (two, {}))
    assert np.abs(path[:, 2]).max() < 0.3


def test_the_ego_follows_a_lane_that_crosses_the_frame(agent):
    """The route's centre line moves 3.2 m to the left over 60 m (SUMO: the route changes lanes
    along an edge) while the ego stays in the left lane: in the frame that lane comes towards
    r = 0 as lane_ahead says; the ego follows it within 0.5 m (without lane_ahead it lagged 1.1 m)."""
    def offset(s):
        u = np.clip((s - 30.0) / 60.0, 0.0, 1.0)
        return 3.2 * (1.0 - u * u * (3.0 - 2.0 * u))

    def lanes_at(s):
        ahead = offset(s + LANE_AHEAD_STEP * np.arange(17))
        return [[offset(s) - 3.2, 1.0], [offset(s), 1.0]], {"lane_ahead": np.stack([ahead - 3.2, ahead]),
                                                            "route_lane": offset(s)}
    path = _drive(agent, EAST, (10.0, 12.0, 3.2, 0.0), 50, lanes_at)
    lane = np.array([offset(s) for s in path[:, 0]])
    assert path[-1, 0] > 100.0 and np.abs(path[:, 2] - lane).max() < 0.5


def test_a_car_on_a_bend_is_predicted_along_it_only_as_far_as_the_bend_turns(agent):
    """A car at 8 m/s on a bend of 6 m radius that turns 90 degrees more: over 4 s it goes round
    the quarter circle, then straight on (heading +90 degrees); without the limit it would circle."""
    one = lambda v: np.array([v])  # noqa: E731
    x, y, vx, vy, h = agent.model.predict(one(0.0), one(0.0), one(8.0), one(0.0), one(0.0), one(0.0), one(1.0 / 6.0),
                                          20, one(np.pi / 2))
    assert h[0, -1] == pytest.approx(np.pi / 2) and vx[0, -1] == pytest.approx(0.0, abs=1e-9)
    arc = 6.0 * np.pi / 2  # [m] of the quarter circle; then straight north from (6, 6)
    assert x[0, -1] == pytest.approx(6.0) and y[0, -1] == pytest.approx(6.0 + 32.0 - arc)
    _, _, _, _, free = agent.model.predict(one(0.0), one(0.0), one(8.0), one(0.0), one(0.0), one(0.0), one(1.0 / 6.0), 20)
    assert free[0, -1] == pytest.approx(32.0 / 6.0)  # the full circle and more


def test_past_the_road_s_end_is_off_the_road(agent):
    """With road_end (SUMO: the route's end) a path whose front passes it is off the road at each
    step beyond, as heavily as leaving the road sideways; without it nothing changes."""
    model = agent.model
    model.condition(np.zeros((2, model.state_dim)), _observe(EAST, (80.0, 5.0, 0.0, 0.0), [[0.0, 1.0]], road_end=100.0))
    ss = np.array([[95.0, 97.0, 99.0, 101.0]])
    lp = model.lane_log_prob(np.zeros_like(ss), ss)
    exit_cost = float(model.preferences.road_exit.log_prob(np.array(True)))  # as for leaving the road sideways
    assert exit_cost < -100.0
    assert lp[0, 0] == lp[0, 1] and lp[0, 2] == pytest.approx(lp[0, 0] + exit_cost) == lp[0, 3]  # front past 100 m
    model.condition(np.zeros((2, model.state_dim)), _observe(EAST, (80.0, 5.0, 0.0, 0.0), [[0.0, 1.0]]))
    assert np.all(model.lane_log_prob(np.zeros_like(ss), ss) == lp[0, 0])


def test_a_car_signalling_a_turn_ahead_is_predicted_straight_to_it_then_round_it(agent):
    """bend_at: a car 10 m before the bend it signals goes straight on for those 10 m (heading
    unchanged), then round the bend (radius 6 m, 90 degrees), then straight; at bend_at 0 the arc
    begins at once, as before."""
    one = lambda v: np.array([v])  # noqa: E731
    args = (one(0.0), one(0.0), one(8.0), one(0.0), one(0.0), one(0.0), one(1.0 / 6.0), 20, one(np.pi / 2))
    x, y, _, _, h = agent.model.predict(*args, one(10.0))
    straight = 8.0 * DT * np.arange(1, 21) <= 10.0 + 1e-9
    assert np.all(h[0, straight] == 0.0) and np.all(y[0, straight] == 0.0)
    arc = 6.0 * np.pi / 2
    assert h[0, -1] == pytest.approx(np.pi / 2) and x[0, -1] == pytest.approx(16.0)
    assert y[0, -1] == pytest.approx(6.0 + 32.0 - 10.0 - arc)
    x0, y0, _, _, _ = agent.model.predict(*args, one(0.0))
    assert x0[0, -1] == pytest.approx(6.0) and y0[0, -1] == pytest.approx(6.0 + 32.0 - arc)


def _crossing(agent, user) -> float:
    """The first acceleration of the driver at 9 m/s east on its lane with ``user`` in sight."""
    state = (0.0, 9.0, 0.0, 0.0)
    obs = _observe(EAST, state, [[0.0, 1.0]], road_users=(user,))
    agent.reset(obs)
    return float(agent.act(obs)[0].acceleration)


def test_the_driver_does_not_take_the_gap_in_front_of_a_car_slowing_for_its_turn_across_its_way(agent):
    """A car 20 m ahead and 8 m to the left, heading west on a straight lane at 11 m/s, braking at
    4.5 m/s^2 and signalling the left turn 4 m ahead that takes it south across the ego's lane: the
    ego brakes (predicted straight on -- or to stop, from its braking, within its turn -- it was
    not in the way, and the ego kept going into it: a generated spider junction, issue 14)."""
    from aif_traffic.records import RoadUser

    turning = RoadUser(id=1, kind="car", x=24.0, y=8.0, heading=np.pi, vx=-11.0, vy=0.0, ax=-4.5, length=5.0,
                       width=1.8, curvature=1.0 / 8.0, turn=np.pi / 2, bend_at=4.0)
    assert _crossing(agent, turning) < -1.0
    straight_on = RoadUser(id=1, kind="car", x=24.0, y=8.0, heading=np.pi, vx=-11.0, vy=0.0, ax=0.0, length=5.0,
                           width=1.8)
    assert _crossing(agent, straight_on) > -0.5  # the same car going straight on along its lane: no reason to brake


def test_only_braking_cars_before_a_turn_not_going_the_ego_s_way_are_also_predicted_going_on(agent):
    """vehicles_may_go_on copies a car braking before the turn it signals (bend_at > 0) that
    crosses the ego's way or comes towards it -- not one braking behind the ego or ahead in its
    direction (copied, a car braking behind the ego standing at a red light was predicted to run
    into it, and the ego fled over the stop line), nor one braking with no turn ahead (for a light
    or a queue: copied, the ego waited for cars yielding in a junction until its run ended)."""
    from aif_traffic.models.traffic import SLOT_COLUMNS, UAX, UBEND, UHD, ULEN, UVX, UVY, UWID, UX, VALID

    rows = ((0.0, 5.0), (-np.pi / 2, 5.0), (np.pi, 5.0), (-np.pi / 2, 0.0))  # behind, crossing, oncoming, no turn
    slots = np.zeros((1, len(rows), SLOT_COLUMNS))
    for k, (heading, bend) in enumerate(rows):
        slots[0, k, [VALID, UX, ULEN, UWID, UHD, UAX, UBEND]] = [1.0, -20.0 + 30.0 * k, 5.0, 1.8, heading, -3.0, bend]
        slots[0, k, UVX], slots[0, k, UVY] = 8.0 * np.cos(heading), 8.0 * np.sin(heading)
    preds = agent.model.predict(slots[..., UX], slots[..., 3], slots[..., UVX], slots[..., UVY], slots[..., UAX],
                                slots[..., UHD], np.zeros((1, len(rows))), 20)
    *_, out, valid = agent.model.vehicles_may_go_on(preds, slots, slots[..., VALID] > 0.0, 20, 0.0)
    assert out.shape[1] == 6 and list(out[0, 4:, UHD]) == [-np.pi / 2, np.pi] and np.all(out[0, 4:, UAX] == 0.0)
    assert list(out[0, 4:, UX]) == [10.0, 40.0] and valid.shape == (1, 6)


def test_a_braking_car_that_gives_way_to_the_ego_is_not_also_predicted_going_on(agent):
    """A car braking before its turn across the ego's way is copied going on at its speed -- unless
    the world says it gives way to the ego at that junction and can still stop (RoadUser.gives_way,
    SUMO's right of way): then its braking is for the ego and it is predicted braking only.  The
    flag is the world's word for the step it was seen: a slot out of sight loses it."""
    from aif_traffic.models.traffic import (EGO_COLUMNS, HIDDEN, SLOT_COLUMNS, SLOTS, UAX, UBEND, UHD, ULEN, UVX, UVY,
                                            UWID, UX, UYIELD, VALID)

    slots = np.zeros((1, 2, SLOT_COLUMNS))
    for k, yields in enumerate((0.0, 1.0)):
        slots[0, k, [VALID, UX, ULEN, UWID, UHD, UAX, UBEND, UYIELD]] = [1.0, 10.0 + 30.0 * k, 5.0, 1.8, -np.pi / 2,
                                                                        -3.0, 5.0, yields]
        slots[0, k, UVY] = -8.0
    preds = agent.model.predict(slots[..., UX], slots[..., 3], slots[..., UVX], slots[..., UVY], slots[..., UAX],
                                slots[..., UHD], np.zeros((1, 2)), 20)
    *_, out, valid = agent.model.vehicles_may_go_on(preds, slots, slots[..., VALID] > 0.0, 20, 0.0)
    assert out.shape[1] == 3 and out[0, 2, UX] == 10.0 and out[0, 2, UAX] == 0.0  # only the one not giving way
    particles = np.zeros((2, agent.model.state_dim))
    particles[:, EGO_COLUMNS:HIDDEN].reshape(2, SLOTS, SLOT_COLUMNS)[:, :2] = slots[0]
    moved = agent.model.propagate(particles, np.zeros(2), np.random.default_rng(0))
    assert np.all(moved[:, EGO_COLUMNS:HIDDEN].reshape(2, SLOTS, SLOT_COLUMNS)[..., UYIELD] == 0.0)
