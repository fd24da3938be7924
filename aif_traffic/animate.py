"""``aif-traffic animate``: a run as a top-down animation with the driver's belief beside it.

Reads a trajectory CSV and its JSON sidecar (for the scenario's layout).  Scenario 1: the road,
the occluders, the pedestrian sites coloured by the belief that a pedestrian is there, the ego with
its trail and its lines of sight to the sites (solid: clear, dashed: blocked).  Scenario 2: the
lane, the ego and its trail, and the belief band of the lateral position (mean ± std) against the
true position.  Traffic (``view = "traffic"``): the road's lanes (the sidecar's ``road``), the
other road users in sensor range at their true pose from ``<stem>.road_users.csv`` (filled: seen
by the driver that step; dashed outline: in range but hidden from it), the ego and its trail, the
view following the ego.  A side panel plots speed, lateral position, belief (or gaze) and the selected
policy's pragmatic/epistemic/EFE values over time with a moving cursor.  GIF through matplotlib's
Pillow writer; MP4 through ffmpeg where it is installed.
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
from matplotlib.patches import Rectangle  # noqa: E402

from aif_traffic import geometry, io  # noqa: E402
from aif_traffic.io import read_sidecar  # noqa: E402
from aif_traffic.kinds import kind_of  # noqa: E402
from aif_traffic.plots import draw_layout  # noqa: E402
from aif_traffic.scenario import EGO_LENGTH, EGO_WIDTH, ScenarioError, scenario_from_dict  # noqa: E402


LANE_WINDOW = (-15.0, 35.0)  # x extent around the ego of the Scenario 1 and 2 views [m]
TRAFFIC_WINDOW = (-25.0, 60.0)  # of the traffic view [m]: 25 m behind, 60 m ahead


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
                window: tuple[float, float] | None = None,
                progress: Callable[[int, int], None] | None = None) -> Path:
    """Write the animation of one run; returns the file.  ``window``: x extent around the ego [m]
    (default :data:`LANE_WINDOW`, or :data:`TRAFFIC_WINDOW` for the traffic view); ``progress(done,
    frames)`` is called before the first frame and after each one."""
    out = Path(out)
    if not (isinstance(fps, int) and 1 <= fps <= 60):
        raise ScenarioError("--fps", "", "frames per second, an integer in [1, 60]", fps)
    scenario, d = load_run(csv_path)
    if out.suffix.lower() == ".mp4" and shutil.which("ffmpeg") is None:
        raise ScenarioError(str(out), "", "a .gif (MP4 needs ffmpeg, which is not installed here)")
    if out.suffix.lower() not in (".gif", ".mp4"):
        raise ScenarioError(str(out), "", "an output ending in .gif or .mp4")
    if kind_of(scenario.model).view == "traffic":
        fig, frame, dpi = _traffic_figure(csv_path, scenario, d, window or TRAFFIC_WINDOW)
    else:
        fig, frame, dpi = _lane_figure(scenario, d, window or LANE_WINDOW)
    return _save(fig, frame, len(d["t"]), out, fps, dpi, progress)


def _side_panels(fig, cells, kind, d: dict, band: bool, font: float = 7.0, titles: bool = False) -> list:
    """Speed, lateral position (with the belief band when ``band``), the kind's belief panel and
    the selected policy's values over time in the four grid ``cells``; returns the time cursors.
    ``font``: label size [pt] (ticks and legends 1 pt smaller); ``titles``: each panel's name as
    its title rather than its y label (panels side by side)."""
    t = d["t"]
    panels = [fig.add_subplot(c) for c in cells]
    lateral = "r" if "r" in d else "y"  # the traffic kind: the lateral offset in the route's lane frame (its belief's)
    names = ["speed", lateral, kind.belief_panel[0], "efe"]
    labels = ["speed [m/s]", "lateral offset r [m]" if lateral == "r" else "y [m]", kind.belief_panel[1], "policy value"]
    for ax, name, label in zip(panels, names, labels):
        if name == "efe":
            ax.plot(t, d["pragmatic"], color="tab:blue", lw=1, label="pragmatic")
            ax.plot(t, d["epistemic"], color="tab:orange", lw=1, label="epistemic")
            ax.plot(t, d["efe"], color="black", lw=1, label="EFE")
            ax.legend(fontsize=font - 1, loc="upper right")
        elif name == lateral and band:
            ax.fill_between(t, d["y_mean"] - d["y_std"], d["y_mean"] + d["y_std"], color="tab:green", alpha=0.3,
                            label="belief ± std")
            ax.plot(t, d[lateral], color="black", lw=1, label="true")
            ax.legend(fontsize=font - 1, loc="upper right")
        else:
            ax.plot(t, d[name], color="black", lw=1, drawstyle="steps-post" if name == "gaze" else "default")
        if titles:
            ax.set_title(label, fontsize=font)
            ax.set_xlabel("time [s]", fontsize=font)
        else:
            ax.set_ylabel(label, fontsize=font)
        ax.tick_params(labelsize=font - 1)
    panels[-1].set_xlabel("time [s]", fontsize=font)
    return [ax.axvline(t[0], color="red", lw=1) for ax in panels]


def _traffic_figure(csv_path, scenario, d: dict, window: tuple[float, float]):
    """(figure, frame function, dpi) of the traffic view, 1360 px wide: the road across the top
    (its height from the lanes' lateral extent, equal scales), the legend, the four panels below."""
    from aif_traffic.traffic_view import TrafficScene, load_layers

    scene = TrafficScene(d, load_layers(csv_path, read_sidecar(csv_path)), window)
    width, left, right = 17.0, 0.06, 0.985  # [in], fractions of the width
    heights = [(right - left) * width * scene.aspect, 0.45, 2.1]  # road, legend, panels [in]
    top, bottom, gap = 0.5, 0.55, 0.7  # [in]: the title, the time label, between the rows
    total = sum(heights) + top + bottom + 2 * gap
    fig = plt.figure(figsize=(width, total))
    grid = fig.add_gridspec(3, 4, height_ratios=heights, hspace=gap / (sum(heights) / 3), wspace=0.3,
                            left=left, right=right, top=1 - top / total, bottom=bottom / total)
    scene.attach(fig.add_subplot(grid[0, :]), fig.add_subplot(grid[1, :]))
    cursors = _side_panels(fig, [grid[2, i] for i in range(4)], kind_of(scenario.model), d, band=True, font=11.0,
                           titles=True)

    def frame(i: int):
        for c in cursors:
            c.set_xdata([d["t"][i], d["t"][i]])
        return scene.draw(i) + cursors

    return fig, frame, 80


def _lane_figure(scenario, d: dict, window: tuple[float, float]):
    """(figure, frame function, dpi) of Scenario 1 (sites, lines of sight) and Scenario 2 (the
    lateral belief band)."""
    kind = kind_of(scenario.model)
    # occluders, sites and lines of sight (Scenario 1, and a traffic run on its street); else the lateral belief band
    occlusion = kind.view == "sites" or bool(scenario.world.pedestrian_sites)
    t, x, y = d["t"], d["x"], d["y"]
    half = scenario.world.lane_width / 2.0

    fig = plt.figure(figsize=(11, 4.6))
    grid = fig.add_gridspec(4, 2, width_ratios=[1.6, 1.0], hspace=0.55, wspace=0.25)
    road = fig.add_subplot(grid[:, 0])
    cursors = _side_panels(fig, [grid[i, 1] for i in range(4)], kind, d, band=not occlusion)

    draw_layout(road, scenario)
    road.set_ylim(-half - 4.5, half + 4.5)
    road.set_aspect("equal")
    road.set_xlabel("x [m]")
    road.set_ylabel("y [m] (+ left)")
    site_dots = [road.plot([], [], "o", ms=9, zorder=5)[0] for _ in scenario.world.pedestrian_sites]
    sight = [road.plot([], [], lw=1)[0] for _ in scenario.world.pedestrian_sites]
    trail, = road.plot([], [], color="tab:green", lw=1)
    band = road.fill_between([0.0], [0.0], [0.0], alpha=0.0)  # the lateral belief band (Scenario 2)
    ego = Rectangle((0, 0), EGO_LENGTH, EGO_WIDTH, facecolor="tab:green", edgecolor="black", zorder=6)
    road.add_patch(ego)
    title = road.set_title("")

    def frame(i: int):
        nonlocal band
        xi, yi = x[i], y[i]
        road.set_xlim(xi + window[0], xi + window[1])
        ego.set_xy((xi - EGO_LENGTH / 2.0, yi - EGO_WIDTH / 2.0))
        trail.set_data(x[: i + 1], y[: i + 1])
        if occlusion:
            for k, ((target, visible), dot, line) in enumerate(zip(_sight_lines(scenario, xi, yi), site_dots, sight)):
                p = d[f"p_pedestrian_{k}"][i] if f"p_pedestrian_{k}" in d else d["p_pedestrian"][i]
                dot.set_data([target[0]], [target[1]])
                dot.set_color(plt.cm.coolwarm(float(p)))
                line.set_data([xi, target[0]], [yi, target[1]])
                line.set_linestyle("-" if visible else "--")
                line.set_color("tab:green" if visible else "tab:red")
            title.set_text(f"t = {t[i]:.1f} s   P(pedestrian) = {d['p_pedestrian'][i]:.2f}")
        else:
            band.remove()
            lo, hi = d["y_mean"][: i + 1] - d["y_std"][: i + 1], d["y_mean"][: i + 1] + d["y_std"][: i + 1]
            band = road.fill_between(x[: i + 1], lo, hi, color="tab:green", alpha=0.3)
            ego.set_facecolor("tab:green" if d["gaze"][i] > 0.5 else "tab:orange")
            title.set_text(f"t = {t[i]:.1f} s   gaze {'on road' if d['gaze'][i] > 0.5 else 'OFF ROAD'}   "
                           f"σ(y) = {d['y_std'][i]:.3f} m")
        for c in cursors:
            c.set_xdata([t[i], t[i]])
        return [ego, trail, title, *site_dots, *sight, *cursors]

    return fig, frame, 70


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
