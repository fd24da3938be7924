"""The paper's Scenario 2 claims on highway-env (30 s runs; seeds 0-2 by default, 0-4 with -m slow)."""

import numpy as np
import pytest

from aif_traffic.adapters import make_world
from aif_traffic.models import make_agent
from aif_traffic.scenario import load_scenario

FAST_SEEDS = range(3)


def mean_metric(runs, name, metric, seeds):
    return float(np.mean([runs(f"timesharing_{name}.toml", s).metrics[metric] for s in seeds]))


def glance_runs(gaze):
    """(start, end) step indices of each run of off-road steps."""
    runs, start = [], None
    for i, g in enumerate(gaze):
        if g < 0.5 and start is None:
            start = i
        elif g >= 0.5 and start is not None:
            runs.append((start, i))
            start = None
    return runs, start


@pytest.mark.parametrize("seed", FAST_SEEDS)
def test_time_sharing_emerges_at_the_paper_defaults(runs, seed):
    traj = runs("timesharing_vts.toml", seed)
    gaze, y_std = traj.column("gaze"), traj.column("y_std")
    glances, unfinished = glance_runs(gaze)
    assert len(glances) >= 5  # several off-road glances, each ended by an on-road glance
    for start, end in glances:
        assert np.all(np.diff(y_std[start:end]) >= 0.0)  # the lateral belief spreads off road
        assert y_std[end] == 0.0  # and an on-road glance resets it
        assert y_std[end - 1] > 0.0
    assert traj.metrics["lane_exits"] == 0
    assert 0.5 < traj.metrics["mean_offroad_glance"] < 4.0


def test_baseline_never_looks_away(runs):
    traj = runs("timesharing_baseline.toml", 0)
    assert np.all(traj.column("gaze") == 1.0) and np.all(traj.column("y_std") == 0.0)


def test_vts_worsens_vehicle_control(runs):
    """Sim 2a: visual time sharing raises SDLP and steering reversals and lowers speed."""
    for metric, sign in (("sdlp", 1), ("steering_reversals", 1), ("mean_speed", -1)):
        vts, base = (mean_metric(runs, n, metric, FAST_SEEDS) for n in ("vts", "baseline"))
        assert sign * (vts - base) > 0, metric


def test_narrow_lane_shortens_glances_and_slows(runs):
    """Sim 2b: 2.5 m vs 3 m: shorter and more frequent off-road glances, lower speed."""
    narrow = {m: mean_metric(runs, "narrow", m, FAST_SEEDS) for m in ("mean_offroad_glance", "offroad_glances", "mean_speed")}
    wide = {m: mean_metric(runs, "vts", m, FAST_SEEDS) for m in narrow}
    assert narrow["mean_offroad_glance"] < wide["mean_offroad_glance"]
    assert narrow["offroad_glances"] > wide["offroad_glances"]
    assert narrow["mean_speed"] < wide["mean_speed"]


def test_glance_tradeoff_crossover_moves_to_a_larger_std(scenarios_dir):
    """Fig. 10: with a stronger motivation to look away (-10) more uncertainty is needed to look back."""
    from aif_traffic.tradeoff import tradeoffs

    low, high = tradeoffs(scenarios_dir / "timesharing_vts.toml", steps=30)
    assert np.isfinite(low.crossover) and np.isfinite(high.crossover)
    assert high.crossover > 2 * low.crossover
    assert np.all(low.epistemic[:, 0] == 0.0)  # looking away carries no information
    assert low.epistemic[-1, 1] > low.epistemic[0, 1]  # looking at the road carries more, the wider the belief
    # the time-sharing defaults (a predicted belief: looking now against one step later, over the horizon)
    low, high = tradeoffs(scenarios_dir / "timesharing_glance.toml", steps=30)
    assert np.isfinite(low.crossover) and np.isfinite(high.crossover)
    assert high.crossover > low.crossover


def test_heatmap_trends(runs):
    """Fig. 13: a lower on-road preference lengthens off-road glances; it costs speed only where
    the speed preference's precision is low."""
    cell = lambda g, sd: runs("timesharing_vts.toml", 0, (f"preferences.gaze_on_road={g}",  # noqa: E731
                                                         f"preferences.speed={{ mean = 10.0, std = {sd} }}")).metrics
    for sd in (0.5, 2.0):
        assert cell(-10.0, sd)["mean_offroad_glance"] > cell(-5.0, sd)["mean_offroad_glance"]
    drop_precise = cell(-5.0, 0.5)["mean_speed"] - cell(-10.0, 0.5)["mean_speed"]
    drop_loose = cell(-5.0, 2.0)["mean_speed"] - cell(-10.0, 2.0)["mean_speed"]
    assert drop_loose > 2 * drop_precise and drop_loose > 1.0


def test_gaze_mask_contract(scenarios_dir):
    """While off road the observation carries no x, y, θ and the belief's lateral std never shrinks."""
    scenario = load_scenario(scenarios_dir / "timesharing_vts.toml", ["duration=6.0"])
    world, agent = make_world(scenario), make_agent(scenario, 0)
    obs = world.reset(0)
    agent.reset(obs)
    prev_std, off_steps = 0.0, 0
    for _ in range(scenario.steps):
        action, diag = agent.act(obs)
        if obs.gaze == 0:
            off_steps += 1
            assert np.isnan([obs.x, obs.y, obs.heading]).all()
            assert diag.belief["y_std"] >= prev_std
        else:
            assert np.isfinite([obs.x, obs.y, obs.heading]).all() and diag.belief["y_std"] == 0.0
        prev_std = diag.belief["y_std"]
        obs = world.step(action)
    world.close()
    assert off_steps > 10


@pytest.mark.slow
def test_paper_claims_over_five_seeds(runs):
    """The issue's acceptance over seeds 0-4."""
    seeds = range(5)
    for metric, sign in (("sdlp", 1), ("steering_reversals", 1), ("mean_speed", -1)):
        assert sign * (mean_metric(runs, "vts", metric, seeds) - mean_metric(runs, "baseline", metric, seeds)) > 0
    assert mean_metric(runs, "narrow", "mean_offroad_glance", seeds) < mean_metric(runs, "vts", "mean_offroad_glance", seeds)
    assert mean_metric(runs, "narrow", "offroad_glances", seeds) > mean_metric(runs, "vts", "offroad_glances", seeds)
    assert mean_metric(runs, "narrow", "mean_speed", seeds) < mean_metric(runs, "vts", "mean_speed", seeds)


def test_the_eyes_stay_on_the_road_longer_in_the_narrow_stretch(runs):
    """timesharing_demand from x = 95 m (narrowing from 100 m, 2 m wide from 120 m) against the
    same start on its 3 m lane, 11 s (through the narrow stretch), seeds 0-2 pooled: the driver
    looks at the road more where the lane is narrow (measured over seeds 0-5: a share of 0.32-0.39
    of the steps against 0.29-0.32, higher in 5 of 6 seeds, equal in one), and the CSV's lane
    exits are judged against the local width."""
    from aif_traffic.geometry import lane_half_width

    start = ("duration=11.0", "ego.x=95.0")
    narrow = [runs("timesharing_demand.toml", seed, start) for seed in FAST_SEEDS]
    wide = [runs("timesharing_demand.toml", seed, start + ("world.lane_sections=[]",)) for seed in FAST_SEEDS]
    share = lambda trajs: np.mean([np.mean(t.column("gaze")) for t in trajs])  # noqa: E731
    assert share(narrow) > share(wide) + 0.02
    x, y = np.asarray(narrow[0].column("x")), np.asarray(narrow[0].column("y"))
    half = lane_half_width(x, 3.0, load_scenario("timesharing_demand").world.section_rows())
    assert np.all(half[(x >= 120.0) & (x < 180.0)] == 1.0)
    np.testing.assert_array_equal(np.asarray(narrow[0].column("lane_exit")) > 0.5, np.abs(y) > half)
