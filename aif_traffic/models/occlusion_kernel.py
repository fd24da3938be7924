"""Compiled rollout of the Scenario 1 point mass with line of sight, conflict and footprint tests.

One fused loop over (plan, particle, step) that computes what :meth:`OcclusionModel.rollout_paths`
computes with whole-array numpy operations: the same point mass (:func:`kinematics.step_point_mass`),
the same Liang-Barsky line of sight (:func:`geometry.segments_cross_boxes`), the same segment-wall
crossing (:func:`geometry.segments_cross_walls`, the walls of buildings) and the same separating-axis
footprint test (:func:`geometry.footprints_overlap_boxes`), operation for operation, so the two agree
to the last bit (tests compare them).  Box constants come from :func:`box_constants`.
"""

from __future__ import annotations

import numpy as np

from aif_traffic import geometry
from aif_traffic.compiled import kernel

_PARALLEL_EPS = geometry._PARALLEL_EPS


def box_constants(boxes: np.ndarray, ego_length: float, ego_width: float) -> tuple[np.ndarray, np.ndarray]:
    """Per-box constants of the two tests.

    Returns frame (B, 6): centre x, y, cos, sin of the heading, half length, half width (line of
    sight); footprint (B, 12): corner extents x min/max, y min/max, centre x, y, then per box axis
    its unit vector and the half extents of box plus footprint along it (overlap).
    """
    b = geometry.boxes_array(boxes)
    c, s = np.cos(b[:, 4]), np.sin(b[:, 4])
    frame = np.stack([b[:, 0], b[:, 1], c, s, b[:, 2] / 2.0, b[:, 3] / 2.0], axis=1)
    corners = geometry.box_corners(b)
    hl, hw = ego_length / 2.0, ego_width / 2.0
    ac, as_ = np.abs(c), np.abs(s)
    foot = np.stack([
        corners[..., 0].min(-1), corners[..., 0].max(-1), corners[..., 1].min(-1), corners[..., 1].max(-1),
        b[:, 0], b[:, 1],
        c, s, b[:, 2] / 2.0 + (hl * ac + hw * as_),
        -s, c, b[:, 3] / 2.0 + (hl * as_ + hw * ac),
    ], axis=1)
    return np.ascontiguousarray(frame.reshape(-1, 6)), np.ascontiguousarray(foot.reshape(-1, 12))


@kernel
def occlusion_paths(x0, vx0, y0, vy0, plans, branch_of, dt, targets, present, in_path, null, frame, foot, reach,
                    half_length, half_width, walls):
    """Ego paths and what they reveal, for open-loop or contingency policies.

    x0, vx0, y0, vy0: (P,) ego state per particle; plans: (M, B, H, 2) accelerations, one
    sequence per branch (B = 1: open loop); branch_of: (P,) the branch a particle follows once it
    is told apart from the others; targets: (P, K, 2) pedestrian positions; present: (P, K) a
    pedestrian at the site; in_path: (P, K) a present pedestrian not yet across; null: the
    placeholder of an unseen position; reach: a pedestrian in path closer than this along x to the
    ego's centre is a conflict; walls: (W, 4) [x0, y0, x1, y1] that block sight besides the boxes.
    Particles whose observations have agreed so far form a group and act alike: the group follows
    the branch of its lowest-index member (:meth:`OcclusionModel.group_paths` documents the rule).
    Returns xs, vxs, axs (realised), ys, vys (M, P, H); observations (M, P, H, 3K + 1) as
    :meth:`OcclusionModel.observations` forms them; conflict and hits (M, P, H): a pedestrian in
    path within ``reach`` along x during the step, and the ego's footprint overlapping an occluder;
    groups (M, P, H): the group (its lowest member) each particle acted in at each step; applied
    (M, P, H, 2): the accelerations each particle was given.
    """
    m_plans, horizon = plans.shape[0], plans.shape[2]
    n_part, n_sites, n_boxes, n_walls = targets.shape[0], targets.shape[1], frame.shape[0], walls.shape[0]
    n_obs = 3 * n_sites + 1
    shape = (m_plans, n_part, horizon)
    xs, vxs, axs, ys, vys = np.empty(shape), np.empty(shape), np.empty(shape), np.empty(shape), np.empty(shape)
    obs = np.empty((m_plans, n_part, horizon, n_obs))
    conflict = np.zeros(shape, dtype=np.bool_)
    hits = np.zeros(shape, dtype=np.bool_)
    groups = np.zeros(shape, dtype=np.int64)
    applied = np.empty((m_plans, n_part, horizon, 2))
    # the targets in each box's frame do not depend on the plan
    tb = np.empty((n_part, n_sites, n_boxes, 2))
    for p in range(n_part):
        for k in range(n_sites):
            for b in range(n_boxes):
                dx, dy = targets[p, k, 0] - frame[b, 0], targets[p, k, 1] - frame[b, 1]
                tb[p, k, b, 0] = dx * frame[b, 2] + dy * frame[b, 3]
                tb[p, k, b, 1] = -dx * frame[b, 3] + dy * frame[b, 2]
    xv, vxv, yv, vyv = np.empty(n_part), np.empty(n_part), np.empty(n_part), np.empty(n_part)
    rep, new_rep = np.zeros(n_part, dtype=np.int64), np.zeros(n_part, dtype=np.int64)
    for m in range(m_plans):
        for p in range(n_part):
            xv[p], vxv[p], yv[p], vyv[p] = x0[p], vx0[p], y0[p], vy0[p]
            rep[p] = 0
        for t in range(horizon):
            for p in range(n_part):
                groups[m, p, t] = rep[p]
                branch = branch_of[rep[p]]
                ax_cmd, ay_cmd = plans[m, branch, t, 0], plans[m, branch, t, 1]
                applied[m, p, t, 0], applied[m, p, t, 1] = ax_cmd, ay_cmd
                x_prev = xv[p]
                x, vx, ax_eff, y, vy = step_point_mass(xv[p], vxv[p], yv[p], vyv[p], ax_cmd, ay_cmd, dt)
                xv[p], vxv[p], yv[p], vyv[p] = x, vx, y, vy
                xs[m, p, t], vxs[m, p, t], axs[m, p, t], ys[m, p, t], vys[m, p, t] = x, vx, ax_eff, y, vy
                for k in range(n_sites):
                    px = targets[p, k, 0]
                    if in_path[p, k] and px > x_prev - reach and px < x + reach:
                        conflict[m, p, t] = True
                    seen = True
                    for b in range(n_boxes):
                        dx, dy = x - frame[b, 0], y - frame[b, 1]
                        a0 = dx * frame[b, 2] + dy * frame[b, 3]
                        a1 = -dx * frame[b, 3] + dy * frame[b, 2]
                        if slabs_cross(a0, a1, tb[p, k, b, 0] - a0, tb[p, k, b, 1] - a1, frame[b, 4], frame[b, 5]):
                            seen = False
                            break
                    if seen:
                        seen = not crosses_wall(x, y, targets[p, k, 0], targets[p, k, 1], walls, n_walls)
                    obs[m, p, t, 3 * k] = 1.0 if seen else 0.0
                    obs[m, p, t, 3 * k + 1] = px if seen and present[p, k] else null
                    obs[m, p, t, 3 * k + 2] = targets[p, k, 1] if seen and present[p, k] else null
                obs[m, p, t, 3 * n_sites] = 1.0 if conflict[m, p, t] else 0.0
                for b in range(n_boxes):
                    f = foot[b]
                    sep = x + half_length <= f[0] or x - half_length >= f[1] or y + half_width <= f[2] or y - half_width >= f[3]
                    sep = sep or abs((x - f[4]) * f[6] + (y - f[5]) * f[7]) >= f[8]
                    sep = sep or abs((x - f[4]) * f[9] + (y - f[5]) * f[10]) >= f[11]
                    if not sep:
                        hits[m, p, t] = True
                        break
            group_paths(rep, obs[m, :, t], new_rep)  # split groups whose members saw different things
    return xs, vxs, axs, ys, vys, obs, conflict, hits, groups, applied


@kernel
def slabs_cross(a0, a1, d0, d1, h0, h1):
    """The Liang-Barsky clip of :func:`geometry.segments_cross_boxes` in a box's frame, with the
    same operations: whether the segment from (a0, a1) along (d0, d1) [m] passes through the
    interior of the box of half extents (h0, h1) [m] about the origin."""
    t_enter, t_exit, inside = 0.0, 1.0, True
    for axis in range(2):
        pa = a0 if axis == 0 else a1
        da = d0 if axis == 0 else d1
        h = h0 if axis == 0 else h1
        if abs(da) < _PARALLEL_EPS:
            inside = inside and abs(pa) < h
        else:
            t1, t2 = (-h - pa) / da, (h - pa) / da
            t_enter = max(t_enter, min(t1, t2))
            t_exit = min(t_exit, max(t1, t2))
    return inside and t_enter < t_exit


@kernel
def crosses_wall(x, y, tx, ty, walls, n_walls):
    """Compiled scalar twin of :func:`geometry.segments_cross_walls`: whether the segment (x, y) ->
    (tx, ty) crosses any of the first ``n_walls`` walls (W, 4), with the same operations."""
    d0, d1 = tx - x, ty - y
    for w in range(n_walls):
        e0, e1 = walls[w, 2] - walls[w, 0], walls[w, 3] - walls[w, 1]
        r0, r1 = walls[w, 0] - x, walls[w, 1] - y
        denom = d0 * e1 - d1 * e0
        if abs(denom) > _PARALLEL_EPS:
            t = (r0 * e1 - r1 * e0) / denom
            u = (r0 * d1 - r1 * d0) / denom
            if t > 0.0 and t < 1.0 and u >= 0.0 and u <= 1.0:
                return True
    return False


@kernel
def group_paths(rep, obs_t, new_rep):
    """Compiled twin of :meth:`OcclusionModel.group_paths` for one plan at one step, in place:
    ``rep`` (P,) each particle's group (its lowest member) before the step's observation ``obs_t``
    (P, D); afterwards members of a group that saw different things are split (``new_rep`` (P,) is
    scratch space)."""
    n_part, n_obs = obs_t.shape
    for p in range(n_part):
        new_rep[p] = p
        for q in range(p):
            if rep[q] == rep[p]:
                same = True
                for d in range(n_obs):
                    if obs_t[p, d] != obs_t[q, d]:
                        same = False
                        break
                if same:
                    new_rep[p] = new_rep[q]
                    break
    for p in range(n_part):
        rep[p] = new_rep[p]


@kernel
def step_point_mass(x, vx, y, vy, ax, ay, dt):
    """Compiled scalar twin of :func:`kinematics.step_point_mass`: one step of the point mass
    whose forward speed does not go below 0.  Returns x, vx, the realised ax, y, vy."""
    vx_new = max(vx + ax * dt, 0.0)
    ax_eff = (vx_new - vx) / dt
    vy_new = vy + ay * dt
    return x + 0.5 * (vx + vx_new) * dt, vx_new, ax_eff, y + 0.5 * (vy + vy_new) * dt, vy_new
