"""The traffic model's world on SUMO: the AIF ego on any network and route, among SUMO's own traffic.

The ego drives the scenario's route (``ego.route`` / ``ego.edges``) in the route's lane frame
(:mod:`aif_traffic.adapters.sumo_route`): our point mass moves in (s, r) -- s along the centre line
of the route's lanes and junction internal lanes, r to its left -- as highway-env's
:class:`~aif_traffic.adapters.highway_traffic.TrafficEgo` does in route mode, and its body, aligned
with the route, is imposed on SUMO every 0.2 s step with ``moveToXY(..., keepRoute=3)`` (mapped
onto its own route, at its exact position) and ``setSpeed``, so that SUMO's vehicles, bicycles and
persons see it, follow it, yield to it -- or not: background traffic is SUMO's and free to
interact with the ego.

Frames: the road frame is SUMO's own x, y (x east, y north: SUMO's y is already to the left of
+x), so nothing is mirrored or shifted; SUMO positions are of the front bumper and its angle is
degrees clockwise from north: angle = 90 - degrees(heading).  Lane widths and speed limits come
from the net.

The world's sensor: SUMO's vehicles (cars, trucks, buses, bicycles; parked and stopped ones
included) and persons within ``SENSOR_RANGE`` of the ego's centre whose body has a corner or its
centre in line of sight from the ego's centre, every *other* body occluding
(:func:`geometry.line_of_sight`) and every building polygon of the configuration's additional
files too (:mod:`aif_traffic.adapters.sumo_buildings`), each with the curvature of the lane it
drives at its lane position and how far that lane still turns (``RoadUser.turn``: to its end) --
or, for a vehicle on a straight lane, the turn its route takes at the junction ahead and where it
begins (``RoadUser.bend_at``: what its blinker shows).  Traffic lights on the route are seen (``Observation.stop_lines``: the stop line's s and
its state for the route's connection), and so is the route's end, a stop line that is always red:
the ego stops at its destination rather than drive off the net.  Once its front is within
``ARRIVAL_GAP`` of that end the ego has **arrived**: it leaves SUMO, as SUMO's own vehicles do
at the end of their routes (``arrived`` in the CSV from that step on), and from then on nothing
can touch it -- SUMO's cars may drive where it stood, and a junction's traffic may sweep past the
end of its lane.  Our point mass stays where it stopped.

The approaches to the route (:mod:`aif_traffic.adapters.sumo_approaches`: the other connections'
lanes that cross or merge into it at its junctions, traced upstream) are seen as on highway-env
(``Observation.approach_visible``: every body and building wall occluding) and reported open or
closed each step from SUMO's right of way (``Observation.approach_open``: closed where the
approach's link gives way to the ego's -- its light is red, or the junction's logic makes it yield
-- where the ego is past the junction or more than ``sumo_approaches.REACH`` m before it, and
where the ego's own light there is red while it is before its stop line); the
walls of the buildings within ``SENSOR_RANGE`` are in ``Observation.walls``, for the driver's own
predictions of what it will see.

Contact is :class:`~aif_traffic.adapters.sumo.SumoWorld`'s until the ego arrives: SUMO's collision
report of the ego or our box check at 3 frames per step against every SUMO body near it; the first latches
``collision``, ``contact_speed`` and ``collided_with`` (the kind of the other), and the ego stops.
A red light run (``red_light`` in the CSV) is a step in which the ego's front crossed the stop
line of a light that was red when the step began.
"""

from __future__ import annotations

import logging
import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from aif_traffic import geometry
from aif_traffic.adapters.approaches import approach_visibility
from aif_traffic.adapters.base import WorldCheck
from aif_traffic.adapters.sumo import CONTACT_RADIUS, EGO, EGO_ROUTE, SumoWorld
from aif_traffic.adapters.sumo_approaches import REACH, ApproachLink, open_approaches, route_approaches
from aif_traffic.adapters.sumo_buildings import building_walls
from aif_traffic.adapters.sumo_lights import RedLightRuns, light_states
from aif_traffic.adapters.sumo_net import RoadFrame, check_passenger_route, find_config, read_net, route_edges, route_ids
from aif_traffic.adapters.sumo_options import ParsedOption, SumoRun, parse_options
from aif_traffic.adapters.sumo_priority import approach_lanes, gives_way_to_ego
from aif_traffic.adapters.sumo_route import (SumoRoute, build_route, lane_ahead, lane_bend, lane_curvature,
                                             lane_rest_curvature, lane_turn_left, lanes_beside, lanes_end, link_turn,
                                             route_lane)
from aif_traffic.adapters.sumo_users import SENSOR_RANGE, SumoRoadUsers, SumoUser
from aif_traffic.kinematics import step_car_mass
from aif_traffic.records import LANE_AHEAD_STEP, Action, GroundTruth, Observation, RoadUser
from aif_traffic.route import APPROACH, Approach, FramePose
from aif_traffic.scenario import DT, EGO_LENGTH, EGO_WIDTH, Scenario, ScenarioError
from aif_traffic.sumo_config import SumoFiles, check_inputs_only, read_files, vtype_ids

KEEP_ROUTE = 3  # moveToXY: mapped onto the ego's own route (bit 0) at its exact position (bit 1)
LATERAL_MARGIN = 0.3  # [m] a vehicle this close to the ego's lane band (bodies' sides) leads it
INSERTION_WAIT = 60.0  # [s] SUMO may take to find room for the ego at its start
LANE_AHEAD_SAMPLES = 16  # Observation.lane_ahead reaches 16 x 5 m = 80 m ahead (a 4 s horizon at 20 m/s)
CREEP = 0.1  # [m/s] below this forward speed the ego's heading is its body's (no direction of travel)
STRAIGHT = 0.1  # [rad] a lane that turns less than this to its end is straight: the turn it leads into is the one ahead
ARRIVAL_GAP = 2.0  # [m] the ego's front this close to its route's end has arrived (it stops 1 m before that stop line)
NAN = float("nan")
log = logging.getLogger(__name__)


@dataclass(frozen=True)
class TrafficSetup:
    """What the traffic world needs from the scenario's SUMO files, read and checked once.

    route: the ego's route as a lane frame; start_s, start_r: the ego's centre at the start in that
    frame [m]; start_speed [m/s]; key: the scenario key the route came from; types: the vehicle
    types the files define; warnings: one line each; walls: (W, 4) the edges of the additional
    files' building polygons [x0, y0, x1, y1] [m] (:mod:`aif_traffic.adapters.sumo_buildings`);
    options: the scenario's checked ``world.sumo_options``; approaches, links: the approaches to the
    route and their junction links (:func:`sumo_approaches.route_approaches`)."""

    files: SumoFiles
    net: Any
    route: SumoRoute
    key: str
    start_s: float
    start_r: float
    start_speed: float
    types: frozenset[str]
    warnings: tuple[str, ...] = ()
    walls: np.ndarray = field(default_factory=lambda: np.zeros((0, 4)))
    options: tuple[ParsedOption, ...] = ()  # world.sumo_options, checked
    approaches: tuple[Approach, ...] = ()
    links: tuple[ApproachLink, ...] = ()


def _start(scenario: Scenario, net, route: SumoRoute, key: str) -> tuple[float, float, str]:
    """The ego's centre (s, r) at the start [m] and a warning ("" none): its front bumper at
    ``ego.depart_pos`` along the first edge (SUMO's departPos; default its length, SUMO's "base"),
    ``ego.y`` to the left of its lane's centre."""
    ego, first = scenario.ego, route.pieces[0]
    pos = EGO_LENGTH if ego.depart_pos is None else ego.depart_pos
    if pos > first.length:
        raise ScenarioError(scenario.source, "ego.depart_pos" if ego.depart_pos is not None else key,
                            f"a start on the first edge of the ego's route (0 to {first.length:g} m)", pos)
    half = float(net.getLane(first.lane).getWidth()) / 2.0
    if abs(ego.y) >= half:
        raise ScenarioError(scenario.source, "ego.y", f"a start inside the ego's lane {first.lane} ({2 * half:g} m wide), "
                            f"|y| < {half:g} m", ego.y)
    warning = "" if ego.x == 0.0 else (f"{scenario.source}: ego.x: not used by the traffic model on SUMO (the ego starts "
                                       "on its route's first edge; set ego.depart_pos)")
    return first.frame_s(pos) - EGO_LENGTH / 2.0, float(ego.y), warning


def _duration_warning(scenario: Scenario, net, route: SumoRoute, start_s: float, key: str) -> str:
    """A warning ("" none) when the ego cannot reach its route's end within the scenario's
    duration even at its lanes' speed limits (or the preferred speed where that is lower and set by
    the scenario) all the way, from its start: the shortest time it could take [s]."""
    pref = scenario.preferences
    cap = math.inf if pref.speed_from_road else pref.speed.mean
    need = 0.0
    for p in route.pieces:
        lo, hi = max(p.s0, start_s + EGO_LENGTH / 2.0), p.s1
        if hi > lo:
            speed = min(float(net.getLane(p.lane).getSpeed()), cap)
            need += (hi - lo) / max(speed, 0.1)
    if need <= scenario.duration:
        return ""
    return (f"{scenario.source}: {key}: the ego's route ends {route.end - start_s - EGO_LENGTH / 2.0:.0f} m ahead of "
            f"its front, which takes at least {need:.0f} s at its lanes' speed limits, more than duration = "
            f"{scenario.duration:g} s: the ego will not reach the route's end")


def prepare_traffic(scenario: Scenario, default_config: str) -> TrafficSetup:
    """Read and check the scenario's SUMO files and the ego's route on the net: the route's
    edges exist and connect for passenger cars, and the start lies on its first edge, inside its
    lane (one-line :class:`ScenarioError` naming the file and key otherwise, as ``aif-traffic
    validate`` reports).  A route shorter than the duration would take is not a warning here: the
    ego stops at the route's end, its destination; one too long to drive within the duration at
    its lanes' speed limits is (:func:`_duration_warning`)."""
    config = find_config(scenario, default_config)
    check_inputs_only(config)
    files = read_files(config)
    net = read_net(files.net, internal=True)
    ids, key, where = route_ids(scenario, files)
    edges = route_edges(net, ids, where)
    check_passenger_route(edges, where)
    route = build_route(net, ids)
    start_s, start_r, warning = _start(scenario, net, route, key)
    speed = scenario.ego.speed if scenario.ego.depart_speed is None else scenario.ego.depart_speed
    approaches, links = route_approaches(net, route)
    warnings = tuple(w for w in (warning, _duration_warning(scenario, net, route, start_s, key)) if w)
    return TrafficSetup(files, net, route, key, start_s, start_r, speed, frozenset(vtype_ids(files)),
                        warnings, walls=building_walls(files), options=parse_options(scenario),
                        approaches=approaches, links=links)


class SumoTrafficWorld(SumoRoadUsers, SumoWorld):
    """The traffic model on SUMO (see the module docstring)."""

    default_config = "sumo_nets/grid/grid.sumocfg"

    def __init__(self, scenario: Scenario, run: SumoRun | None = None):  # not SumoWorld's: its checks drive along x
        self.scenario = scenario
        self.setup = prepare_traffic(scenario, self.default_config)
        for warning in self.setup.warnings:
            log.warning(warning)
        self.config, self.net_file, self.net = self.setup.files.config, self.setup.files.net, self.setup.net
        self.route = self.setup.route
        self.lane_offset = 0.0  # the road frame is SUMO's
        self.road = RoadFrame(0.0)
        self.t = 0.0
        self._started = False
        self._curvatures: dict = {}  # lane id -> curvature profile (sumo_route.lane_curvature)
        self._links: dict[str, tuple] = {}  # vehicle key -> its next link this step (SUMO's, read by _bend)
        self.red_lights = RedLightRuns()
        self._init_run(run)

    @classmethod
    def check(cls, scenario: Scenario) -> WorldCheck:
        """:meth:`SumoWorld.check` for the traffic world: its files and its route (in its lane
        frame) without starting SUMO."""
        return WorldCheck(scenario, tuple(prepare_traffic(scenario, cls.default_config).warnings), ("s", "r"))

    # -- life cycle -----------------------------------------------------------------------------
    def reset(self, seed: int) -> Observation:
        traci = self._start(seed)
        self._add_types()
        traci.route.add(EGO_ROUTE, list(self.route.edges))
        for _ in range(int(round(self.scenario.world.sumo_warmup / DT))):  # let the streets fill up
            traci.simulation.step()
        self._occluders, self._removed = [], set()
        self._add_ego()
        self._collided, self.collided_with, self.contact_speed = False, "", None
        self._arrived = False
        self._init_state(seed)
        self._insert_ego()
        traci.vehicle.setSpeedMode(EGO, 0)
        traci.vehicle.setLaneChangeMode(EGO, 0)
        self.t = 0.0
        self._ids: dict[str, int] = {}  # SUMO id -> road-user id of this episode
        self._kinds: dict[str, str] = {}
        self._speeds: dict[int, float] = {}
        self._last_pose, self._last_bodies = self._pose(), self.road_user_bodies()
        return self._observe()

    def _add_ego(self) -> None:
        """The ego on its route with its start speed, its front at the start (SUMO's departPos), in
        the lane its route frame starts on (SUMO's departLane: SUMO checks that lane for room; by
        default it inserted the ego on lane 0 beside a car in the frame's lane 2, which the ego
        was then put into)."""
        first = self.route.pieces[0]
        front = first.lane_position(self.setup.start_s + EGO_LENGTH / 2.0)
        self._add_vehicle(EGO, "ego", departSpeed=str(self.setup.start_speed), departPos=f"{max(front, 0.0):.3f}",
                          departLane=first.lane.rsplit("_", 1)[1])

    def _insert_ego(self) -> None:
        """Let SUMO insert the ego as it inserts its own vehicles: at its start (front at the
        departPos) and start speed once that is safe behind the traffic already there, stepping
        SUMO up to ``INSERTION_WAIT`` s (the streets' traffic goes on meanwhile); the ego's place
        is imposed only from then on."""
        traci = self.traci
        for _ in range(int(round(INSERTION_WAIT / DT))):
            traci.simulation.step()
            if EGO in traci.vehicle.getIDList():
                return
        raise ScenarioError(self.scenario.source, "ego.depart_pos", "a start where SUMO can put the ego on the first "
                            f"edge of its route ({self.route.edges[0]}) within {INSERTION_WAIT:g} s")

    def _init_state(self, seed: int) -> None:
        """The ego's point mass in the route frame: [s, vs, r, vr] and the accelerations [a_s, a_r]."""
        self.state = np.array([self.setup.start_s, self.setup.start_speed, self.setup.start_r, 0.0])
        self.accel = np.zeros(2)
        self.red_lights = RedLightRuns()

    # -- the ego --------------------------------------------------------------------------------
    def _advance(self, action: Action) -> None:
        """One 0.2 s step of the point mass in (s, r) under [a_s, a_r] (stopping once in contact;
        :func:`kinematics.step_car_mass`: it does not slide across its lane standing), and whether
        its front crossed a red stop line on the way."""
        s, vs, r, vr = self.state
        a_s, a_r = (-vs / DT, -vr / DT) if self._collided else (action.acceleration, action.lateral_acceleration)
        lights = self._lights(s)
        s, vs, a_s, r, vr, a_r = step_car_mass(s, vs, r, vr, a_s, a_r, DT)
        self.red_lights.step(lights, float(self.state[0]), float(s))
        self.state = np.array([float(s), float(vs), float(r), float(vr)])
        self.accel = np.array([float(a_s), float(a_r)])

    def _frame_heading(self) -> float:
        return float(self.route.frame.to_world(self.state[0], 0.0)[2])

    def _pose(self) -> tuple[float, float, float, float]:
        """x, y of the ego's centre, its body's heading (the route's at s) and speed, road frame."""
        s, vs, r, vr = self.state
        x, y, h = self.route.frame.to_world(s, r)
        return float(x), float(y), float(h), float(math.hypot(vs, vr))

    def _kinematics(self) -> tuple[float, float, float, float, float]:
        """Heading [rad] (of the velocity; the body's while it barely moves forward, below
        ``CREEP`` m/s), vx, vy [m/s], ax, ay [m/s^2] of the ego in the road frame."""
        _, vs, _, vr = self.state
        h = self._frame_heading()
        c, sn = math.cos(h), math.sin(h)
        (a_s, a_r) = self.accel
        travel = h + (math.atan2(vr, vs) if vs >= CREEP else 0.0)
        return travel, vs * c - vr * sn, vs * sn + vr * c, a_s * c - a_r * sn, a_s * sn + a_r * c

    def _place(self) -> None:
        """Impose the ego's pose on SUMO (its front bumper, SUMO's angle) and its speed -- or, once
        its front is within ``ARRIVAL_GAP`` of its route's end, take it out of SUMO: it has arrived."""
        if self._arrived:
            return
        if self.state[0] + EGO_LENGTH / 2.0 >= self.route.end - ARRIVAL_GAP:
            self._leave_sumo()
            return
        x, y, heading, speed = self._pose()
        fx, fy = x + EGO_LENGTH / 2.0 * math.cos(heading), y + EGO_LENGTH / 2.0 * math.sin(heading)
        self.traci.vehicle.moveToXY(EGO, "", 0, fx, fy, 90.0 - math.degrees(heading), keepRoute=KEEP_ROUTE)
        self.traci.vehicle.setSpeed(EGO, max(speed, 0.0))

    # -- SUMO's road users (reading them, what the ego sees: sumo_users.SumoRoadUsers) ----------
    def road_user_bodies(self) -> dict[str, np.ndarray]:
        """Bodies of SUMO's persons and vehicles near the ego (CONTACT_RADIUS), road frame (1, 5)
        boxes; reads this step's road users (:meth:`_read_users`)."""
        x, y, _, _ = self._pose()
        return {u.key: u.box for u in self._read_users()
                if math.hypot(u.box[0, 0] - x, u.box[0, 1] - y) <= CONTACT_RADIUS}

    def _check_contact(self, reported: bool) -> None:
        """:meth:`SumoWorld._check_contact` while the ego is in SUMO; after it arrived nothing
        can touch it (it is no longer on the road); the step's road users are read all the same."""
        if self._arrived:
            self._read_users()
            return
        touching = self._collided
        super()._check_contact(reported)
        if self._collided and not touching:
            self.collided_with = self._partner_kind()

    def _partner_kind(self) -> str:
        """The kind of the road user the ego first touched: SUMO's collision partner, else the first
        body touching the ego's now; "unknown" when neither names one."""
        kinds = {u.key: u.kind for u in self._users}
        for c in self.traci.simulation.getCollisions():
            if EGO in (c.collider, c.victim):
                other = c.victim if c.collider == EGO else c.collider
                return kinds.get("vehicle:" + other) or kinds.get("person:" + other) or "unknown"
        x, y, heading, _ = self._pose()
        ego = geometry.body_box(x, y, EGO_LENGTH, EGO_WIDTH, heading)
        for u in self._users:
            if geometry.boxes_touch(ego, u.box)[0, 0]:
                return u.kind
        return "unknown"

    def visible_users(self) -> list[SumoUser]:
        """The road users whose body has a corner (just inside) or its centre in line of sight from
        the ego's centre, every other road user's body and every building's wall occluding."""
        users = self._users
        if not users:
            return []
        boxes = np.concatenate([u.box for u in users])  # (U, 5)
        corners = geometry.box_corners(boxes) * 0.98 + boxes[:, None, :2] * 0.02  # (U, 4, 2)
        points = np.concatenate([corners, boxes[:, None, :2]], axis=1)  # (U, 5, 2)
        x, y, _, _ = self._pose()
        crosses = geometry.segments_cross_boxes(np.array([x, y]), points, boxes)  # (U, 5, U)
        own = np.eye(len(users), dtype=bool)[:, None, :]
        walled = geometry.segments_cross_walls(np.array([x, y]), points, self.setup.walls)  # (U, 5)
        seen = np.any(~np.any(crosses & ~own, axis=-1) & ~walled, axis=-1)
        return [u for u, v in zip(users, seen) if v]

    def _acceleration(self, u: SumoUser) -> float:
        """A road user's realised acceleration over the last step [m/s^2] (its speed change; 0 on its
        first step)."""
        last = self._speeds.get(u.uid)
        return 0.0 if last is None or self.t == 0.0 else (u.speed - last) / DT

    def _curvature(self, u: SumoUser) -> float:
        return lane_curvature(self.net, u.lane, u.position, self._curvatures) if u.lane else 0.0

    def _turn_left(self, u: SumoUser) -> float:
        return lane_turn_left(self.net, u.lane, u.position, self._curvatures) if u.lane else float("inf")

    def _bend(self, u: SumoUser) -> tuple[float, float, float]:
        """The bend a road user is predicted along: (curvature [1/m], turn [rad], bend_at [m]).  On a
        lane that still bends, that lane's (at its position, to its end; bend_at 0; a vehicle in a
        junction: the mean curvature of the rest of its turn; a vehicle on a lane that bends
        further on: the mean curvature of the lane's rest where that is the larger -- on SUMO's
        Ingolstadt net a car in the left lane of a road bending ahead, straight where it was,
        was predicted straight on into the ego's lane, and the ego swerved 1.2 m).  A vehicle on
        a straight lane approaching a junction turn -- the next link of its route, the turn its
        blinker and its lane's arrows show -- gets the turn's (:func:`sumo_route.link_turn`: the angle
        between its lane and the one it turns into, over the link's internal lanes), beginning
        where its lane ends (its centre's distance to there); a
        car slowing before its left turn across the ego's path was predicted straight on (and to
        stop), and the ego took the gap in front of it."""
        curvature, turn = self._curvature(u), self._turn_left(u)
        if u.lane.startswith(":") and u.key.startswith("vehicle:"):  # in a junction: the rest of its turn, its mean curvature
            # from its body's centre, half its length behind the front bumper SUMO gives the lane
            # position of: the prediction turns from the body's heading, which lags the lane's at
            # the front by (L/2)/R in a turn of radius R (0.7 rad in a tight right turn on red,
            # which put a turning car's predicted path through a waiting ego)
            centre = max(u.position - float(u.box[0, 2]) / 2.0, 0.0)
            kappa, angle = lane_bend(self.net, u.lane, self._curvatures, centre)
            return kappa, angle, 0.0
        if not u.key.startswith("vehicle:") or not u.lane:
            return curvature, turn, 0.0
        if turn > STRAIGHT:  # its own lane still bends: the stronger of its curvature here and its rest's mean
            rest = lane_rest_curvature(self.net, u.lane, u.position, self._curvatures)
            return (rest if abs(rest) > abs(curvature) else curvature), turn, 0.0
        link = self._next_link(u)
        kappa, angle = link_turn(self.net, u.lane, link[4], link[0], self._curvatures) if link[4] else (0.0, 0.0)
        if angle <= STRAIGHT:
            return curvature, turn, 0.0
        ahead = float(self.net.getLane(u.lane).getLength()) - u.position + float(u.box[0, 2]) / 2.0
        return kappa, angle, max(ahead, 0.0)

    def _next_link(self, u: SumoUser) -> tuple:
        """SUMO's next link of a vehicle's route, read once a step (none once the simulation is
        closed): (lane, priority, open, foe, via, state, ...)."""
        link = self._links.get(u.key)
        if link is None:
            links = self.traci.vehicle.getNextLinks(u.key.split(":", 1)[1]) if self._started else ()
            link = self._links[u.key] = links[0] if links else ("", False, False, False, "", "")
        return link

    def _gives_way(self, u: SumoUser) -> bool:
        """A vehicle on an approach's incoming lane that gives way to the ego at that junction and
        can still stop before its line (:func:`sumo_priority.gives_way_to_ego`)."""
        if not u.key.startswith("vehicle:") or u.lane not in approach_lanes(self.setup.links) or not self._started:
            return False
        link = self._next_link(u)
        room = float(self.net.getLane(u.lane).getLength()) - u.position
        decel = float(self.traci.vehicle.getDecel(u.key.split(":", 1)[1]))
        return gives_way_to_ego(self.setup.links, u.lane, link[4], link[5], room, u.speed, decel,
                                float(self.state[0]), EGO_LENGTH / 2.0)

    def _road_user(self, u: SumoUser, ax: float) -> RoadUser:
        x, y, length, width, heading = (float(v) for v in u.box[0])
        vx, vy = u.velocity
        curvature, turn, bend_at = self._bend(u)
        return RoadUser(id=u.uid, kind=u.kind, x=x, y=y, heading=heading, vx=vx, vy=vy, ax=ax, length=length,
                        width=width, curvature=curvature, turn=turn, bend_at=bend_at, gives_way=self._gives_way(u))

    # -- the route ------------------------------------------------------------------------------
    def _lights(self, s: float) -> list[tuple[float, float]]:
        """(s of the stop line [m], state) of the route's traffic lights whose line lies ahead of
        the ego's rear and within SENSOR_RANGE of its centre (s [m]): the state of the route's
        connection, 1 red, 0.5 amber, 0 otherwise (:func:`sumo_lights.light_states`)."""
        return light_states(self.traci, self.route.stop_lines, s, SENSOR_RANGE)

    def _stop_lines(self, s: float) -> list[tuple[float, float]]:
        """The traffic lights ahead (:meth:`_lights`), then the route's end (always 1) once it is within
        SENSOR_RANGE."""
        end = self.route.end
        return self._lights(s) + ([(end, 1.0)] if s - EGO_LENGTH / 2.0 < end <= s + SENSOR_RANGE else [])

    def lanes(self) -> tuple[np.ndarray, float, float]:
        """The lanes at the ego (:func:`sumo_route.lanes_beside`): (L, 2) [offset r, direction],
        their width [m] and the ego lane's speed limit [m/s]."""
        return lanes_beside(self.net, self.route, float(self.state[0]))

    def _half_width(self, width: float) -> float:
        """[m] half the lanes' width, or half the width of the route's lane at the ego where none is (past the end)."""
        if np.isfinite(width):
            return width / 2.0
        return float(self.net.getLane(self.route.piece_at(float(self.state[0])).lane).getWidth()) / 2.0

    @staticmethod
    def _off_road(r: float, lanes: np.ndarray, half: float) -> bool:
        return bool(lanes.shape[0] == 0 or r > lanes[:, 0].max() + half or r < lanes[:, 0].min() - half)

    def approach_sight(self, walls: np.ndarray | None = None) -> tuple[np.ndarray, ...]:
        """Which points of each approach to the route are in sight from the ego's centre
        (:func:`adapters.approaches.approach_visibility`): every SUMO body near the ego and every
        building wall occluding.  Only the approaches that meet the route between the ego's rear
        and ``REACH`` + ``APPROACH`` m ahead are looked at (the driver's memory of them builds up
        before they come into play; the others are reported out of sight and send no car)."""
        if not self.setup.approaches:
            return ()
        x, y, _, _ = self._pose()
        s = float(self.state[0])
        ahead = np.array([s - EGO_LENGTH / 2.0 <= ln.meets <= s + REACH + APPROACH for ln in self.setup.links])
        boxes = np.concatenate([u.box for u in self._users]) if self._users else np.zeros((0, 5))
        walls = self.walls_near() if walls is None else walls
        return approach_visibility(np.array([x, y]), self.setup.approaches, boxes, SENSOR_RANGE, walls, only=ahead)

    def approach_open(self) -> np.ndarray:
        """(A,) bool per approach: open now (:func:`sumo_approaches.open_approaches`), from the link
        states SUMO reports for the approaches' lanes (``lane.getLinks``, read for the approaches in
        play only)."""
        links = self.setup.links
        if not links:
            return np.zeros(0, dtype=bool)
        s = float(self.state[0])
        states: dict[tuple[str, str], str] = {}
        near = [ln for ln in links if s - EGO_LENGTH / 2.0 <= ln.meets <= s + REACH]
        for lane in sorted({ln.lane for ln in near} | {ln.ego_lane for ln in near}):
            for link in self.traci.lane.getLinks(lane):
                states[(lane, link[4])] = link[5]
        return open_approaches(links, states, s, EGO_LENGTH / 2.0)

    def walls_near(self) -> np.ndarray:
        """(W, 4) the building walls within SENSOR_RANGE of the ego's centre (their nearest point)."""
        walls = self.setup.walls
        if not walls.shape[0]:
            return walls
        x, y, _, _ = self._pose()
        a, d = walls[:, :2], walls[:, 2:] - walls[:, :2]
        t = np.clip(((x - a[:, 0]) * d[:, 0] + (y - a[:, 1]) * d[:, 1]) / np.maximum(np.sum(d * d, axis=1), 1e-12), 0.0, 1.0)
        near = np.hypot(a[:, 0] + t * d[:, 0] - x, a[:, 1] + t * d[:, 1] - y) <= SENSOR_RANGE
        return walls[near]

    def frame_pose(self) -> FramePose:
        s, vs, r, vr = self.state
        return FramePose(s=float(s), vs=float(vs), as_=float(self.accel[0]), r=float(r), vr=float(vr),
                         ar=float(self.accel[1]))

    def _observe(self) -> Observation:
        self._links = {}  # a new step: the vehicles' next links are read again (_bend)
        users = tuple(self._road_user(u, self._acceleration(u)) for u in self.visible_users())
        self._speeds = {u.uid: u.speed for u in self._users}
        lanes, width, limit = self.lanes()
        x, y, _, speed = self._pose()
        heading, vx, vy, ax, ay = self._kinematics()
        lines = np.array(self._stop_lines(float(self.state[0])), dtype=float).reshape(-1, 2)
        walls = self.walls_near()
        return Observation(
            t=self.t, x=x, y=y, heading=heading, speed=speed, vx=vx, vy=vy, ax=ax, ay=ay,
            lane_exit=self._off_road(float(self.state[2]), lanes, self._half_width(width)), road_users=users,
            lanes=lanes, lane_width=width, speed_limit=limit, lane_visibility=np.zeros(0), route=self.route.frame,
            frame_pose=self.frame_pose(), conflict_zones=self.route.conflict_zones, stop_lines=lines,
            lane_ahead=lane_ahead(self.net, self.route, float(self.state[0]), LANE_AHEAD_STEP, LANE_AHEAD_SAMPLES),
            lanes_end=lanes_end(self.route, float(self.state[0])), road_end=float(self.route.end),
            route_lane=route_lane(self.net, self.route, float(self.state[0])), approaches=self.setup.approaches,
            approach_visible=self.approach_sight(walls), approach_open=self.approach_open(), walls=walls)

    def lead(self) -> tuple[float, float]:
        """Body gap [m] along the route and speed [m/s] along the route where it is (its velocity's
        component there: less than its speed for a car crossing or turning in front, negative for
        an oncoming one) of the nearest vehicle ahead whose body (projected across the route)
        overlaps the ego's lane band; NaN when none.  One whose body (projected along the route)
        reaches back past the ego's front is beside it, not ahead -- an oncoming car passing in
        a turn, where the route crosses its lane -- and leads it (at gap 0) only when the bodies
        touch."""
        s, _, r, _ = self.state
        frame = self.route.frame
        best, ego = (NAN, NAN), None
        for u in self._users:
            if not u.key.startswith("vehicle:"):
                continue
            us, ur = frame.to_frame(float(u.box[0, 0]), float(u.box[0, 1]))
            rel = float(u.box[0, 4]) - float(frame.to_world(us, 0.0)[2])
            length, width = float(u.box[0, 2]), float(u.box[0, 3])
            along = abs(math.cos(rel)) * length / 2.0 + abs(math.sin(rel)) * width / 2.0
            across = abs(math.sin(rel)) * length / 2.0 + abs(math.cos(rel)) * width / 2.0
            if us <= s or abs(ur - r) >= across + EGO_WIDTH / 2.0 + LATERAL_MARGIN:
                continue
            gap = us - s - along - EGO_LENGTH / 2.0
            if gap < 0.0:  # beside the ego (its body reaches back past the ego's front): a lead only when touching
                if ego is None:
                    x, y, heading, _ = self._pose()
                    ego = geometry.body_box(x, y, EGO_LENGTH, EGO_WIDTH, heading)
                if not geometry.boxes_touch(ego, u.box)[0, 0]:
                    continue
                gap = 0.0
            if not np.isfinite(best[0]) or gap < best[0]:
                best = (float(gap), u.speed * math.cos(rel))
        return best

    def ground_truth(self) -> GroundTruth:
        lanes, width, _ = self.lanes()
        s, _, r, _ = (float(v) for v in self.state)
        x, y, _, speed = self._pose()
        heading, vx, vy, ax, ay = self._kinematics()
        gap, lead_speed = self.lead() if not self._arrived else (NAN, NAN)  # nothing leads an ego that has left
        centre = float(lanes[np.argmin(np.abs(lanes[:, 0] - r)), 0]) if lanes.shape[0] else NAN
        return GroundTruth(
            x=x, y=y, heading=heading, speed=speed, vx=vx, vy=vy, ax=ax, ay=ay,
            lane_exit=self._off_road(r, lanes, self._half_width(width)), collision=bool(self._collided),
            contact_speed=self._contact_speed_or_nan(), lead_gap=gap, lead_speed=lead_speed,
            collided_with=self.collided_with, s=s, r=r, lane_centre=centre, red_light=self.red_lights.last,
            arrived=self._arrived)

    # -- records for the animation (read-only views of the true road) ---------------------------
    def road_users_truth(self) -> tuple[RoadUser, ...]:
        """Every SUMO road user within SENSOR_RANGE of the ego's centre, seen or not, as it truly
        is (road frame; ``ax`` NaN: not recorded), sorted by id (those of ``Observation.road_users``)."""
        users = [self._road_user(u, NAN) for u in self._users]
        return tuple(sorted(users, key=lambda u: u.id))


__all__ = ["SENSOR_RANGE", "SumoTrafficWorld", "TrafficSetup", "prepare_traffic"]
