"""The entry points of our registered gymnasium ids: a scenario file → our env, with gymnasium's
``TimeLimit`` set from its duration.

``gymnasium.make("aif_traffic/OccludedPedestrian-v0", scenario="occlusion_1c")`` (a shipped
scenario's name, a path to a ``.toml`` or a loaded :class:`~aif_traffic.scenario.Scenario`) builds
the env of that file — its world, layout and duration, converted to highway-env's frame by the
highway adapter (:func:`~aif_traffic.adapters.highway.occlusion_env_config`,
:func:`~aif_traffic.adapters.highway.timesharing_env_config`) — with the actions in [-1, 1]
unless ``config`` sets ``physical_actions``; ``config`` entries override the scenario's.  Without
a scenario the env's defaults are used (OccludedPedestrian-v0's: occlusion_1c's street and 10 s;
GazeLane-v0's: a 3 m lane for 30 s).

The env comes wrapped in ``TimeLimit(duration × policy_frequency steps)``, so that
``env.spec.max_episode_steps`` is the episode's length (50 for occlusion_1c, 150 for
timesharing_vts); the registry's spec leaves it None because it depends on the scenario.  (A
config changed at ``reset(options={"config": ...})`` leaves the TimeLimit as it was; the env still
truncates itself at its new ``duration``.)  A bad scenario raises its one-line
:class:`~aif_traffic.scenario.ScenarioError`.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import gymnasium
from gymnasium.wrappers import TimeLimit

from aif_traffic.adapters.highway import occlusion_env_config, timesharing_env_config
from aif_traffic.envs.gaze_lane import GazeLaneEnv, GazeLaneNormalizedEnv
from aif_traffic.envs.occluded_pedestrian import OccludedPedestrianEnv
from aif_traffic.scenario import Scenario, ScenarioError, load_scenario


def scenario_config(scenario: str | Path | Scenario, model: str, env_id: str) -> dict:
    """The env config of a scenario of kind ``model`` (loaded by name or path when not a Scenario);
    a scenario of another kind is a :class:`ScenarioError` naming its ``model``."""
    s = scenario if isinstance(scenario, Scenario) else load_scenario(scenario)
    if s.model != model:
        raise ScenarioError(s.source, "model", f"{model!r} ({env_id} builds {model} scenarios)", s.model)
    config = occlusion_env_config(s) if model == "occlusion" else timesharing_env_config(s)
    config["physical_actions"] = False  # gymnasium's convention; config={"physical_actions": True} for m/s²
    return config


def _make(env_class, model: str, env_id: str, scenario, config: dict | None, render_mode: str | None,
          normalized: bool) -> gymnasium.Env:
    merged: dict[str, Any] = {} if scenario is None else scenario_config(scenario, model, env_id)
    merged.update(config or {})
    if normalized and merged.get("physical_actions"):
        raise ValueError(f"{env_id} takes actions in [-1, 1]; for physical commands use "
                         f"{env_id.replace('Normalized', '')} with config physical_actions = True")
    env = env_class(config=merged, render_mode=render_mode)
    return TimeLimit(env, max_episode_steps=env.episode_steps())


def occluded_pedestrian(scenario=None, config: dict | None = None, render_mode: str | None = None) -> gymnasium.Env:
    """``aif_traffic/OccludedPedestrian-v0``: Box [-1, 1]² actions (or physical with ``physical_actions``)."""
    return _make(OccludedPedestrianEnv, "occlusion", "aif_traffic/OccludedPedestrian-v0", scenario, config,
                 render_mode, normalized=False)


def occluded_pedestrian_normalized(scenario=None, config: dict | None = None,
                                   render_mode: str | None = None) -> gymnasium.Env:
    """``aif_traffic/OccludedPedestrianNormalized-v0``: actions always in [-1, 1]² (no gaze to discretise)."""
    return _make(OccludedPedestrianEnv, "occlusion", "aif_traffic/OccludedPedestrianNormalized-v0", scenario,
                 config, render_mode, normalized=True)


def gaze_lane(scenario=None, config: dict | None = None, render_mode: str | None = None) -> gymnasium.Env:
    """``aif_traffic/GazeLane-v0``: Box [-1, 1]² × [0, 1] actions (or physical with ``physical_actions``)."""
    return _make(GazeLaneEnv, "timesharing", "aif_traffic/GazeLane-v0", scenario, config, render_mode,
                 normalized=False)


def gaze_lane_normalized(scenario=None, config: dict | None = None, render_mode: str | None = None) -> gymnasium.Env:
    """``aif_traffic/GazeLaneNormalized-v0``: Dict actions, motion in [-1, 1]² and a Discrete(2) gaze."""
    return _make(GazeLaneNormalizedEnv, "timesharing", "aif_traffic/GazeLaneNormalized-v0", scenario, config,
                 render_mode, normalized=True)
