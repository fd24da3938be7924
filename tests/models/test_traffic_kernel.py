"""The traffic model's compiled twins against their numpy references, and the user paths a
decision works out once (issue 14: SUMO decision latency)."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from aif_traffic.compiled import available
from aif_traffic.kinematics import CRAB
from aif_traffic.models import make_agent
from aif_traffic.models.traffic import (CLEARANCE, EGO_COLUMNS, HIDDEN, LATERAL_MARGIN, SLOT_COLUMNS, SLOTS, ULEN,
                                        UWID, UX, UY, VALID, TrafficModel)
from aif_traffic.records import Observation, RoadUser
from aif_traffic.route import Approach, FramePose, RouteFrame
from aif_traffic.scenario import EGO_LENGTH, scenario_from_dict

pytestmark = pytest.mark.skipif(not available(), reason="numba is not installed")

SCENARIO = scenario_from_dict({"name": "kernel", "model": "traffic", "duration": 4.0})


def random_scene(rng, pe: int, pu: int, straight: bool, m: int = 48, s: int = 9, h: int = 20):
    """Ego paths (M, Pe, H) and users (Pu, S, H) scattered round them, some slots empty."""
    ego = [rng.normal(0, 8, (m, pe, h)), rng.normal(0, 2, (m, pe, h)),
           np.zeros((m, pe, h)) if straight else rng.normal(0, 0.5, (m, pe, h)),
           rng.normal(8, 2, (m, pe, h)), rng.normal(0, 1, (m, pe, h))]
    ux, uy, uh = rng.normal(0, 10, (pu, s, h)), rng.normal(0, 3, (pu, s, h)), rng.normal(0, 1.5, (pu, s, h))
    uvx, uvy = rng.normal(3, 4, (pu, s, h)), rng.normal(0, 3, (pu, s, h))
    slots = np.zeros((pu, s, SLOT_COLUMNS))
    slots[..., ULEN], slots[..., UWID] = rng.uniform(0.5, 12, (pu, s)), rng.uniform(0.5, 2.5, (pu, s))
    return ego, (ux, uy, uvx, uvy, uh), slots, rng.random((pu, s)) > 0.2


@pytest.mark.parametrize("exact, rear", [(False, True), (True, True), (True, False)],
                         ids=["projected", "exact", "exact-no-rear-clearance"])
@pytest.mark.parametrize("straight", [True, False], ids=["straight", "turning"])
@pytest.mark.parametrize("pe, pu", [(1, 1), (1, 4), (4, 1), (4, 4)])
def test_compiled_pair_terms_match_the_numpy_reference(straight, pe, pu, exact, rear):
    ego, users, slots, valid = random_scene(np.random.default_rng(7 * pe + pu), pe, pu, straight)
    reference = TrafficModel._pair_terms(ego, *users, slots, valid, exact, rear)
    compiled = TrafficModel._pair_terms_compiled(ego, *users, slots, valid, exact, rear)
    if not rear:  # the followers' clearance left out somewhere
        assert (reference[2] < TrafficModel._pair_terms(ego, *users, slots, valid, exact, True)[2]).any()
    assert reference[0].any() and not reference[0].all()  # some steps overlap, not all
    assert np.isfinite(reference[3]).any() and np.isinf(reference[3]).any()  # some with a leader, some without
    for a, b in zip(reference, compiled):
        assert a.shape == b.shape == (48, max(pe, pu), 20)
        np.testing.assert_allclose(b, a, rtol=1e-12, atol=1e-12)
    np.testing.assert_array_equal(compiled[0], reference[0])


def test_the_compiled_pair_terms_keep_a_far_leader_and_drop_what_is_out_of_reach():
    """The compiled loop skips pairs too far apart for any term -- but not a leader far ahead in
    the ego's lane, whose body gap sets the time headway."""
    h = np.full((1, 1, 1), 0.3)  # a turning frame: the trigonometric path, where pairs are skipped
    ego = [np.zeros((1, 1, 1)), np.zeros((1, 1, 1)), h, np.full((1, 1, 1), 10.0 * np.cos(0.3)),
           np.full((1, 1, 1), 10.0 * np.sin(0.3))]
    ahead, aside = 60.0, 25.0  # a car 60 m ahead along the ego's heading; one 25 m to its left, far behind
    ux = np.array([[[ahead * np.cos(0.3)], [-40.0 * np.cos(0.3) - aside * np.sin(0.3)]]])
    uy = np.array([[[ahead * np.sin(0.3)], [-40.0 * np.sin(0.3) + aside * np.cos(0.3)]]])
    uvx, uvy, uh = np.full((1, 2, 1), 8.0 * np.cos(0.3)), np.full((1, 2, 1), 8.0 * np.sin(0.3)), np.full((1, 2, 1), 0.3)
    slots = np.zeros((1, 2, SLOT_COLUMNS))
    slots[..., ULEN], slots[..., UWID] = 4.5, 1.8
    valid = np.ones((1, 2), bool)
    for terms in (TrafficModel._pair_terms, TrafficModel._pair_terms_compiled):
        hit, rel, depth, gap = terms(ego, ux, uy, uvx, uvy, uh, slots, valid)
        assert not hit.any() and rel.max() == 0.0 and depth.max() == 0.0
        assert gap[0, 0, 0] == pytest.approx(ahead - (4.5 + EGO_LENGTH) / 2.0)
    assert CLEARANCE[1] > LATERAL_MARGIN  # (what the skipping relies on)


def test_the_compiled_sideways_path_on_sumo_matches_the_numpy_reference():
    model = TrafficModel(SCENARIO)
    model.crab = CRAB
    rng = np.random.default_rng(3)
    ego = np.zeros(model.state_dim)
    ego[[0, 1, 3, 4]] = 5.0, 2.0, 0.4, 0.6  # x, vx, y, vy: moving sideways faster than the crab allows at rest
    plans = np.stack([rng.normal(-1.0, 2.0, (64, 20)), rng.normal(0.0, 1.5, (64, 20))], axis=-1)
    compiled = model.ego_paths(ego, plans)
    model.compiled = False
    reference = model.ego_paths(ego, plans)
    for a, b in zip(reference, compiled):
        np.testing.assert_array_equal(a, b)
    vx, vy = reference[1], reference[4]
    assert np.all(np.abs(vy) <= CRAB * vx + 1e-12) and (vx == 0.0).any()  # held within the crab, none standing


# -- the user paths a decision works out once -------------------------------------------------
ARC = RouteFrame.from_points(np.stack([60.0 * np.sin(np.linspace(0.0, 1.2, 60)),
                                       60.0 * (1.0 - np.cos(np.linspace(0.0, 1.2, 60)))], axis=-1))


def cross_street(s: float = 40.0, length: float = 80.0) -> Approach:
    """A lane coming north to the route at its point s, traced south from 2 m short of it."""
    x, y, _ = ARC.to_world(s, 0.0)
    d = np.arange(0.0, length + 1e-9, 2.0)
    return Approach(points=np.stack([np.full(d.size, float(x)), float(y) - 2.0 - d], axis=-1), distance=d,
                    heading=np.full(d.size, np.pi / 2), curvature=np.zeros(d.size), speed_limit=10.0)


def observe(users, s: float = 10.0, speed: float = 8.0, blind: bool = False) -> Observation:
    """The ego at s on the arc; ``blind``: a cross street whose first 4 m only are in sight."""
    x, y, heading = ARC.to_world(s, 0.0)
    street = cross_street()
    return Observation(t=0.0, x=float(x), y=float(y), heading=float(heading), speed=speed, vx=speed, vy=0.0, ax=0.0,
                       ay=0.0, road_users=tuple(users), lanes=np.array([[0.0, 1.0], [3.5, 1.0]]), lane_width=3.5,
                       speed_limit=13.9, route=ARC, frame_pose=FramePose(s=s, vs=speed, as_=0.0, r=0.0, vr=0.0, ar=0.0),
                       **({"conflict_zones": np.array([[37.0, 43.0]]), "approaches": (street,),
                           "approach_visible": (street.distance < 4.0,)} if blind else {}))


def car(i: int, s: float, r: float, speed: float, ax: float = 0.0) -> RoadUser:
    x, y, heading = ARC.to_world(s, r)
    return RoadUser(id=i, kind="car", x=float(x), y=float(y), heading=float(heading), vx=speed * float(np.cos(heading)),
                    vy=speed * float(np.sin(heading)), ax=ax, length=4.5, width=1.8, curvature=1.0 / 60.0)


SCENE = (car(1, 30.0, 0.0, 5.0, -1.0), car(2, 14.0, 3.5, 9.0), car(3, 0.0, 0.0, 10.0))


def conditioned(model: TrafficModel, obs: Observation) -> np.ndarray:
    particles = model.initial_particles(32, np.random.default_rng(0))
    return model.condition(particles, obs)


def test_a_rollout_with_the_paths_of_this_decision_equals_one_worked_out_afresh():
    plans = np.random.default_rng(5).normal(0.0, 1.5, (40, 20, 2))
    model = TrafficModel(SCENARIO)
    first = conditioned(model, observe(SCENE))
    once = model.rollout(first, plans, None).log_preference
    again = model.rollout(first, plans, None).log_preference  # the same particles: the kept paths
    np.testing.assert_array_equal(once, again)
    moved = first.copy()  # other particles in the same decision: worked out anew
    slots = moved[:, EGO_COLUMNS:HIDDEN].reshape(-1, SLOTS, SLOT_COLUMNS)
    assert (slots[..., VALID] > 0).sum() == 3 * moved.shape[0]
    slots[:, :, UX] += 3.0 * (slots[:, :, VALID] > 0)
    fresh = TrafficModel(SCENARIO)
    fresh_moved = conditioned(fresh, observe(SCENE))
    fresh_moved[:, EGO_COLUMNS:HIDDEN] = moved[:, EGO_COLUMNS:HIDDEN]
    expected = fresh.rollout(fresh_moved, plans, None).log_preference
    np.testing.assert_array_equal(model.rollout(moved, plans, None).log_preference, expected)
    assert not np.array_equal(expected, once)


def test_the_next_observation_works_the_user_paths_out_anew():
    """The same particles after another observation may mean other paths: here the lanes move
    so that a pedestrian site is on the other side of the ego's lane, and the pedestrian who
    steps out walks the other way."""
    scenario = scenario_from_dict({"name": "site", "model": "traffic", "duration": 4.0,
                                   "world": {"env": "aif_traffic/OccludedPedestrian-v0",
                                             "pedestrian_sites": [{"x": 30.0, "y": 2.0}]},
                                   "belief": {"p_pedestrian": 0.5, "p_crossing": 1.0}})
    plans = np.random.default_rng(5).normal(0.0, 1.5, (40, 20, 2))
    model = TrafficModel(scenario)
    particles = conditioned(model, observe(SCENE))
    before = model.rollout(particles, plans, None).log_preference
    later = dataclasses.replace(observe(SCENE), lanes=np.array([[3.5, 1.0]]))  # the ego now nearest to r = 3.5
    model.condition(particles, later)
    other = TrafficModel(scenario)
    conditioned(other, later)
    after = model.rollout(particles, plans, None).log_preference
    np.testing.assert_array_equal(after, other.rollout(particles, plans, None).log_preference)
    assert not np.array_equal(after, before)


@pytest.mark.parametrize("p_hidden", [0.0, 0.3], ids=["open-loop", "contingent"])
def test_the_compiled_driver_decides_as_the_numpy_driver_on_a_curved_sumo_route(p_hidden):
    """A whole decision on a curved route with a car braking ahead, one beside and one behind
    (and a hidden car on a cross street held by some particles), with SUMO's car kinematics:
    the same action and free energy either way."""
    decided = []
    for compiled in (True, False):
        scenario = dataclasses.replace(SCENARIO, planner=dataclasses.replace(SCENARIO.planner, compiled=compiled),
                                       belief=dataclasses.replace(SCENARIO.belief, p_hidden_vehicle=p_hidden))
        agent = make_agent(scenario, 0)
        agent.model.crab = CRAB
        obs = observe(SCENE, blind=p_hidden > 0.0)
        agent.reset(obs)
        action, diag = agent.act(obs)
        branches = agent.model.hypotheses(agent.belief.particles).shape[1]
        decided.append((action.acceleration, action.lateral_acceleration, diag.efe))
    assert branches == (1 if p_hidden > 0.0 else 0)  # contingent on the hidden car, or open loop
    assert decided[0] == decided[1]
    if p_hidden == 0.0:
        assert decided[0][0] < 0.0  # it slows behind the braking car


@pytest.mark.parametrize("kinematics", ["car", "point"])
def test_compiled_phantom_paths_match_the_numpy_reference(kinematics):
    """The contingency rollout over a hidden car on a cross street, on a curved route with walls
    and seen bodies in the way: the compiled loop gives the numpy one's paths, observations and
    groups exactly."""
    scenario = dataclasses.replace(SCENARIO, belief=dataclasses.replace(SCENARIO.belief, p_hidden_vehicle=0.3))
    agent = make_agent(scenario, 0)
    model = agent.model
    model.crab = CRAB if kinematics == "car" else None
    obs = observe(SCENE, blind=True)
    agent.reset(obs)
    particles, _ = agent.planning_particles()
    assert model.hypotheses(particles).shape[1] == 1
    street = cross_street()
    corner = street.points[3]  # a wall across the street's lane 6 m upstream of the route, and one far away
    model.walls = np.array([[corner[0] - 3.0, corner[1], corner[0] + 3.0, corner[1]], [500.0, 500.0, 510.0, 500.0]])
    peds, _, _, _, sight = model.user_paths(particles, 20, True)
    assert peds is None and sight is not None
    tree = np.random.default_rng(2).normal(0.0, 2.0, (40, 2, 20, 2))
    branch_of = np.minimum(np.arange(particles.shape[0]), 1)
    compiled = model.branched_paths(particles, tree, branch_of, None, sight)
    model.compiled = False
    reference = model.branched_paths(particles, tree, branch_of, None, sight)
    for a, b in zip(reference, compiled):
        assert a.shape == b.shape
        np.testing.assert_array_equal(b, a)
    seen = reference[6][..., 0]
    assert seen.any() and not seen.all()  # the hidden car comes into sight on some paths, not on others
    assert (reference[7][:, :, -1] != 0).any()  # and the groups split


def test_exact_bodies_drop_the_overlap_and_the_leader_that_only_the_projection_sees():
    """SUMO's example grid (route B seed 0, a tight right turn at a green light): mid-turn, the
    ego's body 21 degrees off an oncoming car passing in the other half of the road, and at the
    turn's end a car standing at its red in the opposite lane beside the ego's exit.  Projected on
    the ego's axes alone, the first overlaps the ego and the second leads it 1 m ahead in its lane
    (the ego waited 98 s there); on the user's axes too (``exact``, SUMO's model) neither does --
    the true bodies are 0.9 m and 1.3 m apart -- in numpy and compiled alike."""
    def scene(ex, ey, eh, ux, uy, uh, speed):
        ego = [np.full((1, 1, 1), v) for v in (ex, ey, np.radians(eh), 5.0 * np.cos(np.radians(eh)),
                                               5.0 * np.sin(np.radians(eh)))]
        users = [np.full((1, 1, 1), v) for v in (ux, uy, speed * np.cos(np.radians(uh)), speed * np.sin(np.radians(uh)),
                                                  np.radians(uh))]
        slots = np.zeros((1, 1, SLOT_COLUMNS))
        slots[..., ULEN], slots[..., UWID] = 5.0, 1.8
        return ego, users, slots, np.ones((1, 1), bool)

    passing = scene(328.01, 254.66, -111.0, 331.60, 258.21, 90.0, 7.0)
    standing = scene(324.8, 251.9, -166.0, 319.3, 248.4, 0.0, 0.0)
    for terms in (TrafficModel._pair_terms, TrafficModel._pair_terms_compiled):
        assert terms(*passing[:1], *passing[1], *passing[2:], False)[0].all()
        assert not terms(*passing[:1], *passing[1], *passing[2:], True)[0].any()
        assert np.isfinite(terms(*standing[:1], *standing[1], *standing[2:], False)[3]).all()
        assert np.isinf(terms(*standing[:1], *standing[1], *standing[2:], True)[3]).all()
