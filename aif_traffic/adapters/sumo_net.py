"""A scenario's SUMO files and the ego's route on the network, checked before SUMO starts.

:func:`prepare` finds the scenario's ``.sumocfg``, reads the files it names (as SUMO does, relative
to it), reads the network with sumolib and resolves the ego's route: ``ego.edges``, else the route
``ego.route`` of the route or additional files, else the route ``"east"`` (the shipped networks).
The route's edges must exist and connect (a connection of the net from each edge to the next), its
ego lane (the leftmost lane of each edge) must let passenger cars drive and be
``world.lane_width`` wide, and the ego must start on it.  ``aif-traffic validate`` and the SUMO
worlds run the same checks; each failure is a one-line :class:`ScenarioError` naming the file and
the key, and a route too short for the scenario's duration is a warning.

The occlusion and time-sharing worlds drive the ego along SUMO's x axis (the road frame is SUMO's
frame shifted by the ego lane's y), so until their route's lane frame comes (a later deliverable of
issue 14) the ego lane must run along +x at one y on every edge of the route, and pedestrian sites
need an edge along +x with its reverse edge to cross.  The traffic model's world
(:mod:`aif_traffic.adapters.sumo_traffic`) drives any route in its lane frame and reuses the
route checks here (:func:`route_ids`, :func:`route_edges`).
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from aif_traffic.adapters.sumo_options import ParsedOption, parse_options
from aif_traffic.resources import DATA
from aif_traffic.scenario import EGO_LENGTH, Scenario, ScenarioError, check_scenario
from aif_traffic.sumo_config import SumoFiles, check_inputs_only, read_files, routes_in, vtype_ids

ROOT = Path(__file__).resolve().parent.parent.parent
DEFAULT_ROUTE = "east"  # the ego's route when the scenario names none (the shipped networks)
ALONG_X_TOLERANCE = 0.01  # [m] how far an ego lane's shape may stray from its y and still run along x
LATER = ("model = \"traffic\" drives any route in its lane frame; for the occlusion and time-sharing models that frame "
         "is a later deliverable of issue 14")


@dataclass(frozen=True)
class EgoRoute:
    """The ego's route on the network, in SUMO's frame.

    edges: edge ids in driving order; key: the scenario key it came from (``ego.edges`` or
    ``ego.route``); lane: the ego lane of the first edge; lane_offset: SUMO y of the ego lane's
    centre [m]; x_range: SUMO x of the ego lane's start on the first edge and end on the last [m];
    start_x: the ego's centre at the start, road frame [m]; start_speed [m/s].
    """

    edges: tuple[str, ...]
    key: str
    lane: str
    lane_offset: float
    x_range: tuple[float, float]
    start_x: float
    start_speed: float


@dataclass(frozen=True)
class SumoSetup:
    """What a SUMO world needs from its files, read and checked once.

    net: the sumolib network; walks: per pedestrian site, the (from, to) edges its person walks
    (the occlusion world's); warnings: one line each, for the log or ``aif-traffic validate``;
    options: the scenario's ``world.sumo_options`` (:func:`~aif_traffic.adapters.sumo_options.parse_options`)."""

    files: SumoFiles
    net: Any
    route: EgoRoute
    types: frozenset[str]
    walks: tuple[tuple[str, str], ...] = ()
    warnings: tuple[str, ...] = ()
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


def _check_ego_lanes(scenario: Scenario, files: SumoFiles, edges: list, key: str) -> float:
    """SUMO y of the ego lane (each edge's leftmost lane), which passenger cars may use, runs along
    +x at one y on every edge and is world.lane_width wide on the first."""
    lanes = [e.getLanes()[-1] for e in edges]
    first = lanes[0]
    offset = _ego_lane_y(first)
    for lane in lanes:
        y = _ego_lane_y(lane)
        if y is None or offset is None or abs(y - offset) > ALONG_X_TOLERANCE:
            (x0, y0), (x1, y1) = lane.getShape()[0], lane.getShape()[-1]
            raise ScenarioError(scenario.source, key, "a route whose ego lane (each edge's leftmost) runs along "
                                f"SUMO's +x axis at one y, as the occlusion and time-sharing worlds drive along x "
                                f"({LATER})", found=f"lane {lane.getID()} from ({x0:g}, {y0:g}) to ({x1:g}, {y1:g})")
        if not lane.allows("passenger"):
            raise ScenarioError(scenario.source, key, "a route whose ego lane (each edge's leftmost) passenger "
                                "cars may use", found=f"lane {lane.getID()} closed to them")
    width = scenario.world.lane_width
    if abs(first.getWidth() - width) > 1e-6:
        raise ScenarioError(scenario.source, "world.lane_width", f"the width of the ego lane {first.getID()} in "
                            f"{files.net.name} of {files.config.name} ({first.getWidth():g} m)", width)
    return offset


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


def ego_route(scenario: Scenario, files: SumoFiles, net) -> EgoRoute:
    """The ego's route (see the module's docstring), checked against ``net``."""
    ids, key, where = route_ids(scenario, files)
    edges = route_edges(net, ids, where)
    offset = _check_ego_lanes(scenario, files, edges, key)
    first, last = edges[0].getLanes()[-1], edges[-1].getLanes()[-1]
    x_range = (first.getShape()[0][0], last.getShape()[-1][0])
    start_x = _start_x(scenario, first, x_range, key)
    speed = scenario.ego.speed if scenario.ego.depart_speed is None else scenario.ego.depart_speed
    return EgoRoute(tuple(ids), key, first.getID(), offset, x_range, start_x, speed)


def route_length_warnings(scenario: Scenario, route: EgoRoute) -> tuple[str, ...]:
    """A warning when the route ends before the scenario's duration at the faster of the start and
    the preferred speed would take the ego."""
    ahead = route.x_range[1] - route.start_x
    speed = max(route.start_speed, scenario.preferences.speed.mean)
    need = scenario.duration * speed
    if need <= ahead:
        return ()
    return (f"{scenario.source}: {route.key}: the ego's route ends {ahead:.0f} m ahead of its start, and "
            f"{scenario.duration:g} s at {speed:g} m/s take it {need:.0f} m: it would drive off the route's end",)


def crossing_walks(scenario: Scenario, net) -> tuple[tuple[str, str], ...]:
    """Per pedestrian site, the (from, to) edges its person walks: from the sidewalk of the edge
    along +x that ends nearest to the site's x (site on the right, y < 0) across to its reverse
    edge, or back."""
    along = [e for e in net.getEdges() if e.getFromNode().getCoord()[0] < e.getToNode().getCoord()[0]
             and abs(e.getFromNode().getCoord()[1] - e.getToNode().getCoord()[1]) < 1e-6]
    walks = []
    for k, site in enumerate(scenario.world.pedestrian_sites):
        ends = sorted(along, key=lambda e: abs(e.getToNode().getCoord()[0] - site.x))[:1]  # min, ties first
        back = [b for e in ends for b in e.getToNode().getOutgoing() if b.getToNode() == e.getFromNode()]
        if not back:
            raise ScenarioError(scenario.source, f"world.pedestrian_sites[{k}]", "a network with an edge along "
                                "SUMO's +x axis and its reverse edge for the site's person to cross (pedestrian "
                                f"sites elsewhere need the route's lane frame, a later deliverable of issue 14)",
                                found="none" if not ends else f"no reverse edge of {ends[0].getID()}")
        pair = (ends[0].getID(), back[0].getID())
        walks.append(pair if site.y < 0 else pair[::-1])
    return tuple(walks)


def prepare(scenario: Scenario, default_config: str) -> SumoSetup:
    """Read and check everything a SUMO world of ``scenario`` needs (see the module's docstring)."""
    config = find_config(scenario, default_config)
    check_inputs_only(config)  # the configuration writes nothing (outputs: world.sumo_options, under --out)
    files = read_files(config)
    net = read_net(files.net)
    route = ego_route(scenario, files, net)
    if scenario.ego.depart_pos is not None:  # the start moved: the checks against the start again
        check_scenario(dataclasses.replace(scenario, ego=dataclasses.replace(scenario.ego, x=route.start_x)))
    walks = crossing_walks(scenario, net)  # none without pedestrian sites
    return SumoSetup(files, net, route, frozenset(vtype_ids(files)), walks, route_length_warnings(scenario, route),
                     parse_options(scenario))


__all__ = ["EgoRoute", "SumoSetup", "crossing_walks", "ego_route", "find_config", "prepare", "read_net", "route_edges",
           "route_ids"]
