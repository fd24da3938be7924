"""Scenario 2 calibration measurements (docs/calibration.md, "Scenario 2").

    .venv/bin/python benchmarks/timesharing_sensitivity.py [--seeds 3] [--workers 2]

Prints (1) the open-loop growth of the lateral belief from a collapsed belief, (2) the Fig. 10
crossovers per estimator, (3) closed-loop metrics (means over seeds) per condition and knob.
"""

from __future__ import annotations

import argparse
import sys
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from aif_traffic.models.timesharing import Y, TimesharingModel  # noqa: E402
from aif_traffic.runner import run_scenario  # noqa: E402
from aif_traffic.scenario import load_scenario  # noqa: E402
from aif_traffic.tradeoff import glance_tradeoff  # noqa: E402

VTS = ROOT / "scenarios" / "timesharing_vts.toml"
KNOBS = [
    ("defaults (gaussian)", []),
    ('epistemic = "kde"', ['planner.epistemic="kde"']),
    ("observation_noise x 2", ["planner.observation_noise=[0.0002, 0.002]"]),
    ("observation_noise / 2", ["planner.observation_noise=[0.00005, 0.0005]"]),
    ("steering_noise = 0.0005", ["world.steering_noise=0.0005"]),
    ("steering_noise = 0.002", ["world.steering_noise=0.002"]),
    ("planning particles = 16", ["planner.particles=16"]),
    ("epistemic_weight = 0", ["planner.epistemic_weight=0.0"]),
]
CONDITIONS = {"baseline": "timesharing_baseline.toml", "vts": "timesharing_vts.toml", "narrow": "timesharing_narrow.toml"}
METRICS = ("mean_speed", "sdlp", "steering_reversals", "offroad_glances", "mean_offroad_glance", "lane_exits")


def growth() -> None:
    model = TimesharingModel(load_scenario(VTS))
    rng = np.random.default_rng(0)
    p = model.initial_particles(2000, rng)
    print("| t off road [s] | 1 | 2 | 4 |\n|---|---|---|---|")
    stds = []
    for step in range(1, 21):
        p = model.propagate(p, np.zeros(3), rng)
        if step in (5, 10, 20):
            stds.append(p[:, Y].std())
    print("| std of y [m] | " + " | ".join(f"{s:.3f}" for s in stds) + " |")


def one(args):
    label, overrides, cond, seed = args
    s = load_scenario(ROOT / "scenarios" / CONDITIONS[cond], overrides)
    return label, cond, seed, run_scenario(s, seed=seed).metrics


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--seeds", type=int, default=3)
    ap.add_argument("--workers", type=int, default=2)
    args = ap.parse_args()
    growth()
    print()
    for est in ("gaussian", "kde"):
        xs = [glance_tradeoff(load_scenario(VTS, [f"preferences.gaze_on_road={g}", "preferences.lane_exit=-100",
                                                  f'planner.epistemic="{est}"'])).crossover for g in (-7.0, -10.0)]
        print(f"Fig. 10 crossover, {est}: {xs[0]:.3f} m at -7, {xs[1]:.3f} m at -10")
    print()
    jobs = [(label, ov, cond, seed) for label, ov in KNOBS for cond in CONDITIONS for seed in range(args.seeds)]
    res: dict = {}
    with ProcessPoolExecutor(args.workers) as pool:
        for label, cond, seed, m in pool.map(one, jobs):
            res.setdefault(label, {}).setdefault(cond, []).append(m)
    print("| knob | condition | " + " | ".join(METRICS) + " |")
    print("|---|---|" + "---|" * len(METRICS))
    for label, _ in KNOBS:
        for cond in CONDITIONS:
            ms = res[label][cond]
            print(f"| {label} | {cond} | " + " | ".join(f"{np.mean([m[k] for m in ms]):.3f}" for k in METRICS) + " |")


if __name__ == "__main__":
    main()
