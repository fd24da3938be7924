"""Where a car the driver cannot see could be coming from, on the approaches to its route
(:class:`route.Approach`: the lanes that cross or merge into it -- a junction's other arms, a
roundabout's ring -- traced upstream from where they meet it).

Per approach the driver keeps a *front*: the distance [m] upstream of the route below which it
knows the lane empty.  At each step the front first moves towards the route by what a car at the
approach's speed covers in the step (a car that was hidden just beyond it could have come that
far), then out to the first point at or beyond it that is out of sight now
(``Observation.approach_visible``).  So a stretch seen empty a moment ago stays known empty while
a crossing car passes in front of it, and a car cannot appear in the middle of a junction out of
nowhere; at the first step the front is the first point out of sight.  A hidden car is held at the
front, coming towards the route at the approach's speed -- the lane's limit, at most
sqrt(``CURVE_ACCELERATION`` / |curvature|) in a curve -- unless a road user in sight drives the
same way on the stretch before it (a hidden car would be behind that one, which comes first), or
the approach is in sight all along its traced length, or the world reports the approach closed
(``Observation.approach_open``: on SUMO its link gives way to the ego's -- its light is red, or the
junction's right of way makes it yield -- or the ego is past it or far from it).  A closed
approach's front is kept all the same (so that when its light turns green, the stretch seen empty
meanwhile is still known empty), but it sends no hidden car: the driver trusts the right of way,
as SUMO's drivers keep it (they stop at their stop line), rather than hold a car that ignores it.
"""

from __future__ import annotations

import numpy as np

from aif_traffic import geometry
from aif_traffic.route import Approach

CURVE_ACCELERATION = 3.0  # [m/s^2] the lateral acceleration a hidden car is assumed to take a curve at
SAME_WAY = np.radians(45.0)  # a road user in sight heading within this of the approach drives along it
POSITIONS = 4  # where on a hidden stretch the hidden car may be: at the front, or 1, 2, 3 gaps beyond it
SPACING_TIME = 1.0  # [s] the gap between those positions, at the approach's speed
ROOM = 3.0  # [m] a seen road user's body, grown by this on each side, holds no hidden car's centre (half a car and a gap)


def approach_speed(a: Approach, i: int, default_speed: float) -> float:
    """The speed [m/s] a hidden car at point i of approach ``a`` is assumed to come at."""
    speed = a.speed_limit if np.isfinite(a.speed_limit) else default_speed
    k = abs(float(a.curvature[i]))
    return float(min(speed, np.sqrt(CURVE_ACCELERATION / k))) if k > 1e-9 else float(speed)


def update_fronts(previous: np.ndarray | None, approaches: tuple[Approach, ...], visible: tuple[np.ndarray, ...],
                  seen: np.ndarray, dt: float, default_speed: float,
                  open_: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
    """One step of the fronts (see the module docstring).

    previous: (A,) [m] the last step's fronts, or None at the first step; visible: per approach
    (n,) bool; seen: (S, 5) boxes of the road users in sight; dt [s]; open_: (A,) bool, the
    approaches that may send a hidden car (None: all).  A point within ``ROOM`` of a
    seen body holds no hidden car (it is taken), so the front trails a seen car on the approach.
    Returns the fronts (A,) [m] and the hidden cars (A', 6) [x, y, heading, speed, curvature,
    position k] in the road frame: for each of ``POSITIONS`` hypotheses k, the first point out of
    sight and free at least k ``SPACING_TIME`` gaps (at the approach's speed) beyond the front (a
    car of one position hypothesis within a metre and ``SAME_WAY`` of one already given is given
    once)."""
    fronts = np.zeros(len(approaches))
    rows: list[list[float]] = []
    room = seen.copy()  # a hidden car's centre keeps half a car's length and a gap from a seen body
    room[:, 2:4] += 2.0 * ROOM
    if not approaches:
        return fronts, np.zeros((0, 6))
    # every approach's points against the seen bodies at once, then split per approach
    cuts = np.cumsum([a.points.shape[0] for a in approaches])[:-1]
    taken_all = geometry.points_in_boxes(np.concatenate([a.points for a in approaches]), room)  # (sum n, S)
    turn_all = np.abs((seen[None, :, 4] - np.concatenate([a.heading for a in approaches])[:, None] + np.pi)
                      % (2.0 * np.pi) - np.pi)
    free_all = ~taken_all.any(axis=-1)
    same_way_all = np.any(taken_all & (turn_all < SAME_WAY), axis=-1)  # a seen road user driving along the approach there
    for j, (a, sight, free, same_way) in enumerate(zip(approaches, visible, np.split(free_all, cuts),
                                                       np.split(same_way_all, cuts))):
        limit = a.speed_limit if np.isfinite(a.speed_limit) else default_speed  # the fastest a hidden car comes
        moved = 0.0 if previous is None or previous.shape[0] != len(approaches) else max(previous[j] - limit * dt, 0.0)
        out_of_sight = np.flatnonzero(~sight & free & (a.distance >= moved - 1e-9))
        if not out_of_sight.size:  # in sight all along from the front: known empty to the traced end
            fronts[j] = float(a.distance[-1])
            continue
        fronts[j] = float(a.distance[out_of_sight[0]])
        if open_ is not None and not open_[j]:  # it gives way to the ego (or is out of play): no hidden car
            continue
        for k in range(POSITIONS):  # hypothesis k: the hidden car k gaps of SPACING_TIME beyond the front
            beyond = out_of_sight[a.distance[out_of_sight] >= fronts[j] + k * limit * SPACING_TIME - 1e-9]
            if not beyond.size:
                break
            i = int(beyond[0])
            if np.any(same_way[: i + 1]):  # a seen road user drives the same way before it: it comes first
                break
            x, y = a.points[i]
            h = float((a.heading[i] + np.pi) % (2.0 * np.pi) - np.pi)
            if any(r[5] == k and np.hypot(x - r[0], y - r[1]) < 1.0
                   and abs((h - r[2] + np.pi) % (2.0 * np.pi) - np.pi) < SAME_WAY for r in rows):
                continue
            rows.append([float(x), float(y), h, approach_speed(a, i, default_speed), float(a.curvature[i]), float(k)])
    return fronts, np.array(rows, dtype=float).reshape(-1, 6)
