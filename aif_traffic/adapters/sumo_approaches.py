"""The approaches to the ego's route on a SUMO net (:class:`route.Approach`) and who gives way on them.

An approach is where a car the driver cannot see could come from at a junction the route passes:
the lane of another connection of that junction whose internal lanes cross or merge into the
route's centre line, traced upstream from where they first meet it -- back through the
connection's internal lanes, its incoming lane and that lane's predecessors (the connection into
it that turns least), ``route.APPROACH`` m in all -- in the traffic world's road frame (SUMO's x,
y), with the speed limit of the connection's incoming lane.  "Meet": a point of the connection's
internal lanes within its lane's width of the route's centre line near that junction, their
headings differing by more than ``CROSSING_ANGLE`` either way (as the route's conflict zones,
:func:`sumo_route.conflict_zones`; lanes alongside do not count).  Connections from the edge the
route arrives on leave the route (they diverge from it), and a junction without internal lanes
(a net built without them) has no approaches; only lanes passenger cars may use are approaches.

Who gives way (:func:`gives_way`), from SUMO's right of way at the junction: the link states
``traci.lane.getLinks`` reports each step and the junction's logic in the net (``<request
response>``, sumolib's ``Node.forbids``).  A link whose signal is red for it (``r``, ``u``)
stops at its stop line; a link with a green or unregulated major state (``G``, ``M``) or amber
(``Y``, ``y``: a car may still go through) does not give way; any other state (a minor green
``g``, a minor or equal-priority link ``m``, ``=``, a stop or all-way stop ``s``, ``w``, a zipper
``Z``, a light that is off ``o``, ``O``) gives way to the ego's link where the junction's logic
says it must yield to it and the ego's link need not yield to it (a right-before-left junction's
link from the left; a left turn against the ego's straight green; the minor road at a priority
junction).  The traffic world reports an approach as *open* (``Observation.approach_open``) where
it does not give way, the ego has not passed where it meets the route that point lies within
``REACH`` m ahead of the ego (a hidden car at a junction beyond it cannot reach the ego's path
within the planning horizon; the model still keeps its front there) and the ego's own light there
is not red while it is before its stop line (it stops there; nothing crossing beyond the line can
meet it).

Pure geometry and junction logic on sumolib objects; knows no libsumo.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from aif_traffic.adapters.sumo_route import SumoRoute, VCLASS, choose_connections
from aif_traffic.route import APPROACH, CROSSING_ANGLE, Approach, densify

REACH = APPROACH  # [m] ahead of the ego within which an approach's meeting point is open
NEAR_JUNCTION = 20.0  # [m] of the route before and after a junction's internal lanes searched for a meeting point
RED = frozenset("ru")  # red, red-yellow: the link's vehicles stop at their stop line
PRIORITY = frozenset("GMYy")  # green or unregulated major, amber: the link's vehicles go on regardless


@dataclass(frozen=True)
class ApproachLink:
    """Which junction link an approach's cars take and the ego's link there.

    junction: the node id; lane, via: the approach's incoming lane and its connection's first
    internal lane (a link of ``traci.lane.getLinks(lane)`` is named by its via lane); ego_lane,
    ego_via: the same for the ego's connection; meets: the route frame's s [m] where the approach
    meets the route's centre line; stop: the route frame's s [m] of the ego's stop line at that
    junction (where its incoming lane ends); foe_yields: the junction's logic makes the approach's
    link yield to the ego's; ego_yields: it makes the ego's link yield to the approach's."""

    junction: str
    lane: str
    via: str
    ego_lane: str
    ego_via: str
    meets: float
    stop: float
    foe_yields: bool
    ego_yields: bool


def _normal(lane) -> bool:
    return lane.getEdge().getFunction() == ""


def _via_lanes(net, connection) -> list:
    """A connection's internal lanes in driving order (its via and the vias after it)."""
    lanes, via, target = [], connection.getViaLaneID(), connection.getToLane()
    while via and len(lanes) < 8:
        lane = net.getLane(via)
        lanes.append(lane)
        onward = [c for c in lane.getOutgoing() if c.getToLane() == target]
        via = onward[0].getViaLaneID() if onward else ""
    return lanes


def _heading(a: np.ndarray, b: np.ndarray) -> float:
    return float(np.arctan2(b[1] - a[1], b[0] - a[0]))


def _predecessor(net, lane, seen: set):
    """The connection into a normal lane from a normal lane passenger cars may use that turns least
    into it (its from lane not yet in ``seen``), or None."""
    shape = np.asarray(lane.getShape(), dtype=float)
    start = _heading(shape[0], shape[1])
    best, best_turn = None, np.inf
    for edge, connections in lane.getEdge().getIncoming().items():
        if edge.getFunction() != "":
            continue
        for c in connections:
            src = c.getFromLane()
            if c.getToLane() != lane or not src.allows(VCLASS) or src.getID() in seen:
                continue
            s = np.asarray(src.getShape(), dtype=float)
            turn = abs((_heading(s[-2], s[-1]) - start + np.pi) % (2.0 * np.pi) - np.pi)
            if turn < best_turn:
                best, best_turn = c, turn
    return best


def _right_of_way(node, ego, foe) -> tuple[bool, bool, int]:
    """(the foe's link yields to the ego's, the ego's to the foe's, the foe's link index) from the
    junction's logic (the net's ``<request response>``); a junction without logic for them (no
    request rows: a dead end, a hand-edited net) decides nothing: (False, False, -1)."""
    try:
        return bool(node.forbids(ego, foe)), bool(node.forbids(foe, ego)), int(node.getLinkIndex(foe))
    except (KeyError, IndexError, ValueError):
        return False, False, -1


def _upstream(net, connection, meet: np.ndarray, length: float) -> np.ndarray:
    """The driving-order polyline (K, 2) [m] that ends at the meeting point: ``meet`` (the
    connection's internal lanes up to it), preceded by its incoming lane and that lane's
    predecessors with their internal lanes until it is ``length`` m long."""
    parts, total = [meet], float(np.sum(np.linalg.norm(np.diff(meet, axis=0), axis=1)))
    lane, seen = connection.getFromLane(), set()
    while total < length and lane is not None and lane.getID() not in seen:
        seen.add(lane.getID())
        shape = np.asarray(lane.getShape(), dtype=float)
        parts.insert(0, shape)
        total += float(np.sum(np.linalg.norm(np.diff(shape, axis=0), axis=1)))
        before = _predecessor(net, lane, seen) if total < length else None
        if before is None:
            break
        for via in reversed(_via_lanes(net, before)):
            vs = np.asarray(via.getShape(), dtype=float)
            parts.insert(0, vs)
            total += float(np.sum(np.linalg.norm(np.diff(vs, axis=0), axis=1)))
        lane = before.getFromLane()
    return np.concatenate(parts)


def _meeting(path: np.ndarray, width: float, frame, window: tuple[float, float]) -> tuple[int, float] | None:
    """The first point of a connection's internal lanes (``path`` (K, 2), 1 m apart) within
    ``width`` of the route's centre line between s in ``window``, heading apart by more than
    CROSSING_ANGLE either way: (its index, the route's s there), or None."""
    s = np.arange(window[0], window[1], 1.0)
    if path.shape[0] < 2 or s.size < 2:
        return None
    x, y, h = frame.to_world(s, np.zeros_like(s))
    route = np.stack([x, y], axis=1)  # (R, 2)
    dist = np.linalg.norm(path[:, None, :] - route[None], axis=2)  # (K, R)
    nearest = np.argmin(dist, axis=1)
    seg = np.diff(path, axis=0)
    own = np.arctan2(seg[:, 1], seg[:, 0])
    own = np.concatenate([own, own[-1:]])
    turn = np.abs((own - h[nearest] + np.pi) % (2.0 * np.pi) - np.pi)
    hit = (dist[np.arange(path.shape[0]), nearest] <= width) & (np.minimum(turn, np.pi - turn) > CROSSING_ANGLE)
    if not hit.any():
        return None
    k = int(np.argmax(hit))
    return k, float(s[nearest[k]])


def route_approaches(net, route: SumoRoute, length: float = APPROACH) -> tuple[tuple[Approach, ...], tuple[ApproachLink, ...]]:
    """The approaches to the route at each junction it passes (see the module docstring) and their
    links, in the order of the route's junctions (then the junction's link order).  ``net``: a
    sumolib net read with its internal lanes."""
    edges = [net.getEdge(e) for e in route.edges]
    chosen = choose_connections(edges)
    approaches: list[Approach] = []
    links: list[ApproachLink] = []
    for k, ego in enumerate(chosen):
        node = edges[k].getToNode()
        mine = [p for p in route.pieces if p.internal and p.edge.startswith(f":{node.getID()}_")]
        if not mine or not ego.getViaLaneID():
            continue
        window = (max(min(p.s0 for p in mine) - NEAR_JUNCTION, 0.0), min(max(p.s1 for p in mine) + NEAR_JUNCTION,
                                                                           route.frame.length))
        rows = []
        stop = min(p.s0 for p in mine)
        for c in node.getConnections():
            src = c.getFromLane()
            if (not _normal(src) or src.getEdge() is edges[k] or not src.allows(VCLASS)
                    or not c.getToLane().allows(VCLASS) or not c.getViaLaneID()):
                continue
            vias = _via_lanes(net, c)
            path = np.concatenate([densify(v.getShape()) for v in vias])
            met = _meeting(path, float(vias[0].getWidth()), route.frame, window)
            if met is None:
                continue
            i, meets = met
            try:
                approach = Approach.upstream(_upstream(net, c, path[: i + 1], length), float(src.getSpeed()), length)
            except ValueError:  # a degenerate lane shape (fewer than two distinct points): no approach
                continue
            foe_yields, ego_yields, index = _right_of_way(node, ego, c)
            rows.append((index, len(rows), approach, ApproachLink(
                junction=node.getID(), lane=src.getID(), via=c.getViaLaneID(), ego_lane=ego.getFromLane().getID(),
                ego_via=ego.getViaLaneID(), meets=meets, stop=stop, foe_yields=foe_yields, ego_yields=ego_yields)))
        for _, _, approach, link in sorted(rows, key=lambda r: r[:2]):
            approaches.append(approach)
            links.append(link)
    return tuple(approaches), tuple(links)


def gives_way(link: ApproachLink, state: str) -> bool:
    """Whether the approach's cars give way to the ego now, its link in SUMO state ``state`` (see
    the module docstring): red for it, or a minor state where the junction's logic makes it yield
    to the ego's link and not the ego's to it."""
    if state in RED:
        return True
    if state in PRIORITY or not state:
        return False
    return link.foe_yields and not link.ego_yields


def open_approaches(links: tuple[ApproachLink, ...], states: dict[tuple[str, str], str], s: float,
                    half_length: float) -> np.ndarray:
    """(A,) bool per approach: open (a hidden car on it may come into the route regardless of the
    ego) -- it does not give way (``states``: (lane, via) -> the link's SUMO state now; a link
    not in it is taken as not giving way), the ego's rear (s - ``half_length`` [m]) has not passed
    its meeting point, that lies within ``REACH`` m ahead of the ego's s [m], and the ego's own
    link there is not red while its front (s + ``half_length``) is before its stop line (the ego
    stops at that line: nothing crossing beyond it can meet it)."""
    out = np.zeros(len(links), dtype=bool)
    for j, ln in enumerate(links):
        if not s - half_length <= ln.meets <= s + REACH:
            continue
        if states.get((ln.ego_lane, ln.ego_via), "") in RED and s + half_length <= ln.stop:
            continue
        out[j] = not gives_way(ln, states.get((ln.lane, ln.via), ""))
    return out


__all__ = ["ApproachLink", "REACH", "gives_way", "open_approaches", "route_approaches"]
