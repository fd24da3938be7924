"""What the driver sees of the approaches to its route (:class:`route.Approach`: the lanes that
cross or merge into it, traced upstream), for both backends' traffic worlds: per approach point,
whether the line from the driver's eye to it is clear of the other road users' bodies and within
the sensor's range.  Where a hidden car could then be is the driver's inference
(:mod:`aif_traffic.models.hidden_traffic`)."""

from __future__ import annotations

import numpy as np

from aif_traffic import geometry
from aif_traffic.route import Approach


def approach_visibility(eye: np.ndarray, approaches: tuple[Approach, ...], boxes: np.ndarray,
                        sensor_range: float) -> tuple[np.ndarray, ...]:
    """Per approach (n,) bool: its points in sight from ``eye`` (2,) [m], road frame -- within
    ``sensor_range`` [m] and the segment to them crossing none of ``boxes`` (B, 5), the bodies of
    the other road users and objects."""
    out = []
    for a in approaches:
        visible = np.hypot(a.points[:, 0] - eye[0], a.points[:, 1] - eye[1]) <= sensor_range
        if boxes.shape[0] and visible.any():
            visible[visible] = geometry.line_of_sight(eye, a.points[visible], boxes)
        out.append(visible)
    return tuple(out)
