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

On SUMO the world also gives the driver what its road holds (read from each observation by
:meth:`OcclusionModel.read_road`): the walls of the net's building polygons near the route
(``Observation.walls``, road frame), which block the line of sight to a site as an occluder does
(in the compiled kernel and its numpy twin alike), and the route's traffic lights ahead
(``Observation.stop_lines``).  A red light stops the driver while it can still stop before the
line at the braking bound, an amber one while it can at half the bound
(:func:`aif_traffic.models.stop_lines.must_stop`, the traffic model's rule); the nearest such
line is then a line its front must stay ``STOP_MARGIN`` behind: the first step of a rollout at
which the ego's front is beyond that costs the conflict penalty, graded by the speed then and
spared for lateness as the graded conflict cost is (under either conflict cost: without a slope,
CEM's samples, which all pass a line 1 m ahead, would be ranked by speed alone), and the
candidate plans stop there.
A green light, or none, costs nothing: the driver goes on.
"""

from __future__ import annotations

import logging
from dataclasses import dataclass

import numpy as np

from aif_traffic import geometry
from aif_traffic.agent.model import ActionSpace, Rollout
from aif_traffic.agent.preferences import Absolute, Gaussian, GradedConflict, Triangular
from aif_traffic.compiled import use_compiled
from aif_traffic.kinematics import step_point_mass
from aif_traffic.models.occlusion_kernel import box_constants, occlusion_paths
from aif_traffic.models.stop_lines import must_stop
from aif_traffic.records import Action, Observation
from aif_traffic.scenario import DT, EGO_LENGTH, EGO_WIDTH, Scenario

log = logging.getLogger(__name__)

EGO_COLUMNS = 6
SITE_COLUMNS = 3
OCCLUDER_CLEARANCE = 0.15  # [m] the safe driver's footprint margin around parked vehicles (each side)
PEDESTRIAN_SIZE = 0.6  # [m] a pedestrian's body in the driver's model (highway-env's is 0.6 x 0.6)
STOP_MARGIN = 1.0  # [m] the ego's front stays this far behind a stop line it stops at (the traffic model's clearance)
WALL_MARGIN = 1.0  # [m] walls farther than this outside the box of every sight line of a rollout are left out of it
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
        # the safe driver keeps a small clearance from parked vehicles (the paper's point mass: none)
        clearance = OCCLUDER_CLEARANCE if pref.conflict_cost == "graded" else 0.0
        self.footprint = (EGO_LENGTH + 2.0 * clearance, EGO_WIDTH + 2.0 * clearance)
        self._frame, self._foot = box_constants(self.boxes, *self.footprint)
        self.compiled = use_compiled(pl.compiled)
        self.sites = np.array([[s.x, s.y] for s in w.pedestrian_sites], dtype=float).reshape(-1, 2)
        self.n_sites = self.sites.shape[0]
        self.half_width = w.lane_width / 2.0
        self.reach = pref.conflict_reach
        self.clear_margin = w.pedestrian.clear_margin
        self.prior = scenario.belief.p_pedestrian
        self.null = pl.kde_null
        self.ego_start = scenario.ego
        self.walls = np.zeros((0, 4))  # (W, 4) [m] walls that block sight (Observation.walls), road frame
        self.stop_line = np.inf  # [m] road x the ego's front must not pass, before a stop line it stops at (inf: none)
        self.preferences = OcclusionPreferences(
            speed=Gaussian(pref.speed.mean, pref.speed.std),
            acceleration=Gaussian(pref.acceleration.mean, pref.acceleration.std),
            lane_keeping=Triangular(-self.half_width, self.half_width, 0.0),
            conflict=Absolute(pref.conflict),
            lane_exit=Absolute(pref.lane_exit),
        )
        self.graded = None if pref.conflict_cost == "event" else GradedConflict(
            pref.conflict, pref.conflict_floor, pref.conflict_speed, pref.conflict_lateness)
        # a red stop line's cost is always graded (stop_line_log_prob)
        self.line_cost = GradedConflict(pref.conflict, pref.conflict_floor, pref.conflict_speed, pref.conflict_lateness)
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
        """The ego's state and the pedestrians seen, from the observation (and the road's walls and
        the stop line to stop at: :meth:`read_road`)."""
        self.read_road(obs)
        out = particles.copy()
        out[:, :EGO_COLUMNS] = [obs.x, obs.vx, obs.ax, obs.y, obs.vy, obs.ay]
        for k in range(self.n_sites):
            if obs.ped_observed[k] and obs.ped_present[k] and np.all(np.isfinite(obs.ped_position[k])):
                _, cx, cy = self._site_cols(k)
                out[:, cx], out[:, cy] = obs.ped_position[k]
        return out

    def read_road(self, obs: Observation) -> None:
        """The walls that block sight (``obs.walls``) and where the ego's front must stay behind
        (``self.stop_line``; inf: nowhere): ``STOP_MARGIN`` before the nearest stop line ahead that
        stops the ego (``obs.stop_lines`` [x, state]; :func:`must_stop` with the ego's front, its
        speed and the braking bound), or the line itself once the front is nearer than that."""
        self.walls = np.ascontiguousarray(obs.walls, dtype=float).reshape(-1, 4)
        front, brake = obs.x + EGO_LENGTH / 2.0, -self.action_space.low[0]
        lines = [float(line) for line, state in np.asarray(obs.stop_lines, dtype=float).reshape(-1, 2)
                 if must_stop(float(line) - front, obs.vx, float(state), brake)]
        line = min(lines) if lines else np.inf
        self.stop_line = line - STOP_MARGIN if front <= line - STOP_MARGIN else line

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
        visible = self.in_sight(eye[..., None, :], pos, self.walls)  # (..., P, K)
        return self.observations(visible, present, pos, conflict)

    def in_sight(self, eye: np.ndarray, target: np.ndarray, walls: np.ndarray) -> np.ndarray:
        """Line of sight past the occluders and ``walls`` (W, 4): eye, target broadcastable (..., 2)
        -> (...) bool."""
        visible = geometry.line_of_sight(eye, target, self.boxes)
        if walls.shape[0]:
            visible = visible & ~geometry.segments_cross_walls(eye, target, walls)
        return visible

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
        """Whether the ego's footprint (EGO_LENGTH x EGO_WIDTH, plus ``OCCLUDER_CLEARANCE`` each side
        with the graded cost; aligned with the road: a point mass does not yaw) at (x, y) overlaps
        any occluder.  Broadcast arrays -> bool of their shape."""
        if self.boxes.shape[0] == 0:
            return np.zeros(np.broadcast_shapes(np.shape(x), np.shape(y)), dtype=bool)
        return geometry.footprints_overlap_boxes(x, y, *self.footprint, self.boxes).any(axis=-1)

    def rollout(self, particles: np.ndarray, plans: np.ndarray, rng: np.random.Generator) -> Rollout:
        """Deterministic rollouts.  particles: (P, D); plans: (M, H, 2) open-loop, or (M, B, H, 2)
        contingency policies (:meth:`group_paths`: particle p follows branch min(p, B - 1) once the
        driver can tell it apart from the others; before that its group's branch).

        The ego paths, lines of sight, conflicts and occluder contacts come from the compiled
        kernel (:mod:`aif_traffic.models.occlusion_kernel`) or, with ``planner.compiled = false`` or
        without numba, from :meth:`paths` (whole-array numpy); preferences and observations are
        then evaluated on whole (plans, particles, horizon) arrays.  For contingency policies the
        rollout also gives each particle's group per step and the accelerations it was given
        (``Rollout.groups``, ``Rollout.applied``).
        """
        contingent = plans.ndim == 4
        tree = plans if contingent else plans[:, None]
        p_count = particles.shape[0]
        branch_of = np.minimum(np.arange(p_count), tree.shape[1] - 1)
        present, pos = self.ped_state(particles)
        in_path = present & ~geometry.pedestrian_cleared(self.sites[:, 1], pos[..., 1], self.half_width, self.clear_margin)
        walls = self.walls_in_reach(particles, tree, pos)
        if self.compiled:
            ego = [np.ascontiguousarray(particles[:, c]) for c in (X, VX, Y, VY)]
            xs, vxs, axs, ys, vys, obs, conflict, hits, groups, applied = occlusion_paths(
                *ego, np.ascontiguousarray(tree, dtype=float), branch_of, self.dt, np.ascontiguousarray(pos), present,
                in_path, float(self.null), self._frame, self._foot, self.reach, self.footprint[0] / 2.0,
                self.footprint[1] / 2.0, walls)
        else:
            xs, vxs, axs, ys, vys, obs, conflict, hits, groups, applied = self.paths(
                particles, tree, branch_of, present, pos, in_path, walls)
        m, p, _ = xs.shape
        before = np.logical_or.accumulate(conflict, axis=2)
        event = conflict & ~np.concatenate([np.zeros((m, p, 1), dtype=bool), before[:, :, :-1]], axis=2)
        ay = applied[..., 1] if contingent else plans[:, None, :, 1]  # (M, P|1, H)
        pref = self.preferences
        speed = np.hypot(vxs, vys)
        log_pref = (
            pref.speed.log_prob(speed)
            + pref.acceleration.log_prob(axs)
            + pref.acceleration.log_prob(ay)
            + pref.lane_keeping.log_prob(ys)
            + pref.lane_exit.log_prob(np.abs(ys) > self.half_width)
            + self._conflict_log_prob(event, conflict, particles, speed)
        )
        log_pref = log_pref + pref.conflict.log_prob(hits)
        if np.isfinite(self.stop_line):
            log_pref = log_pref + self.stop_line_log_prob(xs, particles, speed)
        if self.graded is not None:  # touching a pedestrian is never graded: the full penalty, once
            touch = self.pedestrian_contact(particles, xs, ys, pos, in_path)
            first = touch & ~np.concatenate([np.zeros((m, p, 1), dtype=bool),
                                             np.logical_or.accumulate(touch, axis=2)[:, :, :-1]], axis=2)
            log_pref = log_pref + pref.conflict.log_prob(first)
        if not contingent:
            return Rollout(log_preference=log_pref, observations=obs)
        return Rollout(log_preference=log_pref, observations=obs, groups=groups, applied=applied[:, : tree.shape[1]])

    def _conflict_log_prob(self, event: np.ndarray, conflict: np.ndarray, particles: np.ndarray,
                           speed: np.ndarray) -> np.ndarray:
        """log P(o^C) of the first conflict of each rollout: (M, P, H) event and conflict masks,
        speeds after each step.

        ``event``: the paper's fixed penalty.  ``graded``: the penalty scaled by the kinetic energy
        of the conflict — the highest speed the ego has in it: its speed entering it (unless the
        rollout starts inside it, where no plan can change that) and its speed after every step it
        stays in it, relative to ``conflict_speed``, floored at ``conflict_floor`` — and spared a
        share ``conflict_lateness`` · τ/H for a later one (:class:`GradedConflict`).  Counting the
        speed while in the conflict matters once a pedestrian is already near: every plan then
        conflicts at its first step, and only braking through the conflict scores better."""
        if self.graded is None:
            return self.preferences.conflict.log_prob(event)
        m, p, h = event.shape
        entering = np.concatenate([np.zeros((m, p, 1)), speed[:, :, :-1]], axis=2)  # 0 at the first step
        worst = np.maximum(np.where(event, entering, 0.0), np.where(conflict, speed, 0.0)).max(axis=2, keepdims=True)
        return self.graded.log_prob(event, worst, np.arange(h) / h)

    def stop_line_log_prob(self, xs: np.ndarray, particles: np.ndarray, speed: np.ndarray) -> np.ndarray:
        """log P of passing ``self.stop_line`` (before a red light): ego centres xs and speeds after each
        step (M, P, H), particles (P, D) -> (M, P, H): the conflict penalty at the first step whose
        end has the ego's front beyond the line, scaled by the higher of the speeds entering and
        leaving that step and spared for lateness (:class:`GradedConflict` with the scenario's
        ``conflict_floor``, ``conflict_speed`` and ``conflict_lateness``, whatever
        ``conflict_cost`` says: braking harder towards the line always scores better, so CEM
        finds the stop without candidate plans too), and 0 elsewhere."""
        m, p, h = xs.shape
        over = xs + EGO_LENGTH / 2.0 > self.stop_line
        first = over & ~np.concatenate([np.zeros((m, p, 1), dtype=bool), over[:, :, :-1]], axis=2)
        start = np.hypot(particles[:, VX], particles[:, VY])[None, :, None]
        entering = np.concatenate([np.broadcast_to(start, (m, p, 1)), speed[:, :, :-1]], axis=2)
        return self.line_cost.log_prob(first, np.maximum(entering, speed), np.arange(h) / h)

    def walls_in_reach(self, particles: np.ndarray, plans: np.ndarray, pos: np.ndarray) -> np.ndarray:
        """The walls (W', 4) that may cross a sight line of a rollout: those whose box comes within
        ``WALL_MARGIN`` of the box holding every eye position the plans (..., H, 2) can reach from
        the particles' ego states (the forward speed never below 0) and every target ``pos`` (P, K,
        2).  A wall outside it crosses no sight line: the rollout sees what it would with all."""
        if not self.walls.shape[0] or not self.n_sites:
            return np.zeros((0, 4))
        t = plans.shape[-2] * self.dt
        a_hi = max(float(np.max(plans[..., 0])), 0.0)
        a_lat = float(np.max(np.abs(plans[..., 1])))
        x0, vx0, y0, vy0 = (particles[:, c] for c in (X, VX, Y, VY))
        lat = np.abs(vy0) * t + 0.5 * a_lat * t * t
        lo = np.array([min(x0.min(), pos[..., 0].min()), min((y0 - lat).min(), pos[..., 1].min())]) - WALL_MARGIN
        hi = np.array([max((x0 + np.maximum(vx0, 0.0) * t + 0.5 * a_hi * t * t).max(), pos[..., 0].max()),
                       max((y0 + lat).max(), pos[..., 1].max())]) + WALL_MARGIN
        w = self.walls
        keep = ((np.maximum(w[:, 0], w[:, 2]) >= lo[0]) & (np.minimum(w[:, 0], w[:, 2]) <= hi[0])
                & (np.maximum(w[:, 1], w[:, 3]) >= lo[1]) & (np.minimum(w[:, 1], w[:, 3]) <= hi[1]))
        return np.ascontiguousarray(w[keep])

    def pedestrian_contact(self, particles: np.ndarray, xs: np.ndarray, ys: np.ndarray, pos: np.ndarray,
                           in_path: np.ndarray) -> np.ndarray:
        """Whether the ego's body would touch a pedestrian still in its path during each step:
        (M, P, H) bool.  Ego paths xs, ys (M, P, H); pos (P, K, 2); in_path (P, K).  The body is
        swept along x over the step; the pedestrian is a ``PEDESTRIAN_SIZE`` square where the driver
        last saw it (or at its site).  With the graded cost the conflict zone (``conflict_reach``)
        is a margin whose cost falls with speed; this is the contact itself."""
        m, p, h = xs.shape
        x_prev = np.concatenate([np.broadcast_to(particles[None, :, X, None], (m, p, 1)), xs[:, :, :-1]], axis=2)
        px, py = pos[None, :, None, :, 0], pos[None, :, None, :, 1]  # (1, P, 1, K)
        rx, ry = EGO_LENGTH / 2.0 + PEDESTRIAN_SIZE / 2.0, EGO_WIDTH / 2.0 + PEDESTRIAN_SIZE / 2.0
        along = (px > x_prev[..., None] - rx) & (px < xs[..., None] + rx)
        across = np.abs(py - ys[..., None]) < ry
        return np.any(along & across & in_path[None, :, None, :], axis=-1)

    def paths(self, particles: np.ndarray, plans: np.ndarray, branch_of: np.ndarray, present: np.ndarray,
              pos: np.ndarray, in_path: np.ndarray, walls: np.ndarray | None = None):
        """The pure-numpy reference of the compiled kernel (step by step over the horizon, whole
        arrays over plans and particles).  plans: (M, B, H, 2); branch_of: (P,); walls: (W, 4)
        that block sight besides the occluders (None: none).

        Returns ego paths (M, P, H) x 5, observations (M, P, H, 3K + 1), conflict and hits
        (M, P, H), groups (M, P, H) and applied accelerations (M, P, H, 2) (:meth:`group_paths`)."""
        m, _, h, _ = plans.shape
        p = particles.shape[0]
        shape = (m, p, h)
        xs, vxs, axs, ys, vys = (np.empty(shape) for _ in range(5))
        conflict = np.empty(shape, dtype=bool)
        groups = np.empty(shape, dtype=np.int64)
        applied = np.empty((m, p, h, 2))
        obs = np.empty((m, p, h, 3 * self.n_sites + 1))
        x, vx, y, vy = (np.broadcast_to(particles[None, :, c], (m, p)) for c in (X, VX, Y, VY))
        rep = np.zeros((m, p), dtype=np.int64)
        rows = np.arange(m)[:, None]
        ped_x = pos[None, :, :, 0]  # (1, P, K)
        for t in range(h):
            groups[:, :, t] = rep
            action = plans[rows, branch_of[rep], t]  # (M, P, 2)
            applied[:, :, t] = action
            x_prev = x
            x, vx, ax, y, vy, _ = step_point_mass(x, vx, y, vy, action[..., 0], action[..., 1], self.dt)
            xs[:, :, t], vxs[:, :, t], axs[:, :, t], ys[:, :, t], vys[:, :, t] = x, vx, ax, y, vy
            near = (ped_x > x_prev[..., None] - self.reach) & (ped_x < x[..., None] + self.reach)  # swept over the step
            conflict[:, :, t] = np.any(near & in_path[None], axis=-1)
            eye = np.stack([x, y], axis=-1)[..., None, :]  # (M, P, 1, 2)
            visible = self.in_sight(eye, pos[None], np.zeros((0, 4)) if walls is None else walls)  # (M, P, K)
            obs[:, :, t] = self.observations(visible, present[None], pos[None], conflict[:, :, t])
            rep = self.group_paths(rep, obs[:, :, t])
        return xs, vxs, axs, ys, vys, obs, conflict, self.hits_occluder(xs, ys), groups, applied

    @staticmethod
    def group_paths(rep: np.ndarray, obs: np.ndarray) -> np.ndarray:
        """Split groups by what their members saw: (M, P) group (lowest member) and (M, P, d) the
        step's observations -> the groups after it.  Two particles stay together while every
        observation so far has been the same for both: the driver cannot act differently on them
        (a contingency policy's branches share their actions until then)."""
        same = (rep[:, :, None] == rep[:, None, :]) & np.all(obs[:, :, None, :] == obs[:, None, :, :], axis=-1)
        return np.argmax(same, axis=-1)  # the lowest index it is still indistinguishable from

    # -- policies the driver considers first ----------------------------------------------------
    def hypotheses(self, particles: np.ndarray) -> np.ndarray:
        """The discrete hypotheses the particles stand for: (P, K) pedestrian contexts I_k."""
        return particles[:, [self._site_cols(k)[0] for k in range(self.n_sites)]].reshape(particles.shape[0], -1)

    def candidate_plans(self, particles: np.ndarray, branches: int, horizon: int) -> np.ndarray:
        """Structured candidate policies (a prior over policies, pymdp's habit E): (C, B, H, 2).

        Per hypothesis (branch b serves particle b; the last branch the rest) the conflict zone
        ahead is where its centre must stay behind: the nearest pedestrian in path minus ``reach``.
        A hypothesis without one gets a free profile (hold the speed, or return to the preferred
        speed); one with a zone a stop before it (:meth:`stop_profile` with 100, 80 and 60 % of the
        distance) or an emergency stop.  Every free/stop pairing is a candidate, and so is every
        branch stopping for the nearest zone of any hypothesis (the precautionary plans).  Lateral
        accelerations are 0: CEM's samples and the warm start explore the lateral.  A stop line the
        ego must stop at (:meth:`read_road`) is a zone of every hypothesis: its front stays behind
        ``self.stop_line``."""
        x0, v0 = float(particles[0, X]), float(particles[0, VX])
        present, pos = self.ped_state(particles)
        in_path = present & ~geometry.pedestrian_cleared(self.sites[:, 1], pos[..., 1], self.half_width, self.clear_margin)
        ahead = np.where(in_path & (pos[..., 0] + self.reach > x0), pos[..., 0] - self.reach - x0, np.inf)
        zone = ahead.min(axis=1) if self.n_sites else np.full(particles.shape[0], np.inf)  # (P,)
        if np.isfinite(self.stop_line):
            zone = np.minimum(zone, max(self.stop_line - EGO_LENGTH / 2.0 - x0, 0.0))
        low = self.action_space.low[0]
        free = [np.zeros(horizon), self.track_profile(v0, horizon)]
        stop = lambda d: [self.stop_profile(v0, f * d, horizon) for f in (1.0, 0.8, 0.6)] + [  # noqa: E731
            self.stop_profile(v0, 0.0, horizon, low)]
        zones = [zone[min(b, particles.shape[0] - 1)] if b < branches - 1 else zone[b:].min()
                 for b in range(branches)]
        out = []
        for f in free:
            options = [stop(z) if np.isfinite(z) else [f] for z in zones]
            for i in range(max(len(o) for o in options)):
                out.append([o[min(i, len(o) - 1)] for o in options])
        nearest = min(zones)
        if np.isfinite(nearest):
            out += [[s] * branches for s in stop(nearest)]
        lon = np.array(out)  # (C, B, H)
        _, first = np.unique(lon.reshape(lon.shape[0], -1), axis=0, return_index=True)
        lon = lon[np.sort(first)]  # each distinct plan once, in the order made (copies would weigh in the first refit)
        return np.stack([lon, np.zeros_like(lon)], axis=-1)

    def stop_profile(self, v0: float, distance: float, horizon: int, rate: float | None = None) -> np.ndarray:
        """(H,) constant deceleration that stops the point mass within ``distance`` [m] (or at
        ``rate`` m/s^2), bounded by the action space, then 0."""
        low = self.action_space.low[0]
        a = rate if rate is not None else (-v0 * v0 / (2.0 * distance) if distance > 0.0 else low)
        a = float(np.clip(a, low, 0.0))
        steps = int(np.ceil(v0 / (-a * self.dt) - 1e-9)) if a < 0.0 else 0
        out = np.zeros(horizon)
        out[: min(steps, horizon)] = a
        return out

    def track_profile(self, v0: float, horizon: int) -> np.ndarray:
        """(H,) accelerations that bring the speed back to the preferred one at 1 m/s^2."""
        v, out = v0, np.zeros(horizon)
        target = self.preferences.speed.mean
        for t in range(horizon):
            out[t] = np.clip((target - v) / self.dt, -1.0, 1.0)
            v = max(v + out[t] * self.dt, 0.0)
        return out
