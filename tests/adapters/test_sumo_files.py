"""SUMO's own files are honoured: the .sumocfg's net, route and additional files, the ego's route
from the scenario (ego.route / ego.edges, depart_pos, depart_speed), vehicle types added by the
package, and one-line errors from `validate` and `run` alike for what the net cannot do."""

import json
import math
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from aif_traffic.adapters import check_world, make_world
from aif_traffic.cli import main
from aif_traffic.models import make_agent
from aif_traffic.resources import SCENARIOS, SUMO_NETS
from aif_traffic.runner import run_scenario
from aif_traffic.scenario import EGO_LENGTH, load_scenario

pytest.importorskip("libsumo")
sumo = pytest.importorskip("sumo")
BIN = Path(sumo.SUMO_HOME) / "bin"
PEDESTRIAN = SCENARIOS / "occlusion_pedestrian_sumo.toml"  # occlusion model, a present person at x = 39 m
TIMESHARING = SCENARIOS / "timesharing_baseline.toml"
BUS_STOP_TURN = SCENARIOS / "occlusion_bus_stop_turn_sumo.toml"  # occlusion model on a route off +x
ROUTE_WITHOUT_TYPES = '<routes>\n    <route id="main" edges="wc ce"/>\n</routes>\n'


def _config(folder: Path, net: str, routes: str = "", additional: str = "") -> Path:
    """A .sumocfg in ``folder`` naming its files relative to it (empty: no such option)."""
    options = [f'<net-file value="{net}"/>'] + [f'<{k} value="{v}"/>' for k, v in
                                                 (("route-files", routes), ("additional-files", additional)) if v]
    path = folder / "run.sumocfg"
    path.write_text("<configuration>\n    <input>\n        " + "\n        ".join(options) + "\n    </input>\n</configuration>\n")
    return path


def _netconvert(folder: Path, nodes: str, edges: str) -> Path:
    (folder / "n.nod.xml").write_text(f"<nodes>{nodes}</nodes>")
    (folder / "n.edg.xml").write_text(f"<edges>{edges}</edges>")
    subprocess.run([str(BIN / "netconvert"), "-n", "n.nod.xml", "-e", "n.edg.xml", "-o", "road.net.xml",
                    "--offset.disable-normalization", "true"], cwd=folder, check=True, capture_output=True)
    return _config(folder, "road.net.xml")


def _edge(eid: str, a: str, b: str) -> str:
    return f'<edge id="{eid}" from="{a}" to="{b}" numLanes="1" width="3.0"/>'


@pytest.fixture(scope="module")
def worlds(tmp_path_factory) -> dict[str, Path]:
    """Configurations of networks not written for this package: the occlusion street under another
    name in a subfolder with a route file of its own (no vehicle types, no route 'east'), a diagonal
    road, a one-way straight road and a netgenerate grid."""
    root = tmp_path_factory.mktemp("sumo_worlds")
    out = {}
    (root / "mine" / "nets").mkdir(parents=True)
    (root / "mine" / "demand").mkdir()
    shutil.copy(SUMO_NETS / "occlusion" / "occlusion.net.xml", root / "mine" / "nets" / "street.net.xml")
    (root / "mine" / "demand" / "mine.rou.xml").write_text(ROUTE_WITHOUT_TYPES)
    out["mine"] = _config(root / "mine", "nets/street.net.xml", routes="demand/mine.rou.xml")
    for name in ("diagonal", "one_way", "grid", "no_net", "no_routes", "bad_route"):
        (root / name).mkdir()
    nodes = '<node id="n0" x="0" y="0"/><node id="n1" x="100" y="100"/><node id="n2" x="200" y="200"/>'
    out["diagonal"] = _netconvert(root / "diagonal", nodes, "".join(
        [_edge("a", "n0", "n1"), _edge("b", "n1", "n2"), _edge("-a", "n1", "n0"), _edge("-b", "n2", "n1")]))
    out["one_way"] = _netconvert(root / "one_way", '<node id="w" x="-100" y="0"/><node id="e" x="300" y="0"/>',
                                 _edge("e", "w", "e"))
    subprocess.run([str(BIN / "netgenerate"), "--grid", "--grid.number", "4", "--default.lanewidth", "3.0",
                    "-o", "grid.net.xml"], cwd=root / "grid", check=True, capture_output=True)
    out["grid"] = _config(root / "grid", "grid.net.xml")
    out["no_net"] = _config(root / "no_net", "nets/none.net.xml")
    shutil.copy(SUMO_NETS / "occlusion" / "occlusion.net.xml", root / "no_routes" / "street.net.xml")
    out["no_routes"] = _config(root / "no_routes", "street.net.xml", routes="missing.rou.xml")
    shutil.copy(SUMO_NETS / "occlusion" / "occlusion.net.xml", root / "bad_route" / "street.net.xml")
    (root / "bad_route" / "bad.rou.xml").write_text('<routes><route id="main" edges="wc nope"/></routes>')
    out["bad_route"] = _config(root / "bad_route", "street.net.xml", routes="bad.rou.xml")
    return out


def _sets(config: Path, *extra: str) -> list[str]:
    return [f'world.sumo_config="{config}"', *extra]


def test_a_config_whose_net_has_another_name_in_a_subfolder_runs(worlds):
    """The net and route files the .sumocfg names (not <stem>.net.xml beside it), a route of the
    user's (not 'east') and no vehicle types in the user's files: the present person (of the
    package's type walker) steps out, is seen and is not hit, as on the shipped files."""
    scenario = load_scenario(PEDESTRIAN, _sets(worlds["mine"], 'ego.route="main"', "duration=8.0"))
    traj = run_scenario(scenario, seed=0)
    m = traj.metrics
    assert traj.backend == "sumo" and not m["collision"] and not m["conflict"]
    assert traj.column("p_pedestrian")[-1] == 1.0 and m["resolve_time"] == pytest.approx(5.8)
    assert m["min_ped_gap"] >= 4.5 - EGO_LENGTH / 2.0 - 0.3


def test_the_ego_route_from_edges_needs_no_route_file(worlds):
    config = _config(worlds["mine"].parent / "nets", "street.net.xml")  # no route-files at all
    traj = run_scenario(load_scenario(PEDESTRIAN, _sets(config, 'ego.edges=["wc", "ce"]', "duration=1.0")), seed=0)
    assert traj.backend == "sumo" and traj.column("x")[-1] == pytest.approx(10.0, abs=1.0)


def test_the_package_adds_the_types_the_files_do_not_define_and_theirs_win(worlds):
    ours = make_world(load_scenario(PEDESTRIAN, _sets(worlds["mine"], 'ego.route="main"')))
    try:
        ours.reset(0)
        vt = ours.traci.vehicletype
        assert (vt.getLength("ego"), vt.getWidth("ego"), vt.getMinGap("ego")) == (EGO_LENGTH, 2.0, 0.0)
        assert vt.getVehicleClass("parked") == "passenger" and vt.getVehicleClass("walker") == "pedestrian"
        assert (vt.getLength("walker"), vt.getWidth("walker")) == (0.6, 0.6)
    finally:
        ours.close()
    theirs = make_world(load_scenario(PEDESTRIAN))  # the shipped route file defines all three
    try:
        theirs.reset(0)
        assert theirs.traci.vehicletype.getVehicleClass("parked") == "bus"  # occlusion.rou.xml's own
    finally:
        theirs.close()


def test_depart_pos_and_depart_speed_place_the_ego():
    """The front bumper 110 m along wc (which starts at x = -100 m): the centre at x = 7.5 m."""
    scenario = load_scenario(PEDESTRIAN, ["ego.depart_pos=110.0", "ego.depart_speed=5.0", "duration=0.4"])
    traj = run_scenario(scenario, seed=0)
    assert traj.column("x")[0] == pytest.approx(110.0 - 100.0 - EGO_LENGTH / 2.0)
    assert traj.column("speed")[0] == 5.0


def _polyline_distance(shape, p: np.ndarray) -> float:
    """[m] from point p to a polyline (its segments)."""
    pts = np.asarray(shape, dtype=float)
    a, d = pts[:-1], np.diff(pts, axis=0)
    t = np.clip(np.einsum("ij,ij->i", p - a, d) / np.maximum(np.einsum("ij,ij->i", d, d), 1e-12), 0.0, 1.0)
    return float(np.min(np.linalg.norm(p - (a + t[:, None] * d), axis=1)))


def _sumo_lane_distance(lanes: list, world) -> tuple[float, str]:
    """[m] from the ego's centre in SUMO (its front less half its length along SUMO's angle) to the
    nearest centre line of ``lanes`` (sumolib lanes), and that lane's id."""
    x, y = world.traci.vehicle.getPosition("ego")
    h = math.radians(90.0 - world.traci.vehicle.getAngle("ego"))
    centre = np.array([x - EGO_LENGTH / 2.0 * math.cos(h), y - EGO_LENGTH / 2.0 * math.sin(h)])
    dist, lane = min((_polyline_distance(lane.getShape(), centre), lane.getID()) for lane in lanes)
    return dist, lane


@pytest.mark.parametrize("net,edges", [("diagonal", ["a", "b"]), ("grid", ["A0B0", "B0B1", "B1C1"])],
                         ids=["diagonal", "grid_left_then_right"])
def test_the_time_sharing_ego_drives_a_route_off_the_x_axis_in_its_lane_frame(worlds, net, edges):
    """On a diagonal road and through a left and a right turn at a netgenerate grid's junctions the
    ego follows its route's lane frame: its distance in SUMO from the nearest lane centre is the
    CSV's |y| (to 5 cm: in a junction's turn the frame's headings are interpolated between the
    straight segments SUMO draws it with), at most 0.5 m; it reaches the route's last edge and
    never leaves its lane."""
    import sumolib

    sets = _sets(worlds[net], 'world.backend="sumo"', "world.lane_width=3.0", f"ego.edges={json.dumps(edges)}",
                 "ego.x=10.0", "duration=24.0")
    scenario = load_scenario(TIMESHARING, sets)
    world = make_world(scenario)
    sumo_net = sumolib.net.readNet(str(world.net_file), withInternal=True)
    lanes = [lane for e in sumo_net.getEdges(withInternal=True) for lane in e.getLanes()
             if lane.allows("passenger") and len(lane.getShape()) > 1 and lane.getLength() > 0.1]
    agent = make_agent(scenario, 0)
    obs = world.reset(0)
    agent.reset(obs)
    seen = set()
    try:
        for _ in range(scenario.steps):
            action, _ = agent.act(obs)
            obs = world.step(action)
            truth = world.ground_truth()
            dist, lane = _sumo_lane_distance(lanes, world)
            seen.add(lane)
            assert dist == pytest.approx(abs(truth.y), abs=0.05), (world.t, lane)
            assert dist <= 0.5, (world.t, lane)  # issue 14: within 0.5 m of its lane's centre
            assert not truth.lane_exit and not truth.collision
    finally:
        world.close()
    assert edges[-1] + "_0" in seen  # to the route's last edge
    assert any(lane.startswith(":") for lane in seen) == (net == "grid")  # through the grid's junctions' turns


def test_a_netgenerate_grid_row_runs_with_the_time_sharing_model(worlds):
    sets = _sets(worlds["grid"], 'world.backend="sumo"', "world.lane_width=3.0", 'ego.edges=["A0B0", "B0C0", "C0D0"]',
                 "ego.x=10.0", "duration=4.0")
    traj = run_scenario(load_scenario(TIMESHARING, sets), seed=0)
    assert traj.backend == "sumo" and traj.metrics["lane_exits"] == 0 and not traj.metrics["collision"]


def test_a_short_route_is_a_warning(capsys):
    assert main(["validate", "urban_bus_stop", "--set", "duration=60.0"]) == 0
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "warning" in err[0] and "ego.route" in err[0] and "580 m" in err[0]
    assert check_world(load_scenario("urban_bus_stop")).warnings == ()


# (scenario, overrides given the worlds, the file and the key the error names)
BAD = [
    ("unknown_route", PEDESTRIAN, lambda w: ['ego.route="nope"'], ["occlusion_pedestrian_sumo.toml", "ego.route"]),
    ("missing_edge", PEDESTRIAN, lambda w: ['ego.edges=["wc", "nope"]'], ["ego.edges[1]", "edges of the network"]),
    ("edges_not_connected", PEDESTRIAN, lambda w: ['ego.edges=["ce", "wc"]'], ["ego.edges[1]", "connects from 'ce'"]),
    ("net_file_missing", PEDESTRIAN, lambda w: _sets(w["no_net"]), ["run.sumocfg", "input/net-file", "none.net.xml"]),
    ("route_file_missing", PEDESTRIAN, lambda w: _sets(w["no_routes"]), ["run.sumocfg", "input/route-files"]),
    ("route_with_a_missing_edge", PEDESTRIAN, lambda w: _sets(w["bad_route"], 'ego.route="main"'),
     ["bad.rou.xml", "route[@id='main']/edges", "nope"]),
    ("no_default_route", PEDESTRIAN, lambda w: _sets(w["mine"]), ["occlusion_pedestrian_sumo.toml", "ego.route", "east"]),
    ("lane_width", PEDESTRIAN, lambda w: ["world.lane_width=3.5"], ["world.lane_width", "occlusion.net.xml"]),
    ("depart_pos_off_the_edge", PEDESTRIAN, lambda w: ["ego.depart_pos=500.0"], ["ego.depart_pos", "137.5"]),
    ("start_off_the_route", PEDESTRIAN, lambda w: ["ego.x=-150.0"], ["ego.x", "-100 to 400"]),
    ("depart_pos_onto_the_site", PEDESTRIAN, lambda w: ["ego.depart_pos=137.0"], ["world.pedestrian_sites[0].x"]),
    ("site_far_from_the_route", PEDESTRIAN, lambda w: ["world.pedestrian_sites[0].y=-12.5"],
     ["occlusion_pedestrian_sumo.toml", "world.pedestrian_sites[0].y", "at most 10 m from its lane's centre", "-12.5"]),
    ("site_past_the_route_frame", BUS_STOP_TURN, lambda w: ["world.pedestrian_sites[0].x=420.0"],
     ["occlusion_bus_stop_turn_sumo.toml", "world.pedestrian_sites[0].x", "lane frame's s from 0 to 399.792 m", "420"]),
    ("occluder_far_from_the_route_frame", BUS_STOP_TURN, lambda w: ["world.occluders[0].y=14.0"],
     ["occlusion_bus_stop_turn_sumo.toml", "world.occluders[0].y", "at most 10 m"]),
    ("route_frame_lane_width", TIMESHARING, lambda w: _sets(w["grid"], 'world.backend="sumo"', "world.lane_width=3.5",
                                                             'ego.edges=["A0B0", "B0B1"]'),
     ["timesharing_baseline.toml", "world.lane_width", "A0B0_0", "(3 m)"]),
    ("start_off_the_route_frame", TIMESHARING, lambda w: _sets(w["grid"], 'world.backend="sumo"',
                                                                'ego.edges=["A0B0", "B0B1"]', "ego.x=500.0"),
     ["ego.x", "lane frame's s from 0 to"]),
    ("site_without_a_far_sidewalk", PEDESTRIAN, lambda w: _sets(w["one_way"], 'ego.edges=["e"]'),
     ["world.pedestrian_sites[0]", "a sidewalk across the road within 40 m", "or a crossing within 4 m"]),
]


def _one_line(capsys, status: int, needles: list[str]) -> None:
    err = capsys.readouterr().err
    lines = err.strip().splitlines()
    assert status == 2 and len(lines) == 1 and "Traceback" not in err, err
    assert lines[0].startswith("aif-traffic: error: "), lines[0]
    for needle in needles:
        assert needle in lines[0], lines[0]


@pytest.mark.parametrize("command", ["validate", "run"])
@pytest.mark.parametrize("scenario,sets,needles", [c[1:] for c in BAD], ids=[c[0] for c in BAD])
def test_what_the_net_cannot_do_is_one_line_from_validate_and_run(worlds, tmp_path, capsys, command, scenario, sets,
                                                                   needles):
    args = [command, str(scenario)] + [a for s in sets(worlds) for a in ("--set", s)]
    _one_line(capsys, main(args + (["--out", str(tmp_path / "out")] if command == "run" else [])), needles)
    assert not (tmp_path / "out").exists() or not any((tmp_path / "out").rglob("*.csv"))


def test_the_occlusion_scene_on_a_diagonal_road_validates_and_its_bus_on_the_ego_lane_is_one_line(worlds, tmp_path):
    """A diagonal road (off +x: the occlusion scene in its route's lane frame) of one lane per
    direction: the scenario validates, and the run refuses the bus SUMO has to put on the ego's
    own lane (there is no lane beside it; SUMO would count the ego passing it as a collision) in
    one line naming the file and the occluder."""
    args = [str(PEDESTRIAN), "--set", f'world.sumo_config="{worlds["diagonal"]}"', "--set", 'ego.edges=["a", "b"]']
    for command, status in (("validate", 0), ("run", 2)):
        proc = subprocess.run([sys.executable, "-m", "aif_traffic.cli", command, *args, "--out", str(tmp_path)][
                              : None if command == "run" else -2], capture_output=True, text=True, cwd=tmp_path,
                              timeout=300)
        assert proc.returncode == status and "Traceback" not in proc.stderr, proc.stderr
        if command == "run":
            lines = proc.stderr.strip().splitlines()
            assert len(lines) == 1 and lines[0].startswith("aif-traffic: error: ") and str(PEDESTRIAN) in lines[0] and "world.occluders[0]" in lines[0], proc.stderr
            assert "on a_0" in lines[0] and "lane beside the ego's" in lines[0], lines[0]
