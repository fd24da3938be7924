"""highway-env's own environments as worlds for the traffic model: the AIF ego among their traffic.

A scenario names the environment (``world.env = "highway-v0"``) and its configuration
(``world.env_config``, passed to ``configure``; the policy frequency is forced to 5 Hz), or the
Python API hands over an env the user already made (``make_world(scenario, env=...)``).  After
each reset the env's own ego is replaced, in place, by a :class:`TrafficEgo` — our point mass with
commanded accelerations, a body that stays aligned with the road — so highway-env's IDM/MOBIL
vehicles see it, yield to it and collide with it as with their own ego.  The simulation is then
advanced with ``AbstractEnv._simulate(None)``: every vehicle acts by itself for the frames of
one 0.2 s step and the ego follows its command.

The world's sensor: the road users within ``SENSOR_RANGE`` whose body has any corner or its centre
in line of sight from the ego's centre, with every *other* road user's body as an occluder
(:func:`geometry.line_of_sight`), each with the curvature of the lane it drives.

Scenario 1's street (``world.env = "aif_traffic/OccludedPedestrian-v0"``, configured from the
scenario as :mod:`adapters.highway` does: its parked occluders, its pedestrian sites and their
``present`` flags) is a traffic world too, with ``world.vehicles`` (a lead car) added after the
reset.  There the sensor also reports each pedestrian site: in sight when the line from the ego's
centre to the site is clear of every solid body (occluders and vehicles; pedestrians are too thin
to hide a site), the pedestrian that started there seen when its body is (as any road user), with
its position.  The street has one lane, the ego's; its shoulders are for parking, not driving.
The street's own hooks run at every simulation frame (a pedestrian starts walking when the ego
comes within ``world.pedestrian.trigger_distance``; conflicts and contacts are checked), and so
does the world's contact check: highway-env's crash flag, or the ego's body touching a body
highway-env does not collide (a pedestrian's) -- the first contact latches ``collision``, the ego's
speed at the start of that step (``contact_speed``) and the kind it touched (``collided_with``),
and stops the ego.

Lane frame.  On a road of straight lanes along x (highway-v0, merge-v0, two-way-v0) the road
frame is the lane frame (s = x, r = y).  On any other road (roundabout-v0, intersection-v0, a
user's own) the ego lives in its route's lane frame (:mod:`adapters.highway_route`): our point
mass moves in (s, r) -- s along the centre line of the lanes of highway-env's planned route, r to
its left -- and its body is placed on the road at that pose, aligned with the route; the
observation carries the frame and the ego's pose in it, the lanes beside it as offsets r, and lane
exits are measured from those lanes.  The road frame is highway-env's with y mirrored (by :mod:`adapters.frames`), as for our
own envs.  intersection-v0's own step also removes vehicles that left and spawns new ones; so
does this world's.
"""

from __future__ import annotations

import importlib.metadata
import math
from typing import Any

import gymnasium
import numpy as np
from highway_env.envs.intersection_env import IntersectionEnv
from highway_env.road.lane import StraightLane
from highway_env.vehicle.behavior import IDMVehicle
from highway_env.vehicle.kinematics import Vehicle

from aif_traffic import geometry
from aif_traffic.adapters.highway import occlusion_env_config
from aif_traffic.adapters import frames
from aif_traffic.adapters.highway_classes import restore_vehicle_classes
from aif_traffic.adapters.approaches import approach_visibility
from aif_traffic.adapters.highway_route import RouteLanes, build_route, lane_curvature, lanes_beside, route_lanes
from aif_traffic.envs import register_envs
from aif_traffic.envs.common import SensorEnv
from aif_traffic.envs.occluded_pedestrian import OccludedPedestrianEnv, PointMassVehicle
from aif_traffic.kinematics import step_point_mass
from aif_traffic.records import Action, GroundTruth, Observation, RoadUser
from aif_traffic.route import FramePose
from aif_traffic.scenario import DT, EGO_LENGTH, EGO_WIDTH, STREET_ENV, Scenario, ScenarioError

SENSOR_RANGE = 150.0  # [m]
# environments tried here (any other highway-env environment with a road is accepted as well; exit-v0,
# u-turn-v0 and racetrack-v0 ran seeds 0-2 without contact)
STRAIGHT_ENVS = ("highway-v0", "highway-fast-v0", "merge-v0", "two-way-v0")  # straight lanes along x: the road frame
ROUTE_ENVS = ("roundabout-v0", "intersection-v0")  # the ego in its planned route's lane frame
ROUTE_AHEAD = 400.0  # [m] of lanes the route frame covers ahead of the ego's start
NAN = float("nan")


class TrafficEgo(PointMassVehicle):
    """Our point-mass ego inside a highway-env road: commands come from :meth:`TrafficWorld.step`
    (``act`` without a command keeps the last one, so ``road.act()`` does not overwrite it).

    With a route (:meth:`follow`) the point mass moves in the route's lane frame -- command
    [a_s, a_r] in m/s^2, r to the left -- and the body is placed at that pose, aligned with the
    route; without one it moves along highway-env's x and y (command [a_x, a_y])."""

    lane_route: RouteLanes | None = None  # (highway-env's own ``route`` stays its list of lane indices)

    def act(self, action=None) -> None:
        if isinstance(action, np.ndarray):
            self.command = action.astype(float)

    def follow(self, route: RouteLanes, speed: float, heading: float) -> None:
        """Put the ego in the route's frame at its current position with a speed [m/s] in the
        direction ``heading`` (highway-env's frame)."""
        self.lane_route = route
        s, r = route.frame.to_frame(self.position[0], frames.to_road(self.position[1]))
        _, _, h = route.frame.to_world(s, r)
        rel = frames.to_road(heading) - float(h)
        self.frame_state = np.array([s, speed * math.cos(rel), r, speed * math.sin(rel)])
        self.frame_accel = np.zeros(2)
        self._place()

    def step(self, dt: float) -> None:
        if self.lane_route is None:
            return super().step(dt)
        s, vs, r, vr = self.frame_state
        a_s, a_r = self.command
        if self.crashed:
            a_s, a_r = -vs / dt, -vr / dt
        s, vs, a_s, r, vr, a_r = step_point_mass(s, vs, r, vr, a_s, a_r, dt)
        self.frame_state = np.array([s, vs, r, vr])
        self.frame_accel = np.array([a_s, a_r])
        self._place()
        self.on_state_update()

    def _place(self) -> None:
        """Body pose, velocity and acceleration in highway-env's frame from the frame state."""
        s, vs, r, vr = self.frame_state
        x, y, h = self.lane_route.frame.to_world(s, r)
        c, sn = math.cos(float(h)), math.sin(float(h))
        self.position = np.array([float(x), frames.from_road(y)])
        self.heading = frames.from_road(h)
        self.velocity_xy = np.array([vs * c - vr * sn, frames.from_road(vs * sn + vr * c)])
        a_s, a_r = self.frame_accel
        self.accel_xy = np.array([a_s * c - a_r * sn, frames.from_road(a_s * sn + a_r * c)])
        self.speed = float(math.hypot(vs, vr))

    def frame_pose(self) -> FramePose:
        s, vs, r, vr = self.frame_state
        return FramePose(s=float(s), vs=float(vs), as_=float(self.frame_accel[0]), r=float(r), vr=float(vr),
                         ar=float(self.frame_accel[1]))


def _kind(vehicle) -> str:
    name = type(vehicle).__name__.lower()
    if "obstacle" in name or "landmark" in name:
        return "object"
    if "pedestrian" in name:
        return "pedestrian"
    if "bicycle" in name:
        return "bicycle"
    return "truck" if getattr(vehicle, "LENGTH", 5.0) > 7.0 else "car"


def street_config(scenario: Scenario) -> dict:
    """The OccludedPedestrian-v0 config of a traffic scenario: Scenario 1's (:func:`occlusion_env_config`),
    its road long enough for ``world.vehicles`` to drive on over the whole run."""
    config = occlusion_env_config(scenario)
    ends = [v.x + v.speed * scenario.duration + 50.0 for v in scenario.world.vehicles]
    config["road_length"] = max([config["road_length"]] + ends)
    return config


def place_vehicle(road, spec) -> Vehicle:
    """A ``world.vehicles`` entry on a straight road, heading along +x (highway-env's frame, y
    mirrored): highway-env's IDMVehicle keeping its lane (target speed its start speed) or a
    Vehicle holding its speed."""
    position = [float(spec.x), frames.from_road(spec.y)]
    if spec.behaviour == "idm":
        v = IDMVehicle(road, position, heading=0.0, speed=spec.speed, target_speed=spec.speed, enable_lane_change=False)
    else:
        v = Vehicle(road, position, heading=0.0, speed=spec.speed)
    v.LENGTH, v.WIDTH = float(spec.length), float(spec.width)
    v.diagonal = float(np.hypot(spec.length, spec.width))
    return v


class TrafficWorld:
    """One of highway-env's environments with the AIF ego in it (see the module docstring)."""

    backend = "highway"
    dt = DT

    def __init__(self, scenario: Scenario, env: Any | None = None, render_mode: str | None = "rgb_array"):
        self.scenario = scenario
        if env is None:
            env = self._make_env(scenario, render_mode)
        self.env = env
        self.base = env.unwrapped
        if not (hasattr(self.base, "road") and hasattr(self.base, "_simulate") and hasattr(self.base, "config")):
            raise ScenarioError(scenario.source, "world.env", "a highway-env environment (with a road and its own "
                                "traffic)", getattr(getattr(env, "spec", None), "id", type(self.base).__name__))
        self.base.configure({"policy_frequency": 5})
        frames = self.base.config["simulation_frequency"] / 5
        if abs(frames - round(frames)) > 1e-9:
            raise ScenarioError(scenario.source, "world.env_config.simulation_frequency", "a multiple of 5 Hz",
                                self.base.config["simulation_frequency"])
        self.t = 0.0
        self.contact_speed: float | None = None
        self.collided_with = ""
        self._start_x = 0.0
        self.street = isinstance(self.base, OccludedPedestrianEnv)

    @staticmethod
    def _make_env(scenario: Scenario, render_mode: str | None):
        """``gymnasium.make`` of the scenario's ``world.env`` with its ``env_config`` (5 Hz policy,
        the scenario's duration); any failure is one line naming the key."""
        import highway_env  # noqa: F401  (registers highway-env's environments)

        name = scenario.world.env
        config = {**scenario.world.env_config, "policy_frequency": 5, "duration": scenario.duration}
        if name == STREET_ENV:  # ours: configured from the scenario, physical actions (as HighwayWorld makes it)
            register_envs()
            return gymnasium.make(name, render_mode=render_mode, config={**street_config(scenario), **config},
                                  disable_env_checker=True)
        try:
            env = gymnasium.make(name, render_mode=render_mode, config=config)
            restore_vehicle_classes()
            env.reset(seed=0)  # a configuration the env cannot build fails here, not in the run
        except Exception as err:  # noqa: BLE001  (gymnasium and highway-env raise many kinds)
            tried = ", ".join(STRAIGHT_ENVS + ROUTE_ENVS + (STREET_ENV,))
            raise ScenarioError(scenario.source, "world.env", f"an installed highway-env environment id that builds "
                                f"with world.env_config (tested: {tried})", f"{name!r}: {type(err).__name__}: "
                                + str(err).splitlines()[0][:160] if str(err) else name) from None
        return env

    # -- the scene ------------------------------------------------------------------------------
    def reset(self, seed: int) -> Observation:
        restore_vehicle_classes()  # what other envs set on highway-env's vehicle classes does not carry over
        self.env.reset(seed=seed)
        base = self.base
        old = base.vehicle
        ego = TrafficEgo(base.road, old.position.copy(), [old.speed * math.cos(old.heading), old.speed * math.sin(old.heading)])
        ego.LENGTH, ego.WIDTH = EGO_LENGTH, EGO_WIDTH
        ego.diagonal = float(np.hypot(EGO_LENGTH, EGO_WIDTH))
        ego.color = (50, 200, 0)
        ego.lane_index, ego.lane = old.lane_index, old.lane
        base.road.vehicles[base.road.vehicles.index(old)] = ego
        base.controlled_vehicles = [ego]  # AbstractEnv.vehicle is the first controlled vehicle
        self.ego = ego
        placed = self.scenario.world.vehicles
        if placed:
            if not self._straight_road():
                raise ScenarioError(self.scenario.source, "world.vehicles", "none on a road of curved lanes "
                                    "(vehicles are placed in the road frame of a straight road)", f"{len(placed)} vehicles")
            base.road.vehicles.extend(place_vehicle(base.road, v) for v in placed)
        if not self._straight_road():
            lanes = route_lanes(base.road.network, getattr(old, "route", None), old.lane_index, ROUTE_AHEAD)
            ego.follow(build_route(base.road.network, lanes), float(old.speed), float(old.heading))
            ego.route = list(lanes)  # highway-env's own: what its traffic predicts the ego along
        self.t = 0.0
        self.contact_speed, self.collided_with = None, ""
        self._start_x = float(ego.position[0])
        self._next_id = 0  # road-user ids handed out this episode (_user_id)
        self._speeds: dict[int, float] = {}  # road-user id -> its speed at the last observation
        return self._observe()

    def _straight_road(self) -> bool:
        """Every lane of the road is a straight line along x (the road frame is the lane frame)."""
        return all(isinstance(lane, StraightLane) and abs(lane.direction[1]) < 1e-9
                   for lane in self.base.road.network.lanes_list())

    def step(self, action: Action) -> Observation:
        if self.ego.lane_route is None:
            self.ego.command = np.array([action.acceleration, frames.from_road(action.lateral_acceleration)])
        else:  # the lane frame's r is to the left already
            self.ego.command = np.array([action.acceleration, action.lateral_acceleration])
        self._simulate(float(self.ego.speed))
        self.base.time += 1.0 / self.base.config["policy_frequency"]
        if isinstance(self.base, IntersectionEnv):  # as IntersectionEnv.step: traffic leaves and arrives
            self.base._clear_vehicles()
            self.base._spawn_vehicle(spawn_probability=self.base.config["spawn_probability"])
        self.t = round(self.t + self.dt, 10)
        return self._observe()

    def _simulate(self, speed_before: float) -> None:
        """The frames of one 0.2 s step, as ``AbstractEnv._simulate(None)`` runs them, with our
        street's frame hooks (a :class:`SensorEnv`: pedestrians set off, conflicts and contacts) and
        the world's contact check after every frame."""
        base = self.base
        frames = int(base.config["simulation_frequency"] // base.config["policy_frequency"])
        hooks = isinstance(base, SensorEnv)
        if hooks:
            base._command(self.ego.command)
        for frame in range(frames):
            if hooks:
                base._before_frame()
            base.road.act()
            base.road.step(1.0 / base.config["simulation_frequency"])
            base.steps += 1
            if hooks:
                base._after_frame()
            self._check_contact(speed_before)
            if frame < frames - 1:  # the last frame is rendered by render(), as highway-env does
                base._automatic_rendering()
        base.enable_auto_render = False

    def _check_contact(self, speed_before: float) -> None:
        """Latch the first contact: highway-env's crash flag, or the ego's body touching the body of
        a road user highway-env does not collide (``collidable = False``: a pedestrian).  Records the
        ego's speed at the start of the step [m/s] and the kind touched; the ego then stops."""
        if self.contact_speed is not None:
            return
        if not self.ego.crashed:
            soft = [v for v in self._others() if not v.collidable]
            if not soft:
                return
            if not geometry.boxes_touch(self._box(self.ego), np.concatenate([self._box(v) for v in soft])).any():
                return
            self.ego.crashed = True
        self.contact_speed = speed_before
        self.collided_with = self._collided_with()

    def _others(self) -> list:
        return [v for v in self.base.road.vehicles if v is not self.ego]

    def _collided_with(self) -> str:
        """The kind of the road user (or object) the ego's body touches; "unknown" if highway-env
        reported a crash that the boxes no longer show."""
        for v in self._others() + list(self.base.road.objects):
            if geometry.boxes_touch(self._box(v), self._box(self.ego)).any():
                return _kind(v) if v in self.base.road.vehicles else "object"
        return "unknown"

    # -- the world's sensor -----------------------------------------------------------------------
    @staticmethod
    def _box(v) -> np.ndarray:
        """(1, 5) road-frame box of a vehicle (y and heading mirrored), each side at least
        ``geometry.MIN_BODY_SIZE``."""
        return geometry.body_box(v.position[0], frames.to_road(v.position[1]), v.LENGTH, v.WIDTH, frames.to_road(v.heading),
                                 geometry.MIN_BODY_SIZE)

    def lanes(self) -> tuple[np.ndarray, float, float]:
        """The lanes at the ego: (L, 2) [centre, direction] -- centre y in the road frame on a
        straight road, the offset r from the route's centre line in a lane frame -- their width,
        and the ego lane's speed limit."""
        if self.street:  # one lane to drive; the shoulders beside it are for parking
            c = self.base.config
            return np.array([[0.0, 1.0]]), float(c["lane_width"]), float(c["speed_limit"])
        if self.ego.lane_route is not None:
            route = self.ego.lane_route
            index, _ = route.lane_at(float(self.ego.frame_state[0]))
            x, y, _ = route.frame.to_world(float(self.ego.frame_state[0]), 0.0)
            return lanes_beside(self.base.road.network, index, np.array([float(x), frames.from_road(y)]),
                                route.neighbours(float(self.ego.frame_state[0])))
        x = float(self.ego.position[0])
        rows, widths = [], []
        for lane in self.base.road.network.lanes_list():
            if not isinstance(lane, StraightLane) or abs(lane.direction[1]) > 1e-9:
                continue
            lo, hi = sorted((lane.start[0], lane.end[0]))
            if lo - 1e-6 <= x <= hi + 1e-6:
                rows.append([frames.to_road(lane.start[1]), float(np.sign(lane.direction[0]))])
                widths.append(lane.width_at(0.0))
        rows_arr = np.unique(np.array(rows).reshape(-1, 2), axis=0)
        lane = self.ego.lane if self.ego.lane is not None else None
        limit = float(getattr(lane, "speed_limit", NAN) or NAN)
        return rows_arr, (float(np.median(widths)) if widths else NAN), limit

    def visible_users(self) -> list:
        """The road users (and the road's static objects: an obstacle closing a merging lane) whose
        body is partly in line of sight from the ego's centre."""
        others = [v for v in self._others() + list(self.base.road.objects)
                  if np.linalg.norm(v.position - self.ego.position) <= SENSOR_RANGE]
        if not others:
            return []
        boxes = np.concatenate([self._box(v) for v in others])
        eye = np.array([self.ego.position[0], frames.to_road(self.ego.position[1])])
        seen = []
        for i, v in enumerate(others):
            corners = geometry.box_corners(boxes[i:i + 1])[0]  # (4, 2)
            points = np.concatenate([corners * 0.98 + boxes[i, :2] * 0.02, boxes[i:i + 1, :2]])  # just inside
            mask = np.ones(boxes.shape[0], dtype=bool)
            mask[i] = False
            if np.any(geometry.line_of_sight(eye, points, boxes[mask])):
                seen.append(v)
        return seen

    def lane_visibility(self, lanes: np.ndarray, step: float = 5.0) -> np.ndarray:
        """How far ahead of the ego each lane's centre line is in sight without a gap [m]: (L,),
        sampled every ``step`` m up to ``SENSOR_RANGE``, other road users' bodies occluding."""
        if lanes.shape[0] == 0:
            return np.zeros(0)
        others = [v for v in self._others() if np.linalg.norm(v.position - self.ego.position) <= SENSOR_RANGE]
        ahead = np.arange(step, SENSOR_RANGE + 1e-9, step)
        if not others:
            return np.full(lanes.shape[0], SENSOR_RANGE)
        boxes = np.concatenate([self._box(v) for v in others])
        eye = np.array([self.ego.position[0], frames.to_road(self.ego.position[1])])
        points = np.stack(np.broadcast_arrays(eye[0] + ahead[None, :], lanes[:, :1]), axis=-1)  # (L, K, 2)
        seen = geometry.line_of_sight(eye, points, boxes)  # (L, K)
        first_hidden = np.where(seen.all(axis=1), ahead.size, np.argmin(seen, axis=1))
        return np.where(first_hidden > 0, ahead[np.maximum(first_hidden - 1, 0)], 0.0) if ahead.size else np.zeros(0)

    def approach_sight(self) -> tuple[np.ndarray, ...]:
        """Which points of each approach to the route are in sight (:func:`adapters.approaches.
        approach_visibility`): the other road users' and the road's objects' bodies occlude."""
        route = self.ego.lane_route
        if route is None or not route.approaches:
            return ()
        solid = self._others() + list(self.base.road.objects)
        boxes = np.concatenate([self._box(v) for v in solid]) if solid else np.zeros((0, 5))
        eye = np.array([self.ego.position[0], frames.to_road(self.ego.position[1])])
        return approach_visibility(eye, route.approaches, boxes, SENSOR_RANGE)

    def sites_in_sight(self, seen: list) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """What the ego sees of the street's pedestrian sites: (K,) in sight (the site, or the
        pedestrian that started there), (K,) a pedestrian seen, (K, 2) its road-frame position
        (NaN unseen).  ``seen``: the road users in sight (:meth:`visible_users`).  A site is in
        sight when the line from the ego's centre to it is clear of every solid body."""
        sites = self.scenario.world.pedestrian_sites
        k = len(sites)
        if not self.street or not k:
            return np.zeros(0, dtype=bool), np.zeros(0, dtype=bool), np.zeros((0, 2))
        solid = [v for v in self._others() + list(self.base.road.objects) if v.collidable]
        boxes = np.concatenate([self._box(v) for v in solid]) if solid else np.zeros((0, 5))
        eye = np.array([self.ego.position[0], frames.to_road(self.ego.position[1])])
        site_visible = geometry.line_of_sight(eye, np.array([[s.x, s.y] for s in sites]), boxes)
        present, position = np.zeros(k, dtype=bool), np.full((k, 2), np.nan)
        for i, ped in enumerate(self.base.pedestrians):
            if ped is not None and any(ped is v for v in seen):
                present[i] = True
                position[i] = [float(ped.position[0]), frames.to_road(ped.position[1])]
        return site_visible | present, present, position

    def _observe(self) -> Observation:
        e = self.ego
        lanes, width, limit = self.lanes()
        seen = self.visible_users()
        users = tuple(
            RoadUser(id=self._user_id(v), kind=_kind(v), x=float(v.position[0]),
                     y=frames.to_road(v.position[1]), heading=frames.to_road(v.heading), vx=float(v.velocity[0]),
                     vy=frames.to_road(v.velocity[1]), ax=self._acceleration(v), length=float(v.LENGTH), width=float(v.WIDTH),
                     curvature=lane_curvature(getattr(v, "lane", None), v.position))
            for v in seen)
        observed, present, position = self.sites_in_sight(seen)
        self._speeds = {self._user_id(v): float(v.speed) for v in self._others()}
        half = width / 2.0 if np.isfinite(width) else self.scenario.world.lane_width / 2.0
        y = frames.to_road(e.position[1])
        if e.lane_route is None:
            frame, pose, lateral, visibility = None, None, y, self.lane_visibility(lanes)
        else:  # the hidden-car hypothesis needs straight oncoming lanes along x: none in a lane frame
            frame, pose = e.lane_route.frame, e.frame_pose()
            lateral, visibility = pose.r, np.zeros(0)
        return Observation(
            t=self.t, x=float(e.position[0]), y=y, heading=frames.to_road(e.travel_heading), speed=float(e.speed),
            vx=float(e.velocity_xy[0]), vy=frames.to_road(e.velocity_xy[1]), ax=float(e.accel_xy[0]), ay=frames.to_road(e.accel_xy[1]),
            lane_exit=self._off_road(lateral, lanes, half), road_users=users, lanes=lanes, lane_width=width,
            speed_limit=limit, lane_visibility=visibility, route=frame, frame_pose=pose,
            conflict_zones=np.zeros((0, 2)) if e.lane_route is None else e.lane_route.conflict_zones,
            ped_observed=observed, ped_present=present, ped_position=position, 
            approaches=() if e.lane_route is None else e.lane_route.approaches, approach_visible=self.approach_sight(),
            conflict=bool(self.street and self.base.conflict()))

    def _user_id(self, v) -> int:
        """A stable id for a road user of this episode: a counter stored on the object (Python's
        id() is reused once highway-env removes a vehicle that left the road)."""
        uid = getattr(v, "_aif_user_id", None)
        if uid is None:
            self._next_id += 1
            uid = self._next_id
            v._aif_user_id = uid
        return uid

    def _acceleration(self, v) -> float:
        """A road user's realised acceleration over the last step [m/s^2] (its speed change, as a
        driver or a radar reads it; 0 on its first step)."""
        last = self._speeds.get(self._user_id(v))
        return 0.0 if last is None or self.t == 0.0 else (float(v.speed) - last) / self.dt

    @staticmethod
    def _off_road(y: float, lanes: np.ndarray, half: float) -> bool:
        return bool(lanes.shape[0] == 0 or y > lanes[:, 0].max() + half or y < lanes[:, 0].min() - half)

    def lead(self) -> tuple[float, float]:
        """Body gap [m] and speed [m/s] along the ego's heading (its velocity's component there:
        less than its speed for a car crossing or turning in front, negative for an oncoming one)
        of the nearest vehicle ahead whose body overlaps the ego's lane band (NaN when none), along
        and across the ego's body; one whose body reaches back past the ego's front is beside it,
        not ahead, and leads it (at gap 0) only when the bodies touch.  A pedestrian crossing in
        front is not a vehicle to keep a time gap to (its gap is ``ped_gap``)."""
        e = self.ego
        best = (NAN, NAN)
        c, s = math.cos(e.heading), math.sin(e.heading)
        for v in self._others():
            if not v.collidable:
                continue
            rel = v.position - e.position
            dx, dy = c * rel[0] + s * rel[1], c * rel[1] - s * rel[0]
            if dx <= 0 or abs(dy) >= (v.WIDTH + EGO_WIDTH) / 2.0 + 0.3:
                continue
            gap = dx - (v.LENGTH + EGO_LENGTH) / 2.0
            if gap < 0.0:  # beside the ego (its body reaches back past the ego's front): a lead only when touching
                if not geometry.boxes_touch(geometry.body_box(e.position[0], e.position[1], EGO_LENGTH, EGO_WIDTH, e.heading),
                                            geometry.body_box(v.position[0], v.position[1], v.LENGTH, v.WIDTH, v.heading))[0, 0]:
                    continue
                gap = 0.0
            if not np.isfinite(best[0]) or gap < best[0]:
                best = (float(gap), float(v.velocity[0] * c + v.velocity[1] * s))
        return best

    def ground_truth(self) -> GroundTruth:
        e = self.ego
        lanes, width, _ = self.lanes()
        half = width / 2.0 if np.isfinite(width) else self.scenario.world.lane_width / 2.0
        gap, speed = self.lead()
        y = frames.to_road(e.position[1])
        s, lateral = (float(e.position[0]), y) if e.lane_route is None else (float(e.frame_state[0]), float(e.frame_state[2]))
        centre = float(lanes[np.argmin(np.abs(lanes[:, 0] - lateral)), 0]) if lanes.shape[0] else NAN
        ped_gap = self.base.ped_gap() if self.street else None
        return GroundTruth(
            x=float(e.position[0]), y=y, heading=frames.to_road(e.travel_heading), speed=float(e.speed),
            vx=float(e.velocity_xy[0]), vy=frames.to_road(e.velocity_xy[1]), ax=float(e.accel_xy[0]), ay=frames.to_road(e.accel_xy[1]),
            lane_exit=self._off_road(lateral, lanes, half), collision=bool(e.crashed),
            contact_speed=NAN if self.contact_speed is None else self.contact_speed, lead_gap=gap, lead_speed=speed,
            collided_with=self.collided_with, s=s, r=lateral, lane_centre=centre,
            conflict=bool(self.street and self.base.conflict()), ped_gap=NAN if ped_gap is None else float(ped_gap))

    def render(self):
        return self.env.render()

    def version(self) -> str:
        return "highway-env " + importlib.metadata.version("highway-env")

    def close(self) -> None:
        self.env.close()

    # -- records for the animation (appended: read-only views of the true road) -------------------
    def road_users_truth(self) -> tuple[RoadUser, ...]:
        """Every road user (and static object) within ``SENSOR_RANGE`` of the ego's centre, seen or
        not, as it truly is, in the road frame (y and heading mirrored as in :meth:`_box`), sorted
        by id: x, y [m], heading [rad], vx, vy [m/s], length, width [m]; ``ax`` is NaN (not
        recorded).  Ids are those of :attr:`Observation.road_users` (:meth:`_user_id`)."""
        near = [v for v in self._others() + list(self.base.road.objects)
                if np.linalg.norm(v.position - self.ego.position) <= SENSOR_RANGE]
        users = [RoadUser(id=self._user_id(v), kind=_kind(v), x=float(v.position[0]), y=frames.to_road(v.position[1]),
                          heading=frames.to_road(v.heading), vx=float(v.velocity[0]), vy=frames.to_road(v.velocity[1]), ax=NAN,
                          length=float(v.LENGTH), width=float(v.WIDTH)) for v in near]
        return tuple(sorted(users, key=lambda u: u.id))

    def lane_lines(self, spacing: float = 2.0) -> list[dict]:
        """The centre line of every lane of the road network in the road frame (y mirrored), for
        drawing: ``[{"centre": [[x, y], ...] [m], "width": w [m]}, ...]`` in the network's order.
        A straight lane is its two ends; any other (a merging ramp's sine lane — a subclass of
        ``StraightLane`` —, a circular lane) is sampled every ``spacing`` m along its length
        (``lane.position(s, 0)``)."""
        lines = []
        for lane in self.base.road.network.lanes_list():
            length = float(lane.length)
            n = 2 if type(lane) is StraightLane else max(2, int(math.ceil(length / spacing)) + 1)
            points = [lane.position(s, 0.0) for s in np.linspace(0.0, length, n)]
            centre = [[round(float(p[0]), 3) + 0.0, round(frames.to_road(p[1]), 3) + 0.0] for p in points]  # + 0.0: no -0.0
            lines.append({"centre": centre, "width": round(float(lane.width_at(0.0)), 3)})
        return lines
