"""highway-env backend: our gymnasium envs stepped at 5 Hz, frames converted to the road frame.

highway-env draws +y to the driver's right; the road frame has +y to the left (ISO 8855).  The
adapter mirrors y (and headings) both ways: scenario → env config, env observation → record,
action record → env action.  Accelerations go to the vehicle as physical values (m/s²).
"""

from __future__ import annotations

import importlib.metadata

import gymnasium
import numpy as np

from aif_traffic.envs import register_envs
from aif_traffic.envs.occluded_pedestrian import EGO_FIELDS, NULL, SITE_FIELDS
from aif_traffic.records import Action, Observation
from aif_traffic.scenario import DT, EGO_LENGTH, EGO_WIDTH, Scenario

ENV_ID = {"occlusion": "aif_traffic/OccludedPedestrian-v0"}


def occlusion_env_config(scenario: Scenario) -> dict:
    """The OccludedPedestrian-v0 config of a scenario (road frame → highway-env frame)."""
    w = scenario.world
    far = max([o.x + o.length for o in w.occluders] + [s.x for s in w.pedestrian_sites] + [0.0])
    return {
        "simulation_frequency": 15,
        "policy_frequency": 5,
        "duration": scenario.duration,
        "lane_width": w.lane_width,
        "speed_limit": w.speed_limit,
        "road_length": max(200.0, scenario.ego.x + far + w.speed_limit * scenario.duration),
        "ego": {"x": scenario.ego.x, "y": -scenario.ego.y, "speed": scenario.ego.speed,
                "length": EGO_LENGTH, "width": EGO_WIDTH},
        "occluders": [[o.x, -o.y, o.length, o.width, -o.heading] for o in w.occluders],
        "sites": [[s.x, -s.y, float(s.present)] for s in w.pedestrian_sites],
        "pedestrian": {"speed": w.pedestrian.speed, "trigger_distance": w.pedestrian.trigger_distance,
                       "clear_margin": w.pedestrian.clear_margin},
        "safe_distance": scenario.preferences.safe_distance,
    }


def _mirror(value: float) -> float:
    """-value without producing a negative zero (so a straight drive prints y = 0, not -0)."""
    return 0.0 - float(value)


def observation_from_vector(vec: np.ndarray, n_sites: int, t: float) -> Observation:
    """An OccludedPedestrian-v0 observation vector as a road-frame record."""
    x, y, vx, vy, ax, ay, heading, speed, conflict, lane_exit = vec[:EGO_FIELDS]
    sites = vec[EGO_FIELDS:].reshape(n_sites, SITE_FIELDS)
    position = np.where(sites[:, 2:4] == NULL, np.nan, sites[:, 2:4] * [1.0, -1.0])
    return Observation(
        t=t, x=float(x), y=_mirror(y), heading=_mirror(heading), speed=float(speed), vx=float(vx), vy=_mirror(vy),
        ax=float(ax), ay=_mirror(ay), ped_observed=sites[:, 0] > 0.5, ped_present=sites[:, 1] > 0.5,
        ped_position=position, conflict=bool(conflict > 0.5), lane_exit=bool(lane_exit > 0.5),
    )


class HighwayWorld:
    """A scenario on highway-env."""

    backend = "highway"
    dt = DT

    def __init__(self, scenario: Scenario, render_mode: str | None = None):
        if scenario.model not in ENV_ID:
            raise ValueError(f"no highway-env scenario for model {scenario.model!r}")
        register_envs()
        self.scenario = scenario
        self.n_sites = len(scenario.world.pedestrian_sites)
        self.env = gymnasium.make(ENV_ID[scenario.model], config=occlusion_env_config(scenario),
                                  render_mode=render_mode, disable_env_checker=True)
        self.t = 0.0

    def reset(self, seed: int) -> Observation:
        vec, _ = self.env.reset(seed=seed)
        self.t = 0.0
        return observation_from_vector(vec, self.n_sites, self.t)

    def step(self, action: Action) -> Observation:
        vec, *_ = self.env.step(np.array([action.acceleration, -action.lateral_acceleration]))
        self.t = round(self.t + self.dt, 10)
        return observation_from_vector(vec, self.n_sites, self.t)

    def ground_truth(self) -> dict[str, float]:
        env = self.env.unwrapped
        gap = env.ped_gap()
        return {"ped_gap": float("nan") if gap is None else gap, "collision": bool(env.vehicle.crashed)}

    def render(self) -> np.ndarray | None:
        return self.env.render()

    def version(self) -> str:
        return "highway-env " + importlib.metadata.version("highway-env")

    def close(self) -> None:
        self.env.close()
