"""Issue 14's check on every shipped SUMO world of the traffic model, seed by seed.

For each scenario (``scenarios/traffic/*_sumo.toml``: the netgenerate grid, spider and random
nets and the hand-written bus-stop junction) and seed, one full run, and per run:

- ``error``: the run's exception in one line ("" none: no traceback);
- ``reached``: the ego reached its route's end -- its front within ``REACH_MARGIN`` m of the end
  of the route's last lane at the last step (the route's end is a stop line the ego stops at);
- ``offset``: the largest distance [m] from the ego's body centre to the centre line of the lane
  it is on (:func:`sumo_route.lane_on`: sumolib's lane shapes, in a junction the route's internal
  lane there; measured after every step, not read from the route frame's r) outside lane changes
  (:func:`metrics.changing_lanes` on the lanes' indices across their edges: the target lane differs
  from the current one), and where
  (frame s [m] and the lane);
- ``changing``: steps excluded as changing lanes;
- ``collision``: the world's contact latch (our box check at 3 frames per step, or SUMO's
  collision report naming the ego) and with what;
- ``sumo_collisions``: every collision in SUMO's own list (``simulation.getCollisions()``, read
  after every step: vehicles and persons, the ego or not) and how many of them involve the ego;
- ``red_lights``: steps in which the ego's front crossed the stop line of a red light;
- decision and SUMO step time medians [ms] (under whatever load the machine has).

The check passes for a run with no error, reached, offset <= 0.5 m, no collision of either kind
and no red light.

    .venv/bin/python benchmarks/sumo_nets.py                    # seeds 0-4, markdown table
    .venv/bin/python benchmarks/sumo_nets.py --seeds 2 --only spider_sumo
"""

from __future__ import annotations

import argparse
import json
import math
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np

from aif_traffic.adapters import make_world
from aif_traffic.adapters.sumo import EGO
from aif_traffic.adapters.sumo_route import lane_on
from aif_traffic.metrics import changing_lanes
from aif_traffic.models import make_agent
from aif_traffic.runner import run_episode
from aif_traffic.scenario import EGO_LENGTH, load_scenario

ROOT = Path(__file__).resolve().parent.parent
WORLDS = ("grid_sumo", "spider_sumo", "random_sumo", "bus_stop_sumo")
REACH_MARGIN = 3.0  # [m] the ego's front this close to its route's end has reached it
TOLERANCE = 0.5  # [m] from the lane's centre


@dataclass
class Run:
    world: str
    seed: int
    error: str = ""
    reached: bool = False
    end_gap: float = math.nan
    offset: float = math.nan
    offset_s: float = math.nan
    offset_lane: str = ""
    changing: int = 0
    collision: bool = False
    collided_with: str = ""
    sumo_collisions: int = 0
    sumo_collisions_ego: int = 0
    red_lights: int = 0
    decision_ms: float = math.nan
    sumo_step_ms: float = math.nan

    @property
    def ok(self) -> bool:
        return (not self.error and self.reached and self.offset <= TOLERANCE and not self.collision
                and self.sumo_collisions == 0 and self.red_lights == 0)


class Probe:
    """Called after the reset and after every step: the lane the ego is on and its distance from
    that lane's centre line, and SUMO's collision list."""

    def __init__(self):
        self.s, self.lanes, self.offsets, self.lane_ids, self.indices = [], [], [], [], []
        self.collisions, self.ego_collisions = 0, 0

    def __call__(self, world) -> None:
        s = float(world.state[0])
        x, y, _, _ = world._pose()
        lane, offset = lane_on(world.net, world.route, s, x, y)
        self.s.append(s)
        self.lane_ids.append(lane)
        self.offsets.append(offset)
        self.lanes.append(world.ground_truth().lane_centre)
        index = self.indices[-1] if lane.startswith(":") and self.indices else int(lane.rsplit("_", 1)[1])
        self.indices.append(index)  # the lane's index across its edge (in a junction: the last edge's)
        found = world.traci.simulation.getCollisions()
        self.collisions += len(found)
        self.ego_collisions += sum(EGO in (c.collider, c.victim) for c in found)


def run_one(name: str, seed: int) -> Run:
    out = Run(name, seed)
    scenario = load_scenario(ROOT / "scenarios" / "traffic" / f"{name}.toml")
    probe = Probe()
    try:
        world = make_world(scenario)
        try:
            traj = run_episode(world, make_agent(scenario, seed), scenario, seed, observer=probe)
            end = world.route.end
            width = float(world.net.getLane(world.route.pieces[0].lane).getWidth())
        finally:
            world.close()
    except Exception as err:  # noqa: BLE001 - the check records any failure as one line
        out.error = f"{type(err).__name__}: {' '.join(str(err).split())}"[:160]
        return out
    m = traj.metrics
    offsets, lanes = np.abs(np.array(probe.offsets)), width * np.array(probe.indices, dtype=float)
    changing = changing_lanes(lanes, offsets, width, TOLERANCE)  # by the lanes' indices: lanes cross the frame's r where the route changes lanes
    kept = np.where(changing, 0.0, offsets)
    k = int(np.argmax(kept))
    out.reached = bool(end - (probe.s[-1] + EGO_LENGTH / 2.0) <= REACH_MARGIN)
    out.end_gap = float(end - (probe.s[-1] + EGO_LENGTH / 2.0))
    out.offset, out.offset_s, out.offset_lane = float(kept[k]), float(probe.s[k]), probe.lane_ids[k]
    out.changing = int(changing.sum())
    out.collision, out.collided_with = bool(m["collision"]), str(m["collided_with"])
    out.sumo_collisions, out.sumo_collisions_ego = probe.collisions, probe.ego_collisions
    out.red_lights = int(m["red_lights"])
    out.decision_ms, out.sumo_step_ms = traj.timing["decision_median_ms"], traj.timing["world_step_median_ms"]
    return out


def table(runs: list[Run]) -> str:
    head = ("| world | seed | ok | reached (front to end, m) | max lane offset (m) at s, lane | lane-change steps "
            "| collision | SUMO collisions (ego) | red lights | decision / SUMO step ms | error |")
    rows = [head, "|" + "---|" * 11]
    for r in runs:
        rows.append(f"| {r.world} | {r.seed} | {'yes' if r.ok else 'NO'} | {'yes' if r.reached else 'no'} ({r.end_gap:.1f}) "
                    f"| {r.offset:.2f} at {r.offset_s:.0f}, {r.offset_lane} | {r.changing} "
                    f"| {'yes (' + r.collided_with + ')' if r.collision else 'no'} | {r.sumo_collisions} ({r.sumo_collisions_ego}) "
                    f"| {r.red_lights} | {r.decision_ms:.0f} / {r.sumo_step_ms:.1f} | {r.error} |")
    return "\n".join(rows)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--seeds", type=int, default=5, help="seeds 0..N-1 (default 5)")
    parser.add_argument("--only", nargs="*", default=list(WORLDS), help="scenario stems (default: all four)")
    parser.add_argument("--json", action="store_true", help="raw per-run records instead of the table")
    args = parser.parse_args()
    runs = [run_one(name, seed) for name in args.only for seed in range(args.seeds)]
    print(json.dumps([asdict(r) | {"ok": r.ok} for r in runs], indent=1) if args.json else table(runs))


if __name__ == "__main__":
    main()
