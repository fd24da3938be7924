"""Buildings as occluders of Scenario 1 on SUMO (issue 14): the building polygons of the
configuration's additional files block the line of sight to a pedestrian site, in the world's
sensor and in the driver's model, along +x (SUMO's frame shifted) and in a route's lane frame."""

import math
from pathlib import Path

import numpy as np
import pytest

from aif_traffic.adapters import make_world
from aif_traffic.adapters.sumo_buildings import road_walls
from aif_traffic.adapters.sumo_net import RoadFrame
from aif_traffic.adapters.sumo_route import densify
from aif_traffic.cli import main
from aif_traffic.models import make_agent
from aif_traffic.route import RouteFrame
from aif_traffic.runner import run_episode
from aif_traffic.scenario import load_scenario
from tests.adapters.test_sumo_occlusion_frame import build_street  # the street: sidewalk, bus bay, the ego's lane

pytest.importorskip("libsumo")
pytest.importorskip("sumo")
ROOT = Path(__file__).resolve().parents[2]
TURN = ROOT / "scenarios" / "occlusion_bus_stop_turn_sumo.toml"
# a building behind the sidewalk on the right, x 40-107 m, 0.2 m back from it (road y -7.0 to -20.0 m);
# the site (109, -9) is the mouth of a passage 2 m past its corner, hidden from the ego's centre until x = 100 m
LANE_Y = -1.6  # SUMO y of the ego lane's centre on the street along +x
BUILDING = [(40.0, -7.0), (107.0, -7.0), (107.0, -20.0), (40.0, -20.0)]  # road frame
SITE = (109.0, -9.0)
REVEALED = 100.0  # [m] the ego's x from which the site is in sight: 107 = x + (109 - x) 7 / 9


def _street(folder: Path, angle: float, building: bool) -> Path:
    """The 200 m street from (0, 0) along ``angle`` [rad], with the building (rotated with it) in
    an additional file when ``building``."""
    c, s = math.cos(angle), math.sin(angle)
    rot = lambda x, y: (c * x - s * y, s * x + c * y)  # noqa: E731
    build_street(folder, angle)
    shape = " ".join("{:.6f},{:.6f}".format(*rot(x, y + LANE_Y)) for x, y in BUILDING)
    (folder / "b.poly.xml").write_text(f'<additional><poly id="house" type="building" color="grey" fill="1" '
                                       f'shape="{shape}"/></additional>')
    extra = '<additional-files value="b.poly.xml"/>' if building else ""
    (folder / "street.sumocfg").write_text(f'<configuration><input><net-file value="street.net.xml"/>{extra}</input>'
                                           "</configuration>")
    return folder / "street.sumocfg"


@pytest.fixture(scope="module")
def streets(tmp_path_factory) -> dict[str, Path]:
    return {(name, building): _street(tmp_path_factory.mktemp("street"), angle, building)
            for name, angle, building in (("+x", 0.0, True), ("+x", 0.0, False), ("-y", -math.pi / 2.0, True))}


def _run(config: Path):
    """The bus-stop turn's driver on the street without its bus: the ego from x = 20 m at 10 m/s,
    the site at the passage (no pedestrian there)."""
    scenario = load_scenario(TURN, [f'world.sumo_config="{config}"', 'ego.edges=["ab"]', "ego.x=20.0",
                                    "world.sumo_warmup=0.0", "world.occluders=[]",
                                    f"world.pedestrian_sites[0].x={SITE[0]}", f"world.pedestrian_sites[0].y={SITE[1]}",
                                    "duration=12.0"])
    world = make_world(scenario)
    try:
        traj = run_episode(world, make_agent(scenario, 0), scenario, 0)
        walls = world.walls
    finally:
        world.close()
    return traj, walls


def test_a_building_hides_a_site_and_the_driver_slows_for_it_as_behind_a_bus(streets):
    """With the building the site stays hidden until the ego is 9 m before it (the world's
    sensor and the driver's model agree: the site is resolved when the model says it comes into
    view), and the driver slows for it as for a site behind a bus (to under 7 m/s; 5.8 at seed 0), then goes on;
    without the polygon it sees the site from the start and keeps its speed.  The same street
    turned to -y (the walls mapped into the route's lane frame) gives the same drive."""
    hidden, walls = _run(streets["+x", True])
    assert walls.shape == (4, 4) and np.allclose(np.sort(walls[:, [0, 2]].ravel()), [40, 40, 40, 40, 107, 107, 107, 107])
    t, x, v = hidden.column("t"), hidden.column("x"), hidden.column("speed")
    seen = hidden.metrics["resolve_time"]
    assert x[t == seen][0] >= REVEALED and x[t < seen].max() < REVEALED  # resolved once its corner no longer hides the site
    assert v[x < SITE[0]].min() < 7.0 and v[-1] > v.min() + 2.0  # slows for the hidden site, then goes on
    open_street, walls = _run(streets["+x", False])
    assert walls.shape == (0, 4)
    assert open_street.metrics["resolve_time"] == 0.0 and open_street.column("speed").min() > 9.5
    turned, walls = _run(streets["-y", True])
    assert walls.shape == (4, 4)
    assert np.abs(turned.column("speed") - v).max() <= 0.05 and turned.metrics["resolve_time"] == seen


def test_walls_in_a_lane_frame_bend_with_it_and_those_beyond_a_corner_are_left_out():
    """road_walls: along +x the walls shift by the ego lane's y; in a lane frame round a corner
    (east, then north) a wall beside the first leg maps to its (s, r) exactly (pieces joined
    again where the frame is straight), one beside the second leg too, and one on the corner's
    outside, where the frame's (s, r) stand for other points, is dropped."""
    wall = np.array([[10.0, -3.0, 40.0, -3.0]])
    assert np.allclose(road_walls(wall, RoadFrame(-1.6), (0.0, 100.0), 20.0), [[10.0, -1.4, 40.0, -1.4]])
    frame = RouteFrame.from_points(densify([[0.0, 0.0], [50.0, 0.0], [50.0, 50.0]]))  # a point every metre, as SUMO's
    road = RoadFrame(0.0, frame)
    east = road_walls(wall, road, (0.0, 100.0), 20.0)
    assert np.allclose(east, [[10.0, -3.0, 40.0, -3.0]])
    north = road_walls(np.array([[53.0, 10.0, 53.0, 40.0]]), road, (0.0, 100.0), 20.0)
    assert np.allclose(north, [[60.0, -3.0, 90.0, -3.0]])
    outside = road_walls(np.array([[55.0, -10.0, 60.0, -10.0]]), road, (0.0, 100.0), 20.0)  # beyond the corner
    assert outside.shape == (0, 4)
    far = road_walls(np.array([[10.0, -30.0, 40.0, -30.0]]), road, (0.0, 100.0), 20.0)  # 30 m off the route
    assert far.shape == (0, 4)


def test_to_frame_points_is_to_frame_point_by_point():
    frame = RouteFrame.from_points(np.array([[0.0, 0.0], [30.0, 5.0], [50.0, 30.0], [40.0, 60.0]]))
    pts = np.random.default_rng(0).uniform(-20.0, 70.0, (300, 2))
    many = frame.to_frame_points(pts, chunk=64)
    one = np.array([frame.to_frame(*p) for p in pts])
    np.testing.assert_allclose(many, one, rtol=0.0, atol=1e-9)


def test_validate_reads_the_buildings_of_an_occlusion_scenario(streets, tmp_path, capsys):
    """``aif-traffic validate`` of a Scenario 1 file reads its configuration's building polygons:
    ok with a readable one, and one line naming the file and what was expected for a polygon
    sumolib cannot read (no colour)."""
    config = streets["+x", True]
    scenario = tmp_path / "s.toml"
    text = TURN.read_text().replace("../sumo_nets/bus_stop/bus_stop_occlusion.sumocfg", str(config))
    text = text.replace('edges = ["w_in0", "w_in1", "n_out1", "n_out2"]', 'edges = ["ab"]').replace("x = 120.0", "x = 20.0")
    scenario.write_text(text.replace("x = 249.0", "x = 100.0").replace("x = 258.0", "x = 109.0"))
    assert main(["validate", str(scenario)]) == 0
    assert capsys.readouterr().out.startswith("ok ")
    poly = config.parent / "b.poly.xml"
    good = poly.read_text()
    try:
        poly.write_text(good.replace(' color="grey"', ""))
        assert main(["validate", str(scenario)]) != 0
        err = capsys.readouterr().err.strip().splitlines()
        assert len(err) == 1 and "b.poly.xml: poly: expected polygons with the attribute 'color'" in err[0]
    finally:
        poly.write_text(good)
