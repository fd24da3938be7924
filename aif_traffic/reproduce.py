"""``aif-traffic reproduce``: the paper's Scenario 1 simulations, figures and a metrics table."""

from __future__ import annotations

import logging
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass
from pathlib import Path
from typing import Callable

import numpy as np

from aif_traffic import io
from aif_traffic.runner import output_path, run_scenario
from aif_traffic.scenario import load_scenario

log = logging.getLogger(__name__)

SCENARIO_1 = {
    "1a": "occlusion_1a.toml",
    "1b": "occlusion_1b.toml",
    "1c": "occlusion_1c.toml",
    "1d": "occlusion_1d.toml",
}
SUMMARY_METRICS = ("resolve_time", "min_speed", "max_left", "pass_time", "conflict")


@dataclass(frozen=True)
class Job:
    path: str
    seed: int
    out_dir: str


def _run(job: Job) -> tuple[str, int, str, dict]:
    scenario = load_scenario(job.path)
    traj = run_scenario(scenario, seed=job.seed)
    csv = traj.to_csv(output_path(job.out_dir, scenario, traj.backend, job.seed))
    return scenario.name, job.seed, str(csv), traj.metrics


def reproduce(scenario_dir: Path, out_dir: Path, quick: bool = True, workers: int = 2,
              progress: Callable[[int, int], None] | None = None) -> dict:
    """Run sims 1a-1d over seeds (3 quick, 10 full), draw Figs 3-7, write ``summary.md``/``.csv``.

    Returns {"runs": {sim: [(seed, csv, metrics)]}, "figures": [...], "summary": path}.
    """
    from aif_traffic import plots
    from aif_traffic.affordance import epistemic_affordance

    seeds = range(3) if quick else range(10)
    jobs = [Job(str(scenario_dir / f), s, str(out_dir)) for f in SCENARIO_1.values() for s in seeds]
    names = {load_scenario(scenario_dir / f).name: sim for sim, f in SCENARIO_1.items()}
    runs: dict[str, list] = {sim: [] for sim in SCENARIO_1}
    done = 0
    with ProcessPoolExecutor(max_workers=max(1, workers)) as pool:
        for name, seed, csv, metrics in pool.map(_run, jobs):
            runs[names[name]].append((seed, csv, metrics))
            done += 1
            if progress:
                progress(done, len(jobs))
    fig_dir = out_dir / "figures"
    first = {sim: io.read_csv(r[0][1])[1] for sim, r in runs.items()}
    titles = {"1a": "Sim 1a: straight only, 20 % prior", "1b": "Sim 1b: straight only, 0 % prior (false certainty)",
              "1c": "Sim 1c: lateral movement, 20 % prior", "1d": "Sim 1d: lateral movement, 0 % prior (grey: 1c)"}
    figures = [
        plots.plot_occlusion_run(first["1a"], fig_dir / "fig3_sim1a.png", titles["1a"]),
        plots.plot_occlusion_run(first["1b"], fig_dir / "fig4_sim1b.png", titles["1b"]),
        plots.plot_occlusion_run(first["1c"], fig_dir / "fig5_sim1c.png", titles["1c"], lateral=True),
        plots.plot_occlusion_run(first["1d"], fig_dir / "fig6_sim1d.png", titles["1d"], lateral=True,
                                 reference=first["1c"], reference_label="1c"),
    ]
    s1c = load_scenario(scenario_dir / SCENARIO_1["1c"])
    amap = epistemic_affordance(s1c, np.arange(0.0, 45.01, 0.5), np.linspace(-1.5, 1.5, 25))
    figures.append(plots.plot_affordance(amap, s1c, fig_dir / "fig7_epistemic_map.png"))
    summary = write_summary(runs, out_dir)
    return {"runs": runs, "figures": [str(f) for f in figures], "summary": str(summary)}


def write_summary(runs: dict[str, list], out_dir: Path) -> Path:
    """Mean (min-max) of each metric per simulation, as Markdown and CSV."""
    header = ["sim", "seeds"] + list(SUMMARY_METRICS)
    md = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    csv_rows = []
    for sim, results in runs.items():
        cells = [sim, str(len(results))]
        row = {"sim": sim, "seeds": len(results)}
        for m in SUMMARY_METRICS:
            v = np.array([float(r[2][m]) for r in results])
            row[m] = float(np.mean(v))
            cells.append(f"{np.mean(v):.2f} ({np.min(v):.2f}-{np.max(v):.2f})" if m != "conflict" else f"{int(v.sum())}")
        md.append("| " + " | ".join(cells) + " |")
        csv_rows.append(row)
    io.atomic_write_text(out_dir / "summary.csv", io.csv_text(header, csv_rows))
    return io.atomic_write_text(out_dir / "summary.md", "\n".join(md) + "\n")
