"""Scenario 2 glance statistics and the 2a/2b comparisons, the time-sharing defaults and the paper profile.

    python benchmarks/glances.py --seeds 10 --workers 2 [--first 10] [--kde]

Prints per condition the means over seeds of speed, SDLP, eyes-off-road share, the pooled
completed-glance medians / 85th percentiles, and per claim Welch's two-sided t-test and Cohen's d
over seeds (aif_traffic.stats).  30 s runs on highway-env.  ``--kde`` adds the paper profile with
the paper's estimator (``planner.epistemic = "kde"``, about 8 times slower per decision).
"""

from __future__ import annotations

import argparse
from concurrent.futures import ProcessPoolExecutor

import numpy as np

from aif_traffic.metrics import glance_durations
from aif_traffic.runner import run_scenario
from aif_traffic.scenario import load_scenario
from aif_traffic.stats import compare

CONDITIONS = {
    "default/baseline": "timesharing_glance_baseline", "default/vts": "timesharing_glance",
    "default/narrow": "timesharing_glance_narrow",
    "paper/baseline": "timesharing_baseline", "paper/vts": "timesharing_vts", "paper/narrow": "timesharing_narrow",
}
CLAIMS = (("2a SDLP up", "baseline", "vts", "sdlp", 1), ("2a speed down", "baseline", "vts", "mean_speed", -1),
          ("2b speed down", "vts", "narrow", "mean_speed", -1),
          ("2b on-road glance up (per-run mean)", "vts", "narrow", "mean_onroad_glance", 1),
          ("2b on-road glance up (per-run median)", "vts", "narrow", "median_onroad_glance", 1),
          ("2b off-road glance down", "vts", "narrow", "median_offroad_glance", -1))


KDE = {"paper-kde/baseline": "timesharing_baseline", "paper-kde/vts": "timesharing_vts",
       "paper-kde/narrow": "timesharing_narrow"}


def _run(job):
    key, name, seed = job
    traj = run_scenario(load_scenario(name, ["planner.epistemic=kde"] if key.startswith("paper-kde/") else []), seed=seed)
    on, off = glance_durations(np.asarray(traj.column("gaze")), 0.2)
    return key, seed, traj.metrics, on, off


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--seeds", type=int, default=10)
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--first", type=int, default=0, help="the first seed (seeds first .. first + seeds - 1)")
    ap.add_argument("--kde", action="store_true", help="also the paper profile with the paper's KDE estimator")
    args = ap.parse_args()
    conditions = {**CONDITIONS, **(KDE if args.kde else {})}
    jobs = [(k, n, s) for k, n in conditions.items() for s in range(args.first, args.first + args.seeds)]
    res: dict = {}
    with ProcessPoolExecutor(args.workers) as pool:
        for key, seed, m, on, off in pool.map(_run, jobs):
            r = res.setdefault(key, {"m": [], "on": [], "off": []})
            r["m"].append(m), r["on"].extend(on), r["off"].extend(off)
    print("| condition | speed [m/s] | SDLP [m] | eyes off road | on-road glance median | off-road median / p85 / max |"
          " lane exits |")
    print("|---|---|---|---|---|---|---|")
    for key, r in res.items():
        f = lambda k: np.nanmean([m[k] for m in r["m"]])  # noqa: E731
        on, off = np.array(r["on"]), np.array(r["off"])
        q = lambda v, p: np.percentile(v, p) if v.size else np.nan  # noqa: E731
        print(f"| {key} | {f('mean_speed'):.2f} | {f('sdlp'):.3f} | {100 * f('eyes_off_road'):.1f} % | "
              f"{q(on, 50):.2f} s | {q(off, 50):.2f} / {q(off, 85):.2f} / {off.max() if off.size else np.nan:.2f} s | "
              f"{f('lane_exits'):.1f} |")
    print("\n| profile | claim | a | b | b - a | Welch p | Cohen d | holds |")
    print("|---|---|---|---|---|---|---|---|")
    for profile in ("default", "paper") + (("paper-kde",) if args.kde else ()):
        for claim, a, b, metric, sign in CLAIMS:
            c = compare([m[metric] for m in res[f"{profile}/{a}"]["m"]], [m[metric] for m in res[f"{profile}/{b}"]["m"]])
            holds = "yes" if sign * c.difference > 0 and c.p < 0.05 else ("direction only" if sign * c.difference > 0
                                                                           else "no")
            print(f"| {profile} | {claim} | {c.mean_a:.3f} | {c.mean_b:.3f} | {c.difference:+.3f} | {c.p:.3g} | "
                  f"{c.cohen_d:+.2f} | {holds} |")


if __name__ == "__main__":
    main()
