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

from aif_traffic.compiled import kernel
from aif_traffic.models.occlusion_kernel import crosses_wall, group_paths, slabs_cross, step_point_mass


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
                        if slabs_cross(a0, a1, tb[p, k, t, b, 0] - a0, tb[p, k, t, b, 1] - a1, frame[b, 4], frame[b, 5]):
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
               passing_time, clearance_x, clearance_y, lateral_margin, exact=False, rear_clearance=True):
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
                    overlaps = gap_x < 0.0 and gap_y < 0.0
                    ugap_y = gap_y
                    if exact and not straight:  # on the user's axes too (separating axes)
                        cu, su = np.cos(uh[pu, k, t]), np.sin(uh[pu, k, t])
                        qx, qy = cu * wx + su * wy, cu * wy - su * wx
                        ugap_y = abs(qy) - (rel_s * ego_length + rel_c * ego_width + width_k) / 2.0
                        overlaps = (overlaps and abs(qx) - (rel_c * ego_length + rel_s * ego_width + length_k) / 2.0 < 0.0
                                    and ugap_y < 0.0)
                    if overlaps:
                        any_hit = True
                        fastest = max(fastest, np.hypot(vx_u - ex_v, vy_u - ey_v))
                    keep_gx = abs(dx) - (keep_x + ego_length) / 2.0
                    keep_gy = abs(dy) - (keep_y + ego_width) / 2.0
                    d = min(max(1.0 - max(keep_gx / clearance_x, keep_gy / clearance_y), 0.0), 1.0)
                    if not rear_clearance and dx < -ego_length / 2.0 and gap_y < lateral_margin and going_our_way:
                        d = 0.0  # a follower in the ego's lane keeps its own clearance
                    deepest = max(deepest, d)
                    if dx > 0.0 and gap_y < lateral_margin and ugap_y < lateral_margin and going_our_way:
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


@kernel
def interp(x, xp, fp):
    """Compiled scalar twin of ``np.interp(x, xp, fp)`` for x within [xp[0], xp[-1]] and xp
    strictly increasing, as numpy computes it: fp[j] where x is xp[j], else slope (x - xp[j]) +
    fp[j] on the segment xp[j] <= x < xp[j + 1]."""
    n = xp.shape[0]
    if x >= xp[n - 1]:
        return fp[n - 1]
    lo, hi = 0, n - 1  # xp[lo] <= x < xp[hi]
    while hi - lo > 1:
        mid = (lo + hi) // 2
        if xp[mid] <= x:
            lo = mid
        else:
            hi = mid
    if xp[lo] == x:
        return fp[lo]
    slope = (fp[lo + 1] - fp[lo]) / (xp[lo + 1] - xp[lo])
    out = slope * (x - xp[lo]) + fp[lo]
    if np.isnan(out):
        out = slope * (x - xp[lo + 1]) + fp[lo + 1]
        if np.isnan(out) and fp[lo] == fp[lo + 1]:
            out = fp[lo]
    return out


@kernel
def to_world(s, r, identity, frame_s, frame_x, frame_y, frame_h):
    """Compiled scalar twin of :meth:`RouteFrame.to_world`: road-frame x, y of the lane-frame point
    (s, r) [m]; the frame's centre line sampled at arc lengths frame_s with points frame_x,
    frame_y and headings frame_h (beyond its ends along the end tangents)."""
    if identity:
        return s, r
    sc = min(max(s, frame_s[0]), frame_s[frame_s.shape[0] - 1])
    x, y, h = interp(sc, frame_s, frame_x), interp(sc, frame_s, frame_y), interp(sc, frame_s, frame_h)
    over = s - sc
    x, y = x + over * np.cos(h), y + over * np.sin(h)
    return x - r * np.sin(h), y + r * np.cos(h)


@kernel
def segment_crosses_box(ax, ay, bx, by, box):
    """Compiled scalar twin of :func:`geometry.segments_cross_boxes` for one segment a->b [m] and
    one box (5,) [x, y, length, width, heading]: Liang-Barsky in the box's frame."""
    c, s = np.cos(box[4]), np.sin(box[4])
    dx0, dy0, dx1, dy1 = ax - box[0], ay - box[1], bx - box[0], by - box[1]
    a0, a1 = dx0 * c + dy0 * s, -dx0 * s + dy0 * c
    b0, b1 = dx1 * c + dy1 * s, -dx1 * s + dy1 * c
    return slabs_cross(a0, a1, b0 - a0, b1 - a1, box[2] / 2.0, box[3] / 2.0)


@kernel
def phantom_paths(s0, vs0, r0, vr0, plans, branch_of, dt, crab, identity, frame_s, frame_x, frame_y, frame_h,
                  targets, holds, boxes, walls, null):
    """:meth:`TrafficModel.branched_paths` where the observations are the hidden cars' alone
    (:meth:`TrafficModel.phantom_observation`; no pedestrian sites), in any lane frame, operation
    for operation.

    s0, vs0, r0, vr0: the ego in the lane frame (floats); plans (M, B, H, 2); branch_of (P,);
    crab: SUMO's car kinematics (:func:`kinematics.step_car_mass`) when > 0, else the point mass;
    identity and frame_*: the route frame (:func:`to_world`); targets (J, H, 2) [m] where each
    hidden car would be; holds (P, J) which particles have it; boxes (H, S', 5) the seen bodies
    that hide it; walls (W, 4) [m] the walls the driver knows; null: the placeholder of an unseen
    position.  Returns s, vs, as (realised), r, vr (M, P, H), the actions applied (M, P, H, 2),
    the observations (M, P, H, 3J) and the groups (M, P, H).
    """
    m_plans, horizon = plans.shape[0], plans.shape[2]
    n_part, n_cars, n_boxes, n_walls = branch_of.shape[0], targets.shape[0], boxes.shape[1], walls.shape[0]
    shape = (m_plans, n_part, horizon)
    ss, vss, ass, rs, vrs = np.empty(shape), np.empty(shape), np.empty(shape), np.empty(shape), np.empty(shape)
    applied = np.empty((m_plans, n_part, horizon, 2))
    obs = np.empty((m_plans, n_part, horizon, 3 * n_cars))
    groups = np.zeros(shape, dtype=np.int64)
    s, vs, r, vr = np.full((m_plans, n_part), s0), np.full((m_plans, n_part), vs0), np.full((m_plans, n_part), r0), \
        np.full((m_plans, n_part), vr0)
    xw, yw = np.empty((m_plans, n_part)), np.empty((m_plans, n_part))
    rep = np.zeros((m_plans, n_part), dtype=np.int64)
    new_rep = np.zeros(n_part, dtype=np.int64)
    near = np.empty((n_walls, 4))  # this step's walls near the eyes and targets
    n_near = 0
    for t in range(horizon):
        for m in range(m_plans):
            for p in range(n_part):
                groups[m, p, t] = rep[m, p]
                branch = branch_of[rep[m, p]]
                ax_cmd, ay_cmd = plans[m, branch, t, 0], plans[m, branch, t, 1]
                applied[m, p, t, 0], applied[m, p, t, 1] = ax_cmd, ay_cmd
                vx_new = max(vs[m, p] + ax_cmd * dt, 0.0)  # step_point_mass / step_car_mass
                ax_eff = (vx_new - vs[m, p]) / dt
                vy_free = vr[m, p] + ay_cmd * dt
                if crab > 0.0:
                    limit = crab * vx_new
                    vy_new = min(max(vy_free, -limit), limit)
                else:
                    vy_new = vy_free
                s_new = s[m, p] + 0.5 * (vs[m, p] + vx_new) * dt
                r_new = r[m, p] + 0.5 * (vr[m, p] + vy_new) * dt
                s[m, p], vs[m, p], r[m, p], vr[m, p] = s_new, vx_new, r_new, vy_new
                ss[m, p, t], vss[m, p, t], ass[m, p, t], rs[m, p, t], vrs[m, p, t] = s_new, vx_new, ax_eff, r_new, vy_new
                xw[m, p], yw[m, p] = to_world(s_new, r_new, identity, frame_s, frame_x, frame_y, frame_h)
        if n_walls:  # the walls within the box round every eye and target at this step
            x_lo, x_hi, y_lo, y_hi = np.inf, -np.inf, np.inf, -np.inf
            for m in range(m_plans):
                for p in range(n_part):
                    x_lo, x_hi = min(x_lo, xw[m, p]), max(x_hi, xw[m, p])
                    y_lo, y_hi = min(y_lo, yw[m, p]), max(y_hi, yw[m, p])
            for j in range(n_cars):
                x_lo, x_hi = min(x_lo, targets[j, t, 0]), max(x_hi, targets[j, t, 0])
                y_lo, y_hi = min(y_lo, targets[j, t, 1]), max(y_hi, targets[j, t, 1])
            n_near = 0
            for w in range(n_walls):
                if (max(walls[w, 0], walls[w, 2]) >= x_lo and min(walls[w, 0], walls[w, 2]) <= x_hi
                        and max(walls[w, 1], walls[w, 3]) >= y_lo and min(walls[w, 1], walls[w, 3]) <= y_hi):
                    near[n_near] = walls[w]
                    n_near += 1
        for m in range(m_plans):
            for p in range(n_part):
                ex, ey = xw[m, p], yw[m, p]
                for j in range(n_cars):
                    tx, ty = targets[j, t, 0], targets[j, t, 1]
                    visible = True
                    for b in range(n_boxes):
                        if segment_crosses_box(ex, ey, tx, ty, boxes[t, b]):
                            visible = False
                            break
                    if visible and crosses_wall(ex, ey, tx, ty, near, n_near):
                        visible = False
                    seen = visible and holds[p, j]
                    obs[m, p, t, 3 * j] = 1.0 if visible else 0.0
                    obs[m, p, t, 3 * j + 1] = tx if seen else null
                    obs[m, p, t, 3 * j + 2] = ty if seen else null
            group_paths(rep[m], obs[m, :, t], new_rep)  # split groups whose members saw different things
    return ss, vss, ass, rs, vrs, applied, obs, groups
