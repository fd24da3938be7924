"""The buildings of a SUMO configuration: its additional files' polygons as walls that block sight.

SUMO keeps buildings as ``<poly>`` shapes in additional files (polyconvert writes them from
OpenStreetMap with types such as ``building`` or ``building.yes``; netconvert's
``--polygon-output`` too).  :func:`building_walls` reads every polygon of the configuration's
additional files with sumolib (``sumolib.shapes.polygon.read``) whose type is ``building`` or
begins with ``building.``, and returns its edges, closed, as walls for
:func:`aif_traffic.geometry.segments_cross_walls`.  Shapes are in SUMO's frame (x east, y north
[m]), the net's frame: the traffic world's road frame, so nothing is shifted or mirrored.

Scenario 1's road frame on SUMO (:class:`~aif_traffic.adapters.sumo_net.RoadFrame`) is SUMO's
shifted by the ego lane's y along +x, and the route's lane frame (s, r) elsewhere, where its sites
and occluders are given and its line of sight is computed.  :func:`road_walls` takes the walls
there: shifted along +x; in a lane frame cut into pieces of at most ``WALL_PIECE`` m whose ends
are mapped to (s, r) (a wall beside a bend bends with the frame, as the lanes do), each piece kept
when both its ends lie near the route (:meth:`RoadFrame.near`: within the band of the centre line
and mapping back to themselves, not beyond a corner's outside, where the frame's (s, r) stand for
another point), runs of pieces the frame keeps straight joined again.  Either way only walls
within ``band`` of the ego lane's centre line and along the route's stretch are kept.
"""

from __future__ import annotations

import numpy as np

from aif_traffic import geometry
from aif_traffic.adapters.sumo_net import ROUND_TRIP
from aif_traffic.scenario import ScenarioError
from aif_traffic.sumo_config import SumoFiles

BUILDING = "building"
WALL_PIECE = 2.0  # [m] a wall is mapped into a route's lane frame in pieces this long at most
STRAIGHT = 1e-6  # [m] consecutive pieces whose joint lies this close to the line of their ends are joined


def is_building(kind: str) -> bool:
    """A polygon type that names a building: ``building`` or ``building.<anything>``."""
    return kind == BUILDING or kind.startswith(BUILDING + ".")


def building_walls(files: SumoFiles) -> np.ndarray:
    """(W, 4) walls [x0, y0, x1, y1] [m] of every building polygon of the additional files (none:
    (0, 4)); an unreadable file is a one-line ScenarioError naming it."""
    from sumolib.shapes import polygon

    walls = [np.zeros((0, 4))]
    for path in files.additionals:
        try:
            shapes = polygon.read(str(path))
        except KeyError as err:  # sumolib's reader needs the attribute
            raise ScenarioError(str(path), "poly", f"polygons with the attribute {err} (sumolib reads none without it)",
                                found="a polygon without it") from None
        except Exception as err:  # noqa: BLE001 - sumolib's SAX parser raises several kinds
            raise ScenarioError(str(path), "", f"an additional file sumolib can read ({' '.join(str(err).split())})") \
                from None
        walls += [geometry.polygon_walls(p.shape) for p in shapes if is_building(p.type or "")]
    return np.concatenate(walls)


def road_walls(walls: np.ndarray, road, x_range: tuple[float, float], band: float) -> np.ndarray:
    """SUMO walls (W, 4) [x0, y0, x1, y1] [m] in a road frame (``road``: a
    :class:`~aif_traffic.adapters.sumo_net.RoadFrame`, see the module docstring), those within
    ``band`` [m] of the ego lane's centre and along ``x_range`` (road x, [m]) widened by ``band``:
    (W', 4) [m] in the road frame."""
    walls = np.asarray(walls, dtype=float).reshape(-1, 4)
    if road.route is None:
        out = walls - np.array([0.0, road.lane_offset, 0.0, road.lane_offset])
    else:
        out = _framed_walls(walls, road, band)
    lo, hi = x_range[0] - band, x_range[1] + band
    keep = ((np.maximum(out[:, 0], out[:, 2]) >= lo) & (np.minimum(out[:, 0], out[:, 2]) <= hi)
            & (np.maximum(out[:, 1], out[:, 3]) >= -band) & (np.minimum(out[:, 1], out[:, 3]) <= band))
    return np.ascontiguousarray(out[keep])


def _framed_walls(walls: np.ndarray, road, band: float) -> np.ndarray:
    """The pieces of SUMO walls near a route in its lane frame (:func:`road_walls`)."""
    frame = road.route
    near_box = (frame.x.min() - band, frame.x.max() + band, frame.y.min() - band, frame.y.max() + band)
    rows = [np.zeros((0, 4))]
    for x0, y0, x1, y1 in walls:
        if (max(x0, x1) < near_box[0] or min(x0, x1) > near_box[1] or max(y0, y1) < near_box[2]
                or min(y0, y1) > near_box[3]):
            continue  # not near the route's centre line at all
        n = max(int(np.ceil(np.hypot(x1 - x0, y1 - y0) / WALL_PIECE)), 1)
        u = np.linspace(0.0, 1.0, n + 1)[:, None]
        pts = np.array([x0, y0]) + u * np.array([x1 - x0, y1 - y0])  # (n + 1, 2) SUMO
        sr = frame.to_frame_points(pts)
        back = np.stack(frame.to_world(sr[:, 0], sr[:, 1])[:2], axis=1)
        ok = (np.abs(sr[:, 1]) <= band) & (np.hypot(*(back - pts).T) <= ROUND_TRIP)
        piece = ok[:-1] & ok[1:]  # (n,) both ends of piece i near the route
        i = 0
        while i < n:
            if not piece[i]:
                i += 1
                continue
            j = i
            while j + 1 < n and piece[j + 1]:
                j += 1
            rows.append(_joined(sr[i:j + 2]))  # the run of pieces i..j
            i = j + 1
    return np.concatenate(rows)


def _joined(points: np.ndarray) -> np.ndarray:
    """A polyline (n, 2) as walls (m, 4), consecutive segments whose joint lies within
    ``STRAIGHT`` of the straight line between their outer ends merged."""
    kept = [points[0]]
    for i in range(1, points.shape[0] - 1):
        a, b, c = kept[-1], points[i], points[i + 1]
        ab, ac = b - a, c - a
        length = float(np.hypot(*ac))
        if length <= 0.0 or abs(ab[0] * ac[1] - ab[1] * ac[0]) / length > STRAIGHT:
            kept.append(b)
    kept.append(points[-1])
    pts = np.array(kept)
    return np.hstack([pts[:-1], pts[1:]])


__all__ = ["BUILDING", "building_walls", "is_building", "road_walls"]
