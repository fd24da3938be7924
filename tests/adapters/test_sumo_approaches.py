"""Hidden cross traffic on SUMO (issue 14): the approaches to the ego's route built from the net
(adapters/sumo_approaches.py), who gives way on them from SUMO's right of way, and the driver on a
minor road at a priority road whose view a building blocks -- slower at the junction than with the
corner open, and not slowed where the light is green for it and red for the cross road."""

from __future__ import annotations

import dataclasses
import subprocess
from pathlib import Path

import numpy as np
import pytest

from aif_traffic.adapters import make_world
from aif_traffic.adapters.sumo_approaches import ApproachLink, gives_way, open_approaches, route_approaches
from aif_traffic.adapters.sumo_net import read_net
from aif_traffic.adapters.sumo_route import build_route
from aif_traffic.models import make_agent
from aif_traffic.route import APPROACH, APPROACH_SAMPLE, Approach
from aif_traffic.scenario import scenario_from_dict

pytest.importorskip("libsumo")
sumo = pytest.importorskip("sumo")
BIN = Path(sumo.SUMO_HOME) / "bin"
ROOT = Path(__file__).resolve().parents[2]
GRID = ROOT / "sumo_nets" / "grid" / "grid.net.xml"

NODES = ('<nodes><node id="W" x="-150" y="0"/><node id="E" x="150" y="0"/><node id="S" x="0" y="-150"/>'
         '<node id="N" x="0" y="150"/><node id="C" x="0" y="0" type="{kind}"/></nodes>')
EDGES = "<edges>" + "".join(
    f'<edge id="{a}{b}" from="{a}" to="{b}" priority="{p}" numLanes="1" speed="13.89"/>'
    for a, b, p in [("W", "C", 3), ("C", "E", 3), ("E", "C", 3), ("C", "W", 3),  # the priority road, west-east
                    ("S", "C", 1), ("C", "N", 1), ("N", "C", 1), ("C", "S", 1)]) + "</edges>"
# two blocks on the southern corners, 6.8 m from the priority road's kerbs and the minor road's: from
# the minor road's south arm the priority road is out of sight until the ego nears the junction
BUILDINGS = ('<additional><poly id="sw" type="building" color="grey" fill="1" shape="-70,-70 -10,-70 -10,-10 -70,-10"/>'
             '<poly id="se" type="building" color="grey" fill="1" shape="10,-70 70,-70 70,-10 10,-10"/></additional>')


def _corner(folder: Path, kind: str, buildings: bool):
    """A cross junction of a minor road (south-north) and a priority road (west-east), of
    netconvert junction type ``kind`` (priority, or traffic_light with a program that is always
    green for the minor road and red for the priority road), optionally with the corner blocks;
    the ego drives north from 43 m before its stop line at 10 m/s."""
    folder.mkdir(parents=True)
    (folder / "x.nod.xml").write_text(NODES.format(kind=kind))
    (folder / "x.edg.xml").write_text(EDGES)
    subprocess.run([str(BIN / "netconvert"), "-n", "x.nod.xml", "-e", "x.edg.xml", "-o", "x.net.xml",
                    "--no-turnarounds", "true", "--offset.disable-normalization", "true"],
                   cwd=folder, check=True, capture_output=True)
    adds = []
    if buildings:
        (folder / "b.add.xml").write_text(BUILDINGS)
        adds.append("b.add.xml")
    if kind == "traffic_light":
        net = read_net(folder / "x.net.xml")
        links = [c for c in net.getNode("C").getConnections() if c.getTLSID()]
        state = ["r"] * (max(c.getTLLinkIndex() for c in links) + 1)
        for c in links:
            if c.getFrom().getID() in ("SC", "NC"):
                state[c.getTLLinkIndex()] = "G" if c.getDirection() == "s" else "g"
        (folder / "tls.add.xml").write_text('<additional><tlLogic id="C" type="static" programID="minor_green" '
                                            f'offset="0"><phase duration="1000" state="{"".join(state)}"/></tlLogic>'
                                            "</additional>")
        adds.append("tls.add.xml")
    add = f'<additional-files value="{",".join(adds)}"/>' if adds else ""
    (folder / "x.sumocfg").write_text(f'<configuration><input><net-file value="x.net.xml"/>{add}</input></configuration>')
    scenario = scenario_from_dict({"name": "corner", "model": "traffic", "duration": 6.0,
                                   "world": {"backend": "sumo", "sumo_config": "x.sumocfg", "sumo_warmup": 0.0},
                                   "ego": {"edges": ["SC", "CN"], "depart_pos": 100.0, "depart_speed": 10.0}},
                                  source=str(folder / "s.toml"))
    return scenario


def _drive(scenario) -> dict:
    """The ego's speed [m/s] when its front reaches the stop line, its final s [m], whether it
    touched anything, and per step which approaches were open."""
    world = make_world(scenario)
    agent = make_agent(scenario, 0)
    try:
        obs = world.reset(0)
        agent.reset(obs)
        line, at_line, opened = world.route.pieces[0].s1, None, []
        for _ in range(scenario.steps):
            action, _ = agent.act(obs)
            opened.append(obs.approach_open.copy())
            if at_line is None and obs.frame_pose.s + 2.5 >= line:
                at_line = obs.speed
            obs = world.step(action)
        return {"at_line": at_line, "s": obs.frame_pose.s, "line": line, "collision": world.ground_truth().collision,
                "open": np.array(opened), "links": world.setup.links}
    finally:
        world.close()


@pytest.fixture(scope="module")
def corners(tmp_path_factory) -> dict:
    base = tmp_path_factory.mktemp("corner")
    return {(kind, b): _drive(_corner(base / f"{kind}_{b}", kind, b))
            for kind, b in [("priority", True), ("priority", False), ("traffic_light", True)]}


def test_the_grid_routes_approaches_come_from_the_nets_junctions_and_their_right_of_way():
    """On the shipped grid the route east along row 0 is the minor road at A0 (a priority
    junction): the north-south road's lanes into A0 are approaches with the right of way over the
    ego, the oncoming left turn one that yields to it; each approach starts within its lane's
    width of the route's centre line, heads towards the route, is traced 80 m (or to the net's
    edge) every 2 m at its incoming lane's speed limit, and the route's own lanes are none."""
    net = read_net(GRID, internal=True)
    route = build_route(net, ["left0A0", "A0B0", "B0B1", "B1top1"])
    approaches, links = route_approaches(net, route)
    assert len(approaches) == len(links) > 0
    at_a0 = {(ln.lane, ln.via): ln for ln in links if ln.junction == "A0"}
    assert at_a0[("A1A0_1", ":A0_1_0")].ego_yields and not at_a0[("A1A0_1", ":A0_1_0")].foe_yields  # from the north
    assert at_a0[("bottom0A0_1", ":A0_7_0")].ego_yields  # from the south
    assert at_a0[("B0A0_1", ":A0_5_0")].foe_yields and not at_a0[("B0A0_1", ":A0_5_0")].ego_yields  # oncoming left turn
    assert not any(ln.lane.startswith(("left0A0", "A0B0", "B0B1")) for ln in links)  # not from the route's own edges
    for a, ln in zip(approaches, links):
        s, r = route.frame.to_frame(*a.points[0])
        assert abs(r) <= 3.3 and abs(s - ln.meets) <= 1.5, (ln, s, r)
        assert np.allclose(np.diff(a.distance), APPROACH_SAMPLE) and a.distance[-1] <= APPROACH
        assert a.speed_limit == pytest.approx(net.getLane(ln.lane).getSpeed())
        towards = a.points[0] - a.points[1]  # the direction of travel: from upstream to the meeting point
        assert np.cos(np.arctan2(towards[1], towards[0]) - a.heading[0]) > 0.9
    assert [ln.junction for ln in links] == sorted([ln.junction for ln in links], key=["A0", "B0", "B1"].index)


def test_an_approach_is_traced_upstream_with_the_curvature_of_its_turn():
    """Approach.upstream on a lane that runs 40 m east, turns left by 90 degrees on a 10 m radius
    and runs 30 m north into the meeting point: points every 2 m from the meeting point back,
    headings of the direction of travel, curvature +0.1 (a left turn) in the bend and 0 on the
    straights (beyond the 2.5 m smoothing window)."""
    theta = np.linspace(0.0, np.pi / 2, 60)
    bend = np.stack([10.0 * np.sin(theta), 10.0 - 10.0 * np.cos(theta)], axis=1)  # (0, 0) east -> (10, 10) north
    path = np.concatenate([[[-40.0, 0.0]], bend, [[10.0, 40.0]]])
    a = Approach.upstream(path, 13.89, length=80.0)
    assert np.allclose(a.points[0], [10.0, 40.0]) and np.allclose(np.diff(a.distance), 2.0)
    assert a.distance[-1] == pytest.approx(80.0) and a.points.shape == (41, 2)
    assert np.allclose(a.points[a.distance == 20.0], [10.0, 20.0])
    north, east = a.distance <= 28.0, a.distance >= 48.0
    assert np.allclose(a.heading[north], np.pi / 2, atol=1e-6) and np.allclose(a.heading[east], 0.0, atol=1e-6)
    assert np.allclose(a.curvature[a.distance < 27.0], 0.0, atol=1e-9)
    assert np.allclose(a.curvature[east & (a.distance > 49.0)], 0.0, atol=1e-9)
    assert np.allclose(a.curvature[(a.distance > 33.0) & (a.distance < 43.0)], 0.1, atol=0.005)
    assert a.speed_limit == 13.89


def test_who_gives_way_follows_the_link_state_and_the_junctions_logic():
    """Red (and red-yellow) gives way; a major green, an unregulated major link or amber does
    not; a minor state gives way only where the junction's logic makes it yield to the ego's link
    and not the other way round (at a light the net's logic has crossing streams yield both ways:
    there the state decides).  Open: not giving way, not passed, within reach, and the ego's own
    light not red before its line."""
    minor = ApproachLink("C", "a_0", ":C_1_0", "e_0", ":C_2_0", meets=100.0, stop=95.0, foe_yields=True,
                         ego_yields=False)
    mutual = dataclasses.replace(minor, ego_yields=True)
    priority = dataclasses.replace(minor, foe_yields=False, ego_yields=True)
    assert gives_way(minor, "r") and gives_way(minor, "u") and gives_way(priority, "r")
    assert not gives_way(minor, "G") and not gives_way(minor, "M") and not gives_way(minor, "y")
    assert gives_way(minor, "m") and gives_way(minor, "g") and gives_way(minor, "=") and gives_way(minor, "s")
    assert not gives_way(mutual, "g") and not gives_way(priority, "m") and not gives_way(priority, "=")
    states = {("a_0", ":C_1_0"): "M", ("e_0", ":C_2_0"): "m"}
    assert open_approaches((minor,), states, 60.0, 2.5).tolist() == [True]
    assert open_approaches((minor,), states, 10.0, 2.5).tolist() == [False]  # more than REACH ahead
    assert open_approaches((minor,), states, 103.0, 2.5).tolist() == [False]  # the ego's rear is past it
    red = {("a_0", ":C_1_0"): "G", ("e_0", ":C_2_0"): "r"}
    assert open_approaches((minor,), red, 80.0, 2.5).tolist() == [False]  # the ego waits at its red line
    assert open_approaches((minor,), red, 94.0, 2.5).tolist() == [True]  # ... unless it is over it


def test_the_ego_slows_where_a_building_hides_a_priority_road_and_not_at_its_green_light(corners):
    """The ego on the minor road (50 km/h), the traffic model's defaults: with the corner blocks
    hiding the priority road its front reaches the stop line at least 1 m/s slower than with the
    corners open, where it sees the road empty (as on highway-env behind a truck at the corner:
    test_traffic.py); with a light that is green for it and red for the priority road (whose
    approaches are then closed at every step: a red arm sends no hidden car) it reaches the line
    as fast as with the corners open, blocks or not.  No contact, and through the junction."""
    hidden, seen, green = corners[("priority", True)], corners[("priority", False)], corners[("traffic_light", True)]
    for run in (hidden, seen, green):
        assert not run["collision"] and run["s"] > run["line"] + 10.0 and run["at_line"] is not None
    assert hidden["at_line"] < seen["at_line"] - 1.0, (hidden["at_line"], seen["at_line"])
    assert green["at_line"] > seen["at_line"] - 0.3, (green["at_line"], seen["at_line"])
    cross = [j for j, ln in enumerate(green["links"]) if ln.lane in ("WC_0", "EC_0")]
    assert cross and not green["open"][:, cross].any()
    assert hidden["open"][:, [j for j, ln in enumerate(hidden["links"]) if ln.lane in ("WC_0", "EC_0")]].any()


def test_a_net_without_internal_lanes_has_no_approaches(tmp_path):
    """netconvert --no-internal-links: the route has no junction lanes to meet, so no approaches
    (and no traceback)."""
    (tmp_path / "x.nod.xml").write_text(NODES.format(kind="priority"))
    (tmp_path / "x.edg.xml").write_text(EDGES)
    subprocess.run([str(BIN / "netconvert"), "-n", "x.nod.xml", "-e", "x.edg.xml", "-o", "x.net.xml",
                    "--no-internal-links", "true"], cwd=tmp_path, check=True, capture_output=True)
    net = read_net(tmp_path / "x.net.xml", internal=True)
    assert route_approaches(net, build_route(net, ["SC", "CN"])) == ((), ())


def test_a_junction_without_its_logic_decides_no_right_of_way(tmp_path):
    """A net whose junction lost its <request> rows (a hand-edited file): the approaches are still
    built, none yields to the other (only signals decide then), and there is no traceback."""
    (tmp_path / "x.nod.xml").write_text(NODES.format(kind="priority"))
    (tmp_path / "x.edg.xml").write_text(EDGES)
    subprocess.run([str(BIN / "netconvert"), "-n", "x.nod.xml", "-e", "x.edg.xml", "-o", "x.net.xml",
                    "--no-turnarounds", "true"], cwd=tmp_path, check=True, capture_output=True)
    text = (tmp_path / "x.net.xml").read_text()
    (tmp_path / "x.net.xml").write_text("\n".join(ln for ln in text.splitlines() if "<request " not in ln))
    net = read_net(tmp_path / "x.net.xml", internal=True)
    approaches, links = route_approaches(net, build_route(net, ["SC", "CN"]))
    assert len(approaches) == len(links) >= 4
    assert not any(ln.foe_yields or ln.ego_yields for ln in links)
    assert not gives_way(links[0], "m") and gives_way(links[0], "r")
