"""Baseline: highway-env's own drivers as the ego, in highway-env's own environments.

Measures how often highway-env's built-in drivers crash when they drive the ego, so that the AIF
ego can be compared with them in the same scenes.  Environments (all created with
``gymnasium.make(id, render_mode="rgb_array", config=...)`` and ``reset(seed=seed)``):

* ``highway-v0`` with 3 lanes, 20 other vehicles, 20 s, policy 5 Hz, simulation 15 Hz;
* ``merge-v0``, ``two-way-v0``, ``roundabout-v0``, ``intersection-v0`` at their defaults except
  12 s and policy 5 Hz (each keeps its own simulation frequency, 15 Hz for all four).

Ego drivers (the env's ego vehicle is replaced right after ``reset``, in ``road.vehicles`` and
as the env's controlled vehicle):

* ``idm``: ``highway_env.vehicle.behavior.IDMVehicle.create_from(ego)`` -- IDM longitudinal
  control plus MOBIL lane changes, exactly like the other traffic; it inherits the ego's position,
  heading, speed, target lane, target speed and planned route (roundabout-v0 and intersection-v0
  plan the ego's route to a destination with ``plan_route_to``).
* ``constant``: ``highway_env.vehicle.controller.ControlledVehicle.create_from(ego)`` with
  ``target_speed`` set to the ego's initial speed -- it holds that speed and follows its lane
  (and its planned route at junctions) with highway-env's own lane-keeping steering, ignoring
  every other vehicle.

No action is ever given: each policy step mirrors ``AbstractEnv.step`` without the action,
observation and reward (``time += 1/policy_frequency``, then ``_simulate(None)``, which runs
``simulation_frequency // policy_frequency`` frames of ``road.act(); road.step(dt)`` and advances
``steps``; intersection-v0 additionally removes vehicles that left and spawns new ones, as its
``step`` does).  A run stops at the first step at which the ego is crashed, when the env itself
would terminate (intersection-v0: ego has arrived; merge-v0: ego passed x = 370 m) or when
``time`` reaches ``duration`` (checked here: merge-v0 and two-way-v0 never truncate by
themselves).  Per run: crashed, crash time (resolution one policy step, 0.2 s), the collision
partner, mean ego speed (sampled after every policy step, up to the crash) and the
distance travelled.

    .venv/bin/python benchmarks/traffic_baseline.py --seeds 10          # markdown table
    .venv/bin/python benchmarks/traffic_baseline.py --seeds 10 --json   # raw per-run records

Deterministic: each run uses a fresh env seeded with its seed, and the IDM class parameters that
intersection-v0 overwrites globally (``IDMVehicle.DISTANCE_WANTED`` etc.) are restored before
every run (``adapters.highway_classes.restore_vehicle_classes``, as the worlds do), so the results do not depend on the order of the runs.
"""

from __future__ import annotations

import argparse
import json
import time
from typing import Any

import gymnasium
import highway_env  # noqa: F401  (registers the environments)
import numpy as np
from highway_env import utils
from highway_env.envs.intersection_env import IntersectionEnv
from highway_env.vehicle.behavior import IDMVehicle
from highway_env.vehicle.controller import ControlledVehicle

from aif_traffic.adapters.highway_classes import restore_vehicle_classes

SHORT = {"duration": 12, "policy_frequency": 5}
ENVS: dict[str, dict[str, Any]] = {
    "highway-v0": {
        "lanes_count": 3,
        "vehicles_count": 20,
        "duration": 20,
        "policy_frequency": 5,
        "simulation_frequency": 15,
    },
    "merge-v0": dict(SHORT),
    "two-way-v0": dict(SHORT),
    "roundabout-v0": dict(SHORT),
    "intersection-v0": dict(SHORT),
}
DRIVERS = ("idm", "constant")

def replace_ego(base, driver: str):
    """Replace the env's controlled vehicle by a self-driving vehicle of kind ``driver``.

    The new vehicle takes the old one's place in ``road.vehicles`` (same index) and becomes
    ``base.vehicle`` / ``base.controlled_vehicles``.  Returns the new ego.
    """
    old = base.vehicle
    if driver == "idm":
        ego = IDMVehicle.create_from(old)  # copies position, heading, speed, targets, route
    elif driver == "constant":
        ego = ControlledVehicle.create_from(old)
        ego.target_speed = float(old.speed)
    else:
        raise ValueError(f"unknown driver {driver!r}")
    if old.route:
        # create_from shares the list object; give the new ego its own copy of the route.
        ego.route = list(old.route)
    vehicles = base.road.vehicles
    vehicles[vehicles.index(old)] = ego
    base.controlled_vehicles = [ego] + [v for v in base.controlled_vehicles if v is not old]
    return ego


def policy_step(base) -> None:
    """Advance the env by one policy step with no ego action, as ``AbstractEnv.step`` would."""
    base.time += 1 / base.config["policy_frequency"]
    base._simulate(None)  # all frames of the step; also advances base.steps
    if isinstance(base, IntersectionEnv):  # what IntersectionEnv.step adds
        base._clear_vehicles()
        base._spawn_vehicle(spawn_probability=base.config["spawn_probability"])


def _describe(base, ego, other) -> dict:
    """A short description of the vehicle or object ``other`` relative to ``ego``."""
    rel = np.asarray(other.position, float) - np.asarray(ego.position, float)
    c, s = np.cos(ego.heading), np.sin(ego.heading)
    return {
        "type": type(other).__name__,
        "index": base.road.vehicles.index(other) if other in base.road.vehicles else None,
        "lane": list(getattr(other, "lane_index", None) or []) or None,
        "speed": round(float(getattr(other, "speed", 0.0)), 2),
        "longitudinal": round(float(c * rel[0] + s * rel[1]), 2),  # + ahead of the ego
        "lateral": round(float(-s * rel[0] + c * rel[1]), 2),  # + to the ego's left (y down)
    }


def collision_partner(base, ego, crashed_before: set[int]) -> dict | None:
    """Find what the ego collided with during the last policy step.

    Candidates are the vehicles that became ``crashed`` during the step (highway-env sets the
    flag on both parties), or, if there is none (the partner had crashed earlier, or is an
    object), every other vehicle and object.  Among the candidates the one whose polygon
    overlaps the ego's, or would overlap it within one frame at constant velocity (highway-env's
    own test), is chosen; else the nearest.  ``None`` if there is nothing on the road.
    """
    dt = 1 / base.config["simulation_frequency"]
    others = [v for v in base.road.vehicles if v is not ego]
    candidates = [v for v in others if v.crashed and id(v) not in crashed_before]
    if not candidates:
        candidates = others + list(base.road.objects)
    if not candidates:
        return None
    touching = []
    for other in candidates:
        intersecting, will_intersect, _ = utils.are_polygons_intersecting(
            ego.polygon(), other.polygon(), ego.velocity * dt, other.velocity * dt
        )
        if intersecting or will_intersect:
            touching.append(other)
    pool = touching or candidates
    partner = min(pool, key=lambda v: float(np.linalg.norm(v.position - ego.position)))
    record = _describe(base, ego, partner)
    record["overlap"] = bool(touching)
    return record


def run(env_id: str, driver: str, seed: int) -> dict:
    """One run of ``driver`` as the ego in ``env_id`` with ``seed``; returns its record."""
    restore_vehicle_classes()  # intersection-v0's class-wide IDM settings do not carry over
    t0 = time.perf_counter()
    env = gymnasium.make(env_id, render_mode="rgb_array", config=ENVS[env_id])
    try:
        env.reset(seed=seed)
        base = env.unwrapped
        ego = replace_ego(base, driver)
        duration = base.config["duration"]
        speeds: list[float] = []
        distance = 0.0
        crash_time = partner = None
        end = "duration"
        while base.time < duration - 1e-9:
            crashed_before = {id(v) for v in base.road.vehicles if v.crashed}
            before = np.array(ego.position, float)
            policy_step(base)
            distance += float(np.linalg.norm(np.asarray(ego.position, float) - before))
            speeds.append(float(ego.speed))
            if ego.crashed:
                crash_time = round(float(base.time), 3)
                partner = collision_partner(base, ego, crashed_before)
                end = "crash"
                break
            if base._is_terminated():
                end = "terminated"
                break
        return {
            "env": env_id,
            "driver": driver,
            "seed": seed,
            "crashed": crash_time is not None,
            "crash_time": crash_time,
            "partner": partner,
            "end": end,
            "time": round(float(base.time), 3),
            "steps": int(base.steps),
            "mean_speed": float(np.mean(speeds)) if speeds else float(ego.speed),
            "distance": distance,
            "policy_frequency": base.config["policy_frequency"],
            "simulation_frequency": base.config["simulation_frequency"],
            "wall_time": time.perf_counter() - t0,
        }
    finally:
        env.close()


def summarise(records: list[dict]) -> list[dict]:
    """Aggregate per (env, driver): collisions, mean speed, mean time to crash, wall time."""
    rows = []
    for env_id in ENVS:
        for driver in DRIVERS:
            rs = [r for r in records if r["env"] == env_id and r["driver"] == driver]
            if not rs:
                continue
            crashes = [r["crash_time"] for r in rs if r["crashed"]]
            rows.append(
                {
                    "env": env_id,
                    "driver": driver,
                    "collisions": len(crashes),
                    "runs": len(rs),
                    "mean_speed": float(np.mean([r["mean_speed"] for r in rs])),
                    "mean_distance": float(np.mean([r["distance"] for r in rs])),
                    "mean_crash_time": float(np.mean(crashes)) if crashes else None,
                    "wall_time": float(np.mean([r["wall_time"] for r in rs])),
                }
            )
    return rows


def markdown(rows: list[dict]) -> str:
    """The summary rows as a markdown table."""
    lines = [
        "| env | driver | collisions / N | mean speed [m/s] | mean distance [m] "
        "| mean time to crash [s] | wall time per run [s] |",
        "|---|---|---|---|---|---|---|",
    ]
    for r in rows:
        ttc = "-" if r["mean_crash_time"] is None else f"{r['mean_crash_time']:.1f}"
        lines.append(
            f"| {r['env']} | {r['driver']} | {r['collisions']} / {r['runs']} "
            f"| {r['mean_speed']:.1f} | {r['mean_distance']:.0f} | {ttc} | {r['wall_time']:.2f} |"
        )
    return "\n".join(lines)


def main() -> None:
    """Run every env x driver x seed and print the table (or the raw records with --json)."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", type=int, default=10, help="seeds 0..N-1 (default 10)")
    parser.add_argument("--json", action="store_true", help="print the raw per-run records")
    parser.add_argument("--envs", nargs="+", choices=list(ENVS), default=list(ENVS))
    parser.add_argument("--drivers", nargs="+", choices=DRIVERS, default=list(DRIVERS))
    args = parser.parse_args()
    records = [
        run(env_id, driver, seed)
        for env_id in args.envs
        for driver in args.drivers
        for seed in range(args.seeds)
    ]
    if args.json:
        print(json.dumps(records, indent=1))
    else:
        print(markdown(summarise(records)))


if __name__ == "__main__":
    main()
