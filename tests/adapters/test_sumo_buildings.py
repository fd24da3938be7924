"""Buildings as occluders on SUMO: the additional files' building polygons block the traffic
world's line of sight, in the net's frame."""

from pathlib import Path

import numpy as np
import pytest

from aif_traffic import geometry
from aif_traffic.adapters import make_world
from aif_traffic.adapters.sumo_buildings import building_walls, is_building
from aif_traffic.records import Action
from aif_traffic.scenario import ScenarioError, scenario_from_dict
from aif_traffic.sumo_config import read_files

GRID = Path(__file__).resolve().parents[2] / "sumo_nets" / "grid"
ONE_CAR = """<routes>
    <vType id="car" vClass="passenger" length="4.5" width="1.8"/>
    <vehicle id="south" type="car" depart="0" departSpeed="8" departPos="5"><route edges="B1B0 B0bottom1"/></vehicle>
</routes>
"""


def test_a_wall_blocks_only_the_segments_that_cross_it():
    walls = geometry.polygon_walls([(0.0, 0.0), (2.0, 0.0), (2.0, 2.0), (0.0, 2.0)])
    assert walls.shape == (4, 4) and np.allclose(walls[-1], [0.0, 2.0, 0.0, 0.0])  # closed
    eye = np.array([-1.0, 1.0])
    targets = np.array([[3.0, 1.0], [3.0, 6.0], [-1.0, 5.0], [1.0, -0.5]])
    assert geometry.segments_cross_walls(eye, targets, walls).tolist() == [True, False, False, True]
    assert not geometry.segments_cross_walls(eye, targets, np.zeros((0, 4))).any()


def test_only_building_polygons_are_read(tmp_path):
    poly = tmp_path / "shapes.add.xml"
    poly.write_text('<additional><poly id="b" type="building.yes" color="red" shape="0,0 4,0 4,4 0,4"/>'
                    '<poly id="w" type="water" color="blue" shape="10,0 14,0 14,4"/><busStop id="s" lane="x_0" startPos="1" '
                    'endPos="5"/></additional>')
    cfg = tmp_path / "c.sumocfg"
    cfg.write_text(f'<configuration><input><net-file value="{GRID / "grid.net.xml"}"/>'
                   f'<additional-files value="{poly.name}"/></input></configuration>')
    assert is_building("building") and is_building("building.yes") and not is_building("buildings")
    walls = building_walls(read_files(cfg))
    assert walls.shape == (4, 4) and walls[:, [0, 2]].max() == 4.0
    assert building_walls(read_files(GRID / "grid.sumocfg")).shape == (0, 4)
    assert building_walls(read_files(GRID / "grid_buildings.sumocfg")).shape == (8, 4)
    poly.write_text('<additional><poly id="b" type="building" shape="0,0 4,0 4,4"/></additional>')
    with pytest.raises(ScenarioError, match="shapes.add.xml: poly: expected polygons with the attribute 'color'"):
        building_walls(read_files(cfg))


def _car_track(tmp_path, with_buildings: bool) -> list[tuple[float, bool]]:
    """The ego stands on A0B0 (x = 104.7 m, 55 m west of B0) while one car drives south through
    B0 on B1B0; per step the car's centre y [m] and whether the ego sees it."""
    add = f'<additional-files value="{GRID / "grid.poly.xml"}"/>' if with_buildings else ""
    (tmp_path / "one.rou.xml").write_text(ONE_CAR)
    (tmp_path / "c.sumocfg").write_text(f'<configuration><input><net-file value="{GRID / "grid.net.xml"}"/>'
                                        f'<route-files value="one.rou.xml"/>{add}</input></configuration>')
    scenario = scenario_from_dict({"name": "buildings", "model": "traffic", "duration": 20.0,
                                   "world": {"backend": "sumo", "sumo_config": "c.sumocfg"},
                                   "ego": {"edges": ["A0B0", "B0B1"], "depart_pos": 40.0, "depart_speed": 0.0}},
                                  source=str(tmp_path / "s.toml"))
    world = make_world(scenario)
    track = []
    try:
        world.reset(0)
        for _ in range(80):
            obs = world.step(Action(acceleration=0.0))
            truth = world.road_users_truth()
            if truth:
                track.append((truth[0].y, bool(obs.road_users)))
    finally:
        world.close()
    return track


def test_a_car_behind_a_building_is_hidden_until_it_passes_the_buildings_edge(tmp_path):
    """The block on B0's north-west corner (x 110-152.8, y 67.2-140 m) hides the southbound car
    from the ego until it nears the junction; it is seen beside the junction and hidden again behind
    the south-west block (y 10-52.8 m).  Without the polygons it is seen all the way."""
    (tmp_path / "with").mkdir()
    track = _car_track(tmp_path / "with", True)
    ys = np.array([y for y, _ in track])
    seen = np.array([s for _, s in track])
    assert ys.max() > 140.0 and ys.min() < 10.0  # it drove past both blocks
    assert not seen[ys > 75.0].any()  # behind the north-west block
    assert seen[(ys > 56.0) & (ys < 68.0)].all()  # past its edge: in the street between the blocks
    assert not seen[(ys > 10.0) & (ys < 45.0)].any()  # behind the south-west block
    (tmp_path / "without").mkdir()
    assert all(s for _, s in _car_track(tmp_path / "without", False))
