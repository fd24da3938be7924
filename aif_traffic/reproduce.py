"""``aif-traffic reproduce``: the paper's simulations, figures and metric tables.

Scenario 1: sims 1a-1d, Figs 3-7.  Scenario 2: sims 2a (baseline vs visual time sharing) and 2b
(lane width, preferences), Figs 8-13; beyond the paper, the glance profile's time sharing on a
lane that narrows for a stretch (``timesharing_demand``): glance-duration histograms beside human
reference bands (Fig. 14) and the glances per stretch.  Runs go through a process pool; every CSV lands under
``DIR/<scenario>/<backend>/seed<k>.csv`` (grid runs under ``DIR/heatmap/<cell>/...``).
"""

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

SCENARIO_1 = {"1a": "occlusion_1a.toml", "1b": "occlusion_1b.toml", "1c": "occlusion_1c.toml", "1d": "occlusion_1d.toml"}
SCENARIO_2 = {"baseline": "timesharing_baseline.toml", "vts": "timesharing_vts.toml",
              "narrow": "timesharing_narrow.toml", "demand": "timesharing_demand.toml"}
DEMAND = "demand"  # the sim whose lane sections the stretch tables and Fig. 14 split
# per stretch: (metric of metrics.Stretch.metrics without its prefix, label, expected sign of section - outside)
STRETCH_CLAIMS = (("median_onroad_glance", "on-road glances longer", 1),
                  ("mean_onroad_glance", "on-road glances longer (mean)", 1),
                  ("median_offroad_glance", "off-road glances shorter", -1),
                  ("p85_offroad_glance", "off-road 85th percentile shorter", -1),
                  ("eyes_off_road", "eyes-off-road share lower", -1),
                  ("mean_speed", "speed lower", -1))
METRICS_1 = ("resolve_time", "min_speed", "max_left", "pass_time", "conflict")
METRICS_2 = ("mean_speed", "sdlp", "steering_reversals", "offroad_glances", "mean_offroad_glance",
             "median_onroad_glance", "mean_onroad_glance", "p85_offroad_glance", "eyes_off_road", "lane_exits")
# (claim, sim a, sim b, metric, expected sign of b - a): the paper's 2a and 2b directions
CLAIMS_2 = (("2a: VTS raises SDLP", "baseline", "vts", "sdlp", 1),
            ("2a: VTS lowers speed", "baseline", "vts", "mean_speed", -1),
            ("2b: narrow lane lowers speed", "vts", "narrow", "mean_speed", -1),
            ("2b: narrow lane lengthens on-road glances", "vts", "narrow", "mean_onroad_glance", 1),
            ("2b: narrow lane shortens off-road glances", "vts", "narrow", "mean_offroad_glance", -1))
HEATMAP_GAZE = {True: (-5.0, -7.0, -10.0), False: (-5.0, -7.0, -9.0, -11.0)}
HEATMAP_SPEED_STD = {True: (0.5, 1.0, 2.0), False: (0.5, 1.0, 2.0, 4.0)}


@dataclass(frozen=True)
class Job:
    key: str  # which simulation or grid cell
    path: str
    seed: int
    out_dir: str
    overrides: tuple[str, ...] = ()


def _run(job: Job) -> tuple[str, int, str, dict]:
    scenario = load_scenario(job.path, list(job.overrides))
    traj = run_scenario(scenario, seed=job.seed)
    csv = traj.to_csv(output_path(job.out_dir, scenario, traj.backend, job.seed))
    return job.key, job.seed, str(csv), traj.metrics


def run_jobs(jobs: list[Job], workers: int, progress: Callable[[int, int], None] | None = None,
             done: int = 0, total: int | None = None) -> dict[str, list]:
    """Run jobs in a process pool; {key: [(seed, csv, metrics)]} in job order.  ``progress(done,
    total)`` before the first job ends and after each."""
    out: dict[str, list] = {}
    total = total or len(jobs)
    if progress:
        progress(done, total)
    with ProcessPoolExecutor(max_workers=max(1, workers)) as pool:
        for key, seed, csv, metrics in pool.map(_run, jobs):
            out.setdefault(key, []).append((seed, csv, metrics))
            done += 1
            if progress:
                progress(done, total)
    return out


def _seeds(quick: bool, seeds: int | None) -> range:
    return range(seeds if seeds is not None else (3 if quick else 10))


def scenario1_jobs(scenario_dir: Path, out_dir: Path, seeds: range) -> list[Job]:
    return [Job(sim, str(scenario_dir / f), s, str(out_dir)) for sim, f in SCENARIO_1.items() for s in seeds]


def scenario2_jobs(scenario_dir: Path, out_dir: Path, seeds: range, quick: bool) -> list[Job]:
    jobs = [Job(sim, str(scenario_dir / f), s, str(out_dir)) for sim, f in SCENARIO_2.items() for s in seeds]
    heat_seeds = range(1) if quick else seeds
    for g in HEATMAP_GAZE[quick]:
        for sd in HEATMAP_SPEED_STD[quick]:
            cell = f"gaze{g:g}_speedstd{sd:g}"
            jobs += [Job(f"heatmap/{cell}", str(scenario_dir / SCENARIO_2["vts"]), s, str(out_dir / "heatmap" / cell),
                         (f"preferences.gaze_on_road={g}", f"preferences.speed={{ mean = 10.0, std = {sd} }}"))
                     for s in heat_seeds]
    return jobs


def _seed_rows(results: list) -> list[list[dict]]:
    """The rows of every seed's CSV of one sim, in seed order."""
    return [io.read_csv(csv)[1] for _, csv, _ in results]


def scenario1_figures(runs: dict, scenario_dir: Path) -> dict[str, object]:
    """Figs 3-7 as matplotlib figures, by file stem: Figs 3-6 over every seed that ran (the mean
    and the min-max band), Fig. 7 the epistemic map of sim 1c."""
    from aif_traffic import plots
    from aif_traffic.affordance import epistemic_affordance

    seeds = {sim: _seed_rows(runs[sim]) for sim in SCENARIO_1}
    titles = {"1a": "Sim 1a: straight only, 20 % prior", "1b": "Sim 1b: straight only, 0 % prior (false certainty)",
              "1c": "Sim 1c: lateral movement, 20 % prior", "1d": "Sim 1d: lateral movement, 0 % prior (grey: 1c)"}
    figures = {
        "fig3_sim1a": plots.occlusion_figure(seeds["1a"], titles["1a"], "1a"),
        "fig4_sim1b": plots.occlusion_figure(seeds["1b"], titles["1b"], "1b"),
        "fig5_sim1c": plots.occlusion_figure(seeds["1c"], titles["1c"], "1c", lateral=True),
        "fig6_sim1d": plots.occlusion_figure(seeds["1d"], titles["1d"], "1d", lateral=True, reference=seeds["1c"],
                                             reference_label="1c"),
    }
    s1c = load_scenario(scenario_dir / SCENARIO_1["1c"])
    amap = epistemic_affordance(s1c, np.arange(0.0, 45.01, 0.5), np.linspace(-1.5, 1.5, 25))
    figures["fig7_epistemic_map"] = plots.affordance_figure(amap, s1c)
    return figures


def scenario2_figures(runs: dict, scenario_dir: Path, quick: bool) -> dict[str, object]:
    """Figs 8-14 as matplotlib figures, by file stem.  Figs 8 and 12 draw every seed that ran (the
    mean and the min-max band) and the glances of the first seed (a mean over seeds would blur the
    glances, which fall at different times); Figs 9, 11, 13 and 14 pool every seed."""
    from aif_traffic import plots
    from aif_traffic.tradeoff import tradeoffs

    reversals = ("steering_reversals", "steering reversals [steps per run]")
    seeds = {sim: _seed_rows(runs[sim]) for sim in ("baseline", "vts", "narrow")}
    first = f"seed {runs['vts'][0][0]}"  # every sim runs the same seeds
    metrics = {sim: [r[2] for r in runs[sim]] for sim in SCENARIO_2}
    figures = {
        "fig8_sim2a": plots.timesharing_figure(
            [("baseline (gaze 0)", seeds["baseline"]), ("VTS (gaze -7)", seeds["vts"])],
            "Sim 2a: baseline vs visual time sharing", first=first),
        "fig9_sim2a_metrics": plots.metric_groups_figure(
            {"baseline": metrics["baseline"], "VTS": metrics["vts"]},
            [("mean_speed", "mean speed [m/s]"), ("sdlp", "SDLP [m]"), reversals],
            "Sim 2a: vehicle control, baseline vs VTS"),
        "fig10_glance_tradeoff": plots.tradeoff_figure(
            tradeoffs(scenario_dir / SCENARIO_2["vts"]), "Sim 2a: one-step value of eyes on vs off the road (VTS driver)"),
        "fig11_sim2b_lane_width": plots.metric_groups_figure(
            {"wide 3 m": metrics["vts"], "narrow 2.5 m": metrics["narrow"]},
            [("mean_speed", "mean speed [m/s]"), ("sdlp", "SDLP [m]"), reversals,
             ("mean_offroad_glance", "mean off-road glance [s]"), ("offroad_glances", "off-road glances [1/min]")],
            "Sim 2b: lane width"),
        "fig12_value_decomposition": plots.value_decomposition_figure(
            [("wide (3 m)", seeds["vts"]), ("narrow (2.5 m)", seeds["narrow"])],
            title="Sim 2b: gaze and the selected policy's pragmatic and epistemic value, last 15 s", first=first),
    }
    gaze, sds = HEATMAP_GAZE[quick], HEATMAP_SPEED_STD[quick]
    cells = [[runs[f"heatmap/gaze{g:g}_speedstd{sd:g}"] for sd in sds] for g in gaze]
    speed = np.array([[np.mean([r[2]["mean_speed"] for r in cell]) for cell in row] for row in cells])
    glance = np.array([[np.mean([r[2]["mean_offroad_glance"] for r in cell]) for cell in row] for row in cells])
    figures["fig13_heatmap"] = plots.heatmap_figure(gaze, sds, speed, glance, seeds_per_cell=len(cells[0][0]))
    figures["fig14_glance_histograms"] = glance_figure(runs, demand_stretches(runs, scenario_dir))
    return figures


def save_figures(figures: dict[str, object], fig_dir: Path, fmt: str = "png", dpi: int | None = None) -> list[Path]:
    """Each figure as ``fig_dir/<stem>.<fmt>`` (png, pdf or svg) at ``dpi`` (default
    :data:`aif_traffic.plots.DEFAULT_DPI`); closes them."""
    from aif_traffic import plots

    dpi = dpi or plots.DEFAULT_DPI
    return [plots.save_figure(fig, fig_dir / f"{stem}.{fmt}", dpi) for stem, fig in figures.items()]


def demand_stretches(runs: dict, scenario_dir: Path) -> list[list]:
    """The demand sim's glances per stretch (:func:`aif_traffic.metrics.stretch_glances`), one
    list of stretches per seed (sections in order, then ``outside``)."""
    from aif_traffic.metrics import stretch_glances

    scenario = load_scenario(scenario_dir / SCENARIO_2[DEMAND])
    return [stretch_glances(io.read_csv(csv)[1], scenario) for _, csv, _ in runs[DEMAND]]


def _pooled_glances(results: list) -> tuple[np.ndarray, np.ndarray, float]:
    """Completed on-road and off-road glances [s] pooled over a sim's seeds, and its mean eyes-off share."""
    from aif_traffic.metrics import glance_durations

    on, off = [], []
    for _, csv, _ in results:
        rows = io.read_csv(csv)[1]
        a, b = glance_durations(np.array([r["gaze"] for r in rows], dtype=float), float(rows[1]["t"] - rows[0]["t"]))
        on.append(a), off.append(b)
    return np.concatenate(on), np.concatenate(off), float(np.mean([r[2]["eyes_off_road"] for r in results]))


def _stretch_label(stretch) -> str:
    if stretch.name == "outside":
        return f"outside the sections, {stretch.width:g} m"
    return f"{stretch.name}: x {stretch.from_x:g}-{stretch.to_x:g} m, {stretch.width:g} m"


def glance_figure(runs: dict, stretches: list[list]):
    """Fig. 14: glance durations of the paper's time sharing (sim 2a) and of the demand sim's
    stretches (the glance profile), pooled over seeds, beside the human reference bands (a
    matplotlib figure)."""
    from aif_traffic import plots

    groups = [("paper VTS (sim 2a)", *_pooled_glances(runs["vts"]))]
    for k, first in enumerate(stretches[0]):
        per_seed = [seed[k] for seed in stretches]
        steps = sum(st.steps for st in per_seed)
        groups.append((f"demand, {_stretch_label(first)}", np.concatenate([st.onroad for st in per_seed]),
                       np.concatenate([st.offroad for st in per_seed]),
                       sum(st.off_steps for st in per_seed) / steps if steps else float("nan")))
    return plots.glance_histogram_figure(groups, f"Glance durations over {len(stretches)} seeds (30 s runs)")


def stretch_table(stretches: list[list]) -> tuple[list[str], list[list[str]], list[dict]]:
    """Per stretch of the demand sim, pooled over seeds: its time, speed, SDLP, eyes-off share,
    completed-glance medians and 85th percentile (glances by the stretch they begin in) and lane exits."""
    header = ["stretch", "seeds", "time [s/run]", "mean speed [m/s]", "SDLP [m]", "eyes off road",
              "on-road median [s] (n)", "off-road median [s] (n)", "off-road p85 [s]", "lane exits"]
    rows, csv_rows = [], []
    for k, first in enumerate(stretches[0]):
        per_seed = [seed[k] for seed in stretches]
        on = np.concatenate([st.onroad for st in per_seed])
        off = np.concatenate([st.offroad for st in per_seed])
        steps = sum(st.steps for st in per_seed)
        speeds, ys = np.concatenate([st.speeds for st in per_seed]), np.concatenate([st.ys for st in per_seed])
        q = lambda v, p: float(np.percentile(v, p)) if v.size else float("nan")  # noqa: E731
        row = {"stretch": _stretch_label(first), "seeds": len(per_seed),
               "time [s/run]": 0.2 * steps / len(per_seed),
               "mean speed [m/s]": float(np.mean(speeds)) if speeds.size else float("nan"),
               "SDLP [m]": float(np.std(ys)) if ys.size else float("nan"),
               "eyes off road": sum(st.off_steps for st in per_seed) / steps if steps else float("nan"),
               "on-road median [s] (n)": q(on, 50), "off-road median [s] (n)": q(off, 50),
               "off-road p85 [s]": q(off, 85), "lane exits": sum(st.lane_exits for st in per_seed)}
        rows.append([row["stretch"], str(row["seeds"]), f"{row['time [s/run]']:.1f}", f"{row['mean speed [m/s]']:.2f}",
                     f"{row['SDLP [m]']:.3f}", f"{100 * row['eyes off road']:.1f} %",
                     f"{row['on-road median [s] (n)']:.2f} ({on.size})", f"{row['off-road median [s] (n)']:.2f} ({off.size})",
                     f"{row['off-road p85 [s]']:.2f}", str(row["lane exits"])])
        csv_rows.append(row)
    return header, rows, csv_rows


def stretch_comparisons(stretches: list[list]) -> tuple[list[str], list[list[str]], list[dict]]:
    """Each lane section against the stretches outside, per seed (paired: the same run): means,
    the paired two-sided t-test, Cohen's d_z and in how many seeds the section differs in the
    expected direction (:data:`STRETCH_CLAIMS`)."""
    from aif_traffic.stats import compare_paired

    header = ["section", "claim", "outside", "section", "section - outside", "p (paired)", "Cohen d_z",
              "seeds in that direction", "holds at p < 0.05"]
    rows, csv_rows = [], []
    for k, first in enumerate(stretches[0][:-1]):
        for metric, claim, sign in STRETCH_CLAIMS:
            a = [seed[-1].metrics()[f"outside_{metric}"] for seed in stretches]
            b = [seed[k].metrics()[f"{first.name}_{metric}"] for seed in stretches]
            c = compare_paired(a, b)
            agree = c.above if sign > 0 else c.below
            holds = bool(sign * c.difference > 0 and c.p < 0.05)
            rows.append([_stretch_label(first), claim, f"{c.mean_a:.3f}", f"{c.mean_b:.3f}", f"{c.difference:+.3f}",
                         f"{c.p:.3g}", f"{c.cohen_dz:+.2f}", f"{agree} of {c.n}", "yes" if holds else "no"])
            csv_rows.append({"section": _stretch_label(first), "claim": claim, "outside": c.mean_a, "section": c.mean_b,
                             "section - outside": c.difference, "p (paired)": c.p, "Cohen d_z": c.cohen_dz,
                             "seeds in that direction": agree, "seeds": c.n, "holds at p < 0.05": holds})
    return header, rows, csv_rows


def reproduce(scenario_dir: Path, out_dir: Path, quick: bool = True, workers: int = 2,
              progress: Callable[[int, int], None] | None = None, parts: tuple[int, ...] = (1, 2),
              seeds: int | None = None, fmt: str = "png", dpi: int | None = None) -> dict:
    """Run the paper's simulations (``parts``: 1 and/or 2), draw their figures (``DIR/figures/*.<fmt>``,
    png, pdf or svg, at ``dpi``), write the tables.

    Returns {"runs": {...}, "figures": [...], "summary": path of summary.md}.
    """
    seed_range = _seeds(quick, seeds)
    jobs: list[Job] = []
    if 1 in parts:
        jobs += scenario1_jobs(scenario_dir, out_dir, seed_range)
    if 2 in parts:
        jobs += scenario2_jobs(scenario_dir, out_dir, seed_range, quick)
    runs = run_jobs(jobs, workers, progress)
    figures: list[Path] = []
    tables = []
    if 1 in parts:
        figures += save_figures(scenario1_figures(runs, scenario_dir), out_dir / "figures", fmt, dpi)
        tables.append(("Scenario 1", _table({sim: runs[sim] for sim in SCENARIO_1}, METRICS_1)))
    if 2 in parts:
        figures += save_figures(scenario2_figures(runs, scenario_dir, quick), out_dir / "figures", fmt, dpi)
        tables.append(("Scenario 2", _table({sim: runs[sim] for sim in SCENARIO_2}, METRICS_2)))
        tables.append(("Scenario 2 comparisons", comparison_table(runs)))
        stretches = demand_stretches(runs, scenario_dir)
        tables.append(("Scenario 2 stretches", stretch_table(stretches)))
        tables.append(("Scenario 2 stretch comparisons", stretch_comparisons(stretches)))
    summary = write_summary(tables, out_dir)
    return {"runs": runs, "figures": [str(f) for f in figures], "summary": str(summary)}


def _table(runs: dict[str, list], metrics: tuple[str, ...]) -> tuple[list[str], list[list[str]], list[dict]]:
    header = ["sim", "seeds"] + list(metrics)
    rows, csv_rows = [], []
    for sim, results in runs.items():
        cells = [sim, str(len(results))]
        row: dict = {"sim": sim, "seeds": len(results)}
        for m in metrics:
            v = np.array([float(r[2][m]) for r in results])
            row[m] = float(np.mean(v))
            cells.append(f"{int(v.sum())}" if m == "conflict" else f"{np.mean(v):.2f} ({np.min(v):.2f}-{np.max(v):.2f})")
        rows.append(cells)
        csv_rows.append(row)
    return header, rows, csv_rows


def comparison_table(runs: dict) -> tuple[list[str], list[list[str]], list[dict]]:
    """The 2a/2b claims over seeds: means, Welch's two-sided p and Cohen's d (:mod:`aif_traffic.stats`)."""
    from aif_traffic.stats import compare

    header = ["claim", "a", "b", "b - a", "p (Welch)", "Cohen d", "holds at p < 0.05"]
    rows, csv_rows = [], []
    for claim, a, b, metric, sign in CLAIMS_2:
        c = compare([r[2][metric] for r in runs[a]], [r[2][metric] for r in runs[b]])
        holds = sign * c.difference > 0 and c.p < 0.05
        rows.append([claim, f"{c.mean_a:.3f}", f"{c.mean_b:.3f}", f"{c.difference:+.3f}", f"{c.p:.3g}",
                     f"{c.cohen_d:+.2f}", "yes" if holds else "no"])
        csv_rows.append({"claim": claim, "a": c.mean_a, "b": c.mean_b, "b - a": c.difference, "p (Welch)": c.p,
                         "Cohen d": c.cohen_d, "holds at p < 0.05": holds})
    return header, rows, csv_rows


def write_summary(tables, out_dir: Path) -> Path:
    """Mean (min-max) of each metric per simulation, as Markdown (summary.md) and one CSV per part."""
    md = []
    for n, (title, (header, rows, csv_rows)) in enumerate(tables, start=1):
        md += [f"### {title}", "", "| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
        md += ["| " + " | ".join(r) + " |" for r in rows]
        md.append("")
        name = {"Scenario 1": "summary.csv", "Scenario 2": "summary_scenario2.csv"}.get(
            title, "summary_" + title.lower().replace(" ", "_") + ".csv")
        io.atomic_write_text(out_dir / name, io.csv_text(header, csv_rows))
    return io.atomic_write_text(out_dir / "summary.md", "\n".join(md))
