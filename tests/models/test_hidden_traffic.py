"""Where a car the driver cannot see could come from on the approaches to its route
(models.hidden_traffic), and the traffic model's hypotheses and contingency plans over it."""

import numpy as np
import pytest

from aif_traffic.adapters.approaches import approach_visibility
from aif_traffic.models import make_agent
from aif_traffic.models.hidden_traffic import CURVE_ACCELERATION, POSITIONS, SPACING_TIME, update_fronts
from aif_traffic.models.traffic import EGO_COLUMNS, HIDDEN, ID, SLOT_COLUMNS, SLOTS, UX, UY, VALID
from aif_traffic.records import Observation, RoadUser
from aif_traffic.route import Approach, FramePose, RouteFrame
from aif_traffic.scenario import scenario_from_dict

SPEED = 10.0  # [m/s] the approach's limit


def northbound(x: float = 30.0, length: float = 80.0, curvature: float = 0.0) -> Approach:
    """A lane coming north towards the route (the x axis) at x, traced south from y = -2."""
    d = np.arange(0.0, length + 1e-9, 2.0)
    return Approach(points=np.stack([np.full(d.size, x), -2.0 - d], axis=-1), distance=d,
                    heading=np.full(d.size, np.pi / 2), curvature=np.full(d.size, curvature), speed_limit=SPEED)


def test_an_approach_in_sight_all_along_holds_no_hidden_car():
    a = northbound()
    fronts, cars = update_fronts(None, (a,), (np.ones(a.distance.size, bool),), np.zeros((0, 5)), 0.2, SPEED)
    assert cars.shape == (0, 6) and fronts[0] == pytest.approx(80.0)


def test_the_hidden_car_is_at_the_first_point_out_of_sight_and_the_positions_beyond_it():
    a = northbound()
    sight = a.distance < 20.0  # seen up to 20 m
    fronts, cars = update_fronts(None, (a,), (sight,), np.zeros((0, 5)), 0.2, SPEED)
    assert fronts[0] == pytest.approx(20.0)
    assert cars.shape[0] == POSITIONS
    along = -2.0 - cars[:, 1]  # the distance of each up the approach
    np.testing.assert_allclose(along, 20.0 + SPEED * SPACING_TIME * np.arange(POSITIONS))
    np.testing.assert_allclose(cars[:, 2], np.pi / 2)  # coming towards the route
    np.testing.assert_allclose(cars[:, 3], SPEED)
    np.testing.assert_array_equal(cars[:, 5], np.arange(POSITIONS))


def test_a_stretch_seen_empty_stays_known_empty_while_a_crossing_car_hides_it():
    """A car cannot appear in the junction out of nowhere: the front comes nearer only at the
    approach's speed."""
    a = northbound()
    fronts, _ = update_fronts(None, (a,), (a.distance < 40.0,), np.zeros((0, 5)), 0.2, SPEED)
    assert fronts[0] == pytest.approx(40.0)
    fronts, cars = update_fronts(fronts, (a,), (np.zeros(a.distance.size, bool),), np.zeros((0, 5)), 0.2, SPEED)
    assert fronts[0] == pytest.approx(38.0)  # 2 m nearer, not at the route
    assert -2.0 - cars[0, 1] == pytest.approx(38.0)


def test_a_seen_car_driving_along_the_approach_comes_first():
    a = northbound()
    sight = a.distance < 20.0
    seen = np.array([[30.0, -12.0, 4.5, 2.0, np.pi / 2]])  # on the approach, 10 m up, heading to the route
    _, cars = update_fronts(None, (a,), (sight,), seen, 0.2, SPEED)
    assert cars.shape[0] == 0
    crossing = np.array([[30.0, -12.0, 4.5, 2.0, 0.0]])  # the same place, driving across it: no queue to wait in
    _, cars = update_fronts(None, (a,), (sight,), crossing, 0.2, SPEED)
    assert cars.shape[0] == POSITIONS and np.all(-2.0 - cars[:, 1] >= 20.0)


def test_in_a_curve_the_hidden_car_comes_at_a_speed_it_can_take_the_curve_at():
    a = northbound(curvature=0.05)
    _, cars = update_fronts(None, (a,), (a.distance < 20.0,), np.zeros((0, 5)), 0.2, SPEED)
    np.testing.assert_allclose(cars[:, 3], np.sqrt(CURVE_ACCELERATION / 0.05))


def test_the_sensor_sees_an_approach_past_bodies_and_not_behind_them():
    a = northbound()
    truck = np.array([[20.0, -10.0, 12.0, 2.6, np.pi / 2]])  # beside the approach, between it and the eye
    (clear,) = approach_visibility(np.array([0.0, 0.0]), (a,), np.zeros((0, 5)), 150.0)
    (hidden,) = approach_visibility(np.array([0.0, 0.0]), (a,), truck, 150.0)
    assert clear.all()
    # near the route in sight, then the truck's shadow, then in sight again far up (past its rear)
    assert hidden[:2].all() and not hidden[3:10].any() and hidden[-10:].all()
    (short,) = approach_visibility(np.array([0.0, 0.0]), (a,), np.zeros((0, 5)), 40.0)
    assert short[:12].all() and not short[14:].any()  # beyond 40 m from the eye (y < -26.5): not seen


FRAME = RouteFrame.from_points(np.array([[0.0, 0.0], [200.0, 0.0]]) + [[0.0, 0.0], [0.0, 1e-9]])


def _observe(agent_sight: np.ndarray, s: float = 0.0, speed: float = 8.0, users=()) -> Observation:
    a = northbound()
    x, y, _ = FRAME.to_world(s, 0.0)
    return Observation(t=0.0, x=float(x), y=float(y), heading=0.0, speed=speed, vx=speed, vy=0.0, ax=0.0, ay=0.0,
                       road_users=tuple(users), lanes=np.array([[0.0, 1.0]]), lane_width=4.0, speed_limit=SPEED,
                       route=FRAME, frame_pose=FramePose(s=s, vs=speed, as_=0.0, r=0.0, vr=0.0, ar=0.0),
                       conflict_zones=np.array([[26.0, 34.0]]), approaches=(a,), approach_visible=(agent_sight,))


JUNCTION = scenario_from_dict({"name": "junction", "model": "traffic", "duration": 4.0,
                               "belief": {"p_hidden_vehicle": 0.2}})


@pytest.fixture()
def agent():
    return make_agent(JUNCTION, 0)


def test_the_particles_with_the_hypothesis_hold_the_hidden_car_at_their_own_position(agent):
    d = northbound().distance
    obs = _observe(d < 10.0)
    agent.reset(obs)
    p = agent.belief.particles
    slots = p[:, EGO_COLUMNS:HIDDEN].reshape(-1, SLOTS, SLOT_COLUMNS)
    held = p[:, HIDDEN] > 0.5
    assert 0.1 < held.mean() < 0.3
    assert set(np.unique(p[held, HIDDEN])) == set(1.0 + np.arange(POSITIONS))
    phantom = (slots[..., ID] <= -200.0) & (slots[..., VALID] > 0.0)
    assert not phantom[~held].any() and phantom[held].sum(axis=1).min() == 1
    for k in range(POSITIONS):
        rows = slots[p[:, HIDDEN] == 1.0 + k][phantom[p[:, HIDDEN] == 1.0 + k]]
        np.testing.assert_allclose(rows[:, UX], 30.0)
        np.testing.assert_allclose(-2.0 - rows[:, UY], 10.0 + SPEED * SPACING_TIME * k)


def test_the_driver_slows_for_a_junction_whose_cross_street_it_cannot_see_and_plans_to_look(agent):
    d = northbound().distance
    blind = agent
    blind.reset(_observe(d < 4.0))
    action_blind, _ = blind.act(_observe(d < 4.0))
    assert blind.model.hypotheses(blind.belief.particles).shape[1] == 1  # contingency over the hidden car
    seeing = make_agent(JUNCTION, 0)
    seeing.reset(_observe(np.ones(d.size, bool)))
    action_seeing, _ = seeing.act(_observe(np.ones(d.size, bool)))
    assert seeing.model.hypotheses(seeing.belief.particles).shape[1] == 0  # nothing hidden: open loop
    assert action_blind.acceleration < action_seeing.acceleration - 0.5
