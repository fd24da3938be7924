"""What the driver sees of the approaches to its route (:class:`route.Approach`: the lanes that
cross or merge into it, traced upstream), for both backends' traffic worlds: per approach point,
whether the line from the driver's eye to it is clear of the other road users' bodies (and of the
buildings' walls where the world has them: SUMO's building polygons) and within the sensor's range.  Where a hidden car could then be is the driver's inference
(:mod:`aif_traffic.models.hidden_traffic`)."""

from __future__ import annotations

import numpy as np

from aif_traffic import geometry
from aif_traffic.route import Approach


def approach_visibility(eye: np.ndarray, approaches: tuple[Approach, ...], boxes: np.ndarray,
                        sensor_range: float, walls: np.ndarray | None = None,
                        only: np.ndarray | None = None) -> tuple[np.ndarray, ...]:
    """Per approach (n,) bool: its points in sight from ``eye`` (2,) [m], road frame -- within
    ``sensor_range`` [m] and the segment to them crossing none of ``boxes`` (B, 5), the bodies of
    the other road users and objects, nor any of ``walls`` (W, 4) [x0, y0, x1, y1] [m].  With
    ``only`` (A,) bool, the approaches not in it are not looked at (all out of sight).  All the
    points are tested at once."""
    if not approaches:
        return ()
    points = np.concatenate([a.points for a in approaches])  # (N, 2)
    sizes = [a.points.shape[0] for a in approaches]
    visible = np.hypot(points[:, 0] - eye[0], points[:, 1] - eye[1]) <= sensor_range
    if only is not None:
        visible &= np.repeat(np.asarray(only, dtype=bool), sizes)
    if boxes.shape[0] and visible.any():
        visible[visible] = geometry.line_of_sight(eye, points[visible], boxes)
    if walls is not None and walls.shape[0] and visible.any():
        visible[visible] = ~geometry.segments_cross_walls(eye, points[visible], walls)
    return tuple(np.split(visible, np.cumsum(sizes)[:-1]))
