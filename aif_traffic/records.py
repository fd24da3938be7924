"""The records that cross between a world and a driver, in the road frame and SI units.

x along the lane (forward), y lateral (positive to the left), heading counter-clockwise [rad].
A world's sensor fills an :class:`Observation`; a driver answers with an :class:`Action`.  Values
the driver cannot see at a step are NaN (pedestrian positions behind an occluder, the lane position
while the gaze is off road).
"""

from __future__ import annotations

from dataclasses import dataclass, field, fields

import numpy as np

from aif_traffic.route import Approach, FramePose, RouteFrame


@dataclass(frozen=True)
class Action:
    """One 5 Hz control decision."""

    acceleration: float = 0.0  # longitudinal [m/s^2]
    lateral_acceleration: float = 0.0  # [m/s^2], point-mass models
    steering_rate: float = 0.0  # [rad/s], bicycle models
    gaze: int = 1  # 1 on road, 0 off road


@dataclass(frozen=True)
class RoadUser:
    """Another road user as the driver sees it, in the road frame.

    x, y: centre [m]; heading [rad]; vx, vy [m/s]; ax: acceleration along its heading [m/s^2];
    length, width: its body [m]; kind: car, truck, bus, bicycle or pedestrian; curvature: of the
    lane it drives, at its position [1/m] (+ left; 0 on a straight lane or off any lane) -- what the
    driver sees of the road bending under it; turn: how far [rad] that lane still turns ahead of it
    (to the lane's end; inf: not known, the bend goes on), so that a prediction along the bend
    turns no further than the lane does; bend_at: how far [m] it goes straight on before that bend
    begins (0: it is in it) -- a car on a straight lane signalling its turn at the junction ahead
    has the turn's curvature and angle there, ``bend_at`` m ahead; gives_way: the world's right of
    way says it gives way to the ego at the junction ahead and it can still stop before its line
    (SUMO: :mod:`aif_traffic.adapters.sumo_priority`; False where a world does not say).
    """

    id: int
    kind: str
    x: float
    y: float
    heading: float
    vx: float
    vy: float
    ax: float
    length: float
    width: float
    curvature: float = 0.0
    turn: float = float("inf")
    bend_at: float = 0.0
    gives_way: bool = False


@dataclass(frozen=True)
class Observation:
    """What the driver perceives at one step.

    ``ped_observed[k]``: site k (or the pedestrian that came from it) is in line of sight.
    ``ped_present[k]``: a pedestrian was seen there (meaningful only where observed).
    ``ped_position[k]``: its position [m], NaN where not seen.
    """

    t: float  # [s]
    x: float  # [m]
    y: float  # [m]
    heading: float  # [rad]
    speed: float  # [m/s]
    vx: float  # [m/s]
    vy: float  # [m/s]
    ax: float  # [m/s^2]
    ay: float  # [m/s^2]
    steering: float = float("nan")  # [rad]
    steering_rate: float = float("nan")  # [rad/s]
    gaze: int = 1
    ped_observed: np.ndarray = field(default_factory=lambda: np.zeros(0, dtype=bool))
    ped_present: np.ndarray = field(default_factory=lambda: np.zeros(0, dtype=bool))
    ped_position: np.ndarray = field(default_factory=lambda: np.zeros((0, 2)))
    conflict: bool = False
    lane_exit: bool = False
    crossed_left: bool = False  # rumble strip: the ego is beyond the left lane edge
    crossed_right: bool = False
    road_users: tuple[RoadUser, ...] = ()  # the ones in line of sight (traffic worlds; SUMO Scenario 1, for the record)
    lanes: np.ndarray = field(default_factory=lambda: np.zeros((0, 2)))  # (L, 2): centre y [m], direction (+1 the ego's, -1 oncoming)
    lane_width: float = float("nan")  # [m]
    speed_limit: float = float("nan")  # [m/s] of the ego's lane (traffic worlds)
    lane_visibility: np.ndarray = field(default_factory=lambda: np.zeros(0))  # (L,) [m] how far ahead each lane is in sight
    route: RouteFrame | None = None  # the lane frame of the ego's route (traffic worlds with curved lanes; None: x, y)
    frame_pose: FramePose | None = None  # the ego in that frame (lanes' centre offsets are then r values)
    conflict_zones: np.ndarray = field(default_factory=lambda: np.zeros((0, 2)))  # (Z, 2) [s_in, s_out] [m] of the route where other roads' lanes cross or merge
    stop_lines: np.ndarray = field(default_factory=lambda: np.zeros((0, 2)))  # (K, 2) [s [m] along the route, state: 1 red, 0.5 amber, 0 green] of the stop lines ahead (SUMO: traffic lights; the route's end, always 1)
    approaches: tuple[Approach, ...] = ()  # the lanes that cross or merge into the route, traced upstream (traffic worlds with a route)
    approach_visible: tuple[np.ndarray, ...] = ()  # per approach (n,) bool: its points in line of sight now
    approach_open: np.ndarray = field(default_factory=lambda: np.zeros(0, dtype=bool))  # (A,) per approach: a car on it may come into the route regardless of the ego now (SUMO: not when its link gives way to the ego's -- red for it, or yielding at that junction -- nor once the ego is past it or far from it; empty: all open)
    walls: np.ndarray = field(default_factory=lambda: np.zeros((0, 4)))  # (W, 4) [x0, y0, x1, y1] [m] in the road frame: walls that block the line of sight (SUMO: the net's building polygons near the ego or its route; the driver knows them as it knows the road)
    lane_ahead: np.ndarray = field(default_factory=lambda: np.zeros((0, 0)))  # (L, K+1) [m] each of lanes' rows' centre offset at s_k = s + k * LANE_AHEAD_STEP along the route ahead (SUMO: where the route's centre line moves across lanes along an edge; empty: the lanes run parallel to it)
    road_end: float = float("nan")  # [m] s along the route where the road ends (SUMO: the route's end; beyond it is off the road; NaN: none)
    lanes_end: float = float("nan")  # [m] s along the route where lanes end (SUMO: the junction ahead; NaN: unknown)
    route_lane: float = float("nan")  # [m] centre offset (one of lanes' rows) of the lane the route leaves the ego's road by (SUMO, several lanes; NaN: any lane)


NAN = float("nan")
LANE_AHEAD_STEP = 5.0  # [m] between the samples of Observation.lane_ahead


@dataclass(frozen=True)
class GroundTruth:
    """The true world at one step, in the road frame (for the CSV and the metrics; never the
    driver's).  Fields a world does not have are NaN (Scenario 1 has no steering angle)."""

    x: float  # [m]
    y: float  # [m], + left
    heading: float  # [rad]
    speed: float  # [m/s]
    vx: float  # [m/s]
    vy: float  # [m/s]
    ax: float  # [m/s^2], as realised
    ay: float = NAN  # [m/s^2]
    steering: float = NAN  # [rad]
    steering_rate: float = NAN  # [rad/s]
    gaze: int = 1  # 1 on road
    conflict: bool = False  # a pedestrian in the path within the conflict reach, during the step
    lane_exit: bool = False  # the ego's centre beyond a lane edge
    ped_gap: float = NAN  # [m], body to body, to the nearest pedestrian still in the path
    collision: bool = False  # the ego's body has touched anything solid (latched)
    contact_speed: float = NAN  # [m/s] at the first contact
    lead_gap: float = NAN  # [m], body to body, to the nearest vehicle ahead in the ego's lane (traffic worlds)
    lead_speed: float = NAN  # [m/s] of that vehicle along the ego's heading (route) where it is (negative: oncoming)
    collided_with: str = ""  # the kind of road user the ego first touched ("" none; traffic worlds)
    s: float = NAN  # [m] along the ego's route (traffic worlds; x on a straight road along x)
    r: float = NAN  # [m] left of the route's centre line (y on a straight road along x)
    lane_centre: float = NAN  # [m] the r of the nearest lane centre (which lane the ego is in)
    red_light: bool = False  # the ego's front crossed the stop line of a red light during the step (traffic worlds)
    arrived: bool = False  # the ego reached its route's end and left the simulation (SUMO traffic world; latched)

    def as_dict(self) -> dict:
        """The fields by name (the trajectory CSV's truth columns)."""
        return {f.name: getattr(self, f.name) for f in fields(self)}
