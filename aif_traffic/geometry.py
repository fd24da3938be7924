"""Boxes, segments and line of sight in the road frame.

One module shared by the driver's generative model (its counterfactual view) and the worlds'
sensors (the true view), so the two cannot drift apart.  Everything is vectorised: any leading
shape of points broadcasts against any number of boxes.

A box is a row ``(x, y, length, width, heading)``: centre [m], extent along its own axis [m],
extent across it [m], heading [rad] counter-clockwise from the road's x axis.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Iterable

import numpy as np

_PARALLEL_EPS = 1e-12


@dataclass(frozen=True)
class Box:
    """An oriented rectangle in the road frame (an occluder, a parked vehicle)."""

    x: float  # centre [m]
    y: float  # centre [m]
    length: float  # along the box's heading [m]
    width: float  # across the box's heading [m]
    heading: float = 0.0  # [rad], counter-clockwise

    def as_row(self) -> np.ndarray:
        return np.array([self.x, self.y, self.length, self.width, self.heading], dtype=float)


def boxes_array(boxes: Iterable[Box] | np.ndarray) -> np.ndarray:
    """Stack boxes into an array of shape (B, 5); an array passes through unchanged."""
    if isinstance(boxes, np.ndarray):
        return boxes.reshape(-1, 5).astype(float)
    rows = [b.as_row() for b in boxes]
    return np.array(rows, dtype=float).reshape(-1, 5)


def to_box_frame(points: np.ndarray, boxes: np.ndarray) -> np.ndarray:
    """Express points in each box's own frame.

    points: (..., 2) [m]; boxes: (B, 5).  Returns (..., B, 2): coordinates along and across
    each box, relative to its centre.
    """
    p = np.asarray(points, dtype=float)[..., None, :]  # (..., 1, 2)
    d = p - boxes[:, :2]  # (..., B, 2)
    c, s = np.cos(boxes[:, 4]), np.sin(boxes[:, 4])
    along = d[..., 0] * c + d[..., 1] * s
    across = -d[..., 0] * s + d[..., 1] * c
    return np.stack([along, across], axis=-1)


def points_in_boxes(points: np.ndarray, boxes: np.ndarray) -> np.ndarray:
    """Whether each point lies inside (or on the edge of) each box: (..., 2) -> (..., B)."""
    local = to_box_frame(points, boxes)
    half = boxes[:, 2:4] / 2.0
    return np.all(np.abs(local) <= half, axis=-1)


def segments_cross_boxes(start: np.ndarray, end: np.ndarray, boxes: np.ndarray) -> np.ndarray:
    """Whether the segment start→end passes through the interior of each box.

    start, end: broadcastable (..., 2) [m]; boxes: (B, 5).  Returns (..., B) bool.
    Liang–Barsky clipping in each box's frame: a segment that only grazes an edge or a corner
    (zero-length overlap) does not cross.
    """
    a = to_box_frame(start, boxes)
    b = to_box_frame(end, boxes)
    a, b = np.broadcast_arrays(a, b)
    d = b - a
    half = boxes[:, 2:4] / 2.0
    t_enter = np.zeros(a.shape[:-1])
    t_exit = np.ones(a.shape[:-1])
    inside_slabs = np.ones(a.shape[:-1], dtype=bool)
    for axis in range(2):
        da = d[..., axis]
        pa = a[..., axis]
        h = half[:, axis]
        parallel = np.abs(da) < _PARALLEL_EPS
        inside_slabs &= ~parallel | (np.abs(pa) < h)
        safe = np.where(parallel, 1.0, da)
        t1 = (-h - pa) / safe
        t2 = (h - pa) / safe
        lo = np.where(parallel, -np.inf, np.minimum(t1, t2))
        hi = np.where(parallel, np.inf, np.maximum(t1, t2))
        t_enter = np.maximum(t_enter, lo)
        t_exit = np.minimum(t_exit, hi)
    return inside_slabs & (t_enter < t_exit)


def line_of_sight(eye: np.ndarray, target: np.ndarray, boxes: np.ndarray) -> np.ndarray:
    """Whether ``target`` is visible from ``eye``: no box lies across the segment between them.

    eye, target: broadcastable (..., 2) [m]; boxes: (B, 5).  Returns (...) bool.
    """
    if boxes.shape[0] == 0:
        return np.ones(np.broadcast_shapes(np.shape(eye), np.shape(target))[:-1], dtype=bool)
    return ~np.any(segments_cross_boxes(eye, target, boxes), axis=-1)


def box_corners(boxes: np.ndarray) -> np.ndarray:
    """Corners of each box, counter-clockwise: (B, 5) -> (B, 4, 2) [m]."""
    hl, hw = boxes[:, 2] / 2.0, boxes[:, 3] / 2.0
    local = np.stack(
        [np.stack([-hl, -hw], -1), np.stack([hl, -hw], -1), np.stack([hl, hw], -1), np.stack([-hl, hw], -1)],
        axis=1,
    )
    c, s = np.cos(boxes[:, 4])[:, None], np.sin(boxes[:, 4])[:, None]
    x = boxes[:, None, 0] + local[..., 0] * c - local[..., 1] * s
    y = boxes[:, None, 1] + local[..., 0] * s + local[..., 1] * c
    return np.stack([x, y], axis=-1)


def pedestrian_cleared(site_y: np.ndarray, ped_y: np.ndarray, lane_half_width: float, margin: float) -> np.ndarray:
    """Whether a pedestrian that set off from a kerb at ``site_y`` has crossed the ego's lane.

    A pedestrian from the right kerb (site_y < 0) has cleared once it is beyond the left lane
    edge by ``margin`` and vice versa.  Shared by the true world's conflict test and the
    driver's model of it.  Broadcasts; returns bool.
    """
    side = np.where(np.asarray(site_y) < 0.0, 1.0, -1.0)
    return side * np.asarray(ped_y) > lane_half_width + margin


def footprints_overlap_boxes(x: np.ndarray, y: np.ndarray, length: float, width: float, boxes: np.ndarray) -> np.ndarray:
    """Whether road-aligned footprints (length x width centred at (x, y)) overlap oriented boxes.

    Separating-axis test on the road's two axes and each box's two axes.  x, y: broadcastable
    arrays [m]; boxes: (B, 5).  Returns (..., B) bool; touching edges do not overlap.
    """
    x = np.asarray(x, dtype=float)[..., None]
    y = np.asarray(y, dtype=float)[..., None]
    corners = box_corners(boxes)  # (B, 4, 2)
    hl, hw = length / 2.0, width / 2.0
    sep = (x + hl <= corners[..., 0].min(-1)) | (x - hl >= corners[..., 0].max(-1))
    sep |= (y + hw <= corners[..., 1].min(-1)) | (y - hw >= corners[..., 1].max(-1))
    c, s = np.abs(np.cos(boxes[:, 4])), np.abs(np.sin(boxes[:, 4]))
    for (ux, uy), half_box, half_foot in (
        ((np.cos(boxes[:, 4]), np.sin(boxes[:, 4])), boxes[:, 2] / 2.0, hl * c + hw * s),
        ((-np.sin(boxes[:, 4]), np.cos(boxes[:, 4])), boxes[:, 3] / 2.0, hl * s + hw * c),
    ):
        gap = np.abs((x - boxes[:, 0]) * ux + (y - boxes[:, 1]) * uy)
        sep |= gap >= half_box + half_foot
    return ~sep
