"""The traffic model reads a red stop line ahead as a standing body (no simulator needed)."""

import dataclasses

import numpy as np
import pytest

from aif_traffic.models import make_agent
from aif_traffic.models.traffic import EGO_COLUMNS, HIDDEN, ID, SLOT_COLUMNS, SLOTS, UWID, UX, UY, VALID
from aif_traffic.records import Observation
from aif_traffic.route import FramePose, RouteFrame
from aif_traffic.scenario import EGO_LENGTH, scenario_from_dict

FRAME = RouteFrame.from_points(np.array([[0.0, 10.0], [100.0, 10.0], [100.0, 110.0]]))  # east, then north


def _observe(s: float, speed: float, lines) -> Observation:
    x, y, _ = FRAME.to_world(s, 0.0)
    return Observation(t=0.0, x=float(x), y=float(y), heading=0.0, speed=speed, vx=speed, vy=0.0, ax=0.0, ay=0.0,
                       lanes=np.array([[0.0, 1.0]]), lane_width=3.2, speed_limit=13.9, route=FRAME,
                       frame_pose=FramePose(s=s, vs=speed, as_=0.0, r=0.0, vr=0.0, ar=0.0),
                       stop_lines=np.array(lines, dtype=float).reshape(-1, 2))


@pytest.fixture()
def agent():
    scenario = scenario_from_dict({"name": "lines", "model": "traffic", "duration": 4.0})
    return make_agent(scenario, 0)


def _bodies(agent, obs):
    particles = agent.model.condition(np.zeros((2, agent.model.state_dim)), obs)
    slots = particles[0, EGO_COLUMNS:HIDDEN].reshape(SLOTS, SLOT_COLUMNS)
    return slots[(slots[:, VALID] > 0.0) & (slots[:, ID] <= -100.0)]


def test_a_red_stop_line_ahead_is_a_standing_body_beyond_the_line(agent):
    (body,) = _bodies(agent, _observe(40.0, 10.0, [[80.0, 1.0], [150.0, 0.0]]))
    assert body[UX] == pytest.approx(80.5) and body[UY] == pytest.approx(10.0)  # its rear on the line
    assert _bodies(agent, _observe(40.0, 10.0, [[80.0, 0.0]])).shape[0] == 0  # green: none


def test_an_amber_line_stops_the_ego_only_while_it_comfortably_can(agent):
    assert _bodies(agent, _observe(40.0, 10.0, [[80.0, 0.5]])).shape[0] == 1  # 37.5 m to stop from 10 m/s
    assert _bodies(agent, _observe(70.0, 10.0, [[80.0, 0.5]])).shape[0] == 0  # 7.5 m: it goes on


def test_a_red_line_it_cannot_stop_before_or_has_passed_is_no_body(agent):
    assert _bodies(agent, _observe(75.0, 13.0, [[80.0, 1.0]])).shape[0] == 0  # 2.5 m at 13 m/s
    assert _bodies(agent, _observe(80.0 - EGO_LENGTH / 2.0 + 0.1, 0.0, [[80.0, 1.0]])).shape[0] == 0  # its front is over
    (body,) = _bodies(agent, _observe(120.0, 0.0, [[150.0, 1.0]]))  # after the turn: on the north leg
    assert body[UX] == pytest.approx(100.0) and body[UY] == pytest.approx(60.5)


def test_the_driver_stops_before_a_red_line(agent):
    obs = _observe(40.0, 10.0, [[80.0, 1.0]])
    agent.reset(obs)
    s, v = 40.0, 10.0
    for _ in range(60):  # 12 s, integrating the ego's point mass along s by hand
        action, _ = agent.act(_observe(s, v, [[80.0, 1.0]]))
        v_new = max(v + action.acceleration * 0.2, 0.0)
        s, v = s + 0.5 * (v + v_new) * 0.2, v_new
    assert v < 0.2 and 75.0 < s + EGO_LENGTH / 2.0 < 80.0


def test_a_red_line_spans_every_lane_of_the_ego_s_carriageway(agent):
    """Three lanes of the ego's direction, the ego on the rightmost: the standing body covers all
    three and a lane's width beyond (so a lane change does not lead past a red line or the route's
    end: on a user's three-lane grid the ego pulled out to the third lane at its route's end and
    drove off the net)."""
    east = RouteFrame.from_points(np.array([[0.0, 10.0], [200.0, 10.0]]))
    obs = Observation(**{**_observe(40.0, 10.0, [[80.0, 1.0]]).__dict__, "route": east,
                         "lanes": np.array([[0.0, 1.0], [3.2, 1.0], [6.4, 1.0]])})
    particles = agent.model.condition(np.zeros((2, agent.model.state_dim)), obs)
    slots = particles[0, EGO_COLUMNS:HIDDEN].reshape(SLOTS, SLOT_COLUMNS)
    (body,) = slots[(slots[:, VALID] > 0.0) & (slots[:, ID] <= -100.0)]
    assert body[UX] == pytest.approx(80.5)
    lo, hi = body[UY] - body[UWID] / 2.0, body[UY] + body[UWID] / 2.0  # the frame runs east at y = 10: r = y - 10
    assert lo == pytest.approx(10.0 - 3.2) and hi == pytest.approx(10.0 + 6.4 + 3.2)
    (single,) = _bodies(agent, _observe(40.0, 10.0, [[80.0, 1.0]]))  # one lane: as before, a lane's width each side
    assert single[UY] == pytest.approx(10.0) and single[UWID] == pytest.approx(6.4)


def test_a_red_line_in_the_way_stops_the_pull_away_exemption_of_the_conflict_zones(agent):
    """With a red (or amber) line's body placed in the way through the next conflict zone the zone
    cost is the plain per-step one, so the ego standing at the zone's edge does not pull away into
    the line at a crawl."""
    zones = {"conflict_zones": np.array([[78.0, 95.0], [150.0, 160.0]])}
    condition = lambda lines: agent.model.condition(  # noqa: E731
        np.zeros((2, agent.model.state_dim)), Observation(**{**_observe(40.0, 10.0, lines).__dict__, **zones}))
    condition([[80.0, 1.0]])
    assert agent.model.stopping
    condition([[80.0, 0.0]])
    assert not agent.model.stopping
    condition([[80.0, 0.0], [152.0, 1.0]])  # red only at the zone after the next: no reason to hold back here
    assert not agent.model.stopping


def test_on_sumo_the_driver_stops_at_a_red_line_with_a_car_close_behind_it():
    """A car 12.5 m behind at the ego's speed, 10 m before a red line (SUMO's Ingolstadt net): predicted at its own speed,
    every stop was a rear-end collision and the ego ran the red; on SUMO a follower that can stop
    behind the ego at SUMO's deceleration is predicted to, and the ego stops at the line (the
    follower, driven here as a simple car-follower, stops behind it without contact)."""
    from aif_traffic.records import RoadUser

    scenario = scenario_from_dict({"name": "follower", "model": "traffic", "duration": 4.0, "world": {"backend": "sumo"}})
    agent = make_agent(scenario, 0)
    s, v, sf, vf = 67.5, 6.0, 55.0, 6.0  # 10 m before the line at 6 m/s; the follower's centre 12.5 m behind
    lines = [[80.0, 1.0]]

    def observe():
        x, y, _ = FRAME.to_world(sf, 0.0)
        car = RoadUser(id=7, kind="car", x=float(x), y=float(y), heading=0.0, vx=vf, vy=0.0, ax=0.0, length=5.0,
                       width=1.8)
        return dataclasses.replace(_observe(s, v, lines), road_users=(car,))

    agent.reset(observe())
    gaps = []
    for _ in range(60):  # 12 s
        action, _ = agent.act(observe())
        v_new = max(v + action.acceleration * 0.2, 0.0)
        s, v = s + 0.5 * (v + v_new) * 0.2, v_new
        gap = s - sf - EGO_LENGTH  # bumper to bumper
        vf_new = min(6.0, max(0.0, (gap - 2.5) / 1.0), vf + 2.6 * 0.2)  # keeps 1 s and 2.5 m behind the ego
        vf_new = max(vf_new, vf - 4.5 * 0.2)
        sf, vf = sf + 0.5 * (vf + vf_new) * 0.2, vf_new
        gaps.append(s - sf - EGO_LENGTH)
    assert v < 0.2 and s + EGO_LENGTH / 2.0 < 80.0  # stopped before the line
    assert min(gaps) > 0.0  # and the follower stopped behind it


def test_on_sumo_a_follower_closer_than_its_min_gap_does_not_push_the_ego_through_the_red():
    """SUMO's Ingolstadt net (route B, seed 1): the ego stands before a red line on a lane SUMO
    stretches (26.9 m long in the net, 20.2 m of shape), and a SUMO car keeping its 2.5 m minGap
    in lane units behind it stands 0.6-0.8 m behind its body, moving up a little each time the
    ego edges forward.  Predicted at its own speed and acceleration it touched the ego, and the
    ego pulled away through the red; a follower already closer than FOLLOW_GAP is predicted to
    stop halfway through the gap it has left, and the ego stays before the line."""
    from aif_traffic.records import RoadUser

    scenario = scenario_from_dict({"name": "creeper", "model": "traffic", "duration": 4.0, "world": {"backend": "sumo"}})
    agent = make_agent(scenario, 0)
    s, v = 80.0 - 2.6 - EGO_LENGTH / 2.0, 0.0  # front 2.6 m before the red line at 80 m
    sf, vf, af = s - EGO_LENGTH - 0.8, 0.2, 0.4  # the follower's centre: its front 0.8 m behind the ego's rear

    def observe():
        x, y, _ = FRAME.to_world(sf, 0.0)
        car = RoadUser(id=7, kind="car", x=float(x), y=float(y), heading=0.0, vx=vf, vy=0.0, ax=af, length=5.0,
                       width=1.8)
        return dataclasses.replace(_observe(s, v, [[80.0, 1.0]]), road_users=(car,))

    agent.reset(observe())
    for _ in range(30):  # 6 s; the follower closes up to 0.6 m behind the ego, taking 1 s over its gap
        action, _ = agent.act(observe())
        v_new = max(v + action.acceleration * 0.2, 0.0)
        s, v = s + 0.5 * (v + v_new) * 0.2, v_new
        gap = s - sf - EGO_LENGTH
        vf_new = min(vf + 0.8 * 0.2, max(gap - 0.6, 0.0) / 1.0)
        sf, vf, af = sf + 0.5 * (vf + vf_new) * 0.2, vf_new, (vf_new - vf) / 0.2
        assert s + EGO_LENGTH / 2.0 < 80.0  # never past the red line
    assert v < 0.2 and s + EGO_LENGTH / 2.0 > 77.0  # at rest before the line
