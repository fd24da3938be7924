"""Pedestrian sites on a SUMO network: where a site's person enters and how it crosses the road,
and the sites taken from the network's pedestrian crossings.

A site is a point near the ego's route where a person may wait and step out.  Its person enters
SUMO at the *sidewalk point nearest the site* (on a lane of a normal edge that persons may use,
at least ``EDGE_MARGIN`` from the lane's ends), not at an edge's end, and crosses:

- over a **crossing** of the net when one of the crossing's two ends lies within
  ``CROSSING_REACH`` of the site: it starts on the sidewalk at the crossing's near end (of an
  edge the crossing crosses where one has a sidewalk) and walks, routed by SUMO, over the crossing
  to the far sidewalk, ``ARRIVAL_IN`` past the crossing's far end;
- otherwise **straight across** the road (mid-block, where SUMO has no crossing to route it over):
  from its sidewalk point along the sidewalk's left normal (towards the road: a sidewalk is the
  rightmost lane of its edge) to the first other sidewalk that normal meets within
  ``MAX_CROSSING``, under ``person.moveToXY`` at the scenario's walking speed.

:func:`crossing_sites` gives the sites of ``world.pedestrian_sites = "from_crossings"``: the
crossings that cross an edge of the ego's route, in route order, each at its end on the right
of the route's direction of travel (the kerb the ego passes).

Everything here is in SUMO's frame (x east, y north) [m]; the worlds shift it to their road frame.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from aif_traffic.scenario import ScenarioError

CROSSING_REACH = 4.0  # [m] a crossing whose end lies this close to a site is the site's crossing
EDGE_MARGIN = 0.5  # [m] a person enters at least this far from its sidewalk lane's ends
ARRIVAL_IN = 3.0  # [m] along the far sidewalk past the crossing's far end, where the person stops
MAX_CROSSING = 40.0  # [m] the farthest a straight walk looks for the sidewalk across the road


@dataclass(frozen=True)
class SiteWalk:
    """How a site's person enters SUMO and crosses the road (SUMO frame).

    edge, pos: the sidewalk edge and lane position [m] it enters at; start: (x, y) of that point
    [m]; crossing: the id of the crossing it walks over ("" for a straight walk); to_edge,
    arrival: the far sidewalk edge and lane position [m] its walk over the crossing ends at;
    target: (x, y) [m] where a straight walk ends (NaN over a crossing)."""

    edge: str
    pos: float
    start: tuple[float, float]
    crossing: str = ""
    to_edge: str = ""
    arrival: float = 0.0
    target: tuple[float, float] = (math.nan, math.nan)

    @property
    def heading(self) -> float:
        """[rad] direction of a straight walk (counter-clockwise from +x; 0 over a crossing)."""
        if self.crossing:
            return 0.0
        return math.atan2(self.target[1] - self.start[1], self.target[0] - self.start[0])

    @property
    def length(self) -> float:
        """[m] of a straight walk (0 over a crossing)."""
        return 0.0 if self.crossing else math.dist(self.start, self.target)


def sidewalks(net) -> list:
    """The lanes of the net's normal edges that persons may walk on, in the net's order."""
    return [lane for edge in net.getEdges() if edge.getFunction() == "" for lane in edge.getLanes()
            if lane.allows("pedestrian")]


def crossings(net) -> list:
    """The net's pedestrian crossings (edges of function "crossing"), in the net's order."""
    return [edge for edge in net.getEdges(withInternal=True) if edge.getFunction() == "crossing"]


def _inside(lane, pos: float) -> float:
    """A lane position [m] kept ``EDGE_MARGIN`` from the lane's ends."""
    return min(max(pos, EDGE_MARGIN), max(lane.getLength() - EDGE_MARGIN, EDGE_MARGIN))


def _lane_point(lane, point: tuple[float, float], margin: bool = True) -> tuple[float, float, tuple[float, float]]:
    """(distance [m], lane position [m], (x, y) [m]) of the point of ``lane``'s centre line nearest
    ``point``, the position kept ``EDGE_MARGIN`` from the lane's ends unless ``margin`` is False
    (SUMO's lane positions scale with the lane's length where its shape is longer or shorter)."""
    from sumolib import geomhelper

    shape = lane.getShape()
    offset, dist = lane.getClosestLanePosAndDist(point)
    scale = lane.getLength() / max(geomhelper.polyLength(shape), 1e-9)
    pos = _inside(lane, offset * scale) if margin else offset * scale
    x, y = geomhelper.positionAtShapeOffset(shape, pos / scale)
    return float(dist), float(pos), (float(x), float(y))


def _nearest(lanes: list, point: tuple[float, float], margin: bool = True):
    """(lane, lane position [m], (x, y) [m]) of the lane point nearest ``point`` (``margin``: see
    :func:`_lane_point`); ties to the first."""
    best = None
    for lane in lanes:
        dist, pos, xy = _lane_point(lane, point, margin)
        if best is None or dist < best[0] - 1e-9:
            best = (dist, lane, pos, xy)
    return best[1:]


def _crossing_near(net, point: tuple[float, float]):
    """(crossing edge, near end, far end) of the crossing with an end nearest ``point`` within
    CROSSING_REACH, or None."""
    best = None
    for edge in crossings(net):
        shape = edge.getLanes()[0].getShape()
        ends = sorted((shape[0], shape[-1]), key=lambda p: math.dist(p, point))
        dist = math.dist(ends[0], point)
        if dist <= CROSSING_REACH and (best is None or dist < best[0] - 1e-9):
            best = (dist, edge, tuple(ends[0]), tuple(ends[1]))
    return None if best is None else best[1:]


def _walk_over(crossing, near: tuple[float, float], far: tuple[float, float], walkable: list) -> SiteWalk:
    crossed = {e.getID() for e in crossing.getCrossingEdges()}
    on_crossed = [lane for lane in walkable if lane.getEdge().getID() in crossed]
    lane, pos, xy = _nearest(on_crossed or walkable, near)
    others = [w for w in (on_crossed or walkable) if w.getEdge() is not lane.getEdge()] or \
             [w for w in walkable if w.getEdge() is not lane.getEdge()]
    to_lane, to_pos, _ = _nearest(others, far, margin=False)
    inward = ARRIVAL_IN if to_pos < to_lane.getLength() / 2.0 else -ARRIVAL_IN  # away from the crossing
    arrival = _inside(to_lane, to_pos + inward)
    return SiteWalk(lane.getEdge().getID(), pos, xy, crossing.getID(), to_lane.getEdge().getID(), arrival)


def _ray_hit(origin: np.ndarray, direction: np.ndarray, shape: list) -> float:
    """[m] along the ray from ``origin`` (unit ``direction``) to its first crossing of the polyline
    ``shape``, inf when it misses it."""
    pts = np.asarray(shape, dtype=float)
    a, d = pts[:-1], pts[1:] - pts[:-1]  # (S, 2) segment starts and spans
    rel = a - origin
    denom = direction[0] * d[:, 1] - direction[1] * d[:, 0]
    ok = np.abs(denom) > 1e-12
    safe = np.where(ok, denom, 1.0)
    t = (rel[:, 0] * d[:, 1] - rel[:, 1] * d[:, 0]) / safe  # along the ray
    u = (rel[:, 0] * direction[1] - rel[:, 1] * direction[0]) / safe  # along the segment, 0..1
    hit = ok & (t > 1e-6) & (u >= 0.0) & (u <= 1.0)
    return float(t[hit].min()) if hit.any() else math.inf


def _walk_straight(point: tuple[float, float], walkable: list, where: tuple[str, str]) -> SiteWalk:
    from sumolib import geomhelper

    lane, pos, xy = _nearest(walkable, point)
    scale = lane.getLength() / max(geomhelper.polyLength(lane.getShape()), 1e-9)
    angle = geomhelper.rotationAtShapeOffset(lane.getShape(), pos / scale)  # [rad] the sidewalk's direction
    direction = np.array([-math.sin(angle), math.cos(angle)])  # its left normal: towards the road
    origin = np.array(xy)
    hits = [(_ray_hit(origin, direction, other.getShape()), other) for other in walkable
            if other.getEdge() is not lane.getEdge()]
    reach = min((t for t, _ in hits), default=math.inf)
    if reach > MAX_CROSSING:
        raise ScenarioError(*where, f"a sidewalk across the road within {MAX_CROSSING:g} m of the sidewalk point "
                            f"nearest the site (on {lane.getID()} at {pos:.1f} m), or a crossing within "
                            f"{CROSSING_REACH:g} m of the site", found="none")
    target = origin + reach * direction
    return SiteWalk(lane.getEdge().getID(), pos, xy, target=(float(target[0]), float(target[1])))


def site_walk(net, point: tuple[float, float], where: tuple[str, str]) -> SiteWalk:
    """How the person of a site at ``point`` (SUMO frame [m]) enters and crosses (the module's
    docstring).  ``where``: (file, key) for the one-line error of a net with no sidewalk near it."""
    walkable = sidewalks(net)
    if not walkable:
        raise ScenarioError(*where, "a network with sidewalks (lanes persons may use) for the site's person",
                            found="none")
    near = _crossing_near(net, point)
    if near is not None:
        return _walk_over(near[0], near[1], near[2], walkable)
    return _walk_straight(point, walkable, where)


@dataclass(frozen=True)
class CrossingSite:
    """A crossing of the ego's route as a pedestrian site: the crossing's id, its end on the right
    of the route (x, y) [m, SUMO frame] and its offset along the route's edges [m]."""

    crossing: str
    x: float
    y: float
    offset: float


def crossing_sites(net, edge_ids: list[str]) -> list[CrossingSite]:
    """The crossings that cross an edge of the route ``edge_ids``, in route order (by the offset
    of the crossing's middle along the route's edge shapes), each at its end on the right of the
    route's direction of travel there."""
    from sumolib import geomhelper

    on_route = set(edge_ids)
    route_shape: list = []
    for eid in edge_ids:
        route_shape.extend(net.getEdge(eid).getShape())
    sites = []
    for edge in crossings(net):
        if not on_route & {e.getID() for e in edge.getCrossingEdges()}:
            continue
        shape = edge.getLanes()[0].getShape()
        a, b = np.asarray(shape[0], dtype=float), np.asarray(shape[-1], dtype=float)
        middle = (a + b) / 2.0
        offset = float(geomhelper.polygonOffsetWithMinimumDistanceToPoint(tuple(middle), route_shape))
        angle = geomhelper.rotationAtShapeOffset(route_shape, offset)
        ahead = np.array([math.cos(angle), math.sin(angle)])
        right = a if ahead[0] * (a - middle)[1] - ahead[1] * (a - middle)[0] < 0.0 else b
        sites.append(CrossingSite(edge.getID(), float(right[0]), float(right[1]), offset))
    return sorted(sites, key=lambda s: s.offset)


__all__ = ["ARRIVAL_IN", "CROSSING_REACH", "CrossingSite", "EDGE_MARGIN", "MAX_CROSSING", "SiteWalk", "crossing_sites",
           "crossings", "sidewalks", "site_walk"]
