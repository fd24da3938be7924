"""Pedestrian sites on SUMO: a site's person enters at the sidewalk point nearest the site and
crosses there (over the net's crossing, or straight across mid-block), and the sites of
``pedestrian_sites = "from_crossings"`` are the crossings on the ego's route in route order."""

import math
from pathlib import Path

import numpy as np
import pytest
import sumolib

from aif_traffic.adapters import make_world
from aif_traffic.adapters.sumo_net import read_net
from aif_traffic.adapters.sumo_sites import site_walk
from aif_traffic.records import Action
from aif_traffic.scenario import ScenarioError, load_scenario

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
