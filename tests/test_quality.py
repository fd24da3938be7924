"""Quality held fixed by the speed work (issue 7).

The behaviour tests (tests/test_scenario1_behaviour.py, tests/test_scenario2_behaviour.py) run sims
1a-1d and 2a at the defaults with the issues' thresholds.  This file checks that the fast paths
decide exactly as their references: the numba kernels against the pure-numpy code
(``planner.compiled = false``) and the float32 time-sharing rollouts against float64.
"""

import dataclasses

import numpy as np
import pytest

from aif_traffic.adapters import make_world
from aif_traffic.agent import ActiveInferenceAgent
from aif_traffic.compiled import available
from aif_traffic.models import agent_config, make_agent, make_model
from aif_traffic.runner import run_episode
from aif_traffic.scenario import load_scenario

KINEMATICS = ("x", "y", "speed", "vx", "vy", "ax", "ay")


@pytest.mark.skipif(not available(), reason="numba is not installed")
@pytest.mark.parametrize("sim", ["1a", "1b", "1c", "1d"])
def test_compiled_planner_drives_exactly_like_the_numpy_reference(runs, scenarios_dir, sim):
    fast = runs(f"occlusion_{sim}.toml", 0)
    reference = runs(f"occlusion_{sim}.toml", 0, ("planner.compiled=false",))
    assert fast.scenario.planner.compiled and not reference.scenario.planner.compiled
    for column in KINEMATICS + ("p_pedestrian", "efe"):
        np.testing.assert_allclose(fast.column(column), reference.column(column), rtol=0, atol=1e-9, err_msg=column)


def test_float32_time_sharing_rollouts_decide_like_float64(scenarios_dir):
    """12 s of sim 2a with time sharing: the same gaze and steering decisions in both precisions."""
    scenario = load_scenario(scenarios_dir / "timesharing_vts.toml", ["duration=12.0"])
    trajectories = []
    for dtype in (np.float32, np.float64):
        agent = make_agent(scenario, seed=0)
        agent.model.dtype = dtype
        trajectories.append(run_episode(make_world(scenario), agent))
    single, double = trajectories
    assert np.any(single.column("gaze") == 0.0)  # it does look away
    np.testing.assert_array_equal(single.column("gaze"), double.column("gaze"))
    np.testing.assert_allclose(single.column("y"), double.column("y"), atol=1e-9)
    np.testing.assert_allclose(single.column("steering_rate"), double.column("steering_rate"), atol=1e-9)


def test_numpy_reference_agent_is_the_same_class_of_agent(scenarios_dir):
    """planner.compiled = false reaches both switches: the model's rollout and the KDE."""
    scenario = load_scenario(scenarios_dir / "occlusion_1c.toml", ["planner.compiled=false"])
    agent = ActiveInferenceAgent(make_model(scenario), agent_config(scenario))
    assert not agent.model.compiled and not agent.config.epistemic.compiled
    default = load_scenario(scenarios_dir / "occlusion_1c.toml")
    assert dataclasses.replace(default.planner, compiled=False) == scenario.planner
