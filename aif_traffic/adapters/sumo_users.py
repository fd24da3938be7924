"""SUMO's road users as a SUMO world reads them, what the ego sees of them, and the net's lanes.

:class:`SumoRoadUsers` is mixed into a :class:`~aif_traffic.adapters.sumo.SumoWorld` subclass
(it uses the world's ``traci``, ``_pose()``, ``_centre_box()``, ``person_body()``, ``net``,
``net_file`` and ``lane_offset``, and the ``_ids`` and ``_kinds`` tables the world empties at every reset):
:meth:`~SumoRoadUsers._read_users` reads every SUMO vehicle (not the ego) and person whose body
centre lies within :data:`SENSOR_RANGE` of the ego's centre, :meth:`~SumoRoadUsers.visible_users`
keeps those in line of sight from the ego's centre (every other body occluding), and
:meth:`~SumoRoadUsers.lane_lines` gives the net's lanes in the road frame for drawing (the
sidecar's ``road``).  The traffic world's sensor is built on them; the occlusion world records
them beside its trajectory (``<run>.road_users.csv``) for the animation.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from aif_traffic import geometry
from aif_traffic.adapters.sumo_net import read_net

EGO = "ego"  # the ego's SUMO id (aif_traffic.adapters.sumo.EGO)
SENSOR_RANGE = 150.0  # [m], as highway-env's traffic world
BUS, TRUCK = ("bus", "coach", "tram"), ("truck", "trailer", "rail", "rail_urban", "rail_electric")


def vehicle_kind(vclass: str) -> str:
    """The road-user kind of a SUMO vehicle class: bicycle, bus, truck or car."""
    return "bicycle" if vclass == "bicycle" else "bus" if vclass in BUS else "truck" if vclass in TRUCK else "car"


@dataclass(frozen=True)
class SumoUser:
    """A SUMO road user at one step: ``key`` "vehicle:ID" or "person:ID"; ``uid`` its id in this
    episode; box (1, 5) in the road frame; speed [m/s] along its heading; lane id and lane
    position [m] ("" off a lane)."""

    key: str
    uid: int
    kind: str
    box: np.ndarray
    speed: float
    lane: str
    position: float

    @property
    def velocity(self) -> tuple[float, float]:
        h = float(self.box[0, 4])
        return self.speed * math.cos(h), self.speed * math.sin(h)


def visible(eye: np.ndarray, boxes: np.ndarray) -> np.ndarray:
    """Which bodies ``boxes`` (U, 5) have a corner (just inside) or their centre in line of sight
    from ``eye`` (2,) [m], every other body occluding: (U,) bool."""
    if not len(boxes):
        return np.zeros(0, dtype=bool)
    corners = geometry.box_corners(boxes) * 0.98 + boxes[:, None, :2] * 0.02  # (U, 4, 2)
    points = np.concatenate([corners, boxes[:, None, :2]], axis=1)  # (U, 5, 2)
    crosses = geometry.segments_cross_boxes(eye, points, boxes)  # (U, 5, U)
    own = np.eye(len(boxes), dtype=bool)[:, None, :]
    return np.any(~np.any(crosses & ~own, axis=-1), axis=-1)


class SumoRoadUsers:
    """SUMO's road users around the ego, for a :class:`~aif_traffic.adapters.sumo.SumoWorld`."""

    def _uid(self, key: str) -> int:
        if key not in self._ids:
            self._ids[key] = len(self._ids) + 1
        return self._ids[key]

    def _vehicle_kind(self, vid: str) -> str:
        kind = self._kinds.get(vid)
        if kind is None:
            vclass = getattr(self, "_occluder_classes", {}).get(vid)  # an occluder's own class (sumo.SumoWorld)
            kind = vehicle_kind(vclass or self.traci.vehicle.getVehicleClass(vid))
            self._kinds[vid] = kind
        return kind

    def _read_users(self) -> list[SumoUser]:
        """Every SUMO vehicle (not the ego) and person whose body centre lies within SENSOR_RANGE of
        the ego's centre, read once per step (kept as ``_users``)."""
        tr = self.traci
        ex, ey, _, _ = self._pose()
        users = []
        for vid in tr.vehicle.getIDList():
            if vid == EGO:
                continue
            box = self._centre_box(tr.vehicle.getPosition(vid), tr.vehicle.getAngle(vid), tr.vehicle.getLength(vid),
                                   tr.vehicle.getWidth(vid))
            if math.hypot(box[0, 0] - ex, box[0, 1] - ey) <= SENSOR_RANGE:
                users.append(SumoUser("vehicle:" + vid, self._uid("vehicle:" + vid), self._vehicle_kind(vid), box,
                                      float(tr.vehicle.getSpeed(vid)), tr.vehicle.getLaneID(vid),
                                      float(tr.vehicle.getLanePosition(vid))))
        for pid in tr.person.getIDList():
            box = self.person_body(pid)
            if math.hypot(box[0, 0] - ex, box[0, 1] - ey) <= SENSOR_RANGE:
                users.append(SumoUser("person:" + pid, self._uid("person:" + pid), "pedestrian", box,
                                      float(tr.person.getSpeed(pid)), "", 0.0))
        self._users = users
        return users

    def visible_users(self) -> list[SumoUser]:
        """The road users of this step (``_users``) whose body has a corner (just inside) or its
        centre in line of sight from the ego's centre, every other road user's body occluding."""
        users = self._users
        if not users:
            return []
        x, y, _, _ = self._pose()
        seen = visible(np.array([x, y]), np.concatenate([u.box for u in users]))
        return [u for u, v in zip(users, seen) if v]

    def lane_lines(self) -> list[dict]:
        """The centre line of every lane of the net the ego's class may use and of every sidewalk
        (not the junctions' crossings and walking areas), in the road frame, for drawing:
        ``[{"centre": [[x, y], ...] [m], "width": w [m]}, ...]`` in the net's order."""
        net = self.net
        if not any(e.getFunction() == "internal" for e in net.getEdges(withInternal=True)):
            net = read_net(self.net_file, internal=True)  # a world that reads the net without its junctions' lanes
        lines = []
        for edge in net.getEdges(withInternal=True):
            internal = edge.getFunction() != ""
            for lane in edge.getLanes():
                if (internal and not lane.allows("passenger")) or edge.getFunction() in ("crossing", "walkingarea"):
                    continue
                centre = [[round(float(px), 3) + 0.0, round(float(py) - self.lane_offset, 3) + 0.0]
                          for px, py in lane.getShape()]
                lines.append({"centre": centre, "width": round(float(lane.getWidth()), 3)})
        return lines


__all__ = ["BUS", "SENSOR_RANGE", "SumoRoadUsers", "SumoUser", "TRUCK", "vehicle_kind", "visible"]
