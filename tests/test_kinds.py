"""One record per model kind (aif_traffic.kinds): every layer reads it."""

import gymnasium
import pytest

from aif_traffic.adapters import make_world
from aif_traffic.envs import ENV_IDS, register_envs
from aif_traffic.kinds import KINDS, kind_of
from aif_traffic.runner import run_scenario
from aif_traffic.scenario import Scenario, load_scenario, scenario_from_dict
from tests.conftest import SCENARIOS


@pytest.mark.parametrize("name", sorted(KINDS))
def test_every_entry_point_of_a_kind_loads_and_fits(name):
    kind = kind_of(name)
    scenario = load_scenario(SCENARIOS / kind.bench_scenario)
    assert scenario.model == name
    model = kind.load("model")(scenario)
    assert model.action_space.dim >= 2
    if kind.env_id:  # a kind with a highway-env scenario of our own
        assert kind.load("highway").env_id == kind.env_id and ENV_IDS[kind.env_id] == kind.env_entry_point
        register_envs()
        assert gymnasium.spec(kind.env_id).entry_point == kind.env_entry_point
    assert callable(kind.load("metrics")) and isinstance(kind.load("highway_world"), type)
    assert not kind.sumo or isinstance(kind.load("sumo"), type)
    assert set(kind.bench_estimators) <= set(kind.estimators)
    world = make_world(scenario)
    world.close()


def test_the_scenario_format_knows_exactly_the_kinds():
    import typing

    hints = typing.get_type_hints(Scenario)
    assert set(typing.get_args(hints["model"])) == set(KINDS)
    with pytest.raises(ValueError, match="model"):
        scenario_from_dict({"name": "x", "model": "nope", "duration": 1.0})


def test_a_minimal_time_sharing_file_drives_like_the_shipped_one():
    """The kind's defaults: a file that sets only the model, the lane width and the gaze
    preference gets the time-sharing planner (not Scenario 1's), so it writes the same CSV bytes
    as timesharing_glance.toml at that duration (timesharing_vts.toml with the paper's profile)."""
    for profile, shipped_file in (("paper", "timesharing_vts.toml"), ("default", "timesharing_glance.toml"),
                                  ("glance", "timesharing_glance.toml")):
        shipped = load_scenario(SCENARIOS / shipped_file, ["duration=6.0"])
        minimal = scenario_from_dict({"name": "mine", "model": "timesharing", "duration": 6.0, "profile": profile,
                                      "world": {"lane_width": 3.0}, "preferences": {"gaze_on_road": -7.0}})
        if profile == shipped.profile:  # the same profile: the same keys
            assert minimal.planner == shipped.planner and minimal.preferences == shipped.preferences
            assert minimal.world == shipped.world
        assert run_scenario(minimal, seed=0).csv_text() == run_scenario(shipped, seed=0).csv_text()


def test_a_kinds_defaults_give_way_to_the_file():
    s = scenario_from_dict({"name": "mine", "model": "timesharing", "duration": 1.0, "planner": {"particles": 8}})
    assert s.planner.particles == 8 and s.planner.epistemic == "gaussian"
