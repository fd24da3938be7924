import gymnasium
import numpy as np
import pytest

import aif_traffic  # noqa: F401
from aif_traffic.envs.occluded_pedestrian import EGO_FIELDS, PED_SEEN, PED_X, SITE_SEEN


def test_renders_rgb_frames_that_show_the_scene_moving():
    env = gymnasium.make("aif_traffic/OccludedPedestrian-v0", render_mode="rgb_array")
    env.reset(seed=0)
    first = env.render()
    for _ in range(5):
        env.step(np.array([0.0, 0.0]))
    later = env.render()
    assert first.shape == (200, 800, 3) and first.dtype == np.uint8
    assert first.std() > 10  # not a black (or blank) frame
    assert np.any(first != later)
    env.close()


def make(config=None):
    """The env with physical accelerations (m/s²), as the driver's adapter makes it."""
    env = gymnasium.make("aif_traffic/OccludedPedestrian-v0", config={"physical_actions": True, **(config or {})}).unwrapped
    obs, _ = env.reset(seed=0)
    return env, obs


def test_physical_accelerations_and_no_reversing():
    env, obs = make({"ego": {"x": 0.0, "y": 0.0, "speed": 1.0}})
    obs, *_ = env.step(np.array([-2.0, 0.5]))
    assert obs[2] == pytest.approx(0.6)  # vx: 1 - 2 * 0.2
    assert obs[3] == pytest.approx(0.1)  # vy: 0.5 * 0.2
    assert obs[4] == pytest.approx(-2.0) and obs[5] == pytest.approx(0.5)
    for _ in range(3):
        obs, *_ = env.step(np.array([-5.0, 0.0]))
    assert obs[2] == 0.0 and obs[7] >= 0.0  # clamped at a standstill


def test_site_is_observed_by_line_of_sight_in_the_true_world():
    env, obs = make({"ego": {"x": 20.0, "y": 0.0, "speed": 10.0}})
    site = obs[EGO_FIELDS:]
    assert site[SITE_SEEN] == 0.0 and site[PED_SEEN] == 0.0 and site[PED_X] == 0.0  # behind the bus corner: masked
    obs, *_ = env.step(np.array([0.0, 0.0]))  # x = 22
    assert obs[EGO_FIELDS] == 0.0
    for _ in range(3):
        obs, *_ = env.step(np.array([0.0, 0.0]))  # x = 28: past the line of sight at x = 27
    assert obs[EGO_FIELDS + SITE_SEEN] == 1.0 and obs[EGO_FIELDS + PED_SEEN] == 0.0  # seen: nobody there


def test_a_present_pedestrian_steps_out_and_is_seen_leaving_the_bus_shadow():
    env, obs = make({"sites": [[39.0, 2.0, 1.0]], "ego": {"x": 10.0, "y": 0.0, "speed": 5.0}})
    ped = env.pedestrians[0]
    assert not ped.walking
    seen_at = None
    for k in range(20):
        obs, *_ = env.step(np.array([-1.0, 0.0]))
        if seen_at is None and obs[EGO_FIELDS + PED_SEEN] == 1.0:
            seen_at = k
    assert ped.walking and ped.position[1] < 2.0  # walked from the right kerb towards the left
    assert seen_at is not None
    assert obs[EGO_FIELDS + PED_X] == pytest.approx(39.0)


def test_conflict_when_driving_through_a_pedestrian_in_the_path():
    env, obs = make({"sites": [[39.0, 2.0, 1.0]], "ego": {"x": 0.0, "y": 0.0, "speed": 10.0}})
    conflicts = []
    for _ in range(30):
        obs, reward, terminated, truncated, info = env.step(np.array([0.0, 0.0]))
        conflicts.append(info["conflict"])
    assert any(conflicts)


def test_contact_between_two_steps_is_caught_at_the_simulation_frames():
    """At 30 m/s the ego moves 6 m a step: its 5 m body would jump over a 0.6 m pedestrian at
    x = 9.1 between the step ends (body up to 8.5 m, then from 9.5 m); the 15 Hz frame at x = 8
    overlaps it."""
    env, _ = make({"sites": [[9.1, 0.0, 1.0]], "occluders": [[30.0, 2.75, 12.0, 2.5, 0.0]],
                   "pedestrian": {"speed": 1.4, "trigger_distance": 0.0, "clear_margin": 0.5},
                   "ego": {"x": 0.0, "y": 0.0, "speed": 30.0}})
    assert not env.contact and env.contact_speed is None
    *_, info = env.step(np.array([0.0, 0.0]))
    assert not info["contact"] and info["ped_gap"] == pytest.approx(9.1 - 0.3 - 8.5)
    obs, reward, terminated, truncated, info = env.step(np.array([0.0, 0.0]))
    assert info["contact"] and info["contact_speed"] == pytest.approx(30.0)
    # it stops within the next frame (braking from 30 m/s over 1/15 s: 1 m), short of the step end x = 12
    assert terminated and info["speed"] == 0.0 and env.vehicle.position[0] == pytest.approx(9.0)


def test_contact_with_an_occluder_is_latched_with_its_speed():
    env, _ = make({"sites": [], "occluders": [[12.0, 0.0, 2.0, 2.0, 0.0]], "ego": {"x": 0.0, "y": 0.0, "speed": 5.0}})
    infos = [env.step(np.array([0.0, 0.0]))[-1] for _ in range(10)]
    first = next(k for k, i in enumerate(infos) if i["contact"])
    assert all(i["contact"] and i["contact_speed"] == pytest.approx(5.0) for i in infos[first:])
    assert env.vehicle.position[0] + 2.5 == pytest.approx(11.0, abs=0.4)  # stopped at the box's near side


def test_conflict_reach_defaults_to_the_safe_distance_from_the_body():
    env, _ = make()
    assert env.conflict_reach == pytest.approx(2.0 + 2.5)
    env, _ = make({"conflict_reach": 2.0})
    assert env.conflict_reach == 2.0
    # a pedestrian 4 m ahead of a stopped ego's centre, in its path
    for reach, expected in ((None, True), (2.0, False)):
        env, _ = make({"sites": [[4.0, 0.0, 1.0]], "conflict_reach": reach, "ego": {"x": 0.0, "y": 0.0, "speed": 0.0},
                       "occluders": [[30.0, 2.75, 12.0, 2.5, 0.0]]})
        assert env.step(np.array([0.0, 0.0]))[-1]["conflict"] is expected
