"""Traffic lights in the occlusion model (Scenario 1 on SUMO): a red or amber stop line ahead is a
line the ego's front stays behind, by the traffic model's rule; green costs nothing (no simulator)."""

import numpy as np
import pytest

from aif_traffic.models import OcclusionModel, make_agent
from aif_traffic.models.occlusion import STOP_MARGIN
from aif_traffic.records import Observation
from aif_traffic.scenario import DT, EGO_LENGTH, load_scenario

LINE = 80.0  # [m] road x of the stop line
OVERRIDES = ["world.occluders=[]", "world.pedestrian_sites[0].x=400.0", "ego.x=40.0", "duration=20.0"]


def _observe(x: float, v: float, state: float | None, t: float = 0.0) -> Observation:
    lines = np.zeros((0, 2)) if state is None else np.array([[LINE, state]])
    return Observation(t=t, x=x, y=0.0, heading=0.0, speed=v, vx=v, vy=0.0, ax=0.0, ay=0.0,
                       ped_observed=np.array([False]), ped_present=np.array([False]),
                       ped_position=np.full((1, 2), np.nan), stop_lines=lines)


@pytest.fixture(params=["default", "paper"])
def scenario(request, scenarios_dir):
    sets = OVERRIDES + ([] if request.param == "default" else ['profile="paper"'])
    return load_scenario(scenarios_dir / "occlusion_bus_stop_turn_sumo.toml", sets)


def _line(model: OcclusionModel, x: float, v: float, state: float | None) -> float:
    model.condition(model.initial_particles(4, np.random.default_rng(0)), _observe(x, v, state))
    return model.stop_line


def test_which_lines_stop_the_ego(scenario):
    """Red: its front stays STOP_MARGIN behind the line (the line itself once nearer); amber only
    while it can stop at half the braking bound; not a red it cannot stop for at the bound, one
    it has passed, or green."""
    model = OcclusionModel(scenario)
    front = lambda x: x + EGO_LENGTH / 2.0  # noqa: E731
    assert _line(model, 40.0, 10.0, 1.0) == LINE - STOP_MARGIN
    assert _line(model, 40.0, 10.0, 0.0) == np.inf and _line(model, 40.0, 10.0, None) == np.inf
    assert _line(model, 40.0, 10.0, 0.5) == LINE - STOP_MARGIN  # 37.5 m: 10 m/s stops in 16.7 m at 3 m/s^2
    assert _line(model, 70.0, 10.0, 0.5) == np.inf  # 7.5 m: it goes on
    assert _line(model, 73.0, 13.0, 1.0) == np.inf  # 4.5 m at 13 m/s: committed (14.1 m at 6 m/s^2)
    assert _line(model, LINE - EGO_LENGTH / 2.0 - 0.5, 0.0, 1.0) == LINE  # standing within the margin
    assert _line(model, LINE - EGO_LENGTH / 2.0 + 0.1, 0.0, 1.0) == np.inf  # its front is over
    assert front(40.0) < LINE


def test_a_plan_that_passes_a_red_line_pays_a_conflict_and_one_that_stops_pays_nothing(scenario):
    model = OcclusionModel(scenario)
    particles = model.initial_particles(8, np.random.default_rng(0))
    h = int(round(scenario.planner.horizon / DT))
    hold = np.zeros((h, 2))
    stop = np.stack([model.stop_profile(10.0, LINE - STOP_MARGIN - EGO_LENGTH / 2.0 - 40.0, h), np.zeros(h)], -1)
    plans = np.stack([hold, stop])
    model.condition(particles, _observe(40.0, 10.0, 0.0))
    green = model.rollout(particles, plans, None).log_preference.sum(axis=-1)
    model.condition(particles, _observe(40.0, 10.0, 1.0))
    red = model.rollout(particles, plans, None).log_preference.sum(axis=-1)
    np.testing.assert_array_equal(red[1], green[1])  # stopping before the line: the same as at green
    cost = green[0] - red[0]  # passing it at 10 m/s (the horizon's 40 m reach it at 3.5 s)
    assert np.all(cost > 0.4 * -scenario.preferences.conflict)
    assert np.all(red[1] > red[0]) and np.all(green[0] > green[1])


def test_the_driver_stops_before_a_red_line_and_goes_on_green(scenario):
    """From 27.5 m before the line at 10 m/s (the ego's point mass integrated by hand): red for
    10 s, then green: the front comes to rest behind the line, within 1.5 m of it, and after the
    green the ego drives over it and picks up speed again."""
    agent = make_agent(scenario, 0)
    x, v = 50.0, 10.0
    agent.reset(_observe(x, v, 1.0))
    fronts, speeds = [], []
    for step in range(80):
        t = step * DT
        action, _ = agent.act(_observe(x, v, 1.0 if t < 10.0 else 0.0, t))
        v_new = max(v + action.acceleration * DT, 0.0)
        x, v = x + 0.5 * (v + v_new) * DT, v_new
        fronts.append(x + EGO_LENGTH / 2.0)
        speeds.append(v)
    fronts, speeds = np.array(fronts), np.array(speeds)
    red = np.arange(80) * DT < 10.0 - DT  # steps taken while it was red
    assert fronts[red].max() <= LINE and fronts[red].max() >= LINE - 1.5
    assert speeds[red][-5:].max() < 0.01  # standing at the line
    assert fronts[-1] > LINE + 5.0 and speeds[-1] > 3.0
