"""highway-env backend: our gymnasium envs stepped at 5 Hz, frames converted to the road frame.

The envs (:mod:`aif_traffic.envs`) live entirely in highway-env's frame (+y to the driver's
right); scenarios, records and CSVs are in the road frame (+y to the left, ISO 8855).  This
adapter is the layer between them and converts, with :mod:`aif_traffic.adapters.frames`, exactly
once in each direction: a scenario → the env's config (``*_env_config``: the scene's lateral
positions, headings and command bounds), an action record → the env's action (``*_action``), the
env's observation vector and state → road-frame records (``*_observation``, ``*_truth``).
Commands go to the vehicle as physical values (m/s², rad/s).  One :class:`EnvBinding` per
scenario model says how.
"""

from __future__ import annotations

import importlib.metadata
import math
from dataclasses import dataclass
from typing import Any, Callable

import gymnasium
import numpy as np

from aif_traffic.adapters import frames
from aif_traffic.adapters.highway_classes import restore_vehicle_classes
from aif_traffic.envs import occluded_pedestrian, register_envs
from aif_traffic.kinds import kind_of
from aif_traffic.records import Action, GroundTruth, Observation
from aif_traffic.scenario import DT, EGO_LENGTH, EGO_WIDTH, Scenario

NAN = float("nan")


# -- Scenario 1 ---------------------------------------------------------------------------------
def occlusion_env_config(scenario: Scenario) -> dict:
    """The OccludedPedestrian-v0 config of a scenario (road frame → highway-env frame)."""
    w = scenario.world
    far = max([o.x + o.length for o in w.occluders] + [s.x for s in w.pedestrian_sites] + [0.0])
    return {
        "simulation_frequency": 15,
        "policy_frequency": 5,
        "physical_actions": True,  # the driver's commands in m/s²
        "duration": scenario.duration,
        "lane_width": w.lane_width,
        "speed_limit": w.speed_limit,
        "road_length": max(200.0, scenario.ego.x + far + w.speed_limit * scenario.duration),
        "ego": {"x": scenario.ego.x, "y": frames.from_road(scenario.ego.y), "speed": scenario.ego.speed,
                "length": EGO_LENGTH, "width": EGO_WIDTH},
        "occluders": frames.boxes_from_road([o.box().as_row() for o in w.occluders]).tolist(),
        "sites": [[s.x, frames.from_road(s.y), float(s.present)] for s in w.pedestrian_sites],
        "pedestrian": {"speed": w.pedestrian.speed, "trigger_distance": w.pedestrian.trigger_distance,
                       "clear_margin": w.pedestrian.clear_margin},
        "safe_distance": scenario.preferences.safe_distance,
        "conflict_reach": scenario.preferences.conflict_reach,  # the scenario's conflict, from the centre
    }


def occlusion_observation(vec: np.ndarray, scenario: Scenario, t: float) -> Observation:
    """An OccludedPedestrian-v0 observation vector (highway-env frame; the env's float32 observation
    or its float64 ``reading``) as a road-frame record (NaN where the mask ``ped_seen`` is 0)."""
    ego = occluded_pedestrian.EGO_FIELDS
    x, y, vx, vy, ax, ay, heading, speed, conflict, lane_exit = vec[:ego]
    sites = vec[ego:].reshape(len(scenario.world.pedestrian_sites), occluded_pedestrian.SITE_FIELDS)
    seen = sites[:, [occluded_pedestrian.PED_SEEN] * 2] > 0.5
    position = np.where(seen, frames.points_to_road(sites[:, 2:4]), np.nan)
    half = scenario.world.lane_width / 2.0
    y_road = frames.to_road(y)
    return Observation(
        t=t, x=float(x), y=y_road, heading=frames.to_road(heading), speed=float(speed), vx=float(vx),
        vy=frames.to_road(vy), ax=float(ax), ay=frames.to_road(ay), ped_observed=sites[:, 0] > 0.5,
        ped_present=sites[:, 1] > 0.5, ped_position=position, conflict=bool(conflict > 0.5),
        lane_exit=bool(lane_exit > 0.5), crossed_left=bool(y_road > half), crossed_right=bool(y_road < -half),
    )


def occlusion_action(action: Action) -> np.ndarray:
    """An action record (road frame) as the env's ``[ax, ay]`` [m/s²] in highway-env's frame."""
    return np.array([action.acceleration, frames.from_road(action.lateral_acceleration)])


def occlusion_truth(env) -> GroundTruth:
    """The true ego state (road frame) and events; ``collision`` is any contact of the ego's body
    (occluders and pedestrians, checked every 15 Hz frame), ``contact_speed`` the ego's speed at
    the first [m/s]."""
    v = env.vehicle
    gap = env.ped_gap()
    return GroundTruth(
        x=float(v.position[0]), y=frames.to_road(v.position[1]), heading=frames.to_road(v.travel_heading),
        speed=float(v.speed), vx=float(v.velocity_xy[0]), vy=frames.to_road(v.velocity_xy[1]),
        ax=float(v.accel_xy[0]), ay=frames.to_road(v.accel_xy[1]),
        conflict=env.conflict(), lane_exit=env.lane_exit(), ped_gap=NAN if gap is None else gap,
        collision=bool(env.contact), contact_speed=NAN if env.contact_speed is None else env.contact_speed)


# -- Scenario 2 ---------------------------------------------------------------------------------
def timesharing_env_config(scenario: Scenario) -> dict:
    """The GazeLane-v0 config of a scenario (road frame → highway-env frame; the lane sections'
    x and widths are the same in both: the lane is centred on y = 0)."""
    pl = scenario.planner
    return {
        "simulation_frequency": 15,
        "policy_frequency": 5,
        "physical_actions": True,  # the driver's commands in m/s², rad/s
        "duration": scenario.duration,
        "lane_width": scenario.world.lane_width,
        "lane_sections": [list(row) for row in scenario.world.section_rows()],
        "speed_limit": scenario.world.speed_limit,
        "steering_noise": scenario.world.steering_noise,
        "glance_noise": list(scenario.world.glance_noise),
        "glance_acquisition": scenario.world.glance_acquisition,
        "ego": {"x": scenario.ego.x, "y": frames.from_road(scenario.ego.y), "speed": scenario.ego.speed},
        "acceleration_range": list(pl.acceleration_bounds),
        "steering_rate_range": list(frames.bounds_from_road(*pl.steering_rate_bounds)),
    }


def timesharing_observation(vec: np.ndarray, scenario: Scenario, t: float) -> Observation:
    """A GazeLane-v0 observation vector (highway-env frame; the env's float32 observation or its
    float64 ``reading``) as a road-frame record (NaN where the masks ``gaze``, ``steering_seen`` hide)."""
    x, y, heading, steering, speed, acc, rate, gaze, left, right, steering_seen = vec
    on = gaze > 0.5
    seen = (lambda v: float(v)) if on else (lambda v: NAN)
    heading_road = frames.to_road(heading) if on else NAN
    return Observation(
        t=t, x=seen(x), y=frames.to_road(y) if on else NAN, heading=heading_road, speed=float(speed),
        vx=speed * math.cos(heading_road) if on else NAN, vy=speed * math.sin(heading_road) if on else NAN,
        ax=float(acc), ay=NAN, steering=frames.to_road(steering) if on and steering_seen > 0.5 else NAN,
        steering_rate=frames.to_road(rate),
        gaze=int(on), lane_exit=bool(left > 0.5 or right > 0.5), crossed_left=bool(left > 0.5),
        crossed_right=bool(right > 0.5),
    )


def timesharing_action(action: Action) -> np.ndarray:
    """An action record (road frame) as the env's ``[acceleration (m/s²), steering rate (rad/s),
    gaze]`` in highway-env's frame."""
    return np.array([action.acceleration, frames.from_road(action.steering_rate), float(action.gaze)])


def timesharing_truth(env) -> GroundTruth:
    """The true bicycle state and command (highway-env frame) as a road-frame record."""
    x, y, th, dl, v, a = env.vehicle.state
    left, right = env.crossed()
    return GroundTruth(
        x=float(x), y=frames.to_road(y), heading=frames.to_road(th), speed=float(v), vx=float(v * math.cos(th)),
        vy=frames.to_road(v * math.sin(th)), ax=float(a), steering=frames.to_road(dl),
        steering_rate=frames.to_road(env.vehicle.command[1]), gaze=int(env.gaze), lane_exit=bool(left or right),
        collision=bool(env.vehicle.crashed))


@dataclass(frozen=True)
class EnvBinding:
    """How one scenario model maps onto one of our gymnasium envs."""

    env_id: str
    config: Callable[[Scenario], dict]
    observation: Callable[[np.ndarray, Scenario, float], Observation]
    action: Callable[[Action], np.ndarray]
    truth: Callable[[Any], GroundTruth]


OCCLUSION_BINDING = EnvBinding("aif_traffic/OccludedPedestrian-v0", occlusion_env_config, occlusion_observation,
                               occlusion_action, occlusion_truth)
TIMESHARING_BINDING = EnvBinding("aif_traffic/GazeLane-v0", timesharing_env_config, timesharing_observation,
                                 timesharing_action, timesharing_truth)


class HighwayWorld:
    """A scenario on highway-env."""

    backend = "highway"
    dt = DT

    def __init__(self, scenario: Scenario, render_mode: str | None = None):
        register_envs()
        self.scenario = scenario
        self.binding = kind_of(scenario.model).load("highway")
        self.env = gymnasium.make(self.binding.env_id, config=self.binding.config(scenario),
                                  render_mode=render_mode, disable_env_checker=True)
        self.t = 0.0

    def reset(self, seed: int) -> Observation:
        restore_vehicle_classes()  # what other envs set on highway-env's vehicle classes does not carry over
        self.env.reset(seed=seed)
        self.t = 0.0
        return self.binding.observation(self.env.unwrapped.reading, self.scenario, self.t)  # float64, unclipped

    def step(self, action: Action) -> Observation:
        self.env.step(self.binding.action(action))
        self.t = round(self.t + self.dt, 10)
        return self.binding.observation(self.env.unwrapped.reading, self.scenario, self.t)

    def ground_truth(self) -> GroundTruth:
        """The true ego state in the road frame and the true-world events (for the CSV and metrics)."""
        return self.binding.truth(self.env.unwrapped)

    def render(self) -> np.ndarray | None:
        return self.env.render()

    def version(self) -> str:
        return "highway-env " + importlib.metadata.version("highway-env")

    def close(self) -> None:
        self.env.close()
