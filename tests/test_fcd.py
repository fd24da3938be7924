"""``aif-traffic export-fcd``: SUMO fcd-output XML that sumolib and SUMO's tools read."""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

from aif_traffic import io
from aif_traffic.cli import main
from aif_traffic.fcd import front_bumper, navigation_angle
from aif_traffic.runner import road_users_path
from aif_traffic.scenario import EGO_LENGTH

sumolib = pytest.importorskip("sumolib")


@pytest.fixture(scope="module")
def occlusion_run(tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("fcd_occlusion")
    assert main(["run", "occlusion_1c", "--set", "duration=1.0", "--out", str(out)]) == 0
    return out / "occlusion_1c" / "highway" / "seed0.csv"


@pytest.fixture(scope="module")
def traffic_run(tmp_path_factory) -> Path:
    """A highway-env traffic run with a car, the parked bus and a pedestrian in its road-users CSV."""
    out = tmp_path_factory.mktemp("fcd_traffic")
    assert main(["run", "traffic/bus_pedestrian_lead", "--set", "duration=1.0",
                 "--set", "world.pedestrian_sites[0].present=true", "--out", str(out)]) == 0
    return out / "traffic_bus_pedestrian_lead" / "highway" / "seed0.csv"


def _export(csv: Path, capsys) -> Path:
    assert main(["export-fcd", str(csv)]) == 0
    out = Path(capsys.readouterr().out.strip())
    assert out == csv.with_suffix(".fcd.xml") and out.is_file()
    return out


@pytest.mark.parametrize("heading,angle", [(0.0, 90.0), (math.pi / 2, 0.0), (math.pi, 270.0), (-math.pi / 2, 180.0),
                                           (math.radians(30.0), 60.0)])
def test_navigation_angle_is_degrees_clockwise_from_north(heading, angle):
    assert navigation_angle(heading) == pytest.approx(angle)
    assert 0.0 <= navigation_angle(heading) < 360.0


def test_one_timestep_per_csv_row_with_the_ego_at_its_front_bumper(occlusion_run, capsys):
    xml = _export(occlusion_run, capsys)
    _, rows = io.read_csv(occlusion_run)
    steps = list(sumolib.xml.parse_fast_nested(str(xml), "timestep", ["time"], "vehicle",
                                               ["id", "x", "y", "angle", "type", "speed", "pos", "lane", "slope"]))
    assert len(steps) == len(rows) == 6
    assert len(list(sumolib.output.parse(str(xml), "timestep"))) == len(rows)
    for (timestep, vehicle), row in zip(steps, rows):
        assert float(timestep.time) == pytest.approx(row["t"])
        assert vehicle.id == "ego" and vehicle.type == "ego"
        fx, fy = front_bumper(row["x"], row["y"], row["heading"], EGO_LENGTH)
        assert float(vehicle.x) == pytest.approx(fx, abs=1e-6) and float(vehicle.y) == pytest.approx(fy, abs=1e-6)
        assert (float(vehicle.x) - EGO_LENGTH / 2 * math.cos(row["heading"]), float(vehicle.y) - EGO_LENGTH / 2 *
                math.sin(row["heading"])) == pytest.approx((row["x"], row["y"]), abs=1e-5)  # the CSV's centre back
        assert float(vehicle.angle) == pytest.approx(navigation_angle(row["heading"]), abs=1e-6)
        assert float(vehicle.speed) == pytest.approx(row["speed"], abs=1e-6)
    assert float(steps[-1][1].angle) != 90.0  # 1c steers: the angles are not all straight east


def test_road_users_are_vehicles_and_pedestrians_persons(traffic_run, capsys):
    xml = _export(traffic_run, capsys)
    _, rows = io.read_csv(traffic_run)
    _, users = io.read_csv(road_users_path(traffic_run), text_columns=("id", "kind"))
    kinds = {u["kind"] for u in users}
    assert "pedestrian" in kinds and "car" in kinds
    root = ET.parse(xml).getroot()
    assert root.tag == "fcd-export" and len(root) == len(rows)
    for step, (row, timestep) in enumerate(zip(rows, root)):
        here = [u for u in users if int(u["step"]) == step]
        vehicles, persons = timestep.findall("vehicle"), timestep.findall("person")
        assert [c.tag for c in timestep] == ["vehicle"] * len(vehicles) + ["person"] * len(persons)  # XSD order
        assert [v.get("id") for v in vehicles] == ["ego"] + [u["id"] for u in here if u["kind"] != "pedestrian"]
        assert [p.get("id") for p in persons] == [u["id"] for u in here if u["kind"] == "pedestrian"]
        for u in here:
            element = timestep.find(f"*[@id='{u['id']}']")
            fx, fy = front_bumper(u["x"], u["y"], u["heading"], u["length"])
            assert float(element.get("x")) == pytest.approx(fx, abs=1e-6)
            assert float(element.get("y")) == pytest.approx(fy, abs=1e-6)
            assert float(element.get("speed")) == pytest.approx(math.hypot(u["vx"], u["vy"]), abs=1e-5)
            assert element.get("type") == u["kind"]
    # SUMO's own trajectory plotter reads persons with these attributes in this order
    persons = list(sumolib.xml.parse_fast_nested(str(xml), "timestep", ["time"], "person",
                                                 ["id", "x", "y", "angle", "speed", "edge"]))
    assert len(persons) == sum(u["kind"] == "pedestrian" for u in users) > 0


def _xsd_attributes() -> dict[str, set[str]]:
    """The attributes SUMO's fcd_file.xsd allows on <vehicle> and <person>."""
    sumo = pytest.importorskip("sumo")
    xsd = Path(sumo.SUMO_HOME) / "data" / "xsd" / "fcd_file.xsd"
    if not xsd.is_file():
        pytest.skip("SUMO's XSD files are not installed")
    ns = {"xsd": "http://www.w3.org/2001/XMLSchema"}
    root = ET.parse(xsd).getroot()
    vehicle = root.find("xsd:element[@name='vehicle']/xsd:complexType", ns)
    person = root.find("xsd:complexType[@name='transportableType']", ns)
    return {tag: {a.get("name") for a in node.findall("xsd:attribute", ns)} for tag, node in
            (("vehicle", vehicle), ("person", person))}


def test_every_attribute_is_one_sumo_fcd_schema_declares(traffic_run, occlusion_run, capsys):
    allowed = _xsd_attributes()
    for csv in (traffic_run, occlusion_run):
        root = ET.parse(_export(csv, capsys)).getroot()
        for timestep in root:
            assert timestep.tag == "timestep" and set(timestep.attrib) == {"time"}
            for element in timestep:
                assert "id" in element.attrib and set(element.attrib) <= allowed[element.tag], element.attrib
                assert float(element.get("speed")) >= 0.0 and 0.0 <= float(element.get("angle")) < 360.0


def test_sumo_run_lands_where_sumo_put_the_ego(tmp_path, capsys):
    """A SUMO run of the occlusion world (whose road frame is the net's shifted by the ego lane's
    y): the export's ego is where SUMO itself reported it after every step -- up to the turn of
    its body, as SUMO keeps the ego at the lane's angle (90) and the export has the run's heading."""
    pytest.importorskip("libsumo")
    from aif_traffic.adapters import make_world
    from aif_traffic.adapters.sumo import EGO
    from aif_traffic.models import make_agent
    from aif_traffic.runner import output_path, run_episode
    from aif_traffic.scenario import load_scenario

    scenario = load_scenario("occlusion_pedestrian_sumo", ["duration=1.0"])
    seen = []
    world = make_world(scenario)
    try:
        traj = run_episode(world, make_agent(scenario, 0), scenario, 0, observer=lambda w: seen.append(
            (*w.traci.vehicle.getPosition(EGO), w.traci.vehicle.getAngle(EGO))))
    finally:
        world.close()
    csv = traj.to_csv(output_path(tmp_path, scenario, "sumo", 0))
    xml = _export(csv, capsys)
    vehicles = [v for _, v in sumolib.xml.parse_fast_nested(str(xml), "timestep", ["time"], "vehicle",
                                                            ["id", "x", "y", "angle"])]
    ego = [v for v in vehicles if v.id == "ego"]  # beside it the recorded road users (the parked occluders)
    assert len(ego) == len(seen) == len(traj.rows) and len(vehicles) > len(ego)
    for v, row, (x, y, angle) in zip(ego[1:], traj.rows[1:], seen[1:]):  # after each step
        turn = math.radians(90.0 - angle) - row["heading"]  # SUMO's body angle minus the run's [rad]
        assert abs(float(v.x) - x) <= EGO_LENGTH / 2 * (1 - math.cos(turn)) + 1e-3
        assert abs(float(v.y) - y) <= EGO_LENGTH / 2 * abs(math.sin(turn)) + 1e-3
        assert abs(turn) < math.radians(2.0)
    assert float(ego[0].y) == pytest.approx(scenario.ego.y - 1.5)  # the ego lane's centre in the net is at y = -1.5


def test_bad_input_is_one_line_naming_the_file(tmp_path, capsys, occlusion_run):
    missing = tmp_path / "none.csv"
    assert main(["export-fcd", str(missing)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and str(missing) in err[0] and "trajectory CSV" in err[0]
    users = tmp_path / "other.csv"  # a CSV that is not a run's, with a run's sidecar beside it
    users.write_text("a,b\n1,2\n")
    users.with_suffix(".json").write_text(occlusion_run.with_suffix(".json").read_text())
    assert main(["export-fcd", str(users), "--out", str(tmp_path / "x.xml")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and str(users) in err[0] and "columns of a trajectory CSV" in err[0]
    assert not (tmp_path / "x.xml").exists()


@pytest.mark.parametrize("persons", [False, True], ids=["vehicles", "persons"])
def test_sumo_plot_trajectories_reads_every_record(traffic_run, capsys, tmp_path, persons):
    """SUMO's own tools/plot_trajectories.py (which parses with fixed attribute orders) keeps every
    vehicle record -- and with --persons every person record -- of the export."""
    import os
    import subprocess
    import sys

    sumo = pytest.importorskip("sumo")
    tool = Path(sumo.SUMO_HOME) / "tools" / "plot_trajectories.py"
    if not tool.is_file():
        pytest.skip("SUMO's tools are not installed")
    xml = _export(traffic_run, capsys)
    tag = "person" if persons else "vehicle"
    n = sum(1 for timestep in ET.parse(xml).getroot() for _ in timestep.iter(tag))
    env = dict(os.environ, SUMO_HOME=str(sumo.SUMO_HOME), MPLBACKEND="Agg")
    proc = subprocess.run([sys.executable, str(tool), "-t", "xy", "--blind", "-o", str(tmp_path / "xy.png"), "-v",
                           *(["--persons"] if persons else []), str(xml)], capture_output=True, text=True, env=env)
    assert proc.returncode == 0, proc.stderr
    assert f"Found {n} datapoints in {xml} and kept {n}" in proc.stdout and n > 0
    assert (tmp_path / "xy.png").stat().st_size > 0
