"""Compiled twins of the traffic model's hot loops.

:func:`site_paths`, the contingency rollout of the ego past pedestrian sites: one fused loop over (plan, particle, step) computing what :meth:`TrafficModel.branched_paths`
computes with whole-array numpy operations on a straight road (the identity lane frame: s = x,
r = y): the same point mass (:func:`kinematics.step_point_mass`), the same Liang-Barsky line of sight
(:func:`geometry.segments_cross_boxes`) to each site's moving target and the same grouping rule
(:meth:`OcclusionModel.group_paths`), operation for operation, so the two agree to the last bit
(tests compare them).  Box constants come from :func:`occlusion_kernel.box_constants`.

:func:`pair_terms`, the ego's paths against the road users' (:meth:`TrafficModel._pair_terms`:
overlap, impact speed, clearance intrusion, headway gap), one loop over (plan, particle, step,
user).
"""

from __future__ import annotations

import numpy as np

from aif_traffic import geometry
from aif_traffic.compiled import kernel
from aif_traffic.models.occlusion_kernel import group_paths, step_point_mass

_PARALLEL_EPS = geometry._PARALLEL_EPS


@kernel
def site_paths(x0, vx0, y0, vy0, plans, branch_of, dt, targets, present, null, frame):
    """Ego paths under contingency policies and what they reveal of the sites.

    x0, vx0, y0, vy0: the ego's state (floats, road frame); plans: (M, B, H, 2) accelerations, one
    sequence per branch; branch_of: (P,) the branch a particle follows once it is told apart from
    the others; targets: (P, K, H, 2) [m] what the ego would look at after each step (the
    pedestrian where one is, else the site); present: (P, K) a pedestrian at the site; null: the
    placeholder of an unseen position; frame: (Bx, 6) box constants of the known occluders.
    Returns xs, vxs, axs (realised), ys, vys (M, P, H); observations (M, P, H, 3K) as
    :meth:`TrafficModel.site_observation` forms them; groups (M, P, H): the group (its lowest
    member) each particle acted in at each step; applied (M, P, H, 2): the accelerations each
    particle was given.
    """
    m_plans, horizon = plans.shape[0], plans.shape[2]
    n_part, n_sites, n_boxes = targets.shape[0], targets.shape[1], frame.shape[0]
    n_obs = 3 * n_sites
    shape = (m_plans, n_part, horizon)
    xs, vxs, axs, ys, vys = np.empty(shape), np.empty(shape), np.empty(shape), np.empty(shape), np.empty(shape)
    obs = np.empty((m_plans, n_part, horizon, n_obs))
    groups = np.zeros(shape, dtype=np.int64)
    applied = np.empty((m_plans, n_part, horizon, 2))
    # the targets in each box's frame do not depend on the plan
    tb = np.empty((n_part, n_sites, horizon, n_boxes, 2))
    for p in range(n_part):
        for k in range(n_sites):
            for t in range(horizon):
                for b in range(n_boxes):
                    dx, dy = targets[p, k, t, 0] - frame[b, 0], targets[p, k, t, 1] - frame[b, 1]
                    tb[p, k, t, b, 0] = dx * frame[b, 2] + dy * frame[b, 3]
                    tb[p, k, t, b, 1] = -dx * frame[b, 3] + dy * frame[b, 2]
    xv, vxv, yv, vyv = np.empty(n_part), np.empty(n_part), np.empty(n_part), np.empty(n_part)
    rep, new_rep = np.zeros(n_part, dtype=np.int64), np.zeros(n_part, dtype=np.int64)
    for m in range(m_plans):
        for p in range(n_part):
            xv[p], vxv[p], yv[p], vyv[p] = x0, vx0, y0, vy0
            rep[p] = 0
        for t in range(horizon):
            for p in range(n_part):
                groups[m, p, t] = rep[p]
                branch = branch_of[rep[p]]
                ax_cmd, ay_cmd = plans[m, branch, t, 0], plans[m, branch, t, 1]
                applied[m, p, t, 0], applied[m, p, t, 1] = ax_cmd, ay_cmd
                x, vx, ax_eff, y, vy = step_point_mass(xv[p], vxv[p], yv[p], vyv[p], ax_cmd, ay_cmd, dt)
                xv[p], vxv[p], yv[p], vyv[p] = x, vx, y, vy
                xs[m, p, t], vxs[m, p, t], axs[m, p, t], ys[m, p, t], vys[m, p, t] = x, vx, ax_eff, y, vy
                for k in range(n_sites):
                    seen = True
                    for b in range(n_boxes):
                        dx, dy = x - frame[b, 0], y - frame[b, 1]
                        a0 = dx * frame[b, 2] + dy * frame[b, 3]
                        a1 = -dx * frame[b, 3] + dy * frame[b, 2]
                        t_enter, t_exit, inside = 0.0, 1.0, True
                        for axis in range(2):
                            pa = a0 if axis == 0 else a1
                            da = tb[p, k, t, b, axis] - pa
                            h = frame[b, 4 + axis]
                            if abs(da) < _PARALLEL_EPS:
                                inside = inside and abs(pa) < h
                            else:
                                t1, t2 = (-h - pa) / da, (h - pa) / da
                                t_enter = max(t_enter, min(t1, t2))
                                t_exit = min(t_exit, max(t1, t2))
                        if inside and t_enter < t_exit:
                            seen = False
                            break
                    shown = seen and present[p, k]
                    obs[m, p, t, 3 * k] = 1.0 if seen else 0.0
                    obs[m, p, t, 3 * k + 1] = targets[p, k, t, 0] if shown else null
                    obs[m, p, t, 3 * k + 2] = targets[p, k, t, 1] if shown else null
            group_paths(rep, obs[m, :, t], new_rep)  # split groups whose members saw different things
    return xs, vxs, axs, ys, vys, obs, groups, applied


@kernel
def pair_terms(xs, ys, hs, evx, evy, ux, uy, uvx, uvy, uh, length, width, valid, straight, ego_length, ego_width,
               passing_time, clearance_x, clearance_y, lateral_margin):
    """:meth:`TrafficModel._pair_terms` as one loop over (plan, particle, step, user), operation
    for operation (the trigonometry aside: numba's libm against numpy's vector routines, which
    may differ in the last bit), without the (M, P, S, H) temporaries.

    Ego: road-frame xs, ys, hs (heading), evx, evy, each (M, Pe, H) with Pe 1 or P; users ux, uy,
    uvx, uvy, uh (Pu, S, H) with Pu 1 or P, their bodies' length and width (Pu, S) [m] and
    validity (Pu, S) bool; ``straight``: every heading is 0 (the road frame is the ego's; the
    users' bodies are taken along the axes).  The constants are the traffic model's (ego size,
    PASSING_TIME, CLEARANCE, LATERAL_MARGIN).  Returns hit (M, P, H) bool, the relative speed of
    the fastest overlapping pair, the deepest clearance intrusion and the body gap to the nearest
    vehicle ahead going the ego's way (inf: none), P = max(Pe, Pu).
    """
    m_plans, p_ego, horizon = xs.shape
    p_users, n_users = ux.shape[0], ux.shape[1]
    n_part = max(p_ego, p_users)
    shape = (m_plans, n_part, horizon)
    hit, rel, depth, gap = np.zeros(shape, dtype=np.bool_), np.zeros(shape), np.zeros(shape), np.full(shape, np.inf)
    stretch_per_speed = 2.0 * passing_time
    speed = np.empty((p_users, n_users, horizon))  # [m/s] the users'
    for pu in range(p_users):
        for k in range(n_users):
            for t in range(horizon):
                speed[pu, k, t] = np.hypot(uvx[pu, k, t], uvy[pu, k, t])
    for m in range(m_plans):
        for p in range(n_part):
            pe = p if p_ego > 1 else 0
            pu = p if p_users > 1 else 0
            for t in range(horizon):
                ex, ey, eh, ex_v, ey_v = xs[m, pe, t], ys[m, pe, t], hs[m, pe, t], evx[m, pe, t], evy[m, pe, t]
                c, s = (1.0, 0.0) if straight else (np.cos(eh), np.sin(eh))
                any_hit, fastest, deepest, nearest = False, 0.0, 0.0, np.inf
                for k in range(n_users):
                    if not valid[pu, k]:
                        continue
                    wx, wy = ux[pu, k, t] - ex, uy[pu, k, t] - ey
                    vx_u, vy_u = uvx[pu, k, t], uvy[pu, k, t]
                    length_k, width_k = length[pu, k], width[pu, k]
                    speed_u = speed[pu, k, t]
                    fwd = vx_u if straight else c * vx_u + s * vy_u  # [m/s] along the ego's heading
                    going_our_way = (fwd >= 0.5 * speed_u) or (speed_u < 0.5)  # within 60 degrees, or standing
                    if straight:
                        dx, dy = wx, wy
                        along, across = length_k, width_k
                        keep_x, keep_y = along, across
                    else:
                        dx, dy = c * wx + s * wy, c * wy - s * wx
                        # a pair too far apart for any term is skipped before the trigonometry: its body
                        # extents and the stretch are at most (L + W) and 2 PASSING_TIME |v| whatever
                        # the relative heading (in floating point too: |cos|, |sin| <= 1), so it
                        # intrudes no clearance, overlaps nothing, and is no leader
                        bound = length_k + width_k
                        kept = bound + stretch_per_speed * speed_u
                        clear = (abs(dx) - (kept + ego_length) / 2.0 >= clearance_x
                                 or abs(dy) - (kept + ego_width) / 2.0 >= clearance_y)
                        leads = dx > 0.0 and going_our_way and abs(dy) - (bound + ego_width) / 2.0 < lateral_margin
                        if clear and not leads:
                            continue
                        rel_c, rel_s = abs(np.cos(uh[pu, k, t] - eh)), abs(np.sin(uh[pu, k, t] - eh))
                        along, across = rel_c * length_k + rel_s * width_k, rel_s * length_k + rel_c * width_k
                        stretch = stretch_per_speed * speed_u if rel_s > 0.5 else 0.0
                        keep_x, keep_y = along + rel_c * stretch, across + rel_s * stretch
                    gap_x = abs(dx) - (along + ego_length) / 2.0
                    gap_y = abs(dy) - (across + ego_width) / 2.0
                    if gap_x < 0.0 and gap_y < 0.0:
                        any_hit = True
                        fastest = max(fastest, np.hypot(vx_u - ex_v, vy_u - ey_v))
                    keep_gx = abs(dx) - (keep_x + ego_length) / 2.0
                    keep_gy = abs(dy) - (keep_y + ego_width) / 2.0
                    d = min(max(1.0 - max(keep_gx / clearance_x, keep_gy / clearance_y), 0.0), 1.0)
                    deepest = max(deepest, d)
                    if dx > 0.0 and gap_y < lateral_margin and going_our_way:
                        nearest = min(nearest, gap_x)
                hit[m, p, t], rel[m, p, t], depth[m, p, t], gap[m, p, t] = any_hit, fastest, deepest, nearest
    return hit, rel, depth, gap


@kernel
def ego_paths_lateral(vx, vy0, y0, lateral, dt, crab):
    """The sideways part of :meth:`TrafficModel.ego_paths` on SUMO, step by step as there: the
    sideways speed v_t = clip(v_(t-1) + a_t dt, -crab vx_t, crab vx_t), the offset its trapezoidal
    sum.  vx, lateral (M, H) [m/s, m/s^2]; vy0, y0 the ego's now -> vy, y (M, H)."""
    m_plans, horizon = vx.shape
    vy, y = np.empty((m_plans, horizon)), np.empty((m_plans, horizon))
    for m in range(m_plans):
        v_prev, y_prev = vy0, y0
        for t in range(horizon):
            limit = crab * vx[m, t]
            v = min(max(v_prev + dt * lateral[m, t], -limit), limit)
            y_prev = y_prev + 0.5 * (v_prev + v) * dt
            vy[m, t], y[m, t] = v, y_prev
            v_prev = v
    return vy, y
