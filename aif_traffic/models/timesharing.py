"""Scenario 2 generative model: visual time sharing on a straight lane (Tables 3 and 4).

State per particle (columns): x, y [m], θ heading [rad], δ steering angle [rad], v [m/s],
a [m/s²], w steering rate [rad/s], I gaze (1 on road, 0 off road).  Lane-crossing flags
Cl = y > lane_width/2 and Cr = y < -lane_width/2 (rumble strips) follow from y.
Dynamics: the kinematic bicycle of :mod:`aif_traffic.kinematics` with white steering-rate noise of
intensity ``world.steering_noise`` (a Wiener increment σ√dt per step on δ), the same in the world
and in the driver's rollouts; the gaze follows the gaze action deterministically.
Observations: v, a, w, the gaze and Cl/Cr always; x, y, θ and δ only while the gaze is on the road
(off road they are null).  δ is masked too: observed exactly, it would pin the disturbed heading
and the belief about the lane position could never spread.
Pragmatic value per step: speed, acceleration, steering rate, gaze, lane exit, and lane keeping
only at on-road steps (preferences are over observations).  Epistemic value: the information an
on-road look at (y, θ) would bring, from the rollouts' spread (LOO-KDE or Gaussian closed form,
see :mod:`aif_traffic.agent.efe`); 0 at off-road steps (the null carries no information).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from aif_traffic.agent.efe import gaussian_information, loo_kde_information
from aif_traffic.agent.model import ActionSpace, Rollout
from aif_traffic.agent.preferences import Absolute, Bernoulli, Gaussian, Triangular
from aif_traffic.kinematics import step_bicycle, steering_noise_scale
from aif_traffic.records import Action, Observation
from aif_traffic.scenario import DT, Scenario

X, Y, TH, DL, V, A, W, G = range(8)
STATE_DIM = 8


@dataclass(frozen=True)
class TimesharingPreferences:
    """Table 4."""

    speed: Gaussian
    acceleration: Gaussian
    steering_rate: Gaussian
    gaze: Bernoulli
    lane_keeping: Triangular
    lane_exit: Absolute


class TimesharingModel:
    """The driver's model of Scenario 2."""

    deterministic = False
    dt = DT
    state_dim = STATE_DIM

    def __init__(self, scenario: Scenario):
        w, pref, pl = scenario.world, scenario.preferences, scenario.planner
        self.scenario = scenario
        self.half_width = w.lane_width / 2.0
        self.noise = steering_noise_scale(w.steering_noise, DT)
        self.ego_start = scenario.ego
        self.estimator = pl.epistemic
        self.resolution = np.array(pl.observation_noise, dtype=float)  # (y [m], θ [rad])
        self.n_planning = pl.particles
        self.preferences = TimesharingPreferences(
            speed=Gaussian(pref.speed.mean, pref.speed.std),
            acceleration=Gaussian(pref.acceleration.mean, pref.acceleration.std),
            steering_rate=Gaussian(pref.steering_rate.mean, pref.steering_rate.std),
            gaze=Bernoulli(pref.gaze_on_road, impossible=pref.lane_exit),
            lane_keeping=Triangular(-self.half_width, self.half_width, 0.0),
            lane_exit=Absolute(pref.lane_exit),
        )
        self.action_space = ActionSpace(
            names=("acceleration", "steering_rate", "gaze"),
            low=(pl.acceleration_bounds[0], pl.steering_rate_bounds[0], 0.0),
            high=(pl.acceleration_bounds[1], pl.steering_rate_bounds[1], 1.0),
            init_std=(pl.init_std, pl.steering_init_std, 0.0),
            categories=(0, 0, 2),
            init_probs={2: (1.0 - pl.gaze_init_on, pl.gaze_init_on)},
        )

    # -- belief -------------------------------------------------------------------------------
    def initial_particles(self, n: int, rng: np.random.Generator) -> np.ndarray:
        p = np.zeros((n, STATE_DIM))
        p[:, X], p[:, Y], p[:, V], p[:, G] = self.ego_start.x, self.ego_start.y, self.ego_start.speed, 1.0
        return p

    def propagate(self, particles: np.ndarray, action: np.ndarray, rng: np.random.Generator) -> np.ndarray:
        out = particles.copy()
        noise = self.noise * rng.standard_normal(particles.shape[0])
        x, y, th, dl, v, a = step_bicycle(particles[:, X], particles[:, Y], particles[:, TH], particles[:, DL],
                                          particles[:, V], action[0], action[1], noise, self.dt)
        out[:, X], out[:, Y], out[:, TH], out[:, DL], out[:, V], out[:, A] = x, y, th, dl, v, a
        out[:, W], out[:, G] = action[1], float(action[2] >= 0.5)
        return out

    def condition(self, particles: np.ndarray, obs: Observation) -> np.ndarray:
        out = particles.copy()
        out[:, V], out[:, A], out[:, W], out[:, G] = obs.speed, obs.ax, obs.steering_rate, float(obs.gaze)
        if obs.gaze == 1:
            out[:, X], out[:, Y], out[:, TH], out[:, DL] = obs.x, obs.y, obs.heading, obs.steering
        return out

    def log_likelihood(self, particles: np.ndarray, obs: Observation) -> np.ndarray:
        """Rumble strips: particles on the wrong side of a lane edge are impossible."""
        y = particles[:, Y]
        ok = ((y > self.half_width) == obs.crossed_left) & ((y < -self.half_width) == obs.crossed_right)
        return np.where(ok, 0.0, -np.inf)

    def recover(self, particles: np.ndarray, obs: Observation) -> np.ndarray:
        """Move every particle's y just onto the side of the lane edges the strips report."""
        out = self.condition(particles, obs)
        eps = 1e-6
        y = np.clip(out[:, Y], -self.half_width, self.half_width)
        y = np.where(obs.crossed_left, self.half_width + eps, y)
        out[:, Y] = np.where(obs.crossed_right, -self.half_width - eps, y)
        return out

    def summary(self, particles: np.ndarray, weights: np.ndarray) -> dict[str, float]:
        y = particles[:, Y]
        m = weights @ y if np.ptp(y) > 0.0 else y[0]  # identical particles: exactly 0, not 1e-17
        return {"y_std": float(np.sqrt(max(weights @ (y - m) ** 2, 0.0))), "y_mean": float(m)}

    def to_action(self, action: np.ndarray) -> Action:
        return Action(acceleration=float(action[0]), steering_rate=float(action[1]), gaze=int(action[2] >= 0.5))

    # -- the driver's view ----------------------------------------------------------------------
    def information(self, values: np.ndarray) -> np.ndarray:
        """Epistemic value of looking at (y, θ) with the configured estimator: (G, P, 2) -> (G,)."""
        weights = np.full(values.shape[1], 1.0 / values.shape[1])
        if self.estimator == "gaussian":
            return gaussian_information(values, weights, self.resolution)
        return loo_kde_information(values, weights, self.resolution, n_samples=self.n_planning)

    def rollout(self, particles: np.ndarray, plans: np.ndarray, rng: np.random.Generator) -> Rollout:
        """Stochastic rollouts (the steering noise).  particles: (P, D); plans: (M, H, 3).

        Speed and acceleration do not depend on the noise: when the particles agree on the speed
        (it is always observed) they are rolled out once per plan, shape (M, 1, H).
        """
        m, h, _ = plans.shape
        p = particles.shape[0]
        a_cmd, w_cmd = plans[:, :, 0], plans[:, :, 1]  # (M, H)
        v0 = particles[:, V]
        v = np.full((m, 1), v0[0]) if np.all(v0 == v0[0]) else np.broadcast_to(v0, (m, p)).copy()
        vs = np.empty((h,) + v.shape)  # speeds entering each step, then the resulting ones
        accs = np.empty_like(vs)
        speeds = np.empty_like(vs)
        for t in range(h):
            vs[t] = v
            v_new = np.maximum(v + a_cmd[:, t, None] * self.dt, 0.0)
            accs[t] = (v_new - v) / self.dt
            speeds[t] = v = v_new
        # common random numbers: every plan meets the same disturbances, so plans are compared on
        # their own merits rather than on their luck (each rollout is still a sample of the model)
        noise = self.noise * rng.standard_normal((h, 1, p))
        ys = np.empty((h, m, p))
        ths = np.empty((h, m, p))
        x, y, th, dl = (np.broadcast_to(particles[None, :, c], (m, p)) for c in (X, Y, TH, DL))
        for t in range(h):
            x, y, th, dl, _, _ = step_bicycle(x, y, th, dl, vs[t], 0.0, w_cmd[:, t, None], noise[t], self.dt)
            ys[t], ths[t] = y, th
        on_road = plans[:, :, 2].T[:, :, None] >= 0.5  # (H, M, 1)
        pref = self.preferences
        per_plan = (  # (H, M, 1)
            pref.speed.log_prob(speeds) + pref.acceleration.log_prob(accs)
            + pref.steering_rate.log_prob(w_cmd.T[:, :, None]) + pref.gaze.log_prob(on_road)
        )
        per_particle = pref.lane_exit.log_prob(np.abs(ys) > self.half_width) + np.where(
            on_road, pref.lane_keeping.log_prob(ys), 0.0)  # (H, M, P)
        log_pref = np.moveaxis(per_plan + per_particle, 0, 2)  # (M, P, H)
        epistemic = np.zeros((h, m))
        looks = np.nonzero(on_road[:, :, 0])  # (step, plan) pairs with an on-road glance
        if looks[0].size:
            values = np.stack([ys[looks], ths[looks]], axis=-1)  # (G, P, 2)
            epistemic[looks] = self.information(values)
        return Rollout(log_preference=log_pref, epistemic=epistemic.T)
