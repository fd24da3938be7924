"""``aif_traffic/GazeLane-v0``: a straight single lane seen only while the gaze is on the road.

The lane is centred on y = 0; its width is ``lane_width`` except on the ``lane_sections``
(rows ``[from_x, to_x, width, taper]`` [m]: the width on ``from_x <= x < to_x``, reached linearly
over ``taper`` metres at each end, or stepped to with no taper), where its edges move in or out
(:func:`aif_traffic.geometry.lane_half_width`, the rule the driver's model uses too).  The road is
drawn as one highway-env lane per stretch of constant width (tapers in steps of 2 m).

A highway-env scenario entirely in highway-env's own frame: x forward, y to the driver's
*right*, headings and steering angles clockwise seen from above — config, state, commands and
observations alike (the road frame, y to the left, is the adapter's:
:mod:`aif_traffic.adapters.frames`; the CSVs' y is the mirror, y to the left).  The ego is a
kinematic bicycle (:func:`aif_traffic.kinematics.step_bicycle`) driven by ``[acceleration,
steering rate, gaze]``: by default a float32 Box [-1, 1]³, the first two scaled onto
``acceleration_range`` and ``steering_rate_range`` (0 is no command) and the gaze on the road for
the next observation when >= 0; with ``physical_actions`` the commands in m/s² and rad/s and the
gaze on the road when >= 0.5 of [0, 1] (the driver's, through the highway adapter);
:class:`GazeLaneNormalizedEnv` takes the gaze as a discrete 0 / 1.
White noise of intensity ``steering_noise`` (rad/s) disturbs the steering angle in every simulation
step.  The env's own sensor applies the gaze mask: while the gaze is off the road, the position,
heading and steering angle are 0 and masked (``gaze`` 0); speed, acceleration, steering rate, the
gaze and the rumble strips (lane edge crossed left / right) are always observed.  An on-road look
sees y and θ with the glance's noise σ(τ), falling with the gaze's dwell τ on the road
(:func:`aif_traffic.models.glance.glance_noise`), and the steering angle stays masked
(``steering_seen`` 0: it is the disturbed wheel angle; ``glance_noise`` [0, 0]: the paper's exact
look, steering angle included).

Observation (float32, :meth:`GazeLaneEnv.observation_bounds`): ``[x, y, heading, steering, speed,
acceleration, steering_rate, gaze, crossed_left, crossed_right, steering_seen]``; ``gaze`` is the
mask of x, y and heading, ``gaze`` × ``steering_seen`` that of the steering angle; angles are
wrapped to [−π, π]; ``crossed_left`` is the lane edge at y = −w(x) / 2, ``crossed_right`` the one
at +w(x) / 2, w(x) the lane's width where the ego's reference point is.  Reward per step: ``speed
/ speed_limit`` − 10 × (outside the lane); never terminated, truncated at ``duration``.

A standard-normal draw ξ of the steering disturbance or of a look's noise means the same
physical direction in either frame: ξ > 0 turns the wheel, and errs the look, towards the
driver's left (−y here), so a seed gives the same run whichever frame the numbers are written in.
"""

from __future__ import annotations

import numpy as np
from gymnasium import spaces
from highway_env import utils
from highway_env.road.lane import LineType, StraightLane
from highway_env.road.road import Road, RoadNetwork
from highway_env.vehicle.kinematics import Vehicle

from aif_traffic.envs.common import SensorEnv, checked_action, scale_command
from aif_traffic.geometry import lane_half_width
from aif_traffic.kinematics import step_bicycle
from aif_traffic.models.glance import SETTLED, dwell_after, glance_noise

OBS_FIELDS = 11
MASKED = (0, 1, 2, 3)  # x, y, heading, steering: seen only on road (0 while masked)
GAZE, STEERING_SEEN = 7, 10  # the masks' components


def wrapped(angle: float) -> float:
    """An angle [rad] in [−π, π]: itself when it already is (bit for bit), else wrapped."""
    return angle if -np.pi <= angle <= np.pi else float((angle + np.pi) % (2.0 * np.pi) - np.pi)


class BicycleEgo(Vehicle):
    """Kinematic bicycle with a steering-angle state, in highway-env's frame (y right).

    ``state``: x, y [m], heading θ [rad], steering angle δ [rad], speed v [m/s], realised
    acceleration a [m/s²]; ``command``: acceleration [m/s²], steering rate [rad/s].
    """

    def __init__(self, road, x: float, y: float, speed: float, rng: np.random.Generator, noise: float):
        super().__init__(road, [x, y], heading=0.0, speed=speed)
        self.state = np.array([x, y, 0.0, 0.0, speed, 0.0])  # x, y, θ, δ, v, a
        self.command = np.zeros(2)  # a [m/s^2], w [rad/s]
        self.rng = rng
        self.noise = noise  # steering-rate noise intensity [rad/s]
        self.color = (50, 200, 0)

    def act(self, action=None) -> None:
        if action is not None:
            self.command = np.asarray(action, dtype=float)

    def step(self, dt: float) -> None:
        x, y, th, dl, v, _ = self.state
        disturbance = -self.noise * np.sqrt(dt) * self.rng.standard_normal()  # ξ > 0: towards the left, −y
        self.state = np.array(step_bicycle(x, y, th, dl, v, self.command[0], self.command[1], disturbance, dt), dtype=float)
        self.position = np.array(self.state[:2])
        self.heading = float(self.state[2])
        self.speed = float(self.state[4])
        self.on_state_update()


class GazeLaneEnv(SensorEnv):
    """Scenario 2 world for highway-env."""

    @classmethod
    def default_config(cls) -> dict:
        config = super().default_config()
        utils.update_config(config, {
            "lane_width": 3.0,  # [m]
            "lane_sections": [],  # [[from_x, to_x, width, taper]] [m]: stretches of another width, in order along x
            "speed_limit": 10.0,  # [m/s]
            "steering_noise": 0.001,  # [rad/s]
            "glance_noise": [0.0, 0.0],  # σ_∞ of an on-road look at y [m] and θ [rad]; 0: exact
            "glance_acquisition": 0.5,  # τ_a [s]
            "ego": {"x": 0.0, "y": 0.0, "speed": 10.0},
            "acceleration_range": [-5.0, 5.0],  # [m/s^2]
            "steering_rate_range": [-0.5, 0.5],  # [rad/s]
            "screen_width": 800,
            "screen_height": 150,
            "scaling": 7.0,
            "centering_position": [0.3, 0.5],
        })
        return config

    def command_bounds(self) -> tuple[np.ndarray, np.ndarray]:
        c = self.config
        return (np.array([c["acceleration_range"][0], c["steering_rate_range"][0], 0.0], dtype=float),
                np.array([c["acceleration_range"][1], c["steering_rate_range"][1], 1.0], dtype=float))

    def from_normalized(self, u: np.ndarray) -> np.ndarray:
        """``[u_a, u_w, u_gaze]`` in [-1, 1]³ as ``[acceleration (m/s²), steering rate (rad/s), gaze]``:
        the first two by :func:`scale_command`, the gaze 1 (on road) when ``u_gaze >= 0``, else 0."""
        low, high = self.command_bounds()
        return np.append(scale_command(u[:2], low[:2], high[:2]), float(u[2] >= 0.0))

    def observation_bounds(self) -> tuple[np.ndarray, np.ndarray]:
        """Bounds that hold over the configured episode: with T = ``duration``, A the largest
        |acceleration| and v = ego speed + A T [m/s], x in [min(0, ego x − v T) − 1, max(0, ego x +
        v T) + 1] and y in [min(0, ego y − v T) − m, max(0, ego y + v T) + m] [m], m = 1 m + 10 times
        the first look's σ of y; heading and steering in [−π, π] [rad]; speed in [0, v] [m/s];
        acceleration in ±(A + 1) [m/s²]; the steering rate in ``steering_rate_range`` (with 0)
        [rad/s]; gaze, flags and masks in [0, 1]."""
        c = self.config
        T = float(c["duration"])
        a_max = max(abs(a) for a in c["acceleration_range"])
        v = c["ego"]["speed"] + a_max * T
        look = glance_noise(1.0 / c["policy_frequency"], tuple(c["glance_noise"]), c["glance_acquisition"])
        m = 1.0 + 10.0 * float(np.max(look))
        x0, y0 = c["ego"]["x"], c["ego"]["y"]
        w_lo, w_hi = c["steering_rate_range"]
        low = [min(0.0, x0 - v * T) - 1.0, min(0.0, y0 - v * T) - m, -np.pi, -np.pi, 0.0, -a_max - 1.0,
               min(0.0, w_lo), 0.0, 0.0, 0.0, 0.0]
        high = [max(0.0, x0 + v * T) + 1.0, max(0.0, y0 + v * T) + m, np.pi, np.pi, v, a_max + 1.0,
                max(0.0, w_hi), 1.0, 1.0, 1.0, 1.0]
        return np.array(low, dtype=float), np.array(high, dtype=float)

    def _reset(self) -> None:
        c = self.config
        net = RoadNetwork()
        length = c["ego"]["x"] + 1.5 * c["speed_limit"] * c["duration"] + 100.0
        pieces = self._stretches(-20.0, length)
        nodes = ["a", "b"] if len(pieces) == 1 else ["a"] + [f"s{k}" for k in range(1, len(pieces) + 1)]
        for k, (start, end, width) in enumerate(pieces):
            net.add_lane(nodes[k], nodes[k + 1],
                         StraightLane([start, 0.0], [end, 0.0], width=width,
                                      line_types=(LineType.CONTINUOUS_LINE, LineType.CONTINUOUS_LINE),
                                      speed_limit=c["speed_limit"]))
        self.road = Road(network=net, np_random=self.np_random, record_history=c["show_trajectories"])
        ego = BicycleEgo(self.road, c["ego"]["x"], c["ego"]["y"], c["ego"]["speed"], self.np_random,
                         c["steering_noise"])
        self.road.vehicles.append(ego)
        self.vehicle = ego
        self.gaze = 1
        self.dwell = SETTLED  # [s] the gaze's time on the road (the first look is a settled one)

    def _stretches(self, start: float, end: float) -> list[tuple[float, float, float]]:
        """The road from ``start`` to ``end`` [m] as ``(from_x, to_x, width)`` pieces of constant
        width for highway-env's lanes (drawing only: the lane edges themselves are
        :meth:`half_width`'s): the sections, the stretches between them, and each taper in steps of
        at most 2 m at its mid-step width.  One piece without sections."""
        cuts = {start, end}
        for row in self.sections():
            a, b, taper = row[0], row[1], (row[3] if len(row) > 3 else 0.0)
            cuts.update((a, b))
            if taper > 0.0:
                n = int(np.ceil(taper / 2.0))
                cuts.update(np.linspace(a, a + taper, n + 1).tolist() + np.linspace(b - taper, b, n + 1).tolist())
        cuts = sorted(c for c in cuts if start <= c <= end)
        pieces: list[tuple[float, float, float]] = []
        for a, b in zip(cuts[:-1], cuts[1:]):
            width = 2.0 * float(lane_half_width(0.5 * (a + b), self.config["lane_width"], self.sections()))
            if pieces and pieces[-1][2] == width:
                pieces[-1] = (pieces[-1][0], b, width)
            else:
                pieces.append((a, b, width))
        return pieces

    def sections(self) -> tuple[tuple[float, float, float], ...]:
        """The configured lane sections as ``(from_x, to_x, width[, taper])`` rows [m]."""
        return tuple(tuple(float(v) for v in row) for row in self.config["lane_sections"])

    def half_width(self) -> float:
        """Half the lane's width at the ego's reference point [m]."""
        return float(lane_half_width(self.vehicle.state[0], self.config["lane_width"], self.sections()))

    def crossed(self) -> tuple[bool, bool]:
        """Whether the ego's reference point is beyond the left (y < −half) and the right
        (y > half) lane edge, half the lane's width where it is (:meth:`half_width`)."""
        half = self.half_width()
        y = self.vehicle.state[1]
        return bool(y < -half), bool(y > half)

    def _sense(self) -> np.ndarray:
        x, y, th, dl, v, a = self.vehicle.state
        left, right = self.crossed()
        obs = np.array([x, y, th, dl, v, a, self.vehicle.command[1], float(self.gaze), float(left), float(right), 1.0])
        if not self.gaze:
            obs[list(MASKED)] = 0.0
            obs[STEERING_SEEN] = 0.0
        elif max(self.config["glance_noise"]) > 0.0:
            sigma = glance_noise(self.dwell, tuple(self.config["glance_noise"]), self.config["glance_acquisition"])
            obs[1:3] -= sigma * self.np_random.standard_normal(2)  # y [m], θ [rad]; ξ > 0: towards the left, −y
            obs[3], obs[STEERING_SEEN] = 0.0, 0.0  # the disturbed steering angle is inferred from how y and θ move, not seen
        obs[2], obs[3] = wrapped(float(obs[2])), wrapped(float(obs[3]))
        return obs

    def _command(self, action: np.ndarray) -> None:
        self.vehicle.act(np.array(action[:2]))  # acceleration [m/s²], steering rate [rad/s]; the gaze: _after_step

    def _after_step(self, action: np.ndarray) -> None:
        self.gaze = int(action[2] >= 0.5)  # where the driver looks for the next observation
        self.dwell = float(dwell_after(self.dwell, self.gaze, 1.0 / self.config["policy_frequency"]))

    def _reward(self, action) -> float:
        """Progress at the speed limit is worth 1 per step; a step outside the lane costs 10."""
        return float(self.vehicle.state[4] / self.config["speed_limit"] - 10.0 * any(self.crossed()))

    def _is_terminated(self) -> bool:
        return False

    def _info(self, obs, action=None) -> dict:
        return {"speed": float(self.vehicle.speed), "gaze": int(self.gaze), "lane_exit": any(self.crossed())}


class GazeLaneNormalizedEnv(GazeLaneEnv):
    """``aif_traffic/GazeLaneNormalized-v0``: :class:`GazeLaneEnv` whose action is a Dict of the
    motion commands ``"motion"`` — float32 Box [-1, 1]², acceleration and steering rate scaled as
    :class:`GazeLaneEnv` scales them (0 is no command) — and the gaze ``"gaze"``, Discrete(2) (1: on
    the road for the next observation).  Observation, reward and episode are :class:`GazeLaneEnv`'s;
    ``physical_actions`` has no effect on the action."""

    def define_spaces(self) -> None:
        super().define_spaces()
        self.action_space = spaces.Dict({"motion": spaces.Box(-1.0, 1.0, shape=(2,), dtype=np.float32),
                                         "gaze": spaces.Discrete(2)})

    def physical_action(self, action) -> np.ndarray:
        """``{"motion": [u_a, u_w] in [-1, 1], "gaze": 0 or 1}`` as ``[acceleration (m/s²), steering
        rate (rad/s), gaze]``; anything else is a ValueError."""
        if not isinstance(action, dict) or set(action) != {"motion", "gaze"}:
            raise ValueError(f"action must be a dict {{'motion': 2 numbers in [-1, 1], 'gaze': 0 or 1}}, got {action!r}")
        motion = np.clip(checked_action(action["motion"], (2,)), -1.0, 1.0)
        gaze = checked_action(action["gaze"], (1,))[0]
        if gaze not in (0.0, 1.0):
            raise ValueError(f"action must have gaze 0 or 1, got {action['gaze']!r}")
        low, high = self.command_bounds()
        return np.append(scale_command(motion, low[:2], high[:2]), gaze)
