"""A scenario's SUMO files and the ego's route on the network, checked before SUMO starts.

:func:`prepare` finds the scenario's ``.sumocfg``, reads the files it names (as SUMO does, relative
to it), reads the network with sumolib and resolves the ego's route: ``ego.edges``, else the route
``ego.route`` of the route or additional files, else the route ``"east"`` (the shipped networks).
The route's edges must exist and connect (a connection of the net from each edge to the next), its
ego lane (the leftmost lane of each edge) must let passenger cars drive and be
``world.lane_width`` wide, and the ego must start on it.  ``aif-traffic validate`` and the SUMO
worlds run the same checks; each failure is a one-line :class:`ScenarioError` naming the file and
the key, and a route too short for the scenario's duration is a warning.

The occlusion and time-sharing worlds drive a route whose ego lane runs along +x at one y on every
edge along SUMO's x axis (the road frame is SUMO's frame shifted by the ego lane's y, as the
shipped networks have it), and any other route in its lane frame (:class:`RoadFrame`: x the arc
length along the route's centre line from its start, y to its left; the lanes from
:func:`~aif_traffic.adapters.sumo_route.build_route`, junction internal lanes included).  The
scenario's occluders and pedestrian sites are in that road frame too (:func:`check_near_route`:
on the route's stretch, within ``SITE_REACH`` of the ego lane's centre; ``from_crossings`` sites
are the crossings' ends in it).  A pedestrian site's person enters at the sidewalk point nearest
the site (mapped to SUMO through the frame) and crosses over a crossing there or straight across
(:mod:`aif_traffic.adapters.sumo_sites`).  The traffic model's world
(:mod:`aif_traffic.adapters.sumo_traffic`) drives any route in its lane frame and reuses the
route checks here (:func:`route_ids`, :func:`route_edges`).
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from aif_traffic.adapters.sumo_sites import SiteWalk, crossing_sites, site_walk
from aif_traffic.adapters.sumo_options import ParsedOption, parse_options
from aif_traffic.adapters.sumo_route import LANE_CHANGE, StopLine, build_route, passenger_connections, passenger_lanes
from aif_traffic.route import RouteFrame
from aif_traffic.resources import DATA
from aif_traffic.scenario import EGO_LENGTH, PedestrianSite, Scenario, ScenarioError, check_scenario
from aif_traffic.sumo_config import SumoFiles, check_inputs_only, read_files, routes_in, vtype_ids

ROOT = Path(__file__).resolve().parent.parent.parent
DEFAULT_ROUTE = "east"  # the ego's route when the scenario names none (the shipped networks)
ALONG_X_TOLERANCE = 0.01  # [m] how far an ego lane's shape may stray from its y and still run along x
ROUND_TRIP = 0.5  # [m] a SUMO point whose lane-frame (s, r) maps back this close to it lies in the frame
NEAR_ROUTE = 20.0  # [m] stopped vehicles farther than this from a route frame's centre line occlude nothing there
SITE_REACH = 10.0  # [m] the farthest a pedestrian site or an occluder may lie from the ego lane's centre (|road y|)


@dataclass(frozen=True)
class RoadFrame:
    """The road frame of the occlusion and time-sharing worlds on SUMO (x along the ego's route, y
    to its left) and SUMO's frame.

    route None (a route whose ego lane runs along SUMO's +x at one y): road x = SUMO x, road y =
    SUMO y - ``lane_offset``, headings alike, computed exactly as before the route frame came (the
    shipped networks' CSVs are unchanged).  Otherwise the route's lane frame (:class:`RouteFrame`
    from sumolib's lane shapes and junction internal lanes): road x = s, the arc length along the
    route's centre line from its start [m], road y = r to its left [m], headings relative to the
    centre line's."""

    lane_offset: float = 0.0
    route: RouteFrame | None = None

    @property
    def keep_route(self) -> int:
        """moveToXY's keepRoute: 2 (the exact position) along x; 3 (on the vehicle's own route, at
        the exact position) in a route frame, where the nearest lane may be another road's."""
        return 2 if self.route is None else 3

    def to_sumo(self, x: float, y: float, heading: float = 0.0) -> tuple[float, float, float]:
        """SUMO x, y [m] and heading [rad, counter-clockwise from east] of a road-frame pose."""
        if self.route is None:
            return x, y + self.lane_offset, heading
        sx, sy, h = self.route.to_world(x, y)
        return float(sx), float(sy), heading + float(h)

    def from_sumo(self, x: float, y: float, heading: float = 0.0) -> tuple[float, float, float]:
        """The road-frame pose of a SUMO x, y [m] and heading [rad]."""
        if self.route is None:
            return x, y - self.lane_offset, heading
        s, r = self.route.to_frame(x, y)
        return s, r, heading - float(self.route.pose(s)[2])

    def near(self, x: float, y: float, band: float) -> bool:
        """Whether the SUMO point (x, y) [m] lies within ``band`` [m] of the route's centre line
        and maps into its lane frame and back to itself (within ``ROUND_TRIP`` m: not beyond a
        corner's outside, where the frame's (s, r) stand for another point).  Along x: always."""
        if self.route is None:
            return True
        s, r = self.route.to_frame(x, y)
        bx, by, _ = self.route.to_world(s, r)
        return abs(r) <= band and math.hypot(float(bx) - x, float(by) - y) <= ROUND_TRIP

    def front(self, x: float, y: float, heading: float, length: float) -> tuple[float, float, float]:
        """SUMO x, y of the front of a body whose centre is at road-frame (x, y) with ``heading``
        [rad] and ``length`` [m] (SUMO places vehicles by their front), and its SUMO angle [deg
        clockwise from north]."""
        if self.route is None:
            fx, fy, _ = self.to_sumo(x + length / 2.0 * math.cos(heading), y + length / 2.0 * math.sin(heading))
            return fx, fy, 90.0 - math.degrees(heading)
        cx, cy, h = self.to_sumo(x, y, heading)
        return cx + length / 2.0 * math.cos(h), cy + length / 2.0 * math.sin(h), 90.0 - math.degrees(h)

    def centre(self, front: tuple[float, float], angle: float, length: float) -> tuple[float, float, float]:
        """The road-frame centre x, y [m] and heading [rad] of a SUMO body from its front [m] and
        SUMO angle [deg clockwise from north]."""
        heading = math.radians(90.0 - angle)
        cx, cy = front[0] - length / 2.0 * math.cos(heading), front[1] - length / 2.0 * math.sin(heading)
        return self.from_sumo(cx, cy, heading)


@dataclass(frozen=True)
class EgoRoute:
    """The ego's route on the network, in SUMO's frame.

    edges: edge ids in driving order; key: the scenario key it came from (``ego.edges`` or
    ``ego.route``); lane: the ego lane of the first edge; lane_offset: SUMO y of the ego lane's
    centre [m] (along x; 0 in a route frame); x_range: road x of the ego lane's start on the first
    edge and end on the last [m]; start_x: the ego's centre at the start, road frame [m];
    start_speed [m/s]; frame: the road frame (:class:`RoadFrame`); lanes: the lanes the ego drives,
    in order (each edge's ego lane; in a route frame its junctions' internal lanes too);
    stop_lines: the route's traffic lights (:class:`~aif_traffic.adapters.sumo_route.StopLine`),
    each at its stop line's road x [m] (s in a route frame, SUMO x along +x).
    lane_changes: [x_from, x_to] [m] of each stretch of a route frame along which its centre line
    moves from one lane to the next (``sumo_route.LANE_CHANGE`` m about an edge's middle) -- the
    lane changes of a driver without lanes, who keeps to the frame's centre line: outside them it
    is on a lane's centre line.
    """

    edges: tuple[str, ...]
    key: str
    lane: str
    lane_offset: float
    x_range: tuple[float, float]
    start_x: float
    start_speed: float
    frame: RoadFrame = RoadFrame()
    lanes: tuple[str, ...] = ()
    stop_lines: tuple[StopLine, ...] = ()
    lane_changes: tuple[tuple[float, float], ...] = ()

    @property
    def axes(self) -> tuple[str, str]:
        """The names of the road frame's coordinates: ("x", "y") along +x (SUMO's, shifted), ("s",
        "r") in a route's lane frame."""
        return ("x", "y") if self.frame.route is None else ("s", "r")


@dataclass(frozen=True)
class SumoSetup:
    """What a SUMO world needs from its files, read and checked once.

    net: the sumolib network; walks: per pedestrian site, how its person enters and crosses (the
    occlusion world's); warnings: one line each, for the log or ``aif-traffic validate``; sites:
    the pedestrian sites in the road frame (the scenario's, or those taken from the net's crossings);
    options: the scenario's ``world.sumo_options`` (:func:`~aif_traffic.adapters.sumo_options.parse_options`)."""

    files: SumoFiles
    net: Any
    route: EgoRoute
    types: frozenset[str]
    walks: tuple[SiteWalk, ...] = ()
    warnings: tuple[str, ...] = ()
    sites: tuple[PedestrianSite, ...] = ()
    options: tuple[ParsedOption, ...] = ()  # world.sumo_options, checked


def find_config(scenario: Scenario, default: str) -> Path:
    """The scenario's ``world.sumo_config`` (or ``default``), looked up beside the scenario file,
    in the working folder, the repository and the installed package's data, in that order."""
    name = scenario.world.sumo_config or default
    path = Path(name)
    for base in (Path(scenario.source).parent, Path.cwd(), ROOT, DATA):
        if (base / path).is_file():
            return (base / path).resolve()
    raise ScenarioError(scenario.source, "world.sumo_config", "an existing .sumocfg file", name)


def read_net(path: Path, internal: bool = False):
    """The sumolib network of ``path`` (with its pedestrian connections; ``internal``: and its
    junctions' internal lanes)."""
    import sumolib

    try:
        extra = {"withInternal": True} if internal else {}  # (sumolib warns of an explicit False)
        return sumolib.net.readNet(str(path), withPedestrianConnections=True, **extra)
    except Exception as err:  # noqa: BLE001 - sumolib raises many kinds on a broken file
        raise ScenarioError(str(path), "", f"a readable SUMO network ({_one_line(err)})") from None


def _one_line(err: BaseException) -> str:
    return " ".join(str(err).split()) or type(err).__name__


def route_ids(scenario: Scenario, files: SumoFiles) -> tuple[list[str], str, Any]:
    """(edge ids, scenario key, where(i) -> (file, key) of edge i) of the ego's route."""
    ego = scenario.ego
    if ego.edges:
        return list(ego.edges), "ego.edges", lambda i: (scenario.source, f"ego.edges[{i}]")
    routes = routes_in(files)
    rid = ego.route or DEFAULT_ROUTE
    if rid not in routes:
        known = ", ".join(sorted(routes)[:8]) or "none"
        if ego.route:
            raise ScenarioError(scenario.source, "ego.route", f"the id of a route in the route or additional files "
                                f"of {files.config.name} (they define: {known})", ego.route)
        raise ScenarioError(scenario.source, "ego.route", f'the ego\'s route, ego.route = "ID" or ego.edges = [...] '
                            f'(the files of {files.config.name} define no route "{DEFAULT_ROUTE}", the default; '
                            f"they define: {known})")
    path, edges = routes[rid]
    key = f"route[@id={rid!r}]/edges"
    if not edges:
        raise ScenarioError(str(path), key, "the route's edges (an edges attribute)", found="none")
    return edges, "ego.route", lambda i: (str(path), key)


def route_edges(net, ids: list[str], where) -> list:
    """The sumolib edges of ``ids``, each existing and reached from the one before by a connection."""
    edges = []
    for i, eid in enumerate(ids):
        if not net.hasEdge(eid):
            raise ScenarioError(*where(i), "edges of the network", eid)
        edge = net.getEdge(eid)
        if edges and not edges[-1].getConnections(edge):
            prev = edges[-1]
            reached = ", ".join(sorted(e.getID() for e in prev.getOutgoing() if not e.getID().startswith(":"))[:8]) or "none"
            raise ScenarioError(*where(i), f"an edge the network connects from {prev.getID()!r} (its connections "
                                f"lead to: {reached})", eid)
        edges.append(edge)
    return edges


def _ego_lane_y(lane) -> float | None:
    """SUMO y of a lane that runs along +x at one y (within ALONG_X_TOLERANCE), else None."""
    xs, ys = zip(*lane.getShape())
    along = all(b > a for a, b in zip(xs, xs[1:])) and max(ys) - min(ys) <= 2 * ALONG_X_TOLERANCE
    return float(np.mean(ys)) if along else None


def _along_x(edges: list) -> float | None:
    """SUMO y of the ego lane when the ego lane (each edge's leftmost lane) runs along +x at one y
    on every edge, else None."""
    lanes = [e.getLanes()[-1] for e in edges]
    offset = _ego_lane_y(lanes[0])
    for lane in lanes:
        y = _ego_lane_y(lane)
        if y is None or offset is None or abs(y - offset) > ALONG_X_TOLERANCE:
            return None
    return offset


def _check_ego_lanes(scenario: Scenario, files: SumoFiles, edges: list, key: str) -> None:
    """The ego lane (each edge's leftmost lane, along +x) passenger cars may use, and
    world.lane_width wide on the first edge."""
    lanes = [e.getLanes()[-1] for e in edges]
    first = lanes[0]
    for lane in lanes:
        if not lane.allows("passenger"):
            raise ScenarioError(scenario.source, key, "a route whose ego lane (each edge's leftmost) passenger "
                                "cars may use", found=f"lane {lane.getID()} closed to them")
    width = scenario.world.lane_width
    if abs(first.getWidth() - width) > 1e-6:
        raise ScenarioError(scenario.source, "world.lane_width", f"the width of the ego lane {first.getID()} in "
                            f"{files.net.name} of {files.config.name} ({first.getWidth():g} m)", width)


def _start_x(scenario: Scenario, first_lane, x_range: tuple[float, float], key: str) -> float:
    """The ego's centre at the start along SUMO's x [m]: from ego.depart_pos when set, else ego.x."""
    ego = scenario.ego
    if ego.depart_pos is None:
        if not x_range[0] <= ego.x <= x_range[1]:
            raise ScenarioError(scenario.source, "ego.x", f"a start on the ego's route ({key}: SUMO x from "
                                f"{x_range[0]:g} to {x_range[1]:g} m)", ego.x)
        return ego.x
    length = first_lane.getLength()
    if ego.depart_pos > length:
        raise ScenarioError(scenario.source, "ego.depart_pos", f"a position on the first edge of the ego's route "
                            f"(0 to {length:g} m)", ego.depart_pos)
    (x0, _), (x1, _) = first_lane.getShape()[0], first_lane.getShape()[-1]
    return x0 + ego.depart_pos * (x1 - x0) / length - EGO_LENGTH / 2.0  # lane positions scale with its shape


def check_passenger_route(edges: list, where) -> None:
    """Every edge has a lane passenger cars may use, and a connection between such lanes leads on
    (``where(i)``: the file and key naming edge i, for the one-line error)."""
    for i, edge in enumerate(edges):
        if not passenger_lanes(edge):
            raise ScenarioError(*where(i), "edges with a lane passenger cars may use", edge.getID())
        if i and not passenger_connections(edges[i - 1], edge):
            raise ScenarioError(*where(i), f"an edge the network connects from {edges[i - 1].getID()!r} for "
                                "passenger cars", edge.getID())


def _framed_route(scenario: Scenario, files: SumoFiles, ids: list[str], edges: list, key: str, where) -> EgoRoute:
    """The ego's route in its lane frame (a route not along SUMO's x): the edges connect for
    passenger cars, the first lane of the frame is world.lane_width wide, and the ego starts on it."""
    check_passenger_route(edges, where)
    framed = read_net(files.net, internal=True)
    route = build_route(framed, ids, LANE_CHANGE)  # its driver has no lanes: it changes lanes where the frame does
    first = route.pieces[0]
    width = float(framed.getLane(first.lane).getWidth())
    if abs(width - scenario.world.lane_width) > 1e-6:
        raise ScenarioError(scenario.source, "world.lane_width", f"the width of the ego lane {first.lane} in "
                            f"{files.net.name} of {files.config.name} ({width:g} m)", scenario.world.lane_width)
    x_range = (0.0, float(route.end))
    ego = scenario.ego
    if ego.depart_pos is None:
        if not x_range[0] <= ego.x <= x_range[1]:
            raise ScenarioError(scenario.source, "ego.x", f"a start on the ego's route ({key}: its lane frame's s "
                                f"from 0 to {x_range[1]:g} m)", ego.x)
        start_x = ego.x
    elif ego.depart_pos > first.length:
        raise ScenarioError(scenario.source, "ego.depart_pos", f"a position on the first edge of the ego's route "
                            f"(0 to {first.length:g} m)", ego.depart_pos)
    else:
        start_x = first.frame_s(ego.depart_pos) - EGO_LENGTH / 2.0
    speed = ego.speed if ego.depart_speed is None else ego.depart_speed
    lanes = tuple(dict.fromkeys(p.lane for p in route.pieces))
    changes = tuple((float(a), float(b)) for a, b in route.lane_changes)
    return EgoRoute(tuple(ids), key, first.lane, 0.0, x_range, start_x, speed, RoadFrame(0.0, route.frame), lanes,
                    route.stop_lines, changes)


def ego_route(scenario: Scenario, files: SumoFiles, net) -> EgoRoute:
    """The ego's route (see the module's docstring), checked against ``net``."""
    ids, key, where = route_ids(scenario, files)
    edges = route_edges(net, ids, where)
    offset = _along_x(edges)
    if offset is None:
        return _framed_route(scenario, files, ids, edges, key, where)
    _check_ego_lanes(scenario, files, edges, key)
    first, last = edges[0].getLanes()[-1], edges[-1].getLanes()[-1]
    x_range = (first.getShape()[0][0], last.getShape()[-1][0])
    start_x = _start_x(scenario, first, x_range, key)
    speed = scenario.ego.speed if scenario.ego.depart_speed is None else scenario.ego.depart_speed
    lanes = tuple(e.getLanes()[-1].getID() for e in edges)
    return EgoRoute(tuple(ids), key, first.getID(), offset, x_range, start_x, speed, RoadFrame(offset), lanes,
                    _along_x_stop_lines(edges))


def _along_x_stop_lines(edges: list) -> tuple[StopLine, ...]:
    """The traffic lights of a route along +x: per pair of consecutive edges whose connection from
    the ego lane (the first edge's leftmost; to the next edge's leftmost where there is one) a
    light controls, a stop line at the SUMO x of the ego lane's end."""
    out = []
    for a, b in zip(edges, edges[1:]):
        lane, onto = a.getLanes()[-1], b.getLanes()[-1]
        links = sorted((c for c in a.getConnections(b) if c.getFromLane() == lane), key=lambda c: c.getToLane() != onto)
        if links and links[0].getTLSID():
            out.append(StopLine(s=float(lane.getShape()[-1][0]), tls=links[0].getTLSID(),
                                link=int(links[0].getTLLinkIndex())))
    return tuple(out)


def route_length_warnings(scenario: Scenario, route: EgoRoute) -> tuple[str, ...]:
    """A warning when the route ends before the scenario's duration at the faster of the start and
    the preferred speed would take the ego."""
    ahead = route.x_range[1] - route.start_x
    speed = max(route.start_speed, scenario.preferences.speed.mean)
    need = scenario.duration * speed
    if need <= ahead:
        return ()
    return (f"{scenario.source}: {route.key}: the ego's route ends {ahead:.0f} m ahead of its start, and "
            f"{scenario.duration:g} s at {speed:g} m/s take it {need:.0f} m: it would reach the route's end before "
            "the run ends (and leave the network there)",)


def resolve_sites(scenario: Scenario, net, route: EgoRoute) -> list[PedestrianSite]:
    """The scenario's pedestrian sites (road frame); with ``pedestrian_sites = "from_crossings"``
    one per crossing of the net over the route (:func:`sumo_sites.crossing_sites`, in route order)
    whose site lies ahead of the ego's start by more than the conflict reach, none present (in the
    route's lane frame on a route off +x: its s and r)."""
    if not scenario.world.pedestrian_sites_from_crossings:
        return list(scenario.world.pedestrian_sites)
    reach = scenario.preferences.conflict_reach
    if route.frame.route is None:
        points = [(c.x, c.y - route.lane_offset) for c in crossing_sites(net, list(route.edges))]
    else:
        points = [route.frame.from_sumo(c.x, c.y)[:2] for c in crossing_sites(net, list(route.edges))]
    sites = [PedestrianSite(float(x), float(y), False) for x, y in points if x - route.start_x > reach]
    if not sites:
        found = f"none on the route's edges ({route.key})" if not points else \
            f"{len(points)} on the route's edges ({route.key}), none ahead of the start"
        raise ScenarioError(scenario.source, "world.pedestrian_sites", "a route over at least one of the net's "
                            f"crossings ahead of the ego's start (from_crossings; more than {reach:g} m ahead)",
                            found=found)
    return sites


def with_sites(scenario: Scenario, setup: SumoSetup) -> Scenario:
    """The scenario as its SUMO world runs it: with ``pedestrian_sites = "from_crossings"`` its
    sites those :func:`prepare` took from the net (``setup.sites``, :func:`resolve_sites`), else
    the scenario as it is."""
    if not scenario.world.pedestrian_sites_from_crossings:
        return scenario
    return dataclasses.replace(scenario, world=dataclasses.replace(scenario.world, pedestrian_sites=list(setup.sites)))


def check_near_route(scenario: Scenario, route: EgoRoute, sites: list[PedestrianSite]) -> None:
    """Every pedestrian site and occluder (road frame) lies on the route's stretch (``x_range``)
    and within SITE_REACH of the ego lane's centre (|y|): one line naming the first that does not."""
    lo, hi = route.x_range
    along = "SUMO x" if route.frame.route is None else "its lane frame's s"
    items = [(f"world.pedestrian_sites[{k}]", p.x, p.y) for k, p in enumerate(sites)]
    if not scenario.world.occluders_from_simulation:
        items += [(f"world.occluders[{k}]", o.x, o.y) for k, o in enumerate(scenario.world.occluders)]
    for key, x, y in items:
        if not lo <= x <= hi:
            raise ScenarioError(scenario.source, key + ".x", f"a place along the ego's route ({route.key}: {along} "
                                f"from {lo:g} to {hi:g} m)", x)
        if abs(y) > SITE_REACH:
            raise ScenarioError(scenario.source, key + ".y", f"a place near the ego's route, at most {SITE_REACH:g} m "
                                "from its lane's centre (|y|, road frame: + left)", y)


def site_walks(scenario: Scenario, net, route: EgoRoute, sites: list[PedestrianSite]) -> tuple[SiteWalk, ...]:
    """Per pedestrian site (road frame), how its person enters SUMO and crosses
    (:func:`sumo_sites.site_walk`: from the sidewalk point nearest the site, over a crossing there
    or straight across)."""
    return tuple(site_walk(net, route.frame.to_sumo(site.x, site.y)[:2],
                           (scenario.source, f"world.pedestrian_sites[{k}]")) for k, site in enumerate(sites))


def prepare(scenario: Scenario, default_config: str) -> SumoSetup:
    """Read and check everything a SUMO world of ``scenario`` needs (see the module's docstring)."""
    config = find_config(scenario, default_config)
    check_inputs_only(config)  # the configuration writes nothing (outputs: world.sumo_options, under --out)
    files = read_files(config)
    net = read_net(files.net)
    route = ego_route(scenario, files, net)
    sites = resolve_sites(scenario, net, route)
    if scenario.ego.depart_pos is not None or scenario.world.pedestrian_sites_from_crossings:
        # the start moved or the sites are new: the checks against the start and the sites again
        check_scenario(dataclasses.replace(scenario, ego=dataclasses.replace(scenario.ego, x=route.start_x),
                                           world=dataclasses.replace(scenario.world, pedestrian_sites=sites)))
    check_near_route(scenario, route, sites)
    walks = site_walks(scenario, net, route, sites)  # none without pedestrian sites
    return SumoSetup(files, net, route, frozenset(vtype_ids(files)), walks, route_length_warnings(scenario, route),
                     sites=tuple(sites), options=parse_options(scenario))


__all__ = ["EgoRoute", "SITE_REACH", "SumoSetup", "check_near_route", "ego_route", "find_config", "prepare", "read_net", "resolve_sites",
           "route_edges", "route_ids", "site_walks", "with_sites"]
