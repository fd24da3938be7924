"""Pedestrian sites on SUMO: a site's person enters at the sidewalk point nearest the site and
crosses there (over the net's crossing, or straight across mid-block), and the sites of
``pedestrian_sites = "from_crossings"`` are the crossings on the ego's route in route order."""

import math
import re
from pathlib import Path

import numpy as np
import pytest
import sumolib

from aif_traffic.adapters import check_world, make_world
from aif_traffic.adapters.sumo_net import read_net
from aif_traffic.adapters.sumo_sites import site_walk
from aif_traffic.cli import main
from aif_traffic.records import Action
from aif_traffic.scenario import ScenarioError, load_scenario
from tests.adapters.test_sumo_occlusion_frame import TURN, build_street  # the bus-stop turn; a street of no crossing

ROOT = Path(__file__).resolve().parents[2]
GRID_ROW = ['world.sumo_config="../sumo_nets/grid/grid.sumocfg"', "world.lane_width=3.2",
            'ego.edges=["left0A0", "A0B0", "B0C0", "C0right0"]', "ego.x=5.0", 'world.pedestrian_sites="from_crossings"']


def test_a_mid_block_person_enters_at_the_nearest_sidewalk_point_and_walks_straight_across(scenarios_dir):
    """urban_bus_stop with its site moved to x = 260 m, mid-block: the nearest edge ends of the
    sidewalk (j1_m_0, x 157.2-316.5 m) are 56 m and more away; the person appears within 0.5 m of
    the sidewalk point nearest the site and walks straight across the street at x = 260 m."""
    scenario = load_scenario(scenarios_dir / "urban_bus_stop.toml", ["world.pedestrian_sites[0].x=260.0",
                                                                     "world.pedestrian_sites[0].present=true"])
    net = read_net(ROOT / "sumo_nets" / "urban" / "urban.net.xml")
    lane = net.getLane("j1_m_0")
    site = (260.0, -4.8 - 1.6)  # SUMO frame: road y + the ego lane's SUMO y
    pos, _ = lane.getClosestLanePosAndDist(site)
    nearest = np.array(sumolib.geomhelper.positionAtShapeOffset(lane.getShape(), pos))
    ends = [lane.getShape()[0], lane.getShape()[-1]]
    assert min(math.dist(site, e) for e in ends) > 50.0
    world = make_world(scenario)
    try:
        assert world.walks[0].crossing == "" and world.walks[0].edge == "j1_m"
        world.reset(0)
        track = []
        for _ in range(60):
            world.step(Action(acceleration=-6.0 if world.state["x"] > 235.0 else 0.0))
            track.extend(world.pedestrian_positions().values())
        first = track[0] + np.array([0.0, -1.6])  # back to SUMO's frame
        assert np.linalg.norm(first - nearest) < 0.5
        xs, ys = np.array(track)[:, 0], np.array(track)[:, 1]
        assert np.all(np.abs(xs - 260.0) < 0.05) and np.all(np.diff(ys) >= 0.0)
        assert ys.max() > 4.0  # past the ego's carriageway (its lanes: road y -4.8 to 1.6)
        assert not world.ground_truth().collision
    finally:
        world.close()


def test_a_site_at_a_crossing_walks_over_it_from_its_sidewalk():
    """On the occlusion net the site at the crossing's kerb: the person starts 0.5 m before the
    end of wc's sidewalk and walks over the crossing to 3 m along cw's."""
    net = read_net(ROOT / "sumo_nets" / "occlusion" / "occlusion.net.xml")
    walk = site_walk(net, (39.0, -6.5), ("f", "k"))
    assert (walk.edge, walk.pos, walk.crossing, walk.to_edge, walk.arrival) == ("wc", 137.0, ":c_c0", "cw", 3.0)
    back = site_walk(net, (39.0, 3.5), ("f", "k"))
    assert (back.edge, back.pos, back.to_edge, back.arrival) == ("cw", 0.5, "wc", 134.5)


def test_from_crossings_sites_are_the_crossings_on_the_route_in_route_order(scenarios_dir):
    scenario = load_scenario(scenarios_dir / "occlusion_pedestrian_sumo.toml", GRID_ROW)
    assert scenario.world.pedestrian_sites == [] and scenario.world.pedestrian_sites_from_crossings
    world = make_world(scenario)
    net = read_net(ROOT / "sumo_nets" / "grid" / "grid.net.xml")
    route = {"left0A0", "A0B0", "B0C0", "C0right0"}
    expected = []  # east along y = 60 m (the ego lane's centre 58.4 m): each crossing's south end
    for edge in net.getEdges(withInternal=True):
        if edge.getFunction() == "crossing" and route & {e.getID() for e in edge.getCrossingEdges()}:
            (ax, ay), (bx, by) = edge.getLanes()[0].getShape()[0], edge.getLanes()[0].getShape()[-1]
            expected.append((ax, min(ay, by) - 58.4))
    expected.sort()
    sites = [(s.x, s.y) for s in world.scenario.world.pedestrian_sites]
    assert len(sites) == 6 and np.allclose(sites, expected)
    assert [x for x, _ in sites] == pytest.approx([54.8, 65.2, 154.8, 165.2, 254.8, 265.2])
    assert not any(s.present for s in world.scenario.world.pedestrian_sites)
    assert all(w.crossing for w in world.walks)  # each site's person would walk over its crossing


def test_from_crossings_is_one_line_where_it_cannot_be(scenarios_dir):
    with pytest.raises(ScenarioError, match='world.pedestrian_sites: expected sites \\("from_crossings" needs'):
        load_scenario(scenarios_dir / "occlusion_1a.toml", ['world.pedestrian_sites="from_crossings"'])
    past = load_scenario(scenarios_dir / "occlusion_pedestrian_sumo.toml",
                         ['world.pedestrian_sites="from_crossings"', "ego.x=100.0", "world.occluders=[]"])
    with pytest.raises(ScenarioError, match="world.pedestrian_sites: expected a route over at least one of the net's "
                                            "crossings ahead"):
        make_world(past)


def test_from_crossings_runs_with_the_sites_the_world_took(runs):
    """occlusion_pedestrian_sumo with its site taken from the net's one crossing: the crossing's
    kerb end (39, -4) in the road frame, the driver slows for it behind the bus as it does for
    the scenario's own site, and nobody is hit."""
    traj = runs("occlusion_pedestrian_sumo.toml", 0, ('world.pedestrian_sites="from_crossings"', "duration=8.0"))
    sites = traj.scenario.world.pedestrian_sites
    assert [(s.x, s.y, s.present) for s in sites] == [(39.0, -4.0, False)]
    assert not traj.metrics["collision"] and traj.column("speed").min() < 9.0


def _validated_sites(path, overrides: list[str], capsys) -> tuple[str, list[tuple[float, float]]]:
    """(the axes' names, the sites) that ``aif-traffic validate`` prints for a from_crossings scenario."""
    capsys.readouterr()
    assert main(["validate", str(path)] + [a for o in overrides for a in ("--set", o)]) == 0
    (line,) = capsys.readouterr().out.strip().splitlines()
    match = re.search(r"(\d+) sites from the net's crossings at \((\w), (\w)\) = (.*) m\)$", line)
    assert match, line
    sites = [(float(x), float(y)) for x, y in re.findall(r"\((-?[\d.]+), (-?[\d.]+)\)", match.group(4))]
    assert int(match.group(1)) == len(sites)
    return match.group(2) + match.group(3), sites


@pytest.mark.parametrize("case", ["grid row 0", "bus-stop turn"])
def test_validate_reports_the_sites_the_world_takes_from_the_crossings(scenarios_dir, capsys, case):
    """``validate`` of a from_crossings scenario prints the count and the road-frame places of the
    sites the world will use (made, not started: the same sites, to the 0.1 m printed): grid's
    row 0 (along +x: x, y) six, the bus-stop turn (its lane frame: s, r) three."""
    path, overrides = ((scenarios_dir / "occlusion_pedestrian_sumo.toml", GRID_ROW) if case == "grid row 0" else
                       (TURN, ['world.pedestrian_sites="from_crossings"']))
    axes, printed = _validated_sites(path, overrides, capsys)
    scenario = load_scenario(path, overrides)
    world = make_world(scenario)
    try:
        used = [(round(p.x, 1), round(p.y, 1)) for p in world.scenario.world.pedestrian_sites]
    finally:
        world.close()
    assert printed == used and len(used) == (6 if case == "grid row 0" else 3)
    assert axes == ("xy" if case == "grid row 0" else "sr")
    assert check_world(scenario).scenario.world.pedestrian_sites == world.scenario.world.pedestrian_sites


def test_a_route_over_no_crossing_is_the_same_one_line_in_validate_and_run(scenarios_dir, tmp_path, capsys):
    """A straight street with no crossing (two dead ends): ``validate`` and ``run`` of
    from_crossings there fail alike, exit status 2, in one line naming the file and
    world.pedestrian_sites, what was expected and that the route's edges have none; the run
    writes nothing."""
    build_street(tmp_path, 0.0)
    (tmp_path / "street.sumocfg").write_text('<configuration><input><net-file value="street.net.xml"/></input>'
                                             "</configuration>")
    overrides = [f'world.sumo_config="{tmp_path / "street.sumocfg"}"', "world.lane_width=3.2", 'ego.edges=["ab"]',
                 "ego.x=20.0", "world.occluders=[]", 'world.pedestrian_sites="from_crossings"']
    args = [a for o in overrides for a in ("--set", o)]
    path = scenarios_dir / "occlusion_pedestrian_sumo.toml"
    capsys.readouterr()
    lines = []
    for command in (["validate", str(path)], ["run", str(path), "--out", str(tmp_path / "out")]):
        assert main(command + args) == 2
        captured = capsys.readouterr()
        assert captured.out == "" and captured.err.count("\n") == 1 and "Traceback" not in captured.err
        lines.append(captured.err)
    assert lines[0] == lines[1]
    assert lines[0] == (f"aif-traffic: error: {path}: world.pedestrian_sites: expected a route over at least one "
                        "of the net's crossings ahead of the ego's start (from_crossings; more than 4.5 m ahead), "
                        "found none on the route's edges (ego.edges)\n")
    assert not (tmp_path / "out").exists() or not list((tmp_path / "out").rglob("*.*"))


@pytest.mark.parametrize("scenario, overrides, needle", [
    ("occlusion_pedestrian_sumo.toml", ['world.pedestrian_sites="from_crossings"'],
     'world.pedestrian_sites: expected sites ("from_crossings" needs the sumo backend'),
    ("urban_bus_stop.toml", [], 'world.occluders: expected boxes ("from_simulation" needs the sumo backend'),
])
def test_what_only_sumo_gives_on_the_highway_backend_is_one_line(scenarios_dir, tmp_path, capsys, scenario, overrides,
                                                                  needle):
    """``--backend highway`` over a SUMO scenario whose sites come from the net's crossings or whose
    occluders from SUMO's vehicles: one line in validate and run (validate said ok, with 0 sites
    for the first, and the runs failed with an IndexError and an AttributeError)."""
    args = ["--backend", "highway"] + [a for o in overrides for a in ("--set", o)]
    capsys.readouterr()
    for command in (["validate", str(scenarios_dir / scenario)],
                    ["run", str(scenarios_dir / scenario), "--out", str(tmp_path / "out")]):
        assert main(command + args) == 2
        err = capsys.readouterr().err
        assert err.count("\n") == 1 and needle in err and err.strip().endswith("found --backend highway"), err
    assert not (tmp_path / "out").exists()
