"""A route's lane frame: the ego's position as (s, r) along the centre line of the lanes it drives.

s is the arc length along the route's centre line [m] and r the lateral offset from it [m],
positive to the left (the road frame's convention).  A world builds the frame from its road's
lane geometry (highway-env's lanes, sumolib's lane shapes) and the driver's model maps its planned
(s, r) paths back to the road frame to meet the other road users there.  Beyond either end the
centre line continues straight along its end tangent, so every s has a pose.

The identity frame (``RouteFrame.straight()``) is the road frame itself: s = x and r = y.

Pure numpy; knows no simulator.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

MIN_SPACING = 0.05  # [m] consecutive centre-line points closer than this are merged
CROSSING_ANGLE = np.radians(15.0)  # lanes whose headings differ more than this cross or merge (not alongside)
APPROACH = 80.0  # [m] of each crossing lane traced upstream from the route (a car at 20 m/s covers it in 4 s)
APPROACH_SAMPLE = 2.0  # [m] between an approach's points
CURVATURE_WINDOW = 2.5  # [m] each side: a polyline's curvature is its mean turning rate over 5 m


@dataclass(frozen=True)
class FramePose:
    """The ego in a route's lane frame: s along [m], vs [m/s], as_ [m/s^2]; r lateral (+ left) [m],
    vr [m/s], ar [m/s^2]."""

    s: float
    vs: float
    as_: float
    r: float
    vr: float
    ar: float


@dataclass(frozen=True)
class RouteFrame:
    """A centre line sampled at K points in the road frame.

    s (K,) arc length [m] from the first point, increasing; x, y (K,) [m]; heading (K,) the
    unwrapped direction of travel [rad]; curvature (K,) [1/m], positive for a left turn.
    ``identity`` marks the straight frame whose s, r are the road frame's x, y.
    """

    s: np.ndarray
    x: np.ndarray
    y: np.ndarray
    heading: np.ndarray
    curvature: np.ndarray
    identity: bool = False

    @classmethod
    def straight(cls) -> "RouteFrame":
        """The road frame itself (s = x, r = y): the frame of straight roads along x."""
        z = np.array([0.0, 1.0])
        return cls(s=z, x=z.copy(), y=np.zeros(2), heading=np.zeros(2), curvature=np.zeros(2), identity=True)

    @classmethod
    def from_points(cls, points: np.ndarray) -> "RouteFrame":
        """The frame of a centre line given as (K, 2) road-frame points in driving order (at least
        two distinct ones).  Headings are the segments' directions (at a point: the mean of its two
        segments), curvature the change of heading per metre."""
        pts = np.asarray(points, dtype=float)
        keep = np.concatenate([[True], np.linalg.norm(np.diff(pts, axis=0), axis=1) >= MIN_SPACING])
        pts = pts[keep]
        if pts.shape[0] < 2:
            raise ValueError("a route frame needs at least two distinct centre-line points")
        seg = np.diff(pts, axis=0)
        length = np.linalg.norm(seg, axis=1)
        s = np.concatenate([[0.0], np.cumsum(length)])
        seg_heading = np.unwrap(np.arctan2(seg[:, 1], seg[:, 0]))
        heading = np.concatenate([[seg_heading[0]], 0.5 * (seg_heading[:-1] + seg_heading[1:]), [seg_heading[-1]]])
        curvature = np.gradient(heading, s) if s.size > 2 else np.zeros(2)
        return cls(s=s, x=pts[:, 0], y=pts[:, 1], heading=heading, curvature=curvature)

    @property
    def length(self) -> float:
        """[m] of the sampled centre line."""
        return float(self.s[-1])

    def pose(self, s: np.ndarray):
        """Centre-line point and heading at arc lengths s (any shape): x, y, heading, each like s;
        beyond the ends along the end tangents."""
        s = np.asarray(s, dtype=float)
        if self.identity:
            return s, np.zeros_like(s), np.zeros_like(s)
        lo, hi = self.s[0], self.s[-1]
        sc = np.clip(s, lo, hi)
        x, y, h = np.interp(sc, self.s, self.x), np.interp(sc, self.s, self.y), np.interp(sc, self.s, self.heading)
        over = s - sc  # (< 0 before the start, > 0 past the end)
        return x + over * np.cos(h), y + over * np.sin(h), h

    def to_world(self, s: np.ndarray, r: np.ndarray):
        """Road-frame x, y and the frame's heading at (s, r): arrays of one broadcast shape."""
        s, r = np.broadcast_arrays(np.asarray(s, dtype=float), np.asarray(r, dtype=float))
        if self.identity:
            return s.copy(), r.copy(), np.zeros_like(s)
        x, y, h = self.pose(s)
        return x - r * np.sin(h), y + r * np.cos(h), h

    def curvature_at(self, s: np.ndarray) -> np.ndarray:
        """[1/m] of the centre line at s (0 beyond the ends and in the identity frame)."""
        s = np.asarray(s, dtype=float)
        if self.identity:
            return np.zeros_like(s)
        return np.interp(s, self.s, self.curvature, left=0.0, right=0.0)

    def to_frame(self, x: float, y: float) -> tuple[float, float]:
        """(s, r) of a road-frame point: its projection on the nearest segment of the centre line
        (on the end tangents beyond the ends)."""
        if self.identity:
            return float(x), float(y)
        p = np.array([x, y], dtype=float)
        a = np.stack([self.x[:-1], self.y[:-1]], axis=1)
        d = np.stack([np.diff(self.x), np.diff(self.y)], axis=1)
        seg_len = np.linalg.norm(d, axis=1)
        t = np.einsum("ij,ij->i", p - a, d) / seg_len**2
        first, last = 0, d.shape[0] - 1
        t_clip = np.clip(t, 0.0, 1.0)
        t_clip[first] = min(t[first], 1.0)  # the first segment extends backwards, the last forwards
        t_clip[last] = max(t[last], 0.0) if last != first else t[last]
        foot = a + t_clip[:, None] * d
        k = int(np.argmin(np.linalg.norm(p - foot, axis=1)))
        r = (d[k, 0] * (p[1] - a[k, 1]) - d[k, 1] * (p[0] - a[k, 0])) / seg_len[k]
        return float(self.s[k] + t_clip[k] * seg_len[k]), float(r)

    def to_frame_points(self, points: np.ndarray, chunk: int = 256) -> np.ndarray:
        """:meth:`to_frame` of many road-frame points at once: (N, 2) [m] -> (N, 2) (s, r) [m],
        the same operations per point (``chunk`` points at a time bounds the (chunk, K) arrays)."""
        pts = np.asarray(points, dtype=float).reshape(-1, 2)
        if self.identity:
            return pts.copy()
        a = np.stack([self.x[:-1], self.y[:-1]], axis=1)
        d = np.stack([np.diff(self.x), np.diff(self.y)], axis=1)
        seg_len = np.linalg.norm(d, axis=1)
        first, last = 0, d.shape[0] - 1
        out = np.empty_like(pts)
        for i in range(0, pts.shape[0], chunk):
            p = pts[i:i + chunk, None, :]  # (n, 1, 2)
            t = np.einsum("nij,ij->ni", p - a, d) / seg_len**2  # (n, K-1)
            t_clip = np.clip(t, 0.0, 1.0)
            t_clip[:, first] = np.minimum(t[:, first], 1.0)
            t_clip[:, last] = np.maximum(t[:, last], 0.0) if last != first else t[:, last]
            foot = a + t_clip[..., None] * d
            k = np.argmin(np.linalg.norm(p - foot, axis=2), axis=1)
            rows = np.arange(k.shape[0])
            q = p[:, 0, :]
            r = (d[k, 0] * (q[:, 1] - a[k, 1]) - d[k, 1] * (q[:, 0] - a[k, 0])) / seg_len[k]
            out[i:i + chunk, 0] = self.s[k] + t_clip[rows, k] * seg_len[k]
            out[i:i + chunk, 1] = r
        return out


@dataclass(frozen=True)
class Approach:
    """A lane of another road that crosses or merges into the route (a junction's other arm, a
    roundabout's ring), traced upstream from where it first meets the route's centre line:
    ``points`` (n, 2) [m] in the road frame from that meeting point (row 0) upstream, ``distance``
    (n,) [m] along the lane from it, ``heading`` (n,) [rad] the direction of travel there (towards
    the route), ``curvature`` (n,) [1/m] (+ left), and the lane's speed limit [m/s] (NaN where the
    road gives none).  Where a car the driver cannot see could come from."""

    points: np.ndarray
    distance: np.ndarray
    heading: np.ndarray
    curvature: np.ndarray
    speed_limit: float

    @classmethod
    def upstream(cls, path: np.ndarray, speed_limit: float, length: float = APPROACH,
                 sample: float = APPROACH_SAMPLE) -> "Approach":
        """The approach along a lane's centre line given as a polyline ``path`` (K, 2) [m] in the
        road frame, in driving order and ending where it meets the route: points every ``sample``
        m from that end upstream, ``length`` m (or to the polyline's start); headings of the
        direction of travel, curvature the mean turning rate over ``CURVATURE_WINDOW`` m each side
        (:func:`smoothed_curvature`: a polyline's kinks are not curvature)."""
        pts = densify(path)
        keep = np.concatenate([[True], np.linalg.norm(np.diff(pts, axis=0), axis=1) >= MIN_SPACING])
        pts = pts[keep]
        if pts.shape[0] < 2:
            raise ValueError("an approach needs at least two distinct points")
        seg = np.diff(pts, axis=0)  # in driving order
        along = np.concatenate([[0.0], np.cumsum(np.linalg.norm(seg, axis=1))])  # [m] from the polyline's start
        travel = np.unwrap(np.arctan2(seg[:, 1], seg[:, 0]))
        heading = np.concatenate([[travel[0]], 0.5 * (travel[:-1] + travel[1:]), [travel[-1]]])
        curvature = smoothed_curvature(along, heading)
        d = np.arange(0.0, min(length, along[-1]) + 1e-9, sample)
        at = along[-1] - d  # where, from the start, each point lies
        points = np.stack([np.interp(at, along, pts[:, 0]), np.interp(at, along, pts[:, 1])], axis=1)
        return cls(points=points, distance=d, heading=np.interp(at, along, heading),
                   curvature=np.interp(at, along, curvature), speed_limit=float(speed_limit))


def densify(shape, spacing: float = 1.0) -> np.ndarray:
    """A polyline (K, 2) [m] with points added so that none are more than ``spacing`` apart
    (its vertices kept)."""
    pts = np.asarray(shape, dtype=float)
    out = [pts[:1]]
    for a, b in zip(pts[:-1], pts[1:]):
        n = max(int(np.ceil(np.linalg.norm(b - a) / spacing)), 1)
        out.append(a + (b - a) * (np.arange(1, n + 1) / n)[:, None])
    return np.concatenate(out)


def smoothed_curvature(s: np.ndarray, heading: np.ndarray, window: float = CURVATURE_WINDOW) -> np.ndarray:
    """The mean turning rate [1/m] over ``window`` m each side of each s (the window cut at the
    ends): heading change over distance, so a turn's total is kept and its kinks are not."""
    lo, hi = np.clip(s - window, s[0], s[-1]), np.clip(s + window, s[0], s[-1])
    span = np.maximum(hi - lo, 1e-9)
    return (np.interp(hi, s, heading) - np.interp(lo, s, heading)) / span
