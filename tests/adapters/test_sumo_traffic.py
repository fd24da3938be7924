"""The traffic model on SUMO (issue 14, parts 2 and 3): the ego in its route's lane frame on a
netgenerate grid, among SUMO's own vehicles, bicycles and persons, at its traffic lights."""

from __future__ import annotations

import math
import subprocess
from pathlib import Path

import numpy as np
import pytest

from aif_traffic.adapters import make_world
from aif_traffic.adapters.sumo import EGO_ROUTE
from aif_traffic.adapters.sumo_net import read_net
from aif_traffic.adapters.sumo_route import build_route, lanes_beside
from aif_traffic.cli import main
from aif_traffic.models import make_agent
from aif_traffic.records import Action
from aif_traffic.runner import run_scenario
from aif_traffic.scenario import EGO_LENGTH, load_scenario
from tests.conftest import SCENARIOS

pytest.importorskip("libsumo")
sumo = pytest.importorskip("sumo")
BIN = Path(sumo.SUMO_HOME) / "bin"
ROOT = Path(__file__).resolve().parents[2]
GRID = ROOT / "sumo_nets" / "grid"
SCENARIO = SCENARIOS / "traffic" / "grid_sumo.toml"
RIGHT_TURN = ["left1A1", "A1A0", "A0bottom0"]  # east, right at A1 (priority), south through A0
STRAIGHT = ["left0A0", "A0B0", "B0C0", "C0right0"]  # east along row 0, through A0 and the lights of B0


def _config(folder: Path, routes: str = "") -> Path:
    """A .sumocfg in ``folder`` with the shipped grid's net and no traffic (or ``routes``)."""
    route_option = f'<route-files value="{routes}"/>' if routes else ""
    path = folder / "bare.sumocfg"
    path.write_text(f'<configuration><input><net-file value="{GRID / "grid.net.xml"}"/>{route_option}</input>'
                    "</configuration>")
    return path


@pytest.fixture(scope="module")
def bare(tmp_path_factory) -> Path:
    return _config(tmp_path_factory.mktemp("bare"))


def _scenario(config: Path, edges: list[str], *extra: str):
    return load_scenario(SCENARIO, [f'world.sumo_config="{config}"', 'ego.route=""', f"ego.edges={edges!r}".replace("'", '"'),
                                    "world.sumo_warmup=0.0", *extra])


def test_the_grid_regenerates_from_netgenerate(tmp_path):
    """grid.netgcfg makes the plain nodes and edges that grid.netccfg turns into grid.net.xml (the
    netconvert step is checked with the other nets in test_sumo.py)."""
    work = tmp_path / "grid"
    work.mkdir()
    (work / "grid.netgcfg").write_text((GRID / "grid.netgcfg").read_text())
    subprocess.run([str(BIN / "netgenerate"), "-c", "grid.netgcfg"], cwd=work, check=True, capture_output=True)
    body = lambda text: text[text.index("-->") + 3:]  # noqa: E731 - after netgenerate's dated header comment
    for name in ("grid.nod.xml", "grid.edg.xml"):
        assert body((work / name).read_text()) == body((GRID / name).read_text()), name
    assert all((GRID / n).stat().st_size < 100_000 for n in ("grid.net.xml", "grid.rou.xml", "grid.nod.xml"))


def test_the_route_frame_follows_the_lanes_and_junction_lanes_of_a_left_turn():
    net = read_net(GRID / "grid.net.xml", internal=True)
    route = build_route(net, ["left0A0", "A0B0", "B0B1", "B1top1"])
    lanes = [p.lane for p in route.pieces]
    assert lanes == ["left0A0_1", ":A0_10_0", "A0B0_1", ":B0_11_0", ":B0_19_0", "B0B1_1", ":B1_7_0", "B1top1_1"]
    frame = route.frame
    assert frame.heading[0] == pytest.approx(0.0) and frame.heading[-1] == pytest.approx(math.pi / 2)
    turned = np.sum(np.diff(frame.s) * 0.5 * (frame.curvature[1:] + frame.curvature[:-1]))
    assert turned == pytest.approx(math.pi / 2, abs=0.05)  # the smoothed curvature keeps the turn's total
    assert 0.0 < frame.curvature.max() < 0.2  # a 10 m turn, not SUMO's kinks between straight segments
    for p in route.pieces:  # the centre line is the lane's: its shape's points are on it
        for x, y in net.getLane(p.lane).getShape():
            assert abs(frame.to_frame(x, y)[1]) < 0.02, p.lane
    assert [(round(l.s, 1), l.tls) for l in route.stop_lines] == [(152.8, "B0"), (252.6, "B1")]
    zones = route.conflict_zones
    assert zones.shape == (3, 2)  # the three junctions: crossings, crossing and merging lanes
    for line in route.stop_lines:
        assert any(z0 < line.s + 3.0 < z1 for z0, z1 in zones)
    rows, width, limit = lanes_beside(net, route, 100.0)
    assert rows.tolist() == [[0.0, 1.0]] and width == 3.2 and limit == pytest.approx(13.89)
    assert lanes_beside(net, route, route.end + 1.0)[0].shape == (0, 2)  # the road ends


def test_the_lanes_are_chosen_so_that_the_route_needs_the_fewest_lane_changes(tmp_path):
    """A two-lane grid: a right turn arrives on lane 0 and the left turn after it leaves from lane
    1; the frame moves over on the edge in between, and nowhere else."""
    subprocess.run([str(BIN / "netgenerate"), "--grid", "--grid.number", "3", "--grid.length", "100", "-L", "2",
                    "--default.lanewidth", "3.2", "--no-turnarounds", "true", "-o", "two.net.xml"],
                   cwd=tmp_path, check=True, capture_output=True)
    net = read_net(tmp_path / "two.net.xml", internal=True)
    route = build_route(net, ["A0B0", "B0B1", "B1A1"])  # east, left at B0 (north), left at B1 (west)
    edges = [p for p in route.pieces if not p.internal]
    assert [p.lane for p in edges] == ["A0B0_1", "B0B1_1", "B1A1_1"]  # left turns from and into lane 1
    assert all(not p.to_lane for p in edges)
    route = build_route(net, ["A1B1", "B1B0", "B0C0"])  # east, right at B1 (south), left at B0 (east)
    middle = [p for p in route.pieces if not p.internal][1]
    assert (middle.lane, middle.to_lane) == ("B1B0_0", "B1B0_1")
    x, y, _ = route.frame.to_world(middle.s1 - 0.5, 0.0)
    assert float(x) == pytest.approx(net.getLane("B1B0_1").getShape()[-1][0], abs=0.05)
    rows, _, _ = lanes_beside(net, route, 0.5 * (middle.s0 + middle.s1))
    assert sorted(abs(r) for r in rows[:, 0]) == pytest.approx([1.6, 1.6], abs=0.05)  # halfway over


def test_the_ego_follows_a_route_with_a_turn(bare):
    """No other road user: right at A1, south through A0, to the route's end where it stops; within
    its lane all along, its heading turned by -90 degrees."""
    traj = run_scenario(_scenario(bare, RIGHT_TURN, "duration=30.0"), seed=0)
    m = traj.metrics
    assert not m["collision"] and not m["lane_exit"] and m["lane_changes"] == 0 and m["red_lights"] == 0
    r, centre, s = traj.column("r"), traj.column("lane_centre"), traj.column("s")
    assert np.max(np.abs(r - centre)) <= 0.5 and np.all(centre == 0.0)
    world = make_world(traj.scenario)
    last_edge = world.route.pieces[-1]
    world.close()
    assert last_edge.s0 < s[-1] < last_edge.s1  # on the route's last edge ...
    assert traj.column("speed")[-1] < 0.5  # ... stopped before its end
    heading = traj.column("heading")
    assert heading[0] == pytest.approx(0.0, abs=0.05) and heading[-1] == pytest.approx(-math.pi / 2, abs=0.1)
    x, y = traj.column("x"), traj.column("y")
    assert x[-1] == pytest.approx(58.4, abs=0.6) and y[-1] < 20.0  # the southbound lane of A0bottom0


def _drive(world, scenario, seed=0, each_step=None):
    agent = make_agent(scenario, seed)
    obs = world.reset(seed)
    agent.reset(obs)
    out = [(obs, world.ground_truth())]
    for k in range(scenario.steps):
        if each_step is not None:
            each_step(world, k)
        action, _ = agent.act(obs)
        obs = world.step(action)
        out.append((obs, world.ground_truth()))
    return out


def test_it_stops_behind_a_sumo_car_that_brakes_to_a_stop(bare):
    """A SUMO car 30 m ahead at 10 m/s brakes to a stop at t = 2 s (SUMO's own deceleration): the
    ego, in SUMO's traffic, stops behind it without contact."""
    scenario = _scenario(bare, STRAIGHT, "duration=14.0", "ego.depart_speed=10.0")
    world = make_world(scenario)

    def lead(world, k):
        tr = world.traci
        if k == 0:
            tr.vehicle.add("lead", EGO_ROUTE, typeID="DEFAULT_VEHTYPE", depart="now", departPos="35",
                           departSpeed="10")
        if k == 10:
            tr.vehicle.setSpeed("lead", 0.0)

    try:
        steps = _drive(world, scenario, each_step=lead)
    finally:
        world.close()
    truths = [t for _, t in steps]
    assert not any(t.collision for t in truths)
    gaps = np.array([t.lead_gap for t in truths])
    assert np.nanmin(gaps) > 0.5 and np.isfinite(gaps[-1])
    assert truths[-1].speed < 0.1 and truths[-1].s - truths[-10].s < 0.5  # at rest behind it


def test_at_its_route_s_end_the_ego_arrives_and_leaves_sumo_as_sumo_s_cars_do(bare):
    """The ego stops at its route's end (a stop line); once its front is within ARRIVAL_GAP of it
    it has arrived: it leaves SUMO (``arrived`` latched from then on), and a SUMO car following it
    on the same route drives through its place to the same end and arrives in turn, instead of
    queueing behind a car parked at the end of the lane (nothing can touch an arrived ego)."""
    from aif_traffic.adapters.sumo_traffic import ARRIVAL_GAP, EGO

    scenario = _scenario(bare, RIGHT_TURN, "duration=40.0")
    world = make_world(scenario)
    arrivals: dict[str, float] = {}

    def follow(world, k):
        tr = world.traci
        if k == 10:
            tr.vehicle.add("follower", EGO_ROUTE, typeID="DEFAULT_VEHTYPE", depart="now", departPos="0", departSpeed="5")
        for vid in tr.simulation.getArrivedIDList():
            arrivals.setdefault(vid, world.t)

    try:
        steps = _drive(world, scenario, each_step=follow)
        end = world.route.end
    finally:
        world.close()
    truths = [t for _, t in steps]
    arrived = np.array([t.arrived for t in truths])
    first = int(np.argmax(arrived))
    assert arrived.any() and arrived[first:].all()  # latched
    assert end - (truths[first].s + EGO_LENGTH / 2.0) <= ARRIVAL_GAP < end - (truths[first - 1].s + EGO_LENGTH / 2.0)
    assert "follower" in arrivals and arrivals["follower"] > steps[first][0].t  # it drove on through the ego's place
    assert EGO not in arrivals  # taken out by the world, not arrived by SUMO's own model
    assert not any(t.collision for t in truths) and truths[-1].speed < 0.1
    assert all(math.isnan(t.lead_gap) for t in truths[first:])


def test_it_sees_sumo_vehicles_and_persons_and_not_through_another_vehicle(bare):
    """Two cars standing in the ego's lane one behind the other: the near one is a road user of
    the observation (with SUMO's pose, in the road frame), the far one is hidden behind it; a person
    on the sidewalk beside the ego is seen as a pedestrian."""
    scenario = _scenario(bare, STRAIGHT, "duration=0.4", "ego.depart_speed=0.0")
    world = make_world(scenario)
    try:
        obs = world.reset(0)
        tr = world.traci
        for vid, pos in (("near", "30"), ("far", "45")):
            tr.vehicle.add(vid, EGO_ROUTE, typeID="DEFAULT_VEHTYPE", depart="now", departPos=pos, departSpeed="0")
        tr.person.add("walker0", "left0A0", 12.0, depart=-3)
        tr.person.appendWaitingStage("walker0", 100.0)
        obs = world.step(Action())
        for vid in ("near", "far"):
            tr.vehicle.setSpeed(vid, 0.0)
        obs = world.step(Action())
        near_front = tr.vehicle.getPosition("near")
    finally:
        world.close()
    kinds = sorted(u.kind for u in obs.road_users)
    assert kinds == ["car", "pedestrian"], kinds
    car = next(u for u in obs.road_users if u.kind == "car")
    assert car.x == pytest.approx(near_front[0] - car.length / 2.0, abs=1e-6) and car.y == pytest.approx(58.4)
    assert car.heading == pytest.approx(0.0) and car.curvature == 0.0
    truth_ids = {u.id for u in world.road_users_truth()}
    assert len(truth_ids) == 3 and {u.id for u in obs.road_users} < truth_ids  # the far car is in range, hidden
    assert obs.route is world.route.frame and obs.frame_pose.s == pytest.approx(EGO_LENGTH / 2.0, abs=0.01)
    assert obs.lanes.tolist() == [[0.0, 1.0]] and obs.lane_width == 3.2 and obs.lane_visibility.shape == (0,)


def test_it_waits_at_the_red_light_and_goes_on_green():
    """The shipped scenario, seed 0: the lights of B0 are red for the ego until t = 25 s (it enters
    at 50 s of SUMO time, the cycle is 50 s): it stops before the stop line, runs no red light,
    then turns left and goes on among SUMO's traffic."""
    traj = run_scenario(load_scenario(SCENARIO, ["duration=34.0"]), seed=0)
    m = traj.metrics
    assert not m["collision"] and not m["lane_exit"] and m["red_lights"] == 0
    t, s, v = traj.column("t"), traj.column("s"), traj.column("speed")
    line = 152.8
    assert np.all(s[t < 25.0] + EGO_LENGTH / 2.0 < line)  # its front stays before the line while red
    assert v[(t > 18.0) & (t < 25.0)].max() < 0.5  # standing
    assert s[-1] > line + 20.0  # through the junction once it is green
    assert np.max(np.abs(traj.column("r") - traj.column("lane_centre"))) <= 0.6  # its body within its 3.2 m lane


def test_the_same_seed_gives_the_same_csv_bytes(tmp_path):
    paths = []
    for k in range(2):
        assert main(["run", str(SCENARIO), "--seed", "1", "--set", "duration=6.0", "--out", str(tmp_path / str(k))]) == 0
        paths.append(tmp_path / str(k) / "traffic_grid_sumo" / "sumo" / "seed1.csv")
    assert paths[0].read_bytes() == paths[1].read_bytes()
    users = [p.with_name("seed1.road_users.csv").read_bytes() for p in paths]
    assert users[0] == users[1] and b"car" in users[0]


BAD = [
    ("unknown_route", ['ego.route="nope"'], ["grid_sumo.toml", "ego.route", "they define: ego"]),
    ("missing_edge", ['ego.edges=["left0A0", "nope"]', 'ego.route=""'], ["ego.edges[1]", "edges of the network"]),
    ("not_connected", ['ego.edges=["left0A0", "B0B1"]', 'ego.route=""'], ["ego.edges[1]", "connects from 'left0A0'"]),
    ("u_turn", ['ego.edges=["left0A0", "A0left0"]', 'ego.route=""'], ["ego.edges[1]", "connects from 'left0A0'"]),
    ("depart_pos", ["ego.depart_pos=80.0"], ["ego.depart_pos", "0 to 52.8 m"]),
    ("start_outside_the_lane", ["ego.y=1.7"], ["ego.y", "left0A0_1", "3.2 m wide"]),
]


@pytest.mark.parametrize("command", ["validate", "run"])
@pytest.mark.parametrize("sets,needles", [c[1:] for c in BAD], ids=[c[0] for c in BAD])
def test_a_bad_route_is_one_line_from_validate_and_run(capsys, tmp_path, command, sets, needles):
    args = [command, str(SCENARIO)] + [a for s in sets for a in ("--set", s)]
    status = main(args + (["--out", str(tmp_path / "out")] if command == "run" else []))
    err = capsys.readouterr().err
    lines = err.strip().splitlines()
    assert status == 2 and len(lines) == 1 and "Traceback" not in err, err
    assert lines[0].startswith("aif-traffic: error: ")
    for needle in needles:
        assert needle in lines[0], lines[0]
    assert not (tmp_path / "out").exists() or not any((tmp_path / "out").rglob("*.csv"))


def test_validate_accepts_the_shipped_scenario_and_warns_of_an_unused_ego_x(capsys):
    assert main(["validate", str(SCENARIO)]) == 0
    assert capsys.readouterr().err == ""
    assert main(["validate", str(SCENARIO), "--set", "ego.x=10.0"]) == 0
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "warning" in err[0] and "ego.x" in err[0] and "ego.depart_pos" in err[0]


def test_validate_warns_of_a_route_too_long_for_the_duration(capsys):
    """grid_sumo's route is 315 m of 13.89 m/s lanes, at least 23 s: 20 s is a warning naming the
    route's key, 30 s is not (the bound is the lanes' limits all the way, no light, no stop)."""
    assert main(["validate", str(SCENARIO), "--set", "duration=30.0"]) == 0
    assert capsys.readouterr().err == ""
    assert main(["validate", str(SCENARIO), "--set", "duration=20.0"]) == 0
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "warning" in err[0] and "ego.route" in err[0] and "will not reach" in err[0], err
    assert "at least 23 s" in err[0]
