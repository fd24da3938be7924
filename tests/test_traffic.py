"""The traffic model in highway-env's own environments (issue 13, first part)."""

from __future__ import annotations

import gymnasium
import numpy as np
import pytest
from highway_env.vehicle.kinematics import Vehicle

from aif_traffic.adapters import make_world
from aif_traffic.models import make_agent
from aif_traffic.runner import run_episode, run_scenario
from aif_traffic.scenario import load_scenario, scenario_from_dict
from tests.conftest import SCENARIOS


class ScriptedCar(Vehicle):
    """A car of highway-env that keeps its lane and follows a fixed acceleration schedule."""

    def __init__(self, road, position, speed, schedule=lambda t: 0.0, length=5.0, width=2.0, heading=0.0):
        super().__init__(road, position, heading=heading, speed=speed)
        self.LENGTH, self.WIDTH = length, width
        self.diagonal = float(np.hypot(length, width))
        self.schedule, self.clock = schedule, 0.0

    def act(self, action=None) -> None:
        a = self.schedule(self.clock)
        self.action = {"steering": 0.0, "acceleration": max(a, -self.speed * 15.0)}  # stops, never reverses

    def step(self, dt: float) -> None:
        self.clock += dt
        super().step(dt)


def scripted(env_id: str, ego_x: float, ego_lane_y: float, ego_speed: float, others, duration: float = 12.0,
             **config):
    """A traffic scenario in ``env_id`` whose road holds only the ego and ``others`` (callables
    road -> vehicle) after the reset."""
    raw = {"name": "scripted", "model": "traffic", "duration": duration,
           "world": {"env": env_id, "env_config": {"vehicles_count": 0, **config}, "lane_width": 4.0}}
    scenario = scenario_from_dict(raw)
    world = make_world(scenario)
    reset = world.reset

    def reset_with_scene(seed):
        reset(seed)
        road, ego = world.base.road, world.ego
        ego.position = np.array([ego_x, ego_lane_y])
        ego.velocity_xy = np.array([ego_speed, 0.0])
        ego.speed = ego_speed
        road.vehicles[:] = [ego] + [make(road) for make in others]
        ego.on_state_update()
        return world._observe()

    world.reset = reset_with_scene
    return scenario, world


def drive(scenario, world, seed=0):
    traj = run_episode(world, make_agent(scenario, seed), scenario, seed)
    world.close()
    return traj


def test_behind_a_car_braking_to_a_stop_the_ego_stops_without_contact():
    lead = lambda road: ScriptedCar(road, [60.0, 0.0], 10.0, lambda t: -4.0 if t >= 1.0 else 0.0)  # noqa: E731
    scenario, world = scripted("highway-v0", 30.0, 0.0, 10.0, [lead], duration=10.0, lanes_count=1)
    traj = drive(scenario, world)
    assert not traj.metrics["collision"]
    x, t = traj.column("x"), traj.column("t")
    assert x[-1] - x[t >= t[-1] - 2.0][0] < 0.5  # at rest behind the stopped car for the last 2 s
    assert np.nanmin(traj.column("lead_gap")) > 0.5


def test_behind_a_slower_car_it_settles_at_a_time_headway_of_at_least_a_second():
    lead = lambda road: ScriptedCar(road, [70.0, 0.0], 15.0)  # noqa: E731
    scenario, world = scripted("highway-v0", 30.0, 0.0, 25.0, [lead], duration=20.0, lanes_count=1)
    traj = drive(scenario, world)
    t, gap, v = traj.column("t"), traj.column("lead_gap"), traj.column("speed")
    late = t >= 12.0
    assert not traj.metrics["collision"]
    assert np.all(gap[late] / v[late] >= 1.0), (gap[late] / v[late]).min()
    assert abs(v[late].mean() - 15.0) < 1.0  # it follows, it does not stop


def test_two_way_it_does_not_pull_out_while_a_truck_hides_the_oncoming_lane():
    """A slow 12 m truck ahead in the ego's lane hides the oncoming lane; a car comes the other way
    behind it.  The ego stays in its lane until the car has passed and is seen (it may overtake after)."""
    truck = lambda road: ScriptedCar(road, [52.0, 4.0], 8.0, length=12.0, width=2.5)  # noqa: E731
    oncoming = lambda road: ScriptedCar(road, [190.0, 0.0], 20.0, heading=np.pi)  # noqa: E731
    scenario, world = scripted("two-way-v0", 30.0, 4.0, 12.0, [truck, oncoming], duration=10.0)
    agent = make_agent(scenario, 0)
    obs = world.reset(0)
    agent.reset(obs)
    car = world.base.road.vehicles[2]
    passed = False
    for _ in range(scenario.steps):
        action, _ = agent.act(obs)
        obs = world.step(action)
        seen = any(abs(u.x - car.position[0]) < 0.5 and u.vx < 0 for u in obs.road_users)
        passed = passed or car.position[0] < world.ego.position[0]
        if not (seen or passed):
            assert obs.y < -2.5, (obs.t, obs.y)  # the ego's body stays out of the oncoming lane
        assert not world.ego.crashed
    world.close()


@pytest.mark.parametrize("name", ["highway.toml", "merge.toml", "two_way.toml"])
def test_highway_envs_own_traffic_seed_0_no_collision_and_keeps_up(name):
    traj = run_scenario(load_scenario(SCENARIOS / "traffic" / name), seed=0)
    m = traj.metrics
    assert not m["collision"] and not m["lane_exit"]
    assert m["mean_speed"] > 15.0 and m["progress"] > 150.0
    assert "lead_gap" in traj.columns and "lead_speed" in traj.columns


def test_a_users_own_env_can_be_the_world():
    env = gymnasium.make("merge-v0", render_mode="rgb_array")
    scenario = load_scenario(SCENARIOS / "traffic" / "merge.toml", ["duration=4.0"])
    world = make_world(scenario, env=env)
    assert world.env is env
    traj = run_episode(world, make_agent(scenario, 0), scenario, 0)
    world.close()
    assert len(traj.rows) == 21 and traj.column("x")[-1] > traj.column("x")[0] + 40.0


def test_the_preferred_speed_is_the_roads_unless_the_scenario_sets_it():
    scenario = load_scenario(SCENARIOS / "traffic" / "highway.toml", ["duration=0.4"])
    world = make_world(scenario)
    agent = make_agent(scenario, 0)
    agent.reset(world.reset(0))
    assert agent.model.preferences.speed.mean == world.ego.lane.speed_limit == 30.0
    world.close()
    own = load_scenario(SCENARIOS / "traffic" / "highway.toml", ["preferences.speed={mean=22.0, std=1.0}"])
    assert not own.preferences.speed_from_road and own.preferences.speed.mean == 22.0


def test_an_env_the_traffic_world_does_not_know_is_refused_with_one_line():
    from aif_traffic.scenario import ScenarioError

    scenario = scenario_from_dict({"name": "r", "model": "traffic", "duration": 1.0, "world": {"env": "nope-v0"}})
    with pytest.raises(ScenarioError, match="world.env"):
        make_world(scenario)


def test_roundabout_the_ego_follows_its_route_through_the_ring_without_contact():
    """roundabout-v0, highway-env's traffic: the ego yields at the entry, drives its planned route
    in the ring's lane frame and stays within its lanes."""
    traj = run_scenario(load_scenario(SCENARIOS / "traffic" / "roundabout.toml"), seed=0)
    m = traj.metrics
    assert not m["collision"] and not m["lane_exit"]
    assert m["progress"] > 70.0 and m["mean_speed"] > 6.0
    assert np.all(np.abs(traj.column("r") - traj.column("lane_centre")) < 1.0)  # in a lane all along
    heading = np.unwrap(traj.column("heading"))
    assert heading.max() - heading.min() > np.pi / 2  # it went round, not straight on


def intersection_scene(name: str, others, duration: float = 12.0):
    """intersection-v0 holding only the ego (its own start and planned turn) and the vehicles
    ``others(road)`` makes, placed after every reset."""
    raw = {"name": name, "model": "traffic", "duration": duration,
           "world": {"env": "intersection-v0", "env_config": {"initial_vehicle_count": 0, "spawn_probability": 0.0},
                     "lane_width": 4.0}}
    scenario = scenario_from_dict(raw)
    world = make_world(scenario)
    reset = world.reset

    def reset_with_scene(s):
        reset(s)
        road = world.base.road
        road.vehicles[:] = [world.ego, *others(road)]
        return world._observe()

    world.reset = reset_with_scene
    return scenario, world


def crossing_car(road, longitudinal: float, speed: float):
    """highway-env's IDM car on the priority road from the west, going straight across."""
    from highway_env.vehicle.behavior import IDMVehicle

    car = IDMVehicle.make_on_lane(road, ("o1", "ir1", 0), longitudinal=longitudinal, speed=speed)
    car.plan_route_to("o3")
    return car


def crossing_scene(car_longitudinal: float, seed: int = 0):
    """The ego and one car on the priority road, going straight across."""
    return intersection_scene("crossing", lambda road: [crossing_car(road, car_longitudinal, 9.0)])


def test_intersection_the_ego_waits_before_the_box_for_a_crossing_car_then_goes():
    scenario, world = crossing_scene(80.0)
    agent = make_agent(scenario, 0)
    obs = world.reset(0)
    agent.reset(obs)
    zone = obs.conflict_zones[0]
    car = world.base.road.vehicles[1]
    waited = False
    for _ in range(scenario.steps):
        action, _ = agent.act(obs)
        obs = world.step(action)
        car_in_box = abs(car.position[0]) < 8.0 and abs(car.position[1]) < 8.0
        if car_in_box:
            assert obs.frame_pose.s + 2.5 < zone[1], obs.t  # not across the box while the car crosses it
            waited = waited or obs.frame_pose.s + 2.5 < zone[0] + 1.0
        assert not world.ego.crashed, obs.t
    assert waited
    assert obs.frame_pose.s > zone[1]  # and it went on once the car had passed
    world.close()


def corner_scene(truck: bool, car_longitudinal: float | None = None, duration: float = 9.0):
    """The ego's left turn (its planned route), a 12 m truck standing in the south arm's outgoing
    lane at the corner, which hides the west arm's incoming lane from the approaching ego, and
    optionally a car on that lane going straight across."""

    def others(road):
        vehicles = []
        if truck:
            index = ("il0", "o0", 0)
            lane = road.network.get_lane(index)
            body = Vehicle(road, lane.position(6.0, 0.0), lane.heading_at(6.0), 0.0)
            body.LENGTH, body.WIDTH = 12.0, 2.6
            body.route, body.lane_index, body.lane = [index], index, lane  # (intersection-v0 clears cars without a route)
            vehicles.append(body)
        if car_longitudinal is not None:
            vehicles.append(crossing_car(road, car_longitudinal, 10.0))
        return vehicles

    return intersection_scene("corner", others, duration)


def _through_the_corner(truck: bool, car_longitudinal: float | None = None, duration: float = 9.0):
    """Drive the corner scene: the speed [m/s] at which the ego's body enters the junction, whether
    it touched anything, its final s [m] and the junction's far end."""
    scenario, world = corner_scene(truck, car_longitudinal, duration)
    agent = make_agent(scenario, 0)
    obs = world.reset(0)
    agent.reset(obs)
    zone = obs.conflict_zones[0]
    entry = None
    for _ in range(scenario.steps):
        action, _ = agent.act(obs)
        if entry is None and obs.frame_pose.s >= zone[0]:
            entry = obs.speed
        obs = world.step(action)
    crashed, s = bool(world.ego.crashed), obs.frame_pose.s
    world.close()
    return entry, crashed, s, zone[1]


def test_the_ego_slows_into_a_junction_whose_cross_street_a_truck_hides_and_yields_to_a_car_from_behind_it():
    """The hidden-cross-traffic hypothesis (models.hidden_traffic): with the west arm hidden by a
    truck at the corner the ego enters the junction at least 1 m/s slower than with it in sight;
    a car that was behind the truck does not meet it; and with the arm empty it goes on."""
    seen, crashed_seen, s_seen, end = _through_the_corner(truck=False)
    hidden, crashed_hidden, s_hidden, _ = _through_the_corner(truck=True)
    assert not crashed_seen and not crashed_hidden
    assert hidden < seen - 1.0, (hidden, seen)
    assert s_hidden > end and s_seen > end  # through the junction either way
    _, crashed_car, s_car, _ = _through_the_corner(truck=True, car_longitudinal=45.0, duration=12.0)  # it waits for the car
    assert not crashed_car and s_car > end


def test_a_run_does_not_depend_on_the_highway_env_runs_before_it_in_the_process():
    """intersection-v0 sets its IDM cars' class attributes (DISTANCE_WANTED, COMFORT_ACC_MAX/MIN)
    at every reset; the worlds put highway-env's vehicle classes back before theirs, so a
    highway-v0 run gives the same CSV after an intersection-v0 run as before it."""
    from highway_env.vehicle.behavior import IDMVehicle

    highway = load_scenario(SCENARIOS / "traffic" / "highway.toml", ["duration=2.0"])
    before = run_scenario(highway, seed=1).csv_text()
    defined = IDMVehicle.COMFORT_ACC_MAX
    run_scenario(load_scenario(SCENARIOS / "traffic" / "intersection.toml", ["duration=0.4"]), seed=1)
    assert IDMVehicle.COMFORT_ACC_MAX == 6 != defined  # what intersection-v0 leaves behind
    assert run_scenario(highway, seed=1).csv_text() == before
    assert IDMVehicle.COMFORT_ACC_MAX == defined
