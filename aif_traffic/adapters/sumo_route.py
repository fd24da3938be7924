"""The ego's route through a SUMO network as a lane frame (:class:`route.RouteFrame`), from sumolib.

The route is a list of edge ids.  Between two consecutive edges the frame follows one of the net's
connections for passenger cars, through its junction internal lanes (the connection's ``via``
lane and the vias after it: SUMO splits a turn that waits inside the junction in two), so the
frame's centre line is the centre line of the lanes a SUMO car on that route drives: edge lanes,
then a junction's internal lanes, then the next edge's lane.

Which lane of each edge: the connections are chosen so that the lane the route arrives on is the
lane the next connection leaves from wherever the net allows it (fewest lane changes along the
route), ties going to the rightmost lane (SUMO's ``departLane="first"``).  Where the net needs a
lane change (arriving on lane 0, turning left from lane 1) the centre line moves from one lane to
the other between 10 and 90 % of that edge (a smoothstep blend of the two centre lines; the
driver is told the lane it leaves by, ``route_lane``, and where the lanes cross the frame ahead, ``lane_ahead``).

Frames: SUMO's x, y are the road frame's (x east, y north, SUMO's y is already to the left of
+x), so the route frame's s runs along the route and r is to its left, as everywhere else.  Lane
shapes are sampled every ``SAMPLE`` m (their vertices kept); the curvature is the heading change
over ``CURVATURE_WINDOW`` m each side (SUMO draws a junction's turn as a few straight segments:
the mean turning rate, not the kinks).

Also here, read from the lanes' geometry as a driver reads the road: the route's conflict zones
(where it comes within a lane width of a junction lane of another connection, or a pedestrian
crossing, whose heading differs by more than ``CROSSING_ANGLE``), its stop lines (the ends of
the lanes whose connection a traffic light controls), the lanes beside the ego as offsets r, and
the curvature of any lane at a lane position (for the other road users).

Pure geometry on sumolib objects; knows no libsumo.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field

import numpy as np

from aif_traffic.route import CROSSING_ANGLE, CURVATURE_WINDOW, MIN_SPACING, RouteFrame, densify, smoothed_curvature

SAMPLE = 1.0  # [m] between centre-line points
ZONE_PAD = 2.5  # [m] a conflict zone is padded by half a car at both ends
ZONE_REACH = 20.0  # [m] of the route before and after a junction's internal lanes checked for conflicts
BLEND_START = 0.1  # where the route changes lanes along an edge, its centre line moves over from this share of the edge to 1 - it
LANE_CHANGE = 30.0  # [m] the frame of a driver without lanes (occlusion, time sharing) changes lanes over this (3 s at 10 m/s)
VCLASS = "passenger"  # the ego's vehicle class: the lanes and connections it may use


@dataclass(frozen=True)
class Piece:
    """One lane of the route in the frame: SUMO lane id (``lane``; where the route changes lane
    along an edge, ``lane`` is the one it arrives on and ``to_lane`` the one it leaves from), its
    edge id (``:J_k`` for a junction's internal lane), its SUMO length [m] (lane positions run
    from 0 to it) and the frame's s range [s0, s1] [m]."""

    lane: str
    edge: str
    internal: bool
    length: float
    s0: float
    s1: float
    to_lane: str = ""

    def lane_position(self, s: float) -> float:
        """SUMO's lane position [m] of frame position s on this piece (lengths scale with the shape)."""
        return (s - self.s0) * self.length / max(self.s1 - self.s0, 1e-9)

    def frame_s(self, position: float) -> float:
        """The frame's s of a SUMO lane position [m] on this piece."""
        return self.s0 + position * (self.s1 - self.s0) / max(self.length, 1e-9)


@dataclass(frozen=True)
class StopLine:
    """A traffic light on the route: its stop line at frame position s [m] (the end of the lane
    the controlled connection leaves from), the light's id and the connection's link index."""

    s: float
    tls: str
    link: int


@dataclass(frozen=True)
class SumoRoute:
    """A route's lane frame on a SUMO net, its pieces in driving order and what lies along it."""

    frame: RouteFrame
    edges: tuple[str, ...]
    pieces: tuple[Piece, ...]
    stop_lines: tuple[StopLine, ...] = ()
    conflict_zones: np.ndarray = field(default_factory=lambda: np.zeros((0, 2)))  # (Z, 2) [s_in, s_out] [m]
    lane_changes: np.ndarray = field(default_factory=lambda: np.zeros((0, 2)))  # (C, 2) [s_from, s_to] [m]: the blends

    @property
    def end(self) -> float:
        """[m] the frame's s at the end of the route's last lane."""
        return self.pieces[-1].s1

    def piece_index(self, s: float) -> int:
        """The index of the piece at frame position s (the first before the start, the last past the end)."""
        starts = np.array([p.s0 for p in self.pieces])
        return int(np.clip(np.searchsorted(starts, s, side="right") - 1, 0, len(self.pieces) - 1))

    def piece_at(self, s: float) -> Piece:
        return self.pieces[self.piece_index(s)]


def passenger_lanes(edge) -> list:
    """The lanes of a sumolib edge the ego's vehicle class may use, right to left."""
    return [lane for lane in edge.getLanes() if lane.allows(VCLASS)]


def passenger_connections(a, b) -> list:
    """The connections from edge ``a`` to edge ``b`` between lanes the ego may use."""
    return [c for c in a.getConnections(b) if c.getFromLane().allows(VCLASS) and c.getToLane().allows(VCLASS)]


def choose_connections(edges: list) -> list:
    """One connection per pair of consecutive edges, fewest lane changes along the route (see the
    module docstring); ties to the rightmost lanes."""
    options = [passenger_connections(a, b) for a, b in zip(edges, edges[1:])]
    cost = [np.array([c.getFromLane().getIndex() * 1e-3 for c in options[0]])] if options else []
    back = []
    for k in range(1, len(options)):
        prev = options[k - 1]
        row, arg = [], []
        for c in options[k]:
            total = [cost[-1][j] + abs(p.getToLane().getIndex() - c.getFromLane().getIndex()) for j, p in enumerate(prev)]
            j = int(np.argmin(total))
            row.append(total[j] + c.getFromLane().getIndex() * 1e-3)
            arg.append(j)
        cost.append(np.array(row))
        back.append(arg)
    if not options:
        return []
    picks = [int(np.argmin(cost[-1]))]
    for arg in reversed(back):
        picks.append(arg[picks[-1]])
    picks.reverse()
    return [opts[i] for opts, i in zip(options, picks)]


def _via_lanes(net, connection) -> list:
    """The junction internal lanes of a connection in driving order (its via and the vias after it)."""
    lanes, via, target = [], connection.getViaLaneID(), connection.getToLane()
    while via:
        lane = net.getLane(via)
        lanes.append(lane)
        onward = [c for c in lane.getOutgoing() if c.getToLane() == target]
        via = onward[0].getViaLaneID() if onward else ""
    return lanes


def _blend_window(length: float, change: float | None) -> tuple[float, float]:
    """The shares (u0, u1) of a lane's ``length`` [m] between which the route's centre line moves
    over to the next lane: ``BLEND_START`` to 1 - ``BLEND_START`` (``change`` None), or ``change``
    m about the lane's middle (at most that same share)."""
    if change is None:
        return BLEND_START, 1.0 - BLEND_START
    half = 0.5 * min(change / max(length, 1e-9), 1.0 - 2.0 * BLEND_START)
    return 0.5 - half, 0.5 + half


def _blend(start_shape, end_shape, change: float | None = None) -> np.ndarray:
    """A centre line moving from one lane to a parallel one between ``BLEND_START`` and 1 -
    ``BLEND_START`` of their length (gently: the lanes cross the frame at a small slope there), or
    over ``change`` m about their middle (:func:`_blend_window`): both sampled at the same
    fractions of their length, weighted by a smoothstep."""
    a, b = densify(start_shape), densify(end_shape)
    n = max(a.shape[0], b.shape[0])
    u = np.linspace(0.0, 1.0, n)
    resample = lambda p: _along(p, u * _length(p))  # noqa: E731
    u0, u1 = _blend_window(_length(a), change)
    w = np.clip((u - u0) / (u1 - u0), 0.0, 1.0)
    w = w * w * (3.0 - 2.0 * w)
    return (1.0 - w)[:, None] * resample(a) + w[:, None] * resample(b)


def _length(pts: np.ndarray) -> float:
    return float(np.sum(np.linalg.norm(np.diff(pts, axis=0), axis=1)))


def _along(pts: np.ndarray, d: np.ndarray) -> np.ndarray:
    """Points at arc lengths ``d`` [m] along a polyline (K, 2)."""
    cum = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(pts, axis=0), axis=1))])
    return np.stack([np.interp(d, cum, pts[:, 0]), np.interp(d, cum, pts[:, 1])], axis=1)


def _pieces_and_points(net, edges: list, connections: list, change: float | None = None) -> tuple[list, list]:
    """The route's lanes as (sumolib lane, leave lane or None, is_internal) and each one's points."""
    parts = []  # (lane, to_lane, internal)
    for k, edge in enumerate(edges):
        arrive = connections[k - 1].getToLane() if k > 0 else None
        leave = connections[k].getFromLane() if k < len(connections) else None
        if arrive is None and leave is None:
            arrive = passenger_lanes(edge)[0]
        arrive, leave = arrive or leave, leave or arrive
        parts.append((arrive, leave if leave != arrive else None, False))
        if k < len(connections):
            parts += [(lane, None, True) for lane in _via_lanes(net, connections[k])]
    points = [densify(lane.getShape()) if to is None else _blend(lane.getShape(), to.getShape(), change)
              for lane, to, _ in parts]
    return parts, points


def build_route(net, edge_ids: list[str], change: float | None = None) -> SumoRoute:
    """The lane frame of a route given as edge ids of ``net`` (a sumolib net read with its internal
    lanes), which must connect for passenger cars (checked by the caller).  Where it changes lanes
    along an edge its centre line moves over between 10 and 90 % of the edge (``change`` None: the
    traffic model's frame, whose driver changes lanes itself and is told how the lanes cross the
    frame), or over ``change`` m about the edge's middle (the frame of a driver without lanes, who
    keeps to the frame's centre line: ``LANE_CHANGE``); ``lane_changes`` holds those windows."""
    edges = [net.getEdge(e) for e in edge_ids]
    connections = choose_connections(edges)
    parts, points = _pieces_and_points(net, edges, connections, change)
    kept, bounds = [], []
    for pts in points:  # join the lanes, dropping points closer than the frame merges (so s is exact)
        first = None
        for p in pts:
            if kept and np.linalg.norm(p - kept[-1]) < MIN_SPACING:
                first = len(kept) - 1 if first is None else first  # it starts where the last one ended
                continue
            first = len(kept) if first is None else first
            kept.append(p)
        bounds.append((first, len(kept) - 1))
    pts = np.array(kept)
    frame = RouteFrame.from_points(pts)
    frame = dataclasses.replace(frame, curvature=smoothed_curvature(frame.s, frame.heading))
    pieces = tuple(Piece(lane=lane.getID(), edge=lane.getEdge().getID(), internal=internal, length=float(lane.getLength()),
                         s0=float(frame.s[i0]), s1=float(frame.s[i1]), to_lane="" if to is None else to.getID())
                   for (lane, to, internal), (i0, i1) in zip(parts, bounds))
    on_edges = [p for p in pieces if not p.internal]  # one per edge, in the route's order
    stops = tuple(StopLine(s=on_edges[k].s1, tls=c.getTLSID(), link=int(c.getTLLinkIndex()))
                  for k, c in enumerate(connections) if c.getTLSID())
    windows = []
    for p, (lane, to, _) in zip(pieces, parts):
        if to is not None:
            u0, u1 = _blend_window(_length(densify(lane.getShape())), change)
            windows.append([p.s0 + u0 * (p.s1 - p.s0), p.s0 + u1 * (p.s1 - p.s0)])
    route = SumoRoute(frame=frame, edges=tuple(edge_ids), pieces=pieces, stop_lines=stops,
                      lane_changes=np.array(windows, dtype=float).reshape(-1, 2))
    return dataclasses.replace(route, conflict_zones=conflict_zones(net, route, edges))


def _junction_lanes(net, node_id: str) -> list:
    """A junction's internal lanes and crossings (not its walking areas)."""
    prefix = f":{node_id}_"
    return [lane for edge in net.getEdges(withInternal=True) if edge.getID().startswith(prefix)
            and edge.getFunction() in ("internal", "crossing") for lane in edge.getLanes()]


def _segments(shape) -> tuple[np.ndarray, np.ndarray]:
    pts = np.asarray(shape, dtype=float)
    return pts[:-1], np.diff(pts, axis=0)


def conflict_zones(net, route: SumoRoute, edges: list) -> np.ndarray:
    """(Z, 2) [s_in, s_out] [m]: where the route's centre line is within a lane width of a junction
    lane of another connection (or a pedestrian crossing) of a junction it passes, whose heading
    there differs by more than ``CROSSING_ANGLE`` from the route's either way (lanes alongside do
    not count), padded by ``ZONE_PAD`` m at both ends."""
    frame, own = route.frame, {p.lane for p in route.pieces}
    s = np.arange(0.0, frame.length, SAMPLE)
    x, y, h = frame.to_world(s, np.zeros_like(s))
    flagged = np.zeros(s.size, dtype=bool)
    internal = [p for p in route.pieces if p.internal]
    for node in {e.getToNode().getID() for e in edges[:-1]}:
        mine = [p for p in internal if p.edge.startswith(f":{node}_")]
        if not mine:
            continue
        near = (s >= min(p.s0 for p in mine) - ZONE_REACH) & (s <= max(p.s1 for p in mine) + ZONE_REACH)
        for lane in _junction_lanes(net, node):
            if lane.getID() in own or len(lane.getShape()) < 2:
                continue
            a, d = _segments(lane.getShape())  # (G, 2)
            p = np.stack([x[near], y[near]], axis=1)  # (N, 2)
            t = np.clip(np.einsum("ngk,gk->ng", p[:, None] - a, d) / np.maximum(np.sum(d * d, 1), 1e-12), 0.0, 1.0)
            dist = np.linalg.norm(p[:, None] - (a + t[..., None] * d), axis=2)  # (N, G)
            g = np.argmin(dist, axis=1)
            turn = np.abs((np.arctan2(d[g, 1], d[g, 0]) - h[near] + np.pi) % (2 * np.pi) - np.pi)
            hit = (dist[np.arange(g.size), g] <= lane.getWidth()) & (np.minimum(turn, np.pi - turn) > CROSSING_ANGLE)
            flagged[np.flatnonzero(near)[hit]] = True
    if not flagged.any():
        return np.zeros((0, 2))
    change = np.diff(np.concatenate([[0], flagged.astype(int), [0]]))
    starts, ends = s[np.flatnonzero(change == 1)], s[np.flatnonzero(change == -1) - 1]
    return np.stack([starts - ZONE_PAD, ends + ZONE_PAD], axis=1)


def _offset(lane, point: np.ndarray, heading: float) -> float:
    """Signed distance [m] (+ left of ``heading``) from ``point`` to the nearest point of a lane's centre line."""
    a, d = _segments(lane.getShape())
    t = np.clip(np.einsum("gk,gk->g", point - a, d) / np.maximum(np.sum(d * d, 1), 1e-12), 0.0, 1.0)
    foot = a + t[:, None] * d
    q = foot[int(np.argmin(np.linalg.norm(foot - point, axis=1)))] - point
    return float(-q[0] * np.sin(heading) + q[1] * np.cos(heading))


def lanes_beside(net, route: SumoRoute, s: float) -> tuple[np.ndarray, float, float]:
    """The lanes at frame position s as (L, 2) [offset r (+ left) from the route's centre line,
    direction (+1: the route's)], their median width [m] and the ego lane's speed limit [m/s].

    On an edge: its lanes the ego may use -- its own carriageway: the oncoming edge is not a lane
    of the ego's (a city street's driver does not overtake through it, and the traffic model keeps
    to any lane it is given), so crossing into it is a lane exit; in a junction: the route's
    internal lane alone, with the speed limit of the lane the route leaves the junction on (SUMO's
    speed on an internal lane is its own estimate of a turning speed; the driver's curve preference
    does that).  Past the route's end: no lane (the road ends)."""
    if s > route.end:
        return np.zeros((0, 2)), float("nan"), float("nan")
    i = route.piece_index(s)
    piece = route.pieces[i]
    lane = net.getLane(piece.lane)
    if piece.internal:
        after = next((p for p in route.pieces[i:] if not p.internal), piece)
        return np.array([[0.0, 1.0]]), float(lane.getWidth()), float(net.getLane(after.lane).getSpeed())
    x, y, h = route.frame.to_world(s, 0.0)
    point, heading = np.array([float(x), float(y)]), float(h)
    rows, widths = [], []
    for other in passenger_lanes(lane.getEdge()):
        rows.append([0.0 if other.getID() == piece.lane and not piece.to_lane else _offset(other, point, heading), 1.0])
        widths.append(float(other.getWidth()))
    limit_lane = net.getLane(piece.to_lane) if piece.to_lane else lane
    return np.array(rows), float(np.median(widths)), float(limit_lane.getSpeed())


def lane_ahead(net, route: SumoRoute, s: float, step: float, samples: int) -> np.ndarray:
    """(L, samples + 1) [m]: the offset r of each of :func:`lanes_beside`'s rows from the route's
    centre line at s + k * step (k = 0 .. samples; held at the edge's end beyond it) where the
    route's centre line moves from the lane it arrives on to the one it leaves by along the edge at
    s (the lanes cross the frame there, and a driver keeping its lane follows them); (0, 0) where
    they run parallel to it (every other edge, a junction, past the route's end)."""
    piece = route.piece_at(s) if s <= route.end else None
    if piece is None or piece.internal or not piece.to_lane:
        return np.zeros((0, 0))
    at = np.minimum(s + step * np.arange(samples + 1), piece.s1)
    return np.stack([_lane_offsets(net, route, float(v), piece) for v in at], axis=1)


def _lane_offsets(net, route: SumoRoute, s: float, piece: Piece) -> np.ndarray:
    """Offsets r [m] of the ego-usable lanes of a piece's edge from the route's centre line at s."""
    x, y, h = route.frame.to_world(s, 0.0)
    point = np.array([float(x), float(y)])
    return np.array([_offset(lane, point, float(h)) for lane in passenger_lanes(net.getLane(piece.lane).getEdge())])


def route_lane(net, route: SumoRoute, s: float) -> float:
    """[m] The offset r (+ left) from the route's centre line at frame position s of the centre of
    the lane the route leaves its edge by (the lane of the connection it takes at the edge's end:
    ``to_lane`` where the route changes lanes along the edge), as in :func:`lanes_beside`'s rows;
    NaN where there is no choice: in a junction, past the route's end, on an edge with one lane
    the ego may use."""
    if s > route.end:
        return float("nan")
    piece = route.pieces[route.piece_index(s)]
    lane = net.getLane(piece.lane)
    if piece.internal or len(passenger_lanes(lane.getEdge())) < 2:
        return float("nan")
    if not piece.to_lane:
        return 0.0
    x, y, h = route.frame.to_world(s, 0.0)
    return _offset(net.getLane(piece.to_lane), np.array([float(x), float(y)]), float(h))


def lanes_end(route: SumoRoute, s: float) -> float:
    """[m] The frame's s where the lanes of the edge at s end (the junction or the route's end
    ahead); NaN in a junction or past the route's end."""
    if s > route.end:
        return float("nan")
    piece = route.piece_at(s)
    return float("nan") if piece.internal else float(piece.s1)


def lane_on(net, route: SumoRoute, s: float, x: float, y: float) -> tuple[str, float]:
    """The lane a body centred at (x, y) [m] at frame position s is on, and its signed distance
    [m] (+ left of the lane's direction) from that lane's centre line (sumolib's shape, not the
    route frame): in a junction the route's internal lane there; on an edge the lane of that edge
    the ego may use whose centre line is nearest (the route's own lane or one beside it)."""
    piece = route.piece_at(s)
    lane = net.getLane(piece.lane)
    if not piece.internal:
        lanes = passenger_lanes(lane.getEdge())
        point = np.array([x, y])
        lane = min(lanes, key=lambda ln: abs(_distance(ln, point)))
    return lane.getID(), _signed_distance(lane, np.array([x, y]))


def _distance(lane, point: np.ndarray) -> float:
    a, d = _segments(lane.getShape())
    t = np.clip(np.einsum("gk,gk->g", point - a, d) / np.maximum(np.sum(d * d, 1), 1e-12), 0.0, 1.0)
    return float(np.min(np.linalg.norm(a + t[:, None] * d - point, axis=1)))


def _signed_distance(lane, point: np.ndarray) -> float:
    """Distance [m] from ``point`` to a lane's centre line, + on its left (the side of the nearest segment)."""
    a, d = _segments(lane.getShape())
    t = np.clip(np.einsum("gk,gk->g", point - a, d) / np.maximum(np.sum(d * d, 1), 1e-12), 0.0, 1.0)
    gaps = np.linalg.norm(a + t[:, None] * d - point, axis=1)
    g = int(np.argmin(gaps))
    side = d[g, 0] * (point[1] - a[g, 1]) - d[g, 1] * (point[0] - a[g, 0])
    return float(gaps[g] if side >= 0.0 else -gaps[g])


def _lane_profile(net, lane_id: str, cache: dict):
    """(s, curvature, shape length / SUMO length, heading) of a lane's centre line, cached per
    lane; (None, None, 1, None) for an unknown lane or one of fewer than 3 points (straight)."""
    profile = cache.get(lane_id)
    if profile is None:
        try:
            lane = net.getLane(lane_id)
        except (KeyError, AttributeError, ValueError):
            lane = None
        shape = None if lane is None else lane.getShape()
        if shape is None or len(shape) < 3:
            profile = (None, None, 1.0, None)
        else:
            pts = densify(shape)
            seg = np.diff(pts, axis=0)
            s = np.concatenate([[0.0], np.cumsum(np.linalg.norm(seg, axis=1))])
            heading = np.unwrap(np.arctan2(seg[:, 1], seg[:, 0]))
            heading = np.concatenate([[heading[0]], 0.5 * (heading[:-1] + heading[1:]), [heading[-1]]])
            profile = (s, smoothed_curvature(s, heading), s[-1] / max(lane.getLength(), 1e-9), heading)
        cache[lane_id] = profile
    return profile


def lane_curvature(net, lane_id: str, position: float, cache: dict) -> float:
    """Curvature [1/m] (+ left) of a SUMO lane at lane position ``position`` [m] (0 on a straight
    lane, or an unknown one); per-lane profiles are kept in ``cache``."""
    s, kappa, scale, _ = _lane_profile(net, lane_id, cache)
    return 0.0 if s is None else float(np.interp(position * scale, s, kappa))


def lane_turn_left(net, lane_id: str, position: float, cache: dict) -> float:
    """[rad] How far a SUMO lane still turns from lane position ``position`` [m] to its end (the
    size of its heading change; 0 on a straight lane, inf on an unknown one): a road user on a
    junction's turn is predicted along the bend only that far, then straight on (along the bend's
    curvature for the whole horizon a car turning at a junction went round a full circle, into the
    ego waiting there)."""
    try:
        net.getLane(lane_id)
    except (KeyError, AttributeError, ValueError):
        return float("inf")
    s, _, scale, heading = _lane_profile(net, lane_id, cache)
    return 0.0 if s is None else float(abs(heading[-1] - np.interp(position * scale, s, heading)))


def lane_rest_curvature(net, lane_id: str, position: float, cache: dict) -> float:
    """Mean curvature [1/m] (+ left) of a SUMO lane from lane position ``position`` [m] to its end:
    its heading change there over the length left (0 on a straight lane, an unknown one, or at its
    end)."""
    s, _, scale, heading = _lane_profile(net, lane_id, cache)
    if s is None:
        return 0.0
    at = min(max(position * scale, 0.0), float(s[-1]))
    left = float(s[-1]) - at
    return float(heading[-1] - np.interp(at, s, heading)) / left if left > 1e-6 else 0.0


def lane_bend(net, lane_id: str, cache: dict, position: float = 0.0) -> tuple[float, float]:
    """(mean curvature [1/m] (+ left), how far it turns [rad]) of a junction's turn from lane
    position ``position`` [m] of its internal lane ``lane_id`` to the turn's end: that lane and the
    internal lanes after it (SUMO splits a turn that waits inside the junction in two) -- the mean,
    as SUMO draws a turn as a few straight segments, at whose straights the local curvature is 0;
    (0, 0) for a straight or unknown lane."""
    change = length = 0.0
    for _ in range(4):  # a turn has one or two internal lanes
        try:
            lane = net.getLane(lane_id)
        except (KeyError, AttributeError, ValueError):
            break
        s, _, scale, heading = _lane_profile(net, lane_id, cache)
        if s is None:
            length += max(float(lane.getLength()) - position, 0.0)
        else:
            at = min(max(position * scale, 0.0), float(s[-1]))
            change += float(heading[-1] - np.interp(at, s, heading))
            length += float(s[-1]) - at
        onward = lane.getOutgoing()
        lane_id, position = (onward[0].getViaLaneID() if onward else ""), 0.0
        if not lane_id.startswith(":"):
            break
    return (change / length if length > 1e-6 else 0.0), abs(change)


def _direction(lane, end: bool) -> float:
    """[rad] the direction of a sumolib lane's first (or last) shape segment."""
    pts = np.asarray(lane.getShape(), dtype=float)
    d = pts[-1] - pts[-2] if end else pts[1] - pts[0]
    return float(np.arctan2(d[1], d[0]))


def link_turn(net, from_lane: str, via: str, to_lane: str, cache: dict) -> tuple[float, float]:
    """(mean curvature [1/m] (+ left), angle [rad]) of the junction turn from the end of lane
    ``from_lane`` through internal lane ``via`` (and the ones after it) to the start of
    ``to_lane``: the angle between the two lanes' directions there (the internal lanes' own
    shapes start and end a little into the turn), over the internal lanes' length; (0, 0) when a
    lane is unknown."""
    try:
        a, b = net.getLane(from_lane), net.getLane(to_lane)
    except (KeyError, AttributeError, ValueError):
        return 0.0, 0.0
    change = float(np.angle(np.exp(1j * (_direction(b, False) - _direction(a, True)))))
    length = 0.0
    lane_id = via
    for _ in range(4):
        try:
            lane = net.getLane(lane_id)
        except (KeyError, AttributeError, ValueError):
            break
        length += float(lane.getLength())
        onward = lane.getOutgoing()
        lane_id = onward[0].getViaLaneID() if onward else ""
        if not lane_id.startswith(":"):
            break
    return (change / length if length > 1e-6 else 0.0), abs(change)


__all__ = ["CROSSING_ANGLE", "CURVATURE_WINDOW", "LANE_CHANGE", "Piece", "StopLine", "SumoRoute", "build_route",
           "choose_connections", "conflict_zones", "densify", "lane_ahead", "lane_bend", "lane_curvature", "lane_on",
           "lane_turn_left", "lanes_beside", "lanes_end", "link_turn", "passenger_connections", "passenger_lanes",
           "route_lane", "smoothed_curvature"]
