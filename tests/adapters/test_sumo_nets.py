"""Issue 14, part 5 and its first check: SUMO's own generators' worlds (netgenerate spider and
random, a hand-written junction with a bus stop) with routes and traffic, regenerable with
sumo_nets/make_nets.py, and the ego driving them -- and a netgenerate net made here, as a user
would make one -- in its lane, at the lights, without contact."""

from __future__ import annotations

import math
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from aif_traffic.adapters import make_world
from aif_traffic.adapters.sumo_route import lane_on
from aif_traffic.cli import main
from aif_traffic.metrics import changing_lanes
from aif_traffic.models import make_agent
from aif_traffic.records import Action
from aif_traffic.runner import run_episode
from aif_traffic.scenario import EGO_LENGTH, load_scenario
from tests.conftest import SCENARIOS

pytest.importorskip("libsumo")
sumo = pytest.importorskip("sumo")
BIN = Path(sumo.SUMO_HOME) / "bin"
ROOT = Path(__file__).resolve().parents[2]
NETS = ROOT / "sumo_nets"
NEW = ("spider_sumo", "random_sumo", "bus_stop_sumo")


class Probe:
    """After the reset and every step: frame s, the distance of the ego's body centre from the
    centre line of the lane it is on (sumolib's shape), that lane, the lane_centre column and
    SUMO's collision list."""

    def __init__(self):
        self.s, self.offsets, self.lanes, self.centres, self.sumo_collisions = [], [], [], [], []

    def __call__(self, world) -> None:
        s = float(world.state[0])
        x, y, _, _ = world._pose()
        lane, offset = lane_on(world.net, world.route, s, x, y)
        self.s.append(s)
        self.offsets.append(abs(offset))
        self.lanes.append(lane)
        self.centres.append(world.ground_truth().lane_centre)
        self.sumo_collisions += list(world.traci.simulation.getCollisions())


def _drive(scenario, seed: int = 0):
    world = make_world(scenario)
    probe = Probe()
    try:
        traj = run_episode(world, make_agent(scenario, seed), scenario, seed, observer=probe)
        route = world.route
    finally:
        world.close()
    return traj, probe, route


def _turned(route) -> float:
    """[rad] the span of the route frame's (unwrapped) heading: how far the route turns."""
    return float(np.ptp(route.frame.heading))


def _copy_recipe(name: str, into: Path) -> None:
    """The hand-written inputs of a net (its configurations, nodes, edges, connections)."""
    (into / name).mkdir(parents=True)
    for path in (NETS / name).iterdir():
        if path.suffix in (".netgcfg", ".netccfg") or path.name.endswith((".nod.xml", ".edg.xml", ".con.xml")):
            shutil.copy(path, into / name / path.name)


def _body(text: str) -> str:
    """A generated file after the tools' dated header comment."""
    return text[text.index("-->") + 3:] if text.lstrip().startswith("<?xml") and "generated on" in text else text


def test_make_nets_regenerates_the_shipped_nets_and_their_traffic(tmp_path):
    """sumo_nets/make_nets.py, run on copies of the hand-written inputs, makes the committed
    networks and randomTrips traffic again (apart from the tools' dated headers)."""
    shutil.copy(NETS / "make_nets.py", tmp_path / "make_nets.py")
    for name in ("spider", "random", "bus_stop"):
        _copy_recipe(name, tmp_path)
    done = subprocess.run([sys.executable, str(tmp_path / "make_nets.py"), "spider", "random", "bus_stop"],
                          capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    made = ["spider/spider.net.xml", "random/random.net.xml", "random/random.trips.xml", "random/random.bikes.xml",
            "random/random.persons.xml", "bus_stop/bus_stop.net.xml"]
    for name in made:
        assert _body((tmp_path / name).read_text()) == _body((NETS / name).read_text()), name
    assert sorted(p.name for p in (tmp_path / "random").iterdir()) == sorted(
        ["random.netgcfg", "random.net.xml", "random.trips.xml", "random.bikes.xml", "random.persons.xml"])
    bad = subprocess.run([sys.executable, str(tmp_path / "make_nets.py"), "nope"], capture_output=True, text=True)
    assert bad.returncode != 0 and bad.stderr.strip().splitlines() == ["make_nets: unknown net 'nope' (known: grid, "
                                                                        "spider, random, bus_stop)"]


@pytest.mark.parametrize("name", NEW)
def test_each_new_world_validates_with_a_route_of_three_edges_and_a_turn_through_lights(name, capsys):
    path = SCENARIOS / "traffic" / f"{name}.toml"
    assert main(["validate", str(path)]) == 0
    out = capsys.readouterr()
    assert out.err == "" and out.out.startswith("ok ")
    world = make_world(load_scenario(path))
    try:
        route, net = world.route, world.net
    finally:
        world.close()
    assert len(route.edges) >= 3 and route.stop_lines  # a traffic light on the route
    assert _turned(route) > math.radians(30.0)
    assert any(net.getEdge(e).getLanes()[0].allows("pedestrian") for e in route.edges)  # sidewalks
    assert any(e.getFunction() == "crossing" for e in net.getEdges(withInternal=True))


def test_the_bus_stop_world_has_a_bus_line_stopping_beside_the_ego_route():
    """bus_stop.add.xml's stop lies in the bus bay beside the ego's third edge; SUMO's bus of
    line 1 comes in from the south and stands at it (the ego held at its start meanwhile)."""
    scenario = load_scenario(SCENARIOS / "traffic" / "bus_stop_sumo.toml", ["duration=0.2", "ego.depart_speed=0.0"])
    world = make_world(scenario)
    try:
        world.reset(0)
        tr = world.traci
        (stop,) = tr.busstop.getIDList()
        lane = tr.busstop.getLaneID(stop)
        seen = set()
        for _ in range(100):  # 20 s
            world.step(Action(acceleration=0.0))
            seen |= set(tr.busstop.getVehicleIDs(stop))
        kinds = {tr.vehicle.getVehicleClass(v) for v in seen if v in tr.vehicle.getIDList()}
    finally:
        world.close()
    assert lane == "n_out1_1" and "n_out1" in world.route.edges
    assert any(v.startswith("bus_line1.") for v in seen) and kinds <= {"bus"}


@pytest.mark.parametrize("name", NEW)
def test_a_short_run_on_each_new_world_gets_through_its_first_junction_without_contact(name):
    """20 s among SUMO's traffic, seed 0: past the first junction, in its lane, no collision in
    our check or SUMO's list, no red light run."""
    scenario = load_scenario(SCENARIOS / "traffic" / f"{name}.toml", ["duration=20.0"])
    traj, probe, route = _drive(scenario)
    m = traj.metrics
    first_junction = next(p for p in route.pieces if p.internal)
    assert probe.s[-1] > first_junction.s1
    assert not m["collision"] and not probe.sumo_collisions and m["red_lights"] == 0
    assert max(probe.offsets) <= 0.5


def test_the_ego_keeps_within_half_a_metre_of_its_lane_centre_through_a_junction():
    """The grid, seed 4, left turn at the lights of B0 with oncoming cars and persons on the
    crossing: from the approach through the junction's internal lanes onto the next street the
    body centre stays within 0.5 m of the centre line of the lane it is on (before the fix: 0.94 m,
    edging around what was in its lane)."""
    scenario = load_scenario(SCENARIOS / "traffic" / "grid_sumo.toml", ["duration=36.0"])
    traj, probe, route = _drive(scenario, seed=4)
    s, offsets = np.array(probe.s), np.array(probe.offsets)
    junction = [p for p in route.pieces if p.internal and p.edge.startswith(":B0_")]
    inside = (s > junction[0].s0 - 10.0) & (s < junction[-1].s1 + 10.0)
    assert s[-1] > junction[-1].s1 + 10.0  # through it
    assert {lane for lane, k in zip(probe.lanes, inside) if k} >= {p.lane for p in junction}  # measured on its lanes
    assert offsets[inside].max() <= 0.5
    assert not traj.metrics["collision"] and not probe.sumo_collisions


def test_lane_changes_are_told_from_swerves():
    """changing_lanes: steps between a lane and another one are a lane change; a swerve that
    comes back to the lane it left, or an offset at the start, is not."""
    lanes = np.array([0, 0, 0, 0, 3.2, 3.2, 3.2, 3.2, 3.2, 3.2, 3.2])
    offsets = np.array([0.1, 0.7, 1.2, 1.5, 1.4, 0.8, 0.2, 0.6, 0.9, 0.3, 0.1])
    assert changing_lanes(lanes, offsets, 3.2).tolist() == [False, True, True, True, True, True, False, False, False,
                                                           False, False]
    assert not changing_lanes(np.zeros(4), np.array([0.8, 0.6, 0.2, 0.9]), 3.2).any()


@pytest.fixture(scope="module")
def user_net(tmp_path_factory) -> Path:
    """A netgenerate grid a user might make (not one of ours): 4 x 3 junctions 120 m apart, two
    lanes a direction, sidewalks, crossings and traffic lights guessed by netgenerate itself, and
    a sumocfg naming the net (no route file)."""
    folder = tmp_path_factory.mktemp("user")
    subprocess.run([str(BIN / "netgenerate"), "--grid", "--grid.x-number", "4", "--grid.y-number", "3",
                    "--grid.length", "120", "-L", "2", "--sidewalks.guess", "--crossings.guess", "--tls.guess",
                    "--tls.guess.threshold", "40", "--no-turnarounds", "-o", "city.net.xml"],
                   cwd=folder, check=True, capture_output=True)
    (folder / "city.sumocfg").write_text('<configuration><input><net-file value="city.net.xml"/></input>'
                                         '<time><step-length value="0.2"/></time></configuration>')
    return folder / "city.sumocfg"


USER_ROUTE = ["A0B0", "B0C0", "C0C1", "C1C2"]  # east along the bottom row, left at C0, north


def _user_scenario(config: Path, *extra: str):
    return load_scenario(SCENARIOS / "traffic" / "grid_sumo.toml",
                         [f'world.sumo_config="{config}"', 'ego.route=""', 'ego.edges=["A0B0", "B0C0", "C0C1", "C1C2"]',
                          "world.sumo_warmup=0.0", *extra])


def test_a_users_netgenerate_net_with_a_route_given_as_edges_runs(user_net, capsys):
    """validate accepts it; 12 s on it: along the route past its first junction, in its lane."""
    scenario = _user_scenario(user_net, "duration=12.0")
    args = ["validate", str(SCENARIOS / "traffic" / "grid_sumo.toml"), "--set", f'world.sumo_config="{user_net}"',
            "--set", 'ego.route=""', "--set", 'ego.edges=["A0B0", "B0C0", "C0C1", "C1C2"]']
    assert main(args) == 0 and capsys.readouterr().err == ""
    traj, probe, route = _drive(scenario)
    assert route.edges == tuple(USER_ROUTE) and _turned(route) > math.radians(60.0)
    assert probe.s[-1] > next(p for p in route.pieces if p.internal).s1
    assert max(probe.offsets) <= 0.5 and not traj.metrics["collision"] and traj.metrics["lane_exit"] is False


@pytest.mark.slow
def test_on_a_users_net_the_ego_reaches_its_routes_end(user_net):
    traj, probe, route = _drive(_user_scenario(user_net, "duration=60.0"))
    assert route.end - (probe.s[-1] + EGO_LENGTH / 2.0) <= 3.0
    assert max(probe.offsets) <= 0.5 and not traj.metrics["collision"] and traj.metrics["red_lights"] == 0


@pytest.mark.slow
@pytest.mark.parametrize("name", NEW)
def test_each_new_world_full_route_meets_the_issue_check(name):
    """Seed 0, the scenario's whole duration: the route's end reached, within 0.5 m of the lane
    centre outside lane changes, no collision of any kind, no red light run."""
    traj, probe, route = _drive(load_scenario(SCENARIOS / "traffic" / f"{name}.toml"))
    width = 3.2
    changing = changing_lanes(np.array(probe.centres, dtype=float), np.array(probe.offsets), width)
    assert route.end - (probe.s[-1] + EGO_LENGTH / 2.0) <= 3.0
    assert np.max(np.where(changing, 0.0, probe.offsets)) <= 0.5
    assert not traj.metrics["collision"] and not probe.sumo_collisions and traj.metrics["red_lights"] == 0
