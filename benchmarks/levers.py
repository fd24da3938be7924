"""Latency and behaviour per performance lever, for docs/performance.md.

    python benchmarks/levers.py variants [--out levers.json]
        each lever switchable at this checkout (overrides, the numpy reference, float64 rollouts)
    python benchmarks/levers.py history COMMIT... [--out history.json]
        the same measurements at earlier commits (each in a temporary git worktree)

Every measurement runs in a fresh process with one BLAS/OpenMP thread.  Latency: the median
decision time of sim 1c (whole run), of 60 decisions of sim 2a with time sharing (closed-form
epistemic value) and of the same with the paper's KDE; each measured three times and the smallest
median kept (the machine is shared: the minimum is the least disturbed figure).  Behaviour:
:mod:`quality` over seeds 0-4.  Prints markdown tables.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent
THREADS = ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS", "NUMEXPR_NUM_THREADS")

VARIANTS = {  # name: (overrides, float64 Scenario 2 rollouts)
    "numpy reference (planner.compiled = false)": (["planner.compiled=false"], False),
    "defaults": ([], False),
    "Scenario 2 rollouts in float64": ([], True),
    "64 plans": (["planner.plans=64"], False),
    "coloured noise (beta = 2)": (["planner.noise_beta=2"], False),
    "64 plans, coloured noise (beta = 2)": (["planner.plans=64", "planner.noise_beta=2"], False),
}


def measure(overrides: list[str], float64: bool) -> dict:
    """In this process: latency and behaviour with ``overrides``."""
    import numpy as np

    sys.path.insert(0, str(HERE))
    import quality
    from aif_traffic.bench import scenarios_dir, time_decisions
    from aif_traffic.models import timesharing
    from aif_traffic.scenario import load_scenario

    if float64:
        timesharing.TimesharingModel.dtype = np.float64  # this process only
    latency = {}
    for key, name, extra, decisions in (("1c", "occlusion_1c.toml", [], None),
                                        ("2a", "timesharing_vts.toml", [], 60),
                                        ("2a_kde", "timesharing_vts.toml", ['planner.epistemic="kde"'], 60)):
        scenario = load_scenario(scenarios_dir() / name, overrides + extra)
        latency[key] = min(time_decisions(scenario, max_decisions=decisions)["median_ms"] for _ in range(3))
    return {"latency_ms": latency, "behaviour": quality.measure(5, overrides)}


def _child(pythonpath: Path, overrides: list[str], float64: bool) -> dict:
    env = dict(os.environ, PYTHONPATH=str(pythonpath), **{v: "1" for v in THREADS})
    cmd = [sys.executable, str(Path(__file__).resolve()), "measure", "--json-overrides", json.dumps(overrides)]
    if float64:
        cmd.append("--float64")
    proc = subprocess.run(cmd, env=env, capture_output=True, text=True, cwd=pythonpath)
    if proc.returncode != 0:
        raise RuntimeError(proc.stderr)
    return json.loads(proc.stdout)


def variants() -> dict:
    return {name: _child(ROOT, overrides, f64) for name, (overrides, f64) in VARIANTS.items()}


def history(commits: list[str]) -> dict:
    out = {}
    with tempfile.TemporaryDirectory() as tmp:
        for commit in commits:
            tree = Path(tmp) / commit
            subprocess.run(["git", "-C", str(ROOT), "worktree", "add", "--detach", str(tree), commit],
                           check=True, capture_output=True)
            try:
                out[commit] = _child(tree, [], False)
            finally:
                subprocess.run(["git", "-C", str(ROOT), "worktree", "remove", "--force", str(tree)], capture_output=True)
    return out


S1_COLUMNS = (("1a", "min_speed_before_resolve", "1a min speed"), ("1a", "resolve_time", "1a resolves [s]"),
              ("1b", "min_speed_before_resolve", "1b min speed"), ("1c", "max_left", "1c left [m]"),
              ("1c", "resolve_time", "1c resolves [s]"), ("1d", "max_abs_y", "1d max abs y [m]"))
S2_COLUMNS = (("2a_baseline", "sdlp", "baseline SDLP"), ("2a_baseline", "steering_reversals", "baseline reversals"),
              ("2a_vts", "mean_speed", "VTS speed"), ("2a_vts", "sdlp", "VTS SDLP"),
              ("2a_vts", "steering_reversals", "VTS reversals"), ("2a_vts", "offroad_glances", "glances/min"),
              ("2a_vts", "mean_offroad_glance", "glance [s]"))


def tables(results: dict) -> str:
    lines = ["| lever | 1c ms | 2a ms | 2a KDE ms |", "|---|---:|---:|---:|"]
    for name, r in results.items():
        lat = r["latency_ms"]
        lines.append(f"| {name} | {lat['1c']:.2f} | {lat['2a']:.2f} | {lat['2a_kde']:.1f} |")
    for columns in (S1_COLUMNS, S2_COLUMNS):
        lines += ["", "| lever | " + " | ".join(c[2] for c in columns) + " |", "|---|" + "---:|" * len(columns)]
        for name, r in results.items():
            cells = [f"{r['behaviour'][sim][key]['mean']:.3f}" for sim, key, _ in columns]
            lines.append(f"| {name} | " + " | ".join(cells) + " |")
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("mode", choices=("variants", "history", "measure"))
    ap.add_argument("commits", nargs="*")
    ap.add_argument("--out", type=Path)
    ap.add_argument("--json-overrides", default="[]")
    ap.add_argument("--float64", action="store_true")
    args = ap.parse_args(argv)
    if args.mode == "measure":
        sys.stdout.write(json.dumps(measure(json.loads(args.json_overrides), args.float64)) + "\n")
        return 0
    results = variants() if args.mode == "variants" else history(args.commits)
    if args.out:
        args.out.write_text(json.dumps(results, indent=1) + "\n")
    sys.stdout.write(tables(results) + "\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
