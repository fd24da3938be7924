"""Users' networks on the traffic model's SUMO world (issue 14): what broke on netgenerate nets
not written here -- the lanes the route must change between -- on a small net made at test time
(the driver's side: tests/models/test_traffic_route_lanes.py)."""

from __future__ import annotations

import subprocess
from pathlib import Path

import numpy as np
import pytest

from aif_traffic.adapters.sumo_net import read_net
from aif_traffic.adapters.sumo_route import build_route, lane_slopes, lanes_beside, route_lane

pytest.importorskip("libsumo")
sumo = pytest.importorskip("sumo")
BIN = Path(sumo.SUMO_HOME) / "bin"


@pytest.fixture(scope="module")
def two_lanes(tmp_path_factory) -> Path:
    """A 3 x 3 netgenerate grid, two 3.2 m lanes a direction."""
    folder = tmp_path_factory.mktemp("two_lanes")
    subprocess.run([str(BIN / "netgenerate"), "--grid", "--grid.number", "3", "--grid.length", "100", "-L", "2",
                    "--default.lanewidth", "3.2", "--no-turnarounds", "true", "-o", "two.net.xml"],
                   cwd=folder, check=True, capture_output=True)
    return folder


def test_the_driver_is_told_the_lane_its_route_turns_from_and_how_the_lanes_cross_the_frame(two_lanes):
    """East, right at B1 onto lane 0 of B1B0, left at B0 from its lane 1: along B1B0 the frame moves
    over (10 to 90 % of the edge); route_lane is lane 1's offset there and the lanes' slopes are
    their offsets' change along s (0 off that edge, NaN in a junction)."""
    net = read_net(two_lanes / "two.net.xml", internal=True)
    route = build_route(net, ["A1B1", "B1B0", "B0C0"])
    first, middle = [p for p in route.pieces if not p.internal][:2]
    assert route_lane(net, route, 0.5 * (first.s0 + first.s1)) == 0.0  # no change needed: its own lane
    assert np.all(lane_slopes(net, route, 0.5 * (first.s0 + first.s1)) == 0.0)
    junction = next(p for p in route.pieces if p.internal)
    assert np.isnan(route_lane(net, route, 0.5 * (junction.s0 + junction.s1)))
    length = middle.s1 - middle.s0
    for u in (0.05, 0.3, 0.5, 0.7, 0.95):
        s = middle.s0 + u * length
        rows, _, _ = lanes_beside(net, route, s)
        lane1 = rows[1, 0]  # lanes right to left: lane 1 is the one B0's left turn leaves from
        assert route_lane(net, route, s) == pytest.approx(lane1, abs=1e-6)
        ahead, _, _ = lanes_beside(net, route, s + 0.5)
        behind, _, _ = lanes_beside(net, route, s - 0.5)
        assert lane_slopes(net, route, s) == pytest.approx((ahead[:, 0] - behind[:, 0]) / 1.0, abs=2e-3)
    assert route_lane(net, route, middle.s0 + 0.05 * length) == pytest.approx(3.2, abs=0.05)  # still to the left
    assert route_lane(net, route, middle.s1 - 0.05 * length) == pytest.approx(0.0, abs=0.05)  # the frame is in it
    slope = lane_slopes(net, route, middle.s0 + 0.5 * length)
    assert slope == pytest.approx([-1.5 * 3.2 / (0.8 * length)] * 2, rel=0.05)  # the smoothstep's steepest
