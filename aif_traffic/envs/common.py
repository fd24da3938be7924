"""What our highway-env scenarios share: [-1, 1] or physical commands, a fixed-length episode, an own
sensor whose float32 observation has bounds and a visibility mask."""

from __future__ import annotations

import gymnasium as gym
import numpy as np
from gymnasium import spaces
from highway_env import utils
from highway_env.envs.common.abstract import AbstractEnv


def checked_action(action, shape: tuple[int, ...]) -> np.ndarray:
    """``action`` as a float array of ``shape``; a wrong shape, a non-number, NaN or inf is a ValueError."""
    try:
        a = np.asarray(action, dtype=float)
    except (TypeError, ValueError):
        raise ValueError(f"action must be {shape[0]} numbers, got {action!r}") from None
    if a.size != int(np.prod(shape)):
        raise ValueError(f"action must be {shape[0]} numbers, got shape {a.shape}")
    if not np.all(np.isfinite(a)):
        raise ValueError(f"action must be finite (no NaN or inf), got {a.reshape(-1).tolist()}")
    return a.reshape(shape)


def scale_command(u: np.ndarray, low: np.ndarray, high: np.ndarray) -> np.ndarray:
    """Normalised commands ``u`` in [-1, 1] as physical ones in [low, high]: 0 is no command
    (-1 → low, 0 → 0, 1 → high, linear on each side) when low <= 0 <= high, else -1 → low and
    1 → high linearly.  All arrays of one shape; units those of ``low`` and ``high``."""
    u, low, high = (np.asarray(v, dtype=float) for v in (u, low, high))
    sided = np.where(u < 0.0, np.abs(u) * low, u * high)
    linear = low + 0.5 * (u + 1.0) * (high - low)
    return np.where((low <= 0.0) & (high >= 0.0), sided, linear)


class SensorEnv(AbstractEnv):
    """An :class:`AbstractEnv` whose observation comes from the env's own sensor, stepped
    ``policy_frequency`` times a second with ``simulation_frequency // policy_frequency``
    simulation frames per step, for ``duration`` seconds (then ``truncated``).

    Actions: with ``physical_actions`` false (the default, gymnasium's convention) a float32 Box
    [-1, 1]ⁿ mapped onto the physical commands by :meth:`from_normalized` (by default
    :func:`scale_command` onto ``command_bounds()``: 0 is no command); with
    ``physical_actions`` true (what the highway adapter sets for the driver) a float64 Box of the
    physical commands themselves (m/s², rad/s).  Either way the action is clipped to its space.

    Observations: the sensor's reading (:meth:`_sense`, float64, kept as :attr:`reading` for the
    adapter) clipped to :meth:`observation_bounds` and cast to float32.  What the sensor does not
    see is 0 with a mask component 0 beside it (no sentinel values).

    Subclasses build the scene in ``_reset``; define ``command_bounds()`` (the physical commands'
    lower and upper bounds, one per action component), ``observation_bounds()`` (every observation
    component's over the configured episode) and ``_sense()`` (the reading now, float64); apply a
    physical action in ``_command``; and may hook ``_before_frame`` / ``_after_frame`` /
    ``_after_step``.
    """

    reading: np.ndarray  # the last observation before clipping and the float32 cast (float64)

    @classmethod
    def default_config(cls) -> dict:
        config = super().default_config()
        utils.update_config(config, {"simulation_frequency": 15, "policy_frequency": 5, "duration": 30.0,
                                     "physical_actions": False})
        return config

    # -- spaces ---------------------------------------------------------------------------------
    def from_normalized(self, u: np.ndarray) -> np.ndarray:
        """Normalised commands ``u`` in [-1, 1]ⁿ as the physical command vector (float64)."""
        return scale_command(u, *self.command_bounds())

    def define_spaces(self) -> None:
        low, high = self.command_bounds()
        if self.config["physical_actions"]:
            self.action_space = spaces.Box(low=low, high=high, dtype=np.float64)
        else:
            self.action_space = spaces.Box(low=-1.0, high=1.0, shape=low.shape, dtype=np.float32)
        low, high = self.observation_bounds()  # float32 of the bounds: the observation is clipped to them
        self.observation_space = spaces.Box(low=low.astype(np.float32), high=high.astype(np.float32), dtype=np.float32)

    def episode_steps(self) -> int:
        """Steps in an episode: ``duration`` × ``policy_frequency`` (the TimeLimit of a registered id)."""
        return int(round(self.config["duration"] * self.config["policy_frequency"]))

    # -- the loop -------------------------------------------------------------------------------
    def reset(self, *, seed: int | None = None, options: dict | None = None):
        gym.Env.reset(self, seed=seed)
        if options and "config" in options:
            self.configure(options["config"])
        self.update_metadata()
        self.time = 0.0
        self.steps = 0
        self.done = False
        self._reset()
        self.define_spaces()
        obs = self._observe()
        return obs, self._info(obs)

    def physical_action(self, action) -> np.ndarray:
        """An action of :attr:`action_space` as the physical command vector (float64), clipped."""
        space = self.action_space
        a = np.clip(checked_action(action, space.shape), space.low, space.high)
        if self.config["physical_actions"]:
            return a
        return self.from_normalized(a)

    def step(self, action):
        if self.road is None or self.vehicle is None:
            raise RuntimeError("call reset() before step()")
        a = self.physical_action(action)
        self._command(a)
        frames = int(self.config["simulation_frequency"] // self.config["policy_frequency"])
        for frame in range(frames):
            self._before_frame()
            self.road.act()
            self.road.step(1.0 / self.config["simulation_frequency"])
            self._after_frame()
            self.steps += 1
            if frame < frames - 1:
                self._automatic_rendering()
        self._after_step(a)
        self.time += 1.0 / self.config["policy_frequency"]
        obs = self._observe()
        info = self._info(obs, a)
        if self.render_mode == "human":
            self.render()
        return obs, self._reward(a), self._is_terminated(), self._is_truncated(), info

    def _observe(self) -> np.ndarray:
        self.reading = np.asarray(self._sense(), dtype=np.float64)
        space = self.observation_space
        return np.clip(self.reading, space.low, space.high).astype(np.float32)

    def _command(self, action: np.ndarray) -> None:
        self.vehicle.act(action)

    def _before_frame(self) -> None:
        """Called before every simulation frame."""

    def _after_frame(self) -> None:
        """Called after every simulation frame."""

    def _after_step(self, action: np.ndarray) -> None:
        """Called once the step's frames have run, before the observation."""

    def _is_truncated(self) -> bool:
        return bool(self.time >= self.config["duration"] - 1e-9)
