"""Scenario 2 generative model: visual time sharing on a straight lane (Tables 3 and 4).

The lane is centred on y = 0 with the width ``world.lane_width``, or a section's own width on the
``world.lane_sections`` (:func:`aif_traffic.geometry.lane_half_width`, the world's rule too): the
driver knows the road ahead, so its rumble strips, lane keeping and lane exits are judged against
the half width W(x)/2 where each particle, and each step of a plan, is along the road.

State per particle (columns): x, y [m], θ heading [rad], δ steering angle [rad], v [m/s],
a [m/s²], w steering rate [rad/s], I gaze (1 on road, 0 off road), τ the gaze's dwell on the road
[s] (0 off road; it sets the noise of an on-road look, :mod:`aif_traffic.models.glance`).  Lane-crossing flags
Cl = y > W(x)/2 and Cr = y < -W(x)/2 (rumble strips) follow from x and y.
Dynamics: the kinematic bicycle of :mod:`aif_traffic.kinematics` with white steering-rate noise of
intensity ``world.steering_noise`` (a Wiener increment σ√dt per step on δ), the same in the world
and in the driver's rollouts; the gaze follows the gaze action deterministically.
Observations: v, a, w, the gaze and Cl/Cr always; x, y, θ and δ only while the gaze is on the road
(off road they are null); with a noisy look (the default) y and θ carry the glance's noise σ(τ) and
δ stays unseen, exact in the paper profile.  δ is masked too: observed exactly, it would pin the disturbed heading
and the belief about the lane position could never spread.
Two forms of the lateral prediction (``planner.lateral_prediction``):

``belief`` (default)  the plan's mean path with the spread of the driver's predicted belief along
    it (:func:`aif_traffic.models.glance.belief_course`): a look shrinks the later spread, because
    what the driver knows it corrects.  Lane keeping and lane exit are scored on that Gaussian;
    the information of a look is the (y, θ) belief entropy it removes, counted once.
``rollouts`` (paper)  open-loop particle rollouts with common steering noise; the information of
    an on-road look at (y, θ) is estimated from the rollouts' spread (LOO-KDE or Gaussian closed
    form, see :mod:`aif_traffic.agent.efe`).
Structured candidate plans (:meth:`TimesharingModel.candidate_plans`: centring, easing off,
time-sharing gaze cycles) join CEM unless ``planner.candidates`` is off (the paper profile).
Lane keeping is Table 4's triangle or, the kind's default, a Gaussian about the centre whose std is
a share of the local width (``preferences.lane_keeping``).
Pragmatic value per step: speed, acceleration, steering rate, gaze, lane exit, and lane keeping at
every step (``preferences.lane_keeping_scored = "states"``) or only at on-road steps (the paper's
preference over observations).  The epistemic value is 0 at off-road steps (the null carries no
information).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from scipy.special import ndtr

from aif_traffic.agent.efe import loo_kde_information, particle_variance, variance_information
from aif_traffic.agent.model import ActionSpace, Rollout
from aif_traffic.compiled import use_compiled
from aif_traffic.models import glance_kernel, timesharing_kernel
from aif_traffic.models.glance import SETTLED, belief_course, dwell_after, glance_noise
from aif_traffic.agent.preferences import Absolute, Bernoulli, Gaussian, Triangular
from aif_traffic.geometry import lane_half_width
from aif_traffic.kinematics import WHEELBASE, step_bicycle, steering_noise_scale
from aif_traffic.records import Action, Observation
from aif_traffic.scenario import DT, Scenario

X, Y, TH, DL, V, A, W, G, K = range(9)
STATE_DIM = 9
# probabilists' Gauss-Hermite nodes and weights: E f(μ + σ z), z ~ N(0, 1), to 1e-3 for the triangle
_NODES, _NODE_WEIGHTS = np.polynomial.hermite_e.hermegauss(5)
_NODE_WEIGHTS = _NODE_WEIGHTS / _NODE_WEIGHTS.sum()
CENTRE_TIMES = (2.5, 4.0)  # [s] the centring candidates' settling times
SPEED_DROPS = (0.25, 0.5, 1.0)  # [m/s] candidate slow-downs below the current speed
GAZE_LOOKS = (1, 2, 3)  # candidate glances on the road [steps]
GAZE_AWAYS = (3, 5, 7, 9)  # candidate glances away [steps]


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
    dtype = np.float32  # of the lateral rollouts (:meth:`lateral_paths`)

    def __init__(self, scenario: Scenario):
        w, pref, pl = scenario.world, scenario.preferences, scenario.planner
        self.scenario = scenario
        self.half_width = w.lane_width / 2.0
        self.lane_width = w.lane_width
        self.sections = w.section_rows()  # (from_x, to_x, width, taper) [m]; () for a lane of one width
        self.noise = steering_noise_scale(w.steering_noise, DT)
        self.ego_start = scenario.ego
        self.estimator = pl.epistemic
        self.resolution = np.array(pl.observation_noise, dtype=float)  # (y [m], θ [rad])
        self.n_planning = pl.particles
        self.glance_floor = tuple(w.glance_noise)  # σ_∞ (y [m], θ [rad]); 0: exact looks
        self.acquisition = w.glance_acquisition  # τ_a [s]
        self.exact_look = max(w.glance_noise) == 0.0
        self.prediction = pl.lateral_prediction
        self.compiled = use_compiled(pl.compiled)  # the belief course's compiled twin (glance_kernel)
        self._lateral_cov: tuple[np.ndarray, np.ndarray] | None = None  # (particles, their (y, θ, δ) covariance)
        self.scored_always = pref.lane_keeping_scored == "states"
        self.lane_shape = pref.lane_keeping
        self.spread = pref.lane_keeping_spread
        # the Gaussian's log normalisation, of world.lane_width's spread on every stretch (as the triangle's)
        self.lane_keeping_constant = -float(np.log(2.0 * self.spread * self.half_width * np.sqrt(2.0 * np.pi)))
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
        p[:, K] = SETTLED  # the world's first look is a settled one
        return p

    def propagate(self, particles: np.ndarray, action: np.ndarray, rng: np.random.Generator) -> np.ndarray:
        out = particles.copy()
        noise = self.noise * rng.standard_normal(particles.shape[0])
        x, y, th, dl, v, a = step_bicycle(particles[:, X], particles[:, Y], particles[:, TH], particles[:, DL],
                                          particles[:, V], action[0], action[1], noise, self.dt)
        out[:, X], out[:, Y], out[:, TH], out[:, DL], out[:, V], out[:, A] = x, y, th, dl, v, a
        out[:, W], out[:, G] = action[1], float(action[2] >= 0.5)
        out[:, K] = dwell_after(particles[:, K], action[2] >= 0.5, self.dt)
        return out

    def condition(self, particles: np.ndarray, obs: Observation) -> np.ndarray:
        out = particles.copy()
        out[:, V], out[:, A], out[:, W], out[:, G] = obs.speed, obs.ax, obs.steering_rate, float(obs.gaze)
        if obs.gaze == 1:
            out[:, X] = obs.x
            if self.exact_look:  # the paper's sensor; a noisy look leaves δ to be inferred
                out[:, Y], out[:, TH], out[:, DL] = obs.y, obs.heading, obs.steering
        return out

    def look_noise(self, particles: np.ndarray) -> np.ndarray:
        """σ(τ) of an on-road look at y, θ for each particle's dwell: (N, D) -> (N, 2) [m, rad]."""
        return glance_noise(np.maximum(particles[:, K], self.dt), self.glance_floor, self.acquisition)

    def half_width_at(self, x):
        """Half the lane's width W(x)/2 at positions x (any shape) [m]: a float for a lane of one
        width, else an array of x's shape (:func:`aif_traffic.geometry.lane_half_width`)."""
        return lane_half_width(x, self.lane_width, self.sections)

    def log_likelihood(self, particles: np.ndarray, obs: Observation) -> np.ndarray:
        """Rumble strips: particles on the wrong side of a lane edge (at their own x) are
        impossible; an on-road look with noise weighs y and θ by the Gaussian of the glance's σ(τ)."""
        y = particles[:, Y]
        half = self.half_width_at(particles[:, X])
        ok = ((y > half) == obs.crossed_left) & ((y < -half) == obs.crossed_right)
        out = np.where(ok, 0.0, -np.inf)
        if obs.gaze == 1 and not self.exact_look:
            sigma = self.look_noise(particles)
            z = (np.stack([y - obs.y, particles[:, TH] - obs.heading], axis=-1) / sigma) ** 2
            out = out - 0.5 * z.sum(axis=-1)
        return out

    def recover(self, particles: np.ndarray, obs: Observation) -> np.ndarray:
        """Move every particle's y just onto the side of the lane edges the strips report."""
        out = self.condition(particles, obs)
        if obs.gaze == 1:  # a look every particle ruled out: believe it
            out[:, Y], out[:, TH] = obs.y, obs.heading
        eps = 1e-6
        half = self.half_width_at(out[:, X])
        y = np.clip(out[:, Y], -half, half)
        y = np.where(obs.crossed_left, half + eps, y)
        out[:, Y] = np.where(obs.crossed_right, -half - eps, y)
        return out

    def summary(self, particles: np.ndarray, weights: np.ndarray) -> dict[str, float]:
        y = particles[:, Y]
        m = weights @ y if np.ptp(y) > 0.0 else y[0]  # identical particles: exactly 0, not 1e-17
        return {"y_std": float(np.sqrt(max(weights @ (y - m) ** 2, 0.0))), "y_mean": float(m)}

    def to_action(self, action: np.ndarray) -> Action:
        return Action(acceleration=float(action[0]), steering_rate=float(action[1]), gaze=int(action[2] >= 0.5))

    # -- the driver's view ----------------------------------------------------------------------
    def information(self, ys: np.ndarray, headings: np.ndarray) -> np.ndarray:
        """Epistemic value of an on-road look at (y, θ) with the configured estimator.

        ys, headings: (G, P) predicted lateral positions and headings at the G on-road steps.
        Returns (G,) [nats].
        """
        weights = np.full(ys.shape[-1], 1.0 / ys.shape[-1])
        if self.estimator == "gaussian":  # closed form: only the particles' variances
            variance = np.stack([particle_variance(ys, weights), particle_variance(headings, weights)], axis=-1)
            return variance_information(variance, self.resolution)
        values = np.stack([ys, headings], axis=-1).astype(float)  # (G, P, 2)
        return loo_kde_information(values, weights, self.resolution, n_samples=self.n_planning)

    def speeds(self, v0: np.ndarray, accelerations: np.ndarray) -> np.ndarray:
        """Speeds of the bicycle's v_{t+1} = max(v_t + a_t dt, 0) for every step at once.

        v0: (M, 1) or (M, P) initial speeds; accelerations: (M, H).  Returns (M, ., H + 1): v_0 .. v_H.
        The recursion is a random walk reflected at 0, v_t = S_t - min(0, min_{k<=t} S_k) with
        S_t = v_0 + Σ_{s<t} a_s dt, so a cumulative sum and a cumulative minimum replace the loop.
        """
        walk = np.concatenate([v0[..., None], v0[..., None] + np.cumsum(accelerations * self.dt, axis=1)[:, None, :]], axis=-1)
        return walk - np.minimum(np.minimum.accumulate(walk, axis=-1), 0.0)

    def lateral_paths(self, particles: np.ndarray, plans: np.ndarray, speeds: np.ndarray, noise: np.ndarray):
        """Lateral position and heading after each step, for every plan and particle.

        particles: (P, D); plans: (M, H, 3); speeds: (M, 1|P, H) the speed entering each step;
        noise: (H, P) steering-angle disturbances (common to all plans).  The kinematic bicycle of
        :func:`kinematics.step_bicycle` (explicit Euler on the old heading and steering angle):
        the steering angle is a sum of commands and disturbances, so it is formed at once, and the
        heading and the lateral position are running sums of tan δ and sin θ over the horizon.
        x is not formed here: only a lane with sections needs it (:meth:`along_paths`).
        Arithmetic in ``self.dtype`` (float32: against float64, errors of ~1e-7 rad and ~1e-6 m
        for headings of ~0.05 rad and offsets of ~1 m, two orders below the resolution the driver
        tells apart).
        Returns y, θ: (H, M, P).
        """
        m, h, _ = plans.shape
        p = particles.shape[0]
        ft = self.dtype
        steer = np.zeros((h, m), dtype=ft)
        steer[1:] = np.cumsum(plans[:, :-1, 1] * self.dt, axis=1).T  # Σ_{s<t} w_s dt
        disturb = np.zeros((h, p), dtype=ft)
        disturb[1:] = np.cumsum(noise[:-1], axis=0)
        delta = (particles[:, DL] + disturb).astype(ft)[:, None, :] + steer[:, :, None]  # (H, M, P)
        v = np.moveaxis(speeds, 2, 0).astype(ft)  # (H, M, 1|P)
        heading = np.tan(delta, out=delta)
        heading *= v * ft(self.dt / WHEELBASE)  # heading increments v_t / L tan δ_t dt
        heading[0] += particles[:, TH].astype(ft)
        for t in range(1, h):
            heading[t] += heading[t - 1]
        lateral = np.empty_like(heading)
        lateral[0] = np.sin(particles[:, TH].astype(ft))
        np.sin(heading[:-1], out=lateral[1:])  # the heading entering each step
        lateral *= v * ft(self.dt)
        lateral[0] += particles[:, Y].astype(ft)
        for t in range(1, h):
            lateral[t] += lateral[t - 1]
        return lateral, heading

    def along_paths(self, particles: np.ndarray, headings: np.ndarray, speeds: np.ndarray) -> np.ndarray:
        """Position along the road after each step, for the lateral paths of :meth:`lateral_paths`.

        particles: (P, D); headings: (H, M, P) the heading after each step [rad]; speeds:
        (M, 1|P, H) the speed entering each step [m/s].  The bicycle's x_{t+1} = x_t + v_t cos θ_t dt
        on the heading entering each step.  Returns x: (H, M, P) [m], float64 (positions of a few
        hundred metres, compared against the lane sections' ends).
        """
        along = np.empty(headings.shape, dtype=float)
        along[0] = np.cos(particles[:, TH])
        np.cos(headings[:-1], out=along[1:])
        along *= np.moveaxis(speeds, 2, 0) * self.dt
        along[0] += particles[:, X]
        return np.cumsum(along, axis=0)

    def lane_keeping(self, y: np.ndarray, half) -> np.ndarray:
        """log P(y) of the lane-keeping preference at lateral positions y [m] (any shape), the
        lane's half width there ``half`` [m] (a float, or an array broadcasting with y).

        ``preferences.lane_keeping = "gaussian"``: N(0, s²) with s = ``lane_keeping_spread`` · W(x),
        the local width (a narrow stretch is kept more tightly), its normalisation that of
        ``world.lane_width`` everywhere.

        A lane of one width: Table 4's triangle on [-W/2, W/2].  With lane sections the triangle
        takes the local half width but keeps the constant log(2/W) of ``world.lane_width``: a
        section changes how an offset is scored, never what it is worth to be in that stretch (a
        normalised density would pay log(W/W_section) per step for being in a narrow section).
        """
        pref = self.preferences.lane_keeping
        if self.lane_shape == "gaussian":
            ft = y.dtype.type if y.dtype.kind == "f" else float
            z = y / (ft(2.0 * self.spread) * half)
            return ft(-0.5) * z * z + ft(self.lane_keeping_constant)
        if not self.sections:
            return pref.log_prob(y)
        ft = y.dtype.type if y.dtype.kind == "f" else float
        shape = np.maximum(1.0 - np.abs(y) / half, 0.0).astype(ft)
        with np.errstate(divide="ignore"):
            logp = np.log(shape) + ft(np.log(2.0 / self.lane_width))
        return np.maximum(logp, ft(pref.outside))

    def centre_profile(self, y0: float, heading0: float, steering0: float, speed: float, settle: float,
                       horizon: int) -> np.ndarray:
        """Steering rates (H,) [rad/s] that bring the lateral state (y0 [m], θ0, δ0 [rad]) to rest
        on the lane's centre in ``settle`` seconds, then hold: the least-norm sequence (the fewest
        Σ w², which is what the steering-rate preference scores) for the bicycle's step linearised at
        the speed [m/s] (floored at 1): y' = y + v dt θ, θ' = θ + v dt / L δ, δ' = δ + w dt."""
        v = max(float(speed), 1.0)
        n = int(np.clip(round(settle / self.dt), 3, horizon))
        a = np.array([[1.0, v * self.dt, 0.0], [0.0, 1.0, v * self.dt / WHEELBASE], [0.0, 0.0, 1.0]])
        b = np.array([0.0, 0.0, self.dt])
        powers = [np.eye(3)]
        for _ in range(n):
            powers.append(a @ powers[-1])
        reach = np.stack([powers[n - 1 - k] @ b for k in range(n)], axis=1)  # (3, n): state at n per unit w_k
        target = -powers[n] @ np.array([y0, heading0, steering0])
        out = np.zeros(horizon)
        out[:n] = reach.T @ np.linalg.solve(reach @ reach.T, target)
        return out

    def candidate_plans(self, particles: np.ndarray, branches: int, horizon: int) -> np.ndarray:
        """Structured candidates (C, B, H, 3), a prior over policies (pymdp's habit): steering held, or
        back to the lane centre from the belief's mean in each of CENTRE_TIMES
        (:meth:`centre_profile`), with the speed held, returned towards the preferred one or eased off
        by SPEED_DROPS, and each gaze pattern: always on the road, always away, and time sharing in cycles of
        GAZE_LOOKS steps on and GAZE_AWAYS steps away, starting with a look or with a glance away
        (a plan that looks once and never again pays for the end of its horizon, which the next
        decisions would look at anyway).  CEM refines from the best of them and of its own samples."""
        mean = particles.mean(axis=0)
        lateral = np.stack([np.zeros(horizon)] + [self.centre_profile(mean[Y], mean[TH], mean[DL], mean[V], t, horizon)
                                                  for t in CENTRE_TIMES])
        steps = np.arange(horizon)
        v_pref = self.preferences.speed.mean
        lon = np.stack([np.zeros(horizon), np.full(horizon, np.clip((v_pref - mean[V]) / 2.0, -1.0, 1.0))]
                       + [np.where(steps * self.dt < 2.0, -drop / 2.0, 0.0) for drop in SPEED_DROPS])  # ease off over 2 s
        gazes = [np.ones(horizon, dtype=bool), np.zeros(horizon, dtype=bool)]
        for on in GAZE_LOOKS:  # time sharing: on for `on` steps, away for `away`, repeated, looking first or last
            for away in GAZE_AWAYS:
                cycle = steps % (on + away)
                gazes += [cycle < on, cycle >= away]
        gaze = np.array(gazes, dtype=float)
        nl, na, ng = len(lateral), len(lon), len(gaze)
        out = np.empty((nl, na, ng, horizon, 3))
        out[..., 0] = lon[None, :, None, :]
        out[..., 1] = lateral[:, None, None, :]
        out[..., 2] = gaze[None, None, :, :]
        out = out.reshape(nl * na * ng, horizon, 3)
        plans = np.clip(out, self.action_space.low, self.action_space.high)
        return np.repeat(plans[:, None], branches, axis=1)

    def rollout(self, particles: np.ndarray, plans: np.ndarray, rng: np.random.Generator) -> Rollout:
        """The plans' consequences in the configured form: (P, D) particles, (M, H, 3) plans."""
        if self.prediction == "belief":
            return self.belief_rollout(particles, plans)
        return self.particle_rollout(particles, plans, rng)

    def lane_values(self, mean_y: np.ndarray, var_y: np.ndarray, on_road: np.ndarray, half=None) -> np.ndarray:
        """Lane keeping plus lane exit per step for a Gaussian lateral position.

        mean_y, var_y: (M, H) [m, m²]; on_road: (M, H); half: (M, H) the lane's half width at each
        step [m] (None: ``world.lane_width`` / 2).  Lane keeping is E log P(y) by Gauss-Hermite
        quadrature, in closed form for the Gaussian preference (at every step, or at on-road steps
        only); lane exit the probability of |y| > W/2 times its penalty.  The Gaussian's values
        have a compiled twin (:func:`aif_traffic.models.timesharing_kernel.lane_values`).
        Returns (M, H).
        """
        pref = self.preferences
        half = self.half_width if half is None else half
        if self.compiled and self.lane_shape == "gaussian":
            return timesharing_kernel.lane_values(
                np.ascontiguousarray(mean_y, dtype=float), np.ascontiguousarray(var_y, dtype=float),
                np.ascontiguousarray(on_road, dtype=bool), np.ascontiguousarray(np.broadcast_to(half, mean_y.shape), dtype=float),
                self.spread, self.lane_keeping_constant, self.scored_always, pref.lane_exit.penalty)
        var_y = np.maximum(var_y, 0.0)
        sd = np.sqrt(var_y)
        if self.lane_shape == "gaussian":  # E log N(y; 0, s²) in closed form: -(μ² + σ²) / 2s² + const
            keep = -0.5 * (mean_y * mean_y + var_y) / (2.0 * self.spread * half) ** 2 + self.lane_keeping_constant
        else:
            nodes = mean_y[..., None] + sd[..., None] * _NODES  # (M, H, n)
            keep = self.lane_keeping(nodes, half if np.ndim(half) == 0 else half[..., None]) @ _NODE_WEIGHTS
        if not self.scored_always:
            keep = np.where(on_road, keep, 0.0)
        sd = np.maximum(sd, 1e-9)
        exit_p = ndtr((-half - mean_y) / sd) + ndtr((mean_y - half) / sd)
        return keep + exit_p * pref.lane_exit.penalty

    def lateral_covariance(self, particles: np.ndarray) -> np.ndarray:
        """(3, 3) covariance of the particles' (y, θ, δ) (zeros for one particle), computed once
        for the particles of a decision: its CEM iterations roll the same particles out."""
        cached = self._lateral_cov
        if cached is not None and cached[0].shape == particles.shape and np.array_equal(cached[0], particles):
            return cached[1]
        lateral = particles[:, [Y, TH, DL]]
        cov = np.cov(lateral, rowvar=False, bias=True) if particles.shape[0] > 1 else np.zeros((3, 3))
        self._lateral_cov = (particles.copy(), cov)
        return cov

    def belief_rollout(self, particles: np.ndarray, plans: np.ndarray) -> Rollout:
        """The plan's mean path with the driver's predicted belief spread along it.

        The mean path is the bicycle from the particles' mean under the plan's commands; the spread
        is :func:`belief_course` from the particles' (y, θ, δ) covariance.  Returns a Rollout with
        log_preference (M, 1, H) and epistemic (M, H) [nats].
        """
        m, h, _ = plans.shape
        a_cmd, w_cmd = plans[:, :, 0], plans[:, :, 1]
        mean = particles.mean(axis=0)
        walk = self.speeds(np.full((m, 1), mean[V]), a_cmd)  # (M, 1, H + 1)
        entering, speeds = walk[..., :-1], walk[..., 1:]
        accs = (speeds - entering) / self.dt
        ys, ths = self.lateral_paths(mean[None], plans, entering, np.zeros((h, 1)))  # (H, M, 1)
        half = self.half_width_at(self.along_paths(mean[None], ths, entering)[:, :, 0].T) if self.sections else None
        cov = self.lateral_covariance(particles)
        on_road = plans[:, :, 2] >= 0.5
        if self.compiled:
            var_y, info = glance_kernel.belief_course(
                np.ascontiguousarray(cov), np.ascontiguousarray(entering[:, 0, :], dtype=float), on_road,
                float(mean[K]), self.noise**2, float(self.glance_floor[0]), float(self.glance_floor[1]),
                float(self.acquisition), self.dt, WHEELBASE)
        else:
            var_y, info = belief_course(cov, entering[:, 0, :], on_road, float(mean[K]), self.noise**2,
                                        self.glance_floor, self.acquisition, self.dt, WHEELBASE)
        pref = self.preferences
        log_pref = (pref.speed.log_prob(speeds) + pref.acceleration.log_prob(accs)
                    + (pref.steering_rate.log_prob(w_cmd) + pref.gaze.log_prob(on_road)
                       + self.lane_values(ys[:, :, 0].T.astype(float), var_y, on_road, half))[:, None, :])
        return Rollout(log_preference=log_pref, epistemic=info)

    def particle_rollout(self, particles: np.ndarray, plans: np.ndarray, rng: np.random.Generator) -> Rollout:
        """Stochastic rollouts (the steering noise).  particles: (P, D); plans: (M, H, 3).

        Speed and acceleration do not depend on the noise: when the particles agree on the speed
        (it is always observed) they are rolled out once per plan, shape (M, 1, H).
        """
        m, h, _ = plans.shape
        p = particles.shape[0]
        a_cmd, w_cmd = plans[:, :, 0], plans[:, :, 1]  # (M, H)
        v0 = particles[:, V]
        v0 = np.full((m, 1), v0[0]) if np.all(v0 == v0[0]) else np.broadcast_to(v0, (m, p))
        walk = self.speeds(v0, a_cmd)  # (M, 1|P, H + 1)
        entering, speeds = walk[..., :-1], walk[..., 1:]
        accs = (speeds - entering) / self.dt
        # common random numbers: every plan meets the same disturbances, so plans are compared on
        # their own merits rather than on their luck (each rollout is still a sample of the model)
        noise = self.noise * rng.standard_normal((h, p))
        ys, ths = self.lateral_paths(particles, plans, entering, noise)  # (H, M, P)
        on_road = plans[:, :, 2] >= 0.5  # (M, H)
        pref = self.preferences
        per_plan = (  # (M, 1|P, H)
            pref.speed.log_prob(speeds) + pref.acceleration.log_prob(accs)
            + (pref.steering_rate.log_prob(w_cmd) + pref.gaze.log_prob(on_road))[:, None, :]
        )
        # lane keeping is a preference over the observed position: only at on-road steps.  The
        # planning particles of this stochastic model are equally weighted (systematic draws, never
        # merged), so per-particle preferences are averaged here: log_preference is (M, 1, H).
        looks = np.flatnonzero(on_road.T)  # on-road (step, plan) pairs, flat over (H, M)
        seen_y = ys.reshape(h * m, p)[looks]  # (G, P)
        # the lane's half width at each (step, plan, particle): a float for a lane of one width
        half = self.half_width_at(self.along_paths(particles, ths, entering)) if self.sections else self.half_width
        flat_half = half if np.ndim(half) == 0 else np.broadcast_to(half, ys.shape).reshape(h * m, p)
        lane = np.zeros(h * m)
        if self.scored_always:  # a preference over the lateral position: every step, seen or not
            lane[:] = self.lane_keeping(ys.reshape(h * m, p), flat_half).mean(axis=-1)
        else:
            lane[looks] = self.lane_keeping(seen_y, flat_half if np.ndim(half) == 0 else flat_half[looks]).mean(axis=-1)
        exits = (np.count_nonzero(ys > half, axis=-1)  # share of particles off the lane
                 + np.count_nonzero(ys < -half, axis=-1)) / p
        lane = lane.reshape(h, m) + exits * pref.lane_exit.penalty
        log_pref = per_plan + lane.T[:, None, :]  # (M, 1, H)
        epistemic = np.zeros(h * m)
        if looks.size:
            epistemic[looks] = self.information(seen_y, ths.reshape(h * m, p)[looks])
        epistemic = epistemic.reshape(h, m)
        return Rollout(log_preference=log_pref, epistemic=epistemic.T)
