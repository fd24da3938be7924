"""The ego's route through a highway-env road network as a lane frame (:class:`route.RouteFrame`).

highway-env plans its ego's route at reset on roads with junctions (roundabout-v0 and
intersection-v0 call ``plan_route_to``): a list of lane indices ``(from, to, id)`` whose id may be
left open (None).  Here the open ids are closed the way highway-env's own ``next_lane`` does
without randomness (the lane of the next road whose start is nearest to where the last one ended),
the route is continued past its planned end along the straightest successor until it is long
enough, and the lanes' centre lines (``lane.position(s, 0)`` every metre) become the frame's
centre line, in the road frame (:mod:`adapters.frames`).

Conflict zones: the stretches of the route where its centre line comes within a lane width of
the centre line of another road's lane that crosses or merges into it (heading apart by more than
``CROSSING_ANGLE``) -- a junction's box, a roundabout's entry -- padded by half the ego's length.

Approaches (:class:`route.Approach`): each lane of another road that crosses or merges into the
route (one that leaves a node of the route diverges from it: not an approach), traced upstream from where it first meets the route through its predecessors, ``APPROACH`` m:
where a car the driver cannot see could be coming from.

Also here: the lanes beside the ego's route lane (the same road's other lanes, and the reverse
road's where one exists) as lateral offsets in the frame, and the curvature of the lane a road user
drives at its position -- both read from the lanes' geometry, as a driver reads the road.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from highway_env.road.lane import StraightLane

from aif_traffic.adapters import frames
from aif_traffic.route import APPROACH, APPROACH_SAMPLE, CROSSING_ANGLE, Approach, RouteFrame

SAMPLE = 1.0  # [m] between centre-line points
LaneIndex = tuple[str, str, int]


@dataclass(frozen=True)
class RouteLanes:
    """A route's frame and which lane each stretch of it is: ``starts[i]`` is the frame's s [m]
    at which ``lanes[i]`` begins (in the lane's own longitudinal coordinate 0)."""

    frame: RouteFrame
    lanes: tuple[LaneIndex, ...]
    starts: np.ndarray
    conflict_zones: np.ndarray = field(default_factory=lambda: np.zeros((0, 2)))  # (Z, 2) [s_in, s_out] [m] along the frame
    approaches: tuple[Approach, ...] = ()  # the lanes that cross or merge into the route, traced upstream

    def lane_at(self, s: float) -> tuple[LaneIndex, float]:
        """The route lane at frame position s and the longitudinal coordinate [m] on it."""
        i = int(np.clip(np.searchsorted(self.starts, s, side="right") - 1, 0, len(self.lanes) - 1))
        return self.lanes[i], float(s - self.starts[i])

    def neighbours(self, s: float) -> tuple[LaneIndex, ...]:
        """The route lanes just before and after the one at s."""
        i = int(np.clip(np.searchsorted(self.starts, s, side="right") - 1, 0, len(self.lanes) - 1))
        return self.lanes[max(i - 1, 0):i] + self.lanes[i + 1:i + 2]


def _closest_id(network, start: str, end: str, point: np.ndarray) -> int:
    """The lane of road (start, end) whose beginning is nearest to ``point`` (highway-env frame)."""
    lanes = network.graph[start][end]
    return int(np.argmin([np.linalg.norm(lane.position(0.0, 0.0) - point) for lane in lanes]))


def _straightest(network, index: LaneIndex) -> LaneIndex | None:
    """The successor lane whose start heading turns least from this lane's end heading."""
    _, to, _ = index
    lane = network.get_lane(index)
    end, heading = lane.position(lane.length, 0.0), lane.heading_at(lane.length)
    best, best_turn = None, np.inf
    for nxt in network.graph.get(to, {}):
        k = _closest_id(network, to, nxt, end)
        cand = network.graph[to][nxt][k]
        if np.linalg.norm(cand.position(0.0, 0.0) - end) > 1.0:
            continue
        turn = abs((cand.heading_at(0.0) - heading + np.pi) % (2 * np.pi) - np.pi)
        if turn < best_turn:
            best, best_turn = (to, nxt, k), turn
    return best


def route_lanes(network, route: list, start: LaneIndex, min_length: float) -> list[LaneIndex]:
    """The lanes the ego will drive: ``start``, then the planned ``route`` after it (ids closed),
    continued along the straightest successors until at least ``min_length`` [m] of lane lie ahead
    of the start (or the road ends)."""
    lanes = [tuple(start)]
    planned = [tuple(r) for r in (route or [])]
    if planned and planned[0][:2] == lanes[0][:2]:
        planned = planned[1:]
    for a, b, k in planned:
        if a != lanes[-1][1] or b not in network.graph.get(a, {}):
            break
        prev = network.get_lane(lanes[-1])
        lanes.append((a, b, k if k is not None else _closest_id(network, a, b, prev.position(prev.length, 0.0))))
    total = sum(network.get_lane(i).length for i in lanes)
    while total < min_length and len(lanes) < 64:
        nxt = _straightest(network, lanes[-1])
        if nxt is None:
            break
        lanes.append(nxt)
        total += network.get_lane(nxt).length
    return lanes


def build_route(network, lanes: list[LaneIndex]) -> RouteLanes:
    """The lane frame of a sequence of lanes: their centre lines joined, in the road frame."""
    points, starts, s0 = [], [], 0.0
    for index in lanes:
        lane = network.get_lane(index)
        n = max(int(np.ceil(lane.length / SAMPLE)), 1)
        long = np.linspace(0.0, lane.length, n + 1)
        xy = np.array([lane.position(float(u), 0.0) for u in long])
        points.append(xy if not points else xy[1:])
        starts.append(s0)
        s0 += float(lane.length)
    pts = np.concatenate(points)
    frame = RouteFrame.from_points(frames.points_to_road(pts))
    # the frame's s follows the sampled chords; rescale the lane starts to it
    scale = frame.length / s0 if s0 > 0 else 1.0
    crossing = crossing_lanes(network, lanes, frame)
    nodes = {b for _, b, _ in lanes} | {lanes[0][0]}
    return RouteLanes(frame=frame, lanes=tuple(lanes), starts=np.array(starts) * scale,
                      conflict_zones=conflict_zones(crossing, frame),
                      approaches=tuple(approach(network, index, long) for index, long in crossing.meets.items()
                                       if index[0] not in nodes))  # (lanes leaving the route's nodes diverge from it)


@dataclass(frozen=True)
class Crossings:
    """Where other roads' lanes cross or merge into the route: ``flagged`` (n,) per centre-line
    sample (every ``SAMPLE`` m of s), and per such lane the longitudinal coordinate [m] on it of its
    first meeting with the route (``meets``)."""

    flagged: np.ndarray
    meets: dict[LaneIndex, float]


def crossing_lanes(network, lanes: list[LaneIndex], frame: RouteFrame) -> Crossings:
    """The samples of the route's centre line within a lane width of a lane of another road whose
    heading there differs by more than ``CROSSING_ANGLE`` (from its direction or the reverse one:
    lanes alongside, either way, do not count), and where each such lane first meets the route."""
    roads = {(a, b) for a, b, _ in lanes} | {(b, a) for a, b, _ in lanes}
    others = [(a, b, k) for a, tos in network.graph.items() for b, road in tos.items() if (a, b) not in roads
              for k in range(len(road))]
    s = np.arange(0.0, frame.length, SAMPLE)
    x, y, h = frame.to_world(s, np.zeros_like(s))
    points = frames.points_from_road(np.stack([x, y], axis=-1))  # highway-env's frame
    flagged = np.zeros(s.size, dtype=bool)
    meets: dict[LaneIndex, float] = {}
    for index in others:
        lane = network.get_lane(index)
        for i in range(s.size):
            long, lat = lane.local_coordinates(points[i])
            if not (-1.0 <= long <= lane.length + 1.0) or abs(lat) > lane.width_at(long):
                continue
            turn = abs((frames.to_road(lane.heading_at(long)) - h[i] + np.pi) % (2 * np.pi) - np.pi)
            if min(turn, np.pi - turn) > CROSSING_ANGLE:  # crossing or merging, not alongside either way
                flagged[i] = True
                meets[index] = min(meets.get(index, np.inf), float(np.clip(long, 0.0, lane.length)))
    return Crossings(flagged=flagged, meets=meets)


def _predecessor(network, index: LaneIndex) -> LaneIndex | None:
    """The lane whose end meets this lane's start (within a metre), turning least into it."""
    start_road, _, _ = index
    lane = network.get_lane(index)
    start, heading = lane.position(0.0, 0.0), lane.heading_at(0.0)
    best, best_turn = None, np.inf
    for a, tos in network.graph.items():
        for k, cand in enumerate(tos.get(start_road, [])):
            if np.linalg.norm(cand.position(cand.length, 0.0) - start) > 1.0:
                continue
            turn = abs((cand.heading_at(cand.length) - heading + np.pi) % (2 * np.pi) - np.pi)
            if turn < best_turn:
                best, best_turn = (a, start_road, k), turn
    return best


def approach(network, index: LaneIndex, long: float, length: float = APPROACH) -> Approach:
    """The lane ``index`` traced upstream from its longitudinal coordinate ``long`` [m] (where it
    meets the route) through its predecessors, ``length`` m (or until the road begins)."""
    lane, u, travelled, seen = network.get_lane(index), float(long), 0.0, {index}
    limit = float(getattr(lane, "speed_limit", np.nan) or np.nan)
    pts, heads, curves, dist = [], [], [], []
    while travelled <= length:
        if u < 0.0:  # on to the lane before
            prev = _predecessor(network, index)
            if prev is None or prev in seen:
                break
            index, lane = prev, network.get_lane(prev)
            seen.add(prev)
            u += float(lane.length)
            continue
        p = lane.position(u, 0.0)
        pts.append(p)
        heads.append(lane.heading_at(u))
        curves.append(lane_curvature(lane, p))
        dist.append(travelled)
        u -= APPROACH_SAMPLE
        travelled += APPROACH_SAMPLE
    return Approach(points=frames.points_to_road(np.array(pts)), distance=np.array(dist),
                    heading=frames.to_road(np.array(heads)), curvature=np.array(curves), speed_limit=limit)


def conflict_zones(crossing: Crossings, frame: RouteFrame, pad: float = 2.5) -> np.ndarray:
    """(Z, 2) [s_in, s_out] [m]: the stretches of the route where other roads' lanes cross or merge
    into it (:func:`crossing_lanes`), padded by ``pad`` m (half a car) at both ends."""
    s = np.arange(0.0, frame.length, SAMPLE)
    flagged = crossing.flagged
    if not flagged.any():
        return np.zeros((0, 2))
    edges = np.diff(np.concatenate([[0], flagged.astype(int), [0]]))
    starts, ends = s[np.flatnonzero(edges == 1)], s[np.flatnonzero(edges == -1) - 1]
    return np.stack([starts - pad, ends + pad], axis=1)


def lane_curvature(lane, position: np.ndarray) -> float:
    """Curvature [1/m] of a highway-env lane at the point nearest ``position`` (highway-env
    frame), in the road frame's sign (+ left turn); 0 on straight lanes."""
    if lane is None or type(lane) is StraightLane:  # (a SineLane is a StraightLane too, and bends)
        return 0.0
    long, _ = lane.local_coordinates(position)
    long = float(np.clip(long, 1.0, max(lane.length - 1.0, 1.0)))
    turn = (lane.heading_at(long + 1.0) - lane.heading_at(long - 1.0) + np.pi) % (2 * np.pi) - np.pi
    return float(frames.to_road(turn) / 2.0)  # highway-env's heading turns the other way in the road frame


def lanes_beside(network, index: LaneIndex, point: np.ndarray,
                 neighbours: tuple[LaneIndex, ...] = ()) -> tuple[np.ndarray, float, float]:
    """The lanes of the route lane's road at a centre-line point (highway-env frame) as (L, 2)
    [offset r (+ left) from the route's centre line, direction (+1 the ego's, -1 the reverse
    road's)], their width at that point and the route lane's speed limit.  The roads of
    ``neighbours`` (the route's lanes before and after) count too where they reach the point --
    highway-env's lanes do not always meet end to end -- an offset within a metre of one already
    found counted once.  The route lane is always there, at offset 0 by construction (the frame is
    its centre line, even where highway-env's inverse of a sine lane places the point off its
    ends); its road's other lanes are placed relative to it."""
    own = network.get_lane(index)
    own_long, bias = own.local_coordinates(point)  # bias: 0 but for highway-env's approximate inverse (sine lanes)
    bias = float(bias)
    rows, widths = [[0.0, 1.0]], [float(own.width_at(float(np.clip(own_long, 0.0, own.length))))]  # the route lane itself
    for a, b, _ in (index,) + tuple(neighbours):
        for direction, road in ((1.0, network.graph.get(a, {}).get(b, [])), (-1.0, network.graph.get(b, {}).get(a, []))):
            for lane in road:
                long, lat = lane.local_coordinates(point)
                offset = (float(lat) - (bias if (a, b) == index[:2] else 0.0)) * direction
                if lane is own:
                    continue
                if -1.0 <= long <= lane.length + 1.0 and all(abs(offset - r) >= 1.0 or d != direction for r, d in rows):
                    rows.append([offset, direction])
                    widths.append(float(lane.width_at(long)))
    limit = float(getattr(own, "speed_limit", np.nan) or np.nan)
    return np.array(rows), float(np.median(widths)), limit
