"""The paper's figures from trajectories (headless: matplotlib's Agg backend).

Each ``*_figure`` function returns a matplotlib Figure; :func:`save_figure` writes it as PNG, PDF
or SVG (:data:`FORMATS`) at a dpi (:data:`DEFAULT_DPI`); the constants live in
:mod:`aif_traffic.figure_style`.  Print conventions, checked for every
figure ``aif-traffic reproduce`` makes (tests/test_figures.py): a title on every panel or the
figure, axis labels with units (``[-]`` for a probability or a share), a legend entry for every
plotted series and mark, bands and error bars named in the legend; colour maps perceptually
uniform (viridis: lightness rises monotonically, so it reads in greyscale and with red-green
colour blindness), lines in the Okabe-Ito colour-blind-safe palette told apart by line style too,
and text on coloured cells black or white, whichever contrasts more with the cell.
"""

from __future__ import annotations

import warnings
from pathlib import Path
from typing import Sequence

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.patches import Polygon  # noqa: E402

from aif_traffic import geometry, io  # noqa: E402
from aif_traffic.affordance import AffordanceMap  # noqa: E402
from aif_traffic.figure_style import COLOUR_MAP, DEFAULT_DPI, FORMATS, LINESTYLES, PALETTE  # noqa: E402
from aif_traffic.scenario import Scenario  # noqa: E402
from aif_traffic.stats import mean_ci  # noqa: E402

MAP_Y_STRETCH = 3.0  # Fig. 7 draws y this many times the scale of x (the lane is 3 m wide, the map ~45 m long)


def _col(rows: Sequence[dict], name: str) -> np.ndarray:
    return np.array([np.nan if r.get(name) is None else float(r[name]) for r in rows])


def _style(k: int) -> dict:
    """Colour and line style of the k-th series (after black): distinct in colour and in greyscale."""
    return {"color": PALETTE[1 + k % (len(PALETTE) - 1)], "ls": LINESTYLES[k % len(LINESTYLES)]}


def save_figure(fig, out: str | Path, dpi: int = DEFAULT_DPI) -> Path:
    """Write ``fig`` to ``out`` in the format its suffix names (.png, .pdf or .svg) and close it.

    Reproducible: no creation date in a PDF or an SVG, and the SVG's element ids from a fixed salt.
    """
    out = Path(out)
    fmt = out.suffix.lower().lstrip(".")
    if fmt not in FORMATS:
        raise ValueError(f"{out}: expected a file name ending in .png, .pdf or .svg")
    out.parent.mkdir(parents=True, exist_ok=True)
    metadata = {"pdf": {"CreationDate": None}, "svg": {"Date": None}}.get(fmt)
    with plt.rc_context({"svg.hashsalt": "aif_traffic"}):
        fig.savefig(out, dpi=dpi, bbox_inches="tight", format=fmt, metadata=metadata)
    plt.close(fig)
    return out


def run_label(csv_path: str | Path) -> str:
    """A run's short name for legends and titles: ``<scenario> seed <k>`` from its JSON sidecar,
    else ``<scenario folder> <stem>`` of an ``<out>/<scenario>/<backend>/seed<k>.csv`` path, else the stem."""
    path = Path(csv_path)
    try:
        side = io.read_sidecar(path)
        return f"{side['scenario']['name']} seed {int(side['seed'])}"
    except (OSError, ValueError, KeyError, TypeError):  # no or an unreadable sidecar: the path names the run
        parts = path.with_suffix("").parts
        return f"{parts[-3]} {path.stem}" if len(parts) >= 3 and path.stem.startswith("seed") else path.stem


def _legend_handles(axes) -> dict[str, object]:
    """{label: the first handle drawn with it} over ``axes``, in drawing order."""
    handles: dict[str, object] = {}
    for ax in axes:
        for h, lab in zip(*ax.get_legend_handles_labels()):
            handles.setdefault(lab, h)
    return handles


def _unique_legend(ax_or_fig, axes, **kwargs):
    """One legend entry per label over ``axes`` (repeated marks share one entry)."""
    handles = _legend_handles(axes)
    return ax_or_fig.legend(list(handles.values()), list(handles), **kwargs)


def _seed_matrix(seeds: Sequence[Sequence[dict]], name: str) -> tuple[np.ndarray, np.ndarray]:
    """(t (steps,) [s] of the longest run, values (seeds, steps)): each run interpolated on that
    time grid, NaN after it ended."""
    t = _col(max(seeds, key=len), "t")
    values = np.full((len(seeds), t.size), np.nan)
    for k, rows in enumerate(seeds):
        tk, v = _col(rows, "t"), _col(rows, name)
        inside = (t >= tk[0]) & (t <= tk[-1])
        values[k, inside] = np.interp(t[inside], tk, v)
    return t, values


def _nan_stat(fn, values: np.ndarray) -> np.ndarray:
    with warnings.catch_warnings():  # a step where every run is NaN stays NaN
        warnings.simplefilter("ignore", RuntimeWarning)
        return fn(values, axis=0)


def _band(ax, t: np.ndarray, values: np.ndarray, label: str, step: bool = False, **style) -> None:
    """The mean over seeds (rows of ``values``) as a line and, with several seeds, their min-max as a band."""
    n = values.shape[0]
    draw = {"drawstyle": "steps-post"} if step else {}
    ax.plot(t, _nan_stat(np.nanmean, values), label=f"{label}, mean of {n} seeds" if n > 1 else label, **style, **draw)
    if n > 1:
        ax.fill_between(t, _nan_stat(np.nanmin, values), _nan_stat(np.nanmax, values), color=style.get("color"),
                        alpha=0.2, lw=0, step="post" if step else None, label=f"{label}, min-max of {n} seeds")


OCCLUSION_LABELS = {"speed": "speed [m/s]", "y": "y [m] (+ left)", "ped_observed": "site seen [share]",
                    "p_pedestrian": "belief [-]"}


def occlusion_figure(seeds: Sequence[Sequence[dict]], title: str = "", label: str = "run", lateral: bool | None = None,
                     reference: Sequence[Sequence[dict]] | None = None, reference_label: str = ""):
    """Figs 3-6: speed (and lateral position), observation of the site and belief over time.

    seeds: one run (rows of a trajectory CSV) per seed, drawn as the mean over seeds with their
    min-max band; reference: another sim's runs drawn as their mean, grey dashed (Fig. 6
    compares 1d with 1c).  ``label`` names the runs in the legends.
    """
    ref = list(reference or [])
    if lateral is None:
        lateral = any(np.nanmax(np.abs(_col(rows, "y"))) > 1e-3 for rows in [*seeds, *ref])
    panels = ["speed"] + (["y"] if lateral else []) + ["ped_observed", "p_pedestrian"]
    fig, axes = plt.subplots(len(panels), 1, figsize=(7, 1.9 * len(panels)), sharex=True, squeeze=False)
    n = len(seeds)
    for ax, name in zip(axes[:, 0], panels):
        step = name in ("ped_observed", "p_pedestrian")
        if ref:
            rt, rv = _seed_matrix(ref, name)
            what = f"{reference_label}: P(pedestrian present)" if name == "p_pedestrian" else reference_label
            ax.plot(rt, _nan_stat(np.nanmean, rv), "--", color="0.45", drawstyle="steps-post" if step else "default",
                    label=f"{what}, mean of {len(ref)} seeds" if len(ref) > 1 else what)
        t, v = _seed_matrix(seeds, name)
        if name == "p_pedestrian":
            _band(ax, t, v, f"{label}: P(pedestrian present)", step=True, color=PALETTE[1], ls="-")
            _band(ax, t, 1.0 - v, f"{label}: P(pedestrian absent)", step=True, color=PALETTE[2], ls="-.")
            ax.set_ylim(-0.05, 1.05)
        elif name == "ped_observed":
            ax.step(t, _nan_stat(np.nanmean, v), where="post", color=PALETTE[0],
                    label=f"{label}: share of its {n} seeds that see the site" if n > 1
                    else f"{label}: site seen (1) or not (0)")
            ax.set_ylim(-0.1, 1.1)
        else:
            _band(ax, t, v, label, color=PALETTE[0], ls="-")
        ax.set_ylabel(OCCLUSION_LABELS[name] if n > 1 or name != "ped_observed" else "site seen [0 / 1]")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7, loc="best")
    axes[-1, 0].set_xlabel("time [s]")
    fig.suptitle(title or label)
    fig.tight_layout()
    return fig


def runs_figure(runs: Sequence[tuple[str, Sequence[dict]]], title: str = ""):
    """Several runs overlaid (``aif-traffic plot a.csv b.csv``): speed, lateral position, belief
    and the selected policy's EFE over time, one colour and line style per run."""
    panels = [("speed", "speed [m/s]"), ("y", "lateral position [m] (+ left)"), ("p_pedestrian", "P(pedestrian) [-]"),
              ("efe", "EFE of the selected policy [nats]")]
    fig, axes = plt.subplots(len(panels), 1, figsize=(7, 1.9 * len(panels)), sharex=True)
    for k, (label, rows) in enumerate(runs):
        t = _col(rows, "t")
        for ax, (name, _) in zip(axes, panels):
            ax.plot(t, _col(rows, name), label=label, **_style(k))
    for ax, (_, ylabel) in zip(axes, panels):
        ax.set_ylabel(ylabel, fontsize=8)
        ax.grid(alpha=0.3)
    axes[-1].set_xlabel("time [s]")
    fig.suptitle(title or f"{len(runs)} runs")
    fig.tight_layout(rect=(0, 0, 1, 0.955 - 0.022 * ((len(runs) + 2) // 3)))  # room for the legend's rows
    _unique_legend(fig, axes[:1], fontsize=7, loc="upper center", bbox_to_anchor=(0.5, 0.965), ncol=min(len(runs), 3))
    return fig


def draw_layout(ax, scenario: Scenario) -> None:
    """Lane edges, occluders and pedestrian sites of a scenario in the road frame (the edges
    follow ``world.lane_sections``, drawn from 50 m behind the ego's start to where a run at the
    speed limit ends); each kind of mark labelled alike, one entry each in :func:`_unique_legend`."""
    w = scenario.world
    if not w.lane_sections:
        half = w.lane_width / 2.0
        for yy in (-half, half):
            ax.axhline(yy, color="black", lw=1, label="lane edge")
    else:
        cuts = np.array([c for sec in w.lane_sections for c in (sec.from_x, sec.from_x + sec.taper,
                                                                 sec.to_x - sec.taper, sec.to_x)])
        far = scenario.ego.x + 1.5 * w.speed_limit * scenario.duration + 100.0
        xs = np.unique(np.concatenate([np.linspace(scenario.ego.x - 50.0, far, 200), cuts, cuts - 1e-6]))
        half = geometry.lane_half_width(xs, w.lane_width, w.section_rows())
        for edge in (half, -half):  # the lane is centred on y = 0
            ax.plot(xs, edge, color="black", lw=1, label="lane edge")
    boxes = geometry.boxes_array([o.box() for o in scenario.world.occluders])
    for corners in geometry.box_corners(boxes):
        ax.add_patch(Polygon(corners, closed=True, facecolor="0.35", edgecolor="black", zorder=3,
                             label="occluder (parked vehicle)"))
    for s in scenario.world.pedestrian_sites:
        ax.plot(s.x, s.y, marker="o", color=PALETTE[2], mec="black", ls="none", zorder=4, label="pedestrian site")


def affordance_figure(amap: AffordanceMap, scenario: Scenario, width: float = 8.0):
    """Fig. 7: ego positions coloured by the epistemic value of what they would observe, with the
    lane, the occluders and the sites.  y is drawn :data:`MAP_Y_STRETCH` times the scale of x; the
    figure is sized to the map (``width`` [in] wide), the colour bar exactly as tall as it.  The x
    range covers the map's cells and every occluder and site (a coarse grid of one or two
    positions still shows the layout and stays a strip, not a tower)."""
    dx = float(amap.xs[1] - amap.xs[0]) if len(amap.xs) > 1 else 0.5
    corners = geometry.box_corners(geometry.boxes_array([o.box() for o in scenario.world.occluders]))
    sites = scenario.world.pedestrian_sites
    marks = [float(amap.ys.min()), float(amap.ys.max())] + [float(c[1]) for box in corners for c in box] + [
        s.y for s in sites]
    layout_x = [float(c[0]) for box in corners for c in box] + [s.x for s in sites]
    x0 = min([float(amap.xs[0])] + layout_x) - dx / 2.0
    x1 = max([float(amap.xs[-1])] + layout_x) + dx / 2.0
    y0, y1 = min(marks) - 0.5, max(marks) + 0.5
    height = width * MAP_Y_STRETCH * (y1 - y0) / (x1 - x0)  # [in]
    fw, fh = width + 2.0, height + 1.6  # margins [in]: 0.9 left, 1.1 right (colour bar); 1.1 below, 0.5 above
    fig = plt.figure(figsize=(fw, fh))
    ax = fig.add_axes((0.9 / fw, 1.1 / fh, width / fw, height / fh))
    cax = fig.add_axes(((0.9 + width + 0.15) / fw, 1.1 / fh, 0.18 / fw, height / fh))
    mesh = ax.pcolormesh(amap.xs, amap.ys, amap.value, cmap=COLOUR_MAP, shading="nearest")
    draw_layout(ax, scenario)
    ax.set_xlim(x0, x1)
    ax.set_ylim(y0, y1)
    ax.set_aspect(MAP_Y_STRETCH)
    ax.set_xlabel("x [m]")
    ax.set_ylabel(f"y [m] (+ left; drawn ×{MAP_Y_STRETCH:g})")
    ax.set_title(f"Epistemic affordance of {scenario.name}: value of one observation from each ego position",
                 fontsize=10)
    fig.colorbar(mesh, cax=cax, label=f"epistemic value [nats]\n({amap.estimator})")
    _unique_legend(fig, [ax], fontsize=8, loc="lower center", bbox_to_anchor=(0.5, 0.02), ncol=3)
    return fig


def plot_affordance(amap: AffordanceMap, scenario: Scenario, out: str | Path, dpi: int = DEFAULT_DPI) -> Path:
    """Fig. 7 (:func:`affordance_figure`) saved to ``out``."""
    return save_figure(affordance_figure(amap, scenario), out, dpi)


TIMESHARING_PANELS = (("speed", "V [m/s]"), ("ax", "A [m/s²]"), ("heading", "θ [rad]"), ("steering", "δ [rad]"),
                      ("y", "y [m] (+ left)"), ("gaze", "gaze (1 on road)"), ("y_std", "σ(b_y) [m]"))
# Fig. 8's series that rise and collapse with each glance (name: legend name): the first run drawn over the band too
GLANCE_LOCKED = {"y_std": "σ(b_y)"}


def seeds_caption(counts: Sequence[int], first: str) -> str:
    """What the lines and bands of Figs 8 and 12 are, for their titles: ``counts`` runs (seeds) per
    condition, ``first`` the run whose glances are drawn ("" with one run per condition: no band)."""
    if max(counts, default=1) <= 1:
        return ""
    n = f"{min(counts)}" if min(counts) == max(counts) else f"{min(counts)}-{max(counts)}"
    return f"lines: mean of {n} seeds, shaded: their min-max; glances: {first}"


def _condition_legend(fig, axes, conditions: Sequence[str], **kwargs):
    """One legend entry per label over ``axes``, grouped by condition (labels starting ``<condition>``),
    one column per condition."""
    handles = _legend_handles(axes)
    ordered = [lab for c in conditions for lab in handles if lab.startswith(c)]
    ordered += [lab for lab in handles if lab not in ordered]
    return fig.legend([handles[lab] for lab in ordered], ordered, ncol=len(conditions), **kwargs)


def timesharing_figure(conditions: Sequence[tuple[str, Sequence[Sequence[dict]]]], title: str = "",
                       first: str = "seed 0"):
    """Fig. 8: V, A, θ, δ, y, gaze and the belief's lateral std over time, one colour and line style
    per condition.

    conditions: (label, one run (rows of a trajectory CSV) per seed) each.  The continuous series
    are drawn as the mean over the seeds with their min-max band; the gaze is the first run's
    (``first`` names it: a mean over seeds would blur the glances, which fall at different times),
    and σ(b_y), which rises while the eyes are off the road and collapses at each glance back, is
    the first run's too, over the band.
    """
    fig, axes = plt.subplots(len(TIMESHARING_PANELS), 1, figsize=(8, 1.45 * len(TIMESHARING_PANELS) + 0.8),
                             sharex=True, layout="constrained")
    for k, (label, seeds) in enumerate(conditions):
        style = _style(k)
        rows0, several = seeds[0], len(seeds) > 1
        for ax, (name, _) in zip(axes, TIMESHARING_PANELS):
            if name == "gaze":
                ax.plot(_col(rows0, "t"), _col(rows0, name), label=f"{label}: gaze, {first}" if several else label,
                        lw=1.2, drawstyle="steps-post", **style)
                continue
            t, v = _seed_matrix(seeds, name)
            _band(ax, t, v, label, lw=1.2, **style)
            if name in GLANCE_LOCKED and several:
                ax.plot(_col(rows0, "t"), _col(rows0, name), lw=0.8, color=style["color"], ls=":",
                        label=f"{label}: {GLANCE_LOCKED[name]}, {first}")
    for ax, (_, ylabel) in zip(axes, TIMESHARING_PANELS):
        ax.set_ylabel(ylabel, fontsize=8)
        ax.grid(alpha=0.3)
    axes[-1].set_xlabel("time [s]")
    caption = seeds_caption([len(s) for _, s in conditions], first)
    fig.suptitle((title or "Time sharing runs") + (f"\n({caption})" if caption else ""), fontsize=11)
    _condition_legend(fig, axes, [label for label, _ in conditions], fontsize=7, loc="outside lower center")
    return fig


def metric_groups_figure(groups: dict[str, Sequence[dict]], metrics: Sequence[tuple[str, str]], title: str = "",
                         level: float = 0.95):
    """Figs 9 and 11: each metric (key, axis label with unit) per condition: the mean over seeds
    as a bar, its ``level`` confidence interval (Student's t over the seeds,
    :func:`aif_traffic.stats.mean_ci`) as the error bar, and each seed as a dot; seeds whose
    metric is undefined (NaN: no completed glance) are left out and the count says so."""
    fig, axes = plt.subplots(1, len(metrics), figsize=(2.7 * len(metrics), 3.2), squeeze=False)
    names = list(groups)
    for ax, (key, label) in zip(axes[0], metrics):
        for i, name in enumerate(names):
            v = np.array([float(m[key]) for m in groups[name]])
            mean, half, n = mean_ci(v, level)
            ax.bar(i, mean, color="0.82", edgecolor="black", label="mean over seeds")
            if n > 1:
                ax.errorbar(i, mean, yerr=half, color="black", capsize=4, ls="none",
                            label=f"{100 * level:g} % CI of the mean (Student t over the seeds)")
            ax.plot(np.full(n, i) + np.linspace(-0.15, 0.15, n), v[np.isfinite(v)], "o", color=PALETTE[1], ms=3,
                    label="one seed")
        counts = ", ".join(f"{np.isfinite([float(m[key]) for m in groups[c]]).sum()}" for c in names)
        ax.set_xticks(range(len(names)), names)
        ax.set_xlabel(f"condition (seeds: {counts})", fontsize=8)
        ax.set_ylabel(label, fontsize=9)
        ax.set_title(label.split(" [")[0], fontsize=9)
        ax.grid(alpha=0.3, axis="y")
    fig.suptitle(title or "Metrics per condition")
    fig.tight_layout(rect=(0, 0.1, 1, 1))
    _unique_legend(fig, axes[0], fontsize=8, loc="lower center", ncol=3, bbox_to_anchor=(0.5, 0.0))
    return fig


def tradeoff_figure(tradeoffs, title: str = ""):
    """Fig. 10: one-step pragmatic, epistemic and total value of on- vs off-road glances against
    the lateral belief std; one row per gaze preference, the crossover dashed."""
    fig, axes = plt.subplots(len(tradeoffs), 3, figsize=(11, 3.1 * len(tradeoffs)), squeeze=False)
    for row, tr in zip(axes, tradeoffs):
        for ax, (arr, name) in zip(row, ((tr.pragmatic, "pragmatic value"), (tr.epistemic, "epistemic value"),
                                         (tr.total, "total value (-EFE)"))):
            ax.plot(tr.sigma, arr[:, 1], label="eyes on road", **_style(0))
            ax.plot(tr.sigma, arr[:, 0], label="eyes off road", **_style(1))
            ax.set_xscale("log")
            ax.set_title(f"{name}, gaze preference {tr.gaze_on_road:g}", fontsize=9)
            ax.set_xlabel("σ of the lateral belief [m]")
            ax.set_ylabel(f"{name.split(' (')[0]} [nats]", fontsize=8)
            ax.grid(alpha=0.3)
            if name.startswith("total") and np.isfinite(tr.crossover):
                ax.axvline(tr.crossover, ls="--", color="black", label=f"crossover σ = {tr.crossover:.3f} m")
            ax.legend(fontsize=7)
    fig.suptitle(title or "Glance trade-off: one-step value of eyes on vs off the road")
    fig.tight_layout()
    return fig


def value_decomposition_figure(conditions: Sequence[tuple[str, Sequence[Sequence[dict]]]], last: float = 15.0,
                               title: str = "", first: str = "seed 0"):
    """Fig. 12: gaze, pragmatic and epistemic value of the selected policy over the last ``last``
    seconds, one column per condition.

    conditions: (label, one run (rows of a trajectory CSV) per seed) each.  The gaze row is the
    first run's (``first`` names it), each on-road step marked; the values are the mean over the
    seeds with their min-max band.
    """
    fig, axes = plt.subplots(3, len(conditions), figsize=(5.5 * len(conditions), 6.9), sharex="col", squeeze=False)
    for col, (label, seeds) in enumerate(conditions):
        rows0, several = seeds[0], len(seeds) > 1
        whose = f"{first}: " if several else ""
        t0, gaze = _col(rows0, "t"), _col(rows0, "gaze")
        t_end = max(float(_col(rows, "t")[-1]) for rows in seeds)
        keep = t0 >= t_end - last
        ax = axes[0, col]
        ax.step(t0[keep], gaze[keep], where="post", color=PALETTE[0], label=f"{whose}gaze (0 off road, 1 on road)")
        on = keep & (gaze > 0.5)
        ax.plot(t0[on], gaze[on], "o", color=PALETTE[2], ms=4, ls="none",
                label=f"{whose}on-road glance step (gaze = 1)")
        ax.set_title(label)
        ax.set_ylabel("gaze (1 on road)")
        ax.set_ylim(-0.1, 1.45)
        for row, (name, k) in enumerate((("pragmatic", 0), ("epistemic", 1)), start=1):
            t, v = _seed_matrix(seeds, name)
            window = t >= t_end - last
            _band(axes[row, col], t[window], v[:, window], f"{name} value", **_style(k))
            axes[row, col].set_ylabel(f"{name} value [nats]")
        axes[2, col].set_xlabel("time [s]")
        for ax in axes[:, col]:
            ax.grid(alpha=0.3)
            ax.legend(fontsize=7, loc="upper right")
    caption = seeds_caption([len(s) for _, s in conditions], first)
    fig.suptitle((title or f"Gaze and the selected policy's value, last {last:g} s")
                 + (f"\n({caption})" if caption else ""), fontsize=11)
    fig.tight_layout()
    return fig


def _relative_luminance(rgba) -> float:
    """WCAG 2 relative luminance of an sRGB colour (components in [0, 1])."""
    c = np.asarray(rgba[:3], dtype=float)
    c = np.where(c <= 0.04045, c / 12.92, ((c + 0.055) / 1.055) ** 2.4)
    return float(0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2])


def contrast_ratio(a, b) -> float:
    """WCAG 2 contrast ratio of two colours, in [1, 21]."""
    la, lb = sorted((_relative_luminance(a), _relative_luminance(b)), reverse=True)
    return (la + 0.05) / (lb + 0.05)


def text_colour_on(rgba) -> str:
    """Black or white, whichever contrasts more with a cell of colour ``rgba``."""
    return "black" if contrast_ratio(rgba, (0, 0, 0)) >= contrast_ratio(rgba, (1, 1, 1)) else "white"


def heatmap_figure(gaze: Sequence[float], speed_std: Sequence[float], mean_speed: np.ndarray, glance: np.ndarray,
                   seeds_per_cell: int = 1):
    """Fig. 13: mean speed and mean off-road glance duration over gaze preference (rows) and the
    speed preference's std (columns: a larger std is a lower precision), each cell the mean over
    ``seeds_per_cell`` seeds, its value written in black or white against the cell."""
    fig, axes = plt.subplots(1, 2, figsize=(10, 4.0))
    for ax, data, name in ((axes[0], mean_speed, "mean speed [m/s]"), (axes[1], glance, "mean off-road glance [s]")):
        finite = data[np.isfinite(data)]
        lo, hi = (float(finite.min()), float(finite.max())) if finite.size else (0.0, 1.0)
        if lo == hi:  # one value everywhere: its colour mid-map, as matplotlib would widen the limits when drawing
            lo, hi = lo - 0.5, hi + 0.5
        im = ax.imshow(data, cmap=COLOUR_MAP, origin="lower", aspect="auto", vmin=lo, vmax=hi)
        for (i, j), v in np.ndenumerate(data):
            cell = im.cmap(im.norm(v)) if np.isfinite(v) else (1.0, 1.0, 1.0, 1.0)
            ax.text(j, i, f"{v:.2f}" if np.isfinite(v) else "n/a", ha="center", va="center",
                    color=text_colour_on(cell), fontsize=8)
        ax.set_xticks(range(len(speed_std)), [f"{s:g}" for s in speed_std])
        ax.set_yticks(range(len(gaze)), [f"{g:g}" for g in gaze])
        ax.set_xlabel("speed preference std [m/s] (lower precision →)")
        ax.set_ylabel("on-road gaze preference [log P]")
        ax.set_title(name.split(" [")[0])
        fig.colorbar(im, ax=ax, label=name)
    seeds = f"{seeds_per_cell} seed{'s' if seeds_per_cell != 1 else ''} per cell"
    fig.suptitle(f"Sim 2b grid: the VTS driver over gaze and speed preferences (mean of {seeds})")
    fig.tight_layout()
    return fig


# Human glance references drawn by plot_glance_histograms (docs/calibration.md, "Demand that varies")
NHTSA_P85_OFFROAD = 2.0  # [s] NHTSA visual-manual guidelines (2013): 85th percentile of off-road glances <= 2 s
NHTSA_EYES_OFF_PER_TASK = 12.0  # [s] NHTSA (2013): total eyes-off-road time per task <= 12 s
# Liang, Horrey & Hoffman 2015 (Human Factors, doi:10.1177/0018720814542974): reading text while
# driving a straight test-track road with a demand zone; median glance durations
READING_MEDIAN_OFFROAD = (1.2, 1.4)  # [s] off road, inside the baseline zone and outside the zones
NARROW_ZONE_OFFROAD = 0.8  # [s] off road, inside a narrow-lane demand zone
ONROAD_MEDIAN = 0.5  # [s] on road, outside the demand zones
ONROAD_DEMANDING = (0.7, 1.6)  # [s] on road, inside the zones (baseline 0.7 ... narrow lane 1.6)
GLANCE_REFERENCE_CAPTION = (
    "Human reference: NHTSA visual-manual guidelines (2013): off-road glances 85th percentile <= 2 s, <= 12 s eyes "
    "off road per task.  Liang, Horrey & Hoffman 2015 (reading while driving, test track with a demand zone; "
    "medians): off road 1.2-1.4 s (0.8 s in a narrow-lane zone), on road 0.5 s outside the zones and 0.7-1.6 s "
    "inside them (1.6 s in the narrow-lane zone).")


def plot_glance_histograms(groups: Sequence[tuple[str, np.ndarray, np.ndarray, float]], out: str | Path,
                           title: str = "", overflow: float = 5.0, dpi: int = DEFAULT_DPI) -> Path:
    """Fig. 14 (:func:`glance_histogram_figure`) saved to ``out``."""
    return save_figure(glance_histogram_figure(groups, title, overflow), out, dpi)


def glance_histogram_figure(groups: Sequence[tuple[str, np.ndarray, np.ndarray, float]], title: str = "",
                            overflow: float = 5.0):
    """Fig. 14: on-road and off-road glance durations beside human reference bands.

    groups: (label, on-road durations (n_on,) [s], off-road durations (n_off,) [s], eyes-off-road
    share in [0, 1]) per condition, each drawn as the share of its glances per 0.2 s bin (glances
    of ``overflow`` s or longer in the last bin).  The reference bands and lines are the module's
    constants (NHTSA 2013; Liang, Horrey & Hoffman 2015), named in the legend and the caption
    under the panels.  Returns the matplotlib figure (axes: on road, off road).
    """
    fig, (on_ax, off_ax) = plt.subplots(1, 2, figsize=(12, 4.2))
    edges = np.arange(0.1, overflow + 0.2, 0.2)  # glances last whole 0.2 s steps: one step per bin
    on_ax.axvline(ONROAD_MEDIAN, color="black", ls=":", lw=1.5, label=f"human median ≈ {ONROAD_MEDIAN:g} s")
    on_ax.axvspan(*ONROAD_DEMANDING, color="0.85", zorder=0,
                  label=f"human medians in demand zones {ONROAD_DEMANDING[0]:g}-{ONROAD_DEMANDING[1]:g} s")
    off_ax.axvspan(*READING_MEDIAN_OFFROAD, color="0.85", zorder=0,
                   label=f"reading-task medians {READING_MEDIAN_OFFROAD[0]:g}-{READING_MEDIAN_OFFROAD[1]:g} s")
    off_ax.axvline(NARROW_ZONE_OFFROAD, color="black", ls=":", lw=1.5,
                   label=f"human median in a narrow-lane zone {NARROW_ZONE_OFFROAD:g} s")
    off_ax.axvline(NHTSA_P85_OFFROAD, color="black", ls="--", lw=1.5,
                   label=f"NHTSA 2013: 85th percentile ≤ {NHTSA_P85_OFFROAD:g} s")
    for k, (label, on, off, eyes_off) in enumerate(groups):
        style = _style(k)
        for ax, values, text in ((on_ax, np.asarray(on, dtype=float), "median"),
                                 (off_ax, np.asarray(off, dtype=float), "median / p85")):
            if not values.size:
                ax.plot([], [], **style, label=f"{label}: no completed glance")
                continue
            stat = (f"{np.median(values):.1f} s" if ax is on_ax
                    else f"{np.median(values):.1f} / {np.percentile(values, 85):.1f} s, eyes off {100 * eyes_off:.0f} %")
            ax.hist(np.minimum(values, overflow), bins=edges, weights=np.full(values.size, 1.0 / values.size),
                    histtype="step", lw=1.6, **style, label=f"{label} ({text} {stat}, n={values.size})")
    for ax, name in ((on_ax, "on-road glances"), (off_ax, "off-road glances")):
        ax.set_xlim(0.0, overflow + 0.2)
        ax.set_ylim(0.0, 1.7 * ax.get_ylim()[1])  # room for the legend above the bars
        ax.set_xlabel(f"glance duration [s] (≥ {overflow:g} s in the last bin)")
        ax.set_ylabel("share of glances [-]")
        ax.set_title(name)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7, loc="upper right")
    fig.suptitle(title or "Glance durations against human reference bands")
    fig.text(0.5, -0.02, f"{GLANCE_REFERENCE_CAPTION}  The eyes-off share x 30 s compares with the NHTSA "
             f"{NHTSA_EYES_OFF_PER_TASK:g} s per task.", ha="center", va="top", fontsize=8, wrap=True)
    fig.tight_layout()
    return fig
