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
MIN_BODY_SIZE = 0.5  # [m], the smallest side of a road user's body (a pedestrian's) in contact checks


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


def segments_cross_walls(start: np.ndarray, end: np.ndarray, walls: np.ndarray) -> np.ndarray:
    """Whether the segment start→end crosses any wall (a polygon's edge, e.g. a building's).

    start, end: broadcastable (..., 2) [m]; walls: (W, 4) rows [x0, y0, x1, y1] [m].  Returns
    (...) bool.  A crossing strictly inside the segment and within the wall (its ends included)
    counts; a segment parallel to a wall or touching it only at its own ends does not.
    """
    start, end = np.broadcast_arrays(np.asarray(start, dtype=float), np.asarray(end, dtype=float))
    if walls.shape[0] == 0:
        return np.zeros(start.shape[:-1], dtype=bool)
    d = (end - start)[..., None, :]  # (..., 1, 2)
    w0, e = walls[:, :2], walls[:, 2:] - walls[:, :2]  # (W, 2)
    rel = w0 - start[..., None, :]  # (..., W, 2)
    denom = d[..., 0] * e[:, 1] - d[..., 1] * e[:, 0]  # (..., W)
    ok = np.abs(denom) > _PARALLEL_EPS
    safe = np.where(ok, denom, 1.0)
    t = (rel[..., 0] * e[:, 1] - rel[..., 1] * e[:, 0]) / safe  # along the segment
    u = (rel[..., 0] * d[..., 1] - rel[..., 1] * d[..., 0]) / safe  # along the wall
    return np.any(ok & (t > 0.0) & (t < 1.0) & (u >= 0.0) & (u <= 1.0), axis=-1)


def polygon_walls(shape: Iterable[tuple[float, float]]) -> np.ndarray:
    """The edges of a closed polygon given by its corners [(x, y), ...] [m] as (W, 4) walls
    [x0, y0, x1, y1] (the last corner joined to the first unless they are the same point)."""
    pts = np.asarray(list(shape), dtype=float).reshape(-1, 2)
    if pts.shape[0] >= 2 and not np.allclose(pts[0], pts[-1]):
        pts = np.vstack([pts, pts[:1]])
    return np.hstack([pts[:-1], pts[1:]]) if pts.shape[0] >= 2 else np.zeros((0, 4))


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


def lane_crossed(walk_direction: np.ndarray, ped_y: np.ndarray, lane_half_width: float, margin: float) -> np.ndarray:
    """Whether a pedestrian walking across the road towards ``walk_direction`` (+1: towards +y,
    -1: towards -y) is beyond the far edge of the ego's lane (centred at y = 0, half width
    ``lane_half_width`` [m]) by ``margin`` [m].  ``ped_y`` [m] in the frame ``walk_direction``
    is counted in: the rule holds in any frame whose x axis is the lane's centre line, the
    road frame and highway-env's alike.  Broadcasts; returns bool.
    """
    return np.asarray(walk_direction) * np.asarray(ped_y) > lane_half_width + margin


def pedestrian_cleared(site_y: np.ndarray, ped_y: np.ndarray, lane_half_width: float, margin: float) -> np.ndarray:
    """Whether a pedestrian that set off from a kerb at ``site_y`` has crossed the ego's lane.

    Road frame (y to the left).  A pedestrian from the right kerb (site_y < 0) has cleared once
    it is beyond the left lane edge by ``margin`` and vice versa (a site at y = 0 counts as the
    left kerb: its pedestrian walks to the right) — :func:`lane_crossed` with the walk away from
    the kerb.  The true worlds (:func:`lane_crossed` with each pedestrian's own walk) and the
    driver's model of them share this rule.  Broadcasts; returns bool.
    """
    return lane_crossed(np.where(np.asarray(site_y) < 0.0, 1.0, -1.0), ped_y, lane_half_width, margin)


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


def _projection_gaps(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Separating-axis gaps of every pair of boxes: (A, 5), (B, 5) -> (A, B, 4) [m].

    For each of the four candidate axes (a's two, then b's two) the distance between the two
    boxes' projections on it; positive on an axis that separates them, <= 0 where they overlap
    on it.  Two rectangles are disjoint iff some gap is positive.
    """
    ca, cb = box_corners(a), box_corners(b)  # (A, 4, 2), (B, 4, 2)
    axes = np.concatenate([
        np.stack([np.cos(a[:, 4]), np.sin(a[:, 4])], -1)[:, None, None, :].repeat(len(b), 1),
        np.stack([-np.sin(a[:, 4]), np.cos(a[:, 4])], -1)[:, None, None, :].repeat(len(b), 1),
        np.stack([np.cos(b[:, 4]), np.sin(b[:, 4])], -1)[None, :, None, :].repeat(len(a), 0),
        np.stack([-np.sin(b[:, 4]), np.cos(b[:, 4])], -1)[None, :, None, :].repeat(len(a), 0),
    ], axis=2)  # (A, B, 4, 2)
    pa = np.einsum("ikd,ijad->ijak", ca, axes)  # (A, B, 4 axes, 4 corners)
    pb = np.einsum("jkd,ijad->ijak", cb, axes)
    return np.maximum(pb.min(-1) - pa.max(-1), pa.min(-1) - pb.max(-1))


def boxes_touch(a: Iterable[Box] | np.ndarray, b: Iterable[Box] | np.ndarray) -> np.ndarray:
    """Whether each box of ``a`` overlaps or touches each box of ``b`` (contact).

    a: (A, 5), b: (B, 5) oriented boxes (rows as in :func:`boxes_array`).  Returns (A, B) bool.
    Separating-axis test; unlike :func:`footprints_overlap_boxes`, boxes whose edges only touch
    are in contact (their distance is 0).
    """
    a, b = boxes_array(a), boxes_array(b)
    if len(a) == 0 or len(b) == 0:
        return np.zeros((len(a), len(b)), dtype=bool)
    return ~np.any(_projection_gaps(a, b) > 0.0, axis=-1)


def _point_segment_distance(p: np.ndarray, s0: np.ndarray, s1: np.ndarray) -> np.ndarray:
    """Distance from points to segments, broadcast: p, s0, s1 (..., 2) -> (...) [m]."""
    d = s1 - s0
    length2 = np.maximum(np.sum(d * d, -1), 1e-300)
    t = np.clip(np.sum((p - s0) * d, -1) / length2, 0.0, 1.0)
    return np.linalg.norm(p - (s0 + t[..., None] * d), axis=-1)


def box_distance(a: Iterable[Box] | np.ndarray, b: Iterable[Box] | np.ndarray) -> np.ndarray:
    """Shortest distance between each box of ``a`` and each box of ``b`` [m]; 0 when they touch.

    a: (A, 5), b: (B, 5) oriented boxes.  Returns (A, B) float.  For two disjoint convex polygons
    the shortest distance is attained between a corner of one and an edge of the other, so it is
    the minimum over the 4 x 4 corner-edge pairs in both directions.
    """
    a, b = boxes_array(a), boxes_array(b)
    if len(a) == 0 or len(b) == 0:
        return np.zeros((len(a), len(b)))
    ca, cb = box_corners(a), box_corners(b)  # (A, 4, 2), (B, 4, 2)
    ea0, ea1 = ca, np.roll(ca, -1, axis=1)  # edges of a, corner k -> k + 1
    eb0, eb1 = cb, np.roll(cb, -1, axis=1)
    # corners of a (A, 1, 4, 1, 2) against edges of b (1, B, 1, 4, 2), and the reverse
    a_to_b = _point_segment_distance(ca[:, None, :, None], eb0[None, :, None], eb1[None, :, None])
    b_to_a = _point_segment_distance(cb[None, :, :, None], ea0[:, None, None], ea1[:, None, None])
    dist = np.minimum(a_to_b.min(axis=(2, 3)), b_to_a.min(axis=(2, 3)))
    return np.where(boxes_touch(a, b), 0.0, dist)


def body_box(x: float, y: float, length: float, width: float, heading: float = 0.0,
             min_size: float = 0.0) -> np.ndarray:
    """One body as a (1, 5) box row centred at (x, y) [m], each side at least ``min_size`` [m]."""
    return np.array([[x, y, max(length, min_size), max(width, min_size), heading]], dtype=float)


def lane_half_width(x, width: float, sections: Iterable[tuple[float, ...]] = ()):
    """Half the width of a straight lane centred on y = 0 at each position x along it [m].

    x: any shape [m] (the same in the road frame and in highway-env's: only y is mirrored);
    width: the lane's width outside every section [m]; sections: ``(from_x, to_x, width[, taper])``
    rows [m], each setting the width on ``from_x <= x < to_x``: over the first and the last
    ``taper`` metres of the section the width changes linearly between ``width`` outside and the
    section's own (0 or absent: the edges step at the section's ends).  Returns ``width / 2`` as a
    float when there are no sections (so that a lane of one width computes exactly as before),
    else a float array of x's shape.  The worlds' lane edges and the driver's model of them share
    this rule.
    """
    sections = tuple(sections)
    if not sections:
        return width / 2.0
    x = np.asarray(x, dtype=float)
    half = np.full(x.shape, width / 2.0)
    for row in sections:
        start, end, local = row[:3]
        taper = row[3] if len(row) > 3 else 0.0
        inside = (x >= start) & (x < end)
        if taper > 0.0:  # the share of the change reached: 0 at the section's ends, 1 a taper inside them
            reached = np.clip(np.minimum(x - start, end - x) / taper, 0.0, 1.0)
            local = width + (local - width) * reached
        half = np.where(inside, local / 2.0, half)
    return half
