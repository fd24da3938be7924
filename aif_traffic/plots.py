"""The paper's figures from trajectories (headless: matplotlib's Agg backend)."""

from __future__ import annotations

from pathlib import Path
from typing import Sequence

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.patches import Polygon  # noqa: E402

from aif_traffic import geometry  # noqa: E402
from aif_traffic.affordance import AffordanceMap  # noqa: E402
from aif_traffic.scenario import Scenario  # noqa: E402


def _col(rows: Sequence[dict], name: str) -> np.ndarray:
    return np.array([np.nan if r.get(name) is None else float(r[name]) for r in rows])


def _save(fig, out: str | Path) -> Path:
    out = Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=110, bbox_inches="tight")
    plt.close(fig)
    return out


def plot_occlusion_run(rows: Sequence[dict], out: str | Path, title: str = "", lateral: bool | None = None,
                       reference: Sequence[dict] | None = None, reference_label: str = "") -> Path:
    """Figs 3-6: speed (and lateral position), observation of the site, belief over time.

    reference: another run drawn as grey dashed lines (Fig. 6 compares 1d with 1c).
    """
    t = _col(rows, "t")
    y = _col(rows, "y")
    if lateral is None:
        lateral = bool(np.nanmax(np.abs(y)) > 1e-3 or (reference is not None and np.nanmax(np.abs(_col(reference, "y"))) > 1e-3))
    panels = ["speed"] + (["y"] if lateral else []) + ["ped_observed", "p_pedestrian"]
    fig, axes = plt.subplots(len(panels), 1, figsize=(7, 1.9 * len(panels)), sharex=True)
    labels = {"speed": "speed [m/s]", "y": "lateral position [m]", "ped_observed": "site observed",
              "p_pedestrian": "belief"}
    for ax, name in zip(axes, panels):
        if reference is not None:
            style = {"drawstyle": "steps-post"} if name in ("ped_observed", "p_pedestrian") else {}
            ax.plot(_col(reference, "t"), _col(reference, name), "--", color="grey", label=reference_label or None, **style)
        if name == "p_pedestrian":
            p = _col(rows, name)
            ax.step(t, p, where="post", color="tab:blue", label="pedestrian present")
            ax.step(t, 1.0 - p, where="post", color="tab:green", label="pedestrian absent")
            ax.set_ylim(-0.05, 1.05)
            ax.legend(loc="center right", fontsize=8)
        elif name == "ped_observed":
            ax.step(t, _col(rows, name), where="post", color="black")
            ax.set_yticks([0, 1], ["not observed", "observed"])
            ax.set_ylim(-0.2, 1.2)
        else:
            ax.plot(t, _col(rows, name), color="black")
            if name == "y" and reference is not None:
                ax.legend(loc="upper right", fontsize=8)
        ax.set_ylabel(labels[name])
        ax.grid(alpha=0.3)
    axes[-1].set_xlabel("time [s]")
    if title:
        axes[0].set_title(title)
    return _save(fig, out)


def plot_runs(runs: Sequence[tuple[str, Sequence[dict]]], out: str | Path) -> Path:
    """Several runs overlaid: speed, lateral position, belief and EFE terms over time."""
    panels = [("speed", "speed [m/s]"), ("y", "lateral position [m]"), ("p_pedestrian", "P(pedestrian)"),
              ("efe", "EFE of selected policy")]
    fig, axes = plt.subplots(len(panels), 1, figsize=(7, 1.9 * len(panels)), sharex=True)
    for label, rows in runs:
        t = _col(rows, "t")
        for ax, (name, _) in zip(axes, panels):
            ax.plot(t, _col(rows, name), label=label)
    for ax, (_, ylabel) in zip(axes, panels):
        ax.set_ylabel(ylabel)
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=7, loc="lower left")
    axes[-1].set_xlabel("time [s]")
    return _save(fig, out)


def draw_layout(ax, scenario: Scenario) -> None:
    """Lane edges, occluders and pedestrian sites of a scenario in the road frame."""
    half = scenario.world.lane_width / 2.0
    for yy in (-half, half):
        ax.axhline(yy, color="black", lw=1)
    boxes = geometry.boxes_array([o.box() for o in scenario.world.occluders])
    for corners in geometry.box_corners(boxes):
        ax.add_patch(Polygon(corners, closed=True, facecolor="0.35", edgecolor="black", zorder=3))
    for s in scenario.world.pedestrian_sites:
        ax.plot(s.x, s.y, marker="o", color="tab:red", zorder=4)


def plot_affordance(amap: AffordanceMap, scenario: Scenario, out: str | Path) -> Path:
    """Fig. 7: ego positions coloured by the epistemic value of what they would observe."""
    fig, ax = plt.subplots(figsize=(8, 3))
    mesh = ax.pcolormesh(amap.xs, amap.ys, amap.value, cmap="viridis", shading="nearest")
    fig.colorbar(mesh, ax=ax, shrink=0.7, label=f"epistemic value [nats] ({amap.estimator})")
    draw_layout(ax, scenario)
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m] (+ left)")
    ax.set_aspect("equal")
    ax.set_title("Epistemic affordance (value of one observation from each position)")
    return _save(fig, out)


def plot_timesharing_runs(runs: Sequence[tuple[str, Sequence[dict]]], out: str | Path, title: str = "") -> Path:
    """Fig. 8 (and 11's time series): V, A, θ, δ, y, gaze and the belief's lateral std over time."""
    panels = [("speed", "V [m/s]"), ("ax", "A [m/s²]"), ("heading", "θ [rad]"), ("steering", "δ [rad]"),
              ("y", "y [m]"), ("gaze", "gaze (1 on road)"), ("y_std", "σ(b_y) [m]")]
    fig, axes = plt.subplots(len(panels), 1, figsize=(8, 1.45 * len(panels)), sharex=True)
    colours = ["tab:cyan", "tab:green", "tab:purple", "tab:orange"]
    for (label, rows), colour in zip(runs, colours):
        t = _col(rows, "t")
        for ax, (name, _) in zip(axes, panels):
            style = {"drawstyle": "steps-post"} if name == "gaze" else {}
            ax.plot(t, _col(rows, name), color=colour, label=label, lw=1.2, **style)
    for ax, (_, ylabel) in zip(axes, panels):
        ax.set_ylabel(ylabel, fontsize=8)
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=8, loc="lower left")
    axes[-1].set_xlabel("time [s]")
    if title:
        axes[0].set_title(title)
    return _save(fig, out)


def plot_metric_groups(groups: dict[str, Sequence[dict]], metrics: Sequence[tuple[str, str]], out: str | Path,
                       title: str = "") -> Path:
    """Figs 9 and 11: each metric per condition, mean with the runs as dots and min-max bars."""
    fig, axes = plt.subplots(1, len(metrics), figsize=(2.6 * len(metrics), 2.8))
    names = list(groups)
    for ax, (key, label) in zip(np.atleast_1d(axes), metrics):
        for i, name in enumerate(names):
            v = np.array([float(m[key]) for m in groups[name]])
            ax.bar(i, v.mean(), color="0.8", edgecolor="black")
            ax.errorbar(i, v.mean(), yerr=[[v.mean() - v.min()], [v.max() - v.mean()]], color="black", capsize=4)
            ax.plot(np.full(v.size, i) + np.linspace(-0.15, 0.15, v.size), v, "o", color="tab:blue", ms=3)
        ax.set_xticks(range(len(names)), names)
        ax.set_title(label, fontsize=9)
        ax.grid(alpha=0.3, axis="y")
    if title:
        fig.suptitle(title)
    fig.tight_layout()
    return _save(fig, out)


def plot_tradeoff(tradeoffs, out: str | Path) -> Path:
    """Fig. 10: one-step pragmatic, epistemic and total value of on- vs off-road glances against
    the lateral belief std; one row per gaze preference, the crossover dashed."""
    fig, axes = plt.subplots(len(tradeoffs), 3, figsize=(11, 3.0 * len(tradeoffs)), squeeze=False)
    for row, tr in zip(axes, tradeoffs):
        for ax, (arr, name) in zip(row, ((tr.pragmatic, "pragmatic value"), (tr.epistemic, "epistemic value"),
                                         (tr.total, "total value (-EFE)"))):
            ax.plot(tr.sigma, arr[:, 1], color="tab:cyan", label="eyes on road")
            ax.plot(tr.sigma, arr[:, 0], color="tab:green", label="eyes off road")
            ax.set_xscale("log")
            ax.set_title(f"{name}, gaze preference {tr.gaze_on_road:g}", fontsize=9)
            ax.set_xlabel("σ of the lateral belief [m]")
            ax.grid(alpha=0.3)
            if name.startswith("total") and np.isfinite(tr.crossover):
                ax.axvline(tr.crossover, ls="--", color="black")
                ax.annotate(f"{tr.crossover:.3f} m", (tr.crossover, ax.get_ylim()[0]), fontsize=8,
                            xytext=(4, 8), textcoords="offset points")
        row[0].legend(fontsize=8)
    fig.tight_layout()
    return _save(fig, out)


def plot_value_decomposition(runs: Sequence[tuple[str, Sequence[dict]]], out: str | Path, last: float = 15.0) -> Path:
    """Fig. 12: gaze (on-road glances in red), pragmatic and epistemic value of the selected policy
    over the last ``last`` seconds of each run."""
    fig, axes = plt.subplots(3, len(runs), figsize=(5.5 * len(runs), 6), sharex="col", squeeze=False)
    for col, (label, rows) in enumerate(runs):
        t = _col(rows, "t")
        keep = t >= t[-1] - last
        gaze = _col(rows, "gaze")
        ax = axes[0, col]
        ax.step(t[keep], gaze[keep], where="post", color="black")
        on = keep & (gaze > 0.5)
        ax.plot(t[on], gaze[on], "o", color="red", ms=4)
        ax.set_title(label)
        ax.set_ylabel("gaze")
        axes[1, col].plot(t[keep], _col(rows, "pragmatic")[keep], color="tab:blue")
        axes[1, col].set_ylabel("pragmatic value")
        axes[2, col].plot(t[keep], _col(rows, "epistemic")[keep], color="tab:orange")
        axes[2, col].set_ylabel("epistemic value [nats]")
        axes[2, col].set_xlabel("time [s]")
        for ax in axes[:, col]:
            ax.grid(alpha=0.3)
    fig.tight_layout()
    return _save(fig, out)


def plot_heatmaps(gaze: Sequence[float], speed_std: Sequence[float], mean_speed: np.ndarray,
                  glance: np.ndarray, out: str | Path) -> Path:
    """Fig. 13: mean speed and mean off-road glance duration over gaze preference (rows) and the
    speed preference's std (columns: a larger std is a lower precision)."""
    fig, axes = plt.subplots(1, 2, figsize=(10, 3.8))
    for ax, data, name in ((axes[0], mean_speed, "mean speed [m/s]"), (axes[1], glance, "mean off-road glance [s]")):
        im = ax.imshow(data, cmap="viridis", origin="lower", aspect="auto")
        for (i, j), v in np.ndenumerate(data):
            ax.text(j, i, f"{v:.2f}", ha="center", va="center", color="white", fontsize=8)
        ax.set_xticks(range(len(speed_std)), [f"{s:g}" for s in speed_std])
        ax.set_yticks(range(len(gaze)), [f"{g:g}" for g in gaze])
        ax.set_xlabel("speed preference std [m/s] (lower precision →)")
        ax.set_ylabel("on-road gaze preference (log P)")
        ax.set_title(name)
        fig.colorbar(im, ax=ax)
    fig.tight_layout()
    return _save(fig, out)
