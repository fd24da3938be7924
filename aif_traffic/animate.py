"""``aif-traffic animate``: a run as a top-down animation with the driver's belief below it.

Reads a trajectory CSV and its JSON sidecar (for the scenario's layout).  Every view is
:data:`WIDTH` × :data:`DPI` = 1360 px wide with its text at :data:`~aif_traffic.traffic_view.FONT`
pt: the road across the top, a legend under it, four panels below (speed, lateral position,
belief or gaze, and the selected policy's pragmatic/epistemic/EFE values over time with a moving
cursor), the run's name as the figure's title.

Scenario 1: the road, the occluders, the pedestrian sites coloured by the belief that a pedestrian
is there (a colour bar), the ego with its trail and its lines of sight to the sites (solid green:
clear, dashed red: blocked); the view reaches ahead of the ego far enough to hold the next site (and
so the occluder in front of it) at every frame (:func:`sites_window`).  A run that recorded
SUMO's road users (the SUMO occlusion world: ``<stem>.road_users.csv`` and the sidecar's ``road``)
also shows the net's lanes and every road user in sensor range at its true pose: filled when the
driver sees it that step, a dashed outline when hidden; stopped vehicles -- the occluders of that
world's sensor, a bus at its stop -- grey, pedestrians purple, buses and trucks labelled.
Scenario 2: the lane, the ego (green: gaze on the road, orange: off) and its trail, and the belief
band of the lateral position (mean ± std).  Traffic (``view = "traffic"``,
:mod:`aif_traffic.traffic_view`): the road's lanes, the road users (filled: seen; dashed: hidden),
the view following the ego.

``start``/``end`` [s] cut the run to the rows with start <= t <= end; ``progress(done, total)``,
when given, is called after each frame written (the CLI draws its progress bar from it).  GIF
through matplotlib's Pillow writer; MP4 through ffmpeg where it is installed.
"""

from __future__ import annotations

import shutil
from pathlib import Path
from typing import Callable

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib import animation  # noqa: E402
from matplotlib.cm import ScalarMappable  # noqa: E402
from matplotlib.colors import Normalize  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402
from matplotlib.patches import Patch, Rectangle  # noqa: E402

from aif_traffic import geometry, io  # noqa: E402
from aif_traffic.io import read_sidecar  # noqa: E402
from aif_traffic.kinds import kind_of  # noqa: E402
from aif_traffic.plots import draw_layout  # noqa: E402
from aif_traffic.runner import road_users_path  # noqa: E402
from aif_traffic.scenario import EGO_LENGTH, EGO_WIDTH, ScenarioError, scenario_from_dict  # noqa: E402
from aif_traffic.traffic_view import (EGO_COLOUR, FONT, NO_USERS, SEEN_COLOUR, STOPPED, clip_lane,  # noqa: E402
                                      draw_lanes, load_layers, user_patch)


LANE_WINDOW = (-15.0, 35.0)  # x extent around the ego of the Scenario 1 and 2 views [m] (at least)
TRAFFIC_WINDOW = (-25.0, 60.0)  # of the traffic view [m]: 25 m behind, 60 m ahead
SITE_MARGIN = 8.0  # [m] the Scenario 1 view reaches this far past the next site
MAX_AHEAD = 120.0  # [m] and at most this far ahead of the ego
WIDTH, DPI = 17.0, 80  # [in], [dots per inch]: frames 1360 px wide
OCCLUDER_GREY, PEDESTRIAN_COLOUR = "0.35", "tab:purple"
SITE_CMAP = "coolwarm"  # the sites' colour: P(pedestrian) from 0 (blue) to 1 (red)


def load_run(csv_path: str | Path):
    """(scenario, columns dict of arrays) of a run written by ``aif-traffic run``/``batch``
    (text columns such as ``collided_with`` left out)."""
    from aif_traffic.runner import BASE_COLUMNS

    sidecar = read_sidecar(csv_path)
    scenario = scenario_from_dict(sidecar["scenario"], str(Path(csv_path).with_suffix(".json")))
    required = list(BASE_COLUMNS) + ([] if kind_of(scenario.model).view == "sites" else ["y_mean"])
    text = ("collided_with",)
    columns, rows = io.read_csv(csv_path, required, text_columns=text)
    data = {c: np.array([r[c] for r in rows], dtype=float) for c in columns if c not in text}
    return scenario, data


def _sight_lines(scenario, x: float, y: float):
    """[(site, visible)] from the ego at (x, y)."""
    boxes = geometry.boxes_array([o.box() for o in scenario.world.occluders])
    out = []
    for s in scenario.world.pedestrian_sites:
        target = np.array([s.x, s.y])
        out.append((target, bool(geometry.line_of_sight(np.array([x, y]), target, boxes))))
    return out


def animate_run(csv_path: str | Path, out: str | Path, fps: int = 5,
                window: tuple[float, float] | None = None, start: float | None = None,
                end: float | None = None, progress: Callable[[int, int], None] | None = None) -> Path:
    """Write the animation of one run; returns the file.  ``window``, ``start``, ``end``: as
    :func:`build_animation`'s; ``progress(done, frames)`` is called before the first frame and after
    each one written."""
    out = Path(out)
    if not (isinstance(fps, int) and 1 <= fps <= 60):
        raise ScenarioError("--fps", "", "frames per second, an integer in [1, 60]", fps)
    if out.suffix.lower() == ".mp4" and shutil.which("ffmpeg") is None:
        raise ScenarioError(str(out), "", "a .gif (MP4 needs ffmpeg, which is not installed here)")
    if out.suffix.lower() not in (".gif", ".mp4"):
        raise ScenarioError(str(out), "", "an output ending in .gif or .mp4")
    fig, frame, frames = build_animation(csv_path, window, start, end)
    return _save(fig, frame, frames, out, fps, DPI, progress)


def build_animation(csv_path: str | Path, window: tuple[float, float] | None = None, start: float | None = None,
                    end: float | None = None):
    """(figure, frame function, number of frames) of one run: ``frame(i)`` draws frame ``i``
    (row ``i`` of the rows kept) and returns the artists it changed.  ``window``: x extent around
    the ego [m] (default :func:`sites_window` for Scenario 1, :data:`LANE_WINDOW` for Scenario 2,
    :data:`TRAFFIC_WINDOW` for the traffic view); ``start``, ``end``: the part of the run drawn
    [s] (:func:`cut_rows`)."""
    scenario, d = load_run(csv_path)
    d = cut_rows(d, start, end)
    sidecar = read_sidecar(csv_path)
    if kind_of(scenario.model).view == "traffic":
        fig, frame = _traffic_figure(csv_path, sidecar, scenario, d, window or TRAFFIC_WINDOW)
    else:
        layers = load_layers(csv_path, sidecar) if road_users_path(csv_path).is_file() else None
        fig, frame = _lane_figure(scenario, d, window, layers)
    fig.suptitle(f"{scenario.name} ({sidecar.get('backend', '?')}, seed {sidecar.get('seed', '?')})",
                 fontsize=FONT + 2, x=0.06, ha="left")
    return fig, frame, len(d["t"])


def cut_rows(d: dict, start: float | None, end: float | None) -> dict:
    """The rows of the run's columns ``d`` with ``start`` <= t <= ``end`` [s] (None: the run's
    first or last row).  A start at or past the end, or a time outside the run, is a one-line
    :class:`ScenarioError` naming ``--start`` or ``--end``."""
    t = d["t"]
    first, last = float(t[0]), float(t[-1])
    span = f"the run's times ({first:g} to {last:g} s)"
    for name, value in (("--start", start), ("--end", end)):
        if value is not None and not (np.isfinite(value) and first - 1e-9 <= value <= last + 1e-9):
            raise ScenarioError(name, "", f"a time within {span}", value)
    lo = first if start is None else float(start)
    hi = last if end is None else float(end)
    if lo >= hi:
        raise ScenarioError("--start", "", f"a time before --end ({hi:g} s)", lo)
    keep = (t >= lo - 1e-9) & (t <= hi + 1e-9)
    if keep.sum() < 1:
        raise ScenarioError("--start", "", f"a span holding at least one row of {span}", f"{lo:g} to {hi:g} s")
    return {c: v[keep] for c, v in d.items()}


def sites_window(scenario, x: np.ndarray, base: tuple[float, float] = LANE_WINDOW) -> tuple[float, float]:
    """The x extent around the ego [m] of the Scenario 1 view: ``base``, reaching ahead far enough
    that at every ego position ``x`` (F,) [m] the next site ahead (and the occluders up to it) lie
    :data:`SITE_MARGIN` inside the view, at most :data:`MAX_AHEAD` ahead."""
    sites = np.array([s.x for s in scenario.world.pedestrian_sites], dtype=float)
    ahead = base[1]
    for xi in np.asarray(x, dtype=float)[np.isfinite(x)]:
        upcoming = sites[sites >= xi]
        if upcoming.size:
            nxt = float(upcoming.min())
            far = [o.x + o.length / 2.0 for o in scenario.world.occluders if xi < o.x - o.length / 2.0 < nxt]
            ahead = max(ahead, max([nxt] + far) + SITE_MARGIN - xi)
    return base[0], min(ahead, MAX_AHEAD)


def _grid(aspect: float, legend_height: float = 0.5):
    """(figure, grid) of a view :data:`WIDTH` wide: the road (its height from ``aspect``, height
    over width, equal scales), a legend row, four panels side by side; grid rows 0, 1, 2."""
    left, right = 0.06, 0.985  # fractions of the width
    heights = [(right - left) * WIDTH * aspect, legend_height, 2.1]  # road, legend, panels [in]
    top, bottom, gap = 0.75, 0.55, 0.75  # [in]: the titles, the time label, between the rows
    total = sum(heights) + top + bottom + 2 * gap
    fig = plt.figure(figsize=(WIDTH, total))
    grid = fig.add_gridspec(3, 4, height_ratios=heights, hspace=gap / (sum(heights) / 3), wspace=0.3,
                            left=left, right=right, top=1 - top / total, bottom=bottom / total)
    return fig, grid


def _side_panels(fig, cells, kind, d: dict, band: bool, font: float = FONT) -> list:
    """Speed, lateral position (with the belief band when ``band``), the kind's belief panel and
    the selected policy's values over time in the four grid ``cells``, side by side, each named in
    its title; returns the time cursors.  ``font``: text size [pt]."""
    t = d["t"]
    panels = [fig.add_subplot(c) for c in cells]
    lateral = "r" if "r" in d else "y"  # the traffic kind: the lateral offset in the route's lane frame (its belief's)
    names = ["speed", lateral, kind.belief_panel[0], "efe"]
    labels = ["speed [m/s]", "lateral offset r [m]" if lateral == "r" else "y [m] (+ left)", kind.belief_panel[1],
              "policy value"]
    for ax, name, label in zip(panels, names, labels):
        if name == "efe":
            ax.plot(t, d["pragmatic"], color="tab:blue", lw=1, label="pragmatic")
            ax.plot(t, d["epistemic"], color="tab:orange", lw=1, label="epistemic")
            ax.plot(t, d["efe"], color="black", lw=1, label="EFE")
            ax.legend(fontsize=font - 1, loc="best")
        elif name == lateral and band:
            ax.fill_between(t, d["y_mean"] - d["y_std"], d["y_mean"] + d["y_std"], color="tab:green", alpha=0.3,
                            label="belief ± std")
            ax.plot(t, d[lateral], color="black", lw=1, label="true")
            ax.legend(fontsize=font - 1, loc="best")
        else:
            ax.plot(t, d[name], color="black", lw=1, drawstyle="steps-post" if name == "gaze" else "default")
        ax.set_title(label, fontsize=font)
        ax.set_xlabel("time [s]", fontsize=font)
        ax.tick_params(labelsize=font)
    return [ax.axvline(t[0], color="red", lw=1) for ax in panels]


def _traffic_figure(csv_path, sidecar: dict, scenario, d: dict, window: tuple[float, float]):
    """(figure, frame function) of the traffic view: the road across the top (its height from the
    lanes' lateral extent, equal scales), the legend, the four panels below."""
    from aif_traffic.traffic_view import TrafficScene

    scene = TrafficScene(d, load_layers(csv_path, sidecar), window)
    fig, grid = _grid(scene.aspect, 0.45)
    scene.attach(fig.add_subplot(grid[0, :]), fig.add_subplot(grid[1, :]))
    cursors = _side_panels(fig, [grid[2, i] for i in range(4)], kind_of(scenario.model), d, band=True)

    def frame(i: int):
        for c in cursors:
            c.set_xdata([d["t"][i], d["t"][i]])
        return scene.draw(i) + cursors

    return fig, frame


def _lane_extent(scenario, d: dict, window: tuple[float, float], layers) -> tuple[float, float]:
    """The y extent [m] of the Scenario 1/2 road view: the lane and 4.5 m either side, widened to
    the recorded lanes that run along the ego's stretch of road (at most 15 m either side)."""
    half = scenario.world.lane_width / 2.0
    ys = [-half - 4.5, half + 4.5, float(np.nanmin(d["y"])) - 2.0, float(np.nanmax(d["y"])) + 2.0]
    ys += [s.y + np.sign(s.y) * 2.0 for s in scenario.world.pedestrian_sites]
    if layers is not None:
        lo, hi = np.nanmin(d["x"]) + window[0], np.nanmax(d["x"]) + window[1]
        for centre, width in layers.lanes:
            part = clip_lane(centre, lo, hi)
            run = part[-1] - part[0] if part.shape[0] >= 2 else np.zeros(2)  # (dx, dy) end to end
            if part.shape[0] >= 2 and abs(run[0]) > abs(run[1]):  # along x
                ys += [float(part[:, 1].min()) - width / 2.0 - 1.0, float(part[:, 1].max()) + width / 2.0 + 1.0]
    return max(min(ys), -15.0), min(max(ys), 15.0)


def _lane_legend(ax, cbar_cell, fig, occlusion: bool, layers) -> None:
    """The Scenario 1/2 view's legend (and, for Scenario 1, the sites' colour bar in ``cbar_cell``)."""
    ax.axis("off")
    if occlusion:
        handles = [Patch(facecolor=EGO_COLOUR, edgecolor="black", label="ego (AIF driver)"),
                   Line2D([], [], color=EGO_COLOUR, lw=1.5, label="ego trail"),
                   Line2D([], [], color="tab:green", lw=1.5, label="sight line to site: clear"),
                   Line2D([], [], color="tab:red", lw=1.5, ls="--", label="sight line: blocked"),
                   Line2D([], [], marker="o", ls="none", color=plt.get_cmap(SITE_CMAP)(0.2), mec="black", ms=10,
                          label="pedestrian site (colour: belief)")]
        if layers is None:
            handles.insert(2, Patch(facecolor=OCCLUDER_GREY, edgecolor="black", label="occluder"))
        else:
            handles += [Patch(facecolor=OCCLUDER_GREY, edgecolor="black", label="stopped vehicle (occluder)"),
                        Patch(facecolor=SEEN_COLOUR, edgecolor="black", label="road user, seen"),
                        Patch(facecolor="none", edgecolor=SEEN_COLOUR, ls="--", lw=1.5,
                              label="in range, hidden from the driver"),
                        Patch(facecolor=PEDESTRIAN_COLOUR, edgecolor="black", label="pedestrian")]
        cax = fig.add_subplot(cbar_cell.subgridspec(2, 1, height_ratios=[1.0, 1.6])[0])  # its label below it
        colours = ScalarMappable(Normalize(0.0, 1.0), plt.get_cmap(SITE_CMAP))
        bar = fig.colorbar(colours, cax=cax, orientation="horizontal")
        bar.set_label("site colour: P(pedestrian at the site)", fontsize=FONT)
        bar.ax.tick_params(labelsize=FONT)
    else:
        handles = [Patch(facecolor="tab:green", edgecolor="black", label="ego, gaze on the road"),
                   Patch(facecolor="tab:orange", edgecolor="black", label="ego, gaze off the road"),
                   Patch(facecolor="tab:green", alpha=0.3, label="belief of y: mean ± std"),
                   Line2D([], [], color="tab:green", lw=1.5, label="ego trail"),
                   Line2D([], [], color="black", lw=1, label="lane edge")]
    ax.legend(handles=handles, loc="center", ncol=5, fontsize=FONT, frameon=False)


def _lane_figure(scenario, d: dict, window: tuple[float, float] | None, layers):
    """(figure, frame function) of Scenario 1 (sites, lines of sight, and the recorded road users
    when ``layers``) and Scenario 2 (the lateral belief band)."""
    kind = kind_of(scenario.model)
    # occluders, sites and lines of sight (Scenario 1, and a traffic run on its street); else the lateral belief band
    occlusion = kind.view == "sites" or bool(scenario.world.pedestrian_sites)
    t, x, y = d["t"], d["x"], d["y"]
    if window is None:
        window = sites_window(scenario, x) if occlusion else LANE_WINDOW
    y_lo, y_hi = _lane_extent(scenario, d, window, layers)
    legend_rows = 0.9 if occlusion else 0.5  # two rows of entries, or the colour bar and its label
    fig, grid = _grid((y_hi - y_lo) / (window[1] - window[0]), legend_rows)
    road = fig.add_subplot(grid[0, :])
    _lane_legend(fig.add_subplot(grid[1, :3] if occlusion else grid[1, :]), grid[1, 3], fig, occlusion, layers)
    cursors = _side_panels(fig, [grid[2, i] for i in range(4)], kind, d, band=not occlusion)

    _draw_road(road, scenario, layers, (np.nanmin(x) + window[0] - 5.0, np.nanmax(x) + window[1] + 5.0), (y_lo, y_hi))
    site_dots = [road.plot([], [], "o", ms=11, mec="black", zorder=7)[0] for _ in scenario.world.pedestrian_sites]
    sight = [road.plot([], [], lw=1.5, zorder=6)[0] for _ in scenario.world.pedestrian_sites]
    trail, = road.plot([], [], color="tab:green", lw=1.5, zorder=4)
    band = road.fill_between([0.0], [0.0], [0.0], alpha=0.0)  # the lateral belief band (Scenario 2)
    ego = Rectangle((0, 0), EGO_LENGTH, EGO_WIDTH, facecolor="tab:green", edgecolor="black", zorder=8)
    road.add_patch(ego)
    title = road.set_title("", fontsize=FONT + 1, loc="left")
    users = _UserLayer(road, layers)

    def frame(i: int):
        nonlocal band
        xi, yi = x[i], y[i]
        road.set_xlim(xi + window[0], xi + window[1])
        ego.set_xy((xi - EGO_LENGTH / 2.0, yi - EGO_WIDTH / 2.0))
        trail.set_data(x[: i + 1], y[: i + 1])
        drawn = users.draw(int(d["step"][i]))
        if occlusion:
            for k, ((target, visible), dot, line) in enumerate(zip(_sight_lines(scenario, xi, yi), site_dots, sight)):
                p = d[f"p_pedestrian_{k}"][i] if f"p_pedestrian_{k}" in d else d["p_pedestrian"][i]
                dot.set_data([target[0]], [target[1]])
                dot.set_color(plt.get_cmap(SITE_CMAP)(float(p)))
                dot.set_markeredgecolor("black")
                line.set_data([xi, target[0]], [yi, target[1]])
                line.set_linestyle("-" if visible else "--")
                line.set_color("tab:green" if visible else "tab:red")
            text = f"t = {t[i]:.1f} s    speed {d['speed'][i]:.1f} m/s    P(pedestrian) = {d['p_pedestrian'][i]:.2f}"
            title.set_text(text + (f"    sees {users.seen} of {users.total} road users in sensor range"
                                   if layers is not None else ""))
        else:
            band.remove()
            lo, hi = d["y_mean"][: i + 1] - d["y_std"][: i + 1], d["y_mean"][: i + 1] + d["y_std"][: i + 1]
            band = road.fill_between(x[: i + 1], lo, hi, color="tab:green", alpha=0.3)
            ego.set_facecolor("tab:green" if d["gaze"][i] > 0.5 else "tab:orange")
            title.set_text(f"t = {t[i]:.1f} s    gaze {'on road' if d['gaze'][i] > 0.5 else 'OFF ROAD'}    "
                           f"σ(y) = {d['y_std'][i]:.3f} m")
        for c in cursors:
            c.set_xdata([t[i], t[i]])
        return [ego, trail, title, *site_dots, *sight, *cursors, *drawn]

    return fig, frame


def _draw_road(road, scenario, layers, x_span: tuple[float, float], y_span: tuple[float, float]) -> None:
    """The static road of the Scenario 1/2 view on ``road``: the scenario's lane edges, occluders
    and sites, or with recorded ``layers`` the lanes over ``x_span`` [m] (the occluders are then the
    recorded stopped vehicles, drawn at each frame); the extent ``y_span`` [m], equal scales."""
    if layers is None:
        draw_layout(road, scenario)
    else:
        lo, hi = x_span
        draw_lanes(road, [(c, w) for c, w in ((clip_lane(c, lo, hi), w) for c, w in layers.lanes) if c.shape[0] >= 2])
    road.set_ylim(*y_span)
    road.set_aspect("equal")
    road.set_xlabel("x [m] along the road", fontsize=FONT)
    road.set_ylabel("y [m] (+ left)", fontsize=FONT)
    road.tick_params(labelsize=FONT)


class _UserLayer:
    """The recorded road users on the Scenario 1 view, redrawn at each step: moving vehicles
    blue, stopped ones (speed <= STOPPED: occluders) grey, pedestrians purple; filled when seen,
    dashed when hidden; buses and trucks labelled.  Draws nothing without ``layers``."""

    def __init__(self, ax, layers):
        self.ax, self.layers = ax, layers
        self.artists: list = []
        self.seen = self.total = 0

    @staticmethod
    def colour(kind: str, speed: float):
        if kind == "pedestrian":
            return PEDESTRIAN_COLOUR
        return OCCLUDER_GREY if speed <= STOPPED else SEEN_COLOUR

    def draw(self, step: int) -> list:
        for a in self.artists:
            a.remove()
        self.artists = []
        if self.layers is None:
            return []
        users = self.layers.users.get(step, NO_USERS)
        corners = geometry.box_corners(users.boxes) if len(users.boxes) else np.zeros((0, 4, 2))
        for c, box, seen, kind, speed in zip(corners, users.boxes, users.seen, users.kinds, users.speeds):
            self.artists.append(self.ax.add_patch(user_patch(c, bool(seen), self.colour(str(kind), float(speed)))))
            if kind in ("bus", "truck"):
                self.artists.append(self.ax.text(box[0], box[1], str(kind), ha="center", va="center", fontsize=FONT,
                                                 color="white" if seen else "black", zorder=6, clip_on=True))
        self.seen, self.total = int(np.sum(users.seen)), len(users.seen)
        return self.artists


def _save(fig, frame, frames: int, out: Path, fps: int, dpi: int,
          progress: Callable[[int, int], None] | None = None) -> Path:
    """Render ``frames`` frames of ``frame(i)`` to ``out`` (GIF or MP4) at ``dpi``, atomically
    (each frame drawn once: ``FuncAnimation`` draws every frame twice on a non-interactive canvas);
    ``progress(done, frames)`` before the first frame and after each."""
    out.parent.mkdir(parents=True, exist_ok=True)
    tmp = out.with_name(f".{out.stem}.part{out.suffix}")
    writer = animation.PillowWriter(fps=fps) if out.suffix.lower() == ".gif" else animation.FFMpegWriter(fps=fps)
    try:
        with writer.saving(fig, str(tmp), dpi):
            if progress:
                progress(0, frames)
            for i in range(frames):
                frame(i)
                writer.grab_frame()
                if progress:
                    progress(i + 1, frames)
    finally:
        plt.close(fig)
    tmp.replace(out)  # atomic: a reader sees the old animation or the whole new one
    return out


def save_frames_gif(frames: list[np.ndarray], out: str | Path, fps: int = 5) -> Path:
    """highway-env's own rgb_array frames as a GIF (Pillow)."""
    from PIL import Image

    out = Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    images = [Image.fromarray(f) for f in frames]
    tmp = out.with_name(f".{out.stem}.part.gif")
    images[0].save(tmp, save_all=True, append_images=images[1:], duration=int(1000 / fps), loop=0)
    tmp.replace(out)
    return out
