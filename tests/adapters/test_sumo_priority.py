"""Seen SUMO vehicles that give way to the ego (adapters/sumo_priority.py, RoadUser.gives_way):
the rule on the approaches' links, and the driver on a priority road passing before a car on the
minor road that slows to turn into its street -- which SUMO's car, yielding to the ego's approach,
lets it do."""

from __future__ import annotations

import dataclasses
import subprocess
from pathlib import Path

import pytest

from aif_traffic.adapters.sumo_approaches import REACH, ApproachLink
from aif_traffic.adapters.sumo_priority import OVERSHOOT, gives_way_to_ego

MINOR = ApproachLink("C", "SC_0", ":C_4_0", "WC_0", ":C_9_0", meets=150.0, stop=142.8, foe_yields=True,
                     ego_yields=False)


def test_a_car_gives_way_on_its_minor_link_while_it_can_still_stop():
    """On the approach's lane and link, in a state that gives way to the ego (minor, red), the ego
    not past the meeting point and within REACH of it, the car able to stop by OVERSHOOT m past its
    line at its deceleration: it gives way.  Any of these not so: it does not."""
    ok = dict(lane="SC_0", via=":C_4_0", state="m", room=20.0, speed=10.0, decel=4.5, s=130.0, half_length=2.5)
    assert gives_way_to_ego((MINOR,), **ok)
    assert gives_way_to_ego((MINOR,), **{**ok, "state": "r"})
    assert not gives_way_to_ego((MINOR,), **{**ok, "state": "M"})  # its link has the priority now
    assert not gives_way_to_ego((dataclasses.replace(MINOR, ego_yields=True),), **{**ok, "state": "g"})  # both yield
    assert not gives_way_to_ego((MINOR,), **{**ok, "via": ":C_5_0"})  # another of its lane's links (it turns elsewhere)
    assert not gives_way_to_ego((MINOR,), **{**ok, "lane": ":C_4_0"})  # already in the junction
    assert not gives_way_to_ego((MINOR,), **{**ok, "s": 153.0})  # the ego's rear is past the meeting point
    assert not gives_way_to_ego((MINOR,), **{**ok, "s": 150.0 - REACH - 1.0})  # the junction is beyond reach
    fast = (2.0 * 4.5 * (20.0 + OVERSHOOT)) ** 0.5  # [m/s] the fastest it can stop from
    assert gives_way_to_ego((MINOR,), **{**ok, "speed": fast - 0.1})
    assert not gives_way_to_ego((MINOR,), **{**ok, "speed": fast + 0.1})  # too fast to stop: it may go on


pytest.importorskip("libsumo")
sumo = pytest.importorskip("sumo")
BIN = Path(sumo.SUMO_HOME) / "bin"
from tests.adapters.test_sumo_approaches import EDGES, NODES as CROSS  # noqa: E402 - the same cross junction

NODES = CROSS.format(kind="priority")


def _run(folder: Path, flag: bool, monkeypatch) -> dict:
    """The ego (the traffic model's defaults) drives east on the priority road from 30 m before
    its stop line at 10 m/s; a SUMO car starts 38 m before the minor road's line at 10 m/s and
    turns right into the ego's street.  ``flag`` False: the world says no one gives way (as before
    RoadUser.gives_way).  -> the ego's lowest speed [m/s], the steps at which the ego and the car
    entered the junction, whether the ego touched anything, and whether the car was ever flagged."""
    from aif_traffic.adapters import make_world, sumo_traffic
    from aif_traffic.models import make_agent
    from aif_traffic.scenario import scenario_from_dict

    if not flag:
        monkeypatch.setattr(sumo_traffic, "gives_way_to_ego", lambda *a, **k: False)
    scenario = scenario_from_dict({"name": "minor_turn", "model": "traffic", "duration": 6.0,
                                   "world": {"backend": "sumo", "sumo_config": "x.sumocfg", "sumo_warmup": 0.0},
                                   "ego": {"edges": ["WC", "CE"], "depart_pos": 150.0 - 7.2 - 30.0,
                                           "depart_speed": 10.0}}, source=str(folder / "s.toml"))
    world, agent = make_world(scenario), make_agent(scenario, 0)
    try:
        obs = world.reset(0)
        tr = world.traci
        tr.route.add("turn", ["SC", "CE"])
        tr.vehicle.add("car", "turn", depart="now", departPos=str(tr.lane.getLength("SC_0") - 38.0), departSpeed="10")
        agent.reset(obs)
        low, ego_in, car_in, flagged = obs.speed, None, None, False
        for k in range(scenario.steps):
            action, _ = agent.act(obs)
            obs = world.step(action)
            low, flagged = min(low, obs.speed), flagged or any(u.gives_way for u in obs.road_users)
            ego_in = k if ego_in is None and tr.vehicle.getLaneID("ego").startswith(":") else ego_in
            if car_in is None and "car" in tr.vehicle.getIDList() and tr.vehicle.getLaneID("car").startswith(":"):
                car_in = k
        return {"low": low, "ego_in": ego_in, "car_in": car_in, "collision": world.ground_truth().collision,
                "flagged": flagged}
    finally:
        world.close()


def test_the_ego_on_the_priority_road_goes_before_a_car_slowing_to_turn_in_from_the_minor_road(tmp_path, monkeypatch):
    """Told that the braking car gives way (it can still stop, its link yields to the ego's), the
    driver keeps its speed (above 6 m/s) and enters the junction before it, without contact: SUMO's
    car stops for it.  Without the flag the car's keep-speed copy held the ego back to 3.3 m/s
    (measured; 7.8 m/s with it) -- and SUMO's car, yielding to the ego's approach, stopped too:
    both waited.  (The car starts 38 m before its line: from 40 m its keep-speed copy reached
    the ego's street just behind the ego, a follower that keeps its own clearance on SUMO.)"""
    (tmp_path / "x.nod.xml").write_text(NODES)
    (tmp_path / "x.edg.xml").write_text(EDGES)
    subprocess.run([str(BIN / "netconvert"), "-n", "x.nod.xml", "-e", "x.edg.xml", "-o", "x.net.xml",
                    "--no-turnarounds", "true", "--offset.disable-normalization", "true"],
                   cwd=tmp_path, check=True, capture_output=True)
    (tmp_path / "x.sumocfg").write_text('<configuration><input><net-file value="x.net.xml"/></input></configuration>')
    run = _run(tmp_path, True, monkeypatch)
    assert run["flagged"] and not run["collision"] and run["low"] > 6.0, run
    assert run["ego_in"] is not None and (run["car_in"] is None or run["car_in"] > run["ego_in"]), run
    before = _run(tmp_path, False, monkeypatch)
    assert not before["flagged"] and before["low"] < run["low"] - 2.0, (before, run)
