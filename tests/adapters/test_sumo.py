"""The SUMO backend: networks that regenerate and validate, sims 1a-1d as on highway-env, errors."""

import math
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from aif_traffic.adapters import make_world
from aif_traffic.adapters.sumo import SumoBusyError
from aif_traffic.records import Action
from aif_traffic.scenario import EGO_LENGTH, ScenarioError, load_scenario

ROOT = Path(__file__).resolve().parents[2]
BIN = Path(sys.executable).parent
NETS = sorted(p.parent for p in (ROOT / "sumo_nets").glob("*/*.netccfg"))


@pytest.mark.parametrize("folder", NETS, ids=[p.name for p in NETS])
def test_net_regenerates_from_its_sources_and_sumo_accepts_it(folder, tmp_path):
    work = tmp_path / folder.name
    shutil.copytree(folder, work)
    for cfg in sorted(work.glob("*.netccfg")):
        net = work / (cfg.stem + ".net.xml")
        net.unlink()
        subprocess.run([str(BIN / "netconvert"), "-c", cfg.name], cwd=work, check=True, capture_output=True)
        body = lambda text: text[text.index("<net "):]  # noqa: E731 - after netconvert's dated header comment
        assert body(net.read_text()) == body((folder / net.name).read_text()), net.name
    for sumocfg in work.glob("*.sumocfg"):
        proc = subprocess.run([str(BIN / "sumo"), "-c", sumocfg.name, "-X", "auto", "--end", "10", "--no-step-log"],
                              cwd=work, capture_output=True, text=True, timeout=120)
        assert proc.returncode == 0, proc.stderr


@pytest.mark.parametrize("sim", ["1a", "1b", "1c", "1d"])
def test_sims_behave_on_sumo_as_on_highway_env(runs, sim):
    for seed in range(5):
        sumo = runs(f"occlusion_{sim}.toml", seed, ("world.backend=\"sumo\"",))
        highway = runs(f"occlusion_{sim}.toml", seed)
        assert sumo.backend == "sumo" and sumo.columns == highway.columns + ["red_light"]  # SUMO's routes have lights
        assert sumo.metrics["red_lights"] == 0 and "red_lights" not in highway.metrics  # the occlusion net has none
        assert abs(sumo.metrics["resolve_time"] - highway.metrics["resolve_time"]) <= 0.4
        assert not sumo.metrics["collision"] and not sumo.metrics["conflict"]
        t, v = sumo.column("t"), sumo.column("speed")
        m = sumo.metrics
        if sim == "1a":
            assert v[t < m["resolve_time"]].min() < 8.0 and v[-1] > 9.0
        if sim in ("1b", "1d"):
            assert m["min_speed"] >= 9.5
        if sim == "1c":
            assert m["max_left"] >= 0.3
        if sim == "1d":
            assert np.abs(sumo.column("y")).max() <= 0.15


def test_occluders_are_read_back_from_the_simulation(scenarios_dir):
    world = make_world(load_scenario(scenarios_dir / "occlusion_1c.toml"), backend="sumo")
    try:
        world.reset(0)
        boxes = world.occluder_boxes()
        assert boxes.shape == (1, 5)
        assert np.allclose(boxes[0, :4], [30.0, -2.75, 12.0, 2.5], atol=1e-6)
        obs = world.step(Action(acceleration=0.0))
        assert obs.x == pytest.approx(2.0) and not obs.ped_observed[0]
        with pytest.raises(SumoBusyError, match="one|already"):
            make_world(load_scenario(scenarios_dir / "occlusion_1a.toml"), backend="sumo").reset(0)
    finally:
        world.close()


def test_a_broken_config_names_the_file(tmp_path, scenarios_dir):
    with pytest.raises(ScenarioError, match="world.sumo_config"):
        make_world(load_scenario(scenarios_dir / "occlusion_1a.toml", ['world.sumo_config="nope/missing.sumocfg"']),
                   backend="sumo")
    bad = tmp_path / "bad"
    shutil.copytree(ROOT / "sumo_nets" / "occlusion", bad)
    (bad / "occlusion.net.xml").write_text("<net><broken")
    with pytest.raises(ScenarioError, match="occlusion.net.xml"):
        make_world(load_scenario(scenarios_dir / "occlusion_1a.toml", [f'world.sumo_config="{bad}/occlusion.sumocfg"']),
                   backend="sumo")


@pytest.mark.parametrize("name", ["baseline", "vts", "narrow"])
def test_time_sharing_runs_on_sumo(runs, name):
    """Scenario 2 on SUMO: the gaze mask, the glances and the lane keeping carry over."""
    traj = runs(f"timesharing_{name}.toml", 0, ("world.backend=\"sumo\"", "duration=20.0"))
    m = traj.metrics
    assert traj.backend == "sumo" and m["lane_exits"] == 0 and not m["collision"]
    if name == "baseline":
        assert m["eyes_off_road"] == 0.0
    else:
        assert m["offroad_glances"] > 20 and 0.8 < m["mean_offroad_glance"] < 3.0
        highway = runs(f"timesharing_{name}.toml", 0, ("duration=20.0",)).metrics
        assert abs(m["mean_offroad_glance"] - highway["mean_offroad_glance"]) < 0.5


def test_a_real_sumo_person_stepping_out_is_never_hit(runs):
    """occlusion_pedestrian_sumo over seeds 0-9: no contact (SUMO's report or ours), the ego
    keeps 4.5 m along x from its centre to the person (2 m from its front bumper: 1.7 m body to
    body with the 0.6 m person), and it goes on once the person has crossed."""
    for seed in range(10):
        traj = runs("occlusion_pedestrian_sumo.toml", seed, ("duration=16.0",))
        m = traj.metrics
        assert traj.backend == "sumo" and not m["collision"] and not m["conflict"]
        assert math.isnan(m["contact_speed"])
        assert m["min_ped_gap"] >= 4.5 - EGO_LENGTH / 2.0 - 0.3
        assert traj.column("p_pedestrian")[-1] == 1.0 and traj.column("x")[-1] > 45.0


def urban_checks(runs, seeds):
    for seed in seeds:
        cautious = runs("urban_bus_stop.toml", seed)
        certain = runs("urban_bus_stop.toml", seed, ("belief.p_pedestrian=0.0",))
        for traj in (cautious, certain):
            assert traj.backend == "sumo" and not traj.metrics["collision"] and not traj.metrics["conflict"]
            assert traj.column("x")[-1] >= 580.0  # past the bus stop and the second junction
        x, v = cautious.column("x"), cautious.column("speed")
        xc, vc = certain.column("x"), certain.column("speed")
        near = lambda xs: (xs > 250.0) & (xs < 318.0)  # noqa: E731 - approaching the stopped bus
        assert v[near(x)].min() < 6.0  # slows before the bus with a 20 % prior
        assert vc[near(xc)].min() > 9.0  # and not when certain


def test_urban_bus_stop_among_background_traffic(runs):
    """The ego among SUMO's own cars, buses and pedestrians: no collision, through the street,
    slows before the stopped bus only when it believes a pedestrian may be behind it."""
    urban_checks(runs, range(3))
    traj = runs("urban_bus_stop.toml", 0)
    occluders = traj.scenario.world.occluders  # read from the simulation at the start
    assert any(abs(o.x - 306.2) < 1.0 and o.length == 12.0 for o in occluders)


@pytest.mark.slow
def test_urban_bus_stop_over_ten_seeds(runs):
    urban_checks(runs, range(10))


def test_urban_background_traffic_is_free_to_cross_the_egos_path(scenarios_dir):
    """urban_bus_stop's side-street cars cross the main street at j2 (x = 450 m) or turn left
    across it into the ego's carriageway, yielding to the ego as SUMO's junction model has them:
    driving its lane at 10 m/s from x = 220 m, the ego passes cars standing at j2 to cross its
    path within 30 m of it in every one of seeds 0-2, some cross j2 while it drives, and it
    touches nothing."""
    scenario = load_scenario(scenarios_dir / "urban_bus_stop.toml", ["duration=30.0"])
    crossing = ("from_south2_north", "from_north2_south", "from_north2_east")
    for seed in range(3):
        world = make_world(scenario)
        try:
            world.reset(seed)
            waiting, crossed = set(), set()
            for _ in range(scenario.steps):
                world.step(Action(acceleration=0.0))
                tr, (x, y, _, _) = world.traci, world._pose()
                ego = np.array(world.road.to_sumo(x, y)[:2])
                for v in tr.vehicle.getIDList():
                    if not v.startswith(crossing):
                        continue
                    road = tr.vehicle.getRoadID(v)
                    near = np.linalg.norm(np.array(tr.vehicle.getPosition(v)) - ego) < 30.0
                    if near and road in ("n2_j2", "s2_j2") and tr.vehicle.getSpeed(v) < 0.1:
                        waiting.add(v)
                    crossed |= {v} if road.startswith(":j2") else set()
            assert not world.ground_truth().collision and world.state["x"] > 500.0
            assert waiting and crossed, seed
        finally:
            world.close()
