"""Behaviour metrics of sims 1a-1d and 2a at the current defaults, for docs/performance.md.

    python benchmarks/quality.py [--seeds 5] [--set KEY=VALUE ...] [--json OUT]

Prints one JSON object: per simulation the mean (and range) over seeds of the metrics the
behaviour tests check (min speed before the line of sight, final speed, resolve time, left offset;
Scenario 2 speed, SDLP, reversals, glances), and the median decision latency of those runs.
Run it before and after a change to the planner to see that the driver still decides the same.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np

from aif_traffic.runner import run_scenario
from aif_traffic.scenario import load_scenario

ROOT = Path(__file__).resolve().parent.parent / "scenarios"
SIMS = {
    "1a": "occlusion_1a.toml",
    "1b": "occlusion_1b.toml",
    "1c": "occlusion_1c.toml",
    "1d": "occlusion_1d.toml",
    "2a_baseline": "timesharing_baseline.toml",
    "2a_vts": "timesharing_vts.toml",
}


def occlusion_summary(traj) -> dict[str, float]:
    t, v, y = traj.column("t"), traj.column("speed"), traj.column("y")
    m = traj.metrics
    before = v[t < m["resolve_time"]] if np.isfinite(m["resolve_time"]) else v
    return {"min_speed_before_resolve": float(before.min()), "final_speed": float(v[-1]),
            "resolve_time": float(m["resolve_time"]), "max_left": float(y.max()), "max_abs_y": float(np.abs(y).max()),
            "conflict": float(m["conflict"])}


def timesharing_summary(traj) -> dict[str, float]:
    m = traj.metrics
    return {k: float(m[k]) for k in ("mean_speed", "sdlp", "steering_reversals", "offroad_glances",
                                     "mean_offroad_glance", "lane_exits")}


def measure(seeds: int, overrides: list[str]) -> dict:
    out = {}
    for sim, filename in SIMS.items():
        per_seed, latency = [], []
        for seed in range(seeds):
            traj = run_scenario(load_scenario(ROOT / filename, overrides), seed=seed)
            per_seed.append(occlusion_summary(traj) if sim.startswith("1") else timesharing_summary(traj))
            latency.append(traj.timing["decision_median_ms"])
        keys = per_seed[0].keys()
        out[sim] = {k: {"mean": round(float(np.mean([r[k] for r in per_seed])), 4),
                        "min": round(float(np.min([r[k] for r in per_seed])), 4),
                        "max": round(float(np.max([r[k] for r in per_seed])), 4)} for k in keys}
        out[sim]["decision_median_ms"] = round(float(np.median(latency)), 2)
    return out


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", type=int, default=5)
    ap.add_argument("--set", dest="overrides", action="append", default=[])
    ap.add_argument("--json", type=Path)
    args = ap.parse_args(argv)
    text = json.dumps(measure(args.seeds, args.overrides), indent=1)
    if args.json:
        args.json.write_text(text + "\n")
    sys.stdout.write(text + "\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
