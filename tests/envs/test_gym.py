"""The registered ids follow gymnasium's conventions: scenario files in, a TimeLimit from the
duration, float32 bounded observations with masks, [-1, 1] actions, a normalised variant with a
discrete gaze, and the checker silent."""

import dataclasses
import math
import warnings

import gymnasium
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import aif_traffic  # noqa: F401  (registers the ids)
from aif_traffic.adapters import make_world
from aif_traffic.adapters.highway import occlusion_env_config, occlusion_observation, timesharing_observation
from aif_traffic.envs import ENV_IDS
from aif_traffic.envs.gaze_lane import GAZE, MASKED
from aif_traffic.envs.occluded_pedestrian import EGO_FIELDS, PED_SEEN, PED_X, PED_Y
from aif_traffic.scenario import ScenarioError, load_scenario
from tests.conftest import SCENARIOS

OCCLUDED, GAZE_LANE = "aif_traffic/OccludedPedestrian-v0", "aif_traffic/GazeLane-v0"
OCCLUDED_N, GAZE_LANE_N = "aif_traffic/OccludedPedestrianNormalized-v0", "aif_traffic/GazeLaneNormalized-v0"


def test_both_envs_and_their_normalised_variants_are_registered():
    assert set(ENV_IDS) == {OCCLUDED, GAZE_LANE, OCCLUDED_N, GAZE_LANE_N}


@pytest.mark.parametrize("env_id", sorted(ENV_IDS))
def test_the_env_checker_passes_without_a_warning(env_id):
    env = gymnasium.make(env_id, render_mode="rgb_array")
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # any warning of the checker (or of the env) fails the test
        check_env(env.unwrapped, skip_render_check=False)
    env.close()


@pytest.mark.parametrize("env_id,scenario,steps", [(OCCLUDED, "occlusion_1c", 50), (OCCLUDED_N, "occlusion_1a", 50),
                                                   (GAZE_LANE, "timesharing_vts", 150),
                                                   (GAZE_LANE_N, "timesharing_narrow", 150)])
def test_a_scenario_by_name_builds_its_world_and_its_time_limit(env_id, scenario, steps):
    env = gymnasium.make(env_id, scenario=scenario)
    s = load_scenario(scenario)
    assert env.spec.max_episode_steps == steps == s.steps
    config = env.unwrapped.config
    assert config["duration"] == s.duration and config["lane_width"] == s.world.lane_width
    assert config["physical_actions"] is False
    if s.model == "occlusion":
        assert config["occluders"] == occlusion_env_config(s)["occluders"] and config["sites"] == occlusion_env_config(s)["sites"]


def test_a_scenario_by_path_and_the_time_limit_truncates_at_its_duration(tmp_path):
    path = tmp_path / "short.toml"
    path.write_text((SCENARIOS / "occlusion_1c.toml").read_text().replace("duration = 10.0", "duration = 1.0"))
    env = gymnasium.make(OCCLUDED, scenario=str(path))
    assert env.spec.max_episode_steps == 5
    assert gymnasium.make(OCCLUDED, scenario=load_scenario(path)).spec.max_episode_steps == 5  # a loaded Scenario too
    env.reset(seed=0)
    ends = [env.step(np.zeros(2, dtype=np.float32))[3] for _ in range(5)]
    assert ends == [False] * 4 + [True]


def test_the_default_episode_is_occlusion_1cs():
    default, file = gymnasium.make(OCCLUDED), gymnasium.make(OCCLUDED, scenario="occlusion_1c")
    assert default.spec.max_episode_steps == file.spec.max_episode_steps == 50
    assert default.unwrapped.config["duration"] == 10.0
    for key in ("lane_width", "speed_limit", "occluders", "sites", "ego", "pedestrian"):
        assert default.unwrapped.config[key] == file.unwrapped.config[key], key


@pytest.mark.parametrize("scenario,match", [("no_such_scenario", "no_such_scenario: expected an existing scenario"),
                                            ("timesharing_vts", "model: expected 'occlusion'")])
def test_a_bad_scenario_is_one_line_naming_it(scenario, match):
    with pytest.raises(ScenarioError, match=match) as err:
        gymnasium.make(OCCLUDED, scenario=scenario)
    assert "\n" not in str(err.value)


def test_a_bad_scenario_file_is_one_line_naming_the_key(tmp_path):
    path = tmp_path / "bad.toml"
    path.write_text((SCENARIOS / "timesharing_vts.toml").read_text().replace("duration = 30.0", "duration = -3.0"))
    with pytest.raises(ScenarioError, match=r"bad.toml: duration: expected") as err:
        gymnasium.make(GAZE_LANE, scenario=path)
    assert "\n" not in str(err.value)


@pytest.mark.parametrize("env_id,scenario,seed", [(OCCLUDED, "occlusion_pedestrian", 0), (OCCLUDED_N, "occlusion_1c", 3),
                                                  (GAZE_LANE, "timesharing_glance", 0), (GAZE_LANE_N, "timesharing_vts", 2)])
def test_the_first_observation_is_the_runners(env_id, scenario, seed):
    """gymnasium.make(id, scenario=...) starts where the runner's world does on that scenario and
    seed: the same reading, and through the adapter's converter the same road-frame record (to
    float32's precision, masks exactly)."""
    s = load_scenario(scenario)
    world = make_world(s)
    runner_obs = world.reset(seed)
    reading = world.env.unwrapped.reading
    env = gymnasium.make(env_id, scenario=scenario)
    vec, _ = env.reset(seed=seed)
    np.testing.assert_array_equal(env.unwrapped.reading, reading)
    np.testing.assert_array_equal(vec, reading.astype(np.float32))
    convert = occlusion_observation if s.model == "occlusion" else timesharing_observation
    ours = convert(vec, s, 0.0)
    for field in dataclasses.fields(runner_obs):
        a, b = getattr(ours, field.name), getattr(runner_obs, field.name)
        if isinstance(b, np.ndarray):
            np.testing.assert_allclose(np.asarray(a, dtype=float), np.asarray(b, dtype=float), rtol=1e-6, atol=1e-6)
        elif isinstance(b, float):
            assert (math.isnan(a) and math.isnan(b)) or a == pytest.approx(b, rel=1e-6, abs=1e-6), field.name
        else:
            assert a == b, field.name
    world.close()


def test_observations_are_float32_in_their_bounds_with_a_mask_not_a_sentinel():
    env = gymnasium.make(OCCLUDED, scenario="occlusion_pedestrian")
    space = env.observation_space
    obs, _ = env.reset(seed=0)
    assert obs.dtype == np.float32 and space.dtype == np.float32 and np.all(np.isfinite(space.low))
    site = obs[EGO_FIELDS:]
    assert site[PED_SEEN] == 0.0 and site[PED_X] == 0.0 and site[PED_Y] == 0.0  # behind the van: masked, no -1000
    seen = []
    for _ in range(50):
        obs, _, terminated, truncated, _ = env.step(np.array([-0.2, 0.0], dtype=np.float32))
        assert obs in space and np.all(obs > -999.0)
        seen.append(obs[EGO_FIELDS + PED_SEEN])
        if terminated or truncated:
            break
    assert 1.0 in seen  # the pedestrian steps out and is seen: its position unmasked
    gaze = gymnasium.make(GAZE_LANE_N)
    gaze.reset(seed=0)
    obs, *_ = gaze.step({"motion": np.zeros(2, dtype=np.float32), "gaze": 0})
    assert obs[GAZE] == 0.0 and np.all(obs[list(MASKED)] == 0.0) and obs in gaze.observation_space


def test_actions_in_minus_one_one_scale_onto_the_physical_range_with_zero_as_no_command():
    env = gymnasium.make(GAZE_LANE, scenario="timesharing_vts")  # acceleration in [-6, 3] m/s², steering rate ±0.1 rad/s
    base = env.unwrapped
    env.reset(seed=0)
    assert env.action_space == gymnasium.spaces.Box(-1.0, 1.0, (3,), dtype=np.float32)  # symmetric, gaze included
    np.testing.assert_allclose(base.physical_action([-1.0, 1.0, 1.0]), [-6.0, 0.1, 1.0])
    np.testing.assert_allclose(base.physical_action([0.5, -0.5, -0.1]), [1.5, -0.05, 0.0])  # gaze off below 0
    assert list(base.physical_action([0.0, 0.0, 0.0])) == [0.0, 0.0, 1.0]
    np.testing.assert_allclose(base.physical_action([4.0, -9.0, -1.0]), [3.0, -0.1, 0.0])  # clipped
    obs, *_ = env.step(np.array([0.0, 0.0, -0.5], np.float32))
    assert obs[GAZE] == 0.0
    physical = gymnasium.make(GAZE_LANE, scenario="timesharing_vts", config={"physical_actions": True})
    np.testing.assert_array_equal(physical.action_space.low, [-6.0, -0.1, 0.0])


def test_the_normalised_variant_takes_a_discrete_gaze():
    env = gymnasium.make(GAZE_LANE_N, scenario="timesharing_vts")
    assert isinstance(env.action_space, gymnasium.spaces.Dict)
    assert env.action_space["gaze"] == gymnasium.spaces.Discrete(2)
    assert env.action_space["motion"] == gymnasium.spaces.Box(-1.0, 1.0, (2,), np.float32)
    env.reset(seed=0)
    obs, *_ = env.step({"motion": np.array([1.0, 0.0], np.float32), "gaze": 1})
    assert obs[GAZE] == 1.0 and env.unwrapped.vehicle.command[0] == 3.0 and env.unwrapped.vehicle.command[1] == 0.0
    obs, *_ = env.step({"motion": np.zeros(2, np.float32), "gaze": np.int64(0)})
    assert obs[GAZE] == 0.0
    for bad in ([0.0, 0.0, 1.0], {"motion": [0.0, 0.0], "gaze": 0.5}, {"motion": [0.0], "gaze": 1}):
        with pytest.raises(ValueError, match="action must"):
            env.step(bad)
    with pytest.raises(ValueError, match="actions in \\[-1, 1\\]"):
        gymnasium.make(OCCLUDED_N, config={"physical_actions": True})


def test_scale_command_keeps_zero_as_no_command_and_maps_the_ends():
    from aif_traffic.envs.common import scale_command

    low, high = np.array([-6.0, -0.1, 1.0]), np.array([3.0, 0.1, 3.0])
    np.testing.assert_allclose(scale_command([-1.0, -1.0, -1.0], low, high), [-6.0, -0.1, 1.0])
    np.testing.assert_allclose(scale_command([1.0, 1.0, 1.0], low, high), [3.0, 0.1, 3.0])
    np.testing.assert_allclose(scale_command([0.0, 0.0, 0.0], low, high), [0.0, 0.0, 2.0])  # a range without 0: linear
    np.testing.assert_allclose(scale_command([-0.5, 0.25, 0.5], low, high), [-3.0, 0.025, 2.5])
