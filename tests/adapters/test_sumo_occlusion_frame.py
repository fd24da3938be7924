"""The occlusion model on SUMO routes off +x (issue 14): the occluders, the pedestrian sites, the
line of sight and the ego in the route's lane frame.  The same street built along +x, -x and -y
gives the same drive; the shipped bus-stop turn runs through a left turn at the lights to a bus in
a bus bay on a north-running arm."""

import math
import subprocess
from pathlib import Path

import numpy as np
import pytest

from aif_traffic.adapters import make_world
from aif_traffic.adapters.sumo_net import prepare, read_net
from aif_traffic.adapters.sumo_options import SumoRun
from aif_traffic.adapters.sumo_route import build_route, lane_on
from aif_traffic.adapters.sumo_sites import crossing_sites
from aif_traffic.cli import main
from aif_traffic.models import make_agent
from aif_traffic.records import Action
from aif_traffic.runner import columns_for, run_episode
from aif_traffic.scenario import EGO_LENGTH, load_scenario
from tests.adapters.test_contact import ScriptedDriver  # the same action at every step, through the runner

pytest.importorskip("libsumo")
sumo = pytest.importorskip("sumo")
BIN = Path(sumo.SUMO_HOME) / "bin"
ROOT = Path(__file__).resolve().parents[2]
TURN = ROOT / "scenarios" / "occlusion_bus_stop_turn_sumo.toml"
TURN_PRESENT = ROOT / "scenarios" / "occlusion_bus_stop_turn_present_sumo.toml"
# a straight street as the bus-stop net's north arm: sidewalk, bus bay (buses only), the ego's lane; and back
STREET = """<edges>
  <edge id="ab" from="a" to="b" numLanes="3" speed="13.89">
    <lane index="0" allow="pedestrian" width="2.0"/><lane index="1" allow="bus" width="3.2"/>
    <lane index="2" disallow="pedestrian" width="3.2"/>
  </edge>
  <edge id="ba" from="b" to="a" numLanes="2" speed="13.89">
    <lane index="0" allow="pedestrian" width="2.0"/><lane index="1" disallow="pedestrian" width="3.2"/>
  </edge>
</edges>"""
ROTATIONS = {"+x": 0.0, "-x": math.pi, "-y": -math.pi / 2.0}


def build_street(folder: Path, angle: float) -> None:
    """STREET as street.net.xml in ``folder``: 200 m from (0, 0) along ``angle`` [rad] (its nodes
    rotated, netconvert the same)."""
    c, s = math.cos(angle), math.sin(angle)
    nodes = "".join(f'<node id="{k}" x="{c * x:.6f}" y="{s * x:.6f}"/>' for k, x in (("a", 0.0), ("b", 200.0)))
    (folder / "n.nod.xml").write_text(f"<nodes>{nodes}</nodes>")
    (folder / "n.edg.xml").write_text(STREET)
    subprocess.run([str(BIN / "netconvert"), "-n", "n.nod.xml", "-e", "n.edg.xml", "-o", "street.net.xml",
                    "--offset.disable-normalization", "true", "--no-turnarounds", "true"], cwd=folder, check=True,
                   capture_output=True)


@pytest.fixture(scope="module")
def streets(tmp_path_factory) -> dict[str, Path]:
    """The 200 m street from (0, 0) built along +x, -x and -y (its nodes rotated, netconvert the same)."""
    out = {}
    for name, angle in ROTATIONS.items():
        folder = tmp_path_factory.mktemp("street")
        build_street(folder, angle)
        (folder / "street.sumocfg").write_text('<configuration><input><net-file value="street.net.xml"/></input>'
                                               "</configuration>")
        out[name] = folder / "street.sumocfg"
    return out


class Probe:
    """After the reset and every step: the ego's distance in SUMO from its lane's centre line
    (sumo_route.lane_on: sumolib's shapes, in a junction the route's internal lane), and where
    SUMO has the bus (its lane, and its centre in the road frame)."""

    def __init__(self):
        self.offsets, self.bus_lanes, self.bus_centres = [], set(), []
        self.net = self.route = None

    def __call__(self, world) -> None:
        tr = world.traci
        if self.net is None:
            self.net = read_net(world.net_file, internal=True)
            self.route = build_route(self.net, list(world.route.edges))
        if EGO_ID in tr.vehicle.getIDList():
            fx, fy = tr.vehicle.getPosition(EGO_ID)
            h = math.radians(90.0 - tr.vehicle.getAngle(EGO_ID))
            cx, cy = fx - EGO_LENGTH / 2.0 * math.cos(h), fy - EGO_LENGTH / 2.0 * math.sin(h)
            self.offsets.append(abs(lane_on(self.net, self.route, world.road.from_sumo(cx, cy)[0], cx, cy)[1]))
        self.bus_lanes.add(tr.vehicle.getLaneID("occluder0"))
        front, angle = tr.vehicle.getPosition("occluder0"), tr.vehicle.getAngle("occluder0")
        self.bus_centres.append(world.road.centre(front, angle, tr.vehicle.getLength("occluder0"))[:2])


EGO_ID = "ego"


def _street_run(config: Path, present: bool):
    """The bus-stop turn's scene on the straight street: the ego from s = 20 m, the bus in the bay
    at s = 100 m (centre), the site on the kerb 3 m past its front; the driver free to move
    laterally (the road frame's y matters too)."""
    scenario = load_scenario(TURN, [f'world.sumo_config="{config}"', 'ego.edges=["ab"]', "ego.x=20.0",
                                    "world.sumo_warmup=0.0", "world.occluders[0].x=100.0",
                                    "world.pedestrian_sites[0].x=109.0", f"world.pedestrian_sites[0].present={str(present).lower()}",
                                    "ego.lateral=true", "duration=14.0"])
    world, probe = make_world(scenario), Probe()
    try:
        traj = run_episode(world, make_agent(scenario, 0), scenario, 0, observer=probe)
        framed = world.road.route is not None
    finally:
        world.close()
    return traj, probe, framed


@pytest.mark.parametrize("present", [False, True], ids=["absent", "present"])
def test_the_street_turned_to_minus_x_and_minus_y_is_driven_as_along_plus_x(streets, present):
    """Along +x the road frame is SUMO's (shifted); along -x and -y it is the route's lane frame.
    The drive is the same in the frame (speeds and lateral positions to 0.05, the same resolve
    time): the ego slows for the site the bus hides (absent) or stops short of the pedestrian who
    steps out there and lets it cross (present); in SUMO the bus stands in the bus bay (a lane
    closed to its class), at its road-frame place, and the ego's distance from its lane's centre
    is the CSV's |y| (to 1 cm; the driver's own lateral moves, up to 0.9 m here, are the same in
    every direction), and the net's lanes are drawn in the frame where they are along +x."""
    runs = {name: _street_run(config, present) for name, config in streets.items()}
    base, _, framed = runs["+x"]
    assert not framed
    v0, y0 = base.column("speed"), base.column("y")
    if present:
        assert base.metrics["min_speed"] < 1.0 and base.metrics["min_ped_gap"] > 1.0
    else:
        t_seen = base.metrics["resolve_time"]
        assert v0[base.column("t") < t_seen].min() < 6.0 and v0[-1] > v0.min() + 2.0  # slows, then goes on
    for name, (traj, probe, framed) in runs.items():
        assert framed == (name != "+x")
        assert np.abs(traj.column("speed") - v0).max() <= 0.05, name
        assert np.abs(traj.column("y") - y0).max() <= 0.05, name
        assert traj.metrics["resolve_time"] == base.metrics["resolve_time"], name
        assert not traj.metrics["collision"] and not traj.metrics["conflict"], name
        assert probe.bus_lanes == {"ab_1"}, name  # the bus bay
        assert np.allclose(probe.bus_centres, [(100.0, -3.2)], atol=0.01), name
        assert np.allclose(probe.offsets, np.abs(traj.column("y")), atol=0.01), name  # SUMO's lane offset is |y|
        assert len(traj.road) == len(base.road) == 5, name  # the lanes drawn (the sidecar's road), in the frame
        for line, line0 in zip(traj.road, base.road):
            assert np.allclose(line["centre"], line0["centre"], atol=0.01), name


def test_from_crossings_on_a_turning_route_are_its_crossings_in_its_lane_frame():
    """On the bus-stop turn (off +x) the sites of "from_crossings" are the crossings ahead of the
    ego's start in route order, as (s, r) of each crossing's end on the route's right, which maps
    back to that end in SUMO; the one behind the start (at w1, s = 100 m) is left out."""
    scenario = load_scenario(TURN, ['world.pedestrian_sites="from_crossings"'])
    setup = prepare(scenario, "")
    ends = crossing_sites(setup.net, list(setup.route.edges))
    assert [c.crossing for c in ends] == [":w1_c0", ":J_c3", ":J_c0", ":n1_c0"]
    sites = setup.sites
    assert [round(p.x, 1) for p in sites] == [194.6, 205.7, 301.8] and not any(p.present for p in sites)
    for site, end in zip(sites, ends[1:]):
        assert setup.route.frame.to_sumo(site.x, site.y)[:2] == pytest.approx((end.x, end.y), abs=1e-6)
    assert [w.crossing for w in setup.walks] == [":J_c3", ":J_c0", ":n1_c0"]  # each person over its crossing


def test_validate_says_ok_to_the_turning_scenarios(capsys):
    assert main(["validate", str(TURN), str(TURN_PRESENT)]) == 0
    out = capsys.readouterr().out.strip().splitlines()
    assert len(out) == 2 and all(line.startswith("ok ") for line in out)


def test_an_occluder_sumo_cannot_put_on_a_lane_is_one_line(streets):
    from aif_traffic.scenario import ScenarioError

    scenario = load_scenario(TURN, [f'world.sumo_config="{streets["-y"]}"', 'ego.edges=["ab"]', "ego.x=20.0",
                                    "world.sumo_warmup=0.0", "world.occluders[0].x=100.0", "world.occluders[0].y=9.5",
                                    "world.pedestrian_sites[0].x=109.0", "duration=1.0"])
    world = make_world(scenario)
    try:
        with pytest.raises(ScenarioError, match=r"world.occluders\[0\]: expected a place on a lane of the ego's route"):
            world.reset(0)
    finally:
        world.close()


@pytest.mark.slow
@pytest.mark.parametrize("path", [TURN, TURN_PRESENT], ids=["absent", "present"])
def test_the_bus_stop_turn_reaches_its_end_in_its_lane_at_green(path, tmp_path):
    """The shipped turn, seed 0, with fcd-output: the ego turns left at the green of J (at 35 s
    of SUMO's time), slows for the site the bus hides, stops short of a pedestrian who is there,
    stays within 0.5 m of its lane's centre in SUMO through the turn, touches nothing and leaves
    the network at its route's end."""
    scenario = load_scenario(path)
    run = SumoRun(folder=tmp_path, stem="seed0", fcd=True)
    world, probe = make_world(scenario, sumo_run=run), Probe()
    lights = []
    try:
        traj = run_episode(world, make_agent(scenario, 0), scenario, 0,
                           observer=lambda w: (probe(w), lights.append((w.state["x"], w.traci.trafficlight
                                                                        .getRedYellowGreenState("J")[12]))))
        arrived = world._arrived
    finally:
        world.close()
    m = traj.metrics
    assert arrived and not m["collision"] and not m["conflict"] and not m["lane_exit"]
    assert max(probe.offsets) <= 0.5 and probe.bus_lanes == {"n_out1_1"}
    at_line = [state for x, state in lights if 190.3 - 2.0 <= x <= 190.3 + 2.0]  # its front at J's stop line
    assert at_line and set(at_line) <= {"g", "G"}
    if scenario.world.pedestrian_sites[0].present:
        assert m["min_speed"] < 1.0 and m["min_ped_gap"] > 1.0
    else:
        assert m["min_speed"] < 3.0 and traj.column("speed")[-1] > 9.0
    assert (tmp_path / "seed0.fcd.xml").stat().st_size > 0


@pytest.mark.parametrize("direction", ["+x", "-y"])
def test_the_ego_leaves_sumo_at_its_routes_end_and_the_run_goes_on(streets, direction):
    """The ego 12 m before the street's end at 10 m/s: its front passes the end in the second
    second; from then on SUMO has no ego (it does not stand off the net), and the run's rows go
    on to the scenario's duration."""
    scenario = load_scenario(TURN, [f'world.sumo_config="{streets[direction]}"', 'ego.edges=["ab"]', "ego.x=185.0",
                                    "world.sumo_warmup=0.0", "world.occluders=[]", "world.pedestrian_sites[0].x=100.0",
                                    "duration=3.0"])
    world, seen = make_world(scenario), []
    try:
        traj = run_episode(world, make_agent(scenario, 0), scenario, 0,
                           observer=lambda w: seen.append(EGO_ID in w.traci.vehicle.getIDList()))
    finally:
        world.close()
    fronts = traj.column("x") + EGO_LENGTH / 2.0
    assert len(traj.rows) == scenario.steps + 1 and fronts[-1] > 200.0 + 5.0
    assert seen == [bool(f <= 200.0) for f in fronts]  # in SUMO until its front passes the end (at 200 m)


def test_the_bus_stop_turn_with_a_red_on_arrival_stops_at_the_line_then_turns_on_green():
    """With 10 s of warmup instead of 28 the light of the ego's left turn (J, link 12) is red
    until 25 s of SUMO's time, 15 s into the run: the driver sees it (Observation.stop_lines),
    stops with its front behind J's stop line (s = 192.8 m) and stands there, turns on the green
    and then meets the pedestrian as at the shipped timing (stops short of it, lets it cross,
    touches nothing)."""
    scenario = load_scenario(TURN_PRESENT, ["world.sumo_warmup=10.0", "duration=33.0"])
    world = make_world(scenario)
    seen = []  # per step: the ego's front (road x), the light of its link, what the driver was told
    try:
        def observe(w):
            state = w.traci.trafficlight.getRedYellowGreenState("J")[12]
            seen.append((w.state["x"] + EGO_LENGTH / 2.0, state, w.traci.simulation.getTime()))

        traj = run_episode(world, make_agent(scenario, 0), scenario, 0, observer=observe)
        runs = world.red_light_runs
        (line,) = world.route.stop_lines
    finally:
        world.close()
    assert line.s == pytest.approx(192.8, abs=0.01) and runs == 0
    red = [(front, t) for front, state, t in seen if state in "rRyYu"]
    assert red and max(front for front, _ in red) <= line.s  # never over the line while red
    standing = [t for (front, state, t), (front1, _, _) in zip(seen, seen[1:]) if state == "r" and front1 - front < 0.01
                and line.s - front1 < 1.5]
    assert len(standing) >= 5  # it stood at the line (at least 1 s)
    assert seen[-1][0] > 260.0  # turned on the green and drove on past the site
    m = traj.metrics
    assert not m["collision"] and not m["conflict"] and m["min_ped_gap"] > 1.0
    assert m["red_lights"] == 0 and not traj.column("red_light").any()  # stopped at the red: none in the CSV either
    x, v = traj.column("x"), traj.column("speed")
    assert v[(x + EGO_LENGTH / 2.0 > line.s) & (x < 258.0)].min() < 1.0  # stops short of the pedestrian


@pytest.mark.parametrize("acceleration", [0.0, -6.0])
def test_a_red_light_run_is_a_csv_row_and_counted_as_in_the_traffic_world(acceleration):
    """The bus-stop turn with 10 s of warmup: J's light for the ego's left turn is red until 15 s
    into the run.  A scripted ego from s = 170 m at 10 m/s that keeps its speed crosses J's stop
    line (s = 192.8 m) in the third second: the CSV's ``red_light`` is 1 in that step's row only
    and ``red_lights`` is 1, as the world counted (``red_light_runs``); braking at 6 m/s^2 it
    stands before the line: ``red_lights`` 0.  The column is the last of the SUMO run's header."""
    scenario = load_scenario(TURN, ["world.sumo_warmup=10.0", "ego.x=170.0", "duration=4.0"])
    world = make_world(scenario)
    try:
        traj = run_episode(world, ScriptedDriver(Action(acceleration=acceleration)), scenario, 0)
        counted = world.red_light_runs
        (line,) = world.route.stop_lines
    finally:
        world.close()
    assert traj.columns == columns_for(scenario, "sumo") and traj.columns[-1] == "red_light"
    fronts, red = traj.column("x") + EGO_LENGTH / 2.0, traj.column("red_light")
    crossed = np.flatnonzero((fronts[:-1] <= line.s) & (fronts[1:] > line.s)) + 1  # the row after the crossing
    if acceleration == 0.0:
        assert crossed.tolist() == [11] and np.flatnonzero(red).tolist() == [11]
        assert traj.metrics["red_lights"] == counted == 1
    else:
        assert fronts.max() < line.s - 5.0 and not red.any()
        assert traj.metrics["red_lights"] == counted == 0


def test_the_lights_of_a_route_along_plus_x_are_its_lane_frames_at_sumo_x():
    """The occlusion world's stop lines (EgoRoute.stop_lines, road x): on grid's row 0 (along +x,
    the road frame SUMO's shifted) the light of B0 at SUMO x of the ego lane's end, the same light,
    link and place as the route's lane frame has it; on the bus-stop turn (a lane frame) J's at its s."""
    grid = load_scenario(TURN, ['world.sumo_config="../sumo_nets/grid/grid.sumocfg"', "world.lane_width=3.2",
                                'ego.edges=["left0A0", "A0B0", "B0C0", "C0right0"]', "ego.x=20.0", "world.occluders=[]",
                                'world.pedestrian_sites="from_crossings"'])
    setup = prepare(grid, "")
    assert setup.route.frame.route is None
    framed = build_route(read_net(setup.files.net, internal=True), list(setup.route.edges))
    links = lambda lines: [(line.tls, line.link) for line in lines]  # noqa: E731
    assert links(setup.route.stop_lines) == links(framed.stop_lines) == [("B0", 10)]
    x, _, _ = framed.frame.to_world(framed.stop_lines[0].s, 0.0)
    assert setup.route.stop_lines[0].s == pytest.approx(float(x), abs=1e-9)
    (line,) = prepare(load_scenario(TURN), "").route.stop_lines
    assert (line.tls, line.link) == ("J", 12) and line.s == pytest.approx(192.8, abs=0.01)
