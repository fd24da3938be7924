"""highway-env's frame (y right) and the road frame (y left) meet in one place: adapters/frames.py.

The conversion functions are inverse and map highway-env's right to the road frame's right
(negative y); the envs hold highway-env's own numbers (no mirror inside them); the highway
adapter mirrors each quantity exactly once; and no module but frames.py contains a y mirror.
"""

from __future__ import annotations

import ast
import math
from pathlib import Path

import gymnasium
import numpy as np
import pytest
from highway_env.road.road import Road, RoadNetwork
from highway_env.vehicle.controller import ControlledVehicle

import aif_traffic
from aif_traffic import geometry
from aif_traffic.adapters import frames, make_world
from aif_traffic.records import Action
from aif_traffic.scenario import load_scenario

PACKAGE = Path(aif_traffic.__file__).resolve().parent


# -- the conversion functions -------------------------------------------------------------------
def test_to_road_and_from_road_are_inverse():
    values = np.array([-3.5, -1e-12, 0.0, 0.25, 2.0, math.pi / 3])
    np.testing.assert_array_equal(frames.to_road(frames.from_road(values)), values)
    np.testing.assert_array_equal(frames.from_road(frames.to_road(values)), values)
    for v in values:
        assert frames.to_road(frames.from_road(float(v))) == v and isinstance(frames.to_road(float(v)), float)
    points = np.array([[1.0, 2.0], [3.0, -0.5]])
    np.testing.assert_array_equal(frames.points_to_road(frames.points_from_road(points)), points)
    boxes = np.array([[30.0, 2.75, 12.0, 2.5, 0.2], [5.0, -1.0, 4.0, 2.0, -0.1]])
    np.testing.assert_array_equal(frames.boxes_from_road(frames.boxes_to_road(boxes)), boxes)
    assert frames.bounds_from_road(*frames.bounds_from_road(-0.1, 0.3)) == (-0.1, 0.3)


def test_the_mirror_flips_y_and_headings_only_and_leaves_no_negative_zero():
    np.testing.assert_array_equal(frames.points_to_road([[7.0, 2.0]]), [[7.0, -2.0]])
    np.testing.assert_array_equal(frames.boxes_to_road([[30.0, 2.75, 12.0, 2.5, 0.2]]),
                                  [[30.0, -2.75, 12.0, 2.5, -0.2]])
    assert frames.bounds_from_road(-0.1, 0.3) == (-0.3, 0.1)
    for zero in (0.0, -0.0):
        assert math.copysign(1.0, frames.to_road(zero)) == 1.0 and math.copysign(1.0, frames.from_road(zero)) == 1.0
    points = np.array([[1.0, 2.0]])
    frames.points_to_road(points)
    np.testing.assert_array_equal(points, [[1.0, 2.0]])  # the caller's array is not changed


def test_highway_envs_right_is_the_road_frames_negative_y():
    """highway-env's own "LANE_RIGHT" targets the lane at larger y; in the road frame that lane is
    at smaller y (to the right of the driver, y + left), and a heading towards it is negative."""
    road = Road(network=RoadNetwork.straight_road_network(lanes=2, length=200.0))
    car = ControlledVehicle(road, road.network.get_lane(("0", "1", 0)).position(20.0, 0.0), speed=10.0)
    car.act("LANE_RIGHT")
    right_lane_y = road.network.get_lane(car.target_lane_index).position(20.0, 0.0)[1]
    assert right_lane_y > car.position[1]  # highway-env: right is +y
    assert frames.to_road(right_lane_y) < frames.to_road(car.position[1])  # road frame: right is -y
    car.act()
    car.step(0.1)
    assert car.heading > 0.0 and car.velocity[1] > 0.0  # steering right in highway-env's frame
    assert frames.to_road(car.heading) < 0.0 and frames.to_road(car.velocity[1]) < 0.0  # clockwise, rightwards


# -- the envs hold highway-env's own numbers ----------------------------------------------------
def test_gaze_lane_state_and_observation_are_highway_envs_own_numbers():
    env = gymnasium.make("aif_traffic/GazeLane-v0", config={"ego": {"x": 0.0, "y": 1.0, "speed": 10.0},
                                                            "steering_noise": 0.0, "physical_actions": True}).unwrapped
    env.reset(seed=0)
    assert env.vehicle.position[1] == 1.0  # the config's y, unmirrored
    for _ in range(5):
        obs, *_ = env.step(np.array([0.0, 0.05, 1.0]))  # a positive steering rate: clockwise, to +y
    v = env.vehicle
    assert v.heading > 0.0 and v.position[1] > 1.0 and v.state[3] > 0.0
    np.testing.assert_array_equal(env.reading[:4], [v.position[0], v.position[1], v.heading, v.state[3]])
    np.testing.assert_array_equal(obs[:4], env.reading[:4].astype(np.float32))
    assert env.reading[6] == 0.05 and v.command[1] == 0.05


def test_occluded_pedestrian_env_holds_the_scene_as_configured():
    env = gymnasium.make("aif_traffic/OccludedPedestrian-v0", config={
        "ego": {"x": 0.0, "y": 0.5, "speed": 10.0}, "occluders": [[30.0, -2.75, 12.0, 2.5, 0.1]],
        "sites": [[39.0, -2.0, 1.0]]}).unwrapped
    obs, _ = env.reset(seed=0)
    assert env.vehicle.position[1] == 0.5 and obs[1] == 0.5
    assert env.road.objects[0].position[1] == -2.75 and env.road.objects[0].heading == 0.1
    ped = env.pedestrians[0]
    assert ped.position[1] == -2.0 and ped.walk_direction == 1.0  # from the kerb at -y towards +y


@pytest.mark.parametrize("site_y", [2.0, -2.0])
def test_the_envs_in_path_rule_is_the_models_rule_in_the_road_frame(site_y):
    """The true world's in-path test (highway-env frame, each pedestrian's own walk) agrees with
    the driver's model's (road frame, the kerb) all the way across the road."""
    env = gymnasium.make("aif_traffic/OccludedPedestrian-v0", config={"sites": [[39.0, site_y, 1.0]]}).unwrapped
    env.reset(seed=0)
    half, margin = env.config["lane_width"] / 2.0, env.config["pedestrian"]["clear_margin"]
    for y in np.linspace(-3.0, 3.0, 61):
        env.pedestrians[0].position = np.array([39.0, y])
        cleared = geometry.pedestrian_cleared(frames.to_road(site_y), frames.to_road(y), half, margin)
        assert env._in_path(0) == (not cleared), y


# -- the adapter mirrors once -------------------------------------------------------------------
def test_timesharing_world_steers_left_to_positive_road_y(scenarios_dir):
    scenario = load_scenario(scenarios_dir / "timesharing_vts.toml", ["world.steering_noise=0.0", "ego.y=1.0"])
    world = make_world(scenario)
    obs = world.reset(0)
    env = world.env.unwrapped
    assert obs.y == 1.0 and env.vehicle.position[1] == -1.0
    for _ in range(10):
        obs = world.step(Action(acceleration=0.0, steering_rate=0.05, gaze=1))  # counter-clockwise: left
    truth = world.ground_truth()
    assert truth.steering_rate == 0.05 == obs.steering_rate  # the command as given, in the road frame
    assert truth.steering > 0.0 and truth.heading > 0.0 and truth.y > 1.0 and truth.vy > 0.0
    assert env.vehicle.heading == -truth.heading and env.vehicle.position[1] == -truth.y
    assert obs.y == truth.y and obs.heading == truth.heading
    assert obs.crossed_left and not obs.crossed_right and truth.lane_exit  # beyond the left edge (+1.5 m)
    world.close()


def test_occlusion_world_puts_the_left_kerb_at_negative_highway_y(scenarios_dir):
    scenario = load_scenario(scenarios_dir / "layouts/bus_left.toml")
    world = make_world(scenario)
    world.reset(0)
    env = world.env.unwrapped
    assert all(o.y > 0 for o in scenario.world.occluders)  # the layout: the bus on the left kerb
    assert all(obj.position[1] < 0 for obj in env.road.objects)
    assert [obj.heading for obj in env.road.objects] == [frames.from_road(o.heading) for o in scenario.world.occluders]
    world.close()


# -- no module but frames.py mirrors y ----------------------------------------------------------
LATERAL = {"y", "heading", "travel_heading", "lateral_acceleration", "steering", "steering_rate", "theta", "delta"}


def _lateral(node: ast.AST) -> bool:
    """Whether an expression involves a lateral quantity or an angle: a name or attribute in
    LATERAL, or a subscript whose (last) index is the constant 1 (``p[1]``, ``rows[:, 1]``)."""
    for n in ast.walk(node):
        if isinstance(n, ast.Name) and n.id in LATERAL or isinstance(n, ast.Attribute) and n.attr in LATERAL:
            return True
        if isinstance(n, ast.Subscript):
            index = n.slice.elts[-1] if isinstance(n.slice, ast.Tuple) else n.slice
            if isinstance(index, ast.Constant) and index.value == 1:
                return True
    return False


def _negation(node: ast.AST | None) -> bool:
    """``-expr`` of a non-constant, or the ``0.0 - expr`` idiom."""
    if isinstance(node, ast.UnaryOp) and isinstance(node.op, ast.USub):
        return not isinstance(node.operand, ast.Constant)
    return isinstance(node, ast.BinOp) and isinstance(node.op, ast.Sub) and isinstance(node.left, ast.Constant) \
        and node.left.value == 0


def _number(node: ast.AST) -> float | None:
    """The value of a number literal, ``-1.0`` included; None for anything else."""
    if isinstance(node, ast.UnaryOp) and isinstance(node.op, ast.USub):
        value = _number(node.operand)
        return None if value is None else -value
    if isinstance(node, ast.Constant) and isinstance(node.value, (int, float)) and not isinstance(node.value, bool):
        return float(node.value)
    return None


def y_mirrors(source: str) -> list[str]:
    """The y mirrors in a module's source, as ``line: code``: a negated lateral quantity, a
    lateral name or keyword bound to a negation, ``0.0 - x``, a ``[1, -1]`` sign pattern, or
    anything named *mirror*."""
    found = []
    for n in ast.walk(ast.parse(source)):
        hit = _negation(n) and (isinstance(n, ast.BinOp) or _lateral(n.operand))
        if isinstance(n, ast.Assign) and _negation(n.value) and any(_lateral(t) for t in n.targets):
            hit = True
        if isinstance(n, ast.keyword) and n.arg in LATERAL and _negation(n.value):
            hit = True
        if isinstance(n, (ast.List, ast.Tuple)):
            numbers = {_number(e) for e in n.elts}
            hit = hit or {1.0, -1.0} <= numbers
        name = getattr(n, "name", None) or getattr(n, "id", None) or getattr(n, "attr", None)
        if isinstance(n, (ast.FunctionDef, ast.Name, ast.Attribute)) and "mirror" in str(name).lower():
            hit = True
        if hit:
            found.append(f"{n.lineno}: {ast.unparse(n) if not isinstance(n, ast.FunctionDef) else 'def ' + n.name}")
    return found


def test_the_mirror_detector_finds_the_ways_y_was_mirrored():
    for code in ("y = -y", "p = [x, -y]", "self.heading = -float(self.state[2])", "v = 0.0 - v", "r = -rate[1]",
                 "Observation(y=-vec[3])", "q = p * [1.0, -1.0]", "b = -pl.bounds[1]", "x = -self._sites[k, 1]",
                 "f = -o.heading", "z = _mirror(y)"):
        assert y_mirrors(code), code
    for code in ("ax, ay = -vx / dt, -vy / dt", "lo = -half - shoulder / 2", "d = -self.noise * n",
                 "w = -1.0 if y > 0 else 1.0", "a = 90.0 - math.degrees(heading)", "s = 1.0 - p"):
        assert not y_mirrors(code), code


MODULES = sorted(p.relative_to(PACKAGE).as_posix() for p in PACKAGE.rglob("*.py") if p.name != "frames.py")
PENDING: dict[str, str] = {}  # modules that may still mirror y by themselves (none)


@pytest.mark.parametrize("module", [pytest.param(m, marks=pytest.mark.xfail(strict=True, reason=PENDING[m]))
                                    if m in PENDING else m for m in MODULES])
def test_no_module_but_frames_mirrors_y(module):
    assert y_mirrors((PACKAGE / module).read_text()) == []
