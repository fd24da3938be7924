"""Scenario 1 generative model: passing an occluder that may hide a pedestrian (Table 1).

State per particle (columns):
    0-5   ego point mass [x, vx, ax, y, vy, ay]  (m, m/s, m/s^2; road frame, y + left)
    6+3k  I_k   pedestrian context at site k (1 present, 0 not)
    7+3k  px_k  pedestrian position along the road [m] (the site until seen elsewhere)
    8+3k  py_k  pedestrian position across the road [m]
Observations: the ego kinematics exactly; per site o^I_k (in line of sight or not) and o^ped_k
(the pedestrian's position when a present pedestrian is seen, the null placeholder otherwise);
o^C, a conflict with any pedestrian.  Conflict: a present pedestrian that has not yet crossed the
ego's lane and an ego within ``safe_distance`` of it along x at any time during a step.  The
conflict preference scores the first such step of a rollout (an event: passing fast through
the zone earns nothing).  Lane exit, |y| > lane_width / 2, is scored at every step, and so is
(with the conflict penalty) the ego's footprint overlapping an occluder: the paper's point mass
could otherwise scrape a parked bus while its centre stays inside the lane.
"""

from __future__ import annotations

import logging
from dataclasses import dataclass

import numpy as np

from aif_traffic import geometry
from aif_traffic.agent.model import ActionSpace, Rollout
from aif_traffic.agent.preferences import Absolute, Gaussian, Triangular
from aif_traffic.compiled import use_compiled
from aif_traffic.kinematics import step_point_mass
from aif_traffic.models.occlusion_kernel import box_constants, occlusion_paths
from aif_traffic.records import Action, Observation
from aif_traffic.scenario import DT, EGO_LENGTH, EGO_WIDTH, Scenario

log = logging.getLogger(__name__)

EGO_COLUMNS = 6
SITE_COLUMNS = 3
X, VX, AX, Y, VY, AY = range(EGO_COLUMNS)


@dataclass(frozen=True)
class OcclusionPreferences:
    """Table 2: preference priors over observations."""

    speed: Gaussian
    acceleration: Gaussian
    lane_keeping: Triangular
    conflict: Absolute
    lane_exit: Absolute


class OcclusionModel:
    """The driver's model of Scenario 1 (any number of occluders and pedestrian sites)."""

    deterministic = True
    dt = DT

    def __init__(self, scenario: Scenario):
        w, pref, pl = scenario.world, scenario.preferences, scenario.planner
        self.scenario = scenario
        self.boxes = geometry.boxes_array([o.box() for o in w.occluders])
        self._frame, self._foot = box_constants(self.boxes, EGO_LENGTH, EGO_WIDTH)
        self.compiled = use_compiled(pl.compiled)
        self.sites = np.array([[s.x, s.y] for s in w.pedestrian_sites], dtype=float).reshape(-1, 2)
        self.n_sites = self.sites.shape[0]
        self.half_width = w.lane_width / 2.0
        self.safe_distance = pref.safe_distance
        self.clear_margin = w.pedestrian.clear_margin
        self.prior = scenario.belief.p_pedestrian
        self.null = pl.kde_null
        self.ego_start = scenario.ego
        self.preferences = OcclusionPreferences(
            speed=Gaussian(pref.speed.mean, pref.speed.std),
            acceleration=Gaussian(pref.acceleration.mean, pref.acceleration.std),
            lane_keeping=Triangular(-self.half_width, self.half_width, 0.0),
            conflict=Absolute(pref.conflict),
            lane_exit=Absolute(pref.lane_exit),
        )
        lat = pl.lateral_acceleration_bounds if scenario.ego.lateral else (0.0, 0.0)
        self.action_space = ActionSpace(
            names=("acceleration", "lateral_acceleration"),
            low=(pl.acceleration_bounds[0], lat[0]),
            high=(pl.acceleration_bounds[1], lat[1]),
            init_std=(pl.init_std, pl.lateral_init_std),
            categories=(0, 0),
        )

    @property
    def state_dim(self) -> int:
        return EGO_COLUMNS + SITE_COLUMNS * self.n_sites

    def _site_cols(self, k: int) -> tuple[int, int, int]:
        c = EGO_COLUMNS + SITE_COLUMNS * k
        return c, c + 1, c + 2

    # -- belief -------------------------------------------------------------------------------
    def initial_particles(self, n: int, rng: np.random.Generator) -> np.ndarray:
        """Ego at its start; I_k stratified so that exactly round(n p) particles hold a pedestrian
        at each site (independently across sites)."""
        p = np.zeros((n, self.state_dim))
        p[:, X], p[:, VX], p[:, Y] = self.ego_start.x, self.ego_start.speed, self.ego_start.y
        for k in range(self.n_sites):
            ci, cx, cy = self._site_cols(k)
            strata = (rng.random() + np.arange(n)) / n
            p[:, ci] = rng.permutation(strata < self.prior).astype(float)
            p[:, cx], p[:, cy] = self.sites[k]
        return p

    def propagate(self, particles: np.ndarray, action: np.ndarray, rng: np.random.Generator) -> np.ndarray:
        out = particles.copy()
        x, vx, ax, y, vy, ay = step_point_mass(
            particles[:, X], particles[:, VX], particles[:, Y], particles[:, VY], action[0], action[1], self.dt
        )
        out[:, X], out[:, VX], out[:, AX], out[:, Y], out[:, VY], out[:, AY] = x, vx, ax, y, vy, ay
        return out

    def condition(self, particles: np.ndarray, obs: Observation) -> np.ndarray:
        out = particles.copy()
        out[:, :EGO_COLUMNS] = [obs.x, obs.vx, obs.ax, obs.y, obs.vy, obs.ay]
        for k in range(self.n_sites):
            if obs.ped_observed[k] and obs.ped_present[k] and np.all(np.isfinite(obs.ped_position[k])):
                _, cx, cy = self._site_cols(k)
                out[:, cx], out[:, cy] = obs.ped_position[k]
        return out

    def log_likelihood(self, particles: np.ndarray, obs: Observation) -> np.ndarray:
        """0 for particles whose pedestrian contexts agree with every observed site, -inf otherwise."""
        ok = np.ones(particles.shape[0], dtype=bool)
        for k in range(self.n_sites):
            if obs.ped_observed[k]:
                ok &= particles[:, self._site_cols(k)[0]] == float(obs.ped_present[k])
        return np.where(ok, 0.0, -np.inf)

    def recover(self, particles: np.ndarray, obs: Observation) -> np.ndarray:
        """Overwrite the contexts of observed sites with what was seen."""
        out = self.condition(particles, obs)
        for k in range(self.n_sites):
            if obs.ped_observed[k]:
                out[:, self._site_cols(k)[0]] = float(obs.ped_present[k])
        return out

    def summary(self, particles: np.ndarray, weights: np.ndarray) -> dict[str, float]:
        out: dict[str, float] = {}
        probs = [min(1.0, max(0.0, float(weights @ particles[:, self._site_cols(k)[0]]))) for k in range(self.n_sites)]
        for k, p in enumerate(probs):
            out[f"p_pedestrian_{k}"] = p
        out["p_pedestrian"] = max(probs) if probs else 0.0
        y = particles[:, Y]
        m = weights @ y if np.ptp(y) > 0.0 else y[0]  # identical particles: exactly 0, not 1e-17
        out["y_std"] = float(np.sqrt(max(weights @ (y - m) ** 2, 0.0)))
        out["y_mean"] = float(m)
        return out

    def to_action(self, action: np.ndarray) -> Action:
        return Action(acceleration=float(action[0]), lateral_acceleration=float(action[1]))

    # -- the driver's view ----------------------------------------------------------------------
    def ped_state(self, particles: np.ndarray):
        """(present (P, K) bool, position (P, K, 2))."""
        cols = np.array([self._site_cols(k) for k in range(self.n_sites)]).reshape(-1, 3)
        present = particles[:, cols[:, 0]] > 0.5
        pos = np.stack([particles[:, cols[:, 1]], particles[:, cols[:, 2]]], axis=-1)
        return present, pos

    def observe_pedestrians(self, eye: np.ndarray, present: np.ndarray, pos: np.ndarray, conflict: np.ndarray):
        """Information-bearing observation vectors for eye positions.

        eye: (..., P, 2); present: (P, K); pos: (P, K, 2); conflict: (..., P) bool.
        Returns (..., P, 3K + 1) (:meth:`observations`).
        """
        visible = geometry.line_of_sight(eye[..., None, :], pos, self.boxes)  # (..., P, K)
        return self.observations(visible, present, pos, conflict)

    def observations(self, visible: np.ndarray, present: np.ndarray, pos: np.ndarray, conflict: np.ndarray):
        """visible: (..., K) site in line of sight; present (..., K) and pos (..., K, 2) broadcastable
        against it; conflict: (...).

        Returns (..., 3K + 1): per site (o^I, o^ped_x, o^ped_y), then o^C.  A pedestrian seen
        absent and a site not seen both give the null placeholder for o^ped; o^I tells them apart.
        """
        seen = visible & present
        px = np.where(seen, pos[..., 0], self.null)
        py = np.where(seen, pos[..., 1], self.null)
        per_site = np.stack([visible.astype(float), px, py], axis=-1)  # (..., K, 3)
        flat = per_site.reshape(*per_site.shape[:-2], 3 * self.n_sites)
        return np.concatenate([flat, conflict[..., None].astype(float)], axis=-1)

    def hits_occluder(self, x: np.ndarray, y: np.ndarray) -> np.ndarray:
        """Whether the ego's footprint (EGO_LENGTH x EGO_WIDTH, aligned with the road: a point mass
        does not yaw) at (x, y) overlaps any occluder.  Broadcast arrays -> bool of their shape."""
        if self.boxes.shape[0] == 0:
            return np.zeros(np.broadcast_shapes(np.shape(x), np.shape(y)), dtype=bool)
        return geometry.footprints_overlap_boxes(x, y, EGO_LENGTH, EGO_WIDTH, self.boxes).any(axis=-1)

    def rollout(self, particles: np.ndarray, plans: np.ndarray, rng: np.random.Generator) -> Rollout:
        """Deterministic rollouts.  particles: (P, D); plans: (M, H, 2).

        The ego paths, lines of sight, conflicts and occluder contacts come from the compiled
        kernel (:mod:`aif_traffic.models.occlusion_kernel`) or, with ``planner.compiled = false`` or
        without numba, from :meth:`paths` (whole-array numpy); preferences and observations are
        then evaluated on whole (plans, particles, horizon) arrays.
        """
        present, pos = self.ped_state(particles)
        in_path = present & ~geometry.pedestrian_cleared(self.sites[:, 1], pos[..., 1], self.half_width, self.clear_margin)
        if self.compiled:
            ego = [np.ascontiguousarray(particles[:, c]) for c in (X, VX, Y, VY)]
            xs, vxs, axs, ys, vys, obs, conflict, hits = occlusion_paths(
                *ego, np.ascontiguousarray(plans, dtype=float), self.dt, np.ascontiguousarray(pos), present, in_path,
                float(self.null), self._frame, self._foot, self.safe_distance, EGO_LENGTH / 2.0, EGO_WIDTH / 2.0)
        else:
            xs, vxs, axs, ys, vys, obs, conflict, hits = self.paths(particles, plans, present, pos, in_path)
        m, p, _ = xs.shape
        before = np.logical_or.accumulate(conflict, axis=2)
        event = conflict & ~np.concatenate([np.zeros((m, p, 1), dtype=bool), before[:, :, :-1]], axis=2)
        ay = plans[:, None, :, 1]  # (M, 1, H)
        pref = self.preferences
        log_pref = (
            pref.speed.log_prob(np.hypot(vxs, vys))
            + pref.acceleration.log_prob(axs)
            + pref.acceleration.log_prob(ay)
            + pref.lane_keeping.log_prob(ys)
            + pref.lane_exit.log_prob(np.abs(ys) > self.half_width)
            + pref.conflict.log_prob(event)
        )
        log_pref = log_pref + pref.conflict.log_prob(hits)
        return Rollout(log_preference=log_pref, observations=obs)

    def paths(self, particles: np.ndarray, plans: np.ndarray, present: np.ndarray, pos: np.ndarray, in_path: np.ndarray):
        """The pure-numpy reference of the compiled kernel: ego paths (M, P, H) x 5, observations
        (M, P, H, 3K + 1), conflict and hits (M, P, H).  Only the point mass is integrated step by step."""
        m, h, _ = plans.shape
        p = particles.shape[0]
        shape = (m, p, h)
        xs, vxs, axs, ys, vys = (np.empty(shape) for _ in range(5))
        x, vx, y, vy = (particles[None, :, c] for c in (X, VX, Y, VY))  # (1, P)
        for t in range(h):
            x, vx, ax, y, vy, _ = step_point_mass(x, vx, y, vy, plans[:, None, t, 0], plans[:, None, t, 1], self.dt)
            xs[:, :, t], vxs[:, :, t], axs[:, :, t], ys[:, :, t], vys[:, :, t] = x, vx, ax, y, vy
        x_prev = np.concatenate([np.broadcast_to(particles[None, :, X, None], (m, p, 1)), xs[:, :, :-1]], axis=2)
        ped_x = pos[None, :, None, :, 0]  # (1, P, 1, K)
        d = self.safe_distance
        near = (ped_x > x_prev[..., None] - d) & (ped_x < xs[..., None] + d)  # swept over the step
        conflict = np.any(near & in_path[None, :, None, :], axis=-1)  # (M, P, H)
        eye = np.stack([xs, ys], axis=-1)[..., None, :]  # (M, P, H, 1, 2)
        visible = geometry.line_of_sight(eye, pos[None, :, None], self.boxes)  # (M, P, H, K)
        obs = self.observations(visible, present[:, None], pos[:, None], conflict)
        return xs, vxs, axs, ys, vys, obs, conflict, self.hits_occluder(xs, ys)
