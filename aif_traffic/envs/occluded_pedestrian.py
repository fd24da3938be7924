"""``aif_traffic/OccludedPedestrian-v0``: a straight street, parked occluders, hidden pedestrians.

A highway-env scenario entirely in highway-env's own frame: x forward, y to the driver's
*right*, headings clockwise seen from above — config, state, commands, the sensor's rules and
observations alike (the road frame, y to the left, is the adapter's:
:mod:`aif_traffic.adapters.frames`; the defaults below put the parked vehicle on the right kerb,
at +y).  The ego is a point mass driven by accelerations ``[ax, ay]``
(below); its forward speed never goes below 0.  Occluders are solid :class:`Obstacle` boxes; at each site
with ``present`` a :class:`Pedestrian` waits and walks across the road once the ego comes within
``trigger_distance``.  The env's sensor gives the partial observation by line of sight in the
true world (:func:`aif_traffic.geometry.line_of_sight`).

Contact is checked after every simulation frame (15 Hz): the ego's body (``ego.length`` x
``ego.width``, aligned with the road) against the pedestrians' bodies (highway-env does not
collide them: ``collidable = False``) and the occluders, plus highway-env's own crash flag.  The
first contact latches ``contact`` and records the ego's speed then (``contact_speed``); from then
on the ego is ``crashed`` and stops.  A conflict is a pedestrian in the ego's path within
``conflict_reach`` of the ego's centre along x (default: ``safe_distance`` from the ego's bumpers,
``safe_distance + length / 2``).

Actions (:class:`~aif_traffic.envs.common.SensorEnv`): ``[ax, ay]``, by default a float32 Box in
[-1, 1]² scaled onto ``acceleration_range`` (0 is no acceleration); with ``physical_actions`` the
accelerations themselves in m/s² (the driver's, through the highway adapter).

Observation (float32, :meth:`OccludedPedestrianEnv.observation_bounds`), all in highway-env's frame
(y to the right: the CSVs' y is the mirror, y to the left):
``[x, y, vx, vy, ax, ay, heading of travel, speed, conflict, lane_exit]`` then per site
``[site_seen, ped_seen, ped_x, ped_y]``: ``site_seen`` 1 when the line of sight reaches the site
or its pedestrian, ``ped_seen`` 1 when a pedestrian there is in sight — the mask of ``ped_x``,
``ped_y``, which are 0 while it is not.  Reward per step: ``vx / speed_limit`` − 10 × conflict;
terminated at the first contact, truncated at ``duration``.
"""

from __future__ import annotations

import numpy as np
from highway_env import utils
from highway_env.road.lane import LineType, StraightLane
from highway_env.road.road import Road, RoadNetwork
from highway_env.vehicle.kinematics import Vehicle
from highway_env.vehicle.objects import Obstacle

from aif_traffic import geometry
from aif_traffic.envs.common import SensorEnv
from aif_traffic.kinematics import step_point_mass

EGO_FIELDS = 10
SITE_FIELDS = 4
SITE_SEEN, PED_SEEN, PED_X, PED_Y = range(SITE_FIELDS)  # a site's fields


class PointMassVehicle(Vehicle):
    """The ego as a point mass with commanded accelerations (m/s²) along x and y.

    A point mass has no yaw: the body (drawn, and used for collisions) stays aligned with the
    road while the point slides sideways, as the driver's model assumes.  ``travel_heading`` is the
    direction of the velocity.
    """

    def __init__(self, road, position, velocity):
        vx, vy = float(velocity[0]), float(velocity[1])
        super().__init__(road, position, heading=0.0, speed=float(np.hypot(vx, vy)))
        self.velocity_xy = np.array([vx, vy], dtype=float)
        self.accel_xy = np.zeros(2)
        self.command = np.zeros(2)

    def act(self, action=None) -> None:
        if action is not None:
            self.command = np.asarray(action, dtype=float)

    def step(self, dt: float) -> None:
        (vx, vy), (ax, ay) = self.velocity_xy, self.command
        if self.crashed:
            ax, ay = -vx / dt, -vy / dt
        x, vx, ax, y, vy, ay = step_point_mass(self.position[0], vx, self.position[1], vy, ax, ay, dt)
        self.position = np.array([x, y])
        self.accel_xy = np.array([ax, ay])
        new = np.array([vx, vy])
        self.velocity_xy = new
        self.speed = float(np.hypot(*new))
        self.on_state_update()

    @property
    def velocity(self) -> np.ndarray:
        return self.velocity_xy

    @property
    def travel_heading(self) -> float:
        """Direction of travel [rad] (0 at a standstill)."""
        v = self.velocity_xy
        return float(np.arctan2(v[1], v[0])) if np.hypot(*v) > 1e-9 else 0.0


class Pedestrian(Vehicle):
    """A pedestrian that waits at the kerb, then walks straight across the road.

    walk_direction: +1 walks towards +y, -1 towards -y; walk_speed [m/s].
    """

    LENGTH = 0.6  # [m]
    WIDTH = 0.6  # [m]

    def __init__(self, road, position, walk_direction: float, walk_speed: float):
        super().__init__(road, position, heading=np.pi / 2 * walk_direction, speed=0.0)
        self.walk_direction = float(walk_direction)
        self.walk_velocity = np.array([0.0, walk_direction * walk_speed])
        self.walking = False
        self.collidable = False
        self.color = (230, 120, 20)

    def act(self, action=None) -> None:
        return None  # its motion is fixed: start() sets it walking

    def start(self) -> None:
        self.walking = True
        self.speed = float(np.linalg.norm(self.walk_velocity))

    def step(self, dt: float) -> None:
        if self.walking:
            self.position = self.position + self.walk_velocity * dt
        self.on_state_update()


class OccludedPedestrianEnv(SensorEnv):
    """Scenario 1 world for highway-env (frame: y to the right, as highway-env draws it)."""

    @classmethod
    def default_config(cls) -> dict:
        config = super().default_config()
        utils.update_config(config, {  # occlusion_1c's street and episode (conflict_reach aside: 1c's is 2 m)
            "duration": 10.0,  # [s]
            "lane_width": 3.0,  # [m]
            "speed_limit": 10.0,  # [m/s]
            "road_length": 200.0,  # [m]
            "ego": {"x": 0.0, "y": 0.0, "speed": 10.0, "length": 5.0, "width": 2.0},
            "occluders": [[30.0, 2.75, 12.0, 2.5, 0.0]],  # [x, y, length, width, heading]
            "sites": [[39.0, 2.0, 0.0]],  # [x, y, present]
            "pedestrian": {"speed": 1.4, "trigger_distance": 20.0, "clear_margin": 0.5},
            "safe_distance": 2.0,  # [m]
            "conflict_reach": None,  # [m] from the ego's centre along x; None: safe_distance + ego length / 2
            "acceleration_range": [-8.0, 8.0],  # [m/s^2], action space bounds
            "screen_width": 800,
            "screen_height": 200,
            "scaling": 7.0,
            "centering_position": [0.35, 0.5],
        })
        return config

    # -- spaces ---------------------------------------------------------------------------------
    def command_bounds(self) -> tuple[np.ndarray, np.ndarray]:
        lo, hi = self.config["acceleration_range"]
        return np.array([lo, lo], dtype=float), np.array([hi, hi], dtype=float)

    def observation_bounds(self) -> tuple[np.ndarray, np.ndarray]:
        """Bounds that hold over the configured episode: with T = ``duration``, A the largest
        |acceleration| and v = ego speed + A T, positions lie in [x_min, x_max] × [−y_max, y_max]
        (x_min = min(0, ego x, sites' x) − 1, x_max = max(0, sites' x + 1, ego x + v T + 1), y_max =
        max(|ego y| + v T, |site y| + pedestrian speed × T) + 1) [m]; vx, vy in ±v and the speed in
        [0, √2 v + 1] [m/s]; ax, ay in ±(max(A, v × simulation_frequency) + 1) [m/s²] (a contact
        stops the ego within one frame); the heading in [−π, π] [rad]; flags and masks in [0, 1]."""
        c = self.config
        lo, hi = c["acceleration_range"]
        T, a_max = float(c["duration"]), max(abs(lo), abs(hi))
        v = c["ego"]["speed"] + a_max * T
        xs = [s[0] for s in c["sites"]]
        x_min = min([0.0, c["ego"]["x"]] + xs) - 1.0
        x_max = max([0.0, c["ego"]["x"] + v * T] + xs) + 1.0
        y_max = max([abs(c["ego"]["y"]) + v * T] + [abs(s[1]) + c["pedestrian"]["speed"] * T for s in c["sites"]]) + 1.0
        acc = max(a_max, v * c["simulation_frequency"]) + 1.0
        ego_lo = [x_min, -y_max, -v, -v, -acc, -acc, -np.pi, 0.0, 0.0, 0.0]
        ego_hi = [x_max, y_max, v, v, acc, acc, np.pi, np.sqrt(2.0) * v + 1.0, 1.0, 1.0]
        n = len(c["sites"])
        return (np.array(ego_lo + [0.0, 0.0, x_min, -y_max] * n, dtype=float),
                np.array(ego_hi + [1.0, 1.0, x_max, y_max] * n, dtype=float))

    # -- scene ----------------------------------------------------------------------------------
    def _reset(self) -> None:
        c = self.config
        half = c["lane_width"] / 2.0
        net = RoadNetwork()
        length, shoulder = c["road_length"], 2.5
        solid, striped, none = LineType.CONTINUOUS_LINE, LineType.STRIPED, LineType.NONE
        lanes = [
            (-half - shoulder / 2, shoulder, (solid, striped)),  # left of the ego's lane
            (0.0, c["lane_width"], (none, none)),
            (half + shoulder / 2, shoulder, (striped, solid)),  # kerbside lane (parked vehicles)
        ]
        for y, width, lines in lanes:
            net.add_lane("a", "b", StraightLane([-20.0, y], [length, y], width=width, line_types=lines,
                                                speed_limit=c["speed_limit"]))
        self.road = Road(network=net, np_random=self.np_random, record_history=self.config["show_trajectories"])
        for x, y, ln, wd, hd in c["occluders"]:
            obstacle = Obstacle(self.road, [x, y], heading=hd)
            obstacle.LENGTH, obstacle.WIDTH = ln, wd
            obstacle.diagonal = float(np.hypot(ln, wd))
            self.road.objects.append(obstacle)
        ego = PointMassVehicle(self.road, [c["ego"]["x"], c["ego"]["y"]], [c["ego"]["speed"], 0.0])
        ego.color = (50, 200, 0)
        ego.LENGTH, ego.WIDTH = c["ego"].get("length", 5.0), c["ego"].get("width", 2.0)
        ego.diagonal = float(np.hypot(ego.LENGTH, ego.WIDTH))
        self.road.vehicles.append(ego)
        self.vehicle = ego
        self.pedestrians: list[Pedestrian | None] = []
        for x, y, present in c["sites"]:
            if present:
                # walks away from its kerb: from the right kerb (y > 0) towards -y, else towards +y
                ped = Pedestrian(self.road, [x, y], -1.0 if y > 0 else 1.0, c["pedestrian"]["speed"])
                self.road.vehicles.append(ped)
                self.pedestrians.append(ped)
            else:
                self.pedestrians.append(None)
        self._boxes = geometry.boxes_array(np.array(c["occluders"], dtype=float))
        self._sites = np.array([s[:2] for s in c["sites"]], dtype=float).reshape(-1, 2)
        self.contact = False
        self.contact_speed: float | None = None
        self._check_contact()
        self._last_conflict = self._conflict_now()

    # -- the true world's sensor ----------------------------------------------------------------
    def _in_path(self, k: int) -> bool:
        """A present pedestrian that has not yet walked past the far edge of the ego's lane by
        the ``clear_margin``."""
        ped = self.pedestrians[k]
        if ped is None:
            return False
        half = self.config["lane_width"] / 2.0
        return not bool(geometry.lane_crossed(ped.walk_direction, ped.position[1], half,
                                              self.config["pedestrian"]["clear_margin"]))

    @property
    def conflict_reach(self) -> float:
        """How far from the ego's centre along x a pedestrian in its path is a conflict [m]."""
        reach = self.config.get("conflict_reach")
        if reach is None:
            return float(self.config["safe_distance"] + self.vehicle.LENGTH / 2.0)
        return float(reach)

    def _conflict_now(self) -> bool:
        x = self.vehicle.position[0]
        d = self.conflict_reach
        return any(self._in_path(k) and abs(x - ped.position[0]) < d for k, ped in enumerate(self.pedestrians) if ped)

    # -- bodies ---------------------------------------------------------------------------------
    def ego_body(self) -> np.ndarray:
        """The ego's body as a (1, 5) box (highway-env frame); a point mass does not yaw."""
        v = self.vehicle
        return geometry.body_box(v.position[0], v.position[1], v.LENGTH, v.WIDTH)

    def pedestrian_bodies(self) -> dict[int, np.ndarray]:
        """Per site with a pedestrian, its body as a (1, 5) box, each side >= MIN_BODY_SIZE."""
        return {k: geometry.body_box(p.position[0], p.position[1], p.LENGTH, p.WIDTH, p.heading,
                                     geometry.MIN_BODY_SIZE) for k, p in enumerate(self.pedestrians) if p is not None}

    def _touching(self) -> bool:
        """Whether the ego's body touches a pedestrian's, an occluder, or highway-env crashed it."""
        if self.vehicle.crashed:
            return True
        others = list(self.pedestrian_bodies().values()) + [self._boxes]
        return bool(geometry.boxes_touch(self.ego_body(), np.concatenate(others)).any())

    def _check_contact(self) -> None:
        """Latch the first contact and the ego's speed then [m/s]; the ego then stops (crashed)."""
        if not self.contact and self._touching():
            self.contact, self.contact_speed = True, float(self.vehicle.speed)
            self.vehicle.crashed = True

    def conflict(self) -> bool:
        """A conflict with a pedestrian in the ego's path at any frame of the last step."""
        return bool(self._last_conflict)

    def lane_exit(self) -> bool:
        return bool(abs(self.vehicle.position[1]) > self.config["lane_width"] / 2.0)

    def _sense(self) -> np.ndarray:
        v = self.vehicle
        eye = v.position
        out = [v.position[0], v.position[1], v.velocity_xy[0], v.velocity_xy[1], v.accel_xy[0], v.accel_xy[1],
               v.travel_heading, v.speed, float(self._last_conflict), float(self.lane_exit())]
        site_visible = geometry.line_of_sight(eye, self._sites, self._boxes) if len(self._sites) else []
        for k, ped in enumerate(self.pedestrians):
            ped_visible = ped is not None and bool(geometry.line_of_sight(eye, ped.position, self._boxes))
            observed = bool(site_visible[k]) or ped_visible
            if ped_visible:
                out += [1.0, 1.0, ped.position[0], ped.position[1]]
            else:
                out += [float(observed), 0.0, 0.0, 0.0]  # ped_seen 0 masks the position
        return np.array(out, dtype=np.float64)

    def ped_gap(self) -> float | None:
        """Shortest distance between the ego's body and the body of the nearest pedestrian still
        in its path [m] (0 in contact), None when there is none."""
        gaps = [float(geometry.box_distance(self.ego_body(), body)[0, 0])
                for k, body in self.pedestrian_bodies().items() if self._in_path(k)]
        return min(gaps) if gaps else None

    # -- stepping -------------------------------------------------------------------------------
    def _command(self, action: np.ndarray) -> None:
        self.vehicle.act(action)
        self._last_conflict = False

    def _before_frame(self) -> None:
        trigger = self.config["pedestrian"]["trigger_distance"]
        for ped in self.pedestrians:
            if ped is not None and not ped.walking and ped.position[0] - self.vehicle.position[0] <= trigger:
                ped.start()

    def _after_frame(self) -> None:
        self._last_conflict |= self._conflict_now()  # any frame of the step
        self._check_contact()

    def _reward(self, action) -> float:
        """Progress at the speed limit is worth 1 per step; a conflict costs 10."""
        return float(self.vehicle.velocity_xy[0] / self.config["speed_limit"] - 10.0 * self._last_conflict)

    def _is_terminated(self) -> bool:
        return bool(self.vehicle.crashed)

    def _info(self, obs, action=None) -> dict:
        return {"speed": float(self.vehicle.speed), "crashed": bool(self.vehicle.crashed),
                "conflict": bool(self._last_conflict), "ped_gap": self.ped_gap(), "contact": self.contact,
                "contact_speed": self.contact_speed}
