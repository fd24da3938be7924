"""Sensitivity of Scenario 1 to the calibration knobs (the table in docs/calibration.md).

    .venv/bin/python benchmarks/sensitivity.py [--seeds 3] [--workers 2] > table.md

Each row overrides one knob of the shipped 1a/1c/1d scenarios and reports, as means over seeds:
1a's resolve time and minimum speed before it, 1c's resolve time and leftward move, 1d's
largest |y| and minimum speed, and which of the Scenario 1 checks fail.
"""

from __future__ import annotations

import argparse
import sys
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from aif_traffic.runner import run_scenario  # noqa: E402
from aif_traffic.scenario import load_scenario  # noqa: E402

KNOBS = [
    ("defaults", []),
    ("conflict = -100", ["preferences.conflict=-100.0"]),
    ("conflict = -1000", ["preferences.conflict=-1000.0"]),
    ("conflict = -100000", ["preferences.conflict=-100000.0"]),
    ('epistemic = "exact" (weight 1)', ['planner.epistemic="exact"']),
    ('epistemic = "exact", weight 20', ['planner.epistemic="exact"', "planner.epistemic_weight=20.0"]),
    ("kde_bandwidth_floor = 1e-3", ["planner.kde_bandwidth_floor=1e-3"]),
    ("kde_bandwidth_floor = 1e-14", ["planner.kde_bandwidth_floor=1e-14"]),
    ("kde_null = -10", ["planner.kde_null=-10.0"]),
    ("kde_null = -100", ["planner.kde_null=-100.0"]),
    ("init_std = 1.0", ["planner.init_std=1.0"]),
    ("init_std = 0.5", ["planner.init_std=0.5"]),
    ("lateral_init_std = 1.0", ["planner.lateral_init_std=1.0"]),
    ("lateral_init_std = 2.0", ["planner.lateral_init_std=2.0"]),
    ("plans = 32", ["planner.plans=32"]),
    ("iterations = 2", ["planner.iterations=2"]),
    ("elites = 0.3", ["planner.elites=0.3"]),
    ("planning particles = 5", ["planner.particles=5"]),
    ("p_pedestrian = 0.05", ["belief.p_pedestrian=0.05"]),
]


def one(args):
    label, overrides, sim, seed = args
    s = load_scenario(ROOT / "scenarios" / f"occlusion_{sim}.toml", overrides)
    if sim == "1d":  # 1d is 1c with a 0 % prior: knobs that set the prior do not apply
        s = load_scenario(ROOT / "scenarios" / "occlusion_1d.toml", [o for o in overrides if "p_pedestrian" not in o])
    traj = run_scenario(s, seed=seed)
    t, v, y = traj.column("t"), traj.column("speed"), traj.column("y")
    rt = traj.metrics["resolve_time"]
    return label, sim, seed, {
        "resolve": rt, "min_before": float(v[t < rt].min()) if np.isfinite(rt) and rt > 0 else float(v.min()),
        "end_speed": float(v[-1]), "max_left": traj.metrics["max_left"], "max_abs_y": float(np.abs(y).max()),
        "min_speed": traj.metrics["min_speed"], "conflict": traj.metrics["conflict"],
    }


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--seeds", type=int, default=3)
    ap.add_argument("--workers", type=int, default=2)
    args = ap.parse_args()
    jobs = [(label, ov, sim, seed) for label, ov in KNOBS for sim in ("1a", "1c", "1d") for seed in range(args.seeds)]
    res: dict = {}
    with ProcessPoolExecutor(args.workers) as pool:
        for label, sim, seed, m in pool.map(one, jobs):
            res.setdefault(label, {}).setdefault(sim, []).append(m)
    print("| knob | 1a resolve [s] | 1a min speed before [m/s] | 1a end speed | 1c resolve [s] | 1c max left [m] "
          "| 1d max abs y [m] | 1d min speed | checks failing |")
    print("|---|---|---|---|---|---|---|---|---|")
    for label, _ in KNOBS:
        r = res[label]
        mean = lambda sim, k: float(np.mean([m[k] for m in r[sim]]))  # noqa: E731
        fails = []
        for a, c, d in zip(r["1a"], r["1c"], r["1d"]):
            if not a["min_before"] < 8.0:
                fails.append("1a slow")
            if not a["end_speed"] > 9.0:
                fails.append("1a recover")
            if a["conflict"] or c["conflict"]:
                fails.append("conflict")
            if not c["max_left"] >= 0.3:
                fails.append("1c left")
            if not c["resolve"] <= a["resolve"] - 0.5:
                fails.append("1c earlier")
            if not d["max_abs_y"] <= 0.15:
                fails.append("1d straight")
            if not d["min_speed"] >= 9.5:
                fails.append("1d speed")
        summary = ", ".join(f"{k} ×{fails.count(k)}" for k in dict.fromkeys(fails)) or "none"
        print(f"| {label} | {mean('1a', 'resolve'):.2f} | {mean('1a', 'min_before'):.2f} | {mean('1a', 'end_speed'):.2f} "
              f"| {mean('1c', 'resolve'):.2f} | {mean('1c', 'max_left'):.2f} | {mean('1d', 'max_abs_y'):.2f} "
              f"| {mean('1d', 'min_speed'):.2f} | {summary} |")


if __name__ == "__main__":
    main()
