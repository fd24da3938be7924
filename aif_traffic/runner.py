"""Run one episode: a world and a driver stepped together at 5 Hz → a :class:`Trajectory`."""

from __future__ import annotations

import importlib.metadata
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from aif_traffic import io
from aif_traffic.agent import ActiveInferenceAgent
from aif_traffic.finite import check_step
from aif_traffic.metrics import summary_metrics
from aif_traffic.provenance import versions
from aif_traffic.kinds import BASE_TRUTH, kind_of
from aif_traffic.records import GroundTruth, Observation
from aif_traffic.scenario import Scenario

BASE_COLUMNS = [
    "step", "t", "x", "y", "heading", "speed", "vx", "vy", "ax", "ay", "steering", "steering_rate", "gaze",
    "ped_observed", "p_pedestrian", "y_std", "conflict", "lane_exit", "pragmatic", "epistemic", "efe",
]


def columns_for(scenario: Scenario, backend: str | None = None) -> list[str]:
    """The CSV header of a scenario on ``backend`` (default: its ``world.backend``): the fixed
    columns, per-site ones when there are several sites, ``ped_gap`` (the true shortest distance
    between the ego's body and the body of the nearest pedestrian still in its path [m]),
    ``collision`` (1 from the first contact of the ego's body with anything solid in the true
    world, pedestrians included), ``y_mean`` (the belief's mean lateral position, next to
    ``y_std``), ``contact_speed`` (the ego's speed at that first contact [m/s], empty before it
    and without one) and the kind's own truth columns on that backend
    (:meth:`~aif_traffic.kinds.ModelKind.truth_columns_on`: e.g. ``lead_gap``, ``red_light``)."""
    cols = list(BASE_COLUMNS)
    n = len(scenario.world.pedestrian_sites)
    if n > 1:
        cols += [f"ped_observed_{k}" for k in range(n)] + [f"p_pedestrian_{k}" for k in range(n)]
    truth = kind_of(scenario.model).truth_columns_on(backend or scenario.world.backend)
    extra = [c for c in truth if c not in BASE_TRUTH]
    return cols + ["ped_gap", "collision", "y_mean", "contact_speed"] + extra


ROAD_USER_COLUMNS = ["step", "t", "id", "kind", "x", "y", "heading", "vx", "vy", "length", "width", "seen"]


def road_users_path(csv_path: str | Path) -> Path:
    """``<stem>.road_users.csv`` beside a trajectory CSV ``<stem>.csv``."""
    csv_path = Path(csv_path)
    return csv_path.with_name(csv_path.stem + ".road_users.csv")


def road_user_rows(step: int, obs: Observation, users) -> list[dict[str, Any]]:
    """The road-users CSV rows of one step: each user in sensor range (``users``, true poses in
    the road frame: x, y [m], heading [rad], vx, vy [m/s], length, width [m]) with ``seen`` 1 when
    it is among the driver's ``obs.road_users`` that step."""
    seen = {u.id for u in obs.road_users}
    return [{"step": step, "t": obs.t, "id": u.id, "kind": u.kind, "x": u.x, "y": u.y, "heading": u.heading,
             "vx": u.vx, "vy": u.vy, "length": u.length, "width": u.width, "seen": u.id in seen} for u in users]


@dataclass
class Trajectory:
    """Rows of one run (one per 0.2 s step) with its scenario, seed, backend and summary."""

    scenario: Scenario
    seed: int
    backend: str
    columns: list[str]
    rows: list[dict[str, Any]] = field(default_factory=list)
    metrics: dict[str, float] = field(default_factory=dict)
    timing: dict[str, float] = field(default_factory=dict)
    simulator: str = ""
    road_users: list[dict[str, Any]] | None = None  # rows of ROAD_USER_COLUMNS (worlds with road users)
    road: list[dict] | None = None  # lane centre lines, TrafficWorld.lane_lines() (sidecar key "road")

    def column(self, name: str) -> np.ndarray:
        return np.array([np.nan if r.get(name) is None else float(r[name]) for r in self.rows])

    def csv_text(self) -> str:
        return io.csv_text(self.columns, self.rows)

    def road_users_csv_text(self) -> str | None:
        """The road-users CSV (one row per step and road user in sensor range), None without."""
        return None if self.road_users is None else io.csv_text(ROAD_USER_COLUMNS, self.road_users)

    def sidecar(self) -> dict:
        side = {
            "scenario": self.scenario.to_dict(),
            "scenario_file": self.scenario.source,
            "seed": self.seed,
            "backend": self.backend,
            "simulator": self.simulator,
            "package_version": importlib.metadata.version("aif_traffic"),
            "versions": versions(),
            "metrics": self.metrics,
            "timing": self.timing,
        }
        if self.road is not None:
            side["road"] = self.road
        return side

    def to_csv(self, path: str | Path) -> Path:
        """Write the CSV, the road-users CSV when the run has one (:func:`road_users_path`) and the
        JSON sidecar (same stem, last), each atomically; returns the CSV path."""
        path = Path(path)
        io.atomic_write_text(path, self.csv_text())
        users = self.road_users_csv_text()
        if users is not None:
            io.atomic_write_text(road_users_path(path), users)
        io.write_json(path.with_suffix(".json"), self.sidecar())
        return path

    def to_pandas(self):
        import pandas as pd  # optional

        return pd.DataFrame(self.rows, columns=self.columns)


TRUTH_COLUMNS = BASE_TRUTH  # the CSV's true-world columns every kind has (a kind may add more)


def _row(step: int, obs: Observation, diag, truth: GroundTruth, n_sites: int,
         truth_columns: tuple[str, ...]) -> dict[str, Any]:
    """One CSV row: the true world (kinematics, events: ``truth_columns`` of it), what the driver
    saw of the sites, its belief and the selected policy's values."""
    row: dict[str, Any] = {"step": step, "t": obs.t}
    truth_row = truth.as_dict()
    row.update({k: truth_row[k] for k in truth_columns})
    row.update({
        "ped_observed": bool(np.all(obs.ped_observed)) if n_sites else None,
        "p_pedestrian": diag.belief.get("p_pedestrian"), "y_std": diag.belief.get("y_std"),
        "y_mean": diag.belief.get("y_mean"),
        "pragmatic": diag.pragmatic, "epistemic": diag.epistemic, "efe": diag.efe,
    })
    if n_sites > 1:
        for k in range(n_sites):
            row[f"ped_observed_{k}"] = bool(obs.ped_observed[k])
            row[f"p_pedestrian_{k}"] = diag.belief.get(f"p_pedestrian_{k}")
    return row


def run_episode(world, agent: ActiveInferenceAgent, scenario: Scenario | None = None, seed: int | None = None,
                observer=None) -> Trajectory:
    """Step ``world`` and ``agent`` for the scenario's duration; one row per 0.2 s step.

    Row k holds the world at t = 0.2 k, the belief after taking in that observation and the policy
    selected from it (whose first action moves the world to row k + 1).
    ``observer(world)``, if given, is called after the reset and after every step (frames).
    ``scenario`` defaults to the world's; ``seed`` to the agent's.  A world with road users
    (``road_users_truth()``, ``lane_lines()``: :class:`~aif_traffic.adapters.highway_traffic.TrafficWorld`)
    also fills :attr:`Trajectory.road_users` at every step and :attr:`Trajectory.road` once.
    """
    scenario = world.scenario if scenario is None else scenario
    seed = agent.seed if seed is None else seed
    n_sites = len(scenario.world.pedestrian_sites)
    traj = Trajectory(scenario, seed, world.backend, columns_for(scenario, world.backend), simulator=world.version())
    truth_columns = kind_of(scenario.model).truth_columns_on(world.backend)
    obs = world.reset(seed)
    users = getattr(world, "road_users_truth", None)
    if users is not None:
        traj.road_users, traj.road = [], world.lane_lines()
    agent.reset(obs)
    if observer is not None:
        observer(world)
    decide, simulate = [], []
    for step in range(scenario.steps + 1):
        start = time.perf_counter()
        action, diag = agent.act(obs)
        decide.append(time.perf_counter() - start)
        truth = world.ground_truth()
        check_step(step, obs.t, action, diag, truth)  # a NaN or inf stops the run, naming the step
        traj.rows.append(_row(step, obs, diag, truth, n_sites, truth_columns))
        if users is not None:
            traj.road_users += road_user_rows(step, obs, users())
        if step < scenario.steps:
            start = time.perf_counter()
            obs = world.step(action)
            simulate.append(time.perf_counter() - start)
            if observer is not None:
                observer(world)
    traj.metrics = summary_metrics(traj.rows, scenario)
    ms, sim_ms = np.array(decide) * 1e3, np.array(simulate or [0.0]) * 1e3
    traj.timing = {"decision_median_ms": float(np.median(ms)), "decision_p90_ms": float(np.percentile(ms, 90)),
                   "decisions": len(ms), "world_step_median_ms": float(np.median(sim_ms)),
                   "world_step_p90_ms": float(np.percentile(sim_ms, 90))}
    return traj


def run_scenario(scenario: Scenario, seed: int | None = None, backend: str | None = None, sumo_run=None) -> Trajectory:
    """Make the world and the agent of a scenario and run one episode (``sumo_run``: a SUMO
    world's output folder, ``--fcd``, ``--gui``: :class:`~aif_traffic.adapters.sumo_options.SumoRun`)."""
    from aif_traffic.adapters import make_world
    from aif_traffic.models import make_agent

    seed = scenario.seed if seed is None else seed
    world = make_world(scenario, backend, sumo_run=sumo_run)
    if scenario.world.pedestrian_sites_from_crossings:  # the sites the world took from the net's crossings
        scenario = world.scenario
    try:
        if scenario.world.occluders_from_simulation:  # the driver's copy of the scene, read at the start
            world.reset(seed)
            scenario = with_occluders(scenario, world.occluder_boxes())
        return run_episode(world, make_agent(scenario, seed), scenario, seed)
    finally:
        world.close()


def with_occluders(scenario: Scenario, boxes: np.ndarray) -> Scenario:
    """The scenario with its occluders set to ``boxes`` (B, 5) in the road frame."""
    import dataclasses

    from aif_traffic.scenario import Occluder

    occluders = [Occluder(float(x), float(y), float(ln), float(wd), float(hd)) for x, y, ln, wd, hd in boxes]
    return dataclasses.replace(scenario, world=dataclasses.replace(scenario.world, occluders=occluders))


def output_path(out_dir: str | Path, scenario: Scenario, backend: str, seed: int) -> Path:
    """``DIR/<scenario>/<backend>/seed<k>.csv``, refused when it would resolve outside ``DIR``."""
    return io.path_under(out_dir, Path(scenario.name) / backend / f"seed{seed}.csv")
