"""Scenario 2 glance metrics: completed glances, and glances per stretch of a lane with sections;
the red light runs of Scenario 1 on SUMO."""

import math

import numpy as np
import pytest

from aif_traffic.metrics import (completed_glances, glance_durations, occlusion_metrics, stretch_glances,
                                 timesharing_metrics, traffic_metrics)
from aif_traffic.runner import columns_for
from aif_traffic.scenario import load_scenario, scenario_from_dict


def _scenario(sections):
    return scenario_from_dict({"name": "s", "model": "timesharing", "duration": 4.0, "profile": "glance",
                               "world": {"lane_width": 3.0, "lane_sections": sections}})


def _rows(gaze, x, y=None, exits=None):
    n = len(gaze)
    y = np.zeros(n) if y is None else y
    exits = np.zeros(n) if exits is None else exits
    return [{"t": 0.2 * k, "x": float(x[k]), "y": float(y[k]), "speed": 10.0, "gaze": float(gaze[k]),
             "steering": 0.0, "lane_exit": float(exits[k]), "y_std": 0.0, "collision": 0.0} for k in range(n)]


def test_completed_glances_begin_where_the_gaze_turns():
    gaze = [1, 0, 0, 1, 1, 0, 0, 0, 1, 0]
    g = completed_glances(np.array(gaze), 0.2)
    assert g.start.tolist() == [1, 3, 5, 8] and g.on_road.tolist() == [False, True, False, True]
    np.testing.assert_allclose(g.duration, [0.4, 0.4, 0.6, 0.2])
    on, off = glance_durations(np.array(gaze), 0.2)  # the opening look and the unfinished last glance left out
    np.testing.assert_allclose(on, [0.4, 0.2])
    np.testing.assert_allclose(off, [0.4, 0.6])


def test_glances_per_stretch_by_where_they_begin():
    """Steps 0-9 at x < 20 (outside), 10-19 inside the section [20, 40) m: a glance that begins
    outside and runs into the section counts outside; the shares count steps where they are."""
    x = np.arange(20) * 2.0
    gaze = np.array([1, 0, 0, 0, 1, 1, 0, 0, 0, 0, 0, 1, 1, 1, 0, 1, 1, 1, 0, 1])
    exits = np.zeros(20)
    exits[[12, 13, 16]] = 1.0
    y = np.where(np.arange(20) >= 10, 0.5, -0.5)
    scenario = _scenario([{"from_x": 20.0, "to_x": 40.0, "width": 2.0}])
    inside, outside = stretch_glances(_rows(gaze, x, y, exits), scenario)
    assert (inside.name, inside.width, inside.from_x, inside.to_x) == ("section0", 2.0, 20.0, 40.0)
    assert outside.name == "outside" and outside.width == 3.0 and math.isnan(outside.from_x)
    np.testing.assert_allclose(outside.offroad, [0.6, 1.0])  # the second began at step 6, ended in the section
    np.testing.assert_allclose(outside.onroad, [0.4])
    np.testing.assert_allclose(inside.onroad, [0.6, 0.6])
    np.testing.assert_allclose(inside.offroad, [0.2, 0.2])
    assert (inside.steps, inside.off_steps, outside.steps, outside.off_steps) == (10, 3, 10, 7)
    assert inside.lane_exits == 2 and outside.lane_exits == 0  # departures at steps 12 and 16
    m = inside.metrics()
    assert m["section0_eyes_off_road"] == pytest.approx(0.3) and m["section0_median_onroad_glance"] == pytest.approx(0.6)
    assert m["section0_sdlp"] == 0.0 and m["section0_mean_speed"] == 10.0


def test_timesharing_metrics_add_stretches_only_with_sections():
    x, gaze = np.arange(20) * 2.0, np.array([1, 0, 0, 1] * 5)
    plain = timesharing_metrics(_rows(gaze, x), _scenario([]))
    assert not any(k.startswith(("section", "outside")) for k in plain)
    both = timesharing_metrics(_rows(gaze, x), _scenario([{"from_x": 20.0, "to_x": 40.0, "width": 2.0}]))
    assert {k: both[k] for k in plain} == plain
    for name in ("section0", "outside"):
        for metric in ("median_onroad_glance", "median_offroad_glance", "p85_offroad_glance", "eyes_off_road",
                       "mean_speed", "sdlp", "lane_exits"):
            assert f"{name}_{metric}" in both


def test_occlusion_runs_on_sumo_count_red_lights_and_highway_runs_keep_their_columns(scenarios_dir):
    """Scenario 1's CSV has ``red_light`` on SUMO only (highway-env's road has no lights: sims
    1a-1d keep their header), and its metrics count the rows with it as the traffic model's do."""
    sim_1a = load_scenario(scenarios_dir / "occlusion_1a.toml")
    assert "red_light" not in columns_for(sim_1a) and columns_for(sim_1a) == columns_for(sim_1a, "highway")
    assert columns_for(sim_1a, "sumo") == columns_for(sim_1a) + ["red_light"]
    assert columns_for(load_scenario(scenarios_dir / "traffic" / "highway.toml"))[-1] == "red_light"
    rows = [{"t": 0.2 * k, "x": 2.0 * k, "y": 0.0, "speed": 10.0, "ped_observed": 0.0, "conflict": 0.0,
             "lane_exit": 0.0, "collision": 0.0, "ped_gap": math.nan, "contact_speed": math.nan} for k in range(6)]
    assert "red_lights" not in occlusion_metrics(rows, sim_1a)
    ran = [dict(r, red_light=k in (2, 4)) for k, r in enumerate(rows)]
    assert occlusion_metrics(ran, sim_1a)["red_lights"] == 2
    assert occlusion_metrics([dict(r, red_light=False) for r in rows], sim_1a)["red_lights"] == 0
    traffic = load_scenario(scenarios_dir / "traffic" / "highway.toml")
    more = [dict(r, lead_gap=math.nan, lead_speed=math.nan, s=r["x"], lane_centre=0.0, collided_with="") for r in ran]
    assert traffic_metrics(more, traffic)["red_lights"] == 2
