"""Decision-latency benchmark at the default sizes (``aif-traffic bench``).

Run it through the CLI, which starts this module in a child process with one BLAS/OpenMP
thread, so the figure is the cost of one core.  Timing is measured here and never asserted in tests.
"""

from __future__ import annotations

import dataclasses
import json
import os
import platform
import resource
import subprocess
import sys
import time
from pathlib import Path
from typing import Callable

import numpy as np

from aif_traffic.adapters import make_world
from aif_traffic.agent import ActiveInferenceAgent
from aif_traffic.kinds import KINDS, OCCLUSION
from aif_traffic.models import agent_config, make_model
from aif_traffic.scenario import load_scenario

# the safe driver's defaults (graded conflict cost, candidates, contingency policies) on sim 1c's layout, and
# on a two-site layout (four hypotheses, four branches); the occlusion_1*.toml files set the paper's profile
CONTINGENCY = ("occlusion_1c.toml", ['profile="default"'])
CONTINGENCY_LAYOUTS = {"two_sites": "layouts/two_parked_cars.toml", "short_sight": "layouts/short_van_close.toml"}
MEMORY_SCENARIOS = ("occlusion_1c.toml", "timesharing_vts.toml", "urban_bus_stop.toml")  # highway-env x2, SUMO
THREAD_VARS = ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS", "NUMEXPR_NUM_THREADS")


def scenarios_dir() -> Path:
    here = Path(__file__).resolve().parent.parent / "scenarios"
    return here if here.is_dir() else Path.cwd() / "scenarios"


def time_decisions(scenario, seed: int = 0, merge: bool = True, max_decisions: int | None = None) -> dict:
    """Drive one episode and time every ``act`` call; returns latency statistics."""
    world = make_world(scenario)
    agent = ActiveInferenceAgent(make_model(scenario), dataclasses.replace(agent_config(scenario), merge_identical=merge), seed)
    obs = world.reset(seed)
    agent.reset(obs)
    times, unique = [], []
    n = scenario.steps + 1 if max_decisions is None else min(max_decisions, scenario.steps + 1)
    try:
        for step in range(n):
            start = time.perf_counter()
            action, diag = agent.act(obs)
            times.append(time.perf_counter() - start)
            unique.append(diag.unique_particles)
            if step < n - 1:
                obs = world.step(action)
    finally:
        world.close()
    ms = np.array(times) * 1e3
    cfg = agent_config(scenario)
    steps = cfg.cem.plans * cfg.planning_particles * cfg.cem.horizon * cfg.cem.iterations
    return {
        "median_ms": round(float(np.median(ms)), 3),
        "p90_ms": round(float(np.percentile(ms, 90)), 3),
        "decisions": len(ms),
        "particle_steps": steps,
        "ns_per_particle_step": round(float(np.median(ms)) * 1e6 / steps, 3),
        "rolled_out_particles": int(np.median(unique)),
        "sizes": {"plans": cfg.cem.plans, "planning_particles": cfg.planning_particles, "horizon": cfg.cem.horizon,
                  "iterations": cfg.cem.iterations, "belief_particles": cfg.belief_particles},
    }


def bench_sections(quick: bool = False) -> list[str]:
    """The parts of :func:`run_bench` in the order it times them (its progress counts these)."""
    kinds = [model for model in KINDS if model != "traffic"]
    slow = [f"throughput, {w} worker{'s' if w > 1 else ''}" for w in (1, 2)] + [
        f"memory, {Path(f).stem}" for f in MEMORY_SCENARIOS]
    return kinds + ["contingency", "traffic"] + ([] if quick else slow)


def run_bench(quick: bool = False, progress: Callable[[int, int, str], None] | None = None) -> dict:
    """Latency per model at the defaults, for both entropy estimators, and (unless ``quick``) the
    unmerged reference that rolls out every planning particle and compares them pairwise.
    ``progress(done, total, section)`` after each of :func:`bench_sections` (and once before)."""
    sections = bench_sections(quick)
    done = 0

    def tick() -> None:
        nonlocal done
        done += 1
        if progress:
            progress(done, len(sections), sections[done - 1])

    if progress:
        progress(0, len(sections), "")
    out: dict = {}
    for model, kind in KINDS.items():  # each kind's shipped scenario, estimators and decision count
        if model == "traffic":
            continue  # timed with its road users in view below
        path = scenarios_dir() / kind.bench_scenario
        scenario = load_scenario(path)
        result = time_decisions(scenario, max_decisions=kind.bench_decisions)
        result["scenario"] = scenario.name
        result["estimator"] = scenario.planner.epistemic
        variants = {}
        for est in kind.bench_estimators:
            s = load_scenario(scenarios_dir() / (kind.bench_reference or kind.bench_scenario), [f"planner.epistemic=\"{est}\""])
            variants[est] = time_decisions(s, max_decisions=kind.bench_decisions)
            if not quick and make_model(s).deterministic:  # the pairwise reference over all planning particles
                time_decisions(s, merge=False, max_decisions=1)  # warm-up: its first call compiles a kernel
                variants[f"{est}_unmerged"] = time_decisions(s, merge=False, max_decisions=2)
        result["variants"] = {k: {"median_ms": v["median_ms"], "p90_ms": v["p90_ms"],
                                  "rolled_out_particles": v["rolled_out_particles"]} for k, v in variants.items()}
        out[model] = result
        tick()
    out["contingency"] = contingency_bench()
    tick()
    out["traffic"] = traffic_bench()
    tick()
    if not quick:
        out["throughput"] = {}
        for w in (1, 2):
            out["throughput"][f"{w}_worker{'s' if w > 1 else ''}"] = batch_throughput(w)
            tick()
        out["memory"] = {}
        for f in MEMORY_SCENARIOS:
            out["memory"][Path(f).stem] = peak_memory(scenarios_dir() / f)
            tick()
    out["machine"] = {"cpu": _cpu_model(), "python": platform.python_version(), "numpy": np.__version__,
                      "threads": {v: os.environ.get(v, "") for v in THREAD_VARS}}
    return out


def contingency_bench() -> dict:
    """Latency of the contingency planner at the user defaults: sim 1c's layout with both
    estimators, and layouts with two sites and with a short sight distance."""
    filename, overrides = CONTINGENCY
    path = scenarios_dir() / filename
    scenario = load_scenario(path, overrides)
    result = time_decisions(scenario)
    result["scenario"] = scenario.name
    result["estimator"] = scenario.planner.epistemic
    variants = {est: time_decisions(load_scenario(path, overrides + [f'planner.epistemic="{est}"']))
                for est in OCCLUSION.bench_estimators}
    variants["open_loop"] = time_decisions(load_scenario(path, overrides + ["planner.contingency=false"]))
    for name, layout in CONTINGENCY_LAYOUTS.items():
        variants[name] = time_decisions(load_scenario(scenarios_dir() / layout))
    result["variants"] = {k: {"median_ms": v["median_ms"], "p90_ms": v["p90_ms"],
                              "rolled_out_particles": v["rolled_out_particles"]} for k, v in variants.items()}
    return result


TRAFFIC = ("traffic/highway.toml", ["world.env_config={lanes_count=4, vehicles_count=50, vehicles_density=2.0}", "duration=12.0"])


TRAFFIC_ROUTES = ("traffic/roundabout.toml", "traffic/intersection.toml")  # the lane-frame worlds, timed as variants
# SUMO's traffic round the ego (issue 14): the netgenerate grid with persons, lights and turns, its first 30 s
TRAFFIC_SUMO = ("traffic/grid_sumo.toml", ["duration=30.0"])


def _traffic_decisions(scenario) -> tuple[np.ndarray, list, list, np.ndarray]:
    """Every decision of one seed-0 episode timed [ms], with the road users tracked and in view at
    each, and every world step timed [ms] (the simulator's step and the world's sensing)."""
    world = make_world(scenario)
    agent = ActiveInferenceAgent(make_model(scenario), agent_config(scenario), 0)
    obs = world.reset(0)
    agent.reset(obs)
    times, users, in_view, steps = [], [], [], []
    try:
        for step in range(scenario.steps + 1):
            start = time.perf_counter()
            action, diag = agent.act(obs)
            times.append(time.perf_counter() - start)
            users.append(diag.belief.get("road_users", 0.0))
            in_view.append(len(obs.road_users))
            if step < scenario.steps:
                start = time.perf_counter()
                obs = world.step(action)
                steps.append(time.perf_counter() - start)
    finally:
        world.close()
    return np.array(times) * 1e3, users, in_view, np.array(steps) * 1e3


def traffic_bench() -> dict:
    """Latency of the traffic model in dense highway-v0 traffic (50 cars at density 2, 4 lanes, 12 s): every decision
    timed, with the number of road users the driver tracks at it; and, as variants, in the lane
    frames of roundabout-v0 and intersection-v0 at their defaults."""
    filename, overrides = TRAFFIC
    scenario = load_scenario(scenarios_dir() / filename, overrides)
    ms, users, in_view, _ = _traffic_decisions(scenario)
    ten = ms[np.array(in_view) >= 10]
    cfg = agent_config(scenario)
    steps = cfg.cem.plans * cfg.planning_particles * cfg.cem.horizon * cfg.cem.iterations
    return {"scenario": scenario.name, "estimator": scenario.planner.epistemic,
            "median_ms": round(float(np.median(ms)), 3), "p90_ms": round(float(np.percentile(ms, 90)), 3),
            "decisions": len(ms), "road_users_in_view_median": float(np.median(in_view)),
            "tracked_median": float(np.median(users)),
            "median_ms_with_10_in_view": round(float(np.median(ten)), 3) if ten.size else None,
            "decisions_with_10_in_view": int(ten.size),
            "particle_steps": steps, "ns_per_particle_step": round(float(np.median(ms)) * 1e6 / steps, 3),
            "rolled_out_particles": 2,
            "sizes": {"plans": cfg.cem.plans, "planning_particles": cfg.planning_particles, "horizon": cfg.cem.horizon,
                      "iterations": cfg.cem.iterations, "belief_particles": cfg.belief_particles},
            "variants": {**{Path(f).stem: _variant(load_scenario(scenarios_dir() / f)) for f in TRAFFIC_ROUTES},
                         Path(TRAFFIC_SUMO[0]).stem: _variant(load_scenario(scenarios_dir() / TRAFFIC_SUMO[0],
                                                                           TRAFFIC_SUMO[1]))}}


def _variant(scenario) -> dict:
    """A traffic world's decisions (all, and those with 10 or more road users in view) and world steps [ms]."""
    ms, _, in_view, steps = _traffic_decisions(scenario)
    ten = ms[np.array(in_view) >= 10]
    return {"median_ms": round(float(np.median(ms)), 3), "p90_ms": round(float(np.percentile(ms, 90)), 3),
            "median_ms_with_10_in_view": round(float(np.median(ten)), 3) if ten.size else None,
            "decisions_with_10_in_view": int(ten.size), "road_users_in_view_median": float(np.median(in_view)),
            "world_step_median_ms": round(float(np.median(steps)), 3), "world_step_p90_ms": round(float(np.percentile(steps, 90)), 3),
            "rolled_out_particles": 2}


def batch_throughput(workers: int, seeds: int = 6) -> dict:
    """Runs per minute of a batch of Scenario 1 runs (1a and 1c, ``seeds`` seeds each) on ``workers``
    processes, written to a temporary folder."""
    import tempfile

    from aif_traffic.batch import expand, run_batch

    files = [str(scenarios_dir() / f) for f in ("occlusion_1a.toml", "occlusion_1c.toml")]
    with tempfile.TemporaryDirectory() as tmp:
        specs = expand(files, list(range(seeds)), [], tmp)
        start = time.perf_counter()
        result = run_batch(specs, tmp, workers=workers)
        seconds = time.perf_counter() - start
    return {"runs": len(result.records), "seconds": round(seconds, 2), "runs_per_minute": round(60.0 * len(result.records) / seconds, 1)}


def peak_memory(path: Path, seed: int = 0) -> dict:
    """Peak resident memory of one whole run (world, agent and CSV rows) in a fresh process."""
    proc = subprocess.run([sys.executable, "-m", "aif_traffic.bench", "--memory", str(path), str(seed)],
                          capture_output=True, text=True, check=True)
    result = json.loads(proc.stdout)
    return {"peak_rss_mb": result["peak_rss_mb"], "steps": result["steps"], "backend": result["backend"]}


def _memory_main(path: str, seed: str) -> dict:
    from aif_traffic.runner import run_scenario

    scenario = load_scenario(path)
    traj = run_scenario(scenario, seed=int(seed))
    return {"peak_rss_mb": round(_peak_rss_kib() / 1024.0, 1), "steps": len(traj.rows), "backend": traj.backend}


def _peak_rss_kib() -> int:
    """This process's peak resident set [KiB]: VmHWM where /proc exists (ru_maxrss would also count
    the parent's resident memory at the fork that started this process), else ru_maxrss."""
    status = Path("/proc/self/status")
    lines = status.read_text().splitlines() if status.exists() else []
    for line in lines:
        if line.startswith("VmHWM:"):
            return int(line.split()[1])
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss


def _cpu_model() -> str:
    try:
        lines = Path("/proc/cpuinfo").read_text().splitlines()
    except OSError:
        lines = []
    for line in lines:
        if line.startswith("model name"):
            return line.split(":", 1)[1].strip()
    return platform.processor() or platform.machine()


PROGRESS_PREFIX = "aif-traffic-bench-progress "  # a stderr line of the child: "<prefix><done> <total> <section>"


def _report_progress(done: int, total: int, section: str) -> None:
    """The child's progress, one stderr line per section, for ``aif-traffic bench`` to draw."""
    sys.stderr.write(f"{PROGRESS_PREFIX}{done} {total} {section}\n")
    sys.stderr.flush()


if __name__ == "__main__":
    if "--memory" in sys.argv:
        i = sys.argv.index("--memory")
        sys.stdout.write(json.dumps(_memory_main(sys.argv[i + 1], sys.argv[i + 2])) + "\n")
    else:
        sys.stdout.write(json.dumps(run_bench(quick="--quick" in sys.argv, progress=_report_progress), indent=2) + "\n")
