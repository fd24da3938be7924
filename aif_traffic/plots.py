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
