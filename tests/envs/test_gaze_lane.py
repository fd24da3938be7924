import gymnasium
import numpy as np
import pytest

import aif_traffic  # noqa: F401
from aif_traffic.envs.gaze_lane import GAZE, MASKED, STEERING_SEEN


def make(config=None, seed=0):
    """The env with physical commands (m/s², rad/s, gaze), as the driver's adapter makes it."""
    env = gymnasium.make("aif_traffic/GazeLane-v0", config={"physical_actions": True, **(config or {})}).unwrapped
    obs, _ = env.reset(seed=seed)
    return env, obs


def test_the_gaze_action_masks_position_heading_and_steering():
    env, obs = make()
    assert obs[GAZE] == 1.0 and obs[STEERING_SEEN] == 1.0 and obs[4] == 10.0
    obs, *_ = env.step(np.array([0.0, 0.0, 0.0]))  # look away
    assert obs[GAZE] == 0.0 and obs[STEERING_SEEN] == 0.0 and np.all(obs[list(MASKED)] == 0.0)
    assert env.reading[0] == 0.0 and env.vehicle.state[0] > 1.0  # masked to 0, no sentinel
    assert obs[4] == pytest.approx(10.0)  # speed is always observed
    obs, *_ = env.step(np.array([0.0, 0.0, 1.0]))  # look back
    assert obs[7] == 1.0 and obs[0] == pytest.approx(4.0, abs=0.01)


def test_steering_noise_drifts_the_car_and_is_seeded():
    def final_y(seed, noise):
        env, _ = make({"steering_noise": noise}, seed)
        for _ in range(20):
            obs, *_ = env.step(np.array([0.0, 0.0, 1.0]))
        return obs[1]

    assert final_y(0, 0.0) == 0.0
    assert final_y(0, 0.001) == final_y(0, 0.001) != final_y(1, 0.001)
    assert abs(final_y(0, 0.05)) > abs(final_y(0, 0.001))


def test_rumble_strips_report_the_side():
    env, obs = make({"ego": {"x": 0.0, "y": 1.0, "speed": 10.0}})  # highway frame: 1 m to the right
    for _ in range(10):
        obs, *_ = env.step(np.array([0.0, 0.05, 0.0]))  # steer right (highway frame), eyes off road
    assert obs[9] == 1.0 and obs[8] == 0.0  # crossed the right edge: felt although not seen


def test_a_lane_section_is_narrower_in_the_env():
    """At 1.2 m right of the centre (highway frame) the ego is inside a 3 m lane and outside its
    2 m section: the rumble strip reports the local edge, and the road is drawn in pieces of the
    local width (the taper in 2 m steps)."""
    config = {"lane_sections": [[20.0, 60.0, 2.0, 10.0]], "ego": {"x": 0.0, "y": 1.2, "speed": 10.0},
              "steering_noise": 0.0}
    env, obs = make(config)
    crossed = []
    for _ in range(20):  # 2 m per step along x, straight
        crossed.append((env.vehicle.state[0], bool(obs[9]), env.half_width()))
        obs, *_ = env.step(np.array([0.0, 0.0, 1.0]))
    for x, right, half in crossed:
        assert half == pytest.approx(1.5 if x < 20.0 else max(1.0, 1.5 - 0.05 * (x - 20.0)))
        assert right == (1.2 > half)
    assert not crossed[0][1] and crossed[-1][1]  # inside the wide lane, outside the narrowed one
    widths = {round(lane.width, 6) for lane in env.road.network.lanes_list()}
    assert {3.0, 2.0} <= widths and len(widths) > 3 and not any(w < 2.0 or w > 3.0 for w in widths)


def test_a_lane_of_one_width_keeps_its_single_lane():
    env, _ = make()
    assert [lane.width for lane in env.road.network.lanes_list()] == [3.0]
    assert list(env.road.network.graph) == ["a"]
