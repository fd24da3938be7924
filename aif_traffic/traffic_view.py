"""The traffic view of ``aif-traffic animate``: the road, the other road users and what the driver
sees of them, following the ego.

Reads what a traffic run writes beside its trajectory CSV: the lanes' centre lines (the sidecar's
``road``: ``[{"centre": [[x, y], ...], "width": w}, ...]`` in the road frame [m]) and
``<stem>.road_users.csv`` (one row per step and road user in sensor range, ``seen`` 1 when it was
in the driver's observation that step).  A seen road user is drawn filled, one in range but hidden
from the driver as a dashed outline.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
from matplotlib.lines import Line2D
from matplotlib.patches import Patch, Polygon

from aif_traffic import geometry, io
from aif_traffic.scenario import EGO_LENGTH, EGO_WIDTH, ScenarioError


ROAD_GREY, EDGE_GREY = "0.86", "0.45"
SEEN_COLOUR, OBJECT_COLOUR, EGO_COLOUR = "tab:blue", "0.3", "tab:green"
FONT = 11.0  # [pt]


STOPPED = 0.1  # [m/s] a vehicle this slow is an occluder of the SUMO occlusion world's sensor


@dataclass(frozen=True)
class StepUsers:
    """The road users in sensor range at one step: ``boxes`` (U, 5) [x, y, length, width,
    heading] in [m] and [rad], ``seen`` (U,) bool, ``kinds`` (U,) str (car, bus, pedestrian,
    object, ...), ``speeds`` (U,) [m/s]."""

    boxes: np.ndarray
    seen: np.ndarray
    kinds: np.ndarray
    speeds: np.ndarray

    @property
    def is_object(self) -> np.ndarray:
        return self.kinds == "object"


NO_USERS = StepUsers(np.zeros((0, 5)), np.zeros(0, dtype=bool), np.zeros(0, dtype=str), np.zeros(0))


@dataclass(frozen=True)
class Layers:
    """What a run recorded for drawing: ``lanes`` [(centre (N, 2) [m], width [m])] and the road
    users by step (``users[step]``, :class:`StepUsers`)."""

    lanes: list[tuple[np.ndarray, float]]
    users: dict[int, StepUsers]


def load_layers(csv_path: str | Path, sidecar: dict) -> Layers:
    """The lanes from ``sidecar["road"]`` and the road users from the run's road-users CSV (a
    one-line :class:`ScenarioError` naming the file when either is missing or malformed)."""
    from aif_traffic.runner import ROAD_USER_COLUMNS, road_users_path

    side = str(Path(csv_path).with_suffix(".json"))
    lanes = _lanes(sidecar.get("road"), side)
    path = road_users_path(csv_path)
    if not path.is_file():
        raise ScenarioError(str(path), "", "the traffic run's road-users CSV next to its trajectory CSV")
    _, rows = io.read_csv(path, ROAD_USER_COLUMNS, text_columns=("kind",), min_rows=0)
    return Layers(lanes, _users_by_step(rows))


def _lanes(road, side: str) -> list[tuple[np.ndarray, float]]:
    """The sidecar's ``road`` as [(centre (N, 2), width)], checked."""
    if not isinstance(road, list):
        raise ScenarioError(side, "road", "the lanes of a traffic run (a list of centre lines)")
    lanes = []
    for k, lane in enumerate(road):
        try:
            centre = np.asarray(lane["centre"], dtype=float)
            width = float(lane["width"])
        except (TypeError, KeyError, ValueError):
            raise ScenarioError(side, f"road[{k}]", "a lane {centre: [[x, y], ...], width: m}") from None
        if centre.ndim != 2 or centre.shape[0] < 2 or centre.shape[1] != 2 or not np.isfinite(centre).all():
            raise ScenarioError(side, f"road[{k}].centre", "at least two finite [x, y] points")
        lanes.append((centre, width))
    return lanes


def _users_by_step(rows: list[dict]) -> dict[int, StepUsers]:
    """Road-users CSV rows grouped by step."""
    grouped: dict[int, list[dict]] = {}
    for r in rows:
        grouped.setdefault(int(r["step"]), []).append(r)
    out = {}
    for step, rs in grouped.items():
        boxes = np.array([[r["x"], r["y"], r["length"], r["width"], r["heading"]] for r in rs], dtype=float)
        speeds = np.hypot([r["vx"] for r in rs], [r["vy"] for r in rs])
        out[step] = StepUsers(boxes, np.array([r["seen"] > 0.5 for r in rs]), np.array([r["kind"] for r in rs]), speeds)
    return out


def clip_lane(centre: np.ndarray, lo: float, hi: float, spacing: float = 2.0) -> np.ndarray:
    """The part of a centre line (N, 2) [m] between x = ``lo`` and ``hi`` (one point spare at each
    end), resampled every ``spacing`` m along it: (M, 2), M = 0 when it misses that span (a
    10 km lane is otherwise drawn, dashes and all, at every frame)."""
    along = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(centre, axis=0), axis=1))])
    s = np.linspace(0.0, along[-1], max(2, int(np.ceil(along[-1] / spacing)) + 1))
    points = np.stack([np.interp(s, along, centre[:, 0]), np.interp(s, along, centre[:, 1])], axis=1)
    inside = (points[:, 0] >= lo) & (points[:, 0] <= hi)
    if not inside.any():
        return np.zeros((0, 2))
    k = np.flatnonzero(inside)
    return points[max(k[0] - 1, 0): k[-1] + 2]


def lane_outline(centre: np.ndarray, width: float) -> np.ndarray:
    """The polygon of a lane from its centre line (N, 2) and width [m]: (2N, 2), the left edge
    then the right edge backwards (normals from the polyline's tangents)."""
    tangent = np.gradient(centre, axis=0)
    tangent /= np.maximum(np.linalg.norm(tangent, axis=1, keepdims=True), 1e-12)
    left = np.arctan2(tangent[:, 1], tangent[:, 0]) + np.pi / 2.0  # the tangent turned a quarter to the left
    normal = np.stack([np.cos(left), np.sin(left)], axis=1) * (width / 2.0)
    return np.concatenate([centre + normal, (centre - normal)[::-1]])


def legend_handles(objects: bool = False) -> list:
    """The legend of the traffic view: the ego, a seen road user, a hidden one in range (and a
    static object, such as the obstacle closing merge-v0's ramp, when ``objects``)."""
    handles = [Patch(facecolor=EGO_COLOUR, edgecolor="black", label="ego (active-inference driver)"),
               Patch(facecolor=SEEN_COLOUR, edgecolor="black", label="road user the driver sees"),
               Patch(facecolor="none", edgecolor=SEEN_COLOUR, linestyle="--", lw=1.5,
                     label="in sensor range, hidden from the driver"),
               Line2D([], [], color=EGO_COLOUR, lw=2, label="ego trail")]
    if objects:
        handles.insert(3, Patch(facecolor=OBJECT_COLOUR, edgecolor="black", label="static object (seen)"))
    return handles


def draw_lanes(ax, lanes: list[tuple[np.ndarray, float]]) -> None:
    """Each lane (centre (N, 2), width [m]) as a grey band with its edges and a dashed centre line."""
    for centre, width in lanes:
        outline = lane_outline(centre, width)
        ax.add_patch(Polygon(outline, closed=True, facecolor=ROAD_GREY, edgecolor="none", zorder=0))
        half = centre.shape[0]
        for edge in (outline[:half], outline[half:]):
            ax.plot(edge[:, 0], edge[:, 1], color=EDGE_GREY, lw=0.8, zorder=1)
        ax.plot(centre[:, 0], centre[:, 1], color="white", lw=0.8, ls=(0, (4, 6)), zorder=1)


def user_patch(corners: np.ndarray, seen: bool, colour) -> Polygon:
    """A road user's body (corners (4, 2) [m]): filled when the driver sees it, a dashed outline
    when it is in sensor range but hidden from the driver."""
    if seen:
        return Polygon(corners, closed=True, facecolor=colour, edgecolor="black", lw=0.8, zorder=5)
    return Polygon(corners, closed=True, facecolor="none", edgecolor=colour, lw=1.5, ls="--", alpha=0.8, zorder=5)


FOLLOW_HEIGHT = 0.6  # height over width of the view on a route that turns


class TrafficScene:
    """The road axes of the traffic view; :meth:`draw` puts frame ``i`` (row ``i`` of the run) on it.

    ``d``: the trajectory's columns; ``window``: x extent drawn around the ego [m] (behind, ahead).
    The lanes are cut to the stretch of road the run's window passes over, and the lateral extent
    (:attr:`y_limits`) is theirs, so :attr:`aspect` gives the figure its height; on a route that
    turns (the ego's y spans more than 15 m) the view follows the ego in y too."""

    def __init__(self, d: dict, layers: Layers, window: tuple[float, float]):
        self.d, self.layers, self.window = d, layers, window
        lo, hi = np.nanmin(d["x"]) + window[0] - 5.0, np.nanmax(d["x"]) + window[1] + 5.0
        self.lanes = [(c, w) for c, w in ((clip_lane(c, lo, hi), w) for c, w in layers.lanes) if c.shape[0] >= 2]
        ys = [d["y"]] + [np.concatenate([c[:, 1] - w / 2.0, c[:, 1] + w / 2.0]) for c, w in self.lanes]
        ys = np.concatenate(ys)
        self.y_limits = (float(np.nanmin(ys)) - 1.0, float(np.nanmax(ys)) + 1.0)
        # a route that turns (a roundabout, a junction): the view follows the ego across as well,
        # a window FOLLOW_HEIGHT times as high as it is wide, centred on the ego
        self.follow_y = bool(np.nanmax(d["y"]) - np.nanmin(d["y"]) > 15.0)
        if self.follow_y:
            lo_x, hi_x = np.nanmin(d["x"]) + window[0] - 5.0, np.nanmax(d["x"]) + window[1] + 5.0
            half = FOLLOW_HEIGHT * (window[1] - window[0]) / 2.0
            lo_y, hi_y = np.nanmin(d["y"]) - half - 5.0, np.nanmax(d["y"]) + half + 5.0
            self.lanes = [(c, w) for c, w in layers.lanes
                          if c.shape[0] >= 2 and np.any((c[:, 0] > lo_x) & (c[:, 0] < hi_x) & (c[:, 1] > lo_y) & (c[:, 1] < hi_y))]
            self.y_limits = (-half, half)
        self.ax = None
        self._patches: list = []

    @property
    def aspect(self) -> float:
        """Height over width of the drawn road (equal scales on both axes)."""
        return (self.y_limits[1] - self.y_limits[0]) / (self.window[1] - self.window[0])

    def _window(self, xi: float, yi: float) -> None:
        """The drawn extent around the ego at (xi, yi) [m]."""
        self.ax.set_xlim(xi + self.window[0], xi + self.window[1])
        if self.follow_y:
            self.ax.set_ylim(yi + self.y_limits[0], yi + self.y_limits[1])

    def attach(self, ax, legend_ax) -> None:
        """Draw the road on ``ax`` and the legend on ``legend_ax`` (an axes with no frame)."""
        self.ax = ax
        self._draw_road()
        ax.set_ylim(*self.y_limits)
        ax.set_aspect("equal")
        ax.set_xlabel("x [m] along the road", fontsize=FONT)
        ax.set_ylabel("y [m] (+ left)", fontsize=FONT)
        ax.tick_params(labelsize=FONT)
        legend_ax.axis("off")
        objects = any(u.is_object.any() for u in self.layers.users.values())
        legend_ax.legend(handles=legend_handles(objects), loc="center", ncol=5, fontsize=FONT, frameon=False)
        self.trail, = ax.plot([], [], color=EGO_COLOUR, lw=2, zorder=4)
        self.ego = Polygon(np.zeros((4, 2)), closed=True, facecolor=EGO_COLOUR, edgecolor="black", zorder=6)
        ax.add_patch(self.ego)
        self.title = ax.set_title("", fontsize=FONT + 1, loc="left")

    def _draw_road(self) -> None:
        draw_lanes(self.ax, self.lanes)

    def draw(self, i: int) -> list:
        """Frame ``i``: the view around the ego at row ``i``, its trail and the road users then."""
        d = self.d
        xi, yi = d["x"][i], d["y"][i]
        self._window(xi, yi)
        heading = d["heading"][i] if np.isfinite(d["heading"][i]) else 0.0  # its direction of travel
        self.ego.set_xy(geometry.box_corners(np.array([[xi, yi, EGO_LENGTH, EGO_WIDTH, heading]]))[0])
        self.trail.set_data(d["x"][: i + 1], d["y"][: i + 1])
        for p in self._patches:
            p.remove()
        users = self.layers.users.get(int(d["step"][i]), NO_USERS)
        seen = users.seen
        corners = geometry.box_corners(users.boxes) if len(users.boxes) else np.zeros((0, 4, 2))
        self._patches = [self.ax.add_patch(user_patch(c, s, OBJECT_COLOUR if o else SEEN_COLOUR))
                         for c, s, o in zip(corners, seen, users.is_object)]
        gap = d.get("lead_gap", np.full(len(d["t"]), np.nan))[i]
        gap_text = "none ahead" if not np.isfinite(gap) else f"{gap:.1f} m"
        self.title.set_text(f"t = {d['t'][i]:.1f} s    speed {d['speed'][i]:.1f} m/s    lead gap {gap_text}    "
                            f"sees {int(np.sum(seen))} of {len(seen)} road users in sensor range")
        return [self.ego, self.trail, self.title, *self._patches]
